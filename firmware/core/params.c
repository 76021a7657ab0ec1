/**
 * @file params.c
 * @brief Parameter table access; see params.h for the identifier map.
 */
#include "params.h"

#include "fw_math.h"

#include <stddef.h>

#include "fw_config.h"


/* Every axis identifier 1 .. PARAM_ID_AXIS_LAST belongs to exactly one row:
 * the table has PARAM_ID_AXIS_LAST identifiers (params.h), each row's are in
 * 1 .. PARAM_ID_AXIS_LAST (below) and none is used twice (the switch of
 * params_name would have a duplicate case). */
#define ID_IN_RANGE(e, id, ...)                                                   \
    _Static_assert(((id) >= PARAM_ID_AXIS_FIRST) && ((id) <= PARAM_ID_AXIS_LAST), \
                   "axis identifier out of 1 .. last");
#define ID_IN_RANGE_TEMP(e, id, ...)                                                     \
    _Static_assert(((id) >= PARAM_ID_AXIS_FIRST) && (((id) + 2U) <= PARAM_ID_AXIS_LAST), \
                   "axis identifier out of 1 .. last");
AXIS_PARAM_TABLE(ID_IN_RANGE, ID_IN_RANGE, ID_IN_RANGE_TEMP)
_Static_assert(PARAM_ID_AXIS_LAST < PARAM_ID_CMD_TIMEOUT, "axis identifiers stay below the node ones");
_Static_assert(AXIS_TEMP_POINTS == 3, "three temperature break points per table");

/* Switch cases of the float fields (a temperature table takes three), one
 * to read and one to write each. Each case names its field, so a read or a
 * write touches that field only (an analyser sees the same: make prove). */
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define FLOAT_GET_CASE(e, id, field, ...) \
    case (id):                            \
        *value = p->field;                \
        break;
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define FLOAT_GET_CASE_TEMP(e, id, field, ...) \
    case (id):                                 \
    case ((id) + 1U):                          \
    case ((id) + 2U):                          \
        *value = p->field[pid - (id)];         \
        break;
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define FLOAT_SET_CASE(e, id, field, ...) \
    case (id):                            \
        p->field = value;                 \
        break;
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define FLOAT_SET_CASE_TEMP(e, id, field, ...) \
    case (id):                                 \
    case ((id) + 1U):                          \
    case ((id) + 2U):                          \
        p->field[pid - (id)] = value;          \
        break;
#define NO_CASE(...)

/* Reads the float field of an axis identifier; false for the integer fields and unknown ids. */
static bool float_get(const axis_params_t *p, uint8_t pid, float *value)
{
    bool known = true;
    switch (pid) {
        AXIS_PARAM_TABLE(FLOAT_GET_CASE, NO_CASE, FLOAT_GET_CASE_TEMP)
    default:
        /* integer field or unknown: handled by the caller */
        known = false;
        break;
    }
    return known;
}

/* Writes the float field of an axis identifier; false for the integer fields and unknown ids. */
static bool float_set(axis_params_t *p, uint8_t pid, float value)
{
    bool known = true;
    switch (pid) {
        AXIS_PARAM_TABLE(FLOAT_SET_CASE, NO_CASE, FLOAT_SET_CASE_TEMP)
    default:
        /* integer field or unknown: handled by the caller */
        known = false;
        break;
    }
    return known;
}

/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define INT_GET_CASE(e, id, field, ...) \
    case (id):                          \
        *value = (float)p->field;       \
        break;

static bool int_get(const axis_params_t *p, uint8_t pid, float *value)
{
    bool known = true;
    switch (pid) {
        AXIS_PARAM_TABLE(NO_CASE, INT_GET_CASE, NO_CASE)
    default:
        known = false;
        break;
    }
    return known;
}

/* A whole number in 0 .. max; anything else (fractions, NaN) is out of range. */
static bool whole_upto(float value, float max)
{
    return fw_is_finite(value) && (value >= 0.0f) && (value <= max) && !((float)(uint32_t)value < value);
}

/* Integer fields take whole numbers up to their (constant) maximum; the
 * relations are left to the validation of the whole set. */
/* cppcheck-suppress misra-c2012-20.7 ; D-005 */
#define INT_SET_CASE(e, id, field, unit, check, min, max, drv, str, apply, type) \
    case (id):                                                                   \
        if (whole_upto(value, (float)(max))) {                                   \
            p->field = (type)value;                                              \
        } else {                                                                 \
            st = TM_PARAM_OUT_OF_RANGE;                                          \
        }                                                                        \
        break;

static tm_param_status_t int_set(axis_params_t *p, uint8_t pid, float value)
{
    tm_param_status_t st = TM_PARAM_OK;
    switch (pid) {
        AXIS_PARAM_TABLE(NO_CASE, INT_SET_CASE, NO_CASE)
    default:
        st = TM_PARAM_UNKNOWN_ID;
        break;
    }
    return st;
}

tm_param_status_t params_read_axis(const axis_params_t *p, uint8_t pid, float *value)
{
    tm_param_status_t st = TM_PARAM_OK;
    /* A float field, else an integer field, else unknown. */
    if (!float_get(p, pid, value)) {
        if (!int_get(p, pid, value)) {
            st = TM_PARAM_UNKNOWN_ID;
        }
    }
    return st;
}

tm_param_status_t params_set_axis_field(axis_params_t *p, uint8_t pid, float value)
{
    tm_param_status_t st = TM_PARAM_OK;
    float present;
    if (!float_get(p, pid, &present)) {
        st = int_set(p, pid, value); /* leaves *p alone when it refuses */
    } else if (fw_is_finite(value)) {
        (void)float_set(p, pid, value);
    } else {
        st = TM_PARAM_OUT_OF_RANGE;
    }
    return st;
}

tm_param_status_t params_write_axis(axis_kind_t kind, axis_params_t *p, uint8_t pid, float value)
{
    axis_params_t copy = *p;
    tm_param_status_t st = params_set_axis_field(&copy, pid, value);
    if ((st == TM_PARAM_OK) && (axis_params_validate(kind, &copy) != AXIS_PARAM_OK)) {
        st = TM_PARAM_OUT_OF_RANGE;
    }
    if (st == TM_PARAM_OK) {
        *p = copy;
    }
    return st;
}

void node_params_default(node_params_t *p)
{
    /* Four command cycles of 50 ms, three heartbeat cycles of 100 ms. */
    p->cmd_timeout_s = 0.2f;
    p->hb_timeout_s = 0.3f;
    /* One lost frame in a row is tolerated, two are a sequence error. */
    p->e2e_max_delta = 2U;
}

bool params_is_node(uint8_t pid)
{
    return pid >= PARAM_ID_CMD_TIMEOUT;
}

tm_param_status_t params_read_node(const node_params_t *p, uint8_t pid, float *value)
{
    tm_param_status_t st = TM_PARAM_OK;
    switch (pid) {
    case PARAM_ID_CMD_TIMEOUT:
        *value = p->cmd_timeout_s;
        break;
    case PARAM_ID_HB_TIMEOUT:
        *value = p->hb_timeout_s;
        break;
    case PARAM_ID_E2E_MAX_DELTA:
        *value = (float)p->e2e_max_delta;
        break;
    case PARAM_ID_FW_VERSION:
        *value = ADE_FW_VERSION;
        break;
    case PARAM_ID_STEP_HZ:
        *value = (float)ADE_STEP_HZ;
        break;
    default:
        st = TM_PARAM_UNKNOWN_ID;
        break;
    }
    return st;
}

tm_param_status_t params_write_node(node_params_t *p, uint8_t pid, float value)
{
    tm_param_status_t st = TM_PARAM_OK;
    switch (pid) {
    case PARAM_ID_CMD_TIMEOUT:
    case PARAM_ID_HB_TIMEOUT:
        /* At least two steps, at most ten seconds. */
        if (fw_is_finite(value) && (value >= (2.0f * ADE_STEP_S)) && (value <= 10.0f)) {
            if (pid == PARAM_ID_CMD_TIMEOUT) {
                p->cmd_timeout_s = value;
            } else {
                p->hb_timeout_s = value;
            }
        } else {
            st = TM_PARAM_OUT_OF_RANGE;
        }
        break;
    case PARAM_ID_E2E_MAX_DELTA:
        if (fw_is_finite(value) && (value >= 1.0f) && (value <= 7.0f) && ((float)(uint32_t)value >= value)) {
            p->e2e_max_delta = (uint8_t)value;
        } else {
            st = TM_PARAM_OUT_OF_RANGE;
        }
        break;
    case PARAM_ID_FW_VERSION:
    case PARAM_ID_STEP_HZ:
        st = TM_PARAM_READ_ONLY;
        break;
    default:
        st = TM_PARAM_UNKNOWN_ID;
        break;
    }
    return st;
}

/* Names: the field, and field_0 .. field_2 for a temperature table. */
/* cppcheck-suppress misra-c2012-20.10 ; D-005 */
#define NAME_CASE(e, id, field, ...) \
    case (id):                       \
        name = #field;               \
        break;
/* cppcheck-suppress misra-c2012-20.10 ; D-005 */
#define NAME_CASE_TEMP(e, id, field, ...) \
    case (id):                            \
        name = #field "_0";               \
        break;                            \
    case ((id) + 1U):                     \
        name = #field "_1";               \
        break;                            \
    case ((id) + 2U):                     \
        name = #field "_2";               \
        break;

const char *params_name(uint8_t pid)
{
    const char *name = NULL;
    switch (pid) {
        AXIS_PARAM_TABLE(NAME_CASE, NAME_CASE, NAME_CASE_TEMP)
    case PARAM_ID_CMD_TIMEOUT:
        name = "cmd_timeout_s";
        break;
    case PARAM_ID_HB_TIMEOUT:
        name = "hb_timeout_s";
        break;
    case PARAM_ID_E2E_MAX_DELTA:
        name = "e2e_max_delta";
        break;
    case PARAM_ID_FW_VERSION:
        name = "fw_version";
        break;
    case PARAM_ID_STEP_HZ:
        name = "step_hz";
        break;
    default:
        /* unknown identifier: NULL */
        break;
    }
    return name;
}
