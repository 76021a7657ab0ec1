/* campaign_merge.c — reading shard files and merging their episodes; see campaign_merge.h. */
#include "campaign_merge.h"
#include "campaign_sweep_shard.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "cli_num.h"

/* One shard file as it is read. */
typedef struct {
    const char *dir;
    char path[600];
    unsigned line;
    campaign_t *c; /* this shard's description of the campaign */
    campaign_shard_id_t id;
    bool fields; /* the fields line was read: the identity block is complete */
    bool has_done, has_status, complete;
    char status[600];
    size_t *got; /* indices of the episode lines, in file order */
    size_t n_got, n_done;
} shard_reader_t;

void campaign_merge_init(campaign_merge_t *m)
{
    memset(m, 0, sizeof *m);
}

void campaign_merge_free(campaign_merge_t *m)
{
    free(m->c);
    free(m->res);
    free(m->have);
    free(m->k_seen);
    memset(m, 0, sizeof *m);
}

/* Unescapes val into dst[size]; false when it is malformed or too long. */
static bool copy_text(char *dst, size_t size, char *val)
{
    if (!campaign_shard_unescape(val) || strlen(val) >= size) {
        return false;
    }
    memcpy(dst, val, strlen(val) + 1);
    return true;
}

static bool get_u64(const char *text, uint64_t hi, uint64_t *out)
{
    char why[160];
    return cli_num_parse_u64("shard", text, 0, hi, out, why, sizeof why) == CLI_NUM_OK;
}

/* "A\tB", both unsigned decimal of at most hi. */
static bool get_two(char *val, uint64_t hi, uint64_t *a, uint64_t *b)
{
    char *tab = strchr(val, '\t');
    if (!tab) {
        return false;
    }
    *tab = '\0';
    return get_u64(val, hi, a) && get_u64(tab + 1, hi, b);
}

static bool header_class(campaign_t *c, char *val)
{
    char *tab = strchr(val, '\t');
    if (!tab || c->n_cls >= CAMPAIGN_CLASSES_MAX) {
        return false;
    }
    *tab = '\0';
    campaign_class_t *k = &c->cls[c->n_cls++];
    return copy_text(k->name, sizeof k->name, val) &&
           copy_text(k->description, sizeof k->description, tab + 1);
}

static bool header_manoeuvre(campaign_t *c, char *val)
{
    if (c->n_man >= CAMPAIGN_MANOEUVRES_MAX) {
        return false;
    }
    campaign_manoeuvre_t *mn = &c->man[c->n_man++];
    return copy_text(mn->name, sizeof mn->name, val);
}

static bool header_shard(shard_reader_t *r, char *val)
{
    uint64_t k = 0, n = 0;
    if (!get_two(val, CAMPAIGN_SHARD_MAX, &k, &n) || k < 1 || k > n) {
        return false;
    }
    r->id.k = (uint32_t)k;
    r->id.n = (uint32_t)n;
    return true;
}

/* The seeds line: count and first seed. */
static bool header_seeds(campaign_t *c, char *val)
{
    uint64_t s = 0, f = 0;
    if (!get_two(val, UINT32_MAX, &s, &f) || s < 1) {
        return false;
    }
    c->seeds = (uint32_t)s;
    c->first_seed = (uint32_t)f;
    return true;
}

/* The fields line must name our columns, in our order (a file of another layout is refused). */
static bool header_fields(const char *val)
{
    char *mine = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&mine, &len);
    if (!fp) {
        return false;
    }
    campaign_shard_put_field_names(fp);
    fclose(fp);
    const bool same = mine && strcmp(mine, val) == 0;
    free(mine);
    return same;
}

/* One line of the identity block; false when it is malformed. */
static bool header_line(shard_reader_t *r, const char *key, char *val)
{
    campaign_t *c = r->c;
    uint64_t v = 0;
    if (!strcmp(key, "version")) {
        return copy_text(r->id.version, sizeof r->id.version, val);
    }
    if (!strcmp(key, "sha256")) {
        return strlen(val) == 64 && strspn(val, "0123456789abcdef") == 64 &&
               copy_text(r->id.sha256, sizeof r->id.sha256, val);
    }
    if (!strcmp(key, "file")) {
        return copy_text(c->path, sizeof c->path, val);
    }
    if (!strcmp(key, "name")) {
        return copy_text(c->name, sizeof c->name, val);
    }
    if (!strcmp(key, "seeds")) {
        return header_seeds(c, val);
    }
    if (!strcmp(key, "only")) {
        return copy_text(r->id.only, sizeof r->id.only, val);
    }
    if (!strcmp(key, "shard")) {
        return header_shard(r, val);
    }
    if (!strcmp(key, "episodes")) {
        const bool ok = get_u64(val, SIZE_MAX / sizeof(campaign_result_t), &v) && v > 0;
        r->id.episodes = (size_t)v;
        return ok;
    }
    if (!strcmp(key, "class")) {
        return header_class(c, val);
    }
    if (!strcmp(key, "manoeuvre")) {
        return header_manoeuvre(c, val);
    }
    if (!strcmp(key, "fields")) {
        r->fields = header_fields(val) && c->n_cls > 0 && c->n_man > 0 && c->seeds > 0 && r->id.n > 0 &&
                    r->id.episodes == campaign_episode_count(c);
        return r->fields;
    }
    return false;
}

/* "every class" for an empty --only. */
static const char *only_text(const char *only)
{
    return only[0] ? only : "(every class)";
}

static bool same_classes(const campaign_t *a, const campaign_t *b)
{
    bool same = a->n_cls == b->n_cls;
    for (size_t k = 0; same && k < a->n_cls; k++) {
        same = strcmp(a->cls[k].name, b->cls[k].name) == 0;
    }
    return same;
}

/* 0 when shard r is of the campaign, seed set, program and shard count of the first; -1 naming what differs. */
static int same_identity(const campaign_merge_t *m, const shard_reader_t *r, char *err, size_t errlen)
{
    const campaign_t *a = m->c, *b = r->c;
    const char *d0 = m->first_dir;
    if (strcmp(m->id.version, r->id.version) != 0) {
        snprintf(err, errlen, "%s: made by %s, but %s by %s", r->dir, r->id.version, d0, m->id.version);
    } else if (strcmp(m->id.sha256, r->id.sha256) != 0) {
        snprintf(err, errlen,
                 "%s: a shard of another campaign file (%s, sha256 %.16s...; %s: %s, sha256 %.16s...)",
                 r->dir, b->path, r->id.sha256, d0, a->path, m->id.sha256);
    } else if (a->seeds != b->seeds || a->first_seed != b->first_seed) {
        snprintf(err, errlen, "%s: another seed set (%u seeds from %u; %s: %u seeds from %u)", r->dir,
                 b->seeds, b->first_seed, d0, a->seeds, a->first_seed);
    } else if (!same_classes(a, b)) {
        snprintf(err, errlen, "%s: other classes (--only %s; %s: --only %s)", r->dir, only_text(r->id.only),
                 d0, only_text(m->id.only));
    } else if (m->id.episodes != r->id.episodes) {
        snprintf(err, errlen, "%s: %zu episodes, but %s has %zu", r->dir, r->id.episodes, d0, m->id.episodes);
    } else if (m->id.n != r->id.n) {
        snprintf(err, errlen, "%s: shard %u/%u, but %s is a shard of %u", r->dir, r->id.k, r->id.n, d0,
                 m->id.n);
    } else if (m->k_seen[r->id.k - 1u]) {
        snprintf(err, errlen, "%s: shard %u/%u was given before", r->dir, r->id.k, r->id.n);
    } else {
        return 0;
    }
    return -1;
}

/* The first shard sets up the merge: its campaign description and room for every episode. */
static int first_shard(campaign_merge_t *m, shard_reader_t *r, char *err, size_t errlen)
{
    m->c = r->c;
    r->c = NULL;
    m->id = r->id;
    snprintf(m->first_dir, sizeof m->first_dir, "%s", r->dir);
    m->res = calloc(m->id.episodes, sizeof *m->res);
    m->have = calloc(m->id.episodes, sizeof *m->have);
    m->k_seen = calloc(m->id.n, sizeof *m->k_seen);
    if (!m->res || !m->have || !m->k_seen) {
        snprintf(err, errlen, "%s: out of memory for %zu episodes", r->dir, m->id.episodes);
        return -1;
    }
    return 0;
}

/* An episode line: "INDEX\tcolumns" of this shard into the merge's results (not yet taken). */
static bool episode_line(campaign_merge_t *m, shard_reader_t *r, char *val)
{
    char *tab = strchr(val, '\t');
    uint64_t i = 0;
    if (!tab) {
        return false;
    }
    *tab = '\0';
    if (!get_u64(val, m->id.episodes - 1u, &i) || !campaign_shard_owns((size_t)i, r->id.k, r->id.n) ||
        r->n_got >= m->id.episodes / r->id.n + 1u || (r->n_got && r->got[r->n_got - 1u] >= i)) {
        return false; /* not of this shard, or not in ascending order (so none twice) */
    }
    campaign_result_t *res = &m->res[i];
    memset(res, 0, sizeof *res);
    res->ep = campaign_episode(m->c, (size_t)i);
    res->done = true;
    r->got[r->n_got++] = (size_t)i;
    return campaign_shard_get_episode(tab + 1, res);
}

/* A sweep line "INDEX\tcolumns": the step response of the episode line just read (campaign_sweep_shard.h). */
static bool sweep_line(campaign_merge_t *m, shard_reader_t *r, char *val)
{
    char *tab = strchr(val, '\t');
    uint64_t i = 0;
    char err[1200];
    if (!tab || r->n_got == 0) {
        return false;
    }
    if (!m->c->sweep.on && campaign_sweep_shard_spec(m->c, m->id.sha256, err, sizeof err) != 0) {
        fprintf(stderr, "ade-sil: merge: %s\n", err);
        return false;
    }
    *tab = '\0';
    if (!get_u64(val, m->id.episodes - 1u, &i) || r->got[r->n_got - 1u] != i) {
        return false;
    }
    return campaign_sweep_shard_get(tab + 1, &m->res[i].sweep);
}

/* The count of the done list, which must name the episode lines in order. */
static bool done_line(shard_reader_t *r, char *val)
{
    size_t n = 0;
    for (char *save = NULL, *tok = strtok_r(val, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        uint64_t i = 0;
        if (!get_u64(tok, SIZE_MAX, &i) || n >= r->n_got || r->got[n] != i) {
            return false;
        }
        n++;
    }
    r->n_done = n;
    return n == r->n_got;
}

/* A line after the identity block; false when it is malformed. */
static bool body_line(campaign_merge_t *m, shard_reader_t *r, const char *key, char *val)
{
    if (r->has_status) {
        return false; /* the status line is the last */
    }
    if (!strcmp(key, "jobs")) {
        uint64_t j = 0;
        r->id.jobs = get_u64(val, 100000, &j) ? (unsigned)j : 0;
        return r->id.jobs > 0;
    }
    if (!strcmp(key, "wall_s")) {
        char *end = NULL;
        r->id.wall_s = strtod(val, &end);
        return end != val && *end == '\0';
    }
    if (!strcmp(key, "episode")) {
        return episode_line(m, r, val);
    }
    if (!strcmp(key, "sweep")) {
        return sweep_line(m, r, val);
    }
    if (!strcmp(key, "done")) {
        r->has_done = true;
        return done_line(r, val);
    }
    if (!strcmp(key, "status")) {
        r->has_status = true;
        r->complete = strcmp(val, "complete") == 0;
        return copy_text(r->status, sizeof r->status, val);
    }
    return false;
}

/* After the identity block: the first shard sets the merge up, the others must match it. */
static int accept_identity(campaign_merge_t *m, shard_reader_t *r, char *err, size_t errlen)
{
    if (!m->c) {
        if (first_shard(m, r, err, errlen) != 0) {
            return -1;
        }
    } else if (same_identity(m, r, err, errlen) != 0) {
        return -1;
    }
    r->got = calloc(m->id.episodes / r->id.n + 1u, sizeof *r->got);
    if (!r->got) {
        snprintf(err, errlen, "%s: out of memory", r->dir);
        return -1;
    }
    return 0;
}

/* One line of the file, its newline removed; 0, or -1 with the message. */
static int take_line(campaign_merge_t *m, shard_reader_t *r, char *line, char *err, size_t errlen)
{
    char *tab = strchr(line, '\t');
    char *val = tab ? tab + 1 : line + strlen(line);
    if (tab) {
        *tab = '\0';
    }
    if (r->line == 1) {
        if (strcmp(line, "format") != 0 || strcmp(val, CAMPAIGN_SHARD_FORMAT) != 0) {
            snprintf(err, errlen, "%s: not a shard file of this program (its first line is not 'format %s')",
                     r->path, CAMPAIGN_SHARD_FORMAT);
            return -1;
        }
        return 0;
    }
    const bool header = !r->fields;
    const bool ok = header ? header_line(r, line, val) : body_line(m, r, line, val);
    if (!ok) {
        snprintf(err, errlen, "%s:%u: malformed '%s' line", r->path, r->line, line);
        return -1;
    }
    return header && r->fields ? accept_identity(m, r, err, errlen) : 0;
}

static int read_shard(campaign_merge_t *m, shard_reader_t *r, FILE *fp, char *err, size_t errlen)
{
    char *line = NULL;
    size_t cap = 0;
    ssize_t len;
    int rc = 0;
    while (rc == 0 && (len = getline(&line, &cap, fp)) > 0) {
        r->line++;
        if (line[len - 1] != '\n') {
            break; /* a line cut short: the shard was killed while writing it (no status line follows) */
        }
        line[len - 1] = '\0';
        rc = take_line(m, r, line, err, errlen);
    }
    free(line);
    return rc;
}

/* After the whole file: takes a complete shard's episodes (1 for an incomplete shard). */
static int finish_shard(campaign_merge_t *m, shard_reader_t *r, char *err, size_t errlen)
{
    if (!r->fields) {
        snprintf(err, errlen, "%s: %s ends inside its identity block (killed as it started?)", r->dir,
                 CAMPAIGN_SHARD_FILE);
        return -1;
    }
    if (!r->complete) {
        snprintf(err, errlen, "%s: shard %u/%u is incomplete (%s); its %zu episodes are not taken", r->dir,
                 r->id.k, r->id.n, r->has_status ? r->status : "no status line: killed, or still running",
                 r->n_got);
        return 1;
    }
    if (!r->has_done) {
        snprintf(err, errlen, "%s: %s has no done line", r->dir, CAMPAIGN_SHARD_FILE);
        return -1;
    }
    m->k_seen[r->id.k - 1u] = true;
    for (size_t j = 0; j < r->n_got; j++) {
        m->have[r->got[j]] = true;
    }
    m->jobs += r->id.jobs;
    m->wall_s = r->id.wall_s > m->wall_s ? r->id.wall_s : m->wall_s;
    return 0;
}

int campaign_merge_add(campaign_merge_t *m, const char *dir, char *err, size_t errlen)
{
    shard_reader_t r;
    memset(&r, 0, sizeof r);
    r.dir = dir;
    snprintf(r.path, sizeof r.path, "%s/%s", dir, CAMPAIGN_SHARD_FILE);
    FILE *fp = fopen(r.path, "r");
    if (!fp) {
        snprintf(err, errlen, "%s: no readable %s (%s): not the --out folder of a --shard run", dir,
                 CAMPAIGN_SHARD_FILE, strerror(errno));
        return -1;
    }
    r.c = calloc(1, sizeof *r.c);
    int rc = -1;
    if (!r.c) {
        snprintf(err, errlen, "%s: out of memory", dir);
    } else {
        rc = read_shard(m, &r, fp, err, errlen);
    }
    fclose(fp);
    if (rc == 0) {
        rc = finish_shard(m, &r, err, errlen);
    }
    free(r.c);
    free(r.got);
    return rc;
}

size_t campaign_merge_missing(const campaign_merge_t *m, const char *prefix, FILE *fp)
{
    size_t missing = 0;
    for (size_t i = 0; m->c && i < m->id.episodes; i++) {
        if (m->have[i]) {
            continue;
        }
        const campaign_episode_t e = campaign_episode(m->c, i);
        fprintf(fp, "%smissing episode %zu: class %s, manoeuvre %s, seed %u (shard %zu/%u)\n", prefix, i,
                m->c->cls[e.cls].name, m->c->man[e.man].name, e.seed, i % m->id.n + 1u, m->id.n);
        missing++;
    }
    return missing;
}
