/* fault_inject.c — scenario bus faults; see fault_inject.h. */
#include "fault_inject.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const KINDS[FI_KIND_COUNT] = { "drop", "delay", "duplicate", "corrupt", "masquerade" };

const char *fi_kind_name(fi_kind_t k)
{
    return (k >= 0 && k < FI_KIND_COUNT) ? KINDS[k] : "?";
}

static int parse_one(const ydoc_t *doc, const ydoc_node_t *m, double duration_s, fi_fault_t *f, char *err,
                     size_t errlen)
{
    static const char *const keys[] = { "kind", "bus", "source", "id", "id_mask", "start_s", "duration_s",
                                        "probability", "bits", "delay_ms", "new_id", "seed" };
    static const char *const buses[] = { "flight", "io" };
    static const char *const sources[] = { "any", "obc", "ade_l", "ade_r", "plant" };
    size_t kind = 0, bus = 0, src = 0;
    long id = 0, mask = 0, bits = 1, new_id = 0, seed = 0;
    double start = 0, dur = -1, delay_ms = 1;
    memset(f, 0, sizeof(*f));
    f->line = ydoc_line(m);
    int rc = ydoc_check_keys(doc, m, keys, sizeof keys / sizeof keys[0], err, errlen);
    if (rc == 0) rc = ydoc_get_enum(doc, m, "kind", KINDS, FI_KIND_COUNT, &kind, err, errlen);
    if (rc == 0 && ydoc_find(m, "bus")) rc = ydoc_get_enum(doc, m, "bus", buses, 2, &bus, err, errlen);
    if (rc == 0 && ydoc_find(m, "source")) rc = ydoc_get_enum(doc, m, "source", sources, 5, &src, err, errlen);
    if (rc == 0) rc = ydoc_opt_long(doc, m, "id", 0, 0x1FFFFFFF, 0, &id, err, errlen);
    if (rc == 0) rc = ydoc_opt_long(doc, m, "id_mask", 0, 0x1FFFFFFF, ydoc_find(m, "id") ? 0x7FF : 0, &mask, err, errlen);
    if (rc == 0) rc = ydoc_opt_double(doc, m, "start_s", 0, duration_s, 0, &start, err, errlen);
    if (rc == 0) rc = ydoc_opt_double(doc, m, "duration_s", 1e-6, 1e9, 1e9, &dur, err, errlen);
    if (rc == 0) rc = ydoc_opt_double(doc, m, "probability", 0.0, 1.0, 1.0, &f->probability, err, errlen);
    if (rc == 0) rc = ydoc_opt_long(doc, m, "bits", 1, 64, 1, &bits, err, errlen);
    if (rc == 0) rc = ydoc_opt_double(doc, m, "delay_ms", 0.001, 10000, 1, &delay_ms, err, errlen);
    if (rc == 0) rc = ydoc_opt_long(doc, m, "new_id", 0, 0x7FF, 0, &new_id, err, errlen);
    if (rc == 0) rc = ydoc_opt_long(doc, m, "seed", 0, 0x7fffffffL, 0, &seed, err, errlen);
    if (rc == 0 && kind == FI_MASQUERADE && !ydoc_find(m, "new_id")) {
        rc = ydoc_error(doc, m, false, YDOC_EMISSING, err, errlen, "a masquerade fault needs 'new_id'");
    }
    if (rc != 0) {
        /* The defaults (dur = -1) are not valid values: converting them is undefined (found by fuzz_scenario). */
        return rc;
    }
    f->kind = (fi_kind_t)kind;
    f->bus = (int)bus;
    snprintf(f->source, sizeof f->source, "%s", sources[src]);
    f->id = (uint32_t)id;
    f->id_mask = (uint32_t)mask;
    f->start_ns = (uint64_t)(start * 1e9 + 0.5);
    f->end_ns = dur >= 1e9 ? UINT64_MAX : (uint64_t)((start + dur) * 1e9 + 0.5);
    f->bits = (unsigned)bits;
    f->delay_ns = (uint64_t)(delay_ms * 1e6 + 0.5);
    f->new_id = (uint32_t)new_id;
    f->seed = (uint64_t)seed;
    return rc;
}

int fi_parse(const ydoc_t *doc, const ydoc_node_t *seq, double duration_s, fi_list_t *out, char *err,
             size_t errlen)
{
    memset(out, 0, sizeof(*out));
    if (ydoc_kind(seq) != YDOC_SEQUENCE) {
        return ydoc_error(doc, seq, true, YDOC_ETYPE, err, errlen, "'faults' must be a list of faults");
    }
    const size_t n = ydoc_count(seq);
    if (n > 16) {
        return ydoc_error(doc, seq, true, YDOC_ERANGE, err, errlen, "'faults' holds at most 16 faults, got %zu", n);
    }
    out->items = calloc(n ? n : 1, sizeof(*out->items));
    if (!out->items) {
        return YDOC_ENOMEM;
    }
    for (size_t i = 0; i < n; i++) {
        const ydoc_node_t *m = ydoc_at(seq, i);
        int rc = ydoc_kind(m) == YDOC_MAPPING
                     ? parse_one(doc, m, duration_s, &out->items[i], err, errlen)
                     : ydoc_error(doc, m, false, YDOC_ETYPE, err, errlen, "a fault must be a mapping with 'kind'");
        if (rc != 0) {
            fi_list_free(out);
            return rc;
        }
        out->count = i + 1;
    }
    return 0;
}

void fi_list_free(fi_list_t *l)
{
    free(l->items);
    l->items = NULL;
    l->count = 0;
}

static uint64_t next(uint64_t *s)
{
    /* xorshift64*: small, seeded, and the same on every machine. */
    uint64_t x = *s;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    *s = x;
    return x * 0x2545F4914F6CDD1Dull;
}

static double uniform(uint64_t *s)
{
    return (double)(next(s) >> 11) * (1.0 / 9007199254740992.0);
}

int fi_injector_init(fi_injector_t *inj, const fi_list_t *faults, int bus_index, sil_bus_t *bus, uint64_t run_seed)
{
    memset(inj, 0, sizeof(*inj));
    inj->faults = faults;
    inj->bus_index = bus_index;
    inj->bus = bus;
    inj->fault_node = -1;
    size_t mine = 0;
    bool need_node = false;
    for (size_t i = 0; i < faults->count; i++) {
        const fi_fault_t *f = &faults->items[i];
        if (f->bus != bus_index) {
            continue;
        }
        if (mine >= 16) {
            return -1;
        }
        inj->rng[i] = (run_seed * 0x9E3779B97F4A7C15ull) ^ (f->seed + 0xD1B54A32D192ED03ull * (i + 1)) ^ 1ull;
        need_node = need_node || f->kind == FI_DELAY || f->kind == FI_DUPLICATE;
        mine++;
    }
    if (need_node) {
        inj->fault_node = sil_bus_attach(bus, "fault");
        if (inj->fault_node < 0) {
            return -1;
        }
    }
    return 0;
}

static void flip_bits(sil_frame_t *f, unsigned bits, uint64_t *rng)
{
    const unsigned total = (unsigned)f->len * 8u;
    if (total == 0) {
        return;
    }
    unsigned flipped = 0;
    uint64_t used[8] = { 0 };
    for (unsigned guard = 0; flipped < bits && flipped < total && guard < 10000; guard++) {
        const unsigned b = (unsigned)(next(rng) % total);
        if (used[b / 64] & (1ull << (b % 64))) {
            continue;
        }
        used[b / 64] |= 1ull << (b % 64);
        f->data[b / 8] ^= (uint8_t)(1u << (b % 8));
        flipped++;
    }
}

sil_hook_action_t fi_hook(void *ctx, int src_node, sil_frame_t *frame, uint64_t t_start_ns)
{
    fi_injector_t *inj = ctx;
    const char *src = sil_bus_node_name(inj->bus, src_node);
    if (src_node == inj->fault_node) {
        return SIL_HOOK_PASS; /* copies the injector made are not faulted again */
    }
    for (size_t i = 0; i < inj->faults->count && i < 16; i++) {
        const fi_fault_t *f = &inj->faults->items[i];
        if (f->bus != inj->bus_index || t_start_ns < f->start_ns || t_start_ns >= f->end_ns) {
            continue;
        }
        if (strcmp(f->source, "any") != 0 && strcmp(f->source, src) != 0) {
            continue;
        }
        if ((frame->id & f->id_mask) != (f->id & f->id_mask)) {
            continue;
        }
        inj->stats[i].matched++;
        if (f->probability < 1.0 && uniform(&inj->rng[i]) >= f->probability) {
            continue;
        }
        inj->stats[i].applied++;
        switch (f->kind) {
        case FI_DROP:
            return SIL_HOOK_DROP;
        case FI_DELAY:
            sil_bus_send(inj->bus, inj->fault_node, frame, t_start_ns + f->delay_ns);
            return SIL_HOOK_DROP;
        case FI_DUPLICATE:
            sil_bus_send(inj->bus, inj->fault_node, frame, t_start_ns);
            break;
        case FI_CORRUPT:
            flip_bits(frame, f->bits, &inj->rng[i]);
            break;
        case FI_MASQUERADE:
            frame->id = f->new_id;
            break;
        case FI_KIND_COUNT:
        default:
            break;
        }
    }
    return SIL_HOOK_PASS;
}
