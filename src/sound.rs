//! Sound effects for the PC speaker: each effect a short sequence of notes, and the sequencer
//! that plays one, driven by the timer's tics.
//!
//! The PC speaker plays one square wave at a time, so an effect is a list of [`Note`]s (a
//! frequency, or a rest, held for some 70 Hz tics). The [`Sequencer`] is pure bookkeeping:
//! the platform starts an effect, tells it each frame how many tics have passed, and
//! programs the speaker whenever the tone it answers changes (see
//! [`crate::hardware::speaker_divisor`]). A new effect cuts off the one playing.

/// One note of an effect.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Note {
    /// The frequency in Hz, or 0 for a rest (the speaker off).
    pub hz: u16,
    /// How long it lasts, in 70 Hz timer tics (at least 1).
    pub tics: u8,
}

/// A note of `hz` Hz lasting `tics` tics.
const fn note(hz: u16, tics: u8) -> Note {
    Note { hz, tics }
}

/// The sound effects the game plays.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Effect {
    /// A door starts to open or close: a low rumble falling in pitch.
    Door,
    /// Treasure, health or ammunition picked up: a quick rising chirp.
    Pickup,
    /// A key picked up: a bright two-tone chime.
    Key,
    /// A push-wall starts to slide: a grinding low buzz.
    PushWall,
    /// A locked door refuses: two short low blips.
    Locked,
    /// The level's exit switch is thrown: a rising fanfare.
    Exit,
    /// The player fires a gun: a sharp crack.
    Shot,
    /// The player swings the knife: a short swish.
    Knife,
    /// An enemy fires: a duller crack.
    EnemyShot,
    /// An enemy notices the player: a barked high-low call.
    Alert,
    /// An enemy is killed: a falling cry.
    EnemyDeath,
    /// The player is hit: a low grunt.
    Hurt,
    /// The player is killed: a long fall.
    PlayerDeath,
}

impl Effect {
    /// How many effects there are.
    pub const COUNT: usize = 13;
    /// Every effect, in declaration order.
    pub const ALL: [Effect; Effect::COUNT] = [
        Effect::Door,
        Effect::Pickup,
        Effect::Key,
        Effect::PushWall,
        Effect::Locked,
        Effect::Exit,
        Effect::Shot,
        Effect::Knife,
        Effect::EnemyShot,
        Effect::Alert,
        Effect::EnemyDeath,
        Effect::Hurt,
        Effect::PlayerDeath,
    ];
}

const DOOR: [Note; 6] = [
    note(220, 2),
    note(196, 2),
    note(175, 2),
    note(156, 2),
    note(139, 3),
    note(123, 4),
];
const PICKUP: [Note; 4] = [note(880, 2), note(1175, 2), note(1568, 2), note(2093, 3)];
const KEY: [Note; 3] = [note(1319, 4), note(0, 1), note(1976, 6)];
const PUSH_WALL: [Note; 8] = [
    note(98, 3),
    note(87, 3),
    note(98, 3),
    note(87, 3),
    note(98, 3),
    note(87, 3),
    note(82, 4),
    note(73, 6),
];
const LOCKED: [Note; 3] = [note(147, 4), note(0, 3), note(147, 4)];
const EXIT: [Note; 5] = [
    note(523, 5),
    note(659, 5),
    note(784, 5),
    note(0, 2),
    note(1047, 12),
];

const SHOT: [Note; 3] = [note(1760, 1), note(440, 1), note(220, 2)];
const KNIFE: [Note; 2] = [note(3136, 1), note(2637, 1)];
const ENEMY_SHOT: [Note; 3] = [note(880, 1), note(294, 1), note(147, 2)];
const ALERT: [Note; 3] = [note(988, 4), note(0, 1), note(659, 6)];
const ENEMY_DEATH: [Note; 5] = [
    note(784, 3),
    note(659, 3),
    note(523, 4),
    note(392, 5),
    note(262, 8),
];
const HURT: [Note; 2] = [note(131, 3), note(110, 4)];
const PLAYER_DEATH: [Note; 6] = [
    note(392, 6),
    note(330, 6),
    note(262, 8),
    note(196, 10),
    note(147, 14),
    note(98, 24),
];

/// The notes of `effect`, in order.
pub const fn notes(effect: Effect) -> &'static [Note] {
    match effect {
        Effect::Door => &DOOR,
        Effect::Pickup => &PICKUP,
        Effect::Key => &KEY,
        Effect::PushWall => &PUSH_WALL,
        Effect::Locked => &LOCKED,
        Effect::Exit => &EXIT,
        Effect::Shot => &SHOT,
        Effect::Knife => &KNIFE,
        Effect::EnemyShot => &ENEMY_SHOT,
        Effect::Alert => &ALERT,
        Effect::EnemyDeath => &ENEMY_DEATH,
        Effect::Hurt => &HURT,
        Effect::PlayerDeath => &PLAYER_DEATH,
    }
}

/// Plays one effect at a time, note by note, as tics pass.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Sequencer {
    playing: Option<Effect>,
    note: u8,
    tics_left: u8,
}

impl Sequencer {
    /// A sequencer playing nothing.
    pub const fn new() -> Self {
        Self {
            playing: None,
            note: 0,
            tics_left: 0,
        }
    }

    /// Starts `effect` from its first note, cutting off whatever was playing.
    pub fn start(&mut self, effect: Effect) {
        self.playing = Some(effect);
        self.note = 0;
        self.tics_left = notes(effect)[0].tics;
    }

    /// Stops at once.
    pub fn stop(&mut self) {
        *self = Self::new();
    }

    /// The effect playing, if any.
    pub const fn playing(&self) -> Option<Effect> {
        self.playing
    }

    /// The frequency that should sound now, or `None` for silence (nothing playing, or a
    /// rest).
    pub fn tone(&self) -> Option<u16> {
        let effect = self.playing?;
        let hz = notes(effect)[usize::from(self.note)].hz;
        (hz != 0).then_some(hz)
    }

    /// Lets `tics` timer tics pass, moving through as many notes as they cover, and returns
    /// [`Sequencer::tone`] afterwards. An effect ends when its last note's time is up.
    pub fn advance(&mut self, tics: u32) -> Option<u16> {
        let mut tics = tics;
        while let Some(effect) = self.playing {
            if tics < u32::from(self.tics_left) {
                self.tics_left -= tics as u8;
                break;
            }
            tics -= u32::from(self.tics_left);
            let sequence = notes(effect);
            let next = usize::from(self.note) + 1;
            if next >= sequence.len() {
                self.stop();
            } else {
                self.note = next as u8;
                self.tics_left = sequence[next].tics;
            }
        }
        self.tone()
    }

    /// The whole state in one word, so the platform can keep it in a single atomic static:
    /// bits 0..8 the effect (0xFF for none), 8..16 the note, 16..24 the tics left.
    pub fn to_word(self) -> u32 {
        let effect = self.playing.map_or(0xFF, |effect| effect as u32);
        effect | u32::from(self.note) << 8 | u32::from(self.tics_left) << 16
    }

    /// The state [`Sequencer::to_word`] made; anything malformed reads as silence.
    pub fn from_word(word: u32) -> Self {
        let Some(&effect) = Effect::ALL.get((word & 0xFF) as usize) else {
            return Self::new();
        };
        let note = (word >> 8) as u8;
        if usize::from(note) >= notes(effect).len() {
            return Self::new();
        }
        Self {
            playing: Some(effect),
            note,
            tics_left: (word >> 16) as u8,
        }
    }
}

/// An OPL2 instrument for the effects on the AdLib: the modulator's and the carrier's
/// registers at 0x20 (tremolo, vibrato, sustain, key scaling, multiple), 0x40 (level),
/// 0x60 (attack, decay), 0x80 (sustain level, release) and 0xE0 (waveform), and the
/// channel's feedback and connection (0xC0).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OplPatch {
    /// The modulator's five registers.
    pub modulator: [u8; 5],
    /// The carrier's five registers.
    pub carrier: [u8; 5],
    /// Feedback (bits 1..4) and connection (bit 0).
    pub feedback: u8,
}

/// The operator registers' bases, in [`OplPatch`]'s order.
const OPL_OPERATOR_BASES: [u8; 5] = [0x20, 0x40, 0x60, 0x80, 0xE0];

impl OplPatch {
    /// The writes that put the patch on OPL channel `channel` (0..9): (register, value).
    pub fn writes(&self, channel: u8) -> [(u8, u8); 11] {
        let modulator = crate::music::OPL_OPERATOR_OFFSETS[usize::from(channel % 9)];
        let mut writes = [(0xC0 + channel % 9, self.feedback); 11];
        for (index, base) in OPL_OPERATOR_BASES.into_iter().enumerate() {
            writes[2 * index] = (base + modulator, self.modulator[index]);
            writes[2 * index + 1] = (base + modulator + 3, self.carrier[index]);
        }
        writes
    }
}

/// A gun: a bright noisy crack (strong feedback, a high modulator), dying at once.
const GUN: OplPatch = OplPatch {
    modulator: [0x0C, 0x00, 0xF8, 0x0F, 0x00],
    carrier: [0x01, 0x00, 0xF7, 0x0F, 0x00],
    feedback: 0x0E,
};
/// A voice: a reedy held tone, for the calls, cries and grunts.
const VOICE: OplPatch = OplPatch {
    modulator: [0x21, 0x1A, 0xF2, 0x14, 0x00],
    carrier: [0x21, 0x00, 0xF2, 0x24, 0x00],
    feedback: 0x0A,
};
/// A machine: a low buzzing held rumble, for doors and walls.
const MACHINE: OplPatch = OplPatch {
    modulator: [0x31, 0x10, 0xF1, 0x1F, 0x00],
    carrier: [0x21, 0x00, 0xF3, 0x1F, 0x00],
    feedback: 0x0C,
};
/// A chime: a bell-like ring, for pickups, keys and the exit.
const CHIME: OplPatch = OplPatch {
    modulator: [0x07, 0x25, 0xF5, 0x25, 0x00],
    carrier: [0x01, 0x00, 0xF4, 0x25, 0x00],
    feedback: 0x06,
};

/// The instrument `effect` plays on the AdLib (its notes are [`notes`], as on the speaker):
/// one of four, by what the effect is.
pub const fn opl_patch(effect: Effect) -> &'static OplPatch {
    match effect {
        Effect::Shot | Effect::Knife | Effect::EnemyShot => &GUN,
        Effect::Alert | Effect::EnemyDeath | Effect::Hurt | Effect::PlayerDeath => &VOICE,
        Effect::Door | Effect::PushWall | Effect::Locked => &MACHINE,
        Effect::Pickup | Effect::Key | Effect::Exit => &CHIME,
    }
}

/// Which device plays the effects: the mixer's choice, made once at the start of play.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EffectsDevice {
    /// None: sound is off.
    Off,
    /// The PC speaker, note by note ([`Sequencer`]).
    Speaker,
    /// An OPL channel of the AdLib ([`crate::music::EFFECTS_CHANNEL`]), the same notes with
    /// an instrument for each effect ([`opl_patch`]).
    Adlib,
    /// The Sound Blaster's DSP, the pack's digitised sounds ([`crate::digitised`]).
    Blaster,
}

/// What the player allowed: the command line's switches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EffectsAllowed {
    /// Effects at all (`/nosound` turns them off).
    pub sound: bool,
    /// The Sound Blaster (`/nosb` turns it off).
    pub blaster: bool,
    /// The AdLib, for effects (`/noadlib` turns it off).
    pub adlib: bool,
}

/// What was found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EffectsHardware {
    /// A Sound Blaster's DSP answered at the `BLASTER` port.
    pub dsp: bool,
    /// An AdLib answered its timer test.
    pub adlib: bool,
    /// The pack has its digitised sounds (a well-formed `DIGI` section).
    pub digitised: bool,
}

impl EffectsDevice {
    /// The device for `allowed` with `found`: the Sound Blaster when its DSP answered and
    /// the pack has the sounds, else the AdLib when it answered, else the speaker; nothing
    /// when sound is off. A device switched off is passed over for the next.
    pub const fn choose(allowed: EffectsAllowed, found: EffectsHardware) -> Self {
        if !allowed.sound {
            Self::Off
        } else if allowed.blaster && found.dsp && found.digitised {
            Self::Blaster
        } else if allowed.adlib && found.adlib {
            Self::Adlib
        } else {
            Self::Speaker
        }
    }

    /// Its name in `/probe`'s report: `off`, `speaker`, `adlib` or `blaster`.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Off => "off",
            Self::Speaker => "speaker",
            Self::Adlib => "adlib",
            Self::Blaster => "blaster",
        }
    }
}
