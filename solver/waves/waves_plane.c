/* waves_plane.c - modal solution of the infinite hollow cylinder under a radial or axial load
 * at its inner surface: plane strain (appendix G = appendix K-C, Eq. C1-C9), plane stress
 * (Eq. C10-C11), pure shear (appendix K, Eq. D1-D7), homogeneous or in annular segments of
 * constant properties (appendix M section 3, Eq. 24-36), elastic or viscoelastic (standard
 * linear solid, appendix K section 2b, Eq. 26-34).
 *
 * Method. Within segment j a mode is u = c1 J_nu(k_j r) + c2 Y_nu(k_j r) (Eq. 26, C6, D5) and
 * the state S = (u, P = r sigma) is carried across the segments by the transfer matrices of
 * Eq. (28)-(29), B_j(r)^-1 written with the exact Wronskian (det B_j = 2 K_j / pi). The
 * eigenvalues are the roots of the outer boundary condition; rather than bracketing the
 * oscillating determinant (C7)/(D7) by a scan that might step over a close pair, each root is
 * found as the unique crossing of a Pruefer angle: with u = rho sin phi, P = rho cos phi the
 * angle at r_o is continuous and strictly increasing in omega (u' = a u + b P with b > 0, and
 * the frequency enters P' as -rho omega^2 r u), and phi(r_o) = Z pi + (atan2(u, P) mod pi) where
 * Z, the number of zeros of u in (r_p, r_o], is counted exactly per segment from the Bessel
 * phase theta_nu(x) (J_nu = M cos theta, Y_nu = M sin theta, theta increasing, A&S 9.2.29 for
 * the branch). Mode n is the root of phi(r_o; omega) = beta + (m_1 + n) pi, bracketed by
 * stepping a fraction of the asymptotic spacing pi / (travel time) and refined by Brent: no
 * root can be missed or found twice, and the count below any omega is exact (a Sturm count).
 *
 * Static solution (Eq. C8, D4, 32-33) segment by segment: u_s = A r + B / r (radial) or
 * w_s = A + B ln r + G r^2 (shear, G from a body force: Eq. D3-D4, or the inertia relief of a
 * free-free cylinder under a shear traction, whose rigid-body motion is then integrated
 * exactly). Modal integrals: N_j = int rho phi_j^2 r dr from the Bessel antiderivatives
 * int x Z_nu^2 dx = x^2/2 (Z_nu^2 - Z_nu-1 Z_nu+1); N_aj = int rho u_s phi_j r dr from Green's
 * identity, (Q_j + [P_phi u_s - phi P_s](r_p)) / omega_j^2, exact and free of quadrature.
 * Response: u = u_s D(t) + sum a_j phi_j with a_j'' + 2 zeta_j w_j a_j' + w_j^2 a_j =
 * -(N_aj / N_j) D'' - (Q_j / N_j) D (Eq. C9, D6, 35), solved exactly for piecewise-linear
 * histories (waves_history.c, appendix M Eq. 23b). Viscoelastic: the complex eigenvalue of
 * each mode (Eq. 26-29) from omega^2 = omega_o^2 beta(omega) with beta of Eq. (33).
 */
#include "waves_plane.h"

#include <complex.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_bessel.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MAX_STORE ((size_t)1 << 23) /* modes x segments coefficient pairs */
#define TINY_U 1e-10                /* |u| below this times the Bessel modulus counts as a zero */

typedef struct layer {
    double ra, rb;
    double E, rho, nu;
    double M, L, Lz; /* radial: sigma_rr = M u' + L u/r, sigma_tt = L u' + M u/r, sigma_zz = Lz (u' + u/r) */
    double mu;       /* shear modulus */
    double K;        /* modulus of the flux P: M (radial) or mu (shear) */
    double c;        /* wave speed sqrt(K / rho) */
    double A, B, q;  /* static solution per unit load; q: body force density per unit load (shear) */
} layer;

struct wt_radial {
    wt_radial_kind kind;
    wt_radial_inner inner;
    wt_waves_outer outer;
    int nu; /* Bessel order of u */
    size_t nl;
    layer *ly;
    double rp, ro;
    double tau;        /* travel time */
    double phi0, beta; /* Pruefer angle at omega = 0, target offset */
    long m1;           /* first target index */
    int rigid;         /* free-free shear: rigid-body mode handled apart */
    double a0;         /* rigid acceleration per unit traction load, m/s2 per Pa */
    size_t n, cap;
    double *omega, *norm, *na, *qj;
    double *coef; /* cap x nl x 2 */
};

/* ---------------------------------------------------------------- Bessel helpers */

typedef struct bz {
    double j0, j1, y0, y1;
} bz;

static bz bessel(double x)
{
    bz b = {gsl_sf_bessel_J0(x), gsl_sf_bessel_J1(x), gsl_sf_bessel_Y0(x), gsl_sf_bessel_Y1(x)};
    return b;
}

/* Unwrapped Bessel phase theta_nu(x), J_nu = M cos theta, Y_nu = M sin theta (A&S 9.2.29). */
static double bessel_phase(int nu, const bz *b, double x)
{
    double jn = nu ? b->j1 : b->j0, yn = nu ? b->y1 : b->y0;
    double a = atan2(yn, jn);
    if (x < 2.0) return a; /* theta_nu(x) in (-pi/2, 1.2) there: the principal value */
    double mu = 4.0 * nu * nu;
    double asym = x - (0.5 * nu + 0.25) * M_PI + (mu - 1) / (8 * x) + (mu - 1) * (mu - 25) / (384 * x * x * x);
    return a + 2 * M_PI * nearbyint((asym - a) / (2 * M_PI));
}

/* u and P of the J and Y solutions of segment L at radius r (x = k r). */
static void basis(const wt_radial *s, const layer *L, const bz *b, double x, double *uj, double *uy, double *pj,
                  double *py)
{
    if (s->kind == WT_RADIAL_SHEAR) {
        *uj = b->j0;
        *uy = b->y0;
        *pj = -L->mu * x * b->j1;
        *py = -L->mu * x * b->y1;
    } else {
        *uj = b->j1;
        *uy = b->y1;
        *pj = L->M * x * b->j0 - (L->M - L->L) * b->j1;
        *py = L->M * x * b->y0 - (L->M - L->L) * b->y1;
    }
}

/* ---------------------------------------------------------------- statics */

/* Carries the static state (u, P) from ra to rb through segment L with body force q (per unit
 * load; 0 for the homogeneous part), storing A, B when store. */
static void static_step(const wt_radial *s, layer *L, double q, double *u, double *P, int store)
{
    double r = L->ra, A, B;
    if (s->kind == WT_RADIAL_SHEAR) {
        double G = -q / (4 * L->mu);
        B = (*P + q * r * r / 2) / L->mu;
        A = *u - B * log(r) - G * r * r;
        r = L->rb;
        *u = A + B * log(r) + G * r * r;
        *P = L->mu * B - q * r * r / 2;
    } else {
        A = ((L->M - L->L) * *u / r + *P / r) / (2 * L->M);
        B = ((L->M + L->L) * r * *u - r * *P) / (2 * L->M);
        r = L->rb;
        *u = A * r + B / r;
        *P = (L->M + L->L) * A * r - (L->M - L->L) * B / r;
    }
    if (store) {
        L->A = A;
        L->B = B;
        L->q = q;
    }
}

static void static_shoot(wt_radial *s, double u0, double P0, int with_q, int store, double *u, double *P)
{
    *u = u0;
    *P = P0;
    for (size_t i = 0; i < s->nl; i++) static_step(s, &s->ly[i], with_q ? s->ly[i].q : 0.0, u, P, store);
}

/* Zeros of the static u in (ra, rb] for segment L given (u, P) at ra; tiny-snapping as for the
 * dynamic count. */
static int static_zeros(const wt_radial *s, const layer *L, double u, double P)
{
    layer tmp = *L;
    double ue = u, pe = P;
    static_step(s, &tmp, 0.0, &ue, &pe, 1);
    double scale = fabs(u) + fabs(ue) + fabs(P / (L->K)) + fabs(pe / L->K) + 1e-300;
    int za = fabs(u) <= 1e-12 * scale, zb = fabs(ue) <= 1e-12 * scale;
    /* One zero at most per segment (u_s monotone between its extrema is not needed: the
     * static u = A r + B / r or A + B ln r has at most one root). */
    if (za) return zb ? 1 : 0;
    if (zb) return 1;
    return (u > 0) != (ue > 0);
}

static double angle_mod_pi(double u, double p)
{
    double a = atan2(u, p);
    double f = a - M_PI * floor(a / M_PI);
    return f >= M_PI ? 0.0 : f;
}

/* ---------------------------------------------------------------- dynamics */

/* Inner start state of the modal shooting at omega. */
static void start_state(const wt_radial *s, double omega, double *u, double *P)
{
    if (s->inner == WT_INNER_DISPLACEMENT) {
        const layer *L = &s->ly[0];
        *u = 0.0;
        *P = L->K * (omega / L->c) * s->rp;
    } else {
        *u = 1.0;
        *P = 0.0;
    }
}

/* Shoots from r_p to r_o at omega > 0: final state, zero count, and (coef != NULL) the
 * coefficients per segment. */
static void shoot(const wt_radial *s, double omega, double *uo, double *po, long *zeros, double *coef, double *tiny_o)
{
    double u, P;
    start_state(s, omega, &u, &P);
    long Z = 0;
    int snap_a = s->inner == WT_INNER_DISPLACEMENT;
    int snapped_end = 0;
    for (size_t i = 0; i < s->nl; i++) {
        const layer *L = &s->ly[i];
        double k = omega / L->c, xa = k * L->ra, xb = k * L->rb;
        bz ba = bessel(xa), bb = bessel(xb);
        double uj, uy, pj, py;
        basis(s, L, &ba, xa, &uj, &uy, &pj, &py);
        double det = 2 * L->K / M_PI;
        double c1 = (py * u - uy * P) / det, c2 = (-pj * u + uj * P) / det;
        if (coef) {
            coef[2 * i] = c1;
            coef[2 * i + 1] = c2;
        }
        double R = hypot(c1, c2), d = atan2(c2, c1);
        double qa = (bessel_phase(s->nu, &ba, xa) - d - M_PI / 2) / M_PI;
        double qb = (bessel_phase(s->nu, &bb, xb) - d - M_PI / 2) / M_PI;
        if (snap_a || fabs(u) <= TINY_U * R * hypot(uj, uy)) qa = nearbyint(qa);
        basis(s, L, &bb, xb, &uj, &uy, &pj, &py);
        u = c1 * uj + c2 * uy;
        P = c1 * pj + c2 * py;
        snapped_end = fabs(u) <= TINY_U * R * hypot(uj, uy);
        if (snapped_end) qb = nearbyint(qb);
        Z += (long)floor(qb) - (long)floor(qa);
        snap_a = snapped_end;
    }
    *uo = u;
    *po = P;
    *zeros = Z;
    if (tiny_o) *tiny_o = snapped_end;
}

double wt__radial_prufer(const wt_radial *s, double omega)
{
    if (!(omega > 0)) return s->phi0;
    double u, P, tiny;
    long Z;
    shoot(s, omega, &u, &P, &Z, NULL, &tiny);
    const layer *L = &s->ly[s->nl - 1];
    double scale = L->K * (omega / L->c) * s->ro;
    double frac = tiny ? 0.0 : angle_mod_pi(u, P / scale);
    return Z * M_PI + frac;
}

long wt__radial_count_below(const wt_radial *s, double omega)
{
    double phi = wt__radial_prufer(s, omega);
    /* m >= m1 with beta + m pi < phi */
    long mmax = (long)ceil((phi - s->beta) / M_PI) - 1;
    return mmax >= s->m1 ? mmax - s->m1 + 1 : 0;
}

double wt__radial_residual(const wt_radial *s, double omega)
{
    double u, P;
    long Z;
    if (!(omega > 0)) return NAN;
    shoot(s, omega, &u, &P, &Z, NULL, NULL);
    return s->outer == WT_OUTER_FREE ? P / s->ro : u;
}

/* ---------------------------------------------------------------- creation */

wt_status wt__radial_create(const wt_radial_def *d, wt_radial **out, wt_error *err)
{
    *out = NULL;
    if (!d || d->n_layers < 1 || !d->layers || !(d->r_inner > 0))
        return wt_error_set(err, WT_EINVAL, "/waves", "radial model: at least one segment and r_inner > 0 needed");
    wt_radial *s = calloc(1, sizeof *s);
    if (!s) return wt_error_set(err, WT_ENOMEM, "/waves", "out of memory");
    s->ly = calloc(d->n_layers, sizeof *s->ly);
    if (!s->ly) {
        free(s);
        return wt_error_set(err, WT_ENOMEM, "/waves", "out of memory");
    }
    s->kind = d->kind;
    s->inner = d->inner;
    s->outer = d->outer;
    s->nu = d->kind == WT_RADIAL_SHEAR ? 0 : 1;
    s->nl = d->n_layers;
    s->rp = d->r_inner;
    double ra = d->r_inner;
    for (size_t i = 0; i < s->nl; i++) {
        const wt_radial_layer_def *g = &d->layers[i];
        layer *L = &s->ly[i];
        if (!(g->r_outer > ra) || !(g->E > 0) || !(g->density > 0) || !(g->poisson > -1 && g->poisson < 0.5)) {
            wt__radial_free(s);
            return wt_error_set(err, WT_EINVAL, "/waves", "radial model: segment %zu is invalid", i);
        }
        L->ra = ra;
        L->rb = g->r_outer;
        L->E = g->E;
        L->rho = g->density;
        L->nu = g->poisson;
        double nu = g->poisson, E = g->E;
        L->mu = E / (2 * (1 + nu));
        if (d->kind == WT_RADIAL_PLANE_STRESS) {
            L->M = E / (1 - nu * nu);
            L->L = nu * L->M;
            L->Lz = 0;
        } else {
            double lam = E * nu / ((1 + nu) * (1 - 2 * nu));
            L->M = lam + 2 * L->mu;
            L->L = lam;
            L->Lz = d->kind == WT_RADIAL_PLANE_STRAIN ? lam : 0;
        }
        L->K = d->kind == WT_RADIAL_SHEAR ? L->mu : L->M;
        L->c = sqrt(L->K / L->rho);
        s->tau += (L->rb - L->ra) / L->c;
        ra = L->rb;
    }
    s->ro = ra;
    /* Static solution for a unit load. */
    s->rigid = d->kind == WT_RADIAL_SHEAR && d->inner == WT_INNER_TRACTION && d->outer == WT_OUTER_FREE;
    if (s->rigid) {
        double m = 0;
        for (size_t i = 0; i < s->nl; i++) m += s->ly[i].rho * (s->ly[i].rb * s->ly[i].rb - s->ly[i].ra * s->ly[i].ra) / 2;
        s->a0 = s->rp / m; /* unit traction over 2 pi r_p, mass 2 pi int rho r dr */
        for (size_t i = 0; i < s->nl; i++) s->ly[i].q = -s->ly[i].rho * s->a0;
    } else if (d->kind == WT_RADIAL_SHEAR && d->inner == WT_INNER_DISPLACEMENT && d->outer == WT_OUTER_FREE) {
        for (size_t i = 0; i < s->nl; i++) s->ly[i].q = s->ly[i].mu * d->shear_body_force;
    }
    double u0p, P0p, u1, P1, uh0, Ph0;
    if (d->inner == WT_INNER_TRACTION) {
        uh0 = 1.0, Ph0 = 0.0; /* the unknown is u(r_p) */
        u0p = 0.0, P0p = -s->rp;
    } else {
        uh0 = 0.0, Ph0 = 1.0; /* the unknown is P(r_p) */
        u0p = 1.0, P0p = 0.0;
    }
    double up, Pp;
    static_shoot(s, u0p, P0p, 1, 0, &up, &Pp);
    static_shoot(s, uh0, Ph0, 0, 0, &u1, &P1);
    double X;
    if (s->rigid)
        X = 0.0; /* fixed below by the zero mean */
    else if (d->outer == WT_OUTER_FREE)
        X = -Pp / P1;
    else
        X = -up / u1;
    static_shoot(s, u0p + X * uh0, P0p + X * Ph0, 1, 1, &up, &Pp);
    if (s->rigid) { /* orthogonal to the rigid mode: int rho w_s r dr = 0 */
        double num = 0, den = 0;
        for (size_t i = 0; i < s->nl; i++) {
            layer *L = &s->ly[i];
            double G = -L->q / (4 * L->mu), a = L->ra, b = L->rb;
            num += L->rho * (L->A * (b * b - a * a) / 2 + L->B * ((b * b / 2) * log(b) - b * b / 4 - (a * a / 2) * log(a) + a * a / 4) +
                             G * (b * b * b * b - a * a * a * a) / 4);
            den += L->rho * (b * b - a * a) / 2;
        }
        for (size_t i = 0; i < s->nl; i++) s->ly[i].A -= num / den;
    }
    /* Pruefer angle at omega = 0: the static solution from the modal start state. */
    {
        double u, P;
        if (d->inner == WT_INNER_DISPLACEMENT)
            u = 0.0, P = 1.0;
        else
            u = 1.0, P = 0.0;
        long Z = 0;
        for (size_t i = 0; i < s->nl; i++) {
            layer tmp = s->ly[i];
            Z += static_zeros(s, &tmp, u, P);
            static_step(s, &tmp, 0.0, &u, &P, 0);
        }
        const layer *L = &s->ly[s->nl - 1];
        double scale = L->K / s->ro * s->ro; /* P ~ K u at omega -> 0 */
        double tiny = fabs(u) <= 1e-12 * (fabs(P) / scale + 1e-300);
        s->phi0 = Z * M_PI + (tiny ? 0.0 : angle_mod_pi(u, P / scale));
        s->beta = d->outer == WT_OUTER_FREE ? M_PI / 2 : 0.0;
        s->m1 = (long)floor((s->phi0 + 1e-9 - s->beta) / M_PI) + 1;
    }
    *out = s;
    return WT_OK;
}

void wt__radial_free(wt_radial *s)
{
    if (!s) return;
    free(s->ly);
    free(s->omega);
    free(s->norm);
    free(s->na);
    free(s->qj);
    free(s->coef);
    free(s);
}

size_t wt__radial_n_modes(const wt_radial *s) { return s->n; }
double wt__radial_omega(const wt_radial *s, size_t j) { return j < s->n ? s->omega[j] : NAN; }
double wt__radial_norm(const wt_radial *s, size_t j) { return j < s->n ? s->norm[j] : NAN; }
double wt__radial_participation(const wt_radial *s, size_t j) { return j < s->n ? s->na[j] : NAN; }
double wt__radial_speed(const wt_radial *s, size_t i) { return i < s->nl ? s->ly[i].c : NAN; }
double wt__radial_travel_time(const wt_radial *s) { return s->tau; }

/* ---------------------------------------------------------------- modes */

struct target {
    const wt_radial *s;
    double phi;
};

static double g_fn(double omega, void *p)
{
    const struct target *t = p;
    return wt__radial_prufer(t->s, omega) - t->phi;
}

static wt_status grow(wt_radial *s, size_t n)
{
    if (n <= s->cap) return WT_OK;
    if (n * s->nl > MAX_STORE) return WT_ETOOBIG;
    size_t cap = s->cap ? s->cap : 16;
    while (cap < n) cap *= 2;
    if (cap * s->nl > MAX_STORE) cap = n;
    double *o = realloc(s->omega, cap * sizeof *o);
    if (o) s->omega = o;
    double *nn = realloc(s->norm, cap * sizeof *nn);
    if (nn) s->norm = nn;
    double *a = realloc(s->na, cap * sizeof *a);
    if (a) s->na = a;
    double *q = realloc(s->qj, cap * sizeof *q);
    if (q) s->qj = q;
    double *c = realloc(s->coef, cap * s->nl * 2 * sizeof *c);
    if (c) s->coef = c;
    if (!o || !nn || !a || !q || !c) return WT_ENOMEM;
    s->cap = cap;
    return WT_OK;
}

/* Coefficients, norm and participation of the mode at omega, stored as mode j. */
static void store_mode(wt_radial *s, size_t j, double omega)
{
    double *cf = s->coef + j * s->nl * 2;
    double u, P;
    long Z;
    shoot(s, omega, &u, &P, &Z, cf, NULL);
    double N = 0, Q = 0;
    for (size_t i = 0; i < s->nl; i++) {
        const layer *L = &s->ly[i];
        double k = omega / L->c, c1 = cf[2 * i], c2 = cf[2 * i + 1];
        double xs[2] = {k * L->ra, k * L->rb}, F[2], H[2];
        for (int e = 0; e < 2; e++) {
            bz b = bessel(xs[e]);
            double z0 = c1 * b.j0 + c2 * b.y0, z1 = c1 * b.j1 + c2 * b.y1, x = xs[e];
            F[e] = s->nu ? x * x / 2 * (z0 * z0 + z1 * z1) - x * z0 * z1 : x * x / 2 * (z0 * z0 + z1 * z1);
            H[e] = x * z1; /* int x Z0 dx (shear) */
        }
        N += L->rho * (F[1] - F[0]) / (k * k);
        if (s->kind == WT_RADIAL_SHEAR && L->q != 0 && !s->rigid) Q += L->q * (H[1] - H[0]) / (k * k);
    }
    double u0, P0;
    start_state(s, omega, &u0, &P0);
    /* Green: N_a = (Q + [P_phi u_s - phi P_s](r_p)) / omega^2, u_s(r_p) = 1 (displacement) or
     * P_s(r_p) = -r_p (traction). */
    double bnd = s->inner == WT_INNER_DISPLACEMENT ? P0 * 1.0 : -u0 * (-s->rp);
    s->omega[j] = omega;
    s->norm[j] = N;
    s->qj[j] = Q;
    s->na[j] = (Q + bnd) / (omega * omega);
}

/* Root of g(omega) = phi(r_o; omega) - target in (lo, hi) with g(lo) < 0 < g(hi) (g increasing):
 * Illinois-modified regula falsi, bisection when a step leaves the bracket. */
static wt_status refine(const struct target *tg, double lo, double glo, double hi, double ghi, double *root)
{
    double x = lo, xprev = hi;
    int side = 0;
    for (int it = 0; it < 200; it++) {
        double xn = hi - ghi * (hi - lo) / (ghi - glo);
        if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
        xprev = x;
        x = xn;
        double gx = g_fn(x, (void *)tg);
        /* phi is known to ~1e-15 of its size, so |g| below 1e-13 (j + 1) is the root to ~1e-14 */
        if (fabs(gx) <= 1e-13 * (1 + fabs(tg->phi)) || hi - lo <= 4e-15 * x || (it > 0 && fabs(x - xprev) <= 2e-15 * x)) {
            *root = x;
            return WT_OK;
        }
        if (gx < 0) {
            lo = x, glo = gx;
            if (side < 0) ghi *= 0.5;
            side = -1;
        } else {
            hi = x, ghi = gx;
            if (side > 0) glo *= 0.5;
            side = 1;
        }
    }
    return WT_ENOCONV;
}

wt_status wt__radial_solve_modes(wt_radial *s, size_t n)
{
    if (n <= s->n) return WT_OK;
    wt_status st = grow(s, n);
    if (st != WT_OK) return st;
    for (size_t j = s->n; j < n && st == WT_OK; j++) {
        struct target tg = {s, s->beta + (double)(s->m1 + (long)j) * M_PI};
        /* Predict from the local slope of phi (pi per root spacing; the travel time at first),
         * then open a narrow bracket around the prediction; phi is monotone, so widening it
         * until the signs differ cannot skip the root. */
        double prev = j ? s->omega[j - 1] : 0.0, gprev = j ? -M_PI : s->phi0 - tg.phi;
        double slope = j >= 2 ? M_PI / (s->omega[j - 1] - s->omega[j - 2]) : s->tau;
        double pred = prev - gprev / slope, d = 0.02 * M_PI / slope;
        double lo = fmax(prev, pred - d), hi = pred + d;
        double glo = lo == prev ? gprev : g_fn(lo, &tg), ghi = g_fn(hi, &tg);
        int guard = 0;
        while (glo >= 0 && guard++ < 200) { /* root below lo */
            hi = lo, ghi = glo;
            d *= 2;
            lo = fmax(prev, lo - d);
            glo = lo == prev ? gprev : g_fn(lo, &tg);
        }
        while (ghi <= 0 && guard++ < 400) { /* root above hi */
            lo = hi, glo = ghi;
            d *= 2;
            hi += d;
            ghi = g_fn(hi, &tg);
        }
        if (!(glo < 0 && ghi > 0)) {
            st = WT_ESOLVER;
            break;
        }
        double root;
        st = refine(&tg, lo, glo, hi, ghi, &root);
        if (st != WT_OK) break;
        store_mode(s, j, root);
        s->n = j + 1;
    }
    return st;
}

/* wt__radial_solve_modes() in steps of 16 modes with the cancel flag polled between them:
 * a segmented cylinder costs a shot through every layer per root evaluation, and thousands
 * of new modes found in one call kept a cancelled job running for a tenth of a second. */
static wt_status solve_modes_polled(wt_radial *s, size_t n, wt_progress *pg)
{
    wt_status st = WT_OK;
    for (size_t m = s->n; st == WT_OK && m < n;) {
        m = m + 16 < n ? m + 16 : n;
        st = wt__radial_solve_modes(s, m);
        if (st == WT_OK) st = wt_progress_check(pg);
    }
    return st;
}

/* ---------------------------------------------------------------- evaluation */

static size_t layer_at(const wt_radial *s, double r)
{
    size_t i = 0;
    while (i + 1 < s->nl && r > s->ly[i].rb) i++;
    return i;
}

void wt__radial_mode(const wt_radial *s, size_t j, double r, double *phi, double *dphi)
{
    size_t i = layer_at(s, r);
    const layer *L = &s->ly[i];
    double k = s->omega[j] / L->c, x = k * r;
    const double *cf = s->coef + (j * s->nl + i) * 2;
    bz b = bessel(x);
    if (s->nu) {
        *phi = cf[0] * b.j1 + cf[1] * b.y1;
        *dphi = k * (cf[0] * (b.j0 - b.j1 / x) + cf[1] * (b.y0 - b.y1 / x));
    } else {
        *phi = cf[0] * b.j0 + cf[1] * b.y0;
        *dphi = -k * (cf[0] * b.j1 + cf[1] * b.y1);
    }
}

void wt__radial_static(const wt_radial *s, double r, double *us, double *dus)
{
    const layer *L = &s->ly[layer_at(s, r)];
    if (s->kind == WT_RADIAL_SHEAR) {
        double G = -L->q / (4 * L->mu);
        *us = L->A + L->B * log(r) + G * r * r;
        *dus = L->B / r + 2 * G * r;
    } else {
        *us = L->A * r + L->B / r;
        *dus = L->A - L->B / (r * r);
    }
}

void wt__radial_stress(const wt_radial *s, double r, double u, double du, double *srr, double *stt, double *szz,
                      double *trz)
{
    const layer *L = &s->ly[layer_at(s, r)];
    if (s->kind == WT_RADIAL_SHEAR) {
        if (srr) *srr = 0;
        if (stt) *stt = 0;
        if (szz) *szz = 0;
        if (trz) *trz = L->mu * du;
        return;
    }
    if (srr) *srr = L->M * du + L->L * u / r;
    if (stt) *stt = L->L * du + L->M * u / r;
    if (szz) *szz = L->Lz * (du + u / r);
    if (trz) *trz = 0;
}

static int is_traction(wt_waves_load_kind k) { return k == WT_LOAD_PRESSURE || k == WT_LOAD_SHEAR; }
static int is_velocity(wt_waves_load_kind k) { return k == WT_LOAD_RADIAL_VELOCITY || k == WT_LOAD_AXIAL_VELOCITY; }
static int is_axial(wt_waves_load_kind k)
{
    return k == WT_LOAD_SHEAR || k == WT_LOAD_AXIAL_VELOCITY || k == WT_LOAD_AXIAL_DISPLACEMENT;
}

/* Scratch of wt__radial_response (n_t samples each): the oscillator response and its three
 * derivatives, F1, F2, q, q', z3, z4, z5, a, a', b (the stress amplitude), and per station the
 * sums of a phi, a phi', a_dot phi, b phi, b phi'. */
typedef struct resp_buf {
    double *y, *yd, *ydd, *yddd, *F1, *F2, *qv, *qd, *z3, *z4, *z5, *a, *ad, *b, *acc;
    size_t n_t;
    int exact, trac, vel;
    double te, ts, s4, s5, A;
} resp_buf;

static wt_status resp_check(const wt_radial *s, const wt_radial_load *ld, wt_error *err)
{
    if (is_traction(ld->kind) != (s->inner == WT_INNER_TRACTION) || is_axial(ld->kind) != (s->kind == WT_RADIAL_SHEAR) ||
        ld->kind == WT_LOAD_ACCELERATION)
        return wt_error_set(err, WT_EINVAL, "/waves/load/kind", "load kind does not match the radial model");
    if (ld->viscoelastic && (!(ld->tau_sigma > ld->tau_epsilon) || !(ld->tau_epsilon > 0)))
        return wt_error_set(err, WT_EINVAL, "/waves/material/viscoelastic", "need tau_sigma > tau_epsilon > 0");
    return WT_OK;
}

static wt_status resp_setup(resp_buf *r, const wt_radial *s, const wt_radial_load *ld, const double *t, size_t n_t,
                            size_t n_h, wt_error *err)
{
    r->n_t = n_t;
    r->exact = ld->viscoelastic && ld->method == WT_SLS_EXACT;
    r->trac = s->inner == WT_INNER_TRACTION;
    r->vel = is_velocity(ld->kind);
    r->te = ld->tau_epsilon;
    r->ts = ld->tau_sigma;
    r->s4 = r->exact ? -1.0 / r->ts : 0.0;
    r->s5 = r->exact ? -1.0 / r->te : 0.0;
    r->A = ld->amplitude;
    double *buf = calloc((14 + 5 * n_h) * (n_t ? n_t : 1), sizeof *buf);
    if (!buf) return wt_error_set(err, WT_ENOMEM, "/waves", "out of memory");
    double **slot[] = {&r->y, &r->yd, &r->ydd, &r->yddd, &r->F1, &r->F2, &r->qv, &r->qd,
                       &r->z3, &r->z4, &r->z5, &r->a, &r->ad, &r->b, &r->acc};
    for (size_t i = 0; i < sizeof slot / sizeof *slot; i++) *slot[i] = buf + i * n_t;
    const wt_waves_history *hist = ld->history;
    for (size_t k = 0; k < n_t; k++) {
        r->F1[k] = wt__waves_history_integral(hist, 1, t[k]);
        r->F2[k] = wt__waves_history_integral(hist, 2, t[k]);
        r->qv[k] = wt__waves_history_eval(hist, t[k]);
        r->qd[k] = wt__waves_history_slope(hist, t[k]);
    }
    /* Mode-independent relaxations: the creep under a traction (z4), the stress relaxation under
     * a prescribed motion (z5). */
    if (r->exact && r->trac) return wt__lag_response(hist, r->s4, t, n_t, r->z4);
    if (r->exact && !r->trac) return wt__lag_response(hist, r->s5, t, n_t, r->z5);
    return WT_OK;
}

/* The damped frequency of mode j under the standard linear solid (wr + i wi), its modulus wbar
 * and damping ratio zeta; elastic: wbar = omega_j, zeta = 0. */
static wt_status mode_damping(const wt_radial *s, const wt_radial_load *ld, size_t j, double *wbar, double *zeta,
                              double *wr, double *wi, wt_error *err)
{
    *wbar = *wr = s->omega[j];
    *zeta = *wi = 0.0;
    if (!ld->viscoelastic) return WT_OK;
    wt_status st = wt__sls_omega(s->omega[j], ld->tau_sigma, ld->tau_epsilon, ld->method == WT_SLS_DAMPED_EQ34, wr, wi);
    if (st != WT_OK) return wt_error_set(err, st, "/waves/material/viscoelastic", "no damped eigenvalue for mode %zu", j);
    *wbar = hypot(*wr, *wi);
    *zeta = *wi / *wbar;
    if (!(*zeta < 0.999))
        return wt_error_set(err, WT_EUNSUPPORTED, "/waves/material/viscoelastic",
                            "mode %zu is overdamped (zeta %.3g): the damped modal equation (29) does not apply", j,
                            *zeta);
    return WT_OK;
}

/* Exact viscoelastic mode: displacement a = cA A G(s) F(s) and stress amplitude
 * b = cA A beta(s) G(s) F(s):
 * traction     G = s^2 (1+te s)^2 / ((1+ts s) C),  beta G = s^2 (1+te s) / C
 * displacement G = s^2 (1+te s) / C,              beta G = s^2 (1+ts s) / C
 * velocity     G = s (1+te s) / C,                beta G = s (1+ts s) / C          */
static wt_status mode_amplitudes_exact(resp_buf *r, const wt_radial *s, const wt_waves_history *hist, size_t j,
                                       double cA, double wr, double wi, const double *t, wt_error *err)
{
    double w2 = s->omega[j] * s->omega[j], s3 = -1.0 / r->te + 2 * wi, s4 = r->s4, A = r->A;
    if (!(s3 < 0) || (r->trac && fabs(s3 - s4) < 1e-9 * fabs(s4)))
        return wt_error_set(err, WT_ESOLVER, "/waves/material/viscoelastic",
                            "mode %zu: relaxation roots not simple and negative", j);
    int pw = r->vel ? 1 : 2;
    wt_sls_pf g = wt__sls_fractions(w2, r->te, r->ts, wr, wi, s3, pw, r->trac ? 2 : 1, 0, r->trac);
    wt_sls_pf gb = wt__sls_fractions(w2, r->te, r->ts, wr, wi, s3, pw, r->trac ? 1 : 0, r->trac ? 0 : 1, 0);
    wt_status st = wt__lag_response(hist, s3, t, r->n_t, r->z3);
    if (st != WT_OK) return st;
    const double *y = r->y, *yd = r->yd, *ydd = r->ydd, *qv = r->qv, *qd = r->qd, *z3 = r->z3, *z4 = r->z4;
    for (size_t k = 0; k < r->n_t; k++) {
        double osc = yd[k] + wi * y[k], oscd = ydd[k] + wi * yd[k];
        double gv = g.c0 * qv[k] + g.p1 * osc - g.p2 * y[k] + g.r3 * z3[k] + g.r4 * z4[k];
        double gd = g.c0 * qd[k] + g.p1 * oscd - g.p2 * yd[k] + g.r3 * (s3 * z3[k] + qv[k]) + g.r4 * (s4 * z4[k] + qv[k]);
        r->a[k] = A * cA * gv;
        r->ad[k] = A * cA * gd;
        r->b[k] = A * cA * (gb.c0 * qv[k] + gb.p1 * osc - gb.p2 * y[k] + gb.r3 * z3[k]);
    }
    return WT_OK;
}

/* Elastic (or seed-damped) mode: a and a' from the oscillator response. */
static void mode_amplitudes(resp_buf *r, double cA, double cQ, double wbar, double zeta)
{
    double A = r->A;
    for (size_t k = 0; k < r->n_t; k++) {
        if (!r->vel) {
            r->a[k] = A * (cA * r->ydd[k] + cQ * r->y[k]);
            r->ad[k] = A * (cA * r->yddd[k] + cQ * r->yd[k]);
        } else {
            double Y = cQ != 0 ? (r->F1[k] - r->yd[k] - 2 * zeta * wbar * r->y[k]) / (wbar * wbar) : 0.0;
            r->a[k] = A * (cA * r->yd[k] + cQ * Y);
            r->ad[k] = A * (cA * r->ydd[k] + cQ * r->y[k]);
        }
    }
}

/* Adds mode j's contribution at every station to the running sums. */
static void accumulate_stations(resp_buf *r, const wt_radial *s, size_t j, const wt_radial_hist *h, size_t n_h)
{
    size_t n_t = r->n_t;
    const double *bs = r->exact ? r->b : r->a;
    for (size_t i = 0; i < n_h; i++) {
        double ph, dph;
        wt__radial_mode(s, j, h[i].r, &ph, &dph);
        double *su = r->acc + 5 * i * n_t, *sd = su + n_t, *sv = sd + n_t, *sb = sv + n_t, *sbd = sb + n_t;
        for (size_t k = 0; k < n_t; k++) {
            su[k] += r->a[k] * ph;
            sd[k] += r->a[k] * dph;
            sv[k] += r->ad[k] * ph;
            sb[k] += bs[k] * ph;
            sbd[k] += bs[k] * dph;
        }
    }
}

/* Mode j: its oscillator response and its contribution at the stations. */
static wt_status add_mode(resp_buf *r, const wt_radial *s, const wt_radial_load *ld, size_t j, const double *t,
                          const wt_radial_hist *h, size_t n_h, wt_error *err)
{
    double wbar, zeta, wr, wi;
    wt_status st = mode_damping(s, ld, j, &wbar, &zeta, &wr, &wi, err);
    if (st != WT_OK) return st;
    st = wt__osc_response_q(ld->history, wbar, zeta, t, r->n_t, r->qv, r->qd, r->y, r->yd, r->ydd, r->yddd);
    if (st != WT_OK) return wt_error_set(err, st, "/waves", "modal integration failed");
    double cA = -s->na[j] / s->norm[j], cQ = -s->qj[j] / s->norm[j];
    if (r->exact) {
        st = mode_amplitudes_exact(r, s, ld->history, j, cA, wr, wi, t, err);
        if (st != WT_OK) return st;
    } else {
        mode_amplitudes(r, cA, cQ, wbar, zeta);
    }
    accumulate_stations(r, s, j, h, n_h);
    return WT_OK;
}

/* The station histories: the modal sums plus the static part under the load's drive. */
static void station_histories(const resp_buf *r, const wt_radial *s, wt_radial_hist *h, size_t n_h)
{
    size_t n_t = r->n_t;
    double A = r->A, te = r->te, ts = r->ts, s4 = r->s4, s5 = r->s5;
    const double *F1 = r->F1, *F2 = r->F2, *qv = r->qv, *qd = r->qd, *z4 = r->z4, *z5 = r->z5;
    for (size_t i = 0; i < n_h; i++) {
        double us, dus;
        wt__radial_static(s, h[i].r, &us, &dus);
        const double *su = r->acc + 5 * i * n_t, *sv = su + 2 * n_t, *sb = sv + n_t, *sbd = sb + n_t;
        for (size_t k = 0; k < n_t; k++) {
            /* static drive of the displacement (D, D') and of the stress (Ds) */
            double D = r->vel ? A * F1[k] : A * qv[k];
            double Dd = r->vel ? A * qv[k] : A * qd[k];
            double Ds = D;
            if (r->exact && r->trac) { /* creep: h = beta^-1 p = (te/ts) p + ((ts - te)/ts^2) (e^(s4 t) * p) */
                D = A * (te / ts * qv[k] + (ts - te) / (ts * ts) * z4[k]);
                Dd = A * (te / ts * qd[k] + (ts - te) / (ts * ts) * (s4 * z4[k] + qv[k]));
            } else if (r->exact) { /* stress relaxation: beta D = (ts/te) D - ((ts - te)/te^2) (e^(s5 t) * D) */
                double zr = r->vel ? (z5[k] - F1[k]) / s5 : z5[k];
                Ds = A * (ts / te * (r->vel ? F1[k] : qv[k]) - (ts - te) / (te * te) * zr);
            }
            double u = su[k] + us * D, v = sv[k] + us * Dd;
            double ub = sb[k] + us * Ds, dub = sbd[k] + dus * Ds;
            if (s->rigid) {
                u += s->a0 * A * F2[k];
                v += s->a0 * A * F1[k];
            }
            double srr, stt, szz, trz;
            wt__radial_stress(s, h[i].r, ub, dub, &srr, &stt, &szz, &trz);
            if (h[i].disp) h[i].disp[k] = u;
            if (h[i].vel) h[i].vel[k] = v;
            if (h[i].srr) h[i].srr[k] = srr;
            if (h[i].stt) h[i].stt[k] = stt;
            if (h[i].szz) h[i].szz[k] = szz;
            if (h[i].tau) h[i].tau[k] = trz;
        }
    }
}

wt_status wt__radial_response(wt_radial *s, const wt_radial_load *ld, size_t n_modes, const double *t, size_t n_t,
                             wt_radial_hist *h, size_t n_h, wt_progress *pg)
{
    wt_error *err = wt_progress_error(pg);
    wt_status st = resp_check(s, ld, err);
    if (st != WT_OK) return st;
    st = solve_modes_polled(s, n_modes, pg);
    if (st == WT_ECANCELED) return st;
    if (st != WT_OK)
        return wt_error_set(err, st, "/waves/modes", "could not find %zu radial modes (%s)", n_modes, wt_strerror(st));
    int exact = ld->viscoelastic && ld->method == WT_SLS_EXACT;
    for (size_t j = 0; exact && j < n_modes; j++)
        if (s->qj[j] != 0)
            return wt_error_set(err, WT_EUNSUPPORTED, "/waves/material/viscoelastic",
                                "the exact viscoelastic modes take no static body force");
    resp_buf r = {0};
    st = resp_setup(&r, s, ld, t, n_t, n_h, err);
    for (size_t j = 0; j < n_modes && st == WT_OK; j++) {
        if ((j & 31) == 31 && (st = wt_progress_check(pg)) != WT_OK) break;
        st = add_mode(&r, s, ld, j, t, h, n_h, err);
    }
    if (st == WT_OK) station_histories(&r, s, h, n_h);
    free(r.y);
    return st;
}

/* ---------------------------------------------------------------- mixed conditions */

wt_status wt__radial_mixed(wt_radial *s, const wt_radial_load *ld, double t_release, double dt, size_t n_modes,
                          const double *t, size_t n_t, wt_radial_hist *h, size_t n_h, double *p_bore, wt_progress *pg)
{
    wt_error *err = wt_progress_error(pg);
    if (s->inner != WT_INNER_TRACTION || s->kind == WT_RADIAL_SHEAR ||
        (ld->kind != WT_LOAD_RADIAL_VELOCITY && ld->kind != WT_LOAD_RADIAL_DISPLACEMENT))
        return wt_error_set(err, WT_EINVAL, "/waves/load/kind",
                            "the mixed conditions prescribe a radial motion on a cylinder built for a bore traction");
    if (ld->viscoelastic)
        return wt_error_set(err, WT_EUNSUPPORTED, "/waves/material/viscoelastic", "the mixed conditions are elastic");
    if (!(dt > 0) || !(t_release >= 0) || n_t < 1 || !(t[0] >= 0))
        return wt_error_set(err, WT_EINVAL, "/waves/load/release", "need a positive step, a release time >= 0 and times >= 0");
    for (size_t k = 1; k < n_t; k++)
        if (!(t[k] >= t[k - 1])) return wt_error_set(err, WT_EINVAL, "/waves", "output times must not decrease");
    wt_status st = solve_modes_polled(s, n_modes, pg);
    if (st == WT_ECANCELED) return st;
    if (st != WT_OK)
        return wt_error_set(err, st, "/waves/modes", "could not find %zu radial modes (%s)", n_modes, wt_strerror(st));
    size_t nm = n_modes, nv = 5 * n_h + 1; /* per station u, u', sigma_rr, sigma_tt, sigma_zz; bore p */
    double *mem = calloc(5 * nm + 2 * nm * n_h + 2 * n_h + 2 * nv, sizeof *mem);
    wt_osc_step *stp = malloc((nm ? nm : 1) * sizeof *stp);
    if (!mem || !stp) {
        free(mem);
        free(stp);
        return wt_error_set(err, WT_ENOMEM, "/waves", "out of memory");
    }
    /* a_i = q_i - c_i P with q_i'' + w_i^2 q_i = c_i w_i^2 P (c_i = N_ai / N_i): the plain modal
     * coordinate of the bore pressure P, which is linear over each step */
    double *cq = mem, *q = cq + nm, *qd = q + nm, *phb = qd + nm, *w2 = phb + nm, *ph = w2 + nm, *dph = ph + nm * n_h;
    double *us = dph + nm * n_h, *dus = us + n_h, *prev = dus + n_h, *cur = prev + nv;
    double usb, dusb, coef = 0;
    wt__radial_static(s, s->rp, &usb, &dusb);
    coef = usb;
    for (size_t i = 0; i < nm; i++) {
        double d;
        cq[i] = s->na[i] / s->norm[i];
        w2[i] = s->omega[i] * s->omega[i];
        wt__radial_mode(s, i, s->rp, &phb[i], &d);
        wt__osc_step_init(&stp[i], s->omega[i], 0.0, dt);
        coef += phb[i] * cq[i] * (w2[i] * stp[i].b1b - 1.0);
        for (size_t k = 0; k < n_h; k++) wt__radial_mode(s, i, h[k].r, &ph[k * nm + i], &dph[k * nm + i]);
    }
    for (size_t k = 0; k < n_h; k++) wt__radial_static(s, h[k].r, &us[k], &dus[k]);
    const double A = ld->amplitude;
    const int vel = ld->kind == WT_LOAD_RADIAL_VELOCITY;
    double P = 0.0; /* bore pressure at t_j, at rest at t = 0 */
    size_t ko = 0;
    while (ko < n_t && t[ko] <= 0.0) { /* before the first step: at rest */
        for (size_t k = 0; k < n_h; k++) {
            if (h[k].disp) h[k].disp[ko] = 0;
            if (h[k].vel) h[k].vel[ko] = 0;
            if (h[k].srr) h[k].srr[ko] = 0;
            if (h[k].stt) h[k].stt[ko] = 0;
            if (h[k].szz) h[k].szz[ko] = 0;
            if (h[k].tau) h[k].tau[ko] = 0;
        }
        if (p_bore) p_bore[ko] = 0;
        ko++;
    }
    for (long j = 0; ko < n_t; j++) {
        if ((j & 255) == 255 && (st = wt_progress_check(pg)) != WT_OK) break;
        double t1 = (double)(j + 1) * dt, Pn = 0.0;
        if (t1 <= t_release) { /* prescribed motion: the P(t_j+1) that puts the bore where it must be */
            double target = A * (vel ? wt__waves_history_integral(ld->history, 1, t1) : wt__waves_history_eval(ld->history, t1));
            double known = 0;
            for (size_t i = 0; i < nm; i++)
                known += phb[i] * (stp[i].a11 * q[i] + stp[i].a12 * qd[i] + stp[i].b1a * cq[i] * w2[i] * P);
            Pn = (target - known) / coef;
        } /* else released: sigma_rr(r_p) = 0 */
        double slope = (Pn - P) / dt;
        for (size_t i = 0; i < nm; i++) wt_osc_step_apply(&stp[i], cq[i] * w2[i] * P, cq[i] * w2[i] * Pn, &q[i], &qd[i]);
        P = Pn;
        for (size_t k = 0; k < n_h; k++) {
            const double *pk = ph + k * nm, *dk = dph + k * nm;
            double u = us[k] * P, du = dus[k] * P, v = us[k] * slope;
            for (size_t i = 0; i < nm; i++) {
                double a = q[i] - cq[i] * P, ad = qd[i] - cq[i] * slope;
                u += a * pk[i];
                du += a * dk[i];
                v += ad * pk[i];
            }
            double *c = cur + 5 * k;
            c[0] = u;
            c[1] = v;
            wt__radial_stress(s, h[k].r, u, du, &c[2], &c[3], &c[4], NULL);
        }
        cur[nv - 1] = P;
        /* outputs in (t_j, t_j+1]: linear between the grid values */
        double t0 = (double)j * dt;
        while (ko < n_t && (t[ko] <= t1 * (1 + 1e-12))) {
            double wgt = fmin(fmax((t[ko] - t0) / dt, 0.0), 1.0);
            for (size_t k = 0; k < n_h; k++) {
                const double *a = prev + 5 * k, *b = cur + 5 * k;
                double val[5];
                for (int c = 0; c < 5; c++) val[c] = (1 - wgt) * a[c] + wgt * b[c];
                if (h[k].disp) h[k].disp[ko] = val[0];
                if (h[k].vel) h[k].vel[ko] = val[1];
                if (h[k].srr) h[k].srr[ko] = val[2];
                if (h[k].stt) h[k].stt[ko] = val[3];
                if (h[k].szz) h[k].szz[ko] = val[4];
                if (h[k].tau) h[k].tau[ko] = 0;
            }
            if (p_bore) p_bore[ko] = (1 - wgt) * prev[nv - 1] + wgt * cur[nv - 1];
            ko++;
        }
        memcpy(prev, cur, nv * sizeof *prev);
    }
    free(mem);
    free(stp);
    return st;
}

/* ---------------------------------------------------------------- the waves case */

#define PROFILE_POINTS 32
#define AUTO_FIRST 32

static wt_radial_kind kind_of(wt_waves_model m)
{
    return m == WT_WAVES_PLANE_STRESS ? WT_RADIAL_PLANE_STRESS : m == WT_WAVES_PURE_SHEAR ? WT_RADIAL_SHEAR
                                                                                          : WT_RADIAL_PLANE_STRAIN;
}

/* The segmented cylinder of a spec (a homogeneous one is one segment). *layers is owned by the
 * caller. */
static wt_status def_of_spec(const wt_waves_spec *w, wt_radial_def *d, wt_radial_layer_def **layers)
{
    size_t n = w->inhomogeneity == WT_INHOM_RADIAL ? w->n_segments : 1;
    wt_radial_layer_def *L = calloc(n, sizeof *L);
    if (!L) return WT_ENOMEM;
    for (size_t i = 0; i < n; i++) {
        const wt_waves_material *m = w->inhomogeneity == WT_INHOM_RADIAL ? &w->segments[i].mat : &w->material;
        L[i].r_outer = w->inhomogeneity == WT_INHOM_RADIAL ? w->segments[i].r_outer : w->r_outer;
        L[i].E = m->E;
        L[i].density = m->density;
        L[i].poisson = m->poisson;
    }
    memset(d, 0, sizeof *d);
    d->kind = kind_of(w->model);
    d->inner = is_traction(w->load.kind) ? WT_INNER_TRACTION : WT_INNER_DISPLACEMENT;
    d->outer = w->outer;
    d->r_inner = w->r_inner;
    d->n_layers = n;
    d->layers = L;
    *layers = L;
    return WT_OK;
}

/* One set of station histories. */
typedef struct hset {
    size_t n_h, n_t;
    double *mem;
    wt_radial_hist *h;
} hset;

static wt_status hset_alloc(hset *hs, const wt_waves_spec *w, size_t n_t)
{
    hs->n_h = w->n_stations;
    hs->n_t = n_t;
    hs->mem = calloc(6 * hs->n_h * n_t, sizeof *hs->mem);
    hs->h = calloc(hs->n_h, sizeof *hs->h);
    if (!hs->mem || !hs->h) return WT_ENOMEM;
    for (size_t i = 0; i < hs->n_h; i++) {
        double *m = hs->mem + 6 * i * n_t;
        wt_radial_hist x = {w->stations[i].r, m, m + n_t, m + 2 * n_t, m + 3 * n_t, m + 4 * n_t, m + 5 * n_t};
        hs->h[i] = x;
    }
    return WT_OK;
}

static void hset_free(hset *hs)
{
    free(hs->mem);
    free(hs->h);
}

/* Largest change between two sets relative to each series' peak (displacement and stresses). */
static double hset_change(const hset *a, const hset *b)
{
    double worst = 0;
    for (size_t i = 0; i < a->n_h; i++) {
        const double *sa[] = {a->h[i].disp, a->h[i].srr, a->h[i].stt, a->h[i].szz, a->h[i].tau};
        const double *sb[] = {b->h[i].disp, b->h[i].srr, b->h[i].stt, b->h[i].szz, b->h[i].tau};
        for (int c = 0; c < 5; c++) {
            double peak = 0, diff = 0;
            for (size_t k = 0; k < a->n_t; k++) {
                peak = fmax(peak, fabs(sb[c][k]));
                diff = fmax(diff, fabs(sa[c][k] - sb[c][k]));
            }
            if (peak > 0 && diff / peak > worst) worst = diff / peak;
        }
    }
    return worst;
}

static wt_radial_load load_of_spec(const wt_waves_spec *w)
{
    wt_radial_load ld = {w->load.kind, w->load.amplitude, &w->load.history, w->material.viscoelastic,
                         w->material.tau_sigma, w->material.tau_epsilon, w->material.sls_method};
    return ld;
}

/* Peak pressure (and peak |sigma_rr| or |tau_rz|) on a geometric radial grid, and the
 * cross-section area (per unit length of cylinder) where the peak pressure exceeds the
 * threshold (DESIGN.md: the tissue volume above a pressure threshold). */
static wt_status add_profile(wt_radial *s, const wt_waves_spec *w, const wt_radial_load *ld, size_t n_modes,
                             wt_waves_out *o, wt_progress *pg)
{
    size_t np = PROFILE_POINTS, n_t = o->n_t;
    double *mem = calloc(4 * np * n_t + 3 * np, sizeof *mem);
    wt_radial_hist *h = calloc(np, sizeof *h);
    if (!mem || !h) {
        free(mem);
        free(h);
        return wt_error_set(wt_progress_error(pg), WT_ENOMEM, "/waves", "out of memory");
    }
    double *rr = mem + 4 * np * n_t, *pk = rr + np, *pks = pk + np;
    int shear = s->kind == WT_RADIAL_SHEAR;
    for (size_t i = 0; i < np; i++) {
        rr[i] = w->r_inner * pow(w->r_outer / w->r_inner, (double)i / (double)(np - 1));
        double *m = mem + 4 * i * n_t;
        wt_radial_hist x = {rr[i], NULL, NULL, m, m + n_t, m + 2 * n_t, m + 3 * n_t};
        h[i] = x;
    }
    wt_status st = wt__radial_response(s, ld, n_modes, o->t, n_t, h, np, pg);
    double area = 0;
    if (st == WT_OK) {
        for (size_t i = 0; i < np; i++) {
            double p = 0, sp = 0;
            for (size_t k = 0; k < n_t; k++) {
                p = fmax(p, -(h[i].srr[k] + h[i].stt[k] + h[i].szz[k]) / 3);
                sp = fmax(sp, fabs(shear ? h[i].tau[k] : h[i].srr[k]));
            }
            pk[i] = p;
            pks[i] = sp;
        }
        double thr = w->pressure_threshold;
        for (size_t i = 0; i + 1 < np; i++) {
            double a = pk[i] - thr, b = pk[i + 1] - thr, r0 = rr[i], r1 = rr[i + 1];
            if (a > 0 && b > 0)
                area += M_PI * (r1 * r1 - r0 * r0);
            else if ((a > 0) != (b > 0)) {
                double rc = r0 + (r1 - r0) * a / (a - b);
                area += a > 0 ? M_PI * (rc * rc - r0 * r0) : M_PI * (r1 * r1 - rc * rc);
            }
        }
        wt_waves_peak_profile *pp = calloc(1, sizeof *pp);
        if (pp) {
            o->peak_profile = pp;
            pp->n = np;
            pp->shear = shear;
            pp->area_above_threshold = area;
            pp->r = wt__waves_copy(rr, np);
            pp->pressure = wt__waves_copy(pk, np);
            pp->stress = wt__waves_copy(pks, np);
        }
        if (!pp || !pp->r || !pp->pressure || !pp->stress)
            st = wt_error_set(wt_progress_error(pg), WT_ENOMEM, "/waves", "out of memory");
    }
    free(mem);
    free(h);
    return st;
}

wt_status wt__waves_plane_run(const wt_waves_spec *w, wt_progress *pg, wt_waves_out **out)
{
    wt_error *err = wt_progress_error(pg);
    *out = NULL;
    if (w->model != WT_WAVES_PLANE_STRAIN && w->model != WT_WAVES_PLANE_STRESS && w->model != WT_WAVES_PURE_SHEAR)
        return wt_error_set(err, WT_EUNSUPPORTED, "/waves/model", "not a plane wave model");
    if (w->inhomogeneity == WT_INHOM_CIRCUMFERENTIAL)
        return wt_error_set(err, WT_EUNSUPPORTED, "/waves/inhomogeneity", "circumferential inhomogeneity is solved elsewhere");
    wt_radial_def d;
    wt_radial_layer_def *layers = NULL;
    wt_radial *s = NULL;
    wt_waves_out *o = NULL;
    hset cur = {0}, nxt = {0};
    wt_status st = def_of_spec(w, &d, &layers);
    if (st == WT_OK) st = wt__radial_create(&d, &s, err);
    free(layers);
    if (st == WT_OK) st = wt__waves_out_create(w, &o);
    if (st == WT_OK) st = hset_alloc(&cur, w, (size_t)w->samples);
    if (st == WT_OK) st = hset_alloc(&nxt, w, (size_t)w->samples);
    if (st != WT_OK) {
        if (st == WT_ENOMEM) wt_error_set(err, st, "/waves", "out of memory");
        goto done;
    }
    wt_radial_load ld = load_of_spec(w);
    size_t n_modes;
    int converged = 1;
    double change = NAN;
    if (w->modes[1] > 0) {
        n_modes = (size_t)w->modes[1];
        st = wt__radial_response(s, &ld, n_modes, o->t, o->n_t, cur.h, cur.n_h, pg);
    } else {
        size_t cap = WT_WAVES_MAX_MODES;
        while (cap * s->nl > MAX_STORE) cap /= 2;
        n_modes = AUTO_FIRST < cap ? AUTO_FIRST : cap;
        st = wt__radial_response(s, &ld, n_modes, o->t, o->n_t, cur.h, cur.n_h, pg);
        converged = 0;
        while (st == WT_OK && 2 * n_modes <= cap) {
            st = wt__radial_response(s, &ld, 2 * n_modes, o->t, o->n_t, nxt.h, nxt.n_h, pg);
            if (st != WT_OK) break;
            change = hset_change(&cur, &nxt);
            n_modes *= 2;
            hset tmp = cur;
            cur = nxt;
            nxt = tmp;
            memset(nxt.mem, 0, 6 * nxt.n_h * nxt.n_t * sizeof *nxt.mem);
            wt_progress_report(pg, fmin(0.9, log2((double)n_modes / AUTO_FIRST) / log2((double)cap / AUTO_FIRST)), "waves");
            if (change < w->tolerance) {
                converged = 1;
                break;
            }
        }
    }
    if (st != WT_OK) goto done;
    /* Copy into the result. */
    int shear = s->kind == WT_RADIAL_SHEAR;
    for (size_t i = 0; i < w->n_stations && st == WT_OK; i++) {
        wt_waves_station_out *so = &o->stations[i];
        double *v = NULL;
        st = wt__waves_out_add_series(o, i, shear ? "w_dot_mps" : "u_dot_mps", &v);
        if (st != WT_OK) {
            wt_error_set(err, st, "/waves", "out of memory");
            break;
        }
        size_t bytes = o->n_t * sizeof(double);
        memcpy(shear ? so->w : so->u, cur.h[i].disp, bytes);
        memcpy(v, cur.h[i].vel, bytes);
        if (shear) {
            memcpy(so->tau_rz, cur.h[i].tau, bytes);
        } else {
            memcpy(so->sigma_rr, cur.h[i].srr, bytes);
            memcpy(so->sigma_tt, cur.h[i].stt, bytes);
            memcpy(so->sigma_zz, cur.h[i].szz, bytes);
        }
    }
    if (st != WT_OK) goto done;
    {
        double *hz = malloc(n_modes * sizeof *hz), *zeta = malloc(n_modes * sizeof *zeta);
        if (!hz || !zeta) {
            free(hz);
            free(zeta);
            st = wt_error_set(err, WT_ENOMEM, "/waves", "out of memory");
            goto done;
        }
        for (size_t j = 0; j < n_modes; j++) {
            double wr = s->omega[j], wi = 0;
            if (ld.viscoelastic) wt__sls_omega(s->omega[j], ld.tau_sigma, ld.tau_epsilon, 0, &wr, &wi);
            hz[j] = wr / (2 * M_PI);
            zeta[j] = wi / hypot(wr, wi);
        }
        st = wt__waves_out_set_frequencies(o, hz, n_modes);
        wt__waves_modes_init(&o->modes);
        o->modes.radial = (long)n_modes;
        o->modes.converged = converged;
        o->modes.tolerance = w->tolerance;
        o->modes.travel_time = s->tau;
        o->modes.relative_change = change;
        if (ld.viscoelastic) {
            o->modes.n_damping = n_modes;
            o->modes.damping_ratios = wt__waves_copy(zeta, n_modes);
            if (!o->modes.damping_ratios) st = WT_ENOMEM;
        }
        o->n_wave_speed = s->nl;
        o->wave_speed = malloc((s->nl ? s->nl : 1) * sizeof *o->wave_speed);
        if (!o->wave_speed) st = WT_ENOMEM;
        for (size_t i = 0; o->wave_speed && i < s->nl; i++) o->wave_speed[i] = s->ly[i].c;
        free(hz);
        free(zeta);
        if (st != WT_OK) {
            wt_error_set(err, st, "/waves", "out of memory");
            goto done;
        }
    }
    if (pg) pg->modes += (long)n_modes;
    st = add_profile(s, w, &ld, n_modes, o, pg);
done:
    hset_free(&cur);
    hset_free(&nxt);
    wt__radial_free(s);
    if (st != WT_OK) {
        wt__waves_out_free(o);
        return st;
    }
    *out = o;
    return WT_OK;
}
