//! PNG import: turns wall and sprite art into the pack's 64x64 column-major palette indices.
//!
//! Artists work in any PNG flavour (indexed, grey, true colour, with or without alpha); the
//! game has one 256-colour palette. Every pixel is mapped to the palette's nearest colour
//! ([`crate::palette::nearest`]). Sprites keep "no pixel" as [`TRANSPARENT`]: a pixel whose
//! alpha is under half, or one of exactly the palette's transparent colour (magenta), becomes
//! index 255. Walls have no holes: their alpha is ignored.
//!
//! The result is stored column by column (texel (col, row) at `col * 64 + row`) because the
//! renderer draws a wall or sprite one screen column at a time from one 64-byte run.

use std::collections::HashMap;
use std::io::Cursor;
use std::path::Path;

use magic_rays::texture::TEXTURE_SIDE;

use crate::palette::{Rgb, TRANSPARENT, TRANSPARENT_RGB};

/// Bytes of one imported texture: 64 columns of 64 texels.
pub const TEXELS: usize = TEXTURE_SIDE * TEXTURE_SIDE;

/// A 64x64 texture in palette indices, column-major.
pub type Texels = [u8; TEXELS];

/// What the art is for, which decides how transparency is treated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArtKind {
    /// A wall, door or switch texture: opaque.
    Wall,
    /// A sprite: transparent pixels become [`TRANSPARENT`].
    Sprite,
}

impl ArtKind {
    fn noun(self) -> &'static str {
        match self {
            Self::Wall => "wall texture",
            Self::Sprite => "sprite",
        }
    }
}

/// Maps PNG art onto one palette, remembering the colours it has matched.
pub struct Importer {
    palette: [Rgb; 256],
    matches: HashMap<Rgb, u8>,
}

impl Importer {
    /// An importer for `palette`.
    pub fn new(palette: [Rgb; 256]) -> Self {
        Self {
            palette,
            matches: HashMap::new(),
        }
    }

    /// The palette index nearest to `colour`, never [`TRANSPARENT`].
    pub fn index_of(&mut self, colour: Rgb) -> u8 {
        let palette = &self.palette;
        *self
            .matches
            .entry(colour)
            .or_insert_with(|| crate::palette::nearest(palette, colour))
    }

    /// Reads and imports the PNG file at `path`; errors name the file.
    pub fn import_file(&mut self, path: &Path, kind: ArtKind) -> Result<Texels, String> {
        let name = path.display().to_string();
        let bytes = std::fs::read(path).map_err(|error| format!("{name}: cannot read: {error}"))?;
        self.import_bytes(&bytes, &name, kind)
    }

    /// Imports PNG data; `name` is the file named in errors.
    pub fn import_bytes(
        &mut self,
        bytes: &[u8],
        name: &str,
        kind: ArtKind,
    ) -> Result<Texels, String> {
        let side = TEXTURE_SIDE as u32;
        let wrong_size = |(width, height): (u32, u32)| {
            format!(
                "{name}: a {} must be {side}x{side} pixels, this one is {width}x{height}",
                kind.noun()
            )
        };
        // The header's size is checked before decoding, so an image too large to decode is
        // still refused for its size.
        if let Some(size) = header_size(bytes).filter(|&size| size != (side, side)) {
            return Err(wrong_size(size));
        }
        let (width, height, pixels) =
            decode_rgba(bytes).map_err(|error| format!("{name}: not a PNG file ({error})"))?;
        if (width, height) != (side, side) {
            return Err(wrong_size((width, height)));
        }
        let mut texels = [0u8; TEXELS];
        for (i, &[r, g, b, alpha]) in pixels.iter().enumerate() {
            let (row, column) = (i / TEXTURE_SIDE, i % TEXTURE_SIDE);
            let colour = [r, g, b];
            let transparent = alpha < 128 || colour == TRANSPARENT_RGB;
            texels[column * TEXTURE_SIDE + row] = if kind == ArtKind::Sprite && transparent {
                TRANSPARENT
            } else {
                self.index_of(colour)
            };
        }
        Ok(texels)
    }
}

/// The most pixels [`decode_rgba`] decodes: far more than any art (64x64), and few enough
/// that a header claiming a huge image cannot make the tools allocate gigabytes (a fuzzing
/// find: a 64x553648128 header asked for 132 GiB).
pub const MAX_DECODED_PIXELS: u64 = 1 << 20;

/// The width and height in a PNG's header, read without decoding the pixels.
fn header_size(bytes: &[u8]) -> Option<(u32, u32)> {
    let reader = png::Decoder::new(Cursor::new(bytes)).read_info().ok()?;
    let info = reader.info();
    Some((info.width, info.height))
}

/// Decodes any PNG of at most [`MAX_DECODED_PIXELS`] into its size and RGBA pixels, row by
/// row.
pub fn decode_rgba(bytes: &[u8]) -> Result<(u32, u32, Vec<[u8; 4]>), String> {
    let mut decoder = png::Decoder::new(Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let mut reader = decoder.read_info().map_err(|error| error.to_string())?;
    let (width, height) = (reader.info().width, reader.info().height);
    if u64::from(width) * u64::from(height) > MAX_DECODED_PIXELS {
        return Err(format!(
            "the image is {width}x{height} pixels, more than the {MAX_DECODED_PIXELS} this reads"
        ));
    }
    let size = reader
        .output_buffer_size()
        .ok_or("the image is too large")?;
    let mut buffer = vec![0u8; size];
    let frame = reader
        .next_frame(&mut buffer)
        .map_err(|error| error.to_string())?;
    let data = &buffer[..frame.buffer_size()];
    let pixels = match frame.color_type {
        png::ColorType::Grayscale => data.iter().map(|&v| [v, v, v, 255]).collect(),
        png::ColorType::GrayscaleAlpha => data
            .chunks_exact(2)
            .map(|p| [p[0], p[0], p[0], p[1]])
            .collect(),
        png::ColorType::Rgb => data
            .chunks_exact(3)
            .map(|p| [p[0], p[1], p[2], 255])
            .collect(),
        png::ColorType::Rgba => data
            .chunks_exact(4)
            .map(|p| [p[0], p[1], p[2], p[3]])
            .collect(),
        png::ColorType::Indexed => return Err("an indexed image was not expanded".into()),
    };
    Ok((frame.width, frame.height, pixels))
}
