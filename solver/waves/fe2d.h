/* wt_fe2d.h - an independent 2-D finite-element solver for the wave validations: nine-node
 * (biquadratic Lagrange) elements on a structured grid in (r, theta) for plane strain in polar
 * coordinates, or in (r, z) for axisymmetric solids. Quadratic elements because nu = 0.48 locks
 * bilinear displacement elements. Static solves with GSL's banded Cholesky, transients with the
 * explicit central-difference scheme and a row-sum lumped mass, eigenfrequencies with
 * gsl_eigen_gensymmv on the consistent mass. SI units. The circumferential model's
 * `finite_elements` method (waves_circ.c) and the reference of the acoustic-disk validation.
 */
#ifndef WT_FE2D_H
#define WT_FE2D_H

#include <wt/base.h>

typedef enum { WT_FE_POLAR = 0, WT_FE_AXI = 1 } wt_fe_geom;

typedef struct wt_fe2d_spec {
    wt_fe_geom geom;
    double a0, a1, b0, b1; /* r range; theta (POLAR, rad) or z (AXI) range */
    int na, nb;            /* elements along a and b */
    double grade;          /* ratio last/first element size along a (1: uniform) */
    double E, nu, rho;
    int ncos;              /* POLAR: E(theta) = E (1 + sum coef cos(order theta)) */
    int order[8];
    double coef[8];
    int fix_v_b0, fix_v_b1; /* POLAR: v = 0 on theta = b0 / b1 (symmetry planes) */
    int fix_all_b1;         /* AXI: u = w = 0 on z = b1 (bonded face) */
    int fix_u_a0;           /* AXI: u = 0 on r = a0 (the axis, when a0 = 0) */
} wt_fe2d_spec;

typedef struct wt_fe2d wt_fe2d;

wt_fe2d *wt__fe2d_create(const wt_fe2d_spec *s); /* NULL on bad spec or no memory */
void wt__fe2d_free(wt_fe2d *f);
int wt__fe2d_ndof(const wt_fe2d *f);
/* Node counts along a and b (2 na + 1, 2 nb + 1) and the coordinate of node (ia, ib). */
void wt__fe2d_nodes(const wt_fe2d *f, int *nna, int *nnb);
double wt__fe2d_node_a(const wt_fe2d *f, int ia);
double wt__fe2d_node_b(const wt_fe2d *f, int ib);

/* Nodal force of a pressure p (Pa) pushing on the face a = a0 (POLAR: the bore, outward) or on
 * the face b = b0 for a <= a_max (AXI: the footprint, in +z). Adds into F (ndof). */
void wt__fe2d_pressure_a0(const wt_fe2d *f, double p, double *F);
void wt__fe2d_pressure_b0(const wt_fe2d *f, double p, double a_max, double *F);

/* Static solution K u = F. 0 on success. */
int wt__fe2d_static(const wt_fe2d *f, const double *F, double *u);

/* Fields at node (ia, ib) from the displacement u: out = u_a, u_b, s_aa, s_bb (POLAR s_tt;
 * AXI s_zz), s_third (POLAR s_zz; AXI s_tt), s_ab, and POLAR only s_tt_bc, the hoop stress from
 * the hoop strain with sigma_rr = -p imposed (p the bore pressure at that instant). */
void wt__fe2d_fields(const wt_fe2d *f, const double *u, int ia, int ib, double p, double out[7]);

/* The same at a point (a, b) of the mesh (displacements interpolated, stresses from the strain in
 * the element holding it; on an element edge the element above it). */
void wt__fe2d_fields_at(const wt_fe2d *f, const double *u, double a, double b, double p, double out[7]);

/* Explicit transient for F(t) = F0 f(t), zero initial state, f from hist (piecewise linear,
 * points th, fh). Records the fields at nst nodes (ia[k], ib[k]) at times t[0..nt-1]:
 * out[(k * 7 + field) * nt + i]. cfl: fraction of the stability limit (e.g. 0.8). Returns the
 * number of steps taken, -1 on failure. */
long wt__fe2d_transient(const wt_fe2d *f, const double *F0, double p0, int nh, const double *th, const double *fh,
                    int nst, const int *ia, const int *ib, int nt, const double *t, double cfl, double *out);

/* The same at nst points (pa[k], pb[k]) of the mesh, polling pg (may be NULL) for cancellation;
 * *steps (may be NULL) receives the step count. WT_ENOMEM, WT_ECANCELED. */
wt_status wt__fe2d_transient_at(const wt_fe2d *f, const double *F0, double p0, int nh, const double *th, const double *fh,
                               int nst, const double *pa, const double *pb, int nt, const double *t, double cfl,
                               double *out, long *steps, wt_progress *pg);

/* Lowest nev eigenfrequencies (Hz) with the consistent mass (dense: small meshes only). */
int wt__fe2d_eigen(const wt_fe2d *f, int nev, double *hz);

#endif
