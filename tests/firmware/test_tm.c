/* Unit tests of firmware/core/tm: telemetry frames decode back to what was packed. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <cmocka.h>

#include "tm.h"
#include "flight.h"

static void test_axis_telemetry_round_trips_through_the_dbc_layout(void **state)
{
    (void)state;
    tm_axis_t tm = { 0.5236f, -0.2400f, 0.75f, 2U, 2U, 0x05U, true };
    ade_can_frame_t f;
    tm_pack_axis(ADE_SIDE_L, 3U, &tm, &f);
    assert_int_equal(f.id, FLIGHT_TM_STR_FL_FRAME_ID);
    assert_int_equal(f.len, 8);
    struct flight_tm_str_fl_t m;
    assert_int_equal(flight_tm_str_fl_unpack(&m, f.data, f.len), 0);
    assert_float_equal(flight_tm_str_fl_position_decode(m.position), 0.5236, 1.5e-4);
    assert_float_equal(flight_tm_str_fl_rate_decode(m.rate), -0.24, 1.5e-4);
    assert_float_equal(flight_tm_str_fl_current_decode(m.current), 0.75, 1.5e-3);
    assert_int_equal(m.state, 2);
    assert_int_equal(m.reset_kind, 2);
    assert_int_equal(m.faults, 5);
    assert_int_equal(m.timeout_stop, 1);
}

static void test_every_axis_of_both_sides_gets_its_own_identifier(void **state)
{
    (void)state;
    tm_axis_t tm = { 0 };
    for (uint8_t side = 0; side < 2; side++) {
        for (uint8_t axis = 0; axis < 6; axis++) {
            ade_can_frame_t f;
            tm_pack_axis((ade_side_t)side, axis, &tm, &f);
            assert_int_equal(f.id, 0x200u + 0x10u * side + axis);
            assert_int_equal(f.len, 8);
        }
    }
}

static void test_axis_index_out_of_range_gives_an_empty_frame(void **state)
{
    (void)state;
    tm_axis_t tm = { 0 };
    ade_can_frame_t f;
    tm_pack_axis(ADE_SIDE_R, 6U, &tm, &f);
    assert_int_equal(f.len, 0);
}

static void test_values_beyond_the_signal_range_saturate_and_nan_is_zero(void **state)
{
    (void)state;
    tm_axis_t tm = { 100.0f, -100.0f, NAN, 99U, 9U, 0U, false };
    ade_can_frame_t f;
    tm_pack_axis(ADE_SIDE_R, 4U, &tm, &f);
    struct flight_tm_str_mr_t m;
    assert_int_equal(flight_tm_str_mr_unpack(&m, f.data, f.len), 0);
    assert_int_equal(m.position, 32767);
    assert_int_equal(m.rate, -32767);
    assert_int_equal(m.current, 0);
    assert_int_equal(m.state, 15);
    assert_int_equal(m.reset_kind, 3);
}

/* make prove (issue 19): no infinity may reach a float-to-integer conversion
 * of an encoder; an infinite value is sent as 0, like a NaN. */
static void test_infinite_values_are_sent_as_zero_on_every_axis(void **state)
{
    (void)state;
    for (uint8_t axis = 0U; axis < ADE_AXES; axis++) {
        tm_axis_t tm = { INFINITY, -INFINITY, INFINITY, 0U, 0U, 0U, false };
        ade_can_frame_t f;
        tm_pack_axis(ADE_SIDE_L, axis, &tm, &f);
        assert_int_equal(f.len, 8);
        /* position, rate and current are bytes 2..7 of every TM_* message */
        for (uint32_t b = 2U; b < 8U; b++) {
            assert_int_equal(f.data[b], 0);
        }
    }
    assert_float_equal(tm_wrap_pi(INFINITY), 0.0, 0.0);
    assert_float_equal(tm_wrap_pi(-INFINITY), 0.0, 0.0);
}

static void test_drive_wheel_angle_is_sent_wrapped_into_plus_minus_pi(void **state)
{
    (void)state;
    tm_axis_t tm = { 10.0f, 0.0f, 0.0f, 0U, 0U, 0U, false };
    ade_can_frame_t f;
    tm_pack_axis(ADE_SIDE_L, 0U, &tm, &f);
    struct flight_tm_drv_fl_t m;
    flight_tm_drv_fl_unpack(&m, f.data, f.len);
    assert_float_equal(flight_tm_drv_fl_position_decode(m.position), 10.0 - 4.0 * M_PI, 2e-4);
    for (int k = -50; k <= 50; k++) {
        float a = tm_wrap_pi((float)k * 0.37f);
        assert_true(a >= -3.1416f && a < 3.1416f);
        float d = fmodf((float)k * 0.37f - a, 6.2831853f);
        assert_true(fabsf(d) < 1e-3f || fabsf(fabsf(d) - 6.2831853f) < 1e-3f);
    }
    assert_float_equal(tm_wrap_pi(NAN), 0.0, 0.0);
}

static void test_status_and_errors_frames_carry_saturated_counters(void **state)
{
    (void)state;
    tm_status_t st = { TM_NODE_OPERATIONAL, true, 0x3F, 0x21, 70000U, 123U, 17U };
    ade_can_frame_t f;
    tm_pack_status(ADE_SIDE_R, &st, &f);
    assert_int_equal(f.id, FLIGHT_ADE_STATUS_R_FRAME_ID);
    struct flight_ade_status_r_t s;
    flight_ade_status_r_unpack(&s, f.data, f.len);
    assert_int_equal(s.node_state, TM_NODE_OPERATIONAL);
    assert_int_equal(s.heartbeat_ok, 1);
    assert_int_equal(s.axis_enabled, 0x3F);
    assert_int_equal(s.axis_fault, 0x21);
    assert_int_equal(s.overruns, 65535);
    assert_int_equal(s.worst_step_us, 123);
    assert_int_equal(s.alive, 1);
    tm_pack_status(ADE_SIDE_L, &st, &f);
    assert_int_equal(f.id, FLIGHT_ADE_STATUS_L_FRAME_ID);

    cmd_counters_t c = { 1, 2, 3, 4, 5, 6, 7, 300, 9 };
    tm_pack_errors(ADE_SIDE_L, &c, &f);
    assert_int_equal(f.id, FLIGHT_ADE_ERRORS_L_FRAME_ID);
    struct flight_ade_errors_l_t e;
    flight_ade_errors_l_unpack(&e, f.data, f.len);
    assert_int_equal(e.crc_errors, 1);
    assert_int_equal(e.counter_repeats, 2);
    assert_int_equal(e.counter_jumps, 3);
    assert_int_equal(e.length_errors, 4);
    assert_int_equal(e.range_errors, 5);
    assert_int_equal(e.mode_errors, 6);
    assert_int_equal(e.unknown_ids, 7);
    assert_int_equal(e.timeouts, 255);
    tm_pack_errors(ADE_SIDE_R, &c, &f);
    assert_int_equal(f.id, FLIGHT_ADE_ERRORS_R_FRAME_ID);
}

static void test_parameter_response_carries_id_status_axis_and_value(void **state)
{
    (void)state;
    ade_can_frame_t f;
    tm_pack_param_rsp(ADE_SIDE_L, 42U, TM_PARAM_OUT_OF_RANGE, 2U, 1.25f, &f);
    assert_int_equal(f.id, FLIGHT_PARAM_RSP_L_FRAME_ID);
    struct flight_param_rsp_l_t m;
    flight_param_rsp_l_unpack(&m, f.data, f.len);
    assert_int_equal(m.param_id, 42);
    assert_int_equal(m.status, TM_PARAM_OUT_OF_RANGE);
    assert_int_equal(m.axis, 2);
    assert_float_equal(m.value, 1.25, 0.0);
    tm_pack_param_rsp(ADE_SIDE_R, 1U, TM_PARAM_OK, 99U, 0.0f, &f);
    assert_int_equal(f.id, FLIGHT_PARAM_RSP_R_FRAME_ID);
    struct flight_param_rsp_r_t r;
    flight_param_rsp_r_unpack(&r, f.data, f.len);
    assert_int_equal(r.axis, 15);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_axis_telemetry_round_trips_through_the_dbc_layout),
        cmocka_unit_test(test_every_axis_of_both_sides_gets_its_own_identifier),
        cmocka_unit_test(test_axis_index_out_of_range_gives_an_empty_frame),
        cmocka_unit_test(test_values_beyond_the_signal_range_saturate_and_nan_is_zero),
        cmocka_unit_test(test_infinite_values_are_sent_as_zero_on_every_axis),
        cmocka_unit_test(test_drive_wheel_angle_is_sent_wrapped_into_plus_minus_pi),
        cmocka_unit_test(test_status_and_errors_frames_carry_saturated_counters),
        cmocka_unit_test(test_parameter_response_carries_id_status_axis_and_value),
    };
    return cmocka_run_group_tests_name("tm", tests, NULL, NULL);
}
