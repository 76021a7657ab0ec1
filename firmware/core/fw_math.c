/**
 * @file fw_math.c
 * @brief See fw_math.h.
 */
#include "fw_math.h"

#include <float.h>

bool fw_is_finite(float x)
{
    return (x >= -FLT_MAX) && (x <= FLT_MAX);
}

int8_t fw_sign_i8(float x)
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

float fw_clamp_abs(float x, float limit)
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
