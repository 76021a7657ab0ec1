/*
 * test_ik.c — inverse kinematics: docs/reference.md §2 check values, no-slip and
 * limits on seeded random commands for both rovers, continuity, signs, and
 * every error path.
 *
 * Expected motions are recomputed here in double precision from the textbook
 * formulas (ICR, omega x (p - c)), independently of the firmware's twist form.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "ik.h"
#include "loco_float.h"

/* loco_geometry_init on four values (its dimensions go through a struct). */
static loco_status_t geom_init(loco_geometry_t *g, float track, float front, float rear, float radius)
{
    const loco_geometry_dims_t d = { track, front, rear, radius };
    return loco_geometry_init(g, &d);
}

/* loco_ik_solve with the scale as a value (the library takes its address). */
static loco_status_t ik_solve_at(const loco_rover_t *rv, const loco_twist_t *shape, float scale,
                                 loco_ik_result_t *out)
{
    return loco_ik_solve(rv, shape, &scale, out);
}

/* The twist helpers on values; a finite value is expected (LOCO_OK). */
static loco_twist_t twist_icr(float x, float y)
{
    loco_twist_t t;
    assert_int_equal(loco_twist_about_icr(&x, &y, &t), LOCO_OK);
    return t;
}

static loco_twist_t twist_tr(float angle)
{
    loco_twist_t t;
    assert_int_equal(loco_twist_translation(&angle, &t), LOCO_OK);
    return t;
}

#define DEG             (M_PI / 180.0)
#define RANDOM_CASES    1000
#define NO_SLIP_TOL_MPS 1.0e-5

/* ------------------------------------------------------------ test helpers */

#define assert_near(a, b, tol) \
    assert_near_impl((double)(a), (double)(b), (double)(tol), #a, __FILE__, __LINE__)
static void assert_near_impl(double a, double b, double tol, const char *expr, const char *file, int line)
{
    if (!(fabs(a - b) <= tol)) {
        print_error("%s = %.9g, expected %.9g (tol %.3g)\n", expr, a, b, tol);
        _fail(file, line);
    }
}

/* splitmix64: a fixed, platform-independent sequence for every seed. */
static uint64_t rng_state;
static void rng_seed(uint64_t seed)
{
    rng_state = seed;
}
static double rng_uniform(double lo, double hi)
{
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return lo + (hi - lo) * ((double)(z >> 11) / 9007199254740992.0);
}

static loco_rover_t ivbb_rover(void)
{
    loco_rover_t r;
    memset(&r, 0, sizeof r);
    assert_int_equal(geom_init(&r.geometry, 1.20f, 0.70f, 0.70f, 0.125f), LOCO_OK);
    r.limits.max_heading_rad = (float)(35.0 * DEG);
    r.limits.max_speed_mps = 0.10f;
    r.limits.max_crab_angle_rad = (float)(60.0 * DEG);
    r.limits.max_crab_speed_mps = 0.03f;
    r.limits.crab_forward_only = true;
    r.limits.max_yaw_rate_radps = (float)(5.0 * DEG); /* assumption */
    r.limits.max_steer_rad = (float)(90.0 * DEG);     /* assumption */
    r.limits.max_wheel_rate_radps = 1.0f;             /* assumption: makes 10 cm/s turns clamp */
    r.speed_ref = LOCO_SPEED_AT_VIRTUAL_WHEEL;
    return r;
}

/* ExoMars limits are assumptions (docs/reference.md: "state your assumption"). */
static loco_rover_t exomars_rover(void)
{
    loco_rover_t r;
    memset(&r, 0, sizeof r);
    assert_int_equal(geom_init(&r.geometry, 1.44f, 0.65f, 0.805f, 0.1425f), LOCO_OK);
    r.limits.max_heading_rad = (float)(35.0 * DEG);
    r.limits.max_speed_mps = 0.10f;
    r.limits.max_crab_angle_rad = (float)(60.0 * DEG);
    r.limits.max_crab_speed_mps = 0.05f;
    r.limits.crab_forward_only = false;
    r.limits.max_yaw_rate_radps = (float)(5.0 * DEG);
    r.limits.max_steer_rad = (float)(80.0 * DEG); /* tighter than the Ackermann inner wheel needs */
    r.limits.max_wheel_rate_radps = 0.9f;
    r.speed_ref = LOCO_SPEED_AT_CM;
    return r;
}

static double clampd(double v, double lim)
{
    return v > lim ? lim : (v < -lim ? -lim : v);
}

/* Velocity a wheel produces from its commanded steering and rate. */
static void wheel_velocity(const loco_rover_t *rv, const loco_ik_result_t *r, unsigned i, double *vx,
                           double *vy)
{
    const double s = (double)r->wheels.rate_radps[i] * (double)rv->geometry.wheel_radius_m;
    *vx = s * cos((double)r->wheels.steer_rad[i]);
    *vy = s * sin((double)r->wheels.steer_rad[i]);
}

/* Expected motion: rotation omega about (cx, cy), or translation (tx, ty). */
typedef struct {
    int rotation;
    double omega, cx, cy;
    double tx, ty;
} motion_t;

static void expected_at(const motion_t *m, double x, double y, double *vx, double *vy)
{
    if (m->rotation) {
        *vx = -m->omega * (y - m->cy);
        *vy = m->omega * (x - m->cx);
    } else {
        *vx = m->tx;
        *vy = m->ty;
    }
}

/* What the random runs exercised: every clamp must have been hit at least
 * once, or the limit checks prove nothing; and the worst residual seen. */
static uint32_t warn_seen;
static double worst_residual_mps;

/* No-slip: every wheel velocity equals the rigid-body velocity at the wheel;
 * and every limit holds. */
static void check_no_slip_and_limits(const loco_rover_t *rv, const loco_ik_result_t *r, const motion_t *m)
{
    const loco_limits_t *l = &rv->limits;
    double max_rate = 0.0;
    for (unsigned i = 0; i < LOCO_WHEEL_COUNT; i++) {
        double wx, wy, ex, ey;
        wheel_velocity(rv, r, i, &wx, &wy);
        expected_at(m, rv->geometry.x_m[i], rv->geometry.y_m[i], &ex, &ey);
        assert_near(wx, ex, NO_SLIP_TOL_MPS);
        assert_near(wy, ey, NO_SLIP_TOL_MPS);
        worst_residual_mps = fmax(worst_residual_mps, hypot(wx - ex, wy - ey));
        assert_true(fabs((double)r->wheels.steer_rad[i]) <= (double)l->max_steer_rad + 1e-6);
        assert_true(fabs((double)r->wheels.steer_rad[i]) <= M_PI / 2.0 + 1e-6);
        assert_true(fabs((double)r->wheels.rate_radps[i]) <= (double)l->max_wheel_rate_radps * (1.0 + 1e-6));
        max_rate = fmax(max_rate, fabs((double)r->wheels.rate_radps[i]));
    }
    if (r->warnings & LOCO_WARN_WHEEL_RATE) {
        assert_near(max_rate, l->max_wheel_rate_radps, 1e-5);
    }
    /* the reported twist is the same motion, seen at the origin */
    double ox, oy;
    expected_at(m, 0.0, 0.0, &ox, &oy);
    assert_near(r->twist.vx_mps, ox, NO_SLIP_TOL_MPS);
    assert_near(r->twist.vy_mps, oy, NO_SLIP_TOL_MPS);
    assert_near(r->twist.yaw_rate_radps, m->rotation ? m->omega : 0.0, 1e-6);
    warn_seen |= r->warnings;
}

static double max_abs_steer(const loco_ik_result_t *r)
{
    double m = 0.0;
    for (unsigned i = 0; i < LOCO_WHEEL_COUNT; i++) {
        m = fmax(m, fabs((double)r->wheels.steer_rad[i]));
    }
    return m;
}

/* The effective scale equals the clamped command unless the wheel rate
 * limit slowed the whole motion, which the warning must then say. */
static void check_scale(const loco_ik_result_t *r, double clamped)
{
    if (r->warnings & LOCO_WARN_WHEEL_RATE) {
        assert_true(fabs((double)r->scale) < fabs(clamped));
        assert_true((double)r->scale * clamped >= 0.0);
    } else {
        assert_near(r->scale, clamped, 1e-7);
    }
}

static void check_warn(uint32_t warnings, uint32_t bit, int expected)
{
    assert_int_equal((warnings & bit) != 0U, expected != 0);
}

/* ------------------------------------------------------ docs/reference.md check values */

static void test_point_turn_matches_reference_check_values(void **state)
{
    (void)state;
    const loco_rover_t rv = ivbb_rover();
    loco_manoeuvre_t m = { .kind = LOCO_MAN_POINT_TURN, .yaw_rate_radps = (float)(3.0 * DEG) };
    loco_ik_result_t r;
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
    const double steer_deg[6] = { -49.40, 49.40, 0.0, 0.0, 49.40, -49.40 };
    const double rate[6] = { -0.3862, 0.3862, -0.2513, 0.2513, -0.3862, 0.3862 };
    for (unsigned i = 0; i < 6; i++) {
        assert_near(r.wheels.steer_rad[i], steer_deg[i] * DEG, 1e-4);
        assert_near(r.wheels.rate_radps[i], rate[i], 1e-4);
    }
    /* and to float precision against the closed form of seed eqs. 7.15-7.23 */
    assert_near(r.wheels.steer_rad[LOCO_WHEEL_FR], atan(0.7 / 0.6), 1e-6);
    assert_near(r.wheels.rate_radps[LOCO_WHEEL_FR], 3.0 * DEG * sqrt(0.7 * 0.7 + 0.6 * 0.6) / 0.125, 1e-6);
    assert_int_equal(r.warnings, 0);
}

static void test_ackermann_virtual_wheel_matches_reference_check_values(void **state)
{
    (void)state;
    const loco_rover_t rv = ivbb_rover();
    loco_manoeuvre_t m = { .kind = LOCO_MAN_ACKERMANN,
                           .speed_mps = 0.03f,
                           .heading_rad = (float)(-35.0 * DEG) };
    loco_ik_result_t r;
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
    const double omega = r.twist.yaw_rate_radps;
    const double radius = r.twist.vx_mps / omega; /* ICR y of the twist omega*(y_c, -x_c, 1) */
    /* The reference prints R to 3 decimals (-1.000); a*cot(35 deg) = -0.99970. */
    assert_near(radius, -1.000, 5e-4);
    assert_near(radius, -0.7 / tan(35.0 * DEG), 1e-5);
    assert_near(r.twist.vy_mps, 0.0, 1e-9);
    assert_near(omega, -1.408 * DEG, 1e-4);
    assert_near(r.twist.vx_mps, 0.02457, 1e-4); /* CM speed */
    const double steer_deg[6] = { -23.63, -60.27, 0.0, 0.0, 23.63, 60.27 };
    const double rate[6] = { 0.3434, 0.1585, 0.3146, 0.0786, 0.3434, 0.1585 };
    for (unsigned i = 0; i < 6; i++) {
        assert_near(r.wheels.steer_rad[i], steer_deg[i] * DEG, 1e-4);
        assert_near(r.wheels.rate_radps[i], rate[i], 1e-4);
    }
    /* inner and outer front wheels differ (erratum of seed eqs. 7.10/7.11) */
    const double big_r = -0.7 / tan(35.0 * DEG);
    assert_near(r.wheels.steer_rad[LOCO_WHEEL_FL], -atan(0.7 / (0.6 - big_r)), 1e-6);
    assert_near(r.wheels.steer_rad[LOCO_WHEEL_FR], -atan(0.7 / (-0.6 - big_r)), 1e-6);
    assert_int_equal(r.warnings, 0);
}

static void test_crab_matches_reference_check_values(void **state)
{
    (void)state;
    const loco_rover_t rv = ivbb_rover();
    loco_manoeuvre_t m = { .kind = LOCO_MAN_CRAB,
                           .speed_mps = 0.03f,
                           .crab_angle_rad = (float)(-45.0 * DEG) };
    loco_ik_result_t r;
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
    for (unsigned i = 0; i < 6; i++) {
        assert_near(r.wheels.steer_rad[i], -45.0 * DEG, 1e-4);
        assert_near(r.wheels.rate_radps[i], 0.2400, 1e-4); /* v / r, erratum of seed eq. 7.25 */
    }
    assert_near(r.twist.vx_mps, 0.03 * cos(45.0 * DEG), 1e-7);
    assert_near(r.twist.vy_mps, -0.03 * sin(45.0 * DEG), 1e-7);
}

static void test_straight_drives_every_wheel_at_v_over_r_with_heading_zero(void **state)
{
    (void)state;
    const loco_rover_t rv = ivbb_rover();
    loco_manoeuvre_t m = { .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.03f };
    loco_ik_result_t r;
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
    for (unsigned i = 0; i < 6; i++) {
        assert_true(r.wheels.steer_rad[i] == 0.0f);
        assert_near(r.wheels.rate_radps[i], 0.24, 1e-6);
    }
}

/* --------------------------------------------------------------------- signs */

static void test_sign_conventions_match_the_rover_frame(void **state)
{
    (void)state;
    const loco_rover_t rv = exomars_rover();
    loco_ik_result_t r;
    loco_manoeuvre_t m = { .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.05f };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
    assert_true(r.twist.vx_mps > 0.0f); /* positive speed moves forward */

    m = (loco_manoeuvre_t){ .kind = LOCO_MAN_ACKERMANN, .speed_mps = 0.05f, .heading_rad = 0.2f };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
    assert_true(r.twist.yaw_rate_radps > 0.0f);                  /* positive heading turns left ... */
    assert_true(r.twist.vx_mps / r.twist.yaw_rate_radps > 0.0f); /* ... about an ICR on the left */
    assert_true(r.wheels.steer_rad[LOCO_WHEEL_FL] > 0.0f);
    assert_true(r.wheels.steer_rad[LOCO_WHEEL_RL] < 0.0f);
    assert_true(r.wheels.steer_rad[LOCO_WHEEL_ML] == 0.0f); /* middle wheels do not steer */
    assert_true(r.wheels.steer_rad[LOCO_WHEEL_MR] == 0.0f);

    m = (loco_manoeuvre_t){ .kind = LOCO_MAN_POINT_TURN, .yaw_rate_radps = 0.05f };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
    assert_true(r.wheels.rate_radps[LOCO_WHEEL_MR] > 0.0f); /* CCW: right wheels forward */
    assert_true(r.wheels.rate_radps[LOCO_WHEEL_ML] < 0.0f);

    m = (loco_manoeuvre_t){ .kind = LOCO_MAN_CRAB, .speed_mps = 0.03f, .crab_angle_rad = 0.3f };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
    assert_true(r.twist.vy_mps > 0.0f); /* positive crab angle moves towards +y */

    /* generic Ackermann: positive speed moves the control point forward, on both sides */
    const float icr_y[2] = { 3.0f, -3.0f };
    for (unsigned k = 0; k < 2; k++) {
        m = (loco_manoeuvre_t){ .kind = LOCO_MAN_GENERIC_ACKERMANN,
                                .speed_mps = 0.05f,
                                .icr_x_m = 0.4f,
                                .icr_y_m = icr_y[k],
                                .control_x_m = 0.3f,
                                .control_y_m = 0.2f };
        assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
        const double vpx = r.twist.vx_mps - r.twist.yaw_rate_radps * 0.2;
        const double vpy = r.twist.vy_mps + r.twist.yaw_rate_radps * 0.3;
        assert_true(vpx > 0.0);
        assert_near(hypot(vpx, vpy), 0.05, 1e-7);
    }
}

static void test_folded_wheels_roll_backwards(void **state)
{
    (void)state;
    const loco_rover_t rv = ivbb_rover();
    /* CCW point turn: the FL wheel moves at 130.6 deg, folded to -49.4 deg, rolling backwards. */
    loco_manoeuvre_t m = { .kind = LOCO_MAN_POINT_TURN, .yaw_rate_radps = 0.05f };
    loco_ik_result_t r;
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
    assert_true(r.wheels.steer_rad[LOCO_WHEEL_FL] < 0.0f);
    assert_true(r.wheels.rate_radps[LOCO_WHEEL_FL] < 0.0f);
    /* reversing the yaw rate keeps every angle and flips every rate */
    loco_ik_result_t rr;
    m.yaw_rate_radps = -0.05f;
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &rr), LOCO_OK);
    for (unsigned i = 0; i < 6; i++) {
        assert_near(rr.wheels.steer_rad[i], r.wheels.steer_rad[i], 1e-7);
        assert_near(rr.wheels.rate_radps[i], -r.wheels.rate_radps[i], 1e-7);
    }
}

/* ---------------------------------------------------- random no-slip + limits */

static void run_random_straight(const loco_rover_t *rv)
{
    const loco_limits_t *l = &rv->limits;
    for (int k = 0; k < RANDOM_CASES; k++) {
        loco_manoeuvre_t m = { .kind = LOCO_MAN_STRAIGHT };
        m.speed_mps = (float)rng_uniform(-1.5 * l->max_speed_mps, 1.5 * l->max_speed_mps);
        loco_ik_result_t r;
        assert_int_equal(loco_ik_manoeuvre(rv, &m, NULL, &r), LOCO_OK);
        const double v = clampd(m.speed_mps, l->max_speed_mps);
        check_warn(r.warnings, LOCO_WARN_SPEED, fabs((double)m.speed_mps) > (double)l->max_speed_mps);
        check_scale(&r, v);
        const motion_t mo = { .rotation = 0, .tx = r.scale, .ty = 0.0 };
        check_no_slip_and_limits(rv, &r, &mo);
    }
}

static void run_random_ackermann(const loco_rover_t *rv)
{
    const loco_limits_t *l = &rv->limits;
    const double a = rv->geometry.front_m;
    for (int k = 0; k < RANDOM_CASES; k++) {
        loco_manoeuvre_t m = { .kind = LOCO_MAN_ACKERMANN };
        m.speed_mps = (float)rng_uniform(-1.5 * l->max_speed_mps, 1.5 * l->max_speed_mps);
        m.heading_rad = (float)rng_uniform(-1.5 * l->max_heading_rad, 1.5 * l->max_heading_rad);
        loco_ik_result_t r;
        assert_int_equal(loco_ik_manoeuvre(rv, &m, NULL, &r), LOCO_OK);
        const double phi = r.effective.heading_rad;
        const double phi_cmd = clampd(m.heading_rad, l->max_heading_rad);
        check_warn(r.warnings, LOCO_WARN_HEADING, fabs((double)m.heading_rad) > (double)l->max_heading_rad);
        if (r.warnings & LOCO_WARN_STEER_LIMIT) {
            /* heading reduced just enough to put the inner wheel on the joint limit */
            assert_true(fabs(phi) < fabs(phi_cmd));
            assert_near(max_abs_steer(&r), l->max_steer_rad, 1e-4);
        } else {
            assert_near(phi, phi_cmd, 1e-7);
        }
        assert_true(fabs(phi) <= (double)l->max_heading_rad + 1e-7);
        check_warn(r.warnings, LOCO_WARN_SPEED, fabs((double)m.speed_mps) > (double)l->max_speed_mps);
        check_scale(&r, clampd(m.speed_mps, l->max_speed_mps));
        assert_true(r.wheels.steer_rad[LOCO_WHEEL_ML] == 0.0f);
        assert_true(r.wheels.steer_rad[LOCO_WHEEL_MR] == 0.0f);

        motion_t mo = { .rotation = 0, .tx = r.scale };
        if (fabs(phi) > 1e-6) {
            /* textbook: R = a cot(phi); omega from the speed at the CM or the virtual wheel */
            const double big_r = a / tan(phi);
            const double dist = (rv->speed_ref == LOCO_SPEED_AT_CM) ? big_r : a / sin(phi);
            mo = (motion_t){ .rotation = 1, .omega = r.scale / dist, .cx = 0.0, .cy = big_r };
        }
        check_no_slip_and_limits(rv, &r, &mo);
    }
}

static void run_random_generic_ackermann(const loco_rover_t *rv)
{
    const loco_limits_t *l = &rv->limits;
    const loco_geometry_t *g = &rv->geometry;
    const double half_w = 0.5 * g->track_m;
    for (int k = 0; k < RANDOM_CASES; k++) {
        loco_manoeuvre_t m = { .kind = LOCO_MAN_GENERIC_ACKERMANN };
        m.speed_mps = (float)rng_uniform(-1.5 * l->max_speed_mps, 1.5 * l->max_speed_mps);
        const double side = rng_uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0;
        /* log-uniform distance beyond the wheel band: close calls and far ICRs */
        const double beyond = exp(rng_uniform(log(1e-3), log(100.0)));
        m.icr_y_m = (float)(side * (half_w + beyond));
        m.icr_x_m = (float)rng_uniform(-3.0, 3.0);
        m.control_x_m = (float)rng_uniform(-g->rear_m, g->front_m);
        m.control_y_m = (float)rng_uniform(-half_w, half_w);
        if (k == 0) {
            m.control_x_m = 0.0f; /* the default control point: the origin */
            m.control_y_m = 0.0f;
        }
        loco_ik_result_t r;
        assert_int_equal(loco_ik_manoeuvre(rv, &m, NULL, &r), LOCO_OK);
        const double cx = r.effective.icr_x_m;
        const double cy = r.effective.icr_y_m;
        assert_true(cx == (double)m.icr_x_m);
        if (r.warnings & LOCO_WARN_STEER_LIMIT) {
            /* ICR pushed outward along y until no wheel exceeds the joint limit */
            assert_true(fabs(cy) > fabs((double)m.icr_y_m));
            assert_true(cy * side > 0.0);
            assert_near(max_abs_steer(&r), l->max_steer_rad, 1e-4);
        } else {
            assert_true(cy == (double)m.icr_y_m);
        }
        check_warn(r.warnings, LOCO_WARN_SPEED, fabs((double)m.speed_mps) > (double)l->max_speed_mps);
        check_scale(&r, clampd(m.speed_mps, l->max_speed_mps));
        const double px = m.control_x_m, py = m.control_y_m;
        const double dist = hypot(px - cx, py - cy);
        const double omega = (cy - py > 0.0 ? 1.0 : -1.0) * r.scale / dist;
        const motion_t mo = { .rotation = 1, .omega = omega, .cx = cx, .cy = cy };
        check_no_slip_and_limits(rv, &r, &mo);
    }
}

static void run_random_point_turn(const loco_rover_t *rv)
{
    const loco_limits_t *l = &rv->limits;
    for (int k = 0; k < RANDOM_CASES; k++) {
        loco_manoeuvre_t m = { .kind = LOCO_MAN_POINT_TURN };
        m.yaw_rate_radps = (float)rng_uniform(-1.5 * l->max_yaw_rate_radps, 1.5 * l->max_yaw_rate_radps);
        m.end_rotation_rad = (float)rng_uniform(0.0, 7.0);
        loco_ik_result_t r;
        assert_int_equal(loco_ik_manoeuvre(rv, &m, NULL, &r), LOCO_OK);
        check_warn(r.warnings, LOCO_WARN_YAW_RATE,
                   fabs((double)m.yaw_rate_radps) > (double)l->max_yaw_rate_radps);
        check_scale(&r, clampd(m.yaw_rate_radps, l->max_yaw_rate_radps));
        const motion_t mo = { .rotation = 1, .omega = r.scale, .cx = 0.0, .cy = 0.0 };
        check_no_slip_and_limits(rv, &r, &mo);
    }
}

/* Double-precision check of whether some wheel needs more than the joint limit. */
static int needs_more_than_joint_limit(const loco_rover_t *rv, double cx, double cy)
{
    for (unsigned i = 0; i < LOCO_WHEEL_COUNT; i++) {
        const double ux = -(rv->geometry.y_m[i] - cy), uy = rv->geometry.x_m[i] - cx;
        if (hypot(ux, uy) < 1e-6) {
            continue;
        }
        double d = atan2(uy, ux);
        if (d > M_PI / 2) {
            d -= M_PI;
        } else if (d < -M_PI / 2) {
            d += M_PI;
        }
        if (fabs(d) > (double)rv->limits.max_steer_rad + 2e-5) {
            return 1;
        }
    }
    return 0;
}

static void run_random_generic_point_turn(const loco_rover_t *rv)
{
    const loco_limits_t *l = &rv->limits;
    const loco_geometry_t *g = &rv->geometry;
    const double half_w = 0.5 * g->track_m;
    int solved = 0, refused = 0;
    /* Stiff joints refuse most generic point turns: there, run a fixed number
     * of tries and only require both outcomes to occur (and be right). */
    const int stiff = (double)l->max_steer_rad < 55.0 * DEG;
    const int tries = stiff ? RANDOM_CASES : 20 * RANDOM_CASES;
    for (int k = 0; k < tries && (stiff || solved < RANDOM_CASES); k++) {
        loco_manoeuvre_t m = { .kind = LOCO_MAN_GENERIC_POINT_TURN };
        m.yaw_rate_radps = (float)rng_uniform(-1.5 * l->max_yaw_rate_radps, 1.5 * l->max_yaw_rate_radps);
        m.icr_x_m = (float)rng_uniform(-g->rear_m, g->front_m);
        m.icr_y_m = (float)rng_uniform(-half_w, half_w);
        loco_ik_result_t r;
        const loco_status_t st = loco_ik_manoeuvre(rv, &m, NULL, &r);
        if (st == LOCO_ERR_STEER_LIMIT) {
            /* a point turn cannot be clamped: refusing is right only if the joints cannot reach */
            assert_true(needs_more_than_joint_limit(rv, m.icr_x_m, m.icr_y_m));
            refused++;
            continue;
        }
        assert_int_equal(st, LOCO_OK);
        solved++;
        check_warn(r.warnings, LOCO_WARN_YAW_RATE,
                   fabs((double)m.yaw_rate_radps) > (double)l->max_yaw_rate_radps);
        check_scale(&r, clampd(m.yaw_rate_radps, l->max_yaw_rate_radps));
        const motion_t mo = { .rotation = 1, .omega = r.scale, .cx = m.icr_x_m, .cy = m.icr_y_m };
        check_no_slip_and_limits(rv, &r, &mo);
    }
    if (stiff) {
        assert_true(solved > 0 && refused > 0);
    } else {
        assert_int_equal(solved, RANDOM_CASES);
    }
}

static void run_random_crab(const loco_rover_t *rv)
{
    const loco_limits_t *l = &rv->limits;
    for (int k = 0; k < RANDOM_CASES; k++) {
        loco_manoeuvre_t m = { .kind = LOCO_MAN_CRAB };
        m.speed_mps = (float)rng_uniform(-1.5 * l->max_crab_speed_mps, 1.5 * l->max_crab_speed_mps);
        m.crab_angle_rad = (float)rng_uniform(-1.5 * l->max_crab_angle_rad, 1.5 * l->max_crab_angle_rad);
        m.end_distance_m = (float)rng_uniform(0.0, 10.0);
        loco_ik_result_t r;
        assert_int_equal(loco_ik_manoeuvre(rv, &m, NULL, &r), LOCO_OK);
        const double lim = fmin(l->max_crab_angle_rad, l->max_steer_rad);
        const double angle = clampd(m.crab_angle_rad, lim);
        assert_near(r.effective.crab_angle_rad, angle, 1e-7);
        check_warn(r.warnings, LOCO_WARN_CRAB_ANGLE,
                   fabs((double)m.crab_angle_rad) > (double)l->max_crab_angle_rad);
        double v = m.speed_mps;
        const int reverse_refused = l->crab_forward_only && v < 0.0;
        check_warn(r.warnings, LOCO_WARN_CRAB_REVERSE, reverse_refused);
        if (reverse_refused) {
            v = 0.0;
        }
        check_warn(r.warnings, LOCO_WARN_CRAB_SPEED, fabs(v) > (double)l->max_crab_speed_mps);
        check_scale(&r, clampd(v, l->max_crab_speed_mps));
        for (unsigned i = 0; i < LOCO_WHEEL_COUNT; i++) {
            assert_near(r.wheels.steer_rad[i], angle, 1e-6);
        }
        const motion_t mo = { .rotation = 0, .tx = r.scale * cos(angle), .ty = r.scale * sin(angle) };
        check_no_slip_and_limits(rv, &r, &mo);
    }
}

typedef void (*random_run_t)(const loco_rover_t *rv);

/* Both rovers, each also with the other Ackermann speed reference, and an
 * ExoMars with stiff joints and slow wheels so every clamp is exercised. */
static void run_on_every_rover(random_run_t run, uint64_t seed, uint32_t must_see)
{
    warn_seen = 0U;
    worst_residual_mps = 0.0;
    loco_rover_t rovers[5] = { ivbb_rover(), exomars_rover(), ivbb_rover(), exomars_rover(),
                               exomars_rover() };
    rovers[2].speed_ref = LOCO_SPEED_AT_CM;
    rovers[3].speed_ref = LOCO_SPEED_AT_VIRTUAL_WHEEL;
    rovers[4].limits.max_steer_rad = (float)(50.0 * DEG);
    rovers[4].limits.max_wheel_rate_radps = 0.5f;
    for (unsigned k = 0; k < 5; k++) {
        rng_seed(seed + k);
        run(&rovers[k]);
    }
    assert_int_equal(warn_seen & must_see, must_see);
    print_message("worst no-slip residual %.3g m/s, warnings seen 0x%02x\n", worst_residual_mps, warn_seen);
}

static void test_straight_no_slip_and_limits_on_random_commands(void **state)
{
    (void)state;
    run_on_every_rover(run_random_straight, 101, LOCO_WARN_SPEED | LOCO_WARN_WHEEL_RATE);
}
static void test_ackermann_no_slip_and_limits_on_random_commands(void **state)
{
    (void)state;
    run_on_every_rover(run_random_ackermann, 201,
                       LOCO_WARN_HEADING | LOCO_WARN_SPEED | LOCO_WARN_STEER_LIMIT | LOCO_WARN_WHEEL_RATE);
}
static void test_generic_ackermann_no_slip_and_limits_on_random_commands(void **state)
{
    (void)state;
    run_on_every_rover(run_random_generic_ackermann, 301,
                       LOCO_WARN_SPEED | LOCO_WARN_STEER_LIMIT | LOCO_WARN_WHEEL_RATE);
}
static void test_point_turn_no_slip_and_limits_on_random_commands(void **state)
{
    (void)state;
    run_on_every_rover(run_random_point_turn, 401, LOCO_WARN_YAW_RATE);
}
static void test_generic_point_turn_no_slip_and_limits_on_random_commands(void **state)
{
    (void)state;
    run_on_every_rover(run_random_generic_point_turn, 501, LOCO_WARN_YAW_RATE | LOCO_WARN_WHEEL_RATE);
}
static void test_crab_no_slip_and_limits_on_random_commands(void **state)
{
    (void)state;
    run_on_every_rover(run_random_crab, 601,
                       LOCO_WARN_CRAB_ANGLE | LOCO_WARN_STEER_LIMIT | LOCO_WARN_CRAB_SPEED |
                           LOCO_WARN_CRAB_REVERSE);
}

/* ---------------------------------------------------------------- continuity */

static void test_ackermann_is_continuous_as_heading_goes_to_zero_from_both_sides(void **state)
{
    (void)state;
    const loco_rover_t base[2] = { ivbb_rover(), exomars_rover() };
    for (unsigned rk = 0; rk < 2; rk++) {
        for (unsigned ref = 0; ref < 2; ref++) {
            loco_rover_t rv = base[rk];
            rv.speed_ref = ref ? LOCO_SPEED_AT_VIRTUAL_WHEEL : LOCO_SPEED_AT_CM;
            loco_ik_result_t straight, at_zero;
            loco_manoeuvre_t s = { .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.05f };
            loco_manoeuvre_t m = { .kind = LOCO_MAN_ACKERMANN, .speed_mps = 0.05f, .heading_rad = 0.0f };
            assert_int_equal(loco_ik_manoeuvre(&rv, &s, NULL, &straight), LOCO_OK);
            assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &at_zero), LOCO_OK);
            for (unsigned i = 0; i < 6; i++) {
                assert_true(at_zero.wheels.steer_rad[i] == straight.wheels.steer_rad[i]);
                assert_true(at_zero.wheels.rate_radps[i] == straight.wheels.rate_radps[i]);
            }
            for (int side = -1; side <= 1; side += 2) {
                for (int e = 1; e <= 8; e++) {
                    const double phi = side * pow(10.0, -e);
                    m.heading_rad = (float)phi;
                    loco_ik_result_t r;
                    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
                    for (unsigned i = 0; i < 6; i++) {
                        /* Lipschitz near 0: d(steer)/d(phi) <= ~a/b-ish, d(rate)/d(phi) small */
                        assert_true(fabs(r.wheels.steer_rad[i] - straight.wheels.steer_rad[i]) <=
                                    2.0 * fabs(phi) + 1e-7);
                        assert_true(fabs(r.wheels.rate_radps[i] - straight.wheels.rate_radps[i]) <=
                                    2.0 * fabs(phi) + 1e-6);
                        assert_true(isfinite(r.wheels.rate_radps[i]));
                    }
                }
            }
        }
    }
}

/* ------------------------------------------------------------- special cases */

static void test_stop_holds_the_given_steering_with_zero_rates(void **state)
{
    (void)state;
    const loco_rover_t rv = ivbb_rover();
    const float hold[6] = { 0.1f, -0.2f, 0.0f, 0.3f, -0.4f, 0.5f };
    loco_manoeuvre_t m = { .kind = LOCO_MAN_STOP };
    loco_ik_result_t r;
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, hold, &r), LOCO_OK);
    for (unsigned i = 0; i < 6; i++) {
        assert_true(r.wheels.steer_rad[i] == hold[i]);
        assert_true(r.wheels.rate_radps[i] == 0.0f);
    }
    assert_true(r.scale == 0.0f && r.twist.vx_mps == 0.0f && r.twist.yaw_rate_radps == 0.0f);
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
    for (unsigned i = 0; i < 6; i++) {
        assert_true(r.wheels.steer_rad[i] == 0.0f);
    }
}

static void test_zero_speed_still_steers_to_the_manoeuvre_angles(void **state)
{
    (void)state;
    const loco_rover_t rv = ivbb_rover();
    loco_manoeuvre_t m = { .kind = LOCO_MAN_ACKERMANN,
                           .speed_mps = 0.0f,
                           .heading_rad = (float)(-35.0 * DEG) };
    loco_ik_result_t r;
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
    assert_near(r.wheels.steer_rad[LOCO_WHEEL_FR], -60.27 * DEG, 1e-4);
    for (unsigned i = 0; i < 6; i++) {
        assert_true(r.wheels.rate_radps[i] == 0.0f);
    }
}

static void test_wheel_on_the_icr_only_pivots(void **state)
{
    (void)state;
    const loco_rover_t rv = ivbb_rover();
    loco_manoeuvre_t m = { .kind = LOCO_MAN_GENERIC_POINT_TURN,
                           .yaw_rate_radps = 0.05f,
                           .icr_x_m = rv.geometry.x_m[LOCO_WHEEL_ML],
                           .icr_y_m = rv.geometry.y_m[LOCO_WHEEL_ML] };
    loco_ik_result_t r;
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
    assert_true(r.wheels.steer_rad[LOCO_WHEEL_ML] == 0.0f);
    assert_true(r.wheels.rate_radps[LOCO_WHEEL_ML] == 0.0f);
    /* the opposite middle wheel runs at omega * w / r */
    assert_near(fabs(r.wheels.rate_radps[LOCO_WHEEL_MR]), 0.05 * 1.2 / 0.125, 1e-6);
}

static void test_geometry_init_places_wheels_in_fl_fr_ml_mr_rl_rr_order(void **state)
{
    (void)state;
    loco_geometry_t g;
    assert_int_equal(geom_init(&g, 1.44f, 0.65f, 0.805f, 0.1425f), LOCO_OK);
    const float x[6] = { 0.65f, 0.65f, 0.0f, 0.0f, -0.805f, -0.805f };
    const float y[6] = { 0.72f, -0.72f, 0.72f, -0.72f, 0.72f, -0.72f };
    for (unsigned i = 0; i < 6; i++) {
        assert_true(g.x_m[i] == x[i]);
        assert_true(g.y_m[i] == y[i]);
    }
    assert_true(g.wheel_radius_m == 0.1425f && g.track_m == 1.44f && g.front_m == 0.65f &&
                g.rear_m == 0.805f);
}

/* The twists take their floats from memory: a NULL is LOCO_ERR_NULL and
 * leaves *out alone; a NaN or an infinity is LOCO_ERR_NOT_FINITE, *out = 0. */
static void test_twist_helpers_reject_null_and_non_finite_inputs(void **state)
{
    (void)state;
    const float one = 1.0f;
    const float bad[3] = { NAN, INFINITY, -INFINITY };
    const loco_twist_t zero = { 0.0f, 0.0f, 0.0f };
    loco_twist_t t = { 5.0f, 5.0f, 5.0f };
    const loco_twist_t before = t;
    assert_int_equal(loco_twist_about_icr(NULL, &one, &t), LOCO_ERR_NULL);
    assert_int_equal(loco_twist_about_icr(&one, NULL, &t), LOCO_ERR_NULL);
    assert_int_equal(loco_twist_about_icr(&one, &one, NULL), LOCO_ERR_NULL);
    assert_int_equal(loco_twist_translation(NULL, &t), LOCO_ERR_NULL);
    assert_int_equal(loco_twist_translation(&one, NULL), LOCO_ERR_NULL);
    assert_memory_equal(&t, &before, sizeof t);
    for (unsigned k = 0; k < 3; k++) {
        t = before;
        assert_int_equal(loco_twist_about_icr(&bad[k], &one, &t), LOCO_ERR_NOT_FINITE);
        assert_memory_equal(&t, &zero, sizeof t);
        t = before;
        assert_int_equal(loco_twist_about_icr(&one, &bad[k], &t), LOCO_ERR_NOT_FINITE);
        assert_memory_equal(&t, &zero, sizeof t);
        t = before;
        assert_int_equal(loco_twist_translation(&bad[k], &t), LOCO_ERR_NOT_FINITE);
        assert_memory_equal(&t, &zero, sizeof t);
    }
}

/* A NULL dimensions struct or scale pointer is LOCO_ERR_NULL, output untouched. */
static void test_geometry_and_ik_solve_reject_null_float_pointers(void **state)
{
    (void)state;
    loco_geometry_t g;
    memset(&g, 0x5A, sizeof g);
    const loco_geometry_t g_before = g;
    assert_int_equal(loco_geometry_init(&g, NULL), LOCO_ERR_NULL);
    assert_memory_equal(&g, &g_before, sizeof g);
    const loco_rover_t rv = ivbb_rover();
    const loco_twist_t shape = { 1.0f, 0.0f, 0.0f };
    loco_ik_result_t out;
    memset(&out, 0x11, sizeof out);
    loco_ik_result_t before;
    memcpy(&before, &out, sizeof out);
    assert_int_equal(loco_ik_solve(&rv, &shape, NULL, &out), LOCO_ERR_NULL);
    const float inf = INFINITY;
    assert_int_equal(loco_ik_solve(&rv, &shape, &inf, &out), LOCO_ERR_NOT_FINITE);
    assert_memory_equal(&out, &before, sizeof out);
}

static void test_twist_helpers_build_rotation_and_translation_shapes(void **state)
{
    (void)state;
    const loco_twist_t t = twist_icr(2.0f, -3.0f);
    assert_true(t.vx_mps == -3.0f && t.vy_mps == -2.0f && t.yaw_rate_radps == 1.0f);
    const loco_twist_t c = twist_tr((float)(M_PI / 6.0));
    assert_near(c.vx_mps, cos(M_PI / 6.0), 1e-7);
    assert_near(c.vy_mps, 0.5, 1e-7);
    assert_true(c.yaw_rate_radps == 0.0f);
}

static void test_ik_solve_clamps_wheel_rate_uniformly(void **state)
{
    (void)state;
    const loco_rover_t rv = ivbb_rover();
    const loco_twist_t shape = twist_icr(0.0f, 2.0f);
    loco_ik_result_t r;
    assert_int_equal(ik_solve_at(&rv, &shape, 1.0f, &r), LOCO_OK); /* 1 rad/s about 2 m: far too fast */
    assert_true(r.warnings == LOCO_WARN_WHEEL_RATE);
    double max_rate = 0.0;
    for (unsigned i = 0; i < 6; i++) {
        max_rate = fmax(max_rate, fabs(r.wheels.rate_radps[i]));
    }
    assert_near(max_rate, 1.0, 1e-6);
    const motion_t mo = { .rotation = 1, .omega = r.scale, .cx = 0.0, .cy = 2.0 };
    check_no_slip_and_limits(&rv, &r, &mo);
}

/* ------------------------------------------------------------------- errors */

static void test_geometry_init_rejects_null_nan_and_non_positive_dimensions(void **state)
{
    (void)state;
    loco_geometry_t g;
    memset(&g, 0x5A, sizeof g);
    const loco_geometry_t before = g;
    assert_int_equal(geom_init(NULL, 1.0f, 1.0f, 1.0f, 1.0f), LOCO_ERR_NULL);
    const float good[4] = { 1.2f, 0.7f, 0.7f, 0.125f };
    for (unsigned k = 0; k < 4; k++) {
        float v[4];
        memcpy(v, good, sizeof v);
        v[k] = NAN;
        assert_int_equal(geom_init(&g, v[0], v[1], v[2], v[3]), LOCO_ERR_NOT_FINITE);
        v[k] = INFINITY;
        assert_int_equal(geom_init(&g, v[0], v[1], v[2], v[3]), LOCO_ERR_NOT_FINITE);
        v[k] = 0.0f;
        assert_int_equal(geom_init(&g, v[0], v[1], v[2], v[3]), LOCO_ERR_BAD_GEOMETRY);
        v[k] = -1.0f;
        assert_int_equal(geom_init(&g, v[0], v[1], v[2], v[3]), LOCO_ERR_BAD_GEOMETRY);
    }
    assert_memory_equal(&g, &before, sizeof g);
}

static void test_rover_validate_rejects_each_bad_field(void **state)
{
    (void)state;
    loco_rover_t rv = ivbb_rover();
    assert_int_equal(loco_rover_validate(&rv), LOCO_OK);
    assert_int_equal(loco_rover_validate(NULL), LOCO_ERR_NULL);

    rv = ivbb_rover();
    rv.geometry.x_m[3] = NAN;
    assert_int_equal(loco_rover_validate(&rv), LOCO_ERR_NOT_FINITE);
    rv = ivbb_rover();
    rv.geometry.y_m[5] = INFINITY;
    assert_int_equal(loco_rover_validate(&rv), LOCO_ERR_NOT_FINITE);
    rv = ivbb_rover();
    rv.geometry.wheel_radius_m = NAN;
    assert_int_equal(loco_rover_validate(&rv), LOCO_ERR_NOT_FINITE);
    rv = ivbb_rover();
    rv.geometry.wheel_radius_m = 0.0f;
    assert_int_equal(loco_rover_validate(&rv), LOCO_ERR_BAD_GEOMETRY);
    rv = ivbb_rover();
    rv.geometry.track_m = -1.0f;
    assert_int_equal(loco_rover_validate(&rv), LOCO_ERR_BAD_GEOMETRY);

    /* each limit: NaN, then an out-of-range value */
    const float half_pi = (float)(M_PI / 2.0);
    struct {
        size_t off;
        float bad;
    } cases[] = {
        { offsetof(loco_limits_t, max_heading_rad), half_pi },
        { offsetof(loco_limits_t, max_heading_rad), -0.1f },
        { offsetof(loco_limits_t, max_speed_mps), -0.1f },
        { offsetof(loco_limits_t, max_crab_angle_rad), 1.6f },
        { offsetof(loco_limits_t, max_crab_angle_rad), -0.1f },
        { offsetof(loco_limits_t, max_crab_speed_mps), -0.1f },
        { offsetof(loco_limits_t, max_yaw_rate_radps), -0.1f },
        { offsetof(loco_limits_t, max_steer_rad), 0.0f },
        { offsetof(loco_limits_t, max_steer_rad), 1.6f },
        { offsetof(loco_limits_t, max_wheel_rate_radps), 0.0f },
    };
    for (unsigned k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        rv = ivbb_rover();
        float *field = (float *)((char *)&rv.limits + cases[k].off);
        *field = NAN;
        assert_int_equal(loco_rover_validate(&rv), LOCO_ERR_NOT_FINITE);
        *field = cases[k].bad;
        assert_int_equal(loco_rover_validate(&rv), LOCO_ERR_BAD_LIMITS);
    }
    rv = ivbb_rover();
    rv.limits.max_steer_rad = half_pi; /* exactly pi/2 is allowed */
    assert_int_equal(loco_rover_validate(&rv), LOCO_OK);

    rv = ivbb_rover();
    rv.speed_ref = (loco_speed_ref_t)7; /* default: branch */
    assert_int_equal(loco_rover_validate(&rv), LOCO_ERR_BAD_KIND);
}

static void test_ik_manoeuvre_rejects_bad_input_and_leaves_output_untouched(void **state)
{
    (void)state;
    const loco_rover_t rv = ivbb_rover();
    loco_ik_result_t out;
    memset(&out, 0x3C, sizeof out);
    loco_ik_result_t before;
    memcpy(&before, &out, sizeof out);
    loco_manoeuvre_t m = { .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.01f };

    assert_int_equal(loco_ik_manoeuvre(NULL, &m, NULL, &out), LOCO_ERR_NULL);
    assert_int_equal(loco_ik_manoeuvre(&rv, NULL, NULL, &out), LOCO_ERR_NULL);
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, NULL), LOCO_ERR_NULL);
    loco_rover_t bad = rv;
    bad.limits.max_wheel_rate_radps = -1.0f;
    assert_int_equal(loco_ik_manoeuvre(&bad, &m, NULL, &out), LOCO_ERR_BAD_LIMITS);

    /* NaN in a field the kind reads */
    const struct {
        loco_manoeuvre_kind_t kind;
        size_t off;
    } nan_cases[] = {
        { LOCO_MAN_STRAIGHT, offsetof(loco_manoeuvre_t, speed_mps) },
        { LOCO_MAN_STRAIGHT, offsetof(loco_manoeuvre_t, end_distance_m) },
        { LOCO_MAN_ACKERMANN, offsetof(loco_manoeuvre_t, heading_rad) },
        { LOCO_MAN_GENERIC_ACKERMANN, offsetof(loco_manoeuvre_t, icr_x_m) },
        { LOCO_MAN_GENERIC_ACKERMANN, offsetof(loco_manoeuvre_t, control_y_m) },
        { LOCO_MAN_POINT_TURN, offsetof(loco_manoeuvre_t, yaw_rate_radps) },
        { LOCO_MAN_POINT_TURN, offsetof(loco_manoeuvre_t, end_rotation_rad) },
        { LOCO_MAN_GENERIC_POINT_TURN, offsetof(loco_manoeuvre_t, icr_y_m) },
        { LOCO_MAN_CRAB, offsetof(loco_manoeuvre_t, crab_angle_rad) },
    };
    for (unsigned k = 0; k < sizeof nan_cases / sizeof nan_cases[0]; k++) {
        loco_manoeuvre_t n = { .kind = nan_cases[k].kind, .icr_y_m = 5.0f };
        *(float *)((char *)&n + nan_cases[k].off) = NAN;
        assert_int_equal(loco_ik_manoeuvre(&rv, &n, NULL, &out), LOCO_ERR_NOT_FINITE);
    }
    /* a field the kind does not read may hold anything */
    loco_manoeuvre_t unread = { .kind = LOCO_MAN_POINT_TURN, .yaw_rate_radps = 0.01f, .speed_mps = NAN };
    loco_ik_result_t ok_out;
    assert_int_equal(loco_ik_manoeuvre(&rv, &unread, NULL, &ok_out), LOCO_OK);

    m = (loco_manoeuvre_t){ .kind = (loco_manoeuvre_kind_t)42 };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_ERR_BAD_KIND);

    m = (loco_manoeuvre_t){ .kind = LOCO_MAN_CRAB, .speed_mps = 0.01f, .end_distance_m = -1.0f };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_ERR_BAD_PARAM);
    m = (loco_manoeuvre_t){ .kind = LOCO_MAN_POINT_TURN, .yaw_rate_radps = 0.01f, .end_rotation_rad = -1.0f };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_ERR_BAD_PARAM);
    m = (loco_manoeuvre_t){ .kind = LOCO_MAN_GENERIC_ACKERMANN, .speed_mps = 0.01f, .icr_y_m = 2.0e6f };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_ERR_BAD_PARAM);
    m = (loco_manoeuvre_t){
        .kind = LOCO_MAN_GENERIC_ACKERMANN, .speed_mps = 0.01f, .icr_x_m = -2.0e6f, .icr_y_m = 3.0f
    };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_ERR_BAD_PARAM);

    /* generic Ackermann: ICR in the wheel band, on its edge, control point outside */
    m = (loco_manoeuvre_t){
        .kind = LOCO_MAN_GENERIC_ACKERMANN, .speed_mps = 0.01f, .icr_x_m = 5.0f, .icr_y_m = 0.2f
    };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_ERR_ICR_INSIDE);
    m.icr_y_m = -0.6f;
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_ERR_ICR_INSIDE);
    m.icr_y_m = 3.0f;
    m.control_x_m = 0.71f;
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_ERR_CONTROL_POINT);
    m.control_x_m = 0.0f;
    m.control_y_m = -0.61f;
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_ERR_CONTROL_POINT);

    /* generic point turn: ICR outside the footprint */
    m = (loco_manoeuvre_t){
        .kind = LOCO_MAN_GENERIC_POINT_TURN, .yaw_rate_radps = 0.01f, .icr_x_m = 0.0f, .icr_y_m = 0.61f
    };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_ERR_ICR_OUTSIDE);
    m.icr_y_m = 0.0f;
    m.icr_x_m = -0.71f;
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_ERR_ICR_OUTSIDE);

    /* a point turn the joints cannot reach is refused, not clamped */
    loco_rover_t stiff = rv;
    stiff.limits.max_steer_rad = (float)(40.0 * DEG);
    m = (loco_manoeuvre_t){ .kind = LOCO_MAN_POINT_TURN, .yaw_rate_radps = 0.01f };
    assert_int_equal(loco_ik_manoeuvre(&stiff, &m, NULL, &out), LOCO_ERR_STEER_LIMIT);

    /* stop with a NaN hold angle */
    const float hold[6] = { 0.0f, 0.0f, NAN, 0.0f, 0.0f, 0.0f };
    m = (loco_manoeuvre_t){ .kind = LOCO_MAN_STOP };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, hold, &out), LOCO_ERR_NOT_FINITE);

    assert_memory_equal(&out, &before, sizeof out);
}

static void test_ik_solve_rejects_bad_input(void **state)
{
    (void)state;
    const loco_rover_t rv = ivbb_rover();
    loco_twist_t shape = { 1.0f, 0.0f, 0.0f };
    loco_ik_result_t out;
    memset(&out, 0x11, sizeof out);
    loco_ik_result_t before;
    memcpy(&before, &out, sizeof out);
    assert_int_equal(ik_solve_at(&rv, NULL, 1.0f, &out), LOCO_ERR_NULL);
    assert_int_equal(ik_solve_at(&rv, &shape, 1.0f, NULL), LOCO_ERR_NULL);
    assert_int_equal(ik_solve_at(NULL, &shape, 1.0f, &out), LOCO_ERR_NULL);
    assert_int_equal(ik_solve_at(&rv, &shape, NAN, &out), LOCO_ERR_NOT_FINITE);
    shape.yaw_rate_radps = INFINITY;
    assert_int_equal(ik_solve_at(&rv, &shape, 1.0f, &out), LOCO_ERR_NOT_FINITE);
    loco_rover_t stiff = rv;
    stiff.limits.max_steer_rad = 0.5f;
    shape = twist_tr(0.6f);
    assert_int_equal(ik_solve_at(&stiff, &shape, 0.01f, &out), LOCO_ERR_STEER_LIMIT);
    assert_memory_equal(&out, &before, sizeof out);
}

/* issue 19 (make prove): a rover outside the physical ranges of loco_float.h
 * is rejected, so that no product of two dimensions, limits or commands can
 * overflow; the bounds themselves are accepted. */
static void test_rover_outside_its_physical_ranges_is_rejected(void **state)
{
    (void)state;
    loco_geometry_t g;
    assert_int_equal(geom_init(&g, 200.0f, 0.7f, 0.7f, 0.125f), LOCO_ERR_BAD_GEOMETRY);
    assert_int_equal(geom_init(&g, 1.2f, 0.7f, 0.7f, 20.0f), LOCO_ERR_BAD_GEOMETRY);
    assert_int_equal(geom_init(&g, 1.2f, 1.0e-4f, 0.7f, 0.125f), LOCO_ERR_BAD_GEOMETRY);
    assert_int_equal(geom_init(&g, 3.0e38f, 0.7f, 0.7f, 0.125f), LOCO_ERR_BAD_GEOMETRY);
    assert_int_equal(
        geom_init(&g, LOCO_MAX_LENGTH_M, LOCO_MIN_LENGTH_M, LOCO_MAX_LENGTH_M, LOCO_MAX_WHEEL_RADIUS_M),
        LOCO_OK);
    /* a NaN is reported before a range error */
    assert_int_equal(geom_init(&g, 200.0f, NAN, 0.7f, 0.125f), LOCO_ERR_NOT_FINITE);

    loco_rover_t rv = ivbb_rover();
    rv.geometry.x_m[2] = 150.0f;
    assert_int_equal(loco_rover_validate(&rv), LOCO_ERR_BAD_GEOMETRY);
    rv = ivbb_rover();
    rv.geometry.y_m[4] = -3.0e38f;
    assert_int_equal(loco_rover_validate(&rv), LOCO_ERR_BAD_GEOMETRY);

    const struct {
        size_t off;
        float v;
    } bad[] = {
        { offsetof(loco_limits_t, max_steer_rad), 1.0e-4f },
        { offsetof(loco_limits_t, max_wheel_rate_radps), 1.0e5f },
        { offsetof(loco_limits_t, max_wheel_rate_radps), 1.0e-3f },
        { offsetof(loco_limits_t, max_speed_mps), 1.0e3f },
        { offsetof(loco_limits_t, max_crab_speed_mps), 3.0e38f },
        { offsetof(loco_limits_t, max_yaw_rate_radps), 1.0e3f },
        { offsetof(loco_limits_t, max_heading_rad), 1.57079637f },
    };
    for (unsigned k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        rv = ivbb_rover();
        *(float *)((char *)&rv.limits + bad[k].off) = bad[k].v;
        assert_int_equal(loco_rover_validate(&rv), LOCO_ERR_BAD_LIMITS);
    }
    rv = ivbb_rover();
    rv.limits.max_heading_rad = 1.57079625f; /* the float below pi/2 */
    rv.limits.max_steer_rad = LOCO_MIN_STEER_RAD;
    rv.limits.max_wheel_rate_radps = LOCO_MAX_WHEEL_RATE_RADPS;
    assert_int_equal(loco_rover_validate(&rv), LOCO_OK);
    /* the checked copy is the rover, bit for bit */
    loco_rover_t copy;
    rv = ivbb_rover();
    rv.geometry.y_m[1] = -0.0f;
    assert_int_equal(loco_rover_check(&rv, &copy), LOCO_OK);
    assert_memory_equal(&copy.geometry, &rv.geometry, sizeof rv.geometry);
    assert_true(signbit(copy.geometry.y_m[1]));
}

static void test_ik_solve_rejects_shape_or_scale_out_of_range(void **state)
{
    (void)state;
    const loco_rover_t rv = ivbb_rover();
    loco_twist_t shape = { 1.0f, 0.0f, 0.0f };
    loco_ik_result_t out;
    assert_int_equal(ik_solve_at(&rv, &shape, 2.0f * LOCO_MAX_SCALE, &out), LOCO_ERR_BAD_PARAM);
    assert_int_equal(ik_solve_at(&rv, &shape, -3.0e38f, &out), LOCO_ERR_BAD_PARAM);
    assert_int_equal(ik_solve_at(&rv, &shape, LOCO_MAX_SCALE, &out), LOCO_OK);
    shape.yaw_rate_radps = 2.0f * LOCO_MAX_SHAPE;
    assert_int_equal(ik_solve_at(&rv, &shape, 0.01f, &out), LOCO_ERR_BAD_PARAM);
    shape.yaw_rate_radps = 0.0f;
    shape.vy_mps = -3.0e38f;
    assert_int_equal(ik_solve_at(&rv, &shape, 0.01f, &out), LOCO_ERR_BAD_PARAM);
    shape.vy_mps = NAN; /* not finite wins over out of range */
    assert_int_equal(ik_solve_at(&rv, &shape, 1.0e9f, &out), LOCO_ERR_NOT_FINITE);
}

static void test_manoeuvre_end_beyond_its_range_is_rejected(void **state)
{
    (void)state;
    const loco_rover_t rv = ivbb_rover();
    loco_ik_result_t out;
    loco_manoeuvre_t m = { .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.05f, .end_distance_m = 2.0e6f };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_ERR_BAD_PARAM);
    m.end_distance_m = LOCO_MAX_END_DISTANCE_M;
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_OK);
    m = (loco_manoeuvre_t){ .kind = LOCO_MAN_CRAB, .speed_mps = 0.01f, .end_distance_m = 3.0e38f };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_ERR_BAD_PARAM);
    m = (loco_manoeuvre_t){ .kind = LOCO_MAN_POINT_TURN,
                            .yaw_rate_radps = 0.01f,
                            .end_rotation_rad = 2.0e6f };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_ERR_BAD_PARAM);
    m.end_rotation_rad = LOCO_MAX_END_ROTATION_RAD;
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_OK);
    /* a generic point turn's ICR that far is outside any footprint */
    m = (loco_manoeuvre_t){ .kind = LOCO_MAN_GENERIC_POINT_TURN,
                            .yaw_rate_radps = 0.01f,
                            .icr_x_m = 3.0e38f };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_ERR_ICR_OUTSIDE);
    /* a control point beyond any footprint */
    m = (loco_manoeuvre_t){
        .kind = LOCO_MAN_GENERIC_ACKERMANN, .speed_mps = 0.01f, .icr_y_m = 5.0f, .control_x_m = -3.0e38f
    };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_ERR_CONTROL_POINT);
}

/* With the joint limit at pi/2 nothing pushes the ICR away from the wheel
 * band, so it can sit next to a control point on the footprint's edge; the
 * yaw rate per unit speed 1/dist had no bound (issue 19, make prove). */
static void test_generic_ackermann_icr_on_the_control_point_is_rejected(void **state)
{
    (void)state;
    const loco_rover_t rv = ivbb_rover(); /* max_steer_rad = pi/2, y_max = 0.6 m */
    loco_ik_result_t out;
    loco_manoeuvre_t m = {
        .kind = LOCO_MAN_GENERIC_ACKERMANN, .speed_mps = 0.01f, .control_y_m = 0.6f, .icr_y_m = 0.6000005f
    };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_ERR_ICR_INSIDE);
    m.icr_y_m = 0.60001f;
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_OK);
    for (unsigned i = 0; i < 6; i++) {
        assert_true(isfinite(out.wheels.rate_radps[i]) && isfinite(out.wheels.steer_rad[i]));
    }
}

/* A field the kind does not read may hold anything; the effective command
 * carries 0 there, so that no NaN enters the sequencer's state. */
static void test_fields_a_kind_does_not_read_are_zero_in_the_effective_command(void **state)
{
    (void)state;
    const loco_rover_t rv = ivbb_rover();
    loco_ik_result_t out;
    loco_manoeuvre_t m = { .kind = LOCO_MAN_POINT_TURN,
                           .yaw_rate_radps = 0.01f,
                           .speed_mps = NAN,
                           .icr_x_m = INFINITY,
                           .end_distance_m = -1.0f };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_OK);
    assert_true(out.effective.speed_mps == 0.0f && out.effective.icr_x_m == 0.0f &&
                out.effective.end_distance_m == 0.0f);
    assert_true(out.effective.yaw_rate_radps == 0.01f);
    m = (loco_manoeuvre_t){ .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.01f, .end_rotation_rad = -INFINITY };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_OK);
}

/* Commands are brought within twice the largest limit at intake (so that
 * they are bounded on every path); the clamp to the rover's own limit then
 * gives the same value and the same warning, also at the largest limit. */
static void test_huge_commands_clamp_to_the_limit_with_their_warning(void **state)
{
    (void)state;
    loco_rover_t rv = ivbb_rover();
    rv.limits.max_speed_mps = LOCO_MAX_SPEED_MPS;
    rv.limits.max_wheel_rate_radps = LOCO_MAX_WHEEL_RATE_RADPS;
    loco_ik_result_t out;
    loco_manoeuvre_t m = { .kind = LOCO_MAN_STRAIGHT, .speed_mps = -3.0e38f };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_OK);
    assert_true(out.effective.speed_mps == -LOCO_MAX_SPEED_MPS);
    assert_true((out.warnings & LOCO_WARN_SPEED) != 0U);
    m = (loco_manoeuvre_t){ .kind = LOCO_MAN_ACKERMANN, .speed_mps = 0.01f, .heading_rad = 1.0e30f };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_OK);
    assert_true(out.effective.heading_rad == rv.limits.max_heading_rad);
    assert_true((out.warnings & LOCO_WARN_HEADING) != 0U);
    rv.limits.max_yaw_rate_radps = LOCO_MAX_YAW_RATE_RADPS;
    m = (loco_manoeuvre_t){ .kind = LOCO_MAN_POINT_TURN, .yaw_rate_radps = 5.0e20f };
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &out), LOCO_OK);
    assert_true(out.effective.yaw_rate_radps == LOCO_MAX_YAW_RATE_RADPS);
    assert_true((out.warnings & LOCO_WARN_YAW_RATE) != 0U);
}

static void test_crab_reverse_refused_when_forward_only(void **state)
{
    (void)state;
    const loco_rover_t rv = ivbb_rover();
    loco_manoeuvre_t m = { .kind = LOCO_MAN_CRAB, .speed_mps = -0.02f, .crab_angle_rad = 0.3f };
    loco_ik_result_t r;
    assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
    assert_true(r.warnings == LOCO_WARN_CRAB_REVERSE);
    assert_true(r.scale == 0.0f);
    for (unsigned i = 0; i < 6; i++) {
        assert_near(r.wheels.steer_rad[i], 0.3, 1e-7);
        assert_true(r.wheels.rate_radps[i] == 0.0f);
    }
}

static void test_status_names_cover_every_code(void **state)
{
    (void)state;
    for (int s = LOCO_OK; s <= LOCO_ERR_FDIR_LATCHED; s++) {
        const char *n = loco_status_name((loco_status_t)s);
        assert_non_null(n);
        assert_string_not_equal(n, "unknown");
    }
    assert_string_equal(loco_status_name(LOCO_OK), "ok");
    assert_string_equal(loco_status_name((loco_status_t)99), "unknown");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_point_turn_matches_reference_check_values),
        cmocka_unit_test(test_ackermann_virtual_wheel_matches_reference_check_values),
        cmocka_unit_test(test_crab_matches_reference_check_values),
        cmocka_unit_test(test_straight_drives_every_wheel_at_v_over_r_with_heading_zero),
        cmocka_unit_test(test_sign_conventions_match_the_rover_frame),
        cmocka_unit_test(test_folded_wheels_roll_backwards),
        cmocka_unit_test(test_straight_no_slip_and_limits_on_random_commands),
        cmocka_unit_test(test_ackermann_no_slip_and_limits_on_random_commands),
        cmocka_unit_test(test_generic_ackermann_no_slip_and_limits_on_random_commands),
        cmocka_unit_test(test_point_turn_no_slip_and_limits_on_random_commands),
        cmocka_unit_test(test_generic_point_turn_no_slip_and_limits_on_random_commands),
        cmocka_unit_test(test_crab_no_slip_and_limits_on_random_commands),
        cmocka_unit_test(test_ackermann_is_continuous_as_heading_goes_to_zero_from_both_sides),
        cmocka_unit_test(test_stop_holds_the_given_steering_with_zero_rates),
        cmocka_unit_test(test_zero_speed_still_steers_to_the_manoeuvre_angles),
        cmocka_unit_test(test_wheel_on_the_icr_only_pivots),
        cmocka_unit_test(test_geometry_init_places_wheels_in_fl_fr_ml_mr_rl_rr_order),
        cmocka_unit_test(test_twist_helpers_build_rotation_and_translation_shapes),
        cmocka_unit_test(test_twist_helpers_reject_null_and_non_finite_inputs),
        cmocka_unit_test(test_geometry_and_ik_solve_reject_null_float_pointers),
        cmocka_unit_test(test_ik_solve_clamps_wheel_rate_uniformly),
        cmocka_unit_test(test_geometry_init_rejects_null_nan_and_non_positive_dimensions),
        cmocka_unit_test(test_rover_validate_rejects_each_bad_field),
        cmocka_unit_test(test_ik_manoeuvre_rejects_bad_input_and_leaves_output_untouched),
        cmocka_unit_test(test_ik_solve_rejects_bad_input),
        cmocka_unit_test(test_crab_reverse_refused_when_forward_only),
        cmocka_unit_test(test_status_names_cover_every_code),
        cmocka_unit_test(test_rover_outside_its_physical_ranges_is_rejected),
        cmocka_unit_test(test_ik_solve_rejects_shape_or_scale_out_of_range),
        cmocka_unit_test(test_manoeuvre_end_beyond_its_range_is_rejected),
        cmocka_unit_test(test_generic_ackermann_icr_on_the_control_point_is_rejected),
        cmocka_unit_test(test_fields_a_kind_does_not_read_are_zero_in_the_effective_command),
        cmocka_unit_test(test_huge_commands_clamp_to_the_limit_with_their_warning),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
