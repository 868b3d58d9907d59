//! Named test scenes: a map and a camera each, rendered and hashed on the host and in DOS.
//!
//! The host's golden-frame tests and the DOS program's `/selftest` render the same scenes
//! with the same code and textures, so their frame hashes must agree; a difference points
//! at the platform (the DOS screen's fast paths, far memory) rather than at the renderer.
//!
//! Small maps are written inline below as rows of text (`.` empty, `1`..`9` a wall). The
//! bench scenes use the benchmark map, which the game carries in its pack, so the caller
//! passes it in. Maps are written into a caller's buffer because the DOS stack is small and
//! a [`Map`] is over 4 KiB.

use crate::camera::Camera;
use crate::fixed::Fixed;
use crate::map::{MAX_SIDE, Map, Start};
use crate::render;
use crate::screen::{HEIGHT, Screen};
use crate::texture::TextureSource;
use crate::trig;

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

/// A named map and camera.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scene {
    /// A short name, as printed by the self-test and used for golden PNG files.
    pub name: &'static str,
    /// The map.
    pub layout: Layout,
    /// The camera.
    pub camera: Camera,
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

/// A 12x12 room; the camera stands on the grid line y = 6, 2.5 tiles from the east wall.
const FLAT_WALL: &[&[u8]] = &[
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

/// The scenes, in the order the self-test reports them.
pub const SCENES: &[Scene] = &[
    Scene {
        name: "flat_wall",
        layout: Layout::Inline(FLAT_WALL),
        camera: camera_x10000(8_5000, 6_0000, 0),
    },
    Scene {
        name: "room_mirror",
        layout: Layout::Inline(ROOM_MIRROR),
        camera: camera_x10000(4_2500, 8_3000, 290_0000),
    },
    Scene {
        name: "corner_seam",
        layout: Layout::Inline(CORNER_SEAM),
        camera: camera_x10000(1_5000, 4_5000, 315_0000),
    },
    // bench.path frame 0: the start of the turn in the open.
    Scene {
        name: "bench_open",
        layout: Layout::Bench { frame: 0 },
        camera: camera_x10000(12_5000, 10_5000, 0),
    },
    // bench.path frame 80: down the long corridor.
    Scene {
        name: "bench_corridor",
        layout: Layout::Bench { frame: 80 },
        camera: camera_x10000(6_5794, 2_5000, 0),
    },
    // bench.path frame 140: nose to a wall, swinging.
    Scene {
        name: "bench_nose",
        layout: Layout::Bench { frame: 140 },
        camera: camera_x10000(8_1000, 4_3000, 311_5746),
    },
    // bench.path frame 220: between the rows of pillars.
    Scene {
        name: "bench_pillars",
        layout: Layout::Bench { frame: 220 },
        camera: camera_x10000(10_9444, 10_4444, 24_0000),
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

/// The colour [`render_scene`] fills the status bar rows with, so a scene's frame does not
/// depend on what the screen held before.
pub const STATUS_BAR_COLOUR: u8 = 0;

/// Sets up `scene` in `map_buf` and draws it into `screen` with `textures`: the 3D view, and
/// the status bar rows below it filled with [`STATUS_BAR_COLOUR`], so every pixel of the
/// frame is set and its hash is the same wherever it is drawn.
pub fn render_scene<S: Screen + ?Sized, T: TextureSource + ?Sized>(
    scene: &Scene,
    bench: &Map,
    map_buf: &mut Map,
    screen: &mut S,
    textures: &T,
) {
    let camera = scene.setup(bench, map_buf);
    render::draw_frame(screen, map_buf, &camera, textures);
    screen.fill_rows(render::VIEW_HEIGHT, HEIGHT as u16, STATUS_BAR_COLOUR);
}
