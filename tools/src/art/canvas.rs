//! The art generator's drawing surface and helpers: a 64x64 image of palette indices.
//!
//! Art is drawn in palette indices, never in RGB, so the PNGs hold exact palette colours and
//! import back to the same indices. Shading works along the palette's hue ramps: a helper
//! like [`Canvas::shift`] moves a pixel a few steps darker or lighter within its own ramp, so
//! bevels and noise can be laid over whatever was drawn first. Everything is deterministic:
//! randomness comes from the seeded [`Rng`], and the only maths used beyond `+ - * /` is
//! `sqrt` (exactly rounded by IEEE 754) and the series in [`sin_cos`], so the same bytes come
//! out on every host.

use crate::palette::{RAMP_STEPS, Ramp, TRANSPARENT, ramp, ramp_of};

/// Side of every generated image in pixels.
pub const SIDE: i32 = 64;

/// A colour given as a step of a palette ramp, so it can be shaded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tone {
    /// The hue ramp.
    pub ramp: Ramp,
    /// The brightness step, 0 (darkest) to `RAMP_STEPS - 1`.
    pub step: u8,
}

impl Tone {
    /// The tone at `step` of `ramp`.
    pub const fn new(ramp: Ramp, step: u8) -> Tone {
        Tone { ramp, step }
    }

    /// This tone's palette index.
    pub const fn index(self) -> u8 {
        ramp(self.ramp, self.step)
    }

    /// The same hue `delta` steps lighter (or darker when negative), kept within the ramp.
    pub fn shifted(self, delta: i32) -> Tone {
        let step = (i32::from(self.step) + delta).clamp(0, i32::from(RAMP_STEPS) - 1);
        Tone::new(self.ramp, step as u8)
    }
}

/// A 64x64 image of palette indices, row by row; [`TRANSPARENT`] marks empty sprite pixels.
#[derive(Clone, PartialEq, Eq)]
pub struct Canvas {
    pixels: Vec<u8>,
}

impl Canvas {
    /// A canvas filled with one palette index.
    pub fn filled(index: u8) -> Canvas {
        Canvas {
            pixels: vec![index; (SIDE * SIDE) as usize],
        }
    }

    /// An empty sprite canvas: every pixel [`TRANSPARENT`].
    pub fn transparent() -> Canvas {
        Canvas::filled(TRANSPARENT)
    }

    /// The palette indices, row by row from the top.
    pub fn pixels(&self) -> &[u8] {
        &self.pixels
    }

    /// The pixel at (`x`, `y`), or `None` outside the canvas.
    pub fn get(&self, x: i32, y: i32) -> Option<u8> {
        Self::offset(x, y).map(|offset| self.pixels[offset])
    }

    /// Sets the pixel at (`x`, `y`); pixels outside the canvas are ignored.
    pub fn set(&mut self, x: i32, y: i32, index: u8) {
        if let Some(offset) = Self::offset(x, y) {
            self.pixels[offset] = index;
        }
    }

    /// Sets the pixel at (`x` wrapped around the width, `y`): for textures that tile
    /// horizontally along a wall.
    pub fn set_wrapped(&mut self, x: i32, y: i32, index: u8) {
        self.set(x.rem_euclid(SIDE), y, index);
    }

    fn offset(x: i32, y: i32) -> Option<usize> {
        ((0..SIDE).contains(&x) && (0..SIDE).contains(&y)).then(|| (y * SIDE + x) as usize)
    }

    /// Fills the half-open rectangle `x0..x1` by `y0..y1`, clipped to the canvas.
    pub fn fill_rect(&mut self, x0: i32, y0: i32, x1: i32, y1: i32, index: u8) {
        for y in y0..y1 {
            for x in x0..x1 {
                self.set(x, y, index);
            }
        }
    }

    /// Moves the pixel at (`x`, `y`) `delta` steps lighter within its ramp (darker when
    /// negative). Pixels outside the ramps (black, extras, transparent) stay as they are.
    pub fn shift(&mut self, x: i32, y: i32, delta: i32) {
        let Some(index) = self.get(x, y) else { return };
        if let Some((ramp_kind, step)) = ramp_of(index) {
            self.set(x, y, Tone::new(ramp_kind, step).shifted(delta).index());
        }
    }

    /// [`Canvas::shift`] over the half-open rectangle `x0..x1` by `y0..y1`.
    pub fn shift_rect(&mut self, x0: i32, y0: i32, x1: i32, y1: i32, delta: i32) {
        for y in y0..y1 {
            for x in x0..x1 {
                self.shift(x, y, delta);
            }
        }
    }

    /// A raised bevel on the rectangle `x0..x1` by `y0..y1`: its top and left edges, `width`
    /// pixels wide, are lightened by `delta` steps and its bottom and right edges darkened,
    /// as if lit from the top left. A negative `delta` makes a recess.
    pub fn bevel(&mut self, x0: i32, y0: i32, x1: i32, y1: i32, width: i32, delta: i32) {
        for y in y0..y1 {
            for x in x0..x1 {
                let from_start = (x - x0).min(y - y0);
                let from_end = (x1 - 1 - x).min(y1 - 1 - y);
                if from_start < width && from_start <= from_end {
                    self.shift(x, y, delta);
                } else if from_end < width {
                    self.shift(x, y, -delta);
                }
            }
        }
    }

    /// Subtle noise: each pixel of the rectangle moves up or down one step with the given
    /// chance in percent, and two steps with a tenth of it.
    pub fn noise(&mut self, rng: &mut Rng, x0: i32, y0: i32, x1: i32, y1: i32, percent: u32) {
        for y in y0..y1 {
            for x in x0..x1 {
                let roll = rng.below(1000);
                let delta = if roll < percent {
                    2
                } else if roll < percent * 10 {
                    1
                } else {
                    continue;
                };
                let sign = if rng.below(2) == 0 { 1 } else { -1 };
                self.shift(x, y, sign * delta);
            }
        }
    }

    /// A filled ellipse centred on (`cx`, `cy`) with radii `rx` and `ry` (pixel centres
    /// inside are painted).
    pub fn ellipse(&mut self, cx: f64, cy: f64, rx: f64, ry: f64, index: u8) {
        self.for_ellipse(cx, cy, rx, ry, |canvas, x, y, _| canvas.set(x, y, index));
    }

    /// Calls `paint` with each pixel inside the ellipse and the surface normal there of the
    /// ellipsoid it is the outline of (x right, y up, z toward the viewer).
    pub fn for_ellipse(
        &mut self,
        cx: f64,
        cy: f64,
        rx: f64,
        ry: f64,
        mut paint: impl FnMut(&mut Canvas, i32, i32, [f64; 3]),
    ) {
        let top = (cy - ry).floor() as i32;
        let bottom = (cy + ry).ceil() as i32;
        let left = (cx - rx).floor() as i32;
        let right = (cx + rx).ceil() as i32;
        for y in top..=bottom {
            for x in left..=right {
                let nx = (f64::from(x) + 0.5 - cx) / rx;
                let ny = (cy - f64::from(y) - 0.5) / ry;
                let squared = nx * nx + ny * ny;
                if squared <= 1.0 {
                    paint(self, x, y, [nx, ny, (1.0 - squared).sqrt()]);
                }
            }
        }
    }

    /// A lit ellipsoid: an ellipse in `tone`, shaded by [`light`] from its surface normals.
    pub fn shaded_ellipse(&mut self, cx: f64, cy: f64, rx: f64, ry: f64, tone: Tone) {
        self.for_ellipse(cx, cy, rx, ry, |canvas, x, y, normal| {
            canvas.set(x, y, tone.shifted(light(normal)).index());
        });
    }

    /// A lit vertical cylinder seen from the side: columns `cx - radius .. cx + radius`, rows
    /// `y0..y1`, in `tone`, lighter on the left and darker on the right.
    pub fn cylinder(&mut self, cx: f64, y0: i32, y1: i32, radius: f64, tone: Tone) {
        let left = (cx - radius).floor() as i32;
        let right = (cx + radius).ceil() as i32;
        for x in left..right {
            let nx = (f64::from(x) + 0.5 - cx) / radius;
            if nx.abs() > 1.0 {
                continue;
            }
            let index = tone
                .shifted(light([nx, 0.0, (1.0 - nx * nx).sqrt()]))
                .index();
            for y in y0..y1 {
                self.set(x, y, index);
            }
        }
    }

    /// A one-pixel line from (`x0`, `y0`) to (`x1`, `y1`), both ends included.
    pub fn line(&mut self, x0: i32, y0: i32, x1: i32, y1: i32, index: u8) {
        let steps = (x1 - x0).abs().max((y1 - y0).abs()).max(1);
        for step in 0..=steps {
            let x = x0 + ((x1 - x0) * step * 2 + steps).div_euclid(2 * steps);
            let y = y0 + ((y1 - y0) * step * 2 + steps).div_euclid(2 * steps);
            self.set(x, y, index);
        }
    }

    /// Draws a small picture given as text rows: each character found in `key` paints its
    /// index, any other character (e.g. `.`) leaves the pixel alone. The top-left character
    /// lands on (`x`, `y`).
    pub fn stamp(&mut self, x: i32, y: i32, rows: &[&str], key: &[(char, u8)]) {
        for (dy, row) in rows.iter().enumerate() {
            for (dx, character) in row.chars().enumerate() {
                if let Some(&(_, index)) = key.iter().find(|(name, _)| *name == character) {
                    self.set(x + dx as i32, y + dy as i32, index);
                }
            }
        }
    }

    /// Darkens by `delta` steps every drawn sprite pixel that touches a transparent pixel or
    /// the canvas edge (except the bottom edge the figure stands on): a soft outline that
    /// keeps sprites readable against any wall.
    pub fn outline(&mut self, delta: i32) {
        let before = self.clone();
        for y in 0..SIDE {
            for x in 0..SIDE {
                if before.get(x, y) == Some(TRANSPARENT) {
                    continue;
                }
                let touches_empty = [(-1, 0), (1, 0), (0, -1), (0, 1)].iter().any(|(dx, dy)| {
                    let (nx, ny) = (x + dx, y + dy);
                    ny < SIDE && before.get(nx, ny).is_none_or(|index| index == TRANSPARENT)
                });
                if touches_empty {
                    self.shift(x, y, -delta);
                }
            }
        }
    }
}

/// The direction light comes from (x right, y up, z toward the viewer): the upper left front.
const LIGHT: [f64; 3] = [-0.55, 0.45, 0.7];

/// How many ramp steps to lighten (positive) or darken a surface with this unit normal
/// (x right, y up, z toward the viewer): a surface facing the viewer keeps its tone, one
/// facing the light gains two steps, one facing away loses up to five.
pub fn light(normal: [f64; 3]) -> i32 {
    let length = (LIGHT[0] * LIGHT[0] + LIGHT[1] * LIGHT[1] + LIGHT[2] * LIGHT[2]).sqrt();
    let facing: f64 = (0..3).map(|axis| normal[axis] * LIGHT[axis] / length).sum();
    (5.0 * (facing - 0.6)).round().max(-5.0) as i32
}

/// The sine and cosine of an angle in degrees, from a Taylor series after reducing the
/// angle to -180..180: plain arithmetic only, so the result is the same on every host
/// (the platform's `sin` may differ in the last bit).
pub fn sin_cos(degrees: f64) -> (f64, f64) {
    let reduced = degrees - 360.0 * (degrees / 360.0).round();
    let radians = reduced * std::f64::consts::PI / 180.0;
    let mut sine = 0.0;
    let mut cosine = 0.0;
    let mut term = 1.0;
    for power in 0..30 {
        if power % 2 == 0 {
            cosine += term;
        } else {
            sine += term;
        }
        term *= radians / f64::from(power + 1);
        if power % 2 == 1 {
            term = -term;
        }
    }
    (sine, cosine)
}

/// A small deterministic random number generator (xorshift32): same seed, same art.
pub struct Rng(u32);

impl Rng {
    /// A generator started from `seed` (zero is replaced, as xorshift cannot leave it).
    pub fn new(seed: u32) -> Rng {
        Rng(if seed == 0 { 0x9E37_79B9 } else { seed })
    }

    /// The next 32 random bits.
    pub fn next_u32(&mut self) -> u32 {
        let mut state = self.0;
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        self.0 = state;
        state
    }

    /// A number in `0..bound` (`bound` > 0).
    pub fn below(&mut self, bound: u32) -> u32 {
        self.next_u32() % bound
    }

    /// A number in `low..=high`.
    pub fn between(&mut self, low: i32, high: i32) -> i32 {
        low + self.below((high - low + 1) as u32) as i32
    }
}

/// Smooth random values over the canvas (value noise on a coarse grid, interpolated), used
/// for weathering and moss. Wraps horizontally so tiled textures stay seamless.
pub struct ValueNoise {
    cell: i32,
    grid: Vec<f64>,
    columns: i32,
}

impl ValueNoise {
    /// Noise with features about `cell` pixels across (`cell` divides 64).
    pub fn new(rng: &mut Rng, cell: i32) -> ValueNoise {
        let columns = SIDE / cell;
        let rows = columns + 1;
        let grid = (0..columns * rows)
            .map(|_| f64::from(rng.below(1001)) / 1000.0)
            .collect();
        ValueNoise {
            cell,
            grid,
            columns,
        }
    }

    /// The noise value, 0 to 1, at pixel (`x`, `y`).
    pub fn at(&self, x: i32, y: i32) -> f64 {
        let cell_x = x.div_euclid(self.cell);
        let cell_y = y.clamp(0, SIDE - 1).div_euclid(self.cell);
        let fx = smooth(f64::from(x.rem_euclid(self.cell)) / f64::from(self.cell));
        let fy = smooth(f64::from(y.clamp(0, SIDE - 1) % self.cell) / f64::from(self.cell));
        let value = |column: i32, row: i32| {
            self.grid[(row * self.columns + column.rem_euclid(self.columns)) as usize]
        };
        let top = value(cell_x, cell_y) * (1.0 - fx) + value(cell_x + 1, cell_y) * fx;
        let bottom = value(cell_x, cell_y + 1) * (1.0 - fx) + value(cell_x + 1, cell_y + 1) * fx;
        top * (1.0 - fy) + bottom * fy
    }
}

/// Smoothstep, so value noise has no visible grid.
fn smooth(t: f64) -> f64 {
    t * t * (3.0 - 2.0 * t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sin_cos_matches_known_values() {
        for (degrees, sine, cosine) in [
            (0.0, 0.0, 1.0),
            (30.0, 0.5, 0.866_025_403_784_438_6),
            (90.0, 1.0, 0.0),
            (
                -135.0,
                -std::f64::consts::FRAC_1_SQRT_2,
                -std::f64::consts::FRAC_1_SQRT_2,
            ),
            (450.0, 1.0, 0.0),
        ] {
            let (s, c) = sin_cos(degrees);
            assert!((s - sine).abs() < 1e-12, "sin {degrees}");
            assert!((c - cosine).abs() < 1e-12, "cos {degrees}");
        }
    }

    #[test]
    fn bevel_lightens_top_left_and_darkens_bottom_right() {
        let tone = Tone::new(Ramp::Grey, 8);
        let mut canvas = Canvas::filled(tone.index());
        canvas.bevel(10, 10, 20, 20, 1, 2);
        assert_eq!(canvas.get(10, 15), Some(tone.shifted(2).index()));
        assert_eq!(canvas.get(15, 10), Some(tone.shifted(2).index()));
        assert_eq!(canvas.get(19, 15), Some(tone.shifted(-2).index()));
        assert_eq!(canvas.get(15, 19), Some(tone.shifted(-2).index()));
        assert_eq!(canvas.get(15, 15), Some(tone.index()));
        assert_eq!(canvas.get(9, 9), Some(tone.index()));
    }

    #[test]
    fn line_covers_both_ends() {
        let mut canvas = Canvas::transparent();
        canvas.line(3, 4, 20, 9, 7);
        assert_eq!(canvas.get(3, 4), Some(7));
        assert_eq!(canvas.get(20, 9), Some(7));
    }

    #[test]
    fn rng_is_seeded() {
        let first: Vec<u32> = (0..4).map(|_| Rng::new(5).next_u32()).collect();
        assert!(first.windows(2).all(|pair| pair[0] == pair[1]));
        let mut rng = Rng::new(5);
        let sequence: Vec<u32> = (0..4).map(|_| rng.next_u32()).collect();
        assert_ne!(sequence[0], sequence[1]);
    }
}
