//! `/play FILE`: replays a demo one tic a frame, so that every frame comes out as on the
//! host, and writes `PLAY.TXT`: the hash of every 35th frame, the next level's first frame
//! when the demo finished its level, the speaker at the end, and the final state.
//!
//! It runs in the main image, so it checks the very code a player runs (see
//! [`super::segments`]).

use magic_rays::demo::Demo;
use magic_rays::hud;
use magic_rays::session::{Outcome, Session};

use super::demo_bytes::{DemoBytes, FileBytes};
use super::exit::{ExitCode, fail, pack_failure};
use super::play::{Instruments, Run};
use super::report::{ReportFile, asciiz};
use super::sound;
use super::text::TextBuffer;

/// Frames between two hashes written by `/play`.
pub const PLAY_HASH_INTERVAL: u32 = 35;

/// `/play FILE`: replays a demo file and reports how it went in `PLAY.TXT`.
pub struct Replay {
    demo: Demo<DemoBytes>,
    report: ReportFile,
    frames: u32,
    speaker_at_end: bool,
}

impl Replay {
    /// Opens the demo file `name` and creates `PLAY.TXT`.
    pub fn open(name: &[u8]) -> Self {
        let mut buffer = [0u8; 64];
        let file = FileBytes::open(asciiz(name, &mut buffer))
            .unwrap_or_else(|_| fail(ExitCode::Usage, "cannot read the demo file"));
        let demo = Demo::open(DemoBytes::File(file))
            .unwrap_or_else(|e| fail(ExitCode::Usage, e.message()));
        Self {
            demo,
            report: ReportFile::create(b"PLAY.TXT\0"),
            frames: 0,
            speaker_at_end: false,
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

    fn shown(&mut self, run: &mut Run<'_>, outcome: &Outcome) -> bool {
        if self.frames.is_multiple_of(PLAY_HASH_INTERVAL) {
            let mut line = TextBuffer::<256>::new();
            let mut digits = [0u8; 10];
            line.push_bytes(b"frame ");
            line.push_bytes(hud::decimal(self.frames, 1, &mut digits));
            line.hex(b" hash", run.frame.shown_hash(), 8);
            self.report.write(&line);
        }
        self.frames += 1;
        outcome.demo_finished
    }

    fn ended(&mut self, run: &mut Run<'_>) {
        if run.next_level().unwrap_or_else(|e| pack_failure(e)) {
            run.draw();
            hud::draw_status_bar(&mut run.frame, &run.session.status(), &run.art);
            run.frame.flip();
            let mut line = TextBuffer::<256>::new();
            line.hex(b"next_level_hash", run.frame.shown_hash(), 8);
            self.report.write(&line);
        }
        self.speaker_at_end = sound::is_sounding();
    }

    fn finish(self, session: &Session) {
        let mut line = TextBuffer::<256>::new();
        line.field(
            b"speaker_at_end",
            if self.speaker_at_end { b"on" } else { b"off" },
        );
        self.report.write(&line);
        self.report.finish(session);
    }
}
