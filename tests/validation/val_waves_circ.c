/* val_waves_circ.c - the circumferentially inhomogeneous plane-strain cylinder of seed appendix M
 * (E = 3.1e9 dyn/cm^2 (1 + 0.5 cos 2 theta), rho = 0.93 g/cm^3, nu = 0.48, r_p = 0.635 cm,
 * r_o = 7.62 cm, free outer surface, 10 us trapezoidal pulse with 1 us rise and fall) against an
 * independent 2-D finite-element solution (solver/waves/fe2d.c, nine-node elements in (r, theta) on a
 * quarter with symmetry planes), the product's two methods (`galerkin`, `finite_elements` at its
 * default mesh, waves_circ.c) against each other and the converged reference, and the mixed boundary conditions of appendix C against a 1-D
 * finite-element solution. --check prints TAP lines; --doc DIR writes DIR/waves_circ.md. */
#include "check.h"
#include "waves/fe2d.h"
#include "vdoc.h"
#include "waves/circ.h"
#include "waves/circ_fe.h"
#include "waves/waves_plane.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define RP 0.00635
#define RO 0.0762
#define EE 3.1e8
#define NU 0.48
#define RHO 930.0
#define NT 121 /* 0..120 us */

static const double TH[4] = {0, 1e-6, 9e-6, 10e-6}, FH[4] = {0, 1, 1, 0};
static const double THETA[3] = {0, M_PI / 4, M_PI / 2};
static double T[NT];

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static wt_circ *galerkin(int nr, int nh, int keep_m1, int enrich, double *secs)
{
    wt_circ_spec s;
    wt__circ_spec_default(&s);
    s.n_cos = 1;
    s.cos_order[0] = 2;
    s.cos_coef[0] = 0.5;
    s.n_radial = nr;
    s.n_harm = nh;
    s.keep_m1 = keep_m1;
    s.enrich = enrich;
    wt_circ *c = NULL;
    double t0 = now();
    if (wt__circ_create(&s, &c, NULL, NULL)) return NULL;
    if (secs) *secs = now() - t0;
    return c;
}

static wt_fe2d *fe_model(int na, int nb, double grade)
{
    wt_fe2d_spec fs = {.geom = WT_FE_POLAR, .a0 = RP, .a1 = RO, .b0 = 0, .b1 = M_PI / 2, .na = na, .nb = nb, .grade = grade,
                    .E = EE, .nu = NU, .rho = RHO, .ncos = 1, .order = {2}, .coef = {0.5}, .fix_v_b0 = 1, .fix_v_b1 = 1};
    return wt__fe2d_create(&fs);
}

/* FE static bore fields at the three angles: st[k][7] */
static void fe_static(int na, int nb, double grade, double st[3][7])
{
    wt_fe2d *f = fe_model(na, nb, grade);
    int n = wt__fe2d_ndof(f), nna, nnb;
    double *F = calloc(n, sizeof(double)), *u = calloc(n, sizeof(double));
    wt__fe2d_pressure_a0(f, 1.0, F);
    wt__fe2d_static(f, F, u);
    wt__fe2d_nodes(f, &nna, &nnb);
    for (int k = 0; k < 3; k++) wt__fe2d_fields(f, u, 0, k * (nnb - 1) / 2, 1.0, st[k]);
    free(F), free(u);
    wt__fe2d_free(f);
}

/* FE transient bore histories out[(k * 7 + m) * NT + i]; returns seconds */
static double fe_transient(int na, int nb, double grade, double *out)
{
    double t0 = now();
    wt_fe2d *f = fe_model(na, nb, grade);
    int n = wt__fe2d_ndof(f), nna, nnb;
    double *F = calloc(n, sizeof(double));
    wt__fe2d_pressure_a0(f, 1.0, F);
    wt__fe2d_nodes(f, &nna, &nnb);
    int ia[3] = {0, 0, 0}, ib[3] = {0, (nnb - 1) / 2, nnb - 1};
    wt__fe2d_transient(f, F, 1.0, 4, TH, FH, 3, ia, ib, NT, T, 0.8, out);
    free(F);
    wt__fe2d_free(f);
    return now() - t0;
}

/* The product's finite_elements method (circ_fe.h, the default mesh of waves_circ.c: 40 x 16 over the
 * quarter) at the three bore stations: out[(k * 7 + m) * NT + i]; returns seconds. */
static double product_fe_transient(double *out)
{
    wt_waves_cos_term term = {2, 0.5};
    wt_waves_station st[3];
    for (int k = 0; k < 3; k++) st[k] = (wt_waves_station){RP, 0, THETA[k]};
    wt_waves_spec s;
    memset(&s, 0, sizeof s);
    s.r_inner = RP, s.r_outer = RO, s.material.E = EE, s.material.poisson = NU, s.material.density = RHO;
    s.n_cos = 1, s.cos_terms = &term, s.load.amplitude = 1.0;
    s.load.history = (wt_waves_history){4, (double *)TH, (double *)FH};
    s.n_stations = 3, s.stations = st;
    double t0 = now();
    wt__circ_fe_histories(&s, 40, 16, T, NT, out, NULL, NULL);
    return now() - t0;
}

static void gal_transient(const wt_circ *c, double *out)
{
    wt_waves_history h = {4, (double *)TH, (double *)FH};
    for (int k = 0; k < 3; k++) {
        double *o[WT_CIRC_NF];
        for (int m = 0; m < WT_CIRC_NF; m++) o[m] = out + ((size_t)k * 7 + m) * NT;
        wt__circ_history(c, &h, RP, THETA[k], T, NT, o);
    }
}

/* max |a - b| / max |b| over the history of field m at angle k */
static double hist_err(const double *a, const double *b, int k, int m)
{
    double mx = 0, e = 0;
    for (int i = 0; i < NT; i++) {
        double x = a[((size_t)k * 7 + m) * NT + i], y = b[((size_t)k * 7 + m) * NT + i];
        mx = fmax(mx, fabs(y));
        e = fmax(e, fabs(x - y));
    }
    return e / mx;
}

/* ---- mixed boundary conditions: 1-D radial finite elements (linear, lumped mass, explicit) */
static void mixed_fe1d(int ne, double U0, double t_rel, int nt, const double *t, double *u_out, double *s_out, double r_st)
{
    double lam = EE * NU / ((1 + NU) * (1 - 2 * NU)), mu = EE / (2 * (1 + NU)), M2 = lam + 2 * mu;
    int nn = ne + 1;
    double *r = malloc(sizeof(double) * nn), *m = calloc(nn, sizeof(double)), *u = calloc(nn, sizeof(double)),
           *v = calloc(nn, sizeof(double)), *fint = calloc(nn, sizeof(double));
    for (int i = 0; i < nn; i++) r[i] = RP + (RO - RP) * i / ne;
    double h = (RO - RP) / ne, dt = 0.4 * h / sqrt(M2 / RHO);
    for (int e = 0; e < ne; e++) {
        m[e] += RHO * h * (2 * r[e] + r[e + 1]) / 6;
        m[e + 1] += RHO * h * (r[e] + 2 * r[e + 1]) / 6;
    }
    int ist = (int)floor((r_st - RP) / h + 0.5);
    double tc = 0, up0 = 0;
    int rec = 0;
    const double g[2] = {-0.5773502691896258, 0.5773502691896258};
    while (rec < nt) {
        /* prescribed displacement (velocity ramp over 1 us to U0) before release */
        double tt = tc, ub = tt < 1e-6 ? 0.5 * U0 * tt * tt / 1e-6 : U0 * (tt - 0.5e-6);
        int presc = tc <= t_rel;
        if (presc) u[0] = ub;
        memset(fint, 0, sizeof(double) * nn);
        for (int e = 0; e < ne; e++)
            for (int q = 0; q < 2; q++) {
                double x = g[q], N0 = 0.5 * (1 - x), N1 = 0.5 * (1 + x), rr = N0 * r[e] + N1 * r[e + 1];
                double du = (u[e + 1] - u[e]) / h, uu = N0 * u[e] + N1 * u[e + 1];
                double srr = M2 * du + lam * uu / rr, stt = lam * du + M2 * uu / rr, w = 0.5 * h * rr;
                fint[e] += w * (srr * (-1 / h) + stt * N0 / rr);
                fint[e + 1] += w * (srr * (1 / h) + stt * N1 / rr);
            }
        while (rec < nt && t[rec] <= tc + 1e-15) {
            u_out[rec] = u[ist];
            double du = ist < ne ? (u[ist + 1] - u[ist]) / h : (u[ist] - u[ist - 1]) / h;
            s_out[rec] = M2 * du + lam * u[ist] / r[ist];
            rec++;
        }
        for (int i = 0; i < nn; i++) {
            if (i == 0 && presc) continue;
            v[i] += dt * (-fint[i]) / m[i];
        }
        for (int i = 0; i < nn; i++) u[i] += dt * v[i];
        if (presc) {
            double tn = tc + dt;
            u[0] = tn < 1e-6 ? 0.5 * U0 * tn * tn / 1e-6 : U0 * (tn - 0.5e-6);
            v[0] = (u[0] - up0) / dt;
        }
        up0 = u[0];
        tc += dt;
    }
    free(r), free(m), free(u), free(v), free(fint);
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    for (int i = 0; i < NT; i++) T[i] = i * 1e-6;
    vdoc d;
    if (vdoc_open(&d, argc, argv, "waves_circ")) return 2;
    FILE *md = d.md;

    /* --- static */
    double fe[3][7], fe2[3][7];
    fe_static(80, 32, 20, fe);
    fe_static(40, 16, 20, fe2);
    wt_circ *cg = galerkin(60, 5, 1, 1, NULL), *cs = galerkin(60, 5, 0, 0, NULL);
    double gs[3][WT_CIRC_NF], ss[3][WT_CIRC_NF];
    for (int k = 0; k < 3; k++) {
        wt__circ_static(cg, RP, THETA[k], gs[k]);
        wt__circ_static(cs, RP, THETA[k], ss[k]);
        CHECK_REL(fe2[k][0], fe[k][0], 1e-3, "FE static u(r_p, %.0f deg) mesh-converged (40x16 vs 80x32)", THETA[k] * 180 / M_PI);
        CHECK_REL(gs[k][0], fe[k][0], 0.03, "static u(r_p, %.0f deg): Galerkin %.4e vs FE %.4e within 3%%", THETA[k] * 180 / M_PI, gs[k][0], fe[k][0]);
        CHECK_ABS(gs[k][6], fe[k][6], 0.10 * fabs(fe[0][6]), "static sigma_tt(r_p, %.0f deg): Galerkin %.3f vs FE %.3f p0 within 10%%", THETA[k] * 180 / M_PI, gs[k][6], fe[k][6]);
    }
    CHECK(fe[0][6] > 0, "static sigma_tt(r_p, 0) = %+.2f p0 is tensile: the seed's -6 p0 over-stress does not stand", fe[0][6]);
    CHECK(fabs(fe[0][6]) < 3, "static |sigma_tt| at the bore %.2f p0 far below the 13 p0 of appendix B", fe[0][6]);
    CHECK(fabs(ss[0][0] - fe[0][0]) > 3 * fabs(gs[0][0] - fe[0][0]), "dropping the m = 1, n >= 2 functions (seed set) worsens u(r_p, 0): %.1f%% vs %.1f%%",
          100 * fabs(ss[0][0] / fe[0][0] - 1), 100 * fabs(gs[0][0] / fe[0][0] - 1));
    int nc;
    const double *fcg = wt__circ_coupled_freqs(cg, &nc);
    CHECK(fcg[0] > 1.4e3 && fcg[0] < 1.65e3, "coupled fundamental %.0f Hz (seed: 2.6 kHz; homogeneous n = 2 mode: 1.60 kHz)", fcg[0]);

    /* --- transient */
    double *ref = malloc(sizeof(double) * 3 * 7 * NT), *gt = malloc(sizeof(double) * 3 * 7 * NT);
    double t_fe = fe_transient(80, 32, 3, ref), t_gal;
    wt_circ *ct = galerkin(150, 8, 1, 1, &t_gal);
    double t0 = now();
    gal_transient(ct, gt);
    t_gal += now() - t0;
    for (int k = 0; k < 3; k++) {
        double eu = hist_err(gt, ref, k, 0), es = hist_err(gt, ref, k, 6);
        CHECK(eu < 0.03, "transient u(r_p, %.0f deg) history: Galerkin 150x8 vs FE, max error %.1f%% of peak (< 3%%)", THETA[k] * 180 / M_PI, 100 * eu);
        CHECK(es < 0.10, "transient sigma_tt(r_p, %.0f deg) history: max error %.1f%% of peak (< 10%%)", THETA[k] * 180 / M_PI, 100 * es);
    }
    double *pf = malloc(sizeof(double) * 3 * 7 * NT), t_pf = product_fe_transient(pf);
    for (int k = 0; k < 3; k++) {
        double eg = hist_err(pf, gt, k, 0), er = hist_err(pf, ref, k, 0), es = hist_err(pf, gt, k, 6);
        CHECK(eg < 0.03, "product methods: u(r_p, %.0f deg) finite_elements (default mesh) vs galerkin 150x8 within 3%% of peak (%.1f%%)",
              THETA[k] * 180 / M_PI, 100 * eg);
        CHECK(es < 0.10, "product methods: sigma_tt(r_p, %.0f deg) within 10%% of peak (%.1f%%)", THETA[k] * 180 / M_PI, 100 * es);
        CHECK(er < 0.04, "finite_elements default mesh vs the FE 80x32 reference: u within 4%% (%.1f%%)", 100 * er);
    }
    double pk = 0, tpk = 0;
    for (int i = 10; i < NT; i++)
        if (ref[6 * NT + i] > pk) pk = ref[6 * NT + i], tpk = T[i];
    CHECK(pk < 2.0, "transient tensile sigma_tt(r_p, 0) after the pulse peaks at %.2f p0 (t = %.0f us), not 3.5 p0 at 90 us", pk, tpk * 1e6);

    /* --- mixed boundary conditions vs 1-D FE (homogeneous, prescribed velocity 10 m/s, release 23 us),
     * on the axisymmetric modes of the plane-strain solver (waves_plane.c) */
    wt_circ_spec sh;
    wt__circ_spec_default(&sh);
    sh.n_radial = 200;
    wt_circ *chom = NULL;
    wt__circ_create(&sh, &chom, NULL, NULL);
    double tv[3] = {0, 1e-6, 200e-6}, fv[3] = {0, 10.0, 10.0};
    wt_waves_history vel = {3, tv, fv};
    int ntm = 61;
    double tm[61], um[61], sm[61], uf[61], sf[61], umb[61], sfb[61], pb[61];
    for (int i = 0; i < ntm; i++) tm[i] = i * 1e-6;
    double rst = 2 * RP;
    wt_radial_layer_def lay = {RO, EE, RHO, NU};
    wt_radial_def rd = {WT_RADIAL_PLANE_STRAIN, WT_INNER_TRACTION, WT_OUTER_FREE, RP, 1, &lay, 0.0};
    wt_radial *rad = NULL;
    wt__radial_create(&rd, &rad, NULL);
    wt_radial_load vl = {WT_LOAD_RADIAL_VELOCITY, 1.0, &vel, 0, 0, 0, WT_SLS_EXACT};
    wt_radial_hist mh[2] = {{rst, um, NULL, sm, NULL, NULL, NULL}, {RP, umb, NULL, NULL, NULL, NULL, NULL}};
    if (wt__radial_mixed(rad, &vl, 23e-6, 0.01e-6, 200, tm, (size_t)ntm, mh, 2, pb, NULL) != WT_OK) return 1;
    wt__radial_free(rad);
    mixed_fe1d(1500, 10.0, 23e-6, ntm, tm, uf, sf, rst);
    double ufb[61];
    mixed_fe1d(1500, 10.0, 23e-6, ntm, tm, ufb, sfb, RP);
    double mu_ = 0, eu_ = 0, ms_ = 0, es_ = 0, mub = 0, eub = 0;
    for (int i = 0; i < ntm; i++) {
        mu_ = fmax(mu_, fabs(uf[i])), eu_ = fmax(eu_, fabs(um[i] - uf[i]));
        ms_ = fmax(ms_, fabs(sf[i])), es_ = fmax(es_, fabs(sm[i] - sf[i]));
        mub = fmax(mub, fabs(ufb[i])), eub = fmax(eub, fabs(umb[i] - ufb[i]));
    }
    CHECK(eub / mub < 0.01, "mixed: bore displacement, modal vs 1-D FE within 1%% of peak (%.2f%%)", 100 * eub / mub);
    CHECK(eu_ / mu_ < 0.02, "mixed: u(2 r_p), modal vs 1-D FE within 2%% of peak (%.2f%%)", 100 * eu_ / mu_);
    CHECK(es_ / ms_ < 0.15, "mixed: sigma_rr(2 r_p), modal vs 1-D FE within 15%% of peak, limited by the sharp release front (%.2f%%)", 100 * es_ / ms_);

    if (md) {
        fprintf(md, "## Circumferential inhomogeneity (seed appendix M section 2, appendices B, C)\n\n");
        fprintf(md, "Plane-strain cylinder r_p = 0.635 cm, r_o = 7.62 cm, E = 3.1e9 dyn/cm^2 (1 + 0.5 cos 2 theta), "
                    "nu = 0.48, rho = 0.93 g/cm^3, free outer surface, uniform unit pressure p0 on the bore. "
                    "Reference: nine-node finite elements in (r, theta) on a quarter with symmetry planes "
                    "(tests/lib/wt_fe2d.c). sigma_tt at the bore is taken from the hoop strain with sigma_rr = -p0 "
                    "imposed (`sigma_tt_bc`, see circ.c); the direct constitutive value of the truncated Galerkin "
                    "expansion is shown beside it.\n\n");
        fprintf(md, "### Static, at r = r_p\n\n| theta | FE u (m) | FE sigma_tt/p0 | Galerkin u | Galerkin sigma_tt_bc | Galerkin sigma_tt direct | seed trial set u | seed set sigma_tt_bc | seed set sigma_tt direct |\n|---|---|---|---|---|---|---|---|---|\n");
        for (int k = 0; k < 3; k++)
            fprintf(md, "| %.0f deg | %.4e | %.3f | %.4e | %.3f | %.3f | %.4e | %.3f | %.3f |\n", THETA[k] * 180 / M_PI, fe[k][0], fe[k][6], gs[k][0], gs[k][6], gs[k][3], ss[k][0], ss[k][6], ss[k][3]);
        fprintf(md, "\nGalerkin: 60 radial trial functions per harmonic, harmonics n = 0, 2, ..., 8, with the m = 1, n >= 2 "
                    "modes kept and the static harmonic solutions of Eq. (C1)-(C7) added. Seed trial set: same counts, "
                    "m = 1, n >= 2 dropped, no static harmonics (Appendix C). FE: 80 x 32 elements, grading 20.\n\n");
        fprintf(md, "Static convergence of u(r_p, 0) and sigma_tt_bc(r_p, 0) (FE: %.4e m, %.3f p0):\n\n| radial | harmonics | u (validated set) | sigma_tt_bc | u (seed set) | sigma_tt_bc (seed set) |\n|---|---|---|---|---|---|\n",
                fe[0][0], fe[0][6]);
        int nrs[3] = {20, 40, 80}, nhs[3] = {3, 5, 7};
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) {
                wt_circ *x = galerkin(nrs[a], nhs[b], 1, 1, NULL), *y = galerkin(nrs[a], nhs[b], 0, 0, NULL);
                double ox[WT_CIRC_NF], oy[WT_CIRC_NF];
                wt__circ_static(x, RP, 0, ox);
                wt__circ_static(y, RP, 0, oy);
                fprintf(md, "| %d | %d | %.4e | %.3f | %.4e | %.3f |\n", nrs[a], nhs[b], ox[0], ox[6], oy[0], oy[6]);
                wt__circ_free(x), wt__circ_free(y);
            }
        fprintf(md, "\n### Transient, 10 us trapezoidal pulse, histories 0-120 us at r = r_p\n\n"
                    "Max |Galerkin - FE| over the history divided by the FE peak (FE 80 x 32, grading 3, explicit central differences):\n\n"
                    "| radial x harmonics | build + histories (s) | u 0 | u 45 | u 90 | sigma_tt 0 | sigma_tt 45 | sigma_tt 90 |\n|---|---|---|---|---|---|---|---|\n");
        int cases[3][2] = {{40, 4}, {60, 6}, {100, 8}};
        for (int q = 0; q < 4; q++) {
            if (q == 3) { /* the run of the checks */
                gal_transient(ct, gt);
                fprintf(md, "| 150 x 8 | %.1f | %.1f%% | %.1f%% | %.1f%% | %.1f%% | %.1f%% | %.1f%% |\n", t_gal, 100 * hist_err(gt, ref, 0, 0),
                        100 * hist_err(gt, ref, 1, 0), 100 * hist_err(gt, ref, 2, 0), 100 * hist_err(gt, ref, 0, 6),
                        100 * hist_err(gt, ref, 1, 6), 100 * hist_err(gt, ref, 2, 6));
                break;
            }
            double secs;
            wt_circ *x = galerkin(cases[q][0], cases[q][1], 1, 1, &secs);
            double tq = now();
            gal_transient(x, gt);
            secs += now() - tq;
            fprintf(md, "| %d x %d | %.1f | %.1f%% | %.1f%% | %.1f%% | %.1f%% | %.1f%% | %.1f%% |\n", cases[q][0], cases[q][1], secs,
                    100 * hist_err(gt, ref, 0, 0), 100 * hist_err(gt, ref, 1, 0), 100 * hist_err(gt, ref, 2, 0),
                    100 * hist_err(gt, ref, 0, 6), 100 * hist_err(gt, ref, 1, 6), 100 * hist_err(gt, ref, 2, 6));
            wt__circ_free(x);
        }
        double *r2 = malloc(sizeof(double) * 3 * 7 * NT);
        fe_transient(40, 16, 3, r2);
        fprintf(md, "| FE 40 x 16 vs 80 x 32 | | %.1f%% | %.1f%% | %.1f%% | %.1f%% | %.1f%% | %.1f%% |\n\n", 100 * hist_err(r2, ref, 0, 0),
                100 * hist_err(r2, ref, 1, 0), 100 * hist_err(r2, ref, 2, 0), 100 * hist_err(r2, ref, 0, 6), 100 * hist_err(r2, ref, 1, 6),
                100 * hist_err(r2, ref, 2, 6));
        free(r2);
        fprintf(md, "| product `finite_elements` (default mesh, 40 x 16) | %.2f | %.1f%% | %.1f%% | %.1f%% | %.1f%% | %.1f%% | %.1f%% |\n",
                t_pf, 100 * hist_err(pf, ref, 0, 0), 100 * hist_err(pf, ref, 1, 0), 100 * hist_err(pf, ref, 2, 0),
                100 * hist_err(pf, ref, 0, 6), 100 * hist_err(pf, ref, 1, 6), 100 * hist_err(pf, ref, 2, 6));
        fprintf(md, "| product `finite_elements` vs `galerkin` 150 x 8 | | %.1f%% | %.1f%% | %.1f%% | %.1f%% | %.1f%% | %.1f%% |\n\n",
                100 * hist_err(pf, gt, 0, 0), 100 * hist_err(pf, gt, 1, 0), 100 * hist_err(pf, gt, 2, 0),
                100 * hist_err(pf, gt, 0, 6), 100 * hist_err(pf, gt, 1, 6), 100 * hist_err(pf, gt, 2, 6));
        fprintf(md, "FE 80 x 32 transient: %.1f s. The product's default method for this model is `finite_elements` "
                    "(inhomogeneity.circumferential.method; `galerkin` is the seed's): at its default mesh it reaches the "
                    "accuracy of Galerkin 150 x 8 against the reference in %.2f s against %.1f s.\n\n",
                t_fe, t_pf, t_gal);
        fprintf(md, "FE histories (r = r_p), every 10 us:\n\n| t (us) | u 0 (m) | u 45 | u 90 | sigma_tt 0 / p0 | sigma_tt 45 | sigma_tt 90 |\n|---|---|---|---|---|---|---|\n");
        for (int i = 0; i < NT; i += 10)
            fprintf(md, "| %.0f | %.3e | %.3e | %.3e | %.3f | %.3f | %.3f |\n", T[i] * 1e6, ref[0 * NT + i], ref[7 * NT + i], ref[14 * NT + i], ref[6 * NT + i], ref[13 * NT + i], ref[20 * NT + i]);
        fprintf(md, "\n### The seed's figures beside the converged solutions\n\n| quantity | seed | Galerkin (validated set) | FE |\n|---|---|---|---|\n");
        fprintf(md, "| static sigma_tt(r_p, 0) | -6 p0 (app. M), 13 p0 max (app. B) | %+.2f p0 | %+.2f p0 |\n", gs[0][6], fe[0][6]);
        fprintf(md, "| static sigma_tt(r_p, 90 deg) | +2 p0 | %+.2f p0 | %+.2f p0 |\n", gs[2][6], fe[2][6]);
        fprintf(md, "| static u(r_p, 45)/u(r_p, 0) | about 1/2 | %.2f | %.2f |\n", gs[1][0] / gs[0][0], fe[1][0] / fe[0][0]);
        fprintf(md, "| transient tensile sigma_tt(r_p, 0) peak after the pulse | 3.5 p0 at 90 us | | %.2f p0 at %.0f us |\n", pk, tpk * 1e6);
        {
            double p0_ = 0, p9 = 0, g0 = 0, g9 = 0;
            for (int i = 0; i < NT; i++) {
                p0_ = fmax(p0_, ref[i]), p9 = fmax(p9, ref[14 * NT + i]);
                g0 = fmax(g0, gt[i]), g9 = fmax(g9, gt[14 * NT + i]);
            }
            fprintf(md, "| transient peak u(r_p, 0) / peak u(r_p, 90 deg) | about 1/2 | %.2f | %.2f |\n", g0 / g9, p0_ / p9);
        }
        fprintf(md, "| coupled fundamental | 2.6 kHz | %.0f Hz | |\n", fcg[0]);
        fprintf(md, "| homogeneous axisymmetric fundamental | 6.1 kHz | %.0f Hz | |\n\n", wt__circ_mode_freqs(chom, 0, &nc)[0]);
        fprintf(md, "Where the seed and the converged solutions agree (the axisymmetric fundamental, the transient u at theta = 0 "
                    "about half that at 90 deg) the table shows it. "
                    "The Galerkin solution with the validated trial set and the finite elements agree (static u within "
                    "0.5 %%, static sigma_tt within a few per cent); neither shows the seed's static over-stress: at the "
                    "bore sigma_tt stays tensile and of order p0 at every angle (largest at theta = 0 where E is largest), "
                    "and the transient hoop stress at theta = 0 does not reach 3.5 p0. Nor does a truncated expansion with the "
                    "seed's own trial set reproduce them: its direct constitutive sigma_tt(r_p, 0) is %+.2f p0 (table above). "
                    "What the seed's trial set does show is why its stresses at the bore are fragile: every mode is traction "
                    "free on the bore while the modulated Lame term gives sigma_rr = -(1 + 0.5 cos 2 theta) p0 there, so the "
                    "expansion cannot meet the traction condition, and with lambda/mu = 24 the error of its volumetric strain "
                    "is magnified in the direct sigma_tt (compare the 'direct' columns with sigma_tt_bc and the FE). Dropping the "
                    "m = 1, n >= 2 functions, as Appendix C does, only removes trial functions: in a Galerkin (Ritz) method "
                    "that cannot improve the energy-norm solution, and here it moves u(r_p, 0) %.0f %% away from the FE value. The lowest "
                    "coupled frequency is %.0f Hz, below the homogeneous n = 2 mode (1.60 kHz) because the modulus is "
                    "halved at theta = 90 deg; it is not the seed's 2.6 kHz.\n\n", ss[0][3], 100 * fabs(ss[0][0] / fe[0][0] - 1), fcg[0]);
        fprintf(md, "### Mixed boundary conditions (appendix C): prescribed motion, then pressure release\n\n"
                    "Homogeneous cylinder, bore velocity ramped to 10 m/s in 1 us, released at 23 us; modal solution "
                    "(200 axisymmetric modes of the plane-strain solver, waves_plane.c; bore pressure found by collocation "
                    "every 0.01 us) against 1-D radial finite "
                    "elements (1500 linear elements, explicit). Max error / peak: bore u %.2f %%, u(2 r_p) %.2f %%, "
                    "sigma_rr(2 r_p) %.2f %%.\n\n| t (us) | bore p (Pa) | u(2 r_p) modal | u(2 r_p) FE | sigma_rr(2 r_p) modal | FE |\n|---|---|---|---|---|---|\n",
                100 * eub / mub, 100 * eu_ / mu_, 100 * es_ / ms_);
        for (int i = 0; i < ntm; i += 5) fprintf(md, "| %.0f | %.4g | %.4e | %.4e | %.4g | %.4g |\n", tm[i] * 1e6, pb[i], um[i], uf[i], sm[i], sf[i]);
        fprintf(md, "\n");
        /* plots: Galerkin 150 x 8 against FE */
        gal_transient(ct, gt);
        double tus[NT], yg[3][NT], yf[3][NT], sg[3][NT], sf_[3][NT];
        for (int i = 0; i < NT; i++) {
            tus[i] = T[i] * 1e6;
            for (int k = 0; k < 3; k++) {
                yg[k][i] = 1e12 * gt[(size_t)k * 7 * NT + i];
                yf[k][i] = 1e12 * ref[(size_t)k * 7 * NT + i];
                sg[k][i] = gt[((size_t)k * 7 + 6) * NT + i];
                sf_[k][i] = ref[((size_t)k * 7 + 6) * NT + i];
            }
        }
        vplot_series su[6], ss_[6];
        const char *lab[6] = {"Galerkin 0 deg", "FE 0 deg", "Galerkin 45 deg", "FE 45 deg", "Galerkin 90 deg", "FE 90 deg"};
        for (int k = 0; k < 3; k++) {
            su[2 * k] = (vplot_series){tus, yg[k], NT, 0, 1 + k, lab[2 * k]};
            su[2 * k + 1] = (vplot_series){tus, yf[k], NT, 1, 1 + k, lab[2 * k + 1]};
            ss_[2 * k] = (vplot_series){tus, sg[k], NT, 0, 1 + k, lab[2 * k]};
            ss_[2 * k + 1] = (vplot_series){tus, sf_[k], NT, 1, 1 + k, lab[2 * k + 1]};
        }
        fprintf(md, "Histories at the bore, Galerkin 150 x 8 (lines) and FE 80 x 32 (markers):\n\n");
        vdoc_plot(&d, "waves_circ_u.svg", "u(r_p, t), E = E0 (1 + 0.5 cos 2 theta)", "t (us)", "u (pm per Pa)", su, 6);
        vdoc_plot(&d, "waves_circ_stt.svg", "sigma_tt(r_p, t) / p0", "t (us)", "sigma_tt / p0", ss_, 6);
    }
    (void)t_gal;
    free(pf);
    free(ref), free(gt);
    wt__circ_free(cg), wt__circ_free(cs), wt__circ_free(ct), wt__circ_free(chom);
    return vdoc_close(&d);
}
