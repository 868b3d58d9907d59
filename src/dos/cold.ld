/* MAGICRAY.EXE's cold image: a second code segment, and its data inside the shared data
 * segment.
 *
 * The code starts at offset 0 of its own segment, the far entry first (src/dos/cold.rs).
 * The data (.rodata, .data and .bss) lies at DS offsets 0 and up, the window the main image
 * leaves below its own data (linker.ld's __cold_window, which `tools exe` sets to this
 * image's __window_end). The .bss is zero because the file holds zeros there; this image
 * has no stack of its own: it runs on the main image's, which calls it.
 */
ENTRY(cold_entry)

SECTIONS
{
    .text 0 : {
        KEEP(*(.text.start))
        *(.text .text.*)
    }
    __text_end = .;

    .rodata 0 : ALIGN(16) { *(.rodata .rodata.*) }
    .data : ALIGN(4) { *(.data .data.*) }
    __image_end = .;
    .bss (NOLOAD) : ALIGN(4) { *(.bss .bss.* COMMON) }
    . = ALIGN(16);
    __window_end = .;
    /DISCARD/ : { *(.eh_frame*) *(.comment) *(.note*) }
}
