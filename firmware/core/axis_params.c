/**
 * @file axis_params.c
 * @brief Defaults, validation and temperature lookup of the axis parameters
 *        (the rows of axis_param_table.h; see axis_params.h).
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
 * Torque-equivalent check against the source (docs/reference.md §3), joint torque
 * per A = k_t*N*eta = 21 N.m (DRV), 18 N.m (STR): DRV kp = 63 N.m/(rad/s)
 * against the source's 2; STR position gain kp*w_pos + ki*w_rate = 15 A/rad =
 * 270 N.m/rad against 50. Ours are higher because the reflected rotor inertia
 * N^2*J_rotor = 1 kg.m^2, absent from the source's MotionSolve model, doubles
 * to quadruples the inertia the loop has to move, and because the loop here
 * must also beat the detent stiction the source's model did not have.
 *
 * Friction boost and kick: motor Coulomb friction 0.003 N.m is 0.10 A, the
 * detent break-away 0.006 N.m is 0.20 A. i_keepgoing is set at or a little
 * above the Coulomb current (more in the cold, when grease stiffens), the kick
 * at about twice the break-away current so it breaks free in a few ms.
 *
 * Other defaults
 * --------------
 * STR idle_bridge_off = 0: a rolling wheel's scrub torque exceeds the detent
 * brake (found in the SIL point turn), so steering keeps servoing its position
 * at rest. STR fb_deadband: pot noise of +-1 count (~1 mrad) times fb_w_pos
 * gives 5 mrad/s, and half the dead band must stay above it.
 * DRV emf_tol = 0.1 rad/s at the wheel is 3 V of back-EMF: it covers a winding
 * 40 % (about 100 K) off its nominal resistance at the full 1.5 A, and is 30
 * times the estimate's noise (2 mA of current noise x 5 ohm, one encoder count
 * per step). A frozen encoder on a wheel commanded at 0.24 rad/s trips it at
 * once; 20 ms of persistence is < 1 mm of travel. STR has no voltage reading,
 * so there the check stays off.
 */
#include "axis_params.h"

#include <float.h>
#include <stdbool.h>

#include "fw_config.h"

#define AXIS_PARAMS_TWO_PI 6.28318530717958647692f

/* Highest low-pass cut-off: below the Nyquist frequency of the step. */
#define AXIS_LPF_MAX_HZ (0.45f * (float)ADE_STEP_HZ)

static bool in_range(float x, float lo, float hi)
{
    return (x >= lo) && (x <= hi); /* false for NaN */
}

/* The ranges of the table as clamps (axis_params_bound): each float field is
 * brought into [min, max] of its row, in table order, so that a bound that is
 * another field uses that field already bounded. A field a check accepted is
 * inside its range, so a valid set is not changed, bit for bit. */
static float bound(float x, float lo, float hi)
{
    float r;
    if (x < lo) {
        r = lo;
    } else if (x > hi) {
        r = hi;
    } else {
        /* in range: unchanged (assigned here, where x is known in range) */
        r = x;
    }
    return r;
}

/* |position target| limit: STR inside its hard stops, DRV (unused) wide. */
static float pos_limit_rad(axis_kind_t kind)
{
    return (kind == AXIS_KIND_STR) ? 3.2f : 1.0e6f;
}

/* The back-EMF check needs a voltage reading, which only DRV has. */
static float emf_tol_limit_radps(axis_kind_t kind)
{
    return (kind == AXIS_KIND_STR) ? 0.0f : 10.0f;
}

/* Largest rate whose per-step encoder change stays inside half the uint16
 * range, so the modular difference cannot alias (with 10 % margin). */
static float enc_alias_limit_radps(const axis_params_t *p)
{
    /* Only used once the encoder and gear rows have passed (table order), so
     * both are in their ranges; bounded here as well so that an analyser,
     * which merges the refused sets in, sees the product finite. */
    const float counts = bound(p->enc_counts_per_rev, 1.0f, AXIS_ENC_COUNTS_MAX);
    const float gear = bound(p->gear_ratio, 1.0f, AXIS_GEAR_RATIO_MAX);
    return 0.9f * 32767.0f * AXIS_PARAMS_TWO_PI / (counts * gear) * (float)ADE_STEP_HZ;
}

/* DRV encoder glitch rate: 10 rad/s, or less where the counter would alias. */
static float enc_jump_drv_default(const axis_params_t *p)
{
    const float alias = enc_alias_limit_radps(p);
    return (alias < 10.0f) ? alias : 10.0f;
}

/* Defaults: each row's drv or str column, in table order (so a default may
 * use the rows above it). */
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define SET_DRV(e, id, field, unit, check, min, max, drv, ...) p->field = (drv);
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define SET_DRV_TEMP(e, id, field, unit, check, min, max, d0, d1, d2, ...) \
    p->field[0] = (d0);                                                    \
    p->field[1] = (d1);                                                    \
    p->field[2] = (d2);
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define SET_STR(e, id, field, unit, check, min, max, drv, str, ...) p->field = (str);
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define SET_STR_TEMP(e, id, field, unit, check, min, max, d0, d1, d2, s0, s1, s2) \
    p->field[0] = (s0);                                                           \
    p->field[1] = (s1);                                                           \
    p->field[2] = (s2);

_Static_assert(AXIS_TEMP_POINTS == 3, "a temperature row has three defaults per kind");

static void set_drv(axis_params_t *p)
{
    AXIS_PARAM_TABLE(SET_DRV, SET_DRV, SET_DRV_TEMP)
}

static void set_str(axis_params_t *p){ AXIS_PARAM_TABLE(SET_STR, SET_STR, SET_STR_TEMP) }

axis_param_id_t axis_params_default(axis_kind_t kind, axis_params_t *p)
{
    axis_param_id_t id = AXIS_PARAM_OK;
    switch (kind) {
    case AXIS_KIND_DRV:
        set_drv(p);
        break;
    case AXIS_KIND_STR:
        set_str(p);
        break;
    default:
        set_str(p);
        id = AXIS_PARAM_KIND;
        break;
    }
    return id;
}

/* Each value of a temperature row in [lo, hi]; CHK_RISING also strictly increasing. */
static bool table_in(const float y[AXIS_TEMP_POINTS], float lo, float hi)
{
    bool ok = true;
    for (uint32_t i = 0U; i < (uint32_t)AXIS_TEMP_POINTS; i++) {
        ok = ok && in_range(y[i], lo, hi);
    }
    return ok;
}

/* Smallest step between two temperature break points: the interpolation
 * divides by it (issue 19: a step of 1e-30 degC was accepted, and only the
 * order of the points kept the fraction finite). */
#define AXIS_TEMP_STEP_MIN_C 0.1f

static bool table_rising(const float y[AXIS_TEMP_POINTS], float lo, float hi)
{
    bool ok = in_range(y[0], lo, hi);
    for (uint32_t i = 1U; i < (uint32_t)AXIS_TEMP_POINTS; i++) {
        ok = ok && in_range(y[i], lo, hi) && ((y[i] - y[i - 1U]) >= AXIS_TEMP_STEP_MIN_C);
    }
    return ok;
}

/* The check column of the table (see axis_param_table.h): true when x is in
 * range. They use the kind and the set being checked (kind, p). */
#define CHK_IN(x, lo, hi)          (((x) >= (lo)) && ((x) <= (hi)))
#define CHK_ABOVE(x, lo, hi)       (((x) > (lo)) && ((x) <= (hi)))
#define CHK_UPTO(x, lo, hi)        ((x) <= (hi))
#define CHK_EITHER_SIGN(x, lo, hi) (CHK_IN((x), (lo), (hi)) || CHK_IN((x), -(hi), -(lo)))
#define CHK_DRV_ABOVE(x, lo, hi)   ((kind != AXIS_KIND_DRV) || CHK_ABOVE((x), (lo), (hi)))
#define CHK_WEIGHTED(x, lo, hi)    (CHK_IN((x), (lo), (hi)) && ((p->w_rate + (x)) > 0.0f))
#define CHK_RISING(y, lo, hi)      table_rising((y), (lo), (hi))
#define CHK_EACH_IN(y, lo, hi)     table_in((y), (lo), (hi))

/* One row's check; a row is only looked at while every row above it passed. */
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define CHECK_ROW(e, id, field, unit, check, min, max, ...)     \
    if ((bad == AXIS_PARAM_OK) && !check(p->field, min, max)) { \
        bad = (e);                                              \
    }

axis_param_id_t axis_params_validate(axis_kind_t kind, const axis_params_t *p)
{
    axis_param_id_t bad = AXIS_PARAM_OK;
    if ((kind != AXIS_KIND_DRV) && (kind != AXIS_KIND_STR)) {
        bad = AXIS_PARAM_KIND;
    }
    AXIS_PARAM_TABLE(CHECK_ROW, CHECK_ROW, CHECK_ROW)
    return bad;
}

static void bound_table(float y[AXIS_TEMP_POINTS], float lo, float hi)
{
    for (uint32_t i = 0U; i < (uint32_t)AXIS_TEMP_POINTS; i++) {
        y[i] = bound(y[i], lo, hi);
    }
}

/* One per check of the table: the interval the check keeps a value in. */
#define BND_CHK_IN(x, lo, hi)          (x) = bound((x), (lo), (hi))
#define BND_CHK_ABOVE(x, lo, hi)       (x) = bound((x), (lo), (hi))
#define BND_CHK_WEIGHTED(x, lo, hi)    (x) = bound((x), (lo), (hi))
#define BND_CHK_EITHER_SIGN(x, lo, hi) (x) = bound((x), -(hi), (hi))
/* STR does not check (nor use) it: left as it is. */
#define BND_CHK_DRV_ABOVE(x, lo, hi)  \
    if (kind == AXIS_KIND_DRV) {      \
        (x) = bound((x), (lo), (hi)); \
    }
#define BND_CHK_RISING(y, lo, hi)  bound_table((y), (lo), (hi))
#define BND_CHK_EACH_IN(y, lo, hi) bound_table((y), (lo), (hi))

/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
/* cppcheck-suppress misra-c2012-20.10 ; D-005 */
#define BOUND_ROW(e, id, field, unit, check, min, max, ...) BND_##check(p->field, min, max);
/* The integer fields are bounded by their types and by the whole-number
 * check of a write (params.c); they are no divisor of anything. */
#define BOUND_NONE(...)

void axis_params_bound(axis_kind_t kind, axis_params_t *p)
{
    AXIS_PARAM_TABLE(BOUND_ROW, BOUND_NONE, BOUND_ROW)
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
        seg.i = 0U;
    } else {
        for (uint32_t i = 1U; i < (uint32_t)AXIS_TEMP_POINTS; i++) {
            if (t <= x[i]) {
                /* A valid table's step is at least AXIS_TEMP_STEP_MIN_C
                 * (table_rising); the test states it for make prove. */
                const float step = x[i] - x[i - 1U];
                seg.i = i;
                seg.f = (step >= AXIS_TEMP_STEP_MIN_C) ? ((t - x[i - 1U]) / step) : 0.0f;
                break;
            }
        }
    }
    return seg;
}

static float temp_value(const float *y, temp_seg_t seg)
{
    float v;
    if (seg.i == 0U) {
        v = y[0];
    } else if (seg.i >= (uint32_t)AXIS_TEMP_POINTS) {
        v = y[AXIS_TEMP_POINTS - 1];
    } else {
        v = y[seg.i - 1U] + (seg.f * (y[seg.i] - y[seg.i - 1U]));
    }
    return v;
}

void axis_params_temp_lookup(const axis_params_t *p, float temp_c, float *keepgoing_a, float *kick_a)
{
    float t = in_range(temp_c, -FLT_MAX, FLT_MAX) ? temp_c : p->temp_c[1];
    /* Both currents share the break points: one search serves both. */
    const temp_seg_t seg = temp_segment(p->temp_c, t);
    *keepgoing_a = temp_value(p->keepgoing_a, seg);
    *kick_a = temp_value(p->kick_a, seg);
}
