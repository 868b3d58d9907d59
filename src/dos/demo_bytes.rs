//! Where a demo's bytes come from: the pack's attract demo, or a demo file (`/play`) read
//! through DOS a window at a time.

use core::cell::Cell;

use magic_rays::pack::ByteSource;

use super::far::FarBlock;
use super::int21::{self, DosError};

/// The bytes of a demo: the pack's attract demo, or a file given with `/play`. Only one
/// lives at a time, on the play loop's stack, so the file's window is not boxed.
#[expect(
    clippy::large_enum_variant,
    reason = "no heap; one value for the whole run"
)]
pub enum DemoBytes {
    /// The attract demo, in the pack.
    Packed(FarBlock),
    /// A demo file (`/play`).
    File(FileBytes),
}

impl ByteSource for DemoBytes {
    fn len(&self) -> u32 {
        match self {
            Self::Packed(block) => block.len(),
            Self::File(file) => file.len(),
        }
    }

    fn read(&self, offset: u32, out: &mut [u8]) {
        match self {
            Self::Packed(block) => block.read(offset, out),
            Self::File(file) => file.read(offset, out),
        }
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
