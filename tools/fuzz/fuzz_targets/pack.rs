//! Fuzz target: the pack loader the game uses, on arbitrary bytes.
//!
//! Each input is opened as it is (magic, version, lengths, section table, checksum) and then
//! once more with its length and checksum fields rewritten to match, so that mutations of
//! the contents reach every decoder (levels, things, walls, sprites, bench, palette,
//! shade table, HUD) instead
//! of stopping at the checksum. The checks are `magic_rays_tools::input_checks`.
#![no_main]

use libfuzzer_sys::fuzz_target;
use magic_rays_tools::input_checks::Reader;

fuzz_target!(|bytes: &[u8]| {
    let _ = Reader::Pack.check(bytes);
});
