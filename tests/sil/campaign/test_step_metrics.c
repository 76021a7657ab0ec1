/*
 * Tests of the step-response metrics (step_metrics.h) on responses whose
 * metrics are known in closed form: a first-order lag (rise tau·ln 9,
 * settling tau·ln 50, no overshoot), an underdamped second-order system
 * (overshoot exp(−pi·zeta/sqrt(1 − zeta²))), a response that stops short
 * (steady-state error, never settles), and the error paths.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <stdlib.h>
#include <cmocka.h>

#include "step_metrics.h"

#define N  6001 /* 0 .. 6 s at 1 ms */
#define DT 1e-3

static double t[N], y[N], cur[N];

/* y = y0 + a·(1 − exp(−(t − ts)/tau)) after ts; the current a decaying pulse peaking at 0.8 A. */
static void first_order(double ts, double y0, double a, double tau)
{
    for (size_t k = 0; k < N; k++) {
        t[k] = k * DT;
        const double s = t[k] - ts;
        y[k] = s < 0 ? y0 : y0 + a * (1.0 - exp(-s / tau));
        cur[k] = s < 0 ? 0.0 : -0.8 * exp(-s / tau);
    }
}

static void second_order(double ts, double wn, double zeta)
{
    const double wd = wn * sqrt(1.0 - zeta * zeta), phi = acos(zeta);
    for (size_t k = 0; k < N; k++) {
        t[k] = k * DT;
        const double s = t[k] - ts;
        y[k] = s < 0 ? 0.0 : 1.0 - exp(-zeta * wn * s) * sin(wd * s + phi) / sqrt(1.0 - zeta * zeta);
        cur[k] = 0.0;
    }
}

static void test_first_order_lag_rises_in_tau_ln9_and_settles_in_tau_ln50(void **state)
{
    (void)state;
    const double tau = 0.2;
    first_order(1.0, 0.0, 0.21, tau);
    const step_spec_t s = { 1.0, 0.0, 0.21, 0.5 };
    step_metrics_t m;
    assert_int_equal(step_metrics_compute(t, y, cur, N, &s, &m), 0);
    assert_true(fabs(m.rise_s - tau * log(9.0)) < 2e-4);
    assert_true(fabs(m.settling_s - tau * log(50.0)) < 2e-3);
    assert_true(m.overshoot_pct == 0.0);
    assert_true(fabs(m.sse) < 1e-6);
    assert_true(fabs(m.peak_current_a - 0.8) < 1e-9);
    assert_true(m.ripple_a < 1e-9); /* exp(-20) at the tail: no ripple */
}

static void test_a_negative_step_is_measured_like_a_positive_one(void **state)
{
    (void)state;
    const double tau = 0.1;
    first_order(0.5, 0.5, -0.5, tau);
    const step_spec_t s = { 0.5, 0.5, 0.0, 0.5 };
    step_metrics_t m;
    assert_int_equal(step_metrics_compute(t, y, cur, N, &s, &m), 0);
    assert_true(fabs(m.rise_s - tau * log(9.0)) < 2e-4);
    assert_true(fabs(m.settling_s - tau * log(50.0)) < 2e-3);
}

static void test_underdamped_second_order_overshoot_matches_the_formula(void **state)
{
    (void)state;
    const double zeta = 0.5, wn = 10.0;
    second_order(1.0, wn, zeta);
    const step_spec_t s = { 1.0, 0.0, 1.0, 0.5 };
    step_metrics_t m;
    assert_int_equal(step_metrics_compute(t, y, cur, N, &s, &m), 0);
    const double os = 100.0 * exp(-M_PI * zeta / sqrt(1.0 - zeta * zeta)); /* 16.30 % */
    assert_true(fabs(m.overshoot_pct - os) < 0.01);
    /* The 2 % envelope exp(-zeta wn t)/sqrt(1-zeta^2) = 0.02 bounds the settling time from above. */
    assert_true(m.settling_s > 0.5 &&
                m.settling_s <= -log(0.02 * sqrt(1.0 - zeta * zeta)) / (zeta * wn) + 1e-3);
    assert_true(m.rise_s > 0.1 && m.rise_s < 0.2); /* 0.164 s for zeta 0.5, wn 10 */
}

static void test_a_response_that_stops_short_has_a_steady_error_and_never_settles(void **state)
{
    (void)state;
    first_order(1.0, 0.0, 0.85, 0.1); /* ends at 85 % of the reference 1 */
    const step_spec_t s = { 1.0, 0.0, 1.0, 0.5 };
    step_metrics_t m;
    assert_int_equal(step_metrics_compute(t, y, cur, N, &s, &m), 0);
    assert_true(fabs(m.sse - 0.15) < 1e-6);
    assert_true(fabs(m.sse_pct - 15.0) < 1e-4);
    assert_true(isnan(m.settling_s));
    assert_true(isnan(m.rise_s)); /* 90 % is never reached */
}

static void test_ripple_is_the_standard_deviation_of_the_tail_current(void **state)
{
    (void)state;
    first_order(1.0, 0.0, 1.0, 0.1);
    for (size_t k = 0; k < N; k++) {
        cur[k] = 0.2 + ((k / 10) % 2 ? 0.05 : -0.05); /* a 0.05 A square wave about 0.2 A */
    }
    const step_spec_t s = { 1.0, 0.0, 1.0, 1.0 };
    step_metrics_t m;
    assert_int_equal(step_metrics_compute(t, y, cur, N, &s, &m), 0);
    assert_true(fabs(m.ripple_a - 0.05) < 1e-3);
    assert_true(fabs(m.peak_current_a - 0.25) < 1e-12);
}

static void test_a_response_already_at_its_target_has_settled_at_once(void **state)
{
    (void)state;
    first_order(0.0, 1.0, 0.0, 0.1);
    const step_spec_t s = { 2.0, 0.0, 1.0, 0.5 };
    step_metrics_t m;
    assert_int_equal(step_metrics_compute(t, y, cur, N, &s, &m), 0);
    assert_true(m.settling_s == 0.0);
    assert_true(m.rise_s == 0.0);
}

static void test_errors_leave_every_metric_nan(void **state)
{
    (void)state;
    first_order(1.0, 0.0, 1.0, 0.1);
    step_metrics_t m;
    const step_spec_t zero = { 1.0, 0.5, 0.5, 0.5 }, late = { 10.0, 0.0, 1.0, 0.5 },
                      ok = { 1.0, 0.0, 1.0, 0.5 };
    const step_spec_t bad_tail = { 1.0, 0.0, 1.0, -1.0 };
    assert_int_equal(step_metrics_compute(t, y, cur, N, &zero, &m), -1);
    assert_true(isnan(m.rise_s) && isnan(m.overshoot_pct) && isnan(m.peak_current_a));
    assert_int_equal(step_metrics_compute(t, y, cur, N, &late, &m), -1);
    assert_int_equal(step_metrics_compute(t, y, cur, 0, &ok, &m), -1);
    assert_int_equal(step_metrics_compute(NULL, y, cur, N, &ok, &m), -1);
    assert_int_equal(step_metrics_compute(t, y, cur, N, &bad_tail, &m), -1);
    assert_int_equal(step_metrics_compute(t, y, cur, N, NULL, &m), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_first_order_lag_rises_in_tau_ln9_and_settles_in_tau_ln50),
        cmocka_unit_test(test_a_negative_step_is_measured_like_a_positive_one),
        cmocka_unit_test(test_underdamped_second_order_overshoot_matches_the_formula),
        cmocka_unit_test(test_a_response_that_stops_short_has_a_steady_error_and_never_settles),
        cmocka_unit_test(test_ripple_is_the_standard_deviation_of_the_tail_current),
        cmocka_unit_test(test_a_response_already_at_its_target_has_settled_at_once),
        cmocka_unit_test(test_errors_leave_every_metric_nan),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
