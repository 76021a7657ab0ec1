/*
 * sequencer.c — INIT / STOP / STEER / MOVE / BRAKE / REALIGN manoeuvre sequencing.
 */
#include "sequencer.h"

#include <float.h>
#include <math.h>
#include <stddef.h>

#include "loco_float.h"

#define LOCO_SEQ_PI_RAD      3.14159274f
#define LOCO_SEQ_HALF_PI_RAD 1.57079637f
/* The applied speed or yaw rate follows a commanded one, which the IK has
 * clamped to a rover limit: never beyond the largest limit accepted. */
#define LOCO_SEQ_MAX_SCALE 100.0f

/* Per-step context: what happened so far in this step. */
typedef struct {
    bool changed;
    loco_seq_reason_t reason;
    bool tm_ok;
    bool fault;
} step_ctx_t;

/* ------------------------------------------------------------------ helpers */

static float seq_move_towards(float current, float target, float max_step)
{
    float next = target;
    if (target > (current + max_step)) {
        next = current + max_step;
    } else if (target < (current - max_step)) {
        next = current - max_step;
    } else {
        /* reachable within this step */
    }
    return next;
}

/* v within [-limit, limit]: an invariant the values keep already (the
 * applied speed, heading and progress), stated so that make prove sees it. */
static float seq_clamp_abs(float v, float limit)
{
    return fminf(fmaxf(v, -limit), limit);
}

static bool is_point_turn(loco_manoeuvre_kind_t kind)
{
    return (kind == LOCO_MAN_POINT_TURN) || (kind == LOCO_MAN_GENERIC_POINT_TURN);
}

static bool is_ackermann_family(loco_manoeuvre_kind_t kind)
{
    return (kind == LOCO_MAN_STRAIGHT) || (kind == LOCO_MAN_ACKERMANN);
}

static float heading_of(const loco_manoeuvre_t *m)
{
    return (m->kind == LOCO_MAN_ACKERMANN) ? m->heading_rad : 0.0f;
}

/* The commanded size of the motion: yaw rate for point turns, else speed
 * (only called while a moving manoeuvre is active). */
static float target_scale(const loco_manoeuvre_t *m)
{
    return is_point_turn(m->kind) ? m->yaw_rate_radps : m->speed_mps;
}

static float accel_for(const loco_seq_t *seq)
{
    return is_point_turn(seq->active.kind) ? seq->cfg.max_yaw_accel_radps2 : seq->cfg.max_accel_mps2;
}

static bool same_point(float x1_m, float y1_m, float x2_m, float y2_m)
{
    return (fabsf(x1_m - x2_m) <= LOCO_SEQ_SAME_POINT_M) && (fabsf(y1_m - y2_m) <= LOCO_SEQ_SAME_POINT_M);
}

/* Plausible telemetry: every angle finite within pi, every rate finite within
 * LOCO_SEQ_MAX_MEAS_RATE_RADPS. *out is the checked copy (loco_float.h), the
 * only one the step reads. */
static bool telemetry_plausible(const loco_wheels_t *tm, loco_wheels_t *out)
{
    bool ok = true;
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        if (loco_take_float(&tm->steer_rad[i], -LOCO_SEQ_PI_RAD, LOCO_SEQ_PI_RAD, LOCO_ERR_BAD_TELEMETRY,
                            &out->steer_rad[i]) != LOCO_OK) {
            ok = false;
        }
        if (loco_take_float(&tm->rate_radps[i], -LOCO_SEQ_MAX_MEAS_RATE_RADPS, LOCO_SEQ_MAX_MEAS_RATE_RADPS,
                            LOCO_ERR_BAD_TELEMETRY, &out->rate_radps[i]) != LOCO_OK) {
            ok = false;
        }
    }
    return ok;
}

static bool seq_aligned(const loco_wheels_t *tm, const float target_rad[LOCO_WHEEL_COUNT], float tol_rad)
{
    bool ok = true;
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        if (fabsf(tm->steer_rad[i] - target_rad[i]) > tol_rad) {
            ok = false;
        }
    }
    return ok;
}

static void seq_set_state(loco_seq_t *seq, step_ctx_t *ctx, loco_seq_state_t next, loco_seq_reason_t why)
{
    seq->state = next;
    seq->last_reason = why;
    ctx->changed = true;
    ctx->reason = why;
}

static void seq_note_event(step_ctx_t *ctx, loco_seq_reason_t why)
{
    if (!ctx->changed) {
        ctx->reason = why;
    }
}

/* At rest nothing is being executed: the wheels go to (or stay at) 0. */
static void command_rest(loco_seq_t *seq)
{
    seq->active.kind = LOCO_MAN_STOP;
    seq->applied_scale = 0.0f;
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        seq->cmd.steer_rad[i] = 0.0f;
        seq->cmd.rate_radps[i] = 0.0f;
    }
}

/* FDIR stop: no wheel is driven, every steering target stays where it was. */
static void command_fdir(loco_seq_t *seq)
{
    seq->active.kind = LOCO_MAN_STOP;
    seq->applied_scale = 0.0f;
    for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
        seq->cmd.rate_radps[i] = 0.0f;
    }
}

/* The active manoeuvre at the currently applied speed and heading. STRAIGHT
 * is Ackermann at heading 0, which lets the two blend into each other. */
static loco_manoeuvre_t applied_manoeuvre(const loco_seq_t *seq)
{
    loco_manoeuvre_t m = seq->active;
    if (is_ackermann_family(m.kind)) {
        m.kind = LOCO_MAN_ACKERMANN;
        m.heading_rad = seq->applied_heading_rad;
        m.speed_mps = seq->applied_scale;
    } else if (is_point_turn(m.kind)) {
        m.yaw_rate_radps = seq->applied_scale;
    } else {
        m.speed_mps = seq->applied_scale;
    }
    return m;
}

/* Targets of the active manoeuvre at the applied values. An accepted
 * manoeuvre always solves; if it does not, its data are corrupted and the
 * only safe command is to stop driving where the wheels are. */
static bool command_active(loco_seq_t *seq)
{
    const loco_manoeuvre_t m = applied_manoeuvre(seq);
    /* Zeroed: the IK leaves it untouched on an error (see handle_request). */
    loco_ik_result_t r = { 0 };
    const loco_status_t st = loco_ik_manoeuvre(&seq->rover, &m, NULL, &r);
    if (st == LOCO_OK) {
        seq->cmd = r.wheels;
    } else {
        for (uint32_t i = 0U; i < LOCO_WHEEL_COUNT; i++) {
            seq->cmd.rate_radps[i] = 0.0f;
        }
        seq->applied_scale = 0.0f;
    }
    return st == LOCO_OK;
}

static void start_manoeuvre(loco_seq_t *seq, const loco_manoeuvre_t *m)
{
    seq->active = *m;
    seq->applied_scale = 0.0f;
    seq->applied_heading_rad = heading_of(m);
    seq->progress = 0.0f;
    seq->has_pending = false;
}

/* Blending keeps the applied speed and heading; only the targets change. */
static void blend_manoeuvre(loco_seq_t *seq, const loco_manoeuvre_t *m)
{
    seq->active = *m;
    seq->progress = 0.0f;
    seq->has_pending = false;
}

/* Switches on the active kind: a corrupted active manoeuvre is never
 * compatible, so it gets braked away. */
static bool compatible(const loco_seq_t *seq, const loco_manoeuvre_t *next)
{
    const loco_manoeuvre_t *cur = &seq->active;
    bool ok = false;
    switch (cur->kind) {
    case LOCO_MAN_STRAIGHT:
    case LOCO_MAN_ACKERMANN:
        ok = is_ackermann_family(next->kind) && ((heading_of(next) * seq->applied_heading_rad) >= 0.0f);
        break;
    case LOCO_MAN_GENERIC_ACKERMANN:
        ok = (next->kind == LOCO_MAN_GENERIC_ACKERMANN) &&
             same_point(cur->icr_x_m, cur->icr_y_m, next->icr_x_m, next->icr_y_m) &&
             same_point(cur->control_x_m, cur->control_y_m, next->control_x_m, next->control_y_m);
        break;
    case LOCO_MAN_POINT_TURN:
        ok = next->kind == LOCO_MAN_POINT_TURN;
        break;
    case LOCO_MAN_GENERIC_POINT_TURN:
        ok = (next->kind == LOCO_MAN_GENERIC_POINT_TURN) &&
             same_point(cur->icr_x_m, cur->icr_y_m, next->icr_x_m, next->icr_y_m);
        break;
    case LOCO_MAN_CRAB:
        ok = (next->kind == LOCO_MAN_CRAB) &&
             (fabsf(cur->crab_angle_rad - next->crab_angle_rad) <= LOCO_SEQ_SAME_ANGLE_RAD);
        break;
    case LOCO_MAN_STOP:
    default: /* also a corrupted kind */
        ok = false;
        break;
    }
    return ok;
}

static void internal_fault(loco_seq_t *seq, step_ctx_t *ctx)
{
    seq->has_pending = false;
    ctx->fault = true;
    seq_set_state(seq, ctx, LOCO_SEQ_BRAKE, LOCO_REASON_INTERNAL_FAULT);
}

/* --------------------------------------------------------------- dead reckoning */

static void dead_reckon(loco_seq_t *seq, const loco_twist_t *t, float dt_s)
{
    const loco_manoeuvre_t *m = &seq->active;
    const float dir = copysignf(1.0f, target_scale(m));
    switch (m->kind) {
    case LOCO_MAN_POINT_TURN:
    case LOCO_MAN_GENERIC_POINT_TURN:
        seq->progress =
            seq_clamp_abs(seq->progress + (t->yaw_rate_radps * dir * dt_s), LOCO_SEQ_MAX_PROGRESS);
        break;
    case LOCO_MAN_STRAIGHT:
        seq->progress = seq_clamp_abs(seq->progress + (t->vx_mps * dir * dt_s), LOCO_SEQ_MAX_PROGRESS);
        break;
    case LOCO_MAN_CRAB: {
        const float along_mps = (t->vx_mps * cosf(m->crab_angle_rad)) + (t->vy_mps * sinf(m->crab_angle_rad));
        seq->progress = seq_clamp_abs(seq->progress + (along_mps * dir * dt_s), LOCO_SEQ_MAX_PROGRESS);
        break;
    }
    case LOCO_MAN_STOP:
    case LOCO_MAN_ACKERMANN:
    case LOCO_MAN_GENERIC_ACKERMANN:
    default:
        /* These run until stopped or replaced; a corrupted kind is stopped
         * by command_active(). */
        break;
    }
}

/* Braking must start when what is left equals the braking distance
 * s^2 / (2 a) at the current speed, so the rover stops at the target. */
static bool end_reached(const loco_seq_t *seq, loco_seq_reason_t *why)
{
    const loco_manoeuvre_t *m = &seq->active;
    float end = 0.0f;
    if (is_point_turn(m->kind)) {
        end = m->end_rotation_rad;
        *why = LOCO_REASON_ROTATION_REACHED;
    } else if ((m->kind == LOCO_MAN_STRAIGHT) || (m->kind == LOCO_MAN_CRAB)) {
        end = m->end_distance_m;
        *why = LOCO_REASON_DISTANCE_REACHED;
    } else {
        *why = LOCO_REASON_NONE;
    }
    if (end <= 0.0f) {
        return false;
    }
    const float s = fabsf(seq->applied_scale);
    const float brake = (s * s) / (2.0f * accel_for(seq));
    return (end - seq->progress) <= brake;
}

/* ------------------------------------------------------------------ requests */

static void handle_stop(loco_seq_t *seq, step_ctx_t *ctx)
{
    switch (seq->state) {
    case LOCO_SEQ_INIT:
    case LOCO_SEQ_STOP:
    case LOCO_SEQ_REALIGN:
        seq_note_event(ctx, LOCO_REASON_STOP_REQUESTED);
        break;
    case LOCO_SEQ_STEER:
        seq_set_state(seq, ctx, LOCO_SEQ_REALIGN, LOCO_REASON_STOP_REQUESTED);
        break;
    case LOCO_SEQ_MOVE:
        seq->has_pending = false;
        seq_set_state(seq, ctx, LOCO_SEQ_BRAKE, LOCO_REASON_STOP_REQUESTED);
        break;
    case LOCO_SEQ_BRAKE:
        seq->has_pending = false;
        seq_note_event(ctx, LOCO_REASON_STOP_REQUESTED);
        break;
    case LOCO_SEQ_FDIR: /* handled by handle_fdir_request */
    default:
        internal_fault(seq, ctx);
        break;
    }
}

static void handle_manoeuvre(loco_seq_t *seq, step_ctx_t *ctx, const loco_manoeuvre_t *m)
{
    switch (seq->state) {
    case LOCO_SEQ_INIT:
    case LOCO_SEQ_STOP:
    case LOCO_SEQ_STEER:
    case LOCO_SEQ_REALIGN:
        start_manoeuvre(seq, m);
        seq_set_state(seq, ctx, LOCO_SEQ_STEER, LOCO_REASON_NEW_MANOEUVRE);
        break;
    case LOCO_SEQ_MOVE:
        if (compatible(seq, m)) {
            blend_manoeuvre(seq, m);
            seq_note_event(ctx, LOCO_REASON_BLENDED);
        } else {
            seq->pending = *m;
            seq->has_pending = true;
            seq_set_state(seq, ctx, LOCO_SEQ_BRAKE, LOCO_REASON_INCOMPATIBLE);
        }
        break;
    case LOCO_SEQ_BRAKE:
        if (compatible(seq, m)) {
            blend_manoeuvre(seq, m);
            seq_set_state(seq, ctx, LOCO_SEQ_MOVE, LOCO_REASON_BLENDED);
        } else {
            seq->pending = *m;
            seq->has_pending = true;
            seq_note_event(ctx, LOCO_REASON_INCOMPATIBLE);
        }
        break;
    case LOCO_SEQ_FDIR: /* handled by handle_fdir_request */
    default:
        internal_fault(seq, ctx);
        break;
    }
}

/* In FDIR only a STOP with every wheel healthy is taken: it clears the latch. */
static void handle_fdir_request(loco_seq_t *seq, step_ctx_t *ctx, bool is_stop)
{
    if (is_stop && (seq->fault_mask == 0U)) {
        seq->fdir_mask = 0U;
        seq_set_state(seq, ctx, LOCO_SEQ_REALIGN, LOCO_REASON_FDIR_CLEARED);
    } else {
        seq->request_status = LOCO_ERR_FDIR_LATCHED;
        seq->rejected_requests++;
        seq_note_event(ctx, LOCO_REASON_REJECTED);
    }
}

static void handle_request(loco_seq_t *seq, step_ctx_t *ctx, const loco_manoeuvre_t *req)
{
    /* Zeroed, so that no path can read what the IK left unwritten on an error
     * (only the LOCO_OK path reads it; make prove checks every path). */
    loco_ik_result_t r = { 0 };
    const loco_status_t st = loco_ik_manoeuvre(&seq->rover, req, seq->cmd.steer_rad, &r);
    seq->request_status = st;
    if (st != LOCO_OK) {
        seq->rejected_requests++;
        seq_note_event(ctx, LOCO_REASON_REJECTED);
        return;
    }
    seq->warnings = r.warnings;
    if (seq->state == LOCO_SEQ_FDIR) {
        handle_fdir_request(seq, ctx, r.effective.kind == LOCO_MAN_STOP);
    } else if (r.effective.kind == LOCO_MAN_STOP) {
        handle_stop(seq, ctx);
    } else {
        handle_manoeuvre(seq, ctx, &r.effective);
    }
}

/* -------------------------------------------------------------------- states */

static void update_move(loco_seq_t *seq, step_ctx_t *ctx, const loco_wheels_t *tm, float dt_s)
{
    const float accel = accel_for(seq);
    seq->applied_scale = seq_clamp_abs(
        seq_move_towards(seq->applied_scale, target_scale(&seq->active), accel * dt_s), LOCO_SEQ_MAX_SCALE);
    if (is_ackermann_family(seq->active.kind) && ctx->tm_ok &&
        seq_aligned(tm, seq->cmd.steer_rad, seq->cfg.steer_tolerance_rad)) {
        seq->applied_heading_rad =
            seq_clamp_abs(seq_move_towards(seq->applied_heading_rad, heading_of(&seq->active),
                                           seq->cfg.max_heading_rate_radps * dt_s),
                          LOCO_SEQ_HALF_PI_RAD);
    }
    loco_seq_reason_t why = LOCO_REASON_NONE;
    if (!ctx->changed && end_reached(seq, &why)) {
        seq_set_state(seq, ctx, LOCO_SEQ_BRAKE, why);
    }
    (void)command_active(seq);
}

static void update_brake(loco_seq_t *seq, step_ctx_t *ctx, float dt_s)
{
    seq->applied_scale =
        seq_clamp_abs(seq_move_towards(seq->applied_scale, 0.0f, accel_for(seq) * dt_s), LOCO_SEQ_MAX_SCALE);
    const bool solved = command_active(seq);
    if (!ctx->changed && (!solved || (fabsf(seq->applied_scale) <= 0.0f))) {
        if (seq->has_pending) {
            const loco_manoeuvre_t next = seq->pending;
            start_manoeuvre(seq, &next);
            seq_set_state(seq, ctx, LOCO_SEQ_STEER, LOCO_REASON_HALTED);
            (void)command_active(seq);
        } else {
            seq_set_state(seq, ctx, LOCO_SEQ_REALIGN, LOCO_REASON_HALTED);
            command_rest(seq);
        }
    }
}

static void update_state(loco_seq_t *seq, step_ctx_t *ctx, const loco_wheels_t *tm, float dt_s)
{
    const float tol = seq->cfg.steer_tolerance_rad;
    switch (seq->state) {
    case LOCO_SEQ_INIT:
    case LOCO_SEQ_REALIGN:
        command_rest(seq);
        if (!ctx->changed && ctx->tm_ok && seq_aligned(tm, seq->cmd.steer_rad, tol)) {
            seq_set_state(seq, ctx, LOCO_SEQ_STOP, LOCO_REASON_ALIGNED);
        }
        break;
    case LOCO_SEQ_STOP:
        command_rest(seq);
        break;
    case LOCO_SEQ_STEER:
        seq->applied_scale = 0.0f;
        (void)command_active(seq);
        if (!ctx->changed && ctx->tm_ok && seq_aligned(tm, seq->cmd.steer_rad, tol)) {
            seq_set_state(seq, ctx, LOCO_SEQ_MOVE, LOCO_REASON_STEER_REACHED);
            update_move(seq, ctx, tm, dt_s);
        }
        break;
    case LOCO_SEQ_MOVE:
        if (!ctx->changed && (seq->bad_telemetry_run >= seq->cfg.bad_telemetry_limit)) {
            seq_set_state(seq, ctx, LOCO_SEQ_BRAKE, LOCO_REASON_TELEMETRY_LOST);
            update_brake(seq, ctx, dt_s);
        } else {
            update_move(seq, ctx, tm, dt_s);
        }
        break;
    case LOCO_SEQ_BRAKE:
        update_brake(seq, ctx, dt_s);
        break;
    case LOCO_SEQ_FDIR:
        command_fdir(seq);
        break;
    default:
        internal_fault(seq, ctx);
        update_brake(seq, ctx, dt_s);
        break;
    }
}

/* A faulty wheel latches FDIR from any other state (sequencer.h, FDIR rule). */
static void check_faults(loco_seq_t *seq, step_ctx_t *ctx)
{
    if ((seq->fault_mask != 0U) && (seq->state != LOCO_SEQ_FDIR)) {
        seq->fdir_mask = seq->fault_mask;
        if (seq->fdir_entries < UINT32_MAX) {
            seq->fdir_entries++;
        }
        seq->has_pending = false;
        seq_set_state(seq, ctx, LOCO_SEQ_FDIR, LOCO_REASON_AXIS_FAULT);
    }
}

/* The slip monitor judges MOVE only (sequencer.h, traction-loss rule): it
 * integrates the wheels there, takes the step's VO sample, and latches FDIR
 * when it fires; in any other state its window is cleared. */
static void check_traction(loco_seq_t *seq, step_ctx_t *ctx, const loco_twist_t *meas, float dt_s)
{
    const bool sample = seq->vo_has_pending;
    seq->vo_has_pending = false;
    if (!seq->slip.cfg.enabled) {
        /* disabled: costs nothing, never acts */
    } else if ((seq->state != LOCO_SEQ_MOVE) || ctx->changed) {
        loco_slip_reset(&seq->slip);
    } else {
        if (ctx->tm_ok) {
            (void)loco_slip_odometry(&seq->slip, meas, &dt_s);
        }
        bool fired = false;
        if (sample && (loco_slip_vo(&seq->slip, &seq->vo_pending, is_point_turn(seq->active.kind), &fired) !=
                       LOCO_OK)) {
            seq->vo_rejected++;
        }
        if (fired) {
            seq->fdir_mask = 0U;
            if (seq->fdir_entries < UINT32_MAX) {
                seq->fdir_entries++;
            }
            seq->has_pending = false;
            seq_set_state(seq, ctx, LOCO_SEQ_FDIR, LOCO_REASON_TRACTION_LOSS);
        }
    }
}

/* ---------------------------------------------------------------------- API */

static bool seq_take_cfg(const float *src, float hi, float *dst)
{
    return loco_take_float(src, LOCO_SEQ_MIN_CFG, hi, LOCO_ERR_BAD_CONFIG, dst) == LOCO_OK;
}

/* The checked copy of a config (loco_float.h): every float finite and in
 * [LOCO_SEQ_MIN_CFG, max], the telemetry limit >= 1. */
static bool seq_checked_config(const loco_seq_config_t *c, loco_seq_config_t *out)
{
    *out = *c;
    bool ok = (c->bad_telemetry_limit >= 1U) && (loco_slip_config_check(&c->slip) == LOCO_OK);
    ok = seq_take_cfg(&c->steer_tolerance_rad, LOCO_SEQ_PI_RAD, &out->steer_tolerance_rad) && ok;
    ok = seq_take_cfg(&c->max_accel_mps2, LOCO_SEQ_MAX_ACCEL, &out->max_accel_mps2) && ok;
    ok = seq_take_cfg(&c->max_yaw_accel_radps2, LOCO_SEQ_MAX_ACCEL, &out->max_yaw_accel_radps2) && ok;
    ok = seq_take_cfg(&c->max_heading_rate_radps, LOCO_SEQ_MAX_ACCEL, &out->max_heading_rate_radps) && ok;
    return ok;
}

loco_status_t loco_seq_init(loco_seq_t *seq, const loco_rover_t *rover, const loco_seq_config_t *cfg)
{
    if ((seq == NULL) || (cfg == NULL)) {
        return LOCO_ERR_NULL;
    }
    /* The sequencer keeps the checked copies (loco_float.h). */
    loco_rover_t rv;
    const loco_status_t st = loco_rover_check(rover, &rv);
    if (st != LOCO_OK) {
        return st;
    }
    loco_seq_config_t c;
    if (!seq_checked_config(cfg, &c)) {
        return LOCO_ERR_BAD_CONFIG;
    }
    const loco_seq_t zero = { 0 };
    *seq = zero;
    seq->rover = rv;
    seq->cfg = c;
    seq->state = LOCO_SEQ_INIT;
    seq->last_reason = LOCO_REASON_POWER_ON;
    seq->active.kind = LOCO_MAN_STOP;
    seq->pending.kind = LOCO_MAN_STOP;
    seq->request_status = LOCO_OK;
    (void)loco_slip_init(&seq->slip, &cfg->slip); /* checked by seq_checked_config */
    command_rest(seq);
    return LOCO_OK;
}

static void seq_fill_output(const loco_seq_t *seq, const step_ctx_t *ctx, const loco_twist_t *meas,
                            loco_seq_output_t *out)
{
    out->cmd = seq->cmd;
    out->state = seq->state;
    out->state_changed = ctx->changed;
    out->reason = ctx->reason;
    out->active_kind = seq->active.kind;
    out->request_status = seq->request_status;
    out->warnings = seq->warnings;
    out->applied_scale = seq->applied_scale;
    out->applied_heading_rad = seq->applied_heading_rad;
    out->progress = seq->progress;
    out->measured_twist = *meas;
    out->telemetry_ok = ctx->tm_ok;
    out->rejected_requests = seq->rejected_requests;
    out->bad_telemetry_steps = seq->bad_telemetry_steps;
    out->fdir_mask = (seq->state == LOCO_SEQ_FDIR) ? seq->fdir_mask : 0U;
    out->fdir_entries = seq->fdir_entries;
    out->slip_valid = seq->slip.has_estimate;
    out->slip_estimate = seq->slip.has_estimate ? seq->slip.slip : 0.0f;
}

loco_status_t loco_seq_step(loco_seq_t *seq, const float *dt_s, const loco_request_t *request,
                            const loco_wheels_t *tm, loco_seq_output_t *out)
{
    if ((seq == NULL) || (dt_s == NULL) || (tm == NULL) || (out == NULL)) {
        return LOCO_ERR_NULL;
    }
    step_ctx_t ctx = { false, LOCO_REASON_NONE, false, false };
    loco_twist_t meas = { 0.0f, 0.0f, 0.0f };
    /* (0, LOCO_SEQ_MAX_DT_S], checked on a copy (loco_float.h) */
    float dt = 0.0f;
    if (loco_take_float(dt_s, FLT_TRUE_MIN, LOCO_SEQ_MAX_DT_S, LOCO_ERR_BAD_DT, &dt) != LOCO_OK) {
        seq_fill_output(seq, &ctx, &meas, out);
        return LOCO_ERR_BAD_DT;
    }

    loco_wheels_t tmc = { 0 };
    ctx.tm_ok = telemetry_plausible(tm, &tmc);
    if (ctx.tm_ok) {
        loco_odometry_t odo;
        ctx.tm_ok = loco_odometry_estimate(&seq->rover.geometry, &tmc, LOCO_ALL_WHEELS_MASK, &odo) == LOCO_OK;
        if (ctx.tm_ok) {
            meas = odo.twist;
        }
    }
    if (ctx.tm_ok) {
        seq->bad_telemetry_run = 0U;
        if ((seq->state == LOCO_SEQ_MOVE) || (seq->state == LOCO_SEQ_BRAKE)) {
            dead_reckon(seq, &meas, dt);
        }
    } else {
        seq->bad_telemetry_steps++;
        if (seq->bad_telemetry_run < UINT16_MAX) {
            seq->bad_telemetry_run++;
        }
    }

    check_faults(seq, &ctx);
    check_traction(seq, &ctx, &meas, dt);
    if ((request != NULL) && (request->id != 0U) && (request->id != seq->last_request_id)) {
        seq->last_request_id = request->id;
        handle_request(seq, &ctx, &request->manoeuvre);
    }
    update_state(seq, &ctx, &tmc, dt);
    seq_fill_output(seq, &ctx, &meas, out);
    return ctx.fault ? LOCO_ERR_INTERNAL : LOCO_OK;
}

loco_status_t loco_seq_report_faults(loco_seq_t *seq, uint32_t faulty_wheels)
{
    if (seq == NULL) {
        return LOCO_ERR_NULL;
    }
    if ((faulty_wheels & ~(uint32_t)LOCO_ALL_WHEELS_MASK) != 0U) {
        return LOCO_ERR_BAD_PARAM;
    }
    seq->fault_mask = faulty_wheels;
    return LOCO_OK;
}

loco_status_t loco_seq_report_vo(loco_seq_t *seq, const loco_vo_sample_t *sample)
{
    loco_status_t st = LOCO_ERR_NULL;
    if ((seq != NULL) && (sample != NULL)) {
        seq->vo_pending = *sample;
        seq->vo_has_pending = true;
        st = LOCO_OK;
    }
    return st;
}

const char *loco_seq_state_name(loco_seq_state_t state)
{
    const char *name = "unknown";
    switch (state) {
    case LOCO_SEQ_INIT:
        name = "init";
        break;
    case LOCO_SEQ_STOP:
        name = "stop";
        break;
    case LOCO_SEQ_STEER:
        name = "steer";
        break;
    case LOCO_SEQ_MOVE:
        name = "move";
        break;
    case LOCO_SEQ_BRAKE:
        name = "brake";
        break;
    case LOCO_SEQ_REALIGN:
        name = "realign";
        break;
    case LOCO_SEQ_FDIR:
        name = "fdir";
        break;
    default:
        break;
    }
    return name;
}

const char *loco_seq_reason_name(loco_seq_reason_t reason)
{
    const char *name = "unknown";
    switch (reason) {
    case LOCO_REASON_NONE:
        name = "none";
        break;
    case LOCO_REASON_POWER_ON:
        name = "power_on";
        break;
    case LOCO_REASON_ALIGNED:
        name = "aligned";
        break;
    case LOCO_REASON_NEW_MANOEUVRE:
        name = "new_manoeuvre";
        break;
    case LOCO_REASON_STEER_REACHED:
        name = "steer_reached";
        break;
    case LOCO_REASON_STOP_REQUESTED:
        name = "stop_requested";
        break;
    case LOCO_REASON_ROTATION_REACHED:
        name = "rotation_reached";
        break;
    case LOCO_REASON_DISTANCE_REACHED:
        name = "distance_reached";
        break;
    case LOCO_REASON_INCOMPATIBLE:
        name = "incompatible";
        break;
    case LOCO_REASON_HALTED:
        name = "halted";
        break;
    case LOCO_REASON_BLENDED:
        name = "blended";
        break;
    case LOCO_REASON_REJECTED:
        name = "rejected";
        break;
    case LOCO_REASON_TELEMETRY_LOST:
        name = "telemetry_lost";
        break;
    case LOCO_REASON_INTERNAL_FAULT:
        name = "internal_fault";
        break;
    case LOCO_REASON_AXIS_FAULT:
        name = "axis_fault";
        break;
    case LOCO_REASON_FDIR_CLEARED:
        name = "fdir_cleared";
        break;
    case LOCO_REASON_TRACTION_LOSS:
        name = "traction_loss";
        break;
    default:
        break;
    }
    return name;
}
