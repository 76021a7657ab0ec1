/* campaign_slurm_main.c — `ade-sil campaign FILE --slurm`: the plan from the command line, the scripts,
 * the submission of the job array and of the merge after it (campaign_slurm.h, campaign_sbatch.h). */
#include <inttypes.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "campaign_sbatch.h"
#include "campaign_sha256.h"
#include "campaign_slurm.h"
#include "out_dir.h"

/* The absolute paths a plan holds, resolved here once. */
typedef struct {
    char exe[PATH_MAX], cwd[PATH_MAX], out[PATH_MAX];
} slurm_paths_t;

/* 0 when value (if given) can stand as a word of an #SBATCH line; -1 after a message naming what. */
static int check_word(const char *what, const char *value)
{
    if (value && !campaign_slurm_word_ok(value)) {
        fprintf(stderr,
                "ade-sil: --slurm: %s '%s' holds white space, a quote, '%%', '$', '`' or a backslash\n", what,
                value);
        return -1;
    }
    return 0;
}

/* The absolute paths of the program, the current folder and the output folder (created); -1 after the
 * message. */
static int resolve_paths(const char *out, slurm_paths_t *ps)
{
    if (!realpath("/proc/self/exe", ps->exe) || !getcwd(ps->cwd, sizeof ps->cwd)) {
        fprintf(stderr, "ade-sil: --slurm: cannot find the program's path or the current folder\n");
        return -1;
    }
    if (out_dir_create(out) != 0 || !realpath(out, ps->out)) {
        fprintf(stderr, "ade-sil: --slurm: cannot create the output folder %s\n", out);
        return -1;
    }
    return check_word("the program's path", ps->exe) | check_word("the current folder", ps->cwd) |
           check_word("the output folder", ps->out);
}

/* The plan of a: paths in ps, the task count checked against the campaign; -1 after the message. */
static int make_plan(const campaign_t *c, const campaign_slurm_args_t *a, slurm_paths_t *ps,
                     campaign_slurm_plan_t *p)
{
    const size_t total = campaign_episode_count(c);
    uint32_t tasks = a->tasks ? a->tasks : CAMPAIGN_SLURM_TASKS_DEFAULT;
    if (!a->tasks && tasks > total) {
        tasks = (uint32_t)total;
    }
    if (tasks > total) {
        fprintf(stderr, "ade-sil: --tasks %" PRIu32 ": %s has %zu episodes, so at most %zu tasks\n", tasks,
                c->path, total, total);
        return -1;
    }
    if (check_word("--partition", a->partition) != 0 || check_word("--time", a->time) != 0 ||
        resolve_paths(a->out, ps) != 0) {
        return -1;
    }
    const char *root = getenv("ADE_SIL_ROOT");
    *p = (campaign_slurm_plan_t){ ps->exe, ps->cwd, a->file,  ps->out, a->only, a->partition,
                                  a->time, NULL,    a->seeds, a->jobs, tasks,   NULL };
    const char *datadir = getenv("ADE_SIL_DATADIR");
    if (root && *root) {
        p->root = root;
    }
    if (datadir && *datadir) {
        p->datadir = datadir;
    }
    return 0;
}

/* Submits the merge (after the array job, or alone when array is 0); its id, or 0 after the message. */
static uint64_t submit_merge(uint64_t array, const char *script)
{
    char dep[64], err[1400];
    snprintf(dep, sizeof dep, "--dependency=afterok:%" PRIu64, array);
    /* A failed or cancelled task can never satisfy afterok: Slurm then drops the merge, --resume
     * submits a new one. */
    const char *with_dep[] = { dep, "--kill-on-invalid-dep=yes", script, NULL };
    const char *alone[] = { script, NULL };
    uint64_t id = 0;
    if (campaign_sbatch(array ? with_dep : alone, &id, err, sizeof err) != 0) {
        fprintf(stderr, "ade-sil: --slurm: %s%s\n", err,
                array ? "; the array job runs without its merge (see ade-sil campaign merge)" : "");
        return 0;
    }
    return id;
}

/* Submits the array (shards spec, unless n_ks is 0) and the merge; prints what to watch. Exit status. */
static int submit(const campaign_slurm_plan_t *p, const char *spec, size_t n_ks)
{
    char array_sh[PATH_MAX + 32], merge_sh[PATH_MAX + 32], opt[CAMPAIGN_SLURM_SPEC + 16], err[1400];
    snprintf(array_sh, sizeof array_sh, "%s/slurm/array.sh", p->out);
    snprintf(merge_sh, sizeof merge_sh, "%s/slurm/merge.sh", p->out);
    snprintf(opt, sizeof opt, "--array=%s", spec);
    uint64_t array = 0;
    const char *args[] = { opt, array_sh, NULL };
    if (n_ks && campaign_sbatch(args, &array, err, sizeof err) != 0) {
        fprintf(stderr, "ade-sil: --slurm: %s\n", err);
        return 2;
    }
    const uint64_t merge = submit_merge(array, merge_sh);
    if (!merge) {
        return 2;
    }
    if (n_ks) {
        printf("slurm: array job %" PRIu64 " (shards %s of %" PRIu32 "), merge job %" PRIu64
               " (afterok:%" PRIu64 ")\n",
               array, spec, p->tasks, merge, array);
        printf("watch: squeue -j %" PRIu64 ",%" PRIu64 "   after the end: sacct -j %" PRIu64 ",%" PRIu64
               " (with accounting)\n",
               array, merge, array, merge);
    } else {
        printf("slurm: every shard of %" PRIu32 " complete; merge job %" PRIu64 "\n", p->tasks, merge);
        printf("watch: squeue -j %" PRIu64 "\n", merge);
    }
    printf("logs: %s/slurm/; outputs: %s/campaign.{csv,html,json} when job %" PRIu64 " has run.\n"
           "A task failed or cancelled: the same command with --resume runs only the missing shards.\n",
           p->out, p->out, merge);
    return 0;
}

/* The shards to run into ks (every one, or with --resume the incomplete ones) as an --array list in spec;
 * their count, or -1 after the message. */
static long shards_to_run(const campaign_t *c, const campaign_slurm_args_t *a, const campaign_slurm_plan_t *p,
                          uint32_t *ks, char *spec)
{
    char sha256[CAMPAIGN_SHA256_HEX], err[1400];
    if (campaign_sha256_file(a->file, sha256, err, sizeof err) != 0 ||
        campaign_slurm_write_scripts(p, err, sizeof err) != 0) {
        fprintf(stderr, "ade-sil: --slurm: %s\n", err);
        return -1;
    }
    size_t n_ks = p->tasks;
    if (a->resume) {
        n_ks = campaign_slurm_pending(p, c, sha256, ks);
    } else {
        for (uint32_t k = 1; k <= p->tasks; k++) {
            ks[k - 1u] = k;
        }
    }
    if (campaign_slurm_array_spec(ks, n_ks, spec, CAMPAIGN_SLURM_SPEC) != 0) {
        fprintf(stderr, "ade-sil: --slurm: the list of %zu shards to run is too long for --array\n", n_ks);
        return -1;
    }
    return (long)n_ks;
}

/* The scripts, then the submission or (--dry-run) what it would be; the exit status. */
static int run_plan(const campaign_t *c, const campaign_slurm_args_t *a, const campaign_slurm_plan_t *p)
{
    uint32_t *ks = calloc(p->tasks, sizeof *ks);
    char *spec = malloc(CAMPAIGN_SLURM_SPEC);
    const long n_ks = ks && spec ? shards_to_run(c, a, p, ks, spec) : -1;
    int code = 2;
    if (!ks || !spec) {
        fprintf(stderr, "ade-sil: out of memory\n");
    } else if (n_ks >= 0) {
        printf("%s: %zu episodes in %" PRIu32 " shards; scripts %s/slurm/array.sh and merge.sh\n", c->path,
               campaign_episode_count(c), p->tasks, p->out);
        if (a->dry_run) {
            printf("dry run: would submit sbatch --array=%s %s/slurm/array.sh, then\n"
                   "         sbatch --dependency=afterok:<array job> %s/slurm/merge.sh\n",
                   n_ks ? spec : "(none: every shard complete)", p->out, p->out);
            code = 0;
        } else {
            code = submit(p, spec, (size_t)n_ks);
        }
    }
    free(spec);
    free(ks);
    return code;
}

int campaign_slurm_main(const campaign_t *c, const campaign_slurm_args_t *a)
{
    slurm_paths_t *ps = calloc(1, sizeof *ps);
    campaign_slurm_plan_t p;
    int code = 2;
    if (!ps) {
        fprintf(stderr, "ade-sil: out of memory\n");
    } else if (make_plan(c, a, ps, &p) == 0) {
        code = run_plan(c, a, &p);
    }
    free(ps);
    return code;
}
