/* traj1d.h - 1-DOF penetration of a sphere through a stack of layers, solved in closed form
 * with the retardation law of each layer (seed Eq. 1-27, 1-28; layered targets re-scale the
 * coefficients at each crossing, section 1.3).
 */
#ifndef WT_TRAJ1D_H
#define WT_TRAJ1D_H

#include <stddef.h>

#include <wt/base.h>
#include "retard.h"
#include "traj.h"

typedef struct wt_traj1d_layer {
    wt_retard coef;     /* scaled to this projectile and layer */
    double thickness;   /* m along the path (INFINITY: semi-infinite) */
} wt_traj1d_layer;

typedef struct wt_traj1d_crossing {
    double x_in, x_out; /* m along the path */
    double v_in, v_out; /* m/s */
    double t_in, t_out; /* s */
} wt_traj1d_crossing;

typedef struct wt_traj1d {
    wt_outcome outcome;
    double depth;          /* m: largest displacement along the path */
    double exit_velocity;  /* m/s (0 unless perforated) */
    double time;           /* s: time of flight until stop or exit */
    size_t n_cross;        /* layers entered */
    wt_traj1d_crossing *cross;
    size_t n;              /* samples, uniform in time */
    double *t, *x, *v;
} wt_traj1d;

/* Solves entry at speed v0 through layers (n_layers >= 1). The flight ends when the speed
 * falls below stop_speed (needed for layers without static resistance, alpha = 0) or the
 * body leaves the last finite layer. n_samples >= 2 samples of (t, x, v) are produced (none
 * when n_samples is 0).
 * Outputs are allocated in out; free with wt__traj1d_clear(). */
wt_status wt__traj1d_solve(const wt_traj1d_layer *layers, size_t n_layers, double v0, double stop_speed,
                          long n_samples, wt_traj1d *out, wt_error *err);
void wt__traj1d_clear(wt_traj1d *t);

/* Where the closed-form flight runs: the line of flight (unit direction, entry point), the body's
 * mass (kg) and radius (m: its centre starts one radius behind the entry), the impact speed (m/s)
 * and the target (borrowed, for the material at each sample). */
typedef struct wt_traj1d_frame {
    wt_vec3 direction, entry;
    double mass, radius, speed;
    const wt_target *target;
} wt_traj1d_frame;

/* The closed-form solution t1 as a trajectory record tr (initialised by the caller): the summary
 * always, and with_samples: every sample of t1 (the centre on the line of flight, the body axis
 * along it). WT_ENOMEM. */
wt_status wt__traj1d_record(const wt_traj1d *t1, const wt_traj1d_frame *f, int with_samples, wt_traj *tr);

#endif
