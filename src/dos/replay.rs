//! `/play FILE`: replays a demo one tic a frame, so that every frame comes out as on the
//! host, and writes `PLAY.TXT`: the hash of every 35th frame, the next level's first frame
//! when the demo finished its level, the speaker at the end, and the final state.
//!
//! It runs in the main image, so it checks the very code a player runs (see
//! [`super::segments`]).

use core::cell::Cell;

use magic_rays::demo::Demo;
use magic_rays::hud;
use magic_rays::pack::ByteSource;
use magic_rays::session::{Outcome, Session};

use super::exit::{ExitCode, fail, pack_failure};
use super::int21::{self, DosError};
use super::play::{DemoBytes, Instruments, Run};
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

/// Bytes of a file [`FileBytes`] keeps in memory at a time.
const FILE_WINDOW: usize = 512;

/// An open file read through DOS as a [`ByteSource`], a window of it at a time: a demo may be
/// longer than any block of memory left (the soak's is over 100 KiB), and a demo is read
/// front to back, so one read of DOS serves 512 tics.
pub struct FileBytes {
    handle: u16,
    len: u32,
    window: Cell<[u8; FILE_WINDOW]>,
    window_start: Cell<u32>,
}

impl FileBytes {
    /// Opens the file `name` (NUL-terminated).
    pub fn open(name: &[u8]) -> Result<Self, DosError> {
        let handle = int21::open_read(name)?;
        let file = Self {
            handle,
            len: int21::seek(handle, 0, true)?,
            window: Cell::new([0; FILE_WINDOW]),
            window_start: Cell::new(u32::MAX),
        };
        Ok(file)
    }

    /// The window holding `offset`, read from the file if it is not the one in memory.
    fn window_at(&self, offset: u32) -> [u8; FILE_WINDOW] {
        let start = offset - offset % FILE_WINDOW as u32;
        if self.window_start.get() != start {
            let mut window = [0u8; FILE_WINDOW];
            if int21::seek(self.handle, start, false).is_ok() {
                let _ = int21::read(self.handle, &mut window);
            }
            self.window.set(window);
            self.window_start.set(start);
        }
        self.window.get()
    }
}

impl ByteSource for FileBytes {
    fn len(&self) -> u32 {
        self.len
    }

    fn read(&self, offset: u32, out: &mut [u8]) {
        for (at, byte) in (offset..).zip(out.iter_mut()) {
            *byte = if at < self.len {
                self.window_at(at)[at as usize % FILE_WINDOW]
            } else {
                0
            };
        }
    }
}
