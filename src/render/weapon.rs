//! The weapon stage: the player's weapon drawn over the finished view, last of all.
//!
//! The weapon is a 64x64 sprite (a frame of `things::SpriteKind::Weapon`) magnified
//! [`WEAPON_SCALE`] times, so it is [`WEAPON_SIDE`] pixels square, centred across the screen
//! with its bottom row on the view's last row: columns [`WEAPON_LEFT`]..`WEAPON_LEFT + 128`,
//! rows [`WEAPON_TOP`]..[`VIEW_HEIGHT`]. It lies wholly inside the view, so nothing is
//! clipped, and there is no depth test: the weapon covers walls and sprites alike. Only its
//! opaque texels are drawn, a run at a time, each run of each texture column as one
//! [`Screen::texture_column_pair`] for its two screen columns (the runs of
//! [`SpriteSource::sprite_column_runs`], as the sprite stage draws them), so a display draws
//! the weapon with the same fast column code as the sprites. The stage marks its end
//! ([`FrameStage::Weapon`]) for a screen that times its frames.

use crate::fixed::FRACTION_BITS;
use crate::screen::{FrameStage, Screen, WIDTH};
use crate::texture::{OpaqueRuns, SpriteSource, TEXTURE_SIDE, TexelColumn};
use crate::view::VIEW_HEIGHT;

/// How many screen pixels each texel of the weapon covers, across and down: two, which
/// [`Screen::texture_column_pair`] draws across.
pub const WEAPON_SCALE: u16 = 2;
/// The side of the weapon on the screen, in pixels.
pub const WEAPON_SIDE: u16 = TEXTURE_SIDE as u16 * WEAPON_SCALE;
/// The weapon's first screen column: centred across the screen.
pub const WEAPON_LEFT: u16 = (WIDTH as u16 - WEAPON_SIDE) / 2;
/// The weapon's first screen row: its bottom row is the view's last.
pub const WEAPON_TOP: u16 = VIEW_HEIGHT - WEAPON_SIDE;

/// The texture walk's step down a magnified column: one texel every [`WEAPON_SCALE`] rows,
/// in 16.16.
const V_STEP: u32 = (1 << FRACTION_BITS) / WEAPON_SCALE as u32;

/// Draws sprite `sprite` of `textures` as the player's weapon over the view (placed as the
/// module documentation says), its transparent texels leaving the view as it was. A sprite
/// that does not exist draws nothing.
pub fn draw_weapon<S: Screen + ?Sized, T: SpriteSource + ?Sized>(
    screen: &mut S,
    textures: &T,
    sprite: u16,
) {
    let mut texels: TexelColumn = [0; TEXTURE_SIDE];
    let mut runs = OpaqueRuns::NONE;
    for column in 0..TEXTURE_SIDE as u8 {
        textures.sprite_column_runs(sprite, column, &mut texels, &mut runs);
        let left = WEAPON_LEFT + u16::from(column) * WEAPON_SCALE;
        for &[first, end] in runs.runs() {
            let top = WEAPON_TOP + u16::from(first) * WEAPON_SCALE;
            let bottom = WEAPON_TOP + u16::from(end) * WEAPON_SCALE;
            let v = u32::from(first) << FRACTION_BITS;
            screen.texture_column_pair(left, top, bottom, &texels, v, V_STEP);
        }
    }
    screen.stage_done(FrameStage::Weapon);
}
