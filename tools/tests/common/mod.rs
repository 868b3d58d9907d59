//! Helpers shared by the tools' integration tests: generated PNG art whose palette indices
//! are known in advance, a pack spec around it, scratch directories, one HTTP request to a
//! local server, and a PATH without a given program.
#![allow(dead_code)] // Each test binary uses its own subset of these helpers.

use std::ffi::OsString;
use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::path::{Path, PathBuf};

use magic_rays::things::SpriteKind;
use magic_rays_tools::packer::{PackSpec, SpriteSet};
use magic_rays_tools::palette::{Rgb, TRANSPARENT, game_palette};

/// The fixtures directory.
pub fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("fixtures")
        .join(name)
}

/// A fresh, empty scratch directory for one test.
pub fn scratch(test: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(test);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The palette index a test texture wants at pixel (x, y): never 255, varied enough to catch
/// transposed or shifted texels.
pub fn wanted_index(seed: usize, x: usize, y: usize) -> u8 {
    (1 + (x * 7 + y * 3 + seed * 11) % 254) as u8
}

/// The index the importer must choose for a colour taken from the palette: the first index
/// holding exactly that colour (the nearest colour, ties to the lowest index).
pub fn first_index_of(colour: Rgb) -> u8 {
    game_palette().iter().position(|&c| c == colour).unwrap() as u8
}

/// What texel (col, row) of test texture `seed` must import as; `None` where a sprite is
/// transparent (the top-left 8x8 corner of every test sprite).
pub fn expected_texel(seed: usize, column: usize, row: usize, sprite: bool) -> u8 {
    if sprite && column < 8 && row < 8 {
        return TRANSPARENT;
    }
    first_index_of(game_palette()[usize::from(wanted_index(seed, column, row))])
}

/// Writes an RGBA PNG of `width` x `height`, coloured from the palette by `wanted_index`;
/// with `sprite`, its top-left 8x8 corner is fully transparent.
pub fn write_png(path: &Path, seed: usize, width: u32, height: u32, sprite: bool) {
    let palette = game_palette();
    let mut data = Vec::new();
    for y in 0..height as usize {
        for x in 0..width as usize {
            let [r, g, b] = palette[usize::from(wanted_index(seed, x, y))];
            let alpha = if sprite && x < 8 && y < 8 { 0 } else { 255 };
            data.extend([r, g, b, alpha]);
        }
    }
    let file = std::fs::File::create(path).unwrap();
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), width, height);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    encoder
        .write_header()
        .unwrap()
        .write_image_data(&data)
        .unwrap();
}

/// A spec in `dir` with 8 generated walls (seeds 0..8), door, jamb, locked and exit (seeds
/// 8..12), a pillar sprite (seed 20) and two guard frames (seeds 21, 22), and the given levels.
pub fn spec_with_art(dir: &Path, levels: Vec<PathBuf>) -> PackSpec {
    let art = |name: &str, seed: usize, sprite: bool| {
        let path = dir.join(name);
        write_png(&path, seed, 64, 64, sprite);
        path
    };
    let walls = (0..8)
        .map(|i| art(&format!("wall{}.png", i + 1), i, false))
        .collect();
    PackSpec {
        levels,
        walls,
        door: Some(art("door.png", 8, false)),
        jamb: Some(art("jamb.png", 9, false)),
        locked: Some(art("locked.png", 10, false)),
        exit: Some(art("exit.png", 11, false)),
        sprites: vec![
            SpriteSet {
                kind: SpriteKind::Pillar,
                frames: vec![art("pillar.png", 20, true)],
            },
            SpriteSet {
                kind: SpriteKind::Guard,
                frames: vec![art("guard_a.png", 21, true), art("guard_b.png", 22, true)],
            },
        ],
        bench: None,
        demo: None,
        music: Vec::new(),
    }
}

/// The files left in `dir` whose names start with `prefix` or contain `.tmp`.
pub fn leftovers(dir: &Path, prefix: &str) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|entry| entry.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|name| name.starts_with(prefix) || name.contains(".tmp"))
        .collect()
}

/// Sends one request (`Connection: close`) and returns the whole response, head and body.
pub fn http_request(address: SocketAddr, method: &str, path: &str) -> Vec<u8> {
    let mut stream = TcpStream::connect(address).expect("connect to the server");
    write!(
        stream,
        "{method} {path} HTTP/1.1\r\nHost: {address}\r\n\r\n"
    )
    .unwrap();
    let mut response = Vec::new();
    stream.read_to_end(&mut response).unwrap();
    response
}

/// This process's PATH with each folder that holds `program` replaced by a copy without it
/// under `scratch`: a folder of symbolic links to the folder's other entries. A child given
/// it finds everything else where it was, and `program` nowhere.
#[cfg(unix)]
pub fn path_without(program: &str, scratch: &Path) -> OsString {
    let path = std::env::var_os("PATH").unwrap_or_default();
    let folders: Vec<PathBuf> = std::env::split_paths(&path)
        .enumerate()
        .map(|(index, folder)| {
            if !folder.join(program).exists() {
                return folder;
            }
            let copy = scratch.join(format!("path-{index}"));
            let _ = std::fs::remove_dir_all(&copy);
            std::fs::create_dir_all(&copy).unwrap();
            for entry in std::fs::read_dir(&folder).unwrap().flatten() {
                if entry.file_name() != program {
                    std::os::unix::fs::symlink(entry.path(), copy.join(entry.file_name())).unwrap();
                }
            }
            copy
        })
        .collect();
    std::env::join_paths(folders).expect("PATH's folders join again")
}
