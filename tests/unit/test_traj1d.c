/* test_traj1d.c - 1-DOF layered penetration against hand-composed closed forms and ODE. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>

#include "check.h"
#include "retard.h"
#include "traj1d.h"

typedef struct two_layers {
    wt_retard a, b;
    double L;
} two_layers;

static int rhs(double t, const double y[], double dy[], void *p)
{
    const two_layers *tl = p;
    (void)t;
    double v = y[1] > 0 ? y[1] : 0;
    const wt_retard *r = y[0] < tl->L ? &tl->a : &tl->b;
    dy[0] = v;
    dy[1] = v > 0 ? -wt__retard_accel(r, v) : 0;
    return GSL_SUCCESS;
}

int main(void)
{
    gsl_set_error_handler_off();
    wt_traj1d_layer L[3] = {{{1.5e5, 630, 1.9}, 0.05}, {{3.0e4, 200, 1.8}, INFINITY}, {{0, 0, 0}, 1}};
    wt_traj1d t;
    wt_error err = {0};
    CHECK(wt__traj1d_solve(L, 2, 350.0, 0.1, 400, &t, &err) == WT_OK, "two-layer solve");
    double v1;
    wt__retard_speed_at_depth(&L[0].coef, 350.0, 0.05, &v1);
    CHECK_REL(t.cross[0].v_out, v1, 1e-12, "exit speed of the first layer");
    CHECK_REL(t.depth, 0.05 + wt__retard_depth(&L[1].coef, v1), 1e-12, "depth = L + delta_2(v_1)");
    CHECK_REL(t.time, wt__retard_time_between(&L[0].coef, v1, 350) + wt__retard_time_to_stop(&L[1].coef, v1), 1e-12,
              "time of flight");
    CHECK(t.outcome == WT_OUTCOME_STOPPED && t.exit_velocity == 0 && t.n_cross == 2, "stopped in layer 2");
    /* Every sample against an ODE integration across the interface. */
    two_layers tl = {L[0].coef, L[1].coef, 0.05};
    gsl_odeiv2_system sys = {rhs, NULL, 2, &tl};
    gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-10, 1e-12, 1e-12);
    double y[2] = {0, 350.0}, tt = 0, worst_x = 0, worst_v = 0;
    for (size_t j = 1; j + 1 < t.n; j++) {
        gsl_odeiv2_driver_apply(d, &tt, t.t[j], y);
        worst_x = fmax(worst_x, fabs(y[0] - t.x[j]));
        worst_v = fmax(worst_v, fabs(y[1] - t.v[j]));
    }
    gsl_odeiv2_driver_free(d);
    CHECK(worst_x < 1e-7 * t.depth, "samples: distance = ODE (worst %.3g m)", worst_x);
    CHECK(worst_v < 1e-6 * 350.0, "samples: speed = ODE (worst %.3g m/s)", worst_v);
    int mono = 1;
    for (size_t j = 1; j < t.n; j++) mono &= t.x[j] >= t.x[j - 1] && t.v[j] <= t.v[j - 1] + 1e-12;
    CHECK(mono, "depth rises and speed falls monotonically");
    CHECK(t.x[t.n - 1] == t.depth && t.v[t.n - 1] == 0, "last sample at rest at the full depth");
    wt__traj1d_clear(&t);

    /* Perforation of a finite stack. */
    wt_traj1d_layer thin[2] = {{{1.5e5, 630, 1.9}, 0.02}, {{1.5e5, 630, 1.9}, 0.03}};
    CHECK(wt__traj1d_solve(thin, 2, 350.0, 0.1, 10, &t, &err) == WT_OK, "perforation solve");
    double ve;
    wt__retard_speed_at_depth(&thin[0].coef, 350.0, 0.05, &ve);
    CHECK(t.outcome == WT_OUTCOME_PERFORATED, "perforated");
    CHECK_REL(t.exit_velocity, ve, 1e-10, "exit velocity = one 5 cm layer");
    CHECK_REL(t.depth, 0.05, 1e-15, "depth = stack thickness");
    wt__traj1d_clear(&t);

    /* A fluid (alpha = 0) ends at the stop speed. */
    wt_traj1d_layer fl[1] = {{{0, 50, 1.9}, INFINITY}};
    CHECK(wt__traj1d_solve(fl, 1, 300.0, 1.0, 20, &t, &err) == WT_OK, "fluid solve");
    CHECK_REL(t.depth, wt__retard_depth(&fl[0].coef, 300) - wt__retard_depth(&fl[0].coef, 1.0), 1e-12,
              "fluid: distance to the stop speed");
    CHECK_REL(t.v[t.n - 1], 1.0, 1e-12, "fluid: last sample at the stop speed");
    wt__traj1d_clear(&t);

    CHECK(wt__traj1d_solve(L, 0, 300, 0.1, 10, &t, &err) == WT_EINVAL, "no layers rejected");
    wt__traj1d_clear(&t);
    wt_error_clear(&err);
    CHECK(wt__traj1d_solve(L, 1, -3, 0.1, 10, &t, &err) == WT_EINVAL, "negative speed rejected");
    wt__traj1d_clear(&t);
    return check_done();
}
