//! The pack's textures as the DOS renderer reads them: a wall column found by one segment
//! addition.
//!
//! The renderer fetches a wall texture column for most screen columns. Read through the
//! pack ([`PackTextures`] on a [`FarBlock`]), each fetch works out a 32-bit offset, checks it
//! against the block and splits it into a segment and an offset. But every column of every
//! wall texture is a whole number of paragraphs (64 bytes) from the first one, so all of them
//! share the first one's offset within its paragraph, and a column's segment is the first
//! one's plus 4 a column, 256 a texture and a fixed amount for the shaded versions. So
//! [`WallColumns`] locates the first column once, checks once that the last lies inside the
//! pack, and then fetches a column with a few additions and the 16-dword copy. Sprites, rarer,
//! are read through the pack as they are.

use magic_rays::pack::{Pack, PackError, PackTextures, TAG_WALLS, TEXTURE_BYTES};
use magic_rays::screen::{TEXTURE_SIDE, TexelColumn};
use magic_rays::texture::{SpriteSource, TextureSource};

use super::far::{self, FarBlock};

/// Paragraphs from one texture column to the next.
const COLUMN_PARAGRAPHS: u16 = (TEXTURE_SIDE / 16) as u16;

/// Paragraphs from one wall texture to the next.
const TEXTURE_PARAGRAPHS: u16 = (TEXTURE_BYTES / 16) as u16;

/// The pack's textures, with the wall columns located once (see the module docs).
pub struct WallColumns<'a> {
    textures: PackTextures<'a, FarBlock>,
    /// The segment of lit texture 0's column 0.
    first_segment: u16,
    /// Every column's offset within its segment (below 16).
    offset: u16,
    /// Paragraphs from a lit texture to its shaded version.
    shaded_paragraphs: u16,
}

impl<'a> WallColumns<'a> {
    /// The textures of `pack` ([`PackTextures::new`]'s checks), with their wall columns
    /// located. Refused like a bad `WALL` section if its last column does not lie inside the
    /// pack (which those checks rule out already). Built for size: it runs once.
    #[optimize(size)]
    pub fn open(pack: &'a Pack<FarBlock>) -> Result<Self, PackError> {
        let textures = PackTextures::new(pack)?;
        let source = pack.source();
        let last = textures.wall_column_offset(textures.wall_count() - 1, 63, true);
        let first = textures.wall_column_offset(0, 0, false);
        let located = source
            .far_pointer(last, TEXTURE_SIDE)
            .and(source.far_pointer(first, TEXTURE_SIDE));
        let (first_segment, offset) = located.ok_or(PackError::BadSection(TAG_WALLS))?;
        let shaded = textures.wall_column_offset(0, 0, true) - first;
        Ok(Self {
            textures,
            first_segment,
            offset,
            shaded_paragraphs: (shaded / 16) as u16,
        })
    }
}

impl TextureSource for WallColumns<'_> {
    fn wall_count(&self) -> u16 {
        self.textures.wall_count()
    }

    #[inline(always)]
    fn wall_column(&self, index: u16, column: u8, shaded: bool, out: &mut TexelColumn) {
        let index = if index < self.wall_count() { index } else { 0 };
        let bank = if shaded { self.shaded_paragraphs } else { 0 };
        // No sum wraps: it is at most the last column's segment, inside the first megabyte.
        let segment = self
            .first_segment
            .wrapping_add(bank)
            .wrapping_add(index.wrapping_mul(TEXTURE_PARAGRAPHS))
            .wrapping_add(u16::from(column & 63) * COLUMN_PARAGRAPHS);
        // SAFETY: with `index` below the count and `column` below 64 this is one of the
        // columns between the first and the last, which `open` found inside the pack's block,
        // at the offset (below 16) they all share.
        unsafe { far::copy_column(segment, self.offset, out) }
    }
}

impl SpriteSource for WallColumns<'_> {
    fn sprite_column(&self, index: u16, column: u8, out: &mut TexelColumn) {
        self.textures.sprite_column(index, column, out);
    }
}
