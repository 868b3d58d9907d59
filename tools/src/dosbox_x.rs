//! DOSBox-X and DOSBox in Node: run a DOS program headless in js-dos's WebAssembly builds.
//!
//! DOSBox 0.74 is the reference (the bench is measured there), but a program that works in
//! one emulator only is a program with a bug one emulator forgives. This module runs a
//! command in DOSBox-X (or the js-dos DOSBox core, which [`crate::dosbox::run`] uses where
//! there is no native DOSBox) through the Node script `tests/node/run-dosbox-x.mjs` and the
//! npm package `emulators`, which need no display. It can press keys on a schedule, so a
//! test can play the game, and save a screenshot.
//!
//! The script does the work inside the emulator and documents the details (the batch file,
//! the exit-code trick, the key clock); this side finds `node`, installs the locked npm
//! packages when they are missing ([`crate::npm`]), names the emulator the first time it
//! runs ([`crate::emulator::announce`]), passes the request as arguments, enforces a hard
//! timeout on the child and reads back the result line. Its errors name the emulator.

use std::ffi::OsString;
use std::fmt::Write as _;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::thread::{self, JoinHandle};
use std::time::{Duration, Instant};

use crate::emulator::{self, Emulator};
use crate::npm;

/// The line the runner prints last, followed by its result as JSON.
const RESULT_PREFIX: &str = "@@magic-rays-result ";
/// The runner's exit status when the DOS program did not end in time.
const RUNNER_TIMED_OUT: i32 = 3;
/// Time the child gets beyond the request's timeout (Node's start, copying files back,
/// shutting the emulator down) before it is killed.
const CHILD_GRACE: Duration = Duration::from_secs(10);
/// How often the child is polled while it runs.
const POLL_INTERVAL: Duration = Duration::from_millis(20);

/// GLFW key codes, which the emulator's `sendKeyEvent` takes and turns into PC scancodes.
///
/// Seen arriving through INT 16h with their PC scancodes: Space, Escape, Enter, Tab, the four
/// arrows, letters and digits, and Left Shift as a modifier. Left Control and Left Alt are
/// GLFW's published numbers, not checked.
pub mod glfw {
    /// Space bar.
    pub const SPACE: u16 = 32;
    /// `,`.
    pub const COMMA: u16 = 44;
    /// `.`.
    pub const PERIOD: u16 = 46;
    /// Escape.
    pub const ESCAPE: u16 = 256;
    /// Enter (main keyboard).
    pub const ENTER: u16 = 257;
    /// Tab.
    pub const TAB: u16 = 258;
    /// Right arrow.
    pub const RIGHT: u16 = 262;
    /// Left arrow.
    pub const LEFT: u16 = 263;
    /// Down arrow.
    pub const DOWN: u16 = 264;
    /// Up arrow.
    pub const UP: u16 = 265;
    /// Left Shift.
    pub const LEFT_SHIFT: u16 = 340;
    /// Left Control.
    pub const LEFT_CONTROL: u16 = 341;
    /// Left Alt.
    pub const LEFT_ALT: u16 = 342;
    /// Pause (Break with Control held), GLFW's published number.
    pub const PAUSE: u16 = 284;
    /// F5 (GLFW's F1 is 290, the others follow it), the game's quick save.
    pub const F5: u16 = 294;
    /// F9, the game's quick load.
    pub const F9: u16 = 298;

    /// The code of a letter or digit key: its uppercase ASCII code (`letter(b'w')` is 87).
    pub const fn letter(ascii: u8) -> u16 {
        ascii.to_ascii_uppercase() as u16
    }
}

/// Which emulator core runs the program.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Backend {
    /// DOSBox-X (js-dos build). Shows a BIOS logo for about a second before the shell.
    DosboxX,
    /// The js-dos DOSBox core (0.74-based), for comparison with the native DOSBox runs.
    Dosbox,
}

impl Backend {
    /// The name the runner's `--backend` takes.
    pub fn runner_name(self) -> &'static str {
        match self {
            Backend::DosboxX => "dosboxx",
            Backend::Dosbox => "dosbox",
        }
    }

    /// The emulator this backend is, as [`crate::emulator`] names them.
    pub fn emulator(self) -> Emulator {
        match self {
            Backend::DosboxX => Emulator::DosboxXInNode,
            Backend::Dosbox => Emulator::DosboxInNode,
        }
    }
}

/// How fast the emulated CPU runs: the same setting as the native DOSBox runs'.
pub use crate::dosbox::Cycles;

/// What a scheduled key event does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KeyAction {
    /// Press the key and hold it.
    Down,
    /// Release the key.
    Up,
    /// Press the key and release it 100 ms later.
    Press,
}

impl KeyAction {
    fn schedule_word(self) -> &'static str {
        match self {
            KeyAction::Down => "down",
            KeyAction::Up => "up",
            KeyAction::Press => "press",
        }
    }
}

/// One key event, timed from the program's start (the runner's start marker, which comes
/// after DOSBox-X's BIOS logo and just before the program is loaded).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct KeyEvent {
    /// Milliseconds after the program started, by the request's [`Clock`].
    pub at_ms: u32,
    /// GLFW key code, see [`glfw`].
    pub key: u16,
    /// Press, release or both.
    pub action: KeyAction,
}

/// One mouse event, timed as the key events are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MouseEvent {
    /// Milliseconds after the program started, by the request's [`Clock`].
    pub at_ms: u32,
    /// What happens.
    pub action: MouseAction,
}

/// What a scheduled mouse event does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MouseAction {
    /// A relative motion, in the emulator's units (`sendMouseRelativeMotion`).
    Move {
        /// Across, positive to the right.
        dx: i32,
        /// Down, positive downwards.
        dy: i32,
    },
    /// Button `button` (0 the left one, 1 the right one) pressed or released.
    Button {
        /// The button's number.
        button: u8,
        /// Pressed (true) or released.
        pressed: bool,
    },
}

/// The `--mouse` argument for a list of events: `move:DX:DY@MS` and `button:N:down|up@MS`.
pub fn mouse_schedule(events: &[MouseEvent]) -> String {
    let items: Vec<String> = events
        .iter()
        .map(|event| match event.action {
            MouseAction::Move { dx, dy } => format!("move:{dx}:{dy}@{}", event.at_ms),
            MouseAction::Button { button, pressed } => {
                let word = if pressed { "down" } else { "up" };
                format!("button:{button}:{word}@{}", event.at_ms)
            }
        })
        .collect();
    items.join(",")
}

/// What the times of a [`Request`]'s key events and screenshot count.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Clock {
    /// Host wall-clock milliseconds: a loaded host slows the emulator and not this clock,
    /// so a key can land many tics later in the game than it was meant to.
    #[default]
    Host,
    /// The samples the emulator's mixer makes (the runner turns its sound on for this):
    /// emulated milliseconds, within about 11 ms (one push of samples), while the emulator
    /// keeps up with real time (fixed cycles the host can run); the host's clock when it
    /// cannot.
    Emulated,
}

/// Where a [`Request`]'s times count from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ClockZero {
    /// The runner's start marker, echoed just before the program starts; it reaches the
    /// runner a host's moment late (longer on a loaded host).
    #[default]
    Start,
    /// The program's first change of graphics mode (the emulator's output size changing),
    /// which the emulator reports as it happens.
    Video,
}

/// A screenshot to save: one frame as an RGB PNG, at the emulator's output size
/// (mode 13h is 640x400 on DOSBox-X, 320x200 on DOSBox).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Screenshot {
    /// Where the PNG goes.
    pub path: PathBuf,
    /// Milliseconds after the program started; `None` takes the last frame before the end
    /// was seen, which is the DOS prompt if the program went back to text mode.
    pub at_ms: Option<u32>,
}

/// One run of a DOS command line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Request {
    /// Every file under this folder goes on drive C: (use DOS 8.3 names).
    pub dir: PathBuf,
    /// Where the files the program wrote go; `None` writes them back into `dir`.
    pub out_dir: Option<PathBuf>,
    /// The command line, run from `C:\`, e.g. `MAGICRAY.EXE /selftest`.
    pub command: String,
    /// Which emulator core.
    pub backend: Backend,
    /// Emulated speed.
    pub cycles: Cycles,
    /// More configuration lines, as (`SECTION.KEY`, value): `("cpu.core", "normal")`.
    pub settings: Vec<(String, String)>,
    /// How long the program may take, counted from the emulator's start (boot included).
    pub timeout: Duration,
    /// Keys to press while it runs.
    pub keys: Vec<KeyEvent>,
    /// Mouse motion and buttons while it runs.
    pub mouse: Vec<MouseEvent>,
    /// A frame to save, if any.
    pub screenshot: Option<Screenshot>,
    /// What the key events' and the screenshot's times count.
    pub clock: Clock,
    /// Where they count from.
    pub clock_zero: ClockZero,
    /// Where to save the sound the emulator makes from the program's start on, as raw
    /// mono 32-bit float samples, little-endian, at [`RunOutcome::sound_hz`] (the runner
    /// turns the mixer on for it); `None` saves none.
    pub sound_out: Option<PathBuf>,
}

impl Request {
    /// A request with the defaults: DOSBox-X, cycles=max and the emulator's own other
    /// settings, a 30 s timeout, no keys, no screenshot, written files going back into `dir`,
    /// times by the host's clock.
    pub fn new(dir: impl Into<PathBuf>, command: impl Into<String>) -> Self {
        Request {
            dir: dir.into(),
            out_dir: None,
            command: command.into(),
            backend: Backend::DosboxX,
            cycles: Cycles::Max,
            settings: Vec::new(),
            timeout: Duration::from_secs(30),
            keys: Vec::new(),
            mouse: Vec::new(),
            screenshot: None,
            clock: Clock::Host,
            clock_zero: ClockZero::Start,
            sound_out: None,
        }
    }
}

/// What a finished run gave back.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RunOutcome {
    /// The program's exit code (its ERRORLEVEL).
    pub exit_code: u8,
    /// The files the program created or changed, relative to the output folder.
    pub files_written: Vec<PathBuf>,
    /// Every file on C: after the run (those given and not deleted, and those written),
    /// the runner's own left out.
    pub files_present: Vec<PathBuf>,
    /// What the program printed to the console, without ANSI colour codes.
    pub stdout: String,
    /// The saved screenshot, if one was asked for and a frame had been shown.
    pub screenshot: Option<PathBuf>,
    /// Wall time of the whole run, Node's start included.
    pub elapsed: Duration,
    /// The sample rate of the sound saved to [`Request::sound_out`], if it was asked for.
    pub sound_hz: Option<u32>,
}

/// The folder of the Node harness (package.json, the runner script).
pub fn harness_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/node")
}

/// The runner script `run-dosbox-x.mjs`.
pub fn runner_script() -> PathBuf {
    harness_dir().join("run-dosbox-x.mjs")
}

/// The `--keys` argument for a list of events: `CODE:ACTION@MS`, comma-separated.
pub fn key_schedule(events: &[KeyEvent]) -> String {
    let mut schedule = String::new();
    for (index, event) in events.iter().enumerate() {
        if index > 0 {
            schedule.push(',');
        }
        // Writing to a String cannot fail.
        let _ = write!(
            schedule,
            "{}:{}@{}",
            event.key,
            event.action.schedule_word(),
            event.at_ms
        );
    }
    schedule
}

/// The runner's arguments for a request (after the script's path).
pub fn runner_args(request: &Request) -> Vec<OsString> {
    let mut args: Vec<OsString> = vec![
        "--dir".into(),
        request.dir.clone().into(),
        "--cmd".into(),
        request.command.clone().into(),
        "--backend".into(),
        request.backend.runner_name().into(),
        "--cycles".into(),
        request.cycles.setting().into(),
        "--timeout-ms".into(),
        request.timeout.as_millis().to_string().into(),
    ];
    for (name, value) in &request.settings {
        args.extend(["--setting".into(), format!("{name}={value}").into()]);
    }
    if let Some(out_dir) = &request.out_dir {
        args.extend(["--out".into(), out_dir.clone().into()]);
    }
    if !request.keys.is_empty() {
        args.extend(["--keys".into(), key_schedule(&request.keys).into()]);
    }
    if !request.mouse.is_empty() {
        args.extend(["--mouse".into(), mouse_schedule(&request.mouse).into()]);
    }
    if request.clock == Clock::Emulated {
        args.extend(["--clock".into(), "emulated".into()]);
    }
    if request.clock_zero == ClockZero::Video {
        args.extend(["--clock-zero".into(), "video".into()]);
    }
    if let Some(sound_out) = &request.sound_out {
        args.extend(["--sound-out".into(), sound_out.clone().into()]);
    }
    if let Some(shot) = &request.screenshot {
        args.extend(["--screenshot".into(), shot.path.clone().into()]);
        if let Some(at_ms) = shot.at_ms {
            args.extend(["--screenshot-at".into(), at_ms.to_string().into()]);
        }
    }
    args
}

/// Runs the request's command in the emulator and waits for it to end.
///
/// Errors, each naming the emulator: Node missing (the message says what to install), the
/// npm packages failing to install, the program not ending within the timeout, or the
/// runner failing; each error carries what the runner printed so far.
pub fn run(request: &Request) -> Result<RunOutcome, String> {
    let emulator = request.backend.emulator();
    run_in_node(request).map_err(|error| format!("on {}: {error}", emulator.name()))
}

/// [`run`], its errors not yet naming the emulator.
fn run_in_node(request: &Request) -> Result<RunOutcome, String> {
    let (node, _) = npm::node()?;
    npm::ensure_installed(&harness_dir())?;
    if !request.dir.is_dir() {
        return Err(format!("{} is not a folder", request.dir.display()));
    }
    emulator::announce(request.backend.emulator());

    let started = Instant::now();
    let mut child = Command::new(node)
        .arg(runner_script())
        .args(runner_args(request))
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|error| format!("cannot start {}: {error}", node.display()))?;
    let stdout = drain(child.stdout.take());
    let stderr = drain(child.stderr.take());
    let deadline = started + request.timeout + CHILD_GRACE;

    let status = wait_until(&mut child, deadline)
        .map_err(|error| format!("waiting for the runner: {error}"))?;
    let stdout = collect(stdout);
    let stderr = collect(stderr);
    let Some(status) = status else {
        return Err(format!(
            "the runner was killed after {:?} (timeout {:?} plus {:?} grace)\n{}",
            started.elapsed(),
            request.timeout,
            CHILD_GRACE,
            runner_output(&stdout, &stderr)
        ));
    };
    match status.code() {
        Some(0) => {}
        Some(RUNNER_TIMED_OUT) => {
            return Err(format!(
                "`{}` did not end within {:?}\n{}",
                request.command,
                request.timeout,
                runner_output(&stdout, &stderr)
            ));
        }
        _ => {
            return Err(format!(
                "the runner failed ({status})\n{}",
                runner_output(&stdout, &stderr)
            ));
        }
    }
    let mut outcome = parse_runner_stdout(&stdout)
        .map_err(|error| format!("{error}\n{}", runner_output(&stdout, &stderr)))?;
    outcome.elapsed = started.elapsed();
    Ok(outcome)
}

/// Splits the runner's stdout into the program's output and the result line's fields.
/// `elapsed` is left at zero for the caller to fill in.
pub fn parse_runner_stdout(stdout: &str) -> Result<RunOutcome, String> {
    let start = stdout
        .rfind(RESULT_PREFIX)
        .ok_or("the runner printed no result line")?;
    let program_output = &stdout[..start];
    let json = stdout[start + RESULT_PREFIX.len()..].trim();
    let result: serde_json::Value =
        serde_json::from_str(json).map_err(|error| format!("bad result line: {error}"))?;
    let exit_code = result["exitCode"]
        .as_u64()
        .and_then(|code| u8::try_from(code).ok())
        .ok_or("the result line has no exit code from 0 to 255")?;
    let paths = |key: &str| {
        result[key]
            .as_array()
            .ok_or_else(|| format!("the result line has no `{key}` list"))?
            .iter()
            .map(|file| {
                file.as_str()
                    .map(|name| name.split('/').collect::<PathBuf>())
                    .ok_or_else(|| format!("a name in `{key}` is not a string"))
            })
            .collect::<Result<Vec<_>, _>>()
    };
    let files_written = paths("files")?;
    let files_present = paths("present")?;
    let screenshot = result["screenshot"].as_str().map(PathBuf::from);
    let sound_hz = result["soundHz"]
        .as_u64()
        .and_then(|hz| u32::try_from(hz).ok());
    Ok(RunOutcome {
        exit_code,
        files_written,
        files_present,
        stdout: program_output.to_owned(),
        screenshot,
        elapsed: Duration::ZERO,
        sound_hz,
    })
}

/// Reads a child's pipe to its end on a thread of its own, so neither pipe can fill up and
/// stall the child while the other is being read.
fn drain(pipe: Option<impl Read + Send + 'static>) -> Option<JoinHandle<Vec<u8>>> {
    pipe.map(|mut pipe| {
        thread::spawn(move || {
            let mut bytes = Vec::new();
            // A read error ends the capture; what was read so far is still worth showing.
            let _ = pipe.read_to_end(&mut bytes);
            bytes
        })
    })
}

fn collect(reader: Option<JoinHandle<Vec<u8>>>) -> String {
    let bytes = reader
        .and_then(|handle| handle.join().ok())
        .unwrap_or_default();
    String::from_utf8_lossy(&bytes).into_owned()
}

/// Waits for the child to exit; at the deadline kills it and returns `None`.
fn wait_until(
    child: &mut Child,
    deadline: Instant,
) -> std::io::Result<Option<std::process::ExitStatus>> {
    loop {
        if let Some(status) = child.try_wait()? {
            return Ok(Some(status));
        }
        if Instant::now() >= deadline {
            child.kill()?;
            child.wait()?;
            return Ok(None);
        }
        thread::sleep(POLL_INTERVAL);
    }
}

fn runner_output(stdout: &str, stderr: &str) -> String {
    format!("--- runner stdout ---\n{stdout}\n--- runner stderr ---\n{stderr}")
}
