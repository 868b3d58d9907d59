//! The head-up display: text in the pack's bitmap font, the status bar, a message line and a
//! frame-rate counter.
//!
//! Everything is drawn through [`Screen::fill_block`] (columns of one colour), so the HUD
//! needs nothing from the platform beyond what the 3D view already uses. The art (a 6x8 font
//! for ASCII 32..=127, fourteen 16x16 icons and the colours of every HUD element) comes from
//! the pack's `HUD ` section, copied into a [`HudArt`] of under 5 KiB so drawing never reads
//! far memory. The colours are named roles ([`HudColours`]) chosen by the tools, so the core
//! holds no palette indices of its own.
//!
//! The status bar fills rows [`STATUS_TOP`]..200, below the 3D view, with panels from left to
//! right: level, score, lives, the player's face (by health, [`Icon::face`]), health, ammo,
//! the weapon in hand ([`Icon::weapon`]) and the keys held. Face and weapon are icons drawn
//! at twice their size. The frame-rate counter, when switched on, takes the level panel's
//! place ([`FPS_PANEL`]). The game redraws the bar only when something on it changes;
//! [`draw_fps`] redraws just the frame-rate panel.

use crate::pack::{ByteSource, Pack, PackError, TAG_HUD};
use crate::screen::{HEIGHT, Screen, WIDTH};
use crate::view::VIEW_HEIGHT;

/// The first character the font has: space.
pub const FIRST_GLYPH: u8 = 32;
/// How many glyphs the font has: ASCII 32..=127 (127 is a solid block, used as a cursor).
pub const GLYPH_COUNT: usize = 96;
/// Rows of a glyph.
pub const GLYPH_HEIGHT: u16 = 8;
/// Pixels a glyph may use, from the left: bits 7 down to 3 of each row byte.
pub const GLYPH_WIDTH: u16 = 5;
/// How far the pen moves after each character: the glyph and one blank column.
pub const GLYPH_ADVANCE: u16 = GLYPH_WIDTH + 1;
/// The bits of a glyph row byte that lie outside [`GLYPH_WIDTH`]; a pack's font leaves them 0.
pub const GLYPH_UNUSED_BITS: u8 = 0xFF >> GLYPH_WIDTH;
/// Side of an icon in pixels.
pub const ICON_SIDE: u16 = 16;
/// Bytes of one icon: row by row, one palette index a pixel.
pub const ICON_BYTES: usize = (ICON_SIDE * ICON_SIDE) as usize;
/// The palette index an icon uses for "no pixel".
pub const ICON_TRANSPARENT: u8 = 255;
/// The first row of the status bar.
pub const STATUS_TOP: u16 = VIEW_HEIGHT;

/// The status bar's icons, in the order the pack stores them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Icon {
    /// The gold key.
    GoldKey,
    /// The silver key.
    SilverKey,
    /// The player's face at health 86..=100 (the first of [`Icon::FACES`]).
    FaceUnhurt,
    /// The face at health 72..=85: a scratch.
    FaceScratched,
    /// The face at health 58..=71: a bruise, a cut.
    FaceBruised,
    /// The face at health 43..=57: bleeding.
    FaceBleeding,
    /// The face at health 29..=42: badly hurt.
    FaceBadlyHurt,
    /// The face at health 15..=28: battered, one eye shut.
    FaceBattered,
    /// The face at health 1..=14: barely standing.
    FaceNearDeath,
    /// The face at health 0.
    FaceDead,
    /// The knife (weapon 0).
    Knife,
    /// The pistol (weapon 1).
    Pistol,
    /// The machine gun (weapon 2).
    MachineGun,
    /// The chain gun (weapon 3).
    ChainGun,
}

impl Icon {
    /// How many icons there are.
    pub const COUNT: usize = 14;
    /// Every icon, in pack order.
    pub const ALL: [Icon; Icon::COUNT] = [
        Icon::GoldKey,
        Icon::SilverKey,
        Icon::FaceUnhurt,
        Icon::FaceScratched,
        Icon::FaceBruised,
        Icon::FaceBleeding,
        Icon::FaceBadlyHurt,
        Icon::FaceBattered,
        Icon::FaceNearDeath,
        Icon::FaceDead,
        Icon::Knife,
        Icon::Pistol,
        Icon::MachineGun,
        Icon::ChainGun,
    ];
    /// The faces of the living player, from unhurt to near death: seven bands of health.
    pub const FACES: [Icon; 7] = [
        Icon::FaceUnhurt,
        Icon::FaceScratched,
        Icon::FaceBruised,
        Icon::FaceBleeding,
        Icon::FaceBadlyHurt,
        Icon::FaceBattered,
        Icon::FaceNearDeath,
    ];
    /// The weapons, in the order of the weapon numbers (`things::WEAPON_COUNT` of them).
    pub const WEAPONS: [Icon; 4] = [Icon::Knife, Icon::Pistol, Icon::MachineGun, Icon::ChainGun];

    /// The face for `health` (percent; above 100 counts as 100): [`Icon::FaceDead`] at 0,
    /// otherwise band `(100 - health) * 7 / 100` of [`Icon::FACES`], seven bands of about
    /// 14 points each from 100 down to 1.
    pub const fn face(health: u8) -> Icon {
        if health == 0 {
            return Icon::FaceDead;
        }
        let health = if health > 100 { 100 } else { health };
        Icon::FACES[(100 - health as usize) * Icon::FACES.len() / 100]
    }

    /// The icon of weapon `weapon` (0 knife .. 3 chain gun; higher numbers show the chain
    /// gun).
    pub const fn weapon(weapon: u8) -> Icon {
        let last = Icon::WEAPONS.len() - 1;
        let index = weapon as usize;
        Icon::WEAPONS[if index > last { last } else { index }]
    }
}

/// The palette indices of every HUD element, as the tools chose them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct HudColours {
    /// The status bar's background.
    pub bar: u8,
    /// The bar's lit edges (top and left of raised parts).
    pub bar_light: u8,
    /// The bar's shadowed edges.
    pub bar_dark: u8,
    /// The inside of a recessed panel of the bar.
    pub panel: u8,
    /// Values: numbers on the bar, the frame rate.
    pub text: u8,
    /// The shadow under text drawn over the view.
    pub text_shadow: u8,
    /// Small labels above the values ("LEVEL", "SCORE", ...).
    pub label: u8,
    /// The message line over the view.
    pub message: u8,
    /// The automap's background (cells not seen).
    pub map_background: u8,
    /// A seen open cell on the automap.
    pub map_floor: u8,
    /// A seen wall cell on the automap.
    pub map_wall: u8,
    /// A seen door on the automap.
    pub map_door: u8,
    /// The player's marker and facing line on the automap.
    pub map_player: u8,
    /// The red the view turns when the player is killed.
    pub damage: u8,
}

/// Bytes of [`HudColours`] in a pack: one a role, then zeros up to 16.
pub const HUD_COLOUR_BYTES: usize = 16;
/// How many colour roles [`HudColours`] has.
const COLOUR_ROLES: usize = 14;

impl HudColours {
    /// The pack's bytes: the roles in field order, then zeros.
    pub const fn to_bytes(&self) -> [u8; HUD_COLOUR_BYTES] {
        [
            self.bar,
            self.bar_light,
            self.bar_dark,
            self.panel,
            self.text,
            self.text_shadow,
            self.label,
            self.message,
            self.map_background,
            self.map_floor,
            self.map_wall,
            self.map_door,
            self.map_player,
            self.damage,
            0,
            0,
        ]
    }

    /// The colours from a pack's bytes; `None` unless the reserved bytes are zero.
    pub fn from_bytes(bytes: &[u8; HUD_COLOUR_BYTES]) -> Option<Self> {
        if bytes[COLOUR_ROLES..].iter().any(|&byte| byte != 0) {
            return None;
        }
        Some(Self {
            bar: bytes[0],
            bar_light: bytes[1],
            bar_dark: bytes[2],
            panel: bytes[3],
            text: bytes[4],
            text_shadow: bytes[5],
            label: bytes[6],
            message: bytes[7],
            map_background: bytes[8],
            map_floor: bytes[9],
            map_wall: bytes[10],
            map_door: bytes[11],
            map_player: bytes[12],
            damage: bytes[13],
        })
    }
}

/// The HUD's art in near memory (4368 bytes), filled by [`crate::pack::Pack::load_hud`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HudArt {
    /// The font: for each character from [`FIRST_GLYPH`], 8 rows top to bottom, bit 7 the
    /// leftmost pixel.
    pub font: [[u8; GLYPH_HEIGHT as usize]; GLYPH_COUNT],
    /// The icons in [`Icon`] order, row by row; [`ICON_TRANSPARENT`] where nothing is drawn.
    pub icons: [[u8; ICON_BYTES]; Icon::COUNT],
    /// The colours of every HUD element.
    pub colours: HudColours,
}

impl Default for HudArt {
    fn default() -> Self {
        Self::new()
    }
}

/// Bytes of the font in the `HUD ` section.
pub const HUD_FONT_LEN: u32 = (GLYPH_COUNT * GLYPH_HEIGHT as usize) as u32;
/// Bytes of the icons in the `HUD ` section.
pub const HUD_ICONS_LEN: u32 = (Icon::COUNT * ICON_BYTES) as u32;
/// Bytes of the `HUD ` section: font, icons, colours.
pub const HUD_LEN: u32 = HUD_FONT_LEN + HUD_ICONS_LEN + HUD_COLOUR_BYTES as u32;

/// The `HUD ` section is read here, by the module that knows what its bytes mean; the pack
/// only finds the section.
impl<S: ByteSource + ?Sized> Pack<S> {
    /// Copies the HUD's font, icons and colours (`HUD `) into `out`; on an error `out` may
    /// be partly filled.
    pub fn load_hud(&self, out: &mut HudArt) -> Result<(), PackError> {
        let section = self.fixed_section(TAG_HUD, HUD_LEN)?;
        let bad = PackError::BadSection(TAG_HUD);
        for (glyph, rows) in out.font.iter_mut().enumerate() {
            self.read_section(section, glyph as u32 * rows.len() as u32, rows)?;
        }
        if out
            .font
            .iter()
            .flatten()
            .any(|&row| row & GLYPH_UNUSED_BITS != 0)
        {
            return Err(bad);
        }
        for (icon, pixels) in out.icons.iter_mut().enumerate() {
            let offset = HUD_FONT_LEN + icon as u32 * pixels.len() as u32;
            self.read_section(section, offset, pixels)?;
        }
        let mut colours = [0u8; HUD_COLOUR_BYTES];
        self.read_section(section, HUD_FONT_LEN + HUD_ICONS_LEN, &mut colours)?;
        out.colours = HudColours::from_bytes(&colours).ok_or(bad)?;
        Ok(())
    }
}

impl HudArt {
    /// Blank art (no glyph pixels, transparent icons, every colour 0), to be loaded into.
    pub const fn new() -> Self {
        Self {
            font: [[0; GLYPH_HEIGHT as usize]; GLYPH_COUNT],
            icons: [[ICON_TRANSPARENT; ICON_BYTES]; Icon::COUNT],
            colours: HudColours {
                bar: 0,
                bar_light: 0,
                bar_dark: 0,
                panel: 0,
                text: 0,
                text_shadow: 0,
                label: 0,
                message: 0,
                map_background: 0,
                map_floor: 0,
                map_wall: 0,
                map_door: 0,
                map_player: 0,
                damage: 0,
            },
        }
    }

    /// The rows of the glyph for `character`; characters outside the font draw as `?`.
    pub fn glyph(&self, character: u8) -> &[u8; GLYPH_HEIGHT as usize] {
        let index = character.wrapping_sub(FIRST_GLYPH);
        let index = if usize::from(index) < GLYPH_COUNT {
            index
        } else {
            b'?' - FIRST_GLYPH
        };
        &self.font[usize::from(index)]
    }
}

/// Fills the rectangle `x0..x1` by `y0..y1`, clipped to the frame.
pub fn fill_rect<S: Screen + ?Sized>(
    screen: &mut S,
    x0: u16,
    y0: u16,
    x1: u16,
    y1: u16,
    colour: u8,
) {
    let (x1, y1) = (x1.min(WIDTH as u16), y1.min(HEIGHT as u16));
    if x0 < x1 && y0 < y1 {
        screen.fill_block(x0, x1, y0, y1, colour);
    }
}

/// Fills the pixels `y0..y1` of columns `x0..x1` with `colour`, clipped to the frame.
fn fill_clipped_block<S: Screen + ?Sized>(
    screen: &mut S,
    (x0, x1): (i32, i32),
    (y0, y1): (i32, i32),
    colour: u8,
) {
    let (x0, x1) = (x0.max(0), x1.min(WIDTH as i32));
    let (y0, y1) = (y0.max(0), y1.min(HEIGHT as i32));
    if x0 < x1 && y0 < y1 {
        screen.fill_block(x0 as u16, x1 as u16, y0 as u16, y1 as u16, colour);
    }
}

/// Draws `text` with its top-left corner at (`x`, `y`), each font pixel `scale` x `scale`
/// screen pixels, clipped to the frame. Returns the x just after the last character.
///
/// A glyph is drawn column by column, each run of set pixels in a column as one
/// [`Screen::fill_block`], `scale` screen columns wide: a display draws a run in a few
/// instructions a pixel (the DOS one a store for up to four columns), where a pixel at a
/// time costs it several times that.
pub fn draw_text<S: Screen + ?Sized>(
    screen: &mut S,
    art: &HudArt,
    x: i32,
    y: i32,
    text: &[u8],
    colour: u8,
    scale: u16,
) -> i32 {
    let scale = i32::from(scale.max(1));
    let rows = GLYPH_HEIGHT as usize;
    let mut pen = x;
    for &character in text {
        let glyph = art.glyph(character);
        for column in 0..GLYPH_WIDTH {
            let mask = 0x80 >> column;
            let left = pen + i32::from(column) * scale;
            let mut row = 0;
            while row < rows {
                if glyph[row] & mask == 0 {
                    row += 1;
                    continue;
                }
                let first = row;
                while row < rows && glyph[row] & mask != 0 {
                    row += 1;
                }
                let (top, bottom) = (y + first as i32 * scale, y + row as i32 * scale);
                fill_clipped_block(screen, (left, left + scale), (top, bottom), colour);
            }
        }
        pen += i32::from(GLYPH_ADVANCE) * scale;
    }
    pen
}

/// Draws `text` with a one-pixel shadow below and to the right, so it reads over the view.
pub fn draw_shadowed_text<S: Screen + ?Sized>(
    screen: &mut S,
    art: &HudArt,
    x: i32,
    y: i32,
    text: &[u8],
    colour: u8,
) -> i32 {
    draw_text(screen, art, x + 1, y + 1, text, art.colours.text_shadow, 1);
    draw_text(screen, art, x, y, text, colour, 1)
}

/// Draws `text` centred across the frame at row `y`, `scale` times the font's size, with a
/// shadow `scale` pixels below and to the right so it reads over any picture.
pub fn draw_centred_text<S: Screen + ?Sized>(
    screen: &mut S,
    art: &HudArt,
    y: i32,
    text: &[u8],
    scale: u16,
    colour: u8,
) {
    let x = (WIDTH as i32 - i32::from(text_width(text, scale))) / 2;
    let shadow = i32::from(scale);
    let shadow_colour = art.colours.text_shadow;
    draw_text(
        screen,
        art,
        x + shadow,
        y + shadow,
        text,
        shadow_colour,
        scale,
    );
    draw_text(screen, art, x, y, text, colour, scale);
}

/// The width in pixels of `text` drawn at `scale`, without the blank column after the last
/// character.
pub const fn text_width(text: &[u8], scale: u16) -> u16 {
    if text.is_empty() {
        return 0;
    }
    (text.len() as u16 * GLYPH_ADVANCE - 1) * scale
}

/// The row the message line is drawn on, near the top of the view.
pub const MESSAGE_Y: u16 = 4;

/// Draws a short message (such as `saved SHOT0001.BMP`) centred near the top of the view.
pub fn draw_message<S: Screen + ?Sized>(screen: &mut S, art: &HudArt, text: &[u8]) {
    let width = i32::from(text_width(text, 1));
    let x = (WIDTH as i32 - width) / 2;
    draw_shadowed_text(
        screen,
        art,
        x,
        i32::from(MESSAGE_Y),
        text,
        art.colours.message,
    );
}

/// Writes `value` in decimal into `buffer`, with leading zeros up to `min_digits` (at most
/// 10), and returns the digits.
pub fn decimal(value: u32, min_digits: usize, buffer: &mut [u8; 10]) -> &[u8] {
    let mut start = buffer.len();
    let mut rest = value;
    loop {
        start -= 1;
        buffer[start] = b'0' + (rest % 10) as u8;
        rest /= 10;
        if rest == 0 {
            break;
        }
    }
    let first = start.min(buffer.len() - min_digits.min(buffer.len()));
    buffer[first..start].fill(b'0');
    &buffer[first..]
}

/// What the status bar shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Status {
    /// The level number, 1-based.
    pub level: u8,
    /// The score, shown with six digits (at most [`MAX_SCORE`]).
    pub score: u32,
    /// Lives left, shown up to [`MAX_SHOWN`].
    pub lives: u8,
    /// Health in percent, 0..=100; it also chooses the face ([`Icon::face`]).
    pub health: u8,
    /// Rounds of ammunition, shown up to [`MAX_SHOWN`].
    pub ammo: u8,
    /// The weapon in hand: 0 knife, 1 pistol, 2 machine gun, 3 chain gun (the order of the
    /// `Weapon` sprites' frames).
    pub weapon: u8,
    /// Whether the player holds the gold key.
    pub gold_key: bool,
    /// Whether the player holds the silver key.
    pub silver_key: bool,
    /// Frames per second, when the counter is switched on (it takes the level's panel).
    pub fps: Option<u16>,
}

/// The largest score the bar shows; higher scores show as this.
pub const MAX_SCORE: u32 = 999_999;
/// The largest count of lives or ammunition the bar shows; more shows as this.
pub const MAX_SHOWN: u8 = 99;

/// A recessed panel of the bar: `x0..x1`, rows [`PANEL_TOP`]..[`PANEL_BOTTOM`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Panel {
    /// The first column.
    pub x0: u16,
    /// One past the last column.
    pub x1: u16,
}

/// The first row of every panel.
pub const PANEL_TOP: u16 = STATUS_TOP + 3;
/// One past the last row of every panel.
pub const PANEL_BOTTOM: u16 = HEIGHT as u16 - 3;
/// The panel of the level number.
pub const LEVEL_PANEL: Panel = Panel { x0: 2, x1: 35 };
/// The panel of the score.
pub const SCORE_PANEL: Panel = Panel { x0: 38, x1: 113 };
/// The panel of the lives left.
pub const LIVES_PANEL: Panel = Panel { x0: 116, x1: 149 };
/// The panel of the face: the icon at twice its size fills the inside of the panel.
pub const FACE_PANEL: Panel = Panel { x0: 152, x1: 186 };
/// The panel of the health.
pub const HEALTH_PANEL: Panel = Panel { x0: 189, x1: 228 };
/// The panel of the ammunition.
pub const AMMO_PANEL: Panel = Panel { x0: 231, x1: 258 };
/// The panel of the weapon in hand, its icon at twice its size like the face's.
pub const WEAPON_PANEL: Panel = Panel { x0: 261, x1: 295 };
/// The panel of the keys: the gold key's icon above the silver key's.
pub const KEYS_PANEL: Panel = Panel { x0: 298, x1: 318 };
/// The panel of the frame rate: the level's, which it replaces while the counter is on.
pub const FPS_PANEL: Panel = LEVEL_PANEL;

/// The row of a panel's label.
const LABEL_Y: u16 = PANEL_TOP + 3;
/// The top row of a panel's value.
const VALUE_Y: u16 = PANEL_TOP + 15;
/// Space between a panel's edge and its label and value.
const PANEL_MARGIN: u16 = 2;
/// How many times the face and the weapon are magnified.
const BIG_ICON_SCALE: u16 = 2;

/// Draws a panel's recessed box and its label; returns the x where contents start.
fn draw_panel<S: Screen + ?Sized>(screen: &mut S, art: &HudArt, panel: Panel, label: &[u8]) -> u16 {
    let colours = &art.colours;
    fill_rect(
        screen,
        panel.x0,
        PANEL_TOP,
        panel.x1,
        PANEL_BOTTOM,
        colours.panel,
    );
    // Recessed: shadow on the top and left edges, light on the bottom and right.
    fill_rect(
        screen,
        panel.x0,
        PANEL_TOP,
        panel.x1,
        PANEL_TOP + 1,
        colours.bar_dark,
    );
    fill_rect(
        screen,
        panel.x0,
        PANEL_TOP,
        panel.x0 + 1,
        PANEL_BOTTOM,
        colours.bar_dark,
    );
    fill_rect(
        screen,
        panel.x0,
        PANEL_BOTTOM - 1,
        panel.x1,
        PANEL_BOTTOM,
        colours.bar_light,
    );
    fill_rect(
        screen,
        panel.x1 - 1,
        PANEL_TOP,
        panel.x1,
        PANEL_BOTTOM,
        colours.bar_light,
    );
    let left = panel.x0 + PANEL_MARGIN;
    draw_text(
        screen,
        art,
        i32::from(left),
        i32::from(LABEL_Y),
        label,
        colours.label,
        1,
    );
    left
}

/// Draws `icon` with its top-left corner at (`x`, `y`), each icon pixel `scale` x `scale`
/// screen pixels, clipped to the frame; transparent pixels are skipped. Each run of one
/// colour down a column of the icon is drawn as one [`Screen::fill_block`], `scale` columns
/// wide.
pub fn draw_icon<S: Screen + ?Sized>(
    screen: &mut S,
    art: &HudArt,
    icon: Icon,
    x: u16,
    y: u16,
    scale: u16,
) {
    let pixels = &art.icons[icon as usize];
    let side = usize::from(ICON_SIDE);
    let scale = i32::from(scale.max(1));
    for column in 0..side {
        let left = i32::from(x) + column as i32 * scale;
        let mut row = 0;
        while row < side {
            let colour = pixels[row * side + column];
            let first = row;
            while row < side && pixels[row * side + column] == colour {
                row += 1;
            }
            if colour == ICON_TRANSPARENT {
                continue;
            }
            let top = i32::from(y) + first as i32 * scale;
            let bottom = i32::from(y) + row as i32 * scale;
            fill_clipped_block(screen, (left, left + scale), (top, bottom), colour);
        }
    }
}

/// Draws a panel with its label and a number at twice the font's size.
fn draw_number_panel<S: Screen + ?Sized>(
    screen: &mut S,
    art: &HudArt,
    panel: Panel,
    label: &[u8],
    value: u32,
    min_digits: usize,
) {
    let left = draw_panel(screen, art, panel, label);
    let mut digits = [0u8; 10];
    let text = decimal(value, min_digits, &mut digits);
    let (x, y) = (i32::from(left), i32::from(VALUE_Y));
    draw_text(screen, art, x, y, text, art.colours.text, 2);
}

/// Draws a panel without a label holding one icon at twice its size, filling the inside
/// of its recessed edges.
fn draw_big_icon_panel<S: Screen + ?Sized>(screen: &mut S, art: &HudArt, panel: Panel, icon: Icon) {
    draw_panel(screen, art, panel, b"");
    draw_icon(
        screen,
        art,
        icon,
        panel.x0 + 1,
        PANEL_TOP + 1,
        BIG_ICON_SCALE,
    );
}

/// Draws the whole status bar, rows [`STATUS_TOP`]..200, for `status`.
pub fn draw_status_bar<S: Screen + ?Sized>(screen: &mut S, status: &Status, art: &HudArt) {
    let colours = &art.colours;
    let bottom = HEIGHT as u16;
    fill_rect(screen, 0, STATUS_TOP, WIDTH as u16, bottom, colours.bar);
    fill_rect(
        screen,
        0,
        STATUS_TOP,
        WIDTH as u16,
        STATUS_TOP + 1,
        colours.bar_light,
    );
    fill_rect(
        screen,
        0,
        bottom - 1,
        WIDTH as u16,
        bottom,
        colours.bar_dark,
    );

    if status.fps.is_some() {
        draw_fps(screen, status.fps, art);
    } else {
        let level = u32::from(status.level);
        draw_number_panel(screen, art, LEVEL_PANEL, b"LEVEL", level, 1);
    }
    let score = status.score.min(MAX_SCORE);
    draw_number_panel(screen, art, SCORE_PANEL, b"SCORE", score, 6);
    let lives = u32::from(status.lives.min(MAX_SHOWN));
    draw_number_panel(screen, art, LIVES_PANEL, b"LIVES", lives, 1);
    draw_big_icon_panel(screen, art, FACE_PANEL, Icon::face(status.health));
    let health = u32::from(status.health.min(100));
    draw_number_panel(screen, art, HEALTH_PANEL, b"HEALTH", health, 1);
    let ammo = u32::from(status.ammo.min(MAX_SHOWN));
    draw_number_panel(screen, art, AMMO_PANEL, b"AMMO", ammo, 1);
    draw_big_icon_panel(screen, art, WEAPON_PANEL, Icon::weapon(status.weapon));

    draw_panel(screen, art, KEYS_PANEL, b"");
    let x = KEYS_PANEL.x0 + PANEL_MARGIN;
    for (held, icon, y) in [
        (status.gold_key, Icon::GoldKey, PANEL_TOP + 1),
        (
            status.silver_key,
            Icon::SilverKey,
            PANEL_TOP + 1 + ICON_SIDE,
        ),
    ] {
        if held {
            draw_icon(screen, art, icon, x, y, 1);
        } else {
            // An empty slot: a dark square where the key would be.
            fill_rect(
                screen,
                x + 3,
                y + 3,
                x + ICON_SIDE - 3,
                y + ICON_SIDE - 3,
                colours.bar_dark,
            );
        }
    }
}

/// Draws the frame-rate panel in the level panel's place: the rate when the counter is on,
/// an empty panel when off (the next whole bar puts the level back). Cheap enough to call
/// every frame without redrawing the rest of the bar.
pub fn draw_fps<S: Screen + ?Sized>(screen: &mut S, fps: Option<u16>, art: &HudArt) {
    let left = draw_panel(screen, art, FPS_PANEL, b"FPS");
    if let Some(fps) = fps {
        let mut digits = [0u8; 10];
        let text = decimal(u32::from(fps.min(999)), 1, &mut digits);
        let y = i32::from(VALUE_Y + 4);
        draw_text(screen, art, i32::from(left), y, text, art.colours.text, 1);
    }
}

/// Measures frames per second over about one second of timer tics.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FrameRate {
    frames: u32,
    tics: u32,
    rate: Option<u16>,
}

impl FrameRate {
    /// A counter that has seen no frames yet.
    pub const fn new() -> Self {
        Self {
            frames: 0,
            tics: 0,
            rate: None,
        }
    }

    /// Counts one frame that took `tics` timer tics of a clock running `tics_per_second`.
    /// Once a second or more has passed, the rate is updated (rounded to the nearest whole
    /// frame) and the count starts again. Returns whether the rate changed.
    pub fn frame(&mut self, tics: u32, tics_per_second: u32) -> bool {
        self.frames = self.frames.saturating_add(1);
        self.tics = self.tics.saturating_add(tics);
        if self.tics < tics_per_second {
            return false;
        }
        let rate = (u64::from(self.frames) * u64::from(tics_per_second) + u64::from(self.tics) / 2)
            / u64::from(self.tics);
        let rate = Some(rate.min(u64::from(u16::MAX)) as u16);
        self.frames = 0;
        self.tics = 0;
        let changed = rate != self.rate;
        self.rate = rate;
        changed
    }

    /// The last measured rate, or `None` before a full second has been seen.
    pub const fn rate(&self) -> Option<u16> {
        self.rate
    }
}
