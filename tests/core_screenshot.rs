//! Screenshot tests: a frame written as BMP reads back, through a small BMP reader written
//! here from the format's definition, as the same 320x200 pixels and the same palette.

use magic_rays::map::Map;
use magic_rays::mock_vga::MockVga;
use magic_rays::pack::{Pack, PackTextures};
use magic_rays::scenes::{self, SCENES};
use magic_rays::screen::{HEIGHT, WIDTH};
use magic_rays::screenshot::{BMP_FILE_LEN, BMP_HEADER_LEN, ByteSink, bmp_header, write_bmp};
use magic_rays_tools::{packer, preview};

/// A sink collecting everything in memory.
struct Bytes(Vec<u8>);

impl ByteSink for Bytes {
    type Error = ();

    fn write(&mut self, bytes: &[u8]) -> Result<(), ()> {
        self.0.extend_from_slice(bytes);
        Ok(())
    }
}

/// A sink that fails after `left` bytes, like a full disk.
struct FullDisk {
    left: usize,
}

impl ByteSink for FullDisk {
    type Error = &'static str;

    fn write(&mut self, bytes: &[u8]) -> Result<(), &'static str> {
        self.left = self.left.checked_sub(bytes.len()).ok_or("disk full")?;
        Ok(())
    }
}

/// What a BMP reader needs of an uncompressed 8-bit file: size, palette as RGB, and the
/// pixels top row first, whichever way the file stores its rows.
struct Decoded {
    width: usize,
    height: usize,
    palette: Vec<[u8; 3]>,
    pixels: Vec<u8>,
}

fn u16_at(bytes: &[u8], at: usize) -> u16 {
    u16::from_le_bytes([bytes[at], bytes[at + 1]])
}

fn u32_at(bytes: &[u8], at: usize) -> u32 {
    u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap())
}

fn decode_bmp(bytes: &[u8]) -> Result<Decoded, String> {
    if &bytes[0..2] != b"BM" {
        return Err("no BM signature".into());
    }
    if u32_at(bytes, 2) as usize != bytes.len() {
        return Err("the file size field is wrong".into());
    }
    let data = u32_at(bytes, 10) as usize;
    let info = u32_at(bytes, 14) as usize;
    if info < 40 {
        return Err("not a BITMAPINFOHEADER".into());
    }
    let width = u32_at(bytes, 18) as i32;
    let height = u32_at(bytes, 22) as i32;
    if u16_at(bytes, 26) != 1 || u16_at(bytes, 28) != 8 || u32_at(bytes, 30) != 0 {
        return Err("not 1 plane, 8 bits, uncompressed".into());
    }
    let colours = match u32_at(bytes, 46) {
        0 => 256,
        n => n as usize,
    };
    let palette = (0..colours)
        .map(|i| {
            let at = 14 + info + i * 4;
            [bytes[at + 2], bytes[at + 1], bytes[at]]
        })
        .collect();
    let (width, rows) = (width as usize, height.unsigned_abs() as usize);
    let stride = width.div_ceil(4) * 4;
    let mut pixels = Vec::with_capacity(width * rows);
    for row in 0..rows {
        // A positive height stores the bottom row first.
        let stored = if height > 0 { rows - 1 - row } else { row };
        let at = data + stored * stride;
        pixels.extend_from_slice(bytes.get(at..at + width).ok_or("rows past the end")?);
    }
    Ok(Decoded {
        width,
        height: rows,
        palette,
        pixels,
    })
}

fn rendered_frame() -> Box<MockVga> {
    let bytes = packer::default_pack_bytes().unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let textures = PackTextures::new(&pack).unwrap();
    let mut bench = Map::empty(1, 1).unwrap();
    pack.load_bench_map(&mut bench).unwrap();
    let mut map = Map::empty(1, 1).unwrap();
    let mut vga = Box::new(MockVga::new());
    vga.palette = preview::pack_palette(&pack).unwrap();
    let mut art = magic_rays::hud::HudArt::new();
    pack.load_hud(&mut art).unwrap();
    scenes::render_scene(
        &SCENES[3], &bench, &mut map, &mut *vga, &pack, &textures, &art,
    );
    // Mark the corners so a flipped or shifted image cannot pass.
    vga.pixels[0] = 1;
    vga.pixels[WIDTH - 1] = 2;
    vga.pixels[(HEIGHT - 1) * WIDTH] = 3;
    vga.pixels[HEIGHT * WIDTH - 1] = 4;
    vga
}

fn flat_palette(vga: &MockVga) -> [u8; 768] {
    let mut palette = [0u8; 768];
    for (out, colour) in palette.chunks_exact_mut(3).zip(vga.palette.iter()) {
        out.copy_from_slice(colour);
    }
    palette
}

#[test]
fn a_written_frame_reads_back_pixel_for_pixel() {
    let vga = rendered_frame();
    let mut file = Bytes(Vec::new());
    write_bmp(&mut file, &flat_palette(&vga), |y, row| {
        let start = usize::from(y) * WIDTH;
        row.copy_from_slice(&vga.pixels[start..start + WIDTH]);
    })
    .unwrap();
    assert_eq!(file.0.len(), BMP_FILE_LEN);
    assert_eq!(BMP_FILE_LEN, 1078 + 64000);
    let decoded = decode_bmp(&file.0).expect("a valid BMP");
    assert_eq!((decoded.width, decoded.height), (320, 200));
    assert!(decoded.pixels == vga.pixels, "the pixels differ");
    assert_eq!(decoded.palette.len(), 256);
    assert!(
        decoded.palette.iter().eq(vga.palette.iter()),
        "the palette differs"
    );
}

#[test]
fn rows_are_asked_for_bottom_up_once_each() {
    let mut asked = Vec::new();
    write_bmp(&mut Bytes(Vec::new()), &[0; 768], |y, _| asked.push(y)).unwrap();
    let expected: Vec<u16> = (0..200).rev().collect();
    assert_eq!(asked, expected);
}

#[test]
fn the_header_is_the_first_bytes_of_the_file() {
    let palette: [u8; 768] = core::array::from_fn(|i| (i * 7) as u8);
    let mut file = Bytes(Vec::new());
    write_bmp(&mut file, &palette, |_, row| row.fill(9)).unwrap();
    assert_eq!(file.0[..BMP_HEADER_LEN], bmp_header(&palette));
    // Palette entry 1 is stored blue, green, red, 0.
    assert_eq!(file.0[58..62], [palette[5], palette[4], palette[3], 0]);
}

#[test]
fn a_write_error_stops_the_file() {
    let result = write_bmp(&mut FullDisk { left: 5000 }, &[0; 768], |_, row| {
        row.fill(0)
    });
    assert_eq!(result, Err("disk full"));
}
