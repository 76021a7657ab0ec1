/*
 * rover_fmu.c — rover.fmu: the whole SIL rover (two ADEs, the OBC emulator's
 * locomotion control, the ODE plant, the two buses) as an FMI 2.0
 * Co-Simulation unit, stepped one harness tick (1 ms) at a time through
 * harness_session.h, so a run is the in-process harness run.
 *
 * Parameters: rover (a name under resources/rovers/ or a .yaml path), mu,
 * seed, log_dir ("" = no logs; else flight.log, io.log, signals.csv and
 * obc_events.csv of the run go there). Inputs: enable (an edge is NODE_CMD
 * ENABLE / DISABLE of every axis of both ADEs) and the manoeuvre (kind as
 * loco_types.h numbers it, with speed, heading, crab angle, yaw rate, ICR,
 * control point, end rotation and end distance in SI units); a change of any
 * of them at a communication point becomes an OBC script entry of that time
 * (obc_emu_append), applied where the script's would be. Outputs: the pose,
 * the wheels' steering angles and rates, the sequencer's state and reason,
 * the ADEs' node states and faulty axes as their ADE_STATUS reports them.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmu_model.h"
#include "harness_session.h"
#include "rover_fw_params.h"
#include "rover_load.h"

enum {
    P_ROVER = 0,
    P_MU,
    P_SEED,
    P_LOG,
    IN_ENABLE,
    IN_MAN,
    IN_SPEED,
    IN_HEADING,
    IN_CRAB,
    IN_YAW_RATE,
    IN_ICR_X,
    IN_ICR_Y,
    IN_CTRL_X,
    IN_CTRL_Y,
    IN_ROTATION,
    IN_DISTANCE,
    OUT0
};
#define POSE_N   9 /* x y z roll pitch yaw heading cm_x cm_y */
#define WHL0     (OUT0 + POSE_N)
#define STAT0    (WHL0 + ROVER_WHEELS * 2)
#define STAT_N   6 /* seq_state seq_reason node_state_L/R fault_axes_L/R */
#define ROVER_NV (STAT0 + STAT_N)

typedef struct {
    scenario_t sc;
    harness_options_t opt;
    char log_dir[FMU_STR_MAX];
    harness_session_t *session;
    loco_manoeuvre_t applied; /* the manoeuvre last handed to the OBC */
    bool enabled;
    double heading, last_yaw;
} rover_fmu_t;

static void describe_inputs(fmu_var_t *v)
{
    fmu_var(&v[IN_ENABLE], FMU_BOOLEAN, FMU_INPUT, NULL, 0, "every axis enabled (NODE_CMD on an edge)",
            "enable");
    fmu_var(
        &v[IN_MAN], FMU_INTEGER, FMU_INPUT, NULL, 0,
        "0 stop, 1 straight, 2 ackermann, 3 generic ackermann, 4 point turn, 5 generic point turn, 6 crab",
        "manoeuvre");
    fmu_var(&v[IN_SPEED], FMU_REAL, FMU_INPUT, "m/s", 0, "speed", "speed");
    fmu_var(&v[IN_HEADING], FMU_REAL, FMU_INPUT, "rad", 0, "Ackermann virtual-wheel heading", "heading");
    fmu_var(&v[IN_CRAB], FMU_REAL, FMU_INPUT, "rad", 0, "crab angle", "crab_angle");
    fmu_var(&v[IN_YAW_RATE], FMU_REAL, FMU_INPUT, "rad/s", 0, "point-turn yaw rate", "yaw_rate");
    fmu_var(&v[IN_ICR_X], FMU_REAL, FMU_INPUT, "m", 0, "generic manoeuvres: ICR x", "icr_x");
    fmu_var(&v[IN_ICR_Y], FMU_REAL, FMU_INPUT, "m", 0, "generic manoeuvres: ICR y", "icr_y");
    fmu_var(&v[IN_CTRL_X], FMU_REAL, FMU_INPUT, "m", 0, "generic Ackermann: control point x", "control_x");
    fmu_var(&v[IN_CTRL_Y], FMU_REAL, FMU_INPUT, "m", 0, "generic Ackermann: control point y", "control_y");
    fmu_var(&v[IN_ROTATION], FMU_REAL, FMU_INPUT, "rad", 0,
            "point turns: stop after this rotation (0 = never)", "rotation");
    fmu_var(&v[IN_DISTANCE], FMU_REAL, FMU_INPUT, "m", 0,
            "straight, crab: stop after this distance (0 = never)", "distance");
}

static void describe(fmu_var_t *v)
{
    fmu_var(&v[P_ROVER], FMU_STRING, FMU_PARAMETER, NULL, 0, "rover name (resources/rovers) or .yaml path",
            "rover");
    v[P_ROVER].start_str = "ivbb";
    fmu_var(&v[P_MU], FMU_REAL, FMU_PARAMETER, NULL, 0.8, "wheel-ground Coulomb friction (flat ground)",
            "mu");
    fmu_var(&v[P_SEED], FMU_INTEGER, FMU_PARAMETER, NULL, 1, "sensor-noise seed", "seed");
    fmu_var(&v[P_LOG], FMU_STRING, FMU_PARAMETER, NULL, 0,
            "folder for the CAN logs and signals (empty: none)", "log_dir");
    v[P_LOG].start_str = "";
    describe_inputs(v);
    static const char *const pose[POSE_N] = { "x",    "y",   "z", "roll", "pitch", "yaw", "heading_unwrapped",
                                              "cm_x", "cm_y" };
    for (int i = 0; i < POSE_N; i++) {
        fmu_var(&v[OUT0 + i], FMU_REAL, FMU_OUTPUT, i < 3 || i > 6 ? "m" : "rad", 0,
                i == 6 ? "yaw unwrapped" : "rover pose (origin, Z-Y-X angles) or centre of mass, world", "%s",
                pose[i]);
    }
    for (int w = 0; w < ROVER_WHEELS; w++) {
        fmu_var(&v[WHL0 + 2 * w], FMU_REAL, FMU_OUTPUT, "rad", 0, "steering angle", "%s.steer_angle",
                rover_wheel_names[w]);
        fmu_var(&v[WHL0 + 2 * w + 1], FMU_REAL, FMU_OUTPUT, "rad/s", 0, "wheel rate", "%s.wheel_rate",
                rover_wheel_names[w]);
    }
    static const char *const st[STAT_N] = { "seq_state",    "seq_reason",   "node_state_L",
                                            "node_state_R", "fault_axes_L", "fault_axes_R" };
    for (int i = 0; i < STAT_N; i++) {
        fmu_var(&v[STAT0 + i], FMU_INTEGER, FMU_OUTPUT, NULL, 0,
                i < 2 ? "locomotion sequencer (sequencer.h)" : "ADE_STATUS of the ADE (axis bits for faults)",
                "%s", st[i]);
    }
}

static void write_outputs(fmu_inst_t *fi)
{
    rover_fmu_t *s = fi->state;
    plant_truth_t t;
    plant_truth(harness_session_plant(s->session), &t);
    s->heading += remainder(t.yaw_rad - s->last_yaw, 2.0 * M_PI);
    s->last_yaw = t.yaw_rad;
    const double pose[POSE_N] = { t.body_pos_m[0], t.body_pos_m[1], t.body_pos_m[2],
                                  t.roll_rad,      t.pitch_rad,     t.yaw_rad,
                                  s->heading,      t.cm_pos_m[0],   t.cm_pos_m[1] };
    memcpy(&fi->val[OUT0], pose, sizeof pose);
    for (int w = 0; w < ROVER_WHEELS; w++) {
        fi->val[WHL0 + 2 * w] = t.steer_angle_rad[w];
        fi->val[WHL0 + 2 * w + 1] = t.wheel_rate_radps[w];
    }
    obc_emu_t *obc = harness_session_obc(s->session);
    const obc_telemetry_t *tm = obc_emu_telemetry(obc);
    const double st[STAT_N] = {
        obc_emu_seq_state(obc),   obc_emu_seq_reason(obc),  tm->status[0].node_state,
        tm->status[1].node_state, tm->status[0].axis_fault, tm->status[1].axis_fault
    };
    memcpy(&fi->val[STAT0], st, sizeof st);
}

/* The scenario of a run whose commands come from the inputs: the defaults of
 * scenario.h (flat ground, settled start, 50 ms OBC and 100 ms heartbeat
 * periods, 1 ms plant step), no script, no expectations, no faults. */
static int make_scenario(fmu_inst_t *fi, scenario_t *sc, char *err, size_t errlen)
{
    char path[FMU_STR_MAX + 32], lerr[512];
    const char *rover = fmu_str(fi, P_ROVER);
    if (fmu_rover_path(fi, rover, path, sizeof path) != 0 ||
        rover_load(path, &sc->rover, lerr, sizeof lerr) != 0) {
        snprintf(err, errlen, "rover.fmu: parameter rover \"%s\": %s", rover, rover[0] ? lerr : "empty");
        return -1;
    }
    const double mu = fi->val[P_MU];
    if (!(mu >= 0.0 && mu <= 5.0) || fi->val[P_SEED] < 0.0) {
        snprintf(err, errlen, "rover.fmu: mu %g (0..5) or seed %g (>= 0) out of range", mu, fi->val[P_SEED]);
        return -1;
    }
    snprintf(sc->path, sizeof sc->path, "rover.fmu");
    snprintf(sc->name, sizeof sc->name, "rover.fmu");
    snprintf(sc->rover_name, sizeof sc->rover_name, "%s", rover);
    sc->seed = (uint64_t)fi->val[P_SEED];
    sc->duration_s = 86400.0; /* the importer decides when to stop, within the OBC emulator's day */
    sc->obc_period_ms = 50;
    sc->heartbeat_period_ms = 100;
    sc->plant_step_s = SCENARIO_DEFAULT_PLANT_STEP_MS * 1e-3;
    sc->record_period_ms = 10;
    plant_options_t po;
    plant_options_default(&po);
    sc->quickstep_iterations = po.quickstep_iterations;
    plant_terrain_flat(&sc->terrain, mu);
    sc->start.placement = PLANT_PLACE_SETTLED;
    obc_script_t *s = &sc->script;
    snprintf(s->rover, sizeof s->rover, "%s", rover);
    snprintf(s->source, sizeof s->source, "rover.fmu");
    s->duration_s = sc->duration_s;
    s->obc_period_ms = sc->obc_period_ms;
    s->heartbeat_period_ms = sc->heartbeat_period_ms;
    s->telemetry_timeout_ms = 100;
    s->locomotion = true;
    /* The rover file's firmware: overrides at t = 0, as a scenario run sends them
     * (sil/scenario/rover_fw_params.h): else the IVBB's own gains would be lost here. */
    if (rover_fw_prepend(&sc->rover, &s->commands, &sc->fw_param_cmds, lerr, sizeof lerr) != 0) {
        snprintf(err, errlen, "rover.fmu: rover \"%s\": %s", rover, lerr);
        return -1;
    }
    return 0;
}

static int start(fmu_inst_t *fi, char *err, size_t errlen)
{
    rover_fmu_t *s = calloc(1, sizeof *s);
    if (s == NULL) {
        snprintf(err, errlen, "rover.fmu: out of memory");
        return -1;
    }
    fi->state = s;
    if (make_scenario(fi, &s->sc, err, errlen) != 0) {
        return -1;
    }
    harness_options_default(&s->opt);
    snprintf(s->log_dir, sizeof s->log_dir, "%s", fmu_str(fi, P_LOG));
    s->opt.out_dir = s->log_dir[0] != '\0' ? s->log_dir : NULL;
    s->opt.quiet = true;
    char herr[512];
    if (harness_session_open(&s->sc, &s->opt, &s->session, herr, sizeof herr) != 0) {
        snprintf(err, errlen, "rover.fmu: %s", herr);
        return -1;
    }
    plant_truth_t t;
    plant_truth(harness_session_plant(s->session), &t);
    s->heading = s->last_yaw = t.yaw_rad;
    write_outputs(fi);
    return 0;
}

static void manoeuvre_of(const double *in, loco_manoeuvre_t *m)
{
    memset(m, 0, sizeof *m);
    m->kind = (loco_manoeuvre_kind_t)(int)in[0];
    m->speed_mps = (float)in[IN_SPEED - IN_MAN];
    m->heading_rad = (float)in[IN_HEADING - IN_MAN];
    m->crab_angle_rad = (float)in[IN_CRAB - IN_MAN];
    m->yaw_rate_radps = (float)in[IN_YAW_RATE - IN_MAN];
    m->icr_x_m = (float)in[IN_ICR_X - IN_MAN];
    m->icr_y_m = (float)in[IN_ICR_Y - IN_MAN];
    m->control_x_m = (float)in[IN_CTRL_X - IN_MAN];
    m->control_y_m = (float)in[IN_CTRL_Y - IN_MAN];
    m->end_rotation_rad = (float)in[IN_ROTATION - IN_MAN];
    m->end_distance_m = (float)in[IN_DISTANCE - IN_MAN];
}

/* Input changes at tick k as OBC script entries of that time: the enable
 * edge first, then the manoeuvre (the order of a script's entries). */
static int queue_inputs(fmu_inst_t *fi, rover_fmu_t *s, uint64_t k, char *err, size_t errlen)
{
    obc_cmd_t c;
    memset(&c, 0, sizeof c);
    c.at_ns = k * 1000000ULL;
    c.at_s = (double)k * 1e-3;
    obc_emu_t *obc = harness_session_obc(s->session);
    const bool en = fi->val[IN_ENABLE] != 0.0;
    int rc = 0;
    if (en != s->enabled) {
        c.kind = OBC_CMD_NODE;
        c.node.command = en ? 1U /* CMD_NODE_ENABLE */ : 2U /* CMD_NODE_DISABLE */;
        c.node.sides = OBC_SIDE_ALL;
        c.node.axis = 15U; /* every axis */
        rc |= obc_emu_append(obc, &c);
        s->enabled = en;
    }
    /* Compared as the OBC takes it (floats): an importer's interpolation of a
     * constant input may move it by a rounding step, which is no new command. */
    const double *in = &fi->val[IN_MAN];
    if (!(in[0] >= 0.0 && in[0] <= 6.0 && in[0] == floor(in[0]))) {
        snprintf(err, errlen, "rover.fmu: manoeuvre %g is not one of 0..6", in[0]);
        return -1;
    }
    manoeuvre_of(in, &c.manoeuvre);
    if (memcmp(&c.manoeuvre, &s->applied, sizeof s->applied) != 0) {
        c.kind = OBC_CMD_MANOEUVRE;
        rc |= obc_emu_append(obc, &c);
        s->applied = c.manoeuvre;
    }
    if (rc != 0) {
        snprintf(err, errlen, "rover.fmu: the OBC refused a command at t = %.3f s", c.at_s);
    }
    return rc != 0 ? -1 : 0;
}

static int step(fmu_inst_t *fi, unsigned ms, char *err, size_t errlen)
{
    rover_fmu_t *s = fi->state;
    if (queue_inputs(fi, s, harness_session_ticks(s->session), err, errlen) != 0) {
        return -1;
    }
    char herr[512];
    for (unsigned i = 0; i < ms; i++) {
        if (harness_session_tick(s->session, herr, sizeof herr) != 0) {
            snprintf(err, errlen, "rover.fmu: %s", herr);
            return -1;
        }
    }
    write_outputs(fi);
    return 0;
}

static void stop(fmu_inst_t *fi)
{
    rover_fmu_t *s = fi->state;
    if (s != NULL) {
        harness_session_close(s->session);
        free(s);
    }
    fi->state = NULL;
}

const fmu_model_t fmu_model = {
    .name = "rover",
    .guid = "{6a1f3c2e-0d5b-4f1e-9c47-ade5110d0003}",
    .description = "ade-sil whole rover: two ADEs, the OBC's locomotion control and the ODE plant",
    .n_vars = ROVER_NV,
    .describe = describe,
    .start = start,
    .step = step,
    .stop = stop,
};
