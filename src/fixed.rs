//! 16.16 fixed-point numbers: the core's only kind of fraction.
//!
//! The core runs on a 386 without a floating-point unit and must give the same pixels on the
//! host and in DOS, so every fractional quantity (positions, directions, distances, texture
//! coordinates) is a [`Fixed`]: an `i32` counting 1/65536ths, as in Wolfenstein 3D.
//! Products and quotients go through `i64` so they cannot overflow in the middle.
//!
//! [`Fixed::mul`] and [`Fixed::div`] round toward zero, like integer division. That makes
//! them odd-symmetric (`(-a) * b == -(a * b)`), which is what lets a mirrored camera in a
//! mirrored room produce exactly the mirrored frame.

use core::ops::{Add, AddAssign, Neg, Sub, SubAssign};

/// Fraction bits of a [`Fixed`].
pub const FRACTION_BITS: u32 = 16;

/// A signed 16.16 fixed-point number: `Fixed(raw)` is `raw / 65536`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Fixed(pub i32);

impl Fixed {
    /// Zero.
    pub const ZERO: Self = Self(0);
    /// One.
    pub const ONE: Self = Self(1 << FRACTION_BITS);
    /// One half.
    pub const HALF: Self = Self(1 << (FRACTION_BITS - 1));
    /// The largest value, a little under 32768; used as "infinitely far".
    pub const MAX: Self = Self(i32::MAX);

    /// The whole number `n` (which must lie in -32768..32768).
    pub const fn from_int(n: i32) -> Self {
        Self(n << FRACTION_BITS)
    }

    /// The fraction `numerator / denominator`, rounded toward zero.
    pub const fn from_ratio(numerator: i32, denominator: i32) -> Self {
        Self((((numerator as i64) << FRACTION_BITS) / denominator as i64) as i32)
    }

    /// The product, rounded toward zero.
    pub const fn mul(self, other: Self) -> Self {
        Self(((self.0 as i64 * other.0 as i64) / (1 << FRACTION_BITS)) as i32)
    }

    /// The quotient, rounded toward zero; the divisor must not be zero.
    pub const fn div(self, other: Self) -> Self {
        Self((((self.0 as i64) << FRACTION_BITS) / other.0 as i64) as i32)
    }

    /// The largest whole number not above `self`.
    pub const fn floor(self) -> i32 {
        self.0 >> FRACTION_BITS
    }

    /// The part above [`Fixed::floor`], in `0..1`.
    pub const fn frac(self) -> Self {
        Self(self.0 & ((1 << FRACTION_BITS) - 1))
    }

    /// The absolute value.
    pub const fn abs(self) -> Self {
        Self(self.0.abs())
    }

    /// The smaller of the two.
    pub const fn min(self, other: Self) -> Self {
        if self.0 < other.0 { self } else { other }
    }

    /// The larger of the two.
    pub const fn max(self, other: Self) -> Self {
        if self.0 > other.0 { self } else { other }
    }
}

impl Add for Fixed {
    type Output = Self;
    fn add(self, other: Self) -> Self {
        Self(self.0 + other.0)
    }
}

impl AddAssign for Fixed {
    fn add_assign(&mut self, other: Self) {
        self.0 += other.0;
    }
}

impl Sub for Fixed {
    type Output = Self;
    fn sub(self, other: Self) -> Self {
        Self(self.0 - other.0)
    }
}

impl SubAssign for Fixed {
    fn sub_assign(&mut self, other: Self) {
        self.0 -= other.0;
    }
}

impl Neg for Fixed {
    type Output = Self;
    fn neg(self) -> Self {
        Self(-self.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn whole_numbers_and_ratios() {
        assert_eq!(Fixed::from_int(3).0, 3 * 65536);
        assert_eq!(Fixed::from_ratio(1, 2), Fixed::HALF);
        assert_eq!(Fixed::from_ratio(-1, 4).0, -16384);
        assert_eq!(Fixed::from_ratio(1, 3).0, 21845);
    }

    #[test]
    fn mul_and_div_round_toward_zero_symmetrically() {
        let a = Fixed(3);
        let half = Fixed::HALF;
        assert_eq!(a.mul(half), Fixed(1));
        assert_eq!((-a).mul(half), Fixed(-1));
        assert_eq!(
            Fixed::from_int(7).div(Fixed::from_int(2)),
            Fixed::from_ratio(7, 2)
        );
        assert_eq!(Fixed::from_int(-7).div(Fixed::from_int(2)).0, -(7 << 15));
        // The intermediate product does not overflow.
        assert_eq!(
            Fixed::from_int(30000)
                .mul(Fixed::from_ratio(1, 1000))
                .floor(),
            29
        );
    }

    #[test]
    fn floor_and_frac_split_negative_numbers_downward() {
        let x = Fixed::from_ratio(-5, 4);
        assert_eq!(x.floor(), -2);
        assert_eq!(x.frac(), Fixed::from_ratio(3, 4));
        assert_eq!(Fixed::from_ratio(5, 4).floor(), 1);
        assert_eq!(x.abs(), Fixed::from_ratio(5, 4));
    }
}
