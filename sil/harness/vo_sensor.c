/*
 * vo_sensor.c — visual-odometry pose samples from plant truth (vo_sensor.h):
 * capture grid, noise stream and latency queue.
 */
#include "vo_sensor.h"

#include <math.h>
#include <string.h>

/* Mixed into the run seed so this stream differs from every other one. */
#define VO_STREAM_KEY 0x564F5F53454E534FULL /* "VO_SENSO" */

static uint64_t splitmix64(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

/* Uniform in (0, 1]: never 0, so the logarithm below is finite. */
static double uniform01(uint64_t *s)
{
    return ((double)(splitmix64(s) >> 11) + 1.0) / 9007199254740992.0;
}

/* Standard normal by Box-Muller (one value per call: simple, and the cost
 * is nothing at 1 Hz). */
static double gauss(uint64_t *s)
{
    const double u1 = uniform01(s), u2 = uniform01(s);
    return sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
}

void vo_sensor_init(vo_sensor_t *v, const scenario_vo_t *cfg, uint64_t run_seed)
{
    memset(v, 0, sizeof *v);
    v->cfg = *cfg;
    v->rng = run_seed ^ VO_STREAM_KEY;
    v->period_ns = (uint64_t)llround(1e9 / cfg->rate_hz);
    v->latency_ns = (uint64_t)llround(cfg->latency_s * 1e9);
}

static float wrap_pi(double a)
{
    return (float)atan2(sin(a), cos(a));
}

static void capture(vo_sensor_t *v, uint64_t t_ns, const plant_t *plant)
{
    plant_truth_t tr;
    plant_truth(plant, &tr);
    loco_vo_sample_t s;
    s.t_s = (float)((double)t_ns * 1e-9);
    s.x_m = (float)(tr.body_pos_m[0] + v->cfg.noise_xy_m * gauss(&v->rng));
    s.y_m = (float)(tr.body_pos_m[1] + v->cfg.noise_xy_m * gauss(&v->rng));
    s.yaw_rad = wrap_pi(tr.yaw_rad + v->cfg.noise_yaw_rad * gauss(&v->rng));
    if (v->count < VO_SENSOR_QUEUE) {
        const uint32_t i = (v->head + v->count) % VO_SENSOR_QUEUE;
        v->queue[i] = s;
        v->due_ns[i] = t_ns + v->latency_ns;
        v->count++;
    }
}

void vo_sensor_tick(vo_sensor_t *v, uint64_t t_ns, const plant_t *plant, obc_emu_t *obc)
{
    if (!v->cfg.enabled || plant == NULL || obc == NULL) {
        return;
    }
    if (t_ns >= v->next_capture_ns) {
        capture(v, t_ns, plant);
        v->next_capture_ns += v->period_ns;
    }
    while (v->count > 0U && v->due_ns[v->head] <= t_ns) {
        (void)obc_emu_vo_sample(obc, &v->queue[v->head]);
        v->delivered++;
        v->head = (v->head + 1U) % VO_SENSOR_QUEUE;
        v->count--;
    }
}
