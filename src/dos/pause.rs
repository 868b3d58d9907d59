//! The play loop's side of the menus (the main image): the [`MenuState`] it keeps, the far
//! calls into the menus segment (`super::menus`), the controls from the options' key
//! bindings and the mouse, and the quick keys.
//!
//! Why apart from the loop: the loop only asks, once a frame, whether the menus are shown
//! ([`Pause::frame`] draws them and says what to do) and what the controls are
//! ([`Pause::controls`]); all else about menus, files and options lives in the menus
//! segment, so the main code segment carries only these calls.
//!
//! The mouse goes into the controls as turn keys held for whole tics: its motion (mickeys,
//! times the speed option) fills a store, and each frame turns while the store holds a
//! tic's worth, taking one tic's worth from it for each tic the frame plays. A recorded demo
//! (two controls bytes a tic) therefore replays a mouse's turn exactly. While the menus are
//! shown the menus segment reads the mouse itself, for its pointer; the loop only says
//! whether there is one to read.

use core::mem::MaybeUninit;

use magic_rays::config::Options as Settings;
use magic_rays::controls::{Controls, KeyTable, scancode};
use magic_rays::session::Phase;

use magic_rays::pack::Pack;

use super::far::FarBlock;
use super::mouse;
use super::run::Run;
use super::segments::{
    self, MenuFrameCall, MenuOutcome, MenuScreen, MenuState, MenusStartCall, NOTICE_LEN,
    PRESSED_KEYS, SERVICE_GAME_ENDED, SERVICE_MENU_FRAME, SERVICE_MENUS_START, SERVICE_QUICK,
};

/// Scancode of F5, the quick save.
pub const F5: u8 = 0x3F;
/// Scancode of F9, the quick load.
pub const F9: u8 = 0x43;
/// Mickeys times the speed (1 to 10) that turn for one tic.
const MOUSE_TURN_STEP: i32 = 48;
/// The most tics of turning the store holds: a fling turns for half a second at most.
const MOUSE_STORE_TICS: i32 = 35;

/// The keys that went down this frame, for the menus.
pub struct Pressed {
    /// Their key-table indices.
    pub keys: [u8; PRESSED_KEYS],
    /// How many.
    pub count: u8,
}

impl Pressed {
    /// None yet.
    pub const fn new() -> Self {
        Self {
            keys: [0; PRESSED_KEYS],
            count: 0,
        }
    }

    /// Adds `index` (past [`PRESSED_KEYS`], the key is dropped).
    pub fn push(&mut self, index: u8) {
        if let Some(place) = self.keys.get_mut(usize::from(self.count)) {
            *place = index;
            self.count += 1;
        }
    }
}

/// The menus' state and the mouse's, for the play loop.
pub struct Pause {
    /// Made by the menus segment ([`Pause::start`]), which holds the code that builds it.
    state: MaybeUninit<MenuState>,
    mouse: bool,
    mouse_store: i32,
    /// The buttons held over from the menus (the click that closed them): ignored in play
    /// until they are let go, so that choosing New game does not fire the first shot.
    held_over: u16,
}

impl Pause {
    /// Reads the options, the high scores and the slots (in the menus segment) and finds
    /// the mouse.
    pub fn start(pack: &Pack<FarBlock>) -> Self {
        let mut pause = Self {
            state: MaybeUninit::uninit(),
            mouse: mouse::detect(),
            mouse_store: 0,
            held_over: 0,
        };
        let mut call = MenusStartCall {
            state: pause.state.as_mut_ptr(),
            pack,
        };
        segments::call_menus(SERVICE_MENUS_START, (&raw mut call) as u32);
        pause
    }

    /// The menus' state.
    fn state(&self) -> &MenuState {
        // SAFETY: `start` had the menus segment write the whole state before it returned
        // (a panic there ends the program), and nothing makes it uninitialised again.
        unsafe { self.state.assume_init_ref() }
    }

    /// The menus' state, to change.
    fn state_mut(&mut self) -> &mut MenuState {
        // SAFETY: as in `state`.
        unsafe { self.state.assume_init_mut() }
    }

    /// The options as set.
    pub fn settings(&self) -> &Settings {
        self.state().menu.options()
    }

    /// Whether the menus (or the high scores) are shown.
    pub fn shown(&self) -> bool {
        self.state().screen != MenuScreen::Closed
    }

    /// Takes the status line's notice, if the menus left one: copied into `out`, its length.
    pub fn take_notice(&mut self, out: &mut [u8; NOTICE_LEN]) -> Option<usize> {
        let state = self.state_mut();
        let len = usize::from(core::mem::take(&mut state.notice_len));
        *out = state.notice;
        (len > 0).then_some(len)
    }

    /// The controls of this frame of `tics` tics: the keys through the options' bindings,
    /// then, with `mouse` (not in a replay, whose controls are the demo's), the mouse when
    /// it is on: its motion turns, its left button fires, its right one walks forward (a
    /// button still held from the menus only once it was let go).
    pub fn controls(&mut self, keys: &KeyTable, tics: u32, mouse: bool) -> Controls {
        let settings = *self.settings();
        let mut controls = Controls::from_bindings(keys, &settings.bindings);
        if !(mouse && self.mouse && settings.mouse) {
            return controls;
        }
        let speed = i32::from(settings.mouse_speed) + 1;
        let limit = MOUSE_TURN_STEP * MOUSE_STORE_TICS;
        self.mouse_store =
            (self.mouse_store + i32::from(mouse::motion()) * speed).clamp(-limit, limit);
        let spent = MOUSE_TURN_STEP * tics as i32;
        if self.mouse_store >= MOUSE_TURN_STEP {
            controls.turn_right |= !controls.turn_left;
            self.mouse_store = (self.mouse_store - spent).max(0);
        } else if self.mouse_store <= -MOUSE_TURN_STEP {
            controls.turn_left |= !controls.turn_right;
            self.mouse_store = (self.mouse_store + spent).min(0);
        }
        let held = mouse::buttons();
        self.held_over &= held;
        let buttons = held & !self.held_over;
        controls.fire |= buttons & mouse::LEFT_BUTTON != 0;
        controls.forward |= buttons & mouse::RIGHT_BUTTON != 0 && !controls.backward;
        controls
    }

    /// One far call into the menus segment with the loop's values.
    fn call(
        &mut self,
        service: u32,
        run: &mut Run<'_>,
        pressed: &Pressed,
        shifted: bool,
        opening: bool,
        quick_save: bool,
    ) -> MenuOutcome {
        let mouse = self.mouse && self.settings().mouse;
        let mut call = MenuFrameCall {
            state: self.state_mut(),
            session: &mut *run.session,
            map: &mut *run.map,
            frame: &mut *run.frame,
            art: run.art,
            pressed: pressed.keys,
            count: pressed.count,
            shifted,
            opening,
            quick_save,
            mouse,
            outcome: MenuOutcome::Stay,
        };
        segments::call_menus(service, (&raw mut call) as u32);
        call.outcome
    }

    /// A frame of the menus, or none: with the menus shown, or opening them when Esc went
    /// down, the keys `pressed` go to them and they are drawn over the view already in the
    /// page; `None` when the game plays this frame.
    pub fn frame(
        &mut self,
        run: &mut Run<'_>,
        pressed: &Pressed,
        keys: &KeyTable,
    ) -> Option<MenuOutcome> {
        let escape = pressed.keys[..usize::from(pressed.count)].contains(&scancode::ESC);
        let opening = !self.shown() && escape;
        if !self.shown() && !opening {
            return None;
        }
        let shifted = keys.is_held(scancode::LEFT_SHIFT) || keys.is_held(scancode::RIGHT_SHIFT);
        // The key that opens the menu is not one of its keys.
        let keys_now = if opening { &Pressed::new() } else { pressed };
        self.held_over = mouse::LEFT_BUTTON | mouse::RIGHT_BUTTON;
        run.draw();
        Some(self.call(SERVICE_MENU_FRAME, run, keys_now, shifted, opening, false))
    }

    /// After a frame of play: the high scores when the game has just ended (`before` was
    /// the phase before the frame), F5 and F9.
    pub fn after_play(
        &mut self,
        run: &mut Run<'_>,
        before: Phase,
        pressed: &Pressed,
    ) -> MenuOutcome {
        let now = run.session.phase();
        let ended = matches!(now, Phase::GameOver | Phase::Victory);
        if ended && before != now {
            return self.call(
                SERVICE_GAME_ENDED,
                run,
                &Pressed::new(),
                false,
                false,
                false,
            );
        }
        let keys = &pressed.keys[..usize::from(pressed.count)];
        let save = keys.contains(&F5) && now == Phase::Playing;
        if save || keys.contains(&F9) {
            return self.call(SERVICE_QUICK, run, &Pressed::new(), false, false, save);
        }
        MenuOutcome::Stay
    }
}
