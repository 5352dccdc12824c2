/* result_data.h - what a wt_result holds: the typed results of every stage of a case, filled
 * by wt_run (solver/run.c) and written by the output layer alone (result_json.c builds the JSON
 * document from them on demand, the exporters write their formats from them).
 *
 * A result owns everything it points to (the body, the target, the stage results), so it
 * outlives the case it was solved from. The closed form keeps its samples as the typed arrays
 * of wt_traj1d (t, x, v); the trajectory record of those samples is made only when a writer
 * asks for it (wt__result_record).
 */
#ifndef WT_RESULT_DATA_H
#define WT_RESULT_DATA_H

#include <jansson.h>
#include <stddef.h>

#include <wt/result.h>

#include "body.h"
#include "calib.h"
#include "cavity.h"
#include "heart.h"
#include "retard.h"
#include "strain.h"
#include "target.h"
#include "traj.h"
#include "traj1d.h"
#include "warnings.h"
#include "waves/waves.h"

/* The "retardation" section: the reference in use and, when the case brought data, the fit. */
typedef struct wt__result_retard {
    wt_retard_ref ref;
    int beta_by_viscosity;     /* the case's beta scaling: viscosity (1) or shear modulus (0) */
    int calibrated;            /* the case's points were fitted: cal and resid hold the fit */
    wt_calib_result cal;
    double *resid;             /* n_cal residuals, m (owned) */
    size_t n_cal;
} wt__result_retard;

/* The first layer as a barrier (barrier.h), at normal incidence. */
typedef struct wt__result_barrier {
    const char *material;      /* borrowed from the result's target */
    double thickness, pressure, energy_density, perforation_velocity, residual_velocity; /* SI */
    int perforated;
} wt__result_barrier;

/* The "penetration" section and the trajectory it summarises. */
typedef struct wt__result_penetration {
    int closed_form;           /* method: closed_form (t1 holds the samples) or surface (tr does) */
    wt_traj tr;                /* the summary; the engine's samples (closed form: none) */
    wt_traj1d t1;              /* the closed form: crossings and samples (t, x, v) */
    wt_traj1d_layer *layers;   /* n_layers layers of the flight (owned) */
    int *region;               /* their target regions (owned) */
    size_t n_layers;
    wt_traj1d_frame frame;     /* the line of flight, the body's mass and radius, the impact speed */
    double threshold_velocity; /* m/s, by the case's method (the barrier's when the first layer is one) */
    wt_threshold threshold;
    const char *threshold_method; /* static name */
    int has_barrier;
    wt__result_barrier barrier;
    wt_validity validity;      /* the ranges the warnings check */
} wt__result_penetration;

/* The tract stages: the tract (with no stations when the body does not penetrate), strain,
 * bleeding; each NULL when not asked for. */
typedef struct wt__result_tract {
    int penetrated;
    wt_tract *tract;           /* owned */
    wt_strain_out *strain;     /* owned */
    wt_bleeding *bleeding;     /* owned */
} wt__result_tract;

struct wt_result {
    unsigned outputs;          /* the case's WT_OUT_* bits */
    int has_projectile;
    wt_body *body;             /* owned (NULL for a waves-only case) */
    wt_target *target;         /* owned */
    wt__result_retard retard;
    wt__result_penetration pen;
    int has_tract;             /* the case asked for a tract-stage section */
    wt__result_tract tract;
    wt_waves_out *waves;       /* owned, NULL without a waves section */
    wt_waves_model waves_model;
    int waves_from_trajectory; /* driven by the trajectory: written before the tract sections */
    int dof;
    long ode_steps, rhs_evals, modes; /* the run's counters (wt_progress) */
    json_t *doc;               /* the JSON document, built on the first wt_result_json() */
};

/* Nonzero when the case asked for output section id (its "outputs" bit, solver/input/case.h). */
#define WT__RESULT_ASKED(r, id) (((r)->outputs >> (id)) & 1u)

/* A new, empty result (NULL when out of memory); wt_result_free() releases it. */
wt_result *wt__result_new(unsigned outputs, int has_projectile);
/* The trajectory record with every sample of the penetration: the engine's record itself, or for
 * the closed form a new record made from its samples into *own (cleared by the caller). */
const wt_traj *wt__result_record(const wt_result *r, wt_traj *own, wt_status *s);
/* The whole result document (new reference; NULL when out of memory). */
json_t *wt__result_to_json(const wt_result *r);

#endif
