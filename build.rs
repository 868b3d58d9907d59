//! Build script: hands the linker script to the linker, for the DOS target only.
fn main() {
    let target_os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    if target_os == "none" {
        let dir = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
        println!("cargo:rustc-link-arg-bins=-T{dir}/linker.ld");
        println!("cargo:rustc-link-arg-bins=--gc-sections");
        // Code and data both start at offset 0, in different segments (see linker.ld).
        println!("cargo:rustc-link-arg-bins=--no-check-sections");
    }
    println!("cargo:rerun-if-changed=linker.ld");
}
