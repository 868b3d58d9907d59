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
//!   "never" (`i64::MAX`) instead of dividing by zero, and the other axis carries the ray.
//! - A ray that leaves the grid ends with `None` (outside the grid is open space), as does a
//!   ray whose next crossing is beyond the maximum distance.
//! - A ray inside a grid of w x h cells crosses at most w + h grid lines before it leaves, so
//!   the loop is bounded by `w + h + 2` steps whatever happens.
//! - A camera exactly on a grid line starts with a crossing at `t = 0` on the side it moves
//!   toward, which is correct: the next cell is entered at once.
//!
//! # Doors and push-walls
//! [`cast_ray_among`] also meets what moves: the [`Obstacles`] it is given. A door is a slab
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
//! # Precision
//! Positions and directions are 16.16, but the side distances are kept in `i64` with 24
//! fraction bits, so the deltas of nearly axis-parallel rays (up to 65536 tiles) neither
//! overflow nor lose the precision that a long walk of additions would otherwise pile up.

use crate::camera::Vector;
use crate::fixed::{FRACTION_BITS, Fixed};
use crate::map::Map;
use crate::screen::TEXTURE_SIDE;

/// How far a ray looks, in units of its direction's length (tiles for a unit direction).
/// A 64x64 map's diagonal is about 90.5 tiles, so inside any map this never cuts a ray short.
pub const MAX_DISTANCE: Fixed = Fixed::from_int(128);

/// Fraction bits of the side distances inside the DDA.
const SIDE_BITS: u32 = 24;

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

/// The per-axis state of the DDA: which way the ray steps and when it next crosses.
struct Axis {
    /// The cell coordinate along this axis.
    cell: i32,
    /// +1 or -1: the direction of the steps.
    step: i32,
    /// The `t` of the next crossing, with [`SIDE_BITS`] fraction bits; `i64::MAX` if never.
    side: i64,
    /// The `t` between two crossings, with [`SIDE_BITS`] fraction bits.
    delta: i64,
}

impl Axis {
    /// The axis state for a ray starting at `position` with direction component `direction`.
    fn new(position: Fixed, direction: Fixed) -> Self {
        let cell = position.floor();
        if direction.0 == 0 {
            return Self {
                cell,
                step: 1,
                side: i64::MAX,
                delta: i64::MAX,
            };
        }
        let delta = (1i64 << (SIDE_BITS + FRACTION_BITS)) / i64::from(direction.0.abs());
        let to_first_line = if direction.0 < 0 {
            i64::from(position.frac().0)
        } else {
            i64::from(Fixed::ONE.0 - position.frac().0)
        };
        Self {
            cell,
            step: if direction.0 < 0 { -1 } else { 1 },
            side: (to_first_line * delta) >> FRACTION_BITS,
            delta,
        }
    }

    /// Crosses the next grid line of this axis; returns the `t` of the crossing.
    fn advance(&mut self) -> i64 {
        let t = self.side;
        self.side = self.side.saturating_add(self.delta);
        self.cell += self.step;
        t
    }
}

/// Where along a face the ray hit: `start + t * direction` (t with [`SIDE_BITS`] fraction
/// bits) minus the cell's coordinate, kept inside `0..1` so that rounding at a corner can
/// never pick the texel from the far edge of the face.
fn offset_in_cell(start: Fixed, direction: Fixed, t: i64, cell: i32) -> Fixed {
    let travelled = (t * i64::from(direction.0)) / (1i64 << SIDE_BITS);
    let along = i64::from(start.0) + travelled - (i64::from(cell) << FRACTION_BITS);
    Fixed(along.clamp(0, i64::from(Fixed::ONE.0 - 1)) as i32)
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

/// What a ray can meet besides the grid's walls: doors and a sliding push-wall.
pub trait Obstacles {
    /// The door in cell (x, y), if there is one. Asked for every empty cell a ray enters,
    /// so it should be cheap for cells without a door.
    fn door(&self, x: i32, y: i32) -> Option<DoorSlab>;

    /// The push-wall block in motion, if one is moving. Asked once per ray.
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

    fn sliding_block(&self) -> Option<SlidingBlock> {
        None
    }

    fn jamb(&self) -> Option<u8> {
        None
    }
}

/// The `t` (with [`SIDE_BITS`] fraction bits) at which a ray from `start` along `direction`
/// (non-zero) crosses the line at `line`, negative if behind the start.
fn t_at_line(line: Fixed, start: Fixed, axis: &Axis) -> i64 {
    (i64::from(line.0 - start.0) * i64::from(axis.step) * axis.delta) >> FRACTION_BITS
}

/// The `t` interval in which the ray's coordinate along one axis lies in `low..high`;
/// `None` if never. A ray parallel to the axis is inside for all `t` or for none.
fn slab_interval(low: Fixed, high: Fixed, start: Fixed, axis: &Axis) -> Option<(i64, i64)> {
    if axis.delta == i64::MAX {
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
    t_enter: i64,
    entry: Face,
) -> Option<(i64, Face, Fixed)> {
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
    let t_leave = x_axis.side.min(y_axis.side).min(x_out).min(y_out);
    let (mut t, mut face) = (t_enter, entry);
    if x_in > t {
        t = x_in;
        face = if x_axis.step > 0 {
            Face::West
        } else {
            Face::East
        };
    }
    if y_in > t {
        t = y_in;
        face = if y_axis.step > 0 {
            Face::North
        } else {
            Face::South
        };
    }
    if t > t_leave {
        return None;
    }
    let along = if face.is_east_or_west() {
        offset_along(origin.y, direction.y, t) - block.y
    } else {
        offset_along(origin.x, direction.x, t) - block.x
    };
    Some((t, face, along.max(Fixed::ZERO).min(Fixed(Fixed::ONE.0 - 1))))
}

/// The ray's coordinate along one axis at `t` (with [`SIDE_BITS`] fraction bits).
fn offset_along(start: Fixed, direction: Fixed, t: i64) -> Fixed {
    Fixed((i64::from(start.0) + (t * i64::from(direction.0)) / (1i64 << SIDE_BITS)) as i32)
}

/// Where a ray in a door's cell meets the door's slab, if it does: the `t` of the cell's
/// middle line (half a delta before the ray's next crossing of that axis), the face, and the
/// position along the door's texture.
fn door_hit(
    door: &DoorSlab,
    origin: Vector,
    direction: Vector,
    axes: (&Axis, &Axis),
    t_enter: i64,
) -> Option<(i64, Face, Fixed)> {
    let (x_axis, y_axis) = axes;
    let (across, along, along_start, along_direction, faces) = if door.runs_north_south {
        (
            x_axis,
            y_axis,
            origin.y,
            direction.y,
            (Face::West, Face::East),
        )
    } else {
        (
            y_axis,
            x_axis,
            origin.x,
            direction.x,
            (Face::North, Face::South),
        )
    };
    if across.delta == i64::MAX {
        return None;
    }
    let t = across.side - across.delta / 2;
    if t < t_enter || t > along.side {
        return None;
    }
    let position = offset_in_cell(along_start, along_direction, t, along.cell);
    if position < door.open {
        return None;
    }
    let face = if across.step > 0 { faces.0 } else { faces.1 };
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
pub fn cast_ray_among<O: Obstacles + ?Sized>(
    map: &Map,
    obstacles: &O,
    origin: Vector,
    direction: Vector,
    max_distance: Fixed,
) -> Option<Hit> {
    if direction.x.0 == 0 && direction.y.0 == 0 {
        return None;
    }
    let mut x_axis = Axis::new(origin.x, direction.x);
    let mut y_axis = Axis::new(origin.y, direction.y);
    map.cell(x_axis.cell, y_axis.cell)?;
    let limit = i64::from(max_distance.0) << (SIDE_BITS - FRACTION_BITS);
    let most_steps = map.width() + map.height() + 2;
    let block = obstacles.sliding_block();
    let mut after_door = obstacles.door(x_axis.cell, y_axis.cell).is_some();
    let to_hit = |t: i64, face: Face, wall_x: Fixed, cell: u8, x: i32, y: i32| {
        (t <= limit).then_some(Hit {
            cell,
            cell_x: x as u8,
            cell_y: y as u8,
            face,
            distance: Fixed((t >> (SIDE_BITS - FRACTION_BITS)) as i32),
            wall_x,
        })
    };
    for _ in 0..most_steps {
        let crosses_vertical_line = x_axis.side < y_axis.side;
        let (t, face) = if crosses_vertical_line {
            let t = x_axis.advance();
            (
                t,
                if x_axis.step > 0 {
                    Face::West
                } else {
                    Face::East
                },
            )
        } else {
            let t = y_axis.advance();
            (
                t,
                if y_axis.step > 0 {
                    Face::North
                } else {
                    Face::South
                },
            )
        };
        if t > limit {
            return None;
        }
        let (x, y) = (x_axis.cell, y_axis.cell);
        let cell = map.cell(x, y)?;
        if cell != crate::map::EMPTY {
            let wall_x = if crosses_vertical_line {
                offset_in_cell(origin.y, direction.y, t, y)
            } else {
                offset_in_cell(origin.x, direction.x, t, x)
            };
            let cell = match obstacles.jamb() {
                Some(jamb) if after_door => jamb,
                _ => cell,
            };
            return Some(Hit {
                cell,
                cell_x: x as u8,
                cell_y: y as u8,
                face,
                distance: Fixed((t >> (SIDE_BITS - FRACTION_BITS)) as i32),
                wall_x,
            });
        }
        if let Some(block) = &block {
            let axes = (&x_axis, &y_axis);
            if let Some((t, face, along)) = block_hit(block, origin, direction, axes, t, face) {
                return to_hit(t, face, along, block.cell, x, y);
            }
        }
        let door = obstacles.door(x, y);
        after_door = door.is_some();
        if let Some(door) = door
            && let Some((t, face, along)) =
                door_hit(&door, origin, direction, (&x_axis, &y_axis), t)
        {
            return to_hit(t, face, along, door.cell, x, y);
        }
    }
    None
}
