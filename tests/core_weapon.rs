//! The weapon stage against the mock VGA: the weapon's opaque texels land magnified twice at
//! the bottom centre of the view, transparent ones leave the view alone, nothing outside the
//! weapon's square changes, it is drawn as column runs, and the stage marks its end. The
//! default pack's weapon frames all draw inside the view, standing on its last row.

use magic_rays::mock_vga::MockVga;
use magic_rays::pack::{Pack, PackTextures};
use magic_rays::render::weapon::{WEAPON_LEFT, WEAPON_SIDE, WEAPON_TOP, draw_weapon};
use magic_rays::screen::{FrameStage, HEIGHT, Screen, WIDTH};
use magic_rays::texture::{NoPlace, SpriteSource, TRANSPARENT, TexelColumn};
use magic_rays::things::{SpriteKind, WEAPON_COUNT, WEAPON_FRAMES, weapon_frame};
use magic_rays::view::VIEW_HEIGHT;
use magic_rays_tools::packer;

/// The colour the frame is filled with before the weapon is drawn.
const BACKGROUND: u8 = 0x5a;

/// Sprite 3: texel (column, row) is `column + row` + 1 where `(column / 4 + row / 4)` is
/// even, transparent elsewhere (a checkerboard of 4x4 blocks, several runs a column); every
/// other sprite is fully transparent.
struct TestSprites;

/// The texel of sprite 3 at (column, row).
fn checker_texel(column: u8, row: u8) -> u8 {
    if (column / 4 + row / 4).is_multiple_of(2) {
        column + row + 1
    } else {
        TRANSPARENT
    }
}

impl SpriteSource for TestSprites {
    fn sprite_column(&self, index: u16, column: u8, out: &mut TexelColumn) {
        for (row, texel) in out.iter_mut().enumerate() {
            *texel = if index == 3 {
                checker_texel(column, row as u8)
            } else {
                TRANSPARENT
            };
        }
    }
}

/// A mock VGA that also counts its texture columns and records the stages marked.
struct Recording {
    vga: Box<MockVga>,
    texture_columns: usize,
    stages: Vec<FrameStage>,
}

impl Recording {
    fn new() -> Self {
        let mut vga = Box::new(MockVga::new());
        vga.fill(BACKGROUND);
        Self {
            vga,
            texture_columns: 0,
            stages: Vec::new(),
        }
    }
}

impl Screen for Recording {
    type Place = NoPlace;

    fn stage_done(&mut self, stage: FrameStage) {
        self.stages.push(stage);
    }

    fn put_pixel(&mut self, x: u16, y: u16, colour: u8) {
        self.vga.put_pixel(x, y, colour);
    }

    fn texture_column(
        &mut self,
        x: u16,
        y_start: u16,
        y_end: u16,
        texels: &TexelColumn,
        v: u32,
        v_step: u32,
    ) {
        self.texture_columns += 1;
        self.vga
            .texture_column(x, y_start, y_end, texels, v, v_step);
    }
}

#[test]
fn the_weapon_sits_at_the_bottom_centre_of_the_view_at_twice_its_size() {
    assert_eq!(WEAPON_SIDE, 128);
    assert_eq!(WEAPON_TOP + WEAPON_SIDE, VIEW_HEIGHT);
    assert_eq!(WEAPON_LEFT * 2 + WEAPON_SIDE, WIDTH as u16);
}

#[test]
fn opaque_texels_land_magnified_and_transparent_ones_leave_the_view_alone() {
    let mut screen = Recording::new();
    draw_weapon(&mut screen, &TestSprites, 3);
    let mut drawn = 0;
    for y in 0..HEIGHT as u16 {
        for x in 0..WIDTH as u16 {
            let inside = (WEAPON_LEFT..WEAPON_LEFT + WEAPON_SIDE).contains(&x)
                && (WEAPON_TOP..WEAPON_TOP + WEAPON_SIDE).contains(&y);
            let texel = if inside {
                let column = ((x - WEAPON_LEFT) / 2) as u8;
                let row = ((y - WEAPON_TOP) / 2) as u8;
                checker_texel(column, row)
            } else {
                TRANSPARENT
            };
            let expected = if texel == TRANSPARENT {
                BACKGROUND
            } else {
                drawn += 1;
                texel
            };
            assert_eq!(screen.vga.pixel(x, y), expected, "({x}, {y})");
        }
    }
    // Half the texels are opaque, each four pixels.
    assert_eq!(drawn, 64 * 64 / 2 * 4);
    // Each texture column has 8 runs of opaque texels, each drawn down two screen columns.
    assert_eq!(screen.texture_columns, 64 * 8 * 2);
    assert_eq!(screen.stages, [FrameStage::Weapon]);
}

#[test]
fn a_transparent_or_missing_sprite_draws_nothing() {
    for sprite in [0, 4, u16::MAX] {
        let mut screen = Recording::new();
        draw_weapon(&mut screen, &TestSprites, sprite);
        assert!(
            screen.vga.pixels.iter().all(|&p| p == BACKGROUND),
            "{sprite}"
        );
        assert_eq!(screen.texture_columns, 0);
        assert_eq!(screen.stages, [FrameStage::Weapon]);
    }
}

#[test]
fn every_weapon_frame_of_the_default_pack_stands_on_the_views_last_row() {
    let bytes = packer::default_pack_bytes().expect("the default pack builds");
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let textures = PackTextures::new(&pack).unwrap();
    let (first, frames) = pack.sprite_frames(SpriteKind::Weapon).unwrap();
    assert_eq!(frames, WEAPON_COUNT * WEAPON_FRAMES);
    let mut pictures = Vec::new();
    for weapon in 0..WEAPON_COUNT {
        for frame in 0..WEAPON_FRAMES {
            let mut screen = Recording::new();
            draw_weapon(&mut screen, &textures, first + weapon_frame(weapon, frame));
            let changed = |y: u16| (0..WIDTH as u16).any(|x| screen.vga.pixel(x, y) != BACKGROUND);
            assert!(changed(VIEW_HEIGHT - 1), "weapon {weapon} frame {frame}");
            assert!(!(0..WEAPON_TOP).any(changed));
            assert!(!(VIEW_HEIGHT..HEIGHT as u16).any(changed));
            pictures.push(screen.vga.pixels);
        }
    }
    // Twenty different pictures.
    for (i, a) in pictures.iter().enumerate() {
        assert!(
            pictures[i + 1..].iter().all(|b| a != b),
            "frame {i} has a twin"
        );
    }
}
