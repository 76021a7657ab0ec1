/*
 * test_slip_monitor.c — the traction-loss monitor (slip_monitor.h): silent
 * without VO samples and at rest, silent on noise alone, fires on true slip
 * after its hold (driving and point-turn forms), estimates the slip it is
 * shown, and refuses bad configuration, odometry and VO samples.
 *
 * The test drives a point rover: its wheel odometry says it moves at the
 * commanded speed; its "true" motion is that speed times (1 - slip); VO
 * samples the true pose at 1 Hz with optional Gaussian noise.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "slip_monitor.h"

/* loco_slip_odometry with the time step as a value (the library takes its address). */
static loco_status_t slip_odo(loco_slip_monitor_t *m, const loco_twist_t *tw, float dt_s)
{
    return loco_slip_odometry(m, tw, &dt_s);
}

#define DT_S  0.05f /* OBC period */
#define VO_HZ 1.0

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
static double gauss(void)
{
    double u[2];
    for (int i = 0; i < 2; i++) {
        uint64_t z = (rng_state += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        z ^= z >> 31;
        u[i] = ((double)(z >> 11) + 1.0) / 9007199254740992.0;
    }
    return sqrt(-2.0 * log(u[0])) * cos(2.0 * M_PI * u[1]);
}

static loco_slip_config_t defaults(void)
{
    const loco_slip_config_t c = { true,
                                   LOCO_SLIP_DEFAULT_THRESHOLD,
                                   LOCO_SLIP_DEFAULT_HOLD_S,
                                   LOCO_SLIP_DEFAULT_WINDOW_S,
                                   LOCO_SLIP_DEFAULT_MIN_DISTANCE_M,
                                   LOCO_SLIP_DEFAULT_MIN_ROTATION_RAD };
    return c;
}

/* The drive: wheel twist (vx, yaw rate), true slip, VO noise; runs for
 * duration_s and returns the time the monitor fired (-1: never). */
typedef struct {
    float vx_mps, yaw_radps, slip;
    double noise_m, noise_rad;
    double heading0_rad;
    int vo; /* 0: no VO samples at all */
    double max_slip_seen;
    int estimates;
} drive_t;

static double run_drive(loco_slip_monitor_t *m, drive_t *d, double duration_s)
{
    double x = 0.0, y = 0.0, yaw = d->heading0_rad, next_vo = 0.0;
    const bool pt = d->yaw_radps != 0.0f;
    for (int k = 0; k * (double)DT_S < duration_s; k++) {
        const double t = k * (double)DT_S;
        const loco_twist_t tw = { d->vx_mps, 0.0f, d->yaw_radps };
        assert_int_equal(slip_odo(m, &tw, DT_S), LOCO_OK);
        const double f = 1.0 - (double)d->slip;
        x += f * d->vx_mps * cos(yaw) * DT_S;
        y += f * d->vx_mps * sin(yaw) * DT_S;
        yaw += f * d->yaw_radps * DT_S;
        if (d->vo && t + 1e-9 >= next_vo) {
            next_vo += 1.0 / VO_HZ;
            const double a = yaw + d->noise_rad * gauss();
            const loco_vo_sample_t s = { (float)t, (float)(x + d->noise_m * gauss()),
                                         (float)(y + d->noise_m * gauss()), (float)atan2(sin(a), cos(a)) };
            bool fired = false;
            assert_int_equal(loco_slip_vo(m, &s, pt, &fired), LOCO_OK);
            if (m->has_estimate) {
                d->estimates++;
                d->max_slip_seen = fmax(d->max_slip_seen, (double)m->slip);
            }
            if (fired) {
                return t;
            }
        }
    }
    return -1.0;
}

static void test_config_is_checked_only_when_enabled(void **state)
{
    (void)state;
    loco_slip_config_t off;
    memset(&off, 0, sizeof off);
    assert_int_equal(loco_slip_config_check(&off), LOCO_OK);
    assert_int_equal(loco_slip_config_check(NULL), LOCO_ERR_NULL);
    const loco_slip_config_t good = defaults();
    assert_int_equal(loco_slip_config_check(&good), LOCO_OK);
    for (int field = 0; field < 5; field++) {
        const float bad[4] = { 0.0f, -1.0f, NAN, INFINITY };
        for (int b = 0; b < 4; b++) {
            loco_slip_config_t c = good;
            float *v[5] = { &c.threshold, &c.hold_s, &c.window_s, &c.min_distance_m, &c.min_rotation_rad };
            if (field == 1 && b == 0) {
                continue; /* a hold of 0 is valid: fire at the first estimate above */
            }
            *v[field] = bad[b];
            assert_int_equal(loco_slip_config_check(&c), LOCO_ERR_BAD_CONFIG);
        }
    }
    loco_slip_config_t big = good;
    big.threshold = 3.0f;
    assert_int_equal(loco_slip_config_check(&big), LOCO_ERR_BAD_CONFIG);
    loco_slip_monitor_t m;
    assert_int_equal(loco_slip_init(&m, &big), LOCO_ERR_BAD_CONFIG);
    assert_false(m.cfg.enabled); /* refused: initialised disabled */
    assert_int_equal(loco_slip_init(NULL, &good), LOCO_ERR_NULL);
    assert_int_equal(loco_slip_init(&m, NULL), LOCO_ERR_NULL);
}

static void test_without_vo_samples_the_monitor_stays_inactive(void **state)
{
    (void)state;
    loco_slip_monitor_t m;
    const loco_slip_config_t c = defaults();
    assert_int_equal(loco_slip_init(&m, &c), LOCO_OK);
    drive_t d = { .vx_mps = 0.03f, .slip = 1.0f, .vo = 0 };
    assert_true(run_drive(&m, &d, 60.0) < 0.0);
    assert_false(m.has_estimate);
    assert_int_equal(d.estimates, 0);
}

static void test_standing_still_gives_no_estimate_and_never_fires(void **state)
{
    (void)state;
    loco_slip_monitor_t m;
    const loco_slip_config_t c = defaults();
    assert_int_equal(loco_slip_init(&m, &c), LOCO_OK);
    rng_state = 11U;
    drive_t d = { .vx_mps = 0.0f, .slip = 0.0f, .noise_m = 0.005, .noise_rad = 0.0035, .vo = 1 };
    assert_true(run_drive(&m, &d, 60.0) < 0.0);
    assert_int_equal(d.estimates, 0);
}

static void test_vo_noise_alone_does_not_fire(void **state)
{
    (void)state;
    rng_state = 7U;
    for (int run = 0; run < 20; run++) {
        loco_slip_monitor_t m;
        const loco_slip_config_t c = defaults();
        assert_int_equal(loco_slip_init(&m, &c), LOCO_OK);
        drive_t d = { .vx_mps = 0.03f,
                      .slip = 0.4f,
                      .noise_m = 0.005,
                      .noise_rad = 0.0035,
                      .heading0_rad = 0.3 * run,
                      .vo = 1 };
        assert_true(run_drive(&m, &d, 120.0) < 0.0);
        assert_true(d.estimates > 100);
        assert_true(d.max_slip_seen < LOCO_SLIP_DEFAULT_THRESHOLD);
    }
}

static void test_true_slip_fires_after_the_hold(void **state)
{
    (void)state;
    loco_slip_monitor_t m;
    const loco_slip_config_t c = defaults();
    assert_int_equal(loco_slip_init(&m, &c), LOCO_OK);
    drive_t d = { .vx_mps = 0.03f, .slip = 0.95f, .heading0_rad = 2.5, .vo = 1 };
    const double t = run_drive(&m, &d, 60.0);
    /* first estimate once the samples span half the window (2 s), then the 3 s hold */
    assert_near(t, 5.0, 0.01);
    assert_near(m.slip, 0.95, 0.01);
    assert_true(m.fired);
    loco_slip_reset(&m);
    assert_false(m.fired);
    assert_int_equal(m.count, 0U);
    assert_true(m.cfg.enabled);
}

static void test_sliding_back_reads_above_one(void **state)
{
    (void)state;
    loco_slip_monitor_t m;
    const loco_slip_config_t c = defaults();
    assert_int_equal(loco_slip_init(&m, &c), LOCO_OK);
    drive_t d = { .vx_mps = 0.03f, .slip = 1.2f, .vo = 1 };
    assert_true(run_drive(&m, &d, 60.0) > 0.0);
    assert_near(m.slip, 1.2, 0.01);
}

static void test_point_turn_form_compares_rotations(void **state)
{
    (void)state;
    loco_slip_monitor_t m;
    const loco_slip_config_t c = defaults();
    assert_int_equal(loco_slip_init(&m, &c), LOCO_OK);
    drive_t ok = { .yaw_radps = 0.087f, .slip = 0.1f, .heading0_rad = 3.0, .vo = 1 }; /* crosses +-pi */
    assert_true(run_drive(&m, &ok, 60.0) < 0.0);
    assert_near(m.slip, 0.1, 0.01);
    loco_slip_reset(&m);
    drive_t stuck = { .yaw_radps = -0.087f, .slip = 0.9f, .vo = 1 };
    assert_true(run_drive(&m, &stuck, 60.0) > 0.0);
    assert_near(m.slip, 0.9, 0.01);
}

static void test_bad_odometry_is_refused_and_changes_nothing(void **state)
{
    (void)state;
    loco_slip_monitor_t m;
    const loco_slip_config_t c = defaults();
    assert_int_equal(loco_slip_init(&m, &c), LOCO_OK);
    const loco_twist_t ok = { 0.1f, 0.0f, 0.0f };
    const loco_twist_t nan_tw = { NAN, 0.0f, 0.0f };
    const loco_twist_t fast = { 0.0f, 11.0f, 0.0f };
    const loco_twist_t spin = { 0.0f, 0.0f, -4.0f };
    const loco_twist_t inf_tw = { 0.0f, 0.0f, INFINITY };
    assert_int_equal(slip_odo(&m, &inf_tw, DT_S), LOCO_ERR_BAD_TELEMETRY);
    assert_int_equal(slip_odo(&m, &ok, NAN), LOCO_ERR_BAD_DT);
    assert_int_equal(loco_slip_odometry(&m, &ok, NULL), LOCO_ERR_NULL);
    assert_int_equal(slip_odo(&m, &nan_tw, DT_S), LOCO_ERR_BAD_TELEMETRY);
    assert_int_equal(slip_odo(&m, &fast, DT_S), LOCO_ERR_BAD_TELEMETRY);
    assert_int_equal(slip_odo(&m, &spin, DT_S), LOCO_ERR_BAD_TELEMETRY);
    assert_int_equal(slip_odo(&m, &ok, 0.0f), LOCO_ERR_BAD_DT);
    assert_int_equal(slip_odo(&m, &ok, 1.5f), LOCO_ERR_BAD_DT);
    assert_int_equal(slip_odo(&m, NULL, DT_S), LOCO_ERR_NULL);
    assert_int_equal(slip_odo(NULL, &ok, DT_S), LOCO_ERR_NULL);
    assert_true(m.odo_x_m == 0.0f && m.odo_y_m == 0.0f && m.odo_yaw_rad == 0.0f);
    loco_slip_reset(NULL); /* no effect, no crash */
}

static void test_far_odometry_is_rebased(void **state)
{
    (void)state;
    loco_slip_monitor_t m;
    const loco_slip_config_t c = defaults();
    assert_int_equal(loco_slip_init(&m, &c), LOCO_OK);
    m.odo_x_m = LOCO_SLIP_MAX_POS_M - 0.01f;
    m.count = 3U;
    const loco_twist_t tw = { 10.0f, 0.0f, 0.0f };
    assert_int_equal(slip_odo(&m, &tw, 1.0f), LOCO_OK);
    assert_true(m.odo_x_m == 0.0f);
    assert_int_equal(m.count, 0U);
}

static void test_bad_vo_samples_are_refused_and_disabled_never_fires(void **state)
{
    (void)state;
    loco_slip_monitor_t m;
    const loco_slip_config_t c = defaults();
    assert_int_equal(loco_slip_init(&m, &c), LOCO_OK);
    bool fired = true;
    const loco_vo_sample_t good = { 1.0f, 0.0f, 0.0f, 0.0f };
    assert_int_equal(loco_slip_vo(&m, &good, false, &fired), LOCO_OK);
    assert_false(fired);
    const loco_vo_sample_t bad[] = { { 1.0f, 0.1f, 0.0f, 0.0f }, /* not after the newest */
                                     { 2.0f, NAN, 0.0f, 0.0f },       { INFINITY, 0.0f, 0.0f, 0.0f },
                                     { 2.0f, 0.0f, -INFINITY, 0.0f }, { 2.0f, 0.0f, 0.0f, NAN },
                                     { 2.0f, 0.0f, 2.0e4f, 0.0f },    { 2.0f, 0.0f, 0.0f, 4.0f },
                                     { -1.0f, 0.0f, 0.0f, 0.0f } };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        assert_int_equal(loco_slip_vo(&m, &bad[i], false, &fired), LOCO_ERR_BAD_TELEMETRY);
        assert_int_equal(m.count, 1U);
    }
    assert_int_equal(loco_slip_vo(NULL, &good, false, &fired), LOCO_ERR_NULL);
    assert_int_equal(loco_slip_vo(&m, NULL, false, &fired), LOCO_ERR_NULL);
    assert_int_equal(loco_slip_vo(&m, &good, false, NULL), LOCO_ERR_NULL);

    loco_slip_config_t off;
    memset(&off, 0, sizeof off);
    assert_int_equal(loco_slip_init(&m, &off), LOCO_OK);
    drive_t d = { .vx_mps = 0.03f, .slip = 1.0f, .vo = 1 };
    assert_true(run_drive(&m, &d, 30.0) < 0.0);
    assert_int_equal(m.count, 0U);
}

static void test_a_short_dip_below_the_threshold_rearms_the_hold(void **state)
{
    (void)state;
    loco_slip_monitor_t m;
    loco_slip_config_t c = defaults();
    c.hold_s = 2.0f;
    c.window_s = 1.5f; /* each estimate spans one VO interval */
    assert_int_equal(loco_slip_init(&m, &c), LOCO_OK);
    const double slip[] = { 0.9, 0.9, 0.2, 0.9, 0.9, 0.9 };
    double x_vo = 0.0;
    bool fired = false;
    const loco_vo_sample_t s0 = { 0.0f, 0.0f, 0.0f, 0.0f };
    assert_int_equal(loco_slip_vo(&m, &s0, false, &fired), LOCO_OK);
    for (int k = 0; k < 6; k++) {
        const loco_twist_t tw = { 0.03f, 0.0f, 0.0f };
        for (int i = 0; i < 20; i++) {
            assert_int_equal(slip_odo(&m, &tw, DT_S), LOCO_OK);
        }
        x_vo += 0.03 * (1.0 - slip[k]);
        const loco_vo_sample_t s = { (float)(k + 1), (float)x_vo, 0.0f, 0.0f };
        assert_int_equal(loco_slip_vo(&m, &s, false, &fired), LOCO_OK);
        assert_true(m.has_estimate);
        assert_near(m.slip, slip[k], 0.01);
        assert_true(fired == (k == 5)); /* the dip at t = 3 s restarted the hold */
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_config_is_checked_only_when_enabled),
        cmocka_unit_test(test_without_vo_samples_the_monitor_stays_inactive),
        cmocka_unit_test(test_standing_still_gives_no_estimate_and_never_fires),
        cmocka_unit_test(test_vo_noise_alone_does_not_fire),
        cmocka_unit_test(test_true_slip_fires_after_the_hold),
        cmocka_unit_test(test_sliding_back_reads_above_one),
        cmocka_unit_test(test_point_turn_form_compares_rotations),
        cmocka_unit_test(test_bad_odometry_is_refused_and_changes_nothing),
        cmocka_unit_test(test_far_odometry_is_rebased),
        cmocka_unit_test(test_bad_vo_samples_are_refused_and_disabled_never_fires),
        cmocka_unit_test(test_a_short_dip_below_the_threshold_rearms_the_hold),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
