/*
 * test_data_dir.c — finding the data folder (hostlib/config/data_dir.h): the
 * environment overrides in their order, an installed copy found from the
 * program's own path, a checkout found above its build tree, the current
 * folder only when neither is there, and the paths of each layout.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "data_dir.h"
#include "rover_load.h"
#include "soil_load.h"

/* A scratch folder per test, removed (with what the test made) by teardown. */
static char g_tmp[256];

static int setup(void **state)
{
    (void)state;
    (void)snprintf(g_tmp, sizeof g_tmp, "/tmp/data_dir_test_XXXXXX");
    assert_non_null(mkdtemp(g_tmp));
    /* Saved for teardown: the tests change the environment the suite runs in. */
    const char *root = getenv("ADE_SIL_ROOT");
    *state = root != NULL ? strdup(root) : NULL;
    (void)unsetenv("ADE_SIL_ROOT");
    (void)unsetenv("ADE_SIL_DATADIR");
    return 0;
}

static int teardown(void **state)
{
    char cmd[300];
    (void)snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_tmp);
    assert_int_equal(system(cmd), 0);
    (void)unsetenv("ADE_SIL_DATADIR");
    if (*state != NULL) {
        (void)setenv("ADE_SIL_ROOT", *state, 1);
        free(*state);
    }
    return 0;
}

/* Makes <g_tmp>/<rel> (and its folders) as an empty file, mode mode. */
static void make_file(const char *rel, mode_t mode)
{
    char path[512];
    (void)snprintf(path, sizeof path, "%s/%s", g_tmp, rel);
    for (char *p = path + strlen(g_tmp) + 1U; (p = strchr(p, '/')) != NULL; p++) {
        *p = '\0';
        (void)mkdir(path, 0755);
        *p = '/';
    }
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    assert_int_equal(fclose(f), 0);
    assert_int_equal(chmod(path, mode), 0);
}

static const char *at(const char *rel)
{
    static char path[512];
    (void)snprintf(path, sizeof path, "%s/%s", g_tmp, rel);
    return path;
}

static void test_datadir_variable_wins_over_root_and_is_an_installed_layout(void **state)
{
    (void)state;
    data_dir_t d;
    (void)setenv("ADE_SIL_ROOT", "/checkout", 1);
    (void)setenv("ADE_SIL_DATADIR", "/opt/ade/share/ade-sil", 1);
    data_dir_find_for("/usr/bin/ade-sil", &d);
    assert_string_equal(d.root, "/opt/ade/share/ade-sil");
    assert_true(d.installed);
    assert_string_equal(d.how, "ADE_SIL_DATADIR");
    char p[256];
    assert_int_equal(data_dir_path(&d, DATA_ROVERS, "ivbb.yaml", p, sizeof p), 0);
    assert_string_equal(p, "/opt/ade/share/ade-sil/rovers/ivbb.yaml");
}

static void test_root_variable_is_a_source_tree_and_empty_values_are_ignored(void **state)
{
    (void)state;
    data_dir_t d;
    (void)setenv("ADE_SIL_DATADIR", "", 1);
    (void)setenv("ADE_SIL_ROOT", "/checkout", 1);
    data_dir_find_for(NULL, &d);
    assert_string_equal(d.root, "/checkout");
    assert_false(d.installed);
    char p[256];
    assert_int_equal(data_dir_path(&d, DATA_TOOLS, "report.py", p, sizeof p), 0);
    assert_string_equal(p, "/checkout/sil/tools/report.py");
    assert_int_equal(data_dir_path(&d, DATA_DBC, NULL, p, sizeof p), 0);
    assert_string_equal(p, "/checkout/can_db");
}

static void test_an_installed_copy_is_found_from_the_program_s_prefix(void **state)
{
    (void)state;
    make_file("usr/share/ade-sil/rovers/soils.yaml", 0644);
    data_dir_t d;
    data_dir_find_for(at("usr/bin/ade-sil"), &d);
    assert_string_equal(d.root, at("usr/share/ade-sil"));
    assert_true(d.installed);
    char p[512];
    assert_int_equal(data_dir_path(&d, DATA_SCENARIOS, "validation", p, sizeof p), 0);
    assert_string_equal(p, at("usr/share/ade-sil/scenarios/validation"));
}

static void test_a_checkout_is_found_above_the_build_tree(void **state)
{
    (void)state;
    make_file("src/sil/rovers/soils.yaml", 0644);
    data_dir_t d;
    data_dir_find_for(at("src/build/san/tests/sil/scenario/test_x"), &d);
    assert_string_equal(d.root, at("src"));
    assert_false(d.installed);
    char p[512];
    assert_int_equal(data_dir_path(&d, DATA_CAMPAIGNS, "crc_escape.yaml", p, sizeof p), 0);
    assert_string_equal(p, at("src/sil/campaigns/crc_escape.yaml"));
}

static void test_the_current_folder_only_when_nothing_is_found(void **state)
{
    (void)state;
    data_dir_t d;
    data_dir_find_for(at("nowhere/bin/ade-sil"), &d);
    assert_string_equal(d.root, ".");
    assert_false(d.installed);
    assert_non_null(strstr(d.how, "current folder"));
    data_dir_find_for("relative/bin/ade-sil", &d); /* not absolute: not trusted */
    assert_string_equal(d.root, ".");
    data_dir_find_for("/ade-sil", &d);
    assert_string_equal(d.root, ".");
    data_dir_find_for("", &d);
    assert_string_equal(d.root, ".");
}

static void test_too_long_paths_and_unknown_kinds_give_nothing(void **state)
{
    (void)state;
    data_dir_t d;
    (void)setenv("ADE_SIL_ROOT", "/checkout", 1);
    data_dir_find_for(NULL, &d);
    char p[16];
    assert_int_equal(data_dir_path(&d, DATA_SCRIPTS, "example.yaml", p, sizeof p), -1);
    assert_string_equal(p, "");
    assert_string_equal(data_dir_subdir(&d, DATA_KIND_COUNT), "");
    assert_string_equal(data_dir_subdir(&d, DATA_SCRIPTS), "sil/scripts");
}

static void test_python_is_the_venv_of_the_layout_or_the_system_s(void **state)
{
    (void)state;
    data_dir_t d;
    char py[512];
    (void)setenv("ADE_SIL_ROOT", "/checkout", 1);
    data_dir_find_for(NULL, &d);
    assert_string_equal(data_dir_python(&d, py, sizeof py), "/checkout/.venv/bin/python");
    (void)setenv("ADE_SIL_DATADIR", g_tmp, 1);
    data_dir_find_for(NULL, &d);
    assert_string_equal(data_dir_python(&d, py, sizeof py), "/usr/bin/python3");
    make_file("venv/bin/python", 0755);
    assert_string_equal(data_dir_python(&d, py, sizeof py), at("venv/bin/python"));
}

static void test_the_loaders_read_the_data_folder(void **state)
{
    (void)state;
    (void)setenv("ADE_SIL_DATADIR", g_tmp, 1);
    char p[512];
    assert_string_equal(soil_default_path(p, sizeof p), at("rovers/soils.yaml"));
    rover_model_t cfg;
    char err[512];
    assert_int_equal(rover_load_named("ivbb", &cfg, err, sizeof err), ROVER_EFILE);
    assert_non_null(strstr(err, at("rovers/ivbb.yaml")));
    /* This process, not a given path: ADE_SIL_DATADIR still decides. */
    data_dir_t d;
    data_dir_find(&d);
    assert_string_equal(d.root, g_tmp);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_datadir_variable_wins_over_root_and_is_an_installed_layout,
                                        setup, teardown),
        cmocka_unit_test_setup_teardown(test_root_variable_is_a_source_tree_and_empty_values_are_ignored,
                                        setup, teardown),
        cmocka_unit_test_setup_teardown(test_an_installed_copy_is_found_from_the_program_s_prefix, setup,
                                        teardown),
        cmocka_unit_test_setup_teardown(test_a_checkout_is_found_above_the_build_tree, setup, teardown),
        cmocka_unit_test_setup_teardown(test_the_current_folder_only_when_nothing_is_found, setup, teardown),
        cmocka_unit_test_setup_teardown(test_too_long_paths_and_unknown_kinds_give_nothing, setup, teardown),
        cmocka_unit_test_setup_teardown(test_python_is_the_venv_of_the_layout_or_the_system_s, setup,
                                        teardown),
        cmocka_unit_test_setup_teardown(test_the_loaders_read_the_data_folder, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
