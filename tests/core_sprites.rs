//! The sprite stage against the mock VGA: clipping against the walls' depth column by
//! column, covering walls, cutting at the screen's edges, transparency and far-to-near order.

mod core_support;

use core_support::{Pattern, TestTextures, map_from_rows};
use magic_rays::camera::Camera;
use magic_rays::fixed::Fixed;
use magic_rays::mock_vga::MockVga;
use magic_rays::render::draw_frame_with_depth;
use magic_rays::render::sprites::{MAX_SPRITES_DRAWN, SpriteView, draw_sprites, project};
use magic_rays::render::walls::DepthBuffer;
use magic_rays::render::walls::wall_span;
use magic_rays::screen::WIDTH;
use magic_rays::texture::{OpaqueRuns, SpriteSource};
use magic_rays::texture::{TRANSPARENT, TexelColumn};

/// Sprite 0: opaque, each texel `200 + column / 8` (so a pixel tells its texture column to
/// within 8). Sprite 1: opaque, all 240. Sprite 2: transparent but for its middle 16 columns
/// (colour 230).
struct TestSprites;

impl SpriteSource for TestSprites {
    fn sprite_column(&self, index: u16, column: u8, out: &mut TexelColumn) {
        let texel = match index {
            0 => 200 + column / 8,
            1 => 240,
            2 if (24..40).contains(&column) => 230,
            _ => TRANSPARENT,
        };
        out.fill(texel);
    }
}

const ROOM: &[&[u8]] = &[
    b"111111111111",
    b"1..........1",
    b"1..........1",
    b"1...2......1",
    b"1..........1",
    b"1..........1",
    b"1..........1",
    b"111111111111",
];

fn tenths(value: i32) -> Fixed {
    Fixed::from_ratio(value, 10)
}

/// The frame of ROOM from `camera` with `sprites`, and the walls' depth buffer.
fn render(camera: &Camera, sprites: &[SpriteView]) -> (Box<MockVga>, DepthBuffer) {
    let map = map_from_rows(ROOM);
    let textures = TestTextures::new(Pattern::Rows, false);
    let mut vga = Box::new(MockVga::new());
    let mut depth = [Fixed::MAX; WIDTH];
    draw_frame_with_depth(&mut *vga, &map, camera, &textures, &mut depth);
    draw_sprites(
        &mut *vga,
        camera,
        sprites.iter().copied(),
        &depth,
        &TestSprites,
    );
    (vga, depth)
}

fn column_has(vga: &MockVga, x: u16, colours: impl Fn(u8) -> bool) -> bool {
    (0..200).any(|y| colours(vga.pixel(x, y)))
}

fn is_sprite_0(colour: u8) -> bool {
    (200..208).contains(&colour)
}

#[test]
fn a_sprite_behind_a_wall_edge_is_hidden_exactly_where_the_wall_is_nearer() {
    // The wall pillar at cell (4, 3) stands between the eye and part of the sprite.
    let camera = Camera::new(tenths(15), tenths(35), 0);
    let sprite = SpriteView {
        x: tenths(75),
        y: tenths(45),
        index: 0,
    };
    let (vga, depth) = render(&camera, &[sprite]);
    let projection = project(&camera, sprite.x, sprite.y).unwrap();
    let (mut hidden, mut shown) = (0, 0);
    for x in projection.x_start.max(0)..projection.x_end.min(WIDTH as i32) {
        let in_front = projection.depth < depth[x as usize];
        assert_eq!(
            column_has(&vga, x as u16, is_sprite_0),
            in_front,
            "column {x}"
        );
        if in_front { shown += 1 } else { hidden += 1 }
    }
    assert!(
        hidden > 5 && shown > 5,
        "{hidden} columns hidden, {shown} shown"
    );
    for x in (0..projection.x_start.max(0)).chain(projection.x_end.min(WIDTH as i32)..WIDTH as i32)
    {
        assert!(!column_has(&vga, x as u16, is_sprite_0), "column {x}");
    }
}

#[test]
fn a_sprite_in_front_of_a_wall_covers_it_over_a_tile_high_span() {
    let camera = Camera::new(tenths(55), tenths(55), 0);
    let sprite = SpriteView {
        x: tenths(85),
        y: tenths(55),
        index: 1,
    };
    let (vga, _) = render(&camera, &[sprite]);
    let projection = project(&camera, sprite.x, sprite.y).unwrap();
    // Straight ahead: centred, as wide as a tile at depth 3 (242.4 / 3 = 80.8 pixels).
    assert!((projection.depth - Fixed::from_int(3)).abs() <= Fixed(4));
    assert_eq!(projection.x_start + projection.x_end, WIDTH as i32);
    assert!((80..=82).contains(&(projection.x_end - projection.x_start)));
    let span = wall_span(projection.depth);
    for x in projection.x_start..projection.x_end {
        for y in 0..200 {
            let covered = (span.y_start..span.y_end).contains(&y);
            assert_eq!(vga.pixel(x as u16, y) == 240, covered, "({x}, {y})");
        }
    }
}

#[test]
fn a_sprite_cut_by_the_screen_edge_shows_its_inner_part() {
    let camera = Camera::new(tenths(25), tenths(55), 0);
    for (lateral, edge_column) in [(-14, 0u16), (14, WIDTH as u16 - 1)] {
        let sprite = SpriteView {
            x: tenths(45),
            y: tenths(55 + lateral),
            index: 0,
        };
        let projection = project(&camera, sprite.x, sprite.y).unwrap();
        assert!(projection.x_start < 0 || projection.x_end > WIDTH as i32);
        // The mock VGA panics on a pixel outside the frame: drawing proves the clipping.
        let (vga, _) = render(&camera, &[sprite]);
        let colour = (0..200)
            .map(|y| vga.pixel(edge_column, y))
            .find(|&c| is_sprite_0(c))
            .expect("the sprite reaches the edge");
        let texture_column = i64::from(colour - 200) * 8;
        let u = i64::from(projection.u_start)
            + (i64::from(edge_column) - i64::from(projection.x_start))
                * i64::from(projection.u_step);
        assert_eq!(texture_column, (u >> 16) / 8 * 8, "edge {edge_column}");
        // The part beyond the edge is cut: the edge column shows an inner texture column.
        assert!((8..56).contains(&texture_column));
    }
}

#[test]
fn transparent_texels_leave_the_wall_and_nearer_sprites_cover_farther_ones() {
    let camera = Camera::new(tenths(55), tenths(55), 0);
    let far = SpriteView {
        x: tenths(95),
        y: tenths(55),
        index: 1,
    };
    let near = SpriteView {
        x: tenths(75),
        y: tenths(55),
        index: 2,
    };
    let (plain, _) = render(&camera, &[]);
    for order in [[far, near], [near, far]] {
        let (vga, _) = render(&camera, &order);
        // The near sprite's opaque middle columns are 230 wherever drawn, whatever the order.
        assert_eq!(vga.pixel(160, 80), 230);
        let projection = project(&camera, near.x, near.y).unwrap();
        // Its transparent left columns show the far sprite, or the wall beyond it.
        let x = projection.x_start as u16 + 2;
        let far_projection = project(&camera, far.x, far.y).unwrap();
        let expected = if (far_projection.x_start..far_projection.x_end).contains(&i32::from(x)) {
            240
        } else {
            plain.pixel(x, 80)
        };
        assert_eq!(vga.pixel(x, 80), expected);
    }
}

#[test]
fn sprites_behind_or_in_the_eye_are_not_drawn() {
    let camera = Camera::new(tenths(55), tenths(55), 0);
    assert_eq!(project(&camera, tenths(45), tenths(55)), None);
    assert_eq!(project(&camera, tenths(56), tenths(55)), None);
    assert!(project(&camera, tenths(57), tenths(55)).is_some());
}

#[test]
fn a_sprite_wholly_beside_the_view_is_passed_over_and_one_whose_edge_shows_is_not() {
    // At depth 2 a sprite is 121.2 pixels wide and its centre is at 160 + 160 * dy / 1.32:
    // its near edge leaves the screen at dy = 1.32 * (160 + 60.6) / 160 = 1.82 tiles. The
    // projection passes it over, before its division, from dy = 0.66 * (2 + 1) = 1.98.
    let camera = Camera::new(tenths(55), tenths(55), 0);
    for hundredths in (0..300).step_by(5) {
        if (178..=186).contains(&hundredths) {
            continue; // within rounding of the edge
        }
        for side in [-1, 1] {
            let y = tenths(55) + Fixed::from_ratio(side * hundredths, 100);
            let projection = project(&camera, tenths(75), y);
            let on_screen =
                projection.is_some_and(|seen| seen.x_end > 0 && seen.x_start < WIDTH as i32);
            let at = format!("{side} * {hundredths}/100");
            assert_eq!(on_screen, hundredths < 182, "{at}");
            assert_eq!(projection.is_none(), hundredths > 198, "{at}");
        }
    }
    // Just inside: its last columns are drawn at the right edge.
    let sprite = SpriteView {
        x: tenths(75),
        y: tenths(55) + Fixed::from_ratio(175, 100),
        index: 1,
    };
    let (vga, _) = render(&camera, &[sprite]);
    assert!(column_has(&vga, WIDTH as u16 - 1, |colour| colour == 240));
}

/// Opaque sprites of any index, each column fetch recorded.
#[derive(Default)]
struct RecordingSprites(core::cell::RefCell<std::collections::BTreeSet<u16>>);

impl SpriteSource for RecordingSprites {
    fn sprite_column(&self, index: u16, _column: u8, out: &mut TexelColumn) {
        self.0.borrow_mut().insert(index);
        out.fill(240);
    }
}

#[test]
fn of_more_sprites_in_view_than_a_frame_draws_the_nearest_are_kept() {
    // One more sprite than a frame draws, all straight ahead at depths 1.0, 1.1, ... (sprite
    // k at depth 1 + k / 10), listed in a shuffled order; only the farthest is left out.
    let camera = Camera::new(tenths(15), tenths(55), 0);
    let count = MAX_SPRITES_DRAWN as u16 + 1;
    let sprites: Vec<SpriteView> = (0..count)
        .map(|slot| (slot * 37) % count)
        .map(|k| SpriteView {
            x: tenths(25 + i32::from(k)),
            y: tenths(55),
            index: k,
        })
        .collect();
    let map = map_from_rows(ROOM);
    let textures = TestTextures::new(Pattern::Rows, false);
    let mut vga = Box::new(MockVga::new());
    let mut depth = [Fixed::MAX; WIDTH];
    draw_frame_with_depth(&mut *vga, &map, &camera, &textures, &mut depth);
    let source = RecordingSprites::default();
    draw_sprites(&mut *vga, &camera, sprites, &depth, &source);
    let drawn = source.0.into_inner();
    let nearest: std::collections::BTreeSet<u16> = (0..count - 1).collect();
    assert_eq!(drawn, nearest);
}

#[test]
fn opaque_runs_are_the_longest_stretches_of_opaque_texels() {
    let patterns: [fn(usize) -> bool; 5] = [
        |_| false,
        |_| true,
        |row| row % 2 == 0,
        |row| row % 2 == 1,
        |row| (3..9).contains(&row) || row == 20 || row >= 60,
    ];
    for opaque in patterns {
        let texels: TexelColumn =
            core::array::from_fn(|row| if opaque(row) { 7 } else { TRANSPARENT });
        let runs = OpaqueRuns::of(&texels);
        let mut covered = [false; 64];
        let mut last_end = None;
        for &[first, end] in runs.runs() {
            assert!(first < end, "{:?}", runs.runs());
            assert!(
                last_end.is_none_or(|last| last < first),
                "runs touch or overlap"
            );
            covered[usize::from(first)..usize::from(end)].fill(true);
            last_end = Some(end);
        }
        let expected: [bool; 64] = core::array::from_fn(opaque);
        assert_eq!(covered, expected);
    }
}
