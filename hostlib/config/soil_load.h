/* soil_load.h — reads one named soil from a soil file (sil/rovers/soils.yaml).
 *
 * The file is one mapping "soils:" of soil name -> mapping with the keys
 * source (text), n, kc_n_per_m_n1, kphi_n_per_m_n2, c_pa, phi_deg, k_m
 * (soil_model.h gives the units and the valid ranges). Every error is one line
 * "file:line:column: message" in err, naming the valid range or the soils the
 * file holds (yaml_doc.h's contract). The whole file is checked, not only the
 * soil asked for, so a bad entry is found whichever soil a run names.
 */
#ifndef SOIL_LOAD_H
#define SOIL_LOAD_H

#include <stdbool.h>
#include <stddef.h>

#include "soil_model.h"
#include "yaml_doc.h"

#define SOIL_OK      0
#define SOIL_EFILE   (-1) /* the file cannot be opened or read */
#define SOIL_ESCHEMA (-2) /* a syntax, type or range error, or no such soil */
#define SOIL_EARG    (-3) /* NULL arguments */

/* Loads soil `name` from the file at path into *out (zeroed on failure). */
int soil_load(const char *path, const char *name, soil_model_t *out, char *err, size_t errlen);

/* The shipped soil file, soils.yaml in the rover folder of the data folder
 * (data_dir.h), into buf; returns buf ("" if buf is too short). */
const char *soil_default_path(char *buf, size_t len);

/* One soil's parameters from `map` of doc (the keys above, "source" optional
 * unless source_required), every range checked as for a soil file: the
 * parser of both the soil file and a scenario's explicit terrain soil.
 * YDOC_OK or a YDOC_E* code with "file:line:column: message" in err. The
 * name is left to the caller. */
int soil_read_map(const ydoc_t *doc, const ydoc_node_t *map, bool source_required, soil_model_t *s, char *err,
                  size_t errlen);

#endif /* SOIL_LOAD_H */
