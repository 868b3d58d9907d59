//! Which emulators the DOS tests run on, asked of the emulators themselves, and the self-test
//! on every emulator this machine has.
//!
//! The DOS tests run on the machine's DOSBox: DOSBox 0.74 where `dosbox` is on PATH, else
//! js-dos's DOSBox in WebAssembly in Node (npm `emulators`, installed from tests/node's
//! lockfile when it is missing); the tests that press keys run on DOSBox-X in Node
//! everywhere. `emulators_used` checks that choice from inside each emulator, with DOS's own
//! `VER`, which tells the three apart, and that each was named when it first ran: plain
//! `cargo test` shows those `emulator:` lines on stderr, one per emulator and test binary.
//! Then `/selftest` passes on each of them, with every scene hashed as the host renders it.

mod common;

use common::{Report, built};
use magic_rays::hash::fnv1a;
use magic_rays_tools::dosbox::{self, Run};
use magic_rays_tools::emulator::{self, Emulator};
use magic_rays_tools::scene_hashes::host_scene_hashes;

/// What `VER` prints on `emulator` (through the machine's DOSBox when `None`).
fn ver(emulator: Option<Emulator>) -> String {
    let run = Run {
        files: Vec::new(),
        ..Run::new("VER", Vec::new(), "")
    };
    let outcome = match emulator {
        Some(emulator) => dosbox::run_on(emulator, &run),
        None => dosbox::run(&run),
    }
    .unwrap_or_else(|error| panic!("VER failed {error}"));
    assert_eq!(outcome.exit_code, 0, "{:?}", outcome.stdout);
    outcome.stdout.trim().to_owned()
}

#[test]
fn emulators_used() {
    let dosbox_on_path = std::env::var_os("PATH").is_some_and(|path| {
        std::env::split_paths(&path).any(|folder| folder.join("dosbox").is_file())
    });
    let expected = if dosbox_on_path {
        Emulator::NativeDosbox
    } else {
        Emulator::DosboxInNode
    };
    let banner = ver(None);
    assert!(
        banner.starts_with(expected.ver_banner()),
        "with `dosbox` {} PATH the DOS tests should run on {}, but VER printed {banner:?}",
        if dosbox_on_path { "on" } else { "not on" },
        expected.name()
    );

    let available = emulator::available();
    assert!(available.contains(&expected) && available.contains(&Emulator::DosboxXInNode));
    for &emulator in &available {
        let banner = ver(Some(emulator));
        assert!(
            banner.starts_with(emulator.ver_banner()),
            "{} printed {banner:?}",
            emulator.name()
        );
    }
    assert_eq!(emulator::used(), available, "each emulator named as it ran");
}

#[test]
fn selftest_passes_on_every_emulator_this_machine_has() {
    let host = host_scene_hashes(&built().pack).expect("the built pack renders its scenes");
    let available = emulator::available();
    let outcomes = std::thread::scope(|scope| {
        let runs: Vec<_> = available
            .iter()
            .map(|&emulator| {
                scope.spawn(move || {
                    let run = Run::new("MAGICRAY.EXE", built().bytes.clone(), "/selftest");
                    dosbox::run_on(emulator, &run)
                        .unwrap_or_else(|error| panic!("/selftest failed {error}"))
                })
            })
            .collect();
        runs.into_iter()
            .map(|run| run.join().expect("the run's thread"))
            .collect::<Vec<_>>()
    });
    for (emulator, outcome) in available.iter().zip(outcomes) {
        let name = emulator.name();
        assert_eq!(outcome.exit_code, 0, "{name}: {:?}", outcome.stdout);
        let report = Report::parse(common::file(&outcome, "SELFTEST.TXT"));
        assert_eq!(report.get("result"), "pass", "{name}:\n{}", report.text);
        assert_eq!(
            report.get("far_checksum"),
            format!("{:08x}", fnv1a(&built().pack)),
            "{name}"
        );
        assert_eq!(report.get("vga"), "present", "{name}");
        assert_eq!(report.scenes.len(), host.len(), "{name}:\n{}", report.text);
        for &(scene, hash) in &host {
            assert_eq!(
                report.scenes.get(scene),
                Some(&hash),
                "{name}: scene {scene}"
            );
        }
    }
}
