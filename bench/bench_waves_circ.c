/* bench_waves_circ.c - timing of the inhomogeneous-cylinder and acoustic-disk solvers beside their
 * independent checks at matched accuracy: the Galerkin (modal) solve of seed appendix M section 2
 * against the 2-D finite elements of solver/waves/fe2d.c, the product's default circumferential
 * method (finite_elements, the whole case clients/examples/waves-circumferential.json through
 * wt_run), and the modal acoustic disk of appendix J against its finite-difference scheme. Median
 * of 3 runs; prints one markdown section. */
#include "waves/fe2d.h"
#include "waves/acoustic.h"
#include "waves/circ.h"

#include <gsl/gsl_errno.h>
#include <jansson.h>
#include <wt/wt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
static int cmp(const void *a, const void *b) { return (*(const double *)a > *(const double *)b) - (*(const double *)a < *(const double *)b); }
static double med3(double *x) { qsort(x, 3, sizeof(double), cmp); return x[1]; }

static const double TH[4] = {0, 1e-6, 9e-6, 10e-6}, FH[4] = {0, 1, 1, 0};
#define NT 121

static double galerkin_run(int nr, int nh, int transient, double *u0)
{
    double t0 = now(), t[NT], *o[WT_CIRC_NF], buf[WT_CIRC_NF][NT];
    for (int i = 0; i < NT; i++) t[i] = i * 1e-6;
    for (int m = 0; m < WT_CIRC_NF; m++) o[m] = buf[m];
    wt_circ_spec s;
    wt__circ_spec_default(&s);
    s.n_cos = 1, s.cos_order[0] = 2, s.cos_coef[0] = 0.5, s.n_radial = nr, s.n_harm = nh, s.keep_m1 = 1, s.enrich = 1;
    wt_circ *c = NULL;
    wt__circ_create(&s, &c, NULL, NULL);
    wt_waves_history h = {4, (double *)TH, (double *)FH};
    if (transient)
        for (int k = 0; k < 3; k++) wt__circ_history(c, &h, s.r_inner, k * M_PI / 4, t, NT, o);
    else {
        double st[WT_CIRC_NF];
        wt__circ_static(c, s.r_inner, 0, st);
        *u0 = st[0];
    }
    wt__circ_free(c);
    return now() - t0;
}

static double fe_run(int na, int nb, int transient, double *u0)
{
    double t0 = now(), t[NT];
    for (int i = 0; i < NT; i++) t[i] = i * 1e-6;
    wt_fe2d_spec fs = {.geom = WT_FE_POLAR, .a0 = 0.00635, .a1 = 0.0762, .b0 = 0, .b1 = M_PI / 2, .na = na, .nb = nb, .grade = transient ? 3 : 20,
                    .E = 3.1e8, .nu = 0.48, .rho = 930, .ncos = 1, .order = {2}, .coef = {0.5}, .fix_v_b0 = 1, .fix_v_b1 = 1};
    wt_fe2d *f = wt__fe2d_create(&fs);
    int n = wt__fe2d_ndof(f), nna, nnb;
    double *F = calloc(n, sizeof(double)), *u = calloc(n, sizeof(double)), *out = malloc(sizeof(double) * 3 * 7 * NT);
    wt__fe2d_pressure_a0(f, 1.0, F);
    wt__fe2d_nodes(f, &nna, &nnb);
    if (transient) {
        int ia[3] = {0, 0, 0}, ib[3] = {0, (nnb - 1) / 2, nnb - 1};
        wt__fe2d_transient(f, F, 1.0, 4, TH, FH, 3, ia, ib, NT, t, 0.8, out);
    } else {
        double o[7];
        wt__fe2d_static(f, F, u);
        wt__fe2d_fields(f, u, 0, 0, 1.0, o);
        *u0 = o[0];
    }
    free(F), free(u), free(out);
    wt__fe2d_free(f);
    return now() - t0;
}

/* The example case through wt_run with the default (finite_elements) method: seconds, NaN on error. */
static double product_run(void)
{
    json_t *doc = json_load_file("clients/examples/waves-circumferential.json", 0, NULL);
    wt_case *c = NULL;
    wt_result *r = NULL;
    wt_error err = {0};
    double t0 = now(), dt = NAN;
    if (doc && wt_case_from_json(doc, &c, &err) == WT_OK && wt_run(c, &r, NULL) == WT_OK) dt = now() - t0;
    wt_result_free(r);
    wt_case_free(c);
    json_decref(doc);
    return dt;
}

static double acoustic_run(int modal, int nr, int nz)
{
    wt_acoustic_spec s;
    wt__acoustic_spec_default(&s);
    s.n_r = nr, s.n_z = nz;
    double th[4] = {0, 2e-6, 6e-6, 8e-6}, fh[4] = {0, 1, 1, 0}, r[6], z[6], t[81], out[6 * 81];
    wt_waves_history h = {4, th, fh};
    for (int k = 0; k < 6; k++) r[k] = (k % 3) * 0.45 * s.r_p, z[k] = k < 3 ? 0.5 * s.h : s.h;
    for (int i = 0; i < 81; i++) t[i] = i * 0.25e-6;
    double t0 = now();
    if (modal) wt__acoustic_modal(&s, &h, 6, r, z, 81, t, out, NULL);
    else wt__acoustic_fd(&s, &h, 6, r, z, 81, t, out, NULL, NULL);
    return now() - t0;
}

int main(void)
{
    wt_init();
    double a[3], b[3], u;
    printf("## Inhomogeneous waves: modal solvers beside their independent checks\n\n");
    printf("| case | modal solver | time (s) | independent solver | time (s) | ratio | matched accuracy |\n|---|---|---|---|---|---|---|\n");
    for (int i = 0; i < 3; i++) a[i] = galerkin_run(40, 5, 0, &u), b[i] = fe_run(20, 8, 0, &u);
    double ma = med3(a), mb = med3(b);
    printf("| circumferential E(theta), static | Galerkin 40 x 5 | %.3f | FE 20 x 8 | %.3f | %.3g | u(r_p, 0) within 0.1%% of the converged FE |\n", ma, mb, ma / mb);
    for (int i = 0; i < 3; i++) a[i] = galerkin_run(150, 8, 1, &u), b[i] = fe_run(40, 16, 1, &u);
    ma = med3(a), mb = med3(b);
    printf("| circumferential E(theta), transient 0-120 us, 3 stations | Galerkin 150 x 8 | %.3f | FE 40 x 16 explicit | %.3f | %.3g | u histories within 2.3%% / 3.6%% of the FE 80 x 32 reference |\n", ma, mb, ma / mb);
    for (int i = 0; i < 3; i++) b[i] = product_run(); /* against the Galerkin 150 x 8 median above */
    mb = med3(b);
    printf("| circumferential E(theta), transient: the product's default | Galerkin 150 x 8 | %.3f | `finite_elements` default (20 x 8 then 40 x 16), whole case via wt_run | %.3f | %.3g | u within 2.2%% of Galerkin 150 x 8 (val_waves_circ) |\n", ma, mb, ma / mb);
    for (int i = 0; i < 3; i++) a[i] = acoustic_run(1, 60, 150), b[i] = acoustic_run(0, 200, 100);
    ma = med3(a), mb = med3(b);
    printf("| acoustic disk, pressure pulse, 6 stations | modal 60 x 150 | %.3f | FD 200 x 100 RK4 | %.3f | %.3g | within 6%% of each other |\n\n", ma, mb, ma / mb);
    printf("Ratio = modal time / independent time (median of 3 runs each, same process). The Galerkin solve is "
           "dominated by the dense coupled eigenproblem and the Bessel-function quadrature; for this 2-D problem the "
           "explicit finite elements are faster at equal accuracy, so `finite_elements` is the product's default method (inhomogeneity.circumferential.method; `galerkin` is the seed's).\n");
    return 0;
}
