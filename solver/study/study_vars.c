/* study_vars.c - the variables of a study: distributions, the calibration's uncertainty, and the
 * trial of each variable on the base case.
 *
 * Distribution parameters are in the case's units and kept in SI. The calibration variable fits
 * the retardation law to the base case's calibration points (seed Eq. 1-1, 1-27; calib.h) and
 * keeps the mean and a square root of the covariance, from which study_design.c draws alpha,
 * beta, gamma. A variable is tried on the base case at the ends of its support (values: each
 * listed value; distributions: the 1e-6 and 1 - 1e-6 quantiles and the median), so that a value
 * the case would refuse is an error of the study, naming the variable's field.
 */
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "calib.h"
#include "case.h"
#include "study_parse.h"

static const char *const dist_names[] = {"uniform", "normal", "truncated_normal", "lognormal", "triangular", "discrete", NULL};

static wt_status parse_discrete(wt_parser *p, json_t *d, wt_dist *dist, wt_dim *dim)
{
    json_t *vals, *w;
    wt_status s = wt__parse_array(p, d, "values", WT_P_REQUIRED, 1, 100000, &vals);
    if (s == WT_OK) s = wt__parse_array(p, d, "weights", 0, json_array_size(vals), json_array_size(vals), &w);
    if (s != WT_OK) return s;
    size_t n = json_array_size(vals);
    dist->values = malloc(n * sizeof *dist->values);
    dist->cum = malloc(n * sizeof *dist->cum);
    if (!dist->values || !dist->cum) return wt__parser_fail(p, NULL, WT_ENOMEM, "out of memory");
    dist->n_values = n;
    double total = 0;
    for (size_t i = 0; s == WT_OK && i < n; i++) {
        wt__parser_push(p, "values");
        wt__parser_push_index(p, i);
        s = wt__study_parse_any_quantity(p, json_array_get(vals, i), dim, &dist->values[i]);
        wt__parser_pop(p);
        wt__parser_pop(p);
        double wi = 1;
        if (s == WT_OK && w) {
            json_t *wv = json_array_get(w, i);
            wi = json_is_number(wv) ? json_number_value(wv) : -1;
            if (!(wi >= 0) || !isfinite(wi)) {
                wt__parser_push(p, "weights");
                s = wt__parser_fail(p, NULL, WT_ERANGE, "element %zu must be a number >= 0", i);
                wt__parser_pop(p);
            }
        }
        total += wi;
        dist->cum[i] = total;
    }
    if (s == WT_OK && !(total > 0)) s = wt__parser_fail(p, "weights", WT_ERANGE, "must not all be zero");
    for (size_t i = 0; s == WT_OK && i < n; i++) dist->cum[i] /= total;
    return s;
}

/* The parameters of each kind, SI, checked for order and sign. */
static wt_status parse_params(wt_parser *p, json_t *d, wt_dist *dist, wt_dim *dim)
{
    wt_status s = WT_OK;
    switch (dist->kind) {
    case WT_DIST_UNIFORM:
        if ((s = wt__parse_check_keys(p, d, (const char *const[]){"kind", "low", "high", NULL})) == WT_OK &&
            (s = wt__study_quantity_member(p, d, "low", dim, 1, 0, &dist->a)) == WT_OK && (s = wt__study_quantity_member(p, d, "high", dim, 1, 0, &dist->b)) == WT_OK &&
            !(dist->b > dist->a))
            s = wt__parser_fail(p, "high", WT_ERANGE, "must be above low");
        return s;
    case WT_DIST_NORMAL:
    case WT_DIST_LOGNORMAL:
        if ((s = wt__parse_check_keys(p, d, (const char *const[]){"kind", "mean", "sd", NULL})) == WT_OK &&
            (s = wt__study_quantity_member(p, d, "mean", dim, 1, 0, &dist->a)) == WT_OK && (s = wt__study_quantity_member(p, d, "sd", dim, 1, 0, &dist->b)) == WT_OK &&
            !(dist->b > 0))
            s = wt__parser_fail(p, "sd", WT_ERANGE, "must be > 0");
        if (s == WT_OK && dist->kind == WT_DIST_LOGNORMAL) {
            if (!(dist->a > 0)) return wt__parser_fail(p, "mean", WT_ERANGE, "must be > 0 for a lognormal distribution");
            double s2 = log1p(dist->b * dist->b / (dist->a * dist->a)); /* mean and sd -> mu, sigma of the log */
            dist->b = sqrt(s2);
            dist->a = log(dist->a) - 0.5 * s2;
        }
        return s;
    case WT_DIST_TRUNCNORMAL:
        if ((s = wt__parse_check_keys(p, d, (const char *const[]){"kind", "mean", "sd", "low", "high", NULL})) == WT_OK &&
            (s = wt__study_quantity_member(p, d, "mean", dim, 1, 0, &dist->a)) == WT_OK && (s = wt__study_quantity_member(p, d, "sd", dim, 1, 0, &dist->b)) == WT_OK &&
            (s = wt__study_quantity_member(p, d, "low", dim, 0, -INFINITY, &dist->c)) == WT_OK &&
            (s = wt__study_quantity_member(p, d, "high", dim, 0, INFINITY, &dist->d)) == WT_OK) {
            if (!(dist->b > 0)) return wt__parser_fail(p, "sd", WT_ERANGE, "must be > 0");
            if (!(dist->d > dist->c)) return wt__parser_fail(p, "high", WT_ERANGE, "must be above low");
            if (!isfinite(dist->c) && !isfinite(dist->d)) return wt__parser_fail(p, "low", WT_EINVAL, "give low, high or both (else use normal)");
        }
        return s;
    case WT_DIST_TRIANGULAR:
        if ((s = wt__parse_check_keys(p, d, (const char *const[]){"kind", "low", "mode", "high", NULL})) == WT_OK &&
            (s = wt__study_quantity_member(p, d, "low", dim, 1, 0, &dist->a)) == WT_OK && (s = wt__study_quantity_member(p, d, "mode", dim, 1, 0, &dist->b)) == WT_OK &&
            (s = wt__study_quantity_member(p, d, "high", dim, 1, 0, &dist->c)) == WT_OK) {
            if (!(dist->c > dist->a)) return wt__parser_fail(p, "high", WT_ERANGE, "must be above low");
            if (!(dist->b >= dist->a && dist->b <= dist->c)) return wt__parser_fail(p, "mode", WT_ERANGE, "must lie between low and high");
        }
        return s;
    case WT_DIST_DISCRETE:
        if ((s = wt__parse_check_keys(p, d, (const char *const[]){"kind", "values", "weights", NULL})) == WT_OK) s = parse_discrete(p, d, dist, dim);
        return s;
    }
    return s;
}

wt_status wt__study_parse_distribution(wt_parser *p, json_t *v, wt_dist *dist, wt_dim *dim)
{
    json_t *d;
    wt_status s = wt__parse_object(p, v, "distribution", WT_P_REQUIRED, &d);
    if (s != WT_OK) return s;
    wt__parser_push(p, "distribution");
    int kind = 0;
    s = wt__parse_enum(p, d, "kind", dist_names, -1, &kind, NULL);
    dist->kind = (wt_dist_kind)kind;
    if (s == WT_OK) s = parse_params(p, d, dist, dim);
    wt__parser_pop(p);
    return s;
}

/* A square root L of the covariance (L L^T = C) from its eigen-decomposition, negative
 * round-off eigenvalues taken as zero (a coefficient held at its bound has none). */
static wt_status cov_factor(const double cov[3][3], double L[3][3])
{
    gsl_matrix *a = gsl_matrix_alloc(3, 3), *vec = gsl_matrix_alloc(3, 3);
    gsl_vector *val = gsl_vector_alloc(3);
    gsl_eigen_symmv_workspace *w = gsl_eigen_symmv_alloc(3);
    wt_status s = a && vec && val && w ? WT_OK : WT_ENOMEM;
    if (s == WT_OK) {
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) gsl_matrix_set(a, i, j, 0.5 * (cov[i][j] + cov[j][i]));
        s = wt_status_from_gsl(gsl_eigen_symmv(a, val, vec, w));
    }
    for (int i = 0; s == WT_OK && i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double lam = gsl_vector_get(val, j);
            L[i][j] = gsl_matrix_get(vec, i, j) * sqrt(lam > 0 ? lam : 0);
        }
    gsl_eigen_symmv_free(w);
    gsl_vector_free(val);
    gsl_matrix_free(vec);
    gsl_matrix_free(a);
    return s;
}

wt_status wt__study_parse_calibration_var(wt_parser *p, json_t *v, wt_study *st, wt_study_var *var)
{
    static const char *const keys[] = {"retardation", NULL};
    static const char *const rkeys[] = {"uncertainty", NULL};
    static const char *const kinds[] = {"calibration", NULL};
    json_t *r, *unused;
    wt_status s = wt__parse_check_keys(p, v, keys);
    if (s == WT_OK) s = wt__parse_enter(p, v, "retardation", WT_P_REQUIRED, rkeys, NULL, &r, &unused);
    if (s != WT_OK) return s;
    int kind;
    s = wt__parse_enum(p, r, "uncertainty", kinds, -1, &kind, NULL);
    wt__parser_pop(p);
    if (s != WT_OK) return s;
    var->kind = WT_VAR_CALIBRATION;
    var->n_dims = 3;
    snprintf(var->path, sizeof var->path, "/retardation");
    wt_case *c = NULL;
    wt_error cerr;
    wt_error_clear(&cerr);
    if (wt_case_from_json(st->base, &c, &cerr) != WT_OK) return wt__parser_fail(p, "retardation", cerr.status, "%s", cerr.message);
    if (!c->retard.calibrate) {
        wt_case_free(c);
        return wt__parser_fail(p, "retardation", WT_EINVAL,
                              "the base case has no calibration points (/retardation/calibration) whose fit's covariance to draw from");
    }
    wt_calib_result cr;
    s = wt__calib_fit(c->retard.cal_v, c->retard.cal_depth, NULL, c->retard.n_cal, &cr, NULL, &cerr);
    if (s != WT_OK) s = wt__parser_fail(p, "retardation", s, "the calibration fit failed: %s", cerr.message);
    if (s == WT_OK) s = cov_factor(cr.cov, var->cal_chol);
    const wt_retard_ref *ref = &c->retard.ref;
    var->cal_mean[0] = cr.coef.alpha;
    var->cal_mean[1] = cr.coef.beta;
    var->cal_mean[2] = cr.coef.gamma;
    if (s == WT_OK)
        var->cal_reference = json_pack("{s:f,s:f,s:f,s:f,s:f,s:s}", "alpha", cr.coef.alpha, "beta", cr.coef.beta, "gamma",
                                       cr.coef.gamma, "diameter", ref->diameter, "mass", ref->mass, "target", ref->target);
    wt_case_free(c);
    if (s == WT_OK && !var->cal_reference) s = wt__parser_fail(p, NULL, WT_ENOMEM, "out of memory");
    return s;
}

/* Points of the support to try, SI. */
static size_t trial_points(const wt_study_var *var, double *x, size_t max)
{
    size_t n = 0;
    if (var->kind == WT_VAR_VALUES) {
        if (var->n_values <= max) {
            for (; n < var->n_values; n++) x[n] = var->values[n];
            return n;
        }
        double lo = INFINITY, hi = -INFINITY;
        for (size_t i = 0; i < var->n_values; i++) {
            lo = fmin(lo, var->values[i]);
            hi = fmax(hi, var->values[i]);
        }
        x[0] = lo;
        x[1] = hi;
        return 2;
    }
    const double u[3] = {0.5, 1e-6, 1 - 1e-6};
    for (; n < 3; n++) x[n] = wt__dist_quantile(&var->dist, u[n]);
    return n;
}

/* The base case with value x at the variable's path, parsed; *cerr holds the case's error. */
static wt_status try_value(const wt_study *st, const wt_study_var *var, double x, wt_dim dim, wt_error *cerr, char *why,
                           size_t whylen)
{
    json_t *doc = json_deep_copy(st->base);
    wt_status s = wt__json_pointer_set(doc, var->path, wt__study_value_json(x, dim), why, whylen);
    wt_error_clear(cerr);
    wt_case *c = NULL;
    if (s == WT_OK) s = wt_case_from_json(doc, &c, cerr);
    wt_case_free(c);
    json_decref(doc);
    return s;
}

static wt_status try_calibration(wt_parser *p, const wt_study *st, const wt_study_var *var)
{
    json_t *doc = json_deep_copy(st->base);
    char why[160] = "";
    wt_error cerr;
    wt_error_clear(&cerr);
    wt_case *c = NULL;
    wt_status s = doc ? wt__study_apply_var(var, var->cal_mean, doc, why, sizeof why) : WT_ENOMEM;
    if (s == WT_OK) s = wt_case_from_json(doc, &c, &cerr);
    else snprintf(cerr.message, sizeof cerr.message, "%s", why);
    wt_case_free(c);
    json_decref(doc);
    return s == WT_OK ? s : wt__parser_fail(p, "retardation", s, "the fitted coefficients make an invalid case: %s: %s", cerr.path, cerr.message);
}

wt_status wt__study_try_variable(wt_parser *p, const wt_study *st, const wt_study_var *var, wt_dim dim)
{
    if (var->kind == WT_VAR_CALIBRATION) return try_calibration(p, st, var);
    const char *field = var->kind == WT_VAR_DISTRIBUTION ? "distribution" : var->from_range ? "range" : "values";
    double x[64];
    size_t n = trial_points(var, x, 64);
    for (size_t i = 0; i < n; i++) {
        wt_error cerr;
        char why[160] = "";
        wt_status s = try_value(st, var, x[i], dim, &cerr, why, sizeof why);
        if (s == WT_OK) continue;
        if (why[0]) return wt__parser_fail(p, "path", WT_EINVAL, "names no case field: %s", why);
        int exists = wt__json_pointer_get(st->base_resolved, var->path) != NULL;
        if (!exists && !strcmp(cerr.path, var->path))
            return wt__parser_fail(p, "path", WT_EINVAL, "names no case field: %s", cerr.message);
        if (strncmp(cerr.path, var->path, strlen(var->path)))
            return wt__parser_fail(p, "path", s, "with this variable the case is invalid at %s: %s", cerr.path, cerr.message);
        return wt__parser_fail(p, field, WT_ERANGE, "the value %.6g %s is outside the field's range: %s", x[i],
                              dim == WT_DIM_COUNT ? "(SI)" : wt_dim_si_unit(dim), cerr.message);
    }
    return WT_OK;
}
