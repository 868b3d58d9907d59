//! The wall stage's in-place path: a screen that draws some walls from where the textures
//! keep their columns (`Screen::wall_column_from`) and turns the others down must end with
//! the very frame a screen that is always handed copies gets.

mod core_support;

use core_support::{Pattern, ROOM, TestTextures, map_from_rows, vga_filled};
use magic_rays::camera::Camera;
use magic_rays::fixed::Fixed;
use magic_rays::mock_vga::MockVga;
use magic_rays::render;
use magic_rays::screen::Screen;
use magic_rays::texture::{TexelColumn, TextureSource, WallColumnId};
use magic_rays::trig::ANGLES;

/// Test textures that say where each wall column is: by its id.
struct Placed(TestTextures);

impl TextureSource for Placed {
    type Place = WallColumnId;

    fn wall_count(&self) -> u16 {
        self.0.wall_count()
    }

    fn wall_column(&self, index: u16, column: u8, shaded: bool, out: &mut TexelColumn) {
        self.0.wall_column(index, column, shaded, out);
    }

    fn wall_column_place(&self, column: WallColumnId) -> Option<WallColumnId> {
        Some(column)
    }
}

/// A mock VGA that draws walls of even half heights from the textures' places itself and
/// turns down the others, counting both.
struct PlacingScreen<'a> {
    vga: Box<MockVga>,
    textures: &'a TestTextures,
    drawn_in_place: usize,
    turned_down: usize,
}

impl Screen for PlacingScreen<'_> {
    type Place = WallColumnId;

    fn put_pixel(&mut self, x: u16, y: u16, colour: u8) {
        self.vga.put_pixel(x, y, colour);
    }

    fn wall_column_from(&mut self, x: u16, half: u16, place: WallColumnId) -> bool {
        if half % 2 == 1 {
            self.turned_down += 1;
            return false;
        }
        let mut texels = [0; 64];
        self.textures
            .wall_column(place.index(), place.column(), place.shaded(), &mut texels);
        self.vga.wall_column(x, half, &texels);
        self.drawn_in_place += 1;
        true
    }
}

#[test]
fn walls_drawn_in_place_or_from_copies_make_the_same_frame() {
    let map = map_from_rows(ROOM);
    let textures = TestTextures::new(Pattern::ColumnsAndRows, true);
    let placed = Placed(TestTextures::new(Pattern::ColumnsAndRows, true));
    let mut screen = PlacingScreen {
        vga: vga_filled(7),
        textures: &textures,
        drawn_in_place: 0,
        turned_down: 0,
    };
    let tiles = |eighths: i32| Fixed(eighths << 13);
    for (x, y) in [(9, 9), (44, 20), (70, 44), (20, 70)] {
        for angle in (0..ANGLES).step_by(293) {
            let camera = Camera::new(tiles(x), tiles(y), angle);
            let mut copies = vga_filled(7);
            render::draw_frame(&mut *copies, &map, &camera, &textures);
            render::draw_frame(&mut screen, &map, &camera, &placed);
            assert_eq!(
                screen.vga.hash(),
                copies.hash(),
                "camera at ({x}, {y}) eighths, angle {angle}"
            );
        }
    }
    assert!(screen.drawn_in_place > 1000, "{}", screen.drawn_in_place);
    assert!(screen.turned_down > 1000, "{}", screen.turned_down);
}
