/*
 * fault_inject.h — bus faults of a SIL scenario, applied by the simulated
 * bus's fault hook (bus_sim.h) to the frames that win arbitration.
 *
 * Scenario key `faults:`, a list of:
 *   - kind: drop | delay | duplicate | corrupt | masquerade
 *     bus: flight | io            (default flight)
 *     source: obc | ade_l | ade_r | plant | any   (default any: the sending node)
 *     id: 0x100, id_mask: 0x7F0   (optional: frames with (id & mask) == (ID & mask))
 *     start_s: 20, duration_s: 5  (active window; duration default: to the end)
 *     probability: 1.0            (chance per matching frame, seeded)
 *     bits: 2                     (corrupt: how many distinct data bits to flip, 1..64)
 *     delay_ms: 5                 (delay: how late the frame is sent again)
 *     new_id: 0x103               (masquerade: the identifier the frame is sent with)
 *     seed: 7                     (optional; mixed with the run's seed)
 * Corruption models errors that escape the CAN CRC (a gateway, a memory
 * fault): the flipped bits reach the receivers, whose end-to-end check must
 * catch them. Delayed and duplicated copies are sent by an extra "fault" node,
 * so they never block the sender's queue. Dropped frames never reach the wire
 * (and so are not in the logs).
 */
#ifndef FAULT_INJECT_H
#define FAULT_INJECT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "bus_sim.h"
#include "yaml_doc.h"

typedef enum {
    FI_DROP = 0,
    FI_DELAY,
    FI_DUPLICATE,
    FI_CORRUPT,
    FI_MASQUERADE,
    FI_KIND_COUNT
} fi_kind_t;

typedef struct {
    fi_kind_t kind;
    int bus;                 /* 0 flight, 1 io */
    char source[16];         /* node name, or "any" */
    uint32_t id, id_mask;    /* id_mask 0: every identifier */
    uint64_t start_ns, end_ns;
    double probability;
    unsigned bits;
    uint64_t delay_ns;
    uint32_t new_id;
    uint64_t seed;
    unsigned line;
} fi_fault_t;

typedef struct {
    fi_fault_t *items;
    size_t count;
} fi_list_t;

/* Per-fault counters of a run. */
typedef struct {
    uint64_t matched;        /* frames in the window that matched source and id */
    uint64_t applied;        /* of those, the ones the fault acted on */
} fi_stats_t;

/* The injector of one bus: install with sil_bus_set_hook(bus, fi_hook, inj). */
typedef struct {
    const fi_list_t *faults;
    int bus_index;
    sil_bus_t *bus;
    int fault_node;          /* node that sends delayed and duplicated copies */
    uint64_t rng[16];        /* one generator per fault (up to 16 faults per bus) */
    fi_stats_t stats[16];
} fi_injector_t;

const char *fi_kind_name(fi_kind_t k);

/* Parses a `faults:` sequence; duration_s bounds the windows. */
int fi_parse(const ydoc_t *doc, const ydoc_node_t *seq, double duration_s, fi_list_t *out,
             char *err, size_t errlen);
void fi_list_free(fi_list_t *l);

/* Prepares the injector of bus_index for run_seed; attaches the "fault" node
 * when a fault of that bus needs one. 0, or -1 (more than 16 faults on a bus,
 * or no node left). */
int fi_injector_init(fi_injector_t *inj, const fi_list_t *faults, int bus_index, sil_bus_t *bus,
                     uint64_t run_seed);

/* bus_sim fault hook (ctx = fi_injector_t). */
sil_hook_action_t fi_hook(void *ctx, int src_node, sil_frame_t *frame, uint64_t t_start_ns);

#endif /* FAULT_INJECT_H */
