/* test_waves_circ.c - the circumferentially inhomogeneous plane-strain cylinder (solver/waves/circ.c):
 * the exact Duhamel integrals it uses (waves_history.c) against quadrature, the homogeneous
 * asymmetric modes against a 1-D finite-element eigenproblem, the homogeneous limit against Lame,
 * the static Galerkin solution against the 2-D finite elements of tests/lib/wt_fe2d.c, the mixed
 * boundary conditions (waves_plane.c) on the same cylinder, errors. */
#include "check.h"
#include "waves/fe2d.h"
#include "waves/circ.h"
#include "waves/waves_plane.h"

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdlib.h>

static const double TH[4] = {0, 1e-6, 9e-6, 10e-6}, FH[4] = {0, 1, 1, 0};

typedef struct { const wt_waves_history *h; double w, zeta, t; } dq;
static double gfun(double w, double zeta, double tau)
{
    double wd = w * sqrt(fabs(1 - zeta * zeta)), e = exp(-zeta * w * tau);
    return zeta < 1 ? e * sin(wd * tau) / wd : e * sinh(wd * tau) / wd;
}
static double hist_slope(const wt_waves_history *h, double t)
{
    for (size_t i = 0; i + 1 < h->n; i++)
        if (t >= h->t[i] && t < h->t[i + 1]) return (h->f[i + 1] - h->f[i]) / (h->t[i + 1] - h->t[i]);
    return 0;
}
/* y = f + z, z'' + 2 zeta w z' + w^2 z = -(2 zeta w f' + w^2 f) */
static double integrand(double tau, void *p)
{
    dq *q = p;
    return gfun(q->w, q->zeta, q->t - tau) * (2 * q->zeta * q->w * hist_slope(q->h, tau) + q->w * q->w * wt__waves_history_eval(q->h, tau));
}
static double duhamel_quad(const wt_waves_history *h, double w, double zeta, double t)
{
    dq q = {h, w, zeta, t};
    gsl_function F = {integrand, &q};
    gsl_integration_workspace *ws = gsl_integration_workspace_alloc(2000);
    double pts[6], res = 0, err;
    int np = 0;
    pts[np++] = 0;
    for (size_t i = 1; i < h->n && h->t[i] < t; i++) pts[np++] = h->t[i];
    pts[np++] = t;
    gsl_integration_qagp(&F, pts, np, 1e-16, 1e-11, 2000, ws, &res, &err);
    gsl_integration_workspace_free(ws);
    return wt__waves_history_eval(h, t) - res;
}

/* The modal coordinate circ.c uses: the response to f'' of y'' + 2 zeta w y' + w^2 y, i.e. the
 * second derivative of the response to f (wt__osc_response), at one time. */
static double modal(const wt_waves_history *h, double w, double zeta, double t)
{
    double ydd;
    if (wt__osc_response(h, w, zeta, &t, 1, NULL, NULL, &ydd, NULL) != WT_OK) return NAN;
    return ydd;
}

/* 1-D quadratic finite elements for harmonic n of the homogeneous cylinder (mu = 1, rho = 1) */
static void fe1d_freqs(int n, double r0, double r1, double beta, int ne, int nev, double *w)
{
    int nn = 2 * ne + 1, nd = 2 * nn;
    gsl_matrix *K = gsl_matrix_calloc(nd, nd), *M = gsl_matrix_calloc(nd, nd), *V = gsl_matrix_alloc(nd, nd);
    gsl_vector *ev = gsl_vector_alloc(nd);
    static const double gx[3] = {-0.7745966692414834, 0, 0.7745966692414834}, gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
    for (int e = 0; e < ne; e++) {
        double a = r0 + (r1 - r0) * e / ne, b = r0 + (r1 - r0) * (e + 1) / ne, J = 0.5 * (b - a);
        for (int g = 0; g < 3; g++) {
            double x = gx[g], r = 0.5 * (a + b) + J * x, N[3] = {0.5 * x * (x - 1), 1 - x * x, 0.5 * x * (x + 1)},
                   D[3] = {(x - 0.5) / J, -2 * x / J, (x + 0.5) / J}, wq = gw[g] * J * r;
            double B[3][6] = {{0}}; /* e_rr, e_tt, gamma for dofs (U_k, V_k) */
            for (int k = 0; k < 3; k++) {
                B[0][2 * k] = D[k];
                B[1][2 * k] = N[k] / r;
                B[1][2 * k + 1] = n * N[k] / r;
                B[2][2 * k] = -n * N[k] / r;
                B[2][2 * k + 1] = D[k] - N[k] / r;
            }
            for (int i = 0; i < 6; i++)
                for (int j = 0; j < 6; j++) {
                    double v = beta * (B[0][i] + B[1][i]) * (B[0][j] + B[1][j]) + 2 * (B[0][i] * B[0][j] + B[1][i] * B[1][j]) + B[2][i] * B[2][j];
                    int I = 2 * (2 * e) + i, Jj = 2 * (2 * e) + j;
                    *gsl_matrix_ptr(K, I, Jj) += wq * v;
                    if (i % 2 == j % 2) *gsl_matrix_ptr(M, I, Jj) += wq * N[i / 2] * N[j / 2];
                }
        }
    }
    if (n == 0) /* V decouples (torsion): pin it */
        for (int i = 1; i < nd; i += 2) {
            for (int j = 0; j < nd; j++) gsl_matrix_set(K, i, j, 0), gsl_matrix_set(K, j, i, 0), gsl_matrix_set(M, i, j, 0), gsl_matrix_set(M, j, i, 0);
            gsl_matrix_set(K, i, i, 1e30);
            gsl_matrix_set(M, i, i, 1);
        }
    gsl_eigen_gensymmv_workspace *ws = gsl_eigen_gensymmv_alloc(nd);
    gsl_eigen_gensymmv(K, M, ev, V, ws);
    gsl_eigen_gensymmv_sort(ev, V, GSL_EIGEN_SORT_VAL_ASC);
    int skip = n == 1; /* rigid translation */
    for (int i = 0; i < nev; i++) w[i] = sqrt(gsl_vector_get(ev, i + skip));
    gsl_eigen_gensymmv_free(ws);
    gsl_matrix_free(K), gsl_matrix_free(M), gsl_matrix_free(V), gsl_vector_free(ev);
}

int main(void)
{
    gsl_set_error_handler_off();
    wt_waves_history h = {4, (double *)TH, (double *)FH};
    /* 1. exact modal response of the piecewise-linear load */
    double w = 2 * M_PI * 61e3;
    for (int k = 0; k < 3; k++) {
        double t = (k == 0 ? 0.6 : k == 1 ? 9.4 : 37.0) * 1e-6;
        CHECK_ABS(modal(&h, w, 0.0, t), duhamel_quad(&h, w, 0.0, t), 1e-9, "Duhamel sum = quadrature, zeta 0, t = %.1f us", t * 1e6);
        CHECK_ABS(modal(&h, w, 0.3, t), duhamel_quad(&h, w, 0.3, t), 1e-9, "damped (zeta 0.3) response = quadrature, t = %.1f us", t * 1e6);
        CHECK_ABS(modal(&h, w, 2.5, t), duhamel_quad(&h, w, 2.5, t), 1e-9, "overdamped (zeta 2.5) response = quadrature, t = %.1f us", t * 1e6);
    }
    CHECK_ABS(modal(&h, 0.0, 0.0, 5e-6), 1.0, 1e-12, "omega = 0: response is f itself");
    double tj[3] = {0, 0, 2e-6}, fj[3] = {0, 0.7, 0.7};
    wt_waves_history hj = {3, tj, fj};
    CHECK_ABS(modal(&hj, w, 0.0, 1e-6), 0.7 * cos(w * 1e-6), 1e-12, "a jump at t0 responds as cos(omega t)");
    CHECK_ABS(wt__waves_history_eval(&h, 0.5e-6), 0.5, 1e-12, "history interpolates linearly");
    CHECK_ABS(wt__waves_history_eval(&h, 11e-6), 0.0, 0, "history is zero after its last point");

    /* 2. homogeneous asymmetric modes vs 1-D finite elements (appendix M material) */
    double E = 3.1e8, nu = 0.48, rho = 930, rp = 0.00635, ro = 0.0762;
    double mu = E / (2 * (1 + nu)), lam = E * nu / ((1 + nu) * (1 - 2 * nu)), cs = sqrt(mu / rho);
    int ns[3] = {0, 2, 5};
    for (int k = 0; k < 3; k++) {
        double wa[12], wf[12];
        CHECK_STATUS(wt__circ_homog_freqs(ns[k], rp, ro, cs, lam / mu, 12, wa), WT_OK, "modes of order %d found", ns[k]);
        fe1d_freqs(ns[k], rp, ro, lam / mu, 160, 12, wf);
        double worst = 0;
        for (int i = 0; i < 12; i++) worst = fmax(worst, fabs(wa[i] / cs - wf[i]) / wf[i]);
        CHECK(worst < 2e-5, "order %d: first 12 frequencies = 1-D FE within 2e-5 (worst %.2e), none missed", ns[k], worst);
    }
    {
        double w0[1];
        wt__circ_homog_freqs(0, rp, ro, cs, lam / mu, 1, w0);
        CHECK_REL(w0[0] / (2 * M_PI), 6.1e3, 0.01, "axisymmetric fundamental %.0f Hz = 6.1 kHz (appendix M)", w0[0] / (2 * M_PI));
    }

    /* 3. homogeneous cylinder: Lame statics, uncoupled spectrum */
    wt_circ_spec s;
    wt__circ_spec_default(&s);
    s.n_radial = 20;
    wt_circ *c = NULL;
    wt_error err = {0};
    CHECK_STATUS(wt__circ_create(&s, &c, NULL, &err), WT_OK, "homogeneous model builds");
    double o[WT_CIRC_NF], d = ro * ro - rp * rp;
    wt__circ_static(c, rp, 0.7, o);
    double u_lame = rp * rp / d * (rp / (2 * (lam + mu)) + ro * ro / (2 * mu * rp));
    CHECK_REL(o[0], u_lame, 1e-9, "static bore displacement = Lame %.5e m", u_lame);
    CHECK_REL(o[6], (ro * ro + rp * rp) / d, 1e-8, "static bore hoop stress = Lame (r_o^2 + r_p^2)/(r_o^2 - r_p^2)");
    CHECK_ABS(o[2], -1.0, 1e-8, "static sigma_rr = -p0 at the bore");
    int nc, nh;
    const double *fc = wt__circ_coupled_freqs(c, &nc), *fh = wt__circ_mode_freqs(c, 0, &nh);
    CHECK(nc == 20 && nh == 20, "homogeneous: 20 coupled modes");
    CHECK_REL(fc[5], fh[5], 1e-9, "homogeneous: coupled = uncoupled frequencies (K = omega^2 M)");
    /* transient: long after the pulse the static part is gone and the bore rings freely; the
     * response at 5 us during the plateau is below the static value */
    double t5[2] = {5e-6, 30e-6}, *oh[WT_CIRC_NF], buf[WT_CIRC_NF][2];
    for (int k = 0; k < WT_CIRC_NF; k++) oh[k] = buf[k];
    CHECK_STATUS(wt__circ_history(c, &h, rp, 0, t5, 2, oh), WT_OK, "homogeneous history");
    CHECK(buf[0][0] > 0 && buf[0][0] < u_lame, "u(r_p, 5 us) = %.3e in (0, static)", buf[0][0]);
    CHECK_ABS(buf[2][0], -1.0, 1e-6, "sigma_rr(r_p, 5 us) = -p0 f exactly (static-dynamic superposition)");
    /* mixed conditions: prescribed velocity then release, on the same cylinder's axisymmetric
     * modes (waves_plane.c) */
    double tv[3] = {0, 1e-6, 40e-6}, fv[3] = {0, 2.0, 2.0};
    wt_waves_history vel = {3, tv, fv};
    double tm[3] = {10e-6, 20e-6, 35e-6}, bm[3][3], pb[3];
    wt_radial_layer_def lay = {ro, E, rho, nu};
    wt_radial_def rd = {WT_RADIAL_PLANE_STRAIN, WT_INNER_TRACTION, WT_OUTER_FREE, rp, 1, &lay, 0.0};
    wt_radial *rad = NULL;
    CHECK_STATUS(wt__radial_create(&rd, &rad, &err), WT_OK, "plane-strain cylinder for the mixed conditions");
    wt_radial_hist mh = {rp, bm[0], NULL, bm[2], NULL, NULL, NULL};
    wt_radial_load vl = {WT_LOAD_RADIAL_VELOCITY, 1.0, &vel, 0, 0, 0, WT_SLS_EXACT};
    CHECK_STATUS(wt__radial_mixed(rad, &vl, 23e-6, 0.02e-6, 80, tm, 3, &mh, 1, pb, NULL), WT_OK, "mixed problem solves");
    CHECK_REL(bm[0][0], 2.0 * (10e-6 - 0.5e-6), 2e-3, "bore follows the prescribed motion (10 us)");
    CHECK_REL(bm[0][1], 2.0 * (20e-6 - 0.5e-6), 2e-3, "bore follows the prescribed motion (20 us)");
    CHECK(pb[0] > 0 && pb[1] > 0, "pushing needs a positive bore pressure (%.3g, %.3g Pa)", pb[0], pb[1]);
    CHECK_ABS(pb[2], 0.0, 0.0, "after release the bore pressure is zero");
    CHECK_ABS(bm[2][2] / pb[0], 0.0, 1e-3, "after release sigma_rr(r_p) vanishes");
    /* the same modes as the Galerkin model's n = 0 harmonic */
    wt_circ_spec s80 = s;
    s80.n_radial = 80;
    wt_circ *c80 = NULL;
    wt__circ_create(&s80, &c80, NULL, &err);
    const double *f80 = wt__circ_mode_freqs(c80, 0, &nh);
    CHECK(nh == 80 && fabs(f80[79] - wt__radial_omega(rad, 79) / (2 * M_PI)) <= 1e-12 * f80[79],
          "Galerkin n = 0 trial functions are the plane-strain modes (80th: %.6g Hz)", f80[79]);
    wt__circ_free(c80);
    wt_radial_hist mh2 = mh;
    wt_radial_load dl = vl;
    dl.kind = WT_LOAD_RADIAL_DISPLACEMENT;
    CHECK_STATUS(wt__radial_mixed(rad, &dl, 23e-6, 0.0, 80, tm, 3, &mh2, 1, pb, NULL), WT_EINVAL, "mixed: zero step rejected");
    wt__radial_free(rad);
    rd.inner = WT_INNER_DISPLACEMENT;
    wt__radial_create(&rd, &rad, &err);
    CHECK_STATUS(wt__radial_mixed(rad, &vl, 23e-6, 0.02e-6, 80, tm, 3, &mh, 1, pb, NULL), WT_EINVAL,
                 "mixed conditions need the modes of a traction-free bore");
    wt__radial_free(rad);

    /* 4. inhomogeneous statics vs 2-D finite elements */
    wt_circ_spec si = s;
    si.n_radial = 40;
    si.n_harm = 5;
    si.n_cos = 1;
    si.cos_order[0] = 2;
    si.cos_coef[0] = 0.5;
    si.enrich = 1;
    si.keep_m1 = 1;
    wt_circ *ci = NULL;
    CHECK_STATUS(wt__circ_create(&si, &ci, NULL, &err), WT_OK, "E(theta) = E0 (1 + 0.5 cos 2 theta) builds");
    wt_fe2d_spec fs = {.geom = WT_FE_POLAR, .a0 = rp, .a1 = ro, .b0 = 0, .b1 = M_PI / 2, .na = 30, .nb = 12, .grade = 20,
                    .E = E, .nu = nu, .rho = rho, .ncos = 1, .order = {2}, .coef = {0.5}, .fix_v_b0 = 1, .fix_v_b1 = 1};
    wt_fe2d *fe = wt__fe2d_create(&fs);
    int nd = wt__fe2d_ndof(fe), nna, nnb;
    double *F = calloc(nd, sizeof(double)), *u = calloc(nd, sizeof(double));
    wt__fe2d_pressure_a0(fe, 1.0, F);
    CHECK(wt__fe2d_static(fe, F, u) == 0, "2-D FE static solve");
    wt__fe2d_nodes(fe, &nna, &nnb);
    for (int k = 0; k < 3; k++) {
        double th = k * M_PI / 4, of[7];
        wt__circ_static(ci, rp, th, o);
        wt__fe2d_fields(fe, u, 0, k * (nnb - 1) / 2, 1.0, of);
        CHECK_REL(o[0], of[0], 0.01, "static u(r_p, %.0f deg) Galerkin %.4e = FE %.4e within 1%%", th * 180 / M_PI, o[0], of[0]);
        CHECK_ABS(o[6], of[6], 0.03, "static sigma_tt(r_p, %.0f deg) Galerkin %.3f = FE %.3f within 0.03 p0", th * 180 / M_PI, o[6], of[6]);
    }
    wt__circ_static(ci, 2 * rp, 0.3, o);
    double o2[WT_CIRC_NF];
    wt__circ_static(ci, 2 * rp, M_PI - 0.3, o2);
    CHECK_REL(o[0], o2[0], 1e-12, "static field symmetric about theta = pi/2");
    free(F);
    free(u);
    wt__fe2d_free(fe);
    wt__circ_free(ci);
    wt__circ_free(c);

    /* 5. errors */
    wt_circ_spec b = s;
    b.nu = 0.5;
    CHECK_STATUS(wt__circ_create(&b, &c, NULL, &err), WT_EINVAL, "nu = 0.5 rejected");
    CHECK(c == NULL, "no model on error");
    b = s;
    b.n_cos = 2;
    b.cos_order[0] = 2, b.cos_coef[0] = 0.6, b.cos_order[1] = 4, b.cos_coef[1] = -0.5;
    CHECK_STATUS(wt__circ_create(&b, &c, NULL, &err), WT_ERANGE, "sum |c_l| >= 1 rejected (E would vanish)");
    b = s;
    b.n_cos = 1, b.cos_order[0] = 0, b.cos_coef[0] = 0.1;
    CHECK_STATUS(wt__circ_create(&b, &c, NULL, &err), WT_EINVAL, "order 0 rejected");
    b = s;
    b.r_outer = b.r_inner;
    CHECK_STATUS(wt__circ_create(&b, &c, NULL, &err), WT_EINVAL, "r_outer <= r_inner rejected");
    CHECK_STATUS(wt__circ_homog_freqs(-1, rp, ro, cs, 24, 3, (double[3]){0}), WT_EINVAL, "negative order rejected");
    atomic_int cancel = 1;
    wt_progress pg;
    wt_progress_init(&pg);
    pg.cancel = &cancel;
    CHECK_STATUS(wt__circ_create(&s, &c, &pg, &err), WT_ECANCELED, "cancel flag stops the build");
    return check_done();
}
