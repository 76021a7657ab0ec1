/*
 * fw_replay.c — plays a recording of bench/rec_wrap.c back into the firmware:
 * every ade_step of both ADE instances (from ade_init, in the recorded order)
 * and every loco_seq_step (from the recorded sequencer state). Each call's
 * outputs are checked against the recorded digest, so a replay that drifted
 * from the run fails instead of measuring something else.
 *
 *   fw_replay REC [--only ade|loco] [--dump-each] [--dump-list FILE]
 *                 [--ticks FROM TO] [--times FILE --repeat N]
 *
 * Under valgrind --tool=callgrind --collect-atstart=no, collection is on for
 * exactly the measured calls (client requests of valgrind/callgrind.h), so
 * callgrind's total is the instructions of those calls and nothing else.
 *   --dump-each       one callgrind dump per measured call (exact per-call
 *                     counts; about 3 ms per dump, so used for loco_seq_step)
 *   --dump-list FILE  measure and dump only the ADE calls whose indices (0-based,
 *                     one per line, ascending) are in FILE: the candidates for
 *                     the per-call maximum chosen by bench/bench_fw.py
 *   --ticks FROM TO   measure only the ade_step calls of ticks FROM <= tick < TO
 *   --times FILE      natively: N replays, the shortest wall time of each ADE
 *                     call in ns, one line per call (to rank the candidates)
 * Exit status: 0 ok, 1 digest mismatch, 2 usage or file error.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <valgrind/callgrind.h>

#include "bench_rec.h"

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

typedef struct {
    const uint8_t *p, *end;
} cursor_t;

static int take(cursor_t *c, void *dst, size_t n)
{
    if ((size_t)(c->end - c->p) < n) {
        return -1;
    }
    memcpy(dst, c->p, n);
    c->p += n;
    return 0;
}

typedef struct {
    int want_ade, want_loco, dump_each;
    const unsigned char *dump_mask; /* per ADE call: 1 = measure and dump; NULL = all */
    uint32_t tick_from, tick_to;    /* measure only ADE calls with tick_from <= tick < tick_to */
    double *min_ns;                 /* per ADE call, or NULL */
    unsigned long n_ade, n_loco, mismatches, n_measured;
    double t_ade, t_loco;
} pass_t;

static int replay(const uint8_t *data, size_t size, pass_t *ps, const char *name)
{
    static ade_t ade[2];
    ade_init(&ade[0], ADE_SIDE_L);
    ade_init(&ade[1], ADE_SIDE_R);
    static ade_can_frame_t rx[ADE_RX_MAX];
    cursor_t c = { data, data + size };
    ps->n_ade = ps->n_loco = ps->mismatches = ps->n_measured = 0;
    ps->t_ade = ps->t_loco = 0;
    while (c.p < c.end) {
        const int kind = *c.p;
        if (kind == BENCH_REC_ADE) {
            bench_ade_rec_t h;
            uint64_t want;
            if (take(&c, &h, sizeof h) != 0 || h.side > 1 || h.rx_count > ADE_RX_MAX ||
                take(&c, rx, h.rx_count * sizeof rx[0]) != 0 || take(&c, &want, sizeof want) != 0) {
                fprintf(stderr, "fw_replay: %s: truncated ADE record %lu\n", name, ps->n_ade);
                return 2;
            }
            ade_inputs_t in;
            memset(&in, 0, sizeof in);
            in.sensors = h.sensors;
            in.rx = rx;
            in.rx_count = h.rx_count;
            in.port_overruns = h.port_overruns;
            in.port_worst_step_us = h.port_worst_step_us;
            ade_outputs_t out;
            const int measure = ps->want_ade && (!ps->dump_mask || ps->dump_mask[ps->n_ade]) &&
                                h.tick >= ps->tick_from && h.tick < ps->tick_to;
            ps->n_measured += (unsigned long)measure;
            const double t0 = now_ns();
            if (measure) {
                CALLGRIND_TOGGLE_COLLECT;
            }
            ade_step(&ade[h.side], h.tick, &in, &out);
            if (measure) {
                CALLGRIND_TOGGLE_COLLECT;
                if (ps->dump_each || ps->dump_mask) {
                    CALLGRIND_DUMP_STATS;
                }
            }
            const double dt = now_ns() - t0;
            ps->t_ade += dt;
            if (ps->min_ns && dt < ps->min_ns[ps->n_ade]) {
                ps->min_ns[ps->n_ade] = dt;
            }
            if (bench_ade_digest(&out) != want && ps->mismatches++ < 5) {
                fprintf(stderr, "fw_replay: ADE-%c tick %u: outputs differ from the recording\n",
                        h.side ? 'R' : 'L', h.tick);
            }
            ps->n_ade++;
        } else if (kind == BENCH_REC_LOCO) {
            bench_loco_rec_t h;
            uint64_t want;
            if (take(&c, &h, sizeof h) != 0 || take(&c, &want, sizeof want) != 0) {
                fprintf(stderr, "fw_replay: %s: truncated locomotion record %lu\n", name, ps->n_loco);
                return 2;
            }
            loco_seq_output_t out;
            memset(&out, 0, sizeof out);
            const double t0 = now_ns();
            if (ps->want_loco) {
                CALLGRIND_TOGGLE_COLLECT;
            }
            const loco_status_t st = loco_seq_step(&h.seq, &h.dt_s, &h.request, &h.tm, &out);
            if (ps->want_loco) {
                CALLGRIND_TOGGLE_COLLECT;
                if (ps->dump_each) {
                    CALLGRIND_DUMP_STATS;
                }
            }
            ps->t_loco += now_ns() - t0;
            if (bench_loco_digest(st, &out) != want && ps->mismatches++ < 5) {
                fprintf(stderr, "fw_replay: loco_seq_step %lu: outputs differ from the recording\n",
                        ps->n_loco);
            }
            ps->n_loco++;
        } else {
            fprintf(stderr, "fw_replay: %s: bad record kind 0x%02x\n", name, kind);
            return 2;
        }
    }
    return 0;
}

static uint8_t *slurp(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        perror(path);
        return NULL;
    }
    size_t cap = 1u << 24, n = 0;
    uint8_t *buf = malloc(cap);
    size_t got;
    while (buf && (got = fread(buf + n, 1, cap - n, f)) > 0) {
        n += got;
        if (n == cap) {
            uint8_t *b = realloc(buf, cap *= 2);
            if (!b) {
                free(buf);
                buf = NULL;
            }
            buf = b;
        }
    }
    fclose(f);
    *size = n;
    return buf;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: fw_replay REC [--only ade|loco] [--dump-each] [--dump-list FILE] "
                        "[--ticks FROM TO] [--times FILE --repeat N]\n");
        return 2;
    }
    pass_t ps;
    memset(&ps, 0, sizeof ps);
    ps.want_ade = ps.want_loco = 1;
    ps.tick_to = UINT32_MAX;
    const char *list_path = NULL, *times_path = NULL;
    int repeat = 1;
    for (int i = 2; i < argc; i++) {
        if (strcmp(argv[i], "--only") == 0 && i + 1 < argc) {
            ps.want_ade = strcmp(argv[i + 1], "ade") == 0;
            ps.want_loco = strcmp(argv[i + 1], "loco") == 0;
            i++;
        } else if (strcmp(argv[i], "--dump-each") == 0) {
            ps.dump_each = 1;
        } else if (strcmp(argv[i], "--dump-list") == 0 && i + 1 < argc) {
            list_path = argv[++i];
        } else if (strcmp(argv[i], "--times") == 0 && i + 1 < argc) {
            times_path = argv[++i];
        } else if (strcmp(argv[i], "--ticks") == 0 && i + 2 < argc) {
            ps.tick_from = (uint32_t)strtoul(argv[i + 1], NULL, 10);
            ps.tick_to = (uint32_t)strtoul(argv[i + 2], NULL, 10);
            i += 2;
        } else if (strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
            repeat = atoi(argv[++i]);
        } else {
            fprintf(stderr, "fw_replay: unknown argument %s\n", argv[i]);
            return 2;
        }
    }
    size_t size = 0;
    uint8_t *data = slurp(argv[1], &size);
    if (!data) {
        return 2;
    }
    /* A first pass counts the calls (and checks the file) for the per-call arrays. */
    pass_t count = ps;
    count.want_ade = count.want_loco = 0;
    count.dump_each = 0;
    int rc = RUNNING_ON_VALGRIND ? 0 : replay(data, size, &count, argv[1]);
    if (rc != 0) {
        return rc;
    }
    unsigned char *mask = NULL;
    if (list_path) {
        /* The count pass is skipped under valgrind (it would double the time): size from the file. */
        const size_t max_calls = size / sizeof(bench_ade_rec_t) + 1;
        mask = calloc(max_calls, 1);
        FILE *lf = fopen(list_path, "r");
        if (!mask || !lf) {
            perror(list_path);
            return 2;
        }
        unsigned long idx;
        while (fscanf(lf, "%lu", &idx) == 1) {
            if (idx < max_calls) {
                mask[idx] = 1;
            }
        }
        fclose(lf);
        ps.dump_mask = mask;
        ps.want_loco = 0;
    }
    if (times_path) {
        ps.min_ns = malloc(count.n_ade * sizeof(double) + 1);
        for (unsigned long k = 0; ps.min_ns && k < count.n_ade; k++) {
            ps.min_ns[k] = 1e30;
        }
    }
    double best_ade = 1e30, best_loco = 1e30;
    for (int r = 0; r < (repeat > 0 ? repeat : 1) && rc == 0; r++) {
        rc = replay(data, size, &ps, argv[1]);
        if (ps.n_ade && ps.t_ade < best_ade)
            best_ade = ps.t_ade;
        if (ps.n_loco && ps.t_loco < best_loco)
            best_loco = ps.t_loco;
    }
    if (rc != 0) {
        return rc;
    }
    printf("fw_replay: ade_step calls %lu, loco_seq_step calls %lu, digest mismatches %lu, "
           "ade_step calls measured %lu\n",
           ps.n_ade, ps.n_loco, ps.mismatches, ps.n_measured);
    if (!RUNNING_ON_VALGRIND) {
        printf("fw_replay: native wall time per ade_step %.0f ns, per loco_seq_step %.0f ns (best of %d)\n",
               ps.n_ade ? best_ade / (double)ps.n_ade : 0.0, ps.n_loco ? best_loco / (double)ps.n_loco : 0.0,
               repeat);
    }
    if (times_path && ps.min_ns) {
        FILE *tf = fopen(times_path, "w");
        if (!tf) {
            perror(times_path);
            return 2;
        }
        for (unsigned long k = 0; k < ps.n_ade; k++) {
            fprintf(tf, "%.0f\n", ps.min_ns[k]);
        }
        fclose(tf);
    }
    free(mask);
    free(ps.min_ns);
    free(data);
    return ps.mismatches ? 1 : 0;
}
