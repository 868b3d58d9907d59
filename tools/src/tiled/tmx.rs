//! Tiled's XML map format (`.tmx`, with `.tsx` tilesets), read through the Tiled project's
//! own Rust loader, the `tiled` crate, into a [`TiledMap`].
//!
//! The map's text comes from the caller (who has read it already); the loader asks for
//! everything else it refers to, external tilesets and object templates, by path relative
//! to the map's folder, and those are read from disk. The format's reference:
//! <https://doc.mapeditor.org/en/stable/reference/tmx-map-format/>.

use std::cell::Cell;
use std::io::Cursor;
use std::panic::AssertUnwindSafe;
use std::path::Path;
use std::sync::Once;

use magic_rays::map::MAX_SIDE;
use tiled::{FiniteTileLayer, LayerType, Loader, ObjectShape, TileLayer};

use super::{LayerData, LayerTile, MapObject, Property, PropertyValue, TiledMap, WallLayer};
use crate::map_input;

fn properties(properties: &tiled::Properties) -> Vec<Property> {
    properties
        .iter()
        .map(|(name, value)| Property {
            name: name.clone(),
            value: match value {
                tiled::PropertyValue::BoolValue(value) => PropertyValue::Bool(*value),
                tiled::PropertyValue::IntValue(value) => PropertyValue::Int(i64::from(*value)),
                tiled::PropertyValue::ObjectValue(id) => PropertyValue::Int(i64::from(*id)),
                tiled::PropertyValue::FloatValue(value) => PropertyValue::Float(f64::from(*value)),
                tiled::PropertyValue::StringValue(text) | tiled::PropertyValue::FileValue(text) => {
                    PropertyValue::Text(text.clone())
                }
                // As the JSON format writes a colour.
                tiled::PropertyValue::ColorValue(colour) => PropertyValue::Text(format!(
                    "#{:02x}{:02x}{:02x}{:02x}",
                    colour.alpha, colour.red, colour.green, colour.blue
                )),
                _ => PropertyValue::Other,
            },
        })
        .collect()
}

/// The width and height an object's shape gives it (points and lines have none).
fn shape_size(shape: &ObjectShape) -> (f64, f64) {
    match shape {
        ObjectShape::Rect { width, height }
        | ObjectShape::Ellipse { width, height }
        | ObjectShape::Capsule { width, height }
        | ObjectShape::Text { width, height, .. } => (f64::from(*width), f64::from(*height)),
        _ => (0.0, 0.0),
    }
}

thread_local! {
    /// Whether this thread is inside [`holds_every_tile`]'s probe, whose panic is expected.
    static PROBING: Cell<bool> = const { Cell::new(false) };
}

/// Whether a finite layer's data holds all its `width * height` tiles.
///
/// The `tiled` crate (0.16) keeps a layer's tiles as its data gave them and indexes into them
/// unchecked, so a layer whose data is cut short panics on its last tile; nothing public
/// tells the number of tiles. So the last tile is probed under `catch_unwind`, with the panic
/// hook told to stay quiet for that one expected panic (any other panic is reported as
/// before).
fn holds_every_tile(layer: &FiniteTileLayer, width: u32, height: u32) -> bool {
    static QUIET_PROBES: Once = Once::new();
    QUIET_PROBES.call_once(|| {
        let report = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !PROBING.with(Cell::get) {
                report(info);
            }
        }));
    });
    let (last_x, last_y) = (width as i32 - 1, height as i32 - 1);
    PROBING.with(|probing| probing.set(true));
    let probe = std::panic::catch_unwind(AssertUnwindSafe(|| {
        layer.get_tile_data(last_x, last_y).copied()
    }));
    PROBING.with(|probing| probing.set(false));
    probe.is_ok()
}

/// The `walls` layer's size and tiles; an infinite layer has no size of its own.
fn wall_layer(layer: &TileLayer) -> WallLayer {
    let TileLayer::Finite(layer) = layer else {
        return WallLayer {
            width: 0,
            height: 0,
            data: LayerData::Unlisted,
        };
    };
    let (width, height) = (layer.width(), layer.height());
    let side = MAX_SIDE as u32;
    // A layer too big (or too small) for the game is refused on its size; its tiles are not
    // looked at.
    let fits = (1..=side).contains(&width) && (1..=side).contains(&height);
    let data = if !fits {
        LayerData::Unlisted
    } else if !holds_every_tile(layer, width, height) {
        LayerData::TooFew
    } else {
        LayerData::Tiles(
            (0..height)
                .flat_map(|y| (0..width).map(move |x| (x, y)))
                .map(|(x, y)| match layer.get_tile_data(x as i32, y as i32) {
                    None => LayerTile::Empty,
                    Some(tile) => LayerTile::Tile {
                        tileset: tile.tileset_index(),
                        id: u64::from(tile.id()),
                    },
                })
                .collect(),
        )
    };
    WallLayer {
        width: u64::from(width),
        height: u64::from(height),
        data,
    }
}

/// Reads a TMX map whose text is `text` and which lies at `path`, or says why it cannot.
pub(super) fn read(text: &str, path: &Path) -> Result<TiledMap, String> {
    let map_bytes = text.as_bytes();
    let mut loader = Loader::with_reader(|wanted: &Path| {
        if wanted == path {
            Ok(Cursor::new(map_bytes.to_vec()))
        } else {
            map_input::read_bytes(wanted).map(Cursor::new)
        }
    });
    let map = loader.load_tmx_map(path).map_err(|error| match error {
        tiled::Error::ResourceLoadingError { path, err } => {
            format!("cannot read {} ({err}), which the map uses", path.display())
        }
        other => format!("not a Tiled TMX map ({other})"),
    })?;
    let mut walls = None;
    let mut things = None;
    for layer in map.layers() {
        match layer.layer_type() {
            LayerType::Tiles(tiles) if layer.name == "walls" && walls.is_none() => {
                walls = Some(wall_layer(&tiles));
            }
            LayerType::Objects(objects) if layer.name == "things" && things.is_none() => {
                things = Some(
                    objects
                        .objects()
                        .map(|object| {
                            let (width, height) = shape_size(&object.shape);
                            MapObject {
                                id: u64::from(object.id()),
                                class: object.user_type.clone(),
                                x: f64::from(object.x),
                                y: f64::from(object.y),
                                width,
                                height,
                                is_tile: object.tile_data().is_some(),
                                properties: properties(&object.properties),
                            }
                        })
                        .collect(),
                );
            }
            _ => {}
        }
    }
    Ok(TiledMap {
        infinite: map.infinite(),
        tile_width: f64::from(map.tile_width),
        tile_height: f64::from(map.tile_height),
        properties: properties(&map.properties),
        tileset_count: map.tilesets().len(),
        walls,
        things,
    })
}
