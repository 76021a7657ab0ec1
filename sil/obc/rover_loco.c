/* rover_loco.c — rover_model_t -> locomotion library configuration. */
#include "rover_loco.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "axis_params.h"
#include "ik.h"

#define DEG_TO_RAD (M_PI / 180.0)

static float deg_to_rad(double deg)
{
    return (float)(deg * DEG_TO_RAD);
}

/* Farthest wheel centre from the origin: the wheel that sets a point turn's
 * fastest rim speed. */
static double farthest_wheel_m(const rover_model_t *cfg)
{
    double x[ROVER_WHEELS], y[ROVER_WHEELS], best = 0.0;
    rover_wheel_positions(cfg, x, y);
    for (int i = 0; i < ROVER_WHEELS; i++) {
        best = fmax(best, hypot(x[i], y[i]));
    }
    return best;
}

static void fill_limits(const rover_locomotion_t *l, float wheel_rate_radps, loco_limits_t *lim)
{
    lim->max_heading_rad = deg_to_rad(l->max_heading_deg);
    lim->max_speed_mps = (float)l->max_speed_mps;
    lim->max_crab_angle_rad = deg_to_rad(l->max_crab_deg);
    lim->max_crab_speed_mps = (float)l->crab_speed_mps;
    lim->crab_forward_only = true;
    lim->max_yaw_rate_radps = deg_to_rad(l->max_yaw_rate_degps);
    lim->max_steer_rad = (float)fmin(l->steer_joint_limit_rad, M_PI / 2.0);
    lim->max_wheel_rate_radps = wheel_rate_radps;
}

void rover_loco_slip_defaults(loco_slip_config_t *slip)
{
    slip->enabled = true;
    slip->threshold = LOCO_SLIP_DEFAULT_THRESHOLD;
    slip->hold_s = LOCO_SLIP_DEFAULT_HOLD_S;
    slip->window_s = LOCO_SLIP_DEFAULT_WINDOW_S;
    slip->min_distance_m = LOCO_SLIP_DEFAULT_MIN_DISTANCE_M;
    slip->min_rotation_rad = LOCO_SLIP_DEFAULT_MIN_ROTATION_RAD;
}

int rover_loco_from_config(const rover_model_t *cfg, rover_loco_t *out, char *err, size_t errlen)
{
    if (cfg == NULL || out == NULL) {
        snprintf(err, errlen, "rover_loco_from_config: NULL argument");
        return -1;
    }
    const char *src = cfg->source_path[0] != '\0' ? cfg->source_path : cfg->name;
    rover_loco_t r;
    memset(&r, 0, sizeof r);
    const rover_geometry_t *g = &cfg->geometry;
    const loco_geometry_dims_t dims = { (float)g->track_m, (float)g->front_m, (float)g->rear_m,
                                        (float)g->wheel_radius_m };
    loco_status_t st = loco_geometry_init(&r.rover.geometry, &dims);
    if (st != LOCO_OK) {
        snprintf(err, errlen, "%s: geometry rejected by the locomotion library: %s", src,
                 loco_status_name(st));
        return -1;
    }
    axis_params_t drv;
    (void)axis_params_default(AXIS_KIND_DRV, &drv);
    const rover_locomotion_t *l = &cfg->locomotion;
    fill_limits(l, drv.rate_max_radps, &r.rover.limits);
    r.rover.speed_ref = l->ackermann_speed_at == ROVER_SPEED_AT_VIRTUAL_WHEEL ? LOCO_SPEED_AT_VIRTUAL_WHEEL
                                                                              : LOCO_SPEED_AT_CM;
    st = loco_rover_validate(&r.rover);
    if (st != LOCO_OK) {
        snprintf(err, errlen, "%s: locomotion limits rejected by the locomotion library: %s", src,
                 loco_status_name(st));
        return -1;
    }
    r.seq.steer_tolerance_rad = deg_to_rad(l->steer_tolerance_deg);
    r.seq.max_accel_mps2 = (float)l->speed_rate_limit_mps2;
    r.seq.max_yaw_accel_radps2 = (float)(l->speed_rate_limit_mps2 / farthest_wheel_m(cfg));
    r.seq.max_heading_rate_radps = deg_to_rad(l->heading_rate_limit_degps);
    r.seq.bad_telemetry_limit = (uint16_t)ROVER_LOCO_BAD_TM_STEPS;
    rover_loco_slip_defaults(&r.seq.slip);
    /* loco_seq_init is the one authority on what a valid sequencer config is. */
    loco_seq_t probe;
    st = loco_seq_init(&probe, &r.rover, &r.seq);
    if (st != LOCO_OK) {
        snprintf(err, errlen, "%s: locomotion sequencer settings rejected: %s", src, loco_status_name(st));
        return -1;
    }
    r.steer_rate_radps = (float)l->max_steer_rate_radps;
    r.steer_accel_radps2 = (float)l->max_steer_accel_radps2;
    r.wheel_rate_radps = r.rover.limits.max_wheel_rate_radps;
    r.wheel_accel_radps2 = (float)l->max_wheel_accel_radps2;
    *out = r;
    return 0;
}
