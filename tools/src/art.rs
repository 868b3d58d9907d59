//! The default art: a deterministic generator of the game's textures and sprites as PNGs.
//!
//! `tools art` draws every image in palette indices (see [`canvas`]) and writes it as a
//! true-colour PNG holding the exact palette colours, so importing maps each pixel back to
//! the index it was drawn with. Sprites are RGBA with alpha 0 where [`TRANSPARENT`] was
//! drawn; textures are RGB. Nothing is random at run time: each image has its own fixed
//! seed, so regenerating gives byte-identical files (a test checks the committed ones).
//!
//! What is drawn where: [`walls`] has the wall, door and exit textures, [`objects`] the
//! decorations and pickups, [`guard`] the two enemies (8 rotations of 5 walking frames, then
//! the fighting frames), [`weapons`] the player's weapons over the view, [`font`] the status
//! bar's font and icons (under `hud/`). Each sprite kind's files are named as
//! `packer::sprite_stems` says, in its frame order ([`sprite`] draws each frame). The
//! rotation convention is documented in [`guard`] and in `tools/assets/sprites/README.md`.
//!
//! `tools art --sheet FILE` also writes a contact sheet of the images, scaled up, to look at.

pub mod canvas;
pub mod font;
pub mod guard;
pub mod objects;
pub mod walls;
pub mod weapons;

use std::fs;
use std::path::{Path, PathBuf};

use canvas::{Canvas, SIDE};
use indicatif::ProgressBar;
use magic_rays::things::SpriteKind;

use crate::palette::{Rgb, TRANSPARENT, game_palette};
use crate::progress;

/// Whether an image is an opaque texture or a sprite with transparent pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A wall or door texture: written as RGB.
    Texture,
    /// A sprite: written as RGBA, alpha 0 for [`TRANSPARENT`] pixels.
    Sprite,
    /// A sheet of HUD art (font or icons): written as RGB, black being the background.
    Hud,
}

/// One generated image and where it goes under the art directory.
pub struct Artwork {
    /// The path under the art directory, with `/` separators, e.g. `textures/wall1.png`.
    pub path: String,
    /// Texture or sprite.
    pub kind: Kind,
    /// The image in palette indices.
    pub image: Canvas,
}

impl Artwork {
    fn texture(name: &str, image: Canvas) -> Artwork {
        Artwork {
            path: format!("textures/{name}.png"),
            kind: Kind::Texture,
            image,
        }
    }

    fn hud(name: &str, image: Canvas) -> Artwork {
        Artwork {
            path: format!("hud/{name}.png"),
            kind: Kind::Hud,
            image,
        }
    }

    fn sprite(name: &str, image: Canvas) -> Artwork {
        Artwork {
            path: format!("sprites/{name}.png"),
            kind: Kind::Sprite,
            image,
        }
    }
}

/// Every image of the default art, textures first, in a fixed order.
pub fn all_artwork() -> Vec<Artwork> {
    let textures = [
        ("wall1", walls::grey_stone()),
        ("wall2", walls::red_brick()),
        ("wall3", walls::blue_stone()),
        ("wall4", walls::wood_panels()),
        ("wall5", walls::mossy_stone()),
        ("wall6", walls::metal_plates()),
        ("wall7", walls::sandstone()),
        ("wall8", walls::banner()),
        ("door", walls::door()),
        ("jamb", walls::door_jamb()),
        ("locked", walls::locked_door()),
        ("exit", walls::exit_switch()),
    ];
    let mut artwork: Vec<Artwork> = textures
        .into_iter()
        .map(|(name, image)| Artwork::texture(name, image))
        .collect();
    for kind in SpriteKind::ALL {
        for (frame, stem) in crate::packer::sprite_stems(kind).iter().enumerate() {
            artwork.push(Artwork::sprite(stem, sprite(kind, frame as u16)));
        }
    }
    artwork.push(Artwork::hud("font_lo", font::font_sheet(0)));
    artwork.push(Artwork::hud("font_hi", font::font_sheet(1)));
    artwork.push(Artwork::hud("icons", font::icon_sheet()));
    artwork
}

/// Frame `frame` of sprite kind `kind`, in the frame layout of `magic_rays::things`.
pub fn sprite(kind: SpriteKind, frame: u16) -> Canvas {
    match kind {
        SpriteKind::Pillar => objects::pillar(),
        SpriteKind::Lamp => objects::lamp(),
        SpriteKind::Plant => objects::plant(),
        SpriteKind::Barrel => objects::barrel(),
        SpriteKind::Table => objects::table(),
        SpriteKind::Treasure => objects::treasure(),
        SpriteKind::Chest => objects::chest(),
        SpriteKind::Health => objects::health(),
        SpriteKind::KeyGold => objects::key(objects::KeyMetal::Gold),
        SpriteKind::KeySilver => objects::key(objects::KeyMetal::Silver),
        SpriteKind::Guard => guard::guard(&guard::GUARD, frame),
        SpriteKind::Elite => guard::guard(&guard::ELITE, frame),
        SpriteKind::Clip => objects::clip(),
        SpriteKind::MachineGun => objects::machine_gun(),
        SpriteKind::ChainGun => objects::chain_gun(),
        SpriteKind::Food => objects::food(),
        SpriteKind::Weapon => weapons::weapon(frame),
    }
}

/// The PNG file of one image: RGB for a texture, RGBA for a sprite, 64x64, 8 bits a channel.
pub fn encode_png(artwork: &Artwork, palette: &[Rgb; 256]) -> Result<Vec<u8>, String> {
    let with_alpha = artwork.kind == Kind::Sprite;
    let mut data = Vec::new();
    for &index in artwork.image.pixels() {
        data.extend_from_slice(&palette[usize::from(index)]);
        if with_alpha {
            data.push(if index == TRANSPARENT { 0 } else { 255 });
        }
    }
    let colour_type = if with_alpha {
        png::ColorType::Rgba
    } else {
        png::ColorType::Rgb
    };
    encode(SIDE as u32, SIDE as u32, colour_type, &data)
        .map_err(|error| format!("{}: {error}", artwork.path))
}

fn encode(
    width: u32,
    height: u32,
    colour_type: png::ColorType,
    data: &[u8],
) -> Result<Vec<u8>, png::EncodingError> {
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, width, height);
    encoder.set_color(colour_type);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header()?;
    writer.write_image_data(data)?;
    writer.finish()?;
    Ok(bytes)
}

/// Writes the images of `artwork` (see [`all_artwork`]) under `out_dir`, creating
/// `textures/`, `sprites/` and `hud/`, one step of `bar` a file ([`ProgressBar::hidden`] for
/// no bar). Returns how many files were written.
pub fn write_all(out_dir: &Path, artwork: &[Artwork], bar: &ProgressBar) -> Result<usize, String> {
    let palette = game_palette();
    for item in artwork {
        bar.set_message(item.path.clone());
        let path = out_dir.join(&item.path);
        if let Some(parent) = path.parent() {
            fs::create_dir_all(parent).map_err(|error| format!("{}: {error}", parent.display()))?;
        }
        crate::packer::write_atomically(&path, &encode_png(item, &palette)?)?;
        bar.inc(1);
    }
    Ok(artwork.len())
}

/// A contact sheet: the images whose path contains `filter`, eight to a row, each scaled
/// up `scale` times on a dark checkerboard (so transparency shows), as an RGB PNG.
pub fn contact_sheet(filter: &str, scale: u32) -> Result<Vec<u8>, String> {
    const COLUMNS: u32 = 8;
    const GAP: u32 = 4;
    let palette = game_palette();
    let chosen: Vec<Artwork> = all_artwork()
        .into_iter()
        .filter(|item| item.path.contains(filter))
        .collect();
    if chosen.is_empty() {
        return Err(format!("no image matches `{filter}`"));
    }
    let cell = SIDE as u32 * scale + GAP;
    let rows = (chosen.len() as u32).div_ceil(COLUMNS);
    let width = COLUMNS.min(chosen.len() as u32) * cell + GAP;
    let height = rows * cell + GAP;
    let mut data = vec![24u8; (width * height * 3) as usize];
    for (number, item) in chosen.iter().enumerate() {
        let left = GAP + (number as u32 % COLUMNS) * cell;
        let top = GAP + (number as u32 / COLUMNS) * cell;
        for y in 0..SIDE as u32 * scale {
            for x in 0..SIDE as u32 * scale {
                let index = item.image.pixels()[((y / scale) * SIDE as u32 + x / scale) as usize];
                let colour = if index == TRANSPARENT {
                    let checker = ((x / 8) + (y / 8)) % 2 == 0;
                    if checker { [56, 56, 64] } else { [80, 80, 88] }
                } else {
                    palette[usize::from(index)]
                };
                let offset = (((top + y) * width + left + x) * 3) as usize;
                data[offset..offset + 3].copy_from_slice(&colour);
            }
        }
    }
    encode(width, height, png::ColorType::Rgb, &data).map_err(|error| error.to_string())
}

/// The arguments of `tools art`.
#[derive(Debug, clap::Args)]
pub struct ArtArgs {
    /// Where to write textures/, sprites/ and hud/ [default: tools/assets/]
    #[arg(long, value_name = "DIR", conflicts_with = "sheet")]
    pub out: Option<PathBuf>,
    /// Instead, write a contact sheet PNG of the images to FILE
    #[arg(long, value_name = "FILE")]
    pub sheet: Option<PathBuf>,
    /// Only images whose path contains TEXT (with --sheet)
    #[arg(long = "match", value_name = "TEXT", requires = "sheet")]
    pub filter: Option<String>,
    /// Scale each image N times (with --sheet)
    #[arg(long, value_name = "N", default_value_t = 4, requires = "sheet",
          value_parser = clap::value_parser!(u32).range(1..=16))]
    pub scale: u32,
}

/// The `tools art` command: regenerates the default art into `tools/assets/` (or `--out DIR`)
/// with a bar over the files on stderr, or writes a contact sheet with `--sheet FILE`.
pub fn cli(args: ArtArgs) -> Result<(), String> {
    if let Some(sheet) = args.sheet {
        let filter = args.filter.unwrap_or_default();
        crate::packer::write_atomically(&sheet, &contact_sheet(&filter, args.scale)?)?;
        println!("wrote {}", sheet.display());
    } else {
        let out_dir = args.out.unwrap_or_else(crate::packer::assets_dir);
        let artwork = progress::during("drawing the images", all_artwork);
        let bar = progress::steps(artwork.len() as u64);
        let count = write_all(&out_dir, &artwork, &bar)?;
        bar.finish_and_clear();
        println!("wrote {count} images under {}", out_dir.display());
    }
    Ok(())
}
