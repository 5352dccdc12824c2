/* axisym_modes.c - eigenfrequencies and eigenfunctions of the finite hollow cylinder (seed
 * appendix F, Eq. B1-B4; appendix K section 2a, Eq. 11-16; modal norms of Eq. 2-23b).
 *
 * For each axial wave number k = m pi / l the free-free radial problem M_e(omega) C = 0 (B2) is
 * solved: the secular function det M_e is evaluated in a basis analytic in omega^2 (see
 * axisym_basis.c), so that it is continuous through the cut-offs k cd and k cs where the seed
 * switches J/Y to I/K, and every sign change brackets a root. The scan grid is uniform in the
 * radial wave numbers p and q (n_sub points per half wave across the wall), which is where the
 * roots are evenly spaced (near a cut-off they crowd in omega); a local minimum of the
 * reciprocal condition number without a sign change is searched (golden section) for a hidden
 * close pair or a double root. Roots are refined by Brent's method, the null vector of M_e comes
 * from its SVD, and the modal norm from the reciprocity identity
 *     rho int |Phi|^2 dV = - oint (Phi . dt/d omega^2 - t . dPhi/d omega^2) dA   (t: surface traction)
 * whose surface terms are exact (on a free surface t = 0, on a fixed one Phi = 0);
 * Gauss-Legendre quadrature is the fallback and the check.
 */
#include "axisym_impl.h"

#include <float.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

struct wt_axisym_modes {
    wt_axisym_geom geom;
    wt_axisym_lame lame;
    size_t n;
    wt_axisym_mode *mode;
};

wt_status wt__axisym_lame_of(const wt_axisym_geom *g, wt_axisym_lame *out, wt_error *err)
{
    if (!(g->r_inner > 0) || !(g->r_outer > g->r_inner) || !isfinite(g->r_outer))
        return wt_error_set(err, WT_ERANGE, "", "need 0 < r_inner < r_outer (got %g, %g m)", g->r_inner,
                            g->r_outer);
    if (!(g->length > 0) || !isfinite(g->length))
        return wt_error_set(err, WT_ERANGE, "", "length must be > 0 (got %g m)", g->length);
    if (!(g->E > 0) || !isfinite(g->E))
        return wt_error_set(err, WT_ERANGE, "", "E must be > 0 (got %g Pa)", g->E);
    if (!(g->nu > -1 && g->nu < 0.5))
        return wt_error_set(err, WT_ERANGE, "", "poisson must be in (-1, 0.5) (got %g)", g->nu);
    if (!(g->density > 0) || !isfinite(g->density))
        return wt_error_set(err, WT_ERANGE, "", "density must be > 0 (got %g kg/m3)", g->density);
    out->lambda = g->E * g->nu / ((1 + g->nu) * (1 - 2 * g->nu));
    out->mu = g->E / (2 * (1 + g->nu));
    out->rho = g->density;
    out->cd = sqrt((out->lambda + 2 * out->mu) / out->rho);
    out->cs = sqrt(out->mu / out->rho);
    return WT_OK;
}

/* ---- secular function ------------------------------------------------------------------------ */

typedef struct sec_ctx {
    const wt_axisym_geom *g;
    wt_axisym_lame L;
    double k;
} sec_ctx;

/* det M_e and (optionally) the reciprocal condition number of its column-normalised copy. */
static double secular(const sec_ctx *s, double omega, double *rcond)
{
    axi_dyn d;
    double m[4][4];
    wt__axi_dyn_init(s->g, &s->L, s->k, omega * omega, &d);
    wt__axi_dyn_matrix(s->g, &s->L, &d, m);
    double a[16];
    memcpy(a, m, sizeof a);
    gsl_matrix_view A = gsl_matrix_view_array(a, 4, 4);
    size_t pd[4];
    gsl_permutation perm = {4, pd};
    int signum = 1;
    gsl_linalg_LU_decomp(&A.matrix, &perm, &signum);
    double det = gsl_linalg_LU_det(&A.matrix, signum);
    if (rcond) {
        double b[16], v[16], sv[4], work[4];
        for (int j = 0; j < 4; j++) {
            double nrm = 0;
            for (int i = 0; i < 4; i++) nrm += m[i][j] * m[i][j];
            nrm = sqrt(nrm);
            for (int i = 0; i < 4; i++) b[4 * i + j] = nrm > 0 ? m[i][j] / nrm : 0.0;
        }
        gsl_matrix_view B = gsl_matrix_view_array(b, 4, 4);
        gsl_matrix_view V = gsl_matrix_view_array(v, 4, 4);
        gsl_vector_view S = gsl_vector_view_array(sv, 4);
        gsl_vector_view W = gsl_vector_view_array(work, 4);
        gsl_linalg_SV_decomp(&B.matrix, &V.matrix, &S.vector, &W.vector);
        *rcond = sv[0] > 0 ? sv[3] / sv[0] : 0.0;
    }
    return det;
}

double wt__axisym_secular(const wt_axisym_geom *g, double kz, double omega, double *rcond)
{
    sec_ctx s = {.g = g, .k = kz};
    if (wt__axisym_lame_of(g, &s.L, NULL) != WT_OK) return NAN;
    return secular(&s, omega, rcond);
}

static double brent_fn(double omega, void *p) { return secular(p, omega, NULL); }

static wt_status brent(const sec_ctx *s, double lo, double hi, double *root)
{
    gsl_function F = {brent_fn, (void *)s};
    gsl_root_fsolver *sv = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!sv) return WT_ENOMEM;
    int rc = gsl_root_fsolver_set(sv, &F, lo, hi);
    wt_status st = WT_ENOCONV;
    for (int it = 0; rc == GSL_SUCCESS && it < 200; it++) {
        rc = gsl_root_fsolver_iterate(sv);
        if (rc != GSL_SUCCESS) break;
        double a = gsl_root_fsolver_x_lower(sv), b = gsl_root_fsolver_x_upper(sv);
        if (gsl_root_test_interval(a, b, 0.0, 4 * DBL_EPSILON) == GSL_SUCCESS || b - a <= 0) {
            st = WT_OK;
            break;
        }
    }
    *root = gsl_root_fsolver_root(sv);
    gsl_root_fsolver_free(sv);
    return rc == GSL_SUCCESS ? st : WT_ESOLVER;
}

/* ---- root scan -------------------------------------------------------------------------------- */

typedef struct root_list {
    size_t n, cap;
    double *w;
    int *mult;
} root_list;

static wt_status push_root(root_list *rl, double w, int mult)
{
    if (rl->n == rl->cap) {
        size_t cap = rl->cap ? 2 * rl->cap : 32;
        double *nw = realloc(rl->w, cap * sizeof *nw);
        if (!nw) return WT_ENOMEM;
        rl->w = nw;
        int *nm = realloc(rl->mult, cap * sizeof *nm);
        if (!nm) return WT_ENOMEM;
        rl->mult = nm;
        rl->cap = cap;
    }
    rl->w[rl->n] = w;
    rl->mult[rl->n] = mult;
    rl->n++;
    return WT_OK;
}

typedef struct sample {
    double w, d, rc;
} sample;

static sample eval_sample(const sec_ctx *s, double w)
{
    sample x = {w, 0, 0};
    x.d = secular(s, w, &x.rc);
    return x;
}

static int opposite(double a, double b) { return (a < 0 && b > 0) || (a > 0 && b < 0); }

/* A local minimum of rcond at the middle of [a, c] with no sign change: golden-section search for
 * a hidden pair of roots (a sign change appears) or a double root (rcond vanishes). */
static wt_status split_pair(const sec_ctx *s, sample a, sample b, sample c, root_list *rl)
{
    const double gr = 0.38196601125010515;
    sample lo = a, hi = c, x = b;
    for (int it = 0; it < 200; it++) {
        if (x.rc < 1e-13) break;
        if (hi.w - lo.w <= 1e-13 * x.w) break;
        /* probe the larger sub-interval */
        double t = (x.w - lo.w > hi.w - x.w) ? x.w - gr * (x.w - lo.w) : x.w + gr * (hi.w - x.w);
        sample y = eval_sample(s, t);
        if (opposite(y.d, a.d)) { /* a pair: a..y and y..c */
            double r1, r2;
            wt_status st = brent(s, a.w, y.w, &r1);
            if (st == WT_OK) st = brent(s, y.w, c.w, &r2);
            if (st != WT_OK) return st;
            if ((st = push_root(rl, r1, 1)) != WT_OK) return st;
            return push_root(rl, r2, 1);
        }
        if (y.rc < x.rc) {
            if (y.w < x.w) hi = x; else lo = x;
            x = y;
        } else {
            if (y.w < x.w) lo = y; else hi = y;
        }
    }
    if (x.rc < 1e-9) { /* tangent zero: a double root, listed twice */
        wt_status st = push_root(rl, x.w, 2);
        if (st == WT_OK) st = push_root(rl, x.w, 2);
        return st;
    }
    return WT_OK;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The smallest omega > w of the grid omega_j = c sqrt(k^2 + (j dq)^2), j = 0, 1, ... */
static double next_on_grid(double w, double k, double c, double dq)
{
    double wc = c * k;
    if (w < wc) return wc;
    double q = sqrt(fmax(w * w / (c * c) - k * k, 0.0));
    double j = floor(q / dq * (1 + 1e-12)) + 1;
    double wn = c * sqrt(k * k + j * j * dq * dq);
    return wn > w ? wn : w * (1 + 1e-12);
}

wt_status wt__axisym_roots(const wt_axisym_geom *g, double kz, int n, int n_sub, double *omega, int *mult,
                          wt_error *err)
{
    sec_ctx s = {.g = g, .k = kz};
    wt_status st = wt__axisym_lame_of(g, &s.L, err);
    if (st != WT_OK) return st;
    if (!(kz > 0) || !isfinite(kz) || n <= 0)
        return wt_error_set(err, WT_EINVAL, "", "need kz > 0 and n > 0 (got %g, %d)", kz, n);
    if (n_sub <= 0) n_sub = 8;
    const double cd = s.L.cd, cs = s.L.cs;
    const double dq = M_PI / ((g->r_outer - g->r_inner) * n_sub);
    /* No axisymmetric mode of the free tube travels slower than about the Rayleigh speed
     * (~0.95 cs for nu = 0.48) or the bar speed; the scan starts well below both. */
    double w = 0.2 * kz * cs;
    root_list rl = {0, 0, NULL, NULL};
    sample s0 = eval_sample(&s, w), s1 = s0;
    int have_prev = 0;
    long guard = 0;
    st = WT_OK;
    for (;;) {
        if (++guard > 4000000L) {
            st = wt_error_set(err, WT_ENOCONV, "", "root scan for kz = %g did not find %d roots", kz, n);
            break;
        }
        /* next point: the nearest of a uniform step and the next points of the grids uniform
         * in q and p, which start exactly at the cut-offs (roots crowd just above them) */
        double wn = w + cs * dq;
        wn = fmin(wn, next_on_grid(w, kz, cs, dq));
        wn = fmin(wn, next_on_grid(w, kz, cd, dq));
        sample s2 = eval_sample(&s, wn);
        if (opposite(s1.d, s2.d)) {
            double r;
            if ((st = brent(&s, s1.w, s2.w, &r)) != WT_OK) {
                wt_error_set(err, st, "", "Brent refinement failed near %g rad/s (kz = %g)", s1.w, kz);
                break;
            }
            if ((st = push_root(&rl, r, 1)) != WT_OK) break;
        } else if (have_prev && s1.rc < s0.rc && s1.rc < s2.rc && !opposite(s0.d, s1.d)) {
            if ((st = split_pair(&s, s0, s1, s2, &rl)) != WT_OK) {
                wt_error_set(err, st, "", "close-pair search failed near %g rad/s (kz = %g)", s1.w, kz);
                break;
            }
        }
        s0 = s1;
        s1 = s2;
        have_prev = 1;
        w = s2.w;
        if (rl.n >= (size_t)n) {
            /* every root below w is known once the scan has passed the n-th one */
            double *tmp = malloc(rl.n * sizeof *tmp);
            if (!tmp) { st = WT_ENOMEM; break; }
            memcpy(tmp, rl.w, rl.n * sizeof *tmp);
            qsort(tmp, rl.n, sizeof *tmp, cmp_double);
            double nth = tmp[n - 1];
            free(tmp);
            if (s0.w > nth) break;
        }
    }
    if (st == WT_OK) {
        /* sort roots (carrying multiplicities) */
        for (size_t i = 1; i < rl.n; i++)
            for (size_t j = i; j > 0 && rl.w[j - 1] > rl.w[j]; j--) {
                double t = rl.w[j]; rl.w[j] = rl.w[j - 1]; rl.w[j - 1] = t;
                int tm = rl.mult[j]; rl.mult[j] = rl.mult[j - 1]; rl.mult[j - 1] = tm;
            }
        for (int i = 0; i < n; i++) {
            omega[i] = rl.w[i];
            if (mult) mult[i] = rl.mult[i];
        }
    }
    free(rl.w);
    free(rl.mult);
    return st;
}

/* ---- mode shapes and norms ------------------------------------------------------------------- */

void wt__axisym_mode_radial(const wt_axisym_geom *g, const wt_axisym_mode *mo, double r, double out[6])
{
    wt_axisym_lame L;
    if (wt__axisym_lame_of(g, &L, NULL) != WT_OK) {
        for (int i = 0; i < 6; i++) out[i] = NAN;
        return;
    }
    axi_dyn d;
    axi_col c[4];
    wt__axi_dyn_init(g, &L, mo->kz, mo->omega * mo->omega, &d);
    wt__axi_dyn_cols(g, &L, &d, r, c);
    wt__axi_combine(&L, mo->kz, r, c, mo->coef, out);
}

/* int (u^2 + w^2) r dr of sum coef * columns at (k, om2): composite 10-point Gauss-Legendre on
 * panels no wider than 1/max(p, q, k) (two radians of the squared integrand). */
static double radial_norm_quad(const wt_axisym_geom *g, const wt_axisym_lame *L, double k, double om2,
                               const double coef[4], const double coef2[4])
{
    axi_dyn d;
    wt__axi_dyn_init(g, L, k, om2, &d);
    double kmax = fmax(fmax(d.p, d.q), k);
    double span = g->r_outer - g->r_inner;
    int panels = (int)ceil(span * kmax) + 4;
    static const double xg[5] = {0.1488743389816312, 0.4333953941292472, 0.6794095682990244,
                                 0.8650633666889845, 0.9739065285171717};
    static const double wg[5] = {0.2955242247147529, 0.2692667193099963, 0.2190863625159820,
                                 0.1494513491505806, 0.0666713443086881};
    double h = span / panels, sum = 0;
    for (int pnl = 0; pnl < panels; pnl++) {
        double mid = g->r_inner + (pnl + 0.5) * h;
        for (int i = 0; i < 5; i++)
            for (int sgn = -1; sgn <= 1; sgn += 2) {
                double r = mid + sgn * xg[i] * 0.5 * h;
                axi_col c[4];
                wt__axi_dyn_cols(g, L, &d, r, c);
                double u = 0, w = 0, u2 = 0, w2 = 0;
                for (int j = 0; j < 4; j++) {
                    u += coef[j] * c[j].u;
                    w += coef[j] * c[j].w;
                    u2 += coef2[j] * c[j].u;
                    w2 += coef2[j] * c[j].w;
                }
                sum += wg[i] * 0.5 * h * (u * u2 + w * w2) * r;
            }
    }
    return sum;
}

double wt__axisym_mode_radial_norm_quad(const wt_axisym_geom *g, const wt_axisym_mode *mo)
{
    wt_axisym_lame L;
    if (wt__axisym_lame_of(g, &L, NULL) != WT_OK) return NAN;
    return radial_norm_quad(g, &L, mo->kz, mo->omega * mo->omega, mo->coef, mo->coef);
}

/* Boundary tractions {srr(ri), trz(ri), srr(ro), trz(ro)} of fixed coefficients at om2. */
static void boundary_stress(const wt_axisym_geom *g, const wt_axisym_lame *L, double k, double om2,
                            const double coef[4], double t[4], double disp[4])
{
    axi_dyn d;
    wt__axi_dyn_init(g, L, k, om2, &d);
    const double rr[2] = {g->r_inner, g->r_outer};
    for (int s = 0; s < 2; s++) {
        axi_col c[4];
        double f[6];
        wt__axi_dyn_cols(g, L, &d, rr[s], c);
        wt__axi_combine(L, k, rr[s], c, coef, f);
        t[2 * s] = f[2];
        t[2 * s + 1] = f[5];
        if (disp) {
            disp[2 * s] = f[0];
            disp[2 * s + 1] = f[1];
        }
    }
}

/* int (u^2 + w^2) r dr of a mode from the reciprocity identity; NAN when too close to a cut-off
 * for the difference quotient to be trusted. */
static double radial_norm_identity(const wt_axisym_geom *g, const wt_axisym_lame *L, double k, double om2,
                                   const double coef[4])
{
    double dd = fabs(om2 - pow(k * L->cd, 2)), ds = fabs(om2 - pow(k * L->cs, 2));
    double near = fmin(dd, ds);
    if (near < 1e-5 * om2) return NAN;
    /* The tractions vary on the scale of the root spacing in omega^2 (roots are evenly spaced
     * in the radial wave numbers p, q: d omega^2 = 2 c^2 q dq, dq = pi / wall) and of the
     * distance to a cut-off; a hundredth of it leaves ~1e-8 after extrapolation. */
    double dq = M_PI / (g->r_outer - g->r_inner);
    double q2 = om2 / (L->cs * L->cs) - k * k, p2 = om2 / (L->cd * L->cd) - k * k;
    double spacing = 2 * L->cs * L->cs * dq * fmax(sqrt(fmax(q2, 0)), dq);
    if (p2 > 0) spacing = fmin(spacing, 2 * L->cd * L->cd * dq * fmax(sqrt(p2), dq));
    double h = 1e-2 * fmin(spacing, near);
    double t0[4], disp[4], tp[4], tm[4], up[4], um[4], d1[4], d2[4], e1[4], e2[4];
    boundary_stress(g, L, k, om2, coef, t0, disp);
    boundary_stress(g, L, k, om2 + h, coef, tp, up);
    boundary_stress(g, L, k, om2 - h, coef, tm, um);
    for (int i = 0; i < 4; i++) {
        d1[i] = (tp[i] - tm[i]) / (2 * h);
        e1[i] = (up[i] - um[i]) / (2 * h);
    }
    boundary_stress(g, L, k, om2 + 0.5 * h, coef, tp, up);
    boundary_stress(g, L, k, om2 - 0.5 * h, coef, tm, um);
    for (int i = 0; i < 4; i++) {
        d2[i] = (tp[i] - tm[i]) / h;
        e2[i] = (up[i] - um[i]) / h;
    }
    double dt[4], du[4];
    for (int i = 0; i < 4; i++) {
        dt[i] = (4 * d2[i] - d1[i]) / 3;
        du[i] = (4 * e2[i] - e1[i]) / 3;
    }
    /* the inner surface is free (t0 = 0 there); the outer one free or fixed */
    double outer = g->r_outer * (g->outer_fixed ? -(t0[2] * du[2] + t0[3] * du[3]) : disp[2] * dt[2] + disp[3] * dt[3]);
    double inner = g->r_inner * (disp[0] * dt[0] + disp[1] * dt[1]);
    return -(outer - inner) / L->rho;
}

/* Null vectors of M_e at omega: nvec = 1 or 2 right singular vectors, un-normalised to the
 * column scaling. */
static void null_vectors(const wt_axisym_geom *g, const wt_axisym_lame *L, double k, double omega, int nvec,
                         double coef[2][4])
{
    axi_dyn d;
    double m[4][4], b[16], v[16], sv[4], work[4], nrm[4];
    wt__axi_dyn_init(g, L, k, omega * omega, &d);
    wt__axi_dyn_matrix(g, L, &d, m);
    for (int j = 0; j < 4; j++) {
        nrm[j] = 0;
        for (int i = 0; i < 4; i++) nrm[j] += m[i][j] * m[i][j];
        nrm[j] = sqrt(nrm[j]);
        if (!(nrm[j] > 0)) nrm[j] = 1;
        for (int i = 0; i < 4; i++) b[4 * i + j] = m[i][j] / nrm[j];
    }
    gsl_matrix_view B = gsl_matrix_view_array(b, 4, 4);
    gsl_matrix_view V = gsl_matrix_view_array(v, 4, 4);
    gsl_vector_view S = gsl_vector_view_array(sv, 4);
    gsl_vector_view W = gsl_vector_view_array(work, 4);
    gsl_linalg_SV_decomp(&B.matrix, &V.matrix, &S.vector, &W.vector);
    for (int a = 0; a < nvec; a++)
        for (int j = 0; j < 4; j++) coef[a][j] = v[4 * j + (3 - a)] / nrm[j];
}

wt_status wt__axisym_modes_create(const wt_axisym_geom *g, int n_axial, int n_radial, int n_sub,
                                 wt_axisym_modes **out, wt_progress *pg)
{
    *out = NULL;
    wt_error *err = wt_progress_error(pg);
    wt_axisym_lame L;
    wt_status st = wt__axisym_lame_of(g, &L, err);
    if (st != WT_OK) return st;
    if (n_axial < 1 || n_radial < 1 || n_axial > 100000 || n_radial > 100000 ||
        (size_t)n_axial * (size_t)n_radial > 10000000u)
        return wt_error_set(err, WT_EINVAL, "", "mode counts out of range (%d axial x %d radial)", n_axial,
                            n_radial);
    wt_axisym_modes *md = calloc(1, sizeof *md);
    double *om = malloc((size_t)n_radial * sizeof *om);
    int *mu = malloc((size_t)n_radial * sizeof *mu);
    if (md) md->mode = calloc((size_t)n_axial * (size_t)n_radial, sizeof *md->mode);
    if (!md || !om || !mu || !md->mode) {
        free(om);
        free(mu);
        wt__axisym_modes_free(md);
        return wt_error_set(err, WT_ENOMEM, "", "out of memory for %d x %d modes", n_axial, n_radial);
    }
    md->geom = *g;
    md->lame = L;
    const double target = 0.5 * (g->r_outer * g->r_outer - g->r_inner * g->r_inner); /* RMS 1 */
    for (int m = 1; m <= n_axial && st == WT_OK; m++) {
        if ((st = wt_progress_check(pg)) != WT_OK) break;
        double k = m * M_PI / g->length;
        if ((st = wt__axisym_roots(g, k, n_radial, n_sub, om, mu, err)) != WT_OK) break;
        for (int j = 0; j < n_radial; j++) {
            wt_axisym_mode *mo = &md->mode[md->n];
            mo->m = m;
            mo->j = j + 1;
            mo->kz = k;
            mo->omega = om[j];
            double om2 = om[j] * om[j];
            double c[2][4];
            double nr;
            if (mu[j] == 2 && j + 1 < n_radial && mu[j + 1] == 2) {
                /* a double root: two null vectors, made orthonormal by quadrature */
                null_vectors(g, &L, k, om[j], 2, c);
                double n00 = radial_norm_quad(g, &L, k, om2, c[0], c[0]);
                double n01 = radial_norm_quad(g, &L, k, om2, c[0], c[1]);
                for (int i = 0; i < 4; i++) c[1][i] -= n01 / n00 * c[0][i];
                double n11 = radial_norm_quad(g, &L, k, om2, c[1], c[1]);
                for (int a = 0; a < 2; a++) {
                    wt_axisym_mode *mx = &md->mode[md->n + a];
                    double s = sqrt(target / (a == 0 ? n00 : n11));
                    *mx = *mo;
                    mx->j = j + 1 + a;
                    for (int i = 0; i < 4; i++) mx->coef[i] = s * c[a][i];
                }
                j++;
                md->n += 2;
                continue;
            }
            null_vectors(g, &L, k, om[j], 1, c);
            nr = radial_norm_identity(g, &L, k, om2, c[0]);
            if (!(nr > 0)) nr = radial_norm_quad(g, &L, k, om2, c[0], c[0]);
            if (!(nr > 0) || !isfinite(nr)) {
                st = wt_error_set(err, WT_ESOLVER, "", "mode m=%d j=%d at %g rad/s has no finite norm", m, j + 1,
                                  om[j]);
                break;
            }
            double s = sqrt(target / nr);
            for (int i = 0; i < 4; i++) mo->coef[i] = s * c[0][i];
            md->n++;
        }
        wt_progress_report(pg, (double)m / n_axial, "waves: axisymmetric modes");
    }
    free(om);
    free(mu);
    if (st != WT_OK) {
        wt__axisym_modes_free(md);
        return st;
    }
    /* sign convention, boundary values and the volume norm N = pi l int (u^2 + w^2) r dr */
    for (size_t i = 0; i < md->n; i++) {
        wt_axisym_mode *mo = &md->mode[i];
        double f[6];
        wt__axisym_mode_radial(g, mo, g->r_inner, f);
        if (f[0] < 0 || (f[0] == 0 && f[1] < 0)) {
            for (int a = 0; a < 4; a++) mo->coef[a] = -mo->coef[a];
            f[0] = -f[0];
            f[1] = -f[1];
        }
        mo->u_inner = f[0];
        mo->w_inner = f[1];
        mo->norm = M_PI * g->length * target;
    }
    if (pg) pg->modes += (long)md->n;
    *out = md;
    return WT_OK;
}

void wt__axisym_modes_free(wt_axisym_modes *md)
{
    if (!md) return;
    free(md->mode);
    free(md);
}

size_t wt__axisym_modes_count(const wt_axisym_modes *md) { return md ? md->n : 0; }

const wt_axisym_mode *wt__axisym_modes_get(const wt_axisym_modes *md, size_t i)
{
    return md && i < md->n ? &md->mode[i] : NULL;
}

const wt_axisym_geom *wt__axisym_modes_geom(const wt_axisym_modes *md) { return md ? &md->geom : NULL; }
