/*
 * harness.c — harness_run from start to end (harness.h has the tick
 * sequence): the transport of the options (node_transport.h), set-up
 * (run_setup.c), the ticks (lockstep_loop.c), the result and the
 * expectations, summary.json (summary.c), the teardown, then the optional
 * plots and the expectation table on stdout.
 */
#include "harness.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "data_dir.h"
#include "harness_prof.h"
#include "run_state.h"

void harness_options_default(harness_options_t *o)
{
    memset(o, 0, sizeof(*o));
    o->report = true;
    o->io_log = true;
}

int harness_run_tool(char *const argv[])
{
    const pid_t pid = fork();
    if (pid < 0) {
        return -1;
    }
    if (pid == 0) {
        const int null_fd = open("/dev/null", O_WRONLY);
        if (null_fd >= 0) {
            dup2(null_fd, STDOUT_FILENO);
            close(null_fd);
        }
        execv(argv[0], argv);
        fprintf(stderr, "ade-sil: cannot run %s: %s\n", argv[0], strerror(errno));
        _exit(127);
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) {
            return -1;
        }
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* The Python tools of the data folder (data_dir.h): a source tree's .venv, or
 * an installed copy's venv or the system's python3. -B: an installed copy's
 * tools folder is not ours to write __pycache__ into. report.py exits 3 when
 * the Python packages it needs are missing (it says which). */
static void run_report(const run_t *r)
{
    data_dir_t dir;
    char py[DATA_DIR_MAX + 32], tool[DATA_DIR_MAX + 32];
    data_dir_find(&dir);
    data_dir_python(&dir, py, sizeof py);
    (void)data_dir_path(&dir, DATA_TOOLS, "report.py", tool, sizeof tool);
    if (access(py, X_OK) != 0 || access(tool, R_OK) != 0) {
        fprintf(stderr, "ade-sil: note: plots and report.html skipped (%s or %s missing; %s)\n", py, tool,
                dir.installed ? "see README, Installing" : "run 'make deps'");
        return;
    }
    char out_dir[PATH_MAX];
    snprintf(out_dir, sizeof out_dir, "%s", r->opt->out_dir);
    char *const argv[] = { py, "-B", tool, out_dir, NULL };
    const int rc = harness_run_tool(argv);
    if (rc == 3) {
        fprintf(stderr, "ade-sil: note: plots and report.html skipped for %s\n", r->opt->out_dir);
    } else if (rc != 0) {
        fprintf(stderr, "ade-sil: warning: %s failed for %s\n", tool, r->opt->out_dir);
    } else {
        /* report.html written */
    }
}

/* What the expectations need beyond the signals: bus load, ADE counters (zero when the ADEs run elsewhere). */
static void expect_context_fill(expect_context_t *ctx, double load, const node_transport_t *tp)
{
    memset(ctx, 0, sizeof *ctx);
    ctx->flight_bus_load_percent = load;
    for (int s = 0; s < 2; s++) {
        const ade_port_sil_t *p = node_transport_ade_port(tp, s);
        if (!p) {
            continue;
        }
        const cmd_counters_t *c = ade_counters(&p->ade);
        const uint32_t v[EXP_ADE_COUNTERS] = { c->crc,   c->counter_repeat, c->counter_jump, c->length,
                                               c->range, c->mode,           c->unknown_id,   c->timeout };
        for (int k = 0; k < EXP_ADE_COUNTERS; k++) {
            ctx->ade_counters[s][k] = (double)v[k];
        }
    }
}

/* Times, deadline misses, the ADEs' telemetry, the transport's timing and the bus loads into res. */
static void fill_result(const run_t *r, double wall0, harness_result_t *res)
{
    res->sim_s = (double)r->ticks * 1e-3;
    res->wall_s = harness_now_s() - wall0;
    res->rtf = res->wall_s > 0 ? res->sim_s / res->wall_s : 0.0;
    res->deadline_misses = r->deadline_misses;
    res->ade_tm[0] = r->tm.side[0];
    res->ade_tm[1] = r->tm.side[1];
    node_timing_t tm;
    node_transport_timing(r->tp, &tm);
    res->late_ticks = tm.late_ticks;
    res->worst_lag_us = tm.worst_lag_us;
    if (r->w.flight_bus) {
        res->flight_load_percent = sil_bus_load_percent(r->w.flight_bus, r->ticks * HARNESS_TICK_NS);
        res->io_load_percent = sil_bus_load_percent(r->w.io_bus, r->ticks * HARNESS_TICK_NS);
    }
    if (tm.wire_load) {
        res->flight_load_percent = tm.flight_load_percent;
        res->io_load_percent = tm.io_load_percent;
    }
}

/* Every expectation of the scenario; NULL when there is nothing to judge (no rows, run failed). */
static expect_result_t *eval_expectations(const run_t *r, harness_status_t status, harness_result_t *res)
{
    const scenario_t *sc = r->sc;
    if (!r->sig.n && status == HARNESS_ERROR) {
        return NULL;
    }
    expect_result_t *er = calloc(sc->expect.count + 1, sizeof(*er));
    expect_context_t ctx;
    expect_context_fill(&ctx, res->flight_load_percent, r->tp);
    for (size_t i = 0; er && i < sc->expect.count; i++) {
        expect_eval(&sc->expect.items[i], &r->sig, &ctx, &er[i]);
        res->expectations++;
        if (!er[i].pass) {
            res->failed++;
        }
    }
    return er;
}

static void print_expectations(const scenario_t *sc, const expect_result_t *er)
{
    for (size_t i = 0; er && i < sc->expect.count; i++) {
        const expect_t *e = &sc->expect.items[i];
        if (e->upper_bound || e->lower_bound) {
            printf("  %-4s %-44s %12.5g %-5s (%s %.5g)\n", er[i].pass ? "ok" : "FAIL", e->name, er[i].value,
                   expect_unit(e->kind), e->upper_bound ? "max" : "min", er[i].expected);
        } else {
            printf("  %-4s %-44s %12.5g %-5s (expected %.5g +- %.3g)\n", er[i].pass ? "ok" : "FAIL", e->name,
                   er[i].value, expect_unit(e->kind), er[i].expected, er[i].tolerance);
        }
    }
}

/* Set-up, the initial record and the ticks; *interrupted when *opt->stop ended them. */
static harness_status_t run_all(run_t *r, double wall0, bool *interrupted, harness_result_t *res, char *err,
                                size_t errlen)
{
    harness_status_t status = HARNESS_PASS;
    if (run_setup(r, err, errlen) != 0) {
        status = HARNESS_ERROR;
    }
    const uint64_t n_ticks = (uint64_t)llround(r->sc->duration_s * 1000.0);
    if (status == HARNESS_PASS) {
        run_record(r, 0.0);
    }
    harness_prof_begin();
    if (status == HARNESS_PASS) {
        status = run_ticks(r, n_ticks, wall0, interrupted, &res->plant_failed, err, errlen);
    }
    harness_prof_end();
    if (r->opt->progress) {
        fprintf(stderr, "\r%*s\r", 80, "");
    }
    return status;
}

harness_status_t harness_run(const scenario_t *sc, const harness_options_t *opt, harness_result_t *res,
                             char *err, size_t errlen)
{
    memset(res, 0, sizeof(*res));
    run_t *r = calloc(1, sizeof(*r));
    if (!r) {
        snprintf(err, errlen, "out of memory");
        return res->status = HARNESS_ERROR;
    }
    r->sc = sc;
    r->opt = opt;
    r->tp_ops = node_transport_select(opt->vcan, opt->pil);
    err[0] = '\0';
    const double wall0 = harness_now_s();
    bool interrupted = false;
    harness_status_t status = run_all(r, wall0, &interrupted, res, err, errlen);
    fill_result(r, wall0, res);
    expect_result_t *er = eval_expectations(r, status, res);
    if (status == HARNESS_PASS && interrupted) {
        status = HARNESS_INTERRUPTED;
    } else if (status == HARNESS_PASS && res->failed) {
        status = HARNESS_FAIL;
    }
    res->status = status;
    if (opt->out_dir && r->w.flight_bus) {
        write_summary(r, res, er, interrupted, err, opt->seed_given ? opt->seed : sc->seed);
    }
    const bool have_rows = r->sig.n > 0;
    run_teardown(r);
    if (opt->out_dir && opt->report && have_rows) {
        run_report(r);
    }
    if (!opt->quiet) {
        print_expectations(sc, er);
    }
    free(er);
    free(r);
    return status;
}
