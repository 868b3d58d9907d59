//! The player and its movement: where the player is, which way they face, how many tics
//! have passed, and how [`Controls`] move them through a [`Map`] without entering walls.
//!
//! Time is counted in tics of the 70 Hz timer, not in frames. The one update of the play
//! state, [`crate::world::World::update`], applies a frame's tics one at a time (each a
//! [`Player::tic`] and then the world's own), each with the same integer arithmetic, so
//! seven tics in one call land exactly where seven calls of one tic do. That is what makes the movement the
//! same at any frame rate, and what lets an emulator test predict the final position from
//! the start and the tics each key was held.
//!
//! Collision treats the player as a square of side 2 x [`PLAYER_RADIUS`] around its
//! position and moves it one axis at a time: first along x, stopping flush with the face of
//! the first wall cell the square would overlap, then along y the same way. Blocking one
//! axis leaves the other free, so walking into a wall at an angle slides along it, and since
//! the square never overlaps a wall cell it cannot cut a corner either. Unlike the ray
//! caster, which sees open space beyond the grid, collision counts everything outside the
//! grid as wall, so the player cannot walk off a map that is not closed.
//!
//! What blocks is asked through [`Solid`]: a bare [`Map`] blocks with its walls; the world
//! (`crate::world`) adds closed doors, a sliding push-wall and solid scenery.

use crate::camera::{Camera, Vector};
use crate::controls::Controls;
use crate::fixed::Fixed;
use crate::map::{EMPTY, Map, Start};
use crate::trig;

/// Timer tics per second: the PIT is set to 70 Hz, the VGA's refresh rate.
pub const TICS_PER_SECOND: u32 = 70;

// Movement is Wolfenstein 3D's, in its own units (WL_PLAY.C, WL_AGENT.C): a tic moves
// BASEMOVE 35 (RUNMOVE 70 running) times MOVESCALE 150 (BACKMOVESCALE 100 backing up)
// 1/65536 tiles, and turns BASEMOVE / ANGLESCALE 20 = 1.75 degrees (3.5 running).

/// Distance walked in one tic: 35 x 150 = 5250/65536 tile, 5.61 tiles a second.
pub const WALK_STEP: Fixed = Fixed(35 * 150);
/// Distance run in one tic (Shift held): 70 x 150 = 10500/65536 tile, 11.2 tiles a second.
pub const RUN_STEP: Fixed = Fixed(70 * 150);
/// Distance backed up in one tic: 35 x 100 = 3500/65536 tile, 3.74 tiles a second.
pub const BACK_STEP: Fixed = Fixed(35 * 100);
/// Distance backed up in one tic while running: 70 x 100, 7.48 tiles a second.
pub const RUN_BACK_STEP: Fixed = Fixed(70 * 100);
/// Fine angle steps turned in one tic while walking: 1.75 degrees is 19.9 of the 4096 a
/// turn, so 20 (123.0 degrees a second). A whole number keeps turning exact: the angle
/// never gathers rounding errors.
pub const WALK_TURN_STEP: u16 = 20;
/// Fine angle steps turned in one tic while running: 3.5 degrees, 39.8 steps, so 40
/// (246.1 degrees a second).
pub const RUN_TURN_STEP: u16 = 40;

/// Half the side of the square the player occupies: 0.3 tile (19660/65536), the bench's
/// nose-to-wall distance. The eye is never nearer a wall than this, which keeps the wall
/// columns' heights bounded.
pub const PLAYER_RADIUS: Fixed = Fixed::from_ratio(3, 10);

/// One tic's share of `tiles_per_second`, rounded to nearest.
pub const fn step_per_tic(tiles_per_second: i32) -> Fixed {
    let tics = TICS_PER_SECOND as i32;
    Fixed((tiles_per_second * Fixed::ONE.0 + tics / 2) / tics)
}

/// The player: a position in tiles and a facing in fine angle steps.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Player {
    /// East position in tiles (the centre of the player's square).
    pub x: Fixed,
    /// South position in tiles.
    pub y: Fixed,
    /// Facing in fine angle steps, `0..trig::ANGLES`: 0 east, a quarter turn south.
    pub angle: u16,
}

impl Player {
    /// The player at the centre of the start cell, facing the start's angle.
    pub const fn at_start(start: Start) -> Self {
        Self {
            x: Fixed(Fixed::from_int(start.x as i32).0 + Fixed::HALF.0),
            y: Fixed(Fixed::from_int(start.y as i32).0 + Fixed::HALF.0),
            angle: start.angle % trig::ANGLES,
        }
    }

    /// The renderer's eye: at the player's position, looking the player's way.
    pub const fn camera(&self) -> Camera {
        Camera::new(self.x, self.y, self.angle)
    }

    /// Turns by `steps` fine angle steps, positive to the right; wraps around a full turn.
    pub const fn turn(&mut self, steps: i16) {
        self.angle = self.camera().turned(steps).angle;
    }

    /// Moves by `delta`, x first and then y, each stopped flush against the first solid
    /// cell (a wall, or the edge of the grid, for a bare map) the player's square would
    /// overlap. Any delta is safe, however long: every cell line the square sweeps over is
    /// checked.
    pub fn slide<W: Solid + ?Sized>(&mut self, solid: &W, delta: Vector) {
        let (top, bottom) = (lowest_cell(self.y), highest_cell(self.y));
        self.x = move_along_axis(self.x, delta.x, |column| {
            (top..=bottom).any(|row| solid.is_solid(column, row))
        });
        let (left, right) = (lowest_cell(self.x), highest_cell(self.x));
        self.y = move_along_axis(self.y, delta.y, |row| {
            (left..=right).any(|column| solid.is_solid(column, row))
        });
    }

    /// Whether the player's square overlaps cell (x, y) (touching its edge does not count).
    pub const fn overlaps_cell(&self, x: i32, y: i32) -> bool {
        lowest_cell(self.x) <= x
            && x <= highest_cell(self.x)
            && lowest_cell(self.y) <= y
            && y <= highest_cell(self.y)
    }

    /// One tic of the controls: turn, then move along the new facing, stopped by `solid`.
    pub fn tic<W: Solid + ?Sized>(&mut self, solid: &W, controls: &Controls) {
        let backing_up = controls.backward && !controls.forward;
        let (step, turn_step) = match (controls.run, backing_up) {
            (true, false) => (RUN_STEP, RUN_TURN_STEP as i16),
            (true, true) => (RUN_BACK_STEP, RUN_TURN_STEP as i16),
            (false, false) => (WALK_STEP, WALK_TURN_STEP as i16),
            (false, true) => (BACK_STEP, WALK_TURN_STEP as i16),
        };
        let turning = i16::from(controls.turn_right) - i16::from(controls.turn_left);
        self.turn(turning * turn_step);
        if let Some(offset) = walking_offset(controls) {
            let heading = self.angle.wrapping_add(offset) % trig::ANGLES;
            let delta = Vector {
                x: trig::cos(heading).mul(step),
                y: trig::sin(heading).mul(step),
            };
            self.slide(solid, delta);
        }
    }
}

/// What the player cannot walk into, cell by cell.
pub trait Solid {
    /// Whether cell (x, y) blocks the player. Cells outside the grid should.
    fn is_solid(&self, x: i32, y: i32) -> bool;
}

/// A bare map blocks with its walls and everything outside the grid.
impl Solid for Map {
    fn is_solid(&self, x: i32, y: i32) -> bool {
        self.cell(x, y) != Some(EMPTY)
    }
}

/// The first cell (along one axis) the player's square overlaps when centred at `centre`.
/// A square whose edge lies exactly on a cell boundary does not overlap the cell beyond it.
pub const fn lowest_cell(centre: Fixed) -> i32 {
    Fixed(centre.0 - PLAYER_RADIUS.0).floor()
}

/// The last cell (along one axis) the player's square overlaps when centred at `centre`.
pub const fn highest_cell(centre: Fixed) -> i32 {
    Fixed(centre.0 + PLAYER_RADIUS.0 - 1).floor()
}

/// The 2D walking direction the controls ask for, relative to the facing, in fine steps:
/// forward 0, right-forward an eighth turn, right a quarter turn, and so on around; `None`
/// when they ask for no movement (nothing held, or opposite keys cancelling out). Diagonals
/// move at the same speed as straight lines.
fn walking_offset(controls: &Controls) -> Option<u16> {
    let ahead = i32::from(controls.forward) - i32::from(controls.backward);
    let right = i32::from(controls.strafe_right) - i32::from(controls.strafe_left);
    // Relative to the facing, ahead is "east" and right "south": the compass of the map.
    if (ahead, right) == (0, 0) {
        None
    } else {
        Some(trig::eighth_heading((ahead, right)))
    }
}

/// The player's centre after moving from `position` by `delta` along one axis, stopped at
/// the first line of cells across that axis for which `line_blocked(cell)` holds, with the
/// square's edge flush against that line's face.
fn move_along_axis(position: Fixed, delta: Fixed, line_blocked: impl Fn(i32) -> bool) -> Fixed {
    let target = position + delta;
    if delta > Fixed::ZERO {
        for cell in highest_cell(position) + 1..=highest_cell(target) {
            if line_blocked(cell) {
                return Fixed::from_int(cell) - PLAYER_RADIUS;
            }
        }
    } else if delta < Fixed::ZERO {
        for cell in (lowest_cell(target)..lowest_cell(position)).rev() {
            if line_blocked(cell) {
                return Fixed::from_int(cell + 1) + PLAYER_RADIUS;
            }
        }
    }
    target
}

/// Tics from timer reading `earlier` to timer reading `now`, right across the counter's wrap
/// (after about 700 days of 70 Hz tics).
pub const fn tics_since(earlier: u32, now: u32) -> u32 {
    now.wrapping_sub(earlier)
}

/// The player and the tic count. The [`Map`] is not held but passed to
/// [`crate::world::World::update`], which changes this and the world together, so the platform keeps its one copy wherever it likes (the DOS program in
/// static memory, away from its small stack).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Game {
    /// The player.
    pub player: Player,
    /// Tics played since the start; wraps after about 700 days.
    pub tics: u32,
}

impl Game {
    /// A game at tic 0 with the player at the map's start.
    pub const fn new(start: Start) -> Self {
        Self {
            player: Player::at_start(start),
            tics: 0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn per_tic_speeds_are_wolfenstein_3ds() {
        // Tiles a second: 5250 x 70 / 65536 = 5.61, 11.2 running, 3.74 backing up.
        let per_second = |step: Fixed| f64::from(step.0) * 70.0 / 65536.0;
        assert!((per_second(WALK_STEP) - 5.61).abs() < 0.01);
        assert!((per_second(RUN_STEP) - 11.21).abs() < 0.01);
        assert!((per_second(BACK_STEP) - 3.74).abs() < 0.01);
        // Degrees a second: 1.75 x 70 = 122.5, within a fine step a tic.
        let degrees = |steps: u16| f64::from(steps) * 360.0 / 4096.0 * 70.0;
        assert!((degrees(WALK_TURN_STEP) - 122.5).abs() < 360.0 / 4096.0 * 70.0);
        assert!((degrees(RUN_TURN_STEP) - 245.0).abs() < 360.0 / 4096.0 * 70.0);
    }

    #[test]
    fn square_cells_exclude_the_boundary_beyond() {
        let flush = Fixed::from_int(3) - PLAYER_RADIUS;
        assert_eq!(highest_cell(flush), 2);
        assert_eq!(highest_cell(Fixed(flush.0 + 1)), 3);
        let flush_west = Fixed::from_int(3) + PLAYER_RADIUS;
        assert_eq!(lowest_cell(flush_west), 3);
        assert_eq!(lowest_cell(Fixed(flush_west.0 - 1)), 2);
    }

    #[test]
    fn walking_offsets_go_around_the_compass() {
        let mut controls = Controls::default();
        assert_eq!(walking_offset(&controls), None);
        controls.forward = true;
        controls.backward = true;
        assert_eq!(walking_offset(&controls), None);
        controls.backward = false;
        controls.strafe_left = true;
        assert_eq!(walking_offset(&controls), Some(7 * 512));
        controls.forward = false;
        assert_eq!(walking_offset(&controls), Some(3 * trig::QUARTER_TURN));
        controls.strafe_left = false;
        controls.strafe_right = true;
        assert_eq!(walking_offset(&controls), Some(trig::QUARTER_TURN));
        controls.backward = true;
        assert_eq!(walking_offset(&controls), Some(3 * 512));
    }

    #[test]
    fn start_is_the_cell_centre() {
        let player = Player::at_start(Start {
            x: 2,
            y: 5,
            angle: trig::ANGLES + 7,
        });
        assert_eq!(player.x, Fixed::from_ratio(5, 2));
        assert_eq!(player.y, Fixed::from_ratio(11, 2));
        assert_eq!(player.angle, 7);
        assert_eq!(
            player.camera(),
            Camera::new(player.x, player.y, player.angle)
        );
    }
}
