//! Assembling the compiled scalers into a DOS block: the code each routine is made of, and
//! the block's size. It runs once, at start-up, in the cold image (the main image calls it
//! through the far call of [`super::super::segments`]), so none of it takes the main code
//! segment's room.

use magic_rays::hardware::paragraphs;
use magic_rays::texture::TEXTURE_SIDE;
use magic_rays::view::{VIEW_HEIGHT, WallSpan, span_of_half};

use super::super::far::FarBlock;
use super::super::int21::{self, DosError};
use super::super::planar::ROW_BYTES;
use super::{CLIPPED_SLOTS, MAX_HALF, ScalerEntry, Scalers, WHOLE_SLOTS, clipped_half};

/// `mov al, byte ptr [bx + disp8]`: 8A /r with ModRM mod=01 reg=AL rm=[BX] (DS), then the
/// texel.
const LOAD_TEXEL: [u8; 2] = [0x8A, 0x47];
/// `mov ax, word ptr [bx + disp8]`: 8B /r with ModRM mod=01 reg=AX rm=[BX], then the texel:
/// that texel in AL and the next in AH, two texels for one instruction.
const LOAD_TEXEL_PAIR: [u8; 2] = [0x8B, 0x47];
/// `mov byte ptr gs:[di + disp16], al`: the GS prefix, 88 /r with ModRM mod=10 reg=AL rm=[DI],
/// then the row's offset.
const STORE_PIXEL: [u8; 3] = [0x65, 0x88, 0x85];
/// [`STORE_PIXEL`]'s ModRM byte with AH (reg=100) instead of AL.
const STORE_FROM_AH: u8 = 0xA5;
/// `retf`: back to the far caller.
const FAR_RETURN: u8 = 0xCB;

/// The most bytes the scaler for `half` takes: a store per row, a load per texel (at most
/// one per row, at most the texture's 64, and at most one per texture row the walk reads:
/// its last row is `(rows - 1) * v_step` past its first, which passes at most that over
/// 65536 (rounded down) plus one starts of texture rows) and the return.
const fn scaler_bytes(half: u16) -> usize {
    let span = span_of_half(half);
    let rows = (span.y_end - span.y_start) as usize;
    let reached = (rows - 1) * span.v_step as usize / (1 << 16) + 2;
    let mut loads = rows;
    if reached < loads {
        loads = reached;
    }
    if TEXTURE_SIDE < loads {
        loads = TEXTURE_SIDE;
    }
    rows * (STORE_PIXEL.len() + 2) + loads * (LOAD_TEXEL.len() + 1) + 1
}

/// The bytes of the largest scaler, the buffer each one is assembled in: the clipped walls'
/// largest bound is the lowest clipped half's.
const LARGEST_SCALER: usize = {
    let (whole, clipped) = (scaler_bytes(MAX_HALF), scaler_bytes(MAX_HALF + 1));
    if whole > clipped { whole } else { clipped }
};

/// The half height of the scaler in table slot `slot`, if the slot has one.
const fn half_in_slot(slot: usize) -> Option<u16> {
    if slot < WHOLE_SLOTS {
        if slot > 0 { Some(slot as u16) } else { None }
    } else {
        let half = clipped_half(slot - WHOLE_SLOTS);
        if half > MAX_HALF { Some(half) } else { None }
    }
}

/// Paragraphs of the scalers of the table's first `slots` slots, each from a paragraph's
/// start.
const fn block_paragraphs(slots: usize) -> u16 {
    let mut total = 0;
    let mut slot = 0;
    while slot < slots {
        if let Some(half) = half_in_slot(slot) {
            total += paragraphs(scaler_bytes(half) as u32);
        }
        slot += 1;
    }
    assert!(
        total <= u16::MAX as u32,
        "a DOS block is at most 65535 paragraphs"
    );
    total as u16
}

/// Paragraphs of the whole walls' scalers.
const WHOLE_PARAGRAPHS: u16 = block_paragraphs(WHOLE_SLOTS);
/// Paragraphs of every scaler, the clipped walls' too.
const ALL_PARAGRAPHS: u16 = block_paragraphs(WHOLE_SLOTS + CLIPPED_SLOTS);

impl Scalers {
    /// Allocates a DOS block and generates every scaler into it; if DOS has no block that
    /// large, the whole walls' scalers alone, into a block of their size.
    pub fn generate() -> Result<Self, DosError> {
        let (base, size, slots) = match int21::allocate(ALL_PARAGRAPHS) {
            Ok(base) => (base, ALL_PARAGRAPHS, WHOLE_SLOTS + CLIPPED_SLOTS),
            Err(_) => (
                int21::allocate(WHOLE_PARAGRAPHS)?,
                WHOLE_PARAGRAPHS,
                WHOLE_SLOTS,
            ),
        };
        let mut block = Block {
            // SAFETY: DOS just gave this program a block of `size` paragraphs at `base`.
            far: unsafe { FarBlock::new(base, u32::from(size) * 16) },
            base,
            used: 0,
        };
        let mut table = [ScalerEntry::NONE; WHOLE_SLOTS + CLIPPED_SLOTS];
        let mut code = [0u8; LARGEST_SCALER];
        for (slot, entry) in table.iter_mut().take(slots).enumerate() {
            if let Some(half) = half_in_slot(slot) {
                block.add(half, &mut code, entry);
            }
        }
        Ok(Self {
            table,
            clipped_too: slots > WHOLE_SLOTS,
        })
    }
}

/// The DOS block the scalers are written into.
struct Block {
    far: FarBlock,
    /// The block's segment.
    base: u16,
    /// The paragraphs filled.
    used: u16,
}

impl Block {
    /// Assembles the scaler for `half` (in `code`) into the next paragraphs and points
    /// `entry` at it. (The block is sized by `scaler_bytes`, which bounds what `assemble`
    /// writes; were it short, `entry` would be left without a scaler.)
    #[inline(never)]
    fn add(&mut self, half: u16, code: &mut [u8; LARGEST_SCALER], entry: &mut ScalerEntry) {
        let length = assemble(&span_of_half(half), code);
        let written = code
            .get(..length)
            .map(|bytes| self.far.copy_in(u32::from(self.used) * 16, bytes));
        if written != Some(Ok(())) {
            return;
        }
        *entry = ScalerEntry {
            offset: 0,
            segment: self.base + self.used,
        };
        self.used += paragraphs(length as u32) as u16;
    }
}

/// Writes the scaler of a wall's `span` (`clipped` to the view or whole) into `code` and
/// returns its length: the `Screen` walk (from the first row's texture row, adding the step
/// each row), one store a row (at the row's offset from the top of the column) and a load
/// where the row's texel is in neither AL nor AH.
fn assemble(span: &WallSpan, code: &mut [u8; LARGEST_SCALER]) -> usize {
    // `code` holds the largest scaler, so no write falls off its end.
    let mut free = code.iter_mut();
    let mut emit = |bytes: &[u8]| {
        // The bytes lead the zip, so it stops without taking a slot past the last byte.
        for (&byte, slot) in bytes.iter().zip(&mut free) {
            *slot = byte;
        }
    };
    // The texel of each row, as the `Screen` walk reads them.
    let mut walk = [0u8; VIEW_HEIGHT as usize];
    let rows = &mut walk[..usize::from(span.y_end - span.y_start)];
    let mut v = span.v_start;
    for texel in rows.iter_mut() {
        *texel = ((v >> 16) as usize % TEXTURE_SIDE) as u8;
        v = v.wrapping_add(span.v_step);
    }
    // What AL and AH hold. A row whose texel neither holds loads it into AL, with the next
    // texel into AH if the walk reads that one too (a wall walks its texels upwards, so it
    // reads it next, and a stretched one reads each in turn): a load for every two texels
    // then.
    let mut held: [Option<u8>; 2] = [None, None];
    for (y, &texel) in (span.y_start..).zip(rows.iter()) {
        let in_ah = if held[0] == Some(texel) {
            false
        } else if held[1] == Some(texel) {
            true
        } else {
            if texel < TEXTURE_SIDE as u8 - 1 && rows.iter().any(|&later| later == texel + 1) {
                emit(&[LOAD_TEXEL_PAIR[0], LOAD_TEXEL_PAIR[1], texel]);
                held = [Some(texel), Some(texel + 1)];
            } else {
                emit(&[LOAD_TEXEL[0], LOAD_TEXEL[1], texel]);
                held[0] = Some(texel);
            }
            false
        };
        let [low, high] = (y * ROW_BYTES).to_le_bytes();
        let mod_rm = if in_ah { STORE_FROM_AH } else { STORE_PIXEL[2] };
        let store = [STORE_PIXEL[0], STORE_PIXEL[1], mod_rm, low, high];
        emit(&store);
    }
    emit(&[FAR_RETURN]);
    LARGEST_SCALER - free.len()
}
