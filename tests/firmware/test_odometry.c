/*
 * test_odometry.c — least-squares body velocity from wheel telemetry: it
 * inverts the IK on random manoeuvres of both rovers, with any usable wheel
 * subset, is a true least-squares minimum on noisy data, and rejects bad input.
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
#include "odometry.h"

/* loco_geometry_init on four values (its dimensions go through a struct). */
static loco_status_t geom_init(loco_geometry_t *g, float track, float front, float rear, float radius)
{
    const loco_geometry_dims_t d = { track, front, rear, radius };
    return loco_geometry_init(g, &d);
}

#define DEG          (M_PI / 180.0)
#define RANDOM_CASES 1000

#define assert_near(a, b, tol) \
    assert_near_impl((double)(a), (double)(b), (double)(tol), #a, __FILE__, __LINE__)
static void assert_near_impl(double a, double b, double tol, const char *expr, const char *file, int line)
{
    if (!(fabs(a - b) <= tol)) {
        print_error("%s = %.9g, expected %.9g (tol %.3g)\n", expr, a, b, tol);
        _fail(file, line);
    }
}

static uint64_t rng_state;
static double rng_uniform(double lo, double hi)
{
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return lo + (hi - lo) * ((double)(z >> 11) / 9007199254740992.0);
}

static loco_rover_t make_rover(int exomars)
{
    loco_rover_t r;
    memset(&r, 0, sizeof r);
    if (exomars) {
        assert_int_equal(geom_init(&r.geometry, 1.44f, 0.65f, 0.805f, 0.1425f), LOCO_OK);
        r.speed_ref = LOCO_SPEED_AT_CM;
    } else {
        assert_int_equal(geom_init(&r.geometry, 1.20f, 0.70f, 0.70f, 0.125f), LOCO_OK);
        r.speed_ref = LOCO_SPEED_AT_VIRTUAL_WHEEL;
    }
    r.limits.max_heading_rad = (float)(35.0 * DEG);
    r.limits.max_speed_mps = 0.10f;
    r.limits.max_crab_angle_rad = (float)(60.0 * DEG);
    r.limits.max_crab_speed_mps = 0.05f;
    r.limits.max_yaw_rate_radps = (float)(5.0 * DEG);
    r.limits.max_steer_rad = (float)(90.0 * DEG);
    r.limits.max_wheel_rate_radps = 2.0f;
    return r;
}

/* A random valid manoeuvre of any moving kind. */
static loco_manoeuvre_t random_manoeuvre(const loco_rover_t *rv)
{
    const loco_geometry_t *g = &rv->geometry;
    const double hw = 0.5 * g->track_m;
    loco_manoeuvre_t m;
    memset(&m, 0, sizeof m);
    const int kind = (int)rng_uniform(1.0, 7.0); /* STRAIGHT .. CRAB */
    m.kind = (loco_manoeuvre_kind_t)kind;
    m.speed_mps = (float)rng_uniform(-0.1, 0.1);
    m.heading_rad = (float)rng_uniform(-0.6, 0.6);
    m.crab_angle_rad = (float)rng_uniform(-1.0, 1.0);
    m.yaw_rate_radps = (float)rng_uniform(-0.08, 0.08);
    if (m.kind == LOCO_MAN_GENERIC_ACKERMANN) {
        m.icr_x_m = (float)rng_uniform(-2.0, 2.0);
        m.icr_y_m = (float)((rng_uniform(0, 1) < 0.5 ? -1.0 : 1.0) * (hw + rng_uniform(0.05, 20.0)));
        m.control_x_m = (float)rng_uniform(-g->rear_m, g->front_m);
        m.control_y_m = (float)rng_uniform(-hw, hw);
    } else if (m.kind == LOCO_MAN_GENERIC_POINT_TURN) {
        m.icr_x_m = (float)rng_uniform(-g->rear_m, g->front_m);
        m.icr_y_m = (float)rng_uniform(-hw, hw);
    }
    return m;
}

static void test_odometry_recovers_the_commanded_twist_from_ik_outputs(void **state)
{
    (void)state;
    for (int rk = 0; rk < 2; rk++) {
        const loco_rover_t rv = make_rover(rk);
        rng_state = 1000 + (uint64_t)rk;
        double worst = 0.0;
        for (int k = 0; k < RANDOM_CASES; k++) {
            const loco_manoeuvre_t m = random_manoeuvre(&rv);
            loco_ik_result_t r;
            assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
            loco_odometry_t o;
            assert_int_equal(loco_odometry_estimate(&rv.geometry, &r.wheels, LOCO_ALL_WHEELS_MASK, &o),
                             LOCO_OK);
            assert_near(o.twist.vx_mps, r.twist.vx_mps, 1e-6);
            assert_near(o.twist.vy_mps, r.twist.vy_mps, 1e-6);
            assert_near(o.twist.yaw_rate_radps, r.twist.yaw_rate_radps, 1e-6);
            assert_true(o.residual_rms_mps < 1e-6f);
            assert_int_equal(o.wheels_used, 6);
            worst = fmax(worst, fabs((double)o.twist.yaw_rate_radps - (double)r.twist.yaw_rate_radps));
        }
        print_message("worst yaw rate error %.3g rad/s\n", worst);
    }
}

static void test_odometry_recovers_the_twist_from_any_two_or_more_wheels(void **state)
{
    (void)state;
    const loco_rover_t rv = make_rover(1);
    rng_state = 77;
    for (int k = 0; k < RANDOM_CASES; k++) {
        const loco_manoeuvre_t m = random_manoeuvre(&rv);
        loco_ik_result_t r;
        assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
        uint8_t mask;
        int n;
        do {
            mask = (uint8_t)rng_uniform(0.0, 64.0);
            n = __builtin_popcount(mask);
        } while (n < 2);
        /* wheels outside the mask may hold garbage, even NaN */
        loco_wheels_t w = r.wheels;
        for (unsigned i = 0; i < 6; i++) {
            if (!(mask & (1U << i))) {
                w.rate_radps[i] = NAN;
                w.steer_rad[i] = 1e9f;
            }
        }
        loco_odometry_t o;
        assert_int_equal(loco_odometry_estimate(&rv.geometry, &w, mask, &o), LOCO_OK);
        assert_int_equal(o.wheels_used, n);
        assert_near(o.twist.vx_mps, r.twist.vx_mps, 1e-6);
        assert_near(o.twist.vy_mps, r.twist.vy_mps, 1e-6);
        assert_near(o.twist.yaw_rate_radps, r.twist.yaw_rate_radps, 1e-5);
    }
}

/* Sum of squared velocity misfits of a candidate twist, in double. */
static double misfit(const loco_geometry_t *g, const loco_wheels_t *w, double vx, double vy, double om)
{
    double s = 0.0;
    for (unsigned i = 0; i < 6; i++) {
        const double sp = (double)w->rate_radps[i] * g->wheel_radius_m;
        const double ex = sp * cos(w->steer_rad[i]) - (vx - om * g->y_m[i]);
        const double ey = sp * sin(w->steer_rad[i]) - (vy + om * g->x_m[i]);
        s += ex * ex + ey * ey;
    }
    return s;
}

static void test_odometry_is_the_least_squares_minimum_on_slipping_wheels(void **state)
{
    (void)state;
    const loco_rover_t rv = make_rover(1);
    rng_state = 4242;
    for (int k = 0; k < 200; k++) {
        const loco_manoeuvre_t m = random_manoeuvre(&rv);
        loco_ik_result_t r;
        assert_int_equal(loco_ik_manoeuvre(&rv, &m, NULL, &r), LOCO_OK);
        loco_wheels_t w = r.wheels;
        for (unsigned i = 0; i < 6; i++) {
            w.steer_rad[i] += (float)rng_uniform(-0.1, 0.1);
            w.rate_radps[i] += (float)rng_uniform(-0.1, 0.1);
        }
        loco_odometry_t o;
        assert_int_equal(loco_odometry_estimate(&rv.geometry, &w, LOCO_ALL_WHEELS_MASK, &o), LOCO_OK);
        const double best = misfit(&rv.geometry, &w, o.twist.vx_mps, o.twist.vy_mps, o.twist.yaw_rate_radps);
        assert_near(o.residual_rms_mps, sqrt(best / 6.0), 1e-6);
        assert_true(o.residual_rms_mps > 0.0f);
        /* any step away in any coordinate is no better */
        const double d = 1e-3;
        const double steps[6][3] = { { d, 0, 0 },  { -d, 0, 0 }, { 0, d, 0 },
                                     { 0, -d, 0 }, { 0, 0, d },  { 0, 0, -d } };
        for (unsigned s = 0; s < 6; s++) {
            const double other = misfit(&rv.geometry, &w, o.twist.vx_mps + steps[s][0],
                                        o.twist.vy_mps + steps[s][1], o.twist.yaw_rate_radps + steps[s][2]);
            assert_true(other >= best - 1e-12);
        }
    }
}

static void test_odometry_rejects_bad_input_and_leaves_output_untouched(void **state)
{
    (void)state;
    const loco_rover_t rv = make_rover(0);
    loco_wheels_t w;
    memset(&w, 0, sizeof w);
    loco_odometry_t o;
    memset(&o, 0x77, sizeof o);
    loco_odometry_t before;
    memcpy(&before, &o, sizeof o);

    assert_int_equal(loco_odometry_estimate(NULL, &w, 0x3F, &o), LOCO_ERR_NULL);
    assert_int_equal(loco_odometry_estimate(&rv.geometry, NULL, 0x3F, &o), LOCO_ERR_NULL);
    assert_int_equal(loco_odometry_estimate(&rv.geometry, &w, 0x3F, NULL), LOCO_ERR_NULL);

    loco_geometry_t g = rv.geometry;
    g.wheel_radius_m = 0.0f;
    assert_int_equal(loco_odometry_estimate(&g, &w, 0x3F, &o), LOCO_ERR_BAD_GEOMETRY);
    g = rv.geometry;
    g.wheel_radius_m = NAN;
    assert_int_equal(loco_odometry_estimate(&g, &w, 0x3F, &o), LOCO_ERR_BAD_GEOMETRY);
    g = rv.geometry;
    g.x_m[2] = INFINITY;
    assert_int_equal(loco_odometry_estimate(&g, &w, 0x3F, &o), LOCO_ERR_BAD_GEOMETRY);

    loco_wheels_t bad = w;
    bad.rate_radps[4] = NAN;
    assert_int_equal(loco_odometry_estimate(&rv.geometry, &bad, 0x3F, &o), LOCO_ERR_NOT_FINITE);
    bad = w;
    bad.steer_rad[1] = -INFINITY;
    assert_int_equal(loco_odometry_estimate(&rv.geometry, &bad, 0x3F, &o), LOCO_ERR_NOT_FINITE);

    /* fewer than two wheels, or wheels that coincide */
    assert_int_equal(loco_odometry_estimate(&rv.geometry, &w, 0x00, &o), LOCO_ERR_DEGENERATE);
    assert_int_equal(loco_odometry_estimate(&rv.geometry, &w, 0x04, &o), LOCO_ERR_DEGENERATE);
    assert_int_equal(loco_odometry_estimate(&rv.geometry, &w, 0xC0, &o),
                     LOCO_ERR_DEGENERATE); /* bits 6,7 ignored */
    g = rv.geometry;
    g.x_m[1] = g.x_m[0];
    g.y_m[1] = g.y_m[0];
    assert_int_equal(loco_odometry_estimate(&g, &w, 0x03, &o), LOCO_ERR_DEGENERATE);

    assert_memory_equal(&o, &before, sizeof o);
}

/* issue 19 (make prove): a geometry or a wheel rate outside its physical
 * range is rejected, so that the fit's products and sums stay finite. */
static void test_odometry_rejects_geometry_and_rates_out_of_range(void **state)
{
    (void)state;
    const loco_rover_t rv = make_rover(0);
    loco_wheels_t w;
    memset(&w, 0, sizeof w);
    loco_odometry_t o;
    loco_geometry_t g = rv.geometry;
    g.wheel_radius_m = 20.0f;
    assert_int_equal(loco_odometry_estimate(&g, &w, 0x3F, &o), LOCO_ERR_BAD_GEOMETRY);
    g = rv.geometry;
    g.y_m[3] = 3.0e38f;
    assert_int_equal(loco_odometry_estimate(&g, &w, 0x3F, &o), LOCO_ERR_BAD_GEOMETRY);
    loco_wheels_t fast = w;
    fast.rate_radps[2] = 2.0e4f;
    assert_int_equal(loco_odometry_estimate(&rv.geometry, &fast, 0x3F, &o), LOCO_ERR_BAD_TELEMETRY);
    /* an unused wheel is not looked at */
    assert_int_equal(loco_odometry_estimate(&rv.geometry, &fast, 0x3B, &o), LOCO_OK);
    fast.rate_radps[2] = -LOCO_MAX_MEAS_RATE_RADPS;
    assert_int_equal(loco_odometry_estimate(&rv.geometry, &fast, 0x3F, &o), LOCO_OK);
    assert_true(isfinite(o.twist.vx_mps) && isfinite(o.twist.yaw_rate_radps) && isfinite(o.residual_rms_mps));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_odometry_recovers_the_commanded_twist_from_ik_outputs),
        cmocka_unit_test(test_odometry_recovers_the_twist_from_any_two_or_more_wheels),
        cmocka_unit_test(test_odometry_is_the_least_squares_minimum_on_slipping_wheels),
        cmocka_unit_test(test_odometry_rejects_bad_input_and_leaves_output_untouched),
        cmocka_unit_test(test_odometry_rejects_geometry_and_rates_out_of_range),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
