//! The pack writer: maps, art and the bench scene in, one checked pack file out.
//!
//! [`build_pack`] turns a [`PackSpec`] (file names) into the bytes the game reads with
//! `magic_rays::pack` (whose module documentation is the format's reference).
//! [`default_pack_bytes`] builds the game's own pack from `tools/assets/`, wherever it is run from;
//! the EXE build embeds it. [`write_atomically`] writes any output through a temporary file
//! and a rename, so a failed run never leaves a half-written file behind.
//!
//! `tools pack [--out FILE] [LEVEL ...]` writes the default pack, or one with the given
//! levels (in order) and the default art, to `target/dos/MAGICRAY.PAK` unless told otherwise.
//! `tools check [--scene] MAP...` reads each map as the packer would and prints every problem
//! (a scene, such as the bench map, needs no start), then warnings about what may keep a
//! level from being finished.
//!
//! The default assets:
//! - `tools/assets/levels/LEVELS`: the level files in playing order, one a line (`#` comments);
//! - `tools/assets/textures/wall1.png`..`wall8.png`, `door.png`, `jamb.png`, `locked.png`,
//!   `exit.png`;
//! - `tools/assets/sprites/`: each sprite kind's frames as [`sprite_stems`] names them
//!   (`<kind>.png` for an object or pickup, the guard's and the elite's 48 frames, the
//!   player's weapons' 20);
//! - `tools/assets/bench/bench.map` and `bench.path`;
//! - `tools/assets/demos/level1.dem`: the title screen's attract demo (made by `tools demo`,
//!   see `autopilot`), packed as the `DEMO` section;
//! - `tools/assets/hud/font_lo.png`, `font_hi.png` and `icons.png` (made by `tools art`, see
//!   `art::font`): every pack gets its `HUD ` section from these, whatever its spec;
//! - `tools/assets/music/SONGS`: the songs' scores in order, the title's first, then one for
//!   each level (`crate::music` compiles them), packed as the `MUSC` section.
//!
//! Every pack also gets the Sound Blaster's digitised effects, the `DIGI` section, which
//! `crate::effects` synthesises (no asset file: they are made from code alone).

use std::path::{Path, PathBuf};

use magic_rays::demo::Demo;
use magic_rays::hash::fnv1a;
use magic_rays::hud::HUD_LEN;
use magic_rays::hud::{GLYPH_HEIGHT, GLYPH_UNUSED_BITS, ICON_SIDE, ICON_TRANSPARENT, Icon};
use magic_rays::pack::{
    BENCH_HEADER_LEN, ENTRY_LEN, FINE_TURN, HEADER_LEN, LEVEL_HEADER_LEN, MAGIC, MAX_BENCH_CAMERAS,
    MAX_LEVELS, MAX_SPRITES, MAX_THINGS, NO_TEXTURE, SPRITE_COLUMN_TABLE_LEN, SPRITE_TABLE_AT,
    TAG_BENCH, TAG_LEVELS, TAG_PALETTE, TAG_SHADE, TAG_SPRITES, TAG_WALLS, TEXTURE_BYTES, VERSION,
    WALL_HEADER_LEN, sprite_header_len, wall_section_len,
};
use magic_rays::pack::{END_OF_POSTS, PAR_UNIT_SECONDS};
use magic_rays::pack::{TAG_DEMO, TAG_DIGITISED, TAG_HUD, TAG_MUSIC, TAG_SCENE_HASHES};
use magic_rays::texture::{OpaqueRuns, TEXTURE_SIDE, TexelColumn};
use magic_rays::things::{
    GUARD_ROTATIONS, GUARD_WALK_FRAMES, SpriteKind, WEAPON_COUNT, WEAPON_FRAMES,
};

use crate::art::font;

use crate::import::{ArtKind, Importer};
use crate::level_checks;
use crate::map_input;
use crate::palette::{game_palette, shade_table};
use crate::textmap::{self, Cell, Level, MAX_MAP_WALLS, Problem, StartRule};
use crate::tiled;

/// The brightness of east and west wall faces, in percent of the lit faces.
pub const SHADE_PERCENT: u8 = 70;
/// Wall textures of the default pack, in `tools/assets/textures/`, in map order (`1`..`8`).
pub const DEFAULT_WALLS: [&str; 8] = [
    "wall1.png",
    "wall2.png",
    "wall3.png",
    "wall4.png",
    "wall5.png",
    "wall6.png",
    "wall7.png",
    "wall8.png",
];
/// The file names (without `.png`) of the facing frames of an enemy kind, after its walking
/// figure, in frame order from `GUARD_AIM_FRAME` (see `magic_rays::things`).
const GUARD_FACING_STEMS: [&str; 8] = [
    "aim", "fire", "pain_a", "pain_b", "die_1", "die_2", "die_3", "dead",
];
/// The weapons' names in their files, in `SpriteKind::Weapon` order.
const WEAPON_STEMS: [&str; WEAPON_COUNT as usize] = ["knife", "pistol", "machine_gun", "chain_gun"];

/// The file names (without `.png`) of the art of `kind`, in frame order: as many as
/// [`SpriteKind::frames`] says, laid out as its documentation says.
pub fn sprite_stems(kind: SpriteKind) -> Vec<String> {
    let name = kind.name();
    let stems: Vec<String> = match kind {
        SpriteKind::Guard | SpriteKind::Elite => (0..GUARD_ROTATIONS)
            .flat_map(|r| (0..GUARD_WALK_FRAMES).map(move |f| format!("{name}_r{r}_f{f}")))
            .chain(
                GUARD_FACING_STEMS
                    .iter()
                    .map(|stem| format!("{name}_{stem}")),
            )
            .collect(),
        SpriteKind::Weapon => WEAPON_STEMS
            .iter()
            .flat_map(|weapon| (0..WEAPON_FRAMES).map(move |f| format!("{name}_{weapon}_f{f}")))
            .collect(),
        _ => vec![name.to_owned()],
    };
    debug_assert_eq!(stems.len(), usize::from(kind.frames()));
    stems
}

/// The art of one sprite kind, its frames in order.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SpriteSet {
    /// Which kind the frames draw.
    pub kind: SpriteKind,
    /// The PNG files, in frame order.
    pub frames: Vec<PathBuf>,
}

/// Everything a pack is made from, as file names.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct PackSpec {
    /// The level maps in playing order: text maps (`.map`, `.txt`) or Tiled maps (`.tmx`,
    /// `.tmj`, `.json`).
    pub levels: Vec<PathBuf>,
    /// The wall textures a map's `1`..`9`, `A`..`Z` name, in that order (at most 35).
    pub walls: Vec<PathBuf>,
    /// The door texture.
    pub door: Option<PathBuf>,
    /// The texture of a door cell's side walls.
    pub jamb: Option<PathBuf>,
    /// The locked door's texture.
    pub locked: Option<PathBuf>,
    /// The exit switch's texture (needed by any map with an exit).
    pub exit: Option<PathBuf>,
    /// Sprite art by kind; kinds not listed have no frames.
    pub sprites: Vec<SpriteSet>,
    /// The bench scene: its map and its camera path.
    pub bench: Option<(PathBuf, PathBuf)>,
    /// The attract demo (a `magic_rays::demo` file), packed as the `DEMO` section.
    pub demo: Option<PathBuf>,
    /// The songs' scores (see [`crate::music`]), the title's first, then one for each level,
    /// packed as the `MUSC` section; none, no section.
    pub music: Vec<PathBuf>,
}

/// The default assets, `tools/assets/`, found from the tools crate's own location.
pub fn assets_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets")
}

/// Reads a list file: one entry a line, `#` comments and blank lines skipped.
fn read_list(path: &Path) -> Result<Vec<String>, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|error| format!("{}: cannot read: {error}", path.display()))?;
    Ok(text
        .lines()
        .map(str::trim)
        .filter(|line| !line.is_empty() && !line.starts_with('#'))
        .map(str::to_owned)
        .collect())
}

/// The default pack's spec: everything under [`assets_dir`].
pub fn default_spec() -> Result<PackSpec, String> {
    let assets = assets_dir();
    let levels_dir = assets.join("levels");
    let levels = read_list(&levels_dir.join("LEVELS"))?
        .into_iter()
        .map(|name| levels_dir.join(name))
        .collect();
    let music_dir = assets.join("music");
    let music = read_list(&music_dir.join("SONGS"))?
        .into_iter()
        .map(|name| music_dir.join(name))
        .collect();
    let textures = assets.join("textures");
    let sprites_dir = assets.join("sprites");
    let sprites = SpriteKind::ALL
        .iter()
        .map(|&kind| {
            let frames = sprite_stems(kind)
                .iter()
                .map(|stem| sprites_dir.join(format!("{stem}.png")))
                .collect();
            SpriteSet { kind, frames }
        })
        .collect();
    Ok(PackSpec {
        levels,
        walls: DEFAULT_WALLS
            .iter()
            .map(|name| textures.join(name))
            .collect(),
        door: Some(textures.join("door.png")),
        jamb: Some(textures.join("jamb.png")),
        locked: Some(textures.join("locked.png")),
        exit: Some(textures.join("exit.png")),
        sprites,
        bench: Some((
            assets.join("bench").join("bench.map"),
            assets.join("bench").join("bench.path"),
        )),
        demo: Some(assets.join("demos").join("level1.dem")),
        music,
    })
}

/// The game's default pack, built from `tools/assets/`.
pub fn default_pack_bytes() -> Result<Vec<u8>, String> {
    build_pack(&default_spec()?)
}

/// Reads a map file of either format and checks that its things fit the game (see
/// [`level_checks::capacity_problems`]); problems name the file.
pub fn read_level(path: &Path, rule: StartRule) -> Result<Level, Vec<Problem>> {
    let file = path.display().to_string();
    let extension = path
        .extension()
        .map(|extension| extension.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    let format_problem = |message: &str| vec![Problem::in_file(&file, message)];
    let text = map_input::read_text(path).map_err(|message| format_problem(&message))?;
    let level = match extension.as_str() {
        "map" | "txt" => textmap::parse(&text, &file, rule),
        "tmx" => tiled::parse_tmx(&text, path, &file, rule),
        "tmj" | "json" => tiled::parse_json(&text, &file, rule),
        _ => Err(format_problem(
            "unknown map format (expected .map or .txt for text maps, .tmx, .tmj or .json for Tiled)",
        )),
    }?;
    let problems = level_checks::capacity_problems(&level, &file);
    if problems.is_empty() {
        Ok(level)
    } else {
        Err(problems)
    }
}

/// What [`read_level`] found wrong with the map at `path`, ready to print: each problem with
/// its line of the map and a caret (see [`textmap::describe`]). The map is read again for
/// that (as [`read_level`] read it), on this error path only, so that [`read_level`] keeps
/// its plain answer.
pub fn describe_problems(path: &Path, problems: &[Problem]) -> String {
    let source = map_input::read_text(path).unwrap_or_default();
    textmap::describe(problems, &source)
}

/// Where the packed textures are, for turning [`Cell`]s into cell bytes.
struct WallLayout {
    level_walls: usize,
    exit: Option<u16>,
}

/// The cells of a level as pack bytes, or what is wrong with them.
fn cell_bytes(level: &Level, layout: &WallLayout, file: &str) -> Result<Vec<u8>, String> {
    let mut bytes = Vec::with_capacity(level.cells.len());
    for (i, &cell) in level.cells.iter().enumerate() {
        let (x, y) = (i % level.width, i / level.width);
        bytes.push(match cell {
            Cell::Empty => 0,
            Cell::Wall(texture) if usize::from(texture) <= layout.level_walls => texture,
            Cell::Wall(texture) => {
                return Err(format!(
                    "{file}: cell ({x}, {y}) uses wall texture {texture}, but the pack has only {} wall textures",
                    layout.level_walls
                ));
            }
            Cell::Exit => match layout.exit {
                Some(index) => (index + 1) as u8,
                None => {
                    return Err(format!(
                        "{file}: cell ({x}, {y}) is an exit, but the pack has no exit texture"
                    ));
                }
            },
        });
    }
    Ok(bytes)
}

/// A level record (layout in `magic_rays::pack`).
fn level_record(level: &Level, layout: &WallLayout, file: &str) -> Result<Vec<u8>, String> {
    textmap::check_name(&level.name).map_err(|message| format!("{file}: {message}"))?;
    if level.things.len() > usize::from(MAX_THINGS) {
        return Err(format!("{file}: more than {MAX_THINGS} things"));
    }
    let mut record = vec![0u8; LEVEL_HEADER_LEN as usize];
    record[0] = level.name.len() as u8;
    record[1..1 + level.name.len()].copy_from_slice(level.name.as_bytes());
    record[32] = level.width as u8;
    record[33] = level.height as u8;
    record[34] = level.floor;
    record[35] = level.ceiling;
    if let Some((x, y, facing)) = level.start {
        record[36] = x;
        record[37] = y;
        record[38..40].copy_from_slice(&facing.angle().to_le_bytes());
        record[40] = 1;
    }
    if level.par_seconds != 0 {
        let seconds = textmap::check_par(level.par_seconds.into())
            .map_err(|message| format!("{file}: {message}"))?;
        record[41] = (seconds / PAR_UNIT_SECONDS) as u8;
    }
    record[42..44].copy_from_slice(&(level.things.len() as u16).to_le_bytes());
    record.extend(cell_bytes(level, layout, file)?);
    for thing in &level.things {
        record.extend(thing.encode());
    }
    Ok(record)
}

/// A decimal number such as `-12.5000` as an integer count of `10^-digits`.
fn parse_decimal(text: &str) -> Option<(i128, u32)> {
    let (negative, unsigned) = match text.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, text.strip_prefix('+').unwrap_or(text)),
    };
    let (whole, fraction) = unsigned.split_once('.').unwrap_or((unsigned, ""));
    let all_digits = |part: &str| part.bytes().all(|byte| byte.is_ascii_digit());
    if whole.is_empty() || !all_digits(whole) || !all_digits(fraction) || fraction.len() > 9 {
        return None;
    }
    let digits = format!("{whole}{fraction}");
    if digits.len() > 30 {
        return None;
    }
    let magnitude: i128 = digits.parse().ok()?;
    Some((
        if negative { -magnitude } else { magnitude },
        fraction.len() as u32,
    ))
}

/// `numerator / denominator` rounded to the nearest integer, halves away from zero
/// (`denominator` > 0).
fn divide_rounded(numerator: i128, denominator: i128) -> i128 {
    let rounded = (2 * numerator.abs() + denominator) / (2 * denominator);
    if numerator < 0 { -rounded } else { rounded }
}

/// Turns one `x y angle_degrees` line into 16.16 tiles and fine angle steps, exactly.
fn bench_camera(line: &str) -> Result<(i32, i32, u16), String> {
    let fields: Vec<&str> = line.split_whitespace().collect();
    let [x, y, angle] = fields.as_slice() else {
        return Err(format!(
            "expected `x y angle_degrees`, found {} fields",
            fields.len()
        ));
    };
    let number =
        |text: &str| parse_decimal(text).ok_or_else(|| format!("`{text}` is not a decimal number"));
    let fixed = |text: &str| -> Result<i32, String> {
        let (value, digits) = number(text)?;
        let scaled = divide_rounded(value * 65536, 10i128.pow(digits));
        i32::try_from(scaled).map_err(|_| format!("`{text}` is too far out for 16.16"))
    };
    let (degrees, digits) = number(angle)?;
    let fine = divide_rounded(degrees * i128::from(FINE_TURN), 360 * 10i128.pow(digits))
        .rem_euclid(i128::from(FINE_TURN));
    Ok((fixed(x)?, fixed(y)?, fine as u16))
}

/// The `BNCH` section: cameras from `path_file`, then the bench map's record.
fn bench_section(
    map_file: &Path,
    path_file: &Path,
    layout: &WallLayout,
) -> Result<Vec<u8>, String> {
    let map_name = map_file.display().to_string();
    let level = read_level(map_file, StartRule::Optional)
        .map_err(|problems| describe_problems(map_file, &problems))?;
    let path_name = path_file.display().to_string();
    let text = std::fs::read_to_string(path_file)
        .map_err(|error| format!("{path_name}: cannot read: {error}"))?;
    let mut cameras = Vec::new();
    for (index, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let camera = bench_camera(line)
            .map_err(|message| format!("{path_name}:{}: {message}", index + 1))?;
        cameras.push(camera);
    }
    if cameras.is_empty() || cameras.len() > usize::from(MAX_BENCH_CAMERAS) {
        return Err(format!(
            "{path_name}: {} cameras; a bench path has 1 to {MAX_BENCH_CAMERAS}",
            cameras.len()
        ));
    }
    let mut section = vec![0u8; BENCH_HEADER_LEN as usize];
    section[0..2].copy_from_slice(&(cameras.len() as u16).to_le_bytes());
    for (x, y, angle) in cameras {
        section.extend(x.to_le_bytes());
        section.extend(y.to_le_bytes());
        section.extend(angle.to_le_bytes());
        section.extend([0, 0]);
    }
    section.extend(level_record(&level, layout, &map_name)?);
    Ok(section)
}

/// Lays sections out after the header and table, 16-byte aligned, and seals the checksum.
fn assemble(sections: &[([u8; 4], Vec<u8>)]) -> Vec<u8> {
    let table_end = HEADER_LEN as usize + sections.len() * ENTRY_LEN as usize;
    let mut pack = vec![0u8; table_end];
    for (i, (tag, data)) in sections.iter().enumerate() {
        pack.resize(pack.len().next_multiple_of(16), 0);
        let entry = HEADER_LEN as usize + i * ENTRY_LEN as usize;
        pack[entry..entry + 4].copy_from_slice(tag);
        let offset = pack.len() as u32;
        pack[entry + 4..entry + 8].copy_from_slice(&offset.to_le_bytes());
        pack[entry + 8..entry + 12].copy_from_slice(&(data.len() as u32).to_le_bytes());
        pack.extend_from_slice(data);
    }
    let total_len = pack.len() as u32;
    pack[0..4].copy_from_slice(&MAGIC);
    pack[4..6].copy_from_slice(&VERSION.to_le_bytes());
    pack[6..8].copy_from_slice(&(sections.len() as u16).to_le_bytes());
    pack[8..12].copy_from_slice(&total_len.to_le_bytes());
    let checksum = fnv1a(&pack[HEADER_LEN as usize..]);
    pack[12..16].copy_from_slice(&checksum.to_le_bytes());
    pack
}

/// The `WALL` section and where its special textures went: the lit textures, then the same
/// ones passed texel by texel through `shade` (the `SHAD` section's table).
fn wall_section(
    spec: &PackSpec,
    importer: &mut Importer,
    shade: &[u8; 256],
) -> Result<(Vec<u8>, WallLayout), String> {
    if spec.walls.is_empty() {
        return Err("a pack needs at least one wall texture".into());
    }
    if spec.walls.len() > usize::from(MAX_MAP_WALLS) {
        return Err(format!(
            "too many wall textures: {} (maps can name at most {MAX_MAP_WALLS}: 1-9, A-Z); the first extra one is {}",
            spec.walls.len(),
            spec.walls[usize::from(MAX_MAP_WALLS)].display()
        ));
    }
    let mut section = vec![0u8; WALL_HEADER_LEN as usize];
    for path in &spec.walls {
        section.extend(importer.import_file(path, ArtKind::Wall)?);
    }
    let mut count = spec.walls.len() as u16;
    let specials = [&spec.door, &spec.jamb, &spec.locked, &spec.exit];
    let mut indices = [NO_TEXTURE; 4];
    for (slot, path) in indices.iter_mut().zip(specials) {
        if let Some(path) = path {
            section.extend(importer.import_file(path, ArtKind::Wall)?);
            *slot = count;
            count += 1;
        }
    }
    section[0..2].copy_from_slice(&count.to_le_bytes());
    for (i, index) in indices.iter().enumerate() {
        section[2 + 2 * i..4 + 2 * i].copy_from_slice(&index.to_le_bytes());
    }
    // Each texture as lit, then shaded: the order of `WallColumnId`.
    let lit = section.split_off(WALL_HEADER_LEN as usize);
    for texture in lit.chunks(TEXTURE_BYTES as usize) {
        section.extend_from_slice(texture);
        section.extend(texture.iter().map(|&texel| shade[usize::from(texel)]));
    }
    debug_assert_eq!(section.len(), wall_section_len(count) as usize);
    let layout = WallLayout {
        level_walls: spec.walls.len(),
        exit: (indices[3] != NO_TEXTURE).then_some(indices[3]),
    };
    Ok((section, layout))
}

/// The `SPRT` section: the header with its tables, then each sprite's record
/// ([`sprite_record`]), each on a 16-byte boundary.
fn sprite_section(spec: &PackSpec, importer: &mut Importer) -> Result<Vec<u8>, String> {
    let total: usize = spec.sprites.iter().map(|set| set.frames.len()).sum();
    if total > usize::from(MAX_SPRITES) {
        return Err(format!(
            "too many sprites: {total} (a pack holds at most {MAX_SPRITES})"
        ));
    }
    let header_len = sprite_header_len(total as u16) as usize;
    let mut section = vec![0u8; header_len];
    section[0..2].copy_from_slice(&(total as u16).to_le_bytes());
    section[2..4].copy_from_slice(&(SpriteKind::COUNT as u16).to_le_bytes());
    let mut next = 0u16;
    for kind in SpriteKind::ALL {
        let mut sets = spec.sprites.iter().filter(|set| set.kind == kind);
        let frames = sets.next().map_or(&[][..], |set| set.frames.as_slice());
        if sets.next().is_some() {
            return Err(format!("sprite kind `{}` is given twice", kind.name()));
        }
        let entry = 4 + 4 * kind as usize;
        section[entry..entry + 2].copy_from_slice(&next.to_le_bytes());
        section[entry + 2..entry + 4].copy_from_slice(&(frames.len() as u16).to_le_bytes());
        for path in frames {
            let paragraph = u16::try_from(section.len() / 16)
                .map_err(|_| format!("too much sprite art: {total} sprites over 1 MiB"))?;
            let at = SPRITE_TABLE_AT as usize + 2 * usize::from(next);
            section[at..at + 2].copy_from_slice(&paragraph.to_le_bytes());
            section.extend(sprite_record(&importer.import_file(path, ArtKind::Sprite)?));
            next += 1;
        }
    }
    Ok(section)
}

/// One sprite's record of the `SPRT` section, from its 4096 texels (column-major, 255
/// transparent): the table of where each column's posts start, then each column's runs of
/// opaque texels ([`OpaqueRuns::of`]) as posts (first row, end row, texels) and the end
/// mark, then zeros up to a multiple of 16.
fn sprite_record(texels: &[u8]) -> Vec<u8> {
    debug_assert_eq!(texels.len(), TEXTURE_BYTES as usize);
    let mut record = vec![0u8; SPRITE_COLUMN_TABLE_LEN as usize];
    for (index, column) in texels.chunks_exact(TEXTURE_SIDE).enumerate() {
        let start = record.len() as u16;
        record[2 * index..2 * index + 2].copy_from_slice(&start.to_le_bytes());
        let column: &TexelColumn = column.try_into().expect("a whole column");
        for &[first, end] in OpaqueRuns::of(column).runs() {
            record.extend([first, end]);
            record.extend_from_slice(&column[usize::from(first)..usize::from(end)]);
        }
        record.push(END_OF_POSTS);
    }
    record.resize(record.len().next_multiple_of(16), 0);
    record
}

/// Whether a pixel of a font or icon sheet is set: anything but black.
fn is_ink(pixel: [u8; 4]) -> bool {
    pixel[..3] != [0, 0, 0]
}

/// Reads a 64x64 HUD sheet of `hud_dir`, as RGBA pixels row by row.
fn read_sheet(hud_dir: &Path, name: &str) -> Result<Vec<[u8; 4]>, String> {
    let path = hud_dir.join(name);
    let file = path.display().to_string();
    let bytes = std::fs::read(&path).map_err(|error| format!("{file}: cannot read: {error}"))?;
    let (width, height, pixels) = crate::import::decode_rgba(&bytes)
        .map_err(|error| format!("{file}: not a PNG file ({error})"))?;
    if (width, height) != (64, 64) {
        return Err(format!(
            "{file}: a HUD sheet must be 64x64 pixels, this one is {width}x{height}"
        ));
    }
    Ok(pixels)
}

/// The `HUD ` section (layout in `magic_rays::pack`): the font from the two font sheets, the
/// icons from the icon sheet (black becomes transparent), and the HUD's colours.
pub fn hud_section(hud_dir: &Path, importer: &mut Importer) -> Result<Vec<u8>, String> {
    let mut section = Vec::with_capacity(HUD_LEN as usize);
    for (sheet, name) in ["font_lo.png", "font_hi.png"].into_iter().enumerate() {
        let pixels = read_sheet(hud_dir, name)?;
        let glyphs = if sheet == 0 {
            font::GLYPHS_PER_SHEET
        } else {
            font::GLYPHS.len() - font::GLYPHS_PER_SHEET
        };
        for cell in 0..glyphs {
            let left = (cell % font::SHEET_COLUMNS) * font::CELL as usize;
            let top = (cell / font::SHEET_COLUMNS) * font::CELL as usize;
            for y in 0..usize::from(GLYPH_HEIGHT) {
                let mut row = 0u8;
                for x in 0..font::CELL as usize {
                    if is_ink(pixels[(top + y) * 64 + left + x]) {
                        row |= 0x80 >> x;
                    }
                }
                if row & GLYPH_UNUSED_BITS != 0 {
                    let character = 32 + sheet * font::GLYPHS_PER_SHEET + cell;
                    return Err(format!(
                        "{}: glyph {character} has pixels right of its first 5 columns",
                        hud_dir.join(name).display()
                    ));
                }
                section.push(row);
            }
        }
    }
    let pixels = read_sheet(hud_dir, "icons.png")?;
    for icon in Icon::ALL {
        let (left, top) = font::icon_origin(icon);
        for y in 0..i32::from(ICON_SIDE) {
            for x in 0..i32::from(ICON_SIDE) {
                let [r, g, b, alpha] = pixels[((top + y) * 64 + left + x) as usize];
                let opaque = alpha >= 128 && is_ink([r, g, b, alpha]);
                section.push(if opaque {
                    importer.index_of([r, g, b])
                } else {
                    ICON_TRANSPARENT
                });
            }
        }
    }
    section.extend(font::hud_colours().to_bytes());
    debug_assert_eq!(section.len(), HUD_LEN as usize);
    Ok(section)
}

/// Reads a demo file and checks it as the game will: a demo of this version, whole, of
/// one of the pack's `level_count` levels.
fn demo_section(path: &Path, level_count: usize) -> Result<Vec<u8>, String> {
    let name = path.display();
    let bytes = std::fs::read(path).map_err(|error| format!("{name}: cannot read: {error}"))?;
    let demo =
        Demo::open(bytes.as_slice()).map_err(|error| format!("{name}: {}", error.message()))?;
    if usize::from(demo.level()) > level_count {
        return Err(format!(
            "{name}: the demo plays level {}, but the pack has {level_count} levels",
            demo.level()
        ));
    }
    Ok(bytes)
}

/// Builds a pack from `spec`. Every error names the file it is about.
pub fn build_pack(spec: &PackSpec) -> Result<Vec<u8>, String> {
    let palette = game_palette();
    let mut importer = Importer::new(palette);
    let shade = shade_table(&palette, SHADE_PERCENT);
    let (walls, layout) = wall_section(spec, &mut importer, &shade)?;
    let sprites = sprite_section(spec, &mut importer)?;
    if spec.levels.is_empty() || spec.levels.len() > usize::from(MAX_LEVELS) {
        return Err(format!(
            "a pack holds 1 to {MAX_LEVELS} levels, not {}",
            spec.levels.len()
        ));
    }
    let mut records = Vec::new();
    for path in &spec.levels {
        let level = read_level(path, StartRule::Required)
            .map_err(|problems| describe_problems(path, &problems))?;
        records.push(level_record(&level, &layout, &path.display().to_string())?);
    }
    let mut levels = Vec::new();
    levels.extend((records.len() as u16).to_le_bytes());
    levels.extend([0, 0]);
    let mut offset = 4 + 4 * records.len();
    for record in &records {
        levels.extend((offset as u32).to_le_bytes());
        offset += record.len();
    }
    for record in records {
        levels.extend(record);
    }
    let mut sections = vec![
        (TAG_PALETTE, palette.concat()),
        (TAG_SHADE, shade.to_vec()),
        (TAG_WALLS, walls),
        (TAG_SPRITES, sprites),
        (TAG_LEVELS, levels),
    ];
    if let Some((map, path)) = &spec.bench {
        sections.push((TAG_BENCH, bench_section(map, path, &layout)?));
    }
    sections.push((
        TAG_HUD,
        hud_section(&assets_dir().join("hud"), &mut importer)?,
    ));
    if let Some(path) = &spec.demo {
        sections.push((TAG_DEMO, demo_section(path, spec.levels.len())?));
    }
    if spec.bench.is_some() {
        // The test scenes are drawn over the bench map: their hashes, as this very pack
        // renders them on the host (the section is not one they read), for the self-test.
        let hashes = crate::scene_hashes::host_scene_hashes(&assemble(&sections))?;
        let bytes = hashes
            .iter()
            .flat_map(|(_, hash)| hash.to_le_bytes())
            .collect();
        sections.push((TAG_SCENE_HASHES, bytes));
    }
    if !spec.music.is_empty() {
        sections.push((TAG_MUSIC, crate::music::music_section(&spec.music)?));
    }
    sections.push((TAG_DIGITISED, crate::effects::effects_section()));
    Ok(assemble(&sections))
}

/// Writes `bytes` to `path` through a temporary file in the same directory and a rename, so
/// `path` is either left as it was or holds all of `bytes`. The temporary file is removed on
/// any error.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), String> {
    let name = path.display();
    let file_name = path
        .file_name()
        .ok_or_else(|| format!("{name}: not a file name"))?;
    let mut temporary_name = std::ffi::OsString::from(".");
    temporary_name.push(file_name);
    temporary_name.push(format!(".{}.tmp", std::process::id()));
    let temporary = path.with_file_name(temporary_name);
    let result = std::fs::write(&temporary, bytes)
        .and_then(|()| std::fs::rename(&temporary, path))
        .map_err(|error| format!("{name}: cannot write: {error}"));
    if result.is_err() {
        // The temporary file may not exist (the write itself failed); either way it must go.
        let _ = std::fs::remove_file(&temporary);
    }
    result
}

/// Builds the pack of `spec` and writes it to `out` atomically: on any error `out` is left
/// as it was and no temporary file remains.
pub fn pack_to_file(spec: &PackSpec, out: &Path) -> Result<usize, String> {
    let bytes = build_pack(spec)?;
    write_atomically(out, &bytes)?;
    Ok(bytes.len())
}

/// Where `tools pack` writes by default: `target/dos/MAGICRAY.PAK` in the workspace.
pub fn default_pack_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("target")
        .join("dos")
        .join("MAGICRAY.PAK")
}

/// The arguments of `tools pack`.
#[derive(Debug, clap::Args)]
pub struct PackArgs {
    /// Where to write the pack [default: target/dos/MAGICRAY.PAK]
    #[arg(short, long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Level maps in playing order (.map, .txt, .tmj, .json) [default: the levels listed in
    /// tools/assets/levels/LEVELS]
    #[arg(value_name = "LEVEL")]
    pub levels: Vec<PathBuf>,
}

/// `tools pack [--out FILE] [LEVEL ...]`.
pub fn cli_pack(args: PackArgs) -> Result<(), String> {
    let PackArgs { out, levels } = args;
    let mut spec = default_spec()?;
    if !levels.is_empty() {
        spec.levels = levels;
    }
    let out = out.unwrap_or_else(default_pack_path);
    if let Some(directory) = out.parent().filter(|parent| !parent.as_os_str().is_empty()) {
        std::fs::create_dir_all(directory)
            .map_err(|error| format!("{}: cannot create: {error}", directory.display()))?;
    }
    let written = pack_to_file(&spec, &out)?;
    println!(
        "wrote {} ({written} bytes, {} levels)",
        out.display(),
        spec.levels.len()
    );
    Ok(())
}

/// The arguments of `tools check`.
#[derive(Debug, clap::Args)]
pub struct CheckArgs {
    /// Check each map as a scene, such as the bench map: no start is required
    #[arg(long)]
    pub scene: bool,
    /// The maps to check (.map, .txt, .tmj, .json)
    #[arg(value_name = "MAP", required = true)]
    pub maps: Vec<PathBuf>,
}

/// `tools check [--scene] MAP...`: every problem of every map, against the default wall
/// textures, each with its line and a caret (see [`describe_problems`]). A map must have a
/// start unless `--scene` says it is a scene (the bench map has none). A map without
/// problems may still get warnings (`file: warning: ...`, see [`level_checks::warnings`]),
/// which do not make the check fail; its `ok` line gives its size, things, enemies at each
/// difficulty (when it has any) and par (when it has one).
pub fn cli_check(args: CheckArgs) -> Result<(), String> {
    let rule = if args.scene {
        StartRule::Optional
    } else {
        StartRule::Required
    };
    let layout = WallLayout {
        level_walls: DEFAULT_WALLS.len(),
        exit: Some(DEFAULT_WALLS.len() as u16 + 3),
    };
    let mut problem_count = 0;
    for path in &args.maps {
        let file = path.display().to_string();
        let checked = read_level(path, rule)
            .map_err(|problems| (problems.len(), describe_problems(path, &problems)))
            .and_then(|level| match level_record(&level, &layout, &file) {
                Ok(_) => Ok(level),
                Err(message) => Err((1, message)),
            });
        match checked {
            Ok(level) => {
                let warnings = level_checks::warnings(&level);
                for warning in &warnings {
                    eprintln!("{file}: warning: {warning}");
                }
                let warning_count = match warnings.len() {
                    0 => "no warnings".to_owned(),
                    1 => "1 warning".to_owned(),
                    count => format!("{count} warnings"),
                };
                let enemies = level_checks::enemies_by_difficulty(&level);
                let enemy_counts = if enemies[3] == 0 {
                    String::new()
                } else {
                    let [easy, medium, hard, hardest] = enemies;
                    format!(", enemies {easy}/{medium}/{hard}/{hardest} from easy to hardest")
                };
                let par = if level.par_seconds == 0 {
                    String::new()
                } else {
                    format!(", par {}", textmap::par_text(level.par_seconds.into()))
                };
                println!(
                    "{file}: ok, `{}`, {}x{}, {} things{enemy_counts}{par}, {warning_count}",
                    level.name,
                    level.width,
                    level.height,
                    level.things.len()
                );
            }
            Err((count, message)) => {
                problem_count += count;
                eprintln!("{message}");
            }
        }
    }
    if problem_count == 0 {
        Ok(())
    } else {
        Err(format!("{problem_count} problem(s) found"))
    }
}
