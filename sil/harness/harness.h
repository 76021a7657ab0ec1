/*
 * harness.h — one SIL run: the ODE plant, two ADE firmware instances and the
 * OBC emulator, coupled over two simulated CAN buses in deterministic lockstep
 * (docs/design.md §4), with logs, signals, expectations and a summary. How the
 * nodes are run (in-process, ade-fw over SocketCAN, the plant only in real
 * time) is the transport's business (node_transport.h); the tick loop is one.
 *
 * Each 1 ms tick k (t = k ms), in this order:
 *   1. the plant node sends SENSORS_L, SENSORS_R (the readings at t), then
 *      SIL_TICK(k) on the I/O bus;
 *   2. each ADE takes the flight-bus frames that reached it and, on SIL_TICK,
 *      runs exactly one ade_step (ade_port_sil.h), sends its flight frames and
 *      then its MOTOR frame, the "done" of the tick (the transport's exchange);
 *   3. the plant node collects both MOTOR frames of tick k (a missing one is a
 *      deadline miss: the bridges of that ADE are switched off for the tick);
 *   4. the OBC emulator steps (it does work only when its periods are due);
 *   5. the plant advances 1 ms (in ODE sub-steps of rates.plant_step_ms) with
 *      the motor commands of tick k;
 *   6. every record period a row of signals is recorded.
 * Both buses use the bit-timing model of bus_sim.h (flight: classic CAN
 * 1 Mbit/s; I/O: CAN FD 1 Mbit/s arbitration, 5 Mbit/s data), so frame times
 * in the logs, bus load and latencies are those of real buses. A run is a pure
 * function of the scenario and the seed.
 *
 * Outputs in out_dir (created if missing): flight.log, io.log (candump -l;
 * when io_log is set), signals.csv, obc_events.csv, summary.json; the plots and report.html are
 * made by sil/tools/report.py when the Python tools are installed. Every file
 * is flushed and closed however the run ends (expectation failed, plant
 * unstable, interrupted).
 *
 * Plant-only real time (vcan->external_obc, harness_rt.h): the ADEs and the
 * OBC are other processes on their own clocks; each wall-clock millisecond the
 * harness sends SENSORS_L/R, takes the latest MOTOR frame of each side and
 * steps the plant, and logs the frames it sees on the interfaces (kernel
 * timestamps). There is no OBC here, so the signals' OBC columns (targets,
 * sequencer state) stay at their initial values, and bus faults, which need
 * the bus model, are refused.
 */
#ifndef HARNESS_H
#define HARNESS_H

#include <signal.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "ade.h"
#include "fault_inject.h"
#include "ade_tm_watch.h"
#include "harness_vcan.h"
#include "pil_options.h"
#include "obc_emu.h"
#include "plant.h"
#include "scenario.h"

/*
 * Per-tick observer (optional, harness_options_t.observe): called once per
 * 1 ms tick k, after step 5 (the plant step), with the state at t = (k+1) ms.
 * Everything is read-only and valid only during the call. In-process ADEs
 * only: ade[] is NULL with --bus vcan. The observer must not change the run
 * (a run with an observer gives the same logs as one without); it costs one
 * plant_truth() per tick, so it is off (NULL) by default. ade-sil campaign
 * (campaign_observe.h) is its user.
 */
typedef struct {
    uint64_t tick;                  /* k */
    double t_s;                     /* (k + 1) * 1 ms */
    const plant_truth_t *truth;     /* plant truth after the step */
    const plant_command_t *motor;   /* motor commands applied in the step */
    const loco_wheels_t *targets;   /* OBC's commanded steering / rates (NULL before the first) */
    const obc_emu_t *obc;           /* events, telemetry, counters */
    const ade_t *ade[2];            /* ADE-L, ADE-R (public ade.h structs); NULL out of process */
    uint32_t stale_sensor_ticks[2]; /* SIL_TICKs without that tick's SENSORS_* (per ADE port) */
    uint64_t deadline_misses;       /* ticks with a MOTOR frame missing (bridges off) */
    const fi_injector_t *fi[2];     /* bus-fault injectors, flight and I/O (stats[]) */
} harness_tick_view_t;

typedef void (*harness_observe_fn)(void *ctx, const harness_tick_view_t *view);

typedef struct {
    const char *out_dir; /* NULL: nothing written */
    bool seed_given;
    uint64_t seed;               /* overrides the scenario's when seed_given */
    bool progress;               /* progress line on stderr */
    bool report;                 /* run sil/tools/report.py at the end */
    bool io_log;                 /* write io.log, the harness's own I/O bus (default true here;
                                  * `ade-sil run` writes it on request, --io-log: issue 20) */
    bool quiet;                  /* no expectation table on stdout */
    uint32_t slow_us_per_tick;   /* sleep this long each tick (determinism checks) */
    volatile sig_atomic_t *stop; /* set asynchronously to end the run early */
    /* NULL: the ADEs run in-process. Else they are ade-fw processes on SocketCAN
     * (harness_vcan.h); the bus models stay as the mirror that orders and times
     * the frames, so the logs are the same as in-process. */
    const harness_vcan_options_t *vcan;
    /* Non-NULL (--ade pil, issue 15): the ADEs are the PIL image on emulated
     * Cortex-M4F boards (node_pil.c), on the bus models as in-process. */
    const pil_options_t *pil;
    harness_observe_fn observe; /* NULL: no per-tick observer (see above) */
    void *observe_ctx;
} harness_options_t;

typedef enum {
    HARNESS_PASS = 0,  /* every expectation held */
    HARNESS_FAIL = 1,  /* the run completed, an expectation failed */
    HARNESS_ERROR = 2, /* the run could not be set up or completed */
    HARNESS_INTERRUPTED = 3
} harness_status_t;

typedef struct {
    harness_status_t status;
    size_t expectations, failed;
    double sim_s, wall_s, rtf;
    double flight_load_percent, io_load_percent;
    uint64_t deadline_misses;
    bool plant_failed; /* HARNESS_ERROR because plant_step failed (unstable) mid-run */
    /* What each ADE reported in its last ADE_STATUS / ADE_ERRORS on the flight bus
     * (every transport; ade_tm_watch.h), and the harness's own real-time timing
     * (--bus vcan --realtime: ticks that started more than 1 ms late, worst lag). */
    ade_tm_side_t ade_tm[2];
    uint64_t late_ticks;
    double worst_lag_us;
} harness_result_t;

void harness_options_default(harness_options_t *o);

/* Runs sc. Returns the status (also in res); on HARNESS_ERROR err has one line. */
harness_status_t harness_run(const scenario_t *sc, const harness_options_t *opt, harness_result_t *res,
                             char *err, size_t errlen);

/* Runs argv[0] (a path) with argv, its stdout to /dev/null, and waits for it:
 * its exit status, or -1 if it did not exit. No shell: the paths go to the program as
 * they are, whatever characters they hold. The report, the campaign page and the
 * sweep plot run their Python tools through it. */
int harness_run_tool(char *const argv[]);

#define ADE_SIL_VERSION "0.1.0"

#endif /* HARNESS_H */
