//! Fuzz target: the PNG import, on arbitrary bytes, as a wall texture and as a sprite.
//!
//! A refusal must name the file; an accepted image is 64x64 texels and a wall never gets
//! the transparent index. The checks are `magic_rays_tools::input_checks`.
#![no_main]

use libfuzzer_sys::fuzz_target;
use magic_rays_tools::input_checks::Reader;

fuzz_target!(|bytes: &[u8]| {
    let _ = Reader::Png.check(bytes);
});
