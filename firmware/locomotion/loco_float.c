/*
 * loco_float.c — finiteness of a float input tested on its bit pattern, and
 * the range check built on it (loco_float.h says why on the bits).
 */
#include "loco_float.h"

#include <string.h>

/* IEEE-754 binary32 (the machine model of docs/design.md §2 and of make prove). */
_Static_assert(sizeof(float) == sizeof(uint32_t), "binary32 floats expected");

#define LOCO_F32_SIGN_BIT 0x80000000U
#define LOCO_F32_MAG_MASK 0x7FFFFFFFU
/* Magnitudes from this one up have the exponent all ones: infinity or NaN. */
#define LOCO_F32_INF_BITS 0x7F800000U

bool loco_finite_copy(const float *src, float *dst)
{
    uint32_t bits = 0U;
    bool ok = false;
    /* cppcheck-suppress misra-c2012-21.15 ; D-007 */
    (void)memcpy(&bits, src, sizeof bits);
    const uint32_t mag = bits & LOCO_F32_MAG_MASK;
    *dst = 0.0f;
    if (mag < LOCO_F32_INF_BITS) {
        /* Rebuilt from magnitude and sign: the same value, bit for bit,
         * and one the analyser knows to be finite. */
        float f = 0.0f;
        /* cppcheck-suppress misra-c2012-21.15 ; D-007 */
        (void)memcpy(&f, &mag, sizeof f);
        *dst = ((bits & LOCO_F32_SIGN_BIT) != 0U) ? -f : f;
        ok = true;
    }
    return ok;
}

loco_status_t loco_take_float(const float *src, float lo, float hi, loco_status_t range_err, float *dst)
{
    float v = 0.0f;
    loco_status_t st = LOCO_ERR_NOT_FINITE;
    *dst = lo;
    if (loco_finite_copy(src, &v)) {
        st = range_err;
        /* The test on v itself, so that the analyser keeps the range of *dst. */
        if ((v >= lo) && (v <= hi)) {
            *dst = v;
            st = LOCO_OK;
        }
    }
    return st;
}

loco_status_t loco_first_error(loco_status_t a, loco_status_t b)
{
    loco_status_t st = b;
    if ((a == LOCO_ERR_NOT_FINITE) || (b == LOCO_ERR_NOT_FINITE)) {
        st = LOCO_ERR_NOT_FINITE;
    } else if (a != LOCO_OK) {
        st = a;
    } else {
        /* a is LOCO_OK: b is the answer */
    }
    return st;
}
