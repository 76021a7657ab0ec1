/*
 * rover_fw_params.h — the `firmware:` overrides of a rover file
 * (hostlib/config/rover_model.h) as what the OBC sends at power-on: one
 * param_write command at t = 0 per override and axis, ahead of the
 * scenario's own commands, so that the ADEs run with the rover's parameters
 * in-process and on SocketCAN alike (the frames are on the flight bus).
 *
 * Names: "drv.NAME" sets axis parameter NAME on the three drive axes of both
 * ADEs (fw_config.h: axes 0..2), "str.NAME" on the three steering axes
 * (3..5); NAME is a field of firmware/core/axis_param_table.h as params_name()
 * spells it. A plain NAME is a node parameter (params.h, e.g. cmd_timeout_s),
 * sent to both ADEs. Each value is checked here as the firmware would check
 * it (params_write_axis on that kind's defaults / params_write_node).
 *
 * Error contract: rover_fw_prepend returns 0, or -1 with the reason in err
 * ("firmware parameter 'x': ..."); the list is then unchanged.
 */
#ifndef ROVER_FW_PARAMS_H
#define ROVER_FW_PARAMS_H

#include <stddef.h>

#include "obc_script.h"
#include "rover_model.h"

/* Puts the overrides of rover in front of *cmds (reallocated); *n_added gets how many commands. */
int rover_fw_prepend(const rover_model_t *rover, obc_cmd_list_t *cmds, size_t *n_added, char *err,
                     size_t errlen);

#endif /* ROVER_FW_PARAMS_H */
