//! The level grid: at most 64x64 cells, 0 empty and 1..=N a wall drawn with texture N.
//!
//! Cell (x, y) covers `[x, x+1) x [y, y+1)` in tile units; x grows east, y grows south. A map
//! need not be closed: everything outside the grid is open space, and the ray caster stops at
//! the grid's edge or at its maximum distance.

/// The largest width or height of a map, in cells.
pub const MAX_SIDE: usize = 64;
/// The value of an empty cell.
pub const EMPTY: u8 = 0;

/// Where the player starts: a cell and a facing in fine angle steps (see [`crate::trig`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Start {
    /// Start cell, column.
    pub x: u8,
    /// Start cell, row.
    pub y: u8,
    /// Facing, in fine angle steps (0 east, a quarter turn south).
    pub angle: u16,
}

/// A level's grid, its floor and ceiling colours and its start.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Map {
    width: u8,
    height: u8,
    cells: [u8; MAX_SIDE * MAX_SIDE],
    /// Palette index of the floor.
    pub floor: u8,
    /// Palette index of the ceiling.
    pub ceiling: u8,
    /// The player's start.
    pub start: Start,
}

/// Why a grid could not become a [`Map`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapError {
    /// Width or height is 0 or over [`MAX_SIDE`].
    BadSize,
    /// The cell slice does not hold exactly width x height cells.
    WrongCellCount,
}

impl Map {
    /// A map of `width` x `height` empty cells (both 1..=64).
    pub fn empty(width: usize, height: usize) -> Result<Self, MapError> {
        if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
            return Err(MapError::BadSize);
        }
        Ok(Self {
            width: width as u8,
            height: height as u8,
            cells: [EMPTY; MAX_SIDE * MAX_SIDE],
            floor: 0,
            ceiling: 0,
            start: Start::default(),
        })
    }

    /// Turns this map into `width` x `height` empty cells (both 1..=64) with default colours
    /// and start, in place: [`Map::empty`] without a 4 KiB temporary, for small stacks.
    /// On an error the map is left as it was.
    pub fn reset(&mut self, width: usize, height: usize) -> Result<(), MapError> {
        if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
            return Err(MapError::BadSize);
        }
        self.width = width as u8;
        self.height = height as u8;
        self.cells.fill(EMPTY);
        self.floor = 0;
        self.ceiling = 0;
        self.start = Start::default();
        Ok(())
    }

    /// A map from its cells, row by row (north first), `width` cells a row.
    pub fn from_cells(width: usize, height: usize, cells: &[u8]) -> Result<Self, MapError> {
        let mut map = Self::empty(width, height)?;
        if cells.len() != width * height {
            return Err(MapError::WrongCellCount);
        }
        for (y, row) in cells.chunks_exact(width).enumerate() {
            map.cells[y * MAX_SIDE..y * MAX_SIDE + width].copy_from_slice(row);
        }
        Ok(map)
    }

    /// Width in cells.
    pub const fn width(&self) -> usize {
        self.width as usize
    }

    /// Height in cells.
    pub const fn height(&self) -> usize {
        self.height as usize
    }

    /// How far apart two rows are in the cell store: a step south adds this to a cell's
    /// [`Map::index_of`], a step north subtracts it.
    pub const ROW: isize = MAX_SIDE as isize;

    /// Where cell (x, y) lies in the cell store, which is always [`MAX_SIDE`] x [`MAX_SIDE`]
    /// whatever the map's size: the ray caster walks these indices instead of coordinates.
    pub const fn index_of(x: usize, y: usize) -> usize {
        y * MAX_SIDE + x
    }

    /// The cell at a store index from [`Map::index_of`]: the hot path of the ray caster,
    /// without bounds checks against the map's size (the caller keeps inside it; an index
    /// past the store wraps around inside it rather than reading outside).
    #[inline]
    pub const fn cell_at_index(&self, index: usize) -> u8 {
        self.cells[index % (MAX_SIDE * MAX_SIDE)]
    }

    /// The cell at (x, y), or `None` outside the grid (open space).
    #[inline]
    pub fn cell(&self, x: i32, y: i32) -> Option<u8> {
        if x < 0 || y < 0 || x >= i32::from(self.width) || y >= i32::from(self.height) {
            return None;
        }
        Some(self.cells[y as usize * MAX_SIDE + x as usize])
    }

    /// Whether (x, y) is a wall. Outside the grid is not a wall.
    pub fn is_wall(&self, x: i32, y: i32) -> bool {
        self.cell(x, y).is_some_and(|cell| cell != EMPTY)
    }

    /// Sets the cell at (x, y); a cell outside the grid is ignored.
    pub fn set(&mut self, x: usize, y: usize, value: u8) {
        if x < self.width() && y < self.height() {
            self.cells[y * MAX_SIDE + x] = value;
        }
    }

    /// One row of cells, north to south.
    pub fn row(&self, y: usize) -> &[u8] {
        &self.cells[y * MAX_SIDE..y * MAX_SIDE + self.width()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_are_checked() {
        assert_eq!(Map::empty(0, 4), Err(MapError::BadSize));
        assert_eq!(Map::empty(65, 4), Err(MapError::BadSize));
        assert!(Map::empty(64, 64).is_ok());
        assert_eq!(
            Map::from_cells(2, 2, &[1, 0, 0]),
            Err(MapError::WrongCellCount)
        );
    }

    #[test]
    fn cells_read_back_and_outside_is_open() {
        let map = Map::from_cells(3, 2, &[1, 0, 2, 0, 3, 0]).unwrap();
        assert_eq!(map.cell(0, 0), Some(1));
        assert_eq!(map.cell(2, 0), Some(2));
        assert_eq!(map.cell(1, 1), Some(3));
        assert_eq!(map.cell(3, 0), None);
        assert_eq!(map.cell(-1, 0), None);
        assert!(map.is_wall(1, 1));
        assert!(!map.is_wall(1, 0));
        assert!(!map.is_wall(9, 9));
        assert_eq!(map.row(1), &[0, 3, 0]);
        assert_eq!(map.cell_at_index(Map::index_of(1, 1)), 3);
        assert_eq!(
            Map::index_of(2, 1).checked_add_signed(-Map::ROW),
            Some(Map::index_of(2, 0))
        );
    }
}
