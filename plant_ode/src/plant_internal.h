/*
 * plant_internal.h — the plant object shared by the plant's own sources.
 * Not part of the API: use plant.h.
 */
#ifndef PLANT_INTERNAL_H
#define PLANT_INTERNAL_H

#include <ode/ode.h>

#include "plant_actuators.h"
#include "plant_noise.h"
#include "plant.h"
#include "plant_error.h"
#include "plant_faults.h"
#include "plant_terrain.h"
#include "plant_wheel_soil.h"

enum { BOGIE_LEFT = 0, BOGIE_RIGHT = 1, BOGIE_REAR = 2, N_BOGIES = 3 };

struct plant {
    rover_model_t cfg;
    plant_options_t opt;
    terrain_t terrain;
    dWorldID world;
    dJointGroupID contact_group;
    dBodyID body;
    dBodyID bogie[N_BOGIES];
    dBodyID wheel[ROVER_WHEELS];
    dGeomID wheel_geom[ROVER_WHEELS];
    dJointID pivot[N_BOGIES];
    dJointID wheel_joint[ROVER_WHEELS]; /* hinge-2: axis 1 steering, axis 2 axle */
    dJointID stand;                     /* fixed joints when opt.body_fixed */
    dJointID bogie_stand[N_BOGIES];
    dJointFeedback feedback[ROVER_WHEELS][PLANT_MAX_CONTACTS_PER_WHEEL];
    dContactGeom contact_geom[ROVER_WHEELS][PLANT_MAX_CONTACTS_PER_WHEEL];
    int n_contacts[ROVER_WHEELS];
    unsigned long ode_rand_state; /* ODE's global generator, saved per plant */
    bool ode_initialised;
    plant_noise_rng_t rng;
    double time_s;
    double wheel_raw_prev_rad[ROVER_WHEELS]; /* last ODE angle 2, for unwrapping */
    double wheel_angle_rad[ROVER_WHEELS];    /* unwrapped, relative to the bogie */
    double temperature_c[ROVER_WHEELS];
    plant_actuator_friction_t drive_friction[ROVER_WHEELS]; /* detent / Coulomb near rest */
    plant_actuator_friction_t steer_friction[ROVER_WHEELS];
    plant_actuator_out_t drive_out[ROVER_WHEELS];
    plant_actuator_out_t steer_out[ROVER_WHEELS];
    plant_truth_t truth;
    plant_sensors_t sensors;
    plant_faults_t faults; /* injected faults (plant_faults.c) */
    bool half_pending;     /* half-step sampling: ODE is 1/2 step ahead of time_s */
    /* Deformable soil (terrain soil_on): the wheel as the soil model sees it,
     * and what the soil did to each wheel in the last step. */
    plant_soil_wheel_t soil_wheel;
    plant_wheel_soil_t soil[ROVER_WHEELS];
};

/* Which bogie carries wheel w. */
int plant_bogie_of_wheel(int w);

/* Creates bodies, joints and wheel geoms of the rover at its nominal
 * configuration, then places it on the terrain as pose asks. */
int plant_build_rover(plant_t *p, const plant_pose_t *pose, char *err, size_t errlen);

/* Recomputes the joint-level part of p->truth (what the sensors need); plant_truth()
 * adds the body pose, CM and contacts from the same ODE state when asked. */
void plant_update_truth(plant_t *p);

#endif
