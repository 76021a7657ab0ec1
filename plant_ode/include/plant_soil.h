/* plant_soil.h — the Bekker–Wong wheel–soil contact of a rigid wheel on
 * deformable soil (docs/reference.md §6): stresses under the wheel, their
 * integrals (load, drawbar pull, driving torque) and the quasi-static solver
 * that finds how deep a wheel sinks under a given load.
 *
 * Angles are measured at the wheel centre from the downward vertical,
 * positive towards the direction of travel: theta1 is where the soil first
 * touches the rim (entry), theta2 = 0 where it leaves (exit; no rebound),
 * theta_m = (c1 + c2 s) theta1 where the normal stress peaks.
 *
 * Slip s (plant_soil_slip): driving, |r w| >= |v_x|, s = 1 - v_x / (r w) in
 * [0, 1]; braking (skid), |r w| < |v_x|, s = r w / v_x - 1 in [-1, 0). The
 * shear displacement j(theta) takes s as is; in skid j is negative and the
 * shear stress takes its sign (tau = sign(j) (c + sigma tan phi)
 * (1 - exp(-|j| / K))), so a braked wheel is pushed back, never forward.
 *
 * Everything here is pure arithmetic on the caller's values: deterministic,
 * no allocation, no global state; it is the code the plant's contact will
 * call and `ade-sil soil wheel` prints.
 */
#ifndef PLANT_SOIL_H
#define PLANT_SOIL_H

#include "soil_model.h"

/* Composite Simpson intervals on each of the two panels [0, theta_m] and
 * [theta_m, theta1] (even). See plant_soil_forces for the error. */
#define PLANT_SOIL_PANEL_N 128

/* The solver: at most this many bisection steps, load met to this fraction. */
#define PLANT_SOIL_MAX_ITER 200
#define PLANT_SOIL_TOL_REL  1e-9

/* Deepest entry angle the solver tries: sinkage r (1 - cos) = r at pi/2. */
#define PLANT_SOIL_THETA1_MAX 1.5707963267948966

typedef enum {
    PLANT_SOIL_OK = 0,
    PLANT_SOIL_EINPUT, /* a value outside its range (plant_soil_check says which) */
    PLANT_SOIL_ELOAD,  /* the load cannot be carried with theta1 <= PLANT_SOIL_THETA1_MAX */
    PLANT_SOIL_EITER   /* no theta1 met the load within PLANT_SOIL_MAX_ITER steps */
} plant_soil_status_t;

/* The wheel and the stress-peak coefficients c1, c2 of theta_m. */
typedef struct {
    double radius_m;
    double width_m;
    double c1; /* default PLANT_SOIL_C1 */
    double c2; /* default PLANT_SOIL_C2 */
} plant_soil_wheel_t;

#define PLANT_SOIL_C1 0.4
#define PLANT_SOIL_C2 0.15

/* What the contact gives at one entry angle. */
typedef struct {
    double theta1_rad;
    double theta_m_rad;
    double sinkage_m;       /* r (1 - cos theta1) */
    double load_n;          /* W: vertical force the soil carries */
    double drawbar_pull_n;  /* DP: forward force, thrust minus compaction resistance */
    double torque_nm;       /* T: torque the soil resists the wheel with */
    double lateral_force_n; /* F_y along the axle, against the slip angle (0 without one) */
    /* plant_soil_contact_slopes only (else 0): d DP / d s, d T / d s and |d F_y / d tan(beta)|,
     * theta1 and theta_m held, for the plant's linearised contact rows. */
    double dp_dslip_n;
    double torque_dslip_nm;
    double lateral_dtanb_n;
    double load_dsinkage_npm; /* d W / d z from the normal stress alone (an estimate) */
    unsigned iterations;      /* solver steps (0 for plant_soil_forces) */
} plant_soil_result_t;

/* PLANT_SOIL_OK, or PLANT_SOIL_EINPUT with *why (when why != NULL) naming the
 * value and its valid range: the soil_model.h ranges, radius and width in
 * (0, 10] m, c1 and c2 in [0, 1], slip in [-1, 1], and 0 < c1 + c2 s < 1. */
plant_soil_status_t plant_soil_check(const soil_model_t *soil, const plant_soil_wheel_t *wheel, double slip,
                                     const char **why);

/* Slip of a wheel of radius r turning at omega (rad/s) while its centre
 * moves at v_x (m/s), in the driving or skid form above; 0 when both are 0. */
double plant_soil_slip(double v_x, double radius_m, double omega_radps);

/* theta1 of a sinkage z (clamped to [0, r]). */
double plant_soil_theta1_of_sinkage(double sinkage_m, double radius_m);

/* Normal stress sigma(theta) in Pa for entry angle theta1 and peak theta_m
 * (0 outside [0, theta1]). Inputs are not checked: see plant_soil_check. */
double plant_soil_sigma(const soil_model_t *soil, const plant_soil_wheel_t *wheel, double theta1,
                        double theta_m, double theta);

/* Shear stress tau(theta) in Pa at slip s. Inputs are not checked. */
double plant_soil_tau(const soil_model_t *soil, const plant_soil_wheel_t *wheel, double slip, double theta1,
                      double theta_m, double theta);

/* W, DP and T at entry angle theta1 in [0, PLANT_SOIL_THETA1_MAX] by
 * composite Simpson on [0, theta_m] and [theta_m, theta1] (split at the kink
 * of sigma). sigma vanishes like (theta1 - theta)^n at the entry and like
 * theta^n at the exit, which would cut Simpson's h^4 to h^(1+n); each panel is
 * therefore graded towards its edge (theta - edge proportional to u^3, u
 * uniform), which restores h^4 for every n of the range. Measured against a
 * 2e6-interval midpoint rule: within 2e-8 of W, DP and T for n = 1.1 (dry
 * sand) and n = 0.13 (heavy clay) (docs/reference.md §6). */
plant_soil_status_t plant_soil_forces(const soil_model_t *soil, const plant_soil_wheel_t *wheel, double slip,
                                      double theta1, plant_soil_result_t *out);

/* The same integrals with panel_n (even, 2..4096) Simpson intervals per
 * panel, and the lateral force of a slip angle beta given as tan_beta (its
 * sign is the side the wheel slides to; the force opposes it). Lateral model:
 * Ishigami's side shear (G. Ishigami et al., "Terramechanics-based model for
 * steering maneuver of planetary exploration rovers on loose soil", J. Field
 * Robotics 24(3), 2007), tau_y = (c + sigma tan phi)(1 - exp(-|j_y| / K)),
 * j_y = r (1 - s) (theta1 - theta) tan beta, F_y = r b integral of tau_y over
 * theta2..theta1, with K_y = K; the bulldozing force on the wheel's side wall
 * is not modelled. The plant calls this with fewer intervals than the solver
 * (plant_soil_contact.c gives the error that costs). */
plant_soil_status_t plant_soil_contact(const soil_model_t *soil, const plant_soil_wheel_t *wheel, double slip,
                                       double tan_beta, double theta1, unsigned panel_n,
                                       plant_soil_result_t *out);

/* The plant's contact: the same integrands on the same graded panels, by
 * Gauss–Legendre with `nodes` (4 or 6) points per panel instead of Simpson,
 * and with the slopes dp_dslip_n, torque_dslip_nm and lateral_dtanb_n. With 4
 * nodes W, DP and T are within about 0.5 % of the load (T: of W r) of the
 * 128-interval Simpson for the shipped sand and lunar soil at theta1 >= 0.3
 * (plant_ode/README.md, "Soil contact"); the soil bed test checks the plant's
 * steady forces against plant_soil_solve. */
plant_soil_status_t plant_soil_contact_gauss(const soil_model_t *soil, const plant_soil_wheel_t *wheel,
                                             double slip, double tan_beta, double theta1, unsigned nodes,
                                             plant_soil_result_t *out);

/* The quasi-static wheel: theta1 such that W(theta1) = load_n (> 0), by
 * bisection on [0, PLANT_SOIL_THETA1_MAX]; *out holds that contact.
 * PLANT_SOIL_ELOAD when even theta1 = pi/2 carries less than load_n (*out then
 * holds that deepest contact). */
plant_soil_status_t plant_soil_solve(const soil_model_t *soil, const plant_soil_wheel_t *wheel, double slip,
                                     double load_n, plant_soil_result_t *out);

/* "ok", "bad input", "load too large", "no convergence". */
const char *plant_soil_status_name(plant_soil_status_t st);

#endif /* PLANT_SOIL_H */
