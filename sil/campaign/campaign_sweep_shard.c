/* campaign_sweep_shard.c — a sweep episode's response in a shard file; see campaign_sweep_shard.h. */
#include "campaign_sweep_shard.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "campaign_sha256.h"

#define N_SCALARS 11 /* t_step y0 y_final and the seven metrics, then dt */

static void scalars(csweep_result_t *s, double *v[N_SCALARS])
{
    double *p[N_SCALARS] = { &s->t_step_s,         &s->y0,           &s->y_final, &s->m.rise_s,
                             &s->m.overshoot_pct,  &s->m.settling_s, &s->m.sse,   &s->m.sse_pct,
                             &s->m.peak_current_a, &s->m.ripple_a,   &s->dt_s };
    memcpy(v, p, sizeof p);
}

static void put_list(FILE *fp, const float *x, unsigned n)
{
    fputc('\t', fp);
    for (unsigned k = 0; k < n; k++) {
        fprintf(fp, "%s%a", k ? "," : "", (double)x[k]);
    }
}

void campaign_sweep_shard_put(FILE *fp, const csweep_result_t *s)
{
    csweep_result_t copy = *s; /* scalars() gives pointers; these are only read */
    double *v[N_SCALARS];
    scalars(&copy, v);
    fprintf(fp, "%d", s->valid ? 1 : 0);
    for (int k = 0; k < N_SCALARS; k++) {
        fprintf(fp, "\t%a", *v[k]);
    }
    fprintf(fp, "\t%u", s->n);
    put_list(fp, s->y, s->n);
    put_list(fp, s->i_a, s->n);
}

/* The next tab-separated column of *rest (NULL when there is none). */
static char *next_col(char **rest)
{
    char *col = *rest;
    if (!col) {
        return NULL;
    }
    char *tab = strchr(col, '\t');
    *rest = tab ? tab + 1 : NULL;
    if (tab) {
        *tab = '\0';
    }
    return col;
}

static bool get_double(const char *text, double *out)
{
    char *end = NULL;
    errno = 0;
    *out = strtod(text, &end);
    return end != text && *end == '\0' && errno != ERANGE;
}

static bool get_list(char *text, float *x, unsigned n)
{
    unsigned k = 0;
    for (char *save = NULL, *tok = strtok_r(text, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        double d;
        if (k >= n || !get_double(tok, &d)) {
            return false;
        }
        x[k++] = (float)d;
    }
    return k == n;
}

bool campaign_sweep_shard_get(char *cols, csweep_result_t *s)
{
    memset(s, 0, sizeof *s);
    char *rest = cols, *col = next_col(&rest);
    if (!col || (strcmp(col, "0") != 0 && strcmp(col, "1") != 0)) {
        return false;
    }
    s->valid = col[0] == '1';
    double *v[N_SCALARS];
    scalars(s, v);
    for (int k = 0; k < N_SCALARS; k++) {
        col = next_col(&rest);
        if (!col || !get_double(col, v[k])) {
            return false;
        }
    }
    col = next_col(&rest);
    char *end = NULL;
    const unsigned long n = col ? strtoul(col, &end, 10) : 0;
    if (!col || end == col || *end != '\0' || n > CSWEEP_TRACE_N) {
        return false;
    }
    s->n = (unsigned)n;
    char *ys = next_col(&rest), *is = next_col(&rest);
    return ys && is && !rest && get_list(ys, s->y, s->n) && get_list(is, s->i_a, s->n);
}

/* The point of the class named name in the loaded campaign f, -1 if none. */
static int point_of(const campaign_t *f, const char *name)
{
    for (size_t k = 0; k < f->n_cls; k++) {
        if (strcmp(f->cls[k].name, name) == 0) {
            return f->cls[k].point;
        }
    }
    return -1;
}

int campaign_sweep_shard_spec(campaign_t *c, const char *sha256, char *err, size_t errlen)
{
    char hex[CAMPAIGN_SHA256_HEX];
    if (campaign_sha256_file(c->path, hex, err, errlen) != 0) {
        return -1;
    }
    if (strcmp(hex, sha256) != 0) {
        snprintf(err, errlen, "%s has changed since the shards ran (sha256 %.16s..., shards %.16s...)",
                 c->path, hex, sha256);
        return -1;
    }
    campaign_t *f = calloc(1, sizeof *f);
    if (!f || campaign_load(c->path, f, err, errlen) != 0) {
        if (!f) {
            snprintf(err, errlen, "out of memory");
        }
        free(f);
        return -1;
    }
    c->sweep = f->sweep;
    int rc = 0;
    for (size_t k = 0; k < c->n_cls && rc == 0; k++) {
        c->cls[k].point = point_of(f, c->cls[k].name);
        if (c->cls[k].point < 0) {
            snprintf(err, errlen, "%s: class '%s' of the shards is not a sweep point of the file", c->path,
                     c->cls[k].name);
            rc = -1;
        }
    }
    campaign_free(f);
    free(f);
    return rc;
}
