/* dopri5.c - the Dormand-Prince 5(4) embedded Runge-Kutta pair (Dormand & Prince 1980; the
 * coefficients of Hairer, Norsett & Wanner, Solving ODEs I, table 5.2) as a GSL odeiv2 stepper
 * type, so that it runs under GSL's evolve and step-size control like the library's own.
 *
 * Seven stages, the seventh at the step's end on the new state (first same as last): with the
 * previous step's end derivative passed in as dydt_in and the new one handed out as dydt_out, a
 * step costs six right-hand sides, as GSL's RKF45 does, with smaller error constants. The
 * solution carried is the fifth-order one; yerr is its difference from the embedded fourth order.
 */
#include "dopri5.h"

#include <gsl/gsl_errno.h>
#include <stdlib.h>
#include <string.h>

typedef struct dopri5_state {
    double *k[7]; /* stage derivatives */
    double *ytmp, *ynew;
} dopri5_state;

static void *dopri5_alloc(size_t dim)
{
    dopri5_state *s = calloc(1, sizeof *s);
    double *mem = s ? malloc(9 * (dim ? dim : 1) * sizeof *mem) : NULL;
    if (!mem) {
        free(s);
        GSL_ERROR_NULL("failed to allocate the dopri5 state", GSL_ENOMEM);
    }
    for (int i = 0; i < 7; i++) s->k[i] = mem + (size_t)i * dim;
    s->ytmp = mem + 7 * dim;
    s->ynew = mem + 8 * dim;
    return s;
}

static const double C2 = 1.0 / 5, C3 = 3.0 / 10, C4 = 4.0 / 5, C5 = 8.0 / 9;
static const double A21 = 1.0 / 5;
static const double A31 = 3.0 / 40, A32 = 9.0 / 40;
static const double A41 = 44.0 / 45, A42 = -56.0 / 15, A43 = 32.0 / 9;
static const double A51 = 19372.0 / 6561, A52 = -25360.0 / 2187, A53 = 64448.0 / 6561, A54 = -212.0 / 729;
static const double A61 = 9017.0 / 3168, A62 = -355.0 / 33, A63 = 46732.0 / 5247, A64 = 49.0 / 176,
                    A65 = -5103.0 / 18656;
static const double B1 = 35.0 / 384, B3 = 500.0 / 1113, B4 = 125.0 / 192, B5 = -2187.0 / 6784, B6 = 11.0 / 84;
/* fifth minus fourth order weights */
static const double E1 = 71.0 / 57600, E3 = -71.0 / 16695, E4 = 71.0 / 1920, E5 = -17253.0 / 339200,
                    E6 = 22.0 / 525, E7 = -1.0 / 40;

static int dopri5_apply(void *vstate, size_t dim, double t, double h, double y[], double yerr[], const double dydt_in[],
                        double dydt_out[], const gsl_odeiv2_system *sys)
{
    dopri5_state *s = vstate;
    double **k = s->k, *yt = s->ytmp, *yn = s->ynew;
    int st;
    if (dydt_in) {
        memcpy(k[0], dydt_in, dim * sizeof *y);
    } else if ((st = GSL_ODEIV_FN_EVAL(sys, t, y, k[0])) != GSL_SUCCESS) {
        return st;
    }
    for (size_t i = 0; i < dim; i++) yt[i] = y[i] + h * A21 * k[0][i];
    if ((st = GSL_ODEIV_FN_EVAL(sys, t + C2 * h, yt, k[1])) != GSL_SUCCESS) return st;
    for (size_t i = 0; i < dim; i++) yt[i] = y[i] + h * (A31 * k[0][i] + A32 * k[1][i]);
    if ((st = GSL_ODEIV_FN_EVAL(sys, t + C3 * h, yt, k[2])) != GSL_SUCCESS) return st;
    for (size_t i = 0; i < dim; i++) yt[i] = y[i] + h * (A41 * k[0][i] + A42 * k[1][i] + A43 * k[2][i]);
    if ((st = GSL_ODEIV_FN_EVAL(sys, t + C4 * h, yt, k[3])) != GSL_SUCCESS) return st;
    for (size_t i = 0; i < dim; i++)
        yt[i] = y[i] + h * (A51 * k[0][i] + A52 * k[1][i] + A53 * k[2][i] + A54 * k[3][i]);
    if ((st = GSL_ODEIV_FN_EVAL(sys, t + C5 * h, yt, k[4])) != GSL_SUCCESS) return st;
    for (size_t i = 0; i < dim; i++)
        yt[i] = y[i] + h * (A61 * k[0][i] + A62 * k[1][i] + A63 * k[2][i] + A64 * k[3][i] + A65 * k[4][i]);
    if ((st = GSL_ODEIV_FN_EVAL(sys, t + h, yt, k[5])) != GSL_SUCCESS) return st;
    for (size_t i = 0; i < dim; i++)
        yn[i] = y[i] + h * (B1 * k[0][i] + B3 * k[2][i] + B4 * k[3][i] + B5 * k[4][i] + B6 * k[5][i]);
    if ((st = GSL_ODEIV_FN_EVAL(sys, t + h, yn, k[6])) != GSL_SUCCESS) return st;
    for (size_t i = 0; i < dim; i++)
        yerr[i] = h * (E1 * k[0][i] + E3 * k[2][i] + E4 * k[3][i] + E5 * k[4][i] + E6 * k[5][i] + E7 * k[6][i]);
    memcpy(y, yn, dim * sizeof *y);
    if (dydt_out) memcpy(dydt_out, k[6], dim * sizeof *y);
    return GSL_SUCCESS;
}

static int dopri5_set_driver(void *vstate, const gsl_odeiv2_driver *d)
{
    (void)vstate;
    (void)d;
    return GSL_SUCCESS;
}

static int dopri5_reset(void *vstate, size_t dim)
{
    (void)vstate;
    (void)dim;
    return GSL_SUCCESS;
}

static unsigned int dopri5_order(void *vstate)
{
    (void)vstate;
    return 5;
}

static void dopri5_free(void *vstate)
{
    dopri5_state *s = vstate;
    if (!s) return;
    free(s->k[0]);
    free(s);
}

static const gsl_odeiv2_step_type dopri5_type = {"dopri5", 1, 1, dopri5_alloc, dopri5_apply, dopri5_set_driver,
                                                 dopri5_reset, dopri5_order, dopri5_free};

const gsl_odeiv2_step_type *wt__step_dopri5(void) { return &dopri5_type; }
