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
    double w, dp, t, y;                 /* the four integrands' sums, before r b and r^2 b */
    double dp_ds, t_ds, y_dtanb, w_dt1; /* the slopes' sums (panel_t.slopes only) */
} sums_t;

/* What one panel needs besides the soil and the wheel. */
typedef struct {
    double slip, theta1, theta_m;
    double tan_beta; /* tangent of the slip angle (lateral shear), 0: none */
    unsigned panel_n;
    bool slopes;                            /* also the slopes of DP with slip and F_y with tan(beta) */
    double tan_phi, sin_theta1, cos_theta1; /* cached: the same values at every point */
    double k_r_n;                           /* (kc / b + kphi) r^n, Bekker's factor */
    double inv_k;                           /* 1 / K */
    double mirror;                          /* (theta1 - theta_m) / theta_m: the rear part's angle map */
} panel_t;

/* sigma at theta (cos_theta its cosine) as plant_soil_sigma gives it, from
 * the panel's cached factors: one pow per point, and one cos more behind the
 * peak (the mirrored angle). */
static double panel_sigma(const soil_model_t *s, const panel_t *pn, double theta, double cos_theta,
                          double *dsigma_dtheta1)
{
    double c = cos_theta;
    if (theta < pn->theta_m) {
        c = cos(pn->theta1 - theta * pn->mirror);
    }
    const double d = c - pn->cos_theta1;
    const double sigma = d > 0.0 ? pn->k_r_n * pow(d, s->n) : 0.0;
    /* n sigma sin(theta1) / d: the front law's slope with the entry angle
     * (the rear map's own dependence on theta1 is left out: for the plant's
     * prediction between evaluations, plant_wheel_soil.h). */
    *dsigma_dtheta1 = d > 0.0 ? s->n * sigma * pn->sin_theta1 / d : 0.0;
    return sigma;
}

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
    const double e = exp(-fabs(jy) * pn->inv_k);
    *dtau_dtanb = strength * e * pn->inv_k * djy;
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
    const double e = exp(-fabs(j) * pn->inv_k);
    const double mobilised = 1.0 - e;
    *slope = pn->slopes ? strength * e * pn->inv_k * djds : 0.0;
    return j < 0.0 ? -strength * mobilised : strength * mobilised;
}

/* Adds the integrands at theta = th, with quadrature weight wt (in theta),
 * into *p. */
static void add_point(const soil_model_t *s, const plant_soil_wheel_t *w, const panel_t *pn, double th,
                      double wt, sums_t *p)
{
    const double c = cos(th);
    const double sn = sin(th);
    double dsg = 0.0;
    const double sg = (th < 0.0 || th > pn->theta1) ? 0.0 : panel_sigma(s, pn, th, c, &dsg);
    double slope = 0.0;
    const double tu = panel_shear(s, w, pn, th, sn, sg, &slope);
    p->w += wt * (sg * c + tu * sn);
    p->dp += wt * (tu * c - sg * sn);
    p->t += wt * tu;
    if (pn->tan_beta != 0.0 || pn->slopes) {
        double dy = 0.0;
        p->y += wt * lateral_shear(s, w, pn, th, sg, &dy);
        p->y_dtanb += wt * dy;
    }
    p->dp_ds += wt * slope * c;
    p->t_ds += wt * slope;
    p->w_dt1 += wt * dsg * c;
}

static void add_scaled(sums_t *acc, const sums_t *p, double k)
{
    acc->w += p->w * k;
    acc->dp += p->dp * k;
    acc->t += p->t * k;
    acc->y += p->y * k;
    acc->dp_ds += p->dp_ds * k;
    acc->t_ds += p->t_ds * k;
    acc->y_dtanb += p->y_dtanb * k;
    acc->w_dt1 += p->w_dt1 * k;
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
    sums_t p = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
    for (unsigned i = 0U; i <= last; i++) {
        const double u = (i == last) ? 1.0 : h * (double)i;
        const double th = (i == last) ? peak : edge + span * u * u * u;
        const double weight = (i == 0U || i == last) ? 1.0 : ((i & 1U) ? 4.0 : 2.0);
        const double dtheta_du = 3.0 * fabs(span) * u * u;
        add_point(s, w, pn, th, weight * dtheta_du, &p);
    }
    add_scaled(acc, &p, h / 3.0);
}

/* Gauss–Legendre nodes and weights on [0, 1], 4 and 6 points. */
static const double GL4_X[4] = { 0.0694318442029737, 0.3300094782075719, 0.6699905217924281,
                                 0.9305681557970263 };
static const double GL4_W[4] = { 0.1739274225687269, 0.3260725774312731, 0.3260725774312731,
                                 0.1739274225687269 };
static const double GL6_X[6] = { 0.0337652428984240, 0.1693953067668677, 0.3806904069584015,
                                 0.6193095930415985, 0.8306046932331323, 0.9662347571015760 };
static const double GL6_W[6] = { 0.0856622461895852, 0.1803807865240693, 0.2339569672863455,
                                 0.2339569672863455, 0.1803807865240693, 0.0856622461895852 };

/* The same graded panel by Gauss–Legendre in u (pn->panel_n = 4 or 6
 * nodes): no end points, where the integrand is 0 anyway, so far fewer
 * evaluations than Simpson for the plant's accuracy (plant_soil_contact_gauss). */
static void gauss_panel(const soil_model_t *s, const plant_soil_wheel_t *w, const panel_t *pn, double edge,
                        double peak, sums_t *acc)
{
    const double *x = pn->panel_n == 6U ? GL6_X : GL4_X;
    const double *wt = pn->panel_n == 6U ? GL6_W : GL4_W;
    const double span = peak - edge;
    sums_t p = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
    for (unsigned i = 0U; i < pn->panel_n; i++) {
        const double u = x[i];
        add_point(s, w, pn, edge + span * u * u * u, wt[i] * 3.0 * fabs(span) * u * u, &p);
    }
    add_scaled(acc, &p, 1.0);
}

plant_soil_status_t plant_soil_contact(const soil_model_t *soil, const plant_soil_wheel_t *wheel, double slip,
                                       double tan_beta, double theta1, unsigned panel_n,
                                       plant_soil_result_t *out)
{
    return contact(soil, wheel, slip, tan_beta, theta1, panel_n, false, out);
}

plant_soil_status_t plant_soil_contact_gauss(const soil_model_t *soil, const plant_soil_wheel_t *wheel,
                                             double slip, double tan_beta, double theta1, unsigned nodes,
                                             plant_soil_result_t *out)
{
    if (nodes != 4U && nodes != 6U) {
        return PLANT_SOIL_EINPUT;
    }
    return contact(soil, wheel, slip, tan_beta, theta1, nodes, true, out);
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
    panel_t pn = { slip,
                   theta1,
                   (wheel->c1 + wheel->c2 * slip) * theta1,
                   tan_beta,
                   panel_n,
                   slopes,
                   tan(soil->phi_deg * DEG_TO_RAD),
                   sin(theta1),
                   cos(theta1),
                   (soil->kc / wheel->width_m + soil->kphi) * pow(wheel->radius_m, soil->n),
                   1.0 / soil->k_m,
                   0.0 };
    sums_t acc = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
    if (theta1 > 0.0) {
        pn.mirror = (theta1 - pn.theta_m) / pn.theta_m;
        void (*rule)(const soil_model_t *, const plant_soil_wheel_t *, const panel_t *, double, double,
                     sums_t *) = slopes ? gauss_panel : simpson_panel;
        rule(soil, wheel, &pn, 0.0, pn.theta_m, &acc);    /* exit edge */
        rule(soil, wheel, &pn, theta1, pn.theta_m, &acc); /* entry edge */
    }
    out->theta1_rad = theta1;
    out->theta_m_rad = pn.theta_m;
    out->sinkage_m = r * (1.0 - cos(theta1));
    out->load_n = r * wheel->width_m * acc.w;
    out->drawbar_pull_n = r * wheel->width_m * acc.dp;
    out->torque_nm = r * r * wheel->width_m * acc.t;
    out->lateral_force_n = tan_beta > 0.0 ? -r * wheel->width_m * acc.y : r * wheel->width_m * acc.y;
    out->dp_dslip_n = r * wheel->width_m * acc.dp_ds;
    out->torque_dslip_nm = r * r * wheel->width_m * acc.t_ds;
    out->lateral_dtanb_n = r * wheel->width_m * acc.y_dtanb;
    out->load_dsinkage_npm = theta1 > 0.0 ? wheel->width_m * acc.w_dt1 / sin(theta1) : 0.0;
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
