//! Named test scenes: a map and a camera each, rendered and hashed on the host and in DOS.
//!
//! The host's golden-frame tests and the DOS program's `/selftest` render the same scenes
//! with the same code and textures, so their frame hashes must agree; a difference points
//! at the platform (the DOS screen's fast paths, far memory) rather than at the renderer.
//!
//! Small maps are written inline below as rows of text (`.` empty, `1`..`9` a wall, `-` and
//! `|` a door whose slab runs west-east or north-south). The bench scenes use the benchmark
//! map, which the game carries in its pack, so the caller passes it in. Maps and worlds are
//! written into a caller's buffers because the DOS stack is small and a [`Map`] is over
//! 4 KiB.
//!
//! Besides walls a scene may have [`Extras`]: how far its doors are open, a push-wall caught
//! mid-slide, and figures (objects, pickups, guards) at exact positions. They are set up in
//! a [`World`] and drawn by [`render::draw_world`], the play loop's own renderer.

use crate::camera::Camera;
use crate::fixed::Fixed;
use crate::game::Player;
use crate::hud::HudArt;
use crate::map::{MAX_SIDE, Map, Start};
use crate::pack::{Pack, PackError, TAG_SCENE_HASHES};
use crate::render;
use crate::screen::{HEIGHT, Screen};
use crate::session::TallyScreen;
use crate::texture::{SpriteSource, TextureSource};
use crate::things::{DoorOrientation, EnemyKind, ObjectKind, PickupKind, SpriteKind, weapon_frame};
use crate::trig;
use crate::view::VIEW_HEIGHT;
use crate::world::enemies::State;
use crate::world::{Art, Enemy, PropKind, Tally, World};

/// Where a scene's map comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// The benchmark map (`bench.map`), passed in by the caller; the camera is the one of
    /// this frame of `bench.path`.
    Bench {
        /// The frame of `bench.path` (0-based, comment lines not counted).
        frame: u16,
    },
    /// A small map written here, one text row per map row: `.` empty, a digit a wall.
    Inline(&'static [&'static [u8]]),
}

/// What a figure of a scene is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Look {
    /// An object or a pickup.
    Prop(PropKind),
    /// A standing guard with this heading (fine angle steps).
    Guard(u16),
    /// An enemy of this kind facing west (towards the scenes' cameras) in this state.
    Fighter(EnemyKind, State),
}

/// A figure standing at an exact position in a scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Figure {
    /// East position of its centre, in tiles.
    pub x: Fixed,
    /// South position of its centre, in tiles.
    pub y: Fixed,
    /// What it is.
    pub look: Look,
}

/// A push-wall set sliding before a scene is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Push {
    /// The wall cell's column.
    pub x: u8,
    /// The wall cell's row.
    pub y: u8,
    /// The unit step it slides along.
    pub step: (i8, i8),
    /// Tics it has slid.
    pub tics: u16,
}

/// What a scene has besides its walls.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Extras {
    /// How far every door of the inline map is open, `0..=1`.
    pub doors_open: Fixed,
    /// A push-wall caught mid-slide.
    pub push: Option<Push>,
    /// The figures.
    pub figures: &'static [Figure],
    /// The player's weapon drawn over the view: its frame of the weapons' art
    /// ([`crate::things::weapon_frame`]).
    pub weapon: Option<u16>,
    /// The screen after a level, drawn over the view in the HUD's font.
    pub tally: Option<TallyScreen>,
}

/// Walls only.
pub const NO_EXTRAS: Extras = Extras {
    doors_open: Fixed::ZERO,
    push: None,
    figures: &[],
    weapon: None,
    tally: None,
};

/// A named map and camera.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scene {
    /// A short name, as printed by the self-test and used for golden PNG files.
    pub name: &'static str,
    /// The map.
    pub layout: Layout,
    /// The camera.
    pub camera: Camera,
    /// Doors, a push-wall and figures.
    pub extras: Extras,
}

/// A camera at (x, y) tiles given with four decimals, facing `degrees` (four decimals):
/// the bench path's notation, so its lines can be copied here as they are. Coordinates are
/// rounded to the nearest 1/65536 (halves away from zero), as the pack's bench path is.
pub const fn camera_x10000(x: i32, y: i32, degrees: i64) -> Camera {
    Camera::new(
        tiles_x10000(x),
        tiles_x10000(y),
        trig::angle_from_degrees_x10000(degrees),
    )
}

/// `value / 10000` tiles, rounded to the nearest 1/65536, halves away from zero.
const fn tiles_x10000(value: i32) -> Fixed {
    let scaled = (value.unsigned_abs() as i64 * 65536 * 2 + 10_000) / 20_000;
    Fixed(if value < 0 { -scaled } else { scaled } as i32)
}

/// A 12x12 room: a ring of wall 1 around open floor. The `flat_wall` scene's camera stands
/// in it on the grid line y = 6, 2.5 tiles from the east wall; the host tests build their
/// plain room from it too.
pub const ROOM: &[&[u8]] = &[
    b"111111111111",
    b"1..........1",
    b"1..........1",
    b"1..........1",
    b"1..........1",
    b"1..........1",
    b"1..........1",
    b"1..........1",
    b"1..........1",
    b"1..........1",
    b"1..........1",
    b"111111111111",
];

/// A room that is its own mirror image about x = 6.
const ROOM_MIRROR: &[&[u8]] = &[
    b"111111111111",
    b"1..........1",
    b"1.2......2.1",
    b"1..........1",
    b"1...3..3...1",
    b"1..........1",
    b"1.4......4.1",
    b"1..........1",
    b"1..........1",
    b"111111111111",
];

/// A long north wall of three alternating textures, to be seen at a slant.
const CORNER_SEAM: &[&[u8]] = &[
    b"1231231231231231",
    b"1..............1",
    b"1..............1",
    b"1..............1",
    b"1..............1",
    b"1111111111111111",
];

/// A room with one wall pillar (at cell 4, 2) to hide things behind.
const SPRITE_ROOM: &[&[u8]] = &[
    b"1111111111",
    b"1........1",
    b"1...2....1",
    b"1........1",
    b"1........1",
    b"1111111111",
];

/// Two rooms joined by a door (at cell 5, 4), a wall block (texture 4) behind it.
const DOOR_ROOM: &[&[u8]] = &[
    b"111111111111",
    b"1..........1",
    b"1....4.....1",
    b"1..........1",
    b"11111-111111",
    b"1..........1",
    b"1..........1",
    b"1..........1",
    b"111111111111",
];

/// A room whose north wall has a push-wall (texture 3, at cell 4, 3) in front of a dead-end
/// corridor two tiles deep.
const PUSH_ROOM: &[&[u8]] = &[
    b"1111111111",
    b"1111.11111",
    b"1111.11111",
    b"1111311111",
    b"1........1",
    b"1........1",
    b"1........1",
    b"1111111111",
];

/// A figure at (x, y) given in tenths of a tile.
const fn figure(x_tenths: i32, y_tenths: i32, look: Look) -> Figure {
    Figure {
        x: Fixed::from_ratio(x_tenths, 10),
        y: Fixed::from_ratio(y_tenths, 10),
        look,
    }
}

/// A guard two tiles east of the camera of the guard scenes, turned so that the camera
/// sees its rotation `rotation`: it faces `rotation` eighths of a turn clockwise from the
/// direction to the camera (west).
const fn guard_seen_from(rotation: u16) -> [Figure; 1] {
    [figure(
        85,
        65,
        Look::Guard((trig::HALF_TURN + rotation * (trig::ANGLES / 8)) % trig::ANGLES),
    )]
}

/// A guard scene: the `ROOM`, looking east at a guard in rotation `rotation`.
const fn guard_scene(name: &'static str, figures: &'static [Figure]) -> Scene {
    Scene {
        name,
        layout: Layout::Inline(ROOM),
        camera: camera_x10000(6_5000, 6_5000, 0),
        extras: Extras {
            figures,
            ..NO_EXTRAS
        },
    }
}

/// A door scene: DOOR_ROOM, looking north at the door open `open`.
const fn door_scene(name: &'static str, open: Fixed) -> Scene {
    Scene {
        name,
        layout: Layout::Inline(DOOR_ROOM),
        camera: camera_x10000(5_3000, 6_9000, 274_0000),
        extras: Extras {
            doors_open: open,
            ..NO_EXTRAS
        },
    }
}

const PILLAR: Look = Look::Prop(PropKind::Object(ObjectKind::Pillar));
const GUARD_R0: [Figure; 1] = guard_seen_from(0);
const GUARD_R1: [Figure; 1] = guard_seen_from(1);
const GUARD_R2: [Figure; 1] = guard_seen_from(2);
const GUARD_R3: [Figure; 1] = guard_seen_from(3);
const GUARD_R4: [Figure; 1] = guard_seen_from(4);
const GUARD_R5: [Figure; 1] = guard_seen_from(5);
const GUARD_R6: [Figure; 1] = guard_seen_from(6);
const GUARD_R7: [Figure; 1] = guard_seen_from(7);

/// The scenes, in the order the self-test reports them.
pub const SCENES: &[Scene] = &[
    Scene {
        name: "flat_wall",
        layout: Layout::Inline(ROOM),
        camera: camera_x10000(8_5000, 6_0000, 0),
        extras: NO_EXTRAS,
    },
    Scene {
        name: "room_mirror",
        layout: Layout::Inline(ROOM_MIRROR),
        camera: camera_x10000(4_2500, 8_3000, 290_0000),
        extras: NO_EXTRAS,
    },
    Scene {
        name: "corner_seam",
        layout: Layout::Inline(CORNER_SEAM),
        camera: camera_x10000(1_5000, 4_5000, 315_0000),
        extras: NO_EXTRAS,
    },
    // bench.path frame 0: the start of the turn in the open.
    Scene {
        name: "bench_open",
        layout: Layout::Bench { frame: 0 },
        camera: camera_x10000(12_5000, 10_5000, 0),
        extras: NO_EXTRAS,
    },
    // bench.path frame 80: down the long corridor.
    Scene {
        name: "bench_corridor",
        layout: Layout::Bench { frame: 80 },
        camera: camera_x10000(6_5794, 2_5000, 0),
        extras: NO_EXTRAS,
    },
    // bench.path frame 140: nose to a wall, swinging.
    Scene {
        name: "bench_nose",
        layout: Layout::Bench { frame: 140 },
        camera: camera_x10000(8_1000, 4_3000, 311_5746),
        extras: NO_EXTRAS,
    },
    // bench.path frame 220: between the rows of pillars.
    Scene {
        name: "bench_pillars",
        layout: Layout::Bench { frame: 220 },
        camera: camera_x10000(10_9444, 10_4444, 24_0000),
        extras: NO_EXTRAS,
    },
    // A plant behind the edge of a wall pillar: hidden up to that edge, column by column.
    Scene {
        name: "sprite_behind_wall",
        layout: Layout::Inline(SPRITE_ROOM),
        camera: camera_x10000(1_5000, 2_5000, 0),
        extras: Extras {
            figures: &[figure(
                65,
                35,
                Look::Prop(PropKind::Object(ObjectKind::Plant)),
            )],
            ..NO_EXTRAS
        },
    },
    // A lamp overhead, a barrel and, behind it, a treasure, all in front of a wall.
    Scene {
        name: "sprite_before_wall",
        layout: Layout::Inline(ROOM),
        camera: camera_x10000(6_5000, 6_5000, 0),
        extras: Extras {
            figures: &[
                figure(100, 62, Look::Prop(PropKind::Pickup(PickupKind::Treasure))),
                figure(90, 65, Look::Prop(PropKind::Object(ObjectKind::Barrel))),
                figure(80, 65, Look::Prop(PropKind::Object(ObjectKind::Lamp))),
            ],
            ..NO_EXTRAS
        },
    },
    // A pillar cut by the left edge of the screen and a table cut by the right edge.
    Scene {
        name: "sprite_screen_edge",
        layout: Layout::Inline(ROOM),
        camera: camera_x10000(6_5000, 6_5000, 0),
        extras: Extras {
            figures: &[
                figure(85, 54, PILLAR),
                figure(85, 77, Look::Prop(PropKind::Object(ObjectKind::Table))),
            ],
            ..NO_EXTRAS
        },
    },
    door_scene("door_closed", Fixed::ZERO),
    door_scene("door_half", Fixed::HALF),
    door_scene("door_open", Fixed::ONE),
    // The push-wall 40 tics (1.25 tiles) into its slide up the corridor.
    Scene {
        name: "pushwall_slide",
        layout: Layout::Inline(PUSH_ROOM),
        camera: camera_x10000(4_3000, 6_3000, 275_0000),
        extras: Extras {
            push: Some(Push {
                x: 4,
                y: 3,
                step: (0, -1),
                tics: 40,
            }),
            ..NO_EXTRAS
        },
    },
    guard_scene("guard_r0", &GUARD_R0),
    guard_scene("guard_r1", &GUARD_R1),
    guard_scene("guard_r2", &GUARD_R2),
    guard_scene("guard_r3", &GUARD_R3),
    guard_scene("guard_r4", &GUARD_R4),
    guard_scene("guard_r5", &GUARD_R5),
    guard_scene("guard_r6", &GUARD_R6),
    guard_scene("guard_r7", &GUARD_R7),
    // The fight: a guard firing, one falling, one dead by its dropped clip, an elite.
    guard_scene(
        "guard_firing",
        &[figure(
            85,
            65,
            Look::Fighter(EnemyKind::Guard, State::Fire { shots: 0 }),
        )],
    ),
    guard_scene(
        "guard_dying",
        &[figure(
            85,
            65,
            Look::Fighter(EnemyKind::Guard, State::Dying(1)),
        )],
    ),
    guard_scene(
        "guard_dead",
        &[
            figure(85, 65, Look::Fighter(EnemyKind::Guard, State::Dead)),
            figure(75, 72, Look::Prop(PropKind::Pickup(PickupKind::Clip))),
        ],
    ),
    guard_scene(
        "elite_standing",
        &[figure(
            85,
            65,
            Look::Fighter(EnemyKind::Elite, State::Stand),
        )],
    ),
    // The pistol's shot at an aiming guard, over the view.
    Scene {
        name: "pistol_firing",
        layout: Layout::Inline(ROOM),
        camera: camera_x10000(6_5000, 6_5000, 0),
        extras: Extras {
            figures: &[figure(
                95,
                65,
                Look::Fighter(EnemyKind::Guard, State::Aim { shots: 1 }),
            )],
            weapon: Some(weapon_frame(1, 2)),
            ..NO_EXTRAS
        },
    },
    // The tally after a level, over the view it ended on.
    Scene {
        name: "tally",
        layout: Layout::Inline(ROOM),
        camera: camera_x10000(6_5000, 6_5000, 0),
        extras: Extras {
            tally: Some(TallyScreen {
                tally: Tally {
                    kills: 3,
                    kill_total: 4,
                    secrets: 1,
                    secret_total: 1,
                    treasures: 7,
                    treasure_total: 7,
                    par_seconds: 90,
                },
                bonus: 40_500,
                score: 42_300,
                seconds: 71,
                victory: false,
            }),
            ..NO_EXTRAS
        },
    },
];

/// The scene called `name`.
pub fn find(name: &str) -> Option<&'static Scene> {
    SCENES.iter().find(|scene| scene.name == name)
}

/// The value of one inline map character: a digit is a wall of that texture, else empty.
const fn cell_from_text(character: u8) -> u8 {
    match character {
        b'0'..=b'9' => character - b'0',
        _ => crate::map::EMPTY,
    }
}

impl Scene {
    /// Writes the scene's map into `map_out` and returns its camera.
    ///
    /// Bench scenes copy `bench`; inline scenes build their grid and borrow the bench map's
    /// floor and ceiling colours, so every scene is drawn in the game's colours.
    pub fn setup(&self, bench: &Map, map_out: &mut Map) -> Camera {
        let (width, height) = match self.layout {
            Layout::Bench { .. } => (bench.width(), bench.height()),
            Layout::Inline(rows) => (rows.first().map_or(0, |row| row.len()), rows.len()),
        };
        let width = width.clamp(1, MAX_SIDE);
        let height = height.clamp(1, MAX_SIDE);
        if map_out.reset(width, height).is_ok() {
            for y in 0..height {
                for x in 0..width {
                    let cell = match self.layout {
                        Layout::Bench { .. } => bench.row(y)[x],
                        Layout::Inline(rows) => rows[y].get(x).map_or(0, |&c| cell_from_text(c)),
                    };
                    map_out.set(x, y, cell);
                }
            }
        }
        map_out.floor = bench.floor;
        map_out.ceiling = bench.ceiling;
        map_out.start = Start {
            x: self.camera.x.floor().clamp(0, 255) as u8,
            y: self.camera.y.floor().clamp(0, 255) as u8,
            angle: self.camera.angle,
        };
        self.camera
    }
}

impl Scene {
    /// Fills `world` with the scene's doors (from the inline map's `-` and `|`, open
    /// [`Extras::doors_open`]), figures and sliding push-wall, for the map [`Scene::setup`]
    /// wrote into `map` (the push-wall's slide clears its cell there).
    pub fn setup_world(&self, map: &mut Map, world: &mut World) {
        world.clear();
        if let Layout::Inline(rows) = self.layout {
            for (y, row) in rows.iter().enumerate().take(MAX_SIDE) {
                for (x, &mark) in row.iter().enumerate().take(MAX_SIDE) {
                    let orientation = match mark {
                        b'-' => DoorOrientation::WestEast,
                        b'|' => DoorOrientation::NorthSouth,
                        _ => continue,
                    };
                    let open = self.extras.doors_open;
                    world.add_door(x as u8, y as u8, orientation, None, open);
                }
            }
        }
        for figure in self.extras.figures {
            match figure.look {
                Look::Prop(kind) => world.add_prop(figure.x, figure.y, kind),
                Look::Guard(facing) => world.add_enemy(Enemy::new(
                    EnemyKind::Guard,
                    figure.x,
                    figure.y,
                    facing,
                    false,
                )),
                Look::Fighter(kind, state) => world.add_enemy(Enemy {
                    state,
                    ..Enemy::new(kind, figure.x, figure.y, trig::HALF_TURN, false)
                }),
            };
        }
        if let Some(push) = self.extras.push {
            let (x, y) = (i32::from(push.x), i32::from(push.y));
            let step = (i32::from(push.step.0), i32::from(push.step.1));
            world.add_push_wall(push.x, push.y);
            world.push(map, x, y, step);
            let camera = Player {
                x: self.camera.x,
                y: self.camera.y,
                angle: self.camera.angle,
            };
            for _ in 0..push.tics {
                world.move_push_wall(map, &camera);
            }
        }
    }
}

/// The colour [`render_scene`] fills the status bar rows with, so a scene's frame does not
/// depend on what the screen held before.
pub const STATUS_BAR_COLOUR: u8 = 0;

/// Sets up `scene` in `map_buf` and a world drawn with `pack`'s [`Art`] and draws it into
/// `screen` with `textures` (the pack's, or a platform's faster way to them) and the HUD's
/// `art`: the 3D view, the weapon and the tally if the scene has them, and the status bar
/// rows below filled with [`STATUS_BAR_COLOUR`], so every pixel of the frame is set and its
/// hash is the same wherever it is drawn. A pack whose art cannot be read draws with
/// [`Art::NONE`].
pub fn render_scene<S, B, T>(
    scene: &Scene,
    bench: &Map,
    map_buf: &mut Map,
    screen: &mut S,
    pack: &Pack<B>,
    textures: &T,
    art: &HudArt,
) where
    S: Screen + ?Sized,
    B: crate::pack::ByteSource + ?Sized,
    T: TextureSource<Place = S::Place> + SpriteSource + ?Sized,
{
    let camera = scene.setup(bench, map_buf);
    let mut world = World::new(Art::from_pack(pack).unwrap_or(Art::NONE));
    scene.setup_world(map_buf, &mut world);
    render::draw_world(screen, map_buf, &world, &camera, textures);
    let weapon = scene.extras.weapon;
    if let Some(sprite) = weapon.and_then(|frame| world.art().sprite(SpriteKind::Weapon, frame)) {
        render::weapon::draw_weapon(screen, textures, sprite);
    }
    if let Some(tally) = scene.extras.tally {
        tally.draw(screen, art, false);
    }
    screen.fill_rows(VIEW_HEIGHT, HEIGHT as u16, STATUS_BAR_COLOUR);
}

/// The `SCNH` section is read here, by the module that owns the scenes; the pack only finds
/// the section.
impl<S: crate::pack::ByteSource + ?Sized> Pack<S> {
    /// The host's hash of scene `index` of [`SCENES`], from the `SCNH` section.
    pub fn scene_hash(&self, index: usize) -> Result<u32, PackError> {
        let section = self.fixed_section(TAG_SCENE_HASHES, (SCENES.len() * 4) as u32)?;
        let mut bytes = [0u8; 4];
        let at = section.offset + (index.min(SCENES.len() - 1) * 4) as u32;
        crate::pack::ByteSource::read(self.source(), at, &mut bytes);
        Ok(u32::from_le_bytes(bytes))
    }
}
