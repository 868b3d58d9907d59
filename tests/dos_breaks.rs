//! Ctrl-C and Ctrl-Break during play, in DOSBox-X with keys sent through the emulator's
//! keyboard: neither ends the game behind its back (it ends on its own Esc, writing its
//! recording and state), and after it DOS works and the BIOS clock runs at 18.2 Hz again.
//!
//! A control run first shows that the emulator delivers a break to DOS at all: a program
//! that only asks DOS whether a key is waiting (INT 21h AH=0Bh, which checks for a break) and
//! never ends by itself is ended by Ctrl-Break, or the run times out. (DOSBox-X's own DOS
//! does not end it on a Ctrl-C typed to it, seen here; the game gets both anyway.)
//!
//! DOSBox-X puts a key in the BIOS's buffer for Ctrl-Break even while the game's keyboard
//! handler has the keyboard (seen here: a wait for a key after the game ended at once); the
//! game empties that buffer as it leaves, so the wait after it waits for its own key.

mod common;

use std::time::Duration;

use common::{WAIT_FOR_KEY_COM, built, seconds_after_midnight};
use magic_rays::demo::Demo;
use magic_rays_tools::dosbox::scratch_dir;
use magic_rays_tools::dosbox_x::{self, KeyAction, KeyEvent, Request, glfw};

/// `mov ah, 0Bh` / `int 21h` / `jmp` back: polls DOS for a key, forever, until a break.
const POLL_UNTIL_BREAK_COM: &[u8] = &[0xB4, 0x0B, 0xCD, 0x21, 0xEB, 0xFA];
fn key(at_ms: u32, key: u16, action: KeyAction) -> KeyEvent {
    KeyEvent { at_ms, key, action }
}

/// Ctrl held from `at_ms` while C is pressed, then Pause (Ctrl-Break).
fn ctrl_c_and_break(at_ms: u32) -> [KeyEvent; 4] {
    [
        key(at_ms, glfw::LEFT_CONTROL, KeyAction::Down),
        key(at_ms + 200, glfw::letter(b'c'), KeyAction::Press),
        key(at_ms + 500, glfw::PAUSE, KeyAction::Press),
        key(at_ms + 800, glfw::LEFT_CONTROL, KeyAction::Up),
    ]
}

#[test]
fn the_emulator_delivers_ctrl_break_to_dos() {
    let dir = scratch_dir("ctrl_break").unwrap();
    std::fs::write(dir.join("POLL.COM"), POLL_UNTIL_BREAK_COM).unwrap();
    let mut request = Request::new(&dir, "POLL.COM");
    request.timeout = Duration::from_secs(30);
    request.keys = ctrl_c_and_break(2000).to_vec();
    dosbox_x::run(&request).unwrap_or_else(|e| panic!("Ctrl-Break did not end the poll: {e}"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn ctrl_c_and_ctrl_break_in_play_neither_end_the_game_nor_outlive_it() {
    let dir = scratch_dir("breaks").unwrap();
    std::fs::write(dir.join("MAGICRAY.EXE"), &built().bytes).unwrap();
    std::fs::write(dir.join("WAIT.COM"), WAIT_FOR_KEY_COM).unwrap();
    std::fs::write(
        dir.join("GO.BAT"),
        "MAGICRAY.EXE /record RUN.DEM /nosound\r\nCOPY STATE.TXT PLAYED.TXT\r\n\
         TIME 12:00:00\r\nWAIT.COM\r\nTIME /T >AFTER.TXT\r\nECHO ALIVE >ALIVE.TXT\r\n",
    )
    .unwrap();
    let mut request = Request::new(&dir, "CALL GO.BAT");
    request.timeout = Duration::from_secs(60);
    // The game has started well before 6 s (about 2 s on a loaded host) and plays on
    // through both breaks until Esc at 9 s; the wait after it ends on Esc at 15 s.
    request.keys = ctrl_c_and_break(6000)
        .into_iter()
        .chain([
            key(9000, glfw::ESCAPE, KeyAction::Press),
            key(15_000, glfw::ESCAPE, KeyAction::Press),
        ])
        .collect();
    let outcome = dosbox_x::run(&request).unwrap_or_else(|e| panic!("DOSBox-X: {e}"));
    let read = |name: &str| {
        std::fs::read(dir.join(name))
            .unwrap_or_else(|_| panic!("no {name}; output: {}", outcome.stdout))
    };
    // The game ended on its Esc: its recording and state were written, so no break ended it.
    let demo_bytes = read("RUN.DEM");
    let demo = Demo::open(&demo_bytes[..]).expect("RUN.DEM is a demo");
    assert!(
        demo.tics() > 70,
        "the game played on through the breaks: {} tics",
        demo.tics()
    );
    assert!(!read("PLAYED.TXT").is_empty());
    // DOS works after it, and its clock runs true: the wait took about 6 s of the host's
    // clock (a timer left at 70 Hz would make it about 23 s).
    assert!(dir.join("ALIVE.TXT").exists(), "{}", outcome.stdout);
    let waited = seconds_after_midnight(&String::from_utf8_lossy(&read("AFTER.TXT")))
        - seconds_after_midnight("12:00:00");
    assert!(
        (3..=10).contains(&waited),
        "the wait took {waited} s by the BIOS clock"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
