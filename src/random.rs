//! The game's dice: a fixed table of 256 pseudo-random bytes walked by an index.
//!
//! Every chance the rules take (a guard's reaction time, whether a shot hits, how much it
//! hurts) reads the next byte of one table, as Wolfenstein 3D did. The table is the same on
//! every machine and the index is part of the game state, so a demo (one controls byte a tic)
//! gives the same shots and the same wounds on the host and in DOS, every time.
//!
//! The bytes are this project's own: the top byte of a 32-bit xorshift generator
//! (shifts 13, 17, 5) from a fixed seed, computed at compile time.

/// The table's bytes.
pub const TABLE: [u8; 256] = table();

/// The generator's seed: any non-zero word gives a table; this one is fixed forever, since
/// recorded demos depend on it.
const SEED: u32 = 0x4D52_4159;

const fn table() -> [u8; 256] {
    let mut bytes = [0u8; 256];
    let mut state = SEED;
    let mut index = 0;
    while index < bytes.len() {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        bytes[index] = (state >> 24) as u8;
        index += 1;
    }
    bytes
}

/// Where the game is in the table.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Dice {
    index: u8,
}

impl Dice {
    /// At the table's start, as every level starts.
    pub const fn new() -> Self {
        Self { index: 0 }
    }

    /// Where it is in the table: the index of the last byte rolled (0 before the first).
    pub const fn place(&self) -> u8 {
        self.index
    }

    /// The dice at `place` ([`Dice::place`]), as a saved game brings them back.
    pub const fn at(place: u8) -> Self {
        Self { index: place }
    }

    /// The next byte, 0..=255.
    pub const fn roll(&mut self) -> u8 {
        self.index = self.index.wrapping_add(1);
        TABLE[self.index as usize]
    }
}
