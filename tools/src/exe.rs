//! `tools exe` and `tools play`: build MAGICRAY.EXE and start it in DOSBox.
//!
//! The build has three steps:
//! 1. compile the DOS program for `i386-dos.json` with `-Zbuild-std` (core and
//!    compiler_builtins built from the nightly's `rust-src`, which is added when missing);
//! 2. build the pack from `tools/assets/` ([`crate::packer::default_pack_bytes`]);
//! 3. take the code segment (.text) and the data segment (.rodata, .data) out of the linked
//!    ELF file, and wrap far data and both segments in an MZ header ([`crate::mz`]), checking
//!    that each segment fits in 64 KiB.

use std::fmt;
use std::path::{Path, PathBuf};
use std::process::Command;

use object::{Object, ObjectSection, ObjectSymbol, SectionKind};

use crate::{mz, packer};

/// The near segment's limit; the stack top must stay below it.
const NEAR_LIMIT: u32 = 0x10000;

/// The repository's root directory (the workspace).
pub fn project_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tools/ has a parent")
        .to_path_buf()
}

/// Where the finished game is written.
pub fn exe_path() -> PathBuf {
    project_root().join("target/dos/MAGICRAY.EXE")
}

/// The sizes of the parts of the .EXE, in bytes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SizeReport {
    /// The code segment: all the code.
    pub code: u32,
    /// Read-only and initialised data, at the start of the data segment.
    pub data: u32,
    /// Zeroed data.
    pub bss: u32,
    /// Stack.
    pub stack: u32,
    /// The whole data segment: data, bss and stack.
    pub data_total: u32,
    /// The far data (the pack).
    pub far: u32,
    /// The whole file.
    pub file: u32,
}

/// "N free" or "N too many" for a segment of `used` bytes.
fn room(used: u32) -> String {
    match NEAR_LIMIT.checked_sub(used) {
        Some(free) => format!("{free} free"),
        None => format!("{} too many", used - NEAR_LIMIT),
    }
}

impl SizeReport {
    /// Whether both near segments fit their 64 KiB (the stack top must leave SP room below
    /// 0x10000).
    pub const fn fits(&self) -> bool {
        self.code <= NEAR_LIMIT && self.data_total <= NEAR_LIMIT - 16
    }
}

impl fmt::Display for SizeReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "code segment: code {} of {NEAR_LIMIT} bytes ({})",
            self.code,
            room(self.code)
        )?;
        writeln!(
            f,
            "data segment: data {} + bss {} + stack {} = {} of {NEAR_LIMIT} bytes ({})",
            self.data,
            self.bss,
            self.stack,
            self.data_total,
            room(self.data_total)
        )?;
        write!(f, "far data: {} bytes; file: {} bytes", self.far, self.file)
    }
}

/// A built executable.
#[derive(Clone, Debug)]
pub struct BuiltExe {
    /// The .EXE's bytes.
    pub bytes: Vec<u8>,
    /// The pack inside it.
    pub pack: Vec<u8>,
    /// Its sizes.
    pub sizes: SizeReport,
    /// Offset in the file of the first byte of code (`_start`) and of the end of the code.
    pub code_range: (usize, usize),
}

/// Makes sure the nightly's `rust-src` is installed, adding it when it is missing.
pub fn ensure_rust_src() -> Result<(), String> {
    let root = project_root();
    let sysroot = Command::new("rustc")
        .args(["--print", "sysroot"])
        .current_dir(&root)
        .output()
        .map_err(|e| format!("cannot run rustc: {e}"))?;
    let sysroot = PathBuf::from(String::from_utf8_lossy(&sysroot.stdout).trim());
    let library = sysroot.join("lib/rustlib/src/rust/library/core");
    if library.exists() {
        return Ok(());
    }
    eprintln!("tools exe: the nightly's rust-src is missing; adding it with rustup");
    let added = Command::new("rustup")
        .args(["component", "add", "rust-src"])
        .current_dir(&root)
        .status()
        .is_ok_and(|status| status.success());
    if added && library.exists() {
        return Ok(());
    }
    let copy = root.join("../shared/toolchain/rust-src-nightly-2026-05-19.tar.xz");
    if copy.exists() {
        eprintln!(
            "tools exe: rustup could not add it; unpacking {}",
            copy.display()
        );
        let unpacked = Command::new("tar")
            .arg("-C")
            .arg(sysroot.join("lib/rustlib"))
            .arg("-xJf")
            .arg(&copy)
            .status()
            .is_ok_and(|status| status.success());
        if unpacked && library.exists() {
            return Ok(());
        }
    }
    Err(format!(
        "the nightly's rust-src component is missing and could not be added: run \
         `rustup component add rust-src --toolchain nightly` (or unpack a copy into {})",
        sysroot.join("lib/rustlib").display()
    ))
}

/// Compiles the DOS program and returns the path of the linked ELF file.
pub fn compile_dos_program() -> Result<PathBuf, String> {
    ensure_rust_src()?;
    let root = project_root();
    let target_dir = root.join("target/dos-build");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(&root)
        .env_remove("CARGO_ENCODED_RUSTFLAGS")
        // `Debug` formatting compiled to nothing, in `core` too: nothing in the DOS program
        // prints with it (the panic handler prints a message's text and its location without
        // `core::fmt`), and the code it left behind for the panics' formatted messages took
        // 1.5 KB of the 64 KiB code segment.
        .env("RUSTFLAGS", "-Zfmt-debug=none")
        .env_remove("CARGO_BUILD_TARGET")
        .env_remove("CARGO_TARGET_DIR")
        .args([
            "build",
            "--quiet",
            "--profile",
            "dos",
            "--bin",
            "magicray",
            "--target",
            "i386-dos.json",
            "-Zbuild-std=core,compiler_builtins",
            // `optimize_for_size`: `core`'s smaller variants (integer formatting for the
            // panics' messages, sorting), 1.3 KB of the code segment; the hot path uses none.
            "-Zbuild-std-features=compiler-builtins-mem,optimize_for_size",
            "-Zjson-target-spec",
            "--target-dir",
        ])
        .arg(&target_dir)
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err("the DOS program did not compile (see the errors above)".into());
    }
    Ok(target_dir.join("i386-dos/dos/magicray"))
}

/// Links the compiled program and the pack into an MZ executable.
pub fn link(elf: &[u8], pack: &[u8]) -> Result<BuiltExe, String> {
    let file = object::File::parse(elf).map_err(|e| format!("cannot read the ELF file: {e}"))?;
    let symbol = |name: &str| -> Result<u32, String> {
        file.symbols()
            .find(|s| s.name() == Ok(name))
            .map(|s| s.address() as u32)
            .ok_or_else(|| format!("the linked program lacks the symbol {name} (linker.ld)"))
    };
    let entry = symbol("_start")?;
    let text_end = symbol("__text_end")?;
    let image_end = symbol("__image_end")?;
    let stack_bottom = symbol("__stack_bottom")?;
    let stack_top = symbol("__stack_top")?;
    let sizes_without_far = SizeReport {
        code: text_end,
        data: image_end,
        bss: symbol("__bss_end")? - symbol("__bss_start")?,
        stack: stack_top - stack_bottom,
        data_total: stack_top,
        far: 0,
        file: 0,
    };
    if !sizes_without_far.fits() {
        return Err(format!(
            "a near segment does not fit in 64 KiB:\n{sizes_without_far}"
        ));
    }
    let mut code = vec![0u8; text_end as usize];
    let mut data = vec![0u8; image_end as usize];
    for section in file.sections() {
        let image = match section.kind() {
            SectionKind::Text => &mut code,
            SectionKind::ReadOnlyData | SectionKind::Data | SectionKind::ReadOnlyString => {
                &mut data
            }
            _ => continue,
        };
        let bytes = section
            .data()
            .map_err(|e| format!("cannot read section {:?}: {e}", section.name()))?;
        let start = section.address() as usize;
        let end = start + bytes.len();
        let Some(target) = image.get_mut(start..end) else {
            return Err(format!(
                "section {} ({start:#x}..{end:#x}) lies outside its segment",
                section.name().unwrap_or("?")
            ));
        };
        target.copy_from_slice(bytes);
    }
    let segments = mz::Segments {
        code: &code,
        data: &data,
        entry: entry as u16,
        stack_top: stack_top as u16,
        data_total: stack_top,
    };
    let bytes = mz::build(pack, &segments);
    let code_start = mz::HEADER_LEN + pack.len().div_ceil(16) * 16;
    Ok(BuiltExe {
        sizes: SizeReport {
            far: pack.len() as u32,
            file: bytes.len() as u32,
            ..sizes_without_far
        },
        bytes,
        pack: pack.to_vec(),
        code_range: (code_start + entry as usize, code_start + text_end as usize),
    })
}

/// Builds the game: compiles, packs, links, and writes `target/dos/MAGICRAY.EXE`.
pub fn build_exe() -> Result<BuiltExe, String> {
    let elf_path = compile_dos_program()?;
    let elf =
        std::fs::read(&elf_path).map_err(|e| format!("cannot read {}: {e}", elf_path.display()))?;
    let pack = packer::default_pack_bytes()?;
    let built = link(&elf, &pack)?;
    let path = exe_path();
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    packer::write_atomically(&path, &built.bytes)?;
    Ok(built)
}

/// `tools exe`: build the game and print the size report.
pub fn cli_exe() -> Result<(), String> {
    let built = build_exe()?;
    println!("{}\nwrote {}", built.sizes, exe_path().display());
    Ok(())
}

/// The arguments of `tools play`.
#[derive(Debug, clap::Args)]
pub struct PlayArgs {
    /// Arguments for MAGICRAY.EXE itself, such as `/bench` or `/play FILE.DEM`
    #[arg(
        value_name = "GAME_ARGS",
        trailing_var_arg = true,
        allow_hyphen_values = true
    )]
    pub game_args: Vec<String>,
}

/// `tools play`: build the game and start it in DOSBox in a window.
pub fn cli_play(args: PlayArgs) -> Result<(), String> {
    let built = build_exe()?;
    println!("{}", built.sizes);
    crate::dosbox::play(&exe_path(), &args.game_args)
}
