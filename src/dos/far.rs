//! Far memory: blocks outside the near segment, reached only through FS.
//!
//! Rust code can only address the near segment (through DS). The pack, the PSP, the back
//! buffer and VGA memory lie elsewhere; a [`FarBlock`] names one of them by its segment and
//! length and copies bytes in and out. Offsets are 32 bits, so a block may be larger than
//! 64 KiB: each access picks the segment `base + offset / 16`, which keeps the offset inside
//! the segment below 16 and every chunk far from the 64 KiB limit that real hardware enforces.
//! An access past the block's end is refused, never wrapped.

use core::arch::asm;

use magic_rays::pack::ByteSource;
use magic_rays::texture::{MAX_OPAQUE_RUNS, TEXTURE_SIDE, TexelColumn};

/// A chunk copied by one `rep movsb`: well below 64 KiB minus the in-segment offset (< 16).
const CHUNK: usize = 0x8000;

/// A block of memory at a paragraph boundary outside the near segment.
#[derive(Clone, Copy, Debug)]
pub struct FarBlock {
    segment: u16,
    len: u32,
}

/// A real-mode far pointer to a column of 64 texels: where [`super::textures::WallColumns`]
/// keeps each wall column, and what [`super::vga::BackBuffer`] draws a wall from (the
/// `Place` of both, so that no other source's places reach that screen). Kept as one
/// number, segment in the high half and offset in the low, as the two are passed on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FarColumn(u32);

impl FarColumn {
    /// The column at `segment:offset`.
    pub const fn new(segment: u16, offset: u16) -> Self {
        Self((segment as u32) << 16 | offset as u32)
    }

    /// Its segment.
    pub const fn segment(self) -> u16 {
        (self.0 >> 16) as u16
    }

    /// Its offset in the segment.
    pub const fn offset(self) -> u16 {
        self.0 as u16
    }
}

/// An access outside a far block.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OutOfBlock;

impl FarBlock {
    /// The block of `len` bytes at `segment`:0.
    ///
    /// # Safety
    /// The memory must exist and belong to this program (or be device memory it may read and
    /// write, like VGA memory) for all of `len` bytes.
    pub const unsafe fn new(segment: u16, len: u32) -> Self {
        Self { segment, len }
    }

    /// The part of the block from `offset` (a multiple of 16) for `len` bytes, as a block of
    /// its own; `None` if it does not lie inside.
    pub fn slice(&self, offset: u32, len: u32) -> Option<Self> {
        let inside = offset.is_multiple_of(16) && self.check(offset, len as usize).is_ok();
        inside.then(|| Self {
            segment: self.segment + (offset / 16) as u16,
            len,
        })
    }

    /// Where a chunk starting at `offset` is: (segment, offset in that segment).
    fn locate(&self, offset: u32) -> (u16, u16) {
        (
            self.segment.wrapping_add((offset >> 4) as u16),
            (offset & 0xF) as u16,
        )
    }

    /// Checks that `offset..offset + n` lies inside the block.
    fn check(&self, offset: u32, n: usize) -> Result<(), OutOfBlock> {
        match offset.checked_add(n as u32) {
            Some(end) if end <= self.len => Ok(()),
            _ => Err(OutOfBlock),
        }
    }

    /// Copies bytes from the block at `offset` into `out`.
    pub fn copy_out(&self, offset: u32, out: &mut [u8]) -> Result<(), OutOfBlock> {
        self.check(offset, out.len())?;
        let mut done = 0;
        for chunk in out.chunks_mut(CHUNK) {
            self.copy_chunk_out(offset + done as u32, chunk);
            done += chunk.len();
        }
        Ok(())
    }

    /// Copies one chunk (at most [`CHUNK`] bytes) from the block at `offset`, which the
    /// caller has checked lies inside with all of `chunk`.
    #[inline(always)]
    fn copy_chunk_out(&self, offset: u32, chunk: &mut [u8]) {
        let (segment, source) = self.locate(offset);
        // SAFETY: the source range lies inside the block (checked by the caller), which the
        // constructor's caller vouched for; the destination is `chunk`, a near slice in
        // ES = DS. FS is free for this use; DF is clear as the ABI requires. The copy is
        // whole dwords, then the 0..3 bytes left (a texture column is 16 dwords, and a
        // `rep` costs per element): the same bytes to the same places as a byte copy.
        // The count is saved on the stack and popped before the end.
        unsafe {
            asm!(
                "push si",
                "mov fs, {segment:x}",
                "mov si, {source:x}",
                "push cx",
                "shr cx, 2",
                "rep movsd dword ptr es:[di], dword ptr fs:[si]",
                "pop cx",
                "and cx, 3",
                "rep movsb byte ptr es:[di], byte ptr fs:[si]",
                "pop si",
                segment = in(reg) segment,
                source = in(reg) source,
                inout("di") chunk.as_mut_ptr() as usize as u16 => _,
                inout("cx") chunk.len() as u16 => _,
            );
        }
    }

    #[cfg(feature = "cold")]
    /// Where the `len` bytes from `offset` are, as (segment, offset in that segment) with an
    /// offset below 16; `None` if they do not lie inside the block.
    pub fn far_pointer(&self, offset: u32, len: usize) -> Option<(u16, u16)> {
        self.check(offset, len).ok().map(|()| self.locate(offset))
    }

    /// Copies `len` bytes of the block from `offset` to `target`:0, far to far (the Sound
    /// Blaster's sounds, from the pack to the DMA buffer).
    ///
    /// # Safety
    /// `target`:0 must be memory of this program's for all of `len` bytes, overlapping no
    /// part of the block that is read, and `len` at most 0xFFF0.
    #[cfg(not(feature = "cold"))]
    pub unsafe fn copy_to_segment(
        &self,
        offset: u32,
        len: u16,
        target: u16,
    ) -> Result<(), OutOfBlock> {
        self.check(offset, usize::from(len))?;
        let (segment, source) = self.locate(offset);
        // SAFETY: the source range lies inside the block (checked above) and starts below
        // offset 16, so `len` bytes (at most 0xFFF0, as the caller vouches) do not wrap its
        // segment; the target is the caller's. DS and ES are pointed at the two for the copy
        // and put back before the block ends (no operand is read from memory while DS is
        // changed); SI is saved.
        unsafe {
            asm!(
                "push si",
                "push ds",
                "push es",
                "mov es, {target:x}",
                "mov si, {source:x}",
                "mov ds, {segment:x}",
                "xor di, di",
                "rep movsb",
                "pop es",
                "pop ds",
                "pop si",
                target = in(reg) target,
                source = in(reg) source,
                segment = in(reg) segment,
                out("di") _,
                inout("cx") len => _,
            );
        }
        Ok(())
    }

    /// Copies `bytes` into the block at `offset`.
    pub fn copy_in(&self, offset: u32, bytes: &[u8]) -> Result<(), OutOfBlock> {
        self.check(offset, bytes.len())?;
        let mut done = 0;
        for chunk in bytes.chunks(CHUNK) {
            let (segment, target) = self.locate(offset + done as u32);
            // SAFETY: the target range lies inside the block (checked above); ES is pointed
            // at it for the copy and restored before the block ends, so compiled code never
            // sees it changed. The source is `chunk`, near, in DS.
            unsafe {
                asm!(
                    "push si",
                    "push es",
                    "mov es, {segment:x}",
                    "mov si, {source:x}",
                    "rep movsb",
                    "pop es",
                    "pop si",
                    segment = in(reg) segment,
                    source = in(reg) chunk.as_ptr() as usize as u16,
                    inout("di") target => _,
                    inout("cx") chunk.len() as u16 => _,
                    options(preserves_flags),
                );
            }
            done += chunk.len();
        }
        Ok(())
    }
}

/// Copies the 64 bytes at `segment:offset` into `out`, as 16 dwords.
///
/// # Safety
/// The 64 bytes must be memory this program may read (inside a [`FarBlock`]), and `offset`
/// at most `0xFFFF - 63` so that they do not wrap around the segment.
#[inline(always)]
pub unsafe fn copy_column(segment: u16, offset: u16, out: &mut TexelColumn) {
    // SAFETY: the source is readable (the caller's promise); the destination is `out`, a
    // near array of 64 bytes in ES = DS, which 16 dwords fill exactly. FS is free for this
    // use; DF is clear as the ABI requires. SI is saved and restored.
    unsafe {
        asm!(
            "push si",
            "mov fs, {segment:x}",
            "mov si, {source:x}",
            "rep movsd dword ptr es:[di], dword ptr fs:[si]",
            "pop si",
            segment = in(reg) segment,
            source = in(reg) offset,
            inout("di") out.as_mut_ptr() as usize as u16 => _,
            inout("cx") (TEXTURE_SIDE / 4) as u16 => _,
        );
    }
}

/// Reads the little-endian word at `segment:offset`.
///
/// # Safety
/// The two bytes must be memory this program may read (inside a [`FarBlock`]), and `offset`
/// below `0xFFFF`.
#[inline(always)]
pub unsafe fn read_word(segment: u16, offset: u16) -> u16 {
    let word: u16;
    // SAFETY: the word is readable (the caller's promise); FS is free for this use.
    unsafe {
        asm!(
            "mov fs, {segment:x}",
            "mov {word:x}, word ptr fs:[{offset:e}]",
            segment = in(reg) segment,
            offset = in(reg) u32::from(offset),
            word = lateout(reg) word,
            options(nostack, readonly, preserves_flags),
        );
    }
    word
}

/// Copies the posts of one sprite column at `segment:offset` (the `SPRT` layout of
/// [`magic_rays::pack`]: `first, end, texels` each, then the end mark) into `out`, each
/// post's texels at its rows (the other rows are left as they were), and each post's
/// `[first, end]` into `runs`; returns how many posts there were. Per post: its two rows
/// stored as one word, then the texels by `rep movsd` and `rep movsb`.
///
/// # Safety
/// The posts must be readable memory (inside a [`FarBlock`]) and well formed as
/// [`magic_rays::pack::Pack::check_sprites`] checks them: at most 32 posts, rows in order
/// below 64, the end mark after the last; `offset` no closer to `0xFFFF` than their length.
#[inline(always)]
pub unsafe fn copy_posts(
    segment: u16,
    offset: u16,
    out: &mut TexelColumn,
    runs: &mut [[u8; 2]; MAX_OPAQUE_RUNS],
) -> usize {
    let first_run = runs.as_mut_ptr() as usize as u16;
    let runs_end: u16;
    // SAFETY: the posts are readable and well formed (the caller's promise), so each post's
    // rows `first < end <= 64` put its texels inside `out`, a near array in ES = DS, and the
    // at most 32 posts' rows, stored at BX, inside `runs`. The loop ends at the first byte
    // that is not a row (the end mark). FS is free for this use; DF is clear as the ABI
    // requires. SI is saved and restored.
    unsafe {
        asm!(
            "push si",
            "mov fs, ax",
            "mov si, cx",
            "2:",
            "lods al, byte ptr fs:[si]",
            "cmp al, {rows}",
            "jae 3f",
            "mov ah, byte ptr fs:[si]",
            "inc si",
            "mov word ptr [bx], ax",
            "add bx, 2",
            "movzx di, al",
            "add di, dx",
            "sub ah, al",
            "movzx cx, ah",
            "shr cx, 2",
            "rep movsd dword ptr es:[di], dword ptr fs:[si]",
            "movzx cx, ah",
            "and cx, 3",
            "rep movsb byte ptr es:[di], byte ptr fs:[si]",
            "jmp 2b",
            "3:",
            "pop si",
            rows = const TEXTURE_SIDE,
            inout("ax") segment => _,
            inout("cx") offset => _,
            in("dx") out.as_mut_ptr() as usize as u16,
            inout("bx") first_run => runs_end,
            out("di") _,
        );
    }
    usize::from((runs_end - first_run) / 2)
}

impl ByteSource for FarBlock {
    fn len(&self) -> u32 {
        self.len
    }

    /// A read of one chunk or less (every sprite column the renderer fetches) is checked and
    /// copied here, without `copy_out`'s call and chunk loop.
    fn read(&self, offset: u32, out: &mut [u8]) {
        if out.len() <= CHUNK && self.check(offset, out.len()).is_ok() {
            self.copy_chunk_out(offset, out);
        } else if self.copy_out(offset, out).is_err() {
            out.fill(0);
        }
    }
}

/// Bytes of a far block from any offset, not only a paragraph's, as a [`ByteSource`] of
/// their own: where a song lies in the pack, read in place by the music player. Reads past
/// its end give zeros, never the bytes after it.
#[derive(Clone, Copy, Debug)]
pub struct FarSpan {
    block: FarBlock,
    start: u32,
    len: u32,
}

impl FarSpan {
    /// The `len` bytes of `block` from `start`; `None` if they do not lie inside it.
    #[cfg_attr(
        not(feature = "cold"),
        expect(dead_code, reason = "the cold segment finds the songs")
    )]
    pub fn new(block: FarBlock, start: u32, len: u32) -> Option<Self> {
        block.check(start, len as usize).ok()?;
        Some(Self { block, start, len })
    }
}

impl ByteSource for FarSpan {
    fn len(&self) -> u32 {
        self.len
    }

    fn read(&self, offset: u32, out: &mut [u8]) {
        let inside = self.len.saturating_sub(offset).min(out.len() as u32) as usize;
        let (inside, past) = out.split_at_mut(inside);
        self.block.read(self.start.saturating_add(offset), inside);
        past.fill(0);
    }
}
