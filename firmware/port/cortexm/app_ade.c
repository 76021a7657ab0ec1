/*
 * The application of the Cortex-M4F cross build: one statically allocated
 * ADE, initialised once and stepped forever. The frame buffers are where a
 * board port would put what its CAN controller received and take what it
 * must send; the sensor block is where it would put the ADC and encoder
 * readings. Without hardware they stay zero: the image exists to prove the
 * link and to measure flash, RAM and stack, not to run on a board.
 */
#include <stdint.h>

#include "ade.h"
#include "cortexm_app.h"

/* Static, not on the stack: this is the per-instance RAM that
 * scripts/cross.sh reports (arm-none-eabi-nm -S, symbol s_ade). */
static ade_t s_ade;
static ade_can_frame_t s_rx[ADE_RX_MAX];
static ade_inputs_t s_in;
static ade_outputs_t s_out;

void cortexm_app_run(void)
{
    uint32_t tick = 0U;
    ade_init(&s_ade, ADE_SIDE_L);
    s_in.rx = s_rx;
    s_in.rx_count = 0U;
    /* A board port would wait for its 1 kHz timer here. */
    for (;;) {
        ade_step(&s_ade, tick, &s_in, &s_out);
        tick++;
    }
}
