/**
 * @file e2e.c
 * @brief CRC-8 SAE J1850 and alive-counter checks; see e2e.h for the contract.
 */
#include "e2e.h"

#define CRC8_POLY   0x1DU
#define CRC8_INIT   0xFFU
#define CRC8_XOROUT 0xFFU

uint8_t e2e_crc8_update(uint8_t crc, const uint8_t *data, uint32_t len)
{
    uint8_t c = crc;
    for (uint32_t i = 0U; i < len; i++) {
        c ^= data[i];
        for (uint32_t bit = 0U; bit < 8U; bit++) {
            if ((c & 0x80U) != 0U) {
                c = (uint8_t)((uint8_t)(c << 1U) ^ CRC8_POLY);
            } else {
                c = (uint8_t)(c << 1U);
            }
        }
    }
    return c;
}

uint8_t e2e_frame_crc(uint16_t data_id, const uint8_t data[E2E_FRAME_LEN])
{
    const uint8_t id_bytes[2] = { (uint8_t)(data_id & 0xFFU), (uint8_t)(data_id >> 8U) };
    uint8_t crc = e2e_crc8_update(CRC8_INIT, id_bytes, 2U);
    crc = e2e_crc8_update(crc, &data[1], E2E_FRAME_LEN - 1U);
    return (uint8_t)(crc ^ CRC8_XOROUT);
}

void e2e_rx_init(e2e_rx_t *rx, uint8_t max_delta)
{
    rx->last_counter = 0U;
    rx->synced = false;
    rx->max_delta = (max_delta == 0U) ? 1U : max_delta;
    rx->lost_frames = 0U;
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
            result = E2E_OK;
        } else {
            const uint8_t delta = (uint8_t)(((counter + E2E_COUNTER_MOD) - rx->last_counter) % E2E_COUNTER_MOD);
            rx->last_counter = counter;
            rx->lost_frames = (delta > 1U) ? (uint8_t)(delta - 1U) : 0U;
            if (delta == 0U) {
                result = E2E_REPEATED;
            } else if (delta == 1U) {
                result = E2E_OK;
            } else if (delta <= rx->max_delta) {
                result = E2E_OK_LOST;
            } else {
                result = E2E_WRONG_SEQUENCE;
            }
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
