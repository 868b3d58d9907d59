//! The panic handler: back to text mode, the message and where it came from, exit code 3.

use core::fmt::Write;
use core::panic::PanicInfo;
use core::sync::atomic::{AtomicBool, Ordering};

use super::exit::{self, ExitCode};
use super::int21;
use super::text::Console;

static PANICKING: AtomicBool = AtomicBool::new(false);

#[panic_handler]
fn panic(info: &PanicInfo) -> ! {
    if PANICKING.load(Ordering::Relaxed) {
        // A panic while reporting a panic: leave without formatting anything more.
        int21::terminate(ExitCode::Panic as u8);
    }
    PANICKING.store(true, Ordering::Relaxed);
    exit::restore();
    let _ = writeln!(Console, "MAGICRAY panic: {}", info.message());
    if let Some(location) = info.location() {
        let _ = writeln!(
            Console,
            "  at {}:{}:{}",
            location.file(),
            location.line(),
            location.column()
        );
    }
    exit::exit(ExitCode::Panic)
}
