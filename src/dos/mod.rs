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
//!
//! The program is two images of this crate, in two code segments ([`segments`] says why):
//! the main image (start-up, the play loop and its instruments `/play`, `/record`, `/shot`)
//! and the cold image (the `cold` feature: the test and measuring modes, and the set-up
//! work the main image hands it: checking the pack, loading levels); a third image, the
//! menus one (the `menus` feature, which includes `cold`'s modules), serves the menus, the
//! saved games, the options file and the high scores. The modules below that only one
//! image needs are built into that one alone.

#[cfg(not(feature = "cold"))]
pub mod adlib;
#[cfg(not(feature = "cold"))]
pub mod app;
#[cfg(feature = "cold")]
pub mod bench;
pub mod bios;
#[cfg(not(feature = "cold"))]
pub mod blaster;
pub mod breaks;
#[cfg(feature = "cold")]
pub mod cold;
#[cfg(not(feature = "cold"))]
pub mod demo_bytes;
#[cfg(feature = "cold")]
pub mod environment;
pub mod exit;
pub mod far;
pub mod figures;
#[cfg(feature = "cold")]
pub mod file_check;
#[cfg(not(feature = "cold"))]
pub mod instruments;
pub mod int21;
pub mod keyboard;
#[cfg(feature = "menus")]
pub mod menus;
pub mod mouse;
#[cfg(not(feature = "cold"))]
pub mod music;
pub mod panic;
#[cfg(not(feature = "cold"))]
pub mod pause;
pub mod planar;
#[cfg(not(feature = "cold"))]
pub mod play;
pub mod port;
#[cfg(not(feature = "cold"))]
pub mod record;
#[cfg(not(feature = "cold"))]
pub mod replay;
#[cfg(not(feature = "cold"))]
pub mod report;
#[cfg(not(feature = "cold"))]
pub mod run;
pub mod scalers;
pub mod segments;
#[cfg(feature = "cold")]
pub mod selftest;
#[cfg(feature = "cold")]
pub mod shot;
pub mod sound;
#[cfg(feature = "cold")]
pub mod sound_cards;
pub mod stack;
#[cfg(not(feature = "cold"))]
pub mod start;
pub mod text;
pub mod textures;
pub mod timer;
pub mod vga;
