//! The first stage of a frame: the ceiling and the floor, in solid colours.
//!
//! Walls are drawn over this afterwards, so every view pixel a wall does not cover shows
//! the ceiling (above the horizon) or the floor (below it). Two row fills are the cheapest
//! way to touch every pixel once, and the DOS screen turns them into `rep stosd`.

use crate::map::Map;
use crate::screen::Screen;
use crate::view::{HORIZON, VIEW_HEIGHT};

/// Fills the view's rows above the horizon with the map's ceiling colour and the rows from
/// the horizon down to [`VIEW_HEIGHT`] with its floor colour.
pub fn draw_ceiling_and_floor<S: Screen + ?Sized>(screen: &mut S, map: &Map) {
    screen.fill_rows(0, HORIZON, map.ceiling);
    screen.fill_rows(HORIZON, VIEW_HEIGHT, map.floor);
}
