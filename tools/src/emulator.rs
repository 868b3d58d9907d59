//! The emulators that run the DOS program, which of them this machine has, and the line
//! that names each one the first time a process runs it.
//!
//! - **DOSBox 0.74, native** (the `dosbox` package), wherever `dosbox` is on PATH: the
//!   reference the bench is measured on, the fastest at full speed (about four times the
//!   WebAssembly build's speed on the timedemo), and the one with a window (`cargo play`).
//! - **DOSBox in WebAssembly, in Node**: js-dos's build of DOSBox, from the npm package
//!   `emulators` that `tests/node/package-lock.json` pins. [`crate::dosbox::run`] uses it
//!   where there is no native DOSBox, so a machine with Rust and Node needs nothing else.
//!   At `core=normal`, `cycles=fixed 8000` its `/bench` writes DOSBox 0.74's `BENCH.TXT`
//!   byte for byte (docs/testing.md).
//! - **DOSBox-X in WebAssembly, in Node**, from the same package: the second emulator, and
//!   the one the tests that press keys use (through [`crate::dosbox_x`]).
//!
//! [`announce`] names an emulator once a process, with where it came from, through
//! [`crate::progress::notice`], so that plain `cargo test` shows which emulators each test
//! binary ran on; [`used`] lists them for failure messages.

use std::sync::Mutex;

use crate::npm;
use crate::progress::notice;

/// One of the emulators the DOS program runs on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Emulator {
    /// DOSBox 0.74 from PATH.
    NativeDosbox,
    /// js-dos's DOSBox in WebAssembly, run by Node.
    DosboxInNode,
    /// js-dos's DOSBox-X in WebAssembly, run by Node.
    DosboxXInNode,
}

impl Emulator {
    /// Every emulator, in the order [`available`] lists them.
    pub const ALL: [Emulator; 3] = [
        Emulator::NativeDosbox,
        Emulator::DosboxInNode,
        Emulator::DosboxXInNode,
    ];

    /// The DOSBox that [`crate::dosbox::run`] uses here: the native one when `dosbox` is on
    /// PATH, else the WebAssembly build in Node.
    pub fn machine_dosbox() -> Emulator {
        if npm::find_on_path("dosbox").is_some() {
            Emulator::NativeDosbox
        } else {
            Emulator::DosboxInNode
        }
    }

    /// Its name in messages.
    pub fn name(self) -> &'static str {
        match self {
            Emulator::NativeDosbox => "DOSBox 0.74 (native)",
            Emulator::DosboxInNode => "DOSBox (WebAssembly, in Node)",
            Emulator::DosboxXInNode => "DOSBox-X (WebAssembly, in Node)",
        }
    }

    /// How the first line that DOS's `VER` prints inside it begins, which tells the three
    /// apart from inside (js-dos's builds call their version `jsdos`).
    pub fn ver_banner(self) -> &'static str {
        match self {
            Emulator::NativeDosbox => "DOSBox version 0.74",
            Emulator::DosboxInNode => "DOSBox version jsdos",
            Emulator::DosboxXInNode => "DOSBox-X version jsdos",
        }
    }

    /// Whether it runs in Node.
    pub fn in_node(self) -> bool {
        self != Emulator::NativeDosbox
    }
}

/// The emulators this machine can run: native DOSBox when it is on PATH, and the two in
/// Node (which install themselves, but need Node: a run fails saying so without it).
pub fn available() -> Vec<Emulator> {
    Emulator::ALL
        .into_iter()
        .filter(|&emulator| emulator.in_node() || Emulator::machine_dosbox() == emulator)
        .collect()
}

/// The emulators this process has run a program on so far, in [`Emulator::ALL`]'s order.
pub fn used() -> Vec<Emulator> {
    let mut used = USED
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
        .clone();
    used.sort();
    used
}

/// [`used`]'s names, for a message: `DOSBox 0.74 (native), DOSBox-X (...)`, or `none yet`.
pub fn used_names() -> String {
    let names: Vec<&str> = used().into_iter().map(Emulator::name).collect();
    if names.is_empty() {
        "none yet".to_owned()
    } else {
        names.join(", ")
    }
}

static USED: Mutex<Vec<Emulator>> = Mutex::new(Vec::new());

/// Names `emulator` on stderr the first time this process runs it: which build, from where,
/// and for the machine's DOSBox why it is that one.
pub fn announce(emulator: Emulator) {
    {
        let mut used = USED.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        if used.contains(&emulator) {
            return;
        }
        used.push(emulator);
    }
    let origin = match emulator {
        Emulator::NativeDosbox => npm::find_on_path("dosbox")
            .map(|path| path.display().to_string())
            .unwrap_or_default(),
        Emulator::DosboxInNode | Emulator::DosboxXInNode => {
            let node = npm::node()
                .map(|(_, version)| version.as_str())
                .unwrap_or("?");
            let why = if Emulator::machine_dosbox() == emulator {
                ", for want of `dosbox` on PATH"
            } else {
                ""
            };
            format!(
                "npm `emulators` {} on Node {node}{why}",
                emulators_version().unwrap_or_else(|| "?".to_owned())
            )
        }
    };
    notice(&format!("emulator: {}, {origin}", emulator.name()));
}

/// The version of the installed npm package `emulators`.
fn emulators_version() -> Option<String> {
    let manifest = crate::dosbox_x::harness_dir().join("node_modules/emulators/package.json");
    let text = std::fs::read_to_string(manifest).ok()?;
    let json: serde_json::Value = serde_json::from_str(&text).ok()?;
    json["version"].as_str().map(str::to_owned)
}
