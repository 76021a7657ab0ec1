/* campaign_sweep_observe.c — the step-response recorder of a sweep episode; see campaign_sweep_observe.h. */
#include "campaign_sweep_observe.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ade.h"

int csweep_obs_init(csweep_obs_t *o, const campaign_sweep_t *s, double duration_s)
{
    memset(o, 0, sizeof *o);
    o->s = s;
    o->cap = (size_t)(duration_s * 1000.0) + 2;
    o->t = malloc(o->cap * sizeof *o->t);
    o->y = malloc(o->cap * sizeof *o->y);
    o->i_a = malloc(o->cap * sizeof *o->i_a);
    if (!o->t || !o->y || !o->i_a) {
        csweep_obs_free(o);
        return -1;
    }
    return 0;
}

void csweep_obs_free(csweep_obs_t *o)
{
    free(o->t);
    free(o->y);
    free(o->i_a);
    o->t = o->y = o->i_a = NULL;
    o->n = o->cap = 0;
}

/* The command in force on the named axis: ADE-L holds the left wheels (FL ML RL), ADE-R the right ones;
 * axes 0..2 are DRV front to rear, 3..5 STR (fw_config.h). */
static bool axis_target(const csweep_obs_t *o, const harness_tick_view_t *v, double *target)
{
    const ade_t *ade = v->ade[o->s->wheel % 2];
    const unsigned axis = (unsigned)(o->s->wheel / 2) + (o->s->steer_axis ? 3U : 0U);
    if (!ade || !ade->has_cmd[axis]) {
        return false;
    }
    *target = ade->last_cmd[axis].target;
    return true;
}

void csweep_obs_tick(csweep_obs_t *o, const harness_tick_view_t *v)
{
    const int w = o->s->wheel;
    double target = o->target;
    if (axis_target(o, v, &target) && !o->stepped && target != o->target && v->t_s >= o->s->step_s) {
        o->stepped = true;
        o->t_step_s = v->t_s;
        o->y0 = o->target;
        o->y_final = target;
    }
    o->target = target;
    if (o->n < o->cap) {
        o->t[o->n] = v->t_s;
        o->y[o->n] = o->s->steer_axis ? v->truth->steer_angle_rad[w] : v->truth->wheel_rate_radps[w];
        o->i_a[o->n] = o->s->steer_axis ? v->truth->steer_current_a[w] : v->truth->drive_current_a[w];
        o->n++;
    }
}

void csweep_obs_finish(csweep_obs_t *o, csweep_result_t *out)
{
    memset(out, 0, sizeof *out);
    if (o->stepped) {
        const step_spec_t spec = { o->t_step_s, o->y0, o->y_final, o->s->tail_s };
        out->valid = step_metrics_compute(o->t, o->y, o->i_a, o->n, &spec, &out->m) == 0;
        out->t_step_s = o->t_step_s;
        out->y0 = o->y0;
        out->y_final = o->y_final;
    }
    /* Every stride-th tick, so that the whole run fits CSWEEP_TRACE_N samples. */
    const size_t stride = o->n / CSWEEP_TRACE_N + 1;
    for (size_t k = 0; k < o->n && out->n < CSWEEP_TRACE_N; k += stride) {
        out->y[out->n] = (float)o->y[k];
        out->i_a[out->n] = (float)o->i_a[k];
        out->n++;
    }
    out->dt_s = 1e-3 * (double)stride;
    csweep_obs_free(o);
}
