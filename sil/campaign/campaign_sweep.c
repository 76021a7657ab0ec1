/* campaign_sweep.c — the `sweep:` key of a campaign file and its application to an episode; see campaign_sweep.h. */
#include "campaign_sweep.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "axis_params.h"
#include "params.h"
#include "rover_model.h"
#include "tm.h"

/* The rover numbers a sweep may set: the actuator block of drive and steer (rover_model.h), with the
 * ranges a physical actuator of this class can have (the loader's own ranges are wider). */
typedef struct {
    const char *name;
    size_t offset;
    double lo, hi;
} rover_field_t;

#define ACT(f, lo, hi)                                \
    {                                                 \
#f, offsetof(rover_actuator_t, f), (lo), (hi) \
    }
static const rover_field_t ACT_FIELDS[] = {
    ACT(torque_constant_nm_per_a, 1e-4, 10.0),
    ACT(current_limit_a, 0.01, 100.0),
    ACT(rotor_inertia_kgm2, 1e-9, 1.0),
    ACT(gear_ratio, 1.0, 1e5),
    ACT(efficiency, 0.01, 1.0),
    ACT(coulomb_friction_nm, 0.0, 10.0),
    ACT(viscous_friction_nms_per_rad, 0.0, 1.0),
    ACT(detent_torque_nm, 0.0, 10.0),
    ACT(stiction_rate_radps, 1e-3, 100.0),
    ACT(winding_resistance_ohm, 0.01, 1000.0),
};
#define N_ACT (sizeof ACT_FIELDS / sizeof ACT_FIELDS[0])

/* Sweepable rover names: "drive.F" (index i) and "steer.F" (index N_ACT + i). */
static bool rover_field_of(const char *name, size_t *index)
{
    const bool drive = strncmp(name, "drive.", 6) == 0, steer = strncmp(name, "steer.", 6) == 0;
    for (size_t i = 0; (drive || steer) && i < N_ACT; i++) {
        if (strcmp(name + 6, ACT_FIELDS[i].name) == 0) {
            *index = i + (steer ? N_ACT : 0);
            return true;
        }
    }
    return false;
}

static bool firmware_pid_of(const char *name, uint8_t *pid)
{
    for (unsigned p = 1; p < 200U; p++) { /* axis scope; 200 and up is the node's */
        const char *pn = params_name((uint8_t)p);
        if (pn != NULL && strcmp(pn, name) == 0) {
            *pid = (uint8_t)p;
            return true;
        }
    }
    return false;
}

/* One value of entry p, checked as the firmware or the field table would. */
static int check_value(const ydoc_t *doc, const ydoc_node_t *v, const csweep_param_t *p, double *out,
                       char *err, size_t errlen)
{
    int rc = ydoc_as_double(doc, v, -3.4e38, 3.4e38, out, err, errlen);
    if (rc != 0) {
        return rc;
    }
    if (p->kind == CSWEEP_FIRMWARE) {
        const axis_kind_t kind = p->str ? AXIS_KIND_STR : AXIS_KIND_DRV;
        axis_params_t ap;
        (void)axis_params_default(kind, &ap);
        if (params_write_axis(kind, &ap, p->pid, (float)*out) != TM_PARAM_OK) {
            return ydoc_error(doc, v, false, YDOC_ERANGE, err, errlen,
                              "%g is out of the range of firmware parameter '%s' on a %s axis "
                              "(firmware/core/axis_param_table.h)",
                              *out, p->name, p->str ? "STR" : "DRV");
        }
        return 0;
    }
    const rover_field_t *f = &ACT_FIELDS[p->rover_field % N_ACT];
    if (*out < f->lo || *out > f->hi) {
        return ydoc_error(doc, v, false, YDOC_ERANGE, err, errlen, "%g is outside [%g, %g] for rover '%s'",
                          *out, f->lo, f->hi, p->name);
    }
    return 0;
}

/* Which parameter an entry names (firmware: + axes:, or rover:). */
static int parse_target(const ydoc_t *doc, const ydoc_node_t *e, csweep_param_t *p, char *err, size_t errlen)
{
    const ydoc_node_t *fw = ydoc_find(e, "firmware"), *rv = ydoc_find(e, "rover");
    if ((fw == NULL) == (rv == NULL)) {
        return ydoc_error(doc, e, false, YDOC_EKEY, err, errlen,
                          "a sweep entry needs exactly one of 'firmware' and 'rover'");
    }
    p->kind = fw ? CSWEEP_FIRMWARE : CSWEEP_ROVER;
    int rc = ydoc_as_string(doc, fw ? fw : rv, NULL, p->name, sizeof p->name, err, errlen);
    if (rc == 0 && fw) {
        static const char *const axes[] = { "drv", "str" };
        size_t which = 0;
        rc = ydoc_get_enum(doc, e, "axes", axes, 2, &which, err, errlen);
        p->str = which == 1;
        if (rc == 0 && !firmware_pid_of(p->name, &p->pid)) {
            rc = ydoc_error(doc, fw, false, YDOC_ERANGE, err, errlen,
                            "unknown firmware parameter '%s' (the names of firmware/core/axis_param_table.h)",
                            p->name);
        }
    } else if (rc == 0 && ydoc_find(e, "axes")) {
        rc = ydoc_error(doc, ydoc_find(e, "axes"), true, YDOC_EKEY, err, errlen,
                        "'axes' belongs to a 'firmware' entry");
    } else if (rc == 0 && !rover_field_of(p->name, &p->rover_field)) {
        rc = ydoc_error(doc, rv, false, YDOC_ERANGE, err, errlen,
                        "unknown rover parameter '%s' (drive.NAME or steer.NAME of the rover file's actuator "
                        "numbers)",
                        p->name);
    }
    return rc;
}

static int parse_entry(const ydoc_t *doc, const ydoc_node_t *e, csweep_param_t *p, char *err, size_t errlen)
{
    static const char *const keys[] = { "firmware", "rover", "axes", "label", "values" };
    const ydoc_node_t *vals = NULL;
    if (ydoc_kind(e) != YDOC_MAPPING) {
        return ydoc_error(doc, e, false, YDOC_ETYPE, err, errlen,
                          "a sweep entry must be a mapping {firmware | rover, values}");
    }
    int rc = ydoc_check_keys(doc, e, keys, 5, err, errlen);
    if (rc == 0) {
        rc = parse_target(doc, e, p, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_string(doc, e, "label", p->name, p->label, sizeof p->label, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_get_seq(doc, e, "values", &vals, err, errlen);
    }
    if (rc == 0 && (ydoc_count(vals) == 0 || ydoc_count(vals) > CSWEEP_VALUES_MAX)) {
        rc = ydoc_error(doc, vals, false, YDOC_ERANGE, err, errlen, "'values' needs 1..%d numbers, got %zu",
                        CSWEEP_VALUES_MAX, ydoc_count(vals));
    }
    for (size_t i = 0; rc == 0 && i < ydoc_count(vals); i++) {
        rc = check_value(doc, ydoc_at(vals, i), p, &p->values[i], err, errlen);
        p->n_values = i + 1;
    }
    return rc;
}

/* The entries of grid: or list:, and the point count they give. */
static int parse_entries(const ydoc_t *doc, const ydoc_node_t *seq, campaign_sweep_t *s, char *err,
                         size_t errlen)
{
    if (ydoc_kind(seq) != YDOC_SEQUENCE || ydoc_count(seq) == 0 || ydoc_count(seq) > CSWEEP_PARAMS_MAX) {
        return ydoc_error(doc, seq, false, YDOC_ERANGE, err, errlen,
                          "'%s' must be a sequence of 1..%d parameter entries", s->grid ? "grid" : "list",
                          CSWEEP_PARAMS_MAX);
    }
    size_t points = s->grid ? 1 : 0;
    int rc = 0;
    for (size_t j = 0; rc == 0 && j < ydoc_count(seq); j++) {
        rc = parse_entry(doc, ydoc_at(seq, j), &s->p[j], err, errlen);
        s->n_params = j + 1;
        if (rc == 0 && !s->grid && j > 0 && s->p[j].n_values != points) {
            rc = ydoc_error(doc, ydoc_at(seq, j), false, YDOC_ERANGE, err, errlen,
                            "a 'list' takes its entries' values together: %zu values here, %zu in the first",
                            s->p[j].n_values, points);
        }
        points = s->grid ? points * s->p[j].n_values : s->p[j].n_values;
        if (rc == 0 && points > CSWEEP_POINTS_MAX) {
            rc = ydoc_error(doc, ydoc_at(seq, j), false, YDOC_ERANGE, err, errlen,
                            "the sweep has more than %d points", CSWEEP_POINTS_MAX);
        }
    }
    s->n_points = points;
    return rc;
}

static int parse_metrics(const ydoc_t *doc, const ydoc_node_t *sw, campaign_sweep_t *s, char *err,
                         size_t errlen)
{
    static const char *const keys[] = { "axis", "step_s", "tail_s" };
    const ydoc_node_t *m = NULL;
    int rc = ydoc_get_map(doc, sw, "metrics", &m, err, errlen);
    if (rc == 0) {
        rc = ydoc_check_keys(doc, m, keys, 3, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_get_string(doc, m, "axis", s->axis_name, sizeof s->axis_name, err, errlen);
    }
    s->wheel = -1;
    for (int w = 0; rc == 0 && w < ROVER_WHEELS; w++) {
        char dn[8], sn[8];
        snprintf(dn, sizeof dn, "drv_%c%c", rover_wheel_names[w][0] + 32, rover_wheel_names[w][1] + 32);
        snprintf(sn, sizeof sn, "str_%c%c", rover_wheel_names[w][0] + 32, rover_wheel_names[w][1] + 32);
        if (strcmp(s->axis_name, dn) == 0 || strcmp(s->axis_name, sn) == 0) {
            s->wheel = w;
            s->steer_axis = strcmp(s->axis_name, sn) == 0;
        }
    }
    if (rc == 0 && s->wheel < 0) {
        rc = ydoc_error(doc, ydoc_find(m, "axis"), false, YDOC_ERANGE, err, errlen,
                        "unknown axis '%s' (drv_fl .. drv_rr, str_fl .. str_rr)", s->axis_name);
    }
    if (rc == 0) {
        rc = ydoc_opt_double(doc, m, "step_s", 0.0, 86400.0, -1.0, &s->step_s, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_double(doc, m, "tail_s", 0.0, 86400.0, 0.5, &s->tail_s, err, errlen);
    }
    return rc;
}

int campaign_sweep_parse(const ydoc_t *doc, const ydoc_node_t *node, campaign_sweep_t *s, char *err,
                         size_t errlen)
{
    static const char *const keys[] = { "grid", "list", "metrics" };
    memset(s, 0, sizeof *s);
    if (ydoc_kind(node) != YDOC_MAPPING) {
        return ydoc_error(doc, node, false, YDOC_ETYPE, err, errlen,
                          "'sweep' must be a mapping {grid | list, metrics}");
    }
    int rc = ydoc_check_keys(doc, node, keys, 3, err, errlen);
    const ydoc_node_t *grid = ydoc_find(node, "grid"), *list = ydoc_find(node, "list");
    if (rc == 0 && (grid == NULL) == (list == NULL)) {
        rc = ydoc_error(doc, node, false, YDOC_EKEY, err, errlen,
                        "'sweep' needs exactly one of 'grid' and 'list'");
    }
    s->grid = grid != NULL;
    if (rc == 0) {
        rc = parse_entries(doc, grid ? grid : list, s, err, errlen);
    }
    if (rc == 0) {
        rc = parse_metrics(doc, node, s, err, errlen);
    }
    s->on = rc == 0;
    return rc;
}

double campaign_sweep_value(const campaign_sweep_t *s, size_t k, size_t j)
{
    if (!s->grid) {
        return s->p[j].values[k];
    }
    size_t inner = 1; /* product of the value counts of the entries after j */
    for (size_t q = j + 1; q < s->n_params; q++) {
        inner *= s->p[q].n_values;
    }
    return s->p[j].values[(k / inner) % s->p[j].n_values];
}

bool campaign_sweep_label(const campaign_sweep_t *s, size_t k, char *buf, size_t len)
{
    size_t used = 0;
    buf[0] = '\0';
    for (size_t j = 0; j < s->n_params; j++) {
        const int w = snprintf(buf + used, len - used, "%s%s=%g", j ? " " : "", s->p[j].label,
                               campaign_sweep_value(s, k, j));
        if (w < 0 || (size_t)w >= len - used) {
            return false;
        }
        used += (size_t)w;
    }
    return true;
}

/* A param_write of pid = value to the three axes of one kind on both ADEs (fw_config.h: DRV 0..2, STR 3..5). */
static void param_writes(const csweep_param_t *p, double value, obc_cmd_t *out)
{
    for (unsigned a = 0; a < 3U; a++) {
        obc_cmd_t *c = &out[a];
        memset(c, 0, sizeof *c);
        c->kind = OBC_CMD_NODE;
        c->node.command = CMD_NODE_PARAM_WRITE;
        c->node.sides = OBC_SIDE_ALL;
        c->node.axis = (uint8_t)(a + (p->str ? 3U : 0U));
        c->node.param_id = p->pid;
        c->node.value = (float)value;
    }
}

int campaign_sweep_apply(const campaign_sweep_t *s, size_t k, scenario_t *sc, char *err, size_t errlen)
{
    size_t n_fw = 0;
    for (size_t j = 0; j < s->n_params; j++) {
        n_fw += s->p[j].kind == CSWEEP_FIRMWARE ? 3 : 0;
    }
    const obc_cmd_list_t base = sc->script.commands;
    obc_cmd_t *items = calloc(base.count + n_fw + 1, sizeof *items);
    if (!items) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    /* After the rover file's overrides (scenario.h), so that the swept values are the ones in force. */
    const size_t n_rover = sc->fw_param_cmds;
    memcpy(items, base.items, n_rover * sizeof *items);
    size_t n = n_rover;
    for (size_t j = 0; j < s->n_params; j++) {
        const double v = campaign_sweep_value(s, k, j);
        if (s->p[j].kind == CSWEEP_FIRMWARE) {
            param_writes(&s->p[j], v, &items[n]);
            n += 3;
        } else {
            const size_t f = s->p[j].rover_field;
            rover_actuator_t *act = f < N_ACT ? &sc->rover.drive : &sc->rover.steer;
            memcpy((char *)act + ACT_FIELDS[f % N_ACT].offset, &v, sizeof v); /* a double field */
        }
    }
    if (base.count > n_rover) {
        memcpy(&items[n], base.items + n_rover, (base.count - n_rover) * sizeof *items);
    }
    sc->script.commands.items = items;
    sc->script.commands.count = n + base.count - n_rover;
    return 0;
}

void campaign_sweep_release(scenario_t *sc)
{
    free(sc->script.commands.items);
    sc->script.commands.items = NULL;
    sc->script.commands.count = 0;
}
