/*
 * broken_rx.c - the self-test of the proof gate (`make prove-selftest`, part
 * of `make prove`): a deliberately broken copy of ade.c's rx_cost, with its
 * own driver, on which scripts/prove.sh must FAIL.
 *
 * The copy makes two classic receive-path mistakes the real function does
 * not: it divides by a received byte (zero is a valid byte) and it indexes a
 * table by a received byte (any of 0..255 against a table of 8 entries).
 * Eva must report both as alarms that the justified-alarms file does not
 * list; mk/prove.mk checks that the gate exits 1 and names both.
 */
#include "__fc_builtin.h"

#include "ade.h"

static const uint32_t cost_of_dlc[ADE_CAN_MAX_DLC] = { 1U, 1U, 1U, 1U, 1U, 1U, 1U, 2U };

/* Broken: data[0] may be 0 (division by zero), data[1] may be >= 8 (out of bounds). */
static uint32_t broken_rx_cost(const ade_can_frame_t *frame)
{
    const uint32_t per_frame = ADE_RX_PER_STEP / (uint32_t)frame->data[0];
    return per_frame + cost_of_dlc[frame->data[1]];
}

int main(void)
{
    ade_can_frame_t frame;
    uint32_t total = 0U;
    /*@ loop invariant reached: \true; */
    while (Frama_C_nondet(0, 1) != 0) {
        Frama_C_make_unknown((char *)&frame, sizeof frame);
        total = broken_rx_cost(&frame);
    }
    return (int)(total & 1U);
}
