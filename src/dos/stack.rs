//! The stack's health: a canary at its bottom and the deepest use seen so far.
//!
//! Start-up fills the whole stack with [`CANARY_BYTE`] before any Rust code runs. Bytes the
//! program has pushed no longer hold it, so the lowest changed byte tells how deep the stack
//! has ever gone, and a changed byte in the bottom [`CANARY_LEN`] means it overflowed into
//! the bss below (the play loop checks every frame and stops with a panic).

use core::ptr;

use super::segments::NearLayout;

/// The byte the stack is filled with at start.
pub const CANARY_BYTE: u8 = 0xA5;
/// Bytes at the bottom of the stack that must never change.
pub const CANARY_LEN: u32 = 16;

fn stack_byte(offset: u32) -> u8 {
    // SAFETY: `offset` lies inside the stack (between the linker's __stack_bottom and
    // __stack_top), which is always mapped near memory; a volatile read of a byte there has
    // no effect, even where the byte belongs to a live frame.
    unsafe { ptr::read_volatile(offset as usize as *const u8) }
}

/// Whether the bottom of the stack still holds the canary.
pub fn canary_intact() -> bool {
    let bottom = NearLayout::current().stack_bottom;
    (bottom..bottom + CANARY_LEN).all(|offset| stack_byte(offset) == CANARY_BYTE)
}

/// The most bytes of stack in use at any time since start.
pub fn deepest_use() -> u32 {
    let layout = NearLayout::current();
    let top = layout.stack_bottom + layout.stack;
    let lowest_used = (layout.stack_bottom..top)
        .find(|&offset| stack_byte(offset) != CANARY_BYTE)
        .unwrap_or(top);
    top - lowest_used
}

/// Stops the program if the stack overflowed.
pub fn check() {
    if !canary_intact() {
        panic!("stack overflow: the canary below the stack was overwritten");
    }
}
