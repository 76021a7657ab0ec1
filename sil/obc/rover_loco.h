/*
 * rover_loco.h — the locomotion view of a rover file: rover_model_t (the
 * YAML of sil/rovers/) turned into what the locomotion library
 * (firmware/locomotion/) and the OBC's axis commands need.
 *
 * Mapping (rover file key -> locomotion field):
 *   geometry.track_m, front_m, rear_m, wheel_radius_m -> loco_geometry_t
 *   locomotion.ackermann_speed_at      -> speed_ref (cm | virtual_wheel)
 *   locomotion.max_heading_deg         -> limits.max_heading_rad
 *   locomotion.max_speed_mps           -> limits.max_speed_mps
 *   locomotion.max_crab_deg            -> limits.max_crab_angle_rad
 *   locomotion.crab_speed_mps          -> limits.max_crab_speed_mps
 *   locomotion.max_yaw_rate_degps      -> limits.max_yaw_rate_radps
 *   locomotion.steer_joint_limit_rad   -> limits.max_steer_rad, capped at pi/2
 *                                         (the IK folds every angle into
 *                                         [-pi/2, pi/2] anyway)
 *   locomotion.steer_tolerance_deg     -> seq.steer_tolerance_rad
 *   locomotion.speed_rate_limit_mps2   -> seq.max_accel_mps2
 *   locomotion.heading_rate_limit_degps-> seq.max_heading_rate_radps
 *   locomotion.max_steer_rate_radps / max_steer_accel_radps2 -> STR command limits
 *   locomotion.max_wheel_accel_radps2  -> DRV command acceleration limit
 * Values the rover file does not carry (stated assumptions):
 *   limits.crab_forward_only = true (IVBB behaviour, docs/reference.md §1; both
 *     shipped rovers use the IVBB crab limits);
 *   limits.max_wheel_rate_radps = the ADE's default DRV rate_max_radps
 *     (axis_params_default), i.e. the largest rate the ADE accepts;
 *   seq.max_yaw_accel_radps2 = speed_rate_limit_mps2 / distance of the
 *     farthest wheel from the rover origin, so a point turn ramps its wheels
 *     no faster than a straight drive does;
 *   seq.bad_telemetry_limit = ROVER_LOCO_BAD_TM_STEPS;
 *   seq.slip = the slip monitor on, at the defaults of slip_monitor.h
 *     (rover_loco_slip_defaults; a scenario's slip_monitor: overrides them).
 *
 * Error contract: 0 on success; -1 and one line in err (naming the rover file
 * and the first problem) when the result fails loco_rover_validate or a
 * sequencer value is out of range. Nothing printed; out written only on 0.
 */
#ifndef ROVER_LOCO_H
#define ROVER_LOCO_H

#include <stddef.h>

#include "loco_types.h"
#include "rover_model.h"
#include "sequencer.h"

/** Consecutive OBC steps of unusable telemetry before a moving rover brakes. */
#define ROVER_LOCO_BAD_TM_STEPS 4U

typedef struct {
    loco_rover_t rover;       /**< geometry, limits, Ackermann speed reference */
    loco_seq_config_t seq;    /**< sequencer tuning */
    float steer_rate_radps;   /**< STR command RateLimit */
    float steer_accel_radps2; /**< STR command AccelLimit */
    float wheel_rate_radps;   /**< DRV command RateLimit (= limits.max_wheel_rate_radps) */
    float wheel_accel_radps2; /**< DRV command AccelLimit */
} rover_loco_t;

/** The slip monitor's default tuning: on, LOCO_SLIP_DEFAULT_* (slip_monitor.h). */
void rover_loco_slip_defaults(loco_slip_config_t *slip);

/** Builds the locomotion view of cfg (see the mapping above). */
int rover_loco_from_config(const rover_model_t *cfg, rover_loco_t *out, char *err, size_t errlen);

#endif /* ROVER_LOCO_H */
