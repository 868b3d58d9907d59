//! Drawing a frame: the stages, in order, and the shape of the view.
//!
//! [`draw_frame`] clears the view to the map's ceiling and floor colours ([`clear`]) and then
//! casts one ray per screen column and draws the wall it meets ([`walls`]). The 3D view is
//! the top [`VIEW_HEIGHT`](crate::view::VIEW_HEIGHT) rows of the 320x200 frame; the rows below it belong to the status
//! bar, which the game draws itself: `draw_frame` never writes to them, so the bar need not
//! be redrawn every frame.
//!
//! [`draw_world`] draws a level in play: the same two stages with the rays cast among the
//! world's doors and push-wall, then the world's sprites ([`sprites`]) clipped against the
//! walls' depth buffer. Over all of it the game may draw the player's weapon
//! ([`weapon::draw_weapon`]), with no depth test.

pub mod automap;
pub mod clear;
pub mod sprites;
pub mod walls;
pub mod weapon;

use crate::camera::Camera;
use crate::fixed::Fixed;
use crate::map::Map;
use crate::raycast::NoObstacles;
use crate::screen::{FrameStage, Screen, WIDTH};
use crate::texture::{SpriteSource, TextureSource};
use crate::world::World;
use walls::DepthBuffer;

/// Draws the 3D view of `map` from `camera` into the top [`VIEW_HEIGHT`](crate::view::VIEW_HEIGHT) rows of `screen`.
pub fn draw_frame<S: Screen + ?Sized, T: TextureSource<Place = S::Place> + ?Sized>(
    screen: &mut S,
    map: &Map,
    camera: &Camera,
    textures: &T,
) {
    let mut depth = [Fixed::MAX; WIDTH];
    draw_frame_with_depth(screen, map, camera, textures, &mut depth);
}

/// Draws like [`draw_frame`] and also fills `depth` with each column's wall distance.
pub fn draw_frame_with_depth<S: Screen + ?Sized, T: TextureSource<Place = S::Place> + ?Sized>(
    screen: &mut S,
    map: &Map,
    camera: &Camera,
    textures: &T,
    depth: &mut DepthBuffer,
) {
    clear::draw_ceiling_and_floor(screen, map);
    *depth = walls::draw_walls(screen, map, &NoObstacles, camera, textures);
}

/// Draws the 3D view of `map` and `world` from `camera` into the top [`VIEW_HEIGHT`](crate::view::VIEW_HEIGHT) rows of
/// `screen`: ceiling and floor, walls and doors, then the world's sprites.
pub fn draw_world<
    S: Screen + ?Sized,
    T: TextureSource<Place = S::Place> + SpriteSource + ?Sized,
>(
    screen: &mut S,
    map: &Map,
    world: &World,
    camera: &Camera,
    textures: &T,
) {
    clear::draw_ceiling_and_floor(screen, map);
    let depth = walls::draw_walls(screen, map, world, camera, textures);
    screen.stage_done(FrameStage::Walls);
    sprites::draw_sprites(screen, camera, world.sprites(camera), &depth, textures);
    screen.stage_done(FrameStage::Sprites);
}
