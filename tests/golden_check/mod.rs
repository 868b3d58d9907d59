//! Golden frames, shared by the tests that keep them: a frame's hash must be the one written
//! in the test, and the PNG kept in `tests/golden/` must show exactly that frame, so a reviewer
//! can look at what the hash stands for.
//!
//! With `MAGIC_RAYS_BLESS=1` the check writes the PNG instead and prints the line to paste
//! into the test's table. A frame that differs is written to the target's temporary folder.

use std::path::{Path, PathBuf};

use magic_rays::mock_vga::MockVga;
use magic_rays_tools::preview;

/// Whether this run re-blesses the golden frames.
pub fn blessing() -> bool {
    std::env::var("MAGIC_RAYS_BLESS").is_ok_and(|value| value == "1")
}

fn golden_png(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("golden")
        .join(format!("{name}.png"))
}

/// Checks `frame` against the hash `golden` holds for `name` and against its kept PNG; when
/// blessing, writes the PNG and prints the table line instead. An error says what differed.
pub fn check(name: &str, frame: &MockVga, golden: &[(&str, u32)]) -> Result<(), String> {
    let hash = frame.hash();
    let png = golden_png(name);
    if blessing() {
        preview::write_png(frame, &png, 1).expect("the golden PNG is written");
        println!("    (\"{name}\", 0x{hash:08x}),");
        return Ok(());
    }
    let expected = golden.iter().find(|(n, _)| *n == name).map(|&(_, h)| h);
    if expected != Some(hash) {
        let actual = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("{name}.png"));
        preview::write_png(frame, &actual, 1).expect("the actual frame is written");
        return Err(format!(
            "{name}: hash 0x{hash:08x}, expected {expected:08x?}; the frame is in {}",
            actual.display()
        ));
    }
    let (width, height, kept) = preview::read_png_rgb(&png).expect("the golden PNG is kept");
    if (width, height) != (320, 200) || kept != preview::frame_rgb(frame, 1) {
        return Err(format!("{} shows another frame", png.display()));
    }
    Ok(())
}
