/*
 * slip_monitor.c — wheel odometry against visual odometry over a sliding
 * window; the estimate and trigger rules are in slip_monitor.h.
 */
#include "slip_monitor.h"

#include <math.h>
#include <stddef.h>

#define SLIP_PI_RAD     3.14159274f
#define SLIP_TWO_PI_RAD 6.28318548f
/* Estimates are clamped to this band: beyond it the number only says "no grip". */
#define SLIP_MIN_ESTIMATE (-2.0f)
#define SLIP_MAX_ESTIMATE 2.0f

static bool in_range(float v, float lo, float hi)
{
    return isfinite(v) && (v >= lo) && (v <= hi);
}

/* An angle difference of two values in [-pi, pi], folded into [-pi, pi]. */
static float wrap_diff(float a_rad, float b_rad)
{
    float d = a_rad - b_rad;
    if (d > SLIP_PI_RAD) {
        d -= SLIP_TWO_PI_RAD;
    } else if (d < -SLIP_PI_RAD) {
        d += SLIP_TWO_PI_RAD;
    } else {
        /* already folded */
    }
    return d;
}

loco_status_t loco_slip_config_check(const loco_slip_config_t *cfg)
{
    loco_status_t st = LOCO_OK;
    if (cfg == NULL) {
        st = LOCO_ERR_NULL;
    } else if (cfg->enabled) {
        const bool ok = in_range(cfg->threshold, 1.0e-3f, SLIP_MAX_ESTIMATE) && in_range(cfg->hold_s, 0.0f, 60.0f) &&
                        in_range(cfg->window_s, 1.0e-3f, 60.0f) && in_range(cfg->min_distance_m, 1.0e-4f, 10.0f) &&
                        in_range(cfg->min_rotation_rad, 1.0e-4f, 3.0f);
        st = ok ? LOCO_OK : LOCO_ERR_BAD_CONFIG;
    } else {
        /* disabled: its values are never read */
    }
    return st;
}

loco_status_t loco_slip_init(loco_slip_monitor_t *m, const loco_slip_config_t *cfg)
{
    loco_status_t st = LOCO_ERR_NULL;
    if (m != NULL) {
        st = loco_slip_config_check(cfg);
    }
    if (st == LOCO_OK) {
        const loco_slip_monitor_t zero = { 0 };
        *m = zero;
        m->cfg = *cfg;
    }
    return st;
}

void loco_slip_reset(loco_slip_monitor_t *m)
{
    if (m != NULL) {
        const loco_slip_config_t cfg = m->cfg;
        const loco_slip_monitor_t zero = { 0 };
        *m = zero;
        m->cfg = cfg;
    }
}

loco_status_t loco_slip_odometry(loco_slip_monitor_t *m, const loco_twist_t *twist, float dt_s)
{
    loco_status_t st = LOCO_OK;
    if ((m == NULL) || (twist == NULL)) {
        st = LOCO_ERR_NULL;
    } else if (!in_range(dt_s, 1.0e-6f, 1.0f)) {
        st = LOCO_ERR_BAD_DT;
    } else if (!in_range(twist->vx_mps, -LOCO_SLIP_MAX_SPEED_MPS, LOCO_SLIP_MAX_SPEED_MPS) ||
               !in_range(twist->vy_mps, -LOCO_SLIP_MAX_SPEED_MPS, LOCO_SLIP_MAX_SPEED_MPS) ||
               !in_range(twist->yaw_rate_radps, -LOCO_SLIP_MAX_YAW_RATE_RADPS, LOCO_SLIP_MAX_YAW_RATE_RADPS)) {
        st = LOCO_ERR_BAD_TELEMETRY;
    } else {
        const float c = cosf(m->odo_yaw_rad);
        const float s = sinf(m->odo_yaw_rad);
        m->odo_x_m += ((twist->vx_mps * c) - (twist->vy_mps * s)) * dt_s;
        m->odo_y_m += ((twist->vx_mps * s) + (twist->vy_mps * c)) * dt_s;
        m->odo_yaw_rad = wrap_diff(m->odo_yaw_rad + (twist->yaw_rate_radps * dt_s), 0.0f);
        if ((fabsf(m->odo_x_m) > LOCO_SLIP_MAX_POS_M) || (fabsf(m->odo_y_m) > LOCO_SLIP_MAX_POS_M)) {
            loco_slip_reset(m); /* re-based: the window restarts at the origin */
        }
    }
    return st;
}

static bool vo_sample_ok(const loco_slip_monitor_t *m, const loco_vo_sample_t *s)
{
    bool ok = in_range(s->t_s, 0.0f, LOCO_SLIP_MAX_TIME_S) && in_range(s->x_m, -LOCO_SLIP_MAX_POS_M, LOCO_SLIP_MAX_POS_M) &&
              in_range(s->y_m, -LOCO_SLIP_MAX_POS_M, LOCO_SLIP_MAX_POS_M) &&
              in_range(s->yaw_rad, -SLIP_PI_RAD, SLIP_PI_RAD);
    if (ok && (m->count > 0U)) {
        ok = s->t_s > m->ring[m->head % LOCO_SLIP_RING].vo.t_s;
    }
    return ok;
}

/* The oldest stored sample within the window of the newest (its index). */
static uint32_t window_start(const loco_slip_monitor_t *m)
{
    const float t_new = m->ring[m->head % LOCO_SLIP_RING].vo.t_s;
    uint32_t best = m->head % LOCO_SLIP_RING;
    for (uint32_t k = 1U; k < m->count; k++) {
        const uint32_t i = ((m->head + LOCO_SLIP_RING) - k) % LOCO_SLIP_RING;
        if ((t_new - m->ring[i].vo.t_s) <= m->cfg.window_s) {
            best = i;
        }
    }
    return best;
}

/* A displacement expressed in the rover frame at heading yaw_rad. */
static void to_body(float dx_m, float dy_m, float yaw_rad, float *bx_m, float *by_m)
{
    const float c = cosf(yaw_rad);
    const float s = sinf(yaw_rad);
    *bx_m = (c * dx_m) + (s * dy_m);
    *by_m = (c * dy_m) - (s * dx_m);
}

/* Slip between samples o and n; false when the wheels moved too little. */
static bool estimate(const loco_slip_monitor_t *m, const loco_slip_sample_t *o, const loco_slip_sample_t *n,
                     bool point_turn, float *slip)
{
    bool ok = false;
    float ratio = 0.0f;
    if (point_turn) {
        const float rot_w_folded = wrap_diff(n->odo_yaw_rad, o->odo_yaw_rad);
        if (fabsf(rot_w_folded) >= m->cfg.min_rotation_rad) {
            ratio = wrap_diff(n->vo.yaw_rad, o->vo.yaw_rad) / rot_w_folded;
            ok = true;
        }
    } else {
        float wx = 0.0f;
        float wy = 0.0f;
        float vx = 0.0f;
        float vy = 0.0f;
        to_body(n->odo_x_m - o->odo_x_m, n->odo_y_m - o->odo_y_m, o->odo_yaw_rad, &wx, &wy);
        to_body(n->vo.x_m - o->vo.x_m, n->vo.y_m - o->vo.y_m, o->vo.yaw_rad, &vx, &vy);
        const float d_wheel = hypotf(wx, wy);
        if (d_wheel >= m->cfg.min_distance_m) {
            ratio = ((vx * wx) + (vy * wy)) / (d_wheel * d_wheel);
            ok = true;
        }
    }
    *slip = fminf(SLIP_MAX_ESTIMATE, fmaxf(SLIP_MIN_ESTIMATE, 1.0f - ratio));
    return ok;
}

static void update_trigger(loco_slip_monitor_t *m, float t_s)
{
    if (m->has_estimate && (m->slip >= m->cfg.threshold)) {
        if (!m->over) {
            m->over = true;
            m->over_since_s = t_s;
        }
        if ((t_s - m->over_since_s) >= m->cfg.hold_s) {
            m->fired = true;
        }
    } else {
        m->over = false;
    }
}

static void store_and_estimate(loco_slip_monitor_t *m, const loco_vo_sample_t *s, bool point_turn)
{
    m->head = (m->count == 0U) ? 0U : ((m->head + 1U) % LOCO_SLIP_RING);
    if (m->count < LOCO_SLIP_RING) {
        m->count++;
    }
    loco_slip_sample_t *n = &m->ring[m->head];
    n->vo = *s;
    n->odo_x_m = m->odo_x_m;
    n->odo_y_m = m->odo_y_m;
    n->odo_yaw_rad = m->odo_yaw_rad;
    m->has_estimate = false;
    if (m->count >= 2U) {
        const loco_slip_sample_t *o = &m->ring[window_start(m)];
        if ((s->t_s - o->vo.t_s) >= (0.5f * m->cfg.window_s)) {
            m->has_estimate = estimate(m, o, n, point_turn, &m->slip);
        }
    }
    update_trigger(m, s->t_s);
}

loco_status_t loco_slip_vo(loco_slip_monitor_t *m, const loco_vo_sample_t *s, bool point_turn, bool *fired)
{
    loco_status_t st = LOCO_OK;
    if ((m == NULL) || (s == NULL) || (fired == NULL)) {
        st = LOCO_ERR_NULL;
    } else if (!m->cfg.enabled) {
        *fired = false;
    } else if (!vo_sample_ok(m, s)) {
        *fired = m->fired;
        st = LOCO_ERR_BAD_TELEMETRY;
    } else {
        store_and_estimate(m, s, point_turn);
        *fired = m->fired;
    }
    return st;
}
