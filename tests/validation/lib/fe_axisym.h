/* fe_axisym.h - an independent time-domain solver of the finite hollow cylinder: 2-D
 * axisymmetric finite elements (bilinear quadrilaterals on a uniform r-z grid, selective reduced
 * integration of the volumetric part against locking at nu = 0.48, row-sum lumped mass) with
 * explicit central differences. It shares nothing with solver/waves/axisym*.c but the problem
 * statement: the same cylinder, end conditions (problem 1: u = 0, natural sigma_zz = 0; problem
 * 2: w = 0, natural tau_rz = 0), a free or fixed outer surface, elastic tissue or the standard
 * linear solid of appendix K Eq. (33) as a constitutive law integrated in time (not modal
 * damping: sigma = C_o [(tau_s/tau_e) eps - (tau_s/tau_e - 1) xi], xi' = (eps - xi)/tau_e, exact
 * for strains linear over a step, the same as tests/lib/fe_radial.c), and a load on the footprint of the inner
 * surface that is either a uniform traction or a prescribed displacement of the footprint nodes
 * (the exact mixed condition the influence method approximates), optionally switched on at
 * t = z / v_p (appendix L, Eq. 11). Also a radial finite-element eigenproblem, the independent
 * count of the eigenfrequencies of each axial wave number.
 */
#ifndef WT_FE_AXISYM_H
#define WT_FE_AXISYM_H

#include <stddef.h>

typedef struct fe_axi_spec {
    double r_inner, r_outer, length, E, nu, density; /* SI */
    int problem;          /* 1 radial, 2 axial */
    int prescribed;       /* 0: traction (Pa) on the footprint; 1: displacement (m) of its nodes */
    double z_a, z_b;      /* footprint; should fall on grid lines */
    size_t n_history;     /* piecewise-linear f(t), zero after the last point */
    const double *hist_t, *hist_f;
    double amplitude;
    int history_is_velocity; /* prescribed: f is the velocity (m/s) and u its integral */
    double v_p;           /* > 0: a footprint node (or traction) starts at t = z / v_p */
    int nr, nz;           /* elements across the wall and along the length */
    double dt_out, duration;
    double cfl;           /* fraction of the stable step (0: 0.9) */
    size_t n_stations;
    const double *st_r, *st_z;
    int outer_fixed;      /* 1: u = w = 0 on r = r_outer */
    int visco;            /* 1: standard linear solid, E the relaxed modulus */
    double tau_s, tau_e;  /* s, tau_s > tau_e > 0 */
} fe_axi_spec;

typedef struct fe_axi_result {
    size_t n_t;
    double *t;
    /* [station * n_t + i] */
    double *u, *w, *srr, *stt, *szz, *trz;
    double dt;    /* the integration step used */
    long steps;
} fe_axi_result;

/* 0 on success; -1 for a bad spec or no memory. *out freed with fe_axi_result_free. */
int fe_axi_solve(const fe_axi_spec *s, fe_axi_result **out);
void fe_axi_result_free(fe_axi_result *r);

/* The radial eigenproblem of one axial wave number k (1/m) by Lagrange finite elements of
 * degree 4 in r (ne elements): u = u(r) sin kz, w = w(r) cos kz, strain (u', u/r, -k w,
 * k u + w'), weight r dr, free surfaces. The lowest n eigenfrequencies (rad/s, ascending; upper
 * bounds of the exact ones, Rayleigh-Ritz) into ev. 0 on success, -1 on failure. */
int fe_axi_radial_eigen(double r_inner, double r_outer, double E, double nu, double density, double k, int ne,
                        int n, double *ev);
/* The same with the outer surface fixed (u = w = 0 at r_outer) when outer_fixed is 1. */
int fe_axi_radial_eigen_bc(double r_inner, double r_outer, double E, double nu, double density, double k, int ne,
                           int n, int outer_fixed, double *ev);

#endif
