/**
 * @file params.c
 * @brief Parameter table access; see params.h for the identifier map.
 */
#include "params.h"

#include "fw_math.h"

#include <stddef.h>

#include "fw_config.h"


/* The identifier map of params.h is the declaration order of axis_param_id_t. */
_Static_assert((uint32_t)AXIS_PARAM_RATE_SENSOR_SCALE == PARAM_ID_AXIS_SCALAR_LAST,
               "scalar axis parameters are identifiers 1..43");
_Static_assert((uint32_t)AXIS_PARAM_TEMP_C == PARAM_ID_TEMP_C, "temperature table follows");
_Static_assert(AXIS_TEMP_POINTS == 3, "three temperature break points per table");
_Static_assert(PARAM_ID_EMF_FIRST == (PARAM_ID_TABLE_LAST + 1U), "the back-EMF block follows the table");

/* The float field of a scalar identifier, or NULL for the integer fields and unknown ids. */
static float *float_field(axis_params_t *p, uint8_t pid)
{
    float *f = NULL;
    switch (pid) {
    case 1U:
        f = &p->rate_default_radps;
        break;
    case 2U:
        f = &p->rate_max_radps;
        break;
    case 3U:
        f = &p->accel_default_radps2;
        break;
    case 4U:
        f = &p->accel_max_radps2;
        break;
    case 5U:
        f = &p->stop_decel_radps2;
        break;
    case 6U:
        f = &p->pos_min_rad;
        break;
    case 7U:
        f = &p->pos_max_rad;
        break;
    case 8U:
        f = &p->kp_a_per_radps;
        break;
    case 9U:
        f = &p->ki_a_per_rad;
        break;
    case 10U:
        f = &p->kd_a_per_radps2;
        break;
    case 11U:
        f = &p->w_rate;
        break;
    case 12U:
        f = &p->w_pos_per_s;
        break;
    case 13U:
        f = &p->rate_lpf_hz;
        break;
    case 14U:
        f = &p->pos_lpf_hz;
        break;
    case 15U:
        f = &p->integ_limit_a;
        break;
    case 16U:
        f = &p->out_limit_a;
        break;
    case 17U:
        f = &p->fb_w_rate;
        break;
    case 18U:
        f = &p->fb_w_pos_per_s;
        break;
    case 19U:
        f = &p->fb_deadband_radps;
        break;
    case 20U:
        f = &p->kick_max_s;
        break;
    case 21U:
        f = &p->kick_end_radps;
        break;
    case 24U:
        f = &p->in_pos_window_rad;
        break;
    case 25U:
        f = &p->rest_rate_radps;
        break;
    case 26U:
        f = &p->settle_s;
        break;
    case 27U:
        f = &p->fe_limit_rad;
        break;
    case 28U:
        f = &p->fe_time_s;
        break;
    case 29U:
        f = &p->stall_current_a;
        break;
    case 30U:
        f = &p->stall_rate_radps;
        break;
    case 31U:
        f = &p->stall_time_s;
        break;
    case 32U:
        f = &p->oc_limit_a;
        break;
    case 33U:
        f = &p->oc_time_s;
        break;
    case 34U:
        f = &p->sensor_time_s;
        break;
    case 35U:
        f = &p->overspeed_radps;
        break;
    case 36U:
        f = &p->enc_jump_radps;
        break;
    case 37U:
        f = &p->enc_counts_per_rev;
        break;
    case 38U:
        f = &p->gear_ratio;
        break;
    case 39U:
        f = &p->pot_zero_counts;
        break;
    case 40U:
        f = &p->pot_rad_per_count;
        break;
    case 43U:
        f = &p->rate_sensor_radps_per_count;
        break;
    case 53U:
        f = &p->winding_resistance_ohm;
        break;
    case 54U:
        f = &p->back_emf_vs_per_rad;
        break;
    case 55U:
        f = &p->emf_tol_radps;
        break;
    case 56U:
        f = &p->emf_time_s;
        break;
    default:
        /* integer field, table entry or unknown: handled by the caller */
        break;
    }
    return f;
}

/* The table entry of identifiers 44..52, or NULL. */
static float *table_field(axis_params_t *p, uint8_t pid)
{
    float *f = NULL;
    if ((pid >= PARAM_ID_TEMP_C) && (pid < PARAM_ID_KEEPGOING)) {
        f = &p->temp_c[pid - PARAM_ID_TEMP_C];
    } else if ((pid >= PARAM_ID_KEEPGOING) && (pid < PARAM_ID_KICK)) {
        f = &p->keepgoing_a[pid - PARAM_ID_KEEPGOING];
    } else if ((pid >= PARAM_ID_KICK) && (pid <= PARAM_ID_TABLE_LAST)) {
        f = &p->kick_a[pid - PARAM_ID_KICK];
    } else {
        /* not a table identifier */
    }
    return f;
}

static bool int_get(const axis_params_t *p, uint8_t pid, float *value)
{
    bool known = true;
    switch (pid) {
    case (uint8_t)AXIS_PARAM_INVERT_OUTPUT:
        *value = (float)p->invert_output;
        break;
    case (uint8_t)AXIS_PARAM_IDLE_BRIDGE_OFF:
        *value = (float)p->idle_bridge_off;
        break;
    case (uint8_t)AXIS_PARAM_POT_MIN:
        *value = (float)p->pot_min_counts;
        break;
    case (uint8_t)AXIS_PARAM_POT_MAX:
        *value = (float)p->pot_max_counts;
        break;
    default:
        known = false;
        break;
    }
    return known;
}

/* Integer fields take whole numbers within their type; anything else is out of range. */
static tm_param_status_t int_set(axis_params_t *p, uint8_t pid, float value)
{
    tm_param_status_t st = TM_PARAM_OK;
    const float maxv = ((pid == (uint8_t)AXIS_PARAM_POT_MIN) || (pid == (uint8_t)AXIS_PARAM_POT_MAX)) ? 65535.0f : 255.0f;
    if (!fw_is_finite(value) || (value < 0.0f) || (value > maxv) || ((float)(uint32_t)value < value)) {
        st = TM_PARAM_OUT_OF_RANGE;
    } else {
        switch (pid) {
        case (uint8_t)AXIS_PARAM_INVERT_OUTPUT:
            p->invert_output = (uint8_t)value;
            break;
        case (uint8_t)AXIS_PARAM_IDLE_BRIDGE_OFF:
            p->idle_bridge_off = (uint8_t)value;
            break;
        case (uint8_t)AXIS_PARAM_POT_MIN:
            p->pot_min_counts = (uint16_t)value;
            break;
        case (uint8_t)AXIS_PARAM_POT_MAX:
            p->pot_max_counts = (uint16_t)value;
            break;
        default:
            st = TM_PARAM_UNKNOWN_ID;
            break;
        }
    }
    return st;
}

tm_param_status_t params_read_axis(const axis_params_t *p, uint8_t pid, float *value)
{
    tm_param_status_t st = TM_PARAM_OK;
    axis_params_t copy = *p;
    const float *f = float_field(&copy, pid);
    if (f == NULL) {
        f = table_field(&copy, pid);
    }
    if (f != NULL) {
        *value = *f;
    } else if (!int_get(p, pid, value)) {
        st = TM_PARAM_UNKNOWN_ID;
    } else {
        /* integer field read */
    }
    return st;
}

tm_param_status_t params_write_axis(axis_kind_t kind, axis_params_t *p, uint8_t pid, float value)
{
    tm_param_status_t st = TM_PARAM_OK;
    axis_params_t copy = *p;
    float *f = float_field(&copy, pid);
    if (f == NULL) {
        f = table_field(&copy, pid);
    }
    if (f != NULL) {
        if (fw_is_finite(value)) {
            *f = value;
        } else {
            st = TM_PARAM_OUT_OF_RANGE;
        }
    } else if ((pid >= PARAM_ID_AXIS_FIRST) && (pid <= PARAM_ID_AXIS_SCALAR_LAST)) {
        st = int_set(&copy, pid, value);
    } else {
        st = TM_PARAM_UNKNOWN_ID;
    }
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

const char *params_name(uint8_t pid)
{
    /* Names of the scalar axis fields, index = identifier - 1. */
    static const char *const axis_names[PARAM_ID_AXIS_SCALAR_LAST] = {
        "rate_default_radps",
        "rate_max_radps",
        "accel_default_radps2",
        "accel_max_radps2",
        "stop_decel_radps2",
        "pos_min_rad",
        "pos_max_rad",
        "kp_a_per_radps",
        "ki_a_per_rad",
        "kd_a_per_radps2",
        "w_rate",
        "w_pos_per_s",
        "rate_lpf_hz",
        "pos_lpf_hz",
        "integ_limit_a",
        "out_limit_a",
        "fb_w_rate",
        "fb_w_pos_per_s",
        "fb_deadband_radps",
        "kick_max_s",
        "kick_end_radps",
        "invert_output",
        "idle_bridge_off",
        "in_pos_window_rad",
        "rest_rate_radps",
        "settle_s",
        "fe_limit_rad",
        "fe_time_s",
        "stall_current_a",
        "stall_rate_radps",
        "stall_time_s",
        "oc_limit_a",
        "oc_time_s",
        "sensor_time_s",
        "overspeed_radps",
        "enc_jump_radps",
        "enc_counts_per_rev",
        "gear_ratio",
        "pot_zero_counts",
        "pot_rad_per_count",
        "pot_min_counts",
        "pot_max_counts",
        "rate_sensor_radps_per_count",
    };

    static const char *const table_names[9] = {
        "temp_c_0", "temp_c_1", "temp_c_2",
        "keepgoing_a_0", "keepgoing_a_1", "keepgoing_a_2",
        "kick_a_0", "kick_a_1", "kick_a_2",
    };
    static const char *const emf_names[PARAM_ID_AXIS_LAST - PARAM_ID_TABLE_LAST] = {
        "winding_resistance_ohm", "back_emf_vs_per_rad", "emf_tol_radps", "emf_time_s",
    };
    const char *name = NULL;
    if ((pid >= PARAM_ID_AXIS_FIRST) && (pid <= PARAM_ID_AXIS_SCALAR_LAST)) {
        name = axis_names[pid - PARAM_ID_AXIS_FIRST];
    } else if ((pid >= PARAM_ID_TEMP_C) && (pid <= PARAM_ID_TABLE_LAST)) {
        name = table_names[pid - PARAM_ID_TEMP_C];
    } else if ((pid >= PARAM_ID_EMF_FIRST) && (pid <= PARAM_ID_AXIS_LAST)) {
        name = emf_names[pid - PARAM_ID_EMF_FIRST];
    } else {
        switch (pid) {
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
    }
    return name;
}
