//! Round trips: maps and art are packed by the tools, then read back with the game's own
//! loader (`magic_rays::pack`) over the bytes, and must come out as they went in.

mod common;

use magic_rays::map::Map;
use magic_rays::pack::{Pack, PackTextures, TEXTURE_BYTES};
use magic_rays::texture::TextureSource;
use magic_rays::things::{
    Difficulty, DoorOrientation, EnemyKind, Facing, Key, ObjectKind, PickupKind, SpriteKind, Thing,
    ThingKind,
};
use magic_rays_tools::packer::{build_pack, default_pack_bytes};
use magic_rays_tools::palette::{game_palette, shade_table};
use magic_rays_tools::textmap::wall_mark;

use common::{expected_texel, fixture, scratch, spec_with_art};

fn guard(x: u8, y: u8, facing: Facing, patrol: bool) -> Thing {
    enemy(x, y, EnemyKind::Guard, facing, patrol, Difficulty::Easy)
}

fn enemy(
    x: u8,
    y: u8,
    kind: EnemyKind,
    facing: Facing,
    patrol: bool,
    from_difficulty: Difficulty,
) -> Thing {
    Thing {
        x,
        y,
        kind: ThingKind::Enemy {
            kind,
            facing,
            patrol,
            from_difficulty,
        },
    }
}

fn door(x: u8, y: u8, orientation: DoorOrientation, lock: Option<Key>) -> Thing {
    Thing {
        x,
        y,
        kind: ThingKind::Door { orientation, lock },
    }
}

fn at(x: u8, y: u8, kind: ThingKind) -> Thing {
    Thing { x, y, kind }
}

fn things_of(pack: &Pack<&[u8]>, level: u16, count: u16) -> Vec<Thing> {
    (0..count).map(|i| pack.thing(level, i).unwrap()).collect()
}

#[test]
fn a_text_map_comes_back_cell_for_cell_with_its_things() {
    let dir = scratch("round_text");
    let spec = spec_with_art(&dir, vec![fixture("round.map")]);
    let bytes = build_pack(&spec).unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    assert_eq!(pack.level_count(), 1);
    let mut map = Map::empty(1, 1).unwrap();
    let info = pack.load_level(0, &mut map).unwrap();
    assert_eq!(info.name(), "Round Trip");
    assert!(info.has_start);
    assert_eq!(info.par_seconds, 125, "`par: 2:05`");
    assert_eq!((map.width(), map.height()), (8, 9));
    assert_eq!((map.floor, map.ceiling), (40, 200));
    assert_eq!((map.start.x, map.start.y, map.start.angle), (1, 1, 0));

    // Cells, straight from the fixture's text: walls by their marks, the push-wall as its
    // `pushwall: 7` texture, the exit as the exit texture (8 walls, then door, jamb, locked,
    // exit: index 11, cell value 12), everything else empty (the `mark:` characters are
    // none of the wall marks).
    let text = std::fs::read_to_string(fixture("round.map")).unwrap();
    let rows: Vec<&str> = text
        .lines()
        .filter(|line| !line.starts_with('#') && !line.contains(':'))
        .collect();
    for (y, row) in rows.iter().enumerate() {
        for (x, mark) in row.chars().enumerate() {
            let expected = match mark {
                '%' => 7,
                '*' => 12,
                _ => wall_mark(mark).unwrap_or(0),
            };
            assert_eq!(
                map.cell(x as i32, y as i32),
                Some(expected),
                "cell ({x}, {y})"
            );
        }
    }

    use DoorOrientation::{NorthSouth, WestEast};
    let expected = vec![
        at(2, 1, ThingKind::Pickup(PickupKind::Clip)),
        at(3, 1, ThingKind::Pickup(PickupKind::MachineGun)),
        at(4, 1, ThingKind::Pickup(PickupKind::ChainGun)),
        at(5, 1, ThingKind::Pickup(PickupKind::Food)),
        at(6, 1, ThingKind::Object(ObjectKind::Pillar)),
        door(0, 2, NorthSouth, None),
        door(2, 2, WestEast, None),
        door(3, 2, WestEast, Some(Key::Gold)),
        door(4, 2, NorthSouth, Some(Key::Gold)),
        door(5, 2, WestEast, Some(Key::Silver)),
        door(6, 2, NorthSouth, Some(Key::Silver)),
        at(2, 3, ThingKind::PushWall),
        at(3, 3, ThingKind::Object(ObjectKind::Lamp)),
        at(5, 3, ThingKind::Object(ObjectKind::Plant)),
        at(6, 3, ThingKind::Object(ObjectKind::Barrel)),
        at(2, 4, ThingKind::Object(ObjectKind::Table)),
        at(3, 4, ThingKind::Pickup(PickupKind::Treasure)),
        at(5, 4, ThingKind::Pickup(PickupKind::Chest)),
        at(6, 4, ThingKind::Pickup(PickupKind::Health)),
        at(1, 5, ThingKind::Pickup(PickupKind::KeyGold)),
        at(2, 5, ThingKind::Pickup(PickupKind::KeySilver)),
        guard(4, 5, Facing::North, false),
        guard(5, 5, Facing::East, false),
        guard(1, 6, Facing::South, false),
        guard(2, 6, Facing::West, false),
        guard(4, 6, Facing::North, true),
        guard(5, 6, Facing::East, true),
        guard(1, 7, Facing::South, true),
        guard(2, 7, Facing::West, true),
        enemy(
            4,
            7,
            EnemyKind::Elite,
            Facing::East,
            false,
            Difficulty::Medium,
        ),
        enemy(
            5,
            7,
            EnemyKind::Elite,
            Facing::South,
            true,
            Difficulty::Hard,
        ),
        enemy(
            6,
            7,
            EnemyKind::Guard,
            Facing::North,
            false,
            Difficulty::Hardest,
        ),
    ];
    assert_eq!(info.thing_count as usize, expected.len());
    assert_eq!(things_of(&pack, 0, info.thing_count), expected);
    assert!(pack.thing(0, info.thing_count).is_err());
}

#[test]
fn a_tiled_map_comes_back_with_its_walls_objects_and_properties() {
    let dir = scratch("round_tiled");
    let spec = spec_with_art(&dir, vec![fixture("round.map"), fixture("small.tmj")]);
    let bytes = build_pack(&spec).unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    assert_eq!(pack.level_count(), 2, "levels stay in the order given");
    let mut map = Map::empty(1, 1).unwrap();
    let info = pack.load_level(1, &mut map).unwrap();
    assert_eq!(info.name(), "Tiled Fixture");
    assert_eq!(map.floor, 12);
    assert_eq!(info.par_seconds, 90, "map property `par` = `1:30`");
    // Facing south: a quarter turn from east.
    assert_eq!((map.start.x, map.start.y, map.start.angle), (1, 3, 1024));
    let grid = ["33333", "3...3", "3.2.*", "3...3", "31113"];
    for (y, row) in grid.iter().enumerate() {
        for (x, mark) in row.chars().enumerate() {
            let expected = if mark == '*' {
                12
            } else {
                wall_mark(mark).unwrap_or(0)
            };
            assert_eq!(
                map.cell(x as i32, y as i32),
                Some(expected),
                "cell ({x}, {y})"
            );
        }
    }
    let expected = vec![
        guard(3, 1, Facing::West, true),
        door(2, 1, DoorOrientation::NorthSouth, Some(Key::Gold)),
        at(2, 2, ThingKind::PushWall),
        at(3, 3, ThingKind::Object(ObjectKind::Barrel)),
        enemy(
            1,
            1,
            EnemyKind::Elite,
            Facing::North,
            false,
            Difficulty::Hard,
        ),
        at(1, 2, ThingKind::Pickup(PickupKind::Clip)),
        at(3, 2, ThingKind::Pickup(PickupKind::Food)),
    ];
    assert_eq!(things_of(&pack, 1, info.thing_count), expected);
}

#[test]
fn textures_come_back_column_major_in_the_nearest_colours() {
    let dir = scratch("round_textures");
    let spec = spec_with_art(&dir, vec![fixture("round.map")]);
    let bytes = build_pack(&spec).unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();

    let palette = game_palette();
    let mut packed_palette = [0u8; 768];
    pack.palette(&mut packed_palette).unwrap();
    assert_eq!(packed_palette.as_slice(), palette.concat().as_slice());
    let mut shade = [0u8; 256];
    pack.shade_table(&mut shade).unwrap();
    assert_eq!(shade, shade_table(&palette, 70));

    let info = pack.wall_info().unwrap();
    assert_eq!(info.count, 12);
    assert_eq!(
        (info.door, info.jamb, info.locked, info.exit),
        (Some(8), Some(9), Some(10), Some(11))
    );
    let textures = PackTextures::new(&pack).unwrap();
    assert_eq!(textures.wall_count(), 12);
    let mut column = [0u8; 64];
    let mut shaded = [0u8; 64];
    for seed in 0..12 {
        for col in [0usize, 1, 31, 63] {
            textures.wall_column(seed as u16, col as u8, false, &mut column);
            textures.wall_column(seed as u16, col as u8, true, &mut shaded);
            for (row, (&texel, &dark)) in column.iter().zip(&shaded).enumerate() {
                let lit = expected_texel(seed, col, row, false);
                assert_eq!(texel, lit, "wall {seed}");
                // The shaded bank is the lit texture through the `SHAD` table, exactly.
                assert_eq!(dark, shade[usize::from(lit)], "shaded wall {seed}");
            }
        }
    }
    // An index past the end reads as texture 0, as `TextureSource` promises, in both banks.
    for dark in [false, true] {
        let mut first = [0u8; 64];
        textures.wall_column(0, 5, dark, &mut first);
        textures.wall_column(200, 5, dark, &mut column);
        assert_eq!(column, first);
    }

    assert_eq!(pack.sprite_count().unwrap(), 3);
    assert_eq!(pack.sprite_frames(SpriteKind::Pillar).unwrap(), (0, 1));
    assert_eq!(pack.sprite_frames(SpriteKind::Lamp).unwrap(), (1, 0));
    assert_eq!(pack.sprite_frames(SpriteKind::Guard).unwrap(), (1, 2));
    for (index, seed) in [(0u16, 20usize), (1, 21), (2, 22)] {
        for col in [0usize, 7, 8, 63] {
            pack.sprite_column(index, col as u8, &mut column).unwrap();
            for (row, &texel) in column.iter().enumerate() {
                assert_eq!(
                    texel,
                    expected_texel(seed, col, row, true),
                    "sprite {index}"
                );
            }
        }
    }
    assert!(pack.sprite_column(3, 0, &mut column).is_err());
}

#[test]
fn the_bench_scene_reads_as_it_is_with_exact_cameras() {
    let dir = scratch("round_bench");
    let mut spec = spec_with_art(&dir, vec![fixture("round.map")]);
    let assets = magic_rays_tools::packer::assets_dir().join("bench");
    spec.bench = Some((assets.join("bench.map"), assets.join("bench.path")));
    let bytes = build_pack(&spec).unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let mut map = Map::empty(1, 1).unwrap();
    let info = pack.load_bench_map(&mut map).unwrap();
    assert!(!info.has_start);
    let text = std::fs::read_to_string(assets.join("bench.map")).unwrap();
    let rows: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!((map.width(), map.height()), (24, 24));
    for (y, row) in rows.iter().enumerate() {
        for (x, mark) in row.chars().enumerate() {
            let expected = mark.to_digit(10).unwrap_or(0) as u8;
            assert_eq!(map.cell(x as i32, y as i32), Some(expected));
        }
    }
    // Every camera against a floating-point reading of the same text, which is exact to
    // far better than the rounding step for numbers with four decimals.
    let path = std::fs::read_to_string(assets.join("bench.path")).unwrap();
    let lines: Vec<&str> = path.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(pack.bench_camera_count().unwrap(), 256);
    assert_eq!(lines.len(), 256);
    for (frame, line) in lines.iter().enumerate() {
        let numbers: Vec<f64> = line
            .split_whitespace()
            .map(|n| n.parse().unwrap())
            .collect();
        let want_x = (numbers[0] * 65536.0).round() as i32;
        let want_y = (numbers[1] * 65536.0).round() as i32;
        let want_angle = ((numbers[2] * 4096.0 / 360.0).round() as i64).rem_euclid(4096) as u16;
        assert_eq!(
            pack.bench_camera(frame as u16).unwrap(),
            (want_x, want_y, want_angle),
            "frame {frame}: {line}"
        );
    }
    assert_eq!(
        pack.bench_camera(0).unwrap(),
        (12 * 65536 + 32768, 10 * 65536 + 32768, 0)
    );
    assert!(pack.bench_camera(256).is_err());
}

#[test]
fn the_default_pack_builds_reads_back_and_stays_small() {
    let bytes = default_pack_bytes().unwrap();
    // 130 sprites stored as their opaque runs make it about 250 KiB (raw they were 627);
    // the Sound Blaster's digitised effects add 18 KiB more.
    assert!(bytes.len() < 300 * 1024, "{} bytes", bytes.len());
    let pack = Pack::open(bytes.as_slice()).unwrap();
    assert!(pack.level_count() >= 2);
    let mut map = Map::empty(1, 1).unwrap();
    for level in 0..pack.level_count() {
        let info = pack.load_level(level, &mut map).unwrap();
        assert!(info.has_start);
        assert!(info.par_seconds > 0, "level {} has no par", level + 1);
        for i in 0..info.thing_count {
            pack.thing(level, i).unwrap();
        }
    }
    pack.load_bench_map(&mut map).unwrap();
    assert_eq!(pack.bench_camera_count().unwrap(), 256);
    assert_eq!(
        pack.sprite_frames(SpriteKind::Guard).unwrap().1,
        SpriteKind::Guard.frames()
    );
    assert_eq!(
        pack.section(*b"WALL").unwrap().len,
        16 + 2 * 12 * TEXTURE_BYTES,
        "8 walls, door, jamb, locked, exit; lit and shaded"
    );
}

#[test]
fn a_byte_order_mark_before_a_map_is_skipped_in_every_format() {
    use magic_rays_tools::packer::read_level;
    use magic_rays_tools::textmap::StartRule;
    let dir = scratch("round_byte_order_mark");
    let tileset = magic_rays_tools::packer::assets_dir()
        .join("levels")
        .join("walls.tsx");
    for name in ["round.map", "small.tmj", "small.tmx"] {
        let text = std::fs::read_to_string(fixture(name)).unwrap().replace(
            "../../assets/levels/walls.tsx",
            &tileset.display().to_string(),
        );
        let plain = dir.join("plain").join(name);
        let marked = dir.join("marked").join(name);
        for (path, prefix) in [(&plain, ""), (&marked, "\u{feff}")] {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(path, format!("{prefix}{text}")).unwrap();
        }
        assert_eq!(
            read_level(&marked, StartRule::Required),
            read_level(&plain, StartRule::Required),
            "{name}"
        );
        assert!(read_level(&plain, StartRule::Required).is_ok(), "{name}");
    }
}
