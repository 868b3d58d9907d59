//! The layout of VGA memory in unchained 256-colour mode ("mode Y"), which both the drawing
//! code ([`super::vga`]) and the compiled scalers it calls ([`super::scalers`]) write by.
//!
//! With chain 4 off, pixel `x` of row `y` lies in plane `x % 4` at byte `y * 80 + x / 4`:
//! each plane holds a quarter of every row, so one row is [`ROW_BYTES`] bytes of a plane and
//! a column's next pixel down is that many bytes on.

use magic_rays::screen::WIDTH;

/// Bytes of one row in a plane: four pixels a byte, one in each plane.
pub const ROW_BYTES: u16 = WIDTH as u16 / 4;
