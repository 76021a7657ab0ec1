/* export_main.h — the `ade-sil export` command: a run folder as MF4, BLF or
 * MCAP. The conversion is sil/tools/export.py (python-can, asammdf, mcap: the
 * field's own writers, not ours); this command finds it under ADE_SIL_ROOT
 * and runs it with the project's Python, as the harness runs report.py.
 * Returns the tool's exit status: 0 written, 1 the folder lacks a file, 2 bad
 * usage or no Python tooling (make deps). */
#ifndef EXPORT_MAIN_H
#define EXPORT_MAIN_H

/* argv[0] is the command word "export"; RUN_DIR and --mf4|--blf|--mcap [--out FILE] follow. */
int export_main(int argc, char **argv);

#endif /* EXPORT_MAIN_H */
