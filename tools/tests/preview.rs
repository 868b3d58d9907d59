//! `tools render`: the preview of a map is the game's own frame of that map as a level, with
//! its doors, push-walls, props and guards, and a map without a start draws its walls alone.

mod common;

use std::path::{Path, PathBuf};

use magic_rays::camera::Camera;
use magic_rays::demo::Demo;
use magic_rays::game::Player;
use magic_rays::hud::{self, HudArt};
use magic_rays::map::Map;
use magic_rays::mock_vga::MockVga;
use magic_rays::pack::{Pack, PackTextures};
use magic_rays::render;
use magic_rays::screen::WIDTH;
use magic_rays::session::{Input, Session};
use magic_rays::things::{SpriteKind, weapon_frame};
use magic_rays::view::VIEW_HEIGHT;
use magic_rays_tools::{packer, preview};

use common::{fixture, scratch};

/// A corridor seen from its start (1.5, 2.5) facing east: a guard at x = 3 in front of a
/// closed door at x = 5 in a doorway, a barrel beside the way, and the far wall behind the
/// door.
const WITH_THINGS: &str = "\
name: Preview
1111111111
1111111111
1>.e.|...1
1..b.1...1
1111111111
";

/// The same corridor with neither the guard nor the door (the barrel and the doorway stay).
const WITHOUT_THEM: &str = "\
name: Preview
1111111111
1111111111
1>.......1
1..b.1...1
1111111111
";

/// The camera standing on the start, facing its way: where the game's first frame is seen.
const AT_START: &str = "1.5,2.5,0";

/// The rows of the view where the game writes `LEVEL 1` for the level's first two seconds
/// (`Session::draw`: twice the font's 8 rows at row 40, and a shadow two rows lower).
const LEVEL_NAME_ROWS: std::ops::Range<usize> = 40..58;

fn write_map(test: &str, name: &str, text: &str) -> PathBuf {
    let path = scratch(test).join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn render(map: &Path, camera: &str) -> Box<MockVga> {
    let camera = preview::parse_camera(camera).unwrap();
    preview::render_map_file(map, &camera)
        .unwrap_or_else(|error| panic!("{}: {error}", map.display()))
}

/// The default pack with `map` as its one level, as the preview packs it.
fn level_pack(map: &Path) -> Vec<u8> {
    let mut spec = packer::default_spec().unwrap();
    spec.levels = vec![map.to_path_buf()];
    spec.demo = None;
    packer::build_pack(&spec).unwrap()
}

/// The frame the game shows when level 1 of `pack` starts, as the DOS program's first frame
/// (and `/shot`) makes it: the level started, one frame of no tics, the session's view and
/// the status bar; with `camera`, the player is moved there before the frame is drawn.
fn game_frame(pack: &Pack<&[u8]>, camera: Option<Camera>) -> Box<MockVga> {
    let textures = PackTextures::new(pack).unwrap();
    let mut art = HudArt::new();
    pack.load_hud(&mut art).unwrap();
    let mut map = Map::empty(1, 1).unwrap();
    let mut session = Session::new(pack, &mut map).unwrap();
    session.start_game(pack, &mut map, 1).unwrap();
    let no_demo: Option<&Demo<&[u8]>> = None;
    session
        .frame(pack, &mut map, no_demo, &Input::default())
        .unwrap();
    if let Some(camera) = camera {
        session.game.player = Player {
            x: camera.x,
            y: camera.y,
            angle: camera.angle,
        };
    }
    let mut vga = Box::new(MockVga::new());
    vga.palette = preview::pack_palette(pack).unwrap();
    session.draw(&mut *vga, &map, &textures, &art);
    hud::draw_status_bar(&mut *vga, &session.status(), &art);
    vga
}

/// The rows in which two frames differ.
fn rows_that_differ(a: &MockVga, b: &MockVga) -> Vec<usize> {
    (0..a.pixels.len() / WIDTH)
        .filter(|&y| a.pixels[y * WIDTH..(y + 1) * WIDTH] != b.pixels[y * WIDTH..(y + 1) * WIDTH])
        .collect()
}

#[test]
fn a_door_and_a_guard_in_front_of_the_camera_show_in_the_preview() {
    let with = render(
        &write_map("preview_with", "with.map", WITH_THINGS),
        AT_START,
    );
    let without = render(
        &write_map("preview_without", "without.map", WITHOUT_THEM),
        AT_START,
    );
    let view = WIDTH * usize::from(VIEW_HEIGHT);
    let differing = with.pixels[..view]
        .iter()
        .zip(&without.pixels[..view])
        .filter(|(a, b)| a != b)
        .count();
    // The door fills the middle of the view where the far wall was, and the guard stands in
    // front of it: thousands of pixels, not a stray few.
    assert!(differing > 2000, "only {differing} view pixels differ");
    let centre = (WIDTH / 2) as u16;
    let horizon = VIEW_HEIGHT / 2;
    assert_ne!(
        with.pixel(centre, horizon),
        without.pixel(centre, horizon),
        "the middle of the view shows the guard, not the far wall"
    );
}

#[test]
fn the_preview_from_the_start_is_the_games_first_frame_of_the_level() {
    let map = write_map("preview_first_frame", "level.map", WITH_THINGS);
    let preview = render(&map, AT_START);
    let bytes = level_pack(&map);
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let game = game_frame(&pack, None);
    let differing = rows_that_differ(&preview, &game);
    assert!(
        differing.iter().all(|row| LEVEL_NAME_ROWS.contains(row)),
        "the preview and the game's frame differ outside the level's name, in rows {differing:?}"
    );
    assert!(preview.palette == game.palette, "the palettes differ");
}

#[test]
fn the_preview_from_elsewhere_is_the_games_frame_with_the_player_there() {
    // From the far end of the corridor, looking back west at the door's other side.
    let camera = "8.5,2.5,180";
    let map = write_map("preview_elsewhere", "level.map", WITH_THINGS);
    let preview = render(&map, camera);
    let bytes = level_pack(&map);
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let game = game_frame(&pack, Some(preview::parse_camera(camera).unwrap()));
    let differing = rows_that_differ(&preview, &game);
    assert!(
        differing.iter().all(|row| LEVEL_NAME_ROWS.contains(row)),
        "the preview and the game's frame differ outside the level's name, in rows {differing:?}"
    );
    // And the view is exactly what the renderer draws of the world the game loaded, with
    // the pistol, ready, over it.
    let textures = PackTextures::new(&pack).unwrap();
    let mut level = Map::empty(1, 1).unwrap();
    let session = Session::new(&pack, &mut level).unwrap();
    let mut view = Box::new(MockVga::new());
    let camera = preview::parse_camera(camera).unwrap();
    render::draw_world(&mut *view, &level, &session.world, &camera, &textures);
    let pistol = session
        .world
        .art()
        .sprite(SpriteKind::Weapon, weapon_frame(1, 0));
    render::weapon::draw_weapon(&mut *view, &textures, pistol.unwrap());
    let rows = WIDTH * usize::from(VIEW_HEIGHT);
    assert!(
        preview.pixels[..rows] == view.pixels[..rows],
        "the view is not draw_world's with the pistol"
    );
}

#[test]
fn a_map_without_a_start_draws_its_walls_and_may_hold_no_things() {
    let walls = render(&fixture("no_start.map"), "1.5,1.5,0");
    let centre = (WIDTH / 2) as u16;
    let horizon = VIEW_HEIGHT / 2;
    let (ceiling, floor) = (walls.pixel(centre, 0), walls.pixel(centre, VIEW_HEIGHT - 1));
    assert_ne!(
        walls.pixel(centre, horizon),
        ceiling,
        "a wall in the middle"
    );
    assert_ne!(walls.pixel(centre, horizon), floor, "a wall in the middle");

    let startless = WITH_THINGS.replace('>', ".");
    let map = write_map("preview_startless", "startless.map", &startless);
    let camera = preview::parse_camera(AT_START).unwrap();
    let Err(error) = preview::render_map_file(&map, &camera) else {
        panic!("a map with things and no start was drawn");
    };
    assert!(
        error.contains("startless.map") && error.contains("no start"),
        "{error}"
    );
}
