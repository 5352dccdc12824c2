/* bleed_schedule.h - the bleeding flow of a result as a schedule of constant rates over whole
 * physiology-engine steps, and the scenarios made from it (Pulse JSON, BioGears XML).
 */
#ifndef WT_BLEED_SCHEDULE_H
#define WT_BLEED_SCHEDULE_H

#include <jansson.h>
#include <stddef.h>

#include <wt/base.h>

typedef struct wt_bleed_step {
    long steps;  /* engine steps at this rate, >= 1 */
    double rate; /* m3/s */
} wt_bleed_step;

typedef struct wt_bleed_schedule {
    double dt;          /* engine step, s */
    size_t n;
    wt_bleed_step *iv;  /* consecutive intervals; equal neighbouring rates merged */
} wt_bleed_schedule;

/* From the bleeding section (t_s, flow_m3ps, export_interval_s, engine_time_step_s): intervals
 * of round(export_interval / dt) >= 1 steps, each at the mean flow over it, so that the
 * schedule delivers exactly the trapezoidal volume of the series (volume_lost_m3); the last
 * interval ends on the first step boundary at or after the series' end. Errors: WT_ENODATA
 * (fewer than 2 samples), WT_ENOMEM. Free with wt__bleed_schedule_free. */
wt_status wt__bleed_schedule_make(json_t *bleeding, wt_bleed_schedule *out, wt_error *err);
void wt__bleed_schedule_free(wt_bleed_schedule *s);

/* The scenarios (malloc'd, NUL-terminated text in *buf, *len bytes). */
wt_status wt__export_pulse(json_t *bleeding, char **buf, size_t *len, wt_error *err);
wt_status wt__export_biogears(json_t *bleeding, char **buf, size_t *len, wt_error *err);

#endif
