/* fe_axisym.c - 2-D axisymmetric explicit finite elements of the hollow cylinder, the
 * independent check of the modal solver (see fe_axisym.h). Uniform grid of nr x nz bilinear
 * quadrilaterals; element stiffness (deviatoric part at 2x2 Gauss points, volumetric part at the
 * centre, weight 2 pi r) depends only on the element's radial column and is computed once per
 * column; mass is lumped by rows; the stable step is bounded by the largest element
 * eigenvalue (which bounds the assembled one), integration by central differences.
 * Station displacements are bilinear in the nodal values, stresses bilinear in the
 * element-centre stresses (second order at interior nodes). The standard linear solid acts on
 * the whole elastic tensor with nu fixed, so its internal force is K (r u - (r - 1) xi) with r =
 * tau_s/tau_e and xi the lag of the nodal displacements (the strains are linear in them): the
 * full constitutive law, at the cost of one more vector; the stable step uses the unrelaxed
 * (instantaneous) modulus r E.
 */
#include "fe_axisym.h"

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sort_vector.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct hist {
    size_t n;
    const double *t, *f;
    double *cum;
} hist;

static double hval(const hist *h, double t)
{
    if (h->n == 0 || t < h->t[0] || t > h->t[h->n - 1]) return 0.0;
    for (size_t i = 1; i < h->n; i++)
        if (t <= h->t[i]) {
            double d = h->t[i] - h->t[i - 1];
            return d > 0 ? h->f[i - 1] + (h->f[i] - h->f[i - 1]) * (t - h->t[i - 1]) / d : h->f[i];
        }
    return h->f[h->n - 1];
}

static double hint(const hist *h, double t)
{
    if (h->n < 2 || t <= h->t[0]) return 0.0;
    for (size_t i = 1; i < h->n; i++)
        if (t <= h->t[i]) return h->cum[i - 1] + 0.5 * (h->f[i - 1] + hval(h, t)) * (t - h->t[i - 1]);
    return h->cum[h->n - 1];
}

/* shape functions of the bilinear element at (xi, eta): node order (r0,z0) (r1,z0) (r1,z1) (r0,z1) */
static const double XA[4] = {-1, 1, 1, -1}, EA[4] = {-1, -1, 1, 1};

static void bmat(double xi, double eta, double r0, double hr, double hz, double B[4][8], double *r_out)
{
    double r = r0 + 0.5 * (xi + 1) * hr;
    memset(B, 0, sizeof(double) * 32);
    for (int a = 0; a < 4; a++) {
        double N = 0.25 * (1 + xi * XA[a]) * (1 + eta * EA[a]);
        double dr = 0.25 * XA[a] * (1 + eta * EA[a]) * 2 / hr;
        double dz = 0.25 * EA[a] * (1 + xi * XA[a]) * 2 / hz;
        B[0][2 * a] = dr;          /* eps_rr */
        B[1][2 * a + 1] = dz;      /* eps_zz */
        B[2][2 * a] = N / r;       /* eps_tt */
        B[3][2 * a] = dz;          /* gamma_rz */
        B[3][2 * a + 1] = dr;
    }
    *r_out = r;
}

typedef struct fe {
    const fe_axi_spec *s;
    int nr, nz;
    double hr, hz, lam, mu;
    double *Ke;   /* [nr][8][8] */
    double *m;    /* lumped mass per node (same for u and w) */
} fe;

static void elem_stiffness(const fe *f, int i, double K[8][8], double Me[8])
{
    double r0 = f->s->r_inner + i * f->hr, hr = f->hr, hz = f->hz;
    double lam = f->lam, mu = f->mu, kap = lam + 2 * mu / 3;
    double Dd[4][4] = {{0}};
    for (int p = 0; p < 4; p++)
        for (int q = 0; q < 4; q++) {
            double full = (p < 3 && q < 3 ? lam : 0) + (p == q ? (p < 3 ? 2 * mu : mu) : 0);
            double vol = (p < 3 && q < 3) ? kap : 0;
            Dd[p][q] = full - vol;
        }
    memset(K, 0, sizeof(double) * 64);
    memset(Me, 0, sizeof(double) * 8);
    const double gp = 1 / sqrt(3.0), det = hr * hz / 4;
    for (int gi = 0; gi < 2; gi++)
        for (int gj = 0; gj < 2; gj++) {
            double xi = gi ? gp : -gp, eta = gj ? gp : -gp, B[4][8], r;
            bmat(xi, eta, r0, hr, hz, B, &r);
            double wt = 2 * M_PI * r * det;
            for (int a = 0; a < 8; a++)
                for (int b = 0; b < 8; b++) {
                    double s = 0;
                    for (int p = 0; p < 4; p++)
                        for (int q = 0; q < 4; q++) s += B[p][a] * Dd[p][q] * B[q][b];
                    K[a][b] += s * wt;
                }
            for (int a = 0; a < 4; a++) {
                double N = 0.25 * (1 + xi * XA[a]) * (1 + eta * EA[a]);
                Me[2 * a] += f->s->density * N * wt;
                Me[2 * a + 1] += f->s->density * N * wt;
            }
        }
    double B[4][8], r;
    bmat(0, 0, r0, hr, hz, B, &r);
    double wt = 2 * M_PI * r * det * 4;
    for (int a = 0; a < 8; a++)
        for (int b = 0; b < 8; b++) {
            double va = B[0][a] + B[1][a] + B[2][a], vb = B[0][b] + B[1][b] + B[2][b];
            K[a][b] += kap * va * vb * wt;
        }
}

/* largest eigenvalue of K v = l M v for one element (bounds the assembled problem) */
static double elem_lmax(double K[8][8], const double Me[8])
{
    gsl_matrix *A = gsl_matrix_alloc(8, 8);
    gsl_vector *ev = gsl_vector_alloc(8);
    gsl_eigen_symm_workspace *ws = gsl_eigen_symm_alloc(8);
    double lmax = 0;
    if (A && ev && ws) {
        for (int a = 0; a < 8; a++)
            for (int b = 0; b < 8; b++) gsl_matrix_set(A, a, b, K[a][b] / sqrt(Me[a] * Me[b]));
        gsl_eigen_symm(A, ev, ws);
        for (int a = 0; a < 8; a++) lmax = fmax(lmax, gsl_vector_get(ev, a));
    }
    gsl_eigen_symm_free(ws);
    gsl_vector_free(ev);
    gsl_matrix_free(A);
    return lmax;
}

void fe_axi_result_free(fe_axi_result *r)
{
    if (!r) return;
    free(r->t); free(r->u); free(r->w); free(r->srr); free(r->stt); free(r->szz); free(r->trz);
    free(r);
}

/* element-centre stress of element (i, j): srr, stt, szz, trz */
static void centre_stress(const fe *f, const double *u, int i, int j, double out[4])
{
    double B[4][8], r;
    bmat(0, 0, f->s->r_inner + i * f->hr, f->hr, f->hz, B, &r);
    int nn = f->nr + 1;
    int nodes[4] = {j * nn + i, j * nn + i + 1, (j + 1) * nn + i + 1, (j + 1) * nn + i};
    double e[4] = {0, 0, 0, 0};
    for (int a = 0; a < 4; a++)
        for (int p = 0; p < 4; p++) e[p] += B[p][2 * a] * u[2 * nodes[a]] + B[p][2 * a + 1] * u[2 * nodes[a] + 1];
    double tr = e[0] + e[1] + e[2];
    out[0] = f->lam * tr + 2 * f->mu * e[0];
    out[1] = f->lam * tr + 2 * f->mu * e[2];
    out[2] = f->lam * tr + 2 * f->mu * e[1];
    out[3] = f->mu * e[3];
}

static void station_values(const fe *f, const double *u, double r, double z, double out[6])
{
    const fe_axi_spec *s = f->s;
    int nn = f->nr + 1;
    double x = (r - s->r_inner) / f->hr, y = z / f->hz;
    int i = (int)floor(x), j = (int)floor(y);
    if (i >= f->nr) i = f->nr - 1;
    if (j >= f->nz) j = f->nz - 1;
    if (i < 0) i = 0;
    if (j < 0) j = 0;
    double fx = x - i, fy = y - j;
    double wgt[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), fx * fy, (1 - fx) * fy};
    int nodes[4] = {j * nn + i, j * nn + i + 1, (j + 1) * nn + i + 1, (j + 1) * nn + i};
    out[0] = out[1] = 0;
    for (int a = 0; a < 4; a++) {
        out[0] += wgt[a] * u[2 * nodes[a]];
        out[1] += wgt[a] * u[2 * nodes[a] + 1];
    }
    /* centres at (i + 1/2, j + 1/2): interpolate between the surrounding ones, clamped */
    double cx = x - 0.5, cy = y - 0.5;
    int ci = (int)floor(cx), cj = (int)floor(cy);
    double gx = cx - ci, gy = cy - cj;
    double st[4] = {0, 0, 0, 0};
    for (int b = 0; b < 4; b++) {
        int ii = ci + (b == 1 || b == 2), jj = cj + (b >= 2);
        double wb = (b == 1 || b == 2 ? gx : 1 - gx) * (b >= 2 ? gy : 1 - gy);
        if (ii < 0) ii = 0;
        if (ii >= f->nr) ii = f->nr - 1;
        if (jj < 0) jj = 0;
        if (jj >= f->nz) jj = f->nz - 1;
        double c[4];
        centre_stress(f, u, ii, jj, c);
        for (int q = 0; q < 4; q++) st[q] += wb * c[q];
    }
    for (int q = 0; q < 4; q++) out[2 + q] = st[q];
}

int fe_axi_solve(const fe_axi_spec *s, fe_axi_result **out)
{
    *out = NULL;
    if (s->nr < 2 || s->nz < 2 || !(s->dt_out > 0) || !(s->duration > 0) || (s->problem != 1 && s->problem != 2))
        return -1;
    fe f = {0};
    f.s = s;
    f.nr = s->nr;
    f.nz = s->nz;
    f.hr = (s->r_outer - s->r_inner) / s->nr;
    f.hz = s->length / s->nz;
    f.lam = s->E * s->nu / ((1 + s->nu) * (1 - 2 * s->nu));
    f.mu = s->E / (2 * (1 + s->nu));
    int nn = s->nr + 1, nnode = nn * (s->nz + 1), ndof = 2 * nnode;
    hist h = {s->n_history, s->hist_t, s->hist_f, calloc(s->n_history ? s->n_history : 1, sizeof(double))};
    f.Ke = malloc((size_t)s->nr * 64 * sizeof(double));
    f.m = calloc((size_t)nnode, sizeof(double));
    double *u = calloc((size_t)ndof, sizeof(double)), *v = calloc((size_t)ndof, sizeof(double));
    double *fi = calloc((size_t)ndof, sizeof(double)), *fext = calloc((size_t)ndof, sizeof(double));
    double *xi = calloc((size_t)ndof, sizeof(double)), *uprev = calloc((size_t)ndof, sizeof(double));
    double *ue = calloc((size_t)ndof, sizeof(double));
    char *fixed = calloc((size_t)ndof, 1);
    double *pz = calloc((size_t)(s->nz + 1), sizeof(double)); /* footprint nodal weights at r_inner */
    fe_axi_result *res = calloc(1, sizeof *res);
    int rc = -1;
    if (!h.cum || !f.Ke || !f.m || !u || !v || !fi || !fext || !fixed || !pz || !res || !xi || !uprev || !ue) goto done;
    if (s->visco && !(s->tau_e > 0 && s->tau_s > s->tau_e)) goto done;
    const double ratio = s->visco ? s->tau_s / s->tau_e : 1.0;
    for (size_t i = 1; i < h.n; i++) h.cum[i] = h.cum[i - 1] + 0.5 * (h.f[i] + h.f[i - 1]) * (h.t[i] - h.t[i - 1]);
    double lmax = 0;
    for (int i = 0; i < s->nr; i++) {
        double K[8][8], Me[8];
        elem_stiffness(&f, i, K, Me);
        memcpy(f.Ke + (size_t)i * 64, K, sizeof K);
        lmax = fmax(lmax, elem_lmax(K, Me));
        for (int j = 0; j < s->nz; j++) {
            int nodes[4] = {j * nn + i, j * nn + i + 1, (j + 1) * nn + i + 1, (j + 1) * nn + i};
            for (int a = 0; a < 4; a++) f.m[nodes[a]] += Me[2 * a];
        }
    }
    double cfl = s->cfl > 0 ? s->cfl : 0.9;
    double dt_stab = cfl * 2 / sqrt(ratio * lmax);
    long sub = (long)ceil(s->dt_out / dt_stab);
    double dt = s->dt_out / sub;
    /* xi_n+1 = ax xi_n + bx u_n + cx u_n+1: the lag xi' = (u - xi) / tau_e for u linear over a step */
    double ax = s->visco ? exp(-dt / s->tau_e) : 0.0;
    double cx = s->visco ? 1 - s->tau_e * (1 - ax) / dt : 0.0, bx = s->visco ? (1 - ax) - cx : 0.0;
    if (s->outer_fixed)
        for (int j = 0; j <= s->nz; j++) fixed[2 * (j * nn + s->nr)] = fixed[2 * (j * nn + s->nr) + 1] = 1;
    /* end conditions */
    for (int i = 0; i < nn; i++) {
        int comp = s->problem == 1 ? 0 : 1;
        fixed[2 * (0 * nn + i) + comp] = 1;
        fixed[2 * (s->nz * nn + i) + comp] = 1;
    }
    /* footprint nodes on r = r_inner and their traction weights int N 2 pi r dz */
    for (int j = 0; j < s->nz; j++) {
        double z0 = j * f.hz, z1 = z0 + f.hz;
        double lo = fmax(z0, s->z_a), hi = fmin(z1, s->z_b);
        if (hi <= lo) continue;
        /* exact integral of the two linear shape functions over [lo, hi] */
        double a0 = ((z1 - lo) * (z1 - lo) - (z1 - hi) * (z1 - hi)) / (2 * f.hz);
        double a1 = ((hi - z0) * (hi - z0) - (lo - z0) * (lo - z0)) / (2 * f.hz);
        pz[j] += 2 * M_PI * s->r_inner * a0;
        pz[j + 1] += 2 * M_PI * s->r_inner * a1;
    }
    int comp = s->problem == 1 ? 0 : 1;
    size_t nt = (size_t)llround(s->duration / s->dt_out) + 1, ns = s->n_stations;
    res->n_t = nt;
    res->dt = dt;
    res->t = calloc(nt, sizeof(double));
    res->u = calloc(ns * nt + 1, sizeof(double));
    res->w = calloc(ns * nt + 1, sizeof(double));
    res->srr = calloc(ns * nt + 1, sizeof(double));
    res->stt = calloc(ns * nt + 1, sizeof(double));
    res->szz = calloc(ns * nt + 1, sizeof(double));
    res->trz = calloc(ns * nt + 1, sizeof(double));
    if (!res->t || !res->u || !res->w || !res->srr || !res->stt || !res->szz || !res->trz) goto done;
    long nsteps = (long)(nt - 1) * sub;
    for (long n = 0; n <= nsteps; n++) {
        double t = n * dt;
        /* prescribed footprint displacement at t (and at t + dt for the velocity) */
        if (s->prescribed) {
            for (int j = 0; j <= s->nz; j++) {
                double zj = j * f.hz, tol = 1e-9 * s->length;
                if (zj < s->z_a - tol || zj > s->z_b + tol) continue;
                int dof = 2 * (j * nn) + comp;
                if (j == 0 || j == s->nz) {
                    if (s->problem == 1) continue; /* u = 0 at the ends wins */
                }
                double delay = s->v_p > 0 ? zj / s->v_p : 0.0;
                if (t < delay) continue; /* traction free until the projectile arrives */
                fixed[dof] = 1;
                double up = s->history_is_velocity ? hint(&h, t - delay) : hval(&h, t - delay);
                u[dof] = s->amplitude * up;
            }
        }
        /* the displacement the stiffness sees: r u - (r - 1) xi (u itself when elastic) */
        if (s->visco) {
            for (int d = 0; d < ndof; d++) {
                xi[d] = n ? ax * xi[d] + bx * uprev[d] + cx * u[d] : 0.0; /* at rest before t = 0 */
                uprev[d] = u[d];
                ue[d] = ratio * u[d] - (ratio - 1) * xi[d];
            }
        } else {
            memcpy(ue, u, (size_t)ndof * sizeof(double));
        }
        if (n % sub == 0) {
            size_t k = (size_t)(n / sub);
            res->t[k] = t;
            for (size_t st = 0; st < ns; st++) {
                double o[6], oe[6];
                station_values(&f, u, s->st_r[st], s->st_z[st], o);
                station_values(&f, ue, s->st_r[st], s->st_z[st], oe);
                for (int q = 2; q < 6; q++) o[q] = oe[q];
                res->u[st * nt + k] = o[0]; res->w[st * nt + k] = o[1];
                res->srr[st * nt + k] = o[2]; res->stt[st * nt + k] = o[3];
                res->szz[st * nt + k] = o[4]; res->trz[st * nt + k] = o[5];
            }
        }
        if (n == nsteps) break;
        /* internal forces */
        memset(fi, 0, (size_t)ndof * sizeof(double));
        for (int j = 0; j < s->nz; j++)
            for (int i = 0; i < s->nr; i++) {
                const double *K = f.Ke + (size_t)i * 64;
                int nodes[4] = {j * nn + i, j * nn + i + 1, (j + 1) * nn + i + 1, (j + 1) * nn + i};
                double u8[8], fe8[8];
                for (int a = 0; a < 4; a++) {
                    u8[2 * a] = ue[2 * nodes[a]];
                    u8[2 * a + 1] = ue[2 * nodes[a] + 1];
                }
                for (int a = 0; a < 8; a++) {
                    double acc = 0;
                    for (int b = 0; b < 8; b++) acc += K[a * 8 + b] * u8[b];
                    fe8[a] = acc;
                }
                for (int a = 0; a < 4; a++) {
                    fi[2 * nodes[a]] += fe8[2 * a];
                    fi[2 * nodes[a] + 1] += fe8[2 * a + 1];
                }
            }
        /* external forces: traction along +r (problem 1 pressure) or +z (problem 2 shear) */
        if (!s->prescribed)
            for (int j = 0; j <= s->nz; j++) {
                if (pz[j] == 0) continue;
                double delay = s->v_p > 0 ? j * f.hz / s->v_p : 0.0;
                fext[2 * (j * nn) + comp] = pz[j] * s->amplitude * hval(&h, t - delay);
            }
        for (int d = 0; d < ndof; d++) {
            if (fixed[d]) {
                v[d] = 0;
                continue;
            }
            v[d] += dt * (fext[d] - fi[d]) / f.m[d / 2];
        }
        for (int d = 0; d < ndof; d++) u[d] += dt * v[d];
    }
    res->steps = nsteps;
    rc = 0;
done:
    free(h.cum); free(f.Ke); free(f.m); free(u); free(v); free(fi); free(fext); free(fixed); free(pz);
    free(xi); free(uprev); free(ue);
    if (rc == 0)
        *out = res;
    else
        fe_axi_result_free(res);
    return rc;
}

int fe_axi_radial_eigen(double r_inner, double r_outer, double E, double nu, double density, double k, int ne,
                        int n, double *ev)
{
    return fe_axi_radial_eigen_bc(r_inner, r_outer, E, nu, density, k, ne, n, 0, ev);
}

int fe_axi_radial_eigen_bc(double r_inner, double r_outer, double E, double nu, double density, double k, int ne,
                           int n, int outer_fixed, double *ev)
{
    enum { P = 4, NG = 8 };
    const int nd = 2 * (ne * P + 1);
    if (ne < 1 || n < 1 || n > nd) return -1;
    double lam = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
    gsl_matrix *K = gsl_matrix_calloc((size_t)nd, (size_t)nd), *M = gsl_matrix_calloc((size_t)nd, (size_t)nd);
    gsl_integration_glfixed_table *tb = gsl_integration_glfixed_table_alloc(NG);
    gsl_vector *val = gsl_vector_alloc((size_t)nd);
    gsl_eigen_gensymm_workspace *ws = gsl_eigen_gensymm_alloc((size_t)nd);
    int rc = -1;
    if (!K || !M || !tb || !val || !ws) goto done;
    const double D[4][4] = {{lam + 2 * mu, lam, lam, 0}, {lam, lam + 2 * mu, lam, 0}, {lam, lam, lam + 2 * mu, 0}, {0, 0, 0, mu}};
    double h = (r_outer - r_inner) / ne;
    for (int e = 0; e < ne; e++)
        for (int q = 0; q < NG; q++) {
            double xi, wq;
            gsl_integration_glfixed_point(-1, 1, (size_t)q, &xi, &wq, tb);
            double r = r_inner + (e + 0.5 * (xi + 1)) * h, wt = wq * 0.5 * h * r;
            double N[P + 1], dN[P + 1];
            for (int a = 0; a <= P; a++) {
                double xa = -1 + 2.0 * a / P, nv = 1, dn = 0;
                for (int b = 0; b <= P; b++)
                    if (b != a) {
                        double xb = -1 + 2.0 * b / P, term = (xi - xb) / (xa - xb);
                        dn = dn * term + nv / (xa - xb);
                        nv *= term;
                    }
                N[a] = nv;
                dN[a] = dn * 2 / h;
            }
            double B[4][2 * (P + 1)] = {{0}};
            int idx[2 * (P + 1)];
            for (int a = 0; a <= P; a++) {
                idx[2 * a] = 2 * (e * P + a);
                idx[2 * a + 1] = idx[2 * a] + 1;
                B[0][2 * a] = dN[a];      /* eps_rr */
                B[1][2 * a] = N[a] / r;   /* eps_tt */
                B[3][2 * a] = k * N[a];   /* gamma_rz */
                B[2][2 * a + 1] = -k * N[a]; /* eps_zz */
                B[3][2 * a + 1] = dN[a];
            }
            for (int i = 0; i < 2 * (P + 1); i++)
                for (int j = 0; j < 2 * (P + 1); j++) {
                    double sum = 0;
                    for (int p = 0; p < 4; p++)
                        for (int pp = 0; pp < 4; pp++) sum += B[p][i] * D[p][pp] * B[pp][j];
                    *gsl_matrix_ptr(K, (size_t)idx[i], (size_t)idx[j]) += sum * wt;
                }
            for (int a = 0; a <= P; a++)
                for (int b = 0; b <= P; b++) {
                    double sum = density * N[a] * N[b] * wt;
                    *gsl_matrix_ptr(M, (size_t)idx[2 * a], (size_t)idx[2 * b]) += sum;
                    *gsl_matrix_ptr(M, (size_t)idx[2 * a + 1], (size_t)idx[2 * b + 1]) += sum;
                }
        }
    if (outer_fixed) /* u = w = 0 at r_outer: decouple the last node's dofs far above the band */
        for (int dd = nd - 2; dd < nd; dd++) {
            for (int j = 0; j < nd; j++) {
                gsl_matrix_set(K, (size_t)dd, (size_t)j, 0);
                gsl_matrix_set(K, (size_t)j, (size_t)dd, 0);
                gsl_matrix_set(M, (size_t)dd, (size_t)j, 0);
                gsl_matrix_set(M, (size_t)j, (size_t)dd, 0);
            }
            gsl_matrix_set(K, (size_t)dd, (size_t)dd, 1e30);
            gsl_matrix_set(M, (size_t)dd, (size_t)dd, 1.0);
        }
    if (gsl_eigen_gensymm(K, M, val, ws) != 0) goto done;
    gsl_sort_vector(val);
    for (int i = 0; i < n; i++) ev[i] = sqrt(fmax(gsl_vector_get(val, (size_t)i), 0));
    rc = 0;
done:
    gsl_eigen_gensymm_free(ws);
    gsl_vector_free(val);
    gsl_matrix_free(K);
    gsl_matrix_free(M);
    gsl_integration_glfixed_table_free(tb);
    return rc;
}
