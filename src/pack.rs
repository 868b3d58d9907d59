//! The pack: the game's data (palette, shade table, textures, levels) in one checked blob.
//!
//! The tools write it; this module is the only reader, used by the DOS program (over far
//! memory) and by the tools' round-trip tests (over a byte slice), so the two cannot
//! disagree. The layout, little-endian throughout:
//!
//! ```text
//! 0   magic        b"MRAY"
//! 4   version      u16 (VERSION)
//! 6   sections     u16, at most MAX_SECTIONS
//! 8   total_len    u32: bytes in the whole pack, header included
//! 12  checksum     u32: FNV-1a of bytes 16..total_len
//! 16  table        sections x { tag [u8; 4], offset u32, len u32 }
//! ..  section data, each starting on a 16-byte boundary
//! ```
//!
//! # Sections
//!
//! Offsets below are from the start of the section; reserved bytes are written as zero and
//! must read as zero. Every decoder checks counts, sizes and coordinates and answers
//! [`PackError::BadSection`] for anything out of place: a corrupted pack never crashes the
//! game and never makes it read outside a section.
//!
//! `PAL ` ([`TAG_PALETTE`]): 256 colours x `[r, g, b]`, 8 bits a channel (768 bytes).
//!
//! `SHAD` ([`TAG_SHADE`]): 256 bytes, for each palette index a darker one (about 70%) of the
//! same hue; east and west wall faces are drawn through it. The packer applies it to the
//! wall textures ahead of time (the shaded bank of `WALL`), so the game need not.
//!
//! `WALL` ([`TAG_WALLS`]): the wall textures, each as lit and then shaded (for east and west
//! faces), so that drawing a shaded column is one copy and no texel lookups, and so that
//! every column's place follows from its [`WallColumnId`] by one multiplication.
//!
//! ```text
//! 0   count        u16, 1..=MAX_WALL_TEXTURES_TOTAL
//! 2   door         u16 texture index, or NO_TEXTURE
//! 4   jamb         u16 (the side walls of a door's cell), or NO_TEXTURE
//! 6   locked       u16 (a locked door), or NO_TEXTURE
//! 8   exit         u16 (the exit switch), or NO_TEXTURE
//! 10  reserved     6 bytes
//! 16  textures     count x 8192 bytes: texture i lit at (2i) x 4096 bytes after the
//!                  header, 64x64 column-major (texel (col, row) at col*64+row), then the same
//!                  texture shaded at (2i + 1) x 4096, every texel replaced by its `SHAD`
//!                  entry; so column c, lit (s = 0) or shaded (s = 1), lies at
//!                  ((2i + s) x 64 + c) x 64 bytes after the header
//! ```
//!
//! A map cell `n` (1..=count) is a wall drawn with texture `n - 1`; the packer stores the
//! level textures first and the door, jamb, locked and exit textures after them, so an exit
//! switch is simply a cell whose value is `exit + 1`.
//!
//! `SPRT` ([`TAG_SPRITES`]): the sprites, 64x64 pictures with palette index 255 meaning
//! transparent, each stored as its columns' posts alone: the runs of opaque texels
//! ([`OpaqueRuns`]) with their texels, so that the transparent texels, most of a sprite, take
//! no room, and a column is drawn from its posts without looking at the rest.
//!
//! ```text
//! 0   count        u16, 0..=MAX_SPRITES
//! 2   kinds        u16, must be SpriteKind::COUNT
//! 4   table        kinds x { first u16, frames u16 }, in SpriteKind order
//! 72  records      count x u16: sprite i's record starts 16 x this many bytes after the
//!                  section's start (SPRITE_TABLE_AT, 4 + 4 x kinds: 72 for 17 kinds)
//! ..  zero padding up to the next multiple of 16 (sprite_header_len)
//! ..  the records, in sprite order: the first right after the header, each ending where
//!     the next starts, the last at the section's end
//! ```
//!
//! A sprite's record (offsets from its start, a 16-byte boundary):
//!
//! ```text
//! 0   columns      64 x u16: where each column's posts start; column 0's at 128, and
//!                  each other's where the previous column's end
//! 128 posts        column after column, each a list of posts then END_OF_POSTS (255):
//!                  a post is { first u8, end u8, texels (end - first) bytes }, the rows
//!                  first..end of the column, top first; first < end <= 64, no texel 255,
//!                  and each post starts at least one row past the previous one's end (the
//!                  runs are as long as they go, so a column has at most 32)
//! ..  zero padding up to the next multiple of 16 (at most 15 bytes)
//! ```
//!
//! The layout is for the DOS reader, which reads through a far pointer: a record starts on
//! a paragraph, so the record table's word is a segment to add, and the whole record (at
//! most MAX_SPRITE_RECORD_LEN bytes) lies in that one segment; a column is two word reads
//! away (the record's place, the column's), and its posts come in the order they are
//! drawn, each run's place ahead of its texels, so that they are copied by string
//! instructions in one pass with nothing to scan. [`Pack::check_sprites`] checks every
//! record once; [`PackTextures::new`] calls it, so a reader afterwards trusts the tables.
//!
//! A kind's frames are the sprites `first..first + frames`, in the order the packer lists
//! them. The guard's (and the elite's) begin rotation-major, 8 rotations of 5 frames: rotation
//! `r`, frame `f` is sprite `first + r * 5 + f`; `SpriteKind::frames` and the frame constants
//! of `things` give every kind's layout. A kind with no art has `frames` 0.
//!
//! `LEVL` ([`TAG_LEVELS`]): the levels, in playing order.
//!
//! ```text
//! 0   count        u16, 1..=MAX_LEVELS
//! 2   reserved     u16
//! 4   offsets      count x u32: where each level record starts, from the section start;
//!                  increasing, and each record ends where the next starts (the last at the
//!                  section's end)
//! ```
//!
//! A level record (also used by `BNCH`):
//!
//! ```text
//! 0   name_len     u8, 0..=31
//! 1   name         31 bytes of printable ASCII, zero padded
//! 32  width        u8, 1..=64
//! 33  height       u8, 1..=64
//! 34  floor        u8 palette index
//! 35  ceiling      u8 palette index
//! 36  start_x      u8 (inside the map when the level has a start)
//! 37  start_y      u8
//! 38  start_angle  u16 in fine steps, 0..4096 (0 east, 1024 south, ...)
//! 40  flags        u8: bit 0 set = the level has a start; other bits zero
//! 41  par          u8: the par time in units of 5 seconds, 0 = no par (at most 21:15)
//! 42  things       u16, at most 64 * 64
//! 44  cells        width x height bytes, row by row, north first: 0 empty, n = wall texture
//!                  n - 1 (n at most WALL's count)
//! ..  things       things x 8 bytes (see [`crate::things::Thing::encode`]); the record ends here
//! ```
//!
//! A door's cell is empty in the grid (0): the door itself is the thing record. A push-wall's
//! cell holds the wall it looks like.
//!
//! A level's things must fit the game's world, whose arrays have fixed sizes (see
//! [`crate::world`]), Wolfenstein 3D's own: at most 64 doors
//! ([`MAX_DOORS`](crate::world::MAX_DOORS)), 400 objects and pickups, keys included
//! ([`MAX_PROPS`](crate::world::MAX_PROPS)), and 150 enemies
//! ([`MAX_ENEMIES`](crate::world::MAX_ENEMIES)); [`Capacity::limit`] gives each. Push-walls
//! have no limit: every cell a level marks is one. The tools refuse a map past a limit; the
//! world's loader answers [`PackError::TooMany`] for such a level rather than leave things
//! out.
//!
//! A thing record, 8 bytes: `category, x, y, a, b, c, d, 0`, with `x, y` inside the map
//! and `d` zero but for enemies:
//!
//! ```text
//! category 0  door      a = orientation (0 slab runs west-east, 1 north-south),
//!                       b = lock (0 none, 1 gold key, 2 silver key), c = 0
//! category 1  push-wall a = b = c = 0
//! category 2  object    a = ObjectKind (0 pillar, 1 lamp, 2 plant, 3 barrel, 4 table)
//! category 3  pickup    a = PickupKind (0 treasure, 1 chest, 2 health, 3 gold key,
//!                       4 silver key, 5 clip, 6 machine gun, 7 chain gun, 8 food)
//! category 4  enemy     a = EnemyKind (0 guard, 1 elite), b = facing (0 east, 1 south,
//!                       2 west, 3 north), c = 1 if it patrols, else 0, d = the easiest
//!                       Difficulty it appears at (0 easy .. 3 hardest)
//! ```
//!
//! `HUD ` ([`TAG_HUD`]): the status bar's font, icons and colours (4368 bytes, copied whole
//! into a [`crate::hud::HudArt`] by [`Pack::load_hud`], which `src/hud.rs` defines: the pack
//! finds a section, the module that owns its meaning reads it).
//!
//! ```text
//! 0     font       96 glyphs (ASCII 32..=127) x 8 rows, top first; bit 7 is the leftmost
//!                  pixel and bits 2..0 are zero (glyphs are 5 pixels wide)
//! 768   icons      4 icons (health, gold key, silver key, treasure) x 16 x 16 palette
//!                  indices, row by row; 255 is transparent
//! 1792  colours    16 bytes: the HudColours roles in order, then zeros
//! ```
//!
//! `BNCH` ([`TAG_BENCH`]): the benchmark scene.
//!
//! ```text
//! 0   cameras      u16, 1..=MAX_BENCH_CAMERAS
//! 2   reserved     14 bytes
//! 16  cameras      cameras x { x i32, y i32 (16.16 tiles), angle u16 (fine steps), 0 u16 }
//! ..  the bench map, as one level record (no start needed), to the section's end
//! ```
//!
//! `DEMO` ([`TAG_DEMO`], optional): the title screen's attract demo, a whole demo file in
//! the format of [`crate::demo`] (header, then one controls byte a tic), to the section's
//! end; its level must be one of the pack's. [`Pack::demo`] opens it (in `src/demo.rs`).
//!
//! `SCNH` ([`TAG_SCENE_HASHES`], optional): for each test scene of [`crate::scenes`], in
//! order, the `u32` FNV-1a hash of its frame as the host core renders it from this pack, so
//! that the DOS self-test can compare its own pixels with no host at hand.
//! [`Pack::scene_hash`] reads it (in `src/scenes.rs`).
//!
//! `MUSC` ([`TAG_MUSIC`], optional: without it the game plays no music): the AdLib songs,
//! the title screen's first, then one for each level in playing order.
//!
//! ```text
//! 0   count        u16, 1..=MAX_SONGS
//! 2   reserved     u16
//! 4   offsets      count x u32: where each song starts, from the section start; increasing,
//!                  and each song ends where the next starts (the last at the section's end)
//! ..  the songs, each in the format of [`crate::music`] (header, then its events)
//! ```
//!
//! [`Pack::song_bytes`] finds one; [`Pack::song`] (in `src/music.rs`) opens and checks it.
//! The section came after version 4 without a new version, as `DEMO` and `SCNH` did: no
//! other section changed, and a pack without it still reads, as a pack without music.
//!
//! `DIGI` ([`TAG_DIGITISED`], optional: without it the Sound Blaster plays no effects and
//! the AdLib or the speaker does): the Sound Blaster's digitised effects, one for each
//! effect, 8-bit unsigned mono PCM; the layout is [`crate::digitised`]'s module doc.
//! [`Pack::digitised`] checks the table. It came with version 5.

use crate::hash::Fnv1a;
use crate::map::{MAX_SIDE, Map, Start};
use crate::texture::{
    MAX_OPAQUE_RUNS, NoPlace, OpaqueRuns, TEXTURE_SIDE, TRANSPARENT, TexelColumn, TextureSource,
    WallColumnId,
};
use crate::things::{SpriteKind, THING_LEN, Thing, ThingKind};

/// The first four bytes of every pack.
pub const MAGIC: [u8; 4] = *b"MRAY";
/// The pack format version this build reads (5: the digitised effects' `DIGI` section).
pub const VERSION: u16 = 5;
/// Bytes before the section table.
pub const HEADER_LEN: u32 = 16;
/// Bytes of one section table entry.
pub const ENTRY_LEN: u32 = 12;
/// The most sections a pack may have.
pub const MAX_SECTIONS: usize = 16;

/// Bytes that can be read at an offset: a slice on the host, far memory in DOS.
pub trait ByteSource {
    /// How many bytes there are.
    fn len(&self) -> u32;

    /// Whether there are no bytes.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Copies `out.len()` bytes from `offset`. Callers stay inside `len`; an implementation
    /// that is asked for bytes past the end fills them with zeros rather than wrapping.
    fn read(&self, offset: u32, out: &mut [u8]);
}

impl ByteSource for [u8] {
    fn len(&self) -> u32 {
        u32::try_from(<[u8]>::len(self)).unwrap_or(u32::MAX)
    }

    fn read(&self, offset: u32, out: &mut [u8]) {
        let start = (offset as usize).min(<[u8]>::len(self));
        let available = &self[start..];
        let n = available.len().min(out.len());
        out[..n].copy_from_slice(&available[..n]);
        out[n..].fill(0);
    }
}

/// A borrowed source reads as what it borrows, so a host test can open `Pack<&[u8]>`.
impl<T: ByteSource + ?Sized> ByteSource for &T {
    fn len(&self) -> u32 {
        (**self).len()
    }

    fn read(&self, offset: u32, out: &mut [u8]) {
        (**self).read(offset, out);
    }
}

/// Why a pack was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PackError {
    /// Shorter than its header or than the length it claims.
    Truncated,
    /// The first four bytes are not [`MAGIC`].
    BadMagic,
    /// Written by a different version of the format.
    BadVersion(u16),
    /// The checksum over the data does not match the header.
    BadChecksum {
        /// What the header says.
        expected: u32,
        /// What the data hashes to.
        found: u32,
    },
    /// The section table is malformed: too many sections, or one outside the pack.
    BadSectionTable,
    /// A section the game needs is missing.
    MissingSection([u8; 4]),
    /// A section's contents are malformed.
    BadSection([u8; 4]),
    /// The level asked for (counted from 1) is not one of the pack's.
    NoSuchLevel(u8),
    /// A level holds more things of one capacity than the game's world has room for.
    TooMany(Capacity),
}

/// One of the world's fixed capacities, which every level's things must fit: each thing
/// but a push-wall takes room in one of them ([`Capacity::of`]). Their sizes are the
/// constants of [`crate::world`], where the arrays are ([`Capacity::limit`] is defined
/// there).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Capacity {
    /// Doors, locked or not.
    Doors,
    /// Objects and pickups, keys included.
    Props,
    /// Enemies.
    Enemies,
}

impl Capacity {
    /// Every capacity.
    pub const ALL: [Self; 3] = [Self::Doors, Self::Props, Self::Enemies];

    /// The capacity a thing of kind `kind` takes room in; `None` for a push-wall, which is
    /// a mark on its cell (a level may mark as many as it has cells).
    pub const fn of(kind: &ThingKind) -> Option<Self> {
        match kind {
            ThingKind::Door { .. } => Some(Self::Doors),
            ThingKind::PushWall => None,
            ThingKind::Object(_) | ThingKind::Pickup(_) => Some(Self::Props),
            ThingKind::Enemy { .. } => Some(Self::Enemies),
        }
    }

    /// What it holds, in the plural, for messages.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Doors => "doors",
            Self::Props => "objects and pickups",
            Self::Enemies => "enemies",
        }
    }
}

impl PackError {
    /// A one-line explanation for a player or a level designer. Out of line: the DOS
    /// program names pack errors in several places, and one copy of the table is smaller.
    #[inline(never)]
    pub const fn message(&self) -> &'static str {
        match self {
            Self::Truncated => "the pack is truncated",
            Self::BadMagic => "the data is not a Magic Rays pack (bad magic)",
            Self::BadVersion(_) => "the pack was made for another version of the game",
            Self::BadChecksum { .. } => "the pack is corrupt (checksum mismatch)",
            Self::BadSectionTable => "the pack's section table is corrupt",
            Self::MissingSection(_) => "the pack lacks a section the game needs",
            Self::BadSection(_) => "a section of the pack is malformed",
            Self::NoSuchLevel(_) => "there is no such level in the pack",
            // The numbers are `Capacity::limit`'s (tests/core_world.rs checks them).
            Self::TooMany(Capacity::Doors) => "a level has more than 64 doors, the game's limit",
            Self::TooMany(Capacity::Props) => {
                "a level has more than 400 objects and pickups, the game's limit"
            }
            Self::TooMany(Capacity::Enemies) => {
                "a level has more than 150 enemies, the game's limit"
            }
        }
    }
}

/// One entry of the section table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Section {
    /// Four-byte name, such as `b"WALL"`.
    pub tag: [u8; 4],
    /// Offset of its data from the start of the pack.
    pub offset: u32,
    /// Length of its data in bytes.
    pub len: u32,
}

/// A pack whose header, section table and checksum have been checked.
pub struct Pack<S: ByteSource + ?Sized> {
    sections: [Section; MAX_SECTIONS],
    section_count: usize,
    total_len: u32,
    checksum: u32,
    source: S,
}

/// Reads a little-endian `u32` at `offset` of `bytes`.
pub fn read_u32(bytes: &[u8], offset: usize) -> u32 {
    u32::from_le_bytes([
        bytes[offset],
        bytes[offset + 1],
        bytes[offset + 2],
        bytes[offset + 3],
    ])
}

/// Reads a little-endian `u16` at `offset` of `bytes`.
pub fn read_u16(bytes: &[u8], offset: usize) -> u16 {
    u16::from_le_bytes([bytes[offset], bytes[offset + 1]])
}

/// The checksum of a pack's data: FNV-1a of bytes `HEADER_LEN..total_len`, read in chunks.
pub fn checksum_of<S: ByteSource + ?Sized>(source: &S, total_len: u32) -> u32 {
    let mut hasher = Fnv1a::new();
    let mut chunk = [0u8; 256];
    let mut offset = HEADER_LEN;
    while offset < total_len {
        let n = (total_len - offset).min(chunk.len() as u32);
        source.read(offset, &mut chunk[..n as usize]);
        hasher.update(&chunk[..n as usize]);
        offset += n;
    }
    hasher.finish()
}

impl<S: ByteSource> Pack<S> {
    /// Checks magic, version, length, section table and checksum, in that order.
    pub fn open(source: S) -> Result<Self, PackError> {
        let mut header = [0u8; HEADER_LEN as usize];
        if source.len() < HEADER_LEN {
            return Err(PackError::Truncated);
        }
        source.read(0, &mut header);
        if header[0..4] != MAGIC {
            return Err(PackError::BadMagic);
        }
        let version = read_u16(&header, 4);
        if version != VERSION {
            return Err(PackError::BadVersion(version));
        }
        let section_count = usize::from(read_u16(&header, 6));
        let total_len = read_u32(&header, 8);
        let expected = read_u32(&header, 12);
        if total_len < HEADER_LEN || source.len() < total_len {
            return Err(PackError::Truncated);
        }
        if section_count > MAX_SECTIONS || HEADER_LEN + section_count as u32 * ENTRY_LEN > total_len
        {
            return Err(PackError::BadSectionTable);
        }
        let found = checksum_of(&source, total_len);
        if found != expected {
            return Err(PackError::BadChecksum { expected, found });
        }
        let mut sections = [Section::default(); MAX_SECTIONS];
        for (i, section) in sections.iter_mut().take(section_count).enumerate() {
            let mut entry = [0u8; ENTRY_LEN as usize];
            source.read(HEADER_LEN + i as u32 * ENTRY_LEN, &mut entry);
            let tag = [entry[0], entry[1], entry[2], entry[3]];
            let offset = read_u32(&entry, 4);
            let len = read_u32(&entry, 8);
            if offset.checked_add(len).is_none_or(|end| end > total_len) {
                return Err(PackError::BadSectionTable);
            }
            *section = Section { tag, offset, len };
        }
        Ok(Self {
            sections,
            section_count,
            total_len,
            checksum: expected,
            source,
        })
    }
}

impl<S: ByteSource + ?Sized> Pack<S> {
    /// Bytes in the whole pack.
    pub const fn total_len(&self) -> u32 {
        self.total_len
    }

    /// The checksum from the header, which `open` has verified.
    pub const fn checksum(&self) -> u32 {
        self.checksum
    }

    /// The section table.
    pub fn sections(&self) -> &[Section] {
        &self.sections[..self.section_count]
    }

    /// The section named `tag`.
    pub fn section(&self, tag: [u8; 4]) -> Result<Section, PackError> {
        self.sections()
            .iter()
            .copied()
            .find(|section| section.tag == tag)
            .ok_or(PackError::MissingSection(tag))
    }

    /// Copies bytes of a section, from `offset` within it; refuses reads past its end.
    pub fn read_section(
        &self,
        section: Section,
        offset: u32,
        out: &mut [u8],
    ) -> Result<(), PackError> {
        let end = offset.checked_add(out.len() as u32);
        if end.is_none_or(|end| end > section.len) {
            return Err(PackError::BadSection(section.tag));
        }
        self.source.read(section.offset + offset, out);
        Ok(())
    }

    /// The bytes underneath.
    pub fn source(&self) -> &S {
        &self.source
    }

    /// The bytes of `section` on their own, offset 0 being its first byte.
    pub fn section_bytes(&self, section: Section) -> SectionBytes<'_, S> {
        SectionBytes {
            source: &self.source,
            section,
        }
    }
}

/// One section of a pack as a [`ByteSource`] of its own: reads past its end give zeros,
/// never the next section's bytes.
pub struct SectionBytes<'a, S: ByteSource + ?Sized> {
    source: &'a S,
    section: Section,
}

impl<S: ByteSource + ?Sized> SectionBytes<'_, S> {
    /// Where the bytes lie in the pack.
    pub const fn section(&self) -> Section {
        self.section
    }
}

impl<S: ByteSource + ?Sized> ByteSource for SectionBytes<'_, S> {
    fn len(&self) -> u32 {
        self.section.len
    }

    fn read(&self, offset: u32, out: &mut [u8]) {
        let available = self
            .section
            .len
            .saturating_sub(offset)
            .min(out.len() as u32) as usize;
        let (inside, past) = out.split_at_mut(available);
        self.source
            .read(self.section.offset.saturating_add(offset), inside);
        past.fill(0);
    }
}

/// Tag of the palette section.
pub const TAG_PALETTE: [u8; 4] = *b"PAL ";
/// Tag of the shade table section.
pub const TAG_SHADE: [u8; 4] = *b"SHAD";
/// Tag of the wall texture section.
pub const TAG_WALLS: [u8; 4] = *b"WALL";
/// Tag of the sprite section.
pub const TAG_SPRITES: [u8; 4] = *b"SPRT";
/// Tag of the level section.
pub const TAG_LEVELS: [u8; 4] = *b"LEVL";
/// Tag of the benchmark scene section.
pub const TAG_BENCH: [u8; 4] = *b"BNCH";
/// Tag of the HUD art section (font, icons, colours).
pub const TAG_HUD: [u8; 4] = *b"HUD ";
/// Tag of the attract demo section.
pub const TAG_DEMO: [u8; 4] = *b"DEMO";
/// The test scenes' hashes.
pub const TAG_SCENE_HASHES: [u8; 4] = *b"SCNH";
/// Tag of the music section (the AdLib songs).
pub const TAG_MUSIC: [u8; 4] = *b"MUSC";
/// Tag of the digitised effects' section (the Sound Blaster's sounds).
pub const TAG_DIGITISED: [u8; 4] = *b"DIGI";

/// Bytes of the palette section.
pub const PALETTE_LEN: u32 = 768;
/// Bytes of the shade table section.
pub const SHADE_LEN: u32 = 256;
/// Bytes of one 64x64 texture or sprite.
pub const TEXTURE_BYTES: u32 = (TEXTURE_SIDE * TEXTURE_SIDE) as u32;
/// Bytes before the first texture of the `WALL` section.
pub const WALL_HEADER_LEN: u32 = 16;

/// Bytes of a `WALL` section of `count` textures: the header, then each texture lit and
/// shaded.
pub const fn wall_section_len(count: u16) -> u32 {
    WALL_HEADER_LEN + 2 * count as u32 * TEXTURE_BYTES
}
/// The most textures the `WALL` section may hold: a map cell is a byte, 0 meaning empty.
pub const MAX_WALL_TEXTURES_TOTAL: u16 = 255;
/// The value of a `WALL` header slot that names no texture.
pub const NO_TEXTURE: u16 = 0xFFFF;
/// The most sprites the `SPRT` section may hold. The layout itself would allow about 5,400
/// (the smallest record, a sprite with no opaque texel, is 192 bytes, and a record's place is
/// a `u16` of paragraphs); 4,096 of the smallest already take 768 KiB, more than DOS's
/// conventional memory, and keep the record table, which the DOS reader reads in the
/// section's first segment, at most 8 KiB.
pub const MAX_SPRITES: u16 = 4096;
/// Where the `SPRT` section's record table starts: after the count, the kinds and the kinds'
/// table.
pub const SPRITE_TABLE_AT: u32 = 4 + 4 * SpriteKind::COUNT as u32;
/// Bytes of a sprite record's column table: 64 words.
pub const SPRITE_COLUMN_TABLE_LEN: u32 = 2 * TEXTURE_SIDE as u32;
/// The byte that ends a column's posts (never a row, which is below 64).
pub const END_OF_POSTS: u8 = 255;
/// The most bytes one column's posts take: `k` posts have `2k` bytes of rows and at most
/// `64 - (k - 1)` texels (a transparent row between each two), and the end mark makes
/// `k + 66` bytes, the most at 32 posts.
pub const MAX_POSTS_LEN: usize = MAX_OPAQUE_RUNS + TEXTURE_SIDE + 2;
/// The longest sprite record: its column table and 64 columns of the longest posts, rounded
/// up to a paragraph.
pub const MAX_SPRITE_RECORD_LEN: u32 =
    (SPRITE_COLUMN_TABLE_LEN + (TEXTURE_SIDE * MAX_POSTS_LEN) as u32).next_multiple_of(16);
/// The most levels the `LEVL` section may hold.
pub const MAX_LEVELS: u16 = 64;
/// Bytes before a level record's cells.
pub const LEVEL_HEADER_LEN: u32 = 44;
/// The longest level name, in bytes.
pub const MAX_NAME_LEN: usize = 31;
/// The seconds in one unit of a level record's par byte.
pub const PAR_UNIT_SECONDS: u16 = 5;
/// The longest par a level record holds: 255 units, 21:15.
pub const MAX_PAR_SECONDS: u16 = u8::MAX as u16 * PAR_UNIT_SECONDS;
/// The most things a level may hold: one a cell.
pub const MAX_THINGS: u16 = (MAX_SIDE * MAX_SIDE) as u16;
/// Bytes before the cameras of the `BNCH` section.
pub const BENCH_HEADER_LEN: u32 = 16;
/// Bytes of one bench camera.
pub const BENCH_CAMERA_LEN: u32 = 12;
/// The most cameras the bench path may have.
pub const MAX_BENCH_CAMERAS: u16 = 1024;
/// Fine angle steps in a full turn.
pub const FINE_TURN: u16 = 4096;
/// The most songs the `MUSC` section may hold: the title's and one for each level.
pub const MAX_SONGS: u16 = 1 + MAX_LEVELS;
/// Bytes before the `MUSC` section's song table.
pub const MUSIC_HEADER_LEN: u32 = 4;

/// The `WALL` section's header: how many textures, and which are the special ones.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WallInfo {
    /// Textures in the section; map cells may be 1..=count.
    pub count: u16,
    /// The door's texture.
    pub door: Option<u16>,
    /// The texture of a door cell's side walls.
    pub jamb: Option<u16>,
    /// The locked door's texture.
    pub locked: Option<u16>,
    /// The exit switch's texture (a cell of value `exit + 1` is the exit).
    pub exit: Option<u16>,
}

/// What [`Pack::load_level`] says about a level besides its grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LevelInfo {
    name: [u8; MAX_NAME_LEN],
    name_len: u8,
    /// Whether the record has a start (every playable level has; the bench need not).
    pub has_start: bool,
    /// How many things [`Pack::thing`] can read.
    pub thing_count: u16,
    /// The level's par time in seconds, a multiple of 5 up to 1275 (21:15); 0 when it has
    /// none. The end-of-level tally compares the time taken with it.
    pub par_seconds: u16,
}

impl LevelInfo {
    /// The level's name: printable ASCII.
    pub fn name(&self) -> &str {
        core::str::from_utf8(&self.name[..usize::from(self.name_len)]).unwrap_or("")
    }
}

/// Where a level record lies and what its header says.
#[derive(Clone, Copy)]
struct LevelRecord {
    section: Section,
    offset: u32,
    width: u8,
    height: u8,
    header: [u8; LEVEL_HEADER_LEN as usize],
}

impl LevelRecord {
    fn thing_count(&self) -> u16 {
        read_u16(&self.header, 42)
    }

    fn things_offset(&self) -> u32 {
        self.offset + LEVEL_HEADER_LEN + u32::from(self.width) * u32::from(self.height)
    }
}

fn optional_texture(value: u16, count: u16) -> Result<Option<u16>, ()> {
    match value {
        NO_TEXTURE => Ok(None),
        index if index < count => Ok(Some(index)),
        _ => Err(()),
    }
}

impl<S: ByteSource + ?Sized> Pack<S> {
    /// A section that must be exactly `len` bytes long.
    pub fn fixed_section(&self, tag: [u8; 4], len: u32) -> Result<Section, PackError> {
        let section = self.section(tag)?;
        if section.len != len {
            return Err(PackError::BadSection(tag));
        }
        Ok(section)
    }

    /// Copies the palette (`PAL `): 256 x RGB, 8 bits a channel.
    pub fn palette(&self, out: &mut [u8; 768]) -> Result<(), PackError> {
        let section = self.fixed_section(TAG_PALETTE, PALETTE_LEN)?;
        self.read_section(section, 0, out)
    }

    /// Copies the shade table (`SHAD`).
    pub fn shade_table(&self, out: &mut [u8; 256]) -> Result<(), PackError> {
        let section = self.fixed_section(TAG_SHADE, SHADE_LEN)?;
        self.read_section(section, 0, out)
    }

    /// Reads and checks the `WALL` header against the section's length.
    pub fn wall_info(&self) -> Result<WallInfo, PackError> {
        let section = self.section(TAG_WALLS)?;
        let bad = PackError::BadSection(TAG_WALLS);
        let mut header = [0u8; WALL_HEADER_LEN as usize];
        self.read_section(section, 0, &mut header)?;
        let count = read_u16(&header, 0);
        if count == 0
            || count > MAX_WALL_TEXTURES_TOTAL
            || header[10..].iter().any(|&byte| byte != 0)
            || section.len != wall_section_len(count)
        {
            return Err(bad);
        }
        let slot = |at: usize| optional_texture(read_u16(&header, at), count).map_err(|()| bad);
        Ok(WallInfo {
            count,
            door: slot(2)?,
            jamb: slot(4)?,
            locked: slot(6)?,
            exit: slot(8)?,
        })
    }

    /// The `SPRT` header checked: the kinds, and a record table that fits the section.
    fn sprite_layout(&self) -> Result<SpriteLayout, PackError> {
        let section = self.section(TAG_SPRITES)?;
        let mut head = [0u8; 4];
        self.read_section(section, 0, &mut head)?;
        let count = read_u16(&head, 0);
        if count > MAX_SPRITES
            || usize::from(read_u16(&head, 2)) != SpriteKind::COUNT
            || sprite_header_len(count) > section.len
        {
            return Err(PackError::BadSection(TAG_SPRITES));
        }
        Ok(SpriteLayout { section, count })
    }

    /// Where sprite `index`'s record lies in the section, `(start, len)`, as the record table
    /// says, checked to lie after the header and before the next record or the section's end.
    fn sprite_record(&self, layout: SpriteLayout, index: u16) -> Result<(u32, u32), PackError> {
        let bad = PackError::BadSection(TAG_SPRITES);
        if index >= layout.count {
            return Err(bad);
        }
        let record_start = |index: u16| -> Result<u32, PackError> {
            let mut word = [0u8; 2];
            let at = SPRITE_TABLE_AT + 2 * u32::from(index);
            self.read_section(layout.section, at, &mut word)?;
            Ok(16 * u32::from(read_u16(&word, 0)))
        };
        let start = record_start(index)?;
        let end = if index + 1 < layout.count {
            record_start(index + 1)?
        } else {
            layout.section.len
        };
        let header_len = sprite_header_len(layout.count);
        let in_place = if index == 0 {
            start == header_len
        } else {
            start >= header_len
        };
        if !in_place || end <= start || end > layout.section.len {
            return Err(bad);
        }
        Ok((start, end - start))
    }

    /// Decodes column `column` (0..64) of the sprite record `(start, len)` of `section` into
    /// `out` and `runs` ([`decode_posts`]), its posts found through the record's column
    /// table.
    fn sprite_posts(
        &self,
        section: Section,
        (start, len): (u32, u32),
        column: u8,
        out: &mut TexelColumn,
        runs: &mut OpaqueRuns,
    ) -> Result<(), PackError> {
        let bad = PackError::BadSection(TAG_SPRITES);
        let mut word = [0u8; 2];
        if usize::from(column) >= TEXTURE_SIDE || len < SPRITE_COLUMN_TABLE_LEN {
            return Err(bad);
        }
        self.read_section(section, start + 2 * u32::from(column), &mut word)?;
        let at = u32::from(read_u16(&word, 0));
        let mut posts = [0u8; MAX_POSTS_LEN];
        let available = len.saturating_sub(at).min(MAX_POSTS_LEN as u32) as usize;
        self.read_section(section, start + at, &mut posts[..available])?;
        decode_posts(&posts[..available], out, runs).ok_or(bad)?;
        Ok(())
    }

    /// Checks every byte of sprite record `(start, len)`: its column table, each column's
    /// posts ([`decode_posts`]) right after the previous column's, and at most 15 zero bytes
    /// of padding after the last.
    fn check_sprite_record(
        &self,
        section: Section,
        (start, len): (u32, u32),
    ) -> Result<(), PackError> {
        let bad = PackError::BadSection(TAG_SPRITES);
        if !(SPRITE_COLUMN_TABLE_LEN..=MAX_SPRITE_RECORD_LEN).contains(&len) {
            return Err(bad);
        }
        let mut table = [0u8; SPRITE_COLUMN_TABLE_LEN as usize];
        self.read_section(section, start, &mut table)?;
        let mut at = SPRITE_COLUMN_TABLE_LEN;
        let mut texels = [TRANSPARENT; TEXTURE_SIDE];
        let mut runs = OpaqueRuns::NONE;
        let mut posts = [0u8; MAX_POSTS_LEN];
        for column in 0..TEXTURE_SIDE {
            if u32::from(read_u16(&table, 2 * column)) != at {
                return Err(bad);
            }
            let available = (len - at).min(MAX_POSTS_LEN as u32) as usize;
            self.read_section(section, start + at, &mut posts[..available])?;
            let used = decode_posts(&posts[..available], &mut texels, &mut runs).ok_or(bad)?;
            at += used as u32;
        }
        let padding = len - at;
        let mut zeros = [0u8; 15];
        if padding > 15 {
            return Err(bad);
        }
        self.read_section(section, start + at, &mut zeros[..padding as usize])?;
        if zeros.iter().any(|&byte| byte != 0) {
            return Err(bad);
        }
        Ok(())
    }

    /// Checks the whole `SPRT` section: its header and its padding, the record table, and
    /// every record (`Pack::check_sprite_record`). Returns the sprite count. Readers that
    /// trust the tables afterwards ([`PackTextures`], the DOS renderer's) call it once.
    pub fn check_sprites(&self) -> Result<u16, PackError> {
        let layout = self.sprite_layout()?;
        let table_end = SPRITE_TABLE_AT + 2 * u32::from(layout.count);
        let mut padding = [0u8; 15];
        let padding = &mut padding[..(sprite_header_len(layout.count) - table_end) as usize];
        self.read_section(layout.section, table_end, padding)?;
        if padding.iter().any(|&byte| byte != 0) {
            return Err(PackError::BadSection(TAG_SPRITES));
        }
        if layout.count == 0 && layout.section.len != sprite_header_len(0) {
            return Err(PackError::BadSection(TAG_SPRITES));
        }
        for index in 0..layout.count {
            let record = self.sprite_record(layout, index)?;
            self.check_sprite_record(layout.section, record)?;
        }
        Ok(layout.count)
    }

    /// How many sprites the pack holds.
    pub fn sprite_count(&self) -> Result<u16, PackError> {
        self.sprite_layout().map(|layout| layout.count)
    }

    /// The sprites of one kind: `(first, frames)`, checked to lie inside the section.
    pub fn sprite_frames(&self, kind: SpriteKind) -> Result<(u16, u16), PackError> {
        let layout = self.sprite_layout()?;
        let mut entry = [0u8; 4];
        self.read_section(layout.section, 4 + 4 * kind as u32, &mut entry)?;
        let first = read_u16(&entry, 0);
        let frames = read_u16(&entry, 2);
        if u32::from(first) + u32::from(frames) > u32::from(layout.count) {
            return Err(PackError::BadSection(TAG_SPRITES));
        }
        Ok((first, frames))
    }

    /// Copies column `column` (0..64) of sprite `index`, the rows outside its posts as 255
    /// (transparent); the sprite's record is checked whole first.
    pub fn sprite_column(
        &self,
        index: u16,
        column: u8,
        out: &mut TexelColumn,
    ) -> Result<(), PackError> {
        let layout = self.sprite_layout()?;
        let record = self.sprite_record(layout, index)?;
        self.check_sprite_record(layout.section, record)?;
        out.fill(TRANSPARENT);
        let mut runs = OpaqueRuns::NONE;
        self.sprite_posts(layout.section, record, column, out, &mut runs)
    }

    /// How many levels the pack holds; 0 if its `LEVL` section is missing or malformed.
    pub fn level_count(&self) -> u16 {
        self.level_table().map_or(0, |(_, count)| count)
    }

    fn level_table(&self) -> Result<(Section, u16), PackError> {
        let section = self.section(TAG_LEVELS)?;
        let mut head = [0u8; 4];
        self.read_section(section, 0, &mut head)?;
        let count = read_u16(&head, 0);
        if count == 0 || count > MAX_LEVELS || read_u16(&head, 2) != 0 {
            return Err(PackError::BadSection(TAG_LEVELS));
        }
        if 4 + 4 * u32::from(count) > section.len {
            return Err(PackError::BadSection(TAG_LEVELS));
        }
        Ok((section, count))
    }

    /// Finds level `index`'s record and checks its header and length.
    fn level_record(&self, index: u16) -> Result<LevelRecord, PackError> {
        let (section, count) = self.level_table()?;
        let bad = PackError::BadSection(TAG_LEVELS);
        if index >= count {
            return Err(bad);
        }
        let table_end = 4 + 4 * u32::from(count);
        let mut word = [0u8; 4];
        self.read_section(section, 4 + 4 * u32::from(index), &mut word)?;
        let start = read_u32(&word, 0);
        let end = if index + 1 < count {
            self.read_section(section, 4 + 4 * u32::from(index + 1), &mut word)?;
            read_u32(&word, 0)
        } else {
            section.len
        };
        if start < table_end || end < start || end > section.len {
            return Err(bad);
        }
        self.record_at(section, start, end - start, true)
    }

    /// Reads and checks a level record of `len` bytes at `offset` in `section`.
    fn record_at(
        &self,
        section: Section,
        offset: u32,
        len: u32,
        needs_start: bool,
    ) -> Result<LevelRecord, PackError> {
        let bad = PackError::BadSection(section.tag);
        if len < LEVEL_HEADER_LEN {
            return Err(bad);
        }
        let mut header = [0u8; LEVEL_HEADER_LEN as usize];
        self.read_section(section, offset, &mut header)?;
        let name_len = usize::from(header[0]);
        let width = header[32];
        let height = header[33];
        let flags = header[40];
        let has_start = flags & 1 != 0;
        let things = read_u16(&header, 42);
        let name_ok = name_len <= MAX_NAME_LEN
            && header[1..1 + name_len]
                .iter()
                .all(|&byte| (0x20..0x7f).contains(&byte))
            && header[1 + name_len..32].iter().all(|&byte| byte == 0);
        let size_ok =
            (1..=MAX_SIDE as u8).contains(&width) && (1..=MAX_SIDE as u8).contains(&height);
        let start_ok = if has_start {
            header[36] < width && header[37] < height && read_u16(&header, 38) < FINE_TURN
        } else {
            !needs_start && header[36..40].iter().all(|&byte| byte == 0)
        };
        let expected_len = LEVEL_HEADER_LEN
            + u32::from(width) * u32::from(height)
            + u32::from(things) * THING_LEN as u32;
        if !name_ok
            || !size_ok
            || !start_ok
            || flags & !1 != 0
            || things > MAX_THINGS
            || len != expected_len
        {
            return Err(bad);
        }
        Ok(LevelRecord {
            section,
            offset,
            width,
            height,
            header,
        })
    }

    /// Fills `map` from a checked record; cells must name textures of the `WALL` section.
    fn fill_map(&self, record: &LevelRecord, map: &mut Map) -> Result<LevelInfo, PackError> {
        let bad = PackError::BadSection(record.section.tag);
        let wall_count = self.wall_info()?.count;
        let width = usize::from(record.width);
        let height = usize::from(record.height);
        *map = Map::empty(width, height).map_err(|_| bad)?;
        let mut row = [0u8; MAX_SIDE];
        for y in 0..height {
            let offset = record.offset + LEVEL_HEADER_LEN + (y * width) as u32;
            self.read_section(record.section, offset, &mut row[..width])?;
            for (x, &cell) in row[..width].iter().enumerate() {
                if u16::from(cell) > wall_count {
                    return Err(bad);
                }
                map.set(x, y, cell);
            }
        }
        let header = &record.header;
        map.floor = header[34];
        map.ceiling = header[35];
        map.start = Start {
            x: header[36],
            y: header[37],
            angle: read_u16(header, 38),
        };
        let mut name = [0u8; MAX_NAME_LEN];
        name.copy_from_slice(&header[1..32]);
        Ok(LevelInfo {
            name,
            name_len: header[0],
            has_start: header[40] & 1 != 0,
            thing_count: record.thing_count(),
            par_seconds: u16::from(header[41]) * PAR_UNIT_SECONDS,
        })
    }

    /// Fills `map` with level `index` (0-based, in playing order) and describes it.
    pub fn load_level(&self, index: u16, map: &mut Map) -> Result<LevelInfo, PackError> {
        let record = self.level_record(index)?;
        self.fill_map(&record, map)
    }

    /// Thing `index` of level `level`, checked to lie inside the level's map.
    pub fn thing(&self, level: u16, index: u16) -> Result<Thing, PackError> {
        let record = self.level_record(level)?;
        self.thing_of(&record, index)
    }

    fn thing_of(&self, record: &LevelRecord, index: u16) -> Result<Thing, PackError> {
        let bad = PackError::BadSection(record.section.tag);
        if index >= record.thing_count() {
            return Err(bad);
        }
        let mut bytes = [0u8; THING_LEN];
        let offset = record.things_offset() + u32::from(index) * THING_LEN as u32;
        self.read_section(record.section, offset, &mut bytes)?;
        match Thing::decode(&bytes) {
            Some(thing) if thing.x < record.width && thing.y < record.height => Ok(thing),
            _ => Err(bad),
        }
    }

    /// How many songs the `MUSC` section holds; 0 if it is missing or its header is
    /// malformed.
    pub fn song_count(&self) -> u16 {
        self.music_table().map_or(0, |(_, count)| count)
    }

    fn music_table(&self) -> Result<(Section, u16), PackError> {
        let section = self.section(TAG_MUSIC)?;
        let bad = PackError::BadSection(TAG_MUSIC);
        let mut head = [0u8; MUSIC_HEADER_LEN as usize];
        self.read_section(section, 0, &mut head)?;
        let count = read_u16(&head, 0);
        if count == 0
            || count > MAX_SONGS
            || read_u16(&head, 2) != 0
            || MUSIC_HEADER_LEN + 4 * u32::from(count) > section.len
        {
            return Err(bad);
        }
        Ok((section, count))
    }

    /// The bytes of song `index` (0 the title's, `n` level `n`'s) on their own, as the song
    /// table places them: after the table, before the next song or the section's end. The
    /// song's own format is checked by [`Pack::song`].
    pub fn song_bytes(&self, index: u16) -> Result<SectionBytes<'_, S>, PackError> {
        let (section, count) = self.music_table()?;
        let bad = PackError::BadSection(TAG_MUSIC);
        if index >= count {
            return Err(bad);
        }
        let offset_of = |index: u16| -> Result<u32, PackError> {
            let mut word = [0u8; 4];
            let at = MUSIC_HEADER_LEN + 4 * u32::from(index);
            self.read_section(section, at, &mut word)?;
            Ok(read_u32(&word, 0))
        };
        let start = offset_of(index)?;
        let end = if index + 1 < count {
            offset_of(index + 1)?
        } else {
            section.len
        };
        if start < MUSIC_HEADER_LEN + 4 * u32::from(count) || end < start || end > section.len {
            return Err(bad);
        }
        Ok(self.section_bytes(Section {
            tag: TAG_MUSIC,
            offset: section.offset + start,
            len: end - start,
        }))
    }

    fn bench_layout(&self) -> Result<(Section, u16), PackError> {
        let section = self.section(TAG_BENCH)?;
        let bad = PackError::BadSection(TAG_BENCH);
        let mut header = [0u8; BENCH_HEADER_LEN as usize];
        self.read_section(section, 0, &mut header)?;
        let cameras = read_u16(&header, 0);
        if cameras == 0 || cameras > MAX_BENCH_CAMERAS || header[2..].iter().any(|&b| b != 0) {
            return Err(bad);
        }
        if BENCH_HEADER_LEN + u32::from(cameras) * BENCH_CAMERA_LEN > section.len {
            return Err(bad);
        }
        Ok((section, cameras))
    }

    /// How many cameras the bench path has.
    pub fn bench_camera_count(&self) -> Result<u16, PackError> {
        self.bench_layout().map(|(_, cameras)| cameras)
    }

    /// Fills `map` with the bench scene's map (it has no start).
    pub fn load_bench_map(&self, map: &mut Map) -> Result<LevelInfo, PackError> {
        let (section, cameras) = self.bench_layout()?;
        let offset = BENCH_HEADER_LEN + u32::from(cameras) * BENCH_CAMERA_LEN;
        let record = self.record_at(section, offset, section.len - offset, false)?;
        self.fill_map(&record, map)
    }

    /// Camera `frame` of the bench path: x and y in 16.16 tiles, angle in fine steps.
    pub fn bench_camera(&self, frame: u16) -> Result<(i32, i32, u16), PackError> {
        let (section, cameras) = self.bench_layout()?;
        if frame >= cameras {
            return Err(PackError::BadSection(TAG_BENCH));
        }
        let mut bytes = [0u8; BENCH_CAMERA_LEN as usize];
        let offset = BENCH_HEADER_LEN + u32::from(frame) * BENCH_CAMERA_LEN;
        self.read_section(section, offset, &mut bytes)?;
        let angle = read_u16(&bytes, 8);
        if angle >= FINE_TURN || read_u16(&bytes, 10) != 0 {
            return Err(PackError::BadSection(TAG_BENCH));
        }
        Ok((
            read_u32(&bytes, 0) as i32,
            read_u32(&bytes, 4) as i32,
            angle,
        ))
    }
}

/// Bytes before the first sprite record of a `SPRT` section of `count` sprites: its tables,
/// rounded up to 16.
pub const fn sprite_header_len(count: u16) -> u32 {
    (SPRITE_TABLE_AT + 2 * count as u32).next_multiple_of(16)
}

/// Where the `SPRT` section is and how many sprites its header says it holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct SpriteLayout {
    section: Section,
    count: u16,
}

/// Decodes one sprite column's posts (see the module docs) from the start of `bytes`:
/// each post's texels into `out` at their rows (the other rows are left as they were) and
/// the runs into `runs`. Returns how many bytes they took, up to and with the end mark;
/// `None` if they do not end inside `bytes` or break a rule: rows out of order, touching
/// or past 64, an empty post, a texel 255.
fn decode_posts(bytes: &[u8], out: &mut TexelColumn, runs: &mut OpaqueRuns) -> Option<usize> {
    *runs = OpaqueRuns::NONE;
    let mut at = 0;
    // The first row the next post may start at: one past the previous post's end.
    let mut lowest_first = 0;
    loop {
        let first = *bytes.get(at)?;
        if first == END_OF_POSTS {
            return Some(at + 1);
        }
        let end = *bytes.get(at + 1)?;
        if first < lowest_first || end <= first || usize::from(end) > TEXTURE_SIDE {
            return None;
        }
        let rows = usize::from(first)..usize::from(end);
        let texels = bytes.get(at + 2..at + 2 + rows.len())?;
        for (slot, &texel) in out[rows].iter_mut().zip(texels) {
            if texel == TRANSPARENT {
                return None;
            }
            *slot = texel;
        }
        // Post k (from 0) starts at row 2k or later, below 64: at most 32, as `runs` holds.
        *runs.runs.get_mut(runs.count)? = [first, end];
        runs.count += 1;
        at += 2 + texels.len();
        lowest_first = end + 1;
    }
}

/// The wall textures of a pack, as the renderer's [`TextureSource`]: texture columns are
/// read from the pack on demand, shaded ones from each texture's shaded copy. Its sprites,
/// the renderer's [`crate::texture::SpriteSource`], are read from their posts the same way.
pub struct PackTextures<'a, S: ByteSource + ?Sized> {
    pack: &'a Pack<S>,
    /// Where the first wall texture's first column starts in the pack.
    first_column: u32,
    wall_count: u16,
    /// The `SPRT` section, checked whole ([`Pack::check_sprites`]); `None` if the pack has
    /// none, in which case every sprite reads as transparent.
    sprites: Option<SpriteLayout>,
}

impl<'a, S: ByteSource + ?Sized> PackTextures<'a, S> {
    /// Checks the `WALL` section, and the `SPRT` section if there is one: a pack without
    /// sprites draws none, a malformed `SPRT` is refused.
    pub fn new(pack: &'a Pack<S>) -> Result<Self, PackError> {
        let info = pack.wall_info()?;
        let sprites = match pack.check_sprites() {
            Ok(_) => Some(pack.sprite_layout()?),
            Err(PackError::MissingSection(_)) => None,
            Err(error) => return Err(error),
        };
        Ok(Self {
            pack,
            first_column: pack.section(TAG_WALLS)?.offset + WALL_HEADER_LEN,
            wall_count: info.count,
            sprites,
        })
    }
}

impl<'a, S: ByteSource + ?Sized> PackTextures<'a, S> {
    /// The pack the textures come from.
    pub const fn pack(&self) -> &'a Pack<S> {
        self.pack
    }

    /// Where in the pack's source column `column` of wall texture `index` starts, lit or
    /// `shaded`: what [`TextureSource::wall_column`] reads, an `index` past the count reading
    /// as texture 0. The columns lie [`TEXTURE_SIDE`] bytes apart in [`WallColumnId`] order.
    pub fn wall_column_offset(&self, index: u16, column: u8, shaded: bool) -> u32 {
        let index = if index < self.wall_count { index } else { 0 };
        let ordinal = WallColumnId::new(index, column, shaded).ordinal();
        self.first_column + u32::from(ordinal) * TEXTURE_SIDE as u32
    }

    /// How many sprites there are: 0 if the pack has no `SPRT` section.
    pub fn sprite_count(&self) -> u16 {
        self.sprites.map_or(0, |layout| layout.count)
    }

    /// The `SPRT` section, checked whole, if the pack has one: for a reader of its own (the
    /// DOS renderer's) that trusts its tables.
    pub fn sprite_section(&self) -> Option<Section> {
        self.sprites.map(|layout| layout.section)
    }
}

impl<S: ByteSource + ?Sized> TextureSource for PackTextures<'_, S> {
    type Place = NoPlace;

    fn wall_count(&self) -> u16 {
        self.wall_count
    }

    fn wall_column(&self, index: u16, column: u8, shaded: bool, out: &mut TexelColumn) {
        let offset = self.wall_column_offset(index, column, shaded);
        // `new` checked that the section is exactly `wall_section_len(wall_count)` long, and
        // the column read here is one of its `2 * wall_count * 64` columns, so it lies inside
        // the section: the source is read directly, without `read_section`'s check.
        self.pack.source().read(offset, out);
    }
}

impl<S: ByteSource + ?Sized> crate::texture::SpriteSource for PackTextures<'_, S> {
    fn sprite_column(&self, index: u16, column: u8, out: &mut TexelColumn) {
        out.fill(TRANSPARENT);
        let mut runs = OpaqueRuns::NONE;
        self.sprite_column_runs(index, column, out, &mut runs);
    }

    /// The runs straight from the posts, with their texels: the other rows of `out` are left
    /// as they were.
    fn sprite_column_runs(
        &self,
        index: u16,
        column: u8,
        out: &mut TexelColumn,
        runs: &mut OpaqueRuns,
    ) {
        *runs = OpaqueRuns::NONE;
        let Some(layout) = self.sprites else {
            return;
        };
        // `new` checked every record, so these reads fail only for an index past the count
        // (which draws nothing).
        let posts = self.pack.sprite_record(layout, index).and_then(|record| {
            self.pack
                .sprite_posts(layout.section, record, column & 63, out, runs)
        });
        if posts.is_err() {
            *runs = OpaqueRuns::NONE;
        }
    }
}
