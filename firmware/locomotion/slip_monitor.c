/*
 * slip_monitor.c — wheel odometry against visual odometry over a sliding
 * window; the estimate and trigger rules are in slip_monitor.h.
 */
#include "slip_monitor.h"

#include "loco_float.h"

#include <math.h>
#include <stddef.h>

#define SLIP_PI_RAD     3.14159274f
#define SLIP_TWO_PI_RAD 6.28318548f
/* Estimates are clamped to this band: beyond it the number only says "no grip". */
#define SLIP_MIN_ESTIMATE (-2.0f)
#define SLIP_MAX_ESTIMATE 2.0f

/* *v into *dst when it is finite and within [lo, hi], else lo; true when it
 * was. Through loco_take_float (loco_float.h): finiteness is judged on the
 * bits, so a NaN never takes part in a comparison (make prove). */
static bool take(const float *v, float lo, float hi, float *dst)
{
    return loco_take_float(v, lo, hi, LOCO_ERR_BAD_PARAM, dst) == LOCO_OK;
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

/* Copies in into out, each value bounded to its range; true when every
 * value was within it. out is in range whatever in holds. */
static bool slip_cfg_copy(const loco_slip_config_t *in, loco_slip_config_t *out)
{
    bool ok = take(&in->threshold, 1.0e-3f, SLIP_MAX_ESTIMATE, &out->threshold);
    ok = take(&in->hold_s, 0.0f, 60.0f, &out->hold_s) && ok;
    ok = take(&in->window_s, 1.0e-3f, 60.0f, &out->window_s) && ok;
    ok = take(&in->min_distance_m, 1.0e-4f, 10.0f, &out->min_distance_m) && ok;
    ok = take(&in->min_rotation_rad, 1.0e-4f, 3.0f, &out->min_rotation_rad) && ok;
    out->enabled = in->enabled;
    return ok;
}

loco_status_t loco_slip_config_check(const loco_slip_config_t *cfg)
{
    loco_status_t st = LOCO_ERR_NULL;
    if (cfg != NULL) {
        loco_slip_config_t scratch;
        const bool ok = slip_cfg_copy(cfg, &scratch);
        /* disabled: its values are never used */
        st = (ok || !cfg->enabled) ? LOCO_OK : LOCO_ERR_BAD_CONFIG;
    }
    return st;
}

loco_status_t loco_slip_init(loco_slip_monitor_t *m, const loco_slip_config_t *cfg)
{
    loco_status_t st = LOCO_ERR_NULL;
    if ((m != NULL) && (cfg != NULL)) {
        /* m is always written: a refused config leaves the monitor disabled,
         * and every value it holds is within its range */
        const loco_slip_monitor_t zero = { 0 };
        loco_slip_config_t c;
        const bool ok = slip_cfg_copy(cfg, &c);
        st = (ok || !c.enabled) ? LOCO_OK : LOCO_ERR_BAD_CONFIG;
        c.enabled = c.enabled && ok;
        *m = zero;
        m->cfg = c;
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

loco_status_t loco_slip_odometry(loco_slip_monitor_t *m, const loco_twist_t *twist, const float *dt_s)
{
    loco_status_t st = LOCO_OK;
    float dt = 0.0f;
    float vx = 0.0f;
    float vy = 0.0f;
    float w = 0.0f;
    if ((m == NULL) || (twist == NULL) || (dt_s == NULL)) {
        st = LOCO_ERR_NULL;
    } else if (!take(dt_s, 1.0e-6f, 1.0f, &dt)) {
        st = LOCO_ERR_BAD_DT;
    } else {
        bool ok = take(&twist->vx_mps, -LOCO_SLIP_MAX_SPEED_MPS, LOCO_SLIP_MAX_SPEED_MPS, &vx);
        ok = take(&twist->vy_mps, -LOCO_SLIP_MAX_SPEED_MPS, LOCO_SLIP_MAX_SPEED_MPS, &vy) && ok;
        ok = take(&twist->yaw_rate_radps, -LOCO_SLIP_MAX_YAW_RATE_RADPS, LOCO_SLIP_MAX_YAW_RATE_RADPS, &w) &&
             ok;
        st = ok ? LOCO_OK : LOCO_ERR_BAD_TELEMETRY;
    }
    if (st == LOCO_OK) {
        const float c = cosf(m->odo_yaw_rad);
        const float s = sinf(m->odo_yaw_rad);
        const float x = m->odo_x_m + (((vx * c) - (vy * s)) * dt);
        const float y = m->odo_y_m + (((vx * s) + (vy * c)) * dt);
        m->odo_yaw_rad = wrap_diff(m->odo_yaw_rad + (w * dt), 0.0f);
        if ((x > LOCO_SLIP_MAX_POS_M) || (x < -LOCO_SLIP_MAX_POS_M) || (y > LOCO_SLIP_MAX_POS_M) ||
            (y < -LOCO_SLIP_MAX_POS_M)) {
            loco_slip_reset(m); /* re-based: the window restarts at the origin */
        } else {
            m->odo_x_m = x;
            m->odo_y_m = y;
        }
    }
    return st;
}

/* s checked and bounded into *out; false when a value was out of range or
 * the sample is not newer than the newest stored. */
static bool vo_sample_take(const loco_slip_monitor_t *m, const loco_vo_sample_t *s, loco_vo_sample_t *out)
{
    bool ok = take(&s->t_s, 0.0f, LOCO_SLIP_MAX_TIME_S, &out->t_s);
    ok = take(&s->x_m, -LOCO_SLIP_MAX_POS_M, LOCO_SLIP_MAX_POS_M, &out->x_m) && ok;
    ok = take(&s->y_m, -LOCO_SLIP_MAX_POS_M, LOCO_SLIP_MAX_POS_M, &out->y_m) && ok;
    ok = take(&s->yaw_rad, -SLIP_PI_RAD, SLIP_PI_RAD, &out->yaw_rad) && ok;
    if (ok && (m->count > 0U)) {
        ok = out->t_s > m->ring[m->head % LOCO_SLIP_RING].vo.t_s;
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
        const float rot_w = wrap_diff(n->odo_yaw_rad, o->odo_yaw_rad);
        const float rot_vo = wrap_diff(n->vo.yaw_rad, o->vo.yaw_rad);
        const float lim = m->cfg.min_rotation_rad;
        /* one branch per sign: each divisor is then bounded away from 0 */
        if (rot_w >= lim) {
            ratio = rot_vo / rot_w;
            ok = true;
        } else if (rot_w <= -lim) {
            ratio = (-rot_vo) / (-rot_w);
            ok = true;
        } else {
            /* the wheels turned too little */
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
    } else {
        loco_vo_sample_t v = { 0.0f, 0.0f, 0.0f, 0.0f };
        if (vo_sample_take(m, s, &v)) {
            store_and_estimate(m, &v, point_turn);
        } else {
            st = LOCO_ERR_BAD_TELEMETRY;
        }
        *fired = m->fired;
    }
    return st;
}
