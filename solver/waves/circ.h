/* circ.h - plane-strain hollow cylinder with a circumferentially varying modulus (seed appendix M
 * section 2, appendices B and C): E(theta) = E0 (1 + sum_l c_l cos(l theta)), nu fixed.
 *
 * The homogeneous asymmetric modes (phi_mn(r) cos n theta, psi_mn(r) sin n theta) of the cylinder
 * with free inner and outer surfaces (Eq. (6)-(10), (B1)-(B2)) are the Galerkin trial functions.
 * wt__circ_create() finds them, builds the coupled stiffness and mass (Eq. (15)-(17)), solves the
 * coupled eigenproblem with gsl_eigen_gensymmv, the static problem (Appendix C, Eq. (C8)-(C10))
 * and prepares the static-dynamic superposition (Eq. (19)-(23)) for a uniform pressure p0 f(t) on
 * the inner surface. All quantities SI; a positive pressure pushes the bore outward; stress is
 * positive in tension.
 */
#ifndef WT_WAVES_CIRC_H
#define WT_WAVES_CIRC_H

#include <wt/base.h>
#include "waves/waves.h"

#define WT_CIRC_MAX_COS 8

typedef struct wt_circ_spec {
    double E;        /* E0, Pa */
    double rho;      /* kg/m^3 */
    double nu;       /* Poisson ratio, fixed over theta */
    double r_inner;  /* r_p, m */
    double r_outer;  /* r_o, m */
    double p0;       /* pressure amplitude on the bore, Pa */
    int n_cos;       /* terms of the modulation; each order > 0, |sum c_l| < 1 */
    int cos_order[WT_CIRC_MAX_COS];
    double cos_coef[WT_CIRC_MAX_COS];
    int n_radial;    /* radial trial functions m = 1..n_radial for each harmonic */
    int n_harm;      /* harmonics n = 0, g, 2g, ... (g = gcd of the orders), n_harm of them */
    int keep_m1;     /* 1: keep the m = 1, n >= 2 modes in the static trial set (the seed drops
                        them, Appendix C); they always stay in the dynamic set */
    int enrich;      /* 1: add to the static trial set, for each harmonic n >= 2, the homogeneous
                        static solution with sigma_rr(r_p) = cos n theta (Eq. (C1)-(C7)) */
} wt_circ_spec;

/* Fills s with the appendix M cylinder (E 3.1e8 Pa, rho 930, nu 0.48, r_p 6.35 mm, r_o 76.2 mm,
 * p0 1 Pa), no modulation, n_radial 40, n_harm 3 and the validated static trial set (keep_m1 = 1,
 * enrich = 1; set both to 0 for the seed's set). */
void wt__circ_spec_default(wt_circ_spec *s);

typedef struct wt_circ wt_circ;

/* Builds the model. *out is NULL on error (WT_EINVAL for a bad spec, WT_ESOLVER when a mode or
 * the eigenproblem fails, WT_ENOMEM); details in err (may be NULL). pg may be NULL (cancel). */
wt_status wt__circ_create(const wt_circ_spec *s, wt_circ **out, wt_progress *pg, wt_error *err);
void wt__circ_free(wt_circ *c);

/* The uncoupled homogeneous frequencies of harmonic n (index 0..n_harm-1): *count values in Hz,
 * borrowed. And the coupled frequencies omega_ci / 2 pi in Hz, ascending (borrowed). */
const double *wt__circ_mode_freqs(const wt_circ *c, int harm, int *count);
const double *wt__circ_coupled_freqs(const wt_circ *c, int *count);

/* The fields at (r, theta): out[0..6] = u, v (m), sigma_rr, sigma_tt, sigma_zz, tau_rt (Pa),
 * sigma_tt_bc (Pa: sigma_tt from the hoop strain and the traction condition sigma_rr = -p0 f,
 * meaningful only at r = r_p, see circ.c). */
#define WT_CIRC_NF 7
/* Static solution for f = 1. */
void wt__circ_static(const wt_circ *c, double r, double theta, double out[WT_CIRC_NF]);
/* Transient response to p0 f(t), f the history h (waves.h), at the non-decreasing times
 * t[0..nt-1]; out is WT_CIRC_NF arrays of nt values (out[k][i]). Each coupled coordinate is the
 * exact Duhamel integral of the piecewise-linear f (wt__osc_response_q). WT_ENOMEM, WT_EINVAL
 * (decreasing times). */
wt_status wt__circ_history(const wt_circ *c, const wt_waves_history *h, double r, double theta, const double *t,
                          int nt, double *out[WT_CIRC_NF]);

/* The homogeneous plane-strain asymmetric modes of order n >= 0 (free surfaces at r_in, r_out,
 * lambda/mu = beta): the first count radial frequencies in rad/s, found by scanning the 4x4
 * boundary determinant of Eq. (10) and refining with Brent (n >= 1), or for n = 0 by the
 * plane-strain solver of waves_plane.c (Eq. C7). For n = 1 the rigid translation (omega = 0)
 * is not counted. Returns WT_ESOLVER if a root fails. Exposed for tests. */
wt_status wt__circ_homog_freqs(int n, double r_in, double r_out, double c_s, double beta, int count,
                              double *omega);

#endif
