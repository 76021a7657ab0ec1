/*
 * scenario_soil_bed.h — a scenario of kind soil_bed (issue 16, build item 4):
 * the single-wheel terramechanics test bed (plant_soil_bed.h) with the ADE
 * firmware's drive axis turning the wheel, swept over a list of slips. Read
 * by `ade-sil run` like any scenario; sil/harness/soil_bed_run.h runs it.
 *
 * Schema (unknown keys are rejected):
 *
 *   name: Soil bed, dry sand         required, free text
 *   description: ...                 optional
 *   kind: soil_bed                   required: what makes the file a test bed
 *   rover: exomars                   required: the wheel (geometry.wheel_radius_m,
 *                                    wheel_width_m), its mass and inertia, the drive
 *                                    actuator and encoder, the firmware overrides
 *   soil: dry_sand_lll               required: a soil of sil/rovers/soils.yaml or its
 *                                    parameters (scenario_soil.h)
 *   load_n: 185                      required, (0, 1e5]: vertical load on the carriage
 *   wheel_rate_radps: 1.0            required, (0, 3.2]: the rate the OBC commands the
 *                                    drive axis to (CMD_DRV_FL RATE, flight.dbc range)
 *   slips: [0.05, 0.1, 0.3]          required, 1..SOIL_BED_SLIPS_MAX values in [0, 0.9]
 *   settle_s: 3                      optional (3), (0, 600]: per slip, before averaging
 *   average_s: 1                     optional (1), (0, 600]: the steady window
 *   record_period_ms: 10             optional (10), 1..10000: signals.csv sample period
 *   tolerance_percent: 3             optional, (0, 100]: the run passes only when every
 *                                    steady DP (in % of the load), T and sinkage (in % of
 *                                    their own) is the quasi-static model's within it
 *
 * Error contract: soil_bed_scenario_load returns 0 or a negative YDOC_E...
 * code with one line "file:line:column: message" naming the valid range.
 */
#ifndef SCENARIO_SOIL_BED_H
#define SCENARIO_SOIL_BED_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "rover_model.h"
#include "soil_model.h"

#define SOIL_BED_SLIPS_MAX 32U
#define SOIL_BED_TEXT_MAX  512

typedef struct {
    char path[SOIL_BED_TEXT_MAX];
    char name[128];
    char description[SOIL_BED_TEXT_MAX];
    char rover_name[SOIL_BED_TEXT_MAX];
    rover_model_t rover;
    soil_model_t soil;
    double load_n;
    double wheel_rate_radps;
    double slips[SOIL_BED_SLIPS_MAX];
    size_t n_slips;
    double settle_s;
    double average_s;
    uint32_t record_period_ms;
    bool check;               /* tolerance_percent was given */
    double tolerance_percent; /* when check */
} soil_bed_scenario_t;

/* True when path parses as YAML and its top level says `kind: soil_bed`
 * (anything else, an unreadable file included, is for scenario_load). */
bool soil_bed_scenario_is(const char *path);

int soil_bed_scenario_load(const char *path, soil_bed_scenario_t *sc, char *err, size_t errlen);

#endif /* SCENARIO_SOIL_BED_H */
