//! The world's part of a saved game ([`crate::save`]): written and read here, beside the
//! world's private fields, in the order the fields are listed below.
//!
//! ```text
//! doors       u8 count, then `save::DOOR_LEN` bytes each: x, y, kind (bit 0 north-south,
//!             bits 1-2 the lock: 0 none, 1 gold, 2 silver), open (i32, 16.16),
//!             motion (0 closed, 1 opening, 2 open, 3 closing), the open door's tics (u16)
//! push-walls  the unpushed push-walls' cells (a set of cells)
//! sliding     u8 0, or 1 and: its wall, its first cell's x and y, its step (0 east,
//!             1 south, 2 west, 3 north), travelled and distance (i32, 16.16)
//! props       u16 count, then `save::PROP_LEN` bytes each: x, y (i32, 16.16), its kind as a
//!             thing record's category and code, flags (1 taken, 2 dropped)
//! enemies     u8 count, then `save::ENEMY_LEN` bytes each: kind, x, y (i32), angle (u16), state
//!             (0 stand, 1 patrol, 2 chase, 3 aim, 4 fire, 5 pain, 6 dying, 7 dead), the
//!             state's shots or frame, state tics, hit points (i16), noticed, reaction,
//!             walked tics (u16), u8 1 and the target cell's x and y or three zeros
//! the rest    score u32, health, keys, flags (1 Space held, 2 level complete, 4 running),
//!             exit switch (u8 1 and its cell value, or two zeros), the arsenal, the dice's
//!             place, difficulty, the last tic's events (the attack's weapon + 1 or 0,
//!             then flags: 1 alert, 2 enemy fired, 4 enemy hurt, 8 enemy killed,
//!             16 player hurt), the tally (seven u16)
//! occupied    the cells living enemies hold (a set of cells)
//! ```
//!
//! The art is the pack's and stays the session's. The cells' marks (doors, the sliding
//! wall's path) and the cells solid scenery blocks are not stored: reading builds them again
//! from the doors, the sliding wall and the props, as [`World::add_door`],
//! [`World::push`] and [`World::add_prop`] built them. Reading checks every value first and
//! changes the world only when told to apply (`World::read_save`).

use super::enemies::State;
use super::{
    CellSet, Door, DoorMotion, Enemy, Events, FULL_HEALTH, Keys, MAX_DOORS, MAX_ENEMIES, MAX_PROPS,
    PUSH_TILES, Prop, PropKind, Sliding, Tally, Weapon, World,
};
use crate::fixed::Fixed;
use crate::map::{MAX_SIDE, Map};
use crate::random::Dice;
use crate::save::{Reader, SaveError, Writer};
use crate::things::{
    Difficulty, DoorOrientation, EnemyKind, GUARD_DYING_FRAMES, Key, THING_LEN, Thing, ThingKind,
};
use crate::world::weapons::{ARSENAL_LEN, Arsenal};

/// The four unit steps a push-wall slides along, by their codes.
const STEPS: [(i32, i32); 4] = [(1, 0), (0, 1), (-1, 0), (0, -1)];

const fn lock_code(lock: Option<Key>) -> u8 {
    match lock {
        None => 0,
        Some(Key::Gold) => 1,
        Some(Key::Silver) => 2,
    }
}

/// A thing record of `kind` at no cell: how a prop's kind is written (its category and
/// code, bytes 0 and 3) and read back ([`Thing::decode`] checks the codes).
const fn prop_record(kind: PropKind) -> [u8; THING_LEN] {
    Thing {
        x: 0,
        y: 0,
        kind: match kind {
            PropKind::Object(kind) => ThingKind::Object(kind),
            PropKind::Pickup(kind) => ThingKind::Pickup(kind),
        },
    }
    .encode()
}

fn read_door(input: &mut Reader) -> Result<Door, SaveError> {
    let (x, y, kind) = (input.u8()?, input.u8()?, input.u8()?);
    let open = Fixed(input.i32()?);
    let (motion, open_tics) = (input.u8()?, input.u16()?);
    let orientation = if kind & 1 == 0 {
        DoorOrientation::WestEast
    } else {
        DoorOrientation::NorthSouth
    };
    let lock = match kind >> 1 {
        0 => None,
        1 => Some(Key::Gold),
        2 => Some(Key::Silver),
        _ => return Err(SaveError::Damaged),
    };
    let motion = match (motion, open_tics) {
        (0, 0) => DoorMotion::Closed,
        (1, 0) => DoorMotion::Opening,
        (2, tics) => DoorMotion::Open(tics),
        (3, 0) => DoorMotion::Closing,
        _ => return Err(SaveError::Damaged),
    };
    let on_grid = usize::from(x) < MAX_SIDE && usize::from(y) < MAX_SIDE;
    if !on_grid || open < Fixed::ZERO || open > Fixed::ONE {
        return Err(SaveError::Damaged);
    }
    Ok(Door {
        x,
        y,
        orientation,
        lock,
        open,
        motion,
    })
}

fn read_sliding(input: &mut Reader) -> Result<Option<Sliding>, SaveError> {
    if !input.flag()? {
        return Ok(None);
    }
    let (cell, x, y, step) = (input.u8()?, input.u8()?, input.u8()?, input.u8()?);
    let (travelled, distance) = (Fixed(input.i32()?), Fixed(input.i32()?));
    let step = *STEPS.get(usize::from(step)).ok_or(SaveError::Damaged)?;
    let sliding = Sliding {
        cell,
        from: (i32::from(x), i32::from(y)),
        step,
        travelled,
        distance,
    };
    // Every cell of its path must be on the grid: the marks are set along it.
    let end = (
        sliding.from.0 + distance.floor() * step.0,
        sliding.from.1 + distance.floor() * step.1,
    );
    let on_grid =
        |(x, y): (i32, i32)| (0..MAX_SIDE as i32).contains(&x) && (0..MAX_SIDE as i32).contains(&y);
    let lengths_fit = Fixed::ZERO < distance
        && distance <= Fixed::from_int(PUSH_TILES)
        && Fixed::ZERO <= travelled
        && travelled <= distance;
    if !lengths_fit || !on_grid(sliding.from) || !on_grid(end) {
        return Err(SaveError::Damaged);
    }
    Ok(Some(sliding))
}

fn read_prop(input: &mut Reader) -> Result<Prop, SaveError> {
    let (x, y) = (Fixed(input.i32()?), Fixed(input.i32()?));
    let (category, code, flags) = (input.u8()?, input.u8()?, input.u8()?);
    let kind = match Thing::decode(&[category, 0, 0, code, 0, 0, 0, 0]) {
        Some(Thing {
            kind: ThingKind::Object(kind),
            ..
        }) => PropKind::Object(kind),
        Some(Thing {
            kind: ThingKind::Pickup(kind),
            ..
        }) => PropKind::Pickup(kind),
        _ => return Err(SaveError::Damaged),
    };
    if flags > 3 {
        return Err(SaveError::Damaged);
    }
    Ok(Prop {
        x,
        y,
        kind,
        taken: flags & 1 != 0,
        dropped: flags & 2 != 0,
    })
}

const fn state_code(state: State) -> (u8, u8) {
    match state {
        State::Stand => (0, 0),
        State::Patrol => (1, 0),
        State::Chase => (2, 0),
        State::Aim { shots } => (3, shots),
        State::Fire { shots } => (4, shots),
        State::Pain => (5, 0),
        State::Dying(frame) => (6, frame),
        State::Dead => (7, 0),
    }
}

fn read_enemy(input: &mut Reader) -> Result<Enemy, SaveError> {
    let kind = match input.u8()? {
        0 => EnemyKind::Guard,
        1 => EnemyKind::Elite,
        _ => return Err(SaveError::Damaged),
    };
    let (x, y, angle) = (Fixed(input.i32()?), Fixed(input.i32()?), input.u16()?);
    let (state, argument) = (input.u8()?, input.u8()?);
    let state = match (state, argument) {
        (0, 0) => State::Stand,
        (1, 0) => State::Patrol,
        (2, 0) => State::Chase,
        // An enemy aiming has a shot to come; the aim takes it.
        (3, shots) if shots > 0 => State::Aim { shots },
        (4, shots) => State::Fire { shots },
        (5, 0) => State::Pain,
        (6, frame) if u16::from(frame) < GUARD_DYING_FRAMES => State::Dying(frame),
        (7, 0) => State::Dead,
        _ => return Err(SaveError::Damaged),
    };
    let state_tics = input.u8()?;
    let hit_points = input.u16()? as i16;
    let (noticed, reaction, walked_tics) = (input.flag()?, input.u8()?, input.u16()?);
    let target = match (input.flag()?, input.u8()?, input.u8()?) {
        (false, 0, 0) => None,
        (true, x, y) => Some((x, y)),
        _ => return Err(SaveError::Damaged),
    };
    if angle >= crate::trig::ANGLES {
        return Err(SaveError::Damaged);
    }
    Ok(Enemy {
        kind,
        x,
        y,
        angle,
        state,
        state_tics,
        hit_points,
        noticed,
        reaction,
        walked_tics,
        target,
    })
}

fn read_events(input: &mut Reader) -> Result<Events, SaveError> {
    let attack = match input.u8()? {
        0 => None,
        number => Some(Weapon::from_number(number).ok_or(SaveError::Damaged)?),
    };
    let flags = input.u8()?;
    if flags >= 1 << 5 {
        return Err(SaveError::Damaged);
    }
    Ok(Events {
        attack,
        alert: flags & 1 != 0,
        enemy_fired: flags & 2 != 0,
        enemy_hurt: flags & 4 != 0,
        enemy_killed: flags & 8 != 0,
        player_hurt: flags & 16 != 0,
    })
}

fn read_tally(input: &mut Reader) -> Result<Tally, SaveError> {
    Ok(Tally {
        kills: input.u16()?,
        kill_total: input.u16()?,
        secrets: input.u16()?,
        secret_total: input.u16()?,
        treasures: input.u16()?,
        treasure_total: input.u16()?,
        par_seconds: input.u16()?,
    })
}

impl World {
    /// Writes the world's part of a saved game (see the module documentation).
    pub(crate) fn write_save(&self, out: &mut Writer) {
        out.u8(self.door_count as u8);
        for door in self.doors() {
            out.u8(door.x);
            out.u8(door.y);
            out.u8(door.orientation as u8 | lock_code(door.lock) << 1);
            out.i32(door.open.0);
            let (motion, tics) = match door.motion {
                DoorMotion::Closed => (0, 0),
                DoorMotion::Opening => (1, 0),
                DoorMotion::Open(tics) => (2, tics),
                DoorMotion::Closing => (3, 0),
            };
            out.u8(motion);
            out.u16(tics);
        }
        out.cells(&self.push_walls.0);
        match self.sliding {
            None => out.flag(false),
            Some(sliding) => {
                out.flag(true);
                out.u8(sliding.cell);
                out.u8(sliding.from.0 as u8);
                out.u8(sliding.from.1 as u8);
                let step = STEPS.iter().position(|&step| step == sliding.step);
                out.u8(step.unwrap_or(0) as u8);
                out.i32(sliding.travelled.0);
                out.i32(sliding.distance.0);
            }
        }
        out.u16(self.prop_count as u16);
        for prop in self.props() {
            out.i32(prop.x.0);
            out.i32(prop.y.0);
            let record = prop_record(prop.kind);
            out.u8(record[0]);
            out.u8(record[3]);
            out.u8(u8::from(prop.taken) | u8::from(prop.dropped) << 1);
        }
        out.u8(self.enemy_count as u8);
        for enemy in self.enemies() {
            out.u8(enemy.kind as u8);
            out.i32(enemy.x.0);
            out.i32(enemy.y.0);
            out.u16(enemy.angle);
            let (state, argument) = state_code(enemy.state);
            out.u8(state);
            out.u8(argument);
            out.u8(enemy.state_tics);
            out.u16(enemy.hit_points as u16);
            out.flag(enemy.noticed);
            out.u8(enemy.reaction);
            out.u16(enemy.walked_tics);
            let (has_target, (x, y)) = (enemy.target.is_some(), enemy.target.unwrap_or((0, 0)));
            out.flag(has_target);
            out.u8(x);
            out.u8(y);
        }
        out.u32(self.score);
        out.u8(self.health);
        out.u8(self.keys.0);
        out.u8(u8::from(self.use_held)
            | u8::from(self.level_complete) << 1
            | u8::from(self.player_running) << 2);
        out.flag(self.exit_cell.is_some());
        out.u8(self.exit_cell.unwrap_or(0));
        out.bytes(&self.arsenal.to_bytes());
        out.u8(self.dice.place());
        out.u8(self.difficulty as u8);
        out.u8(self.events.attack.map_or(0, |weapon| weapon as u8 + 1));
        let events = &self.events;
        out.u8(u8::from(events.alert)
            | u8::from(events.enemy_fired) << 1
            | u8::from(events.enemy_hurt) << 2
            | u8::from(events.enemy_killed) << 3
            | u8::from(events.player_hurt) << 4);
        let tally = &self.tally;
        for count in [
            tally.kills,
            tally.kill_total,
            tally.secrets,
            tally.secret_total,
            tally.treasures,
            tally.treasure_total,
            tally.par_seconds,
        ] {
            out.u16(count);
        }
        out.cells(&self.occupied.0);
    }

    /// Reads the world's part of a saved game, checking every value; only with `apply` does
    /// it change the world (all of it but the art), so a first pass without it tells
    /// whether the whole part is sound.
    pub(crate) fn read_save(&mut self, input: &mut Reader, apply: bool) -> Result<(), SaveError> {
        let door_count = usize::from(input.u8()?);
        if door_count > MAX_DOORS {
            return Err(SaveError::Damaged);
        }
        let mut door_cells = CellSet::EMPTY;
        for index in 0..door_count {
            let door = read_door(input)?;
            if !door_cells.insert(i32::from(door.x), i32::from(door.y)) {
                return Err(SaveError::Damaged);
            }
            if apply {
                self.doors[index] = door;
            }
        }
        let push_walls = input.cells()?;
        let sliding = read_sliding(input)?;
        let prop_count = usize::from(input.u16()?);
        if prop_count > MAX_PROPS {
            return Err(SaveError::Damaged);
        }
        for index in 0..prop_count {
            let prop = read_prop(input)?;
            if apply {
                self.props[index] = prop;
            }
        }
        let enemy_count = usize::from(input.u8()?);
        if enemy_count > MAX_ENEMIES {
            return Err(SaveError::Damaged);
        }
        for index in 0..enemy_count {
            let enemy = read_enemy(input)?;
            if apply {
                self.enemies[index] = enemy;
            }
        }
        let (score, health, keys, flags) = (input.u32()?, input.u8()?, input.u8()?, input.u8()?);
        let exit_cell = match (input.flag()?, input.u8()?) {
            (false, 0) => None,
            (true, cell) => Some(cell),
            _ => return Err(SaveError::Damaged),
        };
        let mut arsenal = [0u8; ARSENAL_LEN];
        arsenal.copy_from_slice(input.bytes(ARSENAL_LEN)?);
        let arsenal = Arsenal::from_bytes(arsenal).ok_or(SaveError::Damaged)?;
        let dice = Dice::at(input.u8()?);
        let difficulty = Difficulty::from_code(input.u8()?).ok_or(SaveError::Damaged)?;
        let events = read_events(input)?;
        let tally = read_tally(input)?;
        let occupied = input.cells()?;
        if health > FULL_HEALTH || keys > 3 || flags > 7 {
            return Err(SaveError::Damaged);
        }
        if !apply {
            return Ok(());
        }
        self.clear();
        self.door_count = door_count;
        for (index, door) in self.doors[..door_count].iter().enumerate() {
            let cell = Map::index_of(usize::from(door.x), usize::from(door.y));
            self.marks[cell] |= (index + 1) as u8;
        }
        self.push_walls = CellSet(push_walls);
        if let Some(sliding) = &sliding {
            self.mark_slide_path(sliding, true);
        }
        self.sliding = sliding;
        self.prop_count = prop_count;
        for index in 0..prop_count {
            let prop = self.props[index];
            if prop.kind.blocks() {
                let (x, y) = prop.cell();
                self.solid_props.insert(x, y);
            }
        }
        self.enemy_count = enemy_count;
        self.score = score;
        self.health = health;
        self.keys = Keys(keys);
        self.use_held = flags & 1 != 0;
        self.level_complete = flags & 2 != 0;
        self.player_running = flags & 4 != 0;
        self.exit_cell = exit_cell;
        self.arsenal = arsenal;
        self.dice = dice;
        self.difficulty = difficulty;
        self.events = events;
        self.tally = tally;
        self.occupied = CellSet(occupied);
        Ok(())
    }
}
