/*
 * Tests of the sweep part of a campaign file (campaign_sweep.h) that need no
 * run: grids and lists expand into the right classes and values, an episode
 * gets its firmware values as param_writes ahead of the scenario's commands
 * and its rover values in its rover model, and every bad name or value is
 * one file:line:column error. Run from the project root.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <cmocka.h>

#include "campaign.h"
#include "cmd.h"
#include "params.h"

#define TMP "build/tests/campaign-sweep/t.yaml"
#define HEAD                                                                                                \
    "name: s\nseeds: 2\nmanoeuvres:\n  - {name: d, scenario: ../../../sil/campaigns/sweeps/drv_step.yaml, " \
    "fault_window_s: [0, 0]}\n"

static int load(const char *text, campaign_t *c, char *err, size_t errlen)
{
    FILE *fp = fopen(TMP, "w");
    assert_non_null(fp);
    fputs(text, fp);
    fclose(fp);
    return campaign_load(TMP, c, err, errlen);
}

static void expect_error(const char *text, const char *where, const char *what)
{
    campaign_t *c = calloc(1, sizeof *c);
    char err[1024] = "";
    assert_true(load(text, c, err, sizeof err) < 0);
    free(c);
    char want[256];
    snprintf(want, sizeof want, TMP ":%s", where);
    if (strncmp(err, want, strlen(want)) != 0 || !strstr(err, what)) {
        fail_msg("got '%s', wanted '%s...%s'", err, want, what);
    }
}

static void test_a_grid_is_the_cartesian_product_first_entry_outermost(void **state)
{
    (void)state;
    campaign_t *c = calloc(1, sizeof *c);
    char err[1024];
    const int rc = load(HEAD "sweep:\n  grid:\n"
                             "    - {firmware: kp_a_per_radps, axes: drv, label: kp, values: [1, 2, 3]}\n"
                             "    - {rover: drive.current_limit_a, label: imax, values: [1.0, 1.5]}\n"
                             "  metrics: {axis: drv_fl}\n",
                        c, err, sizeof err);
    assert_int_equal(rc, 0);
    assert_int_equal(c->n_cls, 6);
    assert_int_equal(campaign_episode_count(c), 12);
    assert_string_equal(c->cls[0].name, "kp=1 imax=1");
    assert_string_equal(c->cls[1].name, "kp=1 imax=1.5");
    assert_string_equal(c->cls[5].name, "kp=3 imax=1.5");
    assert_int_equal(c->cls[4].point, 4);
    assert_int_equal(c->cls[4].faults.count, 0);
    assert_true(c->sweep.wheel == 0 && !c->sweep.steer_axis && c->sweep.step_s < 0 && c->sweep.tail_s == 0.5);
    campaign_free(c);
    free(c);
}

static void test_a_list_takes_the_values_together_under_each_fault_class(void **state)
{
    (void)state;
    campaign_t *c = calloc(1, sizeof *c);
    char err[1024];
    const int rc =
        load(HEAD "classes:\n  - name: lossy\n    faults: [{kind: drop, source: obc, duration_s: 1}]\n"
                  "  - name: dup\n    faults: [{kind: duplicate}]\n"
                  "sweep:\n  list:\n"
                  "    - {firmware: kp_a_per_radps, axes: str, values: [0.5, 1.5]}\n"
                  "    - {firmware: ki_a_per_rad, axes: str, values: [2, 7.5]}\n"
                  "  metrics: {axis: str_mr, step_s: 1, tail_s: 1}\n",
             c, err, sizeof err);
    assert_int_equal(rc, 0);
    assert_int_equal(c->n_cls, 4);
    assert_string_equal(c->cls[0].name, "lossy+kp_a_per_radps=0.5 ki_a_per_rad=2");
    assert_string_equal(c->cls[3].name, "dup+kp_a_per_radps=1.5 ki_a_per_rad=7.5");
    assert_int_equal(c->cls[2].faults.count, 1);
    assert_true(c->sweep.wheel == 3 && c->sweep.steer_axis);
    campaign_free(c);
    free(c);
}

static void test_an_episode_gets_param_writes_first_and_its_rover_values(void **state)
{
    (void)state;
    campaign_t *c = calloc(1, sizeof *c);
    char err[1024];
    assert_int_equal(load(HEAD "sweep:\n  grid:\n"
                               "    - {firmware: ki_a_per_rad, axes: str, values: [4, 8]}\n"
                               "    - {rover: steer.efficiency, values: [0.5, 0.9]}\n"
                               "  metrics: {axis: str_fl}\n",
                          c, err, sizeof err),
                     0);
    const campaign_episode_t e = campaign_episode(c, 5); /* point 2: ki 8, efficiency 0.5; seed 2 */
    assert_int_equal(e.seed, 2);
    scenario_t sc;
    uint64_t t0, t1;
    assert_int_equal(campaign_episode_scenario(c, &e, &sc, &t0, &t1, err, sizeof err), 0);
    const size_t n_base = c->man[0].sc->script.commands.count;
    assert_int_equal(sc.script.commands.count, n_base + 3);
    for (unsigned a = 0; a < 3; a++) {
        const obc_node_cmd_t *n = &sc.script.commands.items[a].node;
        assert_int_equal(sc.script.commands.items[a].at_ns, 0);
        assert_int_equal(n->command, CMD_NODE_PARAM_WRITE);
        assert_int_equal(n->axis, 3 + a);
        assert_string_equal(params_name(n->param_id), "ki_a_per_rad");
        assert_true(n->value == 8.0f);
    }
    assert_true(sc.rover.steer.efficiency == 0.5);
    assert_true(c->man[0].sc->rover.steer.efficiency != 0.5); /* the manoeuvre itself is unchanged */
    assert_true(t0 == t1);                                    /* no faults: an empty window */
    campaign_episode_release(c, &e, &sc);
    campaign_free(c);
    free(c);
}

static void test_bad_sweeps_name_file_line_column(void **state)
{
    (void)state;
    expect_error(HEAD "sweep:\n  grid:\n    - {firmware: kp_wrong, axes: drv, values: [1]}\n"
                      "  metrics: {axis: drv_fl}\n",
                 "7:18: ", "unknown firmware parameter 'kp_wrong'");
    expect_error(HEAD "sweep:\n  grid:\n    - {firmware: kp_a_per_radps, axes: drv, values: [1, 2000]}\n"
                      "  metrics: {axis: drv_fl}\n",
                 "7:57: ", "out of the range");
    expect_error(HEAD "sweep:\n  grid:\n    - {firmware: kp_a_per_radps, axes: both, values: [1]}\n"
                      "  metrics: {axis: drv_fl}\n",
                 "7:", "axes");
    expect_error(HEAD
                 "sweep:\n  grid:\n    - {rover: drive.colour, values: [1]}\n  metrics: {axis: drv_fl}\n",
                 "7:15: ", "unknown rover parameter");
    expect_error(HEAD "sweep:\n  grid:\n    - {rover: drive.efficiency, values: [1.5]}\n"
                      "  metrics: {axis: drv_fl}\n",
                 "7:42: ", "outside [0.01, 1]");
    expect_error(HEAD "sweep:\n  grid:\n    - {rover: drive.efficiency, values: [0.5]}\n"
                      "  metrics: {axis: drv_xx}\n",
                 "8:19: ", "unknown axis 'drv_xx'");
    expect_error(HEAD "sweep:\n  list:\n    - {rover: drive.efficiency, values: [0.5]}\n"
                      "    - {rover: steer.efficiency, values: [0.5, 0.6]}\n  metrics: {axis: drv_fl}\n",
                 "8:7: ", "values together");
    expect_error(HEAD "sweep:\n  grid: []\n  metrics: {axis: drv_fl}\n", "6:9: ", "1..4 parameter entries");
    expect_error(HEAD "sweep:\n  metrics: {axis: drv_fl}\n", "6:3: ", "exactly one of 'grid' and 'list'");
    expect_error(HEAD "sweep:\n  grid:\n    - {rover: drive.efficiency, values: [0.5], axes: drv}\n"
                      "  metrics: {axis: drv_fl}\n",
                 "7:", "'axes' belongs to a 'firmware' entry");
    expect_error(
        HEAD
        "sweep:\n  grid:\n    - {firmware: kp_a_per_radps, axes: drv, values: [1, 2, 3, 4, 5, 6, 7, 8]}\n"
        "    - {firmware: ki_a_per_rad, axes: drv, values: [1, 2, 3, 4, 5, 6, 7, 8, 9]}\n"
        "  metrics: {axis: drv_fl}\n",
        "8:7: ", "more than 64 points");
    expect_error(HEAD "sweep: 3\n", "5:8: ", "'sweep' must be a mapping");
    expect_error(HEAD "sweep:\n  grid:\n    - {values: [1]}\n  metrics: {axis: drv_fl}\n",
                 "7:7: ", "exactly one of 'firmware' and 'rover'");
    expect_error(HEAD, "1:1: ", "classes");
}

int main(void)
{
    mkdir("build", 0777);
    mkdir("build/tests", 0777);
    mkdir("build/tests/campaign-sweep", 0777);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a_grid_is_the_cartesian_product_first_entry_outermost),
        cmocka_unit_test(test_a_list_takes_the_values_together_under_each_fault_class),
        cmocka_unit_test(test_an_episode_gets_param_writes_first_and_its_rover_values),
        cmocka_unit_test(test_bad_sweeps_name_file_line_column),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
