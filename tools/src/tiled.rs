//! Maps drawn in the Tiled editor, read from its XML map format (`.tmx`, Tiled's default) or
//! its JSON map format (`.tmj`, or `.json`).
//!
//! Designers who prefer painting to typing draw a level in Tiled
//! (<https://www.mapeditor.org>) and save it as it comes. What this reader expects:
//!
//! - an orthogonal, finite map of at most 64x64 tiles, one tileset, embedded or external
//!   (a `.tsx` beside a `.tmx`, resolved from the map's folder and, like the map, read only
//!   up to [`crate::map_input::MAX_MAP_BYTES`]; a JSON map's external tileset is not opened,
//!   as only its `firstgid` matters);
//! - a tile layer named `walls`: gid 0 is an empty cell; tile id `n` of the tileset (gid
//!   `firstgid + n`) is wall texture `n + 1`, so the tileset's tiles are the walls in pack
//!   order (`tools/assets/levels/walls.tsx` and `walls.tsj` are such a tileset, one image a
//!   tile). A TMX layer may be CSV or base64 (plain, zlib or gzip); a JSON layer must be CSV
//!   (a plain array of gids). Flip flags are ignored;
//! - an object layer named `things`, whose objects have a class (Tiled 1.9+, `type` before)
//!   of `start`, `door`, `pushwall`, `exit` or a thing kind: `pillar`, `lamp`, `plant`,
//!   `barrel`, `table`, `treasure`, `chest`, `health`, `key_gold`, `key_silver`, `clip`,
//!   `machine_gun`, `chain_gun`, `food`, or an enemy: `guard`, `elite`.
//!   An object belongs to the cell under its centre (tile objects are anchored at their
//!   bottom-left, as Tiled draws them);
//! - custom properties: on `start` and the enemies, `facing` = `north`, `east`, `south` or
//!   `west` (default `east`); on an enemy, `patrol` = true or false and `difficulty` =
//!   `easy`, `medium`, `hard` or `hardest`, the easiest difficulty it appears at (default
//!   `easy`: always); on `door`, `orientation` = `west-east` or `north-south` (required) and
//!   `lock` = `gold` or `silver` (optional);
//! - optional map properties `name` (string), `floor` and `ceiling` (palette indices: whole
//!   numbers 0..=255, of type int or float) and `par`, the par time: a string `M:SS` as the
//!   text map's `par:` has it, or an int of seconds (a multiple of 5, at most 21:15).
//!
//! Doors, things and the start must stand on empty cells; a push-wall on a wall; an exit
//! replaces its cell with the exit switch. Like [`crate::textmap`], the reader reports every
//! problem it finds.
//!
//! Both formats are read into one `TiledMap` (the JSON one through `serde`, in `json`; the
//! XML one through the Tiled project's own loader, the `tiled` crate, in `tmx`), and one set
//! of rules turns that into a [`Level`], so a map saved in either format packs the same.

mod json;
mod tmx;

use std::path::Path;

use magic_rays::map::MAX_SIDE;
use magic_rays::things::{
    Difficulty, DoorOrientation, EnemyKind, Facing, Key, ObjectKind, PickupKind, Thing, ThingKind,
};

use crate::textmap::{
    self, Cell, DEFAULT_CEILING, DEFAULT_FLOOR, Level, Problem, StartRule, check_name,
    name_from_file,
};

/// The tile size assumed when a map gives none (the size `walls.tsx` uses).
const DEFAULT_TILE_SIDE: f64 = 64.0;

/// Parses a Tiled JSON map. `file` is the name used in messages. Returns every problem found.
pub fn parse_json(text: &str, file: &str, rule: StartRule) -> Result<Level, Vec<Problem>> {
    let map = json::read(text).map_err(|message| vec![Problem::in_file(file, message)])?;
    level_from(&map, file, rule)
}

/// Parses a Tiled TMX map whose text is `text`; `path` is where it lies, from which its
/// external tilesets are found, and `file` the name used in messages. Returns every problem
/// found.
pub fn parse_tmx(
    text: &str,
    path: &Path,
    file: &str,
    rule: StartRule,
) -> Result<Level, Vec<Problem>> {
    let map = tmx::read(text, path).map_err(|message| vec![Problem::in_file(file, message)])?;
    level_from(&map, file, rule)
}

/// A Tiled map as either format describes it, before the game's rules apply.
#[derive(Clone, Debug, PartialEq)]
struct TiledMap {
    /// Whether the map is infinite (its layers then come in chunks).
    infinite: bool,
    /// The width of a tile in pixels (0 or less when the map does not say).
    tile_width: f64,
    /// The height of a tile in pixels (0 or less when the map does not say).
    tile_height: f64,
    /// The map's custom properties.
    properties: Vec<Property>,
    /// How many tilesets the map uses.
    tileset_count: usize,
    /// The tile layer named `walls`, if there is one.
    walls: Option<WallLayer>,
    /// The objects of the object layer named `things`, if there is one.
    things: Option<Vec<MapObject>>,
}

/// The `walls` tile layer.
#[derive(Clone, Debug, PartialEq)]
struct WallLayer {
    /// Width in tiles.
    width: u64,
    /// Height in tiles.
    height: u64,
    /// Its tiles.
    data: LayerData,
}

/// What a tile layer's data gives.
#[derive(Clone, Debug, PartialEq)]
enum LayerData {
    /// A list of tiles, row by row, north first (as many as the data holds).
    Tiles(Vec<LayerTile>),
    /// Fewer tiles than the layer's size (all the TMX reader can tell of such data).
    TooFew,
    /// No plain list of tiles: a JSON layer in base64, or a layer the reader did not look into.
    Unlisted,
}

/// One tile of a tile layer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum LayerTile {
    /// No tile: gid 0.
    Empty,
    /// Tile `id` of the map's tileset number `tileset`.
    Tile { tileset: usize, id: u64 },
    /// A gid that falls in none of the map's tilesets.
    Unresolved { gid: u64 },
}

/// An object of the `things` layer.
#[derive(Clone, Debug, PartialEq)]
struct MapObject {
    /// Its id in the map (0 when it has none).
    id: u64,
    /// Its class, or type before Tiled 1.9 (empty when it has none).
    class: String,
    /// Left edge, in pixels (the bottom-left corner for a tile object).
    x: f64,
    /// Top edge, in pixels (the bottom edge for a tile object).
    y: f64,
    /// Width in pixels.
    width: f64,
    /// Height in pixels.
    height: f64,
    /// Whether it is a tile object (drawn with a tile, anchored at its bottom-left).
    is_tile: bool,
    /// Its custom properties.
    properties: Vec<Property>,
}

/// A custom property of a map or an object.
#[derive(Clone, Debug, PartialEq)]
struct Property {
    name: String,
    value: PropertyValue,
}

/// A custom property's value, as far as the rules look at it.
#[derive(Clone, Debug, PartialEq)]
enum PropertyValue {
    Bool(bool),
    Int(i64),
    Float(f64),
    /// A string, file, or colour (`#aarrggbb`) property.
    Text(String),
    /// Any other kind of value (a class, a list).
    Other,
}

impl PropertyValue {
    fn as_text(&self) -> Option<&str> {
        match self {
            Self::Text(text) => Some(text),
            _ => None,
        }
    }
}

/// The value of the custom property `name`, if set.
fn property<'a>(properties: &'a [Property], name: &str) -> Option<&'a PropertyValue> {
    properties
        .iter()
        .find(|property| property.name == name)
        .map(|property| &property.value)
}

fn facing_named(name: &str) -> Option<Facing> {
    match name {
        "north" => Some(Facing::North),
        "east" => Some(Facing::East),
        "south" => Some(Facing::South),
        "west" => Some(Facing::West),
        _ => None,
    }
}

fn thing_named(class: &str) -> Option<ThingKind> {
    Some(match class {
        "pillar" => ThingKind::Object(ObjectKind::Pillar),
        "lamp" => ThingKind::Object(ObjectKind::Lamp),
        "plant" => ThingKind::Object(ObjectKind::Plant),
        "barrel" => ThingKind::Object(ObjectKind::Barrel),
        "table" => ThingKind::Object(ObjectKind::Table),
        "treasure" => ThingKind::Pickup(PickupKind::Treasure),
        "chest" => ThingKind::Pickup(PickupKind::Chest),
        "health" => ThingKind::Pickup(PickupKind::Health),
        "key_gold" => ThingKind::Pickup(PickupKind::KeyGold),
        "key_silver" => ThingKind::Pickup(PickupKind::KeySilver),
        "clip" => ThingKind::Pickup(PickupKind::Clip),
        "machine_gun" => ThingKind::Pickup(PickupKind::MachineGun),
        "chain_gun" => ThingKind::Pickup(PickupKind::ChainGun),
        "food" => ThingKind::Pickup(PickupKind::Food),
        _ => return None,
    })
}

fn difficulty_named(name: &str) -> Option<Difficulty> {
    match name {
        "easy" => Some(Difficulty::Easy),
        "medium" => Some(Difficulty::Medium),
        "hard" => Some(Difficulty::Hard),
        "hardest" => Some(Difficulty::Hardest),
        _ => None,
    }
}

/// The map property `par`: `M:SS` as a string, or whole seconds as an int; 0 when unset.
fn par_property(map: &TiledMap) -> Result<u16, String> {
    let in_words = |message: String| format!("map property `par`: {message}");
    match property(&map.properties, "par") {
        None => Ok(0),
        Some(PropertyValue::Text(text)) => textmap::parse_par(text).map_err(in_words),
        Some(&PropertyValue::Int(seconds)) => u64::try_from(seconds)
            .map_err(|_| format!("a par cannot be {seconds} seconds"))
            .and_then(textmap::check_par)
            .map_err(in_words),
        Some(_) => Err(in_words(
            "wants a string M:SS, such as 1:30, or an int of seconds".into(),
        )),
    }
}

/// A map property that must be a palette index.
fn colour_property(map: &TiledMap, name: &str, default: u8) -> Result<u8, String> {
    let index = match property(&map.properties, name) {
        None => return Ok(default),
        Some(&PropertyValue::Int(index)) => u8::try_from(index).ok(),
        // Tiled writes a whole float property as an integer in JSON, so a whole float is an
        // index in either format.
        Some(&PropertyValue::Float(index))
            if index.fract() == 0.0 && (0.0..=255.0).contains(&index) =>
        {
            Some(index as u8)
        }
        Some(_) => None,
    };
    index.ok_or_else(|| format!("map property `{name}` must be a palette index 0..=255"))
}

/// Reads the `walls` layer into cells.
fn read_walls(
    map: &TiledMap,
    file: &str,
    problems: &mut Vec<Problem>,
) -> Option<(usize, usize, Vec<Cell>)> {
    let Some(walls) = &map.walls else {
        problems.push(Problem::in_file(file, "no tile layer named `walls`"));
        return None;
    };
    let (width, height) = (walls.width, walls.height);
    let side = MAX_SIDE as u64;
    if width == 0 || height == 0 || width > side || height > side {
        problems.push(Problem::in_file(
            file,
            format!("the map is {width}x{height} tiles; it must be 1x1 to {MAX_SIDE}x{MAX_SIDE}"),
        ));
        return None;
    }
    let (width, height) = (width as usize, height as usize);
    let tiles = match &walls.data {
        LayerData::Tiles(tiles) if tiles.len() == width * height => tiles,
        LayerData::Tiles(tiles) => {
            problems.push(Problem::in_file(
                file,
                format!(
                    "the `walls` layer holds {} tiles, not {width}x{height}",
                    tiles.len()
                ),
            ));
            return None;
        }
        LayerData::TooFew => {
            problems.push(Problem::in_file(
                file,
                format!("the `walls` layer holds fewer tiles than {width}x{height}"),
            ));
            return None;
        }
        LayerData::Unlisted => {
            problems.push(Problem::in_file(
                file,
                "the `walls` layer has no gid array (set its layer format to CSV)",
            ));
            return None;
        }
    };
    let mut cells = Vec::with_capacity(tiles.len());
    for (i, &tile) in tiles.iter().enumerate() {
        let (x, y) = (i % width, i / width);
        if tile == LayerTile::Empty {
            cells.push(Cell::Empty);
            continue;
        }
        if map.tileset_count != 1 {
            problems.push(Problem::in_file(
                file,
                "the map must use exactly one tileset (the wall textures)",
            ));
            return None;
        }
        let texture = match tile {
            LayerTile::Tile { id, .. } => id.checked_add(1).and_then(|n| u8::try_from(n).ok()),
            _ => None,
        };
        match (texture, tile) {
            (Some(texture), _) => cells.push(Cell::Wall(texture)),
            (None, LayerTile::Unresolved { gid }) => {
                problems.push(Problem::in_file(
                    file,
                    format!("cell ({x}, {y}) of `walls` has gid {gid}, outside the tileset"),
                ));
                cells.push(Cell::Empty);
            }
            (None, _) => {
                problems.push(Problem::in_file(
                    file,
                    format!(
                        "cell ({x}, {y}) of `walls` has a tile past the first {} of the tileset \
                         (the wall textures)",
                        u8::MAX
                    ),
                ));
                cells.push(Cell::Empty);
            }
        }
    }
    Some((width, height, cells))
}

/// The cell under an object's centre, in tiles.
fn object_cell(object: &MapObject, tile_width: f64, tile_height: f64) -> Option<(i64, i64)> {
    // Tile objects are anchored at their bottom-left corner, others at their top-left.
    let top = if object.is_tile {
        object.y - object.height
    } else {
        object.y
    };
    let centre_x = object.x + object.width / 2.0;
    let centre_y = top + object.height / 2.0;
    if !centre_x.is_finite() || !centre_y.is_finite() {
        return None;
    }
    Some((
        (centre_x / tile_width).floor() as i64,
        (centre_y / tile_height).floor() as i64,
    ))
}

/// Applies the game's rules to a map read from either format.
fn level_from(map: &TiledMap, file: &str, rule: StartRule) -> Result<Level, Vec<Problem>> {
    let mut problems = Vec::new();
    let walls = if map.infinite {
        problems.push(Problem::in_file(
            file,
            "infinite Tiled maps are not supported (uncheck Map > Infinite)",
        ));
        None
    } else {
        read_walls(map, file, &mut problems)
    };
    if map.things.is_none() {
        problems.push(Problem::in_file(file, "no object layer named `things`"));
    }
    let name = match property(&map.properties, "name") {
        None => name_from_file(file),
        Some(value) => {
            let name = value.as_text().unwrap_or_default().to_owned();
            if let Err(message) = check_name(&name) {
                problems.push(Problem::in_file(
                    file,
                    format!("map property `name`: {message}"),
                ));
            }
            name
        }
    };
    let floor = colour_property(map, "floor", DEFAULT_FLOOR)
        .map_err(|message| problems.push(Problem::in_file(file, message)))
        .unwrap_or(DEFAULT_FLOOR);
    let ceiling = colour_property(map, "ceiling", DEFAULT_CEILING)
        .map_err(|message| problems.push(Problem::in_file(file, message)))
        .unwrap_or(DEFAULT_CEILING);
    let par_seconds = par_property(map)
        .map_err(|message| problems.push(Problem::in_file(file, message)))
        .unwrap_or(0);
    let (Some((width, height, mut cells)), Some(objects)) = (walls, &map.things) else {
        return Err(problems);
    };
    let tile_side = |side: f64| if side > 0.0 { side } else { DEFAULT_TILE_SIDE };
    let (tile_width, tile_height) = (tile_side(map.tile_width), tile_side(map.tile_height));
    let mut start = None;
    let mut things = Vec::new();
    let mut occupied = vec![false; width * height];
    for object in objects {
        let class = object.class.as_str();
        let mut report = |message: String| {
            problems.push(Problem::in_file(
                file,
                format!("object {} (`{class}`): {message}", object.id),
            ));
        };
        let Some((x, y)) = object_cell(object, tile_width, tile_height)
            .filter(|&(x, y)| x >= 0 && y >= 0 && (x as usize) < width && (y as usize) < height)
        else {
            report(format!("lies outside the {width}x{height} map"));
            continue;
        };
        let (x, y) = (x as usize, y as usize);
        let index = y * width + x;
        let text_property =
            |name: &str| property(&object.properties, name).and_then(PropertyValue::as_text);
        let facing = match text_property("facing") {
            None => Some(Facing::East),
            Some(name) => facing_named(name),
        };
        let kind = match class {
            "start" | "exit" => None,
            "pushwall" => Some(ThingKind::PushWall),
            "door" => {
                let orientation = match text_property("orientation") {
                    Some("west-east") => DoorOrientation::WestEast,
                    Some("north-south") => DoorOrientation::NorthSouth,
                    _ => {
                        report("needs `orientation` = `west-east` or `north-south`".into());
                        continue;
                    }
                };
                let lock = match text_property("lock") {
                    None | Some("") => None,
                    Some("gold") => Some(Key::Gold),
                    Some("silver") => Some(Key::Silver),
                    Some(other) => {
                        report(format!("`lock` must be `gold` or `silver`, not `{other}`"));
                        continue;
                    }
                };
                Some(ThingKind::Door { orientation, lock })
            }
            "guard" | "elite" => {
                let Some(facing) = facing else {
                    report("`facing` must be north, east, south or west".into());
                    continue;
                };
                let patrol =
                    property(&object.properties, "patrol") == Some(&PropertyValue::Bool(true));
                let from_difficulty = match text_property("difficulty") {
                    None | Some("") => Difficulty::Easy,
                    Some(name) => match difficulty_named(name) {
                        Some(difficulty) => difficulty,
                        None => {
                            report(format!(
                                "`difficulty` must be easy, medium, hard or hardest, not \
                                 `{name}`"
                            ));
                            continue;
                        }
                    },
                };
                let kind = if class == "elite" {
                    EnemyKind::Elite
                } else {
                    EnemyKind::Guard
                };
                Some(ThingKind::Enemy {
                    kind,
                    facing,
                    patrol,
                    from_difficulty,
                })
            }
            other => match thing_named(other) {
                Some(kind) => Some(kind),
                None => {
                    report("unknown class (see the tools' Tiled documentation)".into());
                    continue;
                }
            },
        };
        let needs_wall = class == "pushwall";
        let is_wall = cells[index] != Cell::Empty;
        if class != "exit" && needs_wall != is_wall {
            let needs = if needs_wall {
                "a wall"
            } else {
                "an empty cell"
            };
            report(format!("must stand on {needs}, cell ({x}, {y}) is not"));
            continue;
        }
        if occupied[index] {
            report(format!("cell ({x}, {y}) already holds another object"));
            continue;
        }
        occupied[index] = true;
        let (cell_x, cell_y) = (x as u8, y as u8);
        match (class, kind) {
            ("start", _) => {
                let Some(facing) = facing else {
                    report("`facing` must be north, east, south or west".into());
                    continue;
                };
                if start.is_some() {
                    report("a second start".into());
                    continue;
                }
                start = Some((cell_x, cell_y, facing));
            }
            ("exit", _) => cells[index] = Cell::Exit,
            (_, Some(kind)) => things.push(Thing {
                x: cell_x,
                y: cell_y,
                kind,
            }),
            (_, None) => {}
        }
    }
    if start.is_none() && rule == StartRule::Required {
        problems.push(Problem::in_file(
            file,
            "the map has no start (an object of class `start` in `things`)",
        ));
    }
    if !problems.is_empty() {
        return Err(problems);
    }
    Ok(Level {
        name,
        width,
        height,
        cells,
        floor,
        ceiling,
        start,
        things,
        par_seconds,
    })
}
