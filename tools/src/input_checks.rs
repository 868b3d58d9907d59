//! The promises every reader of outside input keeps, as checks the fuzzers and property tests
//! run on arbitrary bytes.
//!
//! Four readers take bytes from outside the program: the pack loader the game uses
//! ([`magic_rays::pack`], its songs through [`magic_rays::music`]), the text-map parser ([`crate::textmap`]), the Tiled reader
//! ([`crate::tiled`], JSON maps; [`check_tmx`] checks its TMX side) and the PNG import ([`crate::import`]). Whatever the bytes, each must
//! answer without panicking, refuse with a message that names the file, and give only results
//! inside the limits the rest of the program relies on. The functions here feed bytes to a
//! reader and panic when one of those promises is broken, so one body of checks serves the
//! cargo-fuzz targets in `tools/fuzz/` (a panic is a crash there), the bounded property tests
//! in `tools/tests/fuzz_inputs.rs`, and the replay of the crash inputs kept in
//! `tools/fuzz/regressions/`.

use std::path::Path;

use magic_rays::hardware::MUSIC_TICKS_PER_SECOND;
use magic_rays::hash::fnv1a;
use magic_rays::hud::HudArt;
use magic_rays::map::{MAX_SIDE, Map};
use magic_rays::music::{MusicPlayer, Opl, register_allowed};
use magic_rays::pack::{
    FINE_TURN, HEADER_LEN, MAX_PAR_SECONDS, MAX_THINGS, PAR_UNIT_SECONDS, Pack, PackError,
    PackTextures,
};
use magic_rays::texture::TextureSource;
use magic_rays::things::{SpriteKind, ThingKind};

use crate::import::{ArtKind, Importer, TEXELS, decode_rgba};
use crate::palette::{TRANSPARENT, game_palette};
use crate::textmap::{self, Cell, Level, MAX_MAP_WALLS, Problem, StartRule, check_name};
use crate::tiled;

/// The readers of outside input, named as their fuzz targets and regression folders are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reader {
    /// The game's pack loader: open and every decoder.
    Pack,
    /// The text-map parser.
    TextMap,
    /// The Tiled JSON map reader.
    Tiled,
    /// The PNG import, as wall texture and as sprite.
    Png,
}

impl Reader {
    /// Every reader.
    pub const ALL: [Self; 4] = [Self::Pack, Self::TextMap, Self::Tiled, Self::Png];

    /// The name of its fuzz target and of its folder under `tools/fuzz/regressions/`.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Pack => "pack",
            Self::TextMap => "textmap",
            Self::Tiled => "tiled",
            Self::Png => "png",
        }
    }

    /// The file name its inputs get in messages (the readers must repeat it).
    pub const fn file_name(self) -> &'static str {
        match self {
            Self::Pack => "fuzz.pak",
            Self::TextMap => "fuzz.map",
            Self::Tiled => "fuzz.tmj",
            Self::Png => "fuzz.png",
        }
    }

    /// Feeds `bytes` to the reader and checks its promises (panicking if one is broken).
    /// Returns whether the input was accepted (a map under [`StartRule::Optional`], so the
    /// bench map counts): `Err` holds the refusal.
    pub fn check(self, bytes: &[u8]) -> Result<(), String> {
        match self {
            Self::Pack => check_pack_both_ways(bytes).map_err(|error| error.message().into()),
            Self::TextMap => check_text_map(bytes, self.file_name()),
            Self::Tiled => check_tiled(bytes, self.file_name()),
            Self::Png => check_png(bytes, self.file_name()),
        }
    }
}

/// Rewrites a pack's length and checksum fields to match its bytes, so a corruption of the
/// contents reaches the decoders instead of being caught by the checksum. Shorter inputs than
/// a header are left alone.
pub fn reseal(bytes: &mut [u8]) {
    if bytes.len() < HEADER_LEN as usize {
        return;
    }
    let len = u32::try_from(bytes.len()).unwrap_or(u32::MAX);
    bytes[8..12].copy_from_slice(&len.to_le_bytes());
    let checksum = fnv1a(&bytes[HEADER_LEN as usize..]);
    bytes[12..16].copy_from_slice(&checksum.to_le_bytes());
}

/// Checks `bytes` as they are, then resealed (see [`reseal`]); the answer is the first's.
pub fn check_pack_both_ways(bytes: &[u8]) -> Result<(), PackError> {
    let as_given = check_pack(bytes);
    let mut resealed = bytes.to_vec();
    reseal(&mut resealed);
    // The resealed copy only has to keep the promises; whether it opens does not matter.
    let _ = check_pack(&resealed);
    as_given
}

/// Opens `bytes` as a pack and calls every decoder, checking that each answer is an error or
/// lies inside the pack's own bounds. `Err` is the reason `Pack::open` refused it.
pub fn check_pack(bytes: &[u8]) -> Result<(), PackError> {
    let pack = Pack::open(bytes)?;
    assert!(pack.total_len() as usize <= bytes.len());
    for section in pack.sections() {
        assert!(section.offset as usize + section.len as usize <= pack.total_len() as usize);
    }
    let mut palette = [0u8; 768];
    let _ = pack.palette(&mut palette);
    let mut shade = [0u8; 256];
    let _ = pack.shade_table(&mut shade);
    let mut hud = HudArt::new();
    let _ = pack.load_hud(&mut hud);
    let walls = pack.wall_info().ok();
    if let Some(info) = walls {
        assert!((1..=255).contains(&info.count));
        for slot in [info.door, info.jamb, info.locked, info.exit]
            .into_iter()
            .flatten()
        {
            assert!(slot < info.count, "a special texture past the wall count");
        }
    }
    let wall_count = walls.map_or(0, |info| info.count);
    let mut map = Map::empty(1, 1).expect("a 1x1 map is allowed");
    let level_count = pack.level_count();
    assert!(level_count <= magic_rays::pack::MAX_LEVELS);
    for level in 0..level_count {
        if let Ok(info) = pack.load_level(level, &mut map) {
            assert!(info.has_start, "a playable level without a start");
            check_loaded_map(&map, wall_count, info.has_start);
            assert!(check_name(info.name()).is_ok() || info.name().is_empty());
            assert!(info.thing_count <= MAX_THINGS);
            for index in 0..info.thing_count {
                if let Ok(thing) = pack.thing(level, index) {
                    assert!(usize::from(thing.x) < map.width());
                    assert!(usize::from(thing.y) < map.height());
                }
            }
            assert!(pack.thing(level, info.thing_count).is_err());
        }
    }
    assert!(pack.load_level(level_count, &mut map).is_err());
    if let Ok(info) = pack.load_bench_map(&mut map) {
        check_loaded_map(&map, wall_count, info.has_start);
    }
    if let Ok(cameras) = pack.bench_camera_count() {
        for frame in 0..cameras {
            if let Ok((_, _, angle)) = pack.bench_camera(frame) {
                assert!(angle < FINE_TURN);
            }
        }
        assert!(pack.bench_camera(cameras).is_err());
    }
    check_sprites(&pack);
    check_songs(&pack);
    if let Ok(textures) = PackTextures::new(&pack) {
        assert_eq!(textures.wall_count(), wall_count);
        let mut column = [0u8; 64];
        for index in [0, 1, wall_count.saturating_sub(1), wall_count, u16::MAX] {
            for texel_column in [0, 63, 64, 255] {
                for shaded in [false, true] {
                    textures.wall_column(index, texel_column, shaded, &mut column);
                }
            }
        }
    }
    Ok(())
}

/// An OPL that checks each write the player makes is one a song may make.
struct CheckedOpl;

impl Opl for CheckedOpl {
    fn write(&mut self, register: u8, _value: u8) {
        assert!(
            register_allowed(register),
            "a write to register {register:#x}"
        );
    }
}

/// Every song the `MUSC` section's table names opens or is refused; one that opens plays
/// through its first 10 s and stops writing only the registers a song may write; an index
/// past the count is refused.
fn check_songs<S: magic_rays::pack::ByteSource + ?Sized>(pack: &Pack<S>) {
    let count = pack.song_count();
    for index in 0..count {
        if let Ok(song) = pack.song(index) {
            let header = song.header();
            assert!(header.loop_from < header.event_count && header.loop_ticks > 0);
            let mut player = MusicPlayer::new();
            player.play(song, &mut CheckedOpl);
            for _ in 0..10 * MUSIC_TICKS_PER_SECOND {
                player.step(&mut CheckedOpl);
            }
            assert!(player.stop(&mut CheckedOpl).is_some());
        }
    }
    assert!(pack.song(count).is_err());
}

/// A map the pack loader filled: its size, its cells and its start are inside its limits.
fn check_loaded_map(map: &Map, wall_count: u16, has_start: bool) {
    assert!((1..=MAX_SIDE).contains(&map.width()));
    assert!((1..=MAX_SIDE).contains(&map.height()));
    for y in 0..map.height() as i32 {
        for x in 0..map.width() as i32 {
            let cell = map.cell(x, y).expect("a cell inside the map");
            assert!(u16::from(cell) <= wall_count, "a cell past the wall count");
        }
    }
    if has_start {
        assert!(usize::from(map.start.x) < map.width());
        assert!(usize::from(map.start.y) < map.height());
        assert!(map.start.angle < FINE_TURN);
    }
}

/// Every sprite frame a kind names can be read if the whole section checks; every other
/// index is refused.
fn check_sprites<S: magic_rays::pack::ByteSource + ?Sized>(pack: &Pack<S>) {
    let Ok(count) = pack.sprite_count() else {
        return;
    };
    let whole = pack.check_sprites().is_ok();
    let mut column = [0u8; 64];
    for kind in SpriteKind::ALL {
        if let Ok((first, frames)) = pack.sprite_frames(kind) {
            assert!(u32::from(first) + u32::from(frames) <= u32::from(count));
            for frame in first..first + frames {
                for texel_column in [0, 63] {
                    let read = pack.sprite_column(frame, texel_column, &mut column);
                    assert!(read.is_ok() || !whole, "a frame the table names");
                }
                assert!(pack.sprite_column(frame, 64, &mut column).is_err());
            }
        }
    }
    assert!(pack.sprite_column(count, 0, &mut column).is_err());
}

/// The text of a map file: UTF-8 as it is, anything else with its bad bytes replaced, so
/// the parser sees every input (the packer refuses non-UTF-8 files before parsing).
fn map_text(bytes: &[u8]) -> std::borrow::Cow<'_, str> {
    String::from_utf8_lossy(bytes)
}

/// Parses `bytes` as a text map under both start rules and checks the answers; the result
/// is the answer under [`StartRule::Optional`].
pub fn check_text_map(bytes: &[u8], file: &str) -> Result<(), String> {
    let text = map_text(bytes);
    let _ = check_level_answer(
        textmap::parse(&text, file, StartRule::Required),
        &text,
        file,
        StartRule::Required,
        MAX_MAP_WALLS,
    );
    check_level_answer(
        textmap::parse(&text, file, StartRule::Optional),
        &text,
        file,
        StartRule::Optional,
        MAX_MAP_WALLS,
    )
}

/// Parses `bytes` as a Tiled JSON map under both start rules and checks the answers; the
/// result is the answer under [`StartRule::Optional`].
pub fn check_tiled(bytes: &[u8], file: &str) -> Result<(), String> {
    let text = map_text(bytes);
    let _ = check_level_answer(
        tiled::parse_json(&text, file, StartRule::Required),
        &text,
        file,
        StartRule::Required,
        u8::MAX,
    );
    check_level_answer(
        tiled::parse_json(&text, file, StartRule::Optional),
        &text,
        file,
        StartRule::Optional,
        u8::MAX,
    )
}

/// Parses `bytes` as a Tiled TMX map lying at `path` (its external tilesets are read from
/// beside that path) under both start rules and checks the answers; the result is the
/// answer under [`StartRule::Optional`]. The TMX reader has no cargo-fuzz target of its
/// own: the property tests mutate TMX maps through this check.
pub fn check_tmx(bytes: &[u8], path: &Path) -> Result<(), String> {
    let text = map_text(bytes);
    let file = path.display().to_string();
    let _ = check_level_answer(
        tiled::parse_tmx(&text, path, &file, StartRule::Required),
        &text,
        &file,
        StartRule::Required,
        u8::MAX,
    );
    check_level_answer(
        tiled::parse_tmx(&text, path, &file, StartRule::Optional),
        &text,
        &file,
        StartRule::Optional,
        u8::MAX,
    )
}

/// A map reader's answer to `source`: problems name the file, say something, and are
/// described (with their line and caret) without a panic, each of the first
/// [`textmap::MAX_SHOWN_PROBLEMS`] under its own header line, the rest counted; a
/// level keeps every limit (see [`check_level`]).
fn check_level_answer(
    answer: Result<Level, Vec<Problem>>,
    source: &str,
    file: &str,
    rule: StartRule,
    max_wall: u8,
) -> Result<(), String> {
    match answer {
        Ok(level) => {
            check_level(&level, rule, max_wall);
            Ok(())
        }
        Err(problems) => {
            assert!(!problems.is_empty(), "a refusal without a problem");
            for problem in &problems {
                assert_eq!(problem.file, file, "a problem that names another file");
                assert!(
                    !problem.message.trim().is_empty(),
                    "a problem without words"
                );
                assert!(problem.to_string().starts_with(file));
                if let Some((line, column)) = problem.at {
                    assert!(line >= 1 && column >= 1, "places count from 1");
                }
            }
            let described = textmap::describe(&problems, source);
            for problem in problems.iter().take(textmap::MAX_SHOWN_PROBLEMS) {
                assert!(described.contains(&problem.to_string()), "{described}");
            }
            if problems.len() > textmap::MAX_SHOWN_PROBLEMS {
                let more = problems.len() - textmap::MAX_SHOWN_PROBLEMS;
                assert!(described.ends_with(&format!("and {more} more problems")));
            }
            Err(described)
        }
    }
}

/// The limits every accepted level keeps: a valid name, 1..=64 cells either way, walls that
/// name textures 1..=`max_wall`, the start (when there is one, and there must be one under
/// [`StartRule::Required`]) and every thing inside the map, on a cell of the right kind, one a
/// cell; a par a level record holds.
pub fn check_level(level: &Level, rule: StartRule, max_wall: u8) {
    assert!(check_name(&level.name).is_ok(), "bad name {:?}", level.name);
    assert!((1..=MAX_SIDE).contains(&level.width));
    assert!((1..=MAX_SIDE).contains(&level.height));
    assert_eq!(level.cells.len(), level.width * level.height);
    for &cell in &level.cells {
        if let Cell::Wall(texture) = cell {
            assert!((1..=max_wall).contains(&texture), "wall texture {texture}");
        }
    }
    let mut taken = vec![false; level.cells.len()];
    match level.start {
        Some((x, y, _)) => {
            let (x, y) = (usize::from(x), usize::from(y));
            assert!(x < level.width && y < level.height, "the start is outside");
            assert_eq!(level.cell(x, y), Cell::Empty, "the start is in a wall");
            taken[y * level.width + x] = true;
        }
        None => assert_eq!(rule, StartRule::Optional, "no start, yet one is required"),
    }
    assert!(
        level.par_seconds.is_multiple_of(PAR_UNIT_SECONDS) && level.par_seconds <= MAX_PAR_SECONDS,
        "a par of {} seconds",
        level.par_seconds
    );
    assert!(level.things.len() <= usize::from(MAX_THINGS));
    for thing in &level.things {
        let (x, y) = (usize::from(thing.x), usize::from(thing.y));
        assert!(x < level.width && y < level.height, "a thing outside");
        let cell = level.cell(x, y);
        if thing.kind == ThingKind::PushWall {
            assert!(matches!(cell, Cell::Wall(_)), "a push-wall off a wall");
        } else {
            assert_eq!(cell, Cell::Empty, "a thing in a wall");
        }
        let index = y * level.width + x;
        assert!(!taken[index], "two things in cell ({x}, {y})");
        taken[index] = true;
    }
}

/// Imports `bytes` as a wall texture and as a sprite and checks the answers: refusals name
/// the file; a wall never gets the transparent index.
pub fn check_png(bytes: &[u8], file: &str) -> Result<(), String> {
    if let Ok((width, height, pixels)) = decode_rgba(bytes) {
        assert_eq!(pixels.len() as u64, u64::from(width) * u64::from(height));
    }
    let mut importer = Importer::new(game_palette());
    let sprite = importer.import_bytes(bytes, file, ArtKind::Sprite);
    let wall = importer.import_bytes(bytes, file, ArtKind::Wall);
    assert_eq!(sprite.is_ok(), wall.is_ok(), "accepted as one kind only");
    match (sprite, wall) {
        (Ok(_), Ok(wall)) => {
            assert_eq!(wall.len(), TEXELS);
            assert!(wall.iter().all(|&texel| texel != TRANSPARENT));
            Ok(())
        }
        (Err(message), _) | (_, Err(message)) => {
            assert!(message.starts_with(&format!("{file}: ")), "{message}");
            Err(message)
        }
    }
}
