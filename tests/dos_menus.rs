//! The menus, the saved games, the options file and the mouse in DOSBox-X, driven as a
//! player drives them: keys on the emulated clock, mouse motion through the emulator.
//!
//! Two runs of the game, one after the other on the same drive: the first turns and walks a little, saves in slot 3
//! through the menu (Esc, down to Save, Enter, down to slot 3, Enter, a name, Enter),
//! changes the mouse speed in the options and quits through the menu; the second loads
//! slot 3 through the menu, quick-saves at once with F5 (the last slot used), switches the
//! sound off and quits. The host then checks the files: the first save is whole and named;
//! the options file of the first run holds its change, that of the second both changes (so
//! the second run read the first's file); and the quick save equals what the host's own
//! game gives, loaded from the first save and played on for the tics between the two.
//!
//! The mouse in the menus: motion and clicks sent to the emulator choose New game and a
//! difficulty (the right button going back between), and the game started is the one
//! clicked, without a shot from the click held on into play. A saved game with a flipped
//! byte is refused in the Load menu, and the menu's panel in the emulator's screenshot
//! (pointer and message included) is the host's drawing of that menu, pixel for pixel. A
//! game over with a high score asks for a name, kept in MAGICRAY.HI and shown next start
//! (and left there with the mouse's right button).

mod common;

use common::built;
use magic_rays::config;
use magic_rays::demo::Demo;
use magic_rays::map::Map;
use magic_rays::pack::Pack;
use magic_rays::save::{self, LevelsId, MAX_SAVE_BYTES, SlotName};
use magic_rays::session::{Input, Session};
use magic_rays_tools::dosbox::{Cycles, scratch_dir};
use magic_rays_tools::dosbox_x::{
    self, Clock, KeyAction, KeyEvent, MouseAction, MouseEvent, Request, glfw,
};

/// No attract demo for the host's games.
const NO_DEMO: Option<&Demo<&[u8]>> = None;
/// Milliseconds between two menu keys: several frames each.
const STEP_MS: u32 = 400;
/// How long one run may take: its ten to twenty seconds of emulated time, the emulator's
/// start and a loaded host.
const RUN_TIMEOUT: std::time::Duration = std::time::Duration::from_secs(180);

/// Held through each run: one emulator of this file at a time. The keys and the mouse come
/// on the emulated clock only while the emulator keeps up with real time; seven of them on
/// a host of two cores fell behind, and keys came early (a run past 60 s, a name typed
/// before the game over it was for).
static ONE_RUN_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// [`dosbox_x::run`], alone (see [`ONE_RUN_AT_A_TIME`]).
fn run_alone(request: &Request) -> Result<dosbox_x::RunOutcome, String> {
    let _alone = ONE_RUN_AT_A_TIME
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    dosbox_x::run(request)
}

/// Presses `keys` one after another from `at_ms`, [`STEP_MS`] apart; returns the time after.
fn presses(events: &mut Vec<KeyEvent>, at_ms: u32, keys: &[u16]) -> u32 {
    let mut at = at_ms;
    for &key in keys {
        events.push(KeyEvent {
            at_ms: at,
            key,
            action: KeyAction::Press,
        });
        at += STEP_MS;
    }
    at
}

/// Holds `key` from `at_ms` for `held_ms`.
fn hold(events: &mut Vec<KeyEvent>, at_ms: u32, held_ms: u32, key: u16) {
    events.push(KeyEvent {
        at_ms,
        key,
        action: KeyAction::Down,
    });
    events.push(KeyEvent {
        at_ms: at_ms + held_ms,
        key,
        action: KeyAction::Up,
    });
}

/// The keys of the first run. The main menu's items: new game, load, save, options, read
/// this, high scores, back, quit; each page keeps its cursor within a run.
fn first_keys() -> Vec<KeyEvent> {
    use glfw::{DOWN, ENTER, ESCAPE, LEFT, UP};
    let mut events = Vec::new();
    // The first run: turn and walk, so that the save is not the level's start.
    hold(&mut events, 1500, 600, glfw::RIGHT);
    hold(&mut events, 2200, 500, UP);
    // Esc, down to Save, Enter, down to slot 3, Enter, the name "te", Enter: saved, and
    // the game goes on.
    let at = presses(
        &mut events,
        3200,
        &[
            ESCAPE,
            DOWN,
            DOWN,
            ENTER,
            DOWN,
            DOWN,
            DOWN,
            ENTER,
            glfw::letter(b't'),
            glfw::letter(b'e'),
            ENTER,
        ],
    );
    // The options (the main menu's cursor is still on Save): down to the mouse speed,
    // Left lowers it from 5 to 4; Esc twice back to the game.
    let at = presses(
        &mut events,
        at + STEP_MS,
        &[
            ESCAPE, DOWN, ENTER, DOWN, DOWN, DOWN, DOWN, DOWN, LEFT, ESCAPE, ESCAPE,
        ],
    );
    // Quit: up from Options to Quit, Enter, Y.
    presses(
        &mut events,
        at + STEP_MS,
        &[ESCAPE, UP, UP, UP, UP, ENTER, glfw::letter(b'y')],
    );
    events
}

/// The keys of the second run.
fn second_keys() -> Vec<KeyEvent> {
    use glfw::{DOWN, ENTER, ESCAPE, UP};
    let mut events = Vec::new();
    // Load: down to Load, Enter, down to slot 3, Enter; then F5 at once.
    let at = presses(
        &mut events,
        2500,
        &[ESCAPE, DOWN, ENTER, DOWN, DOWN, DOWN, ENTER, glfw::F5],
    );
    // The options: down from Load to Options, Enter, Enter on Sound switches it off.
    let at = presses(
        &mut events,
        at + STEP_MS,
        &[ESCAPE, DOWN, DOWN, ENTER, ENTER, ESCAPE, ESCAPE],
    );
    presses(
        &mut events,
        at + STEP_MS,
        &[ESCAPE, UP, UP, UP, UP, ENTER, glfw::letter(b'y')],
    );
    events
}

#[test]
fn a_game_saved_through_the_menu_loads_in_the_next_run_and_the_options_are_kept() {
    let dir = scratch_dir("menus").unwrap();
    std::fs::write(dir.join("MAGICRAY.EXE"), &built().bytes).unwrap();
    let run = |keys: Vec<KeyEvent>| {
        let mut request = Request::new(&dir, "MAGICRAY.EXE /level 1 /nosound");
        request.cycles = Cycles::Fixed(20_000);
        request.clock = Clock::Emulated;
        request.timeout = RUN_TIMEOUT;
        request.keys = keys;
        let outcome = run_alone(&request).unwrap_or_else(|e| panic!("the run failed: {e}"));
        assert_eq!(outcome.exit_code, 0, "{}", outcome.stdout);
        outcome
    };
    let read =
        |name: &str| std::fs::read(dir.join(name)).unwrap_or_else(|_| panic!("{name} missing"));
    run(first_keys());
    let first = read("SAVEGAM3.MRS");
    let first_config = read("MAGICRAY.CFG");
    run(second_keys());

    // The save made through the menu: whole, for these levels, on level 1, named "te".
    let pack = Pack::open(&built().pack[..]).unwrap();
    let levels = LevelsId::of_pack(&pack).unwrap();
    let header = save::read_header(&first, &levels).expect("the first save is whole");
    assert_eq!(header.level, 1);
    assert_eq!(header.name.as_bytes(), b"te", "typed without Shift");

    // The first run's options: its one change; the second run's: both, so it read the first.
    let parse = |bytes: &[u8]| {
        config::parse(bytes, |bad| {
            panic!("the game wrote a bad line: {bad:?}");
        })
    };
    let first_options = parse(&first_config);
    let defaults = config::Options::DEFAULT;
    assert_eq!(
        first_options,
        config::Options {
            mouse_speed: defaults.mouse_speed - 1,
            ..defaults
        }
    );
    let second_options = parse(&read("MAGICRAY.CFG"));
    assert_eq!(
        second_options,
        config::Options {
            sound: false,
            ..first_options
        }
    );

    // The quick save after the load equals the host's game loaded from the first save and
    // played on, with no keys, for the tics between the two saves.
    let quick = read("SAVEGAM3.MRS");
    assert_ne!(quick, first, "the quick save came later");
    let mut map = Map::empty(1, 1).unwrap();
    let mut session = Session::new(&pack, &mut map).unwrap();
    let mut later_map = Map::empty(1, 1).unwrap();
    let mut later = Session::new(&pack, &mut later_map).unwrap();
    session.load_game(&mut map, &levels, &first).unwrap();
    later.load_game(&mut later_map, &levels, &quick).unwrap();
    let (saved_at, quick_at) = (session.game.tics, later.game.tics);
    assert!(
        quick_at > saved_at && quick_at - saved_at < 10 * 70,
        "tics {saved_at} then {quick_at}"
    );
    let mut start_map = Map::empty(1, 1).unwrap();
    let mut fresh = Session::new(&pack, &mut start_map).unwrap();
    fresh.start_game(&pack, &mut start_map, 1).unwrap();
    assert_ne!(
        session.game.player, fresh.game.player,
        "the first save is not the level's start"
    );
    for _ in saved_at..quick_at {
        let input = Input {
            tics: 1,
            ..Input::default()
        };
        session.frame(&pack, &mut map, NO_DEMO, &input).unwrap();
    }
    let mut bytes = vec![0u8; MAX_SAVE_BYTES];
    let name = SlotName::new(b"te").unwrap();
    let len = session.save_game(&map, &levels, &name, &mut bytes).unwrap();
    assert!(
        bytes[..len] == quick[..],
        "the host's game, played on from the first save, saves other bytes than DOS's quick \
         save"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn mouse_motion_turns_the_view_and_its_left_button_fires_in_the_recorded_controls() {
    let dir = scratch_dir("mouse").unwrap();
    std::fs::write(dir.join("MAGICRAY.EXE"), &built().bytes).unwrap();
    let mut request = Request::new(&dir, "MAGICRAY.EXE /record MOUSE.DEM /nosound");
    // A fixed speed, as the other runs here: the start-up then takes the same emulated time
    // on a loaded host, and the motion, a second after it, comes after the driver's reset
    // (at 1.5 s on `max` it was seen lost while other emulators ran).
    request.cycles = Cycles::Fixed(20_000);
    request.clock = Clock::Emulated;
    request.timeout = RUN_TIMEOUT;
    request.mouse = (0..20)
        .map(|step| MouseEvent {
            at_ms: 2500 + step * 25,
            action: MouseAction::Move { dx: 10, dy: 0 },
        })
        .chain([
            MouseEvent {
                at_ms: 4000,
                action: MouseAction::Button {
                    button: 0,
                    pressed: true,
                },
            },
            MouseEvent {
                at_ms: 4300,
                action: MouseAction::Button {
                    button: 0,
                    pressed: false,
                },
            },
        ])
        .collect();
    request.keys = vec![KeyEvent {
        at_ms: 5500,
        key: glfw::ESCAPE,
        action: KeyAction::Press,
    }];
    let outcome = run_alone(&request).unwrap_or_else(|e| panic!("the run failed: {e}"));
    let read = |name: &str| {
        std::fs::read(dir.join(name))
            .unwrap_or_else(|_| panic!("{name} missing; output: {}", outcome.stdout))
    };
    let demo_bytes = read("MOUSE.DEM");
    let demo = Demo::open(&demo_bytes[..]).expect("MOUSE.DEM is a demo");
    let recorded: Vec<_> = (0..demo.tics()).map(|tic| demo.controls(tic)).collect();
    let right = recorded.iter().filter(|c| c.turn_right).count();
    let left = recorded.iter().filter(|c| c.turn_left).count();
    let fired = recorded.iter().filter(|c| c.fire).count();
    assert!(right > 0, "the motion to the right turned no tic right");
    assert_eq!(left, 0, "nothing turned left");
    assert!(fired > 0, "the left button fired in no tic");

    // The host, replaying the recorded tics, turns as DOS did and ends where DOS ended.
    let state = common::Report::parse(&read("STATE.TXT"));
    let (start, session) = common::replay_from_level_one(None, &recorded);
    let start = start.angle;
    assert_ne!(session.game.player.angle, start, "the view turned");
    assert_eq!(state.get("angle"), session.game.player.angle.to_string());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_bad_line_of_the_options_file_takes_its_default_and_the_rest_is_kept() {
    let dir = scratch_dir("badcfg").unwrap();
    std::fs::write(dir.join("MAGICRAY.EXE"), &built().bytes).unwrap();
    std::fs::write(
        dir.join("MAGICRAY.CFG"),
        "sound = off\r\nmouse_speed = 99\r\nkey_fire = f\r\n",
    )
    .unwrap();
    let mut request = Request::new(&dir, "MAGICRAY.EXE /level 1 /nosound");
    request.cycles = Cycles::Fixed(20_000);
    request.clock = Clock::Emulated;
    request.timeout = RUN_TIMEOUT;
    // The options: down to Options, Enter, down to the mouse speed, Left; then quit.
    use glfw::{DOWN, ENTER, ESCAPE, LEFT, UP};
    let mut keys = Vec::new();
    presses(
        &mut keys,
        2500,
        &[
            ESCAPE,
            DOWN,
            DOWN,
            DOWN,
            ENTER,
            DOWN,
            DOWN,
            DOWN,
            DOWN,
            DOWN,
            LEFT,
            ESCAPE,
            UP,
            UP,
            UP,
            UP,
            ENTER,
            glfw::letter(b'y'),
        ],
    );
    request.keys = keys;
    let outcome = run_alone(&request).unwrap_or_else(|e| panic!("the run failed: {e}"));
    assert_eq!(outcome.exit_code, 0, "{}", outcome.stdout);
    let written = std::fs::read(dir.join("MAGICRAY.CFG")).unwrap();
    let options = config::parse(&written, |bad| panic!("the game wrote a bad line: {bad:?}"));
    // The bad speed took the default, which Left lowered; the good lines were kept, as the
    // host's parser reads them without the bad one.
    let good = config::parse(b"sound = off\r\nkey_fire = f\r\n", |bad| panic!("{bad:?}"));
    let expected = config::Options {
        mouse_speed: config::Options::DEFAULT.mouse_speed - 1,
        ..good
    };
    assert!(!expected.sound);
    assert_eq!(options, expected);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn new_game_from_the_title_menu_starts_at_the_chosen_difficulty_and_f5_saves_it_in_slot_0() {
    let dir = scratch_dir("newgame").unwrap();
    std::fs::write(dir.join("MAGICRAY.EXE"), &built().bytes).unwrap();
    let mut request = Request::new(&dir, "MAGICRAY.EXE /nosound");
    request.cycles = Cycles::Fixed(20_000);
    request.clock = Clock::Emulated;
    request.timeout = RUN_TIMEOUT;
    use glfw::{DOWN, ENTER, ESCAPE, UP};
    // On the title: Esc, Enter on New game, down from Medium to Hard, Enter; F5; then quit
    // (the main menu's cursor is still on New game: up goes round to Quit).
    let mut keys = Vec::new();
    presses(
        &mut keys,
        2500,
        &[
            ESCAPE,
            ENTER,
            DOWN,
            ENTER,
            glfw::F5,
            ESCAPE,
            UP,
            ENTER,
            glfw::letter(b'y'),
        ],
    );
    request.keys = keys;
    let outcome = run_alone(&request).unwrap_or_else(|e| panic!("the run failed: {e}"));
    assert_eq!(outcome.exit_code, 0, "{}", outcome.stdout);
    let file = std::fs::read(dir.join("SAVEGAM0.MRS")).expect("F5 saved in slot 0");
    let pack = Pack::open(&built().pack[..]).unwrap();
    let levels = LevelsId::of_pack(&pack).unwrap();
    let mut map = Map::empty(1, 1).unwrap();
    let mut session = Session::new(&pack, &mut map).unwrap();
    let name = session.load_game(&mut map, &levels, &file).unwrap();
    assert_eq!(name.as_bytes(), b"SLOT 0");
    assert_eq!(session.level(), 1);
    assert_eq!(
        session.difficulty(),
        magic_rays::things::Difficulty::Hard,
        "the difficulty chosen in the menu"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Moves the mouse by (`dx`, `dy`) mickeys from `at_ms`, in steps of at most 16 each way
/// 30 ms apart (several a frame); returns the time after.
fn mouse_moves(events: &mut Vec<MouseEvent>, at_ms: u32, dx: i32, dy: i32) -> u32 {
    let steps = (dx.abs().max(dy.abs()) + 15) / 16;
    let mut at = at_ms;
    let (mut done_x, mut done_y) = (0, 0);
    for step in 1..=steps {
        let (to_x, to_y) = (dx * step / steps, dy * step / steps);
        events.push(MouseEvent {
            at_ms: at,
            action: MouseAction::Move {
                dx: to_x - done_x,
                dy: to_y - done_y,
            },
        });
        (done_x, done_y) = (to_x, to_y);
        at += 30;
    }
    at
}

/// Clicks `button` (0 the left, 1 the right) at `at_ms`, held 100 ms; returns the time
/// after, [`STEP_MS`] on.
fn click(events: &mut Vec<MouseEvent>, at_ms: u32, button: u8) -> u32 {
    click_held(events, at_ms, button, 100)
}

/// [`click`], the button held `held_ms`.
fn click_held(events: &mut Vec<MouseEvent>, at_ms: u32, button: u8, held_ms: u32) -> u32 {
    for (at, pressed) in [(at_ms, true), (at_ms + held_ms, false)] {
        events.push(MouseEvent {
            at_ms: at,
            action: MouseAction::Button { button, pressed },
        });
    }
    at_ms + STEP_MS
}

#[test]
fn the_mouse_chooses_new_game_and_a_difficulty_and_its_right_button_goes_back() {
    let dir = scratch_dir("mousemenu").unwrap();
    std::fs::write(dir.join("MAGICRAY.EXE"), &built().bytes).unwrap();
    let mut request = Request::new(&dir, "MAGICRAY.EXE /nosound");
    request.cycles = Cycles::Fixed(20_000);
    request.clock = Clock::Emulated;
    request.timeout = RUN_TIMEOUT;
    // Esc on the title opens the menu, the pointer in the middle (160, 100), two mickeys a
    // pixel. Up 64 pixels to New game's row (32 to 41) and click: the difficulties. The
    // right button goes back to the main menu, where a click on the same row opens them
    // again (had the right button done nothing, that click would have chosen Easy, the row
    // under the pointer). Down 30 pixels to Hardest's row (62 to 71) and click: a new game
    // at Hardest, which F5 saves in slot 0.
    let mut mouse = Vec::new();
    let at = mouse_moves(&mut mouse, 3000, 20, -128);
    // Before the click, the frame: the pointer over New game, its cursor there.
    let shot_at = at + 150;
    let at = click(&mut mouse, at + 300, 0);
    let at = click(&mut mouse, at, 1);
    let at = click(&mut mouse, at, 0);
    let at = mouse_moves(&mut mouse, at, 0, 60);
    // The last click held for most of a second: the game it starts must not fire with it.
    let at = click_held(&mut mouse, at + 300, 0, 800) + 800;
    request.mouse = mouse;
    use glfw::{ENTER, ESCAPE, UP};
    let mut keys = Vec::new();
    presses(&mut keys, 2500, &[ESCAPE]);
    // Then F5, and quit through the menu: its cursor is on New game (the pointer's last
    // item there), Up goes round to Quit.
    presses(
        &mut keys,
        at + 2 * STEP_MS,
        &[glfw::F5, ESCAPE, UP, ENTER, glfw::letter(b'y')],
    );
    request.keys = keys;
    let shot_path = dir.join("POINTER.PNG");
    request.screenshot = Some(dosbox_x::Screenshot {
        path: shot_path.clone(),
        at_ms: Some(shot_at),
    });
    let outcome = run_alone(&request).unwrap_or_else(|e| panic!("the run failed: {e}"));
    assert_eq!(outcome.exit_code, 0, "{}", outcome.stdout);

    // The host's main menu with the pointer moved as the emulator moved it.
    let pointer = magic_rays::pointer::Pointer::CENTRE.moved(20, -128);
    assert_eq!(pointer.place(), (170, 36));
    let mut menu = magic_rays::menu::Menu::new(config::Options::DEFAULT, false);
    let (x, y) = pointer.place();
    let hover = magic_rays::menu::MenuInput::Pointer { x, y, click: false };
    assert_eq!(menu.handle(hover), magic_rays::menu::MenuAction::Nothing);
    let pack = Pack::open(&built().pack[..]).unwrap();
    let mut art = magic_rays::hud::HudArt::new();
    pack.load_hud(&mut art).unwrap();
    let mut vga = Box::new(magic_rays::mock_vga::MockVga::new());
    vga.palette = magic_rays_tools::preview::pack_palette(&pack).unwrap();
    menu.draw(&mut *vga, &art);
    pointer.draw(&mut *vga, &art.colours);
    let png = std::fs::read(&shot_path).expect("the screenshot was saved");
    let (dos, host, differ) = compare_panels(
        &shot_levels(&png, &panel_pixels()),
        &host_levels(&vga, &panel_pixels()),
    );
    assert_eq!(
        dos, host,
        "the menu with the pointer in DOS (hash {dos:#010x}) and on the host ({host:#010x}): \
         {differ} pixels differ"
    );

    let file = std::fs::read(dir.join("SAVEGAM0.MRS")).expect("a game was started and saved");
    let levels = LevelsId::of_pack(&pack).unwrap();
    let mut map = Map::empty(1, 1).unwrap();
    let mut session = Session::new(&pack, &mut map).unwrap();
    session.load_game(&mut map, &levels, &file).unwrap();
    assert_eq!(session.level(), 1);
    assert_eq!(
        session.difficulty(),
        magic_rays::things::Difficulty::Hardest,
        "the difficulty clicked"
    );
    assert_eq!(
        session.world.arsenal.ammo(),
        8,
        "the click that started the game, held on into play, fired no shot"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The 6-bit DAC levels of `pixels` in a screenshot of mode 13h at twice its size each way
/// (DOSBox-X's 640x400): the emulator's own widening of the DAC's six bits to eight is
/// taken back by dropping the low two.
fn shot_levels(png: &[u8], pixels: &[(u32, u32)]) -> Vec<[u8; 3]> {
    let (width, height, rgba) = magic_rays_tools::import::decode_rgba(png).unwrap();
    assert_eq!((width, height), (640, 400), "mode 13h doubled");
    pixels
        .iter()
        .map(|&(x, y)| {
            let [r, g, b, _] = rgba[(2 * y * 640 + 2 * x) as usize];
            [r >> 2, g >> 2, b >> 2]
        })
        .collect()
}

/// The pixels of a rectangle (columns `x`, rows `y`, ends excluded), row by row.
fn rectangle(x: (u16, u16), y: (u16, u16)) -> Vec<(u32, u32)> {
    (u32::from(y.0)..u32::from(y.1))
        .flat_map(|y| (u32::from(x.0)..u32::from(x.1)).map(move |x| (x, y)))
        .collect()
}

/// The menu's panel (columns 16 to 303, rows 4 to 195).
fn panel_pixels() -> Vec<(u32, u32)> {
    use magic_rays::menu::{PANEL_X, PANEL_Y};
    rectangle(PANEL_X, PANEL_Y)
}

/// The same levels of the host's drawing `vga`, through the pack's palette.
fn host_levels(vga: &magic_rays::mock_vga::MockVga, pixels: &[(u32, u32)]) -> Vec<[u8; 3]> {
    pixels
        .iter()
        .map(|&(x, y)| {
            let rgb = vga.palette[usize::from(vga.pixel(x as u16, y as u16))];
            rgb.map(magic_rays::hardware::dac_level)
        })
        .collect()
}

/// FNV-1a of the levels, and how many pixels differ between two of them.
fn compare_panels(dos: &[[u8; 3]], host: &[[u8; 3]]) -> (u32, u32, usize) {
    let hash = |levels: &[[u8; 3]]| magic_rays::hash::fnv1a(levels.as_flattened());
    let differ = dos.iter().zip(host).filter(|(a, b)| a != b).count();
    (hash(dos), hash(host), differ)
}

#[test]
fn a_saved_game_with_a_flipped_byte_shows_its_refusal_in_the_load_menu_as_the_host_draws_it() {
    use magic_rays::menu::{Menu, MenuInput, SlotState};
    use magic_rays::mock_vga::MockVga;
    use magic_rays::pointer::Pointer;
    let dir = scratch_dir("refused").unwrap();
    std::fs::write(dir.join("MAGICRAY.EXE"), &built().bytes).unwrap();
    // A game saved on the host at level 1's start, one byte in its body flipped.
    let pack = Pack::open(&built().pack[..]).unwrap();
    let levels = LevelsId::of_pack(&pack).unwrap();
    let mut map = Map::empty(1, 1).unwrap();
    let mut session = Session::new(&pack, &mut map).unwrap();
    session.start_game(&pack, &mut map, 1).unwrap();
    let mut bytes = vec![0u8; MAX_SAVE_BYTES];
    let name = SlotName::new(b"flipped").unwrap();
    let len = session.save_game(&map, &levels, &name, &mut bytes).unwrap();
    bytes.truncate(len);
    bytes[len / 2] ^= 0x10;
    let refusal = save::read_header(&bytes, &levels).expect_err("the host refuses it too");
    std::fs::write(dir.join("SAVEGAM3.MRS"), &bytes).unwrap();

    // On the title: Esc, down to Load, Enter, down to slot 3, Enter: the refusal's message.
    let mut request = Request::new(&dir, "MAGICRAY.EXE /nosound");
    request.cycles = Cycles::Fixed(20_000);
    request.clock = Clock::Emulated;
    request.timeout = RUN_TIMEOUT;
    use glfw::{DOWN, ENTER, ESCAPE, UP};
    let keys_in_menu = [DOWN, ENTER, DOWN, DOWN, DOWN, ENTER];
    let mut keys = Vec::new();
    let at = presses(&mut keys, 2500, &[ESCAPE]);
    let at = presses(&mut keys, at, &keys_in_menu);
    let shot_at = at + STEP_MS;
    presses(
        &mut keys,
        shot_at + STEP_MS,
        // Back to the main menu, its cursor on Load: up twice, round to Quit.
        &[ESCAPE, UP, UP, ENTER, glfw::letter(b'y')],
    );
    request.keys = keys;
    let shot_path = dir.join("REFUSED.PNG");
    request.screenshot = Some(dosbox_x::Screenshot {
        path: shot_path.clone(),
        at_ms: Some(shot_at),
    });
    let outcome = run_alone(&request).unwrap_or_else(|e| panic!("the run failed: {e}"));
    assert_eq!(outcome.exit_code, 0, "{}", outcome.stdout);
    assert_eq!(
        std::fs::read(dir.join("SAVEGAM3.MRS")).unwrap(),
        bytes,
        "the refused file is left as it was"
    );

    // The host's menu: the title's (no game), slot 3 refused, the same keys, and the
    // mouse's pointer where the menu opens it (DOSBox-X has a mouse).
    let mut menu = Menu::new(config::Options::DEFAULT, false);
    menu.set_slot(3, SlotState::Refused(refusal));
    use magic_rays::controls::scancode::{DOWN as D, ENTER as E};
    for key in [D, E, D, D, D, E] {
        menu.handle(MenuInput::key(key));
    }
    assert_eq!(menu.message(), Some(refusal.message()));
    let mut art = magic_rays::hud::HudArt::new();
    pack.load_hud(&mut art).unwrap();
    let mut vga = Box::new(MockVga::new());
    vga.palette = magic_rays_tools::preview::pack_palette(&pack).unwrap();
    menu.draw(&mut *vga, &art);
    Pointer::CENTRE.draw(&mut *vga, &art.colours);
    let png = std::fs::read(&shot_path).expect("the screenshot was saved");
    let shot = shot_levels(&png, &panel_pixels());
    let (dos, host, differ) = compare_panels(&shot, &host_levels(&vga, &panel_pixels()));
    // The comparison sees the message: the same page without it is another picture.
    let mut unrefused = Menu::new(config::Options::DEFAULT, false);
    unrefused.set_slot(3, SlotState::Refused(refusal));
    for key in [D, E, D, D, D] {
        unrefused.handle(MenuInput::key(key));
    }
    let mut without = Box::new(MockVga::new());
    without.palette = vga.palette;
    unrefused.draw(&mut *without, &art);
    Pointer::CENTRE.draw(&mut *without, &art.colours);
    let (_, _, differ_without) = compare_panels(&shot, &host_levels(&without, &panel_pixels()));
    assert!(
        differ_without > 0,
        "the hint instead of the message is drawn otherwise"
    );
    assert_eq!(
        dos, host,
        "the menu's panel in DOS (hash {dos:#010x}) and on the host ({host:#010x}): {differ} \
         pixels differ"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A host game on Hardest at level 1 with no lives left, `points` points and 1 health, the
/// player put in an open cell near a guard, saved: the first place from which the host's
/// own game, played on with no keys, reaches game over. Gives the file and the tics it
/// takes there.
fn game_over_save(pack: &Pack<&[u8]>, levels: &LevelsId, points: u32) -> (Vec<u8>, u32) {
    use magic_rays::fixed::Fixed;
    use magic_rays::session::{DEATH_TICS, Phase, START_LIVES};
    let mut map = Map::empty(1, 1).unwrap();
    let mut session = Session::new(pack, &mut map).unwrap();
    session.set_difficulty(magic_rays::things::Difficulty::Hardest);
    session.start_game(pack, &mut map, 1).unwrap();
    let play = |session: &mut Session, map: &mut Map, tics: u32| {
        let input = Input {
            tics,
            ..Input::default()
        };
        session.frame(pack, map, NO_DEMO, &input).unwrap();
    };
    for _ in 0..START_LIVES {
        session.world.hurt_player(255);
        play(&mut session, &mut map, 1);
        play(&mut session, &mut map, DEATH_TICS);
    }
    assert_eq!((session.lives(), session.phase()), (0, Phase::Playing));
    session.world.score = points;
    session.world.health = 1;
    let guards: Vec<(i32, i32)> = session
        .world
        .enemies()
        .iter()
        .map(|enemy| (enemy.x.floor(), enemy.y.floor()))
        .collect();
    let name = SlotName::new(b"last stand").unwrap();
    let near = [
        (2, 0),
        (-2, 0),
        (0, 2),
        (0, -2),
        (3, 0),
        (-3, 0),
        (0, 3),
        (0, -3),
    ];
    for (gx, gy) in guards {
        for (dx, dy) in near {
            let (x, y) = (gx + dx, gy + dy);
            if map.cell(x, y) != Some(0) {
                continue;
            }
            session.game.player.x = Fixed::from_int(x) + Fixed::from_ratio(1, 2);
            session.game.player.y = Fixed::from_int(y) + Fixed::from_ratio(1, 2);
            let mut bytes = vec![0u8; MAX_SAVE_BYTES];
            let len = session.save_game(&map, levels, &name, &mut bytes).unwrap();
            bytes.truncate(len);
            let mut trial_map = Map::empty(1, 1).unwrap();
            let mut trial = Session::new(pack, &mut trial_map).unwrap();
            trial.load_game(&mut trial_map, levels, &bytes).unwrap();
            for tic in 1..=20 * 70 {
                play(&mut trial, &mut trial_map, 1);
                if trial.phase() == Phase::GameOver {
                    assert_eq!(trial.world.score, points);
                    return (bytes, tic);
                }
            }
        }
    }
    panic!("no place near a guard on level 1 where the last life ends in 20 s");
}

#[test]
fn a_game_over_with_a_high_score_asks_for_a_name_and_the_next_start_shows_it() {
    use magic_rays::mock_vga::MockVga;
    use magic_rays::scores::{self, Scores};
    use magic_rays::view::VIEW_HEIGHT;
    let dir = scratch_dir("highscore").unwrap();
    std::fs::write(dir.join("MAGICRAY.EXE"), &built().bytes).unwrap();
    let pack = Pack::open(&built().pack[..]).unwrap();
    let levels = LevelsId::of_pack(&pack).unwrap();
    // 5500 points: fourth in the table a first start has (10000, 8000, 6000, 5000, ...).
    let points = 5500;
    let (save, tics) = game_over_save(&pack, &levels, points);
    eprintln!("the host's game ends {tics} tics after the load");
    std::fs::write(dir.join("SAVEGAM0.MRS"), &save).unwrap();
    let run =
        |keys: Vec<KeyEvent>, mouse: Vec<MouseEvent>, shot: Option<(std::path::PathBuf, u32)>| {
            let mut request = Request::new(&dir, "MAGICRAY.EXE /nosound");
            request.cycles = Cycles::Fixed(20_000);
            request.clock = Clock::Emulated;
            request.timeout = RUN_TIMEOUT;
            request.keys = keys;
            request.mouse = mouse;
            request.screenshot = shot.map(|(path, at_ms)| dosbox_x::Screenshot {
                path,
                at_ms: Some(at_ms),
            });
            let outcome = run_alone(&request).unwrap_or_else(|e| panic!("the run failed: {e}"));
            assert_eq!(outcome.exit_code, 0, "{}", outcome.stdout);
        };
    use glfw::{DOWN, ENTER, ESCAPE, SPACE, UP};
    // The first start: F9 on the title loads slot 0 (the quick keys' slot before any other
    // was used); the guard ends the last life; on the high scores the name "ace", Enter;
    // Space leaves the table; then quit through the menu (its cursor on New game).
    let mut keys = Vec::new();
    let at = presses(&mut keys, 2500, &[glfw::F9]);
    // Twice the time the host's game takes, and 3 s more: room for an emulator that falls
    // behind on a loaded host (the name waits for its keys, however late they come).
    let over_ms = at + 2 * tics * 1000 / 70 + 3000;
    presses(
        &mut keys,
        over_ms,
        &[
            glfw::letter(b'a'),
            glfw::letter(b'c'),
            glfw::letter(b'e'),
            ENTER,
            SPACE,
            ESCAPE,
            UP,
            ENTER,
            glfw::letter(b'y'),
        ],
    );
    run(keys, Vec::new(), None);
    let file = std::fs::read(dir.join("MAGICRAY.HI")).expect("the high scores were written");
    let table = Scores::from_bytes(&file).expect("a whole high-score file");
    let entered = table.scores()[3];
    assert_eq!(
        (entered.name.as_bytes(), entered.points, entered.level),
        (&b"ace"[..], points, 1),
        "{table:?}"
    );

    // The second start: Esc, down to High scores, Enter: the table as the host draws it.
    let mut keys = Vec::new();
    let at = presses(
        &mut keys,
        2500,
        &[ESCAPE, DOWN, DOWN, DOWN, DOWN, DOWN, ENTER],
    );
    let shot_at = at + STEP_MS;
    // The right button leaves the table, back to the menu (its cursor on High scores): down
    // twice to Quit, Enter, Y. Had the click not left it, the first Down would, the second
    // would go to Back to title, Enter would close the menu and the run would not end.
    let mut mouse = Vec::new();
    let at = click(&mut mouse, shot_at + STEP_MS, 1);
    presses(&mut keys, at, &[DOWN, DOWN, ENTER, glfw::letter(b'y')]);
    let shot_path = dir.join("SCORES.PNG");
    run(keys, mouse, Some((shot_path.clone(), shot_at)));
    let mut art = magic_rays::hud::HudArt::new();
    pack.load_hud(&mut art).unwrap();
    let mut vga = Box::new(MockVga::new());
    vga.palette = magic_rays_tools::preview::pack_palette(&pack).unwrap();
    scores::draw(&mut *vga, &art, &table, None);
    let pixels = rectangle((0, 320), (0, VIEW_HEIGHT));
    let png = std::fs::read(&shot_path).expect("the screenshot was saved");
    let (dos, host, differ) =
        compare_panels(&shot_levels(&png, &pixels), &host_levels(&vga, &pixels));
    assert_eq!(
        dos, host,
        "the high scores in DOS (hash {dos:#010x}) and on the host ({host:#010x}): {differ} \
         pixels differ"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
