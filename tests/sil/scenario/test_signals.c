/*
 * Tests of sil/scenario/signals: the path length that both the distance
 * expectation and summary.json's distance_m read (sig_path_length_m), on a
 * table held in memory only. The path is made of 3-4-5 steps so that every
 * sum is exact. And the CSV: the soil columns (issue 16) come only with
 * sig_open_soil(..., true), after seq_state.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "signals.h"

/* (0,0) -> (3,4) -> (3,4) (standing still) -> (6,8) -> (6,3): steps 5, 0, 5, 5. */
static const double PATH_XY[][2] = { { 0, 0 }, { 3, 4 }, { 3, 4 }, { 6, 8 }, { 6, 3 } };
#define PATH_ROWS (sizeof PATH_XY / sizeof PATH_XY[0])

static int setup(void **state)
{
    static sig_table_t t;
    if (sig_open(&t, NULL) != 0) {
        return -1;
    }
    for (size_t i = 0; i < PATH_ROWS; i++) {
        sig_row_t row;
        memset(&row, 0, sizeof row);
        row.t_s = (double)i;
        row.x_m = PATH_XY[i][0];
        row.y_m = PATH_XY[i][1];
        if (sig_append(&t, &row) != 0) {
            return -1;
        }
    }
    *state = &t;
    return 0;
}

static int teardown(void **state)
{
    return sig_close(*state);
}

static void path_length_sums_the_steps_of_the_whole_table(void **state)
{
    const sig_table_t *t = *state;
    assert_int_equal(t->n, PATH_ROWS);
    assert_true(sig_path_length_m(t, 0, t->n - 1) == 15.0);
}

static void path_length_of_a_window_counts_only_its_own_steps(void **state)
{
    const sig_table_t *t = *state;
    assert_true(sig_path_length_m(t, 1, 3) == 5.0);
    assert_true(sig_path_length_m(t, 3, 4) == 5.0);
}

static void path_length_of_a_single_row_or_a_standstill_is_zero(void **state)
{
    const sig_table_t *t = *state;
    assert_true(sig_path_length_m(t, 2, 2) == 0.0);
    assert_true(sig_path_length_m(t, 1, 2) == 0.0);
    /* an empty window (i1 before i0) is no path either */
    assert_true(sig_path_length_m(t, 3, 1) == 0.0);
}

/* Writes one row to a CSV opened with or without soil columns; returns the
 * header and the row in buf. */
static void csv_of_one_row(bool soil, char *buf, size_t len)
{
    const char *path = "build/tests/sil/scenario/signals_soil_t.csv";
    sig_table_t t;
    assert_int_equal(sig_open_soil(&t, path, soil), 0);
    sig_row_t row;
    memset(&row, 0, sizeof row);
    row.seq_state = 3;
    row.sinkage_m[0] = 0.0375;
    row.slip[5] = 0.5;
    assert_int_equal(sig_append(&t, &row), 0);
    assert_int_equal(sig_close(&t), 0);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    size_t n = fread(buf, 1, len - 1, f);
    buf[n] = '\0';
    fclose(f);
}

static void soil_columns_follow_seq_state_only_when_asked(void **state)
{
    (void)state;
    static char with[8192];
    static char without[8192];
    csv_of_one_row(true, with, sizeof with);
    csv_of_one_row(false, without, sizeof without);
    assert_non_null(strstr(with, ",seq_state,sinkage_FL_m,slip_FL,sinkage_FR_m,"));
    assert_non_null(strstr(with, ",slip_RR\n"));
    assert_non_null(strstr(with, ",3,0.0375,0,0,0,"));
    assert_non_null(strstr(with, ",0,0.5\n"));
    assert_null(strstr(without, "sinkage"));
    assert_non_null(strstr(without, ",seq_state\n"));
    assert_non_null(strstr(without, ",3\n"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(path_length_sums_the_steps_of_the_whole_table),
        cmocka_unit_test(path_length_of_a_window_counts_only_its_own_steps),
        cmocka_unit_test(path_length_of_a_single_row_or_a_standstill_is_zero),
        cmocka_unit_test(soil_columns_follow_seq_state_only_when_asked),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
