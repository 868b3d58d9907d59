//! Property tests over random maps, cameras and rays: the renderer never panics or writes
//! outside the frame (the mock VGA panics if it does) or into the status bar, and the DDA
//! always ends, stops at the first wall and never passes through one.

mod core_support;

use core_support::{Pattern, TestTextures, vga_filled};
use magic_rays::camera::{Camera, Vector};
use magic_rays::fixed::Fixed;
use magic_rays::map::Map;
use magic_rays::raycast::{Face, MAX_DISTANCE, cast_ray};
use magic_rays::render::draw_frame;
use magic_rays::render::walls::wall_span;
use magic_rays::screen::WIDTH;
use magic_rays::view::VIEW_HEIGHT;
use proptest::collection::vec;
use proptest::prelude::*;

/// A random map: any size up to 64x64, walls of any value at a random density.
fn any_map() -> impl Strategy<Value = Map> {
    (1usize..=64, 1usize..=64, 0u32..=100)
        .prop_flat_map(|(width, height, density)| {
            let cell = (0u32..100, 1u8..=255)
                .prop_map(move |(roll, wall)| if roll < density { wall } else { 0 });
            (Just(width), Just(height), vec(cell, width * height))
        })
        .prop_map(|(width, height, cells)| {
            let mut map = Map::from_cells(width, height, &cells).expect("a valid size");
            map.floor = core_support::FLOOR;
            map.ceiling = core_support::CEILING;
            map
        })
}

/// A coordinate from a little outside the grid to a little past it, often on a grid line.
fn coordinate(cells: usize) -> impl Strategy<Value = Fixed> {
    let far = (cells as i32 + 2) << 16;
    prop_oneof![
        3 => (-2 << 16..far).prop_map(Fixed),
        1 => (-2..cells as i32 + 2).prop_map(Fixed::from_int),
    ]
}

/// A map and a camera somewhere in or near it.
fn map_and_camera() -> impl Strategy<Value = (Map, Camera)> {
    any_map().prop_flat_map(|map| {
        let (width, height) = (map.width(), map.height());
        (
            Just(map),
            coordinate(width),
            coordinate(height),
            any::<u16>(),
        )
            .prop_map(|(map, x, y, angle)| (map, Camera::new(x, y, angle)))
    })
}

/// A direction component: often zero or tiny, otherwise up to two tiles long.
fn component() -> impl Strategy<Value = Fixed> {
    prop_oneof![
        1 => Just(Fixed::ZERO),
        1 => (-4i32..=4).prop_map(Fixed),
        4 => (-2 << 16..=2 << 16).prop_map(Fixed),
    ]
}

fn to_f64(value: Fixed) -> f64 {
    f64::from(value.0) / 65536.0
}

/// Whether the point `origin + t * direction` lies in a wall cell, or `None` when it is too
/// close to a grid line to say.
fn in_wall_at(map: &Map, origin: Vector, direction: Vector, t: f64) -> Option<bool> {
    let x = to_f64(origin.x) + t * to_f64(direction.x);
    let y = to_f64(origin.y) + t * to_f64(direction.y);
    let near_line = |v: f64| (v - v.round()).abs() < 1e-4;
    if near_line(x) || near_line(y) {
        return None;
    }
    Some(map.is_wall(x.floor() as i32, y.floor() as i32))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn frames_stay_inside_the_view((map, camera) in map_and_camera()) {
        let textures = TestTextures::new(Pattern::ColumnsAndRows, true);
        let mut vga = vga_filled(255);
        draw_frame(&mut *vga, &map, &camera, &textures);
        let status_bar = &vga.pixels[usize::from(VIEW_HEIGHT) * WIDTH..];
        prop_assert!(status_bar.iter().all(|&p| p == 255));
        prop_assert!(vga.pixels[..usize::from(VIEW_HEIGHT) * WIDTH].iter().all(|&p| p != 255));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn the_dda_ends_at_the_first_wall(
        (map, camera) in map_and_camera(),
        dx in component(),
        dy in component(),
    ) {
        let origin = camera.position();
        let direction = Vector { x: dx, y: dy };
        let hit = cast_ray(&map, origin, direction, MAX_DISTANCE);
        let inside = map.cell(origin.x.floor(), origin.y.floor()).is_some();
        if !inside || (dx.0 == 0 && dy.0 == 0) {
            prop_assert_eq!(hit, None);
            return Ok(());
        }
        // How far to look for walls the ray must not have passed through: to the hit, or to
        // where the ray leaves the grid or the maximum distance.
        let exit = |position: Fixed, d: Fixed, cells: usize| {
            let d = to_f64(d);
            if d > 0.0 {
                (cells as f64 - to_f64(position)) / d
            } else if d < 0.0 {
                -to_f64(position) / d
            } else {
                f64::INFINITY
            }
        };
        let end = match hit {
            Some(hit) => {
                prop_assert_eq!(map.cell(hit.cell_x.into(), hit.cell_y.into()), Some(hit.cell));
                prop_assert!(hit.cell != 0 && hit.distance <= MAX_DISTANCE);
                // The hit point lies on the face it names.
                let t = to_f64(hit.distance);
                let x = to_f64(origin.x) + t * to_f64(dx);
                let y = to_f64(origin.y) + t * to_f64(dy);
                let (line, along, cell_along) = match hit.face {
                    Face::West => (x - f64::from(hit.cell_x), y, hit.cell_y),
                    Face::East => (x - f64::from(hit.cell_x) - 1.0, y, hit.cell_y),
                    Face::North => (y - f64::from(hit.cell_y), x, hit.cell_x),
                    Face::South => (y - f64::from(hit.cell_y) - 1.0, x, hit.cell_x),
                };
                prop_assert!(line.abs() < 2e-3, "off the face by {}", line);
                let wall_x = along - f64::from(cell_along);
                prop_assert!((wall_x - to_f64(hit.wall_x)).abs() < 2e-3 || (-1e-3..0.0).contains(&wall_x));
                t - 1e-3
            }
            None => {
                let leaves = exit(origin.x, dx, map.width()).min(exit(origin.y, dy, map.height()));
                leaves.min(to_f64(MAX_DISTANCE)) - 1e-3
            }
        };
        if end <= 0.0 {
            return Ok(()); // a hit right where the ray starts: nothing lies before it
        }
        let length = to_f64(dx).hypot(to_f64(dy));
        let samples = ((end * length / 0.005).ceil() as usize).clamp(1, 40_000);
        let start_cell = (origin.x.floor(), origin.y.floor());
        for k in 1..=samples {
            let t = end * k as f64 / samples as f64;
            let x = to_f64(origin.x) + t * to_f64(dx);
            let y = to_f64(origin.y) + t * to_f64(dy);
            if (x.floor() as i32, y.floor() as i32) == start_cell {
                continue;
            }
            prop_assert_ne!(in_wall_at(&map, origin, direction, t), Some(true), "a wall at t = {}", t);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn wall_spans_match_the_64_bit_formula(raw in prop_oneof![0i32..1 << 20, 0i32..=i32::MAX]) {
        prop_assert_eq!(wall_span(Fixed(raw)), wall_span_in_64_bits(raw));
    }

    #[test]
    fn wall_spans_never_overflow_or_wrap_the_texture(raw in prop_oneof![0i32..1024, 0i32..=i32::MAX]) {
        let span = wall_span(Fixed(raw));
        prop_assert!(span.y_start <= span.y_end && span.y_end <= VIEW_HEIGHT);
        if span.y_end > span.y_start {
            let last = u64::from(span.v_start)
                + u64::from(span.v_step) * u64::from(span.y_end - span.y_start - 1);
            prop_assert!(last < 64 << 16, "the texture wraps: {:?}", span);
        }
    }
}

/// The wall span computed the straightforward way, with 64-bit arithmetic, as the module
/// documentation of `render::walls` states it: the height `PROJECTION / d` rounded to an
/// even number of rows `2 * half` (kept to about 3% when taller than the view) centred on the
/// horizon and clipped to the view, each row sampling the texture at its centre with a step
/// of `32 / half` texels (rounded down).
/// The reference that the renderer's 32-bit arithmetic must reproduce exactly.
fn wall_span_in_64_bits(raw: i32) -> magic_rays::view::WallSpan {
    use magic_rays::render::walls::{MIN_DISTANCE, PROJECTION};
    use magic_rays::view::{HORIZON, WallSpan};
    let distance = i64::from(raw.max(MIN_DISTANCE.0));
    let height = (i64::from(PROJECTION.0) << 16) / distance;
    let mut half = (height + (1 << 16)) >> 17;
    let horizon = i64::from(HORIZON);
    if half > horizon {
        // Taller than the view: kept to 1/32 of the power of two below it, rounded down.
        let mut octave = 1;
        while octave * 2 <= half {
            octave *= 2;
        }
        let step = octave / 32;
        half -= half % step;
    }
    if half == 0 {
        return WallSpan {
            y_start: HORIZON,
            y_end: HORIZON,
            v_start: 32 << 16,
            v_step: 0,
        };
    }
    let y_start = (horizon - half).max(0);
    let y_end = (horizon + half).min(i64::from(VIEW_HEIGHT));
    let v_step = (32 << 16) / half;
    // Rust's division rounds towards zero, as the renderer's does.
    let v_start = (32 << 16) + (2 * y_start + 1 - 2 * horizon) * v_step / 2;
    WallSpan {
        y_start: y_start as u16,
        y_end: y_end as u16,
        v_start: v_start as u32,
        v_step: v_step as u32,
    }
}
