//! Shared helpers of the core's host tests: procedural textures, inline maps and ways to
//! read a rendered column back.
//!
//! Each test file includes this module and uses a different part of it, hence the
//! `dead_code` allowance below.
#![allow(dead_code)]

use magic_rays::map::Map;
use magic_rays::mock_vga::MockVga;
use magic_rays::texture::TexelColumn;
use magic_rays::texture::{NoPlace, TextureSource};
use magic_rays::view::VIEW_HEIGHT;

/// The ceiling colour of test maps; no test texel or shaded texel uses it.
pub const CEILING: u8 = 0;
/// The floor colour of test maps; no test texel or shaded texel uses it.
pub const FLOOR: u8 = 250;
/// Added to a texel (1..=120) in the shaded version of shading test textures.
pub const SHADE_OFFSET: u8 = 128;

/// What a procedural test texture shows.
#[derive(Clone, Copy, Debug)]
pub enum Pattern {
    /// `1 + row`: every pixel tells the texture row it came from.
    Rows,
    /// Depends on the texture and the row, not the column: left-right symmetric.
    IndexAndRows,
    /// Depends on the texture, the column and the row half: shows any mirroring.
    ColumnsAndRows,
}

/// Procedural textures with texels in 1..=120 whose shaded columns, if they shade, add
/// [`SHADE_OFFSET`], so the floor, the ceiling, lit and shaded texels never collide.
pub struct TestTextures {
    pattern: Pattern,
    shades: bool,
}

impl TestTextures {
    /// Textures drawing `pattern`; with `shaded`, east and west faces are told apart.
    pub fn new(pattern: Pattern, shaded: bool) -> Self {
        Self {
            pattern,
            shades: shaded,
        }
    }

    /// The texel of texture `index` at (column, row).
    pub fn texel(&self, index: u16, column: u8, row: u8) -> u8 {
        let (index, column, row) = (u32::from(index), u32::from(column), u32::from(row));
        let value = match self.pattern {
            Pattern::Rows => row,
            Pattern::IndexAndRows => (index * 13 + row) % 120,
            Pattern::ColumnsAndRows => (index * 17 + column + 64 * (row / 32)) % 120,
        };
        1 + value as u8
    }
}

impl TextureSource for TestTextures {
    type Place = NoPlace;

    fn wall_count(&self) -> u16 {
        9
    }

    fn wall_column(&self, index: u16, column: u8, shaded: bool, out: &mut TexelColumn) {
        let offset = if shaded && self.shades {
            SHADE_OFFSET
        } else {
            0
        };
        for (row, texel) in out.iter_mut().enumerate() {
            *texel = self.texel(index, column, row as u8) + offset;
        }
    }
}

/// A map from text rows (`.` empty, a digit a wall), in the test colours.
pub fn map_from_rows(rows: &[&[u8]]) -> Map {
    let mut map = Map::empty(rows[0].len(), rows.len()).expect("a valid test map");
    for (y, row) in rows.iter().enumerate() {
        for (x, &c) in row.iter().enumerate() {
            if c.is_ascii_digit() {
                map.set(x, y, c - b'0');
            }
        }
    }
    map.floor = FLOOR;
    map.ceiling = CEILING;
    map
}

/// A fresh mock VGA on the heap, every pixel `colour`.
pub fn vga_filled(colour: u8) -> Box<MockVga> {
    let mut vga = Box::new(MockVga::new());
    vga.fill(colour);
    vga
}

/// The rows of the view in column `x` that show a wall (neither floor nor ceiling), as
/// `start..end`; panics if they are not one contiguous run with ceiling above and floor
/// below, which is how every column of a correct frame looks.
pub fn wall_rows(vga: &MockVga, x: u16) -> Option<(u16, u16)> {
    let mut wall: Option<(u16, u16)> = None;
    for y in 0..VIEW_HEIGHT {
        let colour = vga.pixel(x, y);
        let is_wall = colour != FLOOR && colour != CEILING;
        if is_wall {
            match &mut wall {
                None => wall = Some((y, y + 1)),
                Some((_, end)) if *end == y => *end = y + 1,
                Some(_) => panic!("column {x}: the wall is broken at row {y}"),
            }
        } else {
            let expected = if y < VIEW_HEIGHT / 2 { CEILING } else { FLOOR };
            assert_eq!(
                colour, expected,
                "column {x}, row {y}: floor or ceiling misplaced"
            );
        }
    }
    wall
}

/// A 12x12 room: a ring of wall 1 around open floor (the core's test scenes' room).
pub const ROOM: &[&[u8]] = magic_rays::scenes::ROOM;
