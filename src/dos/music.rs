//! The AdLib music in DOS: the OPL2's ports for the core's player, which the timer handler
//! steps every interrupt ([`super::timer`]), the song each part of the game plays, and the
//! silence at every way out.
//!
//! Music plays only where an AdLib answered the timer test at start (the cold segment's
//! [`super::sound_cards`]) and `/nomusic` was not given: the title's song on the title
//! screen (and after the game's end), each level's own in play, its demo and its tally. The
//! player reads the song in place, in the pack's far memory ([`FarSpan`]), a few bytes an
//! event.
//!
//! [`FarSpan`]: super::far::FarSpan

use core::sync::atomic::{AtomicBool, AtomicU8, Ordering};

use magic_rays::music::Opl;
use magic_rays::pack::Pack;
use magic_rays::session::{Phase, Session};
use magic_rays::sound_cards::{ADLIB_DATA, ADLIB_STATUS};

use super::far::FarBlock;
use super::port::Port;
use super::segments;
use super::timer::with_handler_state;

/// Reads of the status port after selecting an OPL register, and after writing its value:
/// the 3.3 and 23 microseconds an OPL2 needs, at about a microsecond a read on the ISA bus.
const SELECT_READS: u8 = 6;
const WRITE_READS: u8 = 35;
/// [`PLAYING_FOR`] when no song was asked for yet.
const NO_SONG: u8 = 0xFF;

/// Whether music plays: an AdLib answered and `/nomusic` was not given.
static ENABLED: AtomicBool = AtomicBool::new(false);
/// The level whose song was last started (0: the title's), or [`NO_SONG`].
static PLAYING_FOR: AtomicU8 = AtomicU8::new(NO_SONG);

/// The AdLib's ports, 0x388 (register select, and status) and 0x389 (data), as the player's
/// [`Opl`].
pub struct Adlib;

impl Adlib {
    /// Reads the status port `times` times, for the time it takes.
    fn wait(times: u8) {
        for _ in 0..times {
            // SAFETY: reading the OPL's status port has no side effect.
            let _ = unsafe { Port::<u8>::new(ADLIB_STATUS).read() };
        }
    }
}

impl Opl for Adlib {
    fn write(&mut self, register: u8, value: u8) {
        // SAFETY: a register the core's player writes (a song's, which never touches the
        // timers nor the test register) and its value, with the waits the chip needs.
        unsafe { Port::<u8>::new(ADLIB_STATUS).write(register) };
        Self::wait(SELECT_READS);
        // SAFETY: as above.
        unsafe { Port::<u8>::new(ADLIB_DATA).write(value) };
        Self::wait(WRITE_READS);
    }
}

/// Turns the music on when `wanted` (no `/nomusic`) and an AdLib answers (the cold
/// segment's timer test, about 110 ms): call before the timer is hooked.
pub fn enable(pack: &Pack<FarBlock>, wanted: bool) {
    ENABLED.store(wanted && segments::adlib_present(pack), Ordering::Relaxed);
}

/// Starts the song the session's part of the game plays, when it is not the one playing
/// already: the title's on the title screen, after the last level and after the game's end,
/// the level's own otherwise. A pack without that song stops the music.
pub fn follow(pack: &Pack<FarBlock>, session: &Session) {
    if !ENABLED.load(Ordering::Relaxed) {
        return;
    }
    let wanted = match session.phase() {
        Phase::Title | Phase::Victory | Phase::GameOver => 0,
        _ => session.level(),
    };
    if PLAYING_FOR.swap(wanted, Ordering::Relaxed) == wanted {
        return;
    }
    let song = segments::song(pack, wanted);
    with_handler_state(|state| match song {
        Some(song) => state.music.play(song, &mut Adlib),
        None => {
            state.music.stop(&mut Adlib);
        }
    });
}

/// Stops the music, its notes keyed off: the AdLib is silent. Safe to call at any time.
pub fn silence() {
    if ENABLED.load(Ordering::Relaxed) {
        with_handler_state(|state| state.music.stop(&mut Adlib));
        PLAYING_FOR.store(NO_SONG, Ordering::Relaxed);
    }
}
