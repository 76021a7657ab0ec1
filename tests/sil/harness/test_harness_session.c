/* Tests of sil/harness/harness_session (a run stepped one tick at a time, for
 * rover.fmu) and of obc_emu_append (script entries given while the run goes
 * on): the session's ticks are harness_run's, entries appended before their
 * time act as the script's own, entries out of order are refused, and a run
 * that cannot be set up fails with a message and nothing to close. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "harness_session.h"

#define SCENARIO "tests/sil/harness/short_straight.yaml"
#define TICKS    2000u

typedef struct {
    plant_truth_t at;
    bool seen;
} grab_t;

static void grab(void *ctx, const harness_tick_view_t *v)
{
    grab_t *g = ctx;
    if (v->tick == TICKS - 1u) {
        g->at = *v->truth;
        g->seen = true;
    }
}

static void load(scenario_t *sc)
{
    char err[512];
    assert_int_equal(scenario_load(SCENARIO, sc, err, sizeof err), 0);
}

/* The truth after TICKS ticks of a session of sc (appending `extra` before the first tick). */
static void session_truth(const scenario_t *sc, const obc_cmd_list_t *extra, plant_truth_t *out)
{
    harness_options_t opt;
    harness_options_default(&opt);
    opt.quiet = true;
    harness_session_t *s = NULL;
    char err[512];
    assert_int_equal(harness_session_open(sc, &opt, &s, err, sizeof err), 0);
    for (size_t i = 0; extra != NULL && i < extra->count; i++) {
        assert_int_equal(obc_emu_append(harness_session_obc(s), &extra->items[i]), 0);
    }
    for (unsigned k = 0; k < TICKS; k++) {
        assert_int_equal(harness_session_tick(s, err, sizeof err), 0);
    }
    assert_int_equal(harness_session_ticks(s), TICKS);
    plant_truth(harness_session_plant(s), out);
    harness_session_close(s);
}

static void session_ticks_are_harness_runs_ticks(void **state)
{
    (void)state;
    scenario_t sc;
    load(&sc);
    sc.duration_s = TICKS * 1e-3;
    harness_options_t opt;
    harness_options_default(&opt);
    opt.quiet = true;
    grab_t g = { .seen = false };
    opt.observe = grab;
    opt.observe_ctx = &g;
    harness_result_t res;
    char err[512];
    harness_run(&sc, &opt, &res, err, sizeof err);
    assert_true(g.seen);
    plant_truth_t t;
    session_truth(&sc, NULL, &t);
    assert_memory_equal(t.body_pos_m, g.at.body_pos_m, sizeof t.body_pos_m);
    assert_memory_equal(t.wheel_rate_radps, g.at.wheel_rate_radps, sizeof t.wheel_rate_radps);
    assert_true(t.body_pos_m[0] > 0.02); /* it did drive */
    scenario_free(&sc);
}

static void appended_entries_act_as_the_scripts_own(void **state)
{
    (void)state;
    scenario_t sc;
    load(&sc);
    plant_truth_t scripted, appended;
    session_truth(&sc, NULL, &scripted);
    obc_cmd_list_t moved = sc.script.commands;
    sc.script.commands.items = NULL;
    sc.script.commands.count = 0;
    session_truth(&sc, &moved, &appended);
    assert_memory_equal(appended.body_pos_m, scripted.body_pos_m, sizeof scripted.body_pos_m);
    sc.script.commands = moved;
    scenario_free(&sc);
}

static void an_entry_before_the_last_one_is_refused(void **state)
{
    (void)state;
    scenario_t sc;
    load(&sc);
    harness_options_t opt;
    harness_options_default(&opt);
    harness_session_t *s = NULL;
    char err[512];
    assert_int_equal(harness_session_open(&sc, &opt, &s, err, sizeof err), 0);
    obc_cmd_t c = sc.script.commands.items[sc.script.commands.count - 1];
    c.at_ns += 1000000000ULL;
    assert_int_equal(obc_emu_append(harness_session_obc(s), &c), 0);
    c.at_ns -= 1;
    assert_int_equal(obc_emu_append(harness_session_obc(s), &c), -1);
    harness_session_close(s);
    harness_session_close(NULL);
    scenario_free(&sc);
}

static void a_run_that_cannot_be_set_up_fails_with_a_message(void **state)
{
    (void)state;
    scenario_t sc;
    load(&sc);
    harness_options_t opt;
    harness_options_default(&opt);
    opt.out_dir = "/proc/no-such-dir/out";
    harness_session_t *s = (harness_session_t *)&sc;
    char err[512] = "";
    assert_int_equal(harness_session_open(&sc, &opt, &s, err, sizeof err), -1);
    assert_null(s);
    assert_true(strlen(err) > 0);
    scenario_free(&sc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(session_ticks_are_harness_runs_ticks),
        cmocka_unit_test(appended_entries_act_as_the_scripts_own),
        cmocka_unit_test(an_entry_before_the_last_one_is_refused),
        cmocka_unit_test(a_run_that_cannot_be_set_up_fails_with_a_message),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
