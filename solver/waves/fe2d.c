/* wt_fe2d.c - nine-node finite elements in (r, theta) plane strain or (r, z) axisymmetry, the
 * independent solver behind the circumferential-inhomogeneity and acoustic-disk validations
 * (seed appendix M section 2, appendix J). See wt_fe2d.h. The modulus E(theta) of appendix M
 * Eq. (4)/(38) is evaluated at each Gauss point; strains in polar / cylindrical components:
 *   POLAR: e_rr = u_r, e_tt = (u + v_theta)/r, g_rt = u_theta/r + v_r - v/r        (M Eq. (2b))
 *   AXI:   e_rr = u_r, e_tt = u/r, e_zz = w_z, g_rz = u_z + w_r
 */
#include "waves/fe2d.h"

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

struct wt_fe2d {
    wt_fe2d_spec s;
    int nna, nnb, ndof, p; /* node counts, dofs, lower bandwidth */
    double *an, *bn;       /* node coordinates */
    double lam, mu;
    gsl_matrix *Kb;        /* band storage Kb(i, k) = K(i + k, i) */
    int *rowp, *col;       /* CSR copy of K (full rows) */
    double *val;
    double *ml;            /* lumped mass */
    unsigned char *fixed;
};

static const double GX[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
static const double GW[3] = {0.5555555555555556, 0.8888888888888888, 0.5555555555555556};

static void shp1(double x, double n[3], double d[3])
{
    n[0] = 0.5 * x * (x - 1);
    n[1] = 1 - x * x;
    n[2] = 0.5 * x * (x + 1);
    d[0] = x - 0.5;
    d[1] = -2 * x;
    d[2] = x + 0.5;
}

int wt__fe2d_ndof(const wt_fe2d *f) { return f->ndof; }
void wt__fe2d_nodes(const wt_fe2d *f, int *nna, int *nnb)
{
    *nna = f->nna;
    *nnb = f->nnb;
}
double wt__fe2d_node_a(const wt_fe2d *f, int ia) { return f->an[ia]; }
double wt__fe2d_node_b(const wt_fe2d *f, int ib) { return f->bn[ib]; }

static double modfac(const wt_fe2d_spec *s, double b)
{
    double e = 1;
    if (s->geom == WT_FE_POLAR)
        for (int i = 0; i < s->ncos; i++) e += s->coef[i] * cos(s->order[i] * b);
    return e;
}

/* B matrix row set (nstr x 18) at local (x, y) of element (ea, eb); returns weight factor
 * (detJ * r) and fills the nodal dof indices. */
static int bmat(const wt_fe2d *f, int ea, int eb, double x, double y, double B[4][18], double N[9], double *r_out,
                double *b_out, double *jac, int dof[18])
{
    double na[3], da[3], nb[3], db[3];
    shp1(x, na, da);
    shp1(y, nb, db);
    double a0 = f->an[2 * ea], a1 = f->an[2 * ea + 2], b0 = f->bn[2 * eb], b1 = f->bn[2 * eb + 2];
    double ja = 0.5 * (a1 - a0), jb = 0.5 * (b1 - b0);
    /* mid node placed at the midpoint: geometry is affine */
    double r = 0.5 * (a0 + a1) + ja * x, bb = 0.5 * (b0 + b1) + jb * y;
    memset(B, 0, sizeof(double) * 4 * 18);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            int k = i * 3 + j, node = (2 * ea + i) * f->nnb + (2 * eb + j);
            double Nk = na[i] * nb[j], Na = da[i] * nb[j] / ja, Nb = na[i] * db[j] / jb;
            N[k] = Nk;
            dof[2 * k] = 2 * node;
            dof[2 * k + 1] = 2 * node + 1;
            if (f->s.geom == WT_FE_POLAR) {
                B[0][2 * k] = Na;                 /* e_rr */
                B[1][2 * k] = Nk / r;             /* e_tt */
                B[1][2 * k + 1] = Nb / r;
                B[3][2 * k] = Nb / r;             /* g_rt */
                B[3][2 * k + 1] = Na - Nk / r;
            } else {
                B[0][2 * k] = Na;                 /* e_rr */
                B[1][2 * k + 1] = Nb;             /* e_zz */
                B[2][2 * k] = r > 0 ? Nk / r : 0; /* e_tt */
                B[3][2 * k] = Nb;                 /* g_rz */
                B[3][2 * k + 1] = Na;
            }
        }
    *r_out = r;
    *b_out = bb;
    *jac = ja * jb;
    return 0;
}

/* D (4x4) for the strain order (POLAR: rr, tt, -, rt; AXI: rr, zz, tt, rz) */
static void dmat(const wt_fe2d *f, double fac, double D[4][4])
{
    double l = f->lam * fac, m = f->mu * fac;
    memset(D, 0, sizeof(double) * 16);
    if (f->s.geom == WT_FE_POLAR) {
        D[0][0] = D[1][1] = l + 2 * m;
        D[0][1] = D[1][0] = l;
        D[3][3] = m;
    } else {
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) D[i][j] = l + (i == j ? 2 * m : 0);
        D[3][3] = m;
    }
}

void wt__fe2d_free(wt_fe2d *f)
{
    if (!f) return;
    free(f->an);
    free(f->bn);
    gsl_matrix_free(f->Kb);
    free(f->rowp);
    free(f->col);
    free(f->val);
    free(f->ml);
    free(f->fixed);
    free(f);
}

wt_fe2d *wt__fe2d_create(const wt_fe2d_spec *s)
{
    if (s->na < 1 || s->nb < 1 || !(s->a1 > s->a0) || !(s->b1 > s->b0) || !(s->E > 0)) return NULL;
    wt_fe2d *f = calloc(1, sizeof *f);
    if (!f) return NULL;
    f->s = *s;
    f->nna = 2 * s->na + 1;
    f->nnb = 2 * s->nb + 1;
    f->ndof = 2 * f->nna * f->nnb;
    f->p = 2 * (2 * f->nnb + 2) + 1;
    f->lam = s->E * s->nu / ((1 + s->nu) * (1 - 2 * s->nu));
    f->mu = s->E / (2 * (1 + s->nu));
    f->an = malloc(sizeof(double) * f->nna);
    f->bn = malloc(sizeof(double) * f->nnb);
    f->ml = calloc(f->ndof, sizeof(double));
    f->fixed = calloc(f->ndof, 1);
    f->Kb = gsl_matrix_calloc(f->ndof, f->p + 1);
    if (!f->an || !f->bn || !f->ml || !f->fixed || !f->Kb) {
        wt__fe2d_free(f);
        return NULL;
    }
    double g = s->grade > 0 ? s->grade : 1, q = s->na > 1 ? pow(g, 1.0 / (s->na - 1)) : 1, sum = 0, h = 1;
    for (int i = 0; i < s->na; i++, h *= q) sum += h;
    double x = s->a0;
    h = (s->a1 - s->a0) / sum;
    for (int i = 0; i < s->na; i++, h *= q) {
        f->an[2 * i] = x;
        f->an[2 * i + 1] = x + 0.5 * h;
        x += h;
    }
    f->an[2 * s->na] = s->a1;
    for (int j = 0; j < f->nnb; j++) f->bn[j] = s->b0 + (s->b1 - s->b0) * j / (f->nnb - 1);
    /* assembly */
    for (int ea = 0; ea < s->na; ea++)
        for (int eb = 0; eb < s->nb; eb++) {
            double Ke[18][18] = {{0}}, Me[9] = {0};
            int dof[18];
            for (int gi = 0; gi < 3; gi++)
                for (int gj = 0; gj < 3; gj++) {
                    double B[4][18], N[9], r, bb, jac, D[4][4];
                    bmat(f, ea, eb, GX[gi], GX[gj], B, N, &r, &bb, &jac, dof);
                    double w = GW[gi] * GW[gj] * jac * r;
                    dmat(f, modfac(s, bb), D);
                    double DB[4][18];
                    for (int i = 0; i < 4; i++)
                        for (int k = 0; k < 18; k++) {
                            double v = 0;
                            for (int j = 0; j < 4; j++) v += D[i][j] * B[j][k];
                            DB[i][k] = v;
                        }
                    for (int k = 0; k < 18; k++)
                        for (int l = 0; l < 18; l++) {
                            double v = 0;
                            for (int i = 0; i < 4; i++) v += B[i][k] * DB[i][l];
                            Ke[k][l] += w * v;
                        }
                    for (int k = 0; k < 9; k++) Me[k] += w * s->rho * N[k];
                }
            for (int k = 0; k < 18; k++) {
                f->ml[dof[k]] += Me[k / 2];
                for (int l = 0; l < 18; l++) {
                    int i = dof[k], j = dof[l];
                    if (i >= j) *gsl_matrix_ptr(f->Kb, j, i - j) += Ke[k][l];
                }
            }
        }
    /* constraints */
    for (int ia = 0; ia < f->nna; ia++)
        for (int ib = 0; ib < f->nnb; ib++) {
            int node = ia * f->nnb + ib;
            if (s->geom == WT_FE_POLAR) {
                if ((s->fix_v_b0 && ib == 0) || (s->fix_v_b1 && ib == f->nnb - 1)) f->fixed[2 * node + 1] = 1;
            } else {
                if (s->fix_all_b1 && ib == f->nnb - 1) f->fixed[2 * node] = f->fixed[2 * node + 1] = 1;
                if (s->fix_u_a0 && ia == 0) f->fixed[2 * node] = 1;
            }
        }
    for (int i = 0; i < f->ndof; i++) {
        if (!f->fixed[i]) continue;
        for (int k = 0; k <= f->p; k++) {
            if (i + k < f->ndof) gsl_matrix_set(f->Kb, i, k, k == 0 ? 1.0 : 0.0);
            if (k > 0 && i - k >= 0) gsl_matrix_set(f->Kb, i - k, k, 0.0);
        }
    }
    /* CSR copy */
    int n = f->ndof, nnz = 0;
    f->rowp = calloc(n + 1, sizeof(int));
    for (int pass = 0; pass < 2; pass++) {
        nnz = 0;
        for (int i = 0; i < n; i++) {
            if (pass && f->rowp) f->rowp[i] = nnz;
            for (int j = i - f->p; j <= i + f->p; j++) {
                if (j < 0 || j >= n) continue;
                double v = j <= i ? gsl_matrix_get(f->Kb, j, i - j) : gsl_matrix_get(f->Kb, i, j - i);
                if (v == 0.0) continue;
                if (pass) {
                    f->col[nnz] = j;
                    f->val[nnz] = v;
                }
                nnz++;
            }
        }
        if (!pass) {
            f->col = malloc(sizeof(int) * (nnz + 1));
            f->val = malloc(sizeof(double) * (nnz + 1));
            if (!f->rowp || !f->col || !f->val) {
                wt__fe2d_free(f);
                return NULL;
            }
        }
    }
    f->rowp[n] = nnz;
    return f;
}

void wt__fe2d_pressure_a0(const wt_fe2d *f, double p, double *F)
{
    /* edge a = a0 (ia = 0), traction p e_r outward (POLAR) : int p N r db */
    for (int eb = 0; eb < f->s.nb; eb++) {
        double b0 = f->bn[2 * eb], b1 = f->bn[2 * eb + 2], jb = 0.5 * (b1 - b0), r = f->an[0];
        for (int g = 0; g < 3; g++) {
            double n[3], d[3];
            shp1(GX[g], n, d);
            for (int j = 0; j < 3; j++) F[2 * (2 * eb + j)] += p * GW[g] * jb * r * n[j];
        }
    }
}

void wt__fe2d_pressure_b0(const wt_fe2d *f, double p, double a_max, double *F)
{
    /* face b = b0 (ib = 0), traction p e_z (AXI), over the elements with a <= a_max: int p N r dr */
    for (int ea = 0; ea < f->s.na; ea++) {
        double a0 = f->an[2 * ea], a1 = f->an[2 * ea + 2], ja = 0.5 * (a1 - a0);
        if (a1 > a_max * (1 + 1e-12)) break;
        for (int g = 0; g < 3; g++) {
            double n[3], d[3];
            shp1(GX[g], n, d);
            double r = 0.5 * (a0 + a1) + ja * GX[g];
            for (int i = 0; i < 3; i++) F[2 * ((2 * ea + i) * f->nnb) + 1] += p * GW[g] * ja * r * n[i];
        }
    }
}

int wt__fe2d_static(const wt_fe2d *f, const double *F, double *u)
{
    gsl_matrix *L = gsl_matrix_alloc(f->ndof, f->p + 1);
    if (!L) return -1;
    gsl_matrix_memcpy(L, f->Kb);
    gsl_vector_view x = gsl_vector_view_array(u, f->ndof);
    for (int i = 0; i < f->ndof; i++) u[i] = f->fixed[i] ? 0 : F[i];
    int st = gsl_linalg_cholesky_band_decomp(L);
    if (!st) st = gsl_linalg_cholesky_band_svx(L, &x.vector);
    gsl_matrix_free(L);
    return st;
}

/* Fields at local (x, y) of element (ea, eb): displacement interpolated, stresses from the strain. */
static void fields_local(const wt_fe2d *f, const double *u, int ea, int eb, double x, double y, double p, double out[7])
{
    double B[4][18], N[9], r, bb, jac, D[4][4], e[4] = {0}, s[4] = {0};
    int dof[18];
    bmat(f, ea, eb, x, y, B, N, &r, &bb, &jac, dof);
    double fac = modfac(&f->s, bb);
    dmat(f, fac, D);
    if (f->s.geom == WT_FE_AXI && r == 0) { /* on the axis e_tt = e_rr */
        for (int k = 0; k < 18; k++) B[2][k] = B[0][k];
    }
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 18; k++) e[i] += B[i][k] * u[dof[k]];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) s[i] += D[i][j] * e[j];
    out[0] = out[1] = 0;
    for (int k = 0; k < 9; k++) {
        out[0] += N[k] * u[dof[2 * k]];
        out[1] += N[k] * u[dof[2 * k + 1]];
    }
    out[2] = s[0];
    out[3] = s[1];
    out[5] = s[3];
    double nu = f->s.nu;
    if (f->s.geom == WT_FE_POLAR) {
        out[4] = f->lam * fac * (e[0] + e[1]);
        out[6] = -p * nu / (1 - nu) + fac * f->s.E / (1 - nu * nu) * e[1];
    } else {
        out[4] = s[2];
        out[6] = 0;
    }
}

void wt__fe2d_fields(const wt_fe2d *f, const double *u, int ia, int ib, double p, double out[7])
{
    int ea = ia / 2, eb = ib / 2;
    if (ea >= f->s.na) ea = f->s.na - 1;
    if (eb >= f->s.nb) eb = f->s.nb - 1;
    fields_local(f, u, ea, eb, ia - 2 * ea - 1.0, ib - 2 * eb - 1.0, p, out);
}

/* The element holding coordinate c among the corner nodes n[0], n[2], ..., n[2 ne] and the local
 * coordinate in [-1, 1] there (an element owns its lower edge; the last also its upper one). */
static int locate(const double *n, int ne, double c, double *x)
{
    int e = 0;
    while (e + 1 < ne && c >= n[2 * e + 2]) e++;
    double lo = n[2 * e], hi = n[2 * e + 2];
    *x = 2 * (c - lo) / (hi - lo) - 1;
    if (*x < -1) *x = -1;
    if (*x > 1) *x = 1;
    return e;
}

void wt__fe2d_fields_at(const wt_fe2d *f, const double *u, double a, double b, double p, double out[7])
{
    double x, y;
    int ea = locate(f->an, f->s.na, a, &x), eb = locate(f->bn, f->s.nb, b, &y);
    fields_local(f, u, ea, eb, x, y, p, out);
}

static double hist_f(int nh, const double *th, const double *fh, double t)
{
    if (nh < 1 || t < th[0] || t > th[nh - 1]) return 0;
    for (int i = 0; i + 1 < nh; i++)
        if (t <= th[i + 1]) return th[i + 1] > th[i] ? fh[i] + (fh[i + 1] - fh[i]) * (t - th[i]) / (th[i + 1] - th[i]) : fh[i + 1];
    return 0;
}

static void kmul(const wt_fe2d *f, const double *x, double *y)
{
    for (int i = 0; i < f->ndof; i++) {
        double v = 0;
        for (int k = f->rowp[i]; k < f->rowp[i + 1]; k++) v += f->val[k] * x[f->col[k]];
        y[i] = v;
    }
}

/* Largest eigenvalue of M^-1 K (power iteration, 5 % margin): the explicit scheme's stability. */
static double lambda_max(const wt_fe2d *f, double *x, double *a)
{
    int n = f->ndof;
    for (int i = 0; i < n; i++) x[i] = f->fixed[i] ? 0 : 1.0 + 0.37 * sin(1.3 * i);
    double lmax = 0;
    for (int it = 0; it < 60; it++) {
        kmul(f, x, a);
        double nn = 0, xx = 0;
        for (int i = 0; i < n; i++) {
            a[i] = f->fixed[i] ? 0 : a[i] / f->ml[i];
            nn += a[i] * a[i];
            xx += x[i] * x[i];
        }
        nn = sqrt(nn);
        lmax = nn / sqrt(xx);
        for (int i = 0; i < n; i++) x[i] = a[i] / nn;
    }
    return 1.05 * lmax;
}

wt_status wt__fe2d_transient_at(const wt_fe2d *f, const double *F0, double p0, int nh, const double *th, const double *fh,
                               int nst, const double *pa, const double *pb, int nt, const double *t, double cfl,
                               double *out, long *steps_out, wt_progress *pg)
{
    int n = f->ndof;
    double *u = calloc(n, sizeof(double)), *v = calloc(n, sizeof(double)), *a = calloc(n, sizeof(double)),
           *up = calloc(n, sizeof(double)), *x = malloc(sizeof(double) * n);
    wt_status st = WT_OK;
    if (!u || !v || !a || !up || !x) st = WT_ENOMEM;
    double dt = st ? 0 : cfl * 2.0 / sqrt(lambda_max(f, x, a)), tend = nt > 0 ? t[nt - 1] : 0;
    long steps = st || !(tend > 0) ? 0 : (long)ceil(tend / dt);
    if (steps) dt = tend / steps;
    memset(u, 0, st ? 0 : sizeof(double) * n);
    int rec = 0;
    for (long s = 0; st == WT_OK && s <= steps; s++) {
        if ((s & 1023) == 0 && (st = wt_progress_check(pg)) != WT_OK) break;
        double tc = s * dt, ft = hist_f(nh, th, fh, tc);
        kmul(f, u, a);
        for (int i = 0; i < n; i++) a[i] = f->fixed[i] ? 0 : (F0[i] * ft - a[i]) / f->ml[i];
        /* record: interpolate between up (t - dt) and u (t) */
        while (rec < nt && t[rec] <= tc + 1e-15) {
            double w = s == 0 ? 1.0 : 1.0 - (tc - t[rec]) / dt;
            for (int i = 0; i < n; i++) x[i] = w * u[i] + (1 - w) * up[i];
            double fr = hist_f(nh, th, fh, t[rec]);
            for (int k = 0; k < nst; k++) {
                double o[7];
                wt__fe2d_fields_at(f, x, pa[k], pb[k], p0 * fr, o);
                for (int m = 0; m < 7; m++) out[((size_t)k * 7 + m) * nt + rec] = o[m];
            }
            rec++;
        }
        if (s == 0)
            for (int i = 0; i < n; i++) v[i] = 0.5 * dt * a[i];
        else
            for (int i = 0; i < n; i++) v[i] += dt * a[i];
        memcpy(up, u, sizeof(double) * n);
        for (int i = 0; i < n; i++) u[i] += dt * v[i];
    }
    free(u), free(v), free(a), free(up), free(x);
    if (steps_out) *steps_out = steps;
    return st;
}

long wt__fe2d_transient(const wt_fe2d *f, const double *F0, double p0, int nh, const double *th, const double *fh,
                       int nst, const int *ia, const int *ib, int nt, const double *t, double cfl, double *out)
{
    double *pa = malloc(sizeof(double) * (nst ? nst : 1)), *pb = malloc(sizeof(double) * (nst ? nst : 1));
    long steps = -1;
    if (pa && pb) {
        for (int k = 0; k < nst; k++) pa[k] = f->an[ia[k]], pb[k] = f->bn[ib[k]];
        if (wt__fe2d_transient_at(f, F0, p0, nh, th, fh, nst, pa, pb, nt, t, cfl, out, &steps, NULL) != WT_OK) steps = -1;
    }
    free(pa);
    free(pb);
    return steps;
}

int wt__fe2d_eigen(const wt_fe2d *f, int nev, double *hz)
{
    int n = f->ndof, m = 0;
    int *map = malloc(sizeof(int) * n);
    if (!map) return -1;
    for (int i = 0; i < n; i++) map[i] = f->fixed[i] ? -1 : m++;
    gsl_matrix *K = gsl_matrix_calloc(m, m), *M = gsl_matrix_calloc(m, m), *V = gsl_matrix_alloc(m, m);
    gsl_vector *ev = gsl_vector_alloc(m);
    gsl_eigen_gensymmv_workspace *w = gsl_eigen_gensymmv_alloc(m);
    int st = -1;
    if (K && M && V && ev && w && nev <= m) {
        for (int i = 0; i < n; i++)
            for (int k = 0; k <= f->p && i + k < n; k++) {
                int a = map[i], b = map[i + k];
                if (a < 0 || b < 0) continue;
                double v = gsl_matrix_get(f->Kb, i, k);
                gsl_matrix_set(K, b, a, v);
                gsl_matrix_set(K, a, b, v);
            }
        for (int ea = 0; ea < f->s.na; ea++)
            for (int eb = 0; eb < f->s.nb; eb++)
                for (int gi = 0; gi < 3; gi++)
                    for (int gj = 0; gj < 3; gj++) {
                        double B[4][18], N[9], r, bb, jac;
                        int dof[18];
                        bmat(f, ea, eb, GX[gi], GX[gj], B, N, &r, &bb, &jac, dof);
                        double wq = GW[gi] * GW[gj] * jac * r * f->s.rho;
                        for (int k = 0; k < 9; k++)
                            for (int l = 0; l < 9; l++)
                                for (int c = 0; c < 2; c++) {
                                    int a = map[dof[2 * k + c]], b = map[dof[2 * l + c]];
                                    if (a >= 0 && b >= 0) *gsl_matrix_ptr(M, a, b) += wq * N[k] * N[l];
                                }
                    }
        st = gsl_eigen_gensymmv(K, M, ev, V, w);
        if (!st) st = gsl_eigen_gensymmv_sort(ev, V, GSL_EIGEN_SORT_VAL_ASC);
        if (!st)
            for (int i = 0; i < nev; i++) hz[i] = sqrt(fmax(0, gsl_vector_get(ev, i))) / (2 * M_PI);
    }
    gsl_matrix_free(K);
    gsl_matrix_free(M);
    gsl_matrix_free(V);
    gsl_vector_free(ev);
    if (w) gsl_eigen_gensymmv_free(w);
    free(map);
    return st;
}
