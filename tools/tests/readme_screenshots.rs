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
use magic_rays::pack::{Pack, PackTextures, SectionBytes};
use magic_rays::session::{Input, Phase, Session};
use magic_rays::view::VIEW_HEIGHT;
use magic_rays::world::enemies::State;
use magic_rays_tools::exe::project_root;
use magic_rays_tools::{packer, preview};

/// The game the pictures are taken of: the default pack's textures, HUD art and title demo,
/// a session at its title screen, and a frame in the pack's palette.
struct Game<'a> {
    pack: &'a Pack<&'a [u8]>,
    textures: PackTextures<'a, &'a [u8]>,
    art: HudArt,
    demo: Demo<SectionBytes<'a, &'a [u8]>>,
    map: Map,
    session: Session,
    vga: Box<MockVga>,
}

impl<'a> Game<'a> {
    fn new(pack: &'a Pack<&'a [u8]>) -> Self {
        let mut art = HudArt::new();
        pack.load_hud(&mut art).unwrap();
        let mut map = Map::empty(1, 1).unwrap();
        let session = Session::new(pack, &mut map).unwrap();
        let mut vga = Box::new(MockVga::new());
        vga.palette = preview::pack_palette(pack).unwrap();
        Self {
            pack,
            textures: PackTextures::new(pack).unwrap(),
            art,
            demo: pack.demo().unwrap(),
            map,
            session,
            vga,
        }
    }

    /// One frame of `input`, with the title demo at hand when the session plays it.
    fn frame(&mut self, input: &Input) {
        self.session
            .frame(self.pack, &mut self.map, Some(&self.demo), input)
            .unwrap();
    }

    /// One tic of the title demo's tic `tic`, played as the player's controls.
    fn play_demo_tic_as_the_player(&mut self, tic: u32) {
        let input = Input {
            controls: self.demo.controls(tic),
            tics: 1,
            ..Input::default()
        };
        self.frame(&input);
    }

    /// Draws the session's frame and status bar.
    fn draw(&mut self) {
        let (session, map) = (&self.session, &self.map);
        session.draw(&mut *self.vga, map, &self.textures, &self.art);
        hud::draw_status_bar(&mut *self.vga, &session.status(), &self.art);
    }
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
    let mut game = Game::new(&pack);
    game.session
        .start_demo(&pack, &mut game.map, &game.demo, true)
        .unwrap();
    let one_tic = Input {
        tics: 1,
        ..Input::default()
    };
    let mut fight_shown = false;
    while game.session.phase() == Phase::Demo {
        game.frame(&one_tic);
        let events = game.session.world.events();
        let hit = events.enemy_hurt || events.enemy_killed;
        if !fight_shown && events.attack.is_some() && hit {
            let struck = game
                .session
                .world
                .enemies()
                .iter()
                .any(|enemy| matches!(enemy.state, State::Pain | State::Dying(_)));
            assert!(struck, "a guard is hurt or falling");
            game.draw();
            // The weapon in its shot frame covers the view's bottom centre: the frame differs
            // there from the same view drawn without it.
            let mut bare = game.vga.clone();
            let camera = game.session.camera();
            let world = &game.session.world;
            magic_rays::render::draw_world(&mut *bare, &game.map, world, &camera, &game.textures);
            let bottom_centre = |frame: &MockVga| {
                let row = usize::from(VIEW_HEIGHT) - 8;
                frame.pixels[320 * row + 150..320 * row + 170].to_vec()
            };
            assert_ne!(
                bottom_centre(&game.vga),
                bottom_centre(&bare),
                "the weapon is drawn"
            );
            check_picture(&game.vga, "fight.png", 1);
            fight_shown = true;
        }
    }
    assert!(fight_shown, "the demo fires a hitting shot");
    assert_eq!(game.session.phase(), Phase::LevelComplete);
    game.draw();
    check_picture(&game.vga, "tally.png", 1);
}

#[test]
fn the_title_the_corridor_and_the_automap_are_as_the_game_draws_them() {
    let bytes = packer::default_pack_bytes().unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let mut game = Game::new(&pack);
    assert_eq!(game.session.phase(), Phase::Title);
    game.draw();
    check_picture(&game.vga, "title.png", 2);
    // The demo's controls played as the player's: the corridor south of the hall, looking
    // west along it, the first time the run passes there.
    game.session.start_game(&pack, &mut game.map, 1).unwrap();
    let mut corridor_shown = false;
    for tic in 0..game.demo.tics() {
        game.play_demo_tic_as_the_player(tic);
        let player = game.session.game.player;
        let west = player.angle.abs_diff(magic_rays::trig::HALF_TURN) < 64;
        if !corridor_shown && player.y.floor() == 8 && player.x.floor() <= 12 && west {
            game.draw();
            check_picture(&game.vga, "corridor.png", 2);
            corridor_shown = true;
        }
        if game.session.phase() != Phase::Playing {
            break;
        }
    }
    assert!(corridor_shown, "the run walks west along the corridor");
    // The automap, Tab held, near the level's end: the cells seen on the way.
    game.session.start_game(&pack, &mut game.map, 1).unwrap();
    for tic in 0..game.demo.tics() - 200 {
        game.play_demo_tic_as_the_player(tic);
    }
    game.frame(&Input {
        automap: true,
        ..Input::default()
    });
    game.draw();
    check_picture(&game.vga, "automap.png", 2);
}
