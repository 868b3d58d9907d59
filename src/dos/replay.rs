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
use magic_rays::session::{Outcome, Session};

use super::demo_bytes::{DemoBytes, FileBytes};
use super::exit::{ExitCode, fail, pack_failure};
use super::figures::{TimedemoFigures, WORST_FRAMES};
use super::play::Instruments;
use super::report::{ReportFile, asciiz};
use super::run::Run;
use super::sound;
use super::text::TextBuffer;

/// Frames between two hashes written by `/play`.
pub const PLAY_HASH_INTERVAL: u32 = 35;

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
    totals: [u32; WORST_FRAMES as usize + 1],
    /// The figures so far.
    figures: TimedemoFigures,
}

impl Replay {
    /// Opens the demo file `name` to replay it, reporting in `PLAY.TXT`.
    pub fn open(name: &[u8]) -> Self {
        Self::new(name, b"PLAY.TXT\0", None)
    }

    /// Opens the demo file `name` to replay it timed, reporting in `TIMEDEMO.TXT`.
    pub fn timed(name: &[u8]) -> Self {
        let timing = Timing {
            totals: [0; WORST_FRAMES as usize + 1],
            figures: TimedemoFigures::default(),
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
            let (frame, ring) = (self.frames as usize, timing.totals.len());
            timing.totals[frame % ring] = total;
            if frame >= WORST_FRAMES as usize {
                let before = timing.totals[(frame - WORST_FRAMES as usize) % ring];
                timing.figures.worst = timing.figures.worst.max(total - before);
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
            timing.figures.counts = *clock.counts();
            timing.figures.frames = self.frames;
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
        let figures = self.timing.as_ref().map(|timing| &timing.figures);
        let mut line = TextBuffer::<256>::new();
        line.field(
            b"speaker_at_end",
            if self.speaker_at_end { b"on" } else { b"off" },
        );
        self.report.write(&line);
        self.report.finish(session, figures);
    }
}
