//! The pack's textures as the DOS renderer reads them: a wall column found by one segment
//! addition, and drawn from where it lies; a sprite column's posts copied out in one pass.
//!
//! The renderer needs a wall texture column for most screen columns. Read through the
//! pack ([`PackTextures`] on a [`FarBlock`]), each fetch works out a 32-bit offset, checks it
//! against the block and splits it into a segment and an offset. But every column of every
//! wall texture is a whole number of paragraphs (64 bytes) from the first one, so all of them
//! share the first one's offset within its paragraph, and since the pack keeps them in
//! [`WallColumnId`] order, a column's segment is the first one's plus 4 for each column before
//! it: its id times 4. So [`WallColumns`] locates the first column once, checks once that the
//! last lies inside the pack, and then hands out a column's far pointer (for the screen to
//! draw a wall from, with no copy) or fetches it with the 16-dword copy.
//!
//! Sprites are stored as their posts (the runs of opaque texels with their texels, see
//! [`magic_rays::pack`]), each sprite's record on a paragraph: the `SPRT` section is located
//! once, [`PackTextures::new`] has checked all of it, and a column is then two far word reads
//! (the record's paragraph from the record table, the column's place from the record's
//! column table) and [`far::copy_posts`], with no scan.

use magic_rays::pack::{PackTextures, SPRITE_TABLE_AT};
// Opening the columns is the cold image's work (see `super::segments`).
#[cfg(feature = "cold")]
use magic_rays::pack::{Pack, PackError, TAG_SPRITES, TAG_WALLS};
use magic_rays::texture::{
    OpaqueRuns, SpriteSource, TEXTURE_SIDE, TRANSPARENT, TexelColumn, TextureSource, WallColumnId,
};

use super::far::{self, FarBlock, FarColumn};

/// Paragraphs from one texture column to the next.
const COLUMN_PARAGRAPHS: u16 = (TEXTURE_SIDE / 16) as u16;

/// The pack's textures, with the wall columns located once (see the module docs).
pub struct WallColumns<'a> {
    textures: PackTextures<'a, FarBlock>,
    /// The segment of lit texture 0's column 0.
    first_segment: u16,
    /// Every column's offset within its segment (below 16).
    offset: u16,
    /// One past the last column's id: every id below is a column of the pack.
    id_end: u16,
    /// The segment of the `SPRT` section's start.
    sprite_segment: u16,
    /// The section's offset within that segment (below 16): every sprite record, on a
    /// paragraph of the section, has the same offset within its own segment.
    sprite_offset: u16,
    /// How many sprites there are (0 if the pack has none).
    sprite_count: u16,
}

#[cfg(feature = "cold")]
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
        let sprite_count = textures.sprite_count();
        let (sprite_segment, sprite_offset) = match textures.sprite_section() {
            None => (0, 0),
            Some(section) => source
                .far_pointer(section.offset, section.len as usize)
                .ok_or(PackError::BadSection(TAG_SPRITES))?,
        };
        Ok(Self {
            first_segment,
            offset,
            id_end: WallColumnId::new(textures.wall_count(), 0, false).ordinal(),
            sprite_segment,
            sprite_offset,
            sprite_count,
            textures,
        })
    }
}

impl TextureSource for WallColumns<'_> {
    type Place = FarColumn;

    fn wall_count(&self) -> u16 {
        self.textures.wall_count()
    }

    #[inline(always)]
    fn wall_column(&self, index: u16, column: u8, shaded: bool, out: &mut TexelColumn) {
        // An index past the count reads as texture 0 (before it could wrap in the id).
        let index = if index < self.wall_count() { index } else { 0 };
        let segment = self.segment_of(WallColumnId::new(index, column, shaded));
        // SAFETY: `segment_of` gives one of the columns between the first and the last,
        // which `open` found inside the pack's block, at the offset (below 16) they all share.
        unsafe { far::copy_column(segment, self.offset, out) }
    }

    /// The column's far pointer, which [`super::vga::BackBuffer`] draws walls from.
    #[inline(always)]
    fn wall_column_place(&self, column: WallColumnId) -> Option<FarColumn> {
        Some(FarColumn::new(self.segment_of(column), self.offset))
    }
}

impl WallColumns<'_> {
    /// The segment of wall column `column` (of texture 0, for a texture past the count): one
    /// of the columns between the first and the last, at the offset they all share.
    #[inline(always)]
    fn segment_of(&self, column: WallColumnId) -> u16 {
        let ordinal = column.ordinal();
        // Texture 0's column of the same shade and position, past the count.
        let ordinal = if ordinal < self.id_end {
            ordinal
        } else {
            ordinal & 127
        };
        // No sum wraps: it is at most the last column's segment, inside the first megabyte.
        self.first_segment
            .wrapping_add(ordinal.wrapping_mul(COLUMN_PARAGRAPHS))
    }
}

impl SpriteSource for WallColumns<'_> {
    /// The column's posts on a transparent column.
    fn sprite_column(&self, index: u16, column: u8, out: &mut TexelColumn) {
        out.fill(TRANSPARENT);
        let mut runs = OpaqueRuns::NONE;
        self.sprite_column_runs(index, column, out, &mut runs);
    }

    /// The record's paragraph and the column's place, two word reads, then the posts
    /// copied: each run's rows stored as they are, its texels at their rows (the other rows
    /// of `out` are not written).
    fn sprite_column_runs(
        &self,
        index: u16,
        column: u8,
        out: &mut TexelColumn,
        runs: &mut OpaqueRuns,
    ) {
        if index >= self.sprite_count {
            runs.count = 0;
            return;
        }
        // At most MAX_SPRITES (4096) words after a 48-byte header: inside the section's
        // first segment, with no sum wrapping.
        let table_word = self.sprite_offset + SPRITE_TABLE_AT as u16 + 2 * index;
        // SAFETY: `index` is below the count, so the word is one of the record table's, in
        // the section, which `open` found inside the pack's block.
        let paragraph = unsafe { far::read_word(self.sprite_segment, table_word) };
        // The record's segment: inside the section (checked whole by `PackTextures::new`),
        // inside the first megabyte, so no sum wraps; its offset is the section's.
        let record = self.sprite_segment + paragraph;
        let column_word = self.sprite_offset + 2 * u16::from(column & 63);
        // SAFETY: the record's column table is its first 128 bytes, inside the section.
        let posts = unsafe { far::read_word(record, column_word) };
        // SAFETY: the column table gives where the column's posts start in the record (at
        // most 6,400 bytes long, so no offset comes near 0xFFFF), and `check_sprites` found
        // them well formed there.
        runs.count =
            unsafe { far::copy_posts(record, self.sprite_offset + posts, out, &mut runs.runs) };
    }
}
