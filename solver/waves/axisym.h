/* axisym.h - the finite hollow cylinder, 3-D axisymmetric modal solver (seed section 2.3.2,
 * appendices E, F, K and L).
 *
 * A hollow cylinder r_inner <= r <= r_outer, 0 <= z <= length, of linear elastic tissue, traction
 * free on r = r_outer (or fixed there, u = w = 0: tissue held by a rigid container), is loaded on
 * part of its inner surface (the footprint z_a <= z <= z_b).
 * Problem 1 (WT_AXISYM_RADIAL): radial load, u = sigma_zz = 0 at z = 0 and z = length, so that
 * u ~ sin(k z), w ~ cos(k z) with k = m pi / length. Problem 2 (WT_AXISYM_AXIAL): axial load,
 * w = tau_rz = 0 at the ends, u ~ cos(k z), w ~ sin(k z).
 *
 * Radial functions are always stored in the problem-1 convention (u_bar, w_bar; stresses
 * sigma_rr, sigma_tt, sigma_zz multiplying sin kz and tau_rz multiplying cos kz). Problem 2 maps
 * (u_bar, w_bar) to (u_bar, -w_bar): its radial eigenproblem is the same, so for m >= 1 the two
 * spectra coincide exactly (the seed's Fig. 2 finds them "almost identical").
 *
 * Units: SI throughout (m, s, Pa, kg/m3, rad/s). Stress is positive in tension; a positive
 * pressure pushes the inner surface outward (sigma_rr(r_inner) = -p); a positive shear traction
 * pulls the tissue of the inner surface toward +z (tau_rz(r_inner) = -tau).
 */
#ifndef WT_WAVES_AXISYM_H
#define WT_WAVES_AXISYM_H

#include <stddef.h>

#include <wt/base.h>
#include "waves/waves.h" /* wt_sls_method */

typedef enum wt_axisym_problem { WT_AXISYM_RADIAL = 1, WT_AXISYM_AXIAL = 2 } wt_axisym_problem;

typedef struct wt_axisym_geom {
    double r_inner, r_outer, length; /* m */
    double E, nu, density;           /* Pa, -, kg/m3; E is the relaxed modulus of a viscoelastic solid */
    int outer_fixed;                 /* 0: traction-free outer surface (Eq. 2-17b); 1: u = w = 0 there */
} wt_axisym_geom;

/* Lame constants and wave speeds of g; WT_ERANGE (recorded in err) for a non-physical geometry
 * or material (r_inner <= 0, r_outer <= r_inner, length <= 0, E <= 0, nu outside (-1, 0.5),
 * density <= 0). */
typedef struct wt_axisym_lame {
    double lambda, mu, rho; /* Pa, Pa, kg/m3 */
    double cd, cs;          /* dilatational and shear speed, m/s */
} wt_axisym_lame;
wt_status wt__axisym_lame_of(const wt_axisym_geom *g, wt_axisym_lame *out, wt_error *err);

/* ---- Modal analysis (appendix F, Eq. B1-B4) ------------------------------------------------- */

/* The secular function of axial wave number kz (1/m) at omega (rad/s): det M_e of Eq. (B3) in
 * a basis that is analytic in omega^2 across the cut-off frequencies kz*cd and kz*cs (J0, Y0,
 * J1/q, q Y1 above; I0, -K0, I1/q, -q K1 below), each column multiplied by a positive factor
 * (exponential scaling of I and K). Its zeros are the eigenfrequencies; it is continuous in
 * omega, so a sign change brackets a root. *rcond (may be NULL) receives the ratio of the
 * smallest to the largest singular value of the column-normalised matrix (near 0 at a root). */
double wt__axisym_secular(const wt_axisym_geom *g, double kz, double omega, double *rcond);

/* The lowest n eigenfrequencies (rad/s, ascending) of wave number kz > 0: a sign-change scan
 * on a grid uniform in the radial wave numbers (n_sub points per half wave across the wall),
 * Brent refinement, and a golden-section search at every local minimum of rcond without a sign
 * change, so that close pairs are split. mult[i] (may be NULL) is 2 for a double root listed
 * twice. n_sub <= 0 means 8. Errors: WT_EINVAL, WT_ENOCONV (scan exhausted), WT_ENOMEM. */
wt_status wt__axisym_roots(const wt_axisym_geom *g, double kz, int n, int n_sub, double *omega,
                          int *mult, wt_error *err);

/* One eigen-dyad {omega_mj, Phi_mj}. */
typedef struct wt_axisym_mode {
    int m, j;          /* axial half waves (1..), radial index (1..) */
    double kz;         /* m pi / length, 1/m */
    double omega;      /* rad/s */
    double coef[4];    /* coefficients of the scaled radial basis (internal) */
    double norm;       /* N_mj = int Phi.Phi dV over the cylinder, m^3 (Eq. 2-23b), the same for all */
    double u_inner;    /* u_bar(r_inner), w_bar(r_inner) (problem-1 convention) */
    double w_inner;
} wt_axisym_mode;

typedef struct wt_axisym_modes wt_axisym_modes;

/* Every mode with m = 1..n_axial, j = 1..n_radial, normalised to a unit RMS displacement over
 * the wall (int (u_bar^2 + w_bar^2) r dr = (r_outer^2 - r_inner^2) / 2) with u_bar(r_inner) >= 0.
 * n_sub as for wt__axisym_roots. The modal norm
 * comes from the reciprocity identity rho N = -oint u.(d t / d omega^2) dA (exact, evaluated by
 * Richardson-extrapolated differences) or, within 1e-5 of a cut-off or for a double root, from
 * composite Gauss-Legendre quadrature. pg (may be NULL) sees progress and cancel. *out owned by
 * the caller (wt__axisym_modes_free). Errors as wt__axisym_roots, WT_ECANCELED. */
wt_status wt__axisym_modes_create(const wt_axisym_geom *g, int n_axial, int n_radial, int n_sub,
                                 wt_axisym_modes **out, wt_progress *pg);
void wt__axisym_modes_free(wt_axisym_modes *md);
size_t wt__axisym_modes_count(const wt_axisym_modes *md);
/* Mode i (0 <= i < count), ordered by m then j; borrowed. */
const wt_axisym_mode *wt__axisym_modes_get(const wt_axisym_modes *md, size_t i);
const wt_axisym_geom *wt__axisym_modes_geom(const wt_axisym_modes *md);

/* Radial functions of a mode at r (problem-1 convention):
 * out = {u_bar, w_bar, sigma_rr, sigma_tt, sigma_zz, tau_rz} (m and Pa per unit coefficient). */
void wt__axisym_mode_radial(const wt_axisym_geom *g, const wt_axisym_mode *mo, double r, double out[6]);
/* int (u_bar^2 + w_bar^2) r dr over the wall by composite Gauss-Legendre quadrature (m^4 per
 * unit coefficient squared); the independent check of the modal norm. */
double wt__axisym_mode_radial_norm_quad(const wt_axisym_geom *g, const wt_axisym_mode *mo);

/* ---- Static solution (appendix E, Eq. A5-A9) ------------------------------------------------ */

/* Coefficients of the static radial solution (A5) for one wave number kz whose inner-surface
 * Fourier amplitude of load is 1: problem 1 a unit pressure (sigma_rr(r_inner) = -1 sin kz),
 * problem 2 a unit axial traction (tau_rz(r_inner) = -1 sin kz); outer surface free, or fixed
 * (u = w = 0) with g->outer_fixed. */
wt_status wt__axisym_static_coef(const wt_axisym_geom *g, double kz, wt_axisym_problem pb, double coef[4]);
/* Radial functions of that static solution at r (problem-1 convention), as wt__axisym_mode_radial. */
void wt__axisym_static_radial(const wt_axisym_geom *g, double kz, const double coef[4], double r, double out[6]);

/* Static field at (r, z) of a unit load on the ring z1 <= z <= z2 of the inner surface (unit
 * pressure for problem 1, unit +z traction for problem 2), summed over m = 1..n_terms of (A3) /
 * (A10): out = {u, w, sigma_rr, sigma_tt, sigma_zz, tau_rz} (m, Pa per Pa of load). */
wt_status wt__axisym_static_field(const wt_axisym_geom *g, wt_axisym_problem pb, double z1, double z2,
                                 int n_terms, double r, double z, double out[6]);

/* ---- Transient solution (Eq. 2-21 to 2-26, appendix L Eq. 11) ------------------------------- */

/* How the footprint is driven. */
typedef enum wt_axisym_drive {
    WT_AXISYM_TRACTION = 0,    /* a uniform pressure (problem 1) or shear (problem 2) on every ring */
    WT_AXISYM_DISPLACEMENT = 1 /* a prescribed u (problem 1) or w (problem 2): influence method */
} wt_axisym_drive;

/* A projectile moving along the tract (the axis of the cylinder): the coupling of issue item 6.
 * The tip is at depth depth[i] (m, nondecreasing) at time t[i] (s, increasing), linear between
 * samples and still after the last; depth 0 is z = z_entry of the cylinder. The wall's radial
 * displacement at distance zeta behind the tip is radius(zeta) (the body's radius, or what the
 * caller maps it to), linear between the n_profile samples (zeta[0] = 0, increasing; radius >=
 * 0); the wall follows the body, velocity = speed * d radius / d zeta. With the ring-average
 * constraint (the default) a ring is in contact while any part of it is (the tip has reached
 * its near edge, the body's end not yet passed its far edge) and its average displacement is
 * prescribed to the average of radius(zeta) over the ring (0 ahead of the tip, radius(zeta_last)
 * behind the body), taken once that average has caught up with the ring's own displacement
 * (a unilateral contact: the wall ahead of the tip, pushed out by its neighbours, is not pulled
 * back, and the prescribed displacement never jumps); the rings' prescribed volume rate is that
 * of the continuous profile. With centre collocation a ring is
 * in contact while 0 <= zeta <= zeta_last at its centre, where u = radius(zeta). Before the
 * tip arrives and after the body has passed, a ring is traction free. All arrays borrowed. */
typedef struct wt_axisym_track {
    size_t n;
    const double *t, *depth;
    size_t n_profile;
    const double *zeta, *radius;
    double z_entry; /* m */
} wt_axisym_track;

typedef struct wt_axisym_spec {
    wt_axisym_geom geom;
    wt_axisym_problem problem;
    wt_axisym_drive drive;
    double z_a, z_b;     /* footprint, m from z = 0 (ignored with a track: the rings then cover the
                            tract from z_entry to z_entry + final depth, clipped to the cylinder) */
    int n_rings;         /* ring segments over the footprint (Eq. 2-20); 0 means 8 */
    int n_axial;         /* axial wave numbers m = 1..n_axial of the dynamic expansion */
    int n_radial;        /* radial modes per wave number */
    int n_static;        /* terms of the static series (A3); 0 means max(n_axial, 400) */
    int n_sub;           /* root-scan points per half wave (0 means 8) */
    /* Load history (not with a track): (hist_t[i], hist_f[i]) piecewise linear, zero after the
     * last point; the load is amplitude * f(t). Traction drive: Pa. Displacement drive: m, or
     * m/s when history_is_velocity (the prescribed displacement is then its exact integral). */
    size_t n_history;
    const double *hist_t, *hist_f;
    double amplitude;
    int history_is_velocity;
    double v_p;          /* > 0: time-delayed moving excitation (appendix L, Eq. 11): the load of
                            a ring whose centre is at z_c acts from t = z_c / v_p, as f(t - z_c/v_p);
                            a displacement-driven ring is traction free before that */
    const wt_axisym_track *track; /* non-NULL: trajectory coupling (displacement drive, problem 1) */
    /* Displacement drive: what is matched to the prescribed history at every step. 0: the
     * displacement averaged over each ring (Galerkin: the influence operator is symmetric and
     * positive-real, the marching stable for any mode count). 1: the displacement at each ring
     * centre (the seed's Eq. 2-26). The centre collocation is non-collocated (uniform ring
     * tractions, point displacements): once the modes resolve axial detail finer than the rings
     * its inverse has growing solutions, which the solver detects (WT_ENOCONV). */
    int centre_collocation;
    /* Standard linear solid (appendix K section 2b, Eq. 33) applied to the whole elastic tensor,
     * geom.E its relaxed modulus: viscoelastic 0 is the elastic solid; sls_method as for the
     * plane models (waves.h): the exact third-order modal equations with the creeping static
     * part, or the seed's damped oscillators (Eq. 26-30, 34) with the relaxed one. */
    int viscoelastic;
    double tau_sigma, tau_epsilon; /* s, tau_sigma > tau_epsilon > 0 */
    wt_sls_method sls_method;
    double dt, duration; /* s; the histories are sampled at t = i dt, i = 0..round(duration/dt) */
    size_t n_stations;
    const double *st_r, *st_z; /* m */
    /* Peak-pressure map (map_nr > 0 and map_nz > 0): cells of a grid over the cylinder, radii
     * spaced geometrically from r_inner to r_outer, z uniform; pressure p = -(trace sigma)/3. */
    int map_nr, map_nz;
    double map_threshold; /* Pa; 0 means 14 bar */
} wt_axisym_spec;

typedef struct wt_axisym_result {
    size_t n_t;
    double *t;                   /* s */
    size_t n_stations;
    /* [station * n_t + i]: m, m, Pa, Pa, Pa, Pa, and the pressure -(trace)/3, Pa */
    double *u, *w, *srr, *stt, *szz, *trz, *p;
    size_t n_rings;
    double *ring_z1, *ring_z2;   /* m */
    double *ring_load;           /* [ring * n_t + i]: pressure or shear traction on the ring, Pa */
    double *ring_target;         /* displacement drive: prescribed u or w at the ring centre, m */
    double *ring_drive;          /* the modal solution's u or w matched to it (ring average, or
                                    centre value with centre_collocation), m */
    size_t n_modes;
    double *freq_hz;             /* [n_modes], ordered by m then j (viscoelastic: omega_R / 2 pi) */
    double *zeta;                /* [n_modes]: damping ratio of each mode's oscillator (0 elastic) */
    int n_axial, n_radial, n_static;
    /* Map (when asked for) */
    int map_nr, map_nz;
    double *map_r, *map_z;       /* cell centres, m */
    double *map_peak_p;          /* [iz * map_nr + ir]: max over time of p, Pa */
    double *peak_p_vs_r;         /* [map_nr]: max over z of map_peak_p */
    double map_threshold;        /* Pa */
    double volume_above;         /* m3 of tissue whose peak p >= map_threshold */
    double volume_total;         /* m3 of the cylinder */
    double wall_seconds;         /* set by the caller if it wishes; 0 here */
} wt_axisym_result;

/* Solves spec: modes, static series, then marching over the time grid with the Duhamel integral
 * evaluated exactly for piecewise-linear loads (Eq. 2-24); with a displacement drive the ring
 * tractions are piecewise linear in time and re-solved at every step so that the modal solution
 * matches the prescribed displacement on every active ring (Eq. 2-26; see centre_collocation).
 * pg may be NULL.
 * *out owned by the caller (wt__axisym_result_free). Errors: WT_EINVAL / WT_ERANGE for a bad spec
 * (message and field in pg->err), WT_ESOLVER, WT_ENOCONV, WT_ENOMEM, WT_ECANCELED. */
wt_status wt__axisym_solve(const wt_axisym_spec *spec, wt_axisym_result **out, wt_progress *pg);
void wt__axisym_result_free(wt_axisym_result *r);

/* Least-squares exponent b of peak ~ r^b through the points (r[i], |peak[i]|), i < n (n >= 2,
 * all positive); NaN when undefined. */
double wt__axisym_falloff_exponent(size_t n, const double *r, const double *peak);

/* Plane-strain (Lame) static sigma_rr(r_inner) for a prescribed u(r_inner) = u0 with a free outer
 * surface (appendix G, Eq. C8); generalized: the same with zero axial force instead of zero
 * axial strain. With a fixed outer surface (u(r_outer) = 0) the plane-strain value whatever
 * generalized says: w = 0 on r_outer keeps eps_zz = 0 in the middle of a long footprint. Pa. */
double wt__axisym_lame_srr(const wt_axisym_geom *g, double u0, int generalized);

#endif
