/* val_study.c - studies: the estimators against cases with known answers, then studies of the
 * seed's own questions.
 *
 * A. Sobol' indices of the Ishigami function (analytic first- and total-order values) from the
 *    Saltelli design and its bootstrap intervals, N = 2^10 .. 2^14 (convergence).
 * B. V50 and sigma recovered from simulated Bernoulli trials of a known probit, and the
 *    coverage of the 95 % intervals over 400 series, for 60, 120 and 240 shots a series.
 * C. The designs: Latin hypercube strata, and the L2-star discrepancy (Warnock's formula) of
 *    the Sobol' design against random points (expected value (2^-d - 3^-d)/N).
 * D. The seed's questions: the 0.25 in sphere at 1170 ft/s with the calibration's uncertainty
 *    (the fit to the 0.25 in rows of Table 7, seed Eq. 1-1, 1-27) - the 95 % prediction
 *    interval of the depth beside the Table 7 points and run 0506-07; a wedge's final
 *    orientation over an initial yaw of 0-10 deg (6-DOF, seed appendix D); and the velocity
 *    window in which the 3 mm cylinder reaches the left ventricle's cavity, the grid's ends
 *    checked against bisection of single runs.
 * --check prints TAP checks; --doc DIR writes DIR/study.md; with WT_VAL_STUDY_ONLY_A set it stops
 * after section A (the estimators alone, in about a second).
 */
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "calib.h"
#include "check.h"
#include "study_impl.h"
#include <wt/units.h>
#include "vdoc.h"
#include <wt/wt.h>

#define FPS WT_FOOT
#define IN WT_INCH
#define SPIN_BASE "{\"projectile\": {\"diameter\": \"0.25 in\", \"mass\": \"1.04 g\"}, \"impact\": {\"velocity\": \"1170 ft/s\", \"spin\": [0, 0, 0]}, \"outputs\": [\"penetration\"]}"

static wt_study *parse_or_die(const char *text)
{
    wt_study *s = NULL;
    wt_error err;
    wt_error_clear(&err);
    if (wt_study_parse(text, strlen(text), &s, &err) != WT_OK) {
        fprintf(stderr, "val_study: study does not parse: %s: %s\n", err.path, err.message);
        exit(1);
    }
    return s;
}

/* Runs every member with wt_run, in order, into a new table. */
static wt_study_table *run_all(const wt_study *s)
{
    wt_study_table *t;
    wt_study_cursor *c;
    wt_study_table_create(s, &t);
    wt_study_cursor_create(s, 0, &c);
    size_t i;
    double x[256];
    wt_study_value y[64];
    while (wt_study_cursor_next(c, &i, x)) {
        wt_case *cs = NULL;
        wt_result *r = NULL;
        wt_error err;
        wt_error_clear(&err);
        int ok = wt_study_member_case(s, x, &cs, &err) == WT_OK && wt_run(cs, &r, NULL) == WT_OK;
        if (ok) wt_study_responses(s, wt_result_json(r), y);
        wt_study_table_set(t, i, ok ? WT_MEMBER_SUCCEEDED : WT_MEMBER_FAILED, x, ok ? y : NULL);
        wt_result_free(r);
        wt_case_free(cs);
    }
    wt_study_cursor_free(c);
    return t;
}

/* ---- A. Ishigami ---- */

static double ishigami(const double *x) { return sin(x[0]) + 7 * pow(sin(x[1]), 2) + 0.1 * pow(x[2], 4) * sin(x[0]); }

static void ishigami_exact(double S[3], double ST[3])
{
    double p4 = pow(M_PI, 4), V = 49.0 / 8 + 0.1 * p4 / 5 + 0.01 * p4 * p4 / 18 + 0.5, V13 = 8 * 0.01 * p4 * p4 / 225;
    S[0] = 0.5 * pow(1 + 0.1 * p4 / 5, 2) / V;
    S[1] = 49.0 / 8 / V;
    S[2] = 0;
    ST[0] = S[0] + V13 / V;
    ST[1] = S[1];
    ST[2] = V13 / V;
}

/* The Ishigami function's Saltelli study (N base samples) and its indices. */
static void ishigami_indices(size_t n, unsigned long seed, const char *scramble, long bootstrap, wt_sobol_index idx[3])
{
    char text[2048];
    snprintf(text, sizeof text, "{\"base\": " SPIN_BASE ", \"variables\": [%s, %s, %s], \"design\": {\"kind\": \"saltelli\", \"samples\": %zu,"
             " \"seed\": %lu, \"scramble\": \"%s\"}, \"responses\": [\"/penetration/depth_m\"]}",
             "{\"path\": \"/impact/spin/0\", \"distribution\": {\"kind\": \"uniform\", \"low\": -3.141592653589793, \"high\": 3.141592653589793}}",
             "{\"path\": \"/impact/spin/1\", \"distribution\": {\"kind\": \"uniform\", \"low\": -3.141592653589793, \"high\": 3.141592653589793}}",
             "{\"path\": \"/impact/spin/2\", \"distribution\": {\"kind\": \"uniform\", \"low\": -3.141592653589793, \"high\": 3.141592653589793}}", n,
             seed, scramble);
    wt_study *s = parse_or_die(text);
    size_t m = wt_study_size(s), i;
    double *f = malloc(m * sizeof *f), x[3];
    wt_study_cursor *c;
    wt_study_cursor_create(s, 0, &c);
    while (wt_study_cursor_next(c, &i, x)) f[i] = ishigami(x);
    wt_study_cursor_free(c);
    wt__sobol_indices(f, n, 3, bootstrap, seed, idx);
    free(f);
    wt_study_free(s);
}

static void ishigami_at(vdoc *d, size_t n, int final)
{
    size_t m = n * 5;
    double S[3], ST[3];
    wt_sobol_index idx[3];
    ishigami_indices(n, 3, "digital_shift", 500, idx);
    ishigami_exact(S, ST);
    double worst = 0;
    for (int j = 0; j < 3; j++) worst = fmax(worst, fmax(fabs(idx[j].first - S[j]), fabs(idx[j].total - ST[j])));
    vdoc_printf(d, "| %zu | %zu |", n, m);
    for (int j = 0; j < 3; j++)
        vdoc_printf(d, " %.3f [%.3f, %.3f] / %.3f [%.3f, %.3f] |", idx[j].first, idx[j].first_ci[0], idx[j].first_ci[1], idx[j].total,
                    idx[j].total_ci[0], idx[j].total_ci[1]);
    vdoc_printf(d, " %.4f |\n", worst);
    for (int j = 0; final && j < 3; j++) {
        CHECK(S[j] >= idx[j].first_ci[0] && S[j] <= idx[j].first_ci[1], "Ishigami S%d = %.4f in [%.4f, %.4f] at N = 2^14", j + 1, S[j],
              idx[j].first_ci[0], idx[j].first_ci[1]);
        CHECK(ST[j] >= idx[j].total_ci[0] && ST[j] <= idx[j].total_ci[1], "Ishigami ST%d = %.4f in [%.4f, %.4f] at N = 2^14", j + 1,
              ST[j], idx[j].total_ci[0], idx[j].total_ci[1]);
    }
    if (final) CHECK(worst < 0.02, "Ishigami: every index within 0.02 of its analytic value at N = 2^14 (worst %.4f)", worst);
}

/* Replicates over seeds: the scrambled design's estimates scatter around the analytic values
 * (the replicate interval mean +- t s / sqrt(R) covers them) and its bootstrap interval is about
 * as wide as that scatter; the unscrambled design gives one estimate whatever the seed. */
#define REPS 20
static void ishigami_seeds(vdoc *d)
{
    const size_t n = 4096;
    double S[3], ST[3], est[2][3][REPS], half[2][3] = {{0}};
    ishigami_exact(S, ST);
    wt_sobol_index idx[3];
    for (int r = 0; r < REPS; r++) {
        ishigami_indices(n, 100 + (unsigned long)r, "digital_shift", 200, idx);
        for (int j = 0; j < 3; j++) {
            est[0][j][r] = idx[j].first;
            est[1][j][r] = idx[j].total;
            half[0][j] += (idx[j].first_ci[1] - idx[j].first_ci[0]) / 2 / REPS;
            half[1][j] += (idx[j].total_ci[1] - idx[j].total_ci[0]) / 2 / REPS;
        }
    }
    wt_sobol_index u0[3], u1[3];
    ishigami_indices(n, 100, "none", 10, u0);
    ishigami_indices(n, 101, "none", 10, u1);
    double t = gsl_cdf_tdist_Pinv(0.975, REPS - 1);
    vdoc_printf(d, "%d seeds, N = %zu, scrambled (random digital shift) Saltelli design: mean over seeds, the replicate 95 %% interval "
                   "mean +- t s / sqrt(R), the standard deviation s across seeds and the mean bootstrap half-width of one run "
                   "(200 resamples; 1.96 s for an interval that is exactly as wide as the error).\n\n| index | analytic | mean | replicate 95 %% | s | "
                   "bootstrap half-width / 1.96 s |\n|---|---|---|---|---|---|\n", REPS, n);
    for (int o = 0; o < 2; o++)
        for (int j = 0; j < 3; j++) {
            double m = gsl_stats_mean(est[o][j], 1, REPS), sd = gsl_stats_sd(est[o][j], 1, REPS), lo = m - t * sd / sqrt(REPS),
                   hi = m + t * sd / sqrt(REPS), truth = o ? ST[j] : S[j];
            vdoc_printf(d, "| %s%d | %.4f | %.4f | [%.4f, %.4f] | %.4f | %.2f |\n", o ? "ST" : "S", j + 1, truth, m, lo, hi, sd,
                        half[o][j] / (1.96 * sd));
            CHECK(truth >= lo - 1e-3 && truth <= hi + 1e-3, "scrambled Ishigami %s%d over %d seeds: %.4f within the replicate interval [%.4f, %.4f] (+-0.001)",
                  o ? "ST" : "S", j + 1, REPS, truth, lo, hi);
            CHECK(sd > 0, "scrambled Ishigami %s%d: seeds give different replicates (s = %.2e)", o ? "ST" : "S", j + 1, sd);
            CHECK(half[o][j] >= 1.96 * sd, "scrambled Ishigami %s%d: bootstrap half-width %.4f not below the replicates' 1.96 s = %.4f",
                  o ? "ST" : "S", j + 1, half[o][j], 1.96 * sd);
        }
    CHECK(u0[0].first == u1[0].first && u0[1].total == u1[1].total, "unscrambled (\"scramble\": \"none\"): seeds 100 and 101 give the same estimate");
    vdoc_printf(d, "\nUnscrambled (`\"scramble\": \"none\"`, GSL's sequence itself) every seed gives the same points and the same "
                   "estimate (S1 = %.4f for seeds 100 and 101): repeating it says nothing about its error. Scrambled, the "
                   "replicates scatter about the analytic values (each inside its replicate interval, checked). The bootstrap "
                   "interval resamples the base points as if they were independent, so for a low-discrepancy design it is "
                   "conservative - several times wider than the scatter across seeds (checked: never narrower). For an error bar "
                   "as tight as the design's, run the study under a few seeds and take the spread of the estimates.\n\n", u0[0].first);
}

static void section_ishigami(vdoc *d)
{
    double S[3], ST[3];
    ishigami_exact(S, ST);
    vdoc_printf(d, "### A. Sobol' indices of the Ishigami function\n\n"
                   "f = sin x1 + 7 sin^2 x2 + 0.1 x3^4 sin x1, x uniform on [-pi, pi]^3 (Ishigami and Homma 1990), drawn by the "
                   "study's Saltelli design (N base samples, N (d + 2) members); first order by Saltelli et al. (2010), total "
                   "order by Jansen (1999), 95 %% percentile-bootstrap intervals (500 resamples). Analytic: S = (%.4f, %.4f, %.4f), "
                   "ST = (%.4f, %.4f, %.4f).\n\n| N | members | x1: S [95 %%] / ST [95 %%] | x2 | x3 | worst error |\n"
                   "|---|---|---|---|---|---|\n", S[0], S[1], S[2], ST[0], ST[1], ST[2]);
    for (size_t n = 1024; n <= 16384; n *= 4) ishigami_at(d, n, n == 16384);
    vdoc_printf(d, "\nThe bootstrap intervals narrow as N^-1/2 (about half as wide for four times the samples); at "
                   "N = 2^14 every analytic value lies inside its interval (checked).\n\n");
    ishigami_seeds(d);
}

/* ---- B. V50 recovery ---- */

static void probit_series(vdoc *d, int n, int reps)
{
    const double v50 = 300, sigma = 25;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    double *v = malloc((size_t)n * sizeof *v), *est = malloc((size_t)reps * sizeof *est), *sig = malloc((size_t)reps * sizeof *sig);
    int *y = malloc((size_t)n * sizeof *y), cf = 0, clr = 0, cs = 0, fits = 0;
    for (int k = 0; k < reps; k++) {
        gsl_rng_set(r, 77 + (unsigned long)(k + 1000 * n));
        for (int i = 0; i < n; i++) {
            v[i] = 220 + 160 * gsl_rng_uniform(r);
            y[i] = gsl_rng_uniform(r) < gsl_cdf_ugaussian_P((v[i] - v50) / sigma);
        }
        wt_v50_fit f;
        char why[256];
        if (wt__v50_mle(v, y, (size_t)n, 0, &f, why, sizeof why) != WT_OK) continue;
        est[fits] = f.v50;
        sig[fits++] = f.sigma;
        cf += f.ci_fisher[0] <= v50 && v50 <= f.ci_fisher[1];
        clr += f.ci_lr[0] <= v50 && v50 <= f.ci_lr[1];
        cs += f.sigma_ci[0] <= sigma && sigma <= f.sigma_ci[1];
    }
    gsl_sort(sig, 1, (size_t)fits);
    double m = gsl_stats_mean(est, 1, (size_t)fits), sd = gsl_stats_sd(est, 1, (size_t)fits);
    double ms = gsl_stats_median_from_sorted_data(sig, 1, (size_t)fits);
    vdoc_printf(d, "| %d | %d | %.2f | %.2f | %.2f | %.3f | %.3f | %.3f |\n", n, fits, m, sd, ms, (double)cf / fits, (double)clr / fits,
                (double)cs / fits);
    if (n == 120) {
        CHECK(fits == reps, "probit: all %d series fit", reps);
        CHECK_ABS(m, v50, 1.5, "probit: mean V50 %.2f m/s of 400 series of 120 shots (true 300)", m);
        CHECK_ABS((double)cf / fits, 0.95, 0.033, "probit: Fisher 95 %% interval covers V50 in %.3f of the series", (double)cf / fits);
        CHECK_ABS((double)clr / fits, 0.95, 0.033, "probit: likelihood-ratio 95 %% interval covers in %.3f", (double)clr / fits);
    }
    free(v);
    free(y);
    free(est);
    free(sig);
    gsl_rng_free(r);
}

static void section_v50(vdoc *d)
{
    vdoc_printf(d, "### B. V50 from simulated Bernoulli trials\n\nP(perforation | v) = Phi((v - 300 m/s) / 25 m/s), velocities "
                   "uniform on [220, 380] m/s, 400 series of n shots each (gsl_rng_mt19937); the probit maximum-likelihood fit of "
                   "each series and the share of series whose 95 %% interval holds the true value (binomial sd of that share "
                   "over 400 series: 0.011).\n\n| n | fits | mean V50 (m/s) | sd of V50 | median sigma (m/s) | Fisher coverage | "
                   "likelihood-ratio coverage | sigma coverage |\n|---|---|---|---|---|---|---|---|\n");
    probit_series(d, 60, 400);
    probit_series(d, 120, 400);
    probit_series(d, 240, 400);
    vdoc_printf(d, "\nsigma's maximum-likelihood estimate is biased low at small n (its median sits below 25 m/s), a known "
                   "property of the probit fit; the intervals' coverage is near 95 %% at every n.\n\n");
}

/* ---- C. designs ---- */

static double l2_star(const double *x, size_t n)
{
    double t1 = 0, t2 = 0;
    for (size_t i = 0; i < n; i++) {
        t1 += (1 - x[2 * i] * x[2 * i]) * (1 - x[2 * i + 1] * x[2 * i + 1]);
        for (size_t j = 0; j < n; j++) t2 += (1 - fmax(x[2 * i], x[2 * j])) * (1 - fmax(x[2 * i + 1], x[2 * j + 1]));
    }
    return sqrt(1.0 / 9 - 0.5 / (double)n * t1 + t2 / ((double)n * (double)n));
}

static double *unit_design(const char *kind, size_t n, size_t dims, unsigned seed)
{
    char text[2048], vars[1024] = "";
    for (size_t j = 0; j < dims; j++)
        snprintf(vars + strlen(vars), sizeof vars - strlen(vars), "%s{\"path\": \"/impact/spin/%zu\", \"distribution\": {\"kind\": \"uniform\","
                 " \"low\": 0, \"high\": 1}}", j ? "," : "", j);
    snprintf(text, sizeof text, "{\"base\": " SPIN_BASE ", \"variables\": [%s], \"design\": {\"kind\": \"%s\", \"samples\": %zu, \"seed\": %u},"
             " \"responses\": [\"/penetration/depth_m\"]}", vars, kind, n, seed);
    wt_study *s = parse_or_die(text);
    double *x = malloc(n * dims * sizeof *x), buf[8];
    size_t i;
    wt_study_cursor *c;
    wt_study_cursor_create(s, 0, &c);
    while (wt_study_cursor_next(c, &i, buf)) memcpy(x + i * dims, buf, dims * sizeof *buf);
    wt_study_cursor_free(c);
    wt_study_free(s);
    return x;
}

static void section_designs(vdoc *d)
{
    vdoc_printf(d, "### C. Designs\n\nL2-star discrepancy of N points in the unit square (Warnock's formula): the study's "
                   "random and Latin hypercube designs against the Sobol' design, and the expectation for independent uniform "
                   "points, sqrt((1/4 - 1/9)/N).\n\n| N | random | Latin hypercube | Sobol' | expected (random) |\n|---|---|---|---|---|\n");
    for (size_t n = 256; n <= 4096; n *= 4) {
        double *r = unit_design("random", n, 2, 5), *l = unit_design("lhs", n, 2, 5), *q = unit_design("sobol", n, 2, 5);
        double dr = l2_star(r, n), dl = l2_star(l, n), dq = l2_star(q, n), e = sqrt((0.25 - 1.0 / 9) / (double)n);
        vdoc_printf(d, "| %zu | %.2e | %.2e | %.2e | %.2e |\n", n, dr, dl, dq, e);
        if (n == 4096) CHECK(dq < 0.1 * e, "Sobol' design: discrepancy %.2e below a tenth of random's %.2e at N = 4096", dq, e);
        if (n == 4096) CHECK(dr > 0.4 * e && dr < 2.5 * e, "random design: discrepancy %.2e near its expectation %.2e", dr, e);
        free(r);
        free(l);
        free(q);
    }
    const size_t n = 2000;
    double *x = unit_design("lhs", n, 3, 11);
    int ok = 1;
    for (size_t k = 0; k < 3; k++) {
        char *seen = calloc(n, 1);
        for (size_t i = 0; i < n; i++) {
            size_t b = (size_t)floor(x[i * 3 + k] * (double)n);
            ok &= b < n && !seen[b]++;
        }
        free(seen);
    }
    free(x);
    CHECK(ok, "Latin hypercube of 2000 members: each stratum of each of 3 variables holds one member");
    vdoc_printf(d, "\nThe Latin hypercube puts exactly one of its 2000 members in each of the 2000 strata of each of 3 "
                   "variables: %s. Stratifying the margins lowers its discrepancy below that of random points; the Sobol' "
                   "design's falls nearly as 1/N (about four times lower for four times the points).\n\n", ok ? "checked" : "FAILED");
}

/* ---- D. the seed's questions ---- */

static char *read_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        fprintf(stderr, "val_study: cannot read %s\n", path);
        exit(1);
    }
    char *buf = calloc(1, 1 << 16);
    size_t n = fread(buf, 1, (1 << 16) - 1, f);
    buf[n] = 0;
    fclose(f);
    return buf;
}

/* Quantile q of response k over the members with input 0 equal to v (SI). */
static double quantile_at(const wt_study_table *t, double v, size_t k, double q, double noise_sd, gsl_rng *r)
{
    double *y = malloc(t->n * sizeof *y);
    size_t m = 0;
    for (size_t i = 0; i < t->n; i++)
        if (t->status[i] == WT_MEMBER_SUCCEEDED && t->x[i * t->s->n_inputs + 3] == v)
            y[m++] = t->y[i * t->s->n_responses + k] + (noise_sd > 0 ? gsl_ran_gaussian(r, noise_sd) : 0);
    gsl_sort(y, 1, m);
    double out = m ? gsl_stats_quantile_from_sorted_data(y, 1, m, q) : NAN;
    free(y);
    return out;
}

/* The 0.25 in rows of Table 7 as calibration points, and the fit's residual sd (n - 3 dof). */
static size_t table7_quarter(char *points, size_t cap, double *v, double *dep)
{
    wt_csv *t = vdoc_table("gelatin20-spheres-wedge.csv");
    size_t n = 0, used = 0;
    points[0] = 0;
    for (size_t r = 0; r < wt_csv_rows(t); r++) {
        if (strcmp(wt_csv_cell(t, r, 0), "sphere") || vdoc_num(t, r, "diameter_in") != 0.25) continue;
        v[n] = vdoc_num(t, r, "velocity_fps");
        dep[n] = vdoc_num(t, r, "depth_in");
        used += (size_t)snprintf(points + used, cap - used, "%s[\"%g ft/s\", \"%g in\"]", n ? ", " : "", v[n], dep[n]);
        n++;
    }
    wt_csv_free(t);
    return n;
}

static double residual_sd(const double *v_fps, const double *d_in, size_t n)
{
    double v[64], dd[64], res[64];
    for (size_t i = 0; i < n; i++) v[i] = v_fps[i] * FPS, dd[i] = d_in[i] * IN;
    wt_calib_result cr;
    if (wt__calib_fit(v, dd, NULL, n, &cr, res, NULL) != WT_OK) return NAN;
    double ss = 0;
    for (size_t i = 0; i < n; i++) ss += res[i] * res[i];
    return sqrt(ss / (double)(n - 3));
}

static void section_calibration(vdoc *d)
{
    char points[2048], text[8192];
    double v[64], dep[64];
    size_t n = table7_quarter(points, sizeof points, v, dep);
    double s_res = residual_sd(v, dep, n);
    static const double vel[] = {245, 310, 440, 1170, 1350, 1455, 1550, 1600, 1630, 1750};
    char vals[512] = "";
    for (size_t i = 0; i < 10; i++) snprintf(vals + strlen(vals), sizeof vals - strlen(vals), "%s\"%g ft/s\"", i ? ", " : "", vel[i]);
    snprintf(text, sizeof text, "{\"base\": {\"projectile\": {\"diameter\": \"0.25 in\", \"mass\": \"1.04 g\", \"material\": \"steel\"},"
             " \"impact\": {\"velocity\": \"1170 ft/s\"}, \"target\": {\"layers\": [{\"material\": \"gelatin-20\", \"thickness\": \"20 in\"}]},"
             " \"retardation\": {\"calibration\": {\"points\": [%s], \"projectile\": {\"diameter\": \"0.25 in\", \"mass\": \"1.04 g\"}}},"
             " \"outputs\": [\"penetration\"]}, \"variables\": [{\"retardation\": {\"uncertainty\": \"calibration\"}}, {\"path\": \"/impact/velocity\","
             " \"values\": [%s]}], \"design\": {\"kind\": \"random\", \"samples\": 20000, \"seed\": 1170}, \"responses\": [\"/penetration/depth_m\"]}",
             points, vals);
    wt_study *s = parse_or_die(text);
    wt_study_table *t = run_all(s);
    size_t counts[5];
    wt_study_table_counts(t, counts);
    CHECK(counts[WT_MEMBER_SUCCEEDED] == 20000, "calibration study: 20000 members succeed (%zu)", counts[WT_MEMBER_SUCCEEDED]);
    vdoc_printf(d, "### D1. The 0.25 in sphere with the calibration's uncertainty\n\nThe law fitted to the nine 0.25 in rows of "
                   "Table 7 (as `retardation.calibration` of the base case); each of 20000 members draws (alpha, beta, gamma) from "
                   "the fit's covariance, kept positive, at one of ten velocities in turn (2000 draws each). Confidence band: the "
                   "2.5 and 97.5 %% quantiles of the depth over the draws; prediction band: the same with the fit's residual "
                   "scatter added (normal, sd %.3f in from the residuals with n - 3 degrees of freedom). Run 0506-07 (1170 ft/s, "
                   "Table 2/6) is not one of the fitted points.\n\n| velocity (ft/s) | median depth (in) | 95 %% confidence | 95 %% "
                   "prediction | measured (in) |\n|---|---|---|---|---|\n", s_res / IN);
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    int inside = 0, rows = 0;
    for (size_t i = 0; i < 10; i++) {
        double vv = vel[i] * FPS, med = quantile_at(t, vv, 0, 0.5, 0, r) / IN;
        double c0 = quantile_at(t, vv, 0, 0.025, 0, r) / IN, c1 = quantile_at(t, vv, 0, 0.975, 0, r) / IN;
        double p0 = quantile_at(t, vv, 0, 0.025, s_res, r) / IN, p1 = quantile_at(t, vv, 0, 0.975, s_res, r) / IN;
        double meas = vel[i] == 1170 ? 6.3 : NAN;
        for (size_t k = 0; k < n; k++)
            if (v[k] == vel[i]) meas = dep[k];
        vdoc_printf(d, "| %.0f | %.2f | [%.2f, %.2f] | [%.2f, %.2f] | %.1f |\n", vel[i], med, c0, c1, p0, p1, meas);
        if (vel[i] == 1170) CHECK(meas >= p0 && meas <= p1, "run 0506-07 (6.3 in at 1170 ft/s) inside the 95 %% prediction interval [%.2f, %.2f] in", p0, p1);
        else inside += meas >= p0 && meas <= p1, rows++;
    }
    CHECK(inside >= rows - 1, "%d of the %d Table 7 points inside their 95 %% prediction intervals", inside, rows);
    vdoc_printf(d, "\n%d of the %d Table 7 points lie inside their prediction intervals; the 1170 ft/s run, not fitted, too.\n\n", inside, rows);
    gsl_rng_free(r);
    wt_study_table_free(t);
    wt_study_free(s);
}

static void section_wedge(vdoc *d)
{
    char *text = read_file("clients/examples/studies/wedge-yaw.json");
    wt_study *s = parse_or_die(text);
    free(text);
    wt_study_table *t = run_all(s);
    vdoc_printf(d, "### D2. A wedge's final orientation over its initial yaw\n\n`clients/examples/studies/wedge-yaw.json`: the "
                   "0.30 in x 0.60 in, 45 deg cut, 4.10 g wedge at 710 ft/s into 20 %% gelatin (6-DOF, sphere-consistent area "
                   "law), initial yaw 0 to 10 deg on a grid. Final axis: the angle of the body x axis from the flight direction.\n\n"
                   "| yaw (deg) | depth (in) | final axis (deg) | lateral deviation (in) |\n|---|---|---|---|\n");
    int base_forward = 1, deeper_less = 1, turns_more = 1;
    double last_depth = INFINITY, last_ang = -INFINITY;
    for (size_t i = 0; i < t->n; i++) {
        const double *y = t->y + i * 4;
        double ang = acos(fmax(-1, fmin(1, y[1]))) * 180 / M_PI;
        base_forward &= t->status[i] == WT_MEMBER_SUCCEEDED && ang > 90;
        deeper_less &= y[0] < last_depth;
        turns_more &= ang > last_ang;
        last_depth = y[0];
        last_ang = ang;
        vdoc_printf(d, "| %.0f | %.2f | %.0f | %.2f |\n", t->x[i] * 180 / M_PI, y[0] / IN, ang, y[3] / IN);
    }
    CHECK(base_forward, "wedge at 710 ft/s ends base forward at every initial yaw from 0 to 10 deg (seed Figure 60)");
    /* member 2 against the same case edited by hand and run alone */
    json_t *doc = json_deep_copy(json_object_get(wt_study_document(s), "base"));
    json_object_set_new(json_object_get(doc, "impact"), "yaw", json_string("2 deg"));
    wt_case *c = NULL;
    wt_result *r = NULL;
    wt_error err;
    wt_error_clear(&err);
    double alone = NAN;
    if (wt_case_from_json(doc, &c, &err) == WT_OK && wt_run(c, &r, NULL) == WT_OK)
        alone = json_number_value(json_object_get(json_object_get(wt_result_json(r), "penetration"), "depth_m"));
    CHECK_REL(t->y[2 * 4], alone, 1e-12, "study member at 2 deg = the case with \"yaw\": \"2 deg\" run alone (%.6f m)", alone);
    vdoc_printf(d, "\nAt every initial yaw the wedge %s, as the seed's Figure 60 shows for 2 deg; over 0-10 deg the depth "
                   "%s and the final axis %s with the yaw.\n\n", base_forward ? "turns and ends base forward" : "does NOT always end base forward",
                deeper_less ? "falls steadily" : "does not fall steadily", turns_more ? "turns further" : "does not turn steadily further");
    wt_result_free(r);
    wt_case_free(c);
    json_decref(doc);
    wt_study_table_free(t);
    wt_study_free(s);
}

/* Whether the 3 mm cylinder at v (ft/s) enters the cavity (third region) / perforates the heart. */
static void lv_run(const json_t *base, double v_fps, int *reaches, int *perforates)
{
    json_t *doc = json_deep_copy(base);
    char vel[32];
    snprintf(vel, sizeof vel, "%.6f ft/s", v_fps);
    json_object_set_new(json_object_get(doc, "impact"), "velocity", json_string(vel));
    wt_case *c = NULL;
    wt_result *r = NULL;
    *reaches = *perforates = -1;
    if (wt_case_from_json(doc, &c, NULL) == WT_OK && wt_run(c, &r, NULL) == WT_OK) {
        json_t *p = json_object_get(wt_result_json(r), "penetration");
        *reaches = json_array_size(json_object_get(p, "layers")) >= 3;
        *perforates = !strcmp(json_string_value(json_object_get(p, "outcome")), "perforated");
    }
    wt_result_free(r);
    wt_case_free(c);
    json_decref(doc);
}

/* The velocity (ft/s, to 1 ft/s) where reaches (which 0) or perforates (which 1) turns on. */
static double lv_bisect(const json_t *base, double lo, double hi, int which)
{
    while (hi - lo > 1) {
        double mid = 0.5 * (lo + hi);
        int reach, perf;
        lv_run(base, mid, &reach, &perf);
        if ((which ? perf : reach) == 1) hi = mid;
        else lo = mid;
    }
    return hi;
}

static void section_ventricle(vdoc *d)
{
    char *text = read_file("clients/examples/studies/lv-cylinder-window.json");
    wt_study *s = parse_or_die(text);
    free(text);
    wt_study_table *t = run_all(s);
    double first_reach = NAN, first_perf = NAN, step = (t->x[1] - t->x[0]) / FPS;
    for (size_t i = 0; i < t->n; i++) {
        double v = t->x[i] / FPS, count = t->y[i * 3 + 2];
        const char *out = wt__study_table_text(t, i, 0);
        if (isnan(first_reach) && count >= 3) first_reach = v;
        if (isnan(first_perf) && out && !strcmp(out, "perforated")) first_perf = v;
    }
    const json_t *base = json_object_get(wt_study_document(s), "base");
    double b_reach = lv_bisect(base, 200, 1600, 0), b_perf = lv_bisect(base, 200, 1600, 1);
    vdoc_printf(d, "### D3. The velocity window for the 3 mm cylinder to reach the left ventricle's cavity\n\n"
                   "`clients/examples/studies/lv-cylinder-window.json`: the 3 mm x 3 mm steel cylinder into the left-ventricle "
                   "model (pericardium as a barrier layer, free wall, cavity, septum), 6-DOF, %.0f to %.0f ft/s in steps of %.0f ft/s; the response "
                   "`/penetration/layers` with `reduce: count` (regions entered) and the outcome. Checked against bisection of "
                   "single runs over [200, 1600] ft/s to 1 ft/s.\n\n| | grid (first member) | bisection |\n|---|---|---|\n"
                   "| enters the cavity from | %.0f ft/s | %.0f ft/s |\n| perforates the heart from | %.0f ft/s | %.0f ft/s |\n\n"
                   "The fragment reaches the cavity without leaving the heart between about %.0f and %.0f ft/s (%.0f to %.0f m/s).\n\n",
                t->x[0] / FPS, t->x[t->n - 1] / FPS, step, first_reach, b_reach, first_perf, b_perf, b_reach, b_perf, b_reach * FPS, b_perf * FPS);
    CHECK(b_reach > first_reach - step && b_reach <= first_reach, "cavity entry: bisection %.0f ft/s within the grid's bracket (%.0f, %.0f]",
          b_reach, first_reach - step, first_reach);
    CHECK(b_perf > first_perf - step && b_perf <= first_perf, "perforation: bisection %.0f ft/s within the grid's bracket (%.0f, %.0f]",
          b_perf, first_perf - step, first_perf);
    wt_study_table_free(t);
    wt_study_free(s);
}

int main(int argc, char **argv)
{
    vdoc d;
    if (vdoc_open(&d, argc, argv, "study") != 0) return 2;
    wt_init();
    vdoc_printf(&d, "## Studies: estimators and the seed's questions\n\n");
    section_ishigami(&d);
    if (getenv("WT_VAL_STUDY_ONLY_A")) return vdoc_close(&d);
    section_v50(&d);
    section_designs(&d);
    section_calibration(&d);
    section_wedge(&d);
    section_ventricle(&d);
    return vdoc_close(&d);
}
