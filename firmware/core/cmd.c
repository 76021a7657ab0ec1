/**
 * @file cmd.c
 * @brief OBC->ADE receive path; see cmd.h for the order of checks.
 */
#include "cmd.h"

#include "flight.h"
#include "fw_math.h"

#include <string.h>

static void count_up(uint32_t *counter)
{
    if (*counter < UINT32_MAX) {
        (*counter)++;
    }
}

static uint32_t side_offset(ade_side_t side)
{
    return (side == ADE_SIDE_R) ? ADE_ID_SIDE_STRIDE : 0U;
}

void cmd_init(cmd_rx_t *rx, ade_side_t side, uint8_t max_delta)
{
    rx->side = side;
    e2e_rx_init(&rx->rx_heartbeat, max_delta);
    e2e_rx_init(&rx->rx_node, max_delta);
    for (uint32_t i = 0U; i < ADE_AXES; i++) {
        e2e_rx_init(&rx->rx_axis[i], max_delta);
    }
    rx->count = (cmd_counters_t){ 0U, 0U, 0U, 0U, 0U, 0U, 0U, 0U, 0U };
}

void cmd_init_max_delta(cmd_rx_t *rx, uint8_t max_delta)
{
    const uint8_t d = (max_delta == 0U) ? 1U : max_delta;
    rx->rx_heartbeat.max_delta = d;
    rx->rx_node.max_delta = d;
    for (uint32_t i = 0U; i < ADE_AXES; i++) {
        rx->rx_axis[i].max_delta = d;
    }
}

void cmd_resync(cmd_rx_t *rx)
{
    rx->rx_heartbeat.synced = false;
    rx->rx_node.synced = false;
    for (uint32_t i = 0U; i < ADE_AXES; i++) {
        rx->rx_axis[i].synced = false;
    }
}

void cmd_filter(ade_side_t side, cmd_filter_t *filter)
{
    const uint32_t off = side_offset(side);
    filter->code[0] = ADE_ID_OBC_HEARTBEAT;
    filter->mask[0] = 0x7FFU;
    filter->code[1] = ADE_ID_NODE_CMD_BASE + off;
    filter->mask[1] = ADE_ID_BLOCK_MASK;
    filter->code[2] = ADE_ID_AXIS_CMD_BASE + off;
    filter->mask[2] = ADE_ID_BLOCK_MASK;
}

bool cmd_filter_match(ade_side_t side, uint32_t id)
{
    cmd_filter_t f;
    bool match = false;
    cmd_filter(side, &f);
    for (uint32_t i = 0U; i < CMD_FILTERS; i++) {
        if ((id & f.mask[i]) == f.code[i]) {
            match = true;
        }
    }
    return match;
}

void cmd_count_range(cmd_rx_t *rx)
{
    count_up(&rx->count.range);
}

void cmd_count_mode(cmd_rx_t *rx)
{
    count_up(&rx->count.mode);
}

void cmd_count_timeout(cmd_rx_t *rx)
{
    count_up(&rx->count.timeout);
}

/* Maps an E2E verdict to the counters; true when the frame may be used. */
static bool e2e_accept(cmd_rx_t *rx, e2e_rx_t *e2e, const ade_can_frame_t *frame, cmd_msg_t *msg)
{
    bool ok = false;
    const e2e_result_t r = e2e_check(e2e, (uint16_t)frame->id, frame->data, frame->len);
    switch (r) {
    case E2E_OK:
        ok = true;
        break;
    case E2E_OK_LOST:
        count_up(&rx->count.counter_jump);
        ok = true;
        break;
    case E2E_REPEATED:
        count_up(&rx->count.counter_repeat);
        msg->reject = CMD_REJ_REPEAT;
        break;
    case E2E_WRONG_SEQUENCE:
        count_up(&rx->count.counter_jump);
        msg->reject = CMD_REJ_SEQUENCE;
        break;
    case E2E_BAD_CRC:
    case E2E_BAD_COUNTER:
        count_up(&rx->count.crc);
        msg->reject = CMD_REJ_CRC;
        break;
    case E2E_WRONG_LENGTH:
        count_up(&rx->count.length);
        msg->reject = CMD_REJ_LENGTH;
        break;
    default:
        /* An e2e_result_t outside the enum cannot come from e2e_check(). */
        count_up(&rx->count.crc);
        msg->reject = CMD_REJ_CRC;
        break;
    }
    return ok;
}

static cmd_kind_t decode_heartbeat(cmd_rx_t *rx, const ade_can_frame_t *frame, cmd_msg_t *msg)
{
    cmd_kind_t kind = CMD_KIND_NONE;
    struct flight_obc_heartbeat_t hb = { 0 };
    (void)flight_obc_heartbeat_unpack(&hb, frame->data, frame->len);
    if (hb.obc_mode > (uint8_t)CMD_OBC_SAFE) {
        count_up(&rx->count.mode);
        msg->reject = CMD_REJ_MODE;
    } else {
        msg->heartbeat.obc_mode = (cmd_obc_mode_t)hb.obc_mode;
        msg->heartbeat.uptime_ms = hb.uptime_ms;
        kind = CMD_KIND_HEARTBEAT;
    }
    return kind;
}

/* NODE_CMD_L and NODE_CMD_R share one layout; the side's own unpack is used. */
static cmd_kind_t decode_node(cmd_rx_t *rx, const ade_can_frame_t *frame, cmd_msg_t *msg)
{
    cmd_kind_t kind = CMD_KIND_NONE;
    uint8_t command;
    uint8_t axis;
    uint8_t param_id;
    /* The value's bit pattern: judged before it is read as a float (fw_float_from_bits). */
    uint32_t value_bits = 0U;
    float value = 0.0f;
    if (rx->side == ADE_SIDE_R) {
        struct flight_node_cmd_r_t m = { 0 };
        (void)flight_node_cmd_r_unpack(&m, frame->data, frame->len);
        command = m.command;
        axis = m.axis;
        param_id = m.param_id;
        /* cppcheck-suppress misra-c2012-21.15 ; D-006 */
        (void)memcpy(&value_bits, &m.value, sizeof value_bits);
    } else {
        struct flight_node_cmd_l_t m = { 0 };
        (void)flight_node_cmd_l_unpack(&m, frame->data, frame->len);
        command = m.command;
        axis = m.axis;
        param_id = m.param_id;
        /* cppcheck-suppress misra-c2012-21.15 ; D-006 */
        (void)memcpy(&value_bits, &m.value, sizeof value_bits);
    }
    const bool finite = fw_float_from_bits(value_bits, &value);
    if (command > (uint8_t)CMD_NODE_PARAM_READ) {
        count_up(&rx->count.mode);
        msg->reject = CMD_REJ_MODE;
    } else if (((axis >= ADE_AXES) && (axis != ADE_AXIS_ALL)) || !finite) {
        count_up(&rx->count.range);
        msg->reject = CMD_REJ_RANGE;
    } else {
        msg->node.command = (cmd_node_command_t)command;
        msg->node.axis = axis;
        msg->node.param_id = param_id;
        msg->node.value = value;
        kind = CMD_KIND_NODE;
    }
    return kind;
}

/* Raw fields of an axis command; every CMD_* message has this layout. */
typedef struct {
    uint8_t mode;
    int16_t target;
    uint16_t rate_limit;
    uint16_t accel_limit;
} axis_raw_cmd_t;

/* cppcheck-suppress misra-c2012-20.10 ; D-004 */
#define AXIS_UNPACK(msgname, dst, frame)                                   \
    do {                                                                   \
        struct flight_##msgname##_t m_ = { 0 };                            \
        (void)flight_##msgname##_unpack(&m_, (frame)->data, (frame)->len); \
        (dst)->mode = m_.mode;                                             \
        (dst)->target = m_.target;                                         \
        (dst)->rate_limit = m_.rate_limit;                                 \
        (dst)->accel_limit = m_.accel_limit;                               \
    } while (false)

/* Unpacks with the generated function of the frame's own ID (false: not an axis command).
 * Here and in the other decoders the message struct starts zeroed: a
 * generated unpack writes nothing for a frame shorter than its message, and
 * although the E2E check before it has already refused every such frame, the
 * decoded fields must not depend on that order (make prove, issue 19). */
static bool unpack_axis(uint32_t id, const ade_can_frame_t *frame, axis_raw_cmd_t *raw)
{
    bool known = true;
    switch (id) {
    case FLIGHT_CMD_DRV_FL_FRAME_ID:
        AXIS_UNPACK(cmd_drv_fl, raw, frame);
        break;
    case FLIGHT_CMD_DRV_ML_FRAME_ID:
        AXIS_UNPACK(cmd_drv_ml, raw, frame);
        break;
    case FLIGHT_CMD_DRV_RL_FRAME_ID:
        AXIS_UNPACK(cmd_drv_rl, raw, frame);
        break;
    case FLIGHT_CMD_STR_FL_FRAME_ID:
        AXIS_UNPACK(cmd_str_fl, raw, frame);
        break;
    case FLIGHT_CMD_STR_ML_FRAME_ID:
        AXIS_UNPACK(cmd_str_ml, raw, frame);
        break;
    case FLIGHT_CMD_STR_RL_FRAME_ID:
        AXIS_UNPACK(cmd_str_rl, raw, frame);
        break;
    case FLIGHT_CMD_DRV_FR_FRAME_ID:
        AXIS_UNPACK(cmd_drv_fr, raw, frame);
        break;
    case FLIGHT_CMD_DRV_MR_FRAME_ID:
        AXIS_UNPACK(cmd_drv_mr, raw, frame);
        break;
    case FLIGHT_CMD_DRV_RR_FRAME_ID:
        AXIS_UNPACK(cmd_drv_rr, raw, frame);
        break;
    case FLIGHT_CMD_STR_FR_FRAME_ID:
        AXIS_UNPACK(cmd_str_fr, raw, frame);
        break;
    case FLIGHT_CMD_STR_MR_FRAME_ID:
        AXIS_UNPACK(cmd_str_mr, raw, frame);
        break;
    case FLIGHT_CMD_STR_RR_FRAME_ID:
        AXIS_UNPACK(cmd_str_rr, raw, frame);
        break;
    default:
        known = false;
        break;
    }
    return known;
}

static cmd_kind_t decode_axis(cmd_rx_t *rx, uint8_t axis, const ade_can_frame_t *frame, cmd_msg_t *msg)
{
    cmd_kind_t kind = CMD_KIND_NONE;
    axis_raw_cmd_t raw = { 0U, 0, 0U, 0U };
    (void)unpack_axis(frame->id, frame, &raw);
    if (raw.mode > (uint8_t)CMD_MODE_RATE) {
        count_up(&rx->count.mode);
        msg->reject = CMD_REJ_MODE;
    } else {
        /* Scales of flight.dbc: 0.0001 per bit for target and both limits. */
        msg->axis.axis = axis;
        msg->axis.mode = (cmd_mode_t)raw.mode;
        msg->axis.target = flight_cmd_drv_fl_target_decode(raw.target);
        msg->axis.rate_limit_radps = flight_cmd_drv_fl_rate_limit_decode(raw.rate_limit);
        msg->axis.accel_limit_radps2 = flight_cmd_drv_fl_accel_limit_decode(raw.accel_limit);
        kind = CMD_KIND_AXIS;
    }
    return kind;
}

cmd_kind_t cmd_receive(cmd_rx_t *rx, const ade_can_frame_t *frame, cmd_msg_t *msg)
{
    const uint32_t off = side_offset(rx->side);
    cmd_kind_t kind = CMD_KIND_NONE;
    msg->kind = CMD_KIND_NONE;
    msg->reject = CMD_REJ_NONE;

    if (frame->id == ADE_ID_OBC_HEARTBEAT) {
        if (e2e_accept(rx, &rx->rx_heartbeat, frame, msg)) {
            kind = decode_heartbeat(rx, frame, msg);
        }
    } else if (frame->id == (ADE_ID_NODE_CMD_BASE + off)) {
        if (e2e_accept(rx, &rx->rx_node, frame, msg)) {
            kind = decode_node(rx, frame, msg);
        }
    } else if ((frame->id >= (ADE_ID_AXIS_CMD_BASE + off)) &&
               (frame->id < (ADE_ID_AXIS_CMD_BASE + off + ADE_AXES))) {
        const uint8_t axis = (uint8_t)(frame->id - (ADE_ID_AXIS_CMD_BASE + off));
        if (e2e_accept(rx, &rx->rx_axis[axis], frame, msg)) {
            kind = decode_axis(rx, axis, frame, msg);
        }
    } else {
        count_up(&rx->count.unknown_id);
        msg->reject = CMD_REJ_UNKNOWN_ID;
    }
    if (kind != CMD_KIND_NONE) {
        count_up(&rx->count.accepted);
    }
    msg->kind = kind;
    return kind;
}
