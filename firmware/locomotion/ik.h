/*
 * ik.h — rover geometry and inverse kinematics of every manoeuvre.
 *
 * The one rule (docs/reference.md §2): the rover moves as a rigid body with the
 * planar velocity (twist) t = (vx, vy, omega) at its origin; wheel i at p_i
 * then moves with v_i = (vx - omega*y_i, vy + omega*x_i). Its steering angle
 * is the direction of v_i folded into [-pi/2, pi/2] (the rate changes sign when
 * folded) and its rate is |v_i| / r with that sign. Rotation at omega about an
 * ICR c is the twist omega*(y_c, -x_c, 1); a translation is (vx, vy, 0).
 *
 * Wheel directions must not depend on the size of the motion (a zero-speed
 * Ackermann command still steers the wheels), so the rule is evaluated on a
 * motion *shape* (the twist per unit of speed or yaw rate) and then scaled by
 * the signed speed (m/s) or yaw rate (rad/s). Every manoeuvre below only picks
 * a shape and a scale: conventional Ackermann, for instance, is rotation about
 * (0, a*cot(phi)) written as the twist (1, 0, tan(phi)/a) per unit CM speed,
 * which is finite and continuous through phi = 0 (no division by zero).
 *
 * Limits are applied by clamping, in this order, each clamp setting its
 * LOCO_WARN_* bit: the command's own limit (heading, speed, crab angle/speed,
 * yaw rate), then the steering joint limit (heading, ICR or crab angle moved
 * just enough that no wheel needs more than max_steer_rad), then the wheel rate
 * limit (the whole motion slowed uniformly, which keeps every wheel consistent
 * with the same ICR). Inputs that cannot be clamped into something meaningful
 * are rejected with a LOCO_ERR_* code.
 */
#ifndef LOCO_IK_H
#define LOCO_IK_H

#include "loco_types.h"

/** Largest ICR coordinate accepted (m); farther than this, command STRAIGHT or CRAB. */
#define LOCO_ICR_MAX_M 1.0e6f

/** A wheel closer than this (m per unit scale) to the ICR is treated as on it: steer 0, rate 0. */
#define LOCO_ON_ICR_M 1.0e-6f

/** Rounding slack (rad) allowed when checking computed angles against max_steer_rad. */
#define LOCO_STEER_SLACK_RAD 1.0e-5f

/** Output of the IK. */
typedef struct {
    loco_wheels_t wheels;       /**< steering targets (rad) and wheel rate targets (rad/s) */
    loco_twist_t twist;         /**< the rover body velocity these wheels produce, at the origin */
    float scale;                /**< effective speed (m/s) or yaw rate (rad/s) after every clamp */
    loco_manoeuvre_t effective; /**< the command after clamping (loco_ik_manoeuvre only) */
    uint32_t warnings;          /**< LOCO_WARN_* bits of the clamps applied */
} loco_ik_result_t;

/**
 * The dimensions loco_geometry_init builds a geometry from. Taken through a
 * pointer, like every float input of the library, so that each is judged on
 * its bit pattern (loco_float.h) before it is read as a float.
 */
typedef struct {
    float track_m;        /**< w in [LOCO_MIN_LENGTH_M, LOCO_MAX_LENGTH_M] (loco_float.h) */
    float front_m;        /**< a, likewise (middle axle to front axle) */
    float rear_m;         /**< b, likewise (middle axle to rear axle) */
    float wheel_radius_m; /**< r in [LOCO_MIN_LENGTH_M, LOCO_MAX_WHEEL_RADIUS_M] */
} loco_geometry_dims_t;

/**
 * Builds the geometry of a six-wheel rover with wheels at
 * FL (a, w/2), FR (a, -w/2), ML (0, w/2), MR (0, -w/2), RL (-b, w/2), RR (-b, -w/2).
 *
 * @param geom  output, written only on LOCO_OK
 * @param dims  w, a, b and r (loco_geometry_dims_t), any bit pattern
 * @return LOCO_OK; LOCO_ERR_NULL (geom or dims); LOCO_ERR_NOT_FINITE;
 *         LOCO_ERR_BAD_GEOMETRY (a value out of range)
 */
loco_status_t loco_geometry_init(loco_geometry_t *geom, const loco_geometry_dims_t *dims);

/**
 * Checks a rover description against its physical ranges (loco_float.h):
 * geometry finite, track, axle distances and wheel radius in
 * [LOCO_MIN_LENGTH_M, max], every wheel position within LOCO_MAX_LENGTH_M;
 * limits 0 <= max_heading_rad < pi/2, 0 <= max_crab_angle_rad <= pi/2,
 * LOCO_MIN_STEER_RAD <= max_steer_rad <= pi/2, max_wheel_rate_radps in
 * [LOCO_MIN_WHEEL_RATE_RADPS, LOCO_MAX_WHEEL_RATE_RADPS], the speed limits in
 * [0, LOCO_MAX_SPEED_MPS], the yaw rate limit in [0, LOCO_MAX_YAW_RATE_RADPS];
 * and a known speed reference.
 *
 * @return LOCO_OK; LOCO_ERR_NULL; LOCO_ERR_NOT_FINITE; LOCO_ERR_BAD_GEOMETRY;
 *         LOCO_ERR_BAD_LIMITS; LOCO_ERR_BAD_KIND (speed_ref)
 */
loco_status_t loco_rover_validate(const loco_rover_t *rover);

/**
 * loco_rover_validate, and a copy of the rover in *out made through the
 * checks (the same values, bit for bit); *out is meaningful only on LOCO_OK.
 * The library works on such copies only (make prove).
 */
loco_status_t loco_rover_check(const loco_rover_t *rover, loco_rover_t *out);

/**
 * Motion shape of a rotation about the ICR (*icr_x_m, *icr_y_m): the twist at
 * the origin per rad/s of yaw rate, (y_c, -x_c, 1), in m (per rad/s).
 *
 * @return LOCO_OK; LOCO_ERR_NULL (any pointer, *out untouched);
 *         LOCO_ERR_NOT_FINITE (a coordinate is NaN or infinite: *out = 0)
 */
loco_status_t loco_twist_about_icr(const float *icr_x_m, const float *icr_y_m, loco_twist_t *out);

/**
 * Motion shape of a translation in the direction *angle_rad from the rover x
 * axis (positive towards +y): (cos, sin, 0) per m/s.
 *
 * @return LOCO_OK; LOCO_ERR_NULL (either pointer, *out untouched);
 *         LOCO_ERR_NOT_FINITE (the angle is NaN or infinite: *out = 0)
 */
loco_status_t loco_twist_translation(const float *angle_rad, loco_twist_t *out);

/**
 * The general rule: wheel steering angles and rates for the motion
 * shape * scale. Applies the steering joint limit (as a check) and the wheel
 * rate limit (as a uniform clamp of scale, LOCO_WARN_WHEEL_RATE).
 * out->effective is left untouched; every other field of out is written.
 *
 * @param rover  validated with loco_rover_validate() by this call
 * @param shape  twist per unit scale; all components finite, |.| <= LOCO_MAX_SHAPE
 * @param scale  signed speed (m/s) or yaw rate (rad/s), finite, |.| <= LOCO_MAX_SCALE
 *               (taken from memory: any bit pattern is judged, loco_float.h)
 * @return LOCO_OK; LOCO_ERR_NULL; LOCO_ERR_NOT_FINITE; LOCO_ERR_BAD_PARAM
 *         (a component or the scale out of range); errors of
 *         loco_rover_validate; LOCO_ERR_STEER_LIMIT (a wheel would need more
 *         than max_steer_rad; out untouched)
 */
loco_status_t loco_ik_solve(const loco_rover_t *rover, const loco_twist_t *shape, const float *scale,
                            loco_ik_result_t *out);

/**
 * Wheel commands for a rover-level manoeuvre (see loco_manoeuvre_t for the
 * fields each kind reads and their signs).
 *
 * - STOP: rates 0, steering held at hold_steer_rad (NULL: all 0).
 * - STRAIGHT: heading 0, all rates v/r.
 * - ACKERMANN: virtual wheel at the front axle centre with heading phi;
 *   ICR at (0, a*cot(phi)); speed at the CM (omega = v*tan(phi)/a) or at the
 *   virtual wheel (omega = v*sin(phi)/a), per rover->speed_ref; middle wheels
 *   do not steer. phi = 0 is straight.
 * - GENERIC_ACKERMANN: ICR with |y_c| beyond the wheel band (left of the left
 *   wheels or right of the right wheels, as on ExoMars), speed commanded at
 *   the control point, which must lie inside the wheel footprint (the
 *   bounding box of the wheel centres). Positive speed moves the control
 *   point forward. The joint limit moves the ICR outward along y.
 * - POINT_TURN: ICR at the origin, command is the yaw rate.
 * - GENERIC_POINT_TURN: ICR inside the footprint (boundary included).
 * - CRAB: all wheels at the crab angle, all rates v/r.
 *
 * @param hold_steer_rad  STOP only: angles to hold; may be NULL
 * @param out             written only on LOCO_OK
 * @return LOCO_OK; LOCO_ERR_NULL; LOCO_ERR_NOT_FINITE (a field of the kind or a
 *         hold angle); LOCO_ERR_BAD_KIND; LOCO_ERR_BAD_PARAM (negative
 *         end_distance_m / end_rotation_rad of a kind that reads it, or one
 *         over LOCO_MAX_END_DISTANCE_M / LOCO_MAX_END_ROTATION_RAD;
 *         |ICR| > LOCO_ICR_MAX_M of a generic Ackermann);
 *         LOCO_ERR_ICR_INSIDE (also an ICR within LOCO_ON_ICR_M of the
 *         control point); LOCO_ERR_ICR_OUTSIDE; LOCO_ERR_CONTROL_POINT;
 *         LOCO_ERR_STEER_LIMIT (a point turn the joints cannot reach);
 *         errors of loco_rover_validate
 */
loco_status_t loco_ik_manoeuvre(const loco_rover_t *rover, const loco_manoeuvre_t *cmd,
                                const float hold_steer_rad[LOCO_WHEEL_COUNT], loco_ik_result_t *out);

/** Human-readable name of a status code (static string; "unknown" if out of range). */
const char *loco_status_name(loco_status_t status);

#endif /* LOCO_IK_H */
