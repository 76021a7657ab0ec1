/*
 * pil_host.h — the harness's end of the processor-in-the-loop link (issue 15):
 * one QEMU (qemu-system-arm -M mps2-an386) per ADE running the PIL image
 * (firmware/port/mps2), its UART0 on the child's stdin/stdout, and the framed
 * request/answer exchange of firmware/include/pil_proto.h over it (the bytes in a
 * mailbox in the board's RAM, the UART carrying only the doorbells).
 *
 * Every failure is one line in err naming the side: QEMU not installed, the
 * image missing, no answer within the timeout, QEMU gone (its exit status or
 * signal), a frame with a bad CRC, or the image's NAK (it saw a bad frame).
 */
#ifndef PIL_HOST_H
#define PIL_HOST_H

#include <stddef.h>
#include <stdint.h>

#include "pil_options.h"
#include "pil_proto.h"


typedef struct pil_host pil_host_t;

/* Starts QEMU with the image for side (0 ADE-L, 1 ADE-R; its stderr goes to
 * log_dir/pil_qemu_<L|R>.log, log_dir may be NULL) and says HELLO. 0, or -1
 * with one line in err (nothing left running). */
int pil_host_open(pil_host_t **out, const pil_options_t *opt, int side, const char *log_dir, char *err,
                  size_t errlen);

/* Sends one request. 0, or -1 with one line in err. */
int pil_host_send(pil_host_t *h, const uint8_t *payload, uint16_t len, char *err, size_t errlen);

/* Waits (bounded) for one answer of type want; its payload to buf (PIL_PAYLOAD_MAX bytes).
 * 0 with *len set, or -1 with one line in err. */
int pil_host_recv(pil_host_t *h, uint8_t want, uint8_t *buf, uint16_t *len, char *err, size_t errlen);

/* What the board's timing wrapper counts around an empty step (SysTick
 * counts, from HELLO's answer): the harness takes it off each step's cost. */
uint32_t pil_host_overhead(const pil_host_t *h);

/* Stops QEMU (SIGTERM, bounded wait, SIGKILL) and frees h (NULL: nothing). */
void pil_host_close(pil_host_t *h);

#endif /* PIL_HOST_H */
