/* test_target.c - the target material field against independent geometry.
 *
 * Volumes: Monte Carlo fractions of each region in a box around the target against the closed
 * forms of the shells and inclusions (tolerance 5 binomial standard deviations). Rays: the
 * distance to the next interface against closed-form intersections (slabs, the ventricle's
 * axis, a sphere) and, for random rays, against a brute-force march with point queries only.
 * Voxels: the cell traversal against the same march. Entry points, segments, copies,
 * threads.
 */
#include <gsl/gsl_integration.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "mesh_parse.h"
#include "target_case.h"
#include "target_json.h"

static wt_target *build(const char *json, wt_target_spec *spec_out)
{
    json_error_t je;
    json_t *sec = json_loads(json, 0, &je);
    wt_error err = {0};
    wt_parser p;
    wt__parser_init(&p, &err);
    wt_target_spec spec;
    memset(&spec, 0, sizeof spec);
    wt_target *t = NULL;
    wt_status s = sec ? wt__target_spec_parse(&p, sec, NULL, &spec) : WT_EPARSE;
    if (s == WT_OK) s = wt__target_create(&spec, &t, &err);
    if (s != WT_OK) printf("# build failed: %s at %s: %s\n", wt_status_code(s), err.path, err.message);
    json_decref(sec);
    if (spec_out)
        *spec_out = spec;
    else
        wt__target_spec_clear(&spec);
    return t;
}

static double urand(gsl_rng *r, double a, double b) { return a + (b - a) * gsl_rng_uniform(r); }

/* Monte Carlo volume of each region in the box [lo, hi]; checks against the target's closed
 * forms (want, or the target's own region volumes when want is NULL). */
static void mc_volumes(const wt_target *t, wt_vec3 lo, wt_vec3 hi, long n, const double *want, const char *what)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 20240607);
    size_t k = wt__target_material_count(t);
    long *hits = calloc(k, sizeof *hits);
    for (long i = 0; i < n; i++) {
        wt_vec3 p = wt_v3(urand(r, lo.x, hi.x), urand(r, lo.y, hi.y), urand(r, lo.z, hi.z));
        int idx = wt__target_material_index_at(t, p);
        if (idx >= 0) hits[idx]++;
    }
    double vbox = (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
    for (size_t i = 0; i < k; i++) {
        double f = (double)hits[i] / (double)n, v = f * vbox;
        double w = want ? want[i] : wt__target_region_volume(t, i);
        double pw = w / vbox, sigma = sqrt(pw * (1 - pw) / (double)n) * vbox;
        CHECK_ABS(v, w, 5 * sigma + 1e-300, "%s: Monte Carlo volume of %s (%ld points) = closed form %.6g mm3", what,
                  wt__target_region_name(t, i), n, w * 1e9);
    }
    free(hits);
    gsl_rng_free(r);
}

/* First change of region along the ray found by marching with step h and bisecting, using the
 * point query alone. INFINITY when none before s_max. */
static double march_interface(const wt_target *t, wt_vec3 p, wt_vec3 d, double h, double s_max)
{
    const double delta = 1e-10;
    int r0 = wt__target_material_index_at(t, wt_v3_axpy(delta, d, p));
    double a = delta;
    for (double b = delta + h; a < s_max; b += h) {
        if (wt__target_material_index_at(t, wt_v3_axpy(b, d, p)) != r0) {
            for (int it = 0; it < 80; it++) {
                double m = 0.5 * (a + b);
                if (wt__target_material_index_at(t, wt_v3_axpy(m, d, p)) == r0)
                    a = m;
                else
                    b = m;
            }
            return 0.5 * (a + b);
        }
        a = b;
    }
    return INFINITY;
}

/* next_interface against the march for n random rays from points in [lo, hi]. */
static void random_rays(const wt_target *t, wt_vec3 lo, wt_vec3 hi, int n, double h, const char *what)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 77);
    int bad = 0, finite = 0;
    double worst = 0, smax = 2 * wt_v3_norm(wt_v3_sub(hi, lo));
    for (int i = 0; i < n; i++) {
        wt_vec3 p = wt_v3(urand(r, lo.x, hi.x), urand(r, lo.y, hi.y), urand(r, lo.z, hi.z));
        wt_vec3 d = wt_v3_unit(wt_v3(urand(r, -1, 1), urand(r, -1, 1), urand(r, -1, 1)));
        double s = wt__target_next_interface(t, p, d);
        double m = march_interface(t, p, d, h, fmin(smax, isfinite(s) ? s + 2 * h : smax));
        if (isfinite(s)) finite++;
        if (isinf(s) && isinf(m)) continue;
        double e = fabs(s - m);
        /* a feature thinner than the step can hide from the march: accept an earlier analytic
         * interface when the regions on both sides of it prove it */
        if (isfinite(s) && (isinf(m) || s < m - 1e-9)) {
            int before = wt__target_material_index_at(t, wt_v3_axpy(s - 1e-9, d, p)),
                after = wt__target_material_index_at(t, wt_v3_axpy(s + 1e-9, d, p)),
                r0 = wt__target_material_index_at(t, wt_v3_axpy(1e-10, d, p));
            if (before == r0 && after != r0) continue;
        }
        if (!(e <= 1e-9)) {
            if (bad < 3) printf("# ray %d: next_interface %.12g, march %.12g\n", i, s, m);
            bad++;
        } else if (e > worst)
            worst = e;
    }
    CHECK(bad == 0 && finite > n / 10, "%s: next_interface = marched interface within 1 nm on %d random rays "
                                       "(%d finite, %d differ, worst %.2g m)",
          what, n, finite, bad, worst);
    gsl_rng_free(r);
}

/* clearance is a true lower bound: points in the ball of that radius about p (and on its
 * sphere) are in p's region. */
static void check_clearance(const wt_target *t, wt_vec3 lo, wt_vec3 hi, int n, const char *what)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 99);
    int bad = 0, positive = 0;
    double mean = 0;
    for (int i = 0; i < n; i++) {
        wt_vec3 p = wt_v3(urand(r, lo.x, hi.x), urand(r, lo.y, hi.y), urand(r, lo.z, hi.z));
        double c = wt__target_clearance(t, p) * (1 - 1e-9);
        int idx = wt__target_material_index_at(t, p);
        if (c > 0) positive++;
        mean += c / n;
        for (int j = 0; j < 40; j++) {
            wt_vec3 u = wt_v3_unit(wt_v3(urand(r, -1, 1), urand(r, -1, 1), urand(r, -1, 1)));
            double rad = j < 20 ? c : c * cbrt(gsl_rng_uniform(r));
            if (wt__target_material_index_at(t, wt_v3_axpy(rad, u, p)) != idx) bad++;
        }
    }
    CHECK(bad == 0 && positive > n / 2, "%s: clearance is a lower bound on %d points (%d positive, mean %.3g mm, %d violations)",
          what, n, positive, mean * 1e3, bad);
    gsl_rng_free(r);
}

static void check_segments(const wt_target *t, wt_vec3 p, wt_vec3 d, const char *what)
{
    wt_target_segment seg[64];
    size_t n;
    wt_status s = wt__target_segments(t, p, d, INFINITY, seg, 64, &n);
    int ok = s == WT_OK && n >= 1 && seg[0].s0 == 0 && isinf(seg[n - 1].s1);
    for (size_t i = 0; ok && i < n; i++) {
        if (i > 0 && (seg[i].s0 != seg[i - 1].s1 || seg[i].index == seg[i - 1].index)) ok = 0;
        double mid = isfinite(seg[i].s1) ? 0.5 * (seg[i].s0 + seg[i].s1) : seg[i].s0 + 1;
        if (wt__target_material_index_at(t, wt_v3_axpy(mid, d, p)) != seg[i].index) ok = 0;
    }
    CHECK(ok, "%s: %zu segments, contiguous, each in the region of its midpoint, neighbours differ", what, n);
}

/* ---- layers ------------------------------------------------------------------------------ */

static void test_layers(void)
{
    wt_target *t = build("{\"layers\": [{\"material\": \"gelatin-10\", \"thickness\": \"2 cm\"}, {\"material\": \"water\", "
                         "\"thickness\": \"1 cm\"}, {\"material\": \"gelatin-20\", \"thickness\": \"3 cm\"}]}",
                         NULL);
    CHECK(t && wt__target_material_count(t) == 3 && wt__target_get_kind(t) == WT_TARGET_LAYERS, "three layers");
    if (!t) return;
    CHECK(wt__target_material_index_at(t, wt_v3(-1e-9, 0, 0)) == -1, "air in front of x = 0");
    CHECK(wt__target_material_index_at(t, wt_v3(0, 0.3, -2)) == 0, "the front face belongs to layer 0");
    CHECK(wt__target_material_index_at(t, wt_v3(0.025, 1, 1)) == 1 && wt__target_material_index_at(t, wt_v3(0.0599, 0, 0)) == 2,
          "layer 1 at 2.5 cm, layer 2 at 5.99 cm");
    CHECK(wt__target_material_index_at(t, wt_v3(0.06, 0, 0)) == -1, "air behind the last finite layer");
    CHECK(strcmp(wt__target_material_at(t, wt_v3(0.021, 0, 0))->name, "water") == 0 &&
              wt__target_material_at(t, wt_v3(0.07, 0, 0)) == NULL,
          "material_at");
    CHECK(strcmp(wt__target_region_name(t, 2), "layers/2") == 0 && wt__target_region_name(t, 3) == NULL &&
              wt__target_material(t, 3) == NULL && isnan(wt__target_region_volume(t, 3)),
          "region names; NULL / NaN past the end");
    /* oblique ray: slab crossings at thickness / cos */
    double th = 35 * M_PI / 180;
    wt_vec3 d = wt_v3(cos(th), sin(th), 0), p = wt_v3(0, 0, 0);
    CHECK_REL(wt__target_next_interface(t, p, d), 0.02 / cos(th), 1e-13, "first interface at 2 cm / cos 35 deg");
    CHECK_REL(wt__target_next_interface(t, wt_v3_axpy(0.02 / cos(th), d, p), d), 0.01 / cos(th), 1e-10,
              "from on the interface, the next one (1 cm / cos)");
    CHECK_REL(wt__target_next_interface(t, wt_v3(-0.01, 0, 0), wt_v3(1, 0, 0)), 0.01, 1e-13, "from air: the front face");
    CHECK(isinf(wt__target_next_interface(t, wt_v3(0.01, 0, 0), wt_v3(0, 1, 0))), "parallel to the faces: none");
    CHECK(isinf(wt__target_next_interface(t, wt_v3(0.07, 0, 0), wt_v3(1, 0, 0))), "behind the target, moving away: none");
    CHECK_REL(wt__target_next_interface(t, wt_v3(0.07, 0, 0), wt_v3(-1, 0, 0)), 0.01, 1e-12, "moving back: the back face");
    CHECK_REL(wt__target_entry_distance(t, wt_v3(0.05, 0.01, 0), d), -0.05 / cos(th), 1e-13,
              "entry distance from a point inside (negative)");
    CHECK(isnan(wt__target_entry_distance(t, wt_v3(0.01, 0, 0), wt_v3(0, 0, 1))), "a line within the target: no entry");
    wt_vec3 lo, hi;
    wt__target_bounds(t, &lo, &hi);
    CHECK(lo.x == 0 && fabs(hi.x - 0.06) < 1e-15 && isinf(lo.y) && isinf(hi.z), "bounds of a stack along x");
    check_segments(t, wt_v3(-0.01, 0.002, 0), d, "layers");
    CHECK_ABS(wt__target_clearance(t, wt_v3(0.025, 3, -1)), 0.005, 1e-15, "clearance in a slab: the nearest face (5 mm)");
    CHECK_ABS(wt__target_clearance(t, wt_v3(-0.002, 0, 0)), 0.002, 1e-15, "clearance in front: the front face");
    CHECK_ABS(wt__target_clearance(t, wt_v3(0.07, 0, 0)), 0.01, 1e-15, "clearance behind: the back face");
    check_clearance(t, wt_v3(-0.01, -0.01, -0.01), wt_v3(0.07, 0.01, 0.01), 300, "layers");
    wt_target_segment seg[2];
    size_t n;
    CHECK(wt__target_segments(t, wt_v3(-0.01, 0, 0), wt_v3(1, 0, 0), INFINITY, seg, 2, &n) == WT_ETOOBIG && n == 2 &&
              seg[1].index == 0,
          "segments: cap reached");
    CHECK(wt__target_segments(t, p, d, 0, seg, 2, &n) == WT_EINVAL, "segments: s_max 0 rejected");
    CHECK(wt__target_segments(t, p, d, 0.01, seg, 2, &n) == WT_OK && n == 1 && seg[0].s1 == 0.01, "segments end at s_max");
    wt__target_free(t);

    /* stack along y, target x >= 0: the two-layer target of an along-the-interface flight */
    t = build("{\"layers\": [{\"material\": \"gelatin-10\", \"thickness\": \"2 in\"}, {\"material\": \"gelatin-20\", "
              "\"thickness\": \"2 in\"}], \"stack_direction\": [0, 1, 0], \"first_face\": \"-2 in\"}",
              NULL);
    CHECK(t != NULL, "stack along y");
    if (!t) return;
    CHECK(wt__target_material_index_at(t, wt_v3(0.1, -0.001, 0)) == 0 && wt__target_material_index_at(t, wt_v3(0.1, 0.001, 0)) == 1 &&
              wt__target_material_index_at(t, wt_v3(-0.1, 0.001, 0)) == -1 &&
              wt__target_material_index_at(t, wt_v3(0.1, 0.051, 0)) == -1,
          "stack along y: layers on either side of y = 0, air at x < 0 and past the stack");
    CHECK_REL(wt__target_entry_distance(t, wt_v3(0, 0, 0), wt_v3(1, 0, 0)), 0.0, 1e-12, "flight along the interface enters at x = 0");
    CHECK_ABS(wt__target_next_interface(t, wt_v3(0.01, -0.01, 0), wt_v3(0, 1, 0)), 0.01, 1e-15, "interface at y = 0");
    wt__target_bounds(t, &lo, &hi);
    CHECK(lo.x == 0 && isinf(hi.x), "bounds of a stack along y");
    random_rays(t, wt_v3(-0.02, -0.06, -0.02), wt_v3(0.05, 0.06, 0.02), 300, 2e-4, "stack along y");
    check_clearance(t, wt_v3(-0.02, -0.06, -0.02), wt_v3(0.05, 0.06, 0.02), 300, "stack along y");
    wt__target_free(t);

    /* a tilted stack against the march */
    t = build("{\"layers\": [{\"material\": \"gelatin-10\", \"thickness\": \"4 mm\"}, {\"material\": \"water\", "
              "\"thickness\": \"3 mm\"}, {\"material\": \"gelatin-20\"}], \"stack_direction\": [2, 1, 1]}",
              NULL);
    if (t) random_rays(t, wt_v3(-0.01, -0.01, -0.01), wt_v3(0.02, 0.02, 0.02), 300, 2e-4, "tilted stack");
    wt__target_free(t);
}

/* ---- inclusions -------------------------------------------------------------------------- */

static void test_inclusions(void)
{
    wt_target *t = build(
        "{\"layers\": [{\"material\": \"gelatin-20\", \"thickness\": \"10 cm\"}], \"inclusions\": ["
        "{\"shape\": \"sphere\", \"material\": \"water\", \"center\": [\"3 cm\", \"1 cm\", 0], \"radius\": \"1 cm\"},"
        "{\"shape\": \"cylinder\", \"material\": \"water\", \"center\": [\"6 cm\", 0, \"-1 cm\"], \"diameter\": \"1.2 cm\","
        " \"length\": \"4 cm\", \"axis\": [0, 1, 1]},"
        "{\"shape\": \"ellipsoid\", \"material\": \"blood\", \"center\": [\"4 cm\", \"-2.5 cm\", \"2 cm\"],"
        " \"semi_axes\": [\"1.5 cm\", \"0.8 cm\", \"0.5 cm\"], \"axes\": [[1, 1, 0], [-1, 1, 0.5]]}]}",
        NULL);
    CHECK(t && wt__target_material_count(t) == 4, "three inclusions in a slab");
    if (!t) return;
    double want[4] = {0}, vs = 4.0 / 3.0 * M_PI * 1e-6, vc = M_PI * 0.006 * 0.006 * 0.04,
           ve = 4.0 / 3.0 * M_PI * 0.015 * 0.008 * 0.005;
    want[1] = vs;
    want[2] = vc;
    want[3] = ve;
    CHECK_REL(wt__target_region_volume(t, 1), vs, 1e-14, "sphere volume 4/3 pi r^3");
    CHECK_REL(wt__target_region_volume(t, 2), vc, 1e-14, "cylinder volume pi r^2 L");
    CHECK_REL(wt__target_region_volume(t, 3), ve, 1e-14, "ellipsoid volume 4/3 pi abc");
    CHECK(isinf(wt__target_region_volume(t, 0)), "an unbounded layer has infinite volume");
    /* box around the inclusions, inside the slab: the slab's share is box minus inclusions */
    wt_vec3 lo = wt_v3(0.0, -0.045, -0.035), hi = wt_v3(0.085, 0.03, 0.035);
    want[0] = (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z) - vs - vc - ve;
    mc_volumes(t, lo, hi, 4000000, want, "inclusions");
    CHECK(strcmp(wt__target_region_name(t, 1), "inclusions/0") == 0 &&
              strcmp(wt__target_material_at(t, wt_v3(0.03, 0.01, 0))->name, "water") == 0,
          "inclusion 0 is water at its centre");
    /* closed-form ray against the sphere: from (0, 1 cm, 0.5 cm) along x, chord at y-offset 0, z-offset 0.5 cm */
    double zoff = 0.005, half = sqrt(0.01 * 0.01 - zoff * zoff);
    wt_vec3 p = wt_v3(0, 0.01, zoff), d = wt_v3(1, 0, 0);
    CHECK_REL(wt__target_next_interface(t, p, d), 0.03 - half, 1e-13, "ray into the sphere at 3 cm - sqrt(r^2 - z^2)");
    CHECK_REL(wt__target_next_interface(t, wt_v3_axpy(0.03 - half, d, p), d), 2 * half, 1e-10, "chord of the sphere");
    /* a layer face inside an inclusion is no interface */
    wt__target_free(t);
    t = build("{\"layers\": [{\"material\": \"gelatin-20\", \"thickness\": \"3 cm\"}, {\"material\": \"gelatin-10\"}],"
              " \"inclusions\": [{\"shape\": \"sphere\", \"material\": \"water\", \"center\": [\"3 cm\", 0, 0], \"radius\": \"1 cm\"}]}",
              NULL);
    if (t) {
        CHECK_REL(wt__target_next_interface(t, wt_v3(0.021, 0, 0), wt_v3(1, 0, 0)), 0.019, 1e-12,
                  "the layer face inside a sphere is skipped: next is the sphere's far side");
        check_segments(t, wt_v3(0, 0.002, 0.001), wt_v3_unit(wt_v3(1, 0.1, 0)), "layers + inclusion");
        random_rays(t, wt_v3(0, -0.015, -0.015), wt_v3(0.06, 0.015, 0.015), 400, 1e-4, "layers + sphere");
        check_clearance(t, wt_v3(0, -0.015, -0.015), wt_v3(0.06, 0.015, 0.015), 400, "layers + sphere");
    }
    wt__target_free(t);
    t = build(
        "{\"layers\": [{\"material\": \"gelatin-20\"}], \"inclusions\": ["
        "{\"shape\": \"cylinder\", \"material\": \"water\", \"center\": [\"3 cm\", 0, 0], \"radius\": \"0.5 cm\","
        " \"length\": \"3 cm\", \"axis\": [1, 2, 3]},"
        "{\"shape\": \"ellipsoid\", \"material\": \"blood\", \"center\": [\"3 cm\", \"2.5 cm\", 0],"
        " \"semi_axes\": [\"1 cm\", \"0.6 cm\", \"0.3 cm\"], \"axes\": [[0, 1, 1], [0, -1, 1]]}]}",
        NULL);
    if (t) {
        random_rays(t, wt_v3(0.005, -0.02, -0.02), wt_v3(0.05, 0.04, 0.02), 1000, 1e-4, "cylinder + ellipsoid");
        check_clearance(t, wt_v3(0.005, -0.02, -0.02), wt_v3(0.05, 0.04, 0.02), 1000, "cylinder + ellipsoid");
        CHECK_REL(wt__target_clearance(t, wt_v3(0.03, 0.045, 0)), 0.045 - 0.025 - 0.01, 1e-10,
                  "clearance outside an inclusion's bounding sphere: the sphere's distance");
    }
    wt__target_free(t);
}

/* ---- left ventricle ---------------------------------------------------------------------- */

typedef struct disc_p {
    double a, c;
} disc_p;
static double disc_area(double z, void *u)
{
    const disc_p *d = u;
    return M_PI * d->a * d->a * (1 - z * z / (d->c * d->c));
}
/* Independent volume of a spheroid cut at height h: adaptive quadrature of the disc areas. */
static double cut_volume(double a, double c, double h)
{
    disc_p d = {a, c};
    gsl_function F = {disc_area, &d};
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(100);
    double v = NAN, e;
    gsl_integration_qag(&F, -c, h, 0, 1e-13, 100, GSL_INTEG_GAUSS21, w, &v, &e);
    gsl_integration_workspace_free(w);
    return v;
}

static void test_lv(void)
{
    wt_target *t = build("{\"model\": \"left_ventricle\"}", NULL);
    CHECK(t && wt__target_material_count(t) == 4 && wt__target_get_kind(t) == WT_TARGET_LEFT_VENTRICLE,
          "left ventricle: four regions");
    if (!t) return;
    const char *names[] = {"pericardium", "free_wall", "cavity", "septum"};
    const char *mats[] = {"pericardium", "myocardium", "blood", "myocardium"};
    int ok = 1;
    for (int i = 0; i < 4; i++)
        ok &= strcmp(wt__target_region_name(t, (size_t)i), names[i]) == 0 && strcmp(wt__target_material(t, (size_t)i)->name, mats[i]) == 0;
    CHECK(ok, "regions pericardium, free_wall, cavity, septum of pericardium, myocardium, blood, myocardium");
    /* along the x axis from the origin: 1.5, 10, 48, 10, 1.5 mm (defaults) */
    double want[] = {0.0015, 0.0115, 0.0595, 0.0695, 0.071};
    int want_idx[] = {0, 1, 2, 3, 0, -1};
    wt_vec3 p = wt_v3(0, 0, 0), d = wt_v3(1, 0, 0);
    double s = 0;
    ok = wt__target_material_index_at(t, wt_v3(1e-9, 0, 0)) == 0 && wt__target_material_index_at(t, wt_v3(-1e-9, 0, 0)) == -1;
    for (int i = 0; i < 5; i++) {
        s += wt__target_next_interface(t, wt_v3_axpy(s, d, p), d);
        ok &= fabs(s - want[i]) < 1e-12;
        ok &= wt__target_material_index_at(t, wt_v3_axpy(s + 1e-7, d, p)) == want_idx[i + 1];
    }
    ok &= isinf(wt__target_next_interface(t, wt_v3_axpy(s, d, p), d));
    CHECK(ok, "x axis: pericardium, free wall, cavity (48 mm), septum, pericardium at the closed-form depths, then air");
    CHECK_ABS(wt__target_entry_distance(t, wt_v3(-0.05, 0, 0), d), 0.05, 1e-15, "entry at the origin from 5 cm in front");
    /* volumes: closed form in the target vs independent disc integration */
    double ac = 0.024, cc = 0.085 / 1.5, h = 0.5 * cc, am = ac + 0.01, cm = cc + 0.008, ap = am + 0.0015,
           cp = cm + 0.0015;
    double v0 = cut_volume(ac, cc, h), v1 = cut_volume(am, cm, h), v2 = cut_volume(ap, cp, h);
    CHECK_REL(wt__target_region_volume(t, 2), v0, 1e-9, "cavity volume %.4g mL (disc integration)", v0 * 1e6);
    CHECK(v0 * 1e6 > 100 && v0 * 1e6 < 130, "default cavity volume %.1f mL inside the normal male EDV range", v0 * 1e6);
    CHECK_REL(wt__target_region_volume(t, 0), v2 - v1, 1e-9, "pericardium volume");
    CHECK_REL(wt__target_region_volume(t, 1) + wt__target_region_volume(t, 3), v1 - v0, 1e-9, "myocardium volume");
    CHECK_REL(wt__target_region_volume(t, 3) / (v1 - v0), 1.0 / 3.0, 1e-12, "septum: a third (120 deg) of the myocardium");
    double mass_g = (v1 - v0) * 1081 * 1e3;
    CHECK(mass_g > 88 && mass_g < 224, "default myocardial mass %.0f g inside the normal male LV mass range 88-224 g", mass_g);
    wt_vec3 lo, hi;
    wt__target_bounds(t, &lo, &hi);
    CHECK_ABS(lo.x, 0, 1e-15, "bounds start at the impact point");
    CHECK_ABS(hi.z, h, 1e-15, "bounds end at the base plane");
    double vols[4] = {v2 - v1, 2.0 / 3.0 * (v1 - v0), v0, 1.0 / 3.0 * (v1 - v0)};
    mc_volumes(t, lo, hi, 4000000, vols, "left ventricle");
    /* the septal sector: azimuth +-60 deg about the far side, at mid-wall */
    double rmid = ac + 0.005, xc = ap;
    CHECK(wt__target_material_index_at(t, wt_v3(xc + rmid * cos(59.9 * M_PI / 180), rmid * sin(59.9 * M_PI / 180), 0)) == 3 &&
              wt__target_material_index_at(t, wt_v3(xc + rmid * cos(60.1 * M_PI / 180), -rmid * sin(60.1 * M_PI / 180), 0)) == 1,
          "septum ends at +-60 deg");
    CHECK(wt__target_material_index_at(t, wt_v3(xc, 0, h - 1e-6)) == 2 && wt__target_material_index_at(t, wt_v3(xc, 0, h + 1e-6)) == -1,
          "the cavity opens at the base plane");
    CHECK(wt__target_material_index_at(t, wt_v3(xc, 0, -cc - 0.004)) == 3 || wt__target_material_index_at(t, wt_v3(xc, 0, -cc - 0.004)) == 1,
          "myocardium at the apex");
    CHECK(wt__target_material_index_at(t, wt_v3(xc, 0, -cm - 0.001)) == 0 && wt__target_material_index_at(t, wt_v3(xc, 0, -cp - 1e-6)) == -1,
          "pericardium beyond the apex, then air");
    random_rays(t, lo, hi, 2000, 1e-4, "left ventricle");
    check_clearance(t, lo, hi, 2000, "left ventricle");
    CHECK_ABS(wt__target_clearance(t, wt_v3(xc, 0, 0)), ac, 1e-15, "clearance at the cavity's centre: its radius");
    check_segments(t, wt_v3(-0.01, 0.005, 0.01), wt_v3_unit(wt_v3(1, 0.2, -0.1)), "left ventricle");
    /* the far side of a sector plane (the other half-plane) is no interface */
    double s1 = wt__target_next_interface(t, wt_v3(xc - 0.01, -0.02, 0.001), wt_v3(0, 1, 0));
    CHECK(s1 > 0 && wt__target_material_index_at(t, wt_v3(xc - 0.01, -0.02 + s1 + 1e-9, 0.001)) !=
                        wt__target_material_index_at(t, wt_v3(xc - 0.01, -0.02 + s1 - 1e-9, 0.001)),
          "a crossing reported in the cavity is a real change");
    wt__target_free(t);

    /* impact above the equator: the origin is on the outer surface, the line along x enters there */
    t = build("{\"model\": \"left_ventricle\", \"impact_height\": \"2 cm\", \"outer_diameter\": \"70 mm\", "
              "\"outer_length\": \"95 mm\", \"truncation\": 0.4}",
              NULL);
    CHECK(t != NULL, "ventricle from outer dimensions, impact 2 cm above the equator");
    if (t) {
        CHECK_ABS(wt__target_entry_distance(t, wt_v3(-0.02, 0, 0), wt_v3(1, 0, 0)), 0.02, 1e-12, "the x axis enters at the origin");
        wt__target_bounds(t, &lo, &hi);
        CHECK_ABS(hi.x - lo.x, 0.070, 1e-12, "outer diameter 70 mm");
        CHECK_ABS(hi.z - lo.z, 0.095, 1e-12, "outer length 95 mm (apex to base plane)");
        wt_vec3 dd = wt_v3_unit(wt_v3(1, 0.3, -0.2));
        double e = wt__target_entry_distance(t, wt_v3(0, 0.003, 0.001), dd);
        wt_vec3 q = wt_v3_axpy(e, dd, wt_v3(0, 0.003, 0.001));
        CHECK(isfinite(e) && wt__target_material_index_at(t, wt_v3_axpy(-1e-9, dd, q)) == -1 &&
                  wt__target_material_index_at(t, wt_v3_axpy(1e-9, dd, q)) == 0,
              "oblique entry point: air before, pericardium after");
        CHECK(isnan(wt__target_entry_distance(t, wt_v3(0, 0.2, 0), wt_v3(1, 0, 0))), "a line that misses: NaN");
        CHECK(isnan(wt__target_entry_distance(t, wt_v3(0.03, 0, 0.2), wt_v3(1, 0, 0))), "a line above the base plane: NaN");
        random_rays(t, lo, hi, 1000, 1e-4, "ventricle, outer form");
    }
    wt__target_free(t);
}

/* ---- voxels ------------------------------------------------------------------------------ */

static void test_voxels(void)
{
    enum { N = 24 };
    static unsigned char cells[N * N * N];
    double sp = 0.001, ox = 0, oy = -0.012, oz = -0.012;
    size_t count[3] = {0};
    for (int k = 0; k < N; k++)
        for (int j = 0; j < N; j++)
            for (int i = 0; i < N; i++) {
                double x = ox + (i + 0.5) * sp - 0.012, y = oy + (j + 0.5) * sp, z = oz + (k + 0.5) * sp;
                double r = sqrt(x * x + y * y + z * z);
                unsigned char v = r < 0.006 ? 7 : r < 0.010 ? 3 : 0;
                cells[i + N * (j + N * k)] = v;
                count[v == 7 ? 1 : v == 3 ? 0 : 2]++;
            }
    char *b64 = wt_base64_encode(cells, sizeof cells);
    size_t len = strlen(b64) + 400;
    char *json = malloc(len);
    snprintf(json, len,
             "{\"voxels\": {\"dimensions\": [%d, %d, %d], \"spacing\": [\"1 mm\", \"1 mm\", \"1 mm\"], "
             "\"materials\": [{\"value\": 3, \"material\": \"myocardium\"}, {\"value\": 7, \"material\": \"blood\"}], "
             "\"data\": \"%s\"}}",
             N, N, N, b64);
    free(b64);
    wt_target_spec spec;
    wt_target *t = build(json, &spec);
    free(json);
    CHECK(t && wt__target_material_count(t) == 2, "voxel grid with two materials");
    if (!t) {
        wt__target_spec_clear(&spec);
        return;
    }
    CHECK_REL(wt__target_region_volume(t, 0), (double)count[0] * 1e-9, 1e-12, "voxel region volume = count x cell");
    CHECK(strcmp(wt__target_region_name(t, 1), "voxels/7") == 0, "region named by its voxel value");
    wt_vec3 lo, hi;
    wt__target_bounds(t, &lo, &hi);
    CHECK(fabs(lo.x) < 1e-15 && fabs(lo.y + 0.012) < 1e-15 && fabs(hi.z - 0.012) < 1e-15,
          "default origin: front face at x = 0, centred on the x axis");
    mc_volumes(t, lo, hi, 2000000, NULL, "voxels");
    /* along the x axis through the centre plane y = z = 0.5 mm: faces at whole millimetres */
    wt_vec3 p = wt_v3(-0.005, 0.0005, 0.0005), d = wt_v3(1, 0, 0);
    double s = wt__target_next_interface(t, p, d);
    double x_first = 0;
    for (int i = 0; i < N; i++) {
        double x = (i + 0.5) * sp - 0.012, r = sqrt(x * x + 2 * 0.0005 * 0.0005);
        if (r < 0.010) {
            x_first = i * sp;
            break;
        }
    }
    CHECK_ABS(s, 0.005 + x_first, 1e-12, "first voxel interface on the axis at %.0f mm", x_first * 1e3);
    random_rays(t, wt_v3(-0.005, -0.015, -0.015), wt_v3(0.03, 0.015, 0.015), 1000, 5e-5, "voxels");
    check_clearance(t, wt_v3(-0.005, -0.015, -0.015), wt_v3(0.03, 0.015, 0.015), 1000, "voxels");
    check_segments(t, wt_v3(-0.002, 0.0013, -0.0007), wt_v3_unit(wt_v3(1, 0.05, 0.02)), "voxels");
    double e = wt__target_entry_distance(t, wt_v3(-0.01, 0.0005, 0.0005), d);
    CHECK_ABS(e, 0.01 + x_first, 1e-12, "voxel entry at the first cell of material");
    CHECK(isnan(wt__target_entry_distance(t, wt_v3(0, 0.05, 0), d)), "a line missing the grid: NaN");
    CHECK(isnan(wt__target_entry_distance(t, wt_v3(0, 0.0115, 0.0115), d)), "a line through air cells only: NaN");
    /* deep copy of the spec: the copy builds the same field after the original is freed */
    wt_target_spec copy;
    CHECK(wt__target_spec_copy(&copy, &spec) == WT_OK && copy.voxels != spec.voxels &&
              copy.voxels->data != spec.voxels->data,
          "spec copy owns its grid");
    wt__target_spec_clear(&spec);
    CHECK(spec.voxels == NULL, "clear frees the grid");
    wt_target *t2 = NULL;
    wt_error err = {0};
    CHECK(wt__target_create(&copy, &t2, &err) == WT_OK &&
              wt__target_material_index_at(t2, wt_v3(0.012, 0.0005, 0.0005)) ==
                  wt__target_material_index_at(t, wt_v3(0.012, 0.0005, 0.0005)),
          "the copy builds the same field");
    wt__target_free(t2);
    wt__target_spec_clear(&copy);
    wt__target_free(t);
}

/* The default ventricle sampled at the centres of 1 mm cells: the grid and the analytic
 * field agree on volumes (to the cell size) and on the interfaces along the flight axis (to
 * a cell), through independent code (quadrics against the cell walk). */
static void test_voxelised_lv(void)
{
    wt_target *lv = build("{\"model\": \"left_ventricle\"}", NULL);
    if (!lv) return;
    wt_vec3 lo, hi;
    wt__target_bounds(lv, &lo, &hi);
    const double h = 0.001;
    size_t n[3] = {(size_t)ceil((hi.x - lo.x) / h), (size_t)ceil((hi.y - lo.y) / h), (size_t)ceil((hi.z - lo.z) / h)};
    size_t cells = n[0] * n[1] * n[2];
    unsigned char *v = malloc(cells);
    for (size_t k = 0; k < n[2]; k++)
        for (size_t j = 0; j < n[1]; j++)
            for (size_t i = 0; i < n[0]; i++) {
                wt_vec3 c = wt_v3(lo.x + (i + 0.5) * h, lo.y + (j + 0.5) * h, lo.z + (k + 0.5) * h);
                v[i + n[0] * (j + n[1] * k)] = (unsigned char)(wt__target_material_index_at(lv, c) + 1);
            }
    char *b64 = wt_base64_encode(v, cells);
    free(v);
    size_t len = strlen(b64) + 1024;
    char *json = malloc(len);
    snprintf(json, len,
             "{\"voxels\": {\"dimensions\": [%zu, %zu, %zu], \"spacing\": [%g, %g, %g], \"origin\": [%.17g, %.17g, %.17g], "
             "\"materials\": [{\"value\": 1, \"material\": \"pericardium\"}, {\"value\": 2, \"material\": \"myocardium\"}, "
             "{\"value\": 3, \"material\": \"blood\"}, {\"value\": 4, \"material\": \"myocardium\"}], \"data\": \"%s\"}}",
             n[0], n[1], n[2], h, h, h, lo.x, lo.y, lo.z, b64);
    free(b64);
    wt_target *vx = build(json, NULL);
    free(json);
    CHECK(vx != NULL, "the ventricle voxelised at 1 mm (%zu cells)", cells);
    if (!vx) {
        wt__target_free(lv);
        return;
    }
    static const double tol[4] = {0.05, 0.02, 0.01, 0.02}; /* the 1.5 mm pericardium is barely resolved */
    for (size_t r = 0; r < 4; r++)
        CHECK_REL(wt__target_region_volume(vx, r), wt__target_region_volume(lv, r), tol[r],
                  "voxelised %s: volume %+.2f%% from the closed form (tolerance %.0f%%)", wt__target_region_name(lv, r),
                  100 * (wt__target_region_volume(vx, r) / wt__target_region_volume(lv, r) - 1), tol[r] * 100);
    /* along the flight axis (y = z = 0.3 mm, off the cell faces) */
    wt_vec3 p = wt_v3(-0.005, 0.0003, 0.0003), d = wt_v3(1, 0, 0);
    wt_target_segment sa[16], sv[16];
    size_t na = 0, nv = 0;
    wt__target_segments(lv, p, d, INFINITY, sa, 16, &na);
    wt__target_segments(vx, p, d, INFINITY, sv, 16, &nv);
    int ok = na == nv;
    double worst = 0;
    for (size_t i = 0; ok && i < na; i++) {
        ok &= sa[i].index == sv[i].index;
        if (i > 0) worst = fmax(worst, fabs(sa[i].s0 - sv[i].s0));
    }
    CHECK(ok && worst <= h, "voxelised ventricle: same %zu segments along the axis, interfaces within a cell (worst %.2f mm)",
          na, worst * 1e3);
    wt__target_free(vx);
    wt__target_free(lv);
}

/* ---- threads, JSON, construction errors --------------------------------------------------- */

typedef struct job {
    const wt_target *t;
    unsigned long sum;
} job;

static void *worker(void *arg)
{
    job *j = arg;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 5);
    j->sum = 0;
    for (int i = 0; i < 200000; i++) {
        wt_vec3 p = wt_v3(urand(r, 0, 0.08), urand(r, -0.04, 0.04), urand(r, -0.07, 0.03));
        j->sum = j->sum * 31 + (unsigned long)(wt__target_material_index_at(j->t, p) + 1);
        if (i % 100 == 0) j->sum += (unsigned long)(1e6 * fmin(1.0, wt__target_next_interface(j->t, p, wt_v3(1, 0, 0))));
    }
    gsl_rng_free(r);
    return NULL;
}

static void test_threads_and_json(void)
{
    wt_target *t = build("{\"model\": \"left_ventricle\"}", NULL);
    if (!t) return;
    job one = {t, 0}, a = {t, 0}, b = {t, 0};
    worker(&one);
    pthread_t ta, tb;
    pthread_create(&ta, NULL, worker, &a);
    pthread_create(&tb, NULL, worker, &b);
    pthread_join(ta, NULL);
    pthread_join(tb, NULL);
    CHECK(a.sum == one.sum && b.sum == one.sum, "two threads querying one field get the single-thread answers");
    json_t *j = wt__target_regions_json(t);
    CHECK(json_array_size(j) == 4 &&
              strcmp(json_string_value(json_object_get(json_array_get(j, 2), "material")), "blood") == 0 &&
              json_is_true(json_object_get(json_array_get(j, 2), "fluid")) &&
              fabs(json_real_value(json_object_get(json_array_get(j, 2), "volume_m3")) - wt__target_region_volume(t, 2)) == 0,
          "regions JSON: cavity of blood, fluid, with its volume");
    json_decref(j);
    wt__target_free(t);
    t = build("{\"layers\": [{\"material\": \"water\"}]}", NULL);
    j = t ? wt__target_regions_json(t) : NULL;
    CHECK(j && json_is_null(json_object_get(json_array_get(j, 0), "volume_m3")), "an unbounded layer's volume is null");
    json_decref(j);
    wt__target_free(t);

    wt_target_spec spec;
    wt__target_spec_default(&spec);
    wt_error err = {0};
    CHECK(wt__target_create(&spec, &t, &err) == WT_OK && wt__target_material_index_at(t, wt_v3(1, 2, 3)) == 0 &&
              strcmp(wt__target_material(t, 0)->name, "gelatin-20") == 0,
          "the default spec: semi-infinite 20%% gelatin");
    wt__target_free(t);
    memset(&spec, 0, sizeof spec); /* built by hand: a zero stack direction means +x */
    spec.n_layers = 1;
    spec.layers[0].material = *wt_material_find("water");
    spec.layers[0].thickness = 0.02;
    CHECK(wt__target_create(&spec, &t, &err) == WT_OK && wt__target_material_index_at(t, wt_v3(0.01, 0, 0)) == 0 &&
              wt__target_material_index_at(t, wt_v3(0.03, 0, 0)) == -1,
          "a zeroed spec with one layer: a slab along x");
    wt__target_free(t);
    spec.n_layers = 0;
    CHECK(wt__target_create(&spec, &t, &err) == WT_EINVAL && t == NULL && strcmp(err.path, "/target/layers") == 0,
          "create rejects a spec without layers");
    wt__target_spec_default(&spec);
    spec.stack_direction[0] = -1;
    wt_error_clear(&err);
    CHECK(wt__target_create(&spec, &t, &err) == WT_EINVAL, "create rejects a stack pointing out of the target");
    memset(&spec, 0, sizeof spec);
    spec.kind = WT_TARGET_LEFT_VENTRICLE;
    wt_error_clear(&err);
    CHECK(wt__target_create(&spec, &t, &err) == WT_EINVAL, "create rejects zero ventricle dimensions");
    spec.kind = WT_TARGET_VOXELS;
    wt_error_clear(&err);
    CHECK(wt__target_create(&spec, &t, &err) == WT_EINVAL, "create rejects a voxel target without a grid");
    spec.kind = (wt_target_kind)9;
    wt_error_clear(&err);
    CHECK(wt__target_create(&spec, &t, &err) == WT_EINVAL, "create rejects an unknown kind");
    wt__target_free(NULL);
    wt__target_spec_clear(NULL);
}

int main(void)
{
    test_layers();
    test_inclusions();
    test_lv();
    test_voxels();
    test_voxelised_lv();
    test_threads_and_json();
    return check_done();
}
