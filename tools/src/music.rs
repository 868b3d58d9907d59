//! The songs' compiler: scores in a small text notation in, the OPL event streams of
//! `magic_rays::music` out, and the `MUSC` section that holds them.
//!
//! The default songs are `tools/assets/music/`, listed in playing order in its `SONGS` file
//! (the title's first, then one for each level); they were written for this project and are
//! dedicated to the public domain like the art (`tools/assets/LICENSE-ART.md`).
//!
//! # The notation
//!
//! ```text
//! # A line or a word starting with '#' is a comment to the line's end; blank lines are skipped.
//! name: Magic Rays           the song's name, for messages
//! tempo: 120                 quarter notes a minute, 30..=300
//! meter: 4/4                 optional: beats a bar and the beat's length; bar lines (|)
//!                            must then come a whole bar apart
//! voice: lead brass          a voice: its name, its instrument and, optionally, how many
//! a4:4 c5:8 e5 | a5:4. e5:8  steps of 0.75 dB quieter it plays (0..=63); the lines after it,
//!                            up to the next voice, are its notes
//! ```
//!
//! A voice's words, apart by spaces:
//!
//! - a note: its letter `c` `d` `e` `f` `g` `a` `b`, a sharp `#` or a flat `b` if any, its
//!   octave `0`..`8` (`c4` is middle C, `a4` 440 Hz), then `:` and its length if it is not
//!   the previous word's: `1` a whole note, `2`, `4`, `8`, `16` or `32`, and `.` after it
//!   for half as long again (`a4:4.` is a dotted quarter);
//! - `r`, a rest, with a length as a note's (`r:2`);
//! - `|`, a bar line (checked against the meter, if one is given);
//! - `[` ... `]N`: what lies between played N times (2..=64); they may nest.
//!
//! Each voice gets an OPL2 channel of its own (at most 8: the ninth is the sound effects')
//! and plays one note at a time; every voice must last as long as the others, and the song loops when they end. A note is keyed
//! off an eighth of its length before it ends (at most 40 ms), so that notes are heard apart.
//! The instruments are [`INSTRUMENTS`], two-operator patches made for these songs.
//!
//! # The event stream
//!
//! The set-up comes first, all at tick 0 and written once: waveform selection enabled, the
//! rhythm mode off, each voice's instrument into its channel. The song proper, which the
//! player loops, follows: each note a write of its F-number's low byte (left out when its
//! channel holds that byte from its previous note in the loop) and one of its key-on, block
//! and F-number's top bits at its start (its pitch from `magic_rays::music::OplPitch`, equal
//! temperament from `note_millihertz`), and a key-off at its end. Times are counted in 48ths of a quarter note and turned into 700 Hz ticks from
//! the song's start, each rounded on its own, so that rounding never accumulates.

use std::path::{Path, PathBuf};

use magic_rays::hardware::MUSIC_TICKS_PER_SECOND;
use magic_rays::music::{
    EVENT_LEN, Event, MAX_SONG_EVENTS, OPL_ATTENUATION, OPL_CHANNELS, OPL_FEEDBACK_CONNECTION,
    OPL_FNUM_LOW, OPL_KEY_BLOCK, OPL_KEY_ON, OPL_LEVEL, OPL_OPERATOR_OFFSETS, OPL_RHYTHM, OplPitch,
    SONG_CHANNELS, SONG_HEADER_LEN, Song, SongHeader, note_millihertz,
};
use magic_rays::pack::{ByteSource, MAX_SONGS, MUSIC_HEADER_LEN};

/// Time units in a quarter note: 48, so that every length of the notation, dotted or not,
/// is a whole number of them.
pub const UNITS_PER_QUARTER: u32 = 48;
/// The slowest tempo, in quarter notes a minute.
pub const MIN_TEMPO: u32 = 30;
/// The fastest tempo.
pub const MAX_TEMPO: u32 = 300;
/// The longest a note is keyed off before its end, in 700 Hz ticks (40 ms).
const MAX_RELEASE_GAP: u32 = 28;
/// The most times `[` ... `]N` may repeat what it holds.
const MAX_REPEAT: u32 = 64;

/// A two-operator OPL2 patch: the modulator's and the carrier's registers and the channel's
/// feedback and connection.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Instrument {
    /// Its name in the notation.
    pub name: &'static str,
    /// The modulator's registers 0x20 (tremolo, vibrato, sustain, key scaling, multiple),
    /// 0x40 (level scaling, attenuation), 0x60 (attack, decay), 0x80 (sustain level,
    /// release) and 0xE0 (waveform), in that order.
    pub modulator: [u8; 5],
    /// The carrier's, in the same order.
    pub carrier: [u8; 5],
    /// Register 0xC0: feedback in bits 1..4, bit 0 set for the operators added (both heard)
    /// rather than one modulating the other.
    pub feedback_connection: u8,
}

/// The operator registers' bases, in [`Instrument::modulator`]'s order.
const OPERATOR_REGISTERS: [u8; 5] = [0x20, OPL_LEVEL, 0x60, 0x80, 0xE0];
/// The register whose bit 5 lets the operators have other waveforms than the sine.
const OPL_WAVEFORM_ENABLE: u8 = 0x01;
/// [`OPL_WAVEFORM_ENABLE`]'s bit.
const WAVEFORM_SELECT: u8 = 0x20;
/// The keyboard-split register.
const OPL_KEYBOARD_SPLIT: u8 = 0x08;

/// The instruments a voice may name.
pub const INSTRUMENTS: [Instrument; 8] = [
    // A bright, held brass: slowish attack, the modulator's feedback for its edge.
    Instrument {
        name: "brass",
        modulator: [0x21, 0x1A, 0x72, 0x16, 0x00],
        carrier: [0x21, 0x00, 0x82, 0x17, 0x00],
        feedback_connection: 0x0C,
    },
    // A soft lead with vibrato, near a sine: a quiet modulator.
    Instrument {
        name: "flute",
        modulator: [0x61, 0x28, 0x74, 0x15, 0x00],
        carrier: [0x61, 0x00, 0x84, 0x16, 0x00],
        feedback_connection: 0x04,
    },
    // Strings: slow attack and release, vibrato, held.
    Instrument {
        name: "strings",
        modulator: [0x61, 0x1E, 0x52, 0x24, 0x00],
        carrier: [0x61, 0x00, 0x53, 0x25, 0x00],
        feedback_connection: 0x06,
    },
    // An organ: both operators heard, the modulator an octave up.
    Instrument {
        name: "organ",
        modulator: [0x22, 0x0A, 0xF0, 0x06, 0x00],
        carrier: [0x21, 0x04, 0xF0, 0x06, 0x00],
        feedback_connection: 0x01,
    },
    // A plucked, fast-decaying bass.
    Instrument {
        name: "bass",
        modulator: [0x01, 0x14, 0xF4, 0x77, 0x00],
        carrier: [0x01, 0x00, 0xF4, 0x58, 0x00],
        feedback_connection: 0x0A,
    },
    // A piano-like struck tone that dies away.
    Instrument {
        name: "piano",
        modulator: [0x01, 0x1C, 0xF2, 0x53, 0x00],
        carrier: [0x01, 0x00, 0xF3, 0x74, 0x00],
        feedback_connection: 0x06,
    },
    // A bell: the modulator at seven times the pitch, a long ring.
    Instrument {
        name: "bell",
        modulator: [0x07, 0x22, 0xF3, 0x33, 0x00],
        carrier: [0x01, 0x00, 0xF2, 0x34, 0x00],
        feedback_connection: 0x04,
    },
    // A short noise burst for drums: full feedback, a high multiple, a fast decay. Low notes
    // thump like a drum, high ones hiss like a hi-hat.
    Instrument {
        name: "drum",
        modulator: [0x0F, 0x00, 0xF8, 0xF8, 0x00],
        carrier: [0x00, 0x00, 0xF7, 0xF7, 0x00],
        feedback_connection: 0x0E,
    },
];

/// The instrument named `name`.
pub fn instrument(name: &str) -> Option<&'static Instrument> {
    INSTRUMENTS
        .iter()
        .find(|instrument| instrument.name == name)
}

/// One note (or rest) of a voice, in time units from the song's start.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Played {
    start: u32,
    length: u32,
    /// The note's number (MIDI numbering), `None` for a rest.
    note: Option<u8>,
}

/// A voice as read: its instrument, loudness and notes.
#[derive(Clone, Debug)]
struct Voice {
    name: String,
    /// The line of its `voice:`.
    line: usize,
    instrument: &'static Instrument,
    /// Steps of 0.75 dB quieter than the instrument.
    attenuation: u8,
    /// While its words are read: the length of a note that gives none, in units.
    length_in_force: u32,
    notes: Vec<Played>,
    /// How long it lasts, in units, once its notes are placed.
    length: u32,
}

/// A word of a voice's notes.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Token {
    Played { note: Option<u8>, length: u32 },
    Bar,
    Open,
    Close(u32),
}

/// A compiled song: its name and its event stream.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CompiledSong {
    /// The song's name.
    pub name: String,
    /// The header: event count, where the loop starts and how long it is.
    pub header: SongHeader,
    /// The events, set-up first.
    pub events: Vec<Event>,
}

impl CompiledSong {
    /// The song's bytes in the format of `magic_rays::music`: the header, then the events.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut bytes =
            Vec::with_capacity(SONG_HEADER_LEN as usize + self.events.len() * EVENT_LEN as usize);
        bytes.extend(self.header.to_bytes());
        for event in &self.events {
            bytes.extend(event.to_bytes());
        }
        bytes
    }

    /// How long the looping part lasts, in seconds.
    pub fn loop_seconds(&self) -> f64 {
        f64::from(self.header.loop_ticks) / f64::from(MUSIC_TICKS_PER_SECOND)
    }
}

/// Reads a note word's length: `1`, `2`, `4`, `8`, `16` or `32`, maybe dotted, in units.
fn parse_length(text: &str) -> Option<u32> {
    let (digits, dotted) = match text.strip_suffix('.') {
        Some(digits) => (digits, true),
        None => (text, false),
    };
    let divisor: u32 = digits.parse().ok()?;
    if !matches!(divisor, 1 | 2 | 4 | 8 | 16 | 32) {
        return None;
    }
    let units = 4 * UNITS_PER_QUARTER / divisor;
    Some(if dotted { units * 3 / 2 } else { units })
}

/// Reads a note's name and octave (`c#4`, `bb3`, `a4`) as its number, if the OPL can sound
/// it.
fn parse_pitch(text: &str) -> Result<u8, String> {
    let mut chars = text.chars();
    let letter = chars.next().unwrap_or(' ');
    let semitone: i32 = match letter {
        'c' => 0,
        'd' => 2,
        'e' => 4,
        'f' => 5,
        'g' => 7,
        'a' => 9,
        'b' => 11,
        _ => return Err(format!("`{text}` is not a note (c, d, e, f, g, a, b or r)")),
    };
    let rest = chars.as_str();
    let (shift, octave) = if let Some(octave) = rest.strip_prefix('#') {
        (1, octave)
    } else if let Some(octave) = rest.strip_prefix('b') {
        (-1, octave)
    } else {
        (0, rest)
    };
    let octave: i32 = match octave.parse() {
        Ok(octave @ 0..=8) => octave,
        _ => return Err(format!("`{text}`: the octave must be one digit, 0 to 8")),
    };
    let number = 12 * (octave + 1) + semitone + shift;
    let number = u8::try_from(number).map_err(|_| format!("`{text}` is out of range"))?;
    if OplPitch::from_millihertz(note_millihertz(number)).is_none() {
        return Err(format!("`{text}` is higher than the OPL2 sounds"));
    }
    Ok(number)
}

/// Reads one word of a voice; `length` is the length in force, which a note or rest with a
/// length of its own changes.
fn parse_token(word: &str, length: &mut u32) -> Result<Token, String> {
    match word {
        "|" => return Ok(Token::Bar),
        "[" => return Ok(Token::Open),
        _ => {}
    }
    if let Some(count) = word.strip_prefix(']') {
        return match count.parse::<u32>() {
            Ok(count @ 2..=MAX_REPEAT) => Ok(Token::Close(count)),
            _ => Err(format!(
                "`{word}`: a repeat's end says how many times, 2 to {MAX_REPEAT} (`]2`)"
            )),
        };
    }
    let (pitch, length_text) = match word.split_once(':') {
        Some((pitch, length_text)) => (pitch, Some(length_text)),
        None => (word, None),
    };
    if let Some(length_text) = length_text {
        *length = parse_length(length_text).ok_or_else(|| {
            format!("`{word}`: a length is 1, 2, 4, 8, 16 or 32, maybe dotted (`4.`)")
        })?;
    }
    let note = if pitch == "r" {
        None
    } else {
        Some(parse_pitch(pitch)?)
    };
    Ok(Token::Played {
        note,
        length: *length,
    })
}

/// The tokens in `[` ... `]N` spelled out, from `tokens[*at]` on up to the `]` that closes
/// `open` (its line), or to the end if `open` is `None`.
fn expand(
    tokens: &[(usize, Token)],
    at: &mut usize,
    open: Option<usize>,
    problems: &mut Vec<(usize, String)>,
) -> Vec<(usize, Token)> {
    let mut out = Vec::new();
    while *at < tokens.len() {
        let (line, token) = tokens[*at].clone();
        *at += 1;
        match token {
            Token::Open => {
                let inner = expand(tokens, at, Some(line), problems);
                out.extend(inner);
            }
            Token::Close(count) => {
                if open.is_none() {
                    problems.push((line, "a repeat's end without its `[`".into()));
                    continue;
                }
                let once = out.clone();
                for _ in 1..count {
                    out.extend(once.iter().cloned());
                }
                return out;
            }
            token => out.push((line, token)),
        }
    }
    if let Some(line) = open {
        problems.push((line, "a `[` whose repeat is never closed with `]N`".into()));
    }
    out
}

/// `line` up to its comment, if it has one: a word that starts with `#` (a `#` inside a
/// word is a sharp).
fn without_comment(line: &str) -> &str {
    let bytes = line.as_bytes();
    let start = (0..bytes.len())
        .find(|&at| bytes[at] == b'#' && (at == 0 || bytes[at - 1].is_ascii_whitespace()));
    start.map_or(line, |at| &line[..at])
}

/// The song's settings as read.
struct Settings {
    name: String,
    /// Whether a `tempo:` line was read, right or wrong.
    tempo_given: bool,
    /// Quarter notes a minute; 0 until a right `tempo:` line.
    tempo: u32,
    /// Units in a bar, if a meter was given.
    bar_units: Option<u32>,
}

/// Reads a score's text (`file` names it in messages): every problem found, each as
/// `file:line: message`, or the song compiled.
pub fn compile(text: &str, file: &str) -> Result<CompiledSong, String> {
    let mut problems: Vec<(usize, String)> = Vec::new();
    let mut settings = Settings {
        name: String::new(),
        tempo_given: false,
        tempo: 0,
        bar_units: None,
    };
    let mut voices: Vec<(Voice, Vec<(usize, Token)>)> = Vec::new();
    for (index, raw_line) in text.lines().enumerate() {
        let line = index + 1;
        let code = without_comment(raw_line);
        let code = code.trim();
        if code.is_empty() {
            continue;
        }
        let directive = code
            .split_once(':')
            .filter(|(key, _)| matches!(key.trim(), "name" | "tempo" | "meter" | "voice"));
        match directive {
            Some((key, value)) => {
                if let Err(message) =
                    read_directive(key.trim(), value.trim(), line, &mut settings, &mut voices)
                {
                    problems.push((line, message));
                }
            }
            None => {
                let Some((voice, tokens)) = voices.last_mut() else {
                    problems.push((line, "notes before the first `voice:`".into()));
                    continue;
                };
                for word in code.split_whitespace() {
                    match parse_token(word, &mut voice.length_in_force) {
                        Ok(token) => tokens.push((line, token)),
                        Err(message) => problems.push((line, message)),
                    }
                }
            }
        }
    }
    if !settings.tempo_given {
        problems.push((1, "the song has no `tempo:`".into()));
    }
    if voices.is_empty() {
        problems.push((1, "the song has no `voice:`".into()));
    }
    if voices.len() > usize::from(SONG_CHANNELS) {
        problems.push((
            voices[usize::from(SONG_CHANNELS)].0.line,
            format!(
                "a song has at most {SONG_CHANNELS} voices, one an OPL2 channel (the ninth \
                 is the effects')"
            ),
        ));
    }
    let mut voices: Vec<Voice> = voices
        .into_iter()
        .map(|(mut voice, tokens)| {
            let mut at = 0;
            let tokens = expand(&tokens, &mut at, None, &mut problems);
            time_voice(&mut voice, &tokens, settings.bar_units, &mut problems);
            voice
        })
        .collect();
    if let Some(first) = voices.first() {
        for voice in &voices[1..] {
            if voice.length != first.length {
                problems.push((
                    voice.line,
                    format!(
                        "voice `{}` lasts {} quarter notes, but `{}` lasts {}: every voice must last as long",
                        voice.name,
                        quarters(voice.length),
                        first.name,
                        quarters(first.length)
                    ),
                ));
            }
        }
        // Notes refused leave a voice empty: that is their problem, already reported.
        if first.length == 0 && problems.is_empty() {
            problems.push((first.line, "the song has no notes".into()));
        }
    }
    if !problems.is_empty() {
        problems.sort_by_key(|(line, _)| *line);
        return Err(problems
            .iter()
            .map(|(line, message)| format!("{file}:{line}: {message}"))
            .collect::<Vec<_>>()
            .join("\n"));
    }
    voices.truncate(usize::from(SONG_CHANNELS));
    events_of(&settings, &voices).map_err(|message| format!("{file}: {message}"))
}

/// A length in units as quarter notes, for messages.
fn quarters(units: u32) -> String {
    let whole = units / UNITS_PER_QUARTER;
    match units % UNITS_PER_QUARTER {
        0 => whole.to_string(),
        part => format!("{whole} {part}/{UNITS_PER_QUARTER}"),
    }
}

/// Reads a `key: value` line into `settings` or a new voice.
fn read_directive(
    key: &str,
    value: &str,
    line: usize,
    settings: &mut Settings,
    voices: &mut Vec<(Voice, Vec<(usize, Token)>)>,
) -> Result<(), String> {
    match key {
        "name" => settings.name = value.to_owned(),
        "tempo" => {
            settings.tempo_given = true;
            settings.tempo = value
                .parse()
                .ok()
                .filter(|tempo| (MIN_TEMPO..=MAX_TEMPO).contains(tempo))
                .ok_or_else(|| {
                    format!(
                        "`{value}`: the tempo is quarter notes a minute, {MIN_TEMPO} to {MAX_TEMPO}"
                    )
                })?;
        }
        "meter" => {
            let bad = || format!("`{value}`: a meter is beats over the beat's length, as `4/4`");
            let (beats, beat) = value.split_once('/').ok_or_else(bad)?;
            let beats: u32 = beats
                .trim()
                .parse()
                .ok()
                .filter(|&b| (1..=32).contains(&b))
                .ok_or_else(bad)?;
            let beat = parse_length(beat.trim())
                .filter(|_| !beat.contains('.'))
                .ok_or_else(bad)?;
            settings.bar_units = Some(beats * beat);
        }
        _ => {
            let fields: Vec<&str> = value.split_whitespace().collect();
            let (name, instrument_name, attenuation) = match fields[..] {
                [name, instrument] => (name, instrument, "0"),
                [name, instrument, attenuation] => (name, instrument, attenuation),
                _ => {
                    return Err(
                        "a voice is `voice: NAME INSTRUMENT`, maybe with how much quieter (0 to 63)"
                            .into(),
                    );
                }
            };
            let names = || {
                INSTRUMENTS
                    .iter()
                    .map(|instrument| instrument.name)
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            let found = instrument(instrument_name).ok_or_else(|| {
                format!(
                    "`{instrument_name}` is not an instrument (there are {})",
                    names()
                )
            });
            let steps = attenuation
                .parse()
                .ok()
                .filter(|&steps: &u8| steps <= OPL_ATTENUATION)
                .ok_or_else(|| format!("`{attenuation}`: how much quieter is 0 to 63"));
            let duplicate = voices.iter().any(|(voice, _)| voice.name == name);
            // The voice is kept even when its line is wrong, so that its notes are read (and
            // their own problems found) rather than reported as notes without a voice.
            voices.push((
                Voice {
                    name: name.to_owned(),
                    line,
                    instrument: found.as_ref().unwrap_or(&&INSTRUMENTS[0]),
                    attenuation: *steps.as_ref().unwrap_or(&0),
                    length_in_force: UNITS_PER_QUARTER,
                    notes: Vec::new(),
                    length: 0,
                },
                Vec::new(),
            ));
            found?;
            steps?;
            if duplicate {
                return Err(format!("a second voice named `{name}`"));
            }
        }
    }
    Ok(())
}

/// Places a voice's notes in time, checking its bar lines against `bar_units`.
fn time_voice(
    voice: &mut Voice,
    tokens: &[(usize, Token)],
    bar_units: Option<u32>,
    problems: &mut Vec<(usize, String)>,
) {
    let mut now = 0;
    let mut bar_start = 0;
    for (line, token) in tokens {
        match *token {
            Token::Played { note, length } => {
                voice.notes.push(Played {
                    start: now,
                    length,
                    note,
                });
                now += length;
            }
            Token::Bar => {
                if let Some(bar) = bar_units
                    && now - bar_start != bar
                {
                    problems.push((
                        *line,
                        format!(
                            "voice `{}`: this bar lasts {} quarter notes, not {}",
                            voice.name,
                            quarters(now - bar_start),
                            quarters(bar)
                        ),
                    ));
                }
                bar_start = now;
            }
            Token::Open | Token::Close(_) => {}
        }
    }
    voice.length = now;
}

/// The 700 Hz tick at `units` from the song's start, rounded to nearest.
fn tick_at(units: u32, tempo: u32) -> u64 {
    // ticks = units / 48 quarters x 60 / tempo seconds a quarter x 700 ticks a second.
    let numerator = u64::from(units) * 60 * u64::from(MUSIC_TICKS_PER_SECOND);
    let denominator = u64::from(UNITS_PER_QUARTER) * u64::from(tempo);
    (numerator + denominator / 2) / denominator
}

/// The set-up events and the timed notes, as one event stream.
fn events_of(settings: &Settings, voices: &[Voice]) -> Result<CompiledSong, String> {
    let mut setup = vec![
        (OPL_WAVEFORM_ENABLE, WAVEFORM_SELECT),
        (OPL_KEYBOARD_SPLIT, 0),
        (OPL_RHYTHM, 0),
    ];
    for (channel, voice) in (0u8..).zip(voices) {
        let modulator = OPL_OPERATOR_OFFSETS[usize::from(channel)];
        let instrument = voice.instrument;
        let additive = instrument.feedback_connection & 1 != 0;
        for (op, registers) in [
            (modulator, instrument.modulator),
            (modulator + 3, instrument.carrier),
        ] {
            for (base, mut value) in OPERATOR_REGISTERS.into_iter().zip(registers) {
                // The quieter voice: the attenuation of the operators that are heard.
                if base == OPL_LEVEL && (op != modulator || additive) {
                    let level = (value & OPL_ATTENUATION) + voice.attenuation;
                    value = value & !OPL_ATTENUATION | level.min(OPL_ATTENUATION);
                }
                setup.push((base + op, value));
            }
        }
        setup.push((
            OPL_FEEDBACK_CONNECTION + channel,
            instrument.feedback_connection,
        ));
    }
    // The song proper: (tick, order at that tick, register, value); key-offs before key-ons.
    let mut timed: Vec<(u64, u8, u8, u8)> = Vec::new();
    for (channel, voice) in (0u8..).zip(voices) {
        for played in &voice.notes {
            let Some(note) = played.note else {
                continue;
            };
            let pitch = OplPitch::from_millihertz(note_millihertz(note))
                .ok_or_else(|| format!("note {note} is out of the OPL2's range"))?;
            let on = tick_at(played.start, settings.tempo);
            let end = tick_at(played.start + played.length, settings.tempo);
            let gap = ((end - on) / 8).min(u64::from(MAX_RELEASE_GAP));
            let off = (end - gap).max(on + 1);
            timed.push((on, 1, OPL_FNUM_LOW + channel, pitch.fnum_low()));
            timed.push((on, 2, OPL_KEY_BLOCK + channel, pitch.key_block(true)));
            timed.push((off, 0, OPL_KEY_BLOCK + channel, pitch.key_block(false)));
        }
    }
    timed.sort_by_key(|&(tick, order, register, _)| (tick, order, register));
    // A channel's F-number low byte stays until written again: a note that needs the one its
    // channel already holds does not write it. The first note of each channel in the loop
    // always does, for the register holds the loop's last note when the loop comes round.
    let mut held: [Option<u8>; OPL_CHANNELS as usize] = [None; OPL_CHANNELS as usize];
    timed.retain(|&(_, _, register, value)| {
        if !(OPL_FNUM_LOW..OPL_FNUM_LOW + OPL_CHANNELS).contains(&register) {
            return true;
        }
        let slot = &mut held[usize::from(register - OPL_FNUM_LOW)];
        let needed = *slot != Some(value);
        *slot = Some(value);
        needed
    });
    let Some(&(first_tick, ..)) = timed.first() else {
        return Err("the song has only rests".into());
    };
    // The song lasts `end_tick` and loops from its first note's events: the set-up's last
    // event waits for the first note (the rest the song may start with), and the last
    // note's key-off waits to the end and through that rest again.
    let end_tick = tick_at(voices[0].length, settings.tempo);
    let loop_from = setup.len();
    let mut events: Vec<Event> = setup
        .into_iter()
        .map(|(register, value)| Event {
            register,
            value,
            delay: 0,
        })
        .collect();
    let too_long = |ticks: u64| {
        format!(
            "a wait of {:.1} s, longer than a song's event can wait (93.6 s)",
            ticks as f64 / f64::from(MUSIC_TICKS_PER_SECOND)
        )
    };
    events[loop_from - 1].delay = u16::try_from(first_tick).map_err(|_| too_long(first_tick))?;
    for (index, &(tick, _, register, value)) in timed.iter().enumerate() {
        let next = timed
            .get(index + 1)
            .map_or(end_tick + first_tick, |&(next, ..)| next);
        let delay = u16::try_from(next - tick).map_err(|_| too_long(next - tick))?;
        events.push(Event {
            register,
            value,
            delay,
        });
    }
    if events.len() > usize::from(MAX_SONG_EVENTS) {
        return Err(format!(
            "{} events, more than a song may have ({MAX_SONG_EVENTS})",
            events.len()
        ));
    }
    let loop_ticks = u32::try_from(end_tick).map_err(|_| too_long(end_tick))?;
    Ok(CompiledSong {
        name: settings.name.clone(),
        header: SongHeader {
            event_count: events.len() as u16,
            loop_from: loop_from as u16,
            loop_ticks,
        },
        events,
    })
}

/// A note as the OPL hears it: when it is keyed on, on which channel, at what pitch.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SoundedNote {
    /// The 700 Hz tick it is keyed on at, from the song's start.
    pub tick: u32,
    /// Its OPL2 channel (the voice's place in the score).
    pub channel: u8,
    /// The pitch it sounds, in millihertz, by the OPL2's formula.
    pub millihertz: u32,
}

/// The first `count` notes `song` keys on, in order, read back from its events as the OPL2
/// would take them: for the tests here and for a test of the game's sound that checks the
/// pitches it hears.
pub fn opening_notes<S: ByteSource>(song: &Song<S>, count: usize) -> Vec<SoundedNote> {
    let header = song.header();
    let mut fnum_lows = [0u8; OPL_CHANNELS as usize];
    let mut notes = Vec::new();
    let mut tick = 0u32;
    let mut index = 0u16;
    // Two passes through the loop at most: a song with fewer notes gives all it has.
    let mut passes = 0;
    while notes.len() < count && passes < 2 {
        let event = song.event(index);
        match event.register {
            register @ OPL_FNUM_LOW..0xA9 => {
                fnum_lows[usize::from(register - OPL_FNUM_LOW)] = event.value;
            }
            register @ OPL_KEY_BLOCK..0xB9 if event.value & OPL_KEY_ON != 0 => {
                let channel = register - OPL_KEY_BLOCK;
                let pitch = OplPitch::from_registers(fnum_lows[usize::from(channel)], event.value);
                notes.push(SoundedNote {
                    tick,
                    channel,
                    millihertz: pitch.millihertz(),
                });
            }
            _ => {}
        }
        tick += u32::from(event.delay);
        index += 1;
        if index == header.event_count {
            index = header.loop_from;
            passes += 1;
        }
    }
    notes.truncate(count);
    notes
}

/// The `MUSC` section of the songs in `paths`, in order (the title's first, then one for
/// each level): each compiled, then the table and the songs. Every error names its file.
pub fn music_section(paths: &[PathBuf]) -> Result<Vec<u8>, String> {
    if paths.is_empty() || paths.len() > usize::from(MAX_SONGS) {
        return Err(format!(
            "a pack's music holds 1 to {MAX_SONGS} songs, not {}",
            paths.len()
        ));
    }
    let songs = paths
        .iter()
        .map(|path| compile_file(path).map(|song| song.to_bytes()))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(section_of(&songs))
}

/// The `MUSC` section of songs already in bytes: the count, the table, the songs.
pub fn section_of(songs: &[Vec<u8>]) -> Vec<u8> {
    let mut section = Vec::new();
    section.extend((songs.len() as u16).to_le_bytes());
    section.extend([0, 0]);
    let mut offset = MUSIC_HEADER_LEN as usize + 4 * songs.len();
    for song in songs {
        section.extend((offset as u32).to_le_bytes());
        offset += song.len();
    }
    for song in songs {
        section.extend(song);
    }
    section
}

/// The arguments of `tools song`.
#[derive(Debug, clap::Args)]
pub struct SongArgs {
    /// The song scores to compile (.song)
    #[arg(value_name = "SCORE", required = true)]
    pub scores: Vec<PathBuf>,
}

/// `tools song SCORE...`: compiles each score as the packer would and prints its name, its
/// voices, how long its loop lasts, its events and bytes, and the first notes it keys on;
/// or every problem of it, each with its line.
pub fn cli(args: SongArgs) -> Result<(), String> {
    let mut failed = 0;
    for path in &args.scores {
        match compile_file(path) {
            Ok(song) => {
                let bytes = song.to_bytes();
                let opened = Song::open(bytes.as_slice()).map_err(|error| {
                    format!(
                        "{}: the compiled song is refused: {error:?}",
                        path.display()
                    )
                })?;
                let opening: Vec<String> = opening_notes(&opened, 8)
                    .iter()
                    .map(|note| format!("{:.2} Hz", f64::from(note.millihertz) / 1000.0))
                    .collect();
                let voices = song.events[..usize::from(song.header.loop_from)]
                    .iter()
                    .filter(|event| (OPL_FEEDBACK_CONNECTION..0xC9).contains(&event.register))
                    .count();
                println!(
                    "{}: ok, `{}`, {voices} voices, a loop of {:.1} s, {} events, {} bytes; first notes {}",
                    path.display(),
                    song.name,
                    song.loop_seconds(),
                    song.events.len(),
                    bytes.len(),
                    opening.join(", ")
                );
            }
            Err(problems) => {
                failed += 1;
                eprintln!("{problems}");
            }
        }
    }
    if failed == 0 {
        Ok(())
    } else {
        Err(format!("{failed} score(s) with problems"))
    }
}

/// Reads and compiles the score at `path`.
pub fn compile_file(path: &Path) -> Result<CompiledSong, String> {
    let name = path.display().to_string();
    let text =
        std::fs::read_to_string(path).map_err(|error| format!("{name}: cannot read: {error}"))?;
    compile(&text, &name)
}
