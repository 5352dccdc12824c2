/* test_waves_plane.c - the radial (plane strain / plane stress / pure shear) modal solver:
 * static solutions against the closed forms (Lame; seed Eq. C8 and D4), modal integrals and
 * orthogonality against quadrature, eigenvalues against the seed's dispersion determinants
 * (C7, D7) written out independently here, root counts, the segmented cylinder against the
 * one-piece one, the viscoelastic eigenvalue, load-path consistency, error paths, and the
 * spec-driven entry point. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_bessel.h>
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "waves/waves_plane.h"

/* Appendix M, Eq. (37). */
static const double E0 = 3.1e8, RHO = 930.0, NU = 0.48, RP = 0.00635, RO = 0.0762;

static wt_radial *make(wt_radial_kind kind, wt_radial_inner inner, wt_waves_outer outer, size_t nl,
                       const wt_radial_layer_def *L, double bf)
{
    wt_radial_layer_def one = {RO, E0, RHO, NU};
    wt_radial_def d = {kind, inner, outer, RP, L ? nl : 1, L ? L : &one, bf};
    wt_radial *s = NULL;
    wt_error e = {0};
    if (wt__radial_create(&d, &s, &e) != WT_OK) {
        printf("# create failed: %s\n", e.message);
        exit(2);
    }
    return s;
}

static void test_statics(void)
{
    double lam = E0 * NU / ((1 + NU) * (1 - 2 * NU)), mu = E0 / (2 * (1 + NU));
    double k = RP * RP / (RO * RO - RP * RP);
    wt_radial *s = make(WT_RADIAL_PLANE_STRAIN, WT_INNER_TRACTION, WT_OUTER_FREE, 0, NULL, 0);
    double rs[] = {RP, 0.011, 0.03, RO};
    for (int i = 0; i < 4; i++) {
        double r = rs[i], u, du, srr, stt, szz;
        wt__radial_static(s, r, &u, &du);
        wt__radial_stress(s, r, u, du, &srr, &stt, &szz, NULL);
        /* Lame, internal pressure 1, free outer, plane strain (stress positive in tension). */
        double ul = k * ((1 - 2 * NU) * (1 + NU) / E0 * r + (1 + NU) / E0 * RO * RO / r);
        CHECK_REL(u, ul, 1e-12, "plane strain static u at r = %.4g m (Lame)", r);
        CHECK_ABS(srr, k * (1 - RO * RO / (r * r)), 1e-12, "static sigma_rr at r = %.4g m (Lame)", r);
        CHECK_REL(stt, k * (1 + RO * RO / (r * r)), 1e-12, "static sigma_tt at r = %.4g m (Lame)", r);
        CHECK_REL(szz, 2 * NU * k, 1e-11, "static sigma_zz = 2 nu p k (plane strain)");
    }
    wt__radial_free(s);
    s = make(WT_RADIAL_PLANE_STRESS, WT_INNER_TRACTION, WT_OUTER_FREE, 0, NULL, 0);
    for (int i = 0; i < 4; i++) {
        double r = rs[i], u, du, szz;
        wt__radial_static(s, r, &u, &du);
        wt__radial_stress(s, r, u, du, NULL, NULL, &szz, NULL);
        CHECK_REL(u, k / E0 * ((1 - NU) * r + (1 + NU) * RO * RO / r), 1e-12, "plane stress static u at r = %.4g m", r);
        CHECK(szz == 0, "plane stress sigma_zz = 0");
    }
    wt__radial_free(s);
    /* Seed Eq. (C8): unit displacement at r_p, free outer (r_c = r_o). */
    s = make(WT_RADIAL_PLANE_STRAIN, WT_INNER_DISPLACEMENT, WT_OUTER_FREE, 0, NULL, 0);
    double A = RP / (RP * RP + (lam + mu) * RO * RO / mu), B = RP * (1 - A * RP);
    for (int i = 0; i < 4; i++) {
        double u, du;
        wt__radial_static(s, rs[i], &u, &du);
        CHECK_REL(u, A * rs[i] + B / rs[i], 1e-12, "static u_s = A r + B / r of Eq. (C8) at r = %.4g m", rs[i]);
    }
    wt__radial_free(s);
    /* Fixed outer: u(r_o) = 0. */
    s = make(WT_RADIAL_PLANE_STRAIN, WT_INNER_DISPLACEMENT, WT_OUTER_FIXED, 0, NULL, 0);
    double u, du;
    wt__radial_static(s, RO, &u, &du);
    CHECK_ABS(u, 0, 1e-14, "fixed outer: u_s(r_o) = 0");
    wt__radial_static(s, RP, &u, &du);
    CHECK_REL(u, 1, 1e-14, "u_s(r_p) = 1");
    wt__radial_free(s);
    /* Seed Eq. (D4): pure shear with the body force b_f (lengths in m). */
    double bf = 2 / (RO * RO * log(RP) - RP * RP / 2);
    s = make(WT_RADIAL_SHEAR, WT_INNER_DISPLACEMENT, WT_OUTER_FREE, 0, NULL, bf);
    for (int i = 0; i < 4; i++) {
        double r = rs[i], trz;
        wt__radial_static(s, r, &u, &du);
        wt__radial_stress(s, r, u, du, NULL, NULL, NULL, &trz);
        double D = 2 * RO * RO * log(RP) - RP * RP;
        CHECK_REL(u, (2 * RO * RO * log(r) - r * r) / D, 1e-12, "pure shear w_s of Eq. (D4) at r = %.4g m", r);
        CHECK_ABS(trz, E0 / (1 + NU) * (RO * RO - r * r) / (D * r), 1e-9 * E0 / RP, "tau_rz of Eq. (D4) at r = %.4g m", r);
    }
    wt__radial_free(s);
    /* Free-free shear under traction: inertia relief, tau(r_p) = -1, tau(r_o) = 0. */
    s = make(WT_RADIAL_SHEAR, WT_INNER_TRACTION, WT_OUTER_FREE, 0, NULL, 0);
    double trz;
    wt__radial_static(s, RP, &u, &du);
    wt__radial_stress(s, RP, u, du, NULL, NULL, NULL, &trz);
    CHECK_REL(trz, -1, 1e-12, "shear traction: tau_rz(r_p) = -1");
    wt__radial_static(s, RO, &u, &du);
    wt__radial_stress(s, RO, u, du, NULL, NULL, NULL, &trz);
    CHECK_ABS(trz, 0, 1e-12, "inertia relief: tau_rz(r_o) = 0");
    wt__radial_free(s);
}

struct qp {
    const wt_radial *s;
    size_t i, j;
    int what; /* 0: rho phi_i phi_j r, 1: rho u_s phi_i r, 2: rho u_s r */
    double rho;
};
static double integrand(double r, void *p)
{
    const struct qp *q = p;
    double a, da, b = 1, db;
    if (q->what == 2)
        a = 1, da = 0;
    else
        wt__radial_mode(q->s, q->i, r, &a, &da);
    if (q->what == 0)
        wt__radial_mode(q->s, q->j, r, &b, &db);
    else
        wt__radial_static(q->s, r, &b, &db);
    return q->rho * a * b * r;
}

/* int over the segments [edges] of the integrand, densities given. */
static double quad(const wt_radial *s, size_t i, size_t j, int what, const double *edges, const double *rho, size_t nl,
                   gsl_integration_workspace *ws)
{
    double sum = 0;
    for (size_t l = 0; l < nl; l++) {
        struct qp q = {s, i, j, what, rho[l]};
        gsl_function F = {integrand, &q};
        double v, e;
        /* nudge inside so that the segment rule picks this segment's coefficients */
        double a = edges[l] * (1 + 1e-13), b = edges[l + 1];
        gsl_integration_qag(&F, a, b, 0, 1e-12, 2000, GSL_INTEG_GAUSS61, ws, &v, &e);
        sum += v;
    }
    return sum;
}

static void test_integrals(void)
{
    gsl_integration_workspace *ws = gsl_integration_workspace_alloc(2000);
    /* Three segments of different E, density and poisson. */
    wt_radial_layer_def L[3] = {{0.02, 2.0e8, 900, 0.46}, {0.045, 4.5e8, 1050, 0.49}, {RO, 3.1e8, 930, 0.48}};
    double edges[] = {RP, 0.02, 0.045, RO}, rho[] = {900, 1050, 930};
    wt_radial_kind kinds[] = {WT_RADIAL_PLANE_STRAIN, WT_RADIAL_SHEAR};
    wt_radial_inner inners[] = {WT_INNER_TRACTION, WT_INNER_DISPLACEMENT};
    for (int ik = 0; ik < 2; ik++)
        for (int ii = 0; ii < 2; ii++) {
            wt_radial *s = make(kinds[ik], inners[ii], ik ? WT_OUTER_FIXED : WT_OUTER_FREE, 3, L, 0);
            CHECK_STATUS(wt__radial_solve_modes(s, 40), WT_OK, "40 modes of a 3-segment cylinder");
            size_t js[] = {0, 1, 7, 39};
            for (int a = 0; a < 4; a++) {
                size_t j = js[a];
                double N = quad(s, j, j, 0, edges, rho, 3, ws), Na = quad(s, j, 0, 1, edges, rho, 3, ws);
                CHECK_REL(wt__radial_norm(s, j), N, 1e-8, "%s %s: analytic norm of mode %zu vs quadrature",
                          ik ? "shear" : "plane strain", ii ? "displacement" : "traction", j);
                CHECK_ABS(wt__radial_participation(s, j) / sqrt(N), Na / sqrt(N),
                          1e-8 * fabs(quad(s, 0, 0, 2, edges, rho, 3, ws)) / sqrt(N) + 1e-9 * fabs(Na) / sqrt(N),
                          "%s %s: Green's-identity N_a of mode %zu vs quadrature", ik ? "shear" : "plane strain",
                          ii ? "displacement" : "traction", j);
            }
            double worst = 0;
            size_t pairs[][2] = {{0, 1}, {0, 39}, {3, 4}, {10, 20}, {38, 39}};
            for (int p = 0; p < 5; p++) {
                size_t i = pairs[p][0], j = pairs[p][1];
                double o = quad(s, i, j, 0, edges, rho, 3, ws) / sqrt(wt__radial_norm(s, i) * wt__radial_norm(s, j));
                if (fabs(o) > worst) worst = fabs(o);
            }
            CHECK(worst < 1e-8, "modes orthogonal in int rho phi_i phi_j r dr (worst %.2g)", worst);
            /* Each mode satisfies the boundary conditions. */
            double phi, dphi, srr, trz;
            wt__radial_mode(s, 5, RP, &phi, &dphi);
            wt__radial_stress(s, RP, phi, dphi, &srr, NULL, NULL, &trz);
            double sig = ik ? trz : srr, scale = (ik ? 1.0 : 3.0) * 4.5e8 * (fabs(dphi) + fabs(phi) / RP) + 1e-300;
            if (ii)
                CHECK_ABS(phi, 0, 1e-12 * fabs(dphi) * RO, "mode 5: u(r_p) = 0");
            else
                CHECK_ABS(sig / scale, 0, 1e-11, "mode 5: sigma(r_p) = 0");
            wt__radial_free(s);
        }
    gsl_integration_workspace_free(ws);
}

/* The seed's dispersion determinant (C7) for u(r_p) = 0, sigma_rr(r_o) = 0, and (D7). */
static double det_c7(double k)
{
    double lam = E0 * NU / ((1 + NU) * (1 - 2 * NU)), mu = E0 / (2 * (1 + NU)), x = k * RO;
    double a11 = gsl_sf_bessel_J1(k * RP), a12 = gsl_sf_bessel_Y1(k * RP);
    double j1p = gsl_sf_bessel_J0(x) - gsl_sf_bessel_J1(x) / x, y1p = gsl_sf_bessel_Y0(x) - gsl_sf_bessel_Y1(x) / x;
    double a21 = (lam + 2 * mu) * k * j1p + lam * gsl_sf_bessel_J1(x) / RO;
    double a22 = (lam + 2 * mu) * k * y1p + lam * gsl_sf_bessel_Y1(x) / RO;
    return a11 * a22 - a12 * a21;
}
static double det_d7(double k)
{
    /* J0(k r_p) Y0'(k r_o) - J0'(k r_o) Y0(k r_p), Z0' = -Z1 */
    return -gsl_sf_bessel_J0(k * RP) * gsl_sf_bessel_Y1(k * RO) + gsl_sf_bessel_J1(k * RO) * gsl_sf_bessel_Y0(k * RP);
}

static void test_dispersion(void)
{
    double lam = E0 * NU / ((1 + NU) * (1 - 2 * NU)), mu = E0 / (2 * (1 + NU));
    double cd = sqrt((lam + 2 * mu) / RHO), cs = sqrt(mu / RHO);
    struct {
        wt_radial_kind kind;
        double c;
        double (*det)(double);
        const char *name;
    } cases[] = {{WT_RADIAL_PLANE_STRAIN, cd, det_c7, "C7"}, {WT_RADIAL_SHEAR, cs, det_d7, "D7"}};
    for (int c = 0; c < 2; c++) {
        wt_radial *s = make(cases[c].kind, WT_INNER_DISPLACEMENT, WT_OUTER_FREE, 0, NULL, 0);
        size_t n = 120;
        CHECK_STATUS(wt__radial_solve_modes(s, n), WT_OK, "%zu modes (%s)", n, cases[c].name);
        /* Independent: scan the seed's determinant on a fine grid and refine each sign change
         * by bisection; the roots must be the modes, one for one. */
        double kmax = 0.5 * (wt__radial_omega(s, n - 1) + wt__radial_omega(s, n - 2)) / cases[c].c;
        int m = 60000, found = 0, match = 1;
        double prev = cases[c].det(kmax / m), worst = 0;
        for (int i = 2; i <= m; i++) {
            double k = kmax * i / m, d = cases[c].det(k);
            if ((d > 0) != (prev > 0)) {
                double a = kmax * (i - 1) / m, b = k, fa = prev;
                for (int it = 0; it < 80; it++) {
                    double mid = 0.5 * (a + b), fm = cases[c].det(mid);
                    if ((fm > 0) == (fa > 0))
                        a = mid, fa = fm;
                    else
                        b = mid;
                }
                double w = 0.5 * (a + b) * cases[c].c;
                if ((size_t)found < n) {
                    double e = fabs(w - wt__radial_omega(s, (size_t)found)) / w;
                    if (e > worst) worst = e;
                }
                found++;
            }
            prev = d;
        }
        match = found == (int)(n - 1);
        CHECK(match, "%s: the seed's determinant has %d roots below omega_%zu, the solver %zu", cases[c].name, found, n - 1,
              n - 1);
        CHECK(worst < 1e-11, "%s: roots agree with the determinant's to %.2g", cases[c].name, worst);
        CHECK(wt__radial_count_below(s, 0.5 * (wt__radial_omega(s, 49) + wt__radial_omega(s, 50))) == 50,
              "%s: Sturm count between modes 50 and 51 is 50", cases[c].name);
        wt__radial_free(s);
    }
    /* Plane strain, free-free (the appendix-M pressure case): fundamental 6.1 kHz (seed). */
    wt_radial *s = make(WT_RADIAL_PLANE_STRAIN, WT_INNER_TRACTION, WT_OUTER_FREE, 0, NULL, 0);
    wt__radial_solve_modes(s, 3);
    CHECK_REL(wt__radial_omega(s, 0) / (2 * M_PI), 6.1e3, 0.01, "fundamental axisymmetric resonance 6.1 kHz (appendix M)");
    CHECK_REL(wt__radial_speed(s, 0), 6.74e4 * 0.0254, 2e-3, "c_eps = c_d of Table I");
    wt__radial_free(s);
    s = make(WT_RADIAL_SHEAR, WT_INNER_TRACTION, WT_OUTER_FREE, 0, NULL, 0);
    wt__radial_solve_modes(s, 2);
    CHECK(wt__radial_omega(s, 0) > 0.5 * cs / RO, "free-free shear: the rigid mode is not among the elastic ones");
    CHECK_REL(wt__radial_speed(s, 0), 1.322e4 * 0.0254, 2e-3, "c_s of Table I");
    wt__radial_free(s);
}

static void hist_alloc(wt_radial_hist *h, double r, size_t n)
{
    double *m = calloc(6 * n, sizeof *m);
    wt_radial_hist x = {r, m, m + n, m + 2 * n, m + 3 * n, m + 4 * n, m + 5 * n};
    *h = x; /* h->u owns the block (hist_free) */
    // cppcheck-suppress memleak
}

static double maxdiff(const double *a, const double *b, size_t n, double *peak)
{
    double d = 0, p = 0;
    for (size_t k = 0; k < n; k++) {
        d = fmax(d, fabs(a[k] - b[k]));
        p = fmax(p, fabs(b[k]));
    }
    *peak = p;
    return d;
}

static void test_segments(void)
{
    /* Homogeneous cylinder cut into 45 equal segments vs one piece (issue 7 acceptance: 1e-8). */
    wt_radial_layer_def L[45];
    for (int i = 0; i < 45; i++) {
        wt_radial_layer_def x = {RP + (RO - RP) * (i + 1) / 45.0, E0, RHO, NU};
        L[i] = x;
    }
    L[44].r_outer = RO;
    wt_radial *one = make(WT_RADIAL_PLANE_STRAIN, WT_INNER_TRACTION, WT_OUTER_FREE, 0, NULL, 0);
    wt_radial *cut = make(WT_RADIAL_PLANE_STRAIN, WT_INNER_TRACTION, WT_OUTER_FREE, 45, L, 0);
    size_t n = 200, nt = 301;
    double tt[] = {0, 1e-6, 9e-6, 10e-6}, ff[] = {0, 1, 1, 0}, t[301];
    wt_waves_history h = {4, tt, ff};
    for (size_t k = 0; k < nt; k++) t[k] = 60e-6 * k / (nt - 1);
    wt_radial_load ld = {WT_LOAD_PRESSURE, 1.0, &h, 0, 0, 0, 0};
    double rs[] = {RP, 2 * RP, 4 * RP, 0.05};
    wt_radial_hist ha[4], hb[4];
    for (int i = 0; i < 4; i++) {
        hist_alloc(&ha[i], rs[i], nt);
        hist_alloc(&hb[i], rs[i], nt);
    }
    CHECK_STATUS(wt__radial_response(one, &ld, n, t, nt, ha, 4, NULL), WT_OK, "one-piece response");
    CHECK_STATUS(wt__radial_response(cut, &ld, n, t, nt, hb, 4, NULL), WT_OK, "45-segment response");
    double wf = 0;
    for (size_t j = 0; j < n; j++) wf = fmax(wf, fabs(wt__radial_omega(cut, j) / wt__radial_omega(one, j) - 1));
    CHECK(wf < 1e-12, "45 segments: the 200 frequencies equal the one-piece ones (%.2g)", wf);
    double worst = 0;
    for (int i = 0; i < 4; i++) {
        double *a[] = {ha[i].disp, ha[i].vel, ha[i].srr, ha[i].stt, ha[i].szz};
        double *b[] = {hb[i].disp, hb[i].vel, hb[i].srr, hb[i].stt, hb[i].szz};
        for (int c = 0; c < 5; c++) {
            double p, d = maxdiff(b[c], a[c], nt, &p);
            if (p > 0) worst = fmax(worst, d / p);
        }
    }
    CHECK(worst < 1e-8, "45 segments: u, du/dt and the stresses equal the one-piece histories (rel %.2g <= 1e-8)", worst);
    for (int i = 0; i < 4; i++) {
        free(ha[i].disp);
        free(hb[i].disp);
    }
    wt__radial_free(one);
    wt__radial_free(cut);
}

static void test_loads(void)
{
    /* A velocity step V from t = 0 is the displacement ramp V t: two code paths, one answer. */
    wt_radial *s = make(WT_RADIAL_PLANE_STRAIN, WT_INNER_DISPLACEMENT, WT_OUTER_FREE, 0, NULL, 0);
    size_t nt = 201;
    double t[201];
    for (size_t k = 0; k < nt; k++) t[k] = 40e-6 * k / (nt - 1);
    double ts[] = {0, 50e-6}, fs[] = {1, 1}, fr[] = {0, 50e-6};
    wt_waves_history step = {2, ts, fs}, ramp = {2, ts, fr};
    wt_radial_load lv = {WT_LOAD_RADIAL_VELOCITY, 100.0, &step, 0, 0, 0, 0};
    wt_radial_load lu = {WT_LOAD_RADIAL_DISPLACEMENT, 100.0, &ramp, 0, 0, 0, 0};
    wt_radial_hist a, b;
    hist_alloc(&a, 2 * RP, nt);
    hist_alloc(&b, 2 * RP, nt);
    wt__radial_response(s, &lv, 100, t, nt, &a, 1, NULL);
    wt__radial_response(s, &lu, 100, t, nt, &b, 1, NULL);
    double p, d = maxdiff(a.disp, b.disp, nt, &p);
    CHECK(d <= 1e-10 * p, "radial velocity step = displacement ramp: u (%.2g)", d / p);
    d = maxdiff(a.srr, b.srr, nt, &p);
    CHECK(d <= 1e-9 * p, "radial velocity step = displacement ramp: sigma_rr (%.2g)", d / p);
    d = maxdiff(a.vel, b.vel, nt, &p);
    CHECK(d <= 1e-9 * p, "radial velocity step = displacement ramp: du/dt (%.2g)", d / p);
    /* At r_p the prescribed motion holds exactly. */
    wt_radial_hist c;
    hist_alloc(&c, RP, nt);
    wt__radial_response(s, &lv, 100, t, nt, &c, 1, NULL);
    CHECK_REL(c.disp[150], 100.0 * t[150], 1e-12, "u(r_p) = V t exactly");
    CHECK_REL(c.vel[150], 100.0, 1e-12, "du/dt(r_p) = V exactly");
    free(a.disp);
    free(b.disp);
    free(c.disp);
    wt__radial_free(s);

    /* A slow pressure ramp (10 ms) seen at 5 ms: quasi-static, u -> u_s p(t). */
    s = make(WT_RADIAL_PLANE_STRAIN, WT_INNER_TRACTION, WT_OUTER_FREE, 0, NULL, 0);
    double tq[] = {0, 10e-3}, fq[] = {0, 1}, tk[] = {5e-3};
    wt_waves_history slow = {2, tq, fq};
    wt_radial_load lp = {WT_LOAD_PRESSURE, 2.0, &slow, 0, 0, 0, 0};
    wt_radial_hist q;
    hist_alloc(&q, 3 * RP, 1);
    wt__radial_response(s, &lp, 50, tk, 1, &q, 1, NULL);
    double us, dus;
    wt__radial_static(s, 3 * RP, &us, &dus);
    /* the kink at t = 0 leaves a free vibration of relative size 1 / (omega_1 T) = 2.6e-3 */
    CHECK_REL(q.disp[0], us * 2.0 * 0.5, 4e-3, "slow pressure: quasi-static displacement");
    free(q.disp);
    /* Pressure: sigma_rr(r_p) = -p(t) at every time, whatever the mode count. */
    double tt[] = {0, 1e-6, 9e-6, 10e-6}, ff[] = {0, 1, 1, 0};
    wt_waves_history trap = {4, tt, ff};
    lp.history = &trap;
    lp.amplitude = 5.0;
    hist_alloc(&q, RP, nt);
    wt__radial_response(s, &lp, 10, t, nt, &q, 1, NULL);
    double err = 0;
    for (size_t k = 0; k < nt; k++) err = fmax(err, fabs(q.srr[k] + 5.0 * wt__waves_history_eval(&trap, t[k])));
    CHECK(err < 1e-12 * 5, "pressure load: sigma_rr(r_p) = -p exactly (%.2g Pa)", err);
    free(q.disp);

    /* Errors. */
    wt_radial_hist e1;
    hist_alloc(&e1, RP, 2);
    wt_progress pg;
    wt_progress_init(&pg);
    wt_radial_load bad = {WT_LOAD_RADIAL_DISPLACEMENT, 1, &trap, 0, 0, 0, 0};
    CHECK_STATUS(wt__radial_response(s, &bad, 10, t, 2, &e1, 1, &pg), WT_EINVAL, "displacement load on a traction model");
    bad.kind = WT_LOAD_SHEAR;
    CHECK_STATUS(wt__radial_response(s, &bad, 10, t, 2, &e1, 1, NULL), WT_EINVAL, "shear load on a radial model");
    CHECK_STATUS(wt__radial_solve_modes(s, (size_t)1 << 24), WT_ETOOBIG, "too many modes refused");
    atomic_int flag = 1;
    wt_progress_init(&pg);
    pg.cancel = &flag;
    CHECK_STATUS(wt__radial_response(s, &lp, 64, t, 2, &e1, 1, &pg), WT_ECANCELED, "cancel flag stops the modal sum");
    free(e1.disp);
    wt__radial_free(s);

    wt_radial_layer_def badl[2] = {{0.03, E0, RHO, NU}, {0.02, E0, RHO, NU}};
    wt_radial_def dd = {WT_RADIAL_PLANE_STRAIN, WT_INNER_TRACTION, WT_OUTER_FREE, RP, 2, badl, 0};
    wt_radial *x = (wt_radial *)1;
    wt_error er = {0};
    CHECK(wt__radial_create(&dd, &x, &er) == WT_EINVAL && x == NULL && er.message[0], "decreasing radii refused");
    badl[1].r_outer = RO;
    badl[1].poisson = 0.5;
    wt_error_clear(&er);
    CHECK_STATUS(wt__radial_create(&dd, &x, &er), WT_EINVAL, "poisson 0.5 refused");
    dd.n_layers = 0;
    CHECK_STATUS(wt__radial_create(&dd, &x, NULL), WT_EINVAL, "no segment refused");
}

static void test_sls(void)
{
    double wo = 2 * M_PI * 50e3, ts = 2e-6, te = 1e-6, wr, wi;
    CHECK_STATUS(wt__sls_omega(wo, ts, te, 0, &wr, &wi), WT_OK, "complex eigenvalue of the standard linear solid");
    double complex w = wr + I * wi, beta = (1 + I * w * ts) / (1 + I * w * te);
    CHECK(cabs(w * w - wo * wo * beta) < 1e-12 * wo * wo, "omega^2 = omega_o^2 beta(omega) (Eq. 33)");
    CHECK(wi > 0 && wr > wo, "decaying and stiffened (omega_R %.4g > omega_o %.4g)", wr, wo);
    double ar, ai;
    wt__sls_omega(wo, 1.001e-6, 1e-6, 0, &wr, &wi);
    wt__sls_omega(wo, 1.001e-6, 1e-6, 1, &ar, &ai);
    CHECK_REL(ar, wr, 1e-6, "weak damping: Eq. (34) omega_R close to the exact root");
    CHECK_REL(ai, wi, 1e-3, "weak damping: Eq. (34) omega_I close to the exact root");
    /* The damped response decays: long after a pulse the displacement has lost most of it. */
    wt_radial *s = make(WT_RADIAL_PLANE_STRAIN, WT_INNER_TRACTION, WT_OUTER_FREE, 0, NULL, 0);
    double tt[] = {0, 1e-6, 9e-6, 10e-6}, ff[] = {0, 1, 1, 0}, t[] = {2e-3};
    wt_waves_history trap = {4, tt, ff};
    wt_radial_load le = {WT_LOAD_PRESSURE, 1.0, &trap, 0, 0, 0, 0}, lv = le;
    lv.viscoelastic = 1;
    lv.tau_sigma = 60e-6;
    lv.tau_epsilon = 20e-6;
    wt_radial_hist a, b;
    hist_alloc(&a, 2 * RP, 1);
    hist_alloc(&b, 2 * RP, 1);
    wt__radial_response(s, &le, 40, t, 1, &a, 1, NULL);
    wt__radial_response(s, &lv, 40, t, 1, &b, 1, NULL);
    CHECK(fabs(b.disp[0]) < 1e-2 * fabs(a.disp[0]) + 1e-18, "viscoelastic ringing decays (%.3g vs elastic %.3g)", b.disp[0],
          a.disp[0]);
    free(a.disp);
    free(b.disp);
    /* Exact SLS modes: a slow pressure creeps to the relaxed static solution; early on the
     * unrelaxed (stiffer) modulus holds; velocity step = displacement ramp as in elasticity. */
    double tq[] = {0, 0.5e-3, 10e-3}, fq[] = {0, 1, 1}, tk[] = {0.6e-3, 9e-3};
    wt_waves_history slow = {3, tq, fq};
    wt_radial_load lx = {WT_LOAD_PRESSURE, 1.0, &slow, 1, 400e-6, 100e-6, WT_SLS_EXACT};
    hist_alloc(&a, 3 * RP, 2);
    wt__radial_response(s, &lx, 60, tk, 2, &a, 1, NULL);
    double us, dus;
    wt__radial_static(s, 3 * RP, &us, &dus);
    CHECK_REL(a.disp[1], us, 5e-3, "exact SLS: long after a slow pressure the relaxed static displacement (creep)");
    /* quasi-static creep of the ramp-and-hold: h = (te/ts) p + ((ts - te)/ts^2) int e^(-(t-s)/ts) p(s) ds */
    double T = 0.5e-3, tt0 = 0.6e-3, lam = 1 / 400e-6;
    double conv = exp(-lam * tt0) / T * (T * exp(lam * T) / lam - expm1(lam * T) / (lam * lam)) +
                  -expm1(-lam * (tt0 - T)) / lam;
    double early = us * (0.25 * 1.0 + (400e-6 - 100e-6) / (400e-6 * 400e-6) * conv);
    CHECK(a.disp[0] < 0.75 * us && fabs(a.disp[0] / early - 1) < 0.05,
          "exact SLS: shortly after the rise the creep function holds u to %.3g of the relaxed value (creep law %.3g)",
          a.disp[0] / us, early / us);
    free(a.disp);
    wt__radial_free(s);
    s = make(WT_RADIAL_PLANE_STRAIN, WT_INNER_DISPLACEMENT, WT_OUTER_FREE, 0, NULL, 0);
    size_t nt = 101;
    double t2[101], ts2[] = {0, 50e-6}, fs2[] = {1, 1}, fr2[] = {0, 50e-6};
    for (size_t k = 0; k < nt; k++) t2[k] = 30e-6 * k / (nt - 1);
    wt_waves_history stp = {2, ts2, fs2}, rmp = {2, ts2, fr2};
    wt_radial_load lv2 = {WT_LOAD_RADIAL_VELOCITY, 10.0, &stp, 1, 2e-6, 1e-6, WT_SLS_EXACT};
    wt_radial_load lu2 = {WT_LOAD_RADIAL_DISPLACEMENT, 10.0, &rmp, 1, 2e-6, 1e-6, WT_SLS_EXACT};
    hist_alloc(&a, 2 * RP, nt);
    hist_alloc(&b, 2 * RP, nt);
    wt__radial_response(s, &lv2, 80, t2, nt, &a, 1, NULL);
    wt__radial_response(s, &lu2, 80, t2, nt, &b, 1, NULL);
    double p, d = maxdiff(a.disp, b.disp, nt, &p);
    CHECK(d <= 1e-9 * p, "exact SLS: velocity step = displacement ramp, u (%.2g)", d / p);
    d = maxdiff(a.stt, b.stt, nt, &p);
    CHECK(d <= 1e-8 * p, "exact SLS: velocity step = displacement ramp, sigma_tt (%.2g)", d / p);
    free(a.disp);
    free(b.disp);
    wt__radial_free(s);
}

int main(void)
{
    gsl_set_error_handler_off();
    test_statics();
    test_integrals();
    test_dispersion();
    test_segments();
    test_loads();
    test_sls();
    return check_done();
}
