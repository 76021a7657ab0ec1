/*
 * Memory map of the PIL image on the emulated MPS2 AN386 board (Cortex-M4F):
 * code and read-only data in the 4 MiB SSRAM at 0 (where the board fetches
 * the vector table from), data, bss and the stack in 128 KiB of the SRAM at
 * 0x20000000, the RAM figure of the part the cross build assumes
 * (firmware/port/cortexm/cortexm.ld). The stack is what is left above the
 * statics; the reset handler paints it (mps2_startup.c) for the high-water mark.
 */
ENTRY(Reset_Handler)

MEMORY
{
    CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4096K
    RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}

_estack = ORIGIN(RAM) + LENGTH(RAM);
_min_stack_size = 0x2000;

SECTIONS
{
    .isr_vector : ALIGN(4)
    {
        KEEP(*(.isr_vector))
    } > CODE

    .text : ALIGN(4)
    {
        *(.text .text.*)
        *(.rodata .rodata.*)
        *(.glue_7 .glue_7t .vfp11_veneer .v4_bx)
        . = ALIGN(4);
    } > CODE

    .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > CODE

    _sidata = LOADADDR(.data);
    .data : ALIGN(4)
    {
        _sdata = .;
        *(.data .data.*)
        . = ALIGN(4);
        _edata = .;
    } > RAM AT > CODE

    .bss (NOLOAD) : ALIGN(4)
    {
        _sbss = .;
        *(.bss .bss.*)
        *(COMMON)
        . = ALIGN(8);
        _ebss = .;
    } > RAM

    /* The painted stack runs from here to _estack. */
    _sstack = _ebss;
    ASSERT(_ebss + _min_stack_size <= _estack, "RAM overflow: statics leave less than the minimum stack")

    /DISCARD/ : { *(.note.GNU-stack) *(.gnu_debuglink) }
}
