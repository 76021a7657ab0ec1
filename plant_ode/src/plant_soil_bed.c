/*
 * plant_soil_bed.c — the single-wheel test bed (plant_soil_bed.h): the rig's
 * bodies and joints, the slip-holding carriage, the motor model on the
 * wheel's hinge and the soil contact, one ODE step at a time.
 */
#include "plant_soil_bed.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <ode/ode.h>

#include "plant_actuators.h"
#include "plant_error.h"
#include "plant_sensors.h"
#include "plant_wheel_soil.h"

/* The sled and the carriage: light, their masses only shape the transients. */
#define BED_SLED_KG      5.0
#define BED_CARRIAGE_KG  5.0
#define BED_FRAME_I_KGM2 0.1
/* The sled's velocity motor: stiff enough that the speed is the target. */
#define BED_SLED_FMAX_N 1e5
/* The drive axis's temperature reading: the bed runs at a room's 20 degC (no thermal model). */
#define BED_TEMPERATURE_C 20.0

struct plant_soil_bed {
    plant_soil_bed_config_t cfg;
    dWorldID world;
    dBodyID sled, carriage, wheel;
    dJointID drive_x, lift_z, axle;
    dGeomID ground, rim;
    dJointGroupID contacts;
    dJointFeedback fb_x;
    plant_wheel_soil_t soil; /* the contact's record, kept from step to step as the plant keeps it */
    plant_actuator_friction_t friction;
    double time_s;
    double angle_rad;
    double current_a;
    double motor_torque_nm;
    bool ode_initialised;
};

static int check_config(const plant_soil_bed_config_t *c, char *err, size_t errlen)
{
    const char *why = NULL;
    if (plant_soil_check(&c->soil, &c->wheel, c->slip, &why) != PLANT_SOIL_OK) {
        return plant_fail(err, errlen, PLANT_EARG, "soil bed: %s", why ? why : "bad soil or wheel");
    }
    if (!(c->load_n > 0.0) || !isfinite(c->load_n) || !(c->slip >= 0.0 && c->slip <= 0.95) ||
        !(c->step_s > 0.0 && c->step_s <= 0.01) || !(c->wheel_kg > 0.0) || !(c->wheel_inertia_kgm2 > 0.0) ||
        !(c->drive.gear_ratio > 0.0) || c->encoder_counts_per_rev == 0U) {
        return plant_fail(err, errlen, PLANT_EARG,
                          "soil bed: load (> 0 N), slip [0, 0.95], step (0, 0.01] s, wheel mass and "
                          "inertia (> 0), gear ratio (> 0) and encoder counts (> 0) must be in range");
    }
    return PLANT_OK;
}

static dBodyID bed_body(dWorldID world, double m, double i_axle, double i_other, double z)
{
    dBodyID b = dBodyCreate(world);
    dMass mass;
    dMassSetParameters(&mass, m, 0.0, 0.0, 0.0, i_other, i_axle, i_other, 0.0, 0.0, 0.0);
    dBodySetMass(b, &mass);
    dBodySetPosition(b, 0.0, 0.0, z);
    return b;
}

static void build_joints(plant_soil_bed_t *b)
{
    const double r = b->cfg.wheel.radius_m;
    b->drive_x = dJointCreateSlider(b->world, 0);
    dJointAttach(b->drive_x, b->sled, 0);
    dJointSetSliderAxis(b->drive_x, 1.0, 0.0, 0.0);
    dJointSetSliderParam(b->drive_x, dParamVel, 0.0);
    dJointSetSliderParam(b->drive_x, dParamFMax, BED_SLED_FMAX_N);
    dJointSetFeedback(b->drive_x, &b->fb_x);
    b->lift_z = dJointCreateSlider(b->world, 0);
    dJointAttach(b->lift_z, b->carriage, b->sled);
    dJointSetSliderAxis(b->lift_z, 0.0, 0.0, 1.0);
    b->axle = dJointCreateHinge(b->world, 0);
    dJointAttach(b->axle, b->carriage, b->wheel);
    dJointSetHingeAnchor(b->axle, 0.0, 0.0, r);
    dJointSetHingeAxis(b->axle, 0.0, 1.0, 0.0);
}

static void build_rig(plant_soil_bed_t *b)
{
    const plant_soil_bed_config_t *c = &b->cfg;
    const double r = c->wheel.radius_m;
    b->world = dWorldCreate();
    b->contacts = dJointGroupCreate(0);
    dWorldSetGravity(b->world, 0.0, 0.0, 0.0);
    b->sled = bed_body(b->world, BED_SLED_KG, BED_FRAME_I_KGM2, BED_FRAME_I_KGM2, r);
    b->carriage = bed_body(b->world, BED_CARRIAGE_KG, BED_FRAME_I_KGM2, BED_FRAME_I_KGM2, r);
    /* The rotor turns with the wheel through the gearbox: N^2 J about the axle (plant_build.c does the same). */
    const double i_axle = c->wheel_inertia_kgm2 + plant_actuator_reflected_inertia_kgm2(&c->drive);
    b->wheel = bed_body(b->world, c->wheel_kg, i_axle, c->wheel_inertia_kgm2, r);
    build_joints(b);
    b->ground = dCreatePlane(0, 0.0, 0.0, 1.0, 0.0);
    b->rim = dCreateCylinder(0, r, c->wheel.width_m);
    dGeomSetBody(b->rim, b->wheel);
    dMatrix3 R;
    dRFromAxisAndAngle(R, 1.0, 0.0, 0.0, -0.5 * M_PI); /* cylinder z onto the axle (y) */
    dGeomSetOffsetRotation(b->rim, R);
}

int plant_soil_bed_create(plant_soil_bed_t **out, const plant_soil_bed_config_t *cfg, char *err,
                          size_t errlen)
{
    if (out == NULL || cfg == NULL) {
        return plant_fail(err, errlen, PLANT_EARG, "soil bed: NULL argument");
    }
    *out = NULL;
    int rc = check_config(cfg, err, errlen);
    if (rc != PLANT_OK) {
        return rc;
    }
    plant_soil_bed_t *b = calloc(1U, sizeof *b);
    if (b == NULL) {
        return plant_fail(err, errlen, PLANT_ENOMEM, "soil bed: out of memory");
    }
    b->cfg = *cfg;
    if (dInitODE2(0) == 0) {
        free(b);
        return plant_fail(err, errlen, PLANT_EODE, "soil bed: dInitODE2 failed");
    }
    b->ode_initialised = true;
    (void)dAllocateODEDataForThread(dAllocateMaskAll);
    build_rig(b);
    b->friction.slipping = true;
    *out = b;
    return PLANT_OK;
}

/* The motor's torque on the wheel for the command at the wheel's present rate (plant_actuators.h). */
static void apply_motor(plant_soil_bed_t *b, const plant_motor_cmd_t *cmd, double rate)
{
    plant_actuator_out_t o;
    plant_actuator_eval(&b->cfg.drive, cmd, rate, &o);
    const double tau = o.torque_nm + plant_actuator_friction_nm(&o, b->angle_rad, rate, &b->friction);
    b->current_a = o.current_a;
    b->motor_torque_nm = tau;
    dBodyAddTorque(b->wheel, 0.0, tau, 0.0);
    dBodyAddTorque(b->carriage, 0.0, -tau, 0.0); /* the motor's housing reacts on the carriage */
}

int plant_soil_bed_step(plant_soil_bed_t *b, const plant_motor_cmd_t *cmd)
{
    if (b == NULL || cmd == NULL || plant_actuator_check_command(cmd) != PLANT_OK) {
        return PLANT_EARG;
    }
    const plant_soil_bed_config_t *c = &b->cfg;
    const double rate = dBodyGetAngularVel(b->wheel)[1];
    /* Hold the slip against the wheel's measured rate, as the rig's carriage drive does. */
    dJointSetSliderParam(b->drive_x, dParamVel, (1.0 - c->slip) * c->wheel.radius_m * rate);
    dBodyAddForce(b->carriage, 0.0, 0.0, -c->load_n);
    apply_motor(b, cmd, rate);
    dContactGeom g[2];
    const int n = dCollide(b->rim, b->ground, 1, g, sizeof g[0]);
    dJointGroupEmpty(b->contacts);
    if (n > 0) {
        const double axle[3] = { 0.0, 1.0, 0.0 };
        const plant_wheel_soil_ctx_t ctx = { &c->soil, &c->wheel, b->world, b->contacts };
        plant_wheel_soil_apply(&ctx, b->wheel, axle, &g[0], &b->soil);
    } else {
        b->soil.active = false;
    }
    (void)dWorldStep(b->world, c->step_s);
    b->time_s += c->step_s;
    b->angle_rad += dBodyGetAngularVel(b->wheel)[1] * c->step_s;
    return PLANT_OK;
}

void plant_soil_bed_state(const plant_soil_bed_t *b, plant_soil_bed_state_t *out)
{
    memset(out, 0, sizeof *out);
    out->time_s = b->time_s;
    out->wheel_angle_rad = b->angle_rad;
    out->wheel_rate_radps = dBodyGetAngularVel(b->wheel)[1];
    out->carriage_mps = dBodyGetLinearVel(b->sled)[0];
    out->current_a = b->current_a;
    out->motor_torque_nm = b->motor_torque_nm;
    out->drawbar_pull_n = -b->fb_x.f1[0]; /* the sled's motor holds the speed against DP */
    out->sinkage_m = b->cfg.wheel.radius_m - dBodyGetPosition(b->wheel)[2];
    if (b->soil.active) {
        out->slip = b->soil.slip;
        out->soil_torque_nm = b->soil.torque_nm;
        out->soil_normal_n = b->soil.normal_n;
    }
}

void plant_soil_bed_sensors(const plant_soil_bed_t *b, plant_soil_bed_sensors_t *out)
{
    const rover_actuator_t *a = &b->cfg.drive;
    const double rate = dBodyGetAngularVel(b->wheel)[1];
    out->encoder_counts =
        plant_sensor_encoder_counts(a->gear_ratio * b->angle_rad, b->cfg.encoder_counts_per_rev);
    out->current_ma = plant_sensor_sat_i16(1000.0 * b->current_a);
    out->voltage_mv = plant_sensor_sat_i16(1000.0 * plant_sensor_drive_voltage_v(a, b->current_a, rate));
    out->temperature_dc = plant_sensor_sat_i16(10.0 * BED_TEMPERATURE_C);
}

void plant_soil_bed_destroy(plant_soil_bed_t *b)
{
    if (b == NULL) {
        return;
    }
    dGeomDestroy(b->rim);
    dGeomDestroy(b->ground);
    dJointGroupDestroy(b->contacts);
    dWorldDestroy(b->world);
    if (b->ode_initialised) {
        dCloseODE();
    }
    free(b);
}
