//! The program file checked at start, in the cold segment: its length against its MZ header
//! and its seal against its bytes (see `magic_rays::program_file`).
//!
//! DOS 3.0 and later put the program's full path after the environment: the PSP's word at
//! 0x2C is the environment's segment, whose `NAME=value` strings end with an empty one (a
//! double NUL), followed by a word (the count of strings after, 1) and the path, ASCIIZ.

use magic_rays::program_file::{FileSum, SEAL_AT, SEAL_LEN};

use super::far::FarBlock;
use super::int21;

/// Where the PSP keeps the environment's segment.
const ENVIRONMENT_SEGMENT: u32 = 0x2C;
/// The most bytes DOS gives an environment block.
const ENVIRONMENT_LIMIT: u32 = 0x8000;
/// The longest path DOS hands a program (67 bytes in DOS 3, 128 to be generous).
const PATH_LIMIT: usize = 128;
/// Bytes read from the file at a time.
const CHUNK: usize = 1024;
/// DOS counts a file's length in pages of 512 bytes.
const PAGE: u32 = 512;

/// Whether the program file named in the environment of `psp` is whole: as long as its
/// header says and with the seal its bytes sum to. A file that cannot be found or read is
/// not whole.
pub fn program_file_is_intact(psp: u16) -> bool {
    let mut path = [0u8; PATH_LIMIT + 1];
    let Some(end) = program_path(psp, &mut path) else {
        return false;
    };
    let Ok(handle) = int21::open_read(&path[..=end]) else {
        return false;
    };
    let intact = file_is_intact(handle);
    let _ = int21::close(handle);
    intact
}

/// Copies the program's path (ASCIIZ) from the environment of `psp` into `path` and
/// returns where its NUL is; `None` if there is none or it is too long.
fn program_path(psp: u16, path: &mut [u8; PATH_LIMIT + 1]) -> Option<usize> {
    // SAFETY: the PSP is the 256-byte block DOS made for this program.
    let psp = unsafe { FarBlock::new(psp, 256) };
    let mut word = [0u8; 2];
    psp.copy_out(ENVIRONMENT_SEGMENT, &mut word).ok()?;
    // SAFETY: the environment is a block DOS made for this program; reading memory up to
    // the block's largest size has no effect even past its end, and the scan stops at the
    // path's NUL.
    let environment = unsafe { FarBlock::new(u16::from_le_bytes(word), ENVIRONMENT_LIMIT) };
    let mut byte = [0u8; 1];
    let mut previous = 0xFF;
    let mut at = 0;
    // The strings' end: a NUL right after another (or at the very start, an empty block).
    loop {
        environment.copy_out(at, &mut byte).ok()?;
        at += 1;
        if byte[0] == 0 && (previous == 0 || at == 1) {
            break;
        }
        previous = byte[0];
    }
    at += 2; // the count of strings after the environment
    environment.copy_out(at, &mut path[..]).ok()?;
    path.iter().position(|&byte| byte == 0)
}

/// Whether the open file `handle` is as long as its header says and sums to its seal.
fn file_is_intact(handle: u16) -> bool {
    let Ok(length) = int21::seek(handle, 0, true) else {
        return false;
    };
    if int21::seek(handle, 0, false).is_err() {
        return false;
    }
    let mut chunk = [0u8; CHUNK];
    let mut sum = FileSum::new();
    let mut seal = None;
    let mut read = 0;
    loop {
        let Ok(n) = int21::read(handle, &mut chunk) else {
            return false;
        };
        let n = usize::from(n);
        if n == 0 {
            break;
        }
        if read == 0 {
            if n < SEAL_AT + SEAL_LEN || chunk[..2] != *b"MZ" {
                return false;
            }
            let word = |i: usize| u32::from(u16::from_le_bytes([chunk[i], chunk[i + 1]]));
            let (last_page, pages) = (word(2), word(4));
            let claimed = match last_page {
                0 => pages * PAGE,
                _ => pages.saturating_sub(1) * PAGE + last_page,
            };
            if claimed != length {
                return false;
            }
            let stored = &mut chunk[SEAL_AT..SEAL_AT + SEAL_LEN];
            seal = Some(u32::from_le_bytes([
                stored[0], stored[1], stored[2], stored[3],
            ]));
            stored.fill(0);
        }
        sum.update(&chunk[..n]);
        read += n as u32;
    }
    read == length && seal == Some(sum.finish())
}
