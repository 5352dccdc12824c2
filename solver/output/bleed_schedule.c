/* bleed_schedule.c - the bleeding flow as constant rates over whole engine steps (see
 * bleed_schedule.h). The flow series q(t) is piecewise linear between its samples (the
 * trapezoidal rule of volume_lost_m3); each interval's rate is its integral over the interval
 * divided by the interval's whole steps, so the rates times their durations add up to the
 * series' volume exactly, whatever the step.
 */
#include "bleed_schedule.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Integral of the piecewise-linear q(t) over [a, b]. */
static double integrate_pl(const double *t, const double *q, size_t n, double a, double b)
{
    double acc = 0;
    for (size_t i = 0; i + 1 < n; i++) {
        double lo = fmax(a, t[i]), hi = fmin(b, t[i + 1]);
        if (!(hi > lo)) continue;
        double w = t[i + 1] - t[i];
        double ql = q[i] + (q[i + 1] - q[i]) * (lo - t[i]) / w, qh = q[i] + (q[i + 1] - q[i]) * (hi - t[i]) / w;
        acc += 0.5 * (ql + qh) * (hi - lo);
    }
    return acc;
}

static double num_or(json_t *v, double dflt) { return json_is_number(v) ? json_number_value(v) : dflt; }

static void push(wt_bleed_schedule *s, long steps, double rate)
{
    wt_bleed_step *last = s->n ? &s->iv[s->n - 1] : NULL;
    if (last && fabs(last->rate - rate) <= 1e-12 * fmax(fabs(rate), 1e-30)) last->steps += steps;
    else s->iv[s->n++] = (wt_bleed_step){steps, rate};
}

void wt__bleed_src_typed(const wt_bleeding *b, wt_bleed_src *v)
{
    /* as the document has them: a number that is not finite is absent (null) there */
    *v = (wt_bleed_src){b->n, b->t, b->flow, isfinite(b->engine_time_step) ? b->engine_time_step : 0.02, 0,
                        b->compartment, b->pulse_compartment, b->pulse_patient_file, b->biogears_patient_file, NULL};
    v->interval = isfinite(b->export_interval) ? b->export_interval : v->dt;
}

static const char *str_or_null(json_t *v) { return json_is_string(v) ? json_string_value(v) : NULL; }

wt_status wt__bleed_src_json(json_t *sec, wt_bleed_src *v, wt_error *err)
{
    memset(v, 0, sizeof *v);
    json_t *ts = json_object_get(sec, "t_s"), *qs = json_object_get(sec, "flow_m3ps");
    size_t n = json_array_size(ts), nq = json_array_size(qs);
    v->own = malloc((n + nq + 1) * sizeof *v->own);
    if (!v->own) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    for (size_t i = 0; i < n; i++) v->own[i] = num_or(json_array_get(ts, i), 0.0);
    for (size_t i = 0; i < nq; i++) v->own[n + i] = num_or(json_array_get(qs, i), 0.0);
    /* a flow series of another length than the times: no series (wt__bleed_schedule_make) */
    v->n = nq == n ? n : 0;
    v->t = v->own;
    v->flow = v->own + n;
    v->dt = num_or(json_object_get(sec, "engine_time_step_s"), 0.02);
    v->interval = num_or(json_object_get(sec, "export_interval_s"), v->dt);
    v->compartment = str_or_null(json_object_get(sec, "compartment"));
    v->pulse_compartment = str_or_null(json_object_get(sec, "pulse_compartment"));
    v->pulse_patient_file = str_or_null(json_object_get(sec, "pulse_patient_file"));
    v->biogears_patient_file = str_or_null(json_object_get(sec, "biogears_patient_file"));
    return WT_OK;
}

void wt__bleed_src_free(wt_bleed_src *v)
{
    free(v->own);
    v->own = NULL;
}

wt_status wt__bleed_schedule_make(const wt_bleed_src *v, wt_bleed_schedule *out, wt_error *err)
{
    out->n = 0;
    out->iv = NULL;
    size_t n = v->n;
    if (n < 2) return wt_error_set(err, WT_ENODATA, "", "the bleeding section has no flow series to export");
    double dt = v->dt;
    double interval = v->interval;
    if (!(dt > 0)) dt = 0.02;
    long k = lround(interval / dt);
    if (k < 1) k = 1;
    const double *t = v->t, *q = v->flow;
    long total = (long)ceil((t[n - 1] - t[0]) / dt - 1e-9);
    if (total < 1) total = 1;
    out->dt = dt;
    out->iv = malloc((size_t)((total + k - 1) / k) * sizeof *out->iv);
    if (!out->iv) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    for (long s0 = 0; s0 < total; s0 += k) {
        long steps = s0 + k <= total ? k : total - s0;
        double a = t[0] + (double)s0 * dt, b = t[0] + (double)(s0 + steps) * dt;
        push(out, steps, integrate_pl(t, q, n, a, b) / ((double)steps * dt));
    }
    return WT_OK;
}

void wt__bleed_schedule_free(wt_bleed_schedule *s)
{
    free(s->iv);
    s->iv = NULL;
    s->n = 0;
}
