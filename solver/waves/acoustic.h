/* acoustic.h - the acoustic (fluid) model of a weak layer (seed appendix J): a disk of
 * thickness h and radius r_d, pressure-free rim, excited over the footprint r <= r_p of the face
 * z = 0 by a prescribed pressure f(t) or a prescribed normal acceleration a(t), its back face
 * z = h rigid (dp/dz = 0) or free (p = 0), with the viscous damping of Eq. (A12).
 * Two independent solvers: the modal solution with static-dynamic superposition (Eq. (1)-(12);
 * the influence method over annular rings for prescribed acceleration) and the finite-difference
 * scheme of appendix J section 3 (Eq. (13)-(17)). z is measured from the excited face into the
 * disk (the finite-difference section of the seed measures it from the other face). SI units;
 * p > 0 is compression. Pressure p = -sigma (the acoustic stress is hydrostatic, Eq. (A3)).
 */
#ifndef WT_WAVES_ACOUSTIC_H
#define WT_WAVES_ACOUSTIC_H

#include <wt/base.h>
#include "waves/waves.h"

enum { WT_AC_PRESSURE = 0, WT_AC_ACCEL = 1 };

typedef struct wt_acoustic_spec {
    double rho;      /* kg/m^3 */
    double c_b;      /* bulk sound speed, m/s (Eq. (18b): sqrt(E_b / rho)) */
    double h;        /* thickness, m */
    double r_d;      /* disk radius, m */
    double r_p;      /* footprint radius, m (<= r_d) */
    int back_free;   /* 0: rigid back face (Eq. (1d) fixed), 1: pressure-free back face */
    double visc;     /* kinematic viscosity nu~ of Eq. (A12), m^2/s (0: none) */
    int kind;        /* WT_AC_PRESSURE: p(r, 0, t) = amp f(t) on the footprint;
                        WT_AC_ACCEL: normal acceleration amp f(t) (m/s^2, into the disk) */
    double amp;      /* Pa or m/s^2 */
    int n_r, n_z;    /* modal: radial and axial modes; finite differences: interior nodes */
    int n_rings;     /* modal, acceleration: influence rings over the footprint */
    double dt;       /* modal, acceleration: time step of the influence method, s */
} wt_acoustic_spec;

/* Fills the appendix J disk: gelatin of Eq. (18) (rho 930, c_b from E = 3.1e8 Pa, nu = 0.48),
 * h = 12.7 mm, r_d = 25.4 mm, r_p = 6.35 mm, rigid back, pressure load, 60 x 200 modes, 12 rings,
 * dt 0.02 us. */
void wt__acoustic_spec_default(wt_acoustic_spec *s);

/* Eigenfrequencies omega_mn / 2 pi (Hz) of the modal solution, m = 1..n_r, n = 1..n_z: out[m-1 +
 * n_r (n-1)] (Eq. (9c)). */
void wt__acoustic_freqs(const wt_acoustic_spec *s, double *out);

/* Pressure histories p(r_k, z_k, t_i) for nst stations and nt increasing times t >= 0 (out[k * nt + i],
 * Pa) by the modal method, the load factor f(t) being the history h (waves.h). WT_EINVAL for a bad spec, WT_ESOLVER when the influence system is
 * singular, WT_ENOMEM. pg may be NULL. */
wt_status wt__acoustic_modal(const wt_acoustic_spec *s, const wt_waves_history *h, int nst, const double *r,
                            const double *z, int nt, const double *t, double *out, wt_progress *pg);

/* The same by the finite-difference scheme of Eq. (13)-(17) on n_r x n_z interior nodes with a
 * fixed-step fourth-order Runge-Kutta integrator (GSL odeiv2). *steps (may be NULL) receives the
 * number of steps. */
wt_status wt__acoustic_fd(const wt_acoustic_spec *s, const wt_waves_history *h, int nst, const double *r,
                         const double *z, int nt, const double *t, double *out, long *steps, wt_progress *pg);

#endif
