/*
 * campaign_sbatch.h — submitting a batch script to Slurm: runs
 * `sbatch --parsable ARGS...` (found on PATH) and reads the job id it prints.
 * Kept apart from the scripts (campaign_slurm.h) so that they can be written,
 * and tested, on a machine without Slurm.
 *
 * Error contract: campaign_sbatch returns 0 with the id, or -1 with one line
 * in err: sbatch not found, sbatch failing (its exit status and the last line
 * it printed, e.g. "sbatch: error: invalid partition specified: x"), or an
 * answer that is not a job id.
 */
#ifndef CAMPAIGN_SBATCH_H
#define CAMPAIGN_SBATCH_H

#include <stddef.h>
#include <stdint.h>

/* args: sbatch's options and the script, NULL-terminated (without "sbatch" and "--parsable"). */
int campaign_sbatch(const char *const *args, uint64_t *job_id, char *err, size_t errlen);

#endif /* CAMPAIGN_SBATCH_H */
