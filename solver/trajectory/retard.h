/* retard.h - the retardation law R(v) = alpha + beta v + gamma v^2 (per unit mass) and its
 * closed-form kinematics (seed Eq. 1-1, 1-12, 1-13, 1-27, 1-28), the scaling of the
 * coefficients to another projectile and target (Table 1, section 1.3) and the penetration
 * threshold (sections 1.1.2, 1.1.3, Eq. 1-4 to 1-11).
 *
 * Units: v in m/s, depth in m, t in s; alpha in m/s^2, beta in 1/s, gamma in 1/m.
 */
#ifndef WT_RETARD_H
#define WT_RETARD_H

#include <wt/calibration.h>

#include <wt/base.h>
#include "material.h"

/* wt_retard, wt_retard_ref and the built-in reference sets: include/wt/calibration.h. */

/* R(v), m/s^2. */
double wt__retard_accel(const wt_retard *r, double v);
/* delta(v) = integral_0^v u / R(u) du: the distance to stop from speed v (Eq. 1-1). INFINITY
 * when it diverges (alpha = beta = 0). */
double wt__retard_depth(const wt_retard *r, double v);
/* T(v) = integral_0^v du / R(u): the time to stop from v (INFINITY when alpha = 0). */
double wt__retard_time_to_stop(const wt_retard *r, double v);
/* integral_{v_lo}^{v_hi} du / R(u): the time to slow from v_hi to v_lo (0 <= v_lo <= v_hi). */
double wt__retard_time_between(const wt_retard *r, double v_lo, double v_hi);
/* The speed v >= 0 with delta(v) = d (the inverse of wt__retard_depth). */
wt_status wt__retard_depth_inverse(const wt_retard *r, double d, double *v);
/* Speed after travelling x from entry speed v0 (0 when it stops before x). */
wt_status wt__retard_speed_at_depth(const wt_retard *r, double v0, double x, double *v);
/* Speed at time t after entry at v0 (0 once stopped). Requires alpha > 0 or gives the
 * asymptotic decay for alpha = 0. */
wt_status wt__retard_speed_at_time(const wt_retard *r, double v0, double t, double *v);
/* The motion from entry speed v0 for many times t (trajectory samples): delta(v0) and T(v0) are
 * computed once by wt__retard_motion_init; wt__retard_motion_at gives the speed *v at time t after
 * entry (as wt__retard_speed_at_time) and the distance travelled *x = delta(v0) - delta(*v), with
 * delta(*v) from the time to stop t0 - t already known. */
typedef struct wt_retard_motion {
    double v0, depth0, time0; /* v0, delta(v0), T(v0) */
} wt_retard_motion;
void wt__retard_motion_init(const wt_retard *r, double v0, wt_retard_motion *m);
void wt__retard_motion_at(const wt_retard *r, const wt_retard_motion *m, double t, double *v, double *x);

/* Ratios used by the scaling laws of Table 1 / section 1.3. */
typedef enum wt_beta_scaling { WT_BETA_BY_VISCOSITY, WT_BETA_BY_SHEAR_MODULUS } wt_beta_scaling;

/* Scales the reference coefficients to a projectile of mass m (kg) and presented diameter D
 * (m) in target material tgt: alpha by (m_r/m)(D/D_r)^2 E/E_r, beta by the same geometric
 * factor and mu/mu_r (or G/G_r), gamma by it and rho/rho_r, the reference target properties
 * taken from ref_target (same basis as tgt). Fluids (E = 0) get alpha = 0. */
wt_status wt__retard_scale(const wt_retard_ref *ref, const wt_material *ref_target, double m, double D,
                          const wt_material *tgt, wt_beta_scaling bs, wt_retard *out, wt_error *err);

/* Low- and high-velocity expansions of delta(v) (Eq. 1-2) implied by the coefficients:
 * delta ~ v^2 (a + b v + c v^2) as v -> 0 and delta ~ a' ln v + b'/v + c'/v^2 + C as v -> inf. */
typedef struct wt_retard_expansion {
    double a, b, c;          /* SI: s^2/m, s^3/m^2, s^4/m^3 */
    double a_hi, b_hi, c_hi; /* m, m^2/s, m^3/s^2 */
} wt_retard_expansion;
void wt__retard_expansion_of(const wt_retard *r, wt_retard_expansion *e);

/* Penetration threshold (sections 1.1.2, 1.1.3). */
typedef enum wt_threshold_method {
    WT_THRESHOLD_STATIC_LIMIT, /* v = sqrt(d/a), a = 1/(2 alpha): the seed's working formula */
    WT_THRESHOLD_LAW_INVERSE,  /* v = delta^-1(d): the retardation law inverted exactly */
    WT_THRESHOLD_SMALL_DEPTH,  /* v_c = v_cr sqrt(rho_r/rho) (Eq. 1-11) */
} wt_threshold_method;

typedef struct wt_threshold {
    double static_limit;   /* m/s */
    double law_inverse;    /* m/s */
    double small_depth;    /* m/s (NaN without a small-depth reference) */
    double sigma_c;        /* Pa, threshold stress of the small-depth model (Eq. 1-11) */
} wt_threshold;

/* Small-depth reference: the threshold speed v_cr observed for a reference projectile of
 * density rho_r in the reference target (seed: BB, 175 ft/s). */
typedef struct wt_small_depth_ref {
    double v_cr, density;
} wt_small_depth_ref;

/* All three estimates for a projectile of presented diameter D (criterion: indentation of one
 * diameter, section 1.1.2) and density rho_p; sd may be NULL. E_ratio scales sigma_c to the
 * target (E/E_r, as alpha). */
void wt__threshold_compute(const wt_retard *r, double D, double rho_p, const wt_small_depth_ref *sd,
                          double E_ratio, wt_threshold *out);
/* Small-depth model depth d(v) = rho v^2 D / (3 sigma_c) (Eq. 1-8). */
double wt__small_depth(double rho_p, double v, double D, double sigma_c);

#endif
