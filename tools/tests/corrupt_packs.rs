//! Corrupted packs: whatever the bytes of a section say, the game's decoders answer with an
//! error or a value inside its bounds, and never panic. The checksum is re-sealed after each
//! corruption so the decoders themselves, not `Pack::open`, have to catch it.

mod common;

use magic_rays::hash::fnv1a;
use magic_rays::map::Map;
use magic_rays::pack::{Pack, PackError, PackTextures};
use magic_rays::texture::TextureSource;
use magic_rays::things::SpriteKind;
use magic_rays_tools::packer::build_pack;
use proptest::prelude::*;

use common::{fixture, scratch, spec_with_art};

/// The pack every test corrupts, built once: the tests share its scratch directory.
fn clean_pack() -> &'static Vec<u8> {
    static BYTES: std::sync::OnceLock<Vec<u8>> = std::sync::OnceLock::new();
    BYTES.get_or_init(pack_bytes)
}

fn pack_bytes() -> Vec<u8> {
    let dir = scratch("corrupt_packs");
    let mut spec = spec_with_art(&dir, vec![fixture("round.map"), fixture("small.tmj")]);
    let bench = magic_rays_tools::packer::assets_dir().join("bench");
    spec.bench = Some((bench.join("bench.map"), bench.join("bench.path")));
    build_pack(&spec).unwrap()
}

fn reseal(bytes: &mut [u8]) {
    let checksum = fnv1a(&bytes[16..]);
    bytes[12..16].copy_from_slice(&checksum.to_le_bytes());
}

/// Calls every decoder; every answer must be an error or lie inside the pack's own bounds.
fn exercise(bytes: &[u8]) {
    let Ok(pack) = Pack::open(bytes) else {
        return;
    };
    let mut map = Map::empty(1, 1).unwrap();
    let walls = pack.wall_info().map(|info| info.count).unwrap_or(0);
    for level in 0..pack.level_count().min(4) {
        if let Ok(info) = pack.load_level(level, &mut map) {
            for y in 0..map.height() as i32 {
                for x in 0..map.width() as i32 {
                    assert!(u16::from(map.cell(x, y).unwrap()) <= walls);
                }
            }
            for i in 0..info.thing_count.min(64) {
                if let Ok(thing) = pack.thing(level, i) {
                    assert!(usize::from(thing.x) < map.width());
                    assert!(usize::from(thing.y) < map.height());
                }
            }
        }
    }
    let _ = pack.load_bench_map(&mut map);
    for frame in [0, 1, 255, 256] {
        if let Ok((_, _, angle)) = pack.bench_camera(frame) {
            assert!(angle < 4096);
        }
    }
    if let Ok(textures) = PackTextures::new(&pack) {
        let mut column = [0u8; 64];
        for index in [0, 1, textures.wall_count(), u16::MAX] {
            textures.wall_column(index, 63, false, &mut column);
            textures.wall_column(index, 63, true, &mut column);
        }
    }
    let mut column = [0u8; 64];
    for kind in SpriteKind::ALL {
        if let Ok((first, frames)) = pack.sprite_frames(kind)
            && frames > 0
        {
            pack.sprite_column(first + frames - 1, 63, &mut column)
                .unwrap();
        }
    }
}

#[test]
fn a_clean_pack_passes_the_exercise() {
    let bytes = clean_pack();
    exercise(bytes);
    let pack = Pack::open(bytes.as_slice()).unwrap();
    assert_eq!(pack.level_count(), 2);
}

#[test]
fn a_wall_section_without_its_shaded_bank_is_refused() {
    let mut bytes = clean_pack().clone();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let count = pack.wall_info().unwrap().count;
    let index = pack
        .sections()
        .iter()
        .position(|section| section.tag == *b"WALL")
        .unwrap();
    // The table entry's length, cut to the lit bank alone: the layout of pack version 1.
    let len_at = 16 + 12 * index + 8;
    let lit_only = 16 + u32::from(count) * 4096;
    bytes[len_at..len_at + 4].copy_from_slice(&lit_only.to_le_bytes());
    reseal(&mut bytes);
    let pack = Pack::open(bytes.as_slice()).unwrap();
    assert_eq!(pack.wall_info(), Err(PackError::BadSection(*b"WALL")));
    assert!(PackTextures::new(&pack).is_err());
}

#[test]
fn a_bad_checksum_is_caught_at_open() {
    let mut bytes = clean_pack().clone();
    let last = bytes.len() - 1;
    bytes[last] ^= 1;
    assert!(matches!(
        Pack::open(bytes.as_slice()),
        Err(PackError::BadChecksum { .. })
    ));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn corrupted_sections_never_panic(
        // Positions are fractions of the section, so every section gets hit in every case.
        hits in proptest::collection::vec((0usize..6, 0u32..10_000, any::<u8>()), 1..6)
    ) {
        let mut bytes = clean_pack().clone();
        let pack = Pack::open(bytes.as_slice()).unwrap();
        let sections: Vec<_> = pack.sections().to_vec();
        for (section, fraction, value) in hits {
            let section = sections[section % sections.len()];
            // Headers matter most: half the hits land in a section's first 64 bytes.
            let span = if fraction % 2 == 0 { section.len.min(64) } else { section.len };
            let at = section.offset + fraction * span / 10_000;
            bytes[at as usize] = value;
        }
        reseal(&mut bytes);
        exercise(&bytes);
    }
}
