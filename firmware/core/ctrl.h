/*
 * ctrl.h - per-axis current controller (source fig. 6.4, docs/design.md §3.3).
 *
 * Every step, from the planner reference and the measurement:
 *   1. rate error  e_r = rate_ref - rate_meas and position error e_p (given),
 *      each through an optional first-order low-pass (cut-off in Hz, 0 = off;
 *      off by default), seeded with the first input after a reset so a reset
 *      does not start with a transient;
 *   2. weighted sum  e = w_rate * e_r + w_pos * e_p  (rad/s; w_pos in 1/s);
 *   3. PID on e: kp*e + integral(ki*e) + kd*de/dt, the derivative seeded after
 *      a reset (no derivative kick). Anti-windup: the integrator is clamped to
 *      +-integ_limit_a and is not integrated on a step where the output is
 *      saturated and e would drive it further into saturation;
 *   4. friction boost  sign(fb_w_rate*rate_ref + fb_w_pos*e_p) * i_keepgoing
 *      (eq. 6.1), with a dead band on its argument: the boost switches on when
 *      |arg| >= fb_deadband and off when |arg| < fb_deadband/2, so noise at
 *      rest cannot make it chatter;
 *   5. limit to +-out_limit_a;
 *   6. kick-start override: once armed (on a hard reset, ctrl_arm_kick), the
 *      kick fires on the first step where the reference rate points in the
 *      kick direction while the measured rate in that direction is below
 *      kick_end_radps, and then commands dir*min(kick_a, out_limit_a) until
 *      the axis moves (measured rate in the kick direction >= kick_end_radps)
 *      or kick_max_s has elapsed, whichever is first. If the axis is already
 *      moving that way when the reference turns, the kick is dropped. The
 *      integrator is frozen while the kick overrides;
 *   7. H-bridge logic: optional polarity inversion, then magnitude >= 0 and
 *      the direction bit (true = positive torque).
 *
 * Units: currents in A, e in rad/s, so kp is A per rad/s, ki A per rad,
 * kd A per rad/s^2. Temperature-dependent currents (i_keepgoing, kick) are
 * inputs per step; the axis looks them up.
 *
 * Errors: ctrl_init rejects a non-finite or negative gain, non-positive limits
 * or a cut-off at or above Nyquist: it returns false and leaves the controller
 * with all gains 0 (output 0), which is safe.
 */
#ifndef ADE_CTRL_H
#define ADE_CTRL_H

#include <stdbool.h>
#include <stdint.h>

/* Bound of the filtered rate and position errors (rad/s, rad): far above any
 * joint's (the encoder's largest rate is 2e8 rad/s at one count per turn and
 * no gear), it keeps every product of the PID finite for any input. */
#define CTRL_ERR_MAX 1.0e9f
/* Bound of the weighted error e (rad/s): both errors at CTRL_ERR_MAX times
 * the largest weights the axis parameters allow (1000) stay below it. */
#define CTRL_E_MAX 1.0e13f

typedef struct {
    float kp_a_per_radps;    /* proportional gain on e */
    float ki_a_per_rad;      /* integral gain on e */
    float kd_a_per_radps2;   /* derivative gain on e */
    float w_rate;            /* lambda_rate, weight of the rate error (-) */
    float w_pos_per_s;       /* lambda_pos, weight of the position error (1/s) */
    float rate_lpf_hz;       /* rate-error low-pass cut-off, 0 = off */
    float pos_lpf_hz;        /* position-error low-pass cut-off, 0 = off */
    float integ_limit_a;     /* |integrator| bound, >= 0 */
    float out_limit_a;       /* |output| bound, > 0 */
    float fb_w_rate;         /* friction-boost weight on the reference rate (-) */
    float fb_w_pos_per_s;    /* friction-boost weight on the position error (1/s) */
    float fb_deadband_radps; /* friction-boost dead band on its argument, >= 0 */
    float kick_max_s;        /* longest kick, >= 0 (0 = kick disabled) */
    float kick_end_radps;    /* measured rate that ends the kick, > 0 */
    bool invert_output;      /* H-bridge polarity swap (motor wired reversed) */
} ctrl_config_t;

typedef struct {
    float pos_err_rad;     /* gamma_d - gamma */
    float rate_ref_radps;  /* gamma_dot_d (planner) */
    float rate_meas_radps; /* gamma_dot (measured) */
    float keepgoing_a;     /* friction-boost current at the present temperature, >= 0 */
    float kick_a;          /* kick current at the present temperature, >= 0 */
} ctrl_in_t;

typedef struct {
    float current_a;   /* signed motor current command, + = positive torque */
    float magnitude_a; /* |bridge current| >= 0 */
    bool dir_positive; /* H-bridge direction bit after polarity inversion */
    bool saturated;    /* PID + boost was clipped by out_limit_a this step */
    bool kick_active;  /* the kick-start overrode the output this step */
    float boost_a;     /* friction boost added this step (signed) */
    float error_radps; /* weighted, filtered error e fed to the PID */
} ctrl_out_t;

typedef struct {
    ctrl_config_t cfg;
    float dt_s;
    float alpha_rate; /* low-pass coefficients, 1 = pass-through */
    float alpha_pos;
    float rate_err_f;
    float pos_err_f;
    float prev_err;
    float integ_a;
    bool primed; /* filters and derivative seeded since the last reset */
    int8_t boost_sign;
    int8_t kick_dir;
    bool kick_armed;
    bool kick_active;
    uint32_t kick_steps;
    uint32_t kick_max_steps;
} ctrl_t;

/* First-order low-pass coefficient for cut-off f_hz at step dt_s:
 * 1 - exp(-2*pi*f*dt); 1 (pass-through) for f_hz <= 0. */
float ctrl_lpf_alpha(float f_hz, float dt_s);

/* Configures and resets the controller (see the error contract above). */
bool ctrl_init(ctrl_t *c, const ctrl_config_t *cfg, float dt_s);

/* Hard reset: integrator, filters, derivative, boost state and kick cleared. */
void ctrl_reset(ctrl_t *c);

/* Arms the kick-start in direction dir (+1 / -1; 0 disarms). */
void ctrl_arm_kick(ctrl_t *c, int8_t dir);

/* One control step; fills *out. */
void ctrl_step(ctrl_t *c, const ctrl_in_t *in, ctrl_out_t *out);

/* H-bridge logic: polarity inversion, |current| and the direction bit
 * (true = positive torque; a zero current reports true). */
void ctrl_hbridge(float current_a, bool invert, float *magnitude_a, bool *dir_positive);

/* Present integrator value in A (for telemetry and tests). */
float ctrl_integrator_a(const ctrl_t *c);

#endif /* ADE_CTRL_H */
