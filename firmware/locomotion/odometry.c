/*
 * odometry.c — least-squares rigid-body fit of the measured wheel velocities.
 */
#include "odometry.h"

#include <math.h>
#include <stddef.h>

/* Below this spread (m^2) the used wheels cannot separate rotation from translation. */
#define LOCO_MIN_SPREAD_M2 1.0e-6f

static bool odo_wheel_used(uint8_t mask, uint32_t i)
{
    return ((((uint32_t)mask) >> i) & 1U) != 0U;
}

static bool odo_geometry_ok(const loco_geometry_t *g)
{
    bool ok = isfinite(g->wheel_radius_m) && (g->wheel_radius_m > 0.0f);
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        if (!isfinite(g->x_m[i]) || !isfinite(g->y_m[i])) {
            ok = false;
        }
    }
    return ok;
}

loco_status_t loco_odometry_estimate(const loco_geometry_t *geom, const loco_wheels_t *meas,
                                     uint8_t wheel_mask, loco_odometry_t *out)
{
    if ((geom == NULL) || (meas == NULL) || (out == NULL)) {
        return LOCO_ERR_NULL;
    }
    if (!odo_geometry_ok(geom)) {
        return LOCO_ERR_BAD_GEOMETRY;
    }
    float ux[LOCO_WHEEL_COUNT] = {0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
    float uy[LOCO_WHEEL_COUNT] = {0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
    float n = 0.0f;
    float cx_m = 0.0f;
    float cy_m = 0.0f;
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        if (odo_wheel_used(wheel_mask, i)) {
            if (!isfinite(meas->steer_rad[i]) || !isfinite(meas->rate_radps[i])) {
                return LOCO_ERR_NOT_FINITE;
            }
            const float speed_mps = meas->rate_radps[i] * geom->wheel_radius_m;
            ux[i] = speed_mps * cosf(meas->steer_rad[i]);
            uy[i] = speed_mps * sinf(meas->steer_rad[i]);
            n += 1.0f;
            cx_m += geom->x_m[i];
            cy_m += geom->y_m[i];
        }
    }
    if (n < 2.0f) {
        return LOCO_ERR_DEGENERATE;
    }
    cx_m /= n;
    cy_m /= n;

    /* About the centroid of the used wheels the normal equations decouple:
     * translation is the mean velocity, rotation the moment over the spread. */
    float sum_ux = 0.0f;
    float sum_uy = 0.0f;
    float moment_m2ps = 0.0f;
    float spread_m2 = 0.0f;
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        if (odo_wheel_used(wheel_mask, i)) {
            const float dx_m = geom->x_m[i] - cx_m;
            const float dy_m = geom->y_m[i] - cy_m;
            sum_ux += ux[i];
            sum_uy += uy[i];
            moment_m2ps += (dx_m * uy[i]) - (dy_m * ux[i]);
            spread_m2 += (dx_m * dx_m) + (dy_m * dy_m);
        }
    }
    if (spread_m2 < LOCO_MIN_SPREAD_M2) {
        return LOCO_ERR_DEGENERATE;
    }
    const float omega_radps = moment_m2ps / spread_m2;
    const float vcx_mps = sum_ux / n;
    const float vcy_mps = sum_uy / n;

    float sq_sum = 0.0f;
    uint8_t used = 0U;
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        if (odo_wheel_used(wheel_mask, i)) {
            const float ex = ux[i] - (vcx_mps - (omega_radps * (geom->y_m[i] - cy_m)));
            const float ey = uy[i] - (vcy_mps + (omega_radps * (geom->x_m[i] - cx_m)));
            sq_sum += (ex * ex) + (ey * ey);
            used++;
        }
    }
    out->twist.vx_mps = vcx_mps + (omega_radps * cy_m);
    out->twist.vy_mps = vcy_mps - (omega_radps * cx_m);
    out->twist.yaw_rate_radps = omega_radps;
    out->residual_rms_mps = sqrtf(sq_sum / n);
    out->wheels_used = used;
    return LOCO_OK;
}
