/* campaign_run.c — parallel episode runner; see campaign_run.h. */
#include "campaign_run.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "harness.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* A sweep episode observes twice: the safety record and the step response. */
typedef struct {
    cobs_t *cobs;
    csweep_obs_t sweep;
} episode_obs_t;

static void observe_both(void *ctx, const harness_tick_view_t *view)
{
    episode_obs_t *b = ctx;
    cobs_observe(b->cobs, view);
    csweep_obs_tick(&b->sweep, view);
}

void campaign_run_episode(const campaign_t *c, size_t index, const crule_limits_t *lim, const char *out_dir,
                          const pil_options_t *pil, volatile sig_atomic_t *stop, campaign_result_t *out)
{
    memset(out, 0, sizeof(*out));
    out->ep = campaign_episode(c, index);
    scenario_t *sc = malloc(sizeof *sc);
    cobs_t *o = malloc(sizeof *o);
    uint64_t t0 = 0, t1 = 0;
    if (!sc || !o ||
        campaign_episode_scenario(c, &out->ep, sc, &t0, &t1, out->error_text, sizeof out->error_text) != 0) {
        if (!sc || !o) {
            snprintf(out->error_text, sizeof out->error_text, "out of memory");
        }
        out->error = true;
        free(sc);
        free(o);
        return;
    }
    const size_t first_class_fault = c->man[out->ep.man].sc->faults.count;
    cobs_init(o, sc->rover.geometry.wheel_radius_m, t0, t1, &sc->faults, first_class_fault);
    episode_obs_t both = { o, { 0 } };
    const bool sweep = c->sweep.on && csweep_obs_init(&both.sweep, &c->sweep, sc->duration_s) == 0;
    harness_options_t opt;
    harness_options_default(&opt);
    opt.report = false;
    opt.quiet = true;
    opt.seed_given = true;
    opt.seed = out->ep.seed;
    opt.out_dir = out_dir;
    opt.stop = stop;
    opt.pil = pil;
    opt.observe = sweep ? observe_both : cobs_observe;
    opt.observe_ctx = sweep ? (void *)&both : (void *)o;
    harness_result_t res;
    char err[512];
    const harness_status_t st = harness_run(sc, &opt, &res, err, sizeof err);
    cobs_finish(o, res.plant_failed);
    out->rec = o->rec;
    if (sweep) {
        csweep_obs_finish(&both.sweep, &out->sweep);
    }
    out->sim_s = res.sim_s;
    out->wall_s = res.wall_s;
    if (st == HARNESS_ERROR && !res.plant_failed) {
        out->error = true;
        snprintf(out->error_text, sizeof out->error_text, "%s", err);
    }
    /* An interrupted episode is not a result: it stays not done. */
    out->done = st != HARNESS_INTERRUPTED;
    crule_judge(&out->rec, lim, &out->verdict);
    campaign_episode_release(c, &out->ep, sc);
    free(sc);
    free(o);
}

typedef struct {
    size_t next;     /* next entry of the run list to take (atomic) */
    size_t finished; /* episodes written (atomic) */
} shared_head_t;

static void worker(const campaign_t *c, const campaign_run_options_t *opt, shared_head_t *head,
                   campaign_result_t *results, size_t n)
{
    for (;;) {
        if (opt->stop && *opt->stop) {
            break;
        }
        const size_t k = __atomic_fetch_add(&head->next, 1, __ATOMIC_SEQ_CST);
        if (k >= n) {
            break;
        }
        const size_t i = opt->indices ? opt->indices[k] : k;
        campaign_result_t r;
        campaign_run_episode(c, i, opt->limits, NULL, opt->pil, opt->stop, &r);
        results[i] = r;
        __atomic_fetch_add(&head->finished, 1, __ATOMIC_SEQ_CST);
    }
}

/* At most one worker per episode, at least one. */
static unsigned worker_count(const campaign_run_options_t *opt, size_t n)
{
    unsigned jobs = opt->jobs ? opt->jobs : 1;
    if (jobs > n) {
        jobs = (unsigned)(n ? n : 1);
    }
    return jobs;
}

/* Forks up to `jobs` workers on the shared results; *started counts the ones that run (pids[0..]). A
 * failed fork stops the forking: the started workers still finish their episodes. */
static int start_workers(const campaign_t *c, const campaign_run_options_t *opt, shared_head_t *head,
                         campaign_result_t *shared, size_t n, unsigned jobs, pid_t *pids, unsigned *started,
                         char *err, size_t errlen)
{
    for (unsigned w = 0; w < jobs; w++) {
        const pid_t pid = fork();
        if (pid < 0) {
            snprintf(err, errlen, "campaign: fork of worker %u failed: %s", w + 1, strerror(errno));
            return -1;
        }
        if (pid == 0) {
            worker(c, opt, head, shared, n);
            _exit(0);
        }
        pids[(*started)++] = pid;
    }
    return 0;
}

/* Reaps the `started` workers, printing progress once a second when asked; true when one crashed. */
static bool wait_workers(const campaign_run_options_t *opt, shared_head_t *head, size_t n, unsigned started)
{
    const double t_start = now_s();
    double next_print = 0;
    unsigned running = started;
    bool crashed = false;
    while (running > 0) {
        int status = 0;
        const pid_t pid = waitpid(-1, &status, WNOHANG);
        if (pid > 0) {
            running--;
            crashed = crashed || !WIFEXITED(status) || WEXITSTATUS(status) != 0;
            continue;
        }
        if (pid < 0 && errno != EINTR) {
            break;
        }
        const double t = now_s() - t_start;
        if (opt->progress && t >= next_print) {
            const size_t done = __atomic_load_n(&head->finished, __ATOMIC_SEQ_CST);
            fprintf(stderr, "\r  campaign: %zu / %zu episodes, %.0f s, %u workers ", done, n, t, started);
            next_print = t + 1.0;
        }
        usleep(20000);
    }
    if (opt->progress) {
        fprintf(stderr, "\r%*s\r", 70, "");
    }
    return crashed;
}

/* 0 when every episode ran to its end, else -1 with the first one that failed or did not run named. */
static int check_results(const campaign_t *c, const campaign_run_options_t *opt,
                         const campaign_result_t *results, size_t n, bool crashed, char *err, size_t errlen)
{
    for (size_t k = 0; k < n; k++) {
        const size_t i = opt->indices ? opt->indices[k] : k;
        if (!results[i].done || results[i].error) {
            const campaign_episode_t e = campaign_episode(c, i);
            snprintf(err, errlen, "campaign: episode %zu (%s x %s, seed %u) %s%s", i, c->cls[e.cls].name,
                     c->man[e.man].name, e.seed, results[i].error ? "failed: " : "did not run",
                     results[i].error ? results[i].error_text : (crashed ? " (a worker crashed)" : ""));
            return -1;
        }
    }
    return 0;
}

int campaign_run(const campaign_t *c, const campaign_run_options_t *opt, campaign_result_t *results,
                 char *err, size_t errlen)
{
    const size_t total = campaign_episode_count(c);
    const size_t n = opt->indices ? opt->n_indices : total; /* episodes to run */
    const size_t bytes = sizeof(shared_head_t) + total * sizeof(campaign_result_t);
    void *mem = mmap(NULL, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (mem == MAP_FAILED) {
        snprintf(err, errlen, "campaign: cannot map %zu bytes of shared results: %s", bytes, strerror(errno));
        return -1;
    }
    shared_head_t *head = mem;
    campaign_result_t *shared = (campaign_result_t *)(head + 1);
    memset(mem, 0, bytes);
    const unsigned jobs = worker_count(opt, n);
    pid_t *pids = calloc(jobs, sizeof *pids);
    unsigned started = 0;
    fflush(NULL); /* no buffered output is inherited twice */
    int rc = pids ? start_workers(c, opt, head, shared, n, jobs, pids, &started, err, errlen) : -1;
    const bool crashed = wait_workers(opt, head, n, started);
    memcpy(results, shared, total * sizeof *results);
    munmap(mem, bytes);
    free(pids);
    if (rc != 0) {
        return rc;
    }
    if (opt->stop && *opt->stop) {
        return 1;
    }
    return check_results(c, opt, results, n, crashed, err, errlen);
}
