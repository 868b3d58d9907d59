//! `/bench` in DOSBox: it renders the whole bench path and writes a well-formed `BENCH.TXT`.
//!
//! Speed is not checked here (the emulator runs at `cycles=max`, and speed targets belong to
//! the benchmark, `tools bench`); what is checked is that every frame was drawn, that the
//! figures are consistent with each other, and that the last frame on screen is the very one
//! the host core renders for the last camera, so the bench times the real renderer. Nothing
//! here depends on which DOSBox runs it, so it holds on the WebAssembly build in Node too;
//! at the bench's own setting (`core=normal`, `cycles=fixed 8000`) that build writes
//! DOSBox 0.74's `BENCH.TXT` byte for byte (docs/testing.md).

mod common;

use common::{built, file, run_game};
use magic_rays_tools::bench::{self, BenchReport};

#[test]
fn bench_renders_every_frame_and_reports_consistent_figures() {
    let outcome = run_game("/bench", &[]);
    assert_eq!(outcome.exit_code, 0, "output: {}", outcome.stdout);
    let text = String::from_utf8_lossy(file(&outcome, "BENCH.TXT")).into_owned();
    let report = BenchReport::parse(&text).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(report.frames, 256, "{text}");
    assert!(text.contains("tic_hz=70\n"), "{text}");
    assert!(text.ends_with("result=done\n"), "{text}");
    // Each frame rate is the frames of its part over its tics at 70 Hz, to two decimals.
    let expected = |frames: u32, tics: u32| f64::from(frames) * 70.0 / f64::from(tics.max(1));
    assert!(
        (report.fps_total - expected(256, report.tics_total)).abs() < 0.006,
        "{text}"
    );
    for (run, &tics) in report.tics_runs.iter().enumerate() {
        assert!(
            (report.fps_runs[run] - expected(64, tics)).abs() < 0.006,
            "{text}"
        );
    }
    let host = bench::render_path(&built().pack, bench::FRAMES).expect("the host renders");
    assert_eq!(
        report.last_frame_hash, host,
        "the last bench frame in DOS ({:08x}) differs from the host's ({host:08x})",
        report.last_frame_hash
    );
}
