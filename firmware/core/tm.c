/**
 * @file tm.c
 * @brief Telemetry packing; see tm.h.
 */
#include "tm.h"

#include "flight.h"
#include "fw_config.h"
#include "fw_math.h"

#define TM_PI_F     3.14159265358979f
#define TM_TWO_PI_F 6.28318530717959f

/* Largest magnitudes the signals hold (flight.dbc): 0.0001 and 0.001 per bit in int16. */
#define TM_ANGLE_MAX   3.2767f
#define TM_CURRENT_MAX 32.767f

static float clampf(float v, float lo, float hi)
{
    float r;
    /* fw_is_finite() written out and r set in each branch, so that make prove
     * (Frama-C Eva) sees the range: no NaN or infinity reaches an encoder. */
    if (!((v >= -FLT_MAX) && (v <= FLT_MAX))) {
        r = 0.0f;
    } else if (v < lo) {
        r = lo;
    } else if (v > hi) {
        r = hi;
    } else {
        r = v;
    }
    return r;
}

float tm_wrap_pi(float angle_rad)
{
    float a = clampf(angle_rad, -1.0e6f, 1.0e6f);
    /* Bounded: after the clamp, one division brings it near the range. */
    a -= TM_TWO_PI_F * (float)(int32_t)(a / TM_TWO_PI_F);
    if (a >= TM_PI_F) {
        a -= TM_TWO_PI_F;
    }
    if (a < -TM_PI_F) {
        a += TM_TWO_PI_F;
    }
    return a;
}

static uint8_t sat8(uint32_t v)
{
    return (v > 255U) ? 255U : (uint8_t)v;
}

static uint16_t sat16(uint32_t v)
{
    return (v > 65535U) ? 65535U : (uint16_t)v;
}

/* Every TM_* message has one layout; each is packed with its own generated code. */
/* cppcheck-suppress misra-c2012-20.10 ; D-004 */
#define TM_PACK(msgname, frame_id, tmv, frm)                                              \
    do {                                                                                  \
        struct flight_##msgname##_t m_;                                                   \
        (void)flight_##msgname##_init(&m_);                                               \
        m_.position = flight_##msgname##_position_encode((tmv)->position_rad);            \
        m_.rate = flight_##msgname##_rate_encode((tmv)->rate_radps);                      \
        m_.current = flight_##msgname##_current_encode((tmv)->current_a);                 \
        m_.state = (tmv)->state;                                                          \
        m_.reset_kind = (tmv)->reset_kind;                                                \
        m_.faults = (tmv)->faults;                                                        \
        m_.timeout_stop = (tmv)->timeout_stop ? 1U : 0U;                                  \
        (frm)->len = (uint8_t)flight_##msgname##_pack((frm)->data, &m_, ADE_CAN_MAX_DLC); \
        (frm)->id = (frame_id);                                                           \
    } while (false)

void tm_pack_axis(ade_side_t side, uint8_t axis, const tm_axis_t *tm, ade_can_frame_t *frame)
{
    tm_axis_t v = *tm;
    if (axis < (uint8_t)ADE_DRV_AXES) {
        v.position_rad = tm_wrap_pi(v.position_rad);
    }
    v.position_rad = clampf(v.position_rad, -TM_ANGLE_MAX, TM_ANGLE_MAX);
    v.rate_radps = clampf(v.rate_radps, -TM_ANGLE_MAX, TM_ANGLE_MAX);
    v.current_a = clampf(v.current_a, -TM_CURRENT_MAX, TM_CURRENT_MAX);
    v.state = (v.state > 15U) ? 15U : v.state;
    v.reset_kind = (v.reset_kind > 3U) ? 3U : v.reset_kind;
    frame->len = 0U;
    frame->id = 0U;
    const uint32_t key = ((side == ADE_SIDE_R) ? 8U : 0U) + (uint32_t)axis;
    switch (key) {
    case 0U:
        TM_PACK(tm_drv_fl, FLIGHT_TM_DRV_FL_FRAME_ID, &v, frame);
        break;
    case 1U:
        TM_PACK(tm_drv_ml, FLIGHT_TM_DRV_ML_FRAME_ID, &v, frame);
        break;
    case 2U:
        TM_PACK(tm_drv_rl, FLIGHT_TM_DRV_RL_FRAME_ID, &v, frame);
        break;
    case 3U:
        TM_PACK(tm_str_fl, FLIGHT_TM_STR_FL_FRAME_ID, &v, frame);
        break;
    case 4U:
        TM_PACK(tm_str_ml, FLIGHT_TM_STR_ML_FRAME_ID, &v, frame);
        break;
    case 5U:
        TM_PACK(tm_str_rl, FLIGHT_TM_STR_RL_FRAME_ID, &v, frame);
        break;
    case 8U:
        TM_PACK(tm_drv_fr, FLIGHT_TM_DRV_FR_FRAME_ID, &v, frame);
        break;
    case 9U:
        TM_PACK(tm_drv_mr, FLIGHT_TM_DRV_MR_FRAME_ID, &v, frame);
        break;
    case 10U:
        TM_PACK(tm_drv_rr, FLIGHT_TM_DRV_RR_FRAME_ID, &v, frame);
        break;
    case 11U:
        TM_PACK(tm_str_fr, FLIGHT_TM_STR_FR_FRAME_ID, &v, frame);
        break;
    case 12U:
        TM_PACK(tm_str_mr, FLIGHT_TM_STR_MR_FRAME_ID, &v, frame);
        break;
    case 13U:
        TM_PACK(tm_str_rr, FLIGHT_TM_STR_RR_FRAME_ID, &v, frame);
        break;
    default:
        /* axis >= 6: no such frame; len stays 0 */
        break;
    }
}

void tm_pack_status(ade_side_t side, const tm_status_t *st, ade_can_frame_t *frame)
{
    const uint8_t state = (uint8_t)st->node_state;
    const uint8_t hb = st->heartbeat_ok ? 1U : 0U;
    const uint8_t en = (uint8_t)(st->axis_enabled & 0x3FU);
    const uint8_t flt = (uint8_t)(st->axis_fault & 0x3FU);
    const uint8_t alive = (uint8_t)(st->alive & 0x0FU);
    if (side == ADE_SIDE_R) {
        struct flight_ade_status_r_t m;
        (void)flight_ade_status_r_init(&m);
        m.node_state = state;
        m.heartbeat_ok = hb;
        m.axis_enabled = en;
        m.axis_fault = flt;
        m.overruns = sat16(st->overruns);
        m.worst_step_us = sat16(st->worst_step_us);
        m.alive = alive;
        frame->len = (uint8_t)flight_ade_status_r_pack(frame->data, &m, ADE_CAN_MAX_DLC);
        frame->id = FLIGHT_ADE_STATUS_R_FRAME_ID;
    } else {
        struct flight_ade_status_l_t m;
        (void)flight_ade_status_l_init(&m);
        m.node_state = state;
        m.heartbeat_ok = hb;
        m.axis_enabled = en;
        m.axis_fault = flt;
        m.overruns = sat16(st->overruns);
        m.worst_step_us = sat16(st->worst_step_us);
        m.alive = alive;
        frame->len = (uint8_t)flight_ade_status_l_pack(frame->data, &m, ADE_CAN_MAX_DLC);
        frame->id = FLIGHT_ADE_STATUS_L_FRAME_ID;
    }
}

void tm_pack_errors(ade_side_t side, const cmd_counters_t *count, ade_can_frame_t *frame)
{
    if (side == ADE_SIDE_R) {
        struct flight_ade_errors_r_t m;
        (void)flight_ade_errors_r_init(&m);
        m.crc_errors = sat8(count->crc);
        m.counter_repeats = sat8(count->counter_repeat);
        m.counter_jumps = sat8(count->counter_jump);
        m.length_errors = sat8(count->length);
        m.range_errors = sat8(count->range);
        m.mode_errors = sat8(count->mode);
        m.unknown_ids = sat8(count->unknown_id);
        m.timeouts = sat8(count->timeout);
        frame->len = (uint8_t)flight_ade_errors_r_pack(frame->data, &m, ADE_CAN_MAX_DLC);
        frame->id = FLIGHT_ADE_ERRORS_R_FRAME_ID;
    } else {
        struct flight_ade_errors_l_t m;
        (void)flight_ade_errors_l_init(&m);
        m.crc_errors = sat8(count->crc);
        m.counter_repeats = sat8(count->counter_repeat);
        m.counter_jumps = sat8(count->counter_jump);
        m.length_errors = sat8(count->length);
        m.range_errors = sat8(count->range);
        m.mode_errors = sat8(count->mode);
        m.unknown_ids = sat8(count->unknown_id);
        m.timeouts = sat8(count->timeout);
        frame->len = (uint8_t)flight_ade_errors_l_pack(frame->data, &m, ADE_CAN_MAX_DLC);
        frame->id = FLIGHT_ADE_ERRORS_L_FRAME_ID;
    }
}

void tm_pack_param_rsp(ade_side_t side, uint8_t param_id, tm_param_status_t status, uint8_t axis, float value,
                       ade_can_frame_t *frame)
{
    const uint8_t st = (uint8_t)status;
    const uint8_t ax = (axis > 15U) ? 15U : axis;
    if (side == ADE_SIDE_R) {
        struct flight_param_rsp_r_t m;
        (void)flight_param_rsp_r_init(&m);
        m.param_id = param_id;
        m.status = st;
        m.axis = ax;
        m.value = value;
        frame->len = (uint8_t)flight_param_rsp_r_pack(frame->data, &m, ADE_CAN_MAX_DLC);
        frame->id = FLIGHT_PARAM_RSP_R_FRAME_ID;
    } else {
        struct flight_param_rsp_l_t m;
        (void)flight_param_rsp_l_init(&m);
        m.param_id = param_id;
        m.status = st;
        m.axis = ax;
        m.value = value;
        frame->len = (uint8_t)flight_param_rsp_l_pack(frame->data, &m, ADE_CAN_MAX_DLC);
        frame->id = FLIGHT_PARAM_RSP_L_FRAME_ID;
    }
}
