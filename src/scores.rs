//! The high scores: the best [`SCORE_COUNT`] games with the names their players typed, kept
//! in a file of their own ([`FILE_NAME`]) and shown after a game ends ([`draw`]).
//!
//! A name is typed as a slot's name is ([`crate::typing::NameEntry`]) and is a
//! [`SlotName`]. A new score goes in below every score it does not beat, so of two equal
//! scores the older one stays higher, and the lowest falls off the table.
//!
//! # The file
//! Little-endian, 212 bytes ([`FILE_LEN`]):
//!
//! ```text
//! 0    magic     b"MRHI"
//! 4    version   u8 (VERSION)
//! 5    scores    SCORE_COUNT x { name length u8, name 23 bytes (zeros after the length),
//!                points u32, level u8 }, best first
//! 208  checksum  u32, FNV-1a of bytes 0..208
//! ```
//!
//! A file that is not one, cut, damaged (the checksum, a name, or scores out of order) or
//! of another version is refused ([`ScoresError`]); the game then keeps
//! [`Scores::DEFAULT`].

use crate::hash::fnv1a;
use crate::hud::{self, HudArt, decimal, draw_text};
use crate::save::{NAME_LEN, SlotName};
use crate::screen::{Screen, WIDTH};
use crate::view::VIEW_HEIGHT;

/// How many scores the table keeps.
pub const SCORE_COUNT: usize = 7;
/// The file's name, next to the program.
pub const FILE_NAME: &[u8; 11] = b"MAGICRAY.HI";
/// The first four bytes of the file.
pub const MAGIC: [u8; 4] = *b"MRHI";
/// The format this build reads and writes.
pub const VERSION: u8 = 1;
/// Bytes of one score in the file.
pub const SCORE_LEN: usize = 1 + NAME_LEN + 4 + 1;
/// Bytes of the whole file.
pub const FILE_LEN: usize = 5 + SCORE_COUNT * SCORE_LEN + 4;

/// One game's result.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Score {
    /// The player's name.
    pub name: SlotName,
    /// The points.
    pub points: u32,
    /// The level reached, 1-based.
    pub level: u8,
}

/// Why a high-score file was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ScoresError {
    /// It does not start as the file does.
    NotScores,
    /// Written by another version of the format.
    OtherVersion,
    /// Not [`FILE_LEN`] bytes long.
    WrongLength,
    /// The checksum does not match, a name is not a name, or the scores are out of order.
    Damaged,
}

/// The best games, best first.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scores {
    scores: [Score; SCORE_COUNT],
}

impl Default for Scores {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// A made-up score for the table a new game starts with.
const fn made_up(name: &[u8], points: u32, level: u8) -> Score {
    let Some(name) = SlotName::new(name) else {
        panic!("a made-up name is a slot name");
    };
    Score {
        name,
        points,
        level,
    }
}

impl Scores {
    /// The table before anyone has played: seven made-up players.
    pub const DEFAULT: Self = Self {
        scores: [
            made_up(b"THE CELLAR KEEPER", 10_000, 3),
            made_up(b"RAY", 8_000, 3),
            made_up(b"A GUARD ON LEAVE", 6_000, 2),
            made_up(b"THE COURTYARD CAT", 5_000, 2),
            made_up(b"DDA", 4_000, 2),
            made_up(b"FIXED POINT", 3_000, 1),
            made_up(b"A NEW RECRUIT", 2_000, 1),
        ],
    };

    /// The scores, best first.
    pub const fn scores(&self) -> &[Score; SCORE_COUNT] {
        &self.scores
    }

    /// Where a game of `points` would go in the table, or `None` if it beats none of it.
    pub fn rank(&self, points: u32) -> Option<usize> {
        self.scores.iter().position(|score| points > score.points)
    }

    /// Puts `score` in its place ([`Scores::rank`]), pushing the lowest out, and returns
    /// its place; `None`, changing nothing, if it beats no score.
    pub fn insert(&mut self, score: Score) -> Option<usize> {
        let rank = self.rank(score.points)?;
        self.scores.copy_within(rank..SCORE_COUNT - 1, rank + 1);
        self.scores[rank] = score;
        Some(rank)
    }

    /// Names the score at `rank` (the name its player is typing); past the table, nothing.
    pub fn set_name(&mut self, rank: usize, name: SlotName) {
        if let Some(score) = self.scores.get_mut(rank) {
            score.name = name;
        }
    }

    /// The file's bytes.
    pub fn to_bytes(&self) -> [u8; FILE_LEN] {
        let mut bytes = [0u8; FILE_LEN];
        bytes[..4].copy_from_slice(&MAGIC);
        bytes[4] = VERSION;
        for (score, record) in self
            .scores
            .iter()
            .zip(bytes[5..FILE_LEN - 4].chunks_exact_mut(SCORE_LEN))
        {
            let name = score.name.as_bytes();
            record[0] = name.len() as u8;
            record[1..1 + name.len()].copy_from_slice(name);
            record[1 + NAME_LEN..SCORE_LEN - 1].copy_from_slice(&score.points.to_le_bytes());
            record[SCORE_LEN - 1] = score.level;
        }
        let checksum = fnv1a(&bytes[..FILE_LEN - 4]);
        bytes[FILE_LEN - 4..].copy_from_slice(&checksum.to_le_bytes());
        bytes
    }

    /// The scores in a file's bytes, checked whole: magic, version, length, checksum, then
    /// every name and the order.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, ScoresError> {
        if bytes.len() < MAGIC.len() || bytes[..4] != MAGIC {
            return Err(ScoresError::NotScores);
        }
        if bytes.get(4).is_some_and(|&version| version != VERSION) {
            return Err(ScoresError::OtherVersion);
        }
        if bytes.len() != FILE_LEN {
            return Err(ScoresError::WrongLength);
        }
        let (contents, checksum) = bytes.split_at(FILE_LEN - 4);
        if fnv1a(contents).to_le_bytes() != checksum {
            return Err(ScoresError::Damaged);
        }
        let mut scores = Self::DEFAULT;
        for (score, record) in scores
            .scores
            .iter_mut()
            .zip(contents[5..].chunks_exact(SCORE_LEN))
        {
            let len = usize::from(record[0]);
            let name = record[1..1 + NAME_LEN].split_at_checked(len);
            let (name, rest) = name.ok_or(ScoresError::Damaged)?;
            if rest.iter().any(|&byte| byte != 0) {
                return Err(ScoresError::Damaged);
            }
            let points = &record[1 + NAME_LEN..SCORE_LEN - 1];
            *score = Score {
                name: SlotName::new(name).ok_or(ScoresError::Damaged)?,
                points: u32::from_le_bytes([points[0], points[1], points[2], points[3]]),
                level: record[SCORE_LEN - 1],
            };
        }
        if scores
            .scores
            .windows(2)
            .any(|pair| pair[0].points < pair[1].points)
        {
            return Err(ScoresError::Damaged);
        }
        Ok(scores)
    }
}

/// The row of the first score on the screen.
pub const FIRST_ROW_Y: u16 = 44;
/// Rows from one score to the next.
pub const ROW_HEIGHT: u16 = 14;
/// The column where the names start.
const NAME_X: i32 = 24;
/// The column where the levels end (they are right-aligned).
const LEVEL_RIGHT: i32 = 238;
/// The column where the points end.
const POINTS_RIGHT: i32 = 296;
/// The character drawn after a name being typed: the font's solid block.
pub const CURSOR: u8 = 127;

/// Draws the high-score screen over the view's rows: the heading, then each score's name,
/// level and points; the score at `typing` (a new one, its name being typed) in the message
/// colour with a cursor after its name.
pub fn draw<S: Screen + ?Sized>(
    screen: &mut S,
    art: &HudArt,
    scores: &Scores,
    typing: Option<usize>,
) {
    let colours = &art.colours;
    hud::fill_rect(screen, 0, 0, WIDTH as u16, VIEW_HEIGHT, colours.panel);
    hud::draw_centred_text(screen, art, 8, b"HIGH SCORES", 2, colours.text);
    let heading_y = i32::from(FIRST_ROW_Y) - 14;
    draw_text(screen, art, NAME_X, heading_y, b"NAME", colours.label, 1);
    right_aligned(screen, art, LEVEL_RIGHT, heading_y, b"LEVEL", colours.label);
    right_aligned(
        screen,
        art,
        POINTS_RIGHT,
        heading_y,
        b"SCORE",
        colours.label,
    );
    for (rank, score) in scores.scores.iter().enumerate() {
        let y = i32::from(FIRST_ROW_Y + rank as u16 * ROW_HEIGHT);
        let colour = if typing == Some(rank) {
            colours.message
        } else {
            colours.text
        };
        let end = draw_text(screen, art, NAME_X, y, score.name.as_bytes(), colour, 1);
        if typing == Some(rank) {
            draw_text(screen, art, end, y, &[CURSOR], colour, 1);
        }
        let mut digits = [0u8; 10];
        let level = decimal(u32::from(score.level), 1, &mut digits);
        right_aligned(screen, art, LEVEL_RIGHT, y, level, colour);
        let points = decimal(score.points, 1, &mut digits);
        right_aligned(screen, art, POINTS_RIGHT, y, points, colour);
    }
}

/// Draws `text` at row `y` so that it ends at column `right`.
fn right_aligned<S: Screen + ?Sized>(
    screen: &mut S,
    art: &HudArt,
    right: i32,
    y: i32,
    text: &[u8],
    colour: u8,
) {
    let x = right - i32::from(hud::text_width(text, 1));
    draw_text(screen, art, x, y, text, colour, 1);
}
