/*
 * Driver of the CMSDK APB UART0 of the MPS2 board: one byte of buffer each
 * way. Waiting for a byte is WFI, woken by the UART's receive interrupt,
 * which is enabled but masked (PRIMASK): no handler runs, the core only
 * sleeps. Busy polling would keep the emulated core running and QEMU would
 * then hand it the next input byte only every half millisecond or so; asleep,
 * it gets each byte at once. The link is strictly request/answer, so the wait
 * costs nothing that is measured (the cost counter brackets ade_step only,
 * pil_app.c).
 */
#include "mps2_board.h"

#define UART0_BASE    0x40004000U
#define UART_DATA     (*(volatile uint32_t *)(UART0_BASE + 0x00U))
#define UART_STATE    (*(volatile uint32_t *)(UART0_BASE + 0x04U))
#define UART_CTRL     (*(volatile uint32_t *)(UART0_BASE + 0x08U))
#define UART_BAUDDIV  (*(volatile uint32_t *)(UART0_BASE + 0x10U))
#define STATE_TX_FULL 0x1U
#define STATE_RX_FULL 0x2U
#define CTRL_TX_EN    0x1U
#define CTRL_RX_EN    0x2U
#define CTRL_RX_IRQ   0x8U
#define INT_RX        0x2U
#define UART_INTCLEAR (*(volatile uint32_t *)(UART0_BASE + 0x0CU))
#define NVIC_ISER0    (*(volatile uint32_t *)0xE000E100U)
#define NVIC_ICPR0    (*(volatile uint32_t *)0xE000E280U)
#define NVIC_ALL      0xFFFFFFFFU /* any board interrupt wakes the core; none has a handler */
#define BAUDDIV_MIN   16U         /* the smallest divisor the UART accepts */

void mps2_uart_init(void)
{
    UART_BAUDDIV = BAUDDIV_MIN;
    UART_CTRL = CTRL_TX_EN | CTRL_RX_EN | CTRL_RX_IRQ;
    __asm volatile("cpsid i" ::: "memory"); /* interrupts wake WFI but are never taken */
    NVIC_ISER0 = NVIC_ALL;
}

void mps2_uart_put(uint8_t b)
{
    while ((UART_STATE & STATE_TX_FULL) != 0U) {
    }
    UART_DATA = (uint32_t)b;
}

uint8_t mps2_uart_get(void)
{
    while ((UART_STATE & STATE_RX_FULL) == 0U) {
        __asm volatile("wfi" ::: "memory"); /* a byte pending before the WFI keeps it from sleeping */
    }
    const uint8_t b = (uint8_t)(UART_DATA & 0xFFU);
    UART_INTCLEAR = INT_RX;
    NVIC_ICPR0 = NVIC_ALL;
    return b;
}
