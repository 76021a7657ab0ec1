/*
 * scenario_soil.h — the `soil:` key of a scenario's terrain (scenario.h):
 * deformable ground for the plant (plant.h, plant_terrain_t.soil_on).
 *
 *   terrain: {kind: flat, soil: dry_sand_lll}      a soil of sil/rovers/soils.yaml
 *   terrain:                                       or the parameters themselves
 *     kind: slope
 *     rise_x_deg: 10
 *     soil: {n: 1.1, kc_n_per_m_n1: 990, kphi_n_per_m_n2: 1528430,
 *            c_pa: 1040, phi_deg: 28, k_m: 0.025}
 *
 * The parameters' keys, units and ranges are the soil file's (soil_load.h,
 * soil_model.h). A bad value, or a name the soil file does not hold, is
 * refused as "scenario:line:column: ..." naming the valid range (or the
 * soils the file holds, with the soil file's own file:line:column).
 */
#ifndef SCENARIO_SOIL_H
#define SCENARIO_SOIL_H

#include <stddef.h>

#include "plant.h"
#include "yaml_doc.h"

/* Reads the soil node (a scalar name or a mapping of parameters) into t's
 * soil and switches it on. 0 or a YDOC_E* code with one line in err. */
int scenario_parse_soil(const ydoc_t *doc, const ydoc_node_t *node, plant_terrain_t *t, char *err,
                        size_t errlen);

#endif /* SCENARIO_SOIL_H */
