//! The world around the player: doors, push-walls, scenery, pickups and enemies, and how
//! they change tic by tic.
//!
//! A level's [`Map`] holds only its walls; everything else a level's things describe lives
//! here, in fixed-capacity arrays (no allocation, about 13 KiB in all, so the DOS program
//! can keep it on its stack). The capacities are Wolfenstein 3D's or above, for the fights
//! to come: at most [`MAX_DOORS`] doors (Wolf3D's 64), [`MAX_PROPS`] objects and pickups
//! (its 400 statics) and [`MAX_ENEMIES`] enemies (its 150 actors) ([`Capacity::limit`]), and
//! every push-wall a level marks (a set of cells, one moving at a time). A level with more
//! things of a kind than its capacity is refused ([`World::load`] answers
//! [`PackError::TooMany`]), never loaded without the rest.
//!
//! # Doors
//! A door is a slab across the middle of its cell, drawn by the ray caster
//! ([`crate::raycast`], through this module's [`Obstacles`] implementation). Using it
//! (Space, facing its cell from the next cell) starts it opening, if the player holds its
//! key; it opens in [`DOOR_MOVE_TICS`] tics, stays open [`DOOR_OPEN_TICS`] tics, then closes
//! as soon as its doorway is clear of the player and of enemies (something in the doorway of
//! a closing door opens it again). Rays pass through the open part of the slab; movement is
//! blocked unless the door is fully open.
//!
//! # Push-walls
//! A push-wall is a wall cell marked as secret. Using it slides it away from the player,
//! [`PUSH_TILES`] tiles over [`PUSH_TICS_PER_TILE`] tics a tile (fewer if something is in the
//! way), and where it stops it becomes an ordinary wall again. While it moves, its cell in
//! the map is empty and the block is a [`SlidingBlock`] that rays and movement meet; it waits
//! rather than move into the player.
//!
//! # Things
//! Scenery and pickups stand at their cells' centres; pillars, plants, barrels and tables
//! block their cell, lamps hang overhead and do not. Pickups are taken by walking into their
//! cell: treasure and chests add to [`World::score`], a first-aid kit (25) and food (10) to
//! [`World::health`] (only when below 100), keys to [`World::keys`], clips and guns to the
//! player's [`World::arsenal`] ([`weapons`]). Enemies are in [`enemies`]; the fight, tic by
//! tic (the player's blows and shots, the enemies' states, walks and shots, the noise of a
//! shot), in [`fighting`].
//!
//! # The fight's state
//! Everything a fight changes is here too, so that one tic is a function of the world, the
//! player and his controls: the dice ([`crate::random`]), the cells the enemies hold, the
//! difficulty (which enemies [`World::load`] adds, how hard their shots hit), the tally, and
//! what happened in the last tic ([`World::events`], for the sounds). [`World::update`] plays
//! no tic once the player is dead ([`World::player_dead`]).
//!
//! # The exit
//! The exit switch is a wall cell drawn with the pack's exit texture (its cell value is
//! [`World::exit_cell`], which [`World::load`] takes from the pack's `WALL` header). Using
//! it ends the level: [`World::level_complete`] turns true and [`World::update`] plays no
//! further tics, so the platform can load the next level at that very tic.

pub mod enemies;
pub mod fighting;
mod save;
pub mod weapons;

use crate::camera::Camera;
use crate::controls::Controls;
use crate::fixed::Fixed;
use crate::game::{Game, Player, Solid, TICS_PER_SECOND};
use crate::map::{EMPTY, MAX_SIDE, Map};
use crate::pack::{ByteSource, Capacity, Pack, PackError, TAG_LEVELS};
use crate::random::Dice;
use crate::raycast::{CellStops, DoorSlab, Obstacles, SlidingBlock};
use crate::render::sprites::SpriteView;
use crate::things::{
    Difficulty, DoorOrientation, Key, ObjectKind, PickupKind, SpriteKind, Thing, ThingKind,
};
use crate::trig;

pub use enemies::Enemy;
pub use weapons::{ARSENAL_LEN, Arsenal, Weapon};

/// The most doors a world holds (Wolfenstein 3D's `MAXDOORS`; a cell's mark has room for
/// door numbers up to 127).
pub const MAX_DOORS: usize = 64;
/// The most objects and pickups a world holds (Wolfenstein 3D's `MAXSTATS`).
pub const MAX_PROPS: usize = 400;
/// The most enemies a world holds (Wolfenstein 3D's `MAXACTORS`).
pub const MAX_ENEMIES: usize = 150;

impl Capacity {
    /// The most things the capacity holds: one of the constants above, the sizes of the
    /// world's arrays.
    pub const fn limit(self) -> usize {
        match self {
            Self::Doors => MAX_DOORS,
            Self::Props => MAX_PROPS,
            Self::Enemies => MAX_ENEMIES,
        }
    }
}

/// Tics a door takes to open or to close: 64, a little under a second.
pub const DOOR_MOVE_TICS: u16 = 64;
/// Tics a door stays open before it tries to close: three seconds.
pub const DOOR_OPEN_TICS: u16 = 3 * TICS_PER_SECOND as u16;
/// The bits of a cell's mark that hold its door (1 + the door's index, or 0).
const DOOR_BITS: u8 = 0x7f;
/// The bit of a cell's mark set while the sliding push-wall's path covers the cell.
const ON_SLIDE_PATH: u8 = 0x80;
/// How far a door slides in one tic.
const DOOR_STEP: Fixed = Fixed(Fixed::ONE.0 / DOOR_MOVE_TICS as i32);

/// How many tiles a push-wall slides when nothing is in the way.
pub const PUSH_TILES: i32 = 2;
/// Tics a push-wall takes to slide one tile: two tiles in 64 tics, about a second.
pub const PUSH_TICS_PER_TILE: i32 = 32;
/// How far a push-wall slides in one tic.
const PUSH_STEP: Fixed = Fixed(Fixed::ONE.0 / PUSH_TICS_PER_TILE);

/// The health the player starts with, and the most a first-aid kit restores to.
pub const FULL_HEALTH: u8 = 100;
/// Health a first-aid kit gives.
pub const HEALTH_KIT: u8 = 25;
/// Health a meal gives.
pub const FOOD_HEALTH: u8 = 10;
/// Rounds in a clip found in a level.
pub const CLIP_ROUNDS: u8 = 8;
/// Rounds in a clip an enemy dropped.
pub const DROPPED_CLIP_ROUNDS: u8 = 4;
/// Points for a treasure.
pub const TREASURE_POINTS: u32 = 100;
/// Points for a chest.
pub const CHEST_POINTS: u32 = 1000;

/// The textures and sprites the world is drawn with, as the pack names them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Art {
    /// Texture number (wall cell value) of a door; texture 1 if the pack has none.
    pub door: u8,
    /// Texture number of a locked door; the door's if the pack has none.
    pub locked: u8,
    /// Texture number of the walls beside a door, if the pack has one.
    pub jamb: Option<u8>,
    /// Each [`SpriteKind`]'s `(first sprite, frames)`, in [`SpriteKind::ALL`] order.
    pub sprites: [(u16, u16); SpriteKind::COUNT],
}

impl Art {
    /// No art: doors drawn with texture 1, no jambs, no sprites.
    pub const NONE: Self = Self {
        door: 1,
        locked: 1,
        jamb: None,
        sprites: [(0, 0); SpriteKind::COUNT],
    };

    /// The art of a pack: its `WALL` header's door textures and its sprite table.
    pub fn from_pack<S: ByteSource + ?Sized>(pack: &Pack<S>) -> Result<Self, PackError> {
        let info = pack.wall_info()?;
        let number = |index: u16| (index + 1) as u8;
        let door = info.door.map_or(1, number);
        let mut sprites = [(0, 0); SpriteKind::COUNT];
        for (entry, kind) in sprites.iter_mut().zip(SpriteKind::ALL) {
            *entry = pack.sprite_frames(kind)?;
        }
        Ok(Self {
            door,
            locked: info.locked.map_or(door, number),
            jamb: info.jamb.map(number),
            sprites,
        })
    }

    /// The sprite index of `kind`'s frame `frame`, if the pack has that frame.
    pub const fn sprite(&self, kind: SpriteKind, frame: u16) -> Option<u16> {
        let (first, frames) = self.sprites[kind as usize];
        if frame < frames {
            Some(first + frame)
        } else {
            None
        }
    }
}

/// What a door is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DoorMotion {
    /// Shut, and staying so.
    Closed,
    /// Sliding open.
    Opening,
    /// Fully open; the tics left before it tries to close.
    Open(u16),
    /// Sliding shut.
    Closing,
}

/// A sliding door.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Door {
    /// Cell column.
    pub x: u8,
    /// Cell row.
    pub y: u8,
    /// Which way its slab runs.
    pub orientation: DoorOrientation,
    /// The key it needs, if any.
    pub lock: Option<Key>,
    /// How far it is open, `0..=1`.
    pub open: Fixed,
    /// What it is doing.
    pub motion: DoorMotion,
}

/// What a prop is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PropKind {
    /// Scenery.
    Object(ObjectKind),
    /// Something to pick up.
    Pickup(PickupKind),
}

impl PropKind {
    /// The sprite kind that draws it.
    pub const fn sprite(self) -> SpriteKind {
        match self {
            Self::Object(kind) => kind.sprite(),
            Self::Pickup(kind) => kind.sprite(),
        }
    }

    /// Whether it blocks its cell: every object but the overhead lamp.
    pub const fn blocks(self) -> bool {
        matches!(self, Self::Object(kind) if !matches!(kind, ObjectKind::Lamp))
    }
}

/// An object or a pickup, standing still.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Prop {
    /// East position of its centre, in tiles.
    pub x: Fixed,
    /// South position of its centre, in tiles.
    pub y: Fixed,
    /// What it is.
    pub kind: PropKind,
    /// Whether it has been picked up (and is gone).
    pub taken: bool,
    /// Whether an enemy dropped it (a dropped clip holds fewer rounds).
    pub dropped: bool,
}

impl Prop {
    /// The cell it stands in.
    pub const fn cell(&self) -> (i32, i32) {
        (self.x.floor(), self.y.floor())
    }
}

/// The keys the player holds, one bit each.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Keys(u8);

impl Keys {
    const fn bit(key: Key) -> u8 {
        match key {
            Key::Gold => 1,
            Key::Silver => 2,
        }
    }

    /// Whether `key` is held.
    pub const fn has(self, key: Key) -> bool {
        self.0 & Self::bit(key) != 0
    }

    /// Adds `key`.
    pub const fn add(&mut self, key: Key) {
        self.0 |= Self::bit(key);
    }
}

/// A push-wall on its way.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Sliding {
    /// The wall's texture number.
    cell: u8,
    /// The cell it started from.
    from: (i32, i32),
    /// The direction it moves in, one of the four unit steps.
    step: (i32, i32),
    /// How far it has moved.
    travelled: Fixed,
    /// How far it will move.
    distance: Fixed,
}

impl Sliding {
    /// The block's north-west corner after moving `travelled`.
    fn corner(&self, travelled: Fixed) -> (Fixed, Fixed) {
        let along = |from: i32, step: i32| Fixed(Fixed::from_int(from).0 + step * travelled.0);
        (
            along(self.from.0, self.step.0),
            along(self.from.1, self.step.1),
        )
    }
}

/// Whether the one-tile square at north-west corner (x, y) overlaps cell (cx, cy).
fn square_overlaps_cell(x: Fixed, y: Fixed, cx: i32, cy: i32) -> bool {
    let (cell_x, cell_y) = (Fixed::from_int(cx), Fixed::from_int(cy));
    x < cell_x + Fixed::ONE
        && cell_x < x + Fixed::ONE
        && y < cell_y + Fixed::ONE
        && cell_y < y + Fixed::ONE
}

/// A set of cells of the largest grid, a bit each (512 bytes): membership is one load, so
/// the world can ask it of every cell it meets without walking a list.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CellSet([u64; MAX_SIDE]);

impl CellSet {
    /// No cells.
    pub const EMPTY: Self = Self([0; MAX_SIDE]);

    /// The row word and bit of cell (x, y); `None` off the largest grid.
    const fn place(x: i32, y: i32) -> Option<(usize, u64)> {
        if x < 0 || y < 0 || x >= MAX_SIDE as i32 || y >= MAX_SIDE as i32 {
            None
        } else {
            Some((y as usize, 1 << x))
        }
    }

    /// Whether cell (x, y) is in the set (never, off the largest grid).
    pub const fn contains(&self, x: i32, y: i32) -> bool {
        match Self::place(x, y) {
            Some((row, bit)) => self.0[row] & bit != 0,
            None => false,
        }
    }

    /// Adds cell (x, y); `false` if it is off the largest grid or already in the set.
    pub const fn insert(&mut self, x: i32, y: i32) -> bool {
        match Self::place(x, y) {
            Some((row, bit)) if self.0[row] & bit == 0 => {
                self.0[row] |= bit;
                true
            }
            _ => false,
        }
    }

    /// Takes cell (x, y) out of the set.
    pub const fn remove(&mut self, x: i32, y: i32) {
        if let Some((row, bit)) = Self::place(x, y) {
            self.0[row] &= !bit;
        }
    }

    /// How many cells are in the set.
    pub fn len(&self) -> usize {
        self.0.iter().map(|row| row.count_ones() as usize).sum()
    }

    /// Whether the set is empty.
    pub fn is_empty(&self) -> bool {
        self.0.iter().all(|&row| row == 0)
    }
}

/// Everything in a level besides its walls and the player; see the module documentation.
#[derive(Clone, Debug)]
pub struct World {
    art: Art,
    doors: [Door; MAX_DOORS],
    door_count: usize,
    /// For each cell (`Map::index_of`): in the low bits ([`DOOR_BITS`]) 1 + the index of its
    /// door, or 0; [`ON_SLIDE_PATH`] while the sliding push-wall's path covers the cell. So
    /// it is the ray caster's [`Obstacles::stops`] as it is, and a door is one load.
    marks: CellStops,
    /// The push-walls not yet pushed.
    push_walls: CellSet,
    sliding: Option<Sliding>,
    props: [Prop; MAX_PROPS],
    prop_count: usize,
    /// The cells that solid scenery blocks ([`PropKind::blocks`]; it is never taken).
    solid_props: CellSet,
    enemies: [Enemy; MAX_ENEMIES],
    enemy_count: usize,
    /// Points from treasure picked up and enemies killed.
    pub score: u32,
    /// The player's health, 0..=100.
    pub health: u8,
    /// The keys picked up.
    pub keys: Keys,
    /// Whether Space was held in the previous tic: a use happens when it goes down.
    use_held: bool,
    /// The cell value of the exit switch, if the level's art has one.
    exit_cell: Option<u8>,
    /// Whether the player has used the exit switch.
    level_complete: bool,
    /// The player's weapons and rounds.
    pub arsenal: Arsenal,
    /// The game's dice (part of the state, so a demo replays the same fight).
    dice: Dice,
    /// How hard the game is: which enemies [`World::load`] adds, how much their shots hurt.
    difficulty: Difficulty,
    /// The cells living enemies stand in or walk to (they block the player and each other).
    occupied: CellSet,
    /// Whether the player ran in the last tic (enemies hit a running player less often).
    player_running: bool,
    /// What happened in the last tic.
    events: Events,
    /// The level's kills, secrets and treasure so far, and their totals.
    pub tally: Tally,
}

/// What happened in one tic, for the sounds and the screen.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Events {
    /// The player struck or fired with this weapon.
    pub attack: Option<Weapon>,
    /// An enemy noticed the player and comes for him.
    pub alert: bool,
    /// An enemy fired.
    pub enemy_fired: bool,
    /// An enemy was hit and lives.
    pub enemy_hurt: bool,
    /// An enemy was killed.
    pub enemy_killed: bool,
    /// The player was hit.
    pub player_hurt: bool,
}

impl Events {
    /// A tic in which nothing happened.
    pub const NONE: Self = Self {
        attack: None,
        alert: false,
        enemy_fired: false,
        enemy_hurt: false,
        enemy_killed: false,
        player_hurt: false,
    };
}

/// What the end-of-level screen counts: kills, secrets found, treasure taken, each against
/// the level's total.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Tally {
    /// Enemies killed.
    pub kills: u16,
    /// Enemies the level holds at this difficulty.
    pub kill_total: u16,
    /// Push-walls pushed.
    pub secrets: u16,
    /// Push-walls the level marks.
    pub secret_total: u16,
    /// Treasures and chests taken.
    pub treasures: u16,
    /// Treasures and chests the level holds.
    pub treasure_total: u16,
    /// The level's par time in seconds (0: none), from its pack record.
    pub par_seconds: u16,
}

impl Tally {
    /// A level not yet begun: nothing done, nothing to do, no par.
    pub const NONE: Self = Self {
        kills: 0,
        kill_total: 0,
        secrets: 0,
        secret_total: 0,
        treasures: 0,
        treasure_total: 0,
        par_seconds: 0,
    };

    /// `done` of `total` in whole percent, rounded down; 100 when there are none.
    pub const fn percent(done: u16, total: u16) -> u8 {
        if total == 0 {
            100
        } else {
            (done as u32 * 100 / total as u32) as u8
        }
    }
}

impl World {
    /// An empty world drawn with `art`: no things, full health, no score, no keys.
    pub const fn new(art: Art) -> Self {
        // The fillers are all zero bytes (a lock of `None` is not), so the arrays below
        // are cleared by a memset, with no constant in the data segment.
        const CLOSED: Door = Door {
            x: 0,
            y: 0,
            orientation: DoorOrientation::WestEast,
            lock: Some(Key::Gold),
            open: Fixed::ZERO,
            motion: DoorMotion::Closed,
        };
        const NOTHING: Prop = Prop {
            x: Fixed::ZERO,
            y: Fixed::ZERO,
            kind: PropKind::Object(ObjectKind::Pillar),
            taken: false,
            dropped: false,
        };
        // The arrays' fillers (never read past the counts) as whole constants: written
        // straight into the world, where the repeat expressions were built in a temporary
        // of 8 KiB on the stack and copied.
        const DOORS: [Door; MAX_DOORS] = [CLOSED; MAX_DOORS];
        const PROPS: [Prop; MAX_PROPS] = [NOTHING; MAX_PROPS];
        const ENEMIES: [Enemy; MAX_ENEMIES] = [Enemy::EMPTY_SLOT; MAX_ENEMIES];
        Self {
            art,
            doors: DOORS,
            door_count: 0,
            marks: [0; MAX_SIDE * MAX_SIDE],
            push_walls: CellSet::EMPTY,
            sliding: None,
            props: PROPS,
            prop_count: 0,
            solid_props: CellSet::EMPTY,
            enemies: ENEMIES,
            enemy_count: 0,
            score: 0,
            health: FULL_HEALTH,
            keys: Keys(0),
            use_held: false,
            exit_cell: None,
            level_complete: false,
            arsenal: Arsenal::new(),
            dice: Dice::new(),
            difficulty: Difficulty::Hardest,
            occupied: CellSet::EMPTY,
            player_running: false,
            events: Events::NONE,
            tally: Tally::NONE,
        }
    }

    /// Empties the world (keeping its art, its difficulty and the player's arsenal), in
    /// place: [`World::new`] without a temporary.
    pub fn clear(&mut self) {
        self.door_count = 0;
        self.marks = [0; MAX_SIDE * MAX_SIDE];
        self.push_walls = CellSet::EMPTY;
        self.sliding = None;
        self.prop_count = 0;
        self.solid_props = CellSet::EMPTY;
        self.enemy_count = 0;
        self.score = 0;
        self.health = FULL_HEALTH;
        self.keys = Keys(0);
        self.use_held = false;
        self.level_complete = false;
        self.dice = Dice::new();
        self.occupied = CellSet::EMPTY;
        self.player_running = false;
        self.events = Events::NONE;
        self.tally = Tally::NONE;
    }

    /// How hard the game is.
    pub const fn difficulty(&self) -> Difficulty {
        self.difficulty
    }

    /// Sets how hard the game is: [`World::load`] then adds the enemies marked for it, and
    /// enemies' shots do a quarter of their damage on [`Difficulty::Easy`].
    pub const fn set_difficulty(&mut self, difficulty: Difficulty) {
        self.difficulty = difficulty;
    }

    /// What happened in the last tic played.
    pub const fn events(&self) -> Events {
        self.events
    }

    /// Whether the player has been killed: no tic is played any more.
    pub const fn player_dead(&self) -> bool {
        self.health == 0
    }

    /// The art the world is drawn with.
    pub const fn art(&self) -> &Art {
        &self.art
    }

    /// The wall cell value that is the exit switch, if there is one.
    pub const fn exit_cell(&self) -> Option<u8> {
        self.exit_cell
    }

    /// Makes wall cells of value `cell` the exit switch (`None`: the level has no exit).
    /// [`World::load`] sets it from the pack; [`World::clear`] keeps it.
    pub const fn set_exit_cell(&mut self, cell: Option<u8>) {
        self.exit_cell = cell;
    }

    /// Whether the player has used the exit switch: the level is over.
    pub const fn level_complete(&self) -> bool {
        self.level_complete
    }

    /// Empties the world and fills it with the `thing_count` things of level `level` of
    /// `pack` (the count [`Pack::load_level`] reports); the exit switch is the pack's exit
    /// texture. A level whose things do not fit is refused (see [`World::add_thing`]).
    pub fn load<S: ByteSource + ?Sized>(
        &mut self,
        pack: &Pack<S>,
        level: u16,
        thing_count: u16,
    ) -> Result<(), PackError> {
        self.clear();
        self.exit_cell = pack.wall_info()?.exit.map(|index| (index + 1) as u8);
        for index in 0..thing_count {
            self.add_thing(&pack.thing(level, index)?)?;
        }
        self.mark_occupied();
        Ok(())
    }

    /// How many things the world holds in `capacity`.
    pub const fn count(&self, capacity: Capacity) -> usize {
        match capacity {
            Capacity::Doors => self.door_count,
            Capacity::Props => self.prop_count,
            Capacity::Enemies => self.enemy_count,
        }
    }

    /// Adds a thing of a level at its cell (centred there), and counts it in the tally's
    /// totals; an enemy marked for a harder game than [`World::difficulty`] is left out.
    /// Refused with [`PackError::TooMany`] when its capacity is full, and as a malformed
    /// `LEVL` section when it is a second door or push-wall in one cell or one off the
    /// largest grid.
    pub fn add_thing(&mut self, thing: &Thing) -> Result<(), PackError> {
        match thing.kind {
            ThingKind::Enemy {
                from_difficulty, ..
            } if from_difficulty > self.difficulty => return Ok(()),
            ThingKind::Enemy { .. } => self.tally.kill_total += 1,
            ThingKind::PushWall => self.tally.secret_total += 1,
            ThingKind::Pickup(PickupKind::Treasure | PickupKind::Chest) => {
                self.tally.treasure_total += 1;
            }
            _ => {}
        }
        if let Some(capacity) = Capacity::of(&thing.kind)
            && self.count(capacity) == capacity.limit()
        {
            return Err(PackError::TooMany(capacity));
        }
        let centre = |cell: u8| Fixed(Fixed::from_int(i32::from(cell)).0 + Fixed::HALF.0);
        let (x, y) = (centre(thing.x), centre(thing.y));
        let added = match thing.kind {
            ThingKind::Door { orientation, lock } => {
                self.add_door(thing.x, thing.y, orientation, lock, Fixed::ZERO)
            }
            ThingKind::PushWall => self.add_push_wall(thing.x, thing.y),
            ThingKind::Object(kind) => self.add_prop(x, y, PropKind::Object(kind)),
            ThingKind::Pickup(kind) => self.add_prop(x, y, PropKind::Pickup(kind)),
            ThingKind::Enemy {
                kind,
                facing,
                patrol,
                ..
            } => self.add_enemy(Enemy::new(kind, x, y, facing.angle(), patrol)),
        };
        if added {
            Ok(())
        } else {
            Err(PackError::BadSection(TAG_LEVELS))
        }
    }

    /// Adds a door in cell (x, y), `open` (`0..=1`) of the way open: fully open doors are
    /// [`DoorMotion::Open`], others [`DoorMotion::Closed`] where they are. `false` if the
    /// cell is off the largest grid, already has a door, or the doors are full.
    pub fn add_door(
        &mut self,
        x: u8,
        y: u8,
        orientation: DoorOrientation,
        lock: Option<Key>,
        open: Fixed,
    ) -> bool {
        let (column, row) = (usize::from(x), usize::from(y));
        if self.door_count == MAX_DOORS || column >= MAX_SIDE || row >= MAX_SIDE {
            return false;
        }
        if self.marks[Map::index_of(column, row)] & DOOR_BITS != 0 {
            return false;
        }
        let open = open.max(Fixed::ZERO).min(Fixed::ONE);
        self.doors[self.door_count] = Door {
            x,
            y,
            orientation,
            lock,
            open,
            motion: if open == Fixed::ONE {
                DoorMotion::Open(DOOR_OPEN_TICS)
            } else {
                DoorMotion::Closed
            },
        };
        self.door_count += 1;
        self.marks[Map::index_of(column, row)] |= self.door_count as u8;
        true
    }

    /// Marks the wall in cell (x, y) as a push-wall; `false` if it is off the largest grid
    /// or already one.
    pub fn add_push_wall(&mut self, x: u8, y: u8) -> bool {
        self.push_walls.insert(i32::from(x), i32::from(y))
    }

    /// Adds an object or pickup centred at (x, y); `false` if the props are full.
    pub fn add_prop(&mut self, x: Fixed, y: Fixed, kind: PropKind) -> bool {
        if self.prop_count == MAX_PROPS {
            return false;
        }
        let prop = Prop {
            x,
            y,
            kind,
            taken: false,
            dropped: false,
        };
        if kind.blocks() {
            let (column, row) = prop.cell();
            self.solid_props.insert(column, row);
        }
        self.props[self.prop_count] = prop;
        self.prop_count += 1;
        true
    }

    /// Adds an enemy; `false` if the enemies are full.
    pub fn add_enemy(&mut self, enemy: Enemy) -> bool {
        if self.enemy_count == MAX_ENEMIES {
            return false;
        }
        self.enemies[self.enemy_count] = enemy;
        self.enemy_count += 1;
        true
    }

    /// The doors.
    pub fn doors(&self) -> &[Door] {
        &self.doors[..self.door_count]
    }

    /// The cells of the push-walls not yet pushed.
    pub const fn push_walls(&self) -> &CellSet {
        &self.push_walls
    }

    /// The objects and pickups (taken pickups included, marked).
    pub fn props(&self) -> &[Prop] {
        &self.props[..self.prop_count]
    }

    /// The enemies.
    pub fn enemies(&self) -> &[Enemy] {
        &self.enemies[..self.enemy_count]
    }

    /// The index of the door in cell (x, y), if there is one.
    #[inline]
    pub fn door_index(&self, x: i32, y: i32) -> Option<usize> {
        if !(0..MAX_SIDE as i32).contains(&x) || !(0..MAX_SIDE as i32).contains(&y) {
            return None;
        }
        match self.marks[Map::index_of(x as usize, y as usize)] & DOOR_BITS {
            0 => None,
            door => Some(usize::from(door) - 1),
        }
    }

    /// The ray caster's view of door number `door` (an index into the doors).
    #[inline]
    fn door_slab(&self, door: usize) -> Option<DoorSlab> {
        let door = self.doors.get(door)?;
        Some(DoorSlab {
            runs_north_south: door.orientation == DoorOrientation::NorthSouth,
            open: door.open,
            cell: if door.lock.is_some() {
                self.art.locked
            } else {
                self.art.door
            },
        })
    }

    /// The moving push-wall's north-west corner, if one is moving.
    pub fn sliding_corner(&self) -> Option<(Fixed, Fixed)> {
        self.sliding
            .map(|sliding| sliding.corner(sliding.travelled))
    }

    /// Whether cell (x, y) blocks the player: a wall or outside the grid, a door not fully
    /// open, the moving push-wall, solid scenery, or a living enemy standing in it or walking
    /// into it.
    pub fn blocks(&self, map: &Map, x: i32, y: i32) -> bool {
        if map.cell(x, y) != Some(EMPTY) {
            return true;
        }
        if self
            .door_index(x, y)
            .is_some_and(|index| self.doors[index].open < Fixed::ONE)
        {
            return true;
        }
        if self
            .sliding_corner()
            .is_some_and(|(corner_x, corner_y)| square_overlaps_cell(corner_x, corner_y, x, y))
        {
            return true;
        }
        self.solid_props.contains(x, y) || self.occupied.contains(x, y)
    }

    /// Starts the push-wall in cell (x, y) sliding one way along `step` (a unit step):
    /// clears its cell and slides it up to [`PUSH_TILES`] tiles, as far as the cells behind
    /// it are empty floor with no door or thing. `false` (and nothing happens) if the cell
    /// is not an unpushed push-wall, a push-wall is already moving, or there is no room.
    pub fn push(&mut self, map: &mut Map, x: i32, y: i32, step: (i32, i32)) -> bool {
        if !self.push_walls.contains(x, y) {
            return false;
        }
        let Some(cell) = map.cell(x, y) else {
            return false;
        };
        if self.sliding.is_some() || cell == EMPTY {
            return false;
        }
        let room = (1..=PUSH_TILES)
            .take_while(|&k| {
                let (cx, cy) = (x + k * step.0, y + k * step.1);
                map.cell(cx, cy) == Some(EMPTY)
                    && self.door_index(cx, cy).is_none()
                    && !self
                        .props()
                        .iter()
                        .any(|p| !p.taken && p.cell() == (cx, cy))
                    && !self.enemies().iter().any(|e| e.cell() == (cx, cy))
            })
            .count();
        if room == 0 {
            return false;
        }
        map.set(x as usize, y as usize, EMPTY);
        self.push_walls.remove(x, y);
        self.tally.secrets += 1;
        let sliding = Sliding {
            cell,
            from: (x, y),
            step,
            travelled: Fixed::ZERO,
            distance: Fixed::from_int(room as i32),
        };
        self.mark_slide_path(&sliding, true);
        self.sliding = Some(sliding);
        true
    }

    /// Plays `tics` tics: each moves the player by `controls` (stopped by everything that
    /// blocks), plays the weapon's attack, uses what is in front of them if Space went down,
    /// picks up what they walked onto, and moves the doors, the push-wall and the enemies.
    /// Once the level is complete or the player is dead no tic is played: the tic that used
    /// the exit, or that killed him, is the level's last.
    pub fn update(&mut self, game: &mut Game, map: &mut Map, controls: &Controls, tics: u32) {
        for _ in 0..tics {
            if self.level_complete || self.player_dead() {
                return;
            }
            self.events = Events::NONE;
            game.player
                .tic(&Surroundings { map, world: self }, controls);
            game.tics = game.tics.wrapping_add(1);
            self.player_running = controls.run && controls.moves();
            if let Some(weapon) = self.arsenal.tic(controls.fire, controls.weapon) {
                self.events.attack = Some(weapon);
                self.player_attacks(weapon, map, &game.player);
            }
            if controls.use_action && !self.use_held {
                self.use_in_front(map, &game.player);
            }
            self.use_held = controls.use_action;
            self.pick_up(&game.player);
            self.tic(map, &game.player);
        }
    }

    /// One tic of everything that moves by itself: doors, the push-wall, enemies (which
    /// first mark the cells they hold, for each other and for the player's next move).
    pub fn tic(&mut self, map: &mut Map, player: &Player) {
        self.mark_occupied();
        self.move_doors(player);
        self.move_push_wall(map, player);
        for index in 0..self.enemy_count {
            self.enemy_tic(index, map, player);
        }
    }

    /// Uses the door, push-wall or exit switch in the cell in front of the player (the
    /// neighbour in the compass direction nearest their facing).
    fn use_in_front(&mut self, map: &mut Map, player: &Player) {
        let step = trig::cardinal_step(player.angle);
        let (x, y) = (player.x.floor() + step.0, player.y.floor() + step.1);
        if self.exit_cell.is_some() && map.cell(x, y) == self.exit_cell {
            self.level_complete = true;
        } else if let Some(index) = self.door_index(x, y) {
            let door = self.doors[index];
            let unlocked = door.lock.is_none_or(|key| self.keys.has(key));
            let motion = match door.motion {
                DoorMotion::Closed | DoorMotion::Closing if unlocked => DoorMotion::Opening,
                DoorMotion::Open(_) if self.doorway_clear(&door, player) => DoorMotion::Closing,
                other => other,
            };
            self.doors[index].motion = motion;
        } else {
            self.push(map, x, y, step);
        }
    }

    /// Takes every pickup in the player's cell that they can use.
    fn pick_up(&mut self, player: &Player) {
        let here = (player.x.floor(), player.y.floor());
        for index in 0..self.prop_count {
            let prop = self.props[index];
            let PropKind::Pickup(kind) = prop.kind else {
                continue;
            };
            if prop.taken || prop.cell() != here {
                continue;
            }
            let taken = match kind {
                PickupKind::Treasure => {
                    self.score = self.score.saturating_add(TREASURE_POINTS);
                    self.tally.treasures += 1;
                    true
                }
                PickupKind::Chest => {
                    self.score = self.score.saturating_add(CHEST_POINTS);
                    self.tally.treasures += 1;
                    true
                }
                PickupKind::Health if self.health < FULL_HEALTH => {
                    self.health = self.health.saturating_add(HEALTH_KIT).min(FULL_HEALTH);
                    true
                }
                PickupKind::Health => false,
                PickupKind::KeyGold => {
                    self.keys.add(Key::Gold);
                    true
                }
                PickupKind::KeySilver => {
                    self.keys.add(Key::Silver);
                    true
                }
                PickupKind::Clip => self.arsenal.add_ammo(if prop.dropped {
                    DROPPED_CLIP_ROUNDS
                } else {
                    CLIP_ROUNDS
                }),
                PickupKind::MachineGun => {
                    self.arsenal.add_weapon(Weapon::MachineGun);
                    true
                }
                PickupKind::ChainGun => {
                    self.arsenal.add_weapon(Weapon::ChainGun);
                    true
                }
                PickupKind::Food if self.health < FULL_HEALTH => {
                    self.health = self.health.saturating_add(FOOD_HEALTH).min(FULL_HEALTH);
                    true
                }
                PickupKind::Food => false,
            };
            self.props[index].taken = taken;
        }
    }

    /// Whether nothing is in the door's cell: neither the player's square nor an enemy.
    fn doorway_clear(&self, door: &Door, player: &Player) -> bool {
        let (x, y) = (i32::from(door.x), i32::from(door.y));
        !player.overlaps_cell(x, y) && !self.enemies().iter().any(|enemy| enemy.overlaps_cell(x, y))
    }

    fn move_doors(&mut self, player: &Player) {
        for index in 0..self.door_count {
            let door = self.doors[index];
            let clear = self.doorway_clear(&door, player);
            let (open, motion) = match door.motion {
                DoorMotion::Closed => (Fixed::ZERO, DoorMotion::Closed),
                DoorMotion::Opening => {
                    let open = (door.open + DOOR_STEP).min(Fixed::ONE);
                    if open == Fixed::ONE {
                        (open, DoorMotion::Open(DOOR_OPEN_TICS))
                    } else {
                        (open, DoorMotion::Opening)
                    }
                }
                DoorMotion::Open(0) if clear => (door.open, DoorMotion::Closing),
                DoorMotion::Open(left) => (door.open, DoorMotion::Open(left.saturating_sub(1))),
                DoorMotion::Closing if !clear => (door.open, DoorMotion::Opening),
                DoorMotion::Closing => {
                    let open = (door.open - DOOR_STEP).max(Fixed::ZERO);
                    if open == Fixed::ZERO {
                        (open, DoorMotion::Closed)
                    } else {
                        (open, DoorMotion::Closing)
                    }
                }
            };
            self.doors[index].open = open;
            self.doors[index].motion = motion;
        }
    }

    /// Sets (`on`) or clears [`ON_SLIDE_PATH`] on the cells `sliding` moves through, from its
    /// first cell to its last: every cell the block can overlap on the way.
    #[inline(never)]
    fn mark_slide_path(&mut self, sliding: &Sliding, on: bool) {
        for k in 0..=sliding.distance.floor() {
            let (x, y) = (
                sliding.from.0 + k * sliding.step.0,
                sliding.from.1 + k * sliding.step.1,
            );
            let mark = &mut self.marks[Map::index_of(x as usize, y as usize)];
            if on {
                *mark |= ON_SLIDE_PATH;
            } else {
                *mark &= !ON_SLIDE_PATH;
            }
        }
    }

    /// One tic of the sliding push-wall alone (waiting while `player` is in its way): what
    /// a scene set mid-slide plays, without the rest of [`World::tic`].
    pub fn move_push_wall(&mut self, map: &mut Map, player: &Player) {
        let Some(mut sliding) = self.sliding else {
            return;
        };
        let next = (sliding.travelled + PUSH_STEP).min(sliding.distance);
        let (x, y) = sliding.corner(next);
        let into_player = (x.floor()..=(x + Fixed(Fixed::ONE.0 - 1)).floor()).any(|cx| {
            (y.floor()..=(y + Fixed(Fixed::ONE.0 - 1)).floor())
                .any(|cy| player.overlaps_cell(cx, cy))
        });
        if into_player {
            return;
        }
        sliding.travelled = next;
        if next == sliding.distance {
            let (cx, cy) = (x.floor(), y.floor());
            map.set(cx as usize, cy as usize, sliding.cell);
            self.mark_slide_path(&sliding, false);
            self.sliding = None;
        } else {
            self.sliding = Some(sliding);
        }
    }

    /// The sprites to draw seen from `camera`: every prop not taken and every enemy (in the
    /// rotation that faces `camera` and its current frame). Things whose art the pack lacks
    /// are left out.
    pub fn sprites(&self, camera: &Camera) -> impl Iterator<Item = SpriteView> {
        let props = self
            .props()
            .iter()
            .filter(|prop| !prop.taken)
            .filter_map(|prop| {
                let index = self.art.sprite(prop.kind.sprite(), 0)?;
                Some(SpriteView {
                    x: prop.x,
                    y: prop.y,
                    index,
                })
            });
        let (viewer_x, viewer_y) = (camera.x, camera.y);
        let enemies = self.enemies().iter().filter_map(move |enemy| {
            let frame = enemy.sprite_frame(viewer_x, viewer_y);
            let index = self.art.sprite(enemy.kind.sprite(), frame)?;
            Some(SpriteView {
                x: enemy.x,
                y: enemy.y,
                index,
            })
        });
        props.chain(enemies)
    }
}

/// The world as a ray meets it: its doors, its sliding push-wall and the doors' jambs.
impl Obstacles for World {
    #[inline]
    fn door(&self, x: i32, y: i32) -> Option<DoorSlab> {
        self.door_slab(self.door_index(x, y)?)
    }

    #[inline]
    fn door_at_index(&self, index: usize) -> Option<DoorSlab> {
        match self.marks[index % (MAX_SIDE * MAX_SIDE)] & DOOR_BITS {
            0 => None,
            door => self.door_slab(usize::from(door) - 1),
        }
    }

    #[inline]
    fn has_door_at_index(&self, index: usize) -> bool {
        self.marks[index % (MAX_SIDE * MAX_SIDE)] & DOOR_BITS != 0
    }

    fn stops(&self) -> &CellStops {
        &self.marks
    }

    fn sliding_block(&self) -> Option<SlidingBlock> {
        let sliding = self.sliding?;
        let (x, y) = sliding.corner(sliding.travelled);
        Some(SlidingBlock {
            x,
            y,
            cell: sliding.cell,
        })
    }

    fn jamb(&self) -> Option<u8> {
        self.art.jamb
    }
}

/// A map and its world together, as the player's movement sees them.
pub struct Surroundings<'a> {
    /// The walls.
    pub map: &'a Map,
    /// Doors, the push-wall and scenery.
    pub world: &'a World,
}

impl Solid for Surroundings<'_> {
    fn is_solid(&self, x: i32, y: i32) -> bool {
        self.world.blocks(self.map, x, y)
    }
}
