//! The menus image's services (the `menus` feature; see [`super::segments`]): the menu's
//! frames, the saved games and their files, the options file and the high scores.
//!
//! Why here: the main code segment has no room for them, and none of this runs while a
//! frame of play is made. The main image keeps the [`MenuState`] and the game and calls in
//! once a frame while the menus are shown; what it must do afterwards (start a game, redraw
//! everything after a load, quit) comes back as a [`MenuOutcome`].
//!
//! The mouse works the menu here too (when the main image found one and the options have it
//! on): its motion moves the core's [`Pointer`], drawn over the page; over an item the
//! cursor goes there, the left button chooses, the right one is Esc.
//!
//! Files, next to the program (the current directory): `SAVEGAMn.MRS` for slot n,
//! `MAGICRAY.CFG` for the options, `MAGICRAY.HI` for the high scores. Each is written to a
//! temporary name and renamed over the old one only when complete ([`AtomicFile`]), so a
//! refused write leaves the old file as it was; a refusal shows its message and the game
//! goes on.

use magic_rays::config::{self, CONFIG_MAX_BYTES};
use magic_rays::controls::{scancode, typed_character};
use magic_rays::menu::{EMPTY_SLOT_MESSAGE, Menu, MenuAction, MenuInput, SlotState};
use magic_rays::pointer::Pointer;
use magic_rays::save::{self, LevelsId, SLOTS, SlotName};
use magic_rays::scores::{self, Score, Scores};
use magic_rays::typing::{NameEntry, Typing};

use super::int21::{self, AtomicFile};
use super::mouse;
use super::segments::{
    EffectsCall, MenuFrameCall, MenuOutcome, MenuScreen, MenuState, MenusStartCall, NOTICE_LEN,
    SERVICE_EFFECTS, SERVICE_GAME_ENDED, SERVICE_MENU_FRAME, SERVICE_MENUS_START, SERVICE_QUICK,
};
use super::sound_cards;

/// The options file's name, NUL-terminated for DOS.
const CONFIG_FILE: &[u8; 13] = b"MAGICRAY.CFG\0";
/// The high scores' file name, NUL-terminated for DOS.
const SCORES_FILE: &[u8; 12] = b"MAGICRAY.HI\0";
/// The message when a saved game's file cannot be written.
const WRITE_REFUSED: &str = "DOS REFUSED THE FILE";
/// Bytes of the buffer a saved game is read into and made in, on the stack. Smaller than
/// the largest save there could be ([`save::MAX_SAVE_BYTES`], 14,268 bytes: a 64x64 level
/// with every array full), which does not fit beside the play loop's 28 KiB frame: a game
/// whose save would be larger is refused with "NO ROOM FOR THE SAVE" (the old file kept),
/// and a longer file is read cut short and refused. The levels' saves take about 1.2 KB.
const SAVE_BUFFER_BYTES: usize = 10 * 1024;
/// The status line after a quick save.
const QUICK_SAVED: &[u8] = b"GAME SAVED";
/// The status line after a quick load.
const QUICK_LOADED: &[u8] = b"GAME LOADED";

/// Serves one far call of the menus image.
pub fn serve(service: u32, argument: u32) {
    match service {
        SERVICE_MENUS_START => {
            // SAFETY: for this service the argument is a pointer to the caller's
            // `MenusStartCall`, whose references are the caller's live values.
            let call = unsafe { &mut *(argument as *mut MenusStartCall<'_>) };
            start(call);
        }
        SERVICE_MENU_FRAME | SERVICE_GAME_ENDED | SERVICE_QUICK => {
            // SAFETY: for these services the argument is a pointer to the caller's
            // `MenuFrameCall`, whose references are the caller's live values, which nothing
            // else touches during the call.
            let call = unsafe { &mut *(argument as *mut MenuFrameCall<'_>) };
            call.outcome = MenuOutcome::Stay;
            match service {
                SERVICE_MENU_FRAME => frame(call),
                SERVICE_GAME_ENDED => game_ended(call),
                _ => quick(call),
            }
        }
        SERVICE_EFFECTS => {
            // SAFETY: for this service the argument is a pointer to the caller's
            // `EffectsCall`, whose pack is the caller's live value.
            let call = unsafe { &mut *(argument as *mut EffectsCall<'_>) };
            sound_cards::set_up_effects(call);
        }
        _ => panic!("a service the menus segment does not have"),
    }
}

/// The NUL-terminated file name of `slot`.
fn slot_file(slot: u8) -> [u8; 13] {
    let mut name = [0u8; 13];
    if let Some(plain) = save::file_name(slot) {
        name[..12].copy_from_slice(&plain);
    }
    name
}

/// Reads the file `name` (NUL-terminated) into `out`: the bytes read, or `None` when there
/// is no such file or DOS refuses it. A file longer than `out` comes back cut to its length
/// (whoever checks it finds it cut or damaged).
fn read_file<'a>(name: &[u8], out: &'a mut [u8]) -> Option<&'a [u8]> {
    let handle = int21::open_read(name).ok()?;
    let mut len = 0;
    let read = loop {
        match int21::read(handle, &mut out[len..]) {
            Ok(0) => break true,
            Ok(n) => {
                len += usize::from(n);
                if len == out.len() {
                    break true;
                }
            }
            Err(_) => break false,
        }
    };
    let _ = int21::close(handle);
    read.then_some(&out[..len])
}

/// Writes `bytes` as the whole file `name` (NUL-terminated): complete, or the old file kept.
fn write_file(name: &[u8], bytes: &[u8]) -> Result<(), int21::DosError> {
    let file = AtomicFile::create(name)?;
    file.write(bytes)?;
    file.commit()
}

/// Puts `parts` on the status line, in capitals, without the characters the font lacks.
fn set_notice(state: &mut MenuState, parts: &[&[u8]]) {
    let mut len = 0;
    for &byte in parts.iter().flat_map(|part| part.iter()) {
        if len == NOTICE_LEN {
            break;
        }
        if byte != b'`' {
            state.notice[len] = byte.to_ascii_uppercase();
            len += 1;
        }
    }
    state.notice_len = len as u8;
}

/// What a slot's file holds, as the menu lists it.
fn slot_state(slot: u8, levels: &LevelsId, buffer: &mut [u8]) -> SlotState {
    match read_file(&slot_file(slot), buffer) {
        None => SlotState::Empty,
        Some(file) => match save::read_header(file, levels) {
            Ok(header) => SlotState::Named(header.name),
            Err(error) => SlotState::Refused(error),
        },
    }
}

/// Start of play: the options file (missing: the defaults; the first bad line goes to the
/// status line), the high scores (missing or refused: the table's own), the levels a save
/// must be for, and each slot's header.
fn start(call: &mut MenusStartCall<'_>) {
    let empty = MenuState {
        menu: Menu::new(config::Options::DEFAULT, false),
        screen: MenuScreen::Closed,
        scores: Scores::DEFAULT,
        scores_return: MenuScreen::Closed,
        typing: None,
        entry: NameEntry::new(),
        levels: LevelsId {
            count: 0,
            fingerprint: 0,
        },
        last_slot: 0,
        notice: [0; NOTICE_LEN],
        notice_len: 0,
        pointer: Pointer::CENTRE,
    };
    // SAFETY: the caller's place for the state, which it lends for the call and reads only
    // after this service wrote it whole.
    let state = unsafe {
        call.state.write(empty);
        &mut *call.state
    };
    read_options(state);
    read_scores(state);
    state.levels = LevelsId::of_pack(call.pack).unwrap_or(LevelsId {
        count: 0,
        fingerprint: 0,
    });
    read_slots(state);
}

// The functions below each hold a file's buffer: out of line, so that no two buffers are
// on the stack at once (the caller's stack holds the play loop's game, and a saved game's
// buffer is 14 KiB).

/// Reads the options file into a new menu.
#[inline(never)]
fn read_options(state: &mut MenuState) {
    let mut text = [0u8; CONFIG_MAX_BYTES];
    let mut first_bad = None;
    let options = match read_file(CONFIG_FILE, &mut text) {
        Some(text) => config::parse(text, |bad| {
            first_bad.get_or_insert(bad);
        }),
        None => config::Options::DEFAULT,
    };
    if let Some(bad) = first_bad {
        let mut digits = [0u8; 10];
        let line = magic_rays::hud::decimal(bad.line, 1, &mut digits);
        set_notice(
            state,
            &[
                b"MAGICRAY.CFG LINE ",
                line,
                b": ",
                bad.problem.message().as_bytes(),
            ],
        );
    }
    state.menu = Menu::new(options, false);
}

/// Reads the high scores.
#[inline(never)]
fn read_scores(state: &mut MenuState) {
    let mut bytes = [0u8; scores::FILE_LEN];
    state.scores = read_file(SCORES_FILE, &mut bytes)
        .and_then(|file| Scores::from_bytes(file).ok())
        .unwrap_or(Scores::DEFAULT);
}

/// Reads each slot's header.
#[inline(never)]
fn read_slots(state: &mut MenuState) {
    let mut buffer = [0u8; SAVE_BUFFER_BYTES];
    for slot in 0..SLOTS {
        let found = slot_state(slot, &state.levels, &mut buffer);
        state.menu.set_slot(slot, found);
    }
}

/// Saves the game in `slot` as `name`; a refusal's message for the menu.
#[inline(never)]
fn save_slot(call: &mut MenuFrameCall<'_>, slot: u8, name: &SlotName) -> Result<(), &'static str> {
    let mut buffer = [0u8; SAVE_BUFFER_BYTES];
    let state = &mut *call.state;
    let len = call
        .session
        .save_game(call.map, &state.levels, name, &mut buffer)
        .map_err(|error| error.message())?;
    write_file(&slot_file(slot), &buffer[..len]).map_err(|_| WRITE_REFUSED)?;
    state.menu.set_slot(slot, SlotState::Named(*name));
    state.last_slot = slot;
    Ok(())
}

/// Loads the game in `slot` into the session and the map; a refusal's message for the
/// menu (a slot with no file: [`EMPTY_SLOT_MESSAGE`]).
#[inline(never)]
fn load_slot(call: &mut MenuFrameCall<'_>, slot: u8) -> Result<(), &'static str> {
    let mut buffer = [0u8; SAVE_BUFFER_BYTES];
    let state = &mut *call.state;
    let file = read_file(&slot_file(slot), &mut buffer).ok_or(EMPTY_SLOT_MESSAGE)?;
    let result = call.session.load_game(call.map, &state.levels, file);
    let found = match result {
        Ok(name) => SlotState::Named(name),
        Err(error) => SlotState::Refused(error),
    };
    state.menu.set_slot(slot, found);
    result
        .map(|_| state.last_slot = slot)
        .map_err(|error| error.message())
}

/// One frame of the menus: the keys handled, then the mouse, then the page drawn over the
/// view (with the pointer over the menu).
fn frame(call: &mut MenuFrameCall<'_>) {
    if call.opening {
        let in_game = call.session.phase() == magic_rays::session::Phase::Playing;
        call.state.menu.open(in_game);
        call.state.screen = MenuScreen::Menu;
        call.state.pointer = Pointer::CENTRE;
        if call.mouse {
            // What moved and what was clicked in play is not the menu's.
            let _ = (
                mouse::pointer_motion(),
                mouse::presses(0),
                mouse::presses(1),
            );
        }
    }
    for index in 0..usize::from(call.count).min(call.pressed.len()) {
        let key = call.pressed[index];
        match call.state.screen {
            MenuScreen::Menu => menu_key(call, key),
            MenuScreen::Scores => scores_key(call, key),
            MenuScreen::Closed => {}
        }
        if call.outcome != MenuOutcome::Stay || call.state.screen == MenuScreen::Closed {
            break;
        }
    }
    if call.mouse && call.outcome == MenuOutcome::Stay {
        menu_mouse(call);
    }
    let state = &*call.state;
    match state.screen {
        MenuScreen::Menu => {
            state.menu.draw(call.frame, call.art);
            if call.mouse {
                state.pointer.draw(call.frame, &call.art.colours);
            }
        }
        MenuScreen::Scores => scores::draw(
            call.frame,
            call.art,
            &state.scores,
            state.typing.map(usize::from),
        ),
        MenuScreen::Closed => {}
    }
}

/// The mouse in the menus: its motion moves the pointer (over an item, the cursor goes
/// there), the left button chooses the item under it, the right one is Esc; on the high
/// scores, with no name being typed, either button goes back.
fn menu_mouse(call: &mut MenuFrameCall<'_>) {
    let (across, down) = mouse::pointer_motion();
    let click = mouse::presses(0) > 0;
    let back = mouse::presses(1) > 0;
    match call.state.screen {
        MenuScreen::Menu => {
            let moved = (across, down) != (0, 0);
            call.state.pointer = call.state.pointer.moved(across, down);
            if moved || click {
                let (x, y) = call.state.pointer.place();
                let action = call.state.menu.handle(MenuInput::Pointer { x, y, click });
                act(call, action);
            }
            if back && call.outcome == MenuOutcome::Stay && call.state.screen == MenuScreen::Menu {
                menu_key(call, scancode::ESC);
            }
        }
        MenuScreen::Scores if call.state.typing.is_none() && (click || back) => {
            call.state.screen = call.state.scores_return;
        }
        _ => {}
    }
}

/// A key pressed on the menu.
fn menu_key(call: &mut MenuFrameCall<'_>, key: u8) {
    let character = typed_character(key, call.shifted).unwrap_or(0);
    let action = call.state.menu.handle(MenuInput::Key {
        index: key,
        character,
    });
    act(call, action);
}

/// Does what the menu's `action` says.
fn act(call: &mut MenuFrameCall<'_>, action: MenuAction) {
    match action {
        MenuAction::Nothing => {}
        MenuAction::Resume => call.state.screen = MenuScreen::Closed,
        MenuAction::NewGame(difficulty) => {
            call.state.screen = MenuScreen::Closed;
            call.outcome = MenuOutcome::NewGame(difficulty);
        }
        MenuAction::Load(slot) => match load_slot(call, slot) {
            Ok(()) => {
                call.state.screen = MenuScreen::Closed;
                call.outcome = MenuOutcome::Loaded;
            }
            Err(message) => call.state.menu.show_message(message),
        },
        MenuAction::Save { slot, name } => match save_slot(call, slot, &name) {
            Ok(()) => call.state.screen = MenuScreen::Closed,
            Err(message) => call.state.menu.show_message(message),
        },
        MenuAction::OptionsChanged => write_options(call.state),
        MenuAction::ShowScores => {
            call.state.typing = None;
            call.state.screen = MenuScreen::Scores;
            call.state.scores_return = MenuScreen::Menu;
        }
        MenuAction::Quit => call.outcome = MenuOutcome::Quit,
    }
}

/// Writes the options file with the menu's options (a refusal shows in the menu).
#[inline(never)]
fn write_options(state: &mut MenuState) {
    let mut text = [0u8; CONFIG_MAX_BYTES];
    let written = config::write(state.menu.options(), &mut text)
        .map(|len| write_file(CONFIG_FILE, &text[..len]));
    if !matches!(written, Some(Ok(()))) {
        state.menu.show_message("OPTIONS NOT WRITTEN");
    }
}

/// A key pressed on the high scores: the name typed, or any key going back.
fn scores_key(call: &mut MenuFrameCall<'_>, key: u8) {
    let state = &mut *call.state;
    let Some(rank) = state.typing else {
        state.screen = state.scores_return;
        return;
    };
    let character = typed_character(key, call.shifted).unwrap_or(0);
    let typing = state.entry.press(key, character);
    state.scores.set_name(usize::from(rank), state.entry.name());
    if matches!(typing, Typing::Done | Typing::Cancelled) {
        state.typing = None;
        if write_file(SCORES_FILE, &state.scores.to_bytes()).is_err() {
            set_notice(state, &[b"HIGH SCORES NOT WRITTEN"]);
        }
    }
}

/// The game ended: its score goes into the table (then its name is typed) and the table is
/// shown.
fn game_ended(call: &mut MenuFrameCall<'_>) {
    if call.mouse {
        // The shots of the last fight are not clicks on the table.
        let _ = (mouse::presses(0), mouse::presses(1));
    }
    let state = &mut *call.state;
    let score = Score {
        name: SlotName::EMPTY,
        points: call.session.world.score,
        level: call.session.level(),
    };
    state.typing = state.scores.insert(score).map(|rank| rank as u8);
    state.entry = NameEntry::new();
    state.screen = MenuScreen::Scores;
    state.scores_return = MenuScreen::Closed;
}

/// F5 saves in the last slot used (under its name, or `SLOT n`), F9 loads it; what
/// happened goes to the status line.
fn quick(call: &mut MenuFrameCall<'_>) {
    let slot = call.state.last_slot;
    let result = if call.quick_save {
        let name = match call.state.menu.slot(slot) {
            Some(SlotState::Named(name)) => name,
            _ => SlotName::new(&[b'S', b'L', b'O', b'T', b' ', b'0' + slot])
                .unwrap_or(SlotName::EMPTY),
        };
        save_slot(call, slot, &name).map(|()| QUICK_SAVED)
    } else {
        load_slot(call, slot).map(|()| {
            call.outcome = MenuOutcome::Loaded;
            QUICK_LOADED
        })
    };
    let line: &[u8] = match result {
        Ok(line) => line,
        Err(message) => message.as_bytes(),
    };
    set_notice(call.state, &[line]);
}
