//! `tools render`: a view of a map through the game's own renderer, written as a PNG.
//!
//! Level designers see what the player will see without starting DOSBox: the map (a text
//! map or a Tiled JSON map) is packed with the default art exactly as the game's pack is
//! built, as the pack's one level, and read back through the core's pack reader into a
//! [`Session`], which loads the level's doors (closed), push-walls, props, pickups and guards
//! into its `World` as the game does when the level starts, at the game's default
//! difficulty. The frame is then drawn as the game draws its first frame of the level, with
//! the player standing at the camera: the view and the pistol in hand by
//! `Session::draw_view` (what `Session::draw` calls) and the status bar by
//! `hud::draw_status_bar`, into a [`MockVga`]. Only the level's name, which the game shows
//! over the view for its first two seconds, is left out.
//!
//! A map without a start (the bench map) is not a level: it is packed in the bench's slot
//! and drawn as the game's benchmark draws its map, with an empty world; such a map may
//! hold no doors or things, since they would not show. The PNG helpers here are also what
//! the golden-frame tests use to write the frames they keep for review.
//!
//! ```text
//! tools render MAP --at X,Y,ANGLE -o view.png [--scale N]
//! ```
//! X and Y are in tiles (decimals allowed), ANGLE in degrees (0 east, 90 south, at most four
//! decimals), turned into 16.16 and fine angle steps exactly as the bench path is.

use std::path::{Path, PathBuf};

use magic_rays::camera::Camera;
use magic_rays::fixed::Fixed;
use magic_rays::game::Player;
use magic_rays::hud::{self, HudArt};
use magic_rays::map::Map;
use magic_rays::mock_vga::MockVga;
use magic_rays::pack::{Pack, PackError, PackTextures};
use magic_rays::render;
use magic_rays::scenes::STATUS_BAR_COLOUR;
use magic_rays::screen::{HEIGHT, Screen, WIDTH};
use magic_rays::session::Session;
use magic_rays::trig;
use magic_rays::view::VIEW_HEIGHT;
use magic_rays::world::{Art, World};

use crate::packer;
use crate::textmap::StartRule;

/// The largest `--scale`: 320x200 times 8 is already 2560x1600.
pub const MAX_SCALE: u32 = 8;

/// The frame's pixels through its palette: RGB bytes, row by row, each pixel repeated
/// `scale` times across and down.
pub fn frame_rgb(vga: &MockVga, scale: u32) -> Vec<u8> {
    let scale = scale as usize;
    let mut rgb = Vec::with_capacity(WIDTH * HEIGHT * 3 * scale * scale);
    for row in vga.pixels.chunks_exact(WIDTH) {
        let mut line = Vec::with_capacity(WIDTH * 3 * scale);
        for &index in row {
            for _ in 0..scale {
                line.extend_from_slice(&vga.palette[usize::from(index)]);
            }
        }
        for _ in 0..scale {
            rgb.extend_from_slice(&line);
        }
    }
    rgb
}

/// The frame as an RGB PNG file's bytes, `320 * scale` x `200 * scale` pixels.
pub fn encode_png(vga: &MockVga, scale: u32) -> Result<Vec<u8>, String> {
    if !(1..=MAX_SCALE).contains(&scale) {
        return Err(format!("the scale must be 1 to {MAX_SCALE}, not {scale}"));
    }
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, WIDTH as u32 * scale, HEIGHT as u32 * scale);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder
        .write_header()
        .map_err(|error| format!("cannot encode the PNG: {error}"))?;
    writer
        .write_image_data(&frame_rgb(vga, scale))
        .map_err(|error| format!("cannot encode the PNG: {error}"))?;
    writer
        .finish()
        .map_err(|error| format!("cannot encode the PNG: {error}"))?;
    Ok(bytes)
}

/// Writes the frame to `path` as a PNG, atomically (a temporary file, then a rename).
pub fn write_png(vga: &MockVga, path: &Path, scale: u32) -> Result<(), String> {
    packer::write_atomically(path, &encode_png(vga, scale)?)
}

/// Reads an 8-bit RGB PNG (as [`write_png`] writes them) back: its width, height and pixels.
pub fn read_png_rgb(path: &Path) -> Result<(u32, u32, Vec<u8>), String> {
    let name = path.display();
    let file = std::fs::File::open(path).map_err(|error| format!("{name}: {error}"))?;
    let mut reader = png::Decoder::new(std::io::BufReader::new(file))
        .read_info()
        .map_err(|error| format!("{name}: {error}"))?;
    let size = reader
        .output_buffer_size()
        .ok_or_else(|| format!("{name}: too large"))?;
    let mut pixels = vec![0u8; size];
    let info = reader
        .next_frame(&mut pixels)
        .map_err(|error| format!("{name}: {error}"))?;
    if info.color_type != png::ColorType::Rgb || info.bit_depth != png::BitDepth::Eight {
        return Err(format!("{name}: not an 8-bit RGB PNG"));
    }
    pixels.truncate(info.buffer_size());
    Ok((info.width, info.height, pixels))
}

/// The palette of a pack, as the mock VGA holds it.
pub fn pack_palette<S: magic_rays::pack::ByteSource + ?Sized>(
    pack: &Pack<S>,
) -> Result<[[u8; 3]; 256], String> {
    let mut bytes = [0u8; 768];
    pack.palette(&mut bytes)
        .map_err(|error| format!("the pack's palette: {}", error.message()))?;
    let mut palette = [[0u8; 3]; 256];
    for (entry, rgb) in palette.iter_mut().zip(bytes.chunks_exact(3)) {
        entry.copy_from_slice(rgb);
    }
    Ok(palette)
}

/// A decimal number (`-12.375`) as its digits and the count of digits after the point.
fn parse_decimal(text: &str) -> Option<(i128, u32)> {
    let (negative, digits) = match text.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, text),
    };
    let (whole, fraction) = digits.split_once('.').unwrap_or((digits, ""));
    let all_digits = |part: &str| part.bytes().all(|byte| byte.is_ascii_digit());
    if whole.is_empty() || !all_digits(whole) || !all_digits(fraction) || fraction.len() > 9 {
        return None;
    }
    let value: i128 = format!("{whole}{fraction}").parse().ok()?;
    Some((if negative { -value } else { value }, fraction.len() as u32))
}

/// A coordinate in tiles, rounded to the nearest 1/65536 (halves away from zero).
fn parse_tiles(text: &str) -> Result<Fixed, String> {
    let (value, digits) =
        parse_decimal(text).ok_or_else(|| format!("`{text}` is not a decimal number"))?;
    let denominator = 10i128.pow(digits);
    let scaled = (2 * value.abs() * 65536 + denominator) / (2 * denominator);
    let scaled = if value < 0 { -scaled } else { scaled };
    i32::try_from(scaled)
        .ok()
        .filter(|raw| raw.abs() < 64 << 16)
        .map(Fixed)
        .ok_or_else(|| format!("`{text}` is too far outside any map"))
}

/// An angle in degrees with at most four decimals, as fine angle steps.
fn parse_degrees(text: &str) -> Result<u16, String> {
    let (value, digits) =
        parse_decimal(text).ok_or_else(|| format!("`{text}` is not a decimal number"))?;
    if digits > 4 {
        return Err(format!("`{text}`: at most four decimals for an angle"));
    }
    let x10000 = i64::try_from(value * 10i128.pow(4 - digits))
        .map_err(|_| format!("`{text}` is too large an angle"))?;
    Ok(trig::angle_from_degrees_x10000(x10000))
}

/// Parses `X,Y,ANGLE` (tiles, tiles, degrees) into a camera.
pub fn parse_camera(text: &str) -> Result<Camera, String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let [x, y, angle] = parts.as_slice() else {
        return Err(format!("`{text}`: expected X,Y,ANGLE"));
    };
    Ok(Camera::new(
        parse_tiles(x)?,
        parse_tiles(y)?,
        parse_degrees(angle)?,
    ))
}

/// Packs `map_file` with the default art and renders what the game shows of it from
/// `camera` (see the module documentation), into a mock VGA with the pack's palette.
pub fn render_map_file(map_file: &Path, camera: &Camera) -> Result<Box<MockVga>, String> {
    let level = packer::read_level(map_file, StartRule::Optional)
        .map_err(|problems| packer::describe_problems(map_file, &problems))?;
    match (level.start, level.things.is_empty()) {
        (Some(_), _) => render_level(map_file, camera),
        (None, true) => render_walls(map_file, camera),
        (None, false) => Err(format!(
            "{}: the map has doors or things but no start; it is drawn as the game loads a \
             level, and a level needs a start (^ > v or < in a text map, a `start` object in Tiled)",
            map_file.display()
        )),
    }
}

/// The pack built for a preview, opened.
fn open_pack(bytes: &[u8]) -> Result<Pack<&[u8]>, String> {
    Pack::open(bytes)
        .map_err(|error| format!("the pack built for the preview: {}", error.message()))
}

/// A mock VGA with the pack's palette, and the pack's textures.
fn frame_for<'a>(
    pack: &'a Pack<&[u8]>,
) -> Result<(Box<MockVga>, PackTextures<'a, &'a [u8]>), String> {
    let mut vga = Box::new(MockVga::new());
    vga.palette = pack_palette(pack)?;
    let textures = PackTextures::new(pack)
        .map_err(|error| format!("the pack's textures: {}", error.message()))?;
    Ok((vga, textures))
}

/// `map_file` (which has a start) as the one level of a pack, started as the game starts a
/// level, drawn with the player at `camera`.
fn render_level(map_file: &Path, camera: &Camera) -> Result<Box<MockVga>, String> {
    let mut spec = packer::default_spec()?;
    spec.levels = vec![map_file.to_path_buf()];
    spec.bench = None;
    spec.demo = None;
    let bytes = packer::build_pack(&spec)?;
    let pack = open_pack(&bytes)?;
    let level_error = |error: PackError| format!("{}: {}", map_file.display(), error.message());
    let mut map = Map::empty(1, 1).map_err(|_| "cannot make an empty map".to_string())?;
    let mut session = Session::new(&pack, &mut map).map_err(level_error)?;
    session
        .start_game(&pack, &mut map, 1)
        .map_err(level_error)?;
    session.game.player = Player {
        x: camera.x,
        y: camera.y,
        angle: camera.angle,
    };
    let mut art = HudArt::new();
    pack.load_hud(&mut art)
        .map_err(|error| format!("the pack's HUD art: {}", error.message()))?;
    let (mut vga, textures) = frame_for(&pack)?;
    session.draw_view(&mut *vga, &map, &textures);
    hud::draw_status_bar(&mut *vga, &session.status(), &art);
    Ok(vga)
}

/// `map_file` (which has no start and no things) in the pack's bench slot, drawn from
/// `camera` as the game's benchmark draws its map.
fn render_walls(map_file: &Path, camera: &Camera) -> Result<Box<MockVga>, String> {
    let mut spec = packer::default_spec()?;
    let path_file = packer::assets_dir().join("bench").join("bench.path");
    spec.bench = Some((map_file.to_path_buf(), path_file));
    spec.demo = None;
    let bytes = packer::build_pack(&spec)?;
    let pack = open_pack(&bytes)?;
    let mut map = Map::empty(1, 1).map_err(|_| "cannot make an empty map".to_string())?;
    pack.load_bench_map(&mut map)
        .map_err(|error| format!("{}: {}", map_file.display(), error.message()))?;
    let (mut vga, textures) = frame_for(&pack)?;
    render::draw_world(&mut *vga, &map, &World::new(Art::NONE), camera, &textures);
    vga.fill_rows(VIEW_HEIGHT, HEIGHT as u16, STATUS_BAR_COLOUR);
    Ok(vga)
}

/// The arguments of `tools render`.
#[derive(Debug, clap::Parser)]
#[command(name = "render")]
pub struct RenderArgs {
    /// The map to view: a text map (.map, .txt) or a Tiled JSON map (.tmj, .json)
    #[arg(value_name = "MAP")]
    pub map: PathBuf,
    /// Where the eye is: X,Y in tiles (decimals allowed), ANGLE in degrees (0 east, 90
    /// south, at most four decimals)
    #[arg(long = "at", value_name = "X,Y,ANGLE", value_parser = parse_camera, allow_hyphen_values = true)]
    pub camera: Camera,
    /// The PNG file to write
    #[arg(short, long, value_name = "FILE")]
    pub out: PathBuf,
    /// Scale the 320x200 view up N times
    #[arg(long, value_name = "N", default_value_t = 1,
          value_parser = clap::value_parser!(u32).range(1..=i64::from(MAX_SCALE)))]
    pub scale: u32,
}

/// `tools render MAP --at X,Y,ANGLE -o view.png [--scale N]`.
pub fn cli(args: RenderArgs) -> Result<(), String> {
    let vga = render_map_file(&args.map, &args.camera)?;
    write_png(&vga, &args.out, args.scale)?;
    println!(
        "{}: {}x{} view of {} written",
        args.out.display(),
        WIDTH as u32 * args.scale,
        HEIGHT as u32 * args.scale,
        args.map.display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cameras_parse_exactly() {
        let camera = parse_camera("12.5,10.5,90").unwrap();
        assert_eq!(camera.x, Fixed::from_ratio(25, 2));
        assert_eq!(camera.y, Fixed::from_ratio(21, 2));
        assert_eq!(camera.angle, trig::QUARTER_TURN);
        // 6.5794 tiles is 431187.6 / 65536: rounded up.
        assert_eq!(parse_tiles("6.5794").unwrap(), Fixed(431_188));
        assert_eq!(parse_tiles("-0.5").unwrap(), -Fixed::HALF);
        assert_eq!(parse_degrees("311.5746").unwrap(), 3545);
        assert!(parse_camera("1,2").is_err());
        assert!(parse_camera("1,x,3").is_err());
        assert!(parse_degrees("1.23456").is_err());
        assert!(parse_tiles("99").is_err());
    }

    #[test]
    fn arguments_are_checked() {
        use clap::Parser;
        let parse = |list: &[&str]| RenderArgs::try_parse_from([&["render"], list].concat());
        let args = parse(&["m.map", "--at", "1,2,3", "-o", "v.png", "--scale", "2"]).unwrap();
        assert_eq!(
            (args.map, args.out, args.scale),
            ("m.map".into(), "v.png".into(), 2)
        );
        assert_eq!(args.camera, parse_camera("1,2,3").unwrap());
        let west_of_the_map = parse(&["m.map", "--at", "-0.5,2,180", "--out", "v.png"]).unwrap();
        assert_eq!(west_of_the_map.camera.x, -Fixed::HALF);
        assert_eq!(west_of_the_map.scale, 1);
        assert!(parse(&["m.map", "-o", "v.png"]).is_err());
        assert!(parse(&["m.map", "--at", "1,2", "-o", "v.png"]).is_err());
        assert!(parse(&["m.map", "--at", "1,2,3", "-o", "v.png", "--scale", "9"]).is_err());
        assert!(parse(&["m.map", "--at", "1,2,3", "-o", "v.png", "--fly"]).is_err());
    }

    #[test]
    fn png_pixels_go_through_the_palette_and_scale() {
        let mut vga = MockVga::new();
        vga.palette[7] = [10, 20, 30];
        vga.pixels[0] = 7;
        let rgb = frame_rgb(&vga, 2);
        assert_eq!(rgb.len(), 640 * 400 * 3);
        assert_eq!(&rgb[0..6], &[10, 20, 30, 10, 20, 30]);
        assert_eq!(&rgb[640 * 3..640 * 3 + 3], &[10, 20, 30]);
        assert_eq!(&rgb[6..9], &[0, 0, 0]);
        assert!(encode_png(&vga, 0).is_err());
        assert_eq!(&encode_png(&vga, 1).unwrap()[1..4], b"PNG");
    }
}
