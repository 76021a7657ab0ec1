/* test_planner.c - online trapezoidal planner and the closed-form profile. */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "planner.h"

/* planner_rest_to_rest on four values (its arguments go through a struct). */
static bool rtr_of(float h, float rate, float accel, float lambda, planner_rtr_t *out)
{
    const planner_rtr_args_t a = { h, rate, accel, lambda };
    return planner_rest_to_rest(&a, out);
}

#define DT 1.0e-3f
/* Float tolerances: the limits are enforced by construction, these only
 * absorb the rounding of the comparisons themselves. */
#define REL_TOL      1.0e-5f
#define POS_TOL      1.0e-6f
#define RANDOM_MOVES 1200

static uint32_t rng_state;

static uint32_t rnd(void)
{
    uint32_t x = rng_state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    rng_state = x;
    return x;
}

static float rnd_uniform(float lo, float hi)
{
    return lo + (hi - lo) * ((float)(rnd() & 0xFFFFFFu) / (float)0x1000000u);
}

/* Steps and checks the limits; returns the number of steps until done. */
typedef struct {
    float prev_rate;
    float rate_max;
    float accel_max;
    uint32_t violations;
} limit_check_t;

static void check_step(limit_check_t *c, const planner_t *pl)
{
    float v = planner_rate_radps(pl);
    if (fabsf(v) > c->rate_max * (1.0f + REL_TOL)) {
        print_message("rate %.9g > %.9g\n", v, c->rate_max);
        c->violations++;
    }
    /* The rate is a float near 1 rad/s: its own rounding (a few ulps) is a
     * visible fraction of one acceleration step, so it is allowed for. */
    float ulps = 4.0f * FLT_EPSILON * fmaxf(fabsf(v), fabsf(c->prev_rate));
    if (fabsf(v - c->prev_rate) > (c->accel_max * DT * (1.0f + REL_TOL)) + ulps) {
        print_message("accel: %.9g -> %.9g (dv %.9g), rem %.9g\n", c->prev_rate, v, c->accel_max * DT,
                      pl->remaining_rad);
        c->violations++;
    }
    c->prev_rate = v;
}

static void test_planner_closed_form_reproduces_reference_example(void **s)
{
    (void)s;
    planner_rtr_t r;
    assert_true(rtr_of((float)(M_PI / 3.0), 0.4f, 0.0f, 1.0f / 3.0f, &r));
    /* docs/reference.md §4: T = 3.927 s, accel 0.3056 rad/s^2. */
    assert_float_equal(r.duration_s, 3.927f, 0.0005f);
    assert_float_equal(r.accel_radps2, 0.3056f, 0.00005f);
    assert_float_equal(r.peak_rate_radps, 0.4f, 1e-6f);
    assert_float_equal(r.accel_time_s, r.duration_s / 3.0f, 1e-6f);
}

static void test_planner_closed_form_takes_the_more_limiting_constraint(void **s)
{
    (void)s;
    rng_state = 7u;
    for (int i = 0; i < 200; i++) {
        float h = rnd_uniform(-2.0f, 2.0f);
        float v = rnd_uniform(0.05f, 1.0f);
        float a = rnd_uniform(0.05f, 2.0f);
        float lam = rnd_uniform(0.05f, 0.5f);
        planner_rtr_t r;
        assert_true(rtr_of(h, v, a, lam, &r));
        float t_v = fabsf(h) / (1.0f - lam) / v;
        float t_a = sqrtf(fabsf(h) / (lam * (1.0f - lam)) / a);
        assert_float_equal(r.duration_s, fmaxf(t_v, t_a), 1e-5f * fmaxf(t_v, t_a));
        assert_true(r.peak_rate_radps <= v * (1.0f + REL_TOL));
        assert_true(r.accel_radps2 <= a * (1.0f + REL_TOL));
        /* Area under the trapezoid is the displacement. */
        float area = r.peak_rate_radps * (r.duration_s - r.accel_time_s);
        assert_float_equal(area, fabsf(h), 1e-4f);
    }
}

/* The arguments come through a struct: NULL args is false with *out zeroed,
 * NULL out is false; every non-finite pattern in any member is refused. */
static void test_planner_closed_form_rejects_null_and_non_finite_through_the_struct(void **state)
{
    (void)state;
    planner_rtr_t r = { 1.0f, 1.0f, 1.0f, 1.0f };
    assert_false(planner_rest_to_rest(NULL, &r));
    assert_true(r.duration_s == 0.0f && r.accel_radps2 == 0.0f && r.peak_rate_radps == 0.0f &&
                r.accel_time_s == 0.0f);
    const planner_rtr_args_t good = { 1.0f, 0.4f, 0.3f, 0.3f };
    assert_false(planner_rest_to_rest(&good, NULL));
    assert_true(planner_rest_to_rest(&good, &r));
    const float bad[3] = { NAN, INFINITY, -INFINITY };
    for (unsigned m = 0; m < 4; m++) {
        for (unsigned k = 0; k < 3; k++) {
            planner_rtr_args_t a = good;
            float *f[4] = { &a.h_rad, &a.rate_max_radps, &a.accel_max_radps2, &a.lambda };
            *f[m] = bad[k];
            r.duration_s = 1.0f;
            assert_false(planner_rest_to_rest(&a, &r));
            assert_true(r.duration_s == 0.0f);
        }
    }
}

static void test_planner_closed_form_zero_length_and_bad_arguments(void **s)
{
    (void)s;
    planner_rtr_t r;
    assert_true(rtr_of(0.0f, 0.4f, 0.3f, 0.3f, &r));
    assert_true(r.duration_s == 0.0f && r.accel_radps2 == 0.0f && r.peak_rate_radps == 0.0f);
    assert_false(rtr_of(1.0f, 0.4f, 0.0f, 0.0f, &r));
    assert_false(rtr_of(1.0f, 0.4f, 0.0f, 0.6f, &r));
    assert_false(rtr_of(1.0f, 0.0f, 0.0f, 0.3f, &r));
    assert_false(rtr_of(NAN, 0.4f, 0.0f, 0.3f, &r));
    assert_false(rtr_of(1.0f, INFINITY, 0.0f, 0.3f, &r));
    assert_true(r.duration_s == 0.0f);
}

/* The closed form's domain (planner.h): a subnormal displacement made T^2
 * underflow to 0 and the acceleration infinite; it is now no move. Arguments
 * outside the domain are refused. */
static void test_planner_closed_form_tiny_move_is_no_move_and_huge_arguments_are_refused(void **s)
{
    (void)s;
    planner_rtr_t r;
    assert_true(rtr_of(1.0e-40f, 0.4f, 0.0f, 0.3f, &r));
    assert_true(r.duration_s == 0.0f && r.accel_radps2 == 0.0f && r.peak_rate_radps == 0.0f);
    assert_true(rtr_of(-1.0e-7f, 0.4f, 0.3f, 0.3f, &r));
    assert_true(r.duration_s == 0.0f && r.accel_radps2 == 0.0f);
    assert_true(rtr_of(2.0e-6f, 1.0e4f, 0.0f, 0.5f, &r));
    assert_true(isfinite(r.accel_radps2) && r.accel_radps2 > 0.0f);
    assert_false(rtr_of(1.0e30f, 0.4f, 0.0f, 0.3f, &r));
    assert_false(rtr_of(1.0f, 1.0e-30f, 0.0f, 0.3f, &r));
    assert_false(rtr_of(1.0f, 1.0e30f, 0.0f, 0.3f, &r));
    assert_false(rtr_of(1.0f, 0.4f, 1.0e-30f, 0.3f, &r));
    assert_false(rtr_of(1.0f, 0.4f, 1.0e30f, 0.3f, &r));
    assert_false(rtr_of(1.0f, 0.4f, -INFINITY, 0.3f, &r));
    assert_false(rtr_of(1.0f, 0.4f, 0.0f, 1.0e-30f, &r));
    assert_false(rtr_of(1.0f, 0.4f, 0.0f, NAN, &r));
    assert_true(r.duration_s == 0.0f);
}

static void test_planner_online_reproduces_closed_form_duration_within_half_percent(void **s)
{
    (void)s;
    planner_rtr_t r;
    const float h = (float)(M_PI / 3.0);
    assert_true(rtr_of(h, 0.4f, 0.0f, 1.0f / 3.0f, &r));
    planner_t pl;
    assert_true(planner_init(&pl, DT, 0.4f, r.accel_radps2));
    assert_true(planner_set_position_target(&pl, h, 0.0f, 0.4f, r.accel_radps2));
    limit_check_t c = { 0.0f, 0.4f, r.accel_radps2, 0u };
    uint32_t n = 0u;
    float peak = 0.0f;
    while (!planner_done(&pl) && n < 100000u) {
        planner_step(&pl);
        check_step(&c, &pl);
        peak = fmaxf(peak, planner_rate_radps(&pl));
        n++;
    }
    float t = (float)n * DT;
    print_message("online planner: T = %.4f s (closed form %.4f s, %.3f %%), peak %.4f rad/s\n", t,
                  r.duration_s, 100.0f * (t - r.duration_s) / r.duration_s, peak);
    assert_true(fabsf(t - r.duration_s) <= 0.005f * r.duration_s);
    assert_float_equal(peak, 0.4f, 1e-6f);
    assert_int_equal(c.violations, 0);
    assert_true(planner_pos_rad(&pl) == h);
    assert_true(planner_rate_radps(&pl) == 0.0f);
}

static void test_planner_never_exceeds_limits_and_ends_on_target_on_random_moves(void **s)
{
    (void)s;
    rng_state = 0x1234567u;
    uint32_t retargets = 0u, infeasible = 0u;
    for (int i = 0; i < RANDOM_MOVES; i++) {
        float v_max = rnd_uniform(0.05f, 1.0f);
        float a_max = rnd_uniform(0.05f, 2.0f);
        float x0 = rnd_uniform(-1.7f, 1.7f);
        planner_t pl;
        assert_true(planner_init(&pl, DT, v_max, a_max));
        assert_true(planner_reset(&pl, x0, 0.0f));
        float target = rnd_uniform(-1.7f, 1.7f);
        assert_true(planner_set_position_target(&pl, target, x0, v_max, a_max));
        /* Two out of three moves are re-targeted once in motion. */
        uint32_t retarget_at = ((rnd() % 3u) != 0u) ? (1u + rnd() % 3000u) : UINT32_MAX;
        limit_check_t c = { 0.0f, v_max, a_max, 0u };
        /* Overshoot bookkeeping for the leg after the last (re-)target. */
        float side = (target >= x0) ? 1.0f : -1.0f;
        float allowed_beyond = 0.0f;
        float worst_beyond = 0.0f;
        uint32_t n = 0u;
        while (!planner_done(&pl) && n < 200000u) {
            if (n == retarget_at) {
                float x = planner_pos_rad(&pl);
                target = rnd_uniform(-1.7f, 1.7f);
                assert_true(planner_set_position_target(&pl, target, x, v_max, a_max));
                side = (target >= x) ? 1.0f : -1.0f;
                float u = side * planner_rate_radps(&pl);
                float d = fabsf(target - x);
                float brake = planner_braking_distance_rad(u, a_max, DT);
                allowed_beyond = (u > 0.0f && brake > d) ? (brake - d) : 0.0f;
                infeasible += (allowed_beyond > 0.0f) ? 1u : 0u;
                worst_beyond = 0.0f;
                retargets++;
            }
            planner_step(&pl);
            check_step(&c, &pl);
            float beyond = side * (planner_pos_rad(&pl) - target);
            worst_beyond = fmaxf(worst_beyond, beyond);
            n++;
        }
        assert_true(planner_done(&pl));
        assert_int_equal(c.violations, 0);
        assert_true(planner_pos_rad(&pl) == target);
        assert_true(planner_rate_radps(&pl) == 0.0f);
        if (!(worst_beyond <= allowed_beyond + POS_TOL)) {
            print_message("move %d: %.9g rad beyond the target, %.9g allowed\n", i, worst_beyond,
                          allowed_beyond);
        }
        assert_true(worst_beyond <= allowed_beyond + POS_TOL);
    }
    print_message("random moves: %d, re-targeted in motion: %u, of which too close to "
                  "stop for: %u\n",
                  RANDOM_MOVES, retargets, infeasible);
    assert_true(retargets > 500u);
    assert_true(infeasible > 10u);
}

static void test_planner_zero_length_move_is_done_after_one_step(void **s)
{
    (void)s;
    planner_t pl;
    assert_true(planner_init(&pl, DT, 0.4f, 0.3f));
    assert_true(planner_reset(&pl, 0.25f, 0.0f));
    assert_true(planner_set_position_target(&pl, 0.25f, 0.25f, 0.4f, 0.3f));
    planner_step(&pl);
    assert_true(planner_done(&pl));
    assert_true(planner_pos_rad(&pl) == 0.25f);
    assert_true(planner_rate_radps(&pl) == 0.0f);
}

static void test_planner_move_shorter_than_one_step_lands_on_target_at_once(void **s)
{
    (void)s;
    const float a = 0.3f;
    planner_t pl;
    assert_true(planner_init(&pl, DT, 0.4f, a));
    const float d = 0.4f * a * DT * DT;
    assert_true(planner_set_position_target(&pl, -d, 0.0f, 0.4f, a));
    planner_step(&pl);
    assert_true(planner_pos_rad(&pl) == -d);
    assert_true(fabsf(planner_rate_radps(&pl)) <= a * DT);
    planner_step(&pl);
    assert_true(planner_done(&pl));
    assert_true(planner_rate_radps(&pl) == 0.0f);
}

static void test_planner_tiny_moves_of_a_few_steps_end_on_target_within_limits(void **s)
{
    (void)s;
    const float a = 0.3f, v = 0.4f;
    for (int k = 1; k < 400; k++) {
        float d = 0.137f * (float)k * a * DT * DT;
        planner_t pl;
        assert_true(planner_init(&pl, DT, v, a));
        assert_true(planner_set_position_target(&pl, d, 0.0f, v, a));
        limit_check_t c = { 0.0f, v, a, 0u };
        float prev = 0.0f;
        uint32_t n = 0u;
        while (!planner_done(&pl) && n < 1000u) {
            planner_step(&pl);
            check_step(&c, &pl);
            assert_true(planner_pos_rad(&pl) >= prev);
            assert_true(planner_pos_rad(&pl) <= d);
            prev = planner_pos_rad(&pl);
            n++;
        }
        assert_true(planner_done(&pl));
        assert_int_equal(c.violations, 0);
        assert_true(planner_pos_rad(&pl) == d);
    }
}

static void test_planner_target_behind_while_moving_brakes_then_reverses(void **s)
{
    (void)s;
    const float a = 0.5f, v = 0.4f;
    planner_t pl;
    assert_true(planner_init(&pl, DT, v, a));
    assert_true(planner_set_position_target(&pl, 1.0f, 0.0f, v, a));
    for (int k = 0; k < 1500; k++) {
        planner_step(&pl);
    }
    assert_float_equal(planner_rate_radps(&pl), v, 1e-6f);
    float x_turn = planner_pos_rad(&pl);
    assert_true(planner_set_position_target(&pl, 0.2f, x_turn, v, a));
    limit_check_t c = { planner_rate_radps(&pl), v, a, 0u };
    float prev_rate = planner_rate_radps(&pl);
    bool reversed = false;
    float x_max = x_turn;
    uint32_t n = 0u;
    while (!planner_done(&pl) && n < 20000u) {
        planner_step(&pl);
        check_step(&c, &pl);
        float r = planner_rate_radps(&pl);
        if (!reversed) {
            assert_true(r <= prev_rate); /* braking only until it turns */
            reversed = r < 0.0f;
        }
        x_max = fmaxf(x_max, planner_pos_rad(&pl));
        prev_rate = r;
        n++;
    }
    assert_true(reversed);
    assert_int_equal(c.violations, 0);
    assert_true(planner_pos_rad(&pl) == 0.2f);
    /* Braking from 0.4 rad/s at 0.5 rad/s^2 takes about v^2/2a = 0.16 rad. */
    assert_float_equal(x_max - x_turn, planner_braking_distance_rad(v, a, DT), 1e-3f);
    assert_true(planner_pos_rad(&pl) >= 0.2f - POS_TOL);
}

static void test_planner_rate_mode_ramps_at_accel_limit_and_reverses(void **s)
{
    (void)s;
    const float a = 0.5f;
    planner_t pl;
    assert_true(planner_init(&pl, DT, 1.0f, a));
    assert_true(planner_set_rate_target(&pl, 0.24f, 1.0f, a));
    uint32_t n = 0u;
    float prev = 0.0f;
    while (!planner_done(&pl) && n < 10000u) {
        planner_step(&pl);
        float r = planner_rate_radps(&pl);
        assert_true(r - prev <= a * DT * (1.0f + REL_TOL));
        assert_true(r - prev > 0.0f);
        prev = r;
        n++;
    }
    assert_true(planner_rate_radps(&pl) == 0.24f);
    /* 480 steps of a*dt; float rounding of the running sum may need one more. */
    uint32_t n_ideal = (uint32_t)lroundf(0.24f / (a * DT));
    assert_in_range(n, n_ideal, n_ideal + 1u);
    assert_true(planner_set_rate_target(&pl, -0.24f, 1.0f, a));
    n = 0u;
    while (!planner_done(&pl) && n < 10000u) {
        planner_step(&pl);
        n++;
    }
    assert_true(planner_rate_radps(&pl) == -0.24f);
    n_ideal = (uint32_t)lroundf(0.48f / (a * DT));
    assert_in_range(n, n_ideal, n_ideal + 1u);
}

static void test_planner_rate_target_is_clamped_to_the_rate_limit(void **s)
{
    (void)s;
    planner_t pl;
    assert_true(planner_init(&pl, DT, 1.0f, 2.0f));
    assert_true(planner_set_rate_target(&pl, -5.0f, 0.3f, 2.0f));
    for (int k = 0; k < 1000; k++) {
        planner_step(&pl);
        assert_true(planner_rate_radps(&pl) >= -0.3f);
    }
    assert_true(planner_rate_radps(&pl) == -0.3f);
}

static void test_planner_stop_in_position_mode_brakes_at_decel_and_holds(void **s)
{
    (void)s;
    const float decel = 0.2f;
    planner_t pl;
    assert_true(planner_init(&pl, DT, 0.4f, 1.0f));
    assert_true(planner_set_position_target(&pl, -1.5f, 0.0f, 0.4f, 1.0f));
    for (int k = 0; k < 800; k++) {
        planner_step(&pl);
    }
    float v0 = planner_rate_radps(&pl);
    assert_true(v0 < -0.39f);
    assert_true(planner_stop(&pl, decel));
    float prev = v0;
    uint32_t n = 0u;
    while (!planner_done(&pl) && n < 10000u) {
        planner_step(&pl);
        float r = planner_rate_radps(&pl);
        float dv = r - prev;
        /* Every step but the last brakes by exactly decel*dt. */
        if (r < -decel * DT) {
            assert_float_equal(dv, decel * DT, 1e-6f);
        } else {
            assert_true(dv <= decel * DT * (1.0f + REL_TOL));
        }
        prev = r;
        n++;
    }
    uint32_t n_ideal = (uint32_t)lroundf(-v0 / (decel * DT));
    assert_in_range(n, n_ideal, n_ideal + 1u);
    float held = planner_pos_rad(&pl);
    for (int k = 0; k < 100; k++) {
        planner_step(&pl);
    }
    assert_true(planner_pos_rad(&pl) == held);
    assert_true(planner_rate_radps(&pl) == 0.0f);
}

static void test_planner_stop_in_rate_mode_ramps_rate_to_zero(void **s)
{
    (void)s;
    planner_t pl;
    assert_true(planner_init(&pl, DT, 1.0f, 1.0f));
    assert_true(planner_set_rate_target(&pl, 0.5f, 1.0f, 1.0f));
    for (int k = 0; k < 600; k++) {
        planner_step(&pl);
    }
    assert_true(planner_stop(&pl, 0.25f));
    uint32_t n = 0u;
    while (!planner_done(&pl) && n < 10000u) {
        planner_step(&pl);
        n++;
    }
    assert_true(planner_rate_radps(&pl) == 0.0f);
    assert_int_equal(n, 2000u);
    assert_false(planner_stop(&pl, 0.0f));
    assert_false(planner_stop(&pl, NAN));
}

static void test_planner_lowering_the_rate_limit_in_motion_decelerates_at_accel(void **s)
{
    (void)s;
    const float a = 0.5f;
    planner_t pl;
    assert_true(planner_init(&pl, DT, 0.4f, a));
    assert_true(planner_set_position_target(&pl, 1.5f, 0.0f, 0.4f, a));
    for (int k = 0; k < 1000; k++) {
        planner_step(&pl);
    }
    assert_true(planner_set_position_target(&pl, 1.5f, 0.0f, 0.1f, a));
    float prev = planner_rate_radps(&pl);
    for (int k = 0; k < 1000; k++) {
        planner_step(&pl);
        float r = planner_rate_radps(&pl);
        assert_true(prev - r <= a * DT * (1.0f + REL_TOL));
        prev = r;
    }
    assert_true(planner_rate_radps(&pl) == 0.1f);
}

static void test_planner_rejects_bad_limits_and_non_finite_targets(void **s)
{
    (void)s;
    planner_t pl;
    assert_false(planner_init(&pl, 0.0f, 0.4f, 0.3f));
    assert_true(pl.dt_s > 0.0f && pl.rate_max_radps > 0.0f && pl.accel_max_radps2 > 0.0f);
    assert_false(planner_init(&pl, DT, -1.0f, 0.3f));
    assert_true(planner_init(&pl, DT, 0.4f, 0.3f));
    assert_true(planner_set_position_target(&pl, 0.5f, 0.0f, 0.4f, 0.3f));
    planner_t before = pl;
    assert_false(planner_set_position_target(&pl, NAN, 0.0f, 0.4f, 0.3f));
    assert_false(planner_set_position_target(&pl, 0.1f, INFINITY, 0.4f, 0.3f));
    assert_false(planner_set_position_target(&pl, 0.1f, 0.0f, 0.0f, 0.3f));
    assert_false(planner_set_position_target(&pl, 0.1f, 0.0f, 0.4f, -0.3f));
    assert_false(planner_set_rate_target(&pl, INFINITY, 1.0f, 1.0f));
    assert_false(planner_set_rate_target(&pl, 0.1f, 1.0f, NAN));
    assert_false(planner_reset(&pl, NAN, 0.0f));
    assert_false(planner_reset(&pl, 0.0f, INFINITY));
    assert_memory_equal(&before, &pl, sizeof pl);
}

static void test_planner_braking_distance_matches_brute_force_sum(void **s)
{
    (void)s;
    rng_state = 99u;
    for (int i = 0; i < 300; i++) {
        float v = rnd_uniform(0.0f, 1.0f);
        float a = rnd_uniform(0.05f, 2.0f);
        double sum = 0.0;
        for (int j = 0; j < 100000; j++) {
            double r = (double)v - (double)j * (double)a * (double)DT;
            if (r <= 0.0) {
                break;
            }
            sum += r * (double)DT;
        }
        float d = planner_braking_distance_rad(v, a, DT);
        assert_float_equal(d, (float)sum, 1e-5f * (float)sum + 1e-9f);
    }
    assert_true(planner_braking_distance_rad(-1.0f, 1.0f, DT) == 0.0f);
    assert_true(planner_braking_distance_rad(1.0f, 0.0f, DT) == 0.0f);
    assert_true(planner_braking_distance_rad(NAN, 1.0f, DT) == 0.0f);
}

static void test_planner_target_just_ahead_of_fast_motion_is_passed_and_regained(void **s)
{
    (void)s;
    const float a = 0.3f, v = 0.4f;
    planner_t pl;
    assert_true(planner_init(&pl, DT, v, a));
    assert_true(planner_set_position_target(&pl, 1.0f, 0.0f, v, a));
    for (int k = 0; k < 2000; k++) {
        planner_step(&pl);
    }
    float x = planner_pos_rad(&pl);
    /* Half a step of travel at the acceleration step: far too close to stop. */
    float target = x + 0.5f * a * DT * DT;
    assert_true(planner_set_position_target(&pl, target, x, v, a));
    limit_check_t c = { planner_rate_radps(&pl), v, a, 0u };
    float x_max = x;
    uint32_t n = 0u;
    while (!planner_done(&pl) && n < 20000u) {
        planner_step(&pl);
        check_step(&c, &pl);
        x_max = fmaxf(x_max, planner_pos_rad(&pl));
        n++;
    }
    assert_int_equal(c.violations, 0);
    assert_true(planner_pos_rad(&pl) == target);
    assert_float_equal(x_max - x, planner_braking_distance_rad(v, a, DT) - v * DT, 1e-4f);
}

static void test_planner_very_long_move_at_tiny_acceleration_starts_at_accel_limit(void **s)
{
    (void)s;
    const float a = 1.0e-6f;
    planner_t pl;
    assert_true(planner_init(&pl, DT, 0.4f, a));
    assert_true(planner_set_position_target(&pl, 3.0f, 0.0f, 0.4f, a));
    for (int k = 1; k <= 100; k++) {
        planner_step(&pl);
        assert_float_equal(planner_rate_radps(&pl), (float)k * a * DT, 1e-12f);
    }
}

static void test_planner_switches_from_rate_to_position_mode_from_given_position(void **s)
{
    (void)s;
    planner_t pl;
    assert_true(planner_init(&pl, DT, 0.5f, 0.5f));
    assert_true(planner_set_rate_target(&pl, 0.2f, 0.5f, 0.5f));
    for (int k = 0; k < 1000; k++) {
        planner_step(&pl);
    }
    assert_true(planner_pos_rad(&pl) == 0.0f); /* rate mode keeps no position */
    assert_true(planner_set_position_target(&pl, 2.0f, 1.5f, 0.5f, 0.5f));
    assert_int_equal(pl.mode, PLANNER_MODE_POSITION);
    assert_float_equal(planner_pos_rad(&pl), 1.5f, 1e-6f);
    assert_true(planner_rate_radps(&pl) == 0.2f); /* rate continues */
    uint32_t n = 0u;
    while (!planner_done(&pl) && n < 20000u) {
        planner_step(&pl);
        n++;
    }
    assert_true(planner_pos_rad(&pl) == 2.0f);
}

static void test_planner_reset_clamps_rate_and_holds_position(void **s)
{
    (void)s;
    planner_t pl;
    assert_true(planner_init(&pl, DT, 0.4f, 0.3f));
    assert_true(planner_reset(&pl, 0.7f, 9.0f));
    assert_true(planner_rate_radps(&pl) == 0.4f);
    assert_false(planner_done(&pl));
    assert_true(planner_reset(&pl, 0.7f, 0.0f));
    assert_true(planner_done(&pl));
    planner_step(&pl);
    assert_true(planner_pos_rad(&pl) == 0.7f);
    assert_true(planner_step_travel_rad(&pl) == 0.0f);
    /* Rate mode: reset holds the given rate as its target. */
    assert_true(planner_set_rate_target(&pl, 0.1f, 0.4f, 0.3f));
    assert_true(planner_reset(&pl, 0.0f, -0.2f));
    planner_step(&pl);
    assert_true(planner_rate_radps(&pl) == -0.2f);
    assert_true(planner_done(&pl));
    assert_true(planner_pos_rad(&pl) == 0.0f);
}

static void test_planner_corrupted_mode_falls_back_to_rest(void **s)
{
    (void)s;
    planner_t pl;
    assert_true(planner_init(&pl, DT, 0.4f, 0.3f));
    assert_true(planner_set_position_target(&pl, 1.0f, 0.0f, 0.4f, 0.3f));
    planner_step(&pl);
    pl.mode = (planner_mode_t)7;
    planner_step(&pl);
    assert_int_equal(pl.mode, PLANNER_MODE_POSITION);
    assert_true(planner_done(&pl));
    assert_true(planner_rate_radps(&pl) == 0.0f);
    pl.mode = (planner_mode_t)7;
    assert_true(planner_reset(&pl, 0.3f, 0.0f));
    assert_int_equal(pl.mode, PLANNER_MODE_POSITION);
    pl.mode = (planner_mode_t)7;
    assert_true(planner_stop(&pl, 0.3f));
    assert_int_equal(pl.mode, PLANNER_MODE_POSITION);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_planner_closed_form_reproduces_reference_example),
        cmocka_unit_test(test_planner_closed_form_takes_the_more_limiting_constraint),
        cmocka_unit_test(test_planner_closed_form_zero_length_and_bad_arguments),
        cmocka_unit_test(test_planner_closed_form_rejects_null_and_non_finite_through_the_struct),
        cmocka_unit_test(test_planner_closed_form_tiny_move_is_no_move_and_huge_arguments_are_refused),
        cmocka_unit_test(test_planner_online_reproduces_closed_form_duration_within_half_percent),
        cmocka_unit_test(test_planner_never_exceeds_limits_and_ends_on_target_on_random_moves),
        cmocka_unit_test(test_planner_zero_length_move_is_done_after_one_step),
        cmocka_unit_test(test_planner_move_shorter_than_one_step_lands_on_target_at_once),
        cmocka_unit_test(test_planner_tiny_moves_of_a_few_steps_end_on_target_within_limits),
        cmocka_unit_test(test_planner_target_behind_while_moving_brakes_then_reverses),
        cmocka_unit_test(test_planner_rate_mode_ramps_at_accel_limit_and_reverses),
        cmocka_unit_test(test_planner_rate_target_is_clamped_to_the_rate_limit),
        cmocka_unit_test(test_planner_stop_in_position_mode_brakes_at_decel_and_holds),
        cmocka_unit_test(test_planner_stop_in_rate_mode_ramps_rate_to_zero),
        cmocka_unit_test(test_planner_lowering_the_rate_limit_in_motion_decelerates_at_accel),
        cmocka_unit_test(test_planner_rejects_bad_limits_and_non_finite_targets),
        cmocka_unit_test(test_planner_braking_distance_matches_brute_force_sum),
        cmocka_unit_test(test_planner_target_just_ahead_of_fast_motion_is_passed_and_regained),
        cmocka_unit_test(test_planner_very_long_move_at_tiny_acceleration_starts_at_accel_limit),
        cmocka_unit_test(test_planner_switches_from_rate_to_position_mode_from_given_position),
        cmocka_unit_test(test_planner_reset_clamps_rate_and_holds_position),
        cmocka_unit_test(test_planner_corrupted_mode_falls_back_to_rest),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
