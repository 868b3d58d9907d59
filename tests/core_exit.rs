//! The exit switch: using it ends the level, nothing else does, and a finished level plays
//! no more tics; the default pack's levels each have an exit that the world recognises.

mod core_support;

use core_support::map_from_rows;
use magic_rays::controls::Controls;
use magic_rays::game::{Game, Player};
use magic_rays::map::{Map, Start};
use magic_rays::pack::Pack;
use magic_rays::things::SpriteKind;
use magic_rays::trig;
use magic_rays::world::{Art, World};
use magic_rays_tools::packer;

/// The cell value the tests make the exit switch.
const EXIT: u8 = 9;

/// A corridor along y = 1 ending in the exit (9) at x = 6; wall 2 at its west end.
const CORRIDOR: &[&[u8]] = &[b"1111111", b"2.....9", b"1111111"];

const ART: Art = Art {
    door: 5,
    locked: 6,
    jamb: None,
    sprites: [(0, 0); SpriteKind::COUNT],
};

const USE: Controls = Controls {
    use_action: true,
    ..NOTHING
};
const NOTHING: Controls = Controls {
    forward: false,
    backward: false,
    turn_left: false,
    turn_right: false,
    strafe_left: false,
    strafe_right: false,
    run: false,
    use_action: false,
    fire: false,
    weapon: 0,
    quit: false,
};

/// The corridor with the player in cell (x, 1) facing `angle`, and a world whose exit
/// switch is [`EXIT`].
fn corridor(x: u8, angle: u16) -> (Map, World, Game) {
    let map = map_from_rows(CORRIDOR);
    let mut world = World::new(ART);
    world.set_exit_cell(Some(EXIT));
    let game = Game::new(Start { x, y: 1, angle });
    (map, world, game)
}

#[test]
fn using_the_switch_in_front_completes_the_level() {
    let (mut map, mut world, mut game) = corridor(5, 0);
    assert_eq!(map.cell(6, 1), Some(EXIT));
    assert!(!world.level_complete());
    world.update(&mut game, &mut map, &NOTHING, 10);
    assert!(!world.level_complete(), "standing there is not using it");
    world.update(&mut game, &mut map, &USE, 1);
    assert!(world.level_complete());
}

#[test]
fn facing_away_or_another_wall_does_not_complete_it() {
    // Next to the switch but facing south: the wall in front is an ordinary one.
    let (mut map, mut world, mut game) = corridor(5, trig::QUARTER_TURN);
    world.update(&mut game, &mut map, &USE, 1);
    assert!(!world.level_complete());
    // At the west end facing west: wall 2, not the switch.
    let (mut map, mut world, mut game) = corridor(1, trig::HALF_TURN);
    world.update(&mut game, &mut map, &USE, 1);
    assert!(!world.level_complete());
    // Two cells from the switch: it is not in the cell in front.
    let (mut map, mut world, mut game) = corridor(4, 0);
    world.update(&mut game, &mut map, &USE, 1);
    assert!(!world.level_complete());
}

#[test]
fn a_world_without_an_exit_cell_has_no_switch() {
    let (mut map, mut world, mut game) = corridor(5, 0);
    world.set_exit_cell(None);
    world.update(&mut game, &mut map, &USE, 1);
    assert!(!world.level_complete());
    assert_eq!(world.exit_cell(), None);
}

#[test]
fn space_held_from_before_must_be_pressed_again() {
    // Walk up to the switch holding Space: the press came before the switch was in front.
    let (mut map, mut world, mut game) = corridor(3, 0);
    let walk_and_use = Controls {
        forward: true,
        ..USE
    };
    world.update(&mut game, &mut map, &walk_and_use, 70);
    assert_eq!(game.player.x.floor(), 5, "walked up to the switch");
    assert!(!world.level_complete());
    world.update(&mut game, &mut map, &NOTHING, 1);
    world.update(&mut game, &mut map, &USE, 1);
    assert!(world.level_complete());
}

#[test]
fn a_complete_level_plays_no_more_tics() {
    let walk = Controls {
        forward: true,
        ..NOTHING
    };
    // Seven tics in one call: the first uses the switch, the other six are not played.
    let (mut map, mut world, mut game) = corridor(5, 0);
    world.update(&mut game, &mut map, &USE, 7);
    assert!(world.level_complete());
    assert_eq!(game.tics, 1, "only the tic that used the switch was played");
    world.update(&mut game, &mut map, &walk, 30);
    assert_eq!(
        game.player,
        start_at(5),
        "a finished level does not move the player"
    );
    assert_eq!(game.tics, 1);
    // Out of the switch's reach the same seven tics are all played.
    let (mut map, mut world, mut game) = corridor(4, 0);
    world.update(&mut game, &mut map, &USE, 7);
    assert!(!world.level_complete());
    assert_eq!(game.tics, 7);
}

/// The player at the centre of cell (x, 1) facing east.
fn start_at(x: u8) -> Player {
    Player::at_start(Start { x, y: 1, angle: 0 })
}

#[test]
fn clearing_starts_the_level_again_but_keeps_the_switch() {
    let (mut map, mut world, mut game) = corridor(5, 0);
    world.update(&mut game, &mut map, &USE, 1);
    assert!(world.level_complete());
    world.clear();
    assert!(!world.level_complete());
    assert_eq!(world.exit_cell(), Some(EXIT));
}

#[test]
fn every_default_level_has_an_exit_the_loaded_world_knows() {
    let bytes = packer::default_pack_bytes().unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let exit = pack
        .wall_info()
        .unwrap()
        .exit
        .expect("the pack has an exit texture");
    let exit_cell = u8::try_from(exit + 1).unwrap();
    assert!(pack.level_count() >= 3, "at least three levels");
    for level in 0..pack.level_count() {
        let mut map = Map::empty(1, 1).unwrap();
        let info = pack.load_level(level, &mut map).unwrap();
        let mut world = World::new(Art::from_pack(&pack).unwrap());
        world.load(&pack, level, info.thing_count).unwrap();
        assert_eq!(world.exit_cell(), Some(exit_cell), "level {}", level + 1);
        let switches = (0..map.height() as i32)
            .flat_map(|y| (0..map.width() as i32).map(move |x| (x, y)))
            .filter(|&(x, y)| map.cell(x, y) == Some(exit_cell))
            .count();
        assert!(switches >= 1, "level {} has an exit switch", level + 1);
        assert!(!world.level_complete());
    }
}
