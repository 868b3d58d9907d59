//! Compiled scalers: one routine of machine code per wall height, generated at start-up.
//!
//! The core rounds every wall to an even height `2 * half` and derives its texture walk from
//! `half` alone ([`magic_rays::render::walls`]), so the texel each row of a wall shows is
//! known in advance for every height. For each `half` in `1..=`[`MAX_HALF`] (every wall
//! that fits the view) this module writes a routine that draws such a column straight from
//! that knowledge, as Wolf3D did: for each row, `mov gs:[di + y * 80], al` (view row `y` of
//! a plane) and, where the texel changes, a load before it, then `retf`. A load of a word,
//! `mov ax, [bx + texel]`, brings two neighbouring texels (AL and AH), so a stretched wall,
//! which reads each texel in turn, loads once every two texels. A pixel costs one
//! instruction and a texel at most one more; the stepping loop they replaced took four a
//! pixel.
//!
//! Walls taller than the view are clipped to its 160 rows, and the core keeps their half
//! height only to 1/32 of the power of two below it (82, 84, .., 126, then 128, 132, .., 252,
//! then 256, 264, ..), so few clipped heights occur. A second set of routines draws the
//! clipped walls of those halves up to [`MAX_CLIPPED_HALF`], the same way.
//!
//! The routines live in a DOS memory block (the code segment has no room for them): one for
//! all of them if DOS has it, or else one for the whole walls' alone, and then clipped walls
//! are left to the caller's other code (the run-length code of [`super::vga`]) and the game
//! plays on. Each routine starts a paragraph, so each is entered by a far call to its own
//! segment at offset 0, through the far pointer its table entry holds ([`ScalerEntry`]). A
//! routine reads the column's 64 texels at DS:BX (a texture column of the pack in place, or
//! a near copy in the data segment, whichever DS its caller sets), writes to VGA
//! memory the wall's rows of the column whose top byte (view row 0) DI points at, so the
//! caller works out no row, changes AX alone and keeps the stack as it found it.

use magic_rays::view::HORIZON;

/// The assembler of the scalers: built into the cold image alone, which generates them for
/// both (see [`super::segments`]).
#[cfg(feature = "cold")]
mod assembler;

/// The tallest scaler's half height: a wall of `2 * MAX_HALF` rows fills the view.
pub const MAX_HALF: u16 = HORIZON;

/// The tallest clipped wall with a scaler, as a half height: the player's collision square
/// keeps the eye at least 0.3 tiles from a wall's face, which a ray at the view's edge (33.4°
/// off the view's direction) meets at a perpendicular distance of at least `0.3 * cos 33.4°`,
/// about 0.25 tiles; a wall there is about 807 rows high, half 403, which the core keeps as
/// 400. Nearer walls, if any, are left to the caller's other code.
pub const MAX_CLIPPED_HALF: u16 = 400;

/// The clipped halves of one octave that get a slot in the table: the core keeps a clipped
/// half to 1/32 of the power of two below it, so its bits below the 5 after the leading one
/// are 0 (see [`clipped_slot`]).
const CLIPPED_STEPS: u32 = 32;

/// The octave the clipped slots start in: halves `2^6 = 64..128` (the first clipped half
/// there is 82; the slots of 64..80 stay empty).
const FIRST_CLIPPED_OCTAVE: u32 = 6;

/// The slots of the clipped walls' table, up to [`MAX_CLIPPED_HALF`]'s.
const CLIPPED_SLOTS: usize = match clipped_slot(MAX_CLIPPED_HALF as u32) {
    Some(slot) => slot + 1,
    None => panic!("MAX_CLIPPED_HALF is in no clipped slot"),
};

/// The slot of the clipped half `half` in the table: 32 a clipped octave, from
/// [`FIRST_CLIPPED_OCTAVE`] up, and in its octave the 5 bits after the leading one (the bits
/// the core keeps). `None` below the first octave.
const fn clipped_slot(half: u32) -> Option<usize> {
    let Some(log2) = half.checked_ilog2() else {
        return None;
    };
    let Some(octave) = log2.checked_sub(FIRST_CLIPPED_OCTAVE) else {
        return None;
    };
    Some((CLIPPED_STEPS * octave + (half >> (octave + 1)) - CLIPPED_STEPS) as usize)
}

/// The half height clipped slot `slot` stands for ([`clipped_slot`]'s inverse).
const fn clipped_half(slot: usize) -> u16 {
    let octave = slot as u32 / CLIPPED_STEPS;
    ((CLIPPED_STEPS + slot as u32 % CLIPPED_STEPS) << (octave + 1)) as u16
}

/// The table's slots for whole walls, by half height (slot 0 empty); the clipped walls'
/// slots ([`clipped_slot`]) follow.
const WHOLE_SLOTS: usize = MAX_HALF as usize + 1;

/// Where a scaler is, as the far pointer that `call far [bx]` reads: offset, then segment.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct ScalerEntry {
    /// Always 0: every scaler starts a segment of its own.
    offset: u16,
    /// The scaler's segment; 0 for a slot without one.
    segment: u16,
}

#[cfg(feature = "cold")]
impl ScalerEntry {
    /// A slot without a scaler.
    const NONE: Self = Self {
        offset: 0,
        segment: 0,
    };
}

/// The scalers of every whole wall height and of the clipped heights, in far memory.
pub struct Scalers {
    /// Where the scalers are: for whole walls by half height, then for clipped walls by
    /// [`clipped_slot`] (empty if DOS had no room for them).
    table: [ScalerEntry; WHOLE_SLOTS + CLIPPED_SLOTS],
    /// Whether DOS had room for the clipped walls' scalers too.
    #[cfg_attr(
        not(feature = "cold"),
        expect(dead_code, reason = "the self-test reads it, in the cold image")
    )]
    clipped_too: bool,
}

impl Scalers {
    #[cfg(feature = "cold")]
    /// Whether the clipped walls have scalers too (DOS had room for them), or only the whole
    /// walls (and clipped walls are drawn by the caller's other code).
    pub const fn clipped_too(&self) -> bool {
        self.clipped_too
    }

    /// The scaler that draws a wall of half height `half` (the core's
    /// [`span_of_half`](magic_rays::view::span_of_half)), if there is one: every whole wall's, and a clipped wall's if DOS had
    /// room for those and `half` is one the core gives, up to [`MAX_CLIPPED_HALF`]. It draws
    /// the wall's view rows of the column whose view row 0 DI points at.
    #[inline(always)]
    pub fn for_half(&self, half: u16) -> Option<&ScalerEntry> {
        let slot = if half <= MAX_HALF {
            usize::from(half)
        } else {
            let slot = clipped_slot(u32::from(half))?;
            if clipped_half(slot) != half {
                return None;
            }
            WHOLE_SLOTS + slot
        };
        self.table.get(slot).filter(|entry| entry.segment != 0)
    }
}
