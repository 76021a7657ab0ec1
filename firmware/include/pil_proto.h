/**
 * @file pil_proto.h
 * @brief The processor-in-the-loop link between the harness and the ADE image
 *        on the emulated MPS2 board: framing, message types and the CRC, shared
 *        by the image (firmware/port/mps2/pil_link.c) and the harness
 *        (sil/harness/transport/pil_host.c)
 *        so that both ends agree by construction.
 *
 * A frame on the UART: 0xA5 0x5A, the payload length (u16, little-endian), the
 * payload, then the CRC-16/CCITT-FALSE of the length bytes and the payload
 * (u16, little-endian). The first payload byte is the message type. All
 * multi-byte fields are little-endian.
 *
 * Harness -> image                      image -> harness
 *   HELLO   side u8 [, flags u8]          HELLO_ACK  version u8, side u8, wrapper u32
 *                                                    (SysTick counts the timing adds
 *                                                    around an empty step)
 *   TICK    n u8, n records:              TICK_ACK   n u8, n steps:
 *             kind u8 (IO, FLIGHT,                     record u8 (its SIL_TICK's index),
 *             RESET), id u32, len u8,                  tick u32, cost u32 (SysTick counts),
 *             data[len]                                n_flight u8, n x (id u32, len u8, data),
 *                                                      motor id u32, len u8, data,
 *                                                      PIL_NCOUNT x u32 counters
 *   STATS   (empty)                       STATS_ACK  steps u32, sum u64, max u32
 *                                                    (SysTick counts), stack used u32,
 *                                                    stack size u32 (bytes)
 *   CALIB   iterations u32                CALIB_ACK  counts u32 (a 2-instruction loop)
 * With PIL_HELLO_STATE in HELLO's flags each step ends with the ADE state a
 * campaign observer reads (sil/campaign/campaign_observe.c): rx_overflow u32,
 * hb_ok u8, then per axis has_cmd u8, last_cmd (axis u8, mode u8, target,
 * rate limit, accel limit: f32 bits as u32), timeout_stop u8, faults u16,
 * state u8, stop deceleration (f32 bits as u32); PIL_STATE_LEN bytes.
 * Per tick the records are what the bus models delivered to the node, in the
 * in-process order: the flight frames reached by each SIL_TICK just before it,
 * so the image calls the SIL port (firmware/port/sil) exactly as the
 * in-process harness does (docs/design.md §4).
 */
#ifndef PIL_PROTO_H
#define PIL_PROTO_H

#include <stdint.h>

#define PIL_SYNC0       0xA5U
#define PIL_SYNC1       0x5AU
#define PIL_PAYLOAD_MAX 1536U
#define PIL_VERSION     2U

#define PIL_MSG_HELLO     0x01U
#define PIL_MSG_TICK      0x02U
#define PIL_MSG_STATS     0x03U
#define PIL_MSG_CALIB     0x04U
#define PIL_MSG_REPLY     0x80U /**< reply type = request type | PIL_MSG_REPLY */
#define PIL_MSG_HELLO_ACK 0x81U
#define PIL_MSG_TICK_ACK  0x82U
#define PIL_MSG_STATS_ACK 0x83U
#define PIL_MSG_CALIB_ACK 0x84U
#define PIL_MSG_NAK       0xFFU /**< the image got a frame with a bad CRC or length, or a bad request */

#define PIL_REC_IO     0U /**< an I/O-bus frame (SENSORS_*, SIL_TICK) */
#define PIL_REC_FLIGHT 1U /**< a flight-bus frame for the receive queue */
#define PIL_REC_RESET  2U /**< power-on: ade_init again (a node_reset fault) */

#define PIL_HELLO_STATE 0x01U /**< HELLO flag: each step's answer carries the ADE state */
#define PIL_STATE_AXIS  23U   /**< bytes of one axis in the state block */
#define PIL_STATE_LEN   (5U + (6U * PIL_STATE_AXIS))

/** Counters per step: the nine cmd_counters_t fields, steps, stale_sensor_ticks. */
#define PIL_NCOUNT 11U

/** SIL_TICK records one TICK may carry (steps in one answer). */
#define PIL_STEPS_MAX 4U

/** CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF), one byte at a time. */
static inline uint16_t pil_crc16(uint16_t crc, const uint8_t *p, uint32_t n)
{
    uint16_t c = crc;
    for (uint32_t i = 0U; i < n; i++) {
        c = (uint16_t)(c ^ (uint16_t)((uint16_t)p[i] << 8U));
        for (uint32_t b = 0U; b < 8U; b++) {
            c = ((c & 0x8000U) != 0U) ? (uint16_t)((uint16_t)(c << 1U) ^ 0x1021U) : (uint16_t)(c << 1U);
        }
    }
    return c;
}

#endif /* PIL_PROTO_H */
