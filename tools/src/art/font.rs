//! The HUD's art: an original 5x7 pixel font (with one row for descenders) for ASCII
//! 32..=127, fourteen 16x16 status-bar icons (the keys, the player's face in eight states
//! of health, the four weapons), and the colours of every HUD element.
//!
//! The font is drawn here as bit patterns, one string per character: eight rows of five
//! cells, `#` for a pixel, separated by spaces. It is written as two 64x64 sheets of 8x8
//! cells, white on black: `hud/font_lo.png` holds characters 32..=95 (eight rows of eight),
//! `hud/font_hi.png` characters 96..=127 in its top four rows. The icons lie in
//! [`Icon`] order, four to a row, on `hud/icons.png`, drawn in palette colours on black, which is their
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

/// Icons per row of the icon sheet.
const ICONS_PER_ROW: i32 = SIDE / ICON_SIDE as i32;

/// Where `icon` lies on the icon sheet: its top-left corner (four icons a row, in [`Icon`]
/// order).
pub const fn icon_origin(icon: Icon) -> (i32, i32) {
    let number = icon as i32;
    let side = ICON_SIDE as i32;
    (number % ICONS_PER_ROW * side, number / ICONS_PER_ROW * side)
}

/// The icon sheet: the status-bar icons in rows of four, on black.
pub fn icon_sheet() -> Canvas {
    let mut canvas = Canvas::filled(BACKGROUND);
    for icon in Icon::ALL {
        let (left, top) = icon_origin(icon);
        let mut pen = |x: i32, y: i32, index: u8| canvas.set(left + x, top + y, index);
        match icon {
            Icon::GoldKey => draw_key(&mut pen, Ramp::Gold),
            Icon::SilverKey => draw_key(&mut pen, Ramp::Steel),
            Icon::FaceDead => draw_face(&mut pen, None),
            Icon::Knife => draw_knife(&mut pen),
            Icon::Pistol => draw_pistol(&mut pen),
            Icon::MachineGun => draw_machine_gun(&mut pen),
            Icon::ChainGun => draw_chain_gun(&mut pen),
            face => {
                let band = Icon::FACES.iter().position(|&each| each == face);
                draw_face(&mut pen, band);
            }
        }
    }
    debug_assert!(Icon::COUNT as i32 <= ICONS_PER_ROW * ICONS_PER_ROW);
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

/// The player's face, looking out of the bar: `band` 0 (unhurt) to 6 (near death) of
/// [`Icon::FACES`], each showing more harm than the one before; `None` dead (grey, eyes
/// crossed out, mouth slack).
fn draw_face(pen: &mut impl FnMut(i32, i32, u8), band: Option<usize>) {
    let hurt = band.unwrap_or(7);
    let skin_step = match band {
        None => 0,
        Some(band) => 10 - (band as u8 / 2),
    };
    let skin = if band.is_none() {
        ramp(Ramp::Grey, 9)
    } else {
        ramp(Ramp::Flesh, skin_step)
    };
    let shadow = if band.is_none() {
        ramp(Ramp::Grey, 6)
    } else {
        ramp(Ramp::Flesh, skin_step - 3)
    };
    let hair = ramp(Ramp::Tan, 7);
    let blood = ramp(Ramp::Red, 7);
    let dark = ramp(Ramp::Grey, 2);
    // The head: rows of the oval, widest at the cheekbones, and the ears.
    for (y, (x0, x1)) in [
        (2, (5, 11)),
        (3, (4, 12)),
        (4, (3, 13)),
        (5, (3, 13)),
        (6, (3, 13)),
        (7, (3, 13)),
        (8, (3, 13)),
        (9, (3, 13)),
        (10, (3, 13)),
        (11, (4, 12)),
        (12, (4, 12)),
        (13, (5, 11)),
        (14, (6, 10)),
    ] {
        rect(pen, x0, y, x1, y + 1, skin);
    }
    rect(pen, 2, 7, 3, 10, shadow);
    rect(pen, 13, 7, 14, 10, shadow);
    rect(pen, 10, 11, 12, 13, shadow);
    // Hair, and the brows.
    rect(pen, 5, 1, 11, 2, hair);
    rect(pen, 3, 2, 13, 4, hair);
    rect(pen, 3, 4, 4, 6, hair);
    rect(pen, 12, 4, 13, 6, hair);
    rect(pen, 4, 5, 7, 6, hair);
    rect(pen, 9, 5, 12, 6, hair);
    // Eyes: white with a blue iris, shut when hurt badly; crossed out when dead.
    for (left, shut_from) in [(4, 5), (9, 6)] {
        if band.is_none() {
            pen(left, 6, dark);
            pen(left + 2, 6, dark);
            pen(left + 1, 7, dark);
            pen(left, 8, dark);
            pen(left + 2, 8, dark);
        } else if hurt >= shut_from {
            rect(pen, left, 7, left + 3, 8, shadow);
        } else {
            rect(pen, left, 7, left + 3, 8, ramp(Ramp::Grey, 14));
            pen(left + 1, 7, ramp(Ramp::Blue, 7));
        }
    }
    // Nose and mouth: a smile when unhurt, a line, then gritted teeth, then slack.
    rect(pen, 7, 8, 9, 10, shadow);
    match hurt {
        0 => {
            rect(pen, 6, 12, 10, 13, ramp(Ramp::Red, 9));
            pen(5, 11, ramp(Ramp::Red, 9));
            pen(10, 11, ramp(Ramp::Red, 9));
        }
        1..=2 => rect(pen, 6, 12, 10, 13, ramp(Ramp::Red, 7)),
        3..=5 => {
            rect(pen, 6, 11, 10, 13, dark);
            rect(pen, 7, 11, 9, 12, ramp(Ramp::Grey, 13));
        }
        _ => rect(pen, 6, 11, 10, 13, dark),
    }
    // The harm, growing band by band: a scratch, a bruise, blood from the brow, a cut lip,
    // more blood down the face.
    if hurt >= 1 {
        pen(11, 9, blood);
        pen(12, 10, blood);
    }
    if hurt >= 2 {
        rect(pen, 4, 8, 6, 10, ramp(Ramp::Purple, 5));
    }
    if hurt >= 3 {
        rect(pen, 6, 3, 8, 5, blood);
        pen(6, 5, blood);
    }
    if hurt >= 4 {
        pen(6, 13, blood);
        pen(6, 14, blood);
    }
    if hurt >= 5 {
        rect(pen, 3, 4, 5, 7, blood);
        rect(pen, 11, 11, 12, 14, blood);
    }
    if hurt >= 6 {
        rect(pen, 8, 2, 10, 5, blood);
        rect(pen, 3, 9, 4, 12, blood);
    }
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

/// A steel part of a weapon icon: the rectangle, its top row lit and its bottom row dark.
fn steel(pen: &mut impl FnMut(i32, i32, u8), x0: i32, y0: i32, x1: i32, y1: i32) {
    rect(pen, x0, y0, x1, y1, ramp(Ramp::Steel, 7));
    rect(pen, x0, y0, x1, y0 + 1, ramp(Ramp::Steel, 11));
    if y1 - y0 > 1 {
        rect(pen, x0, y1 - 1, x1, y1, ramp(Ramp::Steel, 3));
    }
}

/// The knife in profile, point to the right: a blade, a brass guard and a wooden grip.
fn draw_knife(pen: &mut impl FnMut(i32, i32, u8)) {
    rect(pen, 6, 6, 14, 9, ramp(Ramp::Grey, 12));
    rect(pen, 6, 6, 14, 7, ramp(Ramp::Grey, 15));
    rect(pen, 6, 8, 15, 9, ramp(Ramp::Grey, 8));
    pen(14, 7, ramp(Ramp::Grey, 12));
    pen(15, 8, ramp(Ramp::Grey, 12));
    rect(pen, 5, 4, 6, 11, ramp(Ramp::Gold, 10));
    rect(pen, 1, 6, 5, 9, ramp(Ramp::Brown, 7));
    rect(pen, 1, 8, 5, 9, ramp(Ramp::Brown, 4));
}

/// The pistol in profile, muzzle to the right.
fn draw_pistol(pen: &mut impl FnMut(i32, i32, u8)) {
    steel(pen, 3, 4, 15, 8);
    rect(pen, 13, 3, 14, 4, ramp(Ramp::Steel, 5));
    for y in 8..14 {
        let left = 4 - (y - 8) / 3;
        rect(pen, left, y, left + 4, y + 1, ramp(Ramp::Brown, 6));
    }
    rect(pen, 8, 8, 11, 9, ramp(Ramp::Steel, 4));
    rect(pen, 10, 9, 11, 11, ramp(Ramp::Steel, 4));
    rect(pen, 8, 10, 10, 11, ramp(Ramp::Steel, 4));
}

/// The machine gun in profile: stock struts, receiver, barrel, grip and magazine.
fn draw_machine_gun(pen: &mut impl FnMut(i32, i32, u8)) {
    steel(pen, 3, 5, 12, 8);
    steel(pen, 12, 6, 16, 7);
    rect(pen, 0, 5, 1, 10, ramp(Ramp::Steel, 5));
    rect(pen, 1, 6, 3, 7, ramp(Ramp::Steel, 5));
    rect(pen, 1, 9, 3, 10, ramp(Ramp::Steel, 5));
    rect(pen, 3, 8, 4, 10, ramp(Ramp::Steel, 5));
    rect(pen, 4, 8, 6, 12, ramp(Ramp::Brown, 6));
    rect(pen, 8, 8, 10, 15, ramp(Ramp::Steel, 4));
    rect(pen, 8, 8, 9, 15, ramp(Ramp::Steel, 6));
}

/// The chain gun in profile: a deep body with a handle and a bundle of barrels.
fn draw_chain_gun(pen: &mut impl FnMut(i32, i32, u8)) {
    for (y, step) in [(5, 11), (7, 8), (9, 6)] {
        rect(pen, 9, y, 16, y + 2, ramp(Ramp::Steel, step));
    }
    rect(pen, 11, 4, 12, 12, ramp(Ramp::Steel, 3));
    rect(pen, 14, 4, 15, 12, ramp(Ramp::Steel, 3));
    steel(pen, 1, 4, 10, 12);
    rect(pen, 2, 2, 8, 3, ramp(Ramp::Steel, 5));
    rect(pen, 2, 3, 3, 4, ramp(Ramp::Steel, 5));
    rect(pen, 7, 3, 8, 4, ramp(Ramp::Steel, 5));
    rect(pen, 3, 12, 6, 15, ramp(Ramp::Brown, 6));
    rect(pen, 6, 12, 9, 14, ramp(Ramp::Moss, 6));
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
