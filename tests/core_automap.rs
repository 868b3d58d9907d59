//! Automap tests: the seen-cell bitset, which cells a view marks (what is in front of the
//! camera up to the first wall, nothing behind it or behind walls), and where the automap
//! draws cells and the player.

use magic_rays::camera::Camera;
use magic_rays::fixed::Fixed;
use magic_rays::hud::HudColours;
use magic_rays::map::Map;
use magic_rays::mock_vga::MockVga;
use magic_rays::raycast::NoObstacles;
use magic_rays::render::automap::{AutomapLayout, Seen, draw_automap};
use magic_rays::view::VIEW_HEIGHT;

fn map_from_rows(rows: &[&str]) -> Map {
    let mut map = Map::empty(rows[0].len(), rows.len()).unwrap();
    for (y, row) in rows.iter().enumerate() {
        for (x, c) in row.bytes().enumerate() {
            if c.is_ascii_digit() {
                map.set(x, y, c - b'0');
            }
        }
    }
    map
}

fn camera(x: f64, y: f64, angle: u16) -> Camera {
    let fixed = |v: f64| Fixed((v * 65536.0) as i32);
    Camera::new(fixed(x), fixed(y), angle)
}

/// The seen cells as rows of text: `o` seen, `.` not.
fn seen_rows(seen: &Seen, map: &Map) -> Vec<String> {
    (0..map.height() as i32)
        .map(|y| {
            (0..map.width() as i32)
                .map(|x| if seen.is_seen(x, y) { 'o' } else { '.' })
                .collect()
        })
        .collect()
}

#[test]
fn the_bitset_remembers_cells_and_ignores_the_outside() {
    let mut seen = Seen::new();
    assert_eq!(seen.count(), 0);
    seen.mark(0, 0);
    seen.mark(63, 63);
    seen.mark(63, 0);
    seen.mark(5, 7);
    seen.mark(5, 7);
    seen.mark(-1, 3);
    seen.mark(64, 3);
    seen.mark(3, 64);
    assert_eq!(seen.count(), 4);
    assert!(
        seen.is_seen(0, 0) && seen.is_seen(63, 63) && seen.is_seen(63, 0) && seen.is_seen(5, 7)
    );
    assert!(!seen.is_seen(7, 5) && !seen.is_seen(-1, 3) && !seen.is_seen(64, 3));
    assert_eq!(core::mem::size_of::<Seen>(), 512);
    seen.clear();
    assert_eq!(seen.count(), 0);
}

#[test]
fn a_view_marks_the_cells_in_front_up_to_the_walls() {
    // A closed 9x7 room, the camera in the middle of its west half facing east (angle 0).
    let map = map_from_rows(&[
        "111111111",
        "1.......1",
        "1.......1",
        "1.......1",
        "1.......1",
        "1.......1",
        "111111111",
    ]);
    let mut seen = Seen::new();
    seen.mark_from_view(&map, &NoObstacles, &camera(2.5, 3.5, 0));
    let rows = seen_rows(&seen, &map);
    // The east wall is seen over the whole height of the room the view spans; the field of
    // view is 66 degrees, so at 6 tiles it covers +-4 tiles: the whole east wall inside.
    for y in 1..6 {
        assert_eq!(&rows[y][8..9], "o", "east wall at row {y}: {rows:#?}");
        // Every floor cell between the camera and the east wall on the camera's row is seen.
    }
    assert_eq!(&rows[3][2..9], "ooooooo", "{rows:#?}");
    // Behind the camera (west of it), nothing is seen: the west wall and column 1.
    for y in 0..7 {
        assert_eq!(&rows[y][0..2], "..", "row {y} behind the camera: {rows:#?}");
    }
    // The camera's own cell is seen.
    assert!(seen.is_seen(2, 3));
}

#[test]
fn walls_hide_what_lies_behind_them() {
    let map = map_from_rows(&[
        "1111111111",
        "1...1....1",
        "1...1....1",
        "1...1....1",
        "1111111111",
    ]);
    let mut seen = Seen::new();
    for angle in (0..4096).step_by(256) {
        seen.mark_from_view(&map, &NoObstacles, &camera(2.5, 2.5, angle));
    }
    let rows = seen_rows(&seen, &map);
    // A full turn in the west room sees all of it and its walls except the outer corners
    // (from inside, a corner cell always lies behind one of its two neighbours), and
    // nothing of the east room.
    let expected = [".ooo.", "ooooo", "ooooo", "ooooo", ".ooo."];
    for (y, row) in rows.iter().enumerate() {
        assert_eq!(&row[..5], expected[y], "row {y}: {rows:#?}");
        assert_eq!(&row[5..], ".....", "row {y}: {rows:#?}");
    }
}

#[test]
fn an_open_map_is_marked_to_its_edge_and_no_further() {
    // No walls at all: rays leave the grid. Looking south from the middle of the top row.
    let map = map_from_rows(&["......", "......", "......", "......"]);
    let mut seen = Seen::new();
    seen.mark_from_view(&map, &NoObstacles, &camera(3.0, 0.5, 1024));
    assert!(seen.is_seen(3, 3) && seen.is_seen(2, 3));
    for x in 0..64 {
        for y in 4..64 {
            assert!(!seen.is_seen(x, y), "({x}, {y}) lies outside the map");
        }
    }
}

fn colours() -> HudColours {
    HudColours {
        map_background: 1,
        map_floor: 2,
        map_wall: 3,
        map_door: 4,
        map_player: 5,
        damage: 6,
        ..HudColours::default()
    }
}

#[test]
fn the_layout_fits_the_map_in_the_view() {
    // 24x24: 160 / 24 = 6 pixels a cell (320 / 24 would allow 13), 144 pixels square,
    // centred: (320 - 144) / 2 = 88, (160 - 144) / 2 = 8.
    let layout = AutomapLayout::for_map(&Map::empty(24, 24).unwrap());
    assert_eq!(
        layout,
        AutomapLayout {
            cell: 6,
            left: 88,
            top: 8
        }
    );
    // 64x64: 2 pixels a cell. A tiny map is capped at 8 pixels a cell.
    assert_eq!(AutomapLayout::for_map(&Map::empty(64, 64).unwrap()).cell, 2);
    assert_eq!(AutomapLayout::for_map(&Map::empty(3, 2).unwrap()).cell, 8);
    // A wide map: 64x10 is limited by its width, 320 / 64 = 5.
    let wide = AutomapLayout::for_map(&Map::empty(64, 10).unwrap());
    assert_eq!(
        wide,
        AutomapLayout {
            cell: 5,
            left: 0,
            top: 55
        }
    );
}

#[test]
fn seen_cells_walls_doors_and_the_player_are_drawn_where_they_belong() {
    let map = map_from_rows(&["1111111111", "1........1", "1........1", "1111111111"]);
    let layout = AutomapLayout::for_map(&map);
    assert_eq!(layout.cell, 8);
    let mut seen = Seen::new();
    seen.mark(0, 0);
    seen.mark(2, 1);
    seen.mark(5, 2);
    let mut vga = Box::new(MockVga::new());
    vga.fill(0x77);
    let player = camera(7.5, 1.5, 0);
    draw_automap(&mut *vga, &map, &seen, &player, &colours(), |x, y| {
        (x, y) == (5, 2)
    });
    let centre = |x: u16, y: u16| (layout.left + x * 8 + 3, layout.top + y * 8 + 3);
    let at = |(x, y): (u16, u16)| vga.pixel(x, y);
    assert_eq!(at(centre(0, 0)), 3, "a seen wall");
    assert_eq!(at(centre(2, 1)), 2, "a seen floor cell");
    assert_eq!(at(centre(5, 2)), 4, "a seen door");
    assert_eq!(at(centre(1, 0)), 1, "an unseen wall is background");
    assert_eq!(at(centre(3, 2)), 1, "an unseen floor is background");
    // The player at (7.5, 1.5) tiles: pixel left + 60, top + 12, facing east: the line runs
    // two cells (16 pixels) to the right.
    let (px, py) = (layout.left + 60, layout.top + 12);
    assert_eq!(vga.pixel(px, py), 5);
    assert_eq!(vga.pixel(px + 16, py), 5);
    assert_eq!(vga.pixel(px + 17, py), 1);
    assert_eq!(
        vga.pixel(px, py + 8),
        1,
        "nothing drawn south of the marker"
    );
    // The status bar rows are left alone; every view pixel is drawn.
    assert!(
        vga.pixels[usize::from(VIEW_HEIGHT) * 320..]
            .iter()
            .all(|&p| p == 0x77)
    );
    assert!(!vga.pixels[..usize::from(VIEW_HEIGHT) * 320].contains(&0x77));
}

#[test]
fn the_player_marker_is_clipped_to_the_view() {
    // A player at the map's south-east corner of a full-height map draws no pixel below the
    // view (the mock VGA would not complain there, so check the bar rows stay untouched).
    let map = Map::empty(64, 64).unwrap();
    let mut vga = Box::new(MockVga::new());
    vga.fill(0x77);
    draw_automap(
        &mut *vga,
        &map,
        &Seen::new(),
        &camera(63.99, 63.99, 1024),
        &colours(),
        |_, _| false,
    );
    assert!(
        vga.pixels[usize::from(VIEW_HEIGHT) * 320..]
            .iter()
            .all(|&p| p == 0x77)
    );
}
