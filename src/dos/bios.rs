//! Video BIOS services through INT 10h: the video mode and the VGA check.

use core::arch::asm;

/// BIOS video mode 13h: 320x200, 256 colours, linear at segment 0xA000.
pub const MODE_13H: u8 = 0x13;

/// Sets a BIOS video mode (AH=00h).
pub fn set_mode(mode: u8) {
    // SAFETY: INT 10h AH=00h only reprograms the video hardware; old BIOSes may clobber
    // general registers, so all are marked clobbered, and SI and BP (which LLVM reserves)
    // are saved by the block itself.
    unsafe {
        asm!(
            "push si",
            "push bp",
            "int 0x10",
            "pop bp",
            "pop si",
            inout("ax") u16::from(mode) => _,
            out("bx") _, out("cx") _, out("dx") _, out("di") _,
        );
    }
}

/// The current BIOS video mode (AH=0Fh).
pub fn mode() -> u8 {
    let ax: u16;
    // SAFETY: INT 10h AH=0Fh only reports the mode in AL (columns in AH, page in BH).
    unsafe {
        asm!("push bp", "int 0x10", "pop bp", inout("ax") 0x0F00u16 => ax, out("bx") _);
    }
    ax as u8
}

/// Display combination codes (INT 10h AX=1A00h, BL) that mean a VGA is active.
const VGA_MONO: u8 = 0x07;
const VGA_COLOUR: u8 = 0x08;

/// Whether the active display is a VGA (INT 10h AX=1A00h, "read display combination").
/// Only VGA BIOSes support that call: they answer with AL = 1Ah.
pub fn has_vga() -> bool {
    let ax: u16;
    let bx: u16;
    // SAFETY: INT 10h AX=1A00h only reports the display combination in AL and BX.
    unsafe {
        asm!("push bp", "int 0x10", "pop bp", inout("ax") 0x1A00u16 => ax, out("bx") bx);
    }
    ax as u8 == 0x1A && matches!(bx as u8, VGA_MONO | VGA_COLOUR)
}
