//! The AdLib's ports as the core's [`Opl`]: where the music player's writes go, with the
//! waits an OPL2 needs after each, from the timer's handler ([`super::timer`]).

use magic_rays::music::Opl;
use magic_rays::sound_cards::{ADLIB_DATA, ADLIB_STATUS};

use super::port::Port;

/// Reads of the status port after selecting an OPL register, and after writing its value:
/// the 3.3 and 23 microseconds an OPL2 needs, at about a microsecond a read on the ISA bus.
const SELECT_READS: u8 = 6;
const WRITE_READS: u8 = 35;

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
