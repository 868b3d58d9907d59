//! The AdLib music in DOS: whether it plays, and the song each part of the game plays. The
//! core's player is the timer handler's, stepped every interrupt ([`super::timer`]), and
//! writes to the AdLib's ports ([`super::adlib`]); every way out stops it
//! ([`super::timer::stop_music`]).
//!
//! Music plays only where an AdLib answered the timer test at start (the cold segment's
//! `sound_cards`), `/nomusic` was not given and the options (`MAGICRAY.CFG`, the menu) have
//! it on, at the options' volume, both applied the frame they change: the title's song on
//! the title screen (and after the game's end), each level's own in play, its demo and its
//! tally. The player reads the song in place, in the pack's far memory ([`FarSpan`]), a few
//! bytes an event.
//!
//! [`FarSpan`]: super::far::FarSpan

use core::sync::atomic::{AtomicBool, AtomicU8, Ordering};

use magic_rays::config::Options as Settings;
use magic_rays::pack::Pack;
use magic_rays::session::{Phase, Session};

use super::adlib::Adlib;
use super::far::FarBlock;
use super::segments;
use super::timer::with_handler_state;

/// [`PLAYING_FOR`] when no song was asked for yet.
const NO_SONG: u8 = 0xFF;

/// Whether music plays: an AdLib answered and `/nomusic` was not given.
static ENABLED: AtomicBool = AtomicBool::new(false);
/// The options' music as last applied by [`follow`]: bit 7 on, the volume below; no options
/// ever have [`NO_SONG`].
static APPLIED: AtomicU8 = AtomicU8::new(NO_SONG);
/// The level whose song was last started (0: the title's), or [`NO_SONG`].
static PLAYING_FOR: AtomicU8 = AtomicU8::new(NO_SONG);

/// Turns the music on when `wanted`: an AdLib answered (the cold segment's timer test) and
/// `/nomusic` was not given.
pub fn enable(wanted: bool) {
    ENABLED.store(wanted, Ordering::Relaxed);
}

/// Applies the options' music switch and volume when they changed (off: the song stopped,
/// and nothing more is written to the AdLib), then, with the music on, starts the song the
/// session's part of the game plays when it is not the one playing already: the title's on
/// the title screen, after the last level and after the game's end, the level's own
/// otherwise. A pack without that song stops the music.
pub fn follow(pack: &Pack<FarBlock>, session: &Session, settings: &Settings) {
    if !ENABLED.load(Ordering::Relaxed) {
        return;
    }
    let on = settings.music;
    let applied = u8::from(on) << 7 | settings.music_volume;
    if APPLIED.swap(applied, Ordering::Relaxed) != applied {
        if !on {
            PLAYING_FOR.store(NO_SONG, Ordering::Relaxed);
        }
        with_handler_state(|state| {
            if !on {
                state.music.stop(&mut Adlib);
            }
            state.music.set_volume(settings.music_volume, &mut Adlib);
        });
    }
    if !on {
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
