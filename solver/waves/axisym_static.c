/* axisym_static.c - static solution of the finite hollow cylinder under a ring load on its inner
 * surface (seed appendix E, Eq. A3-A10; appendix K, appendix A).
 *
 * The load is expanded in sin(k_m z), k_m = m pi / l (Eq. A9: f_m = 2 (cos k z1 - cos k z2) /
 * (k l) for a unit load on z1 <= z <= z2); for each m the radial solution (A5) is fixed by the
 * four surface conditions (A7) through a 4x4 system (A8) solved by LU with partial pivoting (a
 * fixed outer surface replaces the outer tractions by u = w = 0). The
 * modified Bessel functions are exponentially scaled (see axisym_basis.c), so that wave numbers
 * up to thousands of half waves stay representable. Problem 2 (axial traction, Eq. A10) uses the
 * same radial functions with w_bar -> -w_bar.
 */
#include "axisym_impl.h"

#include <gsl/gsl_linalg.h>
#include <math.h>

wt_status wt__axisym_static_coef(const wt_axisym_geom *g, double kz, wt_axisym_problem pb, double coef[4])
{
    wt_axisym_lame L;
    wt_status st = wt__axisym_lame_of(g, &L, NULL);
    if (st != WT_OK) return st;
    if (!(kz > 0) || !isfinite(kz) || (pb != WT_AXISYM_RADIAL && pb != WT_AXISYM_AXIAL)) return WT_EINVAL;
    double m[4][4];
    wt__axi_static_matrix(g, &L, kz, m);
    /* rows: sigma_rr(ri), tau_rz(ri), sigma_rr(ro), tau_rz(ro), each divided by mu (the outer
     * ones u_bar, w_bar for a fixed surface, zero as well). Problem 1: a
     * unit pressure, sigma_rr = -1 sin kz. Problem 2: a unit +z traction, tau_rz = -1 sin kz =
     * -tau_bar sin kz, so tau_bar = +1. */
    double b[4] = {0, 0, 0, 0};
    if (pb == WT_AXISYM_RADIAL)
        b[0] = -1.0 / L.mu;
    else
        b[1] = 1.0 / L.mu;
    gsl_matrix_view A = gsl_matrix_view_array(&m[0][0], 4, 4);
    gsl_vector_view B = gsl_vector_view_array(b, 4);
    gsl_vector_view X = gsl_vector_view_array(coef, 4);
    size_t pd[4];
    gsl_permutation perm = {4, pd};
    int signum;
    if (gsl_linalg_LU_decomp(&A.matrix, &perm, &signum) != 0) return WT_ESOLVER;
    if (gsl_linalg_LU_solve(&A.matrix, &perm, &B.vector, &X.vector) != 0) return WT_ESOLVER;
    for (int i = 0; i < 4; i++)
        if (!isfinite(coef[i])) return WT_ESOLVER;
    return WT_OK;
}

void wt__axisym_static_radial(const wt_axisym_geom *g, double kz, const double coef[4], double r, double out[6])
{
    wt_axisym_lame L;
    if (wt__axisym_lame_of(g, &L, NULL) != WT_OK) {
        for (int i = 0; i < 6; i++) out[i] = NAN;
        return;
    }
    axi_col c[4];
    wt__axi_static_cols(g, &L, kz, r, c);
    wt__axi_combine(&L, kz, r, c, coef, out);
}

wt_status wt__axisym_static_field(const wt_axisym_geom *g, wt_axisym_problem pb, double z1, double z2,
                                 int n_terms, double r, double z, double out[6])
{
    for (int i = 0; i < 6; i++) out[i] = 0;
    if (n_terms < 1 || !(z2 > z1) || !(r >= g->r_inner && r <= g->r_outer)) return WT_EINVAL;
    for (int m = 1; m <= n_terms; m++) {
        double k = m * M_PI / g->length, coef[4], f[6];
        wt_status st = wt__axisym_static_coef(g, k, pb, coef);
        if (st != WT_OK) return st;
        wt__axisym_static_radial(g, k, coef, r, f);
        double fm = 2 * (cos(k * z1) - cos(k * z2)) / (k * g->length);
        double s = sin(k * z), c = cos(k * z);
        if (pb == WT_AXISYM_RADIAL) {
            out[0] += fm * f[0] * s;
            out[1] += fm * f[1] * c;
            out[2] += fm * f[2] * s;
            out[3] += fm * f[3] * s;
            out[4] += fm * f[4] * s;
            out[5] += fm * f[5] * c;
        } else {
            out[0] += fm * f[0] * c;
            out[1] -= fm * f[1] * s;
            out[2] += fm * f[2] * c;
            out[3] += fm * f[3] * c;
            out[4] += fm * f[4] * c;
            out[5] -= fm * f[5] * s;
        }
    }
    return WT_OK;
}

double wt__axisym_lame_srr(const wt_axisym_geom *g, double u0, int generalized)
{
    wt_axisym_lame L;
    if (wt__axisym_lame_of(g, &L, NULL) != WT_OK) return NAN;
    const double la = L.lambda, mu = L.mu, ri = g->r_inner, ro = g->r_outer;
    /* u = A r + B / r. Plane strain (C8): sigma_rr = 2 (la + mu) A - 2 mu B / r^2. Zero axial
     * force: eps_zz = -2 la A / (la + 2 mu) makes sigma_zz = 0 everywhere, and sigma_rr =
     * 2 mu (3 la + 2 mu) / (la + 2 mu) A - 2 mu B / r^2. */
    if (g->outer_fixed) generalized = 0; /* w(ro) = 0: no uniform axial strain */
    double cA = generalized ? 2 * mu * (3 * la + 2 * mu) / (la + 2 * mu) : 2 * (la + mu);
    /* sigma_rr(ro) = 0, or u(ro) = 0 for a fixed outer surface */
    double BoverA = g->outer_fixed ? -ro * ro : cA * ro * ro / (2 * mu);
    double A = u0 / (ri + BoverA / ri);
    return cA * A - 2 * mu * BoverA * A / (ri * ri);
}
