/* lattice.h - the nonlinear hysteretic spring lattice of the projectile wake (seed section
 * 2.3.1, Figures 40 and 41): at one station of the tract, a radial chain of ring masses joined
 * by radial springs, each ring also carrying a hoop spring, set in motion by the lateral wall
 * velocity when the projectile passes. All quantities are per unit length of tract (a full
 * ring of 2 pi rad): masses kg/m, energies J/m. Lengths in m, times in s.
 *
 * Geometry. Nodes i = 0..N-1 sit at reference radii R_i = R_0 + i h, h = (R_out - R_0)/(N - 1),
 * the last one on the outer radius. Node i has the tributary ring area A_i (half cells at both
 * ends, 2 pi R_i h inside) and mass rho A_i. Cell j spans nodes j and j+1 (j = 0..N-2) with
 * volume V_j = pi (R_{j+1}^2 - R_j^2). Beyond R_out lies the rest of the medium: its static
 * stiffness, the traction 2 mu u / R of Lame's cavity in an infinite solid (a spring 4 pi mu per
 * unit length on the last node), and a dashpot matched to the longitudinal impedance
 * (rho c_p 2 pi R_out, c_p = sqrt((lambda + 2 mu)/rho)) that absorbs outgoing waves.
 * Three kinds of spring:
 *   radial spring of cell j, strain (r_{j+1} - r_j)/h - 1, and hoop spring of node i, strain
 *   r_i/R_i - 1 (volume A_i), both of modulus 2 mu = E/(1 + nu) and hysteretic (below);
 *   area spring of cell j, area ratio J = (r_{j+1}^2 - r_j^2)/(R_{j+1}^2 - R_j^2), energy
 *   (lambda/2)(J - 1)^2/J per unit volume (reversible; infinite as the cell is crushed),
 *   lambda = E nu / ((1 + nu)(1 - 2 nu)).
 * The stored energy is then a consistent discretisation of the plane-strain elastic energy
 * density mu (e_r^2 + e_theta^2) + (lambda/2)(e_r + e_theta)^2: in the small-strain limit the
 * lattice is the isotropic solid of the material's E and nu, and the static field of the linear
 * lattice converges to Lame's u = a R + b/R.
 *
 * Spring law of the radial and hoop springs (per unit volume, strain e, modulus E_s = 2 mu):
 *   loading (virgin) curve  s_L(e) = E_s e (1 - e/(2 e_f))  for 0 <= e <= e_f, tearing at e_f;
 *   compression             s_C(e) = E_s e / (1 + e)        for e < 0 (reversible, a barrier at e = -1);
 *   unloading from the largest strain e_m: a line of slope k_u = s_L(e_m)/(e_m - e_r) to the
 *                           residual strain e_r = phi e_m, then k_u x/(1 + x), x = e - e_r, below
 *                           it (the same slope: no kink where the spring comes to rest);
 *                           reloading follows the line back to e_m and rejoins the loading curve;
 *   torn (failed) spring:   no tension, s_C(e - e_c) below the contact strain e_c = phi e_f.
 * Every radial and hoop spring also carries a Kelvin-Voigt dashpot eta de/dt (kept when torn:
 * the viscosity of the damaged material). The work done on a spring is a state function of
 * (branch, e_m, e): W = D(e_m) + U(e), D the dissipated part (loading work minus the
 * recoverable triangle), U the stored part. Branch switches (turning points, reloading,
 * tearing) are located as events, so that the energy identity
 *   E_in = kinetic + stored + dissipated (hysteresis + dashpots + absorbing boundary)
 * holds to the integrator's tolerance (the exterior spring's energy counts as stored, the
 * boundary dashpot's as dissipated: radiated).
 *
 * Initial state: the passing projectile holds the wall at the swept radius r_0 = R_0 (1 + e_f),
 * the hoop strain of the wall material being its failure strain (material nearer the axis has
 * torn away); the rings are displaced by the static Lame field of a cavity in an infinite
 * medium, u = (r_0 - R_0) R_0 / R, all springs on their loading curves. The wall is set in
 * motion at v_L, and with it the tissue around: in a nearly incompressible medium the velocity
 * field of a moving cylindrical wall is v_L R_0 / R (mass conservation), established through
 * the region where the plane-strain idealisation holds, the lattice; it is tapered by
 * cos^2(pi (R - R_0) / (2 layer)) to rest at R_0 + layer (the lattice's outer radius by default).
 * Its energy grows like ln(R_out / R_0): the outer radius stands for the range of the 2-D
 * idealisation (beyond it the flow about the body is three-dimensional), and the temporary
 * cavity depends on it (docs/validation.md).
 */
#ifndef WT_LATTICE_H
#define WT_LATTICE_H

#include <stddef.h>

#include <wt/base.h>

typedef struct wt_lattice_params {
    double density;           /* kg/m3, > 0 */
    double modulus;           /* Pa, Young's modulus E, > 0 */
    double poisson;           /* nu in [0, 0.5) */
    double failure_strain;    /* e_f > 0 */
    double residual_fraction; /* phi in [0, 1) */
    double viscosity;         /* Pa s, >= 0: Kelvin-Voigt dashpot of the radial and hoop springs */
    double r_wall;            /* m: initial wall radius r_0 (the swept cavity), > 0 */
    double r_outer;           /* m: reference radius of the last node, > r_wall (the medium beyond enters as above) */
    double v_wall;            /* m/s: initial outward wall velocity v_L, >= 0 */
    int masses;               /* N >= 2 */
    int absorbing;            /* radiation dashpot at the outer node (off: the exterior spring alone, conservative) */
    int linear;               /* 1: linear springs E e, no hysteresis, tearing or barrier (checks) */
    double rtol, atol_r;      /* integrator tolerances (relative; absolute on positions, m: NaN for 1e-3 rtol r_wall) */
    double decay;             /* stop once the kinetic energy stays below decay * E_in for a window */
    double t_max;             /* s: hard end of the integration, > 0 */
    double dt_out;            /* s: wall (and node) output spacing, > 0 */
    int record_nodes;         /* also record every node radius at the output times */
    double r_ref;             /* m: reference wall radius R_0; NaN for r_wall / (1 + e_f) */
    double layer;             /* m: extent of the velocity field set up at the start; NaN: to r_outer */
} wt_lattice_params;

typedef struct wt_lattice_result {
    double r_ref;         /* m: R_0 */
    double r_max;         /* m: largest wall radius (located at the wall's turning point) */
    double t_r_max;       /* s */
    double r_perm;        /* m: wall radius at rest (mean over the last window if not decayed) */
    double t_end;         /* s */
    int decayed;          /* the motion decayed before t_max */
    double e_input;       /* J/m: initial kinetic + initial spring work */
    double e_kinetic, e_stored, e_dissipated; /* J/m at the end */
    double e_hysteresis, e_viscous, e_boundary; /* the parts of e_dissipated */
    double energy_error;  /* max over the accepted steps of |E_in - K - U - D| / E_in */
    double r_damage;      /* m: final radius of the outermost torn hoop spring (r_perm if none):
                           * the reach of the torn zone into the tissue, out to where the wall's
                           * peak excursion strains a hoop to e_f (incompressible estimate
                           * R^2 ((1+e_f)^2 - 1) = r_max^2 - R_0^2), so it can exceed r_max */
    double R_damage;      /* m: its reference radius (R_0 if none) */
    int torn_hoops;       /* number of torn hoop springs */
    long steps, events;
    size_t n_out;         /* outputs at t = k dt_out, k = 0..n_out-1 */
    double *t, *r_wall;   /* s, m (malloc'd, owned by the result) */
    double *r_nodes;      /* n_out x N radii when record_nodes (malloc'd), else NULL */
    int masses;
} wt_lattice_result;

/* Defaults: 40 masses, rtol 1e-10, atol_r from rtol, decay 1e-6, absorbing on, linear off,
 * nu = phi = eta = v_wall = 0. The material and geometry fields are set to NaN. */
void wt__lattice_params_default(wt_lattice_params *p);

/* Integrates the lattice from the initial state until the motion decays (or t_max).
 * Errors: WT_EINVAL for parameters out of range (err names the field "lattice/<name>"),
 * WT_ENOMEM, WT_ESOLVER when the integrator fails. res is filled on success (clear it with
 * wt__lattice_result_clear). pg may be NULL; its cancel flag is polled. */
wt_status wt__lattice_run(const wt_lattice_params *p, wt_lattice_result *res, wt_progress *pg, wt_error *err);
void wt__lattice_result_clear(wt_lattice_result *res);

/* The radial/hoop spring law per unit volume, exposed for tests and documentation plots: the
 * stress (Pa) of a spring in state (branch 0 loading, 1 unloading/reloading, 2 torn) with largest
 * strain em at strain e, and its work (dissipated + stored, J/m3). Modulus E/(1 + nu). */
double wt__lattice_spring_stress(const wt_lattice_params *p, int branch, double em, double e);
double wt__lattice_spring_work(const wt_lattice_params *p, int branch, double em, double e);

#endif
