//! The game's one 256-colour VGA palette, colour matching and shade tables.
//!
//! The game draws everything in palette indices, so the palette decides what art can look
//! like. It is built from [`RAMP_COUNT`] hue ramps (greys, stone, brown, red, blue, ...) of
//! [`RAMP_STEPS`] brightness steps each, dark to light, so every colour has darker siblings
//! of the same hue: that is what makes the shade table for east/west wall faces work and
//! what lets the art generator shade shapes by moving along a ramp ([`ramp`]).
//!
//! Layout: index 0 is black; indices `1..=240` are the ramps (ramp `r`, step `s` at
//! `1 + r * 16 + s`); `241..=254` are a few vivid extra colours ([`Extra`]); index 255 is
//! [`TRANSPARENT`], magenta, used by no art. Every channel is a multiple of 4, so the DOS
//! side's conversion to the DAC's 6 bits (`>> 2`) loses nothing. The palette is computed with
//! integers only, so it is the same bytes on every run and every host.

/// One colour, 8 bits per channel.
pub type Rgb = [u8; 3];

/// The palette index sprites use for "no pixel".
pub const TRANSPARENT: u8 = 255;

/// The colour stored at [`TRANSPARENT`]: magenta, which no art uses.
pub const TRANSPARENT_RGB: Rgb = [252, 0, 252];

/// Brightness steps in each hue ramp, darkest first.
pub const RAMP_STEPS: u8 = 16;

/// Number of hue ramps in the palette.
pub const RAMP_COUNT: u8 = 15;

/// The palette index of the first ramp's darkest step.
const FIRST_RAMP_INDEX: u8 = 1;

/// The palette index of the first [`Extra`] colour.
const FIRST_EXTRA_INDEX: u8 = FIRST_RAMP_INDEX + RAMP_COUNT * RAMP_STEPS;

/// A hue ramp of the palette; [`ramp`] gives the index of one of its steps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ramp {
    /// Neutral grey, from near black to near white.
    Grey,
    /// Slightly warm grey for stone blocks.
    Stone,
    /// Brown for wood and leather.
    Brown,
    /// Red for bricks, blood and banners.
    Red,
    /// Saturated blue for blue stone.
    Blue,
    /// Greyish blue for steel and metal plates.
    Steel,
    /// Green for plants.
    Green,
    /// Olive green for moss.
    Moss,
    /// Tan or ochre for sandstone.
    Tan,
    /// Skin tones.
    Flesh,
    /// Gold and yellow for treasure and keys.
    Gold,
    /// Orange for flames and rust.
    Orange,
    /// Purple for banners and gems.
    Purple,
    /// Teal for lamps' glass and signs.
    Teal,
    /// Khaki for uniforms.
    Khaki,
}

impl Ramp {
    /// Every ramp, in palette order.
    pub const ALL: [Ramp; RAMP_COUNT as usize] = [
        Ramp::Grey,
        Ramp::Stone,
        Ramp::Brown,
        Ramp::Red,
        Ramp::Blue,
        Ramp::Steel,
        Ramp::Green,
        Ramp::Moss,
        Ramp::Tan,
        Ramp::Flesh,
        Ramp::Gold,
        Ramp::Orange,
        Ramp::Purple,
        Ramp::Teal,
        Ramp::Khaki,
    ];

    /// The ramp's anchors: its darkest colour (step 0), its base colour (step 10) and its
    /// lightest colour (step 15). The steps between are interpolated.
    const fn anchors(self) -> [Rgb; 3] {
        match self {
            Ramp::Grey => [[12, 12, 12], [148, 148, 148], [240, 240, 240]],
            Ramp::Stone => [[16, 14, 12], [136, 128, 116], [224, 216, 200]],
            Ramp::Brown => [[20, 12, 4], [128, 80, 40], [212, 164, 112]],
            Ramp::Red => [[24, 4, 4], [172, 32, 24], [252, 140, 124]],
            Ramp::Blue => [[4, 8, 32], [40, 64, 180], [152, 176, 252]],
            Ramp::Steel => [[12, 16, 24], [92, 116, 148], [200, 216, 236]],
            Ramp::Green => [[4, 20, 4], [40, 136, 40], [164, 236, 144]],
            Ramp::Moss => [[12, 16, 4], [92, 112, 40], [188, 204, 124]],
            Ramp::Tan => [[28, 20, 8], [184, 148, 88], [248, 228, 180]],
            Ramp::Flesh => [[36, 16, 12], [208, 144, 112], [252, 220, 196]],
            Ramp::Gold => [[32, 20, 0], [220, 168, 24], [252, 244, 164]],
            Ramp::Orange => [[32, 8, 0], [224, 112, 16], [252, 204, 124]],
            Ramp::Purple => [[16, 4, 24], [120, 48, 148], [220, 168, 240]],
            Ramp::Teal => [[0, 20, 20], [24, 136, 128], [152, 232, 224]],
            Ramp::Khaki => [[16, 16, 8], [120, 116, 84], [212, 208, 176]],
        }
    }
}

/// A few vivid colours outside the ramps, at the end of the palette.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Extra {
    /// Pure white.
    White,
    /// Glowing yellow-white lamp light.
    LampLight,
    /// Bright yellow.
    Yellow,
    /// Bright red, for lights and the first-aid cross.
    BrightRed,
    /// Bright green, for the exit sign.
    BrightGreen,
    /// Bright blue.
    BrightBlue,
    /// Bright cyan.
    Cyan,
    /// Dark navy, for deep shadows in blue art.
    Navy,
    /// Very dark brown, for the darkest wood grain and cracks.
    DarkBrown,
    /// Dark red, for blood and shadowed brick.
    DarkRed,
    /// Pinkish red, for lips and highlights.
    Pink,
    /// Silver, for keys and polished metal highlights.
    Silver,
    /// Deep gold shadow.
    DeepGold,
    /// Near black with a blue tint, for gun metal.
    GunMetal,
}

impl Extra {
    /// Every extra colour, in palette order.
    pub const ALL: [Extra; 14] = [
        Extra::White,
        Extra::LampLight,
        Extra::Yellow,
        Extra::BrightRed,
        Extra::BrightGreen,
        Extra::BrightBlue,
        Extra::Cyan,
        Extra::Navy,
        Extra::DarkBrown,
        Extra::DarkRed,
        Extra::Pink,
        Extra::Silver,
        Extra::DeepGold,
        Extra::GunMetal,
    ];

    /// This colour's RGB value.
    const fn rgb(self) -> Rgb {
        match self {
            Extra::White => [252, 252, 252],
            Extra::LampLight => [252, 248, 200],
            Extra::Yellow => [252, 236, 0],
            Extra::BrightRed => [252, 0, 0],
            Extra::BrightGreen => [0, 252, 0],
            Extra::BrightBlue => [0, 64, 252],
            Extra::Cyan => [0, 232, 252],
            Extra::Navy => [0, 0, 72],
            Extra::DarkBrown => [40, 24, 8],
            Extra::DarkRed => [96, 0, 0],
            Extra::Pink => [240, 120, 144],
            Extra::Silver => [208, 212, 220],
            Extra::DeepGold => [120, 80, 0],
            Extra::GunMetal => [28, 32, 40],
        }
    }

    /// This colour's palette index.
    pub const fn index(self) -> u8 {
        FIRST_EXTRA_INDEX + self as u8
    }
}

/// The palette index of step `step` (0 = darkest, clamped to `RAMP_STEPS - 1`) of `ramp`.
pub const fn ramp(ramp: Ramp, step: u8) -> u8 {
    let step = if step >= RAMP_STEPS {
        RAMP_STEPS - 1
    } else {
        step
    };
    FIRST_RAMP_INDEX + ramp as u8 * RAMP_STEPS + step
}

/// The ramp and step of a palette index, or `None` for black, the extras and
/// [`TRANSPARENT`]: the inverse of [`ramp`].
pub fn ramp_of(index: u8) -> Option<(Ramp, u8)> {
    let offset = index.checked_sub(FIRST_RAMP_INDEX)?;
    let ramp_kind = *Ramp::ALL.get(usize::from(offset / RAMP_STEPS))?;
    Some((ramp_kind, offset % RAMP_STEPS))
}

/// The step of a ramp that holds its base colour.
const BASE_STEP: u8 = 10;

/// Linear interpolation between two channel values, `t` out of `span`, rounded down to a
/// multiple of 4 so the DAC conversion is exact.
fn mix(from: u8, to: u8, t: u32, span: u32) -> u8 {
    let value = (u32::from(from) * (span - t) + u32::from(to) * t + span / 2) / span;
    (value.min(252) & !3) as u8
}

/// The colour of step `step` of `ramp`.
fn ramp_colour(ramp: Ramp, step: u8) -> Rgb {
    let [dark, base, light] = ramp.anchors();
    let (from, to, t, span) = if step <= BASE_STEP {
        (dark, base, u32::from(step), u32::from(BASE_STEP))
    } else {
        (
            base,
            light,
            u32::from(step - BASE_STEP),
            u32::from(RAMP_STEPS - 1 - BASE_STEP),
        )
    };
    [0, 1, 2].map(|channel| mix(from[channel], to[channel], t, span))
}

/// The game palette: 256 colours, index 0 is black; index 255 is reserved as the sprites'
/// transparent colour (magenta, which no art uses).
pub fn game_palette() -> [Rgb; 256] {
    let mut palette = [[0u8; 3]; 256];
    for ramp_kind in Ramp::ALL {
        for step in 0..RAMP_STEPS {
            palette[usize::from(ramp(ramp_kind, step))] = ramp_colour(ramp_kind, step);
        }
    }
    for extra in Extra::ALL {
        palette[usize::from(extra.index())] = extra.rgb();
    }
    palette[usize::from(TRANSPARENT)] = TRANSPARENT_RGB;
    palette
}

/// Perceptual weights of the red, green and blue channels in colour distances.
const CHANNEL_WEIGHTS: [u32; 3] = [3, 4, 2];

/// The weighted squared distance between two colours.
fn distance(a: Rgb, b: Rgb) -> u32 {
    (0..3)
        .map(|channel| {
            let difference = u32::from(a[channel].abs_diff(b[channel]));
            CHANNEL_WEIGHTS[channel] * difference * difference
        })
        .sum()
}

/// The luminance of a colour, in thousandths of full scale times 255 (integer Rec. 601
/// weights), used to compare brightness.
pub fn luminance(colour: Rgb) -> u32 {
    299 * u32::from(colour[0]) + 587 * u32::from(colour[1]) + 114 * u32::from(colour[2])
}

/// The index of the best colour among those `allowed`, by weighted distance; ties go to the
/// lowest index. Never [`TRANSPARENT`].
fn nearest_where(palette: &[Rgb; 256], colour: Rgb, allowed: impl Fn(Rgb) -> bool) -> u8 {
    let mut best = 0u8;
    let mut best_distance = u32::MAX;
    for index in 0..TRANSPARENT {
        let candidate = palette[usize::from(index)];
        if !allowed(candidate) {
            continue;
        }
        let candidate_distance = distance(candidate, colour);
        if candidate_distance < best_distance {
            best = index;
            best_distance = candidate_distance;
        }
    }
    best
}

/// The index of the nearest palette colour to `colour` (weighted squared distance in RGB,
/// weights 3:4:2), never returning [`TRANSPARENT`]. Ties go to the lowest index.
pub fn nearest(palette: &[Rgb; 256], colour: Rgb) -> u8 {
    nearest_where(palette, colour, |_| true)
}

/// For each index, the index of the nearest colour to that colour at `percent`% brightness
/// (the shade table used for east/west wall faces: about 70%). [`TRANSPARENT`] maps to itself.
///
/// Only colours no brighter than the original are candidates, so a shaded colour is never
/// lighter than its source even where the palette has no exact match (index 0, black, is
/// always a candidate).
pub fn shade_table(palette: &[Rgb; 256], percent: u8) -> [u8; 256] {
    let mut table = [0u8; 256];
    for (index, entry) in table.iter_mut().enumerate() {
        if index == usize::from(TRANSPARENT) {
            *entry = TRANSPARENT;
            continue;
        }
        let source = palette[index];
        let scale = |channel: u8| ((u32::from(channel) * u32::from(percent) + 50) / 100) as u8;
        let darkened = source.map(scale);
        let limit = luminance(source);
        *entry = nearest_where(palette, darkened, |candidate| luminance(candidate) <= limit);
    }
    table
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn black_first_magenta_last_and_dac_exact() {
        let palette = game_palette();
        assert_eq!(palette[0], [0, 0, 0]);
        assert_eq!(palette[usize::from(TRANSPARENT)], TRANSPARENT_RGB);
        for colour in palette {
            for channel in colour {
                assert_eq!(channel & 3, 0, "{colour:?} loses bits in the DAC");
            }
        }
    }

    #[test]
    fn no_art_colour_equals_transparent() {
        let palette = game_palette();
        for colour in &palette[..usize::from(TRANSPARENT)] {
            assert_ne!(*colour, TRANSPARENT_RGB);
        }
    }

    #[test]
    fn nearest_of_every_colour_is_that_colour() {
        let palette = game_palette();
        for colour in &palette[..usize::from(TRANSPARENT)] {
            let found = nearest(&palette, *colour);
            assert_eq!(palette[usize::from(found)], *colour);
        }
    }

    #[test]
    fn nearest_never_returns_transparent() {
        let palette = game_palette();
        assert_ne!(nearest(&palette, TRANSPARENT_RGB), TRANSPARENT);
    }

    #[test]
    fn ramps_go_from_dark_to_light() {
        let palette = game_palette();
        for ramp_kind in Ramp::ALL {
            for step in 1..RAMP_STEPS {
                let darker = palette[usize::from(ramp(ramp_kind, step - 1))];
                let lighter = palette[usize::from(ramp(ramp_kind, step))];
                assert!(
                    luminance(darker) < luminance(lighter),
                    "{ramp_kind:?} step {step}"
                );
            }
        }
    }

    #[test]
    fn shade_table_darkens() {
        let palette = game_palette();
        let table = shade_table(&palette, 70);
        assert_eq!(table[usize::from(TRANSPARENT)], TRANSPARENT);
        for index in 0..usize::from(TRANSPARENT) {
            let shaded = usize::from(table[index]);
            assert_ne!(shaded, usize::from(TRANSPARENT));
            assert!(luminance(palette[shaded]) <= luminance(palette[index]));
        }
    }

    #[test]
    fn shade_table_keeps_ramps_in_their_hue() {
        // A mid-bright ramp colour darkened by 30% has a darker sibling in the same ramp that
        // is much closer than any other hue, so the table should stay inside the ramp.
        let palette = game_palette();
        let table = shade_table(&palette, 70);
        for ramp_kind in Ramp::ALL {
            let base = ramp(ramp_kind, BASE_STEP);
            let shaded = table[usize::from(base)];
            assert!(shaded < base, "{ramp_kind:?}");
            assert!(shaded >= ramp(ramp_kind, 0), "{ramp_kind:?} left its ramp");
        }
    }

    #[test]
    fn ramp_of_inverts_ramp() {
        for ramp_kind in Ramp::ALL {
            for step in 0..RAMP_STEPS {
                assert_eq!(ramp_of(ramp(ramp_kind, step)), Some((ramp_kind, step)));
            }
        }
        assert_eq!(ramp_of(0), None);
        assert_eq!(ramp_of(Extra::White.index()), None);
        assert_eq!(ramp_of(TRANSPARENT), None);
    }

    #[test]
    fn ramp_steps_hold_their_anchor_colours() {
        let palette = game_palette();
        for ramp_kind in Ramp::ALL {
            let [dark, base, light] = ramp_kind.anchors();
            let rounded = |colour: Rgb| colour.map(|channel| channel.min(252) & !3);
            assert_eq!(palette[usize::from(ramp(ramp_kind, 0))], rounded(dark));
            assert_eq!(
                palette[usize::from(ramp(ramp_kind, BASE_STEP))],
                rounded(base)
            );
            assert_eq!(
                palette[usize::from(ramp(ramp_kind, RAMP_STEPS - 1))],
                rounded(light)
            );
        }
    }

    #[test]
    fn deterministic() {
        assert_eq!(game_palette(), game_palette());
        let palette = game_palette();
        assert_eq!(shade_table(&palette, 70), shade_table(&palette, 70));
    }
}
