//! `tools exe` and `tools play`: build MAGICRAY.EXE and start it in DOSBox (or, without
//! DOSBox, in the browser).
//!
//! The build has four steps:
//! 1. compile the DOS program's cold image (the `cold` feature, `src/dos/cold.ld`) for
//!    `i386-dos.json` with `-Zbuild-std` (core and compiler_builtins built from the nightly's
//!    `rust-src`, which is added when missing), and read the size of its data window; then
//!    the menus image (the `menus` feature, linked by the same script: its data window
//!    overlaps the cold one's, and the main image swaps it in for each call);
//! 2. compile the main image, its data placed after that window (`MAGICRAY_COLD_WINDOW`);
//! 3. build the pack from `tools/assets/` ([`crate::packer::default_pack_bytes`]);
//! 4. take each image's code segment (.text) and data (.rodata, .data) out of its ELF file,
//!    check that both images agree on the layout of what crosses between them and that every
//!    segment fits in 64 KiB, write where the cold segment lies into the main image's segment
//!    table, and wrap the far data, both code segments and the data segment in an MZ header
//!    behind the load guard, sealed with the file's sum ([`crate::mz`]). `src/dos/segments.rs` says why the program is two images.

use std::fmt;
use std::path::{Path, PathBuf};
use std::process::Command;

use object::{Object, ObjectSection, ObjectSymbol, SectionKind};

use crate::emulator::Emulator;
use crate::{mz, packer, web};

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
    /// The main code segment: start-up, the play loop and everything a frame runs.
    pub code: u32,
    /// The cold code segment: the test and measuring modes, `/record`, `/shot`.
    pub cold_code: u32,
    /// The menus code segment: the menu's frame, saved games, the options, the scores.
    pub menus_code: u32,
    /// The cold image's data window at the start of the data segment (its rodata, data and
    /// bss).
    pub cold_window: u32,
    /// The menus image's data window: at the same offsets as the cold one's, its bytes kept
    /// in a block of their own beside the code and swapped in for each call.
    pub menus_window: u32,
    /// The data segment's offset past the initialised data: the cold window and the main
    /// image's rodata and data.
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
        self.code <= NEAR_LIMIT
            && self.cold_code <= NEAR_LIMIT
            && self.menus_code <= NEAR_LIMIT
            && self.data_total <= NEAR_LIMIT - 16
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
            "cold segment: code {} of {NEAR_LIMIT} bytes ({})",
            self.cold_code,
            room(self.cold_code)
        )?;
        writeln!(
            f,
            "menus segment: code {} of {NEAR_LIMIT} bytes ({})",
            self.menus_code,
            room(self.menus_code)
        )?;
        writeln!(
            f,
            "data segment: cold {} (menus {} swapped in) + data {} + bss {} + stack {} = {} \
             of {NEAR_LIMIT} bytes ({})",
            self.cold_window,
            self.menus_window,
            self.data - self.cold_window,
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
    /// Offsets in the file of each code segment's first byte and of its end: the main
    /// segment, then the cold one, then the menus one.
    pub code_ranges: Vec<(usize, usize)>,
    /// Offsets in the file of the menus image's data block (after the code segments) and
    /// of its end.
    pub menus_data_range: (usize, usize),
    /// The entry point's offset in the main code segment, which the load guard jumps to.
    pub entry: u16,
    /// The end marker's offset in the data segment, which the load guard checks.
    pub end_marker: u16,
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

/// One of the DOS program's three images (see `src/dos/segments.rs`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Image {
    /// The cold image: the `cold` feature, linked by `src/dos/cold.ld`.
    Cold,
    /// The menus image: the `menus` feature, linked by `src/dos/cold.ld` too.
    Menus,
    /// The main image, its data after a cold window of this many bytes.
    Main {
        /// The cold image's data window, a multiple of 16.
        cold_window: u32,
    },
}

/// The three linked images' ELF files.
#[derive(Clone, Debug)]
pub struct DosImages {
    /// The main image.
    pub main: Vec<u8>,
    /// The cold image.
    pub cold: Vec<u8>,
    /// The menus image.
    pub menus: Vec<u8>,
}

/// Held while an image is built and its ELF file read, by the threads of this process
/// (`DOS_BUILD_LOCK_FILE` holds the other processes off).
static DOS_BUILD: std::sync::Mutex<()> = std::sync::Mutex::new(());
/// The file in the DOS build's target directory that a build of an image locks.
const DOS_BUILD_LOCK_FILE: &str = "image-build.lock";

/// Compiles one image of the DOS program and returns the linked ELF file's bytes.
///
/// Every image is linked to the same path, so the build and the read of that file are one
/// step that no other build may come between: two tests that build the program at once
/// (the threads of one test binary, or two `cargo test`s) would otherwise each read
/// whichever image was linked last, and an EXE could get the menus image as its cold
/// segment (seen as "a service the menus segment does not have").
fn compile_dos_image(image: Image) -> Result<Vec<u8>, String> {
    ensure_rust_src()?;
    let root = project_root();
    let target_dir = root.join("target/dos-build");
    let _this_process = DOS_BUILD
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    std::fs::create_dir_all(&target_dir)
        .map_err(|e| format!("cannot create {}: {e}", target_dir.display()))?;
    let lock_path = target_dir.join(DOS_BUILD_LOCK_FILE);
    let lock = std::fs::File::create(&lock_path)
        .map_err(|e| format!("cannot create {}: {e}", lock_path.display()))?;
    lock.lock()
        .map_err(|e| format!("cannot lock {}: {e}", lock_path.display()))?;
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut command = Command::new(cargo);
    match image {
        Image::Cold | Image::Menus => command.env_remove("MAGICRAY_COLD_WINDOW"),
        Image::Main { cold_window } => {
            command.env("MAGICRAY_COLD_WINDOW", format!("{cold_window:#x}"))
        }
    };
    let status = command
        .current_dir(&root)
        .env_remove("CARGO_ENCODED_RUSTFLAGS")
        // `Debug` formatting compiled to nothing, in `core` too: nothing in the DOS program
        // prints with it (the panic handler prints a message's text and its location without
        // `core::fmt`), and the code it left behind for the panics' formatted messages took
        // room in the code segment (docs/speed.md has the figure).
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
            // panics' messages, sorting), smaller code; the hot path uses none of them.
            "-Zbuild-std-features=compiler-builtins-mem,optimize_for_size",
            "-Zjson-target-spec",
            "--target-dir",
        ])
        .arg(&target_dir)
        .args(match image {
            Image::Cold => &["--features", "cold"][..],
            Image::Menus => &["--features", "menus"][..],
            Image::Main { .. } => &[],
        })
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err("the DOS program did not compile (see the errors above)".into());
    }
    // Both images are linked to this one path: read it before the other one is built.
    let elf_path = target_dir.join("i386-dos/dos/magicray");
    std::fs::read(&elf_path).map_err(|e| format!("cannot read {}: {e}", elf_path.display()))
}

/// Compiles the three images: the cold and the menus ones first, then the main one, whose
/// data follows the cold window.
pub fn compile_dos_program() -> Result<DosImages, String> {
    let cold = compile_dos_image(Image::Cold)?;
    let menus = compile_dos_image(Image::Menus)?;
    let cold_window = symbol_of(&cold, "__window_end")?;
    let main = compile_dos_image(Image::Main { cold_window })?;
    Ok(DosImages { main, cold, menus })
}

/// The value of the symbol `name` in an ELF file.
pub fn symbol_of(elf: &[u8], name: &str) -> Result<u32, String> {
    let file = object::File::parse(elf).map_err(|e| format!("cannot read the ELF file: {e}"))?;
    file.symbols()
        .find(|s| s.name() == Ok(name))
        .map(|s| s.address() as u32)
        .ok_or_else(|| {
            format!("the linked program lacks the symbol {name} (see its linker script)")
        })
}

/// One linked image's two parts: its code segment, and its initialised bytes of the data
/// segment from offset 0 up to `data_end` (zero where it has none).
struct LinkedImage {
    code: Vec<u8>,
    data: Vec<u8>,
}

impl LinkedImage {
    /// Takes the code and data sections out of `elf`.
    fn read(elf: &[u8]) -> Result<Self, String> {
        let file =
            object::File::parse(elf).map_err(|e| format!("cannot read the ELF file: {e}"))?;
        let mut image = Self {
            code: vec![0u8; symbol_of(elf, "__text_end")? as usize],
            data: vec![0u8; symbol_of(elf, "__image_end")? as usize],
        };
        for section in file.sections() {
            let (part, limit) = match section.kind() {
                SectionKind::Text => (&mut image.code, NEAR_LIMIT),
                SectionKind::ReadOnlyData | SectionKind::Data | SectionKind::ReadOnlyString => {
                    (&mut image.data, NEAR_LIMIT)
                }
                _ => continue,
            };
            let bytes = section
                .data()
                .map_err(|e| format!("cannot read section {:?}: {e}", section.name()))?;
            let start = section.address() as usize;
            let end = start + bytes.len();
            if end > limit as usize {
                return Err(format!(
                    "section {} ({start:#x}..{end:#x}) runs past its 64 KiB segment",
                    section.name().unwrap_or("?")
                ));
            }
            let Some(target) = part.get_mut(start..end) else {
                return Err(format!(
                    "section {} ({start:#x}..{end:#x}) lies outside its segment",
                    section.name().unwrap_or("?")
                ));
            };
            target.copy_from_slice(bytes);
        }
        Ok(image)
    }

    /// The four bytes of data at the symbol `name` of `elf`.
    fn data_word(&self, elf: &[u8], name: &str) -> Result<u32, String> {
        let at = symbol_of(elf, name)? as usize;
        self.data
            .get(at..at + 4)
            .map(|bytes| u32::from_le_bytes(bytes.try_into().expect("four bytes")))
            .ok_or_else(|| format!("{name} lies outside the image's data"))
    }
}

/// Links the three compiled images and the pack into an MZ executable.
pub fn link(images: &DosImages, pack: &[u8]) -> Result<BuiltExe, String> {
    let (main_elf, cold_elf, menus_elf) = (&images.main, &images.cold, &images.menus);
    let symbol = |name: &str| symbol_of(main_elf, name);
    let entry = symbol("_start")?;
    let image_end = symbol("__image_end")?;
    let stack_bottom = symbol("__stack_bottom")?;
    let stack_top = symbol("__stack_top")?;
    let cold_window = symbol("__cold_window")?;
    let cold_window_end = symbol_of(cold_elf, "__window_end")?;
    let menus_window = symbol_of(menus_elf, "__window_end")?;
    let sizes_without_far = SizeReport {
        code: symbol("__text_end")?,
        cold_code: symbol_of(cold_elf, "__text_end")?,
        menus_code: symbol_of(menus_elf, "__text_end")?,
        cold_window,
        menus_window,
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
    if cold_window_end != cold_window {
        return Err(format!(
            "the main image leaves {cold_window} bytes for the cold image's data, which takes \
             {cold_window_end}: build them with `tools exe`"
        ));
    }
    if menus_window > cold_window {
        return Err(format!(
            "the menus image's data ({menus_window} bytes) is larger than the cold window it \
             is swapped into ({cold_window} bytes)"
        ));
    }
    let main = LinkedImage::read(main_elf)?;
    let cold = LinkedImage::read(cold_elf)?;
    let menus = LinkedImage::read(menus_elf)?;
    let main_layout = main.data_word(main_elf, "SEGMENT_LAYOUT")?;
    for (name, image, elf) in [("cold", &cold, cold_elf), ("menus", &menus, menus_elf)] {
        let layout = image.data_word(elf, "SEGMENT_LAYOUT")?;
        if layout != main_layout {
            return Err(format!(
                "the main and the {name} image disagree on the layout of what crosses between \
                 them (fingerprints {main_layout:08x} and {layout:08x}; src/dos/segments.rs)"
            ));
        }
    }
    // The data segment: the cold window (its data, then zeros for its bss), then the main
    // image's data, which starts at the window's end. The menus image's window (its data,
    // then zeros for its bss) goes in a block of its own after the code segments.
    let mut data = main.data;
    data[..cold.data.len()].copy_from_slice(&cold.data);
    let mut menus_data = menus.data.clone();
    // As long as the cold window: the two are exchanged whole.
    menus_data.resize(cold_window as usize, 0);
    let code = [
        main.code.as_slice(),
        cold.code.as_slice(),
        menus.code.as_slice(),
        menus_data.as_slice(),
    ];
    let starts = mz::code_paragraphs(&code);
    let table = symbol("SEGMENT_TABLE")? as usize;
    for (entry, start) in starts[1..].iter().enumerate() {
        let at = table + 2 * entry;
        data[at..at + 2].copy_from_slice(&start.to_le_bytes());
    }
    let segments = mz::Segments {
        code: &code,
        data: &data,
        entry: entry as u16,
        stack_top: stack_top as u16,
        data_total: stack_top,
        end_marker: symbol("image_end_marker")? as u16,
    };
    let (entry, end_marker) = (segments.entry, segments.end_marker);
    let bytes = mz::build(pack, &segments);
    let code_start = mz::PACK_AT + mz::paragraph_len(pack.len());
    let mut code_ranges: Vec<(usize, usize)> = code
        .iter()
        .zip(&starts)
        .map(|(code, &start)| {
            let at = code_start + usize::from(start) * 16;
            (at, at + code.len())
        })
        .collect();
    let menus_data_range = code_ranges.pop().expect("four blocks");
    Ok(BuiltExe {
        sizes: SizeReport {
            far: pack.len() as u32,
            file: bytes.len() as u32,
            ..sizes_without_far
        },
        bytes,
        pack: pack.to_vec(),
        code_ranges,
        menus_data_range,
        entry,
        end_marker,
    })
}

/// Builds the game: compiles, packs, links, and writes `target/dos/MAGICRAY.EXE`.
pub fn build_exe() -> Result<BuiltExe, String> {
    let images = compile_dos_program()?;
    let pack = packer::default_pack_bytes()?;
    let built = link(&images, &pack)?;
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
    /// Without DOSBox: serve the web page on this port of 127.0.0.1 (0 for any free port;
    /// a taken 8000 gives way to a free one)
    #[arg(long, value_name = "PORT", default_value_t = web::DEFAULT_PORT)]
    pub port: u16,
    /// Without DOSBox: print the web page's address, do not open a browser
    #[arg(long)]
    pub no_browser: bool,
    /// Arguments for MAGICRAY.EXE itself, such as `/bench` or `/play FILE.DEM` (DOSBox only)
    #[arg(
        value_name = "GAME_ARGS",
        trailing_var_arg = true,
        allow_hyphen_values = true
    )]
    pub game_args: Vec<String>,
}

/// `tools play`: build the game and start it in DOSBox in a window; where DOSBox is not on
/// PATH, build the web page, serve it and open it in the browser.
pub fn cli_play(args: PlayArgs) -> Result<(), String> {
    let built = build_exe()?;
    println!("{}", built.sizes);
    if Emulator::machine_dosbox() == Emulator::NativeDosbox {
        return crate::dosbox::play(&exe_path(), &args.game_args);
    }
    if !args.game_args.is_empty() {
        return Err(format!(
            "`{}` needs DOSBox (apt-get install dosbox): the web page, which plays the game \
             where DOSBox is not on PATH, starts it without switches",
            args.game_args.join(" ")
        ));
    }
    println!(
        "DOSBox is not on PATH: the game plays in the browser (DOSBox would give it a window)"
    );
    web::play_in_browser(&built.bytes, args.port, !args.no_browser)
}
