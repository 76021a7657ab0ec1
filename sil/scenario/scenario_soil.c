/*
 * scenario_soil.c — a scenario terrain's `soil:` (scenario_soil.h): a named
 * soil looked up in the shipped soil file, or explicit parameters read with
 * the soil file's own parser so that both refuse the same values.
 */
#include "scenario_soil.h"

#include <stdio.h>
#include <string.h>

#include "soil_load.h"

#define EXPLICIT_SOIL_NAME "explicit"

static int named_soil(const ydoc_t *doc, const ydoc_node_t *node, soil_model_t *out, char *err, size_t errlen)
{
    char name[SOIL_NAME_MAX];
    int rc = ydoc_as_string(doc, node, NULL, name, sizeof name, err, errlen);
    if (rc != YDOC_OK) {
        return rc;
    }
    char path[512];
    char why[768];
    if (soil_load(soil_default_path(path, sizeof path), name, out, why, sizeof why) != SOIL_OK) {
        return ydoc_error(doc, node, false, YDOC_ERANGE, err, errlen, "soil '%s': %s", name, why);
    }
    return YDOC_OK;
}

int scenario_parse_soil(const ydoc_t *doc, const ydoc_node_t *node, plant_terrain_t *t, char *err,
                        size_t errlen)
{
    soil_model_t soil;
    memset(&soil, 0, sizeof soil);
    int rc;
    if (ydoc_kind(node) == YDOC_MAPPING) {
        rc = soil_read_map(doc, node, false, &soil, err, errlen);
        (void)snprintf(soil.name, sizeof soil.name, "%s", EXPLICIT_SOIL_NAME);
    } else if (ydoc_kind(node) == YDOC_SCALAR) {
        rc = named_soil(doc, node, &soil, err, errlen);
    } else {
        rc = ydoc_error(doc, node, false, YDOC_ETYPE, err, errlen,
                        "'soil' must be a soil name of sil/rovers/soils.yaml or a mapping of its parameters "
                        "(n, kc_n_per_m_n1, kphi_n_per_m_n2, c_pa, phi_deg, k_m)");
    }
    if (rc == YDOC_OK) {
        t->soil_on = true;
        t->soil = soil;
    }
    return rc;
}
