/* val_waves_acoustic.c - the acoustic disk of seed appendix J (12.7 mm thick, 25.4 mm radius,
 * gelatin of Eq. (18), footprint r_p = 6.35 mm, rigid back face): modal histories against the
 * finite-difference scheme of Eq. (13)-(17) for the prescribed pressure pulse of section 4 (8 us,
 * 2 us rise and fall) and the prescribed acceleration of Eq. (19); and the acoustic
 * eigenfrequencies against those of the elastic disk (nu = 0.48, nine-node axisymmetric finite
 * elements of tests/lib/wt_fe2d.c, free except for the bonded back face).
 * --check prints TAP lines; --doc DIR writes DIR/waves_acoustic.md. */
#include "check.h"
#include "waves/fe2d.h"
#include "vdoc.h"
#include "waves/acoustic.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define NST 6
#define NT 81

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static double herr(const double *a, const double *b, int k)
{
    double mx = 0, e = 0;
    for (int i = 0; i < NT; i++) mx = fmax(mx, fabs(b[k * NT + i])), e = fmax(e, fabs(a[k * NT + i] - b[k * NT + i]));
    return e / mx;
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    vdoc d;
    if (vdoc_open(&d, argc, argv, "waves_acoustic")) return 2;
    wt_acoustic_spec s;
    wt__acoustic_spec_default(&s);
    double rp = s.r_p, h = s.h, r[NST], z[NST], t[NT];
    for (int k = 0; k < NST; k++) {
        r[k] = (k % 3 == 0 ? 0.0 : k % 3 == 1 ? 0.5 : 0.9) * rp;
        z[k] = k < 3 ? 0.5 * h : h;
    }
    for (int i = 0; i < NT; i++) t[i] = i * 0.25e-6;
    double th[4] = {0, 2e-6, 6e-6, 8e-6}, fh[4] = {0, 1, 1, 0};
    wt_waves_history hp = {4, th, fh};
    double t1 = 2e-6 / 3, U0 = 14, a1 = U0 / (2 * t1 * t1);
    double ta[4] = {0, t1, 2 * t1, 3 * t1}, fa[4] = {0, a1 * t1, a1 * t1, 0};
    wt_waves_history ha = {4, ta, fa};
    size_t sz = sizeof(double) * NST * NT;
    double *pm = malloc(sz), *f1 = malloc(sz), *f2 = malloc(sz), *am = malloc(sz), *af = malloc(sz);
    /* prescribed pressure */
    s.n_r = 60;
    s.n_z = 150;
    double t0 = now();
    wt__acoustic_modal(&s, &hp, NST, r, z, NT, t, pm, NULL);
    double t_modal = now() - t0;
    s.n_r = 100, s.n_z = 50;
    t0 = now();
    wt__acoustic_fd(&s, &hp, NST, r, z, NT, t, f1, NULL, NULL);
    double t_fd1 = now() - t0;
    s.n_r = 200, s.n_z = 100;
    t0 = now();
    wt__acoustic_fd(&s, &hp, NST, r, z, NT, t, f2, NULL, NULL);
    double t_fd2 = now() - t0;
    for (int k = 0; k < NST; k++) {
        double e1 = herr(pm, f1, k), e2 = herr(pm, f2, k);
        CHECK(e2 < 0.06 && e2 < e1, "pressure pulse, r/r_p = %.1f, z/h = %.1f: modal vs FD %.1f%% (200x100) < %.1f%% (100x50)", r[k] / rp, z[k] / h, 100 * e2, 100 * e1);
    }
    /* prescribed acceleration */
    s.kind = WT_AC_ACCEL;
    s.n_r = 60, s.n_z = 300, s.n_rings = 12, s.dt = 2e-8;
    t0 = now();
    wt__acoustic_modal(&s, &ha, NST, r, z, NT, t, am, NULL);
    double t_am = now() - t0;
    s.n_r = 200, s.n_z = 100;
    t0 = now();
    wt__acoustic_fd(&s, &ha, NST, r, z, NT, t, af, NULL, NULL);
    double t_af = now() - t0;
    for (int k = 0; k < NST; k++) {
        double e = herr(am, af, k);
        CHECK(e < 0.10, "prescribed acceleration, r/r_p = %.1f, z/h = %.1f: modal vs FD within 10%% of peak (%.1f%%)", r[k] / rp, z[k] / h, 100 * e);
    }
    /* eigenfrequencies: acoustic vs elastic */
    double E = 3.1e8, nu = 0.48, rho = 930, cs = sqrt(E / (2 * (1 + nu)) / rho);
    wt__acoustic_spec_default(&s);
    s.n_r = 6, s.n_z = 3;
    double fa_[18];
    wt__acoustic_freqs(&s, fa_);
    double fac_sorted[18];
    memcpy(fac_sorted, fa_, sizeof fa_);
    for (int i = 0; i < 18; i++)
        for (int j = i + 1; j < 18; j++)
            if (fac_sorted[j] < fac_sorted[i]) {
                double x = fac_sorted[i];
                fac_sorted[i] = fac_sorted[j];
                fac_sorted[j] = x;
            }
    wt_fe2d_spec es = {.geom = WT_FE_AXI, .a0 = 0, .a1 = s.r_d, .b0 = 0, .b1 = s.h, .na = 16, .nb = 8, .grade = 1, .E = E, .nu = nu, .rho = rho,
                    .fix_all_b1 = 1, .fix_u_a0 = 1};
    wt_fe2d *fe = wt__fe2d_create(&es);
    double fel[8];
    int st = wt__fe2d_eigen(fe, 8, fel);
    wt__fe2d_free(fe);
    double ratio = fac_sorted[0] / fel[0];
    CHECK(st == 0, "elastic disk eigenproblem solved");
    CHECK(ratio > 3.0 && ratio < 6.0, "acoustic fundamental %.0f Hz / elastic fundamental %.0f Hz = %.2f, near c_b/c_s = %.2f", fac_sorted[0], fel[0], ratio, s.c_b / cs);
    if (d.md) {
        FILE *md = d.md;
        fprintf(md, "## Acoustic disk (seed appendix J)\n\nGelatin disk 12.7 mm thick, 25.4 mm radius, rigid back face, c_b = %.0f m/s, "
                    "footprint r_p = 6.35 mm. Modal solution (static-dynamic superposition; influence method over 12 rings for "
                    "prescribed acceleration) against the finite-difference scheme of Eq. (13)-(17) (first-order boundary "
                    "rows, so the FD error falls as the grid is refined).\n\n", s.c_b);
        fprintf(md, "| load | station r/r_p, z/h | peak p (modal) | FD 100x50 error | FD 200x100 error |\n|---|---|---|---|---|\n");
        for (int k = 0; k < NST; k++) {
            double pk = 0;
            for (int i = 0; i < NT; i++) pk = fmax(pk, fabs(pm[k * NT + i]));
            fprintf(md, "| pressure 8 us pulse | %.1f, %.1f | %.3f p0 | %.1f%% | %.1f%% |\n", r[k] / rp, z[k] / h, pk, 100 * herr(pm, f1, k), 100 * herr(pm, f2, k));
        }
        for (int k = 0; k < NST; k++) {
            double pk = 0;
            for (int i = 0; i < NT; i++) pk = fmax(pk, fabs(am[k * NT + i]));
            fprintf(md, "| acceleration, U0 = 14 m/s in 2 us | %.1f, %.1f | %.3g MPa | | %.1f%% |\n", r[k] / rp, z[k] / h, pk / 1e6, 100 * herr(am, af, k));
        }
        fprintf(md, "\nErrors are max |modal - FD| over 0-20 us divided by the FD peak. Times: modal pressure %.2f s, FD 100x50 %.2f s, "
                    "FD 200x100 %.2f s; modal acceleration %.2f s, FD 200x100 %.2f s. The influence method gives the plane-wave "
                    "pressure rho c_b U0 = %.3g MPa at the face centre until the release from the footprint edge arrives.\n\n",
                t_modal, t_fd1, t_fd2, t_am, t_af, rho * s.c_b * U0 / 1e6);
        fprintf(md, "Eigenfrequencies (kHz), lowest first: acoustic (Eq. (9c)) | elastic disk, nu = 0.48, 16 x 8 nine-node "
                    "axisymmetric elements:\n\n| # | acoustic | elastic | ratio |\n|---|---|---|---|\n");
        for (int i = 0; i < 8; i++) fprintf(md, "| %d | %.1f | %.1f | %.2f |\n", i + 1, fac_sorted[i] / 1e3, fel[i] / 1e3, fac_sorted[i] / fel[i]);
        fprintf(md, "\nc_b/c_s = %.2f (appendix J: 4.97). The elastic spectrum is dominated by shear (flexural) modes whose "
                    "frequencies scale with c_s; the acoustic model has none, so its frequencies stand about c_b/c_s above.\n\n", s.c_b / cs);
        double tus[NT];
        for (int i = 0; i < NT; i++) tus[i] = t[i] * 1e6;
        vplot_series sp[6], sa[6];
        const char *lab[6] = {"modal r = 0", "FD r = 0", "modal r = 0.5 r_p", "FD r = 0.5 r_p", "modal r = 0.9 r_p", "FD r = 0.9 r_p"};
        for (int k = 0; k < 3; k++) {
            sp[2 * k] = (vplot_series){tus, pm + (3 + k) * NT, NT, 0, 1 + k, lab[2 * k]};
            sp[2 * k + 1] = (vplot_series){tus, f2 + (3 + k) * NT, NT, 1, 1 + k, lab[2 * k + 1]};
            sa[2 * k] = (vplot_series){tus, am + (3 + k) * NT, NT, 0, 1 + k, lab[2 * k]};
            sa[2 * k + 1] = (vplot_series){tus, af + (3 + k) * NT, NT, 1, 1 + k, lab[2 * k + 1]};
        }
        fprintf(md, "Back-face (z = h) pressure histories, modal (lines) and FD 200 x 100 (markers):\n\n");
        vdoc_plot(&d, "waves_acoustic_p.svg", "prescribed pressure pulse: p(r, h, t)", "t (us)", "p / p0", sp, 6);
        vdoc_plot(&d, "waves_acoustic_a.svg", "prescribed acceleration (U0 = 14 m/s): p(r, h, t)", "t (us)", "p (Pa)", sa, 6);
    }
    free(pm), free(f1), free(f2), free(am), free(af);
    return vdoc_close(&d);
}
