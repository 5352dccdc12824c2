/* traj.h - the trajectory record shared by every trajectory model (1-DOF closed form, 3-DOF
 * planar, 6-DOF rigid body) and read by the later stages (cavity, strain, waves).
 *
 * Frames: the target (Newtonian) frame of the case; body axes as in body.h. rot is the
 * transformation T of seed Eq. (1-22) transposed: column j holds body axis j (i, j, k of
 * Eq. 1-20) in target components, so x_target = rot x_body (Eq. 1-23).
 */
#ifndef WT_TRAJ_H
#define WT_TRAJ_H

#include <stddef.h>

#include <wt/base.h>
#include "body.h"
#include "target.h"
#include "vec3.h"

/* Append-only. ricochet: the body left the target through the side it entered (rigid-body models). */
typedef enum wt_outcome {
    WT_OUTCOME_STOPPED,
    WT_OUTCOME_PERFORATED,
    WT_OUTCOME_NO_PENETRATION,
    WT_OUTCOME_RICOCHET
} wt_outcome;
extern const char *const wt__outcome_names[];

typedef struct wt_traj_sample {
    double t;          /* s since first contact */
    wt_vec3 x;         /* centre of mass, target frame, m */
    wt_vec3 v;         /* its velocity, target frame, m/s */
    wt_vec3 omega;     /* angular velocity, body axes, rad/s */
    double rot[3][3];  /* body-to-target rotation (columns: body axes in the target frame) */
    double yaw;        /* angle between the body x axis and the current velocity, rad (it swings
                        * as the body comes to rest; see wt__traj_sample_yaw_flight) */
    wt_vec3 force;     /* resultant retarding force, target frame, N */
    wt_vec3 moment;    /* its moment about the centre of mass, body axes, N m */
    double work;       /* work of the retarding forces since first contact, J (<= 0) */
    int material;      /* target material index at the centre of mass (-1: air) */
} wt_traj_sample;

/* A material crossing of the centre of mass (depth along the initial line of flight). */
typedef struct wt_traj_crossing {
    int material;              /* target material index (-1: air) */
    double t_in, t_out;        /* s */
    double depth_in, depth_out; /* m */
    double v_in, v_out;        /* speed, m/s */
} wt_traj_crossing;

typedef struct wt_traj {
    size_t n, cap;
    wt_traj_sample *s;
    /* Material segments of the centre of mass in order (models that track them; else 0). */
    size_t n_cross, cap_cross;
    wt_traj_crossing *cross;
    /* Key points of the body (body frame, borrowed; 0 when none) and its centre of mass there:
     * written to the JSON as one target-frame series per point. */
    const wt_vec3 *key_points;
    size_t n_key_points;
    wt_vec3 body_com;
    /* Integrator counters (0 for the closed form). */
    long ode_steps, rhs_evals;
    double orientation_drift;  /* max | |q| - 1 | of the orientation quaternion */
    /* Summary (filled by the model). */
    const char *model;         /* "1dof", "3dof", "6dof" (static string) */
    wt_outcome outcome;
    double depth;              /* largest displacement of the centre of mass along direction, m */
    double exit_velocity;      /* m/s, 0 unless perforated */
    double time;               /* s, time of flight to rest or exit */
    double lateral_deviation;  /* distance of the final centre of mass from the line of flight, m */
    double max_yaw;            /* rad */
    wt_vec3 entry_point;       /* first contact, target frame */
    wt_vec3 direction;         /* initial line of flight (unit) */
    wt_vec3 start;             /* centre of mass at first contact */
    double max_depth_time;     /* s: when the depth was reached */
    double kinetic_energy_lost; /* J (translation + rotation) */
} wt_traj;

void wt__traj_init(wt_traj *tr);
void wt__traj_clear(wt_traj *tr);
/* Appends a sample (copied). WT_ENOMEM on allocation failure. */
wt_status wt__traj_push(wt_traj *tr, const wt_traj_sample *s);
/* Appends a crossing (copied). WT_ENOMEM on allocation failure. */
wt_status wt__traj_push_crossing(wt_traj *tr, const wt_traj_crossing *c);
/* Sets the sample's yaw from its rotation and velocity. */
void wt__traj_sample_set_yaw(wt_traj_sample *s);
/* The angle between the body x axis and the initial line of flight direction (unit), rad: the
 * rotation of the body since entry (the seed's "rotation vs depth"), well defined at rest. */
double wt__traj_sample_yaw_flight(const wt_traj_sample *s, wt_vec3 direction);

/* Its JSON form: solver/output/traj_json.h. */

/* Initial orientation (DESIGN.md): at zero yaw body x is the line of flight d (unit), body y
 * the part of the target +y axis normal to d (target +z when d is along y), body z = x X y;
 * yaw then turns the body about its z axis, +x toward +y. */
void wt__traj_initial_rotation(wt_vec3 d, double yaw, double rot[3][3]);

#endif
