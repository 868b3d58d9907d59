//! Casting one ray through the grid: a digital differential analyser (DDA).
//!
//! # The technique
//! A ray starts at the camera's position `p` and runs along a direction `r`; its points are
//! `p + t r` for `t >= 0`. A wall can only begin where the ray crosses a grid line, so
//! instead of marching in small steps (which can jump over the corner of a cell) the DDA
//! visits the grid lines the ray crosses, in the order it crosses them, and looks at the cell
//! behind each one.
//!
//! Crossing from one vertical grid line (x = whole number) to the next costs the same `t`
//! every time: `delta_x = 1 / |r.x|`; likewise `delta_y = 1 / |r.y|` for horizontal lines.
//! `side_x` and `side_y` hold the `t` of the next vertical and the next horizontal crossing.
//! Each step takes whichever is nearer, moves one cell east/west or north/south, and
//! advances that side's `t` by its delta. Because one cell is entered per crossing, every
//! cell the ray passes through is looked at, corners included: it cannot slip through a
//! wall. When the ray goes exactly through a corner (both crossings at the same `t`) the
//! horizontal crossing is taken first, which makes the choice the same for every ray.
//!
//! The `t` of the crossing where the wall is found is the distance along `r`. For a camera
//! ray `r = dir + c * plane` (with `plane` perpendicular to the unit `dir`) that `t` is
//! the distance from the camera plane, not from the eye: the perpendicular distance, which
//! is what keeps a flat wall flat on screen (no fisheye bulge).
//!
//! # Always ending
//! - A ray parallel to an axis never crosses that axis's lines: its side distance is set to
//!   "never" (`2^31`, beyond every limit) instead of dividing by zero, and the other axis
//!   carries the ray.
//! - A ray that leaves the grid ends with `None` (outside the grid is open space), as does a
//!   ray whose next crossing is beyond the maximum distance.
//! - Each axis knows, from the start, the `t` of its crossing that leaves the grid (at most
//!   64 crossings away; sides grow by whole deltas, so that `t` is exact) and the ray ends at
//!   the first crossing at or past it or past the limit, so the loop runs at most w + h times
//!   whatever happens. The same bound keeps the cell index inside the grid, so the cell load
//!   on every step needs no bound check.
//! - A camera exactly on a grid line starts with a crossing at `t = 0` on the side it moves
//!   toward, which is correct: the next cell is entered at once.
//!
//! # Doors and push-walls
//! [`cast_ray_among`] also meets what moves: the [`Obstacles`] it is given. They mark the
//! cells worth a closer look ([`Obstacles::stops`]), so the walk reads one more byte a cell
//! and looks closer, out of line, only in a marked empty cell. A door is a slab
//! across the middle of its cell. When the ray enters a door cell, the `t` at which it
//! crosses the cell's middle line is half a delta before its next crossing of that axis;
//! if that comes before the ray leaves the cell and the crossing point lies on the part of
//! the slab still shut (at or beyond the open amount along it), that is the hit, and its
//! texture column is shifted by the open amount so the picture slides with the door.
//! Otherwise the ray goes on through the open part. A wall met straight after a door cell
//! is one of the door's jambs and shows the jamb texture.
//!
//! A push-wall in motion is a one-tile block at a fractional position, overlapping at most
//! two cells. In each cell it overlaps, the ray is clipped against the overlap rectangle
//! (the slab method: the `t` interval inside it along x, along y, and inside the cell); the
//! first `t` inside all three is the hit, on the face that `t` came from. Those `t`s need no
//! division: `t = (line - origin) * delta` with the axis's delta.
//!
//! # Rays between two that saw one face
//! A [`RayCaster::sight`] also says whether its ray came to its wall through empty cells the
//! obstacles leave unmarked ([`Sighting`]). Two such rays that met the same face settle every
//! ray between them: a [`FaceRun`] gives such a ray's hit without a walk, exactly as the walk
//! would find it. The wall stage uses it for most columns (`src/render/walls.rs`).
//!
//! # Precision and cost
//! Everything is 32-bit, because on a 386 a 64-bit division is a library call of about a
//! hundred instructions and every 64-bit add or compare costs two to four. Positions,
//! directions and side distances are 16.16; a delta is `2^32 / |d|` from one 32-bit
//! division, rounded to nearest, so each step is two compares, two adds, a cell load and a
//! stop-mark load. A delta's rounding error is under half a unit (1/131072 of `t`), so after the at
//! most 128 steps in a grid the crossing's `t` is off by under 1/1000; a delta beyond 32768
//! tiles (a direction component under 2^-15) is capped there, which changes nothing, since
//! the ray is never followed that far (16384 tiles at most) and the first crossing is computed
//! from the uncapped delta. The rare paths (doors, a sliding block, the hit point along the
//! face) use 64-bit products, never a 64-bit division.

use core::ops::ControlFlow;

use crate::camera::Vector;
use crate::fixed::{FRACTION_BITS, Fixed};
use crate::map::{EMPTY, MAX_SIDE, Map};
use crate::texture::TEXTURE_SIDE;

/// How far a ray looks, in units of its direction's length (tiles for a unit direction).
/// A 64x64 map's diagonal is about 90.5 tiles, so inside any map this never cuts a ray short.
pub const MAX_DISTANCE: Fixed = Fixed::from_int(128);

/// The face of a wall cell that a ray hit, named by the compass direction it faces.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Face {
    /// The cell's west face (x = cell_x), hit by a ray going east.
    West,
    /// The cell's east face (x = cell_x + 1), hit by a ray going west.
    East,
    /// The cell's north face (y = cell_y), hit by a ray going south.
    North,
    /// The cell's south face (y = cell_y + 1), hit by a ray going north.
    South,
}

impl Face {
    /// The face a ray enters a cell through when it crosses a vertical grid line
    /// (`across_vertical_line`) or a horizontal one, stepping `step` (+1 or -1) along that
    /// axis: going east it enters through the west face, and so on.
    const fn entered(across_vertical_line: bool, step: i32) -> Self {
        match (across_vertical_line, step > 0) {
            (true, true) => Self::West,
            (true, false) => Self::East,
            (false, true) => Self::North,
            (false, false) => Self::South,
        }
    }

    /// What a step into a cell through this face adds to its store index ([`Map::index_of`],
    /// wrapping): +1 through the west face, a row through the north face, and so on.
    const fn index_step_in(self) -> usize {
        match self {
            Self::West => 1,
            Self::East => 1usize.wrapping_neg(),
            Self::North => Map::ROW as usize,
            Self::South => Map::ROW.wrapping_neg() as usize,
        }
    }

    /// Whether this face lies on a vertical grid line (x = whole number): an east or west
    /// face. Those are drawn darker.
    pub const fn is_east_or_west(self) -> bool {
        matches!(self, Self::West | Self::East)
    }
}

/// Where a ray met a wall.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Hit {
    /// The wall cell's value (1..=255): its texture number.
    pub cell: u8,
    /// The wall cell's column.
    pub cell_x: u8,
    /// The wall cell's row.
    pub cell_y: u8,
    /// Which face of the cell was hit.
    pub face: Face,
    /// The distance along the ray, in units of the ray direction's length: for a camera ray,
    /// the perpendicular distance from the camera plane.
    pub distance: Fixed,
    /// Where along the face the ray hit, in `0..1`: the hit point's y within the cell for
    /// east and west faces, its x for north and south faces.
    pub wall_x: Fixed,
}

impl Hit {
    /// The texture column (0..64) for this hit, mirrored where needed so that a texture
    /// reads left to right from whichever side the face is seen: on north and east faces
    /// the viewer's left-to-right runs against the grid's x or y, so those read the column at
    /// `1 - wall_x`. Mirroring the position, not the column number, keeps a point on the
    /// face on the same texel from both sides even on a texel's edge.
    pub const fn texture_column(&self) -> u8 {
        let along = match self.face {
            Face::West | Face::South => self.wall_x.0,
            Face::East | Face::North => Fixed::ONE.0 - self.wall_x.0,
        };
        let column = along >> (FRACTION_BITS - 6);
        if column >= TEXTURE_SIDE as i32 {
            TEXTURE_SIDE as u8 - 1
        } else {
            column as u8
        }
    }
}

/// A camera ray's [`Hit`] (if any), and which face it saw if its walk there was clear: if
/// it entered only empty cells that the obstacles leave unmarked ([`Obstacles::stops`])
/// before its wall. Two clear sightings of the same face settle every ray between them: see
/// [`FaceRun`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sighting {
    /// What the ray met.
    pub hit: Option<Hit>,
    /// The face `hit` is on, if the walk to it was clear (never for a door, a jamb or the
    /// sliding block, nor for a ray that met nothing).
    pub face: SeenFace,
}

impl Sighting {
    /// A ray that met nothing (and what the wall stage holds before its first lookout).
    pub const NOTHING: Self = Self {
        hit: None,
        face: SeenFace::NONE,
    };
}

/// A wall face seen by a clear sighting, as one number (one compare): its cell's store index
/// ([`Map::index_of`]) times four plus the face; or [`SeenFace::NONE`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SeenFace(u16);

impl SeenFace {
    /// No face, or not seen clearly: equal to no face seen.
    pub const NONE: Self = Self(u16::MAX);

    /// A face no sighting reports, not even as [`SeenFace::NONE`]: what a caller that
    /// compares sightings' faces with one it keeps holds when it keeps none, so that one
    /// compare tells a match.
    pub const NEVER_SEEN: Self = Self(u16::MAX - 1);

    /// The face `face` of the cell at store index `index`.
    const fn new(index: usize, face: Face) -> Self {
        Self((index as u16) << 2 | face as u16)
    }
}

/// A wall face seen clearly by two rays of one [`RayCaster`], ready for the rays between them.
///
/// Every ray between two clear sightings of the same face meets that face too, at the `t`
/// its walk would reach it, so [`FaceRun::hit`] works that hit out straight from the face,
/// without a walk. Why: the two rays and the face bound a triangle whose side on the face is
/// under a tile long, so across the rays (perpendicular to any ray between them) it is less
/// than a tile wide, and no whole cell fits inside it. A cell a ray between enters before the
/// face therefore reaches one of the two outer rays, which entered it and found it empty and
/// unmarked; and the ray crosses the face between their crossings, inside the same cell's
/// face. (Only a ray that passes within the deltas' rounding of a grid corner, a few 2^-16
/// of a tile, could in principle be walked to the other cell at that corner.)
///
/// The walk's `t` for the crossing is that axis's first side, `to_first_line * delta` over
/// 2^16 rounded down, plus a whole delta for each crossing before it; which is, exactly, the
/// distance to the face's line (first line plus a tile a crossing) times the delta over 2^16
/// rounded down: one product.
#[derive(Clone, Copy, Debug)]
pub struct FaceRun {
    /// The face, as the sightings saw it.
    face: SeenFace,
    /// Whether the face lies on a vertical grid line (an east or west face).
    across_vertical_line: bool,
    /// The distance (16.16) from the rays' origin to the face's line, across it.
    to_line: u32,
    /// The origin's coordinate along the face, from the face's start (16.16, wrapping).
    origin_on_face: i32,
    /// The caster's limit: one past the largest `t` a ray is followed to.
    end_cap: u32,
    /// The face's hit as a sighting saw it: its cell and face are every ray's.
    hit: Hit,
}

impl FaceRun {
    /// No face: no ray is settled by it.
    pub const NONE: Self = Self {
        face: SeenFace::NONE,
        across_vertical_line: false,
        to_line: 0,
        origin_on_face: 0,
        end_cap: 0,
        hit: Hit {
            cell: 0,
            cell_x: 0,
            cell_y: 0,
            face: Face::West,
            distance: Fixed::ZERO,
            wall_x: Fixed::ZERO,
        },
    };

    /// The face this run is of ([`SeenFace::NONE`] for [`FaceRun::NONE`]).
    pub const fn face(&self) -> SeenFace {
        self.face
    }

    /// Where a ray along `direction` meets this face, exactly as its walk would find it, for
    /// a ray between two that saw the face clearly (see [`FaceRun`]): `direction` a blend of
    /// theirs with positive weights, or as near as rounding each component puts it. `None`
    /// if the ray runs (as good as) parallel to the face or meets it beyond the limit: the
    /// walk decides those.
    #[inline(always)]
    pub fn hit(&self, direction: Vector) -> Option<Hit> {
        let (across, along) = if self.across_vertical_line {
            (direction.x, direction.y)
        } else {
            (direction.y, direction.x)
        };
        let magnitude = across.0.unsigned_abs();
        if magnitude <= 1 {
            return None;
        }
        let t = (u64::from(self.to_line) * u64::from(crossing_delta(magnitude))) >> FRACTION_BITS;
        if t >= u64::from(self.end_cap) {
            return None;
        }
        // Its component lies between the two sightings' (each is rounded the same way), so
        // the ray crosses the face's lines the same way. (`FaceRun::NONE` ended above.)
        debug_assert_eq!(
            across.0 < 0,
            matches!(self.hit.face, Face::East | Face::South)
        );
        let t = t as u32;
        let along_face = self.origin_on_face.wrapping_add(travelled(along, t));
        Some(Hit {
            distance: Fixed(t as i32),
            wall_x: within_face(along_face),
            ..self.hit
        })
    }
}

/// A side distance meaning "never" (and the cap of every delta): `2^31`, 32768 tiles of `t`,
/// far beyond any limit a ray is cast with ([`LIMIT_CAP`]), so a side at `NEVER` is never
/// taken and `side + delta` always fits a `u32`.
const NEVER: u32 = 1 << 31;

/// The largest `t` a ray is followed to, whatever its caller asks: 16384 tiles of `t`, half
/// of [`NEVER`], so that a capped delta always puts the next crossing beyond it.
const LIMIT_CAP: u32 = NEVER / 2 - 1;

/// The `t` between two crossings of lines `1 / magnitude` apart, 16.16: `2^32 / magnitude`
/// for the raw magnitude (at least 2) of a direction component, rounded to nearest, from one
/// 32-bit division; at most [`NEVER`]. (A magnitude of 1 would round to `2^32`, past
/// `NEVER`: [`AxisStart::axis`] gives it `NEVER` without a division.)
///
/// Rounded to nearest is `floor((2^32 + floor(d / 2)) / d)`, whose numerator does not fit
/// 32 bits; one `d` less, `2^32 - ceil(d / 2)` (which is `floor(d / 2) - d` wrapped), does,
/// and its quotient is one less. `d = 2` gives `NEVER` exactly and every larger `d` less.
#[inline(always)]
const fn crossing_delta(magnitude: u32) -> u32 {
    let d = magnitude;
    (d / 2).wrapping_sub(d) / d + 1
}

/// The per-axis state of the DDA: which way the ray steps and when it next crosses.
struct Axis {
    /// The cell coordinate along this axis where the ray starts; the loop walks a store
    /// index instead, and the rare paths are given a copy holding the current cell.
    cell: i32,
    /// +1 or -1: the direction of the steps.
    step: i32,
    /// The `t` of the next crossing, 16.16; [`NEVER`] (or more) if beyond every limit.
    side: u32,
    /// The `t` between two crossings, 16.16, capped at [`NEVER`]; `NEVER` for a ray parallel
    /// to this axis's lines.
    delta: u32,
    /// The ray ends (with nothing met) at a crossing of this axis whose `t` is this or more:
    /// the crossing that leaves the grid along this axis, or any beyond the ray's limit.
    end: u32,
}

impl Axis {
    /// Whether the ray runs (as good as) parallel to this axis's lines: its next crossing
    /// after the current one lies beyond every limit.
    const fn is_parallel(&self) -> bool {
        self.delta == NEVER
    }
}

/// One way along an axis as the ray's start sees it: worked out once per frame by
/// [`RayCaster::new`], so a ray only adds its direction's part.
#[derive(Clone, Copy)]
struct Way {
    /// The distance (16.16, `0..=1`) to the first line this way.
    to_first_line: u32,
    /// The distance (16.16) to the last line the ray crosses inside the grid this way: the
    /// first line's plus one tile for every later crossing (at most 64 tiles).
    to_last_line: u32,
    /// What a step this way adds to a store index (wrapping).
    index_step: usize,
}

/// What one axis's state owes to the ray's start alone, the same for every direction.
#[derive(Clone, Copy)]
struct AxisStart {
    /// The cell coordinate the ray starts in.
    cell: i32,
    /// Towards higher coordinates, then towards lower ones.
    ways: [Way; 2],
}

impl AxisStart {
    /// The start of a ray at `position` inside a grid `cells` long on this axis, whose cells
    /// lie `row` apart in the store. (For a position outside the grid the last lines are
    /// meaningless until [`AxisStart::cross_nothing`].)
    const fn new(position: Fixed, cells: usize, row: isize) -> Self {
        let cell = position.floor();
        let frac = position.frac().0 as u32;
        let to_higher = Fixed::ONE.0 as u32 - frac;
        Self {
            cell,
            ways: [
                Way {
                    to_first_line: to_higher,
                    to_last_line: to_higher
                        .wrapping_add(((cells as i32 - cell - 1) as u32) << FRACTION_BITS),
                    index_step: row as usize,
                },
                Way {
                    to_first_line: frac,
                    to_last_line: frac.wrapping_add((cell as u32) << FRACTION_BITS),
                    index_step: row.wrapping_neg() as usize,
                },
            ],
        }
    }

    /// Lets a ray from this start make no crossing either way, so that it ends at its first:
    /// how a ray from outside the grid meets nothing.
    const fn cross_nothing(&mut self) {
        self.ways[0].to_last_line = self.ways[0].to_first_line;
        self.ways[1].to_last_line = self.ways[1].to_first_line;
    }

    /// The axis state for a ray from this start with direction component `direction`,
    /// followed up to `t = end_cap - 1` (at most [`LIMIT_CAP`]), and the step's store index
    /// step.
    ///
    /// The sides only ever grow by whole deltas, so the `t` of the crossing that leaves the
    /// grid (the last the axis has inside it), the first side plus a delta for every later
    /// crossing, is exactly `to_last_line * delta` (16.16, rounded down like the side): one
    /// product per ray instead of a count on every step.
    #[inline(always)]
    fn axis(&self, direction: Fixed, end_cap: u32) -> (Axis, usize) {
        let way = &self.ways[(direction.0 < 0) as usize];
        let magnitude = direction.0.unsigned_abs();
        let (side, delta, end) = if magnitude > 1 {
            // Every delta is at most `NEVER` here and the distance to the first line at most
            // 2^16, so the side is at most `NEVER`; the last line is under 2^22 away, so its
            // product fits 64 bits. The `t` of leaving, the product over 2^16 rounded down,
            // is below the limit exactly when the product is below the limit times 2^16: one
            // compare with a constant, and a shift only for the rays that end in the grid.
            let delta = crossing_delta(magnitude);
            let product = |distance: u32| u64::from(distance) * u64::from(delta);
            let leaving = product(way.to_last_line);
            let end = if leaving < u64::from(end_cap) << FRACTION_BITS {
                (leaving >> FRACTION_BITS) as u32
            } else {
                end_cap
            };
            (
                (product(way.to_first_line) >> FRACTION_BITS) as u32,
                delta,
                end,
            )
        } else {
            Self::parallel_axis(way, magnitude, end_cap)
        };
        let axis = Axis {
            cell: self.cell,
            step: if direction.0 < 0 { -1 } else { 1 },
            side,
            delta,
            end,
        };
        (axis, way.index_step)
    }

    /// The side, delta and end of an axis whose direction component `magnitude` is 0 or
    /// 1/65536: its delta is [`NEVER`] (for 1/65536 the true `2^32` capped), and its first
    /// side "never" for 0, else the distance to the first line times `2^16`, capped at
    /// `NEVER` (which half a tile reaches); only a first crossing that is also the last can
    /// come before the limit.
    #[cold]
    #[inline(never)]
    fn parallel_axis(way: &Way, magnitude: u32, end_cap: u32) -> (u32, u32, u32) {
        let side = if magnitude == 0 || way.to_first_line >= NEVER >> FRACTION_BITS {
            NEVER
        } else {
            way.to_first_line << FRACTION_BITS
        };
        let end = if way.to_last_line > way.to_first_line {
            end_cap
        } else {
            side.min(end_cap)
        };
        (side, NEVER, end)
    }
}

/// How far the ray has moved along one axis at `t` (16.16): `t * direction`, rounded toward
/// zero so that mirrored rays move exactly mirrored distances, wrapped to 32 bits (all its
/// callers keep only those): one unsigned 32 x 32 -> 64 bit product of the magnitude, then
/// the sign.
fn travelled(direction: Fixed, t: u32) -> i32 {
    let moved = ((u64::from(t) * u64::from(direction.0.unsigned_abs())) >> FRACTION_BITS) as i32;
    if direction.0 < 0 {
        moved.wrapping_neg()
    } else {
        moved
    }
}

/// Where along a face the ray hit: `start + t * direction` (t 16.16) minus the cell's
/// coordinate, kept inside `0..1` so that rounding at a corner can never pick the texel from
/// the far edge of the face.
///
/// The product is 64-bit, the rest 32-bit: at a crossing inside the grid the ray has moved
/// under 64 tiles along each axis, give or take the deltas' rounding (under half a unit a
/// step, at most 128 steps, times a component of at most 2^15 tiles), so the distance
/// travelled and the point's offset from the cell stay far inside an `i32` (under 2^23).
#[inline(always)]
fn offset_in_cell(start: Fixed, direction: Fixed, t: u32, cell: i32) -> Fixed {
    within_face(
        start
            .0
            .wrapping_add(travelled(direction, t))
            .wrapping_sub(cell << FRACTION_BITS),
    )
}

/// A position along a face (16.16, from the face's start) kept inside `0..1`.
#[inline(always)]
const fn within_face(along: i32) -> Fixed {
    // Inside `0..1` (one unsigned compare) is the usual case.
    if (along as u32) < Fixed::ONE.0 as u32 {
        Fixed(along)
    } else if along < 0 {
        Fixed::ZERO
    } else {
        Fixed(Fixed::ONE.0 - 1)
    }
}

/// A door as the ray caster sees it: where its slab runs and how far it is open.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DoorSlab {
    /// `true` if the slab runs north-south (along x = cell + 1/2), `false` if west-east
    /// (along y = cell + 1/2).
    pub runs_north_south: bool,
    /// How far it is open, `0..=1`: the slab covers the part of its line from `open` to 1
    /// within the cell (it slides towards +x or +y).
    pub open: Fixed,
    /// The texture number (a wall cell value, 1-based) the slab is drawn with.
    pub cell: u8,
}

/// A push-wall block in motion: a one-tile square whose north-west corner is at (x, y).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SlidingBlock {
    /// West edge, in tiles.
    pub x: Fixed,
    /// North edge, in tiles.
    pub y: Fixed,
    /// The texture number (a wall cell value, 1-based) the block is drawn with.
    pub cell: u8,
}

/// A byte per cell of the map's store, by [`Map::index_of`]: see [`Obstacles::stops`].
pub type CellStops = [u8; CELLS];

/// How many cells the map's store holds, whatever the map's size.
const CELLS: usize = MAX_SIDE * MAX_SIDE;

/// What a ray can meet besides the grid's walls: doors and a sliding push-wall.
pub trait Obstacles {
    /// The door in cell (x, y), if there is one.
    fn door(&self, x: i32, y: i32) -> Option<DoorSlab>;

    /// The door in the cell at store index `index` ([`Map::index_of`], inside the grid), if
    /// there is one: what the ray caster asks in the cells [`Obstacles::stops`] marks, so an
    /// implementation that keeps its doors by store index should answer it without the
    /// coordinates.
    #[inline]
    fn door_at_index(&self, index: usize) -> Option<DoorSlab> {
        let row = Map::ROW as usize;
        self.door((index % row) as i32, (index / row) as i32)
    }

    /// Whether the cell at store index `index` holds a door: what the ray caster asks beside
    /// every wall it hits (for a jamb), so it should be cheaper than
    /// [`Obstacles::door_at_index`].
    #[inline]
    fn has_door_at_index(&self, index: usize) -> bool {
        self.door_at_index(index).is_some()
    }

    /// Nonzero for every cell that holds a door or that the sliding block can overlap (and
    /// perhaps others, which costs only time), zero elsewhere: the one load besides the
    /// map's that the ray caster makes in every cell it enters. An empty cell marked zero is
    /// passed without asking anything else.
    fn stops(&self) -> &CellStops;

    /// The push-wall block in motion, if one is moving. Asked once per [`RayCaster`].
    fn sliding_block(&self) -> Option<SlidingBlock>;

    /// The texture number the walls beside a door show to a ray coming from the door's
    /// cell; `None` draws them as their own texture.
    fn jamb(&self) -> Option<u8>;
}

/// No doors and nothing moving: the grid alone.
pub struct NoObstacles;

impl Obstacles for NoObstacles {
    fn door(&self, _x: i32, _y: i32) -> Option<DoorSlab> {
        None
    }

    fn stops(&self) -> &CellStops {
        &[0; CELLS]
    }

    fn sliding_block(&self) -> Option<SlidingBlock> {
        None
    }

    fn jamb(&self) -> Option<u8> {
        None
    }
}

/// The `t` (16.16) at which a ray from `start` along `axis` (not parallel) crosses the line
/// at `line`, negative if behind the start.
fn t_at_line(line: Fixed, start: Fixed, axis: &Axis) -> i64 {
    (i64::from(line.0 - start.0) * i64::from(axis.step) * i64::from(axis.delta)) >> FRACTION_BITS
}

/// The `t` interval in which the ray's coordinate along one axis lies in `low..high`;
/// `None` if never. A ray parallel to the axis (or so nearly that it moves less than
/// 1/256 tile within [`MAX_DISTANCE`]) is inside for all `t` or for none.
fn slab_interval(low: Fixed, high: Fixed, start: Fixed, axis: &Axis) -> Option<(i64, i64)> {
    if axis.is_parallel() {
        return (low <= start && start < high).then_some((i64::MIN, i64::MAX));
    }
    let (near, far) = if axis.step > 0 {
        (low, high)
    } else {
        (high, low)
    };
    Some((t_at_line(near, start, axis), t_at_line(far, start, axis)))
}

/// Where a ray that has just entered cell `(x_axis.cell, y_axis.cell)` at `t_enter` through
/// a face named `entry` first meets the part of `block` inside that cell, if it does.
fn block_hit(
    block: &SlidingBlock,
    origin: Vector,
    direction: Vector,
    axes: (&Axis, &Axis),
    t_enter: u32,
    entry: Face,
) -> Option<(u32, Face, Fixed)> {
    let (x_axis, y_axis) = axes;
    let (cell_x, cell_y) = (Fixed::from_int(x_axis.cell), Fixed::from_int(y_axis.cell));
    let x_low = block.x.max(cell_x);
    let x_high = (block.x + Fixed::ONE).min(cell_x + Fixed::ONE);
    let y_low = block.y.max(cell_y);
    let y_high = (block.y + Fixed::ONE).min(cell_y + Fixed::ONE);
    if x_low >= x_high || y_low >= y_high {
        return None;
    }
    let (x_in, x_out) = slab_interval(x_low, x_high, origin.x, x_axis)?;
    let (y_in, y_out) = slab_interval(y_low, y_high, origin.y, y_axis)?;
    let t_leave = i64::from(x_axis.side.min(y_axis.side))
        .min(x_out)
        .min(y_out);
    let (mut t, mut face) = (i64::from(t_enter), entry);
    if x_in > t {
        t = x_in;
        face = Face::entered(true, x_axis.step);
    }
    if y_in > t {
        t = y_in;
        face = Face::entered(false, y_axis.step);
    }
    if t > t_leave {
        return None;
    }
    // t_enter <= t <= a side distance, so t fits a u32.
    let t = t as u32;
    let along = if face.is_east_or_west() {
        offset_along(origin.y, direction.y, t) - block.y
    } else {
        offset_along(origin.x, direction.x, t) - block.x
    };
    Some((t, face, along.max(Fixed::ZERO).min(Fixed(Fixed::ONE.0 - 1))))
}

/// The ray's coordinate along one axis at `t` (16.16), for a point inside the grid.
fn offset_along(start: Fixed, direction: Fixed, t: u32) -> Fixed {
    Fixed(start.0.wrapping_add(travelled(direction, t)))
}

/// Where a ray in a door's cell meets the door's slab, if it does: the `t` of the cell's
/// middle line (half a delta before the ray's next crossing of that axis), the face, and the
/// position along the door's texture.
///
/// A ray (as good as) parallel to the slab's axis is given no hit: its middle crossing lies
/// half a capped delta, beyond every limit, past where it entered.
fn door_hit(
    door: &DoorSlab,
    origin: Vector,
    direction: Vector,
    axes: (&Axis, &Axis),
    t_enter: u32,
) -> Option<(u32, Face, Fixed)> {
    let (x_axis, y_axis) = axes;
    let (across, along, along_start, along_direction) = if door.runs_north_south {
        (x_axis, y_axis, origin.y, direction.y)
    } else {
        (y_axis, x_axis, origin.x, direction.x)
    };
    if across.is_parallel() {
        return None;
    }
    let t = across.side.checked_sub(across.delta / 2)?;
    if t < t_enter || t > along.side {
        return None;
    }
    let position = offset_in_cell(along_start, along_direction, t, along.cell);
    if position < door.open {
        return None;
    }
    let face = Face::entered(door.runs_north_south, across.step);
    Some((t, face, position - door.open))
}

/// Casts a ray from `origin` along `direction` through `map`, up to `max_distance` (in units
/// of the direction's length).
///
/// Returns the first wall cell the ray enters, or `None` if the ray leaves the grid, goes
/// farther than `max_distance`, starts outside the grid, or has a zero direction. The cell
/// the ray starts in is not looked at (a camera inside a wall sees out of it).
pub fn cast_ray(map: &Map, origin: Vector, direction: Vector, max_distance: Fixed) -> Option<Hit> {
    cast_ray_among(map, &NoObstacles, origin, direction, max_distance)
}

/// Casts a ray like [`cast_ray`] that also meets `obstacles`' doors and sliding push-wall
/// (see the module documentation). A door hit reports the door's texture number as its
/// `cell`, the door's cell as its position and the slab's distance; a wall straight after a
/// door cell reports the jamb's texture number, if there is one. Neither a door nor the
/// block in the start cell is seen.
///
/// For many rays from one origin, [`RayCaster`] does the origin's share of the work once.
pub fn cast_ray_among<O: Obstacles + ?Sized>(
    map: &Map,
    obstacles: &O,
    origin: Vector,
    direction: Vector,
    max_distance: Fixed,
) -> Option<Hit> {
    RayCaster::new(map, obstacles, origin, max_distance).cast(direction)
}

/// Rays from one origin among one set of obstacles, as the renderer casts a frame's 320:
/// everything that depends on the origin alone (its cell, the distances to the first grid
/// lines, the grid crossings ahead, the sliding block, the jamb texture, the limit) is worked
/// out once by [`RayCaster::new`], and each [`RayCaster::cast`] adds only its direction's
/// part. The result of a cast is the same as [`cast_ray_among`]'s for the same arguments.
pub struct RayCaster<'a, O: Obstacles + ?Sized> {
    /// The grid.
    map: &'a Map,
    /// The doors and the sliding push-wall.
    obstacles: &'a O,
    /// The obstacles' [`Obstacles::stops`].
    stops: &'a CellStops,
    /// Where every ray starts.
    origin: Vector,
    /// The origin's share of the x axis's state.
    x_start: AxisStart,
    /// The origin's share of the y axis's state.
    y_start: AxisStart,
    /// The store index of the origin's cell.
    start_index: usize,
    /// The push-wall block in motion, if any.
    block: Option<SlidingBlock>,
    /// The texture the walls beside a door show, if any.
    jamb: Option<u8>,
    /// One past the largest `t` a ray is followed to, 16.16: at most [`LIMIT_CAP`] + 1.
    end_cap: u32,
}

impl<'a, O: Obstacles + ?Sized> RayCaster<'a, O> {
    /// Prepares rays from `origin` through `map` among `obstacles`, each followed up to
    /// `max_distance` (in units of its direction's length). Out of line: it runs once for a
    /// frame's 320 rays, and inlined into the frame's loop it cost the walls' stage two
    /// kilocycles a frame in DOS (docs/speed.md).
    #[inline(never)]
    pub fn new(map: &'a Map, obstacles: &'a O, origin: Vector, max_distance: Fixed) -> Self {
        let mut x_start = AxisStart::new(origin.x, map.width(), 1);
        let mut y_start = AxisStart::new(origin.y, map.height(), Map::ROW);
        let start_index = if map.cell(x_start.cell, y_start.cell).is_some() {
            Map::index_of(x_start.cell as usize, y_start.cell as usize)
        } else {
            x_start.cross_nothing();
            y_start.cross_nothing();
            0
        };
        Self {
            map,
            obstacles,
            stops: obstacles.stops(),
            origin,
            x_start,
            y_start,
            start_index,
            block: obstacles.sliding_block(),
            jamb: obstacles.jamb(),
            end_cap: (max_distance.0.max(0) as u32).min(LIMIT_CAP) + 1,
        }
    }

    /// Casts one ray along `direction`: the first wall, door slab or sliding block it meets,
    /// as [`cast_ray_among`] describes; `None` for a zero direction or an origin outside the
    /// grid.
    ///
    /// The walk from cell to cell keeps only the two sides and the store index; it stops in
    /// a wall or a cell the obstacles' [`Obstacles::stops`] marks, and the rare cells (doors,
    /// the sliding block) are looked at out of line.
    #[inline(always)]
    pub fn cast(&self, direction: Vector) -> Option<Hit> {
        self.sight(direction).hit
    }

    /// Casts one ray along `direction` like [`RayCaster::cast`], and keeps whether its walk
    /// passed only empty cells that the obstacles leave unmarked: what a [`FaceRun`] needs
    /// of the rays on either side of another.
    #[inline(always)]
    pub fn sight(&self, direction: Vector) -> Sighting {
        // Neither case of `None` needs a test of its own: a zero direction has both sides at
        // `NEVER`, beyond both ends, and a ray from outside may make no crossing
        // (`AxisStart::cross_nothing`), so each ends at its first.
        let (map, stops, origin) = (self.map, self.stops, self.origin);
        let (x_axis, x_index_step) = self.x_start.axis(direction.x, self.end_cap);
        let (y_axis, y_index_step) = self.y_start.axis(direction.y, self.end_cap);
        let (mut x_side, mut y_side) = (x_axis.side, y_axis.side);
        let mut index = self.start_index;
        let mut clear = true;
        // Every pass crosses one grid line, and a line at or beyond an axis's `end` (at most 64
        // crossings away) ends the ray: the loop ends within width + height passes. The index
        // stays inside the grid (the ends see to it); `% CELLS` only lets the loads go
        // unchecked.
        loop {
            let crosses_vertical_line = loop {
                if x_side < y_side {
                    if x_side >= x_axis.end {
                        return Sighting::NOTHING;
                    }
                    index = index.wrapping_add(x_index_step) % CELLS;
                    if map.cell_at_index(index) | stops[index] != EMPTY {
                        break true;
                    }
                    x_side += x_axis.delta;
                } else {
                    if y_side >= y_axis.end {
                        return Sighting::NOTHING;
                    }
                    index = index.wrapping_add(y_index_step) % CELLS;
                    if map.cell_at_index(index) | stops[index] != EMPTY {
                        break false;
                    }
                    y_side += y_axis.delta;
                }
            };
            // The crossing just made is at `t`; its axis's side is still there.
            let (t, step) = if crosses_vertical_line {
                (x_side, x_axis.step)
            } else {
                (y_side, y_axis.step)
            };
            let face = Face::entered(crosses_vertical_line, step);
            let (x, y) = (
                (index % Map::ROW as usize) as i32,
                (index / Map::ROW as usize) as i32,
            );
            let cell = map.cell_at_index(index);
            if cell != EMPTY {
                let wall_x = if crosses_vertical_line {
                    offset_in_cell(origin.y, direction.y, t, y)
                } else {
                    offset_in_cell(origin.x, direction.x, t, x)
                };
                // A wall entered straight from a door's cell is one of its jambs. The cell
                // it came from is behind the face (worked out from the face, which leaves
                // the walk's index steps free of the exit).
                let from = index.wrapping_sub(face.index_step_in()) % CELLS;
                let cell = match self.jamb {
                    Some(jamb) if self.obstacles.has_door_at_index(from) => jamb,
                    _ => cell,
                };
                let hit = Hit {
                    cell,
                    cell_x: x as u8,
                    cell_y: y as u8,
                    face,
                    distance: Fixed(t as i32),
                    wall_x,
                };
                let face = if clear {
                    SeenFace::new(index, face)
                } else {
                    SeenFace::NONE
                };
                return Sighting {
                    hit: Some(hit),
                    face,
                };
            }
            // Copies for the rare path, which looks at the current cell: the loop's own state
            // stays in registers, never behind a reference.
            let here = (
                Axis {
                    cell: x,
                    side: x_side,
                    ..x_axis
                },
                Axis {
                    cell: y,
                    side: y_side,
                    ..y_axis
                },
            );
            if let ControlFlow::Break(hit) = self.look_closer(index, direction, here, face) {
                return Sighting {
                    hit,
                    face: SeenFace::NONE,
                };
            }
            clear = false;
            if crosses_vertical_line {
                x_side += x_axis.delta;
            } else {
                y_side += y_axis.delta;
            }
        }
    }

    /// The face `seen` (a sighting of this caster) saw clearly, prepared for the rays that
    /// cross it without a walk ([`FaceRun`]); [`FaceRun::NONE`] if it saw none clearly.
    pub fn face_run(&self, seen: &Sighting) -> FaceRun {
        let Some(hit) = seen.hit.filter(|_| seen.face != SeenFace::NONE) else {
            return FaceRun::NONE;
        };
        let across_vertical_line = hit.face.is_east_or_west();
        let (start, cell_across, origin_along, cell_along) = if across_vertical_line {
            (&self.x_start, hit.cell_x, self.origin.y, hit.cell_y)
        } else {
            (&self.y_start, hit.cell_y, self.origin.x, hit.cell_x)
        };
        let towards_lower = matches!(hit.face, Face::East | Face::South);
        let way = &start.ways[usize::from(towards_lower)];
        // At least one: the face was crossed from a cell after the start's. (Wrapping, so
        // that a sighting of another caster gives a wrong run, not a panic.)
        let crossings_before = (i32::from(cell_across) - start.cell)
            .unsigned_abs()
            .wrapping_sub(1);
        FaceRun {
            face: seen.face,
            across_vertical_line,
            to_line: way
                .to_first_line
                .wrapping_add(crossings_before << FRACTION_BITS),
            origin_on_face: origin_along
                .0
                .wrapping_sub(i32::from(cell_along) << FRACTION_BITS),
            end_cap: self.end_cap,
            hit,
        }
    }

    /// What a ray meets in the empty cell at store index `index`, which it has just entered
    /// through face `entry` (`axes` hold the cell and the sides, the crossed one still at the
    /// crossing): the sliding block's part in the cell or the cell's door slab, if the ray
    /// hits either (`Break`, with `None` if that is beyond the limit), else `Continue`.
    #[inline(never)]
    fn look_closer(
        &self,
        index: usize,
        direction: Vector,
        axes: (Axis, Axis),
        entry: Face,
    ) -> ControlFlow<Option<Hit>> {
        let (mut x_axis, mut y_axis) = axes;
        let t_enter = if entry.is_east_or_west() {
            let t = x_axis.side;
            x_axis.side += x_axis.delta;
            t
        } else {
            let t = y_axis.side;
            y_axis.side += y_axis.delta;
            t
        };
        let (origin, end_cap) = (self.origin, self.end_cap);
        let (x_axis, y_axis) = (&x_axis, &y_axis);
        let to_hit = |(t, face, wall_x): (u32, Face, Fixed), cell: u8| {
            ControlFlow::Break((t < end_cap).then_some(Hit {
                cell,
                cell_x: x_axis.cell as u8,
                cell_y: y_axis.cell as u8,
                face,
                distance: Fixed(t as i32),
                wall_x,
            }))
        };
        if let Some(block) = &self.block
            && let Some(hit) = block_hit(block, origin, direction, (x_axis, y_axis), t_enter, entry)
        {
            return to_hit(hit, block.cell);
        }
        if let Some(door) = self.obstacles.door_at_index(index)
            && let Some(hit) = door_hit(&door, origin, direction, (x_axis, y_axis), t_enter)
        {
            return to_hit(hit, door.cell);
        }
        ControlFlow::Continue(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `2^32 / d` rounded to nearest (halves up), capped at `NEVER`, in 64 bits.
    fn exact_delta(d: u32) -> u32 {
        (((1u64 << 32) + u64::from(d / 2)) / u64::from(d)).min(u64::from(NEVER)) as u32
    }

    #[test]
    fn crossing_delta_is_the_rounded_quotient_for_every_small_and_some_large_magnitudes() {
        let large = (0..32)
            .map(|shift| 1u32 << shift)
            .flat_map(|p| [p - 1, p, p + 1]);
        for d in (2..=70_000)
            .chain(large.filter(|&d| d > 1))
            .chain([u32::MAX])
        {
            assert_eq!(crossing_delta(d), exact_delta(d), "magnitude {d}");
        }
    }

    /// The first side, the delta and the end of an axis, worked out the plain way: the side
    /// from the rounded but uncapped `2^32 / magnitude`, the end as that side plus a delta
    /// for every later crossing inside the grid, capped at `end_cap`, all in 64 bits.
    fn plain_axis(position: i32, cells: i32, direction: i32, end_cap: u32) -> (u32, u32, u32) {
        let (cell, frac) = (position >> 16, u64::from(position as u32 & 0xffff));
        let (to_first_line, later_crossings) = if direction < 0 {
            (frac, cell)
        } else {
            (0x10000 - frac, cells - cell - 1)
        };
        let never = u64::from(NEVER);
        let (side, delta) = match u64::from(direction.unsigned_abs()) {
            0 => (never, never),
            magnitude => (
                ((to_first_line * (((1 << 32) + magnitude / 2) / magnitude)) >> 16).min(never),
                u64::from(exact_delta(magnitude as u32)),
            ),
        };
        let end = (side + later_crossings as u64 * delta).min(u64::from(end_cap));
        (side as u32, delta as u32, end as u32)
    }

    #[test]
    fn an_axis_ends_at_its_last_crossing_inside_the_grid_or_at_the_limit() {
        let magnitudes = (0..32)
            .map(|shift| 1u32 << shift)
            .flat_map(|p| [p - 1, p, p + 1])
            .chain([3, 100, 46_341, 65_535, 70_000, 108_000]);
        for cells in [1, 2, 24, 64] {
            for position in [0, 1, 0x7fff, 0x8000, 0xffff, 0x1_0000, 0x1_1234, 0x17_ffff] {
                if position >> 16 >= cells {
                    continue;
                }
                let start = AxisStart::new(Fixed(position), cells as usize, 1);
                for magnitude in magnitudes.clone() {
                    let raw = magnitude.min(i32::MAX as u32) as i32;
                    for direction in [raw, raw.wrapping_neg()] {
                        for end_cap in [1, (128 << 16) + 1, LIMIT_CAP + 1] {
                            let (axis, _) = start.axis(Fixed(direction), end_cap);
                            assert_eq!(
                                (axis.side, axis.delta, axis.end),
                                plain_axis(position, cells, direction, end_cap),
                                "cells {cells}, position {position:#x}, direction {direction}"
                            );
                        }
                    }
                }
            }
        }
    }
}
