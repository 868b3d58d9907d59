/* MAGICRAY.EXE's main image: its code segment (CS) and the data segment (DS = ES = SS).
 *
 * Both start at offset 0, so each may be up to 64 KiB: the code segment holds .text; the
 * data segment holds, from __cold_window on, .rodata, .data, .bss and the stack. Below
 * __cold_window lies the cold image's data (src/dos/cold.ld; the build passes the window's
 * size with --defsym). Their address ranges overlap on purpose (the build passes
 * --no-check-sections); code is only ever reached through CS and data only through DS, ES
 * or SS. The tools wrap both images in an MZ header, the packed far data in front of them
 * (see README.md, "Memory map", and src/dos/segments.rs).
 */
ENTRY(_start)

STACK_SIZE = 0xBC00;   /* 47 KiB: checked by the stack canary and the deepest-use report; the
                          menus segment loads a saved game through a 14 KiB buffer on it,
                          below the play loop's 28 KiB frame */

SECTIONS
{
    .text 0 : {
        KEEP(*(.text.start))
        *(.text .text.*)
    }
    __text_end = .;

    .rodata __cold_window : ALIGN(16) { *(.rodata .rodata.*) }
    .data : ALIGN(4) {
        KEEP(*(.data.segment_table))  /* patched by the tools: where the other segments are */
        *(.data .data.*)
        KEEP(*(.image_end_marker))  /* the last bytes of the file: start-up checks them */
    }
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

/* The 64 KiB limits are checked by `tools exe`, which names every size when one is exceeded. */
