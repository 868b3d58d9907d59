//! The BIOS clock keeps its time while the game runs its 700 Hz timer and plays its music,
//! midnight included.
//!
//! In DOSBox-X the clock is set to ten seconds before midnight; the game plays for about six
//! seconds, then a tiny program that only waits for a key (and hooks nothing) for about six
//! more. Both stretches must advance the clock alike, and the clock must pass midnight. If the
//! game's INT 8 handler did not hand the BIOS its 18.2 Hz ticks, the first stretch would come
//! out too short (ticks lost) or too long (chained at 70 or 700 Hz). The emulated PC has an
//! AdLib (an OPL2 at 0x388), so the level's music plays through the first stretch. DOSBox-X's DOS does not advance
//! the date at midnight even without the game (seen here), so only the time is checked.

mod common;

use common::{WAIT_FOR_KEY_COM, built, seconds_after_midnight};
use magic_rays_tools::dosbox::scratch_dir;
use magic_rays_tools::dosbox_x::{KeyAction, KeyEvent, Request, glfw};

#[test]
fn the_bios_clock_runs_true_through_the_game_and_past_midnight() {
    let dir = scratch_dir("clock").unwrap();
    std::fs::write(dir.join("MAGICRAY.EXE"), &built().bytes).unwrap();
    std::fs::write(dir.join("WAIT.COM"), WAIT_FOR_KEY_COM).unwrap();
    std::fs::write(
        dir.join("GO.BAT"),
        "TIME 23:59:50\r\nMAGICRAY.EXE /level 1 /nosound\r\nTIME /T >AFTER1.TXT\r\n\
         WAIT.COM\r\nTIME /T >AFTER2.TXT\r\n",
    )
    .unwrap();
    let mut request = Request::new(&dir, "CALL GO.BAT");
    request.timeout = std::time::Duration::from_secs(60);
    request.settings = vec![
        ("sblaster.sbtype".to_owned(), "sb16".to_owned()),
        ("sblaster.oplmode".to_owned(), "opl2".to_owned()),
    ];
    request.keys = vec![
        KeyEvent {
            at_ms: 5000,
            key: glfw::ESCAPE,
            action: KeyAction::Press,
        },
        // Esc opens the menu: up to Quit, Enter, Y end the game at about six seconds.
        KeyEvent {
            at_ms: 5400,
            key: glfw::UP,
            action: KeyAction::Press,
        },
        KeyEvent {
            at_ms: 5800,
            key: glfw::ENTER,
            action: KeyAction::Press,
        },
        KeyEvent {
            at_ms: 6200,
            key: glfw::letter(b'y'),
            action: KeyAction::Press,
        },
        KeyEvent {
            at_ms: 12_200,
            key: glfw::ESCAPE,
            action: KeyAction::Press,
        },
    ];
    let outcome = common::run_dosbox_x(&request, || {
        for name in ["AFTER1.TXT", "AFTER2.TXT"] {
            let _ = std::fs::remove_file(dir.join(name));
        }
    });
    let read = |name: &str| {
        std::fs::read_to_string(dir.join(name))
            .unwrap_or_else(|_| panic!("{name} missing; output: {}", outcome.stdout))
    };
    let start = seconds_after_midnight("23:59:50");
    let after_game = seconds_after_midnight(&read("AFTER1.TXT"));
    let after_wait = seconds_after_midnight(&read("AFTER2.TXT"));
    let day = 24 * 3600;
    let game_stretch = (after_game - start).rem_euclid(day);
    let wait_stretch = (after_wait - after_game).rem_euclid(day);
    assert!(after_wait < 60, "the clock passed midnight: {after_wait} s");
    // Emulated time follows the host's clock only roughly (slower on a loaded machine), so
    // the two stretches are compared with each other, not with the six seconds asked for.
    assert!(
        (2..=20).contains(&game_stretch),
        "the game's six seconds took {game_stretch} s of BIOS time"
    );
    let slack = (wait_stretch / 3).max(2);
    assert!(
        (game_stretch - wait_stretch).abs() <= slack,
        "game {game_stretch} s against plain DOS {wait_stretch} s"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
