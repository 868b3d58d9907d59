//! The program file's own check: where its seal lies and how it is summed.
//!
//! `tools exe` seals MAGICRAY.EXE with a 32-bit sum of the whole file, written into the four
//! bytes of the MZ header past its fixed fields ([`SEAL_AT`]; the header is two paragraphs
//! and has no relocations, so DOS never reads them). At start the DOS program reads its own
//! file, checks its length against the header's and sums it again, the seal's bytes read as
//! zero. The sum is fast on a 386 (one rotate and one add per 32-bit word) and catches any
//! single changed word: each step `state -> state.rotate_left(1) + word` is a bijection of
//! the state for a given word, so two files that differ in one word never meet again.
//!
//! The load module starts with the load guard ([`LOAD_GUARD_PARAGRAPHS`]), a few bytes of
//! code that DOS starts first: it checks that the last bytes of the data were loaded before
//! it jumps to the program, so a file cut anywhere past the guard never runs half a program.

/// Offset in the file of the seal: the first byte past the MZ header's 28 fixed bytes.
pub const SEAL_AT: usize = 0x1C;
/// Bytes of the seal.
pub const SEAL_LEN: usize = 4;
/// The last four bytes of the data image ("MRND"): the load guard checks them, then wipes
/// them.
pub const END_MARKER: u32 = u32::from_le_bytes(*b"MRND");
/// Paragraphs of the load guard, the first part of the load module; the pack follows it.
pub const LOAD_GUARD_PARAGRAPHS: u16 = 8;

/// A running sum of a file's bytes, fed in chunks whose lengths are multiples of four (a
/// last, shorter chunk counts as if padded with zeros).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FileSum(u32);

impl Default for FileSum {
    fn default() -> Self {
        Self::new()
    }
}

impl FileSum {
    /// The sum of no bytes.
    pub const fn new() -> Self {
        Self(0x4D52_4558)
    }

    /// Adds `bytes`, little-endian words of four.
    pub fn update(&mut self, bytes: &[u8]) {
        let mut words = bytes.chunks_exact(4);
        for word in &mut words {
            let word = u32::from_le_bytes([word[0], word[1], word[2], word[3]]);
            self.0 = self.0.rotate_left(1).wrapping_add(word);
        }
        let rest = words.remainder();
        if !rest.is_empty() {
            let mut word = [0u8; 4];
            word[..rest.len()].copy_from_slice(rest);
            self.0 = self.0.rotate_left(1).wrapping_add(u32::from_le_bytes(word));
        }
    }

    /// The sum so far.
    pub const fn finish(&self) -> u32 {
        self.0
    }
}

/// The seal of a whole file: its sum with the seal's own bytes read as zero.
pub fn seal_of(file: &[u8]) -> u32 {
    let mut sum = FileSum::new();
    let seal_end = (SEAL_AT + SEAL_LEN).min(file.len());
    sum.update(&file[..SEAL_AT.min(file.len())]);
    sum.update(&[0; SEAL_LEN][..seal_end.saturating_sub(SEAL_AT)]);
    sum.update(&file[seal_end..]);
    sum.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn any_changed_byte_changes_the_seal_but_the_seal_itself_does_not() {
        let file: [u8; 96] = core::array::from_fn(|i| (i * 7) as u8);
        let seal = seal_of(&file);
        for at in 0..file.len() {
            let mut changed = file;
            changed[at] ^= 0x10;
            let inside_seal = (SEAL_AT..SEAL_AT + SEAL_LEN).contains(&at);
            assert_eq!(seal_of(&changed) == seal, inside_seal, "byte {at}");
        }
    }

    #[test]
    fn chunks_sum_as_the_whole() {
        let file: [u8; 64] = core::array::from_fn(|i| i as u8);
        let mut sum = FileSum::new();
        sum.update(&file[..32]);
        sum.update(&file[32..]);
        let mut whole = FileSum::new();
        whole.update(&file);
        assert_eq!(sum, whole);
    }
}
