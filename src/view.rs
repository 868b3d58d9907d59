//! The view's geometry: which rows the 3D view has, where its horizon lies, and how a
//! column of texels is walked down it.
//!
//! The 3D view is the top [`VIEW_HEIGHT`] rows of the 320x200 frame; the status bar has
//! the rest. The eye is half a wall high, so the horizon is the view's middle row and every
//! wall is centred on it. A wall `2 * half` rows tall ([`span_of_half`]) covers the rows
//! `HORIZON - half .. HORIZON + half`, clipped to the view, and walks its 64-texel column at
//! `64 / (2 * half)` texels a row ([`texture_step`]), anchored so that the horizon reads the
//! texture's middle ([`texture_row_at`]). [`texel_walk`] is the walk itself, the one every
//! textured column of every screen must match pixel for pixel.
//!
//! This is the ground floor of the drawing code: the screen interface, the render stages,
//! the HUD and the DOS program's VGA code all build on it, and it builds on nothing of
//! theirs.

use core::ops::Range;

use crate::fixed::FRACTION_BITS;
use crate::texture::{TEXTURE_SIDE, TexelColumn};

/// Rows of the 3D view, from the top of the frame. Rows `VIEW_HEIGHT..200` are the status bar.
pub const VIEW_HEIGHT: u16 = 160;

/// The row the horizon lies on: the eye is half a wall high, so the view's middle.
pub const HORIZON: u16 = VIEW_HEIGHT / 2;

/// The part of a column a wall covers, and how to walk its texture.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WallSpan {
    /// First view row drawn.
    pub y_start: u16,
    /// One past the last view row drawn (`y_start..y_end`; empty if equal).
    pub y_end: u16,
    /// Texture row of the first drawn pixel, 16.16, in `0..64`.
    pub v_start: u32,
    /// Texture rows per pixel, 16.16.
    pub v_step: u32,
}

/// The texture rows a pixel (16.16) of a wall `2 * half` pixels tall (`half >= 1`): 64 over
/// `2 * half`, rounded down, so the walk never reaches row 64.
#[inline(always)]
pub const fn texture_step(half: u32) -> u32 {
    TEXTURE_ROWS_HALF_16_16 / half
}

/// Half the texture's rows, 16.16: the texture row at the horizon.
const TEXTURE_ROWS_HALF_16_16: u32 = (TEXTURE_SIDE as u32 / 2) << FRACTION_BITS;

/// The texture row (16.16) that view row `y` of a wall walked by `v_step` reads: the row's
/// centre, measured from the horizon, where the texture's middle is.
#[inline(always)]
pub const fn texture_row_at(y: u16, v_step: u32) -> u32 {
    let from_horizon_x2 = 2 * y as i32 + 1 - 2 * HORIZON as i32;
    (TEXTURE_ROWS_HALF_16_16 as i32 + from_horizon_x2 * v_step as i32 / 2) as u32
}

/// The screen span and texture walk of a wall `2 * half` pixels tall, clipped to the view.
///
/// All in 32 bits: `half` is at most 25,859 (at the nearest distance), its step at least
/// 81, and the product of a step with a row's distance from the horizon (at most 161 half
/// rows) stays under 2^29.
pub const fn span_of_half(half: u16) -> WallSpan {
    if half == 0 {
        return WallSpan {
            y_start: HORIZON,
            y_end: HORIZON,
            v_start: TEXTURE_ROWS_HALF_16_16,
            v_step: 0,
        };
    }
    let reach = if half < HORIZON { half } else { HORIZON };
    let (y_start, y_end) = (HORIZON - reach, HORIZON + reach);
    let v_step = texture_step(half as u32);
    WallSpan {
        y_start,
        y_end,
        v_start: texture_row_at(y_start, v_step),
        v_step,
    }
}

/// The texel each row of a column shows: `(y, texels[(v >> 16) & 63])` for each row `y` of
/// `rows`, with `v` (16.16) starting at `v` and growing by `v_step` a row, wrapping. This
/// walk defines the pixels of every textured column, walls' and sprites'
/// ([`crate::screen::Screen::texture_column`]); a screen's faster code must give the same.
pub fn texel_walk(
    texels: &TexelColumn,
    rows: Range<u16>,
    v: u32,
    v_step: u32,
) -> impl Iterator<Item = (u16, u8)> + '_ {
    rows.scan(v, move |v, y| {
        let texel = texels[((*v >> 16) & 63) as usize];
        *v = v.wrapping_add(v_step);
        Some((y, texel))
    })
}
