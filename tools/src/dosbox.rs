//! DOSBox 0.74: run the game headless for the tests and the bench, or in a window to play.
//!
//! A headless run copies the EXE (and any extra files) into a fresh folder, mounts it as C:,
//! and runs a batch file that starts the program with its switches, records its exit code
//! (one `IF ERRORLEVEL n` line per code) and exits DOSBox. The run has a timeout: a program
//! that hangs is killed and its test fails with what it wrote so far.

use std::collections::BTreeMap;
use std::io::ErrorKind;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicU32, Ordering};
use std::time::{Duration, Instant};

/// How fast the emulated CPU runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cycles {
    /// As fast as the host allows (tests).
    Max,
    /// About N instructions per emulated millisecond (the bench uses 8000: a 386DX-40).
    Fixed(u32),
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

fn config_text(mount: &Path, cycles: Cycles, autoexec: &[String]) -> String {
    // Fixed cycles are a measurement (the bench): the normal core, about one cycle an
    // instruction. At full speed the tests want throughput: the dynamic (recompiling) core.
    let (cycles, core) = match cycles {
        Cycles::Max => ("max".to_string(), "dynamic"),
        Cycles::Fixed(n) => (format!("fixed {n}"), "normal"),
    };
    let mut text = format!(
        "[sdl]\nfullscreen=false\n[dosbox]\nmachine=svga_s3\nmemsize=16\n\
         [render]\nframeskip=0\naspect=true\n[cpu]\ncore={core}\ncputype=386\ncycles={cycles}\n\
         [mixer]\nnosound=false\n[speaker]\npcspeaker=true\n[autoexec]\nmount c \"{}\"\nc:\n",
        mount.display()
    );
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

/// The batch file that runs the program and records its exit code in RC.TXT.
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
    batch.push_str("EXIT\r\n");
    batch
}

/// Runs a program headless in DOSBox 0.74 and returns its exit code and files.
pub fn run(run: &Run) -> Result<Outcome, String> {
    let dir = scratch_dir("dosbox")?;
    let drive = dir.join("c");
    std::fs::create_dir_all(&drive).map_err(|e| e.to_string())?;
    for (name, bytes) in &run.files {
        std::fs::write(drive.join(name), bytes).map_err(|e| format!("cannot write {name}: {e}"))?;
    }
    std::fs::write(drive.join("RUN.BAT"), batch_file(run)).map_err(|e| e.to_string())?;
    let config = dir.join("dosbox.conf");
    std::fs::write(
        &config,
        config_text(&drive, run.cycles, &["RUN.BAT".into()]),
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
    let files = read_files(&drive);
    let _ = std::fs::remove_dir_all(&dir);
    let stdout = files
        .get("OUT.TXT")
        .map(|bytes| String::from_utf8_lossy(bytes).into_owned())
        .unwrap_or_default();
    if !finished {
        return Err(format!(
            "{} {} did not finish within {:?}; it printed: {stdout:?}; files: {:?}",
            run.program,
            run.args,
            run.timeout,
            files.keys().collect::<Vec<_>>()
        ));
    }
    let exit_code = files
        .get("RC.TXT")
        .and_then(|bytes| String::from_utf8_lossy(bytes).trim().parse().ok())
        .ok_or_else(|| format!("the batch file did not record an exit code; output: {stdout:?}"))?;
    Ok(Outcome {
        exit_code,
        stdout,
        files,
    })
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
        config_text(dir, Cycles::Fixed(8000), &[command, "exit".into()]),
    )
    .map_err(|e| e.to_string())?;
    let mut child = spawn_dosbox(&config, false)?;
    child.wait().map_err(|e| format!("DOSBox: {e}"))?;
    Ok(())
}
