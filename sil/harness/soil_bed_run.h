/*
 * soil_bed_run.h — runs a soil_bed scenario (scenario_soil_bed.h): for each
 * slip of its list a fresh single-wheel test bed (plant_soil_bed.h) whose
 * wheel motor takes its current from the real ADE firmware's drive axis
 * (ADE-L, axis 0 = DRV front, in-process through firmware/port/sil as
 * transport/node_inproc.c runs it), commanded to the scenario's wheel rate
 * over the simulated flight bus by the OBC emulator (sil/obc) playing a
 * command script as any scenario's: the rover file's firmware overrides,
 * NODE_CMD ENABLE of that axis, and CMD_DRV_FL RATE every OBC period.
 *
 * Per 1 ms tick: the bed's readings as SENSORS_L, the flight frames that
 * reached the ADE, SIL_TICK (one ade_step), the ADE's flight frames onto the
 * bus and its MOTOR_L into the bed's motor; then the OBC's step; then one
 * bed step. After settle_s, average_s of steady values are averaged and set
 * against the quasi-static model (plant_soil_solve, the code `ade-sil soil
 * wheel` prints) at the held slip.
 *
 * Outputs in out_dir: signals.csv (every record_period_ms of every slip:
 * slip_set, time_s, wheel_rate_radps, carriage_mps, slip, drawbar_pull_n,
 * torque_nm, sinkage_m, current_a, normal_n) and soil_bed.json (the steady
 * points, the model's values and the errors, the pass verdict).
 */
#ifndef SOIL_BED_RUN_H
#define SOIL_BED_RUN_H

#include <stdbool.h>
#include <stddef.h>

#include "harness.h"
#include "scenario_soil_bed.h"

/* The steady state of one slip and the quasi-static model's at the same slip. */
typedef struct {
    double slip_set;
    double slip, dp_n, torque_nm, sinkage_m, current_a, wheel_rate_radps; /* averaged */
    double qs_dp_n, qs_torque_nm, qs_sinkage_m;
    double dp_err_pct_load, torque_err_pct, sinkage_err_pct; /* signed */
} soil_bed_point_t;

typedef struct {
    size_t n;
    soil_bed_point_t pt[SOIL_BED_SLIPS_MAX];
    double worst_pct; /* largest |error| of the three over all slips */
    bool pass;        /* no tolerance, or every error within it */
    double sim_s, wall_s;
    double flight_load_percent; /* the flight bus's load over the last slip's run */
} soil_bed_result_t;

/* 0, or -1 with one line in err (bed, bus or OBC set-up, output files). */
int soil_bed_run(const soil_bed_scenario_t *sc, const char *out_dir, soil_bed_result_t *res, char *err,
                 size_t errlen);

/* `ade-sil run` of a soil_bed file: loads it, runs it into opt->out_dir, prints
 * one line per slip (unless opt->quiet) and fills *res as harness_run does
 * (one expectation per slip when the scenario gives tolerance_percent).
 * HARNESS_ERROR with one line in err when it cannot be loaded or run. */
harness_status_t soil_bed_harness_run(const char *path, const harness_options_t *opt, harness_result_t *res,
                                      char *err, size_t errlen);

#endif /* SOIL_BED_RUN_H */
