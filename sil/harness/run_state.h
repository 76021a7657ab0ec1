/*
 * run_state.h — the state of one harness_run, shared by the files of the
 * harness that set it up (run_setup.c), tick it (lockstep_loop.c), record it
 * (run_record.c) and summarise it (summary.c); not an API outside
 * sil/harness. The nodes are run by a transport (node_transport.h), which is
 * lent the wiring in w.
 */
#ifndef RUN_STATE_H
#define RUN_STATE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "harness.h"
#include "node_transport.h"
#include "signals.h"
#include "vo_sensor.h"

#define HARNESS_TICK_NS 1000000ull

typedef struct {
    const scenario_t *sc;
    const harness_options_t *opt;
    node_wiring_t w; /* buses, node attachments, plant port, OBC, logs */
    canlog_t flight_log, io_log;
    bool logs_open;
    can_port_bus_sim_t plant_sim, obc_sim;
    can_port_t obc_port;
    const node_transport_ops_t *tp_ops; /* the transport of the options (set before setup) */
    node_transport_t *tp;               /* NULL until it opened */
    plant_t *plant;
    plant_command_t cmd;
    sig_table_t sig;
    fi_injector_t fi[2]; /* bus faults: [0] flight, [1] I/O */
    double heading_unwrapped, last_yaw;
    uint64_t deadline_misses;
    uint64_t ticks;
    char path[1024];
    ade_tm_watch_t tm; /* the ADEs' own ADE_STATUS / ADE_ERRORS (summary counters) */
    vo_sensor_t vo;    /* the OBC's visual odometry (issue 16) */
} run_t;

/* out_dir/name, in r->path (valid until the next call). */
const char *run_out_path(run_t *r, const char *name);

/* Buses, logs, nodes, faults, plant, OBC, then the transport. 0, or -1 with one line in err. */
int run_setup(run_t *r, char *err, size_t errlen);

/* Closes the transport and every output; frees what setup made (safe after a failed setup). */
void run_teardown(run_t *r);

/* A row of signals at t_s (the plant's truth, the OBC's targets). */
void run_record(run_t *r, double t_s);

/* The per-tick observer's call for tick k (harness.h harness_tick_view_t). */
void run_observe(run_t *r, uint64_t k);

/* Tick k alone (harness.h's tick sequence); run_ticks calls it for every k,
 * harness_session.c one at a time. 0, or -1 with one line in err. */
int run_one_tick(run_t *r, uint64_t k, bool *plant_failed, char *err, size_t errlen);

/* The ticks of the run, until n_ticks, an error or *opt->stop (then *interrupted). */
harness_status_t run_ticks(run_t *r, uint64_t n_ticks, double wall0, bool *interrupted, bool *plant_failed,
                           char *err, size_t errlen);

/* out_dir/summary.json (docs/design.md §4). */
void write_summary(run_t *r, const harness_result_t *res, const expect_result_t *er, bool interrupted,
                   const char *error_text, uint64_t seed);

#endif /* RUN_STATE_H */
