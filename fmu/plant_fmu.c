/*
 * plant_fmu.c — plant.fmu: the ODE rover (plant_ode/include/plant.h) as an
 * FMI 2.0 Co-Simulation unit.
 *
 * Parameters: rover (a name, looked up as resources/rovers/<name>.yaml, or a
 * path ending in .yaml), terrain ("flat", or a scenario file whose terrain:
 * block and start pose are taken: slope, height field, boxes, soil; the
 * scenario's own parser, sil/scenario/scenario.h, so its errors name
 * file:line:col), mu (friction of flat ground), seed (sensor noise). Inputs per wheel and axis
 * (drv, str) as MOTOR_* carries them: current magnitude (A), direction,
 * bridge enable. Outputs: the raw readings of SENSORS_* (integers, as the ADE
 * sees them) and the plant truth (pose, steering, wheel rates, contact
 * forces). Internally the plant advances in 1 ms calls of plant_step, each
 * with the inputs of the communication step, exactly as the harness's tick
 * loop does (harness.h step 5): a step of n ms is n such calls, so sensor
 * noise is drawn as in-process.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmu_model.h"
#include "plant.h"
#include "rover_load.h"
#include "scenario.h"

/* Value references: parameters, inputs, sensor outputs, truth outputs. */
enum { P_ROVER = 0, P_TERRAIN, P_MU, P_SEED, IN0 };
#define IN_FIELDS   3 /* current_a, direction, enable */
#define SEN0        (IN0 + ROVER_WHEELS * 2 * IN_FIELDS)
#define SEN_FIELDS  7
#define POSE0       (SEN0 + ROVER_WHEELS * SEN_FIELDS)
#define POSE_FIELDS 7 /* time, x, y, z, roll, pitch, yaw */
#define WHL0        (POSE0 + POSE_FIELDS)
#define WHL_FIELDS  8
#define PLANT_NV    (WHL0 + ROVER_WHEELS * WHL_FIELDS)

static const char *const kinds[2] = { "drv", "str" };

static void describe_inputs(fmu_var_t *v)
{
    for (int w = 0; w < ROVER_WHEELS; w++) {
        for (int k = 0; k < 2; k++) {
            fmu_var_t *b = &v[IN0 + (w * 2 + k) * IN_FIELDS];
            const char *wn = rover_wheel_names[w];
            fmu_var(&b[0], FMU_REAL, FMU_INPUT, "A", 0.0,
                    "motor current command, magnitude (MOTOR_* Current)", "%s_%s.current", kinds[k], wn);
            fmu_var(&b[1], FMU_BOOLEAN, FMU_INPUT, NULL, 1.0, "true = positive torque (MOTOR_* Dir)",
                    "%s_%s.dir_positive", kinds[k], wn);
            fmu_var(&b[2], FMU_BOOLEAN, FMU_INPUT, NULL, 0.0, "H-bridge on (MOTOR_* Enable)", "%s_%s.enable",
                    kinds[k], wn);
        }
    }
}

static void describe_sensors(fmu_var_t *v)
{
    for (int w = 0; w < ROVER_WHEELS; w++) {
        fmu_var_t *b = &v[SEN0 + w * SEN_FIELDS];
        const char *wn = rover_wheel_names[w];
        fmu_var(&b[0], FMU_INTEGER, FMU_OUTPUT, NULL, 0, "drive encoder, counts (uint16, wraps)",
                "sensors_%s.drv_encoder", wn);
        fmu_var(&b[1], FMU_INTEGER, FMU_OUTPUT, NULL, 0, "steering pot, ADC counts", "sensors_%s.str_pot",
                wn);
        fmu_var(&b[2], FMU_INTEGER, FMU_OUTPUT, NULL, 0, "steering motor rate, counts", "sensors_%s.str_rate",
                wn);
        fmu_var(&b[3], FMU_INTEGER, FMU_OUTPUT, NULL, 0, "drive current, mA", "sensors_%s.drv_current_ma",
                wn);
        fmu_var(&b[4], FMU_INTEGER, FMU_OUTPUT, NULL, 0, "steering current, mA", "sensors_%s.str_current_ma",
                wn);
        fmu_var(&b[5], FMU_INTEGER, FMU_OUTPUT, NULL, 0, "wheel temperature, 0.1 degC", "sensors_%s.temp_dc",
                wn);
        fmu_var(&b[6], FMU_INTEGER, FMU_OUTPUT, NULL, 0, "drive bridge voltage, mV",
                "sensors_%s.drv_voltage_mv", wn);
    }
}

static void describe_truth(fmu_var_t *v)
{
    fmu_var(&v[POSE0 + 0], FMU_REAL, FMU_OUTPUT, "s", 0, "plant time", "truth.time");
    fmu_var(&v[POSE0 + 1], FMU_REAL, FMU_OUTPUT, "m", 0, "rover origin, world x", "truth.x");
    fmu_var(&v[POSE0 + 2], FMU_REAL, FMU_OUTPUT, "m", 0, "rover origin, world y", "truth.y");
    fmu_var(&v[POSE0 + 3], FMU_REAL, FMU_OUTPUT, "m", 0, "rover origin, world z", "truth.z");
    fmu_var(&v[POSE0 + 4], FMU_REAL, FMU_OUTPUT, "rad", 0, "roll (Z-Y-X)", "truth.roll");
    fmu_var(&v[POSE0 + 5], FMU_REAL, FMU_OUTPUT, "rad", 0, "pitch (Z-Y-X)", "truth.pitch");
    fmu_var(&v[POSE0 + 6], FMU_REAL, FMU_OUTPUT, "rad", 0, "yaw (Z-Y-X)", "truth.yaw");
    for (int w = 0; w < ROVER_WHEELS; w++) {
        fmu_var_t *b = &v[WHL0 + w * WHL_FIELDS];
        const char *wn = rover_wheel_names[w];
        fmu_var(&b[0], FMU_REAL, FMU_OUTPUT, "rad", 0, "steering angle", "truth_%s.steer_angle", wn);
        fmu_var(&b[1], FMU_REAL, FMU_OUTPUT, "rad/s", 0, "steering rate", "truth_%s.steer_rate", wn);
        fmu_var(&b[2], FMU_REAL, FMU_OUTPUT, "rad", 0, "wheel angle, unwrapped", "truth_%s.wheel_angle", wn);
        fmu_var(&b[3], FMU_REAL, FMU_OUTPUT, "rad/s", 0, "wheel rate", "truth_%s.wheel_rate", wn);
        fmu_var(&b[4], FMU_REAL, FMU_OUTPUT, "N", 0, "contact normal force", "truth_%s.normal_force", wn);
        fmu_var(&b[5], FMU_REAL, FMU_OUTPUT, "N", 0,
                "contact force along the wheel heading (ground on wheel)", "truth_%s.long_force", wn);
        fmu_var(&b[6], FMU_REAL, FMU_OUTPUT, "N", 0, "contact force along the axle, left of the heading",
                "truth_%s.lat_force", wn);
        fmu_var(&b[7], FMU_REAL, FMU_OUTPUT, "m", 0, "sinkage in soft soil (0 on rigid ground)",
                "truth_%s.sinkage", wn);
    }
}

static void describe(fmu_var_t *v)
{
    fmu_var(&v[P_ROVER], FMU_STRING, FMU_PARAMETER, NULL, 0, "rover name (resources/rovers) or .yaml path",
            "rover");
    v[P_ROVER].start_str = "ivbb";
    fmu_var(&v[P_TERRAIN], FMU_STRING, FMU_PARAMETER, NULL, 0,
            "ground: flat, or a scenario .yaml (absolute path) whose terrain and start pose are used",
            "terrain");
    v[P_TERRAIN].start_str = "flat";
    fmu_var(&v[P_MU], FMU_REAL, FMU_PARAMETER, NULL, 0.8, "wheel-ground Coulomb friction", "mu");
    fmu_var(&v[P_SEED], FMU_INTEGER, FMU_PARAMETER, NULL, 1, "sensor-noise seed", "seed");
    describe_inputs(v);
    describe_sensors(v);
    describe_truth(v);
}

static void write_outputs(fmu_inst_t *fi)
{
    const plant_t *p = fi->state;
    plant_sensors_t s;
    plant_truth_t t;
    plant_sensors(p, &s);
    plant_truth(p, &t);
    double *v = fi->val;
    for (int w = 0; w < ROVER_WHEELS; w++) {
        double *b = &v[SEN0 + w * SEN_FIELDS];
        b[0] = s.drive_encoder[w];
        b[1] = s.steer_pot_adc[w];
        b[2] = s.steer_rate[w];
        b[3] = s.drive_current_ma[w];
        b[4] = s.steer_current_ma[w];
        b[5] = s.temperature_dc[w];
        b[6] = s.drive_voltage_mv[w];
        double *c = &v[WHL0 + w * WHL_FIELDS];
        c[0] = t.steer_angle_rad[w];
        c[1] = t.steer_rate_radps[w];
        c[2] = t.wheel_angle_rad[w];
        c[3] = t.wheel_rate_radps[w];
        c[4] = t.contact[w].normal_force_n;
        c[5] = t.contact[w].long_force_n;
        c[6] = t.contact[w].lat_force_n;
        c[7] = t.contact[w].sinkage_m;
    }
    const double pose[POSE_FIELDS] = { t.time_s,   t.body_pos_m[0], t.body_pos_m[1], t.body_pos_m[2],
                                       t.roll_rad, t.pitch_rad,     t.yaw_rad };
    memcpy(&v[POSE0], pose, sizeof pose);
}

/* The ground and start pose: flat at mu, or a scenario file's terrain and start. */
static int ground_of(const char *name, double mu, plant_terrain_t *t, plant_pose_t *pose, char *err,
                     size_t errlen)
{
    memset(pose, 0, sizeof *pose);
    pose->placement = PLANT_PLACE_SETTLED;
    if (strcmp(name, "flat") == 0) {
        plant_terrain_flat(t, mu);
        return 0;
    }
    const size_t n = strlen(name);
    if (n < 5U || strcmp(name + n - 5U, ".yaml") != 0) {
        snprintf(err, errlen, "plant.fmu: parameter terrain \"%s\": \"flat\" or a scenario .yaml file", name);
        return -1;
    }
    scenario_t *sc = calloc(1, sizeof *sc); /* large: not on the importer's stack */
    char serr[512];
    if (sc == NULL || scenario_load(name, sc, serr, sizeof serr) != 0) {
        snprintf(err, errlen, "plant.fmu: parameter terrain: %s", sc ? serr : "out of memory");
        free(sc);
        return -1;
    }
    *t = sc->terrain; /* self-contained: a height field is named by its path, the plant reads it */
    *pose = sc->start;
    scenario_free(sc);
    free(sc);
    return 0;
}

static int start(fmu_inst_t *fi, char *err, size_t errlen)
{
    char path[FMU_STR_MAX + 32], lerr[512];
    rover_model_t rover;
    if (fmu_rover_path(fi, fmu_str(fi, P_ROVER), path, sizeof path) != 0 ||
        rover_load(path, &rover, lerr, sizeof lerr) != 0) {
        snprintf(err, errlen, "plant.fmu: parameter rover \"%s\": %s", fmu_str(fi, P_ROVER),
                 fmu_str(fi, P_ROVER)[0] ? lerr : "empty");
        return -1;
    }
    const double mu = fi->val[P_MU];
    if (!(mu >= 0.0 && mu <= 5.0) || fi->val[P_SEED] < 0.0) {
        snprintf(err, errlen, "plant.fmu: mu %g (0..5) or seed %g (>= 0) out of range", mu, fi->val[P_SEED]);
        return -1;
    }
    plant_terrain_t terrain;
    plant_pose_t pose;
    if (ground_of(fmu_str(fi, P_TERRAIN), mu, &terrain, &pose, err, errlen) != 0) {
        return -1;
    }
    plant_t *p = NULL;
    if (plant_create(&rover, &terrain, &pose, (uint64_t)fi->val[P_SEED], NULL, &p, lerr, sizeof lerr) != 0) {
        snprintf(err, errlen, "plant.fmu: %s", lerr);
        return -1;
    }
    fi->state = p;
    write_outputs(fi);
    return 0;
}

static void read_cmd(const fmu_inst_t *fi, plant_command_t *cmd)
{
    for (int w = 0; w < ROVER_WHEELS; w++) {
        for (int k = 0; k < 2; k++) {
            const double *b = &fi->val[IN0 + (w * 2 + k) * IN_FIELDS];
            plant_motor_cmd_t *c = k == 0 ? &cmd->drive[w] : &cmd->steer[w];
            c->current_a = b[0];
            c->direction = b[1] != 0.0 ? 1 : 0;
            c->enable = b[2] != 0.0 ? 1 : 0;
        }
    }
}

static int step(fmu_inst_t *fi, unsigned ms, char *err, size_t errlen)
{
    plant_command_t cmd;
    read_cmd(fi, &cmd);
    char perr[512];
    for (unsigned i = 0; i < ms; i++) {
        if (plant_step(fi->state, &cmd, 1e-3, perr, sizeof perr) != 0) {
            snprintf(err, errlen, "plant.fmu at t = %.3f s: %s", fi->time_s + i * 1e-3, perr);
            return -1;
        }
    }
    write_outputs(fi);
    return 0;
}

static void stop(fmu_inst_t *fi)
{
    plant_destroy(fi->state);
    fi->state = NULL;
}

const fmu_model_t fmu_model = {
    .name = "plant",
    .guid = "{6a1f3c2e-0d5b-4f1e-9c47-ade5110d0001}",
    .description = "ade-sil ODE rover plant (motor commands in, raw sensors and truth out)",
    .n_vars = PLANT_NV,
    .describe = describe,
    .start = start,
    .step = step,
    .stop = stop,
};
