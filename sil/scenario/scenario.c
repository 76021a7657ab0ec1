/* scenario.c — SIL scenario loader; see scenario.h for the schema. */
#include "scenario.h"
#include "rover_fw_params.h"
#include "rover_loco.h"
#include "scenario_soil.h"

#include <libgen.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define DEG2RAD (M_PI / 180.0)

/* The plant's own default, so that a scenario without the key runs the
 * plant as its tests validated it. */
static long default_quickstep_iterations(void)
{
    plant_options_t o;
    plant_options_default(&o);
    return o.quickstep_iterations;
}

static int parse_rates(const ydoc_t *doc, const ydoc_node_t *m, scenario_t *sc, char *err, size_t errlen)
{
    static const char *const keys[] = { "obc_period_ms", "heartbeat_period_ms", "plant_step_ms",
                                        "record_period_ms", "quickstep_iterations" };
    long obc = 50, hb = 100, rec = 10, iters = default_quickstep_iterations();
    double step_ms = SCENARIO_DEFAULT_PLANT_STEP_MS;
    int rc = ydoc_check_keys(doc, m, keys, 5, err, errlen);
    if (rc == 0) {
        rc = ydoc_opt_long(doc, m, "obc_period_ms", 1, 1000, 50, &obc, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_long(doc, m, "heartbeat_period_ms", 1, 1000, 100, &hb, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_long(doc, m, "record_period_ms", 1, 10000, 10, &rec, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_long(doc, m, "quickstep_iterations", 1, 1000, iters, &iters, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_double(doc, m, "plant_step_ms", 0.05, 2.0, SCENARIO_DEFAULT_PLANT_STEP_MS, &step_ms,
                             err, errlen);
    }
    if (rc == 0) {
        /* 2 ms: one ODE step per two ticks, half-way samples between (plant.h) */
        const double sub = 1.0 / step_ms;
        if (step_ms != 2.0 && fabs(sub - round(sub)) > 1e-9) {
            return ydoc_error(doc, ydoc_find(m, "plant_step_ms"), false, YDOC_ERANGE, err, errlen,
                              "'rates.plant_step_ms' must divide 1 ms (1, 0.5, 0.25, ...) or be 2, got %g",
                              step_ms);
        }
    }
    sc->obc_period_ms = (uint32_t)obc;
    sc->heartbeat_period_ms = (uint32_t)hb;
    sc->record_period_ms = (uint32_t)rec;
    sc->quickstep_iterations = (int)iters;
    sc->plant_step_s = step_ms * 1e-3;
    return rc;
}

static int parse_boxes(const ydoc_t *doc, const ydoc_node_t *seq, plant_terrain_t *t, char *err,
                       size_t errlen)
{
    static const char *const keys[] = { "x_m", "y_m", "yaw_deg", "length_m", "width_m", "height_m" };
    if (ydoc_kind(seq) != YDOC_SEQUENCE) {
        return ydoc_error(doc, seq, true, YDOC_ETYPE, err, errlen, "'terrain.boxes' must be a list");
    }
    if (ydoc_count(seq) > PLANT_MAX_BOXES) {
        return ydoc_error(doc, seq, true, YDOC_ERANGE, err, errlen, "'terrain.boxes' holds at most %d boxes",
                          PLANT_MAX_BOXES);
    }
    int rc = 0;
    for (size_t i = 0; rc == 0 && i < ydoc_count(seq); i++) {
        const ydoc_node_t *b = ydoc_at(seq, i);
        plant_box_t *box = &t->boxes[i];
        double yaw = 0;
        rc = ydoc_check_keys(doc, b, keys, 6, err, errlen);
        if (rc == 0) {
            rc = ydoc_get_double(doc, b, "x_m", -1e4, 1e4, &box->x_m, err, errlen);
        }
        if (rc == 0) {
            rc = ydoc_get_double(doc, b, "y_m", -1e4, 1e4, &box->y_m, err, errlen);
        }
        if (rc == 0) {
            rc = ydoc_opt_double(doc, b, "yaw_deg", -360, 360, 0, &yaw, err, errlen);
        }
        if (rc == 0) {
            rc = ydoc_get_double(doc, b, "length_m", 1e-3, 1e3, &box->length_m, err, errlen);
        }
        if (rc == 0) {
            rc = ydoc_get_double(doc, b, "width_m", 1e-3, 1e3, &box->width_m, err, errlen);
        }
        if (rc == 0) {
            rc = ydoc_get_double(doc, b, "height_m", 1e-3, 10, &box->height_m, err, errlen);
        }
        box->yaw_rad = yaw * DEG2RAD;
    }
    t->n_boxes = ydoc_count(seq);
    return rc;
}

static int parse_slope(const ydoc_t *doc, const ydoc_node_t *m, plant_terrain_t *t, char *err, size_t errlen)
{
    double rx = 0, ry = 0;
    t->ground = PLANT_GROUND_SLOPE;
    int rc = ydoc_opt_double(doc, m, "rise_x_deg", -45, 45, 0, &rx, err, errlen);
    if (rc == 0) {
        rc = ydoc_opt_double(doc, m, "rise_y_deg", -45, 45, 0, &ry, err, errlen);
    }
    t->slope_rise_x_rad = rx * DEG2RAD;
    t->slope_rise_y_rad = ry * DEG2RAD;
    return rc;
}

/* The height map file, relative to the scenario's folder unless absolute. */
static int parse_heightfield(const ydoc_t *doc, const ydoc_node_t *m, const char *dir, plant_terrain_t *t,
                             char *err, size_t errlen)
{
    char file[PLANT_PATH_MAX / 2];
    t->ground = PLANT_GROUND_HEIGHTFIELD;
    int rc = ydoc_get_string(doc, m, "file", file, sizeof file, err, errlen);
    if (rc != 0) {
        return rc;
    }
    if (file[0] == '/') {
        snprintf(t->heightfield_path, sizeof t->heightfield_path, "%s", file);
    } else {
        snprintf(t->heightfield_path, sizeof t->heightfield_path, "%s/%s", dir, file);
    }
    rc = ydoc_get_double(doc, m, "cell_m", 1e-3, 100, &t->cell_m, err, errlen);
    if (rc == 0) {
        rc = ydoc_opt_double(doc, m, "height_scale_m", 1e-9, 100, 1.0, &t->height_scale_m, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_double(doc, m, "origin_x_m", -1e5, 1e5, 0.0, &t->origin_x_m, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_double(doc, m, "origin_y_m", -1e5, 1e5, 0.0, &t->origin_y_m, err, errlen);
    }
    return rc;
}

/* The keys of one terrain kind are refused under another (kind 1 slope, 2 heightfield). */
static int check_kind_keys(const ydoc_t *doc, const ydoc_node_t *m, size_t kind, char *err, size_t errlen)
{
    if (kind != 1 && (ydoc_find(m, "rise_x_deg") || ydoc_find(m, "rise_y_deg"))) {
        const ydoc_node_t *n =
            ydoc_find(m, "rise_x_deg") ? ydoc_find(m, "rise_x_deg") : ydoc_find(m, "rise_y_deg");
        return ydoc_error(doc, n, true, YDOC_EKEY, err, errlen, "'%s' applies to kind: slope only",
                          ydoc_key(n));
    }
    if (kind != 2 && ydoc_find(m, "file")) {
        return ydoc_error(doc, ydoc_find(m, "file"), true, YDOC_EKEY, err, errlen,
                          "'file' applies to kind: heightfield only");
    }
    return 0;
}

static int parse_terrain(const ydoc_t *doc, const ydoc_node_t *m, const char *dir, plant_terrain_t *t,
                         char *err, size_t errlen)
{
    static const char *const keys[] = { "kind",           "mu",         "rise_x_deg",
                                        "rise_y_deg",     "file",       "cell_m",
                                        "height_scale_m", "origin_x_m", "origin_y_m",
                                        "boxes",          "soil" };
    static const char *const kinds[] = { "flat", "slope", "heightfield" };
    size_t kind = 0;
    double mu = 0.8;
    int rc = ydoc_check_keys(doc, m, keys, 11, err, errlen);
    if (rc == 0) {
        rc = ydoc_get_enum(doc, m, "kind", kinds, 3, &kind, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_double(doc, m, "mu", 0.0, 5.0, 0.8, &mu, err, errlen);
    }
    if (rc != 0) {
        return rc;
    }
    plant_terrain_flat(t, mu);
    if (kind == 1) {
        rc = parse_slope(doc, m, t, err, errlen);
    } else if (kind == 2) {
        rc = parse_heightfield(doc, m, dir, t, err, errlen);
    }
    if (rc == 0) {
        rc = check_kind_keys(doc, m, kind, err, errlen);
    }
    const ydoc_node_t *boxes = ydoc_find(m, "boxes");
    if (rc == 0 && boxes) {
        rc = parse_boxes(doc, boxes, t, err, errlen);
    }
    const ydoc_node_t *soil = ydoc_find(m, "soil"); /* issue 16: deformable ground */
    if (rc == 0 && soil) {
        rc = scenario_parse_soil(doc, soil, t, err, errlen);
    }
    return rc;
}

static int parse_start(const ydoc_t *doc, const ydoc_node_t *m, plant_pose_t *p, char *err, size_t errlen)
{
    static const char *const keys[] = { "x_m", "y_m", "yaw_deg" };
    double yaw = 0;
    int rc = ydoc_check_keys(doc, m, keys, 3, err, errlen);
    if (rc == 0) {
        rc = ydoc_opt_double(doc, m, "x_m", -1e4, 1e4, 0, &p->x_m, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_double(doc, m, "y_m", -1e4, 1e4, 0, &p->y_m, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_double(doc, m, "yaw_deg", -360, 360, 0, &yaw, err, errlen);
    }
    p->yaw_rad = yaw * DEG2RAD;
    return rc;
}

/* The top-level scalars: name, description, rover (loaded here), seed,
 * duration and the locomotion switch. */
static int parse_header(const ydoc_t *doc, const ydoc_node_t *root, scenario_t *sc, long *seed,
                        bool *locomotion, char *err, size_t errlen)
{
    static const char *const keys[] = {
        "name",  "description", "rover",    "seed",   "duration_s", "rates",           "terrain",
        "start", "locomotion",  "commands", "expect", "faults",     "visual_odometry", "slip_monitor"
    };
    int rc = 0;
    if (ydoc_kind(root) != YDOC_MAPPING) {
        rc = ydoc_error(doc, root, false, YDOC_ETYPE, err, errlen,
                        "a scenario must be a mapping (name, rover, duration_s, commands, ...)");
    }
    if (rc == 0) {
        rc = ydoc_check_keys(doc, root, keys, sizeof keys / sizeof keys[0], err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_bool(doc, root, "locomotion", true, locomotion, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_get_string(doc, root, "name", sc->name, sizeof sc->name, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_string(doc, root, "description", "", sc->description, sizeof sc->description, err,
                             errlen);
    }
    if (rc == 0) {
        rc = ydoc_get_string(doc, root, "rover", sc->rover_name, sizeof sc->rover_name, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_long(doc, root, "seed", 0, 0x7fffffffL, 1, seed, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_get_double(doc, root, "duration_s", 1e-3, OBC_SCRIPT_MAX_DURATION_S, &sc->duration_s, err,
                             errlen);
    }
    if (rc == 0) {
        char rerr[512];
        const ydoc_node_t *rn = ydoc_find(root, "rover");
        if (rover_load_named(sc->rover_name, &sc->rover, rerr, sizeof rerr) != 0) {
            rc = ydoc_error(doc, rn, false, YDOC_ERANGE, err, errlen, "rover '%s': %s", sc->rover_name, rerr);
        }
    }
    return rc;
}

/* The sections, each over its default: rates, terrain (flat, mu 0.8), start
 * (settled), commands (required), expect, faults. rc: the header's result. */
static int parse_sections(const ydoc_t *doc, const ydoc_node_t *root, const char *dir, scenario_t *sc, int rc,
                          char *err, size_t errlen)
{
    const ydoc_node_t *n;
    if (rc == 0 && (n = ydoc_find(root, "rates")) != NULL) {
        rc = parse_rates(doc, n, sc, err, errlen);
    }
    plant_terrain_flat(&sc->terrain, 0.8);
    if (rc == 0 && (n = ydoc_find(root, "terrain")) != NULL) {
        rc = parse_terrain(doc, n, dir, &sc->terrain, err, errlen);
    }
    sc->start.placement = PLANT_PLACE_SETTLED;
    if (rc == 0 && (n = ydoc_find(root, "start")) != NULL) {
        rc = parse_start(doc, n, &sc->start, err, errlen);
    }
    const ydoc_node_t *cmds = NULL;
    if (rc == 0) {
        rc = ydoc_get_seq(doc, root, "commands", &cmds, err, errlen);
    }
    if (rc == 0) {
        rc = obc_script_parse_commands(doc, cmds, sc->duration_s, &sc->script.commands, err, errlen);
    }
    if (rc == 0 && (n = ydoc_find(root, "expect")) != NULL) {
        rc = expect_parse(doc, n, sc->duration_s, &sc->expect, err, errlen);
    }
    if (rc == 0 && (n = ydoc_find(root, "faults")) != NULL) {
        rc = fi_parse(doc, n, sc->duration_s, &sc->faults, err, errlen);
    }
    scenario_vo_defaults(&sc->vo);
    rover_loco_slip_defaults(&sc->slip);
    if (rc == 0 && (n = ydoc_find(root, "visual_odometry")) != NULL) {
        rc = scenario_parse_vo(doc, n, &sc->vo, err, errlen);
    }
    if (rc == 0 && (n = ydoc_find(root, "slip_monitor")) != NULL) {
        rc = scenario_parse_slip(doc, n, &sc->slip, err, errlen);
    }
    return rc;
}

int scenario_load(const char *path, scenario_t *sc, char *err, size_t errlen)
{
    memset(sc, 0, sizeof(*sc));
    snprintf(sc->path, sizeof sc->path, "%s", path);
    ydoc_t *doc = NULL;
    int rc = ydoc_parse_file(path, &doc, err, errlen);
    if (rc != 0) {
        return rc;
    }
    const ydoc_node_t *root = ydoc_root(doc);
    char dir[PLANT_PATH_MAX / 2 - 2];
    char tmp[SCENARIO_TEXT_MAX];
    snprintf(tmp, sizeof tmp, "%s", path);
    snprintf(dir, sizeof dir, "%s", dirname(tmp));
    long seed = 1;
    bool locomotion = true;
    rc = parse_header(doc, root, sc, &seed, &locomotion, err, errlen);
    sc->seed = (uint64_t)seed;
    sc->obc_period_ms = 50;
    sc->heartbeat_period_ms = 100;
    sc->record_period_ms = 10;
    sc->quickstep_iterations = (int)default_quickstep_iterations();
    sc->plant_step_s = SCENARIO_DEFAULT_PLANT_STEP_MS * 1e-3;
    rc = parse_sections(doc, root, dir, sc, rc, err, errlen);
    if (rc == 0) {
        char ferr[400];
        if (rover_fw_prepend(&sc->rover, &sc->script.commands, &sc->fw_param_cmds, ferr, sizeof ferr) != 0) {
            rc = ydoc_error(doc, ydoc_find(root, "rover"), false, YDOC_ERANGE, err, errlen, "rover '%s': %s",
                            sc->rover_name, ferr);
        }
    }
    if (rc == 0) {
        obc_script_t *s = &sc->script;
        snprintf(s->rover, sizeof s->rover, "%s", sc->rover_name);
        snprintf(s->source, sizeof s->source, "%s", path);
        s->duration_s = sc->duration_s;
        s->obc_period_ms = sc->obc_period_ms;
        s->heartbeat_period_ms = sc->heartbeat_period_ms;
        s->telemetry_timeout_ms = 100;
        s->locomotion = locomotion;
    }
    ydoc_free(doc);
    if (rc != 0) {
        scenario_free(sc);
    }
    return rc;
}

void scenario_free(scenario_t *sc)
{
    obc_cmd_list_free(&sc->script.commands);
    expect_list_free(&sc->expect);
    fi_list_free(&sc->faults);
}
