//! Where wall texels come from: [`TextureSource`].
//!
//! Textures are 64x64 and stored column by column, so one wall column on screen needs one
//! 64-byte run. On the host the runs are read from a pack in memory; in DOS from the pack in
//! far memory. The renderer copies one run to a near buffer per column. East and west faces
//! are drawn darker: the source hands out those columns already shaded (the pack keeps a
//! pre-shaded copy of every texture), so the renderer never maps texels itself.
//!
//! Sprites come the same way, one 64-texel column at a time, through [`SpriteSource`]: a
//! separate trait so that a source of walls alone (the bench, most tests) need not have any.

use crate::screen::TexelColumn;

/// A set of wall textures, each in a lit and a shaded version.
pub trait TextureSource {
    /// How many wall textures there are; map cell `n` (1-based) uses texture `n - 1`.
    fn wall_count(&self) -> u16;

    /// Copies column `column` (0..64, left to right) of wall texture `index` into `out`:
    /// as lit, or with `shaded` as an east or west face shows it, every texel replaced by
    /// the darker colour of the same hue that the palette's shade table names.
    /// An `index` past `wall_count` reads as texture 0, so a bad map never reads outside.
    fn wall_column(&self, index: u16, column: u8, shaded: bool, out: &mut TexelColumn);
}

/// A set of 64x64 sprites, stored column by column like wall textures, with
/// [`crate::screen::TRANSPARENT`] marking the texels that are not part of the figure.
pub trait SpriteSource {
    /// Copies column `column` (0..64, left to right) of sprite `index` into `out`. A sprite
    /// that does not exist reads as fully transparent, so a bad index draws nothing.
    fn sprite_column(&self, index: u16, column: u8, out: &mut TexelColumn);
}
