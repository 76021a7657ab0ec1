/*
 * campaign_slurm.h — a campaign as a Slurm job array (`ade-sil campaign FILE
 * --slurm`, campaign_slurm_main.c): the two batch scripts, and which shards a
 * resubmission (--resume) still has to run. Slurm does the placement, the
 * retries and the accounting; this module only writes what sbatch reads.
 *
 * Layout under the campaign's output folder OUT (on a file system every node
 * of the cluster sees at the same path):
 *   OUT/slurm/array.sh     the job array: task K runs
 *                          `ade-sil campaign FILE --shard K/N --out OUT/shards/K`
 *   OUT/slurm/merge.sh     `ade-sil campaign merge OUT/shards/1 .. N --out OUT`,
 *                          submitted with --dependency=afterok on the array
 *   OUT/slurm/shard-K.log  task K's stdout and stderr (merge.log the merge's)
 *   OUT/shards/K/shard.txt the shard file of campaign_shard.h
 * The scripts call ade-sil by its absolute path and run in the folder the
 * campaign was submitted from (--chdir), so the campaign file is read as it
 * was given and the shard files name it as a local run would.
 *
 * A shard is complete when its shard.txt begins with the identity block this
 * campaign, this shard and this program would write (campaign_shard.h) and
 * ends with the line "status<TAB>complete"; anything else (no file, killed
 * before its status line, interrupted, failed, another campaign file, seed
 * set, shard count or version) is run again by --resume.
 *
 * Error contract: functions returning int give 0, or -1 with one line in err.
 */
#ifndef CAMPAIGN_SLURM_H
#define CAMPAIGN_SLURM_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "campaign.h"
#include "campaign_shard.h"

#define CAMPAIGN_SLURM_TASKS_DEFAULT 4u    /* --tasks when not given (at most the episodes) */
#define CAMPAIGN_SLURM_TASKS_MAX     1000u /* Slurm's default MaxArraySize is 1001 */
#define CAMPAIGN_SLURM_SPEC          8192u /* room for an --array list */

/* Everything the scripts hold. Paths are absolute except file, which is relative to cwd or absolute. */
typedef struct {
    const char *exe;       /* the ade-sil binary */
    const char *cwd;       /* where the tasks run (the submitting shell's folder) */
    const char *file;      /* the campaign file as given */
    const char *out;       /* the campaign's output folder */
    const char *only;      /* --only, or NULL for every class */
    const char *partition; /* --partition, or NULL for the cluster's default */
    const char *time;      /* --time, or NULL for the partition's default */
    const char *root;      /* ADE_SIL_ROOT to export to the tasks, or NULL */
    uint64_t seeds;        /* --seeds, or 0 for the file's count */
    unsigned jobs;         /* workers of each task, and the CPUs it asks for */
    uint32_t tasks;        /* N: shards, one array task each */
    const char *datadir;   /* ADE_SIL_DATADIR to export (an installed copy's data), or NULL */
} campaign_slurm_plan_t;

/* What `ade-sil campaign FILE --slurm ...` asked for (campaign_slurm_main.c). */
typedef struct {
    const char *file, *out, *only, *partition, *time; /* as given; only, partition, time may be NULL */
    uint64_t seeds;                                   /* 0: the file's count */
    unsigned jobs;                                    /* workers per task (--jobs, default 1) */
    uint32_t tasks;                                   /* --tasks, 0: the default */
    bool dry_run, resume;
} campaign_slurm_args_t;

/* Writes the scripts, then (unless dry_run) submits the array (only the incomplete shards with resume)
 * and the merge; prints the job ids and how to watch them. Exit status: 0, or 2 after one line. */
int campaign_slurm_main(const campaign_t *c, const campaign_slurm_args_t *a);

/* False when s cannot stand in an #SBATCH line or a shell word as written: empty, or holding white
 * space, a quote, a backslash, '%', '$' or a backquote. */
bool campaign_slurm_word_ok(const char *s);

/* Writes OUT/slurm/array.sh and OUT/slurm/merge.sh (creating the folders); -1 with the message. */
int campaign_slurm_write_scripts(const campaign_slurm_plan_t *p, char *err, size_t errlen);

/* True when dir/shard.txt is the complete shard described by id (and c). */
bool campaign_slurm_shard_complete(const char *dir, const campaign_t *c, const campaign_shard_id_t *id);

/* The shards 1..p->tasks not complete under p->out into ks (room for p->tasks), ascending; their count.
 * sha256 is the campaign file's digest. */
size_t campaign_slurm_pending(const campaign_slurm_plan_t *p, const campaign_t *c, const char *sha256,
                              uint32_t *ks);

/* ks[0..n) (ascending) as an sbatch --array list of ranges, e.g. "1-3,5,7-8"; -1 when it does not fit. */
int campaign_slurm_array_spec(const uint32_t *ks, size_t n, char *buf, size_t len);

#endif /* CAMPAIGN_SLURM_H */
