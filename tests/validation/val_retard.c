/* val_retard.c - the penetration core against the seed's experiments and numbers.
 *
 * Seed Table 1 (scaling), the 1170 ft/s sphere of Table 2/6, the thresholds of sections
 * 1.1.2-1.1.3, Table 7 (spheres in 20% gelatin) with the seed's coefficients and with a fit
 * to the 0.25 in rows alone (BB and 0.375 in predicted by scaling), Table 2 (velocity against
 * distance), and Table 8 (10% and 15% gelatin predicted from quasistatic properties).
 * --check prints TAP checks; --doc DIR writes DIR/retard.md and SVG plots.
 */
#include <gsl/gsl_errno.h>
#include <jansson.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <jansson.h>

#include "calib.h"
#include "check.h"
#include "material.h"
#include "retard.h"
#include <wt/units.h>
#include "vdoc.h"

#define FPS WT_FOOT
#define IN WT_INCH

static const wt_retard_ref *REF;
static const wt_material *G20;

/* Coefficients of ref scaled to a sphere of diameter D (m), mass m (kg), in material tgt. */
static wt_retard sphere_law(const wt_retard_ref *ref, double D, double m, const wt_material *tgt)
{
    wt_retard r;
    wt__retard_scale(ref, G20, m, D, tgt, WT_BETA_BY_VISCOSITY, &r, NULL);
    return r;
}

/* Mass of a row: the table's, or the density of the 0.25 in sphere (1.04 g) for the rest. */
static double row_mass(double D, double mass_g)
{
    if (isfinite(mass_g)) return mass_g * 1e-3;
    double rho = 1.04e-3 / (M_PI / 6 * pow(0.25 * IN, 3));
    return rho * M_PI / 6 * D * D * D;
}

typedef struct errs {
    double sum2, sumabs;
    int n;
} errs;

static void acc(errs *e, double model, double data)
{
    e->sum2 += (model - data) * (model - data);
    e->sumabs += fabs(model - data);
    e->n++;
}

/* Table 7 spheres predicted with ref; prints the error table, returns rms (in) per class. */
static void table7(vdoc *d, const wt_retard_ref *ref, const char *label, double rms_out[3])
{
    wt_csv *t = vdoc_table("gelatin20-spheres-wedge.csv");
    static const char *const cls[3] = {"BB", "0.25", "0.375"};
    errs e[3] = {{0}};
    vdoc_printf(d, "\n| projectile | velocity (ft/s) | measured (in) | %s (in) | error (in) |\n|---|---|---|---|---|\n",
                label);
    for (size_t r = 0; r < wt_csv_rows(t); r++) {
        double Din = vdoc_num(t, r, "diameter_in");
        if (strcmp(wt_csv_cell(t, r, 0), "wedge") == 0) continue;
        int k = Din < 0.2 ? 0 : Din < 0.3 ? 1 : 2;
        double D = Din * IN, m = row_mass(D, vdoc_num(t, r, "mass_g"));
        wt_retard law = sphere_law(ref, D, m, G20);
        double v = vdoc_num(t, r, "velocity_fps"), meas = vdoc_num(t, r, "depth_in");
        double model = wt__retard_depth(&law, v * FPS) / IN;
        acc(&e[k], model, meas);
        vdoc_printf(d, "| %s in | %.0f | %.1f | %.2f | %+.2f |\n", cls[k], v, meas, model, model - meas);
    }
    vdoc_printf(d, "\n| projectile | points | rms error (in) | mean abs error (in) |\n|---|---|---|---|\n");
    for (int k = 0; k < 3; k++) {
        rms_out[k] = sqrt(e[k].sum2 / e[k].n);
        vdoc_printf(d, "| %s in | %d | %.2f | %.2f |\n", cls[k], e[k].n, rms_out[k], e[k].sumabs / e[k].n);
    }
    wt_csv_free(t);
}

static void plot_figure4(vdoc *d, const wt_retard_ref *ref, const char *file, const char *title)
{
    wt_csv *t = vdoc_table("gelatin20-spheres-wedge.csv");
    enum { N = 120 };
    static double cx[3][N], cy[3][N], px[3][16], py[3][16];
    int np[3] = {0, 0, 0};
    const double Ds[3] = {0.17, 0.25, 0.375}, ms[3] = {0.34, 1.04, NAN};
    for (int k = 0; k < 3; k++) {
        wt_retard law = sphere_law(ref, Ds[k] * IN, row_mass(Ds[k] * IN, ms[k]), G20);
        for (int i = 0; i < N; i++) {
            cx[k][i] = 1800.0 * i / (N - 1);
            cy[k][i] = wt__retard_depth(&law, cx[k][i] * FPS) / IN;
        }
    }
    for (size_t r = 0; r < wt_csv_rows(t); r++) {
        if (strcmp(wt_csv_cell(t, r, 0), "wedge") == 0) continue;
        double Din = vdoc_num(t, r, "diameter_in");
        int k = Din < 0.2 ? 0 : Din < 0.3 ? 1 : 2;
        px[k][np[k]] = vdoc_num(t, r, "velocity_fps");
        py[k][np[k]++] = vdoc_num(t, r, "depth_in");
    }
    vplot_series s[6] = {
        {cx[0], cy[0], N, 0, 1, "BB (0.17 in), model"},    {px[0], py[0], np[0], 1, 1, "BB, Table 7"},
        {cx[1], cy[1], N, 0, 3, "0.25 in, model"},         {px[1], py[1], np[1], 1, 3, "0.25 in, Table 7"},
        {cx[2], cy[2], N, 0, 9, "0.375 in, model"},        {px[2], py[2], np[2], 1, 9, "0.375 in, Table 7"},
    };
    vdoc_plot(d, file, title, "striking velocity (ft/s)", "penetration depth (in)", s, 6);
    wt_csv_free(t);
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    vdoc d;
    if (vdoc_open(&d, argc, argv, "retard")) return 2;
    REF = wt_retard_ref_find(WT_RETARD_DEFAULT_REF);
    G20 = wt_material_find("gelatin-20");

    vdoc_printf(&d, "## Retardation law, scaling and threshold (seed sections 1.1-1.3)\n\n"
                    "Reference law (Eq. 1-28): alpha = 4.049e4 (ft/s)^2/in, beta = 52.47 (ft/s)/in, gamma = 0.048 "
                    "1/in per unit mass of a 0.25 in steel sphere (8.0 g/cc, m_r = 1.073 g, Table 1) in 20%% "
                    "gelatin. Every number below comes from `tests/validation/val_retard.c`.\n\n");
    /* Seed numbers. */
    double dep = wt__retard_depth(&REF->coef, 1170 * FPS) / IN;
    wt_retard_ref t1 = *REF;
    t1.coef.beta = 52.427 * FPS / IN;
    double D375 = 0.375 * IN, m375 = M_PI / 6 * pow(D375, 3) * 8000.0;
    wt_retard s375 = sphere_law(&t1, D375, m375, G20);
    wt_retard s375b = sphere_law(REF, D375, m375, G20);
    double dep375 = wt__retard_depth(&s375b, 810 * FPS) / IN;
    wt_small_depth_ref bb = {175 * FPS, 8000.0};
    wt_threshold th, thp, thl;
    wt__threshold_compute(&REF->coef, 0.25 * IN, 8000.0, &bb, 1.0, &th);
    wt__threshold_compute(&REF->coef, 0.32 * IN, 1000.0, &bb, 1.0, &thp);
    wt__threshold_compute(&REF->coef, 0.32 * IN, wt_material_find("polypropylene")->prop[WT_MP_DENSITY], &bb, 1.0, &thl);
    CHECK_ABS(dep, 6.66, 0.005, "0.25 in sphere at 1170 ft/s: %.3f in (seed 6.66)", dep);
    CHECK_ABS(dep375, 6.17, 0.005, "0.375 in sphere at 810 ft/s: %.3f in (seed 6.17)", dep375);
    CHECK(th.static_limit / FPS >= 142 && th.static_limit / FPS <= 143, "threshold sqrt(d/a) %.1f ft/s (seed 143)",
          th.static_limit / FPS);
    CHECK_ABS(thp.small_depth / FPS, 495, 0.5, "polypropylene (1 g/cc) threshold %.1f ft/s (seed 495)",
              thp.small_depth / FPS);
    CHECK_REL(s375.alpha * IN / (FPS * FPS), 2.7e4, 2e-3, "Table 1 alpha_n");
    CHECK_REL(s375.beta * IN / FPS, 34.951, 1e-4, "Table 1 beta_n");
    CHECK_REL(s375.gamma * IN, 0.032, 2e-3, "Table 1 gamma_n");
    vdoc_printf(&d, "| quantity | woundtract | seed |\n|---|---|---|\n"
                    "| 0.25 in sphere (8.0 g/cc) at 1170 ft/s | %.3f in | 6.66 in |\n"
                    "| 0.375 in sphere (8.0 g/cc) at 810 ft/s, scaled | %.3f in | 6.17 in |\n"
                    "| Table 1 alpha_n (0.375 in) | %.4g | 2.7e4 |\n| Table 1 beta_n | %.3f | 34.951 |\n"
                    "| Table 1 gamma_n | %.4f | 0.032 |\n"
                    "| threshold, sqrt(d/a) (section 1.1.2) | %.1f ft/s | 143 ft/s |\n"
                    "| threshold, delta^-1(d) exactly | %.1f ft/s | - |\n"
                    "| polypropylene threshold, 1 g/cc (Eq. 1-11) | %.1f ft/s | 495 ft/s |\n"
                    "| polypropylene threshold, library 905 kg/m3 | %.1f ft/s | - |\n\n",
                dep, dep375, s375.alpha * IN / (FPS * FPS), s375.beta * IN / FPS, s375.gamma * IN,
                th.static_limit / FPS, th.law_inverse / FPS, thp.small_depth / FPS, thl.small_depth / FPS);
    vdoc_printf(&d, "The seed's threshold of 143 ft/s is its working approximation sqrt(d/a) with a = 1/(2 alpha), "
                    "which keeps only the static term; inverting the whole law at an indentation of one diameter gives "
                    "%.0f ft/s, because the drag terms already act at 150 ft/s (beta v / alpha = %.2f). Both are "
                    "reported (`penetration.threshold`); `threshold.method` chooses the one that decides the outcome "
                    "(default `static_limit`, the seed's). The seed's polypropylene ball is 1 g/cc; the library's "
                    "polypropylene is the usual 0.905 g/cm3, which puts its threshold at %.0f ft/s.\n",
                th.law_inverse / FPS, REF->coef.beta * 150 * FPS / REF->coef.alpha, thl.small_depth / FPS);

    /* Table 7 with the seed's coefficients. */
    vdoc_printf(&d, "\n### Table 7 (spheres in 20%% gelatin) with the seed's coefficients\n\nMasses: BB 0.34 g and "
                    "0.25 in 1.04 g as measured; 0.375 in from the 0.25 in sphere's density (3.51 g).\n");
    double rms_seed[3];
    table7(&d, REF, "seed law", rms_seed);
    plot_figure4(&d, REF, "retard-fig4-seed.svg", "Depth against velocity, seed coefficients (cf. seed Figure 4)");

    /* Calibration on the 0.25 in rows alone. */
    wt_csv *t = vdoc_table("gelatin20-spheres-wedge.csv");
    json_t *fit;
    wt_error err = {0};
    wt_status st = wt_calib_table(t, "diameter_in=0.25", &fit, &err);
    wt_csv_free(t);
    CHECK(st == WT_OK, "calibration on the 0.25 in rows (%s)", err.message);
    if (st == WT_OK) {
        double rms_in = json_real_value(json_object_get(fit, "rms_residual_m")) / IN;
        CHECK(rms_in <= 0.25, "calibration rms residual %.3f in <= 0.25 in", rms_in);
        wt_retard_ref fitted = *REF;
        fitted.coef.alpha = json_real_value(json_object_get(fit, "alpha_mps2"));
        fitted.coef.beta = json_real_value(json_object_get(fit, "beta_per_s"));
        fitted.coef.gamma = json_real_value(json_object_get(fit, "gamma_per_m"));
        fitted.diameter = 0.25 * IN;
        fitted.mass = 1.04e-3;
        json_t *su = json_object_get(fit, "seed_units");
        vdoc_printf(&d, "\n### Calibration on the 0.25 in rows of Table 7 (`wt calibrate --select diameter_in=0.25`)\n\n"
                        "| | alpha ((ft/s)^2/in) | beta ((ft/s)/in) | gamma (1/in) | rms residual (in) |\n"
                        "|---|---|---|---|---|\n| fit | %.4g | %.4g | %.4g | %.3f |\n| seed Eq. 1-28 | 4.049e4 | 52.47 "
                        "| 0.048 | - |\n\n",
                    json_real_value(json_object_get(su, "alpha_ft2ps2_per_in")),
                    json_real_value(json_object_get(su, "beta_ftps_per_in")),
                    json_real_value(json_object_get(su, "gamma_per_in")), rms_in);
        json_t *ab = json_object_get(fit, "at_bound");
        if (json_is_true(json_array_get(ab, 1)))
            vdoc_printf(&d, "The least-squares optimum puts beta on its bound (zero): the nine 0.25 in points cannot "
                            "separate the viscous term from the static and inertial ones. The seed's coefficients came "
                            "from a matched-asymptotics inversion (Eq. 1-2), not from this data alone.\n");
        vdoc_printf(&d, "\nWith that fit as the reference, the BB and 0.375 in rows predicted by the scaling laws alone:\n");
        double rms_fit[3];
        table7(&d, &fitted, "fit + scaling", rms_fit);
        plot_figure4(&d, &fitted, "retard-fig4-fit.svg", "Depth against velocity, fit to the 0.25 in rows + scaling");
        vdoc_printf(&d, "\nRMS error by projectile, seed coefficients vs the 0.25 in fit: BB %.2f / %.2f in, "
                        "0.25 in %.2f / %.2f in, 0.375 in %.2f / %.2f in.\n",
                    rms_seed[0], rms_fit[0], rms_seed[1], rms_fit[1], rms_seed[2], rms_fit[2]);
        CHECK(rms_fit[1] <= 0.25, "fitted law on its own rows: rms %.3f in", rms_fit[1]);
        json_decref(fit);
    }

    /* Table 2: run 0506-07 (1.04 g sphere at 1170 ft/s): distance against time (the video's
     * primary measurement) and velocity against distance (frame-to-frame differences). */
    t = vdoc_table("gelatin20-run-0506-07.csv");
    wt_retard law = sphere_law(REF, 0.25 * IN, 1.04e-3, G20);
    size_t n = wt_csv_rows(t);
    double *xs = calloc(n, sizeof *xs), *vs = calloc(n, sizeof *vs), mx[100], mv[100];
    errs ev = {0};
    double tcum = 0, worst_rel = 0;
    vdoc_printf(&d, "\n### Table 2: run 0506-07 (1.04 g sphere, 1170 ft/s)\n\n"
                    "| time (us) | distance (in) | model (in) | error | velocity (ft/s) | model at that distance (ft/s) |\n"
                    "|---|---|---|---|---|---|\n");
    for (size_t r = 0; r < n; r++) {
        tcum += vdoc_num(t, r, "elapsed_us") * 1e-6;
        xs[r] = vdoc_num(t, r, "distance_in");
        vs[r] = vdoc_num(t, r, "velocity_fps");
        double vt, vx;
        wt__retard_speed_at_time(&law, 1170 * FPS, tcum, &vt);
        double xm = (wt__retard_depth(&law, 1170 * FPS) - wt__retard_depth(&law, vt)) / IN;
        wt__retard_speed_at_depth(&law, 1170 * FPS, xs[r] * IN, &vx);
        vx /= FPS;
        if (r > 0) {
            acc(&ev, vx, vs[r]);
            worst_rel = fmax(worst_rel, fabs(xm - xs[r]) / xs[r]);
        }
        vdoc_printf(&d, "| %.0f | %.3f | %.3f | %+.0f%% | %.0f | %.0f |\n", tcum * 1e6, xs[r], xm,
                    r ? 100 * (xm - xs[r]) / xs[r] : 0.0, vs[r], vx);
    }
    double rmsv = sqrt(ev.sum2 / ev.n);
    double dep104 = wt__retard_depth(&law, 1170 * FPS) / IN;
    for (int i = 0; i < 100; i++) {
        mx[i] = dep104 * i / 99.0;
        double vm;
        wt__retard_speed_at_depth(&law, 1170 * FPS, mx[i] * IN, &vm);
        mv[i] = vm / FPS;
    }
    vdoc_printf(&d, "\nDistance against time: largest error %.0f%% of the measured distance. Velocity against "
                    "distance: rms error %.0f ft/s over %d frames, the model faster than the record throughout (the "
                    "frame-to-frame velocities themselves scatter by about +-60 ft/s). Depth at rest: model %.2f in, "
                    "measured 6.3 in (Table 6). The record decelerates faster than the law early on yet still reaches "
                    "6.3 in, which the law (or any monotone drag law) cannot do from 365 ft/s at 4.47 in (the law "
                    "leaves %.2f in from there): the late frames and the resting depth are not consistent with each "
                    "other under a speed-only retardation.\n",
                100 * worst_rel, rmsv, ev.n, dep104, wt__retard_depth(&law, 365 * FPS) / IN);
    CHECK(worst_rel < 0.20, "Table 2 distance against time within 20%% at every frame (worst %.1f%%)", 100 * worst_rel);
    CHECK_REL(dep104, 6.3, 0.10, "Table 6 run 0506-07 depth %.2f in within 10%% of 6.3 in", dep104);
    vplot_series s2[2] = {{mx, mv, 100, 0, 3, "retardation law"}, {xs, vs, (int)n, 1, 1, "Table 2 (video)"}};
    vdoc_plot(&d, "retard-fig8.svg", "Velocity against distance, run 0506-07 (cf. seed Figure 8)", "distance (in)",
              "velocity (ft/s)", s2, 2);
    free(xs);
    free(vs);
    wt_csv_free(t);

    /* Table 8: other gelatins predicted from quasistatic properties. */
    t = vdoc_table("gelatin-table8.csv");
    vdoc_printf(&d, "\n### Table 8: 10%% and 15%% gelatin predicted from quasistatic properties\n\n"
                    "Spheres (0.25 in, 1.04 g); coefficients scaled from 20%% gelatin by E, viscosity and density "
                    "ratios of the material library (section 1.3). Not tuned.\n\n"
                    "| run | target | velocity (ft/s) | measured (in) | model (in) | error |\n|---|---|---|---|---|---|\n");
    errs e8[2] = {{0}};
    for (size_t r = 0; r < wt_csv_rows(t); r++) {
        if (strcmp(wt_csv_cell(t, r, 1), "sphere") != 0) continue;
        const char *tg = wt_csv_cell(t, r, 4);
        const wt_material *m = wt_material_find(tg);
        wt_retard lw = sphere_law(REF, 0.25 * IN, 1.04e-3, m);
        double v = vdoc_num(t, r, "velocity_fps"), meas = vdoc_num(t, r, "depth_in");
        double model = wt__retard_depth(&lw, v * FPS) / IN;
        acc(&e8[strcmp(tg, "gelatin-10") == 0 ? 0 : 1], model, meas);
        vdoc_printf(&d, "| %s | %s | %.0f | %.1f | %.2f | %+.0f%% |\n", wt_csv_cell(t, r, 0), tg, v, meas, model,
                    100 * (model - meas) / meas);
    }
    vdoc_printf(&d, "\nRMS error: 10%% gelatin %.2f in (%d shots), 15%% gelatin %.2f in (%d shots).\n",
                sqrt(e8[0].sum2 / e8[0].n), e8[0].n, sqrt(e8[1].sum2 / e8[1].n), e8[1].n);
    wt_csv_free(t);
    return vdoc_close(&d);
}
