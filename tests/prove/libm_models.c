/*
 * libm_models.c - models of the single-precision libm functions the
 * locomotion library calls and that Eva has neither a builtin nor a
 * specification for (hypotf, fminf, fmaxf, copysignf), for `make prove`.
 *
 * Without a model Eva would take "any float" for their results (and say so
 * only as a kernel warning). Each model returns a superset of what the C99
 * function returns for the arguments it accepts, and requires finite
 * arguments: the firmware must never hand a NaN or an infinity to libm
 * (firmware/DEVIATIONS.md "Absence of runtime errors"), so a call that might
 * is an alarm at the caller. Only Eva reads this file.
 */
#include "__fc_builtin.h"

#include <float.h>
#include <math.h>

/*@ requires finite_args: \is_finite(x) && \is_finite(y);
    assigns \result \from x, y; */
float hypotf(float x, float y);

/*@ requires finite_args: \is_finite(x) && \is_finite(y);
    assigns \result \from x, y; */
float fminf(float x, float y);

/*@ requires finite_args: \is_finite(x) && \is_finite(y);
    assigns \result \from x, y; */
float fmaxf(float x, float y);

/*@ requires finite_args: \is_finite(x) && \is_finite(y);
    assigns \result \from x, y; */
float copysignf(float x, float y);

float hypotf(float x, float y)
{
    const float ax = fabsf(x);
    const float ay = fabsf(y);
    const float hi = (ax > ay) ? ax : ay;
    /* max(|x|, |y|) <= hypot(x, y) <= sqrt(2) max(|x|, |y|); one ulp of slack
     * each side for the library's rounding. */
    /* Near FLT_MAX the true result may round up to infinity: that is an
     * alarm here (the assertion), not a silent infinity. */
    /*@ assert hypot_no_overflow: hi <= 2.0e38f; */
    /* The factor drawn apart from hi, so that the interval's bounds are
     * constants (Eva cannot order two bounds that both depend on hi). */
    const float r = hi * Frama_C_float_interval(0.99999988f, 1.41421378f);
    return r;
}

float fminf(float x, float y)
{
    return (x < y) ? x : y;
}

float fmaxf(float x, float y)
{
    return (x > y) ? x : y;
}

float copysignf(float x, float y)
{
    const float a = fabsf(x);
    float r = a;
    if (y < 0.0f) {
        r = -a;
    } else if (!(y > 0.0f)) {
        /* zero of either sign: either sign of the result */
        r = (Frama_C_nondet(0, 1) != 0) ? a : -a;
    } else {
        /* positive */
    }
    return r;
}
