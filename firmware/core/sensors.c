/**
 * @file sensors.c
 * @brief Raw sensor readings to joint values: encoder and potentiometer
 *        decoding, plausibility flags and the back-EMF rate estimate (sensors.h).
 */
#include "sensors.h"

#include <math.h>

#define SENSORS_TWO_PI 6.28318530717958647692f

int32_t sensors_enc_delta_counts(uint16_t now, uint16_t prev)
{
    /* Modular difference, then mapped onto the signed half range explicitly
     * (a direct unsigned-to-signed cast would be implementation-defined). */
    uint16_t d = (uint16_t)(now - prev);
    return (d >= 32768U) ? ((int32_t)d - 65536) : (int32_t)d;
}

float sensors_enc_rad_per_count(const sensors_cal_t *cal)
{
    return SENSORS_TWO_PI / (cal->enc_counts_per_rev * cal->gear_ratio);
}

void sensors_enc_reset(sensors_enc_t *s)
{
    s->last_counts = 0U;
    s->counts = 0;
    s->chunks = 0;
    s->rate_radps = 0.0f;
    s->primed = false;
}

/* Moves a whole chunk between counts and chunks, so that |counts| stays below
 * one chunk. chunks saturates at the ends of its range (2^51 counts, no
 * mission gets near it) instead of overflowing on an unbounded run; counts
 * then stays just inside its chunk, so the position holds at the extreme
 * (a signed overflow found by make prove, whose driver steps for ever). */
static void enc_carry(sensors_enc_t *s)
{
    if (s->counts >= SENSORS_ENC_CHUNK_COUNTS) {
        if (s->chunks < INT32_MAX) {
            s->counts -= SENSORS_ENC_CHUNK_COUNTS;
            s->chunks++;
        } else {
            s->counts = SENSORS_ENC_CHUNK_COUNTS - 1;
        }
    } else if (s->counts <= -SENSORS_ENC_CHUNK_COUNTS) {
        if (s->chunks > INT32_MIN) {
            s->counts += SENSORS_ENC_CHUNK_COUNTS;
            s->chunks--;
        } else {
            s->counts = 1 - SENSORS_ENC_CHUNK_COUNTS;
        }
    } else {
        /* Still inside the present chunk. */
    }
}

/* counts itself: |counts| < one chunk always (enc_carry takes a whole chunk
 * off after each step's change of at most 32768 counts). Written out where
 * the count is summed (it changes nothing), so that an analyser sees the sum
 * cannot overflow (make prove). */
static int32_t enc_within_chunk(int32_t counts)
{
    int32_t c;
    if (counts >= SENSORS_ENC_CHUNK_COUNTS) {
        c = SENSORS_ENC_CHUNK_COUNTS - 1;
    } else if (counts <= -SENSORS_ENC_CHUNK_COUNTS) {
        c = 1 - SENSORS_ENC_CHUNK_COUNTS;
    } else {
        c = counts;
    }
    return c;
}

void sensors_enc_update(sensors_enc_t *s, const sensors_cal_t *cal, uint16_t counts, float dt_s,
                        sensors_meas_t *out)
{
    float k = sensors_enc_rad_per_count(cal);
    out->flags = SENS_FLAG_NONE;
    out->delta_rad = 0.0f;
    if (!s->primed) {
        s->primed = true;
        s->last_counts = counts;
        s->rate_radps = 0.0f;
    } else {
        int32_t dc = sensors_enc_delta_counts(counts, s->last_counts);
        s->last_counts = counts;
        float delta = (float)dc * k;
        float rate = delta / dt_s;
        if (fabsf(rate) > cal->enc_jump_radps) {
            out->flags |= SENS_FLAG_ENC_JUMP;
        } else {
            /* |dc| <= 32768 is far below a chunk, so one carry suffices. */
            s->counts = enc_within_chunk(s->counts) + dc;
            enc_carry(s);
            s->rate_radps = rate;
            out->delta_rad = delta;
        }
    }
    if (fabsf(s->rate_radps) > cal->overspeed_radps) {
        out->flags |= SENS_FLAG_OVERSPEED;
    }
    out->pos_rad = ((float)s->chunks * ((float)SENSORS_ENC_CHUNK_COUNTS * k)) + ((float)s->counts * k);
    out->rate_radps = s->rate_radps;
}

uint8_t sensors_pot_check(uint16_t counts, const sensors_cal_t *cal)
{
    uint8_t flag = SENS_FLAG_NONE;
    if (counts < cal->pot_min_counts) {
        flag = SENS_FLAG_POT_LOW;
    } else if (counts > cal->pot_max_counts) {
        flag = SENS_FLAG_POT_HIGH;
    } else {
        /* in the valid range */
    }
    return flag;
}

float sensors_pot_to_rad(uint16_t counts, const sensors_cal_t *cal)
{
    return ((float)counts - cal->pot_zero_counts) * cal->pot_rad_per_count;
}

float sensors_str_rate_to_radps(int16_t counts, const sensors_cal_t *cal)
{
    return (float)counts * cal->rate_sensor_radps_per_count / cal->gear_ratio;
}

void sensors_pot_reset(sensors_pot_t *s)
{
    s->last_pos_rad = 0.0f;
    s->primed = false;
}

void sensors_str_update(sensors_pot_t *s, const sensors_cal_t *cal, uint16_t pot_counts, int16_t rate_counts,
                        sensors_meas_t *out)
{
    uint8_t flags = sensors_pot_check(pot_counts, cal);
    out->delta_rad = 0.0f;
    if (flags == SENS_FLAG_NONE) {
        float pos = sensors_pot_to_rad(pot_counts, cal);
        out->delta_rad = s->primed ? (pos - s->last_pos_rad) : 0.0f;
        s->last_pos_rad = pos;
        s->primed = true;
    }
    out->pos_rad = s->last_pos_rad;
    out->rate_radps = sensors_str_rate_to_radps(rate_counts, cal);
    if (fabsf(out->rate_radps) > cal->overspeed_radps) {
        flags |= SENS_FLAG_OVERSPEED;
    }
    out->flags = flags;
}
