/* test_sensors.c - raw counts to joint values and plausibility flags. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "sensors.h"

#define DT       1.0e-3f
#define TWO_PI_D 6.283185307179586

static uint32_t rng_state;

static uint32_t rnd(void)
{
    uint32_t x = rng_state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    rng_state = x;
    return x;
}

/* The shared actuator numbers. */
static sensors_cal_t cal_default(void)
{
    sensors_cal_t c;
    c.enc_counts_per_rev = 2048.0f;
    c.gear_ratio = 1000.0f;
    c.pot_zero_counts = 2048.0f;
    c.pot_rad_per_count = 1.0f / 1024.0f;
    c.pot_min_counts = 16u;
    c.pot_max_counts = 4079u;
    c.rate_sensor_radps_per_count = 0.1f;
    c.enc_jump_radps = 10.0f;
    c.overspeed_radps = 3.0f;
    c.winding_resistance_ohm = 5.0f;
    c.emf_joint_radps_per_v = 1.0f / (0.030f * 1000.0f);
    return c;
}

static void test_sensors_enc_delta_is_signed_modular_difference(void **s)
{
    (void)s;
    assert_int_equal(sensors_enc_delta_counts(5u, 3u), 2);
    assert_int_equal(sensors_enc_delta_counts(3u, 5u), -2);
    assert_int_equal(sensors_enc_delta_counts(2u, 65530u), 8);
    assert_int_equal(sensors_enc_delta_counts(65530u, 2u), -8);
    assert_int_equal(sensors_enc_delta_counts(32767u, 0u), 32767);
    assert_int_equal(sensors_enc_delta_counts(32768u, 0u), -32768);
    rng_state = 3u;
    for (int i = 0; i < 10000; i++) {
        uint16_t prev = (uint16_t)rnd();
        int32_t d = (int32_t)(rnd() % 65535u) - 32767;
        uint16_t now = (uint16_t)((uint32_t)prev + (uint32_t)(d + 65536));
        assert_int_equal(sensors_enc_delta_counts(now, prev), d);
    }
}

static void test_sensors_enc_unwraps_across_the_counter_wrap_in_both_directions(void **s)
{
    (void)s;
    sensors_cal_t cal = cal_default();
    sensors_enc_t e;
    sensors_enc_reset(&e);
    sensors_meas_t m;
    /* Start just below the wrap and drive forward 3 full counter periods. */
    int64_t counts = 65000;
    sensors_enc_update(&e, &cal, (uint16_t)counts, DT, &m);
    assert_true(m.rate_radps == 0.0f && m.delta_rad == 0.0f);
    const int step = 300; /* counts per step, ~0.92 rad/s */
    for (int k = 0; k < 700; k++) {
        counts += step;
        sensors_enc_update(&e, &cal, (uint16_t)((uint64_t)counts & 0xFFFFu), DT, &m);
        assert_int_equal(m.flags, SENS_FLAG_NONE);
    }
    double expect = (double)(700 * step) * TWO_PI_D / (2048.0 * 1000.0);
    assert_float_equal(m.pos_rad, (float)expect, 1e-5f);
    for (int k = 0; k < 1400; k++) {
        counts -= step;
        sensors_enc_update(&e, &cal, (uint16_t)((uint64_t)counts & 0xFFFFu), DT, &m);
    }
    assert_float_equal(m.pos_rad, (float)(-expect), 1e-5f);
    assert_float_equal(m.rate_radps, (float)(-step * TWO_PI_D / 2048.0 / 1000.0 / 1e-3), 1e-5f);
}

static void test_sensors_enc_accumulates_over_many_chunks_without_wrapping(void **s)
{
    (void)s;
    sensors_cal_t cal = cal_default();
    sensors_enc_t e;
    sensors_enc_reset(&e);
    sensors_meas_t m;
    int64_t counts = 0;
    sensors_enc_update(&e, &cal, 0u, DT, &m);
    const int step = 800;            /* ~2.45 rad/s */
    for (int k = 0; k < 5000; k++) { /* 4.0e6 counts: several chunks */
        counts += step;
        sensors_enc_update(&e, &cal, (uint16_t)((uint64_t)counts & 0xFFFFu), DT, &m);
    }
    double k_rad = TWO_PI_D / (2048.0 * 1000.0);
    assert_true(e.chunks > 2);
    assert_float_equal(m.pos_rad, (float)((double)counts * k_rad), 1e-5f);
    for (int k = 0; k < 12000; k++) {
        counts -= step;
        sensors_enc_update(&e, &cal, (uint16_t)((uint64_t)counts & 0xFFFFu), DT, &m);
        assert_true(e.counts < SENSORS_ENC_CHUNK_COUNTS && e.counts > -SENSORS_ENC_CHUNK_COUNTS);
    }
    assert_true(e.chunks < -2);
    assert_float_equal(m.pos_rad, (float)((double)counts * k_rad), 1e-5f);
}

/* make prove (issue 19): an unbounded run in one direction must saturate the
 * chunk count, not overflow it (signed overflow is undefined behaviour). */
static void test_sensors_enc_chunks_saturate_at_both_ends_of_their_range(void **s)
{
    (void)s;
    sensors_cal_t cal = cal_default();
    sensors_enc_t e;
    sensors_meas_t m;
    sensors_enc_reset(&e);
    sensors_enc_update(&e, &cal, 0u, DT, &m);
    e.chunks = INT32_MAX;
    e.counts = SENSORS_ENC_CHUNK_COUNTS - 100;
    sensors_enc_update(&e, &cal, 800u, DT, &m);
    assert_int_equal(e.chunks, INT32_MAX);
    assert_int_equal(e.counts, SENSORS_ENC_CHUNK_COUNTS - 1);
    assert_true(isfinite(m.pos_rad) && (m.pos_rad > 0.0f));
    sensors_enc_reset(&e);
    sensors_enc_update(&e, &cal, 800u, DT, &m);
    e.chunks = INT32_MIN;
    e.counts = 100 - SENSORS_ENC_CHUNK_COUNTS;
    sensors_enc_update(&e, &cal, 0u, DT, &m);
    assert_int_equal(e.chunks, INT32_MIN);
    assert_int_equal(e.counts, 1 - SENSORS_ENC_CHUNK_COUNTS);
    assert_true(isfinite(m.pos_rad) && (m.pos_rad < 0.0f));
}

static void test_sensors_enc_rate_is_count_difference_per_rev_per_ratio_per_step(void **s)
{
    (void)s;
    sensors_cal_t cal = cal_default();
    rng_state = 77u;
    for (int i = 0; i < 2000; i++) {
        sensors_enc_t e;
        sensors_enc_reset(&e);
        sensors_meas_t m;
        uint16_t c0 = (uint16_t)rnd();
        int32_t d = (int32_t)(rnd() % 1601u) - 800; /* within +-2.5 rad/s */
        sensors_enc_update(&e, &cal, c0, DT, &m);
        sensors_enc_update(&e, &cal, (uint16_t)((uint32_t)c0 + (uint32_t)(d + 65536)), DT, &m);
        double rate = (double)d / 2048.0 / 1000.0 * TWO_PI_D / 1e-3;
        assert_float_equal(m.rate_radps, (float)rate, 1e-5f);
        assert_float_equal(m.delta_rad, (float)(rate * 1e-3), 1e-8f);
    }
    assert_float_equal(sensors_enc_rad_per_count(&cal), (float)(TWO_PI_D / 2048000.0), 1e-12f);
}

static void test_sensors_enc_jump_is_flagged_rejected_and_rebased(void **s)
{
    (void)s;
    sensors_cal_t cal = cal_default();
    sensors_enc_t e;
    sensors_enc_reset(&e);
    sensors_meas_t m;
    sensors_enc_update(&e, &cal, 1000u, DT, &m);
    sensors_enc_update(&e, &cal, 1100u, DT, &m);
    float pos = m.pos_rad;
    float rate = m.rate_radps;
    /* 20000 counts in one step is 61 rad/s: impossible, a glitch. */
    sensors_enc_update(&e, &cal, 21100u, DT, &m);
    assert_true((m.flags & SENS_FLAG_ENC_JUMP) != 0u);
    assert_true(m.pos_rad == pos);
    assert_true(m.rate_radps == rate);
    assert_true(m.delta_rad == 0.0f);
    /* Counting resumes from the new value, and the jump is flagged once. */
    sensors_enc_update(&e, &cal, 21200u, DT, &m);
    assert_int_equal(m.flags, SENS_FLAG_NONE);
    assert_float_equal(m.pos_rad, pos + 100.0f * sensors_enc_rad_per_count(&cal), 1e-7f);
}

static void test_sensors_enc_overspeed_is_flagged_but_used(void **s)
{
    (void)s;
    sensors_cal_t cal = cal_default();
    sensors_enc_t e;
    sensors_enc_reset(&e);
    sensors_meas_t m;
    sensors_enc_update(&e, &cal, 0u, DT, &m);
    /* 1500 counts/ms = 4.6 rad/s: above 3 rad/s plausible, below the 10 rad/s jump. */
    sensors_enc_update(&e, &cal, 1500u, DT, &m);
    assert_int_equal(m.flags, SENS_FLAG_OVERSPEED);
    assert_true(m.delta_rad > 0.0f);
}

static void test_sensors_pot_converts_with_calibration(void **s)
{
    (void)s;
    sensors_cal_t cal = cal_default();
    assert_true(sensors_pot_to_rad(2048u, &cal) == 0.0f);
    assert_float_equal(sensors_pot_to_rad(3072u, &cal), 1.0f, 1e-7f);
    assert_float_equal(sensors_pot_to_rad(1024u, &cal), -1.0f, 1e-7f);
    cal.pot_zero_counts = 2000.5f;
    cal.pot_rad_per_count = -0.001f; /* reversed pot */
    assert_float_equal(sensors_pot_to_rad(2100u, &cal), -0.0995f, 1e-6f);
    rng_state = 8u;
    cal = cal_default();
    for (int i = 0; i < 1000; i++) {
        uint16_t c = (uint16_t)(16u + rnd() % 4064u);
        assert_float_equal(sensors_pot_to_rad(c, &cal), ((float)c - 2048.0f) / 1024.0f, 1e-6f);
    }
}

static void test_sensors_pot_open_and_short_bands_are_flagged(void **s)
{
    (void)s;
    sensors_cal_t cal = cal_default();
    assert_int_equal(sensors_pot_check(0u, &cal), SENS_FLAG_POT_LOW);
    assert_int_equal(sensors_pot_check(15u, &cal), SENS_FLAG_POT_LOW);
    assert_int_equal(sensors_pot_check(16u, &cal), SENS_FLAG_NONE);
    assert_int_equal(sensors_pot_check(4079u, &cal), SENS_FLAG_NONE);
    assert_int_equal(sensors_pot_check(4080u, &cal), SENS_FLAG_POT_HIGH);
    assert_int_equal(sensors_pot_check(65535u, &cal), SENS_FLAG_POT_HIGH);
}

static void test_sensors_str_holds_last_valid_angle_while_pot_is_bad(void **s)
{
    (void)s;
    sensors_cal_t cal = cal_default();
    sensors_pot_t p;
    sensors_pot_reset(&p);
    sensors_meas_t m;
    sensors_str_update(&p, &cal, 2560u, 0, &m);
    assert_float_equal(m.pos_rad, 0.5f, 1e-7f);
    assert_true(m.delta_rad == 0.0f); /* first reading primes */
    sensors_str_update(&p, &cal, 2570u, 0, &m);
    assert_float_equal(m.delta_rad, 10.0f / 1024.0f, 1e-6f);
    sensors_str_update(&p, &cal, 4095u, 0, &m);
    assert_int_equal(m.flags, SENS_FLAG_POT_HIGH);
    assert_float_equal(m.pos_rad, 0.5f + 10.0f / 1024.0f, 1e-6f);
    assert_true(m.delta_rad == 0.0f);
    sensors_str_update(&p, &cal, 3u, 0, &m);
    assert_int_equal(m.flags, SENS_FLAG_POT_LOW);
    assert_float_equal(m.pos_rad, 0.5f + 10.0f / 1024.0f, 1e-6f);
}

static void test_sensors_str_rate_counts_convert_to_joint_rate(void **s)
{
    (void)s;
    sensors_cal_t cal = cal_default();
    /* 0.1 rad/s motor side per count, N = 1000: 1e-4 rad/s joint per count. */
    assert_float_equal(sensors_str_rate_to_radps(4000, &cal), 0.4f, 1e-6f);
    assert_float_equal(sensors_str_rate_to_radps(-1, &cal), -1.0e-4f, 1e-9f);
    sensors_pot_t p;
    sensors_pot_reset(&p);
    sensors_meas_t m;
    sensors_str_update(&p, &cal, 2048u, 4000, &m);
    assert_float_equal(m.rate_radps, 0.4f, 1e-6f);
    assert_int_equal(m.flags, SENS_FLAG_NONE);
    cal.overspeed_radps = 1.5f;
    sensors_str_update(&p, &cal, 2048u, 32767, &m);
    assert_int_equal(m.flags, SENS_FLAG_OVERSPEED);
    sensors_str_update(&p, &cal, 1u, -32768, &m);
    assert_int_equal(m.flags, SENS_FLAG_OVERSPEED | SENS_FLAG_POT_LOW);
}

static void test_sensors_current_and_temperature_scaling(void **s)
{
    (void)s;
    assert_float_equal(sensors_current_a(1500), 1.5f, 1e-6f);
    assert_float_equal(sensors_current_a(-250), -0.25f, 1e-6f);
    assert_float_equal(sensors_temp_c(-600), -60.0f, 1e-4f);
    assert_float_equal(sensors_temp_c(235), 23.5f, 1e-5f);
}

/* Back-EMF rate of a current-fed motor, joint side: (V - R*i) / (k_e * N). */
static void test_sensors_emf_rate_is_terminal_voltage_less_ir_over_ke_n(void **s)
{
    (void)s;
    const sensors_cal_t c = cal_default();
    /* A blocked motor at 1.5 A: V = R*i only, no motion. */
    assert_float_equal(sensors_emf_rate_radps(7500, 1.5f, &c), 0.0f, 1e-6f);
    /* 0.24 rad/s at the wheel = 240 rad/s at the motor = 7.2 V, plus 0.5 A x 5 ohm. */
    assert_float_equal(sensors_emf_rate_radps(9700, 0.5f, &c), 0.24f, 1e-5f);
    /* Back-driven with the bridge off: no current, the voltage is the back-EMF. */
    assert_float_equal(sensors_emf_rate_radps(-3000, 0.0f, &c), -0.1f, 1e-6f);
    /* Regenerating: negative current against a positive rate. */
    assert_float_equal(sensors_emf_rate_radps(2000, -1.0f, &c), 0.2333333f, 1e-5f);
    /* Every int16 reading gives a finite rate (the rails included). */
    assert_true(isfinite(sensors_emf_rate_radps(SENSORS_VOLTAGE_RAIL_HIGH_MV, -32.768f, &c)));
    assert_true(isfinite(sensors_emf_rate_radps(SENSORS_VOLTAGE_RAIL_LOW_MV, 32.767f, &c)));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sensors_enc_delta_is_signed_modular_difference),
        cmocka_unit_test(test_sensors_enc_unwraps_across_the_counter_wrap_in_both_directions),
        cmocka_unit_test(test_sensors_enc_accumulates_over_many_chunks_without_wrapping),
        cmocka_unit_test(test_sensors_enc_chunks_saturate_at_both_ends_of_their_range),
        cmocka_unit_test(test_sensors_enc_rate_is_count_difference_per_rev_per_ratio_per_step),
        cmocka_unit_test(test_sensors_enc_jump_is_flagged_rejected_and_rebased),
        cmocka_unit_test(test_sensors_enc_overspeed_is_flagged_but_used),
        cmocka_unit_test(test_sensors_pot_converts_with_calibration),
        cmocka_unit_test(test_sensors_pot_open_and_short_bands_are_flagged),
        cmocka_unit_test(test_sensors_str_holds_last_valid_angle_while_pot_is_bad),
        cmocka_unit_test(test_sensors_str_rate_counts_convert_to_joint_rate),
        cmocka_unit_test(test_sensors_current_and_temperature_scaling),
        cmocka_unit_test(test_sensors_emf_rate_is_terminal_voltage_less_ir_over_ke_n),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
