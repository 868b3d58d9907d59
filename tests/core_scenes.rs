//! The named scenes: their maps are built as written, bench scenes copy the bench map, and
//! `Map::reset` (which the scenes use to avoid a 4 KiB temporary) behaves like `Map::empty`.

use magic_rays::map::{Map, MapError, Start};
use magic_rays::scenes::{self, Layout, SCENES};

/// A small stand-in for the bench map, with its own colours.
fn bench_stand_in() -> Map {
    let mut map = Map::from_cells(3, 2, &[1, 2, 3, 0, 5, 0]).unwrap();
    map.floor = 17;
    map.ceiling = 29;
    map
}

#[test]
fn scene_names_are_unique_and_found() {
    for (i, scene) in SCENES.iter().enumerate() {
        assert!(SCENES[..i].iter().all(|other| other.name != scene.name));
        assert_eq!(scenes::find(scene.name), Some(scene));
    }
    assert_eq!(scenes::find("no_such_scene"), None);
}

#[test]
fn inline_scenes_build_the_map_they_spell_out() {
    let bench = bench_stand_in();
    let mut map = Map::empty(64, 64).unwrap();
    for scene in SCENES {
        let Layout::Inline(rows) = scene.layout else {
            continue;
        };
        let camera = scene.setup(&bench, &mut map);
        assert_eq!(camera, scene.camera);
        assert_eq!(
            (map.width(), map.height()),
            (rows[0].len(), rows.len()),
            "{}",
            scene.name
        );
        for (y, row) in rows.iter().enumerate() {
            let expected: Vec<u8> = row
                .iter()
                .map(|&c| if c.is_ascii_digit() { c - b'0' } else { 0 })
                .collect();
            assert_eq!(map.row(y), expected.as_slice(), "{} row {y}", scene.name);
        }
        assert_eq!(
            (map.floor, map.ceiling),
            (17, 29),
            "{}: the bench's colours",
            scene.name
        );
        let start = map.start;
        assert_eq!(
            (i32::from(start.x), i32::from(start.y), start.angle),
            (camera.x.floor(), camera.y.floor(), camera.angle)
        );
        // The camera stands in an empty cell of the map.
        assert_eq!(
            map.cell(camera.x.floor(), camera.y.floor()),
            Some(0),
            "{}",
            scene.name
        );
    }
}

#[test]
fn bench_scenes_copy_the_bench_map() {
    let bench = bench_stand_in();
    let mut map = Map::empty(64, 64).unwrap();
    for scene in SCENES
        .iter()
        .filter(|s| matches!(s.layout, Layout::Bench { .. }))
    {
        scene.setup(&bench, &mut map);
        assert_eq!((map.width(), map.height()), (3, 2));
        assert_eq!(map.row(0), bench.row(0));
        assert_eq!(map.row(1), bench.row(1));
        assert_eq!((map.floor, map.ceiling), (17, 29));
    }
}

#[test]
fn reset_is_empty_in_place() {
    let mut map = bench_stand_in();
    map.start = Start {
        x: 1,
        y: 1,
        angle: 7,
    };
    assert_eq!(map.reset(0, 3), Err(MapError::BadSize));
    assert_eq!(map.reset(3, 65), Err(MapError::BadSize));
    assert_eq!(
        map,
        bench_stand_in_with_start(),
        "a refused reset changes nothing"
    );
    map.reset(5, 4).unwrap();
    assert_eq!(map, Map::empty(5, 4).unwrap());
}

fn bench_stand_in_with_start() -> Map {
    let mut map = bench_stand_in();
    map.start = Start {
        x: 1,
        y: 1,
        angle: 7,
    };
    map
}
