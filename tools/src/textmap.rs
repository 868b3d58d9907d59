//! The plain-text map format, and [`Level`], the in-memory level every map source becomes.
//!
//! A text map is what a level designer writes in any editor, and what the benchmark scene
//! (`tools/assets/bench/bench.map`) already is. One file is one level:
//!
//! ```text
//! # Lines starting with '#' are comments; blank lines are ignored.
//! name: The Cellars          <- optional directives, before the grid
//! floor: 90
//! ceiling: 22
//! pushwall: 3
//! par: 1:30
//! mark: E = elite standing south from hard
//! 1111111
//! 1^..pE1                    <- the grid: one line a row, north first
//! 1111111
//! ```
//!
//! Directives (all before the first grid row; each at most once but `mark`):
//! - `name: TEXT`: the level's name, printable ASCII, at most 31 characters (default: the
//!   file's stem);
//! - `floor: N`, `ceiling: N`: palette indices 0..=255 (defaults [`DEFAULT_FLOOR`] and
//!   [`DEFAULT_CEILING`], mid and dark grey);
//! - `pushwall: M`: the wall mark (`1`..`9`, `A`..`Z`) that push-walls look like (default `1`);
//! - `par: M:SS`: the par time the end-of-level tally compares the time taken with, a
//!   multiple of 5 seconds from 0:05 to 21:15 (default: no par);
//! - `mark: C = KIND STANCE FACING [from DIFFICULTY]`: the character `C` marks an enemy in
//!   this map. KIND is `guard` or `elite`; STANCE `standing` or `patrol` (setting off in its
//!   facing); FACING `north`, `east`, `south` or `west`; DIFFICULTY `easy`, `medium`, `hard`
//!   or `hardest`, the easiest difficulty at which the enemy appears (default `easy`: at
//!   all). `C` is any one character but the format's own marks below, `#`, `:` and control
//!   characters; a wall mark may be taken (`E`, say), and is then no wall in this map, so it
//!   cannot be the `pushwall` mark, and a cell of it on the map's edge is refused. Each
//!   character is defined once.
//!
//! The grid: every row has the same length; at most 64 rows of at most 64 cells. Row 0 is
//! the north edge, column 0 the west edge. Trailing spaces are ignored; any other character
//! not listed here (or defined by a `mark`) is an error.
//!
//! | mark | cell |
//! |------|------|
//! | `.` | empty |
//! | `1`..`9`, `A`..`Z` | wall drawn with wall texture 1..35 |
//! | `*` | the exit switch (a wall with the exit texture) |
//! | `%` | push-wall (looks like the `pushwall:` texture) |
//! | `^` `>` `v` `<` | the player's start, facing north, east, south, west |
//! | `-` `|` | door; `-` slab runs west-east (walls west and east), `|` north-south |
//! | `=` `!` | door locked with the gold key (`=` west-east, `!` north-south) |
//! | `~` `;` | door locked with the silver key (`~` west-east, `;` north-south) |
//! | `p` `o` `f` `b` `t` | object: pillar, lamp (overhead light), plant (fern), barrel, table |
//! | `x` `c` `h` `g` `a` | pickup: treasure, chest, health, gold key, silver key (Ag) |
//! | `i` `m` `z` `y` | pickup: ammo clip, machine gun, chain gun (the last gun), food (yum) |
//! | `n` `e` `s` `w` | guard standing, facing north, east, south, west (from easy) |
//! | `u` `r` `d` `l` | guard on patrol, setting off up (north), right, down, left |
//! | any `mark:` | the enemy its directive defines |
//!
//! A playable level needs exactly one start; the bench scene needs none. Every problem is
//! reported as `file:line:column: message` (columns count from 1), followed, as rustc shows
//! its own, by the line itself and a caret under the column (see [`describe`]). The parser
//! reports all of them, not only the first, so that `tools check` can list them in one go
//! (of a grid wider or taller than 64 cells only the size and the first 64x64 cells);
//! [`describe`] shows the first [`MAX_SHOWN_PROBLEMS`] and counts the rest.

use std::fmt;

use annotate_snippets::{AnnotationKind, Group, Renderer, Snippet};
use magic_rays::map::MAX_SIDE;
use magic_rays::pack::{MAX_NAME_LEN, MAX_PAR_SECONDS, PAR_UNIT_SECONDS};
use magic_rays::things::{
    Difficulty, DoorOrientation, EnemyKind, Facing, Key, ObjectKind, PickupKind, Thing, ThingKind,
};

use crate::palette::{Ramp, ramp};

/// The floor colour of a level that does not choose one: a mid grey.
pub const DEFAULT_FLOOR: u8 = ramp(Ramp::Grey, 7);
/// The ceiling colour of a level that does not choose one: a dark grey.
pub const DEFAULT_CEILING: u8 = ramp(Ramp::Grey, 4);
/// The most wall textures a map can name: `1`..`9` then `A`..`Z`.
pub const MAX_MAP_WALLS: u8 = 35;

/// One cell of a level's grid before the textures are known.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cell {
    /// Open floor (doors, things and the start stand on open floor).
    Empty,
    /// A wall drawn with wall texture `n` (1-based, as written in the map).
    Wall(u8),
    /// The exit switch, drawn with the pack's exit texture.
    Exit,
}

/// A level as read from any source, ready to be packed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Level {
    /// Printable ASCII, at most 31 bytes.
    pub name: String,
    /// Width in cells, 1..=64.
    pub width: usize,
    /// Height in cells, 1..=64.
    pub height: usize,
    /// `width * height` cells, row by row, north first.
    pub cells: Vec<Cell>,
    /// Palette index of the floor.
    pub floor: u8,
    /// Palette index of the ceiling.
    pub ceiling: u8,
    /// The start cell and facing; `None` only for the bench scene.
    pub start: Option<(u8, u8, Facing)>,
    /// Doors, push-walls, objects, pickups and enemies, in reading order.
    pub things: Vec<Thing>,
    /// The par time in seconds, a multiple of [`PAR_UNIT_SECONDS`] up to
    /// [`MAX_PAR_SECONDS`]; 0 when the level has none.
    pub par_seconds: u16,
}

impl Level {
    /// The cell at (x, y); callers stay inside the grid.
    pub fn cell(&self, x: usize, y: usize) -> Cell {
        self.cells[y * self.width + x]
    }
}

/// One problem found in a map source: where (file, and line and column when known) and what.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Problem {
    /// The file, as the user named it.
    pub file: String,
    /// 1-based line and column, when the problem has a place in a text file.
    pub at: Option<(usize, usize)>,
    /// What is wrong, in words.
    pub message: String,
}

impl Problem {
    /// A problem at a line and column of `file`.
    pub fn at(file: &str, line: usize, column: usize, message: impl Into<String>) -> Self {
        Self {
            file: file.to_owned(),
            at: Some((line, column)),
            message: message.into(),
        }
    }

    /// A problem with the whole of `file`.
    pub fn in_file(file: &str, message: impl Into<String>) -> Self {
        Self {
            file: file.to_owned(),
            at: None,
            message: message.into(),
        }
    }
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.at {
            Some((line, column)) => write!(f, "{}:{line}:{column}: {}", self.file, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

impl Problem {
    /// The problem as rustc shows its own: the `file:line:column: message` line, then, when
    /// the problem has a place and `source` (the text it was found in) has that line, the
    /// line under a gutter with its number, and a caret under the column:
    ///
    /// ```text
    /// bad.map:2:2: unknown map character `?`
    ///   |
    /// 2 | 1?1
    ///   |  ^
    /// ```
    ///
    /// The header is kept in the form `file:line:column:`, which editors and `grep` read;
    /// the snippet leaves out its own `-->` line, which would only repeat it.
    pub fn describe(&self, source: &str) -> String {
        let header = self.to_string();
        let Some((line_number, column)) = self.at else {
            return header;
        };
        let Some(line) = line_number
            .checked_sub(1)
            .and_then(|index| source.lines().nth(index))
        else {
            return header;
        };
        let line = line.trim_end();
        // The column counts characters; the span is in bytes. Past the end of the line (a
        // row too short) the caret stands just after its last character.
        let start = column
            .checked_sub(1)
            .and_then(|index| line.char_indices().nth(index))
            .map_or(line.len(), |(offset, _)| offset);
        let end = line[start..]
            .chars()
            .next()
            .map_or(start, |character| start + character.len_utf8());
        let snippet = Snippet::source(line)
            .line_start(line_number)
            .annotation(AnnotationKind::Primary.span(start..end));
        let report = [Group::with_level(annotate_snippets::Level::ERROR).element(snippet)];
        format!("{header}\n{}", Renderer::plain().render(&report))
    }
}

/// The most problems [`describe`] shows of one map; it counts the rest in a last line.
pub const MAX_SHOWN_PROBLEMS: usize = 100;

/// Joins problems into one message, each as [`Problem::describe`] shows it against `source`,
/// the text they were found in (a problem without a place is its one line): the first
/// [`MAX_SHOWN_PROBLEMS`], then `and N more problems` if there are more.
pub fn describe(problems: &[Problem], source: &str) -> String {
    let mut lines: Vec<String> = problems
        .iter()
        .take(MAX_SHOWN_PROBLEMS)
        .map(|problem| problem.describe(source))
        .collect();
    if let Some(more) = problems
        .len()
        .checked_sub(MAX_SHOWN_PROBLEMS)
        .filter(|&n| n > 0)
    {
        lines.push(format!("and {more} more problems"));
    }
    lines.join("\n")
}

/// Whether a level must have a start.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StartRule {
    /// Exactly one start: a level the player plays.
    Required,
    /// At most one start: the bench scene, whose cameras come from its path.
    Optional,
}

/// The wall texture number of a wall mark: `1`..`9` are 1..9, `A`..`Z` are 10..35.
pub fn wall_mark(mark: char) -> Option<u8> {
    match mark {
        '1'..='9' => Some(mark as u8 - b'0'),
        'A'..='Z' => Some(mark as u8 - b'A' + 10),
        _ => None,
    }
}

/// What a grid character stands for, apart from walls.
enum Mark {
    Empty,
    Exit,
    PushWall,
    Start(Facing),
    Thing(ThingKind),
}

fn door(orientation: DoorOrientation, lock: Option<Key>) -> Mark {
    Mark::Thing(ThingKind::Door { orientation, lock })
}

fn guard(facing: Facing, patrol: bool) -> Mark {
    Mark::Thing(ThingKind::Enemy {
        kind: EnemyKind::Guard,
        facing,
        patrol,
        from_difficulty: Difficulty::Easy,
    })
}

fn mark(character: char) -> Option<Mark> {
    use DoorOrientation::{NorthSouth, WestEast};
    use Facing::{East, North, South, West};
    Some(match character {
        '.' => Mark::Empty,
        '*' => Mark::Exit,
        '%' => Mark::PushWall,
        '^' => Mark::Start(North),
        '>' => Mark::Start(East),
        'v' => Mark::Start(South),
        '<' => Mark::Start(West),
        '-' => door(WestEast, None),
        '|' => door(NorthSouth, None),
        '=' => door(WestEast, Some(Key::Gold)),
        '!' => door(NorthSouth, Some(Key::Gold)),
        '~' => door(WestEast, Some(Key::Silver)),
        ';' => door(NorthSouth, Some(Key::Silver)),
        'p' => Mark::Thing(ThingKind::Object(ObjectKind::Pillar)),
        'o' => Mark::Thing(ThingKind::Object(ObjectKind::Lamp)),
        'f' => Mark::Thing(ThingKind::Object(ObjectKind::Plant)),
        'b' => Mark::Thing(ThingKind::Object(ObjectKind::Barrel)),
        't' => Mark::Thing(ThingKind::Object(ObjectKind::Table)),
        'x' => Mark::Thing(ThingKind::Pickup(PickupKind::Treasure)),
        'c' => Mark::Thing(ThingKind::Pickup(PickupKind::Chest)),
        'h' => Mark::Thing(ThingKind::Pickup(PickupKind::Health)),
        'g' => Mark::Thing(ThingKind::Pickup(PickupKind::KeyGold)),
        'a' => Mark::Thing(ThingKind::Pickup(PickupKind::KeySilver)),
        'i' => Mark::Thing(ThingKind::Pickup(PickupKind::Clip)),
        'm' => Mark::Thing(ThingKind::Pickup(PickupKind::MachineGun)),
        'z' => Mark::Thing(ThingKind::Pickup(PickupKind::ChainGun)),
        'y' => Mark::Thing(ThingKind::Pickup(PickupKind::Food)),
        'n' => guard(North, false),
        'e' => guard(East, false),
        's' => guard(South, false),
        'w' => guard(West, false),
        'u' => guard(North, true),
        'r' => guard(East, true),
        'd' => guard(South, true),
        'l' => guard(West, true),
        _ => return None,
    })
}

/// Checks a level name: printable ASCII, 1..=31 bytes.
pub fn check_name(name: &str) -> Result<(), String> {
    if name.is_empty() || name.len() > MAX_NAME_LEN {
        return Err(format!(
            "a level name must be 1 to {MAX_NAME_LEN} characters, not {}",
            name.len()
        ));
    }
    if !name.bytes().all(|byte| (0x20..0x7f).contains(&byte)) {
        return Err("a level name must be printable ASCII".into());
    }
    Ok(())
}

/// The stem of a file name, as a default level name (cut to 31 bytes, non-ASCII replaced).
pub fn name_from_file(file: &str) -> String {
    let stem = std::path::Path::new(file).file_stem().map_or_else(
        || file.to_owned(),
        |stem| stem.to_string_lossy().into_owned(),
    );
    let printable: String = stem
        .chars()
        .map(|c| if (' '..='~').contains(&c) { c } else { '_' })
        .take(MAX_NAME_LEN)
        .collect();
    if printable.is_empty() {
        "level".into()
    } else {
        printable
    }
}

/// The par time in seconds that `seconds` makes, or why a level record cannot hold it: more
/// than zero, a multiple of [`PAR_UNIT_SECONDS`], at most [`MAX_PAR_SECONDS`] (21:15).
pub fn check_par(seconds: u64) -> Result<u16, String> {
    let unit = u64::from(PAR_UNIT_SECONDS);
    if seconds == 0 {
        return Err("a par of 0:00 is no par (leave it out instead)".into());
    }
    if seconds > u64::from(MAX_PAR_SECONDS) {
        return Err(format!(
            "the par {} is past {}, the longest a level holds",
            par_text(seconds),
            par_text(MAX_PAR_SECONDS.into())
        ));
    }
    if !seconds.is_multiple_of(unit) {
        return Err(format!(
            "the par {} is not a multiple of {unit} seconds",
            par_text(seconds)
        ));
    }
    Ok(seconds as u16)
}

/// A par written `M:SS` (minutes, then two digits of seconds under 60), checked as
/// [`check_par`] does.
pub fn parse_par(text: &str) -> Result<u16, String> {
    let malformed = || format!("a par is written M:SS, such as 1:30, not `{text}`");
    let (minutes, seconds) = text.split_once(':').ok_or_else(malformed)?;
    let all_digits = |part: &str| !part.is_empty() && part.bytes().all(|b| b.is_ascii_digit());
    if !all_digits(minutes) || !all_digits(seconds) || seconds.len() != 2 {
        return Err(malformed());
    }
    let minutes: u64 = minutes.parse().map_err(|_| malformed())?;
    let seconds: u64 = seconds.parse().map_err(|_| malformed())?;
    if seconds >= 60 {
        return Err(malformed());
    }
    check_par(minutes.saturating_mul(60).saturating_add(seconds))
}

/// Seconds written `M:SS`.
pub fn par_text(seconds: u64) -> String {
    format!("{}:{:02}", seconds / 60, seconds % 60)
}

/// An enemy mark that a `mark:` directive defines for one map.
struct DefinedMark {
    character: char,
    enemy: ThingKind,
    /// The directive's line, for messages.
    line: usize,
}

/// The directives a map may set before its grid.
#[derive(Default)]
struct Directives {
    name: Option<String>,
    floor: Option<u8>,
    ceiling: Option<u8>,
    /// The push-walls' wall mark, its texture and the directive's line.
    pushwall: Option<(char, u8, usize)>,
    par: Option<u16>,
    marks: Vec<DefinedMark>,
}

impl Directives {
    fn defined_mark(&self, character: char) -> Option<&DefinedMark> {
        self.marks.iter().find(|mark| mark.character == character)
    }
}

/// The words of `text`, each with the column (counted from 1) it starts at, given that
/// `text` starts at column `first_column`.
fn words_with_columns(text: &str, first_column: usize) -> Vec<(usize, &str)> {
    let mut words = Vec::new();
    let mut start = None;
    for (column, (offset, character)) in (first_column..).zip(text.char_indices()) {
        match (character.is_whitespace(), start) {
            (false, None) => start = Some((column, offset)),
            (true, Some((word_column, word_start))) => {
                words.push((word_column, &text[word_start..offset]));
                start = None;
            }
            _ => {}
        }
    }
    if let Some((word_column, word_start)) = start {
        words.push((word_column, &text[word_start..]));
    }
    words
}

/// What a `mark:` directive should look like, for its messages.
const MARK_FORM: &str = "`mark: C = guard|elite standing|patrol north|east|south|west`, \
                         optionally followed by `from easy|medium|hard|hardest`";

/// Reads the value of a `mark:` directive, which starts at `column` of its line: the
/// character and the enemy it marks, or the column and words of what is wrong.
fn mark_definition(value: &str, column: usize) -> Result<(char, ThingKind), (usize, String)> {
    let Some((character_part, definition)) = value.split_once('=') else {
        return Err((column, format!("`mark` wants {MARK_FORM}")));
    };
    let mut characters = character_part.trim_end().chars();
    let character = match (characters.next(), characters.next()) {
        (Some(character), None) => character,
        _ => {
            return Err((
                column,
                "`mark` defines one character: the one before `=`".into(),
            ));
        }
    };
    let refusal = match character {
        '#' => Some("it starts a comment"),
        ':' => Some("it makes a line a directive"),
        _ if character.is_control() => Some("it is a control character"),
        _ if mark(character).is_some() => Some("it is one of the map format's own marks"),
        _ => None,
    };
    if let Some(reason) = refusal {
        return Err((
            column,
            format!("`{}` cannot be a mark: {reason}", character.escape_debug()),
        ));
    }
    let definition_column = column + character_part.chars().count() + 1;
    let words = words_with_columns(definition, definition_column);
    let end_column = definition_column + definition.trim_end().chars().count();
    let word = |index: usize| words.get(index).copied().unwrap_or((end_column, ""));
    let wrong = |(column, word): (usize, &str), wanted: &str| {
        let found = if word.is_empty() {
            "nothing".to_owned()
        } else {
            format!("`{word}`")
        };
        Err((column, format!("`mark` wants {wanted} here, not {found}")))
    };
    let kind = match word(0) {
        (_, "guard") => EnemyKind::Guard,
        (_, "elite") => EnemyKind::Elite,
        other => return wrong(other, "`guard` or `elite`"),
    };
    let patrol = match word(1) {
        (_, "standing") => false,
        (_, "patrol") => true,
        other => return wrong(other, "`standing` or `patrol`"),
    };
    let facing = match word(2) {
        (_, "north") => Facing::North,
        (_, "east") => Facing::East,
        (_, "south") => Facing::South,
        (_, "west") => Facing::West,
        other => return wrong(other, "a facing (`north`, `east`, `south` or `west`)"),
    };
    let from_difficulty = match word(3) {
        (_, "") => Difficulty::Easy,
        (_, "from") => match word(4) {
            (_, "easy") => Difficulty::Easy,
            (_, "medium") => Difficulty::Medium,
            (_, "hard") => Difficulty::Hard,
            (_, "hardest") => Difficulty::Hardest,
            other => {
                return wrong(
                    other,
                    "a difficulty (`easy`, `medium`, `hard` or `hardest`)",
                );
            }
        },
        other => return wrong(other, "`from` and a difficulty, or the line's end"),
    };
    if let Some(&extra) = words.get(5) {
        return wrong(extra, "the line's end");
    }
    let enemy = ThingKind::Enemy {
        kind,
        facing,
        patrol,
        from_difficulty,
    };
    Ok((character, enemy))
}

/// Reads one `key: value` directive of line `line`, whose value starts at `value_column`,
/// into `directives`, or says where (a column) and what is wrong with it.
fn directive(
    directives: &mut Directives,
    key: &str,
    value: &str,
    line: usize,
    value_column: usize,
) -> Result<(), (usize, String)> {
    let at_start = |message: String| (1, message);
    let colour = |value: &str| {
        value.parse::<u8>().map_err(|_| {
            at_start(format!(
                "`{key}` wants a palette index 0..=255, not `{value}`"
            ))
        })
    };
    let twice = || at_start(format!("`{key}` is given twice"));
    match key {
        "name" => {
            check_name(value).map_err(at_start)?;
            if directives.name.replace(value.to_owned()).is_some() {
                return Err(twice());
            }
        }
        "floor" => {
            if directives.floor.replace(colour(value)?).is_some() {
                return Err(twice());
            }
        }
        "ceiling" => {
            if directives.ceiling.replace(colour(value)?).is_some() {
                return Err(twice());
            }
        }
        "pushwall" => {
            let mut chars = value.chars();
            let (mark, texture) = match (chars.next(), chars.next()) {
                (Some(mark), None) => wall_mark(mark).map(|texture| (mark, texture)),
                _ => None,
            }
            .ok_or_else(|| {
                at_start(format!(
                    "`pushwall` wants one wall mark (1-9, A-Z), not `{value}`"
                ))
            })?;
            if directives.pushwall.replace((mark, texture, line)).is_some() {
                return Err(twice());
            }
        }
        "par" => {
            let seconds = parse_par(value).map_err(|message| (value_column, message))?;
            if directives.par.replace(seconds).is_some() {
                return Err(twice());
            }
        }
        "mark" => {
            let (character, enemy) = mark_definition(value, value_column)?;
            if let Some(first) = directives.defined_mark(character) {
                return Err((
                    value_column,
                    format!(
                        "`{character}` is already marked, by the `mark` on line {}",
                        first.line
                    ),
                ));
            }
            directives.marks.push(DefinedMark {
                character,
                enemy,
                line,
            });
        }
        _ => {
            return Err(at_start(format!(
                "unknown directive `{key}` (known: name, floor, ceiling, pushwall, par, mark)"
            )));
        }
    }
    Ok(())
}

/// Whether a line before the grid is a directive: a lowercase word, a colon. Gives the key,
/// the value (trimmed) and the column the value starts at.
fn split_directive(line: &str) -> Option<(&str, &str, usize)> {
    let (key, rest) = line.split_once(':')?;
    let is_word = !key.is_empty() && key.bytes().all(|byte| byte.is_ascii_lowercase());
    let value = rest.trim();
    let value_column = key.len() + 2 + (rest.chars().count() - rest.trim_start().chars().count());
    is_word.then_some((key, value, value_column))
}

/// A problem for a `mark:` directive that defines the `pushwall:` wall mark.
fn pushwall_mark_problem(directives: &Directives, file: &str) -> Option<Problem> {
    let (pushwall, _, pushwall_line) = directives.pushwall?;
    let taken = directives.defined_mark(pushwall)?;
    Some(Problem::at(
        file,
        taken.line,
        1,
        format!(
            "`{pushwall}` cannot be a mark: it is the push-walls' wall mark (the `pushwall` \
             on line {pushwall_line})"
        ),
    ))
}

/// Parses a text map. `file` is the name used in messages. Returns every problem found.
pub fn parse(text: &str, file: &str, rule: StartRule) -> Result<Level, Vec<Problem>> {
    let mut problems = Vec::new();
    let mut directives = Directives::default();
    let mut rows: Vec<(usize, Vec<char>)> = Vec::new();
    for (index, raw) in text.lines().enumerate() {
        let line_number = index + 1;
        let line = raw.trim_end();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        if rows.is_empty() {
            if let Some((key, value, value_column)) = split_directive(line) {
                if let Err((column, message)) =
                    directive(&mut directives, key, value, line_number, value_column)
                {
                    problems.push(Problem::at(file, line_number, column, message));
                }
                continue;
            }
        } else if split_directive(line).is_some() {
            problems.push(Problem::at(
                file,
                line_number,
                1,
                "a directive after the grid has started (directives go first)",
            ));
            continue;
        }
        rows.push((line_number, line.chars().collect()));
    }
    problems.extend(pushwall_mark_problem(&directives, file));
    let Some((first_line, first_row)) = rows.first() else {
        problems.push(Problem::in_file(file, "the map has no grid rows"));
        return Err(problems);
    };
    let width = first_row.len();
    let first_line = *first_line;
    if width > MAX_SIDE {
        problems.push(Problem::at(
            file,
            first_line,
            MAX_SIDE + 1,
            format!("the map is {width} cells wide; at most {MAX_SIDE} are allowed"),
        ));
    }
    if rows.len() > MAX_SIDE {
        problems.push(Problem::at(
            file,
            rows[MAX_SIDE].0,
            1,
            format!(
                "the map has {} rows; at most {MAX_SIDE} are allowed",
                rows.len()
            ),
        ));
    }
    let pushwall_texture = directives.pushwall.map_or(1, |(_, texture, _)| texture);
    let height = rows.len();
    // Past the largest grid only the size is reported: the cells there are not read.
    let read_width = width.min(MAX_SIDE);
    let mut cells = Vec::with_capacity(read_width * rows.len().min(MAX_SIDE));
    let mut things = Vec::new();
    let mut starts: Vec<(usize, usize, u8, u8, Facing)> = Vec::new();
    for (y, (line_number, row)) in rows.iter().take(MAX_SIDE).enumerate() {
        if row.len() != width {
            problems.push(Problem::at(
                file,
                *line_number,
                row.len().min(width) + 1,
                format!(
                    "this row has {} cells but the first row (line {first_line}) has {width}",
                    row.len()
                ),
            ));
        }
        for x in 0..read_width {
            let column = x + 1;
            let Some(&character) = row.get(x) else {
                cells.push(Cell::Empty);
                continue;
            };
            let (cell_x, cell_y) = (x as u8, y as u8);
            if let Some(defined) = directives.defined_mark(character) {
                let on_edge = x == 0 || y == 0 || x + 1 == width || y + 1 == height;
                if on_edge && wall_mark(character).is_some() {
                    problems.push(Problem::at(
                        file,
                        *line_number,
                        column,
                        format!(
                            "an enemy on the map's edge: `{character}` marks an enemy here (the \
                             `mark` on line {}), so it is no wall in this map",
                            defined.line
                        ),
                    ));
                }
                cells.push(Cell::Empty);
                things.push(Thing {
                    x: cell_x,
                    y: cell_y,
                    kind: defined.enemy,
                });
                continue;
            }
            if let Some(texture) = wall_mark(character) {
                cells.push(Cell::Wall(texture));
                continue;
            }
            match mark(character) {
                Some(Mark::Empty) => cells.push(Cell::Empty),
                Some(Mark::Exit) => cells.push(Cell::Exit),
                Some(Mark::PushWall) => {
                    cells.push(Cell::Wall(pushwall_texture));
                    things.push(Thing {
                        x: cell_x,
                        y: cell_y,
                        kind: ThingKind::PushWall,
                    });
                }
                Some(Mark::Start(facing)) => {
                    cells.push(Cell::Empty);
                    if let Some(&(line, col, ..)) = starts.first() {
                        problems.push(Problem::at(
                            file,
                            *line_number,
                            column,
                            format!("a second start (the first is at line {line}, column {col})"),
                        ));
                    }
                    starts.push((*line_number, column, cell_x, cell_y, facing));
                }
                Some(Mark::Thing(kind)) => {
                    cells.push(Cell::Empty);
                    things.push(Thing {
                        x: cell_x,
                        y: cell_y,
                        kind,
                    });
                }
                None => problems.push(Problem::at(
                    file,
                    *line_number,
                    column,
                    format!("unknown map character `{}`", character.escape_debug()),
                )),
            }
        }
    }
    if starts.is_empty() && rule == StartRule::Required {
        problems.push(Problem::in_file(
            file,
            "the map has no start (mark it with ^ > v or <)",
        ));
    }
    if !problems.is_empty() {
        return Err(problems);
    }
    Ok(Level {
        name: directives.name.unwrap_or_else(|| name_from_file(file)),
        width,
        height,
        cells,
        floor: directives.floor.unwrap_or(DEFAULT_FLOOR),
        ceiling: directives.ceiling.unwrap_or(DEFAULT_CEILING),
        start: starts.first().map(|&(.., x, y, facing)| (x, y, facing)),
        things,
        par_seconds: directives.par.unwrap_or(0),
    })
}

/// The text of the largest map, 64x64, walled all round, with the start in its north-west
/// corner facing east and `marks` (at most 3,843) in the cells after it, in reading order: a
/// room to hold many things, for the tests of the capacities.
pub fn room_with(marks: &[char]) -> String {
    let inside = MAX_SIDE - 2;
    let mut cells = vec!['.'; inside * inside];
    cells[0] = '>';
    cells[1..=marks.len()].copy_from_slice(marks);
    let wall = "1".repeat(inside + 2);
    let mut text = format!("{wall}\n");
    for row in cells.chunks(inside) {
        text.push('1');
        text.extend(row);
        text.push_str("1\n");
    }
    text.push_str(&wall);
    text.push('\n');
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wall_marks_cover_one_to_thirty_five() {
        assert_eq!(wall_mark('1'), Some(1));
        assert_eq!(wall_mark('9'), Some(9));
        assert_eq!(wall_mark('A'), Some(10));
        assert_eq!(wall_mark('Z'), Some(MAX_MAP_WALLS));
        assert_eq!(wall_mark('0'), None);
        assert_eq!(wall_mark('a'), None);
    }

    #[test]
    fn a_small_map_reads_with_its_directives_and_marks() {
        let text = "# test\nname: Hall\nfloor: 3\nceiling: 4\npushwall: B\n\
                    1111\n1>%1\n1-g1\n1*11\n";
        let level = parse(text, "hall.map", StartRule::Required).unwrap();
        assert_eq!((level.width, level.height), (4, 4));
        assert_eq!(level.name, "Hall");
        assert_eq!((level.floor, level.ceiling), (3, 4));
        assert_eq!(level.start, Some((1, 1, Facing::East)));
        assert_eq!(level.cell(2, 1), Cell::Wall(11));
        assert_eq!(level.cell(1, 3), Cell::Exit);
        assert_eq!(level.cell(1, 2), Cell::Empty);
        assert_eq!(level.things.len(), 3);
        assert_eq!(level.things[0].kind, ThingKind::PushWall);
        assert_eq!(
            level.things[1].kind,
            ThingKind::Door {
                orientation: DoorOrientation::WestEast,
                lock: None
            }
        );
        assert_eq!(
            (level.things[2].x, level.things[2].y),
            (2, 2),
            "the gold key stands where it was drawn"
        );
    }

    #[test]
    fn every_problem_is_reported_with_its_place() {
        let text = "111\n1?1\n11\n1^^\n";
        let problems = parse(text, "bad.map", StartRule::Required).unwrap_err();
        let messages: Vec<String> = problems.iter().map(Problem::to_string).collect();
        assert!(messages[0].starts_with("bad.map:2:2: unknown map character `?`"));
        assert!(messages[1].starts_with("bad.map:3:3: this row has 2 cells"));
        assert!(messages[2].starts_with("bad.map:4:3: a second start"));
        assert_eq!(messages.len(), 3);
    }

    #[test]
    fn a_described_problem_shows_its_line_and_a_caret_under_the_column() {
        let text = "111\n1?1\n11\n1^^\n";
        let problems = parse(text, "bad.map", StartRule::Required).unwrap_err();
        let described = describe(&problems, text);
        let expected = "bad.map:2:2: unknown map character `?`\n  |\n2 | 1?1\n  |  ^\n\
                        bad.map:3:3: this row has 2 cells but the first row (line 1) has 3\n  \
                        |\n3 | 11\n  |   ^\n\
                        bad.map:4:3: a second start (the first is at line 4, column 2)\n  \
                        |\n4 | 1^^\n  |   ^";
        assert_eq!(described, expected);
    }

    #[test]
    fn a_caret_counts_characters_and_a_problem_without_a_place_is_one_line() {
        let text = "# \u{e9}\n1\u{e9}\u{e9}?\n";
        let problems = parse(text, "accents.map", StartRule::Optional).unwrap_err();
        let described = describe(&problems, text);
        assert!(
            described.ends_with("2 | 1\u{e9}\u{e9}?\n  |    ^"),
            "{described}"
        );
        let no_place = Problem::in_file("a.map", "the map has no start");
        assert_eq!(no_place.describe(text), "a.map: the map has no start");
        let past_the_text = Problem::at("a.map", 9, 1, "nowhere");
        assert_eq!(past_the_text.describe(text), "a.map:9:1: nowhere");
    }
    #[test]
    fn the_fights_pickups_have_marks() {
        let level = parse(
            "11111\n1>im1\n1zy.1\n11111\n",
            "guns.map",
            StartRule::Required,
        )
        .unwrap();
        let kinds: Vec<ThingKind> = level.things.iter().map(|thing| thing.kind).collect();
        assert_eq!(
            kinds,
            [
                PickupKind::Clip,
                PickupKind::MachineGun,
                PickupKind::ChainGun,
                PickupKind::Food
            ]
            .map(ThingKind::Pickup)
        );
    }

    #[test]
    fn a_mark_directive_defines_an_enemy_with_its_difficulty() {
        let text = "mark: E = elite standing south from hard\n\
                    mark: @ = guard patrol west\n\
                    mark:\u{e9}=elite patrol north from hardest\n\
                    par: 1:30\n\
                    11111\n1>E@1\n1\u{e9}..1\n11111\n";
        let level = parse(text, "marks.map", StartRule::Required).unwrap();
        let enemy = |kind, facing, patrol, from_difficulty| ThingKind::Enemy {
            kind,
            facing,
            patrol,
            from_difficulty,
        };
        let kinds: Vec<ThingKind> = level.things.iter().map(|thing| thing.kind).collect();
        assert_eq!(
            kinds,
            [
                enemy(EnemyKind::Elite, Facing::South, false, Difficulty::Hard),
                enemy(EnemyKind::Guard, Facing::West, true, Difficulty::Easy),
                enemy(EnemyKind::Elite, Facing::North, true, Difficulty::Hardest),
            ]
        );
        assert_eq!(level.cell(2, 1), Cell::Empty, "`E` is no wall in this map");
        assert_eq!(level.par_seconds, 90);
    }

    #[test]
    fn a_bad_mark_directive_is_refused_at_the_word_that_is_wrong() {
        let cases = [
            (
                "mark: E = elite sitting south",
                17,
                "`standing` or `patrol` here, not `sitting`",
            ),
            (
                "mark: E = elite standing",
                25,
                "a facing (`north`, `east`, `south` or `west`) here, not nothing",
            ),
            ("mark: E = elite standing south from", 36, "a difficulty"),
            (
                "mark: E = elite standing south from easy now",
                42,
                "the line's end here, not `now`",
            ),
            (
                "mark: E = boss standing south",
                11,
                "`guard` or `elite` here, not `boss`",
            ),
            (
                "mark: E = guard patrol east to hard",
                29,
                "`from` and a difficulty",
            ),
            ("mark: E elite", 7, "`mark` wants `mark: C = "),
            ("mark: EE = elite standing south", 7, "one character"),
            (
                "mark: s = guard standing south",
                7,
                "`s` cannot be a mark: it is one of the map format's own marks",
            ),
            (
                "mark: # = guard standing south",
                7,
                "`#` cannot be a mark: it starts a comment",
            ),
        ];
        for (directive, column, words) in cases {
            let text = format!("{directive}\n111\n1>1\n111\n");
            let problems = parse(&text, "bad.map", StartRule::Required).unwrap_err();
            assert_eq!(problems.len(), 1, "{directive}: {problems:?}");
            assert_eq!(
                problems[0].at,
                Some((1, column)),
                "{directive}: {problems:?}"
            );
            assert!(
                problems[0].message.contains(words),
                "{directive}: {problems:?}"
            );
        }
    }

    #[test]
    fn a_mark_may_not_be_taken_twice_nor_be_the_pushwall_nor_stand_on_the_edge() {
        let twice =
            "mark: E = elite standing south\nmark: E = guard standing north\n111\n1>1\n111\n";
        let problems = parse(twice, "twice.map", StartRule::Required).unwrap_err();
        assert_eq!(
            problems[0].to_string(),
            "twice.map:2:7: `E` is already marked, by the `mark` on line 1"
        );
        let pushwall = "pushwall: E\nmark: E = elite standing south\n111\n1>1\n111\n";
        let problems = parse(pushwall, "pushwall.map", StartRule::Required).unwrap_err();
        assert_eq!(
            problems[0].to_string(),
            "pushwall.map:2:1: `E` cannot be a mark: it is the push-walls' wall mark (the \
             `pushwall` on line 1)"
        );
        let edge = "mark: E = elite standing south\nEEE\nE>E\nEEE\n";
        let problems = parse(edge, "edge.map", StartRule::Required).unwrap_err();
        assert_eq!(problems.len(), 8, "every cell of the border: {problems:?}");
        assert!(
            problems[0]
                .to_string()
                .starts_with("edge.map:2:1: an enemy on the map's edge: `E`")
        );
    }

    #[test]
    fn a_par_is_minutes_and_seconds_in_steps_of_five_up_to_twenty_one_fifteen() {
        assert_eq!(parse_par("0:05"), Ok(5));
        assert_eq!(parse_par("21:15"), Ok(1275));
        assert_eq!(parse_par("2:30"), Ok(150));
        assert!(parse_par("21:20").unwrap_err().contains("past 21:15"));
        assert!(
            parse_par("1:32")
                .unwrap_err()
                .contains("not a multiple of 5 seconds")
        );
        assert!(parse_par("0:00").unwrap_err().contains("no par"));
        for malformed in [
            "90",
            "1:5",
            "1:60",
            ":30",
            "-1:30",
            "1:30:00",
            "a:bc",
            "99999999999999999999:00",
        ] {
            assert!(
                parse_par(malformed).unwrap_err().contains("written M:SS"),
                "{malformed}"
            );
        }
        let problems =
            parse("par: 1:32\n111\n1>1\n111\n", "par.map", StartRule::Required).unwrap_err();
        assert_eq!(
            problems[0].to_string(),
            "par.map:1:6: the par 1:32 is not a multiple of 5 seconds"
        );
    }
}
