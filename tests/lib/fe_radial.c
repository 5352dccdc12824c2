/* fe_radial.c - finite-element / central-difference solver of the radial cylinder problems
 * (see fe_radial.h). The reference the modal solver of solver/waves/waves_plane.c is checked
 * against in tests/validation/val_waves_plane.c and bench/bench_waves_plane.c.
 */
#include "fe_radial.h"

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_sort_vector.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct elem {
    double ra, rb, rc, h;
    double M, L, Lz, mu; /* relaxed moduli */
    int layer;
} elem;

/* The load's prescribed quantity at the inner node: traction (Pa) or displacement (m). */
static double drive(wt_waves_load_kind kind, double amp, const wt_waves_history *h, double t)
{
    if (kind == WT_LOAD_RADIAL_VELOCITY || kind == WT_LOAD_AXIAL_VELOCITY) return amp * wt__waves_history_integral(h, 1, t);
    return amp * wt__waves_history_eval(h, t);
}

/* Linear interpolation of element-centre values f at r, within the layer of the station. */
static double at_centres(const elem *el, size_t ne, const double *f, double r, int layer)
{
    size_t lo = 0, hi = ne - 1;
    while (lo < ne && el[lo].layer != layer) lo++;
    while (hi > lo && el[hi].layer != layer) hi--;
    if (lo == hi) return f[lo];
    size_t i = lo;
    while (i + 1 < hi && el[i + 1].rc < r) i++;
    double w = (r - el[i].rc) / (el[i + 1].rc - el[i].rc);
    return f[i] + w * (f[i + 1] - f[i]);
}

int fe_radial_run(const fe_radial_def *d, wt_waves_load_kind kind, double amp, const wt_waves_history *h,
                  const double *t, size_t n_t, fe_radial_out *st, size_t n_st, long *steps)
{
    if (!d || d->n_layers < 1 || d->elems_per_layer < 2 || n_t < 2) return -1;
    size_t ne = d->n_layers * d->elems_per_layer, nn = ne + 1;
    elem *el = calloc(ne, sizeof *el);
    double *m = calloc(nn, sizeof *m), *r = calloc(nn, sizeof *r);
    double *u0 = calloc(nn, sizeof *u0), *u1 = calloc(nn, sizeof *u1), *u2 = calloc(nn, sizeof *u2);
    double *f = calloc(nn, sizeof *f);
    double *s1 = calloc(ne, sizeof *s1), *s2 = calloc(ne, sizeof *s2), *s3 = calloc(ne, sizeof *s3);
    double *x1 = calloc(ne, sizeof *x1), *x2 = calloc(ne, sizeof *x2); /* SLS internal strains */
    double *e1p = calloc(ne, sizeof *e1p), *e2p = calloc(ne, sizeof *e2p);
    int ok = el && m && r && u0 && u1 && u2 && f && s1 && s2 && s3 && x1 && x2 && e1p && e2p;
    double cmax = 0, hmin = INFINITY;
    if (ok) {
        double ra = d->r_inner;
        size_t e = 0;
        for (size_t l = 0; l < d->n_layers; l++) {
            double rb = d->r_outer[l], E = d->E[l], nu = d->nu[l], rho = d->rho[l];
            double mu = E / (2 * (1 + nu)), M, L, Lz;
            if (d->kind == 1) {
                M = E / (1 - nu * nu);
                L = nu * M;
                Lz = 0;
            } else {
                double lam = E * nu / ((1 + nu) * (1 - 2 * nu));
                M = lam + 2 * mu;
                L = lam;
                Lz = lam;
            }
            double K = d->kind == 2 ? mu : M;
            double c = sqrt(K * (d->visco ? d->tau_s / d->tau_e : 1.0) / rho);
            if (c > cmax) cmax = c;
            for (size_t k = 0; k < d->elems_per_layer; k++, e++) {
                elem *x = &el[e];
                x->ra = ra + (rb - ra) * (double)k / (double)d->elems_per_layer;
                x->rb = k + 1 == d->elems_per_layer ? rb : ra + (rb - ra) * (double)(k + 1) / (double)d->elems_per_layer;
                x->h = x->rb - x->ra;
                x->rc = 0.5 * (x->ra + x->rb);
                x->M = M;
                x->L = L;
                x->Lz = Lz;
                x->mu = mu;
                x->layer = (int)l;
                if (x->h < hmin) hmin = x->h;
                r[e] = x->ra;
                /* lumped mass: int rho N_i r dr over the element */
                m[e] += rho * x->h * (2 * x->ra + x->rb) / 6;
                m[e + 1] += rho * x->h * (x->ra + 2 * x->rb) / 6;
            }
            ra = rb;
        }
        r[ne] = ra;
    }
    if (!ok) {
        free(el), free(m), free(r), free(u0), free(u1), free(u2), free(f), free(s1), free(s2), free(s3);
        free(x1), free(x2), free(e1p), free(e2p);
        return -1;
    }
    double dt_out = t[1] - t[0];
    double cfl = d->cfl > 0 ? d->cfl : 0.9;
    long nsub = (long)ceil(dt_out / (cfl * hmin / cmax));
    double dt = dt_out / (double)nsub;
    int disp_bc = d->inner == 1, fixed = d->outer == 1, shear = d->kind == 2;
    double ratio = d->visco ? d->tau_s / d->tau_e : 1.0;
    double ax = d->visco ? exp(-dt / d->tau_e) : 0.0;
    double cx = d->visco ? 1 - d->tau_e * (1 - ax) / dt : 0.0, bx = d->visco ? (1 - ax) - cx : 0.0;
    /* station geometry */
    long nsteps = 0;
    double time = 0.0;
    size_t kout = 0;
    /* u1 = u(t), u0 = u(t - dt); stresses of u(t) in s1..s3 */
    for (;;) {
        /* stresses and internal forces at `time` */
        if (disp_bc) u1[0] = drive(kind, amp, h, time);
        if (fixed) u1[ne] = 0.0;
        memset(f, 0, nn * sizeof *f);
        for (size_t e = 0; e < ne; e++) {
            const elem *x = &el[e];
            double a = u1[e], b = u1[e + 1];
            if (shear) {
                double g = (b - a) / x->h, tau = x->mu * g;
                if (d->visco) {
                    x1[e] = nsteps ? ax * x1[e] + bx * e1p[e] + cx * g : 0.0;
                    e1p[e] = g;
                    tau = x->mu * (ratio * g - (ratio - 1) * x1[e]);
                }
                s1[e] = tau;
                f[e] -= x->rc * tau;
                f[e + 1] += x->rc * tau;
            } else {
                double er = (b - a) / x->h, et = 0.5 * (a + b) / x->rc, srr, stt, szz;
                if (d->visco) {
                    x1[e] = nsteps ? ax * x1[e] + bx * e1p[e] + cx * er : 0.0;
                    x2[e] = nsteps ? ax * x2[e] + bx * e2p[e] + cx * et : 0.0;
                    e1p[e] = er;
                    e2p[e] = et;
                    double qr = ratio * er - (ratio - 1) * x1[e], qt = ratio * et - (ratio - 1) * x2[e];
                    srr = x->M * qr + x->L * qt;
                    stt = x->L * qr + x->M * qt;
                    szz = x->Lz * (qr + qt);
                } else {
                    srr = x->M * er + x->L * et;
                    stt = x->L * er + x->M * et;
                    szz = x->Lz * (er + et);
                }
                s1[e] = srr;
                s2[e] = stt;
                s3[e] = szz;
                f[e] += -x->rc * srr + 0.5 * x->h * stt;
                f[e + 1] += x->rc * srr + 0.5 * x->h * stt;
            }
        }
        if (!disp_bc) f[0] -= d->r_inner * drive(kind, amp, h, time); /* traction on the inner face pushes outward */
        /* advance */
        for (size_t i = 0; i < nn; i++) u2[i] = 2 * u1[i] - u0[i] - dt * dt * f[i] / m[i];
        if (disp_bc) u2[0] = drive(kind, amp, h, time + dt);
        if (fixed) u2[ne] = 0.0;
        /* sample at output times (time is a multiple of dt_out every nsub steps) */
        if (nsteps % nsub == 0 && kout < n_t) {
            for (size_t q = 0; q < n_st; q++) {
                double rq = st[q].r;
                size_t e = 0;
                while (e + 1 < ne && el[e].rb < rq) e++;
                double w = (rq - el[e].ra) / el[e].h;
                int layer = el[e].layer;
                double uu = u1[e] + w * (u1[e + 1] - u1[e]);
                double vv = ((u2[e] - u0[e]) + w * ((u2[e + 1] - u0[e + 1]) - (u2[e] - u0[e]))) / (2 * dt);
                if (st[q].u) st[q].u[kout] = uu;
                if (st[q].v) st[q].v[kout] = vv;
                if (shear) {
                    if (st[q].trz) st[q].trz[kout] = at_centres(el, ne, s1, rq, layer);
                    if (st[q].srr) st[q].srr[kout] = 0;
                    if (st[q].stt) st[q].stt[kout] = 0;
                    if (st[q].szz) st[q].szz[kout] = 0;
                } else {
                    if (st[q].srr) st[q].srr[kout] = at_centres(el, ne, s1, rq, layer);
                    if (st[q].stt) st[q].stt[kout] = at_centres(el, ne, s2, rq, layer);
                    if (st[q].szz) st[q].szz[kout] = at_centres(el, ne, s3, rq, layer);
                    if (st[q].trz) st[q].trz[kout] = 0;
                }
            }
            kout++;
        }
        if (kout >= n_t) break;
        double *tmp = u0;
        u0 = u1;
        u1 = u2;
        u2 = tmp;
        nsteps++;
        time = (double)nsteps * dt;
    }
    if (steps) *steps = nsteps;
    free(el), free(m), free(r), free(u0), free(u1), free(u2), free(f), free(s1), free(s2), free(s3);
    free(x1), free(x2), free(e1p), free(e2p);
    return 0;
}

/* Tridiagonal stiffness (diag kd, off-diagonal ko[i] between i and i+1) and lumped masses of
 * the free nodes; returns the number of free nodes (0 on failure). */
static size_t assemble(const fe_radial_def *d, double **kd_out, double **ko_out, double **m_out)
{
    size_t ne = d->n_layers * d->elems_per_layer, nn = ne + 1;
    double *kd = calloc(nn, sizeof *kd), *ko = calloc(nn, sizeof *ko), *m = calloc(nn, sizeof *m);
    if (!kd || !ko || !m) {
        free(kd), free(ko), free(m);
        return 0;
    }
    double ra = d->r_inner;
    size_t e = 0;
    for (size_t l = 0; l < d->n_layers; l++) {
        double rb = d->r_outer[l], E = d->E[l], nu = d->nu[l], rho = d->rho[l], mu = E / (2 * (1 + nu)), M, L;
        if (d->kind == 1) {
            M = E / (1 - nu * nu);
            L = nu * M;
        } else {
            double lam = E * nu / ((1 + nu) * (1 - 2 * nu));
            M = lam + 2 * mu;
            L = lam;
        }
        for (size_t k = 0; k < d->elems_per_layer; k++, e++) {
            double a = ra + (rb - ra) * (double)k / (double)d->elems_per_layer;
            double b = k + 1 == d->elems_per_layer ? rb : ra + (rb - ra) * (double)(k + 1) / (double)d->elems_per_layer;
            double h = b - a, rc = 0.5 * (a + b), kaa, kab, kbb;
            if (d->kind == 2) {
                kaa = kbb = rc * mu / h;
                kab = -rc * mu / h;
            } else {
                kaa = rc * M / h - L + h * M / (4 * rc);
                kab = -rc * M / h + h * M / (4 * rc);
                kbb = rc * M / h + L + h * M / (4 * rc);
            }
            kd[e] += kaa;
            kd[e + 1] += kbb;
            ko[e] += kab;
            m[e] += rho * h * (2 * a + b) / 6;
            m[e + 1] += rho * h * (a + 2 * b) / 6;
        }
        ra = rb;
    }
    /* drop the prescribed nodes: the inner one (displacement) and the outer one (fixed) */
    size_t first = d->inner == 1 ? 1 : 0, last = d->outer == 1 ? nn - 2 : nn - 1, n = last - first + 1;
    memmove(kd, kd + first, n * sizeof *kd);
    memmove(ko, ko + first, n * sizeof *ko);
    memmove(m, m + first, n * sizeof *m);
    *kd_out = kd;
    *ko_out = ko;
    *m_out = m;
    return n;
}

long fe_radial_count_below(const fe_radial_def *d, double omega)
{
    double *kd, *ko, *m;
    size_t n = assemble(d, &kd, &ko, &m);
    if (!n) return -1;
    long neg = 0;
    double piv = 0, w2 = omega * omega;
    for (size_t i = 0; i < n; i++) {
        double a = kd[i] - w2 * m[i];
        piv = i ? a - ko[i - 1] * ko[i - 1] / piv : a;
        if (piv == 0) piv = -1e-300;
        if (piv < 0) neg++;
    }
    free(kd), free(ko), free(m);
    return neg;
}

int fe_radial_eigen(const fe_radial_def *d, size_t nwant, double *omega)
{
    double *kd, *ko, *m;
    size_t n = assemble(d, &kd, &ko, &m);
    if (!n || nwant > n) return -1;
    gsl_matrix *A = gsl_matrix_calloc(n, n);
    gsl_vector *ev = gsl_vector_alloc(n);
    gsl_eigen_symm_workspace *w = gsl_eigen_symm_alloc(n);
    int rc = -1;
    if (A && ev && w) {
        for (size_t i = 0; i < n; i++) {
            gsl_matrix_set(A, i, i, kd[i] / m[i]);
            if (i + 1 < n) {
                double v = ko[i] / sqrt(m[i] * m[i + 1]);
                gsl_matrix_set(A, i, i + 1, v);
                gsl_matrix_set(A, i + 1, i, v);
            }
        }
        if (gsl_eigen_symm(A, ev, w) == 0) {
            gsl_sort_vector(ev);
            for (size_t j = 0; j < nwant; j++) omega[j] = sqrt(fmax(0.0, gsl_vector_get(ev, j)));
            rc = 0;
        }
    }
    gsl_eigen_symm_free(w);
    gsl_vector_free(ev);
    gsl_matrix_free(A);
    free(kd), free(ko), free(m);
    return rc;
}
