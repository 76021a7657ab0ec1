/*
 * scenario_soil_bed.c — the loader of soil_bed scenarios (scenario_soil_bed.h):
 * the header keys, the soil through the terrain's own soil reader
 * (scenario_soil.h, so that both refuse the same values), the slip list.
 */
#include "scenario_soil_bed.h"

#include <stdio.h>
#include <string.h>

#include "rover_load.h"
#include "scenario_soil.h"
#include "yaml_doc.h"

#define KIND_SOIL_BED "soil_bed"

bool soil_bed_scenario_is(const char *path)
{
    ydoc_t *doc = NULL;
    char err[256];
    if (ydoc_parse_file(path, &doc, err, sizeof err) != 0) {
        return false;
    }
    const ydoc_node_t *root = ydoc_root(doc);
    const ydoc_node_t *k = ydoc_kind(root) == YDOC_MAPPING ? ydoc_find(root, "kind") : NULL;
    const bool is = k != NULL && ydoc_kind(k) == YDOC_SCALAR && strcmp(ydoc_text(k), KIND_SOIL_BED) == 0;
    ydoc_free(doc);
    return is;
}

static int parse_slips(const ydoc_t *doc, const ydoc_node_t *root, soil_bed_scenario_t *sc, char *err,
                       size_t errlen)
{
    const ydoc_node_t *seq = NULL;
    int rc = ydoc_get_seq(doc, root, "slips", &seq, err, errlen);
    if (rc != 0) {
        return rc;
    }
    const size_t n = ydoc_count(seq);
    if (n == 0U || n > SOIL_BED_SLIPS_MAX) {
        return ydoc_error(doc, seq, true, YDOC_ERANGE, err, errlen, "'slips' must hold 1..%u slips, got %zu",
                          SOIL_BED_SLIPS_MAX, n);
    }
    for (size_t i = 0U; rc == 0 && i < n; i++) {
        rc = ydoc_as_double(doc, ydoc_at(seq, i), 0.0, 0.9, &sc->slips[i], err, errlen);
    }
    sc->n_slips = n;
    return rc;
}

static int parse_rover(const ydoc_t *doc, const ydoc_node_t *root, soil_bed_scenario_t *sc, char *err,
                       size_t errlen)
{
    int rc = ydoc_get_string(doc, root, "rover", sc->rover_name, sizeof sc->rover_name, err, errlen);
    if (rc == 0) {
        char rerr[512];
        if (rover_load_named(sc->rover_name, &sc->rover, rerr, sizeof rerr) != 0) {
            rc = ydoc_error(doc, ydoc_find(root, "rover"), false, YDOC_ERANGE, err, errlen, "rover '%s': %s",
                            sc->rover_name, rerr);
        }
    }
    return rc;
}

static int parse_soil(const ydoc_t *doc, const ydoc_node_t *root, soil_bed_scenario_t *sc, char *err,
                      size_t errlen)
{
    const ydoc_node_t *n = ydoc_find(root, "soil");
    if (n == NULL) {
        return ydoc_error(doc, root, false, YDOC_EMISSING, err, errlen,
                          "missing key 'soil' (a soil of sil/rovers/soils.yaml or its parameters)");
    }
    plant_terrain_t t;
    memset(&t, 0, sizeof t);
    const int rc = scenario_parse_soil(doc, n, &t, err, errlen);
    if (rc == 0) {
        sc->soil = t.soil;
    }
    return rc;
}

static int parse_numbers(const ydoc_t *doc, const ydoc_node_t *root, soil_bed_scenario_t *sc, char *err,
                         size_t errlen)
{
    long rec = 10;
    int rc = ydoc_get_double(doc, root, "load_n", 1e-3, 1e5, &sc->load_n, err, errlen);
    if (rc == 0) {
        rc = ydoc_get_double(doc, root, "wheel_rate_radps", 1e-3, 3.2, &sc->wheel_rate_radps, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_double(doc, root, "settle_s", 1e-3, 600.0, 3.0, &sc->settle_s, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_double(doc, root, "average_s", 1e-3, 600.0, 1.0, &sc->average_s, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_long(doc, root, "record_period_ms", 1, 10000, 10, &rec, err, errlen);
    }
    sc->record_period_ms = (uint32_t)rec;
    sc->check = rc == 0 && ydoc_find(root, "tolerance_percent") != NULL;
    if (sc->check) {
        rc =
            ydoc_get_double(doc, root, "tolerance_percent", 1e-6, 100.0, &sc->tolerance_percent, err, errlen);
    }
    return rc;
}

static int parse_root(const ydoc_t *doc, const ydoc_node_t *root, soil_bed_scenario_t *sc, char *err,
                      size_t errlen)
{
    static const char *const keys[] = { "name",
                                        "description",
                                        "kind",
                                        "rover",
                                        "soil",
                                        "load_n",
                                        "slips",
                                        "wheel_rate_radps",
                                        "settle_s",
                                        "average_s",
                                        "record_period_ms",
                                        "tolerance_percent" };
    static const char *const kinds[] = { KIND_SOIL_BED };
    size_t kind = 0U;
    int rc = ydoc_check_keys(doc, root, keys, sizeof keys / sizeof keys[0], err, errlen);
    if (rc == 0) {
        rc = ydoc_get_enum(doc, root, "kind", kinds, 1U, &kind, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_get_string(doc, root, "name", sc->name, sizeof sc->name, err, errlen);
    }
    if (rc == 0) {
        rc = ydoc_opt_string(doc, root, "description", "", sc->description, sizeof sc->description, err,
                             errlen);
    }
    if (rc == 0) {
        rc = parse_rover(doc, root, sc, err, errlen);
    }
    if (rc == 0) {
        rc = parse_soil(doc, root, sc, err, errlen);
    }
    if (rc == 0) {
        rc = parse_numbers(doc, root, sc, err, errlen);
    }
    if (rc == 0) {
        rc = parse_slips(doc, root, sc, err, errlen);
    }
    return rc;
}

int soil_bed_scenario_load(const char *path, soil_bed_scenario_t *sc, char *err, size_t errlen)
{
    memset(sc, 0, sizeof *sc);
    (void)snprintf(sc->path, sizeof sc->path, "%s", path);
    ydoc_t *doc = NULL;
    int rc = ydoc_parse_file(path, &doc, err, errlen);
    if (rc != 0) {
        return rc;
    }
    rc = parse_root(doc, ydoc_root(doc), sc, err, errlen);
    ydoc_free(doc);
    return rc;
}
