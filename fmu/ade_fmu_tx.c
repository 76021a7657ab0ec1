/* ade_fmu_tx.c — OBC-side flight frames of ade.fmu; see ade_fmu_tx.h. */
#include "ade_fmu_tx.h"

#include <math.h>
#include <string.h>

#include "dbc_meta.h"

/* A physical value into its signal, clamped to the signal's range as the OBC emulator does. */
static void put(const dbc_message_t *m, const char *name, uint8_t *data, double phys)
{
    const dbc_signal_t *s = dbc_find_signal(m, name);
    uint64_t raw = 0;
    if (s != NULL && dbc_to_raw(s, fmin(fmax(isfinite(phys) ? phys : 0.0, s->minimum), s->maximum), &raw)) {
        dbc_put_raw(s, data, raw);
    }
}

static const dbc_message_t *start(ade_can_frame_t *f, uint32_t id)
{
    memset(f, 0, sizeof *f);
    f->id = id;
    f->len = E2E_FRAME_LEN;
    return dbc_find_message_id(&flight_dbc, id);
}

void ade_fmu_tx_init(ade_fmu_tx_t *tx, int side)
{
    memset(tx, 0, sizeof *tx);
    tx->side = side;
    e2e_tx_init(&tx->hb);
    e2e_tx_init(&tx->node);
    for (unsigned a = 0; a < ADE_AXES; a++) {
        e2e_tx_init(&tx->axis[a]);
    }
}

void ade_fmu_tx_heartbeat(ade_fmu_tx_t *tx, unsigned obc_mode, uint32_t uptime_ms, ade_can_frame_t *f)
{
    const dbc_message_t *m = start(f, ADE_ID_OBC_HEARTBEAT);
    put(m, "ObcMode", f->data, (double)obc_mode);
    put(m, "UptimeMs", f->data, (double)uptime_ms);
    e2e_protect(&tx->hb, (uint16_t)f->id, f->data);
}

void ade_fmu_tx_node(ade_fmu_tx_t *tx, unsigned command, unsigned axis, ade_can_frame_t *f)
{
    const dbc_message_t *m = start(f, ADE_ID_NODE_CMD_BASE + ADE_ID_SIDE_STRIDE * (uint32_t)tx->side);
    put(m, "Command", f->data, (double)command);
    put(m, "Axis", f->data, (double)axis);
    e2e_protect(&tx->node, (uint16_t)f->id, f->data);
}

bool ade_fmu_tx_axis(ade_fmu_tx_t *tx, unsigned axis, const ade_fmu_axis_cmd_t *c, bool due,
                     ade_can_frame_t *f)
{
    const dbc_message_t *m = start(f, ADE_ID_AXIS_CMD_BASE + ADE_ID_SIDE_STRIDE * (uint32_t)tx->side + axis);
    put(m, "Mode", f->data, (double)c->mode);
    put(m, "Target", f->data, c->target);
    put(m, "RateLimit", f->data, c->rate_limit);
    put(m, "AccelLimit", f->data, c->accel_limit);
    const bool changed = !tx->sent[axis] || memcmp(tx->last[axis], f->data, E2E_FRAME_LEN) != 0;
    if (!changed && !due) {
        return false;
    }
    memcpy(tx->last[axis], f->data, E2E_FRAME_LEN);
    tx->sent[axis] = true;
    e2e_protect(&tx->axis[axis], (uint16_t)f->id, f->data);
    return true;
}
