/*
 * mps3_an547.ld - memory map of the MPS3 board with the AN547 FPGA image
 * (Cortex-M55, SSE-300) as modelled by QEMU (`-M mps3-an547`,
 * hw/arm/mps2-tz.c, an547_raminfo; the core boots secure, vector table at 0):
 *
 *   0x00000000 .. 0x0007ffff  ITCM, 512 KiB      (the vector table: the core starts at 0)
 *   0x01000000 .. 0x011fffff  SRAM, 2 MiB        (code and constants)
 *   0x21000000 .. 0x213fffff  SRAM 2, 4 MiB      (data, bss, stack)
 *
 * (the code is not in the ITCM: the symbol check links CMSIS-DSP's whole
 * table file, 0.6 MB, without --gc-sections)
 *
 * The rest is mps2_an386.ld's (port/qemu-mps2-an386/): the same startup
 * code and sections. The CMSDK timer of that board is not here: the images
 * count with SysTick (semihost.c, CRPFB_PORT_SYSTICK).
 */
MEMORY
{
    ITCM  (rx)  : ORIGIN = 0x00000000, LENGTH = 512K
    FLASH (rx)  : ORIGIN = 0x01000000, LENGTH = 2M
    RAM   (rwx) : ORIGIN = 0x21000000, LENGTH = 4M
}

STACK_SIZE = DEFINED(STACK_SIZE) ? STACK_SIZE : 0x10000;  /* 64 KiB */

ENTRY(Reset_Handler)

SECTIONS
{
    .isr_vector :
    {
        KEEP(*(.isr_vector))
    } > ITCM

    .text :
    {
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
