//! The play loop in an emulator, driven through the real keyboard path.
//!
//! DOSBox-X (npm `emulators`) gets key events (hold Right, then Up, then Esc) while the game
//! runs with `/record`. The game writes the controls of every tic and its final state; the
//! host replays the same tics through the core and must land on the very same state, and the
//! tics each key was held must match the schedule within the emulator's timing slack. Probes
//! before and after show that the interrupt vectors came back and DOS still works.

mod common;

use common::{Report, built};
use magic_rays::controls::Controls;
use magic_rays::game::{Game, WALK_TURN_STEP};
use magic_rays::map::Map;
use magic_rays::pack::Pack;
use magic_rays::world::{Art, World};
use magic_rays_tools::dosbox::scratch_dir;
use magic_rays_tools::dosbox_x::{self, KeyAction, KeyEvent, Request, glfw};

/// How far the tics a key was held may stray from the schedule (0.5 s): key events are
/// timed by the host's clock, the game by the emulated PIT.
const TIC_SLACK: i64 = 35;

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
    request.timeout = std::time::Duration::from_secs(40);
    request.keys = vec![
        key(1500, glfw::RIGHT, KeyAction::Down),
        key(2500, glfw::RIGHT, KeyAction::Up),
        key(2500, glfw::UP, KeyAction::Down),
        key(3500, glfw::UP, KeyAction::Up),
        key(4000, glfw::ESCAPE, KeyAction::Press),
    ];
    let outcome = dosbox_x::run(&request).unwrap_or_else(|e| panic!("DOSBox-X run failed: {e}"));
    let read = |name: &str| {
        std::fs::read(dir.join(name))
            .unwrap_or_else(|_| panic!("{name} missing; output: {}", outcome.stdout))
    };

    // The final state DOS reached equals the host's replay of the recorded tics.
    let demo = read("DEMO.BIN");
    let state = Report::parse(&read("PLAYED.TXT"));
    let pack = Pack::open(&built().pack[..]).unwrap();
    let mut map = Map::empty(1, 1).unwrap();
    let info = pack.load_level(0, &mut map).unwrap();
    let mut world = World::new(Art::from_pack(&pack).unwrap());
    world.load(&pack, 0, info.thing_count).unwrap();
    let mut game = Game::new(map.start);
    for &byte in &demo {
        world.update(&mut game, &mut map, &Controls::from_byte(byte), 1);
    }
    assert_eq!(state.number("tics"), demo.len() as u64);
    assert_eq!(game.tics as u64, demo.len() as u64);
    assert_eq!(
        state.get("x"),
        game.player.x.0.to_string(),
        "{}",
        state.text
    );
    assert_eq!(
        state.get("y"),
        game.player.y.0.to_string(),
        "{}",
        state.text
    );
    assert_eq!(
        state.get("angle"),
        game.player.angle.to_string(),
        "{}",
        state.text
    );

    // The keys were held for about as long as the schedule says, Right before Up.
    let turning: Vec<usize> = (0..demo.len())
        .filter(|&i| Controls::from_byte(demo[i]).turn_right)
        .collect();
    let walking: Vec<usize> = (0..demo.len())
        .filter(|&i| Controls::from_byte(demo[i]).forward)
        .collect();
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
    let turned = game.player.angle.wrapping_sub(map.start.angle) % 4096;
    assert_eq!(
        u32::from(turned),
        turning.len() as u32 * u32::from(WALK_TURN_STEP) % 4096
    );
    let start = Game::new(map.start).player;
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
