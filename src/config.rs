//! The options kept between runs in `MAGICRAY.CFG`: what they are ([`Options`]), their
//! defaults, and the file's text, read ([`parse`]) and written ([`write`]).
//!
//! The file is plain text a person can edit, one `name = value` a line; blank lines and
//! lines starting with `#` are skipped, spaces around the name and the value do not count,
//! and CR LF ends a line as LF does:
//!
//! ```text
//! sound = on
//! music = on
//! music_volume = 15          0 to 15
//! view_size = 20             4 to 20 (kept; the view does not change size yet)
//! mouse = on
//! mouse_speed = 5            0 to 9
//! key_forward = up w         one or two key names (controls::key_name), or none
//! ```
//!
//! A missing file is all defaults. A bad line is reported once, by line number and what is
//! wrong with it ([`BadLine`]), and the option keeps its default (or the value an earlier
//! line gave it); a name the game does not know is reported too, and skipped. Nothing in a
//! file stops the game. [`write`] gives the text [`parse`] reads back to the same options,
//! every option on its line, so the game can write the file whenever an option changes.

use crate::controls::{Action, Bindings, NO_KEY, key_by_name, key_name};
use crate::hud::decimal;

/// The file's name, next to the program.
pub const FILE_NAME: &[u8; 12] = b"MAGICRAY.CFG";
/// The largest music volume (full); 0 is silent.
pub const MUSIC_VOLUME_MAX: u8 = 15;
/// The smallest view size kept.
pub const VIEW_SIZE_MIN: u8 = 4;
/// The largest view size: the whole width, the game's view today.
pub const VIEW_SIZE_MAX: u8 = 20;
/// The fastest mouse speed; 0 is the slowest.
pub const MOUSE_SPEED_MAX: u8 = 9;
/// The most bytes [`write`] ever writes: a buffer this big always holds the file.
pub const CONFIG_MAX_BYTES: usize = 1024;

/// The options a player sets in the menu, kept in the file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Options {
    /// Sound effects on.
    pub sound: bool,
    /// Music on.
    pub music: bool,
    /// The music's volume, 0..=[`MUSIC_VOLUME_MAX`].
    pub music_volume: u8,
    /// The view's size, [`VIEW_SIZE_MIN`]..=[`VIEW_SIZE_MAX`], kept for when the view can
    /// change size.
    pub view_size: u8,
    /// The mouse turns and fires, when there is one.
    pub mouse: bool,
    /// How fast the mouse turns, 0..=[`MOUSE_SPEED_MAX`].
    pub mouse_speed: u8,
    /// The keys of each action.
    pub bindings: Bindings,
}

impl Options {
    /// The options without a file: everything on, the music at full volume, the whole
    /// view, a middling mouse and the game's own keys ([`Bindings::DEFAULT`]).
    pub const DEFAULT: Self = Self {
        sound: true,
        music: true,
        music_volume: MUSIC_VOLUME_MAX,
        view_size: VIEW_SIZE_MAX,
        mouse: true,
        mouse_speed: 5,
        bindings: Bindings::DEFAULT,
    };
}

impl Default for Options {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// One of the file's settings: an option of [`Options`] or an action's keys.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Setting {
    /// `sound`.
    Sound,
    /// `music`.
    Music,
    /// `music_volume`.
    MusicVolume,
    /// `view_size`.
    ViewSize,
    /// `mouse`.
    Mouse,
    /// `mouse_speed`.
    MouseSpeed,
    /// `key_` and the action's name ([`ACTION_NAMES`]).
    Key(Action),
}

/// The names of the settings that are not keys, in the order of [`Setting`] and the file.
const OPTION_NAMES: [&str; 6] = [
    "sound",
    "music",
    "music_volume",
    "view_size",
    "mouse",
    "mouse_speed",
];
/// The settings [`OPTION_NAMES`] name, in the same order.
const OPTION_SETTINGS: [Setting; 6] = [
    Setting::Sound,
    Setting::Music,
    Setting::MusicVolume,
    Setting::ViewSize,
    Setting::Mouse,
    Setting::MouseSpeed,
];
/// What comes before an action's name in the file.
const KEY_PREFIX: &str = "key_";

/// Each action's name, in [`Action::ALL`]'s order: the file's `key_NAME` lines and, in
/// capitals, the menu's key page.
pub const ACTION_NAMES: [&str; Action::COUNT] = [
    "forward",
    "backward",
    "turn_left",
    "turn_right",
    "strafe_left",
    "strafe_right",
    "strafe",
    "run",
    "use",
    "fire",
    "knife",
    "pistol",
    "machine_gun",
    "chain_gun",
];

/// What is wrong with a line of the file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Problem {
    /// The line is not `name = value`.
    NotASetting,
    /// The name is not one of the game's settings.
    UnknownSetting,
    /// The setting was set by an earlier line, which counts.
    Repeated,
    /// Nothing after the `=`.
    NoValue,
    /// A switch's value is neither `on` nor `off`.
    NotOnOff,
    /// A number's value is not a whole number.
    NotANumber,
    /// A number out of its setting's range.
    OutOfRange,
    /// A key's name the game does not know.
    UnknownKey,
    /// More than two keys for one action.
    TooManyKeys,
}

impl Problem {
    /// The problem in a few words, for the report.
    pub const fn message(self) -> &'static str {
        match self {
            Self::NotASetting => "not a `name = value` line",
            Self::UnknownSetting => "no such setting",
            Self::Repeated => "set again (the first line counts)",
            Self::NoValue => "no value after `=`",
            Self::NotOnOff => "should be `on` or `off`",
            Self::NotANumber => "should be a whole number",
            Self::OutOfRange => "number out of range",
            Self::UnknownKey => "no key of that name",
            Self::TooManyKeys => "more than two keys",
        }
    }
}

/// A line of the file that was not used, or not all of it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BadLine {
    /// The line's number, from 1.
    pub line: u32,
    /// What is wrong with it.
    pub problem: Problem,
}

/// The setting named `name`, if the game has it.
fn setting_by_name(name: &[u8]) -> Option<Setting> {
    if let Some(action) = name.strip_prefix(KEY_PREFIX.as_bytes()) {
        return ACTION_NAMES
            .iter()
            .position(|known| known.as_bytes() == action)
            .map(|index| Setting::Key(Action::ALL[index]));
    }
    OPTION_NAMES
        .iter()
        .position(|known| known.as_bytes() == name)
        .map(|index| OPTION_SETTINGS[index])
}

/// A setting's place among all of them: the options' in [`OPTION_SETTINGS`], then the
/// keys' in [`Action::ALL`]'s order.
const fn setting_index(setting: Setting) -> usize {
    match setting {
        Setting::Sound => 0,
        Setting::Music => 1,
        Setting::MusicVolume => 2,
        Setting::ViewSize => 3,
        Setting::Mouse => 4,
        Setting::MouseSpeed => 5,
        Setting::Key(action) => OPTION_SETTINGS.len() + action as usize,
    }
}

/// Reads the file's `text` into options, starting from [`Options::DEFAULT`]; every line
/// not used is given to `report`, once, with its problem.
pub fn parse(text: &[u8], mut report: impl FnMut(BadLine)) -> Options {
    let mut options = Options::DEFAULT;
    let mut seen = [false; OPTION_SETTINGS.len() + Action::COUNT];
    for (number, line) in text.split(|&byte| byte == b'\n').enumerate() {
        let line = line.trim_ascii();
        if line.is_empty() || line[0] == b'#' {
            continue;
        }
        let outcome = parse_line(line, &mut options, &mut seen);
        if let Err(problem) = outcome {
            report(BadLine {
                line: number as u32 + 1,
                problem,
            });
        }
    }
    options
}

/// Applies one `name = value` line to `options`, unless an earlier line set its setting
/// (`seen`, which a line used marks).
fn parse_line(line: &[u8], options: &mut Options, seen: &mut [bool]) -> Result<(), Problem> {
    let equals = line
        .iter()
        .position(|&byte| byte == b'=')
        .ok_or(Problem::NotASetting)?;
    let (name, value) = (line[..equals].trim_ascii(), line[equals + 1..].trim_ascii());
    if name.is_empty() {
        return Err(Problem::NotASetting);
    }
    let setting = setting_by_name(name).ok_or(Problem::UnknownSetting)?;
    if seen[setting_index(setting)] {
        return Err(Problem::Repeated);
    }
    if value.is_empty() {
        return Err(Problem::NoValue);
    }
    match setting {
        Setting::Sound => options.sound = switch(value)?,
        Setting::Music => options.music = switch(value)?,
        Setting::Mouse => options.mouse = switch(value)?,
        Setting::MusicVolume => options.music_volume = number(value, 0, MUSIC_VOLUME_MAX)?,
        Setting::ViewSize => options.view_size = number(value, VIEW_SIZE_MIN, VIEW_SIZE_MAX)?,
        Setting::MouseSpeed => options.mouse_speed = number(value, 0, MOUSE_SPEED_MAX)?,
        Setting::Key(action) => options.bindings.keys[action as usize] = keys(value)?,
    }
    seen[setting_index(setting)] = true;
    Ok(())
}

/// `on` or `off`.
fn switch(value: &[u8]) -> Result<bool, Problem> {
    match value {
        b"on" => Ok(true),
        b"off" => Ok(false),
        _ => Err(Problem::NotOnOff),
    }
}

/// A decimal number in `min..=max`.
fn number(value: &[u8], min: u8, max: u8) -> Result<u8, Problem> {
    if !value.iter().all(u8::is_ascii_digit) {
        return Err(Problem::NotANumber);
    }
    let mut total: u32 = 0;
    for &digit in value {
        total = (total * 10 + u32::from(digit - b'0')).min(1000);
    }
    if total < u32::from(min) || total > u32::from(max) {
        return Err(Problem::OutOfRange);
    }
    Ok(total as u8)
}

/// One or two key names, or `none`.
fn keys(value: &[u8]) -> Result<[u8; 2], Problem> {
    if value == b"none" {
        return Ok([NO_KEY; 2]);
    }
    let mut found = [NO_KEY; 2];
    let mut count = 0;
    for name in value.split(|byte| byte.is_ascii_whitespace()) {
        if name.is_empty() {
            continue;
        }
        if count == found.len() {
            return Err(Problem::TooManyKeys);
        }
        found[count] = key_by_name(name).ok_or(Problem::UnknownKey)?;
        count += 1;
    }
    Ok(found)
}

/// Text written into a caller's buffer, as far as it goes.
struct Writer<'a> {
    out: &'a mut [u8],
    len: usize,
    fits: bool,
}

impl Writer<'_> {
    fn text(&mut self, text: &[u8]) -> &mut Self {
        match self.out.get_mut(self.len..self.len + text.len()) {
            Some(room) if self.fits => {
                room.copy_from_slice(text);
                self.len += text.len();
            }
            _ => self.fits = false,
        }
        self
    }
}

/// Writes `options` as the file's text into `out` and returns its length; `None` if `out`
/// is too small (one of [`CONFIG_MAX_BYTES`] never is).
pub fn write(options: &Options, out: &mut [u8]) -> Option<usize> {
    let mut writer = Writer {
        out,
        len: 0,
        fits: true,
    };
    writer.text(b"# Magic Rays options: name = value, one a line\n");
    let keys = Action::ALL.map(Setting::Key);
    for setting in OPTION_SETTINGS.iter().chain(keys.iter()) {
        let name = match setting {
            Setting::Key(action) => {
                writer.text(KEY_PREFIX.as_bytes());
                ACTION_NAMES[*action as usize]
            }
            other => OPTION_NAMES[setting_index(*other)],
        };
        writer.text(name.as_bytes()).text(b" =");
        let mut digits = [0u8; 10];
        let switch = |on: bool| -> &'static [u8] { if on { b" on" } else { b" off" } };
        match *setting {
            Setting::Sound => writer.text(switch(options.sound)),
            Setting::Music => writer.text(switch(options.music)),
            Setting::Mouse => writer.text(switch(options.mouse)),
            Setting::MusicVolume => {
                writer
                    .text(b" ")
                    .text(decimal(u32::from(options.music_volume), 1, &mut digits))
            }
            Setting::ViewSize => {
                writer
                    .text(b" ")
                    .text(decimal(u32::from(options.view_size), 1, &mut digits))
            }
            Setting::MouseSpeed => {
                writer
                    .text(b" ")
                    .text(decimal(u32::from(options.mouse_speed), 1, &mut digits))
            }
            Setting::Key(action) => {
                let names = options.bindings.keys[action as usize].map(key_name);
                if names.iter().all(Option::is_none) {
                    writer.text(b" none");
                }
                for name in names.into_iter().flatten() {
                    writer.text(b" ").text(name);
                }
                &mut writer
            }
        };
        writer.text(b"\n");
    }
    writer.fits.then_some(writer.len)
}
