//! `/record FILE` and `/shot`: instruments of the play loop.
//!
//! `/record` creates its file before play starts (a name DOS refuses ends the run at once,
//! with [`ExitCode::WriteFailed`]), keeps the controls of every tic in far memory and writes
//! them as a demo at the end, with the final state in `STATE.TXT`; `/shot` saves the level's
//! first frame as a screenshot.

use magic_rays::cli::Options;
use magic_rays::controls::Controls;
use magic_rays::demo;
use magic_rays::session::{Outcome, Phase, Session};
use magic_rays::things::Difficulty;

use super::exit::{ExitCode, fail};
use super::far::FarBlock;
use super::int21::{self, AtomicFile, DosError};
use super::play::Instruments;
use super::report::{ReportFile, asciiz};
use super::run::Run;
use super::segments;

/// `/record FILE`: plays one level and writes every tic's controls as a demo.
pub struct Recorder {
    recording: Recording,
    file: AtomicFile,
}

impl Recorder {
    /// Creates the file `name` (under its temporary name: see [`AtomicFile`]), or exits, and
    /// takes the far memory for the recording (before the frame takes what DOS has left:
    /// the frame leaves the clipped walls' scalers out when DOS cannot give their memory).
    pub fn new(name: &[u8]) -> Self {
        let mut buffer = [0u8; 64];
        let file = AtomicFile::create(asciiz(name, &mut buffer))
            .unwrap_or_else(|_| fail(ExitCode::WriteFailed, "cannot create the recording"));
        Self {
            recording: Recording {
                block: recording_block(),
                tics: 0,
            },
            file,
        }
    }
}

impl Instruments for Recorder {
    fn start_level(&self, options: &Options<'_>) -> Option<u8> {
        options.level.or(Some(1))
    }

    fn played(&mut self, session: &Session, controls: &Controls, tics: u32) -> bool {
        // Exactly the tics the level played: all of the frame's, or up to the exit.
        let kept = self.recording.push(controls, tics);
        // A demo is one level: the recording ends where the level does, or where its
        // memory does, after 3.9 minutes (the run ends there too; the frame that filled it
        // may have played up to 63 tics more than the demo holds).
        !kept || session.phase() != Phase::Playing
    }

    fn finish(self, session: &Session) {
        let difficulty = session.world.difficulty();
        if self
            .recording
            .write(self.file, session.level(), difficulty)
            .is_err()
        {
            fail(ExitCode::WriteFailed, "cannot write the recording");
        }
        ReportFile::create(b"STATE.TXT\0").finish(session, None);
    }
}

/// `/shot`: the level as it starts, saved as the next free `SHOTnnnn.BMP`.
pub struct FirstShot;

impl Instruments for FirstShot {
    fn start_level(&self, options: &Options<'_>) -> Option<u8> {
        options.level.or(Some(1))
    }

    fn tics(&self, _elapsed: u32) -> u32 {
        // The level as it starts, before anything moves.
        0
    }

    fn shown(&mut self, run: &mut Run<'_>, _outcome: &Outcome) -> bool {
        if segments::write_screenshot(run.frame, run.palette).is_err() {
            fail(ExitCode::WriteFailed, "cannot write the screenshot");
        }
        true
    }
}

/// Paragraphs asked of DOS for a recording: 32 KiB, two bytes a tic, 3.9 minutes. (It was
/// 64 KiB until the Sound Blaster's sounds came into the pack: with the pack, the program
/// and the scalers, a recording's block must leave DOSBox-X's 607 KiB of free conventional
/// memory room for them and the sounds' DMA buffer.)
const RECORDING_PARAGRAPHS: u16 = 0x800;

/// A far block of [`RECORDING_PARAGRAPHS`] from DOS.
fn recording_block() -> FarBlock {
    let segment = int21::allocate(RECORDING_PARAGRAPHS)
        .unwrap_or_else(|_| fail(ExitCode::NoMemory, "not enough memory to record"));
    // SAFETY: DOS just gave this program the block at `segment`.
    unsafe { FarBlock::new(segment, u32::from(RECORDING_PARAGRAPHS) * 16) }
}

/// The controls of every tic, kept in far memory while playing (`/record`).
struct Recording {
    block: FarBlock,
    tics: u32,
}

impl Recording {
    /// Appends `tics` tics of `controls`; `false` if they did not all fit (the block is
    /// full: the recording must end).
    fn push(&mut self, controls: &Controls, tics: u32) -> bool {
        let [byte, actions] = controls.to_bytes();
        let mut run = [byte; 64];
        for pair in run.chunks_exact_mut(2) {
            pair[1] = actions;
        }
        let mut left = tics;
        while left > 0 {
            let n = left.min(run.len() as u32 / demo::TIC_BYTES);
            let offset = demo::HEADER_LEN + demo::TIC_BYTES * self.tics;
            let bytes = &run[..(n * demo::TIC_BYTES) as usize];
            if self.block.copy_in(offset, bytes).is_err() {
                return false;
            }
            self.tics += n;
            left -= n;
        }
        true
    }

    /// Writes the demo (header and tics) to `file` and puts it in its place.
    fn write(&self, file: AtomicFile, level: u8, difficulty: Difficulty) -> Result<(), DosError> {
        let _ = self
            .block
            .copy_in(0, &demo::header(level, difficulty, self.tics));
        let mut chunk = [0u8; 512];
        let mut offset = 0;
        let end = demo::HEADER_LEN + demo::TIC_BYTES * self.tics;
        while offset < end {
            let n = (end - offset).min(chunk.len() as u32) as usize;
            let _ = self.block.copy_out(offset, &mut chunk[..n]);
            file.write(&chunk[..n])?;
            offset += n as u32;
        }
        file.commit()
    }
}
