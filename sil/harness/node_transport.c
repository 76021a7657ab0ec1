/* node_transport.c — which transport runs the nodes, and the NULL-safe calls; see node_transport.h. */
#include "node_transport.h"

#include <string.h>

const node_transport_ops_t *node_transport_select(const harness_vcan_options_t *vcan,
                                                  const pil_options_t *pil)
{
    if (pil) {
        return &node_pil_ops; /* --ade pil (issue 15) */
    }
    if (!vcan) {
        return &node_inproc_ops;
    }
    return vcan->external_obc ? &node_rt_ops : &node_vcan_ops;
}

const ade_port_sil_t *node_transport_ade_port(const node_transport_t *t, int side)
{
    return t ? t->ops->ade_port(t, side) : NULL;
}

void node_transport_timing(const node_transport_t *t, node_timing_t *out)
{
    memset(out, 0, sizeof *out);
    if (t) {
        t->ops->timing(t, out);
    }
}

void node_transport_summary_json(const node_transport_t *t, json_out_t *j)
{
    if (t) {
        t->ops->summary_json(t, j);
    }
}

void node_transport_close(node_transport_t *t)
{
    if (t) {
        t->ops->close(t);
    }
}
