//! `/bench`: the benchmark path rendered frame by frame, timed with the PIT, in `BENCH.TXT`.
//!
//! The fixed workload of `shared/bench/` (its map and its 256 cameras, packed into the game)
//! is drawn as in play: the full 320x160 view by the core, the status bar rows below it
//! (filled once, as the game leaves them alone between frames), and every frame presented on
//! screen as in play (a page flip), but without waiting for the vertical retrace, so the
//! figure is the work a frame costs rather than the monitor's 70 Hz.
//!
//! # Timing
//! Time is the timer's tic count: the PIT at 70 Hz (see [`super::timer`]). The loop starts
//! on a tic's edge (it waits for the count to change), and the count is read after the last
//! frame of each run of 64, so each run's time is exact to within one tic: about 1.5% of a
//! run at 70 fps, 0.4% of the whole path. The raw tic counts are written next to the frame
//! rates so that a reader can see that resolution.
//!
//! `BENCH.TXT`, one `key=value` a line: `frames=`, `tic_hz=`, `tics_total=`,
//! `tics_run1=`..`tics_run4=`, `fps_total=`, `fps_run1=`..`fps_run4=` (frames per second
//! with two decimals), then `last_frame_hash=` (FNV-1a of the picture on screen after the
//! last frame, for the tests to compare with the host's rendering) and `result=done`.

use magic_rays::camera::Camera;
use magic_rays::fixed::Fixed;
use magic_rays::game::TICS_PER_SECOND;
use magic_rays::hardware::PageRing;
use magic_rays::map::Map;
use magic_rays::pack::{Pack, PackError};
use magic_rays::scenes::STATUS_BAR_COLOUR;
use magic_rays::screen::{HEIGHT, Screen};
use magic_rays::world::{Art, World};
use magic_rays::{render, view::VIEW_HEIGHT};

use super::exit::{self, ExitCode};
use super::exit::{fail, pack_failure};
use super::far::FarBlock;
use super::scalers::Scalers;
use super::text::TextBuffer;
use super::textures::WallColumns;
use super::vga::{self, BackBuffer};
use super::{int21, timer};

/// Frames in one run of the path (a turn, a corridor, a wall, the pillars).
pub const FRAMES_PER_RUN: usize = 64;
/// Runs in the path.
pub const RUNS: usize = 4;
/// Cameras the bench path must have.
pub const FRAMES: usize = FRAMES_PER_RUN * RUNS;

/// Frames per second times 100 for `frames` frames in `tics` tics (at least one tic).
const fn fps_x100(frames: usize, tics: u32) -> u32 {
    let tics = if tics == 0 { 1 } else { tics };
    (frames as u32 * TICS_PER_SECOND * 100 + tics / 2) / tics
}

/// Every camera of the path, read from the pack before the clock starts.
fn load_cameras(pack: &Pack<FarBlock>) -> Result<[Camera; FRAMES], PackError> {
    let mut cameras = [Camera::default(); FRAMES];
    for (frame, camera) in (0u16..).zip(cameras.iter_mut()) {
        let (x, y, angle) = pack.bench_camera(frame)?;
        *camera = Camera::new(Fixed(x), Fixed(y), angle);
    }
    Ok(cameras)
}

/// Waits for the tic count to change and returns the new count: the start of a fresh tic.
fn next_tic_edge() -> u32 {
    let now = timer::tics();
    loop {
        let tics = timer::tics();
        if tics != now {
            return tics;
        }
    }
}

/// Runs the benchmark, writes `BENCH.TXT` and exits. Built for size: the frames it times are
/// drawn by the stages, which are built as the game builds them.
#[optimize(size)]
pub fn run(pack: &Pack<FarBlock>) -> ! {
    let textures = WallColumns::open(pack).unwrap_or_else(|e| pack_failure(e));
    let mut palette = [0u8; 768];
    pack.palette(&mut palette)
        .unwrap_or_else(|e| pack_failure(e));
    let mut map = Map::empty(1, 1).unwrap_or_else(|_| fail(ExitCode::BadPack, "no map"));
    pack.load_bench_map(&mut map)
        .unwrap_or_else(|e| pack_failure(e));
    let count = pack
        .bench_camera_count()
        .unwrap_or_else(|e| pack_failure(e));
    if usize::from(count) != FRAMES {
        fail(ExitCode::BadPack, "the bench path must have 256 cameras");
    }
    let cameras = load_cameras(pack).unwrap_or_else(|e| pack_failure(e));
    let mut frame = Scalers::generate()
        .map(BackBuffer::new)
        .unwrap_or_else(|_| fail(ExitCode::NoMemory, "not enough memory for the frame"));
    // The bench has walls only: an empty world, drawn by the game's own frame code.
    let world = World::new(Art::NONE);

    frame.enter_mode();
    vga::set_palette(&palette);
    // The status bar's rows, filled once into every page (as the game leaves them alone).
    for _ in 0..PageRing::PAGES {
        frame.fill_rows(VIEW_HEIGHT, HEIGHT as u16, STATUS_BAR_COLOUR);
        frame.flip();
    }
    timer::hook();
    let mut run_tics = [0u32; RUNS];
    let mut run_start = next_tic_edge();
    for (run, tics) in run_tics.iter_mut().enumerate() {
        for camera in &cameras[run * FRAMES_PER_RUN..(run + 1) * FRAMES_PER_RUN] {
            render::draw_world(&mut frame, &map, &world, camera, &textures);
            frame.flip();
        }
        let now = timer::tics();
        *tics = now.wrapping_sub(run_start);
        run_start = now;
    }
    let last_frame_hash = frame.shown_hash();
    exit::restore();

    let total: u32 = run_tics.iter().sum();
    let mut report = TextBuffer::<512>::new();
    report.decimal(b"frames", FRAMES as u32);
    report.decimal(b"tic_hz", TICS_PER_SECOND);
    report.decimal(b"tics_total", total);
    let mut name = *b"tics_run1";
    for (run, &tics) in run_tics.iter().enumerate() {
        name[8] = b'1' + run as u8;
        report.decimal(&name, tics);
    }
    report.hundredths(b"fps_total", fps_x100(FRAMES, total));
    let mut name = *b"fps_run1";
    for (run, &tics) in run_tics.iter().enumerate() {
        name[7] = b'1' + run as u8;
        let fps = fps_x100(FRAMES_PER_RUN, tics);
        report.hundredths(&name, fps);
    }
    report.hex(b"last_frame_hash", last_frame_hash, 8);
    report.field(b"result", b"done");
    if int21::write_file(b"BENCH.TXT\0", report.as_bytes()).is_err() {
        fail(ExitCode::WriteFailed, "cannot write BENCH.TXT");
    }
    exit::exit(ExitCode::Ok)
}
