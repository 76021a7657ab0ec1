/**
 * @file fw_math.h
 * @brief Small float helpers shared by the core modules (one copy, not one per file).
 */
#ifndef ADE_FW_MATH_H
#define ADE_FW_MATH_H

#include <stdbool.h>
#include <stdint.h>

/** True for a finite value; false for NaN and both infinities (no isfinite() in the allow-list). */
bool fw_is_finite(float x);

/** -1, 0 or +1: the direction of x (0 has none). */
int8_t fw_sign_i8(float x);

/** x limited to [-limit, +limit] (limit >= 0). */
float fw_clamp_abs(float x, float limit);

#endif /* ADE_FW_MATH_H */
