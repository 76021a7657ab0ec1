/*
 * planner.h - online trapezoidal path planner (source fig. 6.3, docs/design.md §3.2).
 *
 * One planner per axis, stepped once per control tick at a fixed period dt.
 * It produces the reference the controller tracks:
 *
 *   Position mode (STR): state is a reference position and rate. Each step the
 *   rate is raised by at most a_max*dt towards the maximum rate, held there,
 *   and lowered by a_max*dt as soon as the remaining distance would otherwise
 *   be shorter than the braking distance, so that position and rate reach the
 *   target together, without overshoot, and neither limit is ever exceeded.
 *
 *   Rate mode (DRV): state is a reference rate, ramped by at most a_max*dt per
 *   step towards the target rate.
 *
 * Discrete-time contract (what the tests check):
 *   - |rate| <= rate_max and |rate(k+1) - rate(k)| <= a_max*dt at every step
 *     (if the rate limit is lowered in motion the rate comes down to the new
 *     limit at a_max, it never jumps);
 *   - position advances by rate(k+1)*dt per step; the braking test uses the
 *     exact discrete braking distance D(v) = dt * sum_{j>=0} max(v - j*a*dt, 0)
 *     (not v^2/2a, which is short by up to a*dt^2/8 and would overshoot), and
 *     the step whose travel reaches the target lands exactly on it with a rate
 *     of at most a_max*dt, so the next step ends with rate 0 and done;
 *   - a zero-length move is done at once; a move shorter than one step's worth
 *     of travel lands on the target in one step; nothing divides by a distance.
 *   - re-targeting in motion (planner_set_position_target on a moving planner)
 *     continues from the current state: a target behind, or one too close to
 *     stop for, is reached by braking at a_max, reversing and approaching
 *     again; the only overshoot is the unavoidable braking distance.
 *
 * Internally position mode stores the remaining distance (target - position)
 * rather than the position, so the last millimetres of a move keep full float
 * resolution whatever the absolute angle.
 *
 * Errors: the set/reset functions reject non-finite or non-positive limits and
 * non-finite targets by returning false and leaving the planner unchanged. No
 * function asserts on its inputs.
 *
 * Domain (issue 19: no overflow, no division by 0 for any input): positions
 * and targets within +-PLANNER_POS_MAX_RAD, rate limits in (0,
 * PLANNER_RATE_MAX_RADPS], accelerations in [PLANNER_ACCEL_MIN_RADPS2,
 * PLANNER_ACCEL_MAX_RADPS2], the step in [PLANNER_DT_MIN_S, PLANNER_DT_MAX_S];
 * anything else is refused like a non-finite value. The smallest acceleration
 * is far below the resolution of a command's limit on the bus (1e-4 rad/s^2),
 * so every command the bus can carry is taken. Inside the domain the remaining
 * distance stays within +-PLANNER_DIST_MAX_RAD (the braking distance from the
 * largest rate at the smallest acceleration) and the rate within the largest
 * rate limit; the planner keeps both there in code, where an analyser sees it.
 */
#define PLANNER_POS_MAX_RAD  1.0e7f
#define PLANNER_DIST_MAX_RAD 1.0e14f
/* A stop's target: a position of the domain plus a braking distance. */
#define PLANNER_TARGET_MAX_RAD   2.0e14f
#define PLANNER_RATE_MAX_RADPS   1.0e4f
#define PLANNER_ACCEL_MIN_RADPS2 1.0e-6f
#define PLANNER_ACCEL_MAX_RADPS2 1.0e6f
#define PLANNER_DT_MIN_S         1.0e-6f
#define PLANNER_DT_MAX_S         1.0f
#ifndef ADE_PLANNER_H
#define ADE_PLANNER_H

#include <stdbool.h>

#include "fw_math.h"

typedef enum {
    PLANNER_MODE_POSITION = 0, /* track a position target (STR) */
    PLANNER_MODE_RATE = 1      /* track a rate target (DRV) */
} planner_mode_t;

typedef struct {
    planner_mode_t mode;
    float dt_s;             /* fixed step period, > 0 */
    float target;           /* rad (position mode) or rad/s (rate mode) */
    float remaining_rad;    /* position mode: target - reference position */
    float rate_radps;       /* reference rate */
    float rate_max_radps;   /* > 0 */
    float accel_max_radps2; /* > 0 */
    bool done;              /* target reached and (position mode) rate is 0 */
} planner_t;

/* Closed-form rest-to-rest trapezoid of source 6.6.1 (docs/reference.md §4). */
typedef struct {
    float duration_s;      /* T */
    float accel_radps2;    /* acceleration the profile uses: h*C_a/T^2 */
    float peak_rate_radps; /* cruise rate the profile reaches: h*C_v/T */
    float accel_time_s;    /* lambda*T, length of each ramp */
} planner_rtr_t;

/*
 * Initialises a planner at rest, done, in position mode at 0 rad with the given
 * limits. dt_s, rate_max and accel_max must be finite and > 0; on false the
 * planner is left with rate_max = accel_max = 1 and dt_s = 1e-3 so that it is
 * still safe to step.
 */
bool planner_init(planner_t *pl, float dt_s, float rate_max_radps, float accel_max_radps2);

/*
 * Hard reset: puts the reference at (pos_rad, rate_radps) in the current
 * mode, |rate| clamped to the rate limit, with the target set to the reference
 * itself (position mode) or to rate_radps (rate mode), so a following step
 * holds position (or rate) until a new target is set. Returns false (nothing
 * changed) if an argument is not finite.
 */
bool planner_reset(planner_t *pl, float pos_rad, float rate_radps);

/*
 * Switches to position mode (if not already) and re-targets from the current
 * state. rate_max / accel_max become the new limits. On a mode switch the
 * reference position is taken from `from_pos_rad`; in position mode already
 * that argument is ignored (the planner's own state is continued).
 */
bool planner_set_position_target(planner_t *pl, float target_rad, float from_pos_rad, float rate_max_radps,
                                 float accel_max_radps2);

/*
 * Switches to rate mode (if not already) and re-targets the rate from the
 * current reference rate. |target| is clamped to rate_max.
 */
bool planner_set_rate_target(planner_t *pl, float target_radps, float rate_max_radps, float accel_max_radps2);

/*
 * Controlled stop with deceleration decel_radps2 (> 0, becomes the
 * acceleration limit). Rate mode: target rate 0. Position mode: the target
 * becomes the point where braking at decel from the current rate ends, so the
 * axis stops as soon as it can and holds there. Returns false on a bad decel.
 */
bool planner_stop(planner_t *pl, float decel_radps2);

/* Advances the reference by one step dt. */
void planner_step(planner_t *pl);

/* The stored target and remaining distance as they are read: the planner
 * keeps them within PLANNER_TARGET_MAX_RAD and PLANNER_DIST_MAX_RAD (Domain
 * above), so these limits change nothing; they state the bounds where each
 * value is read, so that a static analyser sees them (make prove). */
static inline float planner_stored_target(const planner_t *pl)
{
    return fw_clamp_abs(pl->target, PLANNER_TARGET_MAX_RAD);
}

static inline float planner_stored_remaining(const planner_t *pl)
{
    return fw_clamp_abs(pl->remaining_rad, PLANNER_DIST_MAX_RAD);
}

/* The four accessors below are static inline: the axis reads them several
 * times per tick, and a call into planner.c cost more than each body. */

/* Reference position. Position mode: target - remaining. Rate mode: 0 (the
 * DRV reference position is tracked as an error by the axis, see axis.h). */
static inline float planner_pos_rad(const planner_t *pl)
{
    return (pl->mode == PLANNER_MODE_POSITION) ? (planner_stored_target(pl) - planner_stored_remaining(pl))
                                               : 0.0f;
}

/* Reference rate after the last step. */
static inline float planner_rate_radps(const planner_t *pl)
{
    return pl->rate_radps;
}

/* Position the reference travels this step: rate * dt. */
static inline float planner_step_travel_rad(const planner_t *pl)
{
    return pl->rate_radps * pl->dt_s;
}

/* True once the target is reached (position mode: on target at rate 0; rate
 * mode: rate equals the target rate). */
static inline bool planner_done(const planner_t *pl)
{
    return pl->done;
}

/*
 * Minimum distance (>= 0) the discrete planner needs to stop from |rate_radps|
 * with acceleration limit accel_radps2 and step dt_s, counting the current
 * step's travel: D(v) = dt * sum_{j>=0} max(v - j*a*dt, 0). Returns 0 for
 * non-positive or non-finite arguments.
 */
float planner_braking_distance_rad(float rate_radps, float accel_radps2, float dt_s);

/* The domain of planner_rest_to_rest (issue 19: no overflow for any input):
 * |h| up to 1e4 rad, rate and acceleration limits in [1e-6, 1e4], lambda from
 * 1e-3; a displacement below 1e-6 rad is no move. Far outside any joint's. */
#define PLANNER_RTR_DIST_MAX_RAD 1.0e4f
#define PLANNER_RTR_DIST_MIN_RAD 1.0e-6f
#define PLANNER_RTR_LIMIT_MIN    1.0e-6f
#define PLANNER_RTR_LIMIT_MAX    1.0e4f
#define PLANNER_RTR_LAMBDA_MIN   1.0e-3f

/* The arguments of planner_rest_to_rest, taken through a pointer so that each
 * float is judged on its bit pattern (fw_float_from_bits) before it is read:
 * any bit pattern is a valid input (issue 19). */
typedef struct {
    float h_rad;            /* displacement */
    float rate_max_radps;   /* rate limit */
    float accel_max_radps2; /* acceleration limit, <= 0: none */
    float lambda;           /* T_ramp/T */
} planner_rtr_args_t;

/*
 * Closed-form rest-to-rest trapezoid of source 6.6.1 for displacement |h_rad|:
 * C_v = 1/(1-lambda), C_a = 1/(lambda(1-lambda)),
 * T = max(|h|*C_v/rate_max, sqrt(|h|*C_a/accel_max)); accel_max <= 0 means
 * "no acceleration constraint" (the thesis' STR case: T from the rate only).
 * lambda = T_ramp/T must be in (0, 0.5]. h = 0 gives T = 0 and zero rates (no
 * division), and so does |h| below PLANNER_RTR_DIST_MIN_RAD. Returns false and
 * zeroes *out on an argument outside the domain above (a bad lambda, a
 * rate_max <= 0, a non-finite argument among them). The arguments are the
 * members of *args; a NULL args or out returns false (*out, if any, zeroed).
 */
bool planner_rest_to_rest(const planner_rtr_args_t *args, planner_rtr_t *out);

#endif /* ADE_PLANNER_H */
