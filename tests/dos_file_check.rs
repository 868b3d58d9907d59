//! The whole program file checked at start, in DOSBox: a copy of the EXE cut at any of 20
//! places spread over it, or with one byte flipped in its header, its pack, either code
//! segment or its data, exits with code 9 (`ExitCode::Damaged`) and says so; the EXE as
//! built runs.
//!
//! The copies run in one DOSBox session, one `MAGICRnn /probe` line each, each writing its
//! exit code to a file of its own. A cut file may leave any of its part unloaded, which the
//! load guard at the front of the load module catches before the program runs; every other
//! damage is caught by the cold segment's check of the file's length and seal. Only the
//! first bytes are out of reach: the header DOS reads and the guard's own code and message
//! (and the header's fields DOS starts the program with, CS:IP and SS:SP); and so is the
//! code that runs before the check's verdict (start-up, the far call, the checker itself):
//! a byte flipped there can crash before it is seen (one in the cold code's middle hangs, one in the
//! main code's last bytes, start-up's, breaks the memory block's resizing),
//! so the places below lie outside it.

mod common;

use std::time::Duration;

use common::built;
use magic_rays_tools::dosbox::{self, Cycles, Outcome, Run};
use magic_rays_tools::mz;

/// Exit code of a damaged program file (`ExitCode::Damaged`).
const DAMAGED: u8 = 9;
/// The first byte a cut may remove: past the header and the load guard's code and message.
const FIRST_CUT: usize = mz::PACK_AT;

/// Runs each copy with `/probe` in one DOSBox session (the intact EXE last) and returns
/// each copy's exit code (`None` for one outside 0..=9, which no test expects) and what it
/// printed.
fn run_copies(copies: &[Vec<u8>]) -> (Vec<(Option<u8>, String)>, Outcome) {
    let mut run = Run::new("MAGICRAY.EXE", built().bytes.clone(), "/probe");
    for (n, copy) in copies.iter().enumerate() {
        run.files.push((format!("MAGICR{n:02}.EXE"), copy.clone()));
        let mut lines = vec![format!("MAGICR{n:02} /probe >OUT{n:02}.TXT")];
        lines.push(format!("IF ERRORLEVEL 10 GOTO X{n}"));
        for code in (0..=9).rev() {
            lines.push(format!("IF ERRORLEVEL {code} GOTO C{n}_{code}"));
        }
        for code in 0..=9 {
            lines.push(format!(":C{n}_{code}"));
            lines.push(format!("ECHO {code} >RC{n:02}.TXT"));
            lines.push(format!("GOTO E{n}"));
        }
        lines.push(format!(":X{n}"));
        lines.push(format!("ECHO other >RC{n:02}.TXT"));
        lines.push(format!(":E{n}"));
        run.before.extend(lines);
    }
    run.cycles = Cycles::Max;
    run.timeout = Duration::from_secs(120);
    let outcome = dosbox::run(&run).unwrap_or_else(|error| panic!("the copies' run: {error}"));
    let text = |name: &str| {
        outcome
            .files
            .get(name)
            .map(|bytes| String::from_utf8_lossy(bytes).trim().to_string())
            .unwrap_or_default()
    };
    let results = (0..copies.len())
        .map(|n| {
            let code = text(&format!("RC{n:02}.TXT")).parse().ok();
            (code, text(&format!("OUT{n:02}.TXT")))
        })
        .collect();
    (results, outcome)
}

/// Checks that every copy, described by `what`, exited with code 9 and its message, and that
/// the intact EXE after them ran.
fn all_damaged(copies: &[(String, Vec<u8>)]) {
    let bytes: Vec<Vec<u8>> = copies.iter().map(|(_, bytes)| bytes.clone()).collect();
    let (results, outcome) = run_copies(&bytes);
    let wrong: Vec<String> = copies
        .iter()
        .zip(&results)
        .filter(|(_, (code, printed))| {
            *code != Some(DAMAGED)
                || printed != "MAGICRAY: the program file is damaged or cut short"
        })
        .map(|((what, _), (code, printed))| format!("{what}: exit {code:?}, printed {printed:?}"))
        .collect();
    assert!(
        wrong.is_empty(),
        "not refused as damaged:\n{}",
        wrong.join("\n")
    );
    assert_eq!(
        outcome.exit_code, 0,
        "the EXE as built: {:?}",
        outcome.stdout
    );
    assert!(outcome.files.contains_key("PROBE.TXT"));
}

#[test]
fn a_file_cut_anywhere_is_refused_as_damaged() {
    let exe = &built().bytes;
    let span = exe.len() - 1 - FIRST_CUT;
    let copies: Vec<(String, Vec<u8>)> = (0..20)
        .map(|i| {
            let length = FIRST_CUT + span * i / 19;
            (format!("cut to {length} bytes"), exe[..length].to_vec())
        })
        .collect();
    all_damaged(&copies);
}

#[test]
fn a_flipped_byte_anywhere_is_refused_as_damaged() {
    let exe = &built().bytes;
    let (main_code, cold_code) = (built().code_ranges[0], built().code_ranges[1]);
    let data_start = mz::paragraph_len(built().menus_data_range.1);
    let menus_code = built().code_ranges[2];
    let places = [
        ("the header's checksum word", 0x12),
        ("the header's overlay number", 0x1A),
        ("the seal", 0x1D),
        ("the guard's message", mz::HEADER_LEN + 0x40),
        ("the pack's header", mz::PACK_AT + 9),
        ("the pack's middle", mz::PACK_AT + built().pack.len() / 2),
        ("the main code's middle", (main_code.0 + main_code.1) / 2),
        (
            "the main code's first quarter",
            main_code.0 + (main_code.1 - main_code.0) / 4,
        ),
        (
            "the cold code's first quarter",
            cold_code.0 + (cold_code.1 - cold_code.0) / 4,
        ),
        (
            "the cold code's third quarter",
            cold_code.0 + (cold_code.1 - cold_code.0) * 3 / 4,
        ),
        ("the menus code's middle", (menus_code.0 + menus_code.1) / 2),
        (
            "the menus image's data block",
            built().menus_data_range.0 + 16,
        ),
        ("the data's start", data_start + 8),
        (
            "the data's middle",
            data_start + built().sizes.data as usize / 2,
        ),
    ];
    let copies: Vec<(String, Vec<u8>)> = places
        .iter()
        .map(|&(what, at)| {
            let mut copy = exe.clone();
            copy[at] ^= 0x08;
            (format!("{what} (byte {at})"), copy)
        })
        .collect();
    all_damaged(&copies);
}
