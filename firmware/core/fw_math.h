/**
 * @file fw_math.h
 * @brief Small float helpers shared by the core modules (one copy, not one per file).
 *
 * They are static inline: each is a handful of instructions that every axis
 * calls several times per tick, and a call across translation units (there is
 * no link-time optimisation in the firmware build) cost more than the body.
 */
#ifndef ADE_FW_MATH_H
#define ADE_FW_MATH_H

#include <float.h>
#include <stdbool.h>
#include <stdint.h>

/** True for a finite value; false for NaN and both infinities (no isfinite() in the allow-list). */
static inline bool fw_is_finite(float x)
{
    return (x >= -FLT_MAX) && (x <= FLT_MAX);
}

/** -1, 0 or +1: the direction of x (0 has none). */
static inline int8_t fw_sign_i8(float x)
{
    int8_t s = 0;
    if (x > 0.0f) {
        s = 1;
    } else if (x < 0.0f) {
        s = -1;
    } else {
        /* zero has no direction */
    }
    return s;
}

/** x limited to [-limit, +limit] (limit >= 0). */
static inline float fw_clamp_abs(float x, float limit)
{
    float r = x;
    if (x > limit) {
        r = limit;
    } else if (x < -limit) {
        r = -limit;
    } else {
        /* within the limit */
    }
    return r;
}

#endif /* ADE_FW_MATH_H */
