/* retard.c - the retardation law and its closed-form kinematics (see retard.h).
 *
 * With R(u) = alpha + beta u + gamma u^2 and Delta = beta^2 - 4 alpha gamma:
 *   T(v) = integral_0^v du/R = (2/s) atan(v s / (2 alpha + beta v)),  s = sqrt(-Delta) (Delta < 0)
 *        = (2/q) atanh(v q / (2 alpha + beta v)),                    q = sqrt(Delta)  (Delta > 0)
 *        = 2 v / (2 alpha + beta v)                                               (Delta = 0)
 * (one expression with g(T) = tan(sT/2)/s, tanh(qT/2)/q or T/2, whose inverse is
 *  v = 2 alpha g / (1 - beta g)), and the depth of Eq. (1-1)
 *   delta(v) = integral_0^v u du/R = ln(R(v)/alpha)/(2 gamma) - beta T(v)/(2 gamma).
 * Where that difference cancels (small v, small gamma) delta falls back to Gauss-Kronrod
 * quadrature of u/R(u), which is smooth on [0, v].
 */
#include "retard.h"

#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <wt/units.h>

/* Seed Eq. (1-28): alpha = 4.049e4, beta = 52.47, gamma = 0.048 per unit mass with v in ft/s
 * and depth in inches ((ft/s)^2/in, (ft/s)/in, 1/in); Table 1 prints beta = 52.427. The
 * reference projectile of Table 1: D_r = 0.25 in, rho_pr = 8.0 g/cc, m_r = pi/6 D_r^3 rho_pr. */
#define SEED_ALPHA (4.049e4 * WT_FOOT * WT_FOOT / WT_INCH)
#define SEED_BETA (52.47 * WT_FOOT / WT_INCH)
#define SEED_GAMMA (0.048 / WT_INCH)
#define SEED_DR (0.25 * WT_INCH)
#define SEED_RHO 8000.0

static const wt_retard_ref builtin_refs[] = {
    {
        .name = WT_RETARD_DEFAULT_REF,
        .coef = {SEED_ALPHA, SEED_BETA, SEED_GAMMA},
        .diameter = SEED_DR,
        .projectile_density = SEED_RHO,
        .mass = M_PI / 6.0 * SEED_DR * SEED_DR * SEED_DR * SEED_RHO,
        .target = "gelatin-20",
        .source = "seed section 1.3 Eq. (1-28) (alpha = 4.049e4, beta = 52.47, gamma = 0.048; "
                  "Table 1 prints beta = 52.427) with the reference projectile of Table 1 "
                  "(0.25 in steel sphere, 8.0 g/cc, m_r = 1.073 g) in 20% gelatin",
        /* the 0.25 in sphere shots of seed Table 7 (shared/data/gelatin20-spheres-wedge.csv) */
        .v_lo = 185.0 * WT_FOOT,
        .v_hi = 1750.0 * WT_FOOT,
    },
};

static const char *const builtin_ref_names[] = {WT_RETARD_DEFAULT_REF, NULL};

const wt_retard_ref *wt_retard_ref_find(const char *name)
{
    for (size_t i = 0; i < sizeof builtin_refs / sizeof builtin_refs[0]; i++)
        if (strcmp(builtin_refs[i].name, name) == 0) return &builtin_refs[i];
    return NULL;
}

const char *const *wt_retard_ref_names(void) { return builtin_ref_names; }

double wt__retard_accel(const wt_retard *r, double v) { return r->alpha + v * (r->beta + v * r->gamma); }

/* g(T) of the header comment, for the time T measured from rest. */
static double g_of_time(const wt_retard *r, double T)
{
    double disc = r->beta * r->beta - 4.0 * r->alpha * r->gamma;
    double h = 0.5 * T;
    if (disc < 0) {
        double s = sqrt(-disc);
        return tan(s * h) / s;
    }
    if (disc > 0) {
        double q = sqrt(disc);
        return tanh(q * h) / q;
    }
    return h;
}

double wt__retard_time_to_stop(const wt_retard *r, double v)
{
    if (v <= 0) return 0.0;
    if (!(r->alpha > 0)) return INFINITY;
    double disc = r->beta * r->beta - 4.0 * r->alpha * r->gamma;
    double w = v / (2.0 * r->alpha + r->beta * v);
    if (disc < 0) {
        double s = sqrt(-disc);
        return 2.0 / s * atan(w * s);
    }
    if (disc > 0) {
        double q = sqrt(disc);
        return 2.0 / q * atanh(w * q);
    }
    return 2.0 * w;
}

double wt__retard_time_between(const wt_retard *r, double v_lo, double v_hi)
{
    if (v_hi <= v_lo) return 0.0;
    if (r->alpha > 0) return wt__retard_time_to_stop(r, v_hi) - wt__retard_time_to_stop(r, v_lo);
    if (!(v_lo > 0)) return INFINITY;
    if (r->beta > 0) /* integral du / (u (beta + gamma u)) */
        return (log(v_hi / v_lo) - log1p(r->gamma * (v_hi - v_lo) / (r->beta + r->gamma * v_lo))) / r->beta;
    if (r->gamma > 0) return (1.0 / v_lo - 1.0 / v_hi) / r->gamma;
    return INFINITY;
}

static double depth_integrand(double u, void *p)
{
    const wt_retard *r = p;
    return u / wt__retard_accel(r, u);
}

static double depth_by_quadrature(const wt_retard *r, double v)
{
    gsl_function f = {depth_integrand, (void *)r};
    double res, err;
    size_t neval;
    gsl_integration_qng(&f, 0.0, v, 0.0, 1e-13, &res, &err, &neval);
    return res;
}

double wt__retard_depth(const wt_retard *r, double v)
{
    if (v <= 0) return 0.0;
    double a = r->alpha, b = r->beta, c = r->gamma;
    if (!(a > 0)) {
        if (b > 0) return c > 0 ? log1p(c * v / b) / c : v / b;
        return INFINITY;
    }
    if (!(c > 0)) {
        if (!(b > 0)) return 0.5 * v * v / a;
        double x = b * v / a;
        if (x < 1e-3) /* v/b - (a/b^2) ln(1 + x), expanded */
            return v * v / a * (0.5 - x / 3.0 + x * x / 4.0 - x * x * x / 5.0);
        return v / b - a / (b * b) * log1p(x);
    }
    double t1 = log1p(v * (b + c * v) / a) / (2.0 * c);
    double t2 = b * wt__retard_time_to_stop(r, v) / (2.0 * c);
    double d = t1 - t2;
    if (!(d > 1e-4 * t1)) return depth_by_quadrature(r, v); /* more than 4 digits cancel */
    return d;
}

wt_status wt__retard_depth_inverse(const wt_retard *r, double d, double *v)
{
    if (!(d >= 0) || !isfinite(d)) return WT_ERANGE;
    if (d == 0) {
        *v = 0;
        return WT_OK;
    }
    /* Bracket: delta is increasing; start from the static-resistance estimate. */
    double lo = 0, hi = r->alpha > 0 ? sqrt(2.0 * r->alpha * d) : 1.0;
    if (!(hi > 0)) hi = 1.0;
    int n = 0;
    while (wt__retard_depth(r, hi) < d) {
        lo = hi;
        hi *= 2.0;
        if (++n > 200 || !isfinite(hi)) return WT_ERANGE;
    }
    /* Safeguarded Newton on f(v) = delta(v) - d, f'(v) = v / R(v). */
    double x = 0.5 * (lo + hi);
    for (int it = 0; it < 100; it++) {
        double f = wt__retard_depth(r, x) - d;
        if (f > 0)
            hi = x;
        else
            lo = x;
        double fp = x / wt__retard_accel(r, x);
        double xn = fp > 0 ? x - f / fp : 0.5 * (lo + hi);
        if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
        if (fabs(xn - x) <= 1e-14 * xn || hi - lo <= 1e-15 * hi) {
            *v = xn;
            return WT_OK;
        }
        x = xn;
    }
    return WT_ENOCONV;
}

wt_status wt__retard_speed_at_depth(const wt_retard *r, double v0, double x, double *v)
{
    double rest = wt__retard_depth(r, v0) - x;
    if (!(rest > 0)) {
        *v = 0;
        return WT_OK;
    }
    return wt__retard_depth_inverse(r, rest, v);
}

wt_status wt__retard_speed_at_time(const wt_retard *r, double v0, double t, double *v)
{
    if (t <= 0) {
        *v = v0;
        return WT_OK;
    }
    if (r->alpha > 0) {
        double rest = wt__retard_time_to_stop(r, v0) - t;
        if (!(rest > 0)) {
            *v = 0;
            return WT_OK;
        }
        double g = g_of_time(r, rest);
        *v = 2.0 * r->alpha * g / (1.0 - r->beta * g);
        return WT_OK;
    }
    /* alpha = 0: dv/dt = -(beta v + gamma v^2). */
    if (r->beta > 0) {
        double e = exp(-r->beta * t);
        *v = r->beta * v0 * e / (r->beta + r->gamma * v0 * (1.0 - e));
        return WT_OK;
    }
    if (r->gamma > 0) {
        *v = v0 / (1.0 + r->gamma * v0 * t);
        return WT_OK;
    }
    *v = v0;
    return WT_OK;
}

void wt__retard_motion_init(const wt_retard *r, double v0, wt_retard_motion *m)
{
    m->v0 = v0;
    m->depth0 = wt__retard_depth(r, v0);
    m->time0 = wt__retard_time_to_stop(r, v0);
}

/* delta(v) when its time to stop T(v) is already known (alpha, gamma > 0: the form of
 * wt__retard_depth without its arctangent). */
static double depth_given_time(const wt_retard *r, double v, double T)
{
    double a = r->alpha, b = r->beta, c = r->gamma;
    if (!(a > 0 && c > 0) || v <= 0) return wt__retard_depth(r, v);
    double t1 = log1p(v * (b + c * v) / a) / (2.0 * c);
    double d = t1 - b * T / (2.0 * c);
    if (!(d > 1e-4 * t1)) return depth_by_quadrature(r, v); /* more than 4 digits cancel */
    return d;
}

void wt__retard_motion_at(const wt_retard *r, const wt_retard_motion *m, double t, double *v, double *x)
{
    if (!(r->alpha > 0) || t <= 0) {
        wt__retard_speed_at_time(r, m->v0, t, v);
        *x = m->depth0 - wt__retard_depth(r, *v);
        return;
    }
    double rest = m->time0 - t;
    if (!(rest > 0)) {
        *v = 0;
        *x = m->depth0;
        return;
    }
    double g = g_of_time(r, rest);
    *v = 2.0 * r->alpha * g / (1.0 - r->beta * g);
    *x = m->depth0 - depth_given_time(r, *v, rest);
}

static double ratio(double num, double den) { return den > 0 && isfinite(num) ? num / den : NAN; }

wt_status wt__retard_scale(const wt_retard_ref *ref, const wt_material *ref_target, double m, double D,
                          const wt_material *tgt, wt_beta_scaling bs, wt_retard *out, wt_error *err)
{
    if (!(m > 0) || !(D > 0)) return wt_error_set(err, WT_ERANGE, "", "projectile mass and diameter must be positive");
    double geo = ref->mass / m * (D / ref->diameter) * (D / ref->diameter);
    double e_ratio = tgt->fluid ? 0.0 : ratio(tgt->prop[WT_MP_E], ref_target->prop[WT_MP_E]);
    double b_ratio = bs == WT_BETA_BY_VISCOSITY
                         ? ratio(tgt->prop[WT_MP_VISCOSITY], ref_target->prop[WT_MP_VISCOSITY])
                         : (tgt->fluid ? 0.0 : ratio(tgt->prop[WT_MP_SHEAR_MODULUS], ref_target->prop[WT_MP_SHEAR_MODULUS]));
    double g_ratio = ratio(tgt->prop[WT_MP_DENSITY], ref_target->prop[WT_MP_DENSITY]);
    if (!isfinite(e_ratio))
        return wt_error_set(err, WT_EINVAL, "", "material '%s' has no Young's modulus to scale alpha with", tgt->name);
    if (!isfinite(b_ratio))
        return wt_error_set(err, WT_EINVAL, "", "material '%s' has no %s to scale beta with", tgt->name,
                            bs == WT_BETA_BY_VISCOSITY ? "viscosity" : "shear modulus");
    if (!isfinite(g_ratio))
        return wt_error_set(err, WT_EINVAL, "", "material '%s' has no density to scale gamma with", tgt->name);
    out->alpha = ref->coef.alpha * geo * e_ratio;
    out->beta = ref->coef.beta * geo * b_ratio;
    out->gamma = ref->coef.gamma * geo * g_ratio;
    return WT_OK;
}

void wt__retard_expansion_of(const wt_retard *r, wt_retard_expansion *e)
{
    double a = r->alpha, b = r->beta, c = r->gamma;
    /* u/R = (u/a)(1 - (b/a)u + ((b/a)^2 - c/a)u^2 - ...) integrated term by term. */
    e->a = a > 0 ? 0.5 / a : NAN;
    e->b = a > 0 ? -b / (3.0 * a * a) : NAN;
    e->c = a > 0 ? (b * b - a * c) / (4.0 * a * a * a) : NAN;
    /* u/R = (1/(c u))(1 - (b/c)/u + ((b/c)^2 - a/c)/u^2 - ...) integrated term by term. */
    e->a_hi = c > 0 ? 1.0 / c : NAN;
    e->b_hi = c > 0 ? b / (c * c) : NAN;
    e->c_hi = c > 0 ? -(b * b - a * c) / (2.0 * c * c * c) : NAN;
}

void wt__threshold_compute(const wt_retard *r, double D, double rho_p, const wt_small_depth_ref *sd,
                          double E_ratio, wt_threshold *out)
{
    /* Section 1.1.2: penetration needs an indentation of one diameter; delta ~ a v^2 with
     * a = 1/(2 alpha) at low speed gives v_min = sqrt(d/a) = sqrt(2 alpha d). */
    out->static_limit = r->alpha > 0 ? sqrt(2.0 * r->alpha * D) : 0.0;
    double v;
    out->law_inverse = wt__retard_depth_inverse(r, D, &v) == WT_OK ? v : NAN;
    /* Eq. (1-10), (1-11): sigma_c = (2/3) rho_r v_cr^2 for the reference target, scaled to
     * this target like alpha (E/E_r); v_c = sqrt(3 sigma_c / (2 rho)). */
    if (sd && sd->v_cr > 0 && sd->density > 0) {
        out->sigma_c = 2.0 / 3.0 * sd->density * sd->v_cr * sd->v_cr * E_ratio;
        out->small_depth = rho_p > 0 ? sqrt(1.5 * out->sigma_c / rho_p) : NAN;
    } else {
        out->sigma_c = NAN;
        out->small_depth = NAN;
    }
}

double wt__small_depth(double rho_p, double v, double D, double sigma_c)
{
    return rho_p * v * v * D / (3.0 * sigma_c);
}
