/**
 * @file ctrl.c
 * @brief The per-axis current controller: PI(D) on the weighted rate and
 *        position error, friction boost and kick-start (steps in ctrl.h).
 */
#include "ctrl.h"

#include "fw_math.h"

#include <math.h>

#define CTRL_TWO_PI 6.28318530717958647692f

static bool non_negative(float x)
{
    return fw_is_finite(x) && (x >= 0.0f);
}

float ctrl_lpf_alpha(float f_hz, float dt_s)
{
    float alpha = 1.0f; /* filter off: the output is the input */
    if ((f_hz > 0.0f) && (dt_s > 0.0f)) {
        alpha = 1.0f - expf(-CTRL_TWO_PI * f_hz * dt_s);
    }
    return alpha;
}

static bool config_ok(const ctrl_config_t *cfg, float dt_s)
{
    float nyquist_hz = 0.5f / dt_s;
    return non_negative(cfg->kp_a_per_radps) && non_negative(cfg->ki_a_per_rad) &&
           non_negative(cfg->kd_a_per_radps2) && non_negative(cfg->w_rate) &&
           non_negative(cfg->w_pos_per_s) && non_negative(cfg->rate_lpf_hz) &&
           (cfg->rate_lpf_hz < nyquist_hz) && non_negative(cfg->pos_lpf_hz) &&
           (cfg->pos_lpf_hz < nyquist_hz) && non_negative(cfg->integ_limit_a) &&
           fw_is_finite(cfg->out_limit_a) && (cfg->out_limit_a > 0.0f) && fw_is_finite(cfg->fb_w_rate) &&
           fw_is_finite(cfg->fb_w_pos_per_s) && non_negative(cfg->fb_deadband_radps) &&
           non_negative(cfg->kick_max_s) && fw_is_finite(cfg->kick_end_radps) && (cfg->kick_end_radps > 0.0f);
}

bool ctrl_init(ctrl_t *c, const ctrl_config_t *cfg, float dt_s)
{
    bool ok = fw_is_finite(dt_s) && (dt_s > 0.0f) && config_ok(cfg, dt_s);
    c->dt_s = (fw_is_finite(dt_s) && (dt_s > 0.0f)) ? dt_s : 1.0e-3f;
    if (ok) {
        c->cfg = *cfg;
    } else {
        /* Safe fallback: every gain and current 0, so the output stays 0. */
        c->cfg = (ctrl_config_t){ 0 };
        c->cfg.out_limit_a = 1.0e-3f;
        c->cfg.kick_end_radps = 1.0f;
    }
    c->alpha_rate = ctrl_lpf_alpha(c->cfg.rate_lpf_hz, c->dt_s);
    c->alpha_pos = ctrl_lpf_alpha(c->cfg.pos_lpf_hz, c->dt_s);
    float steps = ceilf(c->cfg.kick_max_s / c->dt_s);
    c->kick_max_steps = (steps < 1.0e9f) ? (uint32_t)steps : 1000000000U;
    ctrl_reset(c);
    return ok;
}

void ctrl_reset(ctrl_t *c)
{
    c->rate_err_f = 0.0f;
    c->pos_err_f = 0.0f;
    c->prev_err = 0.0f;
    c->integ_a = 0.0f;
    c->primed = false;
    c->boost_sign = 0;
    c->kick_dir = 0;
    c->kick_armed = false;
    c->kick_active = false;
    c->kick_steps = 0U;
}

void ctrl_arm_kick(ctrl_t *c, int8_t dir)
{
    c->kick_dir = fw_sign_i8((float)dir);
    c->kick_armed = (c->kick_dir != 0) && (c->kick_max_steps > 0U);
    c->kick_active = false;
    c->kick_steps = 0U;
}

/* Dead band with hysteresis (ctrl.h step 4). */
static float friction_boost(ctrl_t *c, float arg_radps, float keepgoing_a)
{
    float db = c->cfg.fb_deadband_radps;
    int8_t s = fw_sign_i8(arg_radps);
    float mag = fabsf(arg_radps);
    if ((mag >= db) && (s != 0)) {
        c->boost_sign = s;
    } else if ((mag < (0.5f * db)) || (s != c->boost_sign)) {
        c->boost_sign = 0;
    } else {
        /* Between db/2 and db on the same side: keep the boost as it was. */
    }
    return (float)c->boost_sign * keepgoing_a;
}

/* Kick-start state machine (ctrl.h step 6); true while it overrides. */
static bool kick_update(ctrl_t *c, float rate_ref_radps, float rate_meas_radps)
{
    float dir = (float)c->kick_dir;
    if (c->kick_armed && !c->kick_active && ((rate_ref_radps * dir) > 0.0f)) {
        if ((rate_meas_radps * dir) < c->cfg.kick_end_radps) {
            c->kick_active = true;
            c->kick_steps = 0U;
        } else {
            c->kick_armed = false;
        }
    }
    if (c->kick_active) {
        if (((rate_meas_radps * dir) >= c->cfg.kick_end_radps) || (c->kick_steps >= c->kick_max_steps)) {
            c->kick_active = false;
            c->kick_armed = false;
        } else {
            c->kick_steps++;
        }
    }
    return c->kick_active;
}

void ctrl_step(ctrl_t *c, const ctrl_in_t *in, ctrl_out_t *out)
{
    const ctrl_config_t *k = &c->cfg;
    float rate_err = in->rate_ref_radps - in->rate_meas_radps;
    /* The filter states are limited to CTRL_ERR_MAX (ctrl.h): a first-order
     * low-pass stays within the range of its inputs, so the limit only states
     * that bound where an analyser sees it (make prove). */
    if (!c->primed) {
        c->rate_err_f = fw_clamp_abs(rate_err, CTRL_ERR_MAX);
        c->pos_err_f = fw_clamp_abs(in->pos_err_rad, CTRL_ERR_MAX);
    } else {
        c->rate_err_f =
            fw_clamp_abs(c->rate_err_f + (c->alpha_rate * (rate_err - c->rate_err_f)), CTRL_ERR_MAX);
        c->pos_err_f =
            fw_clamp_abs(c->pos_err_f + (c->alpha_pos * (in->pos_err_rad - c->pos_err_f)), CTRL_ERR_MAX);
    }
    /* e and the last e are limited to CTRL_E_MAX (ctrl.h) where they are
     * used, for the same reason as the filter states. */
    float e = fw_clamp_abs((k->w_rate * c->rate_err_f) + (k->w_pos_per_s * c->pos_err_f), CTRL_E_MAX);
    float de = c->primed ? ((e - fw_clamp_abs(c->prev_err, CTRL_E_MAX)) / c->dt_s) : 0.0f;
    c->prev_err = e;
    c->primed = true;

    float boost = friction_boost(c, (k->fb_w_rate * in->rate_ref_radps) + (k->fb_w_pos_per_s * c->pos_err_f),
                                 in->keepgoing_a);
    float u = (k->kp_a_per_radps * e) + c->integ_a + (k->kd_a_per_radps2 * de) + boost;
    float limited = fw_clamp_abs(u, k->out_limit_a);
    bool saturated = (u > k->out_limit_a) || (u < -k->out_limit_a);
    bool kick = kick_update(c, in->rate_ref_radps, in->rate_meas_radps);

    /* Conditional integration: stop integrating while the output is clipped
     * and the error pushes the same way; the kick freezes it too. */
    bool winding = saturated && ((u * e) > 0.0f);
    if (!kick && !winding) {
        c->integ_a = fw_clamp_abs(c->integ_a + (k->ki_a_per_rad * e * c->dt_s), k->integ_limit_a);
    }

    float cmd = limited;
    if (kick) {
        float kick_a = (in->kick_a < k->out_limit_a) ? in->kick_a : k->out_limit_a;
        cmd = (float)c->kick_dir * ((kick_a > 0.0f) ? kick_a : 0.0f);
    }
    out->current_a = cmd;
    ctrl_hbridge(cmd, k->invert_output, &out->magnitude_a, &out->dir_positive);
    out->saturated = saturated;
    out->kick_active = kick;
    out->boost_a = boost;
    out->error_radps = e;
}

void ctrl_hbridge(float current_a, bool invert, float *magnitude_a, bool *dir_positive)
{
    float i = invert ? -current_a : current_a;
    *magnitude_a = fabsf(i);
    *dir_positive = !(i < 0.0f);
}

float ctrl_integrator_a(const ctrl_t *c)
{
    return c->integ_a;
}
