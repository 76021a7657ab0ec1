/*
 * plant.c — plant lifecycle, stepping, contacts and truth (see plant.h).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plant_internal.h"
#include "plant_sensors.h"

/* ODE's generator state every plant starts from: a constant, so the physics
 * never depends on the plant seed (which only drives sensor noise). */
#define PLANT_ODE_RAND_SEED 0x5eedUL

int plant_fail(char *err, size_t errlen, int code, const char *fmt, ...)
{
    if (err != NULL && errlen > 0U) {
        va_list ap;
        va_start(ap, fmt);
        (void)vsnprintf(err, errlen, fmt, ap);
        va_end(ap);
    }
    return code;
}

void plant_terrain_flat(plant_terrain_t *t, double mu)
{
    memset(t, 0, sizeof *t);
    t->ground = PLANT_GROUND_FLAT;
    t->mu = mu;
    t->cell_m = 0.1;
    t->height_scale_m = 1.0;
}

void plant_options_default(plant_options_t *o)
{
    memset(o, 0, sizeof *o);
    o->step_s = 1e-3;
    o->stepper = PLANT_STEPPER_QUICK;
    /* 5 sweeps of plain Gauss-Seidel (bench/README.md, "Solver settings"):
     * up to 8 iterations ODE 0.16 sweeps the rows in one fixed order (it
     * reshuffles them at iterations 8 and 16), which leaves no drift at rest;
     * over-relaxation (ODE's 1.3) overshoots the bounded contact rows. */
    o->quickstep_iterations = 5;
    o->quickstep_sor_w = 1.0;
    o->contacts_per_wheel = 2;
    o->merge_contacts = true;
    o->contact_stiffness_npm = 1e6;
    o->contact_damping_nspm = 5e3;
    o->body_fixed = false;
}

static int check_options(const plant_options_t *o, char *err, size_t errlen)
{
    if (!(o->step_s >= 1e-5 && o->step_s <= 0.05)) {
        return plant_fail(err, errlen, PLANT_EARG, "plant: step_s %g outside [1e-5, 0.05] s", o->step_s);
    }
    if (o->quickstep_iterations < 1 || o->quickstep_iterations > 1000) {
        return plant_fail(err, errlen, PLANT_EARG, "plant: quickstep_iterations %d outside 1..1000",
                          o->quickstep_iterations);
    }
    if (!(o->quickstep_sor_w > 0.0 && o->quickstep_sor_w < 2.0)) {
        return plant_fail(err, errlen, PLANT_EARG, "plant: quickstep_sor_w %g outside (0, 2)",
                          o->quickstep_sor_w);
    }
    if (o->contacts_per_wheel < 1 || o->contacts_per_wheel > PLANT_MAX_CONTACTS_PER_WHEEL) {
        return plant_fail(err, errlen, PLANT_EARG, "plant: contacts_per_wheel %d outside 1..%d",
                          o->contacts_per_wheel, PLANT_MAX_CONTACTS_PER_WHEEL);
    }
    if (!(o->contact_stiffness_npm > 0.0 && o->contact_stiffness_npm < 1e12) ||
        !(o->contact_damping_nspm >= 0.0 && o->contact_damping_nspm < 1e12)) {
        return plant_fail(err, errlen, PLANT_EARG,
                          "plant: contact stiffness must be in (0, 1e12) N/m, damping in [0, 1e12) N·s/m");
    }
    switch (o->stepper) {
    case PLANT_STEPPER_QUICK:
    case PLANT_STEPPER_DIRECT:
        return PLANT_OK;
    default:
        return plant_fail(err, errlen, PLANT_EARG, "plant: unknown stepper %d", (int)o->stepper);
    }
}

static int check_pose(const plant_pose_t *pose, char *err, size_t errlen)
{
    if (!isfinite(pose->x_m) || !isfinite(pose->y_m) || !isfinite(pose->yaw_rad)) {
        return plant_fail(err, errlen, PLANT_EARG, "plant: initial pose must be finite");
    }
    switch (pose->placement) {
    case PLANT_PLACE_SETTLED:
        return PLANT_OK;
    case PLANT_PLACE_DROP:
        if (!(pose->drop_height_m >= 0.0 && pose->drop_height_m <= 10.0)) {
            return plant_fail(err, errlen, PLANT_EARG, "plant: drop_height_m %g outside [0, 10]",
                              pose->drop_height_m);
        }
        return PLANT_OK;
    default:
        return plant_fail(err, errlen, PLANT_EARG, "plant: unknown placement %d", (int)pose->placement);
    }
}

static void setup_world(plant_t *p)
{
    p->world = dWorldCreate();
    dWorldSetGravity(p->world, 0.0, 0.0, -p->cfg.gravity_mps2);
    dWorldSetQuickStepNumIterations(p->world, p->opt.quickstep_iterations);
    dWorldSetQuickStepW(p->world, p->opt.quickstep_sor_w);
    dWorldSetAutoDisableFlag(p->world, 0);
    /* A thin allowed penetration keeps resting contacts from flickering. */
    dWorldSetContactSurfaceLayer(p->world, 1e-4);
    p->contact_group = dJointGroupCreate(0);
}

/* The soil wheel of a soil terrain (the rover's wheel, the default c1, c2),
 * checked with the soil itself against the model's ranges (plant_soil.h). */
static int setup_soil(plant_t *p, char *err, size_t errlen)
{
    if (!p->terrain.desc.soil_on) {
        return PLANT_OK;
    }
    p->soil_wheel.radius_m = p->cfg.geometry.wheel_radius_m;
    p->soil_wheel.width_m = p->cfg.geometry.wheel_width_m;
    p->soil_wheel.c1 = PLANT_SOIL_C1;
    p->soil_wheel.c2 = PLANT_SOIL_C2;
    const char *why = NULL;
    if (plant_soil_check(&p->terrain.desc.soil, &p->soil_wheel, 0.0, &why) != PLANT_SOIL_OK) {
        return plant_fail(err, errlen, PLANT_ETERRAIN, "plant: terrain soil '%s': %s",
                          p->terrain.desc.soil.name, why);
    }
    return PLANT_OK;
}

int plant_create(const rover_model_t *cfg, const plant_terrain_t *terrain, const plant_pose_t *pose,
                 uint64_t seed, const plant_options_t *opt, plant_t **out, char *err, size_t errlen)
{
    if (out == NULL) {
        return plant_fail(err, errlen, PLANT_EARG, "plant: NULL output pointer");
    }
    *out = NULL;
    if (cfg == NULL || terrain == NULL || pose == NULL) {
        return plant_fail(err, errlen, PLANT_EARG, "plant: NULL configuration, terrain or pose");
    }
    plant_options_t o;
    if (opt != NULL) {
        o = *opt;
    } else {
        plant_options_default(&o);
    }
    int rc = check_options(&o, err, errlen);
    if (rc == PLANT_OK) {
        rc = check_pose(pose, err, errlen);
    }
    if (rc != PLANT_OK) {
        return rc;
    }
    plant_t *p = calloc(1U, sizeof *p);
    if (p == NULL) {
        return plant_fail(err, errlen, PLANT_ENOMEM, "plant: out of memory");
    }
    p->cfg = *cfg;
    p->opt = o;
    /* ODE counts its initialisations, so each plant holds one reference. */
    if (dInitODE2(0) == 0) {
        free(p);
        return plant_fail(err, errlen, PLANT_EODE, "plant: dInitODE2 failed");
    }
    p->ode_initialised = true;
    (void)dAllocateODEDataForThread(dAllocateMaskAll);
    rc = plant_terrain_build(&p->terrain, terrain, err, errlen);
    if (rc == PLANT_OK) {
        rc = setup_soil(p, err, errlen);
    }
    if (rc != PLANT_OK) {
        plant_destroy(p);
        return rc;
    }
    setup_world(p);
    rc = plant_build_rover(p, pose, err, errlen);
    if (rc != PLANT_OK) {
        plant_destroy(p);
        return rc;
    }
    p->ode_rand_state = PLANT_ODE_RAND_SEED;
    plant_noise_seed(&p->rng, seed);
    for (int w = 0; w < ROVER_WHEELS; w++) {
        p->temperature_c[w] = cfg->sensors.ambient_temperature_c;
        p->wheel_raw_prev_rad[w] = -dJointGetHinge2Angle2(p->wheel_joint[w]);
        p->steer_friction[w].anchor_rad = dJointGetHinge2Angle1(p->wheel_joint[w]);
        p->drive_friction[w].anchor_rad = 0.0;
    }
    plant_update_truth(p);
    plant_sensors_sample(&p->cfg, &p->truth, p->wheel_angle_rad, &p->rng, &p->sensors);
    *out = p;
    return PLANT_OK;
}

void plant_destroy(plant_t *p)
{
    if (p == NULL) {
        return;
    }
    for (int w = 0; w < ROVER_WHEELS; w++) {
        if (p->wheel_geom[w] != NULL) {
            dGeomDestroy(p->wheel_geom[w]);
        }
    }
    plant_terrain_free(&p->terrain);
    if (p->contact_group != NULL) {
        dJointGroupDestroy(p->contact_group);
    }
    if (p->world != NULL) {
        dWorldDestroy(p->world);
    }
    if (p->ode_initialised) {
        dCloseODE();
    }
    free(p);
}

/* ---------------------------------------------------------------- contacts */

static bool aabb_overlap(dGeomID a, dGeomID b)
{
    dReal aa[6];
    dReal bb[6];
    dGeomGetAABB(a, aa);
    dGeomGetAABB(b, bb);
    return aa[0] <= bb[1] && bb[0] <= aa[1] && aa[2] <= bb[3] && bb[2] <= aa[3] && aa[4] <= bb[5] &&
           bb[4] <= aa[5];
}

/* Keeps the deepest contacts when the terrain geoms together return more. */
static void keep_contact(plant_t *p, int w, const dContactGeom *c)
{
    int max = p->opt.contacts_per_wheel;
    if (p->n_contacts[w] < max) {
        p->contact_geom[w][p->n_contacts[w]++] = *c;
        return;
    }
    int shallowest = 0;
    for (int k = 1; k < max; k++) {
        if (p->contact_geom[w][k].depth < p->contact_geom[w][shallowest].depth) {
            shallowest = k;
        }
    }
    if (c->depth > p->contact_geom[w][shallowest].depth) {
        p->contact_geom[w][shallowest] = *c;
    }
}

static void wheel_axle(const plant_t *p, int w, double axle[3])
{
    const dReal *r = dBodyGetRotation(p->wheel[w]);
    axle[0] = r[1];
    axle[1] = r[5];
    axle[2] = r[9];
}

static void cross(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

static double dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void normalise(double v[3])
{
    double n = sqrt(dot(v, v));
    if (n > 1e-12) {
        v[0] /= n;
        v[1] /= n;
        v[2] /= n;
    }
}

/*
 * Merges the contact points of one wheel that lie on one surface (normals
 * within about 10 degrees) into a single point at their centre, with the mean
 * normal and the largest depth. A rigid cylinder on a plane touches along a
 * line and ODE reports its two end points: that puts the whole load on the
 * wheel's edges and gives a scrub torque about the steering axis with a moment
 * arm of half the wheel width, far more than a tyre whose load spreads across
 * its width (seen as a 5 % yaw-rate deficit in a point turn). Points on
 * different surfaces (ground and a step edge) stay separate.
 */
static void merge_contacts(plant_t *p, int w)
{
    int n = p->n_contacts[w];
    dContactGeom *c = p->contact_geom[w];
    for (int a = 0; a < n; a++) {
        double pos[3] = { c[a].pos[0], c[a].pos[1], c[a].pos[2] };
        double nrm[3] = { c[a].normal[0], c[a].normal[1], c[a].normal[2] };
        double na[3] = { c[a].normal[0], c[a].normal[1], c[a].normal[2] };
        dReal depth = c[a].depth;
        int members = 1;
        for (int b = a + 1; b < n;) {
            double nb[3] = { c[b].normal[0], c[b].normal[1], c[b].normal[2] };
            if (dot(na, nb) > 0.985) {
                for (int i = 0; i < 3; i++) {
                    pos[i] += c[b].pos[i];
                    nrm[i] += c[b].normal[i];
                }
                depth = c[b].depth > depth ? c[b].depth : depth;
                members++;
                c[b] = c[n - 1];
                n--;
            } else {
                b++;
            }
        }
        if (members > 1) {
            normalise(nrm);
            for (int i = 0; i < 3; i++) {
                c[a].pos[i] = (dReal)(pos[i] / members);
                c[a].normal[i] = (dReal)nrm[i];
            }
            c[a].depth = depth;
        }
    }
    p->n_contacts[w] = n;
}

/* Terrain geom g is soil (the ground of a soil terrain; boxes stay rigid). */
static bool soil_geom(const plant_t *p, size_t g)
{
    return p->terrain.desc.soil_on && g == 0U && p->terrain.desc.ground != PLANT_GROUND_NONE;
}

/* The wheel's contact with the soil ground as one point (the deepest depth,
 * the mean normal and point of what ODE reports: a sunk cylinder touches the
 * plane along a line, a height field in a few cells), then the soil forces
 * (plant_wheel_soil.h) on it. */
static void soil_contact(plant_t *p, int w, dGeomID ground)
{
    dContactGeom buf[PLANT_MAX_CONTACTS_PER_WHEEL];
    int n = dCollide(p->wheel_geom[w], ground, p->opt.contacts_per_wheel, buf, sizeof buf[0]);
    if (n <= 0) {
        return;
    }
    dContactGeom one = buf[0];
    double nrm[3] = { 0.0, 0.0, 0.0 };
    double pos[3] = { 0.0, 0.0, 0.0 };
    for (int k = 0; k < n; k++) {
        for (int i = 0; i < 3; i++) {
            nrm[i] += buf[k].normal[i];
            pos[i] += buf[k].pos[i];
        }
        one.depth = buf[k].depth > one.depth ? buf[k].depth : one.depth;
    }
    normalise(nrm);
    for (int i = 0; i < 3; i++) {
        one.normal[i] = (dReal)nrm[i];
        one.pos[i] = (dReal)(pos[i] / n);
    }
    double axle[3];
    wheel_axle(p, w, axle);
    const plant_wheel_soil_ctx_t ctx = { &p->terrain.desc.soil, &p->soil_wheel, p->world, p->contact_group };
    plant_wheel_soil_apply(&ctx, p->wheel[w], axle, &one, &p->soil[w]);
}

static void make_contact_joints(plant_t *p)
{
    double h = p->opt.step_s;
    double kp = p->opt.contact_stiffness_npm;
    double kd = p->opt.contact_damping_nspm;
    for (int w = 0; w < ROVER_WHEELS; w++) {
        p->n_contacts[w] = 0;
        p->soil[w].active = false;
        for (size_t g = 0; g < p->terrain.n_geoms; g++) {
            dGeomID tg = p->terrain.geoms[g];
            if (!aabb_overlap(p->wheel_geom[w], tg)) {
                continue;
            }
            if (soil_geom(p, g)) {
                soil_contact(p, w, tg);
                continue;
            }
            dContactGeom buf[PLANT_MAX_CONTACTS_PER_WHEEL];
            int n = dCollide(p->wheel_geom[w], tg, p->opt.contacts_per_wheel, buf, sizeof buf[0]);
            for (int k = 0; k < n; k++) {
                keep_contact(p, w, &buf[k]);
            }
        }
        if (!p->soil[w].active) {
            p->soil[w].cache.valid = false; /* off the soil: no prediction from before */
        }
        if (p->opt.merge_contacts) {
            merge_contacts(p, w);
        }
        int n = p->n_contacts[w];
        if (n == 0) {
            continue;
        }
        /* The wheel's stiffness is shared by its contact points. */
        double erp = h * kp / (h * kp + kd);
        double cfm = (double)n / (h * kp + kd);
        double axle[3];
        wheel_axle(p, w, axle);
        for (int k = 0; k < n; k++) {
            dContact c;
            memset(&c, 0, sizeof c);
            c.geom = p->contact_geom[w][k];
            c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM | dContactFDir1;
            c.surface.mu = p->terrain.desc.mu;
            c.surface.soft_erp = erp;
            c.surface.soft_cfm = cfm;
            double nrm[3] = { c.geom.normal[0], c.geom.normal[1], c.geom.normal[2] };
            double heading[3];
            cross(axle, nrm, heading);
            normalise(heading);
            c.fdir1[0] = heading[0];
            c.fdir1[1] = heading[1];
            c.fdir1[2] = heading[2];
            dJointID j = dJointCreateContact(p->world, p->contact_group, &c);
            dJointAttach(j, p->wheel[w], 0);
            memset(&p->feedback[w][k], 0, sizeof p->feedback[w][k]);
            dJointSetFeedback(j, &p->feedback[w][k]);
        }
    }
}

/* ---------------------------------------------------------------- stepping */

static void apply_actuators(plant_t *p, const plant_command_t *cmd)
{
    for (int w = 0; w < ROVER_WHEELS; w++) {
        dJointID j = p->wheel_joint[w];
        plant_actuator_out_t *so = &p->steer_out[w];
        plant_actuator_out_t *dr = &p->drive_out[w];
        double steer_rate = dJointGetHinge2Angle1Rate(j);
        double wheel_rate = dJointGetHinge2Angle2Rate(j);
        plant_actuator_eval(&p->cfg.steer, &cmd->steer[w], steer_rate, so);
        plant_actuator_eval(&p->cfg.drive, &cmd->drive[w], wheel_rate, dr);
        double fs =
            plant_actuator_friction_nm(so, dJointGetHinge2Angle1(j), steer_rate, &p->steer_friction[w]);
        double fd = plant_actuator_friction_nm(dr, p->wheel_angle_rad[w], wheel_rate, &p->drive_friction[w]);
        dJointAddHinge2Torques(j, so->torque_nm + fs, dr->torque_nm + fd);
        plant_faults_joint(p, w);
    }
}

static void unwrap_wheels(plant_t *p)
{
    for (int w = 0; w < ROVER_WHEELS; w++) {
        /* ODE 0.16 reports hinge-2 angle 2 with the opposite sign of its
         * rate (checked by test_plant_motor); the rate is the reference. */
        double raw = -dJointGetHinge2Angle2(p->wheel_joint[w]);
        double d = raw - p->wheel_raw_prev_rad[w];
        d -= 2.0 * M_PI * floor((d + M_PI) / (2.0 * M_PI));
        p->wheel_angle_rad[w] += d;
        p->wheel_raw_prev_rad[w] = raw;
    }
}

static void heat(plant_t *p, double dt)
{
    const rover_model_t *c = &p->cfg;
    for (int w = 0; w < ROVER_WHEELS; w++) {
        double id = p->drive_out[w].current_a;
        double is = p->steer_out[w].current_a;
        double power = id * id * c->drive.winding_resistance_ohm + is * is * c->steer.winding_resistance_ohm;
        p->temperature_c[w] = plant_thermal_step_c(
            p->temperature_c[w], power, c->sensors.ambient_temperature_c,
            c->sensors.thermal_resistance_k_per_w, c->sensors.thermal_time_constant_s, dt);
    }
}

static void world_step(plant_t *p)
{
    dJointGroupEmpty(p->contact_group);
    make_contact_joints(p);
    /* ODE's generator is process-global: give it this plant's state. */
    dRandSetSeed(p->ode_rand_state);
    if (p->opt.stepper == PLANT_STEPPER_DIRECT) {
        (void)dWorldStep(p->world, p->opt.step_s);
    } else {
        (void)dWorldQuickStep(p->world, p->opt.step_s);
    }
    p->ode_rand_state = dRandGetSeed();
}

static bool finite3(const dReal *v)
{
    return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

static bool state_finite(const plant_t *p)
{
    bool ok = finite3(dBodyGetPosition(p->body)) && finite3(dBodyGetLinearVel(p->body));
    for (int w = 0; w < ROVER_WHEELS && ok; w++) {
        ok = finite3(dBodyGetPosition(p->wheel[w])) && finite3(dBodyGetAngularVel(p->wheel[w]));
    }
    return ok;
}

static void one_step(plant_t *p, const plant_command_t *cmd)
{
    apply_actuators(p, cmd);
    world_step(p);
    unwrap_wheels(p);
    heat(p, p->opt.step_s);
}

/* Half-step sampling (plant.h): the first call of a pair steps ODE and reports
 * the joint angles half-way, the second reports the end of the step. */
static void half_step(plant_t *p, const plant_command_t *cmd, double dt_s)
{
    p->time_s += dt_s;
    if (p->half_pending) {
        p->half_pending = false;
        plant_update_truth(p);
        return;
    }
    const plant_truth_t start = p->truth; /* the end of the last step: exact */
    one_step(p, cmd);
    p->half_pending = true;
    plant_update_truth(p);
    plant_truth_t *t = &p->truth;
    for (int b = 0; b < N_BOGIES; b++) {
        t->bogie_angle_rad[b] = 0.5 * (start.bogie_angle_rad[b] + t->bogie_angle_rad[b]);
    }
    for (int w = 0; w < ROVER_WHEELS; w++) {
        t->steer_angle_rad[w] = 0.5 * (start.steer_angle_rad[w] + t->steer_angle_rad[w]);
        t->wheel_angle_rad[w] = 0.5 * (start.wheel_angle_rad[w] + t->wheel_angle_rad[w]);
    }
}

int plant_step(plant_t *p, const plant_command_t *cmd, double dt_s, char *err, size_t errlen)
{
    if (p == NULL) {
        return plant_fail(err, errlen, PLANT_EARG, "plant: NULL plant");
    }
    plant_command_t off;
    if (cmd == NULL) {
        memset(&off, 0, sizeof off);
        cmd = &off;
    }
    const bool half = isfinite(dt_s) && fabs(2.0 * dt_s - p->opt.step_s) <= 1e-12;
    double n_real = dt_s / p->opt.step_s;
    double n_round = round(n_real);
    if (!half &&
        (!isfinite(dt_s) || n_round < 1.0 || n_round > 1e7 || fabs(n_round * p->opt.step_s - dt_s) > 1e-9)) {
        return plant_fail(err, errlen, PLANT_EARG, "plant: dt %g s is not a positive multiple of %g s", dt_s,
                          p->opt.step_s);
    }
    if (!half && p->half_pending) {
        return plant_fail(err, errlen, PLANT_EARG,
                          "plant: dt %g s after a half step: ODE is half a step ahead, step %g s first", dt_s,
                          0.5 * p->opt.step_s);
    }
    for (int w = 0; w < ROVER_WHEELS; w++) {
        if (plant_actuator_check_command(&cmd->drive[w]) != PLANT_OK ||
            plant_actuator_check_command(&cmd->steer[w]) != PLANT_OK) {
            return plant_fail(err, errlen, PLANT_EARG,
                              "plant: wheel %d command rejected (current must be finite and >= 0, "
                              "direction and enable 0 or 1)",
                              w);
        }
    }
    if (half) {
        half_step(p, cmd, dt_s);
    } else {
        long n = (long)n_round;
        for (long k = 0; k < n; k++) {
            one_step(p, cmd);
            p->time_s += p->opt.step_s;
        }
    }
    if (!state_finite(p)) {
        return plant_fail(err, errlen, PLANT_EUNSTABLE, "plant: simulation became non-finite at t = %g s",
                          p->time_s);
    }
    if (!half) {
        plant_update_truth(p);
    }
    plant_sensors_sample(&p->cfg, &p->truth, p->truth.wheel_angle_rad, &p->rng, &p->sensors);
    plant_faults_sensors(p);
    return PLANT_OK;
}

/* ---------------------------------------------------------------- truth */

static void rigid_contact_truth(const plant_t *p, int w, plant_contact_t *c)
{
    int n = p->n_contacts[w];
    c->in_contact = n > 0;
    if (n == 0) {
        return;
    }
    double f[3] = { 0.0, 0.0, 0.0 };
    double nrm[3] = { 0.0, 0.0, 0.0 };
    for (int k = 0; k < n; k++) {
        for (int i = 0; i < 3; i++) {
            f[i] += p->feedback[w][k].f1[i];
            nrm[i] += p->contact_geom[w][k].normal[i];
        }
    }
    normalise(nrm);
    double axle[3];
    wheel_axle(p, w, axle);
    double heading[3];
    cross(axle, nrm, heading);
    normalise(heading);
    double lateral[3];
    cross(nrm, heading, lateral);
    memcpy(c->force_world_n, f, sizeof f);
    c->normal_force_n = dot(f, nrm);
    c->long_force_n = dot(f, heading);
    c->lat_force_n = dot(f, lateral);
    const dReal *v = dBodyGetLinearVel(p->wheel[w]);
    const dReal *om = dBodyGetAngularVel(p->wheel[w]);
    double vv[3] = { v[0], v[1], v[2] };
    double ov[3] = { om[0], om[1], om[2] };
    double v_long = dot(vv, heading);
    double v_lat = dot(vv, lateral);
    double roll_speed = dot(ov, axle) * p->cfg.geometry.wheel_radius_m;
    double ref = fmax(fabs(roll_speed), fabs(v_long));
    c->slip_ratio = ref > 1e-6 ? (roll_speed - v_long) / ref : 0.0;
    c->slip_angle_rad = (fabs(v_long) + fabs(v_lat)) > 1e-6 ? atan2(v_lat, fabs(v_long)) : 0.0;
}

/* Adds what the soil did to wheel w (terrain soil_on) to its contact truth:
 * forces summed with any rigid (box) contact's, slip and slip angle the soil
 * model's. */
static void soil_truth(const plant_t *p, int w, plant_contact_t *c)
{
    const plant_wheel_soil_t *s = &p->soil[w];
    if (!s->active) {
        return;
    }
    c->in_contact = true;
    c->normal_force_n += s->normal_n;
    c->long_force_n += s->long_n;
    c->lat_force_n += s->lat_n;
    for (int i = 0; i < 3; i++) {
        c->force_world_n[i] += s->force_world_n[i];
    }
    c->slip_ratio = s->slip;
    c->slip_angle_rad = s->slip_angle_rad;
    c->sinkage_m = s->sinkage_m;
}

static void contact_truth(const plant_t *p, int w, plant_contact_t *c)
{
    memset(c, 0, sizeof *c);
    rigid_contact_truth(p, w, c);
    if (p->terrain.desc.soil_on) {
        soil_truth(p, w, c);
    }
}

static void body_truth(const plant_t *p, plant_truth_t *t)
{
    const rover_model_t *c = &p->cfg;
    dVector3 origin;
    dBodyGetRelPointPos(p->body, 0.0, 0.0, -c->geometry.body_cm_z_m, origin);
    dVector3 vel;
    dBodyGetPointVel(p->body, origin[0], origin[1], origin[2], vel);
    const dReal *q = dBodyGetQuaternion(p->body);
    const dReal *r = dBodyGetRotation(p->body);
    const dReal *om = dBodyGetAngularVel(p->body);
    for (int i = 0; i < 3; i++) {
        t->body_pos_m[i] = origin[i];
        t->body_vel_mps[i] = vel[i];
        t->body_angvel_radps[i] = om[i];
    }
    for (int i = 0; i < 4; i++) {
        t->body_quat[i] = q[i];
    }
    t->yaw_rad = atan2(r[4], r[0]);
    t->pitch_rad = asin(fmax(-1.0, fmin(1.0, -r[8])));
    t->roll_rad = atan2(r[9], r[10]);
    double m_total = 0.0;
    double cm[3] = { 0.0, 0.0, 0.0 };
    dBodyID all[1 + N_BOGIES + ROVER_WHEELS];
    all[0] = p->body;
    for (int b = 0; b < N_BOGIES; b++) {
        all[1 + b] = p->bogie[b];
    }
    for (int w = 0; w < ROVER_WHEELS; w++) {
        all[1 + N_BOGIES + w] = p->wheel[w];
    }
    for (size_t k = 0; k < sizeof all / sizeof all[0]; k++) {
        dMass m;
        dBodyGetMass(all[k], &m);
        const dReal *pos = dBodyGetPosition(all[k]);
        for (int i = 0; i < 3; i++) {
            cm[i] += m.mass * pos[i];
        }
        m_total += m.mass;
    }
    for (int i = 0; i < 3; i++) {
        t->cm_pos_m[i] = cm[i] / m_total;
    }
}

/* Every step keeps the joint-level truth the sensors are sampled from; the
 * body pose, CM and contact figures (atan2, asin, ten dBodyGetMass, slip) are
 * computed only when plant_truth() asks, from the same ODE state, so the values
 * are the same and a 1 kHz loop that records at 100 Hz does not pay for them
 * every step (about 3 % of the SIL loop, bench/README.md). */
void plant_update_truth(plant_t *p)
{
    plant_truth_t *t = &p->truth;
    t->time_s = p->time_s;
    for (int b = 0; b < N_BOGIES; b++) {
        t->bogie_angle_rad[b] = dJointGetHingeAngle(p->pivot[b]);
    }
    for (int w = 0; w < ROVER_WHEELS; w++) {
        dJointID j = p->wheel_joint[w];
        t->steer_angle_rad[w] = dJointGetHinge2Angle1(j);
        t->steer_rate_radps[w] = dJointGetHinge2Angle1Rate(j);
        t->wheel_angle_rad[w] = p->wheel_angle_rad[w];
        t->wheel_rate_radps[w] = dJointGetHinge2Angle2Rate(j);
        t->drive_current_a[w] = p->drive_out[w].current_a;
        t->steer_current_a[w] = p->steer_out[w].current_a;
        t->drive_torque_nm[w] = p->drive_out[w].torque_nm;
        t->steer_torque_nm[w] = p->steer_out[w].torque_nm;
        t->temperature_c[w] = p->temperature_c[w];
    }
}

void plant_sensors(const plant_t *p, plant_sensors_t *out)
{
    *out = p->sensors;
}

void plant_truth(const plant_t *p, plant_truth_t *out)
{
    *out = p->truth;
    body_truth(p, out);
    for (int w = 0; w < ROVER_WHEELS; w++) {
        contact_truth(p, w, &out->contact[w]);
    }
}

double plant_time_s(const plant_t *p)
{
    return p->time_s;
}

double plant_ground_height_m(const plant_t *p, double x_m, double y_m)
{
    const terrain_t *t = &p->terrain;
    if (t->desc.ground != PLANT_GROUND_SLOPE) {
        return plant_terrain_height_local(t, x_m, y_m);
    }
    /* Slope: the plane through the origin with normal rot·z; boxes are found
     * at the terrain-frame point under (x, y) and raised along the normal. */
    double up[3] = { 0.0, 0.0, 1.0 };
    double nrm[3];
    plant_terrain_to_world(t, up, nrm);
    double z = -(nrm[0] * x_m + nrm[1] * y_m) / nrm[2];
    const double w[3] = { x_m, y_m, z };
    double local[3];
    for (int i = 0; i < 3; i++) {
        local[i] = t->rot[i] * w[0] + t->rot[3 + i] * w[1] + t->rot[6 + i] * w[2];
    }
    double h = plant_terrain_height_local(t, local[0], local[1]);
    return z + h / nrm[2];
}
