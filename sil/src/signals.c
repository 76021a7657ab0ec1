/* signals.c — in-memory signal table with a streaming CSV copy; see signals.h. */
#include "signals.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

const char *const SIG_WHEEL_NAMES[SIG_WHEELS] = { "FL", "FR", "ML", "MR", "RL", "RR" };

static int fail(sig_table_t *t)
{
    if (!t->error) {
        t->error = errno ? errno : EIO;
    }
    return -1;
}

int sig_open(sig_table_t *t, const char *csv_path)
{
    memset(t, 0, sizeof(*t));
    if (!csv_path) {
        return 0;
    }
    t->csv = fopen(csv_path, "w");
    if (!t->csv) {
        return -1;
    }
    setvbuf(t->csv, NULL, _IOFBF, 1 << 20);
    fputs("t_s,x_m,y_m,z_m,heading_rad,roll_rad,pitch_rad,cm_x_m,cm_y_m,"
          "bogie_l_rad,bogie_r_rad,bogie_rear_rad", t->csv);
    for (int w = 0; w < SIG_WHEELS; w++) {
        const char *n = SIG_WHEEL_NAMES[w];
        fprintf(t->csv, ",steer_%s_rad,steer_ref_%s_rad,rate_%s_radps,rate_ref_%s_radps,"
                        "drv_current_%s_a,str_current_%s_a", n, n, n, n, n, n);
    }
    fputs(",seq_state\n", t->csv);
    return ferror(t->csv) ? fail(t) : 0;
}

static void write_row(FILE *f, const sig_row_t *r)
{
    /* %.9g keeps every float32-derived value exact and doubles to ~1e-9: enough
     * for plots and checks, and byte-identical run after run. */
    fprintf(f, "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", r->t_s, r->x_m, r->y_m,
            r->z_m, r->heading_rad, r->roll_rad, r->pitch_rad, r->cm_x_m, r->cm_y_m,
            r->bogie_rad[0], r->bogie_rad[1], r->bogie_rad[2]);
    for (int w = 0; w < SIG_WHEELS; w++) {
        fprintf(f, ",%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", r->steer_rad[w], r->steer_ref_rad[w],
                r->rate_radps[w], r->rate_ref_radps[w], r->drv_current_a[w], r->str_current_a[w]);
    }
    fprintf(f, ",%d\n", r->seq_state);
}

int sig_append(sig_table_t *t, const sig_row_t *row)
{
    if (t->n == t->cap) {
        const size_t cap = t->cap ? 2 * t->cap : 4096;
        sig_row_t *rows = realloc(t->rows, cap * sizeof(*rows));
        if (!rows) {
            return fail(t);
        }
        t->rows = rows;
        t->cap = cap;
    }
    t->rows[t->n++] = *row;
    if (t->csv && !t->error) {
        write_row(t->csv, row);
        if (ferror(t->csv)) {
            return fail(t);
        }
    }
    return 0;
}

int sig_flush(sig_table_t *t)
{
    if (t->csv && fflush(t->csv) != 0) {
        return fail(t);
    }
    return t->error ? -1 : 0;
}

int sig_close(sig_table_t *t)
{
    int rc = sig_flush(t);
    if (t->csv && fclose(t->csv) != 0) {
        rc = -1;
    }
    t->csv = NULL;
    free(t->rows);
    t->rows = NULL;
    t->n = t->cap = 0;
    return rc;
}

size_t sig_index_at(const sig_table_t *t, double t_s)
{
    size_t lo = 0, hi = t->n;
    while (lo < hi) {
        const size_t mid = lo + (hi - lo) / 2;
        if (t->rows[mid].t_s < t_s) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    return lo;
}
