/*
 * test_scenario_soil_bed.c — soil_bed scenarios (scenario_soil_bed.h): a
 * well-formed file loads with its defaults and the rover's wheel; `kind:
 * soil_bed` is what tells it from an ordinary scenario; bad values (a slip
 * out of 0..0.9, no slips, a non-positive load, a rate over the command's
 * range, an unknown soil, a bad soil parameter, an unknown key, another
 * kind) are refused as "file:line:column: message" naming the range.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "scenario_soil_bed.h"

#define TMP "build/tests/sil/scenario/soil_bed_t.yaml"

static void write_file(const char *text)
{
    FILE *fp = fopen(TMP, "w");
    assert_non_null(fp);
    fputs(text, fp);
    fclose(fp);
}

/* The standard header, then `rest` (the keys a test varies). */
static int load(const char *rest, soil_bed_scenario_t *sc, char *err, size_t errlen)
{
    char text[2048];
    snprintf(text, sizeof text, "name: bed\nkind: soil_bed\nrover: exomars\n%s", rest);
    write_file(text);
    return soil_bed_scenario_load(TMP, sc, err, errlen);
}

static soil_bed_scenario_t *new_sc(void)
{
    soil_bed_scenario_t *sc = calloc(1U, sizeof *sc);
    assert_non_null(sc);
    return sc;
}

static void good_file_loads_with_defaults(void **state)
{
    (void)state;
    soil_bed_scenario_t *sc = new_sc();
    char err[1024] = "";
    assert_int_equal(load("soil: dry_sand_lll\nload_n: 185\nwheel_rate_radps: 1\nslips: [0.05, 0.6]\n", sc,
                          err, sizeof err),
                     0);
    assert_true(soil_bed_scenario_is(TMP));
    assert_string_equal(sc->soil.name, "dry_sand_lll");
    assert_int_equal(sc->n_slips, 2);
    assert_true(sc->slips[0] == 0.05 && sc->slips[1] == 0.6);
    assert_true(sc->settle_s == 3.0 && sc->average_s == 1.0 && sc->record_period_ms == 10U);
    assert_false(sc->check);
    assert_true(sc->rover.geometry.wheel_radius_m == 0.1425);
    free(sc);
}

static void explicit_soil_and_tolerance(void **state)
{
    (void)state;
    soil_bed_scenario_t *sc = new_sc();
    char err[1024] = "";
    assert_int_equal(
        load("soil: {n: 1.0, kc_n_per_m_n1: 1400, kphi_n_per_m_n2: 820000, c_pa: 170, phi_deg: 35, "
             "k_m: 0.018}\nload_n: 100\nwheel_rate_radps: 0.5\nslips: [0.3]\n"
             "tolerance_percent: 3\nsettle_s: 2\naverage_s: 0.5\n",
             sc, err, sizeof err),
        0);
    assert_string_equal(sc->soil.name, "explicit");
    assert_true(sc->check && sc->tolerance_percent == 3.0);
    assert_true(sc->settle_s == 2.0 && sc->average_s == 0.5);
    free(sc);
}

static void an_ordinary_scenario_is_not_a_bed(void **state)
{
    (void)state;
    write_file("name: x\nrover: ivbb\nduration_s: 1\ncommands: []\n");
    assert_false(soil_bed_scenario_is(TMP));
    write_file("name: x\nkind: other\n");
    assert_false(soil_bed_scenario_is(TMP));
    assert_false(soil_bed_scenario_is("build/tests/sil/scenario/no_such_file.yaml"));
}

/* A bad file: refused, the error at where, saying want. */
static void refused(const char *rest, const char *where, const char *want)
{
    soil_bed_scenario_t *sc = new_sc();
    char err[1024] = "";
    assert_int_not_equal(load(rest, sc, err, sizeof err), 0);
    if (strstr(err, where) == NULL || strstr(err, want) == NULL) {
        fail_msg("error '%s' lacks '%s' or '%s'", err, where, want);
    }
    free(sc);
}

static void bad_values_are_refused_with_position_and_range(void **state)
{
    (void)state;
    static const char ok[] = "soil: dry_sand_lll\nload_n: 185\nwheel_rate_radps: 1\n";
    char rest[1024];
    snprintf(rest, sizeof rest, "%sslips: [0.1, 0.95]\n", ok);
    refused(rest, TMP ":7:", "0.9");
    snprintf(rest, sizeof rest, "%sslips: []\n", ok);
    refused(rest, TMP ":7:", "1..32");
    refused("soil: dry_sand_lll\nload_n: -5\nwheel_rate_radps: 1\nslips: [0.1]\n", TMP ":5:", "load_n");
    refused("soil: dry_sand_lll\nload_n: 185\nwheel_rate_radps: 4\nslips: [0.1]\n", TMP ":6:", "3.2");
    refused("soil: wet_mud\nload_n: 185\nwheel_rate_radps: 1\nslips: [0.1]\n", TMP ":4:", "wet_mud");
    refused(
        "soil: {n: 1.1, kc_n_per_m_n1: 990, kphi_n_per_m_n2: 1528430, c_pa: 1040, phi_deg: 95, k_m: 0.025}\n"
        "load_n: 185\nwheel_rate_radps: 1\nslips: [0.1]\n",
        TMP ":4:", "phi_deg");
    snprintf(rest, sizeof rest, "%sslips: [0.1]\nslip: 0.2\n", ok);
    refused(rest, TMP ":8:", "slip");
    refused("load_n: 185\nwheel_rate_radps: 1\nslips: [0.1]\n", TMP ":", "soil");
    snprintf(rest, sizeof rest, "%sslips: [0.1]\ntolerance_percent: 0\n", ok);
    refused(rest, TMP ":8:", "tolerance_percent");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(good_file_loads_with_defaults),
        cmocka_unit_test(explicit_soil_and_tolerance),
        cmocka_unit_test(an_ordinary_scenario_is_not_a_bed),
        cmocka_unit_test(bad_values_are_refused_with_position_and_range),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
