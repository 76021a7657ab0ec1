/*
 * ik.c — inverse kinematics: one rigid-body rule, thin manoeuvre cases.
 */
#include "ik.h"

#include <math.h>
#include <stddef.h>

/* float(pi/2) rounds up, so "<= LOCO_HALF_PI_RAD" admits the true pi/2. */
#define LOCO_HALF_PI_RAD 1.57079637f
#define LOCO_PI_RAD      3.14159274f

static bool ik_all_finite(const float *v, uint32_t n)
{
    bool ok = true;
    for (uint32_t i = 0U; i < n; i++) {
        if (!isfinite(v[i])) {
            ok = false;
        }
    }
    return ok;
}

loco_status_t loco_geometry_init(loco_geometry_t *geom, float track_m, float front_m, float rear_m,
                                 float wheel_radius_m)
{
    const float dims[4] = { track_m, front_m, rear_m, wheel_radius_m };
    if (geom == NULL) {
        return LOCO_ERR_NULL;
    }
    if (!ik_all_finite(dims, 4U)) {
        return LOCO_ERR_NOT_FINITE;
    }
    if ((track_m <= 0.0f) || (front_m <= 0.0f) || (rear_m <= 0.0f) || (wheel_radius_m <= 0.0f)) {
        return LOCO_ERR_BAD_GEOMETRY;
    }
    const float half_w_m = 0.5f * track_m;
    const float x_m[LOCO_WHEEL_COUNT] = { front_m, front_m, 0.0f, 0.0f, -rear_m, -rear_m };
    const float y_m[LOCO_WHEEL_COUNT] = { half_w_m, -half_w_m, half_w_m, -half_w_m, half_w_m, -half_w_m };
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        geom->x_m[i] = x_m[i];
        geom->y_m[i] = y_m[i];
    }
    geom->track_m = track_m;
    geom->front_m = front_m;
    geom->rear_m = rear_m;
    geom->wheel_radius_m = wheel_radius_m;
    return LOCO_OK;
}

static loco_status_t ik_validate_geometry(const loco_geometry_t *g)
{
    const float dims[4] = { g->track_m, g->front_m, g->rear_m, g->wheel_radius_m };
    if (!ik_all_finite(dims, 4U) || !ik_all_finite(g->x_m, LOCO_WHEEL_COUNT) ||
        !ik_all_finite(g->y_m, LOCO_WHEEL_COUNT)) {
        return LOCO_ERR_NOT_FINITE;
    }
    if ((g->track_m <= 0.0f) || (g->front_m <= 0.0f) || (g->rear_m <= 0.0f) || (g->wheel_radius_m <= 0.0f)) {
        return LOCO_ERR_BAD_GEOMETRY;
    }
    return LOCO_OK;
}

static loco_status_t ik_validate_limits(const loco_limits_t *l)
{
    const float v[7] = { l->max_heading_rad,     l->max_speed_mps,      l->max_crab_angle_rad,
                         l->max_crab_speed_mps,  l->max_yaw_rate_radps, l->max_steer_rad,
                         l->max_wheel_rate_radps };
    if (!ik_all_finite(v, 7U)) {
        return LOCO_ERR_NOT_FINITE;
    }
    /* A heading of pi/2 would put the Ackermann ICR on the middle axle centre. */
    const bool heading_ok = (l->max_heading_rad >= 0.0f) && (l->max_heading_rad < LOCO_HALF_PI_RAD);
    const bool crab_ok = (l->max_crab_angle_rad >= 0.0f) && (l->max_crab_angle_rad <= LOCO_HALF_PI_RAD);
    const bool steer_ok = (l->max_steer_rad > 0.0f) && (l->max_steer_rad <= LOCO_HALF_PI_RAD);
    const bool rest_ok = (l->max_speed_mps >= 0.0f) && (l->max_crab_speed_mps >= 0.0f) &&
                         (l->max_yaw_rate_radps >= 0.0f) && (l->max_wheel_rate_radps > 0.0f);
    if (!heading_ok || !crab_ok || !steer_ok || !rest_ok) {
        return LOCO_ERR_BAD_LIMITS;
    }
    return LOCO_OK;
}

loco_status_t loco_rover_validate(const loco_rover_t *rover)
{
    if (rover == NULL) {
        return LOCO_ERR_NULL;
    }
    loco_status_t st = ik_validate_geometry(&rover->geometry);
    if (st == LOCO_OK) {
        st = ik_validate_limits(&rover->limits);
    }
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

loco_twist_t loco_twist_about_icr(float icr_x_m, float icr_y_m)
{
    const loco_twist_t t = { icr_y_m, -icr_x_m, 1.0f };
    return t;
}

loco_twist_t loco_twist_translation(float angle_rad)
{
    const loco_twist_t t = { cosf(angle_rad), sinf(angle_rad), 0.0f };
    return t;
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

static float ik_clamp_abs(float v, float limit, uint32_t *warnings, uint32_t bit)
{
    float out = v;
    if (v > limit) {
        out = limit;
        *warnings |= bit;
    } else if (v < -limit) {
        out = -limit;
        *warnings |= bit;
    } else {
        /* within the limit */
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
    if ((fabsf(scale) * max_unit_rate) > max_rate) {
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

loco_status_t loco_ik_solve(const loco_rover_t *rover, const loco_twist_t *shape, float scale,
                            loco_ik_result_t *out)
{
    if ((shape == NULL) || (out == NULL)) {
        return LOCO_ERR_NULL;
    }
    const loco_status_t st = loco_rover_validate(rover);
    if (st != LOCO_OK) {
        return st;
    }
    const float v[4] = { shape->vx_mps, shape->vy_mps, shape->yaw_rate_radps, scale };
    if (!ik_all_finite(v, 4U)) {
        return LOCO_ERR_NOT_FINITE;
    }
    return ik_solve_shape(rover, shape, scale, out);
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

/* cot of the joint limit, >= 0 (cosf(float(pi/2)) is slightly negative). */
static float cot_steer_limit(const loco_limits_t *l)
{
    return fmaxf(cosf(l->max_steer_rad), 0.0f) / sinf(l->max_steer_rad);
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

/* The fields each kind reads; STOP reads none. */
static bool fields_finite(const loco_manoeuvre_t *m)
{
    const float v[10] = { m->speed_mps,        m->heading_rad,   m->crab_angle_rad, m->yaw_rate_radps,
                          m->icr_x_m,          m->icr_y_m,       m->control_x_m,    m->control_y_m,
                          m->end_rotation_rad, m->end_distance_m };
    bool used[10] = { false, false, false, false, false, false, false, false, false, false };
    switch (m->kind) {
    case LOCO_MAN_STOP:
        break;
    case LOCO_MAN_STRAIGHT:
        used[0] = true;
        used[9] = true;
        break;
    case LOCO_MAN_ACKERMANN:
        used[0] = true;
        used[1] = true;
        break;
    case LOCO_MAN_GENERIC_ACKERMANN:
        used[0] = true;
        used[4] = true;
        used[5] = true;
        used[6] = true;
        used[7] = true;
        break;
    case LOCO_MAN_POINT_TURN:
        used[3] = true;
        used[8] = true;
        break;
    case LOCO_MAN_GENERIC_POINT_TURN:
        used[3] = true;
        used[4] = true;
        used[5] = true;
        used[8] = true;
        break;
    case LOCO_MAN_CRAB:
        used[0] = true;
        used[2] = true;
        used[9] = true;
        break;
    default:
        break; /* kind checked by the caller */
    }
    bool ok = true;
    for (uint32_t i = 0U; i < 10U; i++) {
        if (used[i] && !isfinite(v[i])) {
            ok = false;
        }
    }
    return ok;
}

static loco_status_t ik_stop(const float hold_steer_rad[LOCO_WHEEL_COUNT], loco_ik_result_t *out)
{
    if ((hold_steer_rad != NULL) && !ik_all_finite(hold_steer_rad, LOCO_WHEEL_COUNT)) {
        return LOCO_ERR_NOT_FINITE;
    }
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        out->wheels.steer_rad[i] = (hold_steer_rad != NULL) ? hold_steer_rad[i] : 0.0f;
        out->wheels.rate_radps[i] = 0.0f;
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
    const loco_twist_t shape = loco_twist_translation(0.0f);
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
        shape.yaw_rate_radps = tanf(phi_rad) / a_m;
    }
    const loco_status_t st = ik_solve_shape(rover, &shape, m->speed_mps, out);
    return add_warnings(st, warn, out);
}

static loco_status_t ik_generic_ackermann(const loco_rover_t *rover, loco_manoeuvre_t *m,
                                          loco_ik_result_t *out)
{
    const box_t box = ik_footprint(&rover->geometry);
    if ((fabsf(m->icr_x_m) > LOCO_ICR_MAX_M) || (fabsf(m->icr_y_m) > LOCO_ICR_MAX_M)) {
        return LOCO_ERR_BAD_PARAM;
    }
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
    const float omega_per_speed = copysignf(1.0f, m->icr_y_m - m->control_y_m) / dist_m;
    loco_twist_t shape = loco_twist_about_icr(m->icr_x_m, m->icr_y_m);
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
    const loco_twist_t shape = loco_twist_about_icr(m->icr_x_m, m->icr_y_m);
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
    const loco_twist_t shape = loco_twist_translation(angle_rad);
    const loco_status_t st = ik_solve_shape(rover, &shape, m->speed_mps, out);
    return add_warnings(st, warn, out);
}

loco_status_t loco_ik_manoeuvre(const loco_rover_t *rover, const loco_manoeuvre_t *cmd,
                                const float hold_steer_rad[LOCO_WHEEL_COUNT], loco_ik_result_t *out)
{
    if ((cmd == NULL) || (out == NULL)) {
        return LOCO_ERR_NULL;
    }
    loco_status_t st = loco_rover_validate(rover);
    if (st != LOCO_OK) {
        return st;
    }
    if (!fields_finite(cmd)) {
        return LOCO_ERR_NOT_FINITE;
    }
    if ((cmd->end_distance_m < 0.0f) || (cmd->end_rotation_rad < 0.0f)) {
        if ((cmd->kind == LOCO_MAN_STRAIGHT) || (cmd->kind == LOCO_MAN_CRAB) ||
            (cmd->kind == LOCO_MAN_POINT_TURN) || (cmd->kind == LOCO_MAN_GENERIC_POINT_TURN)) {
            return LOCO_ERR_BAD_PARAM;
        }
    }
    /* Work on copies so that out is untouched on any error. */
    loco_manoeuvre_t m = *cmd;
    /* Zeroed: a solver that fails leaves it partly unwritten, and the copy to
     * out below must not depend on the analyser seeing which (make prove). */
    loco_ik_result_t r = { 0 };
    switch (m.kind) {
    case LOCO_MAN_STOP:
        st = ik_stop(hold_steer_rad, &r);
        break;
    case LOCO_MAN_STRAIGHT:
        st = ik_straight(rover, &m, &r);
        break;
    case LOCO_MAN_ACKERMANN:
        st = ik_ackermann(rover, &m, &r);
        break;
    case LOCO_MAN_GENERIC_ACKERMANN:
        st = ik_generic_ackermann(rover, &m, &r);
        break;
    case LOCO_MAN_POINT_TURN:
        st = ik_point_turn(rover, &m, false, &r);
        break;
    case LOCO_MAN_GENERIC_POINT_TURN:
        st = ik_point_turn(rover, &m, true, &r);
        break;
    case LOCO_MAN_CRAB:
        st = ik_crab(rover, &m, &r);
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
