/* export_main.c — `ade-sil export`: hands the command line to
 * sil/tools/export.py under the project's .venv Python (see export_main.h).
 * The process is replaced (execv), so the tool's exit status and messages are
 * the command's own; the options are parsed there, once. */
#include "export_main.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rover_load.h"

/* The most arguments passed on: more is bad usage, not a truncated call. */
#define EXPORT_MAX_ARGS 16

int export_main(int argc, char **argv)
{
    const char *root = rover_root();
    char py[1024], tool[1024];
    snprintf(py, sizeof py, "%s/.venv/bin/python", root);
    snprintf(tool, sizeof tool, "%s/sil/tools/export.py", root);
    if (access(py, X_OK) != 0 || access(tool, R_OK) != 0) {
        fprintf(stderr,
                "ade-sil export: %s or %s missing (run 'make deps'; set ADE_SIL_ROOT to the project)\n", py,
                tool);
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
    /* The tool finds can_db/ and sil/rovers/ from the same root as this command. */
    setenv("ADE_SIL_ROOT", root, 1);
    execv(py, args);
    fprintf(stderr, "ade-sil export: cannot run %s: %s\n", py, strerror(errno));
    return 2;
}
