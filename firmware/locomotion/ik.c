/*
 * ik.c — inverse kinematics: one rigid-body rule, thin manoeuvre cases.
 */
#include "ik.h"

#include <math.h>
#include <stddef.h>

#include "loco_float.h"

/* float(pi/2) rounds up, so "<= LOCO_HALF_PI_RAD" admits the true pi/2. */
#define LOCO_HALF_PI_RAD 1.57079637f
#define LOCO_PI_RAD      3.14159274f
/* The float below LOCO_HALF_PI_RAD: "<= this" is "< LOCO_HALF_PI_RAD". */
#define LOCO_BELOW_HALF_PI_RAD 1.57079625f
/* Whenever a wheel moves, its rate per unit scale is at least
 * LOCO_ON_ICR_M / LOCO_MAX_WHEEL_RADIUS_M = 1e-7; below this it is 0. */
#define LOCO_MIN_UNIT_RATE 1.0e-9f
/* Below sin(LOCO_MIN_STEER_RAD) = 9.9999983e-4. */
#define LOCO_MIN_STEER_SIN 9.0e-4f
/* Above |tan| of every heading below pi/2 (tan(1.57079625f) = 1.33e7). */
#define LOCO_MAX_TAN_HEADING 2.0e7f
/* Twice the largest limits a rover may have (loco_rover_validate): see ik_take_command. */
#define LOCO_CMD_SPEED_BOUND (2.0f * LOCO_MAX_SPEED_MPS)
#define LOCO_CMD_YAW_BOUND   (2.0f * LOCO_MAX_YAW_RATE_RADPS)
#define LOCO_CMD_ANGLE_BOUND 4.0f

/* A track, axle distance or wheel radius: finite and in range. */
static loco_status_t ik_take_length(const float *src, float hi, float *dst)
{
    return loco_take_float(src, LOCO_MIN_LENGTH_M, hi, LOCO_ERR_BAD_GEOMETRY, dst);
}

loco_status_t loco_geometry_init(loco_geometry_t *geom, const loco_geometry_dims_t *dims_in)
{
    if ((geom == NULL) || (dims_in == NULL)) {
        return LOCO_ERR_NULL;
    }
    /* The checked copies (loco_float.h): dims[] is what is used below. */
    float dims[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
    loco_status_t st = ik_take_length(&dims_in->track_m, LOCO_MAX_LENGTH_M, &dims[0]);
    st = loco_first_error(st, ik_take_length(&dims_in->front_m, LOCO_MAX_LENGTH_M, &dims[1]));
    st = loco_first_error(st, ik_take_length(&dims_in->rear_m, LOCO_MAX_LENGTH_M, &dims[2]));
    st = loco_first_error(st, ik_take_length(&dims_in->wheel_radius_m, LOCO_MAX_WHEEL_RADIUS_M, &dims[3]));
    if (st != LOCO_OK) {
        return st;
    }
    const float half_w_m = 0.5f * dims[0];
    const float x_m[LOCO_WHEEL_COUNT] = { dims[1], dims[1], 0.0f, 0.0f, -dims[2], -dims[2] };
    const float y_m[LOCO_WHEEL_COUNT] = { half_w_m, -half_w_m, half_w_m, -half_w_m, half_w_m, -half_w_m };
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        geom->x_m[i] = x_m[i];
        geom->y_m[i] = y_m[i];
    }
    geom->track_m = dims[0];
    geom->front_m = dims[1];
    geom->rear_m = dims[2];
    geom->wheel_radius_m = dims[3];
    return LOCO_OK;
}

/* A checked copy of a geometry: every float finite and in its physical range
 * (loco_float.h), else LOCO_ERR_NOT_FINITE or LOCO_ERR_BAD_GEOMETRY. */
static loco_status_t ik_checked_geometry(const loco_geometry_t *g, loco_geometry_t *out)
{
    loco_status_t st = ik_take_length(&g->track_m, LOCO_MAX_LENGTH_M, &out->track_m);
    st = loco_first_error(st, ik_take_length(&g->front_m, LOCO_MAX_LENGTH_M, &out->front_m));
    st = loco_first_error(st, ik_take_length(&g->rear_m, LOCO_MAX_LENGTH_M, &out->rear_m));
    st = loco_first_error(st,
                          ik_take_length(&g->wheel_radius_m, LOCO_MAX_WHEEL_RADIUS_M, &out->wheel_radius_m));
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        st = loco_first_error(st, loco_take_float(&g->x_m[i], -LOCO_MAX_LENGTH_M, LOCO_MAX_LENGTH_M,
                                                  LOCO_ERR_BAD_GEOMETRY, &out->x_m[i]));
        st = loco_first_error(st, loco_take_float(&g->y_m[i], -LOCO_MAX_LENGTH_M, LOCO_MAX_LENGTH_M,
                                                  LOCO_ERR_BAD_GEOMETRY, &out->y_m[i]));
    }
    return st;
}

static loco_status_t ik_take_limit(const float *src, float lo, float hi, float *dst)
{
    return loco_take_float(src, lo, hi, LOCO_ERR_BAD_LIMITS, dst);
}

/* A checked copy of the limits. A heading of pi/2 would put the Ackermann
 * ICR on the middle axle centre, so it must stay below. */
static loco_status_t ik_checked_limits(const loco_limits_t *l, loco_limits_t *out)
{
    loco_status_t st =
        ik_take_limit(&l->max_heading_rad, 0.0f, LOCO_BELOW_HALF_PI_RAD, &out->max_heading_rad);
    st =
        loco_first_error(st, ik_take_limit(&l->max_speed_mps, 0.0f, LOCO_MAX_SPEED_MPS, &out->max_speed_mps));
    st = loco_first_error(
        st, ik_take_limit(&l->max_crab_angle_rad, 0.0f, LOCO_HALF_PI_RAD, &out->max_crab_angle_rad));
    st = loco_first_error(
        st, ik_take_limit(&l->max_crab_speed_mps, 0.0f, LOCO_MAX_SPEED_MPS, &out->max_crab_speed_mps));
    st = loco_first_error(
        st, ik_take_limit(&l->max_yaw_rate_radps, 0.0f, LOCO_MAX_YAW_RATE_RADPS, &out->max_yaw_rate_radps));
    st = loco_first_error(
        st, ik_take_limit(&l->max_steer_rad, LOCO_MIN_STEER_RAD, LOCO_HALF_PI_RAD, &out->max_steer_rad));
    st = loco_first_error(st, ik_take_limit(&l->max_wheel_rate_radps, LOCO_MIN_WHEEL_RATE_RADPS,
                                            LOCO_MAX_WHEEL_RATE_RADPS, &out->max_wheel_rate_radps));
    return st;
}

loco_status_t loco_rover_check(const loco_rover_t *rover, loco_rover_t *out)
{
    if ((rover == NULL) || (out == NULL)) {
        return LOCO_ERR_NULL;
    }
    /* Both parts are always copied, so that every path leaves every float
     * of *out checked (make prove keeps no raw value on any path); the
     * geometry's error is the one reported first. */
    const loco_status_t geom_st = ik_checked_geometry(&rover->geometry, &out->geometry);
    const loco_status_t lim_st = ik_checked_limits(&rover->limits, &out->limits);
    out->limits.crab_forward_only = rover->limits.crab_forward_only;
    out->speed_ref = rover->speed_ref;
    loco_status_t st = (geom_st != LOCO_OK) ? geom_st : lim_st;
    if (st == LOCO_OK) {
        switch (rover->speed_ref) {
        case LOCO_SPEED_AT_CM:
        case LOCO_SPEED_AT_VIRTUAL_WHEEL:
            break;
        default:
            st = LOCO_ERR_BAD_KIND;
            break;
        }
    }
    return st;
}

loco_status_t loco_rover_validate(const loco_rover_t *rover)
{
    loco_rover_t checked;
    return loco_rover_check(rover, &checked);
}

/* The shapes on values already checked finite (the library's own callers). */
static loco_twist_t twist_about_icr(float icr_x_m, float icr_y_m)
{
    const loco_twist_t t = { icr_y_m, -icr_x_m, 1.0f };
    return t;
}

static loco_twist_t twist_translation(float angle_rad)
{
    const loco_twist_t t = { cosf(angle_rad), sinf(angle_rad), 0.0f };
    return t;
}

loco_status_t loco_twist_about_icr(const float *icr_x_m, const float *icr_y_m, loco_twist_t *out)
{
    if ((icr_x_m == NULL) || (icr_y_m == NULL) || (out == NULL)) {
        return LOCO_ERR_NULL;
    }
    float x = 0.0f;
    float y = 0.0f;
    const bool x_ok = loco_finite_copy(icr_x_m, &x);
    const bool y_ok = loco_finite_copy(icr_y_m, &y);
    if (!x_ok || !y_ok) {
        const loco_twist_t zero = { 0.0f, 0.0f, 0.0f };
        *out = zero;
        return LOCO_ERR_NOT_FINITE;
    }
    *out = twist_about_icr(x, y);
    return LOCO_OK;
}

loco_status_t loco_twist_translation(const float *angle_rad, loco_twist_t *out)
{
    if ((angle_rad == NULL) || (out == NULL)) {
        return LOCO_ERR_NULL;
    }
    float a = 0.0f;
    if (!loco_finite_copy(angle_rad, &a)) {
        const loco_twist_t zero = { 0.0f, 0.0f, 0.0f };
        *out = zero;
        return LOCO_ERR_NOT_FINITE;
    }
    *out = twist_translation(a);
    return LOCO_OK;
}

/* Direction folded into [-pi/2, pi/2]; *sign becomes -1 when it was folded,
 * because the wheel then rolls backwards along its own heading. */
static float fold_direction(float direction_rad, float *sign)
{
    float steer_rad = direction_rad;
    *sign = 1.0f;
    if (steer_rad > LOCO_HALF_PI_RAD) {
        steer_rad -= LOCO_PI_RAD;
        *sign = -1.0f;
    } else if (steer_rad < -LOCO_HALF_PI_RAD) {
        steer_rad += LOCO_PI_RAD;
        *sign = -1.0f;
    } else {
        /* already in range */
    }
    return steer_rad;
}

/* The within-the-limit case is tested first and in its positive form: Eva 25
 * reduces a float by a comparison that holds, not by one that fails (make
 * prove), so this is what lets it see |result| <= limit. v is a checked copy
 * (finite): outside the limit it is either above or below. */
static float ik_clamp_abs(float v, float limit, uint32_t *warnings, uint32_t bit)
{
    float out = limit;
    if ((v >= -limit) && (v <= limit)) {
        out = v;
    } else {
        *warnings |= bit;
        if (v < -limit) {
            out = -limit;
        }
    }
    return out;
}

/* The general rule on a validated rover; out untouched on error. */
static loco_status_t ik_solve_shape(const loco_rover_t *rover, const loco_twist_t *shape, float scale,
                                    loco_ik_result_t *out)
{
    const loco_geometry_t *g = &rover->geometry;
    float steer_rad[LOCO_WHEEL_COUNT];
    float unit_rate[LOCO_WHEEL_COUNT];
    float max_unit_rate = 0.0f;
    const float max_steer_rad = rover->limits.max_steer_rad;

    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        const float ux = shape->vx_mps - (shape->yaw_rate_radps * g->y_m[i]);
        const float uy = shape->vy_mps + (shape->yaw_rate_radps * g->x_m[i]);
        const float u = hypotf(ux, uy);
        if (u < LOCO_ON_ICR_M) {
            /* The wheel sits on the ICR: it only pivots, any heading is slip-free. */
            steer_rad[i] = 0.0f;
            unit_rate[i] = 0.0f;
        } else {
            float sign = 1.0f;
            const float s = fold_direction(atan2f(uy, ux), &sign);
            if (fabsf(s) > (max_steer_rad + LOCO_STEER_SLACK_RAD)) {
                return LOCO_ERR_STEER_LIMIT;
            }
            steer_rad[i] = fminf(fmaxf(s, -max_steer_rad), max_steer_rad);
            unit_rate[i] = (sign * u) / g->wheel_radius_m;
        }
        max_unit_rate = fmaxf(max_unit_rate, fabsf(unit_rate[i]));
    }

    uint32_t warnings = 0U;
    float eff_scale = scale;
    const float max_rate = rover->limits.max_wheel_rate_radps;
    /* The first test only says max_unit_rate is not 0 (it is >= 1e-7 then),
     * which bounds the quotient for the analyser. */
    if ((max_unit_rate >= LOCO_MIN_UNIT_RATE) && ((fabsf(scale) * max_unit_rate) > max_rate)) {
        eff_scale = copysignf(max_rate / max_unit_rate, scale);
        warnings |= LOCO_WARN_WHEEL_RATE;
    }
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        out->wheels.steer_rad[i] = steer_rad[i];
        /* Rounding of the clamped scale must not poke over the limit. */
        out->wheels.rate_radps[i] = fminf(fmaxf(unit_rate[i] * eff_scale, -max_rate), max_rate);
    }
    out->twist.vx_mps = shape->vx_mps * eff_scale;
    out->twist.vy_mps = shape->vy_mps * eff_scale;
    out->twist.yaw_rate_radps = shape->yaw_rate_radps * eff_scale;
    out->scale = eff_scale;
    out->warnings = warnings;
    return LOCO_OK;
}

loco_status_t loco_ik_solve(const loco_rover_t *rover, const loco_twist_t *shape, const float *scale,
                            loco_ik_result_t *out)
{
    if ((shape == NULL) || (scale == NULL) || (out == NULL)) {
        return LOCO_ERR_NULL;
    }
    loco_rover_t rv;
    loco_status_t st = loco_rover_check(rover, &rv);
    if (st != LOCO_OK) {
        return st;
    }
    loco_twist_t sh;
    float sc = 0.0f;
    st = loco_take_float(&shape->vx_mps, -LOCO_MAX_SHAPE, LOCO_MAX_SHAPE, LOCO_ERR_BAD_PARAM, &sh.vx_mps);
    st = loco_first_error(
        st, loco_take_float(&shape->vy_mps, -LOCO_MAX_SHAPE, LOCO_MAX_SHAPE, LOCO_ERR_BAD_PARAM, &sh.vy_mps));
    st = loco_first_error(st, loco_take_float(&shape->yaw_rate_radps, -LOCO_MAX_SHAPE, LOCO_MAX_SHAPE,
                                              LOCO_ERR_BAD_PARAM, &sh.yaw_rate_radps));
    st = loco_first_error(st,
                          loco_take_float(scale, -LOCO_MAX_SCALE, LOCO_MAX_SCALE, LOCO_ERR_BAD_PARAM, &sc));
    if (st != LOCO_OK) {
        return st;
    }
    return ik_solve_shape(&rv, &sh, sc, out);
}

/* ------------------------------------------------------------------ footprint */

typedef struct {
    float x_min_m;
    float x_max_m;
    float y_min_m;
    float y_max_m;
} box_t;

static box_t ik_footprint(const loco_geometry_t *g)
{
    box_t b = { g->x_m[0], g->x_m[0], g->y_m[0], g->y_m[0] };
    for (uint32_t i = 1U; i < LOCO_WHEEL_COUNT; i++) {
        b.x_min_m = fminf(b.x_min_m, g->x_m[i]);
        b.x_max_m = fmaxf(b.x_max_m, g->x_m[i]);
        b.y_min_m = fminf(b.y_min_m, g->y_m[i]);
        b.y_max_m = fmaxf(b.y_max_m, g->y_m[i]);
    }
    return b;
}

static bool ik_in_box(const box_t *b, float x_m, float y_m)
{
    return (x_m >= b->x_min_m) && (x_m <= b->x_max_m) && (y_m >= b->y_min_m) && (y_m <= b->y_max_m);
}

/* cot of the joint limit, >= 0 (cosf(float(pi/2)) is slightly negative).
 * The joint limit is in [LOCO_MIN_STEER_RAD, pi/2], where the sine is at
 * least sin(1e-3) > LOCO_MIN_STEER_SIN: the bound changes no value, it lets
 * make prove see that the quotient is bounded. */
static float cot_steer_limit(const loco_limits_t *l)
{
    return fmaxf(cosf(l->max_steer_rad), 0.0f) / fmaxf(sinf(l->max_steer_rad), LOCO_MIN_STEER_SIN);
}

/* The bound wheel i alone sets. */
static float wheel_y_bound_m(const loco_geometry_t *g, uint32_t i, float icr_x_m, float cot_lim, bool left)
{
    const float reach_m = fabsf(g->x_m[i] - icr_x_m) * cot_lim;
    return left ? (g->y_m[i] + reach_m) : (g->y_m[i] - reach_m);
}

/*
 * Nearest ICR y (on the side of `left`) at which no wheel needs more than the
 * joint limit, for an ICR at x = icr_x_m. Wheel i points at angle
 * atan(|x_i - x_c| / |y_c - y_i|) from the x axis, so the limit holds when
 * |y_c - y_i| >= |x_i - x_c| * cot(limit) for every wheel.
 *
 * Starts from wheel 0 rather than from an infinity (the same result: the
 * maximum or minimum over the wheels), so no infinity is ever computed with
 * (make prove).
 */
static float icr_y_bound_m(const loco_rover_t *rover, float icr_x_m, bool left)
{
    const loco_geometry_t *g = &rover->geometry;
    const float cot_lim = cot_steer_limit(&rover->limits);
    float bound_m = wheel_y_bound_m(g, 0U, icr_x_m, cot_lim, left);
    for (uint32_t i = 1U; i < LOCO_WHEEL_COUNT; i++) {
        const float b = wheel_y_bound_m(g, i, icr_x_m, cot_lim, left);
        bound_m = left ? fmaxf(bound_m, b) : fminf(bound_m, b);
    }
    return bound_m;
}

/* ----------------------------------------------------------------- manoeuvres */

static loco_status_t ik_take_finite(const float *src, float *dst)
{
    return loco_finite_copy(src, dst) ? LOCO_OK : LOCO_ERR_NOT_FINITE;
}

/* A command that is clamped later (speed, yaw rate, heading, crab angle):
 * finite, and brought within +-bound, twice the largest limit any rover may
 * have, so the later clamp gives the same value and the same warning. It
 * keeps the command bounded on every path, failed solves included, which
 * make prove needs (it cannot tie the value to the status). */
static loco_status_t ik_take_command(const float *src, float bound, float *dst)
{
    uint32_t unused = 0U;
    const loco_status_t st = ik_take_finite(src, dst);
    *dst = ik_clamp_abs(*dst, bound, &unused, 0U);
    return st;
}

/* ICR of a generic manoeuvre: |x|, |y| <= LOCO_ICR_MAX_M, else range_err. */
static loco_status_t ik_take_icr(const loco_manoeuvre_t *cmd, loco_status_t range_err, loco_manoeuvre_t *m)
{
    const loco_status_t st =
        loco_take_float(&cmd->icr_x_m, -LOCO_ICR_MAX_M, LOCO_ICR_MAX_M, range_err, &m->icr_x_m);
    return loco_first_error(
        st, loco_take_float(&cmd->icr_y_m, -LOCO_ICR_MAX_M, LOCO_ICR_MAX_M, range_err, &m->icr_y_m));
}

/* Generic Ackermann: ICR, then the control point, which must lie in the
 * footprint and so within the longest dimension. */
static loco_status_t ik_take_generic_ackermann(const loco_manoeuvre_t *cmd, loco_manoeuvre_t *m)
{
    loco_status_t st = ik_take_command(&cmd->speed_mps, LOCO_CMD_SPEED_BOUND, &m->speed_mps);
    st = loco_first_error(st, ik_take_icr(cmd, LOCO_ERR_BAD_PARAM, m));
    st = loco_first_error(st, loco_take_float(&cmd->control_x_m, -LOCO_MAX_LENGTH_M, LOCO_MAX_LENGTH_M,
                                              LOCO_ERR_CONTROL_POINT, &m->control_x_m));
    return loco_first_error(st, loco_take_float(&cmd->control_y_m, -LOCO_MAX_LENGTH_M, LOCO_MAX_LENGTH_M,
                                                LOCO_ERR_CONTROL_POINT, &m->control_y_m));
}

static loco_status_t ik_take_end_distance(const loco_manoeuvre_t *cmd, loco_manoeuvre_t *m)
{
    return loco_take_float(&cmd->end_distance_m, 0.0f, LOCO_MAX_END_DISTANCE_M, LOCO_ERR_BAD_PARAM,
                           &m->end_distance_m);
}

static loco_status_t ik_take_end_rotation(const loco_manoeuvre_t *cmd, loco_manoeuvre_t *m)
{
    return loco_take_float(&cmd->end_rotation_rad, 0.0f, LOCO_MAX_END_ROTATION_RAD, LOCO_ERR_BAD_PARAM,
                           &m->end_rotation_rad);
}

/*
 * The checked copy of a manoeuvre: the fields its kind reads, each finite
 * (else LOCO_ERR_NOT_FINITE) and in range where a range applies (end
 * distance and rotation in [0, max]: LOCO_ERR_BAD_PARAM; the ICR of a generic
 * manoeuvre and the control point, whose range errors are the ones of the
 * checks they stand in front of). The fields the kind does not read may hold
 * anything in *cmd and are 0 in *m, so that no NaN is carried along.
 */
static loco_status_t ik_checked_manoeuvre(const loco_manoeuvre_t *cmd, loco_manoeuvre_t *m)
{
    const loco_manoeuvre_t zero = { 0 };
    loco_status_t st = LOCO_OK;
    *m = zero;
    m->kind = cmd->kind;
    switch (cmd->kind) {
    case LOCO_MAN_STRAIGHT:
        st = loco_first_error(ik_take_command(&cmd->speed_mps, LOCO_CMD_SPEED_BOUND, &m->speed_mps),
                              ik_take_end_distance(cmd, m));
        break;
    case LOCO_MAN_ACKERMANN:
        st = loco_first_error(ik_take_command(&cmd->speed_mps, LOCO_CMD_SPEED_BOUND, &m->speed_mps),
                              ik_take_command(&cmd->heading_rad, LOCO_CMD_ANGLE_BOUND, &m->heading_rad));
        break;
    case LOCO_MAN_GENERIC_ACKERMANN:
        st = ik_take_generic_ackermann(cmd, m);
        break;
    case LOCO_MAN_POINT_TURN:
        st = loco_first_error(ik_take_command(&cmd->yaw_rate_radps, LOCO_CMD_YAW_BOUND, &m->yaw_rate_radps),
                              ik_take_end_rotation(cmd, m));
        break;
    case LOCO_MAN_GENERIC_POINT_TURN:
        /* An ICR that far is outside the footprint, whatever the rover. */
        st = ik_take_command(&cmd->yaw_rate_radps, LOCO_CMD_YAW_BOUND, &m->yaw_rate_radps);
        st = loco_first_error(st, ik_take_icr(cmd, LOCO_ERR_ICR_OUTSIDE, m));
        st = loco_first_error(st, ik_take_end_rotation(cmd, m));
        break;
    case LOCO_MAN_CRAB:
        st =
            loco_first_error(ik_take_command(&cmd->speed_mps, LOCO_CMD_SPEED_BOUND, &m->speed_mps),
                             ik_take_command(&cmd->crab_angle_rad, LOCO_CMD_ANGLE_BOUND, &m->crab_angle_rad));
        st = loco_first_error(st, ik_take_end_distance(cmd, m));
        break;
    case LOCO_MAN_STOP:
    default:
        break; /* STOP reads no field; the kind is checked by the caller */
    }
    return st;
}

static loco_status_t ik_stop(const float hold_steer_rad[LOCO_WHEEL_COUNT], loco_ik_result_t *out)
{
    bool finite = true;
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        out->wheels.steer_rad[i] = 0.0f;
        if ((hold_steer_rad != NULL) && !loco_finite_copy(&hold_steer_rad[i], &out->wheels.steer_rad[i])) {
            finite = false;
        }
        out->wheels.rate_radps[i] = 0.0f;
    }
    if (!finite) {
        return LOCO_ERR_NOT_FINITE;
    }
    out->twist.vx_mps = 0.0f;
    out->twist.vy_mps = 0.0f;
    out->twist.yaw_rate_radps = 0.0f;
    out->scale = 0.0f;
    out->warnings = 0U;
    return LOCO_OK;
}

/* Adds the clamps of a manoeuvre to a solved result. On an error the solver
 * has left out untouched (possibly never written), so it is not read then:
 * reading it was a use of an indeterminate value (found by make prove). */
static loco_status_t add_warnings(loco_status_t st, uint32_t warn, loco_ik_result_t *out)
{
    if (st == LOCO_OK) {
        out->warnings |= warn;
    }
    return st;
}

static loco_status_t ik_straight(const loco_rover_t *rover, loco_manoeuvre_t *m, loco_ik_result_t *out)
{
    uint32_t warn = 0U;
    m->speed_mps = ik_clamp_abs(m->speed_mps, rover->limits.max_speed_mps, &warn, LOCO_WARN_SPEED);
    const loco_twist_t shape = twist_translation(0.0f);
    const loco_status_t st = ik_solve_shape(rover, &shape, m->speed_mps, out);
    return add_warnings(st, warn, out);
}

/* Largest heading magnitude (on the side of `left`) the joint limit allows. */
static float heading_joint_bound_rad(const loco_rover_t *rover, bool left)
{
    const float r_bound_m = icr_y_bound_m(rover, 0.0f, left);
    return atan2f(rover->geometry.front_m, fabsf(r_bound_m));
}

static loco_status_t ik_ackermann(const loco_rover_t *rover, loco_manoeuvre_t *m, loco_ik_result_t *out)
{
    uint32_t warn = 0U;
    float phi_rad = ik_clamp_abs(m->heading_rad, rover->limits.max_heading_rad, &warn, LOCO_WARN_HEADING);
    const float joint_bound_rad = heading_joint_bound_rad(rover, phi_rad > 0.0f);
    phi_rad = ik_clamp_abs(phi_rad, joint_bound_rad, &warn, LOCO_WARN_STEER_LIMIT);
    m->heading_rad = phi_rad;
    m->speed_mps = ik_clamp_abs(m->speed_mps, rover->limits.max_speed_mps, &warn, LOCO_WARN_SPEED);

    /* Rotation about (0, R = a*cot(phi)) per unit of the reference speed,
     * written without R: at the CM v = omega*R, at the virtual wheel
     * v = omega*a/sin(phi). */
    const float a_m = rover->geometry.front_m;
    loco_twist_t shape;
    if (rover->speed_ref == LOCO_SPEED_AT_VIRTUAL_WHEEL) {
        shape.vx_mps = cosf(phi_rad);
        shape.vy_mps = 0.0f;
        shape.yaw_rate_radps = sinf(phi_rad) / a_m;
    } else {
        shape.vx_mps = 1.0f;
        shape.vy_mps = 0.0f;
        /* |phi| < pi/2 (loco_rover_validate): the bound changes no value,
         * it states the tangent's range for make prove. */
        shape.yaw_rate_radps = fminf(fmaxf(tanf(phi_rad), -LOCO_MAX_TAN_HEADING), LOCO_MAX_TAN_HEADING) / a_m;
    }
    const loco_status_t st = ik_solve_shape(rover, &shape, m->speed_mps, out);
    return add_warnings(st, warn, out);
}

static loco_status_t ik_generic_ackermann(const loco_rover_t *rover, loco_manoeuvre_t *m,
                                          loco_ik_result_t *out)
{
    /* |ICR| <= LOCO_ICR_MAX_M and the control point within the longest
     * dimension are checked by ik_checked_manoeuvre. */
    const box_t box = ik_footprint(&rover->geometry);
    if (!ik_in_box(&box, m->control_x_m, m->control_y_m)) {
        return LOCO_ERR_CONTROL_POINT;
    }
    const bool left = m->icr_y_m > box.y_max_m;
    if (!left && !(m->icr_y_m < box.y_min_m)) {
        return LOCO_ERR_ICR_INSIDE;
    }
    uint32_t warn = 0U;
    const float bound_m = icr_y_bound_m(rover, m->icr_x_m, left);
    const bool too_close = left ? (m->icr_y_m < bound_m) : (m->icr_y_m > bound_m);
    if (too_close) {
        m->icr_y_m = bound_m;
        warn |= LOCO_WARN_STEER_LIMIT;
    }
    m->speed_mps = ik_clamp_abs(m->speed_mps, rover->limits.max_speed_mps, &warn, LOCO_WARN_SPEED);

    /* The control point p moves at |omega|*|p - c|, forward when omega and
     * (y_c - y_p) have the same sign (v_p,x = omega*(y_c - y_p)). The control
     * point is inside the box and the ICR beyond it, so the distance is > 0. */
    const float dist_m = hypotf(m->control_x_m - m->icr_x_m, m->control_y_m - m->icr_y_m);
    /* An ICR on the control point would need an unbounded yaw rate (and
     * 1/dist overflows once dist is tiny): it is treated as inside. */
    if (dist_m < LOCO_ON_ICR_M) {
        return LOCO_ERR_ICR_INSIDE;
    }
    const float omega_per_speed = copysignf(1.0f, m->icr_y_m - m->control_y_m) / dist_m;
    loco_twist_t shape = twist_about_icr(m->icr_x_m, m->icr_y_m);
    shape.vx_mps *= omega_per_speed;
    shape.vy_mps *= omega_per_speed;
    shape.yaw_rate_radps *= omega_per_speed;
    const loco_status_t st = ik_solve_shape(rover, &shape, m->speed_mps, out);
    return add_warnings(st, warn, out);
}

static loco_status_t ik_point_turn(const loco_rover_t *rover, loco_manoeuvre_t *m, bool generic,
                                   loco_ik_result_t *out)
{
    if (generic) {
        const box_t box = ik_footprint(&rover->geometry);
        if (!ik_in_box(&box, m->icr_x_m, m->icr_y_m)) {
            return LOCO_ERR_ICR_OUTSIDE;
        }
    } else {
        m->icr_x_m = 0.0f;
        m->icr_y_m = 0.0f;
    }
    uint32_t warn = 0U;
    m->yaw_rate_radps =
        ik_clamp_abs(m->yaw_rate_radps, rover->limits.max_yaw_rate_radps, &warn, LOCO_WARN_YAW_RATE);
    const loco_twist_t shape = twist_about_icr(m->icr_x_m, m->icr_y_m);
    const loco_status_t st = ik_solve_shape(rover, &shape, m->yaw_rate_radps, out);
    return add_warnings(st, warn, out);
}

static loco_status_t ik_crab(const loco_rover_t *rover, loco_manoeuvre_t *m, loco_ik_result_t *out)
{
    const loco_limits_t *l = &rover->limits;
    uint32_t warn = 0U;
    float angle_rad = ik_clamp_abs(m->crab_angle_rad, l->max_crab_angle_rad, &warn, LOCO_WARN_CRAB_ANGLE);
    angle_rad = ik_clamp_abs(angle_rad, l->max_steer_rad, &warn, LOCO_WARN_STEER_LIMIT);
    m->crab_angle_rad = angle_rad;
    if (l->crab_forward_only && (m->speed_mps < 0.0f)) {
        m->speed_mps = 0.0f;
        warn |= LOCO_WARN_CRAB_REVERSE;
    }
    m->speed_mps = ik_clamp_abs(m->speed_mps, l->max_crab_speed_mps, &warn, LOCO_WARN_CRAB_SPEED);
    const loco_twist_t shape = twist_translation(angle_rad);
    const loco_status_t st = ik_solve_shape(rover, &shape, m->speed_mps, out);
    return add_warnings(st, warn, out);
}

loco_status_t loco_ik_manoeuvre(const loco_rover_t *rover, const loco_manoeuvre_t *cmd,
                                const float hold_steer_rad[LOCO_WHEEL_COUNT], loco_ik_result_t *out)
{
    if ((cmd == NULL) || (out == NULL)) {
        return LOCO_ERR_NULL;
    }
    /* Work on checked copies (loco_float.h), so that out is untouched on
     * any error and nothing below reads an unchecked float. */
    loco_rover_t rv;
    loco_status_t st = loco_rover_check(rover, &rv);
    if (st != LOCO_OK) {
        return st;
    }
    loco_manoeuvre_t m;
    st = ik_checked_manoeuvre(cmd, &m);
    if (st != LOCO_OK) {
        return st;
    }
    /* Zeroed: a solver that fails leaves it partly unwritten, and the copy to
     * out below must not depend on the analyser seeing which (make prove). */
    loco_ik_result_t r = { 0 };
    switch (m.kind) {
    case LOCO_MAN_STOP:
        st = ik_stop(hold_steer_rad, &r);
        break;
    case LOCO_MAN_STRAIGHT:
        st = ik_straight(&rv, &m, &r);
        break;
    case LOCO_MAN_ACKERMANN:
        st = ik_ackermann(&rv, &m, &r);
        break;
    case LOCO_MAN_GENERIC_ACKERMANN:
        st = ik_generic_ackermann(&rv, &m, &r);
        break;
    case LOCO_MAN_POINT_TURN:
        st = ik_point_turn(&rv, &m, false, &r);
        break;
    case LOCO_MAN_GENERIC_POINT_TURN:
        st = ik_point_turn(&rv, &m, true, &r);
        break;
    case LOCO_MAN_CRAB:
        st = ik_crab(&rv, &m, &r);
        break;
    default:
        st = LOCO_ERR_BAD_KIND;
        break;
    }
    if (st == LOCO_OK) {
        r.effective = m;
        *out = r;
    }
    return st;
}

const char *loco_status_name(loco_status_t status)
{
    const char *name = "unknown";
    switch (status) {
    case LOCO_OK:
        name = "ok";
        break;
    case LOCO_ERR_NULL:
        name = "null";
        break;
    case LOCO_ERR_NOT_FINITE:
        name = "not_finite";
        break;
    case LOCO_ERR_BAD_GEOMETRY:
        name = "bad_geometry";
        break;
    case LOCO_ERR_BAD_LIMITS:
        name = "bad_limits";
        break;
    case LOCO_ERR_BAD_KIND:
        name = "bad_kind";
        break;
    case LOCO_ERR_BAD_PARAM:
        name = "bad_param";
        break;
    case LOCO_ERR_ICR_INSIDE:
        name = "icr_inside";
        break;
    case LOCO_ERR_ICR_OUTSIDE:
        name = "icr_outside";
        break;
    case LOCO_ERR_CONTROL_POINT:
        name = "control_point";
        break;
    case LOCO_ERR_STEER_LIMIT:
        name = "steer_limit";
        break;
    case LOCO_ERR_DEGENERATE:
        name = "degenerate";
        break;
    case LOCO_ERR_BAD_DT:
        name = "bad_dt";
        break;
    case LOCO_ERR_BAD_TELEMETRY:
        name = "bad_telemetry";
        break;
    case LOCO_ERR_BAD_CONFIG:
        name = "bad_config";
        break;
    case LOCO_ERR_INTERNAL:
        name = "internal";
        break;
    case LOCO_ERR_FDIR_LATCHED:
        name = "fdir_latched";
        break;
    default:
        break;
    }
    return name;
}
