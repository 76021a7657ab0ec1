/*
 * sequencer.h — the manoeuvre sequencer of the on-board computer (IVBB
 * behaviour, source 8.1): steer first, then drive; on stop ramp down, then
 * realign the wheels; end point turns after their rotation and crabs (and
 * straight drives) after their distance, by dead reckoning from the measured
 * wheel steering and rates (odometry.h).
 *
 * Call loco_seq_step() at the OBC rate with the time step, the latest
 * manoeuvre request and the latest ADE telemetry; it returns the six steering
 * targets and six wheel rate targets to command, its state and why it changed.
 *
 * States (IVBB INIT, STOP, STEER, MOVE; its stop sequence is made explicit as
 * BRAKE then REALIGN so that the OBC log shows each phase):
 *
 *   INIT    after loco_seq_init: rates 0, wheels steered to 0; -> STOP when
 *           every measured angle is within steer_tolerance_rad of 0.
 *   STOP    at rest, wheels at 0.
 *   STEER   rates 0, wheels steered to the new manoeuvre's angles; -> MOVE
 *           when every measured angle is within tolerance of its target.
 *   MOVE    driving. The speed (m/s, or yaw rate in rad/s for point turns)
 *           ramps to the commanded value at max_accel_mps2 (max_yaw_accel_radps2);
 *           the Ackermann heading ramps at max_heading_rate_radps, and only
 *           while every measured angle is within tolerance of its current
 *           target, so the wheels are never driven far from a consistent
 *           geometry. -> BRAKE on stop, end of rotation/distance, an
 *           incompatible new manoeuvre, or lost telemetry.
 *   BRAKE   the speed ramps to 0 at the same rate, wheels keep following the
 *           manoeuvre; at 0 -> STEER if a new manoeuvre waits, else REALIGN.
 *   REALIGN rates 0, wheels steered back to 0; -> STOP when within tolerance.
 *   FDIR    fault stop (FDIR = fault detection, isolation and recovery): rates
 *           0 at once, steering targets held where they were; the host then
 *           commands a controlled stop of every axis (the ADE ramps each drive
 *           down at its stop deceleration and holds its steering).
 *
 * FDIR rule. The host reports the health of the wheels before each step
 * (loco_seq_report_faults): a wheel is faulty when one of its axes reports a
 * latched fault, or its ADE dropped out (telemetry lost) or came back from a
 * reset (its axes disabled although they had been enabled). Any faulty wheel,
 * in any state but FDIR, latches FDIR (reason AXIS_FAULT): driving on with
 * one wheel or one side dead is never safe. FDIR is left only by an explicit
 * STOP request while every wheel is healthy again (reason FDIR_CLEARED, ->
 * REALIGN); a manoeuvre request in FDIR, or a STOP while a wheel is still
 * faulty, is rejected (request_status LOCO_ERR_FDIR_LATCHED) and counted.
 *
 * Traction-loss rule (issue 16). With cfg.slip.enabled, the sequencer feeds
 * its slip monitor (slip_monitor.h) in MOVE: every step the wheel-odometry
 * twist, and each VO sample reported by loco_seq_report_vo. When the monitor
 * fires (slip >= threshold for hold_s), MOVE latches FDIR with reason
 * TRACTION_LOSS: rates 0 at once and the host's controlled stop of every axis,
 * as for an axis fault (fdir_mask 0: no wheel is faulty). Out of MOVE the
 * monitor is reset (it judges only driving at the commanded speed), so
 * without VO samples, or disabled, it never acts. It is cleared as any FDIR:
 * a STOP request (every wheel healthy) -> REALIGN.
 *
 * Blending rule. A new request while in MOVE (or BRAKE) is *compatible*, and
 * is taken over without stopping (speed and heading re-targeted, the ramps
 * continue from the current values), when:
 *   - both are STRAIGHT/ACKERMANN and the new heading does not have the
 *     opposite sign of the heading currently applied (0 counts as either);
 *     a sign reversal at the heading rate limit would mean minutes of
 *     driving on the wrong curve, so it stops and re-steers instead;
 *   - both are POINT_TURN;
 *   - both are GENERIC_ACKERMANN with the same ICR and control point, or
 *     GENERIC_POINT_TURN with the same ICR, or CRAB with the same angle
 *     (only the speed changes, the wheels need not move).
 * Anything else brakes to rest, then steers to the new manoeuvre, then moves.
 * Rotation and distance are counted from the moment a request is accepted.
 *
 * The end of a point turn (distance of a crab or straight) is judged from the
 * dead-reckoned progress: braking starts when the remaining rotation
 * (distance) is within the braking distance at the current speed, so that the
 * rover comes to rest at the commanded rotation (distance).
 *
 * Bad input is rejected and counted, never asserted: a request that the IK
 * rejects leaves the sequencer doing what it was doing (request_status tells
 * why); telemetry with a non-finite or implausible value is not used for that
 * step (no steering judgement, no dead reckoning), and after
 * bad_telemetry_limit consecutive bad steps a moving rover brakes.
 */
#ifndef LOCO_SEQUENCER_H
#define LOCO_SEQUENCER_H

#include "ik.h"
#include "odometry.h"
#include "slip_monitor.h"

/** Longest accepted time step (s). */
#define LOCO_SEQ_MAX_DT_S 1.0f
/** A measured wheel rate beyond this (rad/s) is implausible telemetry. */
#define LOCO_SEQ_MAX_MEAS_RATE_RADPS 1000.0f
/** ICR / control point positions closer than this (m) count as the same. */
#define LOCO_SEQ_SAME_POINT_M 1.0e-4f
/** Crab angles closer than this (rad) count as the same. */
#define LOCO_SEQ_SAME_ANGLE_RAD 1.0e-4f
/** Smallest tolerance, acceleration and heading rate of a config accepted. */
#define LOCO_SEQ_MIN_CFG 1.0e-6f
/** Largest acceleration (m/s^2, rad/s^2) and heading rate (rad/s) of a config accepted. */
#define LOCO_SEQ_MAX_ACCEL 1.0e3f
/** progress saturates at +-this (m or rad): far beyond any end distance or rotation. */
#define LOCO_SEQ_MAX_PROGRESS 1.0e7f

typedef enum {
    LOCO_SEQ_INIT = 0,
    LOCO_SEQ_STOP,
    LOCO_SEQ_STEER,
    LOCO_SEQ_MOVE,
    LOCO_SEQ_BRAKE,
    LOCO_SEQ_REALIGN,
    LOCO_SEQ_FDIR
} loco_seq_state_t;

/** Why the state changed (or, with no state change, what event happened). */
typedef enum {
    LOCO_REASON_NONE = 0,         /**< nothing happened this step */
    LOCO_REASON_POWER_ON,         /**< -> INIT by loco_seq_init */
    LOCO_REASON_ALIGNED,          /**< INIT / REALIGN -> STOP: wheels at 0 */
    LOCO_REASON_NEW_MANOEUVRE,    /**< -> STEER (or re-targeted in STEER): new manoeuvre accepted */
    LOCO_REASON_STEER_REACHED,    /**< STEER -> MOVE: every axis within tolerance */
    LOCO_REASON_STOP_REQUESTED,   /**< MOVE -> BRAKE, STEER -> REALIGN, or stop noted while braking */
    LOCO_REASON_ROTATION_REACHED, /**< MOVE -> BRAKE: commanded rotation done */
    LOCO_REASON_DISTANCE_REACHED, /**< MOVE -> BRAKE: commanded distance done */
    LOCO_REASON_INCOMPATIBLE, /**< MOVE -> BRAKE: new manoeuvre waits for rest (or replaced the waiting one) */
    LOCO_REASON_HALTED,       /**< BRAKE -> STEER (waiting manoeuvre) or BRAKE -> REALIGN */
    LOCO_REASON_BLENDED,  /**< compatible manoeuvre taken over while moving (BRAKE -> MOVE, or no change) */
    LOCO_REASON_REJECTED, /**< a request failed validation; nothing changed */
    LOCO_REASON_TELEMETRY_LOST, /**< MOVE -> BRAKE: bad telemetry for bad_telemetry_limit steps */
    LOCO_REASON_INTERNAL_FAULT, /**< state found corrupted -> BRAKE */
    LOCO_REASON_AXIS_FAULT,     /**< any state -> FDIR: a wheel was reported faulty */
    LOCO_REASON_FDIR_CLEARED,   /**< FDIR -> REALIGN: STOP request with every wheel healthy */
    LOCO_REASON_TRACTION_LOSS   /**< MOVE -> FDIR: the slip monitor fired (traction-loss rule) */
} loco_seq_reason_t;

/** Sequencer tuning (part of the rover configuration). */
typedef struct {
    /* Each float in [LOCO_SEQ_MIN_CFG, its max] (loco_seq_init). */
    float steer_tolerance_rad;  /**< <= pi: steering axis "reached" within this */
    float max_accel_mps2;       /**< <= LOCO_SEQ_MAX_ACCEL: speed ramp (IVBB 0.2 cm/s^2) */
    float max_yaw_accel_radps2; /**< <= LOCO_SEQ_MAX_ACCEL: point turn yaw rate ramp */
    float
        max_heading_rate_radps; /**< <= LOCO_SEQ_MAX_ACCEL: Ackermann heading ramp while moving (IVBB 0.1 deg/s) */
    uint16_t bad_telemetry_limit; /**< >= 1: consecutive bad telemetry steps before braking */
    loco_slip_config_t slip;      /**< traction-loss monitor (all zero: disabled) */
} loco_seq_config_t;

/** A manoeuvre request; a new id (not 0) means a new command. */
typedef struct {
    uint32_t id; /**< 0: no request yet */
    loco_manoeuvre_t manoeuvre;
} loco_request_t;

/** Sequencer state. Treat as opaque; allocate statically. */
typedef struct {
    loco_rover_t rover;
    loco_seq_config_t cfg;
    loco_seq_state_t state;
    loco_seq_reason_t last_reason;
    uint32_t last_request_id;
    loco_manoeuvre_t active;  /**< effective (clamped) manoeuvre in STEER/MOVE/BRAKE */
    loco_manoeuvre_t pending; /**< waits for BRAKE to end */
    bool has_pending;
    uint32_t warnings;         /**< clamp warnings of the last accepted request */
    float applied_scale;       /**< current speed (m/s) or yaw rate (rad/s) */
    float applied_heading_rad; /**< current Ackermann heading */
    float progress;            /**< rotation (rad) or distance (m) done */
    loco_wheels_t cmd;         /**< last commanded targets */
    loco_status_t request_status;
    uint32_t rejected_requests;
    uint32_t bad_telemetry_steps;
    uint16_t bad_telemetry_run;
    uint32_t fault_mask;         /**< faulty wheels as last reported (bit = wheel) */
    uint32_t fdir_mask;          /**< faulty wheels that latched the present FDIR */
    uint32_t fdir_entries;       /**< times FDIR was latched */
    loco_slip_monitor_t slip;    /**< traction-loss monitor (slip_monitor.h) */
    loco_vo_sample_t vo_pending; /**< VO sample reported for the next step */
    bool vo_has_pending;
    uint32_t vo_rejected; /**< VO samples the monitor refused */
} loco_seq_t;

/** Result of one step. */
typedef struct {
    loco_wheels_t cmd; /**< steering targets (rad), wheel rate targets (rad/s) */
    loco_seq_state_t state;
    bool state_changed;                /**< the state changed during this step */
    loco_seq_reason_t reason;          /**< of the change or event this step; NONE if none */
    loco_manoeuvre_kind_t active_kind; /**< manoeuvre being executed (STOP when at rest) */
    loco_status_t request_status;      /**< of the last request handled (LOCO_OK: accepted) */
    uint32_t warnings;                 /**< LOCO_WARN_* of the last accepted request */
    float applied_scale;               /**< speed (m/s) or yaw rate (rad/s) commanded now */
    float applied_heading_rad;         /**< Ackermann heading commanded now */
    float progress;                    /**< rotation (rad) or distance (m) done of the active manoeuvre */
    loco_twist_t measured_twist;       /**< odometry of this step's telemetry (zero if unusable) */
    bool telemetry_ok;                 /**< this step's telemetry passed the checks */
    uint32_t rejected_requests;        /**< total requests rejected */
    uint32_t bad_telemetry_steps;      /**< total steps with bad telemetry */
    uint32_t fdir_mask;                /**< in FDIR: the faulty wheels that latched it (else 0) */
    uint32_t fdir_entries;             /**< times FDIR was latched */
    bool slip_valid;                   /**< the slip monitor has a current estimate */
    float slip_estimate;               /**< its latest estimate (0 when none) */
} loco_seq_output_t;

/**
 * Initialises the sequencer (state INIT, reason POWER_ON); copies rover and cfg.
 * @return LOCO_OK; LOCO_ERR_NULL; errors of loco_rover_validate;
 *         LOCO_ERR_BAD_CONFIG (cfg value out of range or not finite)
 */
loco_status_t loco_seq_init(loco_seq_t *seq, const loco_rover_t *rover, const loco_seq_config_t *cfg);

/**
 * One sequencer step.
 *
 * @param seq      initialised with loco_seq_init
 * @param dt_s     time since the previous step, 0 < *dt_s <= LOCO_SEQ_MAX_DT_S
 *                 (taken from memory: any bit pattern is judged, loco_float.h)
 * @param request  latest request (NULL: none); acted on when its id is new
 * @param tm       measured steering angles and wheel rates (ADE telemetry)
 * @param out      written on every return except LOCO_ERR_NULL; on an error
 *                 it holds the previous targets and the state is unchanged
 * @return LOCO_OK (also when a request was rejected or the telemetry was bad:
 *         see out->request_status and out->telemetry_ok); LOCO_ERR_NULL (seq,
 *         dt_s, tm or out);
 *         LOCO_ERR_BAD_DT; LOCO_ERR_INTERNAL (state was corrupted: the
 *         sequencer went to BRAKE)
 */
loco_status_t loco_seq_step(loco_seq_t *seq, const float *dt_s, const loco_request_t *request,
                            const loco_wheels_t *tm, loco_seq_output_t *out);

/**
 * Reports which wheels are faulty (bit i = wheel i, LOCO_ALL_WHEELS_MASK for
 * all); the next loco_seq_step acts on it (FDIR rule above). A level, not an
 * event: report it before every step.
 * @return LOCO_OK; LOCO_ERR_NULL; LOCO_ERR_BAD_PARAM (bits beyond the wheels;
 *         nothing changes)
 */
loco_status_t loco_seq_report_faults(loco_seq_t *seq, uint32_t faulty_wheels);

/**
 * Reports a visual-odometry pose sample (slip_monitor.h); the next
 * loco_seq_step hands it to the slip monitor (traction-loss rule above). An
 * event, not a level: report each sample once; a second report before the
 * step replaces the first. Its values are checked by the monitor.
 * @return LOCO_OK; LOCO_ERR_NULL
 */
loco_status_t loco_seq_report_vo(loco_seq_t *seq, const loco_vo_sample_t *sample);

/** Name of a state for logs ("unknown" if out of range). */
const char *loco_seq_state_name(loco_seq_state_t state);

/** Name of a reason for logs ("unknown" if out of range). */
const char *loco_seq_reason_name(loco_seq_reason_t reason);

#endif /* LOCO_SEQUENCER_H */
