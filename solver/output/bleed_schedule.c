/* bleed_schedule.c - the bleeding flow as constant rates over whole engine steps (see
 * bleed_schedule.h). The flow series q(t) is piecewise linear between its samples (the
 * trapezoidal rule of volume_lost_m3); each interval's rate is its integral over the interval
 * divided by the interval's whole steps, so the rates times their durations add up to the
 * series' volume exactly, whatever the step.
 */
#include "bleed_schedule.h"

#include <math.h>
#include <stdlib.h>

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

wt_status wt__bleed_schedule_make(json_t *sec, wt_bleed_schedule *out, wt_error *err)
{
    out->n = 0;
    out->iv = NULL;
    json_t *ts = json_object_get(sec, "t_s"), *qs = json_object_get(sec, "flow_m3ps");
    size_t n = json_array_size(ts);
    if (n < 2 || json_array_size(qs) != n)
        return wt_error_set(err, WT_ENODATA, "", "the bleeding section has no flow series to export");
    double dt = num_or(json_object_get(sec, "engine_time_step_s"), 0.02);
    double interval = num_or(json_object_get(sec, "export_interval_s"), dt);
    if (!(dt > 0)) dt = 0.02;
    long k = lround(interval / dt);
    if (k < 1) k = 1;
    double *t = malloc(2 * n * sizeof *t);
    if (!t) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    double *q = t + n;
    for (size_t i = 0; i < n; i++) {
        t[i] = num_or(json_array_get(ts, i), 0.0);
        q[i] = num_or(json_array_get(qs, i), 0.0);
    }
    long total = (long)ceil((t[n - 1] - t[0]) / dt - 1e-9);
    if (total < 1) total = 1;
    out->dt = dt;
    out->iv = malloc((size_t)((total + k - 1) / k) * sizeof *out->iv);
    if (!out->iv) {
        free(t);
        return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    }
    for (long s0 = 0; s0 < total; s0 += k) {
        long steps = s0 + k <= total ? k : total - s0;
        double a = t[0] + (double)s0 * dt, b = t[0] + (double)(s0 + steps) * dt;
        push(out, steps, integrate_pl(t, q, n, a, b) / ((double)steps * dt));
    }
    free(t);
    return WT_OK;
}

void wt__bleed_schedule_free(wt_bleed_schedule *s)
{
    free(s->iv);
    s->iv = NULL;
    s->n = 0;
}
