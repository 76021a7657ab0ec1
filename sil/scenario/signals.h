/*
 * signals.h — the signals a SIL run records (one row per record period), kept
 * in memory for the expectations and written to signals.csv as they come, so
 * the file is complete up to the last recorded sample whatever stops the run.
 *
 * CSV columns (header row first; select by name, more may be added at the end):
 *   t_s, x_m, y_m, z_m, heading_rad, roll_rad, pitch_rad, cm_x_m, cm_y_m,
 *   bogie_l_rad, bogie_r_rad, bogie_rear_rad,
 *   then per wheel W in FL FR ML MR RL RR:
 *   steer_W_rad, steer_ref_W_rad, rate_W_radps, rate_ref_W_radps,
 *   drv_current_W_a, str_current_W_a,
 *   then seq_state (0 INIT 1 STOP 2 STEER 3 MOVE 4 BRAKE 5 REALIGN 6 FDIR).
 * With soil columns (sig_open_soil; a terrain with soil, issue 16), after
 * seq_state per wheel W: sinkage_W_m, slip_W (plant_contact_t: the soil
 * model's sinkage and slip); without them the file is as it always was.
 * x..pitch are plant truth of the rover-frame origin (centre of the middle
 * axle); heading_rad is unwrapped (continuous through ±pi); *_ref are the
 * targets the OBC commanded. No wall-clock column: the file is a pure
 * function of the scenario and the seed.
 */
#ifndef SIGNALS_H
#define SIGNALS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "rover_model.h"

typedef struct {
    double t_s;
    double x_m, y_m, z_m;
    double heading_rad, roll_rad, pitch_rad;
    double cm_x_m, cm_y_m;
    double bogie_rad[3];
    double steer_rad[ROVER_WHEELS], steer_ref_rad[ROVER_WHEELS];
    double rate_radps[ROVER_WHEELS], rate_ref_radps[ROVER_WHEELS];
    double drv_current_a[ROVER_WHEELS], str_current_a[ROVER_WHEELS];
    int seq_state;
    int seq_reason; /* of the last state change (loco_seq_reason_t); memory only, not in the CSV */
    double sinkage_m[ROVER_WHEELS], slip[ROVER_WHEELS]; /* written with soil columns only */
} sig_row_t;

typedef struct {
    sig_row_t *rows;
    size_t n, cap;
    FILE *csv;
    int error;
    bool soil_columns; /* sinkage_W_m, slip_W after seq_state */
} sig_table_t;

/* Opens csv_path (NULL: memory only) and writes the header. 0 or -1 (errno). */
int sig_open(sig_table_t *t, const char *csv_path);

/* As sig_open, with the soil columns when soil_columns. */
int sig_open_soil(sig_table_t *t, const char *csv_path, bool soil_columns);

/* Appends a row (heading must already be unwrapped by the caller). 0 or -1. */
int sig_append(sig_table_t *t, const sig_row_t *row);

int sig_flush(sig_table_t *t);

/* Flushes and closes the CSV and frees the rows. */
int sig_close(sig_table_t *t);

/* Index of the first row with t_s >= t (n if none). */
size_t sig_index_at(const sig_table_t *t, double t_s);

/* Length of the path through rows i0..i1 (i1 < n): the sum, in row order, of
 * the straight steps between successive (x_m, y_m); 0 if i1 <= i0. The one
 * definition of "distance driven", for the distance expectation (expect.c)
 * and summary.json's distance_m (sil/harness/summary.c). */
double sig_path_length_m(const sig_table_t *t, size_t i0, size_t i1);

#endif /* SIGNALS_H */
