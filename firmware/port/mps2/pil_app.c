/*
 * The PIL application: one ADE, run through the SIL port (firmware/port/sil,
 * the code the in-process harness runs) on the target instruction set. It
 * serves the link of pil_proto.h: HELLO chooses the side (one image for
 * ADE-L and ADE-R), each TICK hands over the frames the node received in
 * that tick and answers with what each step sent, STATS reports the cost of
 * ade_step and the stack high-water mark, CALIB times a loop of known length.
 *
 * ade_step's cost is measured by a link-time wrapper (-Wl,--wrap=ade_step)
 * so that neither the core nor the SIL port is changed for the image; HELLO's
 * answer carries what the wrapper's own instructions count (an empty step
 * timed the same way), which the harness takes off each step's figure.
 */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "ade.h"
#include "ade_port_sil.h"
#include "mps2_board.h"
#include "pil_link.h"

typedef struct {
    uint8_t *p;
    uint16_t n;
} pil_w_t;

typedef struct {
    uint32_t steps;
    uint64_t sum;
    uint32_t max;
    uint32_t last;
} pil_cost_t;

static ade_port_sil_t s_ade;
static ade_port_sil_out_t s_out;
static uint8_t s_rx[PIL_PAYLOAD_MAX];
static uint8_t s_tx[PIL_PAYLOAD_MAX];
static pil_cost_t s_cost;

void __real_ade_step(ade_t *self, uint32_t tick, const ade_inputs_t *in, ade_outputs_t *out);
void __wrap_ade_step(ade_t *self, uint32_t tick, const ade_inputs_t *in, ade_outputs_t *out);

typedef void (*pil_step_fn_t)(ade_t *self, uint32_t tick, const ade_inputs_t *in, ade_outputs_t *out);

/* SysTick counts of one call of f, the two counter reads included. Not
 * inlined, so that the real step and the empty one below are timed by the same
 * instructions. */
static __attribute__((noinline)) uint32_t timed_call(pil_step_fn_t f, ade_t *self, uint32_t tick,
                                                     const ade_inputs_t *in, ade_outputs_t *out)
{
    const uint32_t t0 = mps2_cost_now();
    f(self, tick, in, out);
    return mps2_cost_since(t0, mps2_cost_now());
}

/* A step that does nothing: its one instruction (the return) stands for
 * ade_step's own return, so timing it gives what timed_call adds around a call
 * (the harness subtracts that, less one instruction, from each step's count:
 * the figure is then ade_step's own instructions, as callgrind counts them on
 * the host). */
static __attribute__((noinline)) void empty_step(ade_t *self, uint32_t tick, const ade_inputs_t *in,
                                                 ade_outputs_t *out)
{
    (void)self;
    (void)tick;
    (void)in;
    (void)out;
}

static uint32_t s_overhead; /* counts of timed_call around empty_step */
static bool s_state_on;     /* HELLO asked for the ADE state with each step (PIL_HELLO_STATE) */

void __wrap_ade_step(ade_t *self, uint32_t tick, const ade_inputs_t *in, ade_outputs_t *out)
{
    const uint32_t c = timed_call(&__real_ade_step, self, tick, in, out);
    s_cost.steps++;
    s_cost.sum += (uint64_t)c;
    s_cost.max = (c > s_cost.max) ? c : s_cost.max;
    s_cost.last = c;
}

static void put_u8(pil_w_t *w, uint8_t v)
{
    if (w->n < PIL_PAYLOAD_MAX) {
        w->p[w->n] = v;
        w->n++;
    }
}

static void put_u32(pil_w_t *w, uint32_t v)
{
    for (uint32_t i = 0U; i < 4U; i++) {
        put_u8(w, (uint8_t)((v >> (8U * i)) & 0xFFU));
    }
}

static void put_bytes(pil_w_t *w, const uint8_t *d, uint8_t len)
{
    for (uint8_t i = 0U; i < len; i++) {
        put_u8(w, d[i]);
    }
}

static uint32_t get_u32(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8U) | ((uint32_t)p[2] << 16U) | ((uint32_t)p[3] << 24U);
}

static void send_nak(void)
{
    const uint8_t nak = PIL_MSG_NAK;
    pil_link_send(&nak, 1U);
}

static void put_f32(pil_w_t *w, float v)
{
    uint32_t bits = 0U;
    (void)memcpy(&bits, &v, sizeof bits);
    put_u32(w, bits);
}

/* The ADE state of pil_proto.h's PIL_HELLO_STATE block. */
static void put_state(pil_w_t *w)
{
    const ade_t *a = &s_ade.ade;
    put_u32(w, a->rx_overflow);
    put_u8(w, a->hb_ok ? 1U : 0U);
    for (uint32_t i = 0U; i < ADE_AXES; i++) {
        const cmd_axis_t *c = &a->last_cmd[i];
        put_u8(w, a->has_cmd[i] ? 1U : 0U);
        put_u8(w, c->axis);
        put_u8(w, (uint8_t)c->mode);
        put_f32(w, c->target);
        put_f32(w, c->rate_limit_radps);
        put_f32(w, c->accel_limit_radps2);
        put_u8(w, a->timeout_stop[i] ? 1U : 0U);
        put_u8(w, (uint8_t)(a->axis[i].faults & 0xFFU));
        put_u8(w, (uint8_t)(a->axis[i].faults >> 8U));
        put_u8(w, (uint8_t)a->axis[i].state);
        put_f32(w, a->axis[i].p.stop_decel_radps2);
    }
}

/* One step's answer: the SIL port's output, its cost and the node's counters. */
static void put_step(pil_w_t *w, uint8_t rec)
{
    const cmd_counters_t *c = ade_counters(&s_ade.ade);
    const uint32_t cnt[PIL_NCOUNT] = { c->crc,      c->counter_repeat, c->counter_jump,         c->length,
                                       c->range,    c->mode,           c->unknown_id,           c->timeout,
                                       c->accepted, s_ade.steps,       s_ade.stale_sensor_ticks };
    put_u8(w, rec);
    put_u32(w, s_out.tick);
    put_u32(w, s_cost.last);
    put_u8(w, (uint8_t)s_out.n_flight);
    for (uint32_t k = 0U; k < s_out.n_flight; k++) {
        put_u32(w, s_out.flight[k].id);
        put_u8(w, s_out.flight[k].len);
        put_bytes(w, s_out.flight[k].data, s_out.flight[k].len);
    }
    put_u32(w, s_out.motor_id);
    put_u8(w, s_out.motor_len);
    put_bytes(w, s_out.motor_data, s_out.motor_len);
    for (uint32_t k = 0U; k < PIL_NCOUNT; k++) {
        put_u32(w, cnt[k]);
    }
    if (s_state_on) {
        put_state(w);
    }
}

/* One record of a TICK; returns false when it does not fit in the payload. */
static bool take_record(const uint8_t *p, uint16_t len, uint16_t *at, uint8_t index, pil_w_t *w,
                        uint8_t *steps)
{
    bool ok = ((uint32_t)*at + 6U) <= len;
    if (ok) {
        const uint8_t kind = p[*at];
        const uint32_t id = get_u32(&p[*at + 1U]);
        const uint8_t n = p[*at + 5U];
        const uint8_t *data = &p[*at + 6U];
        ok = (((uint32_t)*at + 6U + n) <= len) && (n <= ADE_PORT_SIL_IO_MAX);
        if (ok && (kind == PIL_REC_FLIGHT)) {
            ade_can_frame_t f = { id, (n > ADE_CAN_MAX_DLC) ? (uint8_t)ADE_CAN_MAX_DLC : n, { 0U } };
            for (uint8_t i = 0U; i < f.len; i++) {
                f.data[i] = data[i];
            }
            ade_port_sil_flight_rx(&s_ade, &f);
        } else if (ok && (kind == PIL_REC_RESET)) {
            ade_port_sil_init(&s_ade, s_ade.ade.side);
        } else if (ok && (kind == PIL_REC_IO) && (*steps < PIL_STEPS_MAX)) {
            if (ade_port_sil_io_rx(&s_ade, id, data, n, &s_out)) {
                put_step(w, index);
                (*steps)++;
            }
        } else {
            ok = ok && (kind == PIL_REC_IO); /* an unknown kind is a bad request */
        }
        *at = (uint16_t)(*at + 6U + n);
    }
    return ok;
}

static void serve_tick(const uint8_t *p, uint16_t len)
{
    pil_w_t w = { s_tx, 0U };
    uint8_t steps = 0U;
    bool ok = len >= 2U;
    uint16_t at = 2U;
    put_u8(&w, PIL_MSG_TICK_ACK);
    put_u8(&w, 0U); /* the number of steps, set below */
    for (uint8_t r = 0U; ok && (r < p[1]); r++) {
        ok = take_record(p, len, &at, r, &w, &steps);
    }
    s_tx[1] = steps;
    if (ok) {
        pil_link_send(s_tx, w.n);
    } else {
        send_nak();
    }
}

static void serve_hello(const uint8_t *p, uint16_t len)
{
    if (((len == 2U) || (len == 3U)) && (p[1] <= 1U)) {
        s_state_on = (len == 3U) && ((p[2] & PIL_HELLO_STATE) != 0U);
        const ade_side_t side = (p[1] == 1U) ? ADE_SIDE_R : ADE_SIDE_L;
        ade_port_sil_init(&s_ade, side);
        s_cost = (pil_cost_t){ 0U, 0U, 0U, 0U };
        pil_w_t w = { s_tx, 0U };
        put_u8(&w, PIL_MSG_HELLO_ACK);
        put_u8(&w, PIL_VERSION);
        put_u8(&w, p[1]);
        put_u32(&w, s_overhead);
        pil_link_send(s_tx, w.n);
    } else {
        send_nak();
    }
}

static void serve_stats(void)
{
    pil_w_t w = { s_tx, 0U };
    put_u8(&w, PIL_MSG_STATS_ACK);
    put_u32(&w, s_cost.steps);
    put_u32(&w, (uint32_t)(s_cost.sum & 0xFFFFFFFFU));
    put_u32(&w, (uint32_t)(s_cost.sum >> 32U));
    put_u32(&w, s_cost.max);
    put_u32(&w, mps2_stack_used());
    put_u32(&w, mps2_stack_size());
    pil_link_send(s_tx, w.n);
}

static void serve_calib(const uint8_t *p, uint16_t len)
{
    const uint32_t iters = (len == 5U) ? get_u32(&p[1]) : 0U;
    if (iters > 0U) {
        pil_w_t w = { s_tx, 0U };
        put_u8(&w, PIL_MSG_CALIB_ACK);
        put_u32(&w, mps2_cost_calibrate(iters));
        pil_link_send(s_tx, w.n);
    } else {
        send_nak();
    }
}

static void serve(const uint8_t *p, uint16_t len)
{
    switch ((len > 0U) ? p[0] : 0U) {
    case PIL_MSG_HELLO:
        serve_hello(p, len);
        break;
    case PIL_MSG_TICK:
        serve_tick(p, len);
        break;
    case PIL_MSG_STATS:
        serve_stats();
        break;
    case PIL_MSG_CALIB:
        serve_calib(p, len);
        break;
    default:
        send_nak();
        break;
    }
}

void pil_app_run(void)
{
    mps2_uart_init();
    mps2_chan_init();
    mps2_cost_init();
    s_overhead = timed_call(&empty_step, &s_ade.ade, 0U, NULL, NULL);
    ade_port_sil_init(&s_ade, ADE_SIDE_L);
    for (;;) {
        uint16_t len = 0U;
        if (pil_link_recv(s_rx, &len)) {
            serve(s_rx, len);
        } else {
            send_nak();
        }
    }
}
