/* The near segment of MAGICRAY.EXE: one 64 KiB segment that CS, DS, ES and SS all point at.
 *
 * Offsets start at 0 (an .EXE has no PSP inside its segment). The tools wrap this image in an
 * MZ header; the packed far data is placed in front of it in the load module, so it never
 * competes with the near segment for its 64 KiB. See README.md, "Memory map".
 */
ENTRY(_start)

STACK_SIZE = 0x5000;   /* 20 KiB: checked by the stack canary and the deepest-use report */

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

/* The 64 KiB limit is checked by `tools exe`, which names every size when it is exceeded. */
