/*
 * pil_options.h — what `ade-sil run --ade pil` was told about the boards
 * (pil_host.h runs them); apart from pil_host.h so that the harness's headers
 * need not see the link protocol of the image.
 */
#ifndef PIL_OPTIONS_H
#define PIL_OPTIONS_H

#include <stdbool.h>
#include <stdint.h>

/* QEMU's -icount shift for the boards: each instruction takes 2^6 = 64 ns of
 * virtual time and the MPS2 SysTick counts every 40 ns, so a count is 0.625
 * instructions and the cost of a step is exact to the instruction (shift 0
 * would give 40 instructions a count). Lockstep runs on the harness's ticks,
 * not on the boards' virtual time, so the shift changes no result. */
#define PIL_ICOUNT_SHIFT_DEFAULT 6u

typedef struct {
    const char *qemu;      /* NULL: qemu-system-arm on PATH */
    const char *image;     /* NULL: ../pil/ade_pil.elf next to the running executable */
    uint32_t timeout_ms;   /* bounded wait for each answer (0: 2000; the first answer gets 5 s more) */
    uint32_t icount_shift; /* QEMU -icount shift (the cost resolution: 40 / 2^shift instructions a count) */
    bool ade_state;        /* each step's answer also carries the ADE state a campaign observer reads
                            * (pil_proto.h PIL_HELLO_STATE); off for run and suite, which need only
                            * the counters */
} pil_options_t;

/* The options of --ade pil, in this order in every program that takes them:
 * --ade host|pil, --qemu PATH, --pil-image FILE, --pil-timeout-ms N. A
 * program numbers its getopt codes for them consecutively and passes the
 * code's offset from the first as `which`. */
enum { PIL_OPT_ADE = 0, PIL_OPT_QEMU = 1, PIL_OPT_IMAGE = 2, PIL_OPT_TIMEOUT = 3 };

/* Takes one of them: --ade sets *ade_pil, the others fill *o and set *given
 * (a board option without --ade pil is the caller's usage error). 0, or -1
 * after a one-line message on stderr. */
int pil_options_take(int which, const char *arg, bool *ade_pil, bool *given, pil_options_t *o);

#endif /* PIL_OPTIONS_H */
