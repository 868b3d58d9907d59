//! The `tools` command: subcommands for level designers, the build and the tests.
//!
//! Each subcommand lives in the module named for it; this file only dispatches and turns an
//! error into a message and a non-zero exit code.
use std::process::ExitCode;

use magic_rays_tools::{art, autopilot, bench, exe, packer, preview, soak};

const USAGE: &str = "usage: tools <command> [args]
  exe                 build target/dos/MAGICRAY.EXE (the game with its packed data)
  play                build the EXE and start it in DOSBox
  pack [options]      pack maps and textures into a pack file
  check MAP...        check maps and report every problem
  render MAP --at X,Y,ANGLE -o view.png
                      preview a view of a map with the game's own renderer
  art                 regenerate the default art in tools/assets/
  demo LEVEL (--route \"STEPS\" | --route-file FILE) -o FILE
                      play level LEVEL along a route with the autopilot, write the demo
  bench [--cycles N|max] [--no-host]
                      build the EXE, time /bench in DOSBox (8000 cycles), and count
                      the core's instructions per frame on the host with callgrind
  soak                play a 100,000-tic demo in DOSBox and compare it with the host";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some((command, rest)) = args.split_first() else {
        eprintln!("{USAGE}");
        return ExitCode::from(2);
    };
    let result = match command.as_str() {
        "exe" => exe::cli_exe(rest),
        "play" => exe::cli_play(rest),
        "pack" => packer::cli_pack(rest),
        "check" => packer::cli_check(rest),
        "render" => preview::cli(rest),
        "art" => art::cli(rest),
        "demo" => autopilot::cli(rest),
        "soak" => soak::cli(rest),
        "bench" => bench::cli(rest),
        "bench-workload" => bench::cli_workload(rest),
        _ => {
            eprintln!("tools: unknown command `{command}`\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("tools {command}: {message}");
            ExitCode::FAILURE
        }
    }
}
