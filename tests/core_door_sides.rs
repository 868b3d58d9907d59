//! A closed door reads the same way from both sides, as a wall's faces do: seen from either
//! side, the door's texture runs left to right across the screen, never mirrored.

mod core_support;

use core_support::{Pattern, TestTextures, map_from_rows};
use magic_rays::camera::{Camera, Vector};
use magic_rays::fixed::Fixed;
use magic_rays::map::Map;
use magic_rays::mock_vga::MockVga;
use magic_rays::raycast::{Hit, MAX_DISTANCE, cast_ray_among};
use magic_rays::render::walls::draw_walls;
use magic_rays::screen::WIDTH;
use magic_rays::things::{DoorOrientation, SpriteKind};
use magic_rays::trig;
use magic_rays::view::VIEW_HEIGHT;
use magic_rays::world::{Art, World};

const ART: Art = Art {
    door: 5,
    locked: 6,
    jamb: Some(7),
    sprites: [(0, 1); SpriteKind::COUNT],
};

/// A corridor along y = 2 with a door cell at (4, 2): its slab runs north-south.
const WEST_EAST_CORRIDOR: &[&[u8]] = &[
    b"111111111",
    b"111111111",
    b"1.......1",
    b"111111111",
    b"111111111",
];

/// A corridor along x = 2 with a door cell at (2, 4): its slab runs west-east.
const NORTH_SOUTH_CORRIDOR: &[&[u8]] = &[
    b"11111", b"11111", b"11.11", b"11.11", b"11.11", b"11.11", b"11.11", b"11111", b"11111",
];

fn tenths(value: i32) -> Fixed {
    Fixed::from_ratio(value, 10)
}

/// A corridor with a closed door in its middle cell, and the two cameras three tiles either
/// side of the slab, each facing it: (map, world, near side, far side).
fn door_between_cameras(orientation: DoorOrientation) -> (Map, World, Camera, Camera) {
    let (rows, cell, near, far) = match orientation {
        DoorOrientation::NorthSouth => (
            WEST_EAST_CORRIDOR,
            (4, 2),
            Camera::new(tenths(15), tenths(25), 0),
            Camera::new(tenths(75), tenths(25), trig::HALF_TURN),
        ),
        DoorOrientation::WestEast => (
            NORTH_SOUTH_CORRIDOR,
            (2, 4),
            Camera::new(tenths(25), tenths(15), trig::QUARTER_TURN),
            Camera::new(tenths(25), tenths(75), 3 * trig::QUARTER_TURN),
        ),
    };
    let map = map_from_rows(rows);
    let mut world = World::new(ART);
    assert!(world.add_door(cell.0, cell.1, orientation, None, Fixed::ZERO));
    (map, world, near, far)
}

/// The view's columns that show the door (its slab is exactly three tiles from the camera),
/// each as its pixels top to bottom.
fn door_columns(map: &Map, world: &World, camera: &Camera) -> Vec<(usize, Vec<u8>)> {
    // Texture columns, texture indices and the row halves all show in the test pattern.
    let textures = TestTextures::new(Pattern::ColumnsAndRows, false);
    let mut vga = Box::new(MockVga::new());
    let depth = draw_walls(&mut *vga, map, world, camera, &textures);
    (0..WIDTH)
        .filter(|&x| depth[x] == Fixed::from_int(3))
        .map(|x| {
            let pixels = (0..VIEW_HEIGHT).map(|y| vga.pixel(x as u16, y)).collect();
            (x, pixels)
        })
        .collect()
}

#[test]
fn a_closed_door_shows_the_same_picture_from_both_sides() {
    for orientation in [DoorOrientation::NorthSouth, DoorOrientation::WestEast] {
        let (map, world, near, far) = door_between_cameras(orientation);
        let from_near = door_columns(&map, &world, &near);
        let from_far = door_columns(&map, &world, &far);
        assert!(
            from_near.len() > 60,
            "{orientation:?}: the door covers {} columns",
            from_near.len()
        );
        let mirrored: Vec<_> = from_near.iter().rev().map(|(_, pixels)| pixels).collect();
        let near_pixels: Vec<_> = from_near.iter().map(|(_, pixels)| pixels).collect();
        assert!(
            near_pixels != mirrored,
            "{orientation:?}: the door's picture is its own mirror image; the test cannot tell"
        );
        assert!(
            from_near == from_far,
            "{orientation:?}: the door's far side does not read as its near side"
        );
    }
}

/// The hit of a ray from `origin` straight along `direction`.
fn hit_along(map: &Map, world: &World, origin: Vector, direction: Vector) -> Hit {
    cast_ray_among(map, world, origin, direction, MAX_DISTANCE).expect("the ray meets the door")
}

#[test]
fn a_point_of_a_door_shows_the_texture_columns_the_walls_faces_show_from_its_two_sides() {
    let (map, world, _, _) = door_between_cameras(DoorOrientation::NorthSouth);
    let no_door = World::new(ART);
    let east = Vector {
        x: Fixed::ONE,
        y: Fixed::ZERO,
    };
    let west = Vector {
        x: -Fixed::ONE,
        y: Fixed::ZERO,
    };
    for tenth in 1..10 {
        let y = Fixed(tenths(20).0 + tenths(tenth).0);
        let (west_of_door, east_of_door) =
            (Vector { x: tenths(15), y }, Vector { x: tenths(75), y });
        let from_west = hit_along(&map, &world, west_of_door, east);
        let from_east = hit_along(&map, &world, east_of_door, west);
        assert_eq!((from_west.cell, from_east.cell), (ART.door, ART.door));
        // Without the door the same rays meet the corridor's end walls at the same height
        // along the face: a west face going east, an east face going west.
        let west_face = hit_along(&map, &no_door, west_of_door, east);
        let east_face = hit_along(&map, &no_door, east_of_door, west);
        assert_eq!(
            (from_west.texture_column(), from_east.texture_column()),
            (west_face.texture_column(), east_face.texture_column()),
            "{tenth} tenths along: the door's sides against the walls' faces"
        );
        // Seen from the west the point is `tenth` tenths from the door's left edge; from
        // the east, as far from its right edge (off a texel's edge, column 63 - c).
        let column = from_west.texture_column();
        assert_eq!(column, (tenth * 64 / 10) as u8, "{tenth} tenths along");
        if tenth != 5 {
            assert_eq!(
                from_east.texture_column(),
                63 - column,
                "{tenth} tenths along"
            );
        }
    }
}
