/* bleed_schedule.h - the bleeding flow of a result as a schedule of constant rates over whole
 * physiology-engine steps, and the scenarios made from it (Pulse JSON, BioGears XML).
 */
#ifndef WT_BLEED_SCHEDULE_H
#define WT_BLEED_SCHEDULE_H

#include <jansson.h>
#include <stddef.h>

#include <wt/base.h>

#include "heart.h"

/* What the scenarios are made from: the flow series and the engines' settings of a bleeding
 * result, taken from the stage's typed result (wt__bleed_src_typed, borrowing its arrays) or
 * read from a stored result document (wt__bleed_src_json). Strings NULL: the exporter's default. */
typedef struct wt_bleed_src {
    size_t n;
    const double *t, *flow;            /* s, m3/s */
    double dt, interval;               /* engine step, export interval, s */
    const char *compartment, *pulse_compartment, *pulse_patient_file, *biogears_patient_file;
    double *own;                       /* the arrays read from a document (owned) */
} wt_bleed_src;

void wt__bleed_src_typed(const wt_bleeding *b, wt_bleed_src *v);
/* From the bleeding section of a document (t_s, flow_m3ps, engine_time_step_s,
 * export_interval_s and the compartment and patient names). WT_ENOMEM. */
wt_status wt__bleed_src_json(json_t *bleeding, wt_bleed_src *v, wt_error *err);
void wt__bleed_src_free(wt_bleed_src *v);

typedef struct wt_bleed_step {
    long steps;  /* engine steps at this rate, >= 1 */
    double rate; /* m3/s */
} wt_bleed_step;

typedef struct wt_bleed_schedule {
    double dt;          /* engine step, s */
    size_t n;
    wt_bleed_step *iv;  /* consecutive intervals; equal neighbouring rates merged */
} wt_bleed_schedule;

/* From the flow series of v: intervals
 * of round(export_interval / dt) >= 1 steps, each at the mean flow over it, so that the
 * schedule delivers exactly the trapezoidal volume of the series (volume_lost_m3); the last
 * interval ends on the first step boundary at or after the series' end. Errors: WT_ENODATA
 * (fewer than 2 samples), WT_ENOMEM. Free with wt__bleed_schedule_free. */
wt_status wt__bleed_schedule_make(const wt_bleed_src *v, wt_bleed_schedule *out, wt_error *err);
void wt__bleed_schedule_free(wt_bleed_schedule *s);

/* The scenarios (malloc'd, NUL-terminated text in *buf, *len bytes). */
wt_status wt__export_pulse(const wt_bleed_src *v, char **buf, size_t *len, wt_error *err);
wt_status wt__export_biogears(const wt_bleed_src *v, char **buf, size_t *len, wt_error *err);

#endif
