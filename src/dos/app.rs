//! The main image's flow: read the command line, check the machine, then play, or hand
//! whatever else the command line asks for to the cold segment (see [`super::segments`]).

use magic_rays::cli::{self, Command};

use super::exit::{ExitCode, fail, open_pack, require_vga};
use super::int21::{self, MIN_DOS_MAJOR};
use super::play;
use super::replay::Replay;
use super::segments::{self, Boot, NearLayout, SERVICE_RUN_MODE, Startup};

/// Runs the program; never returns. Built for size (it runs once, and the code segment is
/// the scarce resource: see README.md, "Memory map of the running program").
#[optimize(size)]
pub fn run(startup: &Startup, memory_shrunk: bool) -> ! {
    let (tail, length) = startup.command_tail();
    let options = cli::parse(&tail[..length]);
    if !memory_shrunk {
        fail(
            ExitCode::NoMemory,
            "DOS could not resize the program's memory block",
        );
    }
    if int21::version().0 < MIN_DOS_MAJOR {
        fail(ExitCode::OldDos, "DOS 3.0 or later is needed");
    }
    match options {
        Ok(options) if options.command == Command::Play && options.record.is_none() => {
            require_vga();
            let pack = open_pack(startup);
            play::run(&pack, &options, options.play.map(Replay::open))
        }
        // The test and measuring modes, `/record`, `/shot`, the usage and its errors live
        // in the cold segment.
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
