/* waves.h - the stress-wave stage: the `waves` section of a case, load histories with exact
 * Duhamel integrals, the output type every wave model fills, and the dispatcher.
 *
 * Seed: section 2.3.2 and appendices E, F, G, J, K, L, M of seed/000_0bc9bc7656f00f63.txt.
 *
 * How a model plugs in (read this first if you write one):
 *
 *   1. The case parser (solver/input/waves_case.c) validates the whole section and hands every model the
 *      same resolved, SI struct wt_waves_spec below. Geometry, material, load, stations and
 *      the time grid are already checked; a model only checks what is specific to it and
 *      returns WT_EUNSUPPORTED (message via wt_error_set on wt_progress_error(pg)) for
 *      combinations it cannot do.
 *   2. The model allocates its result with wt__waves_out_create(spec, &out): that fills the
 *      time grid t[0..n_t-1] = i * duration / (samples - 1) and one zero-filled set of
 *      histories per station (u, w, sigma_rr, sigma_tt, sigma_zz, tau_rz). It writes into
 *      those arrays, adds further per-station series with wt__waves_out_add_series() (key
 *      ending in its SI unit: "u_dot_mps", "v_m", "p_pa", ...), stores its eigenfrequencies
 *      with wt__waves_out_set_frequencies(), and reports what else it knows in the typed
 *      members of wt_waves_out (modes, wave speeds, rings, peak fields); a new kind of
 *      report is a new member there and in solver/output/waves_json.c, never free JSON.
 *   3. Its entry point has the signature of wt_waves_model_fn and is called by wt__waves_run()
 *      (waves_run.c); solver/output/waves_json.c writes the `waves` section of the result.
 *      Entry points live each in their own file: waves_plane.c (plane_strain, plane_stress,
 *      pure_shear, radial segments), waves_axisym.c (axisymmetric), waves_circ.c
 *      (plane_strain with circumferential inhomogeneity), waves_acoustic.c (acoustic).
 *
 * Sign conventions (DESIGN.md): stress positive in tension; u radial displacement positive
 * outward, w axial; a positive pressure pushes the loaded (inner) surface outward, so at the
 * loaded surface sigma_rr = -p; a positive shear load pushes it toward +z, so tau_rz = -s
 * there (traction on a surface of outward normal -e_r). All quantities SI.
 *
 * Thread safety: no global state; a spec is read-only once parsed and may be shared.
 */
#ifndef WT_WAVES_H
#define WT_WAVES_H

#include <stddef.h>

#include <wt/base.h>

/* ---------------------------------------------------------------- the case section */

typedef enum wt_waves_model {
    WT_WAVES_PLANE_STRAIN, /* infinite hollow cylinder, eps_zz = 0 (appendices G, K-C, M) */
    WT_WAVES_PLANE_STRESS, /* sigma_zz = 0 (Eq. C10-C11) */
    WT_WAVES_PURE_SHEAR,   /* axial motion w(r, t) only (appendix K, Eq. D1-D7) */
    WT_WAVES_AXISYMMETRIC, /* finite hollow cylinder (section 2.3.2, appendices E, F, K, L) */
    WT_WAVES_ACOUSTIC,     /* acoustic disk (appendix J) */
    WT_WAVES_MODEL_COUNT
} wt_waves_model;
/* "plane_strain", ... indexable by wt_waves_model, NULL-terminated. */
extern const char *const wt__waves_model_names[];

typedef enum wt_waves_load_kind {
    WT_LOAD_PRESSURE,            /* amplitude in Pa: normal traction on the loaded surface */
    WT_LOAD_RADIAL_VELOCITY,     /* m/s: prescribed du/dt at the loaded surface */
    WT_LOAD_RADIAL_DISPLACEMENT, /* m: prescribed u */
    WT_LOAD_SHEAR,               /* Pa: axial traction on the loaded surface */
    WT_LOAD_AXIAL_VELOCITY,      /* m/s: prescribed dw/dt */
    WT_LOAD_AXIAL_DISPLACEMENT,  /* m: prescribed w */
    WT_LOAD_ACCELERATION,        /* m/s2: prescribed normal acceleration (acoustic disk) */
    WT_LOAD_KIND_COUNT
} wt_waves_load_kind;
extern const char *const wt__waves_load_kind_names[];

typedef enum wt_waves_outer {
    WT_OUTER_FREE,  /* traction-free outer surface (for the acoustic disk: the back face) */
    WT_OUTER_FIXED, /* displacement zero there */
    WT_OUTER_COUNT
} wt_waves_outer;
extern const char *const wt__waves_outer_names[];

/* How the trajectory coupling turns the body's cross-section A(zeta) at distance zeta behind its
 * tip into the radial displacement of the bore r_p (waves_axisym.c). */
typedef enum wt_waves_wall {
    WT_WALL_DISPLACED_VOLUME, /* u = A / (2 pi r_p): the tissue the body displaces crosses the bore
                                 (the linearized volume flux 2 pi r_p u is the body's A) */
    WT_WALL_NOSE_RADIUS,      /* u = sqrt(A / pi): the nose radius itself (seed appendix L) */
    WT_WALL_COUNT
} wt_waves_wall;
extern const char *const wt__waves_wall_names[];

typedef enum wt_waves_inhomogeneity {
    WT_INHOM_NONE,
    WT_INHOM_RADIAL,          /* stepwise annular segments (appendix M section 3) */
    WT_INHOM_CIRCUMFERENTIAL, /* E(theta) = E (1 + sum c_n cos n theta) (appendix M section 2) */
} wt_waves_inhomogeneity;

/* How a modal solver treats the standard linear solid (material.viscoelastic.method). */
typedef enum wt_sls_method {
    WT_SLS_EXACT,        /* "exact": each mode's third-order equation (correspondence principle) */
    WT_SLS_DAMPED,       /* "damped_modes": the seed's damped oscillators, Eq. (26)-(30), exact complex root */
    WT_SLS_DAMPED_EQ34,  /* "damped_modes_eq34": the same with the approximate root of Eq. (34) */
    WT_SLS_METHOD_COUNT
} wt_sls_method;
extern const char *const wt__sls_method_names[];

/* How the circumferential model is solved (inhomogeneity.circumferential.method). */
typedef enum wt_circ_method {
    WT_CIRC_FINITE_ELEMENTS, /* nine-node elements in (r, theta), explicit (fe2d.h): the default, the
                                faster at the validated accuracy (bench/RESULTS.md) */
    WT_CIRC_GALERKIN,        /* the seed's Galerkin expansion in homogeneous modes (circ.h) */
} wt_circ_method;
extern const char *const wt__circ_method_names[];

typedef struct wt_waves_material {
    double E;       /* Pa, Young's modulus; the relaxed modulus E_o of Eq. (31)-(33) when viscoelastic */
    double density; /* kg/m3 */
    double poisson; /* -1 < nu < 0.5 */
    /* Standard linear solid, Eq. (33): sigma (1 + tau_epsilon d/dt) = E_o (1 + tau_sigma d/dt) eps,
     * applied to the whole elastic tensor (nu fixed). viscoelastic == 0: elastic, taus 0. */
    int viscoelastic;
    double tau_sigma;   /* s, > tau_epsilon */
    double tau_epsilon; /* s, > 0 */
    wt_sls_method sls_method; /* default WT_SLS_EXACT */
} wt_waves_material;

/* One annulus of a radially segmented cylinder: from the previous segment's r_outer (r_inner
 * for the first) to r_outer. mat holds the segment's E, density, poisson (density and poisson
 * default to the section's material) and the section's viscoelastic parameters. */
typedef struct wt_waves_segment {
    double r_outer; /* m; the last equals wt_waves_spec.r_outer */
    wt_waves_material mat;
} wt_waves_segment;

/* One circumferential term of E(theta) = E (1 + sum c_n cos(n theta)). */
typedef struct wt_waves_cos_term {
    int n;    /* >= 1 */
    double c; /* dimensionless; the sum keeps E(theta) > 0 for all theta (checked) */
} wt_waves_cos_term;

/* A load history: factor(t) linear between the points (t[i], f[i]), zero before t[0] and after
 * t[n-1]. t is non-decreasing, t[0] >= 0; two equal consecutive times make a jump (the later
 * value holds at that instant); no three are equal. At t[n-1] itself the value is f[n-1]. */
typedef struct wt_waves_history {
    size_t n;  /* >= 1 */
    double *t; /* s, owned */
    double *f; /* dimensionless, owned */
} wt_waves_history;

typedef struct wt_waves_station {
    double r;     /* m, r_inner <= r <= r_outer (acoustic: 0 <= r <= r_outer) */
    double z;     /* m, 0 <= z <= length (0 for the plane models) */
    double theta; /* rad, default 0 */
} wt_waves_station;

#define WT_WAVES_MAX_STATIONS 64
#define WT_WAVES_MAX_HISTORY 4096
#define WT_WAVES_MAX_SEGMENTS 2000
#define WT_WAVES_MAX_COS_TERMS 32
#define WT_WAVES_MAX_SAMPLES 200000
#define WT_WAVES_MAX_MODES 8192
#define WT_WAVES_DEFAULT_SAMPLES 601
#define WT_WAVES_DEFAULT_TOLERANCE 1e-3
#define WT_WAVES_DEFAULT_THRESHOLD 14e5 /* Pa: 14 bar (seed section 2.1.2) */

/* The resolved `waves` section (DESIGN.md "Contract"). Every length in m, time in s, stress Pa.
 *
 * Geometry: r_inner is the loaded inner radius r_p (acoustic: the footprint radius), r_outer
 * the outer radius r_o (acoustic: the disk radius r_d). length is the cylinder length l
 * (acoustic: the disk thickness h), footprint [z_a, z_b] the loaded part of the inner surface
 * measured from one end; both NaN when not given (required for axisymmetric).
 * modes[0] axial, modes[1] radial: caps on the expansion; 0 means "grow until the histories
 * change by less than tolerance" (relative to their peak). */
typedef struct wt_waves_spec {
    wt_waves_model model;
    double r_inner, r_outer;
    double length;       /* m or NaN */
    double footprint[2]; /* m or NaN */
    wt_waves_outer outer;
    wt_waves_material material;
    struct {
        wt_waves_load_kind kind;
        double amplitude; /* SI unit of the kind (Pa, m/s, m, m/s2) */
        wt_waves_history history;
        /* s > 0, or NaN / 0 for none: for a prescribed radial motion of the plane_strain model,
         * the instant after which the bore is released (sigma_rr = 0): the mixed conditions of
         * appendix C, solved by waves_mixed.c. */
        double release;
        /* m/s; axisymmetric only: > 0 makes the load time-delayed (appendix L, Eq. 11): the
         * part of the footprint at z is loaded from t = z / speed on, as factor(t - z / speed),
         * a prescribed-motion ring being traction free before; 0 (default): not moving. */
        double speed;
    } load;
    size_t n_stations;
    wt_waves_station *stations; /* owned */
    double duration;            /* s, > 0 */
    long samples;               /* number of output times, >= 2 */
    long modes[2];              /* axial, radial; >= 0 */
    long rings;                 /* axisymmetric: ring segments of the footprint (Eq. 2-20) for a
                                   prescribed motion or a moving load; default 8 */
    int ring_centre;            /* axisymmetric prescribed motion: 1 matches it at the ring centres
                                   (the seed's Eq. 2-26), 0 (default) on ring averages (stable) */
    /* axisymmetric, "source": "trajectory" (issue 6 item 6): the wall motion comes from the
     * projectile's trajectory and nose (no footprint, no load in the section); the tract runs
     * along the axis from z = entry (m, default 0). track is not parsed: wt_run sets it on a
     * copy of the spec before solving (waves_axisym.c). */
    int from_trajectory;
    double entry;
    wt_waves_wall wall_motion; /* default WT_WALL_DISPLACED_VOLUME */
    const struct wt_axisym_track *track;
    double tolerance;           /* relative, in (0, 0.5) */
    double pressure_threshold;  /* Pa, for the volume above threshold */
    double viscosity;           /* Pa s, acoustic model only: eta of Eq. (A8)-(A12), nu~ = eta/(2 rho); 0 none */
    wt_waves_inhomogeneity inhomogeneity;
    size_t n_segments;
    wt_waves_segment *segments; /* owned; WT_INHOM_RADIAL only */
    size_t n_cos;
    wt_waves_cos_term *cos_terms; /* owned; WT_INHOM_CIRCUMFERENTIAL only */
    wt_circ_method circ_method;   /* WT_INHOM_CIRCUMFERENTIAL only */
} wt_waves_spec;

/* The section is read by solver/input/waves_case.c (wt__waves_spec_parse, waves_case.h). */
void wt__waves_spec_free(wt_waves_spec *s);

/* Wave speeds of a material (Table I of appendix K): dilatational c_d = sqrt((lambda + 2 mu) / rho)
 * and shear c_s = sqrt(mu / rho), m/s. */
double wt__waves_cd(const wt_waves_material *m);
double wt__waves_cs(const wt_waves_material *m);

/* ---------------------------------------------------------------- load histories */

/* factor(t) as defined for wt_waves_history (right-continuous at a jump, left at t[n-1]). */
double wt__waves_history_eval(const wt_waves_history *h, double t);
/* The one-sided limits of factor at t: side < 0 from the left (0 at t <= t[0]), side > 0 from
 * the right (0 at t >= t[n-1]), side 0 the value itself (wt__waves_history_eval). They differ at
 * the jumps only, where an exact integrator splits its step. */
double wt__waves_history_limit(const wt_waves_history *h, double t, int side);
/* d factor / dt at t: the slope of the piece holding t (0 outside [t[0], t[n-1]]). */
double wt__waves_history_slope(const wt_waves_history *h, double t);
/* The k-fold integral from 0 to t of factor, k = 0..3 (k = 0 is the value), exact: units s^k. */
double wt__waves_history_integral(const wt_waves_history *h, int k, double t);

/* Exact one-step propagator of the damped oscillator
 *     y'' + 2 zeta omega y' + omega^2 y = q(t),     omega >= 0, zeta >= 0,
 * over a step of length h during which q goes linearly from qa to qb (the piecewise-linear
 * Duhamel integral, appendix M Eq. 23b, Eq. 30 of appendix K for the damped case; zeta >= 1
 * is the critically or over-damped viscous mode of appendix J Eq. A12):
 *     (y, y')(t + h) = A (y, y')(t) + B (qa, qb).
 * Exact for any h (no stability limit); omega = 0 (a rigid-body mode) and omega h -> 0 are
 * handled without cancellation. Build once per (omega, zeta, h) and reuse. */
typedef struct wt_osc_step {
    double h, omega, zeta;
    double a11, a12, a21, a22; /* A */
    double b1a, b1b, b2a, b2b; /* B: y gets b1a qa + b1b qb, y' gets b2a qa + b2b qb */
} wt_osc_step;
void wt__osc_step_init(wt_osc_step *s, double omega, double zeta, double h);
static inline void wt_osc_step_apply(const wt_osc_step *s, double qa, double qb, double *y, double *yd)
{
    double y0 = *y, v0 = *yd;
    *y = s->a11 * y0 + s->a12 * v0 + s->b1a * qa + s->b1b * qb;
    *yd = s->a21 * y0 + s->a22 * v0 + s->b2a * qa + s->b2b * qb;
}

/* Response of the same oscillator to q(t) = factor(t) of history h, at rest before t = 0, at
 * the n_t times ts (non-decreasing; times before h->t[0] give 0). Writes y and its first three
 * time derivatives at each time (any output may be NULL); y'' = q - 2 zeta omega y' - omega^2 y
 * and y''' = q' - 2 zeta omega y'' - omega^2 y' with q, q' as wt__waves_history_eval/_slope.
 * So the response to q' is y' and to q'' is y'': the modal amplitude of a static-dynamic
 * superposition (appendix G Eq. C9) driven by a piecewise-linear f_p is exact at every time,
 * independent of the sampling. Cost O(n + n_t) with one step propagator per distinct step.
 * Errors: WT_EINVAL for a negative or non-finite omega or zeta, decreasing ts. */
wt_status wt__osc_response(const wt_waves_history *h, double omega, double zeta, const double *ts,
                          size_t n_t, double *y, double *yd, double *ydd, double *yddd);

/* The same with q(ts[k]) and q'(ts[k]) given in qs and qds (n_t values each, as returned by
 * wt__waves_history_eval and _slope; either may be NULL), for many oscillators driven by the
 * same history at the same times. */
wt_status wt__osc_response_q(const wt_waves_history *h, double omega, double zeta, const double *ts, size_t n_t,
                            const double *qs, const double *qds, double *y, double *yd, double *ydd, double *yddd);

/* Exact one-step propagator of the first-order lag z' = lambda z + q(t) (lambda in 1/s, any
 * finite value; negative: a relaxation, the real roots of the standard linear solid) over a
 * step of length h during which q goes linearly from qa to qb:
 *     z(t + h) = E z(t) + p1 qa + (p2 / h) (qb - qa),
 * E = e^(lambda h), p1 = int_0^h e^(lambda v) dv, p2 = int_0^h e^(lambda (h - u)) u du (series
 * for |lambda h| < 0.1). Build once per (lambda, h) and reuse. */
typedef struct wt_lag_step {
    double h, lambda;
    double E, p1, p2;
} wt_lag_step;
void wt__lag_step_init(wt_lag_step *s, double lambda, double h);
static inline void wt_lag_step_apply(const wt_lag_step *s, double qa, double qb, double *z)
{
    *z = s->E * *z + qa * s->p1 + (qb - qa) * s->p2 / s->h;
}

/* Response of the first-order lag z' = lambda z + q(t), q = factor(t) of history h, at rest
 * before t = 0, at the n_t times ts (non-decreasing): z(t) = int_0^t e^(lambda (t - s)) q(s) ds,
 * exact for the piecewise-linear q (series for |lambda h| < 0.1). lambda in 1/s, any finite
 * value (negative: a relaxation). Errors: WT_EINVAL for a non-finite lambda, decreasing ts. */
wt_status wt__lag_response(const wt_waves_history *h, double lambda, const double *ts, size_t n_t, double *z);

/* ---------------------------------------------------------------- standard linear solid */

/* Standard linear solid (appendix K Eq. 33): the complex eigenfrequency omega_R + i omega_I
 * (decay for omega_I > 0, time factor exp(i omega t)) of a mode whose elastic frequency with
 * the relaxed modulus is omega_o, i.e. the root of omega^2 = omega_o^2 beta(omega) with
 * beta = (1 + i omega tau_sigma) / (1 + i omega tau_epsilon), by Newton from omega_o beta^1/2.
 * WT_ENOCONV if Newton fails. seed_approx: Eq. (34) instead (two fixed-point steps). */
wt_status wt__sls_omega(double omega_o, double tau_sigma, double tau_epsilon, int seed_approx, double *omega_r,
                       double *omega_i);

/* Partial fractions of one mode of the standard linear solid (waves_sls.c): with w2 the mode's
 * relaxed omega_o^2, its complex root omega_R + i omega_I = (wr, wi) and real root s3, the
 * transfer function s^p (1 + te s)^m (1 + ts s)^n / (C(s) (1 + ts s)^d4) (C(s) = te s^3 + s^2 +
 * w2 ts s + w2, d4 0 or 1) is c0 + its poles' terms, so that its response to a forcing g is
 *     c0 g + p1 (y' + wi y) - p2 y + r3 z3 + r4 z4,
 * y the response of y'' + 2 wi y' + (wr^2 + wi^2) y = g, z3 and z4 those of the lags z' = s3 z + g
 * and z' = -z / ts + g. */
typedef struct wt_sls_pf {
    double c0, p1, p2, r3, r4;
} wt_sls_pf;
wt_sls_pf wt__sls_fractions(double w2, double te, double ts, double wr, double wi, double s3, int p, int m, int n, int d4);

/* One mode of material m loaded by surface tractions, its modal force g(t) (rad/s^2 per unit
 * coordinate): the displacement coordinate a = c0 g + cy y + cyd y' + c3 z3 + c4 z4 (multiplying
 * the elastic mode shape) and the stress coordinate b = d0 g + dy y + dyd y' + d3 z3 (multiplying
 * the elastic mode's stresses), with y'' + 2 zeta omega y' + omega^2 y = g, z3' = s3 z3 + g,
 * z4' = -z4 / tau_sigma + g, all at rest at t = 0. The static part that goes with it is the
 * elastic static field times the traction P for the stresses, and for the displacements times P
 * (elastic, damped modes) or the creep h = beta^-1 P = (te/ts) P + ((ts - te)/ts^2) z4[P]
 * (exact). Elastic (m->viscoelastic 0): omega = omega_o, zeta 0, a = b = y - g / omega_o^2.
 * Damped modes (Eq. 28-30): the oscillator of the complex root, a = b = -y'' / omega_o^2.
 * Exact: the third-order modal equation above; s3 < 0 is the relaxation root (c3, c4, d3 are 0
 * otherwise). omega_o > 0 in rad/s. Errors: WT_EINVAL (omega_o or the taus), WT_ENOCONV (no
 * complex root), WT_EUNSUPPORTED (an over-damped pair), WT_ESOLVER (a multiple real root). */
typedef struct wt_sls_mode {
    double omega, zeta, s3;
    double c0, cy, cyd, c3, c4;
    double d0, dy, dyd, d3;
} wt_sls_mode;
wt_status wt__sls_traction_mode(double omega_o, const wt_waves_material *m, wt_sls_mode *out);

/* ---------------------------------------------------------------- results */

#define WT_WAVES_MAX_EXTRA 8
#define WT_WAVES_KEY_MAX 32

typedef struct wt_waves_series {
    char key[WT_WAVES_KEY_MAX]; /* JSON key, ending in its SI unit */
    double *v;                  /* n_t values, owned */
} wt_waves_series;

typedef struct wt_waves_station_out {
    double r, z, theta; /* m, m, rad (copied from the spec) */
    /* n_t values each, owned, zero-filled by wt__waves_out_create. */
    double *u, *w, *sigma_rr, *sigma_tt, *sigma_zz, *tau_rz;
    size_t n_extra;
    wt_waves_series extra[WT_WAVES_MAX_EXTRA];
} wt_waves_station_out;

/* What a model reports about its modal basis (the section's "modes"); a member is written
 * only when the model sets it (counts >= 0, flags >= 0, numbers finite), in the order below. */
typedef struct wt_waves_modes {
    int present;
    const char *method;         /* static string; NULL: not reported */
    long harmonics, axial, radial, static_terms; /* -1: not reported */
    long sector_elements, radial_elements, time_steps; /* finite-element methods; -1: not reported */
    double sector;              /* rad: the symmetry sector meshed (NaN: not reported) */
    int converged;              /* -1: not reported, else 0 / 1 */
    double tolerance;           /* relative tolerance of the convergence test */
    double travel_time;         /* s: wall-to-outer-radius travel time */
    double collocation_step;    /* s */
    int change_reported;        /* "change": the last refinement's relative change (null when NaN) */
    double change;
    double relative_change;     /* "relative_change": the same, written only when finite */
    size_t n_damping;
    double *damping_ratios;     /* owned, n_damping (viscoelastic models) */
} wt_waves_modes;

/* The loaded rings of the axisymmetric model ("rings"). */
typedef struct wt_waves_rings {
    size_t n, n_t;
    double *z1, *z2;            /* m: axial extent of each ring, owned */
    double *load;               /* n x n_t: wall pressure (radial problem) or shear (axial), Pa, owned */
    double *drive;              /* n x n_t: the prescribed wall displacement, m; NULL unless driven by it */
    int axial;                  /* the axial (shear) problem: keys shear_pa, w_centre_m */
} wt_waves_rings;

/* The axisymmetric model's map of the peak pressure ("peak_pressure"). */
typedef struct wt_waves_peak_map {
    size_t n_r;
    double *r, *peak_pressure;  /* m, Pa: largest pressure over time and z at each radius, owned */
    double threshold;           /* Pa */
    double volume_above, volume;/* m3: above the threshold, of the map */
    double falloff_exponent;    /* of the peak over r_inner .. 4 r_inner (NaN: not enough points) */
    int grid_nr, grid_nz;
} wt_waves_peak_map;

/* The plane models' radial profile of the peak stresses ("peak", "area_above_threshold_m2"). */
typedef struct wt_waves_peak_profile {
    size_t n;
    double *r, *pressure, *stress; /* m, Pa, Pa (tau_rz for pure shear, else sigma_rr), owned */
    int shear;
    double area_above_threshold;   /* m2 */
} wt_waves_peak_profile;

/* How a trajectory drove the wall (the section's "trajectory", wt__waves_run_trajectory). */
typedef struct wt_waves_drive {
    const char *body, *wall_motion; /* static names */
    double nose_radius, profile_length, max_wall_displacement, entry, depth_at_end; /* m */
    long samples;
} wt_waves_drive;

typedef struct wt_waves_out {
    size_t n_t;
    double *t; /* s, owned */
    size_t n_freq;
    double *frequencies_hz; /* owned, may be NULL when n_freq == 0 */
    size_t n_stations;
    wt_waves_station_out *stations; /* owned */
    /* What the model says about its solution (each absent unless the model fills it). */
    wt_waves_modes modes;
    size_t n_wave_speed;
    double *wave_speed;                  /* m/s per radial segment, owned */
    wt_waves_rings *rings;               /* owned */
    wt_waves_peak_map *peak_map;         /* owned */
    wt_waves_peak_profile *peak_profile; /* owned */
    wt_waves_drive *drive;               /* owned */
} wt_waves_out;

/* A result for spec s: time grid, stations, zeroed histories, no model information. WT_ENOMEM. */
wt_status wt__waves_out_create(const wt_waves_spec *s, wt_waves_out **out);
void wt__waves_out_free(wt_waves_out *o);
/* Adds a zero-filled series named key (< WT_WAVES_KEY_MAX bytes, not one of the standard
 * keys) to station i and returns its array in *v (owned by o). WT_EINVAL for a bad index or
 * key, WT_ETOOBIG past WT_WAVES_MAX_EXTRA, WT_ENOMEM. */
wt_status wt__waves_out_add_series(wt_waves_out *o, size_t i, const char *key, double **v);
/* Copies n frequencies (Hz). WT_ENOMEM. */
wt_status wt__waves_out_set_frequencies(wt_waves_out *o, const double *hz, size_t n);
/* Marks the modes as reported with every member unset (counts -1, numbers NaN). */
void wt__waves_modes_init(wt_waves_modes *m);
/* A copy of x[0..n) (NULL on allocation failure; a 1-element buffer for n == 0). */
double *wt__waves_copy(const double *x, size_t n);
/* The `waves` section is written from a wt_waves_out by solver/output/waves_json.c. */

/* ---------------------------------------------------------------- running */

/* A model's entry point: solves s, on success *out is a new result. Errors go to
 * wt_progress_error(pg) (pg may be NULL); WT_EUNSUPPORTED for what the model cannot do,
 * WT_ECANCELED when the cancel flag is raised (poll wt_progress_check in long loops). */
typedef wt_status (*wt_waves_model_fn)(const wt_waves_spec *s, wt_progress *pg, wt_waves_out **out);

wt_status wt__waves_plane_run(const wt_waves_spec *s, wt_progress *pg, wt_waves_out **out);    /* waves_plane.c */
wt_status wt__waves_axisym_run(const wt_waves_spec *s, wt_progress *pg, wt_waves_out **out);   /* waves_axisym.c */
wt_status wt__waves_circ_run(const wt_waves_spec *s, wt_progress *pg, wt_waves_out **out);     /* waves_circ.c */
wt_status wt__waves_acoustic_run(const wt_waves_spec *s, wt_progress *pg, wt_waves_out **out); /* waves_acoustic.c */
wt_status wt__waves_mixed_run(const wt_waves_spec *s, wt_progress *pg, wt_waves_out **out); /* waves_mixed.c */

/* The entry point that solves s (by model and inhomogeneity), NULL when none applies. */
wt_waves_model_fn wt__waves_model_for(const wt_waves_spec *s);

/* Solves s; on success *out is the new result (free with wt__waves_out_free). Reports progress
 * through pg (stage "waves"). Errors as the model's; *out is NULL. */
wt_status wt__waves_run(const wt_waves_spec *s, wt_progress *pg, wt_waves_out **out);

/* The same for a spec with from_trajectory: the prescribed wall motion is built from the
 * trajectory record tr (tip depth along the line of flight against time) and the body's nose
 * profile (sphere: its front hemisphere; cylinder, disc: the flat face and the length), then
 * solved by the axisymmetric model (waves_axisym.c). tr and body are borrowed. Errors as
 * wt__waves_run, WT_EUNSUPPORTED for a body shape without a nose profile. */
struct wt_traj;
struct wt_body;
wt_status wt__waves_run_trajectory(const wt_waves_spec *s, const struct wt_traj *tr, const struct wt_body *body,
                                  wt_progress *pg, wt_waves_out **out);

#endif
