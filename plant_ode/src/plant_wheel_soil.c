/*
 * plant_wheel_soil.c — the soil forces on one wheel of the plant
 * (plant_wheel_soil.h): kinematics of the wheel over the ground, the
 * Bekker–Wong integrals of plant_soil.c, and their application to the body.
 */
#include "plant_wheel_soil.h"

#include <math.h>
#include <string.h>

/* The wheel's motion over the ground in the contact's frame. */
typedef struct {
    double n[3], heading[3], lateral[3];
    double v_long, v_lat, v_pen, rim;
} wheel_kin_t;

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

static void unit3(double v[3])
{
    const double len = sqrt(dot3(v, v));
    if (len > 1e-12) {
        v[0] /= len;
        v[1] /= len;
        v[2] /= len;
    }
}

static void kinematics(dBodyID body, const double axle[3], const dContactGeom *c, double radius_m,
                       wheel_kin_t *k)
{
    for (int i = 0; i < 3; i++) {
        k->n[i] = c->normal[i];
    }
    cross3(axle, k->n, k->heading);
    unit3(k->heading);
    cross3(k->n, k->heading, k->lateral);
    const dReal *v = dBodyGetLinearVel(body);
    const dReal *om = dBodyGetAngularVel(body);
    const double vv[3] = { v[0], v[1], v[2] };
    const double ov[3] = { om[0], om[1], om[2] };
    k->v_long = dot3(vv, k->heading);
    k->v_lat = dot3(vv, k->lateral);
    k->v_pen = -dot3(vv, k->n);
    k->rim = dot3(ov, axle) * radius_m;
}

static double clamp(double x, double lo, double hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

/* The model's forces for the kinematics k at sinkage z, in the travel
 * direction's frame, and the direction (+1 or -1) they are to be mirrored by. */
static double soil_forces(const soil_model_t *soil, const plant_soil_wheel_t *wheel, const wheel_kin_t *k,
                          double z, plant_soil_result_t *res, double *slip)
{
    const double vr = PLANT_WHEEL_SOIL_V_REG_MPS;
    const double speed = fmax(fabs(k->rim), fabs(k->v_long));
    const double lead = fabs(k->rim) >= fabs(k->v_long) ? k->rim : k->v_long;
    const double dir = lead < 0.0 ? -1.0 : 1.0;
    *slip = clamp(dir * (k->rim - k->v_long) / fmax(speed, vr), -1.0, 1.0);
    const double tan_beta = k->v_lat / fmax(fabs(k->v_long), vr);
    const double theta1 = plant_soil_theta1_of_sinkage(z, wheel->radius_m);
    (void)plant_soil_contact(soil, wheel, *slip, tan_beta, theta1, PLANT_WHEEL_SOIL_PANEL_N, res);
    if (speed < vr) {
        /* Near rest: fade out what the model gives at zero slip. */
        plant_soil_result_t rest;
        (void)plant_soil_contact(soil, wheel, 0.0, 0.0, theta1, PLANT_WHEEL_SOIL_PANEL_N, &rest);
        const double fade = 1.0 - speed / vr;
        res->drawbar_pull_n -= fade * rest.drawbar_pull_n;
        res->torque_nm -= fade * rest.torque_nm;
    }
    return dir;
}

void plant_wheel_soil_apply(const soil_model_t *soil, const plant_soil_wheel_t *wheel, dBodyID body,
                            const double axle[3], const dContactGeom *c, plant_wheel_soil_t *out)
{
    memset(out, 0, sizeof *out);
    if (!(c->depth > 0.0)) {
        return;
    }
    wheel_kin_t k;
    kinematics(body, axle, c, wheel->radius_m, &k);
    plant_soil_result_t res;
    double slip = 0.0;
    const double dir = soil_forces(soil, wheel, &k, c->depth, &res, &slip);
    out->active = true;
    out->sinkage_m = res.sinkage_m;
    out->slip = slip;
    out->slip_angle_rad = atan2(k.v_lat, fmax(fabs(k.v_long), PLANT_WHEEL_SOIL_V_REG_MPS));
    out->normal_n = fmax(0.0, res.load_n + PLANT_WHEEL_SOIL_DAMP_NSPM * k.v_pen);
    out->long_n = dir * res.drawbar_pull_n;
    out->lat_n = res.lateral_force_n;
    out->torque_nm = dir * res.torque_nm;
    double centre[3];
    double side[3];
    for (int i = 0; i < 3; i++) {
        centre[i] = out->normal_n * k.n[i] + out->long_n * k.heading[i];
        side[i] = out->lat_n * k.lateral[i];
        out->force_world_n[i] = centre[i] + side[i];
    }
    dBodyAddForce(body, centre[0], centre[1], centre[2]);
    dBodyAddForceAtPos(body, side[0], side[1], side[2], c->pos[0], c->pos[1], c->pos[2]);
    dBodyAddTorque(body, -out->torque_nm * axle[0], -out->torque_nm * axle[1], -out->torque_nm * axle[2]);
}
