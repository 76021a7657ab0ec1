/* export_main.c — `ade-sil export`: hands the command line to export.py of
 * the data folder's tools under its Python (hostlib/config/data_dir.h: a
 * source tree's .venv, an installed copy's venv or python3; export_main.h).
 * The process is replaced (execv), so the tool's exit status and messages are
 * the command's own; the options are parsed there, once. */
#include "export_main.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "data_dir.h"

/* The most arguments passed on: more is bad usage, not a truncated call. */
#define EXPORT_MAX_ARGS 16

int export_main(int argc, char **argv)
{
    data_dir_t dir;
    char py[DATA_DIR_MAX + 32], tool[DATA_DIR_MAX + 32];
    char dbc[DATA_DIR_MAX + 32], rovers[DATA_DIR_MAX + 32];
    data_dir_find(&dir);
    data_dir_python(&dir, py, sizeof py);
    if (data_dir_path(&dir, DATA_TOOLS, "export.py", tool, sizeof tool) != 0 ||
        data_dir_path(&dir, DATA_DBC, NULL, dbc, sizeof dbc) != 0 ||
        data_dir_path(&dir, DATA_ROVERS, NULL, rovers, sizeof rovers) != 0) {
        fprintf(stderr, "ade-sil export: data folder path too long: %s\n", dir.root);
        return 2;
    }
    if (access(py, X_OK) != 0 || access(tool, R_OK) != 0) {
        fprintf(stderr, "ade-sil export: %s or %s missing (data folder %s: %s; run 'make deps')\n", py, tool,
                dir.root, dir.how);
        return 2;
    }
    if (argc > EXPORT_MAX_ARGS) {
        fprintf(stderr, "ade-sil export: too many arguments (try ade-sil export --help)\n");
        return 2;
    }
    char *args[EXPORT_MAX_ARGS + 2];
    args[0] = py;
    args[1] = tool;
    for (int i = 1; i < argc; i++) {
        args[i + 1] = argv[i];
    }
    args[argc + 1] = NULL;
    /* The tool reads the DBCs and rover files of the same data folder as this command. */
    setenv("ADE_SIL_DBC_DIR", dbc, 1);
    setenv("ADE_SIL_ROVERS_DIR", rovers, 1);
    execv(py, args);
    fprintf(stderr, "ade-sil export: cannot run %s: %s\n", py, strerror(errno));
    return 2;
}
