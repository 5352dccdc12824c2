/* test_retard.c - the retardation law: closed forms against independent quadrature and ODE
 * integration, the scaling laws of Table 1, the thresholds of sections 1.1.2-1.1.3. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>

#include "check.h"
#include "material.h"
#include "retard.h"
#include <wt/units.h>

#define FPS WT_FOOT
#define IN WT_INCH

static double f_depth(double u, void *p)
{
    const wt_retard *r = p;
    return u / wt__retard_accel(r, u);
}
static double f_time(double u, void *p)
{
    const wt_retard *r = p;
    return 1.0 / wt__retard_accel(r, u);
}

/* Adaptive Gauss-Kronrod with a singularity-tolerant rule: independent of retard.c. */
static double quad(double (*f)(double, void *), const wt_retard *r, double a, double b)
{
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
    gsl_function fn = {f, (void *)r};
    double res, err;
    gsl_integration_qags(&fn, a, b, 0, 1e-13, 1000, w, &res, &err);
    gsl_integration_workspace_free(w);
    return res;
}

static int ode_rhs(double t, const double y[], double dydt[], void *p)
{
    const wt_retard *r = p;
    (void)t;
    double v = y[1] > 0 ? y[1] : 0;
    dydt[0] = v;
    dydt[1] = v > 0 ? -wt__retard_accel(r, v) : 0;
    return GSL_SUCCESS;
}

/* Speed and distance after time t from v0, by Runge-Kutta-Prince-Dormand 8(9). */
static void ode_state(const wt_retard *r, double v0, double t, double *x, double *v)
{
    gsl_odeiv2_system sys = {ode_rhs, NULL, 2, (void *)r};
    gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-9, 1e-13, 1e-13);
    double y[2] = {0, v0}, t0 = 0;
    gsl_odeiv2_driver_apply(d, &t0, t, y);
    gsl_odeiv2_driver_free(d);
    *x = y[0];
    *v = y[1];
}

int main(void)
{
    gsl_set_error_handler_off();
    const wt_retard_ref *ref = wt_retard_ref_find(WT_RETARD_DEFAULT_REF);
    CHECK(ref != NULL, "built-in reference set exists");
    CHECK(wt_retard_ref_find("no-such-set") == NULL, "unknown reference set is NULL");
    CHECK_REL(ref->coef.alpha, 4.049e4 * FPS * FPS / IN, 1e-15, "alpha in SI");
    CHECK_REL(ref->coef.beta, 52.47 * FPS / IN, 1e-15, "beta in SI");
    CHECK_REL(ref->coef.gamma, 0.048 / IN, 1e-15, "gamma in SI");
    CHECK_REL(ref->mass, 1.073e-3, 1e-3, "reference mass 1.073 g (Table 1)");

    /* Closed forms against quadrature in every regime of the discriminant. */
    const struct {
        const char *name;
        wt_retard r;
        double v;
    } cases[] = {
        {"seed law (Delta < 0)", ref->coef, 356.6},
        {"Delta > 0", {1000.0, 300.0, 2.0}, 250.0},
        {"Delta = 0", {100.0, 20.0, 1.0}, 80.0},
        {"gamma = 0", {5e4, 400.0, 0.0}, 300.0},
        {"beta = gamma = 0", {5e4, 0.0, 0.0}, 300.0},
        {"alpha = 0", {0.0, 200.0, 3.0}, 300.0},
        {"alpha = beta = 0 (depth)", {0.0, 0.0, 3.0}, 300.0},
        {"tiny gamma", {1.5e5, 630.0, 1e-9}, 350.0},
        {"low speed", ref->coef, 0.02},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const wt_retard *r = &cases[i].r;
        double v = cases[i].v;
        double d = wt__retard_depth(r, v);
        if (r->alpha == 0 && r->beta == 0) {
            CHECK(isinf(d), "%s: depth diverges", cases[i].name);
            continue;
        }
        CHECK_REL(d, quad(f_depth, r, 0, v), 1e-10, "%s: depth = quadrature", cases[i].name);
        if (r->alpha > 0) {
            CHECK_REL(wt__retard_time_to_stop(r, v), quad(f_time, r, 0, v), 1e-10, "%s: time = quadrature",
                      cases[i].name);
            double vi;
            CHECK(wt__retard_depth_inverse(r, d, &vi) == WT_OK, "%s: depth inverse converges", cases[i].name);
            CHECK_REL(vi, v, 1e-11, "%s: depth inverse", cases[i].name);
        } else {
            CHECK(isinf(wt__retard_time_to_stop(r, v)), "%s: no finite stopping time", cases[i].name);
        }
        CHECK_REL(wt__retard_time_between(r, 0.3 * v, v), quad(f_time, r, 0.3 * v, v), 1e-10,
                  "%s: time between two speeds", cases[i].name);
        /* Speed and distance after a time, against an ODE integration. */
        double t = 0.4 * (r->alpha > 0 ? wt__retard_time_to_stop(r, v) : wt__retard_time_between(r, 0.2 * v, v));
        double vt, xo, vo;
        CHECK(wt__retard_speed_at_time(r, v, t, &vt) == WT_OK, "%s: speed at time", cases[i].name);
        ode_state(r, v, t, &xo, &vo);
        CHECK_REL(vt, vo, 1e-8, "%s: speed at time = ODE", cases[i].name);
        CHECK_REL(wt__retard_depth(r, v) - wt__retard_depth(r, vt), xo, 1e-8, "%s: distance at time = ODE",
                  cases[i].name);
        double vx;
        CHECK(wt__retard_speed_at_depth(r, v, xo, &vx) == WT_OK, "%s: speed at depth", cases[i].name);
        CHECK_REL(vx, vo, 1e-8, "%s: speed at depth = ODE", cases[i].name);
    }
    double v;
    CHECK(wt__retard_speed_at_depth(&ref->coef, 100.0, 1.0, &v) == WT_OK && v == 0.0, "stopped before x -> 0");
    CHECK(wt__retard_speed_at_time(&ref->coef, 100.0, 1.0, &v) == WT_OK && v == 0.0, "stopped before t -> 0");
    CHECK(wt__retard_depth_inverse(&ref->coef, -1.0, &v) == WT_ERANGE, "negative depth rejected");
    CHECK(wt__retard_depth_inverse(&ref->coef, NAN, &v) == WT_ERANGE, "NaN depth rejected");
    CHECK(wt__retard_depth_inverse(&ref->coef, 0.0, &v) == WT_OK && v == 0.0, "zero depth -> zero speed");
    CHECK(wt__retard_depth(&ref->coef, 0.0) == 0.0 && wt__retard_depth(&ref->coef, -3.0) == 0.0, "depth(0) = 0");

    /* Seed: 0.25 in steel sphere (8.0 g/cc) into 20% gelatin at 1170 ft/s -> 6.66 in. */
    CHECK_ABS(wt__retard_depth(&ref->coef, 1170 * FPS) / IN, 6.66, 0.005, "1170 ft/s -> 6.66 in (seed law)");

    /* Table 1 scaling: 0.375 in sphere of the same density, same target. */
    const wt_material *g20 = wt_material_find("gelatin-20");
    wt_retard_ref t1 = *ref;
    t1.coef.beta = 52.427 * FPS / IN; /* Table 1 prints beta = 52.427 */
    double D = 0.375 * IN, m = M_PI / 6 * D * D * D * 8000.0;
    CHECK_REL(m, 3.62e-3, 2e-3, "Table 1 mass of the 0.375 in sphere (3.62 g)");
    wt_retard sc;
    CHECK(wt__retard_scale(&t1, g20, m, D, g20, WT_BETA_BY_VISCOSITY, &sc, NULL) == WT_OK, "scale");
    CHECK_REL(sc.alpha * IN / (FPS * FPS), 2.7e4, 2e-3, "Table 1 alpha_n = 2.7e4");
    CHECK_REL(sc.beta * IN / FPS, 34.951, 1e-4, "Table 1 beta_n = 34.951");
    CHECK_REL(sc.gamma * IN, 0.032, 1e-3, "Table 1 gamma_n = 0.032");
    CHECK(wt__retard_scale(ref, g20, m, D, g20, WT_BETA_BY_VISCOSITY, &sc, NULL) == WT_OK, "scale (Eq. 1-28)");
    CHECK_ABS(wt__retard_depth(&sc, 810 * FPS) / IN, 6.17, 0.005, "0.375 in at 810 ft/s -> 6.17 in");
    /* Material ratios: gamma follows density, alpha E, beta viscosity or G. */
    const wt_material *myo = wt_material_find("myocardium"), *blood = wt_material_find("blood");
    wt_retard sm, sg;
    wt__retard_scale(ref, g20, ref->mass, ref->diameter, myo, WT_BETA_BY_VISCOSITY, &sm, NULL);
    CHECK_REL(sm.alpha / ref->coef.alpha, myo->prop[WT_MP_E] / g20->prop[WT_MP_E], 1e-14, "alpha scales with E");
    CHECK_REL(sm.gamma / ref->coef.gamma, myo->prop[WT_MP_DENSITY] / g20->prop[WT_MP_DENSITY], 1e-14,
              "gamma scales with density");
    wt__retard_scale(ref, g20, ref->mass, ref->diameter, myo, WT_BETA_BY_SHEAR_MODULUS, &sg, NULL);
    CHECK_REL(sg.beta / ref->coef.beta, myo->prop[WT_MP_SHEAR_MODULUS] / g20->prop[WT_MP_SHEAR_MODULUS], 1e-14,
              "beta scales with G (section 1.3)");
    wt__retard_scale(ref, g20, ref->mass, ref->diameter, blood, WT_BETA_BY_VISCOSITY, &sm, NULL);
    CHECK(sm.alpha == 0.0 && sm.beta > 0 && sm.gamma > 0, "a fluid has no static resistance");
    wt_error err = {0};
    wt_material bad = *g20;
    bad.prop[WT_MP_E] = NAN;
    CHECK(wt__retard_scale(ref, g20, ref->mass, ref->diameter, &bad, WT_BETA_BY_VISCOSITY, &sm, &err) == WT_EINVAL,
          "missing modulus is an error");
    CHECK(wt__retard_scale(ref, g20, 0.0, ref->diameter, g20, WT_BETA_BY_VISCOSITY, &sm, NULL) == WT_ERANGE,
          "zero mass is an error");

    /* Thresholds (sections 1.1.2, 1.1.3). */
    wt_small_depth_ref bb = {175 * FPS, 8000.0};
    wt_threshold th;
    wt__threshold_compute(&ref->coef, 0.25 * IN, 8000.0, &bb, 1.0, &th);
    CHECK(th.static_limit / FPS >= 142 && th.static_limit / FPS <= 143, "v_min = sqrt(d/a) = %.2f ft/s (seed 143)",
          th.static_limit / FPS);
    CHECK_REL(wt__retard_depth(&ref->coef, th.law_inverse), 0.25 * IN, 1e-12, "law inverse: delta(v_min) = d");
    CHECK(th.law_inverse > th.static_limit, "the exact inverse lies above the static limit");
    CHECK_REL(th.small_depth / FPS, 175.0, 1e-12, "small-depth threshold of the reference itself");
    wt__threshold_compute(&ref->coef, 0.32 * IN, 1000.0, &bb, 1.0, &th);
    CHECK_ABS(th.small_depth / FPS, 495.0, 0.5, "polypropylene (1 g/cc) threshold 495 ft/s (seed)");
    CHECK_REL(wt__small_depth(1000.0, th.small_depth, 0.32 * IN, th.sigma_c), 0.16 * IN, 1e-12,
              "small-depth model: d(v_c) = D/2 (Eq. 1-10)");
    wt__threshold_compute(&ref->coef, 0.25 * IN, 8000.0, NULL, 1.0, &th);
    CHECK(isnan(th.small_depth), "no small-depth reference -> NaN");

    /* Eq. (1-2) expansions against the depth itself. */
    wt_retard_expansion e;
    wt__retard_expansion_of(&ref->coef, &e);
    double vs = 1.0;
    CHECK_REL(vs * vs * (e.a + e.b * vs + e.c * vs * vs), wt__retard_depth(&ref->coef, vs), 1e-6,
              "low-speed expansion");
    double v1 = 2e5, v2 = 4e5;
    double dh = e.a_hi * log(v2 / v1) + e.b_hi * (1 / v2 - 1 / v1) + e.c_hi * (1 / (v2 * v2) - 1 / (v1 * v1));
    CHECK_REL(dh, wt__retard_depth(&ref->coef, v2) - wt__retard_depth(&ref->coef, v1), 1e-6, "high-speed expansion");
    return check_done();
}
