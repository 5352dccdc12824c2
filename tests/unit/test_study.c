/* test_study.c - studies: the document's errors by pointer, the designs (grid order, lazy and
 * reproducible members, Latin hypercube strata, Sobol' discrepancy), the calibration variable,
 * the member table's CSV round trip, and the estimators against known answers (Ishigami
 * indices, probit V50 recovery and interval coverage, binomial intervals, refusal on failure). */
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <gsl/gsl_qrng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "study_impl.h"
#include <wt/wt.h>

#define SPIN "{\"projectile\": {\"diameter\": \"0.25 in\", \"mass\": \"1.04 g\"}, \"impact\": {\"velocity\": \"1170 ft/s\", \"spin\": [0, 0, 0]}," \
             " \"outputs\": [\"penetration\"]}"
#define SPHERE "{\"projectile\": {\"diameter\": \"0.25 in\", \"mass\": \"1.04 g\"}, \"impact\": {\"velocity\": \"1170 ft/s\"}," \
               " \"target\": {\"layers\": [{\"material\": \"gelatin-20\", \"thickness\": \"4 in\"}]}, \"outputs\": [\"penetration\"]}"

static wt_study *parse(const char *text, wt_error *err)
{
    wt_study *s = NULL;
    wt_error_clear(err);
    wt_study_parse(text, strlen(text), &s, err);
    return s;
}

static void expect_error(const char *text, const char *path, const char *what)
{
    wt_error err;
    wt_study *s = parse(text, &err);
    CHECK(!s && !strcmp(err.path, path), "%s: error at %s (got '%s': %s)", what, path, err.path, err.message);
    wt_study_free(s);
}

static void test_errors(void)
{
    expect_error("{\"base\": " SPHERE ", \"variables\": [{\"path\": \"/impact/velocty\", \"values\": [\"300 ft/s\"]}],"
                 " \"design\": {\"kind\": \"grid\"}, \"responses\": [\"/penetration/depth_m\"]}",
                 "/variables/0/path", "a pointer naming no case field");
    expect_error("{\"base\": " SPHERE ", \"variables\": [{\"path\": \"/impact/velocity\", \"distribution\": {\"kind\": \"uniform\","
                 " \"low\": \"-100 m/s\", \"high\": \"100 m/s\"}}], \"design\": {\"kind\": \"random\", \"samples\": 10},"
                 " \"responses\": [\"/penetration/depth_m\"]}",
                 "/variables/0/distribution", "a distribution outside the field's range");
    expect_error("{\"base\": " SPHERE ", \"variables\": [{\"path\": \"/impact/velocity\", \"distribution\": {\"kind\": \"normal\","
                 " \"mean\": \"300 m/s\", \"sd\": \"0 m/s\"}}], \"design\": {\"kind\": \"random\", \"samples\": 10},"
                 " \"responses\": [\"/penetration/depth_m\"]}",
                 "/variables/0/distribution/sd", "sd must be > 0");
    expect_error("{\"base\": " SPHERE ", \"variables\": [{\"path\": \"/impact/velocity\", \"values\": [\"3 in\"]}],"
                 " \"design\": {\"kind\": \"grid\"}, \"responses\": [\"/penetration/depth_m\"]}",
                 "/variables/0/values", "a value of the wrong dimension");
    expect_error("{\"base\": " SPHERE ", \"variables\": [{\"path\": \"/impact/velocity\", \"distribution\": {\"kind\": \"uniform\","
                 " \"low\": \"100 m/s\", \"high\": \"200 m/s\"}}], \"design\": {\"kind\": \"saltelli\", \"samples\": 60000000},"
                 " \"responses\": [\"/penetration/depth_m\"]}",
                 "/design/samples", "too many members");
    expect_error("{\"base\": " SPHERE ", \"variables\": [{\"path\": \"/impact/velocity\", \"values\": [100, 200]}],"
                 " \"design\": {\"kind\": \"random\", \"samples\": 5}, \"responses\": [\"/penetration/depth_m\"],"
                 " \"analyses\": [{\"kind\": \"sobol\", \"response\": \"/penetration/depth_m\"}]}",
                 "/analyses/0/kind", "sobol needs the saltelli design");
    expect_error("{\"base\": " SPHERE ", \"variables\": [{\"path\": \"/impact/velocity\", \"values\": [100]}],"
                 " \"design\": {\"kind\": \"grid\"}, \"responses\": [\"/tract/s_m\"]}",
                 "/responses/0", "a response from an output the base does not ask for");
    expect_error("{\"base\": {\"projectile\": {\"diameter\": \"0.25 in\", \"mass\": \"1 g\"}, \"impact\": {\"velocity\": \"-3 m/s\"}},"
                 " \"variables\": [{\"path\": \"/impact/yaw\", \"values\": [0]}], \"design\": {\"kind\": \"grid\"},"
                 " \"responses\": [\"/penetration/depth_m\"]}",
                 "/base/impact/velocity", "an invalid base case");
    expect_error("{\"base\": " SPHERE ", \"variables\": [{\"path\": \"/impact/velocity\", \"distribution\": {\"kind\": \"uniform\","
                 " \"low\": 100, \"high\": 200}}], \"design\": {\"kind\": \"grid\"}, \"responses\": [\"/penetration/depth_m\"]}",
                 "/variables/0/distribution", "a distribution in a grid");
    expect_error("{\"base\": " SPHERE ", \"variables\": [{\"retardation\": {\"uncertainty\": \"calibration\"}}],"
                 " \"design\": {\"kind\": \"random\", \"samples\": 3}, \"responses\": [\"/penetration/depth_m\"]}",
                 "/variables/0/retardation", "a calibration variable without calibration points");
}

static void test_grid(void)
{
    wt_error err;
    wt_study *s = parse("{\"base\": " SPHERE ", \"variables\": [{\"path\": \"/impact/velocity\", \"values\": [\"300 ft/s\", \"600 ft/s\","
                        " \"900 ft/s\"]}, {\"path\": \"/impact/yaw\", \"range\": [\"0 deg\", \"9 deg\"], \"count\": 4}],"
                        " \"design\": {\"kind\": \"grid\"}, \"responses\": [\"/penetration/depth_m\", \"/penetration/outcome\"]}",
                        &err);
    CHECK(s != NULL, "grid study parses (%s)", err.message);
    if (!s) return;
    CHECK(wt_study_size(s) == 12 && wt_study_n_inputs(s) == 2, "3 x 4 grid has 12 members (%zu)", wt_study_size(s));
    double x[2];
    wt_study_member_inputs(s, 7, x);
    CHECK_REL(x[0], 600 * 0.3048, 1e-15, "grid member 7: second velocity (the first variable varies slowest)");
    CHECK_REL(x[1], 9 * M_PI / 180, 1e-14, "grid member 7: fourth yaw (the last variable varies fastest)");
    json_t *doc = wt_study_member_document(s, x);
    double v_member = NAN;
    const char *v_text = json_string_value(json_object_get(json_object_get(doc, "impact"), "velocity"));
    if (v_text) wt_quantity_parse(v_text, WT_DIM_VELOCITY, &v_member, NULL, 0);
    CHECK_REL(v_member, 600 * 0.3048, 1e-15, "the member document holds the velocity in SI with its unit (%s)",
              v_text ? v_text : "not a string");
    json_decref(doc);
    wt_case *c;
    wt_result *r = NULL;
    CHECK(wt_study_member_case(s, x, &c, &err) == WT_OK && wt_run(c, &r, NULL) == WT_OK, "grid member 7 runs");
    wt_study_value y[2];
    wt_study_responses(s, r ? wt_result_json(r) : NULL, y);
    CHECK(y[0].num > 0.01 && y[0].num < 0.3 && !strcmp(y[1].text, "stopped"), "responses: depth %g m, outcome '%s'", y[0].num, y[1].text);
    wt_result_free(r);
    wt_case_free(c);
    wt_study_free(s);
}

static wt_study *unit_square(const char *design, size_t n, unsigned seed, size_t dims)
{
    char text[2048], vars[1024] = "";
    for (size_t j = 0; j < dims; j++)
        snprintf(vars + strlen(vars), sizeof vars - strlen(vars), "%s{\"path\": \"/impact/spin/%zu\", \"distribution\": {\"kind\":"
                 " \"uniform\", \"low\": 0, \"high\": 1}}", j ? "," : "", j);
    snprintf(text, sizeof text, "{\"base\": " SPIN ", \"variables\": [%s], \"design\": {\"kind\": \"%s\", \"samples\": %zu, \"seed\": %u},"
             " \"responses\": [\"/penetration/depth_m\"]}", vars, design, n, seed);
    wt_error err;
    wt_study *s = parse(text, &err);
    CHECK(s != NULL, "%s design over the unit cube parses (%s)", design, err.message);
    return s;
}

/* Warnock's formula for the L2-star discrepancy of n points in [0,1]^d. */
static double l2_star(const double *x, size_t n, size_t d)
{
    double t1 = 0, t2 = 0;
    for (size_t i = 0; i < n; i++) {
        double p = 1;
        for (size_t k = 0; k < d; k++) p *= 1 - x[i * d + k] * x[i * d + k];
        t1 += p;
        for (size_t j = 0; j < n; j++) {
            double q = 1;
            for (size_t k = 0; k < d; k++) q *= 1 - fmax(x[i * d + k], x[j * d + k]);
            t2 += q;
        }
    }
    return sqrt(pow(3, -(double)d) - pow(2, 1 - (double)d) / (double)n * t1 + t2 / ((double)n * (double)n));
}

static double *draw_all(const wt_study *s)
{
    size_t n = wt_study_size(s), d = wt_study_n_inputs(s), i;
    double *x = malloc(n * d * sizeof *x), buf[8];
    wt_study_cursor *c;
    wt_study_cursor_create(s, 0, &c);
    while (wt_study_cursor_next(c, &i, buf)) memcpy(x + i * d, buf, d * sizeof *buf);
    wt_study_cursor_free(c);
    return x;
}

static void test_designs(void)
{
    const size_t n = 1000;
    wt_study *lhs = unit_square("lhs", n, 11, 3), *rnd = unit_square("random", 1024, 5, 2), *sob = unit_square("sobol", 1024, 5, 2);
    if (!lhs || !rnd || !sob) return;
    double *x = draw_all(lhs);
    int strata_ok = 1;
    for (size_t k = 0; k < 3; k++) {
        char *seen = calloc(n, 1);
        for (size_t i = 0; i < n; i++) {
            size_t b = (size_t)floor(x[i * 3 + k] * (double)n);
            if (b >= n || seen[b]++) strata_ok = 0;
        }
        free(seen);
    }
    CHECK(strata_ok, "Latin hypercube: each of the 1000 strata of each of 3 variables holds exactly one member");
    double one[3];
    wt_study_member_inputs(lhs, 637, one);
    CHECK(!memcmp(one, x + 637 * 3, sizeof one), "member 637 computed alone equals the cursor's (bit for bit)");
    free(x);
    double *xr = draw_all(rnd), *xs = draw_all(sob);
    double dr = l2_star(xr, 1024, 2), ds = l2_star(xs, 1024, 2), expect_r = sqrt((0.25 - 1.0 / 9) / 1024);
    CHECK(dr > 0.5 * expect_r && dr < 2 * expect_r, "random design: L2-star discrepancy %.2e near its expectation %.2e", dr, expect_r);
    CHECK(ds < 0.15 * expect_r, "Sobol' design: L2-star discrepancy %.2e below 0.15 x random's %.2e", ds, expect_r);
    double xs2[2];
    wt_study_member_inputs(sob, 700, xs2);
    CHECK(!memcmp(xs2, xs + 1400, sizeof xs2), "Sobol' member 700 alone equals the cursor's");
    wt_study *rnd2 = unit_square("random", 1024, 6, 2);
    double *xr2 = rnd2 ? draw_all(rnd2) : NULL;
    CHECK(xr2 && memcmp(xr, xr2, 1024 * 2 * sizeof *xr), "another seed draws other members");
    free(xr);
    free(xr2);
    free(xs);
    wt_study_free(lhs);
    wt_study_free(rnd);
    wt_study_free(rnd2);
    wt_study_free(sob);
}

/* Ishigami function (Ishigami and Homma 1990), a = 7, b = 0.1, on [-pi, pi]^3. */
static double ishigami(const double *x) { return sin(x[0]) + 7 * pow(sin(x[1]), 2) + 0.1 * pow(x[2], 4) * sin(x[0]); }

static void test_ishigami(void)
{
    const char *text = "{\"base\": " SPIN ", \"variables\": ["
                       "{\"path\": \"/impact/spin/0\", \"distribution\": {\"kind\": \"uniform\", \"low\": -3.141592653589793, \"high\": 3.141592653589793}},"
                       "{\"path\": \"/impact/spin/1\", \"distribution\": {\"kind\": \"uniform\", \"low\": -3.141592653589793, \"high\": 3.141592653589793}},"
                       "{\"path\": \"/impact/spin/2\", \"distribution\": {\"kind\": \"uniform\", \"low\": -3.141592653589793, \"high\": 3.141592653589793}}],"
                       " \"design\": {\"kind\": \"saltelli\", \"samples\": 16384, \"seed\": 3}, \"responses\": [\"/penetration/depth_m\"],"
                       " \"analyses\": [{\"kind\": \"sobol\", \"response\": \"/penetration/depth_m\", \"bootstrap\": 300}]}";
    wt_error err;
    wt_study *s = parse(text, &err);
    CHECK(s && wt_study_size(s) == 16384 * 5, "Saltelli design of N = 2^14 over 3 inputs: N (d + 2) members (%s)", err.message);
    if (!s) return;
    wt_study_table *t;
    wt_study_table_create(s, &t);
    wt_study_cursor *c;
    wt_study_cursor_create(s, 0, &c);
    size_t i;
    double x[3];
    while (wt_study_cursor_next(c, &i, x)) {
        wt_study_value y = {ishigami(x), ""};
        wt_study_table_set(t, i, WT_MEMBER_SUCCEEDED, x, &y);
    }
    wt_study_cursor_free(c);
    json_t *an = wt_study_analyze(t);
    json_t *ind = json_object_get(json_array_get(json_object_get(an, "analyses"), 0), "indices");
    double pi4 = pow(M_PI, 4), V = 49.0 / 8 + 0.1 * pi4 / 5 + 0.01 * pi4 * pi4 / 18 + 0.5;
    double S[3] = {0.5 * pow(1 + 0.1 * pi4 / 5, 2) / V, 49.0 / 8 / V, 0};
    double ST[3] = {(0.5 * pow(1 + 0.1 * pi4 / 5, 2) + 8 * 0.01 * pi4 * pi4 / 225) / V, 49.0 / 8 / V, 8 * 0.01 * pi4 * pi4 / 225 / V};
    const char *names[3] = {"/impact/spin/0", "/impact/spin/1", "/impact/spin/2"};
    for (int j = 0; j < 3; j++) {
        json_t *e = json_object_get(ind, names[j]);
        double f = json_number_value(json_object_get(e, "first")), tt = json_number_value(json_object_get(e, "total"));
        json_t *fc = json_object_get(e, "first_ci95"), *tc = json_object_get(e, "total_ci95");
        double f0 = json_number_value(json_array_get(fc, 0)), f1 = json_number_value(json_array_get(fc, 1));
        double t0 = json_number_value(json_array_get(tc, 0)), t1 = json_number_value(json_array_get(tc, 1));
        CHECK(S[j] >= f0 && S[j] <= f1, "Ishigami S%d = %.4f within the bootstrap interval [%.4f, %.4f] (estimate %.4f)", j + 1, S[j], f0, f1, f);
        CHECK(ST[j] >= t0 && ST[j] <= t1, "Ishigami ST%d = %.4f within the bootstrap interval [%.4f, %.4f] (estimate %.4f)", j + 1, ST[j], t0, t1, tt);
        CHECK(f1 - f0 < 0.05 && t1 - t0 < 0.05, "Ishigami index %d: intervals narrower than 0.05 at N = 2^14", j + 1);
    }
    json_decref(an);
    /* one failed member: the indices are refused, not computed over the rest */
    double x0[3];
    wt_study_member_inputs(s, 123, x0);
    wt_study_table_set(t, 123, WT_MEMBER_FAILED, x0, NULL);
    an = wt_study_analyze(t);
    json_t *e = json_object_get(json_array_get(json_object_get(an, "analyses"), 0), "error");
    CHECK(e && !strcmp(json_string_value(json_object_get(e, "code")), "biased"), "one failed member: the Sobol' analysis is refused as biased");
    json_decref(an);
    wt_study_table_free(t);
    wt_study_free(s);
}

/* Bernoulli trials of a known probit: V50 and sigma recovered, 95 % intervals cover ~95 %. */
static void test_probit(void)
{
    const double v50 = 300, sigma = 25;
    const int reps = 400, n = 120;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    double v[120], est[400], sig[400];
    int y[120], cover_f = 0, cover_lr = 0, cover_s = 0, fits = 0;
    for (int k = 0; k < reps; k++) {
        gsl_rng_set(r, 1000 + (unsigned long)k);
        for (int i = 0; i < n; i++) {
            v[i] = 220 + 160 * gsl_rng_uniform(r);
            y[i] = gsl_rng_uniform(r) < gsl_cdf_ugaussian_P((v[i] - v50) / sigma);
        }
        wt_v50_fit f;
        char why[256];
        if (wt__v50_mle(v, y, n, 0, &f, why, sizeof why) != WT_OK) continue;
        est[fits] = f.v50;
        sig[fits++] = f.sigma;
        cover_f += f.ci_fisher[0] <= v50 && v50 <= f.ci_fisher[1];
        cover_lr += f.ci_lr[0] <= v50 && v50 <= f.ci_lr[1];
        cover_s += f.sigma_ci[0] <= sigma && sigma <= f.sigma_ci[1];
    }
    gsl_rng_free(r);
    CHECK(fits == reps, "every simulated series fits (%d of %d)", fits, reps);
    gsl_sort(sig, 1, (size_t)fits);
    double m = gsl_stats_mean(est, 1, (size_t)fits), ms = gsl_stats_median_from_sorted_data(sig, 1, (size_t)fits);
    CHECK_ABS(m, v50, 1.5, "probit V50 recovered: mean of %d fits %.2f m/s (true 300)", fits, m);
    CHECK_ABS(ms, sigma, 3.0, "probit sigma recovered (median of the fits' %.2f, true 25)", ms);
    /* binomial sd of the coverage over 400 series: 1.1 %; allow 3 sd */
    CHECK_ABS((double)cover_f / fits, 0.95, 0.033, "Fisher 95 %% interval of V50 covers %.3f of %d series", (double)cover_f / fits, fits);
    CHECK_ABS((double)cover_lr / fits, 0.95, 0.033, "likelihood-ratio 95 %% interval of V50 covers %.3f", (double)cover_lr / fits);
    CHECK_ABS((double)cover_s / fits, 0.95, 0.04, "95 %% interval of sigma covers %.3f", (double)cover_s / fits);
    double vs[4] = {100, 200, 300, 400};
    int ys[4] = {0, 0, 1, 1};
    wt_v50_fit f;
    char why[256];
    CHECK(wt__v50_mle(vs, ys, 4, 0, &f, why, sizeof why) == WT_ENOCONV, "complete separation: no fit (%s)", why);
}

static void test_binomial(void)
{
    double w[2], cp[2];
    wt__binomial_interval(3, 10, 0, w);
    wt__binomial_interval(3, 10, 1, cp);
    /* reference values: Wilson (1927) score interval and Clopper-Pearson from R's binom.test */
    CHECK_ABS(w[0], 0.10779, 5e-5, "Wilson interval of 3/10, low end %.5f", w[0]);
    CHECK_ABS(w[1], 0.60322, 5e-5, "Wilson interval of 3/10, high end %.5f", w[1]);
    CHECK_ABS(cp[0], 0.06674, 5e-5, "Clopper-Pearson interval of 3/10, low end %.5f", cp[0]);
    CHECK_ABS(cp[1], 0.65245, 5e-5, "Clopper-Pearson interval of 3/10, high end %.5f", cp[1]);
}

static void test_table_and_calibration(void)
{
    FILE *f = fopen("clients/examples/sphere-calibrated.json", "r");
    char base[4096];
    size_t len = f ? fread(base, 1, sizeof base - 1, f) : 0;
    if (f) fclose(f);
    base[len] = 0;
    CHECK(len > 0, "the calibrated example case is readable");
    size_t cap = len + 1024;
    char *text = malloc(cap);
    snprintf(text, cap, "{\"base\": %s, \"variables\": [{\"retardation\": {\"uncertainty\": \"calibration\"}},"
             " {\"path\": \"/impact/velocity\", \"distribution\": {\"kind\": \"triangular\", \"low\": \"900 ft/s\", \"mode\": \"1000 ft/s\", \"high\": \"1200 ft/s\"}}],"
             " \"design\": {\"kind\": \"random\", \"samples\": 4000, \"seed\": 9}, \"responses\": [\"/penetration/depth_m\", \"/penetration/outcome\"],"
             " \"analyses\": [{\"kind\": \"statistics\"}, {\"kind\": \"probability\", \"response\": \"/penetration/outcome\", \"equals\": \"stopped\"}]}", base);
    wt_error err;
    wt_study *s = parse(text, &err);
    free(text);
    CHECK(s && wt_study_n_inputs(s) == 4, "calibration variable: three input columns and the velocity (%s)", err.message);
    if (!s) return;
    const wt_study_var *cv = &s->vars[0];
    double *x = draw_all(s), mean[3] = {0, 0, 0}, cov11 = 0;
    size_t n = wt_study_size(s), neg = 0;
    for (size_t i = 0; i < n; i++)
        for (int a = 0; a < 3; a++) {
            mean[a] += x[i * 4 + a] / (double)n;
            neg += x[i * 4 + a] < 0;
        }
    for (size_t i = 0; i < n; i++) cov11 += pow(x[i * 4 + 2] - mean[2], 2) / (double)(n - 1);
    double var11 = 0;
    for (int c = 0; c < 3; c++) var11 += cv->cal_chol[2][c] * cv->cal_chol[2][c];
    CHECK(neg == 0, "drawn coefficients are never negative");
    CHECK_ABS(mean[2], cv->cal_mean[2], 4 * sqrt(var11 / (double)n), "mean gamma of 4000 draws %.4g near the fit's %.4g (sd %.3g)", mean[2], cv->cal_mean[2], sqrt(var11));
    CHECK_REL(cov11, var11, 0.1, "variance of gamma %.4g near the fit's covariance %.4g", cov11, var11);
    /* a table of 300 members run for real, written as CSV and read back */
    wt_study_table *t, *t2;
    wt_study_table_create(s, &t);
    wt_study_table_create(s, &t2);
    char *buf = NULL;
    size_t blen = 0;
    FILE *m = open_memstream(&buf, &blen);
    wt_study_csv_header(s, m);
    for (size_t i = 0; i < 300; i++) {
        wt_case *c;
        wt_result *r = NULL;
        int ok = wt_study_member_case(s, x + i * 4, &c, &err) == WT_OK && wt_run(c, &r, NULL) == WT_OK;
        wt_study_value y[2];
        wt_study_responses(s, r ? wt_result_json(r) : NULL, y);
        wt_study_table_set(t, i, ok ? WT_MEMBER_SUCCEEDED : WT_MEMBER_FAILED, x + i * 4, y);
        wt_study_csv_row(t, i, NULL, m);
        wt_result_free(r);
        wt_case_free(c);
    }
    fclose(m);
    size_t done;
    wt_error_clear(&err);
    wt_status ls = wt_study_table_load_csv(t2, buf, blen, &done, &err);
    CHECK(ls == WT_OK && done == 300, "the CSV table reads back: %zu rows (%s)", done, err.message);
    CHECK(!memcmp(t->x, t2->x, 300 * 4 * sizeof *t->x) && !memcmp(t->y, t2->y, 300 * 2 * sizeof *t->y), "inputs and responses read back bit for bit");
    json_t *a1 = wt_study_analyze(t), *a2 = wt_study_analyze(t2);
    CHECK(json_equal(a1, a2), "the analysis of the table read back equals the original's");
    json_t *p = json_array_get(json_object_get(a1, "analyses"), 1);
    CHECK(json_is_number(json_object_get(p, "p")) && json_is_false(json_object_get(p, "complete")), "probability of 'stopped' over the 300 done, marked incomplete");
    json_decref(a1);
    json_decref(a2);
    free(buf);
    free(x);
    wt_study_table_free(t);
    wt_study_table_free(t2);
    wt_study_free(s);
}

static wt_study *sobol_square(unsigned seed, const char *scramble)
{
    char text[2048];
    snprintf(text, sizeof text, "{\"base\": " SPIN ", \"variables\": [{\"path\": \"/impact/spin/0\", \"distribution\": {\"kind\": \"uniform\","
             " \"low\": 0, \"high\": 1}}, {\"path\": \"/impact/spin/1\", \"distribution\": {\"kind\": \"uniform\", \"low\": 0, \"high\": 1}}],"
             " \"design\": {\"kind\": \"sobol\", \"samples\": 1024, \"seed\": %u%s%s%s}, \"responses\": [\"/penetration/depth_m\"]}", seed,
             scramble ? ", \"scramble\": \"" : "", scramble ? scramble : "", scramble ? "\"" : "");
    wt_error err;
    wt_study *st = parse(text, &err);
    CHECK(st != NULL, "sobol design (scramble %s) parses (%s)", scramble ? scramble : "default", err.message);
    return st;
}

/* 1024 points of a 2-D Sobol' net: each of the 32 x 32 cells of side 1/32 holds one, and each
 * 1/1024 stratum of each coordinate holds one (a digital shift keeps both). */
static int net_ok(const double *x)
{
    char cell[1024] = {0}, s0[1024] = {0}, s1[1024] = {0};
    for (size_t i = 0; i < 1024; i++) {
        size_t a = (size_t)(x[2 * i] * 32), b = (size_t)(x[2 * i + 1] * 32), c0 = (size_t)(x[2 * i] * 1024), c1 = (size_t)(x[2 * i + 1] * 1024);
        if (a >= 32 || b >= 32 || c0 >= 1024 || c1 >= 1024 || cell[a * 32 + b]++ || s0[c0]++ || s1[c1]++) return 0;
    }
    return 1;
}

static void test_scramble(void)
{
    wt_study *a = sobol_square(5, NULL), *b = sobol_square(6, "digital_shift"), *u = sobol_square(5, "none"), *v = sobol_square(6, "none");
    if (!a || !b || !u || !v) return;
    double *xa = draw_all(a), *xb = draw_all(b), *xu = draw_all(u), *xv = draw_all(v);
    CHECK(strstr(wt_study_generator(a), "digital shift") != NULL, "the default Sobol' design is scrambled (%s)", wt_study_generator(a));
    CHECK(net_ok(xa) && net_ok(xb), "scrambled: 1024 points stay a (0, 10, 2)-net (one a 1/32 x 1/32 cell, one a 1/1024 stratum)");
    CHECK(memcmp(xa, xb, 1024 * 2 * sizeof *xa) != 0, "scrambled: seeds 5 and 6 give other points");
    CHECK(memcmp(xu, xv, 1024 * 2 * sizeof *xu) == 0, "scramble none: every seed gives GSL's sequence");
    gsl_qrng *q = gsl_qrng_alloc(gsl_qrng_sobol, 2);
    double g[2];
    gsl_qrng_get(q, g); /* GSL's first point, (1/2, 1/2): the origin is never returned */
    gsl_qrng_free(q);
    CHECK(xu[0] == g[0] && xu[1] == g[1], "scramble none: member 0 is GSL's first point (%g, %g), the origin skipped", xu[0], xu[1]);
    CHECK(!net_ok(xu), "scramble none: 1024 points from GSL's first are not a net (the origin missing)");
    double one[2];
    wt_study_member_inputs(a, 777, one);
    CHECK(!memcmp(one, xa + 2 * 777, sizeof one), "scrambled member 777 alone equals the cursor's");
    free(xa);
    free(xb);
    free(xu);
    free(xv);
    wt_study_free(a);
    wt_study_free(b);
    wt_study_free(u);
    wt_study_free(v);
}

int main(void)
{
    wt_init();
    test_errors();
    test_grid();
    test_designs();
    test_scramble();
    test_ishigami();
    test_probit();
    test_binomial();
    test_table_and_calibration();
    return check_done();
}
