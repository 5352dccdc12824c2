/* test_waves_acoustic.c - the acoustic disk of seed appendix J (solver/waves/acoustic*.c): the
 * eigenfrequencies, the footprint series, the plane-wave impedance of the influence method,
 * modal against finite differences, damping, errors. */
#include "check.h"
#include "waves/acoustic.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_bessel.h>
#include <math.h>
#include <stdlib.h>

int main(void)
{
    gsl_set_error_handler_off();
    wt_acoustic_spec s;
    wt__acoustic_spec_default(&s);
    CHECK_REL(s.c_b, 1.71e3, 0.03, "bulk speed of the appendix J gelatin %.0f m/s (Eq. (18b): 1.71 km/s)", s.c_b);
    /* eigenfrequencies (Eq. (9c)) */
    s.n_r = 3;
    s.n_z = 2;
    double f[6];
    wt__acoustic_freqs(&s, f);
    double k1 = gsl_sf_bessel_zero_J0(1) / s.r_d, q1 = 0.5 * M_PI / s.h;
    CHECK_REL(f[0], s.c_b * sqrt(k1 * k1 + q1 * q1) / (2 * M_PI), 1e-12, "fundamental (rigid back) %.0f Hz", f[0]);
    s.back_free = 1;
    wt__acoustic_freqs(&s, f);
    CHECK_REL(f[0], s.c_b * sqrt(k1 * k1 + 4 * q1 * q1) / (2 * M_PI), 1e-12, "fundamental (free back) %.0f Hz", f[0]);
    s.back_free = 0;

    /* prescribed pressure: at the loaded face the series reproduces the footprint load */
    double th[4] = {0, 2e-6, 6e-6, 8e-6}, fh[4] = {0, 1, 1, 0};
    wt_waves_history h = {4, th, fh};
    wt__acoustic_spec_default(&s);
    s.n_r = 200;
    s.n_z = 20;
    s.amp = 3.0;
    double r[4] = {0.3 * s.r_p, 0.5 * s.r_p, 2 * s.r_p, 0}, z[4] = {0, 0, 0, s.h}, t[3] = {1e-6, 4e-6, 7e-6}, p[12];
    CHECK_STATUS(wt__acoustic_modal(&s, &h, 4, r, z, 3, t, p, NULL), WT_OK, "modal pressure solve");
    CHECK_REL(p[1], 3.0, 0.02, "p(0.3 r_p, 0, 4 us) = amp f within 2%% (footprint series, 200 terms)");
    CHECK_REL(p[3 + 2], 1.5, 0.02, "p(r_p/2, 0, 7 us) = amp f within 2%%");
    CHECK_ABS(p[6 + 1], 0.0, 0.01, "p = 0 on the face outside the footprint");
    CHECK_ABS(p[9 + 0], 0.0, 0.01 * 3.0, "back face quiet before the wave arrives (1 us; h/c_b = 7.6 us)");

    /* modal vs finite differences (pressure pulse of appendix J section 4, rigid back) */
    int nt = 41;
    double tt[41], rs[3] = {0, 0.5 * 0.00635, 0}, zs[3] = {0.5 * 0.0127, 0.5 * 0.0127, 0.0127};
    for (int i = 0; i < nt; i++) tt[i] = i * 0.5e-6;
    double *pm = malloc(sizeof(double) * 3 * nt), *pf = malloc(sizeof(double) * 3 * nt);
    wt__acoustic_spec_default(&s);
    s.n_r = 60;
    s.n_z = 100;
    CHECK_STATUS(wt__acoustic_modal(&s, &h, 3, rs, zs, nt, tt, pm, NULL), WT_OK, "modal histories");
    s.n_r = 100;
    s.n_z = 50;
    long steps = 0;
    CHECK_STATUS(wt__acoustic_fd(&s, &h, 3, rs, zs, nt, tt, pf, &steps, NULL), WT_OK, "finite-difference histories");
    CHECK(steps > 100, "finite differences took %ld steps", steps);
    for (int k = 0; k < 3; k++) {
        double mx = 0, e = 0;
        for (int i = 0; i < nt; i++) mx = fmax(mx, fabs(pf[k * nt + i])), e = fmax(e, fabs(pm[k * nt + i] - pf[k * nt + i]));
        CHECK(e / mx < 0.12, "station %d: modal = finite differences within 12%% of peak on a 100 x 50 grid (%.1f%%)", k, 100 * e / mx);
    }
    /* free back face: modal vs finite differences at mid-depth */
    wt__acoustic_spec_default(&s);
    s.back_free = 1;
    s.n_r = 60;
    s.n_z = 100;
    wt__acoustic_modal(&s, &h, 3, rs, zs, nt, tt, pm, NULL);
    s.n_r = 100;
    s.n_z = 50;
    CHECK_STATUS(wt__acoustic_fd(&s, &h, 3, rs, zs, nt, tt, pf, NULL, NULL), WT_OK, "finite differences, free back face");
    for (int k = 0; k < 2; k++) {
        double mx = 0, e = 0;
        for (int i = 0; i < nt; i++) mx = fmax(mx, fabs(pf[k * nt + i])), e = fmax(e, fabs(pm[k * nt + i] - pf[k * nt + i]));
        CHECK(e / mx < 0.12, "free back, station %d: modal = finite differences within 12%% of peak (%.1f%%)", k, 100 * e / mx);
    }
    double pfree = 0;
    for (int i = 0; i < nt; i++) pfree = fmax(pfree, fabs(pm[2 * nt + i]));
    CHECK_ABS(pfree, 0.0, 1e-12, "free back face carries no pressure");
    /* damping lowers the peak at the back face */
    wt__acoustic_spec_default(&s);
    s.n_r = 60;
    s.n_z = 100;
    double pk0 = 0, pk1 = 0;
    wt__acoustic_modal(&s, &h, 3, rs, zs, nt, tt, pm, NULL);
    for (int i = 0; i < nt; i++) pk0 = fmax(pk0, pm[2 * nt + i]);
    s.visc = 5.0;
    wt__acoustic_modal(&s, &h, 3, rs, zs, nt, tt, pm, NULL);
    for (int i = 0; i < nt; i++) pk1 = fmax(pk1, pm[2 * nt + i]);
    CHECK(pk1 < 0.95 * pk0 && pk1 > 0.2 * pk0, "viscosity 5 m^2/s lowers the back-face peak (%.3f -> %.3f)", pk0, pk1);
    s.n_r = 100;
    s.n_z = 50;
    wt__acoustic_fd(&s, &h, 3, rs, zs, nt, tt, pf, NULL, NULL);
    double pk2 = 0;
    for (int i = 0; i < nt; i++) pk2 = fmax(pk2, pf[2 * nt + i]);
    CHECK_REL(pk2, pk1, 0.12, "damped back-face peak: finite differences %.3f = modal %.3f within 12%%", pk2, pk1);

    /* prescribed acceleration: early on the face centre sees the plane-wave impedance p = rho c v */
    double t1 = 2e-6 / 3, U0 = 14, a1 = U0 / (2 * t1 * t1);
    double ta[4] = {0, t1, 2 * t1, 3 * t1}, fa[4] = {0, a1 * t1, a1 * t1, 0};
    wt_waves_history ha = {4, ta, fa};
    wt__acoustic_spec_default(&s);
    s.kind = WT_AC_ACCEL;
    s.n_r = 60;
    s.n_z = 300;
    s.n_rings = 12;
    s.dt = 2e-8;
    double r0[1] = {0}, z0[1] = {0}, tq[2] = {2.5e-6, 3.0e-6}, pq[2];
    CHECK_STATUS(wt__acoustic_modal(&s, &ha, 1, r0, z0, 2, tq, pq, NULL), WT_OK, "influence-method solve");
    double zc = s.rho * s.c_b * U0;
    CHECK_REL(pq[0], zc, 0.05, "p(0, 0, 2.5 us) = rho c U0 = %.3g Pa within 5%% (%.3g)", zc, pq[0]);
    CHECK_REL(pq[1], zc, 0.05, "p(0, 0, 3.0 us) = rho c U0 within 5%% (%.3g)", pq[1]);
    s.n_r = 100;
    s.n_z = 50;
    double pfq[2];
    CHECK_STATUS(wt__acoustic_fd(&s, &ha, 1, r0, z0, 2, tq, pfq, NULL, NULL), WT_OK, "finite differences, prescribed acceleration");
    CHECK_REL(pfq[0], zc, 0.08, "FD: p(0, 0, 2.5 us) = rho c U0 within 8%% (%.3g)", pfq[0]);

    /* errors */
    wt__acoustic_spec_default(&s);
    s.r_p = 2 * s.r_d;
    CHECK_STATUS(wt__acoustic_modal(&s, &h, 1, r0, z0, 2, tq, pq, NULL), WT_EINVAL, "footprint wider than the disk rejected");
    wt__acoustic_spec_default(&s);
    double tbad[2] = {2e-6, 1e-6};
    CHECK_STATUS(wt__acoustic_modal(&s, &h, 1, r0, z0, 2, tbad, pq, NULL), WT_EINVAL, "decreasing times rejected");
    double zbad[1] = {1.0};
    CHECK_STATUS(wt__acoustic_modal(&s, &h, 1, r0, zbad, 2, tq, pq, NULL), WT_EINVAL, "station outside the disk rejected");
    s.kind = WT_AC_ACCEL;
    double fj[4] = {1, 1, 1, 0};
    wt_waves_history hj = {4, ta, fj};
    CHECK_STATUS(wt__acoustic_modal(&s, &hj, 1, r0, z0, 2, tq, pq, NULL), WT_EINVAL, "acceleration must start from zero");
    s.n_r = 1;
    CHECK_STATUS(wt__acoustic_fd(&s, &ha, 1, r0, z0, 2, tq, pq, NULL, NULL), WT_EINVAL, "grid of one node rejected");
    free(pm);
    free(pf);
    return check_done();
}
