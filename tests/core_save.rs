//! Saved games on the host: a game saved at tic T and loaded into another session plays on
//! frame for frame as the uninterrupted run does (at several tics of the level-1 demo,
//! mid-fight, with a push-wall sliding, on level 2); every refused file (another version,
//! cut, a flipped byte, other levels, forged contents) is refused with its message and
//! leaves the session exactly as it was; a save, a load and a save again give the same
//! bytes (a property test).

use std::sync::OnceLock;

use magic_rays::controls::Controls;
use magic_rays::demo::Demo;
use magic_rays::fixed::Fixed;
use magic_rays::hash::fnv1a;
use magic_rays::hud::{self, HudArt};
use magic_rays::map::{MAX_SIDE, Map};
use magic_rays::mock_vga::MockVga;
use magic_rays::pack::{Pack, PackTextures};
use magic_rays::save::{self, HEADER_LEN, LevelsId, MAX_SAVE_BYTES, SaveError, SlotName};
use magic_rays::session::{Input, Phase, Session};
use magic_rays::things::{DoorOrientation, EnemyKind, Key, PickupKind};
use magic_rays::world::enemies::State;
use magic_rays::world::{Arsenal, Enemy, MAX_DOORS, MAX_ENEMIES, MAX_PROPS, PropKind, Weapon};
use magic_rays_tools::packer;
use proptest::prelude::*;

fn pack_bytes() -> &'static [u8] {
    static BYTES: OnceLock<Vec<u8>> = OnceLock::new();
    BYTES.get_or_init(|| packer::default_pack_bytes().expect("the default pack builds"))
}

fn demo_bytes() -> &'static [u8] {
    static BYTES: OnceLock<Vec<u8>> = OnceLock::new();
    BYTES.get_or_init(|| {
        std::fs::read(packer::assets_dir().join("demos/level1.dem")).expect("the level-1 demo")
    })
}

fn pack() -> Pack<&'static [u8]> {
    Pack::open(pack_bytes()).expect("the default pack opens")
}

fn demo() -> Demo<&'static [u8]> {
    Demo::open(demo_bytes()).expect("the level-1 demo opens")
}

fn levels() -> LevelsId {
    LevelsId::of_pack(&pack()).expect("the pack has levels")
}

/// A session at the title of the default pack, as the game starts, and its map.
fn title() -> (Map, Session) {
    let mut map = Map::empty(1, 1).unwrap();
    let session = Session::new(&pack(), &mut map).unwrap();
    (map, session)
}

/// A session playing the demo's level at its difficulty, as the player, from its start.
fn playing_the_demo() -> (Map, Session) {
    let (mut map, mut session) = title();
    let demo = demo();
    session.set_difficulty(demo.difficulty());
    session.start_game(&pack(), &mut map, demo.level()).unwrap();
    (map, session)
}

/// One frame of one tic with `controls`.
fn one_tic(controls: Controls) -> Input {
    Input {
        controls,
        tics: 1,
        ..Input::default()
    }
}

/// Everything the session and the map hold, as text.
fn state(session: &Session, map: &Map) -> String {
    format!("{session:?}\n{map:?}")
}

/// Draws whole frames (view, messages and status bar) into the mock VGA and hashes them.
struct Frames {
    pack: Pack<&'static [u8]>,
    art: HudArt,
    vga: Box<MockVga>,
}

impl Frames {
    fn new() -> Self {
        let pack = pack();
        let mut art = HudArt::new();
        pack.load_hud(&mut art).unwrap();
        Self {
            pack,
            art,
            vga: Box::new(MockVga::new()),
        }
    }

    fn hash(&mut self, session: &Session, map: &Map) -> u32 {
        let textures = PackTextures::new(&self.pack).unwrap();
        session.draw(&mut *self.vga, map, &textures, &self.art);
        hud::draw_status_bar(&mut *self.vga, &session.status(), &self.art);
        self.vga.hash()
    }
}

/// What a run shows from some tic of the demo on: each frame's hash and sound, and the
/// state at the end.
#[derive(Debug, PartialEq)]
struct Run {
    frames: Vec<(u32, Option<magic_rays::sound::Effect>)>,
    end: String,
}

/// Plays the demo's tics from `tic` on, one a frame, until its level ends or its tics do.
fn play_on(session: &mut Session, map: &mut Map, tic: u32, frames: &mut Frames) -> Run {
    let demo = demo();
    let mut shown = Vec::new();
    for tic in tic..demo.tics() {
        if session.phase() != Phase::Playing {
            break;
        }
        let outcome = session
            .frame(
                &pack(),
                map,
                None::<&Demo<&[u8]>>,
                &one_tic(demo.controls(tic)),
            )
            .unwrap();
        shown.push((frames.hash(session, map), outcome.sound));
    }
    Run {
        frames: shown,
        end: state(session, map),
    }
}

/// A game saved before the frame of one tic of the uninterrupted run, with the state then.
struct Snapshot {
    tic: u32,
    file: Vec<u8>,
    state: String,
}

/// The interesting tics of the demo, found by playing it: the first tic of a fight (an
/// enemy coming for the player, another falling, the player's weapon mid-attack), the tic
/// halfway through the first push-wall's slide, and the level's last tic.
struct Moments {
    fight: u32,
    sliding: u32,
    last: u32,
}

fn moments() -> &'static Moments {
    static MOMENTS: OnceLock<Moments> = OnceLock::new();
    MOMENTS.get_or_init(|| {
        let (mut map, mut session) = playing_the_demo();
        let demo = demo();
        let (mut fight, mut slide_start, mut sliding) = (None, None, None);
        let mut tic = 0;
        while tic < demo.tics() && session.phase() == Phase::Playing {
            let enemies = session.world.enemies();
            let coming = enemies.iter().any(|enemy| {
                enemy.is_alive()
                    && enemy.is_fighting()
                    && matches!(
                        enemy.state,
                        State::Chase | State::Aim { .. } | State::Fire { .. }
                    )
            });
            let falling = enemies
                .iter()
                .any(|enemy| matches!(enemy.state, State::Dying(_)));
            if fight.is_none() && coming && falling && session.world.arsenal.frame() > 0 {
                fight = Some(tic);
            }
            if session.world.sliding_corner().is_some() {
                let start = *slide_start.get_or_insert(tic);
                if sliding.is_none() && tic - start == 16 {
                    sliding = Some(tic);
                }
            }
            session
                .frame(
                    &pack(),
                    &mut map,
                    None::<&Demo<&[u8]>>,
                    &one_tic(demo.controls(tic)),
                )
                .unwrap();
            tic += 1;
        }
        Moments {
            fight: fight.expect("the demo fights"),
            sliding: sliding.expect("the demo pushes a wall"),
            last: tic - 1,
        }
    })
}

/// The uninterrupted run of the demo from its start, and games saved on the way at the
/// tics the tests resume from.
fn reference() -> &'static (Run, Vec<Snapshot>) {
    static REFERENCE: OnceLock<(Run, Vec<Snapshot>)> = OnceLock::new();
    REFERENCE.get_or_init(|| {
        let moments = moments();
        let mut save_at = [
            0,
            1,
            700,
            1500,
            moments.fight,
            moments.sliding,
            moments.last,
        ];
        save_at.sort_unstable();
        let (mut map, mut session) = playing_the_demo();
        let demo = demo();
        let levels = levels();
        let mut frames = Frames::new();
        let mut snapshots = Vec::new();
        let mut shown = Vec::new();
        for tic in 0..demo.tics() {
            if session.phase() != Phase::Playing {
                break;
            }
            if save_at.contains(&tic) {
                let mut file = vec![0; MAX_SAVE_BYTES];
                let name = SlotName::new(format!("AT TIC {tic}").as_bytes()).unwrap();
                let len = session
                    .save_game(&map, &levels, &name, &mut file)
                    .expect("saving while playing");
                file.truncate(len);
                snapshots.push(Snapshot {
                    tic,
                    file,
                    state: state(&session, &map),
                });
            }
            let outcome = session
                .frame(
                    &pack(),
                    &mut map,
                    None::<&Demo<&[u8]>>,
                    &one_tic(demo.controls(tic)),
                )
                .unwrap();
            shown.push((frames.hash(&session, &map), outcome.sound));
        }
        assert_ne!(
            session.phase(),
            Phase::Playing,
            "the demo finishes its level"
        );
        let run = Run {
            frames: shown,
            end: state(&session, &map),
        };
        (run, snapshots)
    })
}

fn snapshot(tic: u32) -> &'static Snapshot {
    reference()
        .1
        .iter()
        .find(|snapshot| snapshot.tic == tic)
        .expect("a game saved at that tic")
}

/// Loads the game saved at `tic` into a session at the title and plays the rest of the
/// demo: the state loaded is the one saved, and the frames and the end are the
/// uninterrupted run's.
fn resumes_as_the_uninterrupted_run(tic: u32) {
    let (run, _) = reference();
    let snapshot = snapshot(tic);
    let (mut map, mut session) = title();
    let name = session
        .load_game(&mut map, &levels(), &snapshot.file)
        .unwrap_or_else(|e| panic!("the game saved at tic {tic} loads: {}", e.message()));
    assert_eq!(name.as_bytes(), format!("AT TIC {tic}").as_bytes());
    assert!(
        state(&session, &map) == snapshot.state,
        "the state loaded at tic {tic} is not the state saved"
    );
    let resumed = play_on(&mut session, &mut map, tic, &mut Frames::new());
    let expected = &run.frames[tic as usize..];
    if let Some(first) = (0..expected.len()).find(|&i| resumed.frames.get(i) != expected.get(i)) {
        panic!(
            "resumed at tic {tic}: frame of tic {} differs: {:?} against {:?}",
            tic as usize + first,
            resumed.frames.get(first),
            expected[first]
        );
    }
    assert_eq!(resumed.frames.len(), expected.len(), "resumed at tic {tic}");
    assert!(
        resumed.end == run.end,
        "resumed at tic {tic}: the end state differs"
    );
}

#[test]
fn games_saved_at_several_tics_play_on_as_the_uninterrupted_run() {
    let moments = moments();
    for tic in [0, 1500, moments.last] {
        resumes_as_the_uninterrupted_run(tic);
    }
}

#[test]
fn a_game_saved_mid_fight_plays_on_as_the_uninterrupted_run() {
    let tic = moments().fight;
    let (mut map, mut session) = title();
    session
        .load_game(&mut map, &levels(), &snapshot(tic).file)
        .unwrap();
    let enemies = session.world.enemies();
    assert!(
        enemies
            .iter()
            .any(|enemy| enemy.is_fighting() && enemy.state == State::Chase),
        "an enemy chases the player at tic {tic}"
    );
    assert!(
        enemies
            .iter()
            .any(|enemy| matches!(enemy.state, State::Dying(_))),
        "an enemy falls at tic {tic}"
    );
    assert_ne!(
        session.world.arsenal.frame(),
        0,
        "the player attacks at tic {tic}"
    );
    resumes_as_the_uninterrupted_run(tic);
}

#[test]
fn a_game_saved_while_a_push_wall_slides_plays_on_as_the_uninterrupted_run() {
    let tic = moments().sliding;
    let (mut map, mut session) = title();
    session
        .load_game(&mut map, &levels(), &snapshot(tic).file)
        .unwrap();
    assert!(
        session.world.sliding_corner().is_some(),
        "a push-wall slides at tic {tic}"
    );
    resumes_as_the_uninterrupted_run(tic);
}

#[test]
fn a_game_saved_on_level_two_loads_level_two_with_what_was_carried() {
    let (mut map, mut session) = playing_the_demo();
    let demo = demo();
    for tic in 0..demo.tics() {
        session
            .frame(
                &pack(),
                &mut map,
                None::<&Demo<&[u8]>>,
                &one_tic(demo.controls(tic)),
            )
            .unwrap();
    }
    assert_eq!(session.phase(), Phase::LevelComplete);
    assert!(session.next_level(&pack(), &mut map).unwrap());
    let walk = Controls {
        forward: true,
        turn_left: true,
        ..Controls::default()
    };
    for _ in 0..90 {
        session
            .frame(&pack(), &mut map, None::<&Demo<&[u8]>>, &one_tic(walk))
            .unwrap();
    }
    let mut file = vec![0; MAX_SAVE_BYTES];
    let name = SlotName::new(b"COURTYARD").unwrap();
    let len = session
        .save_game(&map, &levels(), &name, &mut file)
        .unwrap();
    let file = &file[..len];
    assert_eq!(save::read_header(file, &levels()).unwrap().level, 2);
    let (mut loaded_map, mut loaded) = title();
    loaded.load_game(&mut loaded_map, &levels(), file).unwrap();
    assert_eq!(loaded.level(), 2);
    assert!(loaded.world.score > 0, "the score of level 1 came along");
    // The arrays' slots past level 2's things still hold level 1's in the session that
    // played it, and its last tally is level 1's: what is compared is what level 2 holds.
    assert_eq!(in_play(&loaded, &loaded_map), in_play(&session, &map));
    // A death on level 2 starts level 2 again, with what was carried into it.
    for session in [&mut session, &mut loaded] {
        session.world.health = 1;
        session.world.hurt_player(5);
    }
    let (mut frames, mut other_frames) = (Frames::new(), Frames::new());
    for _ in 0..200 {
        let input = one_tic(Controls::default());
        session
            .frame(&pack(), &mut map, None::<&Demo<&[u8]>>, &input)
            .unwrap();
        loaded
            .frame(&pack(), &mut loaded_map, None::<&Demo<&[u8]>>, &input)
            .unwrap();
        assert_eq!(
            frames.hash(&session, &map),
            other_frames.hash(&loaded, &loaded_map)
        );
    }
    assert_eq!(loaded.phase(), Phase::Playing);
    assert_eq!(loaded.level(), 2);
    assert_eq!(in_play(&loaded, &loaded_map), in_play(&session, &map));
}

/// What a level in play holds, as the public view of the session shows it, and the session
/// saved again (which has the rest: the dice, the cells enemies hold, what was carried).
fn in_play(session: &Session, map: &Map) -> String {
    let world = &session.world;
    let mut file = vec![0; MAX_SAVE_BYTES];
    let name = SlotName::EMPTY;
    let len = session.save_game(map, &levels(), &name, &mut file).unwrap();
    format!(
        "{:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?}\n{map:?}\n{:?}",
        session.phase(),
        session.lives(),
        session.status(),
        session.game,
        session.seen,
        world.doors(),
        world.props(),
        world.enemies(),
        world.push_walls(),
        (
            world.tally,
            world.arsenal,
            world.sliding_corner(),
            world.events()
        ),
        &file[..len]
    )
}

/// Recomputes a file's checksum after a change, as a forger would.
fn sealed(mut file: Vec<u8>) -> Vec<u8> {
    let len = file.len();
    file[6..10].copy_from_slice(&(len as u32).to_le_bytes());
    let checksum = fnv1a(&file[..len - 4]);
    file[len - 4..].copy_from_slice(&checksum.to_le_bytes());
    file
}

/// A session in the middle of its own game (the demo loaded at tic 700), which a refused
/// file must leave as it is.
fn busy_session() -> (Map, Session) {
    let (mut map, mut session) = title();
    session
        .load_game(&mut map, &levels(), &snapshot(700).file)
        .unwrap();
    (map, session)
}

/// Loads `file` into `session`, expecting `refusal`, and checks nothing changed.
fn refused(
    session: &mut Session,
    map: &mut Map,
    levels: &LevelsId,
    file: &[u8],
    refusal: SaveError,
    what: &str,
) {
    let before = state(session, map);
    let result = session.load_game(map, levels, file);
    assert_eq!(result, Err(refusal), "{what}");
    assert!(
        state(session, map) == before,
        "{what}: the refused file changed the session"
    );
}

#[test]
fn refused_files_say_why_and_change_nothing() {
    let file = &snapshot(moments().fight).file;
    let levels = levels();
    let (mut map, mut session) = busy_session();

    let mut other_version = file.clone();
    other_version[4] = 2;
    refused(
        &mut session,
        &mut map,
        &levels,
        &other_version,
        SaveError::OtherVersion,
        "version 2",
    );
    assert_eq!(
        SaveError::OtherVersion.message(),
        "SAVED BY ANOTHER VERSION"
    );
    // Another version is told as such even if its layout differs from here on.
    refused(
        &mut session,
        &mut map,
        &levels,
        &sealed(other_version),
        SaveError::OtherVersion,
        "version 2, sealed",
    );

    for len in [
        0,
        1,
        3,
        4,
        5,
        6,
        HEADER_LEN,
        HEADER_LEN + 3,
        file.len() / 2,
        file.len() - 4,
        file.len() - 1,
    ] {
        refused(
            &mut session,
            &mut map,
            &levels,
            &file[..len],
            SaveError::CutShort,
            &format!("cut to {len} bytes"),
        );
    }
    assert_eq!(SaveError::CutShort.message(), "FILE CUT SHORT");

    let mut other_levels = levels;
    other_levels.count += 1;
    refused(
        &mut session,
        &mut map,
        &other_levels,
        file,
        SaveError::OtherLevels,
        "a pack with one more level",
    );
    let mut one_less = file.clone();
    one_less[10] -= 1;
    refused(
        &mut session,
        &mut map,
        &levels,
        &sealed(one_less),
        SaveError::OtherLevels,
        "saved with one level less",
    );
    let mut other_fingerprint = levels;
    other_fingerprint.fingerprint ^= 1;
    refused(
        &mut session,
        &mut map,
        &other_fingerprint,
        file,
        SaveError::OtherLevels,
        "other levels, as many",
    );
    assert_eq!(SaveError::OtherLevels.message(), "SAVED FOR OTHER LEVELS");

    refused(
        &mut session,
        &mut map,
        &levels,
        b"MZ not a saved game at all, a program",
        SaveError::NotASave,
        "a program",
    );
    let mut longer = file.clone();
    longer.push(0);
    refused(
        &mut session,
        &mut map,
        &levels,
        &longer,
        SaveError::Damaged,
        "a byte too many",
    );
    assert_eq!(SaveError::Damaged.message(), "FILE DAMAGED");

    // Every byte flipped in turn, in two ways.
    for position in 0..file.len() {
        for flip in [0x01, 0xff] {
            let mut damaged = file.clone();
            damaged[position] ^= flip;
            let before = state(&session, &map);
            let result = session.load_game(&mut map, &levels, &damaged);
            let Err(error) = result else {
                panic!("byte {position} flipped with {flip:#x} was not noticed");
            };
            assert!(!error.message().is_empty());
            assert!(
                state(&session, &map) == before,
                "byte {position} flipped: the refused file changed the session"
            );
        }
    }
}

#[test]
fn forged_contents_are_refused_without_a_change() {
    let file = &snapshot(moments().sliding).file;
    let levels = levels();
    let (mut map, mut session) = busy_session();
    let body = HEADER_LEN..file.len() - 4;
    // A body cut short, or with a byte to spare, under a right checksum.
    for cut in [1, 2, 100, body.len() - 1, body.len()] {
        let mut forged = file[..file.len() - 4 - cut].to_vec();
        forged.extend([0; 4]);
        refused(
            &mut session,
            &mut map,
            &levels,
            &sealed(forged),
            SaveError::Damaged,
            &format!("body cut by {cut}"),
        );
    }
    let mut spare = file[..file.len() - 4].to_vec();
    spare.extend([0; 5]);
    refused(
        &mut session,
        &mut map,
        &levels,
        &sealed(spare),
        SaveError::Damaged,
        "a byte to spare",
    );
    // Each byte of the body made 0xff under a right checksum: what is refused leaves the
    // session as it was; the bytes where 0xff makes no sense (counts, codes) are refused.
    let mut refusals = 0;
    for position in body {
        let mut forged = file.clone();
        forged[position] = 0xff;
        let forged = sealed(forged);
        let before = state(&session, &map);
        match session.load_game(&mut map, &levels, &forged) {
            Ok(_) => {
                // A value the game can hold (a position, a score): put the busy game back.
                (map, session) = busy_session();
            }
            Err(error) => {
                assert_eq!(error, SaveError::Damaged, "byte {position}");
                assert!(
                    state(&session, &map) == before,
                    "byte {position}: the session changed"
                );
                refusals += 1;
            }
        }
    }
    assert!(refusals > 100, "only {refusals} forged bytes were refused");
}

#[test]
fn saving_is_for_play_and_for_a_buffer_big_enough() {
    let (map, session) = title();
    let levels = levels();
    let name = SlotName::new(b"TITLE").unwrap();
    let mut out = vec![0x5a; MAX_SAVE_BYTES];
    assert_eq!(
        session.save_game(&map, &levels, &name, &mut out),
        Err(SaveError::NotPlaying)
    );
    assert_eq!(SaveError::NotPlaying.message(), "SAVE ONLY WHILE PLAYING");
    let (map, session) = playing_the_demo();
    let len = session.save_game(&map, &levels, &name, &mut out).unwrap();
    let mut small = vec![0; len - 1];
    assert_eq!(
        session.save_game(&map, &levels, &name, &mut small),
        Err(SaveError::NoRoom)
    );
    assert_eq!(
        session.save_game(&map, &levels, &name, &mut out[..len]),
        Ok(len)
    );
    let header = save::read_header(&out[..len], &levels).unwrap();
    assert_eq!((header.level, header.name), (1, name));
}

#[test]
fn saves_are_small() {
    let sizes: Vec<usize> = reference().1.iter().map(|s| s.file.len()).collect();
    eprintln!("level-1 saves: {sizes:?} bytes; the largest possible: {MAX_SAVE_BYTES}");
    assert!(sizes.iter().all(|&len| len < 1300));
    assert_eq!(MAX_SAVE_BYTES, 14_268);
}

#[test]
fn the_fullest_level_saves_in_max_save_bytes_exactly() {
    let (mut map, mut session) = playing_the_demo();
    map.reset(MAX_SIDE, MAX_SIDE).unwrap();
    for y in 0..MAX_SIDE {
        for x in 0..MAX_SIDE {
            map.set(x, y, 1 + (x % 7) as u8);
        }
    }
    // Room for a push-wall at (0, 0) to slide east.
    map.set(1, 0, 0);
    map.set(2, 0, 0);
    let world = &mut session.world;
    world.clear();
    let centre = |cell: usize| Fixed(Fixed::from_int(cell as i32).0 + Fixed::HALF.0);
    for x in 0..MAX_DOORS {
        assert!(world.add_door(
            x as u8,
            10,
            DoorOrientation::WestEast,
            Some(Key::Silver),
            Fixed::HALF
        ));
    }
    for index in 0..MAX_PROPS {
        let kind = PropKind::Pickup(PickupKind::Treasure);
        assert!(world.add_prop(centre(index % 64), centre(20 + index / 64), kind));
    }
    // Enemies down the east column and along the south row: the cells they hold span the
    // whole grid.
    for index in 0..MAX_ENEMIES {
        let (x, y) = if index < 64 {
            (63, index)
        } else {
            (index - 64, 63)
        };
        let mut enemy = Enemy::new(EnemyKind::Elite, centre(x), centre(y), 0, false);
        enemy.target = Some((x as u8, y as u8));
        assert!(world.add_enemy(enemy));
    }
    for y in 0..MAX_SIDE as u8 {
        for x in 0..MAX_SIDE as u8 {
            assert!(world.add_push_wall(x, y));
        }
    }
    let player = session.game.player;
    assert!(world.push(&mut map, 0, 0, (1, 0)));
    world.tic(&mut map, &player);
    for y in 0..MAX_SIDE as i32 {
        for x in 0..MAX_SIDE as i32 {
            session.seen.mark(x, y);
        }
    }
    let mut file = vec![0; MAX_SAVE_BYTES + 1];
    let len = session
        .save_game(
            &map,
            &levels(),
            &SlotName::new(&[b'~'; 23]).unwrap(),
            &mut file,
        )
        .unwrap();
    assert_eq!(len, MAX_SAVE_BYTES);
    let (mut loaded_map, mut loaded) = title();
    loaded
        .load_game(&mut loaded_map, &levels(), &file[..len])
        .unwrap();
    // (The session's record of the last tic's sounds is of the world before it was filled
    // by hand; the loaded one's is of the world: the rest must be the same.)
    let held = |session: &Session, map: &Map| {
        let (world, game, seen) = (&session.world, &session.game, &session.seen);
        format!("{world:?}\n{game:?}\n{seen:?}\n{map:?}")
    };
    assert!(held(&loaded, &loaded_map) == held(&session, &map));
}

#[test]
fn arsenals_come_back_from_their_bytes_and_nothing_else_does() {
    let mut arsenal = Arsenal::new();
    arsenal.add_weapon(Weapon::ChainGun);
    arsenal.tic(true, 0);
    arsenal.tic(true, 0);
    for arsenal in [Arsenal::new(), arsenal] {
        assert_eq!(Arsenal::from_bytes(arsenal.to_bytes()), Some(arsenal));
    }
    let good = arsenal.to_bytes();
    let mut bad = Vec::new();
    for (index, value) in [(0, 0x10), (1, 4), (2, 9), (3, 100), (4, 5), (6, 2)] {
        let mut bytes = good;
        bytes[index] = value;
        bad.push(bytes);
    }
    // Mid-attack with no tics left of the frame.
    let mut bytes = good;
    bytes[5] = 0;
    bad.push(bytes);
    for bytes in bad {
        assert_eq!(Arsenal::from_bytes(bytes), None, "{bytes:?}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// From any of the saved tics, played on with random controls and saved under any
    /// name: loading that file and saving again gives the very same bytes.
    #[test]
    fn save_load_save_gives_the_same_bytes(
        start in 0usize..7,
        controls in proptest::collection::vec(any::<[u8; 2]>(), 0..150),
        name in "[ -~]{0,23}",
    ) {
        let snapshots = &reference().1;
        let levels = levels();
        let (mut map, mut session) = title();
        session.load_game(&mut map, &levels, &snapshots[start % snapshots.len()].file).unwrap();
        for bytes in controls {
            if session.phase() != Phase::Playing {
                break;
            }
            let input = one_tic(Controls::from_bytes(bytes));
            session.frame(&pack(), &mut map, None::<&Demo<&[u8]>>, &input).unwrap();
        }
        prop_assume!(session.phase() == Phase::Playing);
        let name = SlotName::new(name.as_bytes()).unwrap();
        let mut first = vec![0; MAX_SAVE_BYTES];
        let len = session.save_game(&map, &levels, &name, &mut first).unwrap();
        first.truncate(len);
        let (mut loaded_map, mut loaded) = title();
        let loaded_name = loaded.load_game(&mut loaded_map, &levels, &first).unwrap();
        prop_assert_eq!(loaded_name, name);
        let mut second = vec![0; MAX_SAVE_BYTES];
        let len = loaded.save_game(&loaded_map, &levels, &name, &mut second).unwrap();
        second.truncate(len);
        prop_assert_eq!(first, second);
    }
}
