//! Tests of the default art: the committed PNGs are exactly what the generator makes, and
//! they follow the conventions the importer and the game rely on (names, size, palette
//! colours, transparency, sprites standing on the bottom row).

use std::collections::HashSet;
use std::fs;
use std::path::{Path, PathBuf};

use indicatif::ProgressBar;
use magic_rays_tools::art::{self, Kind};
use magic_rays_tools::palette::{TRANSPARENT_RGB, game_palette};

fn assets_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets")
}

/// The file names other parts of the game load, written out here independently of the
/// generator's own list.
fn expected_paths() -> Vec<String> {
    let mut paths: Vec<String> = (1..=8).map(|n| format!("textures/wall{n}.png")).collect();
    for name in ["door", "jamb", "locked", "exit"] {
        paths.push(format!("textures/{name}.png"));
    }
    for name in [
        "pillar",
        "lamp",
        "plant",
        "barrel",
        "table",
        "treasure",
        "chest",
        "health",
        "key_gold",
        "key_silver",
        "clip",
        "machine_gun",
        "chain_gun",
        "food",
    ] {
        paths.push(format!("sprites/{name}.png"));
    }
    for enemy in ["guard", "elite"] {
        for rotation in 0..8 {
            for frame in 0..5 {
                paths.push(format!("sprites/{enemy}_r{rotation}_f{frame}.png"));
            }
        }
        for pose in [
            "aim", "fire", "pain_a", "pain_b", "die_1", "die_2", "die_3", "dead",
        ] {
            paths.push(format!("sprites/{enemy}_{pose}.png"));
        }
    }
    for weapon in ["knife", "pistol", "machine_gun", "chain_gun"] {
        for frame in 0..5 {
            paths.push(format!("sprites/weapon_{weapon}_f{frame}.png"));
        }
    }
    for name in ["font_lo", "font_hi", "icons"] {
        paths.push(format!("hud/{name}.png"));
    }
    paths
}

/// A decoded PNG: its colour type and its pixels as RGBA.
fn decode(path: &Path) -> (png::ColorType, u32, u32, Vec<[u8; 4]>) {
    let file = fs::File::open(path).unwrap_or_else(|error| panic!("{}: {error}", path.display()));
    let mut reader = png::Decoder::new(std::io::BufReader::new(file))
        .read_info()
        .expect("a PNG");
    let mut data = vec![0; reader.output_buffer_size().expect("a buffer size")];
    let info = reader.next_frame(&mut data).expect("one frame");
    let channels = info.color_type.samples();
    let pixels = data[..info.buffer_size()]
        .chunks(channels)
        .map(|chunk| match channels {
            3 => [chunk[0], chunk[1], chunk[2], 255],
            4 => [chunk[0], chunk[1], chunk[2], chunk[3]],
            other => panic!("{}: {other} channels", path.display()),
        })
        .collect();
    (info.color_type, info.width, info.height, pixels)
}

#[test]
fn the_generator_makes_every_expected_file_and_no_other() {
    let generated: Vec<String> = art::all_artwork().into_iter().map(|a| a.path).collect();
    let generated_set: HashSet<&String> = generated.iter().collect();
    assert_eq!(generated_set.len(), generated.len(), "duplicate paths");
    let expected = expected_paths();
    let expected_set: HashSet<&String> = expected.iter().collect();
    assert_eq!(generated_set, expected_set);
}

#[test]
fn regenerating_gives_the_committed_bytes() {
    let out = std::env::temp_dir().join(format!("magic-rays-art-test-{}", std::process::id()));
    let written = art::write_all(&out, &art::all_artwork(), &ProgressBar::hidden())
        .expect("generation succeeds");
    assert_eq!(written, expected_paths().len());
    let mut stale = Vec::new();
    for path in expected_paths() {
        let fresh = fs::read(out.join(&path)).expect("generated file");
        let committed = fs::read(assets_dir().join(&path)).unwrap_or_default();
        if fresh != committed {
            stale.push(path);
        }
    }
    fs::remove_dir_all(&out).expect("clean up");
    assert!(
        stale.is_empty(),
        "committed art differs from the generator (run `tools art`): {stale:?}"
    );
}

#[test]
fn committed_art_uses_only_palette_colours_and_the_right_formats() {
    let palette: HashSet<[u8; 3]> = game_palette()
        .into_iter()
        .filter(|&colour| colour != TRANSPARENT_RGB)
        .collect();
    for path in expected_paths() {
        let (colour_type, width, height, pixels) = decode(&assets_dir().join(&path));
        assert_eq!((width, height), (64, 64), "{path}");
        let is_sprite = path.starts_with("sprites/");
        let wanted = if is_sprite {
            png::ColorType::Rgba
        } else {
            png::ColorType::Rgb
        };
        assert_eq!(colour_type, wanted, "{path}");
        for pixel in pixels {
            match pixel[3] {
                255 => assert!(
                    palette.contains(&[pixel[0], pixel[1], pixel[2]]),
                    "{path}: {pixel:?}"
                ),
                0 => assert!(is_sprite, "{path}: a transparent texture pixel"),
                alpha => panic!("{path}: partial alpha {alpha}"),
            }
        }
    }
}

/// Which pixels of a committed sprite are drawn.
fn opaque_mask(name: &str) -> Vec<bool> {
    let (_, _, _, pixels) = decode(&assets_dir().join(format!("sprites/{name}.png")));
    pixels.iter().map(|pixel| pixel[3] != 0).collect()
}

#[test]
fn sprites_stand_on_the_bottom_row_near_the_middle_and_the_lamp_hangs() {
    for path in expected_paths()
        .iter()
        .filter(|p| p.starts_with("sprites/"))
    {
        let name = path.trim_start_matches("sprites/").trim_end_matches(".png");
        let mask = opaque_mask(name);
        let row_has_pixels = |row: usize| mask[row * 64..row * 64 + 64].iter().any(|&o| o);
        if name == "lamp" {
            assert!(row_has_pixels(0), "the lamp hangs from the top row");
            assert!(!row_has_pixels(63), "the lamp does not reach the floor");
        } else {
            assert!(row_has_pixels(63), "{name} stands on the bottom row");
        }
        let columns: Vec<usize> = (0..64 * 64).filter(|&i| mask[i]).map(|i| i % 64).collect();
        assert!(!columns.is_empty(), "{name} is empty");
        let mean = columns.iter().sum::<usize>() as f64 / columns.len() as f64;
        assert!(
            (26.0..=38.0).contains(&mean),
            "{name} is off centre: {mean}"
        );
    }
}

#[test]
fn images_are_all_different() {
    let all = art::all_artwork();
    let distinct: HashSet<&[u8]> = all.iter().map(|a| a.image.pixels()).collect();
    assert_eq!(distinct.len(), all.len());
    assert!(all.iter().filter(|a| a.kind == Kind::Texture).count() == 12);
}

#[test]
fn walking_frames_move_the_legs_and_the_back_view_differs_from_the_front() {
    // The legs' part of the standing frame changes in every walking frame, even seen
    // from the front.
    for rotation in [0, 2, 5] {
        let standing = opaque_mask(&format!("guard_r{rotation}_f0"));
        for frame in 1..5 {
            let walking = opaque_mask(&format!("guard_r{rotation}_f{frame}"));
            let changed = (44 * 64..64 * 64)
                .filter(|&i| standing[i] != walking[i])
                .count();
            // A boot moved by a few pixels changes a dozen or more pixels of the outline.
            assert!(changed >= 12, "r{rotation} f{frame}: legs barely move");
        }
    }
    let front = decode(&assets_dir().join("sprites/guard_r0_f0.png")).3;
    let back = decode(&assets_dir().join("sprites/guard_r4_f0.png")).3;
    let head_differences = (4 * 64..16 * 64).filter(|&i| front[i] != back[i]).count();
    assert!(head_differences > 20, "the back view shows no face");
}

/// How many pixels of two committed sprites differ in colour or in being drawn.
fn pixels_differing(a: &str, b: &str) -> usize {
    let (a, b) = (
        decode(&assets_dir().join(format!("sprites/{a}.png"))).3,
        decode(&assets_dir().join(format!("sprites/{b}.png"))).3,
    );
    a.iter().zip(&b).filter(|(a, b)| a != b).count()
}

#[test]
fn the_elite_has_the_guards_figure_in_another_uniform() {
    for name in ["r0_f0", "r3_f2", "aim", "dead"] {
        let (guard, elite) = (format!("guard_{name}"), format!("elite_{name}"));
        // The same figure: the same pixels drawn.
        assert_eq!(opaque_mask(&guard), opaque_mask(&elite), "{name}");
        // Another uniform: most of the drawn pixels change colour.
        let drawn = opaque_mask(&guard).iter().filter(|&&o| o).count();
        let differing = pixels_differing(&guard, &elite);
        assert!(
            differing * 2 > drawn,
            "{name}: only {differing} of {drawn} differ"
        );
    }
}

/// The lowest row above which `name` draws nothing: its drawn height, from the bottom.
fn drawn_height(name: &str) -> usize {
    let mask = opaque_mask(name);
    let top = (0..64)
        .find(|&row| mask[row * 64..row * 64 + 64].iter().any(|&o| o))
        .expect("something drawn");
    64 - top
}

#[test]
fn a_dying_guard_falls_lower_frame_by_frame_and_lies_flat_when_dead() {
    let heights: Vec<usize> = ["r0_f0", "die_1", "die_2", "die_3", "dead"]
        .iter()
        .map(|frame| drawn_height(&format!("guard_{frame}")))
        .collect();
    assert!(
        heights.windows(2).all(|pair| pair[0] > pair[1]),
        "{heights:?}"
    );
    // Lying on his side, the corpse is lower than half the standing figure.
    assert!(heights[4] * 2 < heights[0], "{heights:?}");
}

/// Whether a committed sprite has a pixel of colour `rgb`.
fn has_colour(name: &str, rgb: [u8; 3]) -> bool {
    let pixels = decode(&assets_dir().join(format!("sprites/{name}.png"))).3;
    pixels.iter().any(|p| p[3] == 255 && p[..3] == rgb)
}

#[test]
fn guns_flash_in_their_shot_frame_only() {
    let yellow = game_palette()[usize::from(magic_rays_tools::palette::Extra::Yellow.index())];
    assert!(has_colour("guard_fire", yellow));
    assert!(!has_colour("guard_aim", yellow));
    for weapon in ["pistol", "machine_gun", "chain_gun"] {
        for frame in 0..5 {
            let name = format!("weapon_{weapon}_f{frame}");
            assert_eq!(has_colour(&name, yellow), frame == 2, "{name}");
        }
    }
    for frame in 0..5 {
        assert!(!has_colour(&format!("weapon_knife_f{frame}"), yellow));
    }
}
