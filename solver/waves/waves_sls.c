/* waves_sls.c - the standard linear solid of appendix K section 2b (Eq. 26-34) mode by mode,
 * shared by the modal solvers (waves_plane.c, axisym_solve.c).
 *
 * With sigma (1 + tau_e d/dt) = E_o (1 + tau_s d/dt) eps applied to the whole elastic tensor (nu
 * fixed), the correspondence principle keeps the elastic mode shapes of the relaxed modulus E_o
 * and turns each modal equation into
 *     (1 + tau_e s) s^2 q + omega_o^2 (1 + tau_s s) q = (1 + tau_e s) g,
 * g the modal force of the surface tractions. Its characteristic polynomial C(s) = tau_e s^3 +
 * s^2 + omega_o^2 tau_s s + omega_o^2 has the complex pair of Eq. (26) (omega = omega_R + i
 * omega_I, time factor exp(i omega t), from omega^2 = omega_o^2 beta(omega)) and one real
 * relaxation root s3 = -1/tau_e + 2 omega_I (Vieta). Partial fractions turn any response of the
 * mode into a damped oscillator (the pair) plus first-order lags (the real roots), each
 * integrated exactly for piecewise-linear loads by waves_history.c. The seed's damped modes
 * (Eq. 28-30, or the approximate root of Eq. 34) keep the oscillator only, with the relaxed
 * static part.
 */
#include "waves.h"

#include <complex.h>
#include <math.h>

wt_status wt__sls_omega(double omega_o, double tau_sigma, double tau_epsilon, int seed_approx, double *omega_r,
                       double *omega_i)
{
    double complex w;
#define BETA(x) ((1.0 + I * (x) * tau_sigma) / (1.0 + I * (x) * tau_epsilon))
    if (seed_approx) {
        /* Eq. (34): omega_co = omega_o (|beta^1/2(omega_o)| + i Im beta^1/2(omega_o)), then
         * omega_R = omega_o |beta^1/2(omega_co)|, omega_I = omega_o Im beta^1/2(omega_co). */
        double complex s0 = csqrt(BETA(omega_o));
        double complex wco = omega_o * (cabs(s0) + I * cimag(s0));
        double complex s1 = csqrt(BETA(wco));
        *omega_r = omega_o * cabs(s1);
        *omega_i = omega_o * cimag(s1);
        return WT_OK;
    }
    w = omega_o * csqrt(BETA(omega_o));
    for (int it = 0; it < 60; it++) {
        double complex den = 1.0 + I * w * tau_epsilon;
        double complex F = w * w - omega_o * omega_o * BETA(w);
        double complex dF = 2.0 * w - omega_o * omega_o * I * (tau_sigma - tau_epsilon) / (den * den);
        double complex dw = F / dF;
        w -= dw;
        if (cabs(dw) <= 1e-15 * cabs(w)) {
            *omega_r = creal(w);
            *omega_i = cimag(w);
            return creal(w) > 0 && cimag(w) >= 0 ? WT_OK : WT_ENOCONV;
        }
    }
#undef BETA
    return WT_ENOCONV;
}

static double complex sls_num(double complex x, double te, double ts, int p, int m, int n)
{
    double complex v = 1.0;
    for (int i = 0; i < p; i++) v *= x;
    for (int i = 0; i < m; i++) v *= 1 + te * x;
    for (int i = 0; i < n; i++) v *= 1 + ts * x;
    return v;
}

wt_sls_pf wt__sls_fractions(double w2, double te, double ts, double wr, double wi, double s3, int p, int m, int n, int d4)
{
    double complex s1 = -wi + I * wr, x3 = s3, x4 = -1 / ts;
#define CPOLY(x) (te * (x) * (x) * (x) + (x) * (x) + w2 * ts * (x) + w2)
#define CDER(x) (3 * te * (x) * (x) + 2 * (x) + w2 * ts)
#define DERD(x) (d4 ? ts * CPOLY(x) + (1 + ts * (x)) * CDER(x) : CDER(x))
    double complex r1 = sls_num(s1, te, ts, p, m, n) / DERD(s1);
    wt_sls_pf f;
    f.p1 = 2 * creal(r1);
    f.p2 = 2 * cimag(r1) * wr;
    f.r3 = creal(sls_num(x3, te, ts, p, m, n) / DERD(x3));
    f.r4 = d4 ? creal(sls_num(x4, te, ts, p, m, n) / (ts * CPOLY(x4))) : 0.0;
    int deg_num = p + m + n, deg_den = 3 + d4;
    f.c0 = deg_num < deg_den ? 0.0 : pow(te, m) * pow(ts, n) / (te * (d4 ? ts : 1.0));
#undef CPOLY
#undef CDER
#undef DERD
    return f;
}

wt_status wt__sls_traction_mode(double omega_o, const wt_waves_material *m, wt_sls_mode *out)
{
    wt_sls_mode z = {.omega = omega_o, .zeta = 0.0, .s3 = 0.0};
    if (!(omega_o > 0) || !isfinite(omega_o)) return WT_EINVAL;
    double w2 = omega_o * omega_o;
    if (!m->viscoelastic) { /* a = q - g / omega^2 with q'' + omega^2 q = g (Eq. 2-23) */
        z.c0 = z.d0 = -1.0 / w2;
        z.cy = z.dy = 1.0;
        *out = z;
        return WT_OK;
    }
    double ts = m->tau_sigma, te = m->tau_epsilon, wr, wi;
    if (!(ts > te) || !(te > 0)) return WT_EINVAL;
    wt_status st = wt__sls_omega(omega_o, ts, te, m->sls_method == WT_SLS_DAMPED_EQ34, &wr, &wi);
    if (st != WT_OK) return st;
    double wbar = hypot(wr, wi);
    z.omega = wbar;
    z.zeta = wi / wbar;
    if (!(z.zeta < 0.999)) return WT_EUNSUPPORTED; /* the damped modal equation (29) needs an oscillation */
    if (m->sls_method != WT_SLS_EXACT) {
        /* Eq. (28)-(30): a = -y'' / omega_o^2 with y'' + 2 zeta wbar y' + wbar^2 y = g */
        z.c0 = z.d0 = -1.0 / w2;
        z.cy = z.dy = wbar * wbar / w2;
        z.cyd = z.dyd = 2.0 * z.zeta * wbar / w2;
        *out = z;
        return WT_OK;
    }
    /* a = -(1/omega_o^2) s^2 (1 + te s)^2 / ((1 + ts s) C(s)) g, the displacement over the
     * creep static part; b = beta a = -(1/omega_o^2) s^2 (1 + te s) / C(s) g */
    double s3 = -1.0 / te + 2.0 * wi, s4 = -1.0 / ts;
    if (!(s3 < 0) || fabs(s3 - s4) < 1e-9 * fabs(s4)) return WT_ESOLVER;
    z.s3 = s3;
    wt_sls_pf ga = wt__sls_fractions(w2, te, ts, wr, wi, s3, 2, 2, 0, 1);
    wt_sls_pf gb = wt__sls_fractions(w2, te, ts, wr, wi, s3, 2, 1, 0, 0);
    /* p1 (y' + wi y) - p2 y */
    z.c0 = -ga.c0 / w2;
    z.cy = -(ga.p1 * wi - ga.p2) / w2;
    z.cyd = -ga.p1 / w2;
    z.c3 = -ga.r3 / w2;
    z.c4 = -ga.r4 / w2;
    z.d0 = -gb.c0 / w2;
    z.dy = -(gb.p1 * wi - gb.p2) / w2;
    z.dyd = -gb.p1 / w2;
    z.d3 = -gb.r3 / w2;
    *out = z;
    return WT_OK;
}
