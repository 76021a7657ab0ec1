/*
 * step_metrics.h — step-response metrics of one sampled axis response, for
 * the parameter sweeps of a campaign (campaign_sweep.h; the tuning runs of
 * the source §6.5.1 and §6.5.2, figures 6.8–6.11).
 *
 * The response y(t) of an axis to a step of its reference from y0 to y_final
 * at t_step is normalised as e(t) = (y(t) − y0) / (y_final − y0); only
 * samples at t >= t_step count:
 *   rise_s         t(e first reaches 0.9) − t(e first reaches 0.1), linearly
 *                  interpolated between samples; NaN when e never reaches 0.9
 *   overshoot_pct  100 · max(0, max e − 1)
 *   settling_s     from t_step to the sample after the last one outside
 *                  |e − 1| <= 0.02 (2 % band); NaN when the last sample is
 *                  outside it (not settled within the run)
 *   sse            y_final − mean(y) over the last tail_s of the samples
 *                  (steady-state error, the axis's unit), sse_pct = 100 · sse / (y_final − y0)
 *   peak_current_a max |i| after t_step
 *   ripple_a       standard deviation of i over the tail_s window: the current
 *                  noise the gains make of the sensor noise at steady state
 *
 * Error contract: step_metrics_compute returns 0, or -1 (no samples after
 * t_step, a zero step, NULL arrays) leaving *m all NaN.
 */
#ifndef STEP_METRICS_H
#define STEP_METRICS_H

#include <stddef.h>

typedef struct {
    double rise_s;
    double overshoot_pct;
    double settling_s;
    double sse;
    double sse_pct;
    double peak_current_a;
    double ripple_a;
} step_metrics_t;

/* The step: reference y0 before t_step_s, y_final from it; tail_s the steady-state window. */
typedef struct {
    double t_step_s;
    double y0;
    double y_final;
    double tail_s;
} step_spec_t;

/* t, y and i_a hold n samples in increasing t; see above. */
int step_metrics_compute(const double *t, const double *y, const double *i_a, size_t n, const step_spec_t *s,
                         step_metrics_t *m);

#endif /* STEP_METRICS_H */
