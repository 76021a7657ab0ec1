/*
 * Clean fixture of the lint self-test: it uses what the firmware is allowed
 * to use (sqrtf, memcpy, memset, a switch with default, const pointers) so a
 * gate that rejects ordinary code is caught as well as one that accepts all.
 */
#include "good.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

float good_rms_a(const float samples_a[GOOD_SAMPLES])
{
    float rms_a = 0.0f;
    if (samples_a != NULL) {
        float sum_a2 = 0.0f;
        for (uint32_t i = 0U; i < GOOD_SAMPLES; i++) {
            sum_a2 += samples_a[i] * samples_a[i];
        }
        rms_a = sqrtf(sum_a2 / (float)GOOD_SAMPLES);
    }
    return rms_a;
}

int32_t good_pack_current(float current_a, uint8_t payload[8])
{
    int32_t result = -1;
    if (payload != NULL) {
        /* 1 mA per bit, saturated to the int16 range of the signal. */
        float scaled = current_a * 1000.0f;
        int32_t raw = 0;
        uint8_t bytes[2];
        if (scaled > 32767.0f) {
            raw = 32767;
        } else if (scaled < -32768.0f) {
            raw = -32768;
        } else {
            raw = (int32_t)scaled;
        }
        bytes[0] = (uint8_t)((uint32_t)raw & 0xFFU);
        bytes[1] = (uint8_t)(((uint32_t)raw >> 8U) & 0xFFU);
        (void)memset(payload, 0, 8U);
        (void)memcpy(payload, bytes, sizeof bytes);
        result = 0;
    }
    return result;
}

int32_t good_dir_sign(good_dir_t dir)
{
    int32_t sign;
    switch (dir) {
    case GOOD_DIR_FORWARD:
        sign = 1;
        break;
    case GOOD_DIR_REVERSE:
        sign = -1;
        break;
    default:
        sign = 0;
        break;
    }
    return sign;
}
