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

use magic_rays::screen::TEXTURE_SIDE;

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
        let (width, height, pixels) =
            decode_rgba(bytes).map_err(|error| format!("{name}: not a PNG file ({error})"))?;
        if (width, height) != (TEXTURE_SIDE as u32, TEXTURE_SIDE as u32) {
            return Err(format!(
                "{name}: a {} must be {TEXTURE_SIDE}x{TEXTURE_SIDE} pixels, this one is {width}x{height}",
                kind.noun()
            ));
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

/// Decodes any PNG into its size and RGBA pixels, row by row.
pub fn decode_rgba(bytes: &[u8]) -> Result<(u32, u32, Vec<[u8; 4]>), String> {
    let mut decoder = png::Decoder::new(Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let mut reader = decoder.read_info().map_err(|error| error.to_string())?;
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
