//! The play loop in an emulator, driven through the real keyboard path.
//!
//! DOSBox-X (npm `emulators`) gets key events (hold Right, then Up, then Esc) while the game
//! runs with `/record`. The game writes the controls of every tic and its final state; the
//! host replays the same tics through the core and must land on the very same state, and the
//! tics each key was held must match the schedule within the emulator's timing slack. Probes
//! before and after show that the interrupt vectors came back and DOS still works.

mod common;

use common::{Report, built};
use magic_rays::demo::Demo;
use magic_rays::game::WALK_TURN_STEP;
use magic_rays_tools::dosbox::scratch_dir;
use magic_rays_tools::dosbox_x::{
    self, Clock, ClockZero, Cycles, KeyAction, KeyEvent, Request, glfw,
};

/// How far the tics a key was held may stray from the schedule's 70: the keys are timed in
/// emulated time (the mixer's samples, counted from the game's switch to its video mode),
/// as the game's tics are, so a key lands within a frame of its time, a frame being a tic
/// or two at these cycles; and the mixer's clock is within 0.1% of the PIT's.
const TIC_SLACK: i64 = 4;
/// The emulated speed: fixed, so that the host keeps up and the emulated clock is the
/// emulator's own time (as in `tests/dos_playthrough.rs`).
const CYCLES: u32 = 12_000;

fn key(at_ms: u32, key: u16, action: KeyAction) -> KeyEvent {
    KeyEvent { at_ms, key, action }
}

#[test]
fn keys_sent_to_the_emulator_move_the_player_as_the_core_predicts() {
    let dir = scratch_dir("play").unwrap();
    std::fs::write(dir.join("MAGICRAY.EXE"), &built().bytes).unwrap();
    std::fs::write(
        dir.join("GO.BAT"),
        "MAGICRAY.EXE /probe\r\nCOPY PROBE.TXT BEFORE.TXT\r\nMAGICRAY.EXE /record DEMO.BIN\r\n\
         COPY STATE.TXT PLAYED.TXT\r\nMAGICRAY.EXE /probe\r\nECHO ALIVE >ALIVE.TXT\r\n",
    )
    .unwrap();
    let mut request = Request::new(&dir, "CALL GO.BAT");
    request.timeout = std::time::Duration::from_secs(60);
    request.cycles = Cycles::Fixed(CYCLES);
    request.clock = Clock::Emulated;
    // The probe before the game stays in text mode: the clock starts at the game's mode.
    request.clock_zero = ClockZero::Video;
    request.keys = vec![
        key(1000, glfw::RIGHT, KeyAction::Down),
        key(2000, glfw::RIGHT, KeyAction::Up),
        key(2000, glfw::UP, KeyAction::Down),
        key(3000, glfw::UP, KeyAction::Up),
        key(3500, glfw::ESCAPE, KeyAction::Press),
    ];
    let outcome = dosbox_x::run(&request).unwrap_or_else(|e| panic!("the run failed {e}"));
    let read = |name: &str| {
        std::fs::read(dir.join(name))
            .unwrap_or_else(|_| panic!("{name} missing; output: {}", outcome.stdout))
    };

    // The final state DOS reached equals the host's replay of the recorded tics.
    let demo_bytes = read("DEMO.BIN");
    let demo = Demo::open(&demo_bytes[..]).expect("DEMO.BIN is a demo");
    assert_eq!(demo.level(), 1);
    let state = Report::parse(&read("PLAYED.TXT"));
    let recorded: Vec<_> = (0..demo.tics()).map(|tic| demo.controls(tic)).collect();
    let (start, session) = common::replay_from_level_one(None, &recorded);
    let game = session.game;
    assert_eq!(state.number("game_tics"), u64::from(demo.tics()));
    assert_eq!(u64::from(game.tics), u64::from(demo.tics()));
    for (key, host) in [
        ("x", game.player.x.0.to_string()),
        ("y", game.player.y.0.to_string()),
        ("angle", game.player.angle.to_string()),
    ] {
        assert_eq!(state.get(key), host, "{key} in:\n{}", state.text);
    }

    // The keys were held for about as long as the schedule says, Right before Up.
    let turning: Vec<u32> = (0..demo.tics())
        .filter(|&tic| demo.controls(tic).turn_right)
        .collect();
    let walking: Vec<u32> = (0..demo.tics())
        .filter(|&tic| demo.controls(tic).forward)
        .collect();
    eprintln!(
        "held: Right {} tics, Up {} tics (70 each by the schedule)",
        turning.len(),
        walking.len()
    );
    assert!(
        (turning.len() as i64 - 70).abs() <= TIC_SLACK,
        "turned {} tics",
        turning.len()
    );
    assert!(
        (walking.len() as i64 - 70).abs() <= TIC_SLACK,
        "walked {} tics",
        walking.len()
    );
    assert!(
        turning.last() < walking.first(),
        "Right was released before Up was pressed"
    );
    let turned = game.player.angle.wrapping_sub(start.angle) % 4096;
    assert_eq!(
        u32::from(turned),
        turning.len() as u32 * u32::from(WALK_TURN_STEP) % 4096
    );
    assert!(
        (game.player.x, game.player.y) != (start.x, start.y),
        "walking moved the player"
    );

    // Everything the game hooked was put back, and DOS still runs commands afterwards.
    let before = Report::parse(&read("BEFORE.TXT"));
    let after = Report::parse(&read("PROBE.TXT"));
    for vector in ["vector_08", "vector_09"] {
        assert_eq!(before.get(vector), after.get(vector), "{vector} restored");
    }
    assert_eq!(after.get("video_mode"), "03");
    assert_eq!(String::from_utf8_lossy(&read("ALIVE.TXT")).trim(), "ALIVE");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_tap_of_esc_shorter_than_a_frame_opens_the_menu_whose_quit_ends_the_game() {
    // Esc pressed and let go in the same instant: at 3000 cycles a frame of play takes about
    // a tenth of a second, so the press and the release reach the key ring in one frame. It
    // opens the menu, where Up (round to Quit), Enter and Y end the game.
    let dir = scratch_dir("tap").unwrap();
    std::fs::write(dir.join("MAGICRAY.EXE"), &built().bytes).unwrap();
    std::fs::write(
        dir.join("GO.BAT"),
        "MAGICRAY.EXE /level 1\r\nECHO ALIVE >ALIVE.TXT\r\n",
    )
    .unwrap();
    let mut request = Request::new(&dir, "CALL GO.BAT");
    request.cycles = Cycles::Fixed(3000);
    request.timeout = std::time::Duration::from_secs(45);
    // Well after the game is playing (its start-up takes about two seconds at 3000 cycles,
    // longer on a loaded host), and so long before the timeout that a lost tap shows.
    request.keys = vec![
        key(8000, glfw::ESCAPE, KeyAction::Down),
        key(8000, glfw::ESCAPE, KeyAction::Up),
        key(10_000, glfw::UP, KeyAction::Press),
        key(12_000, glfw::ENTER, KeyAction::Press),
        key(14_000, glfw::letter(b'y'), KeyAction::Press),
    ];
    let outcome = dosbox_x::run(&request)
        .unwrap_or_else(|e| panic!("the game did not end through the menu: {e}"));
    assert_eq!(outcome.exit_code, 0, "{}", outcome.stdout);
    assert!(
        dir.join("ALIVE.TXT").exists(),
        "DOS went on after the game: {}",
        outcome.stdout
    );
    let _ = std::fs::remove_dir_all(&dir);
}
