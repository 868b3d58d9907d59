//! Maps drawn in the Tiled editor, read from its JSON map format (`.tmj`, or `.json`).
//!
//! Designers who prefer painting to typing draw a level in Tiled
//! (<https://www.mapeditor.org>) and save it with "JSON map format". What this reader expects:
//!
//! - an orthogonal, finite map of at most 64x64 tiles, one tileset (embedded or external;
//!   only its `firstgid` matters here);
//! - a tile layer named `walls`, layer format CSV (a plain array of gids): gid 0 is an empty
//!   cell; tile id `n` of the tileset (gid `firstgid + n`) is wall texture `n + 1`, so the
//!   tileset's tiles are the walls in pack order (`tools/assets/levels/walls.tsj` is such a
//!   tileset, one image a tile). Flip flags are ignored;
//! - an object layer named `things`, whose objects have a class (Tiled 1.9+, `type` before)
//!   of `start`, `door`, `pushwall`, `exit` or a thing kind: `pillar`, `lamp`, `plant`,
//!   `barrel`, `table`, `treasure`, `chest`, `health`, `key_gold`, `key_silver`, `guard`.
//!   An object belongs to the cell under its centre (tile objects are anchored at their
//!   bottom-left, as Tiled draws them);
//! - custom properties: on `start` and `guard`, `facing` = `north`, `east`, `south` or `west`
//!   (default `east`); on `guard`, `patrol` = true or false; on `door`, `orientation` =
//!   `west-east` or `north-south` (required) and `lock` = `gold` or `silver` (optional);
//! - optional map properties `name` (string), `floor` and `ceiling` (palette indices).
//!
//! Doors, things and the start must stand on empty cells; a push-wall on a wall; an exit
//! replaces its cell with the exit switch. TMX (XML) files are refused with a hint to save
//! as JSON. Like [`crate::textmap`], the reader reports every problem it finds.

use serde_json::Value;

use magic_rays::map::MAX_SIDE;
use magic_rays::things::{
    DoorOrientation, EnemyKind, Facing, Key, ObjectKind, PickupKind, Thing, ThingKind,
};

use crate::textmap::{
    Cell, DEFAULT_CEILING, DEFAULT_FLOOR, Level, Problem, StartRule, check_name, name_from_file,
};

/// The bits of a gid that Tiled uses for flips and rotation.
const FLIP_FLAGS: u64 = 0xF000_0000;

/// The value of a custom property of an object or map, if set.
fn property<'a>(owner: &'a Value, name: &str) -> Option<&'a Value> {
    owner
        .get("properties")?
        .as_array()?
        .iter()
        .find(|entry| entry.get("name").and_then(Value::as_str) == Some(name))?
        .get("value")
}

/// The layer of `kind` (`tilelayer`, `objectgroup`) named `name`.
fn layer<'a>(map: &'a Value, kind: &str, name: &str) -> Option<&'a Value> {
    map.get("layers")?.as_array()?.iter().find(|layer| {
        layer.get("type").and_then(Value::as_str) == Some(kind)
            && layer.get("name").and_then(Value::as_str) == Some(name)
    })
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
        _ => return None,
    })
}

/// A map property that must be a palette index.
fn colour_property(map: &Value, name: &str, default: u8) -> Result<u8, String> {
    match property(map, name) {
        None => Ok(default),
        Some(value) => value
            .as_u64()
            .and_then(|index| u8::try_from(index).ok())
            .ok_or_else(|| format!("map property `{name}` must be a palette index 0..=255")),
    }
}

/// Reads the `walls` layer into cells.
fn read_walls(
    map: &Value,
    file: &str,
    problems: &mut Vec<Problem>,
) -> Option<(usize, usize, Vec<Cell>)> {
    let Some(walls) = layer(map, "tilelayer", "walls") else {
        problems.push(Problem::in_file(file, "no tile layer named `walls`"));
        return None;
    };
    let size = |key: &str| walls.get(key).and_then(Value::as_u64).unwrap_or(0) as usize;
    let (width, height) = (size("width"), size("height"));
    if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
        problems.push(Problem::in_file(
            file,
            format!("the map is {width}x{height} tiles; it must be 1x1 to {MAX_SIDE}x{MAX_SIDE}"),
        ));
        return None;
    }
    let Some(data) = walls.get("data").and_then(Value::as_array) else {
        problems.push(Problem::in_file(
            file,
            "the `walls` layer has no gid array (set its layer format to CSV)",
        ));
        return None;
    };
    if data.len() != width * height {
        problems.push(Problem::in_file(
            file,
            format!(
                "the `walls` layer holds {} tiles, not {width}x{height}",
                data.len()
            ),
        ));
        return None;
    }
    let firstgid = map
        .get("tilesets")
        .and_then(Value::as_array)
        .and_then(|sets| match sets.as_slice() {
            [only] => only.get("firstgid").and_then(Value::as_u64),
            _ => None,
        });
    let mut cells = Vec::with_capacity(data.len());
    for (i, gid) in data.iter().enumerate() {
        let gid = gid.as_u64().unwrap_or(u64::MAX) & !FLIP_FLAGS;
        let (x, y) = (i % width, i / width);
        if gid == 0 {
            cells.push(Cell::Empty);
            continue;
        }
        let Some(firstgid) = firstgid else {
            problems.push(Problem::in_file(
                file,
                "the map must use exactly one tileset (the wall textures)",
            ));
            return None;
        };
        match gid
            .checked_sub(firstgid)
            .and_then(|id| u8::try_from(id + 1).ok())
        {
            Some(texture) => cells.push(Cell::Wall(texture)),
            None => {
                problems.push(Problem::in_file(
                    file,
                    format!("cell ({x}, {y}) of `walls` has gid {gid}, outside the tileset"),
                ));
                cells.push(Cell::Empty);
            }
        }
    }
    Some((width, height, cells))
}

/// The cell under an object's centre, in tiles.
fn object_cell(object: &Value, tile_width: f64, tile_height: f64) -> Option<(i64, i64)> {
    let number = |key: &str| object.get(key).and_then(Value::as_f64).unwrap_or(0.0);
    let (x, y, width, height) = (number("x"), number("y"), number("width"), number("height"));
    // Tile objects are anchored at their bottom-left corner, others at their top-left.
    let top = if object.get("gid").is_some() {
        y - height
    } else {
        y
    };
    let centre_x = x + width / 2.0;
    let centre_y = top + height / 2.0;
    if !centre_x.is_finite() || !centre_y.is_finite() {
        return None;
    }
    Some((
        (centre_x / tile_width).floor() as i64,
        (centre_y / tile_height).floor() as i64,
    ))
}

/// Parses a Tiled JSON map. `file` is the name used in messages. Returns every problem found.
pub fn parse(text: &str, file: &str, rule: StartRule) -> Result<Level, Vec<Problem>> {
    let map: Value = serde_json::from_str(text).map_err(|error| {
        vec![Problem::in_file(
            file,
            format!("not a Tiled JSON map ({error})"),
        )]
    })?;
    let mut problems = Vec::new();
    if map.get("infinite").and_then(Value::as_bool) == Some(true) {
        problems.push(Problem::in_file(
            file,
            "infinite Tiled maps are not supported (uncheck Map > Infinite)",
        ));
    }
    let walls = read_walls(&map, file, &mut problems);
    let things_layer = layer(&map, "objectgroup", "things");
    if things_layer.is_none() {
        problems.push(Problem::in_file(file, "no object layer named `things`"));
    }
    let name = match property(&map, "name") {
        None => name_from_file(file),
        Some(value) => {
            let name = value.as_str().unwrap_or_default().to_owned();
            if let Err(message) = check_name(&name) {
                problems.push(Problem::in_file(
                    file,
                    format!("map property `name`: {message}"),
                ));
            }
            name
        }
    };
    let floor = colour_property(&map, "floor", DEFAULT_FLOOR)
        .map_err(|message| problems.push(Problem::in_file(file, message)))
        .unwrap_or(DEFAULT_FLOOR);
    let ceiling = colour_property(&map, "ceiling", DEFAULT_CEILING)
        .map_err(|message| problems.push(Problem::in_file(file, message)))
        .unwrap_or(DEFAULT_CEILING);
    let (Some((width, height, mut cells)), Some(things_layer)) = (walls, things_layer) else {
        return Err(problems);
    };
    let tile = |key: &str| {
        map.get(key)
            .and_then(Value::as_f64)
            .filter(|&size| size > 0.0)
            .unwrap_or(64.0)
    };
    let (tile_width, tile_height) = (tile("tilewidth"), tile("tileheight"));
    let mut start = None;
    let mut things = Vec::new();
    let mut occupied = vec![false; width * height];
    let objects = things_layer
        .get("objects")
        .and_then(Value::as_array)
        .map_or(&[][..], Vec::as_slice);
    for object in objects {
        let id = object.get("id").and_then(Value::as_u64).unwrap_or(0);
        let class = object
            .get("class")
            .or_else(|| object.get("type"))
            .and_then(Value::as_str)
            .unwrap_or("");
        let mut report = |message: String| {
            problems.push(Problem::in_file(
                file,
                format!("object {id} (`{class}`): {message}"),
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
        let text_property = |name: &str| property(object, name).and_then(Value::as_str);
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
            "guard" => {
                let Some(facing) = facing else {
                    report("`facing` must be north, east, south or west".into());
                    continue;
                };
                let patrol = property(object, "patrol")
                    .and_then(Value::as_bool)
                    .unwrap_or(false);
                Some(ThingKind::Enemy {
                    kind: EnemyKind::Guard,
                    facing,
                    patrol,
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
    })
}
