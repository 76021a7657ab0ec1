/*
 * campaign_sweep_observe.h — the per-tick recorder of a sweep episode: the
 * named axis's commanded target (the ADE's command in force), its response
 * from the plant truth (wheel rate or steering angle) and its motor current,
 * at every 1 ms tick; at the end the step metrics (step_metrics.h) and a
 * decimated copy of the response for the family-of-curves plot.
 *
 * The step: the first change of the target at or after the sweep's step_s
 * (campaign_sweep.h), from the target before it (0 before any command).
 * The recorder only reads the tick view (harness.h), so a run observed by
 * it gives the same logs as one without.
 */
#ifndef CAMPAIGN_SWEEP_OBSERVE_H
#define CAMPAIGN_SWEEP_OBSERVE_H

#include <stdbool.h>
#include <stddef.h>

#include "campaign_sweep.h"
#include "harness.h"
#include "step_metrics.h"

#define CSWEEP_TRACE_N 400 /* samples kept per episode for the plot */

/* What a sweep episode gives (part of campaign_result_t). */
typedef struct {
    bool valid; /* the step was seen and the metrics computed */
    double t_step_s, y0, y_final;
    step_metrics_t m;
    unsigned n;  /* trace samples */
    double dt_s; /* their spacing, from t = 0 */
    float y[CSWEEP_TRACE_N];
    float i_a[CSWEEP_TRACE_N];
} csweep_result_t;

typedef struct {
    const campaign_sweep_t *s;
    double *t, *y, *i_a;
    size_t n, cap;
    double target; /* in force */
    bool stepped;
    double t_step_s, y0, y_final;
} csweep_obs_t;

/* For a run of duration_s; 0, or -1 out of memory. */
int csweep_obs_init(csweep_obs_t *o, const campaign_sweep_t *s, double duration_s);
void csweep_obs_tick(csweep_obs_t *o, const harness_tick_view_t *v);
/* The metrics and the decimated trace into *out; frees the buffers. */
void csweep_obs_finish(csweep_obs_t *o, csweep_result_t *out);
void csweep_obs_free(csweep_obs_t *o);

#endif /* CAMPAIGN_SWEEP_OBSERVE_H */
