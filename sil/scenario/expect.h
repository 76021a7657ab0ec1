/*
 * expect.h — expectations of a SIL scenario, and their evaluation on the
 * recorded signals (signals.h). Each entry of a scenario's `expect:` list:
 *
 *   - kind: <kind>          required, one of the kinds below
 *     name: "..."           optional (default: the kind, plus the wheel)
 *     window_s: [t0, t1]    optional (default the whole run); t1 may be "end"
 *     expected: <number>    the value the kind is compared with
 *     tolerance: <number>   absolute, in the kind's unit ...
 *     tolerance_percent: p  ... and/or relative to |expected|; the larger applies
 *     max: <number>         kinds that are an upper bound (drift, bus load,
 *                           no_drive_before_steer) use max instead of expected
 *     min: <number>         ade_counter may be a lower bound instead
 *     reference: {seed_rover: ..., seed_simulation: ..., truth: ...}   optional,
 *                           reported only (the validation table of `make run`)
 *
 * Kinds (unit):
 *   x, y, heading           pose at the end of the window (m, m, deg)
 *   distance                path length of the rover origin over the window (m)
 *   lateral_drift           largest distance of the origin from the straight line
 *                           through its start along its start heading (m; max)
 *   heading_change          unwrapped heading change over the window (deg)
 *   radius                  radius of the circle fitted to the origin's path (m)
 *   direction               direction of travel over the window, from the
 *                           displacement, in the rover frame at the window start (deg)
 *   steer                   mean steering angle over the window of each wheel
 *                           (deg); `values: [6 numbers]` (FL FR ML MR RL RR) or
 *                           `against: ik` (the OBC's commanded targets)
 *   rate                    mean wheel rate, same (rad/s)
 *   no_drive_before_steer   at each instant the OBC starts to drive a wheel (a
 *                           commanded |rate| above `rate_threshold_radps`, default
 *                           0.01, after none was), the largest |measured steering
 *                           angle - target| of the six wheels (deg; max). The
 *                           commanded rate marks the onset because a wheel that is
 *                           steered on the spot also turns a little by itself.
 *   flight_bus_load         measured flight-bus load over the run (%; max)
 *   steer_peak, rate_peak   largest |steering angle| (deg) / |wheel rate| (rad/s)
 *                           of each wheel over the window (max), for overshoot
 *   drive_current_peak      largest |drive motor current| of each wheel over the
 *                           window, plant truth (A; max): e.g. 0 once a timeout
 *                           or a fault has stopped the drives
 *   seq_state               the OBC sequencer's state at the end of the window,
 *                           `state: init | stop | steer | move | brake | realign | fdir`
 *                           (no expected/tolerance: it matches or not); optional
 *                           `reason: <name>` (loco_seq_reason_name, e.g.
 *                           traction_loss): the reason of the last state change
 *                           must match too (else the value reads -1)
 *   ade_counter             a receive-error counter of the ADEs at the end of the
 *                           run (what ADE_ERRORS reports; a reset ADE restarts
 *                           from 0): `counter: crc | counter_repeats |
 *                           counter_jumps | length | range | mode | unknown_ids |
 *                           timeouts`, `side: l | r | both` (default both: the
 *                           sum); `min: n` (at least n) or expected/tolerance
 * steer, rate, steer_peak, rate_peak and drive_current_peak expand into one
 * expectation per wheel; `wheels: [FL, ...]` restricts them to some wheels.
 */
#ifndef EXPECT_H
#define EXPECT_H

#include <stdbool.h>
#include <stddef.h>

#include "signals.h"
#include "yaml_doc.h"

typedef enum {
    EXP_X = 0,
    EXP_Y,
    EXP_HEADING,
    EXP_DISTANCE,
    EXP_LATERAL_DRIFT,
    EXP_HEADING_CHANGE,
    EXP_RADIUS,
    EXP_DIRECTION,
    EXP_STEER,
    EXP_RATE,
    EXP_NO_DRIVE_BEFORE_STEER,
    EXP_FLIGHT_BUS_LOAD,
    EXP_STEER_PEAK,
    EXP_RATE_PEAK,
    EXP_DRIVE_CURRENT_PEAK,
    EXP_SEQ_STATE,
    EXP_ADE_COUNTER,
    EXP_KIND_COUNT
} exp_kind_t;

#define EXP_REF_MAX 64

typedef struct {
    char name[96];
    exp_kind_t kind;
    unsigned line, column;
    double t0_s, t1_s; /* t1 < 0: end of run */
    bool upper_bound;  /* value <= max */
    bool lower_bound;  /* value >= min (ade_counter with min) */
    int counter;       /* ade_counter: index into expect_context_t.ade_counters */
    int side;          /* ade_counter: 0 L, 1 R, 2 both */
    double expected;   /* or the max */
    double tolerance;  /* absolute */
    double tolerance_percent;
    bool against_ik;
    int wheel; /* per-wheel kinds: 0..5 */
    double rate_threshold_radps;
    int seq_reason; /* seq_state: 0 any reason, else (loco_seq_reason_t of the last change) + 1 */
    char ref_seed_rover[EXP_REF_MAX];
    char ref_seed_simulation[EXP_REF_MAX];
    char ref_truth[EXP_REF_MAX];
} expect_t;

typedef struct {
    expect_t *items;
    size_t count;
} expect_list_t;

/* Extra numbers a run provides that are not in the signals. */
#define EXP_ADE_COUNTERS \
    8 /* crc, counter_repeats, counter_jumps, length, range, mode, unknown_ids, timeouts */

typedef struct {
    double flight_bus_load_percent;
    double ade_counters[2][EXP_ADE_COUNTERS]; /* [side L/R][counter] at the end of the run */
} expect_context_t;

typedef struct {
    double value;
    double expected;
    double tolerance; /* effective absolute tolerance (0 for bounds) */
    bool pass;
    double t0_s, t1_s;                     /* effective window */
    double fit_center_x_m, fit_center_y_m; /* radius kind only */
} expect_result_t;

const char *expect_kind_name(exp_kind_t k);
const char *expect_unit(exp_kind_t k);

/* Parses an `expect:` sequence (duration_s bounds the windows). */
int expect_parse(const ydoc_t *doc, const ydoc_node_t *seq, double duration_s, expect_list_t *out, char *err,
                 size_t errlen);

void expect_list_free(expect_list_t *l);

/* Evaluates one expectation on the recorded table. */
void expect_eval(const expect_t *e, const sig_table_t *t, const expect_context_t *ctx, expect_result_t *r);

/* Circle fitted to n points by least squares (Kasa); false if degenerate. */
bool expect_fit_circle(const double *x, const double *y, size_t n, double *cx, double *cy, double *radius);

#endif /* EXPECT_H */
