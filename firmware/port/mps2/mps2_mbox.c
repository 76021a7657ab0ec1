/*
 * The byte channel of the PIL link. Two ways, chosen at start:
 *  - the mailbox: the harness gives QEMU the board's 16 MiB PSRAM at
 *    0x21000000 as a file it also maps, and writes MPS2_MBOX_MAGIC at its
 *    start. The link's bytes then go through two rings in that memory, and a
 *    single UART byte each way (the doorbell) says "there is more": QEMU hands
 *    the emulated UART one input byte per main-loop turn (about 0.15 ms), so
 *    the whole frame through the UART would cost that per byte;
 *  - the UART alone (no magic): every byte of the link through UART0. Slow,
 *    but needs nothing from the harness.
 * The frames (pil_link.c) are the same either way.
 */
#include "mps2_board.h"

#define MBOX_BASE     0x21000000U
#define MBOX_MAGIC    0x4D4C4950U /* "PILM" */
#define MBOX_RING     8192U       /* bytes per ring (a power of two) */
#define MBOX_WORD(o)  (*(volatile uint32_t *)(MBOX_BASE + (o)))
#define MBOX_IN_HEAD  MBOX_WORD(0x04U) /* written by the harness */
#define MBOX_IN_TAIL  MBOX_WORD(0x08U)
#define MBOX_OUT_HEAD MBOX_WORD(0x0CU)
#define MBOX_OUT_TAIL MBOX_WORD(0x10U) /* written by the harness */
#define MBOX_IN       ((volatile uint8_t *)(MBOX_BASE + 0x100U))
#define MBOX_OUT      ((volatile uint8_t *)(MBOX_BASE + 0x100U + MBOX_RING))
#define DOORBELL      0x00U

static uint32_t s_mbox;     /* 1: the mailbox is in use */
static uint32_t s_out_head; /* bytes put, published by mps2_chan_flush */

void mps2_chan_init(void)
{
    s_mbox = (MBOX_WORD(0x00U) == MBOX_MAGIC) ? 1U : 0U;
    s_out_head = (s_mbox != 0U) ? MBOX_OUT_HEAD : 0U;
}

uint8_t mps2_chan_get(void)
{
    uint8_t b;
    if (s_mbox != 0U) {
        uint32_t tail = MBOX_IN_TAIL;
        while (MBOX_IN_HEAD == tail) {
            (void)mps2_uart_get(); /* sleep until a doorbell */
        }
        b = MBOX_IN[tail & (MBOX_RING - 1U)];
        tail++;
        MBOX_IN_TAIL = tail;
    } else {
        b = mps2_uart_get();
    }
    return b;
}

void mps2_chan_read(uint8_t *dst, uint32_t n)
{
    if (s_mbox != 0U) {
        uint32_t tail = MBOX_IN_TAIL;
        uint32_t k = 0U;
        /* The ring's head is read once per run of bytes, not once a byte. */
        while (k < n) {
            uint32_t head = MBOX_IN_HEAD;
            while (head == tail) {
                (void)mps2_uart_get(); /* sleep until a doorbell */
                head = MBOX_IN_HEAD;
            }
            while ((head != tail) && (k < n)) {
                dst[k] = MBOX_IN[tail & (MBOX_RING - 1U)];
                tail++;
                k++;
            }
            MBOX_IN_TAIL = tail;
        }
    } else {
        for (uint32_t k = 0U; k < n; k++) {
            dst[k] = mps2_uart_get();
        }
    }
}

void mps2_chan_write(const uint8_t *src, uint32_t n)
{
    if (s_mbox != 0U) {
        uint32_t k = 0U;
        /* The harness's tail is read once per run of bytes that fits, not once a byte. */
        while (k < n) {
            uint32_t room = MBOX_RING - (s_out_head - MBOX_OUT_TAIL);
            while ((room > 0U) && (k < n)) {
                MBOX_OUT[s_out_head & (MBOX_RING - 1U)] = src[k];
                s_out_head++;
                k++;
                room--;
            }
        }
    } else {
        for (uint32_t k = 0U; k < n; k++) {
            mps2_uart_put(src[k]);
        }
    }
}

void mps2_chan_flush(void)
{
    if (s_mbox != 0U) {
        __asm volatile("dmb" ::: "memory");
        MBOX_OUT_HEAD = s_out_head;
        mps2_uart_put(DOORBELL);
    }
}
