/* bench_target.c - cost of the target material field's queries, which the 6-DOF engine makes
 * for every surface element at every right-hand-side evaluation (material at a point) and at
 * event location (distance to the next interface).
 *
 * Each row times a loop over 4096 fixed points spread over the target's interesting region
 * (random directions for the ray queries), median of repeated runs, as ns per query, and the
 * ratio to the baseline of the same invocation: the one-slab target's point query. The
 * "per RHS" column is 2000 point queries (a 2000-element body); the clearance query lets an
 * engine replace them by one when the body's bounding sphere fits inside a region. Prints a
 * markdown section.
 */
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bench.h"
#include "mesh_parse.h"
#include "target_case.h"

#define NPTS 4096
#define RUNS 9

static volatile double sink;

static wt_target *build(const char *json)
{
    json_t *sec = json_loads(json, 0, NULL);
    wt_error err = {0};
    wt_parser p;
    wt__parser_init(&p, &err);
    wt_target_spec spec;
    memset(&spec, 0, sizeof spec);
    wt_target *t = NULL;
    if (!sec || wt__target_spec_parse(&p, sec, NULL, &spec) != WT_OK || wt__target_create(&spec, &t, &err) != WT_OK)
        fprintf(stderr, "bench_target: %s: %s\n", err.path, err.message);
    wt__target_spec_clear(&spec);
    json_decref(sec);
    return t;
}

typedef struct row {
    const char *name;
    wt_target *t;
    wt_vec3 lo, hi;
} row;

static double time_points(const wt_target *t, const wt_vec3 *p, int reps)
{
    double t0 = bench_now();
    long acc = 0;
    for (int r = 0; r < reps; r++)
        for (int i = 0; i < NPTS; i++) acc += wt__target_material_index_at(t, p[i]);
    sink = (double)acc;
    return (bench_now() - t0) / ((double)reps * NPTS);
}

static double time_clearance(const wt_target *t, const wt_vec3 *p, int reps)
{
    double t0 = bench_now(), acc = 0;
    for (int r = 0; r < reps; r++)
        for (int i = 0; i < NPTS; i++) acc += wt__target_clearance(t, p[i]);
    sink = acc;
    return (bench_now() - t0) / ((double)reps * NPTS);
}

static double time_rays(const wt_target *t, const wt_vec3 *p, const wt_vec3 *d, int reps)
{
    double t0 = bench_now(), acc = 0;
    for (int r = 0; r < reps; r++)
        for (int i = 0; i < NPTS; i++) acc += wt__target_next_interface(t, p[i], d[i]);
    sink = acc;
    return (bench_now() - t0) / ((double)reps * NPTS);
}

/* A 48^3 grid of 1 mm cells: a voxelised spherical shell of myocardium around blood. */
static const char *voxel_json(void)
{
    static unsigned char cells[48 * 48 * 48];
    static char json[200000];
    for (int k = 0; k < 48; k++)
        for (int j = 0; j < 48; j++)
            for (int i = 0; i < 48; i++) {
                double x = i - 23.5, y = j - 23.5, z = k - 23.5, rr = sqrt(x * x + y * y + z * z);
                cells[i + 48 * (j + 48 * k)] = rr < 12 ? 2 : rr < 22 ? 1 : 0;
            }
    char *b = wt_base64_encode(cells, sizeof cells);
    snprintf(json, sizeof json,
             "{\"voxels\": {\"dimensions\": [48, 48, 48], \"spacing\": [0.001, 0.001, 0.001], \"materials\": "
             "[{\"value\": 1, \"material\": \"myocardium\"}, {\"value\": 2, \"material\": \"blood\"}], \"data\": \"%s\"}}",
             b ? b : "");
    free(b);
    return json;
}

int main(void)
{
    char incl64[16384];
    size_t used = (size_t)snprintf(incl64, sizeof incl64, "{\"layers\": [{\"material\": \"gelatin-20\"}], \"inclusions\": [");
    for (int i = 0; i < 64; i++)
        used += (size_t)snprintf(incl64 + used, sizeof incl64 - used,
                                 "%s{\"shape\": \"sphere\", \"material\": \"water\", \"center\": [%g, %g, %g], \"radius\": 0.004}",
                                 i ? ", " : "", 0.01 + 0.01 * (i % 4), -0.015 + 0.01 * (i / 4 % 4), -0.015 + 0.01 * (i / 16));
    snprintf(incl64 + used, sizeof incl64 - used, "]}");
    row rows[] = {
        {"one semi-infinite slab (baseline)", build("{\"layers\": [{\"material\": \"gelatin-20\"}]}"), {-0.01, -0.05, -0.05}, {0.1, 0.05, 0.05}},
        {"8 slabs", build("{\"layers\": [{\"material\": \"gelatin-10\", \"thickness\": 0.01}, {\"material\": \"gelatin-20\", \"thickness\": 0.01},"
                          "{\"material\": \"gelatin-10\", \"thickness\": 0.01}, {\"material\": \"gelatin-20\", \"thickness\": 0.01},"
                          "{\"material\": \"gelatin-10\", \"thickness\": 0.01}, {\"material\": \"gelatin-20\", \"thickness\": 0.01},"
                          "{\"material\": \"gelatin-10\", \"thickness\": 0.01}, {\"material\": \"water\"}]}"),
         {-0.01, -0.05, -0.05}, {0.1, 0.05, 0.05}},
        {"slab + 3 inclusions", build("{\"layers\": [{\"material\": \"gelatin-20\"}], \"inclusions\": ["
                                      "{\"shape\": \"sphere\", \"material\": \"water\", \"center\": [0.03, 0.01, 0], \"radius\": 0.01},"
                                      "{\"shape\": \"cylinder\", \"material\": \"water\", \"center\": [0.06, 0, 0], \"radius\": 0.005, \"length\": 0.05, \"axis\": [0, 0, 1]},"
                                      "{\"shape\": \"ellipsoid\", \"material\": \"blood\", \"center\": [0.04, -0.025, 0.01], \"semi_axes\": [0.015, 0.008, 0.005]}]}"),
         {0, -0.04, -0.03}, {0.08, 0.03, 0.03}},
        {"slab + 64 spheres", build(incl64), {0, -0.02, -0.02}, {0.05, 0.02, 0.03}},
        {"left ventricle", build("{\"model\": \"left_ventricle\"}"), {0, -0.036, -0.066}, {0.071, 0.036, 0.029}},
        {"voxel grid 48^3", build(voxel_json()), {0, -0.024, -0.024}, {0.048, 0.024, 0.024}},
    };
    int nrows = (int)(sizeof rows / sizeof rows[0]);
    static wt_vec3 pts[sizeof rows / sizeof rows[0]][NPTS], dirs[NPTS];
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 1);
    for (int k = 0; k < nrows; k++) {
        if (!rows[k].t) return 1;
        for (int i = 0; i < NPTS; i++) {
            wt_vec3 lo = rows[k].lo, hi = rows[k].hi;
            pts[k][i] = wt_v3(lo.x + (hi.x - lo.x) * gsl_rng_uniform(r), lo.y + (hi.y - lo.y) * gsl_rng_uniform(r),
                              lo.z + (hi.z - lo.z) * gsl_rng_uniform(r));
        }
    }
    for (int i = 0; i < NPTS; i++)
        dirs[i] = wt_v3_unit(wt_v3(gsl_rng_uniform(r) - 0.5, gsl_rng_uniform(r) - 0.5, gsl_rng_uniform(r) - 0.5));
    gsl_rng_free(r);
    double tp[8][RUNS], tr[8][RUNS], tc[8][RUNS];
    for (int run = 0; run < RUNS; run++)
        for (int k = 0; k < nrows; k++) {
            tp[k][run] = time_points(rows[k].t, pts[k], 200);
            tr[k][run] = time_rays(rows[k].t, pts[k], dirs, 20);
            tc[k][run] = time_clearance(rows[k].t, pts[k], 100);
        }
    double base = 0;
    printf("## Target material field (bench/bench_target.c)\n\n"
           "Point query `wt__target_material_index_at` and ray query `wt__target_next_interface` over %d fixed points in "
           "each target's region (random directions for rays), median of %d runs; ratios to the one-slab point query. "
           "\"Per RHS\" is 2000 point queries, the surface elements of one right-hand-side evaluation; "
           "`wt__target_clearance` (a lower bound of the distance to the nearest interface) lets an engine make one "
           "query instead when the body's bounding sphere fits.\n\n"
           "| target | point query | ratio | per RHS (2000 points) | clearance | next interface | ratio |\n"
           "|---|---|---|---|---|---|---|\n",
           NPTS, RUNS);
    for (int k = 0; k < nrows; k++) {
        double mp = bench_median(tp[k], RUNS), mr = bench_median(tr[k], RUNS), mc = bench_median(tc[k], RUNS);
        if (k == 0) base = mp;
        printf("| %s | %.1f ns | %.1f | %.1f us | %.1f ns | %.0f ns | %.0f |\n", rows[k].name, mp * 1e9, mp / base,
               2000 * mp * 1e6, mc * 1e9, mr * 1e9, mr / base);
        wt__target_free(rows[k].t);
    }
    printf("\n");
    return 0;
}
