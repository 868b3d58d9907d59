//! The DDA on its own: exact distances on axis-parallel rays, faces, corners it must not
//! slip through, rays that leave the map, and texture columns that read the right way.

mod core_support;

use core_support::{ROOM, map_from_rows};
use magic_rays::camera::Vector;
use magic_rays::fixed::Fixed;
use magic_rays::map::Map;
use magic_rays::raycast::{Face, Hit, MAX_DISTANCE, cast_ray};

fn at(x: Fixed, y: Fixed) -> Vector {
    Vector { x, y }
}

fn tiles(numerator: i32, denominator: i32) -> Fixed {
    Fixed::from_ratio(numerator, denominator)
}

fn cast(map: &Map, origin: Vector, direction: Vector) -> Option<Hit> {
    cast_ray(map, origin, direction, MAX_DISTANCE)
}

#[test]
fn axis_parallel_rays_from_a_grid_line_hit_at_exact_distances() {
    let map = map_from_rows(ROOM);
    // On the grid line y = 6, in the middle of a cell in x.
    let origin = at(tiles(17, 2), Fixed::from_int(6));
    let (one, zero) = (Fixed::ONE, Fixed::ZERO);
    let east = cast(&map, origin, at(one, zero)).expect("the east wall");
    assert_eq!((east.cell_x, east.cell_y, east.face), (11, 6, Face::West));
    assert_eq!(east.distance, tiles(5, 2));
    assert_eq!(east.wall_x, Fixed::ZERO);
    let west = cast(&map, origin, at(-one, zero)).expect("the west wall");
    assert_eq!((west.cell_x, west.face), (0, Face::East));
    assert_eq!(west.distance, tiles(15, 2));
    // Moving north from y = 6 exactly: the first crossing is at t = 0, into row 5.
    let north = cast(&map, origin, at(zero, -one)).expect("the north wall");
    assert_eq!(
        (north.cell_x, north.cell_y, north.face),
        (8, 0, Face::South)
    );
    assert_eq!(north.distance, Fixed::from_int(5));
    assert_eq!(north.wall_x, Fixed::HALF);
    let south = cast(&map, origin, at(zero, one)).expect("the south wall");
    assert_eq!((south.cell_y, south.face), (11, Face::North));
    assert_eq!(south.distance, Fixed::from_int(5));
}

#[test]
fn distance_is_measured_in_units_of_the_direction() {
    let map = map_from_rows(ROOM);
    let origin = at(tiles(17, 2), Fixed::from_int(6));
    // A direction twice as long reaches the wall at half the t.
    let hit = cast(&map, origin, at(Fixed::from_int(2), Fixed::ZERO)).unwrap();
    assert_eq!(hit.distance, tiles(5, 4));
}

#[test]
fn a_ray_through_a_corner_between_two_walls_is_stopped() {
    // Walls at (2,1) and (1,2) touch at the point (2,2); the ray from (1.5,1.5) along (1,1)
    // runs exactly through that point and must hit one of them, not reach (2,2).
    let map = map_from_rows(&[b".....", b"..1..", b".1...", b".....", b"....."]);
    let hit = cast(
        &map,
        at(tiles(3, 2), tiles(3, 2)),
        at(Fixed::ONE, Fixed::ONE),
    )
    .unwrap();
    assert!(
        matches!((hit.cell_x, hit.cell_y), (2, 1) | (1, 2)),
        "{hit:?}"
    );
    assert_eq!(hit.distance, Fixed::HALF);
    // Rays a hair to either side of the diagonal hit too.
    for nudge in [-3, -1, 1, 3] {
        let direction = at(Fixed::ONE, Fixed(Fixed::ONE.0 + nudge));
        let hit = cast(&map, at(tiles(3, 2), tiles(3, 2)), direction).unwrap();
        assert!(
            matches!((hit.cell_x, hit.cell_y), (2, 1) | (1, 2)),
            "{hit:?}"
        );
    }
}

#[test]
fn rays_that_leave_an_open_map_end_without_a_hit() {
    let map = map_from_rows(&[b"....", b"....", b"....", b"...."]);
    let origin = at(tiles(3, 2), tiles(5, 2));
    for direction in [
        at(Fixed::ONE, Fixed::ZERO),
        at(Fixed::ZERO, -Fixed::ONE),
        at(Fixed(1), Fixed::ONE),
        at(-Fixed::ONE, Fixed(-1)),
        at(tiles(3, 7), tiles(-2, 9)),
    ] {
        assert_eq!(cast(&map, origin, direction), None, "{direction:?}");
    }
}

#[test]
fn degenerate_rays_end_without_a_hit() {
    let map = map_from_rows(ROOM);
    let inside = at(tiles(17, 2), Fixed::from_int(6));
    assert_eq!(cast(&map, inside, at(Fixed::ZERO, Fixed::ZERO)), None);
    let outside = at(Fixed::from_int(-3), Fixed::from_int(6));
    assert_eq!(cast(&map, outside, at(Fixed::ONE, Fixed::ZERO)), None);
}

#[test]
fn the_maximum_distance_cuts_a_ray_short() {
    let map = map_from_rows(ROOM);
    let origin = at(tiles(17, 2), Fixed::from_int(6));
    let east = at(Fixed::ONE, Fixed::ZERO);
    assert!(cast_ray(&map, origin, east, tiles(5, 2)).is_some());
    assert_eq!(cast_ray(&map, origin, east, tiles(9, 4)), None);
}

#[test]
fn a_block_shows_the_same_texture_column_from_every_side() {
    // A single block at (5,5); four viewers 2.5 tiles away, each with the block a little to
    // their right, look straight at it. Each sees the point 3/16 from the face's left edge.
    let mut rows = [[b'.'; 11]; 11];
    rows[5][5] = b'1';
    let rows: Vec<&[u8]> = rows.iter().map(|row| &row[..]).collect();
    let map = map_from_rows(&rows);
    let (near, far) = (tiles(5, 2), tiles(17, 2));
    let (left, right) = (tiles(5 * 16 + 3, 16), tiles(6 * 16 - 3, 16));
    let (one, zero) = (Fixed::ONE, Fixed::ZERO);
    let views = [
        // Facing east (left is north), facing west (left is south), facing south (left is
        // east), facing north (left is west).
        (at(near, left), at(one, zero), Face::West),
        (at(far, right), at(-one, zero), Face::East),
        (at(right, near), at(zero, one), Face::North),
        (at(left, far), at(zero, -one), Face::South),
    ];
    for (origin, direction, face) in views {
        let hit = cast(&map, origin, direction).unwrap();
        assert_eq!(hit.face, face);
        assert_eq!(hit.distance, tiles(5, 2));
        assert_eq!(hit.texture_column(), 12, "{face:?}: 3/16 of 64 texels");
    }
}
