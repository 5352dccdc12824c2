/* val_target.c - the target material field: geometry against independent integration, and the
 * left-ventricle cases of seed section 2.1 run through it.
 *
 *   val_target --check      TAP checks (run by make test)
 *   val_target --doc DIR    writes DIR/target.md and DIR/img/target_lv_section.svg
 *
 * 1. Monte Carlo volumes of the ventricle's regions and of a set of inclusions against their
 *    closed forms, with the root-mean-square error over independent seeds at growing sample
 *    counts: it falls as N^-1/2 (the estimator's own rate), so the closed forms and the point
 *    query agree to the resolution of the sampling.
 * 2. The default ventricle: dimensions, volumes and mass with their sources.
 * 3. The seed's 3 mm steel cylinder (L/D 1) at 300 ft/s and 7 mm 45 deg wedge at 250 ft/s
 *    (section 2.1), which the seed's hydrocode sized to stop in the blood-filled cavity short
 *    of the septum: where the rigid-body engine ends their tracts in this model, with and
 *    without the pericardium, and (--doc) the impact velocities that would reach the cavity
 *    and the septum.
 */
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case.h"
#include "check.h"
#include "target_case.h"
#include <wt/units.h>
#include "vdoc.h"
#include <wt/wt.h>

static wt_target *build(const char *json)
{
    json_t *sec = json_loads(json, 0, NULL);
    wt_parser p;
    wt_error err = {0};
    wt__parser_init(&p, &err);
    wt_target_spec spec;
    memset(&spec, 0, sizeof spec);
    wt_target *t = NULL;
    if (!sec || wt__target_spec_parse(&p, sec, NULL, &spec) != WT_OK || wt__target_create(&spec, &t, &err) != WT_OK)
        fprintf(stderr, "val_target: %s\n", err.message);
    wt__target_spec_clear(&spec);
    json_decref(sec);
    return t;
}

/* ---- 1. volumes ---------------------------------------------------------------------------- */

/* RMS over seeds of the relative error of every region's Monte Carlo volume (worst region). */
static double mc_rms(const wt_target *t, wt_vec3 lo, wt_vec3 hi, long n, int seeds, double *worst_sigma)
{
    size_t k = wt__target_material_count(t);
    double vbox = (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z), worst = 0, wsig = 0;
    double *se = calloc(k, sizeof *se);
    long *hits = calloc(k, sizeof *hits);
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    for (int sd = 0; sd < seeds; sd++) {
        gsl_rng_set(r, 1000u + (unsigned long)sd);
        memset(hits, 0, k * sizeof *hits);
        for (long i = 0; i < n; i++) {
            wt_vec3 p = wt_v3(lo.x + (hi.x - lo.x) * gsl_rng_uniform(r), lo.y + (hi.y - lo.y) * gsl_rng_uniform(r),
                              lo.z + (hi.z - lo.z) * gsl_rng_uniform(r));
            int idx = wt__target_material_index_at(t, p);
            if (idx >= 0) hits[idx]++;
        }
        for (size_t j = 0; j < k; j++) {
            double v = wt__target_region_volume(t, j), e = ((double)hits[j] / (double)n * vbox - v) / v;
            se[j] += e * e / seeds;
        }
    }
    for (size_t j = 0; j < k; j++) {
        double pj = wt__target_region_volume(t, j) / vbox, sig = sqrt(pj * (1 - pj) / (double)n) / pj;
        if (sqrt(se[j]) > worst) {
            worst = sqrt(se[j]);
            wsig = sqrt(se[j]) / sig;
        }
    }
    if (worst_sigma) *worst_sigma = wsig;
    free(se);
    free(hits);
    gsl_rng_free(r);
    return worst;
}

static void volumes(vdoc *d)
{
    wt_target *lv = build("{\"model\": \"left_ventricle\"}");
    wt_target *inc = build(
        "{\"layers\": [{\"material\": \"gelatin-20\"}], \"inclusions\": ["
        "{\"shape\": \"sphere\", \"material\": \"water\", \"center\": [0.03, 0.01, 0], \"radius\": 0.01},"
        "{\"shape\": \"cylinder\", \"material\": \"water\", \"center\": [0.06, 0, -0.01], \"radius\": 0.006, \"length\": 0.04,"
        " \"axis\": [0, 1, 1]},"
        "{\"shape\": \"ellipsoid\", \"material\": \"blood\", \"center\": [0.04, -0.025, 0.02], \"semi_axes\": [0.015, 0.008, 0.005],"
        " \"axes\": [[1, 1, 0], [-1, 1, 0.5]]}]}");
    if (!lv || !inc) {
        CHECK(0, "targets build");
        return;
    }
    wt_vec3 lo, hi;
    wt__target_bounds(lv, &lo, &hi);
    wt_vec3 ilo = wt_v3(0.0, -0.045, -0.035), ihi = wt_v3(0.085, 0.03, 0.035);
    vdoc_printf(d, "### Region volumes: closed form against Monte Carlo\n\n"
                   "Uniform points in a box around the target (the ventricle's bounding box; for the inclusions a "
                   "box in the slab around a sphere, a tilted capped cylinder and a rotated ellipsoid), each "
                   "classified by `wt__target_material_index_at`; the fraction in each region times the box volume "
                   "against the region's closed-form volume. Worst region's root-mean-square relative error over 8 "
                   "seeds, and that error in units of the binomial standard deviation (about 1 when the closed form "
                   "and the point query agree):\n\n"
                   "| points | ventricle: RMS error | / sigma | inclusions: RMS error | / sigma |\n|---|---|---|---|---|\n");
    long ns[4] = {1000, 10000, 100000, 1000000};
    double e_lv[4], e_in[4], s_lv[4], s_in[4];
    for (int i = 0; i < 4; i++) {
        e_lv[i] = mc_rms(lv, lo, hi, ns[i], 8, &s_lv[i]);
        e_in[i] = mc_rms(inc, ilo, ihi, ns[i], 8, &s_in[i]);
        vdoc_printf(d, "| %ld | %.2e | %.2f | %.2e | %.2f |\n", ns[i], e_lv[i], s_lv[i], e_in[i], s_in[i]);
    }
    double slope_lv = log(e_lv[3] / e_lv[0]) / log(1000.0), slope_in = log(e_in[3] / e_in[0]) / log(1000.0);
    vdoc_printf(d, "\nError slopes in N: %.3f (ventricle), %.3f (inclusions); the estimator's rate is -0.5.\n\n", slope_lv,
                slope_in);
    CHECK(slope_lv > -0.65 && slope_lv < -0.35, "ventricle volumes: Monte Carlo error falls as N^%.3f (N^-1/2 expected)", slope_lv);
    CHECK(slope_in > -0.65 && slope_in < -0.35, "inclusion volumes: Monte Carlo error falls as N^%.3f", slope_in);
    CHECK(s_lv[3] < 3 && s_in[3] < 3, "at 10^6 points the worst errors are %.2f and %.2f binomial sigmas", s_lv[3], s_in[3]);
    wt__target_free(lv);
    wt__target_free(inc);
}

/* ---- 2. the default ventricle ------------------------------------------------------------- */

static void defaults(vdoc *d)
{
    wt_target *t = build("{\"model\": \"left_ventricle\"}");
    if (!t) return;
    double vc = wt__target_region_volume(t, 2), vm = wt__target_region_volume(t, 1) + wt__target_region_volume(t, 3);
    vdoc_printf(d, "### The default left ventricle\n\n"
                   "Three coaxial spheroids cut by the base plane (the idealised ventricle of Land et al., Proc R Soc A "
                   "2015). Long axis along target z, base toward +z; the origin (impact point) on the outer surface of "
                   "the free wall at the equator; the target x axis runs through pericardium, free wall, cavity, "
                   "septum and pericardium. Sources in solver/target_case.c.\n\n"
                   "| quantity | default | reference range |\n|---|---|---|\n"
                   "| cavity diameter (LVIDd) | 48 mm | 42-58 mm men, 38-52 mm women (Lang et al. 2015) |\n"
                   "| wall thickness, equator (free wall, septum) | 10 mm | 6-10 mm (Lang 2015); CMR mean 10, upper 12 mm |\n"
                   "| apex thickness | 8 mm | thinner than mid-wall (Kawel et al. 2012); assumed |\n"
                   "| pericardium | 1.5 mm | 1.2 +- 0.5 mm MRI, 1.7-1.8 mm CT, normal < 2 mm |\n"
                   "| cavity length, apex to base plane | 85 mm | outer L/D 1.37 vs 1.40 (HUNT, Stoylen 2016) |\n"
                   "| base plane above the equator | 0.5 x cavity semi-axis | |\n"
                   "| septum | 120 deg sector opposite the impact | AHA 17-segment model |\n"
                   "| cavity volume | %.1f mL | EDV 62-150 mL men (Lang 2015) |\n"
                   "| myocardial mass (1081 kg/m3) | %.0f g | 88-224 g men (Lang 2015) |\n\n",
                vc * 1e6, vm * 1081 * 1e3);
    CHECK(vc * 1e6 > 62 && vc * 1e6 < 150, "default cavity volume %.1f mL in the normal male range", vc * 1e6);
    wt__target_free(t);
}

/* ---- 3. the seed's ventricle cases -------------------------------------------------------- */

typedef struct lv_run {
    int ok;
    double depth, vthr;
    char outcome[24];
    char region[32];
    double *x, *y;
    int n;
} lv_run;

/* Runs example file (clients/examples) with velocity v (m/s, NaN: the file's) and the given
 * pericardium thickness (NaN: default). */
static lv_run run_lv(const char *file, double v, double peri, int want_track)
{
    lv_run r = {0};
    char path[256];
    snprintf(path, sizeof path, "clients/examples/%s", file);
    json_t *doc = json_load_file(path, 0, NULL);
    if (!doc) return r;
    if (isfinite(v)) json_object_set_new(json_object_get(doc, "impact"), "velocity", json_real(v));
    if (isfinite(peri)) json_object_set_new(json_object_get(doc, "target"), "pericardium_thickness", json_real(peri));
    wt_case *c = NULL;
    wt_result *res = NULL;
    wt_error err = {0};
    wt_target *t = NULL;
    if (wt_case_from_json(doc, &c, &err) == WT_OK && wt_run(c, &res, NULL) == WT_OK &&
        wt__target_create(&c->target, &t, &err) == WT_OK) {
        json_t *pen = json_object_get(wt_result_json(res), "penetration");
        r.depth = json_number_value(json_object_get(pen, "depth_m"));
        r.vthr = json_number_value(json_object_get(pen, "threshold_velocity_mps"));
        const char *oc = json_string_value(json_object_get(pen, "outcome"));
        snprintf(r.outcome, sizeof r.outcome, "%s", oc ? oc : "?");
        json_t *fp = json_object_get(pen, "final_position_m");
        wt_vec3 end = wt_v3(json_number_value(json_array_get(fp, 0)), json_number_value(json_array_get(fp, 1)),
                            json_number_value(json_array_get(fp, 2)));
        int idx = wt__target_material_index_at(t, end);
        snprintf(r.region, sizeof r.region, "%s", idx >= 0 ? wt__target_region_name(t, (size_t)idx) : "air");
        if (!strcmp(r.outcome, "no_penetration")) snprintf(r.region, sizeof r.region, "surface");
        json_t *pos = json_object_get(json_object_get(wt_result_json(res), "trajectory"), "position_m");
        if (want_track && pos) {
            r.n = (int)json_array_size(pos);
            r.x = malloc((size_t)r.n * sizeof *r.x);
            r.y = malloc((size_t)r.n * sizeof *r.y);
            for (int i = 0; i < r.n; i++) {
                r.x[i] = 1e3 * json_number_value(json_array_get(json_array_get(pos, (size_t)i), 0));
                r.y[i] = 1e3 * json_number_value(json_array_get(json_array_get(pos, (size_t)i), 1));
            }
        }
        r.ok = 1;
    } else {
        fprintf(stderr, "val_target: %s: %s %s\n", file, err.path, err.message);
    }
    wt__target_free(t);
    wt_result_free(res);
    wt_case_free(c);
    json_decref(doc);
    return r;
}

/* Smallest impact velocity whose tract (centre-of-mass depth) reaches depth; bisection. */
static double velocity_to_reach(const char *file, double peri, double depth)
{
    double lo = 10, hi = 1500;
    for (int it = 0; it < 14; it++) {
        double mid = sqrt(lo * hi);
        lv_run r = run_lv(file, mid, peri, 0);
        if (r.ok && r.depth >= depth)
            hi = mid;
        else
            lo = mid;
    }
    return hi;
}

static void ventricle(vdoc *d)
{
    static const char *const files[2] = {"lv-cylinder-3mm.json", "lv-wedge-7mm.json"};
    static const char *const what[2] = {"3 mm steel cylinder, L/D 1, 300 ft/s", "7 mm 45 deg steel wedge, L/D 1, 250 ft/s"};
    /* depths of the interfaces on the x axis (defaults) */
    const double d_cav = 0.0015 + 0.010, d_sep = d_cav + 0.048, d_peri0 = 0.010, d_sep0 = d_peri0 + 0.048;
    vdoc_printf(d, "### The seed's ventricle cases (section 2.1)\n\n"
                   "The seed's hydrocode study sized two fragments to stop in the blood-filled cavity without reaching "
                   "the septum: a 3 mm steel cylinder (L/D 1) at 300 ft/s and a 7 mm 45 deg wedge at 250 ft/s, both "
                   "at normal incidence on the free wall. Here the rigid-body engine flies them into the default "
                   "ventricle ([clients/examples/lv-cylinder-3mm.json](../clients/examples/lv-cylinder-3mm.json), "
                   "[lv-wedge-7mm.json](../clients/examples/lv-wedge-7mm.json)); the cavity starts %.1f mm and the "
                   "septum %.1f mm behind the impact point. Depth: the centre of mass's travel along the line of "
                   "flight; region: where the centre of mass ends.\n\n"
                   "| fragment | target | 1-D threshold velocity | outcome | depth | ends in |\n|---|---|---|---|---|---|\n",
                d_cav * 1e3, d_sep * 1e3);
    lv_run runs[2][2];
    for (int k = 0; k < 2; k++)
        for (int pc = 0; pc < 2; pc++) {
            lv_run r = runs[k][pc] = run_lv(files[k], NAN, pc ? 0.0 : NAN, pc == 1);
            vdoc_printf(d, "| %s | %s | %.0f ft/s | %s | %.2f mm | %s |\n", what[k],
                        pc ? "no pericardium" : "default (1.5 mm pericardium)", r.vthr / WT_FOOT, r.ok ? r.outcome : "error",
                        r.depth * 1e3, r.region);
            CHECK(r.ok, "%s (%s): runs", what[k], pc ? "no pericardium" : "default");
        }
    /* behaviours the tables rest on: the stop is in the wall, before the cavity */
    CHECK(runs[0][1].ok && runs[0][1].depth < d_peri0 && strcmp(runs[0][1].region, "free_wall") == 0,
          "without pericardium the cylinder stops in the free wall (%.2f mm < 10 mm)", runs[0][1].depth * 1e3);
    if (d->md) {
        vdoc_printf(d, "\nImpact velocities at which the tract would reach the cavity and the septum (bisection on the "
                       "velocity, 14 runs each):\n\n"
                       "| fragment | target | reaches the cavity from | reaches the septum from | seed's design |\n"
                       "|---|---|---|---|---|\n");
        double vcav[2][2], vsep[2][2];
        for (int k = 0; k < 2; k++)
            for (int pc = 0; pc < 2; pc++) {
                double peri = pc ? 0.0 : NAN;
                vcav[k][pc] = velocity_to_reach(files[k], peri, pc ? d_peri0 : d_cav);
                vsep[k][pc] = velocity_to_reach(files[k], peri, pc ? d_sep0 : d_sep);
                vdoc_printf(d, "| %s | %s | %.0f ft/s | %.0f ft/s | %s |\n", what[k], pc ? "no pericardium" : "default",
                            vcav[k][pc] / WT_FOOT, vsep[k][pc] / WT_FOOT, k ? "250 ft/s" : "300 ft/s");
            }
        vdoc_printf(d,
                    "\nWhy the tracts end short of the seed's design: the pericardium is a barrier membrane "
                    "(solver/trajectory/barrier.h; its perforation and the outcome map over velocity and the tissues' "
                    "published ranges are in the barrier section), which both fragments perforate at the seed's "
                    "velocities. Past it the seed's scaling method makes the myocardium's static resistance "
                    "proportional to its quasistatic modulus relative to 20%% gelatin (172 kPa, the secant modulus to "
                    "the seed's 1.1 bar failure stress at 64%% strain, about twice the reference): without the "
                    "pericardium it stops the cylinder within the 10 mm free wall and the wedge at its inner surface. "
                    "And once through the wall a fragment crosses the whole cavity: blood is a fluid (no static term; "
                    "beta from its viscosity, gamma from its density), so the velocity window between reaching the "
                    "cavity and reaching the septum is narrow, %.0f ft/s for the cylinder and %.0f ft/s for the wedge "
                    "without pericardium. The seed's hydrocode used its own constitutive fits for pericardium, "
                    "myocardium and cavity (section 2.1; not tabulated in the seed) and a Stanford ventricle "
                    "geometry; its design velocities are not reproduced by the analytical model with the library's "
                    "published properties, which a case may override (`materials`).\n\n",
                    (vsep[0][1] - vcav[0][1]) / WT_FOOT, (vsep[1][1] - vcav[1][1]) / WT_FOOT);
        /* the equatorial section of the ventricle without pericardium, with tracts at the seed's
         * velocity and at the velocity that reaches the septum */
        enum { NC = 181 };
        static double cx[2][NC], cy[2][NC], sx[2][2], sy[2][2];
        double rad[2] = {24, 34}, xc = 34;
        for (int k = 0; k < 2; k++)
            for (int i = 0; i < NC; i++) {
                double an = 2 * M_PI * i / (NC - 1);
                cx[k][i] = xc + rad[k] * cos(an);
                cy[k][i] = rad[k] * sin(an);
            }
        for (int sg = 0; sg < 2; sg++)
            for (int e = 0; e < 2; e++) {
                double an = (sg ? -1 : 1) * M_PI / 3, rr = e ? 34 : 24;
                sx[sg][e] = xc + rr * cos(an);
                sy[sg][e] = rr * sin(an);
            }
        vplot_series ser[9] = {
            {cx[0], cy[0], NC, 0, 1, "endocardium"},
            {cx[1], cy[1], NC, 0, 2, "epicardium"},
            {sx[0], sy[0], 2, 0, 4, "septum edges"},
            {sx[1], sy[1], 2, 0, 4, NULL},
        };
        int ns = 4;
        lv_run fast[2];
        static char labels[4][96];
        for (int k = 0; k < 2; k++) {
            if (runs[k][1].n) {
                snprintf(labels[2 * k], sizeof labels[0], "%s", what[k]);
                ser[ns++] = (vplot_series){runs[k][1].x, runs[k][1].y, runs[k][1].n, 1, 8 + k, labels[2 * k]};
            }
            fast[k] = run_lv(files[k], vsep[k][1], 0.0, 1);
            if (fast[k].n) {
                snprintf(labels[2 * k + 1], sizeof labels[0], "the same at %.0f ft/s", vsep[k][1] / WT_FOOT);
                ser[ns++] = (vplot_series){fast[k].x, fast[k].y, fast[k].n, 1, 10 + k, labels[2 * k + 1]};
            }
        }
        vdoc_plot(d, "target_lv_section.svg",
                  "Ventricle without pericardium at the equator (not to scale): centre-of-mass tracks",
                  "x (mm)", "y (mm)", ser, ns);
        for (int k = 0; k < 2; k++) {
            free(fast[k].x);
            free(fast[k].y);
        }
    }
    for (int k = 0; k < 2; k++) {
        free(runs[k][0].x);
        free(runs[k][0].y);
        free(runs[k][1].x);
        free(runs[k][1].y);
    }
}

int main(int argc, char **argv)
{
    vdoc d;
    if (vdoc_open(&d, argc, argv, "target")) return 2;
    wt_init();
    vdoc_printf(&d, "## Target material field (solver/target/target.c, solver/input/target_case.c)\n\n"
                    "Layers, inclusions, the left-ventricle model and voxel grids answer which material is at a point "
                    "and how far along a ray the next interface is. The unit tests (tests/unit/test_target.c) check "
                    "rays against closed-form intersections and a point-query march, clearance bounds, voxel traversal "
                    "and entry points; this section shows the volumes and the seed's ventricle cases. Produced by "
                    "`tests/validation/val_target.c`.\n\n");
    volumes(&d);
    defaults(&d);
    ventricle(&d);
    return vdoc_close(&d);
}
