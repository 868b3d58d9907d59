//! The VGA in mode 13h: the DAC palette, the vertical retrace, and the frame.
//!
//! Frames are drawn into a back buffer in conventional memory (a DOS block of 64000 bytes,
//! written through GS) and copied to VGA memory at segment 0xA000 while the beam is in its
//! vertical retrace, so a frame never shows half drawn.
//!
//! A frame can also be shown in part ([`BackBuffer::present_rows`]): the 3D view changes every
//! frame, the status bar below it only when the game redraws it, so the play loop copies the
//! 160 view rows and the whole frame only when the bar changed. (Tracking the drawn rows in
//! every drawing call instead was measured: it cost more than the 40 rows it saved.)
//!
//! Wall columns are drawn by unrolled code, four instructions a pixel; a column more than three
//! times taller than its texture (a wall close by) goes through run-length code instead, which
//! reads each texel once and stores it into all the rows it covers: one instruction a pixel and
//! eight a texel.
//! Sprite columns have a loop of their own that skips transparent texels.

use core::arch::asm;

use magic_rays::hardware::{dac_level, paragraphs};
use magic_rays::render::VIEW_HEIGHT;
use magic_rays::screen::{
    FRAME_BYTES, HEIGHT, Screen, TEXTURE_SIDE, TRANSPARENT, TexelColumn, WIDTH,
};

use super::far::FarBlock;
use super::int21::{self, DosError};
use super::port::Port;
use super::scalers::Scalers;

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

/// Points GS at `segment` for the frame's writes: called by [`BackBuffer::fill_rows`] only
/// (so at the allocation and on every frame's clear), never per column.
fn point_gs_at(segment: u16) {
    // SAFETY: compiled code never uses GS, so loading it changes nothing else.
    unsafe { asm!("mov gs, {0:x}", in(reg) segment, options(nomem, nostack, preserves_flags)) };
}

/// The off-screen frame: 64000 bytes in a far block of their own.
///
/// The drawing methods write through GS, which holds the buffer's segment from its
/// allocation on: [`BackBuffer::fill_rows`] (which the allocation calls, and the view's
/// clear every frame) loads it, compiled code never uses GS, and the program has one back
/// buffer at a time (play, the benchmark and the self-test each allocate one, once), so
/// the per-column methods need not load it again.
pub struct BackBuffer {
    block: FarBlock,
    scalers: Scalers,
}

impl BackBuffer {
    /// A back buffer in a DOS memory block of its own, cleared to colour 0, with the
    /// compiled scalers its wall columns are drawn by (in a block of their own).
    pub fn allocate() -> Result<Self, DosError> {
        let segment = int21::allocate(paragraphs(FRAME_BYTES as u32) as u16)?;
        // SAFETY: DOS just gave this program a block of 4000 paragraphs at `segment`.
        let block = unsafe { FarBlock::new(segment, FRAME_BYTES as u32) };
        let scalers = Scalers::generate()?;
        let mut buffer = Self { block, scalers };
        buffer.fill_rows(0, HEIGHT as u16, 0);
        Ok(buffer)
    }

    /// Copies rows `y_start..y_end` (`y_end` at most 200) to VGA memory, starting in the
    /// vertical retrace; the other rows on screen stay as they were. The play loop shows the
    /// view with `present_rows(0, VIEW_HEIGHT)`, and all 200 rows on the frames where it
    /// redrew the status bar (the first frame among them).
    pub fn present_rows(&self, y_start: u16, y_end: u16) {
        wait_for_retrace();
        self.copy_rows_to_vga(y_start, y_end);
    }

    /// Copies the whole frame to VGA memory at once (for the self-test).
    pub fn copy_to_vga(&self) {
        self.copy_rows_to_vga(0, HEIGHT as u16);
    }

    /// Copies rows `y_start..y_end` (`y_end` at most 200) to VGA memory at once (for the
    /// benchmark, which shows frames as the play loop does but without the retrace).
    pub fn copy_rows_to_vga(&self, y_start: u16, y_end: u16) {
        let dwords = y_end.saturating_sub(y_start) * (WIDTH as u16 / 4);
        // SAFETY: DS and ES are pointed at the back buffer and at VGA memory for one
        // `rep movsd` over whole rows inside the frame (both blocks hold 64000 bytes and the
        // rows are at most 0..200), then restored before the block ends, so compiled code
        // never sees them changed.
        unsafe {
            asm!(
                "push si",
                "push ds",
                "push es",
                "mov es, {vga:x}",
                "mov ds, {back:x}",
                "mov si, di",
                "rep movsd",
                "pop es",
                "pop ds",
                "pop si",
                vga = in(reg) VGA_SEGMENT,
                back = in(reg) self.block.segment(),
                inout("cx") dwords => _,
                inout("di") Self::offset(0, y_start) => _,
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
        // SAFETY: callers keep (x, y) inside the frame (the `Screen` contract), so the
        // offset is below 64000, inside the back buffer that GS holds (see [`BackBuffer`]).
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
        point_gs_at(self.block.segment());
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
        if let Some(scaler) = self.scalers.for_walk(count, v, v_step) {
            scaled_column(scaler, Self::offset(x, y_start), texels);
            return;
        }
        let walk_stays_inside = count <= UNROLLED_ROWS
            && v < TEXTURE_ROWS_16_16
            && v_step < TEXTURE_ROWS_16_16
            && v + u32::from(count - 1) * v_step < TEXTURE_ROWS_16_16;
        if walk_stays_inside {
            if RUN_LENGTH_STEPS.contains(&v_step) {
                let start = Self::offset(x, y_start);
                run_length_column(start, count, texels, v, v_step);
            } else {
                unrolled_column(Self::offset(x, y_end), count, texels, v, v_step);
            }
        } else {
            masked_column(Self::offset(x, y_start), count, texels, v, v_step);
        }
    }

    fn sprite_column(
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
        sprite_pixels(Self::offset(x, y_start), count, texels, v, v_step);
    }
}

/// The texture rows of a column in 16.16: a walk whose last `v` is below this never needs
/// the `& 63` of the `Screen` contract. (With `v` and the step below it and at most
/// [`UNROLLED_ROWS`] pixels, the last `v` is below 2^30, so the check needs no 64 bits.)
const TEXTURE_ROWS_16_16: u32 = 64 << 16;

/// Bytes of one pixel's code in [`unrolled_column`]: `mov al,[bx+si]` (2), `mov gs:[di+d16],
/// al` (5), `add cx,dx` (2), `adc bx,bp` (2). The assembler checks it.
const UNROLLED_PIXEL_BYTES: u16 = 11;

/// Rows of unrolled code: the 3D view's height, the tallest wall column there is (a taller
/// one, which only a caller outside the view could ask for, takes the masked loop).
const UNROLLED_ROWS: u16 = VIEW_HEIGHT;

/// Draws `count` (1..=160) pixels of a column that ends just above frame offset `end`, for a
/// texture walk that stays inside the 64 rows (so no mask is needed): four instructions a
/// pixel, unrolled, in [`unrolled_pixels`], called with its arguments already in the
/// registers it wants (no stack frame, no packing).
#[inline(always)]
fn unrolled_column(end: u16, count: u16, texels: &TexelColumn, v: u32, v_step: u32) {
    // SAFETY: GS holds the back buffer (see [`BackBuffer`]: loaded from its allocation on,
    // never changed by compiled code). `unrolled_pixels` writes the rows y_end - count ..
    // y_end of column x, inside the frame by the `Screen` contract (count <= 160 is checked
    // by the caller), and reads texels from the near `texels` array (DS) at rows below 64,
    // because the caller checked that the walk's last row is. It changes only the registers
    // declared here (it saves and restores SI and EBP) and uses the stack only for its
    // return address and those two saves.
    unsafe {
        asm!(
            "call {pixels}",
            pixels = sym unrolled_pixels,
            inout("eax") u32::from(texels.as_ptr() as usize as u16) => _,
            inout("ebx") v => _,
            inout("cx") count => _,
            in("edx") v_step,
            in("di") end,
        );
    }
}

/// The unrolled pixels of [`unrolled_column`], a routine of its own with a register
/// interface: AX = the texels' near address, EBX = `v` (16.16), CX = `count`, EDX = the
/// step (16.16), DI = `end`; it changes EAX, EBX and CX.
///
/// The code is 160 copies of one pixel; copy `j` writes the pixel at `DI - (160 - j) * 320`.
/// Jumping to copy `160 - count` with DI = `end` draws exactly the `count` rows above `end`.
/// The texture row is kept as an integer in BX and a 16-bit fraction in CX; the step as an
/// integer in BP and a fraction in DX, so `add cx, dx` / `adc bx, bp` is the exact 16.16 sum.
/// The code segment starts at link address 0 (linker.ld), so a label's address is its
/// offset in CS and the entry is computed from the end label directly. (The end label is
/// named: Intel syntax reads `3f` as a number. A naked function's code is emitted exactly
/// once, so the name cannot be defined twice.)
#[allow(named_asm_labels)]
#[unsafe(naked)]
extern "C" fn unrolled_pixels() {
    core::arch::naked_asm!(
        "push ebp",
        "push si",
        "mov si, ax",
        "imul ax, cx, -{pixel_bytes}",
        "add ax, offset mr_unrolled_pixels_end",
        "mov cx, bx",
        "shr ebx, 16",
        "mov ebp, edx",
        "shr ebp, 16",
        "jmp ax",
        "2:",
        ".set mr_row_offset, 65536 - {rows} * 320",
        ".rept {rows}",
        "mov al, byte ptr [bx + si]",
        "mov byte ptr gs:[di + mr_row_offset], al",
        "add cx, dx",
        "adc bx, bp",
        ".set mr_row_offset, mr_row_offset + 320",
        ".endr",
        "mr_unrolled_pixels_end:",
        ".if (mr_unrolled_pixels_end - 2b) - {rows} * {pixel_bytes}",
        ".error \"an unrolled pixel is not {pixel_bytes} bytes\"",
        ".endif",
        "pop si",
        "pop ebp",
        "ret",
        pixel_bytes = const UNROLLED_PIXEL_BYTES,
        rows = const UNROLLED_ROWS,
    );
}

/// Draws a whole wall's column from frame offset `start` down by the compiled scaler at
/// `scaler`:0 (see [`super::scalers`]), reading `texels`.
#[inline(always)]
fn scaled_column(scaler: u16, start: u16, texels: &TexelColumn) {
    // SAFETY: `scaler` is the segment of a routine `Scalers::generate` wrote, which reads
    // DS:SI + 0..64 (the near `texels`), writes the rows of its height from GS:DI down (GS
    // holds the back buffer, see [`BackBuffer`]; those rows are the caller's `y_start..y_end`,
    // inside the frame by the `Screen` contract), changes only AL and returns with `retf`.
    // The far pointer (offset 0, then the segment) is pushed and read at SS:BX = DS:BX, and
    // popped after the call; SI is saved and restored around its use.
    unsafe {
        asm!(
            "push si",
            "mov si, ax",
            "push dx",
            "push cx",
            "mov bx, sp",
            // `call far [bx]` (FF /3, ModRM 00 011 111), spelled out: the assembler's 16-bit
            // far-call syntax is not the one LLVM's code16 output uses.
            ".byte 0xFF, 0x1F",
            "add sp, 4",
            "pop si",
            inout("ax") texels.as_ptr() as usize as u16 => _,
            in("cx") 0u16,
            in("dx") scaler,
            in("di") start,
            out("bx") _,
        );
    }
}

/// Bytes of one store in [`run_length_column`]: `mov gs:[di+d16], al`. The assembler checks.
const RUN_STORE_BYTES: u16 = 5;

/// Bytes a `call` pushes here (LLVM's 16-bit code calls with a 32-bit return address).
const RETURN_ADDRESS_BYTES: u16 = 4;

/// The steps (texture rows a pixel, 16.16) of the columns drawn by [`run_length_column`]:
/// from 3 pixels a texel (3 * 4 unrolled instructions against 8 + 3; with 2 the unrolled
/// pixels are cheaper; on the bench, 3 came out one tic ahead of 4) to 199; a run never
/// has more rows than its column, so at most [`UNROLLED_ROWS`] and always inside the stores.
const RUN_LENGTH_STEPS: core::ops::RangeInclusive<u32> = 328..=21845;

/// Draws `count` (1..=160) pixels of a column from frame offset `start` down, for a walk
/// from `v` by `v_step` (in [`RUN_LENGTH_STEPS`]) that stays inside the texture: each texel
/// is read once and stored into all the rows of its run, in [`run_length_pixels`], called
/// with its arguments already in the registers it wants.
#[inline(always)]
fn run_length_column(start: u16, count: u16, texels: &TexelColumn, v: u32, v_step: u32) {
    // SAFETY: GS holds the back buffer (see [`BackBuffer`]: loaded from its allocation on,
    // never changed by compiled code). `run_length_pixels` writes exactly `count` rows of
    // column x from `start` down, inside the frame by the `Screen` contract (count <= 160
    // is checked by the caller), and reads texels from the near `texels` array (DS) at rows
    // below 64, because the caller checked that the walk's last row is. It changes only the
    // registers declared here (it saves and restores SI and EBP) and pops every word it
    // pushes on the stack (SS = DS).
    unsafe {
        asm!(
            "call {pixels}",
            pixels = sym run_length_pixels,
            inout("eax") u32::from(texels.as_ptr() as usize as u16) => _,
            inout("ebx") v => _,
            inout("cx") count => _,
            inout("edx") v_step => _,
            inout("di") start => _,
        );
    }
}

/// The run-length pixels of [`run_length_column`], a routine of its own with a register
/// interface: AX = the texels' near address, EBX = `v` (16.16), CX = `count`, EDX = the
/// step `s` (16.16, in [`RUN_LENGTH_STEPS`]), DI = `start`; it changes EAX, EBX, CX, DX and
/// DI.
///
/// With a step `s` below one texel, the runs after the first have `q = 65536 / s` or
/// `q + 1` pixels. Where the next texel begins inside a run's first pixel (`f`, a 16-bit
/// fraction in `0..s`) decides which: `q` when `f + q * s` reaches the next texel, that is when
/// `f >= r` with `r = 65536 - q * s`. The walk keeps `error = f - r`, so the sign of the error
/// picks the run, and a run of `q` subtracts `r` from it and a run of `q + 1` adds `s - r`:
/// the exact 16.16 walk of the `Screen` contract, one test a texel. The first run (from the
/// fraction `v & 0xFFFF` to the next texel) has `ceil((65536 - f0) / s)` pixels, cut to the
/// column; with `n = 65536 - f0 + s - 1`, the fraction after it is `s - 1 - n mod s`.
///
/// Each run's texel is stored by a call into 160 unrolled stores, one instruction a pixel:
/// store `j` writes `DI - (160 - j) * 320` and the stores end with `ret`, so a run of `k`
/// pixels (at most the column's 160) first moves DI down by its `k` rows, then calls store
/// `160 - k`. The code segment starts at link address 0 (linker.ld), so the stores' end
/// label is their offset in CS. (The labels used as values are named: Intel syntax reads
/// `3f` as a number. A naked function's code is emitted exactly once, so no name is
/// defined twice.)
#[allow(named_asm_labels)]
#[unsafe(naked)]
extern "C" fn run_length_pixels() {
    core::arch::naked_asm!(
        "push ebp",
        "push si",
        "mov si, ax",
        "movzx ebp, dx",
        // AX = q, DX = r.
        "xor ax, ax",
        "mov dx, 1",
        "div bp",
        // The constants, from the top: s - r (+20), r (+18), the bytes of a long (+16) and
        // a short (+14) run, long (+12) and short (+10), the end of the stores (+8), the
        // entries of a long (+4) and a short (+0) run as dwords (the calls through them push
        // 32-bit return addresses, as `ret` expects).
        "push bp",
        "sub word ptr [esp], dx",
        "push dx",
        "imul dx, ax, {row_bytes}",
        "add dx, {row_bytes}",
        "push dx",
        "sub dx, {row_bytes}",
        "push dx",
        "inc ax",
        "push ax",
        "dec ax",
        "push ax",
        "mov dx, offset mr_run_stores_end",
        "push dx",
        "imul ax, ax, -{store_bytes}",
        "add ax, dx",
        "movzx eax, ax",
        "lea edx, [eax - {store_bytes}]",
        "push edx",
        "push eax",
        // The first run: AX = its pixels, DX = the error after it.
        "movzx eax, bx",
        "neg eax",
        "lea eax, [eax + ebp + 65535]",
        "xor edx, edx",
        "div ebp",
        "sub bp, dx",
        "dec bp",
        "sub bp, word ptr [esp + 18]",
        "mov dx, bp",
        "cmp ax, cx",
        "jbe 14f",
        "mov ax, cx",
        "14:",
        "mov bp, ax",
        "shr ebx, 16",
        "add si, bx",
        "lodsb",
        "sub cx, bp",
        "jle 8f",
        "call 9f",
        // The next run: its texel, then a short (15) or a long (7) run by the error's sign.
        // Each run's code ends by loading the next texel (`lodsb`: SI walks the texels; the
        // direction flag is clear, as the ABI keeps it) and branching on the sign of the
        // error it left, which no instruction between changes the flags of; so a short run
        // after a short one and a long after a long one take no extra jump.
        "lodsb",
        "test dx, dx",
        "js 7f",
        "15:",
        "sub cx, word ptr [esp + 10]",
        "jle 12f",
        "add di, word ptr [esp + 14]",
        "sub dx, word ptr [esp + 18]",
        "call dword ptr [esp]",
        "lodsb",
        "jns 15b",
        "7:",
        "sub cx, word ptr [esp + 12]",
        "jle 13f",
        "add di, word ptr [esp + 16]",
        "add dx, word ptr [esp + 20]",
        "call dword ptr [esp + 4]",
        "lodsb",
        "js 7b",
        "jmp 15b",
        // The last run is cut to the pixels left (CX + BP of them).
        "12:",
        "mov bp, word ptr [esp + 10]",
        "jmp 8f",
        "13:",
        "mov bp, word ptr [esp + 12]",
        "8:",
        "add bp, cx",
        "call 9f",
        "add sp, 22",
        "pop si",
        "pop ebp",
        "ret",
        // A run of BP pixels: DI moves to its end, then a jump to store 160 - BP, whose
        // `ret` returns to this routine's caller.
        "9:",
        "push bp",
        "imul bp, bp, {row_bytes}",
        "add di, bp",
        "pop bp",
        "imul bp, bp, -{store_bytes}",
        "add bp, word ptr [esp + {return_bytes} + 8]",
        "jmp bp",
        "2:",
        ".set mr_run_offset, 65536 - {rows} * 320",
        ".rept {rows}",
        "mov byte ptr gs:[di + mr_run_offset], al",
        ".set mr_run_offset, mr_run_offset + 320",
        ".endr",
        "mr_run_stores_end:",
        "ret",
        ".if (mr_run_stores_end - 2b) - {stores_bytes}",
        ".error \"a run's store is not {store_bytes} bytes\"",
        ".endif",
        store_bytes = const RUN_STORE_BYTES,
        rows = const UNROLLED_ROWS,
        stores_bytes = const RUN_STORE_BYTES * UNROLLED_ROWS,
        row_bytes = const WIDTH,
        return_bytes = const RETURN_ADDRESS_BYTES,
    );
}

/// Draws `count` (1..=200) pixels of a sprite column from frame offset `start` down, leaving
/// the pixels whose texel is [`TRANSPARENT`] as they were: ten instructions a pixel.
///
/// The walk is [`unrolled_column`]'s exact 16.16 sum (row in BX, fraction in CX, the step's
/// integer in BP and fraction in DX), with the row masked to 0..64 after every step as the
/// `Screen` contract says; the count runs down in AH, beside the texel in AL.
fn sprite_pixels(start: u16, count: u16, texels: &TexelColumn, v: u32, v_step: u32) {
    let [texels_low, texels_high] = (texels.as_ptr() as usize as u16).to_le_bytes();
    let pointer_and_step = u32::from_le_bytes([
        texels_low,
        texels_high,
        (v_step >> 16) as u8,
        (v_step >> 24) as u8,
    ]);
    let step_and_count = (v_step & 0xFFFF) | (u32::from(count) << 16);
    // SAFETY: GS holds the back buffer (see [`BackBuffer`]: loaded from its allocation on, never changed by compiled code);
    // the loop writes at most `count` pixels of one column from `start` down, all inside the
    // frame by the `Screen` contract (which also keeps `count` within 200, so it fits AH).
    // Texels are read from the near `texels` array (DS) at BX, masked to 0..64. SI and EBP
    // are saved and restored, so compiled code never sees them changed.
    unsafe {
        asm!(
            "push ebp",
            "push si",
            "mov si, ax",
            "shr eax, 16",
            "mov bp, ax",
            "mov eax, edx",
            "shr eax, 16",
            "mov ah, al",
            "2:",
            "mov al, byte ptr [bx + si]",
            "cmp al, {transparent}",
            "je 3f",
            "mov byte ptr gs:[di], al",
            "3:",
            "add di, {row_bytes}",
            "add cx, dx",
            "adc bx, bp",
            "and bx, {row_mask}",
            "dec ah",
            "jnz 2b",
            "pop si",
            "pop ebp",
            transparent = const TRANSPARENT,
            row_bytes = const WIDTH,
            row_mask = const TEXTURE_SIDE - 1,
            inout("eax") pointer_and_step => _,
            inout("ebx") (v >> 16) & (TEXTURE_SIDE as u32 - 1) => _,
            inout("ecx") v & 0xFFFF => _,
            inout("edx") step_and_count => _,
            inout("edi") u32::from(start) => _,
        );
    }
}

/// Draws `count` pixels of a column from frame offset `start` down, masking each texture
/// row to 0..64 as the `Screen` contract says: the path for walks that leave the texture.
fn masked_column(start: u16, count: u16, texels: &TexelColumn, v: u32, v_step: u32) {
    // SAFETY: GS holds the back buffer (see [`BackBuffer`]: loaded from its allocation on, never changed by compiled code);
    // the loop writes `count` pixels of one column from `start` down, all inside the frame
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
            inout("edi") u32::from(start) => _,
            inout("edx") v => _,
            inout("cx") count => _,
        );
    }
}
