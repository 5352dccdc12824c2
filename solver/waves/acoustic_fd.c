/* acoustic_fd.c - finite-difference solution of the acoustic disk (seed appendix J section 3,
 * Eq. (13)-(17)), the independent check of the modal solution in acoustic.c.
 *
 * Interior grid (Eq. (14)): r_i = i d_r, i = 1..n_r, d_r = r_d/(n_r + 1); z_j = j d_z, j = 1..n_z,
 * d_z = h/(n_z + 1), z from the excited face (the seed puts its origin on the other face; the
 * stencils are the same). The Laplacian is the central difference of Eq. (15a) with
 * alpha_1,2 = 1/d_r^2 +- 1/(2 r_i d_r), alpha_3 = -2 (1/d_r^2 + 1/d_z^2), alpha_4 = 1/d_z^2, and the
 * boundary rows of Eq. (15b)-(15i) follow from the ghost values: p_0j = p_1j on the axis
 * (Eq. (13a)), p = 0 on the rim (13b), p_i,nz+1 = p_i,nz on a rigid back face (13c) or 0 on a free
 * one, and on the excited face p_i0 = amp f(t) over the footprint (prescribed pressure) or
 * p_i0 = p_i1 + d_z rho a(t) (prescribed acceleration, dp/dz = -rho a), p_i0 = 0 outside it
 * (13d). Time: the first-order system (17) p' = q, q' = c^2 (L p + b) + nu~ (L q + b'),
 * integrated by the fixed-step classical Runge-Kutta method of GSL odeiv2 ("Kutta-Runge").
 * The seed's (17) drops the nu~ b' term; it is kept here so that the damped scheme is
 * consistent with (A12) on the boundary too.
 */
#include "waves/acoustic.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct fd_ctx {
    const wt_acoustic_spec *s;
    const wt_waves_history *h;
    int nr, nz;
    double dr, dz;
    double *a1, *a2; /* per i */
    unsigned char *foot; /* per i: on the footprint */
} fd_ctx;

/* y = L p + b(t), b the excited-face ghost values (add_b) taken from f (deriv 0) or f' (deriv 1) */
static void lap(const fd_ctx *c, const double *p, double t, double *y, int deriv, int add_b)
{
    const wt_acoustic_spec *s = c->s;
    int nr = c->nr, nz = c->nz;
    double a3 = -2.0 * (1.0 / (c->dr * c->dr) + 1.0 / (c->dz * c->dz)), a4 = 1.0 / (c->dz * c->dz);
    double fb = deriv ? wt__waves_history_slope(c->h, t) : wt__waves_history_eval(c->h, t);
    for (int i = 0; i < nr; i++)
        for (int j = 0; j < nz; j++) {
            const double *pi = p + (size_t)i * nz;
            double v = a3 * pi[j];
            v += c->a1[i] * (i + 1 < nr ? p[(size_t)(i + 1) * nz + j] : 0.0);
            v += c->a2[i] * (i > 0 ? p[(size_t)(i - 1) * nz + j] : pi[j]);
            v += a4 * (j + 1 < nz ? pi[j + 1] : (s->back_free ? 0.0 : pi[j]));
            double g; /* ghost on the excited face */
            if (j > 0) g = pi[j - 1];
            else if (!c->foot[i]) g = 0.0;
            else if (s->kind == WT_AC_PRESSURE) g = add_b ? s->amp * fb : 0.0;
            else g = pi[0] + (add_b ? c->dz * s->rho * s->amp * fb : 0.0);
            v += a4 * g;
            y[(size_t)i * nz + j] = v;
        }
}

static int rhs(double t, const double y[], double dydt[], void *params)
{
    fd_ctx *c = params;
    size_t n = (size_t)c->nr * c->nz;
    const double *p = y, *q = y + n;
    double *dp = dydt, *dq = dydt + n, cb2 = c->s->c_b * c->s->c_b;
    memcpy(dp, q, sizeof(double) * n);
    lap(c, p, t, dq, 0, 1);
    for (size_t i = 0; i < n; i++) dq[i] *= cb2;
    return GSL_SUCCESS;
}

typedef struct fd_sys {
    fd_ctx c;
    double *scratch;
} fd_sys;

static int rhs_visc(double t, const double y[], double dydt[], void *params)
{
    fd_sys *fs = params;
    fd_ctx *c = &fs->c;
    size_t n = (size_t)c->nr * c->nz;
    rhs(t, y, dydt, c);
    lap(c, y + n, t, fs->scratch, 1, 1);
    for (size_t i = 0; i < n; i++) dydt[n + i] += c->s->visc * fs->scratch[i];
    return GSL_SUCCESS;
}

static int rhs_plain(double t, const double y[], double dydt[], void *params)
{
    fd_sys *fs = params;
    return rhs(t, y, dydt, &fs->c);
}

/* bilinear interpolation of p at (r, z), boundary values included */
static double interp(const fd_ctx *c, const double *p, double t, double r, double z)
{
    const wt_acoustic_spec *s = c->s;
    int nr = c->nr, nz = c->nz;
    double u = r / c->dr, v = z / c->dz;
    int i0 = (int)floor(u), j0 = (int)floor(v);
    if (i0 > nr) i0 = nr;
    if (j0 > nz) j0 = nz;
    double wu = u - i0, wv = v - j0, val = 0, fb = wt__waves_history_eval(c->h, t);
    for (int di = 0; di < 2; di++)
        for (int dj = 0; dj < 2; dj++) {
            int i = i0 + di, j = j0 + dj;
            double w = (di ? wu : 1 - wu) * (dj ? wv : 1 - wv);
            if (w == 0) continue;
            int ii = i == 0 ? 1 : i; /* axis ghost */
            double pv;
            if (ii > nr) pv = 0.0;
            else if (j == 0) {
                int foot = c->foot[ii - 1];
                if (!foot) pv = 0.0;
                else if (s->kind == WT_AC_PRESSURE) pv = s->amp * fb;
                else pv = p[(size_t)(ii - 1) * nz] + c->dz * s->rho * s->amp * fb;
            } else if (j > nz) pv = s->back_free ? 0.0 : p[(size_t)(ii - 1) * nz + nz - 1];
            else pv = p[(size_t)(ii - 1) * nz + j - 1];
            val += w * pv;
        }
    return val;
}

wt_status wt__acoustic_fd(const wt_acoustic_spec *s, const wt_waves_history *h, int nst, const double *r,
                         const double *z, int nt, const double *t, double *out, long *steps, wt_progress *pg)
{
    if (!(s->rho > 0 && s->c_b > 0 && s->h > 0 && s->r_d > 0 && s->r_p > 0 && s->r_p <= s->r_d && s->visc >= 0) ||
        s->n_r < 2 || s->n_z < 2 || (long)s->n_r * s->n_z > 4000000 || nst < 1 || nt < 1 || !(t[0] >= 0))
        return WT_EINVAL;
    for (int i = 1; i < nt; i++)
        if (!(t[i] > t[i - 1])) return WT_EINVAL;
    fd_sys fs = {{.s = s, .h = h, .nr = s->n_r, .nz = s->n_z}, NULL};
    fd_ctx *c = &fs.c;
    c->dr = s->r_d / (s->n_r + 1);
    c->dz = s->h / (s->n_z + 1);
    size_t n = (size_t)s->n_r * s->n_z;
    c->a1 = malloc(sizeof(double) * s->n_r);
    c->a2 = malloc(sizeof(double) * s->n_r);
    c->foot = malloc(s->n_r);
    fs.scratch = malloc(sizeof(double) * n);
    double *y = calloc(2 * n, sizeof(double));
    gsl_odeiv2_step *stp = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk4, 2 * n);
    double *yerr = malloc(sizeof(double) * 2 * n);
    wt_status st = WT_OK;
    if (!c->a1 || !c->a2 || !c->foot || !fs.scratch || !y || !stp || !yerr) {
        st = WT_ENOMEM;
        goto done;
    }
    for (int i = 0; i < s->n_r; i++) {
        double ri = (i + 1) * c->dr;
        c->a1[i] = 1.0 / (c->dr * c->dr) + 1.0 / (2 * ri * c->dr);
        c->a2[i] = 1.0 / (c->dr * c->dr) - 1.0 / (2 * ri * c->dr);
        c->foot[i] = ri <= s->r_p * (1 + 1e-12);
    }
    /* stable step: spectral radius of the Laplacian ~ 4/d_r^2 + 4/d_z^2 */
    double lmax = 4.0 / (c->dr * c->dr) + 4.0 / (c->dz * c->dz);
    double dtw = 2.0 / (s->c_b * sqrt(lmax)), dtv = s->visc > 0 ? 2.0 / (s->visc * lmax) : INFINITY;
    double dtmax = 0.9 * fmin(dtw, dtv);
    gsl_odeiv2_system sys = {s->visc > 0 ? rhs_visc : rhs_plain, NULL, 2 * n, &fs};
    double tc = 0.0;
    long nsteps = 0;
    for (int i = 0; i < nt; i++) {
        double span = t[i] - tc;
        if (span > 0) {
            long k = (long)ceil(span / dtmax);
            double dt = span / k;
            for (long q = 0; q < k; q++) {
                if (gsl_odeiv2_step_apply(stp, tc, dt, y, yerr, NULL, NULL, &sys)) {
                    st = WT_ESOLVER;
                    goto done;
                }
                tc += dt;
                nsteps++;
            }
            tc = t[i];
        }
        for (int k2 = 0; k2 < nst; k2++) out[k2 * nt + i] = interp(c, y, tc, r[k2], z[k2]);
        if ((st = wt_progress_check(pg))) goto done;
    }
    if (steps) *steps = nsteps;
done:
    free(c->a1);
    free(c->a2);
    free(c->foot);
    free(fs.scratch);
    free(y);
    free(yerr);
    if (stp) gsl_odeiv2_step_free(stp);
    return st;
}
