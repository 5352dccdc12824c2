/* val_waves_radial.c - the radially inhomogeneous plane-strain cylinder of appendix M section 3
 * (stepwise annular segments, transfer matrices, global eigenproblem, static-dynamic
 * superposition; solver/waves/waves_plane.c) against the variable-coefficient finite-element /
 * central-difference solver of tests/lib/fe_radial.c on the same segmented cylinder:
 *   - E(r) = E0 (1 + 0.5 sin(4 pi (r - r_p) / (r_o - r_p))) in 45 equal segments (E at each
 *     mid-radius, Eq. 39), the 10 us pulse, 80 us: u within 2 % (issue 7), convergence in modes
 *     and in elements;
 *   - the eigenfrequencies against the FE eigenvalues (gsl_eigen_symm) and the count of roots
 *     against the inertia of the FE matrices;
 *   - a homogeneous cylinder cut into 45 segments against the one-piece solution (1e-8);
 *   - the seed's reading (appendix M section 4): histories match the homogeneous ones while the
 *     pulse acts and differ after it, especially after the reflection from r_o.
 * --check prints TAP checks; --doc DIR writes DIR/waves_radial.md and SVG plots.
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

#define NSEG 45
#define NT 801
static const double E0 = 3.1e8, RHO = 930.0, NU = 0.48, RP = 0.00635, RO = 0.0762, DUR = 80e-6;
static const double RS[3] = {0.00635, 0.0127, 0.0254};
static double TT[] = {0, 1e-6, 9e-6, 10e-6}, FT[] = {0, 1, 1, 0};
static const wt_waves_history TRAP = {4, TT, FT};

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Segments of Eq. (39) (amp = 0.5) or of the homogeneous cylinder (amp = 0). */
static void segments(double amp, wt_radial_layer_def *L, double *ro, double *E, double *rho, double *nu)
{
    double dr = (RO - RP) / NSEG;
    for (int i = 0; i < NSEG; i++) {
        double rm = RP + (i + 0.5) * dr;
        L[i].r_outer = i + 1 == NSEG ? RO : RP + (i + 1) * dr;
        L[i].E = E0 * (1 + amp * sin(4 * M_PI * (rm - RP) / (RO - RP)));
        L[i].density = RHO;
        L[i].poisson = NU;
        ro[i] = L[i].r_outer, E[i] = L[i].E, rho[i] = RHO, nu[i] = NU;
    }
}

typedef struct h4 {
    double u[NT], srr[NT], stt[NT], szz[NT];
} h4;

static int modal(const wt_radial_layer_def *L, size_t nl, size_t nmodes, h4 *out, double *secs)
{
    wt_radial_def d = {WT_RADIAL_PLANE_STRAIN, WT_INNER_TRACTION, WT_OUTER_FREE, RP, nl, L, 0};
    double t[NT];
    for (int k = 0; k < NT; k++) t[k] = DUR * k / (NT - 1);
    double t0 = now();
    wt_radial *s;
    if (wt__radial_create(&d, &s, NULL) != WT_OK) return -1;
    wt_radial_load ld = {WT_LOAD_PRESSURE, 1.0, &TRAP, 0, 0, 0, WT_SLS_EXACT};
    wt_radial_hist h[3];
    for (int i = 0; i < 3; i++) {
        wt_radial_hist x = {RS[i], out[i].u, NULL, out[i].srr, out[i].stt, out[i].szz, NULL};
        h[i] = x;
    }
    int rc = wt__radial_response(s, &ld, nmodes, t, NT, h, 3, NULL) == WT_OK ? 0 : -1;
    if (secs) *secs = now() - t0;
    wt__radial_free(s);
    return rc;
}

static int fe(const double *ro, const double *E, const double *rho, const double *nu, size_t nl, size_t per, h4 *out,
              double *secs)
{
    fe_radial_def d = {0, 0, 0, RP, nl, ro, E, rho, nu, 0, 0, 0, per, 0.9};
    double t[NT];
    for (int k = 0; k < NT; k++) t[k] = DUR * k / (NT - 1);
    fe_radial_out o[3];
    for (int i = 0; i < 3; i++) {
        fe_radial_out x = {RS[i], out[i].u, NULL, out[i].srr, out[i].stt, out[i].szz, NULL};
        o[i] = x;
    }
    double t0 = now();
    int rc = fe_radial_run(&d, WT_LOAD_PRESSURE, 1.0, &TRAP, t, NT, o, 3, NULL);
    if (secs) *secs = now() - t0;
    return rc;
}

static double *col(h4 *h, int c)
{
    double *cs[] = {h->u, h->srr, h->stt, h->szz};
    return cs[c];
}

/* Largest difference over [t0, t1] relative to the peak of b over the whole history, worst
 * station (or station i only when i >= 0). */
static double err_win(h4 *a, h4 *b, int c, int i, double t0, double t1)
{
    double worst = 0;
    for (int q = 0; q < 3; q++) {
        if (i >= 0 && q != i) continue;
        double pk = 0, e = 0;
        for (int k = 0; k < NT; k++) {
            double t = DUR * k / (NT - 1);
            pk = fmax(pk, fabs(col(&b[q], c)[k]));
            if (t >= t0 && t <= t1) e = fmax(e, fabs(col(&a[q], c)[k] - col(&b[q], c)[k]));
        }
        if (pk > 0) worst = fmax(worst, e / pk);
    }
    return worst;
}
static double err(h4 *a, h4 *b, int c) { return err_win(a, b, c, -1, 0, DUR); }

int main(int argc, char **argv)
{
    vdoc D;
    int rc = vdoc_open(&D, argc, argv, "waves_radial");
    if (rc) return rc;
    gsl_set_error_handler_off();
    int docs = D.md != NULL;
    wt_radial_layer_def L[NSEG], H[NSEG];
    double ro[NSEG], E[NSEG], rho[NSEG], nu[NSEG], roh[NSEG], Eh[NSEG], rhoh[NSEG], nuh[NSEG];
    segments(0.5, L, ro, E, rho, nu);
    segments(0.0, H, roh, Eh, rhoh, nuh);

    vdoc_printf(&D, "## Radially inhomogeneous cylinder (appendix M section 3)\n\n"
                    "E(r) = E0 (1 + 0.5 sin(4 pi (r - r_p)/(r_o - r_p))) on the appendix-M cylinder, in 45 equal annular "
                    "segments with E at each mid-radius (Eq. 39; highest to lowest modulus 3). The transfer-matrix modal "
                    "solution (`solver/waves/waves_plane.c`, the homogeneous cylinder being its one-segment case) against "
                    "the FE / central-difference solver of `tests/lib/fe_radial.c` on the same segments (coefficients per "
                    "element, segment boundaries on nodes). 10 us trapezoidal pressure, free surfaces, 0-80 us, 801 "
                    "samples, stations r_p, 2 r_p, 4 r_p.\n\n");

    /* Eigenfrequencies and counts. */
    wt_radial_def d = {WT_RADIAL_PLANE_STRAIN, WT_INNER_TRACTION, WT_OUTER_FREE, RP, NSEG, L, 0};
    wt_radial *s;
    wt__radial_create(&d, &s, NULL);
    double t0 = now();
    wt__radial_solve_modes(s, 201);
    double tmodes = now() - t0;
    fe_radial_def fd = {0, 0, 0, RP, NSEG, ro, E, rho, nu, 0, 0, 0, 20, 0.9};
    double wfe[10];
    fe_radial_eigen(&fd, 10, wfe);
    double worst = 0;
    for (int j = 0; j < 10; j++) worst = fmax(worst, fabs(wfe[j] / wt__radial_omega(s, (size_t)j) - 1));
    CHECK(worst < 1e-3, "45 segments: the 10 lowest transfer-matrix frequencies agree with the FE eigenvalues (900 "
                        "elements, gsl_eigen_symm) within 1e-3 (%.2e)",
          worst);
    double wmid[3] = {0.5 * (wt__radial_omega(s, 9) + wt__radial_omega(s, 10)), 0.5 * (wt__radial_omega(s, 99) + wt__radial_omega(s, 100)),
                      0.5 * (wt__radial_omega(s, 199) + wt__radial_omega(s, 200))};
    fd.elems_per_layer = 200;
    long cnt[3], cfe[3];
    for (int q = 0; q < 3; q++) {
        cnt[q] = wt__radial_count_below(s, wmid[q]);
        cfe[q] = fe_radial_count_below(&fd, wmid[q]);
    }
    CHECK(cnt[0] == 10 && cnt[1] == 100 && cnt[2] == 200 && cfe[0] == 10 && cfe[1] == 100 && cfe[2] == 200,
          "45 segments: 10, 100, 200 eigenvalues below the mid-gaps (Sturm count %ld %ld %ld, FE inertia %ld %ld %ld)", cnt[0],
          cnt[1], cnt[2], cfe[0], cfe[1], cfe[2]);
    /* Spacing of the roots: the closest pair among the first 200, against the mean spacing. */
    double dmin = INFINITY, dmean = (wt__radial_omega(s, 200) - wt__radial_omega(s, 0)) / 200;
    for (size_t j = 0; j + 1 < 201; j++) dmin = fmin(dmin, wt__radial_omega(s, j + 1) - wt__radial_omega(s, j));
    vdoc_printf(&D, "### Eigenfrequencies\n\n| mode | transfer matrices (Hz) | FE, 900 elements (Hz) | homogeneous (Hz) |\n"
                    "|---|---|---|---|\n");
    wt_radial_def dh = d;
    dh.layers = H;
    wt_radial *sh;
    wt__radial_create(&dh, &sh, NULL);
    wt__radial_solve_modes(sh, 10);
    for (int j = 0; j < 6; j++)
        vdoc_printf(&D, "| %d | %.1f | %.1f | %.1f |\n", j + 1, wt__radial_omega(s, (size_t)j) / (2 * M_PI), wfe[j] / (2 * M_PI),
                    wt__radial_omega(sh, (size_t)j) / (2 * M_PI));
    vdoc_printf(&D, "\nThe first 200 modes took %.1f ms. Each mode is the root of a monotone Pruefer angle, so the count "
                    "below any frequency is exact: below the gaps after modes 10, 100 and 200 it is %ld, %ld, %ld, as the "
                    "inertia of the 9000-element FE matrices says (%ld, %ld, %ld). The closest pair of the first 200 is %.3g "
                    "of the mean spacing apart - the layering bunches the roots, which a scan at the mean spacing could "
                    "step over.\n\n",
                    tmodes * 1e3, cnt[0], cnt[1], cnt[2], cfe[0], cfe[1], cfe[2], dmin / dmean);
    wt__radial_free(sh);
    wt__radial_free(s);

    /* Transient: modal vs FE. */
    size_t nms[] = {100, 200, 400, 800, 1600, 3200}, pers[] = {20, 40, 80, 160, 320};
    size_t nnm = 6, npe = docs ? 5 : 4;
    static h4 m[6][3], f[5][3], mh[3];
    double tm[6], tf[5];
    for (size_t i = 0; i < nnm; i++) modal(L, NSEG, nms[i], m[i], &tm[i]);
    for (size_t i = 0; i < npe; i++) fe(ro, E, rho, nu, NSEG, pers[i], f[i], &tf[i]);
    h4 *fref = f[npe - 1], *mref = m[nnm - 1];
    vdoc_printf(&D, "### Transient response: convergence\n\nModal solution with N modes against the finest FE solution "
                    "(%zu elements) and against 3200 modes (largest difference over 0-80 us relative to the peak, worst "
                    "station):\n\n| N | u vs FE | sigma_rr vs FE | sigma_tt vs FE | u vs 3200 modes | sigma_tt vs 3200 | time (ms) |\n"
                    "|---|---|---|---|---|---|---|\n",
                NSEG * pers[npe - 1]);
    for (size_t i = 0; i < nnm; i++)
        vdoc_printf(&D, "| %zu | %.2e | %.2e | %.2e | %.2e | %.2e | %.1f |\n", nms[i], err(m[i], fref, 0), err(m[i], fref, 1),
                    err(m[i], fref, 2), err(m[i], mref, 0), err(m[i], mref, 2), tm[i] * 1e3);
    vdoc_printf(&D, "\nFE solution against 3200 modes:\n\n| elements | u | sigma_rr | sigma_tt | time (ms) |\n|---|---|---|---|---|\n");
    for (size_t i = 0; i < npe; i++)
        vdoc_printf(&D, "| %zu | %.2e | %.2e | %.2e | %.0f |\n", NSEG * pers[i], err(f[i], mref, 0), err(f[i], mref, 1),
                    err(f[i], mref, 2), tf[i] * 1e3);
    h4 *fchk = f[3]; /* 7200 elements */
    CHECK(err(m[1], fchk, 0) < 0.02, "45 segments: 200 modes vs FE (7200 elements) within 2%% on u (%.2e)", err(m[1], fchk, 0));
    CHECK(err(m[4], fchk, 0) < 1e-3, "45 segments: 1600 modes vs FE within 0.1%% on u (%.2e)", err(m[4], fchk, 0));
    CHECK(err(m[4], fchk, 1) < 0.02 && err(m[4], fchk, 2) < 0.02,
          "45 segments: 1600 modes vs FE within 2%% on sigma_rr (%.2e) and sigma_tt (%.2e)", err(m[4], fchk, 1),
          err(m[4], fchk, 2));
    double efe2 = err(f[1], mref, 0), efe4 = err(f[3], mref, 0);
    CHECK(efe4 < 0.2 * efe2 && efe4 < 1e-4, "FE converges to the transfer-matrix solution (u error %.2e at 1800, %.2e at 7200 elements)", efe2,
          efe4);

    /* Homogeneous cut into 45 segments vs one piece. */
    static h4 one[3];
    wt_radial_layer_def L1 = {RO, E0, RHO, NU};
    modal(&L1, 1, 400, one, NULL);
    modal(H, NSEG, 400, mh, NULL);
    double cut = 0;
    for (int c = 0; c < 4; c++) cut = fmax(cut, err(mh, one, c));
    CHECK(cut < 1e-8, "homogeneous cylinder cut into 45 segments = the one-piece solution (%.2e <= 1e-8)", cut);
    vdoc_printf(&D, "\nA homogeneous cylinder cut into the same 45 segments reproduces the one-piece solution to %.1e "
                    "(u and the three stresses, 400 modes).\n\n",
                cut);

    /* The seed's reading: same as homogeneous while the pulse acts, different after. */
    static h4 hom[3];
    modal(&L1, 1, 1600, hom, NULL);
    double c0 = sqrt(E0 * (1 - NU) / ((1 + NU) * (1 - 2 * NU)) / RHO);
    vdoc_printf(&D, "### The seed's reading (appendix M section 4)\n\nSeed: \"Throughout the duration of the pulse, "
                    "histories of the cylinder with r-inhomogeneity are almost the same as those of the homogeneous case "
                    "... After the pulse elapses ... response then differs from the homogeneous case especially after "
                    "reflection from the outer boundary.\" Difference between the inhomogeneous and homogeneous u (1600 "
                    "modes) relative to the homogeneous peak, by time window; the pulse reaches a station at (r - r_p)/c "
                    "and the echo from r_o returns at (2 r_o - r - r_p)/c (homogeneous speeds):\n\n"
                    "| station | pulse at the station | after the pulse, before the echo | after the echo |\n|---|---|---|---|\n");
    const char *sn[] = {"r_p", "2 r_p", "4 r_p"};
    double dur_w[3], aft_w[3], echo_w[3];
    for (int i = 0; i < 3; i++) {
        double ta = (RS[i] - RP) / c0, te = (2 * RO - RS[i] - RP) / c0;
        dur_w[i] = err_win(m[4], hom, 0, i, 0, ta + 10e-6);
        aft_w[i] = err_win(m[4], hom, 0, i, ta + 10e-6, fmin(te, DUR));
        echo_w[i] = te < DUR ? err_win(m[4], hom, 0, i, te, DUR) : NAN;
        if (isnan(echo_w[i]))
            vdoc_printf(&D, "| %s | %.3f | %.3f | (after 80 us) |\n", sn[i], dur_w[i], aft_w[i]);
        else
            vdoc_printf(&D, "| %s | %.3f | %.3f | %.3f |\n", sn[i], dur_w[i], aft_w[i], echo_w[i]);
    }
    int smaller = 1;
    for (int i = 0; i < 3; i++) smaller &= dur_w[i] < aft_w[i];
    CHECK(smaller, "while the pulse passes the inhomogeneous u departs less from the homogeneous one than after it "
                   "(%.3f/%.3f, %.3f/%.3f, %.3f/%.3f)",
          dur_w[0], aft_w[0], dur_w[1], aft_w[1], dur_w[2], aft_w[2]);
    double peak_i = 0, peak_h = 0;
    for (int k = 0; k < NT; k++) {
        peak_i = fmax(peak_i, fabs(m[4][0].u[k]));
        peak_h = fmax(peak_h, fabs(hom[0].u[k]));
    }
    vdoc_printf(&D, "\nAt every station the difference is smaller while the pulse passes (%.0f-%.0f %% of the peak) than "
                    "after it (%.0f-%.0f %%, and %.0f %% at 4 r_p once the echo from r_o is back): the seed's reading holds "
                    "qualitatively, \"almost the same\" being a difference of about a tenth. Near r_p the pulse samples "
                    "only the first segments, where E is close to E0 (a quarter period of the modulus variation is 8.7 mm, "
                    "the pulse 17 mm long); later the wave has crossed stiff and soft layers whose partial reflections "
                    "return to the stations. Peak u(r_p): %.3g m inhomogeneous, %.3g m homogeneous (per Pa).\n\n",
                    100 * fmin(dur_w[0], fmin(dur_w[1], dur_w[2])), 100 * fmax(dur_w[0], fmax(dur_w[1], dur_w[2])),
                    100 * fmin(aft_w[0], fmin(aft_w[1], aft_w[2])), 100 * fmax(aft_w[0], fmax(aft_w[1], aft_w[2])),
                    100 * echo_w[2], peak_i, peak_h);
    if (docs) {
        double x[NT], y[6][NT];
        for (int k = 0; k < NT; k++) x[k] = DUR * k / (NT - 1) * 1e6;
        for (int i = 0; i < 3; i++)
            for (int k = 0; k < NT; k++) {
                y[2 * i][k] = m[4][i].u[k] * 1e12;
                y[2 * i + 1][k] = hom[i].u[k] * 1e12;
            }
        vplot_series ps[] = {{x, y[0], NT, 0, 1, "r_p, E(r)"}, {x, y[1], NT, 0, 9, "r_p, E0"},
                             {x, y[2], NT, 0, 2, "2 r_p, E(r)"}, {x, y[3], NT, 0, 10, "2 r_p, E0"},
                             {x, y[4], NT, 0, 3, "4 r_p, E(r)"}, {x, y[5], NT, 0, 11, "4 r_p, E0"}};
        vdoc_plot(&D, "waves_radial_u.svg", "u: 45-segment E(r) against homogeneous", "t (us)", "u (pm per Pa)", ps, 6);
        double xs[2 * NSEG], cs[2 * NSEG];
        double ra = RP;
        for (int i = 0; i < NSEG; i++) {
            double c = sqrt(E[i] * (1 - NU) / ((1 + NU) * (1 - 2 * NU)) / RHO);
            xs[2 * i] = ra * 100, xs[2 * i + 1] = ro[i] * 100;
            cs[2 * i] = cs[2 * i + 1] = c / 1e3;
            ra = ro[i];
        }
        vplot_series pc[] = {{xs, cs, 2 * NSEG, 0, 1, "c_e"}};
        vdoc_plot(&D, "waves_radial_ce.svg", "Stepwise c_e(r) (seed Fig. 6)", "r (cm)", "c_e (km/s)", pc, 1);
        double yf[3][NT / 8 + 1], xf[NT / 8 + 1];
        int nf = 0;
        for (int k = 0; k < NT; k += 8, nf++) {
            xf[nf] = x[k];
            for (int i = 0; i < 3; i++) yf[i][nf] = fref[i].u[k] * 1e12;
        }
        vplot_series pf[] = {{x, y[0], NT, 0, 1, "r_p modal"},  {xf, yf[0], nf, 1, 1, NULL}, {x, y[2], NT, 0, 2, "2 r_p"},
                             {xf, yf[1], nf, 1, 2, NULL},        {x, y[4], NT, 0, 3, "4 r_p"}, {xf, yf[2], nf, 1, 3, NULL}};
        vdoc_plot(&D, "waves_radial_fe.svg", "45 segments: u, modal (lines) and FE (points)", "t (us)", "u (pm per Pa)", pf, 6);
    }
    return vdoc_close(&D);
}
