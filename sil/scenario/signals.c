/* signals.c — in-memory signal table with a streaming CSV copy; see signals.h. */
#include "signals.h"

#include "csv_num.h"
#include "loco_types.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The host's wheel count and the firmware's are one number: a rover model
 * row, a CSV column group and a locomotion array per wheel. */
_Static_assert(ROVER_WHEELS == LOCO_WHEEL_COUNT, "ROVER_WHEELS differs from the firmware's LOCO_WHEEL_COUNT");

static int fail(sig_table_t *t)
{
    if (!t->error) {
        t->error = errno ? errno : EIO;
    }
    return -1;
}

int sig_open(sig_table_t *t, const char *csv_path)
{
    return sig_open_soil(t, csv_path, false);
}

int sig_open_soil(sig_table_t *t, const char *csv_path, bool soil_columns)
{
    memset(t, 0, sizeof(*t));
    t->soil_columns = soil_columns;
    if (!csv_path) {
        return 0;
    }
    t->csv = fopen(csv_path, "w");
    if (!t->csv) {
        return -1;
    }
    setvbuf(t->csv, NULL, _IOFBF, 1 << 20);
    fputs("t_s,x_m,y_m,z_m,heading_rad,roll_rad,pitch_rad,cm_x_m,cm_y_m,"
          "bogie_l_rad,bogie_r_rad,bogie_rear_rad",
          t->csv);
    for (int w = 0; w < ROVER_WHEELS; w++) {
        const char *n = rover_wheel_name(w);
        fprintf(t->csv,
                ",steer_%s_rad,steer_ref_%s_rad,rate_%s_radps,rate_ref_%s_radps,"
                "drv_current_%s_a,str_current_%s_a",
                n, n, n, n, n, n);
    }
    fputs(",seq_state", t->csv);
    for (int w = 0; soil_columns && w < ROVER_WHEELS; w++) {
        const char *n = rover_wheel_name(w);
        fprintf(t->csv, ",sinkage_%s_m,slip_%s", n, n);
    }
    fputs("\n", t->csv);
    return ferror(t->csv) ? fail(t) : 0;
}

/* One row: 1 time column, 11 pose columns, 6 per wheel, the sequencer state,
 * and 2 per wheel with soil. */
#define ROW_NUMS (1 + 11 + 8 * ROVER_WHEELS)
#define ROW_MAX  (ROW_NUMS * (CSV_NUM_MAX + 1) + 16)

/* What "%d" writes. */
static size_t put_int(char *out, int v)
{
    char d[12];
    int nd = 0;
    size_t k = 0;
    unsigned int u = (unsigned int)v;
    if (v < 0) {
        out[k++] = '-';
        u = 0u - u;
    }
    do {
        d[nd++] = (char)('0' + (int)(u % 10u));
        u /= 10u;
    } while (u != 0u);
    while (nd > 0) {
        out[k++] = d[--nd];
    }
    return k;
}

static size_t put_g9(char *line, size_t k, double v)
{
    line[k++] = ',';
    return k + csv_num_g9(line + k, v);
}

static int write_row(FILE *f, const sig_row_t *r, bool soil_columns)
{
    /* %.9g keeps every float32-derived value exact and doubles to ~1e-9: enough
     * for plots and checks, and byte-identical run after run. csv_num writes
     * exactly printf's "%.6f" / "%.9g" (csv_num.h), in a tenth of its time. */
    char line[ROW_MAX];
    size_t k = csv_num_f6(line, r->t_s);
    const double pose[11] = { r->x_m,          r->y_m,          r->z_m,         r->heading_rad,
                              r->roll_rad,     r->pitch_rad,    r->cm_x_m,      r->cm_y_m,
                              r->bogie_rad[0], r->bogie_rad[1], r->bogie_rad[2] };
    for (int i = 0; i < 11; i++) {
        k = put_g9(line, k, pose[i]);
    }
    for (int w = 0; w < ROVER_WHEELS; w++) {
        k = put_g9(line, k, r->steer_rad[w]);
        k = put_g9(line, k, r->steer_ref_rad[w]);
        k = put_g9(line, k, r->rate_radps[w]);
        k = put_g9(line, k, r->rate_ref_radps[w]);
        k = put_g9(line, k, r->drv_current_a[w]);
        k = put_g9(line, k, r->str_current_a[w]);
    }
    line[k++] = ',';
    k += put_int(line + k, r->seq_state);
    for (int w = 0; soil_columns && w < ROVER_WHEELS; w++) {
        k = put_g9(line, k, r->sinkage_m[w]);
        k = put_g9(line, k, r->slip[w]);
    }
    line[k++] = '\n';
    return fwrite_unlocked(line, 1, k, f) == k ? 0 : -1;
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
        if (write_row(t->csv, row, t->soil_columns) != 0 || ferror(t->csv)) {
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

double sig_path_length_m(const sig_table_t *t, size_t i0, size_t i1)
{
    const sig_row_t *rows = t->rows;
    double d = 0;
    for (size_t i = i0 + 1; i <= i1; i++) {
        d += hypot(rows[i].x_m - rows[i - 1].x_m, rows[i].y_m - rows[i - 1].y_m);
    }
    return d;
}
