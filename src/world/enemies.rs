//! Enemies: where they stand, how they patrol, when they see the player, and which of their
//! eight rotations and five frames the camera sees.
//!
//! # Behaviour (no fighting yet)
//! A guard stands, or patrols: walks along its facing (snapped to the nearest compass
//! direction) at [`PATROL_TILES_PER_SECOND`] and turns about when the cell ahead blocks it
//! (a wall, a door not fully open, solid scenery, the push-wall) or the player is in the
//! way, so it walks back and forth between the two points where its corridor is blocked.
//! Every tic it looks for the player: it sees him when he is in front of it (within a
//! quarter turn of its facing, or anywhere once it has seen him) and the straight line
//! between them crosses no wall and no closed part of a door ([`crate::raycast`] over the
//! grid, up to the player). While it sees him it stands still and turns towards him by
//! [`TURN_STEP`] a tic, to the nearest eighth of a turn; when he is gone a patroller carries
//! on along the compass direction nearest to where it then faces.
//!
//! # Rotations
//! The art's convention (tools/assets/sprites/README.md): with the guard's heading `facing`
//! and the heading `to_viewer` from the guard to the viewer, both clockwise seen from above
//! (as fine angles are, since y grows southward), the rotation shown is
//! `round((facing - to_viewer) / 45 degrees) mod 8`. It is found without an arctangent:
//! the vector to the viewer is turned back by `facing`, and [`octant`] of the result, the
//! eighth of a turn it points in, is `to_viewer - facing` rounded.

use crate::fixed::Fixed;
use crate::game::{PLAYER_RADIUS, Player, Solid, highest_cell, lowest_cell, step_per_tic};
use crate::map::Map;
use crate::raycast::{self, Obstacles};
use crate::trig;

/// Patrol speed, in tiles per second.
pub const PATROL_TILES_PER_SECOND: i32 = 1;
/// Distance a patroller walks in one tic (1/70 tile, rounded to nearest).
const PATROL_STEP: Fixed = step_per_tic(PATROL_TILES_PER_SECOND);
/// Fine angle steps an enemy turns in one tic towards the player (about 100 degrees a
/// second).
pub const TURN_STEP: u16 = 16;
/// Tics each walking frame is shown.
pub const WALK_FRAME_TICS: u16 = 12;
/// Frames of each rotation in the guard's art: standing, then four walking.
pub const FRAMES_PER_ROTATION: u16 = 5;

/// An enemy (the guard).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Enemy {
    /// East position of its centre, in tiles.
    pub x: Fixed,
    /// South position of its centre, in tiles.
    pub y: Fixed,
    /// Its heading in fine angle steps (0 east, a quarter turn south).
    pub angle: u16,
    /// Whether it walks a patrol.
    pub patrols: bool,
    /// Whether it saw the player in its last tic.
    pub sees_player: bool,
    /// Tics it has walked (drives the walking frames); 0 while standing.
    pub walked_tics: u16,
}

impl Enemy {
    /// A standing enemy at the origin facing east: a filler for empty slots.
    pub const STANDING: Self = Self::new(Fixed::ZERO, Fixed::ZERO, 0, false);

    /// An enemy centred at (x, y), facing `angle`, patrolling or standing.
    pub const fn new(x: Fixed, y: Fixed, angle: u16, patrols: bool) -> Self {
        Self {
            x,
            y,
            angle: angle % trig::ANGLES,
            patrols,
            sees_player: false,
            walked_tics: 0,
        }
    }

    /// The cell its centre is in.
    pub const fn cell(&self) -> (i32, i32) {
        (self.x.floor(), self.y.floor())
    }

    /// Whether its square (the player's size) overlaps cell (x, y).
    pub const fn overlaps_cell(&self, x: i32, y: i32) -> bool {
        lowest_cell(self.x) <= x
            && x <= highest_cell(self.x)
            && lowest_cell(self.y) <= y
            && y <= highest_cell(self.y)
    }

    /// The frame of the guard's art the viewer at (x, y) sees: rotation-major, 8 rotations
    /// of [`FRAMES_PER_ROTATION`] frames.
    pub fn sprite_frame(&self, viewer_x: Fixed, viewer_y: Fixed) -> u16 {
        let rotation = rotation(self.angle, viewer_x - self.x, viewer_y - self.y);
        let frame = if self.walked_tics == 0 {
            0
        } else {
            1 + (self.walked_tics / WALK_FRAME_TICS) % (FRAMES_PER_ROTATION - 1)
        };
        u16::from(rotation) * FRAMES_PER_ROTATION + frame
    }

    /// Whether it sees the player: in front of it (or already seen) and nothing solid
    /// between them: no wall of `map`, no closed part of a door among `obstacles`.
    pub fn sees<O: Obstacles + ?Sized>(&self, map: &Map, obstacles: &O, player: &Player) -> bool {
        let to_player = crate::camera::Vector {
            x: player.x - self.x,
            y: player.y - self.y,
        };
        let ahead = i64::from(to_player.x.0) * i64::from(trig::cos(self.angle).0)
            + i64::from(to_player.y.0) * i64::from(trig::sin(self.angle).0);
        if !self.sees_player && ahead <= 0 {
            return false;
        }
        let origin = crate::camera::Vector {
            x: self.x,
            y: self.y,
        };
        raycast::cast_ray_among(map, obstacles, origin, to_player, Fixed::ONE).is_none()
    }

    /// One tic: look for the player (past `map` and `obstacles`), then turn towards him or
    /// walk the patrol, which `solid` cells stop.
    pub fn tic<O: Obstacles + ?Sized, S: Solid + ?Sized>(
        &mut self,
        map: &Map,
        obstacles: &O,
        solid: &S,
        player: &Player,
    ) {
        self.sees_player = self.sees(map, obstacles, player);
        if self.sees_player {
            self.walked_tics = 0;
            let target = u16::from(octant(
                i64::from((player.x - self.x).0),
                i64::from((player.y - self.y).0),
            )) * (trig::ANGLES / 8);
            self.angle = turned_towards(self.angle, target, TURN_STEP);
            return;
        }
        if !self.patrols {
            return;
        }
        let step = trig::cardinal_step(self.angle);
        self.angle = direction_angle(step);
        let reach = Fixed(PLAYER_RADIUS.0 + PATROL_STEP.0);
        let ahead_x = self.x + Fixed(step.0 * reach.0);
        let ahead_y = self.y + Fixed(step.1 * reach.0);
        let (cx, cy) = (ahead_x.floor(), ahead_y.floor());
        let blocked = (cx, cy) != self.cell() && solid.is_solid(cx, cy);
        let moved = Self {
            x: self.x + Fixed(step.0 * PATROL_STEP.0),
            y: self.y + Fixed(step.1 * PATROL_STEP.0),
            ..*self
        };
        let near_player = (moved.x - player.x).abs() < Fixed(2 * PLAYER_RADIUS.0)
            && (moved.y - player.y).abs() < Fixed(2 * PLAYER_RADIUS.0);
        if blocked || near_player {
            self.angle = (self.angle + trig::HALF_TURN) % trig::ANGLES;
            self.walked_tics = 0;
            return;
        }
        self.x = moved.x;
        self.y = moved.y;
        self.walked_tics = self.walked_tics.wrapping_add(1).max(1);
    }
}

/// The heading of a unit step: east 0, south a quarter turn, and so on.
const fn direction_angle(step: (i32, i32)) -> u16 {
    match step {
        (1, 0) => 0,
        (0, 1) => trig::QUARTER_TURN,
        (-1, 0) => trig::HALF_TURN,
        _ => 3 * trig::QUARTER_TURN,
    }
}

/// `angle` turned by at most `step` towards `target`, the shorter way round.
pub const fn turned_towards(angle: u16, target: u16, step: u16) -> u16 {
    let difference = (target as i32 - angle as i32).rem_euclid(trig::ANGLES as i32);
    let half = trig::HALF_TURN as i32;
    let signed = if difference > half {
        difference - trig::ANGLES as i32
    } else {
        difference
    };
    let turn = if signed > step as i32 {
        step as i32
    } else if signed < -(step as i32) {
        -(step as i32)
    } else {
        signed
    };
    (angle as i32 + turn).rem_euclid(trig::ANGLES as i32) as u16
}

/// The eighth of a turn the vector (x, y) points in, rounded: 0 east, 1 south-east, 2
/// south, ... 7 north-east (clockwise seen from above, y growing south). The boundaries lie
/// at 22.5 degrees either side of each, where `|minor| / |major|` is tan 22.5 = 0.41421.
/// The zero vector counts as east.
pub const fn octant(x: i64, y: i64) -> u8 {
    const TAN_22_5_X100000: i64 = 41_421;
    let (ax, ay) = (x.abs(), y.abs());
    if ay * 100_000 <= ax * TAN_22_5_X100000 {
        if x >= 0 { 0 } else { 4 }
    } else if ax * 100_000 <= ay * TAN_22_5_X100000 {
        if y >= 0 { 2 } else { 6 }
    } else {
        match (x > 0, y > 0) {
            (true, true) => 1,
            (false, true) => 3,
            (false, false) => 5,
            (true, false) => 7,
        }
    }
}

/// Which of the guard's 8 rotations a viewer at `(to_viewer_x, to_viewer_y)` from a guard
/// heading `facing` sees: `round((facing - to_viewer) / 45 degrees) mod 8` (see the module
/// documentation).
pub fn rotation(facing: u16, to_viewer_x: Fixed, to_viewer_y: Fixed) -> u8 {
    let (cos, sin) = (
        i64::from(trig::cos(facing).0),
        i64::from(trig::sin(facing).0),
    );
    let (x, y) = (i64::from(to_viewer_x.0), i64::from(to_viewer_y.0));
    // The vector turned back by `facing`: its angle is to_viewer - facing.
    let back_x = x * cos + y * sin;
    let back_y = y * cos - x * sin;
    (8 - octant(back_x, back_y)) % 8
}
