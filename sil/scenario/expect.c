/*
 * expect.c — parsing and evaluation of scenario expectations; see expect.h.
 *
 * Every kind is one row of KINDS[] (at the end of the file, after the
 * functions it names): its unit, the keys only it reads, whether it is an
 * upper bound, how its value keys are parsed and how it is evaluated on the
 * recorded signals. Its name stays in KIND_NAMES[], a plain string array,
 * because that is what ydoc_get_enum() matches `kind:` against (and lists in
 * its error message).
 *
 * Every entry is parsed in three steps around its row: the head (unknown
 * keys, kind, keys of another kind, name, window_s), the kind's own value
 * keys, the tail (values/against elsewhere than steer and rate, the rate
 * threshold, reference, wheels). The order of the checks is the order in
 * which a scenario with several mistakes gets its error messages; it is the
 * order the shipped scenarios and the tests know.
 */
#include "expect.h"

#include "sequencer.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DEG (180.0 / M_PI)

/* The YAML vocabulary of `kind:`, in the order of exp_kind_t. */
/* clang-format off */
static const char *const KIND_NAMES[EXP_KIND_COUNT] = {
    "x", "y", "heading", "distance", "lateral_drift", "heading_change", "radius", "direction",
    "steer", "rate", "no_drive_before_steer", "flight_bus_load", "steer_peak", "rate_peak",
    "drive_current_peak", "seq_state", "ade_counter",
};
/* clang-format on */
static const char *const SEQ_STATE_NAMES[] = { "init", "stop", "steer", "move", "brake", "realign", "fdir" };
static const char *const COUNTER_NAMES[EXP_ADE_COUNTERS] = {
    "crc", "counter_repeats", "counter_jumps", "length", "range", "mode", "unknown_ids", "timeouts"
};

/* Every key an entry may hold, whatever its kind (first check: typos). */
/* clang-format off */
static const char *const ENTRY_KEYS[] = { "kind", "name", "window_s", "expected", "tolerance",
                                          "tolerance_percent", "max", "values", "against",
                                          "rate_threshold_radps", "reference", "wheels", "state", "counter",
                                          "side", "min", "reason" };
/* clang-format on */

/* Keys that belong to some kinds only (a kind's row says which it reads). */
enum {
    K_STATE = 1u << 0,
    K_COUNTER = 1u << 1,
    K_SIDE = 1u << 2,
    K_MIN = 1u << 3,
    K_VALUES = 1u << 4, /* values / against: the per-wheel expected values */
    K_WHEELS = 1u << 5,
    K_RATE_THRESHOLD = 1u << 6,
};

/* The window of the recorded rows an expectation looks at. */
typedef struct {
    const sig_table_t *t;
    size_t i0, i1;
    const sig_row_t *a, *b; /* first and last row of the window */
} window_t;

typedef int (*parse_fn)(const ydoc_t *doc, const ydoc_node_t *m, expect_t *e, double v[ROVER_WHEELS],
                        char *err, size_t errlen);
typedef void (*eval_fn)(const expect_t *e, const window_t *w, const expect_context_t *ctx,
                        expect_result_t *r);

typedef struct {
    const char *unit;
    unsigned keys;    /* K_* the kind reads; the others are an error */
    bool upper_bound; /* `max:` instead of expected/tolerance */
    bool on_rows;     /* evaluated on the window's rows (NaN when it has none) */
    parse_fn parse;   /* the kind's value keys */
    eval_fn eval;
} kind_desc_t;

static const kind_desc_t KINDS[EXP_KIND_COUNT]; /* defined at the end */

const char *expect_kind_name(exp_kind_t k)
{
    return (k >= 0 && k < EXP_KIND_COUNT) ? KIND_NAMES[k] : "?";
}

const char *expect_unit(exp_kind_t k)
{
    return (k >= 0 && k < EXP_KIND_COUNT) ? KINDS[k].unit : "";
}

/* ------------------------------------------------------------------ parse: the kinds' value keys */

/* tolerance and/or tolerance_percent, at least one of them positive. */
static int parse_tolerance(const ydoc_t *doc, const ydoc_node_t *m, expect_t *e, double max_abs, char *err,
                           size_t errlen)
{
    int rc = ydoc_opt_double(doc, m, "tolerance", 0.0, max_abs, 0.0, &e->tolerance, err, errlen);
    if (rc == 0) {
        rc =
            ydoc_opt_double(doc, m, "tolerance_percent", 0.0, 100.0, 0.0, &e->tolerance_percent, err, errlen);
    }
    if (rc == 0 && e->tolerance <= 0.0 && e->tolerance_percent <= 0.0) {
        return ydoc_error(doc, m, false, YDOC_EMISSING, err, errlen,
                          "'%s' needs 'tolerance' and/or 'tolerance_percent'", KIND_NAMES[e->kind]);
    }
    return rc;
}

/* x, y, heading, ...: `expected:` within a tolerance. */
/* NOLINTNEXTLINE(readability-non-const-parameter) D-H09 */
static int parse_expected(const ydoc_t *doc, const ydoc_node_t *m, expect_t *e, double v[ROVER_WHEELS],
                          char *err, size_t errlen)
{
    (void)v;
    int rc = ydoc_get_double(doc, m, "expected", -1e12, 1e12, &e->expected, err, errlen);
    return rc == 0 ? parse_tolerance(doc, m, e, 1e12, err, errlen) : rc;
}

/* Upper bounds: `max:`. */
/* NOLINTNEXTLINE(readability-non-const-parameter) D-H09 */
static int parse_max(const ydoc_t *doc, const ydoc_node_t *m, expect_t *e, double v[ROVER_WHEELS], char *err,
                     size_t errlen)
{
    (void)v;
    if (ydoc_find(m, "expected")) {
        return ydoc_error(doc, ydoc_find(m, "expected"), true, YDOC_EKEY, err, errlen,
                          "'%s' is an upper bound: give 'max', not 'expected'", KIND_NAMES[e->kind]);
    }
    return ydoc_get_double(doc, m, "max", -1e12, 1e12, &e->expected, err, errlen);
}

/* steer, rate: `values: [6 numbers]` or `against: ik`, within a tolerance. */
static int parse_values(const ydoc_t *doc, const ydoc_node_t *m, expect_t *e, double v[ROVER_WHEELS],
                        char *err, size_t errlen)
{
    const ydoc_node_t *vals = ydoc_find(m, "values");
    const ydoc_node_t *against = ydoc_find(m, "against");
    if (!!vals == !!against) {
        return ydoc_error(doc, m, false, YDOC_EMISSING, err, errlen,
                          "'%s' needs exactly one of 'values: [FL, FR, ML, MR, RL, RR]' or 'against: ik'",
                          KIND_NAMES[e->kind]);
    }
    int rc;
    if (vals) {
        rc = ydoc_get_doubles(doc, m, "values", ROVER_WHEELS, -1e6, 1e6, v, err, errlen);
    } else {
        static const char *const ik[] = { "ik" };
        size_t idx;
        rc = ydoc_get_enum(doc, m, "against", ik, 1, &idx, err, errlen);
        e->against_ik = true;
    }
    return rc == 0 ? parse_tolerance(doc, m, e, 1e6, err, errlen) : rc;
}

/* seq_state: `state:` names the expected state (matched exactly). */
/* NOLINTNEXTLINE(readability-non-const-parameter) D-H09 */
static int parse_seq_state(const ydoc_t *doc, const ydoc_node_t *m, expect_t *e, double v[ROVER_WHEELS],
                           char *err, size_t errlen)
{
    (void)v;
    if (ydoc_find(m, "expected") || ydoc_find(m, "tolerance")) {
        return ydoc_error(doc,
                          ydoc_find(m, "expected") ? ydoc_find(m, "expected") : ydoc_find(m, "tolerance"),
                          true, YDOC_EKEY, err, errlen, "'seq_state' takes 'state', not expected/tolerance");
    }
    size_t st = 0;
    int rc = ydoc_get_enum(doc, m, "state", SEQ_STATE_NAMES,
                           sizeof SEQ_STATE_NAMES / sizeof SEQ_STATE_NAMES[0], &st, err, errlen);
    e->expected = (double)st;
    e->tolerance = 0.25;
    e->seq_reason = 0;
    if (rc == 0 && ydoc_find(m, "reason")) {
        /* the sequencer's own names (issue 16: reason traction_loss) */
        const char *reasons[LOCO_REASON_TRACTION_LOSS + 1];
        for (int i = 0; i <= (int)LOCO_REASON_TRACTION_LOSS; i++) {
            reasons[i] = loco_seq_reason_name((loco_seq_reason_t)i);
        }
        size_t why = 0;
        rc = ydoc_get_enum(doc, m, "reason", reasons, sizeof reasons / sizeof reasons[0], &why, err, errlen);
        e->seq_reason = (int)why + 1;
    }
    return rc;
}

/* ade_counter: `counter:`, `side:` and either `min:` or expected/tolerance. */
static int parse_counter(const ydoc_t *doc, const ydoc_node_t *m, expect_t *e, double v[ROVER_WHEELS],
                         char *err, size_t errlen)
{
    static const char *const sides[] = { "l", "r", "both" };
    size_t c = 0, sd = 2;
    int rc = ydoc_get_enum(doc, m, "counter", COUNTER_NAMES, EXP_ADE_COUNTERS, &c, err, errlen);
    if (rc == 0 && ydoc_find(m, "side")) {
        rc = ydoc_get_enum(doc, m, "side", sides, 3, &sd, err, errlen);
    }
    e->counter = (int)c;
    e->side = (int)sd;
    if (rc == 0 && ydoc_find(m, "min")) {
        if (ydoc_find(m, "expected")) {
            return ydoc_error(doc, ydoc_find(m, "expected"), true, YDOC_EKEY, err, errlen,
                              "give either 'min' or 'expected', not both");
        }
        e->lower_bound = true;
        return ydoc_get_double(doc, m, "min", 0.0, 1e12, &e->expected, err, errlen);
    }
    return rc == 0 ? parse_expected(doc, m, e, v, err, errlen) : rc;
}

/* ------------------------------------------------------------------ parse: the keys of every kind */

/* state, counter, side and min belong to one kind each. */
static int check_kind_keys(const ydoc_t *doc, const ydoc_node_t *m, const expect_t *e, char *err,
                           size_t errlen)
{
    static const struct {
        const char *key;
        unsigned bit;
    } owned[] = { { "state", K_STATE },
                  { "reason", K_STATE },
                  { "counter", K_COUNTER },
                  { "side", K_SIDE },
                  { "min", K_MIN } };
    for (size_t i = 0; i < sizeof owned / sizeof owned[0]; i++) {
        const ydoc_node_t *n = ydoc_find(m, owned[i].key);
        if (n && !(KINDS[e->kind].keys & owned[i].bit)) {
            return ydoc_error(doc, n, true, YDOC_EKEY, err, errlen, "'%s' does not apply to '%s'",
                              owned[i].key, KIND_NAMES[e->kind]);
        }
    }
    return 0;
}

/* `window_s: [t0, t1]` within the run; t1 may be "end" (absent: the whole run). */
static int parse_window(const ydoc_t *doc, const ydoc_node_t *m, double duration_s, expect_t *e, char *err,
                        size_t errlen)
{
    const ydoc_node_t *w = ydoc_find(m, "window_s");
    if (!w) {
        return 0;
    }
    if (ydoc_kind(w) != YDOC_SEQUENCE || ydoc_count(w) != 2) {
        return ydoc_error(doc, w, false, YDOC_ETYPE, err, errlen,
                          "'window_s' must be [t0, t1] in seconds (t1 may be \"end\")");
    }
    int rc = ydoc_as_double(doc, ydoc_at(w, 0), 0.0, duration_s, &e->t0_s, err, errlen);
    const char *t1 = ydoc_text(ydoc_at(w, 1));
    if (rc == 0 && t1 && strcmp(t1, "end") == 0) {
        e->t1_s = -1.0;
    } else if (rc == 0) {
        rc = ydoc_as_double(doc, ydoc_at(w, 1), 0.0, duration_s, &e->t1_s, err, errlen);
        if (rc == 0 && e->t1_s <= e->t0_s) {
            return ydoc_error(doc, w, false, YDOC_ERANGE, err, errlen,
                              "'window_s' must have t1 > t0, got [%g, %g]", e->t0_s, e->t1_s);
        }
    }
    return rc;
}

/* kind, name and window: the head of every entry. */
static int parse_head(const ydoc_t *doc, const ydoc_node_t *m, double duration_s, expect_t *e, char *err,
                      size_t errlen)
{
    memset(e, 0, sizeof *e);
    e->line = ydoc_line(m);
    e->column = ydoc_column(m);
    e->t1_s = -1.0;
    int rc = ydoc_check_keys(doc, m, ENTRY_KEYS, sizeof ENTRY_KEYS / sizeof ENTRY_KEYS[0], err, errlen);
    size_t kind = 0;
    if (rc == 0) {
        rc = ydoc_get_enum(doc, m, "kind", KIND_NAMES, EXP_KIND_COUNT, &kind, err, errlen);
    }
    if (rc != 0) {
        return rc;
    }
    e->kind = (exp_kind_t)kind;
    e->upper_bound = KINDS[kind].upper_bound;
    rc = check_kind_keys(doc, m, e, err, errlen);
    if (rc == 0) {
        rc = ydoc_opt_string(doc, m, "name", KIND_NAMES[kind], e->name, sizeof e->name, err, errlen);
    }
    return rc == 0 ? parse_window(doc, m, duration_s, e, err, errlen) : rc;
}

static int parse_ref(const ydoc_t *doc, const ydoc_node_t *map, expect_t *e, char *err, size_t errlen)
{
    static const char *const keys[] = { "seed_rover", "seed_simulation", "truth" };
    int rc = ydoc_check_keys(doc, map, keys, 3, err, errlen);
    char *dst[3] = { e->ref_seed_rover, e->ref_seed_simulation, e->ref_truth };
    for (int i = 0; rc == 0 && i < 3; i++) {
        rc = ydoc_opt_string(doc, map, keys[i], "", dst[i], EXP_REF_MAX, err, errlen);
    }
    return rc;
}

/* `wheels: [FL, RR, ...]` as a bit mask; absent: all six. */
static int parse_wheels(const ydoc_t *doc, const ydoc_node_t *m, unsigned *mask, char *err, size_t errlen)
{
    const ydoc_node_t *w = ydoc_find(m, "wheels");
    *mask = 0x3Fu;
    if (!w) {
        return 0;
    }
    if (ydoc_kind(w) != YDOC_SEQUENCE || ydoc_count(w) == 0) {
        return ydoc_error(doc, w, false, YDOC_ETYPE, err, errlen,
                          "'wheels' must be a list of FL FR ML MR RL RR");
    }
    *mask = 0;
    for (size_t i = 0; i < ydoc_count(w); i++) {
        const char *t = ydoc_text(ydoc_at(w, i));
        int found = -1;
        for (int k = 0; t && k < ROVER_WHEELS; k++) {
            if (strcmp(t, rover_wheel_name(k)) == 0) {
                found = k;
            }
        }
        if (found < 0) {
            return ydoc_error(doc, ydoc_at(w, i), false, YDOC_ERANGE, err, errlen,
                              "unknown wheel '%s' (FL FR ML MR RL RR)", t ? t : "?");
        }
        *mask |= 1u << found;
    }
    return 0;
}

static int push(expect_list_t *l, const expect_t *e)
{
    expect_t *items = realloc(l->items, (l->count + 1) * sizeof(*items));
    if (!items) {
        return YDOC_ENOMEM;
    }
    l->items = items;
    l->items[l->count++] = *e;
    return 0;
}

/* A per-wheel kind: one expectation per selected wheel, named "<name> <wheel>". */
static int push_wheels(const ydoc_t *doc, const ydoc_node_t *m, const expect_t *e,
                       const double v[ROVER_WHEELS], expect_list_t *out, char *err, size_t errlen)
{
    unsigned mask;
    int rc = parse_wheels(doc, m, &mask, err, errlen);
    for (int wh = 0; rc == 0 && wh < ROVER_WHEELS; wh++) {
        if (mask & (1u << wh)) {
            expect_t ew = *e;
            ew.wheel = wh;
            if (v) {
                ew.expected = v[wh];
            }
            snprintf(ew.name, sizeof ew.name, "%.80s %s", e->name, rover_wheel_name(wh));
            rc = push(out, &ew);
        }
    }
    return rc;
}

/* The keys after the kind's own: values/against, rate threshold, reference, wheels. */
static int parse_tail(const ydoc_t *doc, const ydoc_node_t *m, expect_t *e, const double v[ROVER_WHEELS],
                      expect_list_t *out, char *err, size_t errlen)
{
    const unsigned keys = KINDS[e->kind].keys;
    int rc = 0;
    if (!(keys & K_VALUES) && (ydoc_find(m, "values") || ydoc_find(m, "against"))) {
        return ydoc_error(doc, ydoc_find(m, "values") ? ydoc_find(m, "values") : ydoc_find(m, "against"),
                          true, YDOC_EKEY, err, errlen, "'values'/'against' apply to steer and rate only");
    }
    if (keys & K_RATE_THRESHOLD) {
        rc = ydoc_opt_double(doc, m, "rate_threshold_radps", 0.0, 100.0, 0.01, &e->rate_threshold_radps, err,
                             errlen);
    }
    const ydoc_node_t *ref = ydoc_find(m, "reference");
    if (rc == 0 && ref) {
        rc = parse_ref(doc, ref, e, err, errlen);
    }
    if (rc == 0 && (keys & K_WHEELS)) {
        return push_wheels(doc, m, e, (keys & K_VALUES) ? v : NULL, out, err, errlen);
    }
    if (rc == 0 && ydoc_find(m, "wheels")) {
        return ydoc_error(doc, ydoc_find(m, "wheels"), true, YDOC_EKEY, err, errlen,
                          "'wheels' applies to steer, rate, steer_peak and rate_peak only");
    }
    return rc == 0 ? push(out, e) : rc;
}

static int parse_one(const ydoc_t *doc, const ydoc_node_t *m, double duration_s, expect_list_t *out,
                     char *err, size_t errlen)
{
    expect_t e;
    double v[ROVER_WHEELS] = { 0 };
    int rc = parse_head(doc, m, duration_s, &e, err, errlen);
    if (rc == 0) {
        rc = KINDS[e.kind].parse(doc, m, &e, v, err, errlen);
    }
    return rc == 0 ? parse_tail(doc, m, &e, v, out, err, errlen) : rc;
}

int expect_parse(const ydoc_t *doc, const ydoc_node_t *seq, double duration_s, expect_list_t *out, char *err,
                 size_t errlen)
{
    memset(out, 0, sizeof(*out));
    if (ydoc_kind(seq) != YDOC_SEQUENCE) {
        return ydoc_error(doc, seq, true, YDOC_ETYPE, err, errlen, "'expect' must be a list of expectations");
    }
    for (size_t i = 0; i < ydoc_count(seq); i++) {
        const ydoc_node_t *m = ydoc_at(seq, i);
        if (ydoc_kind(m) != YDOC_MAPPING) {
            expect_list_free(out);
            return ydoc_error(doc, m, false, YDOC_ETYPE, err, errlen,
                              "an expectation must be a mapping with 'kind'");
        }
        const int rc = parse_one(doc, m, duration_s, out, err, errlen);
        if (rc != 0) {
            expect_list_free(out);
            return rc;
        }
    }
    return 0;
}

void expect_list_free(expect_list_t *l)
{
    free(l->items);
    l->items = NULL;
    l->count = 0;
}

bool expect_fit_circle(const double *x, const double *y, size_t n, double *cx, double *cy, double *radius)
{
    if (n < 3) {
        return false;
    }
    double mx = 0, my = 0;
    for (size_t i = 0; i < n; i++) {
        mx += x[i];
        my += y[i];
    }
    mx /= (double)n;
    my /= (double)n;
    /* Kasa fit in centred coordinates: minimise sum (u^2 + v^2 + D u + E v + F)^2. */
    double suu = 0, svv = 0, suv = 0, su = 0, sv = 0, suz = 0, svz = 0, sz = 0;
    for (size_t i = 0; i < n; i++) {
        const double u = x[i] - mx, v = y[i] - my, z = u * u + v * v;
        suu += u * u;
        svv += v * v;
        suv += u * v;
        su += u;
        sv += v;
        suz += u * z;
        svz += v * z;
        sz += z;
    }
    /* Normal equations [suu suv su; suv svv sv; su sv n] [D E F]' = -[suz svz sz]'. */
    const double a[3][3] = { { suu, suv, su }, { suv, svv, sv }, { su, sv, (double)n } };
    const double b[3] = { -suz, -svz, -sz };
    const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                       a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                       a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    if (fabs(det) < 1e-18) {
        return false;
    }
    double s[3];
    for (int k = 0; k < 3; k++) {
        double m[3][3];
        memcpy(m, a, sizeof m);
        for (int r = 0; r < 3; r++) {
            m[r][k] = b[r];
        }
        s[k] = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])) /
               det;
    }
    const double ucx = -s[0] / 2.0, ucy = -s[1] / 2.0;
    const double r2 = ucx * ucx + ucy * ucy - s[2];
    if (!(r2 > 0.0)) {
        return false;
    }
    *cx = ucx + mx;
    *cy = ucy + my;
    *radius = sqrt(r2);
    return true;
}

static double wrap180(double deg)
{
    double d = fmod(deg + 180.0, 360.0);
    if (d < 0) {
        d += 360.0;
    }
    return d - 180.0;
}

/* ------------------------------------------------------------------ evaluation, one function per kind */

static void eval_x(const expect_t *e, const window_t *w, const expect_context_t *ctx, expect_result_t *r)
{
    (void)e, (void)ctx;
    r->value = w->b->x_m;
}

static void eval_y(const expect_t *e, const window_t *w, const expect_context_t *ctx, expect_result_t *r)
{
    (void)e, (void)ctx;
    r->value = w->b->y_m;
}

static void eval_heading(const expect_t *e, const window_t *w, const expect_context_t *ctx,
                         expect_result_t *r)
{
    (void)e, (void)ctx;
    r->value = wrap180(w->b->heading_rad * DEG);
}

static void eval_distance(const expect_t *e, const window_t *w, const expect_context_t *ctx,
                          expect_result_t *r)
{
    (void)e, (void)ctx;
    r->value = sig_path_length_m(w->t, w->i0, w->i1);
}

/* Distance from the line through the window's first point along its heading. */
static void eval_lateral_drift(const expect_t *e, const window_t *w, const expect_context_t *ctx,
                               expect_result_t *r)
{
    (void)e, (void)ctx;
    const sig_row_t *a = w->a;
    const double c = cos(a->heading_rad), s = sin(a->heading_rad);
    double worst = 0;
    for (size_t i = w->i0; i <= w->i1; i++) {
        const double dx = w->t->rows[i].x_m - a->x_m, dy = w->t->rows[i].y_m - a->y_m;
        const double lat = fabs(-s * dx + c * dy);
        worst = lat > worst ? lat : worst;
    }
    r->value = worst;
}

static void eval_heading_change(const expect_t *e, const window_t *w, const expect_context_t *ctx,
                                expect_result_t *r)
{
    (void)e, (void)ctx;
    r->value = (w->b->heading_rad - w->a->heading_rad) * DEG;
}

/* NaN when the path is too short or straight for a circle. */
static void eval_radius(const expect_t *e, const window_t *w, const expect_context_t *ctx, expect_result_t *r)
{
    (void)e, (void)ctx;
    const size_t n = w->i1 - w->i0 + 1;
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
    if (x && y) {
        for (size_t i = 0; i < n; i++) {
            x[i] = w->t->rows[w->i0 + i].x_m;
            y[i] = w->t->rows[w->i0 + i].y_m;
        }
        double radius;
        if (expect_fit_circle(x, y, n, &r->fit_center_x_m, &r->fit_center_y_m, &radius)) {
            r->value = radius;
        }
    }
    free(x);
    free(y);
}

/* NaN when the rover did not move: no direction to speak of. */
static void eval_direction(const expect_t *e, const window_t *w, const expect_context_t *ctx,
                           expect_result_t *r)
{
    (void)e, (void)ctx;
    const double dx = w->b->x_m - w->a->x_m, dy = w->b->y_m - w->a->y_m;
    if (hypot(dx, dy) > 1e-6) {
        r->value = wrap180((atan2(dy, dx) - w->a->heading_rad) * DEG);
    }
}

/* steer (deg) and rate (rad/s): the wheel's mean, and the mean target against the IK. */
static void eval_mean(const expect_t *e, const window_t *w, const expect_context_t *ctx, expect_result_t *r)
{
    (void)ctx;
    const bool steer = e->kind == EXP_STEER;
    double sum = 0, sum_ref = 0;
    for (size_t i = w->i0; i <= w->i1; i++) {
        const sig_row_t *row = &w->t->rows[i];
        sum += steer ? row->steer_rad[e->wheel] : row->rate_radps[e->wheel];
        sum_ref += steer ? row->steer_ref_rad[e->wheel] : row->rate_ref_radps[e->wheel];
    }
    const double n = (double)(w->i1 - w->i0 + 1);
    const double scale = steer ? DEG : 1.0;
    r->value = sum / n * scale;
    if (e->against_ik) {
        r->expected = sum_ref / n * scale;
    }
}

/* The worst steering error of the six wheels at each drive onset; NaN without one. */
static void eval_no_drive_before_steer(const expect_t *e, const window_t *w, const expect_context_t *ctx,
                                       expect_result_t *r)
{
    (void)ctx;
    double worst = 0;
    bool driving = true; /* an onset is a change from no wheel driving to one driving */
    bool any_onset = false;
    for (size_t i = w->i0; i <= w->i1; i++) {
        const sig_row_t *row = &w->t->rows[i];
        bool drive = false;
        for (int k = 0; k < ROVER_WHEELS; k++) {
            drive = drive || fabs(row->rate_ref_radps[k]) > e->rate_threshold_radps;
        }
        if (drive && !driving) {
            any_onset = true;
            for (int k = 0; k < ROVER_WHEELS; k++) {
                const double err = fabs(row->steer_rad[k] - row->steer_ref_rad[k]) * DEG;
                worst = err > worst ? err : worst;
            }
        }
        driving = drive;
    }
    r->value = any_onset ? worst : NAN;
}

static void eval_flight_bus_load(const expect_t *e, const window_t *w, const expect_context_t *ctx,
                                 expect_result_t *r)
{
    (void)e, (void)w;
    r->value = ctx ? ctx->flight_bus_load_percent : NAN;
}

/* steer_peak (deg), rate_peak (rad/s), drive_current_peak (A): the largest magnitude. */
static void eval_peak(const expect_t *e, const window_t *w, const expect_context_t *ctx, expect_result_t *r)
{
    (void)ctx;
    double peak = 0;
    for (size_t i = w->i0; i <= w->i1; i++) {
        const sig_row_t *row = &w->t->rows[i];
        const double v = e->kind == EXP_STEER_PEAK  ? fabs(row->steer_rad[e->wheel]) * DEG
                         : e->kind == EXP_RATE_PEAK ? fabs(row->rate_radps[e->wheel])
                                                    : fabs(row->drv_current_a[e->wheel]);
        peak = v > peak ? v : peak;
    }
    r->value = peak;
}

static void eval_seq_state(const expect_t *e, const window_t *w, const expect_context_t *ctx,
                           expect_result_t *r)
{
    (void)ctx;
    const bool why_ok = e->seq_reason == 0 || w->b->seq_reason + 1 == e->seq_reason;
    r->value = why_ok ? (double)w->b->seq_state : -1.0; /* -1: in the state for another reason */
}

static void eval_ade_counter(const expect_t *e, const window_t *w, const expect_context_t *ctx,
                             expect_result_t *r)
{
    (void)w;
    if (ctx) {
        const double *l = ctx->ade_counters[0], *rr = ctx->ade_counters[1];
        r->value = e->side == 0   ? l[e->counter]
                   : e->side == 1 ? rr[e->counter]
                                  : l[e->counter] + rr[e->counter];
    }
}

/* ------------------------------------------------------------------ the kinds */

/* clang-format off */
#define K_RT  K_RATE_THRESHOLD
#define K_ADE (K_COUNTER | K_SIDE | K_MIN)
static const kind_desc_t KINDS[EXP_KIND_COUNT] = {
    /* [kind]                    = { unit, keys read, upper bound, on rows, parse, eval } */
    [EXP_X]                     = { "m", K_RT, false, true, parse_expected, eval_x },
    [EXP_Y]                     = { "m", K_RT, false, true, parse_expected, eval_y },
    [EXP_HEADING]               = { "deg", K_RT, false, true, parse_expected, eval_heading },
    [EXP_DISTANCE]              = { "m", K_RT, false, true, parse_expected, eval_distance },
    [EXP_LATERAL_DRIFT]         = { "m", K_RT, true, true, parse_max, eval_lateral_drift },
    [EXP_HEADING_CHANGE]        = { "deg", K_RT, false, true, parse_expected, eval_heading_change },
    [EXP_RADIUS]                = { "m", K_RT, false, true, parse_expected, eval_radius },
    [EXP_DIRECTION]             = { "deg", K_RT, false, true, parse_expected, eval_direction },
    /* steer and rate read no rate threshold (one given is ignored, as it always was) */
    [EXP_STEER]                 = { "deg", K_VALUES | K_WHEELS, false, true, parse_values, eval_mean },
    [EXP_RATE]                  = { "rad/s", K_VALUES | K_WHEELS, false, true, parse_values, eval_mean },
    [EXP_NO_DRIVE_BEFORE_STEER] = { "deg", K_RT, true, true, parse_max, eval_no_drive_before_steer },
    [EXP_FLIGHT_BUS_LOAD]       = { "%", K_RT, true, false, parse_max, eval_flight_bus_load },
    [EXP_STEER_PEAK]            = { "deg", K_RT | K_WHEELS, true, true, parse_max, eval_peak },
    [EXP_RATE_PEAK]             = { "rad/s", K_RT | K_WHEELS, true, true, parse_max, eval_peak },
    [EXP_DRIVE_CURRENT_PEAK]    = { "A", K_RT | K_WHEELS, true, true, parse_max, eval_peak },
    [EXP_SEQ_STATE]             = { "state", K_RT | K_STATE, false, true, parse_seq_state, eval_seq_state },
    [EXP_ADE_COUNTER]           = { "count", K_RT | K_ADE, false, false, parse_counter, eval_ade_counter },
};
#undef K_ADE
#undef K_RT
/* clang-format on */

/* The rows of [t0, t1] (t1 < 0: to the end); false when the window holds none. */
static bool find_window(const expect_t *e, const sig_table_t *t, expect_result_t *r, window_t *w)
{
    const double t_end = t->n ? t->rows[t->n - 1].t_s : 0.0;
    r->t0_s = e->t0_s;
    r->t1_s = e->t1_s < 0 ? t_end : e->t1_s;
    w->t = t;
    w->i0 = sig_index_at(t, r->t0_s);
    w->i1 = sig_index_at(t, r->t1_s);
    if (w->i1 >= t->n && t->n) {
        w->i1 = t->n - 1;
    }
    const bool have = t->n > 0 && w->i0 <= w->i1 && w->i0 < t->n;
    w->a = have ? &t->rows[w->i0] : NULL;
    w->b = have ? &t->rows[w->i1] : NULL;
    return have;
}

/* Bounds pass at or on the right side of the limit; the others within the larger tolerance. */
static void judge(const expect_t *e, expect_result_t *r)
{
    if (e->upper_bound) {
        r->tolerance = 0;
        r->pass = !isnan(r->value) && r->value <= e->expected;
    } else if (e->lower_bound) {
        r->tolerance = 0;
        r->pass = !isnan(r->value) && r->value >= e->expected;
    } else {
        const double pct = e->tolerance_percent * fabs(r->expected) / 100.0;
        r->tolerance = e->tolerance > pct ? e->tolerance : pct;
        r->pass = !isnan(r->value) && fabs(r->value - r->expected) <= r->tolerance;
    }
}

void expect_eval(const expect_t *e, const sig_table_t *t, const expect_context_t *ctx, expect_result_t *r)
{
    memset(r, 0, sizeof(*r));
    r->expected = e->expected;
    r->value = NAN;
    window_t w;
    const bool have = find_window(e, t, r, &w);
    /* an unknown kind has no row: its value stays NaN and it fails */
    if (e->kind >= 0 && e->kind < EXP_KIND_COUNT && (have || !KINDS[e->kind].on_rows)) {
        KINDS[e->kind].eval(e, &w, ctx, r);
    }
    judge(e, r);
}
