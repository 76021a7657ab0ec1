/*
 * Tests of the rover file's firmware overrides as power-on param_writes
 * (rover_fw_params.h): drv. and str. names go to the three axes of their kind
 * on both ADEs, a plain name to the node, ahead of the scenario's commands;
 * unknown names, a kind on a node parameter and out-of-range values are
 * refused with the list unchanged.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "ade_can.h"
#include "cmd.h"
#include "params.h"
#include "rover_fw_params.h"

static rover_model_t rover_with(const char *name, double value)
{
    rover_model_t r;
    memset(&r, 0, sizeof r);
    snprintf(r.fw_params[0].name, sizeof r.fw_params[0].name, "%s", name);
    r.fw_params[0].value = value;
    r.n_fw_params = 1;
    return r;
}

static obc_cmd_list_t one_command(void)
{
    obc_cmd_list_t l = { calloc(1, sizeof(obc_cmd_t)), 1 };
    l.items[0].kind = OBC_CMD_MANOEUVRE;
    l.items[0].at_ns = 1000000000ull;
    return l;
}

static void test_axis_overrides_go_to_the_three_axes_of_their_kind_first(void **state)
{
    (void)state;
    rover_model_t r = rover_with("drv.kp_a_per_radps", 4.0);
    snprintf(r.fw_params[1].name, sizeof r.fw_params[1].name, "str.ki_a_per_rad");
    r.fw_params[1].value = 5.0;
    snprintf(r.fw_params[2].name, sizeof r.fw_params[2].name, "cmd_timeout_s");
    r.fw_params[2].value = 2.0;
    r.n_fw_params = 3;
    obc_cmd_list_t l = one_command();
    size_t n = 0;
    char err[256];
    assert_int_equal(rover_fw_prepend(&r, &l, &n, err, sizeof err), 0);
    assert_int_equal(n, 7);
    assert_int_equal(l.count, 8);
    for (size_t k = 0; k < 7; k++) {
        const obc_node_cmd_t *c = &l.items[k].node;
        assert_int_equal(l.items[k].kind, OBC_CMD_NODE);
        assert_int_equal(l.items[k].at_ns, 0);
        assert_int_equal(c->command, CMD_NODE_PARAM_WRITE);
        assert_int_equal(c->sides, OBC_SIDE_ALL);
        const char *want = k < 3 ? "kp_a_per_radps" : k < 6 ? "ki_a_per_rad" : "cmd_timeout_s";
        assert_string_equal(params_name(c->param_id), want);
        assert_int_equal(c->axis, k < 3 ? k : k < 6 ? k : ADE_AXIS_ALL);
    }
    assert_true(l.items[0].node.value == 4.0f && l.items[5].node.value == 5.0f);
    assert_int_equal(l.items[7].kind, OBC_CMD_MANOEUVRE); /* the scenario's own command, after them */
    obc_cmd_list_free(&l);
}

static void test_no_overrides_leave_the_list_as_it_is(void **state)
{
    (void)state;
    rover_model_t r = rover_with("x", 0);
    r.n_fw_params = 0;
    obc_cmd_list_t l = one_command();
    obc_cmd_t *before = l.items;
    size_t n = 9;
    char err[256];
    assert_int_equal(rover_fw_prepend(&r, &l, &n, err, sizeof err), 0);
    assert_int_equal(n, 0);
    assert_ptr_equal(l.items, before);
    assert_int_equal(l.count, 1);
    obc_cmd_list_free(&l);
}

static void refused(const char *name, double value, const char *why)
{
    rover_model_t r = rover_with(name, value);
    obc_cmd_list_t l = one_command();
    size_t n = 9;
    char err[256] = "";
    assert_int_equal(rover_fw_prepend(&r, &l, &n, err, sizeof err), -1);
    assert_int_equal(l.count, 1);
    assert_int_equal(n, 0);
    if (!strstr(err, name) || !strstr(err, why)) {
        fail_msg("'%s': got '%s'", name, err);
    }
    obc_cmd_list_free(&l);
}

static void test_bad_overrides_are_refused_with_the_list_unchanged(void **state)
{
    (void)state;
    refused("drv.kp_wrong", 1.0, "unknown");
    refused("kp_a_per_radps", 1.0, "unknown");    /* an axis parameter needs its kind */
    refused("drv.cmd_timeout_s", 1.0, "unknown"); /* a node parameter has none */
    refused("drv.kp_a_per_radps", 5000.0, "range check");
    refused("str.w_pos_per_s", -1.0, "range check");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_axis_overrides_go_to_the_three_axes_of_their_kind_first),
        cmocka_unit_test(test_no_overrides_leave_the_list_as_it_is),
        cmocka_unit_test(test_bad_overrides_are_refused_with_the_list_unchanged),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
