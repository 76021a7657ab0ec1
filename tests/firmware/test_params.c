/* Unit tests of firmware/core/params: the CAN parameter table. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>

#include "params.h"
#include "fw_config.h"

static void test_every_axis_identifier_reads_back_what_a_valid_write_stored(void **state)
{
    (void)state;
    for (int kind = 0; kind < 2; kind++) {
        axis_params_t p;
        axis_params_default((axis_kind_t)kind, &p);
        for (uint8_t pid = PARAM_ID_AXIS_FIRST; pid <= PARAM_ID_AXIS_LAST; pid++) {
            float v = -1.0f;
            assert_int_equal(params_read_axis(&p, pid, &v), TM_PARAM_OK);
            assert_non_null(params_name(pid));
            /* writing the current value back is always valid and changes nothing */
            axis_params_t before = p;
            assert_int_equal(params_write_axis((axis_kind_t)kind, &p, pid, v), TM_PARAM_OK);
            assert_memory_equal(&before, &p, sizeof p);
        }
    }
}

/* Identifiers are on the bus and in ground tools: 1 .. 56 keep the field they
 * were given, whatever the order of the rows in axis_param_table.h. */
static void test_identifiers_1_to_56_keep_their_names(void **state)
{
    (void)state;
    static const char *const names[56] = {
        "rate_default_radps",
        "rate_max_radps",
        "accel_default_radps2",
        "accel_max_radps2",
        "stop_decel_radps2",
        "pos_min_rad",
        "pos_max_rad",
        "kp_a_per_radps",
        "ki_a_per_rad",
        "kd_a_per_radps2",
        "w_rate",
        "w_pos_per_s",
        "rate_lpf_hz",
        "pos_lpf_hz",
        "integ_limit_a",
        "out_limit_a",
        "fb_w_rate",
        "fb_w_pos_per_s",
        "fb_deadband_radps",
        "kick_max_s",
        "kick_end_radps",
        "invert_output",
        "idle_bridge_off",
        "in_pos_window_rad",
        "rest_rate_radps",
        "settle_s",
        "fe_limit_rad",
        "fe_time_s",
        "stall_current_a",
        "stall_rate_radps",
        "stall_time_s",
        "oc_limit_a",
        "oc_time_s",
        "sensor_time_s",
        "overspeed_radps",
        "enc_jump_radps",
        "enc_counts_per_rev",
        "gear_ratio",
        "pot_zero_counts",
        "pot_rad_per_count",
        "pot_min_counts",
        "pot_max_counts",
        "rate_sensor_radps_per_count",
        "temp_c_0",
        "temp_c_1",
        "temp_c_2",
        "keepgoing_a_0",
        "keepgoing_a_1",
        "keepgoing_a_2",
        "kick_a_0",
        "kick_a_1",
        "kick_a_2",
        "winding_resistance_ohm",
        "back_emf_vs_per_rad",
        "emf_tol_radps",
        "emf_time_s",
    };
    for (uint8_t pid = 1U; pid <= 56U; pid++) {
        assert_string_equal(params_name(pid), names[pid - 1U]);
    }
    assert_int_equal(AXIS_PARAM_KP, 8);
    assert_int_equal(AXIS_PARAM_KICK_CURRENT, 50);
    assert_int_equal(AXIS_PARAM_EMF_TIME, 56);
    assert_true(PARAM_ID_AXIS_LAST >= 56U);
}

static void test_a_valid_gain_write_is_applied(void **state)
{
    (void)state;
    axis_params_t p;
    axis_params_default(AXIS_KIND_DRV, &p);
    const float kp = p.kp_a_per_radps * 1.5f;
    assert_int_equal(params_write_axis(AXIS_KIND_DRV, &p, (uint8_t)AXIS_PARAM_KP, kp), TM_PARAM_OK);
    assert_float_equal(p.kp_a_per_radps, kp, 0.0);
    float v;
    assert_int_equal(params_read_axis(&p, (uint8_t)AXIS_PARAM_KP, &v), TM_PARAM_OK);
    assert_float_equal(v, kp, 0.0);
    assert_string_equal(params_name((uint8_t)AXIS_PARAM_KP), "kp_a_per_radps");
}

static void test_out_of_range_writes_are_refused_and_change_nothing(void **state)
{
    (void)state;
    axis_params_t p;
    axis_params_default(AXIS_KIND_STR, &p);
    const axis_params_t before = p;
    assert_int_equal(params_write_axis(AXIS_KIND_STR, &p, (uint8_t)AXIS_PARAM_OUT_LIMIT, 100.0f),
                     TM_PARAM_OUT_OF_RANGE);
    assert_int_equal(params_write_axis(AXIS_KIND_STR, &p, (uint8_t)AXIS_PARAM_KP, NAN),
                     TM_PARAM_OUT_OF_RANGE);
    assert_int_equal(params_write_axis(AXIS_KIND_STR, &p, (uint8_t)AXIS_PARAM_KP, INFINITY),
                     TM_PARAM_OUT_OF_RANGE);
    assert_int_equal(params_write_axis(AXIS_KIND_STR, &p, (uint8_t)AXIS_PARAM_INVERT_OUTPUT, 0.5f),
                     TM_PARAM_OUT_OF_RANGE);
    assert_int_equal(params_write_axis(AXIS_KIND_STR, &p, (uint8_t)AXIS_PARAM_INVERT_OUTPUT, 300.0f),
                     TM_PARAM_OUT_OF_RANGE);
    assert_int_equal(params_write_axis(AXIS_KIND_STR, &p, (uint8_t)AXIS_PARAM_POT_MIN, -1.0f),
                     TM_PARAM_OUT_OF_RANGE);
    /* a relation: the default rate may not exceed the maximum rate */
    assert_int_equal(
        params_write_axis(AXIS_KIND_STR, &p, (uint8_t)AXIS_PARAM_RATE_DEFAULT, p.rate_max_radps * 2.0f),
        TM_PARAM_OUT_OF_RANGE);
    assert_memory_equal(&before, &p, sizeof p);
}

/* params_set_axis_field writes one field and leaves the set's validation to
 * its caller (the ADE validates once, in axis_set_params); what it refuses by
 * itself leaves the set unchanged. */
static void test_set_field_writes_without_validating_and_refuses_what_it_cannot_store(void **state)
{
    (void)state;
    axis_params_t p;
    axis_params_default(AXIS_KIND_STR, &p);
    const axis_params_t before = p;
    assert_int_equal(params_set_axis_field(&p, 99U, 1.0f), TM_PARAM_UNKNOWN_ID);
    assert_int_equal(params_set_axis_field(&p, (uint8_t)AXIS_PARAM_KP, NAN), TM_PARAM_OUT_OF_RANGE);
    assert_int_equal(params_set_axis_field(&p, (uint8_t)AXIS_PARAM_KP, -INFINITY), TM_PARAM_OUT_OF_RANGE);
    assert_int_equal(params_set_axis_field(&p, (uint8_t)AXIS_PARAM_INVERT_OUTPUT, 0.5f),
                     TM_PARAM_OUT_OF_RANGE);
    assert_memory_equal(&before, &p, sizeof p);
    /* out of its row's range, but stored: the set's validation refuses it */
    assert_int_equal(params_set_axis_field(&p, (uint8_t)AXIS_PARAM_OUT_LIMIT, 100.0f), TM_PARAM_OK);
    assert_true(p.out_limit_a == 100.0f);
    assert_int_not_equal(axis_params_validate(AXIS_KIND_STR, &p), AXIS_PARAM_OK);
    assert_int_equal(params_set_axis_field(&p, (uint8_t)AXIS_PARAM_INVERT_OUTPUT, 1.0f), TM_PARAM_OK);
    assert_int_equal(p.invert_output, 1);
}

static void test_integer_fields_take_whole_numbers(void **state)
{
    (void)state;
    axis_params_t p;
    axis_params_default(AXIS_KIND_STR, &p);
    assert_int_equal(params_write_axis(AXIS_KIND_STR, &p, (uint8_t)AXIS_PARAM_INVERT_OUTPUT, 1.0f),
                     TM_PARAM_OK);
    assert_int_equal(p.invert_output, 1);
    float v;
    params_read_axis(&p, (uint8_t)AXIS_PARAM_POT_MAX, &v);
    assert_float_equal(v, (float)p.pot_max_counts, 0.0);
}

static void test_back_emf_check_is_tunable_per_drive_axis_and_refused_on_steering(void **state)
{
    (void)state;
    axis_params_t d, st;
    axis_params_default(AXIS_KIND_DRV, &d);
    axis_params_default(AXIS_KIND_STR, &st);
    float v = -1.0f;
    assert_int_equal(params_read_axis(&d, PARAM_ID_EMF_FIRST + 2U, &v), TM_PARAM_OK);
    assert_float_equal(v, d.emf_tol_radps, 0.0);
    /* a drive axis may switch the check off (no voltage reading) ... */
    assert_int_equal(params_write_axis(AXIS_KIND_DRV, &d, PARAM_ID_EMF_FIRST + 2U, 0.0f), TM_PARAM_OK);
    assert_float_equal(d.emf_tol_radps, 0.0f, 0.0);
    /* ... a steering axis has no voltage reading to check against */
    const axis_params_t before = st;
    assert_int_equal(params_write_axis(AXIS_KIND_STR, &st, PARAM_ID_EMF_FIRST + 2U, 0.1f),
                     TM_PARAM_OUT_OF_RANGE);
    assert_memory_equal(&before, &st, sizeof st);
    /* the motor constants must stay physical */
    assert_int_equal(params_write_axis(AXIS_KIND_DRV, &d, PARAM_ID_EMF_FIRST, 0.0f), TM_PARAM_OUT_OF_RANGE);
    assert_int_equal(params_write_axis(AXIS_KIND_DRV, &d, PARAM_ID_EMF_FIRST + 1U, -0.03f),
                     TM_PARAM_OUT_OF_RANGE);
    assert_int_equal(params_write_axis(AXIS_KIND_DRV, &d, (uint8_t)AXIS_PARAM_EMF_TIME, 0.05f), TM_PARAM_OK);
    assert_float_equal(d.emf_time_s, 0.05f, 0.0);
}

static void test_unknown_identifiers_are_reported(void **state)
{
    (void)state;
    axis_params_t p;
    axis_params_default(AXIS_KIND_DRV, &p);
    float v;
    assert_int_equal(params_read_axis(&p, 0U, &v), TM_PARAM_UNKNOWN_ID);
    assert_int_equal(params_read_axis(&p, PARAM_ID_AXIS_LAST + 1U, &v), TM_PARAM_UNKNOWN_ID);
    assert_int_equal(params_write_axis(AXIS_KIND_DRV, &p, 0U, 1.0f), TM_PARAM_UNKNOWN_ID);
    assert_int_equal(params_write_axis(AXIS_KIND_DRV, &p, 120U, 1.0f), TM_PARAM_UNKNOWN_ID);
    assert_null(params_name(0U));
    assert_null(params_name(100U));
    assert_null(params_name(255U));
    node_params_t n;
    node_params_default(&n);
    assert_int_equal(params_read_node(&n, 199U, &v), TM_PARAM_UNKNOWN_ID);
    assert_int_equal(params_write_node(&n, 203U, 1.0f), TM_PARAM_UNKNOWN_ID);
}

static void test_node_parameters_validate_and_read_only_ones_refuse_writes(void **state)
{
    (void)state;
    node_params_t n;
    node_params_default(&n);
    assert_true(params_is_node(PARAM_ID_CMD_TIMEOUT));
    assert_false(params_is_node(PARAM_ID_AXIS_LAST));
    assert_int_equal(params_write_node(&n, PARAM_ID_CMD_TIMEOUT, 0.5f), TM_PARAM_OK);
    assert_float_equal(n.cmd_timeout_s, 0.5, 0.0);
    assert_int_equal(params_write_node(&n, PARAM_ID_HB_TIMEOUT, 0.4f), TM_PARAM_OK);
    assert_float_equal(n.hb_timeout_s, 0.4, 1e-7);
    assert_int_equal(params_write_node(&n, PARAM_ID_CMD_TIMEOUT, 0.0f), TM_PARAM_OUT_OF_RANGE);
    assert_int_equal(params_write_node(&n, PARAM_ID_HB_TIMEOUT, 20.0f), TM_PARAM_OUT_OF_RANGE);
    assert_int_equal(params_write_node(&n, PARAM_ID_HB_TIMEOUT, NAN), TM_PARAM_OUT_OF_RANGE);
    assert_int_equal(params_write_node(&n, PARAM_ID_E2E_MAX_DELTA, 3.0f), TM_PARAM_OK);
    assert_int_equal(n.e2e_max_delta, 3);
    assert_int_equal(params_write_node(&n, PARAM_ID_E2E_MAX_DELTA, 2.5f), TM_PARAM_OUT_OF_RANGE);
    assert_int_equal(params_write_node(&n, PARAM_ID_E2E_MAX_DELTA, 8.0f), TM_PARAM_OUT_OF_RANGE);
    assert_int_equal(params_write_node(&n, PARAM_ID_FW_VERSION, 1.0f), TM_PARAM_READ_ONLY);
    assert_int_equal(params_write_node(&n, PARAM_ID_STEP_HZ, 1.0f), TM_PARAM_READ_ONLY);
    float v;
    assert_int_equal(params_read_node(&n, PARAM_ID_STEP_HZ, &v), TM_PARAM_OK);
    assert_float_equal(v, (float)ADE_STEP_HZ, 0.0);
    assert_int_equal(params_read_node(&n, PARAM_ID_FW_VERSION, &v), TM_PARAM_OK);
    assert_int_equal(params_read_node(&n, PARAM_ID_CMD_TIMEOUT, &v), TM_PARAM_OK);
    assert_int_equal(params_read_node(&n, PARAM_ID_HB_TIMEOUT, &v), TM_PARAM_OK);
    assert_int_equal(params_read_node(&n, PARAM_ID_E2E_MAX_DELTA, &v), TM_PARAM_OK);
    assert_float_equal(v, 3.0, 0.0);
    assert_string_equal(params_name(PARAM_ID_CMD_TIMEOUT), "cmd_timeout_s");
    assert_string_equal(params_name(PARAM_ID_HB_TIMEOUT), "hb_timeout_s");
    assert_string_equal(params_name(PARAM_ID_E2E_MAX_DELTA), "e2e_max_delta");
    assert_string_equal(params_name(PARAM_ID_FW_VERSION), "fw_version");
    assert_string_equal(params_name(PARAM_ID_STEP_HZ), "step_hz");
    assert_string_equal(params_name(PARAM_ID_KICK + 2U), "kick_a_2");
    assert_string_equal(params_name(PARAM_ID_EMF_FIRST), "winding_resistance_ohm");
    assert_string_equal(params_name((uint8_t)AXIS_PARAM_EMF_TIME), "emf_time_s");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_axis_identifier_reads_back_what_a_valid_write_stored),
        cmocka_unit_test(test_identifiers_1_to_56_keep_their_names),
        cmocka_unit_test(test_a_valid_gain_write_is_applied),
        cmocka_unit_test(test_out_of_range_writes_are_refused_and_change_nothing),
        cmocka_unit_test(test_integer_fields_take_whole_numbers),
        cmocka_unit_test(test_back_emf_check_is_tunable_per_drive_axis_and_refused_on_steering),
        cmocka_unit_test(test_unknown_identifiers_are_reported),
        cmocka_unit_test(test_set_field_writes_without_validating_and_refuses_what_it_cannot_store),
        cmocka_unit_test(test_node_parameters_validate_and_read_only_ones_refuse_writes),
    };
    return cmocka_run_group_tests_name("params", tests, NULL, NULL);
}
