/* acoustic.c - modal solution of the acoustic disk (seed appendix J section 2).
 *
 * p(r, z, t) = sum_m J0(k_m r) [psi_sm(z) Q_m(t) + sum_n a_mn(t) sin(k_zn z)]        (Eq. (2), (5b), (8))
 * with J0(k_m r_d) = 0 (Eq. (6a)), Q_m(t) the J0 coefficient of the face pressure (Eq. (6b)),
 * psi_sm the static axial factor: cosh(k_m (h - z)) / cosh(k_m h) for a rigid back face and
 * sinh(k_m (h - z)) / sinh(k_m h) for a free one (Eq. (5b), (6c), written so that nothing
 * overflows). The dynamic eigenfunctions vanish on the excited face, sin(k_zn z) with
 * k_zn h = (n - 1/2) pi (rigid back) or n pi (free back); Eq. (9b) of the seed prints cos for the
 * rigid case, which does not satisfy its own homogeneous condition p_d(r, 0) = 0. omega_mn =
 * c_b (k_m^2 + k_zn^2)^(1/2) (Eq. (9c)). The coefficients obey (Eq. (10), with the damping of
 * (A12) projected onto the modes: 2 zeta omega = nu~ k_mn^2)
 *     a_mn'' + nu~ k_mn^2 a_mn' + omega_mn^2 a_mn = -N_mn Q_m''(t),
 *     N_mn = (2/h) int_0^h psi_sm sin(k_zn z) dz (closed form).
 * Prescribed pressure: Q_m = amp beta_m f(t), integrated exactly (wt__osc_response, waves_history.c).
 * Prescribed acceleration (Eq. (3)-(5a)): the footprint is cut into n_rings equal rings, each
 * carrying an unknown uniform pressure q_k(t), piecewise linear on a grid of step dt. At every
 * step the rings' pressures are solved from dp/dz(r_cl, 0, t) = -rho a(t) at the ring centres
 * (the Euler equation (A4) for an acceleration a into the disk); the modal state advances
 * exactly between grid points. This replaces the seed's "time dependent influence
 * coefficients" built on f_w'''' by the same collocation with exact piecewise-linear weights.
 */
#include "waves/acoustic.h"

#include <gsl/gsl_linalg.h>
#include <gsl/gsl_sf_bessel.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void wt__acoustic_spec_default(wt_acoustic_spec *s)
{
    memset(s, 0, sizeof *s);
    double E = 3.1e8, nu = 0.48;
    s->rho = 930.0;
    s->c_b = sqrt(E / (3.0 * (1.0 - 2.0 * nu)) / s->rho);
    s->h = 0.0127;
    s->r_d = 0.0254;
    s->r_p = 0.00635;
    s->kind = WT_AC_PRESSURE;
    s->amp = 1.0;
    s->n_r = 60;
    s->n_z = 200;
    s->n_rings = 12;
    s->dt = 2e-8;
}

static int spec_ok(const wt_acoustic_spec *s)
{
    return s->rho > 0 && s->c_b > 0 && s->h > 0 && s->r_d > 0 && s->r_p > 0 && s->r_p <= s->r_d && s->visc >= 0 &&
           s->n_r >= 1 && s->n_r <= 5000 && s->n_z >= 1 && s->n_z <= 20000 && (s->kind == WT_AC_PRESSURE || s->kind == WT_AC_ACCEL) &&
           isfinite(s->amp) && (s->kind == WT_AC_PRESSURE || (s->n_rings >= 1 && s->n_rings <= 500 && s->dt > 0));
}

static double kz(const wt_acoustic_spec *s, int n) /* n = 1.. */
{
    return (s->back_free ? n : n - 0.5) * M_PI / s->h;
}

void wt__acoustic_freqs(const wt_acoustic_spec *s, double *out)
{
    for (int n = 1; n <= s->n_z; n++)
        for (int m = 1; m <= s->n_r; m++) {
            double k = gsl_sf_bessel_zero_J0(m) / s->r_d, q = kz(s, n);
            out[(m - 1) + (size_t)s->n_r * (n - 1)] = s->c_b * sqrt(k * k + q * q) / (2 * M_PI);
        }
}

/* psi_s(z) and psi_s'(0) */
static double psi_s(const wt_acoustic_spec *s, double k, double z)
{
    double e1 = exp(-k * z), e2 = exp(-k * (2 * s->h - z)), d = exp(-2 * k * s->h);
    return s->back_free ? (e1 - e2) / (1 - d) : (e1 + e2) / (1 + d);
}
static double psi_s_dz0(const wt_acoustic_spec *s, double k)
{
    double d = exp(-2 * k * s->h);
    return s->back_free ? -k * (1 + d) / (1 - d) : -k * (1 - d) / (1 + d);
}
static double n_sd(const wt_acoustic_spec *s, double k, double q)
{
    double h = s->h, e = exp(-k * h), d = e * e, sq = sin(q * h), cq = cos(q * h), den = k * k + q * q;
    double A = (q - e * (k * sq + q * cq)) / den, B = (e * (k * sq - q * cq) + q * d) / den;
    return 2.0 / h * (s->back_free ? (A - B) / (1 - d) : (A + B) / (1 + d));
}
/* J0 coefficient of a unit pressure on the ring r0 <= r <= r1 (Eq. (6b)) */
static double beta_ring(const wt_acoustic_spec *s, double k, double r0, double r1)
{
    double j1d = gsl_sf_bessel_J1(k * s->r_d);
    return 2.0 * (r1 * gsl_sf_bessel_J1(k * r1) - r0 * gsl_sf_bessel_J1(k * r0)) / (s->r_d * s->r_d * j1d * j1d * k);
}

static wt_status modal_pressure(const wt_acoustic_spec *s, const wt_waves_history *h, int nst, const double *r,
                                const double *z, int nt, const double *t, double *out, wt_progress *pg)
{
    int NR = s->n_r, NZ = s->n_z;
    double *y = malloc(sizeof(double) * 3 * nt), *qv = y ? y + nt : NULL, *qd = y ? qv + nt : NULL;
    if (!y) return WT_ENOMEM;
    memset(out, 0, sizeof(double) * nst * nt);
    for (int i = 0; i < nt; i++) {
        qv[i] = wt__waves_history_eval(h, t[i]);
        qd[i] = wt__waves_history_slope(h, t[i]);
    }
    for (int m = 1; m <= NR; m++) {
        double k = gsl_sf_bessel_zero_J0(m) / s->r_d, beta = s->amp * beta_ring(s, k, 0.0, s->r_p);
        for (int st = 0; st < nst; st++) {
            double j0 = gsl_sf_bessel_J0(k * r[st]) * beta, ps = psi_s(s, k, z[st]);
            for (int i = 0; i < nt; i++) out[st * nt + i] += j0 * ps * qv[i];
        }
        for (int n = 1; n <= NZ; n++) {
            double q = kz(s, n), kk = sqrt(k * k + q * q), w = s->c_b * kk, zeta = s->visc * kk / (2 * s->c_b);
            double N = n_sd(s, k, q);
            /* a_mn = -N y'' with y'' + 2 zeta w y' + w^2 y = f: the response to -N f'' */
            wt_status e = wt__osc_response_q(h, w, zeta, t, (size_t)nt, qv, qd, NULL, NULL, y, NULL);
            if (e) {
                free(y);
                return e;
            }
            for (int i = 0; i < nt; i++) y[i] *= -N;
            for (int st = 0; st < nst; st++) {
                double c = gsl_sf_bessel_J0(k * r[st]) * beta * sin(q * z[st]);
                for (int i = 0; i < nt; i++) out[st * nt + i] += c * y[i];
            }
        }
        wt_status e = wt_progress_check(pg);
        if (e) {
            free(y);
            return e;
        }
    }
    free(y);
    return WT_OK;
}

static wt_status modal_accel(const wt_acoustic_spec *s, const wt_waves_history *h, int nst, const double *r,
                             const double *z, int nt, const double *t, double *out, wt_progress *pg)
{
    int NR = s->n_r, NZ = s->n_z, R = s->n_rings;
    size_t NM = (size_t)NR * NZ;
    double dt = s->dt, tmax = t[nt - 1];
    long J = (long)ceil(tmax / dt - 1e-9) + 1;
    if (fabs(wt__waves_history_eval(h, 0.0)) > 0) return WT_EINVAL; /* the acceleration must start from rest */
    double *km = malloc(sizeof(double) * NR), *G = calloc(NR, sizeof(double)), *beta = malloc(sizeof(double) * NR * R);
    double *N = malloc(sizeof(double) * NM), *P11 = malloc(sizeof(double) * NM), *P12 = malloc(sizeof(double) * NM),
           *P21 = malloc(sizeof(double) * NM), *P22 = malloc(sizeof(double) * NM), *ad = calloc(NM, sizeof(double)),
           *vd = calloc(NM, sizeof(double)), *Q = calloc(NR, sizeof(double)), *Sp = calloc(NR, sizeof(double)),
           *Qn = malloc(sizeof(double) * NR), *kn = malloc(sizeof(double) * NM), *j0c = malloc(sizeof(double) * NR * R),
           *sumk = malloc(sizeof(double) * NR), *pg_hist = malloc(sizeof(double) * nst * (J + 1)),
           *stj = malloc(sizeof(double) * NR * nst), *sts = malloc(sizeof(double) * NZ * nst), *stp = malloc(sizeof(double) * NR * nst);
    gsl_matrix *A = gsl_matrix_alloc(R, R);
    gsl_vector *b = gsl_vector_alloc(R), *x = gsl_vector_alloc(R);
    gsl_permutation *perm = gsl_permutation_alloc(R);
    wt_status st = WT_OK;
    if (!km || !G || !beta || !N || !P11 || !P12 || !P21 || !P22 || !ad || !vd || !Q || !Sp || !Qn || !kn || !j0c ||
        !sumk || !pg_hist || !stj || !sts || !stp || !A || !b || !x || !perm) {
        st = WT_ENOMEM;
        goto done;
    }
    double drp = s->r_p / R;
    for (int m = 0; m < NR; m++) {
        double k = km[m] = gsl_sf_bessel_zero_J0(m + 1) / s->r_d;
        for (int kr = 0; kr < R; kr++) {
            beta[m * R + kr] = beta_ring(s, k, kr * drp, (kr + 1) * drp);
            j0c[m * R + kr] = gsl_sf_bessel_J0(k * (kr + 0.5) * drp);
        }
        G[m] = psi_s_dz0(s, k);
        for (int n = 0; n < NZ; n++) {
            size_t i = (size_t)m * NZ + n;
            double q = kz(s, n + 1), kk = sqrt(k * k + q * q), w = s->c_b * kk, zeta = s->visc * kk / (2 * s->c_b);
            N[i] = n_sd(s, k, q);
            kn[i] = q;
            wt_osc_step os; /* free motion over a step (the load enters as velocity jumps) */
            wt__osc_step_init(&os, w, zeta, dt);
            P11[i] = os.a11;
            P12[i] = os.a12;
            P21[i] = os.a21;
            P22[i] = os.a22;
            G[m] -= q * os.a12 * N[i] / dt;
        }
        for (int k2 = 0; k2 < nst; k2++) {
            stj[m * nst + k2] = gsl_sf_bessel_J0(k * r[k2]);
            stp[m * nst + k2] = psi_s(s, k, z[k2]);
        }
    }
    for (int n = 0; n < NZ; n++)
        for (int k2 = 0; k2 < nst; k2++) sts[n * nst + k2] = sin(kz(s, n + 1) * z[k2]);
    for (int l = 0; l < R; l++)
        for (int kr = 0; kr < R; kr++) {
            double v = 0;
            for (int m = 0; m < NR; m++) v += j0c[m * R + l] * G[m] * beta[m * R + kr];
            gsl_matrix_set(A, l, kr, v);
        }
    int sg;
    if (gsl_linalg_LU_decomp(A, perm, &sg) || fabs(gsl_linalg_LU_det(A, sg)) == 0.0) {
        st = WT_ESOLVER;
        goto done;
    }
    for (int k2 = 0; k2 < nst; k2++) pg_hist[k2 * (J + 1)] = 0.0;
    for (long j = 1; j <= J; j++) {
        double tj = j * dt, acc = s->amp * wt__waves_history_eval(h, tj);
        /* known part of a_d(t_j) and its contribution to dp/dz at the ring centres */
        for (int m = 0; m < NR; m++) {
            double sk = 0;
            for (int n = 0; n < NZ; n++) {
                size_t i = (size_t)m * NZ + n;
                double known = P11[i] * ad[i] + P12[i] * (vd[i] + N[i] * Sp[m] + N[i] * Q[m] / dt);
                sk += kn[i] * known;
            }
            sumk[m] = sk;
        }
        for (int l = 0; l < R; l++) {
            double v = -s->rho * acc;
            for (int m = 0; m < NR; m++) v -= j0c[m * R + l] * sumk[m];
            gsl_vector_set(b, l, v);
        }
        gsl_linalg_LU_solve(A, perm, b, x);
        for (int m = 0; m < NR; m++) {
            double v = 0;
            for (int kr = 0; kr < R; kr++) v += beta[m * R + kr] * gsl_vector_get(x, kr);
            Qn[m] = v;
        }
        for (int m = 0; m < NR; m++) {
            double S = (Qn[m] - Q[m]) / dt;
            for (int n = 0; n < NZ; n++) {
                size_t i = (size_t)m * NZ + n;
                double vp = vd[i] - N[i] * (S - Sp[m]), a0 = ad[i];
                ad[i] = P11[i] * a0 + P12[i] * vp;
                vd[i] = P21[i] * a0 + P22[i] * vp;
            }
            Sp[m] = S;
            Q[m] = Qn[m];
        }
        for (int k2 = 0; k2 < nst; k2++) {
            double p = 0;
            for (int m = 0; m < NR; m++) {
                double pm = stp[m * nst + k2] * Q[m];
                for (int n = 0; n < NZ; n++) pm += ad[(size_t)m * NZ + n] * sts[n * nst + k2];
                p += stj[m * nst + k2] * pm;
            }
            pg_hist[k2 * (J + 1) + j] = p;
        }
        if ((j & 63) == 0 && (st = wt_progress_check(pg))) goto done;
    }
    for (int k2 = 0; k2 < nst; k2++)
        for (int i = 0; i < nt; i++) {
            double u = t[i] / dt;
            long j0 = (long)floor(u);
            if (j0 < 0) j0 = 0;
            if (j0 >= J) j0 = J - 1;
            double w = u - j0;
            out[k2 * nt + i] = (1 - w) * pg_hist[k2 * (J + 1) + j0] + w * pg_hist[k2 * (J + 1) + j0 + 1];
        }
done:
    free(km), free(G), free(beta), free(N), free(P11), free(P12), free(P21), free(P22), free(ad), free(vd);
    free(Q), free(Sp), free(Qn), free(kn), free(j0c), free(sumk), free(pg_hist), free(stj), free(sts), free(stp);
    gsl_matrix_free(A);
    gsl_vector_free(b);
    gsl_vector_free(x);
    gsl_permutation_free(perm);
    return st;
}

wt_status wt__acoustic_modal(const wt_acoustic_spec *s, const wt_waves_history *h, int nst, const double *r,
                            const double *z, int nt, const double *t, double *out, wt_progress *pg)
{
    if (!spec_ok(s) || nst < 1 || nt < 1 || !(t[0] >= 0)) return WT_EINVAL;
    for (int i = 1; i < nt; i++)
        if (!(t[i] > t[i - 1])) return WT_EINVAL;
    for (int k = 0; k < nst; k++)
        if (!(r[k] >= 0 && r[k] <= s->r_d && z[k] >= 0 && z[k] <= s->h)) return WT_EINVAL;
    return s->kind == WT_AC_PRESSURE ? modal_pressure(s, h, nst, r, z, nt, t, out, pg)
                                     : modal_accel(s, h, nst, r, z, nt, t, out, pg);
}
