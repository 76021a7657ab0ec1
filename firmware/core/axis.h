/*
 * axis.h - one actuator axis of the ADE: initialization logic, planner,
 * controller, sensor conversion and monitoring (source ch. 6.3, docs/design.md §3).
 *
 * The node (ade.c) owns ADE_AXES_PER_ADE axis_t, calls axis_init() once per
 * axis, and then each tick, in this order:
 *   1. axis_command() for every axis command received since the last tick,
 *      axis_enable() / axis_fault_reset() / axis_request_stop() as the node
 *      commands and its command-timeout supervision require;
 *   2. axis_set_temperature() when a new wheel temperature is to be taken (the
 *      node refreshes one axis per tick), then axis_step() with that tick's
 *      raw sensor counts, which returns the motor command for the tick;
 *   3. axis_get_tm() for telemetry.
 * All functions are reentrant per axis_t, never block, never read a clock.
 *
 * State machine
 *   DISABLED  bridge off. Left by axis_enable(ax, true) -> IDLE.
 *   IDLE      at rest. With idle_bridge_off = 1 (the DRV default) the bridge
 *             is off and the detent brake holds; with 0 (the STR default) the
 *             controller servoes the rest position (STR) or zero rate (DRV).
 *             Entered from DISABLED or FAULT, the hold point is the first
 *             measurement taken in IDLE; entered on arrival, the target.
 *   MOVING    planner and controller running towards the last command.
 *             -> IDLE once the planner is done, the axis is at rest
 *             (|rate| <= rest_rate) and (STR) within in_pos_window of the
 *             target, continuously for settle_s. A DRV axis commanded to a
 *             non-zero rate stays MOVING.
 *   STOPPING  controlled stop (axis_request_stop, or a STOP command): DRV
 *             ramps the rate to 0 at stop_decel_radps2; STR brakes at
 *             max(stop_decel, the move's acceleration) and holds where it
 *             stops. -> IDLE once the planner is done and the axis has been
 *             at rest for settle_s (no position window: a stop commands no
 *             position), or at the latest stop_hold_settles x settle_s
 *             after the planner is done: a loaded axis that keeps creeping
 *             a count or two per step would otherwise be held by motor
 *             current for ever; at rest it is the detent brake's job (DRV
 *             bridges go off in IDLE). A new command leaves it.
 *   FAULT     any fault bit latched: zero current, bridge off (detent brake
 *             holds). Only axis_fault_reset() leaves it (-> IDLE or DISABLED).
 * axis_enable(ax, false) in IDLE/MOVING/STOPPING goes to DISABLED at once.
 *
 * Initialization logic (on an accepted POSITION or RATE command)
 *   HARD reset if the axis is at rest (IDLE, or planner reference rate 0 and
 *   |measured rate| <= rest_rate) or if the command reverses the direction of
 *   motion (STR: target on the other side of the reference position than the
 *   reference rate points; DRV: target rate of the opposite sign): the
 *   controller is reset, the planner restarts from the measured position with
 *   the present reference rate (0 at rest, so the reference rate stays
 *   continuous), and the kick-start is armed in the direction of the new move.
 *   Otherwise SOFT reset: only the planner is re-targeted from its state.
 *   Temperature-dependent currents (i_keepgoing, kick) are looked up from the
 *   parameter table at the temperature of the last axis_set_temperature()
 *   (0 degC from axis_init until the first).
 *
 * Monitoring (each condition must persist for its time before it latches)
 *   following error |ref - meas position| > fe_limit_rad  (controller running)
 *   stall       |current command| >= stall_current_a and
 *               |rate| < stall_rate_radps                 (controller running)
 *   over-current |measured current| > oc_limit_a          (always)
 *   sensor      pot out of range / encoder jump / overspeed (always)
 *   encoder     DRV with emf_tol_radps > 0: |back-EMF rate - encoder rate|
 *               > emf_tol_radps (always; sensors.h gives the estimate). This
 *               is what tells a frozen encoder from a stalled wheel: both
 *               read no motion at full current, but only the stalled motor
 *               has no back-EMF. At a full-scale voltage reading the estimate
 *               is a bound, so only an encoder slower than it is a fault.
 *   command timeout: the node calls axis_request_stop(); not a fault.
 *
 * DRV position reference: the planner works on rate only; the position error
 * the controller uses is integrated as err += ref_rate*dt - measured delta,
 * which stays exact for any distance driven (an absolute float reference would
 * lose resolution after a few hundred radians).
 */
#ifndef ADE_AXIS_H
#define ADE_AXIS_H

#include <stdbool.h>
#include <stdint.h>

#include "axis_params.h"
#include "ctrl.h"
#include "fault.h"
#include "planner.h"
#include "sensors.h"

/* Bound of the DRV position error, which the axis accumulates step by step:
 * 100 times the largest following-error limit (fe_limit_rad <= 100 rad), whose
 * monitor latches a fault and clears the error long before. It keeps the
 * error finite on an unbounded run (make prove) and never acts otherwise. */
#define AXIS_POS_ERR_MAX_RAD 1.0e4f

typedef enum {
    AXIS_STATE_DISABLED = 0,
    AXIS_STATE_IDLE = 1,
    AXIS_STATE_MOVING = 2,
    AXIS_STATE_STOPPING = 3,
    AXIS_STATE_FAULT = 4
} axis_state_t;

typedef enum {
    AXIS_MODE_POSITION = 0, /* STR only: target in rad */
    AXIS_MODE_RATE = 1,     /* DRV only: target in rad/s */
    AXIS_MODE_STOP = 2      /* both: controlled stop, target ignored */
} axis_mode_t;

typedef enum {
    AXIS_RESET_NONE = 0, /* no command accepted since init */
    AXIS_RESET_HARD = 1,
    AXIS_RESET_SOFT = 2
} axis_reset_t;

typedef enum {
    AXIS_CMD_ACCEPTED = 0,
    AXIS_CMD_REJECTED_RANGE = 1,    /* target or a limit out of range / not finite */
    AXIS_CMD_REJECTED_FAULT = 2,    /* a fault is latched */
    AXIS_CMD_REJECTED_DISABLED = 3, /* axis not enabled */
    AXIS_CMD_REJECTED_MODE = 4,     /* mode not valid for this axis kind */
    AXIS_CMD_REJECTED_BUSY = 5      /* (axis_set_params) axis is moving */
} axis_result_t;

typedef struct {
    axis_mode_t mode;
    float target;             /* rad (POSITION) or rad/s (RATE) */
    float rate_limit_radps;   /* 0 = rate_default_radps; else (0, rate_max_radps] */
    float accel_limit_radps2; /* 0 = accel_default_radps2; else (0, accel_max_radps2] */
} axis_cmd_t;

/* One tick's raw readings for this axis (fields of the other kind ignored). */
typedef struct {
    uint16_t enc_counts; /* DRV: motor-side encoder counter (wraps) */
    uint16_t pot_counts; /* STR: potentiometer ADC counts 0..4095 */
    int16_t rate_counts; /* STR: motor-side rate sensor counts */
    int16_t current_ma;  /* measured motor current, signed mA */
    int16_t voltage_mv;  /* DRV: H-bridge output voltage, signed mV (0 without a reading) */
} axis_raw_t;

/* Motor command for the tick, as sent on the I/O bus. */
typedef struct {
    uint16_t current_ma; /* magnitude >= 0, <= out_limit_a */
    bool dir_positive;   /* H-bridge direction bit, true = positive torque */
    bool enable;         /* false = bridge off, detent brake holds */
    float current_a;     /* signed command (before polarity inversion), telemetry */
} axis_out_t;

typedef struct {
    float pos_rad;        /* measured joint position */
    float rate_radps;     /* measured joint rate */
    float current_a;      /* measured motor current */
    float ref_pos_rad;    /* planner reference position */
    float ref_rate_radps; /* planner reference rate */
    float pos_err_rad;    /* ref - measured position used by the controller */
    float cmd_current_a;  /* signed current command of the last step */
    float keepgoing_a;    /* i_keepgoing in use (temperature lookup) */
    float kick_a;         /* kick current in use (temperature lookup) */
    float emf_rate_radps; /* DRV: back-EMF rate estimate (0 with the monitor off) */
    axis_state_t state;
    fault_mask_t faults;
    uint8_t sensor_flags; /* SENS_FLAG_* of the last reading */
    axis_reset_t last_reset;
    bool kick_active;
    bool enabled;
    axis_param_id_t config_error; /* AXIS_PARAM_OK unless the parameters failed */
    uint32_t hard_resets;
    uint32_t soft_resets;
    uint32_t cmd_rejected;
    uint32_t sensor_rejects; /* readings that carried any SENS_FLAG_* */
    uint32_t stops;          /* controlled stops started */
} axis_tm_t;

/* Persistence step counts derived from the parameter times. */
typedef struct {
    uint32_t settle;
    uint32_t fe;
    uint32_t stall;
    uint32_t oc;
    uint32_t sensor;
    uint32_t emf;
} axis_limits_steps_t;

typedef struct {
    axis_kind_t kind;
    axis_params_t p;
    axis_limits_steps_t lim;
    sensors_cal_t cal;
    planner_t pl;
    ctrl_t ctrl;
    ctrl_out_t ctrl_out;
    sensors_enc_t enc;
    sensors_pot_t pot;
    sensors_meas_t meas;
    float current_meas_a;
    float emf_rate_radps; /* DRV: back-EMF rate estimate of this step */
    int16_t voltage_mv;   /* DRV: this step's bridge-voltage reading */
    float pos_err_rad;
    float keepgoing_a;
    float kick_a;
    axis_state_t state;
    bool enabled;
    bool hold_pending; /* IDLE hold: take the next measurement as the hold point */
    bool config_ok;
    axis_param_id_t config_error;
    fault_mask_t faults;
    fault_persist_t pers_settle;
    fault_persist_t pers_stop_hold; /* STOPPING: steps since the planner finished */
    fault_persist_t pers_fe;
    fault_persist_t pers_stall;
    fault_persist_t pers_oc;
    fault_persist_t pers_pot;
    fault_persist_t pers_jump;
    fault_persist_t pers_speed;
    fault_persist_t pers_emf;
    uint8_t emf_hold; /* steps the encoder-against-back-EMF check is held (stale samples) */
    axis_reset_t last_reset;
    axis_out_t out;
    uint32_t hard_resets;
    uint32_t soft_resets;
    uint32_t cmd_rejected;
    uint32_t sensor_rejects;
    uint32_t stops;
} axis_t;

/*
 * Initialises the axis DISABLED, at rest, with a copy of *p (p == NULL: the
 * defaults of `kind`). Parameters that fail axis_params_validate(), or an
 * unknown kind, latch AXIS_FAULT_CONFIG (tm.config_error names the field);
 * the axis then runs on the kind's defaults internally but stays in FAULT
 * (fault reset re-latches it) until axis_set_params() supplies a valid set.
 */
void axis_init(axis_t *ax, axis_kind_t kind, const axis_params_t *p);

/*
 * Replaces the parameters. Allowed in DISABLED, IDLE and FAULT; returns
 * AXIS_CMD_REJECTED_BUSY while MOVING/STOPPING, AXIS_CMD_REJECTED_RANGE if the
 * set fails validation (*bad_field, if not NULL, names the first bad field,
 * else AXIS_PARAM_OK), leaving the old set in use. A valid set clears the
 * "configuration bad" condition; a latched AXIS_FAULT_CONFIG still needs
 * axis_fault_reset().
 */
axis_result_t axis_set_params(axis_t *ax, const axis_params_t *p, axis_param_id_t *bad_field);

/*
 * Accepts or rejects a command (see the initialization logic above). Checks,
 * in order: fault latched -> REJECTED_FAULT; not enabled -> REJECTED_DISABLED;
 * mode invalid for the kind -> REJECTED_MODE; limit < 0, > its max or not
 * finite -> REJECTED_RANGE; target outside [pos_min, pos_max] (STR) or
 * |target| above the rate limit in effect (DRV) or not finite ->
 * REJECTED_RANGE. STOP is accepted in IDLE/MOVING/STOPPING (a no-op at rest).
 * Every rejection is counted in tm.cmd_rejected.
 */
axis_result_t axis_command(axis_t *ax, const axis_cmd_t *cmd);

/* Enables (DISABLED -> IDLE) or disables (-> DISABLED) the axis. A latched
 * fault keeps the axis in FAULT either way. */
void axis_enable(axis_t *ax, bool on);

/* Command-timeout hook: a MOVING axis starts a controlled stop; otherwise
 * nothing happens. */
void axis_request_stop(axis_t *ax);

/* Clears every latched fault and the monitor timers; -> IDLE if enabled, else
 * DISABLED. AXIS_FAULT_CONFIG is re-latched while the parameters are bad. */
void axis_fault_reset(axis_t *ax);

/*
 * Takes a new wheel temperature, temp_c in degC (sensors_temp_c() converts the
 * raw reading; non-finite values use the nominal table point), and looks up
 * the temperature-dependent currents that axis_step uses from now on. The
 * thermal time constants of a motor are minutes, so the node need not call
 * this every tick: ade.c refreshes one axis per tick, each every six ticks,
 * which keeps the table search out of five of every six axis steps.
 */
void axis_set_temperature(axis_t *ax, float temp_c);

/*
 * One control tick: converts *raw, runs the monitors, then the state machine
 * (planner, controller, arrival detection) and writes the motor command to
 * *out.
 */
void axis_step(axis_t *ax, const axis_raw_t *raw, axis_out_t *out);

/* Tells the axis, before its axis_step, whether this step's reading is stale
 * (the port has no new sample: the encoder reading repeats the last one).
 * The encoder-against-back-EMF check is then held, neither counted nor
 * restarted, for this step and the next, whose encoder difference spans both
 * steps: both would disagree with the voltage without any encoder fault. */
void axis_sample_stale(axis_t *ax, bool stale);

/* Telemetry snapshot of the state after the last axis_step / call. */
void axis_get_tm(const axis_t *ax, axis_tm_t *tm);

#endif /* ADE_AXIS_H */
