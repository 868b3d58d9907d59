//! Screenshots (F12, `/shot`): the picture on screen written to the next free
//! `SHOTnnnn.BMP` in the current directory.
//!
//! The file format is the core's ([`magic_rays::screenshot`]); this module finds a free name
//! by trying to open each in turn (AH=3Dh: "file not found" means free), then streams the
//! header and the rows, bottom row first, read back from VGA memory through a 320-byte near
//! buffer: the file holds exactly what the player saw. It is an [`AtomicFile`]: a full disk
//! leaves no partial picture.

use core::sync::atomic::{AtomicU16, Ordering};

use magic_rays::screen::WIDTH;
use magic_rays::screenshot::{ByteSink, MAX_SHOT_NUMBER, shot_name, write_bmp};

use super::int21::{self, AtomicFile, DosError, FILE_NOT_FOUND};
use super::vga::BackBuffer;

/// The error reported when every name up to [`MAX_SHOT_NUMBER`] is taken: "file exists".
const NO_FREE_NAME: DosError = DosError(0x50);

/// The first number worth trying next time: numbers below it were taken.
static NEXT_NUMBER: AtomicU16 = AtomicU16::new(1);

/// The file being written, as a [`ByteSink`].
struct ShotFile(AtomicFile);

impl ByteSink for ShotFile {
    type Error = DosError;

    fn write(&mut self, bytes: &[u8]) -> Result<(), DosError> {
        self.0.write(bytes)
    }
}

/// The NUL-terminated name of screenshot `number`.
fn file_name(number: u16) -> [u8; 13] {
    let mut name = [0u8; 13];
    name[..12].copy_from_slice(&shot_name(number));
    name
}

/// The lowest free screenshot number from [`NEXT_NUMBER`] on.
fn free_number() -> Result<u16, DosError> {
    for number in NEXT_NUMBER.load(Ordering::Relaxed)..=MAX_SHOT_NUMBER {
        match int21::open_read(&file_name(number)) {
            Ok(handle) => int21::close(handle)?,
            Err(FILE_NOT_FOUND) => return Ok(number),
            Err(error) => return Err(error),
        }
    }
    Err(NO_FREE_NAME)
}

/// Writes the picture on screen with `palette` (256 x RGB, 8 bits a channel) to the next
/// free `SHOTnnnn.BMP` and returns its number.
pub fn write_screenshot(frame: &BackBuffer, palette: &[u8; 768]) -> Result<u16, DosError> {
    let number = free_number()?;
    let mut file = ShotFile(AtomicFile::create(&file_name(number))?);
    write_bmp(&mut file, palette, |y, row: &mut [u8; WIDTH]| {
        frame.shown_row(y, row);
    })?;
    file.0.commit()?;
    NEXT_NUMBER.store(number + 1, Ordering::Relaxed);
    Ok(number)
}
