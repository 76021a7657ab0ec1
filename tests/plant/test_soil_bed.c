/*
 * test_soil_bed.c — the single-wheel terramechanics test bed: one wheel on a
 * carriage that carries a set vertical load and holds a set slip, on the
 * plant's soil contact (plant_wheel_soil.h), stepped by ODE at the plant's
 * 1 ms. Its steady drawbar pull, torque and sinkage must be the quasi-static
 * model's (plant_soil_solve) within 3 % (DP: of the load) over slips
 * 0.05..0.6 on two soils: the dynamic contact is the model, not an
 * approximation of it that drifts with slip.
 *
 * The rig, as on a real soil bin: a sled on a slider along world x whose
 * velocity motor holds the carriage speed v; the carriage on a vertical
 * slider on the sled, free to sink, pressed down by the load; the wheel on a
 * hinge about y on the carriage whose velocity motor holds the wheel rate w.
 * The slip is set by v = (1 - s) r w. No gravity: the load is an applied
 * force, so it is exactly W whatever the masses. Measured as on the rig: DP
 * from the force the sled's motor needs to hold the speed, T from the torque
 * the hinge motor gives the wheel, sinkage from the wheel centre's height.
 * The bed drives the wheel with an ideal joint motor: it checks the contact
 * alone. The same bed with the ADE's drive axis turning the wheel through the
 * motor model is the soil_bed scenario kind (sil/harness/soil_bed_run.h).
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>
#include <ode/ode.h>

#include "plant_soil.h"
#include "plant_wheel_soil.h"

static const soil_model_t DRY_SAND = { "dry_sand_lll", 1.1, 990.0, 1528430.0, 1040.0, 28.0, 0.025 };
static const soil_model_t LUNAR = { "lunar_soil", 1.0, 1400.0, 820000.0, 170.0, 35.0, 0.018 };
/* The ExoMars wheel (sil/rovers/exomars.yaml) and a sixth of its Mars weight. */
static const plant_soil_wheel_t WHEEL = { 0.1425, 0.12, PLANT_SOIL_C1, PLANT_SOIL_C2 };
#define LOAD_N      185.0
#define WHEEL_RADPS 1.0
#define STEP_S      1e-3
#define RUN_STEPS   4000 /* 4 s: the sinkage settles in well under 1 s */
#define AVG_STEPS   1000 /* the last second is averaged */

typedef struct {
    dWorldID world;
    dBodyID sled, carriage, wheel;
    dJointID drive_x, lift_z, axle;
    dGeomID ground, rim;
    dJointGroupID contacts;
    dJointFeedback fb_x, fb_axle;
} bed_t;

static dBodyID bed_body(dWorldID world, double m, double i_axle, double z)
{
    dBodyID b = dBodyCreate(world);
    dMass mass;
    dMassSetParameters(&mass, m, 0.0, 0.0, 0.0, i_axle, i_axle, i_axle, 0.0, 0.0, 0.0);
    dBodySetMass(b, &mass);
    dBodySetPosition(b, 0.0, 0.0, z);
    return b;
}

static void bed_build(bed_t *b, double slip)
{
    const double r = WHEEL.radius_m;
    memset(b, 0, sizeof *b);
    b->world = dWorldCreate();
    b->contacts = dJointGroupCreate(0);
    dWorldSetGravity(b->world, 0.0, 0.0, 0.0);
    b->sled = bed_body(b->world, 5.0, 0.1, r);
    b->carriage = bed_body(b->world, 5.0, 0.1, r);
    b->wheel = bed_body(b->world, 8.0, 1.08, r); /* 1.08: the ExoMars wheel with its reflected rotor */
    b->drive_x = dJointCreateSlider(b->world, 0);
    dJointAttach(b->drive_x, b->sled, 0);
    dJointSetSliderAxis(b->drive_x, 1.0, 0.0, 0.0);
    dJointSetSliderParam(b->drive_x, dParamVel, (1.0 - slip) * r * WHEEL_RADPS);
    dJointSetSliderParam(b->drive_x, dParamFMax, 1e5);
    dJointSetFeedback(b->drive_x, &b->fb_x);
    b->lift_z = dJointCreateSlider(b->world, 0);
    dJointAttach(b->lift_z, b->carriage, b->sled);
    dJointSetSliderAxis(b->lift_z, 0.0, 0.0, 1.0);
    b->axle = dJointCreateHinge(b->world, 0);
    dJointAttach(b->axle, b->carriage, b->wheel);
    dJointSetHingeAnchor(b->axle, 0.0, 0.0, r);
    dJointSetHingeAxis(b->axle, 0.0, 1.0, 0.0);
    dJointSetHingeParam(b->axle, dParamVel, -WHEEL_RADPS); /* ODE: rate of body 1 relative to body 2 */
    dJointSetHingeParam(b->axle, dParamFMax, 1e5);
    dJointSetFeedback(b->axle, &b->fb_axle);
    b->ground = dCreatePlane(0, 0.0, 0.0, 1.0, 0.0);
    b->rim = dCreateCylinder(0, r, WHEEL.width_m);
    dGeomSetBody(b->rim, b->wheel);
    dMatrix3 R;
    dRFromAxisAndAngle(R, 1.0, 0.0, 0.0, -0.5 * M_PI); /* cylinder z onto the axle (y) */
    dGeomSetOffsetRotation(b->rim, R);
}

static void bed_free(bed_t *b)
{
    dGeomDestroy(b->rim);
    dGeomDestroy(b->ground);
    dJointGroupDestroy(b->contacts);
    dWorldDestroy(b->world);
}

/* One step: the load on the carriage, the soil on the wheel, ODE. */
static void bed_step(bed_t *b, const soil_model_t *soil, plant_wheel_soil_t *rec)
{
    dBodyAddForce(b->carriage, 0.0, 0.0, -LOAD_N);
    dContactGeom c[2];
    const int n = dCollide(b->rim, b->ground, 1, c, sizeof c[0]);
    dJointGroupEmpty(b->contacts);
    if (n > 0) {
        const double axle[3] = { 0.0, 1.0, 0.0 };
        const plant_wheel_soil_ctx_t ctx = { soil, &WHEEL, b->world, b->contacts };
        plant_wheel_soil_apply(&ctx, b->wheel, axle, &c[0], rec);
    }
    (void)dWorldStep(b->world, STEP_S);
}

typedef struct {
    double dp_n, torque_nm, sinkage_m, slip;
} bed_result_t;

static void bed_run(const soil_model_t *soil, double slip, bed_result_t *out)
{
    bed_t b;
    bed_build(&b, slip);
    memset(out, 0, sizeof *out);
    plant_wheel_soil_t rec; /* kept from step to step, as the plant keeps it */
    memset(&rec, 0, sizeof rec);
    for (int k = 0; k < RUN_STEPS; k++) {
        bed_step(&b, soil, &rec);
        if (k >= RUN_STEPS - AVG_STEPS) {
            out->dp_n -= b.fb_x.f1[0] / AVG_STEPS;         /* the motor holds the speed against DP */
            out->torque_nm += b.fb_axle.t2[1] / AVG_STEPS; /* the motor's torque on the wheel */
            out->sinkage_m += (WHEEL.radius_m - dBodyGetPosition(b.wheel)[2]) / AVG_STEPS;
            out->slip += rec.slip / AVG_STEPS;
        }
    }
    bed_free(&b);
}

static void check_soil_sweep(const soil_model_t *soil)
{
    static const double slips[] = { 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6 };
    for (size_t i = 0; i < sizeof slips / sizeof slips[0]; i++) {
        plant_soil_result_t qs;
        assert_int_equal(plant_soil_solve(soil, &WHEEL, slips[i], LOAD_N, &qs), PLANT_SOIL_OK);
        bed_result_t dyn;
        bed_run(soil, slips[i], &dyn);
        printf("# bed %s s %.2f: slip %.4f DP %.3f (qs %.3f) N, T %.4f (qs %.4f) N m, z %.5f (qs %.5f) m\n",
               soil->name, slips[i], dyn.slip, dyn.dp_n, qs.drawbar_pull_n, dyn.torque_nm, qs.torque_nm,
               dyn.sinkage_m, qs.sinkage_m);
        assert_true(fabs(dyn.slip - slips[i]) < 1e-6);
        assert_true(fabs(dyn.dp_n - qs.drawbar_pull_n) <= 0.03 * LOAD_N);
        assert_true(fabs(dyn.torque_nm - qs.torque_nm) <= 0.03 * fabs(qs.torque_nm));
        assert_true(fabs(dyn.sinkage_m - qs.sinkage_m) <= 0.03 * qs.sinkage_m);
    }
}

static void bed_reproduces_quasi_static_model_on_dry_sand(void **state)
{
    (void)state;
    check_soil_sweep(&DRY_SAND);
}

static void bed_reproduces_quasi_static_model_on_lunar_soil(void **state)
{
    (void)state;
    check_soil_sweep(&LUNAR);
}

/* Two runs of one slip give the same bits: the contact has no hidden state. */
static void bed_rerun_is_bit_identical(void **state)
{
    (void)state;
    bed_result_t a;
    bed_result_t b;
    bed_run(&DRY_SAND, 0.3, &a);
    bed_run(&DRY_SAND, 0.3, &b);
    assert_memory_equal(&a, &b, sizeof a);
}

static int ode_up(void **state)
{
    (void)state;
    return dInitODE2(0) != 0 ? 0 : -1;
}

static int ode_down(void **state)
{
    (void)state;
    dCloseODE();
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(bed_reproduces_quasi_static_model_on_dry_sand),
        cmocka_unit_test(bed_reproduces_quasi_static_model_on_lunar_soil),
        cmocka_unit_test(bed_rerun_is_bit_identical),
    };
    return cmocka_run_group_tests(tests, ode_up, ode_down);
}
