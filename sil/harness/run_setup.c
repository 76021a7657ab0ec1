/*
 * run_setup.c — what a run is made of and how it ends: the two bus models
 * (flight: classic CAN 1 Mbit/s; I/O: CAN FD 1 Mbit/s arbitration, 5 Mbit/s
 * data, bus_sim.h), the output files, the nodes on the models, the bus
 * faults, the plant, the OBC emulator and, last, the transport that runs the
 * ADE nodes (node_transport.h). The order in which the nodes are attached is
 * the models' node order, which the logs depend on.
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "ade_filters.h"
#include "harness_prof.h"
#include "out_dir.h"
#include "run_state.h"

#define FLIGHT_BPS     1000000u
#define IO_NOMINAL_BPS 1000000u
#define IO_DATA_BPS    5000000u

const char *run_out_path(run_t *r, const char *name)
{
    snprintf(r->path, sizeof r->path, "%s/%s", r->opt->out_dir, name);
    return r->path;
}

/* Observers: one per bus so that each line carries its interface name. The
 * flight one also keeps the ADEs' status telemetry for the summary. */
static void log_flight(void *ctx, int src, const sil_frame_t *f, uint64_t t_end_ns)
{
    (void)src;
    run_t *r = ctx;
    const int prev = harness_prof_switch(PROF_LOG);
    if (r->logs_open) {
        canlog_write(&r->flight_log, t_end_ns, "flight", f);
    }
    ade_tm_watch_frame(&r->tm, f);
    harness_prof_switch(prev);
}

static void log_io(void *ctx, int src, const sil_frame_t *f, uint64_t t_end_ns)
{
    (void)src;
    const int prev = harness_prof_switch(PROF_LOG);
    canlog_write(ctx, t_end_ns, "io", f);
    harness_prof_switch(prev);
}

static int open_outputs(run_t *r, char *err, size_t errlen)
{
    if (!r->opt->out_dir) {
        sig_open(&r->sig, NULL);
        return 0;
    }
    if (out_dir_create(r->opt->out_dir) != 0) {
        snprintf(err, errlen, "%s: cannot create the output folder: %s", r->opt->out_dir, strerror(errno));
        return -1;
    }
    if (canlog_open(&r->flight_log, run_out_path(r, "flight.log")) != 0 ||
        (r->opt->io_log && canlog_open(&r->io_log, run_out_path(r, "io.log")) != 0)) {
        snprintf(err, errlen, "%s: %s", r->path, strerror(errno));
        return -1;
    }
    r->logs_open = true;
    r->w.flight_log = &r->flight_log;
    /* The I/O bus is the harness's own (plant <-> ADE): its log is ten times the flight bus's, so it
     * is written only when asked for (harness_options_t.io_log). */
    if (r->opt->io_log) {
        r->w.io_log = &r->io_log;
        sil_bus_set_observer(r->w.io_bus, log_io, &r->io_log);
    }
    if (sig_open_soil(&r->sig, run_out_path(r, "signals.csv"), r->sc->terrain.soil_on) != 0) {
        snprintf(err, errlen, "%s: %s", r->path, strerror(errno));
        return -1;
    }
    return 0;
}

static int attach_ade(run_t *r, node_attach_t *a, ade_side_t side)
{
    const char *nf = side == ADE_SIDE_L ? "ade_l" : "ade_r";
    if (can_port_bus_sim_open(&a->flight, &a->flight_sim, r->w.flight_bus, nf) != 0 ||
        can_port_bus_sim_open(&a->io, &a->io_sim, r->w.io_bus, nf) != 0) {
        return -1;
    }
    sil_filter_t flt[CMD_FILTERS], io_flt[ADE_IO_FILTERS];
    ade_flight_filters(side, flt);
    ade_io_filters(side, io_flt);
    sil_bus_set_filters(r->w.flight_bus, a->flight_sim.node, flt, CMD_FILTERS);
    sil_bus_set_filters(r->w.io_bus, a->io_sim.node, io_flt, ADE_IO_FILTERS);
    return 0;
}

/* The plant, both ADEs and the OBC on the models, in this order. */
static int attach_nodes(run_t *r, char *err, size_t errlen)
{
    if (can_port_bus_sim_open(&r->w.plant_port, &r->plant_sim, r->w.io_bus, "plant") != 0 ||
        attach_ade(r, &r->w.ade[0], ADE_SIDE_L) != 0 || attach_ade(r, &r->w.ade[1], ADE_SIDE_R) != 0 ||
        can_port_bus_sim_open(&r->obc_port, &r->obc_sim, r->w.flight_bus, "obc") != 0) {
        snprintf(err, errlen, "cannot attach the nodes to the buses");
        return -1;
    }
    r->w.obc_node = r->obc_sim.node;
    const sil_filter_t motor_flt[1] = { { 0x030, 0x7FE } };
    sil_bus_set_filters(r->w.io_bus, r->plant_sim.node, motor_flt, 1);
    return 0;
}

static int setup_faults(run_t *r, uint64_t run_seed, char *err, size_t errlen)
{
    const scenario_t *sc = r->sc;
    sil_bus_t *buses[2] = { r->w.flight_bus, r->w.io_bus };
    /* Each bus's own nominal rate, by index as the buses: the two are equal
     * today (1 Mbit/s), but each follows its own bus's definition. */
    const uint32_t nominal_bps[2] = { FLIGHT_BPS, IO_NOMINAL_BPS };
    for (int b = 0; b < 2 && sc->faults.count > 0; b++) {
        if (fi_injector_init(&r->fi[b], &sc->faults, b, buses[b], run_seed, nominal_bps[b]) != 0) {
            snprintf(err, errlen, "%s: cannot set up the bus faults", sc->path);
            return -1;
        }
        sil_bus_set_hook(buses[b], fi_hook, &r->fi[b]);
    }
    return 0;
}

static int create_plant_and_obc(run_t *r, uint64_t seed, char *err, size_t errlen)
{
    const scenario_t *sc = r->sc;
    plant_options_t po;
    plant_options_default(&po);
    po.step_s = sc->plant_step_s;
    po.quickstep_iterations = sc->quickstep_iterations;
    char perr[512];
    if (plant_create(&sc->rover, &sc->terrain, &sc->start, seed, &po, &r->plant, perr, sizeof perr) != 0) {
        snprintf(err, errlen, "%s: plant: %s", sc->path, perr);
        return -1;
    }
    obc_emu_config_t oc;
    obc_emu_config_from_script(&oc, &sc->script);
    oc.slip = &sc->slip;
    vo_sensor_init(&r->vo, &sc->vo, seed);
    if (obc_emu_create(&r->w.obc, &sc->rover, &oc, &r->obc_port, perr, sizeof perr) != 0) {
        snprintf(err, errlen, "%s: OBC emulator: %s", sc->path, perr);
        return -1;
    }
    return 0;
}

int run_setup(run_t *r, char *err, size_t errlen)
{
    const sil_bus_config_t fc = { "flight", FLIGHT_BPS, 0 }, ic = { "io", IO_NOMINAL_BPS, IO_DATA_BPS };
    r->w.sc = r->sc;
    r->w.vcan = r->opt->vcan;
    r->w.pil = r->opt->pil;
    r->w.out_dir = r->opt->out_dir;
    r->w.tm = &r->tm;
    r->w.flight_bus = sil_bus_create(&fc);
    r->w.io_bus = sil_bus_create(&ic);
    if (!r->w.flight_bus || !r->w.io_bus) {
        snprintf(err, errlen, "out of memory creating the buses");
        return -1;
    }
    if (open_outputs(r, err, errlen) != 0) {
        return -1;
    }
    sil_bus_set_observer(r->w.flight_bus, log_flight, r);
    const uint64_t seed = r->opt->seed_given ? r->opt->seed : r->sc->seed;
    if (attach_nodes(r, err, errlen) != 0 || setup_faults(r, seed, err, errlen) != 0 ||
        create_plant_and_obc(r, seed, err, errlen) != 0 || r->tp_ops->open(&r->tp, &r->w, err, errlen) != 0) {
        return -1;
    }
    plant_truth_t tr;
    plant_truth(r->plant, &tr);
    r->last_yaw = tr.yaw_rad;
    r->heading_unwrapped = tr.yaw_rad;
    return 0;
}

void run_teardown(run_t *r)
{
    node_transport_close(r->tp);
    r->tp = NULL;
    if (r->logs_open) {
        canlog_close(&r->flight_log);
        canlog_close(&r->io_log);
    }
    sig_close(&r->sig);
    if (r->w.obc && r->opt->out_dir) {
        FILE *fp = fopen(run_out_path(r, "obc_events.csv"), "w");
        if (fp) {
            obc_emu_write_events_csv(r->w.obc, fp);
            fclose(fp);
        }
    }
    obc_emu_destroy(r->w.obc);
    plant_destroy(r->plant);
    sil_bus_destroy(r->w.flight_bus);
    sil_bus_destroy(r->w.io_bus);
}
