/*
 * ade_fmu.c — ade.fmu: one ADE (the unmodified firmware core, ade.h, behind
 * its SIL port, ade_port_sil.h) as an FMI 2.0 Co-Simulation unit.
 *
 * Parameters: side (0 = ADE-L, 1 = ADE-R), cmd_period_ms (how often an
 * unchanged axis command is repeated, the OBC's period) and
 * heartbeat_period_ms. Inputs: the OBC heartbeat state (mode, on/off), per
 * axis the content of CMD_* (mode, target, rate and acceleration limits) and
 * an enable, and the side's raw sensor readings (SENSORS_*). Outputs: per axis
 * the motor command (MOTOR_*) and the telemetry of TM_*, and the error
 * counters of ADE_ERRORS.
 *
 * Each 1 ms tick inside a communication step: the FMU plays the OBC — an
 * enable edge becomes NODE_CMD ENABLE/DISABLE (one frame for all six axes when
 * they switch together, as the OBC's "enable: all"), OBC_HEARTBEAT on its
 * period, an axis command when its content changed or its period is due —
 * E2E-protected (ade_fmu_tx.h) and queued in the port; then SENSORS_* and
 * SIL_TICK go through the port's I/O receive path, which runs exactly one
 * ade_step (docs/design.md §4). So the firmware sees what it sees on CAN.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ade_fmu_io.h"
#include "ade_fmu_tx.h"
#include "ade_port_sil.h"
#include "fmu_model.h"

enum { P_SIDE = 0, P_CMD_PERIOD, P_HB_PERIOD, P_EXTRAPOLATE, IN_OBC_MODE, IN_HB_ON, AX0 };
#define AX_FIELDS  5 /* mode, target, rate_limit, accel_limit, enable */
#define SEN0       (AX0 + ADE_AXES * AX_FIELDS)
#define SEN_FIELDS 7
#define OUT0       (SEN0 + 3 * SEN_FIELDS)
#define OUT_FIELDS 9
#define CNT0       (OUT0 + ADE_AXES * OUT_FIELDS)
#define CNT_N      13
#define ADE_NV     (CNT0 + CNT_N)

static const char *const axis_names[ADE_AXES] = { "drv_front", "drv_middle", "drv_rear",
                                                  "str_front", "str_middle", "str_rear" };
static const char *const pos_names[3] = { "front", "middle", "rear" };
static const char *const cnt_names[CNT_N] = { "crc",
                                              "counter_repeat",
                                              "counter_jump",
                                              "length",
                                              "range",
                                              "mode",
                                              "unknown_id",
                                              "timeout",
                                              "accepted",
                                              "node_state",
                                              "stale_heartbeats",
                                              "rx_overflow",
                                              "stale_sensor_ticks" };

typedef struct {
    ade_port_sil_t port;
    ade_fmu_tx_t tx;
    uint8_t enabled; /* enable inputs of the previous tick, bit per axis */
    bool extrapolate;
    bool have_prev;              /* prev holds the readings of the previous step */
    double prev[3 * SEN_FIELDS]; /* sensor inputs at the previous communication point */
    unsigned prev_ms;            /* length of the previous step */
    int side;
    uint32_t cmd_period_ms, hb_period_ms;
} ade_fmu_t;

static void describe_axes(fmu_var_t *v)
{
    for (unsigned a = 0; a < ADE_AXES; a++) {
        fmu_var_t *b = &v[AX0 + a * AX_FIELDS];
        const char *n = axis_names[a];
        const char *tu = a < 3U ? "rad/s" : "rad";
        fmu_var(&b[0], FMU_INTEGER, FMU_INPUT, NULL, 0, "CMD_* Mode: 0 stop, 1 position, 2 rate",
                "%s.cmd_mode", n);
        fmu_var(&b[1], FMU_REAL, FMU_INPUT, tu, 0, "CMD_* Target", "%s.cmd_target", n);
        fmu_var(&b[2], FMU_REAL, FMU_INPUT, "rad/s", 0, "CMD_* RateLimit (0 = axis default)",
                "%s.cmd_rate_limit", n);
        fmu_var(&b[3], FMU_REAL, FMU_INPUT, "rad/s2", 0, "CMD_* AccelLimit (0 = axis default)",
                "%s.cmd_accel_limit", n);
        fmu_var(&b[4], FMU_BOOLEAN, FMU_INPUT, NULL, 0, "axis enabled (NODE_CMD ENABLE / DISABLE on an edge)",
                "%s.enable", n);
        fmu_var_t *o = &v[OUT0 + a * OUT_FIELDS];
        fmu_var(&o[0], FMU_REAL, FMU_OUTPUT, "A", 0, "MOTOR_* Current (magnitude)", "%s.motor_current", n);
        fmu_var(&o[1], FMU_BOOLEAN, FMU_OUTPUT, NULL, 0, "MOTOR_* Dir", "%s.motor_dir_positive", n);
        fmu_var(&o[2], FMU_BOOLEAN, FMU_OUTPUT, NULL, 0, "MOTOR_* Enable", "%s.motor_enable", n);
        fmu_var(&o[3], FMU_REAL, FMU_OUTPUT, "rad", 0, "TM Position", "%s.tm_position", n);
        fmu_var(&o[4], FMU_REAL, FMU_OUTPUT, "rad/s", 0, "TM Rate", "%s.tm_rate", n);
        fmu_var(&o[5], FMU_REAL, FMU_OUTPUT, "A", 0, "TM Current (signed)", "%s.tm_current", n);
        fmu_var(&o[6], FMU_INTEGER, FMU_OUTPUT, NULL, 0, "TM State", "%s.tm_state", n);
        fmu_var(&o[7], FMU_INTEGER, FMU_OUTPUT, NULL, 0, "TM Faults (bits)", "%s.tm_faults", n);
        fmu_var(&o[8], FMU_BOOLEAN, FMU_OUTPUT, NULL, 0, "TM TimeoutStop", "%s.tm_timeout_stop", n);
    }
}

static void describe_sensors(fmu_var_t *v)
{
    static const char *const f[SEN_FIELDS] = { "drv_encoder",    "str_pot", "str_rate",      "drv_current_ma",
                                               "str_current_ma", "temp_dc", "drv_voltage_mv" };
    for (unsigned p = 0; p < 3U; p++) {
        for (unsigned k = 0; k < SEN_FIELDS; k++) {
            fmu_var(&v[SEN0 + p * SEN_FIELDS + k], FMU_INTEGER, FMU_INPUT, NULL, k == 1 ? 2048 : 0,
                    "SENSORS_* reading (raw counts, as the bus carries it)", "sensors_%s.%s", pos_names[p],
                    f[k]);
        }
    }
}

static void describe(fmu_var_t *v)
{
    fmu_var(&v[P_SIDE], FMU_INTEGER, FMU_PARAMETER, NULL, 0, "0 = ADE-L, 1 = ADE-R", "side");
    fmu_var(&v[P_CMD_PERIOD], FMU_INTEGER, FMU_PARAMETER, NULL, 50,
            "repeat period of unchanged axis commands, ms", "cmd_period_ms");
    fmu_var(&v[P_HB_PERIOD], FMU_INTEGER, FMU_PARAMETER, NULL, 100, "OBC_HEARTBEAT period, ms",
            "heartbeat_period_ms");
    fmu_var(&v[P_EXTRAPOLATE], FMU_BOOLEAN, FMU_PARAMETER, NULL, 1,
            "steps over 1 ms: readings extrapolated per tick from the last step's slope",
            "extrapolate_sensors");
    fmu_var(&v[IN_OBC_MODE], FMU_INTEGER, FMU_INPUT, NULL, 1,
            "OBC_HEARTBEAT ObcMode: 0 idle, 1 active, 2 safe", "obc_mode");
    fmu_var(&v[IN_HB_ON], FMU_BOOLEAN, FMU_INPUT, NULL, 1, "the OBC sends its heartbeat", "obc_heartbeat_on");
    describe_axes(v);
    describe_sensors(v);
    for (unsigned k = 0; k < CNT_N; k++) {
        fmu_var(&v[CNT0 + k], FMU_INTEGER, FMU_OUTPUT, NULL, 0, "ADE_ERRORS / ADE_STATUS counter",
                "errors.%s", cnt_names[k]);
    }
}

static void write_outputs(fmu_inst_t *fi, const ade_motor_t motor[ADE_AXES])
{
    const ade_fmu_t *s = fi->state;
    const ade_t *ade = &s->port.ade;
    for (unsigned a = 0; a < ADE_AXES; a++) {
        double *o = &fi->val[OUT0 + a * OUT_FIELDS];
        axis_tm_t tm;
        memset(&tm, 0, sizeof tm);
        (void)ade_axis_tm(ade, a, &tm);
        o[0] = motor[a].current_ma * 1e-3;
        o[1] = motor[a].dir_positive ? 1.0 : 0.0;
        o[2] = motor[a].enable ? 1.0 : 0.0;
        o[3] = tm.pos_rad;
        o[4] = tm.rate_radps;
        o[5] = tm.current_a;
        o[6] = (double)tm.state;
        o[7] = (double)tm.faults;
        o[8] = ade->timeout_stop[a] ? 1.0 : 0.0;
    }
    const cmd_counters_t *c = ade_counters(ade);
    const double cnt[CNT_N] = { c->crc,
                                c->counter_repeat,
                                c->counter_jump,
                                c->length,
                                c->range,
                                c->mode,
                                c->unknown_id,
                                c->timeout,
                                c->accepted,
                                ade_node_state(ade),
                                ade->stale_heartbeats,
                                ade->rx_overflow,
                                s->port.stale_sensor_ticks };
    memcpy(&fi->val[CNT0], cnt, sizeof cnt);
}

static int start(fmu_inst_t *fi, char *err, size_t errlen)
{
    const double side = fi->val[P_SIDE], cp = fi->val[P_CMD_PERIOD], hp = fi->val[P_HB_PERIOD];
    if ((side != 0.0 && side != 1.0) || !(cp >= 1.0 && cp <= 1000.0) || !(hp >= 1.0 && hp <= 1000.0)) {
        snprintf(err, errlen,
                 "ade.fmu: side %g (0 or 1), cmd_period_ms %g or heartbeat_period_ms %g (1..1000) "
                 "out of range",
                 side, cp, hp);
        return -1;
    }
    ade_fmu_t *s = calloc(1, sizeof *s);
    if (s == NULL) {
        snprintf(err, errlen, "ade.fmu: out of memory");
        return -1;
    }
    s->side = (int)side;
    s->cmd_period_ms = (uint32_t)cp;
    s->hb_period_ms = (uint32_t)hp;
    s->extrapolate = fi->val[P_EXTRAPOLATE] != 0.0;
    ade_port_sil_init(&s->port, s->side == 0 ? ADE_SIDE_L : ADE_SIDE_R);
    ade_fmu_tx_init(&s->tx, s->side);
    fi->state = s;
    const ade_motor_t off[ADE_AXES] = { { 0 } };
    write_outputs(fi, off);
    return 0;
}

/* Enable edges as node commands: one for all axes when all six switch together. */
static void queue_enables(fmu_inst_t *fi, ade_fmu_t *s)
{
    uint8_t now = 0;
    for (unsigned a = 0; a < ADE_AXES; a++) {
        now |= (uint8_t)((fi->val[AX0 + a * AX_FIELDS + 4] != 0.0 ? 1U : 0U) << a);
    }
    const uint8_t edges[2] = { (uint8_t)(now & ~s->enabled), (uint8_t)(~now & s->enabled & 0x3FU) };
    const unsigned cmds[2] = { 1U /* CMD_NODE_ENABLE */, 2U /* CMD_NODE_DISABLE */ };
    for (unsigned e = 0; e < 2U; e++) {
        for (unsigned a = 0; a < ADE_AXES && edges[e] != 0U; a++) {
            ade_can_frame_t f;
            if (edges[e] == 0x3FU) {
                ade_fmu_tx_node(&s->tx, cmds[e], ADE_AXIS_ALL, &f);
                ade_port_sil_flight_rx(&s->port, &f);
                break;
            }
            if ((edges[e] >> a) & 1U) {
                ade_fmu_tx_node(&s->tx, cmds[e], a, &f);
                ade_port_sil_flight_rx(&s->port, &f);
            }
        }
    }
    s->enabled = now;
}

/* The OBC's frames of tick k: enables, heartbeat, axis commands (its order in obc_emu_step). */
static void queue_flight(fmu_inst_t *fi, ade_fmu_t *s, uint32_t k)
{
    queue_enables(fi, s);
    ade_can_frame_t f;
    if (fi->val[IN_HB_ON] != 0.0 && k % s->hb_period_ms == 0U) {
        const double mode = fi->val[IN_OBC_MODE];
        ade_fmu_tx_heartbeat(&s->tx, mode >= 0.0 && mode <= 15.0 ? (unsigned)mode : 15U, k, &f);
        ade_port_sil_flight_rx(&s->port, &f);
    }
    const bool due = k % s->cmd_period_ms == 0U;
    for (unsigned a = 0; a < ADE_AXES; a++) {
        const double *b = &fi->val[AX0 + a * AX_FIELDS];
        const ade_fmu_axis_cmd_t c = { b[0] >= 0.0 && b[0] <= 15.0 ? (unsigned)b[0] : 15U, b[1], b[2], b[3] };
        if (ade_fmu_tx_axis(&s->tx, a, &c, due, &f)) {
            ade_port_sil_flight_rx(&s->port, &f);
        }
    }
}

/* Sensor input f of position p at tick i of a step of ms ticks. At 1 ms, or
 * without a previous step, the input itself (the in-process coupling). Longer
 * steps: a plant outside the FMU holds its outputs for the whole step, which
 * a 1 kHz controller would see as a motor that stops and jumps (the drives'
 * encoder-against-back-EMF monitor latches on it). So the reading goes on at
 * the previous step's slope, the first-order extrapolation FMI 2.0 itself
 * offers for inputs (§4.2.2 input derivatives); the encoder's slope is taken
 * across its 16-bit wrap. */
static double reading(const fmu_inst_t *fi, const ade_fmu_t *s, unsigned idx, unsigned i)
{
    const double now = fi->val[SEN0 + idx];
    if (!s->extrapolate || !s->have_prev || i == 0U) {
        return now;
    }
    double d = now - s->prev[idx];
    if (idx % SEN_FIELDS == 0U) {
        d = remainder(d, 65536.0);
    }
    return now + d * (double)i / (double)s->prev_ms;
}

static int16_t sat16(double v)
{
    const double r = round(v);
    return (int16_t)(r > 32767.0 ? 32767.0 : (r < -32768.0 ? -32768.0 : r));
}

static void read_sensors(const fmu_inst_t *fi, const ade_fmu_t *s, unsigned i, ade_fmu_sensors_t *r)
{
    for (unsigned p = 0; p < 3U; p++) {
        const unsigned b = p * SEN_FIELDS;
        r->drv_encoder[p] = (uint16_t)((long)round(reading(fi, s, b + 0U, i)) & 0xFFFF);
        const double pot = round(reading(fi, s, b + 1U, i));
        r->str_pot[p] = (uint16_t)(pot < 0.0 ? 0.0 : (pot > 65535.0 ? 65535.0 : pot));
        r->str_rate[p] = sat16(reading(fi, s, b + 2U, i));
        r->drv_current_ma[p] = sat16(reading(fi, s, b + 3U, i));
        r->str_current_ma[p] = sat16(reading(fi, s, b + 4U, i));
        r->temp_dc[p] = sat16(reading(fi, s, b + 5U, i));
        r->drv_voltage_mv[p] = sat16(reading(fi, s, b + 6U, i));
    }
}

/* One firmware tick: the OBC's frames, SENSORS_*, SIL_TICK through the port. */
static int tick(fmu_inst_t *fi, ade_fmu_t *s, uint32_t k, const ade_fmu_sensors_t *sens, ade_motor_t motor[],
                char *err, size_t errlen)
{
    queue_flight(fi, s, k);
    uint8_t buf[64];
    uint32_t id = 0;
    uint8_t len = ade_fmu_pack_sensors(s->side, sens, k, buf, &id);
    ade_port_sil_out_t out;
    (void)ade_port_sil_io_rx(&s->port, id, buf, len, &out);
    len = ade_fmu_pack_tick(k, buf, &id);
    if (!ade_port_sil_io_rx(&s->port, id, buf, len, &out)) {
        snprintf(err, errlen, "ade.fmu: the port did not step at tick %u", (unsigned)k);
        return -1;
    }
    ade_fmu_unpack_motor(s->side, out.motor_data, out.motor_len, motor);
    return 0;
}

static int step(fmu_inst_t *fi, unsigned ms, char *err, size_t errlen)
{
    ade_fmu_t *s = fi->state;
    ade_motor_t motor[ADE_AXES];
    memset(motor, 0, sizeof motor);
    const uint32_t k0 = (uint32_t)llround(fi->time_s * 1e3);
    for (unsigned i = 0; i < ms; i++) {
        ade_fmu_sensors_t sens;
        read_sensors(fi, s, i, &sens);
        if (tick(fi, s, k0 + i, &sens, motor, err, errlen) != 0) {
            return -1;
        }
    }
    memcpy(s->prev, &fi->val[SEN0], sizeof s->prev);
    s->prev_ms = ms;
    s->have_prev = true;
    write_outputs(fi, motor);
    return 0;
}

static void stop(fmu_inst_t *fi)
{
    free(fi->state);
    fi->state = NULL;
}

const fmu_model_t fmu_model = {
    .name = "ade",
    .guid = "{6a1f3c2e-0d5b-4f1e-9c47-ade5110d0002}",
    .description = "ade-sil ADE firmware, one unit (sensors and axis commands in, motor commands and TM out)",
    .n_vars = ADE_NV,
    .describe = describe,
    .start = start,
    .step = step,
    .stop = stop,
};
