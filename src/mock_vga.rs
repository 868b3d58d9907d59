//! A mock VGA for host tests: the 64000-byte mode 13h frame and its palette, in plain arrays.
//!
//! It implements [`Screen`] with only [`Screen::put_pixel`], so every drawing call goes
//! through the trait's default bodies, the reference behaviour that the DOS frame's fast
//! paths must match. `put_pixel` panics on a coordinate outside the frame, which turns
//! "the renderer never writes outside the frame" into something a test can check.
//!
//! Frames are compared by [`MockVga::hash`] (FNV-1a, the same hash the DOS self-test
//! computes over VGA memory) and inspected in small tests by [`MockVga::column_runs`].
//! Writing a PNG needs `std`, so it lives in the tools (`magic_rays_tools::preview`).

use crate::hash::fnv1a;
use crate::screen::{FRAME_BYTES, HEIGHT, Screen, WIDTH};
use crate::texture::NoPlace;

/// A 320x200 frame of palette indices and a 256-colour palette of 8-bit RGB.
#[derive(Clone)]
pub struct MockVga {
    /// The pixels, row by row from the top, as in VGA memory at segment 0xA000.
    pub pixels: [u8; FRAME_BYTES],
    /// The palette: RGB, 0..=255 per channel.
    pub palette: [[u8; 3]; 256],
}

impl Default for MockVga {
    fn default() -> Self {
        Self::new()
    }
}

/// A run of equal pixels down one column: rows `start..end` all have `colour`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Run {
    /// The palette index of the run.
    pub colour: u8,
    /// The first row.
    pub start: u16,
    /// One past the last row.
    pub end: u16,
}

/// The runs of one column, top to bottom; made by [`MockVga::column_runs`].
pub struct ColumnRuns<'a> {
    vga: &'a MockVga,
    x: u16,
    y: u16,
}

impl Iterator for ColumnRuns<'_> {
    type Item = Run;

    fn next(&mut self) -> Option<Run> {
        if usize::from(self.y) >= HEIGHT {
            return None;
        }
        let start = self.y;
        let colour = self.vga.pixel(self.x, start);
        while usize::from(self.y) < HEIGHT && self.vga.pixel(self.x, self.y) == colour {
            self.y += 1;
        }
        Some(Run {
            colour,
            start,
            end: self.y,
        })
    }
}

impl MockVga {
    /// A black frame with an all-black palette.
    pub const fn new() -> Self {
        Self {
            pixels: [0; FRAME_BYTES],
            palette: [[0; 3]; 256],
        }
    }

    /// The palette index at (x, y); panics outside the frame.
    pub fn pixel(&self, x: u16, y: u16) -> u8 {
        self.pixels[Self::index(x, y)]
    }

    /// Sets every pixel to `colour`.
    pub fn fill(&mut self, colour: u8) {
        self.pixels.fill(colour);
    }

    /// FNV-1a of the 64000 pixel bytes (the palette is not included).
    pub fn hash(&self) -> u32 {
        fnv1a(&self.pixels)
    }

    /// The runs of equal colour down column `x`, top to bottom.
    pub fn column_runs(&self, x: u16) -> ColumnRuns<'_> {
        assert!(usize::from(x) < WIDTH, "column {x} is outside the frame");
        ColumnRuns { vga: self, x, y: 0 }
    }

    /// The byte offset of (x, y); panics outside the frame.
    fn index(x: u16, y: u16) -> usize {
        let (x, y) = (usize::from(x), usize::from(y));
        assert!(
            x < WIDTH && y < HEIGHT,
            "pixel ({x}, {y}) is outside the 320x200 frame"
        );
        y * WIDTH + x
    }
}

impl Screen for MockVga {
    type Place = NoPlace;

    fn put_pixel(&mut self, x: u16, y: u16, colour: u8) {
        self.pixels[Self::index(x, y)] = colour;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_read_back_as_runs() {
        let mut vga = MockVga::new();
        vga.fill_column(5, 10, 20, 7);
        let runs: [Run; 3] = [
            Run {
                colour: 0,
                start: 0,
                end: 10,
            },
            Run {
                colour: 7,
                start: 10,
                end: 20,
            },
            Run {
                colour: 0,
                start: 20,
                end: 200,
            },
        ];
        assert!(vga.column_runs(5).eq(runs));
        assert_eq!(vga.pixel(5, 10), 7);
        assert_eq!(vga.pixel(4, 10), 0);
    }

    #[test]
    #[should_panic(expected = "outside")]
    fn writes_outside_the_frame_panic() {
        MockVga::new().put_pixel(320, 0, 1);
    }

    #[test]
    fn hash_covers_every_pixel() {
        let mut vga = MockVga::new();
        let blank = vga.hash();
        vga.put_pixel(319, 199, 1);
        assert_ne!(vga.hash(), blank);
    }
}
