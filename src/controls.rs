//! The keyboard as the game sees it: scancodes, the table of keys held, and [`Controls`].
//!
//! The PC keyboard controller sends "set 1" scancodes through port 0x60: one byte per key
//! press (the make code, bit 7 clear) and one per release (the same code with bit 7 set).
//! Keys added with the 101-key keyboard (the grey arrows, right Alt and Ctrl, ...) send a
//! 0xE0 byte first, and Pause sends a six-byte sequence starting with 0xE1 and no release.
//!
//! The platform's INT 9 handler feeds each byte to a [`ScancodeDecoder`] and records the
//! resulting [`KeyEvent`] in a [`KeyTable`]; both are tiny `const fn`s so the handler stays
//! short. Once a frame the main loop turns the table into [`Controls`], the only input the
//! game's update sees. Keeping the decoding here, away from the hardware, lets host tests
//! check it byte by byte.
//!
//! Which key does what is a table, [`Bindings`]: two keys for each [`Action`], which the
//! options file (`crate::config`) and the menu's key page change. [`Bindings::DEFAULT`] is
//! the game's own layout, the one [`Controls::from_keys`] reads. Keys are named by a table
//! too ([`key_name`], [`key_by_name`]), and [`typed_character`] says what a key types, for
//! the names the player gives saved games and high scores.

/// Scancode set 1 make codes of the keys the game knows, as the plain (unprefixed) key.
///
/// A key sent with the 0xE0 prefix has the table index [`extended`]`(code)`: the grey Up
/// arrow is `extended(UP)`, the keypad's 8 is plain `UP`.
pub mod scancode {
    /// Esc.
    pub const ESC: u8 = 0x01;
    /// Backspace.
    pub const BACKSPACE: u8 = 0x0E;
    /// Tab.
    pub const TAB: u8 = 0x0F;
    /// Y (the yes of a question).
    pub const Y: u8 = 0x15;
    /// W.
    pub const W: u8 = 0x11;
    /// Enter (with the 0xE0 prefix: keypad Enter).
    pub const ENTER: u8 = 0x1C;
    /// Left Ctrl (with the 0xE0 prefix: right Ctrl).
    pub const CTRL: u8 = 0x1D;
    /// A.
    pub const A: u8 = 0x1E;
    /// S.
    pub const S: u8 = 0x1F;
    /// D.
    pub const D: u8 = 0x20;
    /// Left Shift. With the 0xE0 prefix it is a "fake shift" the controller wraps around
    /// grey keys, which is why only the plain code counts as Shift.
    pub const LEFT_SHIFT: u8 = 0x2A;
    /// N (the no of a question).
    pub const N: u8 = 0x31;
    /// `,` (and `<`).
    pub const COMMA: u8 = 0x33;
    /// `.` (and `>`).
    pub const PERIOD: u8 = 0x34;
    /// Right Shift (with the 0xE0 prefix: a fake shift, as for [`LEFT_SHIFT`]).
    pub const RIGHT_SHIFT: u8 = 0x36;
    /// Left Alt (with the 0xE0 prefix: right Alt, or AltGr).
    pub const ALT: u8 = 0x38;
    /// Space bar.
    pub const SPACE: u8 = 0x39;
    /// The 1 key of the top row (2, 3 and 4 follow it: 0x03, 0x04, 0x05).
    pub const ONE: u8 = 0x02;
    /// Up arrow: keypad 8, or with the 0xE0 prefix the grey arrow.
    pub const UP: u8 = 0x48;
    /// Left arrow: keypad 4, or with the 0xE0 prefix the grey arrow.
    pub const LEFT: u8 = 0x4B;
    /// Right arrow: keypad 6, or with the 0xE0 prefix the grey arrow.
    pub const RIGHT: u8 = 0x4D;
    /// Down arrow: keypad 2, or with the 0xE0 prefix the grey arrow.
    pub const DOWN: u8 = 0x50;
    /// F12 (the screenshot key of a later issue).
    pub const F12: u8 = 0x58;
}

/// The byte the controller sends before the code of a 101-key keyboard's extra keys.
pub const EXTENDED_PREFIX: u8 = 0xE0;
/// The byte that starts the Pause key's sequence: 0xE1 0x1D 0x45 0xE1 0x9D 0xC5.
pub const PAUSE_PREFIX: u8 = 0xE1;
/// Bit 7 of a scancode: set on a key's release (its break code).
pub const RELEASE_BIT: u8 = 0x80;
/// Bytes that follow each [`PAUSE_PREFIX`] and belong to it.
const PAUSE_TAIL_BYTES: u8 = 2;

/// The [`KeyTable`] index of a key sent with the 0xE0 prefix: its code with bit 7 set.
pub const fn extended(code: u8) -> u8 {
    RELEASE_BIT | code
}

/// One key going down or up, as decoded from the controller's bytes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct KeyEvent {
    /// The key's [`KeyTable`] index: the make code, with bit 7 set if it came after 0xE0.
    pub index: u8,
    /// `true` for a press (including the keyboard's auto-repeat), `false` for a release.
    pub pressed: bool,
}

/// Turns the controller's byte stream into [`KeyEvent`]s, remembering a pending 0xE0 prefix
/// and skipping the rest of a Pause sequence.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ScancodeDecoder {
    /// The previous byte was 0xE0: the next code is an extended key.
    extended: bool,
    /// Bytes still to swallow after a 0xE1 (Pause) prefix.
    pause_bytes_left: u8,
}

impl ScancodeDecoder {
    /// A decoder at the start of the stream, with no prefix pending.
    pub const fn new() -> Self {
        Self {
            extended: false,
            pause_bytes_left: 0,
        }
    }

    /// Takes the next byte from port 0x60 and returns the key event it completes, if any.
    ///
    /// 0xE0 marks the next code as extended; 0xE1 and the two bytes after it (Pause, which
    /// never sends a release) are ignored; so are the controller's replies and errors
    /// (0x00, 0xFA, 0xFE, 0xFF), which are not key codes.
    pub const fn feed(&mut self, byte: u8) -> Option<KeyEvent> {
        if self.pause_bytes_left > 0 {
            self.pause_bytes_left -= 1;
            return None;
        }
        match byte {
            EXTENDED_PREFIX => {
                self.extended = true;
                None
            }
            PAUSE_PREFIX => {
                self.extended = false;
                self.pause_bytes_left = PAUSE_TAIL_BYTES;
                None
            }
            0x00 | 0xFA | 0xFE | 0xFF => {
                self.extended = false;
                None
            }
            _ => {
                let code = byte & !RELEASE_BIT;
                let index = if self.extended { extended(code) } else { code };
                self.extended = false;
                Some(KeyEvent {
                    index,
                    pressed: byte & RELEASE_BIT == 0,
                })
            }
        }
    }
}

/// Which keys are held now: index `code` for a plain key, [`extended`]`(code)` for the same
/// code sent after 0xE0. Several keys can be held at once (forward and turn together).
///
/// A key pressed since the last frame counts as down for that frame even if it was let go
/// again before the frame read the table ([`KeyTable::is_down`]): the platform reads the
/// keys once a frame, and a tap shorter than a frame must still be acted on, once.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct KeyTable {
    /// `held[index]` is true while that key is down.
    held: [bool; 256],
    /// `pressed[index]` is true if that key went down since [`KeyTable::end_frame`].
    pressed: [bool; 256],
}

impl Default for KeyTable {
    fn default() -> Self {
        Self::new()
    }
}

impl KeyTable {
    /// A table with no key held.
    pub const fn new() -> Self {
        Self {
            held: [false; 256],
            pressed: [false; 256],
        }
    }

    /// Records a decoded key event.
    pub const fn apply(&mut self, event: KeyEvent) {
        let index = event.index as usize;
        // Only a key going down is latched, not the keyboard's repeats of a held one.
        if event.pressed && !self.held[index] {
            self.pressed[index] = true;
        }
        self.held[index] = event.pressed;
    }

    /// Forgets the presses latched for the frame just made: call it once the frame's
    /// controls are taken.
    pub const fn end_frame(&mut self) {
        self.pressed = [false; 256];
    }

    /// Whether the key at `index` is down for this frame: held, or pressed since the last
    /// [`KeyTable::end_frame`] (a tap shorter than a frame).
    pub const fn is_down(&self, index: u8) -> bool {
        self.held[index as usize] || self.pressed[index as usize]
    }

    /// [`KeyTable::is_down`], plain or with the 0xE0 prefix.
    pub const fn is_down_either(&self, code: u8) -> bool {
        self.is_down(code) || self.is_down(extended(code))
    }

    /// Marks the key at `index` held or released.
    pub const fn set(&mut self, index: u8, held: bool) {
        self.held[index as usize] = held;
    }

    /// Whether the key at `index` is held.
    pub const fn is_held(&self, index: u8) -> bool {
        self.held[index as usize]
    }

    /// Whether the key is held either plain or with the 0xE0 prefix (keypad or grey arrow,
    /// left or right Alt).
    pub const fn is_held_either(&self, code: u8) -> bool {
        self.is_held(code) || self.is_held(extended(code))
    }

    /// Releases every key (for instance when the game regains the keyboard).
    pub const fn clear(&mut self) {
        self.held = [false; 256];
        self.pressed = [false; 256];
    }
}

/// What the player asks for during one stretch of tics: the game's only input.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Controls {
    /// Walk forward.
    pub forward: bool,
    /// Walk backward.
    pub backward: bool,
    /// Turn to the left (counter-clockwise on the map).
    pub turn_left: bool,
    /// Turn to the right (clockwise on the map, since y grows southward).
    pub turn_right: bool,
    /// Step sideways to the left.
    pub strafe_left: bool,
    /// Step sideways to the right.
    pub strafe_right: bool,
    /// Move and turn at running speed.
    pub run: bool,
    /// Use what is in front: open a door, push a push-wall, throw the exit switch.
    pub use_action: bool,
    /// Attack with the weapon in hand.
    pub fire: bool,
    /// The weapon key held: 1 (knife) to 4 (chain gun), 0 for none.
    pub weapon: u8,
    /// Leave the game. Not part of [`Controls::to_bytes`]: a recording simply ends.
    pub quit: bool,
}

/// [`Controls::to_bytes`]'s bit for each movement control, in field order.
const FORWARD_BIT: u8 = 1 << 0;
/// Bit of [`Controls::backward`].
const BACKWARD_BIT: u8 = 1 << 1;
/// Bit of [`Controls::turn_left`].
const TURN_LEFT_BIT: u8 = 1 << 2;
/// Bit of [`Controls::turn_right`].
const TURN_RIGHT_BIT: u8 = 1 << 3;
/// Bit of [`Controls::strafe_left`].
const STRAFE_LEFT_BIT: u8 = 1 << 4;
/// Bit of [`Controls::strafe_right`].
const STRAFE_RIGHT_BIT: u8 = 1 << 5;
/// Bit of [`Controls::run`].
const RUN_BIT: u8 = 1 << 6;
/// Bit of [`Controls::use_action`].
const USE_BIT: u8 = 1 << 7;
/// Bit of [`Controls::fire`], in the second byte; the weapon key is in its bits 1 to 3.
const FIRE_BIT: u8 = 1 << 0;
/// Bits of the second byte that hold [`Controls::weapon`].
const WEAPON_BITS: u8 = 0b1110;

/// What a key can be bound to: the controls a player moves and fights with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// Walk forward.
    Forward,
    /// Walk backward.
    Backward,
    /// Turn left (strafe left while [`Action::Strafe`] is held).
    TurnLeft,
    /// Turn right (strafe right while [`Action::Strafe`] is held).
    TurnRight,
    /// Step sideways to the left.
    StrafeLeft,
    /// Step sideways to the right.
    StrafeRight,
    /// Held, the turning keys strafe.
    Strafe,
    /// Move and turn at running speed.
    Run,
    /// Open a door, push a wall, throw the switch.
    Use,
    /// Attack.
    Fire,
    /// Take the knife.
    Knife,
    /// Take the pistol.
    Pistol,
    /// Take the machine gun.
    MachineGun,
    /// Take the chain gun.
    ChainGun,
}

impl Action {
    /// How many actions there are.
    pub const COUNT: usize = 14;
    /// Every action, in the order of [`Bindings::keys`] and of the options file.
    pub const ALL: [Self; Self::COUNT] = [
        Self::Forward,
        Self::Backward,
        Self::TurnLeft,
        Self::TurnRight,
        Self::StrafeLeft,
        Self::StrafeRight,
        Self::Strafe,
        Self::Run,
        Self::Use,
        Self::Fire,
        Self::Knife,
        Self::Pistol,
        Self::MachineGun,
        Self::ChainGun,
    ];
}

/// The [`KeyTable`] index that stands for no key in a [`Bindings`] slot (0x00 is never a
/// key's code: the decoder drops it).
pub const NO_KEY: u8 = 0;

/// Which keys do each [`Action`]: up to two for each action, each a [`KeyTable`] index or
/// [`NO_KEY`]. A plain code of a key that has a grey twin on the 101-key keyboard (the
/// arrows, Ctrl, Alt, Enter, the keypad's Home to Del) counts from either ([`key_is_down`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Bindings {
    /// The keys of each action, in [`Action::ALL`]'s order.
    pub keys: [[u8; 2]; Action::COUNT],
}

impl Default for Bindings {
    fn default() -> Self {
        Self::DEFAULT
    }
}

impl Bindings {
    /// The game's layout: arrows and W, A, S, D; Alt, `,` and `.` strafe; Shift runs;
    /// Space uses; Ctrl fires; 1 to 4 choose a weapon.
    pub const DEFAULT: Self = {
        use scancode::*;
        Self {
            keys: [
                [UP, W],
                [DOWN, S],
                [LEFT, A],
                [RIGHT, D],
                [COMMA, NO_KEY],
                [PERIOD, NO_KEY],
                [ALT, NO_KEY],
                [LEFT_SHIFT, RIGHT_SHIFT],
                [SPACE, NO_KEY],
                [CTRL, NO_KEY],
                [ONE, NO_KEY],
                [ONE + 1, NO_KEY],
                [ONE + 2, NO_KEY],
                [ONE + 3, NO_KEY],
            ],
        }
    };

    /// Whether either key of `action` is down this frame.
    pub const fn is_down(&self, keys: &KeyTable, action: Action) -> bool {
        let [first, second] = self.keys[action as usize];
        key_is_down(keys, first) || key_is_down(keys, second)
    }
}

/// Whether the key at `index` is down this frame ([`KeyTable::is_down`]); for a plain code
/// with a grey twin, the twin counts too. [`NO_KEY`] is never down. The Shifts have no
/// twin: the prefixed Shift is the controller's fake one.
pub const fn key_is_down(keys: &KeyTable, index: u8) -> bool {
    index != NO_KEY
        && (keys.is_down(index) || (has_grey_twin(index) && keys.is_down(extended(index))))
}

/// Whether the plain code `index` has a grey twin sent after 0xE0 that does the same.
pub const fn has_grey_twin(index: u8) -> bool {
    use scancode::*;
    matches!(
        index,
        ENTER | CTRL | ALT | 0x47 | UP | 0x49 | LEFT | RIGHT | 0x4F | DOWN | 0x51 | 0x52 | 0x53
    )
}

/// The key a binding keeps for a key pressed at `index`: a grey twin's plain code (so that
/// both keys count), any other index as it is.
pub const fn bound_index(index: u8) -> u8 {
    let plain = index & !RELEASE_BIT;
    if index != plain && has_grey_twin(plain) {
        plain
    } else {
        index
    }
}

/// The names of the keys a binding can hold, one word for each plain code from 0x00, `-`
/// for a code that cannot be bound (Esc opens the menu). The options file and the menu use
/// them.
const KEY_NAMES: &[u8] = b"- - 1 2 3 4 5 6 7 8 9 0 minus equals backspace tab q w e r t y u i \
o p lbracket rbracket enter ctrl a s d f g h j k l semicolon quote backquote lshift \
backslash z x c v b n m comma period slash rshift kpstar alt space capslock f1 f2 f3 f4 f5 \
f6 f7 f8 f9 f10 numlock scrolllock home up pgup kpminus left kp5 right kpplus end down \
pgdn ins del - - - f11 f12";

/// The name of the key at `index` (a plain code), as the options file writes it; `None` for
/// a key that cannot be bound, or an index past the table.
pub fn key_name(index: u8) -> Option<&'static [u8]> {
    KEY_NAMES
        .split(|&byte| byte == b' ')
        .nth(usize::from(index))
        .filter(|&name| name != b"-")
}

/// The key named `name` ([`key_name`]'s names, in any case); `None` if there is none.
pub fn key_by_name(name: &[u8]) -> Option<u8> {
    if name == b"-" {
        return None;
    }
    KEY_NAMES
        .split(|&byte| byte == b' ')
        .position(|known| known.eq_ignore_ascii_case(name))
        .map(|index| index as u8)
}

/// What the keys 0x00..0x3A type without Shift: 0 where a key types nothing.
const TYPED_PLAIN: &[u8; 0x3A] =
    b"\x00\x001234567890-=\x00\x00qwertyuiop[]\x00\x00asdfghjkl;'`\x00\\zxcvbnm,./\x00*\x00 ";
/// What the same keys type with Shift held.
const TYPED_SHIFTED: &[u8; 0x3A] =
    b"\x00\x00!@#$%^&*()_+\x00\x00QWERTYUIOP{}\x00\x00ASDFGHJKL:\"~\x00|ZXCVBNM<>?\x00*\x00 ";

/// The character the key at `index` types on a US keyboard, with Shift held or not; `None`
/// for a key that types nothing (and for every key sent after 0xE0).
pub fn typed_character(index: u8, shifted: bool) -> Option<u8> {
    let table = if shifted { TYPED_SHIFTED } else { TYPED_PLAIN };
    table
        .get(usize::from(index))
        .copied()
        .filter(|&character| character != 0)
}

impl Controls {
    /// The controls the keys down this frame ask for ([`KeyTable::is_down`]) in the game's
    /// own layout, [`Bindings::DEFAULT`] (see [`Controls::from_bindings`]).
    ///
    /// Up/W and Down/S walk; Left/A and Right/D turn, or strafe while either Alt is held;
    /// `,` and `.` always strafe; either Shift runs; Space uses; either Ctrl fires; 1 to 4
    /// choose a weapon (the lowest number held counts); Esc quits. Arrows count from
    /// the keypad and from the grey block alike. The prefixed ("fake") shifts the controller
    /// sends around grey keys do not count as Shift, or NumLock would make the arrows run.
    pub const fn from_keys(keys: &KeyTable) -> Self {
        Self::from_bindings(keys, &Bindings::DEFAULT)
    }

    /// The controls the keys down this frame ask for, each action from its keys in
    /// `bindings`: the turning actions strafe while [`Action::Strafe`] is down, the lowest
    /// weapon held counts, and Esc (which no binding holds) quits.
    pub const fn from_bindings(keys: &KeyTable, bindings: &Bindings) -> Self {
        let strafing = bindings.is_down(keys, Action::Strafe);
        let left = bindings.is_down(keys, Action::TurnLeft);
        let right = bindings.is_down(keys, Action::TurnRight);
        let weapons = [
            Action::Knife,
            Action::Pistol,
            Action::MachineGun,
            Action::ChainGun,
        ];
        let mut weapon = 0;
        while weapon < weapons.len() {
            if bindings.is_down(keys, weapons[weapon]) {
                break;
            }
            weapon += 1;
        }
        Self {
            forward: bindings.is_down(keys, Action::Forward),
            backward: bindings.is_down(keys, Action::Backward),
            turn_left: left && !strafing,
            turn_right: right && !strafing,
            strafe_left: (left && strafing) || bindings.is_down(keys, Action::StrafeLeft),
            strafe_right: (right && strafing) || bindings.is_down(keys, Action::StrafeRight),
            run: bindings.is_down(keys, Action::Run),
            use_action: bindings.is_down(keys, Action::Use),
            fire: bindings.is_down(keys, Action::Fire),
            weapon: if weapon < weapons.len() {
                weapon as u8 + 1
            } else {
                0
            },
            quit: keys.is_down(scancode::ESC),
        }
    }

    /// Whether the controls ask to walk or strafe.
    pub const fn moves(&self) -> bool {
        self.forward || self.backward || self.strafe_left || self.strafe_right
    }

    /// Everything but [`Controls::quit`] as two bytes, for recording a demo as two bytes a
    /// tic: the eight movement controls a bit each, then fire (bit 0) and the weapon key
    /// (bits 1 to 3).
    pub const fn to_bytes(&self) -> [u8; 2] {
        let mut byte = 0;
        if self.forward {
            byte |= FORWARD_BIT;
        }
        if self.backward {
            byte |= BACKWARD_BIT;
        }
        if self.turn_left {
            byte |= TURN_LEFT_BIT;
        }
        if self.turn_right {
            byte |= TURN_RIGHT_BIT;
        }
        if self.strafe_left {
            byte |= STRAFE_LEFT_BIT;
        }
        if self.strafe_right {
            byte |= STRAFE_RIGHT_BIT;
        }
        if self.run {
            byte |= RUN_BIT;
        }
        if self.use_action {
            byte |= USE_BIT;
        }
        let fire = if self.fire { FIRE_BIT } else { 0 };
        [byte, fire | ((self.weapon << 1) & WEAPON_BITS)]
    }

    /// The controls [`Controls::to_bytes`] bytes stand for, with `quit` false (a weapon key
    /// past 4 reads as none).
    pub const fn from_bytes(bytes: [u8; 2]) -> Self {
        let [byte, actions] = bytes;
        let weapon = (actions & WEAPON_BITS) >> 1;
        Self {
            forward: byte & FORWARD_BIT != 0,
            backward: byte & BACKWARD_BIT != 0,
            turn_left: byte & TURN_LEFT_BIT != 0,
            turn_right: byte & TURN_RIGHT_BIT != 0,
            strafe_left: byte & STRAFE_LEFT_BIT != 0,
            strafe_right: byte & STRAFE_RIGHT_BIT != 0,
            run: byte & RUN_BIT != 0,
            use_action: byte & USE_BIT != 0,
            fire: actions & FIRE_BIT != 0,
            weapon: if weapon <= 4 { weapon } else { 0 },
            quit: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::scancode::*;
    use super::*;

    /// Feeds `bytes` through a fresh decoder into a fresh table.
    fn table_after(bytes: &[u8]) -> KeyTable {
        let mut decoder = ScancodeDecoder::new();
        let mut keys = KeyTable::new();
        for &byte in bytes {
            if let Some(event) = decoder.feed(byte) {
                keys.apply(event);
            }
        }
        keys
    }

    #[test]
    fn a_tap_shorter_than_a_frame_acts_once() {
        // Esc and Space pressed and let go before the frame reads the table.
        let mut keys = table_after(&[ESC, ESC | 0x80, SPACE, SPACE | 0x80]);
        assert!(!keys.is_held(ESC) && !keys.is_held(SPACE));
        let controls = Controls::from_keys(&keys);
        assert!(controls.quit, "the tap of Esc is seen");
        assert!(controls.use_action, "the tap of Space is seen");
        keys.end_frame();
        let next = Controls::from_keys(&keys);
        assert!(!next.quit && !next.use_action, "and acted on once");
    }

    #[test]
    fn a_held_keys_repeats_are_not_presses() {
        // Right held, the keyboard repeating it, then let go in the frame Up goes down.
        let mut keys = table_after(&[0xE0, 0x4D]);
        keys.end_frame();
        let mut decoder = ScancodeDecoder::new();
        for byte in [0xE0, 0x4D, 0xE0, 0xCD, 0xE0, 0x48] {
            if let Some(event) = decoder.feed(byte) {
                keys.apply(event);
            }
        }
        let controls = Controls::from_keys(&keys);
        assert!(controls.forward && !controls.turn_right, "{controls:?}");
    }

    #[test]
    fn a_held_key_stays_down_across_frames() {
        let mut keys = table_after(&[UP]);
        keys.end_frame();
        assert!(Controls::from_keys(&keys).forward);
        keys.end_frame();
        assert!(Controls::from_keys(&keys).forward);
    }

    #[test]
    fn plain_press_and_release() {
        let mut decoder = ScancodeDecoder::new();
        assert_eq!(
            decoder.feed(0x48),
            Some(KeyEvent {
                index: UP,
                pressed: true
            })
        );
        assert_eq!(
            decoder.feed(0xC8),
            Some(KeyEvent {
                index: UP,
                pressed: false
            })
        );
    }

    #[test]
    fn prefix_marks_only_the_next_code() {
        let mut decoder = ScancodeDecoder::new();
        assert_eq!(decoder.feed(EXTENDED_PREFIX), None);
        assert_eq!(
            decoder.feed(0x4D),
            Some(KeyEvent {
                index: extended(RIGHT),
                pressed: true
            })
        );
        assert_eq!(
            decoder.feed(0x4D),
            Some(KeyEvent {
                index: RIGHT,
                pressed: true
            })
        );
        assert_eq!(decoder.feed(EXTENDED_PREFIX), None);
        assert_eq!(
            decoder.feed(0xCD),
            Some(KeyEvent {
                index: extended(RIGHT),
                pressed: false
            })
        );
    }

    #[test]
    fn pause_sequence_is_swallowed_whole() {
        let mut decoder = ScancodeDecoder::new();
        for byte in [0xE1, 0x1D, 0x45, 0xE1, 0x9D, 0xC5] {
            assert_eq!(decoder.feed(byte), None, "byte {byte:#04x}");
        }
        assert_eq!(
            decoder.feed(0x01),
            Some(KeyEvent {
                index: ESC,
                pressed: true
            })
        );
    }

    #[test]
    fn controller_replies_are_not_keys_and_drop_a_prefix() {
        let mut decoder = ScancodeDecoder::new();
        for byte in [0x00, 0xFA, 0xFE, 0xFF] {
            assert_eq!(decoder.feed(byte), None);
        }
        decoder.feed(EXTENDED_PREFIX);
        decoder.feed(0xFA);
        assert_eq!(decoder.feed(0x38).map(|event| event.index), Some(ALT));
    }

    #[test]
    fn several_keys_are_held_at_once() {
        let keys = table_after(&[0x11, 0xE0, 0x4B, 0x2A]);
        let controls = Controls::from_keys(&keys);
        assert!(controls.forward && controls.turn_left && controls.run);
        assert!(!controls.backward && !controls.turn_right && !controls.quit);
        // Let go: after the frame that saw the presses, nothing is down.
        let mut released = table_after(&[0x11, 0xE0, 0x4B, 0x91, 0xE0, 0xCB]);
        released.end_frame();
        assert_eq!(Controls::from_keys(&released), Controls::default());
    }

    #[test]
    fn grey_arrows_with_num_lock_do_not_run() {
        // NumLock on: the controller wraps the grey Up arrow in a fake left Shift.
        let keys = table_after(&[0xE0, 0x2A, 0xE0, 0x48]);
        let controls = Controls::from_keys(&keys);
        assert!(controls.forward);
        assert!(!controls.run);
        assert!(keys.is_held(extended(LEFT_SHIFT)));
    }

    #[test]
    fn alt_turns_turning_into_strafing() {
        let mut keys = KeyTable::new();
        keys.set(RIGHT, true);
        keys.set(A, true);
        let turning = Controls::from_keys(&keys);
        assert!(turning.turn_right && turning.turn_left);
        assert!(!turning.strafe_left && !turning.strafe_right);
        keys.set(extended(ALT), true);
        let strafing = Controls::from_keys(&keys);
        assert!(strafing.strafe_right && strafing.strafe_left);
        assert!(!strafing.turn_left && !strafing.turn_right);
    }

    #[test]
    fn comma_period_space_and_escape() {
        let mut keys = KeyTable::new();
        keys.set(COMMA, true);
        keys.set(SPACE, true);
        keys.set(ESC, true);
        let controls = Controls::from_keys(&keys);
        assert!(controls.strafe_left && controls.use_action && controls.quit);
        assert!(!controls.strafe_right);
        keys.clear();
        keys.set(PERIOD, true);
        keys.set(RIGHT_SHIFT, true);
        let controls = Controls::from_keys(&keys);
        assert!(controls.strafe_right && controls.run && !controls.quit);
    }

    #[test]
    fn every_byte_pair_round_trips() {
        for byte in 0..=u8::MAX {
            for actions in 0..=0b1001 {
                let bytes = [byte, actions];
                assert_eq!(Controls::from_bytes(bytes).to_bytes(), bytes);
            }
        }
        let all = Controls {
            forward: true,
            backward: true,
            turn_left: true,
            turn_right: true,
            strafe_left: true,
            strafe_right: true,
            run: true,
            use_action: true,
            fire: true,
            weapon: 4,
            quit: true,
        };
        assert_eq!(all.to_bytes(), [0xFF, 0b1001]);
        assert!(!Controls::from_bytes([0xFF, 0xFF]).quit);
        assert_eq!(Controls::from_bytes([0, 0b1010]).weapon, 0);
    }

    #[test]
    fn ctrl_fires_and_number_keys_choose_weapons() {
        let mut keys = KeyTable::new();
        keys.set(extended(CTRL), true);
        keys.set(ONE + 2, true);
        let controls = Controls::from_keys(&keys);
        assert!(controls.fire);
        assert_eq!(controls.weapon, 3);
        keys.clear();
        keys.set(ONE + 1, true);
        keys.set(ONE + 3, true);
        assert_eq!(Controls::from_keys(&keys).weapon, 2);
        keys.clear();
        assert_eq!(Controls::from_keys(&keys), Controls::default());
    }
}
