/*
 * node_pil.c — the transport of --ade pil (node_transport.h): each ADE is the
 * PIL image (firmware/port/mps2) on its own emulated Cortex-M4F, one QEMU per
 * ADE (pil_host.h). The bus models stay as in-process and decide what reaches
 * each ADE node and when; per tick the transport hands each board exactly what
 * node_inproc.c hands its in-process port, in the same order (the flight
 * frames reached by each SIL_TICK, then that SIL_TICK), and puts what each step
 * sent back into the models from that node at the time of its SIL_TICK. Both
 * boards work in parallel: both requests go out before either answer is read.
 *
 * The counters of each ADE (cmd_counters_t, steps, stale sensor ticks) come
 * back with every step and are kept in a mirror of the SIL port, so the
 * expectations and summary.json see them as in-process; the rest of the ADE's
 * state stays on the board.
 */
#include <stdlib.h>
#include <string.h>

#include "fault_inject.h"
#include "lockstep_nodes.h"
#include "pil_host.h"
#include "plant_io.h"
#include "sil_io.h"

#define TICK_NS 1000000ull

typedef struct {
    uint64_t steps, sum, max; /* SysTick counts of ade_step */
    uint32_t max_tick;        /* the tick of the first step that cost max */
} pil_cost_sum_t;

typedef struct {
    node_transport_t base;
    pil_host_t *h[2];
    ade_port_sil_t mirror[2];
    bool sent[2];
    uint64_t t_tick[2][PIL_STEPS_MAX]; /* when each SIL_TICK record reached the node */
    pil_cost_sum_t cost[2];
    uint32_t shift;
} node_pil_t;

typedef struct {
    uint8_t p[PIL_PAYLOAD_MAX];
    uint16_t n;
    uint8_t recs;
} pil_req_t;

static const char *const SIDE_NAME[2] = { "ADE-L", "ADE-R" };

static int pil_open(node_transport_t **out, node_wiring_t *w, char *err, size_t errlen)
{
    node_pil_t *n = calloc(1, sizeof *n);
    if (!n) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    n->base.ops = &node_pil_ops;
    n->base.w = w;
    n->shift = w->pil->icount_shift;
    for (int s = 0; s < 2; s++) {
        char e[256];
        n->mirror[s].ade.side = s ? ADE_SIDE_R : ADE_SIDE_L;
        if (pil_host_open(&n->h[s], w->pil, s, w->out_dir, e, sizeof e) != 0) {
            snprintf(err, errlen, "%s (PIL): %s", SIDE_NAME[s], e);
            pil_host_close(n->h[0]);
            free(n);
            return -1;
        }
    }
    *out = &n->base;
    return 0;
}

static void req_add(pil_req_t *q, uint8_t kind, uint32_t id, const uint8_t *data, uint8_t len)
{
    if ((size_t)q->n + 6u + len > sizeof q->p || q->recs == 255u) {
        return; /* cannot happen with the frames of one tick; the board would NAK a short request */
    }
    q->p[q->n++] = kind;
    for (int i = 0; i < 4; i++) {
        q->p[q->n++] = (uint8_t)(id >> (8 * i));
    }
    q->p[q->n++] = len;
    memcpy(&q->p[q->n], data, len);
    q->n = (uint16_t)(q->n + len);
    q->recs++;
}

/* The request of one ADE for this tick: what node_inproc's step_ade would hand its port. */
static bool build_request(node_pil_t *n, int s, uint64_t horizon, pil_req_t *q)
{
    node_attach_t *a = &n->base.w->ade[s];
    sil_frame_t f, g;
    uint64_t t_rx;
    uint32_t ticks = 0;
    q->p[0] = PIL_MSG_TICK;
    q->n = 2;
    q->recs = 0;
    const fi_node_phase_t ph =
        fi_node_reset_phase(&n->base.w->sc->faults, s ? "ade_r" : "ade_l", horizon - TICK_NS, TICK_NS);
    if (ph == FI_NODE_HELD) {
        while (can_port_recv(&a->io, &f, horizon, NULL)) {
        }
        while (can_port_recv(&a->flight, &f, horizon, NULL)) {
        }
        return false;
    }
    if (ph == FI_NODE_RELEASE) {
        const uint8_t none = 0;
        req_add(q, PIL_REC_RESET, 0, &none, 0);
    }
    while (can_port_recv(&a->io, &f, horizon, &t_rx)) {
        if (f.id == SIL_IO_SIL_TICK_FRAME_ID) {
            while (can_port_recv(&a->flight, &g, t_rx, NULL)) {
                req_add(q, PIL_REC_FLIGHT, g.id, g.data, g.len > 8 ? 8 : g.len);
            }
            if (ticks < PIL_STEPS_MAX) {
                n->t_tick[s][ticks++] = t_rx;
            }
        }
        req_add(q, PIL_REC_IO, f.id, f.data, f.len);
    }
    q->p[1] = q->recs;
    return true;
}

static uint32_t rd32(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

static float rdf32(const uint8_t *p)
{
    const uint32_t bits = rd32(p);
    float v;
    memcpy(&v, &bits, sizeof v);
    return v;
}

/* The ADE state block of a step (pil_proto.h, PIL_HELLO_STATE) into the mirror, for the campaign observer. */
static const uint8_t *take_state(node_pil_t *n, int s, const uint8_t *p, const uint8_t *end)
{
    if (!n->base.w->pil->ade_state || p + PIL_STATE_LEN > end) {
        return p;
    }
    ade_t *a = &n->mirror[s].ade;
    a->rx_overflow = rd32(p);
    a->hb_ok = p[4] != 0;
    p += 5;
    for (uint32_t i = 0; i < ADE_AXES; i++, p += PIL_STATE_AXIS) {
        a->has_cmd[i] = p[0] != 0;
        a->last_cmd[i].axis = p[1];
        a->last_cmd[i].mode = (cmd_mode_t)p[2];
        a->last_cmd[i].target = rdf32(p + 3);
        a->last_cmd[i].rate_limit_radps = rdf32(p + 7);
        a->last_cmd[i].accel_limit_radps2 = rdf32(p + 11);
        a->timeout_stop[i] = p[15] != 0;
        a->axis[i].faults = (fault_mask_t)(p[16] | (p[17] << 8));
        a->axis[i].state = (axis_state_t)p[18];
        a->axis[i].p.stop_decel_radps2 = rdf32(p + 19);
    }
    return p;
}

/* One step of an answer, from p (at most end): its frames into the models, its counters into the mirror. */
static const uint8_t *apply_step(node_pil_t *n, int s, const uint8_t *p, const uint8_t *end, uint64_t t_rx)
{
    node_attach_t *a = &n->base.w->ade[s];
    const uint32_t tick = rd32(p + 1), cost = rd32(p + 5);
    uint8_t nf = p[9];
    p += 10;
    for (uint8_t k = 0; k < nf && p + 5 <= end; k++) {
        sil_frame_t sf;
        memset(&sf, 0, sizeof sf);
        sf.id = rd32(p);
        sf.len = p[4] > 8 ? 8 : p[4];
        memcpy(sf.data, p + 5, sf.len);
        can_port_send(&a->flight, &sf, t_rx);
        p += 5 + p[4];
    }
    const uint32_t mid = rd32(p);
    const uint8_t mlen = p[4];
    const sil_frame_t m = plant_io_frame(mid, p + 5, mlen);
    can_port_send(&a->io, &m, t_rx);
    p += 5 + mlen;
    uint32_t c[PIL_NCOUNT];
    for (uint32_t k = 0; k < PIL_NCOUNT; k++) {
        c[k] = rd32(p + (size_t)4 * k);
    }
    const cmd_counters_t cc = { c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8] };
    n->mirror[s].ade.rx.count = cc;
    n->mirror[s].steps = c[9];
    n->mirror[s].stale_sensor_ticks = c[10];
    n->cost[s].steps++;
    n->cost[s].sum += cost;
    if (cost > n->cost[s].max) {
        n->cost[s].max = cost;
        n->cost[s].max_tick = tick;
    }
    return take_state(n, s, p + (size_t)4 * PIL_NCOUNT, end);
}

/* The answer of one ADE: every step, in order. 0, or -1 with err. */
static int take_answer(node_pil_t *n, int s, char *err, size_t errlen)
{
    uint8_t a[PIL_PAYLOAD_MAX];
    uint16_t len = 0;
    if (pil_host_recv(n->h[s], PIL_MSG_TICK_ACK, a, &len, err, errlen) != 0) {
        return -1;
    }
    const uint8_t *p = a + 2, *end = a + len;
    for (uint8_t k = 0; k < a[1] && p + 10 <= end; k++) {
        const uint8_t rec = p[0];
        (void)rec; /* the k-th step is the k-th SIL_TICK record */
        p = apply_step(n, s, p, end, n->t_tick[s][k < PIL_STEPS_MAX ? k : 0]);
    }
    return 0;
}

static int pil_exchange(node_transport_t *t, uint32_t tick, uint64_t horizon, char *err, size_t errlen)
{
    node_pil_t *n = (node_pil_t *)t;
    char e[256];
    sil_bus_run_until(t->w->io_bus, horizon);
    pil_req_t *q = malloc(sizeof *q);
    int rc = q ? 0 : -1;
    snprintf(e, sizeof e, "out of memory");
    int bad = 0;
    for (int s = 0; s < 2 && rc == 0; s++) {
        n->sent[s] = build_request(n, s, horizon, q);
        rc = n->sent[s] ? pil_host_send(n->h[s], q->p, q->n, e, sizeof e) : 0;
        bad = s;
    }
    for (int s = 0; s < 2 && rc == 0; s++) {
        rc = n->sent[s] ? take_answer(n, s, e, sizeof e) : 0;
        bad = s;
    }
    free(q);
    if (rc != 0) {
        snprintf(err, errlen, "%s (PIL) at tick %u: %s", SIDE_NAME[bad], tick, e);
        return -1;
    }
    sil_bus_run_until(t->w->io_bus, horizon);
    return 0;
}

static const ade_port_sil_t *pil_ade_port(const node_transport_t *t, int side)
{
    return &((const node_pil_t *)t)->mirror[side];
}

/* Instructions per SysTick count: 25 MHz against 2^shift ns per instruction. */
static double instr_per_count(const node_pil_t *n)
{
    return 40.0 / (double)(1u << n->shift);
}

/* What the board's timing wrapper adds to each step, in instructions: its
 * count around an empty step less that step's one instruction (its return,
 * which stands for ade_step's own). */
static double wrapper_instr(const node_pil_t *n, int s)
{
    const double w = (double)pil_host_overhead(n->h[s]) * instr_per_count(n) - 1.0;
    return w > 0.0 ? w : 0.0;
}

/* Instructions of ade_step alone, from the counts of a timed call. */
static double step_instr(const node_pil_t *n, int s, double counts)
{
    return counts > 0.0 ? counts * instr_per_count(n) - wrapper_instr(n, s) : 0.0;
}

static void pil_summary_json(const node_transport_t *t, json_out_t *j)
{
    const node_pil_t *n = (const node_pil_t *)t;
    json_key(j, "transport");
    json_str(j, "pil");
    for (int s = 0; s < 2; s++) {
        const pil_cost_sum_t *c = &n->cost[s];
        json_key(j, s ? "pil_ade_r_step_instr_mean" : "pil_ade_l_step_instr_mean");
        json_num(j, c->steps ? step_instr(n, s, (double)c->sum / (double)c->steps) : 0.0);
        json_key(j, s ? "pil_ade_r_step_instr_max" : "pil_ade_l_step_instr_max");
        json_num(j, step_instr(n, s, (double)c->max));
    }
    json_key(j, "pil_instr_resolution");
    json_num(j, instr_per_count(n));
}

/* The board's own figures (steps, cost, painted stack), one line per side. */
static void report_side(node_pil_t *n, int s, FILE *fp)
{
    const uint8_t req = PIL_MSG_STATS;
    uint8_t a[PIL_PAYLOAD_MAX];
    uint16_t len = 0;
    char e[256];
    if (pil_host_send(n->h[s], &req, 1, e, sizeof e) != 0 ||
        pil_host_recv(n->h[s], PIL_MSG_STATS_ACK, a, &len, e, sizeof e) != 0 || len < 25) {
        fprintf(fp, "pil %s no stats: %s\n", SIDE_NAME[s], len ? "short answer" : e);
        return;
    }
    const uint32_t steps = rd32(a + 1), max = rd32(a + 13), stack = rd32(a + 17), size = rd32(a + 21);
    const uint64_t sum = (uint64_t)rd32(a + 5) | ((uint64_t)rd32(a + 9) << 32);
    fprintf(fp,
            "pil %s steps %u ade_step_instr_mean %.1f ade_step_instr_max %.0f resolution_instr %.3g "
            "stack_used_bytes %u stack_bytes %u max_tick %u wrapper_instr %.1f\n",
            SIDE_NAME[s], steps, steps ? step_instr(n, s, (double)sum / steps) : 0.0,
            step_instr(n, s, (double)max), instr_per_count(n), stack, size, n->cost[s].max_tick,
            wrapper_instr(n, s));
}

static void pil_close(node_transport_t *t)
{
    node_pil_t *n = (node_pil_t *)t;
    FILE *fp = NULL;
    if (t->w->out_dir) {
        char path[1024];
        snprintf(path, sizeof path, "%s/pil.txt", t->w->out_dir);
        fp = fopen(path, "w");
    }
    for (int s = 0; s < 2; s++) {
        report_side(n, s, fp ? fp : stderr);
        pil_host_close(n->h[s]);
    }
    if (fp) {
        fclose(fp);
    }
    free(n);
}

const node_transport_ops_t node_pil_ops = {
    .name = "pil",
    .obc_in_process = true,
    .open = pil_open,
    .tick_begin = lockstep_tick_begin,
    .exchange = pil_exchange,
    .take_motors = lockstep_take_motors,
    .obc_step = lockstep_obc_step,
    .ade_port = pil_ade_port,
    .timing = lockstep_timing,
    .summary_json = pil_summary_json,
    .close = pil_close,
};
