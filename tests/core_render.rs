//! Whole frames from the renderer, checked against geometry worked out independently here
//! (in floating point, which the core itself never uses): wall heights, mirror images,
//! turns, seams, close walls, the status bar and the depth buffer.

mod core_support;

use core_support::{
    CEILING, FLOOR, Pattern, ROOM, SHADE_OFFSET, TestTextures, map_from_rows, vga_filled, wall_rows,
};
use magic_rays::camera::{Camera, PLANE_LENGTH};
use magic_rays::fixed::Fixed;
use magic_rays::map::Map;
use magic_rays::mock_vga::MockVga;
use magic_rays::raycast::{self, Face};
use magic_rays::render::walls::{MIN_DISTANCE, column_ray};
use magic_rays::render::{draw_frame, draw_frame_with_depth};
use magic_rays::scenes;
use magic_rays::screen::WIDTH;
use magic_rays::trig::{ANGLES, HALF_TURN, QUARTER_TURN};
use magic_rays::view::{HORIZON, VIEW_HEIGHT};

/// Pixels of height of a one-tile wall at distance 1, from its definition: half the width
/// over the plane's half length, divided by mode 13h's pixel aspect of 1.2.
const PROJECTION: f64 = 160.0 / (0.66 * 1.2);

/// A square room whose middle, (5.5, 5.5), is a cell centre, with wall textures placed so
/// that a quarter turn about the middle maps the room onto itself.
const ODD_ROOM: &[&[u8]] = &[
    b"12341214321",
    b"2.........2",
    b"3.........3",
    b"4.........4",
    b"1.........1",
    b"2.........2",
    b"1.........1",
    b"4.........4",
    b"3.........3",
    b"2.........2",
    b"12341214321",
];

fn render(map: &Map, camera: &Camera, textures: &TestTextures) -> Box<MockVga> {
    let mut vga = vga_filled(255);
    draw_frame(&mut *vga, map, camera, textures);
    vga
}

fn tiles(value: f64) -> Fixed {
    Fixed((value * 65536.0).round() as i32)
}

/// The rows a wall of height `height` centred on the horizon covers: those whose centres lie
/// between its edges, clipped to the view.
fn expected_rows(height: f64) -> (f64, f64) {
    let horizon = f64::from(HORIZON);
    let top = (horizon - height / 2.0 - 0.5).ceil();
    let bottom = (horizon + height / 2.0 - 0.5).ceil();
    let view = f64::from(VIEW_HEIGHT);
    (top.clamp(0.0, view), bottom.clamp(0.0, view))
}

#[test]
fn a_flat_wall_has_the_projected_height_in_every_column() {
    let map = map_from_rows(ROOM);
    let textures = TestTextures::new(Pattern::ColumnsAndRows, true);
    for distance in [0.25, 0.5, 1.0, 1.5, 2.5, 4.0, 7.5, 10.0] {
        for degrees in [0.0f64, 20.0, -25.0, 30.0] {
            let angle = (degrees * f64::from(ANGLES) / 360.0).round() as i32;
            let angle = angle.rem_euclid(i32::from(ANGLES)) as u16;
            let camera = Camera::new(tiles(11.0 - distance), tiles(6.0), angle);
            let vga = render(&map, &camera, &textures);
            let theta = f64::from(angle) * std::f64::consts::TAU / f64::from(ANGLES);
            for x in 0..WIDTH as u16 {
                let c = (2.0 * f64::from(x) + 1.0 - WIDTH as f64) / WIDTH as f64;
                let ray_x = theta.cos() - c * 0.66 * theta.sin();
                let ray_y = theta.sin() + c * 0.66 * theta.cos();
                let t = distance / ray_x;
                let y_hit = 6.0 + t * ray_y;
                if !(1.01..=10.99).contains(&y_hit) {
                    continue; // this column sees the north or south wall, or a corner
                }
                let (top, bottom) = expected_rows(PROJECTION / t);
                let (start, end) = wall_rows(&vga, x).expect("a wall in every column");
                assert!(
                    (f64::from(start) - top).abs() <= 1.0 && (f64::from(end) - bottom).abs() <= 1.0,
                    "d {distance}, {degrees} degrees, column {x}: rows {start}..{end}, \
                     expected {top}..{bottom}"
                );
            }
        }
    }
}

#[test]
fn facing_a_wall_squarely_every_column_is_the_same() {
    // Perpendicular distance, not distance from the eye: no fisheye bulge at the edges.
    let map = map_from_rows(ROOM);
    let textures = TestTextures::new(Pattern::Rows, false);
    let vga = render(&map, &Camera::new(tiles(7.0), tiles(6.0), 0), &textures);
    let middle = wall_rows(&vga, 160);
    for x in 0..WIDTH as u16 {
        assert_eq!(wall_rows(&vga, x), middle, "column {x}");
    }
}

#[test]
fn a_symmetric_room_renders_as_its_mirror_image_from_the_mirrored_camera() {
    let scene = scenes::find("room_mirror").expect("the room_mirror scene");
    let mut colours = Map::empty(1, 1).unwrap();
    colours.floor = FLOOR;
    colours.ceiling = CEILING;
    let mut map = Map::empty(1, 1).unwrap();
    let scene_camera = scene.setup(&colours, &mut map);
    // Left-right symmetric textures: a mirror shows the same picture.
    let textures = TestTextures::new(Pattern::IndexAndRows, true);
    let cameras = [
        scene_camera,
        Camera::new(tiles(3.3), tiles(5.1), 100),
        Camera::new(tiles(6.0), tiles(7.5), 3 * QUARTER_TURN),
        Camera::new(tiles(9.87), tiles(1.5), 2000),
    ];
    for camera in cameras {
        let mirrored = Camera::new(
            Fixed::from_int(12) - camera.x,
            camera.y,
            HALF_TURN.wrapping_sub(camera.angle) % ANGLES,
        );
        let vga = render(&map, &camera, &textures);
        let mirror = render(&map, &mirrored, &textures);
        for y in 0..VIEW_HEIGHT {
            for x in 0..WIDTH as u16 {
                assert_eq!(
                    vga.pixel(x, y),
                    mirror.pixel(WIDTH as u16 - 1 - x, y),
                    "{camera:?}: pixel ({x}, {y})"
                );
            }
        }
    }
}

#[test]
fn a_square_room_looks_the_same_after_every_quarter_turn_about_its_middle() {
    let map = map_from_rows(ODD_ROOM);
    // Unshaded, so that a face seen as north/south after a quarter turn matches the same
    // face seen as east/west before it; the column pattern shows any mirroring mistake.
    let textures = TestTextures::new(Pattern::ColumnsAndRows, false);
    for angle in [0, 37, 300, 512, 777] {
        let first = render(&map, &Camera::new(tiles(5.5), tiles(5.5), angle), &textures);
        for quarter in 1..4 {
            let camera = Camera::new(tiles(5.5), tiles(5.5), angle + quarter * QUARTER_TURN);
            let turned = render(&map, &camera, &textures);
            assert!(
                first.pixels == turned.pixels,
                "angle {angle} and {quarter} quarter turns differ"
            );
        }
    }
}

#[test]
fn a_full_turn_in_fine_steps_returns_the_same_frame() {
    let map = map_from_rows(ROOM);
    let textures = TestTextures::new(Pattern::ColumnsAndRows, true);
    let start = Camera::new(tiles(3.7), tiles(8.2), 123);
    let first = render(&map, &start, &textures).hash();
    let mut camera = start;
    for step in 1..=u32::from(ANGLES) {
        camera = camera.turned(1);
        if step % 256 == 0 && step < u32::from(ANGLES) {
            assert_ne!(
                render(&map, &camera, &textures).hash(),
                first,
                "step {step}"
            );
        }
    }
    assert_eq!(camera, start);
    assert_eq!(render(&map, &camera, &textures).hash(), first);
}

#[test]
fn a_straight_wall_of_many_tiles_has_no_gap_or_seam() {
    let scene = scenes::find("corner_seam").expect("the corner_seam scene");
    let mut colours = Map::empty(1, 1).unwrap();
    colours.floor = FLOOR;
    colours.ceiling = CEILING;
    let mut map = Map::empty(1, 1).unwrap();
    let scene_camera = scene.setup(&colours, &mut map);
    let textures = TestTextures::new(Pattern::ColumnsAndRows, true);
    // The scene's slanted view, a grazing view along the wall, and views from on a grid line.
    let cameras = [
        scene_camera,
        Camera::new(tiles(1.5), tiles(1.3), 4000),
        Camera::new(Fixed::from_int(2), Fixed::from_int(2), 3500),
        Camera::new(tiles(14.0), Fixed::from_int(4), 2600),
    ];
    for camera in cameras {
        let vga = render(&map, &camera, &textures);
        let (dir, plane) = (camera.dir(), camera.plane());
        let eye = (
            f64::from(camera.x.0) / 65536.0,
            f64::from(camera.y.0) / 65536.0,
        );
        let mut last_along = None;
        let mut checked = 0;
        for x in 0..WIDTH as u16 {
            let rows = wall_rows(&vga, x).expect("the room is closed: every column sees a wall");
            let ray = column_ray(dir, plane, x);
            let (ray_x, ray_y) = (f64::from(ray.x.0) / 65536.0, f64::from(ray.y.0) / 65536.0);
            // Where this ray meets the line y = 1, the north wall's face, in floating point.
            let t = (eye.1 - 1.0) / -ray_y;
            let x_hit = eye.0 + t * ray_x;
            let near_a_tile_edge = (x_hit - x_hit.round()).abs() < 1e-3;
            if ray_y >= 0.0 || !(1.001..=14.999).contains(&x_hit) {
                last_along = None;
                continue;
            }
            let hit = raycast::cast_ray(&map, camera.position(), ray, raycast::MAX_DISTANCE)
                .expect("a hit");
            assert_eq!(
                (hit.face, hit.cell_y),
                (Face::South, 0),
                "{camera:?}: column {x}"
            );
            if !near_a_tile_edge {
                assert_eq!(
                    f64::from(hit.cell_x),
                    x_hit.floor(),
                    "{camera:?}: column {x}"
                );
            }
            let (top, bottom) = expected_rows(PROJECTION / t);
            assert!(
                (f64::from(rows.0) - top).abs() <= 1.0 && (f64::from(rows.1) - bottom).abs() <= 1.0,
                "{camera:?}: column {x} shows rows {rows:?}, expected {top}..{bottom}"
            );
            let along = i64::from(hit.cell_x) * 65536 + i64::from(hit.wall_x.0);
            if let Some(last) = last_along {
                assert!(
                    along >= last,
                    "{camera:?}: column {x} goes back along the wall"
                );
            }
            last_along = Some(along);
            checked += 1;
        }
        assert!(
            checked >= 40,
            "{camera:?} sees only {checked} columns of the north wall"
        );
    }
}

#[test]
fn close_walls_fill_the_view_with_a_centred_texture_that_does_not_wrap() {
    let map = map_from_rows(ROOM);
    let textures = TestTextures::new(Pattern::Rows, false);
    let min = f64::from(MIN_DISTANCE.0) / 65536.0;
    for distance in [1.0 / 512.0, 1.0 / 256.0, 0.01, 0.1, 0.25, 0.5, 1.0] {
        let camera = Camera::new(tiles(11.0 - distance), tiles(6.0), 0);
        let vga = render(&map, &camera, &textures);
        let height = PROJECTION / f64::max(distance, min);
        for x in [0, 77, 160, 319] {
            assert_eq!(wall_rows(&vga, x), Some((0, VIEW_HEIGHT)), "d {distance}");
            // The texel row shown at each view row, from the pixel (texel = 1 + row).
            let mut last = 0;
            for y in 0..VIEW_HEIGHT {
                let row = i32::from(vga.pixel(x, y)) - 1;
                let exact = 32.0 + (f64::from(y) + 0.5 - f64::from(HORIZON)) * 64.0 / height;
                assert!(
                    (f64::from(row) - exact.floor()).abs() <= 1.0,
                    "d {distance}, row {y}: texel row {row}, expected {exact}"
                );
                assert!(row >= last, "d {distance}: the texture wraps at row {y}");
                last = row;
            }
            assert_eq!(vga.pixel(x, HORIZON - 1), 1 + 31, "d {distance}");
            assert_eq!(vga.pixel(x, HORIZON), 1 + 32, "d {distance}");
        }
    }
}

#[test]
fn east_and_west_faces_are_drawn_from_the_shaded_textures() {
    let map = map_from_rows(ROOM);
    let textures = TestTextures::new(Pattern::Rows, true);
    let east = render(&map, &Camera::new(tiles(9.0), tiles(6.0), 0), &textures);
    let north = render(
        &map,
        &Camera::new(tiles(6.0), tiles(3.0), 3 * QUARTER_TURN),
        &textures,
    );
    for y in 60..100 {
        let lit = north.pixel(160, y);
        assert!((1..=64).contains(&lit), "row {y}: {lit}");
        assert_eq!(east.pixel(160, y), lit + SHADE_OFFSET, "row {y}");
    }
}

#[test]
fn the_status_bar_rows_are_left_alone() {
    let map = map_from_rows(ROOM);
    let textures = TestTextures::new(Pattern::Rows, true);
    let vga = render(&map, &Camera::new(tiles(10.9), tiles(6.0), 0), &textures);
    assert!(
        vga.pixels[usize::from(VIEW_HEIGHT) * WIDTH..]
            .iter()
            .all(|&p| p == 255)
    );
}

#[test]
fn the_depth_buffer_holds_each_columns_perpendicular_distance() {
    let textures = TestTextures::new(Pattern::Rows, true);
    let mut vga = vga_filled(0);
    let mut depth = [Fixed::ZERO; WIDTH];
    let camera = Camera::new(tiles(8.5), tiles(6.0), 0);
    draw_frame_with_depth(
        &mut *vga,
        &map_from_rows(ROOM),
        &camera,
        &textures,
        &mut depth,
    );
    assert!(depth.iter().all(|&d| d == tiles(2.5)));
    // An open map: no column sees a wall.
    let open = map_from_rows(&[b"....", b"...."]);
    let camera = Camera::new(tiles(1.5), tiles(1.0), 0);
    draw_frame_with_depth(&mut *vga, &open, &camera, &textures, &mut depth);
    assert!(depth.iter().all(|&d| d == Fixed::MAX));
    assert!((0..WIDTH as u16).all(|x| wall_rows(&vga, x).is_none()));
}

#[test]
fn the_camera_plane_is_0_66_long_across_the_screen() {
    // The bench's "66 degrees": a plane 0.66 long for a unit direction (2 atan 0.66 is 66.8
    // degrees). The edge columns' rays, through pixel centres, reach 319/320 of it.
    let camera = Camera::new(Fixed::ZERO, Fixed::ZERO, 0);
    let plane = f64::from(PLANE_LENGTH.0) / 65536.0;
    assert!((plane - 0.66).abs() < 1e-4);
    for (x, side) in [(0u16, -1.0), (WIDTH as u16 - 1, 1.0)] {
        let edge = column_ray(camera.dir(), camera.plane(), x);
        let slope = f64::from(edge.y.0) / f64::from(edge.x.0);
        assert!(
            (slope - side * 0.66 * 319.0 / 320.0).abs() < 1e-4,
            "column {x}: {slope}"
        );
    }
}
