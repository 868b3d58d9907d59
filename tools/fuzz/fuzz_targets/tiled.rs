//! Fuzz target: the Tiled JSON map reader, on arbitrary bytes (as UTF-8, bad bytes replaced).
//!
//! Both start rules are tried; a refusal must name the file, an accepted level must keep
//! every limit. The checks are `magic_rays_tools::input_checks`.
#![no_main]

use libfuzzer_sys::fuzz_target;
use magic_rays_tools::input_checks::Reader;

fuzz_target!(|bytes: &[u8]| {
    let _ = Reader::Tiled.check(bytes);
});
