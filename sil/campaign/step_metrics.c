/* step_metrics.c — rise, overshoot, settling, steady-state error and peak current of a step; see step_metrics.h. */
#include "step_metrics.h"

#include <math.h>
#include <stdint.h>

#define STEP_BAND 0.02 /* settling band: 2 % of the step */

/* Time at which the normalised response e first reaches level, interpolated; NaN if never. */
static double first_crossing(const double *t, const double *y, size_t first, size_t n, const step_spec_t *s,
                             double level)
{
    const double a = s->y_final - s->y0;
    double t_prev = t[first], e_prev = (y[first] - s->y0) / a;
    if (e_prev >= level) {
        return t_prev;
    }
    for (size_t k = first + 1; k < n; k++) {
        const double e = (y[k] - s->y0) / a;
        if (e >= level) {
            return t_prev + (t[k] - t_prev) * (level - e_prev) / (e - e_prev);
        }
        t_prev = t[k];
        e_prev = e;
    }
    return NAN;
}

static void overshoot_and_settling(const double *t, const double *y, size_t first, size_t n,
                                   const step_spec_t *s, step_metrics_t *m)
{
    const double a = s->y_final - s->y0;
    double e_max = -INFINITY;
    size_t last_out = SIZE_MAX; /* last sample outside the band */
    for (size_t k = first; k < n; k++) {
        const double e = (y[k] - s->y0) / a;
        e_max = e > e_max ? e : e_max;
        if (fabs(e - 1.0) > STEP_BAND) {
            last_out = k;
        }
    }
    m->overshoot_pct = e_max > 1.0 ? 100.0 * (e_max - 1.0) : 0.0;
    if (last_out == SIZE_MAX) {
        m->settling_s = 0.0;
    } else if (last_out + 1 < n) {
        m->settling_s = t[last_out + 1] - s->t_step_s;
    } else {
        m->settling_s = NAN;
    }
}

static void tail_and_current(const double *t, const double *y, const double *i_a, size_t first, size_t n,
                             const step_spec_t *s, step_metrics_t *m)
{
    const double t_from = t[n - 1] - s->tail_s;
    double sum = 0.0, sum_i = 0.0, sum_i2 = 0.0, peak = 0.0;
    size_t count = 0;
    for (size_t k = first; k < n; k++) {
        if (t[k] >= t_from) {
            sum += y[k];
            sum_i += i_a[k];
            sum_i2 += i_a[k] * i_a[k];
            count++;
        }
        peak = fabs(i_a[k]) > peak ? fabs(i_a[k]) : peak;
    }
    const double c = (double)count; /* >= 1: the last sample is in the tail */
    const double var = sum_i2 / c - (sum_i / c) * (sum_i / c);
    m->sse = s->y_final - sum / c;
    m->sse_pct = 100.0 * m->sse / (s->y_final - s->y0);
    m->peak_current_a = peak;
    m->ripple_a = var > 0.0 ? sqrt(var) : 0.0;
}

int step_metrics_compute(const double *t, const double *y, const double *i_a, size_t n, const step_spec_t *s,
                         step_metrics_t *m)
{
    m->rise_s = m->overshoot_pct = m->settling_s = m->sse = m->sse_pct = m->peak_current_a = m->ripple_a =
        NAN;
    if (!t || !y || !i_a || !s || n == 0 || !(s->y_final != s->y0) || !(s->tail_s >= 0.0)) {
        return -1;
    }
    size_t first = 0;
    while (first < n && t[first] < s->t_step_s) {
        first++;
    }
    if (first == n) {
        return -1;
    }
    const double t10 = first_crossing(t, y, first, n, s, 0.1);
    const double t90 = first_crossing(t, y, first, n, s, 0.9);
    m->rise_s = t90 - t10; /* NaN when either is */
    overshoot_and_settling(t, y, first, n, s, m);
    tail_and_current(t, y, i_a, first, n, s, m);
    return 0;
}
