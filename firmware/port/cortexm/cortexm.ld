/*
 * Minimal Cortex-M4F memory map for the ADE cross build (scripts/cross.sh).
 * The sizes are those of a typical mid-range part (1 MiB flash, 128 KiB
 * SRAM); the build only needs the core to fit and the map to be realistic,
 * not a particular board.
 */
ENTRY(Reset_Handler)

MEMORY
{
    FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 1024K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}

/* Main stack at the top of SRAM; what is left below it is headroom. */
_estack = ORIGIN(RAM) + LENGTH(RAM);
_min_stack_size = 0x2000;

SECTIONS
{
    .isr_vector : ALIGN(4)
    {
        KEEP(*(.isr_vector))
    } > FLASH

    .text : ALIGN(4)
    {
        *(.text .text.*)
        *(.rodata .rodata.*)
        *(.glue_7 .glue_7t .vfp11_veneer .v4_bx)
        . = ALIGN(4);
    } > FLASH

    /* Unwind tables newlib's objects may carry; harmless when empty. */
    .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

    _sidata = LOADADDR(.data);
    .data : ALIGN(4)
    {
        _sdata = .;
        *(.data .data.*)
        . = ALIGN(4);
        _edata = .;
    } > RAM AT > FLASH

    .bss (NOLOAD) : ALIGN(4)
    {
        _sbss = .;
        *(.bss .bss.*)
        *(COMMON)
        . = ALIGN(4);
        _ebss = .;
    } > RAM

    /* Fail the link if the statics leave less than the minimum stack. */
    ASSERT(_ebss + _min_stack_size <= _estack, "RAM overflow: statics leave less than the minimum stack")

    /DISCARD/ : { *(.note.GNU-stack) *(.gnu_debuglink) }
}
