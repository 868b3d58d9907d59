//! The level 1 demo plays through the level: replayed tic by tic through the core from the
//! level's start it picks up the gold key, opens the locked door and uses the exit in its
//! last seconds, and the next level loads. The autopilot remakes it byte for byte from its
//! route, and the default pack carries it as its `DEMO` section.

use magic_rays::controls::Controls;
use magic_rays::demo::{self, Demo};
use magic_rays::fixed::Fixed;
use magic_rays::game::Game;
use magic_rays::map::Map;
use magic_rays::pack::{ByteSource, Pack, PackError, TAG_DEMO};
use magic_rays::things::{Difficulty, Key};
use magic_rays::world::{Art, DoorMotion, World};
use magic_rays_tools::autopilot::{self, Step};
use magic_rays_tools::packer;

/// The demo must end within this many tics of its exit: three seconds.
const ENDING_TICS: u32 = 3 * 70;

fn demo_file() -> Vec<u8> {
    std::fs::read(packer::assets_dir().join("demos").join("level1.dem")).unwrap()
}

/// Level `index` (0-based) of `pack` at its start, as the play loop sets it up.
fn level(pack: &Pack<&[u8]>, index: u16, difficulty: Difficulty) -> (Map, World, Game) {
    let mut map = Map::empty(1, 1).unwrap();
    let info = pack.load_level(index, &mut map).unwrap();
    let mut world = World::new(Art::from_pack(pack).unwrap());
    world.set_difficulty(difficulty);
    world.load(pack, index, info.thing_count).unwrap();
    let game = Game::new(map.start);
    (map, world, game)
}

#[test]
fn the_level_one_demo_finishes_the_level_in_its_last_seconds() {
    let bytes = demo_file();
    let demo = Demo::open(bytes.as_slice()).unwrap();
    assert_eq!(demo.level(), 1);
    let pack_bytes = packer::default_pack_bytes().unwrap();
    let pack = Pack::open(pack_bytes.as_slice()).unwrap();
    let (mut map, mut world, mut game) = level(&pack, 0, demo.difficulty());
    let locked_door = world
        .doors()
        .iter()
        .position(|door| door.lock == Some(Key::Gold))
        .expect("level 1 has a gold-locked door");
    let mut completed_at = None;
    let mut key_at = None;
    let mut locked_door_opened = false;
    for tic in 0..demo.tics() {
        world.update(&mut game, &mut map, &demo.controls(tic), 1);
        if key_at.is_none() && world.keys.has(Key::Gold) {
            key_at = Some(tic);
        }
        locked_door_opened |= world.doors()[locked_door].motion != DoorMotion::Closed;
        if world.level_complete() {
            completed_at = Some(tic);
            break;
        }
    }
    let completed_at = completed_at.expect("the demo completes level 1");
    assert!(
        completed_at + ENDING_TICS >= demo.tics(),
        "completed at tic {completed_at} of {}: the demo should end soon after",
        demo.tics()
    );
    let key_at = key_at.expect("the gold key was picked up");
    assert!(key_at < completed_at);
    assert!(locked_door_opened, "the gold door was opened on the way");
    assert!(world.score > 0, "treasure was picked up on the way");
    assert!(world.push_walls().is_empty(), "the push-wall was pushed");

    // The next level loads and starts afresh.
    assert!(pack.level_count() >= 2);
    world.clear();
    assert!(!world.level_complete());
    let (map2, world2, game2) = level(&pack, 1, Difficulty::Medium);
    assert!(!world2.level_complete());
    assert_eq!(game2.tics, 0);
    assert_eq!(
        (game2.player.x.floor(), game2.player.y.floor()),
        (i32::from(map2.start.x), i32::from(map2.start.y))
    );
}

#[test]
fn the_autopilot_remakes_the_demo_from_its_route() {
    let route_text = std::fs::read_to_string(autopilot::level1_route_path()).unwrap();
    let route = autopilot::parse_route(&route_text).unwrap();
    let flight = autopilot::fly_default(1, Difficulty::Medium, &route).unwrap();
    assert!(flight.completed);
    assert_eq!(
        flight.demo_bytes(1),
        demo_file(),
        "the demo is what the route makes"
    );
}

#[test]
fn the_default_pack_carries_the_demo() {
    let pack_bytes = packer::default_pack_bytes().unwrap();
    let pack = Pack::open(pack_bytes.as_slice()).unwrap();
    let file = demo_file();
    let section = pack.section(TAG_DEMO).unwrap();
    let mut packed = vec![0u8; section.len as usize];
    pack.section_bytes(section).read(0, &mut packed);
    assert_eq!(packed, file);
    let demo = pack.demo().unwrap();
    let from_file = Demo::open(file.as_slice()).unwrap();
    assert_eq!((demo.level(), demo.tics()), (1, from_file.tics()));
    for tic in [0, 1, from_file.tics() / 2, from_file.tics() - 1] {
        assert_eq!(demo.controls(tic), from_file.controls(tic));
    }
    // A section's bytes end with it: reading past its end gives zeros.
    let mut past = [0xAAu8; 4];
    pack.section_bytes(section).read(section.len - 2, &mut past);
    assert_eq!(past[2..], [0, 0]);
    assert_eq!(past[..2], file[file.len() - 2..]);
}

#[test]
fn a_pack_refuses_a_demo_of_a_level_it_lacks() {
    let dir = std::env::temp_dir().join(format!("magic-rays-demo-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("level9.dem");
    let mut bytes = demo::header(9, magic_rays::things::Difficulty::Easy, 1).to_vec();
    bytes.push(0);
    std::fs::write(&path, &bytes).unwrap();
    let mut spec = packer::default_spec().unwrap();
    spec.demo = Some(path.clone());
    let error = packer::build_pack(&spec).unwrap_err();
    assert!(error.contains("level9.dem"), "{error}");
    std::fs::write(&path, b"not a demo").unwrap();
    assert!(packer::build_pack(&spec).is_err());
    std::fs::remove_dir_all(&dir).unwrap();

    // Without one the pack has no DEMO section, and says so.
    spec.demo = None;
    let pack_bytes = packer::build_pack(&spec).unwrap();
    let pack = Pack::open(pack_bytes.as_slice()).unwrap();
    assert_eq!(pack.demo().err(), Some(PackError::MissingSection(TAG_DEMO)));
}

#[test]
fn routes_read_every_kind_of_step_and_refuse_nonsense() {
    let route =
        autopilot::parse_route("# comment\n1.5,2.5 use:3,2  face:90\nwait:7 run walk # end")
            .unwrap();
    assert_eq!(
        route,
        [
            Step::WalkTo(Fixed::from_ratio(3, 2), Fixed::from_ratio(5, 2)),
            Step::Use(3, 2),
            Step::Face(1024),
            Step::Wait(7),
            Step::Run(true),
            Step::Run(false),
        ]
    );
    for bad in ["1.5", "use:1", "wait:x", "jump", "1,2,3", "-1,2"] {
        assert!(autopilot::parse_route(bad).is_err(), "{bad}");
    }
}

#[test]
fn a_route_into_a_wall_or_at_nothing_is_an_error() {
    let pack_bytes = autopilot::pack_for_flying().unwrap();
    let pack = Pack::open(pack_bytes.as_slice()).unwrap();
    // Level 1 starts at (5.5, 4.5) in a hall whose west wall is at x = 0.
    let into_wall = autopilot::fly(
        &pack,
        1,
        Difficulty::Medium,
        &[Step::WalkTo(Fixed::HALF, Fixed::HALF)],
    )
    .map(|flight| flight.controls.len());
    assert!(into_wall.is_err(), "{into_wall:?}");
    let nothing_there = autopilot::fly(&pack, 1, Difficulty::Medium, &[Step::Use(5, 3)]);
    assert!(nothing_there.unwrap_err().contains("nothing to use"));
    // Walking a short way and waiting makes a demo that does not finish the level.
    let stroll = autopilot::fly(
        &pack,
        1,
        Difficulty::Medium,
        &[
            Step::WalkTo(Fixed::from_ratio(15, 2), Fixed::from_ratio(9, 2)),
            Step::Wait(10),
        ],
    )
    .unwrap();
    assert!(!stroll.completed);
    let last = stroll.controls[stroll.controls.len() - 10..].to_vec();
    assert!(last.iter().all(|controls| *controls == Controls::default()));
    assert!(stroll.controls.iter().any(|controls| controls.forward));
}

#[test]
fn every_default_level_has_the_features_and_can_be_finished() {
    use magic_rays::things::{PickupKind, ThingKind};
    let pack_bytes = autopilot::pack_for_flying().unwrap();
    let pack = Pack::open(pack_bytes.as_slice()).unwrap();
    assert!(pack.level_count() >= 3);
    for index in 0..pack.level_count() {
        let level_number = index + 1;
        let mut map = Map::empty(1, 1).unwrap();
        let info = pack.load_level(index, &mut map).unwrap();
        let things: Vec<ThingKind> = (0..info.thing_count)
            .map(|i| pack.thing(index, i).unwrap().kind)
            .collect();
        let has = |test: &dyn Fn(&ThingKind) -> bool| things.iter().any(test);
        assert!(has(&|k| matches!(k, ThingKind::Door { lock: None, .. })));
        assert!(has(&|k| matches!(k, ThingKind::PushWall)));
        assert!(has(&|k| matches!(k, ThingKind::Enemy { .. })));
        assert!(has(&|k| *k == ThingKind::Pickup(PickupKind::Treasure)));
        let lock_and_key = [
            (Key::Gold, PickupKind::KeyGold),
            (Key::Silver, PickupKind::KeySilver),
        ]
        .into_iter()
        .any(|(key, pickup)| {
            has(&|k| matches!(k, ThingKind::Door { lock: Some(l), .. } if *l == key))
                && has(&|k| *k == ThingKind::Pickup(pickup))
        });
        assert!(
            lock_and_key,
            "level {level_number}: a locked door and its key"
        );

        // Finished by a route: level 1's demo route, the others' own.
        let route_file = packer::assets_dir()
            .join("demos")
            .join(format!("level{level_number}.route"));
        let route = autopilot::parse_route(&std::fs::read_to_string(&route_file).unwrap());
        let flight = autopilot::fly(
            &pack,
            level_number as u8,
            Difficulty::Medium,
            &route.unwrap(),
        )
        .unwrap();
        assert!(flight.completed, "level {level_number} is finished");
    }
}

#[test]
fn every_level_is_fought_through_to_its_exit_at_every_difficulty() {
    let pack_bytes = autopilot::pack_for_flying().unwrap();
    let pack = Pack::open(pack_bytes.as_slice()).unwrap();
    for level in 1..=pack.level_count() as u8 {
        let route_file = packer::assets_dir()
            .join("demos")
            .join(format!("level{level}.route"));
        let text = std::fs::read_to_string(route_file).unwrap();
        let route = autopilot::parse_route(&text).unwrap();
        let mut enemies = Vec::new();
        for difficulty in Difficulty::ALL {
            let flight = autopilot::fly(&pack, level, difficulty, &route)
                .unwrap_or_else(|error| panic!("level {level}, {difficulty:?}: {error}"));
            assert!(flight.completed, "level {level}, {difficulty:?}: the exit");
            assert!(
                flight.controls.iter().any(|controls| controls.fire),
                "level {level}, {difficulty:?}: the way there is a fight"
            );
            let mut run = autopilot::Run::start(&pack, level, difficulty).unwrap();
            enemies.push(run.world.enemies().len());
            for controls in &flight.controls {
                run.tic(controls);
            }
            let tally = run.world.tally;
            assert!(tally.kills > 0, "level {level}, {difficulty:?}: {tally:?}");
            assert!(run.world.health > 0);
        }
        assert!(
            enemies.windows(2).all(|pair| pair[0] < pair[1]),
            "level {level}: each difficulty meets more enemies: {enemies:?}"
        );
    }
}
