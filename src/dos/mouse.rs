//! The mouse, through the driver's INT 33h: found or not at the start of play, its
//! horizontal motion and its buttons read once a frame, and the driver reset again on the
//! way out ([`release`], from [`super::exit::restore`]).
//!
//! Why a driver call a frame rather than a handler: the play loop needs only what moved
//! since the last frame (function 0Bh's mickey counter, which the driver keeps) and which
//! buttons are down (function 3), and the game works without a mouse: with no driver (the
//! vector is null) or a driver that says none is there, every read is zero. The menus
//! image reads both motion counters and the presses counted (function 5) for its pointer,
//! when the main image says a mouse is there.

use core::arch::asm;
use core::sync::atomic::{AtomicBool, Ordering};

use super::int21;

/// Whether a mouse was found (and its driver reset) by [`detect`].
static PRESENT: AtomicBool = AtomicBool::new(false);

/// The left button's bit in function 3's BX.
pub const LEFT_BUTTON: u16 = 1;
/// The right button's bit.
pub const RIGHT_BUTTON: u16 = 2;

/// Resets the driver (function 0) if there is one, and says whether a mouse is there.
pub fn detect() -> bool {
    if int21::vector(0x33) == (0, 0) {
        return false;
    }
    let status: u16;
    // SAFETY: INT 33h function 0 resets the driver and returns AX (FFFFh: a mouse) and BX
    // (its buttons); it reads no memory of the program.
    unsafe { asm!("int 0x33", inout("ax") 0u16 => status, out("bx") _) };
    let present = status == 0xFFFF;
    PRESENT.store(present, Ordering::Relaxed);
    if present {
        // Clears the motion counted before play.
        let _ = motion();
    }
    present
}

/// Horizontal mickeys since the last call (function 0Bh): positive to the right; zero
/// without a mouse.
pub fn motion() -> i16 {
    if !PRESENT.load(Ordering::Relaxed) {
        return 0;
    }
    let across: u16;
    // SAFETY: INT 33h function 0Bh returns the motion counters in CX and DX and resets
    // them; it reads no memory of the program.
    unsafe {
        asm!("int 0x33", inout("ax") 0x000Bu16 => _, out("cx") across, out("dx") _);
    }
    across as i16
}

/// The buttons held (function 3): [`LEFT_BUTTON`], [`RIGHT_BUTTON`]; zero without a mouse.
pub fn buttons() -> u16 {
    if !PRESENT.load(Ordering::Relaxed) {
        return 0;
    }
    let held: u16;
    // SAFETY: INT 33h function 3 returns the buttons in BX and the pointer in CX and DX;
    // it reads no memory of the program.
    unsafe {
        asm!(
            "int 0x33",
            inout("ax") 0x0003u16 => _,
            out("bx") held,
            out("cx") _,
            out("dx") _,
        );
    }
    held
}

/// Both motion counters since the last read (function 0Bh), across and down, for the menus'
/// pointer: the menus image's call, made only when the main image found a mouse (this
/// image's copy of [`detect`]'s flag is never set).
#[cfg(feature = "menus")]
pub fn pointer_motion() -> (i16, i16) {
    let (across, down): (u16, u16);
    // SAFETY: as in `motion`.
    unsafe {
        asm!("int 0x33", inout("ax") 0x000Bu16 => _, out("cx") across, out("dx") down);
    }
    (across as i16, down as i16)
}

/// How many times `button` (0 the left, 1 the right) went down since the last call for it
/// (function 5, which resets that count): a click between two frames is not missed. The
/// menus image's call, as [`pointer_motion`].
#[cfg(feature = "menus")]
pub fn presses(button: u16) -> u16 {
    let count: u16;
    // SAFETY: INT 33h function 5 returns the button state in AX, the count of presses in BX
    // and the last press's place in CX and DX; it reads no memory of the program.
    unsafe {
        asm!(
            "int 0x33",
            inout("ax") 0x0005u16 => _,
            inout("bx") button => count,
            out("cx") _,
            out("dx") _,
        );
    }
    count
}

/// Resets the driver again, as the program found it, if [`detect`] found a mouse.
pub fn release() {
    if PRESENT.swap(false, Ordering::Relaxed) {
        // SAFETY: as in `detect`: function 0 resets the driver.
        unsafe { asm!("int 0x33", inout("ax") 0u16 => _, out("bx") _) };
    }
}
