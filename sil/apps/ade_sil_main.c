/* ade_sil_main.c — the `ade-sil` command: run one scenario or a suite
 * (`ade-sil campaign` is sil/campaign/campaign_main.c). Options are read with
 * getopt_long under the conventions of hostlib/cli/cli_opt.h. */
#include <dirent.h>
#include <errno.h>
#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "campaign_main.h"
#include "cli_num.h"
#include "cli_opt.h"
#include "data_dir.h"
#include "export_main.h"
#include "harness.h"
#include "soil_bed_run.h"
#include "soil_main.h"

static volatile sig_atomic_t g_stop;

static void on_signal(int sig)
{
    (void)sig;
    g_stop = 1;
}

static void usage(FILE *fp)
{
    fputs("usage: ade-sil run <scenario.yaml> [--out DIR] [--seed N] [--no-report] [--quiet] [--io-log]\n"
          "                   [--slow-us N] [--duration-s S] [--bus sim|vcan [--flight IF] [--io IF]\n"
          "                   [--external-ade] [--ade-fw PATH] [--realtime] [--motor-timeout-ms N]\n"
          "                   [--external-obc]] [--ade host|pil]\n"
          "       ade-sil suite <dir | scenario.yaml ...> [--out DIR] [--no-report] [--io-log]\n"
          "       ade-sil campaign <campaign.yaml> [--jobs N] [--out DIR] [--seeds N] [--only CLASS,...]\n"
          "                        [--keep-unsafe]   (see ade-sil campaign --help)\n"
          "       ade-sil soil wheel --radius-m R --width-m B --load-n W --slip S (--soil NAME | soil "
          "numbers)\n"
          "                          (see ade-sil soil --help)\n"
          "       ade-sil export <run dir> --mf4 | --blf | --mcap [--out FILE]\n"
          "                          (see ade-sil export --help)\n"
          "       ade-sil --help | --version\n"
          "\n"
          "Runs the ADE firmware (two instances), the OBC emulator and the ODE rover plant\n"
          "in deterministic lockstep over two simulated CAN buses, and checks the\n"
          "scenario's expectations.\n"
          "\n"
          "run      one scenario. Outputs go to DIR (default out/<scenario name>):\n"
          "         flight.log (candump -l), signals.csv, obc_events.csv,\n"
          "         summary.json, PNG plots and report.html.\n"
          "           --io-log      also io.log (candump -l), the harness's own CAN FD I/O bus:\n"
          "                         about ten times the size of flight.log, so not by default\n"
          "           --out DIR     output folder (created if missing)\n"
          "           --seed N      sensor-noise seed (overrides the scenario's)\n"
          "           --no-report   skip the plots and report.html (Python tools)\n"
          "           --quiet       no expectation table on stdout\n"
          "           --slow-us N   sleep N microseconds per 1 ms tick (results must not change)\n"
          "           --duration-s S  run S seconds instead of the scenario's duration_s (the\n"
          "                         expectations are then evaluated on the shorter run)\n"
          "           --bus vcan    run the two ADEs as ade-fw processes over SocketCAN (default\n"
          "                         --bus sim: in-process). The harness mirrors both buses in\n"
          "                         its bus model, so the logs equal the in-process run's.\n"
          "           --ade pil     each ADE as the Cortex-M4F image (make pil) on an emulated\n"
          "                         board (qemu-system-arm), on the bus models; --qemu PATH,\n"
          "                         --pil-image ELF, --pil-timeout-ms N (default 2000)\n"
          "           --flight IF   flight-bus interface (default vcan0)\n"
          "           --io IF       SIL I/O-bus interface, CAN FD (default vcan1)\n"
          "           --external-ade  use ade-fw --lockstep processes already running on IF\n"
          "           --ade-fw PATH the ade-fw to spawn (default: next to ade-sil)\n"
          "           --realtime    step the plant at wall-clock speed (1 tick per ms)\n"
          "           --motor-timeout-ms N  wait this long for an ADE's MOTOR frame before\n"
          "                         counting a deadline miss (default 2000; with --external-obc:\n"
          "                         the age of the latest MOTOR frame at which that side's\n"
          "                         bridges are switched off, default 100)\n"
          "           --external-obc  with --realtime and --external-ade: the harness is only the\n"
          "                         rover (hardware-in-the-loop style). Every wall-clock ms it sends\n"
          "                         SENSORS_L/R on IF (io), steps the plant with the latest MOTOR\n"
          "                         frame of each side and logs every frame of both interfaces\n"
          "                         with kernel timestamps. Start two 'ade-fw --realtime' first,\n"
          "                         then this, then 'obc-emu --can IF --scenario <scenario.yaml>'\n"
          "                         when it prints its first tick. The summary reports each ADE's\n"
          "                         overruns and worst step (ADE_STATUS) and the late ticks.\n"
          "suite    every *.yaml of a folder, or the files given; one folder per run under\n"
          "         DIR (default out/suite), then a table of all runs.\n"
          "\n"
          "A progress line (simulated time, real-time factor) is shown on a terminal.\n"
          "Exit status: 0 every expectation held; 1 an expectation failed; 2 bad usage,\n"
          "bad scenario or a run that could not complete; 130 interrupted (outputs are\n"
          "complete up to that point). Scenario errors name file:line:column.\n"
          "Rover files, soils and the report tools come from the data folder that\n"
          "--version names: $ADE_SIL_DATADIR (an installed layout), else $ADE_SIL_ROOT\n"
          "(a source tree), else <prefix>/share/ade-sil of an installed copy, else the\n"
          "checkout the program was built in.\n",
          fp);
}

static const char *stem_of(const char *path, char *buf, size_t len)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    snprintf(buf, len, "%s", base);
    char *dot = strrchr(buf, '.');
    if (dot) {
        *dot = '\0';
    }
    return buf;
}

static int exit_code(harness_status_t st)
{
    switch (st) {
    case HARNESS_PASS:
        return 0;
    case HARNESS_FAIL:
        return 1;
    case HARNESS_INTERRUPTED:
        return 130;
    case HARNESS_ERROR:
    default:
        return 2;
    }
}

/* What `run` and `suite` were asked to do: both take the same options. */
typedef struct {
    harness_options_t opt;
    harness_vcan_options_t vopt;
    bool bus_vcan;
    pil_options_t popt; /* --ade pil: the emulated boards (issue 15) */
    bool ade_pil;
    bool pil_given;      /* a --qemu, --pil-image or --pil-timeout-ms was given */
    const char *out;     /* --out, or NULL for the default folder */
    double duration_s;   /* --duration-s: > 0 replaces the scenario's duration_s (plant and OBC alike) */
    const char **inputs; /* the scenario files and folders, in command-line order */
    int n_in;
} run_args_t;

/* One scenario with its outputs in out_dir: the folder is the run's, not the options' (a run's folder is
 * often a local of its caller, which must not outlive it in *a). */
static harness_status_t run_one(const char *path, const run_args_t *a, const char *out_dir,
                                harness_result_t *res)
{
    char err[1024];
    if (soil_bed_scenario_is(path)) { /* issue 16: kind: soil_bed, the single-wheel test bed */
        harness_options_t bopt = a->opt;
        bopt.out_dir = out_dir;
        const harness_status_t bst = soil_bed_harness_run(path, &bopt, res, err, sizeof err);
        if (bst == HARNESS_ERROR) {
            fprintf(stderr, "%s\n", err);
        }
        return bst;
    }
    scenario_t *sc = calloc(1, sizeof(*sc));
    if (!sc) {
        fprintf(stderr, "ade-sil: out of memory\n");
        return HARNESS_ERROR;
    }
    if (scenario_load(path, sc, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        free(sc);
        memset(res, 0, sizeof(*res));
        return res->status = HARNESS_ERROR;
    }
    if (a->duration_s > 0) {
        sc->duration_s = a->duration_s;
        sc->script.duration_s = a->duration_s;
    }
    harness_options_t opt = a->opt;
    opt.out_dir = out_dir;
    const harness_status_t st = harness_run(sc, &opt, res, err, sizeof err);
    if (st == HARNESS_ERROR) {
        fprintf(stderr, "ade-sil: %s\n", err);
    }
    scenario_free(sc);
    free(sc);
    return st;
}

/* --bus vcan: what the ADEs reported in ADE_STATUS (and, in real time, the harness's own late ticks). */
static void print_ade_timing(const harness_result_t *res, bool realtime)
{
    for (int s = 0; s < 2; s++) {
        const ade_tm_side_t *t = &res->ade_tm[s];
        char worst[64];
        ade_tm_format_worst_step(t, worst, sizeof worst);
        if (t->status_frames) {
            printf("  ADE-%c (ADE_STATUS): overruns %u%s, worst step %s\n", s ? 'R' : 'L',
                   (unsigned)t->overruns, t->overruns >= 65535u ? " (saturated)" : "", worst);
        } else {
            printf("  ADE-%c: %s\n", s ? 'R' : 'L', worst);
        }
    }
    if (realtime) {
        printf("  ade-sil: %llu late ticks (started > 1 ms late)", (unsigned long long)res->late_ticks);
        if (res->worst_lag_us > 0) {
            printf(", worst lag %.1f ms", res->worst_lag_us * 1e-3);
        }
        printf("\n");
    }
}

/* ------------------------------------------------------------------ options */

enum {
    O_OUT = 256,
    O_SEED,
    O_SLOW_US,
    O_BUS,
    O_FLIGHT,
    O_IO,
    O_ADE_FW,
    O_MOTOR_TIMEOUT,
    O_DURATION,
    O_EXTERNAL_OBC,
    O_EXTERNAL_ADE,
    O_REALTIME,
    O_NO_REPORT,
    O_QUIET,
    O_IO_LOG,
    /* --ade pil (issue 15) */
    O_ADE,
    O_QEMU,
    O_PIL_IMAGE,
    O_PIL_TIMEOUT
};

static const struct option RUN_OPTS[] = {
    { "out", required_argument, NULL, O_OUT },
    { "seed", required_argument, NULL, O_SEED },
    { "slow-us", required_argument, NULL, O_SLOW_US },
    { "bus", required_argument, NULL, O_BUS },
    { "flight", required_argument, NULL, O_FLIGHT },
    { "io", required_argument, NULL, O_IO },
    { "ade-fw", required_argument, NULL, O_ADE_FW },
    { "motor-timeout-ms", required_argument, NULL, O_MOTOR_TIMEOUT },
    { "duration-s", required_argument, NULL, O_DURATION },
    { "external-obc", no_argument, NULL, O_EXTERNAL_OBC },
    { "external-ade", no_argument, NULL, O_EXTERNAL_ADE },
    { "realtime", no_argument, NULL, O_REALTIME },
    { "no-report", no_argument, NULL, O_NO_REPORT },
    { "quiet", no_argument, NULL, O_QUIET },
    { "io-log", no_argument, NULL, O_IO_LOG },
    { "ade", required_argument, NULL, O_ADE },
    { "qemu", required_argument, NULL, O_QEMU },
    { "pil-image", required_argument, NULL, O_PIL_IMAGE },
    { "pil-timeout-ms", required_argument, NULL, O_PIL_TIMEOUT },
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 },
};

/* The options that take a number; 0, or -1 after the one-line message. */
static int take_number(int c, const char *arg, run_args_t *a)
{
    uint64_t v = 0;
    switch (c) {
    case O_SEED:
        if (cli_num_u64("ade-sil", "--seed", arg, 0, UINT64_MAX, &v) != 0) {
            return -1;
        }
        a->opt.seed_given = true;
        a->opt.seed = v;
        return 0;
    case O_SLOW_US:
        if (cli_num_u64("ade-sil", "--slow-us", arg, 0, 1000000, &v) != 0) {
            return -1;
        }
        a->opt.slow_us_per_tick = (uint32_t)v;
        return 0;
    case O_MOTOR_TIMEOUT:
        if (cli_num_u64("ade-sil", "--motor-timeout-ms", arg, 1, 600000, &v) != 0) {
            return -1;
        }
        a->vopt.motor_timeout_ms = (uint32_t)v;
        return 0;
    case O_DURATION:
        return cli_num_double("ade-sil", "--duration-s", arg, 0.001, 86400.0, &a->duration_s);
    default: /* not an option of RUN_OPTS: getopt_long returns none other */
        return -1;
    }
}

/* One option (or operand) of run/suite into ctx (a run_args_t); 0, or -1 after the message. */
static int take_option(void *ctx, int c, const char *arg)
{
    run_args_t *a = ctx;
    switch (c) {
    case CLI_OPT_ARG:
        a->inputs[a->n_in++] = arg;
        break;
    case O_OUT:
        a->out = arg;
        break;
    case O_FLIGHT:
        a->vopt.flight_if = arg;
        break;
    case O_IO:
        a->vopt.io_if = arg;
        break;
    case O_ADE_FW:
        a->vopt.ade_fw_path = arg;
        break;
    case O_EXTERNAL_OBC:
        a->vopt.external_obc = true;
        break;
    case O_EXTERNAL_ADE:
        a->vopt.external_ade = true;
        break;
    case O_REALTIME:
        a->vopt.realtime = true;
        break;
    case O_NO_REPORT:
        a->opt.report = false;
        break;
    case O_QUIET:
        a->opt.quiet = true;
        break;
    case O_IO_LOG:
        a->opt.io_log = true;
        break;
    case O_BUS:
        if (strcmp(arg, "vcan") != 0 && strcmp(arg, "sim") != 0) {
            fprintf(stderr, "ade-sil: --bus is sim or vcan, not '%s'\n", arg);
            return -1;
        }
        a->bus_vcan = !strcmp(arg, "vcan");
        break;
    case O_ADE:
    case O_QEMU:
    case O_PIL_IMAGE:
    case O_PIL_TIMEOUT:
        return pil_options_take(c - O_ADE, arg, &a->ade_pil, &a->pil_given, &a->popt);
    default:
        return take_number(c, arg, a);
    }
    return 0;
}

/* The real-time and process options only mean something together. */
static int check_vcan_options(const run_args_t *a)
{
    const harness_vcan_options_t *v = &a->vopt;
    if (!a->bus_vcan && (v->flight_if || v->io_if || v->ade_fw_path || v->external_ade || v->realtime ||
                         v->motor_timeout_ms || v->external_obc)) {
        fprintf(stderr, "ade-sil: --flight, --io, --ade-fw, --external-ade, --external-obc, --realtime and "
                        "--motor-timeout-ms need --bus vcan\n");
        return -1;
    }
    if (a->pil_given && !a->ade_pil) {
        fprintf(stderr, "ade-sil: --qemu, --pil-image and --pil-timeout-ms need --ade pil\n");
        return -1;
    }
    if (a->ade_pil && a->bus_vcan) {
        fprintf(stderr, "ade-sil: --ade pil runs the boards on the bus models: not with --bus vcan\n");
        return -1;
    }
    if (v->external_obc && (!v->realtime || !v->external_ade)) {
        fprintf(stderr,
                "ade-sil: --external-obc (the plant only) needs --realtime and --external-ade: the ADEs "
                "are 'ade-fw --realtime' processes and the OBC is 'obc-emu --can'\n");
        return -1;
    }
    return 0;
}

/* argv[0] is the command word. 0 ready to run, 1 --help printed, -1 bad usage (message printed). */
static int parse_run_args(int argc, char **argv, run_args_t *a)
{
    char who[32];
    snprintf(who, sizeof who, "ade-sil: %s", argv[0]);
    const cli_scan_t sc = cli_opt_scan(argc, argv, "h", RUN_OPTS, who, "ade-sil --help", take_option, a);
    if (sc == CLI_SCAN_HELP) {
        usage(stdout);
        return 1;
    }
    return sc == CLI_SCAN_OK ? check_vcan_options(a) : -1;
}

/* ------------------------------------------------------------------ run */

static int cmd_run(run_args_t *a)
{
    if (a->n_in != 1) {
        fprintf(stderr, "ade-sil: run takes exactly one scenario file (try ade-sil --help)\n");
        return 2;
    }
    char dir[1024];
    const char *out = a->out;
    if (!out) {
        char stem[256];
        snprintf(dir, sizeof dir, "out/%s", stem_of(a->inputs[0], stem, sizeof stem));
        out = dir;
    }
    harness_result_t res;
    const harness_status_t st = run_one(a->inputs[0], a, out, &res);
    if (st != HARNESS_ERROR) {
        printf("%s: %s, %zu/%zu expectations held, %.1f s simulated in %.2f s (%.0fx real time), "
               "flight bus %.1f %%, outputs in %s\n",
               a->inputs[0],
               st == HARNESS_PASS   ? "PASS"
               : st == HARNESS_FAIL ? "FAIL"
                                    : "INTERRUPTED",
               res.expectations - res.failed, res.expectations, res.sim_s, res.wall_s, res.rtf,
               res.flight_load_percent, out);
        if (a->bus_vcan) {
            print_ade_timing(&res, a->vopt.realtime);
        }
    }
    return exit_code(st);
}

/* ------------------------------------------------------------------ suite */

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

static void add_file(char ***files, size_t *n, char *path)
{
    *files = realloc(*files, (*n + 1) * sizeof(**files));
    (*files)[(*n)++] = path;
}

/* The *.yaml files of a folder, appended to files. */
static void add_folder(const char *dir_path, char ***files, size_t *n)
{
    DIR *d = opendir(dir_path);
    struct dirent *e;
    while (d && (e = readdir(d)) != NULL) {
        const size_t l = strlen(e->d_name);
        if (l > 5 && !strcmp(e->d_name + l - 5, ".yaml")) {
            char *path = malloc(strlen(dir_path) + l + 2);
            sprintf(path, "%s/%s", dir_path, e->d_name);
            add_file(files, n, path);
        }
    }
    if (d) {
        closedir(d);
    }
}

static void free_files(char **files, size_t n_files)
{
    for (size_t i = 0; i < n_files; i++) {
        free(files[i]);
    }
    free(files);
}

/* Folders expanded into their *.yaml files, all sorted; -1 (message printed, nothing left allocated) for a
 * missing input. */
static int collect_suite_files(const run_args_t *a, char ***files, size_t *n_files)
{
    for (int i = 0; i < a->n_in; i++) {
        struct stat st;
        if (stat(a->inputs[i], &st) != 0) {
            fprintf(stderr, "ade-sil: %s: %s\n", a->inputs[i], strerror(errno));
            free_files(*files, *n_files);
            *files = NULL;
            *n_files = 0;
            return -1;
        }
        if (S_ISDIR(st.st_mode)) {
            add_folder(a->inputs[i], files, n_files);
        } else {
            add_file(files, n_files, strdup(a->inputs[i]));
        }
    }
    if (*n_files == 0) {
        fprintf(stderr, "ade-sil: suite: no scenario files given or found\n");
        return -1;
    }
    qsort(*files, *n_files, sizeof(**files), cmp_str);
    return 0;
}

static void print_suite_table(char *const *files, size_t n_files, const harness_result_t *results,
                              const harness_status_t *status, const char *base)
{
    printf("\n%-44s %-11s %-9s %9s %9s %8s\n", "scenario", "result", "expect", "sim_s", "wall_s", "rtf");
    for (size_t i = 0; i < n_files; i++) {
        const harness_result_t *r = &results[i];
        const char *s = status[i] == HARNESS_PASS          ? "PASS"
                        : status[i] == HARNESS_FAIL        ? "FAIL"
                        : status[i] == HARNESS_INTERRUPTED ? "INTERRUPTED"
                                                           : "ERROR";
        char ex[32];
        snprintf(ex, sizeof ex, "%zu/%zu", r->expectations - r->failed, r->expectations);
        printf("%-44s %-11s %-9s %9.1f %9.2f %8.0f\n", files[i], s, ex, r->sim_s, r->wall_s, r->rtf);
    }
    printf("\nreports: %s/<scenario>/report.html\n", base);
}

/* Every file in its own folder under DIR, then the table; the worst exit status of the runs. */
static int cmd_suite(run_args_t *a)
{
    char **files = NULL;
    size_t n_files = 0;
    if (collect_suite_files(a, &files, &n_files) != 0) {
        return 2;
    }
    const char *base = a->out ? a->out : "out/suite";
    int worst = 0;
    harness_result_t *results = calloc(n_files, sizeof(*results));
    harness_status_t *status = calloc(n_files, sizeof(*status));
    a->opt.quiet = true;
    for (size_t i = 0; i < n_files && !g_stop; i++) {
        char stem[256], dir[1024];
        snprintf(dir, sizeof dir, "%s/%s", base, stem_of(files[i], stem, sizeof stem));
        fprintf(stderr, "ade-sil: [%zu/%zu] %s\n", i + 1, n_files, files[i]);
        status[i] = run_one(files[i], a, dir, &results[i]);
        const int code = exit_code(status[i]);
        worst = code > worst ? code : worst;
    }
    print_suite_table(files, n_files, results, status, base);
    free_files(files, n_files);
    free(results);
    free(status);
    return g_stop ? 130 : worst;
}

/* ------------------------------------------------------------------ main */

/* `run` or `suite`; argv[0] is the command word. */
static int run_or_suite(int argc, char **argv)
{
    run_args_t a;
    memset(&a, 0, sizeof a);
    a.popt.icount_shift = PIL_ICOUNT_SHIFT_DEFAULT;
    harness_options_default(&a.opt);
    a.opt.io_log = false; /* the command writes io.log on request (--io-log): it is most of a run's bytes */
    a.opt.stop = &g_stop;
    a.opt.progress = isatty(STDERR_FILENO);
    a.inputs = calloc((size_t)argc, sizeof(char *));
    const int p = a.inputs ? parse_run_args(argc, argv, &a) : -1;
    int code = p > 0 ? 0 : 2;
    if (p == 0) {
        a.opt.vcan = a.bus_vcan ? &a.vopt : NULL;
        a.opt.pil = a.ade_pil ? &a.popt : NULL;
        signal(SIGINT, on_signal);
        signal(SIGTERM, on_signal);
        code = !strcmp(argv[0], "run") ? cmd_run(&a) : cmd_suite(&a);
    }
    free(a.inputs);
    return code;
}

static const struct option TOP_OPTS[] = {
    { "help", no_argument, NULL, 'h' },
    { "version", no_argument, NULL, 'V' },
    { NULL, 0, NULL, 0 },
};

/* The version and the data folder this copy reads (data_dir.h), and why that one. */
static void print_version(void)
{
    data_dir_t dir;
    data_dir_find(&dir);
    printf("ade-sil %s\ndata folder: %s (%s)\n", ADE_SIL_VERSION, dir.root, dir.how);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    /* Options before the command word only ("+": stop at the first operand). */
    cli_opt_start();
    int c;
    while ((c = getopt_long(argc, argv, "+:h", TOP_OPTS, NULL)) != -1) {
        if (c == 'h') {
            usage(stdout);
            return 0;
        }
        if (c == 'V') {
            print_version();
            return 0;
        }
        cli_opt_error("ade-sil", c, argc, argv, "ade-sil --help");
        return 2;
    }
    if (optind >= argc) {
        usage(stderr);
        return 2;
    }
    const char *cmd = argv[optind];
    if (!strcmp(cmd, "campaign")) {
        return campaign_main(argc - optind, argv + optind);
    }
    if (!strcmp(cmd, "soil")) {
        return soil_main(argc - optind, argv + optind);
    }
    if (!strcmp(cmd, "export")) {
        return export_main(argc - optind, argv + optind);
    }
    if (strcmp(cmd, "run") != 0 && strcmp(cmd, "suite") != 0) {
        fprintf(stderr, "ade-sil: unknown command '%s' (try ade-sil --help)\n", cmd);
        return 2;
    }
    return run_or_suite(argc - optind, argv + optind);
}
