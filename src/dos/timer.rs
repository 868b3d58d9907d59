//! The timer: an INT 8 handler that counts the game's tics of 1/70 s, steps the AdLib music
//! and keeps the BIOS clock right.
//!
//! Movement is measured in tics of 1/70 s, whatever the frame rate. Each image has its own
//! copy of this module (see [`super::segments`]) and its own handler:
//! - the main image, which plays, runs the PIT at 700 Hz (Wolfenstein 3D's music rate,
//!   [`MUSIC_PIT_DIVISOR`]). Its handler is a few lines of assembly around a Rust function,
//!   [`timer_interrupt`]: they save every register (FS, which far reads load, included),
//!   load the program's DS and ES, switch to a stack of the handler's own and clear the
//!   direction flag, as Rust code needs. The function counts the interrupt on the core's
//!   [`TimerClock`] (a tic every ten, exactly) and steps the [`MusicPlayer`] (nothing when
//!   no song plays), whose writes go to the AdLib's ports ([`super::adlib`]; which song
//!   plays is [`super::music`]'s);
//! - the cold image (`/bench` and the modes that do not play) keeps 70 Hz and a handler of
//!   assembly alone, which adds the divisor to a 16-bit accumulator.
//!
//! Both chain to the BIOS's handler (which counts the time of day and sends the end of
//! interrupt itself) each time 65536 PIT counts have passed, one BIOS tick of 18.2 Hz, and
//! otherwise send the end of interrupt. On exit the PIT gets its BIOS rate back.

use core::arch::{asm, global_asm};
use core::sync::atomic::{AtomicBool, AtomicU16, AtomicU32, Ordering};

#[cfg(feature = "cold")]
use magic_rays::game::TICS_PER_SECOND;
#[cfg(feature = "cold")]
use magic_rays::hardware::pit_divisor;
#[cfg(not(feature = "cold"))]
use magic_rays::hardware::{MUSIC_PIT_DIVISOR, TimerClock};
#[cfg(not(feature = "cold"))]
use magic_rays::music::MusicPlayer;
use magic_rays::screen::FrameStage;

#[cfg(not(feature = "cold"))]
use super::adlib::Adlib;
#[cfg(not(feature = "cold"))]
use super::far::FarSpan;
use super::int21;
use super::port::Port;

/// The timer's interrupt vector (IRQ 0).
const TIMER_VECTOR: u8 = 0x08;
/// PIT mode/command register.
const PIT_COMMAND: Port<u8> = Port::new(0x43);
/// PIT channel 0 data.
const PIT_CHANNEL_0: Port<u8> = Port::new(0x40);
/// Channel 0, low byte then high byte, mode 2 (rate generator), binary: the count runs down
/// from the divisor to 1 once a period, so reading it tells where in an interrupt's period
/// the time is ([`pit_time`]). The interrupt comes at the same rate as in the BIOS's mode 3.
const CHANNEL_0_RATE_GENERATOR: u8 = 0x34;
/// Channel 0's count latched, for reading it.
const CHANNEL_0_LATCH: u8 = 0x00;

/// The PIT divisor this image's handler runs at: PIT counts between two interrupts.
#[cfg(not(feature = "cold"))]
pub const INTERRUPT_DIVISOR: u16 = MUSIC_PIT_DIVISOR;
/// The PIT divisor this image's handler runs at: PIT counts between two interrupts.
#[cfg(feature = "cold")]
pub const INTERRUPT_DIVISOR: u16 = pit_divisor(TICS_PER_SECOND);

/// Tics since the handler was installed.
#[unsafe(no_mangle)]
static TIMER_TICS: AtomicU32 = AtomicU32::new(0);
/// Interrupts since the handler was installed (the tics, in the cold image).
#[cfg(not(feature = "cold"))]
static TIMER_INTERRUPTS: AtomicU32 = AtomicU32::new(0);
/// PIT counts since the last BIOS tick, modulo 65536.
#[cfg(feature = "cold")]
#[unsafe(no_mangle)]
static TIMER_BIOS_ACCUMULATOR: AtomicU16 = AtomicU16::new(0);
/// The old handler, as the program read it (segment, offset), to put back on exit.
static OLD_SEGMENT: AtomicU16 = AtomicU16::new(0);
static OLD_OFFSET: AtomicU16 = AtomicU16::new(0);

static HOOKED: AtomicBool = AtomicBool::new(false);

// The cold image's handler: 70 Hz, assembly only.
#[cfg(feature = "cold")]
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
    divisor = const INTERRUPT_DIVISOR,
    options(att_syntax),
);

// The main image's handler: 700 Hz, around `timer_interrupt`. The interrupted code's SS:ESP
// is kept in `timer_saved_stack` (ESP, then SS, as `lss` reads them back); the flags that
// `testb` sets survive the pops, which leave them alone.
#[cfg(not(feature = "cold"))]
global_asm!(
    ".section .text.timer_isr, \"ax\"",
    ".globl timer_isr",
    "timer_isr:",
    "pushal",
    "pushw %ds",
    "pushw %es",
    "pushw %fs",
    "pushw %gs",
    "movw %cs:isr_data_segment, %ax",
    "movw %ax, %ds",
    "movw %ax, %es",
    "movl %esp, timer_saved_stack",
    "movw %ss, timer_saved_stack + 4",
    "movw %ax, %ss",
    "movl $timer_stack_top, %esp",
    "cld",
    "calll {interrupt}",
    "lssl timer_saved_stack, %esp",
    "popw %gs",
    "popw %fs",
    "popw %es",
    "testb %al, %al",
    "jnz 2f",
    "movb $0x20, %al",
    "outb %al, $0x20",
    "popw %ds",
    "popal",
    "iret",
    "2:",
    "popw %ds",
    "popal",
    "ljmpw *%cs:timer_chain_vector",
    // The old handler as a far jump's operand (offset, segment), in the code segment because
    // the jump happens after DS has been given back.
    ".globl timer_chain_vector",
    "timer_chain_vector:",
    ".word 0, 0",
    ".section .bss.timer_stack, \"aw\", @nobits",
    ".balign 4",
    "timer_saved_stack:",
    ".skip 8",
    ".skip {stack_bytes}",
    "timer_stack_top:",
    interrupt = sym timer_interrupt,
    stack_bytes = const HANDLER_STACK_BYTES,
    options(att_syntax),
);

/// Bytes of the main image's handler's own stack: [`timer_interrupt`] and the music
/// player's step under it need a few hundred.
#[cfg(not(feature = "cold"))]
const HANDLER_STACK_BYTES: usize = 768;

/// What the main image's handler keeps: the clock and the music.
#[cfg(not(feature = "cold"))]
pub struct HandlerState {
    /// The game's tics and the BIOS's ticks.
    clock: TimerClock,
    /// The AdLib music, stepped every interrupt.
    pub music: MusicPlayer<FarSpan>,
}

/// The handler's state, which only the handler and code with interrupts off
/// ([`with_handler_state`]) touch.
#[cfg(not(feature = "cold"))]
struct HandlerCell(core::cell::UnsafeCell<HandlerState>);

// SAFETY: the state is touched only by the timer handler (which runs with interrupts off)
// and by `with_handler_state`, which turns them off: never by two at once.
#[cfg(not(feature = "cold"))]
unsafe impl Sync for HandlerCell {}

#[cfg(not(feature = "cold"))]
static HANDLER_STATE: HandlerCell = HandlerCell(core::cell::UnsafeCell::new(HandlerState {
    clock: TimerClock::new(),
    music: MusicPlayer::new(),
}));

/// One timer interrupt of the main image, called by its handler on the handler's own stack
/// with DS = ES = SS = the program's segment: counts it, steps the music, and says whether
/// the BIOS's handler must have it (a BIOS tick is due).
#[cfg(not(feature = "cold"))]
extern "C" fn timer_interrupt() -> bool {
    // SAFETY: interrupts are off while the handler runs, so nothing else holds the state
    // (see `HandlerCell`).
    let state = unsafe { &mut *HANDLER_STATE.0.get() };
    let tick = state.clock.tick();
    // Only the handler writes the count: a load and a store, no locked instruction.
    let interrupts = TIMER_INTERRUPTS.load(Ordering::Relaxed).wrapping_add(1);
    TIMER_INTERRUPTS.store(interrupts, Ordering::Release);
    TIMER_TICS.store(state.clock.tics(), Ordering::Release);
    state.music.step(&mut Adlib);
    tick.bios_tick
}

/// Runs `work` on the handler's state with interrupts off, so that the handler cannot step
/// the music halfway through (the interrupt flag is put back as it was).
#[cfg(not(feature = "cold"))]
pub fn with_handler_state<R>(work: impl FnOnce(&mut HandlerState) -> R) -> R {
    let flags: u32;
    // SAFETY: the flags are read (pushed and popped again, the stack as it was) and IF
    // cleared, which only holds the interrupts back until the flags are put back below.
    unsafe { asm!("pushfd", "pop {flags:e}", "cli", flags = out(reg) flags) };
    // SAFETY: with interrupts off the handler cannot run, and nothing else takes the state
    // (see `HandlerCell`).
    let result = work(unsafe { &mut *HANDLER_STATE.0.get() });
    // SAFETY: the flags read above, IF as it was, pushed and popped (the stack as it was).
    unsafe { asm!("push {flags:e}", "popfd", flags = in(reg) flags) };
    result
}

/// Stops the music, its notes keyed off (nothing is written when none plays): the AdLib is
/// silent. For every way out ([`super::exit::restore`]).
#[cfg(not(feature = "cold"))]
pub fn stop_music() {
    with_handler_state(|state| state.music.stop(&mut Adlib));
}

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

/// Installs the handler and sets the PIT to its rate (once).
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
    program_pit(INTERRUPT_DIVISOR);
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

/// Interrupts since [`hook`].
fn interrupts() -> u32 {
    #[cfg(not(feature = "cold"))]
    return TIMER_INTERRUPTS.load(Ordering::Acquire);
    #[cfg(feature = "cold")]
    return tics();
}

/// The time since [`hook`] in PIT counts (1/[`PIT_CLOCK_HZ`](magic_rays::hardware::PIT_CLOCK_HZ) s): the interrupts so far and the
/// count run down in this one's period. Wraps after about an hour; take differences with
/// `wrapping_sub`.
pub fn pit_time() -> u32 {
    loop {
        let before = interrupts();
        // SAFETY: the documented sequence to read channel 0: latch its count, then read the
        // low and the high byte of the latched count.
        let count = unsafe {
            PIT_COMMAND.write(CHANNEL_0_LATCH);
            let low = PIT_CHANNEL_0.read();
            let high = PIT_CHANNEL_0.read();
            u16::from_le_bytes([low, high])
        };
        // An interrupt between the two reads makes the count belong to either: read again.
        if interrupts() == before {
            let run_down = u32::from(INTERRUPT_DIVISOR.saturating_sub(count));
            return before
                .wrapping_mul(u32::from(INTERRUPT_DIVISOR))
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
