/*
 * loco_float.h — the locomotion library's one way to take a float input in:
 * a finiteness check on the bit pattern, and the physical ranges every input
 * is checked against (firmware/DEVIATIONS.md "Absence of runtime errors").
 *
 * Why on the bits: a comparison such as isfinite(x) or x < limit reads x as a
 * float, so a NaN or an infinity would already take part in an operation; the
 * exponent field is tested instead (all ones: not finite), and the value is
 * then rebuilt from its magnitude and sign bits, which gives the same value
 * bit for bit. The analyser (make prove) sees the copy as a finite float.
 */
#ifndef LOCO_FLOAT_H
#define LOCO_FLOAT_H

#include "loco_types.h"

/** Longest rover dimension accepted (m): track, axle distances, |wheel x|, |wheel y|. */
#define LOCO_MAX_LENGTH_M 100.0f
/** Shortest track, axle distance and wheel radius accepted (m). */
#define LOCO_MIN_LENGTH_M 1.0e-3f
/** Largest wheel radius accepted (m). */
#define LOCO_MAX_WHEEL_RADIUS_M 10.0f
/** Largest speed limit (m/s) and yaw rate limit (rad/s) accepted. */
#define LOCO_MAX_SPEED_MPS      100.0f
#define LOCO_MAX_YAW_RATE_RADPS 100.0f
/** Range of the wheel rate limit (rad/s). */
#define LOCO_MIN_WHEEL_RATE_RADPS 1.0e-2f
#define LOCO_MAX_WHEEL_RATE_RADPS 1.0e4f
/** Smallest steering joint limit accepted (rad). */
#define LOCO_MIN_STEER_RAD 1.0e-3f
/** Largest end distance (m) and end rotation (rad) of a manoeuvre. */
#define LOCO_MAX_END_DISTANCE_M   1.0e6f
#define LOCO_MAX_END_ROTATION_RAD 1.0e6f
/** Largest |component| of a motion shape and |scale| loco_ik_solve accepts. */
#define LOCO_MAX_SHAPE 1.0e6f
#define LOCO_MAX_SCALE 1.0e3f
/** Largest |measured wheel rate| the odometry accepts (rad/s). */
#define LOCO_MAX_MEAS_RATE_RADPS 1.0e4f

/**
 * Copies *src to *dst and returns true when it is finite; otherwise returns
 * false and writes 0 to *dst (so that a caller that rejects the input holds
 * no NaN either).
 */
bool loco_finite_copy(const float *src, float *dst);

/**
 * Takes one float input: LOCO_OK with *dst = *src when it is finite and in
 * [lo, hi]; LOCO_ERR_NOT_FINITE or range_err otherwise, *dst = lo then.
 * *dst is always in [lo, hi].
 */
loco_status_t loco_take_float(const float *src, float lo, float hi, loco_status_t range_err, float *dst);

/** The error to report of two: a non-finite input first, then the first error, else LOCO_OK. */
loco_status_t loco_first_error(loco_status_t a, loco_status_t b);

#endif /* LOCO_FLOAT_H */
