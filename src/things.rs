//! The game's vocabulary: what a level's things are (doors, push-walls, scenery, pickups,
//! enemies), the keys, the compass facings, and the sprite kinds that draw them.
//!
//! These are the words the level tools, the pack, the world and the renderer share. Each
//! thing is stored as an 8-byte record ([`Thing::encode`], [`Thing::decode`]); the pack
//! holds the records of each level and hands them here to be read (its module doc shows the
//! record's layout).

use crate::trig::QUARTER_TURN;

/// Bytes of one thing record.
pub const THING_LEN: usize = 8;

/// The four compass facings, in quarter turns clockwise from east (y grows south).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Facing {
    /// Towards +x.
    East,
    /// Towards +y.
    South,
    /// Towards -x.
    West,
    /// Towards -y.
    North,
}

impl Facing {
    /// The facing from its code: quarter turns clockwise from east.
    pub const fn from_code(code: u8) -> Option<Self> {
        match code {
            0 => Some(Self::East),
            1 => Some(Self::South),
            2 => Some(Self::West),
            3 => Some(Self::North),
            _ => None,
        }
    }

    /// Quarter turns clockwise from east.
    pub const fn code(self) -> u8 {
        self as u8
    }

    /// The facing as an angle in fine steps (0 east, 1024 south).
    pub const fn angle(self) -> u16 {
        self as u16 * QUARTER_TURN
    }
}

/// Which way a door's slab runs across its cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DoorOrientation {
    /// The slab runs west-east: walls east and west of it, passage north-south.
    WestEast,
    /// The slab runs north-south: walls north and south of it, passage west-east.
    NorthSouth,
}

/// The keys that open locked doors.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    /// The gold key.
    Gold,
    /// The silver key.
    Silver,
}

/// Scenery that stands in a cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ObjectKind {
    /// A stone pillar.
    Pillar,
    /// A ceiling lamp.
    Lamp,
    /// A potted plant.
    Plant,
    /// A barrel.
    Barrel,
    /// A table.
    Table,
}

/// Things the player picks up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PickupKind {
    /// Treasure (a cross or a cup).
    Treasure,
    /// A treasure chest.
    Chest,
    /// A first-aid kit.
    Health,
    /// The gold key.
    KeyGold,
    /// The silver key.
    KeySilver,
    /// An ammunition clip: 8 rounds (4 when a guard dropped it).
    Clip,
    /// The machine gun, with 6 rounds.
    MachineGun,
    /// The chain gun, with 6 rounds.
    ChainGun,
    /// A meal: 10 health.
    Food,
}

/// Enemies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EnemyKind {
    /// The guard: a pistol, 25 hit points.
    Guard,
    /// The elite guard: a machine gun fired in bursts, 100 hit points, faster on its feet.
    Elite,
}

/// How hard a game is: which enemies a level holds and how much their shots hurt.
/// Ordered from the easiest, so `a <= b` reads "a is no harder than b".
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Difficulty {
    /// Enemies' shots do a quarter of their damage.
    Easy,
    /// The level as its easiest enemies and full damage.
    Medium,
    /// More enemies.
    Hard,
    /// Every enemy the level marks.
    Hardest,
}

impl Difficulty {
    /// Every difficulty, easiest first.
    pub const ALL: [Self; 4] = [Self::Easy, Self::Medium, Self::Hard, Self::Hardest];

    /// The difficulty from its code, 0 (easy) to 3 (hardest).
    pub const fn from_code(code: u8) -> Option<Self> {
        match code {
            0 => Some(Self::Easy),
            1 => Some(Self::Medium),
            2 => Some(Self::Hard),
            3 => Some(Self::Hardest),
            _ => None,
        }
    }
}

/// What a thing is, with what each kind needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ThingKind {
    /// A sliding door, optionally locked.
    Door {
        /// Which way the slab runs.
        orientation: DoorOrientation,
        /// The key that opens it, if any.
        lock: Option<Key>,
    },
    /// A wall that slides away when pushed; its cell holds the wall it looks like.
    PushWall,
    /// Scenery.
    Object(ObjectKind),
    /// Something to pick up.
    Pickup(PickupKind),
    /// An enemy.
    Enemy {
        /// Which enemy.
        kind: EnemyKind,
        /// Where it looks at the start.
        facing: Facing,
        /// Whether it walks a patrol (starting in its facing) rather than standing.
        patrol: bool,
        /// The easiest difficulty it appears at: a game played easier leaves it out.
        from_difficulty: Difficulty,
    },
}

/// One thing of a level: a kind in a cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Thing {
    /// Cell column.
    pub x: u8,
    /// Cell row.
    pub y: u8,
    /// What it is.
    pub kind: ThingKind,
}

const fn object_from_code(code: u8) -> Option<ObjectKind> {
    match code {
        0 => Some(ObjectKind::Pillar),
        1 => Some(ObjectKind::Lamp),
        2 => Some(ObjectKind::Plant),
        3 => Some(ObjectKind::Barrel),
        4 => Some(ObjectKind::Table),
        _ => None,
    }
}

const fn pickup_from_code(code: u8) -> Option<PickupKind> {
    match code {
        0 => Some(PickupKind::Treasure),
        1 => Some(PickupKind::Chest),
        2 => Some(PickupKind::Health),
        3 => Some(PickupKind::KeyGold),
        4 => Some(PickupKind::KeySilver),
        5 => Some(PickupKind::Clip),
        6 => Some(PickupKind::MachineGun),
        7 => Some(PickupKind::ChainGun),
        8 => Some(PickupKind::Food),
        _ => None,
    }
}

impl Thing {
    /// The thing's 8-byte record (layout in the module documentation).
    pub const fn encode(&self) -> [u8; THING_LEN] {
        let (category, a, b, c, d) = match self.kind {
            ThingKind::Door { orientation, lock } => {
                let lock = match lock {
                    None => 0,
                    Some(Key::Gold) => 1,
                    Some(Key::Silver) => 2,
                };
                (0, orientation as u8, lock, 0, 0)
            }
            ThingKind::PushWall => (1, 0, 0, 0, 0),
            ThingKind::Object(kind) => (2, kind as u8, 0, 0, 0),
            ThingKind::Pickup(kind) => (3, kind as u8, 0, 0, 0),
            ThingKind::Enemy {
                kind,
                facing,
                patrol,
                from_difficulty,
            } => (
                4,
                kind as u8,
                facing.code(),
                patrol as u8,
                from_difficulty as u8,
            ),
        };
        [category, self.x, self.y, a, b, c, d, 0]
    }

    /// Reads a record written by [`Thing::encode`]; `None` for any unknown code or a
    /// reserved byte that is not zero.
    pub const fn decode(record: &[u8; THING_LEN]) -> Option<Self> {
        let [category, x, y, a, b, c, d, reserved] = *record;
        if reserved != 0 || (d != 0 && category != 4) {
            return None;
        }
        let kind = match (category, a, b, c) {
            (0, _, _, 0) => {
                let orientation = match a {
                    0 => DoorOrientation::WestEast,
                    1 => DoorOrientation::NorthSouth,
                    _ => return None,
                };
                let lock = match b {
                    0 => None,
                    1 => Some(Key::Gold),
                    2 => Some(Key::Silver),
                    _ => return None,
                };
                ThingKind::Door { orientation, lock }
            }
            (1, 0, 0, 0) => ThingKind::PushWall,
            (2, _, 0, 0) => match object_from_code(a) {
                Some(kind) => ThingKind::Object(kind),
                None => return None,
            },
            (3, _, 0, 0) => match pickup_from_code(a) {
                Some(kind) => ThingKind::Pickup(kind),
                None => return None,
            },
            (4, 0 | 1, _, 0 | 1) => match (Facing::from_code(b), Difficulty::from_code(d)) {
                (Some(facing), Some(from_difficulty)) => ThingKind::Enemy {
                    kind: if a == 0 {
                        EnemyKind::Guard
                    } else {
                        EnemyKind::Elite
                    },
                    facing,
                    patrol: c == 1,
                    from_difficulty,
                },
                _ => return None,
            },
            _ => return None,
        };
        Some(Self { x, y, kind })
    }

    /// The sprite kind that draws this thing; `None` for doors and push-walls, which are
    /// drawn from wall textures.
    pub const fn sprite(&self) -> Option<SpriteKind> {
        match self.kind {
            ThingKind::Door { .. } | ThingKind::PushWall => None,
            ThingKind::Object(kind) => Some(kind.sprite()),
            ThingKind::Pickup(kind) => Some(kind.sprite()),
            ThingKind::Enemy { kind, .. } => Some(kind.sprite()),
        }
    }
}

impl ObjectKind {
    /// The sprite kind that draws it.
    pub const fn sprite(self) -> SpriteKind {
        match self {
            Self::Pillar => SpriteKind::Pillar,
            Self::Lamp => SpriteKind::Lamp,
            Self::Plant => SpriteKind::Plant,
            Self::Barrel => SpriteKind::Barrel,
            Self::Table => SpriteKind::Table,
        }
    }
}

impl PickupKind {
    /// The sprite kind that draws it.
    pub const fn sprite(self) -> SpriteKind {
        match self {
            Self::Treasure => SpriteKind::Treasure,
            Self::Chest => SpriteKind::Chest,
            Self::Health => SpriteKind::Health,
            Self::KeyGold => SpriteKind::KeyGold,
            Self::KeySilver => SpriteKind::KeySilver,
            Self::Clip => SpriteKind::Clip,
            Self::MachineGun => SpriteKind::MachineGun,
            Self::ChainGun => SpriteKind::ChainGun,
            Self::Food => SpriteKind::Food,
        }
    }
}

impl EnemyKind {
    /// The sprite kind that draws it.
    pub const fn sprite(self) -> SpriteKind {
        match self {
            Self::Guard => SpriteKind::Guard,
            Self::Elite => SpriteKind::Elite,
        }
    }
}

/// Rotations of an enemy's walking figure (Guard and Elite): 45-degree steps, 0 facing the
/// viewer (the convention is in `tools/assets/sprites/README.md`).
pub const GUARD_ROTATIONS: u16 = 8;
/// Frames of each rotation: 0 standing, 1 to 4 the walking cycle.
pub const GUARD_WALK_FRAMES: u16 = 5;
/// Guard and Elite: aiming at the viewer. This and every later frame faces the viewer, with
/// no rotations.
pub const GUARD_AIM_FRAME: u16 = GUARD_ROTATIONS * GUARD_WALK_FRAMES;
/// Guard and Elite: firing, with the muzzle flash.
pub const GUARD_FIRE_FRAME: u16 = GUARD_AIM_FRAME + 1;
/// Guard and Elite: the first pain frame (hit, flinching to one side).
pub const GUARD_PAIN_A_FRAME: u16 = GUARD_AIM_FRAME + 2;
/// Guard and Elite: the second pain frame (flinching to the other side).
pub const GUARD_PAIN_B_FRAME: u16 = GUARD_AIM_FRAME + 3;
/// Guard and Elite: the first of the dying frames, played in order.
pub const GUARD_DYING_FRAME: u16 = GUARD_AIM_FRAME + 4;
/// How many dying frames there are.
pub const GUARD_DYING_FRAMES: u16 = 3;
/// Guard and Elite: the corpse, lying on the floor; it stays.
pub const GUARD_DEAD_FRAME: u16 = GUARD_DYING_FRAME + GUARD_DYING_FRAMES;
/// Frames of each enemy kind.
pub const GUARD_FRAMES: u16 = GUARD_DEAD_FRAME + 1;

/// The frame of an enemy's walking figure in rotation `rotation` (0..8), walking frame `walk`
/// (0 standing, 1..=4 walking).
pub const fn guard_walk_frame(rotation: u16, walk: u16) -> u16 {
    rotation * GUARD_WALK_FRAMES + walk
}

/// How many weapons the player has, in [`SpriteKind::Weapon`] order: knife 0, pistol 1,
/// machine gun 2, chain gun 3.
pub const WEAPON_COUNT: u16 = 4;
/// Frames of each weapon: 0 ready, 1 to 4 the attack.
pub const WEAPON_FRAMES: u16 = 5;
/// The frame of an attack at which the shot goes off (the muzzle flash, or the knife's stab).
pub const WEAPON_SHOT_FRAME: u16 = 2;

/// The [`SpriteKind::Weapon`] frame of weapon `weapon` (0 knife .. 3 chain gun) at frame
/// `frame` (0 ready, 1..=4 the attack): the frames are weapon-major.
pub const fn weapon_frame(weapon: u16, frame: u16) -> u16 {
    weapon * WEAPON_FRAMES + frame
}

/// The named groups of sprites in the `SPRT` section, in table order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpriteKind {
    /// `pillar.png`.
    Pillar,
    /// `lamp.png`.
    Lamp,
    /// `plant.png`.
    Plant,
    /// `barrel.png`.
    Barrel,
    /// `table.png`.
    Table,
    /// `treasure.png`.
    Treasure,
    /// `chest.png`.
    Chest,
    /// `health.png`.
    Health,
    /// `key_gold.png`.
    KeyGold,
    /// `key_silver.png`.
    KeySilver,
    /// The guard, [`GUARD_FRAMES`] frames: `guard_r{R}_f{F}.png` (R in 0..8, F in 0..5,
    /// rotation-major, see [`guard_walk_frame`]), then `guard_aim.png`, `guard_fire.png`,
    /// `guard_pain_a.png`, `guard_pain_b.png`, `guard_die_1.png`..`guard_die_3.png` and
    /// `guard_dead.png` (from [`GUARD_AIM_FRAME`] on).
    Guard,
    /// The elite guard: the guard's figure in another uniform, the same frames as
    /// [`SpriteKind::Guard`] in files named `elite_...`.
    Elite,
    /// `clip.png`: an ammunition clip (pickup).
    Clip,
    /// `machine_gun.png`: the machine gun (pickup).
    MachineGun,
    /// `chain_gun.png`: the chain gun (pickup).
    ChainGun,
    /// `food.png`: a plate of food (pickup).
    Food,
    /// The player's weapons drawn over the view, [`WEAPON_COUNT`] x [`WEAPON_FRAMES`]
    /// frames, weapon-major (see [`weapon_frame`]): `weapon_knife_f{F}.png`,
    /// `weapon_pistol_f{F}.png`, `weapon_machine_gun_f{F}.png`, `weapon_chain_gun_f{F}.png`.
    Weapon,
}

impl SpriteKind {
    /// How many kinds there are.
    pub const COUNT: usize = 17;

    /// Every kind, in table order.
    pub const ALL: [Self; Self::COUNT] = [
        Self::Pillar,
        Self::Lamp,
        Self::Plant,
        Self::Barrel,
        Self::Table,
        Self::Treasure,
        Self::Chest,
        Self::Health,
        Self::KeyGold,
        Self::KeySilver,
        Self::Guard,
        Self::Elite,
        Self::Clip,
        Self::MachineGun,
        Self::ChainGun,
        Self::Food,
        Self::Weapon,
    ];

    /// The kind's name, which is also the stem of its art's file names.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Pillar => "pillar",
            Self::Lamp => "lamp",
            Self::Plant => "plant",
            Self::Barrel => "barrel",
            Self::Table => "table",
            Self::Treasure => "treasure",
            Self::Chest => "chest",
            Self::Health => "health",
            Self::KeyGold => "key_gold",
            Self::KeySilver => "key_silver",
            Self::Guard => "guard",
            Self::Elite => "elite",
            Self::Clip => "clip",
            Self::MachineGun => "machine_gun",
            Self::ChainGun => "chain_gun",
            Self::Food => "food",
            Self::Weapon => "weapon",
        }
    }

    /// How many frames the kind's art has (the layouts are in the variants' documentation).
    pub const fn frames(self) -> u16 {
        match self {
            Self::Guard | Self::Elite => GUARD_FRAMES,
            Self::Weapon => WEAPON_COUNT * WEAPON_FRAMES,
            _ => 1,
        }
    }
}
