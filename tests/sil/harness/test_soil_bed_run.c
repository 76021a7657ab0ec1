/*
 * test_soil_bed_run.c — the soil test bed with the ADE in the loop
 * (soil_bed_run.h): a short bed on dry sand settles at the held slip and the
 * commanded rate with the quasi-static model's DP, T and sinkage; it writes
 * signals.csv and soil_bed.json, byte-identical on a rerun; a tolerance it
 * misses makes the run FAIL; an unwritable output folder and a bad file are
 * errors with one line.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "soil_bed_run.h"

#define DIR       "build/tests/sil/harness/soil_bed"
#define FILE_YAML DIR "_t.yaml"

/* A short bed: one slip at 0.2 rad/s, `extra` appended. The ramp at 0.5 rad/s^2 is over by 0.5 s; the
 * rate loop overshoots by 10 % there and settles within 0.1 % by 2.5 s (the wheel sinking in at the start
 * winds its integrator up). */
static void load(const char *extra, soil_bed_scenario_t *sc)
{
    FILE *fp = fopen(FILE_YAML, "w");
    assert_non_null(fp);
    fprintf(fp,
            "name: short bed\nkind: soil_bed\nrover: exomars\nsoil: dry_sand_lll\nload_n: 185\n"
            "wheel_rate_radps: 0.2\nslips: [0.3]\nsettle_s: 2.5\naverage_s: 0.5\n%s",
            extra);
    fclose(fp);
    char err[1024] = "";
    if (soil_bed_scenario_load(FILE_YAML, sc, err, sizeof err) != 0) {
        fail_msg("%s", err);
    }
}

/* The whole file at path, NUL-terminated (caller frees). */
static char *slurp(const char *path)
{
    FILE *fp = fopen(path, "rb");
    assert_non_null(fp);
    fseek(fp, 0, SEEK_END);
    const long n = ftell(fp);
    rewind(fp);
    char *buf = calloc(1U, (size_t)n + 1U);
    assert_non_null(buf);
    assert_int_equal(fread(buf, 1U, (size_t)n, fp), (size_t)n);
    fclose(fp);
    return buf;
}

static void bed_settles_on_the_model_with_the_ade_driving(void **state)
{
    (void)state;
    soil_bed_scenario_t sc;
    load("tolerance_percent: 3\n", &sc);
    soil_bed_result_t r;
    char err[1024] = "";
    assert_int_equal(soil_bed_run(&sc, DIR "/a", &r, err, sizeof err), 0);
    assert_true(r.pass);
    assert_int_equal(r.n, 1);
    const soil_bed_point_t *p = &r.pt[0];
    assert_true(fabs(p->slip - 0.3) < 1e-3);
    assert_true(fabs(p->wheel_rate_radps - 0.2) < 1e-3); /* the ADE's rate loop holds the command */
    assert_true(p->current_a > 0.1 && p->current_a < 1.5);
    assert_true(fabs(p->dp_err_pct_load) < 0.1 && fabs(p->torque_err_pct) < 0.1 &&
                fabs(p->sinkage_err_pct) < 0.1);
    assert_true(r.sim_s == 3.0);
    char *csv = slurp(DIR "/a/signals.csv");
    assert_true(strncmp(csv, "slip_set,time_s,wheel_rate_radps,", 33) == 0);
    size_t lines = 0U;
    for (const char *c = csv; *c != '\0'; c++) {
        lines += *c == '\n' ? 1U : 0U;
    }
    assert_int_equal(lines, 1U + 300U); /* the header, then every 10 ms of 3 s */
    free(csv);
}

static void rerun_is_byte_identical(void **state)
{
    (void)state;
    soil_bed_scenario_t sc;
    load("", &sc);
    soil_bed_result_t r;
    char err[1024] = "";
    assert_int_equal(soil_bed_run(&sc, DIR "/b1", &r, err, sizeof err), 0);
    assert_int_equal(soil_bed_run(&sc, DIR "/b2", &r, err, sizeof err), 0);
    static const char *const files[] = { "signals.csv", "soil_bed.json" };
    for (size_t i = 0U; i < 2U; i++) {
        char a[256];
        char b[256];
        snprintf(a, sizeof a, DIR "/b1/%s", files[i]);
        snprintf(b, sizeof b, DIR "/b2/%s", files[i]);
        char *x = slurp(a);
        char *y = slurp(b);
        assert_string_equal(x, y);
        free(x);
        free(y);
    }
}

static void a_missed_tolerance_fails_the_run(void **state)
{
    (void)state;
    load("tolerance_percent: 0.000001\n", &(soil_bed_scenario_t){ 0 });
    harness_options_t opt;
    harness_options_default(&opt);
    opt.out_dir = DIR "/c";
    opt.quiet = true;
    harness_result_t res;
    char err[1024] = "";
    assert_int_equal(soil_bed_harness_run(FILE_YAML, &opt, &res, err, sizeof err), HARNESS_FAIL);
    assert_int_equal(res.expectations, 1);
    assert_int_equal(res.failed, 1);
}

static void unwritable_output_folder_is_an_error(void **state)
{
    (void)state;
    soil_bed_scenario_t sc;
    load("", &sc);
    FILE *fp = fopen(DIR "_plain_file", "w"); /* a file where the folder's parent should be */
    assert_non_null(fp);
    fclose(fp);
    soil_bed_result_t r;
    char err[1024] = "";
    assert_int_equal(soil_bed_run(&sc, DIR "_plain_file/out", &r, err, sizeof err), -1);
    assert_non_null(strstr(err, "signals.csv"));
}

static void bad_file_is_an_error_with_its_position(void **state)
{
    (void)state;
    FILE *fp = fopen(FILE_YAML, "w");
    assert_non_null(fp);
    fputs("name: bad\nkind: soil_bed\nrover: exomars\nsoil: dry_sand_lll\nload_n: 0\n", fp);
    fclose(fp);
    harness_options_t opt;
    harness_options_default(&opt);
    opt.out_dir = DIR "/d";
    harness_result_t res;
    char err[1024] = "";
    assert_int_equal(soil_bed_harness_run(FILE_YAML, &opt, &res, err, sizeof err), HARNESS_ERROR);
    assert_non_null(strstr(err, FILE_YAML ":5:"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(bed_settles_on_the_model_with_the_ade_driving),
        cmocka_unit_test(rerun_is_byte_identical),
        cmocka_unit_test(a_missed_tolerance_fails_the_run),
        cmocka_unit_test(unwritable_output_folder_is_an_error),
        cmocka_unit_test(bad_file_is_an_error_with_its_position),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
