/*
 * node_transport.h — how the ADE nodes (and, where the transport says so, the
 * OBC) of a run are run: one table of operations that the tick loop of
 * harness_run calls, whatever the nodes are (docs/design.md §4). Each
 * transport is one file under sil/harness/transport/:
 *   node_inproc.c  the two ADEs in this process (firmware/port/sil), on the
 *                  bus models; the default (--bus sim);
 *   node_vcan.c    the two ADEs as ade-fw processes over SocketCAN
 *                  (harness_vcan.h); the bus models stay as the mirror that
 *                  orders and times the frames, so the logs equal in-process;
 *   node_rt.c      the plant only, in real time (harness_rt.h): ADEs and OBC
 *                  are other processes on their own clocks, no bus model;
 *   node_pil.c     the two ADEs as the PIL image on emulated Cortex-M4F
 *                  boards, one QEMU each (pil_host.h), on the bus models.
 * A new way of running an ADE (an image on an emulated MCU, say) is one more
 * file that fills a node_transport_ops_t and one more case in
 * node_transport_select; the tick loop does not change.
 *
 * The harness owns the plant, the bus models, the logs and the in-process OBC
 * emulator and hands them to the transport as a node_wiring_t; the transport
 * owns the nodes. One tick k (t = k ms, horizon = t + 1 ms), in this order:
 *   1. tick_begin(k)                       e.g. wait for the wall clock;
 *   2. the harness sends the plant's frames of tick k (SENSORS_L, SENSORS_R,
 *      SIL_TICK) through *wiring.plant_port;
 *   3. exchange(k, horizon)                the nodes take what reached them
 *      and answer; afterwards the MOTOR frames of tick k are where
 *      take_motors finds them;
 *   4. take_motors(k, horizon, cmd)        applies the MOTOR frames to the
 *      plant's command, returns the sides heard (bit 0 ADE-L, bit 1 ADE-R;
 *      a side missing is a deadline miss: the harness switches its bridges off);
 *   5. obc_step(t, horizon)                the OBC's share of the tick;
 *   6. the harness steps the plant 1 ms and records.
 *
 * Error contract: open returns 0 and a transport, or -1, no transport and one
 * line in err (the transport has released whatever it had taken); exchange
 * returns 0, or -1 with one line in err when the nodes cannot be reached any
 * more (the run then ends with HARNESS_ERROR). Every other operation cannot
 * fail. The harness calls no operation but open on a transport that failed to
 * open; the node_transport_* wrappers below take a NULL transport (none was
 * opened) and then do nothing or return the neutral value.
 */
#ifndef NODE_TRANSPORT_H
#define NODE_TRANSPORT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "ade_port_sil.h"
#include "ade_tm_watch.h"
#include "bus_sim.h"
#include "can_port.h"
#include "can_port_bus_sim.h"
#include "canlog.h"
#include "harness_vcan.h"
#include "json_out.h"
#include "obc_emu.h"
#include "pil_options.h"
#include "plant.h"
#include "scenario.h"

/* An ADE node's attachment to both bus models (by the harness, for every transport). */
typedef struct {
    can_port_bus_sim_t flight_sim, io_sim;
    can_port_t flight, io;
} node_attach_t;

/* What the harness built for the run and lends the transport for its lifetime. */
typedef struct {
    const scenario_t *sc;
    const harness_vcan_options_t *vcan; /* the SocketCAN options; NULL in-process */
    const pil_options_t *pil;           /* --ade pil (node_pil.c): the boards; NULL otherwise */
    const char *out_dir;                /* NULL: nothing written */
    sil_bus_t *flight_bus, *io_bus;     /* the bus models */
    node_attach_t ade[2];               /* ADE-L, ADE-R on the models */
    int obc_node;                       /* the in-process OBC's node on the flight model */
    obc_emu_t *obc;                     /* the in-process OBC emulator */
    can_port_t plant_port;              /* the plant's I/O port: a transport without the
                                             bus models replaces it in open */
    canlog_t *flight_log, *io_log;      /* NULL when no logs are written */
    ade_tm_watch_t *tm;                 /* every flight frame seen goes here */
} node_wiring_t;

/* Real-time figures of a transport for harness_result_t. */
typedef struct {
    uint64_t late_ticks; /* ticks that started more than 1 ms late */
    double worst_lag_us;
    bool wire_load; /* no bus model: the loads below are of the wire */
    double flight_load_percent, io_load_percent;
} node_timing_t;

typedef struct node_transport node_transport_t;

typedef struct {
    const char *name;
    bool obc_in_process; /* obc_step steps wiring.obc (false: the OBC is elsewhere) */
    int (*open)(node_transport_t **out, node_wiring_t *w, char *err, size_t errlen);
    void (*tick_begin)(node_transport_t *t, uint32_t tick);
    int (*exchange)(node_transport_t *t, uint32_t tick, uint64_t horizon, char *err, size_t errlen);
    unsigned (*take_motors)(node_transport_t *t, uint32_t tick, uint64_t horizon, plant_command_t *cmd);
    void (*obc_step)(node_transport_t *t, uint64_t t_ns, uint64_t horizon);
    /* The in-process ADE of side (0 L, 1 R); NULL when it runs elsewhere. */
    const ade_port_sil_t *(*ade_port)(const node_transport_t *t, int side);
    void (*timing)(const node_transport_t *t, node_timing_t *out);
    /* The transport's members of summary.json, at the writer's position (may write none). */
    void (*summary_json)(const node_transport_t *t, json_out_t *j);
    /* Ends the nodes, writes the transport's report (out_dir/vcan.txt or stderr), frees t. */
    void (*close)(node_transport_t *t);
} node_transport_ops_t;

/* Every transport's state begins with this (set by its open). */
struct node_transport {
    const node_transport_ops_t *ops;
    node_wiring_t *w;
};

extern const node_transport_ops_t node_inproc_ops, node_vcan_ops, node_rt_ops, node_pil_ops;

/* The transport of the options: in-process (both NULL), vcan, the plant-only real time (external_obc),
 * or the PIL boards (pil, issue 15). */
const node_transport_ops_t *node_transport_select(const harness_vcan_options_t *vcan,
                                                  const pil_options_t *pil);

/* NULL-safe wrappers (see the error contract above). */
const ade_port_sil_t *node_transport_ade_port(const node_transport_t *t, int side);
void node_transport_timing(const node_transport_t *t, node_timing_t *out);
void node_transport_summary_json(const node_transport_t *t, json_out_t *j);
void node_transport_close(node_transport_t *t);

#endif /* NODE_TRANSPORT_H */
