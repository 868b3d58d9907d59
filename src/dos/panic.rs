//! The panic handler: back to text mode, the message and where it came from, exit code 3.
//!
//! It prints without `core::fmt`: a message with no arguments (`panic!("text")`) is printed
//! as it is, and one with arguments (a bounds check, an `unwrap`) as "see the location", so
//! that the formatting machinery, several kilobytes of code, never enters the code segment.
//! The location (file, line, column) is always printed.
//!
//! A panic in the cold image (see [`super::segments`]) puts back what that image hooked and
//! hands its message back through the far call; the main image then ends the program with
//! [`exit::report_panic`], as for a panic of its own.

use core::panic::PanicInfo;
use core::sync::atomic::{AtomicBool, Ordering};

use magic_rays::hud;

#[cfg(not(feature = "cold"))]
use super::exit;
use super::exit::ExitCode;
use super::int21;
use super::text::TextBuffer;

static PANICKING: AtomicBool = AtomicBool::new(false);

#[panic_handler]
fn panic(info: &PanicInfo) -> ! {
    if PANICKING.load(Ordering::Relaxed) {
        // A panic while reporting a panic: leave without printing anything more.
        int21::terminate(ExitCode::Panic as u8);
    }
    PANICKING.store(true, Ordering::Relaxed);
    let mut text = TextBuffer::<256>::new();
    text.push_bytes(b"MAGICRAY panic: ");
    let message = info
        .message()
        .as_str()
        .unwrap_or("(a formatted message: see the location)");
    text.push_bytes(message.as_bytes());
    if let Some(location) = info.location() {
        let mut digits = [0u8; 10];
        text.push_bytes(b"\n  at ");
        text.push_bytes(location.file().as_bytes());
        text.push_bytes(b":");
        text.push_bytes(hud::decimal(location.line(), 1, &mut digits));
        text.push_bytes(b":");
        text.push_bytes(hud::decimal(location.column(), 1, &mut digits));
    }
    text.push_bytes(b"\n");
    #[cfg(feature = "cold")]
    super::cold::return_panicked(text.as_bytes());
    #[cfg(not(feature = "cold"))]
    exit::report_panic(text.as_bytes())
}
