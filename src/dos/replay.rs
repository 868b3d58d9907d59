//! `/play FILE` and `/timedemo FILE`: replay a demo one tic a frame, so that every frame comes
//! out as on the host, and write `PLAY.TXT` (or `TIMEDEMO.TXT`): the hash of every 35th
//! frame, the next level's first frame when the demo finished its level, the speaker at the
//! end, and the final state.
//!
//! A timedemo also times every frame's stages with the PIT ([`StageClock`]) and reports the
//! frames, their PIT counts in all and by stage, the frame rate over the whole demo and in
//! its slowest 70 frames (a second at 70 fps). The hashes are taken between frames with the
//! clock stopped, so they cost the figures nothing.
//!
//! It runs in the main image, so it checks the very code a player runs (see
//! [`super::segments`]).

use magic_rays::demo::Demo;
use magic_rays::hud;
use magic_rays::screen::FrameStage;
use magic_rays::session::{Outcome, Session};

use super::demo_bytes::{DemoBytes, FileBytes};
use super::exit::{ExitCode, fail, pack_failure};
use super::play::{Instruments, Run};
use super::report::{ReportFile, asciiz};
use super::sound;
use super::text::TextBuffer;
use super::timer::{PIT_COUNTS_PER_TIC, PIT_HZ};

/// Frames between two hashes written by `/play`.
pub const PLAY_HASH_INTERVAL: u32 = 35;

/// Frames in the timedemo's slowest stretch: a second at 70 fps.
const WORST_FRAMES: usize = 70;

/// `/play FILE` or `/timedemo FILE`: replays a demo file and reports how it went.
pub struct Replay {
    demo: Demo<DemoBytes>,
    report: ReportFile,
    frames: u32,
    speaker_at_end: bool,
    /// The timedemo's figures, when the replay is timed.
    timing: Option<Timing>,
}

/// What a timedemo keeps while it runs.
struct Timing {
    /// The clock's total after each of the last frames, by frame number modulo the length.
    totals: [u32; WORST_FRAMES + 1],
    /// The most PIT counts any [`WORST_FRAMES`] frames in a row took.
    worst: u32,
    /// The stages' counts at the end of the demo.
    counts: [u32; FrameStage::COUNT],
}

impl Replay {
    /// Opens the demo file `name` to replay it, reporting in `PLAY.TXT`.
    pub fn open(name: &[u8]) -> Self {
        Self::new(name, b"PLAY.TXT\0", None)
    }

    /// Opens the demo file `name` to replay it timed, reporting in `TIMEDEMO.TXT`.
    pub fn timed(name: &[u8]) -> Self {
        let timing = Timing {
            totals: [0; WORST_FRAMES + 1],
            worst: 0,
            counts: [0; FrameStage::COUNT],
        };
        Self::new(name, b"TIMEDEMO.TXT\0", Some(timing))
    }

    fn new(name: &[u8], report: &[u8], timing: Option<Timing>) -> Self {
        let mut buffer = [0u8; 64];
        let file = FileBytes::open(asciiz(name, &mut buffer))
            .unwrap_or_else(|_| fail(ExitCode::Usage, "cannot read the demo file"));
        let demo = Demo::open(DemoBytes::File(file))
            .unwrap_or_else(|e| fail(ExitCode::Usage, e.message()));
        Self {
            demo,
            report: ReportFile::create(report),
            frames: 0,
            speaker_at_end: false,
            timing,
        }
    }
}

impl Instruments for Replay {
    fn replay(&self) -> Option<&Demo<DemoBytes>> {
        Some(&self.demo)
    }

    fn tics(&self, _elapsed: u32) -> u32 {
        1
    }

    fn starting(&mut self, run: &mut Run<'_>) {
        if self.timing.is_some() {
            run.frame.time_stages();
        }
    }

    fn shown(&mut self, run: &mut Run<'_>, outcome: &Outcome) -> bool {
        if let (Some(timing), Some(clock)) = (&mut self.timing, run.frame.stage_clock()) {
            let total = clock.total();
            let frame = self.frames as usize;
            timing.totals[frame % (WORST_FRAMES + 1)] = total;
            if frame >= WORST_FRAMES {
                let before = timing.totals[(frame - WORST_FRAMES) % (WORST_FRAMES + 1)];
                timing.worst = timing.worst.max(total - before);
            }
        }
        if self.frames.is_multiple_of(PLAY_HASH_INTERVAL) {
            let mut line = TextBuffer::<256>::new();
            let mut digits = [0u8; 10];
            line.push_bytes(b"frame ");
            line.push_bytes(hud::decimal(self.frames, 1, &mut digits));
            line.hex(b" hash", run.frame.shown_hash(), 8);
            self.report.write(&line);
        }
        if let Some(clock) = run.frame.stage_clock() {
            clock.skip();
        }
        self.frames += 1;
        outcome.demo_finished
    }

    fn ended(&mut self, run: &mut Run<'_>) {
        if let (Some(timing), Some(clock)) = (&mut self.timing, run.frame.stage_clock()) {
            timing.counts = *clock.counts();
        }
        if run.next_level().unwrap_or_else(|e| pack_failure(e)) {
            run.draw();
            hud::draw_status_bar(run.frame, &run.session.status(), run.art);
            run.frame.flip();
            let mut line = TextBuffer::<256>::new();
            line.hex(b"next_level_hash", run.frame.shown_hash(), 8);
            self.report.write(&line);
        }
        self.speaker_at_end = sound::is_sounding();
    }

    fn finish(self, session: &Session) {
        if let Some(timing) = &self.timing {
            self.report.write(&timing.report(self.frames));
        }
        let mut line = TextBuffer::<256>::new();
        line.field(
            b"speaker_at_end",
            if self.speaker_at_end { b"on" } else { b"off" },
        );
        self.report.write(&line);
        self.report.finish(session);
    }
}

impl Timing {
    /// The timedemo's figures for `frames` frames: `frames`, `tics`, `fps_total`,
    /// `fps_worst_second` and each stage's PIT counts (`pit_update`, ...), with `pit_hz`.
    fn report(&self, frames: u32) -> TextBuffer<256> {
        let mut text = TextBuffer::<256>::new();
        let total: u32 = self.counts.iter().sum();
        // Frames a second, in hundredths, for `frames` frames in `counts` PIT counts (from
        // the counts a frame, which keeps to 32 bits: a frame is over 1,000 counts).
        let rate = |frames: u32, counts: u32| PIT_HZ * 100 / (counts / frames.max(1)).max(1);
        text.decimal(b"frames", frames);
        text.decimal(b"tics", total / PIT_COUNTS_PER_TIC);
        text.hundredths(b"fps_total", rate(frames, total));
        let worst = if frames as usize > WORST_FRAMES {
            rate(WORST_FRAMES as u32, self.worst)
        } else {
            rate(frames, total)
        };
        text.hundredths(b"fps_worst_second", worst);
        text.decimal(b"pit_hz", PIT_HZ);
        text.decimal(b"pit_total", total);
        for (stage, &counts) in FrameStage::ALL.iter().zip(&self.counts) {
            text.push_bytes(b"pit_");
            text.decimal(stage.name(), counts);
        }
        text
    }
}
