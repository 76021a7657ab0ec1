/*
 * test_plant_soil_ground.c — the rover on deformable soil (plant.h terrain
 * soil_on, plant_wheel_soil.h): it sinks to the quasi-static sinkage of its
 * wheel loads, it slips when driven, runs are bit-identical, rigid ground
 * reports no sinkage, a bad soil is refused, and the per-wheel contact
 * handles no contact, reverse travel, rest, side slip and a wheel spinning
 * against its travel.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "plant_fixture.h"
#include "plant_internal.h"
#include "plant_soil.h"

static const soil_model_t DRY_SAND = { "dry_sand_lll", 1.1, 990.0, 1528430.0, 1040.0, 28.0, 0.025 };

static plant_t *soil_rover(const rover_model_t *cfg, const soil_model_t *soil)
{
    plant_terrain_t t;
    plant_terrain_flat(&t, 0.8);
    t.soil_on = true;
    t.soil = *soil;
    plant_pose_t pose;
    memset(&pose, 0, sizeof pose);
    return fx_create(cfg, &t, &pose, 1U, NULL);
}

/* Drives every wheel at target_radps with the fixture's PI for n ticks. */
static void drive(plant_t *p, const rover_model_t *cfg, double target_radps, long n)
{
    fx_rate_ctrl_t rc;
    fx_rate_ctrl_init(&rc, cfg);
    plant_command_t cmd;
    memset(&cmd, 0, sizeof cmd);
    const double tgt[ROVER_WHEELS] = { target_radps, target_radps, target_radps,
                                       target_radps, target_radps, target_radps };
    for (long k = 0; k < n; k++) {
        plant_truth_t tr;
        plant_truth(p, &tr);
        fx_rate_ctrl_step(&rc, &tr, tgt, 1e-3, &cmd);
        fx_run(p, &cmd, 1, 1e-3);
    }
}

static void rover_sinks_to_the_quasi_static_sinkage_of_its_loads(void **state)
{
    (void)state;
    rover_model_t cfg;
    fx_load_rover("ivbb", &cfg);
    plant_t *p = soil_rover(&cfg, &DRY_SAND);
    fx_run(p, NULL, 3000, 1e-3);
    plant_truth_t tr;
    plant_truth(p, &tr);
    const plant_soil_wheel_t wheel = { cfg.geometry.wheel_radius_m, cfg.geometry.wheel_width_m, PLANT_SOIL_C1,
                                       PLANT_SOIL_C2 };
    double total = 0.0;
    for (int w = 0; w < ROVER_WHEELS; w++) {
        const plant_contact_t *c = &tr.contact[w];
        assert_true(c->in_contact);
        plant_soil_result_t qs;
        assert_int_equal(plant_soil_solve(&DRY_SAND, &wheel, 0.0, c->normal_force_n, &qs), PLANT_SOIL_OK);
        printf("# wheel %d: load %.1f N, sinkage %.5f m (quasi-static %.5f m)\n", w, c->normal_force_n,
               c->sinkage_m, qs.sinkage_m);
        assert_true(fabs(c->sinkage_m - qs.sinkage_m) <= 0.03 * qs.sinkage_m);
        total += c->normal_force_n;
    }
    double mass = cfg.mass.body_kg + 2.0 * cfg.mass.side_bogie_kg + cfg.mass.rear_bogie_kg +
                  (double)ROVER_WHEELS * cfg.mass.wheel_kg;
    assert_true(fabs(total - mass * cfg.gravity_mps2) <= 0.02 * mass * cfg.gravity_mps2);
    /* At rest the wheels hold: the rover creeps less than 1 mm. */
    assert_true(fabs(tr.body_pos_m[0]) < 1e-3 && fabs(tr.body_pos_m[1]) < 1e-3);
    plant_destroy(p);
}

static void driven_rover_slips_and_advances_at_the_slipped_speed(void **state)
{
    (void)state;
    rover_model_t cfg;
    fx_load_rover("ivbb", &cfg);
    plant_t *p = soil_rover(&cfg, &DRY_SAND);
    fx_run(p, NULL, 1000, 1e-3);
    drive(p, &cfg, 0.24, 6000);
    plant_truth_t tr;
    plant_truth(p, &tr);
    double slip = 0.0;
    for (int w = 0; w < ROVER_WHEELS; w++) {
        slip += tr.contact[w].slip_ratio / ROVER_WHEELS;
        assert_true(tr.contact[w].sinkage_m > 0.01);
    }
    const double v_expected = (1.0 - slip) * 0.24 * cfg.geometry.wheel_radius_m;
    printf("# mean slip %.3f, speed %.5f m/s (from the slip %.5f m/s)\n", slip, tr.body_vel_mps[0],
           v_expected);
    assert_true(slip > 0.3 && slip < 0.95);
    assert_true(fabs(tr.body_vel_mps[0] - v_expected) <= 0.05 * v_expected);
    plant_destroy(p);
}

static uint64_t run_hash(void)
{
    rover_model_t cfg;
    fx_load_rover("ivbb", &cfg);
    plant_t *p = soil_rover(&cfg, &DRY_SAND);
    drive(p, &cfg, 0.24, 2500);
    plant_truth_t tr;
    plant_truth(p, &tr);
    plant_destroy(p);
    return fx_hash(FX_HASH_INIT, &tr, sizeof tr);
}

static void soil_runs_are_bit_identical(void **state)
{
    (void)state;
    assert_true(run_hash() == run_hash());
}

static void rigid_ground_reports_no_sinkage(void **state)
{
    (void)state;
    rover_model_t cfg;
    fx_load_rover("ivbb", &cfg);
    plant_terrain_t t;
    plant_terrain_flat(&t, 0.8);
    plant_pose_t pose;
    memset(&pose, 0, sizeof pose);
    plant_t *p = fx_create(&cfg, &t, &pose, 1U, NULL);
    fx_run(p, NULL, 500, 1e-3);
    plant_truth_t tr;
    plant_truth(p, &tr);
    for (int w = 0; w < ROVER_WHEELS; w++) {
        assert_true(tr.contact[w].in_contact);
        assert_true(tr.contact[w].sinkage_m == 0.0);
    }
    plant_destroy(p);
}

static void bad_soil_is_refused_naming_the_range(void **state)
{
    (void)state;
    rover_model_t cfg;
    fx_load_rover("ivbb", &cfg);
    plant_terrain_t t;
    plant_terrain_flat(&t, 0.8);
    t.soil_on = true;
    t.soil = DRY_SAND;
    t.soil.n = 2.5;
    plant_pose_t pose;
    memset(&pose, 0, sizeof pose);
    plant_t *p = NULL;
    char err[256] = "";
    assert_int_equal(plant_create(&cfg, &t, &pose, 1U, NULL, &p, err, sizeof err), PLANT_ETERRAIN);
    assert_null(p);
    assert_non_null(strstr(err, "n must be in [0.1, 2]"));
    t.soil = DRY_SAND;
    t.soil.phi_deg = 90.0;
    assert_int_equal(plant_create(&cfg, &t, &pose, 1U, NULL, &p, err, sizeof err), PLANT_ETERRAIN);
    assert_non_null(strstr(err, "phi must be in [0, 90) degrees"));
}

/* ---------------------------------------------------------- one wheel, by hand */

typedef struct {
    dWorldID world;
    dJointGroupID group;
    dBodyID wheel;
} one_wheel_t;

static void one_wheel(one_wheel_t *o, double v_x, double omega_y)
{
    o->world = dWorldCreate();
    o->group = dJointGroupCreate(0);
    o->wheel = dBodyCreate(o->world);
    dBodySetPosition(o->wheel, 0.0, 0.0, 0.1);
    dBodySetLinearVel(o->wheel, v_x, 0.0, 0.0);
    dBodySetAngularVel(o->wheel, 0.0, omega_y, 0.0);
}

static void one_wheel_free(one_wheel_t *o)
{
    dJointGroupDestroy(o->group);
    dWorldDestroy(o->world);
}

static void apply_one(one_wheel_t *o, double depth, plant_wheel_soil_t *rec)
{
    static const plant_soil_wheel_t WHEEL = { 0.125, 0.10, PLANT_SOIL_C1, PLANT_SOIL_C2 };
    dContactGeom c;
    memset(&c, 0, sizeof c);
    c.pos[2] = 0.1 - 0.125;
    c.normal[2] = 1.0;
    c.depth = depth;
    const double axle[3] = { 0.0, 1.0, 0.0 };
    const plant_wheel_soil_ctx_t ctx = { &DRY_SAND, &WHEEL, o->world, o->group };
    memset(rec, 0, sizeof *rec);
    plant_wheel_soil_apply(&ctx, o->wheel, axle, &c, rec);
}

static void wheel_without_depth_feels_no_soil(void **state)
{
    (void)state;
    one_wheel_t o;
    one_wheel(&o, 0.05, 0.5);
    plant_wheel_soil_t rec;
    apply_one(&o, 0.0, &rec);
    assert_false(rec.active);
    assert_true(rec.normal_n == 0.0 && rec.long_n == 0.0);
    one_wheel_free(&o);
}

static void reverse_travel_is_the_mirror_image(void **state)
{
    (void)state;
    one_wheel_t a;
    one_wheel_t b;
    one_wheel(&a, 0.04, 0.5); /* rim 0.0625 m/s: slip 0.36 forward */
    one_wheel(&b, -0.04, -0.5);
    plant_wheel_soil_t fa;
    plant_wheel_soil_t fb;
    apply_one(&a, 0.03, &fa);
    apply_one(&b, 0.03, &fb);
    assert_true(fa.active && fb.active);
    assert_true(fabs(fa.slip - 0.36) < 1e-9 && fabs(fb.slip - 0.36) < 1e-9);
    assert_true(fa.long_n == -fb.long_n && fa.torque_nm == -fb.torque_nm);
    assert_true(fa.normal_n == fb.normal_n);
    one_wheel_free(&a);
    one_wheel_free(&b);
}

static void wheel_at_rest_feels_no_motion_resistance(void **state)
{
    (void)state;
    one_wheel_t o;
    one_wheel(&o, 0.0, 0.0);
    plant_wheel_soil_t rec;
    apply_one(&o, 0.03, &rec);
    assert_true(rec.active && rec.normal_n > 0.0);
    assert_true(fabs(rec.long_n) < 1e-9 && fabs(rec.torque_nm) < 1e-9 && rec.lat_n == 0.0);
    one_wheel_free(&o);
}

static void sideways_slide_is_resisted(void **state)
{
    (void)state;
    one_wheel_t o;
    one_wheel(&o, 0.04, 0.4);
    dBodySetLinearVel(o.wheel, 0.04, 0.01, 0.0); /* sliding to +y */
    plant_wheel_soil_t rec;
    apply_one(&o, 0.03, &rec);
    assert_true(rec.slip_angle_rad > 0.0);
    /* lateral = n x heading = +y here: the force points to -y */
    assert_true(rec.lat_n < 0.0);
    one_wheel_free(&o);
}

/* Driven forward while sliding back: the force pushes forward (against the
 * slide), the slip reads 1, and it joins the driving form at v = 0. */
static void wheel_spinning_against_its_travel_is_continuous(void **state)
{
    (void)state;
    one_wheel_t back;
    one_wheel_t fwd;
    one_wheel_t slide;
    one_wheel(&back, -1e-7, 0.5);
    one_wheel(&fwd, 1e-7, 0.5);
    one_wheel(&slide, -0.03, 0.5);
    plant_wheel_soil_t fb;
    plant_wheel_soil_t ff;
    plant_wheel_soil_t fs;
    apply_one(&back, 0.03, &fb);
    apply_one(&fwd, 0.03, &ff);
    apply_one(&slide, 0.03, &fs);
    assert_true(fs.slip == 1.0 && fs.long_n > 0.0);
    assert_true(fs.long_n > ff.long_n); /* the skid view adds resistance to the slide */
    assert_true(fabs(fb.long_n - ff.long_n) <= 1e-3 * fabs(ff.long_n) + 1e-6);
    assert_true(fabs(fb.torque_nm - ff.torque_nm) <= 1e-3 * fabs(ff.torque_nm) + 1e-6);
    one_wheel_free(&back);
    one_wheel_free(&fwd);
    one_wheel_free(&slide);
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
        cmocka_unit_test(rover_sinks_to_the_quasi_static_sinkage_of_its_loads),
        cmocka_unit_test(driven_rover_slips_and_advances_at_the_slipped_speed),
        cmocka_unit_test(soil_runs_are_bit_identical),
        cmocka_unit_test(rigid_ground_reports_no_sinkage),
        cmocka_unit_test(bad_soil_is_refused_naming_the_range),
        cmocka_unit_test(wheel_without_depth_feels_no_soil),
        cmocka_unit_test(reverse_travel_is_the_mirror_image),
        cmocka_unit_test(wheel_at_rest_feels_no_motion_resistance),
        cmocka_unit_test(sideways_slide_is_resisted),
        cmocka_unit_test(wheel_spinning_against_its_travel_is_continuous),
    };
    return cmocka_run_group_tests(tests, ode_up, ode_down);
}
