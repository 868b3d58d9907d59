//! The VGA in mode 13h: the DAC palette, the vertical retrace, and the frame.
//!
//! Frames are drawn into a back buffer in conventional memory (a DOS block of 64000 bytes,
//! written through GS) and copied to VGA memory at segment 0xA000 while the beam is in its
//! vertical retrace, so a frame never shows half drawn.

use core::arch::asm;

use magic_rays::hardware::{dac_level, paragraphs};
use magic_rays::screen::{FRAME_BYTES, HEIGHT, Screen, TexelColumn, WIDTH};

use super::far::FarBlock;
use super::int21::{self, DosError};
use super::port::Port;

/// The segment of mode 13h's frame buffer.
pub const VGA_SEGMENT: u16 = 0xA000;
/// DAC write index port: the first colour the next writes to [`DAC_DATA`] set.
const DAC_WRITE_INDEX: Port<u8> = Port::new(0x3C8);
/// DAC data port: red, green, blue in turn, 6 bits each.
const DAC_DATA: Port<u8> = Port::new(0x3C9);
/// Input status register 1 (colour): bit 3 is set during vertical retrace.
const INPUT_STATUS_1: Port<u8> = Port::new(0x3DA);
const VERTICAL_RETRACE: u8 = 0x08;

/// VGA memory of mode 13h as a far block, for reading back what is on screen.
pub fn vga_memory() -> FarBlock {
    // SAFETY: in mode 13h the 64000 bytes at A000:0000 are the frame buffer.
    unsafe { FarBlock::new(VGA_SEGMENT, FRAME_BYTES as u32) }
}

/// Loads 256 colours (8-bit RGB triples) into the DAC.
pub fn set_palette(rgb: &[u8; 768]) {
    // SAFETY: writing index 0 then 768 components is the DAC's documented load sequence.
    unsafe {
        DAC_WRITE_INDEX.write(0);
        for &component in rgb {
            DAC_DATA.write(dac_level(component));
        }
    }
}

/// Waits for the start of the next vertical retrace.
pub fn wait_for_retrace() {
    // SAFETY: reading input status 1 only reports the retrace (and resets the attribute
    // controller's flip-flop, which this program never relies on).
    unsafe {
        while INPUT_STATUS_1.read() & VERTICAL_RETRACE != 0 {}
        while INPUT_STATUS_1.read() & VERTICAL_RETRACE == 0 {}
    }
}

/// Points GS at `segment` for the frame's writes.
fn point_gs_at(segment: u16) {
    // SAFETY: compiled code never uses GS, so loading it changes nothing else.
    unsafe { asm!("mov gs, {0:x}", in(reg) segment, options(nomem, nostack, preserves_flags)) };
}

/// The off-screen frame: 64000 bytes in a far block of their own.
pub struct BackBuffer {
    block: FarBlock,
}

impl BackBuffer {
    /// A back buffer in a DOS memory block of its own, cleared to colour 0.
    pub fn allocate() -> Result<Self, DosError> {
        let segment = int21::allocate(paragraphs(FRAME_BYTES as u32) as u16)?;
        // SAFETY: DOS just gave this program a block of 4000 paragraphs at `segment`.
        let block = unsafe { FarBlock::new(segment, FRAME_BYTES as u32) };
        let mut buffer = Self { block };
        buffer.fill_rows(0, HEIGHT as u16, 0);
        Ok(buffer)
    }

    /// Copies the frame to VGA memory, starting in the vertical retrace.
    pub fn present(&self) {
        wait_for_retrace();
        self.copy_to_vga();
    }

    /// Copies the frame to VGA memory at once (for the benchmark and the self-test).
    pub fn copy_to_vga(&self) {
        // SAFETY: DS and ES are pointed at the back buffer and at VGA memory for one
        // `rep movsd` of 16000 dwords (both blocks hold 64000 bytes), then restored before
        // the block ends, so compiled code never sees them changed.
        unsafe {
            asm!(
                "push si",
                "push ds",
                "push es",
                "mov es, {vga:x}",
                "mov ds, {back:x}",
                "xor si, si",
                "xor di, di",
                "rep movsd",
                "pop es",
                "pop ds",
                "pop si",
                vga = in(reg) VGA_SEGMENT,
                back = in(reg) self.block.segment(),
                inout("cx") (FRAME_BYTES / 4) as u16 => _,
                out("di") _,
            );
        }
    }

    /// The frame's offset of pixel (x, y).
    fn offset(x: u16, y: u16) -> u16 {
        y * WIDTH as u16 + x
    }
}

impl Screen for BackBuffer {
    fn put_pixel(&mut self, x: u16, y: u16, colour: u8) {
        point_gs_at(self.block.segment());
        // SAFETY: callers keep (x, y) inside the frame (the `Screen` contract), so the
        // offset is below 64000, inside the back buffer that GS holds.
        unsafe {
            asm!(
                "mov byte ptr gs:[{offset:e}], {colour}",
                offset = in(reg) u32::from(Self::offset(x, y)),
                colour = in(reg_byte) colour,
                options(nostack, preserves_flags),
            );
        }
    }

    fn fill_rows(&mut self, y_start: u16, y_end: u16, colour: u8) {
        let dwords = (y_end.saturating_sub(y_start)) * (WIDTH as u16 / 4);
        let pattern = u32::from_ne_bytes([colour; 4]);
        // SAFETY: ES is pointed at the back buffer for one `rep stosd` over whole rows inside
        // the frame (y_end <= 200 by the `Screen` contract), then restored.
        unsafe {
            asm!(
                "push es",
                "mov es, {segment:x}",
                "rep stosd",
                "pop es",
                segment = in(reg) self.block.segment(),
                in("eax") pattern,
                inout("di") Self::offset(0, y_start) => _,
                inout("cx") dwords => _,
            );
        }
    }

    fn texture_column(
        &mut self,
        x: u16,
        y_start: u16,
        y_end: u16,
        texels: &TexelColumn,
        v: u32,
        v_step: u32,
    ) {
        let count = y_end.saturating_sub(y_start);
        if count == 0 {
            return;
        }
        point_gs_at(self.block.segment());
        // SAFETY: GS holds the back buffer (just set; compiled code never changes GS); the
        // loop writes `count` pixels of column x from row y_start down, all inside the frame
        // by the `Screen` contract. Texels are read from the near `texels` array with an index
        // masked to 0..64. The step waits on the stack (SS = DS) and is popped at the end.
        unsafe {
            asm!(
                "push eax",
                "2:",
                "mov eax, edx",
                "shr eax, 16",
                "and eax, 63",
                "mov al, byte ptr [{texels:e} + eax]",
                "mov byte ptr gs:[edi], al",
                "add edi, 320",
                "add edx, dword ptr [esp]",
                "dec cx",
                "jnz 2b",
                "pop eax",
                texels = in(reg) texels.as_ptr(),
                inout("eax") v_step => _,
                inout("edi") u32::from(Self::offset(x, y_start)) => _,
                inout("edx") v => _,
                inout("cx") count => _,
            );
        }
    }
}
