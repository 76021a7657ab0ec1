/*
 * rec_wrap.c — records what the firmware is fed during a real SIL run, so that
 * bench/fw_replay.c can play it back under callgrind without the plant.
 *
 * Linked only into build/bench/ade-sil-rec (mk/bench.mk) with
 *   -Wl,--wrap=ade_step -Wl,--wrap=loco_seq_step
 * so the harness, the SIL port and the OBC emulator are used unmodified: the
 * linker routes their calls through the __wrap_ functions below, which write
 * the inputs and a digest of the outputs, then call the real function.
 *
 * ADE_BENCH_REC=FILE selects the output; without it the wrappers only forward.
 * The file format is private to this pair of programs (same build, same
 * struct layouts): see bench_rec.h.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_rec.h"

void __real_ade_step(ade_t *self, uint32_t tick, const ade_inputs_t *in, ade_outputs_t *out);
void __wrap_ade_step(ade_t *self, uint32_t tick, const ade_inputs_t *in, ade_outputs_t *out);
loco_status_t __real_loco_seq_step(loco_seq_t *seq, const float *dt_s, const loco_request_t *request,
                                   const loco_wheels_t *tm, loco_seq_output_t *out);
loco_status_t __wrap_loco_seq_step(loco_seq_t *seq, const float *dt_s, const loco_request_t *request,
                                   const loco_wheels_t *tm, loco_seq_output_t *out);

static FILE *rec;
static int rec_state; /* 0: not opened yet, 1: recording, 2: off */

static FILE *rec_file(void)
{
    if (rec_state == 0) {
        const char *path = getenv("ADE_BENCH_REC");
        rec_state = 2;
        if (path && *path) {
            rec = fopen(path, "wb");
            if (!rec) {
                perror(path);
                exit(2);
            }
            static char buf[1 << 20];
            setvbuf(rec, buf, _IOFBF, sizeof buf);
            rec_state = 1;
        }
    }
    return rec_state == 1 ? rec : NULL;
}

static void put(FILE *f, const void *p, size_t n)
{
    if (fwrite(p, 1, n, f) != n) {
        perror("ADE_BENCH_REC");
        exit(2);
    }
}

void __wrap_ade_step(ade_t *self, uint32_t tick, const ade_inputs_t *in, ade_outputs_t *out)
{
    FILE *f = rec_file();
    if (f) {
        bench_ade_rec_t h;
        memset(&h, 0, sizeof h);
        h.kind = BENCH_REC_ADE;
        h.side = (uint8_t)self->side;
        h.tick = tick;
        h.sensors = in->sensors;
        h.rx_count = in->rx_count;
        h.port_overruns = in->port_overruns;
        h.port_worst_step_us = in->port_worst_step_us;
        put(f, &h, sizeof h);
        if (in->rx_count) {
            put(f, in->rx, in->rx_count * sizeof in->rx[0]);
        }
    }
    __real_ade_step(self, tick, in, out);
    if (f) {
        const uint64_t d = bench_ade_digest(out);
        put(f, &d, sizeof d);
    }
}

loco_status_t __wrap_loco_seq_step(loco_seq_t *seq, const float *dt_s, const loco_request_t *request,
                                   const loco_wheels_t *tm, loco_seq_output_t *out)
{
    FILE *f = rec_file();
    if (f) {
        bench_loco_rec_t h;
        memset(&h, 0, sizeof h);
        h.kind = BENCH_REC_LOCO;
        h.seq = *seq;
        h.dt_s = *dt_s;
        h.request = *request;
        h.tm = *tm;
        put(f, &h, sizeof h);
    }
    const loco_status_t st = __real_loco_seq_step(seq, dt_s, request, tm, out);
    if (f) {
        const uint64_t d = bench_loco_digest(st, out);
        put(f, &d, sizeof d);
    }
    return st;
}

/* Closes the file at exit so the buffer reaches the disk. */
static void __attribute__((destructor)) rec_close(void)
{
    if (rec) {
        fclose(rec);
        rec = NULL;
    }
}
