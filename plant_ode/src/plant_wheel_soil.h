/*
 * plant_wheel_soil.h — one wheel on deformable soil in the ODE plant: the
 * forces of the Bekker–Wong model (plant_soil.h, docs/reference.md §6)
 * evaluated from the wheel body's state each step and applied to the body.
 *
 * Why explicit forces and not a contact joint: the soil's load–sinkage law
 * is non-linear (W grows like z^(n + 1/2) and more) and its tangential force
 * is a function of slip, not a Coulomb limit, so no ODE contact row expresses
 * it; forces computed from the state at the start of the step and added with
 * dBodyAddForce / dBodyAddTorque are the model as written. They are stable at
 * the 1 ms step because the reflected rotor inertia (N^2 J, about 1 kg m^2)
 * dominates the wheel's spin and the rover's mass its translation
 * (plant_ode/README.md, "Soil contact").
 *
 * Per step, from the ground contact ODE reports for the wheel (normal n,
 * depth, point):
 *   sinkage z = depth, entry angle theta1 = acos(1 - z / r);
 *   heading = axle x n, lateral = n x heading; v_long, v_lat the wheel
 *   centre's velocity along them, r w the rim speed;
 *   slip s = d (r w - v_long) / max(|r w|, |v_long|, V_REG), d the travel
 *   direction (the sign of the larger of r w and v_long), clamped to [-1, 1]:
 *   the driving and skid forms of plant_soil_slip above V_REG; below it the
 *   denominator is held at V_REG so that slip, and the force, go to 0 at rest
 *   continuously instead of jumping between +-1;
 *   tan(beta) = v_lat / max(|v_long|, V_REG);
 *   W, DP, T, F_y from plant_soil_contact at (s, tan beta, theta1); a reverse
 *   travelling wheel is the mirror image (DP, T negated);
 *   below V_REG the part of DP and T the model gives at s = 0 (compaction
 *   resistance, which a wheel at rest does not feel) is faded out linearly;
 *   normal force W + C_DAMP * (penetration rate), never negative: the damping
 *   is numerical (the quasi-static model has none); it vanishes at steady
 *   sinkage, so steady states are the model's.
 * Applied: W n + DP heading at the wheel centre (the normal stresses are
 * radial, the shear's moment about the centre is T), F_y lateral at the
 * contact point, -d T about the axle.
 */
#ifndef PLANT_WHEEL_SOIL_H
#define PLANT_WHEEL_SOIL_H

#include <ode/ode.h>
#include <stdbool.h>

#include "plant_soil.h"

#define PLANT_WHEEL_SOIL_V_REG_MPS 0.01   /* slip regularisation speed */
#define PLANT_WHEEL_SOIL_DAMP_NSPM 1000.0 /* numerical normal damping */
#define PLANT_WHEEL_SOIL_NODES     6U     /* Gauss–Legendre nodes per panel in the plant */
#define PLANT_WHEEL_SOIL_INERT_CFM 1e6    /* the soil joint's normal row carries no load */
#define PLANT_WHEEL_SOIL_ROW_C_MIN 10.0   /* N s/m: softest linearised row (a clamped slip) */

/* Every PLANT_WHEEL_SOIL_EVERY steps, or as soon as the wheel's state moved
 * further than these from the last evaluation, the integrals are evaluated;
 * in between, the forces are the last evaluation's carried along its slopes
 * (dp_dslip_n, torque_dslip_nm, lateral_dtanb_n, load_dsinkage_npm): the
 * integrals are four fifths of the plant's cost on soil otherwise, and a
 * steady state is the model's exactly (bench/README.md, "Soil"). */
#define PLANT_WHEEL_SOIL_EVERY         4U
#define PLANT_WHEEL_SOIL_PREDICT_DS    0.02 /* slip */
#define PLANT_WHEEL_SOIL_PREDICT_DTANB 0.02 /* tan(beta) */
#define PLANT_WHEEL_SOIL_PREDICT_DZ    0.02 /* fraction of the sinkage */

/* The last evaluation of the integrals for one wheel. */
typedef struct {
    bool valid;
    unsigned age; /* steps since it was made */
    double dir, slip, tan_beta, sinkage_m;
    plant_soil_result_t res;
} plant_wheel_soil_cache_t;

/* What the soil did to one wheel in the last step. */
typedef struct {
    bool active; /* the wheel touched the soil */
    double sinkage_m;
    double slip;
    double slip_angle_rad;
    double normal_n;  /* along n */
    double long_n;    /* along heading (DP, signed with the travel) */
    double lat_n;     /* along lateral */
    double torque_nm; /* about the axle, resisting (applied as -torque) */
    double force_world_n[3];
    dJointFeedback joint_force;     /* what the soil joint carried in the step (ODE fills it) */
    plant_wheel_soil_cache_t cache; /* kept from step to step */
} plant_wheel_soil_t;

/* The soil, the wheel, and where the soil joint goes (emptied every step). */
typedef struct {
    const soil_model_t *soil;
    const plant_soil_wheel_t *wheel;
    dWorldID world;
    dJointGroupID group;
} plant_wheel_soil_ctx_t;

/* Evaluates the soil forces on `body` (a wheel of ctx->wheel's size whose
 * positive spin about unit `axle` rolls it forward) touching the ground at
 * contact c (normal out of the ground), applies them (explicit load and
 * torque, the soil joint for DP and F_y) and records them in *out. Inputs are
 * the plant's, checked when the terrain was built. */
void plant_wheel_soil_apply(const plant_wheel_soil_ctx_t *ctx, dBodyID body, const double axle[3],
                            const dContactGeom *c, plant_wheel_soil_t *out);

#endif /* PLANT_WHEEL_SOIL_H */
