//! Demos: the controls of every tic of a run, so that the same run comes out again.
//!
//! A demo is the start level and two [`Controls`] bytes per tic (see
//! [`Controls::to_bytes`]). The game's update is a pure function of the state and one tic's
//! controls, so replaying the bytes from the level's start reproduces the run exactly, tic for
//! tic, on the host and in DOS alike. The file, little-endian:
//!
//! ```text
//! 0   magic     b"MRDM"
//! 4   version   u8 (VERSION)
//! 5   level     u8, 1-based
//! 6   difficulty u8, 0 (easy) to 3 (hardest): the game the demo was played at
//! 7   reserved  u8, zero
//! 8   tics      u32
//! 12  controls  tics x 2 bytes
//! ```

use crate::controls::Controls;
use crate::pack::{ByteSource, Pack, PackError, SectionBytes, TAG_DEMO, read_u32};
use crate::things::Difficulty;

/// The first four bytes of a demo.
pub const MAGIC: [u8; 4] = *b"MRDM";
/// The demo format this build reads and writes.
pub const VERSION: u8 = 2;
/// Bytes of one tic's controls.
pub const TIC_BYTES: u32 = 2;
/// Bytes before the controls.
pub const HEADER_LEN: u32 = 12;

/// Why bytes are not a demo this build can play.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DemoError {
    /// Shorter than its header or than the tics it claims.
    Truncated,
    /// Not a demo, or another version of the format.
    BadHeader,
}

impl DemoError {
    /// A one-line explanation.
    pub const fn message(&self) -> &'static str {
        match self {
            Self::Truncated => "the demo is truncated",
            Self::BadHeader => "the file is not a Magic Rays demo of this version",
        }
    }
}

/// The header of a demo of `tics` tics played from the start of `level` at `difficulty`.
pub const fn header(level: u8, difficulty: Difficulty, tics: u32) -> [u8; HEADER_LEN as usize] {
    let t = tics.to_le_bytes();
    let d = difficulty as u8;
    [
        MAGIC[0], MAGIC[1], MAGIC[2], MAGIC[3], VERSION, level, d, 0, t[0], t[1], t[2], t[3],
    ]
}

/// A checked demo over some bytes.
pub struct Demo<S: ByteSource> {
    source: S,
    level: u8,
    difficulty: Difficulty,
    tics: u32,
}

impl<S: ByteSource> Demo<S> {
    /// Checks the header and the length.
    pub fn open(source: S) -> Result<Self, DemoError> {
        let mut head = [0u8; HEADER_LEN as usize];
        if source.len() < HEADER_LEN {
            return Err(DemoError::Truncated);
        }
        source.read(0, &mut head);
        let difficulty = Difficulty::from_code(head[6]);
        if head[0..4] != MAGIC || head[4] != VERSION || head[5] == 0 || head[7] != 0 {
            return Err(DemoError::BadHeader);
        }
        let Some(difficulty) = difficulty else {
            return Err(DemoError::BadHeader);
        };
        let tics = read_u32(&head, 8);
        if u64::from(source.len()) < u64::from(HEADER_LEN) + u64::from(TIC_BYTES) * u64::from(tics)
        {
            return Err(DemoError::Truncated);
        }
        Ok(Self {
            source,
            level: head[5],
            difficulty,
            tics,
        })
    }

    /// The level the demo starts on (1-based).
    pub const fn level(&self) -> u8 {
        self.level
    }

    /// The difficulty it was played at.
    pub const fn difficulty(&self) -> Difficulty {
        self.difficulty
    }

    /// How many tics it holds.
    pub const fn tics(&self) -> u32 {
        self.tics
    }

    /// The controls of tic `tic` (0-based); past the end, none held.
    pub fn controls(&self, tic: u32) -> Controls {
        if tic >= self.tics {
            return Controls::default();
        }
        let mut bytes = [0u8; TIC_BYTES as usize];
        self.source.read(HEADER_LEN + TIC_BYTES * tic, &mut bytes);
        Controls::from_bytes(bytes)
    }
}

/// The `DEMO` section is opened here, by the module that knows what its bytes mean; the
/// pack only finds the section.
impl<S: ByteSource + ?Sized> Pack<S> {
    /// The attract demo (`DEMO`), with its header checked and its level one of the pack's.
    pub fn demo(&self) -> Result<Demo<SectionBytes<'_, S>>, PackError> {
        let section = self.section(TAG_DEMO)?;
        let demo =
            Demo::open(self.section_bytes(section)).map_err(|_| PackError::BadSection(TAG_DEMO))?;
        if u16::from(demo.level()) > self.level_count() {
            return Err(PackError::BadSection(TAG_DEMO));
        }
        Ok(demo)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn demo_bytes(level: u8, controls: &[Controls]) -> [u8; 32] {
        let mut bytes = [0u8; 32];
        let difficulty = Difficulty::Hard;
        bytes[..12].copy_from_slice(&header(level, difficulty, controls.len() as u32));
        for (tic, controls) in controls.iter().enumerate() {
            bytes[12 + 2 * tic..14 + 2 * tic].copy_from_slice(&controls.to_bytes());
        }
        bytes
    }

    #[test]
    fn a_demo_reads_back_its_tics() {
        let forward = Controls {
            forward: true,
            ..Controls::default()
        };
        let firing = Controls {
            fire: true,
            weapon: 3,
            ..Controls::default()
        };
        let bytes = demo_bytes(2, &[forward, Controls::default(), firing]);
        let demo = Demo::open(&bytes[..]).unwrap();
        assert_eq!(demo.level(), 2);
        assert_eq!(demo.difficulty(), Difficulty::Hard);
        assert_eq!(demo.tics(), 3);
        assert_eq!(demo.controls(0), forward);
        assert_eq!(demo.controls(1), Controls::default());
        assert_eq!(demo.controls(2), firing);
        assert_eq!(
            demo.controls(3),
            Controls::default(),
            "past the end: nothing held"
        );
    }

    #[test]
    fn bad_demos_are_refused() {
        let bytes = demo_bytes(1, &[Controls::default(); 4]);
        assert!(Demo::open(&bytes[..19]).is_err(), "4 tics are 8 bytes");
        assert!(Demo::open(&bytes[..20]).is_ok());
        assert_eq!(Demo::open(&bytes[..8]).err(), Some(DemoError::Truncated));
        let mut claims_more = bytes;
        claims_more[8] = 200;
        assert_eq!(
            Demo::open(&claims_more[..]).err(),
            Some(DemoError::Truncated)
        );
        let mut bad_magic = bytes;
        bad_magic[0] = b'X';
        assert_eq!(Demo::open(&bad_magic[..]).err(), Some(DemoError::BadHeader));
        let mut no_difficulty = bytes;
        no_difficulty[6] = 4;
        assert_eq!(
            Demo::open(&no_difficulty[..]).err(),
            Some(DemoError::BadHeader)
        );
        let mut level_zero = bytes;
        level_zero[5] = 0;
        assert_eq!(
            Demo::open(&level_zero[..]).err(),
            Some(DemoError::BadHeader)
        );
    }
}
