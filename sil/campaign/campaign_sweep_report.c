/* campaign_sweep_report.c — the sweep outputs of a campaign; see campaign_sweep_report.h. */
#include "campaign_sweep_report.h"

#include <errno.h>
#include <math.h>
#include <string.h>
#include <unistd.h>

#include "data_dir.h"
#include "harness.h"

/* A CSV number after a comma (but the first of a row's sweep columns), empty for NaN. */
static void num(FILE *fp, double v, const char *fmt, bool first)
{
    if (!first) {
        fputc(',', fp);
    }
    if (!isnan(v)) {
        fprintf(fp, fmt, v);
    }
}

void campaign_sweep_csv_cols(FILE *fp, const campaign_result_t *r)
{
    const csweep_result_t *s = &r->sweep;
    const step_metrics_t *m = &s->m;
    const bool v = s->valid;
    num(fp, v ? s->t_step_s : NAN, "%.3f", true);
    num(fp, v ? s->y0 : NAN, "%.4f", false);
    num(fp, v ? s->y_final : NAN, "%.4f", false);
    num(fp, v ? m->rise_s : NAN, "%.3f", false);
    num(fp, v ? m->overshoot_pct : NAN, "%.2f", false);
    num(fp, v ? m->settling_s : NAN, "%.3f", false);
    num(fp, v ? m->sse : NAN, "%.5f", false);
    num(fp, v ? m->sse_pct : NAN, "%.2f", false);
    num(fp, v ? m->peak_current_a : NAN, "%.3f", false);
    num(fp, v ? m->ripple_a : NAN, "%.4f", false);
    fputc('\n', fp);
}

void campaign_sweep_json(json_out_t *j, const campaign_t *c, const campaign_result_t *r)
{
    const csweep_result_t *s = &r->sweep;
    const int point = c->cls[r->ep.cls].point;
    json_key(j, "sweep");
    json_obj_open(j);
    json_key(j, "values");
    json_obj_open(j);
    for (size_t k = 0; point >= 0 && k < c->sweep.n_params; k++) {
        json_field_num(j, c->sweep.p[k].name, campaign_sweep_value(&c->sweep, (size_t)point, k));
    }
    json_obj_close(j);
    json_field_str(j, "axis", c->sweep.axis_name);
    json_field_bool(j, "step_seen", s->valid);
    json_field_num(j, "step_t_s", s->valid ? s->t_step_s : NAN);
    json_field_num(j, "step_from", s->valid ? s->y0 : NAN);
    json_field_num(j, "step_to", s->valid ? s->y_final : NAN);
    json_field_num(j, "rise_s", s->valid ? s->m.rise_s : NAN);
    json_field_num(j, "overshoot_pct", s->valid ? s->m.overshoot_pct : NAN);
    json_field_num(j, "settling_s", s->valid ? s->m.settling_s : NAN);
    json_field_num(j, "sse", s->valid ? s->m.sse : NAN);
    json_field_num(j, "sse_pct", s->valid ? s->m.sse_pct : NAN);
    json_field_num(j, "peak_current_a", s->valid ? s->m.peak_current_a : NAN);
    json_field_num(j, "ripple_a", s->valid ? s->m.ripple_a : NAN);
    json_obj_close(j);
}

static void write_metrics(const campaign_t *c, const campaign_result_t *res, FILE *fp)
{
    fputs("class,manoeuvre,seed", fp);
    for (size_t k = 0; k < c->sweep.n_params; k++) {
        fprintf(fp, ",%s", c->sweep.p[k].label);
    }
    fprintf(fp, ",axis," CSWEEP_CSV_COLUMNS "\n");
    for (size_t i = 0; i < campaign_episode_count(c); i++) {
        const campaign_result_t *r = &res[i];
        const int point = c->cls[r->ep.cls].point;
        fprintf(fp, "%s,%s,%u", c->cls[r->ep.cls].name, c->man[r->ep.man].name, r->ep.seed);
        for (size_t k = 0; k < c->sweep.n_params; k++) {
            fprintf(fp, ",%g", campaign_sweep_value(&c->sweep, (size_t)point, k));
        }
        fprintf(fp, ",%s,", c->sweep.axis_name);
        campaign_sweep_csv_cols(fp, r);
    }
}

/* Sample k of a trace is at t = 1 ms + k * dt_s (the observer's first tick ends at 1 ms). */
static void write_traces(const campaign_t *c, const campaign_result_t *res, FILE *fp)
{
    fprintf(fp, "class,manoeuvre,seed,t_s,%s,current_a\n", c->sweep.steer_axis ? "angle_rad" : "rate_radps");
    for (size_t i = 0; i < campaign_episode_count(c); i++) {
        const campaign_result_t *r = &res[i];
        for (unsigned k = 0; k < r->sweep.n; k++) {
            fprintf(fp, "%s,%s,%u,%.3f,%.5f,%.4f\n", c->cls[r->ep.cls].name, c->man[r->ep.man].name,
                    r->ep.seed, 1e-3 + k * r->sweep.dt_s, r->sweep.y[k], r->sweep.i_a[k]);
        }
    }
}

/* sweep_plot.py DIR with the data folder's Python (data_dir.h), quietly; a missing
 * Python only skips the plot. */
static void run_plot(const char *out_dir)
{
    data_dir_t data;
    char py[DATA_DIR_MAX + 32], tool[DATA_DIR_MAX + 32], dir[1100];
    data_dir_find(&data);
    data_dir_python(&data, py, sizeof py);
    (void)data_dir_path(&data, DATA_TOOLS, "sweep_plot.py", tool, sizeof tool);
    snprintf(dir, sizeof dir, "%s", out_dir);
    if (access(py, X_OK) != 0 || access(tool, R_OK) != 0) {
        fprintf(stderr, "ade-sil: note: sweep plot skipped (%s or %s missing)\n", py, tool);
        return;
    }
    fflush(NULL);
    char *const argv[] = { py, "-B", tool, dir, NULL };
    if (harness_run_tool(argv) != 0) {
        fprintf(stderr, "ade-sil: warning: %s failed for %s\n", tool, out_dir);
    }
}

int campaign_sweep_write(const campaign_t *c, const campaign_result_t *res, const char *out_dir, char *err,
                         size_t errlen)
{
    static const char *const names[2] = { "sweep.csv", "sweep_traces.csv" };
    for (int k = 0; k < 2; k++) {
        char path[1100];
        snprintf(path, sizeof path, "%s/%s", out_dir, names[k]);
        FILE *fp = fopen(path, "w");
        if (!fp) {
            snprintf(err, errlen, "%s: %s", path, strerror(errno));
            return -1;
        }
        if (k == 0) {
            write_metrics(c, res, fp);
        } else {
            write_traces(c, res, fp);
        }
        if (fclose(fp) != 0) {
            snprintf(err, errlen, "%s: write failed: %s", path, strerror(errno));
            return -1;
        }
    }
    run_plot(out_dir);
    return 0;
}
