//! Fine angles and their sines and cosines, from a table made at compile time.
//!
//! A full turn is [`ANGLES`] (4096) fine steps, so turning is smooth and 360 degrees brings
//! the camera back exactly where it started. Angle 0 faces east (+x) and [`QUARTER_TURN`]
//! faces south (+y), because y grows southward on the map.
//!
//! Only a quarter wave (1024 entries of 16 bits, 2 KiB) is stored; the other three quarters
//! are read from it by symmetry, which also makes `sin(HALF_TURN - a) == sin(a)` and the
//! other reflection identities hold exactly. The table is computed by a `const fn` with
//! integer arithmetic only (a Taylor series at 2^-30 precision), so the host and the DOS
//! program carry bit-identical tables and no floating point is ever involved.

use crate::fixed::Fixed;

/// Fine angle steps in a full turn.
pub const ANGLES: u16 = 4096;
/// A quarter turn in fine steps: 90 degrees.
pub const QUARTER_TURN: u16 = ANGLES / 4;
/// A half turn in fine steps: 180 degrees.
pub const HALF_TURN: u16 = ANGLES / 2;

/// Entries of the quarter-wave table: angles `0..QUARTER_TURN` (the peak is not stored).
const QUARTER_ENTRIES: usize = QUARTER_TURN as usize;
/// Precision of the table's construction: values are computed in units of 2^-30.
const WORK_BITS: u32 = 30;
/// pi/2 in units of 2^-30, rounded to nearest.
const HALF_PI_WORK: i64 = 1_686_629_713;

/// sin(angle) for a quarter-turn fine angle `0..=QUARTER_TURN`, in units of 2^-30, by the
/// Taylor series x - x^3/3! + x^5/5! - ..., summed until the terms vanish.
const fn quarter_sine_work(angle: usize) -> i64 {
    let x = HALF_PI_WORK * angle as i64 / QUARTER_TURN as i64;
    let x_squared = (x * x) >> WORK_BITS;
    let mut sum = x;
    let mut term = x;
    let mut k = 1;
    while term != 0 {
        let divisor = (2 * k) * (2 * k + 1);
        term = -((term * x_squared) >> WORK_BITS) / divisor;
        sum += term;
        k += 1;
    }
    sum
}

/// The quarter-wave sine table: `SINE_QUARTER[a]` is sin(a fine steps) in 16.16 for
/// `a < QUARTER_TURN`. Entries are `u16` to halve the table (near memory is scarce in DOS);
/// the two entries next to the peak, which would round to 65536, hold 65535 (off by less than
/// 1/65536), and the peak itself, exactly 1, is not stored.
const fn build_quarter_table() -> [u16; QUARTER_ENTRIES] {
    let mut table = [0u16; QUARTER_ENTRIES];
    let round = 1 << (WORK_BITS - 16 - 1);
    let mut angle = 0;
    while angle < QUARTER_ENTRIES {
        let value = (quarter_sine_work(angle) + round) >> (WORK_BITS - 16);
        table[angle] = if value > u16::MAX as i64 {
            u16::MAX
        } else {
            value as u16
        };
        angle += 1;
    }
    table
}

/// sin for fine angles `0..QUARTER_TURN`, 16.16; built at compile time.
static SINE_QUARTER: [u16; QUARTER_ENTRIES] = build_quarter_table();

/// sin for a fine angle in `0..=QUARTER_TURN`.
fn quarter_sine(angle: u16) -> i32 {
    match SINE_QUARTER.get(usize::from(angle)) {
        Some(&value) => i32::from(value),
        None => Fixed::ONE.0,
    }
}

/// The sine of a fine angle (any value; taken modulo [`ANGLES`]).
pub fn sin(angle: u16) -> Fixed {
    let angle = angle % ANGLES;
    let quadrant = angle / QUARTER_TURN;
    let within = angle % QUARTER_TURN;
    match quadrant {
        0 => Fixed(quarter_sine(within)),
        1 => Fixed(quarter_sine(QUARTER_TURN - within)),
        2 => Fixed(-quarter_sine(within)),
        _ => Fixed(-quarter_sine(QUARTER_TURN - within)),
    }
}

/// The cosine of a fine angle (any value; taken modulo [`ANGLES`]).
pub fn cos(angle: u16) -> Fixed {
    sin((angle % ANGLES) + QUARTER_TURN)
}

/// The fine angle nearest to `degrees_x10000 / 10000` degrees (halves round up), in
/// `0..ANGLES`. Used for angles written with four decimals, as in the bench path, so that
/// every tool and test turns them into the same fine angle.
pub const fn angle_from_degrees_x10000(degrees_x10000: i64) -> u16 {
    let full_turn_x10000: i64 = 360 * 10_000;
    let steps =
        (degrees_x10000 * ANGLES as i64 * 2 + full_turn_x10000).div_euclid(2 * full_turn_x10000);
    steps.rem_euclid(ANGLES as i64) as u16
}

/// The unit step towards the compass direction nearest to `angle`: east, south, west or
/// north.
pub const fn cardinal_step(angle: u16) -> (i32, i32) {
    match ((angle % ANGLES + ANGLES / 8) / QUARTER_TURN) % 4 {
        0 => (1, 0),
        1 => (0, 1),
        2 => (-1, 0),
        _ => (0, -1),
    }
}

/// The heading of a step of signs (x, y), one of the eight: east 0, south-east an eighth
/// turn, and so on clockwise (y grows south); (0, 0) counts as north-east.
pub const fn eighth_heading(step: (i32, i32)) -> u16 {
    let eighths = match step {
        (1, 0) => 0,
        (1, 1) => 1,
        (0, 1) => 2,
        (-1, 1) => 3,
        (-1, 0) => 4,
        (-1, -1) => 5,
        (0, -1) => 6,
        _ => 7,
    };
    eighths * (ANGLES / 8)
}

/// The unit step (signs) nearest heading `angle`, of the eight.
pub const fn eighth_step(angle: u16) -> (i32, i32) {
    match ((angle % ANGLES + ANGLES / 16) / (ANGLES / 8)) % 8 {
        0 => (1, 0),
        1 => (1, 1),
        2 => (0, 1),
        3 => (-1, 1),
        4 => (-1, 0),
        5 => (-1, -1),
        6 => (0, -1),
        _ => (1, -1),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn key_angles_are_exact() {
        assert_eq!(sin(0), Fixed::ZERO);
        assert_eq!(sin(QUARTER_TURN), Fixed::ONE);
        assert_eq!(sin(HALF_TURN), Fixed::ZERO);
        assert_eq!(sin(3 * QUARTER_TURN), -Fixed::ONE);
        assert_eq!(cos(0), Fixed::ONE);
        assert_eq!(cos(HALF_TURN), -Fixed::ONE);
        // sin(45 degrees) = 0.70710678..., times 65536 = 46340.95.
        assert_eq!(sin(QUARTER_TURN / 2).0, 46341);
        // 341 fine steps are 29.97 degrees: sin = 0.49956..., times 65536 = 32738.97.
        assert_eq!(sin(341).0, 32739);
    }

    #[test]
    fn the_table_rises_to_one_and_matches_the_sine() {
        // sin(a * 2 pi / 4096) * 65536 from a floating-point sine, rounded; next to the peak
        // the table saturates at 65535.
        let expected = [
            (1, 101),
            (100, 10014),
            (683, 56773),
            (1000, 65492),
            (1021, 65535),
            (1022, 65535),
            (1023, 65535),
        ];
        for (angle, value) in expected {
            assert_eq!(sin(angle).0, value, "sin({angle})");
        }
        let mut last = -1;
        for angle in 0..=QUARTER_TURN {
            let value = sin(angle).0;
            assert!(value >= last, "not rising at {angle}");
            last = value;
        }
    }

    #[test]
    fn reflections_hold_exactly() {
        for angle in 0..ANGLES {
            assert_eq!(sin(HALF_TURN.wrapping_sub(angle) % ANGLES), sin(angle));
            assert_eq!(cos(ANGLES - angle), cos(angle));
            assert_eq!(sin(angle + HALF_TURN), -sin(angle));
        }
    }

    #[test]
    fn degrees_map_to_nearest_fine_step() {
        assert_eq!(angle_from_degrees_x10000(0), 0);
        assert_eq!(angle_from_degrees_x10000(5_6250), 64);
        assert_eq!(angle_from_degrees_x10000(90_0000), QUARTER_TURN);
        assert_eq!(angle_from_degrees_x10000(360_0000), 0);
        assert_eq!(angle_from_degrees_x10000(-90_0000), 3 * QUARTER_TURN);
        // 274.4108 degrees is 3122.19 fine steps.
        assert_eq!(angle_from_degrees_x10000(274_4108), 3122);
    }
}
