/*
 * vo_sensor.h — the OBC's visual-odometry sensor (issue 16), simulated from
 * the plant's true planar pose: sampled at the scenario's rate (scenario_vo.h)
 * on a fixed grid from t = 0, with seeded Gaussian noise on x, y and yaw, and
 * delivered to the OBC (obc_emu_vo_sample) after the latency.
 *
 * Why visual odometry and not an IMU: a rover at a few cm/s cannot integrate
 * an accelerometer into a ground speed (bias and noise swamp a 3 cm/s signal
 * within seconds), while a camera pose fix measures displacement over the
 * ground directly, and the ExoMars rover localises itself visually while it
 * drives (docs/design.md "Slip monitor").
 *
 * Noise: white, per sample (a pose fix against the scene, not a random walk),
 * from a generator of its own (splitmix64 seeded with the run seed mixed with
 * a constant of this stream), so the plant's sensor noise and every other
 * output of a run are untouched by it. Deterministic: a pure function of the
 * seed and the plant's trajectory.
 */
#ifndef VO_SENSOR_H
#define VO_SENSOR_H

#include <stdint.h>

#include "obc_emu.h"
#include "plant.h"
#include "scenario_vo.h"

/** Samples in flight (latency_s * rate_hz <= 5 * 50). */
#define VO_SENSOR_QUEUE 256U

typedef struct {
    scenario_vo_t cfg;
    uint64_t rng;
    uint64_t period_ns, latency_ns, next_capture_ns;
    loco_vo_sample_t queue[VO_SENSOR_QUEUE];
    uint64_t due_ns[VO_SENSOR_QUEUE];
    uint32_t head, count;
    uint64_t delivered; /**< samples handed to the OBC */
} vo_sensor_t;

/** Sets up the sensor (disabled when cfg->enabled is false). */
void vo_sensor_init(vo_sensor_t *v, const scenario_vo_t *cfg, uint64_t run_seed);

/** At tick time t_ns: captures a sample when one is due (plant truth now),
 *  and hands every sample whose latency has passed to the OBC. */
void vo_sensor_tick(vo_sensor_t *v, uint64_t t_ns, const plant_t *plant, obc_emu_t *obc);

#endif /* VO_SENSOR_H */
