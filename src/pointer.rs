//! The mouse's pointer over the menus: where it is, from the driver's motion, and the small
//! arrow that shows it.
//!
//! Why the game keeps the place itself rather than asking the driver (INT 33h function 3):
//! the drivers' ranges differ by video mode and by driver (mode 13h is 640 columns wide to
//! most, 320 to some), while the motion counters (mickeys) mean the same to all. The place
//! is the motion added up, two mickeys a pixel both ways (the drivers' usual 8 mickeys to 8
//! of their pixels across, 16 to 8 down, on a 640x200 range), held inside the menu's panel:
//! the panel is drawn whole each frame, so the arrow, which is drawn only inside it, never
//! leaves a mark on the paused view around it.

use crate::hud::HudColours;
use crate::menu::{PANEL_X, PANEL_Y};
use crate::screen::Screen;

/// Mickeys of motion to one pixel of the pointer.
pub const MICKEYS_PER_PIXEL: i32 = 2;

/// The arrow's rows, top first: its outline, one bit a column (bit 0 the leftmost, at the
/// pointer's place).
const ARROW_OUTLINE: [u8; 10] = [
    0b000_0001, 0b000_0011, 0b000_0101, 0b000_1001, 0b001_0001, 0b010_0001, 0b100_0001, 0b111_1001,
    0b000_0101, 0b000_0011,
];
/// The arrow's inside, row by row as [`ARROW_OUTLINE`].
const ARROW_FILL: [u8; 10] = [
    0, 0, 0b000_0010, 0b000_0110, 0b000_1110, 0b001_1110, 0b011_1110, 0b000_0110, 0b000_0010, 0,
];

/// The pointer's place, kept in mickeys so that slow motion adds up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Pointer {
    x: i32,
    y: i32,
}

impl Pointer {
    /// The pointer at the middle of the screen, where it is put each time the menu opens.
    pub const CENTRE: Self = Self {
        x: 160 * MICKEYS_PER_PIXEL,
        y: 100 * MICKEYS_PER_PIXEL,
    };

    /// The pointer moved by `across` and `down` mickeys, held inside the panel.
    pub fn moved(self, across: i16, down: i16) -> Self {
        let hold = |at: i32, by: i16, (low, high): (u16, u16)| {
            (at + i32::from(by)).clamp(
                i32::from(low) * MICKEYS_PER_PIXEL,
                i32::from(high) * MICKEYS_PER_PIXEL - 1,
            )
        };
        Self {
            x: hold(self.x, across, PANEL_X),
            y: hold(self.y, down, PANEL_Y),
        }
    }

    /// The pixel the arrow's tip is at: column, row.
    pub const fn place(&self) -> (u16, u16) {
        (
            (self.x / MICKEYS_PER_PIXEL) as u16,
            (self.y / MICKEYS_PER_PIXEL) as u16,
        )
    }

    /// Draws the arrow, its tip at [`Pointer::place`], in the text's colour with a shadow's
    /// outline; what would fall outside the panel is not drawn.
    pub fn draw<S: Screen + ?Sized>(&self, screen: &mut S, colours: &HudColours) {
        let (tip_x, tip_y) = self.place();
        for (row, (outline, fill)) in ARROW_OUTLINE.iter().zip(ARROW_FILL).enumerate() {
            let y = tip_y + row as u16;
            for column in 0..8u16 {
                let x = tip_x + column;
                let colour = if outline >> column & 1 != 0 {
                    colours.text_shadow
                } else if fill >> column & 1 != 0 {
                    colours.text
                } else {
                    continue;
                };
                if x < PANEL_X.1 && y < PANEL_Y.1 {
                    screen.put_pixel(x, y, colour);
                }
            }
        }
    }
}
