//! Digitised effects for the Sound Blaster: the pack's `DIGI` section of 8-bit PCM sounds,
//! one for each [`Effect`], and the arithmetic of playing one by DMA, kept in the core so
//! that the format and the numbers are tested on the host.
//!
//! The tools synthesise the sounds (`tools/src/effects.rs`); the DOS program copies the one
//! to play into a buffer the DMA controller can reach in one transfer and has the DSP play
//! it once (`src/dos/blaster.rs`).
//!
//! # The section's bytes, little-endian
//!
//! ```text
//! 0   count     u16 = Effect::COUNT: one sound for each effect, in Effect::ALL order
//! 2   reserved  u16 = 0
//! 4   entries   count x { offset u32, len u16, rate u16 }: where the sound's bytes start
//!               (from the section's start, past the table), how many (1..=MAX_SOUND_LEN)
//!               and their sample rate in Hz (MIN_RATE..=MAX_RATE)
//! ..  the sounds: unsigned 8-bit mono samples, 0x80 the silence
//! ```
//!
//! # The DMA transfer
//!
//! The 8-bit DMA controller counts its address in 16 bits and takes the top bits from a page
//! register that does not count: a transfer must not cross a 64 KiB physical page. The DOS
//! program allocates a block twice the longest sound and plays from the half that crosses
//! none ([`dma_half`]). The DSP's rate is a time constant, about `256 - 1000000 / rate`
//! ([`time_constant`]).

use crate::pack::{ByteSource, Pack, PackError, TAG_DIGITISED, read_u16, read_u32};
use crate::sound::Effect;

/// Bytes before the entries.
pub const DIGITISED_HEADER_LEN: u32 = 4;
/// Bytes of one entry.
pub const ENTRY_LEN: u32 = 8;
/// The longest sound, in bytes: a multiple of 16, so that the DMA buffer's two halves each
/// start on a paragraph, and at most half of 64 KiB, so that one of them always lies within
/// a 64 KiB page.
pub const MAX_SOUND_LEN: u16 = 0x7FF0;
/// The lowest sample rate a sound may have, in Hz.
pub const MIN_RATE: u16 = 4000;
/// The highest: what the DSP's single-cycle 8-bit mode plays on every Sound Blaster.
pub const MAX_RATE: u16 = 22050;
/// The sample value of silence.
pub const SILENCE: u8 = 0x80;

/// Where a sound lies and how fast it plays.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sound {
    /// Its first byte, from the start of the pack.
    pub offset: u32,
    /// Its bytes: 1..=[`MAX_SOUND_LEN`].
    pub len: u16,
    /// Its sample rate in Hz.
    pub rate: u16,
}

impl Sound {
    /// The sound an entry's bytes describe, in a section that starts `section_offset` bytes
    /// into the pack; not checked (see [`Pack::digitised`]).
    pub fn from_entry(entry: &[u8; ENTRY_LEN as usize], section_offset: u32) -> Self {
        Self {
            offset: section_offset.wrapping_add(read_u32(entry, 0)),
            len: read_u16(entry, 4),
            rate: read_u16(entry, 6),
        }
    }
}

/// Where effect `effect`'s entry is, from the section's start.
pub const fn entry_offset(effect: Effect) -> u32 {
    DIGITISED_HEADER_LEN + ENTRY_LEN * effect as u32
}

impl<S: ByteSource> Pack<S> {
    /// The sound of every effect, checked: the count is [`Effect::COUNT`], each entry's
    /// bytes lie in the section past the table, its length is 1..=[`MAX_SOUND_LEN`] and its
    /// rate [`MIN_RATE`]..=[`MAX_RATE`]. Gives back the section's offset in the pack and the
    /// longest sound's length.
    pub fn digitised(&self) -> Result<(u32, u16), PackError> {
        let section = self.section(TAG_DIGITISED)?;
        let bad = PackError::BadSection(TAG_DIGITISED);
        let mut head = [0u8; DIGITISED_HEADER_LEN as usize];
        self.read_section(section, 0, &mut head)?;
        if usize::from(read_u16(&head, 0)) != Effect::COUNT || read_u16(&head, 2) != 0 {
            return Err(bad);
        }
        let table_end = DIGITISED_HEADER_LEN + ENTRY_LEN * Effect::COUNT as u32;
        let mut longest = 0;
        for effect in Effect::ALL {
            let mut entry = [0u8; ENTRY_LEN as usize];
            self.read_section(section, entry_offset(effect), &mut entry)?;
            let sound = Sound::from_entry(&entry, 0);
            let inside = sound.offset >= table_end
                && sound
                    .offset
                    .checked_add(u32::from(sound.len))
                    .is_some_and(|end| end <= section.len);
            if !inside
                || !(1..=MAX_SOUND_LEN).contains(&sound.len)
                || !(MIN_RATE..=MAX_RATE).contains(&sound.rate)
            {
                return Err(bad);
            }
            longest = longest.max(sound.len);
        }
        Ok((section.offset, longest))
    }

    /// The sound of `effect`, after [`Pack::digitised`] checked them all.
    pub fn digitised_sound(&self, effect: Effect) -> Result<Sound, PackError> {
        let section = self.section(TAG_DIGITISED)?;
        let mut entry = [0u8; ENTRY_LEN as usize];
        self.read_section(section, entry_offset(effect), &mut entry)?;
        Ok(Sound::from_entry(&entry, section.offset))
    }
}

/// The DSP's time constant for `rate` Hz: `256 - 1000000 / rate`, the division rounded to
/// nearest, the DSP playing `1000000 / (256 - constant)` Hz. For a rate of
/// [`MIN_RATE`]..=[`MAX_RATE`].
pub const fn time_constant(rate: u16) -> u8 {
    let rate = rate as u32;
    (256 - (1_000_000 + rate / 2) / rate) as u8
}

/// Of a block at `segment` holding two halves of `half_len` bytes each (a multiple of 16,
/// at most [`MAX_SOUND_LEN`] rounded up), the segment of the half whose bytes lie within
/// one 64 KiB physical page: the first when it does, else the second (the page boundary
/// that the first crosses leaves a whole half after it).
pub const fn dma_half(segment: u16, half_len: u16) -> u16 {
    let start = (segment as u32) << 4;
    let last = start + half_len as u32 - 1;
    if start >> 16 == last >> 16 {
        segment
    } else {
        segment + half_len / 16
    }
}
