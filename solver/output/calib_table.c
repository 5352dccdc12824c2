/* calib_table.c - calibration from a table of experiments (wt_calib_table, include/wt/calibration.h):
 * the rows selected, the columns converted to SI, the fit of calib.c, and its JSON report.
 *
 * Column names carry their unit after the last '_' (the unit parser of units.c reads it), so
 * "velocity_fps", "depth_in", "mass_g" and "diameter_in" need no special cases.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "calib.h"
#include "report.h"
#include <wt/units.h>

/* The column whose name is prefix_<unit> with a unit of dimension dim; -1 if none. */
static long find_column(const wt_csv *t, const char *prefix, wt_dim dim, double *factor)
{
    size_t pl = strlen(prefix);
    for (size_t c = 0; c < wt_csv_cols(t); c++) {
        const char *h = wt_csv_header(t, c);
        if (strncmp(h, prefix, pl) != 0 || h[pl] != '_') continue;
        if (wt_unit_factor(h + pl + 1, dim, factor, NULL, 0) == WT_OK) return (long)c;
    }
    return -1;
}

static int row_selected(const wt_csv *t, size_t row, const char *select)
{
    if (!select || !*select) return 1;
    char buf[512];
    snprintf(buf, sizeof buf, "%s", select);
    char *save = NULL;
    for (char *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        char *eq = strchr(tok, '=');
        if (!eq) return 0;
        *eq = 0;
        long c = wt_csv_find(t, tok);
        if (c < 0 || strcmp(wt_csv_cell(t, row, (size_t)c), eq + 1) != 0) return 0;
    }
    return 1;
}

static wt_status check_select(const wt_csv *t, const char *select, wt_error *err)
{
    if (!select || !*select) return WT_OK;
    char buf[512];
    if (strlen(select) >= sizeof buf) return wt_error_set(err, WT_EINVAL, "/select", "selection is too long");
    snprintf(buf, sizeof buf, "%s", select);
    char *save = NULL;
    for (char *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        char *eq = strchr(tok, '=');
        if (!eq) return wt_error_set(err, WT_EINVAL, "/select", "'%s' is not col=value", tok);
        *eq = 0;
        if (wt_csv_find(t, tok) < 0) return wt_error_set(err, WT_EINVAL, "/select", "no column '%s' in the table", tok);
    }
    return WT_OK;
}

static wt_status number(const char *cell, double factor, double *out)
{
    char *end;
    double x = strtod(cell, &end);
    if (end == cell || *end || !isfinite(x)) return WT_EINVAL;
    *out = x * factor;
    return WT_OK;
}

wt_status wt_calib_table(const wt_csv *t, const char *select, json_t **out, wt_error *err)
{
    *out = NULL;
    double fv, fd, fD = 1, fm = 1;
    long cv = find_column(t, "velocity", WT_DIM_VELOCITY, &fv);
    long cd = find_column(t, "depth", WT_DIM_LENGTH, &fd);
    long cD = find_column(t, "diameter", WT_DIM_LENGTH, &fD);
    long cm = find_column(t, "mass", WT_DIM_MASS, &fm);
    if (cv < 0) return wt_error_set(err, WT_EINVAL, "", "no velocity column (velocity_fps or velocity_mps)");
    if (cd < 0) return wt_error_set(err, WT_EINVAL, "", "no depth column (depth_in or depth_m)");
    wt_status s = check_select(t, select, err);
    if (s != WT_OK) return s;

    size_t nr = wt_csv_rows(t), n = 0;
    double *v = malloc(nr * sizeof *v), *d = malloc(nr * sizeof *d), *geo = malloc(nr * sizeof *geo);
    double *res = malloc(nr * sizeof *res);
    size_t *row_of = malloc(nr * sizeof *row_of);
    if (!v || !d || !geo || !res || !row_of) {
        s = wt_error_set(err, WT_ENOMEM, "", "out of memory");
        goto done;
    }
    double D_r = NAN, m_r = NAN, rho_r = NAN;
    int scaled = cD >= 0;
    for (size_t r = 0; r < nr; r++) {
        if (!row_selected(t, r, select)) continue;
        if (number(wt_csv_cell(t, r, (size_t)cv), fv, &v[n]) != WT_OK ||
            number(wt_csv_cell(t, r, (size_t)cd), fd, &d[n]) != WT_OK) {
            s = wt_error_set(err, WT_EINVAL, "", "row %zu: velocity and depth must be numbers", r + 1);
            goto done;
        }
        geo[n] = 1.0;
        if (scaled) {
            double D, m = NAN;
            if (number(wt_csv_cell(t, r, (size_t)cD), fD, &D) != WT_OK || !(D > 0)) {
                s = wt_error_set(err, WT_EINVAL, "", "row %zu: diameter must be a positive number", r + 1);
                goto done;
            }
            if (cm >= 0 && *wt_csv_cell(t, r, (size_t)cm) &&
                (number(wt_csv_cell(t, r, (size_t)cm), fm, &m) != WT_OK || !(m > 0))) {
                s = wt_error_set(err, WT_EINVAL, "", "row %zu: mass must be a positive number", r + 1);
                goto done;
            }
            double vol = M_PI / 6.0 * D * D * D;
            if (n == 0) {
                if (!isfinite(m)) {
                    s = wt_error_set(err, WT_EINVAL, "", "row %zu: the first selected row needs a mass", r + 1);
                    goto done;
                }
                D_r = D;
                m_r = m;
                rho_r = m / vol;
            }
            if (!isfinite(m)) m = rho_r * vol;
            geo[n] = m_r / m * (D / D_r) * (D / D_r);
        }
        row_of[n++] = r;
    }
    wt_calib_result cr;
    s = wt__calib_fit(v, d, scaled ? geo : NULL, n, &cr, res, err);
    if (s != WT_OK) goto done;

    json_t *o = json_object();
    json_object_set_new(o, "alpha_mps2", json_real(cr.coef.alpha));
    json_object_set_new(o, "beta_per_s", json_real(cr.coef.beta));
    json_object_set_new(o, "gamma_per_m", json_real(cr.coef.gamma));
    json_object_set_new(o, "rms_residual_m", json_real(cr.rms_residual));
    json_object_set_new(o, "covariance", wt__json_mat3(cr.cov));
    json_object_set_new(o, "n_points", json_integer((json_int_t)n));
    json_object_set_new(o, "at_bound", json_pack("[bbb]", cr.at_bound[0], cr.at_bound[1], cr.at_bound[2]));
    if (scaled)
        json_object_set_new(o, "reference_projectile",
                            json_pack("{s:f,s:f}", "diameter_m", D_r, "mass_kg", m_r));
    json_object_set_new(o, "seed_units",
                        json_pack("{s:f,s:f,s:f,s:f}", "alpha_ft2ps2_per_in", cr.coef.alpha * WT_INCH / (WT_FOOT * WT_FOOT),
                                  "beta_ftps_per_in", cr.coef.beta * WT_INCH / WT_FOOT, "gamma_per_in",
                                  cr.coef.gamma * WT_INCH, "rms_residual_in", cr.rms_residual / WT_INCH));
    const wt_retard_expansion *e = &cr.implied;
    json_object_set_new(o, "expansion",
                        json_pack("{s:[ooo],s:[ooo],s:[ooo],s:[ooo]}", "implied_low", wt__json_number(e->a),
                                  wt__json_number(e->b), wt__json_number(e->c), "implied_high", wt__json_number(e->a_hi),
                                  wt__json_number(e->b_hi), wt__json_number(e->c_hi), "fitted_low",
                                  wt__json_number(cr.low_fit[0]), wt__json_number(cr.low_fit[1]),
                                  wt__json_number(cr.low_fit[2]), "fitted_high", wt__json_number(cr.high_fit[0]),
                                  wt__json_number(cr.high_fit[1]), wt__json_number(cr.high_fit[2])));
    json_t *pts = json_array();
    for (size_t i = 0; i < n; i++)
        json_array_append_new(pts, json_pack("{s:I,s:f,s:f,s:f,s:f}", "row", (json_int_t)row_of[i] + 1, "velocity_mps",
                                             v[i], "depth_m", d[i], "model_m", d[i] + res[i], "residual_m", res[i]));
    json_object_set_new(o, "points", pts);
    *out = o;
done:
    free(v);
    free(d);
    free(geo);
    free(res);
    free(row_of);
    return s;
}
