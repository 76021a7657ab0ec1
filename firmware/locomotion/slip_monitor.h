/*
 * slip_monitor.h — traction-loss detection for the sequencer (issue 16): the
 * rover's progress measured by visual odometry (VO) compared with the
 * progress the wheels claim (odometry.h), over a sliding window.
 *
 * Why it exists: the ADE rate loops hold each wheel at its commanded rate
 * whatever the ground does (they see their encoders, not the ground), so a
 * rover whose wheels spin in place on a slope it cannot climb looks, to the
 * wheels and to the sequencer's dead reckoning, exactly like a rover that
 * drives. Only a measurement of the body's motion over the ground can tell
 * the two apart; VO gives one at a low rate (docs/design.md, "Slip monitor").
 *
 * Use, one monitor per sequencer (sequencer.c does this):
 *   - loco_slip_odometry() every step in MOVE with the step's wheel-odometry
 *     twist: integrates the wheels' planar pose;
 *   - loco_slip_vo() when a VO pose sample arrives: stores it with the wheel
 *     pose of that moment and forms the estimate over the window;
 *   - loco_slip_reset() whenever the rover is not in MOVE: the window starts
 *     afresh (braking, steering and rest carry no slip information).
 *
 * Estimate over the window (oldest stored sample o, newest n, both expressed
 * in the rover frame at o so that the heading drift of either source cancels):
 *   driving:     d_wheel = |wheel displacement|, d_vo = VO displacement along
 *                the wheel displacement; slip = 1 - d_vo / d_wheel
 *                (0: no slip, 1: wheels spin in place, > 1: sliding back);
 *   point turn:  the same with the rotations: slip = 1 - dyaw_vo / dyaw_wheel.
 * No estimate when fewer than two samples are stored, when the samples span
 * less than half the window, or when the wheels moved less than
 * min_distance_m (min_rotation_rad): at rest the ratio is noise over ~0.
 * The wheel pose paired with a sample is the one at its arrival: with a VO
 * latency L the wheel interval is the VO interval shifted by L (the same
 * length), which is exact in a steady state and delays detection by L.
 * The window holds at most LOCO_SLIP_RING samples (15 intervals): at VO rates
 * above 15 / window_s the effective window is shorter.
 *
 * Trigger: the estimate at or above `threshold` in every estimate for at
 * least hold_s (VO time, from the first estimate above) -> fired. An estimate
 * below, or none, re-arms the hold. The sequencer then latches its FDIR stop
 * with reason TRACTION_LOSS (sequencer.h).
 *
 * Plausibility: a twist beyond LOCO_SLIP_MAX_SPEED_MPS / _MAX_YAW_RATE_RADPS
 * or a VO sample with a non-finite or out-of-range value is refused
 * (LOCO_ERR_BAD_TELEMETRY) and changes nothing. The integrated pose is
 * re-based (window cleared) beyond LOCO_SLIP_MAX_POS_M.
 */
#ifndef LOCO_SLIP_MONITOR_H
#define LOCO_SLIP_MONITOR_H

#include "loco_types.h"

/** Samples kept in the window. */
#define LOCO_SLIP_RING 16U
/** Largest plausible wheel-odometry speed (m/s) and yaw rate (rad/s). */
#define LOCO_SLIP_MAX_SPEED_MPS      10.0f
#define LOCO_SLIP_MAX_YAW_RATE_RADPS 3.0f
/** Largest accepted |VO x|, |VO y| and integrated wheel position (m). */
#define LOCO_SLIP_MAX_POS_M 1.0e4f
/** Largest accepted VO time stamp (s). */
#define LOCO_SLIP_MAX_TIME_S 1.0e6f

/* Defaults (rover_loco.c fills them; docs/design.md "Slip monitor" says why):
 * slip 0.8 held for 3 s over a 4 s window. On the soft dry sand of the soil
 * scenarios a rover that still makes progress drives at slip 0.39 (ExoMars,
 * flat) to 0.73 (IVBB, flat) and 0.46-0.66 on 1-3 deg climbs; at 0.85 (4 deg)
 * it barely advances and from 5 deg on it slides back (slip 0.99). VO noise
 * of 5 mm per sample adds ~0.06 of slip noise at 3 cm/s over 4 s; the 3 s
 * hold (four 1 Hz estimates in a row) keeps a single noisy one from firing. */
#define LOCO_SLIP_DEFAULT_THRESHOLD        0.8f
#define LOCO_SLIP_DEFAULT_HOLD_S           3.0f
#define LOCO_SLIP_DEFAULT_WINDOW_S         4.0f
#define LOCO_SLIP_DEFAULT_MIN_DISTANCE_M   0.02f
#define LOCO_SLIP_DEFAULT_MIN_ROTATION_RAD 0.02f

/** Monitor tuning (part of loco_seq_config_t). All zero: disabled. */
typedef struct {
    bool enabled;           /**< false: the monitor never estimates nor fires */
    float threshold;        /**< (0, 2]: slip at or above which the hold runs */
    float hold_s;           /**< [0, 60]: how long the slip must stay above */
    float window_s;         /**< (0, 60]: the sliding window */
    float min_distance_m;   /**< (0, 10]: least wheel distance for an estimate */
    float min_rotation_rad; /**< (0, 3]: least wheel rotation for an estimate (point turn) */
} loco_slip_config_t;

/** A VO pose sample: time of capture and planar pose in the VO (world) frame. */
typedef struct {
    float t_s;     /**< [0, LOCO_SLIP_MAX_TIME_S], increasing */
    float x_m;     /**< |x| <= LOCO_SLIP_MAX_POS_M */
    float y_m;     /**< |y| <= LOCO_SLIP_MAX_POS_M */
    float yaw_rad; /**< [-pi, pi] */
} loco_vo_sample_t;

/** One stored sample: VO pose and the wheel-odometry pose at its arrival. */
typedef struct {
    loco_vo_sample_t vo;
    float odo_x_m;
    float odo_y_m;
    float odo_yaw_rad;
} loco_slip_sample_t;

/** Monitor state. Treat as opaque. */
typedef struct {
    loco_slip_config_t cfg;
    float odo_x_m; /**< wheel-odometry pose, integrated while in MOVE */
    float odo_y_m;
    float odo_yaw_rad; /**< kept in [-pi, pi] */
    loco_slip_sample_t ring[LOCO_SLIP_RING];
    uint32_t count; /**< samples stored (<= LOCO_SLIP_RING) */
    uint32_t head;  /**< index of the newest */
    bool over;      /**< the last estimate was at or above the threshold */
    float over_since_s;
    bool has_estimate; /**< the last sample gave an estimate */
    float slip;        /**< the last estimate (valid when has_estimate) */
    bool fired;
} loco_slip_monitor_t;

/** @return LOCO_OK; LOCO_ERR_NULL; LOCO_ERR_BAD_CONFIG (enabled and a value out of range or not finite) */
loco_status_t loco_slip_config_check(const loco_slip_config_t *cfg);

/** Initialises m with cfg (checked as loco_slip_config_check); on
 *  LOCO_ERR_BAD_CONFIG m is initialised too, disabled. */
loco_status_t loco_slip_init(loco_slip_monitor_t *m, const loco_slip_config_t *cfg);

/** Clears the window, the hold and the fired flag; the integrated pose restarts at 0. */
void loco_slip_reset(loco_slip_monitor_t *m);

/**
 * Integrates one step of wheel odometry (body twist, *dt_s in (0, 1], taken
 * from memory like every float input: any bit pattern is judged, loco_float.h).
 * @return LOCO_OK; LOCO_ERR_NULL (m, twist or dt_s); LOCO_ERR_BAD_DT;
 *         LOCO_ERR_BAD_TELEMETRY (twist not finite or beyond the plausibility
 *         limits; nothing changes)
 */
loco_status_t loco_slip_odometry(loco_slip_monitor_t *m, const loco_twist_t *twist, const float *dt_s);

/**
 * Stores a VO sample and updates the estimate and the trigger.
 * @param point_turn  the rotation form (point turns) instead of the distance form
 * @param fired       set to true when the monitor has fired (latched until reset)
 * @return LOCO_OK (also when disabled: nothing is stored); LOCO_ERR_NULL;
 *         LOCO_ERR_BAD_TELEMETRY (sample out of range or older than the newest
 *         stored; nothing changes)
 */
loco_status_t loco_slip_vo(loco_slip_monitor_t *m, const loco_vo_sample_t *s, bool point_turn, bool *fired);

#endif /* LOCO_SLIP_MONITOR_H */
