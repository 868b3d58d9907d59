//! The player's weapons as drawn over the view: the hand and the weapon seen from behind,
//! at the bottom centre of the 64x64 image, standing on its bottom row (row 63).
//!
//! Four weapons (knife, pistol, machine gun, chain gun) of five frames each, weapon-major, in
//! the layout of `magic_rays::things` (`weapon_frame`): 0 ready, 1 to 4 the attack, frame 2
//! the shot with its muzzle flash (the knife's: the stab, the blade thrust furthest forward).
//! The game draws the image magnified twice, so it is 128 pixels high over the view; the
//! weapon itself keeps to the lower part and the middle columns, and a gun's flash rises
//! above its muzzle.

use super::canvas::{Canvas, Tone};
use crate::palette::{Extra, Ramp};

/// How many steps the outline is darkened.
const OUTLINE: i32 = 2;
/// Frames of each weapon.
const FRAMES: u16 = 5;
/// The frame with the shot.
const SHOT_FRAME: u16 = 2;
/// How far each frame lifts a gun, in rows: it rises to fire and kicks up with the shot.
const GUN_LIFT: [i32; FRAMES as usize] = [0, 2, 4, 3, 1];

/// Frame `frame` of the weapons (0..20): weapon `frame / 5`, frame `frame % 5`.
pub fn weapon(frame: u16) -> Canvas {
    let (weapon, step) = (frame / FRAMES, frame % FRAMES);
    let mut canvas = Canvas::transparent();
    match weapon {
        0 => knife(&mut canvas, step),
        1 => pistol(&mut canvas, step),
        2 => machine_gun(&mut canvas, step),
        _ => chain_gun(&mut canvas, step),
    }
    canvas.outline(OUTLINE);
    canvas
}

/// The sleeve's colour: the player's dark green-grey jacket.
const SLEEVE: Tone = Tone::new(Ramp::Moss, 4);
/// The hand's colour.
const SKIN: Tone = Tone::new(Ramp::Flesh, 10);

/// A hand seen from behind round a grip at (`x`, `y`), `width` pixels wide: the back of
/// the hand, four curled fingers across its top, the thumb over its left side, and the
/// sleeve with a cuff running down to the bottom edge.
fn hand(canvas: &mut Canvas, x: f64, y: f64, width: f64) {
    let sleeve_top = (y + width * 0.2).floor() as i32;
    for row in sleeve_top..64 {
        let spread = f64::from(row - sleeve_top) * 0.25;
        canvas.cylinder(
            x + spread * 0.5,
            row,
            row + 1,
            width * 0.55 + spread,
            SLEEVE,
        );
    }
    let cuff = Tone::new(Ramp::Moss, 7);
    canvas.cylinder(x, sleeve_top, sleeve_top + 2, width * 0.56, cuff);
    canvas.shaded_ellipse(
        x,
        y + width * 0.05,
        width * 0.46,
        width * 0.34,
        SKIN.shifted(-1),
    );
    // The fingers, curled round the grip: a row of knuckles, each a small lit ball with a
    // dark crease between it and the next.
    let finger = width / 4.0;
    for number in 0..4 {
        let cx = x - width * 0.375 + finger * (f64::from(number) + 0.5);
        canvas.shaded_ellipse(cx, y - width * 0.16, finger * 0.55, width * 0.2, SKIN);
    }
    for number in 1..4 {
        let crease = (x - width * 0.375 + finger * f64::from(number)).floor() as i32;
        let top = (y - width * 0.3).floor() as i32;
        for row in top..top + (width * 0.25) as i32 {
            canvas.shift(crease, row, -2);
        }
    }
    // The thumb, pressed along the grip's left side.
    canvas.shaded_ellipse(
        x - width * 0.42,
        y - width * 0.1,
        width * 0.14,
        width * 0.26,
        SKIN,
    );
}

/// The knife: a blade held upright, pulled back and then stabbed forward (smaller, higher,
/// towards the middle) and brought back.
fn knife(canvas: &mut Canvas, step: u16) {
    // The hand's place and the blade's tip, per frame.
    let (hand_x, hand_y, tip_x, tip_y): (f64, f64, i32, i32) = match step {
        0 => (36.0, 52.0, 29, 22),
        1 => (37.0, 57.0, 34, 30),
        2 => (31.0, 44.0, 27, 16),
        3 => (33.0, 48.0, 28, 20),
        _ => (38.0, 54.0, 33, 26),
    };
    let base_x = hand_x.floor() as i32 - 1;
    let base_y = hand_y.floor() as i32 - 6;
    blade(canvas, (base_x, base_y), (tip_x, tip_y), 3);
    let guard = Tone::new(Ramp::Gold, 8);
    canvas.fill_rect(base_x - 5, base_y, base_x + 6, base_y + 3, guard.index());
    canvas.bevel(base_x - 5, base_y, base_x + 6, base_y + 3, 1, 2);
    canvas.fill_rect(
        base_x - 2,
        base_y + 3,
        base_x + 3,
        base_y + 6,
        Tone::new(Ramp::Brown, 5).index(),
    );
    hand(canvas, hand_x, hand_y, 15.0);
}

/// A blade from its base, `half` pixels either side of `base`, narrowing to a point at `tip`:
/// steel, its left edge lit and its right edge in shadow.
fn blade(canvas: &mut Canvas, base: (i32, i32), tip: (i32, i32), half: i32) {
    let steel = Tone::new(Ramp::Grey, 11);
    for y in tip.1..=base.1 {
        let t = f64::from(y - tip.1) / f64::from((base.1 - tip.1).max(1));
        let centre = f64::from(tip.0) + f64::from(base.0 - tip.0) * t;
        let width = f64::from(half) * t.sqrt();
        let (left, right) = (
            (centre - width).round() as i32,
            (centre + width).round() as i32,
        );
        for x in left..=right {
            let tone = if x == left {
                steel.shifted(3)
            } else if x == right {
                steel.shifted(-3)
            } else {
                steel
            };
            canvas.set(x, y, tone.index());
        }
    }
    canvas.set(tip.0, tip.1, Extra::White.index());
}

/// A gun's body seen from behind: a block `half` pixels either side of column 32 from row
/// `top` to `bottom`, its top face lighter, with the rear sight's two posts on top.
fn gun_body(canvas: &mut Canvas, top: i32, bottom: i32, half: i32, tone: Tone) {
    canvas.fill_rect(32 - half, top, 32 + half, bottom, tone.index());
    canvas.bevel(32 - half, top, 32 + half, bottom, 1, 2);
    canvas.shift_rect(32 - half + 1, top + 1, 32 + half - 1, top + 3, 2);
    for post in [32 - half + 1, 32 + half - 2] {
        canvas.fill_rect(post, top - 2, post + 1, top, tone.shifted(-1).index());
    }
}

/// The muzzle flash: a star of fire centred on (`x`, `y`), `size` pixels from the centre to
/// the tips of its long rays.
fn flash(canvas: &mut Canvas, x: i32, y: i32, size: i32) {
    let ray = Tone::new(Ramp::Orange, 12).index();
    for (dx, dy, length) in [
        (0, -1, size),
        (1, 0, size * 3 / 4),
        (-1, 0, size * 3 / 4),
        (1, -1, size * 2 / 3),
        (-1, -1, size * 2 / 3),
        (1, 1, size / 3),
        (-1, 1, size / 3),
    ] {
        for wide in [0, 1] {
            canvas.line(x + wide, y, x + wide + dx * length, y + dy * length, ray);
        }
    }
    let radius = f64::from(size) * 0.45;
    let (cx, cy) = (f64::from(x) + 0.5, f64::from(y) + 0.5);
    canvas.ellipse(cx, cy, radius, radius * 0.9, Extra::Yellow.index());
    canvas.ellipse(
        cx,
        cy,
        radius * 0.55,
        radius * 0.5,
        Extra::LampLight.index(),
    );
}

/// The pistol: a slide seen from behind over the hand, the barrel pointing into the view.
fn pistol(canvas: &mut Canvas, step: u16) {
    let lift = GUN_LIFT[usize::from(step)];
    let top = 32 - lift;
    if step == SHOT_FRAME {
        flash(canvas, 32, top - 5, 9);
    }
    gun_body(canvas, top, top + 16, 5, Tone::new(Ramp::Steel, 5));
    // The front sight, straight ahead beyond the rear sight's notch.
    canvas.fill_rect(31, top - 1, 33, top + 1, Tone::new(Ramp::Steel, 2).index());
    hand(canvas, 32.5, f64::from(top) + 20.0, 16.0);
}

/// The machine gun: a longer receiver with a barrel shroud, held by the right hand at its
/// grip and the left under the magazine.
fn machine_gun(canvas: &mut Canvas, step: u16) {
    let lift = GUN_LIFT[usize::from(step)];
    let top = 28 - lift;
    if step == SHOT_FRAME {
        flash(canvas, 32, top - 8, 12);
    }
    let steel = Tone::new(Ramp::Steel, 4);
    canvas.cylinder(32.0, top - 5, top + 2, 3.0, steel.shifted(1));
    for ring in [top - 3, top - 1] {
        canvas.shift_rect(29, ring, 36, ring + 1, -2);
    }
    gun_body(canvas, top + 2, top + 22, 6, steel);
    // The magazine's end, jutting out to the left, and the left hand on it.
    canvas.fill_rect(
        17,
        top + 12,
        26,
        top + 17,
        Tone::new(Ramp::Steel, 2).index(),
    );
    hand(canvas, 19.0, f64::from(top) + 18.0, 13.0);
    hand(canvas, 33.0, f64::from(top) + 26.0, 16.0);
}

/// The chain gun: a wide housing round a bundle of four barrels, a handle on top and a
/// hand on either side; the barrels turn a quarter of their spacing each frame.
fn chain_gun(canvas: &mut Canvas, step: u16) {
    let lift = GUN_LIFT[usize::from(step)];
    let top = 30 - lift;
    if step == SHOT_FRAME {
        flash(canvas, 32, top - 8, 14);
    }
    let steel = Tone::new(Ramp::Steel, 5);
    // The barrels' ends over the housing, lit in turn as the bundle spins.
    for barrel in 0..4u16 {
        let x = 24.5 + f64::from(barrel) * 5.0 + f64::from(step % 2);
        let lit = if barrel == step % 4 { 2 } else { 0 };
        canvas.shaded_ellipse(x, f64::from(top) + 1.0, 2.4, 2.4, steel.shifted(lit));
        canvas.set(x.floor() as i32, top + 1, Extra::GunMetal.index());
    }
    gun_body(canvas, top + 3, top + 22, 11, steel);
    canvas.cylinder(32.0, top + 6, top + 19, 8.0, steel.shifted(-1));
    let handle = Tone::new(Ramp::Steel, 3).index();
    canvas.fill_rect(26, top + 3, 38, top + 4, handle);
    hand(canvas, 18.0, f64::from(top) + 22.0, 14.0);
    hand(canvas, 46.0, f64::from(top) + 22.0, 14.0);
}
