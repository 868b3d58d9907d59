//! Shared by the emulator tests: the game built once per test binary, and DOSBox runs of it.
//!
//! The runs go to the machine's DOSBox (`magic_rays_tools::emulator`): DOSBox 0.74 where
//! `dosbox` is on PATH, else DOSBox in WebAssembly in Node, which installs itself from
//! tests/node's lockfile; the tests that press keys run on DOSBox-X in Node everywhere.
//! Without Node they fail saying what to install; they are never skipped. Each emulator is
//! named on stderr the first time a test binary runs it, and a failed test's message ends
//! with the emulators its binary ran on.
#![allow(dead_code)] // each test binary uses its own part of this module

use std::collections::BTreeMap;
use std::sync::{Once, OnceLock};
use std::time::Duration;

use magic_rays_tools::dosbox::{self, Cycles, Outcome, Run};
use magic_rays_tools::emulator;
use magic_rays_tools::exe::{self, BuiltExe};

/// The game, built once for all the tests of one test binary.
pub fn built() -> &'static BuiltExe {
    static BUILT: OnceLock<BuiltExe> = OnceLock::new();
    name_the_emulators_in_failures();
    BUILT.get_or_init(|| exe::build_exe().unwrap_or_else(|e| panic!("cannot build the EXE: {e}")))
}

/// Makes every failure of this test binary end with the emulators it has run on, so that an
/// assertion about what a DOS program did says where it ran.
fn name_the_emulators_in_failures() {
    static HOOK: Once = Once::new();
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            previous(info);
            eprintln!(
                "(the emulators this test binary ran on: {})",
                emulator::used_names()
            );
        }));
    });
}

/// Runs MAGICRAY.EXE with `args` on the machine's DOSBox (then the `after` commands in the
/// same session).
pub fn run_game(args: &str, after: &[&str]) -> Outcome {
    let mut run = Run::new("MAGICRAY.EXE", built().bytes.clone(), args);
    run.after = after.iter().map(|line| line.to_string()).collect();
    run.cycles = Cycles::Max;
    run.timeout = Duration::from_secs(90);
    dosbox::run(&run).unwrap_or_else(|e| panic!("the run of `{args}` failed {e}"))
}

/// The `key=value` lines of a report, and the `scene NAME hash=HEX` lines by name.
pub struct Report {
    /// `key=value` lines.
    pub values: BTreeMap<String, String>,
    /// `scene NAME hash=HEX` lines.
    pub scenes: BTreeMap<String, u32>,
    /// The whole text, for messages.
    pub text: String,
}

impl Report {
    /// Parses a report file the DOS program wrote.
    pub fn parse(bytes: &[u8]) -> Self {
        let text = String::from_utf8_lossy(bytes).into_owned();
        let mut values = BTreeMap::new();
        let mut scenes = BTreeMap::new();
        for line in text.lines() {
            if let Some(rest) = line.strip_prefix("scene ") {
                let (name, hash) = rest.split_once(" hash=").expect("scene NAME hash=HEX");
                scenes.insert(
                    name.to_string(),
                    u32::from_str_radix(hash, 16).expect("hex hash"),
                );
            } else if let Some((key, value)) = line.split_once('=') {
                values.insert(key.to_string(), value.to_string());
            }
        }
        Self {
            values,
            scenes,
            text,
        }
    }

    /// The value of `key`, or a failure that shows the report.
    pub fn get(&self, key: &str) -> &str {
        self.values
            .get(key)
            .unwrap_or_else(|| panic!("no `{key}=` line in the report:\n{}", self.text))
    }

    /// The value of `key` as a number.
    pub fn number(&self, key: &str) -> u64 {
        self.get(key)
            .parse()
            .unwrap_or_else(|_| panic!("`{key}` is not a number in:\n{}", self.text))
    }
}

/// The file `name` that a run wrote, or a failure that lists what it did write.
pub fn file<'a>(outcome: &'a Outcome, name: &str) -> &'a [u8] {
    outcome.files.get(name).unwrap_or_else(|| {
        panic!(
            "the program did not write {name}; files: {:?}; output: {:?}",
            outcome.files.keys().collect::<Vec<_>>(),
            outcome.stdout
        )
    })
}

/// A DOS program that waits for a key and exits: `mov ah, 0` / `int 16h` /
/// `mov ax, 4C00h` / `int 21h`. A stretch of time the clock tests measure.
pub const WAIT_FOR_KEY_COM: &[u8] = &[0xB4, 0x00, 0xCD, 0x16, 0xB8, 0x00, 0x4C, 0xCD, 0x21];

/// Seconds after midnight of a `TIME /T` line such as `0:00:03` or `23:59:58`.
pub fn seconds_after_midnight(text: &str) -> i64 {
    let parts: Vec<i64> = text
        .trim()
        .split(':')
        .map(|part| part.trim().parse().expect("a number"))
        .collect();
    parts[0] * 3600 + parts[1] * 60 + parts[2]
}

/// The host's replay of a recording made in DOS: the default pack's level 1 started at
/// `difficulty` (the game's default when `None`), then `controls` played one tic a frame,
/// as the play loop plays them. Gives the player as the level started, and the session at
/// the end.
pub fn replay_from_level_one(
    difficulty: Option<magic_rays::things::Difficulty>,
    controls: &[magic_rays::controls::Controls],
) -> (magic_rays::game::Player, magic_rays::session::Session) {
    use magic_rays::demo::Demo;
    use magic_rays::map::Map;
    use magic_rays::pack::Pack;
    use magic_rays::session::{Input, Session};
    let pack = Pack::open(&built().pack[..]).unwrap();
    let mut map = Map::empty(1, 1).unwrap();
    let mut session = Session::new(&pack, &mut map).unwrap();
    if let Some(difficulty) = difficulty {
        session.set_difficulty(difficulty);
    }
    session.start_game(&pack, &mut map, 1).unwrap();
    let start = session.game.player;
    let no_demo: Option<&Demo<&[u8]>> = None;
    for &controls in controls {
        let input = Input {
            controls,
            tics: 1,
            ..Input::default()
        };
        session.frame(&pack, &mut map, no_demo, &input).unwrap();
    }
    (start, session)
}

/// Runs `request` on DOSBox-X. A crash of the WebAssembly emulator's own code (the runner
/// reports a `RuntimeError`, such as `unreachable`: seen once in a while in CI, never the
/// game's doing) gets one more run, after `reset` has put the run's files back as the test
/// made them, and says so on stderr; any other failure, and the game's outcome, are never
/// retried.
pub fn run_dosbox_x(
    request: &magic_rays_tools::dosbox_x::Request,
    reset: impl Fn(),
) -> magic_rays_tools::dosbox_x::RunOutcome {
    reset();
    match magic_rays_tools::dosbox_x::run(request) {
        Ok(outcome) => outcome,
        Err(error) if error.contains("RuntimeError") => {
            eprintln!("DOSBox-X crashed; running it once more: {error:.300}");
            reset();
            magic_rays_tools::dosbox_x::run(request)
                .unwrap_or_else(|error| panic!("DOSBox-X, run again: {error}"))
        }
        Err(error) => panic!("DOSBox-X: {error}"),
    }
}
