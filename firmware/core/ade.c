/**
 * @file ade.c
 * @brief The ADE node: receive-path dispatch, timeouts, six axes, telemetry
 *        schedule. See ade.h for the behaviour on the bus.
 */
#include "ade.h"

#include <stddef.h>

#include "sensors.h"

/* Telemetry schedule, in steps: TM every 20 ms, status and errors every 100 ms. */
#define TM_PERIOD_STEPS     ((uint32_t)ADE_STEP_HZ / 50U)
#define STATUS_PERIOD_STEPS ((uint32_t)ADE_STEP_HZ / 10U)
/* ADE-R's slots are offset by half a cycle so the two ADEs never send together. */
#define SIDE_SLOT_OFFSET(side, period) (((side) == ADE_SIDE_R) ? ((period) / 2U) : 0U)
#define STATUS_SLOT                    7U
#define ERRORS_SLOT                    8U

_Static_assert((ADE_STEP_HZ % 50) == 0,
               "the telemetry schedule needs a step rate that is a multiple of 50 Hz");
_Static_assert(((uint32_t)ADE_STEP_HZ / 50U) >= (2U * ADE_AXES), "one telemetry slot per axis and side");

static uint32_t seconds_to_steps(float s)
{
    const float steps = s * (float)ADE_STEP_HZ;
    return (steps < 1.0f) ? 1U : (uint32_t)steps;
}

/* The timeouts in steps, derived once from the node parameters (at init and
 * on every node parameter write), not on every tick. */
static void derive_timeouts(ade_t *self)
{
    self->cmd_timeout_steps = seconds_to_steps(self->node.cmd_timeout_s);
    self->hb_timeout_steps = seconds_to_steps(self->node.hb_timeout_s);
}

static axis_kind_t kind_of(uint32_t axis)
{
    return (axis < (uint32_t)ADE_DRV_AXES) ? AXIS_KIND_DRV : AXIS_KIND_STR;
}

void ade_init(ade_t *self, ade_side_t side)
{
    self->side = side;
    self->tick = 0U;
    self->started = false;
    for (uint32_t i = 0U; i < ADE_AXES; i++) {
        axis_init(&self->axis[i], kind_of(i), NULL);
        self->has_cmd[i] = false;
        self->last_cmd[i] = (cmd_axis_t){ 0U, CMD_MODE_STOP, 0.0f, 0.0f, 0.0f };
        self->last_cmd_tick[i] = 0U;
        self->timeout_stop[i] = false;
    }
    node_params_default(&self->node);
    derive_timeouts(self);
    cmd_init(&self->rx, side, self->node.e2e_max_delta);
    self->hb_seen = false;
    self->hb_ok = false;
    self->last_hb_tick = 0U;
    self->last_hb_uptime_ms = 0U;
    self->stale_heartbeats = 0U;
    self->rx_overflow = 0U;
    self->rxq_head = 0U;
    self->rxq_count = 0U;
    self->temp_axis = 0U;
    self->status_alive = 0U;
    self->rsp_count = 0U;
}

static bool same_command(const cmd_axis_t *a, const cmd_axis_t *b)
{
    /* Bit-exact comparison of decoded fixed-point values: a repeat of the same frame content. */
    const bool same_target = !((a->target < b->target) || (a->target > b->target));
    const bool same_rate =
        !((a->rate_limit_radps < b->rate_limit_radps) || (a->rate_limit_radps > b->rate_limit_radps));
    const bool same_accel =
        !((a->accel_limit_radps2 < b->accel_limit_radps2) || (a->accel_limit_radps2 > b->accel_limit_radps2));
    return (a->mode == b->mode) && same_target && same_rate && same_accel;
}

static axis_mode_t axis_mode_of(cmd_mode_t m)
{
    axis_mode_t mode;
    switch (m) {
    case CMD_MODE_POSITION:
        mode = AXIS_MODE_POSITION;
        break;
    case CMD_MODE_RATE:
        mode = AXIS_MODE_RATE;
        break;
    case CMD_MODE_STOP:
    default:
        /* cmd.c delivers only the three defined modes; anything else stops. */
        mode = AXIS_MODE_STOP;
        break;
    }
    return mode;
}

/* Returns true when the command was handed to axis i (a new command: the
 * expensive case, which ends the step's receive work, see rx_process). */
static bool command_axis(ade_t *self, uint32_t i, const cmd_axis_t *c, uint32_t rx_tick)
{
    bool applied = false;
    self->last_cmd_tick[i] = rx_tick;
    if (!self->hb_ok) {
        /* Without a live, ACTIVE OBC nothing may start moving; the command is
         * taken again (as new) once heartbeats are back. */
        self->has_cmd[i] = false;
    } else if (self->has_cmd[i] && same_command(&self->last_cmd[i], c)) {
        /* A cyclic repeat: it only refreshes the timeout. */
    } else {
        const axis_cmd_t ac = { axis_mode_of(c->mode), c->target, c->rate_limit_radps,
                                c->accel_limit_radps2 };
        const axis_result_t r = axis_command(&self->axis[i], &ac);
        applied = true;
        switch (r) {
        case AXIS_CMD_ACCEPTED:
            self->last_cmd[i] = *c;
            self->has_cmd[i] = true;
            self->timeout_stop[i] = false;
            break;
        case AXIS_CMD_REJECTED_RANGE:
            cmd_count_range(&self->rx);
            break;
        case AXIS_CMD_REJECTED_MODE:
            cmd_count_mode(&self->rx);
            break;
        case AXIS_CMD_REJECTED_FAULT:
        case AXIS_CMD_REJECTED_DISABLED:
        case AXIS_CMD_REJECTED_BUSY:
        default:
            /* Counted by the axis (tm.cmd_rejected); the axis state tells the OBC why. */
            break;
        }
    }
    return applied;
}

/* The axis of a command is looked up by one pass over the six, so that where
 * an axis is used its index is a constant: a static analyser then keeps the
 * six axes' states apart (make prove; an index from the frame would merge
 * them). cmd.c delivers only axes 0 .. ADE_AXES-1. */
static bool handle_axis_command(ade_t *self, const cmd_axis_t *c, uint32_t rx_tick)
{
    bool applied = false;
    for (uint32_t i = 0U; i < ADE_AXES; i++) {
        if (i == c->axis) {
            applied = command_axis(self, i, c, rx_tick);
        }
    }
    return applied;
}

static void queue_rsp(ade_t *self, uint8_t pid, tm_param_status_t st, uint8_t axis, float value)
{
    if (self->rsp_count < ADE_PARAM_RSP_QUEUE) {
        tm_pack_param_rsp(self->side, pid, st, axis, value, &self->rsp[self->rsp_count]);
        self->rsp_count++;
    }
}

/* A read or a write of an axis parameter; *value is what is read back. */
static tm_param_status_t param_axis(axis_t *ax, const cmd_node_t *n, float *value)
{
    tm_param_status_t st = TM_PARAM_OK;
    if (n->command == CMD_NODE_PARAM_WRITE) {
        /* The new set is validated once, by axis_set_params; a set out of
         * range is refused as such even while the axis is busy, as
         * params_write_axis would (the worst tick of M1 is a write: issue 15). */
        axis_params_t p = ax->p;
        st = params_set_axis_field(&p, n->param_id, n->value);
        if (st == TM_PARAM_OK) {
            axis_param_id_t bad = AXIS_PARAM_OK;
            const axis_result_t r = axis_set_params(ax, &p, &bad);
            if (bad != AXIS_PARAM_OK) {
                st = TM_PARAM_OUT_OF_RANGE;
            } else if (r != AXIS_CMD_ACCEPTED) {
                st = TM_PARAM_NOT_ALLOWED;
            } else {
                /* accepted: read back below */
            }
        }
    }
    if (st == TM_PARAM_OK) {
        st = params_read_axis(&ax->p, n->param_id, value);
    }
    return st;
}

static void param_request(ade_t *self, const cmd_node_t *n)
{
    float value = n->value;
    tm_param_status_t st;
    if (params_is_node(n->param_id)) {
        if (n->command == CMD_NODE_PARAM_WRITE) {
            st = params_write_node(&self->node, n->param_id, n->value);
            if ((st == TM_PARAM_OK) && (n->param_id == PARAM_ID_E2E_MAX_DELTA)) {
                cmd_init_max_delta(&self->rx, self->node.e2e_max_delta);
            }
            derive_timeouts(self);
        } else {
            st = TM_PARAM_OK;
        }
        if (st == TM_PARAM_OK) {
            st = params_read_node(&self->node, n->param_id, &value);
        }
    } else {
        st = TM_PARAM_BAD_AXIS;
        /* One pass over the axes, as for axis commands (handle_axis_command). */
        for (uint32_t i = 0U; i < ADE_AXES; i++) {
            if (i == n->axis) {
                st = param_axis(&self->axis[i], n, &value);
            }
        }
    }
    if ((st == TM_PARAM_OUT_OF_RANGE) || (st == TM_PARAM_UNKNOWN_ID)) {
        cmd_count_range(&self->rx);
    }
    queue_rsp(self, n->param_id, st, n->axis, value);
}

static void for_axes(ade_t *self, uint8_t axis, cmd_node_command_t what)
{
    for (uint32_t i = 0U; i < ADE_AXES; i++) {
        if ((axis == ADE_AXIS_ALL) || (axis == i)) {
            switch (what) {
            case CMD_NODE_ENABLE:
                axis_enable(&self->axis[i], true);
                break;
            case CMD_NODE_DISABLE:
                axis_enable(&self->axis[i], false);
                self->has_cmd[i] = false;
                break;
            case CMD_NODE_FAULT_RESET:
                axis_fault_reset(&self->axis[i]);
                self->has_cmd[i] = false;
                self->timeout_stop[i] = false;
                break;
            case CMD_NODE_NOP:
            case CMD_NODE_PARAM_WRITE:
            case CMD_NODE_PARAM_READ:
            default:
                /* not a per-axis action */
                break;
            }
        }
    }
}

static void handle_node_command(ade_t *self, const cmd_node_t *n)
{
    switch (n->command) {
    case CMD_NODE_ENABLE:
    case CMD_NODE_DISABLE:
    case CMD_NODE_FAULT_RESET:
        for_axes(self, n->axis, n->command);
        break;
    case CMD_NODE_PARAM_WRITE:
    case CMD_NODE_PARAM_READ:
        param_request(self, n);
        break;
    case CMD_NODE_NOP:
    default:
        break;
    }
}

/* Controlled stop of one axis after a timeout; the stale command is forgotten. */
static void timeout_stop(ade_t *self, uint32_t i)
{
    axis_request_stop(&self->axis[i]);
    self->has_cmd[i] = false;
    self->timeout_stop[i] = true;
}

static bool axis_moving(const ade_t *self, uint32_t i)
{
    return self->axis[i].state == AXIS_STATE_MOVING;
}

static void supervise_timeouts(ade_t *self)
{
    const uint32_t cmd_to = self->cmd_timeout_steps;
    const uint32_t hb_to = self->hb_timeout_steps;
    const bool hb_fresh = self->hb_seen && ((self->tick - self->last_hb_tick) <= hb_to);
    bool counted = false;
    if (self->hb_ok && !hb_fresh) {
        self->hb_ok = false;
    }
    for (uint32_t i = 0U; i < ADE_AXES; i++) {
        if (axis_moving(self, i)) {
            const bool cmd_stale = (self->tick - self->last_cmd_tick[i]) > cmd_to;
            if (!self->hb_ok || cmd_stale) {
                timeout_stop(self, i);
                if (!counted) {
                    cmd_count_timeout(&self->rx);
                    counted = true;
                }
            }
        }
    }
}

/*
 * Heartbeat freshness (ade.h): after a heartbeat timeout the next heartbeat
 * must show the OBC's uptime advanced by about as much as this ADE's own time
 * since the last one taken (within hb_timeout_s). Frames that waited in a
 * transmit queue through a bus outage (bus-off, a babbling node) arrive in
 * E2E order but old; taking them would replay stale axis commands.
 */
static void take_heartbeat(ade_t *self, const cmd_heartbeat_t *hb, uint32_t rx_tick)
{
    bool fresh = true;
    if (self->hb_seen && !self->hb_ok) {
        /* Differences only (both counters wrap alike): float is precise enough. */
        const uint32_t local_steps = rx_tick - self->last_hb_tick;
        const uint32_t obc_ms = hb->uptime_ms - self->last_hb_uptime_ms;
        const float local_s = (float)local_steps * ADE_STEP_S;
        const float obc_s = (float)obc_ms * 0.001f;
        fresh = (obc_s + self->node.hb_timeout_s) >= local_s;
    }
    if (fresh) {
        self->hb_seen = true;
        self->last_hb_tick = rx_tick;
        self->last_hb_uptime_ms = hb->uptime_ms;
        self->hb_ok = (hb->obc_mode == CMD_OBC_ACTIVE);
    } else {
        self->stale_heartbeats =
            (self->stale_heartbeats < UINT32_MAX) ? (self->stale_heartbeats + 1U) : UINT32_MAX;
    }
}

/* Receive queue (ade.h): every frame handed over is queued with the tick it
 * arrived in; what does not fit is dropped and counted. */
static void rx_enqueue(ade_t *self, const ade_inputs_t *in)
{
    uint32_t n = in->rx_count;
    if (n > ADE_RX_MAX) {
        self->rx_overflow += n - ADE_RX_MAX;
        n = ADE_RX_MAX;
    }
    for (uint32_t k = 0U; k < n; k++) {
        if (self->rxq_count < ADE_RX_QUEUE) {
            const uint32_t slot = (self->rxq_head + self->rxq_count) % ADE_RX_QUEUE;
            self->rxq[slot] = in->rx[k];
            self->rxq_tick[slot] = self->tick;
            self->rxq_count++;
        } else {
            self->rx_overflow++;
        }
    }
}

/* Checks and applies one queued frame; rx_tick is the tick it arrived in.
 * Returns true when it changed an axis or the node (a new axis command or a
 * node command), false for a heartbeat, a cyclic repeat or a rejected frame. */
static bool dispatch(ade_t *self, const ade_can_frame_t *frame, uint32_t rx_tick)
{
    /* cmd_receive fills only the part of msg its verdict uses; the rest starts
     * defined, so no path can read an indeterminate field (make prove). Member
     * by member, not "= { 0 }": GCC makes the whole-struct form a call to
     * memset on the Cortex-M4F (about 48 instructions a frame on the worst
     * step's path), these are a few stores each. */
    cmd_msg_t msg;
    msg.kind = CMD_KIND_NONE;
    msg.reject = CMD_REJ_NONE;
    msg.axis = (cmd_axis_t){ 0U, CMD_MODE_STOP, 0.0f, 0.0f, 0.0f };
    msg.node = (cmd_node_t){ CMD_NODE_NOP, 0U, 0U, 0.0f };
    msg.heartbeat = (cmd_heartbeat_t){ CMD_OBC_IDLE, 0U };
    bool changed = false;
    switch (cmd_receive(&self->rx, frame, &msg)) {
    case CMD_KIND_AXIS:
        changed = handle_axis_command(self, &msg.axis, rx_tick);
        break;
    case CMD_KIND_NODE:
        handle_node_command(self, &msg.node);
        changed = true;
        break;
    case CMD_KIND_HEARTBEAT:
        take_heartbeat(self, &msg.heartbeat, rx_tick);
        break;
    case CMD_KIND_NONE:
    default:
        /* rejected and counted by cmd_receive */
        break;
    }
    return changed;
}

/* Budget units a queued frame costs before it is checked: a node command
 * (enable, fault reset, parameter write: the expensive ones) takes a whole
 * step's budget, so it only starts a step's receive work; every other frame
 * one unit. Judged by the ID alone. */
static uint32_t rx_cost(const ade_t *self, const ade_can_frame_t *frame)
{
    uint32_t node_id = ADE_ID_NODE_CMD_BASE;
    if (self->side == ADE_SIDE_R) {
        node_id += ADE_ID_SIDE_STRIDE;
    }
    return (frame->id == node_id) ? ADE_RX_PER_STEP : 1U;
}

/* Applies queued frames in arrival order while the step's budget lasts
 * (ade.h): at most ADE_RX_PER_STEP frames, and a frame that changed an axis
 * or the node is the last one of the step. */
static void rx_process(ade_t *self)
{
    uint32_t budget = ADE_RX_PER_STEP;
    for (uint32_t k = 0U; k < ADE_RX_PER_STEP; k++) {
        if ((self->rxq_count > 0U) && (budget > 0U)) {
            /* rxq_head < ADE_RX_QUEUE always; the modulo states it where an
             * analyser sees it (make prove). */
            const uint32_t head = self->rxq_head % ADE_RX_QUEUE;
            const uint32_t cost = rx_cost(self, &self->rxq[head]);
            if (cost <= budget) {
                budget -= cost;
                self->rxq_head = (head + 1U) % ADE_RX_QUEUE;
                self->rxq_count--;
                if (dispatch(self, &self->rxq[head], self->rxq_tick[head])) {
                    budget = 0U;
                }
            } else {
                budget = 0U;
            }
        }
    }
}

static void motor_out(ade_outputs_t *out, uint32_t i, const axis_out_t *ao)
{
    out->motor[i].current_ma = ao->current_ma;
    out->motor[i].dir_positive = ao->dir_positive;
    out->motor[i].enable = ao->enable;
}

/* One axis per step takes its wheel's temperature (axis_set_temperature):
 * each axis every ADE_AXES steps, one table search per step instead of six.
 * Both axes of wheel w (DRV w and STR w) read temperature w. */
static void refresh_temperature(ade_t *self, const ade_sensors_t *s)
{
    const uint32_t i = self->temp_axis;
    const uint32_t w = (i < (uint32_t)ADE_DRV_AXES) ? i : (i - (uint32_t)ADE_DRV_AXES);
    axis_set_temperature(&self->axis[i], sensors_temp_c(s->temp_0p1c[w]));
    uint32_t next = i + 1U;
    if (next >= (uint32_t)ADE_AXES) {
        next = 0U;
    }
    self->temp_axis = next;
}

/* DRV axes first, then STR, in axis order; wheel w is axis w of each kind. */
static void step_axes(ade_t *self, const ade_inputs_t *in, ade_outputs_t *out)
{
    const ade_sensors_t *s = &in->sensors;
    axis_out_t ao;
    refresh_temperature(self, s);
    for (uint32_t w = 0U; w < (uint32_t)ADE_DRV_AXES; w++) {
        axis_sample_stale(&self->axis[w], in->sensors_stale);
        const axis_raw_t raw = { s->drv_encoder_counts[w], 0U, 0, s->current_ma[w], s->drv_voltage_mv[w] };
        axis_step(&self->axis[w], &raw, &ao);
        motor_out(out, w, &ao);
    }
    for (uint32_t w = 0U; w < (uint32_t)ADE_STR_AXES; w++) {
        const uint32_t i = (uint32_t)ADE_DRV_AXES + w;
        const axis_raw_t raw = { 0U, s->str_pot_counts[w], s->str_motor_rate_counts[w], s->current_ma[i], 0 };
        axis_step(&self->axis[i], &raw, &ao);
        motor_out(out, i, &ao);
    }
}

static uint8_t reset_kind_code(axis_reset_t r)
{
    uint8_t code;
    switch (r) {
    case AXIS_RESET_HARD:
        code = 2U;
        break;
    case AXIS_RESET_SOFT:
        code = 1U;
        break;
    case AXIS_RESET_NONE:
    default:
        code = 0U;
        break;
    }
    return code;
}

static void push(ade_outputs_t *out, const ade_can_frame_t *f)
{
    if ((out->tx_count < ADE_TX_MAX) && (f->len > 0U)) {
        out->tx[out->tx_count] = *f;
        out->tx_count++;
    }
}

static uint8_t axis_bits(const ade_t *self, bool faults)
{
    uint8_t bits = 0U;
    for (uint32_t i = 0U; i < ADE_AXES; i++) {
        bool set;
        if (faults) {
            set = self->axis[i].faults != AXIS_FAULT_NONE;
        } else {
            set = self->axis[i].enabled;
        }
        if (set) {
            bits |= (uint8_t)(1U << i);
        }
    }
    return bits;
}

tm_node_state_t ade_node_state(const ade_t *self)
{
    tm_node_state_t st = TM_NODE_STANDBY;
    bool any_timeout = false;
    for (uint32_t i = 0U; i < ADE_AXES; i++) {
        any_timeout = any_timeout || self->timeout_stop[i];
    }
    if (!self->started) {
        st = TM_NODE_BOOT;
    } else if (axis_bits(self, true) != 0U) {
        st = TM_NODE_FAULT;
    } else if (any_timeout) {
        st = TM_NODE_SAFE_STOP;
    } else if (axis_bits(self, false) != 0U) {
        st = TM_NODE_OPERATIONAL;
    } else {
        /* nothing enabled */
    }
    return st;
}

static void send_telemetry(ade_t *self, const ade_inputs_t *in, ade_outputs_t *out)
{
    const uint32_t tm_slot =
        (self->tick + TM_PERIOD_STEPS - SIDE_SLOT_OFFSET(self->side, TM_PERIOD_STEPS)) % TM_PERIOD_STEPS;
    const uint32_t st_slot =
        (self->tick + STATUS_PERIOD_STEPS - SIDE_SLOT_OFFSET(self->side, STATUS_PERIOD_STEPS)) %
        STATUS_PERIOD_STEPS;
    ade_can_frame_t f;
    if (tm_slot < ADE_AXES) {
        axis_tm_t a;
        axis_get_tm(&self->axis[tm_slot], &a);
        const tm_axis_t t = { a.pos_rad,
                              a.rate_radps,
                              a.current_a,
                              (uint8_t)a.state,
                              reset_kind_code(a.last_reset),
                              (uint16_t)(a.faults & AXIS_FAULT_TM_MASK),
                              self->timeout_stop[tm_slot] };
        tm_pack_axis(self->side, (uint8_t)tm_slot, &t, &f);
        push(out, &f);
    }
    if (st_slot == STATUS_SLOT) {
        const tm_status_t st = { ade_node_state(self),  self->hb_ok,       axis_bits(self, false),
                                 axis_bits(self, true), in->port_overruns, in->port_worst_step_us,
                                 self->status_alive };
        self->status_alive = (uint8_t)((self->status_alive + 1U) & 0x0FU);
        tm_pack_status(self->side, &st, &f);
        push(out, &f);
    }
    if (st_slot == ERRORS_SLOT) {
        tm_pack_errors(self->side, &self->rx.count, &f);
        push(out, &f);
    }
    for (uint32_t k = 0U; k < self->rsp_count; k++) {
        push(out, &self->rsp[k]);
    }
    self->rsp_count = 0U;
}

void ade_step(ade_t *self, uint32_t tick, const ade_inputs_t *in, ade_outputs_t *out)
{
    self->tick = tick;
    self->started = true;
    out->tx_count = 0U;
    rx_enqueue(self, in);
    rx_process(self);
    supervise_timeouts(self);
    step_axes(self, in, out);
    send_telemetry(self, in, out);
}

bool ade_axis_tm(const ade_t *self, uint32_t axis, axis_tm_t *tm)
{
    bool ok = false;
    if (axis < ADE_AXES) {
        axis_get_tm(&self->axis[axis], tm);
        ok = true;
    }
    return ok;
}

const cmd_counters_t *ade_counters(const ade_t *self)
{
    return &self->rx.count;
}
