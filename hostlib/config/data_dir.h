/*
 * data_dir.h — where the programs find their data (rover files, the soil
 * library, DBCs, shipped scenarios, campaigns and scripts, the Python tools):
 * in an installed copy next to the program, in the source tree when the
 * program runs from its build tree (docs/design.md §7: hostlib knows nothing
 * of the layers above, so this is only paths).
 *
 * Two layouts. Installed (make install, mk/install.mk): <prefix>/share/ade-sil
 * holds rovers/, scenarios/, campaigns/, scripts/, tools/, can_db/. Source
 * tree: the checkout holds sil/rovers/, sil/scenarios/, ..., can_db/.
 *
 * The folder is chosen, first match wins:
 *   1. $ADE_SIL_DATADIR (set, non-empty): an installed layout at that folder
 *   2. $ADE_SIL_ROOT (set, non-empty): a source tree at that folder (what
 *      every shipped test sets)
 *   3. <folder of the program>/../share/ade-sil, if it holds rovers/soils.yaml
 *   4. the nearest folder above the program's that holds sil/rovers/soils.yaml
 *      (build/bin/ade-sil in a checkout)
 *   5. "." as a source tree (a program of no known place, e.g. a test binary
 *      run by hand; 3 and 4 come first, so never for an installed copy)
 * Nothing is cached: the environment is read on every call.
 */
#ifndef DATA_DIR_H
#define DATA_DIR_H

#include <stdbool.h>
#include <stddef.h>

#define DATA_DIR_MAX 1024

typedef enum {
    DATA_ROVERS,    /* rover files and soils.yaml */
    DATA_SCENARIOS, /* shipped scenarios (validation/, faults/, terrain/) */
    DATA_CAMPAIGNS, /* shipped campaigns */
    DATA_SCRIPTS,   /* OBC scripts */
    DATA_TOOLS,     /* the Python tools */
    DATA_DBC,       /* the CAN databases */
    DATA_KIND_COUNT
} data_kind_t;

typedef struct {
    char root[DATA_DIR_MAX]; /* the folder, as found (not made absolute) */
    bool installed;          /* installed layout (1, 3) or source tree (2, 4, 5) */
    const char *how;         /* which rule found it, for --version */
} data_dir_t;

/* The data folder of this process (rules 1..5 with the program's own path). */
void data_dir_find(data_dir_t *d);

/* Rules 1..5 for a program at exe (an absolute path; NULL or "" skips 3 and 4). */
void data_dir_find_for(const char *exe, data_dir_t *d);

/* <root>/<the kind's folder>/<name> into buf (name NULL or "": the folder
 * itself). Returns 0, or -1 if buf is too short (buf then holds "" ). */
int data_dir_path(const data_dir_t *d, data_kind_t kind, const char *name, char *buf, size_t len);

/* The kind's folder relative to the root of d's layout ("rovers" or
 * "sil/rovers"); "" for a kind out of range. */
const char *data_dir_subdir(const data_dir_t *d, data_kind_t kind);

/* The Python that runs the tools, into buf (returns buf): in a source tree
 * <root>/.venv/bin/python (make deps); installed, <root>/venv/bin/python if
 * that is executable (an installed virtual environment), else the system's
 * /usr/bin/python3. */
const char *data_dir_python(const data_dir_t *d, char *buf, size_t len);

#endif /* DATA_DIR_H */
