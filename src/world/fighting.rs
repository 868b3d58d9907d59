//! The fight, tic by tic: the enemies' states played out, the player's blows and shots, the
//! enemies' shots at him, and the noise a shot makes.
//!
//! # The player's attack
//! A gun hits the nearest living enemy whose picture's centre lies within
//! [`AIM_COLUMNS`] columns of the view's centre (a tenth of the view's width, as in
//! Wolfenstein 3D) and to which the straight line from the player is clear. Damage comes from
//! the dice: `roll / 4` within 2 cells (distance along the longer axis), `roll / 6` within 4;
//! farther, the shot misses when `roll / 12` is less than the distance, and else does
//! `roll / 6`. The knife does `roll / 16` to such an enemy within [`KNIFE_REACH`]. A gun's
//! shot wakes every enemy that can hear it ([`World::make_noise`]); the knife is silent.
//!
//! # The enemies' shots
//! An enemy's shot needs a clear line. It hits when a roll is below `256 - 16 * d` if the
//! player has the enemy in his view, `256 - 8 * d` if not, and from 160 instead of 256 while
//! he runs, where `d` is the distance in cells (two thirds of it for the elite). A hit does
//! `roll / 4` within 2 cells, `roll / 8` within 4, `roll / 16` beyond; on the easiest
//! difficulty a quarter of that.
//!
//! # Noise
//! A shot is heard in every cell joined to the player's by floor and doors that are not shut
//! (an opening or closing door lets it through): the cells are found by sweeping a bit set
//! of the grid's rows up and down, each row spread sideways at once by doubling shifts, until
//! nothing changes. Enemies in those cells notice the player.

use crate::fixed::Fixed;
use crate::game::Player;
use crate::map::{EMPTY, MAX_SIDE, Map};
use crate::render::sprites;
use crate::screen::WIDTH;
use crate::things::{Difficulty, EnemyKind, PickupKind};
use crate::trig;

use super::enemies::{
    AIM_TICS, DYING_TICS, Enemy, PAIN_TICS, PATROL_SPEED, State, chase_directions, roll_reaction,
};
use super::weapons::{KNIFE_REACH, Weapon};
use super::{CellSet, DoorMotion, PropKind, World};

/// Columns either side of the view's centre within which a gun's shot finds its enemy.
pub const AIM_COLUMNS: i32 = WIDTH as i32 / 10;

/// Where a walking enemy can go next.
enum Way {
    /// Free to walk into.
    Open,
    /// Through the door with this index, once it is open.
    Door(usize),
    /// Not that way.
    Blocked,
}

impl World {
    /// Whether an enemy may head for cell (x, y) from its cell, one step of `step` away:
    /// floor with no solid scenery, no other enemy there or heading there, not the
    /// player's; a door that is not locked (to open); for a diagonal, both cells beside the
    /// step free of walls, scenery and doors.
    fn way(&self, map: &Map, player: &Player, from: (i32, i32), step: (i32, i32)) -> Way {
        let (x, y) = (from.0 + step.0, from.1 + step.1);
        if step == (0, 0) || !self.walkable(map, player, x, y) || self.occupied.contains(x, y) {
            return Way::Blocked;
        }
        if step.0 != 0 && step.1 != 0 {
            let beside = [(from.0 + step.0, from.1), (from.0, from.1 + step.1)];
            let clear = beside.iter().all(|&(bx, by)| {
                self.walkable(map, player, bx, by) && self.door_index(bx, by).is_none()
            });
            if !clear || self.door_index(x, y).is_some() {
                return Way::Blocked;
            }
            return Way::Open;
        }
        match self.door_index(x, y) {
            Some(door) if self.doors[door].lock.is_some() => Way::Blocked,
            Some(door) if self.doors[door].open < Fixed::ONE => Way::Door(door),
            _ => Way::Open,
        }
    }

    /// Whether cell (x, y) is floor an enemy could walk on: no wall, no solid scenery, not
    /// the sliding push-wall, not where the player stands (doors are the caller's).
    #[inline(never)]
    fn walkable(&self, map: &Map, player: &Player, x: i32, y: i32) -> bool {
        map.cell(x, y) == Some(EMPTY)
            && !self.solid_props.contains(x, y)
            && !player.overlaps_cell(x, y)
            && !self.sliding_corner().is_some_and(|(corner_x, corner_y)| {
                super::square_overlaps_cell(corner_x, corner_y, x, y)
            })
    }

    /// Rebuilds the cells the living enemies stand in or head for.
    pub(super) fn mark_occupied(&mut self) {
        self.occupied = CellSet::EMPTY;
        for enemy in self.enemies[..self.enemy_count].iter() {
            if enemy.is_alive() {
                let (x, y) = enemy.cell();
                self.occupied.insert(x, y);
                if let Some((tx, ty)) = enemy.target {
                    self.occupied.insert(i32::from(tx), i32::from(ty));
                }
            }
        }
    }

    /// Walks enemy `enemy` at `speed`: on to its target, or from its cell's centre to the
    /// first open way of `ways` (opening a door there and waiting for it).
    fn walk(
        &mut self,
        enemy: &mut Enemy,
        map: &Map,
        player: &Player,
        speed: Fixed,
        ways: &[(i32, i32)],
    ) {
        if enemy.target.is_none() {
            let from = enemy.cell();
            let mut chosen = None;
            for &step in ways {
                match self.way(map, player, from, step) {
                    Way::Open => {
                        chosen = Some(step);
                        break;
                    }
                    Way::Door(door) => {
                        if matches!(
                            self.doors[door].motion,
                            DoorMotion::Closed | DoorMotion::Closing
                        ) {
                            self.doors[door].motion = DoorMotion::Opening;
                        }
                        enemy.walked_tics = 0;
                        enemy.angle = trig::eighth_heading(step);
                        return;
                    }
                    Way::Blocked => {}
                }
            }
            let Some(step) = chosen else {
                enemy.walked_tics = 0;
                return;
            };
            let (x, y) = ((from.0 + step.0) as u8, (from.1 + step.1) as u8);
            enemy.target = Some((x, y));
            self.occupied.insert(i32::from(x), i32::from(y));
        }
        enemy.step_to_target(speed);
    }

    /// One tic of enemy `index`.
    pub(super) fn enemy_tic(&mut self, index: usize, map: &Map, player: &Player) {
        let mut enemy = self.enemies[index];
        let kind = enemy.kind;
        match enemy.state {
            State::Dead => {}
            State::Dying(frame) => {
                enemy.state_tics = enemy.state_tics.saturating_sub(1);
                if enemy.state_tics == 0 {
                    enemy.state = if u16::from(frame) + 1 >= crate::things::GUARD_DYING_FRAMES {
                        State::Dead
                    } else {
                        enemy.state_tics = DYING_TICS;
                        State::Dying(frame + 1)
                    };
                }
            }
            State::Pain => {
                enemy.state_tics = enemy.state_tics.saturating_sub(1);
                if enemy.state_tics == 0 {
                    enemy.state = State::Chase;
                }
            }
            State::Stand | State::Patrol => {
                if !enemy.noticed && enemy.sees(map, &*self, player) {
                    enemy.notice(roll_reaction(kind, &mut self.dice));
                }
                if enemy.noticed {
                    enemy.reaction = enemy.reaction.saturating_sub(1);
                    if enemy.reaction == 0 {
                        enemy.state = State::Chase;
                        self.events.alert = true;
                    }
                }
                if enemy.state == State::Patrol {
                    // On along its beat, or back at the end of it.
                    let ahead = trig::eighth_step(enemy.angle);
                    let back = (-ahead.0, -ahead.1);
                    self.walk(&mut enemy, map, player, PATROL_SPEED, &[ahead, back]);
                }
            }
            State::Chase => {
                if enemy.has_clear_line(map, &*self, player) {
                    let cells = enemy.cells_to(player);
                    let chance = if cells <= 1 { 300 } else { 16 / cells };
                    if i32::from(self.dice.roll()) < chance {
                        enemy.face(player);
                        enemy.walked_tics = 0;
                        enemy.state = State::Aim {
                            shots: kind.burst(),
                        };
                        enemy.state_tics = AIM_TICS;
                        self.enemies[index] = enemy;
                        return;
                    }
                }
                let (px, py) = (player.x.floor(), player.y.floor());
                let (cx, cy) = enemy.cell();
                let ways = chase_directions(px - cx, py - cy, trig::eighth_step(enemy.angle));
                self.walk(&mut enemy, map, player, kind.chase_speed(), &ways);
            }
            State::Aim { shots } => {
                enemy.face(player);
                enemy.state_tics = enemy.state_tics.saturating_sub(1);
                if enemy.state_tics == 0 {
                    enemy.state = State::Fire { shots: shots - 1 };
                    enemy.state_tics = kind.fire_tics();
                    self.events.enemy_fired = true;
                    self.enemy_shoots(&enemy, map, player);
                }
            }
            State::Fire { shots } => {
                enemy.state_tics = enemy.state_tics.saturating_sub(1);
                if enemy.state_tics == 0 {
                    if shots > 0 {
                        enemy.state = State::Aim { shots };
                        enemy.state_tics = kind.fire_tics();
                    } else {
                        enemy.state = State::Chase;
                    }
                }
            }
        }
        self.enemies[index] = enemy;
    }

    /// Whether the player has `enemy` in his view (its centre projects onto the screen).
    fn in_view(enemy: &Enemy, player: &Player) -> Option<sprites::SpriteProjection> {
        sprites::project(&player.camera(), enemy.x, enemy.y)
            .filter(|seen| seen.x_end > 0 && seen.x_start < WIDTH as i32)
    }

    /// `enemy`'s shot at the player (see the module documentation).
    fn enemy_shoots(&mut self, enemy: &Enemy, map: &Map, player: &Player) {
        if !enemy.has_clear_line(map, &*self, player) {
            return;
        }
        let cells = enemy.kind.aim_distance(enemy.cells_to(player));
        let seen = Self::in_view(enemy, player).is_some();
        let chance = enemy_hit_chance(cells, seen, self.player_running);
        if i32::from(self.dice.roll()) >= chance {
            return;
        }
        let damage = enemy_damage(self.dice.roll(), cells, self.difficulty);
        self.hurt_player(damage);
    }

    /// Takes `damage` from the player's health (never below 0).
    pub fn hurt_player(&mut self, damage: u8) {
        if damage > 0 {
            self.health = self.health.saturating_sub(damage);
            self.events.player_hurt = true;
        }
    }

    /// The player's blow or shot with `weapon` (see the module documentation).
    pub(super) fn player_attacks(&mut self, weapon: Weapon, map: &Map, player: &Player) {
        if weapon.is_gun() {
            self.make_noise(map, player);
        }
        let mut nearest: Option<(usize, Fixed)> = None;
        for index in 0..self.enemy_count {
            let enemy = self.enemies[index];
            if !enemy.is_alive() {
                continue;
            }
            let Some(seen) = Self::in_view(&enemy, player) else {
                continue;
            };
            let centre = (seen.x_start + seen.x_end) / 2;
            if (centre - WIDTH as i32 / 2).abs() > AIM_COLUMNS {
                continue;
            }
            if nearest.is_some_and(|(_, depth)| depth <= seen.depth) {
                continue;
            }
            if !enemy.has_clear_line(map, &*self, player) {
                continue;
            }
            nearest = Some((index, seen.depth));
        }
        let Some((index, _)) = nearest else {
            return;
        };
        let enemy = self.enemies[index];
        let roll = self.dice.roll();
        let damage = if weapon == Weapon::Knife {
            let near = (enemy.x - player.x).abs() <= KNIFE_REACH
                && (enemy.y - player.y).abs() <= KNIFE_REACH;
            if !near {
                return;
            }
            roll >> 4
        } else {
            match gun_damage(roll, enemy.cells_to(player)) {
                Some(damage) => damage,
                None => return,
            }
        };
        self.damage_enemy(index, damage, player);
    }

    /// Takes `damage` from enemy `index` (twice as much if it had not noticed the player):
    /// pain, or death with its points, its drop and its count in the tally.
    pub fn damage_enemy(&mut self, index: usize, damage: u8, player: &Player) {
        let mut enemy = self.enemies[index];
        if !enemy.is_alive() {
            return;
        }
        let damage = if enemy.is_fighting() {
            i16::from(damage)
        } else {
            2 * i16::from(damage)
        };
        enemy.hit_points -= damage;
        enemy.noticed = true;
        enemy.reaction = 0;
        enemy.walked_tics = 0;
        if enemy.hit_points <= 0 {
            enemy.target = None;
            enemy.state = State::Dying(0);
            enemy.state_tics = DYING_TICS;
            self.score = self.score.saturating_add(enemy.kind.score());
            self.tally.kills += 1;
            self.events.enemy_killed = true;
            let drop = match enemy.kind {
                EnemyKind::Elite if !self.arsenal.has(Weapon::MachineGun) => PickupKind::MachineGun,
                _ => PickupKind::Clip,
            };
            // A drop is a prop like any other; with the props full there is none.
            let _ = self.add_dropped(enemy.x, enemy.y, drop);
        } else {
            enemy.state = State::Pain;
            enemy.state_tics = PAIN_TICS;
            enemy.face(player);
            self.events.enemy_hurt = true;
        }
        self.enemies[index] = enemy;
    }

    /// Adds a pickup an enemy dropped at (x, y); false if the props are full.
    fn add_dropped(&mut self, x: Fixed, y: Fixed, kind: PickupKind) -> bool {
        let added = self.add_prop(x, y, PropKind::Pickup(kind));
        if added {
            self.props[self.prop_count - 1].dropped = true;
        }
        added
    }

    /// The noise of a shot from where the player stands: every enemy that has not noticed
    /// him and stands in a cell the noise reaches notices him now.
    pub fn make_noise(&mut self, map: &Map, player: &Player) {
        let unaware = self.enemies[..self.enemy_count]
            .iter()
            .any(|enemy| enemy.is_alive() && !enemy.noticed);
        if !unaware {
            return;
        }
        let heard = self.heard_from(map, player.x.floor(), player.y.floor());
        for index in 0..self.enemy_count {
            let enemy = self.enemies[index];
            let (x, y) = enemy.cell();
            if enemy.is_alive() && !enemy.noticed && heard.contains(x, y) {
                let reaction = roll_reaction(enemy.kind, &mut self.dice);
                self.enemies[index].notice(reaction);
            }
        }
    }

    /// The cells a noise in cell (x, y) reaches: floor joined to it through floor and doors
    /// not shut (see the module documentation).
    pub fn heard_from(&self, map: &Map, x: i32, y: i32) -> CellSet {
        let height = map.height();
        let mut open = CellSet::EMPTY;
        for row in 0..height {
            let mut bits = 0u64;
            for (column, &cell) in map.row(row).iter().enumerate() {
                if cell == EMPTY {
                    bits |= 1 << column;
                }
            }
            open.0[row] = bits;
        }
        for door in self.doors() {
            if door.motion == DoorMotion::Closed {
                open.remove(i32::from(door.x), i32::from(door.y));
            }
        }
        let mut heard = CellSet::EMPTY;
        if !open.contains(x, y) {
            return heard;
        }
        heard.insert(x, y);
        loop {
            let mut changed = false;
            let downwards = 0..height;
            let upwards = (0..height).rev();
            for row in downwards.chain(upwards) {
                let mut seed = heard.0[row];
                if row > 0 {
                    seed |= heard.0[row - 1];
                }
                if row + 1 < MAX_SIDE {
                    seed |= heard.0[row + 1];
                }
                let spread = spread_along_row(seed & open.0[row], open.0[row]);
                if spread != heard.0[row] {
                    heard.0[row] = spread;
                    changed = true;
                }
            }
            if !changed {
                return heard;
            }
        }
    }
}

/// The chance out of 256 that an enemy's shot over `cells` (as its aim counts them) hits:
/// `256 - 16 * cells` if the player has the enemy `in_view`, `256 - 8 * cells` if not, from
/// 160 rather than 256 while he is `running`.
pub const fn enemy_hit_chance(cells: i32, in_view: bool, running: bool) -> i32 {
    let base = if running { 160 } else { 256 };
    let per_cell = if in_view { 16 } else { 8 };
    base - per_cell * cells
}

/// The damage an enemy's hit over `cells` does with roll `roll`: `roll / 4` within 2 cells,
/// `roll / 8` within 4, `roll / 16` beyond; a quarter of that on [`Difficulty::Easy`].
pub const fn enemy_damage(roll: u8, cells: i32, difficulty: Difficulty) -> u8 {
    let damage = roll
        >> match cells {
            ..=1 => 2,
            2 | 3 => 3,
            _ => 4,
        };
    if matches!(difficulty, Difficulty::Easy) {
        damage >> 2
    } else {
        damage
    }
}

/// The damage of the player's gun shot over `cells` with roll `roll`: `roll / 4` within 2
/// cells, `roll / 6` within 4; beyond, `None` (a miss) when `roll / 12` is less than the
/// distance, else `roll / 6`.
pub const fn gun_damage(roll: u8, cells: i32) -> Option<u8> {
    match cells {
        ..=1 => Some(roll / 4),
        2 | 3 => Some(roll / 6),
        _ if ((roll / 12) as i32) < cells => None,
        _ => Some(roll / 6),
    }
}

/// The bits of `open` joined to the bits of `seed` (a subset of `open`) through runs of
/// `open` bits: the seed spread both ways by shifts of 1, 2, 4, ... 32 (each step lets the
/// spread cross twice as many bits as the last).
pub const fn spread_along_row(seed: u64, open: u64) -> u64 {
    let (mut up, mut down) = (seed, seed);
    let (mut up_open, mut down_open) = (open, open);
    let mut shift = 1;
    while shift < 64 {
        up |= up_open & (up << shift);
        up_open &= up_open << shift;
        down |= down_open & (down >> shift);
        down_open &= down_open >> shift;
        shift *= 2;
    }
    up | down
}
