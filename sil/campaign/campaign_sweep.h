/*
 * campaign_sweep.h — parameter sweeps in a campaign (issue 18, the tuning of
 * the source §6.5): episodes over values of firmware and rover parameters,
 * each recording the step response of one named axis (step_metrics.h).
 *
 * Campaign file key (campaign.h; optional; with it `classes` becomes optional):
 *
 *   sweep:
 *     grid:                       the cartesian product of the entries' values
 *                                 (the first entry outermost), or
 *     list:                       the entries' values taken together (point k =
 *                                 the k-th value of every entry; equal lengths)
 *       - {firmware: kp_a_per_radps, axes: drv, values: [0.15, 1.5, 15]}
 *       - {rover: drive.current_limit_a, values: [1.0, 1.5]}
 *     metrics: {axis: drv_fl, step_s: 1.0, tail_s: 0.5}
 *
 * An entry names one parameter: `firmware:` a field of the axis parameter
 * table (firmware/core/axis_param_table.h, as params_name() spells it), with
 * `axes: drv | str` (which axes of both ADEs get it); or `rover:` one of the
 * actuator numbers of the rover file, `drive.NAME` or `steer.NAME`
 * (hostlib/config/rover_model.h rover_actuator_t). `label:` (optional) names
 * it in the class names (default: the parameter's name). Every value is
 * checked when the file is loaded: a firmware value by the firmware's own
 * parameter write (params_write_axis on the defaults of that axis kind, so
 * the table's ranges), a rover value by the range below; errors are one line
 * file:line:column at the offending value. At most CSWEEP_POINTS_MAX points.
 *
 * Episodes: the sweep's points become classes (campaign.h), point-major inside
 * each fault class ("nominal" with no faults when the file has no `classes`),
 * so numbering, --jobs, --shard and --only work as for fault classes. A class
 * is named "LABEL=VALUE LABEL=VALUE" (%g), prefixed "FAULT+" under a fault class.
 * An episode applies its point to the manoeuvre's scenario: the rover numbers
 * in its rover model, the firmware ones as param_write commands at t = 0 after
 * the rover file's own overrides and ahead of the scenario's commands (the OBC
 * sends them over the flight bus).
 *
 * metrics: `axis` drv_fl .. drv_rr or str_fl .. str_rr; the step is the axis's
 * reference (OBC target) after step_s (default: the first change of it), from
 * its value before; tail_s (default 0.5) the steady-state window.
 */
#ifndef CAMPAIGN_SWEEP_H
#define CAMPAIGN_SWEEP_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "scenario.h"
#include "yaml_doc.h"

#define CSWEEP_PARAMS_MAX 4
#define CSWEEP_VALUES_MAX 16
#define CSWEEP_POINTS_MAX 64
#define CSWEEP_LABEL_MAX  24

typedef enum { CSWEEP_FIRMWARE = 0, CSWEEP_ROVER } csweep_kind_t;

typedef struct {
    csweep_kind_t kind;
    char name[48]; /* as written */
    char label[CSWEEP_LABEL_MAX];
    uint8_t pid;        /* firmware: the parameter id */
    bool str;           /* firmware: steering axes (else drive) */
    size_t rover_field; /* rover: index in the field table (campaign_sweep.c) */
    double values[CSWEEP_VALUES_MAX];
    size_t n_values;
} csweep_param_t;

typedef struct {
    bool on;   /* the file has a sweep */
    bool grid; /* grid (cartesian) or list (zipped) */
    csweep_param_t p[CSWEEP_PARAMS_MAX];
    size_t n_params, n_points;
    bool steer_axis; /* metrics axis: steering (else drive) */
    int wheel;       /* metrics axis: ROVER_FL .. ROVER_RR */
    char axis_name[8];
    double step_s; /* < 0: the first change of the reference */
    double tail_s;
} campaign_sweep_t;

/* Parses the `sweep:` mapping node into *s; 0 or a YDOC_E... code with file:line:column in err. */
int campaign_sweep_parse(const ydoc_t *doc, const ydoc_node_t *node, campaign_sweep_t *s, char *err,
                         size_t errlen);

/* The value of parameter j at point k. */
double campaign_sweep_value(const campaign_sweep_t *s, size_t k, size_t j);

/* "LABEL=VALUE LABEL=VALUE" of point k into buf; false when it does not fit. */
bool campaign_sweep_label(const campaign_sweep_t *s, size_t k, char *buf, size_t len);

/* Applies point k to the episode scenario *sc (a shallow copy, campaign.h): rover numbers in sc->rover, a newly
 * allocated command list with the param_writes first (free with campaign_sweep_release). 0, or -1 with err. */
int campaign_sweep_apply(const campaign_sweep_t *s, size_t k, scenario_t *sc, char *err, size_t errlen);
void campaign_sweep_release(scenario_t *sc);

#endif /* CAMPAIGN_SWEEP_H */
