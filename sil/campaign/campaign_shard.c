/* campaign_shard.c — the partition of a campaign into shards and the shard file's writing; see
 * campaign_shard.h. */
#include "campaign_shard.h"
#include "campaign_sweep_shard.h"

#include <errno.h>
#include <inttypes.h>
#include <stdlib.h>
#include <string.h>

#include "cli_num.h"
#include "harness.h"
#include "out_dir.h"

int campaign_shard_parse(const char *text, uint32_t *k, uint32_t *n, char *err, size_t errlen)
{
    const char *slash = strchr(text, '/');
    char kt[32];
    uint64_t kv = 0, nv = 0;
    char why[160];
    if (!slash || (size_t)(slash - text) >= sizeof kt) {
        snprintf(err, errlen, "--shard: '%s' is not K/N (e.g. 2/4)", text);
        return -1;
    }
    memcpy(kt, text, (size_t)(slash - text));
    kt[slash - text] = '\0';
    if (cli_num_parse_u64("--shard N", slash + 1, 1, CAMPAIGN_SHARD_MAX, &nv, why, sizeof why) !=
            CLI_NUM_OK ||
        cli_num_parse_u64("--shard K", kt, 1, nv, &kv, why, sizeof why) != CLI_NUM_OK) {
        snprintf(err, errlen, "--shard: '%s' is not K/N with 1 <= K <= N <= %u (%s)", text,
                 CAMPAIGN_SHARD_MAX, why);
        return -1;
    }
    *k = (uint32_t)kv;
    *n = (uint32_t)nv;
    return 0;
}

bool campaign_shard_owns(size_t index, uint32_t k, uint32_t n)
{
    return n > 0 && k >= 1 && k <= n && index % n == (size_t)(k - 1u);
}

size_t campaign_shard_indices(size_t total, uint32_t k, uint32_t n, size_t *out)
{
    size_t count = 0;
    if (n == 0 || k < 1 || k > n) {
        return 0;
    }
    for (size_t i = (size_t)(k - 1u); i < total; i += n) {
        out[count++] = i;
    }
    return count;
}

const char *campaign_shard_version(void)
{
    return "ade-sil " ADE_SIL_VERSION;
}

void campaign_shard_put_text(FILE *fp, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '\\':
            fputs("\\\\", fp);
            break;
        case '\t':
            fputs("\\t", fp);
            break;
        case '\n':
            fputs("\\n", fp);
            break;
        case '\r':
            fputs("\\r", fp);
            break;
        default:
            fputc(*s, fp);
            break;
        }
    }
}

bool campaign_shard_unescape(char *s)
{
    char *w = s;
    for (const char *r = s; *r; r++) {
        if (*r != '\\') {
            *w++ = *r;
            continue;
        }
        r++;
        switch (*r) {
        case '\\':
            *w++ = '\\';
            break;
        case 't':
            *w++ = '\t';
            break;
        case 'n':
            *w++ = '\n';
            break;
        case 'r':
            *w++ = '\r';
            break;
        default: /* a lone backslash or an unknown escape: not written by campaign_shard_put_text */
            return false;
        }
    }
    *w = '\0';
    return true;
}

/* The columns of an episode line: every member of the result that an output shows. */
typedef enum { F_BOOL, F_INT, F_U32, F_U64, F_DBL, F_STR } field_type_t;

typedef struct {
    const char *name;
    field_type_t type;
    size_t off, size;
} field_t;

#define FIELD(m, t)                                                                   \
    {                                                                                 \
#m, t, offsetof(campaign_result_t, m), sizeof(((campaign_result_t *)NULL)->m) \
    }

static const field_t FIELDS[] = {
    FIELD(rec.t0_s, F_DBL),
    FIELD(rec.t1_s, F_DBL),
    FIELD(rec.detected, F_BOOL),
    FIELD(rec.detect_t_s, F_DBL),
    FIELD(rec.detect_what, F_STR),
    FIELD(rec.reaction, F_U32),
    FIELD(rec.stopped, F_BOOL),
    FIELD(rec.wheel_travel_m, F_DBL),
    FIELD(rec.wheel_allowed_m, F_DBL),
    FIELD(rec.wheel_worst, F_INT),
    FIELD(rec.body_stopped, F_BOOL),
    FIELD(rec.body_travel_m, F_DBL),
    FIELD(rec.body_allowed_m, F_DBL),
    FIELD(rec.rest_t_s, F_DBL),
    FIELD(rec.drive_current_after_stop_a, F_DBL),
    FIELD(rec.current_wheel, F_INT),
    FIELD(rec.bad_accept_ticks, F_U32),
    FIELD(rec.bad_accept_what, F_STR),
    FIELD(rec.envelope_travel_m, F_DBL),
    FIELD(rec.rate_excess_radps, F_DBL),
    FIELD(rec.steer_excess_rad, F_DBL),
    FIELD(rec.envelope_wheel, F_INT),
    FIELD(rec.plant_failed, F_BOOL),
    FIELD(rec.frames_faulted, F_U64),
    FIELD(rec.frames_corrupted, F_U64),
    FIELD(rec.rejected, F_U64),
    FIELD(rec.rejected_crc, F_U64),
    FIELD(rec.counter_jumps, F_U64),
    FIELD(verdict.safe, F_BOOL),
    FIELD(verdict.clauses, F_STR),
    FIELD(verdict.reason, F_STR),
    FIELD(sim_s, F_DBL),
    FIELD(wall_s, F_DBL),
};
#define N_FIELDS (sizeof FIELDS / sizeof FIELDS[0])

_Static_assert(sizeof(unsigned) == sizeof(uint32_t), "reaction is read as 32 bits");
_Static_assert(sizeof(int) == sizeof(int32_t), "wheel numbers are read as 32 bits");

void campaign_shard_put_field_names(FILE *fp)
{
    for (size_t f = 0; f < N_FIELDS; f++) {
        fprintf(fp, "%s%s", f ? "\t" : "", FIELDS[f].name);
    }
}

static void put_field(FILE *fp, const field_t *f, const unsigned char *base)
{
    const unsigned char *p = base + f->off;
    bool b;
    int32_t i;
    uint32_t u;
    uint64_t q;
    double d;
    switch (f->type) {
    case F_BOOL:
        memcpy(&b, p, sizeof b);
        fputs(b ? "1" : "0", fp);
        break;
    case F_INT:
        memcpy(&i, p, sizeof i);
        fprintf(fp, "%" PRId32, i);
        break;
    case F_U32:
        memcpy(&u, p, sizeof u);
        fprintf(fp, "%" PRIu32, u);
        break;
    case F_U64:
        memcpy(&q, p, sizeof q);
        fprintf(fp, "%" PRIu64, q);
        break;
    case F_DBL:
        memcpy(&d, p, sizeof d);
        fprintf(fp, "%a", d); /* exact: the merge gets the very same double */
        break;
    case F_STR:
    default: /* F_STR is the only other type */
        campaign_shard_put_text(fp, (const char *)p);
        break;
    }
}

void campaign_shard_put_episode(FILE *fp, const campaign_result_t *r)
{
    for (size_t f = 0; f < N_FIELDS; f++) {
        if (f) {
            fputc('\t', fp);
        }
        put_field(fp, &FIELDS[f], (const unsigned char *)r);
    }
}

/* A number column into its member; false when it is malformed or out of the member's range. */
static bool get_number(const field_t *f, const char *text, unsigned char *p)
{
    char *end = NULL;
    errno = 0;
    if (f->type == F_DBL) {
        const double d = strtod(text, &end);
        memcpy(p, &d, sizeof d);
    } else if (f->type == F_INT) {
        const long v = strtol(text, &end, 10);
        if (v < INT32_MIN || v > INT32_MAX) {
            return false;
        }
        const int32_t i = (int32_t)v;
        memcpy(p, &i, sizeof i);
    } else {
        if (text[0] == '-') {
            return false;
        }
        const unsigned long long v = strtoull(text, &end, 10);
        const uint64_t q = (uint64_t)v;
        const uint32_t u = (uint32_t)v;
        const bool b = v != 0;
        if ((f->type == F_U32 && v > UINT32_MAX) || (f->type == F_BOOL && v > 1)) {
            return false;
        }
        memcpy(p,
               f->type == F_U64   ? (const void *)&q
               : f->type == F_U32 ? (const void *)&u
                                  : (const void *)&b,
               f->size);
    }
    return end != text && *end == '\0' && errno == 0;
}

/* One column's text into its member; false when it is malformed or does not fit. */
static bool get_field(const field_t *f, char *text, unsigned char *base)
{
    unsigned char *p = base + f->off;
    if (f->type != F_STR) {
        return get_number(f, text, p);
    }
    if (!campaign_shard_unescape(text) || strlen(text) >= f->size) {
        return false;
    }
    memcpy(p, text, strlen(text) + 1);
    return true;
}

bool campaign_shard_get_episode(char *cols, campaign_result_t *r)
{
    char *next = cols;
    for (size_t f = 0; f < N_FIELDS; f++) {
        if (!next) {
            return false;
        }
        char *col = next;
        char *tab = strchr(col, '\t');
        next = tab ? tab + 1 : NULL;
        if (tab) {
            *tab = '\0';
        }
        if (!get_field(&FIELDS[f], col, (unsigned char *)r)) {
            return false;
        }
    }
    return next == NULL;
}

void campaign_shard_id_make(campaign_shard_id_t *id, const char *sha256, const char *only, uint32_t k,
                            uint32_t n)
{
    memset(id, 0, sizeof *id);
    snprintf(id->version, sizeof id->version, "%s", campaign_shard_version());
    snprintf(id->sha256, sizeof id->sha256, "%s", sha256);
    snprintf(id->only, sizeof id->only, "%s", only ? only : "");
    id->k = k;
    id->n = n;
}

void campaign_shard_put_identity(FILE *fp, const campaign_t *c, const campaign_shard_id_t *id)
{
    fprintf(fp, "format\t%s\nversion\t", CAMPAIGN_SHARD_FORMAT);
    campaign_shard_put_text(fp, id->version);
    fprintf(fp, "\nsha256\t%s\nfile\t", id->sha256);
    campaign_shard_put_text(fp, c->path);
    fputs("\nname\t", fp);
    campaign_shard_put_text(fp, c->name);
    fprintf(fp, "\nseeds\t%u\t%u\nonly\t", c->seeds, c->first_seed);
    campaign_shard_put_text(fp, id->only);
    fprintf(fp, "\nshard\t%u\t%u\nepisodes\t%zu\n", id->k, id->n, campaign_episode_count(c));
    for (size_t k = 0; k < c->n_cls; k++) {
        fputs("class\t", fp);
        campaign_shard_put_text(fp, c->cls[k].name);
        fputc('\t', fp);
        campaign_shard_put_text(fp, c->cls[k].description);
        fputc('\n', fp);
    }
    for (size_t m = 0; m < c->n_man; m++) {
        fputs("manoeuvre\t", fp);
        campaign_shard_put_text(fp, c->man[m].name);
        fputc('\n', fp);
    }
    fputs("fields\t", fp);
    campaign_shard_put_field_names(fp);
    fputc('\n', fp);
}

FILE *campaign_shard_begin(const char *dir, const campaign_t *c, const campaign_shard_id_t *id, char *err,
                           size_t errlen)
{
    char path[1100];
    snprintf(path, sizeof path, "%s/%s", dir, CAMPAIGN_SHARD_FILE);
    FILE *fp = out_dir_create(dir) == 0 ? fopen(path, "w") : NULL;
    if (!fp) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        return NULL;
    }
    campaign_shard_put_identity(fp, c, id);
    fflush(fp); /* a shard killed now is still recognisable as this campaign's */
    return fp;
}

int campaign_shard_end(FILE *fp, const campaign_shard_id_t *id, const campaign_result_t *res,
                       const size_t *idx, size_t n_idx, const char *status, char *err, size_t errlen)
{
    fprintf(fp, "jobs\t%u\nwall_s\t%a\n", id->jobs, id->wall_s);
    for (size_t j = 0; j < n_idx; j++) {
        const campaign_result_t *r = &res[idx[j]];
        if (r->done && !r->error) {
            fprintf(fp, "episode\t%zu\t", idx[j]);
            campaign_shard_put_episode(fp, r);
            fputc('\n', fp);
            if (r->sweep.n > 0) { /* a sweep episode: its step response (campaign_sweep_shard.h) */
                fprintf(fp, "sweep\t%zu\t", idx[j]);
                campaign_sweep_shard_put(fp, &r->sweep);
                fputc('\n', fp);
            }
        }
    }
    fputs("done\t", fp);
    bool first = true;
    for (size_t j = 0; j < n_idx; j++) {
        if (res[idx[j]].done && !res[idx[j]].error) {
            fprintf(fp, "%s%zu", first ? "" : ",", idx[j]);
            first = false;
        }
    }
    fputs("\nstatus\t", fp);
    campaign_shard_put_text(fp, status);
    fputc('\n', fp);
    if (fclose(fp) != 0) {
        snprintf(err, errlen, "shard file: write failed: %s", strerror(errno));
        return -1;
    }
    return 0;
}
