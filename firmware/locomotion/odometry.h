/*
 * odometry.h — rover body velocity from measured wheel steering and rates
 * (forward kinematics, the inverse of ik.h).
 *
 * Each wheel i that is used contributes its measured velocity
 * u_i = rate_i * r * (cos steer_i, sin steer_i); the rigid-body model says
 * u_i = (vx - omega*y_i, vy + omega*x_i). The estimate is the least-squares
 * (vx, vy, omega) over the two components of every used wheel, obtained from
 * the 3x3 normal equations. With two or more wheels at distinct positions the
 * problem is well posed; the residual tells how far the wheels disagree
 * (slip, or wheels still steering).
 */
#ifndef LOCO_ODOMETRY_H
#define LOCO_ODOMETRY_H

#include "loco_types.h"

/** Mask with every wheel used. */
#define LOCO_ALL_WHEELS_MASK 0x3FU

/** Result of loco_odometry_estimate(). */
typedef struct {
    loco_twist_t twist;     /**< least-squares body velocity at the rover origin */
    float residual_rms_mps; /**< RMS of the per-wheel velocity misfit (m/s) */
    uint8_t wheels_used;    /**< number of wheels that entered the fit */
} loco_odometry_t;

/**
 * Estimates the rover body velocity from measured steering angles and wheel
 * rates.
 *
 * @param geom        rover geometry (wheel positions and radius) in the ranges
 *                    of loco_rover_validate (loco_float.h)
 * @param meas        measured steering angles (rad) and wheel rates (rad/s)
 * @param wheel_mask  bit i set: wheel i is used (bits above LOCO_WHEEL_COUNT ignored)
 * @param out         written only on LOCO_OK
 * @return LOCO_OK; LOCO_ERR_NULL; LOCO_ERR_BAD_GEOMETRY (r or a wheel
 *         position out of range or not finite); LOCO_ERR_NOT_FINITE (a used
 *         measurement); LOCO_ERR_BAD_TELEMETRY (a used wheel rate beyond
 *         LOCO_MAX_MEAS_RATE_RADPS);
 *         LOCO_ERR_DEGENERATE (fewer than two distinct used wheels)
 */
loco_status_t loco_odometry_estimate(const loco_geometry_t *geom, const loco_wheels_t *meas,
                                     uint8_t wheel_mask, loco_odometry_t *out);

#endif /* LOCO_ODOMETRY_H */
