/* planner.c - online trapezoidal path planner (see planner.h). */
#include "planner.h"

#include "fw_math.h"

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

/* Above this many braking steps the integer-exact inverse of D(v) is no longer
 * representable in float; the continuous formula is then exact enough, since
 * the braking decision only becomes critical in the last few steps. */
#define PLANNER_EXACT_STEPS_MAX 1.0e6f

/* Rounding allowance of the landing test, as a fraction of one acceleration
 * step (see step_position). */
#define PLANNER_LANDING_SLACK 0.25f

/* The limits and positions the planner takes (planner.h, "Domain"). The
 * checks are written out where each value is taken, not in a helper, so that
 * a static analyser sees the value itself bounded (make prove). A NaN fails
 * every comparison, so it is refused with the rest. */
#define PL_RATE_OK(v)  (((v) > 0.0f) && ((v) <= PLANNER_RATE_MAX_RADPS))
#define PL_ACCEL_OK(a) (((a) >= PLANNER_ACCEL_MIN_RADPS2) && ((a) <= PLANNER_ACCEL_MAX_RADPS2))
#define PL_POS_OK(x)   (((x) >= -PLANNER_POS_MAX_RAD) && ((x) <= PLANNER_POS_MAX_RAD))

static float pl_sign_of(float x)
{
    return (x < 0.0f) ? -1.0f : 1.0f;
}

/* floorf(x), bit for bit, for every x. A positive x below 2^23 truncates to
 * the same integer through one conversion each way (a few instructions on the
 * Cortex-M4F, where newlib's floorf took about 45 on the worst step's path);
 * the rest (negatives, -0, large values, NaN) is left to floorf. */
static float pl_floor(float x)
{
    float r;
    if ((x > 0.0f) && (x < 8388608.0f)) {
        r = (float)(int32_t)x;
    } else {
        r = floorf(x);
    }
    return r;
}

float planner_braking_distance_rad(float rate_radps, float accel_radps2, float dt_s)
{
    if (!(rate_radps > 0.0f) || !(rate_radps <= PLANNER_RATE_MAX_RADPS) || !PL_ACCEL_OK(accel_radps2) ||
        !(dt_s >= PLANNER_DT_MIN_S) || !(dt_s <= PLANNER_DT_MAX_S)) {
        return 0.0f;
    }
    float dv = accel_radps2 * dt_s;
    float n = pl_floor(rate_radps / dv);
    /* sum_{j=0..n} (v - j*dv) = (n+1) * (v - n*dv/2), the rates of the n+1
     * steps it takes to come to rest, each held for dt. */
    return dt_s * (n + 1.0f) * (rate_radps - (0.5f * n * dv));
}

/*
 * Largest rate v >= 0 whose discrete braking distance D(v) (planner.h) fits in
 * distance d. D is piecewise linear in v: for v = (n + f)*dv with 0 <= f < 1,
 * D = dt*dv*(n + 1)*(n/2 + f). In units of E = d/(dt*dv) the break points are
 * the triangular numbers n(n+1)/2, so n comes from the quadratic formula and is
 * corrected by one either way for rounding.
 */
static float rate_cap_for_distance(float d_rad, float dv, float dt_s)
{
    float e = d_rad / (dv * dt_s);
    if (e < 1.0f) {
        return d_rad / dt_s;
    }
    float n = pl_floor(0.5f * (sqrtf(1.0f + (8.0f * e)) - 1.0f));
    if (n > PLANNER_EXACT_STEPS_MAX) {
        return n * dv;
    }
    if ((0.5f * n * (n + 1.0f)) > e) {
        n -= 1.0f;
    }
    if ((0.5f * (n + 1.0f) * (n + 2.0f)) <= e) {
        n += 1.0f;
    }
    float f = (e - (0.5f * n * (n + 1.0f))) / (n + 1.0f);
    if (f < 0.0f) {
        f = 0.0f;
    }
    if (f > 1.0f) {
        f = 1.0f;
    }
    return (n + f) * dv;
}

bool planner_init(planner_t *pl, float dt_s, float rate_max_radps, float accel_max_radps2)
{
    bool ok = (dt_s >= PLANNER_DT_MIN_S) && (dt_s <= PLANNER_DT_MAX_S) && PL_RATE_OK(rate_max_radps) &&
              PL_ACCEL_OK(accel_max_radps2);
    pl->mode = PLANNER_MODE_POSITION;
    pl->dt_s = ok ? dt_s : 1.0e-3f;
    pl->target = 0.0f;
    pl->remaining_rad = 0.0f;
    pl->rate_radps = 0.0f;
    pl->rate_max_radps = ok ? rate_max_radps : 1.0f;
    pl->accel_max_radps2 = ok ? accel_max_radps2 : 1.0f;
    pl->done = true;
    return ok;
}

bool planner_reset(planner_t *pl, float pos_rad, float rate_radps)
{
    if (!PL_POS_OK(pos_rad) || !fw_is_finite(rate_radps)) {
        return false;
    }
    float rate = fw_clamp_abs(rate_radps, pl->rate_max_radps);
    pl->rate_radps = rate;
    pl->remaining_rad = 0.0f;
    switch (pl->mode) {
    case PLANNER_MODE_RATE:
        pl->target = rate;
        pl->done = true;
        break;
    case PLANNER_MODE_POSITION:
    default:
        pl->mode = PLANNER_MODE_POSITION;
        pl->target = pos_rad;
        pl->done = !((rate > 0.0f) || (rate < 0.0f));
        break;
    }
    return true;
}

bool planner_set_position_target(planner_t *pl, float target_rad, float from_pos_rad, float rate_max_radps,
                                 float accel_max_radps2)
{
    if (!PL_POS_OK(target_rad) || !PL_POS_OK(from_pos_rad) || !PL_RATE_OK(rate_max_radps) ||
        !PL_ACCEL_OK(accel_max_radps2)) {
        return false;
    }
    if (pl->mode == PLANNER_MODE_POSITION) {
        /* Shift by the change of target so an unchanged target keeps the
         * remaining distance bit for bit. */
        pl->remaining_rad = fw_clamp_abs(
            planner_stored_remaining(pl) + (target_rad - planner_stored_target(pl)), PLANNER_DIST_MAX_RAD);
    } else {
        pl->mode = PLANNER_MODE_POSITION;
        pl->remaining_rad = target_rad - from_pos_rad;
    }
    pl->target = target_rad;
    pl->rate_max_radps = rate_max_radps;
    pl->accel_max_radps2 = accel_max_radps2;
    pl->done = false;
    return true;
}

bool planner_set_rate_target(planner_t *pl, float target_radps, float rate_max_radps, float accel_max_radps2)
{
    if (!fw_is_finite(target_radps) || !PL_RATE_OK(rate_max_radps) || !PL_ACCEL_OK(accel_max_radps2)) {
        return false;
    }
    pl->mode = PLANNER_MODE_RATE;
    pl->remaining_rad = 0.0f;
    pl->rate_max_radps = rate_max_radps;
    pl->accel_max_radps2 = accel_max_radps2;
    pl->target = fw_clamp_abs(target_radps, rate_max_radps);
    pl->done = false;
    return true;
}

bool planner_stop(planner_t *pl, float decel_radps2)
{
    if (!PL_ACCEL_OK(decel_radps2)) {
        return false;
    }
    pl->accel_max_radps2 = decel_radps2;
    switch (pl->mode) {
    case PLANNER_MODE_RATE:
        pl->target = 0.0f;
        break;
    case PLANNER_MODE_POSITION:
    default: {
        pl->mode = PLANNER_MODE_POSITION;
        float pos = planner_stored_target(pl) - planner_stored_remaining(pl);
        float s = pl_sign_of(pl->rate_radps);
        float dv = decel_radps2 * pl->dt_s;
        /* The next step already brakes to |v| - dv, so the stop point is the
         * braking distance from that rate, not from the present one. */
        float d = planner_braking_distance_rad(fabsf(pl->rate_radps) - dv, decel_radps2, pl->dt_s);
        pl->remaining_rad = fw_clamp_abs(s * d, PLANNER_DIST_MAX_RAD);
        pl->target = fw_clamp_abs(pos + pl->remaining_rad, PLANNER_TARGET_MAX_RAD);
        break;
    }
    }
    pl->done = false;
    return true;
}

static void step_rate(planner_t *pl)
{
    float dv = pl->accel_max_radps2 * pl->dt_s;
    float target = fw_clamp_abs(pl->target, pl->rate_max_radps);
    float diff = target - pl->rate_radps;
    if (fabsf(diff) <= dv) {
        pl->rate_radps = target;
        pl->done = true;
    } else {
        pl->rate_radps = fw_clamp_abs(pl->rate_radps + (pl_sign_of(diff) * dv), PLANNER_RATE_MAX_RADPS);
        pl->done = false;
    }
}

static void step_position(planner_t *pl)
{
    float dt = pl->dt_s;
    float dv = pl->accel_max_radps2 * dt;
    /* On the target the "towards" direction is the present motion, so a rate
     * left over after landing counts as arriving, not as leaving. */
    float r = planner_stored_remaining(pl);
    float s = (r > 0.0f) ? 1.0f : ((r < 0.0f) ? -1.0f : pl_sign_of(pl->rate_radps));
    float d = fabsf(r);
    float u = s * pl->rate_radps; /* rate towards the target, < 0 if moving away */

    /* The target is within one step at a rate from which the next step can
     * stop (u_land <= dv) and that is reachable from u: land on it exactly.
     * On the exact discrete braking sequence u_land is one acceleration step
     * below u; float rounding of the remaining distance (its ulp at ~1 rad is
     * ~1e-7, a sizeable fraction of a*dt^2) can put it a little lower, which
     * the slack accepts rather than overshoot. The reported rate is kept
     * within one acceleration step of the last one, so both limits hold; any
     * rate left over decays on the following steps with the position held. */
    float u_land = d / dt;
    if ((u_land <= dv) && (u_land <= (u + dv)) && (u_land >= (u - (dv * (1.0f + PLANNER_LANDING_SLACK))))) {
        float lo = u - dv;
        float u_rep = (u_land < lo) ? lo : u_land;
        pl->remaining_rad = 0.0f;
        pl->rate_radps = s * u_rep;
        pl->done = !((u_rep > 0.0f) || (u_rep < 0.0f));
        return;
    }

    /* Braking reserve for float rounding: every step rounds the remaining
     * distance by up to eps*d/2, and the cap below only corrects errors that
     * lengthen it, so the braking decision keeps back eps*d*(steps + 4), a
     * bound on what the remaining braking steps can lose. It vanishes near the
     * target, where the landing test takes over. */
    float steps_to_stop = 0.0f;
    if (u > 0.0f) {
        steps_to_stop = u / dv;
    }
    float reserve = FLT_EPSILON * d * (steps_to_stop + 4.0f);
    float u_des = rate_cap_for_distance(d - reserve, dv, dt);
    if (u_des > pl->rate_max_radps) {
        u_des = pl->rate_max_radps;
    }
    /* Move towards u_des by at most one acceleration step. */
    float u_new = u_des;
    if ((u + dv) < u_des) {
        u_new = u + dv;
    } else if ((u - dv) > u_des) {
        u_new = u - dv;
    } else {
        /* u_des is within one step: take it. */
    }
    /* Neither clamp acts on a planner inside its domain (planner.h): they
     * state the bounds of the state where an analyser sees them. */
    pl->rate_radps = fw_clamp_abs(s * u_new, PLANNER_RATE_MAX_RADPS);
    pl->remaining_rad = fw_clamp_abs(r - (s * u_new * dt), PLANNER_DIST_MAX_RAD);
    pl->done = false;
}

void planner_step(planner_t *pl)
{
    switch (pl->mode) {
    case PLANNER_MODE_RATE:
        step_rate(pl);
        break;
    case PLANNER_MODE_POSITION:
        step_position(pl);
        break;
    default:
        /* Corrupted mode: fall back to holding the reference at rest. */
        pl->mode = PLANNER_MODE_POSITION;
        pl->rate_radps = 0.0f;
        pl->remaining_rad = 0.0f;
        pl->done = true;
        break;
    }
}

/* One argument of planner_rest_to_rest: its bit pattern judged before it is
 * read as a float (fw_float_from_bits); false for an infinity or a NaN. */
static bool rtr_take(const float *src, float *dst)
{
    uint32_t bits = 0U;
    /* cppcheck-suppress misra-c2012-21.15 ; D-006 */
    (void)memcpy(&bits, src, sizeof bits);
    return fw_float_from_bits(bits, dst);
}

/* The four arguments, all finite, or false. */
static bool rtr_take_args(const planner_rtr_args_t *args, planner_rtr_args_t *a)
{
    const bool h_ok = rtr_take(&args->h_rad, &a->h_rad);
    const bool v_ok = rtr_take(&args->rate_max_radps, &a->rate_max_radps);
    const bool acc_ok = rtr_take(&args->accel_max_radps2, &a->accel_max_radps2);
    const bool lam_ok = rtr_take(&args->lambda, &a->lambda);
    return h_ok && v_ok && acc_ok && lam_ok;
}

bool planner_rest_to_rest(const planner_rtr_args_t *args, planner_rtr_t *out)
{
    if (out == NULL) {
        return false;
    }
    out->duration_s = 0.0f;
    out->accel_radps2 = 0.0f;
    out->peak_rate_radps = 0.0f;
    out->accel_time_s = 0.0f;
    planner_rtr_args_t a = { 0.0f, 0.0f, 0.0f, 0.0f };
    if ((args == NULL) || !rtr_take_args(args, &a)) {
        return false;
    }
    const float h_rad = a.h_rad;
    const float rate_max_radps = a.rate_max_radps;
    const float accel_max_radps2 = a.accel_max_radps2;
    const float lambda = a.lambda;
    /* The domain of the closed form (planner.h), written out here so that an
     * analyser sees each argument bounded: with every argument in it no
     * intermediate overflows or underflows to 0 (T >= 1e-10 s, so T^2 stays
     * a normal float). An acceleration limit is either <= 0 (none) or in
     * [PLANNER_RTR_LIMIT_MIN, PLANNER_RTR_LIMIT_MAX]. */
    const bool no_accel_limit = !(accel_max_radps2 > 0.0f);
    if (!(h_rad >= -PLANNER_RTR_DIST_MAX_RAD) || !(h_rad <= PLANNER_RTR_DIST_MAX_RAD) ||
        !(rate_max_radps >= PLANNER_RTR_LIMIT_MIN) || !(rate_max_radps <= PLANNER_RTR_LIMIT_MAX) ||
        !(lambda >= PLANNER_RTR_LAMBDA_MIN) || !(lambda <= 0.5f) || !fw_is_finite(accel_max_radps2) ||
        (!no_accel_limit && !(accel_max_radps2 >= PLANNER_RTR_LIMIT_MIN)) ||
        !(accel_max_radps2 <= PLANNER_RTR_LIMIT_MAX)) {
        return false;
    }
    float h = fabsf(h_rad);
    /* Below the resolution of any joint sensor: no move (a subnormal h made
     * T^2 underflow to 0 and the acceleration infinite). */
    if (!(h >= PLANNER_RTR_DIST_MIN_RAD)) {
        return true;
    }
    float c_v = 1.0f / (1.0f - lambda);
    float c_a = 1.0f / (lambda * (1.0f - lambda));
    float t = h * c_v / rate_max_radps;
    /* Same as accel_max_radps2 > 0 here (the domain above). */
    if (accel_max_radps2 >= PLANNER_RTR_LIMIT_MIN) {
        float t_a = sqrtf(h * c_a / accel_max_radps2);
        if (t_a > t) {
            t = t_a;
        }
    }
    out->duration_s = t;
    out->accel_radps2 = h * c_a / (t * t);
    out->peak_rate_radps = h * c_v / t;
    out->accel_time_s = lambda * t;
    return true;
}
