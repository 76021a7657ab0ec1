/*
 * test_closed_loop.c - both axis kinds through the full axis_step path (raw
 * sensor counts in, bus-format motor command out) against the DC motor +
 * gearbox + inertia + friction + detent model of motor_model.c.
 *
 * Load assumptions of these tests (motor_model.h for the rest, which are the
 * shared actuator numbers):
 *   DRV: J_load = 1.05 kg.m^2 (one sixth of a 310 kg rover at r = 0.1425 m,
 *        plus the wheel), rolling resistance 2.7 N.m at the wheel
 *        (52 kg * 3.711 m/s^2 * 0.1 * 0.1425 m).
 *   STR: J_load = 0.2 kg.m^2 (steering leg and wheel about the steering axis),
 *        1.0 N.m of scrub torque at the joint, hard stop at +-1.75 rad.
 * The plant is integrated at 50 sub-steps per control step.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "axis.h"
#include "axis_step_at.h"
#include "fw_config.h"
#include "motor_model.h"

#define SUBSTEPS 50
#define DT_S     ((double)ADE_STEP_S)
#define TEMP_C   20.0f

typedef struct {
    axis_t ax;
    motor_model_t m;
    axis_out_t out;
} rig_t;

static void rig_init(rig_t *r, axis_kind_t kind, const motor_model_params_t *mp, double q0)
{
    axis_init(&r->ax, kind, NULL);
    motor_model_init(&r->m, mp, q0);
    axis_enable(&r->ax, true);
}

static void rig_step(rig_t *r)
{
    axis_raw_t raw;
    raw.enc_counts = motor_model_encoder(&r->m);
    raw.pot_counts = motor_model_pot(&r->m);
    raw.rate_counts = motor_model_rate_counts(&r->m);
    raw.current_ma = motor_model_current_ma(&r->m);
    raw.voltage_mv = motor_model_voltage_mv(&r->m);
    axis_step_at(&r->ax, &raw, TEMP_C, &r->out);
    motor_model_step_bus(&r->m, DT_S, SUBSTEPS, r->out.current_ma, r->out.dir_positive, r->out.enable);
}

static void str_params(motor_model_params_t *mp)
{
    motor_model_params_str(mp);
    mp->j_load_kgm2 = 0.2;
    mp->load_coulomb_nm = 1.0;
}

static void drv_params(motor_model_params_t *mp)
{
    motor_model_params_drv(mp);
    mp->j_load_kgm2 = 1.05;
    mp->load_coulomb_nm = 2.7;
}

/* Runs an STR step from q0 to q0+h; reports overshoot and settling time. */
static void str_step_response(double q0, double h, uint32_t seed, double *overshoot_frac, double *settle_s,
                              double *final_err_frac, axis_state_t *final_state)
{
    motor_model_params_t mp;
    str_params(&mp);
    mp.seed = seed;
    rig_t r;
    rig_init(&r, AXIS_KIND_STR, &mp, q0);
    for (int k = 0; k < 20; k++) {
        rig_step(&r);
    }
    axis_cmd_t cmd = { AXIS_MODE_POSITION, (float)(q0 + h), 0.0f, 0.0f };
    assert_int_equal(axis_command(&r.ax, &cmd), AXIS_CMD_ACCEPTED);
    double target = q0 + h;
    double peak_beyond = 0.0;
    double last_out_s = 0.0;
    int n = (int)(8.0 / DT_S);
    for (int k = 0; k < n; k++) {
        rig_step(&r);
        double q = motor_model_joint_rad(&r.m);
        double beyond = (h > 0.0) ? (q - target) : (target - q);
        if (beyond > peak_beyond) {
            peak_beyond = beyond;
        }
        if (fabs(q - target) > 0.01 * fabs(h)) {
            last_out_s = (double)(k + 1) * DT_S;
        }
    }
    *overshoot_frac = peak_beyond / fabs(h);
    *settle_s = last_out_s;
    *final_err_frac = fabs(motor_model_joint_rad(&r.m) - target) / fabs(h);
    *final_state = r.ax.state;
}

static void test_str_step_of_pi_over_6_settles_within_1pct_with_overshoot_under_2pct(void **s)
{
    (void)s;
    const double h = M_PI / 6.0;
    planner_rtr_t rtr;
    /* Profile length of the planner's own limits, for the settling bound. */
    axis_params_t p;
    axis_params_default(AXIS_KIND_STR, &p);
    double t_profile = h / p.rate_default_radps + p.rate_default_radps / p.accel_default_radps2;
    const planner_rtr_args_t args = { (float)h, p.rate_default_radps, p.accel_default_radps2, 0.5f };
    assert_true(planner_rest_to_rest(&args, &rtr));
    double ov, ts, fe;
    axis_state_t st;
    str_step_response(0.0, h, 1u, &ov, &ts, &fe, &st);
    print_message("STR step pi/6: overshoot %.3f %%, settled (1 %%) at %.3f s "
                  "(profile %.3f s), final error %.3f %%\n",
                  ov * 100.0, ts, t_profile, fe * 100.0);
    assert_true(ov < 0.02);
    assert_true(fe < 0.01);
    assert_true(ts < t_profile + 1.0);
    assert_int_equal(st, AXIS_STATE_IDLE);
}

static void test_str_steps_in_both_directions_and_seeds_meet_the_same_bounds(void **s)
{
    (void)s;
    const double h = M_PI / 6.0;
    const double starts[4] = { 0.0, 0.5, -1.0, 1.1 };
    const double signs[4] = { 1.0, -1.0, 1.0, -1.0 };
    for (uint32_t i = 0; i < 4u; i++) {
        double ov, ts, fe;
        axis_state_t st;
        str_step_response(starts[i], signs[i] * h, 100u + i, &ov, &ts, &fe, &st);
        print_message("STR step from %.2f by %+.3f: overshoot %.3f %%, settle %.3f s\n", starts[i],
                      signs[i] * h, ov * 100.0, ts);
        assert_true(ov < 0.02);
        assert_true(fe < 0.01);
        assert_int_equal(st, AXIS_STATE_IDLE);
    }
}

static void test_drv_ramp_to_0p24_radps_has_steady_state_error_under_1pct(void **s)
{
    (void)s;
    motor_model_params_t mp;
    drv_params(&mp);
    rig_t r;
    rig_init(&r, AXIS_KIND_DRV, &mp, 0.0);
    for (int k = 0; k < 20; k++) {
        rig_step(&r);
    }
    const double target = 0.24;
    axis_cmd_t cmd = { AXIS_MODE_RATE, (float)target, 0.0f, 0.0f };
    assert_int_equal(axis_command(&r.ax, &cmd), AXIS_CMD_ACCEPTED);
    /* Ramp at the default 0.5 rad/s^2 takes 0.48 s; measure from 2 s to 4 s. */
    int n0 = (int)(2.0 / DT_S);
    int n1 = (int)(4.0 / DT_S);
    double q_start = 0.0;
    double worst_inst = 0.0;
    for (int k = 0; k < n1; k++) {
        rig_step(&r);
        if (k + 1 == n0) {
            q_start = motor_model_joint_rad(&r.m);
        }
        if (k + 1 > n0) {
            double e = fabs(motor_model_joint_radps(&r.m) - target);
            worst_inst = (e > worst_inst) ? e : worst_inst;
        }
    }
    double mean_rate = (motor_model_joint_rad(&r.m) - q_start) / ((double)(n1 - n0) * DT_S);
    double err = fabs(mean_rate - target) / target;
    print_message("DRV 0.24 rad/s: mean rate %.5f rad/s, steady-state error %.4f %%, "
                  "worst instantaneous deviation %.2f %%\n",
                  mean_rate, err * 100.0, worst_inst / target * 100.0);
    assert_true(err < 0.01);
    assert_true(worst_inst / target < 0.05);
    assert_int_equal(r.ax.state, AXIS_STATE_MOVING);
    assert_int_equal(r.ax.faults, AXIS_FAULT_NONE);
}

static void test_drv_controlled_stop_through_plant_ends_idle_with_bridge_off(void **s)
{
    (void)s;
    motor_model_params_t mp;
    drv_params(&mp);
    rig_t r;
    rig_init(&r, AXIS_KIND_DRV, &mp, 0.0);
    axis_cmd_t cmd = { AXIS_MODE_RATE, -0.24f, 0.0f, 0.0f };
    rig_step(&r);
    assert_int_equal(axis_command(&r.ax, &cmd), AXIS_CMD_ACCEPTED);
    for (int k = 0; k < (int)(1.5 / DT_S); k++) {
        rig_step(&r);
    }
    assert_true(motor_model_joint_radps(&r.m) < -0.2);
    axis_request_stop(&r.ax);
    assert_int_equal(r.ax.state, AXIS_STATE_STOPPING);
    for (int k = 0; k < (int)(1.5 / DT_S); k++) {
        rig_step(&r);
    }
    assert_int_equal(r.ax.state, AXIS_STATE_IDLE);
    assert_false(r.out.enable);
    assert_true(fabs(motor_model_joint_radps(&r.m)) < 1e-9);
    assert_int_equal(r.ax.faults, AXIS_FAULT_NONE);
}

static void test_str_reversal_in_motion_reaches_new_target_without_fault(void **s)
{
    (void)s;
    motor_model_params_t mp;
    str_params(&mp);
    rig_t r;
    rig_init(&r, AXIS_KIND_STR, &mp, 0.0);
    rig_step(&r);
    axis_cmd_t cmd = { AXIS_MODE_POSITION, 1.0f, 0.0f, 0.0f };
    assert_int_equal(axis_command(&r.ax, &cmd), AXIS_CMD_ACCEPTED);
    for (int k = 0; k < 1500; k++) {
        rig_step(&r);
    }
    cmd.target = -0.3f;
    assert_int_equal(axis_command(&r.ax, &cmd), AXIS_CMD_ACCEPTED);
    assert_int_equal(r.ax.last_reset, AXIS_RESET_HARD);
    for (int k = 0; k < (int)(8.0 / DT_S); k++) {
        rig_step(&r);
    }
    assert_int_equal(r.ax.state, AXIS_STATE_IDLE);
    assert_true(fabs(motor_model_joint_rad(&r.m) - (-0.3)) < 0.01 * 1.3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_str_step_of_pi_over_6_settles_within_1pct_with_overshoot_under_2pct),
        cmocka_unit_test(test_str_steps_in_both_directions_and_seeds_meet_the_same_bounds),
        cmocka_unit_test(test_drv_ramp_to_0p24_radps_has_steady_state_error_under_1pct),
        cmocka_unit_test(test_drv_controlled_stop_through_plant_ends_idle_with_bridge_off),
        cmocka_unit_test(test_str_reversal_in_motion_reaches_new_target_without_fault),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
