/* obc_emu_main.c — the obc-emu command line: ik, check, sim, --can (see USAGE).
 * Each command reads its options with getopt_long under the conventions of
 * hostlib/cli/cli_opt.h (cli_opt_scan); numbers go through hostlib/cli/cli_num.h. */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bus_socketcan.h"
#include "cli_num.h"
#include "cli_opt.h"
#include "ik.h"
#include "obc_emu.h"
#include "obc_script.h"
#include "obc_sim.h"
#include "rover_load.h"
#include "rover_loco.h"

#define EXIT_OK        0
#define EXIT_BAD_INPUT 1
#define EXIT_USAGE     CLI_EXIT_USAGE
#define ERR_MAX        1024
#define DEG_TO_RAD     (M_PI / 180.0)

static const char USAGE[] =
    "usage: obc-emu <command> [arguments]\n"
    "\n"
    "The OBC emulator of ade-sil: plays CAN command scripts (YAML) on the flight bus,\n"
    "hosts the locomotion sequencer, and commands the two ADEs.\n"
    "\n"
    "commands:\n"
    "  ik --rover <exomars|ivbb|path.yaml> <manoeuvre> [--param value ...]\n"
    "      Prints the wheel commands of one manoeuvre as one JSON object\n"
    "      {\"steer_rad\": [6], \"rate_radps\": [6]} in the wheel order FL FR ML MR RL RR.\n"
    "      Manoeuvres and their parameters:\n"
    "        ackermann           --speed M_S --heading-deg D\n"
    "        generic-ackermann   --icr-x M --icr-y M --speed M_S [--control-x M --control-y M]\n"
    "        point-turn          --rate-deg-s D\n"
    "        generic-point-turn  --icr-x M --icr-y M --rate-deg-s D\n"
    "        crab                --speed M_S --angle-deg D\n"
    "        straight            --speed M_S\n"
    "        stop\n"
    "      Signs: positive speed moves the rover (generic Ackermann: the control point,\n"
    "      default the origin) forward; positive heading turns left; positive rate turns\n"
    "      counter-clockwise seen from above; positive crab angle moves towards +y.\n"
    "      ackermann takes its speed at the CM or at the front virtual wheel, as the rover\n"
    "      file says (locomotion.ackermann_speed_at: ExoMars cm, IVBB virtual_wheel).\n"
    "      A command beyond a rover limit is executed at the limit; each clamp prints one\n"
    "      'warning:' line on stderr.\n"
    "\n"
    "  check <script.yaml>\n"
    "      Validates a script: schema, times, ranges, DBC message and signal names, the\n"
    "      rover file, and every manoeuvre against the rover's IK. Prints 'ok' on stdout.\n"
    "\n"
    "  sim <script.yaml> [--out DIR]\n"
    "      Plays the script in-process against two ADE firmware instances whose axes are\n"
    "      closed around a simple DC motor + gearbox + inertia model (no ground, no ODE):\n"
    "      a quick look at the steer-then-drive sequence. Writes DIR/flight.log (candump -l,\n"
    "      every flight-bus frame, simulated time, interface 'flight'), DIR/obc_events.csv\n"
    "      and DIR/obc_wheels.csv (targets and measurements per OBC period).\n"
    "      DIR defaults to out/obc-sim.\n"
    "\n"
    "  --can IF <script.yaml> [--scenario] [--duration-s S] [--telemetry-timeout-ms N]\n"
    "        [--events FILE]\n"
    "      Plays the script in real time (1 ms grid) on the SocketCAN interface IF (the\n"
    "      flight bus, e.g. vcan0) against whatever ADEs are on it (ade-fw --realtime).\n"
    "      --scenario: the file is a SIL scenario (sil/scenarios/); its rover, duration,\n"
    "      rates and commands are played, for a rover simulated by\n"
    "      'ade-sil run FILE --bus vcan --realtime --external-ade --external-obc'.\n"
    "      --duration-s S stops after S seconds instead of the script's duration_s.\n"
    "      --telemetry-timeout-ms N: a wheel whose telemetry is older is stale (the\n"
    "      sequencer brakes); instead of the script's (100 ms for a scenario).\n"
    "      Prints the OBC counters and the ADEs' reported overruns and worst step time;\n"
    "      --events writes the event log as CSV. Stops on SIGINT/SIGTERM (status 130).\n"
    "      A missing, down or non-CAN interface is a usage error (status 2, one line).\n"
    "\n"
    "  -h, --help    this text\n"
    "\n"
    "Script format: see sil/scripts/example.yaml (scripts/ of an installed copy) and\n"
    "sil/obc/obc_script.h.\n"
    "Rover names are looked up in the rover folder of the data folder that\n"
    "'ade-sil --version' names ($ADE_SIL_DATADIR/rovers/, $ADE_SIL_ROOT/sil/rovers/,\n"
    "or those of the installed copy or checkout the program is in).\n"
    "\n"
    "exit status: 0 ok, 1 bad input (one line 'file:line:col: message' on stderr),\n"
    "2 usage error.\n";

#define HELP_HINT "obc-emu --help"

/* One line "obc-emu: <message> (try obc-emu --help)"; returns EXIT_USAGE. */
static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "obc-emu: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, " (try " HELP_HINT ")\n");
    return EXIT_USAGE;
}

/* A command's option scan: its usage on --help (EXIT_OK), EXIT_USAGE on bad
 * usage (message printed), or -1 to go on. */
static int scan_command(int argc, char **argv, const struct option *opts, cli_take_fn take, void *ctx)
{
    char who[32];
    snprintf(who, sizeof who, "obc-emu: %s", argv[0]);
    const cli_scan_t sc = cli_opt_scan(argc, argv, "h", opts, who, HELP_HINT, take, ctx);
    if (sc == CLI_SCAN_HELP) {
        fputs(USAGE, stdout);
        return EXIT_OK;
    }
    return sc == CLI_SCAN_OK ? -1 : EXIT_USAGE;
}

/* ------------------------------------------------------------------ ik */

typedef enum { O_SPEED, O_HEADING, O_ICR_X, O_ICR_Y, O_CTRL_X, O_CTRL_Y, O_RATE, O_ANGLE, O_COUNT } ik_opt_t;

/* getopt_long returns IK_VAL + o for the option o of ik_opt_t; the names are in ik_opt_t order. */
#define IK_VAL   256
#define IK_ROVER (IK_VAL + O_COUNT)

static const struct option IK_LONG[] = {
    { "speed", required_argument, NULL, IK_VAL + O_SPEED },
    { "heading-deg", required_argument, NULL, IK_VAL + O_HEADING },
    { "icr-x", required_argument, NULL, IK_VAL + O_ICR_X },
    { "icr-y", required_argument, NULL, IK_VAL + O_ICR_Y },
    { "control-x", required_argument, NULL, IK_VAL + O_CTRL_X },
    { "control-y", required_argument, NULL, IK_VAL + O_CTRL_Y },
    { "rate-deg-s", required_argument, NULL, IK_VAL + O_RATE },
    { "angle-deg", required_argument, NULL, IK_VAL + O_ANGLE },
    { "rover", required_argument, NULL, IK_ROVER },
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 },
};

/* Required and optional options of each manoeuvre, as bit masks over ik_opt_t. */
typedef struct {
    unsigned required, optional;
} ik_kind_opts_t;

#define B(o) (1U << (o))
static const ik_kind_opts_t IK_KIND_OPTS[] = {
    [LOCO_MAN_STOP] = { 0U, 0U },
    [LOCO_MAN_STRAIGHT] = { B(O_SPEED), 0U },
    [LOCO_MAN_ACKERMANN] = { B(O_SPEED) | B(O_HEADING), 0U },
    [LOCO_MAN_GENERIC_ACKERMANN] = { B(O_ICR_X) | B(O_ICR_Y) | B(O_SPEED), B(O_CTRL_X) | B(O_CTRL_Y) },
    [LOCO_MAN_POINT_TURN] = { B(O_RATE), 0U },
    [LOCO_MAN_GENERIC_POINT_TURN] = { B(O_ICR_X) | B(O_ICR_Y) | B(O_RATE), 0U },
    [LOCO_MAN_CRAB] = { B(O_SPEED) | B(O_ANGLE), 0U },
};

static void to_manoeuvre(loco_manoeuvre_kind_t kind, const double v[O_COUNT], loco_manoeuvre_t *m)
{
    memset(m, 0, sizeof *m);
    m->kind = kind;
    m->speed_mps = (float)v[O_SPEED];
    m->heading_rad = (float)(v[O_HEADING] * DEG_TO_RAD);
    m->icr_x_m = (float)v[O_ICR_X];
    m->icr_y_m = (float)v[O_ICR_Y];
    m->control_x_m = (float)v[O_CTRL_X];
    m->control_y_m = (float)v[O_CTRL_Y];
    m->yaw_rate_radps = (float)(v[O_RATE] * DEG_TO_RAD);
    m->crab_angle_rad = (float)(v[O_ANGLE] * DEG_TO_RAD);
}

static void print_warnings(uint32_t w)
{
    static const char *const text[] = {
        "Ackermann heading clamped to the rover's max_heading_deg",
        "speed clamped to the rover's max_speed_mps",
        "crab angle clamped to the rover's max_crab_deg",
        "crab speed clamped to the rover's crab_speed_mps",
        "reverse crab refused (the rover crabs forward only): speed set to 0",
        "yaw rate clamped to the rover's max_yaw_rate_degps",
        "heading / ICR / crab angle moved so that no wheel exceeds the steering joint limit",
        "whole manoeuvre slowed so that no wheel exceeds the maximum wheel rate",
    };
    for (unsigned b = 0; b < sizeof text / sizeof text[0]; b++) {
        if ((w & (1UL << b)) != 0U) {
            fprintf(stderr, "warning: %s\n", text[b]);
        }
    }
}

static void print_array(const char *name, const float v[LOCO_WHEEL_COUNT])
{
    printf("\"%s\": [", name);
    for (uint32_t i = 0; i < LOCO_WHEEL_COUNT; i++) {
        printf("%s%.9g", i ? ", " : "", (double)v[i]);
    }
    printf("]");
}

static int load_rover_loco(const char *name, rover_loco_t *loco)
{
    static rover_model_t cfg;
    char err[ERR_MAX];
    if (rover_load_named(name, &cfg, err, sizeof err) != ROVER_OK ||
        rover_loco_from_config(&cfg, loco, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return EXIT_BAD_INPUT;
    }
    return EXIT_OK;
}

/* What `ik` was given: the rover, the manoeuvre's name, and the numbers by ik_opt_t. */
typedef struct {
    const char *rover;
    const char *kind_name;
    double v[O_COUNT];
    unsigned given; /* B(o) for each option o given */
} ik_args_t;

/* One option or operand of ik into ctx (an ik_args_t); 0, or -1 after the message. */
static int take_ik(void *ctx, int c, const char *arg)
{
    ik_args_t *a = ctx;
    if (c == CLI_OPT_ARG) {
        if (a->kind_name != NULL) {
            usage_error("ik: unexpected argument '%s'", arg);
            return -1;
        }
        a->kind_name = arg;
        return 0;
    }
    if (c == IK_ROVER) {
        a->rover = arg;
        return 0;
    }
    const int o = c - IK_VAL;
    if (o < 0 || o >= O_COUNT) { /* not an option of IK_LONG: getopt_long returns none other */
        return -1;
    }
    char name[32];
    snprintf(name, sizeof name, "--%s", IK_LONG[o].name);
    if (cli_num_double("obc-emu", name, arg, -DBL_MAX, DBL_MAX, &a->v[o]) != 0) {
        return -1;
    }
    a->given |= B(o);
    return 0;
}

/* Parses "--rover R <manoeuvre> --opt v ..." in any order of the options; -1 to go on. */
static int parse_ik_args(int argc, char **argv, ik_args_t *a, loco_manoeuvre_kind_t *kind)
{
    memset(a, 0, sizeof *a);
    const int rc = scan_command(argc, argv, IK_LONG, take_ik, a);
    if (rc >= 0) {
        return rc;
    }
    if (a->rover == NULL) {
        return usage_error("ik: --rover is required%s", "");
    }
    if (a->kind_name == NULL) {
        return usage_error("ik: name a manoeuvre%s", "");
    }
    if (!obc_manoeuvre_from_name(a->kind_name, kind)) {
        return usage_error("ik: unknown manoeuvre '%s'", a->kind_name);
    }
    return -1;
}

static int check_ik_opts(loco_manoeuvre_kind_t kind, unsigned given)
{
    const ik_kind_opts_t *k = &IK_KIND_OPTS[kind];
    for (int o = 0; o < O_COUNT; o++) {
        if ((k->required & B(o)) != 0U && (given & B(o)) == 0U) {
            fprintf(stderr, "obc-emu: ik %s: --%s is required\n", obc_manoeuvre_name(kind), IK_LONG[o].name);
            return EXIT_USAGE;
        }
        if ((given & B(o)) != 0U && ((k->required | k->optional) & B(o)) == 0U) {
            fprintf(stderr, "obc-emu: ik %s does not take --%s\n", obc_manoeuvre_name(kind), IK_LONG[o].name);
            return EXIT_USAGE;
        }
    }
    return EXIT_OK;
}

static int cmd_ik(int argc, char **argv)
{
    ik_args_t a;
    loco_manoeuvre_kind_t kind = LOCO_MAN_STOP;
    int rc = parse_ik_args(argc, argv, &a, &kind);
    if (rc >= 0) {
        return rc; /* --help or bad usage */
    }
    rc = check_ik_opts(kind, a.given);
    rover_loco_t loco;
    if (rc == EXIT_OK) {
        rc = load_rover_loco(a.rover, &loco);
    }
    if (rc != EXIT_OK) {
        return rc;
    }
    loco_manoeuvre_t m;
    to_manoeuvre(kind, a.v, &m);
    loco_ik_result_t res;
    const loco_status_t st = loco_ik_manoeuvre(&loco.rover, &m, NULL, &res);
    if (st != LOCO_OK) {
        fprintf(stderr, "obc-emu: ik %s: rejected by the IK: %s\n", obc_manoeuvre_name(kind),
                loco_status_name(st));
        return EXIT_BAD_INPUT;
    }
    print_warnings(res.warnings);
    printf("{");
    print_array("steer_rad", res.wheels.steer_rad);
    printf(", ");
    print_array("rate_radps", res.wheels.rate_radps);
    printf("}\n");
    return EXIT_OK;
}

/* ------------------------------------------------------------------ check / sim */

/* Loads and fully validates a script (or a SIL scenario's OBC part) and its rover;
 * prints the error line itself. */
static int load_checked_as(const char *path, bool scenario, obc_script_t *script, rover_model_t *rover,
                           uint32_t *warnings)
{
    char err[ERR_MAX], rerr[ERR_MAX];
    const int lrc = scenario ? obc_script_load_scenario(path, script, err, sizeof err)
                             : obc_script_load(path, script, err, sizeof err);
    if (lrc != YDOC_OK) {
        fprintf(stderr, "%s\n", err);
        return EXIT_BAD_INPUT;
    }
    rover_loco_t loco;
    if (rover_load_named(script->rover, rover, rerr, sizeof rerr) != ROVER_OK ||
        rover_loco_from_config(rover, &loco, rerr, sizeof rerr) != 0) {
        fprintf(stderr, "%s:%u:%u: rover '%s': %s\n", path, script->rover_line, script->rover_column,
                script->rover, rerr);
        obc_script_free(script);
        return EXIT_BAD_INPUT;
    }
    if (obc_script_check_rover(&script->commands, path, &loco.rover, warnings, err, sizeof err) != YDOC_OK) {
        fprintf(stderr, "%s\n", err);
        obc_script_free(script);
        return EXIT_BAD_INPUT;
    }
    return EXIT_OK;
}

static int load_checked(const char *path, obc_script_t *script, rover_model_t *rover, uint32_t *warnings)
{
    return load_checked_as(path, false, script, rover, warnings);
}

/* A command that takes only operands (and --help): the operands in order. */
typedef struct {
    const char *path[2];
    int n;
    int max;          /* how many operands the command takes */
    const char *what; /* the command, for "unexpected argument" */
} operands_t;

static int take_operand(operands_t *a, const char *arg)
{
    if (a->n >= a->max) {
        usage_error(a->what, arg);
        return -1;
    }
    a->path[a->n++] = arg;
    return 0;
}

static const struct option CHECK_OPTS[] = {
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 },
};

static int take_check(void *ctx, int c, const char *arg)
{
    return c == CLI_OPT_ARG ? take_operand(ctx, arg) : -1;
}

static int cmd_check(int argc, char **argv)
{
    operands_t a = { { NULL, NULL }, 0, 1, "check: unexpected argument '%s'" };
    const int sc = scan_command(argc, argv, CHECK_OPTS, take_check, &a);
    if (sc >= 0) {
        return sc;
    }
    if (a.n != 1) {
        return usage_error("check takes exactly one script file%s", "");
    }
    static rover_model_t rover;
    obc_script_t script;
    uint32_t warnings = 0;
    int rc = load_checked(a.path[0], &script, &rover, &warnings);
    if (rc == EXIT_OK) {
        print_warnings(warnings);
        printf("%s: ok (%zu commands, rover %s, %g s)\n", a.path[0], script.commands.count, rover.name,
               script.duration_s);
        obc_script_free(&script);
    }
    return rc;
}

/* What `sim` was given: the script (an operand) and --out. */
typedef struct {
    operands_t in;
    const char *out_dir;
} sim_args_t;

#define O_SIM_OUT 256
static const struct option SIM_OPTS[] = {
    { "out", required_argument, NULL, O_SIM_OUT },
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 },
};

static int take_sim(void *ctx, int c, const char *arg)
{
    sim_args_t *a = ctx;
    if (c == O_SIM_OUT) {
        a->out_dir = arg;
        return 0;
    }
    return c == CLI_OPT_ARG ? take_operand(&a->in, arg) : -1;
}

static int cmd_sim(int argc, char **argv)
{
    sim_args_t a = { { { NULL, NULL }, 0, 1, "sim: unexpected argument '%s'" }, "out/obc-sim" };
    const int sc = scan_command(argc, argv, SIM_OPTS, take_sim, &a);
    if (sc >= 0) {
        return sc;
    }
    if (a.in.n == 0) {
        return usage_error("sim: name a script file%s", "");
    }
    const char *script_path = a.in.path[0], *out_dir = a.out_dir;
    static rover_model_t rover;
    obc_script_t script;
    uint32_t warnings = 0;
    int rc = load_checked(script_path, &script, &rover, &warnings);
    if (rc != EXIT_OK) {
        return rc;
    }
    print_warnings(warnings);
    char err[ERR_MAX];
    obc_sim_result_t res;
    if (obc_sim_run(&script, &rover, out_dir, &res, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        obc_script_free(&script);
        return EXIT_BAD_INPUT;
    }
    printf("%s: %g s simulated, %llu frames logged to %s/flight.log, bus load %.1f %%, "
           "final state %s, %llu OBC frames sent, %llu telemetry frames received, "
           "%llu stale steps, ADE rejected frames L %u R %u\n",
           script_path, script.duration_s, (unsigned long long)res.frames_logged, out_dir,
           res.bus_load_percent, loco_seq_state_name(res.final_state),
           (unsigned long long)res.obc.frames_sent, (unsigned long long)res.obc.telemetry_received,
           (unsigned long long)res.obc.stale_telemetry, res.ade_rejected[0], res.ade_rejected[1]);
    obc_script_free(&script);
    return EXIT_OK;
}

/* ------------------------------------------------------------------ --can */

/* --can: the script in real time over a SocketCAN interface, against whatever ADEs are on it. */
static volatile sig_atomic_t g_can_stop;

static void can_on_signal(int sig)
{
    (void)sig;
    g_can_stop = 1;
}

static uint64_t can_mono_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000000ull + (uint64_t)ts.tv_nsec;
}

/* What `--can` was given: the interface and the script (operands, in that order) and the options. */
typedef struct {
    operands_t in;
    const char *events_path;
    bool scenario;
    double duration_s;             /* 0: the script's duration_s */
    uint64_t telemetry_timeout_ms; /* 0: the script's */
} can_args_t;

enum { O_CAN_EVENTS = 256, O_CAN_SCENARIO, O_CAN_TM_TIMEOUT, O_CAN_DURATION };
static const struct option CAN_OPTS[] = {
    { "events", required_argument, NULL, O_CAN_EVENTS },
    { "scenario", no_argument, NULL, O_CAN_SCENARIO },
    { "telemetry-timeout-ms", required_argument, NULL, O_CAN_TM_TIMEOUT },
    { "duration-s", required_argument, NULL, O_CAN_DURATION },
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 },
};

static int take_can(void *ctx, int c, const char *arg)
{
    can_args_t *a = ctx;
    switch (c) {
    case CLI_OPT_ARG:
        return take_operand(&a->in, arg);
    case O_CAN_EVENTS:
        a->events_path = arg;
        return 0;
    case O_CAN_SCENARIO:
        a->scenario = true;
        return 0;
    case O_CAN_TM_TIMEOUT:
        return cli_num_u64("obc-emu", "--telemetry-timeout-ms", arg, 1, 60000, &a->telemetry_timeout_ms);
    case O_CAN_DURATION:
        return cli_num_double("obc-emu", "--duration-s", arg, 0.001, OBC_SCRIPT_MAX_DURATION_S,
                              &a->duration_s);
    default: /* not an option of CAN_OPTS: getopt_long returns none other */
        return -1;
    }
}

/* The emulator and its socket, for the run. */
typedef struct {
    const char *ifname;
    obc_script_t script;
    can_socketcan_t sk;
    can_port_t port;
    obc_emu_t *emu;
} can_run_t;

/* Loads the script, opens the interface and creates the emulator; EXIT_OK, or
 * the exit status after the message (nothing left open). */
static int can_open(const can_args_t *a, can_run_t *r)
{
    static rover_model_t rover;
    uint32_t warnings = 0;
    r->ifname = a->in.path[0];
    const char *script_path = a->in.path[1];
    int rc = load_checked_as(script_path, a->scenario, &r->script, &rover, &warnings);
    if (rc != EXIT_OK) {
        return rc;
    }
    if (a->duration_s > 0.0) {
        r->script.duration_s = a->duration_s; /* entries after it are simply never reached */
    }
    if (a->telemetry_timeout_ms > 0) {
        r->script.telemetry_timeout_ms = (uint32_t)a->telemetry_timeout_ms;
    }
    print_warnings(warnings);
    char err[ERR_MAX];
    /* No filter: the OBC takes every ADE's telemetry and counts the rest as unknown. */
    if (can_socketcan_open(&r->port, &r->sk, r->ifname, false, NULL, 0, err, sizeof err) != 0) {
        fprintf(stderr, "obc-emu: %s\n", err);
        obc_script_free(&r->script);
        return EXIT_USAGE;
    }
    obc_emu_config_t oc;
    obc_emu_config_from_script(&oc, &r->script);
    r->emu = NULL;
    if (obc_emu_create(&r->emu, &rover, &oc, &r->port, err, sizeof err) != 0) {
        fprintf(stderr, "obc-emu: %s\n", err);
        can_socketcan_close(&r->sk);
        obc_script_free(&r->script);
        return EXIT_BAD_INPUT;
    }
    return EXIT_OK;
}

/* Steps the emulator on a 1 ms grid until the script ends or a signal; the late steps.
 * Absolute deadlines: a late wake-up does not shift the later ones, and it steps
 * at the slot it woke in (the emulator skips the missed slots' work itself), so a
 * starved OBC catches up at once instead of replaying every missed millisecond. */
static uint64_t can_play(obc_emu_t *emu)
{
    const uint64_t t0 = can_mono_ns();
    uint64_t late_steps = 0;
    for (uint64_t k = 0; !g_can_stop; k++) {
        uint64_t t = k * 1000000ull;
        const uint64_t due = t0 + t;
        struct timespec ts = { (time_t)(due / 1000000000ull), (long)(due % 1000000000ull) };
        /* Late: no sleep (one to a past time still waits for a timer interrupt). */
        while (can_mono_ns() < due && clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) == EINTR &&
               !g_can_stop) {
        }
        const uint64_t now = can_mono_ns();
        if (now > due + 1000000ull) {
            late_steps++;
            k = (now - t0) / 1000000ull;
            t = k * 1000000ull;
        }
        if (obc_emu_finished(emu, t)) {
            break;
        }
        obc_emu_step(emu, t);
    }
    return late_steps;
}

/* The one counters line on stdout, then the socket's statistics. */
static void can_print_counters(const can_run_t *r, uint64_t late_steps)
{
    const obc_counters_t *c = obc_emu_counters(r->emu);
    const obc_telemetry_t *tm = obc_emu_telemetry(r->emu);
    printf("obc-emu: %s: frames_sent=%llu send_failures=%llu frames_received=%llu telemetry_received=%llu "
           "unknown_frames=%llu malformed_frames=%llu stale_telemetry=%llu late_steps=%llu final_state=%s "
           "ade_l_valid=%d ade_r_valid=%d ade_l_overruns=%u ade_r_overruns=%u ade_l_worst_step_us=%u "
           "ade_r_worst_step_us=%u%s\n",
           r->ifname, (unsigned long long)c->frames_sent, (unsigned long long)c->send_failures,
           (unsigned long long)c->frames_received, (unsigned long long)c->telemetry_received,
           (unsigned long long)c->unknown_frames, (unsigned long long)c->malformed_frames,
           (unsigned long long)c->stale_telemetry, (unsigned long long)late_steps,
           loco_seq_state_name(obc_emu_seq_state(r->emu)), tm->status[0].valid ? 1 : 0,
           tm->status[1].valid ? 1 : 0, tm->status[0].overruns, tm->status[1].overruns,
           tm->status[0].worst_step_us, tm->status[1].worst_step_us, g_can_stop ? " (interrupted)" : "");
    can_socketcan_print_stats(&r->sk, "obc-emu", stdout);
    fflush(stdout);
}

static void can_write_events(obc_emu_t *emu, const char *path)
{
    FILE *fp = fopen(path, "w");
    if (fp) {
        obc_emu_write_events_csv(emu, fp);
        fclose(fp);
    } else {
        fprintf(stderr, "obc-emu: %s: %s\n", path, strerror(errno));
    }
}

static int cmd_can(int argc, char **argv)
{
    can_args_t a;
    memset(&a, 0, sizeof a);
    a.in.max = 2;
    a.in.what = "--can: unexpected argument '%s'";
    const int sc = scan_command(argc, argv, CAN_OPTS, take_can, &a);
    if (sc >= 0) {
        return sc;
    }
    if (a.in.n != 2) {
        return usage_error("--can: give an interface and a script file%s", "");
    }
    static can_run_t r;
    const int rc = can_open(&a, &r);
    if (rc != EXIT_OK) {
        return rc;
    }
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = can_on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    printf("obc-emu: playing %s on %s for %g s\n", a.in.path[1], r.ifname, r.script.duration_s);
    fflush(stdout);
    const uint64_t late_steps = can_play(r.emu);
    can_print_counters(&r, late_steps);
    if (a.events_path) {
        can_write_events(r.emu, a.events_path);
    }
    obc_emu_destroy(r.emu);
    can_socketcan_close(&r.sk);
    obc_script_free(&r.script);
    return g_can_stop ? 130 : EXIT_OK;
}

/* ------------------------------------------------------------------ main */

typedef struct {
    const char *name;
    int (*run)(int argc, char **argv);
} subcommand_t;

static const subcommand_t SUBCOMMANDS[] = {
    { "ik", cmd_ik },
    { "check", cmd_check },
    { "sim", cmd_sim },
};

/* Before the command word: --help, or --can (a command spelt as an option). */
#define O_TOP_CAN 256
static const struct option TOP_OPTS[] = {
    { "help", no_argument, NULL, 'h' },
    { "can", no_argument, NULL, O_TOP_CAN },
    { NULL, 0, NULL, 0 },
};

int main(int argc, char **argv)
{
    if (argc < 2) {
        fputs(USAGE, stderr);
        return EXIT_USAGE;
    }
    /* "+": stop at the first operand, the command word. */
    cli_opt_start();
    const int c = getopt_long(argc, argv, "+:h", TOP_OPTS, NULL);
    if (c == 'h') {
        fputs(USAGE, stdout);
        return EXIT_OK;
    }
    if (c == O_TOP_CAN) {
        return cmd_can(argc - optind + 1, argv + optind - 1); /* argv[0]: "--can" */
    }
    if (c != -1) {
        cli_opt_error("obc-emu", c, argc, argv, HELP_HINT);
        return EXIT_USAGE;
    }
    if (optind >= argc) {
        return usage_error("name a command%s", "");
    }
    const char *cmd = argv[optind];
    if (strcmp(cmd, "help") == 0) {
        fputs(USAGE, stdout);
        return EXIT_OK;
    }
    for (size_t i = 0; i < sizeof SUBCOMMANDS / sizeof SUBCOMMANDS[0]; i++) {
        if (strcmp(cmd, SUBCOMMANDS[i].name) == 0) {
            return SUBCOMMANDS[i].run(argc - optind, argv + optind); /* argv[0]: the command word */
        }
    }
    return usage_error("unknown command '%s'", cmd);
}
