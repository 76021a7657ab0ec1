/*
 * test_sequencer.c — the manoeuvre sequencer against a small kinematic
 * actuator model: steer-then-drive, stop ramps then realigns, point turns and
 * crabs end by dead reckoning, rate limits, blending, bad input, and every
 * default: branch (reached by corrupting the state, as a memory fault would).
 *
 * The model: each steering axis slews towards its target at a bounded rate
 * (0.4 rad/s, seed), each drive axis ramps towards its target at a bounded
 * acceleration. The true rotation / distance is integrated here from one
 * wheel's rate, independently of the sequencer's odometry.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "sequencer.h"

/* loco_geometry_init on four values (its dimensions go through a struct). */
static loco_status_t geom_init(loco_geometry_t *g, float track, float front, float rear, float radius)
{
    const loco_geometry_dims_t d = { track, front, rear, radius };
    return loco_geometry_init(g, &d);
}

/* loco_seq_step with the time step as a value (the library takes its address). */
static loco_status_t seq_step_dt(loco_seq_t *seq, float dt_s, const loco_request_t *req,
                                 const loco_wheels_t *tm, loco_seq_output_t *out)
{
    return loco_seq_step(seq, &dt_s, req, tm, out);
}

#define DEG  (M_PI / 180.0)
#define DT_S 0.02f /* 50 Hz OBC */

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
    r.limits.max_yaw_rate_radps = (float)(5.0 * DEG);
    r.limits.max_steer_rad = (float)(90.0 * DEG);
    r.limits.max_wheel_rate_radps = 1.0f;
    r.speed_ref = LOCO_SPEED_AT_VIRTUAL_WHEEL;
    return r;
}

static loco_seq_config_t ivbb_config(void)
{
    loco_seq_config_t c;
    memset(&c, 0, sizeof c);
    c.steer_tolerance_rad = (float)(0.5 * DEG);
    c.max_accel_mps2 = 0.002f;                   /* IVBB: 0.2 cm/s per s */
    c.max_yaw_accel_radps2 = (float)(0.5 * DEG); /* assumption */
    c.max_heading_rate_radps = (float)(0.1 * DEG);
    c.bad_telemetry_limit = 5;
    return c;
}

/* ------------------------------------------------------------ the test rig */

typedef struct {
    loco_seq_t seq;
    loco_rover_t rover;
    loco_seq_config_t cfg;
    loco_request_t req;
    loco_wheels_t meas;
    double steer_rate_radps[LOCO_WHEEL_COUNT];
    double drive_accel_radps2;
    loco_seq_output_t out;
    loco_seq_output_t prev;
    int steps;
    int transitions;
    loco_seq_reason_t reasons[64];
    loco_seq_state_t states[64];
    double true_rotation_rad; /* from the MR wheel: valid for point turns about the origin */
    double true_distance_m;   /* from the FL wheel: valid for translations */
} rig_t;

static void rig_init(rig_t *r)
{
    memset(r, 0, sizeof *r);
    r->rover = ivbb_rover();
    r->cfg = ivbb_config();
    assert_int_equal(loco_seq_init(&r->seq, &r->rover, &r->cfg), LOCO_OK);
    for (unsigned i = 0; i < LOCO_WHEEL_COUNT; i++) {
        r->steer_rate_radps[i] = 0.4;
    }
    r->drive_accel_radps2 = 5.0;
}

static void plant_step(rig_t *r, const loco_wheels_t *cmd, double dt)
{
    for (unsigned i = 0; i < LOCO_WHEEL_COUNT; i++) {
        const double ds = r->steer_rate_radps[i] * dt;
        const double es = (double)cmd->steer_rad[i] - r->meas.steer_rad[i];
        r->meas.steer_rad[i] += (float)(es > ds ? ds : (es < -ds ? -ds : es));
        const double dr = r->drive_accel_radps2 * dt;
        const double er = (double)cmd->rate_radps[i] - r->meas.rate_radps[i];
        r->meas.rate_radps[i] += (float)(er > dr ? dr : (er < -dr ? -dr : er));
    }
    const double wr = r->rover.geometry.wheel_radius_m;
    r->true_rotation_rad +=
        (double)r->meas.rate_radps[LOCO_WHEEL_MR] * wr / (0.5 * r->rover.geometry.track_m) * dt;
    r->true_distance_m += (double)r->meas.rate_radps[LOCO_WHEEL_FL] * wr * dt;
}

static int any_rate(const loco_wheels_t *w)
{
    for (unsigned i = 0; i < LOCO_WHEEL_COUNT; i++) {
        if (w->rate_radps[i] != 0.0f) {
            return 1;
        }
    }
    return 0;
}

static double accel_of(const rig_t *r, loco_manoeuvre_kind_t k)
{
    return (k == LOCO_MAN_POINT_TURN || k == LOCO_MAN_GENERIC_POINT_TURN) ? r->cfg.max_yaw_accel_radps2
                                                                          : r->cfg.max_accel_mps2;
}

/* One OBC step plus the invariants that must hold on every step. */
static void rig_step(rig_t *r)
{
    const loco_wheels_t meas_used = r->meas;
    r->prev = r->out;
    assert_int_equal(seq_step_dt(&r->seq, DT_S, &r->req, &meas_used, &r->out), LOCO_OK);
    const loco_seq_output_t *o = &r->out;
    const loco_seq_output_t *p = &r->prev;
    const double tol = r->cfg.steer_tolerance_rad;

    /* steer first: the first non-zero rate target comes only with every
     * measured angle within tolerance of its target (the target itself may
     * have moved by one heading-rate step in that same step) */
    if (r->steps > 0 && !any_rate(&p->cmd) && any_rate(&o->cmd)) {
        for (unsigned i = 0; i < LOCO_WHEEL_COUNT; i++) {
            assert_true(fabs((double)meas_used.steer_rad[i] - o->cmd.steer_rad[i]) <= tol + 1e-4);
        }
        assert_int_equal(o->state, LOCO_SEQ_MOVE);
    }
    /* no driving outside MOVE and BRAKE */
    if (o->state != LOCO_SEQ_MOVE && o->state != LOCO_SEQ_BRAKE) {
        assert_false(any_rate(&o->cmd));
    }
    /* rate limits on speed and heading (except the FDIR stop: rates 0 at
     * once, the ADEs ramp each drive down at their stop deceleration) */
    if (r->steps > 0 && o->state != LOCO_SEQ_FDIR) {
        /* on the step that ends a manoeuvre the active kind is already STOP */
        const double a = fmax(accel_of(r, o->active_kind), accel_of(r, p->active_kind));
        assert_true(fabs((double)o->applied_scale - p->applied_scale) <= a * DT_S * (1.0 + 1e-4) + 1e-9);
        if (p->state == LOCO_SEQ_MOVE && o->state == LOCO_SEQ_MOVE) {
            assert_true(fabs((double)o->applied_heading_rad - p->applied_heading_rad) <=
                        r->cfg.max_heading_rate_radps * DT_S * (1.0 + 1e-4) + 1e-7); /* + float ulp */
        }
        if (o->state == LOCO_SEQ_BRAKE && p->state == LOCO_SEQ_BRAKE) {
            assert_true(fabs(o->applied_scale) <= fabs(p->applied_scale));
        }
        if ((o->active_kind == LOCO_MAN_STRAIGHT || o->active_kind == LOCO_MAN_CRAB) &&
            o->active_kind == p->active_kind && o->applied_heading_rad == 0.0f &&
            p->applied_heading_rad == 0.0f) {
            for (unsigned i = 0; i < LOCO_WHEEL_COUNT; i++) {
                const double d = fabs((double)o->cmd.rate_radps[i] - p->cmd.rate_radps[i]);
                assert_true(d <=
                            r->cfg.max_accel_mps2 * DT_S / r->rover.geometry.wheel_radius_m * (1.0 + 1e-3) +
                                1e-7);
            }
        }
    }
    /* rover limits */
    for (unsigned i = 0; i < LOCO_WHEEL_COUNT; i++) {
        assert_true(fabs(o->cmd.steer_rad[i]) <= r->rover.limits.max_steer_rad + 1e-6);
        assert_true(fabs(o->cmd.rate_radps[i]) <= r->rover.limits.max_wheel_rate_radps + 1e-6);
    }
    if (o->state_changed && r->transitions < 64) {
        r->reasons[r->transitions] = o->reason;
        r->states[r->transitions] = o->state;
        r->transitions++;
    }
    r->steps++;
    plant_step(r, &o->cmd, DT_S);
}

/* Steps until the state is `target` (after at least one step); returns steps taken. */
static int run_until(rig_t *r, loco_seq_state_t target, int max_steps)
{
    for (int k = 1; k <= max_steps; k++) {
        rig_step(r);
        if (r->out.state == target) {
            return k;
        }
    }
    fail_msg("state %s not reached in %d steps (now %s)", loco_seq_state_name(target), max_steps,
             loco_seq_state_name(r->out.state));
    return -1;
}

static void run_steps(rig_t *r, int n)
{
    for (int k = 0; k < n; k++) {
        rig_step(r);
    }
}

static void send(rig_t *r, loco_manoeuvre_t m)
{
    r->req.id++;
    r->req.manoeuvre = m;
}

static void rig_to_stop(rig_t *r)
{
    run_until(r, LOCO_SEQ_STOP, 1000);
    r->transitions = 0;
}

static void assert_transitions(const rig_t *r, const loco_seq_state_t *states,
                               const loco_seq_reason_t *reasons, int n)
{
    assert_int_equal(r->transitions, n);
    for (int k = 0; k < n; k++) {
        assert_string_equal(loco_seq_state_name(r->states[k]), loco_seq_state_name(states[k]));
        assert_string_equal(loco_seq_reason_name(r->reasons[k]), loco_seq_reason_name(reasons[k]));
    }
}

/* --------------------------------------------------------------- behaviour */

static void test_init_realigns_wheels_before_reporting_stop(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    assert_int_equal(r.seq.state, LOCO_SEQ_INIT);
    assert_int_equal(r.seq.last_reason, LOCO_REASON_POWER_ON);
    const float start[6] = { 0.3f, -0.5f, 0.1f, 0.0f, -0.2f, 0.45f };
    memcpy(r.meas.steer_rad, start, sizeof start);
    const int n = run_until(&r, LOCO_SEQ_STOP, 1000);
    /* the slowest axis needs 0.5 rad at 0.4 rad/s */
    assert_true(n * DT_S >= (0.5 - r.cfg.steer_tolerance_rad) / 0.4 - DT_S);
    assert_int_equal(r.out.reason, LOCO_REASON_ALIGNED);
    for (unsigned i = 0; i < 6; i++) {
        assert_true(fabs(r.meas.steer_rad[i]) <= r.cfg.steer_tolerance_rad);
        assert_true(r.out.cmd.steer_rad[i] == 0.0f);
    }
}

static void test_steer_then_drive_on_random_manoeuvres(void **state)
{
    (void)state;
    rng_state = 99;
    const loco_manoeuvre_kind_t kinds[6] = { LOCO_MAN_STRAIGHT,           LOCO_MAN_ACKERMANN,
                                             LOCO_MAN_GENERIC_ACKERMANN,  LOCO_MAN_POINT_TURN,
                                             LOCO_MAN_GENERIC_POINT_TURN, LOCO_MAN_CRAB };
    for (int k = 0; k < 60; k++) {
        rig_t r;
        rig_init(&r);
        rig_to_stop(&r);
        loco_manoeuvre_t m = { .kind = kinds[k % 6] };
        m.speed_mps = (float)rng_uniform(0.01, 0.05);
        m.heading_rad = (float)rng_uniform(-0.6, 0.6);
        m.crab_angle_rad = (float)rng_uniform(-1.0, 1.0);
        m.yaw_rate_radps = (float)rng_uniform(-0.08, 0.08);
        m.icr_x_m = (float)rng_uniform(-0.7, 0.7);
        m.icr_y_m = (float)rng_uniform(-0.6, 0.6);
        if (m.kind == LOCO_MAN_GENERIC_ACKERMANN) {
            m.icr_y_m = (float)(m.icr_y_m > 0 ? 1.5 : -1.5);
        }
        send(&r, m);
        rig_step(&r);
        assert_int_equal(r.out.state, LOCO_SEQ_STEER);
        assert_int_equal(r.out.reason, LOCO_REASON_NEW_MANOEUVRE);
        run_until(&r, LOCO_SEQ_MOVE, 1000);
        assert_int_equal(r.out.reason, LOCO_REASON_STEER_REACHED);
        run_steps(&r, 200);
        assert_int_equal(r.out.state, LOCO_SEQ_MOVE);
        assert_true(any_rate(&r.out.cmd));
    }
}

static void test_a_stuck_steering_axis_never_lets_the_rover_drive(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_to_stop(&r);
    r.steer_rate_radps[LOCO_WHEEL_RR] = 0.0;
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_CRAB, .speed_mps = 0.03f, .crab_angle_rad = 0.5f });
    run_steps(&r, 2000);
    assert_int_equal(r.out.state, LOCO_SEQ_STEER);
    assert_false(any_rate(&r.out.cmd));
    r.steer_rate_radps[LOCO_WHEEL_RR] = 0.4; /* freed: now it drives */
    run_until(&r, LOCO_SEQ_MOVE, 200);
}

static void test_stop_ramps_rates_down_then_realigns(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_to_stop(&r);
    send(&r, (loco_manoeuvre_t){
                 .kind = LOCO_MAN_ACKERMANN, .speed_mps = 0.03f, .heading_rad = (float)(-35.0 * DEG) });
    run_until(&r, LOCO_SEQ_MOVE, 1000);
    run_steps(&r, 1000); /* 20 s: at speed */
    assert_near(r.out.applied_scale, 0.03, 1e-6);
    const loco_wheels_t at_speed = r.out.cmd;
    r.transitions = 0;
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_STOP });
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_BRAKE);
    assert_int_equal(r.out.reason, LOCO_REASON_STOP_REQUESTED);
    int brake_steps = 1;
    while (r.out.state == LOCO_SEQ_BRAKE) {
        /* wheels keep the Ackermann geometry while they still roll */
        for (unsigned i = 0; i < 6; i++) {
            assert_near(r.out.cmd.steer_rad[i], at_speed.steer_rad[i], 1e-6);
            assert_true(fabs(r.out.cmd.rate_radps[i]) <= fabs(r.prev.cmd.rate_radps[i]) + 1e-9);
        }
        rig_step(&r);
        brake_steps++;
        assert_true(brake_steps < 2000);
    }
    /* 3 cm/s at 0.2 cm/s^2 takes 15 s */
    assert_near(brake_steps * DT_S, 0.03 / 0.002, 2.0 * DT_S);
    assert_int_equal(r.out.state, LOCO_SEQ_REALIGN);
    assert_int_equal(r.out.reason, LOCO_REASON_HALTED);
    assert_false(any_rate(&r.out.cmd));
    for (unsigned i = 0; i < 6; i++) {
        assert_true(r.out.cmd.steer_rad[i] == 0.0f);
    }
    run_until(&r, LOCO_SEQ_STOP, 1000);
    const loco_seq_state_t st[] = { LOCO_SEQ_BRAKE, LOCO_SEQ_REALIGN, LOCO_SEQ_STOP };
    const loco_seq_reason_t why[] = { LOCO_REASON_STOP_REQUESTED, LOCO_REASON_HALTED, LOCO_REASON_ALIGNED };
    assert_transitions(&r, st, why, 3);
    for (unsigned i = 0; i < 6; i++) {
        assert_true(fabs(r.meas.steer_rad[i]) <= r.cfg.steer_tolerance_rad);
    }
}

static void run_point_turn(double rate_degps, double rotation_deg)
{
    rig_t r;
    rig_init(&r);
    rig_to_stop(&r);
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_POINT_TURN,
                                 .yaw_rate_radps = (float)(rate_degps * DEG),
                                 .end_rotation_rad = (float)(rotation_deg * DEG) });
    run_until(&r, LOCO_SEQ_STOP, (int)(2.0 * rotation_deg / fabs(rate_degps) / DT_S) + 2000);
    const loco_seq_state_t st[] = { LOCO_SEQ_STEER, LOCO_SEQ_MOVE, LOCO_SEQ_BRAKE, LOCO_SEQ_REALIGN,
                                    LOCO_SEQ_STOP };
    const loco_seq_reason_t why[] = { LOCO_REASON_NEW_MANOEUVRE, LOCO_REASON_STEER_REACHED,
                                      LOCO_REASON_ROTATION_REACHED, LOCO_REASON_HALTED, LOCO_REASON_ALIGNED };
    assert_transitions(&r, st, why, 5);
    const double sign = rate_degps > 0 ? 1.0 : -1.0;
    print_message("point turn %.1f deg/s for %.0f deg: turned %.3f deg (truth), %.3f deg (dead reckoning)\n",
                  rate_degps, rotation_deg, r.true_rotation_rad / DEG, r.out.progress / DEG);
    assert_near(r.true_rotation_rad, sign * rotation_deg * DEG, 0.2 * DEG);
    assert_near(r.out.progress, rotation_deg * DEG, 0.2 * DEG);
}

static void test_point_turn_ends_after_its_commanded_rotation(void **state)
{
    (void)state;
    run_point_turn(3.0, 90.0);
    run_point_turn(-3.0, 90.0);
    run_point_turn(3.0, 300.0); /* M2: 3 deg/s for 100 s */
    run_point_turn(1.0, 2.0);   /* shorter than the ramps: never reaches full rate */
}

static void test_generic_point_turn_ends_after_its_commanded_rotation(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_to_stop(&r);
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_GENERIC_POINT_TURN,
                                 .yaw_rate_radps = (float)(-2.0 * DEG),
                                 .icr_x_m = 0.3f,
                                 .icr_y_m = -0.2f,
                                 .end_rotation_rad = (float)(45.0 * DEG) });
    run_until(&r, LOCO_SEQ_BRAKE, 10000);
    assert_int_equal(r.out.reason, LOCO_REASON_ROTATION_REACHED);
    run_until(&r, LOCO_SEQ_STOP, 10000);
    assert_near(r.out.progress, 45.0 * DEG, 0.2 * DEG);
}

static void run_translation(loco_manoeuvre_t m, double distance_m)
{
    rig_t r;
    rig_init(&r);
    rig_to_stop(&r);
    m.end_distance_m = (float)distance_m;
    send(&r, m);
    run_until(&r, LOCO_SEQ_BRAKE, 100000);
    assert_int_equal(r.out.reason, LOCO_REASON_DISTANCE_REACHED);
    run_until(&r, LOCO_SEQ_STOP, 10000);
    print_message("translation for %.2f m: travelled %.4f m (truth), %.4f m (dead reckoning)\n", distance_m,
                  r.true_distance_m, r.out.progress);
    assert_near(fabs(r.true_distance_m), distance_m, 2e-3);
    assert_near(r.out.progress, distance_m, 2e-3);
}

static void test_crab_and_straight_end_after_their_commanded_distance(void **state)
{
    (void)state;
    run_translation((loco_manoeuvre_t){ .kind = LOCO_MAN_CRAB,
                                        .speed_mps = 0.03f,
                                        .crab_angle_rad = (float)(-45.0 * DEG) },
                    0.5);
    run_translation((loco_manoeuvre_t){ .kind = LOCO_MAN_CRAB,
                                        .speed_mps = 0.03f,
                                        .crab_angle_rad = (float)(30.0 * DEG) },
                    1.2);
    run_translation((loco_manoeuvre_t){ .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.03f }, 0.8);
    run_translation((loco_manoeuvre_t){ .kind = LOCO_MAN_STRAIGHT, .speed_mps = -0.03f }, 0.3);
}

static void test_rate_limits_hold_on_random_request_sequences(void **state)
{
    (void)state;
    rng_state = 2024;
    rig_t r;
    rig_init(&r);
    rig_to_stop(&r);
    for (int k = 0; k < 120; k++) {
        loco_manoeuvre_t m = { .kind = (loco_manoeuvre_kind_t)(int)rng_uniform(0.0, 7.0) };
        m.speed_mps = (float)rng_uniform(-0.12, 0.12);
        m.heading_rad = (float)rng_uniform(-0.7, 0.7);
        m.crab_angle_rad = (float)(rng_uniform(0, 1) < 0.5 ? 0.3 : -0.3);
        m.yaw_rate_radps = (float)rng_uniform(-0.1, 0.1);
        m.icr_x_m = 0.2f;
        m.icr_y_m = (m.kind == LOCO_MAN_GENERIC_ACKERMANN) ? 2.0f : 0.1f;
        send(&r, m);
        run_steps(&r, (int)rng_uniform(1.0, 600.0)); /* invariants checked on every step */
    }
    assert_true(r.seq.rejected_requests == 0);
}

static void test_compatible_ackermann_blends_and_opposite_heading_restarts(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_to_stop(&r);
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.03f });
    run_until(&r, LOCO_SEQ_MOVE, 1000);
    run_steps(&r, 800);
    r.transitions = 0;
    /* straight -> Ackermann +5 deg blends: no state change, the heading ramps */
    send(&r, (loco_manoeuvre_t){
                 .kind = LOCO_MAN_ACKERMANN, .speed_mps = 0.03f, .heading_rad = (float)(5.0 * DEG) });
    rig_step(&r);
    assert_int_equal(r.out.reason, LOCO_REASON_BLENDED);
    assert_false(r.out.state_changed);
    run_steps(&r, (int)(5.0 / 0.1 / DT_S) + 100); /* 5 deg at 0.1 deg/s */
    assert_int_equal(r.transitions, 0);
    assert_near(r.out.applied_heading_rad, 5.0 * DEG, 1e-6);
    assert_true(any_rate(&r.out.cmd));
    /* same sign again blends */
    send(&r, (loco_manoeuvre_t){
                 .kind = LOCO_MAN_ACKERMANN, .speed_mps = 0.02f, .heading_rad = (float)(2.0 * DEG) });
    rig_step(&r);
    assert_int_equal(r.out.reason, LOCO_REASON_BLENDED);
    run_steps(&r, 1600);
    assert_int_equal(r.transitions, 0);
    assert_near(r.out.applied_heading_rad, 2.0 * DEG, 1e-6);
    assert_near(r.out.applied_scale, 0.02, 1e-6);
    /* opposite sign: brake, re-steer, drive */
    send(&r, (loco_manoeuvre_t){
                 .kind = LOCO_MAN_ACKERMANN, .speed_mps = 0.03f, .heading_rad = (float)(-20.0 * DEG) });
    run_until(&r, LOCO_SEQ_MOVE, 5000);
    const loco_seq_state_t st[] = { LOCO_SEQ_BRAKE, LOCO_SEQ_STEER, LOCO_SEQ_MOVE };
    const loco_seq_reason_t why[] = { LOCO_REASON_INCOMPATIBLE, LOCO_REASON_HALTED,
                                      LOCO_REASON_STEER_REACHED };
    assert_transitions(&r, st, why, 3);
    assert_near(r.out.applied_heading_rad, -20.0 * DEG, 1e-6); /* steered at rest, not ramped */
}

static void test_heading_ramp_waits_for_lagging_steering(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_to_stop(&r);
    send(&r, (loco_manoeuvre_t){
                 .kind = LOCO_MAN_ACKERMANN, .speed_mps = 0.03f, .heading_rad = (float)(10.0 * DEG) });
    run_until(&r, LOCO_SEQ_MOVE, 1000);
    r.steer_rate_radps[LOCO_WHEEL_FL] = 0.0; /* FL axis stops following */
    send(&r, (loco_manoeuvre_t){
                 .kind = LOCO_MAN_ACKERMANN, .speed_mps = 0.03f, .heading_rad = (float)(30.0 * DEG) });
    run_steps(&r, 3000);
    /* the heading advanced only until FL lagged beyond the tolerance */
    const double h = r.out.applied_heading_rad;
    assert_true(h > 10.0 * DEG && h < 12.0 * DEG);
    assert_true(fabs((double)r.meas.steer_rad[LOCO_WHEEL_FL] - r.out.cmd.steer_rad[LOCO_WHEEL_FL]) >
                r.cfg.steer_tolerance_rad);
    r.steer_rate_radps[LOCO_WHEEL_FL] = 0.4;
    run_steps(&r, 10000);
    assert_near(r.out.applied_heading_rad, 30.0 * DEG, 1e-6);
}

typedef struct {
    loco_manoeuvre_t first, second;
    int blends;
} compat_case_t;

static void test_compatibility_rule_for_each_manoeuvre_kind(void **state)
{
    (void)state;
    const loco_manoeuvre_t crab = { .kind = LOCO_MAN_CRAB, .speed_mps = 0.02f, .crab_angle_rad = 0.3f };
    const loco_manoeuvre_t crab_fast = { .kind = LOCO_MAN_CRAB, .speed_mps = 0.03f, .crab_angle_rad = 0.3f };
    const loco_manoeuvre_t crab_other = { .kind = LOCO_MAN_CRAB, .speed_mps = 0.02f, .crab_angle_rad = 0.4f };
    const loco_manoeuvre_t pt = { .kind = LOCO_MAN_POINT_TURN, .yaw_rate_radps = 0.03f };
    const loco_manoeuvre_t pt_rev = { .kind = LOCO_MAN_POINT_TURN, .yaw_rate_radps = -0.02f };
    const loco_manoeuvre_t gpt = { .kind = LOCO_MAN_GENERIC_POINT_TURN,
                                   .yaw_rate_radps = 0.03f,
                                   .icr_x_m = 0.2f };
    const loco_manoeuvre_t gpt_same = { .kind = LOCO_MAN_GENERIC_POINT_TURN,
                                        .yaw_rate_radps = 0.01f,
                                        .icr_x_m = 0.2f };
    const loco_manoeuvre_t gpt_other = { .kind = LOCO_MAN_GENERIC_POINT_TURN,
                                         .yaw_rate_radps = 0.03f,
                                         .icr_x_m = 0.3f };
    const loco_manoeuvre_t ga = { .kind = LOCO_MAN_GENERIC_ACKERMANN, .speed_mps = 0.02f, .icr_y_m = 2.0f };
    const loco_manoeuvre_t ga_same = { .kind = LOCO_MAN_GENERIC_ACKERMANN,
                                       .speed_mps = -0.03f,
                                       .icr_y_m = 2.0f };
    const loco_manoeuvre_t ga_other_icr = { .kind = LOCO_MAN_GENERIC_ACKERMANN,
                                            .speed_mps = 0.02f,
                                            .icr_y_m = 3.0f };
    const loco_manoeuvre_t ga_other_cp = {
        .kind = LOCO_MAN_GENERIC_ACKERMANN, .speed_mps = 0.02f, .icr_y_m = 2.0f, .control_x_m = 0.5f
    };
    const loco_manoeuvre_t straight = { .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.02f };
    const loco_manoeuvre_t back = { .kind = LOCO_MAN_STRAIGHT, .speed_mps = -0.02f };
    const compat_case_t cases[] = {
        { crab, crab_fast, 1 }, { crab, crab_other, 0 }, { pt, pt_rev, 1 },       { gpt, gpt_same, 1 },
        { gpt, gpt_other, 0 },  { ga, ga_same, 1 },      { ga, ga_other_icr, 0 }, { ga, ga_other_cp, 0 },
        { straight, back, 1 },  { straight, pt, 0 },     { pt, crab, 0 },         { crab, straight, 0 },
        { gpt, pt, 0 },         { ga, straight, 0 },
    };
    for (unsigned k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        rig_t r;
        rig_init(&r);
        rig_to_stop(&r);
        send(&r, cases[k].first);
        run_until(&r, LOCO_SEQ_MOVE, 2000);
        run_steps(&r, 100);
        send(&r, cases[k].second);
        rig_step(&r);
        if (cases[k].blends) {
            assert_int_equal(r.out.state, LOCO_SEQ_MOVE);
            assert_int_equal(r.out.reason, LOCO_REASON_BLENDED);
            assert_int_equal(r.out.active_kind, cases[k].second.kind);
        } else {
            assert_int_equal(r.out.state, LOCO_SEQ_BRAKE);
            assert_int_equal(r.out.reason, LOCO_REASON_INCOMPATIBLE);
            run_until(&r, LOCO_SEQ_STEER, 5000);
            assert_int_equal(r.out.reason, LOCO_REASON_HALTED);
            assert_int_equal(r.out.active_kind, cases[k].second.kind);
            run_until(&r, LOCO_SEQ_MOVE, 5000);
        }
    }
}

static void test_requests_while_braking_blend_or_replace_the_waiting_one(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_to_stop(&r);
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_CRAB, .speed_mps = 0.03f, .crab_angle_rad = 0.3f });
    run_until(&r, LOCO_SEQ_MOVE, 2000);
    run_steps(&r, 500);
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_STOP });
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_BRAKE);
    /* a compatible manoeuvre while braking takes over again */
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_CRAB, .speed_mps = 0.01f, .crab_angle_rad = 0.3f });
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_MOVE);
    assert_int_equal(r.out.reason, LOCO_REASON_BLENDED);
    /* incompatible: brake; a second incompatible one replaces the waiting one */
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_POINT_TURN, .yaw_rate_radps = 0.02f });
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_BRAKE);
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.01f });
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_BRAKE);
    assert_int_equal(r.out.reason, LOCO_REASON_INCOMPATIBLE);
    assert_false(r.out.state_changed);
    run_until(&r, LOCO_SEQ_STEER, 5000);
    assert_int_equal(r.out.active_kind, LOCO_MAN_STRAIGHT);
    /* a stop while braking drops the waiting manoeuvre */
    run_until(&r, LOCO_SEQ_MOVE, 5000);
    run_steps(&r, 200);
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_CRAB, .speed_mps = 0.02f, .crab_angle_rad = -0.3f });
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_BRAKE);
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_STOP });
    rig_step(&r);
    assert_int_equal(r.out.reason, LOCO_REASON_STOP_REQUESTED);
    run_until(&r, LOCO_SEQ_REALIGN, 5000);
    run_until(&r, LOCO_SEQ_STOP, 5000);
}

static void test_requests_at_rest_steering_or_realigning(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    r.meas.steer_rad[LOCO_WHEEL_RL] = 0.5f; /* INIT has work to do */
    /* during INIT: a stop is noted, a manoeuvre starts steering */
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_STOP });
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_INIT);
    assert_int_equal(r.out.reason, LOCO_REASON_STOP_REQUESTED);
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_CRAB, .speed_mps = 0.02f, .crab_angle_rad = 1.2f });
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_STEER);
    /* clamped by the crab angle limit: the warning is reported */
    assert_true(r.out.warnings & LOCO_WARN_CRAB_ANGLE);
    /* stop while steering: realign (nothing to brake) */
    run_steps(&r, 10);
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_STOP });
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_REALIGN);
    assert_int_equal(r.out.reason, LOCO_REASON_STOP_REQUESTED);
    /* a stop while realigning is only noted; a manoeuvre re-steers */
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_STOP });
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_REALIGN);
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_POINT_TURN, .yaw_rate_radps = 0.02f });
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_STEER);
    /* a new manoeuvre while steering re-targets */
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.02f });
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_STEER);
    assert_int_equal(r.out.reason, LOCO_REASON_NEW_MANOEUVRE);
    assert_int_equal(r.out.active_kind, LOCO_MAN_STRAIGHT);
    /* stop at rest */
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_STOP });
    run_until(&r, LOCO_SEQ_STOP, 2000);
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_STOP });
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_STOP);
    assert_int_equal(r.out.reason, LOCO_REASON_STOP_REQUESTED);
    assert_false(r.out.state_changed);
}

static void test_request_ids_decide_what_is_new(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_to_stop(&r);
    r.req.id = 0; /* id 0: no request */
    r.req.manoeuvre = (loco_manoeuvre_t){ .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.02f };
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_STOP);
    send(&r, r.req.manoeuvre);
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_STEER);
    run_until(&r, LOCO_SEQ_MOVE, 1000);
    /* same id, different content: not a new command */
    r.req.manoeuvre = (loco_manoeuvre_t){ .kind = LOCO_MAN_STOP };
    run_steps(&r, 10);
    assert_int_equal(r.out.state, LOCO_SEQ_MOVE);
    /* NULL request: keep going */
    loco_seq_output_t o;
    assert_int_equal(seq_step_dt(&r.seq, DT_S, NULL, &r.meas, &o), LOCO_OK);
    assert_int_equal(o.state, LOCO_SEQ_MOVE);
}

/* ------------------------------------------------------------------- errors */

static void test_init_rejects_bad_arguments(void **state)
{
    (void)state;
    loco_seq_t s;
    loco_rover_t rv = ivbb_rover();
    loco_seq_config_t c = ivbb_config();
    assert_int_equal(loco_seq_init(NULL, &rv, &c), LOCO_ERR_NULL);
    assert_int_equal(loco_seq_init(&s, NULL, &c), LOCO_ERR_NULL);
    assert_int_equal(loco_seq_init(&s, &rv, NULL), LOCO_ERR_NULL);
    rv.limits.max_steer_rad = 0.0f;
    assert_int_equal(loco_seq_init(&s, &rv, &c), LOCO_ERR_BAD_LIMITS);
    rv = ivbb_rover();
    const size_t offs[4] = { offsetof(loco_seq_config_t, steer_tolerance_rad),
                             offsetof(loco_seq_config_t, max_accel_mps2),
                             offsetof(loco_seq_config_t, max_yaw_accel_radps2),
                             offsetof(loco_seq_config_t, max_heading_rate_radps) };
    const float bad[3] = { NAN, 0.0f, -1.0f };
    for (unsigned k = 0; k < 4; k++) {
        for (unsigned b = 0; b < 3; b++) {
            c = ivbb_config();
            *(float *)((char *)&c + offs[k]) = bad[b];
            assert_int_equal(loco_seq_init(&s, &rv, &c), LOCO_ERR_BAD_CONFIG);
        }
    }
    c = ivbb_config();
    c.bad_telemetry_limit = 0;
    assert_int_equal(loco_seq_init(&s, &rv, &c), LOCO_ERR_BAD_CONFIG);
}

static void test_step_rejects_null_and_bad_time_steps_without_changing_state(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_to_stop(&r);
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.03f });
    run_until(&r, LOCO_SEQ_MOVE, 1000);
    run_steps(&r, 50);
    loco_seq_output_t o;
    assert_int_equal(seq_step_dt(NULL, DT_S, &r.req, &r.meas, &o), LOCO_ERR_NULL);
    assert_int_equal(loco_seq_step(&r.seq, NULL, &r.req, &r.meas, &o), LOCO_ERR_NULL);
    assert_int_equal(seq_step_dt(&r.seq, DT_S, &r.req, NULL, &o), LOCO_ERR_NULL);
    assert_int_equal(seq_step_dt(&r.seq, DT_S, &r.req, &r.meas, NULL), LOCO_ERR_NULL);
    const loco_seq_t before = r.seq;
    const float bad_dt[5] = { NAN, INFINITY, 0.0f, -0.01f, 1.5f };
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_STOP });
    for (unsigned k = 0; k < 5; k++) {
        assert_int_equal(seq_step_dt(&r.seq, bad_dt[k], &r.req, &r.meas, &o), LOCO_ERR_BAD_DT);
        assert_memory_equal(&r.seq, &before, sizeof before);
        assert_int_equal(o.state, LOCO_SEQ_MOVE);
        assert_memory_equal(&o.cmd, &before.cmd, sizeof o.cmd); /* previous targets held */
        assert_false(o.state_changed);
    }
    rig_step(&r); /* the stop, not consumed by the refused steps, now acts */
    assert_int_equal(r.out.state, LOCO_SEQ_BRAKE);
}

static void test_rejected_request_is_counted_and_changes_nothing(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_to_stop(&r);
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_POINT_TURN, .yaw_rate_radps = 0.03f });
    run_until(&r, LOCO_SEQ_MOVE, 1000);
    run_steps(&r, 100);
    const loco_wheels_t before = r.out.cmd;
    send(&r,
         (loco_manoeuvre_t){ .kind = LOCO_MAN_GENERIC_POINT_TURN, .yaw_rate_radps = 0.03f, .icr_x_m = 5.0f });
    rig_step(&r);
    assert_int_equal(r.out.request_status, LOCO_ERR_ICR_OUTSIDE);
    assert_int_equal(r.out.reason, LOCO_REASON_REJECTED);
    assert_int_equal(r.out.rejected_requests, 1);
    assert_int_equal(r.out.state, LOCO_SEQ_MOVE);
    assert_int_equal(r.out.active_kind, LOCO_MAN_POINT_TURN);
    for (unsigned i = 0; i < 6; i++) {
        assert_near(r.out.cmd.steer_rad[i], before.steer_rad[i], 1e-6);
    }
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_CRAB, .speed_mps = NAN });
    rig_step(&r);
    assert_int_equal(r.out.request_status, LOCO_ERR_NOT_FINITE);
    send(&r, (loco_manoeuvre_t){ .kind = (loco_manoeuvre_kind_t)77 });
    rig_step(&r);
    assert_int_equal(r.out.request_status, LOCO_ERR_BAD_KIND);
    assert_int_equal(r.out.rejected_requests, 3);
    assert_int_equal(r.out.state, LOCO_SEQ_MOVE);
}

static void test_bad_telemetry_is_counted_and_never_judged(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_to_stop(&r);
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_CRAB, .speed_mps = 0.02f, .crab_angle_rad = 0.2f });
    rig_step(&r);
    /* let the wheels get there, then feed implausible telemetry: no STEER -> MOVE */
    for (int k = 0; k < 100; k++) {
        plant_step(&r, &r.out.cmd, DT_S);
    }
    const float bad_values[3][2] = { { NAN, 0.0f }, { 0.0f, 2000.0f }, { 4.0f, 0.0f } };
    for (unsigned b = 0; b < 3; b++) {
        loco_wheels_t tm = r.meas;
        tm.steer_rad[2] = r.meas.steer_rad[2] + bad_values[b][0];
        tm.rate_radps[4] = bad_values[b][1];
        loco_seq_output_t o;
        assert_int_equal(seq_step_dt(&r.seq, DT_S, &r.req, &tm, &o), LOCO_OK);
        assert_false(o.telemetry_ok);
        assert_int_equal(o.state, LOCO_SEQ_STEER);
        assert_int_equal(o.bad_telemetry_steps, b + 1);
        assert_true(o.measured_twist.vx_mps == 0.0f);
    }
    rig_step(&r); /* good telemetry: now it may drive */
    assert_true(r.out.telemetry_ok);
    assert_int_equal(r.out.state, LOCO_SEQ_MOVE);
    run_steps(&r, 500);
    /* while moving, a few bad steps are tolerated; bad_telemetry_limit of them brake */
    loco_wheels_t tm = r.meas;
    tm.rate_radps[0] = INFINITY;
    loco_seq_output_t o;
    for (unsigned k = 1; k < r.cfg.bad_telemetry_limit; k++) {
        assert_int_equal(seq_step_dt(&r.seq, DT_S, &r.req, &tm, &o), LOCO_OK);
        assert_int_equal(o.state, LOCO_SEQ_MOVE);
    }
    assert_int_equal(seq_step_dt(&r.seq, DT_S, &r.req, &tm, &o), LOCO_OK);
    assert_int_equal(o.state, LOCO_SEQ_BRAKE);
    assert_int_equal(o.reason, LOCO_REASON_TELEMETRY_LOST);
    /* braking needs no telemetry; realignment waits for good telemetry */
    for (int k = 0; k < 1000; k++) {
        assert_int_equal(seq_step_dt(&r.seq, DT_S, &r.req, &tm, &o), LOCO_OK);
    }
    assert_int_equal(o.state, LOCO_SEQ_REALIGN);
    assert_false(any_rate(&o.cmd));
    r.out = o;
    run_until(&r, LOCO_SEQ_STOP, 2000);
}

/* --------------------------------------------------------- default branches */

static void test_corrupted_state_brakes_and_reports_an_internal_fault(void **state)
{
    (void)state;
    /* no request / a manoeuvre / a stop reach the three switches on the state */
    const loco_manoeuvre_t reqs[3] = { { .kind = LOCO_MAN_STOP },
                                       { .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.02f },
                                       { .kind = LOCO_MAN_STOP } };
    for (unsigned k = 0; k < 3; k++) {
        rig_t r;
        rig_init(&r);
        rig_to_stop(&r);
        send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.03f });
        run_until(&r, LOCO_SEQ_MOVE, 1000);
        run_steps(&r, 300);
        r.seq.state = (loco_seq_state_t)42;
        if (k > 0) {
            send(&r, reqs[k]);
        }
        loco_seq_output_t o;
        assert_int_equal(seq_step_dt(&r.seq, DT_S, &r.req, &r.meas, &o), LOCO_ERR_INTERNAL);
        assert_int_equal(o.state, LOCO_SEQ_BRAKE);
        assert_int_equal(o.reason, LOCO_REASON_INTERNAL_FAULT);
        assert_true(fabs(o.applied_scale) < fabs(r.out.applied_scale)); /* ramping down */
        r.out = o;
        run_until(&r, LOCO_SEQ_STOP, 5000);
    }
}

static void test_corrupted_active_manoeuvre_stops_the_wheels(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_to_stop(&r);
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_CRAB, .speed_mps = 0.03f, .crab_angle_rad = 0.2f });
    run_until(&r, LOCO_SEQ_MOVE, 1000);
    run_steps(&r, 300);
    r.seq.active.kind = (loco_manoeuvre_kind_t)99;
    /* a new request meets the corrupted kind in the compatibility check */
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_CRAB, .speed_mps = 0.01f, .crab_angle_rad = 0.2f });
    loco_seq_output_t o;
    assert_int_equal(seq_step_dt(&r.seq, DT_S, &r.req, &r.meas, &o), LOCO_OK);
    assert_int_equal(o.state, LOCO_SEQ_BRAKE);
    assert_int_equal(o.reason, LOCO_REASON_INCOMPATIBLE);
    assert_false(any_rate(&o.cmd)); /* the corrupted manoeuvre cannot be solved: rates 0 at once */
    /* and without a request, in MOVE */
    rig_t q;
    rig_init(&q);
    rig_to_stop(&q);
    send(&q, (loco_manoeuvre_t){ .kind = LOCO_MAN_CRAB, .speed_mps = 0.03f, .crab_angle_rad = 0.2f });
    run_until(&q, LOCO_SEQ_MOVE, 1000);
    run_steps(&q, 300);
    q.seq.active.kind = (loco_manoeuvre_kind_t)99;
    assert_int_equal(seq_step_dt(&q.seq, DT_S, &q.req, &q.meas, &o), LOCO_OK);
    assert_false(any_rate(&o.cmd));
    assert_true(o.applied_scale == 0.0f);
}

static void test_state_and_reason_names_cover_every_value(void **state)
{
    (void)state;
    for (int s = LOCO_SEQ_INIT; s <= LOCO_SEQ_FDIR; s++) {
        assert_string_not_equal(loco_seq_state_name((loco_seq_state_t)s), "unknown");
    }
    for (int s = LOCO_REASON_NONE; s <= LOCO_REASON_TRACTION_LOSS; s++) {
        assert_string_not_equal(loco_seq_reason_name((loco_seq_reason_t)s), "unknown");
    }
    assert_string_equal(loco_seq_state_name(LOCO_SEQ_MOVE), "move");
    assert_string_equal(loco_seq_reason_name(LOCO_REASON_STEER_REACHED), "steer_reached");
    assert_string_equal(loco_seq_state_name((loco_seq_state_t)-1), "unknown");
    assert_string_equal(loco_seq_reason_name((loco_seq_reason_t)100), "unknown");
}

/* ------------------------------------------------------------------- FDIR */

static void test_a_faulty_wheel_latches_fdir_stop_with_steering_held(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_to_stop(&r);
    const loco_manoeuvre_t crab = { .kind = LOCO_MAN_CRAB,
                                    .speed_mps = 0.02f,
                                    .crab_angle_rad = (float)(20.0 * DEG) };
    send(&r, crab);
    run_until(&r, LOCO_SEQ_MOVE, 1000);
    run_steps(&r, 50);
    const loco_wheels_t before = r.out.cmd;
    assert_true(any_rate(&before));
    assert_int_equal(loco_seq_report_faults(&r.seq, 1U << LOCO_WHEEL_MR), LOCO_OK);
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_FDIR);
    assert_int_equal(r.out.reason, LOCO_REASON_AXIS_FAULT);
    assert_true(r.out.state_changed);
    assert_int_equal(r.out.fdir_mask, 1U << LOCO_WHEEL_MR);
    assert_int_equal(r.out.fdir_entries, 1);
    /* rates 0 at once, every steering target where it was */
    assert_false(any_rate(&r.out.cmd));
    assert_near(r.out.applied_scale, 0.0, 0.0);
    for (unsigned i = 0; i < LOCO_WHEEL_COUNT; i++) {
        assert_near(r.out.cmd.steer_rad[i], before.steer_rad[i], 0.0);
    }
    /* latched: the fault going away does not release it, a manoeuvre is refused */
    loco_seq_report_faults(&r.seq, 0U);
    run_steps(&r, 20);
    assert_int_equal(r.out.state, LOCO_SEQ_FDIR);
    send(&r, crab);
    const uint32_t rejected = r.out.rejected_requests;
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_FDIR);
    assert_int_equal(r.out.reason, LOCO_REASON_REJECTED);
    assert_int_equal(r.out.request_status, LOCO_ERR_FDIR_LATCHED);
    assert_int_equal(r.out.rejected_requests, rejected + 1U);
    /* a STOP while a wheel is still faulty is refused too */
    loco_seq_report_faults(&r.seq, 1U << LOCO_WHEEL_FL);
    const loco_manoeuvre_t stop = { .kind = LOCO_MAN_STOP };
    send(&r, stop);
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_FDIR);
    assert_int_equal(r.out.request_status, LOCO_ERR_FDIR_LATCHED);
    assert_int_equal(r.out.fdir_entries, 1); /* still the same latch */
    /* healthy again, an explicit STOP clears it: realign, then stop */
    loco_seq_report_faults(&r.seq, 0U);
    send(&r, stop);
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_REALIGN);
    assert_int_equal(r.out.reason, LOCO_REASON_FDIR_CLEARED);
    assert_int_equal(r.out.fdir_mask, 0U);
    run_until(&r, LOCO_SEQ_STOP, 1000);
    /* and the rover can be driven again */
    send(&r, crab);
    run_until(&r, LOCO_SEQ_MOVE, 1000);
}

static void test_fdir_latches_from_every_state_and_drops_a_waiting_manoeuvre(void **state)
{
    (void)state;
    const loco_seq_state_t from[] = { LOCO_SEQ_INIT, LOCO_SEQ_STOP, LOCO_SEQ_STEER, LOCO_SEQ_BRAKE,
                                      LOCO_SEQ_REALIGN };
    for (size_t k = 0; k < sizeof from / sizeof from[0]; k++) {
        rig_t r;
        rig_init(&r);
        if (from[k] != LOCO_SEQ_INIT) {
            rig_to_stop(&r);
        }
        const loco_manoeuvre_t straight = { .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.02f };
        const loco_manoeuvre_t turn = { .kind = LOCO_MAN_POINT_TURN, .yaw_rate_radps = (float)(2.0 * DEG) };
        if (from[k] == LOCO_SEQ_STEER) {
            send(&r, straight);
            rig_step(&r);
        } else if (from[k] == LOCO_SEQ_BRAKE) {
            send(&r, straight);
            run_until(&r, LOCO_SEQ_MOVE, 1000);
            run_steps(&r, 100);
            send(&r, turn); /* incompatible: waits for the brake */
            rig_step(&r);
        } else if (from[k] == LOCO_SEQ_REALIGN) {
            send(&r, turn);
            run_until(&r, LOCO_SEQ_MOVE, 1000);
            const loco_manoeuvre_t stop = { .kind = LOCO_MAN_STOP };
            send(&r, stop);
            run_until(&r, LOCO_SEQ_REALIGN, 3000);
        }
        assert_int_equal(r.out.state, from[k]);
        loco_seq_report_faults(&r.seq, LOCO_ALL_WHEELS_MASK);
        rig_step(&r);
        assert_int_equal(r.out.state, LOCO_SEQ_FDIR);
        assert_false(any_rate(&r.out.cmd));
        assert_false(r.seq.has_pending);
    }
}

static void test_fault_report_rejects_bits_beyond_the_wheels(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    assert_int_equal(loco_seq_report_faults(NULL, 0U), LOCO_ERR_NULL);
    assert_int_equal(loco_seq_report_faults(&r.seq, 0x40U), LOCO_ERR_BAD_PARAM);
    assert_int_equal(r.seq.fault_mask, 0U);
    rig_step(&r);
    assert_int_not_equal(r.out.state, LOCO_SEQ_FDIR);
}


/* ---------------------------------------------------------- traction loss */

/* Drives straight with the slip monitor on; VO at 1 Hz reports the pose the
 * rover would reach at slip `slip` (none when vo is 0). Returns the step at
 * which FDIR was entered (-1: never within n steps). */
static int drive_with_vo(rig_t *r, double slip, int vo, int n)
{
    r->cfg.slip.enabled = true;
    r->cfg.slip.threshold = 0.6f;
    r->cfg.slip.hold_s = 3.0f;
    r->cfg.slip.window_s = 4.0f;
    r->cfg.slip.min_distance_m = 0.02f;
    r->cfg.slip.min_rotation_rad = 0.02f;
    assert_int_equal(loco_seq_init(&r->seq, &r->rover, &r->cfg), LOCO_OK);
    rig_to_stop(r);
    const loco_manoeuvre_t m = { .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.05f };
    send(r, m);
    double x_vo = 0.0, t = 0.0;
    for (int k = 0; k < n; k++) {
        if (vo && k % 50 == 0) {
            const loco_vo_sample_t s = { (float)t, (float)x_vo, 0.0f, 0.0f };
            assert_int_equal(loco_seq_report_vo(&r->seq, &s), LOCO_OK);
        }
        rig_step(r);
        t += DT_S;
        x_vo += (double)r->meas.rate_radps[LOCO_WHEEL_FL] * r->rover.geometry.wheel_radius_m * (1.0 - slip) *
                DT_S;
        if (r->out.state == LOCO_SEQ_FDIR) {
            return k;
        }
    }
    return -1;
}

static void test_traction_loss_latches_fdir_with_rates_zero(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    assert_true(drive_with_vo(&r, 0.95, 1, 3000) > 0);
    assert_int_equal(r.out.reason, LOCO_REASON_TRACTION_LOSS);
    assert_string_equal(loco_seq_reason_name(LOCO_REASON_TRACTION_LOSS), "traction_loss");
    assert_int_equal(r.out.fdir_mask, 0U); /* no wheel is faulty */
    assert_int_equal(r.out.fdir_entries, 1U);
    assert_false(any_rate(&r.out.cmd));
    /* latched, then cleared by a STOP as any FDIR */
    run_steps(&r, 100);
    assert_int_equal(r.out.state, LOCO_SEQ_FDIR);
    const loco_manoeuvre_t stop = { .kind = LOCO_MAN_STOP };
    send(&r, stop);
    rig_step(&r);
    assert_int_equal(r.out.state, LOCO_SEQ_REALIGN);
    assert_int_equal(r.out.reason, LOCO_REASON_FDIR_CLEARED);
    assert_false(r.out.slip_valid); /* the monitor restarted out of MOVE */
}

static void test_traction_monitor_is_silent_on_grip_and_without_vo(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    assert_int_equal(drive_with_vo(&r, 0.2, 1, 3000), -1);
    assert_int_equal(r.out.state, LOCO_SEQ_MOVE);
    assert_true(r.out.slip_valid);
    assert_near(r.out.slip_estimate, 0.2, 0.05);
    rig_init(&r);
    assert_int_equal(drive_with_vo(&r, 1.0, 0, 3000), -1);
    assert_false(r.out.slip_valid);
    assert_int_equal(loco_seq_report_vo(NULL, NULL), LOCO_ERR_NULL);
    /* a bad VO sample is counted, not used */
    const loco_vo_sample_t bad = { NAN, 0.0f, 0.0f, 0.0f };
    assert_int_equal(loco_seq_report_vo(&r.seq, &bad), LOCO_OK);
    rig_step(&r);
    assert_int_equal(r.seq.vo_rejected, 1U);
    /* an enabled monitor with a bad value is a bad sequencer config */
    r.cfg.slip.window_s = -1.0f;
    assert_int_equal(loco_seq_init(&r.seq, &r.rover, &r.cfg), LOCO_ERR_BAD_CONFIG);
}

/* issue 19 (make prove): a tuning value outside its physical range is
 * rejected (an acceleration of 1e-30 made the braking distance overflow). */
static void test_init_rejects_config_out_of_its_physical_range(void **state)
{
    (void)state;
    loco_seq_t s;
    const loco_rover_t rv = ivbb_rover();
    const size_t offs[4] = { offsetof(loco_seq_config_t, steer_tolerance_rad),
                             offsetof(loco_seq_config_t, max_accel_mps2),
                             offsetof(loco_seq_config_t, max_yaw_accel_radps2),
                             offsetof(loco_seq_config_t, max_heading_rate_radps) };
    const float bad[4] = { 1.0e-30f, 1.0e-7f, 1.0e4f, INFINITY };
    for (unsigned k = 0; k < 4; k++) {
        for (unsigned b = 0; b < 4; b++) {
            loco_seq_config_t c = ivbb_config();
            *(float *)((char *)&c + offs[k]) = bad[b];
            assert_int_equal(loco_seq_init(&s, &rv, &c), LOCO_ERR_BAD_CONFIG);
        }
        loco_seq_config_t c = ivbb_config();
        *(float *)((char *)&c + offs[k]) = LOCO_SEQ_MIN_CFG;
        assert_int_equal(loco_seq_init(&s, &rv, &c), LOCO_OK);
    }
    loco_seq_config_t c = ivbb_config();
    c.steer_tolerance_rad = 3.2f; /* beyond pi */
    assert_int_equal(loco_seq_init(&s, &rv, &c), LOCO_ERR_BAD_CONFIG);
}

/* A manoeuvre without an end runs until replaced: its progress saturates at
 * LOCO_SEQ_MAX_PROGRESS instead of growing without bound (issue 19). */
static void test_progress_saturates_at_its_bound(void **state)
{
    (void)state;
    rig_t r;
    rig_init(&r);
    rig_to_stop(&r);
    send(&r, (loco_manoeuvre_t){ .kind = LOCO_MAN_STRAIGHT, .speed_mps = 0.05f });
    run_until(&r, LOCO_SEQ_MOVE, 10000);
    r.seq.progress = LOCO_SEQ_MAX_PROGRESS - 50.0f;
    loco_wheels_t fast;
    memset(&fast, 0, sizeof fast);
    for (unsigned i = 0; i < LOCO_WHEEL_COUNT; i++) {
        fast.rate_radps[i] = 800.0f; /* 100 m/s measured: 100 m in this 1 s step */
    }
    assert_int_equal(seq_step_dt(&r.seq, 1.0f, &r.req, &fast, &r.out), LOCO_OK);
    assert_true(r.out.telemetry_ok);
    assert_true(r.out.progress == LOCO_SEQ_MAX_PROGRESS);
    assert_int_equal(seq_step_dt(&r.seq, 1.0f, &r.req, &fast, &r.out), LOCO_OK);
    assert_true(r.out.progress == LOCO_SEQ_MAX_PROGRESS);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init_realigns_wheels_before_reporting_stop),
        cmocka_unit_test(test_steer_then_drive_on_random_manoeuvres),
        cmocka_unit_test(test_a_stuck_steering_axis_never_lets_the_rover_drive),
        cmocka_unit_test(test_stop_ramps_rates_down_then_realigns),
        cmocka_unit_test(test_point_turn_ends_after_its_commanded_rotation),
        cmocka_unit_test(test_generic_point_turn_ends_after_its_commanded_rotation),
        cmocka_unit_test(test_crab_and_straight_end_after_their_commanded_distance),
        cmocka_unit_test(test_rate_limits_hold_on_random_request_sequences),
        cmocka_unit_test(test_compatible_ackermann_blends_and_opposite_heading_restarts),
        cmocka_unit_test(test_heading_ramp_waits_for_lagging_steering),
        cmocka_unit_test(test_compatibility_rule_for_each_manoeuvre_kind),
        cmocka_unit_test(test_requests_while_braking_blend_or_replace_the_waiting_one),
        cmocka_unit_test(test_requests_at_rest_steering_or_realigning),
        cmocka_unit_test(test_request_ids_decide_what_is_new),
        cmocka_unit_test(test_init_rejects_bad_arguments),
        cmocka_unit_test(test_step_rejects_null_and_bad_time_steps_without_changing_state),
        cmocka_unit_test(test_rejected_request_is_counted_and_changes_nothing),
        cmocka_unit_test(test_bad_telemetry_is_counted_and_never_judged),
        cmocka_unit_test(test_corrupted_state_brakes_and_reports_an_internal_fault),
        cmocka_unit_test(test_corrupted_active_manoeuvre_stops_the_wheels),
        cmocka_unit_test(test_state_and_reason_names_cover_every_value),
        cmocka_unit_test(test_a_faulty_wheel_latches_fdir_stop_with_steering_held),
        cmocka_unit_test(test_fdir_latches_from_every_state_and_drops_a_waiting_manoeuvre),
        cmocka_unit_test(test_fault_report_rejects_bits_beyond_the_wheels),
        cmocka_unit_test(test_traction_loss_latches_fdir_with_rates_zero),
        cmocka_unit_test(test_traction_monitor_is_silent_on_grip_and_without_vo),
        cmocka_unit_test(test_init_rejects_config_out_of_its_physical_range),
        cmocka_unit_test(test_progress_saturates_at_its_bound),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
