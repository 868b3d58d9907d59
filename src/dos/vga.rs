//! The VGA in unchained 256-colour mode ("mode Y"): the DAC palette, three pages, page flips.
//!
//! Mode 13h as the BIOS sets it shows one 64000-byte page through "chain 4", which spreads
//! consecutive bytes over the four memory planes. With chain 4 switched off (three register
//! writes) the same 320x200 picture reads pixel `x` of row `y` from plane `x % 4` at byte
//! `y * 80 + x / 4`, and the 256 KiB of VGA memory hold several pages. Frames are drawn into
//! the page not on screen, the back buffer, and shown by pointing the CRTC's start address at
//! it (a page flip): no 64000-byte copy, and never a half-drawn frame on screen, since the
//! CRTC takes the new start only at the vertical retrace. There are three pages, used in turn
//! ([`PageRing`]): the one on screen, the one shown last (on screen from the next retrace),
//! and the one drawn into, so no frame waits for the retrace. (Copying a whole frame in the
//! retrace, as mode 13h would need, outlasts the blank on a real VGA.)
//!
//! The sequencer's map mask picks the planes a write goes to: a column is one plane, so a wall
//! or sprite column costs one `out` and then the same stores as in mode 13h, 80 bytes apart;
//! with all four planes enabled a byte store fills four pixels, so clearing the view is a
//! quarter of the stores.
//!
//! Every write goes to the page being drawn into, the status bar's too: the play loop draws
//! the bar into each page in turn after it changed, never into a page on screen. The picture
//! on screen is read back a row at a time, for hashes and screenshots, by
//! [`BackBuffer::shown_row`], which gathers the row's pixels from the four planes.
//!
//! Wall columns are drawn by the compiled scalers of [`super::scalers`]; those of walls taller
//! than the view that have none (nearer than the scalers go, or all of them if DOS had no
//! memory for their block) by run-length code, which reads each texel once and stores it into
//! all the rows it covers: one instruction a pixel and eight a texel. Neighbouring columns of
//! a clipped wall that show the same texels are drawn together, by one scaler call or one
//! run-length pass with all their planes enabled.
//! Sprites come as runs of opaque rows (the sprite stage leaves their transparent texels
//! out) and are drawn as texture columns, by a pixel loop.

use core::arch::asm;

use magic_rays::hardware::{PageRing, dac_level};
use magic_rays::screen::{FrameStage, Screen};
use magic_rays::texture::{TEXTURE_SIDE, TexelColumn};
use magic_rays::view::{VIEW_HEIGHT, span_of_half, texel_walk};

use super::exit;
use super::far::{self, FarColumn};
use super::planar::ROW_BYTES;
use super::port::Port;
use super::scalers::{MAX_HALF, ScalerEntry, Scalers};

/// The segment of VGA memory in the 256-colour modes.
pub const VGA_SEGMENT: u16 = 0xA000;
/// DAC write index port: the first colour the next writes to [`DAC_DATA`] set.
const DAC_WRITE_INDEX: Port<u8> = Port::new(0x3C8);
/// DAC data port: red, green, blue in turn, 6 bits each.
const DAC_DATA: Port<u8> = Port::new(0x3C9);
/// The sequencer's index port; a 16-bit write sets the register in the low byte to the value
/// in the high byte.
const SEQUENCER: Port<u16> = Port::new(0x3C4);
/// Sequencer register 2: the map mask, one bit a plane written.
const MAP_MASK: u16 = 0x02;
/// The sequencer's data port: with the index left at [`MAP_MASK`] (see
/// [`BackBuffer::enter_mode`]), one byte written here is the map mask. (A 16-bit write costs
/// DOSBox two port writes; the map mask changes on every column.)
const MAP_MASK_DATA: Port<u8> = Port::new(0x3C5);
/// Sequencer register 4, memory mode: 0x06 is chain 4 off, odd/even off, all 256 KiB.
const MEMORY_MODE_UNCHAINED: u16 = 0x0604;
/// The graphics controller's index port (16-bit writes as for [`SEQUENCER`]).
const GRAPHICS_CONTROLLER: Port<u16> = Port::new(0x3CE);
/// Graphics controller register 4: the plane that reads come from.
const READ_MAP_SELECT: u16 = 0x04;
/// The CRTC's index port (colour), 16-bit writes as for [`SEQUENCER`].
const CRTC: Port<u16> = Port::new(0x3D4);
/// CRTC register 0x14, underline location: 0 turns doubleword addressing off.
const UNDERLINE_OFF: u16 = 0x0014;
/// CRTC register 0x17, mode control: 0xE3 turns byte addressing on.
const MODE_CONTROL_BYTES: u16 = 0xE317;
/// CRTC registers 0x0C and 0x0D: the start address's high and low bytes.
const START_ADDRESS_HIGH: u16 = 0x0C;
const START_ADDRESS_LOW: u16 = 0x0D;
/// All four planes, for a map mask.
const ALL_PLANES: u8 = 0x0F;

/// The bytes of a plane each page takes: 16000 used of 16 KiB.
const PAGE_BYTES: u16 = 0x4000;

/// Where page `page` of the [`PageRing`] starts in a plane: page 0 at 0, the next ones
/// [`PAGE_BYTES`] apart.
const fn page_start(page: u8) -> u16 {
    page as u16 * PAGE_BYTES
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

/// The map masks that enable one plane, plane `p`'s at `[p]`: looked up for each column
/// instead of shifted together.
const ONE_PLANE: [u8; 4] = [0x01, 0x02, 0x04, 0x08];

/// The map mask of column `x`'s plane.
fn plane_of(x: u16) -> u8 {
    ONE_PLANE[usize::from(x % 4)]
}

pub use drawing::BackBuffer;
use drawing::Pen;

/// The back buffer's state, in a module of its own so that nothing else can make a [`Pen`]:
/// every store into VGA memory is a method of the pen, and the only way to get one is
/// [`BackBuffer::pen`], which draws the pending column first. So no drawing can land under
/// a column still held back, and no drawing method can forget to draw it first; the page
/// flip here draws it before it shows the page.
mod drawing {
    use core::arch::asm;

    use magic_rays::hash::Fnv1a;

    use super::super::timer::StageClock;
    use magic_rays::screen::{HEIGHT, WIDTH};
    use magic_rays::texture::{TEXTURE_SIDE, TexelColumn};
    use magic_rays::view::span_of_half;

    use super::{
        ALL_PLANES, CRTC, FarColumn, GRAPHICS_CONTROLLER, MAP_MASK, MEMORY_MODE_UNCHAINED,
        MODE_CONTROL_BYTES, PageRing, PendingRun, READ_MAP_SELECT, ROW_BYTES, SEQUENCER,
        START_ADDRESS_HIGH, START_ADDRESS_LOW, ScalerEntry, Scalers, UNDERLINE_OFF, VGA_SEGMENT,
        exit, far_column, page_offset, page_start, plane_of,
    };

    /// The off-screen page of VGA memory, drawn into while the other page is shown.
    ///
    /// It draws only through its [`Pen`] (see the [`drawing`] module). The drawing methods write through GS, which holds VGA memory's segment from
    /// [`BackBuffer::enter_mode`] on: compiled code never uses GS, and nothing else in the
    /// program loads it, so no method loads it again.
    pub struct BackBuffer {
        scalers: Scalers,
        /// A clipped wall's column not drawn yet, and the neighbours that show the same texture
        /// column.
        pending: Option<PendingRun>,
        /// A near copy of the pending column's texels, for the run-length code, which reads them
        /// at DS:SI.
        pending_texels: TexelColumn,
        /// Which page is drawn into, which shown (see [`PageRing`]).
        pages: PageRing,
        /// Where the page drawn into starts.
        drawn_page: u16,
        /// The time of each stage of the frames, when they are timed (the timedemo).
        clock: Option<StageClock>,
    }

    impl BackBuffer {
        /// The drawing state, with the compiled `scalers` its wall columns are drawn by (in a
        /// DOS block of their own: [`Scalers::generate`]). Call [`BackBuffer::enter_mode`]
        /// before drawing.
        pub const fn new(scalers: Scalers) -> Self {
            Self {
                scalers,
                pending: None,
                pending_texels: [0; TEXTURE_SIDE],
                pages: PageRing::new(),
                drawn_page: page_start(PageRing::new().drawn()),
                clock: None,
            }
        }

        /// Whether the clipped walls have compiled scalers too (see [`Scalers::clipped_too`]).
        #[cfg(feature = "cold")]
        pub const fn clipped_scalers(&self) -> bool {
            self.scalers.clipped_too()
        }

        /// Sets mode 13h (remembered, so that [`exit`] puts the old mode back), unchains it,
        /// clears every page to colour 0 and shows page 0 while page 1 is drawn.
        pub fn enter_mode(&mut self) {
            exit::enter_mode_13h();
            // SAFETY: these are the documented register values that switch mode 13h's chain 4
            // and doubleword addressing off; the picture stays 320x200 in 256 colours. GS is
            // loaded with VGA memory's segment for good (see [`BackBuffer`]), and ES points at
            // it for one `rep stosd` over the 64 KiB of each plane (all four enabled), restored
            // before the block ends.
            unsafe {
                SEQUENCER.write(MEMORY_MODE_UNCHAINED);
                CRTC.write(UNDERLINE_OFF);
                CRTC.write(MODE_CONTROL_BYTES);
                // All planes, and the index left at the map mask for `select_planes`.
                SEQUENCER.write(u16::from(ALL_PLANES) << 8 | MAP_MASK);
                asm!(
                    "mov gs, {segment:x}",
                    "push es",
                    "mov es, {segment:x}",
                    "rep stosd",
                    "pop es",
                    segment = in(reg) VGA_SEGMENT,
                    in("eax") 0u32,
                    inout("di") 0u16 => _,
                    inout("cx") 0x4000u16 => _,
                );
            }
            self.pages = PageRing::new();
            self.drawn_page = page_start(self.pages.drawn());
            show_page(page_start(self.pages.shown()));
        }

        /// Shows the page just drawn (the CRTC takes it at the next vertical retrace) and
        /// draws into the next one, which is on screen neither now nor after that retrace
        /// ([`PageRing`]): nothing waits for the retrace. The play loop shows at most one
        /// frame a tic, so a retrace comes between any two pages shown and no page drawn
        /// into is ever on screen; the bench and demo playback, which show frames as fast as
        /// they can, may show a frame torn, never a different one.
        pub fn flip(&mut self) {
            self.draw_pending();
            self.pages.flip();
            show_page(page_start(self.pages.shown()));
            self.drawn_page = page_start(self.pages.drawn());
        }

        /// Times the stages of every frame from now on ([`Screen::stage_done`]).
        pub fn time_stages(&mut self) {
            self.clock = Some(StageClock::start());
        }

        /// The stages' times, if they are timed.
        pub const fn stage_clock(&mut self) -> Option<&mut StageClock> {
            self.clock.as_mut()
        }

        /// The hash of what is on screen: the 64000 pixels of the shown page, row by row.
        pub fn shown_hash(&self) -> u32 {
            let mut hasher = Fnv1a::new();
            let mut row = [0u8; WIDTH];
            for y in 0..HEIGHT as u16 {
                self.shown_row(y, &mut row);
                hasher.update(&row);
            }
            hasher.finish()
        }

        /// Row `y` (below 200) of the picture on screen, pixel `x` at `row[x]`, gathered from the
        /// four planes (for hashes and screenshots).
        pub fn shown_row(&self, y: u16, row: &mut [u8; WIDTH]) {
            let shown = page_start(self.pages.shown()) + y * ROW_BYTES;
            for plane in 0..4u16 {
                // SAFETY: the read map only chooses the plane VGA memory reads come from. The
                // loop reads the row's 80 bytes of this plane through GS (VGA memory, see
                // [`BackBuffer`]) and writes every fourth byte of `row` from `plane` on (ES = DS,
                // `row` is near), so inside its 320. SI is saved and restored.
                unsafe {
                    GRAPHICS_CONTROLLER.write(plane << 8 | READ_MAP_SELECT);
                    asm!(
                        "push si",
                        "mov si, {shown:x}",
                        "2:",
                        "mov al, byte ptr gs:[si]",
                        "stosb",
                        "add di, 3",
                        "inc si",
                        "loop 2b",
                        "pop si",
                        shown = in(reg) shown,
                        inout("di") row.as_mut_ptr() as usize as u16 + plane => _,
                        inout("cx") ROW_BYTES => _,
                        out("al") _,
                    );
                }
            }
        }

        /// The pen to draw with, after the pending column is drawn.
        #[inline(always)]
        pub(super) fn pen(&mut self) -> Pen<'_> {
            self.draw_pending();
            Pen {
                page: &self.drawn_page,
            }
        }

        /// The pen, like [`BackBuffer::pen`], and the compiled scaler of walls of half height
        /// `half`, if there is one.
        #[inline(always)]
        pub(super) fn pen_and_scaler(&mut self, half: u16) -> (Pen<'_>, Option<&ScalerEntry>) {
            self.draw_pending();
            let pen = Pen {
                page: &self.drawn_page,
            };
            (pen, self.scalers.for_half(half))
        }

        /// The compiled scalers.
        pub(super) const fn scalers(&self) -> &Scalers {
            &self.scalers
        }

        /// The pending column, for a neighbour to join it.
        pub(super) fn pending_run(&mut self) -> Option<&mut PendingRun> {
            self.pending.as_mut()
        }

        /// Draws the pending column, if any, and holds back column `x` of a clipped wall of
        /// half height `half` drawn from `place` instead (made after the drawing, so that
        /// nothing of it is kept across the call).
        #[inline(always)]
        pub(super) fn hold(&mut self, x: u16, half: u16, place: FarColumn) {
            self.draw_pending();
            self.pending = Some(PendingRun {
                place,
                next_x: x + 1,
                planes: plane_of(x),
                // A clipped wall's rows are the view's: its first is row 0.
                start: page_offset(self.drawn_page, x, 0),
                half,
            });
        }

        /// Draws the pending clipped column, if there is one, into the planes of every column
        /// it stands for.
        #[inline(always)]
        fn draw_pending(&mut self) {
            if self.pending.is_some() {
                self.draw_pending_run();
            }
        }

        /// [`BackBuffer::draw_pending`]'s drawing, out of line: only the check is paid by every
        /// drawing call.
        #[inline(never)]
        fn draw_pending_run(&mut self) {
            if let Some(run) = self.pending.take() {
                // The one pen not made by `pen`: the one that draws what every pen waits for.
                let pen = Pen {
                    page: &self.drawn_page,
                };
                pen.select_planes(run.planes);
                match self.scalers.for_half(run.half) {
                    Some(scaler) => pen.scaled_column(scaler, run.start, run.place),
                    None => {
                        far_column(run.place, &mut self.pending_texels);
                        let span = span_of_half(run.half);
                        pen.run_length_column(
                            run.start,
                            span.y_end - span.y_start,
                            &self.pending_texels,
                            span.v_start,
                            span.v_step,
                        );
                    }
                }
            }
        }
    }

    /// Leave to write VGA memory, for as long as it lives: while it does, the back buffer
    /// (borrowed by it) cannot hold back a new column, and the one it held was drawn when the
    /// pen was made. It holds only where the drawn page's start is kept, read when an offset
    /// is worked out.
    #[derive(Clone, Copy)]
    pub(super) struct Pen<'a> {
        /// The drawn page's start, for [`Pen::offset`] (read where it is needed).
        pub(super) page: &'a u16,
    }

    /// Points the CRTC's start address at the page starting at `start`.
    fn show_page(start: u16) {
        let [low, high] = start.to_le_bytes();
        // SAFETY: the start address only chooses where in VGA memory the picture begins; both
        // pages lie inside it.
        unsafe {
            CRTC.write(u16::from(high) << 8 | START_ADDRESS_HIGH);
            CRTC.write(u16::from(low) << 8 | START_ADDRESS_LOW);
        }
    }
}

/// The offset of pixel (x, y)'s byte (in plane `x % 4`) in the page starting at `page`.
const fn page_offset(page: u16, x: u16, y: u16) -> u16 {
    page + y * ROW_BYTES + x / 4
}

impl Pen<'_> {
    /// The offset in the drawn page of pixel (x, y)'s byte (in plane `x % 4`).
    fn offset(self, x: u16, y: u16) -> u16 {
        page_offset(*self.page, x, y)
    }

    /// Enables the planes in `mask` for the writes that follow.
    fn select_planes(self, mask: u8) {
        // SAFETY: the sequencer's index is the map mask's from `enter_mode` on (nothing else
        // writes the index), and the map mask only chooses which planes VGA memory writes
        // reach.
        unsafe { MAP_MASK_DATA.write(mask) };
    }

    /// Enables column `x`'s plane alone for the writes that follow.
    fn select_plane_of(self, x: u16) {
        self.select_planes(plane_of(x));
    }

    /// Stores `colour` at `offset` of VGA memory (in the planes enabled).
    fn store(self, offset: u16, colour: u8) {
        // SAFETY: GS holds VGA memory (see [`BackBuffer`]); every offset is inside its 64 KiB.
        unsafe {
            asm!(
                "mov byte ptr gs:[{offset:e}], {colour}",
                offset = in(reg) u32::from(offset),
                colour = in(reg_byte) colour,
                options(nostack, preserves_flags),
            );
        }
    }
    /// Fills `rows` rows of a page from offset `start` with `colour` (in the planes enabled).
    #[inline(never)]
    fn fill(self, start: u16, rows: u16, colour: u8) {
        let dwords = rows * (ROW_BYTES / 4);
        // SAFETY: ES is pointed at VGA memory for one `rep stosd` over whole rows of one page
        // (inside VGA memory's 64 KiB), then restored.
        unsafe {
            asm!(
                "push es",
                "mov es, {segment:x}",
                "rep stosd",
                "pop es",
                segment = in(reg) VGA_SEGMENT,
                in("eax") u32::from_ne_bytes([colour; 4]),
                inout("di") start => _,
                inout("cx") dwords => _,
            );
        }
    }
    /// Draws a wall's column, whose view row 0 is at page offset `top`, by the compiled scaler
    /// `scaler` points at (see [`super::scalers`]), reading its texels at the far pointer
    /// `place`, into the planes enabled.
    #[inline(always)]
    fn scaled_column(self, scaler: &ScalerEntry, top: u16, place: FarColumn) {
        let (segment, offset) = (place.segment(), place.offset());
        // SAFETY: `scaler` is the far pointer to a routine `Scalers::generate` wrote, which reads
        // DS:BX + 0..64, writes its wall's view rows (at most the view's 160) of the column whose
        // row 0 is at DI to VGA memory through GS (which holds it, see [`BackBuffer`]; `top` is a
        // column's row 0 in the drawn page), changes only AX and returns with `retf`. DS is the
        // texture column's segment for the call, saved and given back at once; the scaler's far
        // pointer is read at SS:ECX (SS is the program's data segment, where the near `scaler`
        // lies, so ECX is below 64 KiB, as a real-mode address must be), and nothing that runs
        // meanwhile reads through DS (the interrupt handlers load their own). A real-mode far
        // pointer always reads some memory; one from `WallColumns` reads a column of the pack.
        unsafe {
            asm!(
                "push ds",
                "mov ds, {segment:x}",
                // `call far ss:[ecx]` (the SS override, the address-size prefix, then FF /3 with
                // ModRM 00 011 001), spelled out: the assembler's 16-bit far-call syntax is not
                // the one LLVM's code16 output uses.
                ".byte 0x36, 0x67, 0xFF, 0x19",
                "pop ds",
                segment = in(reg) segment,
                in("ecx") u32::from(scaler as *const ScalerEntry as usize as u16),
                in("bx") offset,
                in("di") top,
                out("ax") _,
            );
        }
    }
    /// Draws `count` (1..=160) pixels of a column from page offset `start` down, for a walk
    /// from `v` by `v_step` (in [`RUN_LENGTH_STEPS`]) that stays inside the texture: each texel
    /// is read once and stored into all the rows of its run, in [`run_length_pixels`], called
    /// with its arguments already in the registers it wants.
    #[inline(always)]
    fn run_length_column(self, start: u16, count: u16, texels: &TexelColumn, v: u32, v_step: u32) {
        // SAFETY: GS holds VGA memory (see [`BackBuffer`]: loaded when the mode is entered,
        // never changed by compiled code). `run_length_pixels` writes exactly `count` rows of
        // column x from `start` down, inside the drawn page's view (checked by the caller), and
        // reads texels from the near `texels` array (DS) at rows below 64, because the caller
        // checked that the walk's last row is. It changes only the registers declared here (it
        // saves and restores SI and EBP) and pops every word it pushes on the stack (SS = DS).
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
    /// Draws `count` (1..=160) pixels of a column from page offset `start` down, each texel as
    /// the walk from `v` by `v_step` reads it: eight instructions a pixel (texture columns:
    /// sprites' opaque runs, and walls the faster paths turned down).
    ///
    /// The walk is the exact 16.16 sum `add cx, dx` / `adc bx, bp` (row in BX, fraction in CX,
    /// the step's integer in BP and fraction in DX), with the row masked to 0..64 after every
    /// step as the `Screen` contract says; the count runs down in AH, beside the texel in AL.
    fn walked_pixels(self, start: u16, count: u16, texels: &TexelColumn, v: u32, v_step: u32) {
        let [texels_low, texels_high] = (texels.as_ptr() as usize as u16).to_le_bytes();
        let pointer_and_step = u32::from_le_bytes([
            texels_low,
            texels_high,
            (v_step >> 16) as u8,
            (v_step >> 24) as u8,
        ]);
        let step_and_count = (v_step & 0xFFFF) | (u32::from(count) << 16);
        // SAFETY: GS holds VGA memory (see [`BackBuffer`]: loaded when the mode is entered, never
        // changed by compiled code); the loop writes at most `count` pixels of one column from
        // `start` down, inside the drawn page's view (checked by the caller; so `count` fits AH).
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
                "mov byte ptr gs:[di], al",
                "add di, {row_bytes}",
                "add cx, dx",
                "adc bx, bp",
                "and bx, {row_mask}",
                "dec ah",
                "jnz 2b",
                "pop si",
                "pop ebp",
                row_bytes = const ROW_BYTES,
                row_mask = const TEXTURE_SIDE - 1,
                inout("eax") pointer_and_step => _,
                inout("ebx") (v >> 16) & (TEXTURE_SIDE as u32 - 1) => _,
                inout("ecx") v & 0xFFFF => _,
                inout("edx") step_and_count => _,
                inout("edi") u32::from(start) => _,
            );
        }
    }
}

/// A clipped wall's column (one with a scaler or one the run-length code can draw), held
/// back so that the next columns of its group of four that show the same texture column at
/// the same height can join it: one scaler call or one pass of the run-length code then
/// stores into all their planes at once. Nothing can draw before it is drawn: drawing needs
/// a [`Pen`], and the pen is made only after it (see [`Pending`]).
struct PendingRun {
    /// Where its texels lie (a texture column of the pack).
    place: FarColumn,
    /// The column after the last one it stands for.
    next_x: u16,
    /// The planes of the columns it stands for.
    planes: u8,
    /// The page offset of its first row (the view's top row: the wall fills the view).
    start: u16,
    /// The wall's half height, which gives its walk ([`span_of_half`]).
    half: u16,
}

impl PendingRun {
    /// Whether column `x` drawing a wall of half height `half` can join the run as far as
    /// its place and walk go: the next column, in the same group of four, the same height.
    fn takes(&self, x: u16, half: u16) -> bool {
        x == self.next_x && !x.is_multiple_of(4) && half == self.half
    }
}

/// Copies the texel column at the far pointer `place` to `out`.
fn far_column(place: FarColumn, out: &mut TexelColumn) {
    let (segment, offset) = (place.segment(), place.offset());
    // SAFETY: a real-mode far pointer always reads some memory; one from `WallColumns` is a
    // column of the pack, 64 bytes at an offset below 16, inside its block.
    unsafe { far::copy_column(segment, offset, out) }
}

impl Screen for BackBuffer {
    type Place = FarColumn;

    fn stage_done(&mut self, stage: FrameStage) {
        if let Some(clock) = self.stage_clock() {
            clock.mark(stage);
        }
    }

    fn put_pixel(&mut self, x: u16, y: u16, colour: u8) {
        let pen = self.pen();
        pen.select_plane_of(x);
        pen.store(pen.offset(x, y), colour);
    }

    fn fill_column(&mut self, x: u16, y_start: u16, y_end: u16, colour: u8) {
        let pen = self.pen();
        pen.select_plane_of(x);
        let mut offset = pen.offset(x, y_start);
        for _ in y_start..y_end {
            pen.store(offset, colour);
            offset += ROW_BYTES;
        }
    }

    /// Each group of four columns (one byte a row) at once: the group's columns in the block
    /// are its planes enabled together, so a row of a whole group is one store.
    fn fill_block(&mut self, x_start: u16, x_end: u16, y_start: u16, y_end: u16, colour: u8) {
        let pen = self.pen();
        let mut x = x_start;
        while x < x_end {
            let group_end = ((x | 3) + 1).min(x_end);
            pen.select_planes(((1u8 << (group_end - x)) - 1) << (x % 4));
            let mut offset = pen.offset(x, y_start);
            for _ in y_start..y_end {
                pen.store(offset, colour);
                offset += ROW_BYTES;
            }
            x = group_end;
        }
    }

    fn fill_rows(&mut self, y_start: u16, y_end: u16, colour: u8) {
        let pen = self.pen();
        pen.select_planes(ALL_PLANES);
        if y_start < y_end {
            pen.fill(pen.offset(0, y_start), y_end - y_start, colour);
        }
    }

    // `wall_column` is the `Screen` contract's own (the walk, pixel by pixel): the renderer
    // hands this screen a copy only of a wall `wall_column_from` turned down, which no faster
    // code here can draw.

    /// A wall straight from its texture column's far pointer
    /// ([`super::textures::WallColumns`]), with no copy: a whole one by its scaler, a clipped
    /// one joining the pending run if it shows the same texture column at the same height
    /// as its column, or else becoming the pending run itself (when a scaler or the
    /// run-length code can draw it). Any other is turned down.
    fn wall_column_from(&mut self, x: u16, half: u16, place: FarColumn) -> bool {
        if half <= MAX_HALF {
            // Drawn first even if no scaler draws this wall: `wall_column` would draw it next.
            let (pen, scaler) = self.pen_and_scaler(half);
            let Some(scaler) = scaler else {
                return false;
            };
            pen.select_plane_of(x);
            pen.scaled_column(scaler, pen.offset(x, 0), place);
            return true;
        }
        if let Some(run) = self.pending_run()
            && run.takes(x, half)
            && run.place == place
        {
            run.planes |= plane_of(x);
            run.next_x = x + 1;
            return true;
        }
        let drawable = self.scalers().for_half(half).is_some() || {
            let span = span_of_half(half);
            fits_run_length(
                span.y_end,
                span.y_end - span.y_start,
                span.v_start,
                span.v_step,
            )
        };
        if !drawable {
            return false;
        }
        self.hold(x, half, place);
        true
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
        let pen = self.pen();
        let count = y_end.saturating_sub(y_start);
        if count == 0 {
            return;
        }
        if y_end <= VIEW_HEIGHT {
            // Pixel by pixel in the loop: the run-length code gave other pixels than the
            // walk for some of the sprites' runs (which start inside their texture).
            pen.select_plane_of(x);
            pen.walked_pixels(pen.offset(x, y_start), count, texels, v, v_step);
        } else {
            // The `Screen` contract's walk, pixel by pixel: for walks no wall or sprite of
            // the view has (one that reaches the status bar).
            for (y, texel) in texel_walk(texels, y_start..y_end, v, v_step) {
                self.put_pixel(x, y, texel);
            }
        }
    }

    /// Columns `x` and `x + 1` with one store a pixel when they share an address (`x` even:
    /// planes 0 and 1, or 2 and 3), in the view.
    fn texture_column_pair(
        &mut self,
        x: u16,
        y_start: u16,
        y_end: u16,
        texels: &TexelColumn,
        v: u32,
        v_step: u32,
    ) {
        let count = y_end.saturating_sub(y_start);
        if x.is_multiple_of(2) && y_end <= VIEW_HEIGHT && count > 0 {
            let pen = self.pen();
            pen.select_planes(plane_of(x) | plane_of(x + 1));
            pen.walked_pixels(pen.offset(x, y_start), count, texels, v, v_step);
        } else {
            self.texture_column(x, y_start, y_end, texels, v, v_step);
            self.texture_column(x + 1, y_start, y_end, texels, v, v_step);
        }
    }
}

/// Whether the run-length code can draw `count` (at least 1) rows ending before view row
/// `y_end`, walked from `v` by `v_step`: inside the view, with a step it takes, and never
/// leaving the texture.
fn fits_run_length(y_end: u16, count: u16, v: u32, v_step: u32) -> bool {
    y_end <= VIEW_HEIGHT
        && RUN_LENGTH_STEPS.contains(&v_step)
        && v < TEXTURE_ROWS_16_16
        && v + u32::from(count - 1) * v_step < TEXTURE_ROWS_16_16
}

/// The texture rows of a column in 16.16: a walk whose last `v` is below this never needs
/// the `& 63` of the `Screen` contract. (With `v` below it, a step in [`RUN_LENGTH_STEPS`]
/// and at most [`RUN_ROWS`] pixels, the last `v` is below 2^24, so the check needs no 64
/// bits.)
const TEXTURE_ROWS_16_16: u32 = 64 << 16;

/// Rows of the run-length code's stores: the 3D view's height, the tallest wall column
/// there is (a column reaching below the view takes the pixel-by-pixel walk).
const RUN_ROWS: u16 = VIEW_HEIGHT;

/// Bytes of one store in [`run_length_column`]: `mov gs:[di+d16], al`. The assembler checks.
const RUN_STORE_BYTES: u16 = 5;

/// Bytes a `call` pushes here (LLVM's 16-bit code calls with a 32-bit return address).
const RETURN_ADDRESS_BYTES: u16 = 4;

/// The steps (texture rows a pixel, 16.16) of the columns drawn by [`run_length_column`]:
/// under one texel a pixel (every clipped wall: a wall taller than the view steps under
/// 64 / 162 texels a pixel), and at least 81, so that a run of `65536 / 81 + 1 = 810` rows
/// is still `810 * 80` bytes of a 16-bit register (the nearest wall steps 81). A run never
/// has more rows than its column, so at most [`RUN_ROWS`] and always inside the stores.
const RUN_LENGTH_STEPS: core::ops::RangeInclusive<u32> = 81..=65535;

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
/// store `j` writes `DI - (160 - j) * 80` and the stores end with `ret`, so a run of `k`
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
        ".set mr_run_offset, 65536 - {rows} * {row_bytes}",
        ".rept {rows}",
        "mov byte ptr gs:[di + mr_run_offset], al",
        ".set mr_run_offset, mr_run_offset + {row_bytes}",
        ".endr",
        "mr_run_stores_end:",
        "ret",
        ".if (mr_run_stores_end - 2b) - {stores_bytes}",
        ".error \"a run's store is not {store_bytes} bytes\"",
        ".endif",
        store_bytes = const RUN_STORE_BYTES,
        rows = const RUN_ROWS,
        stores_bytes = const RUN_STORE_BYTES * RUN_ROWS,
        row_bytes = const ROW_BYTES,
        return_bytes = const RETURN_ADDRESS_BYTES,
    );
}
