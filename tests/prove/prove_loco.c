/*
 * prove_loco.c - Frama-C Eva analysis driver of the locomotion library
 * (firmware/locomotion), for `make prove` (mk/prove.mk).
 *
 * Not compiled into anything: Eva reads it together with the library's
 * sources and follows main() below. Every argument of every entry point is
 * any value its C type allows (issue 19): every float in memory (rover,
 * tuning, manoeuvre, shape, telemetry, hold angles) any bit pattern, NaN and
 * both infinities included, every enum and mask any integer of its storage,
 * drawn afresh for each call.
 * The library takes no float by value: the dimensions of loco_geometry_init,
 * the ICR and angle of the twists, the scale of loco_ik_solve and the time
 * steps of loco_seq_step and loco_slip_odometry come through pointers too, so no input is narrowed:
 * each is any bit pattern here, judged by the library on its bits
 * (loco_float.h) before it is read.
 *   - the stateless functions (geometry, rover validation, the twists, both
 *     IK entry points, odometry) on any arguments, each call after the last;
 *   - the sequencer: loco_seq_init on any rover and any tuning; when it
 *     accepts them (only then may the OBC step it, sequencer.h), an unbounded
 *     loop of loco_seq_step with any time step, any request and any
 *     telemetry, and loco_seq_report_faults with any mask, in any order;
 *   - the slip monitor (issue 16) on its own: loco_slip_init on any tuning;
 *     when accepted, an unbounded loop of loco_slip_odometry and loco_slip_vo
 *     on any twist, time step, sample and form, and loco_slip_reset; inside
 *     the sequencer's loop, loco_seq_report_vo with any sample;
 *   - the name functions on any code.
 * Pointers are always valid (the callers pass the addresses of their own
 * objects); the NULL checks of the library are exercised by its unit tests.
 */
#include "__fc_builtin.h"

#include "ik.h"
#include "odometry.h"
#include "sequencer.h"
#include "slip_monitor.h"

static loco_rover_t rover;
static loco_seq_config_t cfg;
static loco_seq_t seq;
static loco_request_t req;
static loco_wheels_t tm;
static loco_seq_output_t seq_out;
static loco_slip_config_t slip_cfg;
static loco_slip_monitor_t slip;
static loco_vo_sample_t vo;

/* Any bytes in the object: any value of every member, floats and enums included. */
static void any(void *p, size_t n)
{
    Frama_C_make_unknown((char *)p, n);
}

/* Every float of a result the library accepted must be finite (issue 19: no
 * NaN or infinity reaches an output, whatever the command). */
/* Any rover: any bytes, but its one _Bool holds 0 or 1, as every _Bool a C
 * program writes does (any other byte there is a trap representation no
 * caller can produce). */
static void any_rover(void)
{
    any(&rover, sizeof rover);
    rover.limits.crab_forward_only = (Frama_C_nondet(0, 1) != 0);
}

static void check_wheels(const loco_wheels_t *w)
{
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        /*@ assert wheels_finite: \is_finite(w->steer_rad[i]) && \is_finite(w->rate_radps[i]); */
    }
}

static void check_twist(const loco_twist_t *t)
{
    /*@ assert twist_finite: \is_finite(t->vx_mps) && \is_finite(t->vy_mps) &&
               \is_finite(t->yaw_rate_radps); */
}

static void check_ik(loco_status_t st, const loco_ik_result_t *res)
{
    if (st == LOCO_OK) {
        check_wheels(&res->wheels);
        check_twist(&res->twist);
        /*@ assert scale_finite: \is_finite(res->scale); */
    }
}

static void stateless_calls(void)
{
    loco_geometry_t geom;
    loco_geometry_dims_t dims;
    loco_twist_t shape;
    float f[4];
    loco_manoeuvre_t cmd;
    float hold[LOCO_WHEEL_COUNT];
    /* Zeroed: on an error the library leaves its output untouched, and Eva
     * cannot always keep the error paths apart from the LOCO_OK one by the
     * status alone (it merges them), so an unwritten output would count as
     * read on the LOCO_OK path. What is checked is what the library writes. */
    loco_ik_result_t res = { 0 };
    loco_wheels_t meas;
    loco_odometry_t odo = { 0 };
    uint8_t mask;
    loco_status_t st;

    any(&dims, sizeof dims);
    (void)loco_geometry_init(&geom, &dims);
    any_rover();
    (void)loco_rover_validate(&rover);
    any(&f, sizeof f);
    if (loco_twist_about_icr(&f[0], &f[1], &shape) == LOCO_OK) {
        check_twist(&shape);
    }
    if (loco_twist_translation(&f[2], &shape) == LOCO_OK) {
        check_twist(&shape);
    }
    any(&shape, sizeof shape);
    st = loco_ik_solve(&rover, &shape, &f[3], &res);
    check_ik(st, &res);
    any(&cmd, sizeof cmd);
    any(hold, sizeof hold);
    st = loco_ik_manoeuvre(&rover, &cmd, hold, &res);
    check_ik(st, &res);
    any(&geom, sizeof geom);
    any(&meas, sizeof meas);
    any(&mask, sizeof mask);
    if (loco_odometry_estimate(&geom, &meas, mask, &odo) == LOCO_OK) {
        check_twist(&odo.twist);
        /*@ assert residual_finite: \is_finite(odo.residual_rms_mps); */
    }
    any(&st, sizeof st);
    (void)loco_status_name(st);
}

static void sequencer_calls(void)
{
    loco_seq_state_t s;
    loco_seq_reason_t r;
    float dt;
    any_rover();
    any(&cfg, sizeof cfg);
    cfg.slip.enabled = (Frama_C_nondet(0, 1) != 0); /* a _Bool holds 0 or 1 (as any_rover) */
    if (loco_seq_init(&seq, &rover, &cfg) == LOCO_OK) {
        /*@ loop invariant reached: \true; */
        while (Frama_C_nondet(0, 1) != 0) {
            any(&req, sizeof req);
            any(&tm, sizeof tm);
            any(&dt, sizeof dt);
            (void)loco_seq_step(&seq, &dt, &req, &tm, &seq_out);
            /* The wheel commands are output on every step, accepted or not. */
            check_wheels(&seq_out.cmd);
            check_twist(&seq_out.measured_twist);
            /*@ assert seq_finite: \is_finite(seq_out.applied_scale) &&
                       \is_finite(seq_out.applied_heading_rad) && \is_finite(seq_out.progress); */
            if (Frama_C_nondet(0, 1) != 0) {
                /* A corrupted state word (an upset): what internal_fault()
                 * is there for; the unit tests reach it the same way. */
                any(&seq.state, sizeof seq.state);
            }
            if (Frama_C_nondet(0, 1) != 0) {
                any(&vo, sizeof vo);
                (void)loco_seq_report_vo(&seq, &vo);
            }
            if (Frama_C_nondet(0, 1) != 0) {
                uint32_t faulty;
                any(&faulty, sizeof faulty);
                (void)loco_seq_report_faults(&seq, faulty);
            }
        }
    }
    any(&s, sizeof s);
    any(&r, sizeof r);
    (void)loco_seq_state_name(s);
    (void)loco_seq_reason_name(r);
}

/* Any config (its one _Bool 0 or 1, as any_rover); the monitor's loop only
 * when init accepted it. */
static void slip_monitor_calls(void)
{
    any(&slip_cfg, sizeof slip_cfg);
    slip_cfg.enabled = (Frama_C_nondet(0, 1) != 0);
    if (loco_slip_init(&slip, &slip_cfg) == LOCO_OK) {
        /*@ loop invariant reached: \true; */
        while (Frama_C_nondet(0, 1) != 0) {
            loco_twist_t tw;
            float dt;
            bool fired = false;
            any(&tw, sizeof tw);
            any(&dt, sizeof dt);
            (void)loco_slip_odometry(&slip, &tw, &dt);
            any(&vo, sizeof vo);
            (void)loco_slip_vo(&slip, &vo, Frama_C_nondet(0, 1) != 0, &fired);
            /*@ assert slip_finite: \is_finite(slip.slip) && \is_finite(slip.odo_x_m) &&
                       \is_finite(slip.odo_y_m) && \is_finite(slip.odo_yaw_rad); */
            if (Frama_C_nondet(0, 1) != 0) {
                loco_slip_reset(&slip);
            }
        }
    }
}

int main(void)
{
    stateless_calls();
    slip_monitor_calls();
    sequencer_calls();
    return 0;
}
