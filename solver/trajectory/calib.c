/* calib.c - nonlinear least-squares calibration of the retardation law (see calib.h).
 *
 * The model depth of point i is delta(v_i) for the scaled coefficients g_i (alpha, beta,
 * gamma); its derivatives are d delta/d alpha = -g_i integral_0^v u/R^2 du and the same with
 * u^2 and u^3 for beta and gamma (quadrature). Unknowns are scaled by a starting guess so the
 * solver sees numbers of order one. Positivity: a coefficient that a fit drives negative is
 * fixed at zero and the others refitted. Several starting points are tried; the best fit wins.
 */
#include "calib.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct fit_data {
    const double *v, *d, *geo;
    size_t n;
    double scale[3];
    int free_mask[3];  /* 1: fitted; 0: held at zero */
    int idx[3];        /* parameter slot of each coefficient (-1 when held) */
} fit_data;

static void coef_of(const fit_data *fd, const gsl_vector *x, double g, wt_retard *r)
{
    double c[3];
    for (int k = 0; k < 3; k++) c[k] = fd->idx[k] >= 0 ? gsl_vector_get(x, (size_t)fd->idx[k]) * fd->scale[k] : 0.0;
    r->alpha = g * c[0];
    r->beta = g * c[1];
    r->gamma = g * c[2];
}

static int model_f(const gsl_vector *x, void *params, gsl_vector *f)
{
    const fit_data *fd = params;
    for (size_t i = 0; i < fd->n; i++) {
        wt_retard r;
        coef_of(fd, x, fd->geo ? fd->geo[i] : 1.0, &r);
        if (r.alpha < 0 || r.beta < 0 || r.gamma < 0) {
            /* Outside the physical region the law is undefined: push back smoothly. */
            gsl_vector_set(f, i, 1e3 * (fabs(fmin(r.alpha, 0)) + fabs(fmin(r.beta, 0)) + fabs(fmin(r.gamma, 0))));
            continue;
        }
        double m = wt__retard_depth(&r, fd->v[i]);
        gsl_vector_set(f, i, isfinite(m) ? m - fd->d[i] : 1e6);
    }
    return GSL_SUCCESS;
}

typedef struct moment_ctx {
    const wt_retard *r;
    int power;
} moment_ctx;

static double moment_integrand(double u, void *p)
{
    const moment_ctx *m = p;
    double R = wt__retard_accel(m->r, u);
    return pow(u, m->power) / (R * R);
}

static double moment(const wt_retard *r, int power, double v)
{
    moment_ctx m = {r, power};
    gsl_function fn = {moment_integrand, &m};
    double res, err;
    size_t nev;
    gsl_integration_qng(&fn, 0.0, v, 0.0, 1e-10, &res, &err, &nev);
    return res;
}

static int model_df(const gsl_vector *x, void *params, gsl_matrix *J)
{
    const fit_data *fd = params;
    for (size_t i = 0; i < fd->n; i++) {
        double g = fd->geo ? fd->geo[i] : 1.0;
        wt_retard r;
        coef_of(fd, x, g, &r);
        int ok = r.alpha >= 0 && r.beta >= 0 && r.gamma >= 0 && (r.alpha > 0 || r.beta > 0);
        for (int k = 0; k < 3; k++) {
            if (fd->idx[k] < 0) continue;
            double dk = ok ? -g * moment(&r, k + 1, fd->v[i]) * fd->scale[k] : 0.0;
            gsl_matrix_set(J, i, (size_t)fd->idx[k], dk);
        }
    }
    return GSL_SUCCESS;
}

static double ssr_of(const gsl_vector *f)
{
    double s;
    gsl_blas_ddot(f, f, &s);
    return s;
}

/* One trust-region fit from start (SI coefficients); returns the SSR and the coefficients. */
static wt_status fit_once(fit_data *fd, const double start[3], double coef[3], double *ssr, int *iters,
                          gsl_matrix *covar_out)
{
    size_t p = 0;
    for (int k = 0; k < 3; k++) {
        fd->idx[k] = fd->free_mask[k] ? (int)p++ : -1;
        fd->scale[k] = start[k] > 0 ? start[k] : 1.0;
    }
    /* every coefficient held at zero: nothing to fit (and GSL's workspace for no parameters
     * fails half-made, leaking what it had allocated) */
    if (p == 0) return WT_ENOCONV;
    gsl_multifit_nlinear_fdf fdf = {.f = model_f, .df = model_df, .fvv = NULL, .n = fd->n, .p = p, .params = fd};
    gsl_multifit_nlinear_parameters par = gsl_multifit_nlinear_default_parameters();
    gsl_multifit_nlinear_workspace *w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &par, fd->n, p);
    gsl_vector *x0 = gsl_vector_alloc(p);
    if (!w || !x0) {
        if (w) gsl_multifit_nlinear_free(w);
        gsl_vector_free(x0);
        return WT_ENOMEM;
    }
    gsl_vector_set_all(x0, 1.0);
    gsl_multifit_nlinear_init(x0, &fdf, w);
    int info;
    int st = gsl_multifit_nlinear_driver(200, 1e-12, 1e-12, 1e-12, NULL, NULL, &info, w);
    gsl_vector *x = gsl_multifit_nlinear_position(w);
    for (int k = 0; k < 3; k++) coef[k] = fd->idx[k] >= 0 ? gsl_vector_get(x, (size_t)fd->idx[k]) * fd->scale[k] : 0.0;
    *ssr = ssr_of(gsl_multifit_nlinear_residual(w));
    *iters = (int)gsl_multifit_nlinear_niter(w);
    if (covar_out) {
        gsl_matrix *cv = gsl_matrix_alloc(p, p);
        gsl_matrix_set_zero(covar_out);
        if (cv && gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, cv) == GSL_SUCCESS)
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++)
                    if (fd->idx[a] >= 0 && fd->idx[b] >= 0)
                        gsl_matrix_set(covar_out, (size_t)a, (size_t)b,
                                       gsl_matrix_get(cv, (size_t)fd->idx[a], (size_t)fd->idx[b]) * fd->scale[a] *
                                           fd->scale[b]);
        gsl_matrix_free(cv);
    }
    gsl_vector_free(x0);
    gsl_multifit_nlinear_free(w);
    return (st == GSL_SUCCESS || st == GSL_EMAXITER || st == GSL_ENOPROG) ? WT_OK : wt_status_from_gsl(st);
}

/* Fits with positivity: coefficients driven negative are held at zero and the rest refitted. */
static wt_status fit_bounded(fit_data *fd, const double start[3], double coef[3], double *ssr, int *iters,
                             gsl_matrix *covar)
{
    for (int k = 0; k < 3; k++) fd->free_mask[k] = 1;
    for (int round = 0; round < 3; round++) {
        wt_status s = fit_once(fd, start, coef, ssr, iters, covar);
        if (s != WT_OK) return s;
        int changed = 0;
        for (int k = 0; k < 3; k++)
            if (fd->free_mask[k] && coef[k] < 0) {
                fd->free_mask[k] = 0;
                changed = 1;
            }
        if (!changed) return WT_OK;
    }
    return fit_once(fd, start, coef, ssr, iters, covar);
}

/* Linear least squares of depth on the three basis functions of Eq. (1-2). */
static void expansion_fit(const double *v, const double *d, size_t n, int high, double c[3])
{
    c[0] = c[1] = c[2] = NAN;
    if (n < 3) return;
    gsl_matrix *X = gsl_matrix_alloc(n, 3);
    gsl_vector *y = gsl_vector_alloc(n), *cv = gsl_vector_alloc(3);
    gsl_matrix *cov = gsl_matrix_alloc(3, 3);
    gsl_multifit_linear_workspace *w = gsl_multifit_linear_alloc(n, 3);
    if (X && y && cv && cov && w) {
        for (size_t i = 0; i < n; i++) {
            double u = v[i];
            if (high) {
                gsl_matrix_set(X, i, 0, log(u));
                gsl_matrix_set(X, i, 1, 1.0 / u);
                gsl_matrix_set(X, i, 2, 1.0 / (u * u));
            } else {
                gsl_matrix_set(X, i, 0, u * u);
                gsl_matrix_set(X, i, 1, u * u * u);
                gsl_matrix_set(X, i, 2, u * u * u * u);
            }
            gsl_vector_set(y, i, d[i]);
        }
        double chisq;
        if (gsl_multifit_linear(X, y, cv, cov, &chisq, w) == GSL_SUCCESS)
            for (int k = 0; k < 3; k++) c[k] = gsl_vector_get(cv, (size_t)k);
    }
    gsl_multifit_linear_free(w);
    gsl_matrix_free(cov);
    gsl_vector_free(cv);
    gsl_vector_free(y);
    gsl_matrix_free(X);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

wt_status wt__calib_fit(const double *v, const double *depth, const double *geo, size_t n, wt_calib_result *out,
                       double *residual, wt_error *err)
{
    memset(out, 0, sizeof *out);
    if (n < 4) return wt_error_set(err, WT_EINVAL, "", "calibration needs at least 4 points, got %zu", n);
    double vmax = 0, dmax = 0, vmin = INFINITY;
    for (size_t i = 0; i < n; i++) {
        if (!(v[i] > 0) || !isfinite(v[i]) || !(depth[i] >= 0) || !isfinite(depth[i]) || (geo && !(geo[i] > 0)))
            return wt_error_set(err, WT_EINVAL, "", "calibration point %zu is not a positive speed and a depth >= 0", i);
        if (v[i] > vmax) vmax = v[i];
        if (v[i] < vmin) vmin = v[i];
        if (depth[i] > dmax) dmax = depth[i];
    }
    if (!(dmax > 0)) return wt_error_set(err, WT_EINVAL, "", "calibration needs some points with depth > 0");

    /* Starting guesses: the static term alone through the deepest point, then the drag terms
     * at a few relative strengths. */
    double a0 = vmax * vmax / (2.0 * dmax);
    fit_data fd = {.v = v, .d = depth, .geo = geo, .n = n};
    gsl_matrix *cov = gsl_matrix_alloc(3, 3), *best_cov = gsl_matrix_alloc(3, 3);
    if (!cov || !best_cov) {
        gsl_matrix_free(cov);
        gsl_matrix_free(best_cov);
        return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    }
    double best_ssr = INFINITY, best[3] = {0, 0, 0};
    int best_iters = 0, best_mask[3] = {1, 1, 1};
    static const double fb[] = {0.1, 1.0, 10.0}, fg[] = {0.1, 1.0, 10.0};
    for (size_t i = 0; i < 3; i++)
        for (size_t j = 0; j < 3; j++) {
            double start[3] = {0.3 * a0, fb[i] * a0 / vmax, fg[j] * a0 / (vmax * vmax)};
            double coef[3], ssr;
            int it;
            if (fit_bounded(&fd, start, coef, &ssr, &it, cov) != WT_OK) continue;
            if (ssr < best_ssr) {
                best_ssr = ssr;
                memcpy(best, coef, sizeof best);
                memcpy(best_mask, fd.free_mask, sizeof best_mask);
                best_iters = it;
                gsl_matrix_memcpy(best_cov, cov);
            }
        }
    if (!isfinite(best_ssr)) {
        gsl_matrix_free(cov);
        gsl_matrix_free(best_cov);
        return wt_error_set(err, WT_ENOCONV, "", "the calibration fit did not converge from any starting point");
    }
    out->coef = (wt_retard){best[0], best[1], best[2]};
    size_t n_free = (size_t)(best_mask[0] + best_mask[1] + best_mask[2]);
    double s2 = n > n_free ? best_ssr / (double)(n - n_free) : NAN;
    for (int a = 0; a < 3; a++) {
        out->at_bound[a] = !best_mask[a];
        for (int b = 0; b < 3; b++) out->cov[a][b] = s2 * gsl_matrix_get(best_cov, (size_t)a, (size_t)b);
    }
    gsl_matrix_free(cov);
    gsl_matrix_free(best_cov);
    out->rms_residual = sqrt(best_ssr / (double)n);
    out->n_points = n;
    out->iterations = best_iters;
    wt__retard_expansion_of(&out->coef, &out->implied);
    if (residual)
        for (size_t i = 0; i < n; i++) {
            double g = geo ? geo[i] : 1.0;
            wt_retard r = {g * out->coef.alpha, g * out->coef.beta, g * out->coef.gamma};
            residual[i] = wt__retard_depth(&r, v[i]) - depth[i];
        }

    /* Eq. (1-2) fitted to the lower and upper halves of the data by speed. */
    double *sv = malloc(n * sizeof *sv), *lv = malloc(n * sizeof *lv), *ld = malloc(n * sizeof *ld);
    if (sv && lv && ld) {
        memcpy(sv, v, n * sizeof *sv);
        qsort(sv, n, sizeof *sv, cmp_double);
        double med = sv[n / 2];
        for (int high = 0; high < 2; high++) {
            size_t m = 0;
            for (size_t i = 0; i < n; i++)
                if (high ? v[i] >= med : v[i] < med) {
                    lv[m] = v[i];
                    ld[m] = depth[i];
                    m++;
                }
            expansion_fit(lv, ld, m, high, high ? out->high_fit : out->low_fit);
        }
    }
    free(sv);
    free(lv);
    free(ld);
    return WT_OK;
}
