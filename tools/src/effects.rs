//! The Sound Blaster's digitised effects, synthesised here: one 8-bit unsigned mono sound
//! for each of the game's effects ([`Effect`]), packed as the `DIGI` section
//! ([`magic_rays::digitised`] has its layout).
//!
//! Nothing is recorded or taken from elsewhere: each sound is made from a few oscillators
//! (sine, square, sawtooth), a seeded noise (xorshift, a seed for each effect, so the bytes
//! are the same on every build) and envelopes, at [`RATE`] Hz: 2.6 s in all, 18 KB. The sounds are this
//! project's and dedicated to the public domain like the art (`tools/assets/LICENSE-ART.md`).
//!
//! What each is meant to sound like: the player's shot a sharp crack (a noise burst on a low
//! thump), an enemy's a duller one (the noise low-passed), the knife a swish of high noise,
//! a door a falling low rumble, a push-wall a grinding buzz, an alert a barked two-tone
//! call, a death a falling cry (longer for the player), a hurt a low grunt, a pickup a
//! rising chirp, a key a two-tone chime, a locked door two low blips and the exit a rising
//! arpeggio.

use std::f64::consts::TAU;

use magic_rays::digitised::{
    DIGITISED_HEADER_LEN, ENTRY_LEN, MAX_RATE, MAX_SOUND_LEN, MIN_RATE, SILENCE,
};
use magic_rays::sound::Effect;

/// The sample rate of every sound, in Hz: Wolfenstein 3D's digitised sounds' (about
/// 7 kHz). The pack lives in conventional memory, where a recording, the pack and the
/// scalers leave a few tens of KiB free, and the sounds and their DMA buffer must fit in it.
pub const RATE: u16 = 7000;

/// A seeded noise: xorshift32, giving values in -1..1.
struct Noise(u32);

impl Noise {
    fn next(&mut self) -> f64 {
        let mut x = self.0;
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        self.0 = x;
        f64::from(x) / f64::from(u32::MAX) * 2.0 - 1.0
    }
}

/// A one-pole low-pass filter: `amount` of the way to the input each sample (0..=1).
struct LowPass {
    amount: f64,
    value: f64,
}

impl LowPass {
    const fn new(amount: f64) -> Self {
        Self { amount, value: 0.0 }
    }

    fn filter(&mut self, input: f64) -> f64 {
        self.value += self.amount * (input - self.value);
        self.value
    }
}

/// An oscillator whose frequency may change from sample to sample: its phase in turns.
#[derive(Default)]
struct Oscillator {
    phase: f64,
}

impl Oscillator {
    /// Moves on one sample at `hz` and gives the phase (0..1) reached.
    fn step(&mut self, hz: f64) -> f64 {
        self.phase = (self.phase + hz / f64::from(RATE)).fract();
        self.phase
    }

    fn sine(&mut self, hz: f64) -> f64 {
        (self.step(hz) * TAU).sin()
    }

    fn square(&mut self, hz: f64) -> f64 {
        if self.step(hz) < 0.5 { 1.0 } else { -1.0 }
    }

    fn saw(&mut self, hz: f64) -> f64 {
        self.step(hz) * 2.0 - 1.0
    }
}

/// An envelope that rises over `attack` seconds and then decays by `e` every `decay`
/// seconds, at `t` seconds.
fn envelope(t: f64, attack: f64, decay: f64) -> f64 {
    if t < attack {
        t / attack
    } else {
        (-(t - attack) / decay).exp()
    }
}

/// The shape from `from` to `to` at `t` of `length`, straight.
fn glide(from: f64, to: f64, t: f64, length: f64) -> f64 {
    from + (to - from) * (t / length).min(1.0)
}

/// How long each effect's sound is, in seconds.
const fn seconds(effect: Effect) -> f64 {
    match effect {
        Effect::Shot => 0.14,
        Effect::Knife => 0.08,
        Effect::EnemyShot => 0.15,
        Effect::Door => 0.22,
        Effect::PushWall => 0.25,
        Effect::Alert => 0.22,
        Effect::EnemyDeath => 0.28,
        Effect::PlayerDeath => 0.42,
        Effect::Hurt => 0.12,
        Effect::Pickup => 0.10,
        Effect::Key => 0.18,
        Effect::Locked => 0.18,
        Effect::Exit => 0.28,
    }
}

/// The sound of `effect`: 8-bit unsigned samples at [`RATE`] Hz, 0x80 the silence, the
/// same bytes every time.
pub fn synthesise(effect: Effect) -> Vec<u8> {
    let length = seconds(effect);
    let count = (length * f64::from(RATE)) as usize;
    let mut noise = Noise(0x9E37_79B9 ^ (effect as u32 + 1).wrapping_mul(0x85EB_CA6B));
    let mut low = LowPass::new(0.25);
    let mut high = LowPass::new(0.1);
    let mut first = Oscillator::default();
    let mut second = Oscillator::default();
    let mut samples = Vec::with_capacity(count);
    for index in 0..count {
        let t = index as f64 / f64::from(RATE);
        let value = match effect {
            Effect::Shot => {
                let crack = noise.next() * envelope(t, 0.001, 0.03);
                let thump = first.sine(glide(160.0, 50.0, t, 0.08)) * envelope(t, 0.002, 0.05);
                0.8 * crack + 0.6 * thump
            }
            Effect::EnemyShot => {
                let crack = low.filter(noise.next()) * 2.0 * envelope(t, 0.001, 0.04);
                let thump = first.sine(glide(120.0, 40.0, t, 0.1)) * envelope(t, 0.002, 0.06);
                0.8 * crack + 0.6 * thump
            }
            Effect::Knife => {
                let white = noise.next();
                let hiss = white - high.filter(white);
                hiss * (t / length * std::f64::consts::PI).sin()
            }
            Effect::Door => {
                let rumble = low.filter(noise.next()) * 2.5;
                let hum = first.square(glide(70.0, 45.0, t, length)) * 0.3;
                (rumble + hum) * envelope(t, 0.02, 0.15)
            }
            Effect::PushWall => {
                let grind = low.filter(noise.next()) * 2.5;
                let buzz = first.saw(55.0) * 0.4;
                let shake = 0.6 + 0.4 * second.sine(18.0);
                (grind + buzz) * shake * envelope(t, 0.03, 0.3)
            }
            Effect::Alert => {
                let pitch = if t < 0.1 { 700.0 } else { 470.0 };
                let vibrato = 1.0 + 0.02 * second.sine(30.0);
                let call = first.saw(pitch * vibrato);
                let gate = if (0.09..0.115).contains(&t) { 0.0 } else { 1.0 };
                (call * 1.6).clamp(-1.0, 1.0) * 0.7 * gate * envelope(t, 0.005, 0.2)
            }
            Effect::EnemyDeath => {
                let cry = first.saw(glide(620.0, 140.0, t, length));
                cry * 0.7 * envelope(t, 0.01, 0.18) + 0.1 * noise.next() * envelope(t, 0.0, 0.1)
            }
            Effect::PlayerDeath => {
                let cry = first.saw(glide(420.0, 60.0, t, length));
                let under = second.square(glide(210.0, 30.0, t, length)) * 0.3;
                (cry * 0.6 + under) * envelope(t, 0.01, 0.35)
            }
            Effect::Hurt => {
                let grunt = first.saw(glide(150.0, 105.0, t, length));
                (grunt * 0.7 + 0.2 * low.filter(noise.next())) * envelope(t, 0.005, 0.08)
            }
            Effect::Pickup => {
                first.square(glide(900.0, 2100.0, t, length)) * 0.5 * envelope(t, 0.002, 0.07)
            }
            Effect::Key => {
                let (pitch, start) = if t < 0.07 {
                    (1319.0, 0.0)
                } else {
                    (1976.0, 0.07)
                };
                let bell = first.sine(pitch) + 0.3 * second.sine(pitch * 2.0);
                bell * 0.6 * envelope(t - start, 0.002, 0.08)
            }
            Effect::Locked => {
                let on = t < 0.07 || (0.11..0.18).contains(&t);
                if on { first.square(147.0) * 0.5 } else { 0.0 }
            }
            Effect::Exit => {
                let notes = [523.0, 659.0, 784.0, 1047.0];
                let step = ((t / 0.07) as usize).min(notes.len() - 1);
                let start = step as f64 * 0.07;
                let tone = first.square(notes[step]) * 0.3 + second.sine(notes[step]) * 0.3;
                tone * envelope(t - start, 0.003, if step == 3 { 0.15 } else { 0.06 })
            }
        };
        let level = (value.clamp(-1.0, 1.0) * 127.0).round() as i32;
        samples.push((i32::from(SILENCE) + level) as u8);
    }
    samples
}

/// The `DIGI` section of `sounds` (one for each effect, in [`Effect::ALL`] order, each at
/// `rate` Hz).
pub fn digitised_section(sounds: &[(Vec<u8>, u16)]) -> Result<Vec<u8>, String> {
    if sounds.len() != Effect::COUNT {
        return Err(format!(
            "the digitised effects are {} sounds, not {}",
            Effect::COUNT,
            sounds.len()
        ));
    }
    let table_len = (DIGITISED_HEADER_LEN + ENTRY_LEN * Effect::COUNT as u32) as usize;
    let mut section = Vec::new();
    section.extend((Effect::COUNT as u16).to_le_bytes());
    section.extend(0u16.to_le_bytes());
    let mut offset = table_len;
    for (bytes, rate) in sounds {
        let len = u16::try_from(bytes.len())
            .ok()
            .filter(|&len| (1..=MAX_SOUND_LEN).contains(&len))
            .ok_or_else(|| {
                format!(
                    "a sound of {} bytes is not 1 to {MAX_SOUND_LEN}",
                    bytes.len()
                )
            })?;
        if !(MIN_RATE..=MAX_RATE).contains(rate) {
            return Err(format!(
                "a sound at {rate} Hz is not at {MIN_RATE} to {MAX_RATE}"
            ));
        }
        section.extend((offset as u32).to_le_bytes());
        section.extend(len.to_le_bytes());
        section.extend(rate.to_le_bytes());
        offset += bytes.len();
    }
    for (bytes, _) in sounds {
        section.extend(bytes);
    }
    Ok(section)
}

/// The `DIGI` section of every effect's [`synthesise`]d sound.
pub fn effects_section() -> Vec<u8> {
    let sounds: Vec<_> = Effect::ALL
        .iter()
        .map(|&effect| (synthesise(effect), RATE))
        .collect();
    digitised_section(&sounds).expect("every synthesised sound fits the section")
}
