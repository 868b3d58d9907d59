//! The decoration and pickup sprites: 64x64 with transparency, standing on the bottom row
//! (row 63) and centred on column 32, except the lamp, which hangs from the top row.
//!
//! Round things are lit ellipsoids and cylinders ([`Canvas::shaded_ellipse`],
//! [`Canvas::cylinder`]); every sprite gets a soft dark outline at the end so it reads
//! against any wall.

use super::canvas::{Canvas, Rng, Tone, sin_cos};
use crate::palette::{Extra, Ramp, TRANSPARENT};

/// How many steps the outline of a sprite is darkened.
const OUTLINE: i32 = 2;

/// A stone column with a plinth and a capital, floor to ceiling.
pub fn pillar() -> Canvas {
    let stone = Tone::new(Ramp::Stone, 9);
    let mut canvas = Canvas::transparent();
    canvas.cylinder(32.0, 8, 54, 9.0, stone);
    // Fluting: darker grooves down the shaft.
    for groove in [-6, -2, 2, 6] {
        for y in 10..52 {
            canvas.shift(32 + groove, y, -2);
        }
    }
    for (left, top, right, bottom) in [
        (17, 0, 47, 4),
        (20, 4, 44, 8),
        (20, 53, 44, 57),
        (17, 57, 47, 64),
    ] {
        canvas.fill_rect(left, top, right, bottom, stone.index());
        canvas.bevel(left, top, right, bottom, 1, 3);
    }
    canvas.noise(&mut Rng::new(0x9111), 0, 0, 64, 64, 30);
    canvas.outline(OUTLINE);
    canvas
}

/// A green-shaded ceiling lamp on a chain, its bulb glowing.
pub fn lamp() -> Canvas {
    let mut canvas = Canvas::transparent();
    for y in 0..11 {
        let link = if y % 3 == 0 { 6 } else { 10 };
        canvas.set(31, y, Tone::new(Ramp::Grey, link).index());
        canvas.set(32, y, Tone::new(Ramp::Grey, link - 3).index());
    }
    canvas.shaded_ellipse(32.0, 23.0, 3.5, 3.0, Tone::new(Ramp::Gold, 14));
    canvas.ellipse(32.0, 23.5, 2.0, 1.5, Extra::LampLight.index());
    let shade = Tone::new(Ramp::Green, 8);
    canvas.for_ellipse(32.0, 21.0, 13.0, 10.0, |canvas, x, y, normal| {
        if y < 21 {
            canvas.set(x, y, shade.shifted(super::canvas::light(normal)).index());
        }
    });
    canvas.fill_rect(18, 20, 47, 22, Tone::new(Ramp::Gold, 9).index());
    canvas.bevel(18, 20, 47, 22, 1, 2);
    canvas.fill_rect(29, 10, 35, 12, Tone::new(Ramp::Gold, 8).index());
    canvas.outline(OUTLINE);
    canvas
}

/// A potted plant: a terracotta pot with drooping leaves.
pub fn plant() -> Canvas {
    let mut canvas = Canvas::transparent();
    let mut rng = Rng::new(0x9A47);
    let leaf = Tone::new(Ramp::Green, 8);
    for (angle, length) in [
        (-70.0, 20.0),
        (70.0, 20.0),
        (-40.0, 24.0),
        (40.0, 24.0),
        (-15.0, 26.0),
        (15.0, 25.0),
        (-55.0, 16.0),
        (55.0, 17.0),
        (0.0, 22.0),
    ] {
        frond(&mut canvas, angle, length, leaf.shifted(rng.between(-1, 1)));
    }
    let pot = Tone::new(Ramp::Orange, 6);
    for y in 48..64 {
        let radius = 8.0 - f64::from(y - 48) * 0.18;
        canvas.cylinder(32.0, y, y + 1, radius, pot);
    }
    canvas.cylinder(32.0, 45, 49, 9.5, pot.shifted(1));
    for x in 23..42 {
        canvas.shift(x, 48, -3);
    }
    canvas.outline(OUTLINE);
    canvas
}

/// One leaf of the plant: a chain of shrinking lit ellipses from the pot's rim, leaving at
/// `angle` degrees from the vertical and drooping under its own weight.
fn frond(canvas: &mut Canvas, angle: f64, length: f64, tone: Tone) {
    let (sine, cosine) = sin_cos(angle);
    let steps = (length * 2.0) as i32;
    for step in 0..steps {
        let t = f64::from(step) / f64::from(steps);
        let along = t * length;
        let droop = t * t * length * 0.6 * sine.abs();
        let x = 32.0 + sine * along * 1.1;
        let y = 46.0 - cosine * along + droop;
        let width = 3.2 * (1.0 - t) * (t * 4.0).min(1.0) + 0.6;
        canvas.shaded_ellipse(x, y, width, width * 0.8, tone);
    }
}

/// A wooden barrel with iron hoops.
pub fn barrel() -> Canvas {
    let mut canvas = Canvas::transparent();
    let wood = Tone::new(Ramp::Brown, 8);
    let iron = Tone::new(Ramp::Steel, 6);
    let radius_at = |y: i32| {
        let t = f64::from(y - 26) / 38.0;
        11.0 + 3.0 * (1.0 - (2.0 * t - 1.0) * (2.0 * t - 1.0))
    };
    for y in 26..64 {
        let is_hoop = [29, 30, 44, 45, 59, 60].contains(&y);
        canvas.cylinder(
            32.0,
            y,
            y + 1,
            radius_at(y),
            if is_hoop { iron } else { wood },
        );
    }
    // Staves: dark seams at regular angles around the barrel.
    for angle in [-60.0, -30.0, 0.0, 30.0, 60.0] {
        let (sine, _) = sin_cos(angle);
        for y in 27..64 {
            canvas.shift((32.0 + sine * radius_at(y)).floor() as i32, y, -2);
        }
    }
    canvas.ellipse(32.0, 27.0, 11.0, 2.6, wood.shifted(-2).index());
    canvas.ellipse(32.0, 27.3, 9.0, 1.8, wood.shifted(-4).index());
    canvas.outline(OUTLINE);
    canvas
}

/// A wooden table with four legs.
pub fn table() -> Canvas {
    let mut canvas = Canvas::transparent();
    let wood = Tone::new(Ramp::Brown, 9);
    // Back legs, in shadow, then the top, the apron and the front legs.
    for left in [15, 46] {
        canvas.fill_rect(left, 40, left + 3, 58, wood.shifted(-4).index());
    }
    canvas.fill_rect(8, 34, 56, 38, wood.shifted(2).index());
    canvas.fill_rect(5, 38, 59, 41, wood.index());
    canvas.bevel(5, 38, 59, 41, 1, 2);
    canvas.fill_rect(8, 41, 56, 45, wood.shifted(-2).index());
    for left in [8, 52] {
        canvas.fill_rect(left, 41, left + 4, 64, wood.shifted(-1).index());
        canvas.bevel(left, 41, left + 4, 64, 1, 2);
    }
    canvas.noise(&mut Rng::new(0x7AB1), 0, 0, 64, 64, 20);
    canvas.outline(OUTLINE);
    canvas
}

/// A gold cup with red and blue gems.
pub fn treasure() -> Canvas {
    let mut canvas = Canvas::transparent();
    let gold = Tone::new(Ramp::Gold, 10);
    canvas.shaded_ellipse(32.0, 61.0, 8.0, 3.0, gold);
    canvas.cylinder(32.0, 50, 60, 2.0, gold);
    canvas.shaded_ellipse(32.0, 52.0, 3.2, 1.8, gold);
    canvas.for_ellipse(32.0, 40.0, 11.0, 10.0, |canvas, x, y, normal| {
        if y >= 40 {
            canvas.set(x, y, gold.shifted(super::canvas::light(normal)).index());
        }
    });
    canvas.ellipse(32.0, 40.0, 11.0, 2.5, gold.shifted(-4).index());
    canvas.ellipse(32.0, 40.8, 9.0, 1.5, Extra::DeepGold.index());
    for (x, y, index) in [
        (27, 44, Tone::new(Ramp::Red, 9).index()),
        (32, 45, Tone::new(Ramp::Blue, 9).index()),
        (37, 44, Tone::new(Ramp::Red, 9).index()),
    ] {
        canvas.fill_rect(x - 1, y, x + 1, y + 2, index);
        canvas.set(x - 1, y, Extra::White.index());
    }
    canvas.outline(OUTLINE);
    canvas
}

/// A wooden chest with gold bands and a lock.
pub fn chest() -> Canvas {
    let mut canvas = Canvas::transparent();
    let wood = Tone::new(Ramp::Brown, 8);
    let gold = Tone::new(Ramp::Gold, 9);
    canvas.for_ellipse(32.0, 46.0, 18.0, 9.0, |canvas, x, y, normal| {
        if y < 46 {
            canvas.set(x, y, wood.shifted(super::canvas::light(normal) + 1).index());
        }
    });
    canvas.fill_rect(14, 46, 50, 64, wood.index());
    for y in [52, 58] {
        canvas.shift_rect(14, y, 50, y + 1, -3);
    }
    canvas.bevel(14, 46, 50, 64, 1, 2);
    canvas.shift_rect(14, 45, 50, 47, -3);
    for left in [18, 43] {
        for y in 37..64 {
            for x in left..left + 3 {
                if canvas.get(x, y) != Some(TRANSPARENT) {
                    canvas.set(x, y, gold.shifted(if x == left { 2 } else { 0 }).index());
                }
            }
        }
    }
    canvas.fill_rect(29, 44, 36, 52, gold.index());
    canvas.bevel(29, 44, 36, 52, 1, 3);
    canvas.fill_rect(32, 47, 33, 50, Extra::GunMetal.index());
    canvas.outline(OUTLINE);
    canvas
}

/// A white first-aid kit with a red cross.
pub fn health() -> Canvas {
    let mut canvas = Canvas::transparent();
    let white = Tone::new(Ramp::Grey, 13);
    canvas.fill_rect(22, 41, 42, 44, Tone::new(Ramp::Grey, 6).index());
    canvas.fill_rect(24, 41, 40, 42, TRANSPARENT);
    canvas.fill_rect(17, 44, 47, 47, white.shifted(2).index());
    canvas.fill_rect(16, 47, 48, 64, white.index());
    canvas.bevel(16, 47, 48, 64, 1, 3);
    let red = Tone::new(Ramp::Red, 8).index();
    canvas.fill_rect(29, 49, 35, 62, red);
    canvas.fill_rect(25, 53, 39, 58, red);
    canvas.outline(OUTLINE);
    canvas
}

/// The metal a key is made of.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KeyMetal {
    /// The gold key.
    Gold,
    /// The silver key.
    Silver,
}

/// A key standing on its tip: a ring, a shaft and a two-toothed bit.
pub fn key(metal: KeyMetal) -> Canvas {
    let tone = match metal {
        KeyMetal::Gold => Tone::new(Ramp::Gold, 10),
        KeyMetal::Silver => Tone::new(Ramp::Grey, 11),
    };
    let mut canvas = Canvas::transparent();
    canvas.shaded_ellipse(32.0, 43.0, 6.5, 6.5, tone);
    canvas.ellipse(32.0, 43.0, 2.8, 2.8, TRANSPARENT);
    canvas.cylinder(32.0, 49, 64, 1.8, tone);
    for (top, right) in [(55, 38), (60, 37)] {
        canvas.fill_rect(34, top, right, top + 3, tone.index());
        canvas.bevel(34, top, right, top + 3, 1, 2);
    }
    canvas.outline(OUTLINE);
    canvas
}

/// An ammunition clip: a dark steel magazine standing on the floor, brass rounds showing at
/// its mouth, two loose rounds beside it.
pub fn clip() -> Canvas {
    let mut canvas = Canvas::transparent();
    let steel = Tone::new(Ramp::Steel, 5);
    let brass = Tone::new(Ramp::Gold, 10);
    // The magazine leans a little: each row a pixel further right every six rows.
    for y in 40..64 {
        let left = 26 + (63 - y) / 6;
        canvas.fill_rect(left, y, left + 10, y + 1, steel.index());
        canvas.shift(left, y, 3);
        canvas.shift(left + 9, y, -3);
    }
    for y in [46, 52, 58] {
        canvas.shift_rect(27, y, 38, y + 1, -2);
    }
    canvas.shaded_ellipse(34.5, 39.0, 3.5, 2.2, brass);
    canvas.shaded_ellipse(34.5, 36.5, 1.8, 1.6, Tone::new(Ramp::Orange, 9));
    for left in [42, 46] {
        canvas.fill_rect(left, 60, left + 3, 64, brass.index());
        canvas.bevel(left, 60, left + 3, 64, 1, 2);
        canvas.fill_rect(left, 58, left + 3, 60, Tone::new(Ramp::Orange, 9).index());
    }
    canvas.outline(OUTLINE);
    canvas
}

/// A gun lying on the floor in profile, muzzle to the right: its receiver from `body.0` to
/// `body.1` (columns) over rows `top..top + depth`, a barrel to `muzzle`, a grip and a
/// magazine under the receiver, and a stock to the left.
fn gun_in_profile(canvas: &mut Canvas, body: (i32, i32), top: i32, depth: i32, muzzle: i32) {
    let steel = Tone::new(Ramp::Steel, 6);
    let dark = Tone::new(Ramp::Steel, 3);
    let (left, right) = body;
    let barrel_y = top + depth / 2;
    canvas.fill_rect(right, barrel_y - 1, muzzle, barrel_y + 1, dark.index());
    canvas.shift_rect(right, barrel_y - 1, muzzle, barrel_y, 3);
    canvas.fill_rect(
        muzzle - 2,
        barrel_y - 3,
        muzzle - 1,
        barrel_y - 1,
        dark.index(),
    );
    canvas.fill_rect(left, top, right, top + depth, steel.index());
    canvas.bevel(left, top, right, top + depth, 1, 3);
    // The grip behind the magazine, the magazine ahead of it, both down to the floor.
    let grip = left + (right - left) / 4;
    canvas.fill_rect(
        grip,
        top + depth,
        grip + 4,
        64,
        Tone::new(Ramp::Brown, 5).index(),
    );
    canvas.bevel(grip, top + depth, grip + 4, 64, 1, 2);
    let magazine = left + (right - left) / 2;
    canvas.fill_rect(magazine, top + depth, magazine + 4, 63, dark.index());
    canvas.bevel(magazine, top + depth, magazine + 4, 63, 1, 2);
    // A folding stock of steel struts back to a shoulder plate.
    let stock = (left - 12).max(2);
    canvas.line(left, top + 1, stock, top + 2, dark.index());
    canvas.line(left, top + depth - 2, stock, top + depth + 1, dark.index());
    canvas.fill_rect(stock, top, stock + 2, top + depth + 3, dark.index());
}

/// The machine gun as a pickup: a submachine gun lying on the floor in profile.
pub fn machine_gun() -> Canvas {
    let mut canvas = Canvas::transparent();
    gun_in_profile(&mut canvas, (20, 44), 50, 6, 56);
    canvas.outline(OUTLINE);
    canvas
}

/// The chain gun as a pickup: a heavy gun in profile, four barrels in a bundle ahead of a
/// deep body with a carrying handle and an ammunition drum.
pub fn chain_gun() -> Canvas {
    let mut canvas = Canvas::transparent();
    let steel = Tone::new(Ramp::Steel, 6);
    for (row, lift) in [(0, 3), (1, 1), (2, -1), (3, -3)] {
        let y = 51 + row * 2;
        canvas.fill_rect(36, y, 60, y + 2, steel.shifted(lift).index());
    }
    for x in [44, 52] {
        canvas.fill_rect(x, 50, x + 2, 59, Tone::new(Ramp::Steel, 3).index());
    }
    canvas.fill_rect(58, 50, 61, 59, Tone::new(Ramp::Steel, 4).index());
    gun_in_profile(&mut canvas, (12, 38), 46, 12, 38);
    canvas.shaded_ellipse(30.0, 59.0, 5.0, 4.0, Tone::new(Ramp::Moss, 6));
    // The handle over the body.
    let handle = Tone::new(Ramp::Steel, 4).index();
    canvas.fill_rect(18, 41, 34, 43, handle);
    canvas.fill_rect(18, 43, 20, 46, handle);
    canvas.fill_rect(32, 43, 34, 46, handle);
    canvas.outline(OUTLINE);
    canvas
}

/// Food: a roast chicken on a white plate.
pub fn food() -> Canvas {
    let mut canvas = Canvas::transparent();
    let plate = Tone::new(Ramp::Grey, 13);
    canvas.shaded_ellipse(32.0, 60.0, 17.0, 4.0, plate);
    canvas.ellipse(32.0, 59.0, 12.5, 2.6, plate.shifted(-2).index());
    let roast = Tone::new(Ramp::Orange, 7);
    canvas.shaded_ellipse(31.0, 52.0, 11.0, 7.0, roast);
    // The drumsticks, each ending in a bare bone.
    for (side, bone_x) in [(-1.0, 16), (1.0, 46)] {
        canvas.shaded_ellipse(31.0 + side * 9.0, 55.0, 5.0, 3.5, roast.shifted(1));
        let bone = Tone::new(Ramp::Grey, 14).index();
        canvas.fill_rect(
            bone_x.min(bone_x + 2),
            53,
            bone_x.max(bone_x + 2) + 1,
            55,
            bone,
        );
    }
    canvas.noise(&mut Rng::new(0xF00D), 18, 44, 46, 58, 60);
    canvas.outline(OUTLINE);
    canvas
}
