/*
 * test_plant_soil_bed.c — the plant's single-wheel test bed rig
 * (plant_soil_bed.h) on its own, with a fixed motor command in place of the
 * ADE: the carriage holds the set slip against the wheel's rate, the wheel
 * sinks under the load and is turned by the motor model, the readings are
 * the rover plant's quantisation; bad configurations and commands are
 * refused. (The sweep with the ADE's drive axis in the loop is the
 * sil/scenarios/soil_bed runs of make test-soil.)
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "plant_soil_bed.h"

static const soil_model_t DRY_SAND = { "dry_sand_lll", 1.1, 990.0, 1528430.0, 1040.0, 28.0, 0.025 };

/* The ExoMars wheel and drive (sil/rovers/exomars.yaml). */
static plant_soil_bed_config_t config(double slip)
{
    plant_soil_bed_config_t c;
    memset(&c, 0, sizeof c);
    c.soil = DRY_SAND;
    c.wheel = (plant_soil_wheel_t){ 0.1425, 0.12, PLANT_SOIL_C1, PLANT_SOIL_C2 };
    c.drive.torque_constant_nm_per_a = 0.030;
    c.drive.current_limit_a = 1.5;
    c.drive.rotor_inertia_kgm2 = 1.0e-6;
    c.drive.gear_ratio = 1000.0;
    c.drive.efficiency = 0.70;
    c.drive.coulomb_friction_nm = 0.003;
    c.drive.viscous_friction_nms_per_rad = 2.0e-6;
    c.drive.detent_torque_nm = 0.006;
    c.drive.stiction_rate_radps = 2.0;
    c.drive.winding_resistance_ohm = 5.0;
    c.encoder_counts_per_rev = 2048U;
    c.wheel_kg = 3.0;
    c.wheel_inertia_kgm2 = 0.08;
    c.load_n = 185.0;
    c.slip = slip;
    c.step_s = 1e-3;
    return c;
}

static const plant_motor_cmd_t DRIVE = { 0.7, 1U, 1U }; /* 0.7 A forward */

static void run(plant_soil_bed_t *b, const plant_motor_cmd_t *cmd, int steps)
{
    for (int k = 0; k < steps; k++) {
        assert_int_equal(plant_soil_bed_step(b, cmd), PLANT_OK);
    }
}

static void carriage_holds_the_set_slip_against_the_wheel_rate(void **state)
{
    (void)state;
    const plant_soil_bed_config_t c = config(0.3);
    plant_soil_bed_t *b = NULL;
    assert_int_equal(plant_soil_bed_create(&b, &c, NULL, 0U), PLANT_OK);
    run(b, &DRIVE, 2000);
    plant_soil_bed_state_t s;
    plant_soil_bed_state(b, &s);
    assert_true(s.wheel_rate_radps > 0.05); /* the motor turns the wheel forward */
    assert_true(fabs(s.carriage_mps - 0.7 * 0.1425 * s.wheel_rate_radps) < 0.01 * s.carriage_mps + 1e-4);
    assert_true(fabs(s.slip - 0.3) < 0.01);
    assert_true(s.sinkage_m > 0.01 && s.sinkage_m < 0.1);
    assert_true(fabs(s.soil_normal_n - 185.0) < 5.0); /* the soil carries the load */
    assert_true(fabs(s.current_a - 0.7) < 1e-12);
    assert_true(fabs(s.time_s - 2.0) < 1e-9);
    plant_soil_bed_destroy(b);
}

static void bridge_off_leaves_the_wheel_held(void **state)
{
    (void)state;
    const plant_soil_bed_config_t c = config(0.2);
    plant_soil_bed_t *b = NULL;
    assert_int_equal(plant_soil_bed_create(&b, &c, NULL, 0U), PLANT_OK);
    const plant_motor_cmd_t off = { 0.0, 0U, 0U };
    run(b, &off, 500);
    plant_soil_bed_state_t s;
    plant_soil_bed_state(b, &s);
    assert_true(fabs(s.wheel_rate_radps) < 1e-3);
    assert_true(s.current_a == 0.0);
    plant_soil_bed_destroy(b);
}

static void readings_are_the_plants_quantisation(void **state)
{
    (void)state;
    const plant_soil_bed_config_t c = config(0.3);
    plant_soil_bed_t *b = NULL;
    assert_int_equal(plant_soil_bed_create(&b, &c, NULL, 0U), PLANT_OK);
    run(b, &DRIVE, 100);
    plant_soil_bed_state_t s;
    plant_soil_bed_sensors_t r;
    plant_soil_bed_state(b, &s);
    plant_soil_bed_sensors(b, &r);
    const double counts = floor(1000.0 * s.wheel_angle_rad * 2048.0 / (2.0 * M_PI));
    assert_int_equal(r.encoder_counts, (uint16_t)fmod(counts, 65536.0));
    assert_int_equal(r.current_ma, 700);
    /* R i + k_e N w, saturated to int16 mV as the rover plant's reading is (over 32.8 V above about 1 rad/s) */
    const double mv = fmin(32767.0, round(1000.0 * (5.0 * 0.7 + 0.030 * 1000.0 * s.wheel_rate_radps)));
    assert_int_equal(r.voltage_mv, (int16_t)mv);
    assert_int_equal(r.temperature_dc, 200);
    plant_soil_bed_destroy(b);
}

static void bad_configuration_is_refused(void **state)
{
    (void)state;
    plant_soil_bed_t *b = (plant_soil_bed_t *)&b;
    char err[256] = "";
    plant_soil_bed_config_t c = config(0.3);
    c.load_n = 0.0;
    assert_int_equal(plant_soil_bed_create(&b, &c, err, sizeof err), PLANT_EARG);
    assert_null(b);
    assert_non_null(strstr(err, "load"));
    c = config(0.97);
    assert_int_equal(plant_soil_bed_create(&b, &c, err, sizeof err), PLANT_EARG);
    c = config(0.3);
    c.soil.phi_deg = 95.0;
    assert_int_equal(plant_soil_bed_create(&b, &c, err, sizeof err), PLANT_EARG);
    c = config(0.3);
    c.encoder_counts_per_rev = 0U;
    assert_int_equal(plant_soil_bed_create(&b, &c, err, sizeof err), PLANT_EARG);
    assert_int_equal(plant_soil_bed_create(NULL, &c, err, sizeof err), PLANT_EARG);
    plant_soil_bed_destroy(NULL); /* a no-op */
}

static void bad_command_is_refused(void **state)
{
    (void)state;
    const plant_soil_bed_config_t c = config(0.3);
    plant_soil_bed_t *b = NULL;
    assert_int_equal(plant_soil_bed_create(&b, &c, NULL, 0U), PLANT_OK);
    const plant_motor_cmd_t neg = { -0.1, 1U, 1U };
    const plant_motor_cmd_t nan_cmd = { NAN, 1U, 1U };
    assert_int_equal(plant_soil_bed_step(b, &neg), PLANT_EARG);
    assert_int_equal(plant_soil_bed_step(b, &nan_cmd), PLANT_EARG);
    assert_int_equal(plant_soil_bed_step(b, NULL), PLANT_EARG);
    plant_soil_bed_state_t s;
    plant_soil_bed_state(b, &s);
    assert_true(s.time_s == 0.0); /* nothing simulated */
    plant_soil_bed_destroy(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(carriage_holds_the_set_slip_against_the_wheel_rate),
        cmocka_unit_test(bridge_off_leaves_the_wheel_held),
        cmocka_unit_test(readings_are_the_plants_quantisation),
        cmocka_unit_test(bad_configuration_is_refused),
        cmocka_unit_test(bad_command_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
