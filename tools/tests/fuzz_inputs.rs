//! Bounded fuzzing in `cargo test`: real inputs, mutated (bytes flipped, the file cut short,
//! bytes inserted, runs spliced in from elsewhere), fed to every reader of outside input.
//!
//! The cargo-fuzz targets in `tools/fuzz/` explore much further but take minutes and a
//! sanitizer build; these property tests run the same checks
//! (`magic_rays_tools::input_checks`: no panic, refusals name the file, accepted results keep
//! their limits) on a few hundred cases per reader in a few seconds, so every test run covers
//! them. The crash inputs the fuzzers found are replayed here too. Corruptions aimed at the
//! pack's sections, with the checksum resealed, are in `corrupt_packs.rs`; these complement
//! them with changes that shift the pack's structure (insertions, truncations, splices).

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use magic_rays_tools::import::{ArtKind, Importer, decode_rgba};
use magic_rays_tools::input_checks::{Reader, check_level, check_tmx, reseal};
use magic_rays_tools::packer::default_pack_bytes;
use magic_rays_tools::palette::game_palette;
use magic_rays_tools::textmap::{Cell, Level, StartRule};
use proptest::prelude::*;

fn tools_dir() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn read(path: PathBuf) -> Vec<u8> {
    std::fs::read(&path).unwrap_or_else(|error| panic!("{}: {error}", path.display()))
}

/// The real inputs each reader's mutations start from.
fn seeds(reader: Reader) -> &'static [Vec<u8>] {
    static SEEDS: OnceLock<Vec<Vec<Vec<u8>>>> = OnceLock::new();
    let all = SEEDS.get_or_init(|| {
        let assets = tools_dir().join("assets");
        let fixtures = tools_dir().join("tests").join("fixtures");
        Reader::ALL
            .iter()
            .map(|&reader| match reader {
                Reader::Pack => vec![default_pack_bytes().expect("the default pack builds")],
                Reader::TextMap => vec![
                    read(assets.join("levels").join("level1.map")),
                    read(assets.join("bench").join("bench.map")),
                    read(fixtures.join("round.map")),
                ],
                Reader::Tiled => vec![
                    read(assets.join("levels").join("level2.tmj")),
                    read(fixtures.join("small.tmj")),
                ],
                Reader::Png => vec![
                    read(assets.join("textures").join("wall1.png")),
                    read(assets.join("textures").join("door.png")),
                    read(assets.join("sprites").join("barrel.png")),
                    read(assets.join("sprites").join("guard_r0_f0.png")),
                ],
            })
            .collect()
    });
    &all[Reader::ALL.iter().position(|&r| r == reader).unwrap()]
}

/// Where the mutated TMX map claims to lie: beside its fixture, so that its external tileset
/// (`../../assets/levels/walls.tsx`) is found.
fn tmx_path() -> PathBuf {
    tools_dir().join("tests").join("fixtures").join("fuzz.tmx")
}

/// The TMX map the TMX mutations start from (the TMX reader is not one of [`Reader::ALL`]:
/// it has no cargo-fuzz target).
fn tmx_seeds() -> &'static [Vec<u8>] {
    static SEEDS: OnceLock<Vec<Vec<u8>>> = OnceLock::new();
    SEEDS.get_or_init(|| {
        vec![read(
            tools_dir().join("tests").join("fixtures").join("small.tmx"),
        )]
    })
}

/// Mutations of XML: any change, with bytes that mean something to XML and to the map.
fn tmx_mutation() -> impl Strategy<Value = Mutation> {
    let byte = prop_oneof![
        any::<u8>(),
        proptest::sample::select(&b"<>/=\"', \n0123456789-.xyzabcdefgh"[..])
    ];
    prop_oneof![
        3 => (any::<u16>(), 1u8..).prop_map(|(at, mask)| Mutation::Flip { at, mask }),
        3 => (any::<u16>(), byte.clone()).prop_map(|(at, byte)| Mutation::Set { at, byte }),
        1 => any::<u16>().prop_map(|keep| Mutation::Truncate { keep }),
        2 => (any::<u16>(), proptest::collection::vec(byte, 1..12))
            .prop_map(|(at, bytes)| Mutation::Insert { at, bytes }),
        2 => (any::<u16>(), any::<u16>(), 1u16..300)
            .prop_map(|(from, at, len)| Mutation::Splice { seed: 0, from, at, len }),
    ]
}

/// One change to an input. Positions are fractions of the input's length (in 1/65536ths),
/// so every mutation lands inside whatever it is applied to.
#[derive(Clone, Debug)]
enum Mutation {
    /// XOR one byte with a non-zero mask.
    Flip { at: u16, mask: u8 },
    /// Overwrite one byte with a byte that means something to the reader.
    Set { at: u16, byte: u8 },
    /// Cut the input short.
    Truncate { keep: u16 },
    /// Insert bytes.
    Insert { at: u16, bytes: Vec<u8> },
    /// Copy a run of a seed (this one or another) over the input at `at`.
    Splice {
        seed: usize,
        from: u16,
        at: u16,
        len: u16,
    },
}

fn place(fraction: u16, len: usize) -> usize {
    (fraction as usize * len) >> 16
}

fn apply(bytes: &mut Vec<u8>, mutation: &Mutation, seeds: &[Vec<u8>]) {
    let len = bytes.len();
    match mutation {
        Mutation::Flip { at, mask } if len > 0 => bytes[place(*at, len)] ^= mask,
        Mutation::Set { at, byte } if len > 0 => bytes[place(*at, len)] = *byte,
        Mutation::Truncate { keep } => bytes.truncate(place(*keep, len)),
        Mutation::Insert { at, bytes: new } => {
            let at = place(*at, len + 1);
            bytes.splice(at..at, new.iter().copied());
        }
        Mutation::Splice {
            seed,
            from,
            at,
            len: run,
        } => {
            let source = &seeds[seed % seeds.len()];
            let from = place(*from, source.len());
            let run = usize::from(*run).min(source.len() - from);
            let at = place(*at, len + 1);
            let end = (at + run).min(len);
            bytes.splice(at..end, source[from..from + run].iter().copied());
        }
        Mutation::Flip { .. } | Mutation::Set { .. } => {}
    }
}

/// Bytes that mean something to `reader`: structure characters, marks and digits.
fn meaningful_bytes(reader: Reader) -> &'static [u8] {
    match reader {
        Reader::TextMap => b"\n\r\t #:.*%^>v<-|=!~;pofbtxchganeswurdl19AZ0",
        Reader::Tiled => b"{}[],:\"-.0123456789eEtrufalsn ",
        Reader::Pack | Reader::Png => &[0, 1, 0x7f, 0x80, 0xfe, 0xff],
    }
}

fn mutation(reader: Reader) -> impl Strategy<Value = Mutation> {
    let meaningful = meaningful_bytes(reader);
    let byte = prop_oneof![any::<u8>(), proptest::sample::select(meaningful)];
    prop_oneof![
        3 => (any::<u16>(), 1u8..).prop_map(|(at, mask)| Mutation::Flip { at, mask }),
        3 => (any::<u16>(), byte.clone()).prop_map(|(at, byte)| Mutation::Set { at, byte }),
        1 => any::<u16>().prop_map(|keep| Mutation::Truncate { keep }),
        2 => (any::<u16>(), proptest::collection::vec(byte, 1..12))
            .prop_map(|(at, bytes)| Mutation::Insert { at, bytes }),
        2 => (0usize..8, any::<u16>(), any::<u16>(), 1u16..300)
            .prop_map(|(seed, from, at, len)| Mutation::Splice { seed, from, at, len }),
    ]
}

/// A seed of `reader` with `mutations` applied, then fed to its checks.
fn mutate_and_check(reader: Reader, seed: usize, mutations: &[Mutation]) {
    let seeds = seeds(reader);
    let mut bytes = seeds[seed % seeds.len()].clone();
    for mutation in mutations {
        apply(&mut bytes, mutation, seeds);
    }
    let _ = reader.check(&bytes);
}

fn mutations(reader: Reader) -> impl Strategy<Value = (usize, Vec<Mutation>)> {
    (0usize..8, proptest::collection::vec(mutation(reader), 1..5))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn mutated_text_maps_keep_the_promises((seed, changes) in mutations(Reader::TextMap)) {
        mutate_and_check(Reader::TextMap, seed, &changes);
    }

    #[test]
    fn mutated_tiled_maps_keep_the_promises((seed, changes) in mutations(Reader::Tiled)) {
        mutate_and_check(Reader::Tiled, seed, &changes);
    }

    #[test]
    fn mutated_tmx_maps_keep_the_promises(changes in proptest::collection::vec(tmx_mutation(), 1..5)) {
        let seeds = tmx_seeds();
        let mut bytes = seeds[0].clone();
        for mutation in &changes {
            apply(&mut bytes, mutation, seeds);
        }
        let _ = check_tmx(&bytes, &tmx_path());
    }
}

proptest! {
    // A pack case hashes the whole pack twice and a PNG case decodes and matches 4096 pixels:
    // fewer cases keep the test fast.
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn mutated_packs_keep_the_promises((seed, changes) in mutations(Reader::Pack)) {
        mutate_and_check(Reader::Pack, seed, &changes);
    }

    #[test]
    fn mutated_pngs_keep_the_promises((seed, changes) in mutations(Reader::Png)) {
        mutate_and_check(Reader::Png, seed, &changes);
    }
}

#[test]
fn the_unmutated_seeds_are_accepted() {
    // The checks must be passable: every real input is accepted and keeps every limit.
    for reader in Reader::ALL {
        for (index, seed) in seeds(reader).iter().enumerate() {
            if let Err(message) = reader.check(seed) {
                panic!("{} seed {index} refused: {message}", reader.name());
            }
        }
    }
    if let Err(message) = check_tmx(&tmx_seeds()[0], &tmx_path()) {
        panic!("the TMX seed refused: {message}");
    }
}

#[test]
fn a_resealed_cut_pack_gets_past_the_checksum_to_the_section_table() {
    // The resealed path gets past the header: a pack whose last byte is gone is refused as
    // it is, and once its length and checksum are rewritten it is caught by the next check,
    // the section table (its last section now ends past the pack).
    let mut bytes = seeds(Reader::Pack)[0].clone();
    bytes.pop();
    assert!(magic_rays::pack::Pack::open(bytes.as_slice()).is_err());
    reseal(&mut bytes);
    assert_eq!(
        magic_rays::pack::Pack::open(bytes.as_slice()).err(),
        Some(magic_rays::pack::PackError::BadSectionTable)
    );
}

#[test]
#[should_panic(expected = "a thing outside")]
fn the_level_checks_catch_a_thing_outside_the_map() {
    // The checks must be able to fail: a level that breaks a limit is caught.
    let level = Level {
        name: "Broken".into(),
        width: 2,
        height: 1,
        cells: vec![Cell::Empty, Cell::Empty],
        floor: 0,
        ceiling: 0,
        start: Some((0, 0, magic_rays::things::Facing::East)),
        things: vec![magic_rays::things::Thing {
            x: 2,
            y: 0,
            kind: magic_rays::things::ThingKind::PushWall,
        }],
        par_seconds: 0,
    };
    check_level(&level, StartRule::Required, 35);
}

#[test]
fn a_png_header_claiming_a_huge_image_is_refused_for_its_size_before_decoding() {
    // The fuzzers' first find: a wall PNG whose header says 64x553648128 made the import
    // allocate a 132 GiB buffer before noticing the size. (Fuzz builds of the png crate skip
    // CRC checks, so the kept input has its header's CRC fixed to fail here too.)
    let path = tools_dir()
        .join("fuzz")
        .join("regressions")
        .join("png")
        .join("huge-header-64x553648128-crc-fixed.png");
    let bytes = read(path);
    let mut importer = Importer::new(game_palette());
    let message = importer
        .import_bytes(&bytes, "huge.png", ArtKind::Wall)
        .unwrap_err();
    assert_eq!(
        message,
        "huge.png: a wall texture must be 64x64 pixels, this one is 64x553648128"
    );
    let error = decode_rgba(&bytes).unwrap_err();
    assert!(
        error.starts_with("the image is 64x553648128 pixels"),
        "{error}"
    );
}

#[test]
fn every_kept_regression_input_is_handled() {
    // Inputs the fuzzers once crashed on (tools/fuzz/regressions/TARGET/), now answered
    // without a panic by the fixed readers.
    let regressions = tools_dir().join("fuzz").join("regressions");
    let mut replayed = 0;
    for reader in Reader::ALL {
        let dir = regressions.join(reader.name());
        // A reader the fuzzers never crashed has no folder (git keeps no empty ones).
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for entry in entries {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|extension| extension == "md") {
                continue;
            }
            let _ = reader.check(&read(path));
            replayed += 1;
        }
    }
    assert!(replayed > 0, "no inputs under {}", regressions.display());
}
