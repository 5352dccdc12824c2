/* test_waves_axisym.c - the finite hollow cylinder (solver/waves/axisym*.c): wave speeds of the
 * seed's Table I, the secular function across the cut-offs, the roots (scan independence, the plane-strain and
 * pure-shear limits; their completeness against finite elements is in val_waves_axisym), mode shapes (boundary conditions, orthogonality, norms), the static
 * solution (Navier residual, surface conditions, the long-footprint limit, the modal static
 * sum), the transient solver (exact Duhamel: independence of the step, quasi-static limit),
 * the influence method, the moving load, the trajectory coupling, viscoelastic tissue (the
 * near-elastic limit, a single mode's decay and frequency by Prony's method against
 * wt__sls_omega, creep to the relaxed static solution), the dispatcher and every error path. */
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_poly.h>
#include <gsl/gsl_sf_bessel.h>
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "waves/axisym.h"
#include "body.h"
#include "case.h"
#include "traj.h"
#include "waves/waves.h"
#include <wt/wt.h>

#define IN 0.0254
#define PSI 6894.757293168361
/* seed appendix E Table A-1 / appendix K Table I: 8.7e-5 lbf s2/in4 */
#define RHO_TABLE (8.7e-5 * 4.4482216152605 / IN / (IN * IN * IN))

static const wt_axisym_geom table_geom = {0.25 * IN, 3 * IN, 4 * IN, 4.5e4 * PSI, 0.48, RHO_TABLE, 0};

static void test_speeds(void)
{
    wt_axisym_lame L;
    CHECK_STATUS(wt__axisym_lame_of(&table_geom, &L, NULL), WT_OK, "Table A-1 material accepted");
    CHECK_REL(L.cd / IN, 6.74e4, 2e-3, "c_d = 6.74e4 in/s (seed Table I): %.5g", L.cd / IN);
    CHECK_REL(L.cs / IN, 1.322e4, 2e-3, "c_s = 1.322e4 in/s (seed Table I): %.5g", L.cs / IN);
    CHECK_REL(L.lambda / L.mu, 24.0, 1e-12, "lambda / mu = 24 at nu = 0.48");
}

static void test_secular(void)
{
    wt_axisym_lame L;
    wt__axisym_lame_of(&table_geom, &L, NULL);
    for (int m = 3; m <= 30; m *= 10) {
        double k = m * M_PI / table_geom.length;
        double cut[2] = {k * L.cs, k * L.cd};
        for (int c = 0; c < 2; c++) {
            /* analytic in omega^2 but for the exponential scaling of I, K, whose factor tends
             * to 1 like exp(-p r_outer), p ~ k sqrt(2 eps): the jump must shrink like sqrt(eps) */
            double jump[2];
            int same_sign = 1;
            for (int e = 0; e < 2; e++) {
                double eps = e ? 1e-14 : 1e-8;
                double lo = wt__axisym_secular(&table_geom, k, cut[c] * (1 - eps), NULL);
                double hi = wt__axisym_secular(&table_geom, k, cut[c] * (1 + eps), NULL);
                jump[e] = fabs(hi - lo) / fabs(hi);
                same_sign &= (lo < 0) == (hi < 0);
            }
            double bound = 4 * k * table_geom.r_outer * sqrt(2e-8);
            CHECK(same_sign && jump[0] < bound && jump[1] < 2e-3 * jump[0] + 1e-9,
                  "m=%d: det M_e continuous through the %s cut-off (J/Y <-> I/K): jumps %.1e, %.1e", m,
                  c ? "dilatational" : "shear", jump[0], jump[1]);
        }
    }
    double rc = -1;
    CHECK(isfinite(wt__axisym_secular(&table_geom, 100.0, 1e5, &rc)) && rc > 0 && rc <= 1,
          "rcond in (0, 1]: %.3g", rc);
    wt_axisym_geom bad = table_geom;
    bad.nu = 0.5;
    CHECK(isnan(wt__axisym_secular(&bad, 100.0, 1e5, NULL)), "secular of nu = 0.5 is NaN");
}

static void test_roots_scan_independent(void)
{
    /* m = 800: the two surface waves (inner, outer) and the roots crowded within 1e-5 of the
     * shear cut-off, the same whatever the scan density */
    wt_axisym_lame L;
    wt__axisym_lame_of(&table_geom, &L, NULL);
    double k = 800 * M_PI / table_geom.length, a[6], b[6], c[6];
    CHECK_STATUS(wt__axisym_roots(&table_geom, k, 6, 1, a, NULL, NULL), WT_OK, "m=800 coarse scan");
    CHECK_STATUS(wt__axisym_roots(&table_geom, k, 6, 8, b, NULL, NULL), WT_OK, "m=800 default scan");
    CHECK_STATUS(wt__axisym_roots(&table_geom, k, 6, 32, c, NULL, NULL), WT_OK, "m=800 fine scan");
    double worst = 0;
    for (int j = 0; j < 6; j++) worst = fmax(worst, fmax(fabs(a[j] - c[j]), fabs(b[j] - c[j])) / c[j]);
    CHECK(worst < 1e-12, "m=800: roots independent of the scan density (%.1e)", worst);
    double cr = (0.862 + 1.14 * 0.48) / 1.48; /* Viktorov's approximation of c_R / c_s */
    CHECK(fabs(a[0] / (k * L.cs) - cr) < 3e-3 && fabs(a[1] / (k * L.cs) - cr) < 3e-3 && a[1] - a[0] > 1e-4 * a[0],
          "m=800: two distinct Rayleigh-like surface waves at %.5f, %.5f k c_s (c_R ~ %.4f)", a[0] / (k * L.cs),
          a[1] / (k * L.cs), cr);
    CHECK(c[2] > k * L.cs && c[2] < k * L.cs * (1 + 1e-5), "m=800: first root above the cut-off at 1 + %.1e",
          c[2] / (k * L.cs) - 1);
    CHECK_STATUS(wt__axisym_roots(&table_geom, -1.0, 3, 8, a, NULL, NULL), WT_EINVAL, "kz <= 0 rejected");
    CHECK_STATUS(wt__axisym_roots(&table_geom, k, 0, 8, a, NULL, NULL), WT_EINVAL, "n = 0 rejected");
}

/* The k -> 0 limit: plane-strain radial modes (free-free, C7 with sigma_rr = 0 on both
 * surfaces) and pure-shear axial modes (tau_rz = 0 on both, D7-like) computed here directly. */
static double ps_det(double w, const wt_axisym_geom *g, const wt_axisym_lame *L)
{
    double p = w / L->cd, rr[2] = {g->r_inner, g->r_outer}, a[2][2];
    for (int i = 0; i < 2; i++) {
        double x = p * rr[i];
        double J1 = gsl_sf_bessel_J1(x), Y1 = gsl_sf_bessel_Y1(x);
        double dJ = gsl_sf_bessel_J0(x) - J1 / x, dY = gsl_sf_bessel_Y0(x) - Y1 / x;
        a[i][0] = (L->lambda + 2 * L->mu) * p * dJ + L->lambda * J1 / rr[i];
        a[i][1] = (L->lambda + 2 * L->mu) * p * dY + L->lambda * Y1 / rr[i];
    }
    return a[0][0] * a[1][1] - a[0][1] * a[1][0];
}
static double sh_det(double w, const wt_axisym_geom *g, const wt_axisym_lame *L)
{
    double q = w / L->cs;
    return gsl_sf_bessel_J1(q * g->r_inner) * gsl_sf_bessel_Y1(q * g->r_outer) -
           gsl_sf_bessel_J1(q * g->r_outer) * gsl_sf_bessel_Y1(q * g->r_inner);
}

static void test_plane_limit(void)
{
    wt_axisym_geom g = table_geom;
    g.length = 200.0; /* m = 1: k = pi / 200 m */
    wt_axisym_lame L;
    wt__axisym_lame_of(&g, &L, NULL);
    double k = M_PI / g.length, om[13];
    CHECK_STATUS(wt__axisym_roots(&g, k, 13, 0, om, NULL, NULL), WT_OK, "long cylinder roots");
    /* reference: brackets of both families on a fine grid, merged */
    double ref[40];
    int nref = 0;
    for (int fam = 0; fam < 2; fam++) {
        double prev = NAN, wprev = 0;
        for (double w = 100; w < 2e5 && nref < 40; w += 25) {
            double d = fam ? sh_det(w, &g, &L) : ps_det(w, &g, &L);
            if (isfinite(prev) && ((d < 0) != (prev < 0))) {
                double a = wprev, b = w;
                for (int it = 0; it < 80; it++) {
                    double c = 0.5 * (a + b), dc = fam ? sh_det(c, &g, &L) : ps_det(c, &g, &L);
                    if ((dc < 0) == (prev < 0)) a = c; else b = c;
                }
                ref[nref++] = 0.5 * (a + b);
            }
            prev = d;
            wprev = w;
        }
    }
    for (int i = 1; i < nref; i++)
        for (int j = i; j > 0 && ref[j - 1] > ref[j]; j--) {
            double t = ref[j]; ref[j] = ref[j - 1]; ref[j - 1] = t;
        }
    /* the first root of the tube is the bar (extensional) mode, omega ~ k sqrt(E / rho) */
    CHECK_REL(om[0], k * sqrt(g.E / g.density), 1e-3, "k -> 0: lowest mode is the bar mode k sqrt(E/rho) (%.4g rad/s)",
              om[0]);
    double worst = 0;
    for (int j = 1; j < 13; j++) worst = fmax(worst, fabs(om[j] - ref[j - 1]) / ref[j - 1]);
    CHECK(worst < 1e-6, "k -> 0: the other roots are the plane-strain radial (C7) and pure-shear (D7) ones, %.1e",
          worst);
}

static void test_modes(void)
{
    wt_axisym_modes *md = NULL;
    CHECK_STATUS(wt__axisym_modes_create(&table_geom, 6, 16, 0, &md, NULL), WT_OK, "6 x 16 modes");
    CHECK(wt__axisym_modes_count(md) == 96, "96 modes");
    wt_axisym_lame L;
    wt__axisym_lame_of(&table_geom, &L, NULL);
    double target = 0.5 * (table_geom.r_outer * table_geom.r_outer - table_geom.r_inner * table_geom.r_inner);
    double worst_norm = 0, worst_bc = 0, worst_orth = 0;
    for (size_t i = 0; i < wt__axisym_modes_count(md); i++) {
        const wt_axisym_mode *mo = wt__axisym_modes_get(md, i);
        worst_norm = fmax(worst_norm, fabs(wt__axisym_mode_radial_norm_quad(&table_geom, mo) - target) / target);
        double fi[6], fo[6], fm[6];
        wt__axisym_mode_radial(&table_geom, mo, table_geom.r_inner, fi);
        wt__axisym_mode_radial(&table_geom, mo, table_geom.r_outer, fo);
        wt__axisym_mode_radial(&table_geom, mo, 0.5 * (table_geom.r_inner + table_geom.r_outer), fm);
        double scale = L.mu * (fabs(fm[0]) + fabs(fm[1])) * mo->omega / L.cs + fabs(fm[2]) + fabs(fm[5]);
        double bc = fmax(fmax(fabs(fi[2]), fabs(fi[5])), fmax(fabs(fo[2]), fabs(fo[5])));
        worst_bc = fmax(worst_bc, bc / scale);
        CHECK(i == 0 || mo->m > wt__axisym_modes_get(md, i - 1)->m || mo->omega > wt__axisym_modes_get(md, i - 1)->omega,
              "mode %zu ordered (m=%d j=%d)", i, mo->m, mo->j);
    }
    CHECK(worst_norm < 1e-7, "modal norm by reciprocity = Gauss-Legendre quadrature, %.1e", worst_norm);
    CHECK(worst_bc < 1e-9, "modes are traction free on both surfaces (Eq. B1), %.1e", worst_bc);
    /* orthogonality within one m (different m are orthogonal through sin/cos) */
    for (size_t i = 0; i < 16; i++)
        for (size_t j = i + 1; j < 16; j++) {
            const wt_axisym_mode *a = wt__axisym_modes_get(md, 16 + i), *b = wt__axisym_modes_get(md, 16 + j);
            /* composite Simpson on a fine grid: int (ua ub + wa wb) r dr */
            int n = 4000;
            double h = (table_geom.r_outer - table_geom.r_inner) / n, s = 0;
            for (int q = 0; q <= n; q++) {
                double r = table_geom.r_inner + q * h, fa[6], fb[6];
                wt__axisym_mode_radial(&table_geom, a, r, fa);
                wt__axisym_mode_radial(&table_geom, b, r, fb);
                double wq = (q == 0 || q == n) ? 1 : (q % 2 ? 4 : 2);
                s += wq * (fa[0] * fb[0] + fa[1] * fb[1]) * r;
            }
            worst_orth = fmax(worst_orth, fabs(s * h / 3) / target);
        }
    CHECK(worst_orth < 1e-6, "m=2: modes mutually orthogonal, max |<a,b>| / N = %.1e", worst_orth);
    const wt_axisym_mode *mo = wt__axisym_modes_get(md, 0);
    CHECK(mo->u_inner >= 0 && fabs(mo->norm - M_PI * table_geom.length * target) < 1e-12 * mo->norm,
          "sign convention and N = pi l int |Phi|^2 r dr");
    CHECK(wt__axisym_modes_get(md, 96) == NULL && wt__axisym_modes_geom(md)->r_outer == table_geom.r_outer, "accessors");
    wt__axisym_modes_free(md);
    wt__axisym_modes_free(NULL);
    CHECK_STATUS(wt__axisym_modes_create(&table_geom, 0, 4, 0, &md, NULL), WT_EINVAL, "0 axial modes rejected");
    wt_axisym_geom bad = table_geom;
    bad.r_outer = bad.r_inner;
    CHECK_STATUS(wt__axisym_modes_create(&bad, 2, 4, 0, &md, NULL), WT_ERANGE, "r_outer <= r_inner rejected");
    atomic_int cancel = 1;
    wt_progress pg;
    wt_progress_init(&pg);
    pg.cancel = &cancel;
    CHECK_STATUS(wt__axisym_modes_create(&table_geom, 4, 4, 0, &md, &pg), WT_ECANCELED, "cancel flag honoured");
}

/* Navier residual of a radial field (problem-1 convention) by central differences. */
static double navier_residual(const wt_axisym_geom *g, double k, double om, double r,
                              void (*fn)(const void *, double, double[6]), const void *ctx)
{
    wt_axisym_lame L;
    wt__axisym_lame_of(g, &L, NULL);
    double h = 1e-5 * (g->r_outer - g->r_inner), f0[6], fp[6], fm[6];
    fn(ctx, r, f0);
    fn(ctx, r + h, fp);
    fn(ctx, r - h, fm);
    /* from the stresses: d srr/dr + (srr - stt)/r + d tau/dz = -rho w^2 u ;
     *                    d tau/dr + tau/r + d szz/dz = -rho w^2 w */
    double dsrr = (fp[2] - fm[2]) / (2 * h), dtau = (fp[5] - fm[5]) / (2 * h);
    double e1 = dsrr + (f0[2] - f0[3]) / r - k * f0[5] + L.rho * om * om * f0[0];
    double e2 = dtau + f0[5] / r + k * f0[4] + L.rho * om * om * f0[1];
    double scale = fabs(dsrr) + fabs(f0[2] / r) + fabs(k * f0[5]) + fabs(dtau) + fabs(k * f0[4]) + 1e-300;
    return (fabs(e1) + fabs(e2)) / scale;
}

typedef struct { const wt_axisym_geom *g; double k; double coef[4]; } stat_ctx;
static void stat_fn(const void *c, double r, double out[6])
{
    const stat_ctx *s = c;
    wt__axisym_static_radial(s->g, s->k, s->coef, r, out);
}
typedef struct { const wt_axisym_geom *g; const wt_axisym_mode *mo; } mode_ctx;
static void mode_fn(const void *c, double r, double out[6])
{
    const mode_ctx *s = c;
    wt__axisym_mode_radial(s->g, s->mo, r, out);
}

static void test_static(void)
{
    const wt_axisym_geom *g = &table_geom;
    for (int pb = 1; pb <= 2; pb++)
        for (int m = 1; m <= 100; m *= 10) {
            stat_ctx c = {g, m * M_PI / g->length, {0}};
            CHECK_STATUS(wt__axisym_static_coef(g, c.k, pb, c.coef), WT_OK, "problem %d m=%d static solve", pb, m);
            double worst = 0;
            for (int i = 1; i < 10; i++)
                worst = fmax(worst, navier_residual(g, c.k, 0.0, g->r_inner + 0.1 * i * (g->r_outer - g->r_inner),
                                                    stat_fn, &c));
            CHECK(worst < 1e-6, "problem %d m=%d: static solution (A5) satisfies the Navier equations, %.1e", pb, m, worst);
            double fi[6], fo[6];
            wt__axisym_static_radial(g, c.k, c.coef, g->r_inner, fi);
            wt__axisym_static_radial(g, c.k, c.coef, g->r_outer, fo);
            if (pb == 1)
                CHECK(fabs(fi[2] + 1) < 1e-9 && fabs(fi[5]) < 1e-9 && fabs(fo[2]) < 1e-9 && fabs(fo[5]) < 1e-9,
                      "problem 1 m=%d: sigma_rr = -1, tau = 0 at r_p; free at r_o (A7)", m);
            else
                CHECK(fabs(fi[2]) < 1e-9 && fabs(fi[5] - 1) < 1e-9 && fabs(fo[2]) < 1e-9 && fabs(fo[5]) < 1e-9,
                      "problem 2 m=%d: sigma_rr = 0, tau_bar = 1 at r_p; free at r_o (A7)", m);
        }
    wt_axisym_modes *md;
    wt__axisym_modes_create(g, 3, 4, 0, &md, NULL);
    double worst = 0;
    for (size_t i = 0; i < wt__axisym_modes_count(md); i++) {
        mode_ctx c = {g, wt__axisym_modes_get(md, i)};
        for (int q = 1; q < 6; q++)
            worst = fmax(worst, navier_residual(g, c.mo->kz, c.mo->omega,
                                                g->r_inner + q / 6.0 * (g->r_outer - g->r_inner), mode_fn, &c));
    }
    CHECK(worst < 1e-5, "modes satisfy the dynamic Navier equations (2-3), %.1e", worst);
    /* the modal sum of the static solution converges to it (N_a = F / (rho w^2)) */
    wt__axisym_modes_free(md);
    wt__axisym_modes_create(g, 4, 120, 0, &md, NULL);
    wt_axisym_lame L;
    wt__axisym_lame_of(g, &L, NULL);
    double z1 = 1.5 * IN, z2 = 2.5 * IN, zs = 1.8 * IN, r = 0.4 * IN, su = 0, sw = 0, out[6];
    for (size_t i = 0; i < wt__axisym_modes_count(md); i++) {
        const wt_axisym_mode *mo = wt__axisym_modes_get(md, i);
        double k = mo->kz, f[6];
        wt__axisym_mode_radial(g, mo, r, f);
        double F = 2 * M_PI * g->r_inner * mo->u_inner * (cos(k * z1) - cos(k * z2)) / k;
        double a = F / (L.rho * mo->norm * mo->omega * mo->omega);
        su += a * f[0] * sin(k * zs);
        double F2 = -2 * M_PI * g->r_inner * mo->w_inner * (cos(k * z1) - cos(k * z2)) / k;
        sw += -F2 / (L.rho * mo->norm * mo->omega * mo->omega) * f[1] * sin(k * zs);
    }
    wt__axisym_static_field(g, WT_AXISYM_RADIAL, z1, z2, 4, r, zs, out);
    CHECK_REL(su, out[0], 2e-3, "problem 1: modal sum of the static u (120 radial modes) %.5g = static %.5g", su, out[0]);
    wt__axisym_static_field(g, WT_AXISYM_AXIAL, z1, z2, 4, r, zs, out);
    CHECK_REL(sw, out[1], 2e-3, "problem 2: modal sum of the static w %.5g = static %.5g", sw, out[1]);
    wt__axisym_modes_free(md);
    /* the middle of a long footprint: zero axial force, so generalized plane strain, not Lame */
    wt_axisym_geom gl = *g;
    gl.length = 2.0;
    CHECK_STATUS(wt__axisym_static_field(&gl, WT_AXISYM_RADIAL, 0.5, 1.5, 2000, g->r_inner, 1.0, out), WT_OK,
                 "long cylinder static field");
    double u_gps = -1.0 / wt__axisym_lame_srr(g, 1.0, 1), u_ps = -1.0 / wt__axisym_lame_srr(g, 1.0, 0);
    CHECK_REL(out[0], u_gps, 1e-4, "long footprint: u(r_p) %.6g = zero-axial-force Lame %.6g (plane strain %.6g)", out[0],
              u_gps, u_ps);
    CHECK(fabs(out[0] - u_ps) > 1e-3 * u_ps && fabs(out[4]) < 1e-3, "long footprint: sigma_zz -> 0 (%.1e), not plane strain",
          out[4]);
    CHECK_REL(out[2], -1.0, 1e-3, "long footprint: sigma_rr(r_p) = -p (%.5f)", out[2]);
    CHECK_STATUS(wt__axisym_static_field(g, WT_AXISYM_RADIAL, 0.02, 0.01, 10, g->r_inner, 0.0, out), WT_EINVAL,
                 "static field: z2 <= z1 rejected");
    CHECK_STATUS(wt__axisym_static_coef(g, 0.0, WT_AXISYM_RADIAL, out), WT_EINVAL, "static coef: k = 0 rejected");
    /* Lame helper: sigma_rr(r_p) = 2 (la + mu) A (1 - ro^2/rp^2) for u0 = A rp + B / rp */
    double la = L.lambda, mu = L.mu, ri = g->r_inner, ro = g->r_outer;
    double A = ri / (ri * ri + (la + mu) * ro * ro / mu);
    CHECK_REL(wt__axisym_lame_srr(g, 1.0, 0), 2 * (la + mu) * A * (1 - ro * ro / (ri * ri)), 1e-12, "Lame (C8) sigma_rr");
}

static wt_axisym_spec base_spec(void)
{
    static const double ht[] = {0, 10e-6, 30e-6, 40e-6}, hf[] = {0, 1, 1, 0};
    static const double sr[] = {0.25 * IN, 0.5 * IN, 0.25 * IN}, sz[] = {2.0 * IN, 2.0 * IN, 2.6 * IN};
    wt_axisym_spec s;
    memset(&s, 0, sizeof s);
    s.geom = table_geom;
    s.problem = WT_AXISYM_RADIAL;
    s.drive = WT_AXISYM_TRACTION;
    s.z_a = 1.5 * IN;
    s.z_b = 2.5 * IN;
    s.n_rings = 1;
    s.n_axial = 12;
    s.n_radial = 12;
    s.n_history = 4;
    s.hist_t = ht;
    s.hist_f = hf;
    s.amplitude = 1e5;
    s.dt = 0.5e-6;
    s.duration = 60e-6;
    s.n_stations = 3;
    s.st_r = sr;
    s.st_z = sz;
    return s;
}

static double max_diff_common(const wt_axisym_result *a, const wt_axisym_result *b, int stride, double *peak)
{
    double d = 0;
    *peak = 0;
    for (size_t s = 0; s < a->n_stations; s++)
        for (size_t i = 0; i < a->n_t; i++) {
            size_t j = i * (size_t)stride;
            d = fmax(d, fabs(a->srr[s * a->n_t + i] - b->srr[s * b->n_t + j]));
            d = fmax(d, fabs(a->u[s * a->n_t + i] - b->u[s * b->n_t + j]) * 1e11);
            *peak = fmax(*peak, fabs(a->srr[s * a->n_t + i]));
        }
    return d;
}

static void test_transient(void)
{
    wt_axisym_spec s = base_spec();
    wt_axisym_result *a = NULL, *b = NULL;
    wt_progress pg;
    wt_progress_init(&pg);
    CHECK_STATUS(wt__axisym_solve(&s, &a, &pg), WT_OK, "pressure transient: %s", pg.err.message);
    /* exact Duhamel: a step 7 times smaller gives the same values at the common times, even with
     * breakpoints off the grid */
    static const double ht2[] = {0, 3.3e-6, 17.1e-6, 17.1e-6, 29.9e-6}, hf2[] = {0, 1, 0.7, 0.2, 0};
    s.hist_t = ht2;
    s.hist_f = hf2;
    s.n_history = 5;
    wt__axisym_result_free(a);
    CHECK_STATUS(wt__axisym_solve(&s, &a, NULL), WT_OK, "off-grid breakpoints and a jump");
    s.dt = s.dt / 7;
    CHECK_STATUS(wt__axisym_solve(&s, &b, NULL), WT_OK, "same with dt / 7");
    double peak, d = max_diff_common(a, b, 7, &peak);
    CHECK(d < 1e-9 * peak, "exact piecewise-linear Duhamel: histories independent of the step (%.1e of %.3g Pa)", d, peak);
    CHECK(a->n_t == 121 && b->n_t == 841 && fabs(a->t[120] - 60e-6) < 1e-15, "time grid");
    CHECK(a->n_modes == 144 && a->freq_hz[0] > 0, "frequency list: %zu", a->n_modes);
    wt__axisym_result_free(b);
    wt__axisym_result_free(a);
    /* quasi-static limit: a slow ramp reaches the static solution */
    s = base_spec();
    static const double hs[] = {0, 4e-3}, fs[] = {0, 1};
    s.hist_t = hs;
    s.hist_f = fs;
    s.n_history = 2;
    s.dt = 20e-6;
    s.duration = 3.9e-3;
    CHECK_STATUS(wt__axisym_solve(&s, &a, NULL), WT_OK, "slow ramp");
    double st[6];
    wt__axisym_static_field(&s.geom, WT_AXISYM_RADIAL, s.z_a, s.z_b, 400, s.st_r[1], s.st_z[1], st);
    double f_end = 3.9 / 4.0;
    CHECK_REL(a->u[1 * a->n_t + a->n_t - 1], f_end * 1e5 * st[0], 5e-3, "slow ramp: u -> static solution (%.5g vs %.5g)",
              a->u[1 * a->n_t + a->n_t - 1], f_end * 1e5 * st[0]);
    CHECK_REL(a->srr[1 * a->n_t + a->n_t - 1], f_end * 1e5 * st[2], 5e-3, "slow ramp: sigma_rr -> static solution");
    CHECK(a->map_peak_p == NULL && a->volume_above == 0, "no map unless asked");
    wt__axisym_result_free(a);
    /* problem 2 (shear) at the footprint centre: w odd about the centre vanishes, u does not */
    s = base_spec();
    s.problem = WT_AXISYM_AXIAL;
    CHECK_STATUS(wt__axisym_solve(&s, &a, NULL), WT_OK, "shear transient");
    double wmax = 0, tmax = 0;
    for (size_t i = 0; i < a->n_t; i++) {
        wmax = fmax(wmax, fabs(a->w[a->n_t + i]));
        tmax = fmax(tmax, fabs(a->trz[2 * a->n_t + i]));
    }
    CHECK(wmax > 0 && tmax > 0 && a->w[a->n_t + 40] > 0, "shear load moves the tissue toward +z (w = %.3g m)",
          a->w[a->n_t + 40]);
    wt__axisym_result_free(a);
}

static void test_influence(void)
{
    for (int pb = 1; pb <= 2; pb++)
        for (int cc = 0; cc <= 1; cc++) {
            wt_axisym_spec s = base_spec();
            static const double hv[] = {0, 2e-6, 1.0}, fv[] = {0, 1, 1};
            s.problem = pb;
            s.drive = WT_AXISYM_DISPLACEMENT;
            s.hist_t = hv;
            s.hist_f = fv;
            s.n_history = 3;
            s.amplitude = 10.0;
            s.history_is_velocity = 1;
            s.n_rings = 8;
            s.centre_collocation = cc;
            s.dt = 0.25e-6;
            /* stations at the ring centres: an independent evaluation path (station series) */
            double sr[8], sz[8];
            for (int k = 0; k < 8; k++) {
                sr[k] = s.geom.r_inner;
                sz[k] = s.z_a + (k + 0.5) * (s.z_b - s.z_a) / 8;
            }
            s.n_stations = 8;
            s.st_r = sr;
            s.st_z = sz;
            wt_axisym_result *a = NULL;
            wt_progress pg;
            wt_progress_init(&pg);
            const char *what = cc ? "ring centres" : "ring averages";
            CHECK_STATUS(wt__axisym_solve(&s, &a, &pg), WT_OK, "problem %d velocity drive on %s: %s", pb, what,
                         pg.err.message);
            double worst = 0, wst = 0, umax = 0;
            for (size_t k = 0; k < 8; k++)
                for (size_t i = 0; i < a->n_t; i++) {
                    double tg = a->ring_target[k * a->n_t + i];
                    double t = a->t[i], exact = 10.0 * (t < 2e-6 ? t * t / 4e-6 : t - 1e-6);
                    umax = fmax(umax, fabs(exact));
                    worst = fmax(worst, fabs(a->ring_drive[k * a->n_t + i] - tg));
                    const double *got = pb == 1 ? a->u : a->w;
                    wst = fmax(wst, fabs(got[k * a->n_t + i] - exact));
                    if (fabs(tg - exact) > 1e-12) worst = INFINITY;
                }
            CHECK(worst < 1e-9 * umax, "problem %d: influence method holds the prescribed %s on the %s (%.1e m)", pb,
                  pb == 1 ? "u" : "w", what, worst);
            if (cc)
                CHECK(wst < 1e-3 * umax, "problem %d, centre collocation: the station series at the ring centres "
                      "reproduce the prescribed history to 1e-3 (%.1e)", pb, wst / umax);
            else
                CHECK(wst > 1e-3 * umax && wst < 0.1 * umax, "problem %d, ring averages: the centre values differ "
                      "from them by the ring discretisation (%.1e)", pb, wst / umax);
            wt__axisym_result_free(a);
        }
    /* the centre collocation is non-collocated: with modes finer than the rings it diverges */
    wt_axisym_spec s = base_spec();
    static const double hv[] = {0, 10e-6, 30e-6, 40e-6}, fv[] = {0, 1, 1, 0};
    s.drive = WT_AXISYM_DISPLACEMENT;
    s.hist_t = hv;
    s.hist_f = fv;
    s.n_history = 4;
    s.amplitude = 10.0;
    s.history_is_velocity = 1;
    s.n_rings = 8;
    s.n_axial = 40;
    s.n_radial = 80;
    s.dt = 0.1e-6;
    s.duration = 60e-6;
    s.centre_collocation = 1;
    wt_axisym_result *a = NULL;
    wt_progress pg;
    wt_progress_init(&pg);
    CHECK(wt__axisym_solve(&s, &a, &pg) == WT_ENOCONV && strcmp(pg.err.path, "/waves/rings") == 0,
          "centre collocation, 8 rings, 40 x 80 modes: divergence detected (%s)", pg.err.message);
    s.centre_collocation = 0;
    wt_progress_init(&pg);
    CHECK_STATUS(wt__axisym_solve(&s, &a, &pg), WT_OK, "ring averages, same rings and modes: stable");
    double pmax = 0;
    for (size_t i = 0; a && i < a->n_rings * a->n_t; i++) pmax = fmax(pmax, fabs(a->ring_load[i]));
    CHECK(pmax > 1e6 && pmax < 1e8, "ring averages: tractions bounded (%.3g Pa)", pmax);
    wt__axisym_result_free(a);
}

static void test_moving_and_track(void)
{
    wt_axisym_spec s = base_spec();
    static const double hv[] = {0, 1e-6, 1.0}, fv[] = {0, 1, 1};
    s.drive = WT_AXISYM_DISPLACEMENT;
    s.hist_t = hv;
    s.hist_f = fv;
    s.n_history = 3;
    s.amplitude = 10.0;
    s.history_is_velocity = 1;
    s.n_rings = 8;
    s.v_p = 300.0;
    s.dt = 0.25e-6;
    wt_axisym_result *a = NULL;
    CHECK_STATUS(wt__axisym_solve(&s, &a, NULL), WT_OK, "moving excitation (Eq. 11)");
    int ok_free = 1, ok_drive = 1;
    for (size_t k = 0; k < 8; k++) {
        double zc = 0.5 * (a->ring_z1[k] + a->ring_z2[k]), t0 = zc / s.v_p;
        for (size_t i = 0; i < a->n_t; i++) {
            if (a->t[i] < t0 - 1e-12 && a->ring_load[k * a->n_t + i] != 0) ok_free = 0;
            if (a->t[i] >= t0 && fabs(a->ring_drive[k * a->n_t + i] - a->ring_target[k * a->n_t + i]) > 1e-12) ok_drive = 0;
        }
    }
    CHECK(ok_free, "moving excitation: a ring is traction free before the load reaches it (t < z_c / V_p)");
    CHECK(ok_drive, "moving excitation: then its centre follows u_p(t - z_c / V_p)");
    wt__axisym_result_free(a);
    /* trajectory coupling: a sphere of radius R at constant speed, its front hemisphere in contact */
    double R = s.geom.r_inner, V = 100.0;
    double tt[2] = {0, 200e-6}, dd[2] = {0, 200e-6 * V};
    double zeta[33], rad[33];
    for (int i = 0; i <= 32; i++) {
        zeta[i] = R * i / 32.0;
        rad[i] = sqrt(fmax(2 * R * zeta[i] - zeta[i] * zeta[i], 0));
    }
    wt_axisym_track tk = {2, tt, dd, 33, zeta, rad, 1.0 * IN};
    s = base_spec();
    s.drive = WT_AXISYM_DISPLACEMENT;
    s.track = &tk;
    s.n_rings = 16;
    s.dt = 0.5e-6;
    s.duration = 200e-6;
    s.map_nr = 8;
    s.map_nz = 16;
    CHECK_STATUS(wt__axisym_solve(&s, &a, NULL), WT_OK, "trajectory-coupled solve");
    double zend = 1.0 * IN + V * 200e-6;
    CHECK(fabs(a->ring_z1[0] - 1.0 * IN) < 1e-12 && fabs(a->ring_z2[15] - fmin(zend, s.geom.length)) < 1e-12,
          "rings cover the tract from the entry to the final depth");
    /* A ring is within the body's reach from the instant the tip reaches its near edge until the
     * body's end has passed its far edge; the body takes it once its profile averaged over the ring
     * (quadrature here: 4000 midpoints of the linear interpolant, 0 ahead of the tip and R behind
     * the equator) has caught up with where the ring is, and from then on the ring's average
     * displacement is that average; traction free otherwise. */
    int ok = 1, ok_cont = 1, ok_late = 1;
    double worst_hold = 0;
    for (size_t k = 0; k < 16; k++) {
        double z1 = a->ring_z1[k], z2 = a->ring_z2[k];
        int touched = 0;
        for (size_t i = 0; i < a->n_t; i++) {
            double za = V * a->t[i] - (z1 - 1.0 * IN), zb = V * a->t[i] - (z2 - 1.0 * IN);
            int reach = za >= 0 && zb <= R;
            if (fabs(za) < 1e-9 * R || fabs(zb - R) < 1e-9 * R) continue; /* on the edge of reach: rounding decides */
            double avg = 0;
            for (int q = 0; q < 4000; q++) {
                double zt = za + (zb - za) * (q + 0.5) / 4000, v = 0;
                if (zt >= R) v = rad[32];
                else if (zt > 0) {
                    int j = (int)fmin(floor(zt / (R / 32)), 31);
                    v = rad[j] + (rad[j + 1] - rad[j]) * (zt - zeta[j]) / (zeta[j + 1] - zeta[j]);
                }
                avg += v / 4000;
            }
            double got = a->ring_target[k * a->n_t + i], load = a->ring_load[k * a->n_t + i];
            double drive = a->ring_drive[k * a->n_t + i], before = i ? a->ring_drive[k * a->n_t + i - 1] : 0.0;
            int contact = reach && load != 0;
            if (contact && !touched) {
                touched = 1;
                /* taken when the profile reaches the wall: no jump (within one step's motion) */
                if (!(avg >= before - 1e-12 && avg - before < 0.05 * R)) ok_cont = 0;
            }
            if (touched && reach) {
                if (fabs(got - avg) > 1e-5 * R) ok = 0;
                worst_hold = fmax(worst_hold, fabs(drive - got));
            } else if (load != 0)
                ok = 0;
            if (!touched && reach && avg > drive + 1e-9 * R && i + 1 < a->n_t) ok_late = 0; /* not taken when due */
        }
    }
    CHECK(ok, "coupling: a ring in contact follows the body's profile averaged over it, traction free before and after");
    CHECK(ok_cont, "coupling: a ring is taken when the profile reaches the wall: the prescribed displacement does not jump");
    CHECK(ok_late, "coupling: and not later than that");
    CHECK(worst_hold < 1e-9 * R, "coupling: the rings in contact hold the prescribed motion (%.1e m)", worst_hold);
    CHECK(a->volume_above > 0 && a->volume_above <= a->volume_total && a->peak_p_vs_r[0] > a->peak_p_vs_r[7],
          "peak-pressure map: %.3g m3 above 14 bar, peak falls with r (%.3g -> %.3g Pa)", a->volume_above,
          a->peak_p_vs_r[0], a->peak_p_vs_r[7]);
    wt__axisym_result_free(a);
}

/* Prony's method: the p exponents s_j (1/s, complex) of x[n] = sum c_j exp(s_j n dt) from the
 * samples x[0..n-1] by least-squares linear prediction (p <= 3); an estimate that knows nothing
 * of the solver's modal equations. Returns 0 on success. */
static int prony(const double *x, size_t n, double dt, int p, gsl_complex *s)
{
    size_t rows = n - (size_t)p;
    gsl_matrix *A = gsl_matrix_alloc(rows, (size_t)p), *cov = gsl_matrix_alloc((size_t)p, (size_t)p);
    gsl_vector *b = gsl_vector_alloc(rows), *a = gsl_vector_alloc((size_t)p);
    gsl_multifit_linear_workspace *ws = gsl_multifit_linear_alloc(rows, (size_t)p);
    for (size_t i = 0; i < rows; i++) {
        for (int j = 0; j < p; j++) gsl_matrix_set(A, i, (size_t)j, x[i + (size_t)p - 1 - (size_t)j]);
        gsl_vector_set(b, i, x[i + (size_t)p]);
    }
    double chi2, c[4], z[8];
    int rc = gsl_multifit_linear(A, b, a, cov, &chi2, ws);
    /* z^p - a_1 z^(p-1) - ... - a_p */
    for (int j = 1; j <= p; j++) c[p - j] = -gsl_vector_get(a, (size_t)j - 1);
    c[p] = 1;
    gsl_poly_complex_workspace *pw = gsl_poly_complex_workspace_alloc((size_t)p + 1);
    if (rc == 0) rc = gsl_poly_complex_solve(c, (size_t)p + 1, pw, z);
    for (int j = 0; j < p && rc == 0; j++)
        s[j] = gsl_complex_div_real(gsl_complex_log(gsl_complex_rect(z[2 * j], z[2 * j + 1])), dt);
    gsl_poly_complex_workspace_free(pw);
    gsl_multifit_linear_free(ws);
    gsl_matrix_free(A);
    gsl_matrix_free(cov);
    gsl_vector_free(b);
    gsl_vector_free(a);
    return rc;
}

/* Viscoelastic tissue (appendix K section 2b): the standard linear solid on the finite cylinder. */
static void test_viscoelastic(void)
{
    /* 1. tau_sigma -> tau_epsilon is the elastic solid: every method, traction and prescribed
     * motion (influence method), differs from the elastic histories by O(tau_sigma/tau_epsilon - 1) */
    static const double hv[] = {0, 2e-6, 1.0}, fv[] = {0, 1, 1};
    const char *mname[] = {"exact", "damped modes", "damped modes (Eq. 34)"};
    for (int drive = 0; drive < 2; drive++) {
        wt_axisym_spec s = base_spec();
        if (drive) {
            s.drive = WT_AXISYM_DISPLACEMENT;
            s.hist_t = hv;
            s.hist_f = fv;
            s.n_history = 3;
            s.amplitude = 10.0;
            s.history_is_velocity = 1;
            s.n_rings = 4;
        }
        wt_axisym_result *el = NULL;
        CHECK_STATUS(wt__axisym_solve(&s, &el, NULL), WT_OK, "elastic reference (%s)", drive ? "velocity" : "pressure");
        for (int meth = 0; meth < 3; meth++) {
            wt_axisym_spec v = s;
            v.viscoelastic = 1;
            v.tau_epsilon = 5e-6;
            v.tau_sigma = 5e-6 * (1 + 1e-7);
            v.sls_method = (wt_sls_method)meth;
            wt_axisym_result *ve = NULL;
            wt_progress pg;
            wt_progress_init(&pg);
            CHECK_STATUS(wt__axisym_solve(&v, &ve, &pg), WT_OK, "tau_sigma = tau_epsilon (1 + 1e-7), %s: %s", mname[meth],
                         pg.err.message);
            if (!ve || !el) continue;
            double du = 0, ds = 0, pu = 0, ps = 0;
            for (size_t i = 0; i < el->n_stations * el->n_t; i++) {
                du = fmax(du, fabs(ve->u[i] - el->u[i]));
                ds = fmax(ds, fmax(fabs(ve->srr[i] - el->srr[i]), fabs(ve->szz[i] - el->szz[i])));
                pu = fmax(pu, fabs(el->u[i]));
                ps = fmax(ps, fmax(fabs(el->srr[i]), fabs(el->szz[i])));
            }
            CHECK(du < 2e-6 * pu && ds < 2e-6 * ps, /* 20 x the perturbation */
                  "%s, %s: the near-elastic solid reproduces the elastic histories (u %.1e, stress %.1e of the peak)",
                  drive ? "prescribed velocity" : "pressure", mname[meth], du / pu, ds / ps);
            wt__axisym_result_free(ve);
        }
        wt__axisym_result_free(el);
    }

    /* 2. one mode (m = 1, j = 1) after a pressure pulse: its decay and frequency, measured on the
     * stress history by Prony's method, are those of wt__sls_omega; the exact method adds the
     * relaxation root s3 = -1/tau_e + 2 omega_I */
    wt_axisym_spec s = base_spec();
    s.n_axial = 1;
    s.n_radial = 1;
    s.dt = 4e-6;
    s.duration = 1.2e-3;
    wt_axisym_result *el = NULL;
    CHECK_STATUS(wt__axisym_solve(&s, &el, NULL), WT_OK, "single elastic mode");
    double om0 = el ? 2 * M_PI * el->freq_hz[0] : 1;
    wt__axisym_result_free(el);
    const double te = 30e-6, ts = 60e-6;
    double wr, wi;
    CHECK_STATUS(wt__sls_omega(om0, ts, te, 0, &wr, &wi), WT_OK, "complex root of the mode");
    for (int meth = 0; meth < 2; meth++) {
        wt_axisym_spec v = s;
        v.viscoelastic = 1;
        v.tau_sigma = ts;
        v.tau_epsilon = te;
        v.sls_method = meth ? WT_SLS_DAMPED : WT_SLS_EXACT;
        wt_axisym_result *a = NULL;
        CHECK_STATUS(wt__axisym_solve(&v, &a, NULL), WT_OK, "single viscoelastic mode, %s", mname[meth]);
        if (!a) continue;
        CHECK_REL(2 * M_PI * a->freq_hz[0], wr, 1e-12, "%s: reported frequency omega_R / 2 pi = %.2f Hz", mname[meth],
                  a->freq_hz[0]);
        CHECK_REL(a->zeta[0], wi / hypot(wr, wi), 1e-12, "%s: reported damping ratio %.4f", mname[meth], a->zeta[0]);
        size_t i0 = 15; /* t = 60 us: the pulse (0-40 us) is over */
        int p = meth ? 2 : 3;
        gsl_complex r[3];
        int rc = prony(a->srr + a->n_t + i0, a->n_t - i0, v.dt, p, r);
        double best_i = INFINITY, best_r = INFINITY, real_root = NAN;
        for (int j = 0; j < p && rc == 0; j++) {
            double re = GSL_REAL(r[j]), im = fabs(GSL_IMAG(r[j]));
            if (im > 0.5 * wr) {
                best_i = fmin(best_i, fabs(-re - wi) / wi);
                best_r = fmin(best_r, fabs(im - wr) / wr);
            } else {
                real_root = re;
            }
        }
        CHECK(rc == 0 && best_i < 1e-9 && best_r < 1e-10,
              "%s: Prony on the free decay: omega_I = %.6g 1/s (%.1e), omega_R = %.6g rad/s (%.1e)", mname[meth], wi, best_i,
              wr, best_r);
        if (!meth)
            CHECK_REL(real_root, -1 / te + 2 * wi, 1e-9, "exact: the relaxation root %.6g 1/s of the third-order modal equation",
                      real_root);
        wt__axisym_result_free(a);
    }

    /* 3. a slow ramp creeps to the relaxed static solution (beta(0) = 1) */
    s = base_spec();
    static const double hs[] = {0, 4e-3}, fs[] = {0, 1};
    s.hist_t = hs;
    s.hist_f = fs;
    s.n_history = 2;
    s.dt = 20e-6;
    s.duration = 3.9e-3;
    s.viscoelastic = 1;
    s.tau_sigma = 10e-6;
    s.tau_epsilon = 5e-6;
    wt_axisym_result *a = NULL;
    CHECK_STATUS(wt__axisym_solve(&s, &a, NULL), WT_OK, "viscoelastic slow ramp");
    double st[6];
    wt__axisym_static_field(&s.geom, WT_AXISYM_RADIAL, s.z_a, s.z_b, 400, s.st_r[1], s.st_z[1], st);
    if (a) {
        CHECK_REL(a->u[a->n_t + a->n_t - 1], 3.9 / 4.0 * 1e5 * st[0], 5e-3, "viscoelastic slow ramp: u -> relaxed static");
        CHECK_REL(a->srr[a->n_t + a->n_t - 1], 3.9 / 4.0 * 1e5 * st[2], 5e-3, "viscoelastic slow ramp: sigma_rr -> static");
    }
    wt__axisym_result_free(a);
}

static void test_errors(void)
{
    wt_axisym_result *a = (wt_axisym_result *)1;
    wt_progress pg;
    wt_axisym_spec s;
#define BAD(stmt, want_, path_, msg_)                                                               \
    do {                                                                                            \
        s = base_spec();                                                                            \
        stmt;                                                                                       \
        wt_progress_init(&pg);                                                                      \
        a = (wt_axisym_result *)1;                                                                  \
        wt_status got = wt__axisym_solve(&s, &a, &pg);                                               \
        CHECK(got == (want_) && a == NULL && strcmp(pg.err.path, path_) == 0, "%s: %s (%s) at %s", msg_, \
              wt_status_code(got), pg.err.message, pg.err.path);                                    \
    } while (0)
    BAD(s.geom.nu = 0.5, WT_ERANGE, "", "nu = 0.5");
    BAD(s.geom.length = -1, WT_ERANGE, "", "negative length");
    BAD(s.geom.density = 0, WT_ERANGE, "", "zero density");
    BAD(s.geom.E = 0, WT_ERANGE, "", "zero E");
    BAD(s.problem = 3, WT_EINVAL, "/waves/load/kind", "unknown problem");
    BAD(s.drive = 5, WT_EINVAL, "/waves/load/kind", "unknown drive");
    BAD(s.n_rings = 5000, WT_ERANGE, "/waves/rings", "too many rings");
    BAD(s.n_axial = 0, WT_ERANGE, "/waves/modes", "no modes");
    BAD(s.n_static = -1, WT_ERANGE, "/waves/static_terms", "negative static terms");
    BAD(s.dt = 0, WT_ERANGE, "/waves/duration", "zero step");
    BAD(s.z_b = 5 * IN, WT_ERANGE, "/waves/footprint", "footprint beyond the end");
    BAD(s.z_a = s.z_b, WT_ERANGE, "/waves/footprint", "empty footprint");
    BAD(s.n_history = 0, WT_EINVAL, "/waves/load/history", "no history");
    static const double back[] = {0, 2e-6, 1e-6}, ff[] = {0, 1, 0};
    BAD((s.hist_t = back, s.hist_f = ff, s.n_history = 3), WT_EINVAL, "/waves/load/history", "decreasing history");
    BAD(s.amplitude = NAN, WT_EINVAL, "/waves/load/amplitude", "NaN amplitude");
    BAD(s.v_p = -1, WT_ERANGE, "/waves/load/speed", "negative speed");
    static const double far_r[] = {4 * IN}, far_z[] = {1 * IN};
    BAD((s.n_stations = 1, s.st_r = far_r, s.st_z = far_z), WT_ERANGE, "/waves/stations", "station outside");
    BAD(s.map_nr = -2, WT_ERANGE, "/waves/map", "negative map size");
    double tt[2] = {0, 1e-3}, dd[2] = {0, 0.05}, zz[2] = {0, 1e-3}, rr[2] = {0, 1e-3};
    wt_axisym_track tk = {2, tt, dd, 2, zz, rr, 0.01};
    BAD((s.track = &tk, s.problem = WT_AXISYM_AXIAL), WT_EINVAL, "/waves/load", "track on problem 2");
    double zb[2] = {1e-4, 1e-3};
    wt_axisym_track tk2 = tk;
    tk2.zeta = zb;
    BAD(s.track = &tk2, WT_EINVAL, "/waves/track", "profile not starting at the tip");
    double db[2] = {0.05, 0.0};
    tk2 = tk;
    tk2.depth = db;
    BAD(s.track = &tk2, WT_EINVAL, "/waves/track", "decreasing depth");
    tk2 = tk;
    tk2.z_entry = 1.0;
    BAD(s.track = &tk2, WT_ERANGE, "/waves/track", "entry outside");
    tk2 = tk;
    tk2.n = 1;
    BAD(s.track = &tk2, WT_EINVAL, "/waves/track", "one-sample track");
    double d0[2] = {0, 0};
    tk2 = tk;
    tk2.depth = d0;
    BAD(s.track = &tk2, WT_EINVAL, "/waves/track", "never enters");
    atomic_int cancel = 1;
    s = base_spec();
    wt_progress_init(&pg);
    pg.cancel = &cancel;
    CHECK_STATUS(wt__axisym_solve(&s, &a, &pg), WT_ECANCELED, "cancel flag honoured by the solve");
    wt__axisym_result_free(NULL);
    double r3[3] = {1, 2, 4}, p3[3] = {8, 8 * pow(2, -0.75), 8 * pow(4, -0.75)};
    CHECK_REL(wt__axisym_falloff_exponent(3, r3, p3), -0.75, 1e-12, "fall-off exponent of r^-3/4 data");
    CHECK(isnan(wt__axisym_falloff_exponent(1, r3, p3)), "fall-off of one point is NaN");
}

/* The dispatcher: a waves-only case through wt_run. */
static void test_dispatch(void)
{
    const char *text =
        "{\"waves\": {\"model\": \"axisymmetric\", \"r_inner\": \"0.25 in\", \"r_outer\": \"3 in\", \"length\": \"4 in\","
        " \"footprint\": [\"0.1 in\", \"1.6 in\"],"
        " \"material\": {\"E\": \"4.5e4 psi\", \"density\": \"929.7 kg/m3\", \"poisson\": 0.48},"
        " \"load\": {\"kind\": \"radial_velocity\", \"amplitude\": \"10 m/s\", \"speed\": \"1000 ft/s\","
        "          \"history\": [[\"0 us\", 0], [\"2 us\", 1], [\"1 s\", 1]]},"
        " \"stations\": [{\"r\": \"0.25 in\", \"z\": \"0.8 in\"}, {\"r\": \"0.5 in\", \"z\": \"0.8 in\"}],"
        " \"duration\": \"60 us\", \"samples\": 61, \"modes\": [10, 0], \"tolerance\": 0.2, \"rings\": 6},"
        " \"outputs\": [\"waves\"]}";
    wt_case *c = NULL;
    wt_error e = {0};
    CHECK_STATUS(wt_case_parse(text, strlen(text), &c, &e), WT_OK, "axisymmetric case parses: %s", e.message);
    wt_result *r = NULL;
    wt_progress pg;
    wt_progress_init(&pg);
    CHECK_STATUS(wt_run(c, &r, &pg), WT_OK, "axisymmetric case runs: %s", pg.err.message);
    json_t *w = r ? json_object_get(wt_result_json(r), "waves") : NULL;
    json_t *modes = json_object_get(w, "modes"), *rings = json_object_get(w, "rings");
    CHECK(json_integer_value(json_object_get(modes, "axial")) == 10 &&
              json_integer_value(json_object_get(modes, "radial")) >= 40 &&
              json_is_true(json_object_get(modes, "converged")),
          "radial modes grown automatically until converged (%lld)",
          (long long)json_integer_value(json_object_get(modes, "radial")));
    CHECK(json_array_size(json_object_get(rings, "pressure_pa")) == 6 &&
              json_array_size(json_object_get(rings, "u_centre_m")) == 6,
          "six ring traction histories");
    json_t *st = json_array_get(json_object_get(w, "stations"), 0);
    CHECK(json_array_size(json_object_get(st, "p_pa")) == 61 && json_array_size(json_object_get(st, "u_m")) == 61,
          "station series with the pressure p_pa");
    json_t *pk = json_object_get(w, "peak_pressure");
    CHECK(json_is_number(json_object_get(pk, "falloff_exponent")) &&
              json_real_value(json_object_get(pk, "threshold_pa")) == 14e5,
          "peak-pressure summary with the 14 bar default");
    wt_result_free(r);
    wt_case_free(c);
    /* the same case with the standard linear solid and a fixed outer surface: the damped
     * frequencies and the damping ratios of every mode are reported */
    {
        json_error_t je;
        json_t *doc = json_loads(text, 0, &je), *wv = json_object_get(doc, "waves");
        json_object_set_new(json_object_get(wv, "material"), "viscoelastic",
                            json_pack("{s:s,s:s,s:s}", "tau_sigma", "20 us", "tau_epsilon", "10 us", "method", "damped_modes"));
        json_object_set_new(wv, "outer", json_string("fixed"));
        json_object_set_new(wv, "modes", json_pack("[i,i]", 6, 12));
        wt_case *cv = NULL;
        wt_error ev = {0};
        CHECK_STATUS(wt_case_from_json(doc, &cv, &ev), WT_OK, "viscoelastic axisymmetric case parses: %s", ev.message);
        wt_progress_init(&pg);
        r = NULL;
        CHECK_STATUS(cv ? wt_run(cv, &r, &pg) : WT_EINVAL, WT_OK, "viscoelastic axisymmetric case runs: %s", pg.err.message);
        json_t *wr = r ? json_object_get(wt_result_json(r), "waves") : NULL, *md = json_object_get(wr, "modes");
        json_t *zr = json_object_get(md, "damping_ratios"), *fr = json_object_get(wr, "frequencies_hz");
        int zok = json_array_size(zr) == 72 && json_array_size(fr) == 72;
        for (size_t i = 0; zok && i < 72; i++) {
            double f = json_real_value(json_array_get(fr, i)), z = json_real_value(json_array_get(zr, i)), wr_, wi_;
            /* the elastic frequency of the mode from its damped one: omega_o^2 = |omega|^2 / |beta(omega)| */
            double complex om = 2 * M_PI * f / sqrt(1 - z * z) * (sqrt(1 - z * z) + I * z);
            double complex beta = (1 + I * om * 20e-6) / (1 + I * om * 10e-6);
            double om0 = sqrt(creal(om * om / beta));
            zok = wt__sls_omega(om0, 20e-6, 10e-6, 0, &wr_, &wi_) == WT_OK && fabs(wr_ - creal(om)) < 1e-9 * wr_ &&
                  fabs(wi_ - cimag(om)) < 1e-9 * wr_ && fabs(cimag(om * om / beta)) < 1e-9 * creal(om * om / beta);
        }
        CHECK(zok, "72 damped frequencies and damping ratios, each the complex root of omega^2 = omega_o^2 beta(omega)");
        wt_result_free(r);
        wt_case_free(cv);
        json_decref(doc);
    }
    const char *bad[][3] = {
        {"rings", "0", "/waves/rings"},
        {"samples", "1", "/waves/samples"},
        {"wall_motion", "\"nose_radius\"", "/waves/wall_motion"}, /* an explicit source has no body */
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        json_error_t je;
        json_t *doc = json_loads(text, 0, &je), *v = json_loads(bad[i][1], JSON_DECODE_ANY, &je);
        json_object_set_new(json_object_get(doc, "waves"), bad[i][0], v);
        wt_case *cb = NULL;
        wt_error eb = {0};
        wt_status s1 = wt_case_from_json(doc, &cb, &eb);
        if (s1 == WT_OK) {
            wt_progress_init(&pg);
            s1 = wt_run(cb, &r, &pg);
            eb = pg.err;
            if (s1 == WT_OK) wt_result_free(r);
        }
        CHECK(s1 != WT_OK && strcmp(eb.path, bad[i][2]) == 0, "%s = %s rejected at %s (%s)", bad[i][0], bad[i][1], eb.path,
              eb.message);
        wt_case_free(cb);
        json_decref(doc);
    }
    const char *ps = "{\"waves\": {\"model\": \"plane_strain\", \"r_inner\": \"1 cm\", \"r_outer\": \"5 cm\", \"rings\": 4,"
                     " \"material\": {\"E\": \"1 MPa\", \"density\": 1000, \"poisson\": 0.4},"
                     " \"load\": {\"kind\": \"pressure\", \"amplitude\": 1, \"history\": [[0, 1]]},"
                     " \"stations\": [{\"r\": \"1 cm\"}], \"duration\": \"1 ms\"}}";
    CHECK_STATUS(wt_case_parse(ps, strlen(ps), &c, &e), WT_EINVAL, "rings on a plane model rejected (%s)", e.path);
}

/* The trajectory coupling through wt_run: a sphere's 1-DOF trajectory drives the wall. */
static void test_trajectory_case(void)
{
    const char *text =
        "{\"projectile\": {\"shape\": \"sphere\", \"diameter\": \"0.25 in\", \"density\": \"8.0 g/cm3\"},"
        " \"impact\": {\"velocity\": \"1170 ft/s\"},"
        " \"target\": {\"layers\": [{\"material\": \"gelatin-20\", \"thickness\": \"20 in\"}]},"
        " \"waves\": {\"model\": \"axisymmetric\", \"source\": \"trajectory\", \"r_inner\": \"0.125 in\","
        "           \"r_outer\": \"3 in\", \"length\": \"8 in\", \"entry\": \"0.5 in\","
        "           \"material\": {\"E\": \"4.5e4 psi\", \"density\": \"929.7 kg/m3\", \"poisson\": 0.48},"
        "           \"stations\": [{\"r\": \"0.25 in\", \"z\": \"0.6 in\"}, {\"r\": \"0.5 in\", \"z\": \"0.6 in\"}],"
        "           \"duration\": \"30 us\", \"samples\": 151, \"modes\": [20, 20], \"rings\": 12},"
        " \"outputs\": [\"penetration\", \"waves\"]}";
    json_error_t je;
    json_t *doc = json_loads(text, 0, &je);
    wt_case *c = NULL;
    wt_error e = {0};
    CHECK_STATUS(wt_case_from_json(doc, &c, &e), WT_OK, "coupled case parses: %s", e.message);
    wt_result *r = NULL;
    wt_progress pg;
    wt_progress_init(&pg);
    CHECK_STATUS(wt_run(c, &r, &pg), WT_OK, "coupled case runs: %s", pg.err.message);
    json_t *w = r ? json_object_get(wt_result_json(r), "waves") : NULL, *tr = json_object_get(w, "trajectory");
    double dep = json_real_value(json_object_get(tr, "depth_at_end_m"));
    json_t *z2 = json_object_get(json_object_get(w, "rings"), "z2_m"), *z1 = json_object_get(json_object_get(w, "rings"), "z1_m");
    CHECK(strcmp(json_string_value(json_object_get(tr, "body")), "sphere") == 0 && dep > 0.005 && dep < 0.015 &&
              fabs(json_real_value(json_array_get(z1, 0)) - 0.5 * IN) < 1e-12 &&
              fabs(json_real_value(json_array_get(z2, 11)) - (0.5 * IN + dep)) < 1e-9,
          "rings cover the tract from the entry to the depth reached at the end (%.4g m in 30 us)", dep);
    json_t *pk = json_object_get(w, "peak_pressure");
    CHECK(json_real_value(json_object_get(pk, "volume_above_threshold_m3")) > 0 &&
              json_real_value(json_array_get(json_object_get(pk, "peak_pressure_pa"), 0)) > 14e5,
          "peak pressure above 14 bar near the tract, volume %.3g m3",
          json_real_value(json_object_get(pk, "volume_above_threshold_m3")));
    CHECK(json_object_get(wt_result_json(r), "penetration") != NULL, "the penetration section is still there");
    wt_result_free(r);
    wt_case_free(c);
    /* the 1-DOF model flies spheres only; the other shapes are driven through the same entry
     * point by a synthetic trajectory: a flat-faced cylinder, a cut cylinder (wedge, tip first: its
     * closed-form section), and a mesh of that cut cylinder's surface (sections of the mesh) */
    wt_traj trj;
    wt__traj_init(&trj);
    trj.start = wt_v3(0, 0, 0);
    trj.direction = wt_v3(1, 0, 0);
    for (int i = 0; i < 40; i++) {
        wt_traj_sample smp;
        memset(&smp, 0, sizeof smp);
        smp.t = i * 1e-6;
        smp.x = wt_v3(300.0 * smp.t, 0, 0);
        wt__traj_push(&trj, &smp);
    }
    double umax[3] = {0}, plen[3] = {0}, *u0[3] = {NULL};
    size_t nu = 0;
    wt_mesh *tess = NULL;
    for (int shape = 0; shape < 3; shape++) {
        wt_body_spec bs;
        memset(&bs, 0, sizeof bs);
        bs.shape = shape == 0 ? WT_SHAPE_CYLINDER : WT_SHAPE_CUT_CYLINDER;
        bs.diameter = 0.25 * IN;
        bs.length = 0.25 * IN;
        bs.cut_angle = 0.5;
        bs.mass = NAN;
        bs.density = 8000;
        wt_body *body = NULL;
        if (shape == 2) { /* the cut cylinder's own surface, 512 segments, as a mesh body */
            wt_body *cut = NULL;
            wt__body_create(&bs, &cut, NULL);
            CHECK_STATUS(wt__body_tessellate(cut, 512, &tess), WT_OK, "tessellated cut cylinder");
            wt__body_free(cut);
            bs.shape = WT_SHAPE_MESH;
            bs.mesh = tess;
        }
        CHECK_STATUS(wt__body_create(&bs, &body, NULL), WT_OK, "%s body", wt__shape_names[bs.shape]);
        wt_case *cc = NULL;
        wt_case_from_json(doc, &cc, &e);
        wt_waves_out *wo = NULL;
        wt_progress_init(&pg);
        wt_status st = wt__waves_run_trajectory(cc->waves, &trj, body, &pg, &wo);
        const wt_waves_drive *ti = wo ? wo->drive : NULL;
        CHECK(st == WT_OK && ti && strcmp(ti->body, wt__shape_names[bs.shape]) == 0 &&
                  strcmp(ti->wall_motion, "displaced_volume") == 0,
              "a %s drives the wall: %s", wt__shape_names[bs.shape], pg.err.message);
        umax[shape] = ti ? ti->max_wall_displacement : NAN;
        plen[shape] = ti ? ti->profile_length : NAN;
        nu = wo && wo->n_stations ? wo->n_t : 0;
        u0[shape] = calloc(nu ? nu : 1, sizeof(double));
        for (size_t i = 0; i < nu; i++) u0[shape][i] = wo->stations[0].u[i];
        wt__waves_out_free(wo);
        wt_case_free(cc);
        wt__body_free(body);
    }
    double rp = 0.125 * IN, a = 0.125 * IN;
    {   /* the flat face with the seed's wall motion: the bore moves out to the body's radius */
        wt_body_spec bs;
        memset(&bs, 0, sizeof bs);
        bs.shape = WT_SHAPE_CYLINDER;
        bs.diameter = 0.25 * IN;
        bs.length = 0.25 * IN;
        bs.mass = NAN;
        bs.density = 8000;
        wt_body *body = NULL;
        wt__body_create(&bs, &body, NULL);
        json_t *dn = json_deep_copy(doc);
        json_object_set_new(json_object_get(dn, "waves"), "wall_motion", json_string("nose_radius"));
        wt_case *cc = NULL;
        wt_case_from_json(dn, &cc, &e);
        wt_waves_out *wo = NULL;
        wt_progress_init(&pg);
        wt_status st = cc && body ? wt__waves_run_trajectory(cc->waves, &trj, body, &pg, &wo) : WT_EINVAL;
        const wt_waves_drive *ti = wo ? wo->drive : NULL;
        CHECK(st == WT_OK && ti && strcmp(ti->wall_motion, "nose_radius") == 0, "wall_motion nose_radius runs: %s",
              pg.err.message);
        CHECK_REL(ti ? ti->max_wall_displacement : NAN, a, 1e-12,
                  "nose_radius: the wall moves out by the body's radius a = sqrt(A / pi)");
        wt__waves_out_free(wo);
        wt_case_free(cc);
        json_decref(dn);
        wt__body_free(body);
    }
    CHECK_REL(umax[0], a * a / (2 * rp), 1e-12, "flat face: the wall takes the body's whole section at once, a^2 / (2 r_p)");
    CHECK_REL(umax[1], a * a / (2 * rp), 1e-12, "cut cylinder: the full section behind the cut, a^2 / (2 r_p)");
    CHECK_REL(plen[1], 0.25 * IN, 1e-12, "cut cylinder: its profile runs along its length");
    CHECK_REL(umax[2], umax[1], 2e-4, "mesh of the cut cylinder: the same largest section (%.6g m)", umax[2]);
    CHECK_REL(plen[2], plen[1], 1e-6, "mesh of the cut cylinder: the same profile length (support function)");
    double du = 0, upk = 0;
    for (size_t i = 0; i < nu; i++) {
        du = fmax(du, fabs(u0[2][i] - u0[1][i]));
        upk = fmax(upk, fabs(u0[1][i]));
    }
    CHECK(upk > 0 && du < 2e-3 * upk, "mesh sections = closed-form wedge sections: wall histories agree to %.1e of the peak",
          du / upk);
    for (int i = 0; i < 3; i++) free(u0[i]);
    wt_mesh_free(tess);
    wt__traj_clear(&trj);
    struct { const char *key, *value, *path; int delete_projectile; } bad[] = {
        {"load", "{\"kind\": \"pressure\", \"amplitude\": 1, \"history\": [[0, 1]]}", "/waves/load", 0},
        {"footprint", "[0.01, 0.02]", "/waves/footprint", 0},
        {"entry", "1.0", "/waves/entry", 0},
        {"source", "\"nowhere\"", "/waves/source", 0},
        {"wall_motion", "\"piston\"", "/waves/wall_motion", 0},
        {NULL, NULL, "/waves", 1},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        json_t *db = json_deep_copy(doc);
        if (bad[i].key) json_object_set_new(json_object_get(db, "waves"), bad[i].key, json_loads(bad[i].value, JSON_DECODE_ANY, &je));
        if (bad[i].delete_projectile) {
            json_object_del(db, "projectile");
            json_object_del(db, "impact");
            json_object_del(db, "target");
        }
        wt_error eb = {0};
        wt_case *cb = NULL;
        wt_status st = wt_case_from_json(db, &cb, &eb);
        CHECK(st != WT_OK && strcmp(eb.path, bad[i].path) == 0, "coupled case: %s rejected at %s (%s)",
              bad[i].key ? bad[i].key : "no projectile", eb.path, eb.message);
        wt_case_free(cb);
        json_decref(db);
    }
    json_t *dp = json_loads("{\"waves\": {\"model\": \"plane_strain\", \"source\": \"trajectory\", \"r_inner\": \"1 cm\","
                            " \"r_outer\": \"5 cm\", \"material\": {\"E\": \"1 MPa\", \"density\": 1000, \"poisson\": 0.4},"
                            " \"load\": {\"kind\": \"pressure\", \"amplitude\": 1, \"history\": [[0, 1]]},"
                            " \"stations\": [{\"r\": \"1 cm\"}], \"duration\": \"1 ms\"}}", 0, &je);
    wt_error ep = {0};
    CHECK(wt_case_from_json(dp, &c, &ep) == WT_EINVAL && strcmp(ep.path, "/waves/source") == 0,
          "source on a plane model rejected (%s)", ep.path);
    json_decref(dp);
    json_decref(doc);
}

int main(void)
{
    wt_init();
    test_speeds();
    test_secular();
    test_roots_scan_independent();
    test_plane_limit();
    test_modes();
    test_static();
    test_transient();
    test_influence();
    test_moving_and_track();
    test_viscoelastic();
    test_errors();
    test_dispatch();
    test_trajectory_case();
    return check_done();
}
