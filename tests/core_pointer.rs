//! The menus' mouse pointer on the host: the driver's motion added up two mickeys a pixel
//! (slow motion too), held inside the menu's panel at every edge, and the arrow drawn at
//! its place in the text's colours, never outside the panel (which the menu redraws whole
//! each frame, so the arrow can leave no mark).

use magic_rays::hud::HudArt;
use magic_rays::menu::{Menu, MenuAction, MenuInput, PANEL_X, PANEL_Y, Page};
use magic_rays::mock_vga::MockVga;
use magic_rays::pointer::{MICKEYS_PER_PIXEL, Pointer};

/// A colour no drawing here uses: what the screen holds where nothing was drawn.
const UNTOUCHED: u8 = 250;

#[test]
fn motion_moves_the_pointer_two_mickeys_a_pixel_and_single_mickeys_add_up() {
    let start = Pointer::CENTRE;
    assert_eq!(start.place(), (160, 100));
    assert_eq!(start.moved(20, -10).place(), (170, 95));
    let mut slow = start;
    for _ in 0..7 {
        slow = slow.moved(1, 1);
    }
    assert_eq!(slow.place(), (163, 103), "seven single mickeys: 3.5 pixels");
    assert_eq!(MICKEYS_PER_PIXEL, 2);
}

#[test]
fn the_pointer_stays_inside_the_panel_at_every_edge() {
    let far = i16::MAX;
    let start = Pointer::CENTRE;
    assert_eq!(start.moved(-far, -far).place(), (PANEL_X.0, PANEL_Y.0));
    assert_eq!(
        start.moved(far, far).place(),
        (PANEL_X.1 - 1, PANEL_Y.1 - 1)
    );
    // Back from an edge at once: what was pushed past it is not kept.
    let back = start.moved(-far, 0).moved(10, 0);
    assert_eq!(back.place(), (PANEL_X.0 + 5, 100));
}

fn art() -> HudArt {
    let mut art = HudArt::new();
    art.colours.text = 15;
    art.colours.text_shadow = 16;
    art
}

fn drawn(pointer: Pointer) -> Box<MockVga> {
    let mut vga = Box::new(MockVga::new());
    vga.fill(UNTOUCHED);
    pointer.draw(&mut *vga, &art().colours);
    vga
}

#[test]
fn the_arrow_is_drawn_at_the_pointer_in_the_text_colours() {
    let pointer = Pointer::CENTRE.moved(-40, 30);
    let (x, y) = pointer.place();
    let vga = drawn(pointer);
    assert_eq!(vga.pixel(x, y), 16, "the tip, in the outline's colour");
    assert_eq!(vga.pixel(x + 1, y + 3), 15, "the inside, in the text's");
    assert_eq!(vga.pixel(x - 1, y), UNTOUCHED, "nothing left of the tip");
    assert_eq!(vga.pixel(x, y - 1), UNTOUCHED, "nothing above it");
    let mut touched = Vec::new();
    for row in 0..200 {
        for column in 0..320 {
            if vga.pixel(column, row) != UNTOUCHED {
                touched.push((column, row));
            }
        }
    }
    assert!(touched.len() > 20, "an arrow, not a dot: {touched:?}");
    assert!(
        touched
            .iter()
            .all(|&(c, r)| (x..x + 8).contains(&c) && (y..y + 10).contains(&r)),
        "{touched:?}"
    );
}

#[test]
fn at_the_panels_corner_the_arrow_is_cut_at_its_edges() {
    let corner = Pointer::CENTRE.moved(i16::MAX, i16::MAX);
    let vga = drawn(corner);
    assert_eq!(vga.pixel(PANEL_X.1 - 1, PANEL_Y.1 - 1), 16, "the tip");
    for row in 0..200u16 {
        for column in 0..320u16 {
            let outside = column >= PANEL_X.1 || row >= PANEL_Y.1;
            if outside {
                assert_eq!(vga.pixel(column, row), UNTOUCHED, "({column}, {row})");
            }
        }
    }
}

#[test]
fn the_pointers_place_chooses_the_item_under_it() {
    // The main menu's first item (New game) from the centre: up 65 pixels, then a click.
    let pointer = Pointer::CENTRE.moved(0, -130);
    let (x, y) = pointer.place();
    let mut menu = Menu::new(magic_rays::config::Options::DEFAULT, false);
    let action = menu.handle(MenuInput::Pointer { x, y, click: true });
    assert_eq!(action, MenuAction::Nothing);
    assert_eq!(menu.page(), Page::Difficulty);
}
