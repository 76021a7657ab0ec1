/**
 * @file params.h
 * @brief The ADE parameter table: every tunable reachable by PARAM_WRITE and
 *        PARAM_READ node commands (flight.dbc NODE_CMD_*, PARAM_RSP_*).
 *
 * Identifiers (ParamId signal):
 *   1 .. 43   one scalar field of axis_params_t each, in the order of
 *             axis_param_id_t (AXIS_PARAM_RATE_DEFAULT = 1 ...
 *             AXIS_PARAM_RATE_SENSOR_SCALE = 43); per axis;
 *   44 .. 46  temp_c[0..2], 47 .. 49 keepgoing_a[0..2], 50 .. 52 kick_a[0..2]
 *             (the temperature table); per axis;
 *   53 .. 56  winding_resistance_ohm, back_emf_vs_per_rad, emf_tol_radps,
 *             emf_time_s (the back-EMF encoder check, added after the table so
 *             that the identifiers above kept their values); per axis;
 *   200 ..    node parameters (node_params_t), axis ignored;
 *   250, 251  read-only: firmware version, step rate in Hz.
 * A write is applied to a copy, the copy is validated as a whole
 * (axis_params_validate: ranges and relations), and only a valid copy
 * replaces the live set: a refused write changes nothing.
 */
#ifndef ADE_PARAMS_H
#define ADE_PARAMS_H

#include <stdint.h>

#include "axis_params.h"
#include "tm.h"

#define PARAM_ID_AXIS_FIRST   1U
#define PARAM_ID_AXIS_SCALAR_LAST 43U
#define PARAM_ID_TEMP_C       44U
#define PARAM_ID_KEEPGOING    47U
#define PARAM_ID_KICK         50U
#define PARAM_ID_TABLE_LAST   52U
#define PARAM_ID_EMF_FIRST    53U
#define PARAM_ID_AXIS_LAST    56U
#define PARAM_ID_CMD_TIMEOUT  200U
#define PARAM_ID_HB_TIMEOUT   201U
#define PARAM_ID_E2E_MAX_DELTA 202U
#define PARAM_ID_FW_VERSION   250U
#define PARAM_ID_STEP_HZ      251U

#define ADE_FW_VERSION 0.1f

/** Node-wide parameters. */
typedef struct {
    float cmd_timeout_s;   /**< a moving axis with no valid command for this long stops */
    float hb_timeout_s;    /**< no valid OBC heartbeat for this long stops every axis */
    uint8_t e2e_max_delta; /**< largest accepted alive-counter jump (1..7) */
} node_params_t;

void node_params_default(node_params_t *p);

/** True for identifiers of the node scope (200 and up). */
bool params_is_node(uint8_t pid);

tm_param_status_t params_read_axis(const axis_params_t *p, uint8_t pid, float *value);

/** Writes one field of a copy of *p, validates the copy for kind, and stores it in *p if valid. */
tm_param_status_t params_write_axis(axis_kind_t kind, axis_params_t *p, uint8_t pid, float value);

tm_param_status_t params_read_node(const node_params_t *p, uint8_t pid, float *value);
tm_param_status_t params_write_node(node_params_t *p, uint8_t pid, float value);

/** Name of a parameter (the axis_params_t / node_params_t field name, arrays
 *  as "temp_c_0" ...), or NULL for an unknown identifier. For ground tools and
 *  the rover files' firmware: overrides. */
const char *params_name(uint8_t pid);

#endif /* ADE_PARAMS_H */
