//! The timer: the PIT at 70 Hz, counted by an INT 8 handler that keeps the BIOS clock right.
//!
//! Movement is measured in tics of 1/70 s, whatever the frame rate. The handler adds one to a
//! 32-bit tic count, and adds the PIT divisor to a 16-bit accumulator: each time that wraps,
//! 65536 PIT counts have passed, which is one BIOS tick of 18.2 Hz, and the handler chains to
//! the old handler (which counts the time of day and sends the end of interrupt itself).
//! Otherwise it sends the end of interrupt. On exit the PIT gets its BIOS rate back.

use core::arch::{asm, global_asm};
use core::sync::atomic::{AtomicBool, AtomicU16, AtomicU32, Ordering};

use magic_rays::game::TICS_PER_SECOND;
use magic_rays::hardware::pit_divisor;
use magic_rays::screen::FrameStage;

use super::int21;
use super::port::Port;

/// The timer's interrupt vector (IRQ 0).
const TIMER_VECTOR: u8 = 0x08;
/// PIT mode/command register.
const PIT_COMMAND: Port<u8> = Port::new(0x43);
/// PIT channel 0 data.
const PIT_CHANNEL_0: Port<u8> = Port::new(0x40);
/// Channel 0, low byte then high byte, mode 2 (rate generator), binary: the count runs down
/// from the divisor to 1 once a period, so reading it tells where in a tic the time is
/// ([`pit_time`]). The interrupt comes at the same rate as in the BIOS's mode 3.
const CHANNEL_0_RATE_GENERATOR: u8 = 0x34;
/// Channel 0's count latched, for reading it.
const CHANNEL_0_LATCH: u8 = 0x00;

/// The divisor for the game's tic rate: PIT counts in a tic.
pub const TIC_DIVISOR: u16 = pit_divisor(TICS_PER_SECOND);

/// Tics since the handler was installed.
#[unsafe(no_mangle)]
static TIMER_TICS: AtomicU32 = AtomicU32::new(0);
/// PIT counts since the last BIOS tick, modulo 65536.
#[unsafe(no_mangle)]
static TIMER_BIOS_ACCUMULATOR: AtomicU16 = AtomicU16::new(0);
/// The old handler, as the program read it (segment, offset), to put back on exit.
static OLD_SEGMENT: AtomicU16 = AtomicU16::new(0);
static OLD_OFFSET: AtomicU16 = AtomicU16::new(0);

static HOOKED: AtomicBool = AtomicBool::new(false);

global_asm!(
    ".section .text.timer_isr, \"ax\"",
    ".globl timer_isr",
    "timer_isr:",
    "pushw %ds",
    "pushw %ax",
    "movw %cs:isr_data_segment, %ax",
    "movw %ax, %ds",
    "addl $1, TIMER_TICS",
    "addw ${divisor}, TIMER_BIOS_ACCUMULATOR",
    "jc 2f",
    "movb $0x20, %al",
    "outb %al, $0x20",
    "popw %ax",
    "popw %ds",
    "iret",
    "2:",
    "popw %ax",
    "popw %ds",
    "ljmpw *%cs:timer_chain_vector",
    // The old handler as a far jump's operand (offset, segment), in the code segment because
    // the jump happens after DS has been given back.
    ".globl timer_chain_vector",
    "timer_chain_vector:",
    ".word 0, 0",
    divisor = const TIC_DIVISOR,
    options(att_syntax),
);

unsafe extern "C" {
    fn timer_isr();
}

fn program_pit(divisor: u16) {
    let [low, high] = divisor.to_le_bytes();
    // SAFETY: the documented sequence to load channel 0: command, low byte, high byte.
    unsafe {
        PIT_COMMAND.write(CHANNEL_0_RATE_GENERATOR);
        PIT_CHANNEL_0.write(low);
        PIT_CHANNEL_0.write(high);
    }
}

/// Installs the handler and sets the PIT to 70 Hz (once).
pub fn hook() {
    if HOOKED.load(Ordering::Relaxed) {
        return;
    }
    let (segment, offset) = int21::vector(TIMER_VECTOR);
    OLD_SEGMENT.store(segment, Ordering::Relaxed);
    OLD_OFFSET.store(offset, Ordering::Relaxed);
    // SAFETY: the two words at `timer_chain_vector` in the code segment belong to the handler,
    // which is not installed yet, so nothing reads them while they are written.
    unsafe {
        asm!(
            "mov word ptr cs:[timer_chain_vector], {offset:x}",
            "mov word ptr cs:[timer_chain_vector + 2], {segment:x}",
            offset = in(reg) offset,
            segment = in(reg) segment,
            options(nostack, preserves_flags),
        );
    }
    HOOKED.store(true, Ordering::Relaxed);
    // SAFETY: `timer_isr` keeps every register, ends with IRET or chains to the old handler
    // (which ends with IRET), and lives in the code segment; `unhook` restores the vector.
    unsafe { int21::set_vector_in_code(TIMER_VECTOR, timer_isr as *const () as usize as u16) };
    program_pit(TIC_DIVISOR);
}

/// Gives the PIT its BIOS rate back and puts the old handler back.
pub fn unhook() {
    if HOOKED.load(Ordering::Relaxed) {
        program_pit(0);
        // SAFETY: the vector read by `hook` is put back.
        unsafe {
            int21::set_vector_far(
                TIMER_VECTOR,
                OLD_SEGMENT.load(Ordering::Relaxed),
                OLD_OFFSET.load(Ordering::Relaxed),
            );
        }
        HOOKED.store(false, Ordering::Relaxed);
    }
}

/// Tics of 1/70 s since [`hook`]; wraps after about 2 years.
pub fn tics() -> u32 {
    TIMER_TICS.load(Ordering::Acquire)
}

/// The time since [`hook`] in PIT counts (1/[`PIT_CLOCK_HZ`](magic_rays::hardware::PIT_CLOCK_HZ) s): the tics so far and the count
/// run down in this one. Wraps after about an hour; take differences with `wrapping_sub`.
pub fn pit_time() -> u32 {
    loop {
        let before = tics();
        // SAFETY: the documented sequence to read channel 0: latch its count, then read the
        // low and the high byte of the latched count.
        let count = unsafe {
            PIT_COMMAND.write(CHANNEL_0_LATCH);
            let low = PIT_CHANNEL_0.read();
            let high = PIT_CHANNEL_0.read();
            u16::from_le_bytes([low, high])
        };
        // A tic that ended between the two reads makes the count belong to either: read
        // again.
        if tics() == before {
            let run_down = u32::from(TIC_DIVISOR.saturating_sub(count));
            return before
                .wrapping_mul(u32::from(TIC_DIVISOR))
                .wrapping_add(run_down);
        }
    }
}

/// The time each stage of the frames took ([`FrameStage`]), in PIT counts, for the
/// timedemo: each mark gives the time since the one before to its stage.
pub struct StageClock {
    last: u32,
    counts: [u32; FrameStage::COUNT],
}

impl StageClock {
    /// A clock that starts now, every stage at zero.
    pub fn start() -> Self {
        Self {
            last: pit_time(),
            counts: [0; FrameStage::COUNT],
        }
    }

    /// Gives the time since the last mark to `stage`. (Out of line: the frame's stages call
    /// it from several places, and only a timed run does.)
    #[inline(never)]
    pub fn mark(&mut self, stage: FrameStage) {
        let now = pit_time();
        let took = now.wrapping_sub(self.last);
        // A count read in the instant between its reload and the tic's interrupt reads a tic
        // early; such a mark is dropped rather than counted as most of an hour.
        if took < u32::MAX / 2 {
            self.counts[stage as usize] += took;
        }
        self.last = now;
    }

    /// Leaves the time since the last mark out of every stage (a report written between
    /// frames is not a frame's work).
    pub fn skip(&mut self) {
        self.last = pit_time();
    }

    /// The counts of each stage so far, in [`FrameStage::ALL`] order.
    pub const fn counts(&self) -> &[u32; FrameStage::COUNT] {
        &self.counts
    }

    /// The counts of every stage together.
    pub fn total(&self) -> u32 {
        self.counts.iter().sum()
    }
}
