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

/* Largest bit pattern of a finite float of each sign (IEEE-754 binary32):
 * exponent field 0xFF is an infinity or a NaN. */
#define FW_FLOAT_BITS_POS_MAX 0x7F7FFFFFU
#define FW_FLOAT_BITS_NEG_MIN 0x80000000U
#define FW_FLOAT_BITS_NEG_MAX 0xFF7FFFFFU

/* The two views of a received 32-bit float (D-006). */
/* cppcheck-suppress misra-c2012-19.2 ; D-006 */
typedef union {
    uint32_t bits;
    float value;
} fw_float_bits_t;

/**
 * The float of a raw IEEE-754 binary32 bit pattern from the bus, if it is
 * finite: true and *out set; false (and *out untouched) for an infinity or a
 * NaN (exponent bits all ones). The pattern is judged as an integer before it
 * is read as a float, so no NaN is ever loaded into a float register, and an
 * analyser (make prove, firmware/DEVIATIONS.md "Absence of runtime errors")
 * sees only finite values come in.
 */
static inline bool fw_float_from_bits(uint32_t bits, float *out)
{
    bool finite = false;
    /* cppcheck-suppress misra-c2012-19.2 ; D-006 */
    fw_float_bits_t u;
    u.bits = bits;
    /* One test per sign, each one interval of patterns, all finite (so that
     * an analyser sees each read finite); the rest is an infinity or a NaN. */
    if (u.bits <= FW_FLOAT_BITS_POS_MAX) {
        *out = u.value;
        finite = true;
    }
    if ((u.bits >= FW_FLOAT_BITS_NEG_MIN) && (u.bits <= FW_FLOAT_BITS_NEG_MAX)) {
        *out = u.value;
        finite = true;
    }
    return finite;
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
    float r;
    if (x > limit) {
        r = limit;
    } else if (x < -limit) {
        r = -limit;
    } else {
        /* within the limit: assigned here, where x is known to be, so that
         * an analyser sees the result bounded (make prove) */
        r = x;
    }
    return r;
}

#endif /* ADE_FW_MATH_H */
