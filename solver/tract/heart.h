/* heart.h - bleeding through a wound tract in the beating left ventricle (seed conclusions,
 * section 4: "for small diameter wounds, the tract periodically opens and closes permitting and
 * obscuring blood loss from the wound. Failure to include this effect results in gross
 * overestimation of blood loss").
 *
 * Where the tract crosses the myocardium between the ventricular cavity and the outside, its
 * aperture a(s, t) follows from the permanent radius, the pressure of the blood in the tract,
 * the compliance of the wall and its systolic compression (heart.c gives the model); the
 * tract conducts blood as Poiseuille segments in series (frusta between nodes), closed where
 * a <= 0, and the bleed flow into the pericardium Q(t) is solved over N beats of a
 * left-ventricular pressure waveform, with the always-open tract (rigid, radius r_permanent)
 * for comparison. SI units: Pa, m, s, m3/s.
 */
#ifndef WT_HEART_H
#define WT_HEART_H

#include <stddef.h>

#include <wt/base.h>
#include "material.h"

struct wt_tract;
struct wt_target;

#define WT_HEART_MAX_SAMPLES 10000

typedef struct wt_heart_spec {
    long beats;              /* 5 */
    long steps_per_beat;     /* 400 */
    double period;           /* s (60 / heart rate, or the last pressure sample) */
    int default_waveform;    /* the built-in cycle scaled to period */
    size_t n_p;              /* pressure samples of one cycle: t (s, 0 .. period), P (Pa) */
    double p_t[WT_HEART_MAX_SAMPLES], p_v[WT_HEART_MAX_SAMPLES];
    size_t n_e;              /* activation samples (0: the default); e in [0, 1] */
    double e_t[WT_HEART_MAX_SAMPLES], e_v[WT_HEART_MAX_SAMPLES];
    double pericardial_pressure; /* Pa (0) */
    double strain_circumferential, strain_longitudinal; /* peak systolic shortening (-0.233, -0.197) */
    double intramyocardial;  /* intramyocardial pressure at the endocardium / LV pressure (1) */
    double damage_strain;    /* tissue strained beyond it (largest principal, any time) no longer contracts (0.2) */
    double shear_modulus;    /* Pa; NaN: the wall material's */
    double blood_viscosity;  /* Pa s; NaN: the library's blood */
    double blood_density;    /* kg/m3; NaN: the library's blood */
    double entrance_loss, exit_loss; /* minor-loss coefficients of the tract's ends (0.5, 1.0) */
    char wall_material[WT_MATERIAL_NAME_MAX];   /* "myocardium" */
    char cavity_material[WT_MATERIAL_NAME_MAX]; /* "blood" */
    char compartment[32];    /* BioGears HemorrhageData Compartment, one with a bleed path ("Myocardium") */
    double export_interval;  /* s: interval of the physiology-engine actions (default 0.01 s, rounded to engine steps) */
    double engine_time_step; /* s: the engines' step (Pulse and BioGears: 0.02 s) */
    char pulse_compartment[32];   /* Pulse Hemorrhage compartment ("Aorta") */
    char pulse_patient_file[64];  /* Pulse PatientConfiguration PatientFile ("StandardMale.json") */
    char biogears_patient_file[64]; /* BioGears InitialParameters PatientFile ("StandardMale.xml") */
} wt_heart_spec;

/* The "heart" case section is read by solver/input/tract_case.c (wt__heart_spec_parse). */
void wt__heart_spec_free(wt_heart_spec *s);
/* Fills h's pressure samples with the built-in cycle (the Wiggers diagram below) scaled to
 * period (s), and marks the waveform as the default one. */
void wt__heart_default_cycle(wt_heart_spec *h, double period);

/* Piecewise-linear LV pressure (Pa) and activation (0..1) at time t (periodic). */
double wt__heart_pressure(const wt_heart_spec *h, double t);
double wt__heart_activation(const wt_heart_spec *h, double t);

/* One tract through the wall, nodes ordered from the ventricular cavity outward. */
typedef struct wt_heart_wall {
    size_t n;           /* nodes >= 2 */
    const double *s;    /* m: position along the tract (increasing from the cavity side) */
    const double *r_perm, *r_damage; /* m */
    double G;           /* Pa: wall shear modulus */
    double mu;          /* Pa s: blood viscosity */
    double rho;         /* kg/m3: blood density (minor losses) */
} wt_heart_wall;

/* Bleed flow through one wall at one instant: LV pressure p_lv, pericardial p_pc, activation e.
 * *q (m3/s, >= 0), *open, the smallest aperture *a_min (m; <= 0 when closed), *q_open the rigid
 * always-open flow. */
void wt__heart_flow(const wt_heart_spec *h, const wt_heart_wall *w, double p_lv, double p_pc, double e, double *q,
                   int *open, double *a_min, double *q_open);
/* Aperture squared (m2) at transmural depth fraction xi (0 at the cavity) for tract pressure p. */
double wt__heart_aperture2(const wt_heart_spec *h, double r_perm, double r_damage, double G, double xi, double p,
                          double p_lv, double p_pc, double e);
/* Poiseuille resistance (Pa s/m3) of a frustum of length L between radii a0, a1 (> 0). */
double wt__heart_frustum_resistance(double mu, double L, double a0, double a1);

/* One bleeding path through the wall: its nodes from the ventricular cavity outward. */
typedef struct wt_bleed_wall {
    size_t n;
    double *s;        /* m: distance from the cavity-side interface */
    double *r_perm;   /* m: permanent radius */
    double *r_damage; /* m: radius of the damaged (passive) tissue */
    double *xi;       /* transmural depth fraction, 0 at the cavity, 1 outside */
} wt_bleed_wall;

/* The bleeding stage's result (the "bleeding" section of the result document, written by
 * solver/output/tract_json.c): the time series over the beats and their summary. */
typedef struct wt_bleeding {
    size_t n;               /* time samples: beats x steps_per_beat + 1 */
    double *t;              /* s */
    double *pressure_lv;    /* Pa */
    double *activation;     /* 0..1 */
    double *flow;           /* m3/s into the pericardium */
    double *flow_always_open; /* m3/s through the rigid tract of radius r_permanent */
    double *conductance;    /* m3/(Pa s): flow / (P_LV - P_pc), 0 without a forward gradient */
    double *aperture_min;   /* m: smallest aperture over the walls (NaN without a path) */
    int *open;              /* 1 where any wall passes flow */
    double open_fraction;   /* of the intervals */
    double volume_lost, volume_lost_always_open; /* m3, trapezoidal integrals of the flows */
    double duration;        /* s */
    double mean_flow;       /* m3/s */
    long beats;
    double period;          /* s */
    double pericardial_pressure; /* Pa */
    double wall_shear_modulus;   /* Pa (NaN when no wall material is known) */
    double blood_viscosity;      /* Pa s */
    double blood_density;        /* kg/m3 */
    double export_interval;      /* s: interval of the physiology-engine actions */
    char compartment[32];        /* BioGears compartment */
    double engine_time_step;     /* s: the physiology engines' step */
    char pulse_compartment[32], pulse_patient_file[64], biogears_patient_file[64];
    long blind_walls;            /* wall crossings that do not join the cavity to the outside */
    size_t n_walls;              /* bleeding paths (0: not connected) */
    wt_bleed_wall *walls;
} wt_bleeding;

/* Solves the bleed flow through the tract t in target tg over h's beats. *out is new (free
 * with wt__bleeding_free). Errors: WT_ENOMEM; cancellation through pg. */
wt_status wt__heart_run(const wt_heart_spec *h, const struct wt_tract *t, const struct wt_target *tg,
                       wt_bleeding **out, wt_progress *pg);
void wt__bleeding_free(wt_bleeding *b);

#endif
