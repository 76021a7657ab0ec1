/*
 * lockstep_loop.c — the tick loop of a run (harness.h has the tick sequence):
 * per 1 ms tick the plant's frames out, the nodes' exchange through the
 * transport (node_transport.h), the MOTOR frames in (a side missing is a
 * deadline miss: its bridges are off for the tick), the OBC's share, 1 ms of
 * plant, then the observer and the record. The loop is the same whatever
 * runs the nodes; only the transport's operations differ.
 */
#include <stdio.h>
#include <unistd.h>

#include "harness_prof.h"
#include "plant_io.h"
#include "run_state.h"

/* SENSORS_L, SENSORS_R, SIL_TICK of tick k through the plant's port at t. */
static void send_plant_frames(run_t *r, uint32_t tick, uint64_t t)
{
    sil_frame_t f[PLANT_IO_TICK_FRAMES];
    const size_t n = plant_io_tick_frames(r->plant, tick, f);
    for (size_t i = 0; i < n; i++) {
        can_port_send(&r->w.plant_port, &f[i], t);
    }
}

/* Bus faults on the plant (fault_inject.h), then 1 ms of plant with the commands of tick k. */
static int step_plant(run_t *r, uint64_t k, uint64_t t, bool *plant_failed, char *err, size_t errlen)
{
    const scenario_t *sc = r->sc;
    char perr[256];
    harness_prof_switch(PROF_PLANT);
    if (sc->faults.count > 0 && fi_plant_tick(&r->fi[0], r->plant, t, perr, sizeof perr) != 0) {
        snprintf(err, errlen, "%s: plant fault at t = %.3f s: %s", sc->path, (double)k * 1e-3, perr);
        return -1;
    }
    if (plant_step(r->plant, &r->cmd, 1e-3, perr, sizeof perr) != 0) {
        snprintf(err, errlen, "%s: plant step failed at t = %.3f s: %s", sc->path, (double)k * 1e-3, perr);
        *plant_failed = true;
        return -1;
    }
    return 0;
}

int run_one_tick(run_t *r, uint64_t k, bool *plant_failed, char *err, size_t errlen)
{
    node_transport_t *tp = r->tp;
    const node_transport_ops_t *ops = tp->ops;
    const uint64_t t = k * HARNESS_TICK_NS, horizon = t + HARNESS_TICK_NS;
    harness_prof_switch(PROF_BUS);
    ops->tick_begin(tp, (uint32_t)k);
    send_plant_frames(r, (uint32_t)k, t);
    if (ops->exchange(tp, (uint32_t)k, horizon, err, errlen) != 0) {
        return -1;
    }
    const unsigned got = ops->take_motors(tp, (uint32_t)k, horizon, &r->cmd);
    if (got != PLANT_IO_SIDE_BITS) {
        r->deadline_misses++;
        plant_io_bridges_off(&r->cmd, (~got) & PLANT_IO_SIDE_BITS);
    }
    vo_sensor_tick(&r->vo, t, r->plant, r->w.obc);
    ops->obc_step(tp, t, horizon);
    if (step_plant(r, k, t, plant_failed, err, errlen) != 0) {
        return -1;
    }
    r->ticks = k + 1;
    if (r->opt->observe) {
        run_observe(r, k);
    }
    harness_prof_switch(PROF_LOG);
    if ((k + 1) % r->sc->record_period_ms == 0) {
        run_record(r, (double)(k + 1) * 1e-3);
    }
    return 0;
}

static void show_progress(const run_t *r, uint64_t k, double wall0, double *next_progress)
{
    const scenario_t *sc = r->sc;
    if ((double)k * 1e-3 >= *next_progress) {
        const double w = harness_now_s() - wall0;
        fprintf(stderr, "\r  %s  t = %7.1f / %.1f s   %6.1fx real time ", sc->name, (double)k * 1e-3,
                sc->duration_s, w > 0 ? (double)k * 1e-3 / w : 0.0);
        *next_progress += 1.0;
    }
}

harness_status_t run_ticks(run_t *r, uint64_t n_ticks, double wall0, bool *interrupted, bool *plant_failed,
                           char *err, size_t errlen)
{
    const harness_options_t *opt = r->opt;
    double next_progress = 0.0;
    for (uint64_t k = 0; k < n_ticks; k++) {
        if (opt->stop && *opt->stop) {
            *interrupted = true;
            break;
        }
        if (run_one_tick(r, k, plant_failed, err, errlen) != 0) {
            return HARNESS_ERROR;
        }
        harness_prof_switch(PROF_OTHER);
        if (opt->slow_us_per_tick) {
            usleep(opt->slow_us_per_tick);
        }
        if (opt->progress) {
            show_progress(r, k, wall0, &next_progress);
        }
    }
    return HARNESS_PASS;
}
