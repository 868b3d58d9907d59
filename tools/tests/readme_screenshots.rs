//! The README's pictures, made by the game's own code: the title demo played on the host
//! through the session, as `/play` plays it, and drawn with the status bar. One test finds
//! the first tic at which a shot of the player's hits a guard and the tally after the exit,
//! checks what those frames must show (the weapon drawn over the view, a hurt or falling
//! guard) and keeps them as `fight.png` and `tally.png`; the other keeps the title screen,
//! the corridor as the demo walks it and the automap as `title.png`, `corridor.png` and
//! `automap.png`. Each fails if the picture in `tests/screenshots/` is not what the game now
//! draws (a run with `MAGIC_RAYS_BLESS=1` renews them).

use magic_rays::demo::Demo;
use magic_rays::hud::{self, HudArt};
use magic_rays::map::Map;
use magic_rays::mock_vga::MockVga;
use magic_rays::pack::{Pack, PackTextures};
use magic_rays::session::{Input, Phase, Session};
use magic_rays::view::VIEW_HEIGHT;
use magic_rays::world::enemies::State;
use magic_rays_tools::exe::project_root;
use magic_rays_tools::{packer, preview};

/// Draws the session's frame and status bar into `vga`.
fn draw(
    session: &Session,
    map: &Map,
    vga: &mut MockVga,
    textures: &PackTextures<'_, &[u8]>,
    art: &HudArt,
) {
    session.draw(vga, map, textures, art);
    hud::draw_status_bar(vga, &session.status(), art);
}

/// Compares `vga`, drawn `scale` times its size, with the committed picture `name` (or
/// writes it, blessing).
fn check_picture(vga: &MockVga, name: &str, scale: u32) {
    let path = project_root().join("tests/screenshots").join(name);
    let fresh = preview::encode_png(vga, scale).unwrap();
    if std::env::var("MAGIC_RAYS_BLESS").is_ok_and(|value| value == "1") {
        std::fs::write(&path, &fresh).unwrap();
        return;
    }
    let committed = std::fs::read(&path).unwrap_or_default();
    assert!(
        committed == fresh,
        "{} is not what the game draws now: run with MAGIC_RAYS_BLESS=1 to renew it",
        path.display()
    );
}

#[test]
fn the_title_demo_shows_a_fight_and_ends_with_the_tally() {
    let bytes = packer::default_pack_bytes().unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let textures = PackTextures::new(&pack).unwrap();
    let mut art = HudArt::new();
    pack.load_hud(&mut art).unwrap();
    let demo: Demo<_> = pack.demo().unwrap();
    let mut map = Map::empty(1, 1).unwrap();
    let mut session = Session::new(&pack, &mut map).unwrap();
    session.start_demo(&pack, &mut map, &demo, true).unwrap();
    let mut vga = Box::new(MockVga::new());
    vga.palette = preview::pack_palette(&pack).unwrap();
    let one_tic = Input {
        tics: 1,
        ..Input::default()
    };
    let mut fight_shown = false;
    while session.phase() == Phase::Demo {
        session
            .frame(&pack, &mut map, Some(&demo), &one_tic)
            .unwrap();
        let events = session.world.events();
        let hit = events.enemy_hurt || events.enemy_killed;
        if !fight_shown && events.attack.is_some() && hit {
            let struck = session
                .world
                .enemies()
                .iter()
                .any(|enemy| matches!(enemy.state, State::Pain | State::Dying(_)));
            assert!(struck, "a guard is hurt or falling");
            draw(&session, &map, &mut vga, &textures, &art);
            // The weapon in its shot frame covers the view's bottom centre: the frame differs
            // there from the same view drawn without it.
            let mut bare = vga.clone();
            let camera = session.camera();
            magic_rays::render::draw_world(&mut *bare, &map, &session.world, &camera, &textures);
            let bottom_centre = |frame: &MockVga| {
                let row = usize::from(VIEW_HEIGHT) - 8;
                frame.pixels[320 * row + 150..320 * row + 170].to_vec()
            };
            assert_ne!(
                bottom_centre(&vga),
                bottom_centre(&bare),
                "the weapon is drawn"
            );
            check_picture(&vga, "fight.png", 1);
            fight_shown = true;
        }
    }
    assert!(fight_shown, "the demo fires a hitting shot");
    assert_eq!(session.phase(), Phase::LevelComplete);
    draw(&session, &map, &mut vga, &textures, &art);
    check_picture(&vga, "tally.png", 1);
}

#[test]
fn the_title_the_corridor_and_the_automap_are_as_the_game_draws_them() {
    let bytes = packer::default_pack_bytes().unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let textures = PackTextures::new(&pack).unwrap();
    let mut art = HudArt::new();
    pack.load_hud(&mut art).unwrap();
    let demo: Demo<_> = pack.demo().unwrap();
    let mut map = Map::empty(1, 1).unwrap();
    let mut session = Session::new(&pack, &mut map).unwrap();
    let mut vga = Box::new(MockVga::new());
    vga.palette = preview::pack_palette(&pack).unwrap();
    assert_eq!(session.phase(), Phase::Title);
    draw(&session, &map, &mut vga, &textures, &art);
    check_picture(&vga, "title.png", 2);
    // The demo's controls played as the player's: the corridor south of the hall, looking
    // west along it, the first time the run passes there.
    session.start_game(&pack, &mut map, 1).unwrap();
    let mut corridor_shown = false;
    for tic in 0..demo.tics() {
        let input = Input {
            controls: demo.controls(tic),
            tics: 1,
            ..Input::default()
        };
        session
            .frame(&pack, &mut map, Option::<&Demo<&[u8]>>::None, &input)
            .unwrap();
        let player = session.game.player;
        let west = player.angle.abs_diff(magic_rays::trig::HALF_TURN) < 64;
        if !corridor_shown && player.y.floor() == 8 && player.x.floor() <= 12 && west {
            draw(&session, &map, &mut vga, &textures, &art);
            check_picture(&vga, "corridor.png", 2);
            corridor_shown = true;
        }
        if session.phase() != Phase::Playing {
            break;
        }
    }
    assert!(corridor_shown, "the run walks west along the corridor");
    // The automap, Tab held, at the level's end: the cells seen on the way.
    let automap = Input {
        automap: true,
        ..Input::default()
    };
    session.start_game(&pack, &mut map, 1).unwrap();
    for tic in 0..demo.tics() - 200 {
        let input = Input {
            controls: demo.controls(tic),
            tics: 1,
            ..Input::default()
        };
        session
            .frame(&pack, &mut map, Option::<&Demo<&[u8]>>::None, &input)
            .unwrap();
    }
    session
        .frame(&pack, &mut map, Option::<&Demo<&[u8]>>::None, &automap)
        .unwrap();
    draw(&session, &map, &mut vga, &textures, &art);
    check_picture(&vga, "automap.png", 2);
}
