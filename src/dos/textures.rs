//! The pack's textures as the DOS renderer reads them: a wall column found by one segment
//! addition, and drawn from where it lies.
//!
//! The renderer needs a wall texture column for most screen columns. Read through the
//! pack ([`PackTextures`] on a [`FarBlock`]), each fetch works out a 32-bit offset, checks it
//! against the block and splits it into a segment and an offset. But every column of every
//! wall texture is a whole number of paragraphs (64 bytes) from the first one, so all of them
//! share the first one's offset within its paragraph, and since the pack keeps them in
//! [`WallColumnId`] order, a column's segment is the first one's plus 4 for each column before
//! it: its id times 4. So [`WallColumns`] locates the first column once, checks once that the
//! last lies inside the pack, and then hands out a column's far pointer (for the screen to
//! draw a wall from, with no copy) or fetches it with the 16-dword copy. Sprite columns are
//! located the same way, and fetched with the same copy.

use core::arch::asm;

use magic_rays::pack::PackTextures;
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
    /// The segment of sprite 0's column 0 (sprite columns follow each other like walls').
    sprite_segment: u16,
    /// Every sprite column's offset within its segment (below 16).
    sprite_offset: u16,
    /// How many sprites there are (0 if the pack has none it can draw).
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
        let (sprite_segment, sprite_offset) = match sprite_count {
            0 => (0, 0),
            count => textures
                .sprite_column_offset(count - 1, 63)
                .and_then(|last| source.far_pointer(last, TEXTURE_SIDE))
                .and(textures.sprite_column_offset(0, 0))
                .and_then(|first| source.far_pointer(first, TEXTURE_SIDE))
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
    /// A sprite column found by one segment addition, as a wall's is.
    fn sprite_column(&self, index: u16, column: u8, out: &mut TexelColumn) {
        if index >= self.sprite_count {
            out.fill(TRANSPARENT);
            return;
        }
        // At most 96 sprites of 64 columns, 4 paragraphs each: no sum wraps.
        let ordinal = index * TEXTURE_SIDE as u16 + u16::from(column & 63);
        let segment = self.sprite_segment + ordinal * COLUMN_PARAGRAPHS;
        // SAFETY: the segment is one of the sprite columns between the first and the last,
        // which `open` found inside the pack's block, at the offset (below 16) they all share.
        unsafe { far::copy_column(segment, self.sprite_offset, out) }
    }

    /// The copy, then its runs found by the string instructions: `repe scasb` passes the
    /// transparent texels before a run, `repne scasb` the run's opaque ones: a DOSBox cycle
    /// a texel, where the core's loop ([`OpaqueRuns::of`]) takes about ten.
    fn sprite_column_runs(
        &self,
        index: u16,
        column: u8,
        out: &mut TexelColumn,
        runs: &mut OpaqueRuns,
    ) {
        self.sprite_column(index, column, out);
        let first_run = runs.runs.as_mut_ptr() as usize as u16;
        let runs_end: u16;
        // SAFETY: the scans read the 64 near bytes of `out` at ES:DI (ES = DS, the direction
        // flag clear, as the ABI keeps them): CX counts them down, so DI never passes the
        // column's end. Each run found is one `[first, end]` pair stored at BX, at most
        // 32 of them (a run and the transparent texel after it take two texels), inside
        // `runs.runs`. SI is saved and restored.
        unsafe {
            asm!(
                "push si",
                "mov si, di",
                "2:",
                "jcxz 4f",
                // Past the transparent texels: ZF set if the column ended on one.
                "repe scasb",
                "je 4f",
                "lea dx, [di - 1]",
                "sub dx, si",
                "mov byte ptr [bx], dl",
                // Past the run: ZF set if a transparent texel ended it (at DI - 1), clear if
                // the column did (at DI).
                "repne scasb",
                "mov dx, di",
                "jne 3f",
                "dec dx",
                "3:",
                "sub dx, si",
                "mov byte ptr [bx + 1], dl",
                "add bx, 2",
                "jmp 2b",
                "4:",
                "pop si",
                in("al") TRANSPARENT,
                inout("cx") TEXTURE_SIDE as u16 => _,
                inout("di") out.as_ptr() as usize as u16 => _,
                inout("bx") first_run => runs_end,
                out("dx") _,
            );
        }
        runs.count = usize::from((runs_end - first_run) / 2);
    }
}
