/* circ.c - transient waves in a plane-strain hollow cylinder whose modulus varies around the
 * circumference, E(theta) = E0 (1 + sum_l c_l cos l theta) with nu fixed (seed appendix M
 * section 2; appendices B and C), loaded by a uniform pressure p0 f(t) on the bore r = r_p and free
 * at r = r_o.
 *
 * Trial functions (Eq. (11)): the homogeneous asymmetric modes u = phi_mn(r) cos n theta,
 * v = psi_mn(r) sin n theta of Eq. (6)-(10) and (B1): potentials J_n, Y_n of k_e r and k_s r whose
 * 4x4 boundary determinant (Eq. (10)) vanishes; the axisymmetric harmonic n = 0 (torsion
 * decoupled) is the plane-strain problem, whose modes come from waves_plane.c. Only the harmonics
 * n = 0, g, 2g, ... couple to the pressure (g = gcd of the modulation orders).
 *
 * Coupled stiffness: the seed writes K_c (Eq. (15)-(17)) from the strong form with the products
 * Theta^(1..4) R^(1..4). Because every trial function is traction free at both surfaces for any
 * E(theta) (traction scales with E(theta)), integrating by parts turns it into the symmetric
 * energy form K_ij = int int (1 + e(theta)) [lambda0 Delta_i Delta_j + 2 mu0 (eps_rr eps_rr +
 * eps_tt eps_tt) + mu0 gam_i gam_j] r dr dtheta, which is what is built here: the theta integrals
 * of triple cosine / sine products in closed form (the Theta of Eq. (15b)), the r integrals by
 * composite Gauss-Legendre quadrature. For a homogeneous cylinder K = omega^2 M (Eq. (16)).
 * The coupled eigenproblem (K_c - M_c omega^2) a = 0 (Eq. (17)) is solved with
 * gsl_eigen_gensymmv.
 *
 * Static solution (Eq. (C8)-(C10)): u_s = u_s0(r) + sum b_mn (phi, psi)_mn, u_s0 the homogeneous
 * Lame solution (C9); the m = 1, n >= 2 modes are dropped from the static set as Appendix C says
 * (keep_m1 restores them). Optionally (enrich) the homogeneous static solutions of Eq. (C1)-(C7)
 * with sigma_rr(r_p) = cos n theta join the static set: unlike the modes they carry traction on
 * the bore, which the true static field needs there (the modulus times the Lame strain does not
 * give a uniform sigma_rr).
 *
 * Transient (Eq. (19)-(23)): u = u_s f(t) + sum_i c_i(t) Phi_ci with
 * c_i'' + omega_ci^2 c_i = -(N_si/N_ii) f''(t), integrated exactly for the piecewise-linear f
 * by the modal oscillator of waves_history.c (wt__osc_response_q).
 *
 * Stresses: from the constitutive law (2a) with the local modulus. With nu = 0.48, lambda/mu = 24
 * magnifies any error of the truncated expansion's volumetric strain in sigma_tt, so at the bore
 * the solver also reports sigma_tt_bc = sigma_rr nu/(1-nu) + E(theta)/(1-nu^2) eps_tt with
 * sigma_rr = -p0 f imposed: the plane-strain hoop stress that the traction condition implies,
 * which needs only the hoop strain (u + dv/dtheta)/r.
 */
#include "waves/circ.h"
#include "waves/waves_plane.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_bessel.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define QPTS 10

/* ---------------------------------------------------------------- homogeneous modes */

/* Column j of the mode basis (0: J_n(k_e r) dilatation potential, 1: J_n(k_s r) shear potential,
 * 2, 3: the same with Y_n) at r: f = {U, U', V, V'} of u = U cos n theta, v = V sin n theta (B1). */
/* Z_n(x), Z_{n+1}(x) for Z = J (y = 0) or Y (y = 1). Upward recurrence from orders 0 and 1,
 * which is stable for Y always and for J while x > n + 1; GSL's arrays (downward recurrence)
 * otherwise. The upward path avoids GSL's continued fraction, the cost of the quadrature. */
static int bessel_pair(int n, double x, int y, double z[2])
{
    if (!y && x <= n + 1.0) return gsl_sf_bessel_Jn_array(n, n + 1, x, z);
    gsl_sf_result a, b;
    int st = y ? gsl_sf_bessel_Y0_e(x, &a) : gsl_sf_bessel_J0_e(x, &a);
    if (!st) st = y ? gsl_sf_bessel_Y1_e(x, &b) : gsl_sf_bessel_J1_e(x, &b);
    if (st) return st;
    double zm = a.val, z0 = b.val; /* orders k - 1, k with k = 1 */
    if (n == 0) {
        z[0] = zm;
        z[1] = z0;
        return 0;
    }
    for (int k = 1; k <= n; k++) {
        double zp = 2.0 * k / x * z0 - zm;
        zm = z0;
        z0 = zp;
    }
    z[0] = zm;
    z[1] = z0;
    return 0;
}

static int col_eval(int n, int j, double omega, double ce, double cs, double r, double f[4])
{
    double k = (j == 0 || j == 2) ? omega / ce : omega / cs, x = k * r, z[2];
    int st = bessel_pair(n, x, j >= 2, z);
    if (st) return st;
    double Z = z[0], Zp = n * Z / x - z[1], Zpp = -Zp / x - (1.0 - (double)n * n / (x * x)) * Z;
    double A = Z, A1 = k * Zp, A2 = k * k * Zpp;
    if (j == 0 || j == 2) { /* u = grad phi */
        f[0] = A1;
        f[1] = A2;
        f[2] = -n * A / r;
        f[3] = -n * (A1 / r - A / (r * r));
    } else { /* u = curl (xi e_z) */
        f[0] = n * A / r;
        f[1] = n * (A1 / r - A / (r * r));
        f[2] = -A1;
        f[3] = -A2;
    }
    return 0;
}

/* sigma_rr / mu and tau_rt / mu of {U, U', V, V'} (harmonic n). */
static void traction(int n, double beta, double r, const double f[4], double *srr, double *trt)
{
    *srr = (beta + 2.0) * f[1] + beta * (f[0] + n * f[2]) / r;
    *trt = -n * f[0] / r + f[3] - f[2] / r;
}

typedef struct det_ctx {
    int n;
    double beta, ce, cs, r0, r1;
    double B[16], colscale[4];
    int bad;
} det_ctx;

/* Fills the column- and row-scaled boundary matrix of Eq. (10) (n >= 1; the axisymmetric order
 * n = 0 is the plane-strain problem of waves_plane.c). */
static void bmatrix(det_ctx *d, double omega)
{
    int n = d->n;
    double raw[4][4];
    for (int c = 0; c < 4; c++) {
        double f[4], s0, t0, s1, t1;
        if (col_eval(n, c, omega, d->ce, d->cs, d->r0, f)) d->bad = 1;
        traction(n, d->beta, d->r0, f, &s0, &t0);
        if (col_eval(n, c, omega, d->ce, d->cs, d->r1, f)) d->bad = 1;
        traction(n, d->beta, d->r1, f, &s1, &t1);
        raw[0][c] = s0;
        raw[1][c] = t0;
        raw[2][c] = s1;
        raw[3][c] = t1;
    }
    for (int c = 0; c < 4; c++) {
        double m = 0;
        for (int i = 0; i < 4; i++) m = fmax(m, fabs(raw[i][c]));
        d->colscale[c] = m > 0 ? 1.0 / m : 1.0;
        for (int i = 0; i < 4; i++) raw[i][c] *= d->colscale[c];
    }
    for (int i = 0; i < 4; i++) {
        double m = 0;
        for (int c = 0; c < 4; c++) m = fmax(m, fabs(raw[i][c]));
        for (int c = 0; c < 4; c++) d->B[i * 4 + c] = m > 0 ? raw[i][c] / m : raw[i][c];
    }
}

static double det_fn(double omega, void *p)
{
    det_ctx *d = p;
    const int nc = 4;
    bmatrix(d, omega);
    double a[16];
    memcpy(a, d->B, sizeof(double) * nc * nc);
    gsl_matrix_view A = gsl_matrix_view_array(a, nc, nc);
    gsl_permutation *perm = gsl_permutation_alloc(nc);
    int sg;
    if (!perm) {
        d->bad = 1;
        return 0;
    }
    gsl_linalg_LU_decomp(&A.matrix, perm, &sg);
    double det = gsl_linalg_LU_det(&A.matrix, sg);
    gsl_permutation_free(perm);
    return det;
}

/* Null vector of the boundary matrix at a root: coefficients of the 4 columns (unscaled). */
static int null_vector(det_ctx *d, double omega, double c[4], double *rel_sing)
{
    const int nc = 4;
    bmatrix(d, omega);
    double a[16], v[16], s[4], w[4];
    memcpy(a, d->B, sizeof(double) * nc * nc);
    gsl_matrix_view A = gsl_matrix_view_array(a, nc, nc), V = gsl_matrix_view_array(v, nc, nc);
    gsl_vector_view S = gsl_vector_view_array(s, nc), W = gsl_vector_view_array(w, nc);
    if (gsl_linalg_SV_decomp(&A.matrix, &V.matrix, &S.vector, &W.vector)) return -1;
    *rel_sing = s[nc - 1] / s[0];
    for (int i = 0; i < nc; i++) c[i] = v[i * nc + nc - 1] * d->colscale[i];
    return 0;
}

/* The scan polls the cancel flag of pg (may be NULL) every 64 steps. */
static wt_status find_modes(int n, double r0, double r1, double ce, double cs, double beta, int count,
                            double *omega, double (*coef)[4], wt_progress *pg)
{
    det_ctx d = {.n = n, .beta = beta, .ce = ce, .cs = cs, .r0 = r0, .r1 = r1};
    double dw = M_PI * cs / (r1 - r0) / 32.0, w0 = 0.02 * dw;
    double f0 = det_fn(w0, &d);
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!s) return WT_ENOMEM;
    gsl_function F = {det_fn, &d};
    int found = 0;
    wt_status st = WT_OK;
    for (long it = 0; found < count; it++) {
        if (it > 4000000) {
            st = WT_ESOLVER;
            break;
        }
        if ((it & 63) == 63 && (st = wt_progress_check(pg)) != WT_OK) break;
        double w1 = w0 + dw, f1 = det_fn(w1, &d);
        if (d.bad) {
            st = WT_ESOLVER;
            break;
        }
        if (f1 == 0.0 || (f0 < 0) != (f1 < 0)) {
            double root = w1;
            if (f1 != 0.0) {
                gsl_root_fsolver_set(s, &F, w0, w1);
                for (int k = 0; k < 200; k++) {
                    gsl_root_fsolver_iterate(s);
                    double lo = gsl_root_fsolver_x_lower(s), hi = gsl_root_fsolver_x_upper(s);
                    root = gsl_root_fsolver_root(s);
                    if (gsl_root_test_interval(lo, hi, 0.0, 1e-14) == GSL_SUCCESS) break;
                }
            }
            double rs;
            if (null_vector(&d, root, coef ? coef[found] : (double[4]){0}, &rs) || rs > 1e-6) {
                st = WT_ESOLVER;
                break;
            }
            omega[found++] = root;
            f1 = det_fn(w1 + 1e-9 * dw, &d);
        }
        w0 = w1;
        f0 = f1;
    }
    gsl_root_fsolver_free(s);
    return st;
}

/* The axisymmetric (n = 0) modes: the plane-strain radial problem with traction-free surfaces,
 * solved by waves_plane.c, 16 modes at a time with the cancel flag of pg (may be NULL) polled
 * between them. */
static wt_status axisym_model(double r_in, double r_out, double E, double rho, double nu, int count, wt_radial **out,
                              wt_progress *pg)
{
    wt_radial_layer_def layer = {r_out, E, rho, nu};
    wt_radial_def d = {WT_RADIAL_PLANE_STRAIN, WT_INNER_TRACTION, WT_OUTER_FREE, r_in, 1, &layer, 0.0};
    wt_status st = wt__radial_create(&d, out, NULL);
    for (int m = 0; st == WT_OK && m < count;) {
        m = m + 16 < count ? m + 16 : count;
        st = wt__radial_solve_modes(*out, (size_t)m);
        if (st == WT_OK) st = wt_progress_check(pg);
    }
    if (st != WT_OK) {
        wt__radial_free(*out);
        *out = NULL;
    }
    return st == WT_ENOMEM || st == WT_ECANCELED ? st : st == WT_OK ? WT_OK : WT_ESOLVER;
}

wt_status wt__circ_homog_freqs(int n, double r_in, double r_out, double c_s, double beta, int count,
                              double *omega)
{
    if (n < 0 || count < 1 || !(r_in > 0) || !(r_out > r_in) || !(c_s > 0) || !(beta > -1)) return WT_EINVAL;
    double ce = c_s * sqrt(beta + 2.0);
    if (n > 0) return find_modes(n, r_in, r_out, ce, c_s, beta, count, omega, NULL, NULL);
    double mu = c_s * c_s, lam = beta * mu; /* unit density */
    wt_radial *rad = NULL;
    wt_status st = axisym_model(r_in, r_out, mu * (3 * lam + 2 * mu) / (lam + mu), 1.0, lam / (2 * (lam + mu)), count, &rad, NULL);
    for (int i = 0; st == WT_OK && i < count; i++) omega[i] = wt__radial_omega(rad, (size_t)i);
    wt__radial_free(rad);
    return st;
}

/* ---------------------------------------------------------------- trial functions */

enum { TF_MODE, TF_RIGID, TF_LAME, TF_ENRICH };

typedef struct tfun {
    int kind, harm, n, m;
    double omega;   /* rad/s (modes) */
    double c[4];    /* mode column coefficients, or power-law coefficients (enrich) */
    double cv[4];   /* enrich: v/u ratio of each power */
    double alpha[4];
    double scale;   /* multiplies every radial function */
} tfun;

struct wt_circ {
    wt_circ_spec s;
    double lam, mu, beta, ce, cs;
    int g;              /* harmonic step */
    int nf;             /* trial functions */
    tfun *f;
    int *hstart, *hcount; /* functions of harmonic h: f[hstart[h] .. + hcount[h]] */
    int nd, *dyn;       /* dynamic set (modes incl. rigid) */
    int ns, *sta;       /* static unknowns (Lame excluded: its coefficient is 1) */
    int lame;           /* index of u_s0 */
    double *bs;         /* static coefficient of each function (nf) */
    double *wc;         /* coupled omega (nd), rad/s */
    double *fc;         /* coupled frequencies, Hz */
    double *evec;       /* nd x nd, column i = a_i */
    double *q;          /* N_si / N_ii */
    double *fh;         /* uncoupled frequencies (Hz) per harmonic: n_radial each */
    wt_radial *rad;     /* the n = 0 modes (waves_plane.c) */
};

static int gcd(int a, int b) { return b ? gcd(b, a % b) : a; }

/* e(theta) = sum c_l cos l theta */
static double modul(const wt_circ_spec *s, double th)
{
    double e = 0;
    for (int i = 0; i < s->n_cos; i++) e += s->cos_coef[i] * cos(s->cos_order[i] * th);
    return e;
}

static double kd(int x) { return x == 0 ? 1.0 : 0.0; }
/* int_0^2pi (1 + e) cos n cos k, and (1 + e) sin n sin k (Eq. (15b)) */
static double theta_cc(const wt_circ_spec *s, int n, int k)
{
    double v = M_PI * (kd(n - k) + kd(n + k));
    for (int i = 0; i < s->n_cos; i++) {
        int l = s->cos_order[i];
        v += s->cos_coef[i] * 0.5 * M_PI * (kd(l + n + k) + kd(l + n - k) + kd(l - n + k) + kd(-l + n + k));
    }
    return v;
}
static double theta_ss(const wt_circ_spec *s, int n, int k)
{
    double v = M_PI * (kd(n - k) - kd(n + k));
    for (int i = 0; i < s->n_cos; i++) {
        int l = s->cos_order[i];
        v += s->cos_coef[i] * 0.5 * M_PI * (kd(n - k - l) + kd(n - k + l) - kd(n + k - l) - kd(n + k + l));
    }
    return v;
}

/* {U, U', V, V'} of a trial function at r (0 on Bessel failure). */
static int tf_eval(const wt_circ *c, const tfun *t, double r, double f[4])
{
    f[0] = f[1] = f[2] = f[3] = 0;
    switch (t->kind) {
    case TF_MODE:
        if (t->n == 0) { /* u = phi(r), v = 0 */
            wt__radial_mode(c->rad, (size_t)(t->m - 1), r, &f[0], &f[1]);
            break;
        }
        for (int j = 0; j < 4; j++) {
            if (t->c[j] == 0) continue;
            double g[4];
            if (col_eval(t->n, j, t->omega, c->ce, c->cs, r, g)) return -1;
            for (int i = 0; i < 4; i++) f[i] += t->c[j] * g[i];
        }
        break;
    case TF_RIGID:
        f[0] = 1;
        f[2] = -1;
        break;
    case TF_LAME: { /* (C9): u = A r + B / r */
        double rp = c->s.r_inner, ro = c->s.r_outer, d = ro * ro - rp * rp;
        double B = c->s.p0 * rp * rp * ro * ro / (2.0 * c->mu * d), A = c->s.p0 * rp * rp / (2.0 * (c->lam + c->mu) * d);
        f[0] = A * r + B / r;
        f[1] = A - B / (r * r);
        break;
    }
    case TF_ENRICH:
        for (int j = 0; j < 4; j++) {
            double x = r / c->s.r_inner, p = pow(x, t->alpha[j]), dp = t->alpha[j] * p / r;
            f[0] += t->c[j] * p;
            f[1] += t->c[j] * dp;
            f[2] += t->c[j] * t->cv[j] * p;
            f[3] += t->c[j] * t->cv[j] * dp;
        }
        break;
    }
    for (int i = 0; i < 4; i++) f[i] *= t->scale;
    return 0;
}

/* Homogeneous static solution of harmonic n >= 2 with sigma_rr(r_p) = -mu0 cos n theta (a unit
 * pressure in units of mu0), tau = 0 at r_p, free at r_o (Eq. (C1)-(C7)). */
static int enrich_build(const wt_circ *c, int n, tfun *t)
{
    double b = c->beta, M[16], rhs[4] = {-1, 0, 0, 0};
    t->alpha[0] = n + 1;
    t->alpha[1] = n - 1;
    t->alpha[2] = -(n - 1);
    t->alpha[3] = -(n + 1);
    for (int j = 0; j < 4; j++) {
        double a = t->alpha[j];
        double r1a = (b + 2) * (a * a - 1) - (double)n * n, r1b = n * ((b + 1) * a - (b + 3));
        double r2a = -n * ((b + 1) * a + (b + 3)), r2b = (a * a - 1) - (b + 2) * n * n;
        /* null vector (1, cv) of the 2x2 (C2), from the better-conditioned row */
        if (fabs(r1b) >= fabs(r2b)) t->cv[j] = -r1a / r1b;
        else t->cv[j] = -r2a / r2b;
    }
    for (int j = 0; j < 4; j++) {
        tfun tj = *t;
        for (int i = 0; i < 4; i++) tj.c[i] = (i == j);
        tj.scale = 1;
        double f[4], s0, t0, s1, t1;
        tf_eval(c, &tj, c->s.r_inner, f);
        traction(n, b, c->s.r_inner, f, &s0, &t0);
        tf_eval(c, &tj, c->s.r_outer, f);
        traction(n, b, c->s.r_outer, f, &s1, &t1);
        M[0 * 4 + j] = s0;
        M[1 * 4 + j] = t0;
        M[2 * 4 + j] = s1;
        M[3 * 4 + j] = t1;
    }
    gsl_matrix_view A = gsl_matrix_view_array(M, 4, 4);
    gsl_vector_view B = gsl_vector_view_array(rhs, 4);
    gsl_vector_view X = gsl_vector_view_array(t->c, 4);
    gsl_permutation *p = gsl_permutation_alloc(4);
    int sg, st = p ? gsl_linalg_LU_decomp(&A.matrix, p, &sg) : -1;
    if (!st) st = gsl_linalg_LU_solve(&A.matrix, p, &B.vector, &X.vector);
    gsl_permutation_free(p);
    t->scale = 1;
    return st;
}

void wt__circ_spec_default(wt_circ_spec *s)
{
    memset(s, 0, sizeof *s);
    s->E = 3.1e8;
    s->rho = 930.0;
    s->nu = 0.48;
    s->r_inner = 0.00635;
    s->r_outer = 0.0762;
    s->p0 = 1.0;
    s->n_radial = 40;
    s->n_harm = 3;
    s->keep_m1 = 1; /* the trial set validated against 2-D finite elements (docs/validation.md) */
    s->enrich = 1;
}

void wt__circ_free(wt_circ *c)
{
    if (!c) return;
    free(c->f);
    free(c->hstart);
    free(c->hcount);
    free(c->dyn);
    free(c->sta);
    free(c->bs);
    free(c->wc);
    free(c->fc);
    free(c->evec);
    free(c->q);
    free(c->fh);
    wt__radial_free(c->rad);
    free(c);
}

const double *wt__circ_mode_freqs(const wt_circ *c, int harm, int *count)
{
    if (harm < 0 || harm >= c->s.n_harm) {
        *count = 0;
        return NULL;
    }
    *count = c->s.n_radial;
    return c->fh + (size_t)harm * c->s.n_radial;
}

const double *wt__circ_coupled_freqs(const wt_circ *c, int *count)
{
    *count = c->nd;
    return c->fc;
}

/* Per harmonic, Q x nfun matrices of sqrt(w r) times Delta, eps_rr, eps_tt, gamma, U, V. */
typedef struct harm_q {
    gsl_matrix *a[6];
} harm_q;

/* Build step 1: the trial functions of every harmonic (Lame solution, rigid translation, the
 * homogeneous modes and, with enrich, the static solution of order n), their frequencies in fh. */
static wt_status trial_functions(wt_circ *c, wt_progress *pg, wt_error *err)
{
    const wt_circ_spec *s = &c->s;
    int H = s->n_harm, NR = s->n_radial;
    wt_status st = WT_OK;
    int cap = H * (NR + 3) + 1;
    c->f = calloc(cap, sizeof(tfun));
    c->hstart = calloc(H, sizeof(int));
    c->hcount = calloc(H, sizeof(int));
    c->fh = calloc((size_t)H * NR, sizeof(double));
    double *om = malloc(sizeof(double) * NR), (*cf)[4] = malloc(sizeof(double[4]) * NR);
    if (!c->f || !c->hstart || !c->hcount || !c->fh || !om || !cf) st = wt_error_set(err, WT_ENOMEM, "", "out of memory");
    int nf = 0;
    for (int h = 0; st == WT_OK && h < H; h++) {
        int n = h * c->g;
        c->hstart[h] = nf;
        if (n == 0) {
            c->lame = nf;
            c->f[nf++] = (tfun){.kind = TF_LAME, .harm = h, .n = 0, .scale = 1};
        }
        if (n == 1) c->f[nf++] = (tfun){.kind = TF_RIGID, .harm = h, .n = 1, .m = 0, .scale = 1};
        if (n == 0) {
            st = axisym_model(s->r_inner, s->r_outer, s->E, s->rho, s->nu, NR, &c->rad, pg);
            for (int m = 0; st == WT_OK && m < NR; m++) om[m] = wt__radial_omega(c->rad, (size_t)m);
        } else
            st = find_modes(n, s->r_inner, s->r_outer, c->ce, c->cs, c->beta, NR, om, cf, pg);
        if (st) {
            if (st != WT_ECANCELED) st = wt_error_set(err, st, "", "homogeneous modes of order %d not found", n);
            break;
        }
        for (int m = 0; m < NR; m++) {
            tfun t = {.kind = TF_MODE, .harm = h, .n = n, .m = m + 1, .omega = om[m], .scale = 1};
            memcpy(t.c, cf[m], sizeof t.c);
            c->f[nf++] = t;
            c->fh[(size_t)h * NR + m] = om[m] / (2 * M_PI);
        }
        if (s->enrich && n >= 2) {
            tfun t = {.kind = TF_ENRICH, .harm = h, .n = n};
            if (enrich_build(c, n, &t)) {
                st = wt_error_set(err, WT_ESOLVER, "", "static solution of order %d failed", n);
                break;
            }
            c->f[nf++] = t;
        }
        c->hcount[h] = nf - c->hstart[h];
        st = wt_progress_check(pg);
    }
    free(om);
    free(cf);
    c->nf = nf;
    return st;
}

/* The build's workspace: Gauss-Legendre points (rq, wq; Q of them) over P panels of [r_p, r_o],
 * the per-harmonic strain samples and the assembled stiffness and mass. */
typedef struct build_ws {
    int Q;
    gsl_integration_glfixed_table *gl;
    double *rq, *wq;
    harm_q *hq;
    gsl_matrix *K, *M;
} build_ws;

static void ws_free(build_ws *w, int H)
{
    if (w->gl) gsl_integration_glfixed_table_free(w->gl);
    free(w->rq);
    free(w->wq);
    if (w->hq)
        for (int h = 0; h < H; h++)
            for (int k = 0; k < 6; k++) gsl_matrix_free(w->hq[h].a[k]);
    free(w->hq);
    gsl_matrix_free(w->K);
    gsl_matrix_free(w->M);
}

/* Build step 2: the quadrature points and the workspace. */
static wt_status quadrature(const wt_circ *c, build_ws *w, wt_error *err)
{
    const wt_circ_spec *s = &c->s;
    int P = (3 * s->n_radial) / 2 + 30;
    w->Q = P * QPTS;
    w->gl = gsl_integration_glfixed_table_alloc(QPTS);
    w->rq = malloc(sizeof(double) * w->Q);
    w->wq = malloc(sizeof(double) * w->Q);
    w->hq = calloc(s->n_harm, sizeof(harm_q));
    w->K = gsl_matrix_calloc(c->nf, c->nf);
    w->M = gsl_matrix_calloc(c->nf, c->nf);
    if (!w->gl || !w->rq || !w->wq || !w->hq || !w->K || !w->M) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    for (int p = 0; p < P; p++) {
        double a = s->r_inner + (s->r_outer - s->r_inner) * p / P, b = s->r_inner + (s->r_outer - s->r_inner) * (p + 1) / P;
        for (int i = 0; i < QPTS; i++) gsl_integration_glfixed_point(a, b, i, &w->rq[p * QPTS + i], &w->wq[p * QPTS + i], w->gl);
    }
    return WT_OK;
}

/* Build step 3: normalise the modes, int (U^2 + V^2) r dr = 1 (and the other functions likewise),
 * with the sign that makes the bore displacement positive. */
static wt_status normalise(wt_circ *c, const build_ws *w, wt_progress *pg, wt_error *err)
{
    wt_status st;
    for (int i = 0; i < c->nf; i++) {
        double nn = 0, f[4];
        if ((i & 7) == 7 && (st = wt_progress_check(pg))) return st; /* Q Bessel evaluations each */
        for (int q = 0; q < w->Q; q++) {
            if (tf_eval(c, &c->f[i], w->rq[q], f)) return wt_error_set(err, WT_ESOLVER, "", "Bessel function evaluation failed");
            nn += w->wq[q] * w->rq[q] * (f[0] * f[0] + (c->f[i].n ? f[2] * f[2] : 0));
        }
        if (c->f[i].kind == TF_MODE || c->f[i].kind == TF_RIGID) {
            c->f[i].scale = 1.0 / sqrt(nn);
            tf_eval(c, &c->f[i], c->s.r_inner, f);
            if ((fabs(f[0]) > 1e-3 * fabs(f[2]) ? f[0] : f[2]) < 0) c->f[i].scale = -c->f[i].scale;
        } else if (c->f[i].kind == TF_ENRICH)
            c->f[i].scale = 1.0 / sqrt(nn);
    }
    return WT_OK;
}

/* Build step 4: each harmonic's weighted samples of divergence, e_rr, e_tt, gamma_rt, U and V at
 * the quadrature points (Eq. (15)-(16) integrands as products of these). */
static wt_status strain_samples(const wt_circ *c, build_ws *w, wt_progress *pg, wt_error *err)
{
    wt_status st;
    for (int h = 0; h < c->s.n_harm; h++) {
        int nh = c->hcount[h];
        for (int k = 0; k < 6; k++)
            if (!(w->hq[h].a[k] = gsl_matrix_alloc(w->Q, nh))) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
        for (int j = 0; j < nh; j++) {
            const tfun *t = &c->f[c->hstart[h] + j];
            int n = t->n;
            if ((j & 7) == 7 && (st = wt_progress_check(pg))) return st;
            for (int q = 0; q < w->Q; q++) {
                double f[4], r = w->rq[q], sw = sqrt(w->wq[q] * r);
                tf_eval(c, t, r, f);
                double err_ = f[1], ett = (f[0] + n * f[2]) / r, gam = -n * f[0] / r + f[3] - f[2] / r;
                gsl_matrix_set(w->hq[h].a[0], q, j, sw * (err_ + ett));
                gsl_matrix_set(w->hq[h].a[1], q, j, sw * err_);
                gsl_matrix_set(w->hq[h].a[2], q, j, sw * ett);
                gsl_matrix_set(w->hq[h].a[3], q, j, sw * gam);
                gsl_matrix_set(w->hq[h].a[4], q, j, sw * f[0]);
                gsl_matrix_set(w->hq[h].a[5], q, j, sw * f[2]);
            }
        }
        if ((st = wt_progress_check(pg))) return st;
    }
    return WT_OK;
}

/* Build step 5: the stiffness and mass blocks of every pair of harmonics (Eq. (15)-(17)), the
 * modulation entering through the angular integrals theta_cc, theta_ss. */
static wt_status assemble(const wt_circ *c, build_ws *w, wt_progress *pg)
{
    const wt_circ_spec *s = &c->s;
    harm_q *hq = w->hq;
    wt_status st;
    for (int a = 0; a < s->n_harm; a++)
        for (int b = a; b < s->n_harm; b++) {
            int na = a * c->g, nb = b * c->g;
            double tc = theta_cc(s, na, nb), ts = theta_ss(s, na, nb);
            if (fabs(tc) < 1e-14 && fabs(ts) < 1e-14) continue;
            gsl_matrix_view Kb = gsl_matrix_submatrix(w->K, c->hstart[a], c->hstart[b], c->hcount[a], c->hcount[b]);
            gsl_blas_dgemm(CblasTrans, CblasNoTrans, tc * c->lam, hq[a].a[0], hq[b].a[0], 0.0, &Kb.matrix);
            gsl_blas_dgemm(CblasTrans, CblasNoTrans, tc * 2 * c->mu, hq[a].a[1], hq[b].a[1], 1.0, &Kb.matrix);
            gsl_blas_dgemm(CblasTrans, CblasNoTrans, tc * 2 * c->mu, hq[a].a[2], hq[b].a[2], 1.0, &Kb.matrix);
            if (nb > 0 && na > 0)
                gsl_blas_dgemm(CblasTrans, CblasNoTrans, ts * c->mu, hq[a].a[3], hq[b].a[3], 1.0, &Kb.matrix);
            if (a == b) {
                gsl_matrix_view Mb = gsl_matrix_submatrix(w->M, c->hstart[a], c->hstart[a], c->hcount[a], c->hcount[a]);
                double th = na == 0 ? 2 * M_PI : M_PI;
                gsl_blas_dgemm(CblasTrans, CblasNoTrans, s->rho * th, hq[a].a[4], hq[a].a[4], 0.0, &Mb.matrix);
                if (na > 0) gsl_blas_dgemm(CblasTrans, CblasNoTrans, s->rho * th, hq[a].a[5], hq[a].a[5], 1.0, &Mb.matrix);
            }
            if ((st = wt_progress_check(pg))) return st;
        }
    for (int i = 0; i < c->nf; i++)
        for (int j = 0; j < i; j++) {
            gsl_matrix_set(w->K, i, j, gsl_matrix_get(w->K, j, i));
            gsl_matrix_set(w->M, i, j, gsl_matrix_get(w->M, j, i));
        }
    return WT_OK;
}

/* Build step 6: the dynamic set (modes and rigid translation) and the static set (modes, without
 * m = 1, n >= 2 unless keep_m1, and the enrichment). */
static wt_status trial_sets(wt_circ *c, wt_error *err)
{
    int nf = c->nf;
    c->dyn = malloc(sizeof(int) * nf);
    c->sta = malloc(sizeof(int) * nf);
    c->bs = calloc(nf, sizeof(double));
    if (!c->dyn || !c->sta || !c->bs) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    c->nd = c->ns = 0;
    for (int i = 0; i < nf; i++) {
        const tfun *t = &c->f[i];
        if (t->kind == TF_MODE || t->kind == TF_RIGID) c->dyn[c->nd++] = i;
        int in_static = (t->kind == TF_MODE && (c->s.keep_m1 || !(t->m == 1 && t->n >= 2))) || t->kind == TF_ENRICH;
        if (in_static) c->sta[c->ns++] = i;
    }
    return WT_OK;
}

/* Build step 7, the static problem: K_SS b = L_S - K_S,lame (Eq. (C10)). */
static wt_status static_solution(wt_circ *c, const gsl_matrix *K, wt_error *err)
{
    const wt_circ_spec *s = &c->s;
    int ns = c->ns;
    gsl_matrix *A = gsl_matrix_alloc(ns, ns);
    gsl_vector *rhs = gsl_vector_alloc(ns);
    if (!A || !rhs) {
        gsl_matrix_free(A);
        gsl_vector_free(rhs);
        return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    }
    for (int i = 0; i < ns; i++) {
        int fi = c->sta[i];
        double f[4], L = 0;
        if (c->f[fi].n == 0) {
            tf_eval(c, &c->f[fi], s->r_inner, f);
            L = 2 * M_PI * s->p0 * s->r_inner * f[0];
        }
        gsl_vector_set(rhs, i, L - gsl_matrix_get(K, fi, c->lame));
        for (int j = 0; j < ns; j++) gsl_matrix_set(A, i, j, gsl_matrix_get(K, fi, c->sta[j]));
    }
    int gs = gsl_linalg_cholesky_decomp1(A);
    if (!gs) gs = gsl_linalg_cholesky_svx(A, rhs);
    if (!gs)
        for (int i = 0; i < ns; i++) c->bs[c->sta[i]] = gsl_vector_get(rhs, i);
    c->bs[c->lame] = 1.0;
    gsl_matrix_free(A);
    gsl_vector_free(rhs);
    return gs ? wt_error_set(err, WT_ESOLVER, "", "static Galerkin system not positive definite") : WT_OK;
}

/* The coupled frequencies, eigenvectors and the projections q_i of the static field on the coupled
 * modes (Eq. (19)-(23)) from the sorted eigenpairs (ev, V) of the dynamic set. -1: no memory. */
static int modal_projections(wt_circ *c, const gsl_matrix *M, const gsl_vector *ev, const gsl_matrix *V)
{
    int nd = c->nd, nf = c->nf;
    /* projections of the static field: G_k = rho int int u_s . mode_k */
    double *G = calloc(nd, sizeof(double));
    /* the mass couples only functions of one harmonic: l runs over k's block */
    int *blo = malloc(sizeof(int) * nd), *bhi = malloc(sizeof(int) * nd);
    int ok = G && blo && bhi;
    for (int k = 0; ok && k < nd; k++)
        for (int j = 0; j < nf; j++)
            if (c->bs[j] != 0.0) G[k] += c->bs[j] * gsl_matrix_get(M, j, c->dyn[k]);
    for (int k = 0; ok && k < nd; k++) {
        int h = c->f[c->dyn[k]].harm, a = k, b = k;
        while (a > 0 && c->f[c->dyn[a - 1]].harm == h) a--;
        while (b + 1 < nd && c->f[c->dyn[b + 1]].harm == h) b++;
        blo[k] = a;
        bhi[k] = b;
    }
    for (int i = 0; ok && i < nd; i++) {
        double lam = gsl_vector_get(ev, i), num = 0, den = 0;
        c->wc[i] = lam > 0 ? sqrt(lam) : 0.0;
        c->fc[i] = c->wc[i] / (2 * M_PI);
        for (int k = 0; k < nd; k++) {
            double ak = gsl_matrix_get(V, k, i), mk = 0;
            c->evec[(size_t)k * nd + i] = ak;
            num += ak * G[k];
            for (int l = blo[k]; l <= bhi[k]; l++) mk += gsl_matrix_get(M, c->dyn[k], c->dyn[l]) * gsl_matrix_get(V, l, i);
            den += ak * mk;
        }
        c->q[i] = num / den;
    }
    free(blo);
    free(bhi);
    free(G);
    return ok ? 0 : -1;
}

/* Build step 8, the coupled eigenproblem (Eq. (17)) of the dynamic set and its projections. */
static wt_status coupled_modes(wt_circ *c, const gsl_matrix *K, const gsl_matrix *M, wt_error *err)
{
    int nd = c->nd;
    gsl_matrix *Kd = gsl_matrix_alloc(nd, nd), *Md = gsl_matrix_alloc(nd, nd), *V = gsl_matrix_alloc(nd, nd);
    gsl_vector *ev = gsl_vector_alloc(nd);
    gsl_eigen_gensymmv_workspace *w = gsl_eigen_gensymmv_alloc(nd);
    c->wc = malloc(sizeof(double) * nd);
    c->fc = malloc(sizeof(double) * nd);
    c->evec = malloc(sizeof(double) * nd * nd);
    c->q = malloc(sizeof(double) * nd);
    int gs = -1;
    if (Kd && Md && V && ev && w && c->wc && c->fc && c->evec && c->q) {
        for (int i = 0; i < nd; i++)
            for (int j = 0; j < nd; j++) {
                gsl_matrix_set(Kd, i, j, gsl_matrix_get(K, c->dyn[i], c->dyn[j]));
                gsl_matrix_set(Md, i, j, gsl_matrix_get(M, c->dyn[i], c->dyn[j]));
            }
        gs = gsl_eigen_gensymmv(Kd, Md, ev, V, w);
        if (!gs) gs = gsl_eigen_gensymmv_sort(ev, V, GSL_EIGEN_SORT_VAL_ASC);
    }
    if (!gs) gs = modal_projections(c, M, ev, V);
    gsl_matrix_free(Kd);
    gsl_matrix_free(Md);
    gsl_matrix_free(V);
    gsl_vector_free(ev);
    if (w) gsl_eigen_gensymmv_free(w);
    return gs ? wt_error_set(err, gs == -1 ? WT_ENOMEM : WT_ESOLVER, "", "coupled eigenproblem failed") : WT_OK;
}

/* The model from its spec: the steps above in order. */
static wt_status build(wt_circ *c, wt_progress *pg, wt_error *err)
{
    build_ws w = {0};
    wt_status st = trial_functions(c, pg, err);
    if (st) return st;
    if (!(st = quadrature(c, &w, err)) && !(st = normalise(c, &w, pg, err)) && !(st = strain_samples(c, &w, pg, err)) &&
        !(st = assemble(c, &w, pg)) && !(st = trial_sets(c, err)) && !(st = static_solution(c, w.K, err)))
        st = coupled_modes(c, w.K, w.M, err);
    ws_free(&w, c->s.n_harm);
    return st;
}

wt_status wt__circ_create(const wt_circ_spec *s, wt_circ **out, wt_progress *pg, wt_error *err)
{
    *out = NULL;
    if (!(s->E > 0) || !(s->rho > 0) || !(s->nu > -1 && s->nu < 0.5) || !(s->r_inner > 0) || !(s->r_outer > s->r_inner))
        return wt_error_set(err, WT_EINVAL, "", "invalid material or geometry");
    if (s->n_radial < 1 || s->n_radial > 2000 || s->n_harm < 1 || s->n_harm > 64 || s->n_cos < 0 || s->n_cos > WT_CIRC_MAX_COS)
        return wt_error_set(err, WT_EINVAL, "", "trial function counts out of range");
    double sum = 0;
    int g = 0;
    for (int i = 0; i < s->n_cos; i++) {
        if (s->cos_order[i] < 1 || s->cos_order[i] > 64)
            return wt_error_set(err, WT_EINVAL, "", "modulation order must be in 1..64");
        sum += fabs(s->cos_coef[i]);
        g = gcd(g, s->cos_order[i]);
    }
    if (!(sum < 1.0)) return wt_error_set(err, WT_ERANGE, "", "sum of |c_l| must be < 1 (E > 0 everywhere)");
    wt_circ *c = calloc(1, sizeof *c);
    if (!c) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    c->s = *s;
    c->g = g ? g : 1;
    if (g == 0) c->s.n_harm = 1; /* homogeneous: the pressure excites n = 0 only */
    c->lam = s->E * s->nu / ((1 + s->nu) * (1 - 2 * s->nu));
    c->mu = s->E / (2 * (1 + s->nu));
    c->beta = c->lam / c->mu;
    c->ce = sqrt((c->lam + 2 * c->mu) / s->rho);
    c->cs = sqrt(c->mu / s->rho);
    wt_status st = build(c, pg, err);
    if (st) {
        wt__circ_free(c);
        return st;
    }
    *out = c;
    return WT_OK;
}

/* The fields (WT_CIRC_NF, without the -p0 nu/(1-nu) part of sigma_tt_bc) of function t at (r, th). */
static void fields(const wt_circ *c, const tfun *t, double r, double th, double o[WT_CIRC_NF])
{
    double f[4], w = 1.0 + modul(&c->s, th), cn = cos(t->n * th), sn = sin(t->n * th), nu = c->s.nu;
    tf_eval(c, t, r, f);
    int n = t->n;
    double err_ = f[1] * cn, ett = (f[0] + n * f[2]) / r * cn, gam = (-n * f[0] / r + f[3] - f[2] / r) * sn;
    o[0] = f[0] * cn;
    o[1] = f[2] * sn;
    o[2] = w * ((c->lam + 2 * c->mu) * err_ + c->lam * ett);
    o[3] = w * (c->lam * err_ + (c->lam + 2 * c->mu) * ett);
    o[4] = w * c->lam * (err_ + ett);
    o[5] = w * c->mu * gam;
    o[6] = w * c->s.E / (1 - nu * nu) * ett;
}

void wt__circ_static(const wt_circ *c, double r, double theta, double out[WT_CIRC_NF])
{
    double o[WT_CIRC_NF];
    memset(out, 0, sizeof(double) * WT_CIRC_NF);
    for (int j = 0; j < c->nf; j++) {
        if (c->bs[j] == 0.0) continue;
        fields(c, &c->f[j], r, theta, o);
        for (int k = 0; k < WT_CIRC_NF; k++) out[k] += c->bs[j] * o[k];
    }
    out[6] += -c->s.p0 * c->s.nu / (1 - c->s.nu);
}

wt_status wt__circ_history(const wt_circ *c, const wt_waves_history *h, double r, double theta, const double *t,
                          int nt, double *out[WT_CIRC_NF])
{
    int nd = c->nd;
    size_t n = nt > 0 ? (size_t)nt : 1;
    double st[WT_CIRC_NF];
    double *phi = calloc((size_t)nd * WT_CIRC_NF, sizeof(double)), *fd = malloc(sizeof(double) * nd * WT_CIRC_NF);
    double *qv = malloc(3 * n * sizeof(double)), *qd = qv ? qv + n : NULL, *ydd = qv ? qd + n : NULL;
    if (!phi || !fd || !qv) {
        free(phi);
        free(fd);
        free(qv);
        return WT_ENOMEM;
    }
    wt__circ_static(c, r, theta, st);
    for (int k = 0; k < nd; k++) fields(c, &c->f[c->dyn[k]], r, theta, fd + (size_t)k * WT_CIRC_NF);
    for (int i = 0; i < nd; i++)
        for (int k = 0; k < nd; k++) {
            double a = c->evec[(size_t)k * nd + i];
            for (int m = 0; m < WT_CIRC_NF; m++) phi[(size_t)i * WT_CIRC_NF + m] += a * fd[(size_t)k * WT_CIRC_NF + m];
        }
    for (int it = 0; it < nt; it++) {
        qv[it] = wt__waves_history_eval(h, t[it]);
        qd[it] = wt__waves_history_slope(h, t[it]);
        for (int m = 0; m < WT_CIRC_NF; m++) out[m][it] = st[m] * qv[it];
    }
    wt_status rc = WT_OK;
    /* c_i = -q_i y'' with y'' + w_i^2 y = f: the response to f'' of Eq. (23) */
    for (int i = 0; i < nd && rc == WT_OK; i++) {
        rc = wt__osc_response_q(h, c->wc[i], 0.0, t, (size_t)nt, qv, qd, NULL, NULL, ydd, NULL);
        for (int it = 0; rc == WT_OK && it < nt; it++) {
            double ci = -c->q[i] * ydd[it];
            for (int m = 0; m < WT_CIRC_NF; m++) out[m][it] += ci * phi[(size_t)i * WT_CIRC_NF + m];
        }
    }
    free(phi);
    free(fd);
    free(qv);
    return rc;
}
