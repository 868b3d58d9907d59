//! Every way out of the program: put back what was changed, then return to DOS.
//!
//! Normal exit, Esc, a refused pack and a panic all end in [`exit`], so the video mode (and
//! whatever else gets hooked) is restored on each of them, and DOS gets a meaningful code.
//! The Ctrl-C, Ctrl-Break and critical-error handlers ([`breaks`]) stay until that very
//! end, so that the report files written after [`restore`] still meet them.

use core::sync::atomic::{AtomicU8, Ordering};

use magic_rays::pack::PackError;

#[cfg(not(feature = "cold"))]
use super::text::Console;
use super::{bios, breaks, int21, keyboard, mouse, sound, timer};

/// Exit codes, as a batch file sees them in ERRORLEVEL.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum ExitCode {
    /// Everything went well.
    Ok = 0,
    /// A bad command line: the usage was printed.
    Usage = 1,
    /// No VGA: the game cannot show anything.
    NoVga = 2,
    /// A panic: the message and source location were printed.
    Panic = 3,
    /// The packed data failed its checks.
    BadPack = 4,
    /// The self-test ran and a check failed.
    #[cfg_attr(
        not(feature = "cold"),
        expect(dead_code, reason = "the self-test runs in the cold image")
    )]
    SelfTestFailed = 5,
    /// DOS could not give the memory the program needs.
    NoMemory = 6,
    /// DOS is older than 3.0.
    OldDos = 7,
    /// A file could not be written.
    WriteFailed = 8,
    /// The program file is damaged or cut short (checked by start-up).
    Damaged = 9,
}

/// No mode saved: the program has not left the mode it started in.
const MODE_UNCHANGED: u8 = 0xFF;
static SAVED_VIDEO_MODE: AtomicU8 = AtomicU8::new(MODE_UNCHANGED);

/// Switches to mode 13h, remembering the mode to go back to.
pub fn enter_mode_13h() {
    if SAVED_VIDEO_MODE.load(Ordering::Relaxed) == MODE_UNCHANGED {
        SAVED_VIDEO_MODE.store(bios::mode(), Ordering::Relaxed);
    }
    bios::set_mode(bios::MODE_13H);
}

/// Puts back everything the program changed. Safe to call more than once.
pub fn restore() {
    sound::silence();
    #[cfg(not(feature = "cold"))]
    super::blaster::release();
    timer::unhook();
    #[cfg(not(feature = "cold"))]
    timer::stop_music();
    keyboard::unhook();
    mouse::release();
    let saved = SAVED_VIDEO_MODE.load(Ordering::Relaxed);
    if saved != MODE_UNCHANGED {
        bios::set_mode(saved);
        SAVED_VIDEO_MODE.store(MODE_UNCHANGED, Ordering::Relaxed);
    }
}

/// Restores everything, deletes the temporary file of any write not finished, puts the
/// break handlers back last, and ends the program with `code`.
pub fn exit(code: ExitCode) -> ! {
    restore();
    int21::abandon_pending();
    breaks::unhook();
    int21::terminate(code as u8)
}

/// Prints `message` and exits with `code`.
pub fn fail(code: ExitCode, message: &str) -> ! {
    for part in [b"MAGICRAY: ".as_slice(), message.as_bytes(), b"\r\n"] {
        let _ = int21::write(1, part);
    }
    exit(code)
}

/// Exits with a message unless a VGA is present.
pub fn require_vga() {
    if !bios::has_vga() {
        fail(ExitCode::NoVga, "a VGA is needed");
    }
}

/// Exits with a message for a pack that failed its checks.
pub fn pack_failure(error: PackError) -> ! {
    fail(ExitCode::BadPack, error.message())
}

/// Puts everything back, prints a panic's `text` and ends the program with code 3 (the
/// panic handler's way out, and the main image's for a panic of the cold segment).
#[cfg(not(feature = "cold"))]
pub fn report_panic(text: &[u8]) -> ! {
    restore();
    Console::print(text);
    exit(ExitCode::Panic)
}
