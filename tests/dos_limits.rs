//! The world's limits in the real EXE, run in DOSBox: a level that holds each of the
//! capacities to the full (Wolfenstein 3D's 64 doors, 400 objects and pickups, 150 enemies)
//! and 300 push-walls plays a demo in DOS exactly as the host plays it, within the stack;
//! one enemy more and the game refuses the pack, naming the limit (exit code 4), as the
//! self-test does. Nothing is ever dropped in silence.
//!
//! The tools refuse a map past a limit (`tools/tests/bad_inputs.rs`), so the pack past one is
//! made by packing the full level and rewriting the record of its one spare thing, a
//! treasure, into a guard (the pack then resealed), as `tests/core_world.rs` does on the host.

mod common;

use std::time::Duration;

use common::Report;
use magic_rays::controls::Controls;
use magic_rays::map::MAX_SIDE;
use magic_rays::pack::{Capacity, Pack, TAG_LEVELS};
use magic_rays::things::{Difficulty, EnemyKind, Facing, PickupKind, Thing, ThingKind};
use magic_rays::{demo, world};
use magic_rays_tools::dosbox::{self, Cycles, Outcome, Run};
use magic_rays_tools::soak::play_on_host;
use magic_rays_tools::{exe, input_checks, packer};

/// Exit code of a refused pack (`ExitCode::BadPack`).
const BAD_PACK: u8 = 4;
/// Exit code of a failed self-test (`ExitCode::SelfTestFailed`).
const SELF_TEST_FAILED: u8 = 5;
/// Push-walls in the full level: more than any fixed array the world once had (16).
const PUSH_WALLS: usize = 300;

/// A 64x64 text map holding every capacity to the full.
///
/// Rows 1 to 12 are a hall: the start in its north-west corner facing east, then (from
/// row 2 on, in reading order) 399 objects and pickups (every tenth a pillar, the rest
/// treasure), 150 guards facing north and the 400th prop, the spare treasure. Rows 14, 16 and 18 are walls
/// with 64 doors between them; the push-walls fill rows 20 on.
fn full_level() -> String {
    let inside = MAX_SIDE - 2;
    let mut rows = vec![vec!['.'; inside]; inside];
    rows[0][0] = '>';
    let mut hall = (inside..).map(|cell| (cell / inside, cell % inside));
    for index in 0..world::MAX_PROPS - 1 {
        let (row, column) = hall.next().unwrap();
        rows[row][column] = if index % 10 == 0 { 'p' } else { 'x' };
    }
    for _ in 0..world::MAX_ENEMIES {
        let (row, column) = hall.next().unwrap();
        rows[row][column] = 'n';
    }
    let (row, column) = hall.next().unwrap();
    rows[row][column] = 'x';
    assert!(row < 12, "the things fit in the hall");
    let mut doors = 0;
    for row in [13, 15, 17] {
        for (column, cell) in rows[row].iter_mut().enumerate() {
            let door = column % 2 == 1 && doors < world::MAX_DOORS;
            *cell = if door { '-' } else { '1' };
            doors += usize::from(door);
        }
    }
    assert_eq!(doors, world::MAX_DOORS);
    for index in 0..PUSH_WALLS {
        rows[19 + index / inside][index % inside] = '%';
    }
    let wall = "1".repeat(MAX_SIDE);
    let mut text = format!("{wall}\n");
    for row in rows {
        text.push('1');
        text.extend(row);
        text.push_str("1\n");
    }
    text + &wall + "\n"
}

/// The default pack with the full level as its only level.
fn full_pack() -> Vec<u8> {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("dos_limits");
    std::fs::create_dir_all(&dir).unwrap();
    let map = dir.join("full.map");
    std::fs::write(&map, full_level()).unwrap();
    let mut spec = packer::default_spec().unwrap();
    spec.levels = vec![map];
    spec.demo = None;
    packer::build_pack(&spec).expect("the tools accept a level at the limits")
}

/// `pack` with the record of the spare treasure rewritten into a guard facing north,
/// resealed: 151 enemies (and 399 props).
fn one_enemy_past(pack: &[u8]) -> Vec<u8> {
    let inside = MAX_SIDE - 2;
    let hall_cell = inside + world::MAX_PROPS - 1 + world::MAX_ENEMIES;
    let (x, y) = (1 + hall_cell % inside, 1 + hall_cell / inside);
    let spare = Thing {
        x: x as u8,
        y: y as u8,
        kind: ThingKind::Pickup(PickupKind::Treasure),
    };
    let guard = Thing {
        kind: ThingKind::Enemy {
            kind: EnemyKind::Guard,
            facing: Facing::North,
            patrol: false,
            from_difficulty: Difficulty::Easy,
        },
        ..spare
    };
    let levels = Pack::open(pack).unwrap().section(TAG_LEVELS).unwrap();
    let start = levels.offset as usize;
    let mut bytes = pack.to_vec();
    let at = bytes[start..start + levels.len as usize]
        .windows(8)
        .position(|record| record == spare.encode())
        .expect("the spare treasure's record is in the level")
        + start;
    bytes[at..at + 8].copy_from_slice(&guard.encode());
    input_checks::reseal(&mut bytes);
    bytes
}

/// A demo of level 1: a quarter turn to the right, then a walk south through the hall
/// (picking up treasure), all 550 things in view on the way.
fn walk_demo() -> Vec<u8> {
    let turn = Controls {
        turn_right: true,
        ..Controls::default()
    };
    let walk = Controls {
        forward: true,
        ..Controls::default()
    };
    let controls: Vec<[u8; 2]> = std::iter::repeat_n(turn.to_bytes(), 45)
        .chain(std::iter::repeat_n(walk.to_bytes(), 200))
        .collect();
    let mut bytes = demo::header(1, Difficulty::Hardest, controls.len() as u32).to_vec();
    bytes.extend(controls.into_iter().flatten());
    bytes
}

/// The game linked with `pack`, run with `args` (and the demo on C:).
fn run_with_pack(pack: &[u8], args: &str) -> Outcome {
    let images = exe::compile_dos_program().unwrap_or_else(|e| panic!("{e}"));
    let built = exe::link(&images, pack).unwrap_or_else(|e| panic!("{e}"));
    let mut run = Run::new("MAGICRAY.EXE", built.bytes, args);
    run.files.push(("WALK.DEM".into(), walk_demo()));
    run.cycles = Cycles::Max;
    run.timeout = Duration::from_secs(120);
    dosbox::run(&run).unwrap_or_else(|e| panic!("MAGICRAY {args}: {e}"))
}

#[test]
fn a_level_at_every_limit_plays_in_dos_as_on_the_host() {
    let pack = full_pack();
    let outcome = run_with_pack(&pack, "/play WALK.DEM");
    assert_eq!(outcome.exit_code, 0, "{}", outcome.stdout);
    let text = String::from_utf8_lossy(common::file(&outcome, "PLAY.TXT")).into_owned();
    let (host_lines, session) = play_on_host(&pack, &walk_demo()).unwrap();
    assert_eq!(session.world.enemies().len(), world::MAX_ENEMIES);
    assert_eq!(session.world.doors().len(), world::MAX_DOORS);
    assert_eq!(session.world.props().len(), world::MAX_PROPS);
    assert_eq!(session.world.push_walls().len(), PUSH_WALLS);
    let dos_lines: Vec<&str> = text.lines().filter(|l| l.starts_with("frame ")).collect();
    assert_eq!(dos_lines.len(), host_lines.len(), "{text}");
    assert_eq!(dos_lines, host_lines, "frame hashes, DOS vs host");
    let report = Report::parse(text.as_bytes());
    assert_eq!(report.get("score"), session.world.score.to_string());
    assert!(session.world.score > 0, "the walk picks up treasure");
    assert_eq!(report.get("stack_canary"), "intact", "{text}");
}

#[test]
fn one_enemy_past_the_limit_is_refused_by_the_game_and_the_self_test() {
    let pack = one_enemy_past(&full_pack());
    let message = magic_rays::pack::PackError::TooMany(Capacity::Enemies).message();
    assert!(message.contains("150"), "{message}");
    for args in ["/play WALK.DEM", "/shot"] {
        let outcome = run_with_pack(&pack, args);
        assert_eq!(
            outcome.exit_code, BAD_PACK,
            "MAGICRAY {args}: {}",
            outcome.stdout
        );
        assert_eq!(outcome.stdout.trim_end(), format!("MAGICRAY: {message}"));
    }
    let outcome = run_with_pack(&pack, "/selftest");
    assert_eq!(outcome.exit_code, SELF_TEST_FAILED, "{}", outcome.stdout);
    let report = Report::parse(common::file(&outcome, "SELFTEST.TXT"));
    assert_eq!(report.get("game_sections"), "bad", "{}", report.text);
    assert_eq!(report.get("game_sections_error"), message);
    assert_eq!(report.get("result"), "fail");
}
