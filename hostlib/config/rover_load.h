/*
 * rover_load.h — reading a rover model (rover_model.h) from its YAML file,
 * sil/rovers/<name>.yaml; every key is required, unknown keys are rejected at
 * every level (sil/rovers/ivbb.yaml documents each key and its source).
 *
 * Error contract: loaders return ROVER_OK (0) on success, a negative code
 * otherwise, and then write one line "file:line:column: message naming the
 * key" into err. On failure *cfg is left zeroed. Nothing is printed; no
 * global state.
 */
#ifndef ROVER_LOAD_H
#define ROVER_LOAD_H

#include <stddef.h>

#include "rover_model.h"

#define ROVER_OK      0
#define ROVER_EFILE   (-1) /* file missing or unreadable */
#define ROVER_ESCHEMA (-2) /* syntax, unknown/missing key, type, range, consistency */
#define ROVER_EARG    (-3)

/* Loads and validates the rover file at path. */
int rover_load(const char *path, rover_model_t *cfg, char *err, size_t errlen);

/* Loads "ivbb", "exomars" (any [a-z0-9_-] name) from <name>.yaml in the rover
 * folder of the data folder (data_dir.h: sil/rovers/ of a source tree,
 * rovers/ of an installed copy); anything containing '/' or ending in ".yaml"
 * is taken as a path and passed to rover_load unchanged. */
int rover_load_named(const char *name_or_path, rover_model_t *cfg, char *err, size_t errlen);

/* The source tree named by the environment: $ADE_SIL_ROOT if set and
 * non-empty, else ".". Returns the string (environment storage or a literal).
 * The loaders find their files with data_dir.h, which also knows installed
 * copies; this stays for the tests that build paths in a checkout. */
const char *rover_root(void);

#endif /* ROVER_LOAD_H */
