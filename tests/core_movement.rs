//! Host tests of the game state: movement speeds in tiles and degrees per second, collision
//! with walls and the grid's edge, sliding, and the exact reproducibility of an update from
//! (start, controls, tics) at any frame rate, which the emulator test of the keyboard relies
//! on.

use magic_rays::controls::{Controls, KeyTable, ScancodeDecoder};
use magic_rays::fixed::Fixed;
use magic_rays::game::{Game, PLAYER_RADIUS, TICS_PER_SECOND, WALK_STEP, WALK_TURN_STEP};
use magic_rays::map::{Map, Start};
use magic_rays::trig::{self, ANGLES, HALF_TURN, QUARTER_TURN};
use magic_rays::world::{Art, World};
use proptest::prelude::*;

/// Plays `tics` tics of `controls` through the game's one update path,
/// [`World::update`], in a world with nothing but the walls of `map` (which it is handed a
/// copy of: such a world never changes its map).
fn update(game: &mut Game, map: &Map, controls: &Controls, tics: u32) {
    World::new(Art::NONE).update(game, &mut map.clone(), controls, tics);
}

/// A map from rows of text: `#` a wall, anything else empty.
fn map_from_rows(rows: &[&str]) -> Map {
    let width = rows[0].len();
    let cells: Vec<u8> = rows
        .iter()
        .flat_map(|row| row.bytes().map(|cell| u8::from(cell == b'#')))
        .collect();
    Map::from_cells(width, rows.len(), &cells).expect("a valid test map")
}

/// A game started at the centre of cell (x, y), facing `angle`.
fn game_at(x: u8, y: u8, angle: u16) -> Game {
    Game::new(Start { x, y, angle })
}

/// Controls with only forward held.
fn forward() -> Controls {
    Controls {
        forward: true,
        ..Controls::default()
    }
}

/// A 12x5 room closed by walls, with a wall column at x = 8 across it.
fn room_with_wall_at_eight() -> Map {
    map_from_rows(&[
        "############",
        "#.......#..#",
        "#.......#..#",
        "#.......#..#",
        "############",
    ])
}

/// A tile count as a fixed-point number of tiles, for comparing distances.
fn tiles(numerator: i32, denominator: i32) -> Fixed {
    Fixed::from_ratio(numerator, denominator)
}

#[test]
fn walking_into_a_wall_stops_at_the_radius_in_every_direction() {
    let map = room_with_wall_at_eight();
    // From the centre of cell (4, 2): the wall faces are at x = 8 and 1, y = 4 and 1.
    let (centre_x, centre_y) = (tiles(9, 2), tiles(5, 2));
    let cases = [
        (0, Fixed::from_int(8) - PLAYER_RADIUS, centre_y),
        (HALF_TURN, Fixed::from_int(1) + PLAYER_RADIUS, centre_y),
        (QUARTER_TURN, centre_x, Fixed::from_int(4) - PLAYER_RADIUS),
        (
            3 * QUARTER_TURN,
            centre_x,
            Fixed::from_int(1) + PLAYER_RADIUS,
        ),
    ];
    for (angle, x, y) in cases {
        let mut game = game_at(4, 2, angle);
        update(&mut game, &map, &forward(), 3 * TICS_PER_SECOND);
        assert_eq!((game.player.x, game.player.y), (x, y), "angle {angle}");
        assert_eq!(game.player.angle, angle);
    }
}

#[test]
fn one_huge_update_does_not_tunnel_through_a_thin_wall() {
    let map = room_with_wall_at_eight();
    let mut game = game_at(1, 2, 0);
    let running = Controls {
        run: true,
        ..forward()
    };
    update(&mut game, &map, &running, 100_000);
    assert_eq!(game.player.x, Fixed::from_int(8) - PLAYER_RADIUS);
    assert_eq!(game.tics, 100_000);
}

#[test]
fn the_edge_of_an_unclosed_map_is_a_wall() {
    let map = map_from_rows(&["....", "....", "...."]);
    let mut game = game_at(1, 1, HALF_TURN);
    update(&mut game, &map, &forward(), 2 * TICS_PER_SECOND);
    assert_eq!(game.player.x, PLAYER_RADIUS);
    game.player.angle = QUARTER_TURN;
    update(&mut game, &map, &forward(), 2 * TICS_PER_SECOND);
    assert_eq!(game.player.y, Fixed::from_int(3) - PLAYER_RADIUS);
}

#[test]
fn walking_into_a_wall_at_thirty_degrees_slides_along_it() {
    // A long open room; the south wall's face is at y = 4.
    let map = map_from_rows(&[
        "####################",
        "#..................#",
        "#..................#",
        "#..................#",
        "####################",
    ]);
    let thirty_degrees = trig::angle_from_degrees_x10000(30_0000);
    let mut game = game_at(2, 2, thirty_degrees);
    let face = Fixed::from_int(4) - PLAYER_RADIUS;
    // sin 30 = 1/2: 1.2 tiles to the face at 2.8 tiles a second takes under a second.
    update(&mut game, &map, &forward(), TICS_PER_SECOND);
    assert_eq!(game.player.y, face);
    let per_tic_along = trig::cos(thirty_degrees).mul(WALK_STEP);
    for _ in 0..TICS_PER_SECOND {
        let before = game.player;
        update(&mut game, &map, &forward(), 1);
        assert_eq!(game.player.y, face);
        assert_eq!(game.player.x, before.x + per_tic_along);
    }
    // Along the wall at 5.6076 x cos 30 = 4.8563 tiles a second (Wolfenstein 3D's walk).
    assert!((per_tic_along.0 * TICS_PER_SECOND as i32 - tiles(48563, 10000).0).abs() < 100);
}

#[test]
fn walking_diagonally_into_an_inner_corner_stops_against_both_faces() {
    let map = map_from_rows(&["#####", "#...#", "#...#", "#...#", "#####"]);
    let mut game = game_at(2, 2, QUARTER_TURN / 2);
    update(&mut game, &map, &forward(), 2 * TICS_PER_SECOND);
    assert_eq!(game.player.x, Fixed::from_int(4) - PLAYER_RADIUS);
    assert_eq!(game.player.y, Fixed::from_int(4) - PLAYER_RADIUS);
}

#[test]
fn a_second_of_walking_covers_5_6_tiles_and_running_11_2() {
    let map = map_from_rows(&[
        "###################",
        "#.................#",
        "###################",
    ]);
    let mut walker = game_at(1, 1, 0);
    // Wolfenstein 3D's 5250/65536 tile a tic: 5.6076 tiles a second, twice that running.
    update(&mut walker, &map, &forward(), TICS_PER_SECOND);
    let walked = walker.player.x - tiles(3, 2);
    assert!(
        (walked - tiles(56076, 10000)).abs() < tiles(1, 100),
        "{walked:?}"
    );
    let mut runner = game_at(1, 1, 0);
    let running = Controls {
        run: true,
        ..forward()
    };
    update(&mut runner, &map, &running, TICS_PER_SECOND);
    let run = runner.player.x - tiles(3, 2);
    assert!(
        (run - tiles(112152, 10000)).abs() < tiles(1, 100),
        "{run:?}"
    );
    // Backing up is slower, at 3500/65536 tile a tic: 3.7384 tiles a second.
    let mut backer = game_at(17, 1, 0);
    let back = Controls {
        backward: true,
        ..Controls::default()
    };
    update(&mut backer, &map, &back, TICS_PER_SECOND);
    let backed = tiles(35, 2) - backer.player.x;
    assert!(
        (backed - tiles(37384, 10000)).abs() < tiles(1, 100),
        "{backed:?}"
    );
}

#[test]
fn strafing_is_sideways_and_diagonals_are_not_faster() {
    let map = map_from_rows(&["..........", "..........", "..........", ".........."]);
    let strafe_right = Controls {
        strafe_right: true,
        ..Controls::default()
    };
    // Facing east, the right hand points south (y grows southward).
    let mut game = game_at(1, 0, 0);
    update(&mut game, &map, &strafe_right, TICS_PER_SECOND / 2);
    assert_eq!(game.player.x, tiles(3, 2));
    assert!(game.player.y > tiles(1, 2) + Fixed::ONE);
    let diagonal = Controls {
        strafe_right: true,
        ..forward()
    };
    let mut game = game_at(1, 1, 0);
    update(&mut game, &map, &diagonal, TICS_PER_SECOND / 2);
    let (dx, dy) = (game.player.x - tiles(3, 2), game.player.y - tiles(3, 2));
    assert_eq!(dx, dy);
    // Half a second at 5.6076 tiles a second along 45 degrees: 2.8038 / sqrt 2 = 1.9826
    // each way.
    assert!((dx - tiles(19826, 10000)).abs() < tiles(1, 100), "{dx:?}");
}

#[test]
fn turning_speeds_and_full_circles() {
    let map = map_from_rows(&["...", "...", "..."]);
    let right = Controls {
        turn_right: true,
        ..Controls::default()
    };
    let mut game = game_at(1, 1, 100);
    update(&mut game, &map, &right, TICS_PER_SECOND);
    // Wolfenstein 3D's 1.75 degrees a tic, 122.5 degrees (1393.8 fine steps) a second: whole
    // fine steps per tic allow an error of half a step a tic, 35 steps or 3 degrees a second;
    // the nearest whole step does better.
    let turned = i32::from(game.player.angle) - 100;
    assert!(
        (turned - 1394).abs() <= 23,
        "{turned} fine steps, over 2 degrees off"
    );
    assert_eq!((game.player.x, game.player.y), (tiles(3, 2), tiles(3, 2)));

    // A whole number of fine steps per tic: ANGLES tics are a whole number of full turns.
    let mut circling = game_at(1, 1, 100);
    update(&mut circling, &map, &right, u32::from(ANGLES));
    assert_eq!(circling.player.angle, 100);
    let left_running = Controls {
        turn_left: true,
        run: true,
        ..Controls::default()
    };
    update(&mut circling, &map, &left_running, u32::from(ANGLES));
    assert_eq!(circling.player.angle, 100);

    // Left undoes right, across the wrap at angle 0.
    let left = Controls {
        turn_left: true,
        ..Controls::default()
    };
    let mut there_and_back = game_at(1, 1, 5);
    update(&mut there_and_back, &map, &left, 10);
    assert_eq!(
        there_and_back.player.angle,
        ANGLES + 5 - 10 * WALK_TURN_STEP
    );
    update(&mut there_and_back, &map, &right, 10);
    assert_eq!(there_and_back.player.angle, 5);
}

#[test]
fn the_same_keys_for_the_same_time_give_the_same_state_at_10_35_and_70_fps() {
    let map = room_with_wall_at_eight();
    let keys = Controls {
        turn_right: true,
        ..forward()
    };
    let two_seconds = 2 * TICS_PER_SECOND;
    let play = |tics_per_frame: u32| {
        let mut game = game_at(2, 2, 0);
        for _ in 0..two_seconds / tics_per_frame {
            update(&mut game, &map, &keys, tics_per_frame);
        }
        game
    };
    let at_70_fps = play(1);
    assert_eq!(at_70_fps.tics, two_seconds);
    assert_eq!(play(2), at_70_fps);
    assert_eq!(play(7), at_70_fps);
    // The walk went somewhere (it is not trivially equal).
    assert_ne!(at_70_fps.player, game_at(2, 2, 0).player);
}

#[test]
fn keys_through_the_decoder_drive_the_game() {
    // The emulator test's script: hold the grey Right arrow, then the grey Up arrow, then Esc.
    let map = map_from_rows(&["........", "........", "........", "........", "........"]);
    let mut decoder = ScancodeDecoder::new();
    let mut keys = KeyTable::new();
    let mut game = game_at(1, 0, 0);
    let mut press = |bytes: &[u8], keys: &mut KeyTable| {
        for &byte in bytes {
            if let Some(event) = decoder.feed(byte) {
                keys.apply(event);
            }
        }
    };
    // Each frame takes its controls and then forgets the presses it latched, as the play
    // loop does.
    press(&[0xE0, 0x4D], &mut keys);
    update(&mut game, &map, &Controls::from_keys(&keys), 51);
    keys.end_frame();
    press(&[0xE0, 0xCD, 0xE0, 0x48], &mut keys);
    update(&mut game, &map, &Controls::from_keys(&keys), 35);
    keys.end_frame();
    press(&[0xE0, 0xC8, 0x01], &mut keys);
    let last = Controls::from_keys(&keys);
    assert!(last.quit);
    assert_eq!(last.to_bytes(), [0, 0]);
    // 51 tics of turning right is about 90 degrees, toward the south ...
    assert_eq!(game.player.angle, 51 * WALK_TURN_STEP);
    // ... and half a second of walking then covers about 2.8 tiles southward.
    assert!((game.player.y - tiles(330, 100)).abs() < tiles(5, 100));
    assert!((game.player.x - tiles(3, 2)).abs() < tiles(5, 100));
    assert_eq!(game.tics, 86);
}

/// Whether the player's square, centred at (x, y), overlaps a wall cell or reaches beyond
/// the grid: checked cell by cell with the open square `(x - r, x + r) x (y - r, y + r)`.
fn overlaps_a_wall(map: &Map, x: Fixed, y: Fixed) -> bool {
    let r = PLAYER_RADIUS.0;
    let one = Fixed::ONE.0;
    let (width, height) = (map.width() as i32, map.height() as i32);
    if x.0 - r < 0 || y.0 - r < 0 || x.0 + r > width * one || y.0 + r > height * one {
        return true;
    }
    (0..height).any(|row| {
        (0..width).any(|column| {
            map.is_wall(column, row)
                && x.0 - r < (column + 1) * one
                && x.0 + r > column * one
                && y.0 - r < (row + 1) * one
                && y.0 + r > row * one
        })
    })
}

/// A random 8x8 grid, unclosed, with the start cell (3, 3) kept empty.
fn random_map() -> impl Strategy<Value = Map> {
    proptest::collection::vec(prop::bool::weighted(0.3), 64).prop_map(|walls| {
        let mut cells: Vec<u8> = walls.into_iter().map(u8::from).collect();
        cells[3 * 8 + 3] = 0;
        Map::from_cells(8, 8, &cells).expect("an 8x8 map")
    })
}

/// Random stretches of play: a controls byte and a number of tics.
fn random_play() -> impl Strategy<Value = Vec<(u8, u32)>> {
    proptest::collection::vec((any::<u8>(), 1u32..40), 1..60)
}

proptest! {
    #[test]
    fn the_player_never_overlaps_a_wall(
        map in random_map(),
        angle in 0..ANGLES,
        play in random_play(),
    ) {
        let mut game = game_at(3, 3, angle);
        for (byte, tics) in play {
            update(&mut game, &map, &Controls::from_bytes([byte, 0]), tics);
            prop_assert!(
                !overlaps_a_wall(&map, game.player.x, game.player.y),
                "inside a wall at {:?}",
                game.player
            );
            prop_assert!(game.player.angle < ANGLES);
        }
    }

    #[test]
    fn how_tics_are_split_into_frames_does_not_matter(
        map in random_map(),
        play in random_play(),
        frame in 1u32..8,
    ) {
        let mut whole = game_at(3, 3, 0);
        let mut in_frames = game_at(3, 3, 0);
        for (byte, tics) in play {
            let controls = Controls::from_bytes([byte, 0]);
            update(&mut whole, &map, &controls, tics);
            let mut left = tics;
            while left > 0 {
                let this_frame = left.min(frame);
                update(&mut in_frames, &map, &controls, this_frame);
                left -= this_frame;
            }
        }
        prop_assert_eq!(whole, in_frames);
    }
}
