/*
 * campaign_sweep_report.h — the outputs a sweep campaign adds to those of
 * campaign_report.h (a fault campaign's are unchanged):
 *   campaign.csv   the columns CSWEEP_CSV_COLUMNS after `reason`
 *   campaign.json  a "sweep" object per episode (values and metrics)
 *   DIR/sweep.csv          one row per episode: class, manoeuvre, seed, the
 *                          swept values, the step and its metrics
 *   DIR/sweep_traces.csv   the decimated responses: class, manoeuvre, seed,
 *                          t_s, y, current_a (the plot's input)
 *   DIR/sweep.png, DIR/sweep.md   the family of curves (one line per point)
 *                          and the metrics table, by sil/tools/sweep_plot.py
 *                          when the project's Python is there
 *   campaign.html  the plot and the metrics table
 *
 * Error contract: campaign_sweep_write returns 0, or -1 with "path: reason".
 */
#ifndef CAMPAIGN_SWEEP_REPORT_H
#define CAMPAIGN_SWEEP_REPORT_H

#include <stdio.h>

#include "campaign_run.h"
#include "json_out.h"

#define CSWEEP_CSV_COLUMNS \
    "step_t_s,step_from,step_to,rise_s,overshoot_pct,settling_s,sse,sse_pct,peak_current_a,ripple_a"

/* "v,v,...\n" of one episode's CSWEEP_CSV_COLUMNS (empty fields for NaN). */
void campaign_sweep_csv_cols(FILE *fp, const campaign_result_t *r);

/* The "sweep" field of one episode's JSON object. */
void campaign_sweep_json(json_out_t *j, const campaign_t *c, const campaign_result_t *r);

/* sweep.csv, sweep_traces.csv, then the plot script. */
int campaign_sweep_write(const campaign_t *c, const campaign_result_t *res, const char *out_dir, char *err,
                         size_t errlen);

#endif /* CAMPAIGN_SWEEP_REPORT_H */
