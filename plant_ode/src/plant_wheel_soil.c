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
    double speed;         /* max(|rim|, |v_long|) */
    double u_long, u_lat; /* the contact point's velocity along heading and lateral */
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
    k->speed = fmax(fabs(k->rim), fabs(k->v_long));
    dVector3 vp;
    dBodyGetPointVel(body, c->pos[0], c->pos[1], c->pos[2], vp);
    const double vpv[3] = { vp[0], vp[1], vp[2] };
    k->u_long = dot3(vpv, k->heading);
    k->u_lat = dot3(vpv, k->lateral);
}

static double clamp(double x, double lo, double hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

/* The model at (dir, slip, tan_beta, z): evaluated, or predicted from the
 * cache's last evaluation along its slopes (PLANT_WHEEL_SOIL_EVERY). */
static void model_at(const soil_model_t *soil, const plant_soil_wheel_t *wheel, double dir, double slip,
                     double tan_beta, double z, plant_wheel_soil_cache_t *cache, plant_soil_result_t *res)
{
    const bool near = cache->valid && cache->age + 1U < PLANT_WHEEL_SOIL_EVERY && cache->dir == dir &&
                      fabs(slip - cache->slip) <= PLANT_WHEEL_SOIL_PREDICT_DS &&
                      fabs(tan_beta - cache->tan_beta) <= PLANT_WHEEL_SOIL_PREDICT_DTANB &&
                      fabs(z - cache->sinkage_m) <= PLANT_WHEEL_SOIL_PREDICT_DZ * cache->sinkage_m;
    if (!near) {
        const double theta1 = plant_soil_theta1_of_sinkage(z, wheel->radius_m);
        (void)plant_soil_contact_gauss(soil, wheel, slip, tan_beta, theta1, PLANT_WHEEL_SOIL_NODES,
                                       &cache->res);
        cache->valid = true;
        cache->age = 0U;
        cache->dir = dir;
        cache->slip = slip;
        cache->tan_beta = tan_beta;
        cache->sinkage_m = z;
        *res = cache->res;
        return;
    }
    cache->age++;
    *res = cache->res;
    const double ds = slip - cache->slip;
    res->drawbar_pull_n += res->dp_dslip_n * ds;
    res->torque_nm += res->torque_dslip_nm * ds;
    res->lateral_force_n -= res->lateral_dtanb_n * (tan_beta - cache->tan_beta);
    res->load_n += res->load_dsinkage_npm * (z - cache->sinkage_m);
    res->sinkage_m = z;
}

/* A wheel spinning against its travel (rim and centre speeds of opposite
 * signs, a wheel driven up a slope it slides down): the model, written for one
 * direction of travel, is slip +1 seen from the rim's direction and -1 (skid)
 * seen from the centre's. The force is the two weighted by the two speeds, so
 * it joins the driving form continuously at v = 0 and the skid form at
 * r w = 0 (taking the larger speed's view alone jumped between the two, and a
 * sliding rover sat on that jump). Evaluated every step, both views (rare). */
static void against(const soil_model_t *soil, const plant_soil_wheel_t *wheel, const wheel_kin_t *k,
                    double tan_beta, double z, plant_soil_result_t *res)
{
    const double theta1 = plant_soil_theta1_of_sinkage(z, wheel->radius_m);
    plant_soil_result_t a;
    plant_soil_result_t b;
    (void)plant_soil_contact_gauss(soil, wheel, 1.0, tan_beta, theta1, PLANT_WHEEL_SOIL_NODES, &a);
    (void)plant_soil_contact_gauss(soil, wheel, -1.0, tan_beta, theta1, PLANT_WHEEL_SOIL_NODES, &b);
    const double da = k->rim < 0.0 ? -1.0 : 1.0; /* the rim's direction; the centre's is -da */
    const double wa = fabs(k->rim) / (fabs(k->rim) + fabs(k->v_long));
    const double wb = 1.0 - wa;
    *res = a;
    res->load_n = wa * a.load_n + wb * b.load_n;
    res->drawbar_pull_n = da * (wa * a.drawbar_pull_n - wb * b.drawbar_pull_n);
    res->torque_nm = da * (wa * a.torque_nm - wb * b.torque_nm);
    res->lateral_force_n = wa * a.lateral_force_n + wb * b.lateral_force_n;
    res->lateral_dtanb_n = wa * a.lateral_dtanb_n + wb * b.lateral_dtanb_n;
    res->load_dsinkage_npm = wa * a.load_dsinkage_npm + wb * b.load_dsinkage_npm;
    res->dp_dslip_n = 0.0;
    res->torque_dslip_nm = 0.0;
}

/* The model's forces for the kinematics k at sinkage z, in the travel
 * direction's frame, and the direction (+1 or -1) they are to be mirrored by. */
static double soil_forces(const soil_model_t *soil, const plant_soil_wheel_t *wheel, const wheel_kin_t *k,
                          double z, plant_wheel_soil_cache_t *cache, plant_soil_result_t *res, double *slip)
{
    const double vr = PLANT_WHEEL_SOIL_V_REG_MPS;
    const double speed = k->speed;
    const double lead = fabs(k->rim) >= fabs(k->v_long) ? k->rim : k->v_long;
    const double dir = lead < 0.0 ? -1.0 : 1.0;
    const double raw = dir * (k->rim - k->v_long) / fmax(speed, vr);
    *slip = clamp(raw, -1.0, 1.0);
    const double tan_beta = k->v_lat / fmax(fabs(k->v_long), vr);
    if (k->rim * k->v_long < 0.0 && speed >= vr) {
        /* (Below vr the regularised slip is small and the two views agree
         * once the rest fade has taken the s = 0 part out.) */
        against(soil, wheel, k, tan_beta, z, res); /* already signed: direction +1 */
        cache->valid = false;
        *slip = 1.0; /* the wheel spins relative to its travel */
        return 1.0;
    }
    model_at(soil, wheel, dir, *slip, tan_beta, z, cache, res);
    if (raw != *slip) {
        res->dp_dslip_n = 0.0; /* clamped: DP and T no longer follow the velocity */
        res->torque_dslip_nm = 0.0;
    }
    if (speed < vr) {
        /* Near rest: fade out what the model gives at zero slip, taken from
         * the slopes (|s| < 1 here and the model is smooth about s = 0). */
        const double fade = 1.0 - speed / vr;
        res->drawbar_pull_n -= fade * (res->drawbar_pull_n - res->dp_dslip_n * *slip);
        res->torque_nm -= fade * (res->torque_nm - res->torque_dslip_nm * *slip);
    }
    return dir;
}

/* Peak shear force the contact can carry (N): c over the contact patch plus
 * sigma tan(phi) over the load; bounds the contact rows' forces and scales
 * their linearisation. */
static double shear_capacity_n(const soil_model_t *soil, const plant_soil_wheel_t *wheel, double theta1,
                               double load_n)
{
    return soil->c_pa * wheel->width_m * wheel->radius_m * theta1 +
           fmax(load_n, 0.0) * tan(soil->phi_deg * 0.017453292519943295);
}

/* The contact row of one tangential direction: force f now (the model's),
 * slope estimate c = -df/du (> 0) against the contact point's velocity u
 * along the row, so that the solver's force is f - c (u' - u) at the step's
 * end velocity u' (ODE: force = (motion - J v) / slip, docs of dContact). */
static void set_row(double f, double u, double c, double *motion, double *slip)
{
    *slip = 1.0 / c;
    *motion = u + f / c;
}

/* The contact joint that carries DP and F_y implicitly (plant_wheel_soil.h):
 * its normal row is made inert (no error correction, a huge softness), so
 * the load stays the explicit W. */
static void soil_joint(const plant_soil_wheel_t *wheel, const soil_model_t *soil, dWorldID world,
                       dJointGroupID group, dBodyID body, const wheel_kin_t *k, const dContactGeom *c,
                       const plant_soil_result_t *slopes, plant_wheel_soil_t *f)
{
    dContact jc;
    memset(&jc, 0, sizeof jc);
    jc.geom = *c;
    jc.surface.mode = dContactFDir1 | dContactMu2 | dContactSlip1 | dContactSlip2 | dContactMotion1 |
                      dContactMotion2 | dContactSoftERP | dContactSoftCFM;
    jc.surface.soft_erp = 0.0;
    jc.surface.soft_cfm = PLANT_WHEEL_SOIL_INERT_CFM;
    const double theta1 = plant_soil_theta1_of_sinkage(f->sinkage_m, wheel->radius_m);
    const double cap = shear_capacity_n(soil, wheel, theta1, f->normal_n) + 1.0;
    const double vr = PLANT_WHEEL_SOIL_V_REG_MPS;
    /* The model's slopes: slip is -u_long over the speed, tan(beta) u_lat
     * over |v_long|. A row no stiffer than the model keeps the iterative
     * solver's few sweeps close to the row's solution. */
    const double c1 = fmax(slopes->dp_dslip_n / fmax(k->speed, vr), PLANT_WHEEL_SOIL_ROW_C_MIN);
    const double c2 = fmax(slopes->lateral_dtanb_n / fmax(fabs(k->v_long), vr), PLANT_WHEEL_SOIL_ROW_C_MIN);
    jc.surface.mu = fabs(f->long_n) + cap;
    jc.surface.mu2 = fabs(f->lat_n) + cap;
    set_row(f->long_n, k->u_long, c1, &jc.surface.motion1, &jc.surface.slip1);
    set_row(f->lat_n, k->u_lat, c2, &jc.surface.motion2, &jc.surface.slip2);
    for (int i = 0; i < 3; i++) {
        jc.fdir1[i] = k->heading[i];
    }
    dJointID j = dJointCreateContact(world, group, &jc);
    dJointAttach(j, body, 0);
    dJointSetFeedback(j, &f->joint_force);
}

void plant_wheel_soil_apply(const plant_wheel_soil_ctx_t *ctx, dBodyID body, const double axle[3],
                            const dContactGeom *c, plant_wheel_soil_t *out)
{
    plant_wheel_soil_cache_t cache = out->cache;
    memset(out, 0, sizeof *out);
    if (!(c->depth > 0.0)) {
        return; /* (out of contact: the cache is dropped) */
    }
    out->cache = cache;
    const plant_soil_wheel_t *wheel = ctx->wheel;
    wheel_kin_t k;
    kinematics(body, axle, c, wheel->radius_m, &k);
    plant_soil_result_t res;
    double slip = 0.0;
    const double dir = soil_forces(ctx->soil, wheel, &k, c->depth, &out->cache, &res, &slip);
    out->active = true;
    out->sinkage_m = res.sinkage_m;
    out->slip = slip;
    out->slip_angle_rad = atan2(k.v_lat, fmax(fabs(k.v_long), PLANT_WHEEL_SOIL_V_REG_MPS));
    out->normal_n = fmax(0.0, res.load_n + PLANT_WHEEL_SOIL_DAMP_NSPM * k.v_pen);
    out->long_n = dir * res.drawbar_pull_n;
    out->lat_n = res.lateral_force_n;
    out->torque_nm = dir * res.torque_nm;
    for (int i = 0; i < 3; i++) {
        out->force_world_n[i] =
            out->normal_n * k.n[i] + out->long_n * k.heading[i] + out->lat_n * k.lateral[i];
    }
    dBodyAddForce(body, out->normal_n * k.n[0], out->normal_n * k.n[1], out->normal_n * k.n[2]);
    /* The joint puts DP at the contact point; the model has it at the centre
     * with the torque T: add T and take back DP's moment about the centre. */
    const dReal *ctr = dBodyGetPosition(body);
    const double arm[3] = { c->pos[0] - ctr[0], c->pos[1] - ctr[1], c->pos[2] - ctr[2] };
    const double dp[3] = { out->long_n * k.heading[0], out->long_n * k.heading[1],
                           out->long_n * k.heading[2] };
    double dp_moment[3];
    cross3(arm, dp, dp_moment);
    dBodyAddTorque(body, -out->torque_nm * axle[0] - dp_moment[0], -out->torque_nm * axle[1] - dp_moment[1],
                   -out->torque_nm * axle[2] - dp_moment[2]);
    soil_joint(wheel, ctx->soil, ctx->world, ctx->group, body, &k, c, &res, out);
}
