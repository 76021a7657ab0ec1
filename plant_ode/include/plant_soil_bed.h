/*
 * plant_soil_bed.h — the plant's single-wheel terramechanics test bed (issue
 * 16, build item 4): one wheel of a rover on a carriage over a soil bin, as
 * on a real rig, turned by the plant's DC motor and gearbox model
 * (plant_actuators.h) from a motor command, so that whoever drives the motor
 * (the harness puts the ADE firmware's drive axis there) is in the loop.
 *
 * The rig: a sled on a slider along world x whose velocity motor holds the
 * carriage speed; the carriage on a vertical slider on the sled, free to
 * sink, pressed down by the set load (an applied force, no gravity: the
 * load is exactly W whatever the masses); the wheel on a hinge about y on
 * the carriage, its torque the motor model's (the rotor's inertia reflected
 * into the wheel body, as the rover plant does). Every step the sled's speed
 * target is set from the wheel's rate to hold the set slip,
 *     v = (1 - s) r w,
 * the soil contact of the rover plant (plant_wheel_soil.h) acts on the wheel,
 * and ODE steps. Measured as on the rig: drawbar pull from the force the
 * sled's motor needs to hold the speed, torque from what the motor gives
 * the wheel, sinkage from the wheel centre's height.
 *
 * Host code: one allocation at create; deterministic (no clock, no noise).
 * Layer: hostlib/config types only (docs/design.md §7); it knows nothing of
 * the firmware, which reaches it through plant_motor_cmd_t and the sensor
 * readings below.
 */
#ifndef PLANT_SOIL_BED_H
#define PLANT_SOIL_BED_H

#include <stdint.h>

#include "plant.h"
#include "plant_soil.h"
#include "rover_model.h"

typedef struct {
    soil_model_t soil;
    plant_soil_wheel_t wheel;        /* radius, width, c1, c2 */
    rover_actuator_t drive;          /* DC motor + gearbox turning the wheel */
    uint32_t encoder_counts_per_rev; /* motor side, after quadrature */
    double wheel_kg;                 /* wheel + drive actuator */
    double wheel_inertia_kgm2;       /* about the axle, without the reflected rotor */
    double load_n;                   /* vertical load on the carriage, > 0 */
    double slip;                     /* held slip, [0, 0.95] */
    double step_s;                   /* ODE step, (0, 0.01] */
} plant_soil_bed_config_t;

/* What the rig measured in the last step (SI units, signs of a driving wheel). */
typedef struct {
    double time_s;
    double wheel_angle_rad;  /* unwrapped, since create */
    double wheel_rate_radps; /* w */
    double carriage_mps;     /* the sled's speed */
    double current_a;        /* signed, as the driver delivered it */
    double motor_torque_nm;  /* joint side, what the motor gave the wheel */
    double drawbar_pull_n;   /* from the sled's motor force */
    double sinkage_m;        /* from the wheel centre's height */
    double slip;             /* as the soil contact evaluated it */
    double soil_torque_nm;   /* resisting torque the contact applied */
    double soil_normal_n;    /* normal force the contact applied */
} plant_soil_bed_state_t;

/* The readings of the wheel's drive axis, as the rover plant quantises them (plant_sensors.h). */
typedef struct {
    uint16_t encoder_counts;
    int16_t current_ma;
    int16_t voltage_mv;
    int16_t temperature_dc;
} plant_soil_bed_sensors_t;

typedef struct plant_soil_bed plant_soil_bed_t;

/* Builds the rig at rest, the wheel just touching the soil. PLANT_OK,
 * PLANT_EARG (a value out of its range, with one line in err), PLANT_ENOMEM
 * or PLANT_EODE. */
int plant_soil_bed_create(plant_soil_bed_t **out, const plant_soil_bed_config_t *cfg, char *err,
                          size_t errlen);

/* One step under the motor command: the carriage's speed target, the load,
 * the soil, the motor, ODE. PLANT_OK, or PLANT_EARG for a malformed command
 * (plant_actuator_check_command; nothing simulated). */
int plant_soil_bed_step(plant_soil_bed_t *b, const plant_motor_cmd_t *cmd);

void plant_soil_bed_state(const plant_soil_bed_t *b, plant_soil_bed_state_t *out);

void plant_soil_bed_sensors(const plant_soil_bed_t *b, plant_soil_bed_sensors_t *out);

void plant_soil_bed_destroy(plant_soil_bed_t *b);

#endif /* PLANT_SOIL_BED_H */
