/* campaign_report.c — campaign CSV and JSON (campaign.html: campaign_page.c) and the stdout table;
 * see campaign_report.h. */
#include "campaign_report.h"
#include "campaign_sweep_report.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "campaign_page.h"
#include "json_out.h"
#include "out_dir.h"

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

void campaign_aggregate(const campaign_t *c, const campaign_result_t *res, size_t cls, size_t man,
                        campaign_agg_t *out)
{
    memset(out, 0, sizeof(*out));
    out->rest_max_s = NAN;
    const size_t n = campaign_episode_count(c);
    double *lat = malloc((n ? n : 1) * sizeof *lat);
    size_t n_lat = 0;
    for (size_t i = 0; i < n; i++) {
        const campaign_result_t *r = &res[i];
        if (r->ep.cls != cls || (man != SIZE_MAX && r->ep.man != man)) {
            continue;
        }
        out->episodes++;
        out->unsafe += r->verdict.safe ? 0 : 1;
        if (r->rec.detected) {
            out->detected++;
            if (lat) {
                lat[n_lat++] = (r->rec.detect_t_s - r->rec.t0_s) * 1e3;
            }
        }
        out->reactions |= r->rec.reaction;
        if (r->rec.wheel_worst >= 0) {
            out->wheel_excess_max_m =
                fmax(out->wheel_excess_max_m, r->rec.wheel_travel_m - r->rec.wheel_allowed_m);
        }
        out->body_travel_max_m = fmax(out->body_travel_max_m, r->rec.body_travel_m);
        if (!isnan(r->rec.rest_t_s)) {
            const double rest = r->rec.rest_t_s - r->rec.t0_s;
            out->rest_max_s = isnan(out->rest_max_s) ? rest : fmax(out->rest_max_s, rest);
        }
        out->current_after_stop_max_a =
            fmax(out->current_after_stop_max_a, r->rec.drive_current_after_stop_a);
        out->frames_faulted += r->rec.frames_faulted;
        out->frames_corrupted += r->rec.frames_corrupted;
        out->rejected += r->rec.rejected;
        out->rejected_crc += r->rec.rejected_crc;
    }
    out->latency_median_ms = out->latency_max_ms = NAN;
    if (n_lat) {
        qsort(lat, n_lat, sizeof *lat, cmp_double);
        out->latency_median_ms = n_lat % 2 ? lat[n_lat / 2] : 0.5 * (lat[n_lat / 2 - 1] + lat[n_lat / 2]);
        out->latency_max_ms = lat[n_lat - 1];
    }
    free(lat);
}

/* CSV field: quoted when it holds a comma, a quote or a newline. */
static void csv_str(FILE *fp, const char *s, bool last)
{
    if (strpbrk(s, ",\"\n")) {
        fputc('"', fp);
        for (const char *p = s; *p; p++) {
            if (*p == '"') {
                fputc('"', fp);
            }
            fputc(*p == '\n' ? ' ' : *p, fp);
        }
        fputc('"', fp);
    } else {
        fputs(s, fp);
    }
    fputc(last ? '\n' : ',', fp);
}

static void write_csv(const campaign_t *c, const campaign_result_t *res, FILE *fp)
{
    fputs(
        "class,manoeuvre,seed,fault_start_s,fault_end_s,detected,detect_t_s,latency_ms,detected_by,reaction,"
        "rest_after_fault_s,stop_wheel,wheel_travel_m,wheel_allowed_m,body_travel_m,body_allowed_m,drive_"
        "current_after_stop_a,"
        "bad_accept_ticks,envelope_travel_m,rate_excess_radps,steer_excess_rad,frames_faulted,frames_"
        "corrupted,rejected,"
        "rejected_crc,counter_jumps,safe,clauses,reason",
        fp);
    fputs(c->sweep.on ? "," CSWEEP_CSV_COLUMNS "\n" : "\n", fp); /* sweep columns: sweep campaigns only */
    const size_t n = campaign_episode_count(c);
    for (size_t i = 0; i < n; i++) {
        const campaign_result_t *r = &res[i];
        const cobs_record_t *e = &r->rec;
        char react[128];
        fprintf(fp, "%s,%s,%u,%.3f,%.3f,%d,", c->cls[r->ep.cls].name, c->man[r->ep.man].name, r->ep.seed,
                e->t0_s, e->t1_s, e->detected ? 1 : 0);
        if (e->detected) {
            fprintf(fp, "%.3f,%.0f,", e->detect_t_s, (e->detect_t_s - e->t0_s) * 1e3);
        } else {
            fputs(",,", fp);
        }
        csv_str(fp, e->detected ? e->detect_what : "", false);
        csv_str(fp, cobs_reaction_text(e->reaction, react, sizeof react), false);
        if (isnan(e->rest_t_s)) {
            fputc(',', fp);
        } else {
            fprintf(fp, "%.3f,", e->rest_t_s - e->t0_s);
        }
        fprintf(fp, "%s,%.4f,%.4f,%.4f,%.4f,%.4f,%u,%.4f,%.4f,%.4f,%llu,%llu,%llu,%llu,%llu,%d,%s,",
                e->wheel_worst >= 0 ? cobs_wheel_name(e->wheel_worst) : "", e->wheel_travel_m,
                e->wheel_allowed_m, e->body_travel_m, e->body_allowed_m, e->drive_current_after_stop_a,
                (unsigned)e->bad_accept_ticks, e->envelope_travel_m, e->rate_excess_radps,
                e->steer_excess_rad, (unsigned long long)e->frames_faulted,
                (unsigned long long)e->frames_corrupted, (unsigned long long)e->rejected,
                (unsigned long long)e->rejected_crc, (unsigned long long)e->counter_jumps,
                r->verdict.safe ? 1 : 0, r->verdict.clauses);
        csv_str(fp, r->verdict.reason, !c->sweep.on);
        if (c->sweep.on) {
            campaign_sweep_csv_cols(fp, r);
        }
    }
}

static void json_agg(json_out_t *j, const campaign_agg_t *a)
{
    char react[160];
    json_field_int(j, "episodes", (int64_t)a->episodes);
    json_field_int(j, "unsafe", (int64_t)a->unsafe);
    json_field_int(j, "detected", (int64_t)a->detected);
    json_field_num(j, "latency_median_ms", a->latency_median_ms);
    json_field_num(j, "latency_max_ms", a->latency_max_ms);
    json_field_str(j, "reactions", cobs_reaction_text(a->reactions, react, sizeof react));
    json_field_num(j, "wheel_excess_max_m", a->wheel_excess_max_m);
    json_field_num(j, "body_travel_max_m", a->body_travel_max_m);
    json_field_num(j, "rest_after_fault_max_s", a->rest_max_s);
    json_field_num(j, "drive_current_after_stop_max_a", a->current_after_stop_max_a);
    json_field_int(j, "frames_faulted", (int64_t)a->frames_faulted);
    json_field_int(j, "frames_corrupted", (int64_t)a->frames_corrupted);
    json_field_int(j, "rejected", (int64_t)a->rejected);
    json_field_int(j, "rejected_crc", (int64_t)a->rejected_crc);
}

static size_t count_unsafe(const campaign_t *c, const campaign_result_t *res)
{
    size_t u = 0;
    for (size_t i = 0; i < campaign_episode_count(c); i++) {
        u += res[i].verdict.safe ? 0 : 1;
    }
    return u;
}

/* The campaign's name, rule, limits and totals: the head of campaign.json. */
static void json_head(json_out_t *j, const campaign_t *c, const campaign_result_t *res,
                      const campaign_report_info_t *info)
{
    char rule[2048];
    json_field_str(j, "campaign", c->name);
    json_field_str(j, "file", c->path);
    json_field_str(j, "rule", crule_text(info->limits, rule, sizeof rule));
    json_key(j, "limits");
    json_obj_open(j);
    json_field_num(j, "margin_m", info->limits->margin_m);
    json_field_num(j, "current_a", info->limits->current_a);
    json_field_num(j, "envelope_deadband_radps", CAMPAIGN_OBS_RATE_DEADBAND);
    json_field_num(j, "steer_tol_rad", info->limits->steer_tol_rad);
    json_obj_close(j);
    json_field_int(j, "episodes_total", (int64_t)campaign_episode_count(c));
    json_field_int(j, "unsafe_total", (int64_t)count_unsafe(c, res));
    json_field_int(j, "seeds", c->seeds);
    json_field_int(j, "jobs", info->jobs);
    json_field_num(j, "wall_s", info->wall_s);
}

/* Per fault class its aggregate, and the aggregate per manoeuvre. */
static void json_classes(json_out_t *j, const campaign_t *c, const campaign_result_t *res)
{
    json_key(j, "classes");
    json_arr_open(j);
    for (size_t k = 0; k < c->n_cls; k++) {
        campaign_agg_t a;
        campaign_aggregate(c, res, k, SIZE_MAX, &a);
        json_obj_open(j);
        json_field_str(j, "class", c->cls[k].name);
        json_field_str(j, "description", c->cls[k].description);
        json_agg(j, &a);
        json_key(j, "per_manoeuvre");
        json_arr_open(j);
        for (size_t m = 0; m < c->n_man; m++) {
            campaign_aggregate(c, res, k, m, &a);
            json_obj_open(j);
            json_field_str(j, "manoeuvre", c->man[m].name);
            json_agg(j, &a);
            json_obj_close(j);
        }
        json_arr_close(j);
        json_obj_close(j);
    }
    json_arr_close(j);
}

/* One episode: what was injected, what was observed, the verdict. */
static void json_episode(json_out_t *j, const campaign_t *c, const campaign_result_t *r)
{
    char react[128];
    const cobs_record_t *e = &r->rec;
    json_obj_open(j);
    json_field_str(j, "class", c->cls[r->ep.cls].name);
    json_field_str(j, "manoeuvre", c->man[r->ep.man].name);
    json_field_int(j, "seed", r->ep.seed);
    json_field_num(j, "fault_start_s", e->t0_s);
    json_field_num(j, "fault_end_s", e->t1_s);
    json_field_bool(j, "detected", e->detected);
    json_key(j, "detect_t_s");
    e->detected ? json_num(j, e->detect_t_s) : json_null(j);
    json_field_str(j, "detected_by", e->detect_what);
    json_field_str(j, "reaction", cobs_reaction_text(e->reaction, react, sizeof react));
    json_field_num(j, "rest_after_fault_s", e->rest_t_s - e->t0_s);
    json_field_num(j, "wheel_travel_m", e->wheel_travel_m);
    json_field_num(j, "wheel_allowed_m", e->wheel_allowed_m);
    json_field_num(j, "body_travel_m", e->body_travel_m);
    json_field_num(j, "body_allowed_m", e->body_allowed_m);
    json_field_num(j, "drive_current_after_stop_a", e->drive_current_after_stop_a);
    json_field_int(j, "bad_accept_ticks", e->bad_accept_ticks);
    json_field_num(j, "envelope_travel_m", e->envelope_travel_m);
    json_field_num(j, "rate_excess_radps", e->rate_excess_radps);
    json_field_num(j, "steer_excess_rad", e->steer_excess_rad);
    json_field_int(j, "frames_faulted", (int64_t)e->frames_faulted);
    json_field_int(j, "frames_corrupted", (int64_t)e->frames_corrupted);
    json_field_int(j, "rejected", (int64_t)e->rejected);
    json_field_int(j, "rejected_crc", (int64_t)e->rejected_crc);
    json_field_bool(j, "safe", r->verdict.safe);
    json_field_str(j, "reason", r->verdict.reason);
    json_field_num(j, "wall_s", r->wall_s);
    if (c->sweep.on) {
        campaign_sweep_json(j, c, r);
    }
    json_obj_close(j);
}

static void write_json(const campaign_t *c, const campaign_result_t *res, const campaign_report_info_t *info,
                       FILE *fp)
{
    json_out_t j;
    json_begin(&j, fp);
    json_head(&j, c, res, info);
    json_classes(&j, c, res);
    json_key(&j, "episodes");
    json_arr_open(&j);
    for (size_t i = 0; i < campaign_episode_count(c); i++) {
        json_episode(&j, c, &res[i]);
    }
    json_arr_close(&j);
    json_end(&j);
}

int campaign_write_outputs(const campaign_t *c, const campaign_result_t *res,
                           const campaign_report_info_t *info, char *err, size_t errlen)
{
    if (out_dir_create(info->out_dir) != 0) {
        snprintf(err, errlen, "%s: cannot create the output folder: %s", info->out_dir, strerror(errno));
        return -1;
    }
    if (c->sweep.on && campaign_sweep_write(c, res, info->out_dir, err, errlen) != 0) {
        return -1; /* first: campaign.html (campaign_page) shows the plot it makes */
    }
    static const char *const names[2] = { "campaign.csv", "campaign.json" };
    for (int k = 0; k < 2; k++) {
        char path[1100];
        snprintf(path, sizeof path, "%s/%s", info->out_dir, names[k]);
        FILE *fp = fopen(path, "w");
        if (!fp) {
            snprintf(err, errlen, "%s: %s", path, strerror(errno));
            return -1;
        }
        if (k == 0) {
            write_csv(c, res, fp);
        } else {
            write_json(c, res, info, fp);
        }
        if (fclose(fp) != 0) {
            snprintf(err, errlen, "%s: write failed: %s", path, strerror(errno));
            return -1;
        }
    }
    /* The page is a view of campaign.json, made where report.html is made: a page that could not be
     * made is said on stderr, the results stand. */
    (void)campaign_page_write(info->out_dir);
    return 0;
}

void campaign_print_table(const campaign_t *c, const campaign_result_t *res, FILE *fp)
{
    char react[160];
    fprintf(fp, "\n%-22s %8s %7s %9s %11s %9s %9s  %s\n", "class", "episodes", "unsafe", "detected",
            "latency_med", "lat_max", "rest_max", "reactions");
    for (size_t k = 0; k < c->n_cls; k++) {
        campaign_agg_t a;
        campaign_aggregate(c, res, k, SIZE_MAX, &a);
        fprintf(fp, "%-22s %8zu %7zu %9zu ", c->cls[k].name, a.episodes, a.unsafe, a.detected);
        if (isnan(a.latency_median_ms)) {
            fprintf(fp, "%11s %9s", "-", "-");
        } else {
            fprintf(fp, "%9.0fms %7.0fms", a.latency_median_ms, a.latency_max_ms);
        }
        if (isnan(a.rest_max_s)) {
            fprintf(fp, " %9s", "-");
        } else {
            fprintf(fp, " %8.3fs", a.rest_max_s);
        }
        fprintf(fp, "  %s\n", cobs_reaction_text(a.reactions, react, sizeof react));
    }
    bool any = false;
    for (size_t k = 0; k < c->n_cls; k++) {
        campaign_agg_t a;
        campaign_aggregate(c, res, k, SIZE_MAX, &a);
        if (a.frames_corrupted) {
            if (!any) {
                fprintf(fp, "\n%-26s %10s %12s %9s %10s %14s\n", "corruption class", "corrupted",
                        "crc_rejected", "crc_rate", "passed_crc", "other_rejected");
                any = true;
            }
            fprintf(fp, "%-26s %10llu %12llu %8.3f%% %10llu %14llu\n", c->cls[k].name,
                    (unsigned long long)a.frames_corrupted, (unsigned long long)a.rejected_crc,
                    100.0 * (double)a.rejected_crc / (double)a.frames_corrupted,
                    (unsigned long long)(a.frames_corrupted - a.rejected_crc),
                    (unsigned long long)(a.rejected - a.rejected_crc));
        }
    }
}
