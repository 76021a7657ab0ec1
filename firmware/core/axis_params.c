/*
 * axis_params.c - defaults, validation and temperature lookup of the axis
 * parameters (see axis_params.h).
 *
 * How the default gains were derived
 * ----------------------------------
 * The current loop of the drive is taken as ideal, so from motor current i to
 * joint angle g the axis is a double integrator:
 *     g'' = b * i,   b = k_t / (N * J_m),   J_m = J_rotor + J_load / (eta * N^2)
 * with k_t = 0.030 N.m/A, N = 1000, J_rotor = 1.0e-6 kg.m^2 (shared numbers)
 * and an assumed load:
 *   DRV: one sixth of a ~310 kg rover at r = 0.1425 m plus the wheel,
 *        J_load ~ 1.05 kg.m^2, eta = 0.7 -> J_m ~ 2.5e-6, b ~ 12 rad/s^2 per A;
 *   STR: steering leg and wheel about the steering axis, J_load ~ 0.2 kg.m^2,
 *        eta = 0.6 -> J_m ~ 1.33e-6, b ~ 22.5 rad/s^2 per A.
 * The controller is (kp + ki/s) * (w_rate*s + w_pos) acting on the position
 * error, i.e. the loop is
 *     L(s) = K * (s + z1) * (s + z2) / s^3,  K = b*kp*w_rate,
 *     z1 = ki/kp, z2 = w_pos/w_rate,
 * a type-3 loop (no steady error on the planner's ramps). K sets the rate-loop
 * bandwidth: 35 rad/s keeps the 1 ms step delay at 2 degrees of phase and
 * keeps sensor noise small (DRV encoder quantum 3.1e-3 rad/s per step ->
 * 9 mA; STR pot +-1 count ~ 1 mrad -> 15 mA). Both zeros at 5 rad/s give
 * closed-loop poles of s^3 + K s^2 + 10K s + 25K, all real (about -3.8, -14,
 * -17 rad/s for K = 34): no overshoot of their own, and an integrator fast
 * enough to work an axis off the detent within about a second when it sticks
 * a few mrad from its target (slower zeros left it hunting for seconds):
 *   DRV: kp = 3.0 A/(rad/s) (K ~ 36), ki = 15 A/rad, w_pos = 5 /s;
 *   STR: kp = 1.5 A/(rad/s) (K ~ 34), ki = 7.5 A/rad, w_pos = 5 /s.
 * Torque-equivalent check against the thesis (REFERENCE.md §3), joint torque
 * per A = k_t*N*eta = 21 N.m (DRV), 18 N.m (STR): DRV kp = 63 N.m/(rad/s)
 * against the thesis' 2; STR position gain kp*w_pos + ki*w_rate = 15 A/rad =
 * 270 N.m/rad against 50. Ours are higher because the reflected rotor inertia
 * N^2*J_rotor = 1 kg.m^2, absent from the thesis' MotionSolve model, doubles
 * to quadruples the inertia the loop has to move, and because the loop here
 * must also beat the detent stiction the thesis model did not have.
 *
 * Friction boost and kick: motor Coulomb friction 0.003 N.m is 0.10 A, the
 * detent break-away 0.006 N.m is 0.20 A. i_keepgoing is set at or a little
 * above the Coulomb current (more in the cold, when grease stiffens), the kick
 * at about twice the break-away current so it breaks free in a few ms.
 */
#include "axis_params.h"

#include <float.h>
#include <stdbool.h>

#include "fw_config.h"

#define AXIS_PARAMS_TWO_PI 6.28318530717958647692f

static bool in_range(float x, float lo, float hi)
{
    return (x >= lo) && (x <= hi); /* false for NaN */
}

static bool positive_upto(float x, float hi)
{
    return (x > 0.0f) && (x <= hi);
}

static void set_common(axis_params_t *p)
{
    p->kd_a_per_radps2 = 0.0f;
    p->w_rate = 1.0f;
    p->rate_lpf_hz = 0.0f;
    p->pos_lpf_hz = 0.0f;
    p->out_limit_a = AXIS_MOTOR_CURRENT_MAX_A;
    p->integ_limit_a = AXIS_MOTOR_CURRENT_MAX_A;
    p->fb_w_rate = 1.0f;
    p->kick_max_s = 0.05f;
    p->invert_output = 0u;
    p->idle_bridge_off = 1u;
    p->rest_rate_radps = 0.005f;
    p->settle_s = 0.1f;
    p->stall_current_a = 0.95f * AXIS_MOTOR_CURRENT_MAX_A;
    p->stall_rate_radps = 0.005f;
    p->stall_time_s = 0.5f;
    p->oc_limit_a = 1.8f;
    p->oc_time_s = 0.01f;
    p->sensor_time_s = 0.005f;
    p->gear_ratio = 1000.0f;
    /* Break points: Martian night, nominal, warm day. */
    p->temp_c[0] = -60.0f;
    p->temp_c[1] = 0.0f;
    p->temp_c[2] = 40.0f;
    /* The actuator's motor (rover files: 5 ohm, k_t 0.030 N.m/A). */
    p->winding_resistance_ohm = 5.0f;
    p->back_emf_vs_per_rad = 0.030f;
    p->emf_tol_radps = 0.0f; /* off unless the kind has a voltage reading */
    p->emf_time_s = 0.02f;
}

/* Largest rate whose per-step encoder change stays inside half the uint16
 * range, so the modular difference cannot alias (with 10 % margin). */
static float enc_alias_limit_radps(const axis_params_t *p)
{
    return 0.9f * 32767.0f * AXIS_PARAMS_TWO_PI / (p->enc_counts_per_rev * p->gear_ratio) *
           (float)ADE_STEP_HZ;
}

static void set_drv(axis_params_t *p)
{
    p->rate_default_radps = 1.0f;
    p->rate_max_radps = 1.0f;
    p->accel_default_radps2 = 0.5f;
    p->accel_max_radps2 = 2.0f;
    p->stop_decel_radps2 = 0.5f;
    p->pos_min_rad = -3.0f; /* unused by DRV; kept valid */
    p->pos_max_rad = 3.0f;
    p->kp_a_per_radps = 3.0f;
    p->ki_a_per_rad = 15.0f;
    p->w_pos_per_s = 5.0f;
    p->fb_w_pos_per_s = 5.0f;
    p->fb_deadband_radps = 0.01f;
    p->kick_end_radps = 0.02f;
    p->in_pos_window_rad = 0.01f;
    p->fe_limit_rad = 0.3f;
    p->fe_time_s = 1.0f;
    p->overspeed_radps = 3.0f;
    p->enc_counts_per_rev = 2048.0f;
    p->pot_zero_counts = 2048.0f; /* unused by DRV */
    p->pot_rad_per_count = 1.0f / 1024.0f;
    p->pot_min_counts = 16u;
    p->pot_max_counts = 4079u;
    p->rate_sensor_radps_per_count = 0.1f;
    float alias = enc_alias_limit_radps(p);
    p->enc_jump_radps = (alias < 10.0f) ? alias : 10.0f;
    p->keepgoing_a[0] = 0.16f;
    p->keepgoing_a[1] = 0.12f;
    p->keepgoing_a[2] = 0.10f;
    p->kick_a[0] = 0.55f;
    p->kick_a[1] = 0.45f;
    p->kick_a[2] = 0.40f;
    /* 0.1 rad/s at the wheel is 3 V of back-EMF: it covers a winding 40 %
     * (about 100 K) off its nominal resistance at the full 1.5 A, and is 30
     * times the estimate's noise (2 mA of current noise x 5 ohm, one encoder
     * count per step). A frozen encoder on a wheel commanded at 0.24 rad/s
     * trips it at once; 20 ms of persistence is < 1 mm of travel. */
    p->emf_tol_radps = 0.1f;
}

static void set_str(axis_params_t *p)
{
    p->rate_default_radps = 0.4f; /* thesis STR maximum rate */
    p->rate_max_radps = 0.6f;
    p->accel_default_radps2 = 0.3f;
    p->accel_max_radps2 = 1.0f;
    p->stop_decel_radps2 = 0.3f;
    p->pos_min_rad = -1.70f; /* 50 mrad inside the +-1.75 rad hard stop */
    p->pos_max_rad = 1.70f;
    /* A rolling wheel's scrub torque exceeds the detent brake (found in the
     * SIL point turn): steering keeps servoing its position at rest. */
    p->idle_bridge_off = 0u;
    p->kp_a_per_radps = 1.5f;
    p->ki_a_per_rad = 7.5f;
    p->w_pos_per_s = 5.0f;
    p->fb_w_pos_per_s = 5.0f;
    /* Pot noise +-1 count (~1 mrad) times fb_w_pos gives 5 mrad/s; db/2 must
     * stay above it. */
    p->fb_deadband_radps = 0.02f;
    p->kick_end_radps = 0.01f;
    p->in_pos_window_rad = 0.003f;
    p->fe_limit_rad = 0.05f;
    p->fe_time_s = 0.5f;
    p->overspeed_radps = 1.5f;
    p->enc_counts_per_rev = 2048.0f; /* unused by STR */
    p->enc_jump_radps = 10.0f;       /* unused by STR */
    p->pot_zero_counts = 2048.0f;
    p->pot_rad_per_count = 1.0f / 1024.0f;
    p->pot_min_counts = 16u;
    p->pot_max_counts = 4079u;
    p->rate_sensor_radps_per_count = 0.1f;
    p->keepgoing_a[0] = 0.16f;
    p->keepgoing_a[1] = 0.12f;
    p->keepgoing_a[2] = 0.10f;
    p->kick_a[0] = 0.55f;
    p->kick_a[1] = 0.45f;
    p->kick_a[2] = 0.40f;
}

axis_param_id_t axis_params_default(axis_kind_t kind, axis_params_t *p)
{
    set_common(p);
    switch (kind) {
    case AXIS_KIND_DRV:
        set_drv(p);
        return AXIS_PARAM_OK;
    case AXIS_KIND_STR:
        set_str(p);
        return AXIS_PARAM_OK;
    default:
        set_str(p);
        return AXIS_PARAM_KIND;
    }
}

static axis_param_id_t check_limits(axis_kind_t kind, const axis_params_t *p)
{
    if (!positive_upto(p->rate_max_radps, 10.0f)) {
        return AXIS_PARAM_RATE_MAX;
    }
    if (!positive_upto(p->rate_default_radps, p->rate_max_radps)) {
        return AXIS_PARAM_RATE_DEFAULT;
    }
    if (!positive_upto(p->accel_max_radps2, 100.0f)) {
        return AXIS_PARAM_ACCEL_MAX;
    }
    if (!positive_upto(p->accel_default_radps2, p->accel_max_radps2)) {
        return AXIS_PARAM_ACCEL_DEFAULT;
    }
    if (!positive_upto(p->stop_decel_radps2, p->accel_max_radps2)) {
        return AXIS_PARAM_STOP_DECEL;
    }
    float pos_abs_max = (kind == AXIS_KIND_STR) ? 3.2f : 1.0e6f;
    if (!in_range(p->pos_min_rad, -pos_abs_max, pos_abs_max)) {
        return AXIS_PARAM_POS_MIN;
    }
    if (!in_range(p->pos_max_rad, -pos_abs_max, pos_abs_max) ||
        !(p->pos_max_rad > p->pos_min_rad)) {
        return AXIS_PARAM_POS_MAX;
    }
    return AXIS_PARAM_OK;
}

static axis_param_id_t check_ctrl(const axis_params_t *p)
{
    float nyquist_hz = 0.45f * (float)ADE_STEP_HZ;
    if (!in_range(p->kp_a_per_radps, 0.0f, 1000.0f)) {
        return AXIS_PARAM_KP;
    }
    if (!in_range(p->ki_a_per_rad, 0.0f, 1000.0f)) {
        return AXIS_PARAM_KI;
    }
    if (!in_range(p->kd_a_per_radps2, 0.0f, 1000.0f)) {
        return AXIS_PARAM_KD;
    }
    if (!in_range(p->w_rate, 0.0f, 1000.0f)) {
        return AXIS_PARAM_W_RATE;
    }
    if (!in_range(p->w_pos_per_s, 0.0f, 1000.0f) || !((p->w_rate + p->w_pos_per_s) > 0.0f)) {
        return AXIS_PARAM_W_POS;
    }
    if (!in_range(p->rate_lpf_hz, 0.0f, nyquist_hz)) {
        return AXIS_PARAM_RATE_LPF;
    }
    if (!in_range(p->pos_lpf_hz, 0.0f, nyquist_hz)) {
        return AXIS_PARAM_POS_LPF;
    }
    if (!positive_upto(p->out_limit_a, AXIS_MOTOR_CURRENT_MAX_A)) {
        return AXIS_PARAM_OUT_LIMIT;
    }
    if (!in_range(p->integ_limit_a, 0.0f, p->out_limit_a)) {
        return AXIS_PARAM_INTEG_LIMIT;
    }
    if (!in_range(p->fb_w_rate, 0.0f, 1000.0f)) {
        return AXIS_PARAM_FB_W_RATE;
    }
    if (!in_range(p->fb_w_pos_per_s, 0.0f, 1000.0f)) {
        return AXIS_PARAM_FB_W_POS;
    }
    if (!in_range(p->fb_deadband_radps, 0.0f, 10.0f)) {
        return AXIS_PARAM_FB_DEADBAND;
    }
    if (!in_range(p->kick_max_s, 0.0f, 1.0f)) {
        return AXIS_PARAM_KICK_MAX;
    }
    if (!positive_upto(p->kick_end_radps, 10.0f)) {
        return AXIS_PARAM_KICK_END;
    }
    if (p->invert_output > 1u) {
        return AXIS_PARAM_INVERT_OUTPUT;
    }
    if (p->idle_bridge_off > 1u) {
        return AXIS_PARAM_IDLE_BRIDGE_OFF;
    }
    return AXIS_PARAM_OK;
}

static axis_param_id_t check_monitors(const axis_params_t *p)
{
    if (!positive_upto(p->in_pos_window_rad, 0.5f)) {
        return AXIS_PARAM_IN_POS_WINDOW;
    }
    if (!positive_upto(p->rest_rate_radps, 1.0f)) {
        return AXIS_PARAM_REST_RATE;
    }
    if (!in_range(p->settle_s, 0.0f, 10.0f)) {
        return AXIS_PARAM_SETTLE;
    }
    if (!positive_upto(p->fe_limit_rad, 100.0f)) {
        return AXIS_PARAM_FE_LIMIT;
    }
    if (!in_range(p->fe_time_s, 0.0f, 60.0f)) {
        return AXIS_PARAM_FE_TIME;
    }
    if (!positive_upto(p->stall_current_a, p->out_limit_a)) {
        return AXIS_PARAM_STALL_CURRENT;
    }
    if (!positive_upto(p->stall_rate_radps, 10.0f)) {
        return AXIS_PARAM_STALL_RATE;
    }
    if (!in_range(p->stall_time_s, 0.0f, 60.0f)) {
        return AXIS_PARAM_STALL_TIME;
    }
    if (!positive_upto(p->oc_limit_a, 10.0f)) {
        return AXIS_PARAM_OC_LIMIT;
    }
    if (!in_range(p->oc_time_s, 0.0f, 10.0f)) {
        return AXIS_PARAM_OC_TIME;
    }
    if (!in_range(p->sensor_time_s, 0.0f, 1.0f)) {
        return AXIS_PARAM_SENSOR_TIME;
    }
    if (!(p->overspeed_radps > p->rate_max_radps) || !(p->overspeed_radps <= 100.0f)) {
        return AXIS_PARAM_OVERSPEED;
    }
    return AXIS_PARAM_OK;
}

static axis_param_id_t check_sensors(axis_kind_t kind, const axis_params_t *p)
{
    if (!in_range(p->enc_counts_per_rev, 1.0f, 1.0e6f)) {
        return AXIS_PARAM_ENC_COUNTS_PER_REV;
    }
    if (!in_range(p->gear_ratio, 1.0f, 1.0e5f)) {
        return AXIS_PARAM_GEAR_RATIO;
    }
    if ((kind == AXIS_KIND_DRV) &&
        (!(p->enc_jump_radps > p->overspeed_radps) ||
         !(p->enc_jump_radps <= enc_alias_limit_radps(p)))) {
        return AXIS_PARAM_ENC_JUMP;
    }
    if (!in_range(p->pot_zero_counts, 0.0f, 4095.0f)) {
        return AXIS_PARAM_POT_ZERO;
    }
    float k = p->pot_rad_per_count;
    if (!(in_range(k, 1.0e-5f, 1.0f) || in_range(k, -1.0f, -1.0e-5f))) {
        return AXIS_PARAM_POT_RAD_PER_COUNT;
    }
    if (p->pot_min_counts > 4095u) {
        return AXIS_PARAM_POT_MIN;
    }
    if ((p->pot_max_counts > 4095u) || (p->pot_max_counts <= p->pot_min_counts)) {
        return AXIS_PARAM_POT_MAX;
    }
    if (!positive_upto(p->rate_sensor_radps_per_count, 100.0f)) {
        return AXIS_PARAM_RATE_SENSOR_SCALE;
    }
    return AXIS_PARAM_OK;
}

/* The back-EMF plausibility monitor: STR has no voltage reading, so there it
 * must stay off. */
static axis_param_id_t check_emf(axis_kind_t kind, const axis_params_t *p)
{
    if (!positive_upto(p->winding_resistance_ohm, 100.0f)) {
        return AXIS_PARAM_WINDING_R;
    }
    if (!positive_upto(p->back_emf_vs_per_rad, 1.0f)) {
        return AXIS_PARAM_BACK_EMF;
    }
    if (!in_range(p->emf_tol_radps, 0.0f, 10.0f) ||
        ((kind == AXIS_KIND_STR) && (p->emf_tol_radps > 0.0f))) {
        return AXIS_PARAM_EMF_TOL;
    }
    if (!in_range(p->emf_time_s, 0.0f, 1.0f)) {
        return AXIS_PARAM_EMF_TIME;
    }
    return AXIS_PARAM_OK;
}

static axis_param_id_t check_temp_table(const axis_params_t *p)
{
    for (uint32_t i = 0u; i < (uint32_t)AXIS_TEMP_POINTS; i++) {
        if (!in_range(p->temp_c[i], -200.0f, 200.0f) ||
            ((i > 0u) && !(p->temp_c[i] > p->temp_c[i - 1u]))) {
            return AXIS_PARAM_TEMP_C;
        }
    }
    for (uint32_t i = 0u; i < (uint32_t)AXIS_TEMP_POINTS; i++) {
        if (!in_range(p->keepgoing_a[i], 0.0f, p->out_limit_a)) {
            return AXIS_PARAM_KEEPGOING;
        }
    }
    for (uint32_t i = 0u; i < (uint32_t)AXIS_TEMP_POINTS; i++) {
        if (!in_range(p->kick_a[i], 0.0f, p->out_limit_a)) {
            return AXIS_PARAM_KICK_CURRENT;
        }
    }
    return AXIS_PARAM_OK;
}

axis_param_id_t axis_params_validate(axis_kind_t kind, const axis_params_t *p)
{
    if ((kind != AXIS_KIND_DRV) && (kind != AXIS_KIND_STR)) {
        return AXIS_PARAM_KIND;
    }
    axis_param_id_t id = check_limits(kind, p);
    if (id == AXIS_PARAM_OK) {
        id = check_ctrl(p);
    }
    if (id == AXIS_PARAM_OK) {
        id = check_monitors(p);
    }
    if (id == AXIS_PARAM_OK) {
        id = check_sensors(kind, p);
    }
    if (id == AXIS_PARAM_OK) {
        id = check_temp_table(p);
    }
    if (id == AXIS_PARAM_OK) {
        id = check_emf(kind, p);
    }
    return id;
}

/* Where t falls in the break points x: the segment i (1..AXIS_TEMP_POINTS-1)
 * and the fraction f in it, with i = 0 below the table and i = AXIS_TEMP_POINTS
 * above it (both clamped to the end value). */
typedef struct {
    uint32_t i;
    float f;
} temp_seg_t;

static temp_seg_t temp_segment(const float *x, float t)
{
    temp_seg_t seg = { (uint32_t)AXIS_TEMP_POINTS, 0.0f };
    if (!(t > x[0])) {
        seg.i = 0u;
    } else {
        for (uint32_t i = 1u; i < (uint32_t)AXIS_TEMP_POINTS; i++) {
            if (t <= x[i]) {
                seg.i = i;
                seg.f = (t - x[i - 1u]) / (x[i] - x[i - 1u]);
                break;
            }
        }
    }
    return seg;
}

static float temp_value(const float *y, temp_seg_t seg)
{
    float v;
    if (seg.i == 0u) {
        v = y[0];
    } else if (seg.i >= (uint32_t)AXIS_TEMP_POINTS) {
        v = y[AXIS_TEMP_POINTS - 1];
    } else {
        v = y[seg.i - 1u] + (seg.f * (y[seg.i] - y[seg.i - 1u]));
    }
    return v;
}

void axis_params_temp_lookup(const axis_params_t *p, float temp_c, float *keepgoing_a,
                             float *kick_a)
{
    float t = in_range(temp_c, -FLT_MAX, FLT_MAX) ? temp_c : p->temp_c[1];
    /* Both currents share the break points: one search serves both. */
    const temp_seg_t seg = temp_segment(p->temp_c, t);
    *keepgoing_a = temp_value(p->keepgoing_a, seg);
    *kick_a = temp_value(p->kick_a, seg);
}
