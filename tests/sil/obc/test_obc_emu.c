/* Tests of sil/obc/obc_emu: the OBC node against a fake port (frames captured and injected). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "ade_can.h"
#include "cmd.h"
#include "dbc_meta.h"
#include "e2e.h"
#include "ik.h"
#include "obc_emu.h"
#include "rover_load.h"
#include "tm.h"

#define MS       1000000ULL
#define FAKE_MAX 20000

typedef struct {
    sil_frame_t f;
    uint64_t t_ns;
} stamped_t;

typedef struct {
    stamped_t sent[FAKE_MAX];
    size_t n_sent;
    stamped_t inbox[FAKE_MAX];
    size_t n_in, next_in;
    bool refuse;
} fake_t;

static fake_t fake;
static char err[1024];
static rover_model_t rover;

static int fake_send(void *ctx, const sil_frame_t *f, uint64_t t_ns)
{
    fake_t *k = ctx;
    if (k->refuse || k->n_sent >= FAKE_MAX) {
        return -1;
    }
    k->sent[k->n_sent].f = *f;
    k->sent[k->n_sent].t_ns = t_ns;
    k->n_sent++;
    return 0;
}

static int fake_recv(void *ctx, sil_frame_t *f, uint64_t t_ns, uint64_t *t_rx_ns)
{
    fake_t *k = ctx;
    if (k->next_in < k->n_in && k->inbox[k->next_in].t_ns <= t_ns) {
        *f = k->inbox[k->next_in].f;
        if (t_rx_ns != NULL) {
            *t_rx_ns = k->inbox[k->next_in].t_ns;
        }
        k->next_in++;
        return 1;
    }
    return 0;
}

static const can_port_t PORT = { &fake, fake_send, fake_recv, "fake" };

static int setup(void **state)
{
    (void)state;
    memset(&fake, 0, sizeof fake);
    return rover_load_named("ivbb", &rover, err, sizeof err) == ROVER_OK ? 0 : -1;
}

/* Emulator from script text; the script is freed (the emulator keeps a copy). */
static obc_emu_t *make_emu(const char *text)
{
    obc_script_t s;
    if (obc_script_load_string("t.yaml", text, &s, err, sizeof err) != YDOC_OK) {
        print_error("%s\n", err);
        return NULL;
    }
    obc_emu_config_t cfg;
    obc_emu_config_from_script(&cfg, &s);
    obc_emu_t *e = NULL;
    const int rc = obc_emu_create(&e, &rover, &cfg, &PORT, err, sizeof err);
    obc_script_free(&s);
    return rc == 0 ? e : NULL;
}

static void inject(const ade_can_frame_t *a, uint64_t t_ns)
{
    stamped_t *s = &fake.inbox[fake.n_in++];
    memset(s, 0, sizeof *s);
    s->f.id = a->id;
    s->f.len = a->len;
    memcpy(s->f.data, a->data, a->len);
    s->t_ns = t_ns;
}

/* TM of all twelve axes, as if the wheels were at (steer, rate). */
static void inject_wheels(const loco_wheels_t *w, uint64_t t_ns)
{
    for (uint32_t wheel = 0; wheel < LOCO_WHEEL_COUNT; wheel++) {
        const uint8_t side = obc_wheel_side(wheel), pos = obc_wheel_position(wheel);
        tm_axis_t drv = { 0.0f, w->rate_radps[wheel], 0.1f, 2U, 0U, 0U, false };
        tm_axis_t str = { w->steer_rad[wheel], 0.0f, 0.0f, 1U, 0U, 0U, false };
        ade_can_frame_t f;
        tm_pack_axis((ade_side_t)side, pos, &drv, &f);
        inject(&f, t_ns);
        tm_pack_axis((ade_side_t)side, (uint8_t)(3U + pos), &str, &f);
        inject(&f, t_ns);
    }
}

/* TM of all twelve axes at rest, steering 0, each axis in `state` with `faults`
 * (only on the axes of `side_mask`, bit 0 L, bit 1 R; the others healthy and moving). */
static void inject_axes(uint8_t state, uint8_t faults, unsigned side_mask, uint64_t t_ns)
{
    for (uint8_t side = 0; side < 2; side++) {
        for (uint8_t axis = 0; axis < 6; axis++) {
            const bool hit = (side_mask & (1u << side)) != 0u;
            tm_axis_t a = { 0.0f, 0.0f, 0.0f, hit ? state : 2U, 0U, hit ? faults : 0U, false };
            ade_can_frame_t f;
            tm_pack_axis((ade_side_t)side, axis, &a, &f);
            inject(&f, t_ns);
        }
    }
}

static bool event_seen(obc_emu_t *e, const char *source, const char *name)
{
    size_t n;
    const obc_event_t *ev = obc_emu_events(e, &n);
    for (size_t i = 0; i < n; i++) {
        if (strcmp(ev[i].source, source) == 0 && strcmp(ev[i].name, name) == 0) {
            return true;
        }
    }
    return false;
}

static double sig(const sil_frame_t *f, const char *name)
{
    const dbc_message_t *m = dbc_find_message_id(&flight_dbc, f->id);
    assert_non_null(m);
    const dbc_signal_t *s = dbc_find_signal(m, name);
    assert_non_null(s);
    return dbc_from_raw(s, dbc_get_raw(s, f->data));
}

static size_t count_id(uint32_t id, uint64_t from_ns, uint64_t to_ns)
{
    size_t n = 0;
    for (size_t i = 0; i < fake.n_sent; i++) {
        n += fake.sent[i].f.id == id && fake.sent[i].t_ns >= from_ns && fake.sent[i].t_ns < to_ns;
    }
    return n;
}

static const stamped_t *last_of(uint32_t id)
{
    for (size_t i = fake.n_sent; i-- > 0;) {
        if (fake.sent[i].f.id == id) {
            return &fake.sent[i];
        }
    }
    return NULL;
}

static const char SCRIPT_IDLE[] = "rover: ivbb\nduration_s: 10\ncommands: []\n";

/* ------------------------------------------------------------------ tests */

static void test_heartbeat_and_axis_commands_follow_their_periods(void **state)
{
    (void)state;
    obc_emu_t *e =
        make_emu("rover: ivbb\nduration_s: 10\nobc_period_ms: 40\nheartbeat_period_ms: 70\ncommands: []\n");
    assert_non_null(e);
    for (uint64_t t = 0; t < 1000 * MS; t += MS) {
        assert_int_equal(obc_emu_step(e, t), 0);
    }
    assert_int_equal(count_id(ADE_ID_OBC_HEARTBEAT, 0, 1000 * MS), 15); /* 0, 70, ..., 980 */
    for (uint32_t side = 0; side < 2; side++) {
        for (uint32_t axis = 0; axis < 6; axis++) {
            const uint32_t id = ADE_ID_AXIS_CMD_BASE + 0x10U * side + axis;
            assert_int_equal(count_id(id, 0, 1000 * MS), 25); /* 0, 40, ..., 960 */
        }
    }
    const stamped_t *hb = last_of(ADE_ID_OBC_HEARTBEAT);
    assert_int_equal(hb->t_ns, 980 * MS);
    assert_int_equal((int)sig(&hb->f, "ObcMode"), CMD_OBC_ACTIVE);
    assert_int_equal((uint64_t)sig(&hb->f, "UptimeMs"), 980);
    assert_int_equal(obc_emu_counters(e)->frames_sent, fake.n_sent);
    assert_int_equal(obc_emu_counters(e)->seq_steps, 25);
    obc_emu_destroy(e);
}

static void test_a_late_step_does_the_work_once_and_keeps_the_grid(void **state)
{
    (void)state;
    obc_emu_t *e = make_emu(SCRIPT_IDLE);
    assert_int_equal(obc_emu_seq_reason(e), LOCO_REASON_POWER_ON);
    assert_int_equal(obc_emu_seq_state(e), LOCO_SEQ_INIT);
    assert_int_equal(obc_emu_step(e, 0), 0);
    assert_int_equal(obc_emu_next_due_ns(e), 50 * MS);
    assert_int_equal(obc_emu_step(e, 237 * MS), 0); /* slots 50..200 missed */
    assert_int_equal(count_id(ADE_ID_OBC_HEARTBEAT, 0, UINT64_MAX), 2);
    assert_int_equal(obc_emu_counters(e)->seq_steps, 2);
    assert_int_equal(obc_emu_next_due_ns(e), 250 * MS);
    assert_int_equal(obc_emu_step(e, 236 * MS), -1); /* time going backwards is refused */
    assert_int_equal(obc_emu_counters(e)->seq_steps, 2);
    assert_false(obc_emu_finished(e, 9999 * MS));
    assert_true(obc_emu_finished(e, 10000 * MS));
    obc_emu_destroy(e);
}

/* Every frame the OBC sends passes the ADE's own receive path (E2E, ranges, modes). */
static void test_every_frame_passes_the_ade_receive_check(void **state)
{
    (void)state;
    obc_emu_t *e =
        make_emu("rover: ivbb\nduration_s: 10\ncommands:\n"
                 "  - {at: 0, enable: all}\n"
                 "  - {at: 0.2, param_write: {side: L, axis: 3, name: kp_a_per_radps, value: 1.5}}\n"
                 "  - {at: 0.3, param_read: {side: R, axis: 1, id: 8}}\n"
                 "  - {at: 0.4, message: NODE_CMD_L, signals: {Command: NOP}}\n"
                 "  - {at: 0.5, manoeuvre: ackermann, speed_mps: 0.03, heading_deg: -35}\n");
    for (uint64_t t = 0; t < 3000 * MS; t += 10 * MS) {
        assert_int_equal(obc_emu_step(e, t), 0);
    }
    cmd_rx_t rx[2];
    cmd_init(&rx[0], ADE_SIDE_L, 1U);
    cmd_init(&rx[1], ADE_SIDE_R, 1U);
    uint32_t accepted[2] = { 0, 0 };
    for (size_t i = 0; i < fake.n_sent; i++) {
        for (int side = 0; side < 2; side++) {
            if (!cmd_filter_match((ade_side_t)side, fake.sent[i].f.id)) {
                continue;
            }
            ade_can_frame_t a = { fake.sent[i].f.id, fake.sent[i].f.len, { 0 } };
            memcpy(a.data, fake.sent[i].f.data, 8);
            cmd_msg_t msg;
            assert_int_not_equal(cmd_receive(&rx[side], &a, &msg), CMD_KIND_NONE);
            accepted[side]++;
        }
    }
    for (int side = 0; side < 2; side++) {
        const cmd_counters_t *c = &rx[side].count;
        assert_int_equal(
            c->crc + c->counter_repeat + c->counter_jump + c->length + c->range + c->mode + c->unknown_id, 0);
        assert_int_equal(c->accepted, accepted[side]);
        assert_true(accepted[side] > 300U);
    }
    obc_emu_destroy(e);
}

static void test_axis_commands_carry_the_sequencer_targets_with_the_rover_limits(void **state)
{
    (void)state;
    obc_emu_t *e = make_emu("rover: ivbb\nduration_s: 30\ncommands:\n"
                            "  - {at: 0.1, manoeuvre: ackermann, speed_mps: 0.03, heading_deg: -35}\n");
    const rover_loco_t *loco = obc_emu_rover(e);
    loco_ik_result_t ik;
    const loco_manoeuvre_t m = { .kind = LOCO_MAN_ACKERMANN,
                                 .speed_mps = 0.03f,
                                 .heading_rad = (float)(-35.0 * M_PI / 180.0) };
    assert_int_equal(loco_ik_manoeuvre(&loco->rover, &m, NULL, &ik), LOCO_OK);
    /* the wheels follow the targets at once: the sequencer sees them reached */
    loco_wheels_t w = { { 0 }, { 0 } };
    uint64_t t = 0;
    for (; t < 6000 * MS; t += 10 * MS) {
        inject_wheels(&w, t);
        assert_int_equal(obc_emu_step(e, t), 0);
        w = *obc_emu_targets(e);
    }
    assert_int_equal(obc_emu_seq_state(e), LOCO_SEQ_MOVE);
    assert_int_equal(obc_emu_seq_reason(e), LOCO_REASON_STEER_REACHED);
    for (uint32_t wheel = 0; wheel < LOCO_WHEEL_COUNT; wheel++) {
        const uint32_t off = 0x10U * obc_wheel_side(wheel) + obc_wheel_position(wheel);
        const stamped_t *drv = last_of(ADE_ID_AXIS_CMD_BASE + off);
        const stamped_t *str = last_of(ADE_ID_AXIS_CMD_BASE + off + 3U);
        assert_int_equal((int)sig(&str->f, "Mode"), CMD_MODE_POSITION);
        assert_int_equal((int)sig(&drv->f, "Mode"), CMD_MODE_RATE);
        assert_float_equal(sig(&str->f, "Target"), ik.wheels.steer_rad[wheel], 1e-4);
        assert_float_equal(sig(&drv->f, "Target"), ik.wheels.rate_radps[wheel], 1e-4);
        assert_float_equal(sig(&str->f, "RateLimit"), loco->steer_rate_radps, 1e-4);
        assert_float_equal(sig(&str->f, "AccelLimit"), loco->steer_accel_radps2, 1e-4);
        assert_float_equal(sig(&drv->f, "RateLimit"), loco->wheel_rate_radps, 1e-4);
        assert_float_equal(sig(&drv->f, "AccelLimit"), loco->wheel_accel_radps2, 1e-4);
    }
    const loco_seq_output_t *o = obc_emu_seq_output(e);
    assert_int_equal(o->active_kind, LOCO_MAN_ACKERMANN);
    assert_int_equal(obc_emu_counters(e)->stale_telemetry, 0);
    obc_emu_destroy(e);
}

static void test_wheels_map_to_the_documented_ade_and_axis(void **state)
{
    (void)state;
    /* FL, ML, RL on ADE-L; FR, MR, RR on ADE-R; front, middle, rear = 0, 1, 2 */
    static const uint8_t side[6] = { 0, 1, 0, 1, 0, 1 }, pos[6] = { 0, 0, 1, 1, 2, 2 };
    for (uint32_t w = 0; w < 6; w++) {
        assert_int_equal(obc_wheel_side(w), side[w]);
        assert_int_equal(obc_wheel_position(w), pos[w]);
    }
    /* and the telemetry of the mapped axes is what the sequencer is given */
    obc_emu_t *e = make_emu(SCRIPT_IDLE);
    loco_wheels_t w;
    for (uint32_t i = 0; i < 6; i++) {
        w.steer_rad[i] = 0.01f * (float)(i + 1);
        w.rate_radps[i] = -0.1f * (float)(i + 1);
    }
    inject_wheels(&w, 0);
    assert_int_equal(obc_emu_step(e, 0), 0);
    const obc_telemetry_t *tm = obc_emu_telemetry(e);
    for (uint32_t i = 0; i < 6; i++) {
        assert_float_equal(tm->measured.steer_rad[i], w.steer_rad[i], 1e-4);
        assert_float_equal(tm->measured.rate_radps[i], w.rate_radps[i], 1e-4);
        assert_float_equal(tm->axis[side[i]][3 + pos[i]].position_rad, w.steer_rad[i], 1e-4);
        assert_int_equal(tm->axis[side[i]][pos[i]].state, 2);
        assert_float_equal(tm->axis[side[i]][pos[i]].current_a, 0.1, 1e-3);
    }
    obc_emu_destroy(e);
}

static void test_node_commands_go_to_the_selected_sides_only(void **state)
{
    (void)state;
    obc_emu_t *e = make_emu("rover: ivbb\nduration_s: 10\nlocomotion: false\ncommands:\n"
                            "  - {at: 0.01, enable: L}\n"
                            "  - {at: 0.02, fault_reset: {side: R, axis: 4}}\n"
                            "  - {at: 0.03, param_write: {axis: 2, id: 200, value: 0.75}}\n");
    for (uint64_t t = 0; t < 100 * MS; t += MS) {
        assert_int_equal(obc_emu_step(e, t), 0);
    }
    const uint32_t L = ADE_ID_NODE_CMD_BASE, R = ADE_ID_NODE_CMD_BASE + ADE_ID_SIDE_STRIDE;
    assert_int_equal(count_id(L, 10 * MS, 11 * MS), 1);
    assert_int_equal(count_id(R, 10 * MS, 11 * MS), 0);
    assert_int_equal(count_id(L, 20 * MS, 21 * MS), 0);
    const stamped_t *r = last_of(R);
    assert_int_equal(count_id(R, 20 * MS, 21 * MS), 1);
    assert_int_equal(count_id(L, 30 * MS, 31 * MS), 1);
    assert_int_equal(r->t_ns, 30 * MS);
    assert_int_equal((int)sig(&r->f, "Command"), CMD_NODE_PARAM_WRITE);
    assert_int_equal((int)sig(&r->f, "ParamId"), 200);
    assert_int_equal((int)sig(&r->f, "Axis"), 2);
    assert_float_equal(sig(&r->f, "Value"), 0.75, 1e-6);
    for (size_t i = 0; i < fake.n_sent; i++) { /* locomotion off: no axis commands */
        assert_int_not_equal(fake.sent[i].f.id & ADE_ID_BLOCK_MASK & ~ADE_ID_SIDE_STRIDE,
                             ADE_ID_AXIS_CMD_BASE);
    }
    assert_int_equal(obc_emu_counters(e)->script_entries, 3);
    obc_emu_destroy(e);
}

static void test_raw_messages_share_the_e2e_counter_or_go_out_as_written(void **state)
{
    (void)state;
    obc_emu_t *e = make_emu(
        "rover: ivbb\nduration_s: 10\ncommands:\n"
        "  - {at: 0, enable: L}\n"
        "  - {at: 0.01, message: NODE_CMD_L, signals: {Command: DISABLE, Axis: 15}}\n"
        "  - {at: 0.02, message: NODE_CMD_L, signals: {E2eCrc: 0x5A, E2eCounter: 9, Command: NOP}}\n");
    for (uint64_t t = 0; t < 30 * MS; t += MS) {
        assert_int_equal(obc_emu_step(e, t), 0);
    }
    e2e_rx_t rx;
    e2e_rx_init(&rx, 1U);
    size_t seen = 0;
    for (size_t i = 0; i < fake.n_sent; i++) {
        const sil_frame_t *f = &fake.sent[i].f;
        if (f->id != ADE_ID_NODE_CMD_BASE) {
            continue;
        }
        seen++;
        if (seen <= 2) { /* the script's enable, then the auto-E2E raw frame: in sequence */
            assert_int_equal(e2e_check(&rx, (uint16_t)f->id, f->data, f->len), E2E_OK);
            assert_int_equal(f->data[1] & 0x0F, seen - 1);
        } else {
            assert_int_equal(f->data[0], 0x5A);
            assert_int_equal(f->data[1], 0x09);
            assert_int_equal(e2e_check(&rx, (uint16_t)f->id, f->data, f->len), E2E_BAD_CRC);
        }
    }
    assert_int_equal(seen, 3);
    size_t n;
    const obc_event_t *ev = obc_emu_events(e, &n);
    size_t raw_events = 0;
    for (size_t i = 0; i < n; i++) {
        raw_events += strcmp(ev[i].name, "message") == 0;
    }
    assert_int_equal(raw_events, 2);
    obc_emu_destroy(e);
}

static void test_status_errors_and_parameter_responses_are_decoded(void **state)
{
    (void)state;
    obc_emu_t *e = make_emu(SCRIPT_IDLE);
    ade_can_frame_t f;
    const tm_status_t st = { TM_NODE_OPERATIONAL, true, 0x3F, 0x04, 7, 321, 9 };
    tm_pack_status(ADE_SIDE_R, &st, &f);
    inject(&f, 1 * MS);
    cmd_counters_t c = { 1, 2, 3, 4, 5, 6, 7, 8, 99 };
    tm_pack_errors(ADE_SIDE_L, &c, &f);
    inject(&f, 2 * MS);
    tm_pack_param_rsp(ADE_SIDE_L, 8, TM_PARAM_READ_ONLY, 3, 1.25f, &f);
    inject(&f, 3 * MS);
    assert_int_equal(obc_emu_step(e, 5 * MS), 0);
    const obc_telemetry_t *tm = obc_emu_telemetry(e);
    assert_true(tm->status[1].valid);
    assert_false(tm->status[0].valid);
    assert_int_equal(tm->status[1].node_state, TM_NODE_OPERATIONAL);
    assert_true(tm->status[1].heartbeat_ok);
    assert_int_equal(tm->status[1].axis_enabled, 0x3F);
    assert_int_equal(tm->status[1].axis_fault, 0x04);
    assert_int_equal(tm->status[1].overruns, 7);
    assert_int_equal(tm->status[1].worst_step_us, 321);
    assert_int_equal(tm->status[1].alive, 9);
    assert_int_equal(tm->status[1].t_rx_ns, 1 * MS);
    const obc_ade_errors_t *er = &tm->errors[0];
    assert_int_equal(er->crc, 1);
    assert_int_equal(er->counter_repeats, 2);
    assert_int_equal(er->counter_jumps, 3);
    assert_int_equal(er->length, 4);
    assert_int_equal(er->range, 5);
    assert_int_equal(er->mode, 6);
    assert_int_equal(er->unknown_ids, 7);
    assert_int_equal(er->timeouts, 8);
    const obc_param_rsp_t *p = &tm->param_rsp[0];
    assert_int_equal(p->count, 1);
    assert_int_equal(p->param_id, 8);
    assert_int_equal(p->status, TM_PARAM_READ_ONLY);
    assert_int_equal(p->axis, 3);
    assert_float_equal(p->value, 1.25, 1e-6);
    assert_int_equal(obc_emu_counters(e)->telemetry_received, 3);
    size_t n;
    const obc_event_t *ev = obc_emu_events(e, &n);
    bool rsp = false, node = false;
    for (size_t i = 0; i < n; i++) {
        rsp = rsp || (strcmp(ev[i].source, "ade_l") == 0 && strcmp(ev[i].name, "param_rsp") == 0 &&
                      strstr(ev[i].detail, "READ_ONLY") != NULL);
        node = node || (strcmp(ev[i].source, "ade_r") == 0 && strcmp(ev[i].name, "node_state") == 0 &&
                        strstr(ev[i].detail, "OPERATIONAL") != NULL);
    }
    assert_true(rsp);
    assert_true(node);
    obc_emu_destroy(e);
}

static void test_unknown_and_malformed_frames_are_counted_not_used(void **state)
{
    (void)state;
    obc_emu_t *e = make_emu(SCRIPT_IDLE);
    ade_can_frame_t f = { 0x7FF, 8, { 0 } };
    inject(&f, 0);               /* not in the DBC */
    f.id = ADE_ID_AXIS_CMD_BASE; /* an OBC message: not the OBC's to consume */
    inject(&f, 0);
    const tm_axis_t a = { 0.5f, 0.0f, 0.0f, 1U, 0U, 0U, false };
    tm_pack_axis(ADE_SIDE_L, 3, &a, &f);
    f.len = 5;
    inject(&f, 0);
    assert_int_equal(obc_emu_step(e, 0), 0);
    const obc_counters_t *c = obc_emu_counters(e);
    assert_int_equal(c->frames_received, 3);
    assert_int_equal(c->unknown_frames, 2);
    assert_int_equal(c->malformed_frames, 1);
    assert_int_equal(c->telemetry_received, 0);
    assert_false(obc_emu_telemetry(e)->axis[0][3].valid);
    obc_emu_destroy(e);
}

static void test_stale_telemetry_is_counted_logged_and_passed_as_nan(void **state)
{
    (void)state;
    obc_emu_t *e = make_emu("rover: ivbb\nduration_s: 10\ntelemetry_timeout_ms: 60\ncommands: []\n");
    const loco_wheels_t w = { { 0 }, { 0 } };
    uint64_t t = 0;
    for (; t < 500 * MS; t += 10 * MS) {
        inject_wheels(&w, t);
        assert_int_equal(obc_emu_step(e, t), 0);
    }
    assert_int_equal(obc_emu_counters(e)->stale_telemetry, 0);
    assert_int_equal(obc_emu_seq_state(e), LOCO_SEQ_STOP); /* INIT -> STOP: wheels at 0 */
    assert_int_equal(obc_emu_seq_reason(e), LOCO_REASON_ALIGNED);
    for (; t < 1000 * MS; t += 10 * MS) { /* the ADEs fall silent */
        assert_int_equal(obc_emu_step(e, t), 0);
    }
    /* last TM at 490 ms, timeout 60 ms: OBC steps at 600 ... 950 see it stale */
    assert_int_equal(obc_emu_counters(e)->stale_telemetry, 8);
    assert_true(isnan(obc_emu_telemetry(e)->measured.steer_rad[0]));
    inject_wheels(&w, t);
    assert_int_equal(obc_emu_step(e, t), 0);
    assert_false(isnan(obc_emu_telemetry(e)->measured.rate_radps[5]));
    size_t n;
    const obc_event_t *ev = obc_emu_events(e, &n);
    int stale = 0, fresh = 0;
    for (size_t i = 0; i < n; i++) {
        if (strcmp(ev[i].source, "tm") == 0) {
            stale += strcmp(ev[i].name, "stale") == 0;
            fresh += strcmp(ev[i].name, "fresh") == 0;
        }
    }
    assert_int_equal(stale, 1);
    assert_int_equal(fresh, 2); /* first full set, then back again */
    obc_emu_destroy(e);
}

static void test_refused_sends_are_counted_and_logged(void **state)
{
    (void)state;
    obc_emu_t *e = make_emu(SCRIPT_IDLE);
    fake.refuse = true;
    assert_int_equal(obc_emu_step(e, 0), 0);
    const obc_counters_t *c = obc_emu_counters(e);
    assert_int_equal(c->frames_sent, 0);
    assert_int_equal(c->send_failures, 13); /* heartbeat + twelve axis commands */
    size_t n;
    const obc_event_t *ev = obc_emu_events(e, &n);
    assert_string_equal(ev[n - 1].name, "send_failed");
    obc_emu_destroy(e);
}

static void test_a_manoeuvre_the_ik_rejects_is_logged_and_changes_nothing(void **state)
{
    (void)state;
    obc_emu_t *e =
        make_emu("rover: ivbb\nduration_s: 10\ncommands:\n"
                 "  - {at: 0.2, manoeuvre: generic-ackermann, icr_x_m: 0, icr_y_m: 0.1, speed_mps: 0.03}\n");
    const loco_wheels_t w = { { 0 }, { 0 } };
    for (uint64_t t = 0; t < 500 * MS; t += 10 * MS) {
        inject_wheels(&w, t);
        assert_int_equal(obc_emu_step(e, t), 0);
    }
    assert_int_equal(obc_emu_seq_state(e), LOCO_SEQ_STOP);
    assert_int_equal(obc_emu_seq_output(e)->request_status, LOCO_ERR_ICR_INSIDE);
    size_t n;
    const obc_event_t *ev = obc_emu_events(e, &n);
    bool logged = false;
    for (size_t i = 0; i < n; i++) {
        logged = logged || (strcmp(ev[i].name, "rejected") == 0 &&
                            strstr(ev[i].detail, loco_status_name(LOCO_ERR_ICR_INSIDE)) != NULL);
    }
    assert_true(logged);
    obc_emu_destroy(e);
}

static void test_events_csv_has_a_header_and_one_line_per_event(void **state)
{
    (void)state;
    obc_emu_t *e = make_emu("rover: ivbb\nduration_s: 10\ncommands:\n  - {at: 0, enable: all}\n"
                            "  - {at: 0.1, manoeuvre: crab, speed_mps: 0.03, angle_deg: -45}\n");
    for (uint64_t t = 0; t < 300 * MS; t += 10 * MS) {
        assert_int_equal(obc_emu_step(e, t), 0);
    }
    size_t n;
    const obc_event_t *ev = obc_emu_events(e, &n);
    assert_true(n >= 3);
    assert_string_equal(ev[0].name, "state");
    FILE *fp = tmpfile();
    assert_int_equal(obc_emu_write_events_csv(e, fp), 0);
    rewind(fp);
    char line[256];
    size_t lines = 0;
    assert_non_null(fgets(line, sizeof line, fp));
    assert_string_equal(line, "time_s,source,event,detail\n");
    while (fgets(line, sizeof line, fp) != NULL) {
        int commas = 0;
        for (char *c = line; *c; c++) {
            commas += *c == ',';
        }
        assert_int_equal(commas, 3);
        lines++;
    }
    assert_int_equal(lines, n);
    fclose(fp);
    obc_emu_destroy(e);
}

static void test_create_rejects_bad_configuration(void **state)
{
    (void)state;
    obc_emu_config_t cfg = { 50, 100, 100, true, 10.0, NULL, NULL, NULL };
    obc_emu_t *e = (obc_emu_t *)&cfg;
    assert_int_equal(obc_emu_create(&e, NULL, &cfg, &PORT, err, sizeof err), -1);
    assert_null(e);
    assert_non_null(strstr(err, "NULL"));
    cfg.obc_period_ms = 0;
    assert_int_equal(obc_emu_create(&e, &rover, &cfg, &PORT, err, sizeof err), -1);
    cfg.obc_period_ms = 50;
    cfg.duration_s = 0.0;
    assert_int_equal(obc_emu_create(&e, &rover, &cfg, &PORT, err, sizeof err), -1);
    cfg.duration_s = 1.0;
    rover_model_t broken = rover;
    broken.geometry.track_m = -1.0;
    assert_int_equal(obc_emu_create(&e, &broken, &cfg, &PORT, err, sizeof err), -1);
    assert_non_null(strstr(err, "geometry"));
    assert_int_equal(obc_emu_create(&e, &rover, &cfg, &PORT, err, sizeof err), 0); /* no commands */
    assert_int_equal(obc_emu_step(e, 0), 0);
    obc_emu_destroy(e);
    obc_emu_destroy(NULL);
}

static void test_a_faulty_or_reset_ade_makes_the_obc_stop_every_axis(void **state)
{
    (void)state;
    const char *script =
        "rover: ivbb\nduration_s: 10\ncommands:\n  - {at: 0.1, manoeuvre: straight, speed_mps: 0.03}\n";
    for (int variant = 0; variant < 2; variant++) {
        memset(&fake, 0, sizeof fake);
        obc_emu_t *e = make_emu(script);
        assert_non_null(e);
        uint64_t t = 0;
        for (; t < 1000 * MS; t += 10 * MS) {
            inject_axes(2U, 0U, 0u, t);
            assert_int_equal(obc_emu_step(e, t), 0);
        }
        assert_int_equal(obc_emu_seq_state(e), LOCO_SEQ_MOVE);
        /* variant 0: STR MR reports STALL (ADE-R); variant 1: ADE-L reads DISABLED (reset) */
        for (; t < 1100 * MS; t += 10 * MS) {
            if (variant == 0) {
                inject_axes(4U, 0x02U, 2u, t);
            } else {
                inject_axes(0U, 0U, 1u, t);
            }
            assert_int_equal(obc_emu_step(e, t), 0);
        }
        assert_int_equal(obc_emu_seq_state(e), LOCO_SEQ_FDIR);
        assert_int_equal(obc_emu_seq_output(e)->fdir_mask, variant == 0 ? 0x2Au : 0x15u);
        assert_true(event_seen(e, "obc", "fdir_stop"));
        assert_true(event_seen(e, "obc", "wheel_faults"));
        /* the last OBC period: a STOP to each of the twelve axes */
        int stops = 0;
        for (size_t i = 0; i < fake.n_sent; i++) {
            const sil_frame_t *f = &fake.sent[i].f;
            if (fake.sent[i].t_ns == 1050 * MS && f->id >= 0x100 && f->id <= 0x115 && (f->id & 0xFu) < 6u) {
                assert_int_equal((int)sig(f, "Mode"), 0);
                stops++;
            }
        }
        assert_int_equal(stops, 12);
        obc_emu_destroy(e);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup(test_heartbeat_and_axis_commands_follow_their_periods, setup),
        cmocka_unit_test_setup(test_a_late_step_does_the_work_once_and_keeps_the_grid, setup),
        cmocka_unit_test_setup(test_every_frame_passes_the_ade_receive_check, setup),
        cmocka_unit_test_setup(test_axis_commands_carry_the_sequencer_targets_with_the_rover_limits, setup),
        cmocka_unit_test_setup(test_wheels_map_to_the_documented_ade_and_axis, setup),
        cmocka_unit_test_setup(test_node_commands_go_to_the_selected_sides_only, setup),
        cmocka_unit_test_setup(test_raw_messages_share_the_e2e_counter_or_go_out_as_written, setup),
        cmocka_unit_test_setup(test_status_errors_and_parameter_responses_are_decoded, setup),
        cmocka_unit_test_setup(test_unknown_and_malformed_frames_are_counted_not_used, setup),
        cmocka_unit_test_setup(test_stale_telemetry_is_counted_logged_and_passed_as_nan, setup),
        cmocka_unit_test_setup(test_a_faulty_or_reset_ade_makes_the_obc_stop_every_axis, setup),
        cmocka_unit_test_setup(test_refused_sends_are_counted_and_logged, setup),
        cmocka_unit_test_setup(test_a_manoeuvre_the_ik_rejects_is_logged_and_changes_nothing, setup),
        cmocka_unit_test_setup(test_events_csv_has_a_header_and_one_line_per_event, setup),
        cmocka_unit_test_setup(test_create_rejects_bad_configuration, setup),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
