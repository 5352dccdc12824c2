/* bench_body.c - cost of building projectile bodies (mass properties + surface elements) at
 * 2,000 and 8,000 elements, and of one pass of a retardation-like law over the elements (what
 * the 6-DOF right-hand side does per evaluation). Prints one markdown section: median of
 * repeated runs, and each row's ratio to the baseline row (sphere, 2,000 elements) measured in
 * the same invocation. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "body.h"
#include <wt/units.h>

#define REPS 31

typedef struct row {
    const char *name;
    wt_body_spec spec;
} row;

static wt_body_spec base_spec(wt_shape shape, double D, double L, long n)
{
    wt_body_spec s;
    memset(&s, 0, sizeof s);
    s.shape = shape;
    s.diameter = D;
    s.length = L;
    s.density = 7850;
    s.mass = NAN;
    s.short_length = NAN;
    s.surface_elements = n;
    return s;
}

/* one pass of dF = -(dS)(α + β v_n + γ v_n^2) n over elements with v_n > 0, with the moment */
static double element_pass(const wt_body *b, wt_vec3 v, wt_vec3 w)
{
    const wt_surface_element *el;
    size_t n = wt__body_elements(b, &el);
    wt_vec3 F = wt_v3(0, 0, 0), M = wt_v3(0, 0, 0);
    for (size_t i = 0; i < n; i++) {
        double vn = wt_v3_dot(wt_v3_add(v, wt_v3_cross(w, el[i].r)), el[i].n);
        if (vn <= 0) continue;
        double p = el[i].area * (4.0e4 + 50.0 * vn + 0.05 * vn * vn);
        F = wt_v3_axpy(-p, el[i].n, F);
        M = wt_v3_axpy(-p, el[i].rxn, M);
    }
    return F.x + F.y + F.z + M.x + M.y + M.z;
}

int main(void)
{
    gsl_set_error_handler_off();
    wt_body_spec cut = base_spec(WT_SHAPE_CUT_CYLINDER, 0.3 * WT_INCH, 0.6 * WT_INCH, 2000);
    cut.cut_angle = M_PI / 4;
    wt_body_spec disc = base_spec(WT_SHAPE_DISC, 10e-3, 1e-3, 2000);
    disc.edge_amplitude = 0.4e-3;
    row rows[] = {
        {"sphere 0.25 in (baseline)", base_spec(WT_SHAPE_SPHERE, 0.25 * WT_INCH, 0, 2000)},
        {"cylinder 0.25 x 0.50 in", base_spec(WT_SHAPE_CYLINDER, 0.25 * WT_INCH, 0.5 * WT_INCH, 2000)},
        {".30 wedge (cut cylinder, 45 deg)", cut},
        {"irregular disc 10 x 1 mm, δ 0.4 mm", disc},
        {"mesh (the wedge tessellated, 256 segments)", base_spec(WT_SHAPE_MESH, 0, 0, 2000)},
    };
    size_t nrows = sizeof rows / sizeof rows[0];
    /* the mesh row: a closed mesh of the .30 wedge */
    wt_body *wb = NULL;
    wt_mesh *mesh = NULL;
    if (wt__body_create(&cut, &wb, NULL) != WT_OK || wt__body_tessellate(wb, 256, &mesh) != WT_OK) {
        fprintf(stderr, "bench_body: setup failed\n");
        return 1;
    }
    wt__body_free(wb);
    rows[4].spec.mesh = mesh;
    long counts[2] = {2000, 8000};
    double t_create[5][2], t_pass[5][2], tc[5][2][REPS], tp[5][2][REPS];
    size_t n_el[5][2];
    wt_body *bodies[5][2];
    volatile double sink = 0;
    wt_vec3 v = wt_v3(300, 20, -10), w = wt_v3(5e3, -2e4, 1e4); /* oblique motion with spin */
    /* rows interleaved within each repetition, so that every row sees the same share of the
     * shared machine's load */
    for (int k = 0; k < REPS; k++)
        for (size_t r = 0; r < nrows; r++)
            for (int c = 0; c < 2; c++) {
                wt_body_spec s = rows[r].spec;
                s.surface_elements = counts[c];
                wt_body *b = NULL;
                double t0 = bench_now();
                if (wt__body_create(&s, &b, NULL) != WT_OK) return 1;
                tc[r][c][k] = bench_now() - t0;
                if (k == 0)
                    bodies[r][c] = b;
                else
                    wt__body_free(b);
            }
    for (size_t r = 0; r < nrows; r++)
        for (int c = 0; c < 2; c++) {
            const wt_surface_element *el;
            n_el[r][c] = wt__body_elements(bodies[r][c], &el);
        }
    for (int k = 0; k < REPS; k++)
        for (size_t r = 0; r < nrows; r++)
            for (int c = 0; c < 2; c++) {
                double t0 = bench_now();
                for (int j = 0; j < 200; j++) sink += element_pass(bodies[r][c], v, w);
                tp[r][c][k] = (bench_now() - t0) / 200;
            }
    for (size_t r = 0; r < nrows; r++)
        for (int c = 0; c < 2; c++) {
            t_create[r][c] = bench_median(tc[r][c], REPS);
            t_pass[r][c] = bench_median(tp[r][c], REPS);
            wt__body_free(bodies[r][c]);
        }
    wt_mesh_free(mesh);
    printf("## Projectile geometry (bench_body)\n\n");
    printf("Building a body (mass properties, surface elements, key points) and one pass of the retardation law "
           "over its elements (normal velocity with spin, force and moment: the per-element work of a 6-DOF "
           "right-hand side). Median of %d runs, the rows interleaved; ratio to the baseline row at the same "
           "element count, same invocation.\n\n",
           REPS);
    printf("| body | elements | create (ms) | ratio | element pass (µs) | ratio | ns per element |\n|---|---|---|---|---|---|---|\n");
    for (int c = 0; c < 2; c++)
        for (size_t r = 0; r < nrows; r++)
            printf("| %s | %zu | %.3f | %.2f | %.2f | %.2f | %.2f |\n", rows[r].name, n_el[r][c], 1e3 * t_create[r][c],
                   t_create[r][c] / t_create[0][c], 1e6 * t_pass[r][c], t_pass[r][c] / t_pass[0][c],
                   1e9 * t_pass[r][c] / (double)n_el[r][c]);
    printf("\n");
    return sink == 12345.678 ? 2 : 0;
}
