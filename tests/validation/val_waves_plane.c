/* val_waves_plane.c - the modal plane-strain, plane-stress and pure-shear cylinder
 * (solver/waves/waves_plane.c; seed appendices G, K-C, K-D, M) against an independent solver
 * written for it (tests/lib/fe_radial.c: linear finite elements in r, lumped masses, explicit
 * central differences, the standard linear solid integrated as a constitutive law), and
 * against the seed's numbers and statements:
 *   - Table I wave speeds, the 6.1 kHz fundamental of appendix M;
 *   - the count of eigenvalues (Sturm count of the modal solver vs the inertia of the FE
 *     matrices) and the lowest FE eigenfrequencies (gsl_eigen_symm);
 *   - the appendix-M 10 us trapezoidal pressure pulse: convergence in modes and in elements,
 *     agreement within 2 %, sigma_tt compressive during the pulse and tensile after it, peak
 *     stress falling off as r^-1/2;
 *   - plane stress (Eq. C10-C11) and the seed's (c_sigma/c_d)^2 stress ratio;
 *   - pure shear with prescribed axial velocity (Eq. D1-D7, Table I cylinder), with and
 *     without the seed's body force b_f, and under a shear traction (rigid-body motion);
 *   - the standard linear solid: the seed's damped modal equations (Eq. 26-34) against the
 *     full constitutive law.
 * --check prints TAP checks; --doc DIR writes DIR/waves_plane.md and SVG plots.
 */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "check.h"
#include "fe_radial.h"
#include "vdoc.h"
#include "waves/waves_plane.h"

#define IN 0.0254
static const double E0 = 3.1e8, RHO = 930.0, NU = 0.48, RP = 0.00635, RO = 0.0762; /* appendix M Eq. (37) */

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Six histories at one station. */
typedef struct h6 {
    double r;
    double *u, *v, *srr, *stt, *szz, *trz;
} h6;

static h6 *h6_new(const double *rs, size_t n, size_t nt)
{
    h6 *h = calloc(n, sizeof *h);
    for (size_t i = 0; i < n; i++) {
        double *m = calloc(6 * nt, sizeof *m);
        h6 x = {rs[i], m, m + nt, m + 2 * nt, m + 3 * nt, m + 4 * nt, m + 5 * nt};
        h[i] = x;
    }
    return h;
}
static void h6_free(h6 *h, size_t n)
{
    for (size_t i = 0; h && i < n; i++) free(h[i].u);
    free(h);
}
static double *h6_col(const h6 *h, int c)
{
    double *cols[] = {h->u, h->v, h->srr, h->stt, h->szz, h->trz};
    return cols[c];
}

typedef struct problem {
    int kind, inner, outer;
    double rp, ro, E, rho, nu;
    int visco;
    double ts, te;
    wt_sls_method method;
    double bf;
    wt_waves_load_kind load;
    double amp;
    const wt_waves_history *hist;
    double duration;
    size_t nt;
} problem;

static double *times(const problem *p)
{
    double *t = malloc(p->nt * sizeof *t);
    for (size_t k = 0; k < p->nt; k++) t[k] = p->duration * (double)k / (double)(p->nt - 1);
    return t;
}

static int modal(const problem *p, size_t n_modes, const double *rs, size_t ns, h6 *out, double *secs)
{
    wt_radial_layer_def L = {p->ro, p->E, p->rho, p->nu};
    wt_radial_def d = {p->kind, p->inner, p->outer, p->rp, 1, &L, p->bf};
    wt_radial *s = NULL;
    double t0 = now();
    if (wt__radial_create(&d, &s, NULL) != WT_OK) return -1;
    wt_radial_load ld = {p->load, p->amp, p->hist, p->visco, p->ts, p->te, p->method};
    double *t = times(p);
    wt_radial_hist *hh = calloc(ns, sizeof *hh);
    for (size_t i = 0; i < ns; i++) {
        wt_radial_hist x = {rs[i], out[i].u, out[i].v, out[i].srr, out[i].stt, out[i].szz, out[i].trz};
        hh[i] = x;
    }
    int rc = wt__radial_response(s, &ld, n_modes, t, p->nt, hh, ns, NULL) == WT_OK ? 0 : -1;
    if (secs) *secs = now() - t0;
    wt__radial_free(s);
    free(hh);
    free(t);
    return rc;
}

static fe_radial_def fe_def(const problem *p, size_t nel, const double *ro, const double *E, const double *rho,
                            const double *nu)
{
    fe_radial_def d = {p->kind, p->inner, p->outer, p->rp, 1, ro, E, rho, nu, p->visco, p->ts, p->te, nel, 0.9};
    return d;
}

static int fe(const problem *p, size_t nel, const double *rs, size_t ns, h6 *out, double *secs)
{
    double ro[] = {p->ro}, E[] = {p->E}, rho[] = {p->rho}, nu[] = {p->nu};
    fe_radial_def d = fe_def(p, nel, ro, E, rho, nu);
    double *t = times(p);
    fe_radial_out *o = calloc(ns, sizeof *o);
    for (size_t i = 0; i < ns; i++) {
        fe_radial_out x = {rs[i], out[i].u, out[i].v, out[i].srr, out[i].stt, out[i].szz, out[i].trz};
        o[i] = x;
    }
    double t0 = now();
    int rc = fe_radial_run(&d, p->load, p->amp, p->hist, t, p->nt, o, ns, NULL);
    if (secs) *secs = now() - t0;
    free(o);
    free(t);
    return rc;
}

/* Largest |a - b| over time, relative to the peak of |b|, worst over the stations, for column
 * c; rms: the root-mean-square difference instead. */
static double err(const h6 *a, const h6 *b, size_t ns, size_t nt, int c, int rms)
{
    double worst = 0;
    for (size_t i = 0; i < ns; i++) {
        const double *x = h6_col(&a[i], c), *y = h6_col(&b[i], c);
        double pk = 0, e = 0;
        for (size_t k = 0; k < nt; k++) {
            pk = fmax(pk, fabs(y[k]));
            double d = fabs(x[k] - y[k]);
            e = rms ? e + d * d : fmax(e, d);
        }
        if (rms) e = sqrt(e / (double)nt);
        if (pk > 0) worst = fmax(worst, e / pk);
    }
    return worst;
}

/* FE resolution of the secondary comparisons: 8000 elements for the document, 4000 in --check;
 * the slower waves of plane stress and pure shear need (and afford) 16000: the FE stresses
 * converge slowly at the kinks the pulse's corners put into the wavefronts. */
#define NFE(D) ((D)->md ? 8000 : 4000)
#define NFE_SLOW 16000

static const double RS[3] = {0.00635, 0.0127, 0.0254}; /* r_p, 2 r_p, 4 r_p */
static double TT[] = {0, 1e-6, 9e-6, 10e-6}, FT[] = {0, 1, 1, 0};
static const wt_waves_history TRAP = {4, TT, FT}; /* the 10 us pulse of appendix M */

static problem appendix_m(void)
{
    problem p = {WT_RADIAL_PLANE_STRAIN, WT_INNER_TRACTION, WT_OUTER_FREE, RP, RO, E0, RHO, NU, 0, 0, 0, 0, 0,
                 WT_LOAD_PRESSURE, 1.0, &TRAP, 60e-6, 601};
    return p;
}

/* ---------------------------------------------------------------- speeds, frequencies, counts */

static void speeds_and_modes(vdoc *D)
{
    wt_waves_material m = {E0, RHO, NU, 0, 0, 0, WT_SLS_EXACT};
    double cd = wt__waves_cd(&m), cs = wt__waves_cs(&m);
    /* Table I: E = 4.5e4 psi, rho = 8.7e-5 lb s2/in4, nu = 0.48 (the same gelatin in inch units). */
    wt_waves_material t1 = {4.5e4 * 6894.757293168361, 8.7e-5 * 4.4482216152605 / (IN * IN * IN * IN), 0.48, 0, 0, 0, WT_SLS_EXACT};
    double cd1 = wt__waves_cd(&t1), cs1 = wt__waves_cs(&t1);
    CHECK_REL(cd1 / IN, 6.74e4, 2e-3, "Table I c_d = 6.74e4 in/s (%.4g in/s)", cd1 / IN);
    CHECK_REL(cs1 / IN, 1.322e4, 2e-3, "Table I c_s = 1.322e4 in/s (%.4g in/s)", cs1 / IN);
    CHECK_REL(cd, 1.71e3, 5e-3, "appendix M: c_e = 1.71 km/s (%.1f m/s)", cd);
    CHECK_REL(cs, 0.34e3, 1.5e-2, "appendix M: c_s = 0.34 km/s (%.1f m/s)", cs);
    vdoc_printf(D, "## Plane-strain, plane-stress and pure-shear cylinder (appendices G, K-C/D, M)\n\n");
    vdoc_printf(D, "Modal solver `solver/waves/waves_plane.c` against `tests/lib/fe_radial.c` (linear finite "
                   "elements in r, lumped masses, explicit central differences; the viscoelastic solid as a "
                   "constitutive law) written for this comparison.\n\n");
    vdoc_printf(D, "### Wave speeds (Table I of appendix K; appendix M)\n\n| | woundtract | seed |\n|---|---|---|\n");
    vdoc_printf(D, "| c_d, Table I material | %.4g in/s | 6.74e4 in/s |\n| c_s, Table I material | %.4g in/s | 1.322e4 in/s |\n",
                cd1 / IN, cs1 / IN);
    vdoc_printf(D, "| c_e, appendix M material | %.4g km/s | 1.71 km/s |\n| c_s, appendix M material | %.4g km/s | 0.34 km/s |\n\n",
                cd / 1e3, cs / 1e3);

    /* Frequencies: modal vs FE eigenvalues, and the counts. */
    struct {
        int kind, inner, outer;
        const char *name;
    } cs_[] = {{0, 0, 0, "plane strain, free inner (pressure), free outer"},
               {0, 1, 0, "plane strain, fixed inner (displacement, Eq. C7), free outer"},
               {0, 1, 1, "plane strain, fixed inner, fixed outer"},
               {1, 0, 0, "plane stress, free inner, free outer"},
               {2, 1, 0, "pure shear, fixed inner (Eq. D7), free outer"},
               {2, 0, 0, "pure shear, free inner, free outer (rigid mode excluded)"}};
    vdoc_printf(D, "### Eigenfrequencies and root counts (appendix-M cylinder)\n\n"
                   "Modes are the roots of a Pruefer angle that increases strictly with frequency, so none can be "
                   "missed; the count below a frequency is compared with the inertia (number of negative pivots of "
                   "K - w^2 M) of a 4000-element FE model, and the lowest frequencies with the FE eigenvalues "
                   "(gsl_eigen_symm, 800 elements).\n\n");
    vdoc_printf(D, "| boundary conditions | f1 (Hz) | f2 | f3 | FE f1 | FE f3 | count below f100.5: modal / FE |\n"
                   "|---|---|---|---|---|---|---|\n");
    for (int c = 0; c < 6; c++) {
        wt_radial_layer_def L = {RO, E0, RHO, NU};
        wt_radial_def d = {cs_[c].kind, cs_[c].inner, cs_[c].outer, RP, 1, &L, 0};
        wt_radial *s;
        wt__radial_create(&d, &s, NULL);
        wt__radial_solve_modes(s, 101);
        double w_mid = 0.5 * (wt__radial_omega(s, 99) + wt__radial_omega(s, 100));
        double ro[] = {RO}, E[] = {E0}, rho[] = {RHO}, nu[] = {NU};
        fe_radial_def fd = {cs_[c].kind, cs_[c].inner, cs_[c].outer, RP, 1, ro, E, rho, nu, 0, 0, 0, 4000, 0.9};
        long nfe = fe_radial_count_below(&fd, w_mid), nm = wt__radial_count_below(s, w_mid);
        int rigid = cs_[c].kind == 2 && cs_[c].inner == 0 && cs_[c].outer == 0;
        CHECK(nm == 100 && nfe == 100 + rigid, "%s: 100 eigenvalues below f100.5 (modal %ld, FE inertia %ld%s)",
              cs_[c].name, nm, nfe, rigid ? " incl. rigid" : "");
        fd.elems_per_layer = 800;
        double wfe[4];
        fe_radial_eigen(&fd, 4, wfe);
        double *wf = wfe + rigid;
        double e1 = fabs(wf[0] / wt__radial_omega(s, 0) - 1), e3 = fabs(wf[2] / wt__radial_omega(s, 2) - 1);
        CHECK(e1 < 2e-4 && e3 < 2e-4, "%s: FE eigenfrequencies 1 and 3 within 2e-4 (%.2g, %.2g)", cs_[c].name, e1, e3);
        if (rigid) CHECK(wfe[0] < 1e-3 * wf[0], "free-free shear: FE has the rigid mode at 0 (%.3g rad/s)", wfe[0]);
        vdoc_printf(D, "| %s | %.1f | %.1f | %.1f | %.1f | %.1f | %ld / %ld%s |\n", cs_[c].name,
                    wt__radial_omega(s, 0) / (2 * M_PI), wt__radial_omega(s, 1) / (2 * M_PI), wt__radial_omega(s, 2) / (2 * M_PI),
                    wf[0] / (2 * M_PI), wf[2] / (2 * M_PI), nm, nfe, rigid ? " (FE: + rigid)" : "");
        if (c == 0)
            CHECK_REL(wt__radial_omega(s, 0) / (2 * M_PI), 6.1e3, 0.01, "appendix M: fundamental 6.1 kHz (%.1f Hz)",
                      wt__radial_omega(s, 0) / (2 * M_PI));
        wt__radial_free(s);
    }
    vdoc_printf(D, "\nThe seed's fundamental axisymmetric resonance of the appendix-M cylinder is 6.1 kHz; the first "
                   "free-free plane-strain mode is the one it refers to.\n\n");
}

/* ---------------------------------------------------------------- the appendix-M pressure pulse */

static void plot_hist(vdoc *D, const char *file, const char *title, const char *ylab, const double *t, size_t nt,
                      const h6 *m, const h6 *f, int c, double scale, size_t ns, const char *const *labels)
{
    double *x = malloc(nt * sizeof *x), *y[6], *yf[6];
    size_t every = nt / 60 ? nt / 60 : 1, nf = (nt + every - 1) / every;
    double *xf = malloc(nf * sizeof *xf);
    vplot_series s[12] = {{0}};
    int n = 0;
    for (size_t k = 0; k < nt; k++) x[k] = t[k] * 1e6;
    for (size_t k = 0; k < nf; k++) xf[k] = t[k * every] * 1e6;
    for (size_t i = 0; i < ns; i++) {
        y[i] = malloc(nt * sizeof **y);
        yf[i] = malloc(nf * sizeof **yf);
        for (size_t k = 0; k < nt; k++) y[i][k] = h6_col(&m[i], c)[k] * scale;
        for (size_t k = 0; k < nf; k++) yf[i][k] = f ? h6_col(&f[i], c)[k * every] * scale : 0;
        vplot_series a = {x, y[i], (int)nt, 0, (int)i + 1, labels[i]};
        s[n++] = a;
        if (f) {
            vplot_series b = {xf, yf[i], (int)nf, 1, (int)i + 1, NULL};
            s[n++] = b;
        }
    }
    vdoc_plot(D, file, title, "t (us)", ylab, s, n);
    for (size_t i = 0; i < ns; i++) free(y[i]), free(yf[i]);
    free(x);
    free(xf);
}

static void appendix_m_pulse(vdoc *D)
{
    problem p = appendix_m();
    size_t nt = p.nt;
    double *t = times(&p);
    size_t nms[] = {25, 50, 100, 200, 400, 800, 1600, 3200, 6400};
    size_t nnm = sizeof nms / sizeof nms[0];
    int docs = D->md != NULL;
    size_t nels[] = {500, 1000, 2000, 4000, 8000, 16000};
    size_t nne = docs ? 6 : 5;
    h6 *m[9], *f[6];
    double tm[9], tf[6];
    for (size_t i = 0; i < nnm; i++) {
        m[i] = h6_new(RS, 3, nt);
        modal(&p, nms[i], RS, 3, m[i], &tm[i]);
    }
    for (size_t i = 0; i < nne; i++) {
        f[i] = h6_new(RS, 3, nt);
        fe(&p, nels[i], RS, 3, f[i], &tf[i]);
    }
    h6 *mref = m[nnm - 1], *fref = f[nne - 1];
    const char *cn[] = {"u", "du/dt", "sigma_rr", "sigma_tt", "sigma_zz"};
    vdoc_printf(D, "### Appendix-M pressure pulse: convergence\n\n"
                   "Free inner and outer surfaces, 10 us trapezoidal pressure (1 us rise and fall), 60 us, 601 "
                   "samples, stations r_p, 2 r_p, 4 r_p. Errors are the largest difference over time relative to the "
                   "series' peak, worst of the three stations (du/dt: root mean square, as the velocity jumps at the "
                   "wavefronts).\n\n");
    vdoc_printf(D, "Modal solution with N modes against the finest FE solution (%zu elements) and against 6400 modes:\n\n",
                nels[nne - 1]);
    vdoc_printf(D, "| N | u vs FE | sigma_rr | sigma_tt | sigma_zz | du/dt (rms) | u vs 6400 modes | sigma_tt vs 6400 | time (ms) |\n"
                   "|---|---|---|---|---|---|---|---|---|\n");
    for (size_t i = 0; i < nnm; i++)
        vdoc_printf(D, "| %zu | %.2e | %.2e | %.2e | %.2e | %.2e | %.2e | %.2e | %.1f |\n", nms[i], err(m[i], fref, 3, nt, 0, 0),
                    err(m[i], fref, 3, nt, 2, 0), err(m[i], fref, 3, nt, 3, 0), err(m[i], fref, 3, nt, 4, 0),
                    err(m[i], fref, 3, nt, 1, 1), err(m[i], mref, 3, nt, 0, 0), err(m[i], mref, 3, nt, 3, 0), tm[i] * 1e3);
    vdoc_printf(D, "\nFE solution with n elements against 6400 modes (observed order from successive halvings of h):\n\n");
    vdoc_printf(D, "| elements | u | order | sigma_rr | sigma_tt | order | sigma_zz | time (ms) |\n|---|---|---|---|---|---|---|---|\n");
    for (size_t i = 0; i < nne; i++) {
        double eu = err(f[i], mref, 3, nt, 0, 0), es = err(f[i], mref, 3, nt, 3, 0);
        char ou[16] = "-", os[16] = "-"; /* no order for the coarsest grid */
        if (i) {
            snprintf(ou, sizeof ou, "%.2f", log2(err(f[i - 1], mref, 3, nt, 0, 0) / eu));
            snprintf(os, sizeof os, "%.2f", log2(err(f[i - 1], mref, 3, nt, 3, 0) / es));
        }
        vdoc_printf(D, "| %zu | %.2e | %s | %.2e | %.2e | %s | %.2e | %.0f |\n", nels[i], eu, ou,
                    err(f[i], mref, 3, nt, 2, 0), es, os, err(f[i], mref, 3, nt, 4, 0), tf[i] * 1e3);
    }
    /* Checks: 200 modes within 2 % of the FE (issue 6), both converged together. */
    h6 *f8 = f[4];
    for (int c = 0; c < 5; c++) {
        if (c == 1) continue;
        CHECK(err(m[3], f8, 3, nt, c, 0) < 0.02, "appendix M pulse: 200 modes vs FE 8000 elements, %s within 2%% (%.2e)", cn[c],
              err(m[3], f8, 3, nt, c, 0));
        CHECK(err(m[6], f8, 3, nt, c, 0) < 3e-3, "appendix M pulse: 1600 modes vs FE 8000 elements, %s within 0.3%% (%.2e)",
              cn[c], err(m[6], f8, 3, nt, c, 0));
    }
    CHECK(err(m[6], f8, 3, nt, 1, 1) < 0.01, "appendix M pulse: du/dt rms within 1%% (%.2e)", err(m[6], f8, 3, nt, 1, 1));
    double e25 = err(m[0], mref, 3, nt, 3, 0), e1600 = err(m[6], mref, 3, nt, 3, 0);
    CHECK(e1600 < 0.05 * e25, "modal sigma_tt converges with the mode count (%.2e at 25, %.2e at 1600)", e25, e1600);
    double o = log2(err(f[1], mref, 3, nt, 0, 0) / err(f[3], mref, 3, nt, 0, 0)) / 2;
    CHECK(o > 1.7 && o < 3.0, "FE displacement converges at (at least) second order (observed %.2f over 1000-4000 elements)", o);

    /* Seed statements about the pulse (appendix M section 4). */
    const h6 *best = m[6];
    double max_during = -INFINITY, min_after = INFINITY, t_cross = NAN;
    for (size_t k = 1; k < nt; k++) {
        if (t[k] > 0.5e-6 && t[k] <= 9e-6) max_during = fmax(max_during, best[0].stt[k]);
        if (t[k] >= 10e-6) min_after = fmin(min_after, best[0].stt[k]);
        if (isnan(t_cross) && t[k] > 9e-6 && best[0].stt[k] >= 0)
            t_cross = t[k - 1] + (t[k] - t[k - 1]) * -best[0].stt[k - 1] / (best[0].stt[k] - best[0].stt[k - 1]);
    }
    CHECK(max_during < 0, "sigma_tt(r_p) compressive while the pulse acts, to 9 us (largest %.3f p0)", max_during);
    CHECK(min_after > 0, "sigma_tt(r_p) tensile after the pulse, 10-60 us (smallest %.3f p0)", min_after);
    CHECK(t_cross > 9e-6 && t_cross < 10e-6, "sigma_tt(r_p) changes sign during the 1 us fall (at %.2f us)", t_cross * 1e6);
    /* Static: sigma_tt tensile everywhere (Fig. 2 of appendix M). */
    vdoc_printf(D, "\nModal (1600 modes) and FE agree to the tolerances checked in `make test`: 200 modes are within "
                   "2 %% of the FE solution on u and every stress (issue 6); 1600 modes within 0.3 %%.\n\n");
    vdoc_printf(D, "Seed, appendix M section 4: sigma_tt at r_p is compressive throughout the pulse and tensile after "
                   "it. woundtract: largest sigma_tt(r_p) on 0.5-9 us (the plateau) is %.3f p0, smallest on 10-60 us "
                   "is %+.3f p0, and the sign changes at %.2f us, during the fall of the pulse - confirmed.\n\n",
                max_during, min_after, t_cross * 1e6);

    /* Fall-off of the peak stress with r (appendix K: r^-1/2 in plane strain). */
    size_t nr = 13;
    double rr[13], pk[13], lr[13], lp[13];
    for (size_t i = 0; i < nr; i++) rr[i] = 2 * RP * pow(4.0, (double)i / (double)(nr - 1)); /* 2 r_p .. 8 r_p */
    h6 *pr = h6_new(rr, nr, nt);
    modal(&p, 1600, rr, nr, pr, NULL);
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (size_t i = 0; i < nr; i++) {
        double mx = 0; /* peak compression: the tensile reflection from r_o reaches 8 r_p at 56 us */
        for (size_t k = 0; k < nt; k++) mx = fmax(mx, -pr[i].srr[k]);
        pk[i] = mx;
        lr[i] = log(rr[i] / RP);
        lp[i] = log(mx);
        sx += lr[i], sy += lp[i], sxx += lr[i] * lr[i], sxy += lr[i] * lp[i];
    }
    double slope = (nr * sxy - sx * sy) / (nr * sxx - sx * sx);
    CHECK(fabs(slope + 0.5) < 0.02, "peak compressive sigma_rr falls off as r^-1/2 between 2 r_p and 8 r_p (exponent %.3f)",
          slope);
    vdoc_printf(D, "Seed, appendix K section 3: in plane strain the peak stress attenuates as r^-1/2. woundtract: the peak "
                   "compressive sigma_rr between 2 r_p and 8 r_p fits r^%.3f (least squares in log-log); at 2 r_p, 4 r_p "
                   "and 8 r_p it is %.3f, %.3f and %.3f p0 (r^-1/2 from 1 at r_p: 0.707, 0.500, 0.354) - confirmed.\n\n",
                slope, pk[0], pk[6], pk[12]);
    if (docs) {
        const char *lab[] = {"r_p", "2 r_p", "4 r_p"};
        plot_hist(D, "waves_plane_u.svg", "Appendix M pulse: u (lines 1600 modes, points FE)", "u (pm per Pa)", t, nt, best,
                  f8, 0, 1e12, 3, lab);
        plot_hist(D, "waves_plane_stt.svg", "Appendix M pulse: sigma_tt", "sigma_tt / p0", t, nt, best, f8, 3, 1.0, 3, lab);
        plot_hist(D, "waves_plane_srr.svg", "Appendix M pulse: sigma_rr", "sigma_rr / p0", t, nt, best, f8, 2, 1.0, 3, lab);
        double ref[13];
        for (size_t i = 0; i < nr; i++) ref[i] = pk[0] * sqrt(rr[0] / rr[i]);
        double rx[13];
        for (size_t i = 0; i < nr; i++) rx[i] = rr[i] / RP;
        vplot_series s[] = {{rx, pk, (int)nr, 1, 1, "peak compression"}, {rx, ref, (int)nr, 0, 2, "r^-1/2"}};
        vdoc_plot(D, "waves_plane_falloff.svg", "Peak compressive sigma_rr against r", "r / r_p", "peak / p0", s, 2);
        double xn[9], yn[9], ys[9];
        for (size_t i = 0; i < nnm - 1; i++) {
            xn[i] = log10((double)nms[i]);
            yn[i] = log10(err(m[i], mref, 3, nt, 0, 0));
            ys[i] = log10(err(m[i], mref, 3, nt, 3, 0));
        }
        vplot_series c[] = {{xn, yn, (int)nnm - 1, 1, 1, "u"}, {xn, ys, (int)nnm - 1, 1, 2, "sigma_tt"}};
        vdoc_plot(D, "waves_plane_modes.svg", "Convergence in modes (vs 6400)", "log10 N", "log10 error", c, 2);
    }
    h6_free(pr, nr);
    for (size_t i = 0; i < nnm; i++) h6_free(m[i], 3);
    for (size_t i = 0; i < nne; i++) h6_free(f[i], 3);
    free(t);
}

/* ---------------------------------------------------------------- plane stress */

static void plane_stress(vdoc *D)
{
    problem p = appendix_m();
    p.kind = WT_RADIAL_PLANE_STRESS;
    size_t nt = p.nt;
    h6 *m = h6_new(RS, 3, nt), *f = h6_new(RS, 3, nt);
    modal(&p, 1600, RS, 3, m, NULL);
    fe(&p, NFE_SLOW, RS, 3, f, NULL);
    double eu = err(m, f, 3, nt, 0, 0), es = err(m, f, 3, nt, 3, 0), er = err(m, f, 3, nt, 2, 0);
    CHECK(eu < 0.02 && es < 0.02 && er < 0.02, "plane stress pulse: modal vs FE within 2%% (u %.2e, sigma_rr %.2e, sigma_tt %.2e)",
          eu, er, es);
    int zz = 1;
    for (size_t k = 0; k < nt; k++) zz &= m[1].szz[k] == 0;
    CHECK(zz, "plane stress: sigma_zz = 0 (Eq. C11)");
    /* The seed's ratio: same prescribed displacement -> stresses smaller by (c_sigma/c_d)^2. */
    wt_waves_material mat = {E0, RHO, NU, 0, 0, 0, WT_SLS_EXACT};
    double cd = wt__waves_cd(&mat), csig = sqrt(E0 / (RHO * (1 - NU * NU))), ratio2 = (csig / cd) * (csig / cd);
    wt_radial_layer_def L = {RO, E0, RHO, NU};
    wt_radial_def ds = {WT_RADIAL_PLANE_STRESS, WT_INNER_DISPLACEMENT, WT_OUTER_FREE, RP, 1, &L, 0}, de = ds;
    de.kind = WT_RADIAL_PLANE_STRAIN;
    wt_radial *a, *b;
    wt__radial_create(&de, &a, NULL);
    wt__radial_create(&ds, &b, NULL);
    double ua, dua, ub, dub, sa, sb;
    wt__radial_static(a, RP, &ua, &dua);
    wt__radial_static(b, RP, &ub, &dub);
    wt__radial_stress(a, RP, ua, dua, &sa, NULL, NULL, NULL);
    wt__radial_stress(b, RP, ub, dub, &sb, NULL, NULL, NULL);
    double rstat = sb / sa;
    /* Dynamic: a displacement ramp of 1 um over 1 us then held; peak |sigma_rr(r_p)|. */
    double tr[] = {0, 1e-6, 60e-6}, fr[] = {0, 1, 1};
    wt_waves_history ramp = {3, tr, fr};
    problem q = appendix_m();
    q.inner = WT_INNER_DISPLACEMENT;
    q.load = WT_LOAD_RADIAL_DISPLACEMENT;
    q.amp = 1e-6;
    q.hist = &ramp;
    q.duration = 0.9e-6;
    q.nt = 10;
    h6 *ha = h6_new(RS, 1, q.nt), *hb = h6_new(RS, 1, q.nt);
    modal(&q, 3200, RS, 1, ha, NULL);
    q.kind = WT_RADIAL_PLANE_STRESS;
    modal(&q, 3200, RS, 1, hb, NULL);
    double rdyn = hb[0].srr[q.nt - 1] / ha[0].srr[q.nt - 1];
    /* closed form of the static ratio: u = A r + B / r, u(r_p) = 1, sigma_rr(r_o) = 0 */
    double lam = E0 * NU / ((1 + NU) * (1 - 2 * NU)), mu = E0 / (2 * (1 + NU));
    double Mv[2] = {lam + 2 * mu, E0 / (1 - NU * NU)}, Lv[2] = {lam, NU * E0 / (1 - NU * NU)}, sv[2];
    for (int k = 0; k < 2; k++) {
        /* (M+L) A - (M-L) B / r_o^2 = 0 and A r_p + B / r_p = 1 */
        double a11 = Mv[k] + Lv[k], a12 = -(Mv[k] - Lv[k]) / (RO * RO), a21 = RP, a22 = 1 / RP;
        double det = a11 * a22 - a12 * a21, A = -a12 / det, B = a11 / det;
        sv[k] = (Mv[k] + Lv[k]) * A - (Mv[k] - Lv[k]) * B / (RP * RP);
    }
    CHECK_REL(rstat, sv[1] / sv[0], 1e-10, "plane stress / plane strain static sigma_rr(r_p) = closed form %.4f", sv[1] / sv[0]);
    CHECK(rstat > 3 * ratio2, "static ratio %.3f is not the seed's (c_sigma/c_d)^2 = %.3f: the static field is nearly isochoric",
          rstat, ratio2);
    CHECK(rdyn > 2 * ratio2 && fabs(rdyn / (csig / cd) - 1) < 0.15,
          "during the ramp the ratio %.3f is near the impedance ratio c_sigma/c_d = %.3f, not (c_sigma/c_d)^2", rdyn, csig / cd);
    vdoc_printf(D, "### Plane stress (Eq. C10-C11)\n\nThe appendix-M pulse in plane stress: modal (1600 modes) and FE "
                   "(%zu elements) agree within %.2e on u, %.2e on sigma_rr, %.2e on sigma_tt; sigma_zz = 0.\n\n",
                (size_t)NFE_SLOW, eu, er, es);
    vdoc_printf(D, "Seed (after Eq. C11): for the same prescribed displacement, plane-stress stresses are smaller than "
                   "plane-strain ones by (c_sigma/c_d)^2 = %.3f. Not confirmed. Statically (unit u at r_p, free outer) the "
                   "ratio of sigma_rr(r_p) is %.3f: the thick-cylinder field u ~ B / r is almost isochoric, so both states "
                   "carry it with the same shear modulus (E_eps and E_sigma differ only in their volumetric part). While "
                   "the wall moves (1 um in 1 us) the ratio is %.3f, near the impedance ratio c_sigma / c_d = %.3f (the "
                   "stress at a moving boundary is about rho c v). The factor (c_sigma/c_d)^2 would hold only for a purely "
                   "volumetric strain.\n\n",
                ratio2, rstat, rdyn, csig / cd);
    h6_free(m, 3);
    h6_free(f, 3);
    h6_free(ha, 1);
    h6_free(hb, 1);
    wt__radial_free(a);
    wt__radial_free(b);
}

/* ---------------------------------------------------------------- pure shear */

static void pure_shear(vdoc *D)
{
    /* Table I cylinder, axial velocity 330 ft/s with a 1 us rise (appendix K Fig. 7). */
    double tv[] = {0, 1e-6, 40e-6}, fv[] = {0, 1, 1};
    wt_waves_history vstep = {3, tv, fv};
    double Et = 4.5e4 * 6894.757293168361, rt = 8.7e-5 * 4.4482216152605 / (IN * IN * IN * IN);
    problem p = {WT_RADIAL_SHEAR, WT_INNER_DISPLACEMENT, WT_OUTER_FREE, 0.25 * IN, 3 * IN, Et, rt, 0.48, 0, 0, 0, 0, 0,
                 WT_LOAD_AXIAL_VELOCITY, 330 * 0.3048, &vstep, 40e-6, 401};
    double rs[] = {0.25 * IN, 0.4 * IN, 0.55 * IN}; /* r_p, 1.6 r_p, 2.2 r_p */
    size_t nt = p.nt, nms[] = {50, 100, 200, 400, 800, 1600, 3200};
    /* Eq. (D4): b_f = 2 / (r_o^2 ln r_p - r_p^2 / 2) depends on the unit of r; the seed's inches: */
    double bf_in = 2 / (3.0 * 3.0 * log(0.25) - 0.25 * 0.25 / 2) / (IN * IN);
    double bf_m = 2 / (p.ro * p.ro * log(p.rp) - p.rp * p.rp / 2);
    h6 *f = h6_new(rs, 3, nt);
    fe(&p, NFE_SLOW, rs, 3, f, NULL);
    vdoc_printf(D, "### Pure shear (appendix K, Eq. D1-D7)\n\nTable I cylinder (r_p = 0.25 in, r_o = 3 in), axial velocity "
                   "330 ft/s reached in 1 us and held, 40 us, stations r_p, 1.6 r_p, 2.2 r_p (seed Fig. 7). The static "
                   "solution of Eq. (D4) carries a body force b_f = 2 / (r_o^2 ln r_p - r_p^2/2) whose value depends on "
                   "the unit r is measured in (ln r_p): %.4g 1/m^2 with r in inches, %.4g 1/m^2 with r in metres. Any b_f "
                   "(including 0, the rigid static solution w_s = 1) gives the same converged history; it only changes how "
                   "fast the modal sum converges. Errors against the FE solution (16000 elements): w largest difference, "
                   "tau_rz root mean square (it jumps at the wavefront).\n\n",
                bf_in, bf_m);
    vdoc_printf(D, "| N | w, b_f = 0 | tau_rz, b_f = 0 | w, b_f (in) | tau_rz, b_f (in) | w, b_f (m) | tau_rz, b_f (m) |\n"
                   "|---|---|---|---|---|---|---|\n");
    double bfs[] = {0, bf_in, bf_m};
    double ew[3][7], et[3][7];
    for (size_t i = 0; i < 7; i++) {
        for (int b = 0; b < 3; b++) {
            problem q = p;
            q.bf = bfs[b];
            h6 *m = h6_new(rs, 3, nt);
            modal(&q, nms[i], rs, 3, m, NULL);
            ew[b][i] = err(m, f, 3, nt, 0, 0);
            et[b][i] = err(m, f, 3, nt, 5, 1);
            h6_free(m, 3);
        }
        vdoc_printf(D, "| %zu | %.2e | %.2e | %.2e | %.2e | %.2e | %.2e |\n", nms[i], ew[0][i], et[0][i], ew[1][i], et[1][i],
                    ew[2][i], et[2][i]);
    }
    CHECK(ew[0][5] < 0.02 && et[0][5] < 0.02, "pure shear, axial velocity: 1600 modes vs FE within 2%% (w %.2e, tau rms %.2e)",
          ew[0][5], et[0][5]);
    CHECK(ew[1][5] < 0.02 && et[1][5] < 0.02, "pure shear with the seed's b_f: within 2%% too (w %.2e, tau rms %.2e)", ew[1][5],
          et[1][5]);
    CHECK(fabs(ew[1][6] - ew[0][6]) < 5e-3, "the body force b_f does not change the converged history");
    /* Shear traction on a free-free cylinder: rigid-body motion plus waves. */
    problem s = p;
    s.inner = WT_INNER_TRACTION;
    s.load = WT_LOAD_SHEAR;
    s.amp = 1.0;
    s.hist = &TRAP;
    h6 *ms = h6_new(rs, 3, nt), *fs = h6_new(rs, 3, nt);
    modal(&s, 1600, rs, 3, ms, NULL);
    fe(&s, NFE_SLOW, rs, 3, fs, NULL);
    double ews = err(ms, fs, 3, nt, 0, 0), ets = err(ms, fs, 3, nt, 5, 0);
    CHECK(ews < 0.02 && ets < 0.02, "shear traction, free-free (rigid body): modal vs FE within 2%% (w %.2e, tau %.2e)", ews, ets);
    vdoc_printf(D, "\nA 10 us shear-traction pulse on the free-free cylinder (its rigid-body motion integrated exactly, "
                   "inertia relief in the static solution): 1600 modes vs FE within %.2e on w and %.2e on tau_rz.\n\n",
                ews, ets);
    if (D->md) {
        double *t = times(&p);
        h6 *m = h6_new(rs, 3, nt);
        modal(&p, 1600, rs, 3, m, NULL);
        const char *lab[] = {"r_p", "1.6 r_p", "2.2 r_p"};
        plot_hist(D, "waves_shear_w.svg", "Pure shear, axial velocity 330 ft/s: w", "w (mm)", t, nt, m, f, 0, 1e3, 3, lab);
        plot_hist(D, "waves_shear_tau.svg", "Pure shear: tau_rz (lines modal, points FE)", "tau_rz (kPa)", t, nt, m, f, 5, 1e-3, 3,
                  lab);
        h6_free(m, 3);
        free(t);
    }
    h6_free(f, 3);
    h6_free(ms, 3);
    h6_free(fs, 3);
}

/* ---------------------------------------------------------------- viscoelastic */

static void viscoelastic(vdoc *D)
{
    double taus[][2] = {{1.1e-6, 1e-6}, {2e-6, 1e-6}, {30e-6, 20e-6}};
    vdoc_printf(D, "### Standard linear solid (appendix K section 2b, Eq. 26-34)\n\n"
                   "sigma (1 + tau_epsilon d/dt) = E_o (1 + tau_sigma d/dt) eps applied to the whole elastic tensor. The "
                   "seed replaces each mode by a damped oscillator with the complex eigenvalue omega_R + i omega_I of "
                   "omega^2 = omega_o^2 beta(omega) (Eq. 26-30), the static part elastic with the relaxed modulus "
                   "(`method: damped_modes`; `damped_modes_eq34` takes the approximate root of Eq. 34). woundtract's "
                   "default (`exact`) solves each mode's third-order equation exactly - the complex pair plus the real "
                   "relaxation root - and gives the static part its creep under a traction (correspondence principle). "
                   "The FE solution integrates the constitutive law (33) in time. Appendix-M pulse, 1600 modes, errors "
                   "against FE (%d elements):\n\n",
                NFE(D));
    vdoc_printf(D, "| tau_sigma / tau_epsilon (us) | zeta of mode 1 | u, exact | sigma_tt, exact | u, damped modes | "
                   "sigma_tt, damped | u, Eq. (34) | sigma_tt, Eq. (34) |\n|---|---|---|---|---|---|---|---|\n");
    for (int c = 0; c < 3; c++) {
        problem p = appendix_m();
        p.visco = 1;
        p.ts = taus[c][0];
        p.te = taus[c][1];
        size_t nt = p.nt;
        h6 *f = h6_new(RS, 3, nt), *m[3];
        fe(&p, NFE(D), RS, 3, f, NULL);
        double eu[3], es[3];
        for (int k = 0; k < 3; k++) {
            p.method = (wt_sls_method)k;
            m[k] = h6_new(RS, 3, nt);
            modal(&p, 1600, RS, 3, m[k], NULL);
            eu[k] = err(m[k], f, 3, nt, 0, 0);
            es[k] = err(m[k], f, 3, nt, 3, 0);
        }
        double wr, wi;
        wt__sls_omega(2 * M_PI * 6074.65, p.ts, p.te, 0, &wr, &wi);
        vdoc_printf(D, "| %.3g / %.3g | %.3g | %.2e | %.2e | %.2e | %.2e | %.2e | %.2e |\n", p.ts * 1e6, p.te * 1e6,
                    wi / hypot(wr, wi), eu[0], es[0], eu[1], es[1], eu[2], es[2]);
        CHECK(eu[0] < 0.01 && es[0] < 0.02, "SLS %.3g/%.3g us: exact modal solution within 1%% (u %.2e) and 2%% (sigma_tt %.2e) "
                                            "of the full law",
              p.ts * 1e6, p.te * 1e6, eu[0], es[0]);
        if (c == 0)
            CHECK(eu[1] < 0.02 && es[1] < 0.02, "weak SLS damping: the seed's damped modes within 2%% too (u %.2e, sigma_tt %.2e)",
                  eu[1], es[1]);
        else
            CHECK(eu[1] > 0.03, "SLS %.3g/%.3g us: the seed's damped modes depart from the full law (u %.2e): documented",
                  p.ts * 1e6, p.te * 1e6, eu[1]);
        if (c == 1 && D->md) {
            double *t = times(&p);
            const char *lab[] = {"r_p", "2 r_p", "4 r_p"};
            vdoc_printf(D, "\n");
            plot_hist(D, "waves_sls_u.svg", "SLS 2/1 us: u, exact modes (lines) and FE (points)", "u (pm per Pa)", t, nt, m[0], f,
                      0, 1e12, 3, lab);
            plot_hist(D, "waves_sls_damped_u.svg", "SLS 2/1 us: u, the seed's damped modes (lines) and FE", "u (pm per Pa)", t, nt,
                      m[1], f, 0, 1e12, 3, lab);
            vdoc_printf(D, "\n| tau_sigma / tau_epsilon (us) | zeta of mode 1 | u, exact | sigma_tt, exact | u, damped modes | "
                           "sigma_tt, damped | u, Eq. (34) | sigma_tt, Eq. (34) |\n|---|---|---|---|---|---|---|---|\n");
            free(t);
        }
        h6_free(f, 3);
        for (int k = 0; k < 3; k++) h6_free(m[k], 3);
    }
    vdoc_printf(D, "\nThe seed's damped modal equations drop the real (relaxation) root of each mode's characteristic "
                   "equation and keep the static part relaxed, so the creep of the cylinder under the pulse is missing: "
                   "they agree with the full standard linear solid for weak damping only. The exact modal solution agrees "
                   "with the FE integration of the constitutive law at every damping level; it is the default.\n\n");
}

int main(int argc, char **argv)
{
    vdoc D;
    int rc = vdoc_open(&D, argc, argv, "waves_plane");
    if (rc) return rc;
    gsl_set_error_handler_off();
    speeds_and_modes(&D);
    appendix_m_pulse(&D);
    plane_stress(&D);
    pure_shear(&D);
    viscoelastic(&D);
    return vdoc_close(&D);
}
