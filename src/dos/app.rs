//! The main image's flow: read the command line, check the machine, then play, or hand
//! whatever else the command line asks for to the cold segment (see [`super::segments`]).

use magic_rays::cli::Command;

use super::exit::{ExitCode, fail, pack_failure, require_vga};
use super::instruments::Instrument;
use super::int21::{self, MIN_DOS_MAJOR};
use super::record::{FirstShot, Recorder};
use super::replay::Replay;
use super::segments::{self, Boot, NearLayout, SERVICE_RUN_MODE, Startup};
use super::{breaks, play};

/// Runs the program; never returns. Built for size (it runs once, and the code segment is
/// the scarce resource: see README.md, "Memory map of the running program").
#[optimize(size)]
pub fn run(startup: &Startup, memory_shrunk: bool) -> ! {
    let (tail, length) = startup.command_tail();
    let options = segments::parse_command_line(&tail[..length]);
    if !memory_shrunk {
        fail(
            ExitCode::NoMemory,
            "DOS could not resize the program's memory block",
        );
    }
    if int21::version().0 < MIN_DOS_MAJOR {
        fail(ExitCode::OldDos, "DOS 3.0 or later is needed");
    }
    // Before anything reads the pack or runs a mode: the whole file, as the tools sealed it.
    if !segments::program_file_is_intact(startup.psp) {
        fail(
            ExitCode::Damaged,
            "the program file is damaged or cut short",
        );
    }
    match options {
        Some(options) if matches!(options.command, Command::Play | Command::Shot) => {
            breaks::hook();
            require_vga();
            let pack = segments::open_pack(startup.far_data).unwrap_or_else(|e| pack_failure(e));
            // Before the frame, which leaves the scalers of clipped walls out when DOS
            // cannot give their memory too, so that they never take what a recording needs.
            // (The command line allows one of these at most.)
            let instrument = if options.command == Command::Shot {
                Some(Instrument::Shot(FirstShot))
            } else if let Some(name) = options.play {
                Some(Instrument::Replay(Replay::open(name)))
            } else if let Some(name) = options.timedemo {
                Some(Instrument::Replay(Replay::timed(name)))
            } else {
                options
                    .record
                    .map(|name| Instrument::Record(Recorder::new(name)))
            };
            play::run(&pack, &options, startup.psp, instrument)
        }
        // The test and measuring modes, the usage and its errors live in the cold segment.
        _ => {
            let boot = Boot {
                startup: *startup,
                near: NearLayout::current(),
            };
            segments::call_cold(SERVICE_RUN_MODE, (&raw const boot) as u32);
            panic!("a mode of the cold segment came back")
        }
    }
}
