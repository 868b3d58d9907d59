//! Tiled's two map formats give one level: a TMX map (Tiled's default XML format, with an
//! external `.tsx` tileset) packs, loads in the game's own pack loader and renders exactly as
//! its JSON twin does, the fight's classes and properties (`elite`, `difficulty`, `clip`,
//! `food`, the map's `par`) included; and a map's problems name the map, in either format.

mod common;

use std::path::Path;
use std::process::Command;

use magic_rays::camera::Camera;
use magic_rays::map::Map;
use magic_rays::pack::Pack;
use magic_rays::things::Thing;
use magic_rays_tools::packer::{build_pack, read_level};
use magic_rays_tools::preview::{parse_camera, render_map_file};
use magic_rays_tools::textmap::{StartRule, describe};
use magic_rays_tools::tiled::parse_tmx;

use common::{fixture, scratch, spec_with_art};

/// What the game's loader makes of a one-level pack: the map, its name and its things.
fn load_only_level(bytes: &[u8]) -> (Map, String, Vec<Thing>) {
    let pack = Pack::open(bytes).unwrap();
    assert_eq!(pack.level_count(), 1);
    let mut map = Map::empty(1, 1).unwrap();
    let info = pack.load_level(0, &mut map).unwrap();
    let things = (0..info.thing_count)
        .map(|i| pack.thing(0, i).unwrap())
        .collect();
    (map, info.name().to_owned(), things)
}

/// Every cell of a map, row by row.
fn cells(map: &Map) -> Vec<Option<u8>> {
    (0..map.height() as i32)
        .flat_map(|y| (0..map.width() as i32).map(move |x| map.cell(x, y)))
        .collect()
}

fn pack_of(test: &str, level: &str) -> Vec<u8> {
    let dir = scratch(test);
    build_pack(&spec_with_art(&dir, vec![fixture(level)])).unwrap()
}

#[test]
fn a_tmx_map_packs_and_loads_exactly_as_its_tmj_twin() {
    let from_json = pack_of("tiled_twins_json", "small.tmj");
    let from_xml = pack_of("tiled_twins_xml", "small.tmx");
    let (json_map, json_name, json_things) = load_only_level(&from_json);
    let (xml_map, xml_name, xml_things) = load_only_level(&from_xml);
    assert_eq!(xml_name, json_name);
    assert_eq!(
        (xml_map.width(), xml_map.height()),
        (json_map.width(), json_map.height())
    );
    assert_eq!(cells(&xml_map), cells(&json_map));
    assert_eq!(
        (xml_map.start.x, xml_map.start.y, xml_map.start.angle),
        (json_map.start.x, json_map.start.y, json_map.start.angle)
    );
    assert_eq!(
        (xml_map.floor, xml_map.ceiling),
        (json_map.floor, json_map.ceiling)
    );
    assert_eq!(xml_things, json_things);
    // The twins are the whole fixture, not two empty levels that happen to agree.
    assert_eq!(json_name, "Tiled Fixture");
    assert_eq!(json_things.len(), 7);
    assert_eq!((json_map.start.x, json_map.start.y), (1, 3));
    // Nothing else in the packs differs either.
    assert!(from_xml == from_json, "the two packs differ");
}

#[test]
fn a_tmx_map_renders_exactly_as_its_tmj_twin() {
    // From the start, looking east past the push-wall to the locked door.
    let camera: Camera = parse_camera("1.5,3.5,340").unwrap();
    let from_json = render_map_file(&fixture("small.tmj"), &camera).unwrap();
    let from_xml = render_map_file(&fixture("small.tmx"), &camera).unwrap();
    assert!(from_xml.pixels == from_json.pixels, "the views differ");
    let first = from_json.pixels[0];
    assert!(
        from_json.pixels.iter().any(|&pixel| pixel != first),
        "a blank view proves nothing"
    );
}

#[test]
fn a_tmx_walls_layer_cut_short_is_refused_for_it() {
    // The `tiled` crate panics on such a layer's missing tiles; the reader must not.
    let text = std::fs::read_to_string(fixture("small.tmx")).unwrap();
    let short = text.replace("3,1,1,1,3\n", "3,1,1,1\n");
    assert_ne!(short, text);
    let path = fixture("short.tmx");
    let problems = parse_tmx(&short, &path, "short.tmx", StartRule::Required).unwrap_err();
    assert_eq!(
        describe(&problems, &short),
        "short.tmx: the `walls` layer holds fewer tiles than 5x5"
    );
}

#[test]
fn a_tmx_map_whose_tileset_is_missing_names_the_map_and_the_tileset() {
    let path = fixture("missing_tileset.tmx");
    let problems = read_level(&path, StartRule::Required).unwrap_err();
    let message = describe(&problems, "");
    let tileset = fixture("no_such_walls.tsx");
    assert!(
        message.starts_with(&format!(
            "{}: cannot read {}",
            path.display(),
            tileset.display()
        )),
        "{message}"
    );
    assert_eq!(problems.len(), 1, "{message}");
}

fn tools(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_tools"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn check_pack_and_render_take_a_tmx_map() {
    let dir = scratch("tiled_cli");
    let map = fixture("small.tmx").display().to_string();
    let output = tools(&["check", &map]);
    assert!(output.status.success(), "{output:?}");
    let pack = dir.join("tmx.pak");
    let output = tools(&["pack", "--out", &pack.display().to_string(), &map]);
    assert!(output.status.success(), "{output:?}");
    assert!(Pack::open(std::fs::read(&pack).unwrap().as_slice()).is_ok());
    let view = dir.join("view.png");
    let output = tools(&[
        "render",
        &map,
        "--at",
        "1.5,3.5,340",
        "-o",
        &view.display().to_string(),
    ]);
    assert!(output.status.success(), "{output:?}");
    assert!(Path::new(&view).exists());
}

/// The problems of the JSON fixture and of its TMX twin, each edited by its own `edit`.
fn twin_problems(
    edit_json: impl Fn(&str) -> String,
    edit_xml: impl Fn(&str) -> String,
) -> (String, String) {
    let json = std::fs::read_to_string(fixture("small.tmj")).unwrap();
    let xml = std::fs::read_to_string(fixture("small.tmx")).unwrap();
    let (json_edited, xml_edited) = (edit_json(&json), edit_xml(&xml));
    assert_ne!(json_edited, json, "the JSON edit changed nothing");
    assert_ne!(xml_edited, xml, "the TMX edit changed nothing");
    let from_json = magic_rays_tools::tiled::parse_json(&json_edited, "f.tmj", StartRule::Required)
        .unwrap_err();
    let from_xml = parse_tmx(
        &xml_edited,
        &fixture("small.tmx"),
        "f.tmx",
        StartRule::Required,
    )
    .unwrap_err();
    (describe(&from_json, ""), describe(&from_xml, ""))
}

#[test]
fn an_enemys_difficulty_must_be_one_of_the_four_in_either_format() {
    let (json, xml) = twin_problems(
        |text| text.replace("\"value\": \"hard\"", "\"value\": \"impossible\""),
        |text| {
            text.replace(
                "name=\"difficulty\" value=\"hard\"",
                "name=\"difficulty\" value=\"impossible\"",
            )
        },
    );
    let words = "object 7 (`elite`): `difficulty` must be easy, medium, hard or hardest, not \
                 `impossible`";
    assert_eq!(json, format!("f.tmj: {words}"));
    assert_eq!(xml, format!("f.tmx: {words}"));
}

#[test]
fn a_par_must_be_whole_five_seconds_up_to_twenty_one_fifteen_in_either_format() {
    let (json, xml) = twin_problems(
        |text| text.replace("\"value\": \"1:30\"", "\"value\": \"1:32\""),
        |text| {
            text.replace(
                "name=\"par\" type=\"int\" value=\"90\"",
                "name=\"par\" type=\"int\" value=\"92\"",
            )
        },
    );
    let words = "map property `par`: the par 1:32 is not a multiple of 5 seconds";
    assert_eq!(json, format!("f.tmj: {words}"));
    assert_eq!(xml, format!("f.tmx: {words}"));
    let (json, xml) = twin_problems(
        |text| text.replace("\"value\": \"1:30\"", "\"value\": \"21:20\""),
        |text| {
            text.replace(
                "name=\"par\" type=\"int\" value=\"90\"",
                "name=\"par\" type=\"int\" value=\"1280\"",
            )
        },
    );
    let words = "map property `par`: the par 21:20 is past 21:15, the longest a level holds";
    assert_eq!(json, format!("f.tmj: {words}"));
    assert_eq!(xml, format!("f.tmx: {words}"));
    let (json, xml) = twin_problems(
        |text| text.replace("\"value\": \"1:30\"", "\"value\": \"90 s\""),
        |text| {
            text.replace(
                "name=\"par\" type=\"int\" value=\"90\"",
                "name=\"par\" type=\"bool\" value=\"true\"",
            )
        },
    );
    assert_eq!(
        json,
        "f.tmj: map property `par`: a par is written M:SS, such as 1:30, not `90 s`"
    );
    assert_eq!(
        xml,
        "f.tmx: map property `par`: wants a string M:SS, such as 1:30, or an int of seconds"
    );
}

#[test]
fn a_pickup_of_the_fight_in_a_wall_is_refused_in_either_format() {
    // The clip moved from cell (1, 2) to the wall at (0, 2).
    let (json, xml) = twin_problems(
        |text| {
            text.replacen(
                "\"x\": 96,\n     \"y\": 160",
                "\"x\": 32,\n     \"y\": 160",
                1,
            )
        },
        |text| text.replace("class=\"clip\" x=\"96\"", "class=\"clip\" x=\"32\""),
    );
    let words = "object 8 (`clip`): must stand on an empty cell, cell (0, 2) is not";
    assert_eq!(json, format!("f.tmj: {words}"));
    assert_eq!(xml, format!("f.tmx: {words}"));
    for class in ["machine_gun", "chain_gun", "food"] {
        let (json, xml) = twin_problems(
            |text| {
                text.replace(
                    "\"type\": \"clip\",\n     \"x\": 96",
                    &format!("\"type\": \"{class}\",\n     \"x\": 32"),
                )
            },
            |text| {
                text.replace(
                    "class=\"clip\" x=\"96\"",
                    &format!("class=\"{class}\" x=\"32\""),
                )
            },
        );
        let words =
            format!("object 8 (`{class}`): must stand on an empty cell, cell (0, 2) is not");
        assert_eq!(json, format!("f.tmj: {words}"));
        assert_eq!(xml, format!("f.tmx: {words}"));
    }
}

#[test]
fn every_pickup_class_and_difficulty_of_the_fight_reads_alike_in_either_format() {
    use magic_rays::things::{Difficulty, PickupKind, ThingKind};
    let json = std::fs::read_to_string(fixture("small.tmj")).unwrap();
    let xml = std::fs::read_to_string(fixture("small.tmx")).unwrap();
    let both = |json: &str, xml: &str| {
        let from_json =
            magic_rays_tools::tiled::parse_json(json, "f.tmj", StartRule::Required).unwrap();
        let from_xml = parse_tmx(xml, &fixture("small.tmx"), "f.tmx", StartRule::Required).unwrap();
        assert_eq!(from_json, from_xml);
        from_json
    };
    let pickups = [
        ("clip", PickupKind::Clip),
        ("machine_gun", PickupKind::MachineGun),
        ("chain_gun", PickupKind::ChainGun),
        ("food", PickupKind::Food),
    ];
    for (class, kind) in pickups {
        let level = both(
            &json.replace("\"type\": \"clip\"", &format!("\"type\": \"{class}\"")),
            &xml.replace("class=\"clip\"", &format!("class=\"{class}\"")),
        );
        let at_clip = level
            .things
            .iter()
            .find(|thing| (thing.x, thing.y) == (1, 2));
        assert_eq!(
            at_clip.map(|thing| thing.kind),
            Some(ThingKind::Pickup(kind))
        );
    }
    let difficulties = [
        ("easy", Difficulty::Easy),
        ("medium", Difficulty::Medium),
        ("hard", Difficulty::Hard),
        ("hardest", Difficulty::Hardest),
    ];
    for (name, difficulty) in difficulties {
        let level = both(
            &json.replace("\"value\": \"hard\"", &format!("\"value\": \"{name}\"")),
            &xml.replace(
                "name=\"difficulty\" value=\"hard\"",
                &format!("name=\"difficulty\" value=\"{name}\""),
            ),
        );
        let elite = level
            .things
            .iter()
            .find(|thing| (thing.x, thing.y) == (1, 1));
        assert!(
            matches!(elite.map(|thing| thing.kind), Some(ThingKind::Enemy { from_difficulty, .. })
                if from_difficulty == difficulty),
            "{name}: {elite:?}"
        );
    }
    // Without the property an enemy appears at every difficulty.
    let level = both(
        &json.replace(
            "{\n       \"name\": \"difficulty\",\n       \"type\": \"string\",\n       \"value\": \"hard\"\n      },\n",
            "",
        ),
        &xml.replace("    <property name=\"difficulty\" value=\"hard\"/>\n", ""),
    );
    let elite = level
        .things
        .iter()
        .find(|thing| (thing.x, thing.y) == (1, 1));
    assert!(matches!(
        elite.map(|thing| thing.kind),
        Some(ThingKind::Enemy {
            from_difficulty: Difficulty::Easy,
            ..
        })
    ));
    assert_eq!(level.par_seconds, 90);
}
