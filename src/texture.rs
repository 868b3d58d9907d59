//! Where wall texels come from: [`TextureSource`].
//!
//! Textures are 64x64 and stored column by column, so one wall column on screen needs one
//! 64-byte run. On the host the runs are read from a pack in memory; in DOS from the pack in
//! far memory. The renderer copies one run to a near buffer per column, unless the platform's
//! screen can draw from where the source keeps it ([`TextureSource::Place`], which must be
//! the screen's own [`crate::screen::Screen::Place`]). East and west faces
//! are drawn darker: the source hands out those columns already shaded (the pack keeps a
//! pre-shaded copy of every texture), so the renderer never maps texels itself.
//!
//! Sprites come the same way, one 64-texel column at a time, through [`SpriteSource`]: a
//! separate trait so that a source of walls alone (the bench, most tests) need not have any.
//! The pack keeps a sprite column as its runs of opaque texels alone, so a source can hand
//! out the runs and their texels without the transparent rest.

/// Side of a square texture in texels (walls, doors and sprites).
pub const TEXTURE_SIDE: usize = 64;

/// The palette index that marks a transparent sprite texel: the sprite stage leaves the
/// pixel under it as it was.
pub const TRANSPARENT: u8 = 255;

/// One column of 64 texels, top to bottom, as stored in a pack.
pub type TexelColumn = [u8; TEXTURE_SIDE];

/// A set of wall textures, each in a lit and a shaded version.
pub trait TextureSource {
    /// How this source says where it keeps a wall column, for a screen to draw from there
    /// ([`TextureSource::wall_column_place`]): the renderer pairs a source only with a
    /// screen whose [`crate::screen::Screen::Place`] is the same type, so a place is only
    /// ever read by a screen that understands it. [`NoPlace`] for a source that keeps none.
    type Place: Copy;

    /// How many wall textures there are; map cell `n` (1-based) uses texture `n - 1`.
    fn wall_count(&self) -> u16;

    /// Copies column `column` (0..64, left to right) of wall texture `index` into `out`:
    /// as lit, or with `shaded` as an east or west face shows it, every texel replaced by
    /// the darker colour of the same hue that the palette's shade table names.
    /// An `index` past `wall_count` reads as texture 0, so a bad map never reads outside.
    fn wall_column(&self, index: u16, column: u8, shaded: bool, out: &mut TexelColumn);

    /// Where this source keeps wall column `column` (as [`TextureSource::wall_column`] reads
    /// it), if a screen of the same platform can draw from there straight
    /// ([`crate::screen::Screen::wall_column_from`]), with no copy. The default keeps none:
    /// the renderer copies the column out instead.
    fn wall_column_place(&self, _column: WallColumnId) -> Option<Self::Place> {
        None
    }
}

/// One column of one wall texture, lit or shaded, as one number: the texture's index times
/// 128, plus 64 if shaded, plus the column (0..64). That is also the column's place in the
/// pack's order (texture 0 lit, then shaded, then texture 1, ...), so a source that keeps the
/// columns in that order finds one by a multiplication.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WallColumnId(u16);

impl WallColumnId {
    /// Column `column` (0..64, taken modulo 64) of wall texture `index`, lit or `shaded`.
    /// `index` must be below 512 (a map cell's texture always is): a larger one wraps.
    pub const fn new(index: u16, column: u8, shaded: bool) -> Self {
        Self(index << 7 | (shaded as u16) << 6 | (column & 63) as u16)
    }

    /// The texture's index.
    pub const fn index(self) -> u16 {
        self.0 >> 7
    }

    /// The column, 0..64.
    pub const fn column(self) -> u8 {
        self.0 as u8 & 63
    }

    /// Whether it is the shaded version.
    pub const fn shaded(self) -> bool {
        self.0 & 64 != 0
    }

    /// The column's position among all wall columns in the pack's order: the number itself.
    pub const fn ordinal(self) -> u16 {
        self.0
    }
}

/// The place of a texture source that keeps no columns a screen could draw from, and of a
/// screen that draws walls only from copies: there is no value of it, so a source and a
/// screen of this place never draw in place, and the compiler knows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NoPlace {}

/// A set of 64x64 sprites, stored column by column like wall textures, with
/// [`TRANSPARENT`] marking the texels that are not part of the figure.
pub trait SpriteSource {
    /// Copies column `column` (0..64, left to right) of sprite `index` into `out`. A sprite
    /// that does not exist reads as fully transparent, so a bad index draws nothing.
    fn sprite_column(&self, index: u16, column: u8, out: &mut TexelColumn);

    /// The runs of opaque texels of column `column` of sprite `index` into `runs`
    /// ([`OpaqueRuns::of`] of what [`SpriteSource::sprite_column`] gives, which a source may
    /// find faster its own way, or keep), and the texels of those runs into `out` at their
    /// rows. The other rows of `out` need not be written: the sprite stage reads only the
    /// runs' rows. The default copies the whole column and scans it.
    fn sprite_column_runs(
        &self,
        index: u16,
        column: u8,
        out: &mut TexelColumn,
        runs: &mut OpaqueRuns,
    ) {
        self.sprite_column(index, column, out);
        *runs = OpaqueRuns::of(out);
    }
}

/// The most runs of opaque texels a sprite column can have: every other texel.
pub const MAX_OPAQUE_RUNS: usize = TEXTURE_SIDE / 2;

/// The runs of opaque texels (those not [`TRANSPARENT`]) of one sprite column, top to
/// bottom: `[first, end]` for texel rows `first..end`, each run as long as it goes, the first
/// `count` of `runs`. The sprite stage draws these rows alone.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OpaqueRuns {
    /// The runs, `[first, end]` each, in order, none empty, none touching the next.
    pub runs: [[u8; 2]; MAX_OPAQUE_RUNS],
    /// How many of `runs` there are (at most [`MAX_OPAQUE_RUNS`]).
    pub count: usize,
}

impl OpaqueRuns {
    /// No runs: a fully transparent column.
    pub const NONE: Self = Self {
        runs: [[0; 2]; MAX_OPAQUE_RUNS],
        count: 0,
    };

    /// The runs of opaque texels in `texels`.
    pub fn of(texels: &TexelColumn) -> Self {
        let mut found = Self::NONE;
        let mut texel = 0;
        while texel < TEXTURE_SIDE {
            if texels[texel] == TRANSPARENT {
                texel += 1;
                continue;
            }
            let first = texel;
            while texel < TEXTURE_SIDE && texels[texel] != TRANSPARENT {
                texel += 1;
            }
            found.runs[found.count] = [first as u8, texel as u8];
            found.count += 1;
        }
        found
    }

    /// The runs, in order.
    pub fn runs(&self) -> &[[u8; 2]] {
        &self.runs[..self.count]
    }
}
