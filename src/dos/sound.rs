//! The PC speaker: PIT channel 2 as a square-wave generator, gated through port 0x61; and
//! the effects' other devices: the AdLib's effects channel, which plays the same notes, and
//! the Sound Blaster ([`super::blaster`], in the main image).
//!
//! The play loop calls [`start`] when something happens and [`tick`] once a frame with the
//! timer tics that passed; the core's [`Sequencer`] says which tone should sound and this
//! module reprograms the PIT only when that changes. Nothing here runs in an interrupt
//! handler (INT 8 counts tics and steps the AdLib's music, never the speaker). [`silence`]
//! turns the speaker off; the exit path calls it, so the speaker is quiet on every way out.
//! [`set_enabled`] (`false` for a `/nosound` switch) silences everything and makes [`start`]
//! do nothing.

use core::sync::atomic::{AtomicBool, AtomicU16, AtomicU32, Ordering};

use magic_rays::hardware::{PIT_CHANNEL_2_SQUARE_WAVE, SPEAKER_ENABLE_BITS, speaker_divisor};
use magic_rays::sound::{Effect, Sequencer};

#[cfg(not(feature = "cold"))]
use magic_rays::music::{EFFECTS_CHANNEL, OPL_FNUM_LOW, OPL_KEY_BLOCK, OPL_KEY_ON, Opl, OplPitch};
#[cfg(not(feature = "cold"))]
use magic_rays::sound::opl_patch;

#[cfg(not(feature = "cold"))]
use super::adlib::Adlib;
use super::port::Port;
#[cfg(not(feature = "cold"))]
use super::timer::with_handler_state;

/// The PIT's mode/command register.
const PIT_COMMAND: Port<u8> = Port::new(0x43);
/// PIT channel 2's data port: the divisor, low byte then high byte.
const PIT_CHANNEL_2: Port<u8> = Port::new(0x42);
/// The system control port B: bits 0 and 1 gate the speaker.
const SPEAKER_CONTROL: Port<u8> = Port::new(0x61);

/// Whether sound is on.
static ENABLED: AtomicBool = AtomicBool::new(true);
/// Whether the effects' notes go to the AdLib's effects channel instead of the speaker.
#[cfg(not(feature = "cold"))]
static ON_ADLIB: AtomicBool = AtomicBool::new(false);

/// Sends the effects' notes to the AdLib's effects channel ([`EFFECTS_CHANNEL`], which the
/// music leaves alone) from now on: for play, when the mixer chose the AdLib.
#[cfg(not(feature = "cold"))]
pub fn use_adlib() {
    ON_ADLIB.store(true, Ordering::Relaxed);
}

/// Writes `writes` to the AdLib with interrupts off: the timer's handler writes the music's
/// registers, and a write of its between a register's select and its value would land in
/// the wrong one.
#[cfg(not(feature = "cold"))]
fn write_adlib(writes: &[(u8, u8)]) {
    with_handler_state(|_| {
        for &(register, value) in writes {
            Adlib.write(register, value);
        }
    });
}
/// The sequencer's state ([`Sequencer::to_word`]).
static SEQUENCER: AtomicU32 = AtomicU32::new(0xFF);
/// The frequency the speaker is sounding, 0 when off.
static SOUNDING: AtomicU16 = AtomicU16::new(0);

/// Turns sound on or off; off silences the speaker (and a Sound Blaster playing the
/// effects) at once.
pub fn set_enabled(enabled: bool) {
    ENABLED.store(enabled, Ordering::Relaxed);
    if !enabled {
        SEQUENCER.store(Sequencer::new().to_word(), Ordering::Relaxed);
        silence();
        #[cfg(not(feature = "cold"))]
        super::blaster::silence();
    }
}

/// Starts `effect` on the effects' device (the Sound Blaster when one was set up for them,
/// [`super::blaster`], else the speaker), cutting off the one playing; does nothing while
/// sound is off.
pub fn start(effect: Effect) {
    if !ENABLED.load(Ordering::Relaxed) {
        return;
    }
    #[cfg(not(feature = "cold"))]
    if super::blaster::playing_effects() {
        super::blaster::play(effect);
        return;
    }
    #[cfg(not(feature = "cold"))]
    if ON_ADLIB.load(Ordering::Relaxed) {
        // The note playing keyed off first: the new instrument starts from silence.
        SOUNDING.store(0, Ordering::Relaxed);
        write_adlib(&[(OPL_KEY_BLOCK + EFFECTS_CHANNEL, 0)]);
        write_adlib(&opl_patch(effect).writes(EFFECTS_CHANNEL));
    }
    let mut sequencer = Sequencer::new();
    sequencer.start(effect);
    SEQUENCER.store(sequencer.to_word(), Ordering::Relaxed);
    sound(sequencer.tone());
}

/// Lets `tics` timer tics pass for the effect playing and updates the speaker.
pub fn tick(tics: u32) {
    let mut sequencer = Sequencer::from_word(SEQUENCER.load(Ordering::Relaxed));
    if sequencer.playing().is_none() {
        return;
    }
    let tone = sequencer.advance(tics);
    SEQUENCER.store(sequencer.to_word(), Ordering::Relaxed);
    sound(tone);
}

/// Makes the speaker sound `tone` (or be silent), reprogramming only what changed.
fn sound(tone: Option<u16>) {
    let hz = tone.unwrap_or(0);
    if SOUNDING.swap(hz, Ordering::Relaxed) == hz {
        return;
    }
    if hz == 0 {
        silence();
        return;
    }
    #[cfg(not(feature = "cold"))]
    if ON_ADLIB.load(Ordering::Relaxed) {
        if let Some(pitch) = OplPitch::from_hz(hz) {
            write_adlib(&[
                (OPL_FNUM_LOW + EFFECTS_CHANNEL, pitch.fnum as u8),
                (
                    OPL_KEY_BLOCK + EFFECTS_CHANNEL,
                    OPL_KEY_ON | pitch.block << 2 | (pitch.fnum >> 8) as u8,
                ),
            ]);
        }
        return;
    }
    let [low, high] = speaker_divisor(hz).to_le_bytes();
    // SAFETY: the command selects channel 2 (the speaker's, which nothing else here uses),
    // square wave, low then high byte; channel 0's rate is untouched. Port 0x61 is read,
    // its two speaker bits set, and written back, so its other bits keep their values.
    unsafe {
        PIT_COMMAND.write(PIT_CHANNEL_2_SQUARE_WAVE);
        PIT_CHANNEL_2.write(low);
        PIT_CHANNEL_2.write(high);
        SPEAKER_CONTROL.write(SPEAKER_CONTROL.read() | SPEAKER_ENABLE_BITS);
    }
}

/// Turns the speaker off (port 0x61 bits 0 and 1 cleared), and the AdLib's effects channel
/// when the effects play there. Safe to call at any time.
pub fn silence() {
    SOUNDING.store(0, Ordering::Relaxed);
    #[cfg(not(feature = "cold"))]
    if ON_ADLIB.load(Ordering::Relaxed) {
        write_adlib(&[(OPL_KEY_BLOCK + EFFECTS_CHANNEL, 0)]);
    }
    // SAFETY: clearing the two speaker bits of port 0x61 only stops the speaker; the
    // other bits are read and written back unchanged.
    unsafe { SPEAKER_CONTROL.write(SPEAKER_CONTROL.read() & !SPEAKER_ENABLE_BITS) };
}

/// Whether the speaker is switched on now (port 0x61 bits 0 and 1), whoever switched it.
pub fn is_sounding() -> bool {
    // SAFETY: reading port 0x61 has no side effect on the speaker or the keyboard controller.
    unsafe { SPEAKER_CONTROL.read() & SPEAKER_ENABLE_BITS == SPEAKER_ENABLE_BITS }
}
