//! Report files of the instruments (`PLAY.TXT`, `STATE.TXT`) and DOS file names.
//!
//! A report is an [`AtomicFile`]: it appears under its name only once it is complete, and a
//! write that fails (a full disk) ends the program with [`ExitCode::WriteFailed`] and leaves
//! no partial file.

use magic_rays::session::Session;

use super::exit::{ExitCode, fail};
use super::figures::TimedemoFigures;
use super::int21::AtomicFile;
use super::segments::{self, REPORT_TAIL};
use super::stack;
use super::text::TextBuffer;

/// Copies `name` into `out` with a closing NUL, for DOS.
pub fn asciiz<'a>(name: &[u8], out: &'a mut [u8; 64]) -> &'a [u8] {
    let n = name.len().min(out.len() - 1);
    out[..n].copy_from_slice(&name[..n]);
    out[n] = 0;
    &out[..=n]
}

/// A report file written line by line as the run goes (`PLAY.TXT`, `STATE.TXT`).
pub struct ReportFile(AtomicFile);

impl ReportFile {
    /// Creates the file `name` (NUL-terminated), or exits.
    pub fn create(name: &[u8]) -> Self {
        Self(
            AtomicFile::create(name)
                .unwrap_or_else(|_| fail(ExitCode::WriteFailed, "cannot create a report file")),
        )
    }

    /// Writes a line, or exits.
    pub fn write<const N: usize>(&self, text: &TextBuffer<N>) {
        if self.0.write(text.as_bytes()).is_err() {
            fail(ExitCode::WriteFailed, "cannot write a report file");
        }
    }

    /// Writes the timedemo's `figures` (if any) and the final state of the run, for the host
    /// to compare with its replay (formatted by the cold segment), then
    /// the stack's health, and puts the file in its place.
    pub fn finish(self, session: &Session, figures: Option<&TimedemoFigures>) {
        let mut text = TextBuffer::<REPORT_TAIL>::new();
        segments::format_report(&mut text, session, figures);
        let canary: &[u8] = if stack::canary_intact() {
            b"intact"
        } else {
            b"broken"
        };
        text.field(b"stack_canary", canary);
        text.decimal(b"stack_deepest", stack::deepest_use());
        self.write(&text);
        if self.0.commit().is_err() {
            fail(ExitCode::WriteFailed, "cannot write a report file");
        }
    }
}
