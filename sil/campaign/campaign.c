/* campaign.c — campaign file loader and episode construction; see campaign.h. */
#include "campaign.h"

#include <ctype.h>
#include <libgen.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Fault offsets are checked against the episode at run time; here only their form. */
#define CAMPAIGN_OFFSET_MAX_S 86400.0

static int check_name(const ydoc_t *doc, const ydoc_node_t *map, const char *name, char *err, size_t errlen)
{
    for (const char *p = name; *p; p++) {
        if (!isalnum((unsigned char)*p) && *p != '_' && *p != '-') {
            return ydoc_error(doc, ydoc_find(map, "name"), false, YDOC_ERANGE, err, errlen,
                              "name '%s' may hold only letters, digits, '_' and '-' (it names CSV rows)",
                              name);
        }
    }
    return 0;
}

static int parse_manoeuvre(const ydoc_t *doc, const ydoc_node_t *m, const char *dir,
                           campaign_manoeuvre_t *man, char *err, size_t errlen)
{
    static const char *const keys[] = { "name", "scenario", "fault_window_s" };
    char rel[SCENARIO_TEXT_MAX / 2];
    if (ydoc_kind(m) != YDOC_MAPPING) {
        return ydoc_error(doc, m, false, YDOC_ETYPE, err, errlen,
                          "a manoeuvre must be a mapping with 'name', 'scenario' and 'fault_window_s'");
    }
    int rc = ydoc_check_keys(doc, m, keys, 3, err, errlen);
    if (rc == 0) {
        rc = ydoc_get_string(doc, m, "name", man->name, sizeof man->name, err, errlen);
    }
    if (rc == 0) {
        rc = check_name(doc, m, man->name, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_get_string(doc, m, "scenario", rel, sizeof rel, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_get_doubles(doc, m, "fault_window_s", 2, 0.0, 86400.0, man->window_s, err, errlen);
    }
    if (rc != 0) {
        return rc;
    }
    if (man->window_s[1] < man->window_s[0]) {
        return ydoc_error(doc, ydoc_find(m, "fault_window_s"), false, YDOC_ERANGE, err, errlen,
                          "'fault_window_s' [%g, %g] must be [a, b] with a <= b", man->window_s[0],
                          man->window_s[1]);
    }
    if (rel[0] == '/') {
        snprintf(man->scenario_path, sizeof man->scenario_path, "%s", rel);
    } else {
        snprintf(man->scenario_path, sizeof man->scenario_path, "%s/%s", dir, rel);
    }
    man->sc = calloc(1, sizeof *man->sc);
    if (!man->sc) {
        return YDOC_ENOMEM;
    }
    char serr[1024];
    rc = scenario_load(man->scenario_path, man->sc, serr, sizeof serr);
    if (rc != 0) {
        free(man->sc);
        man->sc = NULL;
        /* The scenario's own error already names its file:line:column. */
        snprintf(err, errlen, "%s", serr);
        return rc;
    }
    if (man->window_s[1] >= man->sc->duration_s) {
        return ydoc_error(doc, ydoc_find(m, "fault_window_s"), false, YDOC_ERANGE, err, errlen,
                          "'fault_window_s' ends at %g s, not before the end of %s (%g s)", man->window_s[1],
                          man->scenario_path, man->sc->duration_s);
    }
    return 0;
}

static int parse_class(const ydoc_t *doc, const ydoc_node_t *m, campaign_class_t *cl, char *err,
                       size_t errlen)
{
    static const char *const keys[] = { "name", "description", "faults" };
    const ydoc_node_t *faults = NULL;
    if (ydoc_kind(m) != YDOC_MAPPING) {
        return ydoc_error(doc, m, false, YDOC_ETYPE, err, errlen,
                          "a class must be a mapping with 'name' and 'faults'");
    }
    cl->line = ydoc_line(m);
    cl->point = -1;
    int rc = ydoc_check_keys(doc, m, keys, 3, err, errlen);
    if (rc == 0) {
        rc = ydoc_get_string(doc, m, "name", cl->name, sizeof cl->name, err, errlen);
    }
    if (rc == 0) {
        rc = check_name(doc, m, cl->name, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_string(doc, m, "description", "", cl->description, sizeof cl->description, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_get_seq(doc, m, "faults", &faults, err, errlen);
    }
    if (rc == 0 && ydoc_count(faults) == 0) {
        rc = ydoc_error(doc, faults, true, YDOC_ERANGE, err, errlen, "class '%s' needs at least one fault",
                        cl->name);
    }
    if (rc == 0) {
        rc = fi_parse(doc, faults, CAMPAIGN_OFFSET_MAX_S, &cl->faults, err, errlen);
    }
    return rc;
}

static int parse_list(const ydoc_t *doc, const ydoc_node_t *root, const char *key, size_t max, size_t *n,
                      const ydoc_node_t **seq, char *err, size_t errlen)
{
    int rc = ydoc_get_seq(doc, root, key, seq, err, errlen);
    if (rc == 0 && (ydoc_count(*seq) == 0 || ydoc_count(*seq) > max)) {
        rc = ydoc_error(doc, *seq, true, YDOC_ERANGE, err, errlen, "'%s' needs 1..%zu entries, got %zu", key,
                        max, ydoc_count(*seq));
    }
    *n = rc == 0 ? ydoc_count(*seq) : 0;
    return rc;
}

static int check_unique(const ydoc_t *doc, const ydoc_node_t *seq, const char *what, const char *names,
                        size_t stride, size_t n, char *err, size_t errlen)
{
    for (size_t i = 0; i < n; i++) {
        for (size_t j = 0; j < i; j++) {
            if (strcmp(names + i * stride, names + j * stride) == 0) {
                return ydoc_error(doc, ydoc_find(ydoc_at(seq, i), "name"), false, YDOC_ERANGE, err, errlen,
                                  "%s name '%s' is used twice", what, names + i * stride);
            }
        }
    }
    return 0;
}

/* One class of the expanded sweep: fault class f (NULL: none) at point k, its faults copied. */
static int sweep_class(const campaign_sweep_t *s, const campaign_class_t *f, size_t k, campaign_class_t *out)
{
    char label[CAMPAIGN_NAME_MAX];
    memset(out, 0, sizeof *out);
    if (!campaign_sweep_label(s, k, label, sizeof label) ||
        snprintf(out->name, sizeof out->name, "%s%s%s", f ? f->name : "", f ? "+" : "", label) >=
            (int)sizeof out->name) {
        return YDOC_ERANGE;
    }
    out->point = (int)k;
    if (f) {
        snprintf(out->description, sizeof out->description, "%s", f->description);
        out->line = f->line;
        out->faults.items = calloc(f->faults.count ? f->faults.count : 1, sizeof *out->faults.items);
        if (!out->faults.items) {
            return YDOC_ENOMEM;
        }
        memcpy(out->faults.items, f->faults.items, f->faults.count * sizeof *out->faults.items);
        out->faults.count = f->faults.count;
    }
    return 0;
}

/* The `sweep:` key, if any; its points then replace the classes: every fault class (or a nominal one
 * without faults) times every point, point-major inside a class (campaign_sweep.h). */
static int expand_sweep(const ydoc_t *doc, const ydoc_node_t *root, campaign_t *c, char *err, size_t errlen)
{
    const ydoc_node_t *node = ydoc_find(root, "sweep");
    const size_t n_fault = c->n_cls ? c->n_cls : 1, np = c->sweep.n_points;
    if (n_fault * np > CAMPAIGN_CLASSES_MAX) {
        return ydoc_error(doc, node, true, YDOC_ERANGE, err, errlen,
                          "%zu classes x %zu sweep points is more than %d classes", n_fault, np,
                          CAMPAIGN_CLASSES_MAX);
    }
    campaign_class_t *faults = malloc(sizeof c->cls);
    if (!faults) {
        return YDOC_ENOMEM;
    }
    memcpy(faults, c->cls, sizeof c->cls);
    const size_t n_old = c->n_cls;
    int rc = 0;
    c->n_cls = 0;
    for (size_t i = 0; rc == 0 && i < n_fault * np; i++) {
        rc = sweep_class(&c->sweep, n_old ? &faults[i / np] : NULL, i % np, &c->cls[i]);
        c->n_cls = i + 1;
    }
    for (size_t f = 0; f < n_old; f++) {
        fi_list_free(&faults[f].faults);
    }
    free(faults);
    if (rc == YDOC_ERANGE) {
        rc = ydoc_error(doc, node, true, YDOC_ERANGE, err, errlen,
                        "a sweep class name is longer than %d characters (shorten the labels)",
                        CAMPAIGN_NAME_MAX - 1);
    }
    return rc;
}

/* The sweep (if any) and the classes (required without a sweep); *n_cls and *clss for campaign_load. */
static int parse_sweep_and_classes(const ydoc_t *doc, const ydoc_node_t *root, campaign_t *c, size_t *n_cls,
                                   const ydoc_node_t **clss, char *err, size_t errlen)
{
    const ydoc_node_t *sw = ydoc_find(root, "sweep");
    int rc = sw ? campaign_sweep_parse(doc, sw, &c->sweep, err, errlen) : 0;
    *n_cls = 0;
    if (rc == 0 && (!sw || ydoc_find(root, "classes"))) {
        rc = parse_list(doc, root, "classes", CAMPAIGN_CLASSES_MAX, n_cls, clss, err, errlen);
    }
    return rc;
}

/* Every class x manoeuvre has at most 16 faults (the scenario's limit). */
static int check_fault_counts(const ydoc_t *doc, const ydoc_node_t *root, const campaign_t *c, char *err,
                              size_t errlen)
{
    for (size_t i = 0; i < c->n_cls; i++) {
        for (size_t m = 0; m < c->n_man; m++) {
            if (c->cls[i].faults.count + c->man[m].sc->faults.count > 16) {
                const ydoc_node_t *clss = ydoc_find(root, "classes");
                return ydoc_error(doc, c->sweep.on ? ydoc_find(root, "sweep") : ydoc_at(clss, i), false,
                                  YDOC_ERANGE, err, errlen,
                                  "class '%s' with manoeuvre '%s' has more than 16 faults", c->cls[i].name,
                                  c->man[m].name);
            }
        }
    }
    return 0;
}

int campaign_load(const char *path, campaign_t *c, char *err, size_t errlen)
{
    static const char *const keys[] = { "name",       "description", "seeds", "first_seed",
                                        "manoeuvres", "classes",     "sweep" };
    memset(c, 0, sizeof(*c));
    snprintf(c->path, sizeof c->path, "%s", path);
    ydoc_t *doc = NULL;
    int rc = ydoc_parse_file(path, &doc, err, errlen);
    if (rc != 0) {
        return rc;
    }
    char tmp[SCENARIO_TEXT_MAX], dir[SCENARIO_TEXT_MAX / 2];
    snprintf(tmp, sizeof tmp, "%s", path);
    snprintf(dir, sizeof dir, "%s", dirname(tmp));
    const ydoc_node_t *root = ydoc_root(doc), *mans = NULL, *clss = NULL;
    long seeds = 0, first = 1;
    if (ydoc_kind(root) != YDOC_MAPPING) {
        rc = ydoc_error(doc, root, false, YDOC_ETYPE, err, errlen,
                        "a campaign must be a mapping (name, seeds, manoeuvres, classes | sweep)");
    }
    if (rc == 0) {
        rc = ydoc_check_keys(doc, root, keys, 7, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_get_string(doc, root, "name", c->name, sizeof c->name, err, errlen);
    }
    if (rc == 0) {
        rc =
            ydoc_opt_string(doc, root, "description", "", c->description, sizeof c->description, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_get_long(doc, root, "seeds", 1, 10000, &seeds, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_long(doc, root, "first_seed", 0, 0x7fff0000L, 1, &first, err, errlen);
    }
    size_t n_man = 0, n_cls = 0;
    if (rc == 0) {
        rc = parse_list(doc, root, "manoeuvres", CAMPAIGN_MANOEUVRES_MAX, &n_man, &mans, err, errlen);
    }
    if (rc == 0) {
        rc = parse_sweep_and_classes(doc, root, c, &n_cls, &clss, err, errlen);
    }
    for (size_t i = 0; rc == 0 && i < n_man; i++) {
        rc = parse_manoeuvre(doc, ydoc_at(mans, i), dir, &c->man[i], err, errlen);
        c->n_man = i + 1;
    }
    if (rc == 0) {
        rc = check_unique(doc, mans, "manoeuvre", c->man[0].name, sizeof c->man[0], n_man, err, errlen);
    }
    for (size_t i = 0; rc == 0 && i < n_cls; i++) {
        rc = parse_class(doc, ydoc_at(clss, i), &c->cls[i], err, errlen);
        c->n_cls = i + 1;
    }
    if (rc == 0 && n_cls) {
        rc = check_unique(doc, clss, "class", c->cls[0].name, sizeof c->cls[0], n_cls, err, errlen);
    }
    if (rc == 0 && c->sweep.on) {
        rc = expand_sweep(doc, root, c, err, errlen);
    }
    if (rc == 0) {
        rc = check_fault_counts(doc, root, c, err, errlen);
    }
    c->seeds = (uint32_t)seeds;
    c->first_seed = (uint32_t)first;
    ydoc_free(doc);
    if (rc != 0) {
        campaign_free(c);
    }
    return rc;
}

void campaign_free(campaign_t *c)
{
    for (size_t i = 0; i < c->n_man; i++) {
        if (c->man[i].sc) {
            scenario_free(c->man[i].sc);
            free(c->man[i].sc);
            c->man[i].sc = NULL;
        }
    }
    for (size_t i = 0; i < c->n_cls; i++) {
        fi_list_free(&c->cls[i].faults);
    }
    c->n_man = c->n_cls = 0;
}

size_t campaign_episode_count(const campaign_t *c)
{
    return c->n_cls * c->n_man * (size_t)c->seeds;
}

campaign_episode_t campaign_episode(const campaign_t *c, size_t index)
{
    campaign_episode_t e;
    e.seed = c->first_seed + (uint32_t)(index % c->seeds);
    e.man = (index / c->seeds) % c->n_man;
    e.cls = index / c->seeds / c->n_man;
    return e;
}

static uint64_t mix64(uint64_t x)
{
    /* splitmix64 finaliser: a fixed, portable hash. */
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

uint64_t campaign_fault_start_ns(const campaign_t *c, size_t m, uint32_t seed)
{
    uint64_t h = 1469598103934665603ull; /* FNV-1a of the name: stable when manoeuvres are reordered */
    for (const char *p = c->man[m].name; *p; p++) {
        h = (h ^ (uint8_t)*p) * 1099511628211ull;
    }
    const double u = (double)(mix64(h ^ mix64(seed)) >> 11) * (1.0 / 9007199254740992.0);
    const double a = c->man[m].window_s[0], b = c->man[m].window_s[1];
    /* Whole milliseconds: fault edges fall on tick boundaries, and the CSV shows them exactly. */
    return (uint64_t)((a + (b - a) * u) * 1e3) * 1000000ull;
}

int campaign_episode_scenario(const campaign_t *c, const campaign_episode_t *e, scenario_t *out,
                              uint64_t *t0_ns, uint64_t *t1_ns, char *err, size_t errlen)
{
    const scenario_t *base = c->man[e->man].sc;
    const fi_list_t *cf = &c->cls[e->cls].faults;
    *out = *base;
    out->expect.count = 0; /* the verdict is the safety rule, not the manoeuvre's expectations */
    const size_t n = base->faults.count + cf->count;
    if (n > 16) {
        snprintf(err, errlen, "%s: class '%s' with manoeuvre '%s' has %zu faults (at most 16)", c->path,
                 c->cls[e->cls].name, c->man[e->man].name, n);
        return -1;
    }
    out->faults.items = calloc(n ? n : 1, sizeof *out->faults.items);
    if (!out->faults.items) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    out->faults.count = n;
    if (base->faults.count > 0) { /* items is NULL for a scenario without faults */
        memcpy(out->faults.items, base->faults.items, base->faults.count * sizeof *out->faults.items);
    }
    const uint64_t start = campaign_fault_start_ns(c, e->man, e->seed);
    const uint64_t end_of_run = (uint64_t)(base->duration_s * 1e9 + 0.5);
    uint64_t t0 = UINT64_MAX, t1 = 0;
    for (size_t i = 0; i < cf->count; i++) {
        fi_fault_t *f = &out->faults.items[base->faults.count + i];
        *f = cf->items[i];
        f->start_ns += start;
        if (f->end_ns != UINT64_MAX) {
            f->end_ns += start;
        }
        t0 = f->start_ns < t0 ? f->start_ns : t0;
        t1 = f->end_ns > t1 ? f->end_ns : t1;
    }
    *t0_ns = t0 < end_of_run ? t0 : end_of_run;
    *t1_ns = t1 < end_of_run ? t1 : end_of_run;
    if (cf->count == 0) { /* a sweep point without faults: an empty window at the end */
        *t1_ns = *t0_ns;
    }
    const int point = c->cls[e->cls].point;
    if (point >= 0 && campaign_sweep_apply(&c->sweep, (size_t)point, out, err, errlen) != 0) {
        fi_list_free(&out->faults);
        return -1;
    }
    return 0;
}

void campaign_episode_release(const campaign_t *c, const campaign_episode_t *e, scenario_t *sc)
{
    fi_list_free(&sc->faults);
    if (c->cls[e->cls].point >= 0) {
        campaign_sweep_release(sc);
    }
}
