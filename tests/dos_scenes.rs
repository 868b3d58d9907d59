//! The same pixels in DOS: every named scene rendered by `/selftest` into VGA memory in
//! DOSBox hashes the same as the host core's rendering of it into the mock VGA, with every
//! compiled scaler and again with the whole walls' alone (DOS short of memory), when the
//! walls taller than the view are drawn by the run-length code.

mod common;

use std::time::Duration;

use common::{Report, built, file, run_game};
use magic_rays_tools::dosbox::{self, Cycles, Outcome, Run};
use magic_rays_tools::scene_hashes::host_scene_hashes;

/// Each scene's hash on the host, rendered from the same pack the EXE carries.
fn host_hashes() -> Vec<(&'static str, u32)> {
    host_scene_hashes(&built().pack).expect("the built pack renders its scenes")
}

#[test]
fn every_scene_hashes_the_same_in_dos_as_on_the_host() {
    let outcome = run_game("/selftest", &[]);
    let report = Report::parse(file(&outcome, "SELFTEST.TXT"));
    assert_eq!(report.get("scalers"), "all", "{}", report.text);
    assert_scenes_match_the_host(&report);
}

/// Conventional memory (KiB) kept from the game by `LOADFIX`, tried in turn until one leaves it
/// room for the whole walls' scalers but not for the clipped walls' too: about 100 KiB is
/// left for the scalers (110 KiB all, 45 KiB the whole walls'), so the first usually does.
/// Found for a program of [`PROGRAM_KIB_WHEN_TUNED`]; [`selftest_with_less_memory`] keeps
/// as much more as the built program is smaller, so that the scalers get the same room.
const MEMORY_KEPT_KIB: [u32; 5] = [136, 120, 152, 104, 168];

/// What the program took ([`program_kib`]) when the amounts kept here were found.
const PROGRAM_KIB_WHEN_TUNED: u32 = 466;

/// KiB of conventional memory the built program takes, scalers aside: the PSP, the load
/// module and the bss and stack past it (`min_alloc`), as the README counts them.
fn program_kib() -> u32 {
    let bytes = &built().bytes;
    let header = magic_rays_tools::mz::MzHeader::parse(bytes).expect("the built EXE's header");
    let load_module = bytes.len() as u32 - 16 * u32::from(header.header_paragraphs);
    (256 + load_module + 16 * u32::from(header.min_alloc)) / 1024
}

/// `/selftest` with `kept` KiB of conventional memory kept from it by `LOADFIX`, for a
/// program of [`PROGRAM_KIB_WHEN_TUNED`]: more by as much as the built one is smaller.
fn selftest_with_less_memory(kept: u32) -> Outcome {
    let kept = (kept + PROGRAM_KIB_WHEN_TUNED).saturating_sub(program_kib());
    let mut run = Run::new("MAGICRAY.EXE", built().bytes.clone(), "/selftest");
    run.before = vec![format!("LOADFIX -{kept}")];
    run.cycles = Cycles::Max;
    run.timeout = Duration::from_secs(90);
    dosbox::run(&run).unwrap_or_else(|e| panic!("the self-test's run failed {e}"))
}

#[test]
fn every_scene_hashes_the_same_when_dos_has_room_only_for_the_whole_walls_scalers() {
    let mut tried = Vec::new();
    for kept in MEMORY_KEPT_KIB {
        let outcome = selftest_with_less_memory(kept);
        let Some(bytes) = outcome.files.get("SELFTEST.TXT") else {
            tried.push(format!(
                "{kept} KiB kept: no SELFTEST.TXT, {:?}",
                outcome.stdout
            ));
            continue;
        };
        let report = Report::parse(bytes);
        if report.values.get("scalers").map(String::as_str) == Some("whole") {
            assert_scenes_match_the_host(&report);
            return;
        }
        tried.push(format!(
            "{kept} KiB kept: {:?}",
            report.values.get("scalers")
        ));
    }
    panic!("no memory size left room for the whole walls' scalers alone: {tried:#?}");
}

#[test]
fn the_self_test_without_memory_for_the_frame_exits_as_the_game_does() {
    // More memory kept than above, until DOS still loads the program but has no room left
    // for the whole walls' scalers: then the self-test, like the game, exits with code 6
    // (past that DOS cannot load the program at all).
    let mut tried = Vec::new();
    for kept in (136..=264).step_by(8) {
        let outcome = selftest_with_less_memory(kept);
        if outcome.exit_code == 6 {
            assert!(
                outcome.stdout.contains("not enough memory for the frame"),
                "{:?}",
                outcome.stdout
            );
            return;
        }
        tried.push(format!("{kept} KiB kept: exit {}", outcome.exit_code));
    }
    panic!("no memory size gave exit code 6: {tried:#?}");
}

/// Checks that `/selftest` passed and that each of its scenes hashes as the host's.
fn assert_scenes_match_the_host(report: &Report) {
    assert_eq!(report.get("result"), "pass", "{}", report.text);
    let host = host_hashes();
    assert_eq!(report.scenes.len(), host.len(), "{}", report.text);
    for (name, hash) in host {
        let dos = report
            .scenes
            .get(name)
            .unwrap_or_else(|| panic!("DOS did not render scene {name}:\n{}", report.text));
        assert_eq!(*dos, hash, "scene {name}: DOS {dos:08x}, host {hash:08x}");
    }
    // Different scenes give different frames, so equal hashes are not a coincidence.
    let mut distinct: Vec<u32> = report.scenes.values().copied().collect();
    distinct.sort_unstable();
    distinct.dedup();
    assert_eq!(distinct.len(), report.scenes.len());
}
