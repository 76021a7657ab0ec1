/*
 * ade_fmu_tx.h — the OBC's side of the flight bus as ade.fmu plays it: the
 * command content given as FMU inputs becomes OBC_HEARTBEAT, NODE_CMD_* and
 * CMD_* frames, encoded from can_db/flight.dbc (hostlib/can/dbc_meta.h, the
 * same encoding the OBC emulator uses) and E2E-protected (e2e.h) with one
 * alive counter per CAN ID, so the firmware's receive path checks them as it
 * checks the OBC's.
 */
#ifndef ADE_FMU_TX_H
#define ADE_FMU_TX_H

#include <stdbool.h>
#include <stdint.h>

#include "ade.h"
#include "e2e.h"

/* One axis command's content (flight.dbc CMD_* Mode, Target, RateLimit, AccelLimit). */
typedef struct {
    unsigned mode;
    double target, rate_limit, accel_limit;
} ade_fmu_axis_cmd_t;

typedef struct {
    int side;
    e2e_tx_t hb, node, axis[ADE_AXES];
    uint8_t last[ADE_AXES][E2E_FRAME_LEN]; /* last axis payload sent, E2E bytes zero */
    bool sent[ADE_AXES];
} ade_fmu_tx_t;

void ade_fmu_tx_init(ade_fmu_tx_t *tx, int side);

void ade_fmu_tx_heartbeat(ade_fmu_tx_t *tx, unsigned obc_mode, uint32_t uptime_ms, ade_can_frame_t *f);

/* NODE_CMD with command (cmd.h cmd_node_command_t) for axis (0..5 or ADE_AXIS_ALL). */
void ade_fmu_tx_node(ade_fmu_tx_t *tx, unsigned command, unsigned axis, ade_can_frame_t *f);

/* CMD_* of axis when its content differs from the last one sent or when due;
 * true when *f was written. */
bool ade_fmu_tx_axis(ade_fmu_tx_t *tx, unsigned axis, const ade_fmu_axis_cmd_t *c, bool due,
                     ade_can_frame_t *f);

#endif /* ADE_FMU_TX_H */
