//! Build script: hands the linker script to the linker, for the DOS target only.
//!
//! The DOS program is linked twice (see `src/dos/segments.rs`): the main image with
//! `linker.ld`, its data placed after the cold image's data window, whose size `tools exe`
//! passes in `MAGICRAY_COLD_WINDOW` (bytes, a multiple of 16); and the cold image (the `cold`
//! feature) with `src/dos/cold.ld`, and so is the menus image (the `menus` feature), whose
//! data window overlaps the cold one's and is swapped in for each call
//! (`src/dos/segments.rs`).
fn main() {
    let target_os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    let dir = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    if target_os == "none" {
        if std::env::var_os("CARGO_FEATURE_COLD").is_some() {
            println!("cargo:rustc-link-arg-bins=-T{dir}/src/dos/cold.ld");
        } else {
            let window = std::env::var("MAGICRAY_COLD_WINDOW").unwrap_or_else(|_| "0".into());
            println!("cargo:rustc-link-arg-bins=-T{dir}/linker.ld");
            println!("cargo:rustc-link-arg-bins=--defsym=__cold_window={window}");
        }
        println!("cargo:rustc-link-arg-bins=--gc-sections");
        // Code and data both start at offset 0, in different segments (see linker.ld).
        println!("cargo:rustc-link-arg-bins=--no-check-sections");
    }
    println!("cargo:rerun-if-changed=linker.ld");
    println!("cargo:rerun-if-changed=src/dos/cold.ld");
    println!("cargo:rerun-if-env-changed=MAGICRAY_COLD_WINDOW");
}
