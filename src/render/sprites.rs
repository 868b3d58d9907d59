//! The sprite stage: billboards (objects, pickups, enemies) drawn over the walls.
//!
//! # Projection
//! A sprite stands at a point of the map and always faces the camera. Its position relative
//! to the eye, `r`, is written in the camera's own axes, `r = depth * dir + lateral * plane`,
//! by the inverse of the camera matrix `[dir plane]` (one division a frame, for the inverse
//! determinant): `depth` is then the perpendicular distance from the camera plane, the same
//! measure as the walls' depth buffer, and the sprite's centre lies on the ray of screen
//! position `c = lateral / depth`, that is at pixel `160 * (1 + c)`.
//!
//! A sprite is one tile wide and one tile high, like a wall: [`super::walls::wall_span`] of
//! its depth gives its rows and texture walk down the screen, and its width is
//! `160 / (0.66 * depth)` pixels (a tile across at that depth). Per sprite there are two
//! divisions: `1 / depth` here and the one inside `wall_span`; across the screen the texture
//! column grows by `0.264 * depth` texels a pixel, a multiplication.
//!
//! # Which sprites
//! A level holds up to 550 things, most of them out of sight. Before the division a sprite
//! costs, one that lies wholly beside the field of view (`|lateral| > depth + 1`: its
//! half-width of 0.76 tiles at depth 1 in plane units, with a margin) is passed over. Of the
//! rest at most [`MAX_SPRITES_DRAWN`] are drawn a frame: the nearest, should more be in view.
//!
//! # Clipping and order
//! Columns are clipped to the screen's edges, and column `x` is drawn only where the
//! sprite's depth is less than `depth[x]`, the wall distance that column saw: a sprite
//! behind a wall's edge is hidden exactly up to that edge, column by column, whatever the
//! heights. Sprites are drawn from the farthest to the nearest, so nearer ones cover
//! farther ones; transparent texels leave what is behind them: of each column only the rows
//! that show a run of opaque texels are drawn, each run as a texture column
//! ([`Screen::texture_column`], [`OpaqueRuns`]). Sprites are drawn with their own colours,
//! like the lit (north and south) faces of walls: there is no shading by distance anywhere.

use core::ops::Range;

use crate::camera::Camera;
use crate::fixed::{FRACTION_BITS, Fixed};
use crate::render::walls::{DepthBuffer, wall_span};
use crate::screen::{Screen, WIDTH};
use crate::texture::{OpaqueRuns, SpriteSource, TEXTURE_SIDE, TexelColumn};
use crate::view::WallSpan;

/// The most sprites one frame draws (Wolfenstein 3D drew 50); should more be in view, the
/// nearest are kept.
pub const MAX_SPRITES_DRAWN: usize = 80;

/// Sprites nearer than this depth (1/8 tile) are not drawn: they would be behind or in the
/// eye.
pub const MIN_SPRITE_DEPTH: Fixed = Fixed(1 << (FRACTION_BITS - 3));

/// Half a sprite's width in pixels at depth 1: half of `160 / 0.66`.
const HALF_WIDTH_AT_ONE: Fixed = Fixed::from_ratio(80 * 100, 66);

/// Texels per pixel across a sprite per tile of depth: `64 * 0.66 / 160`, with 32
/// fraction bits.
const U_STEP_PER_DEPTH: i64 = ((TEXTURE_SIDE as i64 * 66) << 32) / (160 * 100);

/// One sprite to draw: where it stands and which picture of the [`SpriteSource`] it shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SpriteView {
    /// East position of its centre, in tiles.
    pub x: Fixed,
    /// South position of its centre, in tiles.
    pub y: Fixed,
    /// The sprite's index in the source.
    pub index: u16,
}

/// Where a sprite falls on the screen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SpriteProjection {
    /// Perpendicular distance from the camera plane.
    pub depth: Fixed,
    /// The first screen column it covers (may be off screen, below 0).
    pub x_start: i32,
    /// One past the last screen column it covers (may be past 320).
    pub x_end: i32,
    /// Texture column position of the centre of column `x_start`, 16.16.
    pub u_start: i32,
    /// Texture columns per screen column, 16.16.
    pub u_step: i32,
}

/// The camera's frame for projecting sprites: its position, axes and the inverse of the
/// determinant of `[dir plane]` (16.16).
struct Projector {
    camera: Camera,
    dir: (i64, i64),
    plane: (i64, i64),
    inverse_determinant: i64,
}

impl Projector {
    fn new(camera: &Camera) -> Self {
        let dir = camera.dir();
        let plane = camera.plane();
        let dir = (i64::from(dir.x.0), i64::from(dir.y.0));
        let plane = (i64::from(plane.x.0), i64::from(plane.y.0));
        let determinant = (dir.0 * plane.1 - dir.1 * plane.0).max(1);
        Self {
            camera: *camera,
            dir,
            plane,
            inverse_determinant: (1i64 << 48) / determinant,
        }
    }

    /// Projects a sprite at (x, y); `None` if it is too near or behind the eye, or wholly
    /// beside the field of view.
    fn project(&self, x: Fixed, y: Fixed) -> Option<SpriteProjection> {
        let rx = i64::from((x - self.camera.x).0);
        let ry = i64::from((y - self.camera.y).0);
        let depth = ((self.plane.1 * rx - self.plane.0 * ry) >> 16) * self.inverse_determinant;
        let depth = depth >> 16;
        if depth < i64::from(MIN_SPRITE_DEPTH.0) || depth > i64::from(i32::MAX) {
            return None;
        }
        let lateral = ((self.dir.0 * ry - self.dir.1 * rx) >> 16) * self.inverse_determinant;
        let lateral = lateral >> 16;
        if lateral.abs() > depth + i64::from(Fixed::ONE.0) {
            return None;
        }
        let inverse_depth = (1i64 << 40) / depth;
        let half_screen = (WIDTH as i64 / 2) << FRACTION_BITS;
        let centre = half_screen + (((lateral * inverse_depth) >> 24) * (WIDTH as i64 / 2));
        let half_width = (i64::from(HALF_WIDTH_AT_ONE.0) * inverse_depth) >> 24;
        let left = centre - half_width;
        let right = centre + half_width;
        let first_column =
            |edge: i64| (edge - (1 << (FRACTION_BITS - 1)) + 0xFFFF) >> FRACTION_BITS;
        let x_start = first_column(left);
        let x_end = first_column(right);
        let u_step = (depth * U_STEP_PER_DEPTH) >> 32;
        let from_left = (x_start << FRACTION_BITS) + (1 << (FRACTION_BITS - 1)) - left;
        Some(SpriteProjection {
            depth: Fixed(depth as i32),
            x_start: x_start.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32,
            x_end: x_end.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32,
            u_start: ((from_left * u_step) >> FRACTION_BITS) as i32,
            u_step: u_step as i32,
        })
    }
}

/// Where a sprite at (x, y) falls on the screen seen from `camera`; `None` if it is nearer
/// than [`MIN_SPRITE_DEPTH`], behind the eye, or wholly beside the field of view.
pub fn project(camera: &Camera, x: Fixed, y: Fixed) -> Option<SpriteProjection> {
    Projector::new(camera).project(x, y)
}

/// Draws `sprites` seen from `camera`, farthest first, each column clipped against the
/// screen's edges and hidden where `depth` (the walls' distances) is not farther; of more
/// than [`MAX_SPRITES_DRAWN`] in view, the nearest.
#[optimize(speed)]
pub fn draw_sprites<S: Screen + ?Sized, T: SpriteSource + ?Sized>(
    screen: &mut S,
    camera: &Camera,
    sprites: impl IntoIterator<Item = SpriteView>,
    depth: &DepthBuffer,
    textures: &T,
) {
    let projector = Projector::new(camera);
    let unseen = SpriteProjection {
        depth: Fixed::ZERO,
        x_start: 0,
        x_end: 0,
        u_start: 0,
        u_step: 0,
    };
    // A world with no sprites at all (the bench's) does not pay for clearing the list's
    // places, about 0.9 kc a frame in DOS.
    let mut sprites = sprites.into_iter().peekable();
    if sprites.peek().is_none() {
        return;
    }
    let mut order = [(unseen, 0u16); MAX_SPRITES_DRAWN];
    let mut count = 0;
    for sprite in sprites {
        let Some(projection) = projector.project(sprite.x, sprite.y) else {
            continue;
        };
        if projection.x_end <= 0 || projection.x_start >= WIDTH as i32 {
            continue;
        }
        // Kept farthest first: a new sprite goes in before the first one nearer than it (so
        // equal depths keep the list's order); when the list is full the farthest gives way,
        // unless the new one is farther still.
        let place = order[..count]
            .iter()
            .position(|(kept, _)| kept.depth < projection.depth)
            .unwrap_or(count);
        if count < MAX_SPRITES_DRAWN {
            order.copy_within(place..count, place + 1);
            order[place] = (projection, sprite.index);
            count += 1;
        } else if place > 0 {
            order.copy_within(1..place, 0);
            order[place - 1] = (projection, sprite.index);
        }
    }
    for (projection, index) in order[..count].iter() {
        draw_sprite(screen, *index, projection, depth, textures);
    }
}

/// The rows of `span` that show the texels `first..end` of its texture column, and the walk's
/// `v` (16.16) at the first of them; an empty range if none does.
///
/// The span's walk stays inside the texture ([`wall_span`] starts it in `0..64` and never
/// reaches row 64), so `v` only grows and row `i` of the span shows texel `t` or a later one
/// exactly when `v_start + i * v_step >= t << 16`: the rows before texel `t` are the ceiling of
/// `((t << 16) - v_start) / v_step`, cut to the span's rows.
fn rows_showing(span: &WallSpan, first: u8, end: u8) -> (Range<u16>, u32) {
    let rows = u32::from(span.y_end - span.y_start);
    let rows_before = |texel: u8| {
        let row_start = u32::from(texel) << FRACTION_BITS;
        row_start
            .saturating_sub(span.v_start)
            .div_ceil(span.v_step)
            .min(rows) as u16
    };
    let (skipped, shown) = (rows_before(first), rows_before(end));
    let v = span.v_start + u32::from(skipped) * span.v_step;
    (span.y_start + skipped..span.y_start + shown, v)
}

/// Draws one projected sprite, column by column: of each screen column only the rows that
/// show opaque texels, a run of them at a time.
fn draw_sprite<S: Screen + ?Sized, T: SpriteSource + ?Sized>(
    screen: &mut S,
    index: u16,
    projection: &SpriteProjection,
    depth: &DepthBuffer,
    textures: &T,
) {
    let span = wall_span(projection.depth);
    if span.y_start >= span.y_end {
        return;
    }
    let first = projection.x_start.max(0);
    let end = projection.x_end.min(WIDTH as i32);
    let visible = |x: i32| projection.depth < depth[x as usize];
    let column_of = |u: i32| (u >> FRACTION_BITS).clamp(0, TEXTURE_SIDE as i32 - 1) as u8;
    // The texture column position (16.16) of column `x`'s centre: never negative (the
    // projection's `u_start` is not) and only growing, so a sum held at `i32::MAX` names the
    // same column (the last) as the exact one.
    let u_step = projection.u_step;
    let u_first =
        i64::from(projection.u_start) + i64::from(first - projection.x_start) * i64::from(u_step);
    let mut u = u_first.min(i64::from(i32::MAX)) as i32;
    let mut texels: TexelColumn = [0; TEXTURE_SIDE];
    let mut runs = OpaqueRuns::NONE;
    let mut loaded = None;
    for x in first..end {
        if visible(x) {
            let column = column_of(u);
            if loaded != Some(column) {
                textures.sprite_column_runs(index, column, &mut texels, &mut runs);
                loaded = Some(column);
            }
            for &[first, end] in runs.runs() {
                let (rows, v) = rows_showing(&span, first, end);
                if !rows.is_empty() {
                    screen.texture_column(x as u16, rows.start, rows.end, &texels, v, span.v_step);
                }
            }
        }
        u = u.saturating_add(u_step);
    }
}
