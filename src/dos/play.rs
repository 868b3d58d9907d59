//! The play loop: mode 13h, the game world updated and drawn each frame, Esc to quit.

use magic_rays::pack::Pack;

use super::bios;
use super::exit::{self, ExitCode};
use super::far::FarBlock;

/// Plays until Esc.
pub fn run(_pack: &Pack<FarBlock>) -> ! {
    exit::enter_mode_13h();
    bios::wait_key();
    exit::exit(ExitCode::Ok)
}
