/*
 * prove_core.c - Frama-C Eva analysis driver of the ADE core (firmware/core and
 * the generated CAN codecs it calls), for `make prove` (mk/prove.mk).
 *
 * Not compiled into anything: Eva reads it together with the firmware sources
 * and follows main() below. The driver is the most general port the core can
 * have (issue 19, firmware/DEVIATIONS.md "Absence of runtime errors"):
 * ade_init for either side, then ade_step for ever, where every input of each
 * step is any value its C type allows, drawn afresh each step:
 *   - the frames received: any count 0..UINT32_MAX (ade_step takes at most
 *     ADE_RX_MAX and counts the rest), each frame any ID, any length byte
 *     (0..255, not only 0..8), any data bytes;
 *   - every sensor reading of ade_sensors_t, the stale flag, the port's
 *     counters (overruns, worst step time) and the tick.
 * Between steps, in any order, the driver also calls what the ports and the
 * OBC side use of the core's interface: the telemetry snapshot and the
 * counters, the acceptance filter, the parameter names, the E2E sender and
 * the receive resynchronisation, each with any argument (firmware/port/...,
 * sil/obc). So every function of firmware/core is analysed (make prove
 * checks it).
 * The one assumption the port makes true is that in->rx points to rx_count
 * readable frames: the driver hands over a buffer of ADE_RX_MAX frames, all
 * of which may be read, so a count above it is only seen as a count.
 */
#include "__fc_builtin.h"

#include "ade.h"
#include "axis_params.h"
#include "fw_math.h"
#include "params.h"

static ade_t ade;
static ade_can_frame_t frames[ADE_RX_MAX];
static ade_inputs_t in;
static ade_outputs_t out;

/* Any value of the type, from Eva's point of view. */
static uint32_t any_u32(void)
{
    uint32_t v;
    Frama_C_make_unknown((char *)&v, sizeof v);
    return v;
}

static void any_inputs(void)
{
    Frama_C_make_unknown((char *)frames, sizeof frames);
    Frama_C_make_unknown((char *)&in.sensors, sizeof in.sensors);
    in.rx = frames;
    in.rx_count = any_u32();
    in.port_overruns = any_u32();
    in.port_worst_step_us = any_u32();
    in.sensors_stale = (Frama_C_interval(0, 1) != 0);
}

static uint8_t any_u8(void)
{
    uint8_t v;
    Frama_C_make_unknown((char *)&v, sizeof v);
    return v;
}

/* The rest of the interface, as the ports and the OBC side call it. */
static void port_calls(void)
{
    axis_tm_t tm;
    cmd_filter_t filter;
    e2e_tx_t tx;
    uint8_t data[E2E_FRAME_LEN];
    const ade_side_t side = (Frama_C_interval(0, 1) != 0) ? ADE_SIDE_R : ADE_SIDE_L;
    if (ade_axis_tm(&ade, any_u32(), &tm)) {
        /* The telemetry snapshot is the core's float output (issue 19: no
         * NaN or infinity reaches an output). */
        /*@ assert tm_finite: \is_finite(tm.pos_rad) && \is_finite(tm.rate_radps) &&
                   \is_finite(tm.current_a) && \is_finite(tm.ref_pos_rad) &&
                   \is_finite(tm.ref_rate_radps) && \is_finite(tm.pos_err_rad) &&
                   \is_finite(tm.cmd_current_a) && \is_finite(tm.keepgoing_a) &&
                   \is_finite(tm.kick_a) && \is_finite(tm.emf_rate_radps); */
    }
    (void)ade_counters(&ade);
    (void)ade_node_state(&ade);
    cmd_filter(side, &filter);
    (void)cmd_filter_match(side, any_u32());
    (void)params_name(any_u8());
    e2e_tx_init(&tx);
    Frama_C_make_unknown((char *)data, sizeof data);
    e2e_protect(&tx, (uint16_t)any_u32(), data);
    if (Frama_C_nondet(0, 1) != 0) {
        cmd_resync(&ade.rx);
    }
}

/* The functions only the unit tests call (they are part of the modules'
 * tested interfaces): the integrator of every axis, which must stay finite
 * (ctrl.h: bounded by its clamp), the closed-form planner on any finite
 * floats (see below), and the CRC over any bytes (e2e_frame_crc has its
 * look-ups written out, so the receive path no longer calls it). */
static void test_interface_calls(void)
{
    planner_rtr_t rtr;
    planner_rtr_args_t args;
    uint8_t bytes[E2E_FRAME_LEN];
    Frama_C_make_unknown((char *)bytes, sizeof bytes);
    (void)e2e_crc8_update(any_u8(), bytes, (uint32_t)Frama_C_interval(0, (int)E2E_FRAME_LEN));
    /* params_write_axis (the validating write of one field; the ADE's own
     * PARAM_WRITE validates once, in axis_set_params): on a kind's default set,
     * as the ADE keeps one, with any identifier and a value taken from any bit
     * pattern as the bus's is (fw_float_from_bits). */
    const axis_kind_t kind = (Frama_C_nondet(0, 1) != 0) ? AXIS_KIND_DRV : AXIS_KIND_STR;
    axis_params_t set;
    (void)axis_params_default(kind, &set);
    float value = 0.0f;
    if (fw_float_from_bits(any_u32(), &value)) {
        (void)params_write_axis(kind, &set, any_u8(), value);
    }
    for (uint32_t i = 0U; i < ADE_AXES; i++) {
        const float integ = ctrl_integrator_a(&ade.axis[i].ctrl);
        /*@ assert integrator_finite: \is_finite(integ); */
    }
    /* Any bit pattern of every argument, NaN and infinities included: they
     * come through memory, judged on their bits before they are read (the
     * core never calls this function; tests/firmware/test_planner.c does). */
    Frama_C_make_unknown((char *)&args, sizeof args);
    if (planner_rest_to_rest(&args, &rtr)) {
        /*@ assert rtr_finite: \is_finite(rtr.duration_s) && \is_finite(rtr.accel_radps2) &&
                   \is_finite(rtr.peak_rate_radps) && \is_finite(rtr.accel_time_s); */
    }
}

/* One ADE of the given side for ever. Each side is its own call site, so Eva
 * keeps the two apart (the side decides which IDs are ours). */
static void run(ade_side_t side)
{
    ade_init(&ade, side);
    /*@ loop invariant reached: \true; */
    while (Frama_C_nondet(0, 1) != 0) {
        any_inputs();
        ade_step(&ade, any_u32(), &in, &out);
        if (Frama_C_nondet(0, 1) != 0) {
            port_calls();
        }
        if (Frama_C_nondet(0, 1) != 0) {
            test_interface_calls();
        }
    }
}

int main(void)
{
    if (Frama_C_nondet(0, 1) != 0) {
        run(ADE_SIDE_L);
    } else {
        run(ADE_SIDE_R);
    }
    return 0;
}
