/* test_dopri5.c - the Dormand-Prince 5(4) stepper of the 6-DOF engine: fifth order in fixed
 * steps, its error estimate of fourth order, the first-same-as-last derivative, and under GSL's
 * evolve and control the tolerance met on a known solution. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>

#include "check.h"
#include "dopri5.h"

/* y'' = -y with y(0) = 0, y'(0) = 1, plus z' = t^4 (z = t^5 / 5: exact for order >= 4 only up
 * to the fifth-order term). */
static int rhs(double t, const double y[], double dy[], void *p)
{
    (void)p;
    dy[0] = y[1];
    dy[1] = -y[0];
    dy[2] = t * t * t * t;
    return GSL_SUCCESS;
}

/* Global error at t = 1 of n fixed steps; *est the largest |yerr| of a step. */
static double fixed_steps(int n, double *est)
{
    gsl_odeiv2_system sys = {rhs, NULL, 3, NULL};
    gsl_odeiv2_step *s = gsl_odeiv2_step_alloc(wt__step_dopri5(), 3);
    double y[3] = {0, 1, 0}, yerr[3], din[3], dout[3], h = 1.0 / n, t = 0;
    *est = 0;
    rhs(0, y, din, NULL);
    for (int k = 0; k < n; k++, t += h) {
        gsl_odeiv2_step_apply(s, t, h, y, yerr, din, dout, &sys);
        for (int i = 0; i < 2; i++) *est = fmax(*est, fabs(yerr[i]));
        double f[3];
        rhs(t + h, y, f, NULL);
        for (int i = 0; i < 3; i++) {
            if (f[i] != dout[i]) *est = NAN; /* dydt_out must be the derivative at the new state */
            din[i] = dout[i];
        }
    }
    gsl_odeiv2_step_free(s);
    return fmax(fabs(y[0] - sin(1.0)), fabs(y[1] - cos(1.0)));
}

int main(void)
{
    gsl_set_error_handler_off();
    double e1, e2, e3, s1, s2, s3;
    e1 = fixed_steps(10, &s1);
    e2 = fixed_steps(20, &s2);
    e3 = fixed_steps(40, &s3);
    CHECK(isfinite(s1) && isfinite(s2) && isfinite(s3), "dydt_out is the derivative at the step's end");
    double p1 = log2(e1 / e2), p2 = log2(e2 / e3);
    CHECK(fabs(p1 - 5) < 0.3 && fabs(p2 - 5) < 0.3, "fifth order in fixed steps (observed %.2f, %.2f)", p1, p2);
    double q = log2(s2 / s3);
    CHECK(fabs(q - 5) < 0.4, "local error estimate of order h^5 (observed %.2f)", q);
    CHECK(e3 < 1e-9, "40 steps on [0, 1]: error %.2g", e3);
    /* under GSL's evolve and scaled control */
    double tols[] = {1e-6, 1e-8, 1e-10};
    long prev_steps = 0;
    for (int k = 0; k < 3; k++) {
        gsl_odeiv2_system sys = {rhs, NULL, 3, NULL};
        gsl_odeiv2_step *s = gsl_odeiv2_step_alloc(wt__step_dopri5(), 3);
        gsl_odeiv2_control *c = gsl_odeiv2_control_y_new(tols[k], tols[k]);
        gsl_odeiv2_evolve *ev = gsl_odeiv2_evolve_alloc(3);
        double t = 0, h = 1e-3, y[3] = {0, 1, 0};
        while (t < 10) {
            if (gsl_odeiv2_evolve_apply(ev, c, s, &sys, &t, 10, &h, y) != GSL_SUCCESS) break;
        }
        double err = fmax(fabs(y[0] - sin(10.0)), fabs(y[1] - cos(10.0)));
        CHECK(t == 10 && err < 30 * tols[k], "rtol %.0e: error %.2g over 10 s (%lu steps)", tols[k], err,
              (unsigned long)ev->count);
        CHECK_REL(y[2], 2e4, 10 * tols[k], "rtol %.0e: the quadrature of t^4", tols[k]);
        CHECK((long)ev->count > prev_steps, "more steps at a tighter tolerance");
        prev_steps = (long)ev->count;
        gsl_odeiv2_evolve_free(ev);
        gsl_odeiv2_control_free(c);
        gsl_odeiv2_step_free(s);
    }
    return check_done();
}
