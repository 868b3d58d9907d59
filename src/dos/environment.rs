//! The program's environment, in the cold segment: the `NAME=value` strings DOS gives a
//! program (the PSP's word at 0x2C is their segment), ending with an empty one (a double
//! NUL); DOS 3.0 and later put a word and the program's own path after them.

use super::far::FarBlock;

/// Where the PSP keeps the environment's segment.
const ENVIRONMENT_SEGMENT: u32 = 0x2C;
/// The most bytes DOS gives an environment block.
const ENVIRONMENT_LIMIT: u32 = 0x8000;

/// The environment block of the program whose PSP is at `psp`.
pub fn block(psp: u16) -> Option<FarBlock> {
    // SAFETY: the PSP is the 256-byte block DOS made for this program.
    let psp = unsafe { FarBlock::new(psp, 256) };
    let mut word = [0u8; 2];
    psp.copy_out(ENVIRONMENT_SEGMENT, &mut word).ok()?;
    // SAFETY: the environment is a block DOS made for this program; reading memory up to
    // the block's largest size has no effect even past its end, and every scan stops at the
    // strings' end.
    Some(unsafe { FarBlock::new(u16::from_le_bytes(word), ENVIRONMENT_LIMIT) })
}

/// Where the strings of `environment` end: the offset past their closing empty string.
pub fn strings_end(environment: &FarBlock) -> Option<u32> {
    let mut byte = [0u8; 1];
    let mut previous = 0xFF;
    let mut at = 0;
    // A NUL right after another (or at the very start, an empty block).
    loop {
        environment.copy_out(at, &mut byte).ok()?;
        at += 1;
        if byte[0] == 0 && (previous == 0 || at == 1) {
            return Some(at);
        }
        previous = byte[0];
    }
}

/// Copies the value of the variable `name` (with its `=`, upper case as DOS keeps names;
/// at most 16 bytes) from the environment of `psp` into `value` and returns its length;
/// `None` if it is not set or longer than `value`.
pub fn value(psp: u16, name: &[u8], value: &mut [u8]) -> Option<usize> {
    let environment = block(psp)?;
    let end = strings_end(&environment)?;
    let mut byte = [0u8; 1];
    let mut at = 0;
    while at + 1 < end {
        let start = at;
        loop {
            environment.copy_out(at, &mut byte).ok()?;
            at += 1;
            if byte[0] == 0 {
                break;
            }
        }
        let len = (at - 1 - start) as usize;
        let mut head = [0u8; 16];
        let head = head.get_mut(..name.len())?;
        if len >= name.len() && environment.copy_out(start, head).is_ok() && head == name {
            let found = value.get_mut(..len - name.len())?;
            environment
                .copy_out(start + name.len() as u32, found)
                .ok()?;
            return Some(found.len());
        }
    }
    None
}
