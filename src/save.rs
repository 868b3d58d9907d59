//! Saved games: the file format, its header, its checks and the refusals a menu shows.
//!
//! A saved game is everything a [`crate::session::Session`] in play holds, and the walls of
//! its [`Map`] (push-walls change them), so that loading a game saved at tic T and playing on
//! gives exactly the frames an uninterrupted run gives from tic T. The platform keeps the
//! files (ten slots, [`file_name`]) and the menus; the core writes a file into the caller's
//! buffer ([`crate::session::Session::save_game`]) and reads one back
//! ([`crate::session::Session::load_game`]) into a session and map set up from the same
//! pack. A file from another version, a cut or damaged file, or one saved for other levels is
//! refused with a [`SaveError`] whose [`SaveError::message`] fits a menu line, and a refused
//! file changes nothing: the whole file is checked, body included, before any of it is used.
//!
//! # Layout
//! Little-endian, the body in the order the state is written (the session's part in
//! `session/save.rs`, the world's in `world/save.rs`):
//!
//! ```text
//! 0   magic        b"MRSG"
//! 4   version      u16 (VERSION)
//! 6   total_len    u32, the whole file, checksum included
//! 10  level_count  u16, the pack's levels
//! 12  fingerprint  u32, FNV-1a of the pack's LEVL section (LevelsId)
//! 16  level        u8, 1-based
//! 17  name         u8 length, then 23 bytes: printable ASCII, zeros after the length
//! 41  body         the session's part, the map, the world's part
//! end-4 checksum   u32, FNV-1a of every byte before it
//! ```
//!
//! The body keeps to what is used: the map's `width x height` cells rather than 64x64, the
//! doors, props and enemies a level has rather than the arrays' capacities, and each set of
//! cells (the automap's seen cells, the unpushed push-walls, the cells enemies hold) as bits,
//! only the rows up to its last non-empty one and only the bytes of a row up to its last
//! cell: a set of cells is a row count (u8), a byte count a row (u8), then each row's bytes
//! from the north, cell x of a row in bit `x % 8` of its byte `x / 8`. What can be worked
//! out from the rest is worked out again, not stored: the doors' and the sliding wall's
//! marks on the cells, the cells solid scenery blocks, the sound the last tic made.
//!
//! The largest file, a 64x64 level with every array full, is
//! [`MAX_SAVE_BYTES`] = 14,268 bytes; level 1 of the default pack saves in
//! about 1.2 KB (1,150 to 1,240 bytes over its demo).

use crate::hash::Fnv1a;
use crate::map::{MAX_SIDE, Map, Start};
use crate::pack::{ByteSource, Pack, PackError, TAG_LEVELS};
use crate::world::{ARSENAL_LEN, MAX_DOORS, MAX_ENEMIES, MAX_PROPS};

/// The first four bytes of a saved game.
pub const MAGIC: [u8; 4] = *b"MRSG";
/// The format this build reads and writes.
pub const VERSION: u16 = 1;
/// The most characters of a slot's name.
pub const NAME_LEN: usize = 23;
/// Bytes before the body.
pub const HEADER_LEN: usize = 17 + 1 + NAME_LEN;
/// Bytes of the checksum at the end.
pub const CHECKSUM_LEN: usize = 4;
/// The slots a game offers (files `SAVEGAM0.MRS` to `SAVEGAM9.MRS`).
pub const SLOTS: u8 = 10;

/// The most bytes one set of cells takes: its row count, its bytes a row, 64 rows of 8.
pub const CELLS_MAX_LEN: usize = 2 + MAX_SIDE * 8;
/// The most bytes of the session's own part: phase tics, lives, next life, difficulty, the
/// carried score, health and arsenal, the player and the tics, the seen cells.
pub const SESSION_MAX_LEN: usize = 4 + 1 + 4 + 1 + 4 + 1 + ARSENAL_LEN + 14 + CELLS_MAX_LEN;
/// The most bytes of the map's part: size, colours, start, then its `width x height` cells.
pub const MAP_MAX_LEN: usize = 8 + MAX_SIDE * MAX_SIDE;
/// Bytes of one door in the world's part.
pub const DOOR_LEN: usize = 10;
/// Bytes of the sliding push-wall's part, its flag included.
pub const SLIDING_LEN: usize = 13;
/// Bytes of one prop.
pub const PROP_LEN: usize = 11;
/// Bytes of one enemy.
pub const ENEMY_LEN: usize = 23;
/// Bytes of the rest of the world's part: score, health, keys, flags, exit, arsenal, dice,
/// difficulty, the last tic's events, the tally.
pub const WORLD_REST_LEN: usize = 4 + 1 + 1 + 1 + 2 + ARSENAL_LEN + 1 + 1 + 2 + 14;
/// The most bytes of the world's part: every array full, both sets of cells at their
/// largest.
pub const WORLD_MAX_LEN: usize = 1
    + MAX_DOORS * DOOR_LEN
    + CELLS_MAX_LEN
    + SLIDING_LEN
    + 2
    + MAX_PROPS * PROP_LEN
    + 1
    + MAX_ENEMIES * ENEMY_LEN
    + WORLD_REST_LEN
    + CELLS_MAX_LEN;
/// The largest saved game, in bytes: 14,268, for a 64x64 level with every door, prop and
/// enemy slot taken and every set of cells spread over the whole grid. A buffer this big
/// holds any save; level 1 of the default pack takes about 1.2 KB (1,150 to 1,240 bytes
/// over its demo).
pub const MAX_SAVE_BYTES: usize =
    HEADER_LEN + SESSION_MAX_LEN + MAP_MAX_LEN + WORLD_MAX_LEN + CHECKSUM_LEN;

/// Why a game could not be saved, or a file not loaded. [`SaveError::message`] is a line
/// for the menu.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SaveError {
    /// Saving asked for while no level is being played (the title, a demo, a screen
    /// between levels, a death).
    NotPlaying,
    /// The caller's buffer is smaller than the file (one of [`MAX_SAVE_BYTES`] always
    /// holds it).
    NoRoom,
    /// The file does not start as a saved game does.
    NotASave,
    /// Written by another version of the format.
    OtherVersion,
    /// Shorter than its header or than the length it claims.
    CutShort,
    /// A byte is wrong: the checksum does not match, or the contents make no sense.
    Damaged,
    /// Saved for another set of levels than the pack's.
    OtherLevels,
}

impl SaveError {
    /// A short line for the menu, in the HUD font's capitals.
    pub const fn message(&self) -> &'static str {
        match self {
            Self::NotPlaying => "SAVE ONLY WHILE PLAYING",
            Self::NoRoom => "NO ROOM FOR THE SAVE",
            Self::NotASave => "NOT A SAVED GAME",
            Self::OtherVersion => "SAVED BY ANOTHER VERSION",
            Self::CutShort => "FILE CUT SHORT",
            Self::Damaged => "FILE DAMAGED",
            Self::OtherLevels => "SAVED FOR OTHER LEVELS",
        }
    }
}

/// The name of slot `slot` (0..[`SLOTS`])'s file, `SAVEGAMn.MRS`; `None` past the last slot.
pub const fn file_name(slot: u8) -> Option<[u8; 12]> {
    if slot >= SLOTS {
        return None;
    }
    let mut name = *b"SAVEGAM0.MRS";
    name[7] = b'0' + slot;
    Some(name)
}

/// The name a player gave a slot: up to [`NAME_LEN`] printable ASCII characters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SlotName {
    len: u8,
    bytes: [u8; NAME_LEN],
}

impl SlotName {
    /// No name.
    pub const EMPTY: Self = Self {
        len: 0,
        bytes: [0; NAME_LEN],
    };

    /// The name `text`; `None` if it is longer than [`NAME_LEN`] or has a byte that is not
    /// printable ASCII (space to `~`).
    pub const fn new(text: &[u8]) -> Option<Self> {
        if text.len() > NAME_LEN {
            return None;
        }
        let mut name = Self::EMPTY;
        let mut index = 0;
        while index < text.len() {
            if !is_printable(text[index]) {
                return None;
            }
            name.bytes[index] = text[index];
            index += 1;
        }
        name.len = text.len() as u8;
        Some(name)
    }

    /// Its characters.
    pub fn as_bytes(&self) -> &[u8] {
        &self.bytes[..usize::from(self.len)]
    }
}

/// Whether `byte` is printable ASCII, space to `~`.
pub const fn is_printable(byte: u8) -> bool {
    matches!(byte, b' '..=b'~')
}

/// Which levels a save belongs to: the pack's level count and a fingerprint of its levels.
/// A file saved with other levels is refused ([`SaveError::OtherLevels`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LevelsId {
    /// How many levels the pack has.
    pub count: u16,
    /// FNV-1a of the pack's `LEVL` section.
    pub fingerprint: u32,
}

impl LevelsId {
    /// The levels of `pack`.
    pub fn of_pack<S: ByteSource + ?Sized>(pack: &Pack<S>) -> Result<Self, PackError> {
        let section = pack.section(TAG_LEVELS)?;
        let mut hasher = Fnv1a::new();
        let mut chunk = [0u8; 256];
        let mut offset = 0;
        while offset < section.len {
            let n = (section.len - offset).min(chunk.len() as u32) as usize;
            pack.read_section(section, offset, &mut chunk[..n])?;
            hasher.update(&chunk[..n]);
            offset += n as u32;
        }
        Ok(Self {
            count: pack.level_count(),
            fingerprint: hasher.finish(),
        })
    }
}

/// What a saved game's header says, once the whole file has been checked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SaveHeader {
    /// The level it was saved on, 1-based.
    pub level: u8,
    /// The slot's name.
    pub name: SlotName,
}

/// Checks a whole saved game against `levels`: magic, version, length, checksum, levels,
/// level and name, in that order, and gives its header (what a menu lists). The body's
/// contents are checked when it is loaded.
pub fn read_header(file: &[u8], levels: &LevelsId) -> Result<SaveHeader, SaveError> {
    if file.len() < MAGIC.len() {
        return Err(SaveError::CutShort);
    }
    if file[..4] != MAGIC {
        return Err(SaveError::NotASave);
    }
    if file.len() < 6 {
        return Err(SaveError::CutShort);
    }
    if u16::from_le_bytes([file[4], file[5]]) != VERSION {
        return Err(SaveError::OtherVersion);
    }
    if file.len() < HEADER_LEN + CHECKSUM_LEN {
        return Err(SaveError::CutShort);
    }
    let total_len = u32::from_le_bytes([file[6], file[7], file[8], file[9]]) as usize;
    if total_len > file.len() {
        return Err(SaveError::CutShort);
    }
    if total_len != file.len() {
        return Err(SaveError::Damaged);
    }
    let (contents, checksum) = file.split_at(total_len - CHECKSUM_LEN);
    let expected = u32::from_le_bytes([checksum[0], checksum[1], checksum[2], checksum[3]]);
    if crate::hash::fnv1a(contents) != expected {
        return Err(SaveError::Damaged);
    }
    let count = u16::from_le_bytes([file[10], file[11]]);
    let fingerprint = u32::from_le_bytes([file[12], file[13], file[14], file[15]]);
    if count != levels.count || fingerprint != levels.fingerprint {
        return Err(SaveError::OtherLevels);
    }
    let level = file[16];
    if level == 0 || u16::from(level) > count {
        return Err(SaveError::Damaged);
    }
    let len = usize::from(file[17]);
    let bytes = &file[18..HEADER_LEN];
    if len > NAME_LEN || bytes[len..].iter().any(|&byte| byte != 0) {
        return Err(SaveError::Damaged);
    }
    let name = SlotName::new(&bytes[..len]).ok_or(SaveError::Damaged)?;
    Ok(SaveHeader { level, name })
}

/// Writes a file into a caller's buffer, little-endian, remembering whether it ran out of
/// room (then it writes nothing more, and [`Writer::finish`] refuses).
pub(crate) struct Writer<'a> {
    out: &'a mut [u8],
    len: usize,
    no_room: bool,
}

impl<'a> Writer<'a> {
    /// A file of `levels`, saved on `level` as `name`: its header written, the body next.
    pub(crate) fn new(out: &'a mut [u8], levels: &LevelsId, level: u8, name: &SlotName) -> Self {
        let mut writer = Self {
            out,
            len: 0,
            no_room: false,
        };
        writer.bytes(&MAGIC);
        writer.u16(VERSION);
        writer.u32(0); // the length, once it is known
        writer.u16(levels.count);
        writer.u32(levels.fingerprint);
        writer.u8(level);
        writer.u8(name.len);
        writer.bytes(&name.bytes);
        writer
    }

    pub(crate) fn bytes(&mut self, bytes: &[u8]) {
        let end = self.len + bytes.len();
        if self.no_room || end > self.out.len() {
            self.no_room = true;
            return;
        }
        self.out[self.len..end].copy_from_slice(bytes);
        self.len = end;
    }

    pub(crate) fn u8(&mut self, value: u8) {
        self.bytes(&[value]);
    }

    pub(crate) fn flag(&mut self, value: bool) {
        self.u8(u8::from(value));
    }

    pub(crate) fn u16(&mut self, value: u16) {
        self.bytes(&value.to_le_bytes());
    }

    pub(crate) fn u32(&mut self, value: u32) {
        self.bytes(&value.to_le_bytes());
    }

    pub(crate) fn i32(&mut self, value: i32) {
        self.bytes(&value.to_le_bytes());
    }

    /// A set of cells, one bit a cell of each row (bit x of row y is cell (x, y)): the row
    /// count up to the last non-empty row, the bytes a row up to the last cell in any row,
    /// then each row's bytes.
    pub(crate) fn cells(&mut self, rows: &[u64; MAX_SIDE]) {
        let row_count = rows
            .iter()
            .rposition(|&row| row != 0)
            .map_or(0, |last| last + 1);
        let row_bytes = rows
            .iter()
            .map(|row| (64 - row.leading_zeros() as usize).div_ceil(8))
            .max()
            .unwrap_or(0);
        self.u8(row_count as u8);
        self.u8(row_bytes as u8);
        for row in &rows[..row_count] {
            self.bytes(&row.to_le_bytes()[..row_bytes]);
        }
    }

    /// The map's size, colours, start and cells.
    pub(crate) fn map(&mut self, map: &Map) {
        self.u8(map.width() as u8);
        self.u8(map.height() as u8);
        self.u8(map.floor);
        self.u8(map.ceiling);
        self.u8(map.start.x);
        self.u8(map.start.y);
        self.u16(map.start.angle);
        for y in 0..map.height() {
            self.bytes(map.row(y));
        }
    }

    /// Writes the length and the checksum: the file's length, or [`SaveError::NoRoom`].
    pub(crate) fn finish(mut self) -> Result<usize, SaveError> {
        let total_len = self.len + CHECKSUM_LEN;
        if self.no_room || total_len > self.out.len() {
            return Err(SaveError::NoRoom);
        }
        self.out[6..10].copy_from_slice(&(total_len as u32).to_le_bytes());
        let checksum = crate::hash::fnv1a(&self.out[..self.len]);
        self.u32(checksum);
        Ok(total_len)
    }
}

/// Reads a checked file's body; running past its end is [`SaveError::Damaged`] (the length
/// and the checksum were right, so the contents are wrong).
pub(crate) struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    /// The body of `file`, which [`read_header`] has checked.
    pub(crate) fn body(file: &'a [u8]) -> Self {
        Self {
            bytes: &file[..file.len() - CHECKSUM_LEN],
            at: HEADER_LEN,
        }
    }

    pub(crate) fn bytes(&mut self, n: usize) -> Result<&'a [u8], SaveError> {
        let end = self.at + n;
        let bytes = self.bytes.get(self.at..end).ok_or(SaveError::Damaged)?;
        self.at = end;
        Ok(bytes)
    }

    pub(crate) fn u8(&mut self) -> Result<u8, SaveError> {
        Ok(self.bytes(1)?[0])
    }

    /// A byte that must be 0 or 1.
    pub(crate) fn flag(&mut self) -> Result<bool, SaveError> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            _ => Err(SaveError::Damaged),
        }
    }

    pub(crate) fn u16(&mut self) -> Result<u16, SaveError> {
        let bytes = self.bytes(2)?;
        Ok(u16::from_le_bytes([bytes[0], bytes[1]]))
    }

    pub(crate) fn u32(&mut self) -> Result<u32, SaveError> {
        let bytes = self.bytes(4)?;
        Ok(u32::from_le_bytes([bytes[0], bytes[1], bytes[2], bytes[3]]))
    }

    pub(crate) fn i32(&mut self) -> Result<i32, SaveError> {
        Ok(self.u32()? as i32)
    }

    /// A set of cells as [`Writer::cells`] wrote it.
    pub(crate) fn cells(&mut self) -> Result<[u64; MAX_SIDE], SaveError> {
        let row_count = usize::from(self.u8()?);
        let row_bytes = usize::from(self.u8()?);
        if row_count > MAX_SIDE || row_bytes > 8 {
            return Err(SaveError::Damaged);
        }
        let mut rows = [0u64; MAX_SIDE];
        for row in &mut rows[..row_count] {
            let mut word = [0u8; 8];
            word[..row_bytes].copy_from_slice(self.bytes(row_bytes)?);
            *row = u64::from_le_bytes(word);
        }
        Ok(rows)
    }

    /// The map as [`Writer::map`] wrote it, into `map` when `apply` (else only checked).
    pub(crate) fn map(&mut self, map: &mut Map, apply: bool) -> Result<(), SaveError> {
        let (width, height) = (usize::from(self.u8()?), usize::from(self.u8()?));
        let (floor, ceiling) = (self.u8()?, self.u8()?);
        let start = Start {
            x: self.u8()?,
            y: self.u8()?,
            angle: self.u16()?,
        };
        if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
            return Err(SaveError::Damaged);
        }
        let cells = self.bytes(width * height)?;
        if apply {
            map.reset(width, height).map_err(|_| SaveError::Damaged)?;
            map.floor = floor;
            map.ceiling = ceiling;
            map.start = start;
            for (y, row) in cells.chunks_exact(width).enumerate() {
                for (x, &cell) in row.iter().enumerate() {
                    map.set(x, y, cell);
                }
            }
        }
        Ok(())
    }

    /// Whether the whole body has been read.
    pub(crate) const fn at_end(&self) -> bool {
        self.at == self.bytes.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slot_files_are_numbered_from_zero() {
        assert_eq!(file_name(0), Some(*b"SAVEGAM0.MRS"));
        assert_eq!(file_name(9), Some(*b"SAVEGAM9.MRS"));
        assert_eq!(file_name(SLOTS), None);
    }

    #[test]
    fn messages_fit_a_menu_line_in_the_font_at_twice_its_size() {
        let errors = [
            SaveError::NotPlaying,
            SaveError::NoRoom,
            SaveError::NotASave,
            SaveError::OtherVersion,
            SaveError::CutShort,
            SaveError::Damaged,
            SaveError::OtherLevels,
        ];
        for error in errors {
            let message = error.message().as_bytes();
            let width = crate::hud::text_width(message, 2);
            assert!(
                width <= crate::screen::WIDTH as u16,
                "{error:?}: {width} pixels"
            );
            assert!(message.iter().all(|&byte| !byte.is_ascii_lowercase()));
        }
    }

    #[test]
    fn names_are_short_and_printable() {
        assert_eq!(
            SlotName::new(b"CELLARS, HALF WAY").unwrap().as_bytes(),
            b"CELLARS, HALF WAY"
        );
        assert!(SlotName::new(&[b'A'; NAME_LEN]).is_some());
        assert!(SlotName::new(&[b'A'; NAME_LEN + 1]).is_none());
        assert!(SlotName::new(b"TAB\tHERE").is_none());
        assert!(SlotName::new(&[0x80]).is_none());
    }

    #[test]
    fn cell_sets_keep_only_their_used_rows_and_bytes() {
        let mut rows = [0u64; MAX_SIDE];
        rows[2] = 1 << 9;
        rows[5] = 1;
        let mut out = [0u8; CELLS_MAX_LEN];
        let levels = LevelsId {
            count: 1,
            fingerprint: 0,
        };
        let mut writer = Writer::new(&mut out, &levels, 1, &SlotName::EMPTY);
        let start = writer.len;
        writer.cells(&rows);
        // Six rows of two bytes, after the row count and the bytes a row.
        assert_eq!(writer.len - start, 2 + 6 * 2);
        let written = writer.out[start..writer.len].to_vec();
        let mut reader = Reader {
            bytes: &written,
            at: 0,
        };
        assert_eq!(reader.cells(), Ok(rows));
        assert!(reader.at_end());
    }
}
