/* calib.h - fitting the retardation law to penetration data (seed Eq. 1-1, 1-2, 1-27).
 *
 * Given measured depths delta_i at impact speeds v_i, finds alpha, beta, gamma >= 0 (per unit
 * mass of a reference projectile) minimising sum_i (delta(v_i; g_i alpha, g_i beta, g_i gamma)
 * - delta_i)^2, where g_i = (m_r/m_i)(D_i/D_r)^2 scales the reference to the projectile of
 * point i (1 for data of the reference projectile itself). Nonlinear least squares with GSL's
 * trust-region solver; the covariance is s^2 (J^T J)^-1 with s^2 the residual variance.
 */
#ifndef WT_CALIB_H
#define WT_CALIB_H

#include <stddef.h>

#include <wt/calibration.h>

#include <wt/base.h>
#include "retard.h"

typedef struct wt_calib_result {
    wt_retard coef;
    double cov[3][3];      /* covariance of (alpha, beta, gamma), SI */
    double rms_residual;   /* m */
    size_t n_points;
    int at_bound[3];       /* coefficient held at zero by the positivity bound */
    int iterations;
    wt_retard_expansion implied; /* Eq. (1-2) coefficients implied by coef */
    /* Eq. (1-2) fitted directly to the data (linear least squares), as a diagnostic:
     * low_fit on the points below the median speed, high_fit on those above (NaN when fewer
     * than three points). */
    double low_fit[3], high_fit[3];
} wt_calib_result;

/* v, depth: n >= 4 points (m/s, m); geo may be NULL (all 1). residual (may be NULL) receives
 * model - data per point. Errors: WT_EINVAL (bad data), WT_ENOCONV. */
wt_status wt__calib_fit(const double *v, const double *depth, const double *geo, size_t n, wt_calib_result *out,
                       double *residual, wt_error *err);

/* The fit of a table of experiments, wt_calib_table: include/wt/calibration.h. */

#endif
