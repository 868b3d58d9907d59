//! What a run of the play loop draws with and plays: the values [`super::play::run`] owns,
//! lent as one [`Run`] to its instruments and to the pause (the menus), which is why it has
//! a module of its own rather than the play loop's (the pause is called from the loop).

use magic_rays::hud::HudArt;
use magic_rays::map::Map;
use magic_rays::pack::PackError;
use magic_rays::session::Session;

use super::segments::{self, ColdLevels};
use super::textures::WallColumns;
use super::vga::BackBuffer;

/// What a run draws with, and the state it plays: the play loop's own values, lent to its
/// instruments (by reference, so that none of them is copied on the stack).
pub struct Run<'a> {
    /// The levels, loaded by the cold segment (so that decoding a level takes none of the
    /// main segment's room).
    pub levels: &'a ColdLevels<'a>,
    /// The game.
    pub session: &'a mut Session,
    /// The level's grid.
    pub map: &'a mut Map,
    /// The VGA pages.
    pub frame: &'a mut BackBuffer,
    /// The walls' texture columns.
    pub textures: &'a WallColumns<'a>,
    /// The status bar's and the text's art.
    pub art: &'a HudArt,
    /// The palette, 256 x RGB.
    pub palette: &'a [u8; 768],
}

impl Run<'_> {
    /// Draws the session's view into the page being made.
    pub fn draw(&mut self) {
        let session = &*self.session;
        if !session.show_automap() {
            session.draw_view(&mut *self.frame, self.map, self.textures);
        }
        if session.has_overlay() {
            segments::draw_overlay(self.frame, session, self.map, self.art);
        }
    }

    /// Goes on to the next level from the level-complete screen; false in any other phase.
    pub fn next_level(&mut self) -> Result<bool, PackError> {
        self.session.next_level(self.levels, self.map)
    }
}
