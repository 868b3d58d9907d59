//! DOSBox: run the game headless for the tests and the bench, or in a window to play.
//!
//! A headless run ([`run`]) copies the EXE (and any extra files) into a fresh folder, mounts
//! it as C:, and runs a batch file that starts the program with its switches and records its
//! exit code (one `IF ERRORLEVEL n` line per code). It runs on the machine's DOSBox
//! ([`Emulator::machine_dosbox`]): DOSBox 0.74 where `dosbox` is on PATH, else js-dos's
//! DOSBox in WebAssembly in Node (through [`crate::dosbox_x`]); [`run_on`] takes any of the
//! emulators. Each emulates the same PC ([`machine_settings`]) and gives the same
//! [`Outcome`]. The run has a timeout: a program that hangs is killed and its test fails with
//! what it wrote so far. Errors name the emulator. [`play`] starts the native DOSBox in a
//! window.

use std::collections::BTreeMap;
use std::io::ErrorKind;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicU32, Ordering};
use std::time::{Duration, Instant};

use crate::dosbox_x::{self, Backend, Request};
use crate::emulator::{self, Emulator};

/// How fast the emulated CPU runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cycles {
    /// As fast as the host allows (tests).
    Max,
    /// About N instructions per emulated millisecond (the bench uses 8000: a 386DX-40).
    Fixed(u32),
}

impl Cycles {
    /// The `[cpu] core=` that goes with the speed: at fixed cycles (a measurement, the
    /// bench) the normal core, about one cycle an instruction; at full speed the tests want
    /// throughput, from the dynamic (recompiling) core, which js-dos's WebAssembly build has
    /// too (the timedemo runs about 1.4 times as fast on it there as on the normal core).
    pub fn core(self) -> &'static str {
        match self {
            Cycles::Max => "dynamic",
            Cycles::Fixed(_) => "normal",
        }
    }

    /// The value of the `[cpu] cycles=` setting.
    pub fn setting(self) -> String {
        match self {
            Cycles::Max => "max".to_owned(),
            Cycles::Fixed(per_ms) => format!("fixed {per_ms}"),
        }
    }
}

/// One headless run of a DOS program.
#[derive(Clone, Debug)]
pub struct Run {
    /// The program's file name on C: (8.3).
    pub program: String,
    /// Files to put on C:, by name (the program among them).
    pub files: Vec<(String, Vec<u8>)>,
    /// The command tail, e.g. `/selftest`.
    pub args: String,
    /// DOS commands to run before the program, in the same session (say `LOADFIX -128`,
    /// which keeps 128 KiB of conventional memory from it).
    pub before: Vec<String>,
    /// DOS commands to run after the program, in the same session.
    pub after: Vec<String>,
    /// Emulated speed.
    pub cycles: Cycles,
    /// Kill DOSBox after this long.
    pub timeout: Duration,
    /// Settings past the machine's own, `SECTION.KEY` and value (say `sblaster.sbtype`,
    /// `none`, for a PC without a Sound Blaster).
    pub settings: Vec<(&'static str, String)>,
}

/// What a run left behind.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The program's exit code (ERRORLEVEL).
    pub exit_code: u8,
    /// What the program printed (standard output, redirected).
    pub stdout: String,
    /// Every file on C: after the run, by upper-case name (the harness's own included).
    pub files: BTreeMap<String, Vec<u8>>,
}

impl Run {
    /// A run of `program` (its bytes) with `args`, at maximum speed, with a 60 s timeout.
    pub fn new(program: &str, bytes: Vec<u8>, args: &str) -> Self {
        Self {
            program: program.to_string(),
            files: vec![(program.to_string(), bytes)],
            args: args.to_string(),
            before: Vec::new(),
            after: Vec::new(),
            cycles: Cycles::Max,
            timeout: Duration::from_secs(60),
            settings: Vec::new(),
        }
    }
}

/// The message given when DOSBox cannot be started.
pub const MISSING_DOSBOX: &str =
    "DOSBox is not installed: install the `dosbox` package (apt-get install dosbox)";

fn spawn_dosbox(config: &Path, headless: bool) -> Result<Child, String> {
    let mut command = Command::new("dosbox");
    command.arg("-conf").arg(config).arg("-exit");
    if headless {
        command
            .env("SDL_VIDEODRIVER", "dummy")
            .env("SDL_AUDIODRIVER", "dummy")
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null());
    }
    command.spawn().map_err(|error| match error.kind() {
        ErrorKind::NotFound => MISSING_DOSBOX.to_string(),
        _ => format!("cannot start DOSBox: {error}"),
    })
}

/// The PC a run emulates, whichever the emulator, as (`SECTION.KEY`, value), its speed
/// (`cpu.cycles`) apart: an S3 SVGA card, 16 MiB, a 386, and the core for the speed
/// ([`Cycles::core`]).
pub fn machine_settings(cycles: Cycles) -> Vec<(&'static str, String)> {
    vec![
        ("dosbox.machine", "svga_s3".to_owned()),
        ("dosbox.memsize", "16".to_owned()),
        ("cpu.core", cycles.core().to_owned()),
        ("cpu.cputype", "386".to_owned()),
    ]
}

/// A native DOSBox configuration: a window that is not full screen, every frame drawn, the
/// PC of [`machine_settings`] at `cycles`, the PC speaker on, the `extra` settings, and
/// `autoexec` after mounting `mount` as C:.
fn config_text(
    mount: &Path,
    cycles: Cycles,
    extra: &[(&'static str, String)],
    autoexec: &[String],
) -> String {
    let mut settings = vec![
        ("sdl.fullscreen", "false".to_owned()),
        ("render.frameskip", "0".to_owned()),
        ("render.aspect", "true".to_owned()),
    ];
    settings.extend(machine_settings(cycles));
    settings.extend([
        ("cpu.cycles", cycles.setting()),
        ("mixer.nosound", "false".to_owned()),
        ("speaker.pcspeaker", "true".to_owned()),
    ]);
    settings.extend(extra.iter().cloned());
    let mut sections: Vec<(&str, Vec<String>)> = Vec::new();
    for (name, value) in settings {
        let (section, key) = name.split_once('.').expect("SECTION.KEY");
        let line = format!("{key}={value}");
        match sections.iter_mut().find(|(known, _)| *known == section) {
            Some((_, lines)) => lines.push(line),
            None => sections.push((section, vec![line])),
        }
    }
    let mut text = String::new();
    for (section, lines) in sections {
        text.push_str(&format!("[{section}]\n{}\n", lines.join("\n")));
    }
    text.push_str(&format!(
        "[autoexec]\nmount c \"{}\"\nc:\n",
        mount.display()
    ));
    for line in autoexec {
        text.push_str(line);
        text.push('\n');
    }
    text
}

/// A fresh, empty folder under the system's temporary directory.
pub fn scratch_dir(label: &str) -> Result<PathBuf, String> {
    static COUNTER: AtomicU32 = AtomicU32::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("magicrays-{label}-{}-{n}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    Ok(dir)
}

fn read_files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut files = BTreeMap::new();
    if let Ok(entries) = std::fs::read_dir(dir) {
        for entry in entries.flatten() {
            if let Ok(bytes) = std::fs::read(entry.path()) {
                files.insert(entry.file_name().to_string_lossy().to_uppercase(), bytes);
            }
        }
    }
    files
}

/// The batch file's name on C:.
const BATCH_NAME: &str = "RUN.BAT";

/// The batch file that runs the program and records its exit code in RC.TXT. It returns to
/// whatever called it (`CALL RUN.BAT`).
///
/// Its output and exit code go to C: by full path, so that a `before` command may change
/// to another drive (a full one, say) for the program to write on.
///
/// DOSBox opens a redirection before it tests an `IF`, so `IF ERRORLEVEL n ECHO n >RC.TXT`
/// would empty the file each time; the tests jump to one label per code instead, highest
/// first, as `IF ERRORLEVEL n` means "n or more".
fn batch_file(run: &Run) -> String {
    let mut batch = String::from("@ECHO OFF\r\n");
    for line in &run.before {
        batch.push_str(line);
        batch.push_str("\r\n");
    }
    batch.push_str(&format!("{} {} >C:\\OUT.TXT\r\n", run.program, run.args));
    for code in (1..=255).rev() {
        batch.push_str(&format!("IF ERRORLEVEL {code} GOTO RC{code}\r\n"));
    }
    for code in 0..=255 {
        batch.push_str(&format!(
            ":RC{code}\r\nECHO {code} >C:\\RC.TXT\r\nGOTO AFTER\r\n"
        ));
    }
    batch.push_str(":AFTER\r\n");
    for line in &run.after {
        batch.push_str(line);
        batch.push_str("\r\n");
    }
    batch
}

/// Runs a program headless on the machine's DOSBox ([`Emulator::machine_dosbox`]) and
/// returns its exit code and files.
pub fn run(run: &Run) -> Result<Outcome, String> {
    run_on(Emulator::machine_dosbox(), run)
}

/// Runs a program headless on `emulator` and returns its exit code and files. The error of
/// a run that failed names the emulator.
pub fn run_on(emulator: Emulator, run: &Run) -> Result<Outcome, String> {
    let dir = scratch_dir("dosbox")?;
    let drive = dir.join("c");
    std::fs::create_dir_all(&drive).map_err(|e| e.to_string())?;
    for (name, bytes) in &run.files {
        std::fs::write(drive.join(name), bytes).map_err(|e| format!("cannot write {name}: {e}"))?;
    }
    std::fs::write(drive.join(BATCH_NAME), batch_file(run)).map_err(|e| e.to_string())?;
    let files = match emulator {
        Emulator::NativeDosbox => run_native(&dir, &drive, run)
            .map_err(|error| format!("on {}: {error}", emulator.name())),
        // dosbox_x's errors name the emulator themselves.
        Emulator::DosboxInNode => run_in_node(Backend::Dosbox, &dir, &drive, run),
        Emulator::DosboxXInNode => run_in_node(Backend::DosboxX, &dir, &drive, run),
    };
    let _ = std::fs::remove_dir_all(&dir);
    let files = files?;
    let stdout = files
        .get("OUT.TXT")
        .map(|bytes| String::from_utf8_lossy(bytes).into_owned())
        .unwrap_or_default();
    let exit_code = files
        .get("RC.TXT")
        .and_then(|bytes| String::from_utf8_lossy(bytes).trim().parse().ok())
        .ok_or_else(|| {
            format!(
                "on {}: the batch file did not record an exit code; output: {stdout:?}",
                emulator.name()
            )
        })?;
    Ok(Outcome {
        exit_code,
        stdout,
        files,
    })
}

/// Runs the batch file in the native DOSBox and returns the files on C: afterwards.
fn run_native(dir: &Path, drive: &Path, run: &Run) -> Result<BTreeMap<String, Vec<u8>>, String> {
    emulator::announce(Emulator::NativeDosbox);
    let config = dir.join("dosbox.conf");
    let autoexec = [format!("CALL {BATCH_NAME}"), "EXIT".to_owned()];
    std::fs::write(
        &config,
        config_text(drive, run.cycles, &run.settings, &autoexec),
    )
    .map_err(|e| e.to_string())?;

    let mut child = spawn_dosbox(&config, true)?;
    let started = Instant::now();
    let finished = loop {
        match child.try_wait() {
            Ok(Some(_)) => break true,
            Ok(None) if started.elapsed() > run.timeout => {
                let _ = child.kill();
                let _ = child.wait();
                break false;
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(20)),
            Err(error) => return Err(format!("cannot wait for DOSBox: {error}")),
        }
    };
    let files = read_files(drive);
    if !finished {
        let stdout = files
            .get("OUT.TXT")
            .map(|bytes| String::from_utf8_lossy(bytes).into_owned())
            .unwrap_or_default();
        return Err(format!(
            "{} {} did not finish within {:?}; it printed: {stdout:?}; files: {:?}",
            run.program,
            run.args,
            run.timeout,
            files.keys().collect::<Vec<_>>()
        ));
    }
    Ok(files)
}

/// Runs the batch file in one of the emulators in Node and returns the files on C:
/// afterwards: those the program wrote from the runner's output folder, the others as given.
fn run_in_node(
    backend: Backend,
    dir: &Path,
    drive: &Path,
    run: &Run,
) -> Result<BTreeMap<String, Vec<u8>>, String> {
    let written = dir.join("written");
    let mut request = Request::new(drive, format!("CALL {BATCH_NAME}"));
    request.out_dir = Some(written.clone());
    request.backend = backend;
    request.cycles = run.cycles;
    request.settings = machine_settings(run.cycles)
        .into_iter()
        .chain(run.settings.iter().cloned())
        .map(|(name, value)| (name.to_owned(), value))
        .collect();
    request.timeout = run.timeout;
    let outcome = dosbox_x::run(&request)?;
    let mut files = BTreeMap::new();
    // Like the native run's: the files in C:'s root, by upper-case name.
    for path in outcome
        .files_present
        .iter()
        .filter(|path| path.components().count() == 1)
    {
        let from = if outcome.files_written.contains(path) {
            written.join(path)
        } else {
            drive.join(path)
        };
        let bytes = std::fs::read(&from)
            .map_err(|error| format!("cannot read {}: {error}", from.display()))?;
        files.insert(path.display().to_string().to_uppercase(), bytes);
    }
    Ok(files)
}

/// Starts `exe` in DOSBox in a window, as a player would, and waits until DOSBox closes.
pub fn play(exe: &Path, args: &[String]) -> Result<(), String> {
    let dir = exe.parent().ok_or("the EXE has no folder")?;
    let name = exe
        .file_name()
        .ok_or("the EXE has no name")?
        .to_string_lossy()
        .into_owned();
    let config = dir.join("play.conf");
    let command = format!("{name} {}", args.join(" "));
    std::fs::write(
        &config,
        config_text(dir, Cycles::Fixed(8000), &[], &[command, "exit".into()]),
    )
    .map_err(|e| e.to_string())?;
    let mut child = spawn_dosbox(&config, false)?;
    child.wait().map_err(|e| format!("DOSBox: {e}"))?;
    Ok(())
}
