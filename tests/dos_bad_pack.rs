//! A corrupted pack in the real EXE, run in DOSBox: the game refuses it with a clear message
//! and exit code 4 (`ExitCode::BadPack`), the self-test reports `pack=bad` with the reason in `pack_error` and fails, and
//! nothing hangs (every run is under the harness's timeout).
//!
//! The pack is the far data at the front of the load module, right after the 32-byte MZ
//! header and the load guard, so each corruption is made to the built EXE's bytes: a
//! flipped byte inside the pack, a flipped magic, the pack cut short inside the file (the
//! near image kept whole and the MZ header moved to match), each file then sealed again so
//! that start-up's check of the whole file lets it through to the pack's own checks; and the
//! whole file cut short with its header left as it was (what a broken download gives).

mod common;

use std::time::Duration;

use common::{Report, built};
use magic_rays_tools::dosbox::{self, Cycles, Outcome, Run};
use magic_rays_tools::mz::{self, MzHeader};

/// Exit code of a refused pack (src/dos/exit.rs `ExitCode::BadPack`).
const BAD_PACK: u8 = 4;
/// Exit code of a failed self-test (`ExitCode::SelfTestFailed`).
const SELF_TEST_FAILED: u8 = 5;

/// The built EXE with one byte of the pack XORed with `mask`; `at` counts from the pack's
/// first byte.
fn with_flipped_pack_byte(at: usize, mask: u8) -> Vec<u8> {
    let mut bytes = built().bytes.clone();
    assert!(at < built().pack.len());
    bytes[mz::PACK_AT + at] ^= mask;
    mz::seal(&mut bytes);
    bytes
}

/// The built EXE with the last `paragraphs` paragraphs of its far data removed: the near
/// image moves down with its segment (CS, SS) and the file length shrinks to match, so DOS
/// loads and starts the program as usual and only the pack is short.
fn with_pack_cut_short(paragraphs: u16) -> Vec<u8> {
    let exe = &built().bytes;
    let header = MzHeader::parse(exe).expect("the built EXE has a valid header");
    let near_start = built().code_ranges[0].0;
    let cut = usize::from(paragraphs) * 16;
    assert!(
        near_start - mz::PACK_AT - cut < built().pack.len(),
        "the cut must reach into the pack, not only its padding"
    );
    let moved = MzHeader {
        file_len: header.file_len - cut as u32,
        ss: header.ss - paragraphs,
        ..header
    };
    let code_paragraph = ((near_start - mz::HEADER_LEN - cut) / 16) as u16;
    let guard = mz::load_guard(code_paragraph, built().entry, built().end_marker);
    let mut bytes = moved.to_bytes().to_vec();
    bytes.extend_from_slice(&guard);
    bytes.extend_from_slice(&exe[mz::PACK_AT..near_start - cut]);
    bytes.extend_from_slice(&exe[near_start..]);
    assert_eq!(MzHeader::parse(&bytes), Ok(moved));
    mz::seal(&mut bytes);
    bytes
}

/// Runs `exe` as MAGICRAY.EXE with `args`; a run that does not finish fails the test.
fn run(exe: Vec<u8>, args: &str) -> Outcome {
    let mut run = Run::new("MAGICRAY.EXE", exe, args);
    run.cycles = Cycles::Max;
    run.timeout = Duration::from_secs(60);
    dosbox::run(&run).unwrap_or_else(|error| panic!("MAGICRAY {args}: {error}"))
}

/// The game started without a switch (play) and with `/bench` refuses the pack with
/// `message`; `/selftest` reports it and fails. The three runs go in parallel.
fn refused_everywhere(exe: &[u8], message: &str) {
    let (play, bench, selftest) = std::thread::scope(|scope| {
        let play = scope.spawn(|| run(exe.to_vec(), ""));
        let bench = scope.spawn(|| run(exe.to_vec(), "/bench"));
        let selftest = scope.spawn(|| run(exe.to_vec(), "/selftest"));
        (
            play.join().unwrap(),
            bench.join().unwrap(),
            selftest.join().unwrap(),
        )
    });
    let said = format!("MAGICRAY: {message}");
    for (args, outcome) in [("", &play), ("/bench", &bench)] {
        assert_eq!(
            outcome.exit_code, BAD_PACK,
            "MAGICRAY {args} printed {:?}",
            outcome.stdout
        );
        assert_eq!(outcome.stdout.trim_end(), said, "MAGICRAY {args}");
    }
    assert_eq!(selftest.exit_code, SELF_TEST_FAILED);
    let report_bytes = selftest
        .files
        .get("SELFTEST.TXT")
        .unwrap_or_else(|| panic!("no SELFTEST.TXT; printed {:?}", selftest.stdout));
    let report = Report::parse(report_bytes);
    assert_eq!(report.get("pack"), "bad", "{}", report.text);
    assert_eq!(report.get("pack_error"), message, "{}", report.text);
    assert_eq!(report.get("result"), "fail", "{}", report.text);
}

#[test]
fn a_flipped_byte_inside_the_pack_is_refused_as_corrupt() {
    let middle = built().pack.len() / 2;
    refused_everywhere(
        &with_flipped_pack_byte(middle, 0x40),
        "the pack is corrupt (checksum mismatch)",
    );
}

#[test]
fn a_flipped_magic_is_refused_as_not_a_pack() {
    refused_everywhere(
        &with_flipped_pack_byte(0, 0x20),
        "the data is not a Magic Rays pack (bad magic)",
    );
}

#[test]
fn a_pack_cut_short_inside_the_exe_is_refused_as_truncated() {
    refused_everywhere(&with_pack_cut_short(4), "the pack is truncated");
}

/// Exit code of a program file cut short (`ExitCode::Damaged`).
const DAMAGED: u8 = 9;

#[test]
fn a_program_file_cut_short_at_its_end_says_so() {
    let exe = &built().bytes;
    // Its last bytes hold the marker start-up checks; the header still claims the full length.
    let data = built().sizes.data as usize;
    for cut in [16 + 4, data / 2, data + 1024] {
        let outcome = run(exe[..exe.len() - cut].to_vec(), "");
        assert_eq!(
            outcome.exit_code, DAMAGED,
            "cut by {cut}: {:?}",
            outcome.stdout
        );
        assert_eq!(
            outcome.stdout.trim_end(),
            "MAGICRAY: the program file is damaged or cut short",
            "cut by {cut}"
        );
    }
}

/// The built EXE with section `tag` of its pack changed by `change`, the pack's checksum
/// and the whole file sealed again, so that only what reads the section can tell.
fn with_section_changed(tag: [u8; 4], change: impl Fn(&mut [u8])) -> Vec<u8> {
    let pack = magic_rays::pack::Pack::open(&built().pack[..]).expect("the built pack opens");
    let section = pack
        .sections()
        .iter()
        .find(|section| section.tag == tag)
        .copied()
        .unwrap_or_else(|| panic!("the built pack has a {tag:?} section"));
    let mut bytes = built().bytes.clone();
    let pack_bytes = &mut bytes[mz::PACK_AT..mz::PACK_AT + built().pack.len()];
    let start = section.offset as usize;
    change(&mut pack_bytes[start..start + section.len as usize]);
    magic_rays_tools::input_checks::reseal(pack_bytes);
    mz::seal(&mut bytes);
    bytes
}

#[test]
fn a_section_the_game_reads_zeroed_and_resealed_fails_the_self_test() {
    for tag in [*b"LEVL", *b"SPRT"] {
        let exe = with_section_changed(tag, |section| section.fill(0));
        let outcome = run(exe, "/selftest");
        assert_eq!(
            outcome.exit_code, SELF_TEST_FAILED,
            "{tag:?} zeroed: {}",
            outcome.stdout
        );
        let report = Report::parse(
            outcome
                .files
                .get("SELFTEST.TXT")
                .expect("SELFTEST.TXT written"),
        );
        assert_eq!(report.get("result"), "fail", "{}", report.text);
    }
}

#[test]
fn a_pack_whose_scene_hashes_are_wrong_fails_the_self_test() {
    let exe = with_section_changed(*b"SCNH", |hashes| hashes[0] ^= 1);
    let outcome = run(exe, "/selftest");
    assert_eq!(outcome.exit_code, SELF_TEST_FAILED, "{}", outcome.stdout);
    let report = Report::parse(
        outcome
            .files
            .get("SELFTEST.TXT")
            .expect("SELFTEST.TXT written"),
    );
    assert!(report.get("scenes").contains("differ"), "{}", report.text);
}
