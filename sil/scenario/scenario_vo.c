/*
 * scenario_vo.c — the `visual_odometry:` and `slip_monitor:` sections of a
 * scenario (scenario_vo.h): each key over its default, every number checked
 * against its range by the YAML reader so the error names file:line:column
 * and the valid range.
 */
#include "scenario_vo.h"

#include <math.h>

#define DEG2RAD (M_PI / 180.0)

void scenario_vo_defaults(scenario_vo_t *vo)
{
    vo->enabled = true;
    vo->rate_hz = 1.0;
    vo->noise_xy_m = 0.005;
    vo->noise_yaw_rad = 0.2 * DEG2RAD;
    vo->latency_s = 0.0;
}

int scenario_parse_vo(const ydoc_t *doc, const ydoc_node_t *m, scenario_vo_t *vo, char *err, size_t errlen)
{
    static const char *const keys[] = { "enabled", "rate_hz", "noise_xy_m", "noise_yaw_deg", "latency_s" };
    double yaw_deg = vo->noise_yaw_rad / DEG2RAD;
    int rc = ydoc_check_keys(doc, m, keys, sizeof keys / sizeof keys[0], err, errlen);
    if (rc == 0) {
        rc = ydoc_opt_bool(doc, m, "enabled", vo->enabled, &vo->enabled, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_double(doc, m, "rate_hz", 1e-3, 50.0, vo->rate_hz, &vo->rate_hz, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_double(doc, m, "noise_xy_m", 0.0, 1.0, vo->noise_xy_m, &vo->noise_xy_m, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_double(doc, m, "noise_yaw_deg", 0.0, 10.0, yaw_deg, &yaw_deg, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_double(doc, m, "latency_s", 0.0, 5.0, vo->latency_s, &vo->latency_s, err, errlen);
    }
    vo->noise_yaw_rad = yaw_deg * DEG2RAD;
    return rc;
}

/* One float key of the slip monitor, over its current value. */
static int slip_key(const ydoc_t *doc, const ydoc_node_t *m, const char *key, double lo, double hi, float *v,
                    char *err, size_t errlen)
{
    double d = (double)*v;
    const int rc = ydoc_opt_double(doc, m, key, lo, hi, d, &d, err, errlen);
    *v = (float)d;
    return rc;
}

int scenario_parse_slip(const ydoc_t *doc, const ydoc_node_t *m, loco_slip_config_t *slip, char *err,
                        size_t errlen)
{
    static const char *const keys[] = { "enabled",  "threshold",      "hold_s",
                                        "window_s", "min_distance_m", "min_rotation_deg" };
    float rot_deg = (float)((double)slip->min_rotation_rad / DEG2RAD);
    int rc = ydoc_check_keys(doc, m, keys, sizeof keys / sizeof keys[0], err, errlen);
    if (rc == 0) {
        rc = ydoc_opt_bool(doc, m, "enabled", slip->enabled, &slip->enabled, err, errlen);
    }
    if (rc == 0) {
        rc = slip_key(doc, m, "threshold", 1e-3, 2.0, &slip->threshold, err, errlen);
    }
    if (rc == 0) {
        rc = slip_key(doc, m, "hold_s", 0.0, 60.0, &slip->hold_s, err, errlen);
    }
    if (rc == 0) {
        rc = slip_key(doc, m, "window_s", 1e-3, 60.0, &slip->window_s, err, errlen);
    }
    if (rc == 0) {
        rc = slip_key(doc, m, "min_distance_m", 1e-4, 10.0, &slip->min_distance_m, err, errlen);
    }
    if (rc == 0) {
        rc = slip_key(doc, m, "min_rotation_deg", 0.01, 170.0, &rot_deg, err, errlen);
    }
    slip->min_rotation_rad = (float)((double)rot_deg * DEG2RAD);
    return rc;
}
