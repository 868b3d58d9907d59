//! The `tools` command: subcommands for level designers, the build and the tests.
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        _ => {
            eprintln!("usage: tools <exe|play|pack|check|render|art> ...");
            ExitCode::from(2)
        }
    }
}
