/* lattice.c - the nonlinear hysteretic spring lattice of the wake (seed section 2.3.1,
 * Figures 40-42; see lattice.h for the model).
 *
 * Integration: GSL's embedded Runge-Kutta-Prince-Dormand (8,9) with adaptive steps. The
 * spring branches are part of the state but not of the ODE: a step is taken with the branches
 * frozen, then every branch-switching function (the strain rate of a spring on its loading
 * curve, the strain minus the largest strain of an unloaded spring, the strain minus the
 * failure strain) is checked for a sign change; the earliest one is located by bisection on
 * single steps from the step's start (accurate to the step's tolerance), the state is moved
 * there and the branch switched. Since the spring work is a state function of (branch, e_m, e)
 * that is continuous across every switch, energy is conserved to the integrator's tolerance;
 * the energy identity is evaluated after every step and its worst relative error reported.
 */
#include "lattice.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { BR_LOADING = 0, BR_ELASTIC = 1, BR_FAILED = 2 };

/* Sub-intervals of a step on which the switching functions are sampled. */
#define NSUB 4

typedef struct spring {
    int branch;
    double em; /* largest strain reached (unloading branch) */
    double ku; /* slope of its unloading line, s_L(e_m) / (e_m - e_r) */
    double vol;
} spring;

typedef struct lat {
    const wt_lattice_params *p;
    int N;
    double h, R0, Rout, cb, kext; /* spacing, radii, boundary dashpot and exterior stiffness */
    double *R, *A, *m, *V;
    double *inv_R, *inv_m, *inv_dR2; /* precomputed for the right-hand side */
    double Es, lam, ef, phi;
    spring *sp; /* 0..N-1 radial, N..2N-1 hoop */
    /* the law of spring k in its branch as one formula (spring_coefs): x = e - off, stress
     * kp x (1 - x / d2) for x >= 0, kn x / (1 + x) below; and the volume */
    double *off, *kp, *d2, *kn, *vol;
    double *fa, *fb; /* scratch of the right-hand side: cell j's force on its nodes j, j + 1 */
    long nrhs;
} lat;

void wt__lattice_params_default(wt_lattice_params *p)
{
    memset(p, 0, sizeof *p);
    p->density = p->modulus = p->failure_strain = p->r_wall = p->r_outer = NAN;
    p->residual_fraction = 0.0;
    p->poisson = 0.0;
    p->viscosity = 0.0;
    p->v_wall = 0.0;
    p->masses = 40;
    p->absorbing = 1;
    p->linear = 0;
    p->rtol = 1e-10;
    p->atol_r = NAN;
    p->decay = 1e-6;
    p->t_max = NAN;
    p->dt_out = NAN;
    p->record_nodes = 0;
    p->r_ref = NAN;
    p->layer = NAN;
}

void wt__lattice_result_clear(wt_lattice_result *res)
{
    if (!res) return;
    free(res->t);
    free(res->r_wall);
    free(res->r_nodes);
    memset(res, 0, sizeof *res);
}

/* ---- the spring law ---------------------------------------------------------------------- */

static double s_comp(double E, double e) { return E * e / (1.0 + e); }
static double w_comp(double E, double e) { return E * (e - log1p(e)); }
static double s_load(double E, double ef, double e) { return E * e * (1.0 - e / (2.0 * ef)); }
static double w_load(double E, double ef, double e) { return E * (0.5 * e * e - e * e * e / (6.0 * ef)); }

/* Modulus of the radial and hoop springs: 2 mu = E / (1 + nu). */
static double spring_modulus(const wt_lattice_params *p) { return p->modulus / (1.0 + p->poisson); }
/* Lame's lambda of the area springs. */
static double area_modulus(const wt_lattice_params *p)
{
    return p->modulus * p->poisson / ((1.0 + p->poisson) * (1.0 - 2.0 * p->poisson));
}

double wt__lattice_spring_stress(const wt_lattice_params *p, int branch, double em, double e)
{
    double E = spring_modulus(p), ef = p->failure_strain, phi = p->residual_fraction;
    if (p->linear) return E * e;
    switch (branch) {
    case BR_LOADING: return e >= 0 ? s_load(E, ef, e) : s_comp(E, e);
    case BR_ELASTIC: {
        double er = phi * em, ku = s_load(E, ef, em) / (em - er);
        return e >= er ? ku * (e - er) : s_comp(ku, e - er);
    }
    default: {
        double ec = phi * ef;
        return e >= ec ? 0.0 : s_comp(E, e - ec);
    }
    }
}

/* Dissipated and stored parts of the work per unit volume. */
static void spring_energy(const wt_lattice_params *p, int branch, double em, double e, double *D, double *U)
{
    double E = spring_modulus(p), ef = p->failure_strain, phi = p->residual_fraction;
    if (p->linear) {
        *D = 0;
        *U = 0.5 * E * e * e;
        return;
    }
    switch (branch) {
    case BR_LOADING:
        if (e >= 0) {
            double rec = 0.5 * s_load(E, ef, e) * (1.0 - phi) * e;
            *U = rec;
            *D = w_load(E, ef, e) - rec;
        } else {
            *U = w_comp(E, e);
            *D = 0;
        }
        return;
    case BR_ELASTIC: {
        double er = phi * em, sm = s_load(E, ef, em), ku = sm / (em - er);
        *D = w_load(E, ef, em) - 0.5 * sm * (em - er);
        *U = e >= er ? 0.5 * ku * (e - er) * (e - er) : w_comp(ku, e - er);
        return;
    }
    default: {
        double ec = phi * ef;
        *D = w_load(E, ef, ef);
        *U = e >= ec ? 0.0 : w_comp(E, e - ec);
        return;
    }
    }
}

double wt__lattice_spring_work(const wt_lattice_params *p, int branch, double em, double e)
{
    double D, U;
    spring_energy(p, branch, em, e, &D, &U);
    return D + U;
}

/* ---- the system --------------------------------------------------------------------------- */

static void strain_of(const lat *L, int k, const double *y, double *e, double *rate)
{
    int N = L->N;
    if (k < N) {
        double r1 = y[k + 1], v1 = y[N + k + 1]; /* k <= N - 2: there are N - 1 cells */
        *e = (r1 - y[k]) / L->h - 1.0;
        *rate = (v1 - y[N + k]) / L->h;
    } else {
        int i = k - N;
        *e = y[i] / L->R[i] - 1.0;
        *rate = y[N + i] / L->R[i];
    }
}

/* Area spring of cell j: energy per unit volume *W and its derivative *W1 with respect to the
 * area ratio J (or to the linearised area strain in the linear mode). NaN when crushed. */
static void area_strain(const lat *L, int j, const double *y, double *W, double *W1)
{
    const wt_lattice_params *p = L->p;
    int N = L->N;
    double lam = area_modulus(p);
    double Ra = L->R[j], Rb = Ra + L->h, ra = y[j], rb = y[j + 1];
    (void)N;
    double dR2 = Rb * Rb - Ra * Ra;
    if (p->linear) {
        double eA = 2.0 * (Rb * (rb - Rb) - Ra * (ra - Ra)) / dR2;
        if (W) *W = 0.5 * lam * eA * eA;
        *W1 = lam * eA;
        return;
    }
    double J = (rb * rb - ra * ra) / dR2;
    if (!(J > 1e-9)) {
        if (W) *W = NAN;
        *W1 = NAN;
        return;
    }
    if (W) *W = 0.5 * lam * (J - 1.0) * (J - 1.0) / J;
    *W1 = 0.5 * lam * (1.0 - 1.0 / (J * J));
}

/* The right-hand side of the linear chain (checks: linear springs E e and area springs). */
static int rhs_linear(const lat *L, const double y[], double dy[])
{
    const wt_lattice_params *p = L->p;
    const int N = L->N;
    const double eta = p->viscosity, inv_h = 1.0 / L->h, Es = L->Es, lam = L->lam;
    const double *v = y + N;
    double *F = dy + N; /* accumulate forces in the acceleration slots */
    for (int i = 0; i < N; i++) {
        dy[i] = v[i];
        F[i] = 0;
    }
    double dv = 0;
    for (int j = 0; j + 1 < N; j++) {
        double e = (y[j + 1] - y[j]) * inv_h - 1.0, rate = (v[j + 1] - v[j]) * inv_h;
        double sig = Es * e + eta * rate;
        dv += eta * rate * rate * L->sp[j].vol;
        double f = L->sp[j].vol * sig * inv_h;
        double Ra = L->R[j], Rb = Ra + L->h;
        double eA = 2.0 * (Rb * (y[j + 1] - Rb) - Ra * (y[j] - Ra)) * L->inv_dR2[j];
        double W1 = lam * eA;
        F[j] += f + 2.0 * M_PI * Ra * W1;
        F[j + 1] -= f + 2.0 * M_PI * Rb * W1;
    }
    for (int i = 0; i < N; i++) {
        double iR = L->inv_R[i], e = y[i] * iR - 1.0, rate = v[i] * iR;
        double sig = Es * e + eta * rate;
        dv += eta * rate * rate * L->sp[N + i].vol;
        F[i] -= L->sp[N + i].vol * sig * iR;
    }
    double vb = v[N - 1];
    F[N - 1] -= L->kext * (y[N - 1] - L->Rout) + L->cb * vb;
    for (int i = 0; i < N; i++) F[i] *= L->inv_m[i];
    dy[2 * N] = dv;
    dy[2 * N + 1] = L->cb * vb * vb;
    return GSL_SUCCESS;
}

/* The stress of a spring at x = e - off in the one-formula law of spring_coefs. */
static inline double law_stress(double x, double kp, double d2, double kn)
{
    double pos = kp * x * (1.0 - x / d2), neg = kn * x / (1.0 + x);
    return x >= 0 ? pos : neg;
}

/* The right-hand side is built for AVX-512, AVX2 with FMA and baseline x86-64, the best picked
 * when the library loads (GCC function multiversioning, as the 6-DOF engine's element loops). */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define SIMD_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SIMD_CLONES
#endif

/* The right-hand side: node velocities and accelerations, the power of the dashpots and of the
 * radiation dashpot. The cells' and hoops' loops carry no branch (the law as selects, the crushed
 * test as a flag), so that they vectorise; a crushed cell (or hoop, or area) returns GSL_EDOM,
 * for a smaller step. */
SIMD_CLONES
static int rhs(double t, const double y[], double dy[], void *params)
{
    (void)t;
    lat *L = params;
    const wt_lattice_params *p = L->p;
    L->nrhs++;
    if (p->linear) return rhs_linear(L, y, dy);
    const int N = L->N;
    const double eta = p->viscosity, inv_h = 1.0 / L->h, hlam = 0.5 * L->lam, twopi = 2.0 * M_PI;
    const double *restrict v = y + N, *restrict off = L->off, *restrict kp = L->kp, *restrict d2 = L->d2,
                           *restrict kn = L->kn, *restrict vol = L->vol, *restrict inv_dR2 = L->inv_dR2;
    double *restrict fa = L->fa, *restrict fb = L->fb, *restrict F = dy + N;
    const double *restrict inv_R = L->inv_R;
    double dv = 0, bad = 0;
    /* cells: radial and area springs; W = (lambda/2)(J - 1)^2 / J, dW/dJ = (lambda/2)(1 - 1/J^2) */
#pragma omp simd reduction(+ : dv, bad)
    for (int j = 0; j < N - 1; j++) {
        double e = (y[j + 1] - y[j]) * inv_h - 1.0, rate = (v[j + 1] - v[j]) * inv_h;
        double J = (y[j + 1] * y[j + 1] - y[j] * y[j]) * inv_dR2[j];
        bad += (e > -1.0 + 1e-9 && J > 1e-9) ? 0.0 : 1.0;
        double sig = law_stress(e - off[j], kp[j], d2[j], kn[j]) + eta * rate;
        dv += eta * rate * rate * vol[j];
        double f = vol[j] * sig * inv_h, W1 = hlam * (1.0 - 1.0 / (J * J));
        fa[j] = f + twopi * y[j] * W1;
        fb[j] = f + twopi * y[j + 1] * W1;
    }
    /* hoop springs */
#pragma omp simd reduction(+ : dv, bad)
    for (int i = 0; i < N; i++) {
        double iR = inv_R[i], e = y[i] * iR - 1.0, rate = v[i] * iR;
        bad += e > -1.0 + 1e-9 ? 0.0 : 1.0;
        int k = N + i;
        double sig = law_stress(e - off[k], kp[k], d2[k], kn[k]) + eta * rate;
        dv += eta * rate * rate * vol[k];
        F[i] = -(vol[k] * sig * iR);
    }
    if (bad != 0) return GSL_EDOM; /* crushed to zero length or area: a smaller step */
    F[0] += fa[0];
    for (int i = 1; i + 1 < N; i++) F[i] += fa[i] - fb[i - 1];
    F[N - 1] -= fb[N - 2];
    /* the medium beyond the last node: its static stiffness (Lame's cavity, traction 2 mu u / R)
     * and the radiation dashpot */
    double vb = v[N - 1];
    F[N - 1] -= L->kext * (y[N - 1] - L->Rout) + L->cb * vb;
    for (int i = 0; i < N; i++) {
        dy[i] = v[i];
        F[i] *= L->inv_m[i];
    }
    dy[2 * N] = dv;
    dy[2 * N + 1] = L->cb * vb * vb;
    return GSL_SUCCESS;
}

/* Kinetic energy, stored and dissipated spring energy of state y. */
static void energies(const lat *L, const double *y, double *K, double *U, double *D)
{
    int N = L->N;
    *K = *U = *D = 0;
    for (int i = 0; i < N; i++) *K += 0.5 * L->m[i] * y[N + i] * y[N + i];
    for (int k = 0; k < 2 * N; k++) {
        if (k == N - 1) continue;
        double e, rate, d, u;
        strain_of(L, k, y, &e, &rate);
        spring_energy(L->p, L->sp[k].branch, L->sp[k].em, e, &d, &u);
        *U += L->sp[k].vol * u;
        *D += L->sp[k].vol * d;
    }
    for (int j = 0; j + 1 < N; j++) {
        double W, W1;
        area_strain(L, j, y, &W, &W1);
        *U += L->V[j] * W;
    }
    double ub = y[N - 1] - L->Rout;
    *U += 0.5 * L->kext * ub * ub;
}

/* Event function of spring k in its current branch (the crossing looked for is from < 0 to
 * >= 0); returns 0 when the spring has no pending switch. */
static int event_fn(const lat *L, int k, const double *y, double *g)
{
    const spring *s = &L->sp[k];
    double e, rate;
    strain_of(L, k, y, &e, &rate);
    if (L->p->linear) return 0;
    switch (s->branch) {
    case BR_LOADING: *g = e - L->p->failure_strain; return 1;
    case BR_ELASTIC: *g = e - s->em; return 1;
    default: return 0;
    }
}

/* The turning point of a loading spring: its strain rate falls through zero while stretched. */
static int turn_fn(const lat *L, int k, const double *y, double *g, double *e_out)
{
    if (L->p->linear || L->sp[k].branch != BR_LOADING) return 0;
    double e, rate;
    strain_of(L, k, y, &e, &rate);
    *g = -rate;
    *e_out = e;
    return 1;
}

/* Puts spring s on its unloading line from the largest strain em. */
static void set_elastic(const lat *L, spring *s, double em)
{
    s->branch = BR_ELASTIC;
    s->em = em;
    s->ku = L->Es * (1.0 - em / (2.0 * L->ef)) / (1.0 - L->phi);
}

/* The one-formula law of every spring from its branch (wt__lattice_spring_stress's cases): loading x = e,
 * kp = kn = E, d2 = 2 e_f; unloading x = e - phi e_m, kp = kn = k_u, no quadratic term (d2
 * infinite); torn x = e - phi e_f, no tension (kp = 0), kn = E. */
static void spring_coefs(lat *L)
{
    for (int k = 0; k < 2 * L->N; k++) {
        const spring *s = &L->sp[k];
        L->vol[k] = s->vol;
        switch (s->branch) {
        case BR_LOADING:
            L->off[k] = 0.0, L->kp[k] = L->Es, L->d2[k] = 2.0 * L->ef, L->kn[k] = L->Es;
            break;
        case BR_ELASTIC:
            L->off[k] = L->phi * s->em, L->kp[k] = s->ku, L->d2[k] = INFINITY, L->kn[k] = s->ku;
            break;
        default:
            L->off[k] = L->phi * L->ef, L->kp[k] = 0.0, L->d2[k] = INFINITY, L->kn[k] = L->Es;
            break;
        }
    }
}

/* Brings every spring's branch in line with the state (used at t = 0 and after each event,
 * when near-simultaneous switches may already be past). Returns the number of switches. */
static int normalise(lat *L, const double *y)
{
    if (L->p->linear) return 0;
    int n = 0;
    for (int k = 0; k < 2 * L->N; k++) {
        if (k == L->N - 1) continue;
        spring *s = &L->sp[k];
        double e, rate;
        strain_of(L, k, y, &e, &rate);
        if (s->branch == BR_LOADING && e >= L->p->failure_strain && rate > 0) {
            s->branch = BR_FAILED;
            n++;
        } else if (s->branch == BR_LOADING && e > 0 && rate <= 0) {
            set_elastic(L, s, e);
            n++;
        } else if (s->branch == BR_ELASTIC && e > s->em) {
            s->branch = BR_LOADING;
            s->em = e;
            n++;
        }
    }
    spring_coefs(L);
    return n;
}

typedef struct interp {
    gsl_odeiv2_step *s;
    gsl_odeiv2_system *sys;
    double t0, *y0, *dydt0, *yerr;
    double t1, *y1, *dydt1; /* the step's end, for Hermite interpolation */
    int dim;
    double t_ex, *y_ex;     /* the last state reached by a single step (t_ex NaN: none) */
} interp;

/* y(t) for t0 < t <= t1 by one step from (t0, y0): accurate to the step's tolerance. */
static int interp_at(interp *ip, double t, double *y)
{
    size_t sz = (size_t)ip->dim * sizeof *y;
    if (t == ip->t_ex) {
        memcpy(y, ip->y_ex, sz);
        return GSL_SUCCESS;
    }
    memcpy(y, ip->y0, sz);
    if (t == ip->t0) return GSL_SUCCESS;
    int st = gsl_odeiv2_step_apply(ip->s, ip->t0, t - ip->t0, y, ip->yerr, ip->dydt0, NULL, ip->sys);
    ip->t_ex = st == GSL_SUCCESS ? t : NAN;
    if (st == GSL_SUCCESS) memcpy(ip->y_ex, y, sz);
    return st;
}

/* y(t) between the step's ends without right-hand side evaluations: the radii by quintic
 * Hermite interpolation of their values, velocities and accelerations at both ends (error
 * O(h^6)), the velocities as its derivative (O(h^5)), the two energy accumulators by cubic
 * Hermite interpolation. For outputs, the wall's turning point and the location of events. */
static void herm_at(const interp *ip, double t, double *y)
{
    double h = ip->t1 - ip->t0, th = h > 0 ? (t - ip->t0) / h : 1.0, t2 = th * th, t3 = t2 * th, t4 = t3 * th,
           t5 = t4 * th;
    int N = (ip->dim - 2) / 2;
    /* the quintic basis and its derivative (per unit theta) */
    double q0 = 1 - 10 * t3 + 15 * t4 - 6 * t5, q1 = th - 6 * t3 + 8 * t4 - 3 * t5;
    double q2 = 0.5 * (t2 - 3 * t3 + 3 * t4 - t5), q3 = 10 * t3 - 15 * t4 + 6 * t5;
    double q4 = -4 * t3 + 7 * t4 - 3 * t5, q5 = 0.5 * (t3 - 2 * t4 + t5);
    double d0 = -30 * t2 + 60 * t3 - 30 * t4, d1 = 1 - 18 * t2 + 32 * t3 - 15 * t4;
    double d2 = 0.5 * (2 * th - 9 * t2 + 12 * t3 - 5 * t4), d4 = -12 * t2 + 28 * t3 - 15 * t4;
    double d5 = 0.5 * (3 * t2 - 8 * t3 + 5 * t4);
    double ih = h > 0 ? 1.0 / h : 0.0, hh = h * h;
    const double *y0 = ip->y0, *y1 = ip->y1, *f0 = ip->dydt0, *f1 = ip->dydt1;
    for (int i = 0; i < N; i++) {
        double a = y0[i], b = y1[i], va = f0[i], vb = f1[i], aa = f0[N + i], ab = f1[N + i];
        y[i] = q0 * a + q1 * h * va + q2 * hh * aa + q3 * b + q4 * h * vb + q5 * hh * ab;
        y[N + i] = d0 * (a - b) * ih + d1 * va + d2 * h * aa + d4 * vb + d5 * h * ab;
    }
    double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + th, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    for (int i = 2 * N; i < ip->dim; i++) y[i] = h00 * y0[i] + h10 * h * f0[i] + h01 * y1[i] + h11 * h * f1[i];
}

/* Event function value of spring k (kind 0: branch switch, 1: turning point) at state y. */
static double event_value(const lat *L, int k, int kind, const double *y)
{
    double g = 0, e = 0;
    if (kind == 0) event_fn(L, k, y, &g);
    else turn_fn(L, k, y, &g, &e);
    return g;
}

/* The Illinois variant of regula falsi for the crossing g = 0 in (a, b] with g(a) < 0 <= g(b),
 * g evaluated on states from eval (the interpolant, or single steps when exact); returns a time
 * where g >= 0 within 1e-13 of the step (or |g| at roundoff). On single steps from the step's
 * start the solution is known only to the step's tolerance, so there the search ends within
 * 1e-10 of the step or after 12 evaluations. */
static double illinois(const lat *L, interp *ip, int exact, int k, int kind, double a, double ga, double b, double gb,
                       double *ytmp)
{
    int side = 0, itmax = exact ? 12 : 100;
    double tol = (exact ? 1e-10 : 1e-13) * (ip->t1 - ip->t0), gtol = 1e-12 * (fabs(ga) + fabs(gb));
    for (int it = 0; it < itmax && b - a > tol && gb > gtol; it++) {
        double c = (a * gb - b * ga) / (gb - ga);
        if (!(c > a && c < b)) c = 0.5 * (a + b);
        if (exact) interp_at(ip, c, ytmp);
        else herm_at(ip, c, ytmp);
        double gc = event_value(L, k, kind, ytmp);
        if (gc >= 0) {
            b = c;
            gb = gc;
            if (side == 1) ga *= 0.5;
            side = 1;
            if (gc == 0) break;
        } else {
            a = c;
            ga = gc;
            if (side == -1) gb *= 0.5;
            side = -1;
        }
    }
    return b;
}

/* The crossing located on the interpolant (quintic in the radii: its error in time is a small
 * fraction of the step's tolerance), then taken on a single integrator step just past it: where
 * g >= 0 there, that is the switch (the common case: one step); else the crossing lies later and
 * is searched on single steps up to b. The returned time has g >= 0 on the integrated solution. */
static double locate(const lat *L, interp *ip, int k, int kind, double a, double ga, double b, double gb, double *ytmp)
{
    double th = illinois(L, ip, 0, k, kind, a, ga, b, gb, ytmp);
    double tc = fmin(b, th + 1e-10 * (ip->t1 - ip->t0));
    interp_at(ip, tc, ytmp);
    double gc = event_value(L, k, kind, ytmp);
    if (gc >= 0) return tc;
    return illinois(L, ip, 1, k, kind, tc, gc, b, gb, ytmp);
}

static void record(const lat *L, wt_lattice_result *res, double t, const double *y)
{
    size_t k = res->n_out;
    res->t[k] = t;
    res->r_wall[k] = y[0];
    if (res->r_nodes) memcpy(res->r_nodes + k * (size_t)L->N, y, (size_t)L->N * sizeof *y);
    res->n_out++;
}

static wt_status grow(wt_lattice_result *res, size_t *cap, int N)
{
    if (res->n_out < *cap) return WT_OK;
    size_t nc = *cap ? 2 * *cap : 256;
    double *t = realloc(res->t, nc * sizeof *t);
    if (t) res->t = t;
    double *r = realloc(res->r_wall, nc * sizeof *r);
    if (r) res->r_wall = r;
    if (!t || !r) return WT_ENOMEM;
    if (res->r_nodes) {
        double *rn = realloc(res->r_nodes, nc * (size_t)N * sizeof *rn);
        if (!rn) return WT_ENOMEM;
        res->r_nodes = rn;
    }
    *cap = nc;
    return WT_OK;
}

static wt_status check_params(const wt_lattice_params *p, wt_error *err)
{
#define BAD(cond, name, msg)                                                                     \
    if (!(cond)) return wt_error_set(err, WT_EINVAL, "", "lattice " name " " msg)
    BAD(p->density > 0 && isfinite(p->density), "density", "must be > 0");
    BAD(p->modulus > 0 && isfinite(p->modulus), "modulus", "must be > 0");
    BAD(p->poisson >= 0 && p->poisson < 0.5, "poisson", "must be in [0, 0.5)");
    BAD(p->failure_strain > 0 && isfinite(p->failure_strain), "failure_strain", "must be > 0");
    BAD(p->residual_fraction >= 0 && p->residual_fraction < 1, "residual_fraction", "must be in [0, 1)");
    BAD(p->viscosity >= 0 && isfinite(p->viscosity), "viscosity", "must be >= 0");
    BAD(p->r_wall > 0 && isfinite(p->r_wall), "r_wall", "must be > 0");
    BAD(p->r_outer > p->r_wall && isfinite(p->r_outer), "r_outer", "must exceed the wall radius");
    BAD(p->v_wall >= 0 && isfinite(p->v_wall), "v_wall", "must be >= 0");
    BAD(p->masses >= 2 && p->masses <= 100000, "masses", "must be in [2, 100000]");
    BAD(p->rtol > 0 && p->rtol < 1, "rtol", "must be in (0, 1)");
    BAD(p->decay > 0 && p->decay < 1, "decay", "must be in (0, 1)");
    BAD(p->t_max > 0 && isfinite(p->t_max), "t_max", "must be > 0");
    BAD(p->dt_out > 0 && p->dt_out <= p->t_max, "dt_out", "must be in (0, t_max]");
    BAD(isnan(p->r_ref) || (p->r_ref > 0 && p->r_ref <= p->r_wall), "r_ref", "must be in (0, r_wall]");
    BAD(isnan(p->layer) || p->layer > 0, "layer", "must be > 0");
#undef BAD
    return WT_OK;
}

/* The workspace of one run: the chain, the integrator and the state vectors (one allocation). */
typedef struct run {
    lat L;
    int dim;
    double c, c_s; /* longitudinal and shear wave speeds */
    double *mem, *ascale;
    double *y, *y0, *ytmp, *dydt0, *yerr, *dydt1, *dycur, *ysub;
    gsl_odeiv2_system sys;
    gsl_odeiv2_step *step, *step_i; /* the integration, and single steps for event location */
    gsl_odeiv2_control *ctl;
    interp ip;
    size_t cap;                     /* of the result's output arrays */
} run;

static void run_free(run *R)
{
    if (R->ctl) gsl_odeiv2_control_free(R->ctl);
    if (R->step) gsl_odeiv2_step_free(R->step);
    if (R->step_i) gsl_odeiv2_step_free(R->step_i);
    free(R->ascale);
    free(R->L.sp);
    free(R->L.off);
    free(R->mem);
}

/* The chain's geometry (radii, tributary areas, masses, cell volumes) and constants. */
static void chain_geometry(lat *L)
{
    const wt_lattice_params *p = L->p;
    int N = L->N;
    L->Es = spring_modulus(p);
    L->lam = area_modulus(p);
    L->ef = p->failure_strain;
    L->phi = p->residual_fraction;
    for (int i = 0; i < N; i++) {
        L->R[i] = L->R0 + i * L->h;
        double hh = 0.5 * L->h;
        L->A[i] = i == 0       ? M_PI * ((L->R0 + hh) * (L->R0 + hh) - L->R0 * L->R0)
                  : i == N - 1 ? M_PI * (L->Rout * L->Rout - (L->Rout - hh) * (L->Rout - hh))
                               : 2.0 * M_PI * L->R[i] * L->h;
        L->m[i] = p->density * L->A[i];
        double R1 = L->R[i] + L->h;
        L->V[i] = i + 1 < N ? M_PI * (R1 * R1 - L->R[i] * L->R[i]) : 0.0;
        L->sp[i].vol = L->V[i];
        L->sp[N + i].vol = L->A[i];
        L->inv_R[i] = 1.0 / L->R[i];
        L->inv_m[i] = 1.0 / L->m[i];
        L->inv_dR2[i] = 1.0 / (R1 * R1 - L->R[i] * L->R[i]);
    }
}

/* Allocates the workspace and sets up the chain. */
static wt_status run_alloc(run *R, const wt_lattice_params *p)
{
    int N = p->masses, dim = 2 * N + 2;
    lat *L = &R->L;
    L->p = p;
    L->N = N;
    R->dim = dim;
    L->R0 = isnan(p->r_ref) ? (p->linear ? p->r_wall : p->r_wall / (1.0 + p->failure_strain)) : p->r_ref;
    L->Rout = p->r_outer;
    L->h = (L->Rout - L->R0) / (N - 1);
    double mu = 0.5 * spring_modulus(p), lam = area_modulus(p);
    R->c = sqrt((lam + 2.0 * mu) / p->density);
    R->c_s = sqrt(mu / p->density);
    L->cb = p->absorbing ? p->density * R->c * 2.0 * M_PI * L->Rout : 0.0;
    L->kext = 4.0 * M_PI * mu;
    R->mem = malloc((size_t)(7 * N + (8 + NSUB) * dim) * sizeof *R->mem);
    L->sp = calloc((size_t)(2 * N), sizeof *L->sp);
    L->off = malloc((size_t)(12 * N) * sizeof *L->off);
    R->step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, (size_t)dim);
    R->step_i = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, (size_t)dim);
    R->ascale = malloc((size_t)dim * sizeof *R->ascale);
    if (!R->mem || !L->sp || !L->off || !R->step || !R->step_i || !R->ascale) return WT_ENOMEM;
    L->R = R->mem;
    L->A = L->R + N;
    L->m = L->A + N;
    L->V = L->m + N;
    L->inv_R = L->V + N;
    L->inv_m = L->inv_R + N;
    L->inv_dR2 = L->inv_m + N;
    L->kp = L->off + 2 * N, L->d2 = L->kp + 2 * N, L->kn = L->d2 + 2 * N, L->vol = L->kn + 2 * N;
    L->fa = L->vol + 2 * N, L->fb = L->fa + N;
    R->y = L->inv_dR2 + N, R->y0 = R->y + dim, R->ytmp = R->y0 + dim, R->dydt0 = R->ytmp + dim;
    R->yerr = R->dydt0 + dim, R->dydt1 = R->yerr + dim, R->dycur = R->dydt1 + dim, R->ysub = R->dycur + dim;
    double *y_ex = R->ysub + (size_t)NSUB * dim;
    chain_geometry(L);
    R->sys = (gsl_odeiv2_system){rhs, NULL, (size_t)dim, L};
    R->ip = (interp){R->step_i, &R->sys, 0, R->y0, R->dydt0, R->yerr, 0, R->y, R->dydt1, dim, NAN, y_ex};
    return WT_OK;
}

/* Initial state: the static Lame field of the held wall in an infinite medium, u = u_0 R_0 / R
 * (the exterior stiffness at R_out is that field's), velocity of the same shape tapered to rest
 * at the layer; every spring on its loading curve. Returns the energy given, E_in. */
static double initial_state(lat *L, double *y)
{
    const wt_lattice_params *p = L->p;
    int N = L->N;
    double u0 = p->r_wall - L->R0;
    double lay = isnan(p->layer) ? L->Rout - L->R0 : p->layer;
    for (int i = 0; i < N; i++) {
        y[i] = L->R[i] + u0 * L->R0 / L->R[i];
        double xi = (L->R[i] - L->R0) / lay, w = xi < 1 ? cos(0.5 * M_PI * xi) : 0.0;
        y[N + i] = p->v_wall * L->R0 / L->R[i] * w * w;
    }
    y[2 * N] = y[2 * N + 1] = 0;
    for (int k = 0; k < 2 * N; k++) {
        if (k == N - 1) continue;
        double e, rate;
        strain_of(L, k, y, &e, &rate);
        L->sp[k].branch = BR_LOADING;
        L->sp[k].em = e > 0 ? e : 0;
    }
    normalise(L, y);
    double K0, U0, D0;
    energies(L, y, &K0, &U0, &D0);
    double e_in = K0 + U0 + D0;
    return e_in > 0 ? e_in : 0;
}

/* The error control: absolute tolerances from the problem's scales: on the radii a thousandth
 * of the relative tolerance of the wall radius, on the velocities the relative tolerance of the
 * larger of the wall speed and the recoil speed c_s e_f, on the two energy accumulators a
 * thousandth of it of the energy given. Near rest a tighter absolute tolerance on velocities
 * would force tiny steps (while a node's velocity passes through zero), and the energy identity
 * is relative to the energy given, whose velocity scale this is. */
static wt_status control_new(run *R, double e_input)
{
    const lat *L = &R->L;
    const wt_lattice_params *p = L->p;
    int N = L->N;
    double atol_r = isnan(p->atol_r) ? 1e-3 * p->rtol * p->r_wall : p->atol_r;
    double vsc = fmax(p->v_wall, R->c_s * fmax(p->failure_strain, (p->r_wall - L->R0) / L->R0));
    double esc = e_input > 0 ? e_input : 0.5 * p->density * vsc * vsc * p->r_wall * p->r_wall;
    for (int i = 0; i < N; i++) {
        R->ascale[i] = atol_r;
        R->ascale[N + i] = p->rtol * vsc;
    }
    R->ascale[2 * N] = R->ascale[2 * N + 1] = atol_r / p->r_wall * esc;
    R->ctl = gsl_odeiv2_control_scaled_new(1.0, p->rtol, 1.0, 0.0, R->ascale, (size_t)R->dim);
    return R->ctl ? WT_OK : WT_ENOMEM;
}

/* A bracketed crossing of one spring's switching function: g(a) < 0 <= g(b). */
typedef struct bracket {
    int k, kind;
    double a, ga, b, gb;
} bracket;

/* The first crossing of spring k's switching function (kind 0: branch switch, 1: turning point)
 * in the step (t0, t1] on the sub-interval states ysub, bracketed in *br and estimated on the
 * Hermite interpolant; INFINITY when none. */
static double spring_switch(run *R, int k, int kind, double t0, double t1, bracket *br)
{
    lat *L = &R->L;
    double g0 = 0, e0 = 0, e1 = 0, rr = 0;
    int has0 = kind == 0 ? event_fn(L, k, R->y0, &g0) : turn_fn(L, k, R->y0, &g0, &e0);
    /* a switch from exactly on the threshold counts too (a spring set unloading at a standstill
     * that then loads), except for the turning point */
    if (!has0 || !(kind == 0 ? g0 <= 0 : g0 < 0)) return INFINITY;
    double ga = g0, ta = t0;
    for (int q = 0; q < NSUB; q++) {
        const double *yq = R->ysub + (size_t)q * R->dim;
        double gq = 0, tq = t0 + (t1 - t0) * (q + 1) / NSUB;
        if (kind == 0) event_fn(L, k, yq, &gq);
        else turn_fn(L, k, yq, &gq, &e1);
        if (kind == 0 ? gq > 0 : gq >= 0) {
            if (kind == 1) { /* a turning point only matters while stretched */
                strain_of(L, k, R->y0, &e0, &rr);
                if (!(e0 > 0 || e1 > 0)) return INFINITY;
            }
            *br = (bracket){k, kind, ta, ga, tq, gq};
            return illinois(L, &R->ip, 0, k, kind, ta, ga, tq, gq, R->ytmp);
        }
        ga = gq;
        ta = tq;
    }
    return INFINITY;
}

/* Which of spring k's switching functions change sign between the step's start and one of its
 * sub-interval states (bit 0: branch switch, bit 1: turning point), from its strain and strain
 * rate there alone: spring_switch, which brackets and locates the crossing, need only be asked
 * about these. The spring is not torn (a torn one has no switch). */
static int may_switch(const run *R, int k)
{
    const lat *L = &R->L;
    const spring *s = &L->sp[k];
    double e, rate, thr = s->branch == BR_LOADING ? L->p->failure_strain : s->em;
    strain_of(L, k, R->y0, &e, &rate);
    int mask = 0, want0 = e - thr <= 0, want1 = s->branch == BR_LOADING && -rate < 0;
    for (int q = 0; q < NSUB && (want0 || want1); q++) {
        strain_of(L, k, R->ysub + (size_t)q * R->dim, &e, &rate);
        if (want0 && e - thr > 0) mask |= 1, want0 = 0;
        if (want1 && -rate >= 0) mask |= 2, want1 = 0;
    }
    return mask;
}

/* The earliest branch switch of any spring in the step (t0, t1]: its time (INFINITY: none),
 * spring and kind. States inside the step (Hermite) are sampled, so that a switch that comes
 * and goes within one step (a spring reloaded past its largest strain and unloaded again) is
 * not missed. The switches are ordered on the Hermite interpolant, and only the earliest is
 * then located on single integrator steps (a later one found already past at the new state
 * is switched there by normalise). */
static double earliest_switch(run *R, double t0, double t1, int *k_ev, int *kind_ev)
{
    int N = R->L.N, dim = R->dim;
    for (int q = 0; q < NSUB - 1; q++) herm_at(&R->ip, t0 + (t1 - t0) * (q + 1) / NSUB, R->ysub + (size_t)q * dim);
    memcpy(R->ysub + (size_t)(NSUB - 1) * dim, R->y, (size_t)dim * sizeof *R->y);
    double t_est = INFINITY;
    bracket best = {-1, 0, 0, 0, 0, 0}, br = best;
    const lat *L = &R->L;
    for (int k = 0; k < 2 * N; k++) {
        if (k == N - 1 || L->p->linear || L->sp[k].branch == BR_FAILED) continue;
        int mask = may_switch(R, k);
        for (int kind = 0; kind < 2; kind++) {
            if (!(mask & (1 << kind))) continue;
            double tk = spring_switch(R, k, kind, t0, t1, &br);
            if (tk < t_est) t_est = tk, best = br;
        }
    }
    *k_ev = best.k;
    *kind_ev = best.kind;
    if (best.k < 0) return INFINITY;
    return locate(&R->L, &R->ip, best.k, best.kind, best.a, best.ga, best.b, best.gb, R->ytmp);
}

/* Moves the state to the switch at t_ev and switches spring k_ev's branch (then any other
 * switch already past); the step now ends there. */
static void apply_switch(run *R, double t_ev, int k_ev, int kind_ev, wt_lattice_result *res)
{
    lat *L = &R->L;
    interp_at(&R->ip, t_ev, R->y);
    spring *s = &L->sp[k_ev];
    double e, rate;
    strain_of(L, k_ev, R->y, &e, &rate);
    if (kind_ev == 1) {
        if (e > 0) set_elastic(L, s, e);
    } else if (s->branch == BR_LOADING) {
        s->branch = BR_FAILED;
    } else {
        s->branch = BR_LOADING;
        s->em = e;
    }
    normalise(L, R->y);
    res->events++;
    /* interpolate over (t0, t_ev] from the exact state */
    R->ip.t1 = t_ev;
    GSL_ODEIV_FN_EVAL(&R->sys, t_ev, R->y, R->dydt1);
}

/* The largest wall radius: at the wall's turning point when it falls in the step (t0, t1]
 * (bisection on the Hermite interpolant), else at the step's end. */
static void track_wall_max(run *R, double t0, double t1, wt_lattice_result *res)
{
    int N = R->L.N;
    if (R->y0[N] > 0 && R->y[N] <= 0) {
        double lo = t0, hi = t1;
        for (int it = 0; it < 80 && hi - lo > 1e-13 * (t1 - t0 + 1e-300); it++) {
            double mid = 0.5 * (lo + hi);
            herm_at(&R->ip, mid, R->ytmp);
            if (R->ytmp[N] <= 0) hi = mid;
            else lo = mid;
        }
        herm_at(&R->ip, hi, R->ytmp);
        if (R->ytmp[0] > res->r_max) {
            res->r_max = R->ytmp[0];
            res->t_r_max = hi;
        }
    }
    if (R->y[0] > res->r_max) {
        res->r_max = R->y[0];
        res->t_r_max = t1;
    }
}

/* The outputs at k dt_out in the step up to t (Hermite interpolation). */
static wt_status record_outputs(run *R, double t, size_t *k_out, wt_lattice_result *res)
{
    const wt_lattice_params *p = R->L.p;
    for (double next = (double)*k_out * p->dt_out; next <= t; next = (double)*k_out * p->dt_out) {
        if (grow(res, &R->cap, R->L.N) != WT_OK) return WT_ENOMEM;
        herm_at(&R->ip, next, R->ytmp);
        record(&R->L, res, next, R->ytmp);
        (*k_out)++;
    }
    return WT_OK;
}

/* One adaptive step from (t, y0) with the derivative dydt0 already known (the previous step's
 * end: the first stage is not evaluated again), to R->y at the new *t: the step is retried with
 * the size the error control gives until its error is within the tolerance (halved when the
 * right-hand side rejects a stage, a cell crushed). *h is the next step's size. */
static int take_step(run *R, double *t, double t_max, double *h)
{
    size_t sz = (size_t)R->dim * sizeof *R->y;
    for (int tries = 0; tries < 200; tries++) {
        double hs = fmin(*h, t_max - *t), hn = hs;
        if (!(hs > 0) || *t + hs == *t) return GSL_EFAILED;
        memcpy(R->y, R->y0, sz);
        int st = gsl_odeiv2_step_apply(R->step, *t, hs, R->y, R->yerr, R->dydt0, NULL, &R->sys);
        if (st == GSL_EFAULT || st == GSL_EBADFUNC) return st;
        if (st != GSL_SUCCESS) {
            *h = 0.5 * hs;
            continue;
        }
        if (gsl_odeiv2_control_hadjust(R->ctl, R->step, R->y, R->yerr, R->dydt0, &hn) == GSL_ODEIV_HADJ_DEC) {
            *h = hn;
            continue;
        }
        *t = hs == t_max - *t ? t_max : *t + hs;
        *h = hn;
        return GSL_SUCCESS;
    }
    memcpy(R->y, R->y0, sz);
    return GSL_EFAILED;
}

/* Integrates from the initial state until the kinetic energy has stayed below decay E_in for a
 * window (4 shear-wave transits of the lattice) or t_max; returns the end time in *t. */
static wt_status integrate(run *R, wt_lattice_result *res, double *t_end, double window, wt_progress *pg, wt_error *err)
{
    lat *L = &R->L;
    const wt_lattice_params *p = L->p;
    int N = L->N, dim = R->dim;
    double t = 0, hstep = 1e-3 * L->h / fmax(R->c, p->v_wall > 0 ? p->v_wall : R->c);
    double t_last_high = 0, thr = p->decay * res->e_input;
    size_t k_out = 1;
    long nsteps = 0;
    wt_status st = WT_OK;
    GSL_ODEIV_FN_EVAL(&R->sys, t, R->y, R->dycur);
    while (t < p->t_max) {
        if ((nsteps & 255) == 0 && (st = wt_progress_check(pg)) != WT_OK) break;
        memcpy(R->y0, R->y, (size_t)dim * sizeof *R->y);
        memcpy(R->dydt0, R->dycur, (size_t)dim * sizeof *R->y);
        double t0 = t;
        if (hstep > p->dt_out) hstep = p->dt_out;
        int gs = take_step(R, &t, p->t_max, &hstep);
        if (gs != GSL_SUCCESS) {
            st = wt_error_set(err, wt_status_from_gsl(gs), "", "lattice integration failed at t = %.6g s: %s", t,
                              gsl_strerror(gs));
            break;
        }
        nsteps++;
        R->ip.t0 = t0;
        R->ip.t_ex = NAN;
        R->ip.t1 = t;
        GSL_ODEIV_FN_EVAL(&R->sys, t, R->y, R->dydt1);
        int k_ev = -1, kind_ev = 0;
        double t_ev = earliest_switch(R, t0, t, &k_ev, &kind_ev);
        if (k_ev >= 0) {
            apply_switch(R, t_ev, k_ev, kind_ev, res);
            t = t_ev;
        }
        track_wall_max(R, t0, t, res);
        if ((st = record_outputs(R, t, &k_out, res)) != WT_OK) {
            st = wt_error_set(err, WT_ENOMEM, "", "out of memory");
            break;
        }
        memcpy(R->dycur, R->dydt1, (size_t)dim * sizeof *R->y);
        double K, U, D;
        energies(L, R->y, &K, &U, &D);
        double bal = K + U + D + R->y[2 * N] + R->y[2 * N + 1];
        if (res->e_input > 0) {
            double er = fabs(bal - res->e_input) / res->e_input;
            if (er > res->energy_error) res->energy_error = er;
        }
        if (K > thr) t_last_high = t;
        if (t - t_last_high >= window && t >= window) {
            res->decayed = 1;
            break;
        }
    }
    res->steps = nsteps;
    *t_end = t;
    return st;
}

/* The end state's energies, the permanent radius (at rest, or the mean over the last window of
 * outputs when the motion has not decayed) and the torn zone. */
static void finish(const run *R, double t, double window, wt_lattice_result *res)
{
    const lat *L = &R->L;
    const double *y = R->y;
    int N = L->N;
    res->t_end = t;
    double K, U, D;
    energies(L, y, &K, &U, &D);
    res->e_kinetic = K;
    res->e_stored = U;
    res->e_hysteresis = D;
    res->e_viscous = y[2 * N];
    res->e_boundary = y[2 * N + 1];
    res->e_dissipated = D + y[2 * N] + y[2 * N + 1];
    if (res->decayed) {
        res->r_perm = y[0];
    } else {
        double acc = 0;
        size_t cnt = 0;
        for (size_t k = res->n_out; k-- > 0 && res->t[k] >= t - window;) {
            acc += res->r_wall[k];
            cnt++;
        }
        res->r_perm = cnt ? acc / cnt : y[0];
    }
    res->r_damage = res->r_perm;
    res->R_damage = L->R0;
    for (int i = 0; i < N; i++)
        if (L->sp[N + i].branch == BR_FAILED) {
            res->torn_hoops++;
            res->R_damage = L->R[i];
            res->r_damage = y[i];
        }
}

wt_status wt__lattice_run(const wt_lattice_params *p, wt_lattice_result *res, wt_progress *pg, wt_error *err)
{
    memset(res, 0, sizeof *res);
    wt_status st = check_params(p, err);
    if (st != WT_OK) return st;
    run R;
    memset(&R, 0, sizeof R);
    res->masses = p->masses;
    res->r_nodes = p->record_nodes ? malloc(sizeof(double)) : NULL;
    if (run_alloc(&R, p) != WT_OK || (p->record_nodes && !res->r_nodes)) goto nomem;
    res->e_input = initial_state(&R.L, R.y);
    res->r_ref = R.L.R0;
    if (control_new(&R, res->e_input) != WT_OK) goto nomem;
    res->r_max = R.y[0];
    res->t_r_max = 0;
    if (grow(res, &R.cap, R.L.N) != WT_OK) goto nomem;
    record(&R.L, res, 0.0, R.y);
    double t = 0, window = 4.0 * (R.L.Rout - R.L.R0) / R.c_s;
    if ((st = integrate(&R, res, &t, window, pg, err)) != WT_OK) goto done;
    finish(&R, t, window, res);
    if (pg) {
        pg->ode_steps += res->steps;
        pg->rhs_evals += R.L.nrhs;
    }
    goto done;
nomem:
    st = wt_error_set(err, WT_ENOMEM, "", "out of memory");
done:
    if (st != WT_OK) wt__lattice_result_clear(res);
    run_free(&R);
    return st;
}
