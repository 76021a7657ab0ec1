/*
 * test_axis.c - axis state machine, initialization logic (hard / soft reset),
 * monitors and fault latch, controlled stop, parameters and their validation.
 * Dynamic cases run against motor_model.c (loads as in test_closed_loop.c);
 * the rest feed synthetic raw counts.
 */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "axis.h"
#include "axis_step_at.h"
#include "fw_config.h"
#include "motor_model.h"

#define DT_S        ((double)ADE_STEP_S)
#define POT_AT(rad) ((uint16_t)lround(2048.0 + 1024.0 * (rad)))

typedef struct {
    axis_t ax;
    motor_model_t m;
    axis_out_t out;
    float temp_c;
} rig_t;

static void rig_init_p(rig_t *r, axis_kind_t kind, const axis_params_t *p)
{
    motor_model_params_t mp;
    if (kind == AXIS_KIND_STR) {
        motor_model_params_str(&mp);
        mp.j_load_kgm2 = 0.2;
        mp.load_coulomb_nm = 1.0;
    } else {
        motor_model_params_drv(&mp);
        mp.j_load_kgm2 = 1.05;
        mp.load_coulomb_nm = 2.7;
    }
    axis_init(&r->ax, kind, p);
    motor_model_init(&r->m, &mp, 0.0);
    r->temp_c = 20.0f;
    axis_enable(&r->ax, true);
}

static void rig_init(rig_t *r, axis_kind_t kind)
{
    rig_init_p(r, kind, NULL);
}

static axis_raw_t rig_raw(rig_t *r)
{
    axis_raw_t raw;
    raw.enc_counts = motor_model_encoder(&r->m);
    raw.pot_counts = motor_model_pot(&r->m);
    raw.rate_counts = motor_model_rate_counts(&r->m);
    raw.current_ma = motor_model_current_ma(&r->m);
    raw.voltage_mv = motor_model_voltage_mv(&r->m);
    return raw;
}

static void rig_step_raw(rig_t *r, const axis_raw_t *raw)
{
    axis_step_at(&r->ax, raw, r->temp_c, &r->out);
    motor_model_step_bus(&r->m, DT_S, 20, r->out.current_ma, r->out.dir_positive, r->out.enable);
}

static void rig_run(rig_t *r, int steps)
{
    for (int k = 0; k < steps; k++) {
        axis_raw_t raw = rig_raw(r);
        rig_step_raw(r, &raw);
    }
}

static axis_cmd_t pos_cmd(float target)
{
    axis_cmd_t c = { AXIS_MODE_POSITION, target, 0.0f, 0.0f };
    return c;
}

static axis_cmd_t rate_cmd(float target)
{
    axis_cmd_t c = { AXIS_MODE_RATE, target, 0.0f, 0.0f };
    return c;
}

static axis_tm_t tm_of(const axis_t *ax)
{
    axis_tm_t tm;
    axis_get_tm(ax, &tm);
    return tm;
}

/* ------------------------------------------------------------ parameters */

static void test_axis_defaults_are_valid_and_unknown_kind_is_reported(void **s)
{
    (void)s;
    axis_params_t p;
    assert_int_equal(axis_params_default(AXIS_KIND_DRV, &p), AXIS_PARAM_OK);
    assert_int_equal(axis_params_validate(AXIS_KIND_DRV, &p), AXIS_PARAM_OK);
    assert_int_equal(axis_params_default(AXIS_KIND_STR, &p), AXIS_PARAM_OK);
    assert_int_equal(axis_params_validate(AXIS_KIND_STR, &p), AXIS_PARAM_OK);
    assert_int_equal(axis_params_default((axis_kind_t)9, &p), AXIS_PARAM_KIND);
    assert_int_equal(axis_params_validate(AXIS_KIND_STR, &p), AXIS_PARAM_OK);
    assert_int_equal(axis_params_validate((axis_kind_t)9, &p), AXIS_PARAM_KIND);
}

typedef struct {
    size_t offset;
    float bad;
    axis_param_id_t id;
} bad_float_t;

#define BADF(field, value, ident)                        \
    {                                                    \
        offsetof(axis_params_t, field), (value), (ident) \
    }

static void test_axis_params_validate_names_each_out_of_range_field(void **s)
{
    (void)s;
    const bad_float_t cases[] = {
        BADF(rate_default_radps, 0.0f, AXIS_PARAM_RATE_DEFAULT),
        BADF(rate_default_radps, 0.7f, AXIS_PARAM_RATE_DEFAULT), /* > max */
        BADF(rate_max_radps, -1.0f, AXIS_PARAM_RATE_MAX),
        BADF(rate_max_radps, NAN, AXIS_PARAM_RATE_MAX),
        BADF(accel_default_radps2, 5.0f, AXIS_PARAM_ACCEL_DEFAULT),
        BADF(accel_max_radps2, 0.0f, AXIS_PARAM_ACCEL_MAX),
        BADF(stop_decel_radps2, 0.0f, AXIS_PARAM_STOP_DECEL),
        /* subnormal divisors (issue 19): accepted before, their a*dt was 0 */
        BADF(accel_max_radps2, 1.0e-40f, AXIS_PARAM_ACCEL_MAX),
        BADF(accel_default_radps2, 1.0e-40f, AXIS_PARAM_ACCEL_DEFAULT),
        BADF(stop_decel_radps2, 1.0e-40f, AXIS_PARAM_STOP_DECEL),
        BADF(pos_min_rad, -4.0f, AXIS_PARAM_POS_MIN),
        BADF(pos_max_rad, -1.8f, AXIS_PARAM_POS_MAX), /* below min */
        BADF(kp_a_per_radps, -0.1f, AXIS_PARAM_KP),
        BADF(ki_a_per_rad, INFINITY, AXIS_PARAM_KI),
        BADF(kd_a_per_radps2, -1.0f, AXIS_PARAM_KD),
        BADF(w_rate, -1.0f, AXIS_PARAM_W_RATE),
        BADF(w_pos_per_s, NAN, AXIS_PARAM_W_POS),
        BADF(rate_lpf_hz, 1000.0f, AXIS_PARAM_RATE_LPF),
        BADF(pos_lpf_hz, -1.0f, AXIS_PARAM_POS_LPF),
        BADF(integ_limit_a, 1.6f, AXIS_PARAM_INTEG_LIMIT),
        BADF(out_limit_a, 2.0f, AXIS_PARAM_OUT_LIMIT),
        BADF(fb_w_rate, -1.0f, AXIS_PARAM_FB_W_RATE),
        BADF(fb_w_pos_per_s, NAN, AXIS_PARAM_FB_W_POS),
        BADF(fb_deadband_radps, -0.01f, AXIS_PARAM_FB_DEADBAND),
        BADF(kick_max_s, 2.0f, AXIS_PARAM_KICK_MAX),
        BADF(kick_end_radps, 0.0f, AXIS_PARAM_KICK_END),
        BADF(in_pos_window_rad, 0.0f, AXIS_PARAM_IN_POS_WINDOW),
        BADF(rest_rate_radps, 0.0f, AXIS_PARAM_REST_RATE),
        BADF(settle_s, -1.0f, AXIS_PARAM_SETTLE),
        BADF(fe_limit_rad, 0.0f, AXIS_PARAM_FE_LIMIT),
        BADF(fe_time_s, 100.0f, AXIS_PARAM_FE_TIME),
        BADF(stall_current_a, 1.51f, AXIS_PARAM_STALL_CURRENT),
        BADF(stall_rate_radps, 0.0f, AXIS_PARAM_STALL_RATE),
        BADF(stall_time_s, -0.1f, AXIS_PARAM_STALL_TIME),
        BADF(oc_limit_a, 0.0f, AXIS_PARAM_OC_LIMIT),
        BADF(oc_time_s, NAN, AXIS_PARAM_OC_TIME),
        BADF(sensor_time_s, 5.0f, AXIS_PARAM_SENSOR_TIME),
        BADF(overspeed_radps, 0.5f, AXIS_PARAM_OVERSPEED), /* not above rate_max */
        BADF(enc_counts_per_rev, 0.0f, AXIS_PARAM_ENC_COUNTS_PER_REV),
        BADF(gear_ratio, 0.5f, AXIS_PARAM_GEAR_RATIO),
        BADF(pot_zero_counts, 5000.0f, AXIS_PARAM_POT_ZERO),
        BADF(pot_rad_per_count, 0.0f, AXIS_PARAM_POT_RAD_PER_COUNT),
        BADF(rate_sensor_radps_per_count, 0.0f, AXIS_PARAM_RATE_SENSOR_SCALE),
        BADF(temp_c[1], -70.0f, AXIS_PARAM_TEMP_C), /* not increasing */
        BADF(temp_c[1], -59.95f,
             AXIS_PARAM_TEMP_C), /* a step below 0.1 degC: the interpolation divides by it */
        BADF(keepgoing_a[2], -0.1f, AXIS_PARAM_KEEPGOING),
        BADF(kick_a[0], 1.6f, AXIS_PARAM_KICK_CURRENT),
        BADF(winding_resistance_ohm, 0.0f, AXIS_PARAM_WINDING_R),
        BADF(back_emf_vs_per_rad, 2.0f, AXIS_PARAM_BACK_EMF),
        /* its reciprocal, emf_joint_radps_per_v, was infinite */
        BADF(back_emf_vs_per_rad, 1.0e-40f, AXIS_PARAM_BACK_EMF),
        BADF(emf_tol_radps, 0.1f, AXIS_PARAM_EMF_TOL), /* STR has no voltage reading */
        BADF(emf_time_s, 2.0f, AXIS_PARAM_EMF_TIME),
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        axis_params_t p;
        axis_params_default(AXIS_KIND_STR, &p);
        memcpy((char *)&p + cases[i].offset, &cases[i].bad, sizeof(float));
        assert_int_equal(axis_params_validate(AXIS_KIND_STR, &p), cases[i].id);
    }
    axis_params_t p;
    axis_params_default(AXIS_KIND_STR, &p);
    p.invert_output = 2u;
    assert_int_equal(axis_params_validate(AXIS_KIND_STR, &p), AXIS_PARAM_INVERT_OUTPUT);
    axis_params_default(AXIS_KIND_STR, &p);
    p.idle_bridge_off = 7u;
    assert_int_equal(axis_params_validate(AXIS_KIND_STR, &p), AXIS_PARAM_IDLE_BRIDGE_OFF);
    axis_params_default(AXIS_KIND_STR, &p);
    p.pot_min_counts = 5000u;
    assert_int_equal(axis_params_validate(AXIS_KIND_STR, &p), AXIS_PARAM_POT_MIN);
    axis_params_default(AXIS_KIND_STR, &p);
    p.pot_max_counts = 10u;
    assert_int_equal(axis_params_validate(AXIS_KIND_STR, &p), AXIS_PARAM_POT_MAX);
    axis_params_default(AXIS_KIND_DRV, &p);
    p.enc_jump_radps = 1000.0f; /* would alias the uint16 counter */
    assert_int_equal(axis_params_validate(AXIS_KIND_DRV, &p), AXIS_PARAM_ENC_JUMP);
    axis_params_default(AXIS_KIND_DRV, &p);
    p.enc_jump_radps = 2.0f; /* below the overspeed limit */
    assert_int_equal(axis_params_validate(AXIS_KIND_DRV, &p), AXIS_PARAM_ENC_JUMP);
    axis_params_default(AXIS_KIND_DRV, &p);
    p.w_rate = 0.0f;
    p.w_pos_per_s = 0.0f;
    assert_int_equal(axis_params_validate(AXIS_KIND_DRV, &p), AXIS_PARAM_W_POS);
}

/* axis_params_bound: a valid set (the defaults of each kind) is left as it
 * is, bit for bit; an out-of-range field is brought to the end of its range. */
static void test_axis_params_bound_keeps_valid_sets_and_clamps_out_of_range_fields(void **s)
{
    (void)s;
    const axis_kind_t kinds[] = { AXIS_KIND_DRV, AXIS_KIND_STR };
    for (size_t k = 0; k < 2; k++) {
        axis_params_t p;
        axis_params_default(kinds[k], &p);
        axis_params_t q = p;
        axis_params_bound(kinds[k], &q);
        assert_memory_equal(&p, &q, sizeof p);
    }
    axis_params_t p;
    axis_params_default(AXIS_KIND_DRV, &p);
    p.gear_ratio = 1.0e30f;
    p.back_emf_vs_per_rad = -5.0f;
    p.pot_rad_per_count = -3.0f;
    p.kick_a[1] = 99.0f;
    axis_params_bound(AXIS_KIND_DRV, &p);
    assert_true(p.gear_ratio == 1.0e5f);
    assert_true(p.back_emf_vs_per_rad > 0.0f);
    assert_true(p.pot_rad_per_count == -1.0f);
    assert_true(p.kick_a[1] == p.out_limit_a);
}

static void test_axis_temperature_lookup_interpolates_and_clamps(void **s)
{
    (void)s;
    axis_params_t p;
    axis_params_default(AXIS_KIND_DRV, &p);
    float kg, kick;
    for (int i = 0; i < AXIS_TEMP_POINTS; i++) {
        axis_params_temp_lookup(&p, p.temp_c[i], &kg, &kick);
        assert_float_equal(kg, p.keepgoing_a[i], 1e-6f);
        assert_float_equal(kick, p.kick_a[i], 1e-6f);
    }
    for (int i = 0; i + 1 < AXIS_TEMP_POINTS; i++) {
        float f = 0.3f;
        float t = p.temp_c[i] + f * (p.temp_c[i + 1] - p.temp_c[i]);
        axis_params_temp_lookup(&p, t, &kg, &kick);
        assert_float_equal(kg, p.keepgoing_a[i] + f * (p.keepgoing_a[i + 1] - p.keepgoing_a[i]), 1e-6f);
        assert_float_equal(kick, p.kick_a[i] + f * (p.kick_a[i + 1] - p.kick_a[i]), 1e-6f);
    }
    axis_params_temp_lookup(&p, -150.0f, &kg, &kick);
    assert_float_equal(kg, p.keepgoing_a[0], 0.0f);
    axis_params_temp_lookup(&p, 120.0f, &kg, &kick);
    assert_float_equal(kick, p.kick_a[AXIS_TEMP_POINTS - 1], 0.0f);
    axis_params_temp_lookup(&p, NAN, &kg, &kick);
    assert_float_equal(kg, p.keepgoing_a[1], 0.0f);
    /* The axis uses the looked-up values of the temperature it is given. */
    rig_t r;
    rig_init(&r, AXIS_KIND_DRV);
    r.temp_c = -60.0f;
    rig_run(&r, 1);
    assert_float_equal(tm_of(&r.ax).keepgoing_a, p.keepgoing_a[0], 1e-6f);
    r.temp_c = 40.0f;
    rig_run(&r, 1);
    assert_float_equal(tm_of(&r.ax).kick_a, p.kick_a[2], 1e-6f);
}

static void test_axis_bad_params_latch_config_fault_until_a_valid_set(void **s)
{
    (void)s;
    axis_params_t p;
    axis_params_default(AXIS_KIND_STR, &p);
    p.kp_a_per_radps = -1.0f;
    axis_t ax;
    axis_init(&ax, AXIS_KIND_STR, &p);
    axis_enable(&ax, true);
    axis_tm_t tm = tm_of(&ax);
    assert_int_equal(tm.state, AXIS_STATE_FAULT);
    assert_true(fault_any(tm.faults, AXIS_FAULT_CONFIG));
    assert_int_equal(tm.config_error, AXIS_PARAM_KP);
    axis_fault_reset(&ax);
    assert_int_equal(tm_of(&ax).state, AXIS_STATE_FAULT);
    axis_cmd_t c = pos_cmd(0.1f);
    assert_int_equal(axis_command(&ax, &c), AXIS_CMD_REJECTED_FAULT);
    axis_param_id_t bad;
    assert_int_equal(axis_set_params(&ax, &p, &bad), AXIS_CMD_REJECTED_RANGE);
    assert_int_equal(bad, AXIS_PARAM_KP);
    p.kp_a_per_radps = 1.0f;
    assert_int_equal(axis_set_params(&ax, &p, &bad), AXIS_CMD_ACCEPTED);
    assert_int_equal(bad, AXIS_PARAM_OK);
    assert_int_equal(tm_of(&ax).state, AXIS_STATE_FAULT); /* still latched */
    axis_fault_reset(&ax);
    assert_int_equal(tm_of(&ax).state, AXIS_STATE_IDLE);
    /* Unknown kind: config fault that no reset clears. */
    axis_init(&ax, (axis_kind_t)5, NULL);
    assert_int_equal(tm_of(&ax).config_error, AXIS_PARAM_KIND);
    axis_fault_reset(&ax);
    assert_int_equal(tm_of(&ax).state, AXIS_STATE_FAULT);
    axis_raw_t raw = { 0u, 2048u, 0, 0, 0 };
    axis_out_t out;
    axis_step_at(&ax, &raw, 20.0f, &out);
    assert_false(out.enable);
}

static void test_axis_set_params_is_refused_while_moving(void **s)
{
    (void)s;
    rig_t r;
    rig_init(&r, AXIS_KIND_STR);
    rig_run(&r, 2);
    axis_cmd_t c = pos_cmd(0.5f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    rig_run(&r, 10);
    axis_params_t p;
    axis_params_default(AXIS_KIND_STR, &p);
    assert_int_equal(axis_set_params(&r.ax, &p, NULL), AXIS_CMD_REJECTED_BUSY);
    rig_run(&r, 5000);
    assert_int_equal(r.ax.state, AXIS_STATE_IDLE);
    p.rate_default_radps = 0.2f;
    assert_int_equal(axis_set_params(&r.ax, &p, NULL), AXIS_CMD_ACCEPTED);
    assert_float_equal(r.ax.p.rate_default_radps, 0.2f, 0.0f);
}

/* ------------------------------------------------------- states, commands */

static void test_axis_is_disabled_until_enabled_and_rejects_commands(void **s)
{
    (void)s;
    axis_t ax;
    axis_init(&ax, AXIS_KIND_STR, NULL);
    assert_int_equal(ax.state, AXIS_STATE_DISABLED);
    axis_cmd_t c = pos_cmd(0.2f);
    assert_int_equal(axis_command(&ax, &c), AXIS_CMD_REJECTED_DISABLED);
    axis_raw_t raw = { 0u, 2048u, 0, 0, 0 };
    axis_out_t out;
    axis_step_at(&ax, &raw, 20.0f, &out);
    assert_false(out.enable);
    assert_int_equal(out.current_ma, 0u);
    axis_enable(&ax, true);
    assert_int_equal(ax.state, AXIS_STATE_IDLE);
    axis_enable(&ax, true);
    assert_int_equal(ax.state, AXIS_STATE_IDLE);
    assert_int_equal(axis_command(&ax, &c), AXIS_CMD_ACCEPTED);
    assert_int_equal(ax.state, AXIS_STATE_MOVING);
    axis_enable(&ax, false);
    assert_int_equal(ax.state, AXIS_STATE_DISABLED);
    axis_step_at(&ax, &raw, 20.0f, &out);
    assert_false(out.enable);
    assert_int_equal(tm_of(&ax).cmd_rejected, 1u);
}

static void test_axis_command_validation_rejects_bad_modes_targets_and_limits(void **s)
{
    (void)s;
    axis_t str, drv;
    axis_init(&str, AXIS_KIND_STR, NULL);
    axis_init(&drv, AXIS_KIND_DRV, NULL);
    axis_enable(&str, true);
    axis_enable(&drv, true);
    axis_cmd_t c = rate_cmd(0.1f);
    assert_int_equal(axis_command(&str, &c), AXIS_CMD_REJECTED_MODE);
    c = pos_cmd(0.1f);
    assert_int_equal(axis_command(&drv, &c), AXIS_CMD_REJECTED_MODE);
    c.mode = (axis_mode_t)42;
    assert_int_equal(axis_command(&drv, &c), AXIS_CMD_REJECTED_MODE);
    c = pos_cmd(1.75f); /* beyond pos_max 1.70 */
    assert_int_equal(axis_command(&str, &c), AXIS_CMD_REJECTED_RANGE);
    c = pos_cmd(NAN);
    assert_int_equal(axis_command(&str, &c), AXIS_CMD_REJECTED_RANGE);
    c = pos_cmd(0.3f);
    c.rate_limit_radps = -0.1f;
    assert_int_equal(axis_command(&str, &c), AXIS_CMD_REJECTED_RANGE);
    c.rate_limit_radps = 0.61f; /* > rate_max 0.6 */
    assert_int_equal(axis_command(&str, &c), AXIS_CMD_REJECTED_RANGE);
    c.rate_limit_radps = 0.0f;
    c.accel_limit_radps2 = INFINITY;
    assert_int_equal(axis_command(&str, &c), AXIS_CMD_REJECTED_RANGE);
    c = rate_cmd(0.5f);
    c.rate_limit_radps = 0.3f; /* target above its own rate limit */
    assert_int_equal(axis_command(&drv, &c), AXIS_CMD_REJECTED_RANGE);
    c = rate_cmd(-1.2f);
    assert_int_equal(axis_command(&drv, &c), AXIS_CMD_REJECTED_RANGE);
    assert_int_equal(tm_of(&str).cmd_rejected, 6u);
    assert_int_equal(tm_of(&drv).cmd_rejected, 4u);
    assert_int_equal(str.state, AXIS_STATE_IDLE);
    /* 0 limits mean the defaults; explicit ones are used as given. */
    c = pos_cmd(0.3f);
    assert_int_equal(axis_command(&str, &c), AXIS_CMD_ACCEPTED);
    assert_float_equal(str.pl.rate_max_radps, str.p.rate_default_radps, 0.0f);
    assert_float_equal(str.pl.accel_max_radps2, str.p.accel_default_radps2, 0.0f);
    c.rate_limit_radps = 0.25f;
    c.accel_limit_radps2 = 0.8f;
    assert_int_equal(axis_command(&str, &c), AXIS_CMD_ACCEPTED);
    assert_float_equal(str.pl.rate_max_radps, 0.25f, 0.0f);
    assert_float_equal(str.pl.accel_max_radps2, 0.8f, 0.0f);
}

static void test_axis_command_at_rest_is_a_hard_reset_with_kick_armed(void **s)
{
    (void)s;
    rig_t r;
    rig_init(&r, AXIS_KIND_STR);
    rig_run(&r, 5);
    axis_cmd_t c = pos_cmd(-0.4f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    axis_tm_t tm = tm_of(&r.ax);
    assert_int_equal(tm.last_reset, AXIS_RESET_HARD);
    assert_int_equal(tm.hard_resets, 1u);
    assert_true(r.ax.ctrl.kick_armed);
    assert_int_equal(r.ax.ctrl.kick_dir, -1);
    rig_run(&r, 1);
    assert_true(tm_of(&r.ax).kick_active);
    assert_false(r.out.dir_positive);
    /* The kick is over within kick_max_s. */
    rig_run(&r, (int)(r.ax.p.kick_max_s / DT_S) + 1);
    assert_false(tm_of(&r.ax).kick_active);
}

static void test_axis_command_in_motion_same_direction_is_a_soft_reset(void **s)
{
    (void)s;
    rig_t r;
    rig_init(&r, AXIS_KIND_STR);
    rig_run(&r, 2);
    axis_cmd_t c = pos_cmd(0.8f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    rig_run(&r, 1200);
    float integ = ctrl_integrator_a(&r.ax.ctrl);
    float rate = planner_rate_radps(&r.ax.pl);
    assert_true(integ > 0.0f && rate > 0.3f);
    c = pos_cmd(1.2f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    axis_tm_t tm = tm_of(&r.ax);
    assert_int_equal(tm.last_reset, AXIS_RESET_SOFT);
    assert_int_equal(tm.soft_resets, 1u);
    assert_true(ctrl_integrator_a(&r.ax.ctrl) == integ); /* controller untouched */
    assert_true(planner_rate_radps(&r.ax.pl) == rate);   /* planner continues */
    assert_false(r.ax.ctrl.kick_armed);
    /* A nearer target on the same side is still soft (the planner brakes). */
    c = pos_cmd(0.6f);
    rig_run(&r, 1);
    assert_true(planner_pos_rad(&r.ax.pl) < 0.6f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    assert_int_equal(tm_of(&r.ax).last_reset, AXIS_RESET_SOFT);
    rig_run(&r, 6000);
    assert_int_equal(r.ax.state, AXIS_STATE_IDLE);
    assert_true(fabs(motor_model_joint_rad(&r.m) - 0.6) < 0.006);
}

static void test_axis_command_reversing_direction_is_a_hard_reset(void **s)
{
    (void)s;
    rig_t r;
    rig_init(&r, AXIS_KIND_STR);
    rig_run(&r, 2);
    axis_cmd_t c = pos_cmd(0.8f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    rig_run(&r, 1200);
    float rate = planner_rate_radps(&r.ax.pl);
    assert_true(ctrl_integrator_a(&r.ax.ctrl) > 0.0f);
    c = pos_cmd(-0.2f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    assert_int_equal(tm_of(&r.ax).last_reset, AXIS_RESET_HARD);
    assert_true(ctrl_integrator_a(&r.ax.ctrl) == 0.0f);
    assert_true(r.ax.ctrl.kick_armed);
    assert_int_equal(r.ax.ctrl.kick_dir, -1);
    /* The reference rate stays continuous: the planner brakes from it. */
    assert_true(planner_rate_radps(&r.ax.pl) == rate);
    rig_run(&r, 1);
    assert_true(planner_rate_radps(&r.ax.pl) < rate);
    assert_true(rate - planner_rate_radps(&r.ax.pl) <= r.ax.p.accel_default_radps2 * ADE_STEP_S * 1.0001f);
}

static void test_axis_drv_reversal_is_hard_and_slowing_down_is_soft(void **s)
{
    (void)s;
    rig_t r;
    rig_init(&r, AXIS_KIND_DRV);
    rig_run(&r, 2);
    axis_cmd_t c = rate_cmd(0.3f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    assert_int_equal(tm_of(&r.ax).last_reset, AXIS_RESET_HARD);
    rig_run(&r, 1500);
    c = rate_cmd(0.1f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    assert_int_equal(tm_of(&r.ax).last_reset, AXIS_RESET_SOFT);
    c = rate_cmd(0.0f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    assert_int_equal(tm_of(&r.ax).last_reset, AXIS_RESET_SOFT);
    c = rate_cmd(-0.2f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    assert_int_equal(tm_of(&r.ax).last_reset, AXIS_RESET_HARD);
    assert_int_equal(r.ax.ctrl.kick_dir, -1);
    assert_true(r.ax.pos_err_rad == 0.0f);
    rig_run(&r, 3000);
    assert_true(fabs(motor_model_joint_radps(&r.m) + 0.2) < 0.01);
    assert_int_equal(tm_of(&r.ax).hard_resets, 2u);
    assert_int_equal(tm_of(&r.ax).soft_resets, 2u);
}

static void test_axis_zero_length_command_settles_to_idle_without_kick(void **s)
{
    (void)s;
    axis_params_t p;
    axis_params_default(AXIS_KIND_STR, &p);
    p.idle_bridge_off = 1u; /* so IDLE is visible on the bridge */
    axis_t ax;
    axis_init(&ax, AXIS_KIND_STR, &p);
    axis_enable(&ax, true);
    axis_raw_t raw = { 0u, POT_AT(0.25), 0, 0, 0 };
    axis_out_t out;
    axis_step_at(&ax, &raw, 20.0f, &out);
    axis_cmd_t c = pos_cmd(tm_of(&ax).pos_rad);
    assert_int_equal(axis_command(&ax, &c), AXIS_CMD_ACCEPTED);
    assert_int_equal(tm_of(&ax).last_reset, AXIS_RESET_HARD);
    assert_false(ax.ctrl.kick_armed);
    uint32_t n = 0u;
    while (ax.state != AXIS_STATE_IDLE && n < 1000u) {
        axis_step_at(&ax, &raw, 20.0f, &out);
        assert_int_equal(out.current_ma, 0u);
        n++;
    }
    assert_int_equal(ax.state, AXIS_STATE_IDLE);
    assert_int_equal(n, (uint32_t)ceilf(ax.p.settle_s * (float)ADE_STEP_HZ));
    assert_false(out.enable);
}

static void test_axis_hold_mode_holds_where_the_axis_is_when_enabled(void **s)
{
    (void)s;
    axis_params_t p;
    axis_params_default(AXIS_KIND_STR, &p);
    p.idle_bridge_off = 0u;
    axis_t ax;
    axis_init(&ax, AXIS_KIND_STR, &p);
    /* Enabled before any reading: must not servo towards 0 rad. */
    axis_enable(&ax, true);
    axis_raw_t raw = { 0u, POT_AT(0.6), 0, 0, 0 };
    axis_out_t out;
    for (int k = 0; k < 200; k++) {
        axis_step_at(&ax, &raw, 20.0f, &out);
        assert_int_equal(ax.state, AXIS_STATE_IDLE);
        assert_true(out.enable);
        assert_true(out.current_ma < 20u);
    }
    assert_float_equal(tm_of(&ax).ref_pos_rad, 0.6f, 0.001f);
    /* Same after a fault reset at another position. */
    axis_raw_t open = { 0u, 4095u, 0, 0, 0 };
    for (uint32_t k = 0; k < ax.lim.sensor; k++) {
        axis_step_at(&ax, &open, 20.0f, &out);
    }
    assert_int_equal(ax.state, AXIS_STATE_FAULT);
    raw.pot_counts = POT_AT(-0.3);
    axis_step_at(&ax, &raw, 20.0f, &out);
    axis_fault_reset(&ax);
    raw.pot_counts = POT_AT(-0.31);
    axis_step_at(&ax, &raw, 20.0f, &out);
    assert_float_equal(tm_of(&ax).ref_pos_rad, -0.31f, 0.001f);
}

static void test_axis_idle_hold_mode_keeps_the_bridge_on(void **s)
{
    (void)s;
    axis_params_t p;
    axis_params_default(AXIS_KIND_STR, &p);
    p.idle_bridge_off = 0u;
    rig_t r;
    rig_init_p(&r, AXIS_KIND_STR, &p);
    rig_run(&r, 2);
    axis_cmd_t c = pos_cmd(0.3f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    rig_run(&r, 4000);
    assert_int_equal(r.ax.state, AXIS_STATE_IDLE);
    assert_true(r.out.enable);
    assert_true(fabs(motor_model_joint_rad(&r.m) - 0.3) < 0.003);
    /* A command from a holding IDLE is still a hard reset. */
    c = pos_cmd(0.1f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    assert_int_equal(tm_of(&r.ax).last_reset, AXIS_RESET_HARD);
}

/* ------------------------------------------------------------ monitoring */

static void test_axis_fault_latch_holds_until_explicit_reset(void **s)
{
    (void)s;
    axis_t ax;
    axis_init(&ax, AXIS_KIND_STR, NULL);
    axis_enable(&ax, true);
    axis_raw_t good = { 0u, 2100u, 0, 0, 0 };
    axis_raw_t open = { 0u, 3u, 0, 0, 0 };
    axis_out_t out;
    axis_step_at(&ax, &good, 20.0f, &out);
    for (uint32_t k = 0; k < ax.lim.sensor; k++) {
        assert_int_equal(ax.state, AXIS_STATE_IDLE);
        axis_step_at(&ax, &open, 20.0f, &out);
    }
    axis_tm_t tm = tm_of(&ax);
    assert_int_equal(tm.state, AXIS_STATE_FAULT);
    assert_true(fault_any(tm.faults, AXIS_FAULT_SENSOR_RANGE));
    assert_false(out.enable);
    assert_int_equal(out.current_ma, 0u);
    for (int k = 0; k < 2000; k++) {
        axis_step_at(&ax, &good, 20.0f, &out);
        assert_int_equal(ax.state, AXIS_STATE_FAULT);
        assert_false(out.enable);
    }
    axis_cmd_t c = pos_cmd(0.2f);
    assert_int_equal(axis_command(&ax, &c), AXIS_CMD_REJECTED_FAULT);
    axis_enable(&ax, false);
    axis_enable(&ax, true);
    assert_int_equal(ax.state, AXIS_STATE_FAULT); /* enable does not clear it */
    axis_fault_reset(&ax);
    assert_int_equal(ax.state, AXIS_STATE_IDLE);
    assert_int_equal(tm_of(&ax).faults, AXIS_FAULT_NONE);
    axis_step_at(&ax, &good, 20.0f, &out);
    assert_int_equal(axis_command(&ax, &c), AXIS_CMD_ACCEPTED);
    /* Reset while disabled returns to DISABLED. */
    for (uint32_t k = 0; k <= ax.lim.sensor; k++) {
        axis_step_at(&ax, &open, 20.0f, &out);
    }
    axis_enable(&ax, false);
    axis_fault_reset(&ax);
    assert_int_equal(ax.state, AXIS_STATE_DISABLED);
}

static void test_fault_persist_latches_after_its_limit_and_never_wraps(void **s)
{
    (void)s;
    fault_persist_t p;
    fault_persist_reset(&p);
    assert_false(fault_persist(&p, true, 3u));
    assert_false(fault_persist(&p, true, 3u));
    assert_true(fault_persist(&p, true, 3u));
    assert_false(fault_persist(&p, false, 3u));
    assert_false(fault_persist(&p, true, 3u));
    /* limit 0 acts as 1: latch on the first true step. */
    fault_persist_reset(&p);
    assert_true(fault_persist(&p, true, 0u));
    p.count = UINT32_MAX - 1u;
    assert_true(fault_persist(&p, true, 5u));
    assert_true(fault_persist(&p, true, 5u));
    assert_int_equal(p.count, UINT32_MAX);
    fault_mask_t m = AXIS_FAULT_NONE;
    fault_latch(&m, AXIS_FAULT_STALL);
    fault_latch(&m, AXIS_FAULT_OVERCURRENT);
    assert_true(fault_any(m, AXIS_FAULT_STALL));
    assert_false(fault_any(m, AXIS_FAULT_FOLLOWING));
    fault_clear_all(&m);
    assert_int_equal(m, AXIS_FAULT_NONE);
}

static void test_axis_zero_persistence_time_latches_on_the_first_bad_sample(void **s)
{
    (void)s;
    axis_params_t p;
    axis_params_default(AXIS_KIND_STR, &p);
    p.sensor_time_s = 0.0f;
    axis_t ax;
    axis_init(&ax, AXIS_KIND_STR, &p);
    axis_enable(&ax, true);
    axis_raw_t open = { 0u, 4095u, 0, 0, 0 };
    axis_out_t out;
    axis_step_at(&ax, &open, 20.0f, &out);
    assert_int_equal(ax.faults, AXIS_FAULT_SENSOR_RANGE);
}

static void test_axis_isolated_bad_samples_are_counted_not_latched(void **s)
{
    (void)s;
    axis_t ax;
    axis_init(&ax, AXIS_KIND_STR, NULL);
    axis_enable(&ax, true);
    axis_raw_t good = { 0u, 2100u, 0, 0, 0 };
    axis_raw_t open = { 0u, 4095u, 0, 0, 0 };
    axis_out_t out;
    for (int k = 0; k < 100; k++) {
        axis_step_at(&ax, (k % 4 == 0) ? &open : &good, 20.0f, &out);
    }
    axis_tm_t tm = tm_of(&ax);
    assert_int_equal(tm.faults, AXIS_FAULT_NONE);
    assert_int_equal(tm.sensor_rejects, 25u);
    assert_float_equal(tm.pos_rad, (2100.0f - 2048.0f) / 1024.0f, 1e-6f);
}

static void test_axis_overcurrent_latches_after_its_time(void **s)
{
    (void)s;
    axis_t ax;
    axis_init(&ax, AXIS_KIND_DRV, NULL);
    axis_enable(&ax, true);
    axis_raw_t raw = { 100u, 0u, 0, -1900, -9500 }; /* a blocked motor: V = R*i */
    axis_out_t out;
    uint32_t n = 0u;
    while (ax.faults == AXIS_FAULT_NONE && n < 1000u) {
        axis_step_at(&ax, &raw, 20.0f, &out);
        n++;
    }
    assert_int_equal(ax.faults, AXIS_FAULT_OVERCURRENT);
    assert_int_equal(n, ax.lim.oc);
    assert_false(out.enable);
}

static void test_axis_stall_latches_with_current_at_limit_and_no_motion(void **s)
{
    (void)s;
    axis_params_t p;
    axis_params_default(AXIS_KIND_DRV, &p);
    p.fe_limit_rad = 50.0f; /* let the stall monitor be the one that trips */
    axis_t ax;
    axis_init(&ax, AXIS_KIND_DRV, &p);
    axis_enable(&ax, true);
    /* Encoder never moves: the wheel is blocked, so the bridge voltage is R*i
     * alone (5 ohm), no back-EMF: a stall, not an encoder fault. */
    axis_raw_t raw = { 1234u, 0u, 0, 0, 0 };
    axis_out_t out;
    axis_step_at(&ax, &raw, 20.0f, &out);
    axis_cmd_t c = rate_cmd(0.5f);
    assert_int_equal(axis_command(&ax, &c), AXIS_CMD_ACCEPTED);
    uint32_t n = 0u, at_limit = 0u;
    while (ax.faults == AXIS_FAULT_NONE && n < 10000u) {
        axis_step_at(&ax, &raw, 20.0f, &out);
        raw.current_ma = (int16_t)out.current_ma;
        raw.voltage_mv = (int16_t)(5 * raw.current_ma);
        if (ax.faults == AXIS_FAULT_NONE) {
            at_limit = (out.current_ma >= 1425u) ? at_limit + 1u : 0u;
        }
        n++;
    }
    assert_int_equal(ax.faults, AXIS_FAULT_STALL);
    assert_int_equal(ax.state, AXIS_STATE_FAULT);
    /* Latched on the step it was due, and that step's output is already off. */
    assert_int_equal(at_limit + 1u, ax.lim.stall);
    assert_int_equal(out.current_ma, 0u);
    assert_false(out.enable);
}

/* Drives a DRV axis at 0.24 rad/s against the motor model, then freezes the
 * encoder reading while the motor (and its back-EMF) keeps turning. Returns the
 * steps from the freeze to the first latched fault (or `limit`). */
static uint32_t run_frozen_encoder(rig_t *r, uint32_t limit)
{
    axis_cmd_t c = rate_cmd(0.24f);
    assert_int_equal(axis_command(&r->ax, &c), AXIS_CMD_ACCEPTED);
    rig_run(r, 2000);
    assert_int_equal(r->ax.state, AXIS_STATE_MOVING);
    assert_int_equal(r->ax.faults, AXIS_FAULT_NONE);
    const uint16_t frozen = r->ax.enc.last_counts; /* the reading the axis last took */
    uint32_t n = 0u;
    while ((r->ax.faults == AXIS_FAULT_NONE) && (n < limit)) {
        axis_raw_t raw = rig_raw(r);
        raw.enc_counts = frozen;
        rig_step_raw(r, &raw);
        n++;
    }
    return n;
}

static void test_axis_frozen_encoder_of_a_turning_motor_latches_enc_emf_not_stall(void **s)
{
    (void)s;
    rig_t r;
    rig_init(&r, AXIS_KIND_DRV);
    const uint32_t n = run_frozen_encoder(&r, 5000u);
    /* The first frozen sample already reads 0 against 0.24 rad/s of back-EMF. */
    assert_int_equal(r.ax.faults, AXIS_FAULT_ENC_EMF);
    assert_int_equal(n, r.ax.lim.emf);
    assert_int_equal(r.ax.state, AXIS_STATE_FAULT);
    assert_false(r.out.enable);
    assert_int_equal(r.out.current_ma, 0u);
    axis_tm_t tm = tm_of(&r.ax);
    assert_float_equal(tm.emf_rate_radps, motor_model_joint_radps(&r.m), 0.02);
}

static void test_axis_frozen_encoder_with_the_emf_monitor_off_runs_away_until_the_stall_monitor(void **s)
{
    (void)s;
    axis_params_t p;
    axis_params_default(AXIS_KIND_DRV, &p);
    p.emf_tol_radps = 0.0f;
    rig_t r;
    rig_init_p(&r, AXIS_KIND_DRV, &p);
    const uint32_t n = run_frozen_encoder(&r, 5000u);
    /* What the back-EMF check prevents: the controller sees no motion and
     * the wheel speeds up until the stall monitor's time has passed. */
    assert_true(n > r.ax.lim.stall);
    assert_true((r.ax.faults & AXIS_FAULT_ENC_EMF) == 0u);
    assert_true(motor_model_joint_radps(&r.m) > 1.0);
}

/* Every other SENSORS sample lost (the port repeats the last reading): the
 * repeated sample reads no motion and the next one two steps of it, both
 * against the voltage of a turning motor. Marked stale, the check is held
 * and a healthy encoder is not a fault; unmarked, it would be. */
static void test_axis_stale_samples_hold_the_emf_check(void **s)
{
    (void)s;
    for (int marked = 0; marked <= 1; marked++) {
        rig_t r;
        rig_init(&r, AXIS_KIND_DRV);
        axis_cmd_t c = rate_cmd(0.24f);
        assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
        rig_run(&r, 2000);
        axis_raw_t held = rig_raw(&r);
        for (int k = 0; (k < 2000) && (r.ax.faults == AXIS_FAULT_NONE); k++) {
            const bool stale = (k % 2) == 1;
            if (!stale) {
                held = rig_raw(&r);
            }
            axis_sample_stale(&r.ax, (marked != 0) && stale);
            rig_step_raw(&r, &held);
        }
        if (marked != 0) {
            assert_int_equal(r.ax.faults, AXIS_FAULT_NONE);
            assert_int_equal(r.ax.state, AXIS_STATE_MOVING);
        } else {
            assert_int_equal(r.ax.faults, AXIS_FAULT_ENC_EMF);
        }
    }
    /* A frozen encoder is still found once the samples are fresh again. */
    rig_t r;
    rig_init(&r, AXIS_KIND_DRV);
    axis_sample_stale(&r.ax, true);
    const uint32_t n = run_frozen_encoder(&r, 5000u);
    assert_int_equal(r.ax.faults, AXIS_FAULT_ENC_EMF);
    assert_int_equal(n, r.ax.lim.emf);
}

static void test_axis_full_scale_voltage_flags_only_an_encoder_slower_than_its_bound(void **s)
{
    (void)s;
    for (int sign = -1; sign <= 1; sign += 2) {
        axis_t ax;
        axis_init(&ax, AXIS_KIND_DRV, NULL);
        axis_enable(&ax, true);
        axis_out_t out;
        /* Bridge off, the voltage at full scale: the wheel turns at least
         * 32.767 V / 30 V per rad/s = 1.09 rad/s. An encoder at 1.5 rad/s the
         * same way is plausible: no fault however long. */
        const int16_t rail = (sign > 0) ? (int16_t)32767 : (int16_t)-32768;
        const int32_t per_step = sign * 489; /* 1.5 rad/s at 2048 counts x 1000 */
        axis_raw_t raw = { 1000u, 0u, 0, 0, rail };
        for (int k = 0; k < 200; k++) {
            axis_step_at(&ax, &raw, 20.0f, &out);
            raw.enc_counts = (uint16_t)((int32_t)raw.enc_counts + per_step);
        }
        assert_int_equal(ax.faults, AXIS_FAULT_NONE);
        /* The same voltage with a stopped encoder is proof of a fault. */
        uint32_t n = 0u;
        while ((ax.faults == AXIS_FAULT_NONE) && (n < 1000u)) {
            axis_step_at(&ax, &raw, 20.0f, &out);
            n++;
        }
        assert_int_equal(ax.faults, AXIS_FAULT_ENC_EMF);
        assert_true(n <= ax.lim.emf + 1u); /* + the one step the held rate needs */
    }
}

static void test_axis_following_error_latches_after_its_time(void **s)
{
    (void)s;
    axis_params_t p;
    axis_params_default(AXIS_KIND_STR, &p);
    p.stall_time_s = 60.0f;
    p.fe_limit_rad = 0.02f;
    p.fe_time_s = 0.2f;
    axis_t ax;
    axis_init(&ax, AXIS_KIND_STR, &p);
    axis_enable(&ax, true);
    axis_raw_t raw = { 0u, 2048u, 0, 0, 0 }; /* pot stuck at 0 rad */
    axis_out_t out;
    axis_step_at(&ax, &raw, 20.0f, &out);
    axis_cmd_t c = pos_cmd(1.0f);
    assert_int_equal(axis_command(&ax, &c), AXIS_CMD_ACCEPTED);
    uint32_t n = 0u, beyond = 0u;
    while (ax.faults == AXIS_FAULT_NONE && n < 20000u) {
        axis_step_at(&ax, &raw, 20.0f, &out);
        if (ax.faults == AXIS_FAULT_NONE) {
            beyond = (planner_pos_rad(&ax.pl) > 0.02f) ? beyond + 1u : 0u;
        }
        n++;
    }
    assert_int_equal(ax.faults, AXIS_FAULT_FOLLOWING);
    assert_int_equal(beyond + 1u, ax.lim.fe);
    assert_false(out.enable);
}

static void test_axis_encoder_jumps_and_overspeed_latch_when_persistent(void **s)
{
    (void)s;
    axis_t ax;
    axis_init(&ax, AXIS_KIND_DRV, NULL);
    axis_enable(&ax, true);
    axis_raw_t raw = { 0u, 0u, 0, 0, 0 };
    axis_out_t out;
    axis_step_at(&ax, &raw, 20.0f, &out);
    for (uint32_t k = 0; k < ax.lim.sensor; k++) {
        raw.enc_counts = (uint16_t)(raw.enc_counts + 20000u); /* garbage each step */
        axis_step_at(&ax, &raw, 20.0f, &out);
    }
    assert_true(fault_any(ax.faults, AXIS_FAULT_SENSOR_JUMP));
    axis_t str;
    axis_init(&str, AXIS_KIND_STR, NULL);
    axis_enable(&str, true);
    axis_raw_t fast = { 0u, 2048u, 30000, 0, 0 }; /* 3 rad/s joint */
    for (uint32_t k = 0; k < str.lim.sensor; k++) {
        axis_step_at(&str, &fast, 20.0f, &out);
    }
    assert_int_equal(str.faults, AXIS_FAULT_OVERSPEED);
}

static void test_axis_corrupted_state_goes_to_internal_fault(void **s)
{
    (void)s;
    axis_t ax;
    axis_init(&ax, AXIS_KIND_STR, NULL);
    axis_enable(&ax, true);
    ax.state = (axis_state_t)77;
    axis_raw_t raw = { 0u, 2048u, 0, 0, 0 };
    axis_out_t out;
    axis_step_at(&ax, &raw, 20.0f, &out);
    assert_int_equal(ax.state, AXIS_STATE_FAULT);
    assert_true(fault_any(ax.faults, AXIS_FAULT_INTERNAL));
    assert_false(out.enable);
}

/* -------------------------------------------------------- controlled stop */

static void test_axis_controlled_stop_ramps_drv_rate_at_configured_decel(void **s)
{
    (void)s;
    rig_t r;
    rig_init(&r, AXIS_KIND_DRV);
    rig_run(&r, 2);
    axis_cmd_t c = rate_cmd(0.24f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    rig_run(&r, 2000);
    assert_true(fabs(motor_model_joint_radps(&r.m) - 0.24) < 0.005);
    axis_request_stop(&r.ax); /* the node's command-timeout hook */
    assert_int_equal(r.ax.state, AXIS_STATE_STOPPING);
    assert_int_equal(tm_of(&r.ax).stops, 1u);
    axis_request_stop(&r.ax); /* a second request changes nothing */
    assert_int_equal(tm_of(&r.ax).stops, 1u);
    const float dv = r.ax.p.stop_decel_radps2 * ADE_STEP_S;
    float prev = planner_rate_radps(&r.ax.pl);
    uint32_t n = 0u;
    while (planner_rate_radps(&r.ax.pl) > 0.0f && n < 10000u) {
        rig_run(&r, 1);
        float now = planner_rate_radps(&r.ax.pl);
        if (now > 0.0f) {
            assert_float_equal(prev - now, dv, 1e-6f);
        }
        prev = now;
        n++;
    }
    uint32_t expect = (uint32_t)lroundf(0.24f / dv);
    assert_in_range(n, expect, expect + 1u);
    print_message("DRV controlled stop from 0.24 rad/s at %.2f rad/s^2: %u steps (%.3f s)\n",
                  r.ax.p.stop_decel_radps2, n, (double)n * DT_S);
    rig_run(&r, 500);
    assert_int_equal(r.ax.state, AXIS_STATE_IDLE);
    assert_false(r.out.enable);
    assert_int_equal(r.ax.faults, AXIS_FAULT_NONE);
}

/* Steps a DRV stop takes to end after its ramp while the wheel creeps 2
 * counts per step (0.006 rad/s > rest_rate: never "at rest"); the hold bound
 * is stop_hold_settles x settle_s (parameter 57). */
static uint32_t creeping_stop_steps(uint8_t stop_hold_settles, uint32_t *hold)
{
    rig_t r;
    axis_params_t p;
    axis_params_default(AXIS_KIND_DRV, &p);
    p.stop_hold_settles = stop_hold_settles;
    rig_init_p(&r, AXIS_KIND_DRV, &p);
    rig_run(&r, 2);
    axis_cmd_t c = rate_cmd(0.24f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    rig_run(&r, 2000);
    axis_request_stop(&r.ax);
    while (!planner_done(&r.ax.pl)) {
        rig_run(&r, 1);
    }
    axis_raw_t raw = rig_raw(&r);
    *hold = (uint32_t)stop_hold_settles * r.ax.lim.settle;
    uint32_t n = 0u;
    while (r.ax.state == AXIS_STATE_STOPPING && n < 10u * *hold) {
        raw.enc_counts = (uint16_t)(raw.enc_counts + 2u);
        rig_step_raw(&r, &raw);
        n++;
    }
    assert_int_equal(r.ax.state, AXIS_STATE_IDLE);
    assert_false(r.out.enable);
    assert_int_equal(r.out.current_ma, 0u);
    assert_int_equal(r.ax.faults, AXIS_FAULT_NONE);
    return n;
}

static void test_axis_controlled_stop_of_a_creeping_axis_ends_after_its_hold_time(void **s)
{
    (void)s;
    axis_params_t p;
    axis_params_default(AXIS_KIND_STR, &p);
    assert_int_equal(p.stop_hold_settles, 2); /* the constant it replaced */
    uint32_t hold = 0u;
    uint32_t n = creeping_stop_steps(2U, &hold);
    assert_in_range(n, hold - 2u, hold);
    n = creeping_stop_steps(5U, &hold);
    assert_in_range(n, hold - 2u, hold);
    /* a bound of 0 settle times, or above 100, is refused */
    p.stop_hold_settles = 0U;
    assert_int_equal(axis_params_validate(AXIS_KIND_STR, &p), AXIS_PARAM_STOP_HOLD);
    p.stop_hold_settles = 101U;
    assert_int_equal(axis_params_validate(AXIS_KIND_STR, &p), AXIS_PARAM_STOP_HOLD);
}

static void test_axis_controlled_stop_holds_str_where_it_can_stop(void **s)
{
    (void)s;
    rig_t r;
    rig_init(&r, AXIS_KIND_STR);
    rig_run(&r, 2);
    axis_cmd_t c = pos_cmd(1.5f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    rig_run(&r, 2000);
    float v = planner_rate_radps(&r.ax.pl);
    float x = planner_pos_rad(&r.ax.pl);
    c.mode = AXIS_MODE_STOP;
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    assert_int_equal(r.ax.state, AXIS_STATE_STOPPING);
    float a = fmaxf(r.ax.p.stop_decel_radps2, r.ax.p.accel_default_radps2);
    float stop_at = x + v * v / (2.0f * a);
    rig_run(&r, 4000);
    assert_int_equal(r.ax.state, AXIS_STATE_IDLE);
    assert_float_equal(planner_pos_rad(&r.ax.pl), stop_at, 0.01f);
    assert_true(fabs(motor_model_joint_rad(&r.m) - stop_at) < 0.01);
    assert_true(motor_model_joint_rad(&r.m) < 1.4);
}

static void test_axis_str_stop_brakes_at_least_as_hard_as_the_move_did(void **s)
{
    (void)s;
    rig_t r;
    rig_init(&r, AXIS_KIND_STR);
    rig_run(&r, 2);
    axis_cmd_t c = pos_cmd(1.5f);
    c.accel_limit_radps2 = 0.8f; /* above stop_decel 0.3 */
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    rig_run(&r, 1500);
    float v = planner_rate_radps(&r.ax.pl);
    float x = planner_pos_rad(&r.ax.pl);
    axis_request_stop(&r.ax);
    assert_float_equal(r.ax.pl.accel_max_radps2, 0.8f, 0.0f);
    rig_run(&r, 4000);
    assert_int_equal(r.ax.state, AXIS_STATE_IDLE);
    assert_float_equal(planner_pos_rad(&r.ax.pl), x + v * v / (2.0f * 0.8f), 0.01f);
}

static void test_axis_stop_at_rest_or_disabled_changes_nothing(void **s)
{
    (void)s;
    axis_t ax;
    axis_init(&ax, AXIS_KIND_DRV, NULL);
    axis_request_stop(&ax);
    assert_int_equal(ax.state, AXIS_STATE_DISABLED);
    axis_cmd_t c = { AXIS_MODE_STOP, 0.0f, 0.0f, 0.0f };
    assert_int_equal(axis_command(&ax, &c), AXIS_CMD_REJECTED_DISABLED);
    axis_enable(&ax, true);
    assert_int_equal(axis_command(&ax, &c), AXIS_CMD_ACCEPTED);
    assert_int_equal(ax.state, AXIS_STATE_IDLE);
    axis_request_stop(&ax);
    assert_int_equal(ax.state, AXIS_STATE_IDLE);
    assert_int_equal(tm_of(&ax).stops, 0u);
}

static void test_axis_disable_while_moving_switches_the_bridge_off_at_once(void **s)
{
    (void)s;
    rig_t r;
    rig_init(&r, AXIS_KIND_DRV);
    rig_run(&r, 2);
    axis_cmd_t c = rate_cmd(0.2f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    rig_run(&r, 500);
    assert_true(r.out.enable);
    axis_enable(&r.ax, false);
    rig_run(&r, 1);
    assert_false(r.out.enable);
    assert_int_equal(r.out.current_ma, 0u);
    assert_int_equal(r.ax.state, AXIS_STATE_DISABLED);
}

/* -------------------------------------------------------------- telemetry */

static void test_axis_telemetry_reports_measurement_reference_and_error(void **s)
{
    (void)s;
    rig_t r;
    rig_init(&r, AXIS_KIND_DRV);
    rig_run(&r, 2);
    axis_cmd_t c = rate_cmd(0.24f);
    assert_int_equal(axis_command(&r.ax, &c), AXIS_CMD_ACCEPTED);
    rig_run(&r, 999);
    axis_raw_t raw = rig_raw(&r);
    rig_step_raw(&r, &raw);
    axis_tm_t tm = tm_of(&r.ax);
    assert_int_equal(tm.state, AXIS_STATE_MOVING);
    assert_true(tm.enabled);
    assert_float_equal(tm.ref_rate_radps, 0.24f, 1e-6f);
    assert_float_equal(tm.rate_radps, 0.24f, 0.01f);
    /* The measurement is the encoder read before the plant's last step. */
    assert_float_equal(tm.pos_rad, (float)motor_model_joint_rad(&r.m), 0.24f * ADE_STEP_S + 1e-5f);
    assert_float_equal(tm.ref_pos_rad - tm.pos_rad, tm.pos_err_rad, 1e-6f);
    assert_float_equal(tm.current_a, (float)raw.current_ma * 1e-3f, 1e-6f);
    assert_float_equal(tm.cmd_current_a, r.out.current_a, 0.0f);
    assert_int_equal(tm.faults, AXIS_FAULT_NONE);
    assert_int_equal(tm.config_error, AXIS_PARAM_OK);
    /* DRV reference position = integral of the reference rate: after the ramp
     * (0.48 s) and 0.52 s of cruise, 0.24*0.24 + 0.24*0.52 rad. */
    assert_float_equal(tm.ref_pos_rad, 0.24f * 0.24f + 0.24f * 0.52f, 0.002f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_axis_defaults_are_valid_and_unknown_kind_is_reported),
        cmocka_unit_test(test_axis_params_validate_names_each_out_of_range_field),
        cmocka_unit_test(test_axis_params_bound_keeps_valid_sets_and_clamps_out_of_range_fields),
        cmocka_unit_test(test_axis_temperature_lookup_interpolates_and_clamps),
        cmocka_unit_test(test_axis_bad_params_latch_config_fault_until_a_valid_set),
        cmocka_unit_test(test_axis_set_params_is_refused_while_moving),
        cmocka_unit_test(test_axis_is_disabled_until_enabled_and_rejects_commands),
        cmocka_unit_test(test_axis_command_validation_rejects_bad_modes_targets_and_limits),
        cmocka_unit_test(test_axis_command_at_rest_is_a_hard_reset_with_kick_armed),
        cmocka_unit_test(test_axis_command_in_motion_same_direction_is_a_soft_reset),
        cmocka_unit_test(test_axis_command_reversing_direction_is_a_hard_reset),
        cmocka_unit_test(test_axis_drv_reversal_is_hard_and_slowing_down_is_soft),
        cmocka_unit_test(test_axis_zero_length_command_settles_to_idle_without_kick),
        cmocka_unit_test(test_axis_hold_mode_holds_where_the_axis_is_when_enabled),
        cmocka_unit_test(test_axis_idle_hold_mode_keeps_the_bridge_on),
        cmocka_unit_test(test_axis_fault_latch_holds_until_explicit_reset),
        cmocka_unit_test(test_fault_persist_latches_after_its_limit_and_never_wraps),
        cmocka_unit_test(test_axis_zero_persistence_time_latches_on_the_first_bad_sample),
        cmocka_unit_test(test_axis_isolated_bad_samples_are_counted_not_latched),
        cmocka_unit_test(test_axis_overcurrent_latches_after_its_time),
        cmocka_unit_test(test_axis_stall_latches_with_current_at_limit_and_no_motion),
        cmocka_unit_test(test_axis_frozen_encoder_of_a_turning_motor_latches_enc_emf_not_stall),
        cmocka_unit_test(test_axis_frozen_encoder_with_the_emf_monitor_off_runs_away_until_the_stall_monitor),
        cmocka_unit_test(test_axis_full_scale_voltage_flags_only_an_encoder_slower_than_its_bound),
        cmocka_unit_test(test_axis_stale_samples_hold_the_emf_check),
        cmocka_unit_test(test_axis_following_error_latches_after_its_time),
        cmocka_unit_test(test_axis_encoder_jumps_and_overspeed_latch_when_persistent),
        cmocka_unit_test(test_axis_corrupted_state_goes_to_internal_fault),
        cmocka_unit_test(test_axis_controlled_stop_ramps_drv_rate_at_configured_decel),
        cmocka_unit_test(test_axis_controlled_stop_of_a_creeping_axis_ends_after_its_hold_time),
        cmocka_unit_test(test_axis_controlled_stop_holds_str_where_it_can_stop),
        cmocka_unit_test(test_axis_str_stop_brakes_at_least_as_hard_as_the_move_did),
        cmocka_unit_test(test_axis_stop_at_rest_or_disabled_changes_nothing),
        cmocka_unit_test(test_axis_disable_while_moving_switches_the_bridge_off_at_once),
        cmocka_unit_test(test_axis_telemetry_reports_measurement_reference_and_error),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
