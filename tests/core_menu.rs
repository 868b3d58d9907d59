//! The menus on the host: each page's moves and choices as sequences of inputs and the
//! actions they give, typing a slot's name (Backspace, the length limit, only printable
//! characters), rebinding a key, the question before quitting, the mouse hovering and
//! clicking, and the pages' pictures as golden frames over the paused view of level 1 (one
//! with the mouse's pointer over the main menu).
//!
//! Re-bless after a deliberate change: `MAGIC_RAYS_BLESS=1 cargo test --test core_menu --
//! --nocapture`, look at `tests/golden/menu_*.png`, paste the printed hashes below.

mod golden_check;

use magic_rays::config::{MOUSE_SPEED_MAX, MUSIC_VOLUME_MAX, Options, VIEW_SIZE_MIN};
use magic_rays::controls::{Action, Bindings, Controls, KeyTable, NO_KEY, extended, scancode};
use magic_rays::hud::HudArt;
use magic_rays::map::Map;
use magic_rays::menu::{
    EMPTY_SLOT_MESSAGE, ITEM_HEIGHT, ITEMS_TOP, Menu, MenuAction, MenuInput, Page, SlotState,
};
use magic_rays::mock_vga::MockVga;
use magic_rays::pack::{Pack, PackTextures};
use magic_rays::save::{NAME_LEN, SaveError, SlotName};
use magic_rays::session::Session;
use magic_rays::things::Difficulty;
use magic_rays_tools::{packer, preview};
use scancode::*;

/// FNV-1a of each golden menu frame's 64000 pixels.
const GOLDEN: &[(&str, u32)] = &[
    ("menu_main", 0x5a9b580d),
    ("menu_load_refused", 0x63eacae0),
    ("menu_save_name", 0x484c7723),
    ("menu_options", 0xdb5a23df),
    ("menu_keys_rebinding", 0x0b258593),
    ("menu_read_this", 0xbd85df1c),
    ("menu_quit", 0x65dd8aeb),
    ("menu_pointer", 0xfac2a311),
];

/// Presses each key (without Shift) and gives the actions, one a key.
fn press(menu: &mut Menu, keys: &[u8]) -> Vec<MenuAction> {
    keys.iter()
        .map(|&key| menu.handle(MenuInput::key(key)))
        .collect()
}

/// Presses the keys and gives the last action.
fn last(menu: &mut Menu, keys: &[u8]) -> MenuAction {
    *press(menu, keys).last().unwrap()
}

/// Types `text` as key presses carrying its characters (the key index is the letter's
/// own, which is no navigation key).
fn type_text(menu: &mut Menu, text: &[u8]) {
    for &character in text {
        let action = menu.handle(MenuInput::Key {
            index: 0x1E,
            character,
        });
        assert_eq!(action, MenuAction::Nothing);
    }
}

fn name(text: &str) -> SlotName {
    SlotName::new(text.as_bytes()).unwrap()
}

fn in_game() -> Menu {
    Menu::new(Options::DEFAULT, true)
}

/// The row in the middle of item `item`.
fn item_y(item: u8) -> u16 {
    ITEMS_TOP + u16::from(item) * ITEM_HEIGHT + ITEM_HEIGHT / 2
}

#[test]
fn up_and_down_move_round_the_main_menu() {
    let mut menu = in_game();
    assert_eq!((menu.page(), menu.cursor()), (Page::Main, 0));
    press(&mut menu, &[DOWN, DOWN, extended(DOWN)]);
    assert_eq!(menu.cursor(), 3, "keypad and grey arrows alike");
    press(&mut menu, &[UP, UP, UP, UP]);
    assert_eq!(menu.cursor(), 7, "up from the first item is the last");
    press(&mut menu, &[DOWN]);
    assert_eq!(menu.cursor(), 0, "and down from the last the first");
    // Keys the menu has no use for change nothing.
    assert_eq!(press(&mut menu, &[W, F12, TAB]), [MenuAction::Nothing; 3]);
    assert_eq!((menu.page(), menu.cursor()), (Page::Main, 0));
}

#[test]
fn escape_goes_back_a_page_and_from_the_main_menu_to_the_game() {
    let mut menu = in_game();
    assert_eq!(last(&mut menu, &[ESC]), MenuAction::Resume);
    assert_eq!(
        last(&mut menu, &[DOWN, DOWN, DOWN, ENTER]),
        MenuAction::Nothing
    );
    assert_eq!(menu.page(), Page::Options);
    press(&mut menu, &[UP, ENTER]);
    assert_eq!(menu.page(), Page::Keys);
    press(&mut menu, &[ESC]);
    assert_eq!((menu.page(), menu.cursor()), (Page::Options, 6));
    press(&mut menu, &[ESC]);
    assert_eq!(
        (menu.page(), menu.cursor()),
        (Page::Main, 3),
        "the cursor where it was"
    );
    // "Back to game" resumes too.
    assert_eq!(
        last(&mut menu, &[DOWN, DOWN, DOWN, ENTER]),
        MenuAction::Resume
    );
}

#[test]
fn a_new_game_at_each_difficulty() {
    let expected = [
        Difficulty::Easy,
        Difficulty::Medium,
        Difficulty::Hard,
        Difficulty::Hardest,
    ];
    let mut menu = Menu::new(Options::DEFAULT, false);
    assert_eq!(last(&mut menu, &[ENTER]), MenuAction::Nothing);
    assert_eq!((menu.page(), menu.cursor()), (Page::Difficulty, 1));
    assert_eq!(
        last(&mut menu, &[ENTER]),
        MenuAction::NewGame(Difficulty::Medium),
        "medium unless another is chosen"
    );
    for (moves, difficulty) in [0usize, 1, 2, 3].into_iter().zip(expected) {
        let mut menu = Menu::new(Options::DEFAULT, false);
        press(&mut menu, &[ENTER, UP]);
        press(&mut menu, &vec![DOWN; moves]);
        assert_eq!(last(&mut menu, &[SPACE]), MenuAction::NewGame(difficulty));
    }
    let mut menu = in_game();
    assert_eq!(last(&mut menu, &[ENTER, ESC]), MenuAction::Nothing);
    assert_eq!((menu.page(), menu.cursor()), (Page::Main, 0));
}

#[test]
fn loading_a_slot_or_hearing_why_not() {
    let mut menu = in_game();
    menu.set_slot(2, SlotState::Named(name("the cellars")));
    menu.set_slot(4, SlotState::Refused(SaveError::OtherVersion));
    menu.set_slot(SLOTS_PAST, SlotState::Named(name("nowhere")));
    assert_eq!(
        menu.slot(SLOTS_PAST),
        None,
        "past the last slot nothing is kept"
    );
    press(&mut menu, &[DOWN, ENTER]);
    assert_eq!(menu.page(), Page::Load);
    assert_eq!(last(&mut menu, &[ENTER]), MenuAction::Nothing);
    assert_eq!(menu.message(), Some(EMPTY_SLOT_MESSAGE));
    assert_eq!(last(&mut menu, &[DOWN, DOWN, ENTER]), MenuAction::Load(2));
    assert_eq!(last(&mut menu, &[DOWN, DOWN, ENTER]), MenuAction::Nothing);
    assert_eq!(menu.message(), Some(SaveError::OtherVersion.message()));
    press(&mut menu, &[UP]);
    assert_eq!(menu.message(), None, "a message lasts until the next key");
    press(&mut menu, &[ESC]);
    assert_eq!((menu.page(), menu.cursor()), (Page::Main, 1));
}

/// One past the last save slot.
const SLOTS_PAST: u8 = magic_rays::save::SLOTS;

#[test]
fn saving_only_in_a_game() {
    let mut menu = Menu::new(Options::DEFAULT, false);
    assert_eq!(last(&mut menu, &[DOWN, DOWN, ENTER]), MenuAction::Nothing);
    assert_eq!(menu.page(), Page::Main);
    assert_eq!(menu.message(), Some(SaveError::NotPlaying.message()));
    menu.open(true);
    assert_eq!(menu.cursor(), 2, "opening again keeps the cursor");
    press(&mut menu, &[ENTER]);
    assert_eq!(menu.page(), Page::Save);
}

#[test]
fn typing_a_slots_name_then_saving() {
    let mut menu = in_game();
    press(&mut menu, &[DOWN, DOWN, ENTER, DOWN, DOWN, DOWN, ENTER]);
    assert_eq!(menu.page(), Page::SaveName);
    assert_eq!(
        menu.typed_name(),
        SlotName::EMPTY,
        "an empty slot starts unnamed"
    );
    assert_eq!(
        last(&mut menu, &[ENTER]),
        MenuAction::Nothing,
        "no empty name"
    );
    type_text(&mut menu, b"Cellars, ");
    type_text(&mut menu, b"\x07\x7f\xe9");
    assert_eq!(
        menu.typed_name(),
        name("Cellars, "),
        "only printable characters"
    );
    press(&mut menu, &[BACKSPACE, BACKSPACE]);
    type_text(&mut menu, b" 2");
    assert_eq!(menu.typed_name(), name("Cellars 2"));
    // Keys typed as the platform gives them: the character that key types.
    press(&mut menu, &[0x2C]);
    assert_eq!(menu.typed_name(), name("Cellars 2z"));
    assert_eq!(
        last(&mut menu, &[extended(ENTER)]),
        MenuAction::Save {
            slot: 3,
            name: name("Cellars 2z")
        }
    );
    assert_eq!((menu.page(), menu.cursor()), (Page::Save, 3));
}

#[test]
fn a_name_stops_at_its_length_and_escape_cancels() {
    let mut menu = in_game();
    menu.set_slot(0, SlotState::Named(name("old")));
    press(&mut menu, &[DOWN, DOWN, ENTER, ENTER]);
    assert_eq!(
        menu.typed_name(),
        name("old"),
        "a named slot starts with its name"
    );
    type_text(&mut menu, &[b'x'; 40]);
    let expected = format!("old{}", "x".repeat(NAME_LEN - 3));
    assert_eq!(menu.typed_name(), name(&expected));
    press(&mut menu, &[BACKSPACE]);
    assert_eq!(menu.typed_name().as_bytes().len(), NAME_LEN - 1);
    for _ in 0..30 {
        press(&mut menu, &[BACKSPACE]);
    }
    assert_eq!(
        menu.typed_name(),
        SlotName::EMPTY,
        "rubbing out stops at nothing"
    );
    assert_eq!(last(&mut menu, &[ESC]), MenuAction::Nothing);
    assert_eq!((menu.page(), menu.cursor()), (Page::Save, 0));
    assert_eq!(menu.slot(0), Some(SlotState::Named(name("old"))));
}

#[test]
fn options_change_and_clamp() {
    let mut menu = in_game();
    press(&mut menu, &[DOWN, DOWN, DOWN, ENTER]);
    assert_eq!(menu.page(), Page::Options);
    assert_eq!(last(&mut menu, &[ENTER]), MenuAction::OptionsChanged);
    assert!(!menu.options().sound);
    assert_eq!(last(&mut menu, &[RIGHT]), MenuAction::OptionsChanged);
    assert!(menu.options().sound);
    assert_eq!(last(&mut menu, &[DOWN, LEFT]), MenuAction::OptionsChanged);
    assert!(!menu.options().music);
    // The volume starts at its top: Right does nothing, Enter goes round to 0.
    press(&mut menu, &[DOWN]);
    assert_eq!(last(&mut menu, &[RIGHT]), MenuAction::Nothing);
    assert_eq!(menu.options().music_volume, MUSIC_VOLUME_MAX);
    assert_eq!(last(&mut menu, &[ENTER]), MenuAction::OptionsChanged);
    assert_eq!(menu.options().music_volume, 0);
    assert_eq!(last(&mut menu, &[LEFT]), MenuAction::Nothing);
    press(&mut menu, &[RIGHT, RIGHT]);
    assert_eq!(menu.options().music_volume, 2);
    // The view size stops at its smallest.
    press(&mut menu, &[DOWN]);
    press(&mut menu, &[LEFT; 30]);
    assert_eq!(menu.options().view_size, VIEW_SIZE_MIN);
    assert_eq!(last(&mut menu, &[DOWN, ENTER]), MenuAction::OptionsChanged);
    assert!(!menu.options().mouse);
    press(&mut menu, &[DOWN]);
    press(&mut menu, &[RIGHT; 12]);
    assert_eq!(menu.options().mouse_speed, MOUSE_SPEED_MAX);
    // The menu's own keys never changed an option's keys.
    assert_eq!(menu.options().bindings, Bindings::DEFAULT);
}

/// The menu on the key page, at `action`'s row.
fn keys_page_at(action: Action) -> Menu {
    let mut menu = in_game();
    press(&mut menu, &[DOWN, DOWN, DOWN, ENTER, UP, ENTER]);
    assert_eq!(menu.page(), Page::Keys);
    press(&mut menu, &vec![DOWN; action as usize]);
    menu
}

#[test]
fn rebinding_waits_for_a_key_and_the_controls_follow() {
    let mut menu = keys_page_at(Action::Fire);
    assert_eq!(last(&mut menu, &[ENTER]), MenuAction::Nothing);
    assert!(menu.rebinding());
    // Up is a key to bind now, not a move; a key with no name is not.
    assert_eq!(last(&mut menu, &[extended(0x35)]), MenuAction::Nothing);
    assert!(
        menu.rebinding(),
        "the keypad's slash has no name: still waiting"
    );
    assert_eq!(last(&mut menu, &[0x21]), MenuAction::OptionsChanged);
    assert!(!menu.rebinding());
    assert_eq!(menu.cursor(), Action::Fire as u8);
    let bindings = menu.options().bindings;
    assert_eq!(bindings.keys[Action::Fire as usize], [0x21, NO_KEY]);
    let mut keys = KeyTable::new();
    keys.set(0x21, true);
    assert!(Controls::from_bindings(&keys, &bindings).fire, "F fires");
    keys.clear();
    keys.set(CTRL, true);
    assert!(
        !Controls::from_bindings(&keys, &bindings).fire,
        "Ctrl no longer"
    );
}

#[test]
fn a_key_taken_leaves_its_old_action_and_a_grey_twin_counts_as_its_key() {
    let mut menu = keys_page_at(Action::Use);
    // The right Ctrl: the binding keeps Ctrl, which either Ctrl presses, and Fire loses it.
    press(&mut menu, &[ENTER, extended(CTRL)]);
    let bindings = menu.options().bindings;
    assert_eq!(bindings.keys[Action::Use as usize], [CTRL, NO_KEY]);
    assert_eq!(bindings.keys[Action::Fire as usize], [NO_KEY, NO_KEY]);
    // W to walk back: forward keeps only Up.
    press(&mut menu, &[UP, UP, UP, UP, UP, UP, UP, ENTER, W]);
    let bindings = menu.options().bindings;
    assert_eq!(bindings.keys[Action::Backward as usize], [W, S]);
    assert_eq!(bindings.keys[Action::Forward as usize], [UP, NO_KEY]);
}

#[test]
fn escape_keeps_the_old_key() {
    let mut menu = keys_page_at(Action::Run);
    assert_eq!(last(&mut menu, &[ENTER, ESC]), MenuAction::Nothing);
    assert!(!menu.rebinding());
    assert_eq!(
        (menu.page(), menu.options().bindings),
        (Page::Keys, Bindings::DEFAULT)
    );
}

#[test]
fn quitting_asks_first() {
    let mut menu = in_game();
    assert_eq!(last(&mut menu, &[UP, ENTER]), MenuAction::Nothing);
    assert_eq!(menu.page(), Page::Quit);
    assert_eq!(
        press(&mut menu, &[ENTER, SPACE, A]),
        [MenuAction::Nothing; 3]
    );
    assert_eq!(menu.page(), Page::Quit, "only Y or N answer");
    press(&mut menu, &[N]);
    assert_eq!((menu.page(), menu.cursor()), (Page::Main, 7));
    press(&mut menu, &[ENTER, ESC]);
    assert_eq!(menu.page(), Page::Main, "Esc is no");
    assert_eq!(last(&mut menu, &[ENTER, Y]), MenuAction::Quit);
}

#[test]
fn read_this_turns_its_pages() {
    let mut menu = in_game();
    press(&mut menu, &[DOWN, DOWN, DOWN, DOWN, ENTER]);
    assert_eq!((menu.page(), menu.cursor()), (Page::ReadThis, 0));
    press(&mut menu, &[LEFT]);
    assert_eq!(menu.cursor(), 0);
    press(&mut menu, &[RIGHT]);
    assert_eq!(menu.cursor(), 1);
    press(&mut menu, &[LEFT, ENTER]);
    assert_eq!(menu.cursor(), 1);
    press(&mut menu, &[ENTER]);
    assert_eq!(
        (menu.page(), menu.cursor()),
        (Page::Main, 4),
        "past the last page"
    );
    press(&mut menu, &[ENTER, RIGHT, ESC]);
    assert_eq!(menu.page(), Page::Main);
    press(&mut menu, &[ENTER]);
    assert_eq!(menu.cursor(), 0, "the help starts on its first page again");
}

#[test]
fn high_scores_are_asked_for() {
    let mut menu = in_game();
    assert_eq!(
        last(&mut menu, &[UP, UP, UP, ENTER]),
        MenuAction::ShowScores
    );
}

#[test]
fn the_mouse_hovers_and_clicks_items() {
    let mut menu = in_game();
    let pointer = |x, y, click| MenuInput::Pointer { x, y, click };
    assert_eq!(
        menu.handle(pointer(100, item_y(3), false)),
        MenuAction::Nothing
    );
    assert_eq!(menu.cursor(), 3);
    assert_eq!(menu.item_at(100, ITEMS_TOP - 1), None);
    assert_eq!(menu.item_at(100, ITEMS_TOP), Some(0));
    assert_eq!(menu.item_at(100, ITEMS_TOP + 8 * ITEM_HEIGHT), None);
    assert_eq!(menu.item_at(5, item_y(1)), None, "left of the panel");
    // Outside every item: the cursor stays, a click does nothing.
    assert_eq!(
        menu.handle(pointer(5, item_y(1), true)),
        MenuAction::Nothing
    );
    assert_eq!(menu.handle(pointer(100, 190, true)), MenuAction::Nothing);
    assert_eq!((menu.page(), menu.cursor()), (Page::Main, 3));
    // A click chooses what it is on.
    assert_eq!(
        menu.handle(pointer(60, item_y(0), true)),
        MenuAction::Nothing
    );
    assert_eq!(menu.page(), Page::Difficulty);
    assert_eq!(
        menu.handle(pointer(60, item_y(3), true)),
        MenuAction::NewGame(Difficulty::Hardest)
    );
    // While a key is awaited, or a name typed, the mouse does nothing.
    let mut menu = keys_page_at(Action::Forward);
    press(&mut menu, &[ENTER]);
    assert_eq!(
        menu.handle(pointer(60, item_y(5), true)),
        MenuAction::Nothing
    );
    assert_eq!((menu.cursor(), menu.rebinding()), (0, true));
}

// ---- pictures ----

struct Scene {
    pack: Pack<&'static [u8]>,
    art: HudArt,
    map: Map,
    session: Session,
}

fn pack_bytes() -> &'static [u8] {
    static BYTES: std::sync::OnceLock<Vec<u8>> = std::sync::OnceLock::new();
    BYTES.get_or_init(|| packer::default_pack_bytes().expect("the default pack builds"))
}

fn scene() -> Scene {
    let pack = Pack::open(pack_bytes()).unwrap();
    let mut art = HudArt::new();
    pack.load_hud(&mut art).unwrap();
    let mut map = Map::empty(1, 1).unwrap();
    let mut session = Session::new(&pack, &mut map).unwrap();
    session.start_game(&pack, &mut map, 1).unwrap();
    Scene {
        pack,
        art,
        map,
        session,
    }
}

impl Scene {
    /// The paused view of level 1's start with `menu` over it.
    fn frame(&self, menu: &Menu) -> Box<MockVga> {
        let mut vga = Box::new(MockVga::new());
        vga.palette = preview::pack_palette(&self.pack).unwrap();
        let textures = PackTextures::new(&self.pack).unwrap();
        self.session
            .draw(&mut *vga, &self.map, &textures, &self.art);
        menu.draw(&mut *vga, &self.art);
        vga
    }
}

/// How many pixels of `colour` each item row of the menu's panel holds.
fn colour_in_rows(vga: &MockVga, colour: u8, rows: u8) -> Vec<usize> {
    (0..rows)
        .map(|item| {
            let top = ITEMS_TOP + u16::from(item) * ITEM_HEIGHT;
            (top..top + ITEM_HEIGHT)
                .flat_map(|y| (16..304).map(move |x| (x, y)))
                .filter(|&(x, y)| vga.pixel(x, y) == colour)
                .count()
        })
        .collect()
}

#[test]
fn the_cursors_item_alone_is_drawn_in_the_message_colour() {
    let scene = scene();
    let colours = scene.art.colours;
    assert!(colours.message != colours.text && colours.message != colours.panel);
    let mut menu = in_game();
    for cursor in 0..8u8 {
        let vga = scene.frame(&menu);
        let lit = colour_in_rows(&vga, colours.message, 8);
        for (item, &count) in lit.iter().enumerate() {
            assert_eq!(count > 0, item == usize::from(cursor), "{lit:?}");
        }
        press(&mut menu, &[DOWN]);
    }
}

#[test]
fn the_pages_look_as_kept() {
    let scene = scene();
    let mut failures = Vec::new();
    let mut check = |name: &str, menu: &Menu, page: Page| {
        assert_eq!(menu.page(), page, "{name}");
        if let Err(failure) = golden_check::check(name, &scene.frame(menu), GOLDEN) {
            failures.push(failure);
        }
    };
    let mut menu = in_game();
    menu.set_slot(0, SlotState::Named(name("Cellars, the gold key")));
    menu.set_slot(1, SlotState::Named(name("Courtyard")));
    menu.set_slot(5, SlotState::Refused(SaveError::Damaged));
    check("menu_main", &menu, Page::Main);
    press(
        &mut menu,
        &[DOWN, ENTER, DOWN, DOWN, DOWN, DOWN, DOWN, ENTER],
    );
    assert_eq!(menu.message(), Some(SaveError::Damaged.message()));
    check("menu_load_refused", &menu, Page::Load);
    press(&mut menu, &[ESC, DOWN, ENTER, DOWN, DOWN, ENTER]);
    type_text(&mut menu, b"Vaults");
    check("menu_save_name", &menu, Page::SaveName);
    press(&mut menu, &[ESC, ESC, DOWN, ENTER]);
    check("menu_options", &menu, Page::Options);
    press(&mut menu, &[UP, ENTER, DOWN, DOWN, ENTER]);
    assert!(menu.rebinding());
    check("menu_keys_rebinding", &menu, Page::Keys);
    press(&mut menu, &[ESC, ESC, ESC, DOWN, ENTER]);
    check("menu_read_this", &menu, Page::ReadThis);
    press(&mut menu, &[ESC, DOWN, DOWN, DOWN, ENTER]);
    check("menu_quit", &menu, Page::Quit);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_pointer_over_the_main_menu_looks_as_kept() {
    use magic_rays::pointer::Pointer;
    let scene = scene();
    let mut menu = in_game();
    // From the middle, 30 pixels left and 35 up: over Options (rows 62 to 71).
    let pointer = Pointer::CENTRE.moved(-60, -70);
    let (x, y) = pointer.place();
    assert_eq!(
        menu.handle(MenuInput::Pointer { x, y, click: false }),
        MenuAction::Nothing
    );
    assert_eq!(menu.cursor(), 3, "the cursor went to Options");
    let mut frame = scene.frame(&menu);
    pointer.draw(&mut *frame, &scene.art.colours);
    golden_check::check("menu_pointer", &frame, GOLDEN)
        .unwrap_or_else(|failure| panic!("{failure}"));
}
