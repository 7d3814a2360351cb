/*
 * mps2_an386.ld - memory map of the MPS2 board with the AN386 FPGA image
 * (Cortex-M4F) as modelled by QEMU (`-M mps2-an386`, hw/arm/mps2.c):
 *
 *   0x00000000 .. 0x003fffff  ZBT SSRAM1, 4 MiB  (code, vector table at 0)
 *   0x20000000 .. 0x203fffff  ZBT SSRAM2&3, 4 MiB (data, bss, stack)
 *   0x21000000 .. 0x21ffffff  PSRAM, 16 MiB       (unused here)
 *   0x40000000                CMSDK APB timer 0 (25 MHz SYSCLK)
 *   0x40004000                CMSDK APB UART 0
 *
 * QEMU loads the ELF sections at their load addresses, so .data could stay
 * in place; it is copied from FLASH anyway so that the image also boots from
 * a real ROM-like region.
 */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

STACK_SIZE = DEFINED(STACK_SIZE) ? STACK_SIZE : 0x10000;  /* 64 KiB */

ENTRY(Reset_Handler)

SECTIONS
{
    .text :
    {
        KEEP(*(.isr_vector))
        *(.text .text.*)
        *(.rodata .rodata.*)
        KEEP(*(.init))
        KEEP(*(.fini))
        . = ALIGN(4);
    } > FLASH

    .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
    .ARM.exidx :
    {
        __exidx_start = .;
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
        __exidx_end = .;
    } > FLASH

    .init_array :
    {
        . = ALIGN(4);
        __init_array_start = .;
        KEEP(*(SORT(.init_array.*)))
        KEEP(*(.init_array))
        __init_array_end = .;
    } > FLASH

    . = ALIGN(4);
    __data_load = .;

    .data : AT(__data_load)
    {
        . = ALIGN(8);
        __data_start = .;
        *(.data .data.*)
        . = ALIGN(8);
        __data_end = .;
    } > RAM

    .bss (NOLOAD) :
    {
        . = ALIGN(8);
        __bss_start = .;
        *(.bss .bss.*)
        *(COMMON)
        . = ALIGN(8);
        __bss_end = .;
    } > RAM

    .stack (NOLOAD) :
    {
        . = ALIGN(8);
        __stack_limit = .;
        . = . + STACK_SIZE;
        . = ALIGN(8);
        __stack_top = .;
    } > RAM

    /* what is left of RAM, for a caller that wants a large static workspace */
    __heap_start = .;
    __ram_end = ORIGIN(RAM) + LENGTH(RAM);
    ASSERT(__stack_top <= __ram_end, "RAM overflow")
}
