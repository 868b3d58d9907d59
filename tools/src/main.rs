//! The `tools` command: subcommands for level designers, the build and the tests.
//!
//! Each subcommand lives in the module named for it, with the clap arguments it takes; this
//! file names the subcommands, dispatches, and turns an error into a message and exit code 1.
//! clap answers `--help`, `help COMMAND` and `--version` (exit code 0) and refuses a command
//! line it cannot read with a usage message (exit code 2).
use std::process::ExitCode;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use magic_rays_tools::{art, autopilot, bench, exe, keyplan, music, packer, preview, soak, web};

/// Host tools for Magic Rays: build the game, pack and check maps, preview, run DOSBox.
#[derive(Debug, Parser)]
#[command(name = "tools", version, arg_required_else_help = true)]
struct Tools {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Build target/dos/MAGICRAY.EXE (the game with its packed data)
    Exe,
    /// Build the EXE and start it in DOSBox in a window
    Play(exe::PlayArgs),
    /// Build the EXE and target/web, a page that plays it in the browser; --serve serves it
    Web(web::WebArgs),
    /// Pack maps and textures into a pack file
    Pack(packer::PackArgs),
    /// Check maps and report every problem, with its line and a caret
    Check(packer::CheckArgs),
    /// Compile song scores and report each one's length and first notes, or every problem
    Song(music::SongArgs),
    /// Preview a view of a map with the game's own renderer, as a PNG
    Render(preview::RenderArgs),
    /// Regenerate the default art in tools/assets/, or draw a contact sheet of it
    Art(art::ArtArgs),
    /// Play a level along a route with the autopilot and write the demo
    Demo(autopilot::DemoArgs),
    /// Play a level with a key plan (a person's keys and how long each is held)
    Keys(keyplan::KeysArgs),
    /// Time /bench in DOSBox and count the core's instructions per frame with callgrind
    Bench(bench::BenchArgs),
    /// Play a 100,000-tic demo in DOSBox and compare it with the host
    Soak,
    /// Render the bench path on the host (the workload `bench` runs under callgrind)
    #[command(hide = true)]
    BenchWorkload(bench::WorkloadArgs),
}

fn main() -> ExitCode {
    let matches = Tools::command().get_matches();
    let name = matches.subcommand_name().unwrap_or("tools").to_owned();
    let tools = Tools::from_arg_matches(&matches).unwrap_or_else(|error| error.exit());
    let result = match tools.command {
        Command::Exe => exe::cli_exe(),
        Command::Play(args) => exe::cli_play(args),
        Command::Web(args) => web::cli(args),
        Command::Pack(args) => packer::cli_pack(args),
        Command::Check(args) => packer::cli_check(args),
        Command::Song(args) => music::cli(args),
        Command::Render(args) => preview::cli(args),
        Command::Art(args) => art::cli(args),
        Command::Demo(args) => autopilot::cli(args),
        Command::Keys(args) => keyplan::cli(args),
        Command::Bench(args) => bench::cli(args),
        Command::Soak => soak::cli(),
        Command::BenchWorkload(args) => bench::cli_workload(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("tools {name}: {message}");
            ExitCode::FAILURE
        }
    }
}
