/*
 * campaign_run.h — runs the episodes of a campaign in parallel: `jobs` forked
 * worker processes take episode indices from a shared counter, run each as
 * one in-process harness_run with the episode observer (campaign_observe.h)
 * and no output files, judge it (campaign_rule.h) and write the result into
 * a shared array at the episode's index. The results are therefore the same,
 * in the same order, whatever the number of workers and their timing.
 *
 * Error contract: campaign_run returns 0 when every episode ran (safe or
 * not), -1 with one line in err when workers could not be started or an
 * episode could not be run (its error is in that result's `error`), 1 when
 * interrupted through *stop (finished episodes keep their results).
 */
#ifndef CAMPAIGN_RUN_H
#define CAMPAIGN_RUN_H

#include <signal.h>
#include <stdbool.h>
#include <stddef.h>

#include "campaign.h"
#include "campaign_observe.h"
#include "campaign_rule.h"
#include "campaign_sweep_observe.h"
#include "pil_options.h"

typedef struct {
    campaign_episode_t ep;
    bool done;
    bool error; /* the episode could not be set up (not a verdict) */
    char error_text[512];
    cobs_record_t rec;
    crule_verdict_t verdict;
    double sim_s, wall_s;
    csweep_result_t sweep; /* sweep campaigns: the step response (zero otherwise) */
} campaign_result_t;

typedef struct {
    unsigned jobs; /* >= 1 */
    bool progress; /* progress line on stderr */
    const crule_limits_t *limits;
    volatile sig_atomic_t *stop;
    const size_t *indices; /* the episodes to run (a shard, ascending); NULL: every episode */
    size_t n_indices;
    const pil_options_t
        *pil; /* --ade pil: each episode's ADEs on emulated boards (issue 15); NULL in-process */
} campaign_run_options_t;

/* results[campaign_episode_count(c)] is written (with indices: only those entries; the others are zeroed). */
int campaign_run(const campaign_t *c, const campaign_run_options_t *opt, campaign_result_t *results,
                 char *err, size_t errlen);

/* Runs one episode in this process; out_dir NULL: no files, else the harness's logs there; pil NULL:
 * the ADEs in-process, else on the PIL boards. */
void campaign_run_episode(const campaign_t *c, size_t index, const crule_limits_t *lim, const char *out_dir,
                          const pil_options_t *pil, volatile sig_atomic_t *stop, campaign_result_t *out);

#endif /* CAMPAIGN_RUN_H */
