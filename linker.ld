/* The near segment of MAGICRAY.EXE: one 64 KiB segment that CS, DS, ES and SS all point at.
 *
 * Offsets start at 0 (an .EXE has no PSP inside its segment). The tools wrap this image in an
 * MZ header; the packed far data is placed in front of it in the load module, so it never
 * competes with the near segment for its 64 KiB. See README.md, "Memory map".
 */
ENTRY(_start)

STACK_SIZE = 0x5000;   /* 20 KiB: checked by the stack canary and the deepest-use report */
NEAR_LIMIT = 0x10000;  /* one real-mode segment */

SECTIONS
{
    . = 0;
    .text : {
        KEEP(*(.text.start))
        *(.text .text.*)
    }
    __text_end = .;
    .rodata : ALIGN(4) { *(.rodata .rodata.*) }
    .data : ALIGN(4) { *(.data .data.*) }
    . = ALIGN(16);
    __image_end = .;
    .bss (NOLOAD) : ALIGN(16) {
        __bss_start = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(16);
        __bss_end = .;
    }
    .stack (NOLOAD) : ALIGN(16) {
        __stack_bottom = .;
        . += STACK_SIZE;
        __stack_top = .;
    }
    /DISCARD/ : { *(.eh_frame*) *(.comment) *(.note*) }
}

ASSERT(__stack_top <= NEAR_LIMIT - 16,
       "near segment over 64 KiB: code + data + bss + stack must fit one segment (see the size report)")
