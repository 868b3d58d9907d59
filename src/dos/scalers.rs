//! Compiled scalers: one routine of machine code per wall height, generated at start-up.
//!
//! The core rounds every wall to an even height `2 * half` and derives its texture walk from
//! `half` alone ([`magic_rays::render::walls`]), so the texel each row of a whole wall shows
//! is known in advance for every height. For each `half` in `1..=`[`MAX_HALF`] (every wall
//! that fits the view) this module writes a routine that draws such a column straight from
//! that knowledge, as Wolf3D did: for each row, `mov al, [si + texel]` when the texel
//! changes and `mov gs:[di + row * 80], al` (a row of a plane), then `retf`. A pixel costs
//! one instruction and a texel one more; the stepping loop they replaced took four a pixel.
//!
//! The routines live in a DOS memory block of their own (the code segment has no room for
//! them), each at the start of a paragraph, so each is entered by a far call to its own
//! segment at offset 0, through the far pointer its table entry holds ([`ScalerEntry`]). A
//! routine reads the column's 64 texels at SS:BP (SS is the near data segment), writes
//! through GS (VGA memory) from the page offset in DI down, changes AL alone and keeps the
//! stack as it found it.

use magic_rays::hardware::paragraphs;
use magic_rays::render::HORIZON;
use magic_rays::render::walls::{texture_row_at, texture_step};
use magic_rays::screen::TEXTURE_SIDE;

use super::far::FarBlock;
use super::int21::{self, DosError};
use super::vga::ROW_BYTES;

/// The tallest scaler's half height: a wall of `2 * MAX_HALF` rows fills the view.
pub const MAX_HALF: u16 = HORIZON;

/// `mov al, byte ptr [bp + disp8]`: 8A /r with ModRM mod=01 reg=AL rm=[BP] (SS by default),
/// then the texel.
const LOAD_TEXEL: [u8; 2] = [0x8A, 0x46];
/// `mov byte ptr gs:[di + disp16], al`: the GS prefix, 88 /r with ModRM mod=10 reg=AL rm=[DI],
/// then the row's offset.
const STORE_PIXEL: [u8; 3] = [0x65, 0x88, 0x85];
/// `retf`: back to the far caller.
const FAR_RETURN: u8 = 0xCB;

/// The most bytes the scaler for `half` takes: a store per row, a load per texel (at most
/// one per row and one per texture row), the return.
const fn scaler_bytes(half: u16) -> usize {
    let rows = 2 * half as usize;
    let loads = if rows < TEXTURE_SIDE {
        rows
    } else {
        TEXTURE_SIDE
    };
    rows * (STORE_PIXEL.len() + 2) + loads * (LOAD_TEXEL.len() + 1) + 1
}

/// The bytes of the largest scaler, the buffer each one is assembled in.
const LARGEST_SCALER: usize = scaler_bytes(MAX_HALF);

/// Paragraphs of the block that holds every scaler, each at a paragraph's start.
const BLOCK_PARAGRAPHS: u16 = {
    let mut total = 0;
    let mut half = 1;
    while half <= MAX_HALF {
        total += paragraphs(scaler_bytes(half) as u32);
        half += 1;
    }
    assert!(
        total <= u16::MAX as u32,
        "a DOS block is at most 65535 paragraphs"
    );
    total as u16
};

/// DOS's error "insufficient memory", for a block too small for what it must hold.
const INSUFFICIENT_MEMORY: DosError = DosError(8);

/// Where a scaler is, as the far pointer that `call far [bx]` reads: offset, then segment.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct ScalerEntry {
    /// Always 0: every scaler starts a segment of its own.
    offset: u16,
    /// The scaler's segment; 0 for a row count no whole wall has.
    segment: u16,
}

/// The walk a scaler draws, and where it is.
#[derive(Clone, Copy)]
struct Scaled {
    /// The first row's texture row (16.16).
    v: u32,
    /// The texture rows a row (16.16).
    v_step: u32,
    /// Where the scaler is.
    entry: ScalerEntry,
}

/// The scalers of every whole wall height, in far memory.
pub struct Scalers {
    /// By row count (`2 * half`): the walk of the scaler that draws that many rows.
    by_rows: [Scaled; 2 * MAX_HALF as usize + 1],
}

impl Scalers {
    /// Allocates a DOS block and generates every scaler into it.
    pub fn generate() -> Result<Self, DosError> {
        let base = int21::allocate(BLOCK_PARAGRAPHS)?;
        // SAFETY: DOS just gave this program a block of BLOCK_PARAGRAPHS paragraphs at `base`.
        let block = unsafe { FarBlock::new(base, u32::from(BLOCK_PARAGRAPHS) * 16) };
        let none = Scaled {
            v: 0,
            v_step: 0,
            entry: ScalerEntry {
                offset: 0,
                segment: 0,
            },
        };
        let mut by_rows = [none; 2 * MAX_HALF as usize + 1];
        let mut code = [0u8; LARGEST_SCALER];
        let mut paragraph = 0u16;
        for half in 1..=MAX_HALF {
            let length = assemble(half, &mut code);
            // The block was sized by `scaler_bytes`, which bounds what `assemble` writes.
            block
                .copy_in(u32::from(paragraph) * 16, &code[..length])
                .map_err(|_| INSUFFICIENT_MEMORY)?;
            let v_step = texture_step(u32::from(half));
            by_rows[usize::from(2 * half)] = Scaled {
                v: texture_row_at(HORIZON - half, v_step),
                v_step,
                entry: ScalerEntry {
                    offset: 0,
                    segment: base + paragraph,
                },
            };
            paragraph += paragraphs(length as u32) as u16;
        }
        Ok(Self { by_rows })
    }

    /// The scaler that draws `count` rows walked from `v` by `v_step`, if that is a whole
    /// wall's walk: `count = 2 * half` rows with the step and first texture row the core
    /// gives such a wall. A scaler draws exactly that walk from wherever DI points, so the
    /// rows it lands on do not matter.
    pub fn for_walk(&self, count: u16, v: u32, v_step: u32) -> Option<&ScalerEntry> {
        let scaled = self.by_rows.get(usize::from(count))?;
        (scaled.entry.segment != 0 && scaled.v == v && scaled.v_step == v_step)
            .then_some(&scaled.entry)
    }
}

/// Writes the scaler for `half` into `code` and returns its length: the `Screen` walk of a
/// whole wall `2 * half` rows tall (from its first row's texture row, adding the step each
/// row), one store a row and a load wherever the texel changes.
fn assemble(half: u16, code: &mut [u8; LARGEST_SCALER]) -> usize {
    let v_step = texture_step(u32::from(half));
    let mut v = texture_row_at(HORIZON - half, v_step);
    // `code` holds the largest scaler, so no write falls off its end.
    let mut free = code.iter_mut();
    let mut emit = |bytes: &[u8]| {
        // The bytes lead the zip, so it stops without taking a slot past the last byte.
        for (&byte, slot) in bytes.iter().zip(&mut free) {
            *slot = byte;
        }
    };
    let mut loaded = None;
    for row in 0..2 * half {
        let texel = ((v >> 16) as usize % TEXTURE_SIDE) as u8;
        if loaded != Some(texel) {
            emit(&[LOAD_TEXEL[0], LOAD_TEXEL[1], texel]);
            loaded = Some(texel);
        }
        let [low, high] = (row * ROW_BYTES).to_le_bytes();
        emit(&[STORE_PIXEL[0], STORE_PIXEL[1], STORE_PIXEL[2], low, high]);
        v = v.wrapping_add(v_step);
    }
    emit(&[FAR_RETURN]);
    LARGEST_SCALER - free.len()
}
