/* rover_fw_params.c — a rover file's firmware overrides as power-on param_writes; see rover_fw_params.h. */
#include "rover_fw_params.h"

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ade_can.h"
#include "axis_params.h"
#include "cmd.h"
#include "params.h"
#include "tm.h"

#define NODE_AXIS ADE_AXIS_ALL /* a node parameter goes to the node, "every axis" */

static bool pid_of(const char *name, uint8_t *pid)
{
    for (unsigned p = 1; p <= 255U; p++) {
        const char *pn = params_name((uint8_t)p);
        if (pn != NULL && strcmp(pn, name) == 0) {
            *pid = (uint8_t)p;
            return true;
        }
    }
    return false;
}

/* The commands of one override: 3 for an axis kind, 1 for a node parameter; 0 and err when invalid. */
static size_t override_cmds(const rover_fw_param_t *fp, obc_cmd_t out[3], char *err, size_t errlen)
{
    const bool drv = strncmp(fp->name, "drv.", 4) == 0, str = strncmp(fp->name, "str.", 4) == 0;
    const char *name = (drv || str) ? fp->name + 4 : fp->name;
    uint8_t pid = 0;
    tm_param_status_t st = TM_PARAM_UNKNOWN_ID;
    if (pid_of(name, &pid) && (drv || str) && !params_is_node(pid)) {
        const axis_kind_t kind = str ? AXIS_KIND_STR : AXIS_KIND_DRV;
        axis_params_t p;
        (void)axis_params_default(kind, &p);
        st = params_write_axis(kind, &p, pid, (float)fp->value);
    } else if (pid_of(name, &pid) && !(drv || str) && params_is_node(pid)) {
        node_params_t n;
        node_params_default(&n);
        st = params_write_node(&n, pid, (float)fp->value);
    }
    if (st != TM_PARAM_OK) {
        snprintf(err, errlen, "firmware parameter '%s' = %g: %s", fp->name, fp->value,
                 st == TM_PARAM_UNKNOWN_ID ? "unknown (drv.NAME or str.NAME of an axis parameter, or a node "
                                             "parameter's NAME)"
                                           : "refused by the firmware's range check");
        return 0;
    }
    const bool kinded = drv || str;
    const unsigned first_axis = str ? 3U : 0U; /* fw_config.h: DRV 0..2, STR 3..5 */
    const size_t n = kinded ? 3U : 1U;
    for (size_t a = 0; a < n; a++) {
        memset(&out[a], 0, sizeof out[a]);
        out[a].kind = OBC_CMD_NODE;
        out[a].node.command = CMD_NODE_PARAM_WRITE;
        out[a].node.sides = OBC_SIDE_ALL;
        out[a].node.axis = (uint8_t)(kinded ? first_axis + a : NODE_AXIS);
        out[a].node.param_id = pid;
        out[a].node.value = (float)fp->value;
    }
    return n;
}

int rover_fw_prepend(const rover_model_t *rover, obc_cmd_list_t *cmds, size_t *n_added, char *err,
                     size_t errlen)
{
    *n_added = 0;
    if (rover->n_fw_params == 0) {
        return 0; /* the list as parsed */
    }
    obc_cmd_t *items = calloc(3 * rover->n_fw_params + cmds->count, sizeof *items);
    if (!items) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    size_t n = 0;
    for (size_t i = 0; i < rover->n_fw_params; i++) {
        const size_t k = override_cmds(&rover->fw_params[i], &items[n], err, errlen);
        if (k == 0) {
            free(items);
            return -1;
        }
        n += k;
    }
    if (cmds->count > 0) {
        memcpy(&items[n], cmds->items, cmds->count * sizeof *items);
    }
    free(cmds->items);
    cmds->items = items;
    cmds->count += n;
    *n_added = n;
    return 0;
}
