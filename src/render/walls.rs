//! The wall stage: one ray per screen column, one textured wall slice per ray.
//!
//! # Rays
//! Column `x` (0..320) looks along `dir + c * plane` with `c = (2x + 1 - 320) / 320`: the
//! centre of the pixel, from just above -1 at the left edge to just under +1 at the right.
//! Using pixel centres makes column `319 - x` the exact mirror of column `x`. The ray is
//! cast by a [`crate::raycast::RayCaster`] made once per frame, which returns the
//! perpendicular distance `d`.
//!
//! Most rays need no walk through the grid. Every 8th column's ray (a lookout) is cast 8
//! columns before it is drawn, so every other column lies between its left neighbour and the
//! next lookout. Where both of those saw the same face of the same cell through empty,
//! unmarked cells, so does the column's ray, and a [`FaceRun`] works out its hit straight
//! from the face: one division and two products, the very `t` and position the walk would
//! have found (`src/raycast.rs` says why; `tests/core_face_runs.rs` checks it on millions of
//! rays). On the bench path about 85 of a frame's 321 rays are walked.
//!
//! # Projection
//! A wall one tile high at distance `d` is [`PROJECTION`]` / d` pixels tall, centred on the
//! horizon (the eye is half a wall high). The constant comes from the horizontal scale and
//! the shape of mode 13h's pixels:
//! - across the screen, a tile at distance 1 spans `160 / 0.66 = 242.4` pixels (half the
//!   width over the camera plane's half length);
//! - on a 4:3 monitor, 320x200 pixels are 1.2 times taller than wide (`(3/200) / (4/320)`),
//!   so a tile looks square when it is `242.4 / 1.2 = 202.02` pixels high.
//!
//! Hence `PROJECTION = 160 / (0.66 * 1.2) = 202.02`: walls look square on a real monitor (and
//! in DOSBox with aspect correction), as they did in the games of the time.
//!
//! Very close walls would need huge heights: the distance is clamped to [`MIN_DISTANCE`]
//! (1/256 tile, far inside the player's collision radius), so the height with 8 fraction
//! bits stays under 2^32 and one 32-bit division gives it (a 64-bit one is a library call on
//! a 386).
//!
//! # Whole heights
//! The height is then rounded to an even number of pixels, `2 * half`, and the wall covers
//! the rows `HORIZON - half .. HORIZON + half`, clipped to the view. Everything about a
//! column's texture walk follows from `half` alone, as in Wolf3D, whose walls were drawn by one
//! "compiled scaler" per height: a wall that fits the view is `2 * half` rows of texels in a
//! fixed order, so a platform can prepare that order once per height instead of stepping
//! through the texture pixel by pixel (the DOS build does: see `src/dos/scalers.rs`). So
//! this stage hands the screen a column's `half` ([`Screen::wall_column`]), not its rows
//! and walk; [`span_of_half`] says what they are. The rounding moves an edge by at most one
//! row. A wall taller than the view, whose edges are off screen, keeps its height only to
//! about 3% (see `wall_half_height`), so that neighbouring columns of a close wall often walk
//! their texture exactly alike.
//!
//! # Doors and push-walls
//! The rays are cast among the frame's [`Obstacles`]: a door's slab, its jambs and a sliding
//! push-wall come back as ordinary hits with their own texture number and distance, so this
//! stage draws them like any wall and the depth buffer holds their distances too.
//!
//! # Texturing
//! Textures are 64x64, stored column by column. The column comes from where the ray hit the
//! face ([`crate::raycast::Hit::texture_column`], mirrored so a picture reads the right way
//! from every side), from the texture's shaded version for east and west faces (the pack
//! holds both, so no texel is mapped here): a [`WallColumnId`]. If the texture source says
//! where it keeps that column and the screen can draw the wall from there
//! ([`Screen::wall_column_from`]; the DOS build can, for every wall that fits the view), the
//! column is drawn in place. Otherwise its 64 texels are copied to a buffer, and not at all
//! when the column before showed the same (the buffer still holds it).
//!
//! Down the screen the texture row `v` grows by `v_step = 64 / (2 * half)` texels a pixel,
//! in 16.16 ([`texture_step`](crate::view::texture_step)). `v` is anchored at the horizon,
//! where it is exactly 32 (the middle of the texture), and each row samples at its centre:
//! row `y` reads
//! `32 + (y + 1/2 - HORIZON) * v_step`. So a wall taller than the view is centred and its
//! texture stays put as the view clips it. No walk leaves the texture: `v_step * half` is at
//! most 32 texels, so a whole wall's first row reads at least `v_step / 2` (rounded down)
//! and its last row below 64.

use crate::camera::{Camera, Vector};
use crate::fixed::{FRACTION_BITS, Fixed};
use crate::map::Map;
use crate::raycast::{self, FaceRun, Hit, Obstacles, RayCaster, SeenFace, Sighting};
use crate::screen::{Screen, WIDTH};
use crate::texture::{TEXTURE_SIDE, TexelColumn, TextureSource, WallColumnId};
use crate::view::{HORIZON, WallSpan, span_of_half};

/// Each screen column's perpendicular wall distance, left to right; [`Fixed::MAX`] where a
/// column saw no wall: what this stage leaves for sprites to be clipped against.
pub type DepthBuffer = [Fixed; WIDTH];

/// Height in pixels of a wall at distance 1: `160 / (0.66 * 1.2)` (see the module docs).
pub const PROJECTION: Fixed = Fixed::from_ratio(160 * 1000, 66 * 12);

/// The nearest distance a wall is drawn at: 1/256 tile. Nearer walls are drawn as if there.
pub const MIN_DISTANCE: Fixed = Fixed(1 << (FRACTION_BITS - 8));

/// `PROJECTION` with 24 fraction bits: the numerator of the height's division, which still
/// fits a `u32` (202.02 x 2^24 < 2^32).
const PROJECTION_24: u32 = (PROJECTION.0 as u32) << 8;

/// Half the height, in whole pixels, of a wall at raw distance `distance` (`256..2^31`):
/// `PROJECTION / distance` over two, rounded to nearest; for a wall taller than the view,
/// then rounded down to [`CLIPPED_HEIGHT_STEPS`] steps an octave.
///
/// One 32-bit division gives the height with 8 fraction bits, rounded down, and that is
/// exact enough: the half changes only where the height crosses a whole (odd) number of
/// pixels, and rounding the height down to 1/256 pixel never carries it across one.
#[inline(always)]
const fn wall_half_height(distance: u32) -> u32 {
    let half = (PROJECTION_24 / distance + (1 << 8)) >> 9;
    if half <= HORIZON as u32 {
        return half;
    }
    // The power of two below `half`, at least 64 here, over 32: a power of two, at least 2.
    let step = (1 << (31 - half.leading_zeros())) / CLIPPED_HEIGHT_STEPS;
    half & !(step - 1)
}

/// How finely the height of a wall taller than the view is kept: to one part in this many
/// of the power of two below it (so within 1/32, about 3%). Its edges are off screen; only
/// its texture's scale shows the height, and 3% of it is not seen. Neighbouring columns of
/// a wall close by then often walk their texture alike, and a display can draw them
/// together (the DOS one does, up to four at once).
const CLIPPED_HEIGHT_STEPS: u32 = 32;

/// Half the height, in whole pixels, of a wall at perpendicular distance `distance` (0 if
/// it covers no row): the number [`Screen::wall_column`] is given. Distances below
/// [`MIN_DISTANCE`] count as `MIN_DISTANCE`. At most 25,859 (at the nearest distance).
#[inline(always)]
pub fn wall_half(distance: Fixed) -> u16 {
    wall_half_height(distance.max(MIN_DISTANCE).0 as u32) as u16
}

/// The screen span and texture walk of a wall at perpendicular distance `distance`,
/// clipped to the view. Distances below [`MIN_DISTANCE`] count as `MIN_DISTANCE`.
pub fn wall_span(distance: Fixed) -> WallSpan {
    span_of_half(wall_half(distance))
}

/// The direction of the ray for screen column `x`: `dir + plane * (2x + 1 - 320) / 320`.
pub fn column_ray(dir: Vector, plane: Vector, x: u16) -> Vector {
    let offset = 2 * i32::from(x) + 1 - WIDTH as i32;
    let width = WIDTH as i32;
    Vector {
        x: dir.x + Fixed(plane.x.0 * offset / width),
        y: dir.y + Fixed(plane.y.0 * offset / width),
    }
}

/// The texture column a hit shows: its cell's texture, shaded for east and west faces.
fn column_shown(hit: &Hit) -> WallColumnId {
    let shaded = hit.face.is_east_or_west();
    WallColumnId::new(u16::from(hit.cell) - 1, hit.texture_column(), shaded)
}

/// What the column buffer holds before its first fetch: no hit shows this column (a texture
/// index past every cell's).
const NOTHING_HELD: WallColumnId = WallColumnId::new(511, 63, true);

/// How far ahead the wall stage looks: it casts the ray of every `LOOKAHEAD`th column (a
/// lookout) this many columns before it draws it, so that each column before it lies
/// between that ray and its left neighbour's; where both saw the same face clearly, the
/// column needs no walk ([`FaceRun`]). On the bench path 8 walks the fewest rays for its cost
/// and measured fastest of 4, 8 and 16 (the figures are in docs/speed.md).
const LOOKAHEAD: i32 = 8;

/// Casts a ray for every screen column among `obstacles` and draws the wall or door it
/// meets; returns each column's perpendicular distance (or [`Fixed::MAX`] where nothing was
/// met).
///
/// The columns are drawn left to right. Columns `LOOKAHEAD - 1`, `2 * LOOKAHEAD - 1` and so
/// on are the lookouts: each one's ray is cast when the lookout before it is drawn (the
/// first before column 0; the last, column 319, casts one for column 327, which is not
/// drawn). Every other column is settled by the face its left neighbour and the next lookout
/// both saw, if they did, and cast otherwise.
#[optimize(speed)]
pub fn draw_walls<
    S: Screen + ?Sized,
    O: Obstacles + ?Sized,
    T: TextureSource<Place = S::Place> + ?Sized,
>(
    screen: &mut S,
    map: &Map,
    obstacles: &O,
    camera: &Camera,
    textures: &T,
) -> DepthBuffer {
    let dir = camera.dir();
    let plane = camera.plane();
    let mut texels: TexelColumn = [0; TEXTURE_SIDE];
    // The texture column the buffer holds (one compare, so that the next screen column
    // showing the same, common on near walls, needs no fetch).
    let mut held = NOTHING_HELD;
    let caster = RayCaster::new(map, obstacles, camera.position(), raycast::MAX_DISTANCE);
    let mut depth = [Fixed::MAX; WIDTH];
    // The next lookout's sighting, the face the column to the left saw clearly (or one no
    // sighting reports, so that one compare with the lookout's tells whether they agree),
    // and the face the columns are being settled by.
    let mut lookout = Sighting::NOTHING;
    let mut left = SeenFace::NEVER_SEEN;
    let mut run = FaceRun::NONE;
    // Column -1 stands for the lookout before the screen: it only casts the first one.
    for x in -1..WIDTH as i32 {
        let is_lookout = (x + 1) & (LOOKAHEAD - 1) == 0;
        // One cast a column, in one place: a lookout casts the next lookout's ray instead of
        // its own (and is never settled by a face).
        let (column, by_face) = if is_lookout {
            (x + LOOKAHEAD, false)
        } else {
            (x, left == lookout.face)
        };
        let ray = column_ray(dir, plane, column as u16);
        let settled = if by_face {
            if run.face() != left {
                run = caster.face_run(&lookout);
            }
            run.hit(ray)
        } else {
            None
        };
        // What the column shows, as its distance and texture column: two numbers, whichever
        // way it was found (the face the column saw stays `left` if settled by it).
        let (distance, wanted) = match settled {
            Some(hit) => (hit.distance, column_shown(&hit)),
            None => {
                let found = caster.sight(ray);
                let own = if is_lookout {
                    let own = core::mem::replace(&mut lookout, found);
                    if x < 0 {
                        continue;
                    }
                    own
                } else {
                    found
                };
                left = if own.face == SeenFace::NONE {
                    SeenFace::NEVER_SEEN
                } else {
                    own.face
                };
                let Some(hit) = own.hit else {
                    continue;
                };
                (hit.distance, column_shown(&hit))
            }
        };
        let distance = distance.max(MIN_DISTANCE);
        let half = wall_half(distance);
        // Drawn from where the source keeps the column if the screen can, else from a copy.
        let place = textures.wall_column_place(wanted);
        if half != 0 && !place.is_some_and(|place| screen.wall_column_from(x as u16, half, place)) {
            if held != wanted {
                held = wanted;
                let (index, column, shaded) = (wanted.index(), wanted.column(), wanted.shaded());
                textures.wall_column(index, column, shaded, &mut texels);
            }
            screen.wall_column(x as u16, half, &texels);
        }
        depth[x as usize] = distance;
    }
    depth
}
