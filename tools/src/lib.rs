//! Magic Rays tools: everything the host does for the game.
//!
//! Level designers use `pack`, `check` and `render`; the build uses `exe` (compile the DOS
//! program, pack the data, wrap both in an MZ header) and `web` (the game in a web page);
//! the tests use the emulator harnesses (`dosbox`, `dosbox_x`; `emulator` says which run
//! where, `npm` installs the Node packages they need).
#![forbid(unsafe_code)]

pub mod art;
pub mod autopilot;
pub mod bench;
pub mod dosbox;
pub mod dosbox_x;
pub mod effects;
pub mod emulator;
pub mod exe;
pub mod import;
pub mod input_checks;
pub mod keyplan;
pub mod level_checks;
pub mod map_input;
pub mod music;
pub mod mz;
pub mod npm;
pub mod packer;
pub mod palette;
pub mod preview;
pub mod progress;
pub mod scene_hashes;
pub mod soak;
pub mod static_server;
pub mod stored_zip;
pub mod textmap;
pub mod tiled;
pub mod web;
