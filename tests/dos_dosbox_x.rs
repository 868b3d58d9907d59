//! The same EXE in a second emulator: DOSBox-X (the npm package `emulators`, run in Node).
//!
//! Needs Node and `npm ci --prefix tests/node`; without them the test fails and says so.

mod common;

use common::{Report, built};
use magic_rays::hash::fnv1a;
use magic_rays_tools::dosbox::scratch_dir;
use magic_rays_tools::dosbox_x::{self, Request};

#[test]
fn selftest_passes_in_dosbox_x_too() {
    let dir = scratch_dir("dosbox-x").unwrap();
    std::fs::write(dir.join("MAGICRAY.EXE"), &built().bytes).unwrap();
    let outcome = dosbox_x::run(&Request::new(&dir, "MAGICRAY.EXE /selftest"))
        .unwrap_or_else(|e| panic!("DOSBox-X run failed: {e}"));
    assert_eq!(outcome.exit_code, 0, "output: {}", outcome.stdout);
    let text = std::fs::read(dir.join("SELFTEST.TXT")).expect("SELFTEST.TXT written");
    let report = Report::parse(&text);
    assert_eq!(report.get("result"), "pass", "{}", report.text);
    assert_eq!(
        report.get("far_checksum"),
        format!("{:08x}", fnv1a(&built().pack))
    );
    assert_eq!(report.get("vga"), "present");
    assert!(!report.scenes.is_empty(), "{}", report.text);
    let _ = std::fs::remove_dir_all(&dir);
}
