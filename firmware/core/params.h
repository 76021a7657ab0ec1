/**
 * @file params.h
 * @brief The ADE parameter table: every tunable reachable by PARAM_WRITE and
 *        PARAM_READ node commands (flight.dbc NODE_CMD_*, PARAM_RSP_*).
 *
 * Identifiers (ParamId signal):
 *   1 .. PARAM_ID_AXIS_LAST  the axis parameters, per axis: one row each of
 *             axis_param_table.h (its id column), three for a temperature
 *             table. They were given in this order and keep their values:
 *   1 .. 43   the scalar fields of the first version (kp_a_per_radps = 8 ...);
 *   44 .. 46  temp_c[0..2], 47 .. 49 keepgoing_a[0..2], 50 .. 52 kick_a[0..2]
 *             (the temperature table);
 *   53 .. 56  winding_resistance_ohm, back_emf_vs_per_rad, emf_tol_radps,
 *             emf_time_s (the back-EMF encoder check);
 *   57 ..     later rows, each with the next free identifier;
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

/* One byte per identifier of a row (AXIS_TEMP_POINTS for a temperature
 * table), so the size of this struct is the number of axis identifiers;
 * params.c checks that they are 1 .. PARAM_ID_AXIS_LAST, none repeated. */
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define PARAM_ID_SLOT(e, id, field, ...) uint8_t field;
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define PARAM_ID_SLOTS_TEMP(e, id, field, ...) uint8_t field[AXIS_TEMP_POINTS];
typedef struct {
    AXIS_PARAM_TABLE(PARAM_ID_SLOT, PARAM_ID_SLOT, PARAM_ID_SLOTS_TEMP)
} params_id_slots_t;

#define PARAM_ID_AXIS_FIRST 1U
#define PARAM_ID_AXIS_LAST  ((uint32_t)sizeof(params_id_slots_t))
/* The blocks of the first versions, for ground tools. */
#define PARAM_ID_AXIS_SCALAR_LAST ((uint32_t)AXIS_PARAM_RATE_SENSOR_SCALE)
#define PARAM_ID_TEMP_C           ((uint32_t)AXIS_PARAM_TEMP_C)
#define PARAM_ID_KEEPGOING        ((uint32_t)AXIS_PARAM_KEEPGOING)
#define PARAM_ID_KICK             ((uint32_t)AXIS_PARAM_KICK_CURRENT)
#define PARAM_ID_TABLE_LAST       (PARAM_ID_KICK + (uint32_t)AXIS_TEMP_POINTS - 1U)
#define PARAM_ID_EMF_FIRST        ((uint32_t)AXIS_PARAM_WINDING_R)
#define PARAM_ID_CMD_TIMEOUT      200U
#define PARAM_ID_HB_TIMEOUT       201U
#define PARAM_ID_E2E_MAX_DELTA    202U
#define PARAM_ID_FW_VERSION       250U
#define PARAM_ID_STEP_HZ          251U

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

/**
 * Writes one field of *p and does not validate the set: the caller does, once
 * (the ADE's PARAM_WRITE through axis_set_params). TM_PARAM_UNKNOWN_ID for an
 * unknown identifier, TM_PARAM_OUT_OF_RANGE for a non-finite value or, for an
 * integer field, anything but a whole number up to its maximum; *p is left
 * unchanged on either.
 */
tm_param_status_t params_set_axis_field(axis_params_t *p, uint8_t pid, float value);

/** Writes one field of a copy of *p, validates the copy for kind, and stores it in *p if valid. */
tm_param_status_t params_write_axis(axis_kind_t kind, axis_params_t *p, uint8_t pid, float value);

tm_param_status_t params_read_node(const node_params_t *p, uint8_t pid, float *value);
tm_param_status_t params_write_node(node_params_t *p, uint8_t pid, float value);

/** Name of a parameter (the axis_params_t / node_params_t field name, arrays
 *  as "temp_c_0" ...), or NULL for an unknown identifier. For ground tools and
 *  the rover files' firmware: overrides. */
const char *params_name(uint8_t pid);

#endif /* ADE_PARAMS_H */
