/*
 * test_rover_load.c — the rover loader and the yaml_doc layer under it:
 * the shipped rovers load with their documented values; every kind of bad
 * file gives exactly one line "file:line:column: message" naming the key.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "rover_load.h"
#include "yaml_doc.h"

/* ---------------------------------------------------------------- helpers */

/* Loads sil/rovers/<name>.yaml (relative to ADE_SIL_ROOT or "."); fails the test on error. */
static void fx_load_rover(const char *name, rover_model_t *cfg)
{
    char err[512];
    if (rover_load_named(name, cfg, err, sizeof err) != ROVER_OK) {
        fail_msg("rover %s: %s", name, err);
    }
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *buf = malloc((size_t)n + 1U);
    assert_non_null(buf);
    assert_int_equal(fread(buf, 1U, (size_t)n, f), (size_t)n);
    buf[n] = '\0';
    fclose(f);
    return buf;
}

static const char *ivbb_path(void)
{
    static char path[512];
    (void)snprintf(path, sizeof path, "%s/sil/rovers/ivbb.yaml", rover_root());
    return path;
}

/* Writes the IVBB file with the first occurrence of `from` replaced by `to`. */
static const char *mutated(const char *from, const char *to)
{
    static char path[64];
    char *text = slurp(ivbb_path());
    char *at = strstr(text, from);
    assert_non_null(at);
    (void)snprintf(path, sizeof path, "/tmp/rover_bad_%d.yaml", (int)getpid());
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    fwrite(text, 1U, (size_t)(at - text), f);
    fputs(to, f);
    fputs(at + strlen(from), f);
    fclose(f);
    free(text);
    return path;
}

/* Line (1-based) of the first occurrence of needle in the IVBB file. */
static unsigned line_of(const char *needle)
{
    char *text = slurp(ivbb_path());
    char *at = strstr(text, needle);
    assert_non_null(at);
    unsigned line = 1U;
    for (char *c = text; c < at; c++) {
        line += *c == '\n' ? 1U : 0U;
    }
    free(text);
    return line;
}

static void expect_error(const char *path, unsigned line, unsigned col, const char *fragment)
{
    rover_model_t cfg;
    char err[1024];
    int rc = rover_load(path, &cfg, err, sizeof err);
    print_message("%s\n", err);
    assert_int_equal(rc, ROVER_ESCHEMA);
    char prefix[600];
    (void)snprintf(prefix, sizeof prefix, "%s:%u:%u: ", path, line, col);
    assert_true(strncmp(err, prefix, strlen(prefix)) == 0);
    assert_non_null(strstr(err, fragment));
    assert_null(strchr(err, '\n'));      /* one line */
    assert_int_equal(cfg.name[0], '\0'); /* nothing half-loaded */
}

/* ---------------------------------------------------------------- rovers */

static void test_shipped_rovers_load_with_reference_geometry_and_masses(void **state)
{
    (void)state;
    rover_model_t c;
    fx_load_rover("ivbb", &c);
    assert_string_equal(c.name, "ivbb");
    assert_true(c.gravity_mps2 == 9.81);
    assert_true(c.geometry.track_m == 1.20 && c.geometry.front_m == 0.70);
    assert_true(c.geometry.rear_m == 0.70 && c.geometry.wheel_radius_m == 0.125);
    assert_true(fabs(rover_total_mass_kg(&c) - 0.38 * 310.0) < 0.02 * 310.0);
    assert_int_equal(c.locomotion.ackermann_speed_at, ROVER_SPEED_AT_VIRTUAL_WHEEL);
    assert_true(c.locomotion.max_heading_deg == 35.0 && c.locomotion.max_speed_mps == 0.10);
    assert_true(c.locomotion.max_crab_deg == 60.0 && c.locomotion.crab_speed_mps == 0.03);
    assert_true(c.locomotion.max_steer_rate_radps == 0.4);
    assert_true(c.drive.gear_ratio == 1000.0 && c.drive.efficiency == 0.70);
    assert_true(c.steer.efficiency == 0.60 && c.steer_hard_stop_rad == 1.75);
    assert_int_equal(c.sensors.encoder_counts_per_rev, 2048);
    assert_int_equal(c.sensors.pot_adc_bits, 12);
    double x[6], y[6];
    rover_wheel_positions(&c, x, y);
    const double ex[6] = { 0.70, 0.70, 0.0, 0.0, -0.70, -0.70 };
    const double ey[6] = { 0.60, -0.60, 0.60, -0.60, 0.60, -0.60 };
    for (int w = 0; w < 6; w++) {
        assert_true(fabs(x[w] - ex[w]) < 1e-12 && fabs(y[w] - ey[w]) < 1e-12);
    }
    /* the IVBB's own drive gains (README "IVBB re-tuning"); ExoMars runs the firmware defaults */
    assert_int_equal(c.n_fw_params, 3);
    assert_non_null(rover_fw_param(&c, "drv.ki_a_per_rad"));
    assert_true(rover_fw_param(&c, "drv.ki_a_per_rad")->value == 2.5);
    assert_true(rover_fw_param(&c, "drv.w_pos_per_s")->value == 2.5);
    fx_load_rover("exomars", &c);
    assert_true(c.gravity_mps2 == 3.711);
    assert_true(c.geometry.track_m == 1.44 && c.geometry.front_m == 0.65);
    assert_true(c.geometry.rear_m == 0.805 && c.geometry.wheel_radius_m == 0.1425);
    assert_true(fabs(rover_total_mass_kg(&c) - 310.0) < 1e-9);
    assert_int_equal(c.locomotion.ackermann_speed_at, ROVER_SPEED_AT_CM);
    assert_int_equal(c.n_fw_params, 0);
}

static void test_load_named_resolves_root_paths_and_rejects_bad_names(void **state)
{
    (void)state;
    rover_model_t c;
    char err[512];
    assert_int_equal(rover_load_named(ivbb_path(), &c, err, sizeof err), ROVER_OK);
    assert_int_equal(rover_load_named("IVBB!", &c, err, sizeof err), ROVER_EARG);
    assert_non_null(strstr(err, "rover name"));
    assert_int_equal(rover_load_named("nosuchrover", &c, err, sizeof err), ROVER_EFILE);
    assert_non_null(strstr(err, "sil/rovers/nosuchrover.yaml:0:0: cannot open"));
    char *saved = strdup(rover_root());
    setenv("ADE_SIL_ROOT", "/nonexistent", 1);
    assert_string_equal(rover_root(), "/nonexistent");
    assert_int_equal(rover_load_named("ivbb", &c, err, sizeof err), ROVER_EFILE);
    setenv("ADE_SIL_ROOT", "", 1);
    assert_string_equal(rover_root(), ".");
    setenv("ADE_SIL_ROOT", saved, 1);
    free(saved);
    assert_int_equal(rover_load(NULL, &c, err, sizeof err), ROVER_EARG);
}

static void test_firmware_overrides_are_kept_as_name_value_pairs(void **state)
{
    (void)state;
    /* Two entries put in front of the IVBB's own (its drive gains, README "IVBB re-tuning"). */
    rover_model_t c;
    char err[512];
    fx_load_rover("ivbb", &c);
    const size_t own = c.n_fw_params;
    const char *p = mutated("firmware:\n", "firmware:\n  drv_kp: 0.5\n  str.ki: -2e-3\n");
    assert_int_equal(rover_load(p, &c, err, sizeof err), ROVER_OK);
    assert_int_equal(c.n_fw_params, own + 2U);
    assert_string_equal(c.fw_params[0].name, "drv_kp");
    assert_true(c.fw_params[0].value == 0.5);
    assert_true(rover_fw_param(&c, "str.ki")->value == -2e-3);
    assert_null(rover_fw_param(&c, "absent"));
    unlink(p);
    p = mutated("firmware:\n", "firmware:\n  drv kp!: 1\n");
    expect_error(p, line_of("firmware:\n") + 1U, 3U, "firmware parameter name 'drv kp!'");
    unlink(p);
    p = mutated("firmware:\n", "firmware:\n  kp: fast\n");
    expect_error(p, line_of("firmware:\n") + 1U, 7U, "'firmware.kp' must be a finite number");
    unlink(p);
}

static void test_syntax_error_names_file_line_and_column(void **state)
{
    (void)state;
    const char *p = mutated("  track_m: 1.20", "  track_m: [1.20");
    rover_model_t c;
    char err[512];
    assert_int_equal(rover_load(p, &c, err, sizeof err), ROVER_ESCHEMA);
    print_message("%s\n", err);
    char prefix[600];
    (void)snprintf(prefix, sizeof prefix, "%s:", p);
    assert_true(strncmp(err, prefix, strlen(prefix)) == 0);
    assert_non_null(strstr(err, "YAML syntax error"));
    assert_null(strchr(err, '\n'));
    unlink(p);
}

static void test_unknown_key_is_rejected_at_its_position_naming_it(void **state)
{
    (void)state;
    const char *p = mutated("  track_m: 1.20", "  trak_m: 1.20");
    expect_error(p, line_of("  track_m: 1.20"), 3U, "unknown key 'trak_m' in 'geometry'");
    unlink(p);
    p = mutated("name: ivbb", "name: ivbb\ncolour: red");
    expect_error(p, line_of("name: ivbb") + 1U, 1U, "unknown key 'colour' in '(root)'");
    unlink(p);
}

static void test_wrong_type_names_the_key_and_the_value(void **state)
{
    (void)state;
    const char *p = mutated("  gear_ratio: 1000 ", "  gear_ratio: \"1000\"");
    expect_error(p, line_of("  gear_ratio: 1000 "), 15U, "'drive.gear_ratio' must be a number");
    unlink(p);
    p = mutated("  pot_adc_bits: 12", "  pot_adc_bits: 12.5");
    expect_error(p, line_of("  pot_adc_bits: 12"), 17U, "'sensors.pot_adc_bits' must be an integer");
    unlink(p);
    p = mutated("  body_inertia_kgm2: [4.99, 7.45, 11.21]", "  body_inertia_kgm2: [4.99, 7.45]");
    expect_error(p, line_of("  body_inertia_kgm2:"), 22U, "exactly 3 numbers");
    unlink(p);
    p = mutated("name: ivbb", "name: [ivbb]");
    expect_error(p, line_of("name: ivbb"), 7U, "'name' must be a string, got a sequence");
    unlink(p);
    p = mutated("ackermann_speed_at: virtual_wheel", "ackermann_speed_at: wheel");
    expect_error(p, line_of("ackermann_speed_at:"), 23U, "must be one of cm, virtual_wheel");
    unlink(p);
}

static void test_out_of_range_and_inconsistent_values_are_rejected(void **state)
{
    (void)state;
    const char *p = mutated("  efficiency: 0.70", "  efficiency: 1.70");
    expect_error(p, line_of("  efficiency: 0.70"), 15U, "'drive.efficiency' = 1.70 is outside");
    unlink(p);
    p = mutated("  steer_joint_limit_rad: 1.70", "  steer_joint_limit_rad: 1.90");
    expect_error(p, line_of("  steer_joint_limit_rad:"), 26U, "exceeds the hard stop");
    unlink(p);
    p = mutated("  side_pivot_x_m: 0.35", "  side_pivot_x_m: 0.95");
    expect_error(p, line_of("  side_pivot_x_m:"), 19U, "between the middle");
    unlink(p);
}

static void test_missing_required_key_names_the_mapping_and_the_key(void **state)
{
    (void)state;
    const char *p = mutated("  rear_m: 0.70 ", "  # rear_m removed ");
    expect_error(p, line_of("  track_m: 1.20"), 3U, "'geometry' is missing the required key 'rear_m'");
    unlink(p);
    p = mutated("gravity_mps2: 9.81", "# no gravity");
    expect_error(p, line_of("name: ivbb"), 1U, "missing the required key 'gravity_mps2'");
    unlink(p);
}

/* ---------------------------------------------------------------- yaml_doc */

static ydoc_t *parse(const char *text)
{
    ydoc_t *d = NULL;
    char err[256];
    int rc = ydoc_parse_string("<t>", text, strlen(text), &d, err, sizeof err);
    if (rc != YDOC_OK) {
        fail_msg("%s", err);
    }
    return d;
}

static void test_yaml_doc_tree_keeps_positions_paths_and_kinds(void **state)
{
    (void)state;
    ydoc_t *d = parse("a:\n  b: [1, 2, {c: x}]\n  q: 'quoted'\n  n: ~\n");
    const ydoc_node_t *r = ydoc_root(d);
    assert_int_equal(ydoc_kind(r), YDOC_MAPPING);
    const ydoc_node_t *b = ydoc_find(ydoc_find(r, "a"), "b");
    assert_int_equal(ydoc_kind(b), YDOC_SEQUENCE);
    assert_int_equal(ydoc_count(b), 3);
    assert_int_equal(ydoc_line(b), 2);
    assert_int_equal(ydoc_column(b), 6);
    const ydoc_node_t *c = ydoc_find(ydoc_at(b, 2), "c");
    char path[64];
    assert_int_equal(ydoc_path(c, path, sizeof path), strlen("a.b[2].c"));
    assert_string_equal(path, "a.b[2].c");
    char small[4];
    (void)ydoc_path(c, small, sizeof small);
    assert_string_equal(small, "a.b");
    assert_string_equal(ydoc_text(c), "x");
    assert_ptr_equal(ydoc_parent(ydoc_parent(c)), b);
    const ydoc_node_t *q = ydoc_find(ydoc_find(r, "a"), "q");
    assert_true(ydoc_is_quoted(q));
    assert_int_equal(ydoc_kind(ydoc_find(ydoc_find(r, "a"), "n")), YDOC_NULL);
    assert_null(ydoc_at(b, 3));
    assert_null(ydoc_find(b, "x"));
    assert_string_equal(ydoc_kind_name(YDOC_SEQUENCE), "sequence");
    assert_string_equal(ydoc_kind_name((ydoc_kind_t)99), "unknown");
    ydoc_free(d);
}

static void test_yaml_doc_typed_getters_check_type_range_and_presence(void **state)
{
    (void)state;
    ydoc_t *d = parse("x: 2.5\ni: 0x10\nb: true\ns: hello\nq: \"3\"\nv: [1, 2]\nm: {}\n");
    const ydoc_node_t *r = ydoc_root(d);
    char err[256];
    double x = 0.0;
    long i = 0;
    bool b = false;
    char s[8];
    assert_int_equal(ydoc_get_double(d, r, "x", 0.0, 3.0, &x, err, sizeof err), YDOC_OK);
    assert_true(x == 2.5);
    assert_int_equal(ydoc_get_double(d, r, "x", 0.0, 1.0, &x, err, sizeof err), YDOC_ERANGE);
    assert_string_equal(err, "<t>:1:4: 'x' = 2.5 is outside [0, 1]");
    assert_int_equal(ydoc_get_long(d, r, "i", 0, 100, &i, err, sizeof err), YDOC_OK);
    assert_int_equal(i, 16);
    assert_int_equal(ydoc_get_long(d, r, "x", 0, 100, &i, err, sizeof err), YDOC_ETYPE);
    assert_int_equal(ydoc_get_bool(d, r, "b", &b, err, sizeof err), YDOC_OK);
    assert_true(b);
    assert_int_equal(ydoc_get_bool(d, r, "s", &b, err, sizeof err), YDOC_ETYPE);
    assert_int_equal(ydoc_get_string(d, r, "s", s, sizeof s, err, sizeof err), YDOC_OK);
    assert_string_equal(s, "hello");
    assert_int_equal(ydoc_get_string(d, r, "s", s, 3U, err, sizeof err), YDOC_ERANGE);
    assert_int_equal(ydoc_get_double(d, r, "q", 0.0, 9.0, &x, err, sizeof err), YDOC_ETYPE);
    assert_non_null(strstr(err, "quoted string"));
    assert_int_equal(ydoc_get_double(d, r, "v", 0.0, 9.0, &x, err, sizeof err), YDOC_ETYPE);
    assert_int_equal(ydoc_get_double(d, r, "nope", 0.0, 9.0, &x, err, sizeof err), YDOC_EMISSING);
    assert_string_equal(err, "<t>:1:1: '(root)' is missing the required key 'nope'");
    assert_int_equal(ydoc_opt_double(d, r, "nope", 0.0, 9.0, 4.0, &x, err, sizeof err), YDOC_OK);
    assert_true(x == 4.0);
    assert_int_equal(ydoc_opt_long(d, r, "nope", 0, 9, 5, &i, err, sizeof err), YDOC_OK);
    assert_int_equal(i, 5);
    assert_int_equal(ydoc_opt_bool(d, r, "b", false, &b, err, sizeof err), YDOC_OK);
    assert_true(b);
    assert_int_equal(ydoc_opt_string(d, r, "nope", "dflt", s, sizeof s, err, sizeof err), YDOC_OK);
    assert_string_equal(s, "dflt");
    const ydoc_node_t *n = NULL;
    assert_int_equal(ydoc_get_seq(d, r, "v", &n, err, sizeof err), YDOC_OK);
    assert_int_equal(ydoc_get_map(d, r, "v", &n, err, sizeof err), YDOC_ETYPE);
    assert_int_equal(ydoc_get_map(d, r, "m", &n, err, sizeof err), YDOC_OK);
    double v[2];
    assert_int_equal(ydoc_get_doubles(d, r, "v", 2U, 0.0, 9.0, v, err, sizeof err), YDOC_OK);
    assert_true(v[0] == 1.0 && v[1] == 2.0);
    assert_int_equal(ydoc_get_double(d, ydoc_find(r, "v"), "k", 0.0, 1.0, &x, err, sizeof err), YDOC_ETYPE);
    static const char *const allowed[] = { "x", "i", "b", "s", "q", "v" };
    assert_int_equal(ydoc_check_keys(d, r, allowed, 6U, err, sizeof err), YDOC_EKEY);
    assert_non_null(strstr(err, "<t>:7:1: unknown key 'm' in '(root)' (allowed: x, i, b"));
    ydoc_free(d);
}

static void test_yaml_doc_rejects_duplicates_aliases_and_complex_keys(void **state)
{
    (void)state;
    const char *bad[] = { "a: 1\na: 2\n", "a: &x 1\nb: *x\n", "? [1, 2]\n: 3\n", "a: 1\n---\nb: 2\n",
                          "a: [1\n" };
    const char *frag[] = { "<t>:2:1: duplicate key 'a'", "<t>:2:4: aliases", "must be a scalar",
                           "only one YAML document", "YAML syntax error" };
    for (int k = 0; k < 5; k++) {
        ydoc_t *d = (ydoc_t *)1;
        char err[256] = "";
        int rc = ydoc_parse_string("<t>", bad[k], strlen(bad[k]), &d, err, sizeof err);
        print_message("%s\n", err);
        assert_int_equal(rc, YDOC_ESYNTAX);
        assert_null(d);
        assert_non_null(strstr(err, frag[k]));
    }
    ydoc_t *d = NULL;
    char err[64];
    assert_int_equal(ydoc_parse_file("/nonexistent.yaml", &d, err, sizeof err), YDOC_EIO);
    assert_int_equal(ydoc_parse_string("<t>", "", 0U, &d, err, sizeof err), YDOC_OK);
    assert_int_equal(ydoc_kind(ydoc_root(d)), YDOC_NULL);
    ydoc_free(d);
    ydoc_free(NULL);
    /* Deep nesting is refused, not recursed into. */
    char deep[400];
    memset(deep, '[', 70);
    deep[70] = '\0';
    assert_int_equal(ydoc_parse_string("<t>", deep, strlen(deep), &d, err, sizeof err), YDOC_ESYNTAX);
    assert_int_equal(ydoc_parse_string("<t>", NULL, 0U, &d, NULL, 0U), YDOC_EARG);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shipped_rovers_load_with_reference_geometry_and_masses),
        cmocka_unit_test(test_load_named_resolves_root_paths_and_rejects_bad_names),
        cmocka_unit_test(test_firmware_overrides_are_kept_as_name_value_pairs),
        cmocka_unit_test(test_syntax_error_names_file_line_and_column),
        cmocka_unit_test(test_unknown_key_is_rejected_at_its_position_naming_it),
        cmocka_unit_test(test_wrong_type_names_the_key_and_the_value),
        cmocka_unit_test(test_out_of_range_and_inconsistent_values_are_rejected),
        cmocka_unit_test(test_missing_required_key_names_the_mapping_and_the_key),
        cmocka_unit_test(test_yaml_doc_tree_keeps_positions_paths_and_kinds),
        cmocka_unit_test(test_yaml_doc_typed_getters_check_type_range_and_presence),
        cmocka_unit_test(test_yaml_doc_rejects_duplicates_aliases_and_complex_keys),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
