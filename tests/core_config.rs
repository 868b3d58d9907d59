//! The options file on the host: defaults without a file, each kind of bad line reported
//! once with its line number while the rest of the file still counts, the writer's text
//! read back to the same options, and the key bindings it holds driving the controls,
//! whose default layout is exactly the one the game has always had.

use magic_rays::config::{
    self, BadLine, CONFIG_MAX_BYTES, MOUSE_SPEED_MAX, MUSIC_VOLUME_MAX, Options, Problem,
    VIEW_SIZE_MAX, VIEW_SIZE_MIN,
};
use magic_rays::controls::{
    Action, Bindings, Controls, KeyTable, NO_KEY, extended, key_by_name, key_name, scancode,
    typed_character,
};
use proptest::prelude::*;
use scancode::*;

/// Parses `text` and gives the options with every bad line reported.
fn parse(text: &str) -> (Options, Vec<BadLine>) {
    let mut bad = Vec::new();
    let options = config::parse(text.as_bytes(), |line| bad.push(line));
    (options, bad)
}

fn bad(line: u32, problem: Problem) -> BadLine {
    BadLine { line, problem }
}

/// The options' file text.
fn written(options: &Options) -> String {
    let mut out = [0u8; CONFIG_MAX_BYTES];
    let len = config::write(options, &mut out).expect("the file fits its buffer");
    String::from_utf8(out[..len].to_vec()).unwrap()
}

#[test]
fn no_file_is_the_defaults() {
    assert_eq!(parse(""), (Options::DEFAULT, vec![]));
    assert_eq!(
        parse("\n\n# only a comment\n   \n"),
        (Options::DEFAULT, vec![])
    );
    assert_eq!(Options::default().bindings, Bindings::DEFAULT);
}

#[test]
fn settings_are_read_with_spaces_comments_and_cr_lf() {
    let text = "# mine\r\n  sound=off \r\nmusic  =  off\n\tmusic_volume = 7\n\
                view_size = 4\nmouse = off\nmouse_speed = 09\n\
                key_fire = f\r\nkey_forward =   up   e  \nkey_use = none\n";
    let (options, problems) = parse(text);
    assert_eq!(problems, []);
    let mut expected = Options::DEFAULT;
    expected.sound = false;
    expected.music = false;
    expected.music_volume = 7;
    expected.view_size = 4;
    expected.mouse = false;
    expected.mouse_speed = 9;
    expected.bindings.keys[Action::Fire as usize] = [0x21, NO_KEY];
    expected.bindings.keys[Action::Forward as usize] = [UP, 0x12];
    expected.bindings.keys[Action::Use as usize] = [NO_KEY, NO_KEY];
    assert_eq!(options, expected);
}

#[test]
fn each_kind_of_bad_line_is_reported_once_and_its_default_kept() {
    let text = "\
sound off
= on
volume = 3
sound = off
sound = on
music =
music = yes
mouse_speed = fast
mouse_speed = -1
view_size = 3
view_size = 21
music_volume = 99999999999
key_fire = ctrl lightning
key_run = lshift rshift alt
key_use = esc
mouse = ON
key_jump = space
key_ = space
";
    let (options, problems) = parse(text);
    assert_eq!(
        problems,
        [
            bad(1, Problem::NotASetting),
            bad(2, Problem::NotASetting),
            bad(3, Problem::UnknownSetting),
            bad(5, Problem::Repeated),
            bad(6, Problem::NoValue),
            bad(7, Problem::NotOnOff),
            bad(8, Problem::NotANumber),
            bad(9, Problem::NotANumber),
            bad(10, Problem::OutOfRange),
            bad(11, Problem::OutOfRange),
            bad(12, Problem::OutOfRange),
            bad(13, Problem::UnknownKey),
            bad(14, Problem::TooManyKeys),
            bad(15, Problem::UnknownKey),
            bad(16, Problem::NotOnOff),
            bad(17, Problem::UnknownSetting),
            bad(18, Problem::UnknownSetting),
        ]
    );
    // Line 4 counted (sound off); every other setting kept its default.
    let mut expected = Options::DEFAULT;
    expected.sound = false;
    assert_eq!(options, expected);
    // Every problem has words of its own.
    let mut messages: Vec<_> = problems.iter().map(|line| line.problem.message()).collect();
    messages.sort();
    messages.dedup();
    assert_eq!(messages.len(), 9);
}

#[test]
fn a_bad_line_does_not_use_up_its_setting() {
    let (options, problems) = parse("mouse_speed = 12\nmouse_speed = 2\nmouse_speed = 3\n");
    assert_eq!(
        problems,
        [bad(1, Problem::OutOfRange), bad(3, Problem::Repeated)]
    );
    assert_eq!(options.mouse_speed, 2);
}

#[test]
fn the_ranges_ends_are_taken() {
    let text =
        format!("music_volume = 0\nview_size = {VIEW_SIZE_MAX}\nmouse_speed = {MOUSE_SPEED_MAX}\n");
    let (options, problems) = parse(&text);
    assert_eq!(problems, []);
    assert_eq!(
        (options.music_volume, options.view_size, options.mouse_speed),
        (0, VIEW_SIZE_MAX, MOUSE_SPEED_MAX)
    );
    let (options, _) = parse(&format!("view_size = {VIEW_SIZE_MIN}\nmusic_volume = 15"));
    assert_eq!(
        (options.view_size, options.music_volume),
        (VIEW_SIZE_MIN, MUSIC_VOLUME_MAX)
    );
}

#[test]
fn the_default_file_reads_as_a_person_would_write_it() {
    let text = written(&Options::DEFAULT);
    assert!(text.starts_with("# "));
    for line in [
        "sound = on",
        "music = on",
        "music_volume = 15",
        "view_size = 20",
        "mouse = on",
        "mouse_speed = 5",
        "key_forward = up w",
        "key_strafe = alt",
        "key_run = lshift rshift",
        "key_fire = ctrl",
        "key_chain_gun = 4",
    ] {
        assert!(
            text.lines().any(|written| written == line),
            "no `{line}` in\n{text}"
        );
    }
    assert_eq!(text.lines().count(), 1 + 6 + Action::COUNT);
}

/// Options with any values in range and any bindable keys.
fn any_options() -> impl Strategy<Value = Options> {
    let bindable: Vec<u8> = (0..=u8::MAX)
        .filter(|&key| key_name(key).is_some())
        .collect();
    let key = prop_oneof![Just(NO_KEY), proptest::sample::select(bindable)];
    (
        any::<[bool; 3]>(),
        0..=MUSIC_VOLUME_MAX,
        VIEW_SIZE_MIN..=VIEW_SIZE_MAX,
        0..=MOUSE_SPEED_MAX,
        proptest::collection::vec((key.clone(), key), Action::COUNT),
    )
        .prop_map(|(switches, music_volume, view_size, mouse_speed, keys)| {
            let mut options = Options {
                sound: switches[0],
                music: switches[1],
                music_volume,
                view_size,
                mouse: switches[2],
                mouse_speed,
                bindings: Bindings::DEFAULT,
            };
            for (slot, (first, second)) in options.bindings.keys.iter_mut().zip(keys) {
                // A lone second key is written, and read back, as the first.
                *slot = if first == NO_KEY {
                    [second, NO_KEY]
                } else {
                    [first, second]
                };
            }
            options
        })
}

proptest! {
    #[test]
    fn the_writers_text_reads_back_to_the_same_options(options in any_options()) {
        let text = written(&options);
        let (read, problems) = parse(&text);
        prop_assert_eq!(problems, vec![]);
        prop_assert_eq!(read, options);
        prop_assert_eq!(written(&read), text);
    }
}

#[test]
fn the_longest_file_fits_and_a_short_buffer_is_refused() {
    let longest = (0..=u8::MAX)
        .filter_map(key_name)
        .map(<[u8]>::len)
        .max()
        .unwrap();
    let key = (0..=u8::MAX)
        .find(|&key| key_name(key).is_some_and(|name| name.len() == longest))
        .unwrap();
    let mut options = Options::DEFAULT;
    options.bindings.keys = [[key, key]; Action::COUNT];
    let len = written(&options).len();
    assert!(len <= CONFIG_MAX_BYTES);
    let mut short = vec![0u8; len - 1];
    assert_eq!(config::write(&options, &mut short), None);
    let mut exact = vec![0u8; len];
    assert_eq!(config::write(&options, &mut exact), Some(len));
}

#[test]
fn key_names_go_both_ways_and_esc_has_none() {
    let named: Vec<u8> = (0..=u8::MAX)
        .filter(|&key| key_name(key).is_some())
        .collect();
    assert!(named.len() > 80, "{}", named.len());
    for key in named {
        let name = key_name(key).unwrap();
        assert_eq!(key_by_name(name), Some(key));
        assert_eq!(key_by_name(&name.to_ascii_uppercase()), Some(key));
    }
    assert_eq!(key_name(ESC), None);
    assert_eq!(key_name(extended(CTRL)), None);
    assert_eq!(key_by_name(b"-"), None);
    assert_eq!(key_by_name(b"esc"), None);
    for (name, key) in [
        ("up", UP),
        ("w", W),
        ("ctrl", CTRL),
        ("space", SPACE),
        ("f12", F12),
        ("comma", COMMA),
        ("backspace", BACKSPACE),
    ] {
        assert_eq!(key_by_name(name.as_bytes()), Some(key), "{name}");
    }
}

#[test]
fn keys_type_what_a_us_keyboard_types() {
    let typed = |key, shifted| typed_character(key, shifted).map(char::from);
    assert_eq!(typed(0x1E, false), Some('a'));
    assert_eq!(typed(0x1E, true), Some('A'));
    assert_eq!(typed(ONE, true), Some('!'));
    assert_eq!(typed(0x0B, false), Some('0'));
    assert_eq!(typed(SPACE, true), Some(' '));
    assert_eq!(typed(0x35, true), Some('?'));
    assert_eq!(typed(0x2B, false), Some('\\'));
    assert_eq!(typed(0x28, true), Some('"'));
    for key in [
        ESC,
        BACKSPACE,
        TAB,
        ENTER,
        CTRL,
        LEFT_SHIFT,
        ALT,
        UP,
        extended(0x1E),
    ] {
        assert_eq!(typed(key, false), None, "{key:#04x}");
    }
}

/// `Controls::from_keys` as it was before the bindings: the game's layout, written out.
fn layout_before_bindings(keys: &KeyTable) -> Controls {
    let strafing = keys.is_down_either(ALT);
    let left = keys.is_down_either(LEFT) || keys.is_down(A);
    let right = keys.is_down_either(RIGHT) || keys.is_down(D);
    let weapon = (0..4).find(|&weapon| keys.is_down(ONE + weapon));
    Controls {
        forward: keys.is_down_either(UP) || keys.is_down(W),
        backward: keys.is_down_either(DOWN) || keys.is_down(S),
        turn_left: left && !strafing,
        turn_right: right && !strafing,
        strafe_left: (left && strafing) || keys.is_down(COMMA),
        strafe_right: (right && strafing) || keys.is_down(PERIOD),
        run: keys.is_down(LEFT_SHIFT) || keys.is_down(RIGHT_SHIFT),
        use_action: keys.is_down(SPACE),
        fire: keys.is_down_either(CTRL),
        weapon: weapon.map_or(0, |weapon| weapon + 1),
        quit: keys.is_down(ESC),
    }
}

#[test]
fn the_default_bindings_are_the_old_layout_key_by_key() {
    for index in 0..=u8::MAX {
        for other in [None, Some(extended(ALT)), Some(ONE + 2)] {
            let mut keys = KeyTable::new();
            keys.set(index, true);
            if let Some(other) = other {
                keys.set(other, true);
            }
            assert_eq!(
                Controls::from_keys(&keys),
                layout_before_bindings(&keys),
                "{index:#04x} with {other:?}"
            );
        }
    }
}

proptest! {
    #[test]
    fn the_default_bindings_are_the_old_layout_for_any_keys(
        held in proptest::collection::vec(any::<u8>(), 0..12),
        tapped in proptest::collection::vec(any::<u8>(), 0..4),
    ) {
        let mut keys = KeyTable::new();
        for index in tapped {
            keys.apply(magic_rays::controls::KeyEvent { index, pressed: true });
            keys.apply(magic_rays::controls::KeyEvent { index, pressed: false });
        }
        for index in held {
            keys.set(index, true);
        }
        prop_assert_eq!(Controls::from_keys(&keys), layout_before_bindings(&keys));
    }
}

#[test]
fn the_files_bindings_drive_the_controls() {
    let (options, problems) =
        parse("key_fire = f rctrl\nkey_turn_left = j\nkey_strafe = lshift\nkey_run = none\n");
    assert_eq!(problems, [bad(1, Problem::UnknownKey)]);
    let bindings = options.bindings;
    let (options, problems) = parse("key_fire = f enter\n");
    assert_eq!(problems, []);
    let fire = options.bindings;
    let controls = |bindings: &Bindings, down: &[u8]| {
        let mut keys = KeyTable::new();
        for &index in down {
            keys.set(index, true);
        }
        Controls::from_bindings(&keys, bindings)
    };
    assert!(controls(&fire, &[0x21]).fire);
    assert!(
        controls(&fire, &[extended(ENTER)]).fire,
        "keypad Enter is Enter"
    );
    assert!(!controls(&fire, &[CTRL]).fire);
    let turning = controls(&bindings, &[0x24]);
    assert!(turning.turn_left && !turning.turn_right);
    let strafing = controls(&bindings, &[0x24, LEFT_SHIFT]);
    assert!(strafing.strafe_left && !strafing.turn_left && !strafing.run);
    assert!(!controls(&bindings, &[A]).turn_left, "A no longer turns");
}
