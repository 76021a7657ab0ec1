/*
 * actuators.h — brushed DC motor + gearbox + friction of one axis, as seen
 * from the joint. Pure functions, no ODE: the world code applies the results.
 *
 * Torque balance (motor side, ω_m = N·ω_joint):
 *     J·ω̇_m = k_t·i − b·ω_m − τ_f − τ_load / (η·N)
 * Seen from the joint this is
 *     τ_joint = η·N·(k_t·i − b·ω_m)      applied as a torque (drive + viscous)
 *     |τ_friction| ≤ η·N·τ_f             applied as a zero-velocity joint motor
 *     reflected inertia N²·J             added to the driven body
 * with τ_f the detent break-away torque while |ω_m| < stiction rate, and the
 * Coulomb torque otherwise. Once |ω_m| ≥ ACTUATOR_KINETIC_FACTOR × stiction
 * rate the Coulomb torque is applied explicitly (−sign(ω_m)·τ_c inside the
 * drive torque) and the friction limit is 0, which removes the joint-motor
 * row from ODE's solver while driving; near rest the constraint takes over,
 * so stopping and holding stay exact. The efficiency is applied to the whole motor-side
 * torque (forward and back-driving alike, a stated simplification).
 * Consequences used by the tests: a free axis settles at
 * ω_m = (k_t·i − τ_c)/b, and it cannot start while k_t·|i| ≤ τ_detent.
 */
#ifndef PLANT_ACTUATORS_H
#define PLANT_ACTUATORS_H

#include "plant.h"

#define ACTUATOR_KINETIC_FACTOR 25.0

typedef struct {
    double current_a;         /* actual signed current after the bridge and clamp */
    double torque_nm;         /* joint side: η·N·(k_t·i − b·ω_m [− τ_c·sign ω_m]) */
    double friction_limit_nm; /* joint side: η·N·(detent or Coulomb) */
    bool at_rest;             /* |ω_m| < stiction rate: the detent holds */
    bool moving;              /* |ω_m| ≥ KINETIC_FACTOR × stiction: explicit Coulomb */
} actuator_out_t;

/* Target rate of the holding joint motor while at rest: the detent pulls the
 * axis back to the angle where it came to rest (hold_rad) with time constant
 * ACTUATOR_HOLD_TAU_S, bounded to half the stiction rate so the correction
 * never reads as motion. It undoes the slow drift an iterative solver leaves
 * on a velocity-level constraint; a real detent is positional too. */
#define ACTUATOR_HOLD_TAU_S 0.05
double actuator_hold_rate_radps(const rover_actuator_t *a, double angle_rad, double hold_rad);

/* 0 if the command is well formed (finite current ≥ 0, bits 0 or 1). */
int actuator_check_command(const plant_motor_cmd_t *cmd);

/* Signed current the driver delivers: 0 when disabled, else ±min(i, limit). */
double actuator_current_a(const rover_actuator_t *a, const plant_motor_cmd_t *cmd);

/* Joint-side torques for a command at the given joint rate. */
void actuator_eval(const rover_actuator_t *a, const plant_motor_cmd_t *cmd,
                   double joint_rate_radps, actuator_out_t *out);

/* N²·J: rotor inertia seen at the joint. */
double actuator_reflected_inertia_kgm2(const rover_actuator_t *a);

/* First-order thermal node: T' = (P·R_th − (T − T_amb)) / τ, one explicit step. */
double thermal_step_c(double temp_c, double power_w, double ambient_c, double r_th_k_per_w,
                      double tau_s, double dt_s);

#endif
