/* dopri5.h - the Dormand-Prince 5(4) Runge-Kutta pair as a GSL odeiv2 stepper type (dopri5.c). */
#ifndef WT_DOPRI5_H
#define WT_DOPRI5_H

#include <gsl/gsl_odeiv2.h>

/* The stepper type, for gsl_odeiv2_step_alloc: order 5, uses dydt_in, gives the exact dydt_out
 * (its last stage), six right-hand sides per step when both are passed. */
const gsl_odeiv2_step_type *wt__step_dopri5(void);

#endif
