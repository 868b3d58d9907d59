//! The fight's rules on the host: hit chances and damage by distance against the numbers the
//! code's docs give, sight and noise through doors, a guard opening a door to chase, the
//! knife's reach, death and a new start, the tally, and two properties over random play (no
//! enemy in a wall or a shut door; the same controls give the same fight).

mod core_support;

use core_support::map_from_rows;
use magic_rays::controls::Controls;
use magic_rays::fixed::Fixed;
use magic_rays::game::{Game, Player};
use magic_rays::map::{EMPTY, Map, Start};
use magic_rays::pack::Pack;
use magic_rays::session::{DEATH_TICS, Input, Phase, START_LIVES, Session};
use magic_rays::things::{Difficulty, DoorOrientation, EnemyKind, Facing, Thing, ThingKind};
use magic_rays::trig;
use magic_rays::world::enemies::State;
use magic_rays::world::fighting::{enemy_damage, enemy_hit_chance, gun_damage};
use magic_rays::world::{Art, DoorMotion, Enemy, Tally, Weapon, World};
use proptest::prelude::*;

fn tenths(n: i32) -> Fixed {
    Fixed(n * Fixed::ONE.0 / 10)
}

/// Two rooms, west (columns 1..=4) and east (6..=9), joined by a door in cell (5, 2).
const TWO_ROOMS: &[&[u8]] = &[
    b"11111111111",
    b"1....1....1",
    b"1.........1",
    b"1....1....1",
    b"11111111111",
];

fn two_rooms(door_open: bool) -> (Map, World) {
    let map = map_from_rows(TWO_ROOMS);
    let mut world = World::new(Art::NONE);
    let open = if door_open { Fixed::ONE } else { Fixed::ZERO };
    assert!(world.add_door(5, 2, DoorOrientation::NorthSouth, None, open));
    (map, world)
}

fn player_at(x: Fixed, y: Fixed, angle: u16) -> Player {
    Player { x, y, angle }
}

#[test]
fn hit_chances_and_damage_follow_the_documented_numbers() {
    // An enemy's shot: 256 - 16 d seen, 256 - 8 d unseen, from 160 while running.
    assert_eq!(enemy_hit_chance(0, true, false), 256);
    assert_eq!(enemy_hit_chance(5, true, false), 176);
    assert_eq!(enemy_hit_chance(5, false, false), 216);
    assert_eq!(enemy_hit_chance(5, true, true), 80);
    assert!(
        enemy_hit_chance(16, true, false) <= 0,
        "never hits from 16 cells"
    );
    // Its damage: roll / 4 within 2 cells, / 8 within 4, / 16 beyond; a quarter on easy.
    assert_eq!(enemy_damage(200, 1, Difficulty::Medium), 50);
    assert_eq!(enemy_damage(200, 3, Difficulty::Hardest), 25);
    assert_eq!(enemy_damage(200, 9, Difficulty::Hard), 12);
    assert_eq!(enemy_damage(200, 1, Difficulty::Easy), 12);
    // The player's gun: / 4 within 2, / 6 within 4, then a miss when roll / 12 < distance.
    assert_eq!(gun_damage(200, 1), Some(50));
    assert_eq!(gun_damage(200, 3), Some(33));
    assert_eq!(
        gun_damage(200, 16),
        Some(33),
        "200 / 12 = 16 is not below 16"
    );
    assert_eq!(gun_damage(200, 17), None);
    // The elite aims as if two thirds as far.
    assert_eq!(EnemyKind::Elite.aim_distance(9), 6);
    assert_eq!(EnemyKind::Guard.aim_distance(9), 9);
}

#[test]
fn a_closed_door_hides_the_player_and_an_open_one_does_not() {
    let guard = Enemy::new(
        EnemyKind::Guard,
        tenths(85),
        tenths(25),
        trig::HALF_TURN,
        false,
    );
    let player = player_at(tenths(15), tenths(25), 0);
    let (map, shut) = two_rooms(false);
    assert!(!guard.sees(&map, &shut, &player));
    let (map, open) = two_rooms(true);
    assert!(guard.sees(&map, &open, &player));
    // Facing away it does not see him, open door or not.
    let turned = Enemy { angle: 0, ..guard };
    assert!(!turned.sees(&map, &open, &player));
}

/// Plays `tics` tics of `controls` with the player standing where `game` puts him.
fn play(world: &mut World, game: &mut Game, map: &mut Map, controls: Controls, tics: u32) {
    for _ in 0..tics {
        world.update(game, map, &controls, 1);
    }
}

fn game_at(x: u8, y: u8, angle: u16) -> Game {
    Game::new(Start { x, y, angle })
}

/// Fires the pistol once (a press, then the attack's frames with the key released).
fn fire_once(world: &mut World, game: &mut Game, map: &mut Map) {
    let fire = Controls {
        fire: true,
        ..Controls::default()
    };
    play(world, game, map, fire, 1);
    play(world, game, map, Controls::default(), 30);
}

#[test]
fn a_shot_is_heard_through_open_doors_and_not_through_shut_ones() {
    for (open, heard) in [(false, false), (true, true)] {
        let (mut map, mut world) = two_rooms(open);
        // Facing away from the door, in the east room; the player fires at a west wall.
        world.add_enemy(Enemy::new(
            EnemyKind::Guard,
            tenths(85),
            tenths(15),
            0,
            false,
        ));
        let mut game = game_at(2, 2, trig::HALF_TURN);
        fire_once(&mut world, &mut game, &mut map);
        assert_eq!(world.enemies()[0].noticed, heard, "door open: {open}");
    }
    // The cells a noise reaches: both rooms through the open door, one through a shut one.
    let (map, shut) = two_rooms(false);
    let heard = shut.heard_from(&map, 2, 2);
    assert!(heard.contains(4, 1) && !heard.contains(5, 2) && !heard.contains(6, 2));
    let (map, open) = two_rooms(true);
    let heard = open.heard_from(&map, 2, 2);
    assert!(heard.contains(5, 2) && heard.contains(9, 3));
    assert_eq!(heard.len(), 4 * 3 * 2 + 1);
}

#[test]
fn the_knife_is_silent_and_reaches_a_tile_and_a_half() {
    // A guard facing away, 1.2 tiles ahead of the player: stabbed until it is hurt.
    let map_rows: &[&[u8]] = &[b"1111111", b"1.....1", b"1111111"];
    let mut map = map_from_rows(map_rows);
    let mut world = World::new(Art::NONE);
    world.add_enemy(Enemy::new(
        EnemyKind::Guard,
        tenths(27),
        tenths(15),
        0,
        false,
    ));
    let mut game = game_at(1, 1, 0);
    let knife = Controls {
        weapon: 1,
        ..Controls::default()
    };
    play(&mut world, &mut game, &mut map, knife, 1);
    assert_eq!(world.arsenal.current(), Weapon::Knife);
    let before = world.arsenal.ammo();
    for _ in 0..4 {
        fire_once(&mut world, &mut game, &mut map);
    }
    let guard = world.enemies()[0];
    assert!(guard.hit_points < EnemyKind::Guard.hit_points() || !guard.is_alive());
    assert_eq!(world.arsenal.ammo(), before, "the knife uses no rounds");
    // 2.5 tiles away it is out of reach.
    let mut world = World::new(Art::NONE);
    world.add_enemy(Enemy::new(
        EnemyKind::Guard,
        tenths(40),
        tenths(15),
        0,
        false,
    ));
    let mut game = game_at(1, 1, 0);
    play(&mut world, &mut game, &mut map, knife, 1);
    for _ in 0..4 {
        fire_once(&mut world, &mut game, &mut map);
    }
    let guard = world.enemies()[0];
    assert_eq!(guard.hit_points, EnemyKind::Guard.hit_points());
    assert!(!guard.noticed, "the knife makes no noise");
}

#[test]
fn a_pistol_shot_hurts_or_kills_the_guard_in_the_sights_and_uses_a_round() {
    let map_rows: &[&[u8]] = &[b"111111111", b"1.......1", b"111111111"];
    let mut map = map_from_rows(map_rows);
    let mut world = World::new(Art::NONE);
    world.add_enemy(Enemy::new(
        EnemyKind::Guard,
        tenths(45),
        tenths(15),
        0,
        false,
    ));
    let mut game = game_at(1, 1, 0);
    fire_once(&mut world, &mut game, &mut map);
    assert_eq!(world.arsenal.ammo(), 7);
    let guard = world.enemies()[0];
    assert!(guard.noticed);
    assert!(guard.hit_points < EnemyKind::Guard.hit_points());
    // Shot until it dies: its points, a clip where it fell, a kill in the tally.
    for _ in 0..6 {
        fire_once(&mut world, &mut game, &mut map);
    }
    let guard = world.enemies()[0];
    assert_eq!(guard.state, State::Dead);
    assert_eq!(world.score, EnemyKind::Guard.score());
    assert_eq!(world.tally.kills, 1);
    assert!(world.props().iter().any(|prop| prop.dropped));
}

#[test]
fn a_chasing_guard_opens_a_door_on_its_way() {
    let (mut map, mut world) = two_rooms(false);
    let mut guard = Enemy::new(
        EnemyKind::Guard,
        tenths(85),
        tenths(25),
        trig::HALF_TURN,
        false,
    );
    guard.notice(1);
    world.add_enemy(guard);
    // The player waits in the west room, out of the door's line.
    let mut game = game_at(2, 1, 0);
    let mut opened = false;
    for _ in 0..600 {
        play(&mut world, &mut game, &mut map, Controls::default(), 1);
        opened |= world.doors()[0].motion != DoorMotion::Closed;
        if world.enemies()[0].x < tenths(50) {
            break;
        }
    }
    assert!(opened, "the guard opened the door");
    assert!(
        world.enemies()[0].x < tenths(50),
        "the guard came through: {:?}",
        world.enemies()[0]
    );
    // A locked door it does not open.
    let map_rows = TWO_ROOMS;
    let mut map = map_from_rows(map_rows);
    let mut world = World::new(Art::NONE);
    let lock = Some(magic_rays::things::Key::Gold);
    assert!(world.add_door(5, 2, DoorOrientation::NorthSouth, lock, Fixed::ZERO));
    world.add_enemy(guard);
    let mut game = game_at(2, 1, 0);
    play(&mut world, &mut game, &mut map, Controls::default(), 600);
    assert_eq!(world.doors()[0].motion, DoorMotion::Closed);
    assert!(world.enemies()[0].x > tenths(50));
}

/// The default pack (its levels, art and demo).
fn default_pack() -> Vec<u8> {
    magic_rays_tools::packer::default_pack_bytes().expect("the default pack builds")
}

#[test]
fn death_starts_the_level_again_with_what_the_player_had_then_until_the_lives_run_out() {
    let bytes = default_pack();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let mut map = Map::empty(1, 1).unwrap();
    let mut session = Session::new(&pack, &mut map).unwrap();
    session.start_game(&pack, &mut map, 1).unwrap();
    let start = session.game.player;
    let frame = |session: &mut Session, map: &mut Map, tics: u32| {
        let input = Input {
            tics,
            ..Input::default()
        };
        session
            .frame(
                &pack,
                map,
                Option::<&magic_rays::demo::Demo<&[u8]>>::None,
                &input,
            )
            .unwrap()
    };
    for lives in (0..START_LIVES).rev() {
        // Walk a little, take a few rounds' worth of score, then die.
        session.world.score = 1234;
        session.world.arsenal.add_ammo(20);
        let forward = Input {
            tics: 30,
            controls: Controls {
                forward: true,
                ..Controls::default()
            },
            ..Input::default()
        };
        session
            .frame(
                &pack,
                &mut map,
                Option::<&magic_rays::demo::Demo<&[u8]>>::None,
                &forward,
            )
            .unwrap();
        session.world.hurt_player(255);
        frame(&mut session, &mut map, 1);
        assert_eq!(session.phase(), Phase::Died);
        frame(&mut session, &mut map, DEATH_TICS);
        assert_eq!(session.phase(), Phase::Playing);
        assert_eq!(session.lives(), lives);
        assert_eq!(session.game.player, start, "back at the level's start");
        assert_eq!(session.world.score, 0, "the score the level started with");
        assert_eq!(session.world.health, 100);
        assert_eq!(session.world.arsenal.ammo(), 8);
    }
    session.world.hurt_player(255);
    frame(&mut session, &mut map, 1);
    frame(&mut session, &mut map, DEATH_TICS);
    assert_eq!(session.phase(), Phase::GameOver);
}

#[test]
fn the_tally_counts_kills_secrets_and_treasure_at_the_chosen_difficulty() {
    assert_eq!(Tally::percent(0, 0), 100);
    assert_eq!(Tally::percent(1, 3), 33);
    assert_eq!(Tally::percent(2, 3), 66);
    assert_eq!(Tally::percent(3, 3), 100);
    let enemy = |from_difficulty| Thing {
        x: 2,
        y: 2,
        kind: ThingKind::Enemy {
            kind: EnemyKind::Guard,
            facing: Facing::East,
            patrol: false,
            from_difficulty,
        },
    };
    for (difficulty, expected) in [
        (Difficulty::Easy, 1),
        (Difficulty::Medium, 2),
        (Difficulty::Hard, 3),
        (Difficulty::Hardest, 3),
    ] {
        let mut world = World::new(Art::NONE);
        world.set_difficulty(difficulty);
        for from in [Difficulty::Easy, Difficulty::Medium, Difficulty::Hard] {
            world.add_thing(&enemy(from)).unwrap();
        }
        world
            .add_thing(&Thing {
                x: 3,
                y: 3,
                kind: ThingKind::PushWall,
            })
            .unwrap();
        assert_eq!(world.enemies().len(), expected, "{difficulty:?}");
        assert_eq!(world.tally.kill_total, expected as u16);
        assert_eq!(world.tally.secret_total, 1);
    }
}

/// Random stretches of play: the eight movement bits, fire, a weapon key, and tics.
fn stretches() -> impl Strategy<Value = Vec<(u8, bool, u8, u32)>> {
    proptest::collection::vec((any::<u8>(), any::<bool>(), 0u8..=4, 1u32..40), 1..40)
}

/// Level 1 of the default pack at the hardest difficulty, with lots of ammunition.
fn level_one(pack: &Pack<&[u8]>) -> (Map, World, Game) {
    let mut map = Map::empty(1, 1).unwrap();
    let info = pack.load_level(0, &mut map).unwrap();
    let mut world = World::new(Art::from_pack(pack).unwrap());
    world.set_difficulty(Difficulty::Hardest);
    world.load(pack, 0, info.thing_count).unwrap();
    world.arsenal.add_weapon(Weapon::ChainGun);
    world.arsenal.add_ammo(99);
    let game = Game::new(map.start);
    (map, world, game)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn no_enemy_ever_stands_in_a_wall_or_a_shut_door(stretches in stretches()) {
        let bytes = default_pack();
        let pack = Pack::open(bytes.as_slice()).unwrap();
        let (mut map, mut world, mut game) = level_one(&pack);
        for (byte, fire, weapon, tics) in stretches {
            let controls = Controls { fire, weapon, ..Controls::from_bytes([byte, 0]) };
            for _ in 0..tics {
                world.update(&mut game, &mut map, &controls, 1);
                for enemy in world.enemies().iter().filter(|enemy| enemy.is_alive()) {
                    let (x, y) = enemy.cell();
                    prop_assert_eq!(map.cell(x, y), Some(EMPTY), "{:?}", enemy);
                    if let Some(door) = world.door_index(x, y) {
                        prop_assert_ne!(world.doors()[door].motion, DoorMotion::Closed);
                    }
                }
            }
        }
    }

    #[test]
    fn the_same_controls_give_the_same_fight(stretches in stretches()) {
        let bytes = default_pack();
        let pack = Pack::open(bytes.as_slice()).unwrap();
        let mut runs = Vec::new();
        for _ in 0..2 {
            let (mut map, mut world, mut game) = level_one(&pack);
            for &(byte, fire, weapon, tics) in &stretches {
                let controls = Controls { fire, weapon, ..Controls::from_bytes([byte, 0]) };
                world.update(&mut game, &mut map, &controls, tics);
            }
            runs.push(format!("{game:?} {world:?}"));
        }
        prop_assert_eq!(&runs[0], &runs[1]);
    }
}

#[test]
fn the_title_demo_ends_with_a_tally_and_its_bonus() {
    let bytes = default_pack();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let demo = pack.demo().unwrap();
    let mut map = Map::empty(1, 1).unwrap();
    let mut session = Session::new(&pack, &mut map).unwrap();
    session.start_demo(&pack, &mut map, &demo, true).unwrap();
    let mut kills = 0;
    while session.phase() == Phase::Demo {
        let input = Input {
            tics: 1,
            ..Input::default()
        };
        session.frame(&pack, &mut map, Some(&demo), &input).unwrap();
        kills = session
            .world
            .enemies()
            .iter()
            .filter(|enemy| !enemy.is_alive())
            .count();
    }
    assert_eq!(session.phase(), Phase::LevelComplete);
    let (tally, bonus) = session.last_tally();
    assert_eq!(usize::from(tally.kills), kills);
    assert!(tally.kills > 0 && tally.treasures > 0);
    assert_eq!(tally.par_seconds, 90, "level 1's par is 1:30");
    let seconds = session.game.tics / 70;
    assert!(seconds < 90, "the demo beats the par");
    let perfect = [
        (tally.kills, tally.kill_total),
        (tally.secrets, tally.secret_total),
        (tally.treasures, tally.treasure_total),
    ]
    .iter()
    .filter(|(done, total)| done == total)
    .count() as u32;
    assert_eq!(bonus, 10_000 * perfect + 500 * (90 - seconds));
}
