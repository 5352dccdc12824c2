/* waves_history.c - piecewise-linear load histories and the exact Duhamel integral of a
 * (damped) modal oscillator driven by them.
 *
 * The seed writes every modal amplitude as a Duhamel integral, a_j(t) = -(1/omega_j) int_0^t
 * sin omega_j (t - tau) fbar_j(tau) dtau (appendix M Eq. 23a, 36; appendix K Eq. 22) and, for
 * the viscoelastic solid, the damped form of Eq. (30). With f_p(t) piecewise linear (appendix M
 * Eq. 23b) the integral has a closed form on every piece, so the response is exact at any time,
 * independent of the sampling. Here that closed form is a one-step propagator of the oscillator
 * y'' + 2 zeta omega y' + omega^2 y = q(t) for q linear over the step:
 *     (y, y')(t + h) = A(h) (y, y')(t) + B(h) (q(t), q(t + h)),
 * built from the impulse response g(t) = exp(-zeta omega t) sin(omega_d t) / omega_d and its
 * first two moments, with a Taylor series for omega h <= 1 (including omega = 0, a rigid-body
 * mode) so that nothing cancels. The responses to q' and q'' are y' and y'' (the system is at
 * rest before the load starts), which is what the static-dynamic superposition needs. The
 * first-order lag z' = lambda z + q (the relaxation roots of the standard linear solid) is
 * integrated the same way.
 */
#include "waves.h"

#include <math.h>

/* Largest index i with t[i] <= x, or -1 when x < t[0]. */
static long piece_of(const wt_waves_history *h, double x)
{
    if (h->n == 0 || x < h->t[0]) return -1;
    size_t lo = 0, hi = h->n - 1;
    if (x >= h->t[hi]) return (long)hi;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (h->t[mid] <= x)
            lo = mid;
        else
            hi = mid;
    }
    return (long)lo;
}

double wt__waves_history_eval(const wt_waves_history *h, double t)
{
    long i = piece_of(h, t);
    if (i < 0) return 0.0;
    size_t n = h->n;
    if ((size_t)i == n - 1) return t == h->t[n - 1] ? h->f[n - 1] : 0.0;
    double t0 = h->t[i], t1 = h->t[i + 1];
    return h->f[i] + (h->f[i + 1] - h->f[i]) * (t - t0) / (t1 - t0);
}

double wt__waves_history_slope(const wt_waves_history *h, double t)
{
    long i = piece_of(h, t);
    if (i < 0) return 0.0;
    size_t n = h->n;
    if ((size_t)i == n - 1) {
        if (t != h->t[n - 1] || n < 2 || h->t[n - 2] == h->t[n - 1]) return 0.0;
        i = (long)n - 2;
    }
    return (h->f[i + 1] - h->f[i]) / (h->t[i + 1] - h->t[i]);
}

double wt__waves_history_limit(const wt_waves_history *h, double t, int side)
{
    size_t n = h->n;
    if (n == 0) return 0.0;
    if (side > 0) return t >= h->t[n - 1] ? 0.0 : wt__waves_history_eval(h, t);
    if (side < 0) {
        if (t <= h->t[0] || t > h->t[n - 1]) return 0.0;
        size_t lo = 0, hi = n - 1; /* the last i with t[i] < t: then t[i] < t <= t[i + 1] */
        while (hi - lo > 1) {
            size_t mid = (lo + hi) / 2;
            if (h->t[mid] < t)
                lo = mid;
            else
                hi = mid;
        }
        return h->f[lo] + (h->f[lo + 1] - h->f[lo]) * (t - h->t[lo]) / (h->t[lo + 1] - h->t[lo]);
    }
    return wt__waves_history_eval(h, t);
}

/* x^k / k! */
static double pw(double x, int k)
{
    static const double inv_fact[] = {1.0, 1.0, 0.5, 1.0 / 6.0, 1.0 / 24.0, 1.0 / 120.0};
    double r = 1.0;
    for (int i = 0; i < k; i++) r *= x;
    return r * inv_fact[k];
}

double wt__waves_history_integral(const wt_waves_history *h, int k, double t)
{
    if (k <= 0) return wt__waves_history_eval(h, t);
    if (k > 3) k = 3;
    /* Cauchy: I_k(t) = int_0^t (t - s)^(k-1) / (k-1)! f(s) ds, piece by piece. */
    double sum = 0.0;
    for (size_t i = 0; i + 1 < h->n; i++) {
        double a = h->t[i], b = h->t[i + 1];
        if (a >= t) break;
        if (b <= a) continue;
        double beta = (h->f[i + 1] - h->f[i]) / (b - a);
        double e = b < t ? b : t;
        double x1 = t - a, x0 = t - e;
        double alpha_t = h->f[i] + beta * x1; /* the piece's line continued to s = t */
        sum += alpha_t * (pw(x1, k) - pw(x0, k)) - beta * k * (pw(x1, k + 1) - pw(x0, k + 1));
    }
    return sum;
}

/* int_0^h t e^(s t) dt, without cancellation for small |s h|. */
static double t_exp_moment(double s, double h)
{
    double x = s * h;
    if (fabs(x) < 0.5) { /* h^2 sum x^n / (n! (n + 2)) */
        double term = 1.0, sum = 0.5;
        for (int n = 1; n < 30; n++) {
            term *= x / n;
            sum += term / (n + 2.0);
            if (fabs(term) < 1e-18) break;
        }
        return h * h * sum;
    }
    return ((x - 1.0) * exp(x) + 1.0) / (s * s);
}

void wt__osc_step_init(wt_osc_step *s, double omega, double zeta, double h)
{
    double g, gd, i0, i1;
    double wh = omega * h;
    s->h = h;
    s->omega = omega;
    s->zeta = zeta;
    if (wh <= 1.0 && zeta * wh <= 1.0) {
        /* Taylor series of g about 0: d_n = c_n h^n, c_0 = 0, c_1 = 1,
         * (n+2)(n+1) c_{n+2} = -2 zeta omega (n+1) c_{n+1} - omega^2 c_n. */
        double dm = 0.0, d = h; /* d_{n-1}, d_n for n = 1 */
        double sg = h, sgd = 1.0, si0 = h / 2.0, si1 = h / 3.0; /* partial sums (scaled below) */
        double zw = 2.0 * zeta * omega * h, w2 = wh * wh;
        for (int j = 0; j < 40; j++) { /* d_{j+2} from d_{j+1} = d and d_j = dm */
            double dn2 = (-zw * (j + 1) * d - w2 * dm) / ((j + 2.0) * (j + 1.0));
            int m = j + 2;
            sg += dn2;
            sgd += m * dn2 / h;
            si0 += dn2 / (m + 1.0);
            si1 += dn2 / (m + 2.0);
            dm = d;
            d = dn2;
            if (fabs(dn2) <= 1e-18 * h && fabs(dm) <= 1e-18 * h) break;
        }
        g = sg;
        gd = sgd;
        i0 = h * si0;
        i1 = h * h * si1;
    } else if (zeta < 1.0) {
        double wd = omega * sqrt(1.0 - zeta * zeta);
        double e = exp(-zeta * wh);
        double sn = sin(wd * h), cs = cos(wd * h);
        g = e * sn / wd;
        gd = e * (cs - zeta * omega * sn / wd);
        double w2 = omega * omega;
        i0 = (1.0 - gd - 2.0 * zeta * omega * g) / w2;
        i1 = (-h * gd + g - 2.0 * zeta * omega * h * g + 2.0 * zeta * omega * i0) / w2;
    } else {
        /* Critically or over-damped (a viscous mode, appendix J Eq. A12): real roots
         * s1 = -omega / (zeta + sqrt(zeta^2 - 1)) (slow, free of cancellation) and
         * s2 = -omega (zeta + sqrt(zeta^2 - 1)); g = (e^(s1 t) - e^(s2 t)) / (s1 - s2). */
        double wq = omega * sqrt(zeta * zeta - 1.0), w2 = omega * omega;
        if (wq * h < 0.5) { /* near-critical: hyperbolic form, no divided difference */
            double e = exp(-zeta * wh), sh = wq > 0 ? sinh(wq * h) / wq : h, ch = cosh(wq * h);
            g = e * sh;
            gd = e * (ch - zeta * omega * sh);
            i0 = (1.0 - gd - 2.0 * zeta * omega * g) / w2;
            i1 = (-h * gd + g - 2.0 * zeta * omega * h * g + 2.0 * zeta * omega * i0) / w2;
        } else {
            double q = zeta + sqrt(zeta * zeta - 1.0), s1 = -omega / q, s2 = -omega * q, d = s1 - s2;
            double e1 = exp(s1 * h), e2 = exp(s2 * h);
            g = (e1 - e2) / d;
            gd = (s1 * e1 - s2 * e2) / d;
            i0 = (expm1(s1 * h) / s1 - expm1(s2 * h) / s2) / d;
            i1 = (t_exp_moment(s1, h) - t_exp_moment(s2, h)) / d;
        }
    }
    s->a11 = gd + 2.0 * zeta * omega * g;
    s->a12 = g;
    s->a21 = -omega * omega * g;
    s->a22 = gd;
    s->b1a = i1 / h;
    s->b1b = i0 - i1 / h;
    s->b2a = g - i0 / h;
    s->b2b = i0 / h;
}

/* The forcing q on piece p ([t_p, t_{p+1}], t_p < t_{p+1}) at time x. */
static double lin(const wt_waves_history *h, size_t p, double x)
{
    return h->f[p] + (h->f[p + 1] - h->f[p]) * (x - h->t[p]) / (h->t[p + 1] - h->t[p]);
}

/* Skips zero-length pieces (jumps) starting at p. */
static size_t next_piece(const wt_waves_history *h, size_t p)
{
    while (p + 1 < h->n && h->t[p + 1] == h->t[p]) p++;
    return p;
}

static wt_status check_times(const wt_waves_history *h, const double *ts, size_t n_t)
{
    if (!h || h->n == 0) return WT_EINVAL;
    for (size_t k = 1; k < n_t; k++)
        if (!(ts[k] >= ts[k - 1])) return WT_EINVAL;
    return WT_OK;
}

/* Walks the history toward the sampling times: sub-steps that end at a sampling time or at a
 * point of the history, with the forcing linear over each (zero past the last point). */
typedef struct walker {
    const wt_waves_history *h;
    double cur; /* the state is known at cur */
    size_t p;   /* the piece holding cur */
    double hs[2]; /* lengths of the two cached step propagators (-1: none) */
} walker;

static void walk_init(walker *w, const wt_waves_history *h)
{
    w->h = h;
    w->cur = h->t[0];
    w->p = next_piece(h, 0);
    w->hs[0] = w->hs[1] = -1;
}

/* The next sub-step toward T: 0 when the state is at T already; else its length, the forcing
 * at its ends, and which of the two cached propagators to use (*init: build it first). The
 * steps between uniform sampling times are all alike, so two propagators cover them and the
 * odd ones at the history's points. */
static int walk_next(walker *w, double T, size_t k, double *dt, double *qa, double *qb, int *slot, int *init)
{
    if (!(w->cur < T)) return 0;
    const wt_waves_history *h = w->h;
    double tgt;
    if (w->p + 1 >= h->n) { /* past the last point: free motion */
        tgt = T;
        *qa = *qb = 0.0;
    } else {
        double end = h->t[w->p + 1];
        tgt = T < end ? T : end;
        *qa = lin(h, w->p, w->cur);
        *qb = lin(h, w->p, tgt);
    }
    *dt = tgt - w->cur;
    *init = 0;
    if (fabs(*dt - w->hs[0]) <= 1e-12 * *dt)
        *slot = 0;
    else if (fabs(*dt - w->hs[1]) <= 1e-12 * *dt)
        *slot = 1;
    else {
        *slot = (w->hs[0] < 0 || k < 2) ? 0 : 1;
        w->hs[*slot] = *dt;
        *init = 1;
    }
    w->cur = tgt;
    if (w->p + 1 < h->n && w->cur >= h->t[w->p + 1]) w->p = next_piece(h, w->p + 1);
    return 1;
}

wt_status wt__osc_response(const wt_waves_history *h, double omega, double zeta, const double *ts,
                          size_t n_t, double *y, double *yd, double *ydd, double *yddd)
{
    return wt__osc_response_q(h, omega, zeta, ts, n_t, NULL, NULL, y, yd, ydd, yddd);
}

wt_status wt__osc_response_q(const wt_waves_history *h, double omega, double zeta, const double *ts, size_t n_t,
                            const double *qs, const double *qds, double *y, double *yd, double *ydd, double *yddd)
{
    if (!(omega >= 0) || !isfinite(omega) || !(zeta >= 0) || !isfinite(zeta) || check_times(h, ts, n_t) != WT_OK)
        return WT_EINVAL;
    wt_osc_step step[2];
    walker w;
    walk_init(&w, h);
    double sy = 0.0, sv = 0.0, dt, qa, qb;
    int slot, init;
    for (size_t k = 0; k < n_t; k++) {
        double T = ts[k];
        while (walk_next(&w, T, k, &dt, &qa, &qb, &slot, &init)) {
            if (init) wt__osc_step_init(&step[slot], omega, zeta, dt);
            wt_osc_step_apply(&step[slot], qa, qb, &sy, &sv);
        }
        double yy = T < h->t[0] ? 0.0 : sy, vv = T < h->t[0] ? 0.0 : sv;
        double q = qs ? qs[k] : wt__waves_history_eval(h, T);
        double a = q - 2.0 * zeta * omega * vv - omega * omega * yy;
        if (y) y[k] = yy;
        if (yd) yd[k] = vv;
        if (ydd) ydd[k] = a;
        if (yddd) yddd[k] = (qds ? qds[k] : wt__waves_history_slope(h, T)) - 2.0 * zeta * omega * a - omega * omega * vv;
    }
    return WT_OK;
}

void wt__lag_step_init(wt_lag_step *s, double lambda, double h)
{
    double x = lambda * h;
    s->h = h;
    s->lambda = lambda;
    s->E = exp(x);
    if (fabs(x) < 0.1) {
        /* p1 = h sum x^n / (n+1)!, p2 = h^2 sum x^n / (n+2)! */
        double a = 1, b = 0.5, fact1 = 1, fact2 = 0.5;
        for (int n = 1; n < 14; n++) {
            fact1 *= x / (n + 1);
            fact2 *= x / (n + 2);
            a += fact1;
            b += fact2;
        }
        s->p1 = h * a;
        s->p2 = h * h * b;
    } else {
        s->p1 = expm1(x) / lambda;
        s->p2 = (expm1(x) - x) / (lambda * lambda);
    }
}

wt_status wt__lag_response(const wt_waves_history *h, double lambda, const double *ts, size_t n_t, double *z)
{
    if (!isfinite(lambda) || check_times(h, ts, n_t) != WT_OK) return WT_EINVAL;
    wt_lag_step step[2];
    walker w;
    walk_init(&w, h);
    double sz = 0.0, dt, qa, qb;
    int slot, init;
    for (size_t k = 0; k < n_t; k++) {
        double T = ts[k];
        while (walk_next(&w, T, k, &dt, &qa, &qb, &slot, &init)) {
            if (init) wt__lag_step_init(&step[slot], lambda, dt);
            wt_lag_step_apply(&step[slot], qa, qb, &sz);
        }
        z[k] = T < h->t[0] ? 0.0 : sz;
    }
    return WT_OK;
}
