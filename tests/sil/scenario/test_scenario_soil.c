/*
 * test_scenario_soil.c — a scenario terrain's `soil:` (scenario_soil.h): a
 * named soil and explicit parameters switch the plant's soil on; bad values
 * (negative moduli, phi >= 90 degrees, n outside 0.1..2, an unknown name, a
 * sequence) are refused as "file:line:column: message" naming the range;
 * without `soil:` the ground stays rigid.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "scenario.h"

#define TMP "build/tests/sil/scenario/soil_t.yaml"

/* A scenario whose terrain block is `terrain` (YAML, indented two spaces). */
static int load(const char *terrain, scenario_t *sc, char *err, size_t errlen)
{
    FILE *fp = fopen(TMP, "w");
    assert_non_null(fp);
    fprintf(fp,
            "name: soil\nrover: ivbb\nduration_s: 1\n"
            "terrain:\n%s"
            "commands:\n  - {at: 0.0, enable: all}\n",
            terrain);
    fclose(fp);
    memset(sc, 0, sizeof *sc);
    return scenario_load(TMP, sc, err, errlen);
}

static scenario_t *new_sc(void)
{
    scenario_t *sc = calloc(1U, sizeof *sc);
    assert_non_null(sc);
    return sc;
}

static void named_soil_switches_the_soil_on(void **state)
{
    (void)state;
    scenario_t *sc = new_sc();
    char err[1024] = "";
    assert_int_equal(load("  kind: flat\n  soil: dry_sand_lll\n", sc, err, sizeof err), 0);
    assert_true(sc->terrain.soil_on);
    assert_string_equal(sc->terrain.soil.name, "dry_sand_lll");
    assert_true(sc->terrain.soil.n == 1.1 && sc->terrain.soil.phi_deg == 28.0);
    scenario_free(sc);
    free(sc);
}

static void explicit_parameters_on_a_slope(void **state)
{
    (void)state;
    scenario_t *sc = new_sc();
    char err[1024] = "";
    assert_int_equal(load("  kind: slope\n  rise_x_deg: 10\n"
                          "  soil: {n: 1.0, kc_n_per_m_n1: 1400, kphi_n_per_m_n2: 820000, c_pa: 170,\n"
                          "         phi_deg: 35, k_m: 0.018}\n",
                          sc, err, sizeof err),
                     0);
    assert_true(sc->terrain.soil_on);
    assert_int_equal(sc->terrain.ground, PLANT_GROUND_SLOPE);
    assert_string_equal(sc->terrain.soil.name, "explicit");
    assert_true(sc->terrain.soil.kphi == 820000.0 && sc->terrain.soil.k_m == 0.018);
    scenario_free(sc);
    free(sc);
}

static void no_soil_key_keeps_rigid_ground(void **state)
{
    (void)state;
    scenario_t *sc = new_sc();
    char err[1024] = "";
    assert_int_equal(load("  kind: flat\n  mu: 0.6\n", sc, err, sizeof err), 0);
    assert_false(sc->terrain.soil_on);
    scenario_free(sc);
    free(sc);
}

/* Loads the terrain, which must fail, and checks that err starts with the
 * scenario's file:line:column and holds `want`. */
static void refused(const char *terrain, int line, const char *want)
{
    scenario_t *sc = new_sc();
    char err[1024] = "";
    assert_int_not_equal(load(terrain, sc, err, sizeof err), 0);
    char where[64];
    snprintf(where, sizeof where, "%s:%d:", TMP, line);
    printf("# %s\n", err);
    assert_non_null(strstr(err, where));
    assert_non_null(strstr(err, want));
    scenario_free(sc);
    free(sc);
}

static void negative_modulus_is_refused_with_the_range(void **state)
{
    (void)state;
    refused("  kind: flat\n  soil: {n: 1.1, kc_n_per_m_n1: -5, kphi_n_per_m_n2: 1528430, c_pa: 1040,\n"
            "         phi_deg: 28, k_m: 0.025}\n",
            6, "kc_n_per_m_n1");
    refused("  kind: flat\n  soil:\n    n: 1.1\n    kc_n_per_m_n1: 990\n    kphi_n_per_m_n2: -1\n"
            "    c_pa: 1040\n    phi_deg: 28\n    k_m: 0.025\n",
            9, "[0, 1e+10]");
}

static void phi_of_90_degrees_is_refused(void **state)
{
    (void)state;
    refused("  kind: flat\n  soil:\n    n: 1.1\n    kc_n_per_m_n1: 990\n    kphi_n_per_m_n2: 1528430\n"
            "    c_pa: 1040\n    phi_deg: 90\n    k_m: 0.025\n",
            11, "[0, 90) degrees");
}

static void exponent_outside_its_range_is_refused(void **state)
{
    (void)state;
    refused("  kind: flat\n  soil:\n    n: 2.5\n    kc_n_per_m_n1: 990\n    kphi_n_per_m_n2: 1528430\n"
            "    c_pa: 1040\n    phi_deg: 28\n    k_m: 0.025\n",
            7, "[0.1, 2]");
    refused("  kind: flat\n  soil:\n    n: 0.05\n    kc_n_per_m_n1: 990\n    kphi_n_per_m_n2: 1528430\n"
            "    c_pa: 1040\n    phi_deg: 28\n    k_m: 0.025\n",
            7, "[0.1, 2]");
}

static void unknown_soil_name_is_refused_listing_the_soils(void **state)
{
    (void)state;
    refused("  kind: flat\n  soil: quicksand\n", 6, "unknown soil 'quicksand'");
    refused("  kind: flat\n  soil: quicksand\n", 6, "dry_sand_lll");
}

static void soil_as_a_list_is_refused(void **state)
{
    (void)state;
    refused("  kind: flat\n  soil: [1, 2]\n", 6, "must be a soil name");
}

static void unknown_parameter_is_refused(void **state)
{
    (void)state;
    refused("  kind: flat\n  soil: {n: 1.1, grousers: 12}\n", 6, "grousers");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(named_soil_switches_the_soil_on),
        cmocka_unit_test(explicit_parameters_on_a_slope),
        cmocka_unit_test(no_soil_key_keeps_rigid_ground),
        cmocka_unit_test(negative_modulus_is_refused_with_the_range),
        cmocka_unit_test(phi_of_90_degrees_is_refused),
        cmocka_unit_test(exponent_outside_its_range_is_refused),
        cmocka_unit_test(unknown_soil_name_is_refused_listing_the_soils),
        cmocka_unit_test(soil_as_a_list_is_refused),
        cmocka_unit_test(unknown_parameter_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
