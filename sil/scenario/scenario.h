/*
 * scenario.h — a SIL run described in YAML (sil/scenarios/NAME.yaml): which
 * rover on which terrain from which pose, for how long, what the OBC is told
 * to do (the command list of obc_script.h), which faults are injected, and
 * what must be true at the end (expectations), so that a scenario is a
 * self-checking test.
 *
 * Schema (unknown keys are rejected at every level; sil/scenarios/README.md
 * has an annotated example):
 *
 *   name: M1 Ackermann              required, free text
 *   description: ...                optional
 *   rover: ivbb                     required: sil/rovers/<name>.yaml or a path
 *   seed: 1                         optional (default 1): sensor noise; --seed overrides
 *   duration_s: 200                 required, (0, 86400]
 *   rates:                          optional
 *     obc_period_ms: 50             OBC sequencer and axis command period
 *     heartbeat_period_ms: 100
 *     plant_step_ms: 1              ODE step (default SCENARIO_DEFAULT_PLANT_STEP_MS, 1 ms; with
 *                                   or without a rates: section); 1, 0.5, 0.25, ...: the plant
 *                                   runs 1 ms / plant_step_ms sub-steps per tick; 2: one ODE
 *                                   step per two ticks, the tick between sampled half-way
 *                                   (plant.h, half-step sampling)
 *     record_period_ms: 10          signals.csv sample period (multiple of 1 ms)
 *     quickstep_iterations: 5        default: the plant's (plant_options_default)
 *   terrain:                        optional (default flat, mu 0.8)
 *     kind: flat | slope | heightfield
 *     mu: 0.8
 *     rise_x_deg: 0                 slope: ground rises towards +x (world)
 *     rise_y_deg: 0                 slope: ground rises towards +y
 *     file: terrain.csv             heightfield: PGM or CSV, relative to the scenario file
 *     cell_m: 0.05, height_scale_m: 0.001, origin_x_m: -5, origin_y_m: -5
 *     boxes: [ {x_m, y_m, yaw_deg (opt.), length_m, width_m, height_m}, ... ]
 *     soil: dry_sand_lll            optional: deformable ground instead of mu (a soil of
 *                                   sil/rovers/soils.yaml or its parameters, scenario_soil.h)
 *   start:                          optional: x_m, y_m, yaw_deg (default 0)
 *   locomotion: true                optional; false: the OBC runs no sequencer and sends
 *                                   no axis commands (only the script's node and raw
 *                                   messages, and heartbeats): single-axis runs
 *   commands: [...]                 required: obc_script.h command entries; the rover
 *                                   file's firmware: overrides go in front of them as
 *                                   param_writes at t = 0 (rover_fw_params.h)
 *   faults: [...]                   optional: bus faults (fault_inject.h)
 *   expect: [...]                   optional list of expectations (expect.h)
 *   visual_odometry: {...}          optional: the OBC's VO sensor (scenario_vo.h)
 *   slip_monitor: {...}             optional: the sequencer's slip monitor (scenario_vo.h)
 *
 * Error contract: scenario_load returns 0 or a negative YDOC_E... code
 * with one line "file:line:column: message" in err.
 */
#ifndef SCENARIO_H
#define SCENARIO_H

#include <stddef.h>
#include <stdint.h>

#include "expect.h"
#include "fault_inject.h"
#include "obc_script.h"
#include "plant.h"
#include "rover_load.h"
#include "scenario_vo.h"

#define SCENARIO_TEXT_MAX 512
/* rates.plant_step_ms when a scenario does not give it (ODE step, ms): the one
 * place of that default, used with and without a rates: section. 2 is not the
 * default yet (bench/README.md, "A 2 ms ODE step"). */
#define SCENARIO_DEFAULT_PLANT_STEP_MS 1.0

typedef struct {
    char path[SCENARIO_TEXT_MAX];
    char name[128];
    char description[SCENARIO_TEXT_MAX];
    char rover_name[SCENARIO_TEXT_MAX];
    rover_model_t rover;
    uint64_t seed;
    double duration_s;
    uint32_t obc_period_ms;
    uint32_t heartbeat_period_ms;
    double plant_step_s;
    uint32_t record_period_ms;
    int quickstep_iterations;
    plant_terrain_t terrain;
    plant_pose_t start;
    obc_script_t script;  /* commands, rates, rover as the OBC emulator takes them */
    size_t fw_param_cmds; /* the first commands: the rover file's firmware overrides (rover_fw_params.h) */
    expect_list_t expect;
    fi_list_t faults;
    scenario_vo_t vo;        /* visual_odometry: (scenario_vo.h; issue 16) */
    loco_slip_config_t slip; /* slip_monitor: over the rover's defaults (rover_loco.h) */
} scenario_t;

/* Loads and validates path into *sc (heap-owned parts freed by scenario_free). */
int scenario_load(const char *path, scenario_t *sc, char *err, size_t errlen);

void scenario_free(scenario_t *sc);

#endif /* SCENARIO_H */
