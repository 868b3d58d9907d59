//! The one narrow interface between the renderer and a display: [`Screen`].
//!
//! The renderer never sees memory, segments or ports. It asks a `Screen` to fill spans and to
//! draw textured columns. Two implementations exist: the host's [`crate::mock_vga::MockVga`]
//! (a plain 64000-byte array) and the DOS program's frame in far memory. The hot paths have
//! their own methods so the DOS side can make them fast; their default bodies define the exact
//! pixels every implementation must produce, so frames hash the same everywhere.

use crate::texture::TexelColumn;
use crate::view::{span_of_half, texel_walk};

/// Width of the mode 13h frame in pixels.
pub const WIDTH: usize = 320;
/// Height of the mode 13h frame in pixels.
pub const HEIGHT: usize = 200;
/// Bytes in one frame: one palette index per pixel.
pub const FRAME_BYTES: usize = WIDTH * HEIGHT;

/// The stages of a frame, in the order a frame goes through them: what a screen that times
/// its frames (the DOS timedemo) counts the time since the last mark towards.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrameStage {
    /// Reading the input and playing the frame's tics.
    Update = 0,
    /// The floor, the ceiling and the walls.
    Walls = 1,
    /// The sprites.
    Sprites = 2,
    /// The player's weapon over the view (`render::weapon`, which marks its own end).
    Weapon = 3,
    /// The text over the view (titles, messages) and the automap.
    Text = 4,
    /// The status bar.
    StatusBar = 5,
    /// Showing the frame (the page flip, and the wait for the retrace).
    Present = 6,
}

impl FrameStage {
    /// How many stages there are.
    pub const COUNT: usize = 7;
    /// Every stage, in order.
    pub const ALL: [Self; Self::COUNT] = [
        Self::Update,
        Self::Walls,
        Self::Sprites,
        Self::Weapon,
        Self::Text,
        Self::StatusBar,
        Self::Present,
    ];
    /// The stage's name, as the timedemo's report writes it.
    pub const fn name(self) -> &'static [u8] {
        match self {
            Self::Update => b"update",
            Self::Walls => b"walls",
            Self::Sprites => b"sprites",
            Self::Weapon => b"weapon",
            Self::Text => b"text",
            Self::StatusBar => b"status_bar",
            Self::Present => b"present",
        }
    }
}

/// A 320x200 frame of 8-bit palette indices.
///
/// Coordinates are in pixels, x to the right, y down; ranges are half-open (`start..end`).
/// Callers clip: every coordinate passed in is inside the frame, and implementations may
/// rely on that (the DOS frame does not check again per pixel).
pub trait Screen {
    /// Where a texture source keeps a wall column, in the terms this screen can draw from
    /// ([`Screen::wall_column_from`]; the DOS back buffer's is a far pointer into the pack).
    /// The renderer takes only a source whose [`crate::texture::TextureSource::Place`] is
    /// this type. [`crate::texture::NoPlace`] for a screen that draws walls only from copies.
    type Place: Copy;

    /// Marks the end of `stage` of the frame, for a screen that times its frames; the
    /// default does nothing.
    fn stage_done(&mut self, _stage: FrameStage) {}

    /// Sets one pixel.
    fn put_pixel(&mut self, x: u16, y: u16, colour: u8);

    /// Fills the pixels `y_start..y_end` of column `x` with `colour`.
    fn fill_column(&mut self, x: u16, y_start: u16, y_end: u16, colour: u8) {
        for y in y_start..y_end {
            self.put_pixel(x, y, colour);
        }
    }

    /// Fills the pixels `y_start..y_end` of columns `x_start..x_end` with `colour`, as
    /// [`Screen::fill_column`] on each column does. A display may fill several columns with
    /// one store (the DOS one, whose bytes hold a pixel of four columns, one a plane).
    fn fill_block(&mut self, x_start: u16, x_end: u16, y_start: u16, y_end: u16, colour: u8) {
        for x in x_start..x_end {
            self.fill_column(x, y_start, y_end, colour);
        }
    }

    /// Fills whole rows `y_start..y_end` with `colour` (floor and ceiling).
    fn fill_rows(&mut self, y_start: u16, y_end: u16, colour: u8) {
        for y in y_start..y_end {
            for x in 0..WIDTH as u16 {
                self.put_pixel(x, y, colour);
            }
        }
    }

    /// Draws the pixels `y_start..y_end` of column `x` from a texture column.
    ///
    /// `v` is the texture row of the first pixel in 16.16 fixed point and grows by `v_step`
    /// per pixel; each pixel takes the texel `texels[(v >> 16) & 63]`.
    fn texture_column(
        &mut self,
        x: u16,
        y_start: u16,
        y_end: u16,
        texels: &TexelColumn,
        v: u32,
        v_step: u32,
    ) {
        for (y, texel) in texel_walk(texels, y_start..y_end, v, v_step) {
            self.put_pixel(x, y, texel);
        }
    }

    /// Draws the pixels `y_start..y_end` of columns `x` and `x + 1` alike, as two
    /// [`Screen::texture_column`]s with the same walk would: the weapon stage's columns,
    /// magnified twice across. A display may do both at once (the DOS one writes two planes
    /// with one store when `x` is even).
    fn texture_column_pair(
        &mut self,
        x: u16,
        y_start: u16,
        y_end: u16,
        texels: &TexelColumn,
        v: u32,
        v_step: u32,
    ) {
        self.texture_column(x, y_start, y_end, texels, v, v_step);
        self.texture_column(x + 1, y_start, y_end, texels, v, v_step);
    }

    /// Draws column `x` of a wall `2 * half` rows tall (`half >= 1`), centred on the view's
    /// horizon and clipped to the view, from a texture column: the rows and walk that
    /// [`span_of_half`] gives, drawn as [`Screen::texture_column`] draws them. Everything
    /// about the column follows from `half`, so a display can prepare each height's walk once
    /// (the DOS one does).
    fn wall_column(&mut self, x: u16, half: u16, texels: &TexelColumn) {
        wall_column_by_walk(self, x, half, texels);
    }

    /// Draws column `x` like [`Screen::wall_column`], from the texels kept at `place` (the
    /// platform's [`crate::texture::TextureSource::wall_column_place`]), if this screen can
    /// draw this wall from there, and returns `true`; returns `false`, drawing nothing, if
    /// not: the renderer then copies the column out and calls [`Screen::wall_column`]. The
    /// default never can.
    fn wall_column_from(&mut self, _x: u16, _half: u16, _place: Self::Place) -> bool {
        false
    }
}

/// [`Screen::wall_column`] as the contract defines it: the rows and walk of
/// [`span_of_half`] drawn by [`Screen::texture_column`] (for a screen's own `wall_column` to
/// fall back on).
pub fn wall_column_by_walk<S: Screen + ?Sized>(
    screen: &mut S,
    x: u16,
    half: u16,
    texels: &TexelColumn,
) {
    let span = span_of_half(half);
    screen.texture_column(
        x,
        span.y_start,
        span.y_end,
        texels,
        span.v_start,
        span.v_step,
    );
}
