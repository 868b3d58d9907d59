//! The game's menus, as a state machine: what each key press or mouse move does to them
//! ([`Menu::handle`]), what the platform must do about it ([`MenuAction`]), and how they
//! look over the paused view ([`Menu::draw`]), in the HUD's font and colours.
//!
//! The pages ([`Page`]): the main menu (new game, load, save, options, read this, high
//! scores, back to the game, quit), the four difficulties, the ten load slots and the ten
//! save slots (choosing one lets the player type its name), the options (sound, music and
//! its volume, the view size, the mouse and its speed) and the keys of each action
//! (choosing one waits for the new key), two pages of help, and the question before
//! quitting. Up and Down move the cursor (round from the last item to the first), Enter or
//! Space chooses, Left and Right change an option or turn a help page, Esc goes back a
//! page (from the main menu: back to the game). The mouse's pointer over an item moves the
//! cursor there, and a click chooses it.
//!
//! The platform keeps the files: it reads the slots' headers into [`SlotState`]s before it
//! opens the menu ([`Menu::set_slot`]), and does what an action says: start a game, load
//! or save a slot (then [`Menu::set_slot`] again, or [`Menu::show_message`] with a
//! refusal's [`crate::save::SaveError::message`]), write [`Menu::options`] to the options
//! file, show the high scores, quit. Pages, labels, hints and help are tables, so that the
//! code the DOS program carries is one small walker of them.

use crate::config::{
    ACTION_NAMES, MOUSE_SPEED_MAX, MUSIC_VOLUME_MAX, Options, VIEW_SIZE_MAX, VIEW_SIZE_MIN,
};
use crate::controls::{Action, NO_KEY, bound_index, key_name, scancode, typed_character};
use crate::hud::{self, HudArt, decimal, draw_text};
use crate::save::{SLOTS, SaveError, SlotName};
use crate::screen::Screen;
use crate::things::Difficulty;
use crate::typing::{NameEntry, Typing};

/// One thing the player did while the menu is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MenuInput {
    /// A key went down: its [`crate::controls::KeyTable`] index and the character it types
    /// ([`typed_character`], with the Shift state the platform knows; 0 for none).
    Key {
        /// The key's index.
        index: u8,
        /// The character it types, or 0.
        character: u8,
    },
    /// The mouse's pointer at (`x`, `y`) in screen pixels, with the button clicked or not.
    Pointer {
        /// Column, 0..320.
        x: u16,
        /// Row, 0..200.
        y: u16,
        /// The button went down.
        click: bool,
    },
}

impl MenuInput {
    /// The key at `index` pressed without Shift, typing what it types then.
    pub fn key(index: u8) -> Self {
        Self::Key {
            index,
            character: typed_character(index, false).unwrap_or(0),
        }
    }
}

/// What the platform must do after an input.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MenuAction {
    /// Nothing: the menu stays, maybe on another page.
    Nothing,
    /// Close the menu and go back to the game (or the title).
    Resume,
    /// Start a new game at this difficulty.
    NewGame(Difficulty),
    /// Load the game in this slot (0..[`SLOTS`]).
    Load(u8),
    /// Save the game in `slot` under `name`.
    Save {
        /// The slot, 0..[`SLOTS`].
        slot: u8,
        /// The name the player typed.
        name: SlotName,
    },
    /// An option changed ([`Menu::options`]): apply it and write the options file.
    OptionsChanged,
    /// Show the high scores.
    ShowScores,
    /// Leave the game (the player said yes).
    Quit,
}

/// What a save slot holds, as the platform found its file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SlotState {
    /// No file.
    Empty,
    /// A saved game, by its name.
    Named(SlotName),
    /// A file the game refuses, and why.
    Refused(SaveError),
}

/// A page of the menu.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Page {
    /// The main menu.
    Main,
    /// The difficulty of a new game.
    Difficulty,
    /// The slots to load from.
    Load,
    /// The slots to save in.
    Save,
    /// Typing the name of the slot chosen to save in.
    SaveName,
    /// The options.
    Options,
    /// The keys of each action.
    Keys,
    /// The help pages.
    ReadThis,
    /// "Really quit?"
    Quit,
}

/// How many pages there are.
const PAGE_COUNT: usize = 9;
/// Each page's items, in [`Page`]'s order.
const ITEM_COUNTS: [u8; PAGE_COUNT] = [8, 4, SLOTS, SLOTS, 0, 7, Action::COUNT as u8, 0, 0];
/// The page Esc goes back to from each page (the main menu's own is the game).
const PARENTS: [Page; PAGE_COUNT] = [
    Page::Main,
    Page::Main,
    Page::Main,
    Page::Main,
    Page::Save,
    Page::Main,
    Page::Options,
    Page::Main,
    Page::Main,
];
/// Each page's heading.
const TITLES: [&[u8]; PAGE_COUNT] = [
    b"MAGIC RAYS",
    b"NEW GAME",
    b"LOAD GAME",
    b"SAVE GAME",
    b"SAVE GAME",
    b"OPTIONS",
    b"KEYS",
    b"READ THIS",
    b"QUIT",
];
/// Each page's line of help at the bottom.
const HINTS: [&[u8]; PAGE_COUNT] = [
    b"ARROWS MOVE, ENTER CHOOSES, ESC GOES BACK",
    b"HOW HARD A GAME?",
    b"CHOOSE A GAME TO LOAD",
    b"CHOOSE A SLOT TO SAVE IN",
    b"TYPE A NAME, ENTER SAVES, ESC CANCELS",
    b"LEFT AND RIGHT CHANGE AN OPTION",
    b"ENTER, THEN PRESS THE NEW KEY",
    b"LEFT AND RIGHT TURN THE PAGE",
    b"Y QUITS, N GOES BACK",
];
/// The hint while a key page waits for the new key.
const REBIND_HINT: &[u8] = b"PRESS THE NEW KEY, ESC KEEPS THE OLD";
/// The message when the chosen slot to load has no game.
pub const EMPTY_SLOT_MESSAGE: &str = "NOTHING SAVED THERE";
/// What an empty slot shows.
const EMPTY_SLOT: &[u8] = b"- EMPTY -";

/// The main menu's items.
const MAIN_ITEMS: [&[u8]; 8] = [
    b"NEW GAME",
    b"LOAD GAME",
    b"SAVE GAME",
    b"OPTIONS",
    b"READ THIS",
    b"HIGH SCORES",
    b"BACK TO GAME",
    b"QUIT",
];
/// The main menu's item that saves (shown dim, and refused, outside a game).
const MAIN_SAVE: u8 = 2;
/// The main menu's item that goes back, named by where to.
const MAIN_BACK: u8 = 6;
/// The difficulties' names, easiest first ([`Difficulty::ALL`]).
const DIFFICULTY_ITEMS: [&[u8]; 4] = [b"EASY", b"MEDIUM", b"HARD", b"HARDEST"];
/// The options page's items; the last opens the key page.
const OPTION_ITEMS: [&[u8]; 7] = [
    b"SOUND",
    b"MUSIC",
    b"MUSIC VOLUME",
    b"VIEW SIZE",
    b"MOUSE",
    b"MOUSE SPEED",
    b"KEYS",
];
/// The help pages, a line each: the keys, then the game.
const HELP_PAGES: [&[&[u8]]; 2] = [
    &[
        b"THE KEYS (OPTIONS CHANGES THEM)",
        b"",
        b"UP, W / DOWN, S     WALK, BACK",
        b"LEFT, A / RIGHT, D  TURN",
        b"ALT + TURN, OR , .  STRAFE",
        b"SHIFT               RUN",
        b"SPACE               OPEN, PUSH, USE",
        b"CTRL                FIRE",
        b"1 2 3 4             KNIFE TO CHAIN GUN",
        b"TAB (HOLD)          THE MAP",
        b"F11 / F12           FPS / SCREENSHOT",
        b"ESC                 THIS MENU",
    ],
    &[
        b"THE GAME",
        b"",
        b"FIND THE EXIT SWITCH OF EACH LEVEL.",
        b"A LOCKED DOOR OPENS WITH ITS KEY.",
        b"SOME WALLS SLIDE WHEN PUSHED.",
        b"TREASURE, KILLS AND SECRETS COUNT",
        b"AT THE END OF A LEVEL, AND TIME",
        b"UNDER THE PAR GIVES A BONUS.",
        b"AN EXTRA LIFE EVERY 40000 POINTS.",
        b"",
        b"SAVE GAME KEEPS TEN GAMES.",
    ],
];

/// The panel the menu is drawn in: columns.
pub const PANEL_X: (u16, u16) = (16, 304);
/// The panel's rows.
pub const PANEL_Y: (u16, u16) = (4, 196);
/// The heading's row.
const TITLE_Y: i32 = 10;
/// The first item's top row.
pub const ITEMS_TOP: u16 = 32;
/// Rows from one item to the next (the mouse's target is the whole row).
pub const ITEM_HEIGHT: u16 = 10;
/// Where labels start.
const LABEL_X: i32 = 40;
/// Where the cursor's mark is drawn.
const MARK_X: i32 = 28;
/// Where values end (they are right-aligned).
const VALUE_RIGHT: i32 = 292;
/// The row of the hint or message.
const HINT_Y: i32 = 182;
/// The mark before the item at the cursor.
const MARK: &[u8] = b">";
/// The font's solid block, after a name being typed.
const CURSOR: u8 = 127;

/// The menus' state: the page, each page's cursor, the options being set, the slots.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Menu {
    page: Page,
    cursors: [u8; PAGE_COUNT],
    options: Options,
    slots: [SlotState; SLOTS as usize],
    entry: NameEntry,
    rebinding: bool,
    in_game: bool,
    message: Option<&'static str>,
}

impl Menu {
    /// The menu on its main page with `options`, every slot empty; `in_game` says a game is
    /// being played (it can be saved and gone back to).
    pub const fn new(options: Options, in_game: bool) -> Self {
        Self {
            page: Page::Main,
            cursors: [0, 1, 0, 0, 0, 0, 0, 0, 0],
            options,
            slots: [SlotState::Empty; SLOTS as usize],
            entry: NameEntry::new(),
            rebinding: false,
            in_game,
            message: None,
        }
    }

    /// Opens the menu again on its main page (each page keeps its cursor), with or without
    /// a game being played.
    pub fn open(&mut self, in_game: bool) {
        self.page = Page::Main;
        self.in_game = in_game;
        self.rebinding = false;
        self.message = None;
    }

    /// The page shown.
    pub const fn page(&self) -> Page {
        self.page
    }

    /// The item at the cursor on the page shown (on the help pages: the page number).
    pub const fn cursor(&self) -> u8 {
        self.cursors[self.page as usize]
    }

    /// Whether the key page waits for a new key.
    pub const fn rebinding(&self) -> bool {
        self.rebinding
    }

    /// The options as the player set them.
    pub const fn options(&self) -> &Options {
        &self.options
    }

    /// The name being typed for a slot to save in.
    pub const fn typed_name(&self) -> SlotName {
        self.entry.name()
    }

    /// The message shown at the bottom until the next input, if any.
    pub const fn message(&self) -> Option<&'static str> {
        self.message
    }

    /// Says what slot `slot` holds (past the last slot, nothing happens).
    pub fn set_slot(&mut self, slot: u8, state: SlotState) {
        if let Some(place) = self.slots.get_mut(usize::from(slot)) {
            *place = state;
        }
    }

    /// What slot `slot` holds, as last set.
    pub fn slot(&self, slot: u8) -> Option<SlotState> {
        self.slots.get(usize::from(slot)).copied()
    }

    /// Shows `text` at the bottom until the next input (a save or load refused).
    pub fn show_message(&mut self, text: &'static str) {
        self.message = Some(text);
    }

    /// Takes one input and says what the platform must do.
    pub fn handle(&mut self, input: MenuInput) -> MenuAction {
        match input {
            MenuInput::Key { index, character } => {
                self.message = None;
                self.key(index, character)
            }
            MenuInput::Pointer { x, y, click } => self.pointer(x, y, click),
        }
    }

    /// A key press on the page shown.
    fn key(&mut self, index: u8, character: u8) -> MenuAction {
        use scancode::*;
        if self.page == Page::SaveName {
            return self.type_name(index, character);
        }
        if self.rebinding {
            return self.rebind(index);
        }
        let key = bound_index(index);
        if self.page == Page::Quit {
            return match key {
                Y => MenuAction::Quit,
                N | ESC => self.back(),
                _ => MenuAction::Nothing,
            };
        }
        match key {
            ESC => self.back(),
            UP => self.step(-1),
            DOWN => self.step(1),
            LEFT => self.change(-1, false),
            RIGHT => self.change(1, false),
            ENTER | SPACE => self.choose(),
            _ => MenuAction::Nothing,
        }
    }

    /// The mouse's pointer moved, or clicked.
    fn pointer(&mut self, x: u16, y: u16, click: bool) -> MenuAction {
        if self.rebinding || self.page == Page::SaveName {
            return MenuAction::Nothing;
        }
        if self.page == Page::ReadThis && click {
            return self.choose();
        }
        let Some(item) = self.item_at(x, y) else {
            return MenuAction::Nothing;
        };
        self.cursors[self.page as usize] = item;
        if !click {
            return MenuAction::Nothing;
        }
        self.message = None;
        self.choose()
    }

    /// The item of the page shown at (`x`, `y`), if any: its whole row across the panel.
    pub fn item_at(&self, x: u16, y: u16) -> Option<u8> {
        let count = ITEM_COUNTS[self.page as usize];
        if !(PANEL_X.0..PANEL_X.1).contains(&x) || y < ITEMS_TOP {
            return None;
        }
        let item = (y - ITEMS_TOP) / ITEM_HEIGHT;
        (item < u16::from(count)).then_some(item as u8)
    }

    /// Goes to `page`.
    fn go(&mut self, page: Page) -> MenuAction {
        self.page = page;
        MenuAction::Nothing
    }

    /// Esc: the page before, or from the main menu the game.
    fn back(&mut self) -> MenuAction {
        if self.page == Page::Main {
            return MenuAction::Resume;
        }
        self.go(PARENTS[self.page as usize])
    }

    /// Moves the cursor `by` items, round the ends.
    fn step(&mut self, by: i8) -> MenuAction {
        let count = ITEM_COUNTS[self.page as usize];
        if count > 0 {
            let cursor = &mut self.cursors[self.page as usize];
            *cursor = ((i16::from(*cursor) + i16::from(by)).rem_euclid(i16::from(count))) as u8;
        }
        MenuAction::Nothing
    }

    /// Enter on the item at the cursor.
    fn choose(&mut self) -> MenuAction {
        let cursor = self.cursor();
        match self.page {
            Page::Main => match cursor {
                0 => self.go(Page::Difficulty),
                1 => self.go(Page::Load),
                MAIN_SAVE if !self.in_game => {
                    self.message = Some(SaveError::NotPlaying.message());
                    MenuAction::Nothing
                }
                MAIN_SAVE => self.go(Page::Save),
                3 => self.go(Page::Options),
                4 => {
                    self.cursors[Page::ReadThis as usize] = 0;
                    self.go(Page::ReadThis)
                }
                5 => MenuAction::ShowScores,
                MAIN_BACK => MenuAction::Resume,
                _ => self.go(Page::Quit),
            },
            Page::Difficulty => MenuAction::NewGame(Difficulty::ALL[usize::from(cursor) % 4]),
            Page::Load => match self.slots[usize::from(cursor)] {
                SlotState::Named(_) => MenuAction::Load(cursor),
                SlotState::Refused(error) => {
                    self.message = Some(error.message());
                    MenuAction::Nothing
                }
                SlotState::Empty => {
                    self.message = Some(EMPTY_SLOT_MESSAGE);
                    MenuAction::Nothing
                }
            },
            Page::Save => {
                self.entry = match self.slots[usize::from(cursor)] {
                    SlotState::Named(name) => NameEntry::from_name(name),
                    _ => NameEntry::new(),
                };
                self.go(Page::SaveName)
            }
            Page::Options if usize::from(cursor) == OPTION_ITEMS.len() - 1 => self.go(Page::Keys),
            Page::Options => self.change(1, true),
            Page::Keys => {
                self.rebinding = true;
                MenuAction::Nothing
            }
            Page::ReadThis => self.change(1, false),
            Page::SaveName | Page::Quit => MenuAction::Nothing,
        }
    }

    /// Left or Right (`by` -1 or 1), or Enter on an option (`wrap`: past the largest value
    /// comes the smallest): changes the option at the cursor, or turns a help page (past
    /// the last, back to the main menu).
    fn change(&mut self, by: i8, wrap: bool) -> MenuAction {
        if self.page == Page::ReadThis {
            let page = &mut self.cursors[Page::ReadThis as usize];
            let next = i16::from(*page) + i16::from(by);
            if next >= HELP_PAGES.len() as i16 {
                return self.back();
            }
            *page = next.max(0) as u8;
            return MenuAction::Nothing;
        }
        if self.page != Page::Options {
            return MenuAction::Nothing;
        }
        let options = &mut self.options;
        let (value, min, max) = match self.cursors[Page::Options as usize] {
            0 => return flip(&mut options.sound),
            1 => return flip(&mut options.music),
            2 => (&mut options.music_volume, 0, MUSIC_VOLUME_MAX),
            3 => (&mut options.view_size, VIEW_SIZE_MIN, VIEW_SIZE_MAX),
            4 => return flip(&mut options.mouse),
            5 => (&mut options.mouse_speed, 0, MOUSE_SPEED_MAX),
            _ => return MenuAction::Nothing,
        };
        let next = if by > 0 {
            match *value {
                below if below < max => below + 1,
                _ if wrap => min,
                top => top,
            }
        } else {
            (*value).max(min + 1) - 1
        };
        if next == *value {
            return MenuAction::Nothing;
        }
        *value = next;
        MenuAction::OptionsChanged
    }

    /// A key press while the key page waits for a new key: Esc keeps the old one; a key
    /// with a name becomes the action's first key (and leaves any other action it had);
    /// other keys are ignored.
    fn rebind(&mut self, index: u8) -> MenuAction {
        if index == scancode::ESC {
            self.rebinding = false;
            return MenuAction::Nothing;
        }
        let key = bound_index(index);
        if key_name(key).is_none() {
            return MenuAction::Nothing;
        }
        let action = usize::from(self.cursors[Page::Keys as usize]);
        for keys in self.options.bindings.keys.iter_mut() {
            for slot in keys.iter_mut().filter(|slot| **slot == key) {
                *slot = NO_KEY;
            }
        }
        self.options.bindings.keys[action][0] = key;
        self.rebinding = false;
        MenuAction::OptionsChanged
    }

    /// A key press while the player types a slot's name: Enter saves (a name of at least
    /// one character), Esc goes back to the slots.
    fn type_name(&mut self, index: u8, character: u8) -> MenuAction {
        match self.entry.press(index, character) {
            Typing::Done if !self.entry.name().as_bytes().is_empty() => {
                self.page = Page::Save;
                MenuAction::Save {
                    slot: self.cursors[Page::Save as usize],
                    name: self.entry.name(),
                }
            }
            Typing::Cancelled => self.back(),
            _ => MenuAction::Nothing,
        }
    }

    /// Draws the page shown over the frame: a panel over most of the screen (the paused
    /// view shows round it), its heading, its items with the cursor's mark, and the hint or
    /// message at the bottom.
    pub fn draw<S: Screen + ?Sized>(&self, screen: &mut S, art: &HudArt) {
        let colours = &art.colours;
        let ((x0, x1), (y0, y1)) = (PANEL_X, PANEL_Y);
        hud::fill_rect(screen, x0, y0, x1, y1, colours.bar_light);
        hud::fill_rect(screen, x0 + 1, y0 + 1, x1, y1, colours.bar_dark);
        hud::fill_rect(screen, x0 + 1, y0 + 1, x1 - 1, y1 - 1, colours.panel);
        let page = self.page as usize;
        hud::draw_centred_text(screen, art, TITLE_Y, TITLES[page], 2, colours.text);
        for item in 0..ITEM_COUNTS[page] {
            self.draw_item(screen, art, item);
        }
        let top = i32::from(ITEMS_TOP);
        match self.page {
            Page::ReadThis => {
                let lines = HELP_PAGES[usize::from(self.cursor()) % HELP_PAGES.len()];
                for (row, line) in lines.iter().enumerate() {
                    let y = top + row as i32 * i32::from(ITEM_HEIGHT);
                    draw_text(screen, art, LABEL_X - 12, y, line, colours.text, 1);
                }
            }
            Page::Quit => {
                hud::draw_centred_text(screen, art, 80, b"REALLY QUIT?", 2, colours.message);
            }
            Page::SaveName => self.draw_slots(screen, art),
            _ => {}
        }
        let (hint, colour) = match self.message {
            Some(message) => (message.as_bytes(), colours.message),
            None if self.rebinding => (REBIND_HINT, colours.label),
            None => (HINTS[page], colours.label),
        };
        hud::draw_centred_text(screen, art, HINT_Y, hint, 1, colour);
    }

    /// Draws item `item` of the page shown: the mark if it is at the cursor, its label and
    /// its value.
    fn draw_item<S: Screen + ?Sized>(&self, screen: &mut S, art: &HudArt, item: u8) {
        let colours = &art.colours;
        let y = i32::from(ITEMS_TOP + u16::from(item) * ITEM_HEIGHT);
        let selected = item == self.cursor();
        let mut colour = if selected {
            colours.message
        } else {
            colours.text
        };
        if selected {
            draw_text(screen, art, MARK_X, y, MARK, colour, 1);
        }
        let index = usize::from(item);
        let mut value = Line::new();
        let label: &[u8] = match self.page {
            Page::Main if item == MAIN_BACK && !self.in_game => b"BACK TO TITLE",
            Page::Main => {
                if item == MAIN_SAVE && !self.in_game {
                    colour = colours.label;
                }
                MAIN_ITEMS[index]
            }
            Page::Difficulty => DIFFICULTY_ITEMS[index],
            Page::Load | Page::Save => match &self.slots[index] {
                SlotState::Empty => {
                    colour = colours.label;
                    EMPTY_SLOT
                }
                SlotState::Named(name) => {
                    value.text(name.as_bytes());
                    b""
                }
                SlotState::Refused(error) => {
                    colour = colours.label;
                    error.message().as_bytes()
                }
            },
            Page::Options => {
                self.option_value(item, &mut value);
                OPTION_ITEMS[index]
            }
            Page::Keys => {
                if self.rebinding && selected {
                    value.text(b"?");
                } else {
                    for key in self.options.bindings.keys[index] {
                        if let Some(name) = key_name(key) {
                            value.text(b" ").capitals(name);
                        }
                    }
                }
                let mut label = Line::new();
                label.capitals(ACTION_NAMES[index].as_bytes());
                draw_text(screen, art, LABEL_X, y, label.bytes(), colour, 1);
                b""
            }
            Page::SaveName | Page::ReadThis | Page::Quit => b"",
        };
        let end = draw_text(screen, art, LABEL_X, y, label, colour, 1);
        if matches!(self.page, Page::Load | Page::Save) {
            draw_text(screen, art, end, y, value.bytes(), colour, 1);
        } else {
            let x = VALUE_RIGHT - i32::from(hud::text_width(value.bytes(), 1));
            draw_text(screen, art, x, y, value.bytes(), colour, 1);
        }
    }

    /// The value of option `item` as the options page shows it.
    fn option_value(&self, item: u8, value: &mut Line) {
        let options = &self.options;
        let switch = |on: bool| -> &'static [u8] { if on { b"ON" } else { b"OFF" } };
        let mut digits = [0u8; 10];
        match item {
            0 => value.text(switch(options.sound)),
            1 => value.text(switch(options.music)),
            2 => value.text(decimal(u32::from(options.music_volume), 1, &mut digits)),
            3 => value.text(decimal(u32::from(options.view_size), 1, &mut digits)),
            4 => value.text(switch(options.mouse)),
            5 => value.text(decimal(u32::from(options.mouse_speed), 1, &mut digits)),
            _ => value.text(b"..."),
        };
    }

    /// The save slots under the name being typed: the slot chosen shows the name and a
    /// cursor, drawn over its row.
    fn draw_slots<S: Screen + ?Sized>(&self, screen: &mut S, art: &HudArt) {
        let colours = &art.colours;
        let slot = self.cursors[Page::Save as usize];
        for item in 0..SLOTS {
            if item == slot {
                continue;
            }
            let y = i32::from(ITEMS_TOP + u16::from(item) * ITEM_HEIGHT);
            let text: &[u8] = match &self.slots[usize::from(item)] {
                SlotState::Empty => EMPTY_SLOT,
                SlotState::Named(name) => name.as_bytes(),
                SlotState::Refused(error) => error.message().as_bytes(),
            };
            draw_text(screen, art, LABEL_X, y, text, colours.label, 1);
        }
        let y = i32::from(ITEMS_TOP + u16::from(slot) * ITEM_HEIGHT);
        let colour = colours.message;
        draw_text(screen, art, MARK_X, y, MARK, colour, 1);
        let end = draw_text(
            screen,
            art,
            LABEL_X,
            y,
            self.entry.name().as_bytes(),
            colour,
            1,
        );
        draw_text(screen, art, end, y, &[CURSOR], colour, 1);
    }
}

/// Flips a switch: an option changed.
fn flip(switch: &mut bool) -> MenuAction {
    *switch = !*switch;
    MenuAction::OptionsChanged
}

/// A line of text put together for drawing, up to the panel's width (more is dropped).
struct Line {
    bytes: [u8; 48],
    len: usize,
}

impl Line {
    const fn new() -> Self {
        Self {
            bytes: [0; 48],
            len: 0,
        }
    }

    fn text(&mut self, text: &[u8]) -> &mut Self {
        for &byte in text {
            if self.len < self.bytes.len() {
                self.bytes[self.len] = byte;
                self.len += 1;
            }
        }
        self
    }

    /// `name` in capitals, `_` as a space: a key's or an action's name as the menu shows it.
    fn capitals(&mut self, name: &[u8]) -> &mut Self {
        for &byte in name {
            let shown = if byte == b'_' {
                b' '
            } else {
                byte.to_ascii_uppercase()
            };
            self.text(&[shown]);
        }
        self
    }

    fn bytes(&self) -> &[u8] {
        &self.bytes[..self.len]
    }
}
