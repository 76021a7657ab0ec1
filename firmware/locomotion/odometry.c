/**
 * @file odometry.c
 * @brief Least-squares rigid-body fit of the measured wheel velocities: the
 *        rover's twist from the wheels' rates and steering angles (odometry.h).
 */
#include "odometry.h"

#include <math.h>
#include <stddef.h>

#include "loco_float.h"

/* Below this spread (m^2) the used wheels cannot separate rotation from translation. */
#define LOCO_MIN_SPREAD_M2 1.0e-6f

static bool odo_wheel_used(uint8_t mask, uint32_t i)
{
    return ((((uint32_t)mask) >> i) & 1U) != 0U;
}

/* The checked copy of what the fit reads of a geometry (loco_float.h): the
 * wheel radius and positions in the ranges of loco_rover_validate. */
static bool odo_checked_geometry(const loco_geometry_t *g, loco_geometry_t *out)
{
    bool ok = loco_take_float(&g->wheel_radius_m, LOCO_MIN_LENGTH_M, LOCO_MAX_WHEEL_RADIUS_M,
                              LOCO_ERR_BAD_GEOMETRY, &out->wheel_radius_m) == LOCO_OK;
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        if (loco_take_float(&g->x_m[i], -LOCO_MAX_LENGTH_M, LOCO_MAX_LENGTH_M, LOCO_ERR_BAD_GEOMETRY,
                            &out->x_m[i]) != LOCO_OK) {
            ok = false;
        }
        if (loco_take_float(&g->y_m[i], -LOCO_MAX_LENGTH_M, LOCO_MAX_LENGTH_M, LOCO_ERR_BAD_GEOMETRY,
                            &out->y_m[i]) != LOCO_OK) {
            ok = false;
        }
    }
    return ok;
}

/* The checked measurement of wheel i: finite angle, finite rate within
 * LOCO_MAX_MEAS_RATE_RADPS (else LOCO_ERR_BAD_TELEMETRY). */
static loco_status_t odo_take_wheel(const loco_wheels_t *meas, uint32_t i, float *steer_rad,
                                    float *rate_radps)
{
    const loco_status_t st = loco_finite_copy(&meas->steer_rad[i], steer_rad) ? LOCO_OK : LOCO_ERR_NOT_FINITE;
    return loco_first_error(st,
                            loco_take_float(&meas->rate_radps[i], -LOCO_MAX_MEAS_RATE_RADPS,
                                            LOCO_MAX_MEAS_RATE_RADPS, LOCO_ERR_BAD_TELEMETRY, rate_radps));
}

/* The fit's working set: the used wheels' ground velocities, their centroid
 * and the rigid-body motion about it. */
typedef struct {
    float ux[LOCO_WHEEL_COUNT];
    float uy[LOCO_WHEEL_COUNT];
    float n;    /* number of used wheels */
    float cx_m; /* centroid of the used wheels */
    float cy_m;
    float omega_radps; /* yaw rate */
    float vcx_mps;     /* velocity of the centroid */
    float vcy_mps;
} odo_fit_t;

/* Ground velocity of each used wheel and the centroid of the used wheels. */
static loco_status_t odo_wheel_velocities(const loco_geometry_t *geom, const loco_wheels_t *meas,
                                          uint8_t wheel_mask, odo_fit_t *fit)
{
    loco_status_t st = LOCO_OK;
    for (uint32_t i = 0U; (i < LOCO_WHEEL_COUNT) && (st == LOCO_OK); i++) {
        if (odo_wheel_used(wheel_mask, i)) {
            float steer_rad = 0.0f;
            float rate_radps = 0.0f;
            st = odo_take_wheel(meas, i, &steer_rad, &rate_radps);
            if (st == LOCO_OK) {
                const float speed_mps = rate_radps * geom->wheel_radius_m;
                fit->ux[i] = speed_mps * cosf(steer_rad);
                fit->uy[i] = speed_mps * sinf(steer_rad);
                fit->n += 1.0f;
                fit->cx_m += geom->x_m[i];
                fit->cy_m += geom->y_m[i];
            }
        }
    }
    if ((st == LOCO_OK) && (fit->n < 2.0f)) {
        st = LOCO_ERR_DEGENERATE;
    }
    if (st == LOCO_OK) {
        fit->cx_m /= fit->n;
        fit->cy_m /= fit->n;
    }
    return st;
}

/* About the centroid of the used wheels the normal equations decouple:
 * translation is the mean velocity, rotation the moment over the spread. */
static loco_status_t odo_rigid_motion(const loco_geometry_t *geom, uint8_t wheel_mask, odo_fit_t *fit)
{
    loco_status_t st = LOCO_OK;
    float sum_ux = 0.0f;
    float sum_uy = 0.0f;
    float moment_m2ps = 0.0f;
    float spread_m2 = 0.0f;
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        if (odo_wheel_used(wheel_mask, i)) {
            const float dx_m = geom->x_m[i] - fit->cx_m;
            const float dy_m = geom->y_m[i] - fit->cy_m;
            sum_ux += fit->ux[i];
            sum_uy += fit->uy[i];
            moment_m2ps += (dx_m * fit->uy[i]) - (dy_m * fit->ux[i]);
            spread_m2 += (dx_m * dx_m) + (dy_m * dy_m);
        }
    }
    if (spread_m2 < LOCO_MIN_SPREAD_M2) {
        st = LOCO_ERR_DEGENERATE;
    } else {
        fit->omega_radps = moment_m2ps / spread_m2;
        fit->vcx_mps = sum_ux / fit->n;
        fit->vcy_mps = sum_uy / fit->n;
    }
    return st;
}

/* The twist about the body origin, the RMS misfit and the wheels used. */
static void odo_result(const loco_geometry_t *geom, uint8_t wheel_mask, const odo_fit_t *fit,
                       loco_odometry_t *out)
{
    float sq_sum = 0.0f;
    uint8_t used = 0U;
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        if (odo_wheel_used(wheel_mask, i)) {
            const float ex = fit->ux[i] - (fit->vcx_mps - (fit->omega_radps * (geom->y_m[i] - fit->cy_m)));
            const float ey = fit->uy[i] - (fit->vcy_mps + (fit->omega_radps * (geom->x_m[i] - fit->cx_m)));
            sq_sum += (ex * ex) + (ey * ey);
            used++;
        }
    }
    out->twist.vx_mps = fit->vcx_mps + (fit->omega_radps * fit->cy_m);
    out->twist.vy_mps = fit->vcy_mps - (fit->omega_radps * fit->cx_m);
    out->twist.yaw_rate_radps = fit->omega_radps;
    out->residual_rms_mps = sqrtf(sq_sum / fit->n);
    out->wheels_used = used;
}

loco_status_t loco_odometry_estimate(const loco_geometry_t *geom, const loco_wheels_t *meas,
                                     uint8_t wheel_mask, loco_odometry_t *out)
{
    loco_status_t st = LOCO_OK;
    odo_fit_t fit = { 0 };
    /* The fit reads only this checked copy (loco_float.h). */
    loco_geometry_t g = { 0 };
    if ((geom == NULL) || (meas == NULL) || (out == NULL)) {
        st = LOCO_ERR_NULL;
    } else if (!odo_checked_geometry(geom, &g)) {
        st = LOCO_ERR_BAD_GEOMETRY;
    } else {
        st = odo_wheel_velocities(&g, meas, wheel_mask, &fit);
    }
    if (st == LOCO_OK) {
        st = odo_rigid_motion(&g, wheel_mask, &fit);
    }
    if (st == LOCO_OK) {
        odo_result(&g, wheel_mask, &fit, out);
    }
    return st;
}
