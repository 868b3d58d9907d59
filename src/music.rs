//! AdLib music: songs as streams of OPL register writes, and the player the timer interrupt
//! steps, kept in the core so the format and the timing are tested on the host.
//!
//! A song is what the OPL2 is told, in order, each write followed by how long to wait before
//! the next one, in ticks of the 700 Hz timer
//! ([`MUSIC_TICKS_PER_SECOND`](crate::hardware::MUSIC_TICKS_PER_SECOND)), as Wolfenstein 3D
//! stored its music. The tools compile the scores of `tools/assets/music/` into it
//! (`tools/src/music.rs`); the pack's `MUSC` section holds the songs (see [`crate::pack`]),
//! the title's first, then one for each level.
//!
//! # A song's bytes, little-endian
//!
//! ```text
//! 0   event_count  u16, 1..=MAX_SONG_EVENTS
//! 2   loop_from    u16, below event_count: the event the song goes on from after its last
//! 4   loop_ticks   u32, above 0: the delays of events loop_from..event_count added up, the
//!                  length of the part that repeats
//! 8   events       event_count x { register u8, value u8, delay u16 }; the record ends here
//! ```
//!
//! An event's register must be one a song may write ([`register_allowed`]): the operators',
//! the channels' and the rhythm register, never the timers (the AdLib's detection uses them)
//! nor the test register. Event `i` is written at tick `T(i)`, the delays of the events
//! before it added up, tick 0 being the first [`MusicPlayer::step`] after
//! [`MusicPlayer::play`]; after the last event and its delay the song goes on at `loop_from`,
//! so the part from there repeats every `loop_ticks` ticks for as long as the player plays.
//! Events before `loop_from` (the instruments' set-up) are written once. The smallest song,
//! one event, is 12 bytes; the largest, 65528 bytes, fits one 64 KiB segment.
//!
//! # The player
//!
//! [`MusicPlayer`] is pure bookkeeping, its writes handed to an [`Opl`] (the DOS side's
//! writes them to the AdLib's ports, a host test's records them). The timer interrupt calls
//! [`MusicPlayer::step`] once an interrupt, at 700 Hz, with
//! [`TimerClock::tick`](crate::hardware::TimerClock::tick) beside it for the game's tics: ten
//! steps a tic, exactly. [`MusicPlayer::stop`] keys off every channel the song keyed, at the
//! pitch it last had, so that the notes die away on their release rather than sound on;
//! [`MusicPlayer::set_volume`] makes the music quieter, 3 dB a step.
//!
//! # Pitches
//!
//! The OPL2 sounds a channel at `f = fnum * 49716 / 2^(20 - block)` Hz, `fnum` 10 bits and
//! `block` (the octave) 3: [`OplPitch`] finds the two for a frequency, and [`note_millihertz`]
//! gives an equal-tempered note's frequency (A4, note 69, at 440 Hz).

use crate::pack::{ByteSource, Pack, PackError, SectionBytes, TAG_MUSIC, read_u16, read_u32};

/// Bytes before a song's events.
pub const SONG_HEADER_LEN: u32 = 8;
/// Bytes of one event.
pub const EVENT_LEN: u32 = 4;
/// The most events a song may hold: its bytes then fit one 64 KiB segment.
pub const MAX_SONG_EVENTS: u16 = 16380;
/// The index of the title screen's song in the `MUSC` section; level `n` (from 1) has song
/// `n`.
pub const TITLE_SONG: u16 = 0;

/// The song of level `level` (from 1) in a `MUSC` section of `song_count` songs: song
/// `level` when there is one, else the level songs over again (level `n` takes song
/// `1 + (n - 1) % (song_count - 1)`), so a pack with more levels than songs still plays one
/// for each. `None` for level 0 or a section with no level song.
pub const fn level_song(level: u8, song_count: u16) -> Option<u16> {
    if level == 0 || song_count < 2 {
        return None;
    }
    Some(1 + (level as u16 - 1) % (song_count - 1))
}

/// The OPL2's melodic channels.
pub const OPL_CHANNELS: u8 = 9;
/// The OPL2's sample rate in Hz, which its pitches are counted in: its 14.31818 MHz crystal
/// divided by 288.
pub const OPL_SAMPLE_HZ: u32 = 49716;
/// The register of channel 0's F-number, low 8 bits (channel `c` at `+ c`).
pub const OPL_FNUM_LOW: u8 = 0xA0;
/// The register of channel 0's key-on bit, block and F-number's top 2 bits (`+ c`).
pub const OPL_KEY_BLOCK: u8 = 0xB0;
/// [`OPL_KEY_BLOCK`]'s key-on bit: the note sounds while it is set.
pub const OPL_KEY_ON: u8 = 0x20;
/// The rhythm register: bits 0..5 key the five drums on in rhythm mode.
pub const OPL_RHYTHM: u8 = 0xBD;
/// [`OPL_RHYTHM`]'s drums' key-on bits.
const OPL_RHYTHM_DRUMS: u8 = 0x1F;
/// The largest F-number: 10 bits.
pub const OPL_MAX_FNUM: u16 = 0x3FF;
/// The largest block.
pub const OPL_MAX_BLOCK: u8 = 7;

/// Where each channel's first operator (the modulator) is, from an operator register's base
/// (0x20, 0x40, 0x60, 0x80, 0xE0); its second (the carrier) is 3 further on.
pub const OPL_OPERATOR_OFFSETS: [u8; OPL_CHANNELS as usize] =
    [0x00, 0x01, 0x02, 0x08, 0x09, 0x0A, 0x10, 0x11, 0x12];

/// The OPL channel the sound effects play on when the AdLib has them (see
/// [`crate::sound::opl_patch`]): no song may write its registers ([`register_allowed`]), so
/// the music player leaves it alone.
pub const EFFECTS_CHANNEL: u8 = OPL_CHANNELS - 1;

/// The channels a song may have: all but [`EFFECTS_CHANNEL`].
pub const SONG_CHANNELS: u8 = OPL_CHANNELS - 1;

/// Whether a song may write OPL register `register`: the waveform-select enable (0x01), the
/// keyboard split (0x08), the five operator registers of each of the operators of channels
/// 0..8 (0x20, 0x40, 0x60, 0x80 and 0xE0 blocks, offsets 0x00..0x05, 0x08..0x0D and 0x10,
/// 0x11, 0x13, 0x14), those channels' F-number, key-on and feedback registers (0xA0, 0xB0,
/// 0xC0 plus 0..8) and the rhythm register (0xBD). Not the timers (0x02..0x04), the test
/// register (0x00), nor any of [`EFFECTS_CHANNEL`]'s (its operators at offsets 0x12 and
/// 0x15).
pub const fn register_allowed(register: u8) -> bool {
    match register {
        0x01 | 0x08 | OPL_RHYTHM => true,
        0x20..=0x35 | 0x40..=0x55 | 0x60..=0x75 | 0x80..=0x95 | 0xE0..=0xF5 => {
            let offset = register & 0x1F;
            register & 0x07 < 6 && offset != 0x12 && offset != 0x15
        }
        0xA0..=0xA7 | 0xB0..=0xB7 | 0xC0..=0xC7 => true,
        _ => false,
    }
}

/// Where an OPL channel's pitch is set: its F-number and block.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OplPitch {
    /// The F-number, 0..=[`OPL_MAX_FNUM`].
    pub fnum: u16,
    /// The block (octave), 0..=[`OPL_MAX_BLOCK`].
    pub block: u8,
}

impl OplPitch {
    /// The pitch nearest `millihertz`: the lowest block whose F-number, rounded to nearest,
    /// fits 10 bits (the lowest block is the finest: each F-number step is
    /// `49716 / 2^(20 - block)` Hz). `None` above what block 7 reaches (about 6.2 kHz) or for
    /// 0.
    pub const fn from_millihertz(millihertz: u32) -> Option<Self> {
        if millihertz == 0 {
            return None;
        }
        let mut block = 0;
        while block <= OPL_MAX_BLOCK {
            // fnum = f * 2^(20 - block) / 49716, with f in millihertz.
            let scaled = (millihertz as u64) << (20 - block as u32);
            let divisor = OPL_SAMPLE_HZ as u64 * 1000;
            let fnum = (scaled + divisor / 2) / divisor;
            if fnum <= OPL_MAX_FNUM as u64 {
                return Some(Self {
                    fnum: fnum as u16,
                    block,
                });
            }
            block += 1;
        }
        None
    }

    /// The pitch nearest `hz` whole hertz, as [`OplPitch::from_millihertz`] finds it but in
    /// 32-bit arithmetic (the DOS program's effects use it as they play); `None` for 0 or
    /// above about 6.2 kHz.
    pub const fn from_hz(hz: u16) -> Option<Self> {
        if hz == 0 {
            return None;
        }
        let mut block = 0;
        while block <= OPL_MAX_BLOCK {
            // fnum = hz * 2^(20 - block) / 49716, rounded; the product fits 32 bits for
            // every block whose F-number fits 10 bits.
            let shift = 20 - block as u32;
            if (hz as u32) < 1 << (32 - shift) {
                let fnum = (((hz as u32) << shift) + OPL_SAMPLE_HZ / 2) / OPL_SAMPLE_HZ;
                if fnum <= OPL_MAX_FNUM as u32 {
                    return Some(Self {
                        fnum: fnum as u16,
                        block,
                    });
                }
            }
            block += 1;
        }
        None
    }

    /// The frequency the OPL2 sounds for this pitch, in millihertz, rounded to nearest:
    /// `fnum * 49716 / 2^(20 - block)` Hz.
    pub const fn millihertz(self) -> u32 {
        let scaled = self.fnum as u64 * OPL_SAMPLE_HZ as u64 * 1000;
        let shift = 20 - self.block as u32;
        ((scaled + (1 << (shift - 1))) >> shift) as u32
    }

    /// The value of the [`OPL_FNUM_LOW`] register: the F-number's low 8 bits.
    pub const fn fnum_low(self) -> u8 {
        self.fnum as u8
    }

    /// The value of the [`OPL_KEY_BLOCK`] register, the key on or off: the key-on bit, the
    /// block in bits 2..5, the F-number's top 2 bits.
    pub const fn key_block(self, key_on: bool) -> u8 {
        let key = if key_on { OPL_KEY_ON } else { 0 };
        key | (self.block & OPL_MAX_BLOCK) << 2 | (self.fnum >> 8) as u8 & 0x03
    }

    /// The pitch a [`OPL_KEY_BLOCK`] value and an [`OPL_FNUM_LOW`] value set.
    pub const fn from_registers(fnum_low: u8, key_block: u8) -> Self {
        Self {
            fnum: (key_block as u16 & 0x03) << 8 | fnum_low as u16,
            block: (key_block >> 2) & OPL_MAX_BLOCK,
        }
    }
}

/// The equal-tempered notes C4 (note 60) to B4 (71) in millihertz, A4 at 440 Hz: 440 Hz
/// times 2^((n - 69) / 12), rounded.
const OCTAVE_4_MILLIHERTZ: [u32; 12] = [
    261_626, 277_183, 293_665, 311_127, 329_628, 349_228, 369_994, 391_995, 415_305, 440_000,
    466_164, 493_883,
];

/// The frequency of note `note` (MIDI numbering: 60 is middle C, C4; 69 is A4, 440 Hz) in
/// millihertz, rounded to nearest; notes 0 (C-1, 8.2 Hz) to 127.
pub const fn note_millihertz(note: u8) -> u32 {
    let in_octave = OCTAVE_4_MILLIHERTZ[(note % 12) as usize];
    let octave = (note / 12) as u32;
    if octave >= 5 {
        in_octave << (octave - 5)
    } else {
        let shift = 5 - octave;
        (in_octave + (1 << (shift - 1))) >> shift
    }
}

/// Why a song's bytes were refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SongError {
    /// Shorter than its header, or not as long as its events say.
    BadLength,
    /// No events, more than [`MAX_SONG_EVENTS`], or `loop_from` past the last.
    BadHeader,
    /// Event `n` writes a register a song may not ([`register_allowed`]).
    BadRegister(u16),
    /// The delays from `loop_from` on do not add up to `loop_ticks`, or add up to 0 (the
    /// song would repeat without time passing).
    BadLoop,
}

/// A song's header.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SongHeader {
    /// How many events the song has.
    pub event_count: u16,
    /// The event the song goes on from after its last.
    pub loop_from: u16,
    /// The delays of events `loop_from..event_count` added up: the repeating part's length
    /// in 700 Hz ticks.
    pub loop_ticks: u32,
}

impl SongHeader {
    /// The header's bytes, as the song's first [`SONG_HEADER_LEN`].
    pub const fn to_bytes(self) -> [u8; SONG_HEADER_LEN as usize] {
        let [count_low, count_high] = self.event_count.to_le_bytes();
        let [loop_low, loop_high] = self.loop_from.to_le_bytes();
        let [t0, t1, t2, t3] = self.loop_ticks.to_le_bytes();
        [count_low, count_high, loop_low, loop_high, t0, t1, t2, t3]
    }

    /// The header in `bytes`, unchecked.
    pub fn from_bytes(bytes: &[u8; SONG_HEADER_LEN as usize]) -> Self {
        Self {
            event_count: read_u16(bytes, 0),
            loop_from: read_u16(bytes, 2),
            loop_ticks: read_u32(bytes, 4),
        }
    }
}

/// One write to the OPL and the wait after it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Event {
    /// The OPL register.
    pub register: u8,
    /// The value written to it.
    pub value: u8,
    /// 700 Hz ticks from this write to the next event's.
    pub delay: u16,
}

impl Event {
    /// The event's [`EVENT_LEN`] bytes.
    pub const fn to_bytes(self) -> [u8; EVENT_LEN as usize] {
        let [low, high] = self.delay.to_le_bytes();
        [self.register, self.value, low, high]
    }

    /// The event in `bytes`.
    pub const fn from_bytes(bytes: [u8; EVENT_LEN as usize]) -> Self {
        Self {
            register: bytes[0],
            value: bytes[1],
            delay: u16::from_le_bytes([bytes[2], bytes[3]]),
        }
    }
}

/// A song whose bytes have been checked whole.
#[derive(Clone, Copy, Debug)]
pub struct Song<S: ByteSource> {
    header: SongHeader,
    source: S,
}

impl<S: ByteSource> Song<S> {
    /// Checks the header, the length, every event's register and the loop's length.
    pub fn open(source: S) -> Result<Self, SongError> {
        if source.len() < SONG_HEADER_LEN {
            return Err(SongError::BadLength);
        }
        let mut bytes = [0u8; SONG_HEADER_LEN as usize];
        source.read(0, &mut bytes);
        let header = SongHeader::from_bytes(&bytes);
        if header.event_count == 0
            || header.event_count > MAX_SONG_EVENTS
            || header.loop_from >= header.event_count
        {
            return Err(SongError::BadHeader);
        }
        if source.len() != SONG_HEADER_LEN + u32::from(header.event_count) * EVENT_LEN {
            return Err(SongError::BadLength);
        }
        let song = Self { header, source };
        let mut loop_ticks = 0u32;
        for index in 0..header.event_count {
            let event = song.event(index);
            if !register_allowed(event.register) {
                return Err(SongError::BadRegister(index));
            }
            if index >= header.loop_from {
                loop_ticks += u32::from(event.delay);
            }
        }
        if loop_ticks == 0 || loop_ticks != header.loop_ticks {
            return Err(SongError::BadLoop);
        }
        Ok(song)
    }

    /// The header.
    pub const fn header(&self) -> SongHeader {
        self.header
    }

    /// Event `index`, below the event count (a later one reads as the last).
    pub fn event(&self, index: u16) -> Event {
        let index = index.min(self.header.event_count - 1);
        let mut bytes = [0u8; EVENT_LEN as usize];
        self.source
            .read(SONG_HEADER_LEN + u32::from(index) * EVENT_LEN, &mut bytes);
        Event::from_bytes(bytes)
    }
}

impl<S: ByteSource + ?Sized> Pack<S> {
    /// Song `index` of the `MUSC` section ([`TITLE_SONG`], then one for each level), checked
    /// whole.
    pub fn song(&self, index: u16) -> Result<Song<SectionBytes<'_, S>>, PackError> {
        let bytes = self.song_bytes(index)?;
        Song::open(bytes).map_err(|_| PackError::BadSection(TAG_MUSIC))
    }
}

/// Where the player's OPL writes go: the AdLib's ports in DOS, a recording on the host.
pub trait Opl {
    /// Writes `value` to OPL register `register`.
    fn write(&mut self, register: u8, value: u8);
}

/// The base of the operators' level registers (key scaling and attenuation).
pub const OPL_LEVEL: u8 = 0x40;
/// The attenuation bits of an [`OPL_LEVEL`] register, in steps of 0.75 dB.
pub const OPL_ATTENUATION: u8 = 0x3F;
/// The base of the channels' feedback and connection registers: bit 0 set, both operators
/// are heard (added); clear, only the second (the first modulates it).
pub const OPL_FEEDBACK_CONNECTION: u8 = 0xC0;
/// The loudest [`MusicPlayer::set_volume`]: the song as written.
pub const MAX_MUSIC_VOLUME: u8 = 15;
/// The attenuation each volume step below [`MAX_MUSIC_VOLUME`] adds: 4 steps of 0.75 dB, 3 dB.
const ATTENUATION_PER_VOLUME_STEP: u8 = 4;
/// The OPL2's operators: two a channel.
const OPL_OPERATORS: usize = 2 * OPL_CHANNELS as usize;

/// The channel an operator's register offset (0x00..0x16 from a base such as
/// [`OPL_LEVEL`]) belongs to, and whether it is the channel's second operator, the carrier;
/// `None` for the offsets between the operators.
pub const fn operator_channel(offset: u8) -> Option<(u8, bool)> {
    let (group, slot) = (offset / 8, offset % 8);
    if group > 2 || slot > 5 {
        return None;
    }
    Some((group * 3 + slot % 3, slot >= 3))
}

/// Plays one song, a step a 700 Hz tick, over and over until stopped, at a volume.
///
/// It writes the song's events as they are but for the operators' attenuation: the
/// operators that are heard (every carrier, and the modulator of a channel whose operators
/// are added) are made quieter by the volume ([`MusicPlayer::set_volume`]). It touches only
/// the channels the song uses, so the others stay free for sound effects.
#[derive(Clone, Copy, Debug)]
pub struct MusicPlayer<S: ByteSource> {
    song: Option<Song<S>>,
    /// The event the next write comes from.
    next_event: u16,
    /// Steps before the next event is written (0: at the next step).
    wait: u16,
    /// The last value each channel's [`OPL_KEY_BLOCK`] register was given: its pitch's top
    /// bits, for keying it off where it was.
    key_blocks: [u8; OPL_CHANNELS as usize],
    /// The channels whose [`OPL_KEY_BLOCK`] register the song wrote, a bit each.
    keyed: u16,
    /// The last value the song gave [`OPL_RHYTHM`].
    rhythm: u8,
    /// The [`OPL_LEVEL`] value the song gave each operator (channel `c`'s modulator at
    /// `2c`, its carrier at `2c + 1`), before the volume.
    levels: [u8; OPL_OPERATORS],
    /// The operators whose level the song wrote, a bit each as in `levels`.
    levels_written: u32,
    /// The channels whose operators are added (both heard), a bit each.
    additive: u16,
    /// 0..=[`MAX_MUSIC_VOLUME`].
    volume: u8,
}

impl<S: ByteSource> Default for MusicPlayer<S> {
    fn default() -> Self {
        Self::new()
    }
}

impl<S: ByteSource> MusicPlayer<S> {
    /// A player playing nothing, at [`MAX_MUSIC_VOLUME`].
    pub const fn new() -> Self {
        Self {
            song: None,
            next_event: 0,
            wait: 0,
            key_blocks: [0; OPL_CHANNELS as usize],
            keyed: 0,
            rhythm: 0,
            levels: [0; OPL_OPERATORS],
            levels_written: 0,
            additive: 0,
            volume: MAX_MUSIC_VOLUME,
        }
    }

    /// Whether a song is playing.
    pub const fn is_playing(&self) -> bool {
        self.song.is_some()
    }

    /// The volume, 0..=[`MAX_MUSIC_VOLUME`].
    pub const fn volume(&self) -> u8 {
        self.volume
    }

    /// Sets the volume, from 0 (45 dB down, all but silent) to [`MAX_MUSIC_VOLUME`] (the
    /// song as written), 3 dB a step; more than the most is the most. A song playing is
    /// made louder or quieter at once: the heard operators' levels are written again.
    pub fn set_volume(&mut self, volume: u8, opl: &mut impl Opl) {
        self.volume = volume.min(MAX_MUSIC_VOLUME);
        if self.song.is_none() {
            return;
        }
        for operator in 0..OPL_OPERATORS {
            if self.levels_written & 1 << operator != 0 {
                self.write_level(operator, opl);
            }
        }
    }

    /// Starts `song` from its first event, at the next [`MusicPlayer::step`]; a song playing
    /// is stopped first ([`MusicPlayer::stop`]). The volume stays.
    pub fn play(&mut self, song: Song<S>, opl: &mut impl Opl) {
        self.stop(opl);
        self.song = Some(song);
    }

    /// Stops: every channel the song keyed is keyed off at the pitch it had, and the rhythm
    /// section's drums if the song used them. Gives the song back (`None` if none was
    /// playing, in which case nothing is written). The volume stays.
    pub fn stop(&mut self, opl: &mut impl Opl) -> Option<Song<S>> {
        let song = self.song.take()?;
        for (channel, key_block) in (0..OPL_CHANNELS).zip(self.key_blocks) {
            if self.keyed & 1 << channel != 0 {
                opl.write(OPL_KEY_BLOCK + channel, key_block & !OPL_KEY_ON);
            }
        }
        if self.rhythm & OPL_RHYTHM_DRUMS != 0 {
            opl.write(OPL_RHYTHM, self.rhythm & !OPL_RHYTHM_DRUMS);
        }
        *self = Self {
            volume: self.volume,
            ..Self::new()
        };
        Some(song)
    }

    /// One 700 Hz tick: writes every event due at it, the song going on from its loop after
    /// its last event. Nothing when no song plays.
    pub fn step(&mut self, opl: &mut impl Opl) {
        let Some(header) = self.song.as_ref().map(Song::header) else {
            return;
        };
        // `Song::open` checked that the loop's delays add up to more than 0, so this ends
        // within one pass through the song and one through its loop.
        while self.wait == 0 {
            let Some(event) = self.song.as_ref().map(|song| song.event(self.next_event)) else {
                return;
            };
            self.write(event.register, event.value, opl);
            self.wait = event.delay;
            self.next_event += 1;
            if self.next_event == header.event_count {
                self.next_event = header.loop_from;
            }
        }
        self.wait -= 1;
    }

    /// Writes one of the song's events, noting what `stop` and the volume need.
    fn write(&mut self, register: u8, value: u8, opl: &mut impl Opl) {
        match register {
            OPL_LEVEL..0x56 => {
                if let Some((channel, carrier)) = operator_channel(register - OPL_LEVEL) {
                    let operator = 2 * usize::from(channel) + usize::from(carrier);
                    self.levels[operator] = value;
                    self.levels_written |= 1 << operator;
                    self.write_level(operator, opl);
                }
                return;
            }
            OPL_KEY_BLOCK..0xB9 => {
                let channel = register - OPL_KEY_BLOCK;
                self.key_blocks[usize::from(channel)] = value;
                self.keyed |= 1 << channel;
            }
            OPL_RHYTHM => self.rhythm = value,
            OPL_FEEDBACK_CONNECTION..0xC9 => {
                let channel = register - OPL_FEEDBACK_CONNECTION;
                let was = self.additive;
                self.additive = self.additive & !(1 << channel) | u16::from(value & 1) << channel;
                opl.write(register, value);
                // The modulator is heard now, or no longer: its level with the volume or not.
                let modulator = 2 * usize::from(channel);
                if was != self.additive && self.levels_written & 1 << modulator != 0 {
                    self.write_level(modulator, opl);
                }
                return;
            }
            _ => {}
        }
        opl.write(register, value);
    }

    /// Writes operator `operator`'s level as the song gave it, quieter by the volume if the
    /// operator is heard (past the last operator, nothing: looked up with `get`, so that
    /// the DOS program carries no panic path for it).
    fn write_level(&self, operator: usize, opl: &mut impl Opl) {
        let channel = (operator / 2) as u8;
        let heard = operator % 2 == 1 || self.additive & 1 << channel != 0;
        let (Some(&value), Some(&base)) = (
            self.levels.get(operator),
            OPL_OPERATOR_OFFSETS.get(usize::from(channel)),
        ) else {
            return;
        };
        let value = if heard {
            let down = (MAX_MUSIC_VOLUME - self.volume) * ATTENUATION_PER_VOLUME_STEP;
            let attenuation = ((value & OPL_ATTENUATION) + down).min(OPL_ATTENUATION);
            value & !OPL_ATTENUATION | attenuation
        } else {
            value
        };
        let offset = base + 3 * (operator % 2) as u8;
        opl.write(OPL_LEVEL + offset, value);
    }
}
