/*
 * scenario_vo.h — a scenario's `visual_odometry:` and `slip_monitor:`
 * sections (issue 16): the OBC's visual-odometry sensor (simulated by the
 * harness from the plant's true pose, sil/harness/vo_sensor.h) and the
 * tuning of the sequencer's slip monitor (firmware/locomotion/slip_monitor.h).
 *
 *   visual_odometry:          optional; every key optional, defaults shown
 *     enabled: true           false: no VO sample reaches the OBC (the slip
 *                             monitor then never estimates nor fires)
 *     rate_hz: 1              (0, 50]: sample rate (ASSUMED, docs/design.md §"Slip monitor")
 *     noise_xy_m: 0.005       [0, 1]: Gaussian sigma of x and y per sample
 *     noise_yaw_deg: 0.2      [0, 10]: Gaussian sigma of the yaw per sample
 *     latency_s: 0            [0, 5]: capture to arrival at the OBC
 *   slip_monitor:             optional; over the rover's defaults (rover_loco.h)
 *     enabled: true
 *     threshold: 0.8          (0, 2]
 *     hold_s: 3               [0, 60]
 *     window_s: 4             (0, 60]
 *     min_distance_m: 0.02    (0, 10]
 *     min_rotation_deg: 1.15  (0, 170]
 *
 * Error contract: 0, or a negative YDOC_E... code with "file:line:column:
 * message" (naming the valid range) in err.
 */
#ifndef SCENARIO_VO_H
#define SCENARIO_VO_H

#include <stdbool.h>
#include <stddef.h>

#include "slip_monitor.h"
#include "yaml_doc.h"

typedef struct {
    bool enabled;
    double rate_hz;
    double noise_xy_m;
    double noise_yaw_rad;
    double latency_s;
} scenario_vo_t;

/* The defaults above. */
void scenario_vo_defaults(scenario_vo_t *vo);

/* Parses a `visual_odometry:` mapping over the defaults. */
int scenario_parse_vo(const ydoc_t *doc, const ydoc_node_t *m, scenario_vo_t *vo, char *err, size_t errlen);

/* Parses a `slip_monitor:` mapping over *slip (which holds the defaults). */
int scenario_parse_slip(const ydoc_t *doc, const ydoc_node_t *m, loco_slip_config_t *slip, char *err,
                        size_t errlen);

#endif /* SCENARIO_VO_H */
