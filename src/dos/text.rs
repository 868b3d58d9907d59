//! Text built in a fixed near buffer: reports, messages, the self-test file.
//!
//! `core::fmt` does the formatting; [`TextBuffer`] collects the bytes without allocation and
//! drops what does not fit (and remembers that it did, so a report can say it was cut).

use core::fmt;

use super::int21;

/// Up to `N` bytes of text.
pub struct TextBuffer<const N: usize> {
    bytes: [u8; N],
    len: usize,
    overflowed: bool,
}

impl<const N: usize> TextBuffer<N> {
    /// An empty buffer.
    pub const fn new() -> Self {
        Self {
            bytes: [0; N],
            len: 0,
            overflowed: false,
        }
    }

    /// The text so far.
    pub fn as_bytes(&self) -> &[u8] {
        &self.bytes[..self.len]
    }

    /// Whether some text did not fit.
    pub const fn overflowed(&self) -> bool {
        self.overflowed
    }

    /// Appends raw bytes.
    pub fn push_bytes(&mut self, bytes: &[u8]) {
        let room = N - self.len;
        let n = bytes.len().min(room);
        self.bytes[self.len..self.len + n].copy_from_slice(&bytes[..n]);
        self.len += n;
        self.overflowed |= n < bytes.len();
    }
}

impl<const N: usize> fmt::Write for TextBuffer<N> {
    fn write_str(&mut self, text: &str) -> fmt::Result {
        self.push_bytes(text.as_bytes());
        Ok(())
    }
}

/// Standard output through DOS: text printed as it is written, `\n` sent as CR LF.
pub struct Console;

impl fmt::Write for Console {
    fn write_str(&mut self, text: &str) -> fmt::Result {
        for line in text.as_bytes().split_inclusive(|&b| b == b'\n') {
            let (body, newline) = match line.split_last() {
                Some((b'\n', body)) => (body, true),
                _ => (line, false),
            };
            int21::write(1, body).map_err(|_| fmt::Error)?;
            if newline {
                int21::write(1, b"\r\n").map_err(|_| fmt::Error)?;
            }
        }
        Ok(())
    }
}
