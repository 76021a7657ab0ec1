/* campaign_main.c — `ade-sil campaign`: options, load, run, outputs, exit status (campaign_main.h).
 * Options are read with getopt_long under the conventions of hostlib/cli/cli_opt.h. */
#include "campaign_main.h"

#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "campaign.h"
#include "campaign_report.h"
#include "campaign_run.h"
#include "campaign_sha256.h"
#include "campaign_shard.h"
#include "campaign_slurm.h"
#include "cli_num.h"
#include "cli_opt.h"

static volatile sig_atomic_t g_campaign_stop;

static void on_signal(int sig)
{
    (void)sig;
    g_campaign_stop = 1;
}

void campaign_usage(FILE *fp)
{
    fputs("usage: ade-sil campaign <campaign.yaml> [--jobs N] [--out DIR] [--seeds N]\n"
          "                        [--only CLASS,...] [--shard K/N] [--keep-unsafe] [--help]\n"
          "                        [--ade pil [--qemu PATH] [--pil-image ELF] [--pil-timeout-ms N]]\n"
          "       ade-sil campaign <campaign.yaml> --slurm [--tasks N] [--partition P] [--time T]\n"
          "                        [--jobs N] [--out DIR] [--seeds N] [--only CLASS,...]\n"
          "                        [--dry-run] [--resume]\n"
          "       ade-sil campaign merge DIR... [--out DIR]   (see ade-sil campaign merge --help)\n"
          "\n"
          "Runs every episode of a fault campaign (fault classes x manoeuvres x seeds,\n"
          "sil/campaigns/README.md) in parallel, each one in-process without logs, judges\n"
          "each against the safety rule and writes DIR/campaign.csv, campaign.html and\n"
          "campaign.json (default DIR out/campaign), then a per-class table on stdout.\n"
          "  --jobs N       worker processes (default: the online CPUs)\n"
          "  --out DIR      output folder (created if missing)\n"
          "  --seeds N      run seeds first_seed .. first_seed+N-1 instead of the file's count\n"
          "  --only A,B     only the named classes (in file order)\n"
          "  --shard K/N    run only shard K of N (1 <= K <= N <= episodes): the episodes whose\n"
          "                 index i has i % N == K-1; writes DIR/shard.txt (identity and every\n"
          "                 episode's record) instead of the reports, for ade-sil campaign merge\n"
          "  --keep-unsafe  re-run each unsafe episode with full logs into\n"
          "                 DIR/unsafe/<class>-<manoeuvre>-<seed>/\n"
          "  --ade pil      each episode's ADEs as the Cortex-M4F image on emulated boards (two\n"
          "                 QEMUs per worker; see ade-sil run --help); the CSV is the in-process one\n"
          "  --slurm        run it on a Slurm cluster instead: writes DIR/slurm/array.sh (a job\n"
          "                 array, task K runs --shard K/N into DIR/shards/K) and DIR/slurm/merge.sh\n"
          "                 (ade-sil campaign merge into DIR), submits both with sbatch, the merge\n"
          "                 with --dependency=afterok on the array, and prints the job ids.\n"
          "                 DIR must be on a file system every node sees at the same path.\n"
          "  --tasks N      array tasks = shards (default 4, at most the episodes)\n"
          "  --partition P  --time T   passed to sbatch (default: the cluster's)\n"
          "                 (--jobs N: workers and CPUs of each task, default 1)\n"
          "  --dry-run      only write the scripts\n"
          "  --resume       submit only the shards whose DIR/shards/K/shard.txt is missing or\n"
          "                 incomplete, and a new merge\n"
          "Exit status: 0 every episode safe; 1 an episode unsafe; 2 bad usage, a bad\n"
          "campaign file (file:line:column) or an episode that could not run; 130\n"
          "interrupted. The CSV is the same whatever --jobs. With --slurm: 0 scripts written\n"
          "and (unless --dry-run) submitted, 2 bad usage or sbatch missing or failing.\n",
          fp);
}

/* What the command line asked for. */
typedef struct {
    const char *file;
    const char *out;
    const char *only; /* --only, or NULL for every class */
    uint64_t jobs;    /* 0: the online CPUs */
    uint64_t seeds;   /* 0: the file's count */
    bool keep;        /* --keep-unsafe */
    uint32_t k, n;    /* --shard K/N; n == 0: the whole campaign */
    bool slurm;       /* --slurm: the rest of the campaign_slurm_args_t below */
    bool jobs_given;
    campaign_slurm_args_t sl;
    bool sl_only;       /* an option that only --slurm takes was given */
    pil_options_t popt; /* --ade pil (issue 15) */
    bool ade_pil;
    bool pil_given; /* a --qemu, --pil-image or --pil-timeout-ms was given */
} campaign_args_t;

enum {
    O_JOBS = 256,
    O_SEEDS,
    O_OUT,
    O_ONLY,
    O_KEEP_UNSAFE,
    O_SHARD,
    O_SLURM,
    O_TASKS,
    O_PARTITION,
    O_TIME,
    O_DRY_RUN,
    O_RESUME,
    O_ADE,
    O_QEMU,
    O_PIL_IMAGE,
    O_PIL_TIMEOUT
};

static const struct option CAMPAIGN_OPTS[] = {
    { "jobs", required_argument, NULL, O_JOBS },
    { "seeds", required_argument, NULL, O_SEEDS },
    { "out", required_argument, NULL, O_OUT },
    { "only", required_argument, NULL, O_ONLY },
    { "keep-unsafe", no_argument, NULL, O_KEEP_UNSAFE },
    { "shard", required_argument, NULL, O_SHARD },
    { "slurm", no_argument, NULL, O_SLURM },
    { "tasks", required_argument, NULL, O_TASKS },
    { "partition", required_argument, NULL, O_PARTITION },
    { "time", required_argument, NULL, O_TIME },
    { "dry-run", no_argument, NULL, O_DRY_RUN },
    { "resume", no_argument, NULL, O_RESUME },
    { "ade", required_argument, NULL, O_ADE },
    { "qemu", required_argument, NULL, O_QEMU },
    { "pil-image", required_argument, NULL, O_PIL_IMAGE },
    { "pil-timeout-ms", required_argument, NULL, O_PIL_TIMEOUT },
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 },
};

/* --shard K/N into a; 0, or -1 after the message. */
static int take_shard(campaign_args_t *a, const char *arg)
{
    char err[256];
    if (campaign_shard_parse(arg, &a->k, &a->n, err, sizeof err) != 0) {
        fprintf(stderr, "ade-sil: %s\n", err);
        return -1;
    }
    return 0;
}

/* An option only --slurm takes into a; 0, or -1 after the one-line message. */
static int take_slurm_option(campaign_args_t *a, int c, const char *arg)
{
    uint64_t tasks = 0;
    a->sl_only = true;
    switch (c) {
    case O_TASKS:
        if (cli_num_u64("ade-sil", "--tasks", arg, 1, CAMPAIGN_SLURM_TASKS_MAX, &tasks) != 0) {
            return -1;
        }
        a->sl.tasks = (uint32_t)tasks;
        return 0;
    case O_PARTITION:
        a->sl.partition = arg;
        return 0;
    case O_TIME:
        a->sl.time = arg;
        return 0;
    case O_DRY_RUN:
        a->sl.dry_run = true;
        return 0;
    case O_RESUME:
    default: /* the caller gives only the options above */
        a->sl.resume = true;
        return 0;
    }
}

/* One option or operand into ctx (a campaign_args_t); 0, or -1 after the one-line message. */
static int take_option(void *ctx, int c, const char *arg)
{
    campaign_args_t *a = ctx;
    if (c >= O_TASKS && c <= O_RESUME) {
        return take_slurm_option(a, c, arg);
    }
    if (c >= O_ADE && c <= O_PIL_TIMEOUT) {
        return pil_options_take(c - O_ADE, arg, &a->ade_pil, &a->pil_given, &a->popt);
    }
    switch (c) {
    case O_JOBS:
        a->jobs_given = true;
        return cli_num_u64("ade-sil", "--jobs", arg, 1, 256, &a->jobs);
    case O_SLURM:
        a->slurm = true;
        return 0;
    case O_SEEDS:
        return cli_num_u64("ade-sil", "--seeds", arg, 1, 10000, &a->seeds);
    case O_OUT:
        a->out = arg;
        return 0;
    case O_ONLY:
        a->only = arg;
        return 0;
    case O_KEEP_UNSAFE:
        a->keep = true;
        return 0;
    case O_SHARD:
        return take_shard(a, arg);
    case CLI_OPT_ARG:
        if (a->file) {
            fprintf(stderr,
                    "ade-sil: campaign takes exactly one campaign file (try ade-sil campaign --help)\n");
            return -1;
        }
        a->file = arg;
        return 0;
    default: /* not an option of CAMPAIGN_OPTS: getopt_long returns none other */
        return -1;
    }
}

/* --slurm with what it runs in every task; -1 after the message for a mix that cannot be. */
static int check_slurm_args(campaign_args_t *a)
{
    if (a->sl_only && !a->slurm) {
        fprintf(stderr, "ade-sil: --tasks, --partition, --time, --dry-run and --resume go with --slurm\n");
        return -1;
    }
    if (a->pil_given && !a->ade_pil) {
        fprintf(stderr, "ade-sil: --qemu, --pil-image and --pil-timeout-ms need --ade pil\n");
        return -1;
    }
    if (a->slurm && a->ade_pil) {
        fprintf(stderr, "ade-sil: --ade pil runs the boards here: not with --slurm\n");
        return -1;
    }
    if (a->slurm && (a->n || a->keep)) {
        fprintf(stderr,
                "ade-sil: --slurm makes the shards itself and takes neither --shard nor --keep-unsafe\n");
        return -1;
    }
    a->sl.file = a->file;
    a->sl.out = a->out;
    a->sl.only = a->only;
    a->sl.seeds = a->seeds;
    a->sl.jobs = a->jobs_given ? (unsigned)a->jobs : 1u;
    return 0;
}

/* argv[0] is "campaign". 0 ready to run, 1 --help printed, -1 bad usage (message printed). */
static int parse_campaign_args(int argc, char **argv, campaign_args_t *a)
{
    memset(a, 0, sizeof *a);
    a->out = "out/campaign";
    a->popt.icount_shift = PIL_ICOUNT_SHIFT_DEFAULT;
    a->popt.ade_state = true; /* the episode observer reads the ADEs' state (campaign_observe.c) */
    const cli_scan_t sc = cli_opt_scan(argc, argv, "h", CAMPAIGN_OPTS, "ade-sil: campaign",
                                       "ade-sil campaign --help", take_option, a);
    if (sc == CLI_SCAN_HELP) {
        campaign_usage(stdout);
        return 1;
    }
    if (sc != CLI_SCAN_OK) {
        return -1;
    }
    if (!a->file) {
        fprintf(stderr, "ade-sil: campaign needs a campaign file (try ade-sil campaign --help)\n");
        return -1;
    }
    if (check_slurm_args(a) != 0) {
        return -1;
    }
    if (a->jobs == 0) {
        const long cpus = sysconf(_SC_NPROCESSORS_ONLN);
        a->jobs = cpus > 0 ? (uint64_t)cpus : 1;
    }
    return 0;
}

/* Keeps only the classes named in list (comma-separated); -1 with a message for an unknown name. */
static int select_classes(campaign_t *c, const char *list)
{
    bool keep[CAMPAIGN_CLASSES_MAX] = { false };
    char buf[2048];
    snprintf(buf, sizeof buf, "%s", list);
    for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        size_t k = 0;
        while (k < c->n_cls && strcmp(c->cls[k].name, tok) != 0) {
            k++;
        }
        if (k == c->n_cls) {
            fprintf(stderr, "ade-sil: --only: %s has no class '%s'\n", c->path, tok);
            return -1;
        }
        keep[k] = true;
    }
    size_t n = 0;
    for (size_t k = 0; k < c->n_cls; k++) {
        if (keep[k]) {
            c->cls[n++] = c->cls[k];
        } else {
            fi_list_free(&c->cls[k].faults);
        }
    }
    c->n_cls = n;
    return 0;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void keep_unsafe(const campaign_t *c, const campaign_result_t *res, const char *out,
                        const crule_limits_t *lim, const pil_options_t *pil)
{
    for (size_t i = 0; i < campaign_episode_count(c) && !g_campaign_stop; i++) {
        if (!res[i].done || res[i].verdict.safe) { /* not run here (another shard's) or safe */
            continue;
        }
        char dir[1400];
        snprintf(dir, sizeof dir, "%s/unsafe/%s-%s-%u", out, c->cls[res[i].ep.cls].name,
                 c->man[res[i].ep.man].name, res[i].ep.seed);
        campaign_result_t again;
        campaign_run_episode(c, i, lim, dir, pil, &g_campaign_stop, &again);
        fprintf(stderr, "ade-sil: unsafe episode logged in %s\n", dir);
    }
}

/* The campaign file with --seeds and --only applied; NULL after the message. */
static campaign_t *load_campaign(const campaign_args_t *a)
{
    campaign_t *c = calloc(1, sizeof *c);
    char err[1024];
    if (!c) {
        fprintf(stderr, "ade-sil: out of memory\n");
        return NULL;
    }
    if (campaign_load(a->file, c, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        free(c);
        return NULL;
    }
    if (a->seeds) {
        c->seeds = (uint32_t)a->seeds;
    }
    if (a->only && select_classes(c, a->only) != 0) {
        campaign_free(c);
        free(c);
        return NULL;
    }
    return c;
}

/* After a complete run: the outputs, the table, the unsafe re-runs; the exit status. */
static int report(const campaign_t *c, const campaign_result_t *res, const campaign_args_t *a, double wall,
                  const crule_limits_t *lim)
{
    char err[1024];
    const campaign_report_info_t info = { a->out, (unsigned)a->jobs, wall, lim };
    if (campaign_write_outputs(c, res, &info, err, sizeof err) != 0) {
        fprintf(stderr, "ade-sil: %s\n", err);
        return 2;
    }
    const size_t n = campaign_episode_count(c);
    size_t unsafe = 0;
    for (size_t i = 0; i < n; i++) {
        unsafe += res[i].verdict.safe ? 0 : 1;
    }
    campaign_print_table(c, res, stdout);
    printf("\n%s: %zu episodes, %zu unsafe, %.1f s wall on %lu workers; %s/campaign.{csv,html,json}\n",
           c->path, n, unsafe, wall, (unsigned long)a->jobs, a->out);
    if (a->keep && unsafe) {
        keep_unsafe(c, res, a->out, lim, a->ade_pil ? &a->popt : NULL);
    }
    return unsafe ? 1 : 0;
}

/* A --shard run: its episodes and its shard file, open from the start of the run. */
typedef struct {
    size_t *idx; /* the shard's episode indices; NULL for the whole campaign */
    size_t n_idx;
    FILE *fp;
    campaign_shard_id_t id;
} shard_run_t;

/* Plans shard a->k of a->n and writes the identity block; 0, or -1 after the message. */
static int shard_start(const campaign_t *c, const campaign_args_t *a, shard_run_t *s)
{
    char err[1200];
    const size_t total = campaign_episode_count(c);
    memset(s, 0, sizeof *s);
    if (a->n > total) {
        fprintf(stderr, "ade-sil: --shard %u/%u: %s has %zu episodes, so N can be at most %zu\n", a->k, a->n,
                c->path, total, total);
        return -1;
    }
    s->idx = calloc(total / a->n + 1u, sizeof *s->idx);
    if (!s->idx || campaign_sha256_file(a->file, s->id.sha256, err, sizeof err) != 0) {
        fprintf(stderr, "ade-sil: %s\n", s->idx ? err : "out of memory");
        return -1;
    }
    s->n_idx = campaign_shard_indices(total, a->k, a->n, s->idx);
    char sha256[CAMPAIGN_SHA256_HEX];
    memcpy(sha256, s->id.sha256, sizeof sha256);
    campaign_shard_id_make(&s->id, sha256, a->only, a->k, a->n);
    s->id.jobs = (unsigned)a->jobs;
    s->fp = campaign_shard_begin(a->out, c, &s->id, err, sizeof err);
    if (!s->fp) {
        fprintf(stderr, "ade-sil: %s\n", err);
        return -1;
    }
    return 0;
}

/* After a shard's run (rc of campaign_run, its err): the rest of the shard file, the summary line, the
 * unsafe re-runs; the exit status. */
static int shard_finish(const campaign_t *c, const campaign_result_t *res, const campaign_args_t *a,
                        shard_run_t *s, int rc, const char *run_err, const crule_limits_t *lim)
{
    char status[1100], err[1200];
    snprintf(status, sizeof status, "%s%s",
             rc == 0   ? "complete"
             : rc == 1 ? "interrupted"
                       : "failed: ",
             rc == 0 || rc == 1 ? "" : run_err);
    if (campaign_shard_end(s->fp, &s->id, res, s->idx, s->n_idx, status, err, sizeof err) != 0) {
        fprintf(stderr, "ade-sil: %s/%s\n", a->out, err);
        return 2;
    }
    if (rc != 0) {
        fprintf(stderr, "ade-sil: %s; %s/%s marks the shard %s\n", rc == 1 ? "campaign interrupted" : run_err,
                a->out, CAMPAIGN_SHARD_FILE, rc == 1 ? "interrupted" : "failed");
        return rc == 1 ? 130 : 2;
    }
    size_t unsafe = 0;
    for (size_t j = 0; j < s->n_idx; j++) {
        unsafe += res[s->idx[j]].verdict.safe ? 0 : 1;
    }
    printf("%s: shard %u/%u: %zu of %zu episodes, %zu unsafe, %.1f s wall on %u workers; %s/%s\n", c->path,
           s->id.k, s->id.n, s->n_idx, campaign_episode_count(c), unsafe, s->id.wall_s, s->id.jobs, a->out,
           CAMPAIGN_SHARD_FILE);
    if (a->keep && unsafe) {
        keep_unsafe(c, res, a->out, lim, a->ade_pil ? &a->popt : NULL);
    }
    return unsafe ? 1 : 0;
}

/* After a whole-campaign run: the outputs and table, or why there are none; the exit status. */
static int single_finish(const campaign_t *c, const campaign_result_t *res, const campaign_args_t *a, int rc,
                         const char *run_err, double wall, const crule_limits_t *lim)
{
    if (rc == 1) {
        fprintf(stderr, "ade-sil: campaign interrupted; no outputs written\n");
        return 130;
    }
    if (rc != 0) {
        fprintf(stderr, "ade-sil: %s\n", run_err);
        return 2;
    }
    return report(c, res, a, wall, lim);
}

/* Runs the campaign (or the shard) and writes what it gives; the exit status. */
static int run_campaign(const campaign_t *c, const campaign_args_t *a, campaign_result_t *res)
{
    shard_run_t s = { 0 };
    if (a->n && shard_start(c, a, &s) != 0) {
        free(s.idx);
        return 2;
    }
    crule_limits_t lim;
    crule_limits_default(&lim);
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    fprintf(stderr,
            "ade-sil: campaign %s: %zu episodes (%zu classes x %zu manoeuvres x %u seeds) on %lu workers\n",
            c->name, campaign_episode_count(c), c->n_cls, c->n_man, c->seeds, (unsigned long)a->jobs);
    if (a->n) {
        fprintf(stderr, "ade-sil: shard %u/%u: %zu of them\n", a->k, a->n, s.n_idx);
    }
    const campaign_run_options_t ro = {
        (unsigned)a->jobs, isatty(STDERR_FILENO) != 0,  &lim, &g_campaign_stop, s.idx,
        s.n_idx,           a->ade_pil ? &a->popt : NULL
    };
    char err[1024] = "";
    const double t0 = now_s();
    const int rc = campaign_run(c, &ro, res, err, sizeof err);
    const double wall = now_s() - t0;
    s.id.wall_s = wall;
    const int code =
        a->n ? shard_finish(c, res, a, &s, rc, err, &lim) : single_finish(c, res, a, rc, err, wall, &lim);
    free(s.idx);
    return code;
}

int campaign_main(int argc, char **argv)
{
    if (argc >= 2 && !strcmp(argv[1], "merge")) {
        return campaign_merge_main(argc - 1, argv + 1);
    }
    campaign_args_t a;
    const int p = parse_campaign_args(argc, argv, &a);
    if (p != 0) {
        return p > 0 ? 0 : 2;
    }
    campaign_t *c = load_campaign(&a);
    if (!c) {
        return 2;
    }
    if (a.slurm) {
        const int sl = campaign_slurm_main(c, &a.sl);
        campaign_free(c);
        free(c);
        return sl;
    }
    campaign_result_t *res = calloc(campaign_episode_count(c), sizeof *res);
    int code = 2;
    if (!res) {
        fprintf(stderr, "ade-sil: out of memory\n");
    } else {
        code = run_campaign(c, &a, res);
    }
    free(res);
    campaign_free(c);
    free(c);
    return code;
}
