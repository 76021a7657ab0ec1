/* Unit tests of firmware/core/ade: the node as the OBC sees it over the flight bus,
 * with its six axes closed around the test-side motor model. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <math.h>
#include <stdlib.h>
#include <cmocka.h>

#include "ade.h"
#include "axis_params.h"
#include "flight.h"
#include "motor_model.h"

typedef struct {
    ade_t ade;
    motor_model_t m[ADE_AXES];
    e2e_tx_t tx[0x800];
    ade_can_frame_t rxq[64];
    uint32_t nrx;
    ade_outputs_t out;
    uint32_t tick;
    int16_t extra_current_ma[ADE_AXES]; /* added to the measured current (fault tests) */
    int16_t temp_0p1c[3];               /* wheel temperatures, 0.1 degC */
} rig_t;

static rig_t *rig_new(ade_side_t side)
{
    rig_t *r = calloc(1, sizeof(*r));
    ade_init(&r->ade, side);
    for (uint32_t i = 0; i < ADE_AXES; i++) {
        motor_model_params_t p;
        if (i < 3) {
            motor_model_params_drv(&p);
            p.j_load_kgm2 = 0.05;
        } else {
            motor_model_params_str(&p);
            p.j_load_kgm2 = 0.2;
        }
        motor_model_init(&r->m[i], &p, 0.0);
        e2e_tx_init(&r->tx[i]);
    }
    for (uint32_t w = 0; w < 3; w++) {
        r->temp_0p1c[w] = 200;
    }
    for (uint32_t i = 0; i < 0x800; i++) {
        e2e_tx_init(&r->tx[i]);
    }
    return r;
}

static void rig_push(rig_t *r, const ade_can_frame_t *f)
{
    r->rxq[r->nrx++] = *f;
}

static void rig_step(rig_t *r)
{
    ade_inputs_t in;
    memset(&in, 0, sizeof in);
    for (uint32_t w = 0; w < 3; w++) {
        in.sensors.drv_encoder_counts[w] = motor_model_encoder(&r->m[w]);
        in.sensors.str_pot_counts[w] = motor_model_pot(&r->m[3 + w]);
        in.sensors.str_motor_rate_counts[w] = motor_model_rate_counts(&r->m[3 + w]);
        in.sensors.temp_0p1c[w] = r->temp_0p1c[w];
        in.sensors.drv_voltage_mv[w] = motor_model_voltage_mv(&r->m[w]);
    }
    for (uint32_t i = 0; i < ADE_AXES; i++) {
        in.sensors.current_ma[i] = (int16_t)(motor_model_current_ma(&r->m[i]) + r->extra_current_ma[i]);
    }
    in.rx = r->rxq;
    in.rx_count = r->nrx;
    ade_step(&r->ade, r->tick, &in, &r->out);
    r->nrx = 0;
    for (uint32_t i = 0; i < ADE_AXES; i++) {
        motor_model_step_bus(&r->m[i], 0.001, 10, r->out.motor[i].current_ma, r->out.motor[i].dir_positive,
                             r->out.motor[i].enable);
    }
    r->tick++;
}

static uint32_t side_off(const rig_t *r)
{
    return r->ade.side == ADE_SIDE_R ? 0x10u : 0u;
}

static ade_can_frame_t axis_frame(rig_t *r, uint32_t axis, uint8_t mode, double target, double rate,
                                  double accel)
{
    struct flight_cmd_str_fl_t m;
    flight_cmd_str_fl_init(&m);
    m.mode = mode;
    m.target = (int16_t)lround(target / 0.0001);
    m.rate_limit = (uint16_t)lround(rate / 0.0001);
    m.accel_limit = (uint16_t)lround(accel / 0.0001);
    const uint32_t id = 0x100u + side_off(r) + axis;
    ade_can_frame_t f = { id, 8, { 0 } };
    flight_cmd_str_fl_pack(f.data, &m, 8);
    e2e_protect(&r->tx[id], (uint16_t)id, f.data);
    return f;
}

static void send_axis(rig_t *r, uint32_t axis, uint8_t mode, double target)
{
    ade_can_frame_t f = axis_frame(r, axis, mode, target, 0, 0);
    rig_push(r, &f);
}

static void send_node(rig_t *r, uint8_t command, uint8_t axis, uint8_t pid, float value)
{
    struct flight_node_cmd_l_t m;
    flight_node_cmd_l_init(&m);
    m.command = command;
    m.axis = axis;
    m.param_id = pid;
    m.value = value;
    const uint32_t id = 0x0C0u + side_off(r);
    ade_can_frame_t f = { id, 8, { 0 } };
    flight_node_cmd_l_pack(f.data, &m, 8);
    e2e_protect(&r->tx[id], (uint16_t)id, f.data);
    rig_push(r, &f);
}

static void send_heartbeat_at(rig_t *r, uint8_t mode, uint32_t uptime_ms)
{
    struct flight_obc_heartbeat_t m;
    flight_obc_heartbeat_init(&m);
    m.obc_mode = mode;
    m.uptime_ms = uptime_ms;
    ade_can_frame_t f = { 0x80, 8, { 0 } };
    flight_obc_heartbeat_pack(f.data, &m, 8);
    e2e_protect(&r->tx[0x80], 0x80, f.data);
    rig_push(r, &f);
}

static void send_heartbeat(rig_t *r, uint8_t mode)
{
    send_heartbeat_at(r, mode, r->tick);
}

/* Runs n ms as an OBC would: heartbeat every 100 ms, and (if cyclic) the axis command every 50 ms. */
typedef struct {
    int axis; /* -1: none */
    uint8_t mode;
    double target;
    bool heartbeats;
} obc_t;

static void run(rig_t *r, const obc_t *o, uint32_t ms)
{
    for (uint32_t k = 0; k < ms; k++) {
        if (o->heartbeats && (r->tick % 100u) == 0u) {
            send_heartbeat(r, CMD_OBC_ACTIVE);
        }
        if (o->axis >= 0 && (r->tick % 50u) == 0u) {
            send_axis(r, (uint32_t)o->axis, o->mode, o->target);
        }
        rig_step(r);
    }
}

static const ade_can_frame_t *find_tx(const rig_t *r, uint32_t id)
{
    for (uint32_t k = 0; k < r->out.tx_count; k++) {
        if (r->out.tx[k].id == id) {
            return &r->out.tx[k];
        }
    }
    return NULL;
}

/* Steps until the ADE_ERRORS frame goes out (at most 100 ms) and decodes it. */
static struct flight_ade_errors_l_t errors_frame(rig_t *r, const obc_t *o)
{
    struct flight_ade_errors_l_t e;
    memset(&e, 0, sizeof e);
    for (int k = 0; k < 100; k++) {
        run(r, o, 1);
        const ade_can_frame_t *f = find_tx(r, 0x301u + side_off(r));
        if (f) {
            flight_ade_errors_l_unpack(&e, f->data, f->len);
            return e;
        }
    }
    fail_msg("no ADE_ERRORS frame within 100 ms");
    return e;
}

static axis_tm_t tm_of(const rig_t *r, uint32_t axis)
{
    axis_tm_t t;
    assert_true(ade_axis_tm(&r->ade, axis, &t));
    return t;
}

static rig_t *enabled_rig(ade_side_t side)
{
    rig_t *r = rig_new(side);
    send_heartbeat(r, CMD_OBC_ACTIVE);
    send_node(r, CMD_NODE_ENABLE, ADE_AXIS_ALL, 0, 0.0f);
    obc_t idle = { -1, 0, 0, true };
    run(r, &idle, 10);
    for (uint32_t i = 0; i < ADE_AXES; i++) {
        assert_int_equal(tm_of(r, i).state, AXIS_STATE_IDLE);
    }
    return r;
}

static void test_boots_in_standby_with_every_axis_disabled(void **state)
{
    (void)state;
    rig_t *r = rig_new(ADE_SIDE_L);
    assert_int_equal(ade_node_state(&r->ade), TM_NODE_BOOT);
    obc_t none = { -1, 0, 0, false };
    run(r, &none, 20);
    assert_int_equal(ade_node_state(&r->ade), TM_NODE_STANDBY);
    for (uint32_t i = 0; i < ADE_AXES; i++) {
        assert_int_equal(tm_of(r, i).state, AXIS_STATE_DISABLED);
        assert_false(r->out.motor[i].enable);
    }
    /* a command to a disabled axis moves nothing */
    send_axis(r, 0, CMD_MODE_RATE, 0.24);
    run(r, &none, 200);
    assert_int_equal(tm_of(r, 0).state, AXIS_STATE_DISABLED);
    assert_true(fabs(motor_model_joint_radps(&r->m[0])) < 1e-9);
    free(r);
}

static void test_enable_and_rate_command_drive_the_wheel(void **state)
{
    (void)state;
    rig_t *r = enabled_rig(ADE_SIDE_L);
    assert_int_equal(ade_node_state(&r->ade), TM_NODE_OPERATIONAL);
    obc_t drive = { 1, CMD_MODE_RATE, 0.24, true };
    run(r, &drive, 3000);
    assert_float_equal(motor_model_joint_radps(&r->m[1]), 0.24, 0.24 * 0.02);
    assert_int_equal(tm_of(r, 1).state, AXIS_STATE_MOVING);
    free(r);
}

static void test_steering_command_reaches_its_target_on_the_right_ade(void **state)
{
    (void)state;
    rig_t *r = enabled_rig(ADE_SIDE_R);
    obc_t steer = { 4, CMD_MODE_POSITION, -0.4, true };
    run(r, &steer, 4000);
    assert_float_equal(motor_model_joint_rad(&r->m[4]), -0.4, 0.4 * 0.01);
    free(r);
}

/* Sends one bad frame kind with heartbeats running; the axis must not move and the counter must say why. */
static void check_bad_frame_is_counted_and_moves_nothing(ade_can_frame_t (*make)(rig_t *),
                                                         size_t counter_offset)
{
    rig_t *r = enabled_rig(ADE_SIDE_L);
    obc_t idle = { -1, 0, 0, true };
    ade_can_frame_t f = make(r);
    rig_push(r, &f);
    double start[ADE_AXES];
    for (uint32_t i = 0; i < ADE_AXES; i++) {
        start[i] = motor_model_joint_rad(&r->m[i]);
    }
    for (int k = 0; k < 300; k++) {
        run(r, &idle, 1);
        /* An idle STR axis servoes its position (a few mA against pot noise);
         * what must not happen is motion. */
        for (uint32_t i = 0; i < ADE_AXES; i++) {
            assert_true(fabs(motor_model_joint_radps(&r->m[i])) < 1e-3);
            assert_true(fabs(motor_model_joint_rad(&r->m[i]) - start[i]) < 2e-3);
        }
    }
    for (uint32_t i = 0; i < ADE_AXES; i++) {
        assert_int_equal(tm_of(r, i).state, AXIS_STATE_IDLE);
    }
    struct flight_ade_errors_l_t e = errors_frame(r, &idle);
    const uint8_t *fields = (const uint8_t *)&e;
    assert_int_equal(fields[counter_offset], 1);
    uint32_t total = 0;
    for (size_t k = 0; k < sizeof e; k++) {
        total += fields[k];
    }
    assert_int_equal(total, 1);
    free(r);
}

static ade_can_frame_t bad_crc(rig_t *r)
{
    ade_can_frame_t f = axis_frame(r, 0, CMD_MODE_RATE, 0.24, 0, 0);
    f.data[0] ^= 0x5A;
    return f;
}

static ade_can_frame_t repeated(rig_t *r)
{
    ade_can_frame_t f = axis_frame(r, 0, CMD_MODE_RATE, 0.0, 0, 0);
    rig_push(r, &f); /* first copy valid: rate 0 at rest, nothing moves */
    rig_step(r);
    ade_can_frame_t g = f;
    struct flight_cmd_drv_fl_t m;
    flight_cmd_drv_fl_unpack(&m, g.data, 8);
    m.target = 2400; /* same counter, new content, valid CRC: a replay with another payload */
    flight_cmd_drv_fl_pack(g.data, &m, 8);
    g.data[1] = f.data[1];
    g.data[0] = e2e_frame_crc((uint16_t)g.id, g.data);
    return g;
}

static ade_can_frame_t jump(rig_t *r)
{
    ade_can_frame_t f = axis_frame(r, 0, CMD_MODE_RATE, 0.0, 0, 0);
    rig_push(r, &f);
    rig_step(r);
    for (int k = 0; k < 6; k++) {
        (void)axis_frame(r, 0, CMD_MODE_RATE, 0.24, 0, 0);
    }
    return axis_frame(r, 0, CMD_MODE_RATE, 0.24, 0, 0);
}

static ade_can_frame_t short_frame(rig_t *r)
{
    ade_can_frame_t f = axis_frame(r, 0, CMD_MODE_RATE, 0.24, 0, 0);
    f.len = 5;
    return f;
}

static ade_can_frame_t out_of_range(rig_t *r)
{
    return axis_frame(r, 3, CMD_MODE_POSITION, 3.0, 0, 0); /* beyond the steering range */
}

static ade_can_frame_t unknown_mode(rig_t *r)
{
    return axis_frame(r, 0, 9, 0.24, 0, 0);
}

static ade_can_frame_t unknown_id(rig_t *r)
{
    ade_can_frame_t f = axis_frame(r, 0, CMD_MODE_RATE, 0.24, 0, 0);
    f.id = 0x10B;
    return f;
}

#define OFF(field) offsetof(struct flight_ade_errors_l_t, field)

static void test_bad_crc_is_rejected_counted_and_moves_nothing(void **s)
{
    (void)s;
    check_bad_frame_is_counted_and_moves_nothing(bad_crc, OFF(crc_errors));
}
static void test_repeated_counter_is_rejected_counted_and_moves_nothing(void **s)
{
    (void)s;
    check_bad_frame_is_counted_and_moves_nothing(repeated, OFF(counter_repeats));
}
static void test_counter_jump_is_rejected_counted_and_moves_nothing(void **s)
{
    (void)s;
    check_bad_frame_is_counted_and_moves_nothing(jump, OFF(counter_jumps));
}
static void test_wrong_length_is_rejected_counted_and_moves_nothing(void **s)
{
    (void)s;
    check_bad_frame_is_counted_and_moves_nothing(short_frame, OFF(length_errors));
}
static void test_out_of_range_target_is_rejected_counted_and_moves_nothing(void **s)
{
    (void)s;
    check_bad_frame_is_counted_and_moves_nothing(out_of_range, OFF(range_errors));
}
static void test_unknown_mode_is_rejected_counted_and_moves_nothing(void **s)
{
    (void)s;
    check_bad_frame_is_counted_and_moves_nothing(unknown_mode, OFF(mode_errors));
}
static void test_unknown_id_is_rejected_counted_and_moves_nothing(void **s)
{
    (void)s;
    check_bad_frame_is_counted_and_moves_nothing(unknown_id, OFF(unknown_ids));
}

/* Drives DRV front at 0.24 rad/s, then applies `cut` and checks a controlled stop at stop_decel. */
static void check_controlled_stop(bool cut_commands, bool cut_heartbeats, uint8_t hb_mode)
{
    rig_t *r = enabled_rig(ADE_SIDE_L);
    obc_t drive = { 0, CMD_MODE_RATE, 0.24, true };
    run(r, &drive, 3000);
    assert_float_equal(motor_model_joint_radps(&r->m[0]), 0.24, 0.01);
    const float decel = r->ade.axis[0].p.stop_decel_radps2;
    const float cmd_to = r->ade.node.cmd_timeout_s, hb_to = r->ade.node.hb_timeout_s;
    obc_t after = { cut_commands ? -1 : 0, CMD_MODE_RATE, 0.24,
                    !cut_heartbeats && hb_mode == CMD_OBC_ACTIVE };
    if (hb_mode != CMD_OBC_ACTIVE) {
        send_heartbeat(r, hb_mode);
    }
    /* find when the reference starts to ramp down and check the ramp's slope */
    int t_stop = -1;
    float ref_prev = tm_of(r, 0).ref_rate_radps;
    float worst_slope = 0.0f;
    for (int k = 0; k < 3000; k++) {
        run(r, &after, 1);
        const axis_tm_t t = tm_of(r, 0);
        const float slope = (ref_prev - t.ref_rate_radps) / 0.001f;
        if (slope > worst_slope) {
            worst_slope = slope;
        }
        if (t_stop < 0 && t.state == AXIS_STATE_STOPPING) {
            t_stop = k;
        }
        ref_prev = t.ref_rate_radps;
    }
    const float expect_to = (hb_mode != CMD_OBC_ACTIVE) ? 0.0f : (cut_commands ? cmd_to : hb_to);
    assert_true(t_stop >= 0);
    /* the stop starts within the timeout plus one heartbeat/command period */
    assert_true((float)t_stop <= 1000.0f * expect_to + 101.0f);
    assert_true(worst_slope <= decel * 1.001f);
    /* at rest within the timeout plus the deceleration time plus 0.5 s of settling */
    assert_true(fabs(motor_model_joint_radps(&r->m[0])) < 0.005);
    assert_true((0.24f / decel) + expect_to + 0.5f < 3.0f);
    ade_can_frame_t f;
    axis_tm_t t = tm_of(r, 0);
    const tm_axis_t tm = { t.pos_rad, t.rate_radps,          t.current_a, (uint8_t)t.state, 0,
                           0,         r->ade.timeout_stop[0] };
    tm_pack_axis(ADE_SIDE_L, 0, &tm, &f);
    struct flight_tm_drv_fl_t tmf;
    flight_tm_drv_fl_unpack(&tmf, f.data, f.len);
    assert_int_equal(tmf.timeout_stop, 1);
    assert_true(r->ade.timeout_stop[0]);
    assert_int_equal(ade_counters(&r->ade)->timeout, 1);
    assert_int_equal(ade_node_state(&r->ade), TM_NODE_SAFE_STOP);
    /* fresh valid commands (and heartbeats) make it move again */
    obc_t resume = { 0, CMD_MODE_RATE, 0.24, true };
    run(r, &resume, 3000);
    assert_float_equal(motor_model_joint_radps(&r->m[0]), 0.24, 0.01);
    assert_false(r->ade.timeout_stop[0]);
    free(r);
}

static void test_command_timeout_gives_a_controlled_stop_at_the_configured_deceleration(void **s)
{
    (void)s;
    check_controlled_stop(true, false, CMD_OBC_ACTIVE);
}

static void test_heartbeat_timeout_gives_a_controlled_stop_at_the_configured_deceleration(void **s)
{
    (void)s;
    check_controlled_stop(false, true, CMD_OBC_ACTIVE);
}

static void test_obc_safe_mode_in_the_heartbeat_stops_the_axes(void **s)
{
    (void)s;
    check_controlled_stop(false, false, CMD_OBC_SAFE);
}

static const ade_can_frame_t *run_until_rsp(rig_t *r)
{
    obc_t idle = { -1, 0, 0, true };
    run(r, &idle, 1);
    const ade_can_frame_t *f = find_tx(r, 0x302u + side_off(r));
    assert_non_null(f);
    return f;
}

static void test_parameter_writes_are_validated_and_answered(void **s)
{
    (void)s;
    rig_t *r = enabled_rig(ADE_SIDE_L);
    struct flight_param_rsp_l_t m;
    const float kp = r->ade.axis[3].p.kp_a_per_radps;
    send_node(r, CMD_NODE_PARAM_WRITE, 3, (uint8_t)AXIS_PARAM_KP, kp * 2.0f);
    flight_param_rsp_l_unpack(&m, run_until_rsp(r)->data, 8);
    assert_int_equal(m.status, TM_PARAM_OK);
    assert_float_equal(m.value, kp * 2.0f, 0.0);
    assert_float_equal(r->ade.axis[3].p.kp_a_per_radps, kp * 2.0f, 0.0);

    send_node(r, CMD_NODE_PARAM_WRITE, 3, (uint8_t)AXIS_PARAM_OUT_LIMIT, 50.0f);
    flight_param_rsp_l_unpack(&m, run_until_rsp(r)->data, 8);
    assert_int_equal(m.status, TM_PARAM_OUT_OF_RANGE);
    assert_true(r->ade.axis[3].p.out_limit_a <= AXIS_MOTOR_CURRENT_MAX_A);

    send_node(r, CMD_NODE_PARAM_READ, 3, 99, 0.0f);
    flight_param_rsp_l_unpack(&m, run_until_rsp(r)->data, 8);
    assert_int_equal(m.status, TM_PARAM_UNKNOWN_ID);

    send_node(r, CMD_NODE_PARAM_READ, ADE_AXIS_ALL, (uint8_t)AXIS_PARAM_KP, 0.0f);
    flight_param_rsp_l_unpack(&m, run_until_rsp(r)->data, 8);
    assert_int_equal(m.status, TM_PARAM_BAD_AXIS);

    send_node(r, CMD_NODE_PARAM_WRITE, 0, PARAM_ID_CMD_TIMEOUT, 0.5f);
    flight_param_rsp_l_unpack(&m, run_until_rsp(r)->data, 8);
    assert_int_equal(m.status, TM_PARAM_OK);
    assert_float_equal(r->ade.node.cmd_timeout_s, 0.5, 0.0);

    send_node(r, CMD_NODE_PARAM_WRITE, 0, PARAM_ID_E2E_MAX_DELTA, 4.0f);
    flight_param_rsp_l_unpack(&m, run_until_rsp(r)->data, 8);
    assert_int_equal(m.status, TM_PARAM_OK);
    assert_int_equal(r->ade.rx.rx_axis[2].max_delta, 4);

    send_node(r, CMD_NODE_PARAM_WRITE, 0, PARAM_ID_STEP_HZ, 10.0f);
    flight_param_rsp_l_unpack(&m, run_until_rsp(r)->data, 8);
    assert_int_equal(m.status, TM_PARAM_READ_ONLY);

    /* not while the axis moves */
    obc_t drive = { 0, CMD_MODE_RATE, 0.24, true };
    run(r, &drive, 500);
    send_node(r, CMD_NODE_PARAM_WRITE, 0, (uint8_t)AXIS_PARAM_KP, 0.5f);
    obc_t keep = drive;
    run(r, &keep, 0);
    rig_step(r);
    const ade_can_frame_t *f = find_tx(r, 0x302u);
    assert_non_null(f);
    flight_param_rsp_l_unpack(&m, f->data, 8);
    assert_int_equal(m.status, TM_PARAM_NOT_ALLOWED);
    /* a value out of range is refused as such, moving or not (one validation) */
    send_node(r, CMD_NODE_PARAM_WRITE, 0, (uint8_t)AXIS_PARAM_OUT_LIMIT, 50.0f);
    run(r, &keep, 0);
    rig_step(r);
    f = find_tx(r, 0x302u);
    assert_non_null(f);
    flight_param_rsp_l_unpack(&m, f->data, 8);
    assert_int_equal(m.status, TM_PARAM_OUT_OF_RANGE);
    free(r);
}

static void test_fault_latch_holds_until_fault_reset(void **s)
{
    (void)s;
    rig_t *r = enabled_rig(ADE_SIDE_L);
    obc_t idle = { -1, 0, 0, true };
    r->extra_current_ma[2] = 20000; /* the current sensor says 20 A */
    run(r, &idle, 500);
    assert_int_equal(tm_of(r, 2).state, AXIS_STATE_FAULT);
    assert_true(tm_of(r, 2).faults & AXIS_FAULT_OVERCURRENT);
    assert_int_equal(ade_node_state(&r->ade), TM_NODE_FAULT);
    r->extra_current_ma[2] = 0;
    run(r, &idle, 500);
    assert_int_equal(tm_of(r, 2).state, AXIS_STATE_FAULT);
    /* a command is refused while the fault is latched */
    send_axis(r, 2, CMD_MODE_RATE, 0.24);
    run(r, &idle, 200);
    assert_false(r->out.motor[2].enable);
    send_node(r, CMD_NODE_FAULT_RESET, 2, 0, 0.0f);
    run(r, &idle, 5);
    assert_int_equal(tm_of(r, 2).state, AXIS_STATE_IDLE);
    assert_int_equal(tm_of(r, 2).faults, 0);
    free(r);
}

static void test_disable_switches_the_bridge_off(void **s)
{
    (void)s;
    rig_t *r = enabled_rig(ADE_SIDE_L);
    obc_t drive = { 0, CMD_MODE_RATE, 0.24, true };
    run(r, &drive, 1000);
    send_node(r, CMD_NODE_DISABLE, 0, 0, 0.0f);
    run(r, &drive, 1);
    assert_int_equal(tm_of(r, 0).state, AXIS_STATE_DISABLED);
    assert_false(r->out.motor[0].enable);
    free(r);
}

static void test_telemetry_schedule_sends_each_axis_once_per_20ms_in_its_own_slot(void **s)
{
    (void)s;
    for (int side = 0; side < 2; side++) {
        rig_t *r = rig_new((ade_side_t)side);
        obc_t none = { -1, 0, 0, false };
        int tm_count[ADE_AXES] = { 0 };
        int status = 0, errors = 0, per_step_max = 0;
        for (int k = 0; k < 1000; k++) {
            run(r, &none, 1);
            if ((int)r->out.tx_count > per_step_max) {
                per_step_max = (int)r->out.tx_count;
            }
            for (uint32_t j = 0; j < r->out.tx_count; j++) {
                const uint32_t id = r->out.tx[j].id;
                const uint32_t base = 0x200u + 0x10u * (uint32_t)side;
                if (id >= base && id < base + 6) {
                    tm_count[id - base]++;
                    assert_int_equal((uint32_t)(r->tick - 1u) % 20u, (id - base) + (side ? 10u : 0u));
                } else if (id == 0x300u + 0x10u * (uint32_t)side) {
                    status++;
                } else if (id == 0x301u + 0x10u * (uint32_t)side) {
                    errors++;
                } else {
                    fail_msg("unexpected frame 0x%x", id);
                }
            }
        }
        for (uint32_t i = 0; i < ADE_AXES; i++) {
            assert_int_equal(tm_count[i], 50);
        }
        assert_int_equal(status, 10);
        assert_int_equal(errors, 10);
        assert_true(per_step_max <= 1);
        free(r);
    }
}

static void test_frames_beyond_the_queue_are_dropped_and_counted(void **s)
{
    (void)s;
    rig_t *r = rig_new(ADE_SIDE_L);
    for (int k = 0; k < 40; k++) {
        ade_can_frame_t f = { 0x10C, 8, { 0 } };
        rig_push(r, &f);
    }
    rig_step(r);
    assert_int_equal(r->ade.rx_overflow, 8);
    /* the first step checks only its budget's worth; the rest wait in the queue */
    assert_int_equal(ade_counters(&r->ade)->unknown_id, ADE_RX_PER_STEP);
    /* a full queue takes further frames only as it drains */
    ade_can_frame_t g = { 0x10C, 8, { 0 } };
    for (uint32_t k = 0; k < ADE_RX_PER_STEP + 1u; k++) {
        rig_push(r, &g);
    }
    rig_step(r);
    assert_int_equal(r->ade.rx_overflow, 9);
    obc_t none = { -1, 0, 0, false };
    run(r, &none, ADE_RX_LATENCY_MAX_TICKS);
    assert_int_equal(ade_counters(&r->ade)->unknown_id, ADE_RX_MAX + ADE_RX_PER_STEP);
    axis_tm_t t;
    assert_false(ade_axis_tm(&r->ade, 6, &t));
    free(r);
}

/* A bus outage (bus-off, babbling node) delivers the OBC's queued frames late
 * but in E2E order: the old heartbeat must not re-enable the old command. */
static void test_an_old_heartbeat_after_a_timeout_is_refused_and_its_commands_with_it(void **s)
{
    (void)s;
    rig_t *r = enabled_rig(ADE_SIDE_L);
    obc_t drive = { 0, CMD_MODE_RATE, 0.24, true };
    run(r, &drive, 1000);
    assert_int_equal(tm_of(r, 0).state, AXIS_STATE_MOVING);
    const uint32_t t_last = r->tick - (r->tick % 100u); /* the last heartbeat taken */
    obc_t silent = { -1, 0, 0, false };
    run(r, &silent, 2000); /* outage: timeout stop */
    assert_false(r->ade.hb_ok);
    assert_int_not_equal(tm_of(r, 0).state, AXIS_STATE_MOVING);
    /* the queue flushes: a heartbeat 100 ms after the last one, 2 s late, and the old command */
    send_heartbeat_at(r, CMD_OBC_ACTIVE, t_last + 100u);
    send_axis(r, 0, CMD_MODE_RATE, 0.24);
    rig_step(r);
    assert_false(r->ade.hb_ok);
    assert_int_equal(r->ade.stale_heartbeats, 1u);
    run(r, &silent, 5);
    assert_int_not_equal(tm_of(r, 0).state, AXIS_STATE_MOVING);
    /* a live heartbeat (uptime advanced like the ADE's clock) is taken again */
    send_heartbeat(r, CMD_OBC_ACTIVE);
    rig_step(r);
    assert_true(r->ade.hb_ok);
    run(r, &drive, 200);
    assert_int_equal(tm_of(r, 0).state, AXIS_STATE_MOVING);
    assert_int_equal(r->ade.stale_heartbeats, 1u);
    free(r);
}

/* The bound of ade.h on the receive work of one step, for a burst of 32
 * valid frames: never more than ADE_RX_PER_STEP checked per step, every one
 * applied within ADE_RX_LATENCY_CHEAP_TICKS, in arrival order. */
static void test_a_burst_of_32_frames_is_processed_within_the_bound(void **s)
{
    (void)s;
    rig_t *r = enabled_rig(ADE_SIDE_L);
    /* an idle OBC period: start the burst well clear of the cyclic heartbeat */
    obc_t none = { -1, 0, 0, false };
    run(r, &none, 5);
    const uint32_t accepted0 = ade_counters(&r->ade)->accepted;
    for (uint32_t k = 0; k < ADE_RX_MAX; k++) {
        send_heartbeat(r, CMD_OBC_ACTIVE); /* consecutive alive counters: each one valid */
    }
    uint32_t prev = accepted0;
    uint32_t steps = 0;
    while (ade_counters(&r->ade)->accepted - accepted0 < ADE_RX_MAX) {
        run(r, &none, 1);
        steps++;
        const uint32_t now = ade_counters(&r->ade)->accepted;
        assert_true(now - prev <= ADE_RX_PER_STEP);
        prev = now;
        assert_true(steps <= ADE_RX_LATENCY_CHEAP_TICKS + 1u);
    }
    assert_int_equal(steps, (ADE_RX_MAX + ADE_RX_PER_STEP - 1u) / ADE_RX_PER_STEP);
    assert_int_equal(ade_counters(&r->ade)->counter_jump, 0);
    assert_int_equal(ade_counters(&r->ade)->counter_repeat, 0);
    assert_int_equal(r->ade.rx_overflow, 0);
    free(r);
}

/* A new command (re-targeting an axis) ends the step's receive work: six
 * new commands in one burst reach the six axes in six consecutive steps. */
static void test_new_axis_commands_are_applied_one_per_step(void **s)
{
    (void)s;
    rig_t *r = enabled_rig(ADE_SIDE_L);
    obc_t none = { -1, 0, 0, true };
    for (uint32_t i = 0; i < 3; i++) {
        send_axis(r, i, CMD_MODE_RATE, 0.1);
        send_axis(r, 3 + i, CMD_MODE_POSITION, 0.1);
    }
    uint32_t applied_before = 0;
    for (uint32_t k = 0; k < 6; k++) {
        run(r, &none, 1);
        uint32_t applied = 0;
        for (uint32_t i = 0; i < ADE_AXES; i++) {
            applied += tm_of(r, i).hard_resets + tm_of(r, i).soft_resets;
        }
        assert_int_equal(applied, applied_before + 1u);
        applied_before = applied;
    }
    for (uint32_t i = 0; i < ADE_AXES; i++) {
        assert_int_equal(tm_of(r, i).state, AXIS_STATE_MOVING);
    }
    assert_int_equal(r->ade.rxq_count, 0);
    free(r);
}

/* A node command only starts a step's receive work, and takes all of it:
 * the heartbeat before it is applied one step earlier, the axis command
 * after it one step later. */
static void test_a_node_command_is_handled_alone_in_its_step(void **s)
{
    (void)s;
    rig_t *r = rig_new(ADE_SIDE_L);
    send_heartbeat(r, CMD_OBC_ACTIVE);
    send_node(r, CMD_NODE_ENABLE, ADE_AXIS_ALL, 0, 0.0f);
    send_axis(r, 0, CMD_MODE_RATE, 0.1);
    rig_step(r);
    assert_true(r->ade.hb_ok);
    assert_int_equal(tm_of(r, 0).state, AXIS_STATE_DISABLED);
    rig_step(r);
    assert_int_equal(tm_of(r, 0).state, AXIS_STATE_IDLE);
    assert_int_equal(ade_counters(&r->ade)->accepted, 2);
    rig_step(r);
    assert_int_equal(tm_of(r, 0).state, AXIS_STATE_MOVING);
    assert_int_equal(ade_counters(&r->ade)->accepted, 3);
    free(r);
}

/* The command timeout counts from the step a frame arrived in, not from the
 * step it was applied in: a command that waited in the queue is no fresher. */
static void test_command_timeout_counts_from_arrival(void **s)
{
    (void)s;
    rig_t *r = enabled_rig(ADE_SIDE_L);
    obc_t none = { -1, 0, 0, true };
    send_axis(r, 0, CMD_MODE_RATE, 0.1);
    send_axis(r, 1, CMD_MODE_RATE, 0.1);
    const uint32_t arrival = r->tick;
    run(r, &none, 2);
    assert_int_equal(r->ade.last_cmd_tick[0], arrival);
    assert_int_equal(r->ade.last_cmd_tick[1], arrival);
    free(r);
}

/* One table search per step: axis (tick mod 6) takes its wheel's temperature,
 * DRV w and STR w both wheel w's; the others keep theirs until their turn. */
static void test_each_axis_takes_its_wheel_temperature_once_every_six_steps(void **s)
{
    (void)s;
    rig_t *r = rig_new(ADE_SIDE_L);
    for (uint32_t k = 0; k < ADE_AXES; k++) {
        rig_step(r); /* every axis at 20 degC */
    }
    const int16_t temps[3] = { -600, 400, 100 };
    float want_kg[ADE_AXES];
    float want_kick[ADE_AXES];
    float old_kg[ADE_AXES];
    for (uint32_t i = 0; i < ADE_AXES; i++) {
        axis_params_t p;
        assert_int_equal(axis_params_default(i < 3 ? AXIS_KIND_DRV : AXIS_KIND_STR, &p), AXIS_PARAM_OK);
        axis_params_temp_lookup(&p, 0.1f * (float)temps[i % 3], &want_kg[i], &want_kick[i]);
        axis_tm_t tm;
        assert_true(ade_axis_tm(&r->ade, i, &tm));
        old_kg[i] = tm.keepgoing_a;
        assert_true(fabsf(old_kg[i] - want_kg[i]) > 1e-3f);
    }
    memcpy(r->temp_0p1c, temps, sizeof temps);
    for (uint32_t k = 0; k < ADE_AXES; k++) {
        rig_step(r);
        for (uint32_t i = 0; i < ADE_AXES; i++) {
            axis_tm_t tm;
            assert_true(ade_axis_tm(&r->ade, i, &tm));
            if (i <= k) {
                assert_float_equal(tm.keepgoing_a, want_kg[i], 1e-6f);
                assert_float_equal(tm.kick_a, want_kick[i], 1e-6f);
            } else {
                assert_float_equal(tm.keepgoing_a, old_kg[i], 0.0f);
            }
        }
    }
    free(r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_each_axis_takes_its_wheel_temperature_once_every_six_steps),
        cmocka_unit_test(test_boots_in_standby_with_every_axis_disabled),
        cmocka_unit_test(test_enable_and_rate_command_drive_the_wheel),
        cmocka_unit_test(test_steering_command_reaches_its_target_on_the_right_ade),
        cmocka_unit_test(test_bad_crc_is_rejected_counted_and_moves_nothing),
        cmocka_unit_test(test_repeated_counter_is_rejected_counted_and_moves_nothing),
        cmocka_unit_test(test_counter_jump_is_rejected_counted_and_moves_nothing),
        cmocka_unit_test(test_wrong_length_is_rejected_counted_and_moves_nothing),
        cmocka_unit_test(test_out_of_range_target_is_rejected_counted_and_moves_nothing),
        cmocka_unit_test(test_unknown_mode_is_rejected_counted_and_moves_nothing),
        cmocka_unit_test(test_unknown_id_is_rejected_counted_and_moves_nothing),
        cmocka_unit_test(test_command_timeout_gives_a_controlled_stop_at_the_configured_deceleration),
        cmocka_unit_test(test_heartbeat_timeout_gives_a_controlled_stop_at_the_configured_deceleration),
        cmocka_unit_test(test_an_old_heartbeat_after_a_timeout_is_refused_and_its_commands_with_it),
        cmocka_unit_test(test_obc_safe_mode_in_the_heartbeat_stops_the_axes),
        cmocka_unit_test(test_parameter_writes_are_validated_and_answered),
        cmocka_unit_test(test_fault_latch_holds_until_fault_reset),
        cmocka_unit_test(test_disable_switches_the_bridge_off),
        cmocka_unit_test(test_telemetry_schedule_sends_each_axis_once_per_20ms_in_its_own_slot),
        cmocka_unit_test(test_frames_beyond_the_queue_are_dropped_and_counted),
        cmocka_unit_test(test_a_burst_of_32_frames_is_processed_within_the_bound),
        cmocka_unit_test(test_new_axis_commands_are_applied_one_per_step),
        cmocka_unit_test(test_a_node_command_is_handled_alone_in_its_step),
        cmocka_unit_test(test_command_timeout_counts_from_arrival),
    };
    return cmocka_run_group_tests_name("ade", tests, NULL, NULL);
}
