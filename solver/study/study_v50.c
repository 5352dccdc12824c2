/* study_v50.c - the ballistic limit V50: maximum-likelihood fit of P(perforation | v) = F((v -
 * V50) / sigma) to the members' outcomes, F the normal CDF (probit) or the logistic (logit).
 *
 * The fit is Fisher scoring on eta = a + b t, t the velocity standardised by the sample's mean
 * and standard deviation, with step halving so the log-likelihood never falls. Intervals
 * (95 %): from the inverse Fisher information by the delta method (V50 = -a/b, sigma = 1/b,
 * the sigma interval on the log scale so it stays positive), and the likelihood-ratio interval
 * of V50, where twice the drop of the profile log-likelihood (sigma re-maximised at each fixed
 * V50) reaches the chi-square(1) quantile 3.841 (its ends found by GSL's Brent solver). With the
 * logit link sigma is the logistic scale s (its standard deviation is pi s / sqrt 3). Outcomes
 * that separate (completely: every non-perforation below every perforation; or quasi-completely,
 * both results at one velocity only; or all of one result) have no finite maximum: the entry
 * is then "fit": "none" with the separation's kind, the reason and the bracket between the
 * highest non-perforating and the lowest perforating velocity, instead of a fit.
 */
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdlib.h>

#include "study_stats.h"

#define Z95 1.959963984540054
#define CHI2_95 3.841458820694124
#define MAX_ITER 200

typedef struct fit_data {
    const double *t; /* standardised velocities */
    const int *y;
    size_t n;
    int logit;
    double ll_max, b_hat; /* the maximum and the slope there (the profile starts from it) */
} fit_data;

/* log F, log (1 - F), the density f and the weight f^2 / (F (1 - F)) at eta. */
static void link_terms(int logit, double eta, double *lf, double *lq, double *f, double *w)
{
    if (logit) {
        double F = 1 / (1 + exp(-eta));
        *lf = -log1p(exp(-eta));
        *lq = -log1p(exp(eta));
        *f = F * (1 - F);
        *w = *f;
        return;
    }
    double P = gsl_cdf_ugaussian_P(eta), Q = gsl_cdf_ugaussian_Q(eta);
    *lf = log(fmax(P, 1e-300));
    *lq = log(fmax(Q, 1e-300));
    *f = gsl_ran_ugaussian_pdf(eta);
    *w = *f * *f / fmax(P * Q, 1e-300);
}

/* Log-likelihood at (a, b), with the score g and expected information I when asked. */
static double loglik(const fit_data *d, double a, double b, double g[2], double I[3])
{
    double ll = 0;
    if (g) g[0] = g[1] = I[0] = I[1] = I[2] = 0;
    for (size_t i = 0; i < d->n; i++) {
        double lf, lq, f, w, eta = a + b * d->t[i];
        link_terms(d->logit, eta, &lf, &lq, &f, &w);
        ll += d->y[i] ? lf : lq;
        if (!g) continue;
        double F = exp(lf), r = (d->y[i] - F) * f / fmax(F * exp(lq), 1e-300);
        g[0] += r;
        g[1] += r * d->t[i];
        I[0] += w;
        I[1] += w * d->t[i];
        I[2] += w * d->t[i] * d->t[i];
    }
    return ll;
}

static int fisher_scoring(const fit_data *d, double *a, double *b, double cov[3], int *iters)
{
    double g[2], I[3], ll = loglik(d, *a, *b, g, I);
    for (int it = 1; it <= MAX_ITER; it++) {
        double det = I[0] * I[2] - I[1] * I[1];
        if (!(det > 0)) return 0;
        double da = (I[2] * g[0] - I[1] * g[1]) / det, db = (I[0] * g[1] - I[1] * g[0]) / det, step = 1;
        double ll_new = loglik(d, *a + da, *b + db, NULL, NULL);
        while (ll_new < ll - 1e-12 && step > 1e-8) {
            step /= 2;
            ll_new = loglik(d, *a + step * da, *b + step * db, NULL, NULL);
        }
        *a += step * da;
        *b += step * db;
        ll = loglik(d, *a, *b, g, I);
        *iters = it;
        if (fabs(step * da) + fabs(step * db) < 1e-11) break;
    }
    double det = I[0] * I[2] - I[1] * I[1];
    if (!(det > 0)) return 0;
    cov[0] = I[2] / det; /* var a */
    cov[1] = -I[1] / det;
    cov[2] = I[0] / det; /* var b */
    return 1;
}

/* The profile log-likelihood at fixed standardised V50 m: maximised over b by 1-D scoring. */
static double profile(const fit_data *d, double m, double b)
{
    double ll = loglik(d, -b * m, b, NULL, NULL);
    for (int it = 0; it < MAX_ITER; it++) {
        double g = 0, I = 0;
        for (size_t i = 0; i < d->n; i++) {
            double lf, lq, f, w, x = d->t[i] - m;
            link_terms(d->logit, b * x, &lf, &lq, &f, &w);
            double F = exp(lf);
            g += (d->y[i] - F) * f / fmax(F * exp(lq), 1e-300) * x;
            I += w * x * x;
        }
        if (!(I > 0)) break;
        double db = g / I, step = 1, nb = b + db, ll_new = loglik(d, -nb * m, nb, NULL, NULL);
        while ((nb <= 0 || ll_new < ll - 1e-12) && step > 1e-8) {
            step /= 2;
            nb = b + step * db;
            ll_new = nb > 0 ? loglik(d, -nb * m, nb, NULL, NULL) : -INFINITY;
        }
        if (!(nb > 0) || ll_new < ll - 1e-12) break;
        b = nb;
        ll = ll_new;
        if (fabs(step * db) < 1e-11 * (1 + b)) break;
    }
    return ll;
}

static double lr_excess(double m, void *p)
{
    const fit_data *d = p;
    return 2 * (d->ll_max - profile(d, m, d->b_hat)) - CHI2_95;
}

/* The end of the likelihood-ratio interval on the side dir (+1, -1) of m0; NAN when the
 * profile never drops far enough (an open interval). */
static double lr_end(fit_data *d, double m0, double se, int dir)
{
    double lo = m0, hi = m0;
    gsl_function fn = {lr_excess, d};
    for (double step = se > 0 ? se : 0.1; step < 1e4; step *= 1.6) {
        hi = m0 + dir * step;
        if (lr_excess(hi, d) > 0) break;
        lo = hi;
    }
    if (!(lr_excess(hi, d) > 0)) return NAN;
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!s) return NAN;
    double a = fmin(lo, hi), b = fmax(lo, hi), r = NAN;
    gsl_root_fsolver_set(s, &fn, a, b);
    for (int it = 0; it < 100; it++) {
        gsl_root_fsolver_iterate(s);
        r = gsl_root_fsolver_root(s);
        if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 1e-10, 1e-10) == GSL_SUCCESS) break;
    }
    gsl_root_fsolver_free(s);
    return r;
}

/* No maximum exists when the outcomes separate: every failure below every perforation. */
static int separated(const double *v, const int *y, size_t n)
{
    double max0 = -INFINITY, min1 = INFINITY;
    for (size_t i = 0; i < n; i++) {
        if (y[i]) min1 = fmin(min1, v[i]);
        else max0 = fmax(max0, v[i]);
    }
    return !(max0 >= min1);
}

wt_status wt__v50_mle(const double *v, const int *y, size_t n, int logit, wt_v50_fit *out, char *why, size_t whylen)
{
    if (n < 2 || separated(v, y, n)) {
        snprintf(why, whylen, "the %zu outcomes separate completely (no velocity with both results): the likelihood has no maximum", n);
        return WT_ENOCONV;
    }
    double vm = gsl_stats_mean(v, 1, n), vs = gsl_stats_sd(v, 1, n);
    double *t = malloc(n * sizeof *t);
    if (!t) return WT_ENOMEM;
    for (size_t i = 0; i < n; i++) t[i] = (v[i] - vm) / vs;
    fit_data d = {t, y, n, logit, 0, 0};
    double a = 0, b = 1, C[3];
    int ok = fisher_scoring(&d, &a, &b, C, &out->iterations);
    if (!ok || !(b > 0)) {
        free(t);
        snprintf(why, whylen, ok ? "the fitted probability falls as the velocity rises" : "the information matrix is singular");
        return WT_ENOCONV;
    }
    double m = -a / b, ga = -1 / b, gb = a / (b * b);
    out->v50 = vm + vs * m;
    out->sigma = vs / b;
    out->v50_se = vs * sqrt(ga * ga * C[0] + 2 * ga * gb * C[1] + gb * gb * C[2]);
    out->sigma_se = vs * sqrt(C[2]) / (b * b);
    out->ci_fisher[0] = out->v50 - Z95 * out->v50_se;
    out->ci_fisher[1] = out->v50 + Z95 * out->v50_se;
    out->sigma_ci[0] = out->sigma * exp(-Z95 * out->sigma_se / out->sigma);
    out->sigma_ci[1] = out->sigma * exp(Z95 * out->sigma_se / out->sigma);
    d.ll_max = out->loglik = loglik(&d, a, b, NULL, NULL);
    d.b_hat = b;
    out->ci_lr[0] = vm + vs * lr_end(&d, m, out->v50_se / vs, -1);
    out->ci_lr[1] = vm + vs * lr_end(&d, m, out->v50_se / vs, +1);
    free(t);
    return WT_OK;
}

/* What the analysis calls a perforation, echoed in its entry with the keys of the study document:
 * "perforated" (the outcomes), or "equals", "above" or "below" (a threshold on a number). */
static void event_keys(json_t *r, const wt_analysis_spec *a)
{
    if (a->n_texts) {
        json_t *l = json_array();
        for (size_t i = 0; i < a->n_texts; i++) json_array_append_new(l, json_string(a->texts[i]));
        json_object_set_new(r, "perforated", l);
    } else {
        json_object_set_new(r, a->has_threshold == 2 ? "equals" : a->below ? "below" : "above", wt__study_json_number(a->threshold));
    }
}

/* Outcomes that separate (every non-perforation at or below every perforation) have no finite
 * maximum: the entry reports the bracket [highest non-perforating, lowest perforating
 * velocity] in which V50 lies and says why there is no fit. NULL when they do not separate. */
static json_t *separation_doc(const double *v, const int *y, size_t n)
{
    double max0 = -INFINITY, min1 = INFINITY;
    size_t n1 = 0;
    for (size_t i = 0; i < n; i++) {
        if (y[i]) min1 = fmin(min1, v[i]), n1++;
        else max0 = fmax(max0, v[i]);
    }
    if (n >= 2 && max0 > min1) return NULL;
    const char *kind = n1 == 0 ? "none_perforated" : n1 == n ? "all_perforated" : max0 < min1 ? "complete" : "quasi_complete";
    char why[256];
    if (n1 == 0 || n1 == n)
        snprintf(why, sizeof why, "%s of the %zu members perforated: the likelihood has no maximum; V50 lies %s the velocities tried",
                 n1 ? "all" : "none", n, n1 ? "below" : "above");
    else
        snprintf(why, sizeof why, "the %zu outcomes separate %s: the likelihood has no finite maximum; V50 lies in bracket_mps", n,
                 max0 < min1 ? "completely (every non-perforation below every perforation)"
                             : "quasi-completely (both results only at one velocity, the bracket's ends)");
    return json_pack("{s:s,s:s,s:s,s:[oo],s:n,s:n,s:I,s:I}", "fit", "none", "separation", kind, "reason", why, "bracket_mps",
                     wt__study_json_number(max0), wt__study_json_number(min1), "v50_mps", "sigma_mps", "n", (json_int_t)n,
                     "n_perforated", (json_int_t)n1);
}

static json_t *fit_doc(const wt_v50_fit *f, size_t n, size_t n1)
{
    json_t *(*num)(double) = wt__study_json_number;
    return json_pack("{s:s,s:s,s:o,s:o,s:[oo],s:[oo],s:[oo],s:o,s:o,s:I,s:I,s:o}", "fit", "mle", "separation", "none", "v50_mps",
                     num(f->v50), "sigma_mps", num(f->sigma), "ci95", num(f->ci_fisher[0]), num(f->ci_fisher[1]),
                     "ci95_likelihood_ratio", num(f->ci_lr[0]), num(f->ci_lr[1]), "sigma_ci95", num(f->sigma_ci[0]),
                     num(f->sigma_ci[1]), "v50_se_mps", num(f->v50_se), "sigma_se_mps", num(f->sigma_se), "n", (json_int_t)n,
                     "n_perforated", (json_int_t)n1, "loglik", num(f->loglik));
}

json_t *wt__study_v50(const wt_study_table *t, const wt_analysis_spec *a)
{
    wt_usable u;
    size_t k = (size_t)a->response, n = 0, n1 = 0;
    wt__study_usable(t, k, -1, &u);
    if (u.bad) return wt__study_bias_refusal(t, k, &u);
    double *v = malloc((u.ok ? u.ok : 1) * sizeof *v);
    int *y = malloc((u.ok ? u.ok : 1) * sizeof *y);
    json_t *r = NULL;
    for (size_t i = 0; v && y && i < t->n; i++) {
        if (t->status[i] != WT_MEMBER_SUCCEEDED) continue;
        int e = wt__study_event(t, a, i, k);
        if (e < 0) {
            r = wt__study_refusal("type", "member %zu's %s is not of the kind the event compares", i, t->s->responses[k].name);
            break;
        }
        v[n] = t->x[i * t->s->n_inputs + (size_t)a->input];
        n1 += e != 0;
        y[n++] = e;
    }
    if (!r && v && y) r = separation_doc(v, y, n);
    if (!r && v && y) {
        wt_v50_fit f;
        char why[256];
        wt_status s = wt__v50_mle(v, y, n, a->logit, &f, why, sizeof why);
        r = s == WT_ENOMEM ? wt__study_refusal("memory", "out of memory") : s != WT_OK ? wt__study_refusal("no_fit", "%s", why) : fit_doc(&f, n, n1);
    }
    free(v);
    free(y);
    if (r) {
        json_object_set_new(r, "link", json_string(a->logit ? "logit" : "probit"));
        json_object_set_new(r, "variable", json_string(t->s->input_names[a->input]));
        event_keys(r, a);
    }
    return r;
}
