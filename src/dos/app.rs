//! The program's flow: read the command line, check the machine, then do what was asked.

use magic_rays::cli::{self, Command};
use magic_rays::pack::{Pack, PackError};

use super::exit::{ExitCode, exit};
use super::far::FarBlock;
use super::start::Startup;
use super::text::Console;
use super::{bios, int21, selftest};

/// Where DOS keeps the command tail in the PSP: a length byte, then the text.
const COMMAND_TAIL: u32 = 0x80;
/// The oldest DOS this program runs on (for AH=4Ah and AH=48h as used here).
pub const MIN_DOS_MAJOR: u8 = 3;

/// Runs the program; never returns. Built for size (it runs once, and the code segment is
/// the scarce resource: see README.md, "Memory map of the running program").
#[optimize(size)]
pub fn run(startup: &Startup, memory_shrunk: bool) -> ! {
    let mut tail = [0u8; 128];
    // SAFETY: the PSP is the 256-byte block DOS made for this program.
    let psp = unsafe { FarBlock::new(startup.psp, 256) };
    let mut length = [0u8; 1];
    let _ = psp.copy_out(COMMAND_TAIL, &mut length);
    let length = usize::from(length[0]).min(127);
    let _ = psp.copy_out(COMMAND_TAIL + 1, &mut tail[..length]);

    let options = match cli::parse(&tail[..length]) {
        Ok(options) => options,
        Err(error) => {
            report_cli_error(&error);
            Console::print(cli::USAGE.as_bytes());
            exit(ExitCode::Usage)
        }
    };
    if !memory_shrunk {
        fail(
            ExitCode::NoMemory,
            "DOS could not resize the program's memory block",
        );
    }
    if int21::version().0 < MIN_DOS_MAJOR {
        fail(ExitCode::OldDos, "DOS 3.0 or later is needed");
    }
    match options.command {
        Command::Help => {
            Console::print(cli::USAGE.as_bytes());
            exit(ExitCode::Ok)
        }
        Command::Panic => panic!("forced by the /panic switch"),
        Command::Probe => selftest::probe(),
        Command::SelfTest => selftest::run(startup),
        Command::Bench => {
            require_vga();
            let pack = open_pack(startup);
            super::bench::run(&pack)
        }
        Command::Play | Command::Shot => {
            require_vga();
            let pack = open_pack(startup);
            super::play::run(&pack, &options)
        }
    }
}

fn report_cli_error(error: &cli::CliError<'_>) {
    let (what, word): (&[u8], &[u8]) = match error {
        cli::CliError::UnknownSwitch(word) => (b"unknown switch ", word),
        cli::CliError::UnexpectedArgument(word) => (b"unexpected argument ", word),
        cli::CliError::MissingValue(word) => (b"a value is needed after ", word),
        cli::CliError::BadValue(word) => (b"bad value ", word),
        cli::CliError::TwoCommands => (b"give only one switch", b""),
    };
    for part in [b"MAGICRAY: ".as_slice(), what, word, b"\r\n"] {
        let _ = int21::write(1, part);
    }
}

/// Prints `message` and exits with `code`.
pub fn fail(code: ExitCode, message: &str) -> ! {
    for part in [b"MAGICRAY: ".as_slice(), message.as_bytes(), b"\r\n"] {
        let _ = int21::write(1, part);
    }
    exit(code)
}

/// Exits with a message unless a VGA is present.
pub fn require_vga() {
    if !bios::has_vga() {
        fail(ExitCode::NoVga, "a VGA is needed");
    }
}

/// Opens and checks the packed data, or exits with the reason.
pub fn open_pack(startup: &Startup) -> Pack<FarBlock> {
    match Pack::open(startup.far_data) {
        Ok(pack) => pack,
        Err(error) => pack_failure(error),
    }
}

/// Exits with a message for a pack that failed its checks.
pub fn pack_failure(error: PackError) -> ! {
    fail(ExitCode::BadPack, error.message())
}
