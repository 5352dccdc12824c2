/* cavity.h - the wound tract: the initial cavity swept by the body along its trajectory (seed
 * section 2.2.4, Figures 31 and 32), the lateral wall velocity (section 2.3.1, Figure 42) and
 * the temporary and permanent cavities from the spring lattice at stations along the path
 * (section 2.3.1, Figures 40, 41 and 43; solver/tract/lattice.h).
 *
 * The tract is a sequence of stations at equal arc length s along the path of the centre of
 * mass inside the target, from the entry surface to the foremost point of the body where it
 * stopped (or to the exit surface). Each station has a frame (tangent T, normal N, binormal
 * B = T x N; N starts as the part of the target y axis normal to the path and is carried along
 * by parallel transport, so that for motion in the x-y plane N is the seed's y direction) and
 * the cross-section of the swept volume in the plane normal to the path. All lengths in m.
 */
#ifndef WT_CAVITY_H
#define WT_CAVITY_H

#include <stddef.h>

#include <wt/base.h>
#include "body.h"
#include "target.h"
#include "traj.h"
#include "vec3.h"

struct wt_strain_spec;

typedef enum wt_lateral_method { WT_LATERAL_AUTO, WT_LATERAL_GEOMETRIC, WT_LATERAL_FRACTION } wt_lateral_method;
typedef enum wt_envelope_mode { WT_ENVELOPE_SURFACE, WT_ENVELOPE_KEY_POINTS } wt_envelope_mode;
/* Case and result names of the enums ("auto", "geometric", "fraction"; "surface", "key_points"),
 * NULL-terminated. */
extern const char *const wt__lateral_method_names[];
extern const char *const wt__envelope_mode_names[];

/* The "cavity" case section (defaults in schema/case.schema.json and solver/input/tract_case.c). */
typedef struct wt_cavity_spec {
    long stations;             /* stations along the tract, >= 2 (50) */
    wt_envelope_mode envelope; /* surface points projected on the normal plane (3-D) or key points (2-D) */
    long surface_points;       /* surface quadrature points of the body used for the envelope (2000) */
    long angular_bins;         /* bins of the cross-section around the path (32) */
    wt_lateral_method lateral; /* auto: fraction for a sphere, geometric otherwise */
    double lateral_fraction;   /* v_L / cutting speed for the fraction method (0.10, seed 2.3.1) */
    /* lattice */
    long masses;               /* per chain (24) */
    double outer_factor;       /* lattice outer radius / initial cavity radius (20) */
    double residual_fraction;  /* phi (0.10) */
    double loss_factor;        /* tan delta of the Kelvin-Voigt dashpots at the frequency c_s / r_0 (0.10) */
    double viscosity;          /* Pa s; NaN: from loss_factor */
    double modulus, poisson, failure_strain, density; /* overrides of the local material (NaN: material) */
    double rtol;               /* integrator tolerance (1e-8) */
    double decay;              /* kinetic energy fraction that ends the integration (1e-4) */
    double max_time;           /* s; NaN: 200 (R_out - R_0) / c_s per station */
    long history_samples;      /* samples of r(s, t) in the result (64) */
    struct wt_strain_spec *strain; /* "strain" subsection (solver/tract/strain.h), never NULL after parsing */
} wt_cavity_spec;

/* The section is read by solver/input/tract_case.c (wt__cavity_spec_parse). */
void wt__cavity_spec_free(wt_cavity_spec *s);

typedef struct wt_tract_station {
    double s;              /* arc length from the entry, m */
    wt_vec3 c, T, N, B;    /* centreline point and frame, target frame */
    int material;          /* target material index (-1: none) */
    double t_pass;         /* s: time the centre of mass crosses the station (last crossing beyond it) */
    double v_cut;          /* m/s: cutting speed there */
    double v_lat;          /* m/s: lateral wall velocity given to the lattice */
    double v_lat_geometric;/* m/s: the geometric estimate (v_n sin theta, frontal-flux weighted) */
    double r_initial;      /* m: area-equivalent radius of the swept cross-section */
    double upper, lower;   /* m: extent of the swept cross-section along +N and -N (seed's traces) */
    double *section;       /* angular_bins radii of the swept cross-section (bin b centred at
                              -pi + (b + 1/2) 2 pi / bins from N toward B) */
    int lattice;           /* the lattice was run at this station */
    double E, nu, e_f, rho;/* lattice material (Pa, -, -, kg/m3) */
    double R_ref;          /* m: reference radius of the wall material */
    double r_perm, r_tmax, t_tmax; /* m, m, s after passage */
    double r_damage;       /* m: final radius of the outermost torn ring (r_perm if none): how far
                            * into the tissue the hoops tore (lattice.h), not a cavity radius, so
                            * above r_tmax where the failure strain is small against r_tmax / r_0 */
    double r_outer;        /* m: lattice outer radius */
    double e_input, energy_error, t_end;
    int decayed;
    double *hist;          /* r(s, t_pass + tau_j) on the tract's tau grid, m (r_perm once at rest) */
} wt_tract_station;

typedef struct wt_tract {
    size_t n;
    wt_tract_station *st;
    size_t bins;           /* angular bins */
    size_t n_hist;         /* tau grid (time since the passage): uniform over the first pulsations
                              (ten times the latest time of largest cavity), the last sample at the end
                              of the slowest station's motion (the permanent state) */
    double *tau;
    double length;         /* m */
    wt_vec3 entry, exit;   /* tract axis at the entry surface and at its end (exit surface if perforated) */
    int perforated;
    wt_lateral_method lateral; /* resolved */
    wt_envelope_mode envelope;
    long masses, steps, events;
    double max_energy_error;
} wt_tract;

/* Builds the tract from a trajectory record tr (>= 2 samples), the body and the target.
 * *out is new (free with wt__tract_free). Errors: WT_EINVAL (trajectory too short or never in
 * the target), WT_ENOMEM, lattice errors; cancellation through pg. */
wt_status wt__cavity_run(const wt_cavity_spec *spec, const wt_traj *tr, const wt_body *body, const wt_target *tg,
                        wt_tract **out, wt_progress *pg);
void wt__tract_free(wt_tract *t);

#endif
