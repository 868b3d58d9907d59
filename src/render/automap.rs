//! The automap (Tab): the cells the player has seen, drawn as small squares over the view.
//!
//! [`Seen`] remembers which cells have been in view: a 64x64 bitset of 512 bytes, enough for
//! the largest map. [`Seen::mark_from_view`] updates it from a camera by casting a ray every
//! few screen columns with [`raycast::cast_ray`] (the very rays the renderer casts, so what
//! the map shows is what was on screen) and marking the cells each ray crossed on its way to
//! the wall it hit, and that wall. [`draw_automap`] then draws the seen cells, scaled to fit
//! the view, with the player as a marker and a line showing where they face.
//!
//! The cells a ray crosses are found with an exact grid walk that compares the next vertical
//! and horizontal crossings by cross-multiplication (no division, no rounding), stopping at
//! the first wall, at the hit cell, or at the grid's edge.

use crate::camera::{Camera, Vector};
use crate::fixed::{FRACTION_BITS, Fixed};
use crate::hud::HudColours;
use crate::map::{MAX_SIDE, Map};
use crate::raycast::{self, MAX_DISTANCE, Obstacles};
use crate::render::walls::column_ray;
use crate::screen::{Screen, WIDTH};
use crate::view::VIEW_HEIGHT;

/// One ray is cast for every this many screen columns (and one for the last column).
pub const MARK_COLUMN_STEP: u16 = 4;

/// The cells of a map that have been seen: one bit a cell of a 64x64 grid.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Seen {
    rows: [u64; MAX_SIDE],
}

impl Default for Seen {
    fn default() -> Self {
        Self::new()
    }
}

impl Seen {
    /// Nothing seen yet.
    pub const fn new() -> Self {
        Self {
            rows: [0; MAX_SIDE],
        }
    }

    /// The cells seen as rows of bits: bit x of row y is cell (x, y).
    pub const fn rows(&self) -> &[u64; MAX_SIDE] {
        &self.rows
    }

    /// The cells of `rows` ([`Seen::rows`]), as a saved game brings them back.
    pub const fn from_rows(rows: [u64; MAX_SIDE]) -> Self {
        Self { rows }
    }

    /// Forgets every cell (for a new level).
    pub fn clear(&mut self) {
        self.rows = [0; MAX_SIDE];
    }

    /// Marks cell (x, y) as seen; cells outside the 64x64 grid are ignored.
    pub fn mark(&mut self, x: i32, y: i32) {
        if (0..MAX_SIDE as i32).contains(&x) && (0..MAX_SIDE as i32).contains(&y) {
            self.rows[y as usize] |= 1 << x;
        }
    }

    /// Whether cell (x, y) has been seen; `false` outside the grid.
    pub fn is_seen(&self, x: i32, y: i32) -> bool {
        (0..MAX_SIDE as i32).contains(&x)
            && (0..MAX_SIDE as i32).contains(&y)
            && self.rows[y as usize] & (1 << x) != 0
    }

    /// How many cells have been seen.
    pub fn count(&self) -> u32 {
        self.rows.iter().map(|row| row.count_ones()).sum()
    }

    /// Marks what `camera` sees of `map` among `obstacles` (shut doors hide what is behind
    /// them): the cell it stands in, and for one screen column in every [`MARK_COLUMN_STEP`]
    /// (and the last), the cells its ray crosses and the wall or door it hits.
    pub fn mark_from_view<O: Obstacles + ?Sized>(
        &mut self,
        map: &Map,
        obstacles: &O,
        camera: &Camera,
    ) {
        let origin = camera.position();
        self.mark(origin.x.floor(), origin.y.floor());
        let dir = camera.dir();
        let plane = camera.plane();
        let last = WIDTH as u16 - 1;
        let columns = (0..WIDTH as u16)
            .step_by(usize::from(MARK_COLUMN_STEP))
            .chain(core::iter::once(last));
        for column in columns {
            let ray = column_ray(dir, plane, column);
            let hit = raycast::cast_ray_among(map, obstacles, origin, ray, MAX_DISTANCE);
            let stop = hit.map(|hit| (i32::from(hit.cell_x), i32::from(hit.cell_y)));
            self.mark_along(map, origin, ray, stop);
            if let Some((x, y)) = stop {
                self.mark(x, y);
            }
        }
    }

    /// Marks the cells a ray from `origin` along `ray` enters, up to and including the
    /// first wall cell or `stop`, whichever comes first, or until it leaves the grid.
    fn mark_along(&mut self, map: &Map, origin: Vector, ray: Vector, stop: Option<(i32, i32)>) {
        if ray.x.0 == 0 && ray.y.0 == 0 {
            return;
        }
        let one = i64::from(Fixed::ONE.0);
        let (mut x, mut y) = (origin.x.floor(), origin.y.floor());
        let step_x = if ray.x.0 < 0 { -1 } else { 1 };
        let step_y = if ray.y.0 < 0 { -1 } else { 1 };
        let (dx, dy) = (
            i64::from(ray.x.0.unsigned_abs()),
            i64::from(ray.y.0.unsigned_abs()),
        );
        // Distances (16.16) to the next vertical and horizontal grid lines along each axis;
        // the next crossings' parameters are dist_x / dx and dist_y / dy.
        let frac_x = i64::from(origin.x.frac().0);
        let frac_y = i64::from(origin.y.frac().0);
        let mut dist_x = if step_x < 0 { frac_x } else { one - frac_x };
        let mut dist_y = if step_y < 0 { frac_y } else { one - frac_y };
        let most_steps = map.width() + map.height() + 2;
        for _ in 0..most_steps {
            // dist_x / dx < dist_y / dy, by cross-multiplication; a ray with dx = 0 never
            // crosses a vertical line. Ties go to the horizontal crossing, as in the caster.
            let vertical_first = dx != 0 && (dy == 0 || dist_x * dy < dist_y * dx);
            if vertical_first {
                x += step_x;
                dist_x += one;
            } else {
                y += step_y;
                dist_y += one;
            }
            let Some(cell) = map.cell(x, y) else { return };
            self.mark(x, y);
            if cell != crate::map::EMPTY || stop == Some((x, y)) {
                return;
            }
        }
    }
}

/// Where the automap lies on screen and how big a cell is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AutomapLayout {
    /// Pixels per cell side.
    pub cell: u16,
    /// The screen column of the map's west edge.
    pub left: u16,
    /// The screen row of the map's north edge.
    pub top: u16,
}

/// The largest cell the automap draws, in pixels.
pub const MAX_CELL_PIXELS: u16 = 8;

impl AutomapLayout {
    /// The biggest whole-pixel cell (at most [`MAX_CELL_PIXELS`]) at which `map` fits the
    /// view, centred in it.
    pub fn for_map(map: &Map) -> Self {
        let (width, height) = (map.width() as u16, map.height() as u16);
        let cell = (WIDTH as u16 / width)
            .min(VIEW_HEIGHT / height)
            .clamp(1, MAX_CELL_PIXELS);
        Self {
            cell,
            left: (WIDTH as u16 - width * cell) / 2,
            top: (VIEW_HEIGHT - height * cell) / 2,
        }
    }

    /// The screen point of a map position in tiles (16.16), not clipped.
    pub fn point(&self, x: Fixed, y: Fixed) -> (i32, i32) {
        let scale = |value: Fixed, origin: u16| {
            i32::from(origin)
                + ((i64::from(value.0) * i64::from(self.cell)) >> FRACTION_BITS) as i32
        };
        (scale(x, self.left), scale(y, self.top))
    }
}

/// Sets a pixel of the view if it lies inside it.
fn plot_in_view<S: Screen + ?Sized>(screen: &mut S, x: i32, y: i32, colour: u8) {
    if (0..WIDTH as i32).contains(&x) && (0..i32::from(VIEW_HEIGHT)).contains(&y) {
        screen.put_pixel(x as u16, y as u16, colour);
    }
}

/// How long the player's facing line is, in cells.
const FACING_LINE_CELLS: i32 = 2;

/// Draws the automap over the whole view (rows 0..[`VIEW_HEIGHT`]): the background, each seen
/// cell as a square (walls, doors and open floor in their colours), and the player as a
/// square marker with a line towards where `camera` faces. `is_door(x, y)` says which cells
/// hold a door (the grid has them empty).
pub fn draw_automap<S: Screen + ?Sized>(
    screen: &mut S,
    map: &Map,
    seen: &Seen,
    camera: &Camera,
    colours: &HudColours,
    is_door: impl Fn(u8, u8) -> bool,
) {
    screen.fill_rows(0, VIEW_HEIGHT, colours.map_background);
    let layout = AutomapLayout::for_map(map);
    let cell = layout.cell;
    for y in 0..map.height() {
        for x in 0..map.width() {
            if !seen.is_seen(x as i32, y as i32) {
                continue;
            }
            let colour = if is_door(x as u8, y as u8) {
                colours.map_door
            } else if map.is_wall(x as i32, y as i32) {
                colours.map_wall
            } else {
                colours.map_floor
            };
            let left = layout.left + x as u16 * cell;
            let top = layout.top + y as u16 * cell;
            // Open cells leave a one-pixel gap so the grid reads, when cells are big enough.
            let inset = if colour == colours.map_floor && cell >= 4 {
                1
            } else {
                0
            };
            for column in left..left + cell - inset {
                screen.fill_column(column, top, top + cell - inset, colour);
            }
        }
    }
    let (px, py) = layout.point(camera.x, camera.y);
    let dir = camera.dir();
    let length = FACING_LINE_CELLS * i32::from(cell);
    // The facing line, one point per pixel of length, from the player's centre.
    for step in 0..=length {
        let along = Fixed::from_int(step);
        let x = px + along.mul(dir.x).floor();
        let y = py + along.mul(dir.y).floor();
        plot_in_view(screen, x, y, colours.map_player);
    }
    let radius = i32::from((cell / 2).max(1));
    for y in py - radius..=py + radius {
        for x in px - radius..=px + radius {
            plot_in_view(screen, x, y, colours.map_player);
        }
    }
}
