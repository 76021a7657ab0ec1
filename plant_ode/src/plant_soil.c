/* plant_soil.c — the Bekker–Wong wheel–soil contact (plant_soil.h,
 * docs/reference.md §6): stresses, their Simpson integrals and the bisection
 * on the entry angle. Pure functions of their arguments. */
#include "plant_soil.h"

#include <math.h>
#include <stdbool.h>
#include <stddef.h>

#define DEG_TO_RAD 0.017453292519943295

/* ------------------------------------------------------------------ checks */

static const char *check_soil(const soil_model_t *s)
{
    if (!(s->n >= SOIL_N_MIN && s->n <= SOIL_N_MAX)) {
        return "n must be in [0.1, 2]";
    }
    if (!(s->kc >= 0.0 && s->kc <= SOIL_KC_MAX)) {
        return "kc must be in [0, 1e9] N/m^(n+1)";
    }
    if (!(s->kphi >= 0.0 && s->kphi <= SOIL_KPHI_MAX)) {
        return "kphi must be in [0, 1e10] N/m^(n+2)";
    }
    if (s->kc <= 0.0 && s->kphi <= 0.0) {
        return "kc and kphi must not both be 0";
    }
    if (!(s->c_pa >= 0.0 && s->c_pa <= SOIL_C_MAX_PA)) {
        return "c must be in [0, 1e7] Pa";
    }
    if (!(s->phi_deg >= 0.0 && s->phi_deg < SOIL_PHI_MAX)) {
        return "phi must be in [0, 90) degrees";
    }
    if (!(s->k_m >= SOIL_K_MIN_M && s->k_m <= SOIL_K_MAX_M)) {
        return "K must be in [1e-6, 1] m";
    }
    return NULL;
}

static const char *check_wheel(const plant_soil_wheel_t *w, double slip)
{
    if (!(w->radius_m > 0.0 && w->radius_m <= 10.0)) {
        return "radius must be in (0, 10] m";
    }
    if (!(w->width_m > 0.0 && w->width_m <= 10.0)) {
        return "width must be in (0, 10] m";
    }
    if (!(w->c1 >= 0.0 && w->c1 <= 1.0) || !(w->c2 >= 0.0 && w->c2 <= 1.0)) {
        return "c1 and c2 must be in [0, 1]";
    }
    if (!(slip >= -1.0 && slip <= 1.0)) {
        return "slip must be in [-1, 1]";
    }
    const double ratio = w->c1 + w->c2 * slip;
    if (!(ratio > 0.0 && ratio < 1.0)) {
        return "c1 + c2 slip must be in (0, 1): theta_m must lie inside the contact";
    }
    return NULL;
}

plant_soil_status_t plant_soil_check(const soil_model_t *soil, const plant_soil_wheel_t *wheel, double slip,
                                     const char **why)
{
    const char *bad = "soil and wheel must not be NULL";
    if (soil != NULL && wheel != NULL) {
        bad = check_soil(soil);
        if (bad == NULL) {
            bad = check_wheel(wheel, slip);
        }
    }
    if (why != NULL) {
        *why = bad;
    }
    return bad == NULL ? PLANT_SOIL_OK : PLANT_SOIL_EINPUT;
}

/* ------------------------------------------------------------------ kinematics */

double plant_soil_slip(double v_x, double radius_m, double omega_radps)
{
    const double rw = radius_m * omega_radps;
    if (fabs(rw) >= fabs(v_x)) {
        return rw != 0.0 ? 1.0 - v_x / rw : 0.0; /* driving (also spinning in place: s = 1) */
    }
    return rw / v_x - 1.0; /* skid: |v_x| > |r w| >= 0, so v_x != 0 */
}

double plant_soil_theta1_of_sinkage(double sinkage_m, double radius_m)
{
    const double z = sinkage_m < 0.0 ? 0.0 : (sinkage_m > radius_m ? radius_m : sinkage_m);
    return acos(1.0 - z / radius_m);
}

/* ------------------------------------------------------------------ stresses */

/* Bekker's pressure at the rim point of angle t, entry theta1. */
static double bekker(const soil_model_t *s, const plant_soil_wheel_t *w, double theta1, double t)
{
    const double d = cos(t) - cos(theta1);
    if (d <= 0.0) {
        return 0.0; /* at or beyond the entry point (also rounding there) */
    }
    return (s->kc / w->width_m + s->kphi) * pow(w->radius_m, s->n) * pow(d, s->n);
}

double plant_soil_sigma(const soil_model_t *soil, const plant_soil_wheel_t *wheel, double theta1,
                        double theta_m, double theta)
{
    if (theta < 0.0 || theta > theta1) {
        return 0.0;
    }
    if (theta >= theta_m) {
        return bekker(soil, wheel, theta1, theta);
    }
    /* Rear part: the front law at the mirrored angle, which runs from theta1
     * (sigma 0) at the exit theta2 = 0 to theta_m at the peak. */
    const double mirrored = theta1 - theta * (theta1 - theta_m) / theta_m;
    return bekker(soil, wheel, theta1, mirrored);
}

/* tau from sigma: Mohr–Coulomb strength times the Janosi–Hanamoto factor,
 * signed like the shear displacement j. */
static double shear(const soil_model_t *s, const plant_soil_wheel_t *w, double slip, double theta1,
                    double theta, double sigma)
{
    const double j = w->radius_m * ((theta1 - theta) - (1.0 - slip) * (sin(theta1) - sin(theta)));
    const double strength = s->c_pa + sigma * tan(s->phi_deg * DEG_TO_RAD);
    const double mobilised = 1.0 - exp(-fabs(j) / s->k_m);
    return j < 0.0 ? -strength * mobilised : strength * mobilised;
}

double plant_soil_tau(const soil_model_t *soil, const plant_soil_wheel_t *wheel, double slip, double theta1,
                      double theta_m, double theta)
{
    if (theta < 0.0 || theta > theta1) {
        return 0.0;
    }
    const double sigma = plant_soil_sigma(soil, wheel, theta1, theta_m, theta);
    return shear(soil, wheel, slip, theta1, theta, sigma);
}

/* ------------------------------------------------------------------ integrals */

static plant_soil_status_t contact(const soil_model_t *soil, const plant_soil_wheel_t *wheel, double slip,
                                   double tan_beta, double theta1, unsigned panel_n, bool slopes,
                                   plant_soil_result_t *out);

typedef struct {
    double w, dp, t, y; /* the four integrands' sums, before r b and r^2 b */
    double dp_ds, y_dtanb; /* the slopes' sums (panel_t.slopes only) */
} sums_t;

/* What one panel needs besides the soil and the wheel. */
typedef struct {
    double slip, theta1, theta_m;
    double tan_beta; /* tangent of the slip angle (lateral shear), 0: none */
    unsigned panel_n;
    bool slopes; /* also the slopes of DP with slip and F_y with tan(beta) */
    double tan_phi, sin_theta1; /* cached: the same values at every point */
} panel_t;

/* Ishigami's lateral shear stress at theta (the source of the lateral model,
 * plant_soil.h): Mohr–Coulomb strength times the Janosi–Hanamoto factor of the
 * lateral displacement j_y = r (1 - s) (theta1 - theta) tan(beta), with the
 * longitudinal K (no separate K_y is known for the shipped soils). */
static double lateral_shear(const soil_model_t *s, const plant_soil_wheel_t *w, const panel_t *pn,
                            double theta, double sigma, double *dtau_dtanb)
{
    const double djy = w->radius_m * (1.0 - pn->slip) * (pn->theta1 - theta);
    const double jy = djy * pn->tan_beta;
    const double strength = s->c_pa + sigma * pn->tan_phi;
    const double e = exp(-fabs(jy) / s->k_m);
    *dtau_dtanb = strength * e / s->k_m * djy;
    return strength * (1.0 - e);
}

/* tau at theta as shear() computes it (the same operations, so the same
 * bits), from the panel's cached tan(phi) and sin(theta1), and, when
 * pn->slopes, its slope with slip into *slope (theta_m held: the slope is for
 * the plant's linearised contact rows, plant_wheel_soil.h, and need not be
 * exact): strength exp(-|j| / K) / K dj/ds, dj/ds = r (sin theta1 - sin theta). */
static double panel_shear(const soil_model_t *s, const plant_soil_wheel_t *w, const panel_t *pn, double theta,
                          double sin_theta, double sigma, double *slope)
{
    const double djds = w->radius_m * (pn->sin_theta1 - sin_theta);
    const double j = w->radius_m * ((pn->theta1 - theta) - (1.0 - pn->slip) * (pn->sin_theta1 - sin_theta));
    const double strength = s->c_pa + sigma * pn->tan_phi;
    const double e = exp(-fabs(j) / s->k_m);
    const double mobilised = 1.0 - e;
    *slope = pn->slopes ? strength * e / s->k_m * djds : 0.0;
    return j < 0.0 ? -strength * mobilised : strength * mobilised;
}

/* Composite Simpson (pn->panel_n intervals) of the integrands over the panel
 * between `edge` (where sigma vanishes like |theta - edge|^n) and `peak`,
 * added into *acc. The panel is graded, theta = edge + (peak - edge) u^3 with u
 * uniform on [0, 1]: the integrand in u then vanishes like u^(3n + 2) at the
 * edge, smooth enough for Simpson's h^4 whatever n (docs/reference.md §6). */
static void simpson_panel(const soil_model_t *s, const plant_soil_wheel_t *w, const panel_t *pn, double edge,
                          double peak, sums_t *acc)
{
    const unsigned last = pn->panel_n;
    const double span = peak - edge;
    const double h = 1.0 / (double)last;
    sums_t p = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
    for (unsigned i = 0U; i <= last; i++) {
        const double u = (i == last) ? 1.0 : h * (double)i;
        const double th = (i == last) ? peak : edge + span * u * u * u;
        const double weight = (i == 0U || i == last) ? 1.0 : ((i & 1U) ? 4.0 : 2.0);
        const double dtheta_du = 3.0 * fabs(span) * u * u;
        const double sg = plant_soil_sigma(s, w, pn->theta1, pn->theta_m, th);
        const double c = cos(th);
        const double sn = sin(th);
        double slope = 0.0;
        const double tu = panel_shear(s, w, pn, th, sn, sg, &slope);
        p.w += weight * dtheta_du * (sg * c + tu * sn);
        p.dp += weight * dtheta_du * (tu * c - sg * sn);
        p.t += weight * dtheta_du * tu;
        if (pn->tan_beta != 0.0 || pn->slopes) {
            double dy = 0.0;
            p.y += weight * dtheta_du * lateral_shear(s, w, pn, th, sg, &dy);
            p.y_dtanb += weight * dtheta_du * dy;
        }
        p.dp_ds += weight * dtheta_du * slope * c;
    }
    acc->w += p.w * h / 3.0;
    acc->dp += p.dp * h / 3.0;
    acc->t += p.t * h / 3.0;
    acc->y += p.y * h / 3.0;
    acc->dp_ds += p.dp_ds * h / 3.0;
    acc->y_dtanb += p.y_dtanb * h / 3.0;
}

plant_soil_status_t plant_soil_contact(const soil_model_t *soil, const plant_soil_wheel_t *wheel, double slip,
                                       double tan_beta, double theta1, unsigned panel_n, plant_soil_result_t *out)
{
    return contact(soil, wheel, slip, tan_beta, theta1, panel_n, false, out);
}

plant_soil_status_t plant_soil_contact_slopes(const soil_model_t *soil, const plant_soil_wheel_t *wheel,
                                              double slip, double tan_beta, double theta1, unsigned panel_n,
                                              plant_soil_result_t *out)
{
    return contact(soil, wheel, slip, tan_beta, theta1, panel_n, true, out);
}

static plant_soil_status_t contact(const soil_model_t *soil, const plant_soil_wheel_t *wheel, double slip,
                                   double tan_beta, double theta1, unsigned panel_n, bool slopes,
                                   plant_soil_result_t *out)
{
    if (out == NULL || plant_soil_check(soil, wheel, slip, NULL) != PLANT_SOIL_OK ||
        !(theta1 >= 0.0 && theta1 <= PLANT_SOIL_THETA1_MAX) || !isfinite(tan_beta) || panel_n < 2U ||
        panel_n > 4096U || (panel_n & 1U) != 0U) {
        return PLANT_SOIL_EINPUT;
    }
    const double r = wheel->radius_m;
    const panel_t pn = { slip,   theta1, (wheel->c1 + wheel->c2 * slip) * theta1, tan_beta, panel_n,
                         slopes, tan(soil->phi_deg * DEG_TO_RAD), sin(theta1) };
    sums_t acc = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
    if (theta1 > 0.0) {
        simpson_panel(soil, wheel, &pn, 0.0, pn.theta_m, &acc);    /* exit edge */
        simpson_panel(soil, wheel, &pn, theta1, pn.theta_m, &acc); /* entry edge */
    }
    out->theta1_rad = theta1;
    out->theta_m_rad = pn.theta_m;
    out->sinkage_m = r * (1.0 - cos(theta1));
    out->load_n = r * wheel->width_m * acc.w;
    out->drawbar_pull_n = r * wheel->width_m * acc.dp;
    out->torque_nm = r * r * wheel->width_m * acc.t;
    out->lateral_force_n = tan_beta > 0.0 ? -r * wheel->width_m * acc.y : r * wheel->width_m * acc.y;
    out->dp_dslip_n = r * wheel->width_m * acc.dp_ds;
    out->lateral_dtanb_n = r * wheel->width_m * acc.y_dtanb;
    out->iterations = 0U;
    return PLANT_SOIL_OK;
}

plant_soil_status_t plant_soil_forces(const soil_model_t *soil, const plant_soil_wheel_t *wheel, double slip,
                                      double theta1, plant_soil_result_t *out)
{
    return plant_soil_contact(soil, wheel, slip, 0.0, theta1, (unsigned)PLANT_SOIL_PANEL_N, out);
}

/* ------------------------------------------------------------------ solver */

plant_soil_status_t plant_soil_solve(const soil_model_t *soil, const plant_soil_wheel_t *wheel, double slip,
                                     double load_n, plant_soil_result_t *out)
{
    plant_soil_result_t hi;
    if (out == NULL || !(load_n > 0.0 && isfinite(load_n)) ||
        plant_soil_forces(soil, wheel, slip, PLANT_SOIL_THETA1_MAX, &hi) != PLANT_SOIL_OK) {
        return PLANT_SOIL_EINPUT;
    }
    *out = hi;
    if (hi.load_n < load_n) {
        return PLANT_SOIL_ELOAD;
    }
    /* W(0) = 0 < load <= W(pi/2): keep [lo, up] bracketing the load. */
    double lo = 0.0;
    double up = PLANT_SOIL_THETA1_MAX;
    const double tol = PLANT_SOIL_TOL_REL * load_n;
    for (unsigned it = 1U; it <= (unsigned)PLANT_SOIL_MAX_ITER; it++) {
        const double mid = 0.5 * (lo + up);
        (void)plant_soil_forces(soil, wheel, slip, mid, out);
        out->iterations = it;
        const double err = out->load_n - load_n;
        if (fabs(err) <= tol) {
            return PLANT_SOIL_OK;
        }
        if (mid <= lo || mid >= up) {
            break; /* the bracket is one ulp wide and W still misses the load: W jumps here */
        }
        if (err < 0.0) {
            lo = mid;
        } else {
            up = mid;
        }
    }
    return PLANT_SOIL_EITER;
}

const char *plant_soil_status_name(plant_soil_status_t st)
{
    switch (st) {
    case PLANT_SOIL_OK:
        return "ok";
    case PLANT_SOIL_EINPUT:
        return "bad input";
    case PLANT_SOIL_ELOAD:
        return "load too large";
    case PLANT_SOIL_EITER:
        return "no convergence";
    default:
        return "unknown status";
    }
}
