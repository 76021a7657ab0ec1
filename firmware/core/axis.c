/**
 * @file axis.c
 * @brief One actuator axis: initialization logic, command handling, control
 *        and monitoring (the behaviour is specified in axis.h).
 */
#include "axis.h"

#include "fw_math.h"

#include <math.h>
#include <stddef.h>

#include "fw_config.h"

static uint32_t steps_from_s(float t_s)
{
    const float n = ceilf(t_s * (float)ADE_STEP_HZ);
    uint32_t steps = 1U;
    if (n >= 1.0f) {
        steps = (n < 1.0e9f) ? (uint32_t)n : 1000000000U;
    }
    return steps;
}

static bool is_str(const axis_t *ax)
{
    return ax->kind == AXIS_KIND_STR;
}

/* The apply column of the table: a controller or calibration field takes
 * the parameter of the same name. */
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define APPLY_ROW(e, id, field, unit, check, min, max, drv, str, apply) apply(field)
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define APPLY_ROW_INT(e, id, field, unit, check, min, max, drv, str, apply, type) apply(field)
#define APPLY_ROW_TEMP(...)
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define APPLY_CTRL(field) c.field = p->field;
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define APPLY_CTRL_FLAG(field) c.field = (p->field != 0U);
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define APPLY_CAL(field) ax->cal.field = p->field;
#define APPLY_NONE(field)

/* Derived values of the parameter set: controller configuration, sensor
 * calibration, persistence step counts. Only called with a valid set. */
static void apply_params(axis_t *ax)
{
    const axis_params_t *p = &ax->p;
    ctrl_config_t c = { 0 };
    AXIS_PARAM_TABLE(APPLY_ROW, APPLY_ROW_INT, APPLY_ROW_TEMP)
    ax->cal.emf_joint_radps_per_v = 1.0f / (p->back_emf_vs_per_rad * p->gear_ratio);
    (void)ctrl_init(&ax->ctrl, &c, ADE_STEP_S);

    ax->lim.settle = steps_from_s(p->settle_s);
    ax->lim.fe = steps_from_s(p->fe_time_s);
    ax->lim.stall = steps_from_s(p->stall_time_s);
    ax->lim.oc = steps_from_s(p->oc_time_s);
    ax->lim.sensor = steps_from_s(p->sensor_time_s);
    ax->lim.emf = steps_from_s(p->emf_time_s);

    (void)planner_init(&ax->pl, ADE_STEP_S, p->rate_default_radps, p->accel_default_radps2);
    if (!is_str(ax)) {
        (void)planner_set_rate_target(&ax->pl, 0.0f, p->rate_default_radps, p->accel_default_radps2);
        (void)planner_reset(&ax->pl, 0.0f, 0.0f);
    }
}

static void reset_monitors(axis_t *ax)
{
    fault_persist_reset(&ax->pers_settle);
    fault_persist_reset(&ax->pers_stop_hold);
    fault_persist_reset(&ax->pers_fe);
    fault_persist_reset(&ax->pers_stall);
    fault_persist_reset(&ax->pers_oc);
    fault_persist_reset(&ax->pers_pot);
    fault_persist_reset(&ax->pers_jump);
    fault_persist_reset(&ax->pers_speed);
    fault_persist_reset(&ax->pers_emf);
    ax->emf_hold = 0U;
}

static axis_state_t rest_state(const axis_t *ax)
{
    axis_state_t st = ax->enabled ? AXIS_STATE_IDLE : AXIS_STATE_DISABLED;
    if (ax->faults != AXIS_FAULT_NONE) {
        st = AXIS_STATE_FAULT;
    }
    return st;
}

void axis_init(axis_t *ax, axis_kind_t kind, const axis_params_t *p)
{
    ax->kind = kind;
    ax->faults = AXIS_FAULT_NONE;
    ax->config_error = AXIS_PARAM_OK;
    axis_params_t defaults;
    axis_param_id_t kind_ok = axis_params_default(kind, &defaults);
    axis_param_id_t id = (p != NULL) ? axis_params_validate(kind, p) : kind_ok;
    if ((kind_ok == AXIS_PARAM_OK) && (id == AXIS_PARAM_OK)) {
        ax->p = (p != NULL) ? *p : defaults;
        ax->config_ok = true;
    } else {
        ax->p = defaults;
        ax->config_ok = false;
        ax->config_error = (kind_ok != AXIS_PARAM_OK) ? kind_ok : id;
        fault_latch(&ax->faults, AXIS_FAULT_CONFIG);
    }
    /* A valid set: unchanged; the bounds are stated for make prove. */
    axis_params_bound(kind, &ax->p);
    apply_params(ax);
    sensors_enc_reset(&ax->enc);
    sensors_pot_reset(&ax->pot);
    ax->meas = (sensors_meas_t){ 0 };
    ax->ctrl_out = (ctrl_out_t){ 0 };
    ax->out = (axis_out_t){ 0 };
    ax->current_meas_a = 0.0f;
    ax->pos_err_rad = 0.0f;
    axis_params_temp_lookup(&ax->p, 0.0f, &ax->keepgoing_a, &ax->kick_a);
    ax->enabled = false;
    ax->hold_pending = true;
    ax->state = rest_state(ax);
    reset_monitors(ax);
    ax->last_reset = AXIS_RESET_NONE;
    ax->hard_resets = 0U;
    ax->soft_resets = 0U;
    ax->cmd_rejected = 0U;
    ax->sensor_rejects = 0U;
    ax->stops = 0U;
}

axis_result_t axis_set_params(axis_t *ax, const axis_params_t *p, axis_param_id_t *bad_field)
{
    axis_param_id_t id = axis_params_validate(ax->kind, p);
    if (bad_field != NULL) {
        *bad_field = id;
    }
    axis_result_t r = AXIS_CMD_ACCEPTED;
    if ((ax->state == AXIS_STATE_MOVING) || (ax->state == AXIS_STATE_STOPPING)) {
        r = AXIS_CMD_REJECTED_BUSY;
    } else if (id != AXIS_PARAM_OK) {
        r = AXIS_CMD_REJECTED_RANGE;
    } else {
        ax->p = *p;
        /* Validated: unchanged; the bounds are stated for make prove. */
        axis_params_bound(ax->kind, &ax->p);
        ax->config_ok = true;
        ax->config_error = AXIS_PARAM_OK;
        apply_params(ax);
        ax->pos_err_rad = 0.0f;
        ax->hold_pending = true;
    }
    return r;
}

/* Brings a running axis to rest in its present state's sense: controller
 * cleared, planner put on the measured position at rate 0. */
static void sync_to_measurement(axis_t *ax)
{
    ctrl_reset(&ax->ctrl);
    ax->pos_err_rad = 0.0f;
    (void)planner_reset(&ax->pl, is_str(ax) ? ax->meas.pos_rad : 0.0f, 0.0f);
    fault_persist_reset(&ax->pers_fe);
    fault_persist_reset(&ax->pers_stall);
    fault_persist_reset(&ax->pers_settle);
}

static void start_stop(axis_t *ax)
{
    if (ax->state == AXIS_STATE_MOVING) {
        float decel = ax->p.stop_decel_radps2;
        if (is_str(ax) && (ax->pl.accel_max_radps2 > decel)) {
            decel = ax->pl.accel_max_radps2;
        }
        (void)planner_stop(&ax->pl, decel);
        ax->state = AXIS_STATE_STOPPING;
        fault_persist_reset(&ax->pers_settle);
        fault_persist_reset(&ax->pers_stop_hold);
        ax->stops++;
    }
}

static axis_result_t check_mode(const axis_t *ax, axis_mode_t mode)
{
    axis_result_t r = AXIS_CMD_REJECTED_MODE;
    switch (mode) {
    case AXIS_MODE_POSITION:
        r = is_str(ax) ? AXIS_CMD_ACCEPTED : AXIS_CMD_REJECTED_MODE;
        break;
    case AXIS_MODE_RATE:
        r = (ax->kind == AXIS_KIND_DRV) ? AXIS_CMD_ACCEPTED : AXIS_CMD_REJECTED_MODE;
        break;
    case AXIS_MODE_STOP:
        r = AXIS_CMD_ACCEPTED;
        break;
    default:
        /* unknown mode: rejected */
        break;
    }
    return r;
}

/* 0 -> default; (0, max] -> itself; anything else (negative, NaN, > max) -> -1. */
static float resolve_limit(float asked, float dflt, float max)
{
    float lim = (asked > 0.0f) ? asked : dflt;
    if (!fw_is_finite(asked) || (asked < 0.0f) || (asked > max)) {
        lim = -1.0f;
    }
    return lim;
}

/* The limits of a move command (0 = the default) and its target in range. */
static axis_result_t check_move(const axis_t *ax, const axis_cmd_t *cmd, float *rate_lim, float *accel_lim)
{
    axis_result_t r = AXIS_CMD_ACCEPTED;
    *rate_lim = resolve_limit(cmd->rate_limit_radps, ax->p.rate_default_radps, ax->p.rate_max_radps);
    *accel_lim = resolve_limit(cmd->accel_limit_radps2, ax->p.accel_default_radps2, ax->p.accel_max_radps2);
    if ((*rate_lim < 0.0f) || (*accel_lim < 0.0f) || !fw_is_finite(cmd->target)) {
        r = AXIS_CMD_REJECTED_RANGE;
    } else {
        const bool in_range = is_str(ax)
                                  ? ((cmd->target >= ax->p.pos_min_rad) && (cmd->target <= ax->p.pos_max_rad))
                                  : (fabsf(cmd->target) <= *rate_lim);
        if (!in_range) {
            r = AXIS_CMD_REJECTED_RANGE;
        }
    }
    return r;
}

/* Initialization logic of axis.h: hard or soft reset, then the new target. */
static void start_move(axis_t *ax, const axis_cmd_t *cmd, float rate_lim, float accel_lim)
{
    float ref_rate = planner_rate_radps(&ax->pl);
    int8_t moving_dir = fw_sign_i8(ref_rate);
    bool at_rest = (ax->state == AXIS_STATE_IDLE) ||
                   ((moving_dir == 0) && (fabsf(ax->meas.rate_radps) <= ax->p.rest_rate_radps));
    float from_pos = at_rest ? ax->meas.pos_rad : planner_pos_rad(&ax->pl);
    int8_t new_dir = fw_sign_i8(cmd->target); /* DRV: the sign of the new rate */
    if (is_str(ax)) {
        new_dir = fw_sign_i8(cmd->target - from_pos);
    }
    bool reversal = (moving_dir != 0) && (new_dir != 0) && (new_dir != moving_dir);

    if (at_rest || reversal) {
        ctrl_reset(&ax->ctrl);
        ctrl_arm_kick(&ax->ctrl, new_dir);
        ax->pos_err_rad = 0.0f;
        (void)planner_reset(&ax->pl, is_str(ax) ? ax->meas.pos_rad : 0.0f, at_rest ? 0.0f : ref_rate);
        ax->last_reset = AXIS_RESET_HARD;
        ax->hard_resets++;
    } else {
        ax->last_reset = AXIS_RESET_SOFT;
        ax->soft_resets++;
    }
    if (is_str(ax)) {
        (void)planner_set_position_target(&ax->pl, cmd->target, ax->meas.pos_rad, rate_lim, accel_lim);
    } else {
        (void)planner_set_rate_target(&ax->pl, cmd->target, rate_lim, accel_lim);
    }
    ax->state = AXIS_STATE_MOVING;
    fault_persist_reset(&ax->pers_settle);
}

axis_result_t axis_command(axis_t *ax, const axis_cmd_t *cmd)
{
    axis_result_t r;
    float rate_lim = 0.0f;
    float accel_lim = 0.0f;
    if ((ax->faults != AXIS_FAULT_NONE) || (ax->state == AXIS_STATE_FAULT)) {
        r = AXIS_CMD_REJECTED_FAULT;
    } else if (!ax->enabled || (ax->state == AXIS_STATE_DISABLED)) {
        r = AXIS_CMD_REJECTED_DISABLED;
    } else {
        r = check_mode(ax, cmd->mode);
    }
    if ((r == AXIS_CMD_ACCEPTED) && (cmd->mode == AXIS_MODE_STOP)) {
        start_stop(ax);
    } else if (r == AXIS_CMD_ACCEPTED) {
        r = check_move(ax, cmd, &rate_lim, &accel_lim);
        if (r == AXIS_CMD_ACCEPTED) {
            start_move(ax, cmd, rate_lim, accel_lim);
        }
    } else {
        /* refused before its limits were looked at */
    }
    if (r != AXIS_CMD_ACCEPTED) {
        ax->cmd_rejected++;
    }
    return r;
}

void axis_enable(axis_t *ax, bool on)
{
    ax->enabled = on;
    /* In FAULT only the flag changes: only axis_fault_reset() leaves it. */
    if (ax->state != AXIS_STATE_FAULT) {
        if (!on) {
            ax->state = AXIS_STATE_DISABLED;
            sync_to_measurement(ax);
        } else if (ax->state == AXIS_STATE_DISABLED) {
            ax->state = AXIS_STATE_IDLE;
            sync_to_measurement(ax);
            /* The measurement may predate this call (or not exist yet): hold
             * where the next reading says the axis is. */
            ax->hold_pending = true;
        } else {
            /* Already enabled: nothing changes. */
        }
    }
}

void axis_request_stop(axis_t *ax)
{
    start_stop(ax);
}

void axis_fault_reset(axis_t *ax)
{
    fault_clear_all(&ax->faults);
    if (!ax->config_ok) {
        fault_latch(&ax->faults, AXIS_FAULT_CONFIG);
    }
    reset_monitors(ax);
    sync_to_measurement(ax);
    ax->hold_pending = true;
    ax->state = rest_state(ax);
}

static void sense(axis_t *ax, const axis_raw_t *raw)
{
    if (is_str(ax)) {
        sensors_str_update(&ax->pot, &ax->cal, raw->pot_counts, raw->rate_counts, &ax->meas);
    } else {
        sensors_enc_update(&ax->enc, &ax->cal, raw->enc_counts, ADE_STEP_S, &ax->meas);
    }
    ax->current_meas_a = sensors_current_a(raw->current_ma);
    ax->voltage_mv = raw->voltage_mv;
    ax->emf_rate_radps = (ax->p.emf_tol_radps > 0.0f)
                             ? sensors_emf_rate_radps(raw->voltage_mv, ax->current_meas_a, &ax->cal)
                             : 0.0f;
    if (ax->meas.flags != SENS_FLAG_NONE) {
        ax->sensor_rejects++;
    }
}

/* Encoder rate against the back-EMF rate (axis.h, Monitoring). */
static bool emf_disagrees(const axis_t *ax)
{
    float d = ax->emf_rate_radps - ax->meas.rate_radps;
    if (ax->voltage_mv >= SENSORS_VOLTAGE_RAIL_HIGH_MV) {
        /* true rate >= estimate: d > tol proves the encoder too slow */
    } else if (ax->voltage_mv <= SENSORS_VOLTAGE_RAIL_LOW_MV) {
        d = -d;
    } else {
        d = fabsf(d);
    }
    return d > ax->p.emf_tol_radps;
}

/* Monitors on external inputs: run in every state. */
static void monitor_inputs(axis_t *ax)
{
    uint8_t f = ax->meas.flags;
    if (fault_persist(&ax->pers_pot, (f & (SENS_FLAG_POT_LOW | SENS_FLAG_POT_HIGH)) != 0U, ax->lim.sensor)) {
        fault_latch(&ax->faults, AXIS_FAULT_SENSOR_RANGE);
    }
    if (fault_persist(&ax->pers_jump, (f & SENS_FLAG_ENC_JUMP) != 0U, ax->lim.sensor)) {
        fault_latch(&ax->faults, AXIS_FAULT_SENSOR_JUMP);
    }
    if (fault_persist(&ax->pers_speed, (f & SENS_FLAG_OVERSPEED) != 0U, ax->lim.sensor)) {
        fault_latch(&ax->faults, AXIS_FAULT_OVERSPEED);
    }
    if (fault_persist(&ax->pers_oc, fabsf(ax->current_meas_a) > ax->p.oc_limit_a, ax->lim.oc)) {
        fault_latch(&ax->faults, AXIS_FAULT_OVERCURRENT);
    }
    if (ax->emf_hold > 0U) {
        ax->emf_hold--;
    } else if ((ax->p.emf_tol_radps > 0.0f) && fault_persist(&ax->pers_emf, emf_disagrees(ax), ax->lim.emf)) {
        fault_latch(&ax->faults, AXIS_FAULT_ENC_EMF);
    } else {
        /* check off, or on and not (yet) latched */
    }
}

void axis_sample_stale(axis_t *ax, bool stale)
{
    if (stale) {
        ax->emf_hold = 2U;
    }
}

/* Monitors of a running controller. */
static void monitor_motion(axis_t *ax)
{
    if (fault_persist(&ax->pers_fe, fabsf(ax->pos_err_rad) > ax->p.fe_limit_rad, ax->lim.fe)) {
        fault_latch(&ax->faults, AXIS_FAULT_FOLLOWING);
    }
    bool at_limit = fabsf(ax->ctrl_out.current_a) >= ax->p.stall_current_a;
    bool still = fabsf(ax->meas.rate_radps) < ax->p.stall_rate_radps;
    if (fault_persist(&ax->pers_stall, at_limit && still, ax->lim.stall)) {
        fault_latch(&ax->faults, AXIS_FAULT_STALL);
    }
}

static void run_control(axis_t *ax, bool advance_planner)
{
    if (advance_planner) {
        planner_step(&ax->pl);
    }
    float ref_rate = planner_rate_radps(&ax->pl);
    if (is_str(ax)) {
        ax->pos_err_rad = planner_pos_rad(&ax->pl) - ax->meas.pos_rad;
    } else {
        /* Bounded (axis.h AXIS_POS_ERR_MAX_RAD): the following-error monitor
         * trips long before; the limit states it for make prove. */
        ax->pos_err_rad = fw_clamp_abs(
            ax->pos_err_rad + (planner_step_travel_rad(&ax->pl) - ax->meas.delta_rad), AXIS_POS_ERR_MAX_RAD);
    }
    ctrl_in_t in;
    in.pos_err_rad = ax->pos_err_rad;
    in.rate_ref_radps = ref_rate;
    in.rate_meas_radps = ax->meas.rate_radps;
    in.keepgoing_a = ax->keepgoing_a;
    in.kick_a = ax->kick_a;
    ctrl_step(&ax->ctrl, &in, &ax->ctrl_out);
}

static void check_arrival(axis_t *ax)
{
    bool at_rest = fabsf(ax->meas.rate_radps) <= ax->p.rest_rate_radps;
    /* A controlled stop commands "stop moving", not a position: an STR axis
     * that comes to rest a little off the computed stop point has stopped. */
    bool stopping = ax->state == AXIS_STATE_STOPPING;
    bool on_target = is_str(ax) ? (stopping || (fabsf(ax->pos_err_rad) <= ax->p.in_pos_window_rad))
                                : !(fabsf(planner_rate_radps(&ax->pl)) > 0.0f);
    bool arrived = planner_done(&ax->pl) && on_target && at_rest;
    bool settled = fault_persist(&ax->pers_settle, arrived, ax->lim.settle);
    /* See axis.h, STOPPING: the hold after a stop's ramp is bounded. */
    bool hold_over = fault_persist(&ax->pers_stop_hold, stopping && planner_done(&ax->pl),
                                   (uint32_t)ax->p.stop_hold_settles * ax->lim.settle);
    if (settled || hold_over) {
        ax->state = AXIS_STATE_IDLE;
        ax->hold_pending = false; /* keep holding the target just reached */
        if (ax->p.idle_bridge_off != 0U) {
            sync_to_measurement(ax);
        }
    }
}

static void bridge_off(axis_t *ax)
{
    ax->ctrl_out = (ctrl_out_t){ 0 };
    ax->ctrl_out.dir_positive = true;
}

static void run_state(axis_t *ax)
{
    switch (ax->state) {
    case AXIS_STATE_MOVING:
    case AXIS_STATE_STOPPING:
        run_control(ax, true);
        monitor_motion(ax);
        check_arrival(ax);
        break;
    case AXIS_STATE_IDLE:
        if (ax->p.idle_bridge_off != 0U) {
            sync_to_measurement(ax);
            bridge_off(ax);
        } else {
            if (ax->hold_pending) {
                sync_to_measurement(ax);
                ax->hold_pending = false;
            }
            run_control(ax, true);
            monitor_motion(ax);
        }
        break;
    case AXIS_STATE_DISABLED:
    case AXIS_STATE_FAULT:
        sync_to_measurement(ax);
        bridge_off(ax);
        break;
    default:
        fault_latch(&ax->faults, AXIS_FAULT_INTERNAL);
        ax->state = AXIS_STATE_FAULT;
        sync_to_measurement(ax);
        bridge_off(ax);
        break;
    }
}

static void write_out(axis_t *ax, axis_out_t *out)
{
    bool on = (ax->state == AXIS_STATE_MOVING) || (ax->state == AXIS_STATE_STOPPING) ||
              ((ax->state == AXIS_STATE_IDLE) && (ax->p.idle_bridge_off == 0U));
    if (!on) {
        bridge_off(ax);
    }
    float ma = (ax->ctrl_out.magnitude_a * 1000.0f) + 0.5f;
    float ma_max = ax->p.out_limit_a * 1000.0f;
    ma = (ma < ma_max) ? ma : ma_max;
    ax->out.current_ma = on ? (uint16_t)ma : 0U;
    ax->out.dir_positive = ax->ctrl_out.dir_positive;
    ax->out.enable = on;
    ax->out.current_a = on ? ax->ctrl_out.current_a : 0.0f;
    *out = ax->out;
}

void axis_set_temperature(axis_t *ax, float temp_c)
{
    axis_params_temp_lookup(&ax->p, temp_c, &ax->keepgoing_a, &ax->kick_a);
}

void axis_step(axis_t *ax, const axis_raw_t *raw, axis_out_t *out)
{
    sense(ax, raw);
    monitor_inputs(ax);
    if (ax->faults != AXIS_FAULT_NONE) {
        ax->state = AXIS_STATE_FAULT;
    }
    run_state(ax);
    if (ax->faults != AXIS_FAULT_NONE) {
        /* A motion monitor latched during this step: safe state now, not
         * one tick later. */
        ax->state = AXIS_STATE_FAULT;
        sync_to_measurement(ax);
        bridge_off(ax);
    }
    write_out(ax, out);
}

void axis_get_tm(const axis_t *ax, axis_tm_t *tm)
{
    tm->pos_rad = ax->meas.pos_rad;
    tm->rate_radps = ax->meas.rate_radps;
    tm->current_a = ax->current_meas_a;
    tm->ref_pos_rad = is_str(ax) ? planner_pos_rad(&ax->pl) : (ax->meas.pos_rad + ax->pos_err_rad);
    tm->ref_rate_radps = planner_rate_radps(&ax->pl);
    tm->pos_err_rad = ax->pos_err_rad;
    tm->cmd_current_a = ax->out.current_a;
    tm->keepgoing_a = ax->keepgoing_a;
    tm->kick_a = ax->kick_a;
    tm->emf_rate_radps = ax->emf_rate_radps;
    tm->state = ax->state;
    tm->faults = ax->faults;
    tm->sensor_flags = ax->meas.flags;
    tm->last_reset = ax->last_reset;
    tm->kick_active = ax->ctrl_out.kick_active;
    tm->enabled = ax->enabled;
    tm->config_error = ax->config_error;
    tm->hard_resets = ax->hard_resets;
    tm->soft_resets = ax->soft_resets;
    tm->cmd_rejected = ax->cmd_rejected;
    tm->sensor_rejects = ax->sensor_rejects;
    tm->stops = ax->stops;
}
