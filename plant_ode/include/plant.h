/*
 * plant.h — the ODE rover plant: multibody rover, actuators, sensors, ground.
 *
 * A plant is one simulated rover on one terrain. It is a library object with
 * no global state of its own: any number of plants can live in one process.
 * The harness owns time: it calls plant_step() with the motor commands the two
 * ADEs produced for that tick, then reads the raw sensor values the ADEs will
 * see next tick (plant_sensors) and, for logging and checks, the truth
 * (plant_truth).
 *
 * Model (see plant_ode/README.md for the derivations and choices):
 *   - bodies: chassis, left and right side bogies (hinges about rover y at the
 *     side pivots), rear transverse bogie (hinge about rover x at the rear
 *     pivot), six wheels, each on a hinge-2 joint to its bogie: axis 1 is the
 *     steering axis (rover z), axis 2 the wheel axle. Steering legs are lumped
 *     into the bogie bodies. Only the wheels touch the ground.
 *   - actuators: every STR and DRV axis is a brushed DC motor driven by a
 *     current (torque = k_t·i, current clamped to the limit), a gearbox of ratio
 *     N and efficiency η, the reflected rotor inertia N²·J added to the wheel
 *     body, motor-side viscous friction, and a motor-side Coulomb friction that
 *     becomes a higher detent break-away torque when the axis is at rest. The
 *     joint torque is η·N·(k_t·i − b·ω_m) applied with dJointAddHinge2Torques,
 *     together with the friction: near rest an elasto-plastic (stick-slip)
 *     torque, a stiff spring to the rest angle limited to η·N times the detent
 *     torque while sticking and the Coulomb torque while slipping; while
 *     clearly moving, the Coulomb torque. All explicit: the friction costs no
 *     constraint rows and does not depend on the solver's convergence.
 *   - sensors: DRV motor-side incremental encoder (uint16, wraps), STR joint
 *     potentiometer (ADC counts), STR motor-side rate (int16 counts), measured
 *     current per axis (int16 mA), temperature per wheel (int16 0.1 °C), all
 *     quantised, with noise from a generator seeded by the plant seed.
 *
 * Frames: world z is up (gravity −z). Rover frame x forward, y left, z up,
 * origin at the centre of the middle axle. Wheel order FL FR ML MR RL RR.
 * Signs: steering angle positive = wheel turned counter-clockwise seen from
 * above; wheel angle/rate positive = rolling forward along its heading; side
 * bogie angle positive = bogie rotated about rover +y relative to the body
 * (front wheel down); rear bogie angle positive = rotated about rover +x (left
 * wheel up). Motor command: direction 1 = positive joint torque.
 *
 * Determinism: a run is a pure function of (configuration, terrain, pose,
 * options, seed, command sequence): bit-identical run after run and process
 * after process on one build. The seed drives only sensor noise, never the
 * physics. ODE's QuickStep shuffles constraint rows with ODE's one global
 * random generator; the plant saves and restores that generator's state around
 * each of its own world steps, so plants do not disturb each other as long as
 * they are stepped from one thread at a time (the plant is not thread-safe
 * across instances for that reason; use one thread, or a lock, per process).
 *
 * Error contract: functions that can fail return PLANT_OK (0) or a negative
 * PLANT_E* code and then write one line into err (err may be NULL). Nothing
 * aborts or prints. A plant whose step failed with PLANT_EUNSTABLE must be
 * destroyed.
 */
#ifndef PLANT_H
#define PLANT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "rover_model.h"
#include "soil_model.h"

#define PLANT_MAX_BOXES              32
#define PLANT_PATH_MAX               512
#define PLANT_MAX_CONTACTS_PER_WHEEL 4

#define PLANT_OK        0
#define PLANT_EARG      (-1) /* NULL pointer, out-of-range option or command */
#define PLANT_ETERRAIN  (-2) /* terrain description or height-field file bad */
#define PLANT_ENOMEM    (-3)
#define PLANT_EODE      (-4) /* ODE refused to initialise */
#define PLANT_EUNSTABLE (-5) /* a state became non-finite */

typedef struct plant plant_t;

/* ---------------------------------------------------------------- terrain */

typedef enum {
    PLANT_GROUND_FLAT = 0,    /* plane z = 0 */
    PLANT_GROUND_SLOPE,       /* plane through the origin, tilted as below */
    PLANT_GROUND_HEIGHTFIELD, /* grid from a file */
    PLANT_GROUND_NONE         /* nothing to stand on (use with body_fixed) */
} plant_ground_t;

/* A rigid box obstacle standing on the ground: centre of its footprint at
 * (x_m, y_m) in the terrain frame, rotated yaw_rad about z; height_m above the
 * ground there. A 0.15 m step is a box. */
typedef struct {
    double x_m, y_m, yaw_rad;
    double length_m, width_m, height_m;
} plant_box_t;

/* Terrain frame: the world frame for FLAT and HEIGHTFIELD; for SLOPE, the
 * frame in which the slope plane is z = 0 (world = Ry(−rise_x)·Rx(rise_y)·terrain),
 * so boxes and the initial pose follow the slope. */
typedef struct {
    plant_ground_t ground;
    double mu;               /* Coulomb friction wheel–ground (and boxes), ≥ 0 */
    double slope_rise_x_rad; /* SLOPE: ground rises towards +x by this angle */
    double slope_rise_y_rad; /* SLOPE: ground rises towards +y by this angle */
    /* HEIGHTFIELD: file, ".pgm" (P2 or P5, 8/16-bit) or anything else as CSV
     * (one grid row per line, comma or whitespace separated). Sample (col, row)
     * sits at (origin_x_m + col·cell_m, origin_y_m + row·cell_m); the first
     * row of the file is row 0 (lowest y). Height = value · height_scale_m.
     * At least 2x2 samples, at most 4096x4096. */
    char heightfield_path[PLANT_PATH_MAX];
    double cell_m;
    double height_scale_m;
    double origin_x_m, origin_y_m;
    size_t n_boxes;
    plant_box_t boxes[PLANT_MAX_BOXES];
    /* Deformable soil (plant_wheel_soil.h): when soil_on, the ground (flat,
     * slope or height field, not the boxes, which stay rigid) is the
     * Bekker–Wong soil `soil` instead of the rigid Coulomb contact of mu.
     * Off by default (plant_terrain_flat). */
    bool soil_on;
    soil_model_t soil;
} plant_terrain_t;

/* Flat ground with friction mu and no obstacles. */
void plant_terrain_flat(plant_terrain_t *t, double mu);

/* ---------------------------------------------------------------- pose, options */

typedef enum {
    /* Joints articulated to the terrain under the wheels, body resting on
     * them 0.1 mm above contact: a short settle only. */
    PLANT_PLACE_SETTLED = 0,
    /* Rover level, every joint at 0, the lowest wheel drop_height_m above the
     * highest ground under the wheels: the physics finds the articulation. */
    PLANT_PLACE_DROP
} plant_placement_t;

typedef struct {
    double x_m, y_m; /* rover-frame origin in the terrain frame */
    double yaw_rad;  /* heading, about terrain z */
    plant_placement_t placement;
    double drop_height_m; /* PLANT_PLACE_DROP only, ≥ 0 */
} plant_pose_t;

typedef enum {
    PLANT_STEPPER_QUICK = 0, /* dWorldQuickStep (iterative, O(n)) */
    PLANT_STEPPER_DIRECT     /* dWorldStep (direct LCP, O(n³), reference) */
} plant_stepper_t;

typedef struct {
    double step_s;                /* ODE step; plant_step's dt must be a multiple (default 1 ms) */
    plant_stepper_t stepper;      /* default QUICK */
    int quickstep_iterations;     /* 1..1000, default 5 (was 20; bench/README.md) */
    double quickstep_sor_w;       /* over-relaxation, (0, 2), default 1.0: plain Gauss-Seidel
                                    (ODE's 1.3 overshoots the bounded contact rows at 5) */
    int contacts_per_wheel;       /* 1..PLANT_MAX_CONTACTS_PER_WHEEL, default 2 */
    bool merge_contacts;          /* merge a wheel's points on one surface into one at their
                                    centre (default true: no edge-scrub artefact, plant.c) */
    double contact_stiffness_npm; /* per wheel, default 1e6 N/m (rigid ground) */
    double contact_damping_nspm;  /* per wheel, default 5e3 N·s/m */
    bool body_fixed;              /* test stand: chassis and bogies welded to the world
                                    (pivots disabled), wheels free to spin and steer */
} plant_options_t;

void plant_options_default(plant_options_t *o);

/* ---------------------------------------------------------------- I/O */

/* One axis command as the H-bridge sees it. */
typedef struct {
    double current_a;  /* magnitude, ≥ 0 and finite; clamped to the current limit */
    uint8_t direction; /* 1 = positive torque, 0 = negative */
    uint8_t enable;    /* 0 = bridge off: no torque, the detent holds */
} plant_motor_cmd_t;

typedef struct {
    plant_motor_cmd_t drive[ROVER_WHEELS];
    plant_motor_cmd_t steer[ROVER_WHEELS];
} plant_command_t;

/* Raw values the ADEs read (the SIL I/O bus payload). */
typedef struct {
    uint16_t drive_encoder[ROVER_WHEELS];   /* counts, motor side, wraps at 65536 */
    uint16_t steer_pot_adc[ROVER_WHEELS];   /* ADC counts, 0 .. 2^bits − 1 */
    int16_t steer_rate[ROVER_WHEELS];       /* motor-side rate / steer_rate_radps_per_count */
    int16_t drive_current_ma[ROVER_WHEELS]; /* signed, positive with direction 1 */
    int16_t steer_current_ma[ROVER_WHEELS];
    int16_t temperature_dc[ROVER_WHEELS]; /* 0.1 °C, one per wheel (DRV+STR pair) */
    /* Drive H-bridge output voltage, mV, signed like the current: the motor's
     * terminal voltage R·i + k_e·ω_m (k_e = k_t in SI) of the true current and
     * motor rate. No noise of its own (the firmware's estimate carries the
     * current sensor's); quantised to 1 mV and saturated at ±32.767 V, the
     * ADC's range (a current-fed motor far above its rated speed reads full
     * scale). The ADE checks its encoder against the rate this implies. */
    int16_t drive_voltage_mv[ROVER_WHEELS];
} plant_sensors_t;

typedef struct {
    bool in_contact;
    double normal_force_n;   /* along the contact normal, ≥ 0 */
    double long_force_n;     /* tangential, along the wheel heading (ground → wheel) */
    double lat_force_n;      /* tangential, along the axle (left of heading) */
    double force_world_n[3]; /* total contact force on the wheel, world frame */
    double slip_ratio;       /* (ω·r − v_long) / max(|ω·r|, |v_long|), 0 at rest */
    double slip_angle_rad;   /* atan2(v_lat, |v_long|), 0 at rest */
    /* Soil ground only (terrain soil_on; 0 otherwise): depth of the rim below
     * the ground surface. slip_ratio and slip_angle_rad are then the soil
     * model's (regularised below 1 cm/s, plant_wheel_soil.h). */
    double sinkage_m;
} plant_contact_t;

typedef struct {
    double time_s;
    double body_pos_m[3];                /* rover-frame origin (middle axle centre), world */
    double body_quat[4];                 /* w, x, y, z: rover frame to world */
    double roll_rad, pitch_rad, yaw_rad; /* Z-Y-X Euler angles of body_quat */
    double body_vel_mps[3];              /* of the rover-frame origin, world */
    double body_angvel_radps[3];         /* world */
    double cm_pos_m[3];                  /* whole-rover centre of mass, world */
    double bogie_angle_rad[3];           /* left, right (about y), rear (about x) */
    double steer_angle_rad[ROVER_WHEELS];
    double steer_rate_radps[ROVER_WHEELS];
    double wheel_angle_rad[ROVER_WHEELS]; /* relative to the bogie, unwrapped */
    double wheel_rate_radps[ROVER_WHEELS];
    double drive_current_a[ROVER_WHEELS]; /* actual (clamped, signed) */
    double steer_current_a[ROVER_WHEELS];
    double drive_torque_nm[ROVER_WHEELS]; /* joint side, before friction */
    double steer_torque_nm[ROVER_WHEELS];
    double temperature_c[ROVER_WHEELS];
    plant_contact_t contact[ROVER_WHEELS];
} plant_truth_t;

/* ---------------------------------------------------------------- lifecycle */

/* Builds the rover of cfg on terrain at pose. opt may be NULL (defaults).
 * Copies everything it needs: cfg and terrain may be freed afterwards.
 * Errors: PLANT_EARG (NULL, bad option, pose outside a height field),
 * PLANT_ETERRAIN (bad terrain or file, message names file:line), PLANT_ENOMEM,
 * PLANT_EODE. On error *out is NULL. */
int plant_create(const rover_model_t *cfg, const plant_terrain_t *terrain, const plant_pose_t *pose,
                 uint64_t seed, const plant_options_t *opt, plant_t **out, char *err, size_t errlen);

/* Advances by dt_s (a positive integer multiple of opt.step_s, within 1e-9 s)
 * holding cmd constant, then samples the sensors. cmd NULL = all bridges off.
 *
 * Half-step sampling: dt_s may also be exactly opt.step_s / 2 (the SIL's 1 ms
 * tick with a 2 ms ODE step). Then every other call integrates one ODE step
 * with that call's cmd, held for the whole step (the next call's cmd is not
 * used), and reports the state half-way: joint angles (steering, axle, bogie
 * pivots) the mean of the step's start and end, which for ODE's semi-implicit
 * Euler (θ' = θ + h·ω') is θ + ω'·h/2, on the integrator's path (to about 1e-5
 * of the step: ODE measures angles from the body frames); rates,
 * currents, torques and temperature those of the step. The call after reports
 * the end of the step. Sensors are sampled (and their noise drawn) at every
 * call, so an encoder advances by ω'·h/2 at each call instead of 0 and ω'·h.
 * plant_truth's body pose, CM and contacts are the ODE state's, i.e. at the
 * end of the step also after the half-way call. A whole-step dt between the two
 * calls of a pair is PLANT_EARG (ODE is half a step ahead of time_s).
 * PLANT_EARG (nothing simulated) for a negative, NaN or infinite current, a
 * direction or enable other than 0/1, or a bad dt; PLANT_EUNSTABLE if the
 * simulation blew up. */
int plant_step(plant_t *p, const plant_command_t *cmd, double dt_s, char *err, size_t errlen);

/* Sensor values sampled at the end of the last step (or at creation). */
void plant_sensors(const plant_t *p, plant_sensors_t *out);

/* Ground truth at the end of the last step (or at creation). */
void plant_truth(const plant_t *p, plant_truth_t *out);

/* Simulated time since creation. */
double plant_time_s(const plant_t *p);

/* Ground height (world z) under world (x, y), including boxes; NAN outside a
 * height field or for PLANT_GROUND_NONE. For tests and scenario checks. */
double plant_ground_height_m(const plant_t *p, double x_m, double y_m);

/* ---------------------------------------------------------------- faults */

/* Plant-side faults (plant_ode/src/plant_faults.c), for fault injection:
 *   ENCODER_STUCK  the wheel's drive encoder reading freezes at its value
 *                  when the fault is switched on;
 *   POT_OPEN       the steering potentiometer reads 0 counts (open circuit);
 *   POT_SHORT      it reads full scale, 2^bits − 1 (short to supply);
 *   DRIVE_LOCKED   the drive joint is locked at its angle at switch-on (a
 *                  seized motor or gear): it cannot turn whatever the current,
 *                  and the commanded current still flows;
 *   STEER_LOCKED   the same for the steering joint (a jammed steering or a
 *                  seized steering motor).
 * Faults of different kinds on one wheel combine; switching a fault off
 * (active false) restores the healthy sensor or joint at once. */
typedef enum {
    PLANT_FAULT_ENCODER_STUCK = 0,
    PLANT_FAULT_POT_OPEN,
    PLANT_FAULT_POT_SHORT,
    PLANT_FAULT_DRIVE_LOCKED,
    PLANT_FAULT_STEER_LOCKED,
    PLANT_FAULT_KIND_COUNT
} plant_fault_kind_t;

typedef struct plant_fault {
    plant_fault_kind_t kind;
    int wheel;   /* 0..5, FL FR ML MR RL RR */
    bool active; /* true: switch on (again: re-captures the frozen value / lock angle) */
} plant_fault_t;

/* Switches a fault on or off. PLANT_EARG (NULL, bad kind or wheel). */
int plant_set_fault(plant_t *p, const plant_fault_t *f, char *err, size_t errlen);

/* Frees everything. NULL is accepted. */
void plant_destroy(plant_t *p);

#endif /* PLANT_H */
