//! The DOS platform: everything that touches hardware, BIOS or DOS.
//!
//! The core (`magic_rays`) is platform-free; this module turns it into a real-mode program.
//! It is the only place with `unsafe` code, and each block says why it is sound. The rules
//! every function here keeps (see README, "Memory map"):
//! - DS = ES = SS = the near segment whenever Rust code runs; an `asm!` block that needs
//!   another ES or DS saves and restores it before it ends.
//! - FS and GS are never used by compiled code: FS reaches far data (the pack, the PSP),
//!   GS the frame buffers.
//! - Everything hooked (video mode, interrupt vectors, the PIT) is put back on every way out
//!   through [`exit`], which the panic handler uses too.

pub mod app;
pub mod bench;
pub mod bios;
pub mod exit;
pub mod far;
pub mod int21;
pub mod keyboard;
pub mod panic;
pub mod planar;
pub mod play;
pub mod port;
pub mod scalers;
pub mod selftest;
pub mod shot;
pub mod sound;
pub mod stack;
pub mod start;
pub mod text;
pub mod textures;
pub mod timer;
pub mod vga;
