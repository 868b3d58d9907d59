//! MAGICRAY.EXE: the DOS program.
//!
//! For the DOS target (`i386-dos.json`, `target_os = "none"`) this is a `no_std`, `no_main`
//! real-mode program whose entry point is in `dos::start`; all hardware access and every
//! `unsafe` block of the project live under `src/dos/`. On the host the binary is only a
//! pointer to the real build, so that `cargo build` and `cargo test` work on the workspace.
#![cfg_attr(target_os = "none", no_std)]
#![cfg_attr(target_os = "none", no_main)]
#![deny(clippy::float_arithmetic)]
#![cfg_attr(target_os = "none", feature(optimize_attribute))]
// The cold image (src/dos/segments.rs) is this crate built again for a second code segment:
// what only the main image uses is unused in it. The main image's build keeps the lint.
#![cfg_attr(
    feature = "cold",
    allow(dead_code, reason = "the main image's parts, unused in the cold image")
)]

#[cfg(target_os = "none")]
mod dos;

#[cfg(not(target_os = "none"))]
fn main() {
    eprintln!(
        "magicray is a DOS program: build it with `cargo exe` (target/dos/MAGICRAY.EXE) \
         and start it in DOSBox with `cargo play`."
    );
    std::process::exit(1);
}
