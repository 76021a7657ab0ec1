/* Unit tests of firmware/core/cmd: acceptance, E2E, decode and counters of the ADE receive path. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <math.h>
#include <float.h>
#include <cmocka.h>

#include "cmd.h"
#include "flight.h"

static e2e_tx_t g_tx[0x800];

static void reset_senders(void)
{
    for (size_t i = 0; i < 0x800; i++) {
        e2e_tx_init(&g_tx[i]);
    }
}

static ade_can_frame_t axis_frame(uint32_t id, uint8_t mode, double target, double rate, double accel)
{
    struct flight_cmd_str_fl_t m;
    flight_cmd_str_fl_init(&m);
    m.mode = mode;
    m.target = flight_cmd_str_fl_target_encode((float)target);
    m.rate_limit = flight_cmd_str_fl_rate_limit_encode((float)rate);
    m.accel_limit = flight_cmd_str_fl_accel_limit_encode((float)accel);
    ade_can_frame_t f = { id, 8, { 0 } };
    flight_cmd_str_fl_pack(f.data, &m, 8);
    e2e_protect(&g_tx[id], (uint16_t)id, f.data);
    return f;
}

static ade_can_frame_t node_frame(uint32_t id, uint8_t command, uint8_t axis, uint8_t param, float value)
{
    struct flight_node_cmd_l_t m;
    flight_node_cmd_l_init(&m);
    m.command = command;
    m.axis = axis;
    m.param_id = param;
    m.value = value;
    ade_can_frame_t f = { id, 8, { 0 } };
    flight_node_cmd_l_pack(f.data, &m, 8);
    e2e_protect(&g_tx[id], (uint16_t)id, f.data);
    return f;
}

static ade_can_frame_t heartbeat_frame(uint8_t mode, uint32_t uptime)
{
    struct flight_obc_heartbeat_t m;
    flight_obc_heartbeat_init(&m);
    m.obc_mode = mode;
    m.uptime_ms = uptime;
    ade_can_frame_t f = { 0x80, 8, { 0 } };
    flight_obc_heartbeat_pack(f.data, &m, 8);
    e2e_protect(&g_tx[0x80], 0x80, f.data);
    return f;
}

static int setup(void **state)
{
    (void)state;
    reset_senders();
    return 0;
}

static void test_valid_axis_command_is_decoded_with_its_axis_and_scale(void **state)
{
    (void)state;
    cmd_rx_t rx;
    cmd_msg_t msg;
    cmd_init(&rx, ADE_SIDE_L, 2U);
    ade_can_frame_t f = axis_frame(0x104, CMD_MODE_POSITION, 0.5236, 0.4, 0.3056);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_AXIS);
    assert_int_equal(msg.axis.axis, 4);
    assert_int_equal(msg.axis.mode, CMD_MODE_POSITION);
    assert_float_equal(msg.axis.target, 0.5236, 1e-4);
    assert_float_equal(msg.axis.rate_limit_radps, 0.4, 1e-4);
    assert_float_equal(msg.axis.accel_limit_radps2, 0.3056, 1e-4);
    assert_int_equal(rx.count.accepted, 1);
}

static void test_right_ade_decodes_its_own_block_and_ignores_the_left_one(void **state)
{
    (void)state;
    cmd_rx_t rx;
    cmd_msg_t msg;
    cmd_init(&rx, ADE_SIDE_R, 2U);
    ade_can_frame_t f = axis_frame(0x110, CMD_MODE_RATE, -0.24, 0, 0);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_AXIS);
    assert_int_equal(msg.axis.axis, 0);
    assert_float_equal(msg.axis.target, -0.24, 1e-4);
    assert_true(cmd_filter_match(ADE_SIDE_R, 0x115));
    assert_false(cmd_filter_match(ADE_SIDE_R, 0x100));
    assert_false(cmd_filter_match(ADE_SIDE_L, 0x0D0));
    assert_true(cmd_filter_match(ADE_SIDE_L, 0x080));
    assert_true(cmd_filter_match(ADE_SIDE_R, 0x080));
    assert_false(cmd_filter_match(ADE_SIDE_L, 0x200));
}

static void test_bad_crc_is_rejected_and_counted(void **state)
{
    (void)state;
    cmd_rx_t rx;
    cmd_msg_t msg;
    cmd_init(&rx, ADE_SIDE_L, 2U);
    ade_can_frame_t f = axis_frame(0x100, CMD_MODE_RATE, 0.24, 0, 0);
    f.data[3] ^= 0x10;
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NONE);
    assert_int_equal(msg.reject, CMD_REJ_CRC);
    assert_int_equal(rx.count.crc, 1);
    assert_int_equal(rx.count.accepted, 0);
}

static void test_repeated_counter_is_rejected_and_counted(void **state)
{
    (void)state;
    cmd_rx_t rx;
    cmd_msg_t msg;
    cmd_init(&rx, ADE_SIDE_L, 2U);
    ade_can_frame_t f = axis_frame(0x100, CMD_MODE_RATE, 0.24, 0, 0);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_AXIS);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NONE);
    assert_int_equal(msg.reject, CMD_REJ_REPEAT);
    assert_int_equal(rx.count.counter_repeat, 1);
}

static void test_counter_jump_beyond_max_delta_is_rejected_small_loss_accepted(void **state)
{
    (void)state;
    cmd_rx_t rx;
    cmd_msg_t msg;
    cmd_init(&rx, ADE_SIDE_L, 2U);
    ade_can_frame_t f = axis_frame(0x101, CMD_MODE_RATE, 0.24, 0, 0);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_AXIS);
    (void)axis_frame(0x101, CMD_MODE_RATE, 0.24, 0, 0); /* one lost */
    f = axis_frame(0x101, CMD_MODE_RATE, 0.24, 0, 0);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_AXIS);
    assert_int_equal(rx.count.counter_jump, 1);
    for (int i = 0; i < 5; i++) {
        (void)axis_frame(0x101, CMD_MODE_RATE, 0.24, 0, 0);
    }
    f = axis_frame(0x101, CMD_MODE_RATE, 0.24, 0, 0);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NONE);
    assert_int_equal(msg.reject, CMD_REJ_SEQUENCE);
    assert_int_equal(rx.count.counter_jump, 2);
}

static void test_wrong_length_is_rejected_and_counted(void **state)
{
    (void)state;
    cmd_rx_t rx;
    cmd_msg_t msg;
    cmd_init(&rx, ADE_SIDE_L, 2U);
    ade_can_frame_t f = axis_frame(0x100, CMD_MODE_RATE, 0.24, 0, 0);
    f.len = 6;
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NONE);
    assert_int_equal(msg.reject, CMD_REJ_LENGTH);
    assert_int_equal(rx.count.length, 1);
}

static void test_unknown_mode_is_rejected_and_counted(void **state)
{
    (void)state;
    cmd_rx_t rx;
    cmd_msg_t msg;
    cmd_init(&rx, ADE_SIDE_L, 2U);
    for (uint8_t mode = 3; mode < 16; mode++) {
        ade_can_frame_t f = axis_frame(0x103, mode, 0.1, 0, 0);
        assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NONE);
        assert_int_equal(msg.reject, CMD_REJ_MODE);
    }
    assert_int_equal(rx.count.mode, 13);
}

static void test_unknown_id_inside_the_block_is_rejected_and_counted(void **state)
{
    (void)state;
    cmd_rx_t rx;
    cmd_msg_t msg;
    cmd_init(&rx, ADE_SIDE_L, 2U);
    ade_can_frame_t f = axis_frame(0x10A, CMD_MODE_RATE, 0.24, 0, 0);
    assert_true(cmd_filter_match(ADE_SIDE_L, 0x10A));
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NONE);
    assert_int_equal(msg.reject, CMD_REJ_UNKNOWN_ID);
    f.id = 0x0C5;
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NONE);
    assert_int_equal(rx.count.unknown_id, 2);
}

static void test_node_commands_decode_and_bad_ones_are_counted(void **state)
{
    (void)state;
    cmd_rx_t rx;
    cmd_msg_t msg;
    cmd_init(&rx, ADE_SIDE_L, 2U);
    ade_can_frame_t f = node_frame(0x0C0, CMD_NODE_PARAM_WRITE, 3, 17, 2.5f);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NODE);
    assert_int_equal(msg.node.command, CMD_NODE_PARAM_WRITE);
    assert_int_equal(msg.node.axis, 3);
    assert_int_equal(msg.node.param_id, 17);
    assert_float_equal(msg.node.value, 2.5, 0.0);
    f = node_frame(0x0C0, CMD_NODE_ENABLE, ADE_AXIS_ALL, 0, 0.0f);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NODE);
    assert_int_equal(msg.node.axis, ADE_AXIS_ALL);
    f = node_frame(0x0C0, 9, 0, 0, 0.0f);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NONE);
    assert_int_equal(msg.reject, CMD_REJ_MODE);
    f = node_frame(0x0C0, CMD_NODE_ENABLE, 7, 0, 0.0f);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NONE);
    assert_int_equal(msg.reject, CMD_REJ_RANGE);
    f = node_frame(0x0C0, CMD_NODE_PARAM_WRITE, 0, 1, NAN);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NONE);
    assert_int_equal(msg.reject, CMD_REJ_RANGE);
    f = node_frame(0x0C0, CMD_NODE_PARAM_WRITE, 0, 1, INFINITY);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NONE);
    assert_int_equal(rx.count.mode, 1);
    assert_int_equal(rx.count.range, 3);
}

/* The value's bits are judged before they are read as a float (fw_float_from_bits):
 * every NaN and infinity of either sign is refused and counted, the extremes of
 * the finite ones are taken. */
static void test_node_value_nan_and_infinities_of_either_sign_are_refused_by_their_bits(void **state)
{
    (void)state;
    cmd_rx_t rx;
    cmd_msg_t msg;
    cmd_init(&rx, ADE_SIDE_L, 2U);
    const float bad[] = { NAN, -NAN, INFINITY, -INFINITY };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        ade_can_frame_t f = node_frame(0x0C0, CMD_NODE_PARAM_WRITE, 0, 1, bad[i]);
        assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NONE);
        assert_int_equal(msg.reject, CMD_REJ_RANGE);
    }
    assert_int_equal(rx.count.range, 4);
    ade_can_frame_t f = node_frame(0x0C0, CMD_NODE_PARAM_WRITE, 0, 1, -FLT_MAX);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NODE);
    assert_true(msg.node.value == -FLT_MAX);
    f = node_frame(0x0C0, CMD_NODE_PARAM_WRITE, 0, 1, FLT_MAX);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NODE);
    assert_true(msg.node.value == FLT_MAX);
}

static void test_right_node_command_uses_the_right_block(void **state)
{
    (void)state;
    cmd_rx_t rx;
    cmd_msg_t msg;
    cmd_init(&rx, ADE_SIDE_R, 2U);
    ade_can_frame_t f = node_frame(0x0D0, CMD_NODE_FAULT_RESET, 2, 0, 0.0f);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NODE);
    assert_int_equal(msg.node.command, CMD_NODE_FAULT_RESET);
    f = node_frame(0x0C0, CMD_NODE_FAULT_RESET, 2, 0, 0.0f);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NONE);
    assert_int_equal(msg.reject, CMD_REJ_UNKNOWN_ID);
}

static void test_heartbeat_decodes_and_unknown_obc_mode_is_rejected(void **state)
{
    (void)state;
    cmd_rx_t rx;
    cmd_msg_t msg;
    cmd_init(&rx, ADE_SIDE_L, 2U);
    ade_can_frame_t f = heartbeat_frame(CMD_OBC_ACTIVE, 123456);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_HEARTBEAT);
    assert_int_equal(msg.heartbeat.obc_mode, CMD_OBC_ACTIVE);
    assert_int_equal(msg.heartbeat.uptime_ms, 123456);
    f = heartbeat_frame(7, 1);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_NONE);
    assert_int_equal(msg.reject, CMD_REJ_MODE);
}

static void test_resync_accepts_a_fresh_sender_after_a_timeout(void **state)
{
    (void)state;
    cmd_rx_t rx;
    cmd_msg_t msg;
    cmd_init(&rx, ADE_SIDE_L, 1U);
    ade_can_frame_t f = axis_frame(0x100, CMD_MODE_RATE, 0.24, 0, 0);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_AXIS);
    e2e_tx_init(&g_tx[0x100]);
    for (int i = 0; i < 7; i++) {
        (void)axis_frame(0x100, CMD_MODE_RATE, 0.24, 0, 0);
    }
    f = axis_frame(0x100, CMD_MODE_RATE, 0.24, 0, 0);
    cmd_resync(&rx);
    assert_int_equal(cmd_receive(&rx, &f, &msg), CMD_KIND_AXIS);
}

static void test_counters_saturate_instead_of_wrapping(void **state)
{
    (void)state;
    cmd_rx_t rx;
    cmd_msg_t msg;
    cmd_init(&rx, ADE_SIDE_L, 2U);
    rx.count.unknown_id = UINT32_MAX - 1U;
    ade_can_frame_t f = { 0x10F, 8, { 0 } };
    (void)cmd_receive(&rx, &f, &msg);
    (void)cmd_receive(&rx, &f, &msg);
    assert_int_equal(rx.count.unknown_id, UINT32_MAX);
    cmd_count_range(&rx);
    cmd_count_mode(&rx);
    cmd_count_timeout(&rx);
    assert_int_equal(rx.count.range, 1);
    assert_int_equal(rx.count.mode, 1);
    assert_int_equal(rx.count.timeout, 1);
    /* the mode counter saturates like the others */
    rx.count.mode = UINT32_MAX;
    cmd_count_mode(&rx);
    assert_int_equal(rx.count.mode, UINT32_MAX);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup(test_valid_axis_command_is_decoded_with_its_axis_and_scale, setup),
        cmocka_unit_test_setup(test_right_ade_decodes_its_own_block_and_ignores_the_left_one, setup),
        cmocka_unit_test_setup(test_bad_crc_is_rejected_and_counted, setup),
        cmocka_unit_test_setup(test_repeated_counter_is_rejected_and_counted, setup),
        cmocka_unit_test_setup(test_counter_jump_beyond_max_delta_is_rejected_small_loss_accepted, setup),
        cmocka_unit_test_setup(test_wrong_length_is_rejected_and_counted, setup),
        cmocka_unit_test_setup(test_unknown_mode_is_rejected_and_counted, setup),
        cmocka_unit_test_setup(test_unknown_id_inside_the_block_is_rejected_and_counted, setup),
        cmocka_unit_test_setup(test_node_commands_decode_and_bad_ones_are_counted, setup),
        cmocka_unit_test_setup(test_node_value_nan_and_infinities_of_either_sign_are_refused_by_their_bits,
                               setup),
        cmocka_unit_test_setup(test_right_node_command_uses_the_right_block, setup),
        cmocka_unit_test_setup(test_heartbeat_decodes_and_unknown_obc_mode_is_rejected, setup),
        cmocka_unit_test_setup(test_resync_accepts_a_fresh_sender_after_a_timeout, setup),
        cmocka_unit_test_setup(test_counters_saturate_instead_of_wrapping, setup),
    };
    return cmocka_run_group_tests_name("cmd", tests, NULL, NULL);
}
