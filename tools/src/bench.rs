//! `tools bench`: the renderer's speed on the fixed benchmark path, in DOS and on the host,
//! and the game's own speed over the title demo (the timedemo).
//!
//! The timedemo is what a player gets: `MAGICRAY /timedemo LEVEL1.DEM` plays the title demo
//! (`tools/assets/demos/level1.dem`, made again from its route whenever the levels change)
//! one tic a frame through the play loop, as fast as the emulated machine allows, and writes
//! `TIMEDEMO.TXT` (see [`TimedemoReport`]): frames per second over the whole demo and in its
//! slowest second, and the PIT counts of each stage of the frame, which this module turns
//! into kilocycles per frame.
//!
//! The bench's figures, both on the 256 cameras of `shared/bench/` (packed into the game):
//! - **DOS**: the EXE is built and run with `/bench` on the machine's DOSBox (`core=normal`,
//!   `cycles=fixed 8000`, a 386DX-40): DOSBox 0.74, or where it is missing js-dos's
//!   WebAssembly build in Node, which writes the very same `BENCH.TXT` (docs/testing.md).
//!   The program times itself with the PIT and writes that file; this module reads it and
//!   prints frames per second for the whole path and each run of 64 frames, and kilocycles
//!   per frame (`cycles per ms / fps`: the emulated instructions one frame cost, since the
//!   normal core counts one cycle an instruction).
//! - **Host**: instructions per frame of the core on the same path, counted by
//!   `valgrind --tool=callgrind`. The tools binary renders the path into a mock VGA (the
//!   hidden `tools bench-workload PACK FRAMES` command) once with 256 frames and once with
//!   none; the difference of the two `summary:` totals over 256 is the cost of a frame alone,
//!   without start-up and pack checks. Callgrind counts instructions, not time, so the figure
//!   is the same from run to run. It is only meaningful from a release build
//!   (`cargo run --release -p magic-rays-tools -- bench`), which the output says.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use magic_rays::camera::Camera;
use magic_rays::fixed::Fixed;
use magic_rays::map::Map;
use magic_rays::mock_vga::MockVga;
use magic_rays::pack::{Pack, PackTextures};
use magic_rays::scenes::STATUS_BAR_COLOUR;
use magic_rays::screen::{HEIGHT, Screen};
use magic_rays::{render, view::VIEW_HEIGHT};

use crate::dosbox::{self, Cycles, Run};
use crate::emulator::Emulator;
use crate::{exe, progress};

/// Frames of the bench path, and of one run of it.
pub const FRAMES: u32 = 256;
/// Frames in each of the four runs.
pub const FRAMES_PER_RUN: u32 = 64;
/// The runs of the path, in order (see `shared/bench/README.md`).
pub const RUN_NAMES: [&str; 4] = ["open turn", "corridor", "nose to wall", "pillars"];
/// The emulated speed the figures are quoted at: a 386DX-40.
pub const BENCH_CYCLES: u32 = 8000;

/// What the DOS program wrote to `BENCH.TXT`.
#[derive(Clone, Debug, PartialEq)]
pub struct BenchReport {
    /// Frames rendered.
    pub frames: u32,
    /// Tics (1/70 s) for the whole path.
    pub tics_total: u32,
    /// Tics for each run of 64 frames.
    pub tics_runs: [u32; 4],
    /// Frames per second over the whole path.
    pub fps_total: f64,
    /// Frames per second of each run.
    pub fps_runs: [f64; 4],
    /// FNV-1a of the screen after the last frame.
    pub last_frame_hash: u32,
}

fn value<'a>(text: &'a str, key: &str) -> Result<&'a str, String> {
    text.lines()
        .find_map(|line| line.strip_prefix(key)?.strip_prefix('='))
        .map(str::trim)
        .ok_or_else(|| format!("the report has no `{key}=` line:\n{text}"))
}

fn number<T: std::str::FromStr>(text: &str, key: &str) -> Result<T, String> {
    let raw = value(text, key)?;
    raw.parse()
        .map_err(|_| format!("the report's `{key}={raw}` is not a number"))
}

impl BenchReport {
    /// Parses `BENCH.TXT`; every key must be there, and the runs must add up to the whole.
    pub fn parse(text: &str) -> Result<Self, String> {
        let mut tics_runs = [0; 4];
        let mut fps_runs = [0.0; 4];
        for run in 0..4 {
            tics_runs[run] = number(text, &format!("tics_run{}", run + 1))?;
            fps_runs[run] = number(text, &format!("fps_run{}", run + 1))?;
        }
        let hash = value(text, "last_frame_hash")?;
        let report = Self {
            frames: number(text, "frames")?,
            tics_total: number(text, "tics_total")?,
            tics_runs,
            fps_total: number(text, "fps_total")?,
            fps_runs,
            last_frame_hash: u32::from_str_radix(hash, 16)
                .map_err(|_| format!("BENCH.TXT: `last_frame_hash={hash}` is not hex"))?,
        };
        if report.tics_runs.iter().sum::<u32>() != report.tics_total {
            return Err(format!("BENCH.TXT: the runs' tics do not add up:\n{text}"));
        }
        Ok(report)
    }
}

/// What the DOS program wrote to `TIMEDEMO.TXT`.
#[derive(Clone, Debug, PartialEq)]
pub struct TimedemoReport {
    /// Frames shown.
    pub frames: u32,
    /// Tics (1/70 s) the frames took.
    pub tics: u32,
    /// Frames per second over the whole demo.
    pub fps_total: f64,
    /// Frames per second in the slowest 70 frames in a row.
    pub fps_worst_second: f64,
    /// PIT counts a second.
    pub pit_hz: u32,
    /// PIT counts of all the frames.
    pub pit_total: u64,
    /// PIT counts of each stage, in [`STAGES`] order.
    pub pit_stages: [u64; STAGES.len()],
}

/// The stages of a frame, as `TIMEDEMO.TXT` names them (`pit_NAME`), in the frame's order.
pub const STAGES: [&str; 7] = [
    "update",
    "walls",
    "sprites",
    "weapon",
    "text",
    "status_bar",
    "present",
];

impl TimedemoReport {
    /// Parses `TIMEDEMO.TXT`; the stages must add up to the whole.
    pub fn parse(text: &str) -> Result<Self, String> {
        let mut pit_stages = [0; STAGES.len()];
        for (counts, stage) in pit_stages.iter_mut().zip(STAGES) {
            *counts = number(text, &format!("pit_{stage}"))?;
        }
        let report = Self {
            frames: number(text, "frames")?,
            tics: number(text, "tics")?,
            fps_total: number(text, "fps_total")?,
            fps_worst_second: number(text, "fps_worst_second")?,
            pit_hz: number(text, "pit_hz")?,
            pit_total: number(text, "pit_total")?,
            pit_stages,
        };
        if report.pit_stages.iter().sum::<u64>() != report.pit_total {
            return Err(format!(
                "TIMEDEMO.TXT: the stages do not add up:
{text}"
            ));
        }
        Ok(report)
    }

    /// Kilocycles a frame that `counts` PIT counts over all the frames make, at `cycles` per
    /// emulated millisecond.
    pub fn kilocycles_per_frame(&self, counts: u64, cycles: u32) -> f64 {
        counts as f64 * f64::from(cycles) / f64::from(self.pit_hz) / f64::from(self.frames.max(1))
    }
}

/// Runs `/timedemo` of `exe` (its bytes) on `demo` on the machine's DOSBox at `cycles` and reads
/// `TIMEDEMO.TXT` (and its text, with the frame hashes).
pub fn run_timedemo(
    exe: &[u8],
    demo: &[u8],
    cycles: Cycles,
) -> Result<(TimedemoReport, String), String> {
    let mut run = Run::new("MAGICRAY.EXE", exe.to_vec(), "/timedemo LEVEL1.DEM");
    run.files.push(("LEVEL1.DEM".into(), demo.to_vec()));
    run.cycles = cycles;
    run.timeout = Duration::from_secs(900);
    let outcome = dosbox::run(&run)?;
    if outcome.exit_code != 0 {
        return Err(format!(
            "/timedemo exited with code {}; it printed: {:?}",
            outcome.exit_code, outcome.stdout
        ));
    }
    let bytes = outcome.files.get("TIMEDEMO.TXT").ok_or_else(|| {
        format!(
            "/timedemo wrote no TIMEDEMO.TXT; it printed {:?}",
            outcome.stdout
        )
    })?;
    let text = String::from_utf8_lossy(bytes).into_owned();
    Ok((TimedemoReport::parse(&text)?, text))
}

/// The timedemo's figures as a table: the whole and the slowest second, then kilocycles a
/// frame by stage (when the speed is fixed).
pub fn timedemo_table(report: &TimedemoReport, cycles: Cycles) -> String {
    let mut text = format!(
        "{} frames in {} tics: {:.2} fps over the demo, {:.2} fps in its slowest second\n",
        report.frames, report.tics, report.fps_total, report.fps_worst_second
    );
    if let Cycles::Fixed(n) = cycles {
        text.push_str(&format!("{:<16}{:>9}\n", "stage", "kc/frame"));
        for (stage, &counts) in STAGES.iter().zip(&report.pit_stages) {
            let kilocycles = report.kilocycles_per_frame(counts, n);
            text.push_str(&format!("{stage:<16}{kilocycles:>9.1}\n"));
        }
        let whole = report.kilocycles_per_frame(report.pit_total, n);
        text.push_str(&format!("{:<16}{whole:>9.1}\n", "whole frame"));
    }
    text
}

/// Kilocycles per frame at `cycles` per emulated millisecond and `fps` frames per second.
pub fn kilocycles_per_frame(cycles: u32, fps: f64) -> f64 {
    f64::from(cycles) / fps
}

/// Runs `/bench` of `exe` (its bytes) on the machine's DOSBox at `cycles` and reads
/// `BENCH.TXT`.
pub fn run_dos(exe: &[u8], cycles: Cycles) -> Result<BenchReport, String> {
    let mut run = Run::new("MAGICRAY.EXE", exe.to_vec(), "/bench");
    run.cycles = cycles;
    run.timeout = Duration::from_secs(300);
    let outcome = dosbox::run(&run)?;
    if outcome.exit_code != 0 {
        return Err(format!(
            "/bench exited with code {}; it printed: {:?}",
            outcome.exit_code, outcome.stdout
        ));
    }
    let bytes = outcome
        .files
        .get("BENCH.TXT")
        .ok_or_else(|| format!("/bench wrote no BENCH.TXT; it printed {:?}", outcome.stdout))?;
    BenchReport::parse(&String::from_utf8_lossy(bytes))
}

/// Renders the first `frames` cameras of the bench path of `pack` into a mock VGA as the DOS
/// bench does (status bar filled once, then each frame's view) and returns the frame's hash.
pub fn render_path(pack: &[u8], frames: u32) -> Result<u32, String> {
    let pack = Pack::open(pack).map_err(|e| e.message().to_string())?;
    let textures = PackTextures::new(&pack).map_err(|e| e.message().to_string())?;
    let mut map = Map::empty(1, 1).map_err(|_| "no map".to_string())?;
    pack.load_bench_map(&mut map)
        .map_err(|e| e.message().to_string())?;
    let mut vga = Box::new(MockVga::new());
    vga.fill_rows(VIEW_HEIGHT, HEIGHT as u16, STATUS_BAR_COLOUR);
    let count = pack
        .bench_camera_count()
        .map_err(|e| e.message().to_string())?;
    for frame in 0..frames.min(u32::from(count)) as u16 {
        let (x, y, angle) = pack
            .bench_camera(frame)
            .map_err(|e| e.message().to_string())?;
        let camera = Camera::new(Fixed(x), Fixed(y), angle);
        render::draw_frame(&mut *vga, &map, &camera, &textures);
    }
    Ok(vga.hash())
}

/// The arguments of `tools bench-workload`.
#[derive(Debug, clap::Args)]
pub struct WorkloadArgs {
    /// The pack whose bench path to render
    #[arg(value_name = "PACK")]
    pub pack: PathBuf,
    /// How many of the path's frames to render
    #[arg(value_name = "FRAMES")]
    pub frames: u32,
}

/// `tools bench-workload PACK FRAMES`: the host workload that callgrind counts.
pub fn cli_workload(args: WorkloadArgs) -> Result<(), String> {
    let pack = std::fs::read(&args.pack)
        .map_err(|e| format!("cannot read {}: {e}", args.pack.display()))?;
    println!("{:08x}", render_path(&pack, args.frames)?);
    Ok(())
}

/// The message given when valgrind cannot be started.
pub const MISSING_VALGRIND: &str =
    "valgrind is not installed: install the `valgrind` package for the host figure";

/// The total of a callgrind output file: its `summary:` line (or `totals:`), in Ir.
pub fn callgrind_total(text: &str) -> Option<u64> {
    ["summary:", "totals:"].iter().find_map(|key| {
        text.lines()
            .find_map(|line| line.strip_prefix(key))
            .and_then(|rest| rest.split_whitespace().next())
            .and_then(|n| n.parse().ok())
    })
}

fn callgrind_run(dir: &Path, pack: &Path, frames: u32) -> Result<u64, String> {
    let out = dir.join(format!("callgrind.{frames}.out"));
    let me = std::env::current_exe().map_err(|e| format!("cannot find this program: {e}"))?;
    let status = Command::new("valgrind")
        .arg("--tool=callgrind")
        .arg(format!("--callgrind-out-file={}", out.display()))
        .arg(&me)
        .arg("bench-workload")
        .arg(pack)
        .arg(frames.to_string())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .map_err(|e| match e.kind() {
            std::io::ErrorKind::NotFound => MISSING_VALGRIND.to_string(),
            _ => format!("cannot start valgrind: {e}"),
        })?;
    if !status.success() {
        return Err(format!("valgrind {} bench-workload failed", me.display()));
    }
    let text = std::fs::read_to_string(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    callgrind_total(&text).ok_or_else(|| format!("{} has no summary line", out.display()))
}

/// Instructions per bench frame of the core on the host, by callgrind: the 256-frame run's
/// total minus the 0-frame run's, over 256.
pub fn host_instructions_per_frame(pack: &[u8]) -> Result<u64, String> {
    let dir = dosbox::scratch_dir("bench-host")?;
    let pack_path = dir.join("bench.pack");
    std::fs::write(&pack_path, pack).map_err(|e| e.to_string())?;
    let with_frames = callgrind_run(&dir, &pack_path, FRAMES);
    let without = callgrind_run(&dir, &pack_path, 0);
    let _ = std::fs::remove_dir_all(&dir);
    let (with_frames, without) = (with_frames?, without?);
    Ok(with_frames.saturating_sub(without) / u64::from(FRAMES))
}

/// The DOS figures as a table, at `cycles` per millisecond when fixed.
pub fn table(report: &BenchReport, cycles: Cycles) -> String {
    let kilocycles = |fps: f64| match cycles {
        Cycles::Fixed(n) => format!("{:>8.1}", kilocycles_per_frame(n, fps)),
        Cycles::Max => format!("{:>8}", "-"),
    };
    let mut text = format!(
        "{:<16}{:>7}{:>7}{:>9}{:>9}\n",
        "run", "frames", "tics", "fps", "kc/frame"
    );
    text.push_str(&format!(
        "{:<16}{:>7}{:>7}{:>9.2} {}\n",
        "whole path",
        report.frames,
        report.tics_total,
        report.fps_total,
        kilocycles(report.fps_total)
    ));
    for (run, name) in RUN_NAMES.iter().enumerate() {
        text.push_str(&format!(
            "{:<16}{:>7}{:>7}{:>9.2} {}\n",
            format!("{} {name}", run + 1),
            FRAMES_PER_RUN,
            report.tics_runs[run],
            report.fps_runs[run],
            kilocycles(report.fps_runs[run])
        ));
    }
    text
}

/// The arguments of `tools bench`.
#[derive(Debug, clap::Args)]
pub struct BenchArgs {
    /// The emulated speed, in instructions per emulated millisecond, or `max` [default:
    /// 8000, a 386DX-40]
    #[arg(long, value_name = "N|max", value_parser = parse_cycles)]
    pub cycles: Option<Cycles>,
    /// Leave out the host figure (callgrind's instructions per frame)
    #[arg(long)]
    pub no_host: bool,
}

/// Reads `--cycles`: a number of instructions per millisecond, or `max`.
fn parse_cycles(text: &str) -> Result<Cycles, String> {
    match text {
        "max" => Ok(Cycles::Max),
        number => number
            .parse()
            .map(Cycles::Fixed)
            .map_err(|_| format!("`{number}` is neither a number nor `max`")),
    }
}

/// `tools bench [--cycles N|max] [--no-host]`: build, run `/bench` in DOSBox, print the
/// table, then the host figure (unless `--no-host`), with a bar over those stages on stderr.
pub fn cli(args: BenchArgs) -> Result<(), String> {
    let cycles = args.cycles.unwrap_or(Cycles::Fixed(BENCH_CYCLES));
    let host = !args.no_host;
    let speed = format!("cycles={}", cycles.setting());
    let machine = format!(
        "on {}, core={}, {speed}",
        Emulator::machine_dosbox().name(),
        cycles.core()
    );
    let bar = progress::steps(if host { 4 } else { 3 });
    bar.set_message("building the EXE");
    // Cargo shows its own progress while it builds: the bar stands aside meanwhile.
    let built = bar.suspend(exe::build_exe)?;
    bar.inc(1);
    bar.set_message(format!("DOSBox: /bench at {speed}"));
    bar.suspend(|| println!("{}", built.sizes));
    bar.suspend(|| println!("DOS: /bench {machine}"));
    let report = run_dos(&built.bytes, cycles)?;
    bar.inc(1);
    bar.suspend(|| print!("{}", table(&report, cycles)));
    bar.set_message(format!("DOSBox: /timedemo at {speed}"));
    let demo_path = crate::packer::assets_dir().join("demos/level1.dem");
    let demo = std::fs::read(&demo_path)
        .map_err(|e| format!("cannot read {}: {e}", demo_path.display()))?;
    let (timedemo, _) = run_timedemo(&built.bytes, &demo, cycles)?;
    bar.inc(1);
    bar.suspend(|| {
        println!("DOS: /timedemo of the title demo {machine}");
        print!("{}", timedemo_table(&timedemo, cycles));
    });
    bar.set_message("host: callgrind, twice");
    if host {
        let build = if cfg!(debug_assertions) {
            "debug build: not comparable, use --release"
        } else {
            "release build"
        };
        let figure = host_instructions_per_frame(&built.pack);
        bar.inc(1);
        bar.suspend(|| match figure {
            Ok(ir) => println!(
                "host: {ir} instructions per frame (callgrind Ir, {FRAMES} frames minus none, {build})"
            ),
            Err(message) => println!("host: no figure: {message}"),
        });
    }
    bar.finish_and_clear();
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const SAMPLE: &str = "frames=256\ntic_hz=70\ntics_total=300\ntics_run1=60\ntics_run2=70\n\
        tics_run3=100\ntics_run4=70\nfps_total=59.73\nfps_run1=74.67\nfps_run2=64.00\n\
        fps_run3=44.80\nfps_run4=64.00\nlast_frame_hash=0badf00d\nresult=done\n";

    const TIMEDEMO: &str = "frame 0 hash=12345678\nframes=100\ntics=200\nfps_total=35.00\n\
        fps_worst_second=20.50\npit_hz=1193182\npit_total=3409080\npit_update=9080\n\
        pit_walls=2000000\npit_sprites=1000000\npit_weapon=0\npit_text=200000\npit_status_bar=100000\n\
        pit_present=100000\nlevel=2\n";

    #[test]
    fn parses_a_timedemo_report_and_gives_kilocycles_by_stage() {
        let report = TimedemoReport::parse(TIMEDEMO).unwrap();
        assert_eq!(report.frames, 100);
        assert_eq!(report.pit_stages[1], 2_000_000);
        // 2,000,000 counts over 100 frames at 8000 cycles a millisecond.
        let walls = report.kilocycles_per_frame(report.pit_stages[1], 8000);
        assert!((walls - 134.09).abs() < 0.01, "{walls}");
        let table = timedemo_table(&report, Cycles::Fixed(8000));
        assert!(table.contains("35.00 fps over the demo"), "{table}");
        assert!(table.contains("walls"), "{table}");
        let short = TIMEDEMO.replace("pit_present=100000", "pit_present=1");
        assert!(TimedemoReport::parse(&short).is_err(), "stages must add up");
    }

    #[test]
    fn cycles_are_a_number_or_max() {
        assert_eq!(parse_cycles("max"), Ok(Cycles::Max));
        assert_eq!(parse_cycles("8000"), Ok(Cycles::Fixed(BENCH_CYCLES)));
        assert!(parse_cycles("fast").is_err());
        assert!(parse_cycles("-1").is_err());
    }

    #[test]
    fn parses_a_report() {
        let report = BenchReport::parse(SAMPLE).unwrap();
        assert_eq!(report.frames, 256);
        assert_eq!(report.tics_runs, [60, 70, 100, 70]);
        assert_eq!(report.fps_runs[2], 44.80);
        assert_eq!(report.last_frame_hash, 0x0bad_f00d);
    }

    #[test]
    fn refuses_missing_keys_and_runs_that_do_not_add_up() {
        let missing = SAMPLE.replace("fps_run3=44.80\n", "");
        assert!(
            BenchReport::parse(&missing)
                .unwrap_err()
                .contains("fps_run3")
        );
        let wrong = SAMPLE.replace("tics_total=300", "tics_total=301");
        assert!(BenchReport::parse(&wrong).unwrap_err().contains("add up"));
    }

    #[test]
    fn seventy_fps_at_8000_cycles_is_114_kilocycles() {
        // 8000 cycles a millisecond is 8 000 000 a second; 70 frames share them.
        let kilocycles = kilocycles_per_frame(8000, 70.0);
        assert!((kilocycles - 114.2857).abs() < 1e-3, "{kilocycles}");
    }

    #[test]
    fn reads_the_callgrind_summary() {
        let text = "version: 1\ncmd: x\nevents: Ir\nsummary: 123456\nfl=a\n1 2\ntotals: 123456\n";
        assert_eq!(callgrind_total(text), Some(123_456));
        assert_eq!(callgrind_total("totals: 77\n"), Some(77));
        assert_eq!(callgrind_total("events: Ir\n"), None);
    }
}
