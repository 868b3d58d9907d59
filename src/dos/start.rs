//! Start-up: the entry point, the near segments' layout, the PSP and the memory block.
//!
//! The MZ header (written by `tools exe`) starts the program with CS = the code segment,
//! SS = the data segment, SP at the top of the stack, and DS = ES = the PSP. The load module
//! holds the packed far data first, then the two near segments, each up to 64 KiB:
//!
//! ```text
//! PSP (256 bytes) | load guard | far data (the pack) | code segments | data segment: rodata, data | bss | stack
//! ^psp            ^psp + 0x10  ^psp + 0x18           ^CS             ^DS = ES = SS
//! ```
//!
//! DOS starts the load guard (written by `tools exe`, see `tools/src/mz.rs`), which checks
//! the end marker at the very end of the file's data (a file cut short exits at once with
//! code 9 and a message) and jumps to `_start`. `_start` points DS and ES at the data
//! segment, keeps it in the code segment for the interrupt handlers, clears the high half of
//! ESP, fills the stack with the canary byte (see [`super::stack`]), zeroes the bss and
//! calls [`dos_main`] with the PSP segment.

use core::arch::{asm, global_asm};

use magic_rays::program_file::{END_MARKER, LOAD_GUARD_PARAGRAPHS};

use super::far::FarBlock;
use super::int21;
use super::segments::{NearLayout, Startup};
use super::{app, stack};

global_asm!(
    ".section .text.start, \"ax\"",
    ".globl _start",
    "_start:",
    "movw %ss, %ax",
    "movw %ds, %bx",
    "movw %ax, %ds",
    "movw %ax, %es",
    "movw %ax, %cs:isr_data_segment",
    "cli",
    "movw %ax, %ss",
    "movl $__stack_top, %esp",
    "sti",
    "cld",
    "movw $__stack_bottom, %di",
    "movw $__stack_top, %cx",
    "subw %di, %cx",
    "movb ${canary}, %al",
    "rep stosb",
    "movw $__bss_start, %di",
    "movw $__bss_end, %cx",
    "subw %di, %cx",
    "xorb %al, %al",
    "rep stosb",
    "movzwl %bx, %ebx",
    "pushl %ebx",
    "calll {main}",
    "2:",
    "hlt",
    "jmp 2b",
    // The data segment, kept in the code segment for the interrupt handlers: they interrupt
    // code whose DS is anybody's, and reach their own data by loading DS from here.
    ".globl isr_data_segment",
    "isr_data_segment:",
    ".word 0",
    // The load guard checks that this was loaded: a file cut short lacks its last bytes.
    ".section .image_end_marker, \"aw\"",
    ".globl image_end_marker",
    "image_end_marker:",
    ".long {marker}",
    main = sym dos_main,
    canary = const stack::CANARY_BYTE,
    marker = const END_MARKER,
    options(att_syntax),
);

/// The code and data segments: CS and DS.
fn segments() -> (u16, u16) {
    let (cs, ds): (u16, u16);
    // SAFETY: reading CS and DS has no effect.
    unsafe {
        asm!(
            "mov {cs:x}, cs",
            "mov {ds:x}, ds",
            cs = out(reg) cs,
            ds = out(reg) ds,
            options(nomem, nostack, preserves_flags),
        );
    }
    (cs, ds)
}

/// The Rust entry point, called by `_start` with the PSP's segment.
extern "C" fn dos_main(psp: u32) -> ! {
    let psp = psp as u16;
    let (code, data) = segments();
    let layout = NearLayout::current();
    let data_paragraphs = layout.total.div_ceil(16) as u16;
    // SAFETY: the program's block starts at the PSP and the data segment, with its bss and
    // stack, is its last part; shrinking it to end right after the stack frees only memory
    // the program never uses.
    let shrunk = unsafe { int21::resize_block(psp, data + data_paragraphs - psp) };
    let far_start = psp + 0x10 + LOAD_GUARD_PARAGRAPHS;
    // SAFETY: DOS loaded the whole load module from PSP + 0x10 on; the far data is the part
    // of it below the code segment.
    let far_data = unsafe { FarBlock::new(far_start, u32::from(code - far_start) * 16) };
    let startup = Startup {
        psp,
        code,
        data,
        far_data,
    };
    app::run(&startup, shrunk.is_ok())
}
