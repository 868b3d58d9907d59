//! The wall, door and exit textures: 64x64, opaque, seamless from one wall cell to the next.
//!
//! On screen each texture column is scaled up, so the look comes from strong shapes: dark
//! mortar lines, bevels (light top-left, dark bottom-right) that make blocks and plates
//! stand out, and only subtle pixel noise on top. Each texture has its own seed.

use super::canvas::{Canvas, Rng, SIDE, Tone, ValueNoise, sin_cos};
use crate::palette::{Extra, Ramp};

/// One row of stone blocks: its height and the widths of its blocks (summing to 64), the
/// first block starting at `offset` (blocks wrap around the right edge).
struct BlockRow {
    height: i32,
    offset: i32,
    widths: &'static [i32],
}

/// Draws rows of bevelled, noisy blocks in `ramp` with dark mortar between them. Each block
/// gets its own brightness within `steps`.
fn blocks(canvas: &mut Canvas, rng: &mut Rng, ramp: Ramp, steps: (i32, i32), rows: &[BlockRow]) {
    let mortar = Tone::new(ramp, 2).index();
    let mut top = 0;
    for row in rows {
        let mut left = row.offset;
        for &width in row.widths {
            let tone = Tone::new(ramp, rng.between(steps.0, steps.1) as u8);
            for y in top..top + row.height {
                for x in left..left + width {
                    let on_mortar = y == top + row.height - 1 || x == left + width - 1;
                    canvas.set_wrapped(x, y, if on_mortar { mortar } else { tone.index() });
                }
            }
            bevel_wrapped(canvas, left, top, width - 1, row.height - 1, 2);
            left += width;
        }
        top += row.height;
    }
}

/// A one-pixel [`Canvas::bevel`] for a block that may wrap around the right edge of a
/// horizontally tiling texture.
fn bevel_wrapped(canvas: &mut Canvas, left: i32, top: i32, width: i32, height: i32, delta: i32) {
    for y in top..top + height {
        for x in left..left + width {
            let from_start = (x - left).min(y - top);
            let from_end = (left + width - 1 - x).min(top + height - 1 - y);
            let shift = if from_start < 1 && from_start <= from_end {
                delta
            } else if from_end < 1 {
                -delta
            } else {
                continue;
            };
            canvas.shift(x.rem_euclid(SIDE), y, shift);
        }
    }
}

/// A few short dark cracks, each a wandering line of `length` pixels.
fn cracks(canvas: &mut Canvas, rng: &mut Rng, count: usize, length: i32) {
    for _ in 0..count {
        let mut x = rng.between(0, SIDE - 1);
        let top = rng.between(0, SIDE - 1);
        for y in top..top + length {
            canvas.shift(x.rem_euclid(SIDE), y, -3);
            x += rng.between(-1, 1);
        }
    }
}

/// Grey stone blocks of uneven sizes, like a castle wall.
pub fn grey_stone() -> Canvas {
    let mut rng = Rng::new(0x5701);
    let mut canvas = Canvas::filled(0);
    blocks(&mut canvas, &mut rng, Ramp::Grey, (6, 9), &GREY_STONE_ROWS);
    canvas.noise(&mut rng, 0, 0, SIDE, SIDE, 30);
    cracks(&mut canvas, &mut rng, 3, 5);
    canvas
}

const GREY_STONE_ROWS: [BlockRow; 4] = [
    BlockRow {
        height: 16,
        offset: 0,
        widths: &[24, 16, 24],
    },
    BlockRow {
        height: 16,
        offset: 12,
        widths: &[20, 28, 16],
    },
    BlockRow {
        height: 16,
        offset: 4,
        widths: &[28, 16, 20],
    },
    BlockRow {
        height: 16,
        offset: 18,
        widths: &[16, 24, 24],
    },
];

/// Red bricks in running bond with light mortar.
pub fn red_brick() -> Canvas {
    let mut rng = Rng::new(0xB41C);
    let mortar = Tone::new(Ramp::Stone, 9).index();
    let mut canvas = Canvas::filled(mortar);
    for row in 0..8 {
        let top = row * 8;
        let offset = if row % 2 == 0 { 0 } else { 8 };
        for brick in 0..4 {
            let left = offset + brick * 16;
            let tone = Tone::new(Ramp::Red, rng.between(6, 8) as u8);
            for y in top..top + 6 {
                for x in left..left + 15 {
                    canvas.set_wrapped(x, y, tone.index());
                }
            }
            bevel_wrapped(&mut canvas, left, top, 15, 6, 1);
        }
        // A shadow under each brick row in the mortar.
        for x in 0..SIDE {
            canvas.shift(x, top + 6, -3);
        }
    }
    canvas.noise(&mut rng, 0, 0, SIDE, SIDE, 40);
    canvas
}

/// Big blue stone blocks with deep mortar.
pub fn blue_stone() -> Canvas {
    let mut rng = Rng::new(0xB1E5);
    let mut canvas = Canvas::filled(0);
    let rows = [
        BlockRow {
            height: 22,
            offset: 6,
            widths: &[32, 32],
        },
        BlockRow {
            height: 20,
            offset: 22,
            widths: &[20, 24, 20],
        },
        BlockRow {
            height: 22,
            offset: 0,
            widths: &[36, 28],
        },
    ];
    blocks(&mut canvas, &mut rng, Ramp::Blue, (6, 8), &rows);
    canvas.noise(&mut rng, 0, 0, SIDE, SIDE, 35);
    cracks(&mut canvas, &mut rng, 2, 6);
    canvas
}

/// Vertical wooden planks with grain, held by dark rails with nails.
pub fn wood_panels() -> Canvas {
    let mut rng = Rng::new(0x300D);
    let mut canvas = Canvas::filled(0);
    for plank in 0..4 {
        let left = plank * 16;
        let tone = Tone::new(Ramp::Brown, rng.between(8, 9) as u8);
        canvas.fill_rect(left, 0, left + 15, SIDE, tone.index());
        canvas.fill_rect(left + 15, 0, left + 16, SIDE, Extra::DarkBrown.index());
        // Grain: wavy darker lines running down the plank.
        for grain in 0..3 {
            let base_x = f64::from(left + 3 + grain * 4 + rng.between(-1, 1));
            let phase = f64::from(rng.between(0, 359));
            let period = f64::from(rng.between(24, 40));
            for y in 0..SIDE {
                let (wave, _) = sin_cos(phase + f64::from(y) * 360.0 / period);
                canvas.shift((base_x + 1.2 * wave).round() as i32, y, -2);
            }
        }
        canvas.bevel(left, 0, left + 15, SIDE, 1, 2);
    }
    canvas.noise(&mut rng, 0, 0, SIDE, SIDE, 20);
    for (top, bottom) in [(0, 6), (29, 35), (58, 64)] {
        canvas.fill_rect(0, top, SIDE, bottom, Tone::new(Ramp::Brown, 5).index());
        canvas.bevel(0, top, SIDE, bottom, 1, 2);
        for nail_x in (7..SIDE).step_by(16) {
            nail(&mut canvas, nail_x, (top + bottom) / 2 - 1);
        }
    }
    canvas
}

/// A 2x2 nail or rivet head with a highlight and a shadow; (`x`, `y`) is its top left.
fn nail(canvas: &mut Canvas, x: i32, y: i32) {
    canvas.set(x, y, Tone::new(Ramp::Grey, 13).index());
    canvas.set(x + 1, y, Tone::new(Ramp::Grey, 9).index());
    canvas.set(x, y + 1, Tone::new(Ramp::Grey, 8).index());
    canvas.set(x + 1, y + 1, Tone::new(Ramp::Grey, 4).index());
    canvas.shift(x + 2, y + 1, -3);
    canvas.shift(x + 1, y + 2, -3);
}

/// Grey stone blocks overgrown with moss, thickest in the mortar and near the top.
pub fn mossy_stone() -> Canvas {
    let mut rng = Rng::new(0x3055);
    let mut canvas = Canvas::filled(0);
    let rows = [
        BlockRow {
            height: 16,
            offset: 8,
            widths: &[28, 20, 16],
        },
        BlockRow {
            height: 16,
            offset: 0,
            widths: &[16, 24, 24],
        },
        BlockRow {
            height: 16,
            offset: 14,
            widths: &[24, 24, 16],
        },
        BlockRow {
            height: 16,
            offset: 2,
            widths: &[20, 28, 16],
        },
    ];
    blocks(&mut canvas, &mut rng, Ramp::Stone, (6, 8), &rows);
    let patches = ValueNoise::new(&mut rng, 16);
    let detail = ValueNoise::new(&mut rng, 4);
    for y in 0..SIDE {
        for x in 0..SIDE {
            let in_mortar = canvas.get(x, y) == Some(Tone::new(Ramp::Stone, 2).index());
            let growth = patches.at(x, y) * 0.7
                + detail.at(x, y) * 0.3
                + if in_mortar { 0.15 } else { 0.0 }
                + 0.2 * f64::from(SIDE - y) / f64::from(SIDE);
            if growth > 0.68 {
                let step = 5 + ((growth - 0.68) * 12.0) as i32 + rng.between(0, 2);
                canvas.set(x, y, Tone::new(Ramp::Moss, step.min(10) as u8).index());
            }
        }
    }
    canvas.noise(&mut rng, 0, 0, SIDE, SIDE, 30);
    canvas
}

/// Riveted steel plates with brushed surfaces.
pub fn metal_plates() -> Canvas {
    let mut rng = Rng::new(0x3E7A);
    let mut canvas = Canvas::filled(Tone::new(Ramp::Steel, 2).index());
    for (left, top) in [(0, 0), (32, 0), (0, 32), (32, 32)] {
        let tone = Tone::new(Ramp::Steel, rng.between(7, 8) as u8);
        canvas.fill_rect(left, top, left + 31, top + 31, tone.index());
        for x in left + 2..left + 29 {
            let streak = rng.between(-1, 1);
            for y in top + 2..top + 29 {
                if rng.below(4) != 0 {
                    canvas.shift(x, y, streak);
                }
            }
        }
        canvas.bevel(left, top, left + 31, top + 31, 2, 3);
        for (dx, dy) in [(4, 4), (25, 4), (4, 25), (25, 25), (14, 4), (14, 25)] {
            nail(&mut canvas, left + dx, top + dy);
        }
    }
    canvas
}

/// Large weathered sandstone blocks.
pub fn sandstone() -> Canvas {
    let mut rng = Rng::new(0x5A4D);
    let mut canvas = Canvas::filled(0);
    let rows = [
        BlockRow {
            height: 16,
            offset: 0,
            widths: &[32, 32],
        },
        BlockRow {
            height: 16,
            offset: 16,
            widths: &[32, 32],
        },
        BlockRow {
            height: 16,
            offset: 0,
            widths: &[32, 32],
        },
        BlockRow {
            height: 16,
            offset: 16,
            widths: &[32, 32],
        },
    ];
    blocks(&mut canvas, &mut rng, Ramp::Tan, (8, 10), &rows);
    let weather = ValueNoise::new(&mut rng, 8);
    for y in 0..SIDE {
        for x in 0..SIDE {
            let value = weather.at(x, y);
            if value < 0.3 {
                canvas.shift(x, y, -1);
            } else if value > 0.75 {
                canvas.shift(x, y, 1);
            }
        }
    }
    canvas.noise(&mut rng, 0, 0, SIDE, SIDE, 45);
    canvas
}

/// Grey stone with a red banner bearing a gold bird emblem.
pub fn banner() -> Canvas {
    let mut canvas = grey_stone();
    let red = Tone::new(Ramp::Red, 7);
    let gold = Tone::new(Ramp::Gold, 10);
    // The cloth, with a V cut out of its lower end.
    for y in 4..60 {
        let notch: i32 = (y - 50).max(0);
        for x in 17..47i32 {
            if (x - 32).abs() * 10 / 15 < notch && y >= 50 {
                continue;
            }
            canvas.set(x, y, red.index());
        }
    }
    // Folds: lighter and darker vertical bands.
    for (x, delta) in [
        (19, 1),
        (20, 1),
        (27, -1),
        (28, -2),
        (37, 1),
        (43, -2),
        (44, -2),
    ] {
        for y in 4..60 {
            canvas.shift(x, y, delta);
        }
    }
    // A gold border.
    for y in 6..58 {
        for x in [19, 44] {
            canvas.set(x, y, gold.index());
        }
    }
    canvas.fill_rect(19, 6, 45, 7, gold.index());
    // Shadow of the banner on the wall to its right.
    for y in 5..60 {
        canvas.shift(47, y, -3);
    }
    // The rod it hangs from.
    canvas.fill_rect(14, 2, 50, 5, Tone::new(Ramp::Brown, 6).index());
    canvas.bevel(14, 2, 50, 5, 1, 2);
    canvas.fill_rect(12, 1, 15, 6, gold.index());
    canvas.fill_rect(49, 1, 52, 6, gold.index());
    let key = [
        ('g', gold.index()),
        ('l', gold.shifted(3).index()),
        ('d', gold.shifted(-4).index()),
    ];
    canvas.stamp(21, 14, &EMBLEM, &key);
    canvas
}

/// The banner's emblem: a bird with spread wings, 22 pixels wide.
const EMBLEM: [&str; 22] = [
    "..........ll..........",
    ".........lggd.........",
    "........lgdgg.........",
    ".........ggg..........",
    "l.........g.........l.",
    "gl.......lgg.......lg.",
    "ggl.....lgggd.....lgg.",
    "gggl...lgggggd...lggg.",
    ".gggllggggggggddgggg..",
    "..gggggggggggggggggd..",
    "...ggggggggggggggdd...",
    "....dgggggggggggd.....",
    "......dd.ggggd.dd.....",
    ".........lggd.........",
    "........lggggd........",
    ".......lgg.ggd........",
    "......lgd...ggd.......",
    ".....lgd.....gd.......",
    "....dd........dd......",
    "......................",
    "......................",
    "......................",
];

/// Draws the sliding door's steel leaf: a bevelled plate with two raised ribs and rivets.
/// It is left-right symmetric, so it looks right from both sides.
fn door_leaf(rng: &mut Rng) -> Canvas {
    let steel = Tone::new(Ramp::Steel, 8);
    let mut canvas = Canvas::filled(steel.index());
    for x in 0..SIDE {
        let streak = rng.between(-1, 0);
        canvas.shift_rect(x, 0, x + 1, SIDE, streak);
    }
    canvas.bevel(0, 0, SIDE, SIDE, 2, 3);
    for (top, bottom) in [(10, 16), (48, 54)] {
        canvas.fill_rect(4, top, 60, bottom, steel.shifted(1).index());
        canvas.bevel(4, top, 60, bottom, 1, 3);
        for x in [7, 19, 31, 43, 55] {
            nail(&mut canvas, x, top + 2);
        }
    }
    // A recessed vertical channel down the middle.
    canvas.fill_rect(29, 18, 35, 46, steel.shifted(-3).index());
    canvas.bevel(29, 18, 35, 46, 1, -2);
    canvas
}

/// The sliding door: a riveted steel leaf with a handle channel.
pub fn door() -> Canvas {
    let mut rng = Rng::new(0xD00A);
    door_leaf(&mut rng)
}

/// The locked door: the steel leaf with a gold lock plate and a keyhole.
pub fn locked_door() -> Canvas {
    let mut rng = Rng::new(0xD00A);
    let mut canvas = door_leaf(&mut rng);
    let gold = Tone::new(Ramp::Gold, 9);
    canvas.fill_rect(24, 22, 40, 42, gold.index());
    canvas.bevel(24, 22, 40, 42, 2, 3);
    canvas.ellipse(32.0, 29.0, 2.6, 2.6, Extra::GunMetal.index());
    canvas.fill_rect(31, 29, 33, 37, Extra::GunMetal.index());
    for (x, y) in [(25, 23), (37, 23), (25, 39), (37, 39)] {
        canvas.set(x, y, gold.shifted(5).index());
    }
    // Gold bands along the ribs mark it as locked from afar.
    for top in [12, 50] {
        canvas.fill_rect(4, top, 60, top + 2, gold.shifted(-1).index());
    }
    canvas
}

/// The door frame's side wall: stone with a steel track the door slides into.
pub fn door_jamb() -> Canvas {
    let mut canvas = grey_stone();
    let steel = Tone::new(Ramp::Steel, 8);
    canvas.fill_rect(20, 0, 44, SIDE, steel.index());
    canvas.bevel(20, 0, 44, SIDE, 2, 3);
    canvas.fill_rect(30, 0, 34, SIDE, steel.shifted(-5).index());
    canvas.fill_rect(29, 0, 30, SIDE, steel.shifted(-3).index());
    canvas.fill_rect(34, 0, 35, SIDE, steel.shifted(3).index());
    for y in (4..SIDE).step_by(12) {
        nail(&mut canvas, 23, y);
        nail(&mut canvas, 39, y);
    }
    for y in 0..SIDE {
        canvas.shift(19, y, -3);
        canvas.shift(44, y, -3);
    }
    canvas
}

/// The exit: steel panels with a lit EXIT sign and a lever switch.
pub fn exit_switch() -> Canvas {
    let mut rng = Rng::new(0xE417);
    let mut canvas = metal_plates_plain(&mut rng);
    // The sign.
    canvas.fill_rect(14, 6, 50, 20, Extra::GunMetal.index());
    canvas.fill_rect(13, 5, 51, 6, Tone::new(Ramp::Steel, 12).index());
    canvas.fill_rect(13, 5, 14, 21, Tone::new(Ramp::Steel, 12).index());
    canvas.fill_rect(13, 20, 51, 21, Tone::new(Ramp::Steel, 3).index());
    canvas.fill_rect(50, 5, 51, 21, Tone::new(Ramp::Steel, 3).index());
    let green = [('#', Extra::BrightGreen.index())];
    canvas.stamp(17, 8, &EXIT_LETTERS, &green);
    // The switch box with its lever, up.
    let box_tone = Tone::new(Ramp::Grey, 7);
    canvas.fill_rect(22, 28, 42, 56, box_tone.index());
    canvas.bevel(22, 28, 42, 56, 2, 3);
    canvas.fill_rect(30, 34, 34, 52, Extra::GunMetal.index());
    canvas.fill_rect(31, 34, 33, 46, Tone::new(Ramp::Grey, 11).index());
    canvas.ellipse(32.0, 34.0, 3.5, 3.5, Extra::BrightRed.index());
    canvas.set(31, 32, Extra::Pink.index());
    canvas.set(31, 33, Extra::Pink.index());
    canvas
}

/// The letters E X I T in a blocky font, 10 pixels high.
const EXIT_LETTERS: [&str; 10] = [
    "#####.##...##.#####.######",
    "#####.##...##.#####.######",
    "##.....##.##....#.....##..",
    "##.....##.##....#.....##..",
    "####....###.....#.....##..",
    "####....###.....#.....##..",
    "##.....##.##....#.....##..",
    "##.....##.##....#.....##..",
    "#####.##...##.#####...##..",
    "#####.##...##.#####...##..",
];

/// Plain brushed steel panels (the exit's background): like [`metal_plates`] but with
/// fewer rivets so the sign and switch stand out.
fn metal_plates_plain(rng: &mut Rng) -> Canvas {
    let mut canvas = Canvas::filled(Tone::new(Ramp::Steel, 2).index());
    for (left, right) in [(0, 31), (32, SIDE - 1)] {
        canvas.fill_rect(left, 0, right, SIDE, Tone::new(Ramp::Steel, 7).index());
        for x in left..right {
            let streak = rng.between(-1, 1);
            canvas.shift_rect(x, 0, x + 1, SIDE, streak);
        }
        canvas.bevel(left, 0, right, SIDE, 2, 3);
        for y in [3, 58] {
            nail(&mut canvas, left + 4, y);
            nail(&mut canvas, right - 6, y);
        }
    }
    canvas
}
