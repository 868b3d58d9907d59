//! Text built in a fixed near buffer: reports, messages, the self-test file.
//!
//! [`TextBuffer`] collects bytes without allocation and drops what does not fit (and
//! remembers that it did, so a report can say it was cut). Report lines go through its
//! `key=value` helpers, which format numbers themselves: a `core::fmt` call costs far more
//! code at each call site, and the code segment is the scarcest memory there is.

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

    #[cfg(feature = "cold")]
    /// Whether some text did not fit.
    pub const fn overflowed(&self) -> bool {
        self.overflowed
    }

    /// Appends raw bytes.
    pub fn push_bytes(&mut self, bytes: &[u8]) {
        self.overflowed |= !append(&mut self.bytes, &mut self.len, bytes);
    }

    /// Appends the line `key=value` with `value` in decimal.
    pub fn decimal(&mut self, key: &[u8], value: u32) {
        let mut digits = [0u8; 10];
        self.field(key, magic_rays::hud::decimal(value, 1, &mut digits));
    }

    /// Appends the line `key=N.NN` for a value given in hundredths.
    #[cfg(feature = "cold")]
    pub fn hundredths(&mut self, key: &[u8], hundredths: u32) {
        let mut digits = [0u8; 10];
        let mut fraction = *b".00";
        fraction[1] += (hundredths / 10 % 10) as u8;
        fraction[2] += (hundredths % 10) as u8;
        self.push_bytes(key);
        self.push_bytes(b"=");
        self.push_bytes(magic_rays::hud::decimal(hundredths / 100, 1, &mut digits));
        self.push_bytes(&fraction);
        self.push_bytes(b"\n");
    }

    /// Appends the line `key=value` with `value` in lower-case hexadecimal, `digits` wide.
    pub fn hex(&mut self, key: &[u8], value: u32, digits: usize) {
        let mut text = [0u8; 8];
        self.field(key, hex_digits(value, digits, &mut text));
    }

    /// Appends the line `key=value`.
    pub fn field(&mut self, key: &[u8], value: &[u8]) {
        for part in [key, b"=", value, b"\n"] {
            self.push_bytes(part);
        }
    }
}

/// Copies as much of `bytes` as fits after `len` bytes of `buffer`; false if some did not.
fn append(buffer: &mut [u8], len: &mut usize, bytes: &[u8]) -> bool {
    let n = bytes.len().min(buffer.len() - *len);
    buffer[*len..*len + n].copy_from_slice(&bytes[..n]);
    *len += n;
    n == bytes.len()
}

/// The last `digits` (at most 8) hexadecimal digits of `value`, lower case.
pub fn hex_digits(value: u32, digits: usize, out: &mut [u8; 8]) -> &[u8] {
    let digits = digits.clamp(1, 8);
    for (i, slot) in out[..digits].iter_mut().enumerate() {
        let nibble = (value >> (4 * (digits - 1 - i))) & 0xF;
        *slot = b"0123456789abcdef"[nibble as usize];
    }
    &out[..digits]
}

/// Standard output through DOS: text printed as it is written, `\n` sent as CR LF.
pub struct Console;

impl Console {
    /// Prints `text` (a write error is ignored: there is nowhere to report it).
    pub fn print(text: &[u8]) {
        for line in text.split_inclusive(|&b| b == b'\n') {
            let (body, newline) = match line.split_last() {
                Some((b'\n', body)) => (body, true),
                _ => (line, false),
            };
            let _ = int21::write(1, body);
            if newline {
                let _ = int21::write(1, b"\r\n");
            }
        }
    }
}
