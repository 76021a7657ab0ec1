/* obc_emu.c — the OBC node: script player, locomotion host, axis commander, telemetry sink. */
#include "obc_emu.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "ade_can.h"
#include "cmd.h"
#include "dbc_meta.h"
#include "e2e.h"

#define NS_PER_MS  1000000ULL
#define CAN_IDS    2048U
#define RAD_TO_DEG (180.0 / M_PI)

/* Signals of one axis command message, looked up once. */
typedef struct {
    const dbc_message_t *msg;
    const dbc_signal_t *mode, *target, *rate_limit, *accel_limit;
} axis_cmd_sigs_t;

struct obc_emu {
    obc_emu_config_t cfg;
    obc_cmd_t *cmds;
    size_t n_cmds;
    size_t next_cmd;
    char source[OBC_SCRIPT_ROVER_MAX];
    can_port_t port;
    rover_loco_t loco;
    loco_seq_t seq;
    loco_request_t request;
    loco_seq_output_t out;
    loco_seq_state_t last_state;
    loco_seq_reason_t last_change_reason;
    e2e_tx_t e2e[CAN_IDS];
    axis_cmd_sigs_t axis_cmd[OBC_SIDES][OBC_AXES];
    uint64_t period_ns, hb_period_ns, tm_timeout_ns;
    uint64_t next_seq_ns, next_hb_ns;
    uint64_t last_t_ns, last_seq_t_ns;
    bool stepped, seq_stepped;
    bool tm_complete_seen; /* every wheel has been fresh at least once */
    bool tm_stale;         /* state of the last sequencer step, for events */
    obc_telemetry_t tm;
    bool seen_enabled[OBC_SIDES][OBC_AXES]; /* TM has shown the axis enabled since the last DISABLE */
    uint32_t wheel_faults;                  /* as reported to the sequencer at the last step */
    obc_counters_t count;
    obc_event_t *events;
    size_t n_events, cap_events;
};

/* ------------------------------------------------------------------ small helpers */

uint8_t obc_wheel_side(uint32_t wheel)
{
    return (uint8_t)(wheel % 2U);
}

uint8_t obc_wheel_position(uint32_t wheel)
{
    return (uint8_t)((wheel / 2U) % 3U);
}

static const char *side_source(uint8_t side)
{
    return side == (uint8_t)ADE_SIDE_L ? "ade_l" : "ade_r";
}

static void add_event(obc_emu_t *e, uint64_t t_ns, const char *source, const char *name, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

static void add_event(obc_emu_t *e, uint64_t t_ns, const char *source, const char *name, const char *fmt, ...)
{
    if (e->n_events >= OBC_EMU_EVENTS_MAX) {
        e->count.events_dropped++;
        return;
    }
    if (e->n_events == e->cap_events) {
        size_t cap = e->cap_events ? e->cap_events * 2U : 256U;
        obc_event_t *p = realloc(e->events, cap * sizeof *p);
        if (p == NULL) {
            e->count.events_dropped++;
            return;
        }
        e->events = p;
        e->cap_events = cap;
    }
    obc_event_t *ev = &e->events[e->n_events++];
    ev->t_ns = t_ns;
    ev->source = source;
    ev->name = name;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(ev->detail, sizeof ev->detail, fmt, ap);
    va_end(ap);
    /* The CSV has no quoting: keep the detail free of separators. */
    for (char *c = ev->detail; *c != '\0'; c++) {
        if (*c == ',' || *c == '\n' || *c == '\r') {
            *c = ';';
        }
    }
}

static double clamp_to_signal(const dbc_signal_t *s, double v)
{
    return fmin(fmax(v, s->minimum), s->maximum);
}

static void put_signal(const dbc_signal_t *s, uint8_t *data, double phys)
{
    uint64_t raw = 0;
    if (dbc_to_raw(s, clamp_to_signal(s, isfinite(phys) ? phys : 0.0), &raw)) {
        dbc_put_raw(s, data, raw);
    }
}

static double get_signal(const dbc_message_t *m, const char *name, const uint8_t *data)
{
    const dbc_signal_t *s = dbc_find_signal(m, name);
    return s != NULL ? dbc_from_raw(s, dbc_get_raw(s, data)) : 0.0;
}

static void send_frame(obc_emu_t *e, const sil_frame_t *f, uint64_t t_ns)
{
    if (can_port_send(&e->port, f, t_ns) == 0) {
        e->count.frames_sent++;
    } else {
        e->count.send_failures++;
        add_event(e, t_ns, "obc", "send_failed", "id 0x%03X refused by the port", (unsigned)f->id);
    }
}

static void protect_and_send(obc_emu_t *e, sil_frame_t *f, uint64_t t_ns)
{
    if (f->len == E2E_FRAME_LEN && f->id < CAN_IDS) {
        e2e_protect(&e->e2e[f->id], (uint16_t)f->id, f->data);
    }
    send_frame(e, f, t_ns);
}

static void start_frame(sil_frame_t *f, const dbc_message_t *m)
{
    memset(f, 0, sizeof *f);
    f->id = m->id;
    f->len = m->length;
}

/* ------------------------------------------------------------------ receive */

static void decode_axis_tm(obc_emu_t *e, const dbc_message_t *m, uint8_t side, uint8_t axis,
                           const sil_frame_t *f, uint64_t t_ns)
{
    obc_axis_tm_t *a = &e->tm.axis[side][axis];
    const uint16_t old_faults = a->faults;
    const bool was_valid = a->valid;
    a->valid = true;
    a->t_rx_ns = t_ns;
    a->frames++;
    a->position_rad = (float)get_signal(m, "Position", f->data);
    a->rate_radps = (float)get_signal(m, "Rate", f->data);
    a->current_a = (float)get_signal(m, "Current", f->data);
    a->state = (uint8_t)get_signal(m, "State", f->data);
    a->reset_kind = (uint8_t)get_signal(m, "ResetKind", f->data);
    a->timeout_stop = get_signal(m, "TimeoutStop", f->data) > 0.5;
    a->faults = (uint16_t)get_signal(m, "Faults", f->data);
    if (a->state != 0U) {
        e->seen_enabled[side][axis] = true;
    }
    if (a->faults != old_faults && (was_valid || a->faults != 0U)) {
        add_event(e, t_ns, side_source(side), "axis_faults", "%s faults 0x%02X -> 0x%02X", m->name,
                  old_faults, a->faults);
    }
}

static const char *node_state_name(uint8_t st)
{
    static const char *const names[] = { "BOOT", "STANDBY", "OPERATIONAL", "SAFE_STOP", "FAULT" };
    return st < 5U ? names[st] : "UNKNOWN";
}

static void decode_status(obc_emu_t *e, const dbc_message_t *m, uint8_t side, const sil_frame_t *f,
                          uint64_t t_ns)
{
    obc_ade_status_t *s = &e->tm.status[side];
    const uint8_t old = s->node_state;
    const bool was_valid = s->valid;
    s->valid = true;
    s->t_rx_ns = t_ns;
    s->node_state = (uint8_t)get_signal(m, "NodeState", f->data);
    s->heartbeat_ok = get_signal(m, "HeartbeatOk", f->data) > 0.5;
    s->axis_enabled = (uint8_t)get_signal(m, "AxisEnabled", f->data);
    s->axis_fault = (uint8_t)get_signal(m, "AxisFault", f->data);
    s->overruns = (uint16_t)get_signal(m, "Overruns", f->data);
    s->worst_step_us = (uint16_t)get_signal(m, "WorstStepUs", f->data);
    s->alive = (uint8_t)get_signal(m, "Alive", f->data);
    if (!was_valid || old != s->node_state) {
        add_event(e, t_ns, side_source(side), "node_state", "%s -> %s",
                  was_valid ? node_state_name(old) : "-", node_state_name(s->node_state));
    }
}

static void decode_errors(obc_emu_t *e, const dbc_message_t *m, uint8_t side, const sil_frame_t *f,
                          uint64_t t_ns)
{
    obc_ade_errors_t *r = &e->tm.errors[side];
    r->valid = true;
    r->t_rx_ns = t_ns;
    r->crc = (uint8_t)get_signal(m, "CrcErrors", f->data);
    r->counter_repeats = (uint8_t)get_signal(m, "CounterRepeats", f->data);
    r->counter_jumps = (uint8_t)get_signal(m, "CounterJumps", f->data);
    r->length = (uint8_t)get_signal(m, "LengthErrors", f->data);
    r->range = (uint8_t)get_signal(m, "RangeErrors", f->data);
    r->mode = (uint8_t)get_signal(m, "ModeErrors", f->data);
    r->unknown_ids = (uint8_t)get_signal(m, "UnknownIds", f->data);
    r->timeouts = (uint8_t)get_signal(m, "Timeouts", f->data);
}

static void decode_param_rsp(obc_emu_t *e, const dbc_message_t *m, uint8_t side, const sil_frame_t *f,
                             uint64_t t_ns)
{
    static const char *const status_names[] = { "OK",        "UNKNOWN_ID", "OUT_OF_RANGE",
                                                "READ_ONLY", "BAD_AXIS",   "NOT_ALLOWED" };
    obc_param_rsp_t *p = &e->tm.param_rsp[side];
    p->valid = true;
    p->t_rx_ns = t_ns;
    p->count++;
    p->param_id = (uint8_t)get_signal(m, "ParamId", f->data);
    p->status = (uint8_t)get_signal(m, "Status", f->data);
    p->axis = (uint8_t)get_signal(m, "Axis", f->data);
    p->value = (float)get_signal(m, "Value", f->data);
    add_event(e, t_ns, side_source(side), "param_rsp", "id %u axis %u %s value %g", (unsigned)p->param_id,
              (unsigned)p->axis, p->status < 6U ? status_names[p->status] : "UNKNOWN", (double)p->value);
}

/* Dispatches one received frame by its identifier block (ade_can.h). */
static void receive_frame(obc_emu_t *e, const sil_frame_t *f, uint64_t t_ns)
{
    e->count.frames_received++;
    const uint32_t id = f->id;
    const uint32_t base = id & ADE_ID_BLOCK_MASK & ~ADE_ID_SIDE_STRIDE;
    const uint8_t side = (uint8_t)((id & ADE_ID_SIDE_STRIDE) != 0U ? ADE_SIDE_R : ADE_SIDE_L);
    const uint32_t low = id & 0x0FU;
    const dbc_message_t *m = (f->flags & SIL_FRAME_EFF) ? NULL : dbc_find_message_id(&flight_dbc, id);
    const bool tm = base == ADE_ID_AXIS_TM_BASE && low < OBC_AXES;
    const bool status = base == (ADE_ID_STATUS_BASE & ADE_ID_BLOCK_MASK) && low <= 2U;
    if (m == NULL || (!tm && !status)) {
        e->count.unknown_frames++;
        return;
    }
    if (f->len != m->length || (f->flags & SIL_FRAME_FD) != 0U) {
        e->count.malformed_frames++;
        return;
    }
    e->count.telemetry_received++;
    if (tm) {
        decode_axis_tm(e, m, side, (uint8_t)low, f, t_ns);
    } else if (low == (ADE_ID_STATUS_BASE & 0x0FU)) {
        decode_status(e, m, side, f, t_ns);
    } else if (low == (ADE_ID_ERRORS_BASE & 0x0FU)) {
        decode_errors(e, m, side, f, t_ns);
    } else {
        decode_param_rsp(e, m, side, f, t_ns);
    }
}

static void receive_all(obc_emu_t *e, uint64_t t_ns)
{
    sil_frame_t f;
    uint64_t t_rx = 0;
    while (can_port_recv(&e->port, &f, t_ns, &t_rx) == 1) {
        receive_frame(e, &f, t_rx);
    }
}

/* ------------------------------------------------------------------ send */

static void send_heartbeat(obc_emu_t *e, uint64_t t_ns)
{
    const dbc_message_t *m = dbc_find_message_id(&flight_dbc, ADE_ID_OBC_HEARTBEAT);
    sil_frame_t f;
    start_frame(&f, m);
    put_signal(dbc_find_signal(m, "ObcMode"), f.data, (double)CMD_OBC_ACTIVE);
    put_signal(dbc_find_signal(m, "UptimeMs"), f.data, (double)((t_ns / NS_PER_MS) & 0xFFFFFFFFULL));
    protect_and_send(e, &f, t_ns);
}

static void send_node_cmd(obc_emu_t *e, const obc_node_cmd_t *n, uint8_t side, uint64_t t_ns)
{
    const uint32_t id = ADE_ID_NODE_CMD_BASE + ADE_ID_SIDE_STRIDE * side;
    const dbc_message_t *m = dbc_find_message_id(&flight_dbc, id);
    sil_frame_t f;
    start_frame(&f, m);
    put_signal(dbc_find_signal(m, "Command"), f.data, n->command);
    put_signal(dbc_find_signal(m, "Axis"), f.data, n->axis);
    put_signal(dbc_find_signal(m, "ParamId"), f.data, n->param_id);
    put_signal(dbc_find_signal(m, "Value"), f.data, (double)n->value);
    protect_and_send(e, &f, t_ns);
}

static void send_axis_cmd(obc_emu_t *e, uint8_t side, uint8_t axis, cmd_mode_t mode, float target,
                          float rate_limit, float accel_limit, uint64_t t_ns)
{
    const axis_cmd_sigs_t *s = &e->axis_cmd[side][axis];
    sil_frame_t f;
    start_frame(&f, s->msg);
    put_signal(s->mode, f.data, (double)mode);
    put_signal(s->target, f.data, (double)target);
    put_signal(s->rate_limit, f.data, (double)rate_limit);
    put_signal(s->accel_limit, f.data, (double)accel_limit);
    protect_and_send(e, &f, t_ns);
}

static void send_axis_commands(obc_emu_t *e, const loco_wheels_t *cmd, uint64_t t_ns)
{
    for (uint8_t side = 0; side < OBC_SIDES; side++) {
        for (uint32_t w = 0; w < LOCO_WHEEL_COUNT; w++) {
            if (obc_wheel_side(w) != side) {
                continue;
            }
            const uint8_t pos = obc_wheel_position(w);
            send_axis_cmd(e, side, pos, CMD_MODE_RATE, cmd->rate_radps[w], e->loco.wheel_rate_radps,
                          e->loco.wheel_accel_radps2, t_ns);
            send_axis_cmd(e, side, (uint8_t)(3U + pos), CMD_MODE_POSITION, cmd->steer_rad[w],
                          e->loco.steer_rate_radps, e->loco.steer_accel_radps2, t_ns);
        }
    }
}

/* ------------------------------------------------------------------ script */

static void describe_manoeuvre(const loco_manoeuvre_t *m, char *buf, size_t len)
{
    switch (m->kind) {
    case LOCO_MAN_STRAIGHT:
        snprintf(buf, len, "speed %g m/s distance %g m", (double)m->speed_mps, (double)m->end_distance_m);
        break;
    case LOCO_MAN_ACKERMANN:
        snprintf(buf, len, "speed %g m/s heading %g deg", (double)m->speed_mps, m->heading_rad * RAD_TO_DEG);
        break;
    case LOCO_MAN_GENERIC_ACKERMANN:
        snprintf(buf, len, "icr (%g %g) m speed %g m/s control (%g %g) m", (double)m->icr_x_m,
                 (double)m->icr_y_m, (double)m->speed_mps, (double)m->control_x_m, (double)m->control_y_m);
        break;
    case LOCO_MAN_POINT_TURN:
        snprintf(buf, len, "rate %g deg/s rotation %g deg", m->yaw_rate_radps * RAD_TO_DEG,
                 m->end_rotation_rad * RAD_TO_DEG);
        break;
    case LOCO_MAN_GENERIC_POINT_TURN:
        snprintf(buf, len, "icr (%g %g) m rate %g deg/s rotation %g deg", (double)m->icr_x_m,
                 (double)m->icr_y_m, m->yaw_rate_radps * RAD_TO_DEG, m->end_rotation_rad * RAD_TO_DEG);
        break;
    case LOCO_MAN_CRAB:
        snprintf(buf, len, "speed %g m/s angle %g deg distance %g m", (double)m->speed_mps,
                 m->crab_angle_rad * RAD_TO_DEG, (double)m->end_distance_m);
        break;
    case LOCO_MAN_STOP:
    default:
        snprintf(buf, len, "-");
        break;
    }
}

/* After a DISABLE the axes are meant to be disabled: no longer a dropout. */
static void forget_enabled(obc_emu_t *e, const obc_node_cmd_t *n, uint8_t side)
{
    if (n->command != (uint8_t)CMD_NODE_DISABLE) {
        return;
    }
    for (uint8_t a = 0; a < OBC_AXES; a++) {
        if (n->axis == ADE_AXIS_ALL || n->axis == a) {
            e->seen_enabled[side][a] = false;
        }
    }
}

static void apply_entry(obc_emu_t *e, const obc_cmd_t *c, uint64_t t_ns)
{
    char what[96];
    e->count.script_entries++;
    switch (c->kind) {
    case OBC_CMD_MANOEUVRE:
        e->request.id++;
        e->request.manoeuvre = c->manoeuvre;
        describe_manoeuvre(&c->manoeuvre, what, sizeof what);
        add_event(e, t_ns, "script", "manoeuvre", "line %u: %s %s", c->line,
                  obc_manoeuvre_name(c->manoeuvre.kind), what);
        break;
    case OBC_CMD_NODE:
        for (uint8_t side = 0; side < OBC_SIDES; side++) {
            if ((c->node.sides & (1U << side)) != 0U) {
                send_node_cmd(e, &c->node, side, t_ns);
                forget_enabled(e, &c->node, side);
            }
        }
        add_event(e, t_ns, "script", obc_node_command_name(c->node.command),
                  "line %u: sides %s axis %u param %u value %g", c->line,
                  c->node.sides == OBC_SIDE_ALL ? "L+R" : (c->node.sides == OBC_SIDE_L ? "L" : "R"),
                  (unsigned)c->node.axis, (unsigned)c->node.param_id, (double)c->node.value);
        break;
    case OBC_CMD_RAW: {
        sil_frame_t f = c->raw.frame;
        if (c->raw.auto_e2e) {
            protect_and_send(e, &f, t_ns);
        } else {
            send_frame(e, &f, t_ns);
        }
        add_event(e, t_ns, "script", "message", "line %u: %s id 0x%03X%s", c->line, c->raw.msg->name,
                  (unsigned)f.id, c->raw.auto_e2e ? " (auto E2E)" : " (as written)");
        break;
    }
    default:
        add_event(e, t_ns, "script", "ignored", "line %u: unknown entry kind %d", c->line, (int)c->kind);
        break;
    }
}

static void apply_due_entries(obc_emu_t *e, uint64_t t_ns)
{
    while (e->next_cmd < e->n_cmds && e->cmds[e->next_cmd].at_ns <= t_ns) {
        apply_entry(e, &e->cmds[e->next_cmd], t_ns);
        e->next_cmd++;
    }
}

/* ------------------------------------------------------------------ locomotion */

/* Measured wheels from the latest telemetry; false if any wheel is stale. */
static bool gather_measured(obc_emu_t *e, uint64_t t_ns, loco_wheels_t *meas)
{
    bool fresh = true;
    for (uint32_t w = 0; w < LOCO_WHEEL_COUNT; w++) {
        const uint8_t side = obc_wheel_side(w), pos = obc_wheel_position(w);
        const obc_axis_tm_t *drv = &e->tm.axis[side][pos];
        const obc_axis_tm_t *str = &e->tm.axis[side][3U + pos];
        const bool str_ok = str->valid && t_ns - str->t_rx_ns <= e->tm_timeout_ns;
        const bool drv_ok = drv->valid && t_ns - drv->t_rx_ns <= e->tm_timeout_ns;
        meas->steer_rad[w] = str_ok ? str->position_rad : NAN;
        meas->rate_radps[w] = drv_ok ? drv->rate_radps : NAN;
        fresh = fresh && str_ok && drv_ok;
    }
    return fresh;
}

static void note_telemetry(obc_emu_t *e, bool fresh, uint64_t t_ns)
{
    if (fresh && !e->tm_complete_seen) {
        e->tm_complete_seen = true;
        add_event(e, t_ns, "tm", "fresh", "telemetry of every wheel received");
    } else if (e->tm_complete_seen && fresh == e->tm_stale) {
        add_event(e, t_ns, "tm", fresh ? "fresh" : "stale",
                  fresh ? "telemetry of every wheel fresh again"
                        : "a wheel's telemetry is older than the timeout");
    } else {
        /* no change */
    }
    if (e->tm_complete_seen && !fresh) {
        e->count.stale_telemetry++;
    }
    e->tm_stale = !fresh;
}

static void log_seq_output(obc_emu_t *e, const loco_seq_output_t *o, uint64_t t_ns)
{
    if (o->state != e->last_state) {
        add_event(e, t_ns, "seq", "state", "%s -> %s (%s)", loco_seq_state_name(e->last_state),
                  loco_seq_state_name(o->state), loco_seq_reason_name(o->reason));
        e->last_state = o->state;
        e->last_change_reason = o->reason;
    } else if (o->reason != LOCO_REASON_NONE) {
        add_event(e, t_ns, "seq", "event", "%s in %s", loco_seq_reason_name(o->reason),
                  loco_seq_state_name(o->state));
    } else {
        /* nothing happened */
    }
    if (o->reason == LOCO_REASON_REJECTED) {
        add_event(e, t_ns, "seq", "rejected", "request %u: %s", (unsigned)e->request.id,
                  loco_status_name(o->request_status));
    }
    const bool accepted = o->reason == LOCO_REASON_NEW_MANOEUVRE || o->reason == LOCO_REASON_BLENDED ||
                          o->reason == LOCO_REASON_INCOMPATIBLE;
    if (accepted && o->warnings != 0U) {
        add_event(e, t_ns, "seq", "clamped", "request %u: warning bits 0x%02X", (unsigned)e->request.id,
                  (unsigned)o->warnings);
    }
}

/* An axis is unhealthy when it reports a latched fault, when its ADE has
 * dropped out (telemetry older than the timeout, once every wheel has been
 * seen), or when it reads DISABLED after having been enabled (the ADE was
 * reset: power-on state) — the sequencer's FDIR rule (sequencer.h). */
static bool axis_unhealthy(const obc_emu_t *e, uint8_t side, uint8_t axis, uint64_t t_ns)
{
    const obc_axis_tm_t *a = &e->tm.axis[side][axis];
    if (!a->valid) {
        return e->tm_complete_seen;
    }
    const bool stale = e->tm_complete_seen && t_ns - a->t_rx_ns > e->tm_timeout_ns;
    const bool reset = e->seen_enabled[side][axis] && a->state == 0U;
    return a->faults != 0U || a->state == 4U || stale || reset;
}

static uint32_t wheel_faults(const obc_emu_t *e, uint64_t t_ns)
{
    uint32_t mask = 0U;
    for (uint32_t w = 0; w < LOCO_WHEEL_COUNT; w++) {
        const uint8_t side = obc_wheel_side(w), pos = obc_wheel_position(w);
        if (axis_unhealthy(e, side, pos, t_ns) || axis_unhealthy(e, side, (uint8_t)(3U + pos), t_ns)) {
            mask |= 1U << w;
        }
    }
    return mask;
}

/* FDIR stop: a controlled stop of all twelve axes (each ADE ramps its drives
 * down at its stop deceleration and holds its steering). */
static void send_stop_commands(obc_emu_t *e, uint64_t t_ns)
{
    for (uint8_t side = 0; side < OBC_SIDES; side++) {
        for (uint8_t axis = 0; axis < OBC_AXES; axis++) {
            const bool drv = axis < 3U;
            send_axis_cmd(e, side, axis, CMD_MODE_STOP, 0.0f,
                          drv ? e->loco.wheel_rate_radps : e->loco.steer_rate_radps,
                          drv ? e->loco.wheel_accel_radps2 : e->loco.steer_accel_radps2, t_ns);
        }
    }
}

static void report_faults(obc_emu_t *e, uint64_t t_ns)
{
    const uint32_t mask = wheel_faults(e, t_ns);
    if (mask != e->wheel_faults) {
        add_event(e, t_ns, "obc", "wheel_faults", "faulty wheels 0x%02X -> 0x%02X", (unsigned)e->wheel_faults,
                  (unsigned)mask);
        e->wheel_faults = mask;
    }
    (void)loco_seq_report_faults(&e->seq, mask);
}

static void run_locomotion(obc_emu_t *e, uint64_t t_ns)
{
    loco_wheels_t meas;
    const bool fresh = gather_measured(e, t_ns, &meas);
    note_telemetry(e, fresh, t_ns);
    report_faults(e, t_ns);
    e->tm.measured = meas;
    float dt_s = (float)e->period_ns * 1e-9f;
    if (e->seq_stepped) {
        dt_s = (float)((double)(t_ns - e->last_seq_t_ns) * 1e-9);
    }
    if (dt_s > LOCO_SEQ_MAX_DT_S) {
        dt_s = LOCO_SEQ_MAX_DT_S;
    }
    loco_seq_output_t o;
    const loco_status_t st = loco_seq_step(&e->seq, &dt_s, &e->request, &meas, &o);
    e->count.seq_steps++;
    if (st != LOCO_OK) {
        e->count.seq_errors++;
        add_event(e, t_ns, "seq", "error", "loco_seq_step: %s", loco_status_name(st));
    }
    if (st != LOCO_ERR_NULL) {
        e->out = o;
        log_seq_output(e, &o, t_ns);
    }
    e->last_seq_t_ns = t_ns;
    e->seq_stepped = true;
    if (e->out.state == LOCO_SEQ_FDIR) {
        if (o.state_changed && o.reason == LOCO_REASON_TRACTION_LOSS) {
            add_event(e, t_ns, "obc", "fdir_stop", "controlled stop of every axis: traction loss (slip %.2f)",
                      (double)e->seq.slip.slip);
        } else if (o.state_changed) {
            add_event(e, t_ns, "obc", "fdir_stop", "controlled stop of every axis: faulty wheels 0x%02X",
                      (unsigned)o.fdir_mask);
        }
        send_stop_commands(e, t_ns);
    } else {
        send_axis_commands(e, &e->out.cmd, t_ns);
    }
}

/* Next slot of a k * period grid strictly after t_ns. */
static uint64_t next_slot(uint64_t t_ns, uint64_t period_ns)
{
    return (t_ns / period_ns + 1U) * period_ns;
}

/* ------------------------------------------------------------------ public */

void obc_emu_config_from_script(obc_emu_config_t *cfg, const obc_script_t *script)
{
    memset(cfg, 0, sizeof *cfg);
    cfg->obc_period_ms = script->obc_period_ms;
    cfg->heartbeat_period_ms = script->heartbeat_period_ms;
    cfg->telemetry_timeout_ms = script->telemetry_timeout_ms;
    cfg->locomotion = script->locomotion;
    cfg->duration_s = script->duration_s;
    cfg->commands = &script->commands;
    cfg->source = script->source;
}

static int lookup_axis_messages(obc_emu_t *e, char *err, size_t errlen)
{
    for (uint8_t side = 0; side < OBC_SIDES; side++) {
        for (uint8_t axis = 0; axis < OBC_AXES; axis++) {
            axis_cmd_sigs_t *s = &e->axis_cmd[side][axis];
            const uint32_t id = ADE_ID_AXIS_CMD_BASE + ADE_ID_SIDE_STRIDE * side + axis;
            s->msg = dbc_find_message_id(&flight_dbc, id);
            if (s->msg != NULL) {
                s->mode = dbc_find_signal(s->msg, "Mode");
                s->target = dbc_find_signal(s->msg, "Target");
                s->rate_limit = dbc_find_signal(s->msg, "RateLimit");
                s->accel_limit = dbc_find_signal(s->msg, "AccelLimit");
            }
            if (s->msg == NULL || s->mode == NULL || s->target == NULL || s->rate_limit == NULL ||
                s->accel_limit == NULL) {
                snprintf(err, errlen, "flight.dbc has no complete axis command with id 0x%03X", (unsigned)id);
                return -1;
            }
        }
    }
    return 0;
}

static int check_config(const obc_emu_config_t *cfg, char *err, size_t errlen)
{
    if (cfg->obc_period_ms < 1U || cfg->obc_period_ms > 1000U || cfg->heartbeat_period_ms < 1U ||
        cfg->heartbeat_period_ms > 1000U || cfg->telemetry_timeout_ms < 1U || !(cfg->duration_s > 0.0) ||
        cfg->duration_s > OBC_SCRIPT_MAX_DURATION_S) {
        snprintf(err, errlen,
                 "obc_emu: configuration out of range (periods 1..1000 ms, "
                 "telemetry timeout >= 1 ms, 0 < duration <= %g s)",
                 OBC_SCRIPT_MAX_DURATION_S);
        return -1;
    }
    return 0;
}

static int copy_commands(obc_emu_t *e, const obc_cmd_list_t *list, char *err, size_t errlen)
{
    const size_t n = list != NULL ? list->count : 0U;
    e->cmds = calloc(n > 0U ? n : 1U, sizeof *e->cmds);
    if (e->cmds == NULL) {
        snprintf(err, errlen, "obc_emu: out of memory");
        return -1;
    }
    if (n > 0U) {
        memcpy(e->cmds, list->items, n * sizeof *e->cmds);
    }
    e->n_cmds = n;
    return 0;
}

int obc_emu_create(obc_emu_t **out, const rover_model_t *rover, const obc_emu_config_t *cfg,
                   const can_port_t *port, char *err, size_t errlen)
{
    *out = NULL;
    if (rover == NULL || cfg == NULL || port == NULL || check_config(cfg, err, errlen) != 0) {
        if (rover == NULL || cfg == NULL || port == NULL) {
            snprintf(err, errlen, "obc_emu_create: NULL argument");
        }
        return -1;
    }
    obc_emu_t *e = calloc(1U, sizeof *e);
    if (e == NULL) {
        snprintf(err, errlen, "obc_emu: out of memory");
        return -1;
    }
    e->cfg = *cfg;
    e->port = *port;
    snprintf(e->source, sizeof e->source, "%s", cfg->source != NULL ? cfg->source : "");
    e->cfg.source = e->source;
    e->cfg.commands = NULL;
    if (rover_loco_from_config(rover, &e->loco, err, errlen) != 0 ||
        lookup_axis_messages(e, err, errlen) != 0 || copy_commands(e, cfg->commands, err, errlen) != 0) {
        obc_emu_destroy(e);
        return -1;
    }
    if (cfg->slip != NULL) {
        e->loco.seq.slip = *cfg->slip; /* the scenario's slip_monitor: over the rover's defaults */
    }
    e->cfg.slip = NULL;
    const loco_status_t st = loco_seq_init(&e->seq, &e->loco.rover, &e->loco.seq);
    if (st != LOCO_OK) {
        snprintf(err, errlen, "obc_emu: sequencer rejected the rover: %s", loco_status_name(st));
        obc_emu_destroy(e);
        return -1;
    }
    for (uint32_t i = 0; i < CAN_IDS; i++) {
        e2e_tx_init(&e->e2e[i]);
    }
    e->period_ns = cfg->obc_period_ms * NS_PER_MS;
    e->hb_period_ns = cfg->heartbeat_period_ms * NS_PER_MS;
    e->tm_timeout_ns = cfg->telemetry_timeout_ms * NS_PER_MS;
    e->last_state = LOCO_SEQ_INIT;
    e->last_change_reason = LOCO_REASON_POWER_ON;
    e->out.state = LOCO_SEQ_INIT;
    e->out.reason = LOCO_REASON_POWER_ON;
    for (uint32_t w = 0; w < LOCO_WHEEL_COUNT; w++) {
        e->tm.measured.steer_rad[w] = NAN;
        e->tm.measured.rate_radps[w] = NAN;
    }
    add_event(e, 0U, "seq", "state", "- -> %s (%s)", loco_seq_state_name(LOCO_SEQ_INIT),
              loco_seq_reason_name(LOCO_REASON_POWER_ON));
    *out = e;
    return 0;
}

int obc_emu_vo_sample(obc_emu_t *emu, const loco_vo_sample_t *s)
{
    return loco_seq_report_vo(&emu->seq, s) == LOCO_OK ? 0 : -1;
}

void obc_emu_destroy(obc_emu_t *emu)
{
    if (emu != NULL) {
        free(emu->cmds);
        free(emu->events);
        free(emu);
    }
}

int obc_emu_step(obc_emu_t *e, uint64_t t_ns)
{
    if (e->stepped && t_ns < e->last_t_ns) {
        return -1;
    }
    e->stepped = true;
    e->last_t_ns = t_ns;
    receive_all(e, t_ns);
    if (t_ns >= e->next_hb_ns) {
        send_heartbeat(e, t_ns);
        e->next_hb_ns = next_slot(t_ns, e->hb_period_ns);
    }
    apply_due_entries(e, t_ns);
    if (t_ns >= e->next_seq_ns) {
        if (e->cfg.locomotion) {
            run_locomotion(e, t_ns);
        }
        e->next_seq_ns = next_slot(t_ns, e->period_ns);
    }
    return 0;
}

uint64_t obc_emu_next_due_ns(const obc_emu_t *e)
{
    uint64_t t = e->next_hb_ns < e->next_seq_ns ? e->next_hb_ns : e->next_seq_ns;
    if (e->next_cmd < e->n_cmds && e->cmds[e->next_cmd].at_ns < t) {
        t = e->cmds[e->next_cmd].at_ns;
    }
    return t;
}

bool obc_emu_finished(const obc_emu_t *e, uint64_t t_ns)
{
    return (double)t_ns >= e->cfg.duration_s * 1e9;
}

const loco_seq_output_t *obc_emu_seq_output(const obc_emu_t *e)
{
    return &e->out;
}

loco_seq_state_t obc_emu_seq_state(const obc_emu_t *e)
{
    return e->out.state;
}

loco_seq_reason_t obc_emu_seq_reason(const obc_emu_t *e)
{
    return e->last_change_reason;
}

const loco_wheels_t *obc_emu_targets(const obc_emu_t *e)
{
    return &e->out.cmd;
}

const obc_telemetry_t *obc_emu_telemetry(const obc_emu_t *e)
{
    return &e->tm;
}

const obc_counters_t *obc_emu_counters(const obc_emu_t *e)
{
    return &e->count;
}

const rover_loco_t *obc_emu_rover(const obc_emu_t *e)
{
    return &e->loco;
}

const obc_event_t *obc_emu_events(const obc_emu_t *e, size_t *n)
{
    *n = e->n_events;
    return e->events;
}

int obc_emu_write_events_csv(const obc_emu_t *e, FILE *fp)
{
    int bad = fprintf(fp, "time_s,source,event,detail\n") < 0;
    for (size_t i = 0; i < e->n_events && !bad; i++) {
        const obc_event_t *ev = &e->events[i];
        bad = fprintf(fp, "%.6f,%s,%s,%s\n", (double)ev->t_ns * 1e-9, ev->source, ev->name, ev->detail) < 0;
    }
    return bad ? -1 : 0;
}

/* ------------------------------------------------------------------ commands from outside (rover.fmu) */

/* An entry appended while the run goes on (issue 17, rover.fmu): it is then
 * applied by obc_emu_step exactly as a script entry of that time would be,
 * at the same place in the step. No shipped scenario calls it. */
int obc_emu_append(obc_emu_t *e, const obc_cmd_t *c)
{
    if (e->n_cmds > 0 && c->at_ns < e->cmds[e->n_cmds - 1].at_ns) {
        return -1;
    }
    obc_cmd_t *grown = realloc(e->cmds, (e->n_cmds + 1) * sizeof *grown);
    if (grown == NULL) {
        return -1;
    }
    e->cmds = grown;
    e->cmds[e->n_cmds++] = *c;
    return 0;
}
