//! The HUD's art: an original 5x7 pixel font (with one row for descenders) for ASCII
//! 32..=127, four 16x16 status-bar icons, and the colours of every HUD element.
//!
//! The font is drawn here as bit patterns, one string per character: eight rows of five
//! cells, `#` for a pixel, separated by spaces. It is written as two 64x64 sheets of 8x8
//! cells, white on black: `hud/font_lo.png` holds characters 32..=95 (eight rows of eight),
//! `hud/font_hi.png` characters 96..=127 in its top four rows. The icons lie side by side in
//! the top row of `hud/icons.png`, drawn in palette colours on black, which is their
//! background: the packer turns black into transparency (so icons use the palette's darkest
//! grey, never pure black, for their own dark pixels). The sheets are 64x64 like every other
//! piece of art, so they go through the same checks.

use magic_rays::hud::{GLYPH_COUNT, GLYPH_HEIGHT, GLYPH_WIDTH, HudColours, ICON_SIDE, Icon};

use super::canvas::{Canvas, SIDE};
use crate::palette::{Extra, Ramp, ramp};

/// Every glyph from ASCII 32 to 127, in order: 8 rows of 5 cells, `#` set.
pub const GLYPHS: [&str; GLYPH_COUNT] = [
    "..... ..... ..... ..... ..... ..... ..... .....", // space
    "..#.. ..#.. ..#.. ..#.. ..#.. ..... ..#.. .....", // !
    ".#.#. .#.#. .#.#. ..... ..... ..... ..... .....", // "
    ".#.#. .#.#. ##### .#.#. ##### .#.#. .#.#. .....", // #
    "..#.. .#### #.#.. .###. ..#.# ####. ..#.. .....", // $
    "##... ##..# ...#. ..#.. .#... #..## ...## .....", // %
    ".##.. #..#. #.#.. .#... #.#.# #..#. .##.# .....", // &
    "..#.. ..#.. .#... ..... ..... ..... ..... .....", // '
    "...#. ..#.. .#... .#... .#... ..#.. ...#. .....", // (
    ".#... ..#.. ...#. ...#. ...#. ..#.. .#... .....", // )
    "..... ..#.. #.#.# .###. #.#.# ..#.. ..... .....", // *
    "..... ..#.. ..#.. ##### ..#.. ..#.. ..... .....", // +
    "..... ..... ..... ..... ..... .##.. ..#.. .#...", // ,
    "..... ..... ..... ##### ..... ..... ..... .....", // -
    "..... ..... ..... ..... ..... .##.. .##.. .....", // .
    "..... ....# ...#. ..#.. .#... #.... ..... .....", // /
    ".###. #...# #..## #.#.# ##..# #...# .###. .....", // 0
    "..#.. .##.. ..#.. ..#.. ..#.. ..#.. .###. .....", // 1
    ".###. #...# ....# ...#. ..#.. .#... ##### .....", // 2
    "##### ...#. ..#.. ...#. ....# #...# .###. .....", // 3
    "...#. ..##. .#.#. #..#. ##### ...#. ...#. .....", // 4
    "##### #.... ####. ....# ....# #...# .###. .....", // 5
    "..##. .#... #.... ####. #...# #...# .###. .....", // 6
    "##### ....# ...#. ..#.. .#... .#... .#... .....", // 7
    ".###. #...# #...# .###. #...# #...# .###. .....", // 8
    ".###. #...# #...# .#### ....# ...#. .##.. .....", // 9
    "..... .##.. .##.. ..... .##.. .##.. ..... .....", // :
    "..... .##.. .##.. ..... .##.. ..#.. .#... .....", // ;
    "...#. ..#.. .#... #.... .#... ..#.. ...#. .....", // <
    "..... ..... ##### ..... ##### ..... ..... .....", // =
    ".#... ..#.. ...#. ....# ...#. ..#.. .#... .....", // >
    ".###. #...# ....# ...#. ..#.. ..... ..#.. .....", // ?
    ".###. #...# ....# .##.# #.#.# #.#.# .###. .....", // @
    ".###. #...# #...# ##### #...# #...# #...# .....", // A
    "####. #...# #...# ####. #...# #...# ####. .....", // B
    ".###. #...# #.... #.... #.... #...# .###. .....", // C
    "###.. #..#. #...# #...# #...# #..#. ###.. .....", // D
    "##### #.... #.... ####. #.... #.... ##### .....", // E
    "##### #.... #.... ####. #.... #.... #.... .....", // F
    ".###. #...# #.... #.### #...# #...# .#### .....", // G
    "#...# #...# #...# ##### #...# #...# #...# .....", // H
    ".###. ..#.. ..#.. ..#.. ..#.. ..#.. .###. .....", // I
    "..### ...#. ...#. ...#. ...#. #..#. .##.. .....", // J
    "#...# #..#. #.#.. ##... #.#.. #..#. #...# .....", // K
    "#.... #.... #.... #.... #.... #.... ##### .....", // L
    "#...# ##.## #.#.# #.#.# #...# #...# #...# .....", // M
    "#...# #...# ##..# #.#.# #..## #...# #...# .....", // N
    ".###. #...# #...# #...# #...# #...# .###. .....", // O
    "####. #...# #...# ####. #.... #.... #.... .....", // P
    ".###. #...# #...# #...# #.#.# #..#. .##.# .....", // Q
    "####. #...# #...# ####. #.#.. #..#. #...# .....", // R
    ".#### #.... #.... .###. ....# ....# ####. .....", // S
    "##### ..#.. ..#.. ..#.. ..#.. ..#.. ..#.. .....", // T
    "#...# #...# #...# #...# #...# #...# .###. .....", // U
    "#...# #...# #...# #...# #...# .#.#. ..#.. .....", // V
    "#...# #...# #...# #.#.# #.#.# #.#.# .#.#. .....", // W
    "#...# #...# .#.#. ..#.. .#.#. #...# #...# .....", // X
    "#...# #...# .#.#. ..#.. ..#.. ..#.. ..#.. .....", // Y
    "##### ....# ...#. ..#.. .#... #.... ##### .....", // Z
    ".###. .#... .#... .#... .#... .#... .###. .....", // [
    "..... #.... .#... ..#.. ...#. ....# ..... .....", // backslash
    ".###. ...#. ...#. ...#. ...#. ...#. .###. .....", // ]
    "..#.. .#.#. #...# ..... ..... ..... ..... .....", // ^
    "..... ..... ..... ..... ..... ..... ..... #####", // _
    ".#... ..#.. ...#. ..... ..... ..... ..... .....", // `
    "..... ..... .###. ....# .#### #...# .#### .....", // a
    "#.... #.... ####. #...# #...# #...# ####. .....", // b
    "..... ..... .###. #.... #.... #...# .###. .....", // c
    "....# ....# .#### #...# #...# #...# .#### .....", // d
    "..... ..... .###. #...# ##### #.... .###. .....", // e
    "..##. .#..# .#... ###.. .#... .#... .#... .....", // f
    "..... ..... .#### #...# #...# .#### ....# .###.", // g
    "#.... #.... #.##. ##..# #...# #...# #...# .....", // h
    "..#.. ..... .##.. ..#.. ..#.. ..#.. .###. .....", // i
    "...#. ..... ..##. ...#. ...#. ...#. #..#. .##..", // j
    "#.... #.... #..#. #.#.. ##... #.#.. #..#. .....", // k
    ".##.. ..#.. ..#.. ..#.. ..#.. ..#.. .###. .....", // l
    "..... ..... ##.#. #.#.# #.#.# #.#.# #...# .....", // m
    "..... ..... #.##. ##..# #...# #...# #...# .....", // n
    "..... ..... .###. #...# #...# #...# .###. .....", // o
    "..... ..... ####. #...# #...# ####. #.... #....", // p
    "..... ..... .#### #...# #...# .#### ....# ....#", // q
    "..... ..... #.##. ##..# #.... #.... #.... .....", // r
    "..... ..... .#### #.... .###. ....# ####. .....", // s
    ".#... .#... ###.. .#... .#... .#..# ..##. .....", // t
    "..... ..... #...# #...# #...# #..## .##.# .....", // u
    "..... ..... #...# #...# #...# .#.#. ..#.. .....", // v
    "..... ..... #...# #...# #.#.# #.#.# .#.#. .....", // w
    "..... ..... #...# .#.#. ..#.. .#.#. #...# .....", // x
    "..... ..... #...# #...# #...# .#### ....# .###.", // y
    "..... ..... ##### ...#. ..#.. .#... ##### .....", // z
    "...#. ..#.. ..#.. .#... ..#.. ..#.. ...#. .....", // {
    "..#.. ..#.. ..#.. ..#.. ..#.. ..#.. ..#.. .....", // |
    ".#... ..#.. ..#.. ...#. ..#.. ..#.. .#... .....", // }
    "..... ..... .#... #.#.# ...#. ..... ..... .....", // ~
    "##### ##### ##### ##### ##### ##### ##### .....", // 127: a solid block (cursor)
];

/// The font as the pack stores it: for each glyph, 8 row bytes, bit 7 the leftmost pixel.
pub fn glyph_rows() -> [[u8; GLYPH_HEIGHT as usize]; GLYPH_COUNT] {
    let mut font = [[0u8; GLYPH_HEIGHT as usize]; GLYPH_COUNT];
    for (rows, pattern) in font.iter_mut().zip(GLYPHS) {
        for (row, cells) in rows.iter_mut().zip(pattern.split(' ')) {
            for (column, cell) in cells.bytes().enumerate() {
                if cell == b'#' {
                    *row |= 0x80 >> column;
                }
            }
        }
    }
    font
}

/// The palette index of a set font pixel on the sheets.
pub const INK: u8 = Extra::White.index();
/// The palette index of the sheets' background (and of icon pixels that are not drawn).
pub const BACKGROUND: u8 = 0;
/// Glyph cells per row of a font sheet.
pub const SHEET_COLUMNS: usize = 8;
/// Glyphs on one font sheet (eight rows of eight cells).
pub const GLYPHS_PER_SHEET: usize = SHEET_COLUMNS * SHEET_COLUMNS;
/// Side of a glyph's cell on a sheet.
pub const CELL: i32 = 8;

/// Font sheet `sheet` (0: characters 32..=95, 1: 96..=127).
pub fn font_sheet(sheet: usize) -> Canvas {
    let mut canvas = Canvas::filled(BACKGROUND);
    let font = glyph_rows();
    let first = sheet * GLYPHS_PER_SHEET;
    for (number, rows) in font.iter().enumerate().skip(first).take(GLYPHS_PER_SHEET) {
        let cell = number - first;
        let left = (cell % SHEET_COLUMNS) as i32 * CELL;
        let top = (cell / SHEET_COLUMNS) as i32 * CELL;
        for (y, &bits) in rows.iter().enumerate() {
            for x in 0..i32::from(GLYPH_WIDTH) {
                if bits & (0x80 >> x) != 0 {
                    canvas.set(left + x, top + y as i32, INK);
                }
            }
        }
    }
    canvas
}

/// Where `icon` lies on the icon sheet: its top-left corner.
pub const fn icon_origin(icon: Icon) -> (i32, i32) {
    (icon as i32 * ICON_SIDE as i32, 0)
}

/// The icon sheet: the four status-bar icons side by side in its top row, on black.
pub fn icon_sheet() -> Canvas {
    let mut canvas = Canvas::filled(BACKGROUND);
    for icon in Icon::ALL {
        let (left, top) = icon_origin(icon);
        let mut pen = |x: i32, y: i32, index: u8| canvas.set(left + x, top + y, index);
        match icon {
            Icon::Health => draw_health(&mut pen),
            Icon::GoldKey => draw_key(&mut pen, Ramp::Gold),
            Icon::SilverKey => draw_key(&mut pen, Ramp::Steel),
            Icon::Treasure => draw_cup(&mut pen),
        }
    }
    debug_assert!(SIDE >= Icon::COUNT as i32 * ICON_SIDE as i32);
    canvas
}

/// Fills the rectangle `x0..x1` by `y0..y1` of an icon.
fn rect(pen: &mut impl FnMut(i32, i32, u8), x0: i32, y0: i32, x1: i32, y1: i32, index: u8) {
    for y in y0..y1 {
        for x in x0..x1 {
            pen(x, y, index);
        }
    }
}

/// A first-aid kit: a white box with a red cross, a dark rim and a handle.
fn draw_health(pen: &mut impl FnMut(i32, i32, u8)) {
    let rim = ramp(Ramp::Grey, 2);
    rect(pen, 5, 1, 11, 4, rim);
    rect(pen, 7, 2, 9, 4, BACKGROUND);
    rect(pen, 1, 3, 15, 15, rim);
    rect(pen, 2, 4, 14, 14, ramp(Ramp::Grey, 14));
    rect(pen, 2, 13, 14, 14, ramp(Ramp::Grey, 10));
    rect(pen, 7, 5, 9, 13, Extra::BrightRed.index());
    rect(pen, 4, 8, 12, 10, Extra::BrightRed.index());
}

/// A key: a ring bow, a shank and two teeth, in a metal ramp lit from the top left.
fn draw_key(pen: &mut impl FnMut(i32, i32, u8), metal: Ramp) {
    let dark = ramp(metal, 4);
    let body = ramp(metal, 10);
    let light = ramp(metal, 14);
    // The bow: a ring of radius about 4 around (5, 5), with a hole.
    for y in 0..11 {
        for x in 0..11 {
            let distance = (x - 5) * (x - 5) + (y - 5) * (y - 5);
            if distance <= 25 {
                let colour = if distance <= 4 {
                    BACKGROUND
                } else if x + y < 8 {
                    light
                } else if distance >= 17 && x + y > 11 {
                    dark
                } else {
                    body
                };
                pen(x + 1, y + 1, colour);
            }
        }
    }
    // The shank, from the bow to the right edge, and the teeth below it.
    rect(pen, 11, 5, 15, 8, body);
    rect(pen, 11, 5, 15, 6, light);
    rect(pen, 11, 7, 15, 8, dark);
    rect(pen, 12, 8, 13, 11, body);
    rect(pen, 14, 8, 15, 12, body);
}

/// A treasure cup: a gold bowl on a stem and foot, with a gem.
fn draw_cup(pen: &mut impl FnMut(i32, i32, u8)) {
    let dark = ramp(Ramp::Gold, 5);
    let body = ramp(Ramp::Gold, 11);
    let light = ramp(Ramp::Gold, 15);
    for y in 1..8 {
        // The bowl narrows towards its bottom: half-width 6 at the rim, 3 at row 7.
        let half = 6 - (y - 1) / 2;
        for x in 8 - half..8 + half {
            let colour = if x < 8 - half + 2 {
                light
            } else if x >= 8 + half - 2 {
                dark
            } else {
                body
            };
            pen(x, y, colour);
        }
    }
    rect(pen, 2, 1, 14, 2, light);
    pen(7, 4, Extra::BrightRed.index());
    pen(8, 4, Extra::BrightRed.index());
    rect(pen, 7, 8, 9, 12, body);
    rect(pen, 7, 8, 8, 12, light);
    rect(pen, 4, 12, 12, 14, body);
    rect(pen, 3, 14, 13, 15, dark);
}

/// The colours of every HUD element, in the game's palette.
pub const fn hud_colours() -> HudColours {
    HudColours {
        bar: ramp(Ramp::Steel, 5),
        bar_light: ramp(Ramp::Steel, 9),
        bar_dark: ramp(Ramp::Steel, 1),
        panel: ramp(Ramp::Steel, 3),
        text: Extra::White.index(),
        text_shadow: BACKGROUND,
        label: ramp(Ramp::Steel, 12),
        message: Extra::Yellow.index(),
        map_background: ramp(Ramp::Grey, 1),
        map_floor: ramp(Ramp::Grey, 5),
        map_wall: ramp(Ramp::Stone, 11),
        map_door: Extra::Cyan.index(),
        map_player: Extra::BrightGreen.index(),
        damage: Extra::DarkRed.index(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_glyph_is_eight_rows_of_five_cells() {
        for (number, pattern) in GLYPHS.iter().enumerate() {
            let rows: Vec<&str> = pattern.split(' ').collect();
            assert_eq!(rows.len(), 8, "glyph {}", number + 32);
            for row in rows {
                assert_eq!(row.len(), 5, "glyph {}", number + 32);
                assert!(row.bytes().all(|cell| cell == b'#' || cell == b'.'));
            }
        }
    }

    #[test]
    fn glyphs_are_distinct_and_only_space_is_empty() {
        let font = glyph_rows();
        for (i, a) in font.iter().enumerate() {
            assert_eq!(a.iter().all(|&row| row == 0), i == 0, "glyph {}", i + 32);
            for b in &font[i + 1..] {
                assert_ne!(a, b, "glyph {} has a twin", i + 32);
            }
        }
    }

    #[test]
    fn every_icon_draws_something() {
        // Black is the background, so an icon's pixel is drawn exactly where the sheet is
        // not black; each icon must draw something.
        let sheet = icon_sheet();
        for icon in Icon::ALL {
            let (left, top) = icon_origin(icon);
            let drawn = (0..16)
                .flat_map(|y| (0..16).map(move |x| (x, y)))
                .filter(|&(x, y)| sheet.get(left + x, top + y) != Some(BACKGROUND))
                .count();
            assert!(drawn > 40, "{icon:?} draws only {drawn} pixels");
        }
    }
}
