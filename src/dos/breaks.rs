//! Ctrl-C, Ctrl-Break and DOS's critical errors, kept from ending the program behind its back.
//!
//! DOS ends a program on Ctrl-C (INT 23h, which the BIOS's Ctrl-Break handler, INT 1Bh,
//! leads to) without anything being put back, and asks "Abort, Retry, Fail" (INT 24h) over
//! whatever is on screen when a drive is not ready. While the program runs, INT 1Bh and 23h
//! go to a handler that only returns (the play loop never sees Ctrl-C: its own keyboard
//! handler keeps the keys from the BIOS), and INT 24h to one that answers "fail" (AL=3), so
//! that the DOS call fails with an error the caller reports ([`super::exit::ExitCode`]).
//! Each image hooks them for its own run (the main image when it plays, the cold image for
//! its modes), and [`super::exit::exit`] puts them back last, after everything else.

use core::arch::global_asm;
use core::sync::atomic::{AtomicBool, AtomicU32, Ordering};

use super::int21;

/// The vectors hooked: Ctrl-Break, Ctrl-C, critical error.
const VECTORS: [u8; 3] = [0x1B, 0x23, 0x24];

/// The old handlers (segment in the high half, offset in the low), in [`VECTORS`]' order.
static OLD_VECTORS: [AtomicU32; 3] = [const { AtomicU32::new(0) }; 3];
static HOOKED: AtomicBool = AtomicBool::new(false);

global_asm!(
    ".section .text.break_isr, \"ax\"",
    ".globl break_isr",
    "break_isr:",
    "iret",
    // AL=3: fail the DOS call that met the error (DOS 3.0 and later).
    ".globl critical_error_isr",
    "critical_error_isr:",
    "movb $3, %al",
    "iret",
    options(att_syntax),
);

unsafe extern "C" {
    fn break_isr();
    fn critical_error_isr();
}

/// Installs the handlers (once), remembering the old vectors.
pub fn hook() {
    if HOOKED.swap(true, Ordering::Relaxed) {
        return;
    }
    let handlers = [break_isr, break_isr, critical_error_isr];
    for ((&number, old), handler) in VECTORS.iter().zip(&OLD_VECTORS).zip(handlers) {
        let (segment, offset) = int21::vector(number);
        old.store(
            u32::from(segment) << 16 | u32::from(offset),
            Ordering::Relaxed,
        );
        // SAFETY: both handlers keep every register but the AL they answer in (INT 24h's
        // answer), end with IRET and live in this code segment; `unhook` puts the old
        // vectors back on every way out.
        unsafe { int21::set_vector_in_code(number, handler as *const () as usize as u16) };
    }
}

/// Puts the old handlers back, if this image installed its own.
pub fn unhook() {
    if HOOKED.swap(false, Ordering::Relaxed) {
        for (&number, old) in VECTORS.iter().zip(&OLD_VECTORS) {
            let old = old.load(Ordering::Relaxed);
            // SAFETY: the vector read by `hook` is put back.
            unsafe { int21::set_vector_far(number, (old >> 16) as u16, old as u16) };
        }
    }
}
