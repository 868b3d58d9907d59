//! Corrupted packs: whatever the bytes of a section say, the game's decoders answer with an
//! error or a value inside its bounds, and never panic. The checksum is re-sealed after each
//! corruption so the decoders themselves, not `Pack::open`, have to catch it.

mod common;

use magic_rays::hash::fnv1a;
use magic_rays::map::Map;
use magic_rays::pack::{END_OF_POSTS, Pack, PackError, PackTextures, SPRITE_TABLE_AT, TAG_SPRITES};
use magic_rays::texture::{OpaqueRuns, SpriteSource, TRANSPARENT, TextureSource};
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
        let count = textures.sprite_count();
        let mut runs = OpaqueRuns::NONE;
        for index in [0, 1, count.saturating_sub(1), count, u16::MAX] {
            for texel_column in [0, 63, 64, 255] {
                textures.sprite_column_runs(index, texel_column, &mut column, &mut runs);
                let mut lowest_first = 0;
                for &[first, end] in runs.runs() {
                    assert!(first >= lowest_first && first < end && end <= 64);
                    lowest_first = end + 1;
                }
            }
        }
    }
    // Once the whole section checks, every frame a kind names reads.
    let whole = pack.check_sprites().is_ok();
    let mut column = [0u8; 64];
    for kind in SpriteKind::ALL {
        if let Ok((first, frames)) = pack.sprite_frames(kind)
            && frames > 0
        {
            let read = pack.sprite_column(first + frames - 1, 63, &mut column);
            assert!(read.is_ok() || !whole, "{kind:?}");
        }
    }
}

/// The `SPRT` section of `bytes`: (where it starts in the pack, its length).
fn sprite_section_of(bytes: &[u8]) -> (usize, usize) {
    let pack = Pack::open(bytes).unwrap();
    let section = pack.section(TAG_SPRITES).unwrap();
    (section.offset as usize, section.len as usize)
}

/// Where sprite `index`'s record starts in the pack `bytes`.
fn sprite_record_at(bytes: &[u8], index: usize) -> usize {
    let (section, _) = sprite_section_of(bytes);
    let word = section + SPRITE_TABLE_AT as usize + 2 * index;
    section + 16 * usize::from(u16::from_le_bytes([bytes[word], bytes[word + 1]]))
}

/// Where column `column` of sprite `index` has its posts in the pack `bytes`.
fn posts_at(bytes: &[u8], index: usize, column: usize) -> usize {
    let record = sprite_record_at(bytes, index);
    let word = record + 2 * column;
    record + usize::from(u16::from_le_bytes([bytes[word], bytes[word + 1]]))
}

/// The clean pack with column 0 of sprite 0 (one post, rows 8..64: see `expected_texel`)
/// rewritten in place, the same length, as two posts: rows `a` with its first 10 texels,
/// then rows `b` with the next 44, then the end mark. Resealed.
fn with_two_posts(a: [u8; 2], b: [u8; 2]) -> Vec<u8> {
    let mut bytes = clean_pack().clone();
    let at = posts_at(&bytes, 0, 0);
    assert_eq!(
        bytes[at..at + 2],
        [8, 64],
        "the fixture's column 0 is one post"
    );
    assert_eq!(bytes[at + 58], END_OF_POSTS);
    let texels = bytes[at + 2..at + 58].to_vec();
    let mut posts = vec![a[0], a[1]];
    posts.extend_from_slice(&texels[..10]);
    posts.extend([b[0], b[1]]);
    posts.extend_from_slice(&texels[10..54]);
    posts.push(END_OF_POSTS);
    bytes[at..at + posts.len()].copy_from_slice(&posts);
    reseal(&mut bytes);
    bytes
}

/// The sprite section's verdict on `bytes`, from the whole check and from `PackTextures`.
fn sprites_verdict(bytes: &[u8]) -> Result<u16, PackError> {
    let pack = Pack::open(bytes).unwrap();
    let whole = pack.check_sprites();
    assert_eq!(PackTextures::new(&pack).err(), whole.err());
    whole
}

const BAD_SPRITES: Result<u16, PackError> = Err(PackError::BadSection(TAG_SPRITES));

#[test]
fn posts_in_order_read_back_at_their_rows() {
    let bytes = with_two_posts([0, 10], [20, 64]);
    assert_eq!(sprites_verdict(&bytes), Ok(3));
    let clean = Pack::open(clean_pack().as_slice()).unwrap();
    let mut before = [0u8; 64];
    clean.sprite_column(0, 0, &mut before).unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let mut column = [0u8; 64];
    pack.sprite_column(0, 0, &mut column).unwrap();
    let mut expected = [TRANSPARENT; 64];
    expected[0..10].copy_from_slice(&before[8..18]);
    expected[20..64].copy_from_slice(&before[18..62]);
    assert_eq!(column, expected);
    let textures = PackTextures::new(&pack).unwrap();
    let mut runs = OpaqueRuns::NONE;
    let mut texels = [0u8; 64];
    textures.sprite_column_runs(0, 0, &mut texels, &mut runs);
    assert_eq!(runs.runs(), &[[0, 10], [20, 64]]);
    assert_eq!(texels[0..10], expected[0..10]);
    assert_eq!(texels[20..64], expected[20..64]);
}

#[test]
fn posts_out_of_order_touching_empty_or_past_64_are_refused() {
    for (a, b) in [
        ([40, 50], [0, 44]),
        ([0, 10], [10, 54]),
        ([10, 10], [20, 64]),
        ([0, 10], [21, 65]),
        ([0, 10], [250, 38]),
    ] {
        let bytes = with_two_posts(a, b);
        assert_eq!(sprites_verdict(&bytes), BAD_SPRITES, "{a:?} {b:?}");
        let pack = Pack::open(bytes.as_slice()).unwrap();
        let mut column = [0u8; 64];
        assert!(pack.sprite_column(0, 5, &mut column).is_err());
        assert!(
            pack.sprite_column(1, 5, &mut column).is_ok(),
            "another sprite reads"
        );
    }
}

#[test]
fn a_transparent_texel_inside_a_post_is_refused() {
    let mut bytes = clean_pack().clone();
    let at = posts_at(&bytes, 1, 30);
    bytes[at + 2 + 17] = TRANSPARENT;
    reseal(&mut bytes);
    assert_eq!(sprites_verdict(&bytes), BAD_SPRITES);
}

#[test]
fn texels_past_the_section_are_refused() {
    // The `SPRT` entry of the section table cut short by 32 bytes: the last sprite's last
    // posts then run past the section's end.
    let mut bytes = clean_pack().clone();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let index = pack
        .sections()
        .iter()
        .position(|section| section.tag == TAG_SPRITES)
        .unwrap();
    let len_at = 16 + 12 * index + 8;
    let (_, len) = sprite_section_of(&bytes);
    bytes[len_at..len_at + 4].copy_from_slice(&(len as u32 - 32).to_le_bytes());
    reseal(&mut bytes);
    assert_eq!(sprites_verdict(&bytes), BAD_SPRITES);
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let mut column = [0u8; 64];
    assert!(pack.sprite_column(2, 63, &mut column).is_err());
}

#[test]
fn column_and_record_tables_that_disagree_with_the_posts_are_refused() {
    // A column's place one byte off, then two records' places swapped.
    let mut bytes = clean_pack().clone();
    let word = sprite_record_at(&bytes, 0) + 2 * 9;
    bytes[word] += 1;
    reseal(&mut bytes);
    assert_eq!(sprites_verdict(&bytes), BAD_SPRITES);

    let mut bytes = clean_pack().clone();
    let (section, _) = sprite_section_of(&bytes);
    let table = section + SPRITE_TABLE_AT as usize;
    let (first, second) = bytes[table..table + 4].split_at_mut(2);
    first.swap_with_slice(second);
    reseal(&mut bytes);
    assert_eq!(sprites_verdict(&bytes), BAD_SPRITES);
}

#[test]
fn every_sprite_column_of_the_default_pack_has_its_texels_runs() {
    let bytes = magic_rays_tools::packer::default_pack_bytes().unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let textures = PackTextures::new(&pack).unwrap();
    assert!(textures.sprite_count() >= 50);
    let (mut whole, mut texels) = ([0u8; 64], [0u8; 64]);
    let mut runs = OpaqueRuns::NONE;
    for index in 0..textures.sprite_count() {
        for column in 0..64 {
            pack.sprite_column(index, column, &mut whole).unwrap();
            textures.sprite_column_runs(index, column, &mut texels, &mut runs);
            assert_eq!(
                runs,
                OpaqueRuns::of(&whole),
                "sprite {index} column {column}"
            );
            for &[first, end] in runs.runs() {
                let rows = usize::from(first)..usize::from(end);
                assert_eq!(texels[rows.clone()], whole[rows]);
            }
        }
    }
}

#[test]
fn a_pack_without_sprites_draws_none() {
    let mut bytes = clean_pack().clone();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let index = pack
        .sections()
        .iter()
        .position(|section| section.tag == TAG_SPRITES)
        .unwrap();
    bytes[16 + 12 * index..16 + 12 * index + 4].copy_from_slice(b"XXXX");
    reseal(&mut bytes);
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let textures = PackTextures::new(&pack).unwrap();
    assert_eq!(textures.sprite_count(), 0);
    let mut column = [0u8; 64];
    textures.sprite_column(0, 0, &mut column);
    assert_eq!(column, [TRANSPARENT; 64]);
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
