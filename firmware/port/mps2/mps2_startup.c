/*
 * Reset handler and vector table of the PIL image (MPS2 AN386, Cortex-M4F):
 * the C runtime set-up (.data copied, .bss zeroed), the FPU switched on
 * before any float instruction runs (the core is float-only, docs/design.md
 * §2, and built with -mfloat-abi=hard), and the stack painted so that the
 * image can report the deepest stack ade_step ever used.
 */
#include <stdint.h>

#include "mps2_board.h"

/* Linker-script symbols (mps2.ld). */
extern uint32_t _sidata;
extern uint32_t _sdata;
extern uint32_t _edata;
extern uint32_t _sbss;
extern uint32_t _ebss;
extern uint32_t _sstack;
extern uint32_t _estack;

void Reset_Handler(void);
void Default_Handler(void);

#define SCB_CPACR       (*(volatile uint32_t *)0xE000ED88U)
#define CPACR_CP10_CP11 (0xFU << 20U) /* full access to the FPU coprocessors */
#define PAINT_MARGIN    64U           /* bytes below the live stack pointer left alone */

/* Any unexpected exception parks the core: the harness then sees no answer. */
void Default_Handler(void)
{
    for (;;) {
    }
}

static void fpu_enable(void)
{
    SCB_CPACR |= CPACR_CP10_CP11;
    __asm volatile("dsb\n\tisb" ::: "memory");
}

/* Paints from the bottom of the stack up to a margin below the current stack pointer. */
static void stack_paint(void)
{
    uint32_t sp;
    __asm volatile("mov %0, sp" : "=r"(sp));
    volatile uint32_t *w = &_sstack;
    while ((uint32_t)(uintptr_t)w < (sp - PAINT_MARGIN)) {
        *w = MPS2_STACK_PAINT;
        w++;
    }
}

void Reset_Handler(void)
{
    const uint32_t *src = &_sidata;
    uint32_t *dst = &_sdata;
    while (dst < &_edata) {
        *dst = *src;
        dst++;
        src++;
    }
    for (dst = &_sbss; dst < &_ebss; dst++) {
        *dst = 0U;
    }
    fpu_enable();
    stack_paint();
    pil_app_run();
    Default_Handler();
}

uint32_t mps2_stack_used(void)
{
    const uint32_t *w = &_sstack;
    while ((w < &_estack) && (*w == MPS2_STACK_PAINT)) {
        w++;
    }
    return (uint32_t)((uintptr_t)&_estack - (uintptr_t)w);
}

uint32_t mps2_stack_size(void)
{
    return (uint32_t)((uintptr_t)&_estack - (uintptr_t)&_sstack);
}

typedef void (*vector_t)(void);

__attribute__((section(".isr_vector"), used)) static const vector_t s_vectors[16] = {
    (vector_t)(uintptr_t)&_estack, /* initial main stack pointer */
    Reset_Handler,
    Default_Handler, /* NMI */
    Default_Handler, /* HardFault */
    Default_Handler, /* MemManage */
    Default_Handler, /* BusFault */
    Default_Handler, /* UsageFault */
    0,
    0,
    0,
    0,               /* reserved */
    Default_Handler, /* SVCall */
    Default_Handler, /* DebugMonitor */
    0,               /* reserved */
    Default_Handler, /* PendSV */
    Default_Handler, /* SysTick (its interrupt stays off: the counter only) */
};
