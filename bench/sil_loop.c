/*
 * sil_loop.c — the in-process SIL loop of harness_run, for the "what would it
 * take" figures of make bench (bench/README.md). Not a user tool.
 *
 *   sil_loop SCENARIO [--iterations N] [--out DIR]
 *
 * Without --out nothing is written (no candump logs, no signals.csv), which
 * measures the loop without its logging. --iterations overrides the scenario's
 * QuickStep iteration count (the plant tests hold at the default 5, not at 3
 * or 4, nor at 10 where ODE starts reshuffling the rows: bench/README.md).
 * Prints one line: "sil_loop: sim_s S wall_s W rtf R status K".
 * ADE_SIL_PROFILE=1 adds the harness's phase split on stderr.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "scenario.h"

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: sil_loop SCENARIO [--iterations N] [--out DIR]\n");
        return 2;
    }
    harness_options_t opt;
    harness_options_default(&opt);
    opt.report = false;
    opt.quiet = true;
    int iterations = 0;
    for (int i = 2; i < argc; i++) {
        if (strcmp(argv[i], "--iterations") == 0 && i + 1 < argc) {
            iterations = atoi(argv[++i]);
        } else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
            opt.out_dir = argv[++i];
        } else {
            fprintf(stderr, "sil_loop: unknown argument %s\n", argv[i]);
            return 2;
        }
    }
    static scenario_t sc;
    char err[1024];
    if (scenario_load(argv[1], &sc, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    if (iterations > 0) {
        sc.quickstep_iterations = iterations;
    }
    harness_result_t res;
    const harness_status_t st = harness_run(&sc, &opt, &res, err, sizeof err);
    if (st == HARNESS_ERROR) {
        fprintf(stderr, "sil_loop: %s\n", err);
        scenario_free(&sc);
        return 2;
    }
    printf("sil_loop: sim_s %.3f wall_s %.6f rtf %.3f status %d failed %zu\n", res.sim_s, res.wall_s, res.rtf,
           (int)st, res.failed);
    scenario_free(&sc);
    return 0;
}
