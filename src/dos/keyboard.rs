//! The keyboard: an INT 9 handler that only reads port 0x60, records the byte, acknowledges.
//!
//! The handler is a few lines of assembly: it must not run Rust code, because it interrupts
//! DOS and the BIOS on their own stacks and data segments. It loads DS with the program's data
//! segment (kept in the code segment by start-up), writes each byte into a ring there, and
//! sends the end-of-interrupt.
//! The play loop drains the ring between frames and decodes it (0xE0 prefixes, releases) in
//! the core, into the table of keys held. The BIOS never sees the keys, so its buffer never
//! fills up and beeps.

use core::arch::global_asm;
use core::sync::atomic::{AtomicBool, AtomicU8, AtomicU16, Ordering};

use super::far::FarBlock;
use super::int21;

/// Bytes the ring holds; a power of two so the index wraps with a mask.
const RING_LEN: usize = 64;
/// The keyboard's interrupt vector (IRQ 1).
const KEYBOARD_VECTOR: u8 = 0x09;

/// Bytes from the keyboard controller, written by the handler at `KEY_RING_HEAD`.
#[unsafe(no_mangle)]
static KEY_RING: [AtomicU8; RING_LEN] = [const { AtomicU8::new(0) }; RING_LEN];
/// The next slot the handler writes.
#[unsafe(no_mangle)]
static KEY_RING_HEAD: AtomicU8 = AtomicU8::new(0);
/// The next slot the play loop reads.
static KEY_RING_TAIL: AtomicU8 = AtomicU8::new(0);

static HOOKED: AtomicBool = AtomicBool::new(false);
static OLD_SEGMENT: AtomicU16 = AtomicU16::new(0);
static OLD_OFFSET: AtomicU16 = AtomicU16::new(0);

// Port 0x60: the keyboard controller's data; port 0x61 bit 7 acknowledges the byte on XT-style
// controllers (AT controllers ignore it); 0x20 to port 0x20 is the PIC's end of interrupt.
global_asm!(
    ".section .text.keyboard_isr, \"ax\"",
    ".globl keyboard_isr",
    "keyboard_isr:",
    "pushw %ds",
    "pushw %ax",
    "pushw %bx",
    "movw %cs:isr_data_segment, %ax",
    "movw %ax, %ds",
    "inb $0x60, %al",
    "movzbw KEY_RING_HEAD, %bx",
    "movb %al, KEY_RING(%bx)",
    "incb %bl",
    "andb ${mask}, %bl",
    "movb %bl, KEY_RING_HEAD",
    "inb $0x61, %al",
    "orb $0x80, %al",
    "outb %al, $0x61",
    "andb $0x7f, %al",
    "outb %al, $0x61",
    "movb $0x20, %al",
    "outb %al, $0x20",
    "popw %bx",
    "popw %ax",
    "popw %ds",
    "iret",
    mask = const RING_LEN - 1,
    options(att_syntax),
);

unsafe extern "C" {
    fn keyboard_isr();
}

/// Installs the handler (once), remembering the old vector.
pub fn hook() {
    if HOOKED.load(Ordering::Relaxed) {
        return;
    }
    let (segment, offset) = int21::vector(KEYBOARD_VECTOR);
    OLD_SEGMENT.store(segment, Ordering::Relaxed);
    OLD_OFFSET.store(offset, Ordering::Relaxed);
    HOOKED.store(true, Ordering::Relaxed);
    // SAFETY: `keyboard_isr` keeps every register it uses, ends with IRET and lives in the
    // code segment; `unhook` (called on every way out) puts the old vector back.
    unsafe {
        int21::set_vector_in_code(KEYBOARD_VECTOR, keyboard_isr as *const () as usize as u16)
    };
}

/// Puts the old handler back, if the program installed its own.
pub fn unhook() {
    if HOOKED.load(Ordering::Relaxed) {
        // SAFETY: the vector read by `hook` is put back.
        unsafe {
            int21::set_vector_far(
                KEYBOARD_VECTOR,
                OLD_SEGMENT.load(Ordering::Relaxed),
                OLD_OFFSET.load(Ordering::Relaxed),
            );
        }
        HOOKED.store(false, Ordering::Relaxed);
        empty_bios_buffer();
    }
}

/// Where the BIOS keeps its keyboard buffer's head and tail (offsets 0x1A and 0x1C of the
/// BIOS data area at segment 0x40): the buffer is empty when they are equal.
const BIOS_DATA_SEGMENT: u16 = 0x40;
const BIOS_KEYS_HEAD: u32 = 0x1A;
const BIOS_KEYS_TAIL: u32 = 0x1C;

/// Empties the BIOS's keyboard buffer, as the game leaves, so that nothing put there while
/// it played reaches the DOS prompt (the BIOS never sees the keys, but DOSBox-X puts one in
/// for Ctrl-Break even so: `tests/dos_breaks.rs`).
fn empty_bios_buffer() {
    // SAFETY: the BIOS data area is always there; setting the buffer's head to its tail is
    // what the BIOS does when it takes the last key, and no interrupt handler but the
    // BIOS's, which was just put back, writes them.
    let data = unsafe { FarBlock::new(BIOS_DATA_SEGMENT, 256) };
    let mut tail = [0u8; 2];
    if data.copy_out(BIOS_KEYS_TAIL, &mut tail).is_ok() {
        let _ = data.copy_in(BIOS_KEYS_HEAD, &tail);
    }
}

/// The next byte the keyboard sent, if any is waiting.
pub fn next_byte() -> Option<u8> {
    let tail = KEY_RING_TAIL.load(Ordering::Relaxed);
    if tail == KEY_RING_HEAD.load(Ordering::Acquire) {
        return None;
    }
    let byte = KEY_RING[usize::from(tail)].load(Ordering::Relaxed);
    KEY_RING_TAIL.store((tail + 1) & (RING_LEN as u8 - 1), Ordering::Relaxed);
    Some(byte)
}
