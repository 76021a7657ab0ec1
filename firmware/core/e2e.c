/**
 * @file e2e.c
 * @brief CRC-8 SAE J1850 and alive-counter checks; see e2e.h for the contract.
 */
#include "e2e.h"

#define CRC8_INIT   0xFFU
#define CRC8_XOROUT 0xFFU

/* CRC of each byte value for the SAE J1850 polynomial 0x1D, MSB first: a table lookup per
 * byte instead of eight shift/xor steps (the receive path checks up to eight
 * frames in one step, and this halves the worst step). Generated from the
 * polynomial; test_e2e checks it against the published check values. */
static const uint8_t crc8_table[256] = {
    0x00U, 0x1DU, 0x3AU, 0x27U, 0x74U, 0x69U, 0x4EU, 0x53U, 0xE8U, 0xF5U, 0xD2U, 0xCFU, 0x9CU, 0x81U, 0xA6U,
    0xBBU, 0xCDU, 0xD0U, 0xF7U, 0xEAU, 0xB9U, 0xA4U, 0x83U, 0x9EU, 0x25U, 0x38U, 0x1FU, 0x02U, 0x51U, 0x4CU,
    0x6BU, 0x76U, 0x87U, 0x9AU, 0xBDU, 0xA0U, 0xF3U, 0xEEU, 0xC9U, 0xD4U, 0x6FU, 0x72U, 0x55U, 0x48U, 0x1BU,
    0x06U, 0x21U, 0x3CU, 0x4AU, 0x57U, 0x70U, 0x6DU, 0x3EU, 0x23U, 0x04U, 0x19U, 0xA2U, 0xBFU, 0x98U, 0x85U,
    0xD6U, 0xCBU, 0xECU, 0xF1U, 0x13U, 0x0EU, 0x29U, 0x34U, 0x67U, 0x7AU, 0x5DU, 0x40U, 0xFBU, 0xE6U, 0xC1U,
    0xDCU, 0x8FU, 0x92U, 0xB5U, 0xA8U, 0xDEU, 0xC3U, 0xE4U, 0xF9U, 0xAAU, 0xB7U, 0x90U, 0x8DU, 0x36U, 0x2BU,
    0x0CU, 0x11U, 0x42U, 0x5FU, 0x78U, 0x65U, 0x94U, 0x89U, 0xAEU, 0xB3U, 0xE0U, 0xFDU, 0xDAU, 0xC7U, 0x7CU,
    0x61U, 0x46U, 0x5BU, 0x08U, 0x15U, 0x32U, 0x2FU, 0x59U, 0x44U, 0x63U, 0x7EU, 0x2DU, 0x30U, 0x17U, 0x0AU,
    0xB1U, 0xACU, 0x8BU, 0x96U, 0xC5U, 0xD8U, 0xFFU, 0xE2U, 0x26U, 0x3BU, 0x1CU, 0x01U, 0x52U, 0x4FU, 0x68U,
    0x75U, 0xCEU, 0xD3U, 0xF4U, 0xE9U, 0xBAU, 0xA7U, 0x80U, 0x9DU, 0xEBU, 0xF6U, 0xD1U, 0xCCU, 0x9FU, 0x82U,
    0xA5U, 0xB8U, 0x03U, 0x1EU, 0x39U, 0x24U, 0x77U, 0x6AU, 0x4DU, 0x50U, 0xA1U, 0xBCU, 0x9BU, 0x86U, 0xD5U,
    0xC8U, 0xEFU, 0xF2U, 0x49U, 0x54U, 0x73U, 0x6EU, 0x3DU, 0x20U, 0x07U, 0x1AU, 0x6CU, 0x71U, 0x56U, 0x4BU,
    0x18U, 0x05U, 0x22U, 0x3FU, 0x84U, 0x99U, 0xBEU, 0xA3U, 0xF0U, 0xEDU, 0xCAU, 0xD7U, 0x35U, 0x28U, 0x0FU,
    0x12U, 0x41U, 0x5CU, 0x7BU, 0x66U, 0xDDU, 0xC0U, 0xE7U, 0xFAU, 0xA9U, 0xB4U, 0x93U, 0x8EU, 0xF8U, 0xE5U,
    0xC2U, 0xDFU, 0x8CU, 0x91U, 0xB6U, 0xABU, 0x10U, 0x0DU, 0x2AU, 0x37U, 0x64U, 0x79U, 0x5EU, 0x43U, 0xB2U,
    0xAFU, 0x88U, 0x95U, 0xC6U, 0xDBU, 0xFCU, 0xE1U, 0x5AU, 0x47U, 0x60U, 0x7DU, 0x2EU, 0x33U, 0x14U, 0x09U,
    0x7FU, 0x62U, 0x45U, 0x58U, 0x0BU, 0x16U, 0x31U, 0x2CU, 0x97U, 0x8AU, 0xADU, 0xB0U, 0xE3U, 0xFEU, 0xD9U,
    0xC4U,
};

uint8_t e2e_crc8_update(uint8_t crc, const uint8_t *data, uint32_t len)
{
    uint8_t c = crc;
    for (uint32_t i = 0U; i < len; i++) {
        c = crc8_table[(uint8_t)(c ^ data[i])];
    }
    return c;
}

/* The same CRC as e2e_crc8_update over the ID's two bytes and data[1..7],
 * written out: every frame of a step is checked here, and without the loop's
 * counter and the calls it is about 16 instructions a frame cheaper on the
 * Cortex-M4F (the worst step checks two). */
uint8_t e2e_frame_crc(uint16_t data_id, const uint8_t data[E2E_FRAME_LEN])
{
    uint8_t c = crc8_table[(uint8_t)(CRC8_INIT ^ (uint8_t)(data_id & 0xFFU))];
    c = crc8_table[(uint8_t)(c ^ (uint8_t)(data_id >> 8U))];
    c = crc8_table[(uint8_t)(c ^ data[1])];
    c = crc8_table[(uint8_t)(c ^ data[2])];
    c = crc8_table[(uint8_t)(c ^ data[3])];
    c = crc8_table[(uint8_t)(c ^ data[4])];
    c = crc8_table[(uint8_t)(c ^ data[5])];
    c = crc8_table[(uint8_t)(c ^ data[6])];
    c = crc8_table[(uint8_t)(c ^ data[7])];
    return (uint8_t)(c ^ CRC8_XOROUT);
}

void e2e_rx_init(e2e_rx_t *rx, uint8_t max_delta)
{
    rx->last_counter = 0U;
    rx->synced = false;
    rx->max_delta = (max_delta == 0U) ? 1U : max_delta;
    rx->lost_frames = 0U;
    rx->candidate = 0U;
    rx->has_candidate = false;
}

/* Counter step from 'from' to 'to', modulo the counter range; both are below
 * E2E_COUNTER_MOD, so one conditional add does what a division would. */
static uint8_t counter_delta(uint8_t from, uint8_t to)
{
    return (to >= from) ? (uint8_t)(to - from) : (uint8_t)((to + E2E_COUNTER_MOD) - from);
}

/* Accepts a frame whose counter is 'delta' (1 .. max_delta) after the reference. */
static e2e_result_t accept(e2e_rx_t *rx, uint8_t counter, uint8_t delta)
{
    rx->last_counter = counter;
    rx->lost_frames = (uint8_t)(delta - 1U);
    rx->has_candidate = false;
    return (delta == 1U) ? E2E_OK : E2E_OK_LOST;
}

/* The counter check of a frame with a good CRC, once synchronised (rule in e2e.h). */
static e2e_result_t check_sequence(e2e_rx_t *rx, uint8_t counter)
{
    e2e_result_t result;
    const uint8_t delta = counter_delta(rx->last_counter, counter);
    if ((delta >= 1U) && (delta <= rx->max_delta)) {
        result = accept(rx, counter, delta);
    } else if (delta == 0U) {
        result = E2E_REPEATED;
    } else {
        const uint8_t from_candidate = counter_delta(rx->candidate, counter);
        if (rx->has_candidate && (from_candidate >= 1U) && (from_candidate <= rx->max_delta)) {
            result = accept(rx, counter, from_candidate);
        } else {
            rx->candidate = counter;
            rx->has_candidate = true;
            result = E2E_WRONG_SEQUENCE;
        }
    }
    return result;
}

e2e_result_t e2e_check(e2e_rx_t *rx, uint16_t data_id, const uint8_t *data, uint8_t len)
{
    e2e_result_t result;
    if (len != E2E_FRAME_LEN) {
        result = E2E_WRONG_LENGTH;
    } else if (e2e_frame_crc(data_id, data) != data[E2E_CRC_BYTE]) {
        result = E2E_BAD_CRC;
    } else {
        const uint8_t counter = (uint8_t)(data[E2E_COUNTER_BYTE] & 0x0FU);
        if (counter >= E2E_COUNTER_MOD) {
            result = E2E_BAD_COUNTER;
        } else if (!rx->synced) {
            rx->synced = true;
            rx->last_counter = counter;
            rx->lost_frames = 0U;
            rx->has_candidate = false;
            result = E2E_OK;
        } else {
            result = check_sequence(rx, counter);
        }
    }
    return result;
}

void e2e_tx_init(e2e_tx_t *tx)
{
    tx->counter = 0U;
}

void e2e_protect(e2e_tx_t *tx, uint16_t data_id, uint8_t data[E2E_FRAME_LEN])
{
    data[E2E_COUNTER_BYTE] = (uint8_t)((data[E2E_COUNTER_BYTE] & 0xF0U) | (tx->counter & 0x0FU));
    data[E2E_CRC_BYTE] = e2e_frame_crc(data_id, data);
    tx->counter = (uint8_t)((tx->counter + 1U) % E2E_COUNTER_MOD);
}
