/*
 * startup.S - reset and exception vectors for the Cortex-M4F on QEMU's
 * mps2-an386 board. Reset enables the FPU (CPACR CP10/CP11 full access)
 * before any floating-point instruction can run, copies .data, clears .bss,
 * paints the stack (for the high-water mark in m4_stack_used), calls main and
 * passes its return value to m4_exit (semihosting).
 */
    .syntax unified
    .cpu cortex-m4
    .fpu fpv4-sp-d16
    .thumb

    .section .isr_vector, "a", %progbits
    .align 2
    .global __isr_vector
__isr_vector:
    .word __stack_top
    .word Reset_Handler
    .word NMI_Handler
    .word HardFault_Handler
    .word MemManage_Handler
    .word BusFault_Handler
    .word UsageFault_Handler
    .word 0, 0, 0, 0
    .word SVC_Handler
    .word DebugMon_Handler
    .word 0
    .word PendSV_Handler
    .word SysTick_Handler
    .rept 32
    .word Default_Handler
    .endr

    .text
    .thumb_func
    .global Reset_Handler
    .type Reset_Handler, %function
Reset_Handler:
    ldr   sp, =__stack_top
    /* CPACR (0xE000ED88) |= 0xF << 20: CP10, CP11 full access */
    ldr   r0, =0xE000ED88
    ldr   r1, [r0]
    orr   r1, r1, #(0xF << 20)
    str   r1, [r0]
    dsb
    isb
    /* copy .data from its load address */
    ldr   r0, =__data_load
    ldr   r1, =__data_start
    ldr   r2, =__data_end
1:  cmp   r1, r2
    bhs   2f
    ldr   r3, [r0], #4
    str   r3, [r1], #4
    b     1b
2:  /* clear .bss */
    ldr   r1, =__bss_start
    ldr   r2, =__bss_end
    movs  r3, #0
3:  cmp   r1, r2
    bhs   4f
    str   r3, [r1], #4
    b     3b
4:  /* paint the stack below the current frame */
    ldr   r1, =__stack_limit
    mov   r2, sp
    sub   r2, r2, #64
    ldr   r3, =0xDEADBEEF
5:  cmp   r1, r2
    bhs   6f
    str   r3, [r1], #4
    b     5b
6:  bl    main
    bl    m4_exit
7:  b     7b
    .size Reset_Handler, . - Reset_Handler

    .thumb_func
    .weak Default_Handler
    .type Default_Handler, %function
Default_Handler:
    mrs   r0, ipsr
    b     m4_fault
    .size Default_Handler, . - Default_Handler

    .macro weak_alias name
    .weak \name
    .thumb_set \name, Default_Handler
    .endm
    weak_alias NMI_Handler
    weak_alias HardFault_Handler
    weak_alias MemManage_Handler
    weak_alias BusFault_Handler
    weak_alias UsageFault_Handler
    weak_alias SVC_Handler
    weak_alias DebugMon_Handler
    weak_alias PendSV_Handler
    weak_alias SysTick_Handler
