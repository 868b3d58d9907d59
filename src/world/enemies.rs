//! Enemies: what each kind is made of, the states they go through (stand, patrol, chase,
//! shoot, pain, dying, dead), how they notice the player, walk the grid, open doors and shoot,
//! and which picture of their art the camera sees.
//!
//! # States
//! An enemy **stands** or **patrols** until it notices the player: by sight (he is in front
//! of it, or within [`ALWAYS_SEEN`] tiles, and the straight line between them crosses no wall
//! and no closed part of a door) or by the noise of a shot (see `World::make_noise`). It then
//! waits its reaction time ([`EnemyKind::reaction_tics`], from the dice) and **chases**: it
//! walks from cell centre to cell centre towards the player, trying the diagonal, then the
//! longer and the shorter way, then the way it was going, then aside, then back (as
//! Wolfenstein 3D's guards did: no path search). A door in the way it opens and waits for;
//! it never opens a locked one. No two enemies head for one cell, and none for a cell the
//! player stands in. Each tic of the chase with a clear line to the player it may stop to
//! **shoot**: with chance `16 / distance` in 256 (always within a tile), measuring distance
//! in cells along the longer axis. It aims, fires ([`EnemyKind::burst`] shots), and chases
//! on. A hit that does not kill puts it in **pain** for [`PAIN_TICS`] tics; a hit on an
//! enemy that has not noticed the player does double damage. A killed enemy plays its
//! **dying** frames and stays where it fell, **dead**, blocking nothing.
//!
//! # Speeds and numbers
//! In Wolfenstein 3D's units of 1/65536 tile a tic: patrols walk at 512 (0.55 tiles a
//! second); a guard chases at three times that, the elite at four. A guard has 25 hit
//! points and is worth 100 points, the elite 100 and 500.
//!
//! # Rotations
//! The art's convention (tools/assets/sprites/README.md): with the enemy's heading `facing`
//! and the heading `to_viewer` from the enemy to the viewer, both clockwise seen from above
//! (as fine angles are, since y grows southward), the rotation shown is
//! `round((facing - to_viewer) / 45 degrees) mod 8`. It is found without an arctangent:
//! the vector to the viewer is turned back by `facing`, and [`octant`] of the result, the
//! eighth of a turn it points in, is `to_viewer - facing` rounded. Aiming, firing, pain and
//! death have one picture each, facing the viewer.

use crate::camera::Vector;
use crate::fixed::Fixed;
use crate::game::{Player, highest_cell, lowest_cell};
use crate::map::Map;
use crate::random::Dice;
use crate::raycast::{self, Obstacles};
use crate::things::{
    EnemyKind, GUARD_AIM_FRAME, GUARD_DEAD_FRAME, GUARD_DYING_FRAME, GUARD_FIRE_FRAME,
    GUARD_PAIN_A_FRAME, GUARD_PAIN_B_FRAME, GUARD_WALK_FRAMES, guard_walk_frame,
};
#[cfg(doc)]
use crate::things::{GUARD_DYING_FRAMES, GUARD_ROTATIONS};
use crate::trig;

/// Patrol speed, 1/65536 tile a tic (Wolfenstein 3D's `SPDPATROL`).
pub const PATROL_SPEED: Fixed = Fixed(512);
/// Tics each walking frame is shown.
pub const WALK_FRAME_TICS: u16 = 12;
/// Tics an enemy stays in pain.
pub const PAIN_TICS: u8 = 10;
/// Tics each dying frame is shown.
pub const DYING_TICS: u8 = 15;
/// Tics an enemy aims before its first shot.
pub const AIM_TICS: u8 = 20;
/// The distance within which an enemy notices the player whichever way it faces: 1.5 tiles.
pub const ALWAYS_SEEN: Fixed = Fixed::from_ratio(3, 2);

impl EnemyKind {
    /// Hit points it starts with.
    pub const fn hit_points(self) -> i16 {
        match self {
            Self::Guard => 25,
            Self::Elite => 100,
        }
    }

    /// How far it walks a tic while chasing.
    pub const fn chase_speed(self) -> Fixed {
        match self {
            Self::Guard => Fixed(3 * PATROL_SPEED.0),
            Self::Elite => Fixed(4 * PATROL_SPEED.0),
        }
    }

    /// Points for killing it.
    pub const fn score(self) -> u32 {
        match self {
            Self::Guard => 100,
            Self::Elite => 500,
        }
    }

    /// Shots in one burst of fire.
    pub const fn burst(self) -> u8 {
        match self {
            Self::Guard => 1,
            Self::Elite => 3,
        }
    }

    /// Tics each shot is shown, and the elite's aim between its shots.
    pub const fn fire_tics(self) -> u8 {
        match self {
            Self::Guard => 20,
            Self::Elite => 10,
        }
    }

    /// Tics between noticing the player and reacting, from a roll of the dice: 1 + roll / 4
    /// for the guard (up to 64), 1 + roll / 8 for the elite.
    pub const fn reaction_tics(self, roll: u8) -> u8 {
        match self {
            Self::Guard => 1 + roll / 4,
            Self::Elite => 1 + roll / 8,
        }
    }

    /// The distance in cells its aim counts a shot over: the elite's is two thirds.
    pub const fn aim_distance(self, cells: i32) -> i32 {
        match self {
            Self::Guard => cells,
            Self::Elite => cells * 2 / 3,
        }
    }
}

/// What an enemy is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    /// Standing watch.
    Stand,
    /// Walking back and forth along its facing.
    Patrol,
    /// Going for the player.
    Chase,
    /// Aiming; `shots` of the burst are still to come.
    Aim {
        /// Shots still to fire.
        shots: u8,
    },
    /// Firing a shot; `shots` more come after it.
    Fire {
        /// Shots still to fire after this one.
        shots: u8,
    },
    /// Hit, and staggering.
    Pain,
    /// Falling: frame 0, 1 or 2 of the [`GUARD_DYING_FRAMES`] dying frames.
    Dying(u8),
    /// A corpse.
    Dead,
}

/// An enemy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Enemy {
    /// Which enemy.
    pub kind: EnemyKind,
    /// East position of its centre, in tiles.
    pub x: Fixed,
    /// South position of its centre, in tiles.
    pub y: Fixed,
    /// Its heading in fine angle steps (0 east, a quarter turn south).
    pub angle: u16,
    /// What it is doing.
    pub state: State,
    /// Tics left in a timed state (aiming, firing, pain, dying).
    pub state_tics: u8,
    /// Hit points left.
    pub hit_points: i16,
    /// Whether it has noticed the player (and reacts, or chases, or fights).
    pub noticed: bool,
    /// Tics left before it reacts to having noticed the player.
    pub reaction: u8,
    /// Tics it has walked (drives the walking frames); 0 while standing still.
    pub walked_tics: u16,
    /// The cell whose centre it walks to, if it is walking.
    pub target: Option<(u8, u8)>,
}

impl Enemy {
    /// A filler for empty slots: a guard at the origin with no hit points, all zero bytes
    /// (so an array of them is cleared by a memset, with no constant in the data segment).
    pub const EMPTY_SLOT: Self = Self {
        hit_points: 0,
        ..Self::new(EnemyKind::Guard, Fixed::ZERO, Fixed::ZERO, 0, false)
    };

    /// An enemy of `kind` centred at (x, y), facing `angle`, patrolling or standing.
    pub const fn new(kind: EnemyKind, x: Fixed, y: Fixed, angle: u16, patrols: bool) -> Self {
        Self {
            kind,
            x,
            y,
            angle: angle % trig::ANGLES,
            state: if patrols { State::Patrol } else { State::Stand },
            state_tics: 0,
            hit_points: kind.hit_points(),
            noticed: false,
            reaction: 0,
            walked_tics: 0,
            target: None,
        }
    }

    /// The cell its centre is in.
    pub const fn cell(&self) -> (i32, i32) {
        (self.x.floor(), self.y.floor())
    }

    /// Whether it is still in the fight: neither dying nor dead.
    pub const fn is_alive(&self) -> bool {
        !matches!(self.state, State::Dying(_) | State::Dead)
    }

    /// Whether it has noticed the player and come for him (it fights back at once).
    pub const fn is_fighting(&self) -> bool {
        self.noticed && self.reaction == 0
    }

    /// Whether its square (the player's size) overlaps cell (x, y). A dead enemy's does not:
    /// corpses lie flat.
    pub const fn overlaps_cell(&self, x: i32, y: i32) -> bool {
        self.is_alive()
            && lowest_cell(self.x) <= x
            && x <= highest_cell(self.x)
            && lowest_cell(self.y) <= y
            && y <= highest_cell(self.y)
    }

    /// The frame of its art the viewer at (x, y) sees: for standing and walking one of
    /// [`GUARD_ROTATIONS`] rotations of [`GUARD_WALK_FRAMES`] frames, rotation-major; after
    /// them one frame each for aiming, firing, pain (two, by the parity of the hit points
    /// left), dying and death (the layout `crate::things` gives).
    pub fn sprite_frame(&self, viewer_x: Fixed, viewer_y: Fixed) -> u16 {
        match self.state {
            State::Aim { .. } => GUARD_AIM_FRAME,
            State::Fire { .. } => GUARD_FIRE_FRAME,
            State::Pain if self.hit_points % 2 == 0 => GUARD_PAIN_A_FRAME,
            State::Pain => GUARD_PAIN_B_FRAME,
            State::Dying(frame) => GUARD_DYING_FRAME + u16::from(frame),
            State::Dead => GUARD_DEAD_FRAME,
            State::Stand | State::Patrol | State::Chase => {
                let rotation = rotation(self.angle, viewer_x - self.x, viewer_y - self.y);
                let frame = if self.walked_tics == 0 {
                    0
                } else {
                    1 + (self.walked_tics / WALK_FRAME_TICS) % (GUARD_WALK_FRAMES - 1)
                };
                guard_walk_frame(u16::from(rotation), frame)
            }
        }
    }

    /// Whether the straight line from it to the player crosses no wall of `map` and no closed
    /// part of a door among `obstacles`.
    pub fn has_clear_line<O: Obstacles + ?Sized>(
        &self,
        map: &Map,
        obstacles: &O,
        player: &Player,
    ) -> bool {
        let origin = Vector {
            x: self.x,
            y: self.y,
        };
        let to_player = Vector {
            x: player.x - self.x,
            y: player.y - self.y,
        };
        raycast::cast_ray_among(map, obstacles, origin, to_player, Fixed::ONE).is_none()
    }

    /// Whether it sees the player: he is in front of it (within a quarter turn of its
    /// facing) or within [`ALWAYS_SEEN`], and the line between them is clear.
    pub fn sees<O: Obstacles + ?Sized>(&self, map: &Map, obstacles: &O, player: &Player) -> bool {
        let (dx, dy) = (player.x - self.x, player.y - self.y);
        let ahead = i64::from(dx.0) * i64::from(trig::cos(self.angle).0)
            + i64::from(dy.0) * i64::from(trig::sin(self.angle).0);
        let near = dx.abs() < ALWAYS_SEEN && dy.abs() < ALWAYS_SEEN;
        (near || ahead > 0) && self.has_clear_line(map, obstacles, player)
    }

    /// The distance to the player in cells along the longer axis, as aim and damage count it.
    pub const fn cells_to(&self, player: &Player) -> i32 {
        let dx = (player.x.floor() - self.x.floor()).abs();
        let dy = (player.y.floor() - self.y.floor()).abs();
        if dx > dy { dx } else { dy }
    }

    /// Turns to face the player (to the nearest eighth of a turn).
    pub fn face(&mut self, player: &Player) {
        self.angle = u16::from(octant(
            i64::from((player.x - self.x).0),
            i64::from((player.y - self.y).0),
        )) * (trig::ANGLES / 8);
    }

    /// Notices the player (by sight or noise), reacting after `reaction_tics`; nothing if it
    /// already has.
    pub fn notice(&mut self, reaction_tics: u8) {
        if !self.noticed {
            self.noticed = true;
            self.reaction = reaction_tics.max(1);
        }
    }

    /// One step of at most `speed` towards its target cell's centre (the target is done
    /// with when it arrives).
    pub fn step_to_target(&mut self, speed: Fixed) {
        let Some((cx, cy)) = self.target else {
            return;
        };
        let centre = |cell: u8| Fixed(Fixed::from_int(i32::from(cell)).0 + Fixed::HALF.0);
        let (tx, ty) = (centre(cx), centre(cy));
        let towards = |from: Fixed, to: Fixed| {
            let delta = to - from;
            if delta.abs() <= speed {
                to
            } else if delta > Fixed::ZERO {
                from + speed
            } else {
                from - speed
            }
        };
        let (dx, dy) = ((tx - self.x).0.signum(), (ty - self.y).0.signum());
        if (dx, dy) != (0, 0) {
            self.angle = trig::eighth_heading((dx, dy));
        }
        self.x = towards(self.x, tx);
        self.y = towards(self.y, ty);
        self.walked_tics = self.walked_tics.wrapping_add(1).max(1);
        if (self.x, self.y) == (tx, ty) {
            self.target = None;
        }
    }
}

/// The ways a chasing enemy tries, best first, to close on a player `(dx, dy)` cells away
/// (signs only matter) when it last went `previous`: the diagonal, the longer axis, the
/// shorter, the way it was going, the two sides of the longer axis, and back.
pub fn chase_directions(dx: i32, dy: i32, previous: (i32, i32)) -> [(i32, i32); 7] {
    let (sx, sy) = (dx.signum(), dy.signum());
    let (longer, shorter) = if dx.abs() >= dy.abs() {
        ((sx, 0), (0, sy))
    } else {
        ((0, sy), (sx, 0))
    };
    let side = (longer.1, longer.0);
    [
        (sx, sy),
        longer,
        shorter,
        previous,
        side,
        (-side.0, -side.1),
        (-previous.0, -previous.1),
    ]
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

/// Which of the art's 8 rotations a viewer at `(to_viewer_x, to_viewer_y)` from an enemy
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

/// The reaction of `kind` to a roll of `dice`.
pub fn roll_reaction(kind: EnemyKind, dice: &mut Dice) -> u8 {
    kind.reaction_tics(dice.roll())
}
