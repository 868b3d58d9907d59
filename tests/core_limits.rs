//! Limits that long play reaches: counters that wrap, and very low frame rates.

use magic_rays::controls::Controls;
use magic_rays::fixed::Fixed;
use magic_rays::game::{Game, PLAYER_RADIUS, TICS_PER_SECOND, tics_since};
use magic_rays::map::{Map, Start};
use magic_rays::world::{Art, World};

/// Plays `tics` tics of `controls` through the game's one update path,
/// [`World::update`], in a world with nothing but the walls of `map` (which it is handed a
/// copy of: such a world never changes its map).
fn update(game: &mut Game, map: &Map, controls: &Controls, tics: u32) {
    World::new(Art::NONE).update(game, &mut map.clone(), controls, tics);
}

/// A 10x3 corridor running east, walled all round, the player at its west end facing east.
fn corridor() -> (Map, Game) {
    let mut map = Map::empty(10, 3).unwrap();
    for x in 0..10 {
        map.set(x, 0, 1);
        map.set(x, 2, 1);
    }
    map.set(0, 1, 1);
    map.set(9, 1, 1);
    let game = Game::new(Start {
        x: 1,
        y: 1,
        angle: 0,
    });
    (map, game)
}

fn forward() -> Controls {
    Controls {
        forward: true,
        ..Controls::default()
    }
}

#[test]
fn timer_readings_across_the_wrap_give_the_tics_between() {
    assert_eq!(tics_since(10, 17), 7);
    assert_eq!(tics_since(u32::MAX - 2, 4), 7, "across the 32-bit wrap");
    assert_eq!(tics_since(5, 5), 0);
}

#[test]
fn the_game_tic_count_wraps_without_harm() {
    let (map, mut game) = corridor();
    game.tics = u32::MAX - 3;
    update(&mut game, &map, &forward(), 10);
    assert_eq!(game.tics, 6);
    let (_, mut fresh) = corridor();
    update(&mut fresh, &map, &forward(), 10);
    assert_eq!(
        game.player, fresh.player,
        "the wrap changes nothing of the play"
    );
}

#[test]
fn at_five_frames_a_second_walking_still_stops_at_the_wall() {
    let (map, mut slow) = corridor();
    let (_, mut fast) = corridor();
    let tics_per_frame = TICS_PER_SECOND / 5;
    for _ in 0..5 * 10 {
        update(&mut slow, &map, &forward(), tics_per_frame);
        assert!(
            slow.player.x <= Fixed::from_int(9) - PLAYER_RADIUS,
            "never inside the wall"
        );
    }
    for _ in 0..TICS_PER_SECOND * 10 {
        update(&mut fast, &map, &forward(), 1);
    }
    assert_eq!(
        slow.player.x,
        Fixed::from_int(9) - PLAYER_RADIUS,
        "flush with the east wall"
    );
    assert_eq!(
        slow.player, fast.player,
        "the same place as at 70 frames a second"
    );
}
