/* traj6d.h - the rigid-body trajectory engine: a body of any shape whose surface elements feel
 * the retardation law of the material they are in (seed section 1.1.4, Eq. 1-13 to 1-26,
 * section 2.2, Eq. 2-1, 2-2), integrated with GSL odeiv2 under error control. The 6-DOF,
 * 3-DOF planar and 1-DOF modes are the same engine restricted.
 *
 * Force law (Eq. 1-13 to 1-15): an element of area dS and outward normal n at P, inside target
 * material, with normal velocity v_n = v_P . n > 0 carries
 *     dF = -(m_r / S_r) [k_a s(v_n) alpha_P + k_b beta_P v_n + k_g gamma_P v_n^2] n dS
 * where alpha_P, beta_P, gamma_P are the reference set's per-unit-mass coefficients scaled to
 * the material at P by E/E_r, mu/mu_r (or G/G_r) and rho/rho_r (Table 1, section 1.3), m_r and
 * S_r = pi D_r^2 / 4 the reference sphere's mass and projected area, and (k_a, k_b, k_g) the
 * area law:
 *   seed               (1, 1, 1): the seed's plain dS/S_r.
 *   sphere_consistent  (1, 3/2, 2): over the front hemisphere of a sphere moving at v,
 *                      v_n = v cos(theta) and the axial resultant is
 *                      integral [k_a a + k_b b v cos + k_g g v^2 cos^2] cos dS
 *                      = S_r [k_a a + (2/3) k_b b v + (1/2) k_g g v^2]   (integral cos dS = S_r,
 *                      integral cos^2 dS = 2/3 S_r, integral cos^3 dS = 1/2 S_r), so these
 *                      factors make the reference sphere integrate back to m_r R(v) exactly.
 * s(v_n) ramps the static resistance in (see below); elements outside the target (air) carry
 * nothing, so entry is a partial embedding.
 *
 * The alpha term jumps from 0 to alpha where v_n turns positive. The engine ramps it in,
 * s(u) = 3u^2 - 2u^3 for u = v_n / v_eps in [0, 1] and 1 beyond, which keeps the right-hand
 * side continuously differentiable in the velocities; events on every element's switching would
 * be thousands of events per step for a body of thousands of elements, and an adaptive
 * integrator facing the raw jump grinds to a halt. The results' sensitivity to v_eps is in
 * docs/validation.md (val_traj).
 *
 * Equations of motion: translation of the centre of mass in the target frame (Eq. 1-14, 2-1a);
 * Euler's equations I w' = M - w x I w in body axes with the full inertia tensor (Eq. 1-19,
 * 2-1b); orientation as a unit quaternion q (body -> target), q' = q (0, w) / 2 in place of the
 * direction cosines of Eq. 1-21 to 1-24: four states instead of nine, and the rotation built from
 * q / |q| is orthonormal to rounding whatever |q| drifts to; the drift of |q| is reported. A
 * fourteenth state integrates the power of the retarding forces, F . v + M . w, so that their
 * work is integrated independently of the kinetic energy.
 * Restrictions: dof 3 (Eq. 2-2) keeps the motion in the target x-y plane (F_z = 0, w along the
 * body z axis, which must be the target z axis, I_zz w_z' = M_z); dof 1 keeps the velocity along
 * the line of flight and the orientation fixed.
 */
#ifndef WT_TRAJ6D_H
#define WT_TRAJ6D_H

#include <stddef.h>

#include <wt/base.h>
#include "body.h"
#include "material.h"
#include "retard.h"
#include "target.h"
#include "traj.h"
#include "vec3.h"

typedef enum wt_area_law { WT_AREA_SEED, WT_AREA_SPHERE_CONSISTENT, WT_AREA_COUNT } wt_area_law;
/* "seed", "sphere_consistent" (NULL-terminated, indexable by wt_area_law). */
extern const char *const wt__area_law_names[];
/* The per-term factors (k_a, k_b, k_g) of the law. */
void wt__traj_area_factors(wt_area_law law, double k[3]);

/* How the force is computed. */
typedef enum wt_traj_force {
    WT_FORCE_SURFACE, /* the surface integral of Eq. 1-14, 1-15 over the elements */
    WT_FORCE_POINT,   /* the 1-D law of the whole body, -m R(|v|) v/|v|, R scaled with the body's mass
                       * and presented diameter (Table 1) for the material at its foremost point
                       * along v: the analytic 1-DOF law as an ODE (no moment) */
} wt_traj_force;

/* The rigid body as the engine sees it (all borrowed, body frame, SI). */
typedef struct wt_traj_rigid {
    double mass;                     /* kg */
    wt_vec3 com;                     /* centre of mass */
    double inertia[3][3];            /* about com, body axes, matrix form of Eq. 1-16 */
    const wt_surface_element *els;   /* surface quadrature */
    size_t n_els;
    const wt_vec3 *extra_points;     /* further surface points tested for first contact (key points) */
    size_t n_extra;
    double presented_diameter;       /* m: D of the point law */
    const wt_body *body;             /* optional: its support function gives the exact foremost
                                      * point along the line of flight for the first contact */
} wt_traj_rigid;

/* The rigid-body description of a body (els, key points and b itself borrowed). */
void wt__traj_rigid_of_body(const wt_body *b, wt_traj_rigid *out);

#define WT_TRAJ_DEFAULT_V_EPS 1.0     /* m/s */
#define WT_TRAJ_DEFAULT_AREA_LAW WT_AREA_SPHERE_CONSISTENT
#define WT_TRAJ_DEFAULT_ELEMENTS 2000  /* surface elements requested by a case */
#define WT_TRAJ_MAX_ELEMENTS 200000
#define WT_TRAJ_DEFAULT_RTOL 1e-8
#define WT_TRAJ_DEFAULT_MAX_TIME 1.0  /* s */

/* The embedded Runge-Kutta pair of the 6-DOF engine: Dormand-Prince 5(4) (the default: on the
 * tumbling wedge 10% fewer right-hand sides than RKF45 at the same tolerance and result), or
 * GSL's Runge-Kutta-Fehlberg 4(5), the engine's earlier pair. */
typedef enum wt_traj_stepper { WT_STEPPER_DOPRI5 = 0, WT_STEPPER_RKF45 = 1 } wt_traj_stepper;

typedef struct wt_traj_opts {
    int dof;                 /* 1, 3 or 6 */
    wt_traj_force force;
    wt_area_law area_law;
    wt_beta_scaling beta_scaling;
    double v_eps;            /* m/s, > 0: ramp of the static term */
    double rtol;             /* relative tolerance (absolute: rtol times the scale of each state) */
    double max_time;         /* s: a flight still going then is an error (WT_ENOCONV) */
    double stop_speed;       /* m/s: stop when |v| + |w| r_max falls below it */
    long samples;            /* uniform samples in time written to the record (>= 2) */
    int smooth_interfaces;   /* 1: an element cut by a material interface carries each side's law
                              * in proportion to the area of its disc on that side (see traj6d.c);
                              * 0: the material at the element's point alone */
    wt_traj_stepper stepper; /* the Runge-Kutta pair (not a case key: for benchmarks and checks) */
} wt_traj_opts;

/* Fills the documented defaults: dof 6, surface force, sphere-consistent law, viscosity scaling,
 * v_eps, rtol, max_time above, stop speed 0.1 m/s, 200 samples, smoothed interfaces. */
void wt__traj_opts_default(wt_traj_opts *o);

/* The launch: the body flies along direction (unit, target frame) through point, at speed,
 * oriented by wt__traj_initial_rotation(direction, yaw), spinning at spin (body axes, rad/s). */
typedef struct wt_traj_launch {
    wt_vec3 point, direction, spin;
    double speed, yaw;
} wt_traj_launch;

/* Counters of one solve. */
typedef struct wt_traj6d_stats {
    long steps, rejected, rhs_evals;
    double quat_drift;       /* max | |q| - 1 | over the accepted steps */
    double max_step;         /* s */
} wt_traj6d_stats;

/* Solves the flight: places the body on the line of flight with its first point of contact on the
 * target (t = 0 there), integrates to rest, exit or max_time, and fills out (which must be
 * initialised; its samples, summary and material crossings are replaced). Materials are scaled from
 * ref (its target material ref_target) to each material of tg. st may be NULL. pg may be NULL; when
 * given, the step and RHS counts are added to it and its cancel flag is polled every step.
 * Errors: WT_EINVAL (options, a 3-DOF launch out of the x-y plane, a body with no elements for the
 * surface law, a body that never meets the target), WT_ENOCONV (still moving at max_time),
 * WT_ESOLVER (the integrator failed), WT_ECANCELED, WT_ENOMEM; details in pg->err. */
wt_status wt__traj6d_solve(const wt_traj_rigid *body, const wt_target *tg, const wt_retard_ref *ref,
                          const wt_material *ref_target, const wt_traj_opts *o, const wt_traj_launch *l, wt_traj *out,
                          wt_traj6d_stats *st, wt_progress *pg);

/* The resultant retarding force (target frame, N) and moment about the centre of mass (body
 * axes, N m) of the surface law on body at centre-of-mass position x, velocity v (target frame),
 * angular velocity w (body axes) and orientation rot (body -> target); *embedded (may be NULL)
 * receives the number of elements inside target material. For independent checks of the
 * integrand. Errors: WT_EINVAL, WT_ENOMEM. */
wt_status wt__traj6d_resultant(const wt_traj_rigid *body, const wt_target *tg, const wt_retard_ref *ref,
                              const wt_material *ref_target, const wt_traj_opts *o, wt_vec3 x, wt_vec3 v, wt_vec3 w,
                              const double rot[3][3], wt_vec3 *force, wt_vec3 *moment, size_t *embedded,
                              wt_error *err);

#endif
