/* waves_plane.h - the one-dimensional (radial) wave problems of an infinite hollow cylinder:
 * plane strain (appendix G / K-C, Eq. C1-C9), plane stress (Eq. C10-C11) and pure shear
 * (appendix K, Eq. D1-D7), for a cylinder made of annular segments of constant properties
 * (appendix M section 3, Eq. 24-36). A homogeneous cylinder is the one-segment case.
 *
 * Used by wt__waves_plane_run() and, directly, by the validation programs and benchmarks.
 *
 * Within segment j the radial (or axial) displacement of a mode of frequency omega is
 *     u = c1 J_nu(k_j r) + c2 Y_nu(k_j r),  k_j = omega / c_j,  nu = 1 (radial) or 0 (shear),
 * and the state S = (u, P = r sigma) (sigma = sigma_rr, or tau_rz for shear) is continuous at
 * the interfaces; S(r_j+1) = T_j S(r_j) with the 2x2 transfer matrix T_j = B_j(r_j+1) B_j(r_j)^-1
 * (Eq. 28-29), whose inverse uses the exact Wronskian det B_j = 2 K_j / pi. Eigenvalues are the
 * roots of the outer boundary condition after shooting from the inner one; each is located as
 * the unique root of a continuous, strictly increasing Pruefer angle (below), so the count of
 * roots in any band is exact and none can be missed.
 */
#ifndef WT_WAVES_PLANE_H
#define WT_WAVES_PLANE_H

#include <stddef.h>

#include "waves.h"

typedef enum wt_radial_kind {
    WT_RADIAL_PLANE_STRAIN, /* u(r), eps_zz = 0 */
    WT_RADIAL_PLANE_STRESS, /* u(r), sigma_zz = 0 */
    WT_RADIAL_SHEAR,        /* w(r), pure shear */
} wt_radial_kind;

typedef enum wt_radial_inner {
    WT_INNER_TRACTION,     /* sigma(r_p) prescribed: pressure / shear loads */
    WT_INNER_DISPLACEMENT, /* u(r_p) prescribed: displacement / velocity loads */
} wt_radial_inner;

typedef struct wt_radial_layer_def {
    double r_outer; /* m */
    double E, density, poisson;
} wt_radial_layer_def;

typedef struct wt_radial_def {
    wt_radial_kind kind;
    wt_radial_inner inner;
    wt_waves_outer outer;
    double r_inner;                    /* m */
    size_t n_layers;                   /* >= 1 */
    const wt_radial_layer_def *layers; /* borrowed during create; the last r_outer is r_o */
    /* Pure shear with a prescribed w(r_p) and a free outer surface: the body force b_f of the
     * static solution (Eq. D3-D4), in 1/m2 (static equation grad0^2 w_s = -b_f). 0 gives the
     * rigid static solution w_s = 1. Ignored otherwise. */
    double shear_body_force;
} wt_radial_def;

typedef struct wt_radial wt_radial;

/* Builds the segmented cylinder and its static solution (unit load at r_p). WT_EINVAL for
 * inconsistent definitions (radii not increasing, E or density not positive, nu outside
 * (-1, 0.5)), WT_ENOMEM. err may be NULL. */
wt_status wt__radial_create(const wt_radial_def *d, wt_radial **out, wt_error *err);
void wt__radial_free(wt_radial *s);

/* Makes sure the first n modes are known (appending to those found before). WT_ETOOBIG when
 * n times the number of layers exceeds the storage limit, WT_ESOLVER/WT_ENOCONV if a root
 * cannot be bracketed or refined (not expected), WT_ENOMEM. */
wt_status wt__radial_solve_modes(wt_radial *s, size_t n);
size_t wt__radial_n_modes(const wt_radial *s);
/* Undamped (elastic) eigenfrequency of mode j, rad/s. */
double wt__radial_omega(const wt_radial *s, size_t j);
/* Modal integrals of mode j (density-weighted, per radian: int rho phi^2 r dr, etc.). */
double wt__radial_norm(const wt_radial *s, size_t j);
double wt__radial_participation(const wt_radial *s, size_t j); /* N_a = int rho u_s phi r dr */

/* The Pruefer angle at r_o of the solution that satisfies the inner boundary condition at
 * frequency omega (rad/s) >= 0: continuous and strictly increasing in omega; eigenvalues are
 * where it equals beta + m pi (beta = pi/2 free, 0 fixed outer). */
double wt__radial_prufer(const wt_radial *s, double omega);
/* Number of eigenvalues in (0, omega) from the Pruefer angle (a Sturm count). The rigid-body
 * mode omega = 0 of the free-free pure-shear cylinder is not counted. */
long wt__radial_count_below(const wt_radial *s, double omega);
/* The outer boundary residual of the transfer-matrix shooting at omega (rad/s): sigma(r_o)
 * (free) or u(r_o) (fixed) of the solution started with unit u (traction inner) or unit
 * slope (displacement inner). For one segment its roots are those of the dispersion
 * determinant (C7) / (D7). Oscillatory and not normalised: for checks only. */
double wt__radial_residual(const wt_radial *s, double omega);

/* Mode shape j at r (m): phi and d phi / dr. The segment holding r is the one with
 * r_a < r <= r_b (the first one for r = r_p). */
void wt__radial_mode(const wt_radial *s, size_t j, double r, double *phi, double *dphi);
/* Static solution for a unit load at r_p (unit pressure / unit traction / unit displacement):
 * us and d us / dr at r. */
void wt__radial_static(const wt_radial *s, double r, double *us, double *dus);
/* Stresses at r from u and du/dr (same segment rule): sigma_rr, sigma_tt, sigma_zz for the
 * radial kinds, tau_rz for shear (the others get 0). Any output may be NULL. */
void wt__radial_stress(const wt_radial *s, double r, double u, double du, double *srr, double *stt, double *szz,
                      double *trz);
/* Wave speed of segment i (dilatational c_eps, c_sigma of Eq. C10, or c_s), m/s, and the
 * one-way travel time r_p -> r_o, s. */
double wt__radial_speed(const wt_radial *s, size_t i);
double wt__radial_travel_time(const wt_radial *s);

/* One load case on a wt_radial. */
typedef struct wt_radial_load {
    wt_waves_load_kind kind; /* pressure/shear (traction), *_displacement, *_velocity */
    double amplitude;        /* Pa, m or m/s */
    const wt_waves_history *history;
    int viscoelastic; /* standard linear solid, Eq. (33), applied to the whole elastic tensor */
    double tau_sigma, tau_epsilon;
    wt_sls_method method; /* exact modal equations, or the seed's damped ones (Eq. 26-30 / 34) */
} wt_radial_load;

/* Histories at one radius; arrays of n_t values owned by the caller (NULL: not wanted). For
 * shear, disp/vel are w and dw/dt and tau is tau_rz; for the radial kinds disp/vel are u and
 * du/dt and srr, stt, szz the normal stresses. */
typedef struct wt_radial_hist {
    double r;
    double *disp, *vel, *srr, *stt, *szz, *tau;
} wt_radial_hist;

/* Static-dynamic superposition (Eq. C4, C9; D2-D6; Eq. 35-36) with the first n_modes modes
 * (solved on demand): u(r, t) = u_s(r) D(t) + sum_j a_j(t) phi_j(r), with D the prescribed
 * quantity at r_p (pressure, displacement, or the integral of the velocity) and each a_j the
 * exact Duhamel integral of its modal equation for the piecewise-linear history.
 * Viscoelastic (sigma = beta(d/dt) sigma_elastic, Eq. 33): WT_SLS_EXACT solves each mode's
 *     (1 + tau_e D) a'' + omega_j^2 (1 + tau_s D) a = -(N_aj / N_j) (1 + tau_e D) h''
 * exactly (partial fractions: the complex pair of Eq. 26 as a damped oscillator plus the real
 * relaxation root as a first-order lag), with h = D for a prescribed motion and the creep
 * response h = beta(D)^-1 p under a traction, whose static part is then u_s h(t);
 * WT_SLS_DAMPED(_EQ34) keeps only the damped oscillator of Eq. (28)-(30) and the relaxed
 * static part, as the seed does. Body forces (shear_body_force) are elastic only.
 * n_t times t (non-decreasing), n_h stations. The load's inner condition must match the one
 * s was built for (WT_EINVAL otherwise). Polls pg for cancellation. */
wt_status wt__radial_response(wt_radial *s, const wt_radial_load *ld, size_t n_modes, const double *t, size_t n_t,
                             wt_radial_hist *h, size_t n_h, wt_progress *pg);

/* Mixed boundary conditions (appendix C): the bore of a cylinder built for a bore traction
 * (WT_INNER_TRACTION, radial kinds) follows the prescribed radial motion ld (radial_velocity or
 * radial_displacement, elastic) until t_release, then is traction free. The bore pressure P(t)
 * that enforces the motion is piecewise linear on the grid t = j dt and found at every grid
 * point from the bore displacement (the influence method of appendix K with one ring); the
 * first n_modes modes advance exactly between grid points (the plain modal coordinates of the
 * piecewise-linear P, wt_osc_step). Station histories (disp, vel, srr, stt, szz; tau zero) at the
 * n_t non-decreasing times t, linear between grid points; p_bore (may be NULL, n_t values)
 * receives P, Pa. Errors: WT_EINVAL (wrong cylinder or load, bad step or times),
 * WT_EUNSUPPORTED (viscoelastic), the errors of wt__radial_solve_modes, WT_ENOMEM, WT_ECANCELED. */
wt_status wt__radial_mixed(wt_radial *s, const wt_radial_load *ld, double t_release, double dt, size_t n_modes,
                          const double *t, size_t n_t, wt_radial_hist *h, size_t n_h, double *p_bore, wt_progress *pg);

#endif
