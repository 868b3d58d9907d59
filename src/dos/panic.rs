//! The panic handler: back to text mode, the message and where it came from, exit code 3.
//!
//! It prints without `core::fmt`: a message with no arguments (`panic!("text")`) is printed
//! as it is, and one with arguments (a bounds check, an `unwrap`) as "see the location", so
//! that the formatting machinery, several kilobytes of code, never enters the code segment.
//! The location (file, line, column) is always printed.

use core::panic::PanicInfo;
use core::sync::atomic::{AtomicBool, Ordering};

use magic_rays::hud;

use super::exit::{self, ExitCode};
use super::int21;
use super::text::{Console, TextBuffer};

static PANICKING: AtomicBool = AtomicBool::new(false);

#[panic_handler]
fn panic(info: &PanicInfo) -> ! {
    if PANICKING.load(Ordering::Relaxed) {
        // A panic while reporting a panic: leave without printing anything more.
        int21::terminate(ExitCode::Panic as u8);
    }
    PANICKING.store(true, Ordering::Relaxed);
    exit::restore();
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
    Console::print(text.as_bytes());
    exit::exit(ExitCode::Panic)
}
