//! The program file checked at start, in the cold segment: its length against its MZ header
//! and its seal against its bytes (see `magic_rays::program_file`).
//!
//! DOS 3.0 and later put the program's full path after the environment's strings
//! ([`environment`]): a word (the count of strings after, 1), then the path, ASCIIZ.

use magic_rays::program_file::{FileSum, SEAL_AT, SEAL_LEN};

use super::{environment, int21};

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
    let environment = environment::block(psp)?;
    let at = environment::strings_end(&environment)? + 2; // the count of strings after them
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
