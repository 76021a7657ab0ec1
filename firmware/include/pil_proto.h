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

/** The CRC-16/CCITT-FALSE of each value of the register's top byte (poly
 *  0x1021, MSB first), so that a byte costs one look-up instead of eight
 *  shift/xor steps: the link's CRC over some 300 bytes a tick was about 60 %
 *  of the image's instructions in a QEMU exec trace). Generated from the
 *  polynomial; tests/pil/pil_calib.py checks frames both ways. */
static const uint16_t pil_crc16_table[256] = {
    0x0000U, 0x1021U, 0x2042U, 0x3063U, 0x4084U, 0x50A5U, 0x60C6U, 0x70E7U, 0x8108U, 0x9129U, 0xA14AU,
    0xB16BU, 0xC18CU, 0xD1ADU, 0xE1CEU, 0xF1EFU, 0x1231U, 0x0210U, 0x3273U, 0x2252U, 0x52B5U, 0x4294U,
    0x72F7U, 0x62D6U, 0x9339U, 0x8318U, 0xB37BU, 0xA35AU, 0xD3BDU, 0xC39CU, 0xF3FFU, 0xE3DEU, 0x2462U,
    0x3443U, 0x0420U, 0x1401U, 0x64E6U, 0x74C7U, 0x44A4U, 0x5485U, 0xA56AU, 0xB54BU, 0x8528U, 0x9509U,
    0xE5EEU, 0xF5CFU, 0xC5ACU, 0xD58DU, 0x3653U, 0x2672U, 0x1611U, 0x0630U, 0x76D7U, 0x66F6U, 0x5695U,
    0x46B4U, 0xB75BU, 0xA77AU, 0x9719U, 0x8738U, 0xF7DFU, 0xE7FEU, 0xD79DU, 0xC7BCU, 0x48C4U, 0x58E5U,
    0x6886U, 0x78A7U, 0x0840U, 0x1861U, 0x2802U, 0x3823U, 0xC9CCU, 0xD9EDU, 0xE98EU, 0xF9AFU, 0x8948U,
    0x9969U, 0xA90AU, 0xB92BU, 0x5AF5U, 0x4AD4U, 0x7AB7U, 0x6A96U, 0x1A71U, 0x0A50U, 0x3A33U, 0x2A12U,
    0xDBFDU, 0xCBDCU, 0xFBBFU, 0xEB9EU, 0x9B79U, 0x8B58U, 0xBB3BU, 0xAB1AU, 0x6CA6U, 0x7C87U, 0x4CE4U,
    0x5CC5U, 0x2C22U, 0x3C03U, 0x0C60U, 0x1C41U, 0xEDAEU, 0xFD8FU, 0xCDECU, 0xDDCDU, 0xAD2AU, 0xBD0BU,
    0x8D68U, 0x9D49U, 0x7E97U, 0x6EB6U, 0x5ED5U, 0x4EF4U, 0x3E13U, 0x2E32U, 0x1E51U, 0x0E70U, 0xFF9FU,
    0xEFBEU, 0xDFDDU, 0xCFFCU, 0xBF1BU, 0xAF3AU, 0x9F59U, 0x8F78U, 0x9188U, 0x81A9U, 0xB1CAU, 0xA1EBU,
    0xD10CU, 0xC12DU, 0xF14EU, 0xE16FU, 0x1080U, 0x00A1U, 0x30C2U, 0x20E3U, 0x5004U, 0x4025U, 0x7046U,
    0x6067U, 0x83B9U, 0x9398U, 0xA3FBU, 0xB3DAU, 0xC33DU, 0xD31CU, 0xE37FU, 0xF35EU, 0x02B1U, 0x1290U,
    0x22F3U, 0x32D2U, 0x4235U, 0x5214U, 0x6277U, 0x7256U, 0xB5EAU, 0xA5CBU, 0x95A8U, 0x8589U, 0xF56EU,
    0xE54FU, 0xD52CU, 0xC50DU, 0x34E2U, 0x24C3U, 0x14A0U, 0x0481U, 0x7466U, 0x6447U, 0x5424U, 0x4405U,
    0xA7DBU, 0xB7FAU, 0x8799U, 0x97B8U, 0xE75FU, 0xF77EU, 0xC71DU, 0xD73CU, 0x26D3U, 0x36F2U, 0x0691U,
    0x16B0U, 0x6657U, 0x7676U, 0x4615U, 0x5634U, 0xD94CU, 0xC96DU, 0xF90EU, 0xE92FU, 0x99C8U, 0x89E9U,
    0xB98AU, 0xA9ABU, 0x5844U, 0x4865U, 0x7806U, 0x6827U, 0x18C0U, 0x08E1U, 0x3882U, 0x28A3U, 0xCB7DU,
    0xDB5CU, 0xEB3FU, 0xFB1EU, 0x8BF9U, 0x9BD8U, 0xABBBU, 0xBB9AU, 0x4A75U, 0x5A54U, 0x6A37U, 0x7A16U,
    0x0AF1U, 0x1AD0U, 0x2AB3U, 0x3A92U, 0xFD2EU, 0xED0FU, 0xDD6CU, 0xCD4DU, 0xBDAAU, 0xAD8BU, 0x9DE8U,
    0x8DC9U, 0x7C26U, 0x6C07U, 0x5C64U, 0x4C45U, 0x3CA2U, 0x2C83U, 0x1CE0U, 0x0CC1U, 0xEF1FU, 0xFF3EU,
    0xCF5DU, 0xDF7CU, 0xAF9BU, 0xBFBAU, 0x8FD9U, 0x9FF8U, 0x6E17U, 0x7E36U, 0x4E55U, 0x5E74U, 0x2E93U,
    0x3EB2U, 0x0ED1U, 0x1EF0U,
};

/** CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF), one table look-up a byte. */
static inline uint16_t pil_crc16(uint16_t crc, const uint8_t *p, uint32_t n)
{
    uint16_t c = crc;
    for (uint32_t i = 0U; i < n; i++) {
        c = (uint16_t)((uint16_t)(c << 8U) ^ pil_crc16_table[(uint8_t)((c >> 8U) ^ p[i])]);
    }
    return c;
}

#endif /* PIL_PROTO_H */
