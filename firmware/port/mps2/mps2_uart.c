/*
 * Polled driver of the CMSDK APB UART0 of the MPS2 board: one byte of
 * buffer each way, no interrupts. The PIL link is strictly request/answer,
 * so polling costs nothing that is measured (the cost counter brackets
 * ade_step only, pil_app.c).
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
#define BAUDDIV_MIN   16U /* the smallest divisor the UART accepts */

void mps2_uart_init(void)
{
    UART_BAUDDIV = BAUDDIV_MIN;
    UART_CTRL = CTRL_TX_EN | CTRL_RX_EN;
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
    }
    return (uint8_t)(UART_DATA & 0xFFU);
}
