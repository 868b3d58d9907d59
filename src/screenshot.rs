//! Screenshots: the frame as a standard Windows BMP file, and the files' numbered names.
//!
//! BMP was chosen over PCX because an 8-bit BMP is uncompressed: its header is fixed, every
//! row is the frame's 320 bytes as they are (320 is a multiple of 4, so rows need no
//! padding), and every image viewer opens it. The file, little-endian throughout:
//!
//! ```text
//! 0     "BM", file size u32, reserved u32 (0), pixel data offset u32 (1078)
//! 14    BITMAPINFOHEADER: size u32 (40), width i32 (320), height i32 (200: bottom-up rows),
//!       planes u16 (1), bits per pixel u16 (8), compression u32 (0), image size u32 (64000),
//!       pixels per metre x, y i32 (3780, about 96 dpi), colours used u32 (256),
//!       colours important u32 (0)
//! 54    palette: 256 x [blue, green, red, 0]
//! 1078  pixels: 200 rows of 320 palette indices, the bottom row of the frame first
//! ```
//!
//! Nothing is allocated: [`write_bmp`] builds the header on the stack and asks the caller for
//! one row at a time, so the DOS program can stream rows from far memory to a file through a
//! [`ByteSink`].

use crate::screen::{FRAME_BYTES, HEIGHT, WIDTH};

/// Bytes before the pixels: file header, info header and palette.
pub const BMP_HEADER_LEN: usize = 14 + 40 + 256 * 4;
/// Bytes of a whole screenshot file.
pub const BMP_FILE_LEN: usize = BMP_HEADER_LEN + FRAME_BYTES;
/// The highest screenshot number: names have four digits.
pub const MAX_SHOT_NUMBER: u16 = 9999;

/// Somewhere bytes can be written in order: a DOS file, or a vector in a host test.
pub trait ByteSink {
    /// Why a write failed.
    type Error;

    /// Writes all of `bytes` after what was written before.
    fn write(&mut self, bytes: &[u8]) -> Result<(), Self::Error>;
}

/// The BMP header of a 320x200 frame with `palette` (256 x RGB, 8 bits a channel).
pub fn bmp_header(palette: &[u8; 768]) -> [u8; BMP_HEADER_LEN] {
    let mut header = [0u8; BMP_HEADER_LEN];
    let mut put = |offset: usize, bytes: &[u8]| {
        header[offset..offset + bytes.len()].copy_from_slice(bytes);
    };
    put(0, b"BM");
    put(2, &(BMP_FILE_LEN as u32).to_le_bytes());
    put(10, &(BMP_HEADER_LEN as u32).to_le_bytes());
    put(14, &40u32.to_le_bytes());
    put(18, &(WIDTH as i32).to_le_bytes());
    put(22, &(HEIGHT as i32).to_le_bytes());
    put(26, &1u16.to_le_bytes());
    put(28, &8u16.to_le_bytes());
    put(34, &(FRAME_BYTES as u32).to_le_bytes());
    put(38, &3780i32.to_le_bytes());
    put(42, &3780i32.to_le_bytes());
    put(46, &256u32.to_le_bytes());
    for (index, rgb) in palette.chunks_exact(3).enumerate() {
        put(54 + index * 4, &[rgb[2], rgb[1], rgb[0], 0]);
    }
    header
}

/// Writes a whole BMP file to `sink`: the header for `palette`, then the rows bottom-up,
/// each filled by `read_row(y, row)` with row `y` (0 = top) of the frame.
pub fn write_bmp<K: ByteSink + ?Sized>(
    sink: &mut K,
    palette: &[u8; 768],
    mut read_row: impl FnMut(u16, &mut [u8; WIDTH]),
) -> Result<(), K::Error> {
    sink.write(&bmp_header(palette))?;
    let mut row = [0u8; WIDTH];
    for y in (0..HEIGHT as u16).rev() {
        read_row(y, &mut row);
        sink.write(&row)?;
    }
    Ok(())
}

/// The decimal digit of `number` at `place` (1, 10, 100, ...), as ASCII.
const fn digit(number: u16, place: u16) -> u8 {
    b'0' + (number / place % 10) as u8
}

/// The file name of screenshot `number` (at most [`MAX_SHOT_NUMBER`]; larger numbers are
/// written as it): `SHOT0001.BMP` for 1.
pub const fn shot_name(number: u16) -> [u8; 12] {
    let number = if number > MAX_SHOT_NUMBER {
        MAX_SHOT_NUMBER
    } else {
        number
    };
    [
        b'S',
        b'H',
        b'O',
        b'T',
        digit(number, 1000),
        digit(number, 100),
        digit(number, 10),
        digit(number, 1),
        b'.',
        b'B',
        b'M',
        b'P',
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_have_four_digits() {
        assert_eq!(&shot_name(1), b"SHOT0001.BMP");
        assert_eq!(&shot_name(42), b"SHOT0042.BMP");
        assert_eq!(&shot_name(9999), b"SHOT9999.BMP");
        assert_eq!(&shot_name(12345), b"SHOT9999.BMP");
    }

    #[test]
    fn header_size_fields_agree() {
        let header = bmp_header(&[0; 768]);
        assert_eq!(BMP_HEADER_LEN, 1078);
        assert_eq!(&header[0..2], b"BM");
        assert_eq!(header[2..6], (1078u32 + 64000).to_le_bytes());
        assert_eq!(header[10..14], 1078u32.to_le_bytes());
    }
}
