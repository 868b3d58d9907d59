//! Tiled's JSON map format (`.tmj`), read through `serde` into a [`TiledMap`].
//!
//! Only the fields the rules look at are declared; everything else Tiled writes is ignored.
//! A field of the wrong kind makes the whole file "not a Tiled JSON map", with `serde_json`'s
//! line and column. The format's reference: <https://doc.mapeditor.org/en/stable/reference/json-map-format/>.

use serde::Deserialize;
use serde::de::IgnoredAny;

use super::{LayerData, LayerTile, MapObject, Property, PropertyValue, TiledMap, WallLayer};

/// The bits of a gid that Tiled uses for flips and rotation.
const FLIP_FLAGS: u64 = 0xF000_0000;

/// A map, as far as the reader needs it.
#[derive(Deserialize)]
struct JsonMap {
    #[serde(default)]
    infinite: bool,
    #[serde(default)]
    tilewidth: f64,
    #[serde(default)]
    tileheight: f64,
    #[serde(default)]
    properties: Vec<JsonProperty>,
    #[serde(default)]
    tilesets: Vec<JsonTileset>,
    #[serde(default)]
    layers: Vec<JsonLayer>,
}

/// A tileset reference: embedded or external, only its first gid matters.
#[derive(Deserialize)]
struct JsonTileset {
    firstgid: u64,
}

/// A top-level layer, told apart by its `type`.
#[derive(Deserialize)]
#[serde(tag = "type")]
enum JsonLayer {
    #[serde(rename = "tilelayer")]
    Tiles {
        #[serde(default)]
        name: String,
        #[serde(default)]
        width: u64,
        #[serde(default)]
        height: u64,
        data: Option<JsonTileData>,
    },
    #[serde(rename = "objectgroup")]
    Objects {
        #[serde(default)]
        name: String,
        #[serde(default)]
        objects: Vec<JsonObject>,
    },
    /// Image layers and groups: never the game's layers.
    #[serde(other)]
    Other,
}

/// A tile layer's data: an array of gids (layer format CSV) or an encoded string (base64).
#[derive(Deserialize)]
#[serde(untagged)]
enum JsonTileData {
    Gids(Vec<u64>),
    Encoded(IgnoredAny),
}

/// An object of an object layer.
#[derive(Deserialize)]
struct JsonObject {
    #[serde(default)]
    id: u64,
    /// The class, as Tiled 1.9 wrote it.
    class: Option<String>,
    /// The class, as Tiled before 1.9 (and again since 1.10) writes it.
    #[serde(rename = "type")]
    old_class: Option<String>,
    #[serde(default)]
    x: f64,
    #[serde(default)]
    y: f64,
    #[serde(default)]
    width: f64,
    #[serde(default)]
    height: f64,
    /// Set on tile objects only.
    gid: Option<u64>,
    #[serde(default)]
    properties: Vec<JsonProperty>,
}

/// A custom property: its name and value (the value's `type` is not needed).
#[derive(Deserialize)]
struct JsonProperty {
    name: String,
    value: JsonValue,
}

/// A property value of any kind.
#[derive(Deserialize)]
#[serde(untagged)]
enum JsonValue {
    Bool(bool),
    Int(i64),
    Float(f64),
    Text(String),
    Other(IgnoredAny),
}

fn properties(properties: Vec<JsonProperty>) -> Vec<Property> {
    properties
        .into_iter()
        .map(|property| Property {
            name: property.name,
            value: match property.value {
                JsonValue::Bool(value) => PropertyValue::Bool(value),
                JsonValue::Int(value) => PropertyValue::Int(value),
                JsonValue::Float(value) => PropertyValue::Float(value),
                JsonValue::Text(value) => PropertyValue::Text(value),
                JsonValue::Other(_) => PropertyValue::Other,
            },
        })
        .collect()
}

/// The tile a gid names, given the first gids of the map's tilesets (in the map's order,
/// which is ascending): the last tileset starting at or before it holds it.
fn layer_tile(gid: u64, first_gids: &[u64]) -> LayerTile {
    let gid = gid & !FLIP_FLAGS;
    if gid == 0 {
        return LayerTile::Empty;
    }
    match first_gids
        .iter()
        .enumerate()
        .rev()
        .find(|&(_, &first)| first <= gid)
    {
        Some((tileset, &first)) => LayerTile::Tile {
            tileset,
            id: gid - first,
        },
        None => LayerTile::Unresolved { gid },
    }
}

/// Reads a JSON map, or says why it is not one.
pub(super) fn read(text: &str) -> Result<TiledMap, String> {
    let map: JsonMap =
        serde_json::from_str(text).map_err(|error| format!("not a Tiled JSON map ({error})"))?;
    let first_gids: Vec<u64> = map.tilesets.iter().map(|set| set.firstgid).collect();
    let mut walls = None;
    let mut things = None;
    for layer in map.layers {
        match layer {
            JsonLayer::Tiles {
                name,
                width,
                height,
                data,
            } if name == "walls" && walls.is_none() => {
                let data = match data {
                    Some(JsonTileData::Gids(gids)) => LayerData::Tiles(
                        gids.into_iter()
                            .map(|gid| layer_tile(gid, &first_gids))
                            .collect(),
                    ),
                    Some(JsonTileData::Encoded(_)) | None => LayerData::Unlisted,
                };
                walls = Some(WallLayer {
                    width,
                    height,
                    data,
                });
            }
            JsonLayer::Objects { name, objects } if name == "things" && things.is_none() => {
                things = Some(
                    objects
                        .into_iter()
                        .map(|object| MapObject {
                            id: object.id,
                            class: object.class.or(object.old_class).unwrap_or_default(),
                            x: object.x,
                            y: object.y,
                            width: object.width,
                            height: object.height,
                            is_tile: object.gid.is_some(),
                            properties: properties(object.properties),
                        })
                        .collect(),
                );
            }
            _ => {}
        }
    }
    Ok(TiledMap {
        infinite: map.infinite,
        tile_width: map.tilewidth,
        tile_height: map.tileheight,
        properties: properties(map.properties),
        tileset_count: first_gids.len(),
        walls,
        things,
    })
}
