/* test_waves_history.c - piecewise-linear load histories and the exact Duhamel propagator:
 * values, slopes and repeated integrals against quadrature, the one-step propagator and the
 * whole response against an independent adaptive ODE integration (GSL rk8pd) and closed forms,
 * independence of the sampling, error paths. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "waves/waves.h"

static double tt[] = {0.0, 1e-6, 9e-6, 10e-6};
static double ff[] = {0.0, 1.0, 1.0, 0.0};
static const wt_waves_history trap = {4, tt, ff};
/* A history with a jump at 3 us, a start at 0.5 us with a jump from 0 and an end with a drop. */
static double tj[] = {0.5e-6, 3e-6, 3e-6, 6e-6, 8e-6};
static double fj[] = {0.8, 1.6, -0.4, 0.2, 0.7};
static const wt_waves_history jumpy = {5, tj, fj};

static void test_eval(void)
{
    CHECK_ABS(wt__waves_history_eval(&trap, -1e-6), 0, 0, "zero before the first point");
    CHECK_REL(wt__waves_history_eval(&trap, 0.25e-6), 0.25, 1e-14, "rise");
    CHECK_REL(wt__waves_history_eval(&trap, 5e-6), 1.0, 1e-14, "plateau");
    CHECK_REL(wt__waves_history_eval(&trap, 9.75e-6), 0.25, 1e-12, "fall");
    CHECK_ABS(wt__waves_history_eval(&trap, 11e-6), 0, 0, "zero after the last point");
    CHECK_REL(wt__waves_history_slope(&trap, 0.5e-6), 1e6, 1e-12, "slope of the rise");
    CHECK_REL(wt__waves_history_slope(&trap, 9.5e-6), -1e6, 1e-12, "slope of the fall");
    CHECK_ABS(wt__waves_history_slope(&trap, 20e-6), 0, 0, "slope zero after");
    CHECK_ABS(wt__waves_history_eval(&jumpy, 0.4e-6), 0, 0, "jumpy: zero before start");
    CHECK_REL(wt__waves_history_eval(&jumpy, 0.5e-6), 0.8, 1e-14, "jumpy: value at the start");
    CHECK_REL(wt__waves_history_eval(&jumpy, 3e-6), -0.4, 1e-14, "jump: the later value at the instant");
    CHECK_REL(wt__waves_history_eval(&jumpy, 2.9999e-6), 1.6 - 0.8 * 1e-4 / 2.5, 1e-10, "jump: left side");
    CHECK_REL(wt__waves_history_eval(&jumpy, 8e-6), 0.7, 1e-14, "value at the last point");
    CHECK_ABS(wt__waves_history_eval(&jumpy, 8.000001e-6), 0, 0, "drop to zero after the last point");
    CHECK_REL(wt__waves_history_slope(&jumpy, 8e-6), 0.25e6, 1e-12, "slope at the last point from the left");
    /* one-sided limits: they differ from the value at the jumps only */
    CHECK_REL(wt__waves_history_limit(&jumpy, 3e-6, -1), 1.6, 1e-14, "limit from the left at the jump");
    CHECK_REL(wt__waves_history_limit(&jumpy, 3e-6, +1), -0.4, 1e-14, "limit from the right at the jump");
    CHECK_ABS(wt__waves_history_limit(&jumpy, 0.5e-6, -1), 0, 0, "left of the start: 0");
    CHECK_REL(wt__waves_history_limit(&jumpy, 0.5e-6, +1), 0.8, 1e-14, "right of the start: the first value");
    CHECK_REL(wt__waves_history_limit(&jumpy, 8e-6, -1), 0.7, 1e-14, "left of the end: the last value");
    CHECK_ABS(wt__waves_history_limit(&jumpy, 8e-6, +1), 0, 0, "right of the end: 0");
    int same = 1;
    for (int i = 0; i <= 100; i++) {
        double t = 0.1e-6 * i + 0.013e-6, v = wt__waves_history_eval(&jumpy, t);
        same &= wt__waves_history_limit(&jumpy, t, -1) == v && wt__waves_history_limit(&jumpy, t, +1) == v &&
                wt__waves_history_limit(&jumpy, t, 0) == v;
    }
    CHECK(same, "away from the jumps both limits are the value");
}

struct qp {
    const wt_waves_history *h;
    double t;
    int k;
};
static double integrand(double s, void *p)
{
    const struct qp *q = p;
    double w = 1.0;
    for (int i = 1; i < q->k; i++) w *= (q->t - s) / i;
    return w * wt__waves_history_eval(q->h, s);
}

static void test_integrals(void)
{
    gsl_integration_workspace *ws = gsl_integration_workspace_alloc(200);
    const wt_waves_history *hs[] = {&trap, &jumpy};
    double times[] = {0.7e-6, 3e-6, 7.3e-6, 25e-6};
    for (int ih = 0; ih < 2; ih++)
        for (int k = 1; k <= 3; k++)
            for (int it = 0; it < 4; it++) {
                struct qp q = {hs[ih], times[it], k};
                gsl_function F = {integrand, &q};
                double pts[8];
                size_t np = 0;
                pts[np++] = 0;
                for (size_t i = 0; i < hs[ih]->n; i++)
                    if (hs[ih]->t[i] > pts[np - 1] && hs[ih]->t[i] < times[it]) pts[np++] = hs[ih]->t[i];
                pts[np++] = times[it];
                double got = wt__waves_history_integral(hs[ih], k, times[it]), want, abserr;
                gsl_integration_qagp(&F, pts, np, 0, 1e-13, 200, ws, &want, &abserr);
                double scale = pow(times[it], k);
                CHECK_ABS(got / scale, want / scale, 1e-11, "%s history, %d-fold integral at %.2g s vs quadrature",
                          ih ? "jumpy" : "trapezoid", k, times[it]);
            }
    CHECK_REL(wt__waves_history_integral(&trap, 1, 30e-6), 9e-6, 1e-12, "impulse of the 10 us trapezoid = 9 us");
    CHECK_REL(wt__waves_history_integral(&trap, 0, 5e-6), 1.0, 0, "0-fold integral is the value");
    gsl_integration_workspace_free(ws);
}

/* Independent reference: adaptive Runge-Kutta (rk8pd) on y'' + 2 zeta w y' + w^2 y = q(t). */
struct op {
    double w, z;
    const wt_waves_history *h;
    double qa, qb, h0, hh; /* linear forcing over one step when h is NULL */
};
static int rhs(double t, const double y[], double f[], void *p)
{
    const struct op *o = p;
    double q = o->h ? wt__waves_history_eval(o->h, t) : o->qa + (o->qb - o->qa) * (t - o->h0) / o->hh;
    f[0] = y[1];
    f[1] = q - 2 * o->z * o->w * y[1] - o->w * o->w * y[0];
    return GSL_SUCCESS;
}

static void ode_ref(struct op *o, double t0, double t1, double y[2])
{
    gsl_odeiv2_system sys = {rhs, NULL, 2, o};
    gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, (t1 - t0) * 1e-3 + 1e-300, 1e-24, 1e-13);
    double t = t0;
    gsl_odeiv2_driver_apply(d, &t, t1, y);
    gsl_odeiv2_driver_free(d);
}

static void test_step(void)
{
    double ws[] = {0.0, 3.0e4, 6.1e5, 3.8e7};
    double zs[] = {0.0, 0.05, 0.6, 1.0, 1.0000001, 2.5, 75.0};
    double hs[] = {1e-8, 3.3e-7, 2.9e-6};
    for (int iw = 0; iw < 4; iw++)
        for (int iz = 0; iz < 7; iz++)
            for (int ih = 0; ih < 3; ih++) {
                double w = ws[iw], z = zs[iz], h = hs[ih];
                wt_osc_step s;
                wt__osc_step_init(&s, w, z, h);
                double y = 2e-9, v = -3e-3, qa = 1.7, qb = -0.4;
                struct op o = {w, z, NULL, qa, qb, 0.0, h};
                double r[2] = {y, v};
                /* Scale the ODE so that the integrator's tolerance is meaningful: y ~ q h^2. */
                ode_ref(&o, 0.0, h, r);
                wt_osc_step_apply(&s, qa, qb, &y, &v);
                double ys = fabs(r[0]) + 1e-9 * h * h + 2e-9 + fabs(qa) * h * h, vs = fabs(r[1]) + 3e-3 + fabs(qa) * h;
                CHECK_ABS(y / ys, r[0] / ys, 1e-10, "step y: omega %.3g, zeta %.2g, h %.2g (omega h %.3g)", w, z, h, w * h);
                CHECK_ABS(v / vs, r[1] / vs, 1e-10, "step y': omega %.3g, zeta %.2g, h %.2g", w, z, h);
            }
    /* Both branches of the propagator meet at omega h = 1. */
    wt_osc_step a, b;
    wt__osc_step_init(&a, 1.0 / 1e-6 * (1 - 1e-12), 0.3, 1e-6);
    wt__osc_step_init(&b, 1.0 / 1e-6 * (1 + 1e-12), 0.3, 1e-6);
    CHECK_REL(a.b1a, b.b1a, 1e-9, "series and closed form agree at omega h = 1 (b1a)");
    CHECK_REL(a.b2b, b.b2b, 1e-9, "series and closed form agree at omega h = 1 (b2b)");
    CHECK_REL(a.a12, b.a12, 1e-9, "series and closed form agree at omega h = 1 (a12)");
    /* The over-damped branches (hyperbolic near critical, real roots beyond) meet too. */
    double zo = 1.2, wo = 0.5 / (1e-6 * sqrt(zo * zo - 1));
    wt__osc_step_init(&a, wo * (1 - 1e-12), zo, 1e-6);
    wt__osc_step_init(&b, wo * (1 + 1e-12), zo, 1e-6);
    CHECK_REL(a.b1a, b.b1a, 1e-9, "over-damped: hyperbolic and real-root forms agree (b1a)");
    CHECK_REL(a.b2b, b.b2b, 1e-9, "over-damped: hyperbolic and real-root forms agree (b2b)");
    CHECK_REL(a.a11, b.a11, 1e-9, "over-damped: hyperbolic and real-root forms agree (a11)");
    /* Rigid body: y'' = q exactly. */
    wt__osc_step_init(&a, 0.0, 0.0, 2.0);
    double y = 1.0, v = 0.5;
    wt_osc_step_apply(&a, 3.0, 6.0, &y, &v);
    CHECK_REL(y, 1.0 + 0.5 * 2 + 3.0 * 4 / 2 + 1.5 * 8 / 6, 1e-14,
              "rigid body: y = y0 + v0 h + q0 h^2/2 + q' h^3/6");
    CHECK_REL(v, 0.5 + 3.0 * 2 + 1.5 * 4 / 2, 1e-14, "rigid body: y' = v0 + q0 h + q' h^2/2");
}

static void test_response(void)
{
    /* Closed form: undamped response to the trapezoid is the sum of ramps
     * (t - sin(w t)/w)/w^2 weighted by the slope changes (appendix M Eq. 23b). */
    double w = 2 * M_PI * 6.1e3, ts[7] = {0, 0.5e-6, 1e-6, 5e-6, 9.5e-6, 10e-6, 37e-6};
    double y[7], yd[7], ydd[7], yddd[7];
    CHECK_STATUS(wt__osc_response(&trap, w, 0.0, ts, 7, y, yd, ydd, yddd), WT_OK, "response of the trapezoid");
    int ok = 1;
    double maxerr = 0;
    for (int k = 0; k < 7; k++) {
        double t = ts[k], sum = 0, sumd = 0;
        double tk[] = {0, 1e-6, 9e-6, 10e-6}, dk[] = {1e6, -1e6, -1e6, 1e6};
        for (int j = 0; j < 4; j++)
            if (t > tk[j]) {
                double s = t - tk[j];
                sum += dk[j] * (s - sin(w * s) / w) / (w * w);
                sumd += dk[j] * (1 - cos(w * s)) / (w * w);
            }
        double e = fabs(y[k] - sum) / 1e-10 + fabs(yd[k] - sumd) / 1e-5;
        if (e > maxerr) maxerr = e;
        ok &= fabs(y[k] - sum) <= 1e-12 * 2.5e-10 + 1e-22 && fabs(yd[k] - sumd) <= 1e-9 * 1e-5;
    }
    CHECK(ok, "undamped trapezoid response equals the closed form (scaled error %.2g)", maxerr);
    CHECK_REL(ydd[3], 1.0 - w * w * y[3], 1e-12, "y'' = q - omega^2 y on the plateau");
    CHECK_REL(yddd[1], 1e6 - w * w * yd[1], 1e-12, "y''' = q' - omega^2 y' on the rise");

    /* Damped response to the jumpy history against rk8pd, piece by piece (the integrator restarts at the
     * history's points so that it never steps over a jump). */
    double zw[][2] = {{4.0e5, 0.07}, {2.0e4, 0.4}, {0.0, 0.0}, {3.0e5, 1.0}, {6.0e5, 3.0}};
    for (int c = 0; c < 5; c++) {
        double om = zw[c][0], ze = zw[c][1];
        double tq[] = {0.2e-6, 2e-6, 3e-6, 4.1e-6, 8e-6, 12.5e-6};
        double yq[6], vq[6];
        CHECK_STATUS(wt__osc_response(&jumpy, om, ze, tq, 6, yq, vq, NULL, NULL), WT_OK, "jumpy response");
        struct op o = {om, ze, &jumpy, 0, 0, 0, 0};
        double r[2] = {0, 0}, t0 = jumpy.t[0];
        double stops[] = {3e-6, 6e-6, 8e-6};
        int good = 1;
        double worst = 0;
        for (int k = 0; k < 6; k++) {
            if (tq[k] < jumpy.t[0]) {
                good &= yq[k] == 0 && vq[k] == 0;
                continue;
            }
            for (int j = 0; j < 3; j++)
                if (stops[j] > t0 && stops[j] < tq[k]) {
                    ode_ref(&o, t0, stops[j], r);
                    t0 = stops[j];
                }
            if (tq[k] > t0) ode_ref(&o, t0, tq[k], r);
            t0 = tq[k];
            double sy = 1e-12 * 1e0 + fabs(r[0]) + 1e-13, sv = fabs(r[1]) + 1e-7;
            double e = fmax(fabs(yq[k] - r[0]) / sy, fabs(vq[k] - r[1]) / sv);
            if (e > worst) worst = e;
        }
        CHECK(good && worst < 1e-8, "damped response (omega %.3g, zeta %.2g) matches rk8pd across jumps (rel %.2g)", om, ze,
              worst);
    }

    /* Exact at any time: the value at 37 us does not depend on the sampling that led there. */
    double coarse[2] = {0, 37e-6}, fine[4001], yc[2], yf[4001];
    for (int k = 0; k <= 4000; k++) fine[k] = 37e-6 * k / 4000.0;
    wt__osc_response(&trap, 8.3e5, 0.02, coarse, 2, yc, NULL, NULL, NULL);
    wt__osc_response(&trap, 8.3e5, 0.02, fine, 4001, yf, NULL, NULL, NULL);
    CHECK_REL(yc[1], yf[4000], 1e-10, "response independent of the sampling (2 vs 4001 times)");

    /* A single point is a zero-width load: no response. */
    double t1[] = {2e-6}, f1[] = {5.0}, y1[2], tq1[] = {1e-6, 5e-6};
    wt_waves_history one = {1, t1, f1};
    CHECK_STATUS(wt__osc_response(&one, 1e5, 0, tq1, 2, y1, NULL, NULL, NULL), WT_OK, "single-point history");
    CHECK(y1[0] == 0 && y1[1] == 0, "single point gives no response");

    CHECK_STATUS(wt__osc_response(&trap, -1.0, 0.0, ts, 7, y, NULL, NULL, NULL), WT_EINVAL, "negative omega refused");
    CHECK_STATUS(wt__osc_response(&trap, 1.0, -0.1, ts, 7, y, NULL, NULL, NULL), WT_EINVAL, "negative zeta refused");
    CHECK_STATUS(wt__osc_response(&trap, 1.0, INFINITY, ts, 7, y, NULL, NULL, NULL), WT_EINVAL, "infinite zeta refused");
    double back[] = {2e-6, 1e-6};
    CHECK_STATUS(wt__osc_response(&trap, 1.0, 0.0, back, 2, y, NULL, NULL, NULL), WT_EINVAL, "decreasing times refused");
}

/* First-order lag z' = lambda z + q: closed forms and sampling independence. */
static void test_lag(void)
{
    /* step q = 1 from t0: z = (e^(lambda (t - t0)) - 1) / lambda; ramp q = t: (e^(l t) - 1 - l t) / l^2 */
    double ts1[] = {0.0, 100e-6}, fs1[] = {1.0, 1.0}, fr[] = {0.0, 100e-6};
    wt_waves_history step = {2, ts1, fs1}, ramp = {2, ts1, fr};
    double lams[] = {-1e6, -5e4, -3e2, 0.0, 2e3};
    for (int i = 0; i < 5; i++) {
        double l = lams[i], t[3] = {1e-6, 20e-6, 73e-6}, z[3], zr[3];
        CHECK_STATUS(wt__lag_response(&step, l, t, 3, z), WT_OK, "lag response (lambda %.3g)", l);
        wt__lag_response(&ramp, l, t, 3, zr);
        int ok = 1;
        for (int k = 0; k < 3; k++) {
            double x = l * t[k];
            double want = l != 0 ? expm1(x) / l : t[k];
            double wr = fabs(x) > 1e-3 ? (expm1(x) - x) / (l * l) : t[k] * t[k] / 2 * (1 + x / 3 + x * x / 12);
            ok &= fabs(z[k] - want) <= 1e-12 * fabs(want) && fabs(zr[k] - wr) <= 1e-11 * fabs(wr);
        }
        CHECK(ok, "lag: step and ramp responses equal the closed forms (lambda %.3g)", l);
    }
    double t2[2] = {0, 37e-6}, tf[4001], z2[2], zf[4001];
    for (int k = 0; k <= 4000; k++) tf[k] = 37e-6 * k / 4000.0;
    wt__lag_response(&trap, -2e5, t2, 2, z2);
    wt__lag_response(&trap, -2e5, tf, 4001, zf);
    CHECK_REL(z2[1], zf[4000], 1e-11, "lag response independent of the sampling");
    CHECK_STATUS(wt__lag_response(&trap, NAN, t2, 2, z2), WT_EINVAL, "lag: non-finite lambda refused");
    double back[] = {2e-6, 1e-6};
    CHECK_STATUS(wt__lag_response(&trap, -1.0, back, 2, z2), WT_EINVAL, "lag: decreasing times refused");
}

int main(void)
{
    test_lag();
    gsl_set_error_handler_off();
    test_eval();
    test_integrals();
    test_step();
    test_response();
    return check_done();
}
