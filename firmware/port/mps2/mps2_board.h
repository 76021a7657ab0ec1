/**
 * @file mps2_board.h
 * @brief The PIL board port on the MPS2 AN386 (Cortex-M4F, as QEMU emulates
 *        it): the UART0 driver, the SysTick cost counter and the painted-stack
 *        high-water mark, and the application the reset handler starts.
 *
 * Register addresses: the CMSDK APB UART0 at 0x40004000 and the Cortex-M
 * System Control Space (SysTick at 0xE000E010, CPACR at 0xE000ED88).
 */
#ifndef MPS2_BOARD_H
#define MPS2_BOARD_H

#include <stdint.h>

#define MPS2_STACK_PAINT 0xA5C3A5C3U /**< the pattern an unused stack word holds */

/** Enables UART0's transmitter and receiver. */
void mps2_uart_init(void);

/** Sends one byte (waits while the transmit buffer is full). */
void mps2_uart_put(uint8_t b);

/** Receives one byte (waits until one is there). */
uint8_t mps2_uart_get(void);

/** Chooses the link's byte channel: the shared-memory mailbox when the harness set it up, else UART0. */
void mps2_chan_init(void);

/** One byte of the link in (waits). */
uint8_t mps2_chan_get(void);

/** n bytes of the link in (waits until all are there). */
void mps2_chan_read(uint8_t *dst, uint32_t n);

/** n bytes of the link out (held until mps2_chan_flush on the mailbox). */
void mps2_chan_write(const uint8_t *src, uint32_t n);

/** Hands what was put to the harness (the mailbox's doorbell; nothing to do on the UART). */
void mps2_chan_flush(void);

/** Starts SysTick free-running from the processor clock, 24-bit reload. */
void mps2_cost_init(void);

/** The SysTick counter now (counts down, 24 bits). */
uint32_t mps2_cost_now(void);

/** Counts elapsed from an earlier mps2_cost_now() value to a later one (one wrap at most). */
uint32_t mps2_cost_since(uint32_t earlier, uint32_t later);

/** Bytes of the stack ever used (the first word from the bottom no longer painted). */
uint32_t mps2_stack_used(void);

/** Bytes of the stack region. */
uint32_t mps2_stack_size(void);

/** Counts taken by a loop of 2 instructions per iteration (the calibration of the cost counter). */
uint32_t mps2_cost_calibrate(uint32_t iterations);

/** The PIL application (pil_app.c): serves the link forever. */
void pil_app_run(void);

#endif /* MPS2_BOARD_H */
