/*
 * The cost counter of the PIL image: SysTick free-running from the processor
 * clock. Under QEMU's -icount shift=N each instruction advances virtual time
 * by 2^N ns and the MPS2 SysTick counts at 25 MHz, so one count is 40 / 2^N
 * instructions: 40 at shift=0, 0.625 at shift=6 (what ade-sil --ade pil uses:
 * exact to the instruction);
 * mps2_cost_calibrate() lets a test check that against a loop of known
 * length.
 */
#include "mps2_board.h"

#define SYST_CSR      (*(volatile uint32_t *)0xE000E010U)
#define SYST_RVR      (*(volatile uint32_t *)0xE000E014U)
#define SYST_CVR      (*(volatile uint32_t *)0xE000E018U)
#define CSR_ENABLE    0x1U
#define CSR_CLKSOURCE 0x4U /* the processor clock */
#define SYST_MASK     0x00FFFFFFU

void mps2_cost_init(void)
{
    SYST_RVR = SYST_MASK;
    SYST_CVR = 0U;
    SYST_CSR = CSR_ENABLE | CSR_CLKSOURCE;
}

uint32_t mps2_cost_now(void)
{
    return SYST_CVR & SYST_MASK;
}

uint32_t mps2_cost_since(uint32_t earlier, uint32_t later)
{
    /* SysTick counts down: elapsed = earlier - later, modulo 2^24. */
    return (earlier - later) & SYST_MASK;
}

uint32_t mps2_cost_calibrate(uint32_t iterations)
{
    const uint32_t t0 = mps2_cost_now();
    uint32_t n = iterations;
    /* Exactly two instructions per iteration: subs, bne. */
    __asm volatile("1:\n\tsubs %0, %0, #1\n\tbne 1b" : "+r"(n) : : "cc");
    return mps2_cost_since(t0, mps2_cost_now());
}
