/*
 * test_scenario_vo.c — a scenario's `visual_odometry:` and `slip_monitor:`
 * (scenario_vo.h, issue 16): absent, both take their defaults (VO at 1 Hz,
 * the monitor on at the rover's defaults); given, each key overrides its
 * default; a value out of range or an unknown key is refused as
 * "file:line:column: message" naming the range; a seq_state expectation's
 * `reason:` must be a reason name of the sequencer.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "scenario.h"
#include "sequencer.h"

#define TMP "build/tests/sil/scenario/vo_t.yaml"

/* A scenario with `extra` (top-level YAML) after its commands. */
static int load(const char *extra, scenario_t *sc, char *err, size_t errlen)
{
    FILE *fp = fopen(TMP, "w");
    assert_non_null(fp);
    fprintf(fp, "name: vo\nrover: exomars\nduration_s: 10\ncommands:\n  - {at: 0.0, enable: all}\n%s", extra);
    fclose(fp);
    memset(sc, 0, sizeof *sc);
    return scenario_load(TMP, sc, err, errlen);
}

static scenario_t *new_sc(void)
{
    scenario_t *sc = calloc(1U, sizeof *sc);
    assert_non_null(sc);
    return sc;
}

static void absent_sections_take_the_defaults(void **state)
{
    (void)state;
    scenario_t *sc = new_sc();
    char err[1024] = "";
    assert_int_equal(load("", sc, err, sizeof err), 0);
    assert_true(sc->vo.enabled);
    assert_true(sc->vo.rate_hz == 1.0 && sc->vo.noise_xy_m == 0.005 && sc->vo.latency_s == 0.0);
    assert_true(fabs(sc->vo.noise_yaw_rad - 0.2 * M_PI / 180.0) < 1e-12);
    assert_true(sc->slip.enabled);
    assert_true(sc->slip.threshold == LOCO_SLIP_DEFAULT_THRESHOLD &&
                sc->slip.hold_s == LOCO_SLIP_DEFAULT_HOLD_S);
    assert_true(sc->slip.window_s == LOCO_SLIP_DEFAULT_WINDOW_S);
    scenario_free(sc);
    free(sc);
}

static void given_keys_override_their_defaults(void **state)
{
    (void)state;
    scenario_t *sc = new_sc();
    char err[1024] = "";
    assert_int_equal(load("visual_odometry: {rate_hz: 2, noise_xy_m: 0.01, latency_s: 0.5}\n"
                          "slip_monitor: {threshold: 0.7, hold_s: 2, min_rotation_deg: 2}\n",
                          sc, err, sizeof err),
                     0);
    assert_true(sc->vo.rate_hz == 2.0 && sc->vo.noise_xy_m == 0.01 && sc->vo.latency_s == 0.5);
    assert_true(sc->slip.threshold == 0.7f && sc->slip.hold_s == 2.0f);
    assert_true(sc->slip.window_s == LOCO_SLIP_DEFAULT_WINDOW_S); /* not given: default */
    assert_true(fabsf(sc->slip.min_rotation_rad - (float)(2.0 * M_PI / 180.0)) < 1e-6f);
    scenario_free(sc);
    free(sc);
    sc = new_sc();
    assert_int_equal(
        load("visual_odometry: {enabled: false}\nslip_monitor: {enabled: false}\n", sc, err, sizeof err), 0);
    assert_false(sc->vo.enabled);
    assert_false(sc->slip.enabled);
    scenario_free(sc);
    free(sc);
}

/* Loads `extra`, which must fail, and checks file:line: and `want` in err. */
static void refused(const char *extra, int line, const char *want)
{
    scenario_t *sc = new_sc();
    char err[1024] = "";
    assert_int_not_equal(load(extra, sc, err, sizeof err), 0);
    char where[64];
    snprintf(where, sizeof where, "%s:%d:", TMP, line);
    printf("# %s\n", err);
    assert_non_null(strstr(err, where));
    assert_non_null(strstr(err, want));
    scenario_free(sc);
    free(sc);
}

static void bad_values_are_refused_with_the_range(void **state)
{
    (void)state;
    refused("visual_odometry: {rate_hz: 0}\n", 6, "[0.001, 50]");
    refused("visual_odometry:\n  noise_xy_m: -1\n", 7, "[0, 1]");
    refused("visual_odometry: {latency_s: 9}\n", 6, "[0, 5]");
    refused("slip_monitor: {threshold: 2.5}\n", 6, "[0.001, 2]");
    refused("slip_monitor: {hold_s: -1}\n", 6, "[0, 60]");
    refused("slip_monitor: {enabled: maybe}\n", 6, "enabled");
}

static void unknown_keys_are_refused(void **state)
{
    (void)state;
    refused("visual_odometry: {fps: 3}\n", 6, "fps");
    refused("slip_monitor: {limit: 0.5}\n", 6, "limit");
}

static void seq_state_reason_must_be_a_sequencer_reason(void **state)
{
    (void)state;
    scenario_t *sc = new_sc();
    char err[1024] = "";
    assert_int_equal(
        load("expect:\n  - {kind: seq_state, state: fdir, reason: traction_loss}\n", sc, err, sizeof err), 0);
    assert_int_equal(sc->expect.count, 1U);
    assert_int_equal(sc->expect.items[0].seq_reason, (int)LOCO_REASON_TRACTION_LOSS + 1);
    scenario_free(sc);
    free(sc);
    refused("expect:\n  - {kind: seq_state, state: fdir, reason: slipping}\n", 7, "traction_loss");
    refused("expect:\n  - {kind: x, expected: 1, tolerance: 1, reason: aligned}\n", 7, "does not apply");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(absent_sections_take_the_defaults),
        cmocka_unit_test(given_keys_override_their_defaults),
        cmocka_unit_test(bad_values_are_refused_with_the_range),
        cmocka_unit_test(unknown_keys_are_refused),
        cmocka_unit_test(seq_state_reason_must_be_a_sequencer_reason),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
