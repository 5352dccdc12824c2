/* strain.h - strains around the wound tract (seed section 2.3.4, Figures 44-55): axial,
 * circumferential and radial strains and the principal strains at the cavity wall and at
 * offsets into the tissue, their largest principal value over all time, and strains at points
 * given in the target frame (the seed's "more general API" for mapping strains into the
 * myocardium).
 *
 * Model: at each station the tissue around the cavity is the elastic annulus of Lame's
 * cavity-expansion problem (plane strain), its displacement u(R) = a R + b/R driven by the
 * wall radius history r(s, t) of the spring lattice (solver/tract/cavity.h): u(R_0) = r - R_0 with
 * R_0 the reference radius of the wall material, and at the outer radius either nothing (an
 * infinite medium, a = 0), a fixed boundary (u = 0) or a traction-free one (sigma_rr = 0,
 * which brings in the material's Poisson ratio). Strains are finite: the deformation gradient
 * in (r, theta, z) includes the axial gradient du/ds of the radial displacement (at a fixed
 * absolute time, from the neighbouring stations); coordinate strains are fibre stretches minus
 * one, principal strains the principal stretches (eigenvalues of C = F^T F) minus one.
 */
#ifndef WT_STRAIN_H
#define WT_STRAIN_H

#include <stddef.h>

#include <wt/base.h>

struct wt_tract;
struct wt_target;

typedef enum wt_strain_outer { WT_STRAIN_INFINITE, WT_STRAIN_FIXED, WT_STRAIN_FREE } wt_strain_outer;
/* "infinite", "fixed", "free" (NULL-terminated): the case's and the result's names. */
extern const char *const wt__strain_outer_names[];

#define WT_STRAIN_MAX_OFFSETS 64
#define WT_STRAIN_MAX_POINTS 100000

/* The "cavity.strain" case section. */
typedef struct wt_strain_spec {
    size_t n_offsets;
    double offsets[WT_STRAIN_MAX_OFFSETS]; /* m, >= 0: distance from the wall into the tissue (reference) */
    size_t n_points;
    double (*points)[3];                   /* m, target frame (malloc'd) */
    wt_strain_outer outer;
    double outer_factor;                   /* outer radius / R_0 for fixed and free (20) */
} wt_strain_spec;

/* The section is read by solver/input/tract_case.c (wt__strain_spec_parse). */
void wt__strain_spec_free(wt_strain_spec *s);

/* Rejects query points outside the target (WT_ERANGE, path "/cavity/strain/points/<i>"). */
wt_status wt__strain_check_points(const wt_strain_spec *s, const struct wt_target *tg, wt_error *err);

/* Strain state of the annulus at reference radius R (>= R0) for wall radius r_wall, with the
 * axial gradient dudz of the radial displacement: coordinate strains (radial, circumferential,
 * axial) and principal strains (principal radial, circumferential, axial: the eigenpairs of C
 * matched to the nearest axis). nu is used only for a free outer boundary (R_out). */
typedef struct wt_strain_state {
    double radial, circumferential, axial;
    double p_radial, p_circumferential, p_axial, p_max;
} wt_strain_state;
void wt__strain_displacement_coeffs(wt_strain_outer outer, double R0, double R_out, double nu, double r_wall,
                                   double *a, double *b);
void wt__strain_at(double a, double b, double R, double dudz, wt_strain_state *out);

/* Final radius (m) of the outermost material of station k whose largest principal strain over
 * all time reached eps_d (the station's permanent radius when even the wall stayed below it;
 * NaN for a station without a lattice). Monotone search on the reference radius. */
double wt__strain_damage_radius(const struct wt_tract *t, size_t k, double eps_d, wt_strain_outer outer,
                               double outer_factor);

/* The final strain state and the largest principal strain over all time of one material
 * radius at every station (valid[k] == 0 where station k has no lattice: no tissue there). */
typedef struct wt_strain_profile {
    wt_strain_state *final;  /* n states at the end of the motion */
    double *max_over_time;   /* n largest principal strains over all time */
    unsigned char *valid;    /* n flags */
} wt_strain_profile;

/* A strain query at a point of the target frame, at the nearest station of the tract. */
#define WT_STRAIN_NO_STATION ((size_t)-1)
typedef struct wt_strain_point {
    double position[3];      /* m, target frame */
    double s;                /* m: arc length of the point's projection on the centreline */
    size_t station;          /* nearest station; WT_STRAIN_NO_STATION without a tract */
    double distance;         /* m from the centreline, normal to the path */
    double reference_radius; /* m: reference radius of the material now at that distance (NaN when not valid) */
    double offset;           /* m: reference_radius - the wall's reference radius (NaN when not valid) */
    int inside_cavity, beyond_tract, valid; /* valid: in tissue, outside the cavity, beside the tract */
    wt_strain_state final;
    double max_over_time;
} wt_strain_point;

/* The strain stage's result (the "strain" section of the result document, written by
 * solver/output/tract_json.c). */
typedef struct wt_strain_out {
    wt_strain_outer outer;
    size_t n;                     /* stations */
    double *s;                    /* m: their arc lengths */
    wt_strain_profile wall;       /* at the cavity wall */
    size_t n_offsets;
    double *offsets;              /* m: distances from the wall (reference configuration) */
    wt_strain_profile *at_offset; /* n_offsets profiles */
    size_t n_points;
    wt_strain_point *points;      /* the case's query points */
} wt_strain_out;

/* Evaluates the strains of spec around the tract t. *out is new (free with wt__strain_out_free).
 * Errors: WT_ENOMEM; cancellation through pg. */
wt_status wt__strain_run(const wt_strain_spec *s, const struct wt_tract *t, wt_strain_out **out, wt_progress *pg);
void wt__strain_out_free(wt_strain_out *o);

#endif
