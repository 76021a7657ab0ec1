/*
 * campaign_report.h — the outputs of a campaign: DIR/campaign.csv (one row per
 * episode, in episode order, no wall-clock column, so the same campaign gives
 * a byte-identical file whatever --jobs), DIR/campaign.json (rule, limits,
 * aggregates, corruption statistics, every episode, wall time) and
 * DIR/campaign.html, rendered from campaign.json by the Python report tooling
 * (campaign_page.h: plots first, the rule, the aggregates, the corruption
 * table and every episode, long tables folded), plus the per-class table on
 * stdout.
 *
 * Aggregates (campaign_aggregate): per class x manoeuvre and per class over
 * all manoeuvres: episodes, unsafe, detected, median and largest detection
 * latency (detection time - fault start), reactions seen, largest wheel stop
 * excess, body travel, drive current after a stop, frames faulted, frames
 * corrupted and ADE rejections.
 *
 * Error contract: campaign_write_outputs returns 0, or -1 with one line
 * "path: reason" in err (folder or file not writable).
 */
#ifndef CAMPAIGN_REPORT_H
#define CAMPAIGN_REPORT_H

#include <stdio.h>

#include "campaign_run.h"

typedef struct {
    size_t episodes, unsafe, detected;
    double latency_median_ms, latency_max_ms; /* NaN when nothing was detected */
    unsigned reactions;                       /* OR of cobs_reaction_bits_t */
    double wheel_excess_max_m, body_travel_max_m, current_after_stop_max_a;
    double rest_max_s; /* largest fault start -> rest time of a rover stop; NaN none */
    uint64_t frames_faulted, frames_corrupted, rejected, rejected_crc;
} campaign_agg_t;

/* Aggregates the results of class cls and manoeuvre man (man = SIZE_MAX: every manoeuvre). */
void campaign_aggregate(const campaign_t *c, const campaign_result_t *res, size_t cls, size_t man,
                        campaign_agg_t *out);

typedef struct {
    const char *out_dir;
    unsigned jobs;
    double wall_s;
    const crule_limits_t *limits;
} campaign_report_info_t;

int campaign_write_outputs(const campaign_t *c, const campaign_result_t *res,
                           const campaign_report_info_t *info, char *err, size_t errlen);

/* The per-class table (episodes, unsafe, detected, latency, reactions) on fp. */
void campaign_print_table(const campaign_t *c, const campaign_result_t *res, FILE *fp);

#endif /* CAMPAIGN_REPORT_H */
