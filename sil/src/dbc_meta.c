/* dbc_meta.c — lookup and generic little-endian codec over the generated signal tables. */
#include "dbc_meta.h"

#include <math.h>
#include <string.h>

const dbc_message_t *dbc_find_message(const dbc_database_t *db, const char *name)
{
    for (uint16_t i = 0; i < db->nmessages; i++) {
        if (strcmp(db->messages[i].name, name) == 0) {
            return &db->messages[i];
        }
    }
    return NULL;
}

const dbc_message_t *dbc_find_message_id(const dbc_database_t *db, uint32_t id)
{
    for (uint16_t i = 0; i < db->nmessages; i++) {
        if (db->messages[i].id == id) {
            return &db->messages[i];
        }
    }
    return NULL;
}

const dbc_signal_t *dbc_find_signal(const dbc_message_t *m, const char *name)
{
    for (uint8_t i = 0; i < m->nsignals; i++) {
        if (strcmp(m->signals[i].name, name) == 0) {
            return &m->signals[i];
        }
    }
    return NULL;
}

bool dbc_choice_value(const dbc_signal_t *s, const char *name, double *value)
{
    for (uint8_t i = 0; i < s->nchoices; i++) {
        if (strcmp(s->choices[i].name, name) == 0) {
            *value = (double)s->choices[i].value * s->scale + s->offset;
            return true;
        }
    }
    return false;
}

static uint64_t mask_of(uint8_t length)
{
    return length >= 64 ? UINT64_MAX : ((1ull << length) - 1ull);
}

bool dbc_to_raw(const dbc_signal_t *s, double phys, uint64_t *raw)
{
    if (isnan(phys) || phys < s->minimum || phys > s->maximum) {
        return false;
    }
    if (s->is_float) {
        const float f = (float)phys;
        uint32_t bits;
        memcpy(&bits, &f, sizeof bits);
        *raw = bits;
        return true;
    }
    const double r = round((phys - s->offset) / s->scale);
    if (s->is_signed) {
        const double lo = -ldexp(1.0, s->length - 1), hi = ldexp(1.0, s->length - 1) - 1.0;
        if (r < lo || r > hi) {
            return false;
        }
        *raw = (uint64_t)(int64_t)r & mask_of(s->length);
    } else {
        if (r < 0.0 || r > ldexp(1.0, s->length) - 1.0) {
            return false;
        }
        *raw = (uint64_t)r;
    }
    return true;
}

double dbc_from_raw(const dbc_signal_t *s, uint64_t raw)
{
    if (s->is_float) {
        const uint32_t bits = (uint32_t)raw;
        float f;
        memcpy(&f, &bits, sizeof f);
        return (double)f;
    }
    if (s->is_signed && s->length < 64 && (raw & (1ull << (s->length - 1))) != 0) {
        const int64_t v = (int64_t)(raw | ~mask_of(s->length));
        return (double)v * s->scale + s->offset;
    }
    return (double)raw * s->scale + s->offset;
}

void dbc_put_raw(const dbc_signal_t *s, uint8_t *data, uint64_t raw)
{
    for (uint16_t i = 0; i < s->length; i++) {
        const uint16_t bit = (uint16_t)(s->start + i);
        const uint8_t m = (uint8_t)(1u << (bit % 8u));
        if ((raw >> i) & 1ull) {
            data[bit / 8u] |= m;
        } else {
            data[bit / 8u] &= (uint8_t)~m;
        }
    }
}

uint64_t dbc_get_raw(const dbc_signal_t *s, const uint8_t *data)
{
    uint64_t raw = 0;
    for (uint16_t i = 0; i < s->length; i++) {
        const uint16_t bit = (uint16_t)(s->start + i);
        if ((data[bit / 8u] >> (bit % 8u)) & 1u) {
            raw |= 1ull << i;
        }
    }
    return raw;
}
