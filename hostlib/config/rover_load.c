/* rover_load.c — table-driven loader for sil/rovers/<name>.yaml (see rover_load.h). */
#include "rover_load.h"

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "data_dir.h"
#include "yaml_doc.h"

/* One numeric field of a section: its key, where it goes, its allowed range. */
typedef enum { F_DOUBLE, F_U32, F_VEC2, F_VEC3 } field_kind_t;

typedef struct {
    const char *key;
    field_kind_t kind;
    size_t offset;
    double lo, hi;
} field_t;

#define FD(type, member, lo, hi)                              \
    {                                                         \
#member, F_DOUBLE, offsetof(type, member), (lo), (hi) \
    }
#define FU(type, member, lo, hi)                           \
    {                                                      \
#member, F_U32, offsetof(type, member), (lo), (hi) \
    }
#define FV2(type, member, lo, hi)                           \
    {                                                       \
#member, F_VEC2, offsetof(type, member), (lo), (hi) \
    }
#define FV3(type, member, lo, hi)                           \
    {                                                       \
#member, F_VEC3, offsetof(type, member), (lo), (hi) \
    }
#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

static const field_t GEOMETRY_FIELDS[] = {
    FD(rover_geometry_t, track_m, 0.2, 5.0),
    FD(rover_geometry_t, front_m, 0.1, 5.0),
    FD(rover_geometry_t, rear_m, 0.1, 5.0),
    FD(rover_geometry_t, wheel_radius_m, 0.02, 1.0),
    FD(rover_geometry_t, wheel_width_m, 0.01, 1.0),
    FD(rover_geometry_t, side_pivot_x_m, -5.0, 5.0),
    FD(rover_geometry_t, side_pivot_z_m, 0.01, 3.0),
    FD(rover_geometry_t, rear_pivot_x_m, -5.0, 0.0),
    FD(rover_geometry_t, rear_pivot_z_m, 0.01, 3.0),
    FD(rover_geometry_t, body_cm_z_m, 0.0, 3.0),
    FD(rover_geometry_t, side_bogie_cm_x_m, -5.0, 5.0),
    FD(rover_geometry_t, side_bogie_cm_z_m, -1.0, 3.0),
    FD(rover_geometry_t, rear_bogie_cm_z_m, -1.0, 3.0),
};

static const field_t MASS_FIELDS[] = {
    FD(rover_mass_t, body_kg, 0.1, 5000.0),        FV3(rover_mass_t, body_inertia_kgm2, 1e-6, 1e4),
    FD(rover_mass_t, side_bogie_kg, 0.01, 1000.0), FV3(rover_mass_t, side_bogie_inertia_kgm2, 1e-6, 1e4),
    FD(rover_mass_t, rear_bogie_kg, 0.01, 1000.0), FV3(rover_mass_t, rear_bogie_inertia_kgm2, 1e-6, 1e4),
    FD(rover_mass_t, wheel_kg, 0.01, 500.0),       FV2(rover_mass_t, wheel_inertia_kgm2, 1e-7, 1e3),
};

static const field_t ACTUATOR_FIELDS[] = {
    FD(rover_actuator_t, torque_constant_nm_per_a, 1e-4, 10.0),
    FD(rover_actuator_t, current_limit_a, 0.01, 100.0),
    FD(rover_actuator_t, rotor_inertia_kgm2, 0.0, 1.0),
    FD(rover_actuator_t, gear_ratio, 1.0, 1e5),
    FD(rover_actuator_t, efficiency, 0.01, 1.0),
    FD(rover_actuator_t, coulomb_friction_nm, 0.0, 10.0),
    FD(rover_actuator_t, viscous_friction_nms_per_rad, 0.0, 1.0),
    FD(rover_actuator_t, detent_torque_nm, 0.0, 10.0),
    FD(rover_actuator_t, stiction_rate_radps, 1e-6, 100.0),
    FD(rover_actuator_t, winding_resistance_ohm, 0.0, 1000.0),
};

static const field_t SENSOR_FIELDS[] = {
    FU(rover_sensors_t, encoder_counts_per_rev, 1, 65536),
    FU(rover_sensors_t, pot_adc_bits, 8, 16),
    FD(rover_sensors_t, pot_counts_at_zero, 0.0, 65535.0),
    FD(rover_sensors_t, pot_counts_per_rad, 1.0, 65535.0),
    FU(rover_sensors_t, pot_noise_counts, 0, 64),
    FU(rover_sensors_t, pot_open_below_counts, 0, 65535),
    FU(rover_sensors_t, pot_short_above_counts, 0, 65535),
    FD(rover_sensors_t, steer_rate_radps_per_count, 1e-6, 100.0),
    FD(rover_sensors_t, steer_rate_noise_radps, 0.0, 100.0),
    FD(rover_sensors_t, current_noise_ma, 0.0, 1000.0),
    FD(rover_sensors_t, ambient_temperature_c, -150.0, 150.0),
    FD(rover_sensors_t, temperature_noise_c, 0.0, 10.0),
    FD(rover_sensors_t, thermal_resistance_k_per_w, 0.0, 1000.0),
    FD(rover_sensors_t, thermal_time_constant_s, 0.1, 1e6),
};

static const field_t LOCOMOTION_FIELDS[] = {
    FD(rover_locomotion_t, max_heading_deg, 0.0, 90.0),
    FD(rover_locomotion_t, max_speed_mps, 0.0, 10.0),
    FD(rover_locomotion_t, max_crab_deg, 0.0, 90.0),
    FD(rover_locomotion_t, crab_speed_mps, 0.0, 10.0),
    FD(rover_locomotion_t, max_yaw_rate_degps, 0.0, 180.0),
    FD(rover_locomotion_t, steer_tolerance_deg, 0.0, 45.0),
    FD(rover_locomotion_t, max_steer_rate_radps, 1e-3, 10.0),
    FD(rover_locomotion_t, max_steer_accel_radps2, 1e-3, 100.0),
    FD(rover_locomotion_t, max_wheel_accel_radps2, 1e-3, 100.0),
    FD(rover_locomotion_t, speed_rate_limit_mps2, 1e-4, 10.0),
    FD(rover_locomotion_t, heading_rate_limit_degps, 1e-3, 360.0),
    FD(rover_locomotion_t, steer_joint_limit_rad, 0.1, 3.2),
};

static const char *const SPEED_REFS[] = { "cm", "virtual_wheel" };
static const char *const TOP_KEYS[] = { "name",  "gravity_mps2", "geometry",   "mass",    "drive",
                                        "steer", "sensors",      "locomotion", "firmware" };

/* Reads every field of table from map into the struct at base; also rejects
 * keys that are neither in the table nor in extra[]. */
static int read_fields(const ydoc_t *doc, const ydoc_node_t *map, const field_t *table, size_t n,
                       const char *const *extra, size_t n_extra, void *base, char *err, size_t errlen)
{
    const char *allowed[32] = { NULL };
    size_t na = 0U;
    for (size_t i = 0; i < n && na < COUNT(allowed); i++) {
        allowed[na++] = table[i].key;
    }
    for (size_t i = 0; i < n_extra && na < COUNT(allowed); i++) {
        allowed[na++] = extra[i];
    }
    int rc = ydoc_check_keys(doc, map, allowed, na, err, errlen);
    for (size_t i = 0; i < n && rc == YDOC_OK; i++) {
        const field_t *f = &table[i];
        unsigned char *dst = (unsigned char *)base + f->offset;
        switch (f->kind) {
        case F_DOUBLE:
            rc = ydoc_get_double(doc, map, f->key, f->lo, f->hi, (double *)(void *)dst, err, errlen);
            break;
        case F_U32: {
            long v = 0;
            rc = ydoc_get_long(doc, map, f->key, (long)f->lo, (long)f->hi, &v, err, errlen);
            *(uint32_t *)(void *)dst = (uint32_t)v;
            break;
        }
        case F_VEC2:
            rc = ydoc_get_doubles(doc, map, f->key, 2U, f->lo, f->hi, (double *)(void *)dst, err, errlen);
            break;
        case F_VEC3:
            rc = ydoc_get_doubles(doc, map, f->key, 3U, f->lo, f->hi, (double *)(void *)dst, err, errlen);
            break;
        default:
            rc = ydoc_error(doc, map, false, YDOC_EARG, err, errlen, "internal: bad field kind");
            break;
        }
    }
    return rc;
}

static int read_section(const ydoc_t *doc, const ydoc_node_t *root, const char *key, const field_t *table,
                        size_t n, const char *const *extra, size_t n_extra, void *base,
                        const ydoc_node_t **map_out, char *err, size_t errlen)
{
    const ydoc_node_t *map;
    int rc = ydoc_get_map(doc, root, key, &map, err, errlen);
    if (rc == YDOC_OK) {
        rc = read_fields(doc, map, table, n, extra, n_extra, base, err, errlen);
    }
    if (map_out != NULL) {
        *map_out = map;
    }
    return rc;
}

static bool valid_name_char(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.';
}

static int read_firmware(const ydoc_t *doc, const ydoc_node_t *root, rover_model_t *cfg, char *err,
                         size_t errlen)
{
    const ydoc_node_t *map;
    int rc = ydoc_get_map(doc, root, "firmware", &map, err, errlen);
    if (rc != YDOC_OK) {
        return rc;
    }
    size_t n = ydoc_count(map);
    if (n > ROVER_FW_PARAMS_MAX) {
        return ydoc_error(doc, map, false, YDOC_ERANGE, err, errlen,
                          "'firmware' holds %zu parameters, at most %d are allowed", n, ROVER_FW_PARAMS_MAX);
    }
    for (size_t i = 0; i < n; i++) {
        const ydoc_node_t *v = ydoc_at(map, i);
        const char *name = ydoc_key(v);
        size_t len = strlen(name);
        bool ok = len > 0U && len < ROVER_FW_NAME_MAX;
        for (size_t k = 0; k < len && ok; k++) {
            ok = valid_name_char(name[k]);
        }
        if (!ok) {
            return ydoc_error(doc, v, true, YDOC_EKEY, err, errlen,
                              "firmware parameter name '%s' must be 1..%d characters of "
                              "[A-Za-z0-9_.]",
                              name, ROVER_FW_NAME_MAX - 1);
        }
        rc = ydoc_as_double(doc, v, -1e30, 1e30, &cfg->fw_params[i].value, err, errlen);
        if (rc != YDOC_OK) {
            return rc;
        }
        memcpy(cfg->fw_params[i].name, name, len + 1U);
    }
    cfg->n_fw_params = n;
    return YDOC_OK;
}

static int read_locomotion(const ydoc_t *doc, const ydoc_node_t *root, rover_model_t *cfg, char *err,
                           size_t errlen)
{
    static const char *const extra[] = { "ackermann_speed_at" };
    const ydoc_node_t *map;
    int rc = read_section(doc, root, "locomotion", LOCOMOTION_FIELDS, COUNT(LOCOMOTION_FIELDS), extra,
                          COUNT(extra), &cfg->locomotion, &map, err, errlen);
    if (rc != YDOC_OK) {
        return rc;
    }
    size_t idx = 0U;
    rc = ydoc_get_enum(doc, map, "ackermann_speed_at", SPEED_REFS, COUNT(SPEED_REFS), &idx, err, errlen);
    cfg->locomotion.ackermann_speed_at = idx == 0U ? ROVER_SPEED_AT_CM : ROVER_SPEED_AT_VIRTUAL_WHEEL;
    return rc;
}

/* Relations between fields that single ranges cannot express. */
static int check_consistency(const ydoc_t *doc, const ydoc_node_t *root, const rover_model_t *c, char *err,
                             size_t errlen)
{
    const ydoc_node_t *g = ydoc_find(root, "geometry");
    const ydoc_node_t *s = ydoc_find(root, "sensors");
    const ydoc_node_t *lo = ydoc_find(root, "locomotion");
    const rover_geometry_t *ge = &c->geometry;
    if (ge->side_pivot_x_m <= 0.0 || ge->side_pivot_x_m >= ge->front_m) {
        return ydoc_error(doc, ydoc_find(g, "side_pivot_x_m"), false, YDOC_ERANGE, err, errlen,
                          "'geometry.side_pivot_x_m' must lie between the middle (0) and front "
                          "(%g) axles",
                          ge->front_m);
    }
    double full = (double)((1UL << c->sensors.pot_adc_bits) - 1UL);
    if ((double)c->sensors.pot_short_above_counts > full || c->sensors.pot_counts_at_zero > full ||
        c->sensors.pot_open_below_counts >= c->sensors.pot_short_above_counts) {
        return ydoc_error(doc, ydoc_find(s, "pot_short_above_counts"), false, YDOC_ERANGE, err, errlen,
                          "'sensors' potentiometer thresholds must satisfy open_below < "
                          "short_above <= %g and counts_at_zero <= %g",
                          full, full);
    }
    if (c->locomotion.steer_joint_limit_rad > c->steer_hard_stop_rad) {
        return ydoc_error(doc, ydoc_find(lo, "steer_joint_limit_rad"), false, YDOC_ERANGE, err, errlen,
                          "'locomotion.steer_joint_limit_rad' (%g) exceeds the hard stop "
                          "'steer.hard_stop_rad' (%g)",
                          c->locomotion.steer_joint_limit_rad, c->steer_hard_stop_rad);
    }
    return YDOC_OK;
}

static int load_doc(const ydoc_t *doc, rover_model_t *cfg, char *err, size_t errlen)
{
    static const char *const steer_extra[] = { "hard_stop_rad" };
    const ydoc_node_t *root = ydoc_root(doc);
    int rc = ydoc_check_keys(doc, root, TOP_KEYS, COUNT(TOP_KEYS), err, errlen);
    if (rc == YDOC_OK) {
        rc = ydoc_get_string(doc, root, "name", cfg->name, sizeof cfg->name, err, errlen);
    }
    if (rc == YDOC_OK) {
        rc = ydoc_get_double(doc, root, "gravity_mps2", 0.1, 30.0, &cfg->gravity_mps2, err, errlen);
    }
    if (rc == YDOC_OK) {
        rc = read_section(doc, root, "geometry", GEOMETRY_FIELDS, COUNT(GEOMETRY_FIELDS), NULL, 0U,
                          &cfg->geometry, NULL, err, errlen);
    }
    if (rc == YDOC_OK) {
        rc = read_section(doc, root, "mass", MASS_FIELDS, COUNT(MASS_FIELDS), NULL, 0U, &cfg->mass, NULL, err,
                          errlen);
    }
    if (rc == YDOC_OK) {
        rc = read_section(doc, root, "drive", ACTUATOR_FIELDS, COUNT(ACTUATOR_FIELDS), NULL, 0U, &cfg->drive,
                          NULL, err, errlen);
    }
    const ydoc_node_t *steer = NULL;
    if (rc == YDOC_OK) {
        rc = read_section(doc, root, "steer", ACTUATOR_FIELDS, COUNT(ACTUATOR_FIELDS), steer_extra,
                          COUNT(steer_extra), &cfg->steer, &steer, err, errlen);
    }
    if (rc == YDOC_OK) {
        rc = ydoc_get_double(doc, steer, "hard_stop_rad", 0.1, 3.2, &cfg->steer_hard_stop_rad, err, errlen);
    }
    if (rc == YDOC_OK) {
        rc = read_section(doc, root, "sensors", SENSOR_FIELDS, COUNT(SENSOR_FIELDS), NULL, 0U, &cfg->sensors,
                          NULL, err, errlen);
    }
    if (rc == YDOC_OK) {
        rc = read_locomotion(doc, root, cfg, err, errlen);
    }
    if (rc == YDOC_OK) {
        rc = read_firmware(doc, root, cfg, err, errlen);
    }
    if (rc == YDOC_OK) {
        rc = check_consistency(doc, root, cfg, err, errlen);
    }
    return rc;
}

int rover_load(const char *path, rover_model_t *cfg, char *err, size_t errlen)
{
    if (path == NULL || cfg == NULL) {
        if (err != NULL && errlen > 0U) {
            (void)snprintf(err, errlen, "<rover>:0:0: NULL argument");
        }
        return ROVER_EARG;
    }
    memset(cfg, 0, sizeof *cfg);
    ydoc_t *doc = NULL;
    int rc = ydoc_parse_file(path, &doc, err, errlen);
    if (rc != YDOC_OK) {
        return rc == YDOC_EIO ? ROVER_EFILE : ROVER_ESCHEMA;
    }
    rc = load_doc(doc, cfg, err, errlen);
    ydoc_free(doc);
    if (rc != YDOC_OK) {
        memset(cfg, 0, sizeof *cfg);
        return ROVER_ESCHEMA;
    }
    size_t len = strlen(path);
    if (len >= sizeof cfg->source_path) {
        len = sizeof cfg->source_path - 1U;
    }
    memcpy(cfg->source_path, path, len);
    cfg->source_path[len] = '\0';
    return ROVER_OK;
}

const char *rover_root(void)
{
    const char *r = getenv("ADE_SIL_ROOT");
    return (r != NULL && r[0] != '\0') ? r : ".";
}

static bool looks_like_path(const char *s)
{
    size_t n = strlen(s);
    return strchr(s, '/') != NULL || (n >= 5U && strcmp(s + n - 5U, ".yaml") == 0);
}

int rover_load_named(const char *name_or_path, rover_model_t *cfg, char *err, size_t errlen)
{
    if (name_or_path == NULL || cfg == NULL) {
        return rover_load(NULL, cfg, err, errlen);
    }
    if (looks_like_path(name_or_path)) {
        return rover_load(name_or_path, cfg, err, errlen);
    }
    bool ok = name_or_path[0] != '\0' && strlen(name_or_path) < ROVER_NAME_MAX;
    for (const char *p = name_or_path; *p != '\0' && ok; p++) {
        ok = (*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') || *p == '_' || *p == '-';
    }
    if (!ok) {
        if (err != NULL && errlen > 0U) {
            (void)snprintf(err, errlen, "%s:0:0: rover name must be [a-z0-9_-], 1..%d characters",
                           name_or_path, ROVER_NAME_MAX - 1);
        }
        memset(cfg, 0, sizeof *cfg);
        return ROVER_EARG;
    }
    char path[ROVER_PATH_MAX];
    char file[ROVER_NAME_MAX + 8];
    data_dir_t dir;
    data_dir_find(&dir);
    (void)snprintf(file, sizeof file, "%s.yaml", name_or_path);
    if (data_dir_path(&dir, DATA_ROVERS, file, path, sizeof path) != 0) {
        if (err != NULL && errlen > 0U) {
            (void)snprintf(err, errlen, "%s:0:0: rover path too long", name_or_path);
        }
        memset(cfg, 0, sizeof *cfg);
        return ROVER_EARG;
    }
    return rover_load(path, cfg, err, errlen);
}
