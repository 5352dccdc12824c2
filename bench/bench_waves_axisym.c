/* bench_waves_axisym.c - the finite hollow cylinder (solver/waves/axisym*.c) against the 2-D
 * axisymmetric finite-element solver of tests/validation/lib for the same cylinder and load.
 *
 * The cylinder of seed Table A-1; 1000 steps of 0.1 us. Rows: the 40 x 20 modes alone
 * (baseline: roots, shapes and norms), the configuration (40 axial x 20 radial modes, 8
 * rings, a prescribed radial velocity, 1000 steps), the same with the standard linear solid
 * (appendix K section 2b, the exact modal equations), then a pressure trapezoid on the footprint
 * (split into the same 8 rings) with more radial modes, and the FE solution on grids of N
 * elements per inch. Accuracy: the largest difference of the station histories from a reference
 * (the 80 x 320 modal solution), relative to each station's peak, for displacements and for the
 * stresses off the loaded surface. Times are medians of repeated runs, ratios against the
 * baseline of the same invocation. Prints a markdown section.
 */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bench.h"
#include "fe_axisym.h"
#include "waves/axisym.h"

#define IN 0.0254
#define PSI 6894.757293168361
#define RHO (8.7e-5 * 4.4482216152605 / IN / (IN * IN * IN))

static const wt_axisym_geom G = {0.25 * IN, 3 * IN, 4 * IN, 4.5e4 * PSI, 0.48, RHO, 0};
static const double SR[] = {0.25 * IN, 0.5 * IN, 1.0 * IN, 0.25 * IN, 0.5 * IN};
static const double SZ[] = {2.0 * IN, 2.0 * IN, 2.0 * IN, 2.6 * IN, 2.6 * IN};
static const int INTERIOR[] = {0, 1, 1, 0, 1};
static const double TRAP_T[] = {0, 10e-6, 30e-6, 40e-6}, TRAP_F[] = {0, 1, 1, 0};

typedef struct hs {
    size_t nt;
    const double *q[6];
} hs;

static wt_axisym_spec spec(int M, int J, int velocity)
{
    wt_axisym_spec s;
    memset(&s, 0, sizeof s);
    s.geom = G;
    s.problem = WT_AXISYM_RADIAL;
    s.drive = velocity ? WT_AXISYM_DISPLACEMENT : WT_AXISYM_TRACTION;
    s.history_is_velocity = velocity;
    s.z_a = 1.5 * IN;
    s.z_b = 2.5 * IN;
    s.n_rings = 8;
    s.n_axial = M;
    s.n_radial = J;
    s.n_history = 4;
    s.hist_t = TRAP_T;
    s.hist_f = TRAP_F;
    s.amplitude = velocity ? 10.0 : 1e5;
    s.dt = 0.1e-6;
    s.duration = 100e-6;
    s.n_stations = 5;
    s.st_r = SR;
    s.st_z = SZ;
    return s;
}

static hs of_modal(const wt_axisym_result *r)
{
    hs h = {r->n_t, {r->u, r->w, r->srr, r->stt, r->szz, r->trz}};
    return h;
}

static hs of_fe(const fe_axi_result *r)
{
    hs h = {r->n_t, {r->u, r->w, r->srr, r->stt, r->szz, r->trz}};
    return h;
}

static void errors(hs a, hs b, double *eu, double *es)
{
    *eu = *es = 0;
    for (size_t s = 0; s < 5; s++) {
        double pu = 0, du = 0, ps = 0, ds = 0;
        for (size_t i = 0; i < a.nt && i < b.nt; i++)
            for (int q = 0; q < 6; q++) {
                double x = a.q[q][s * a.nt + i], y = b.q[q][s * b.nt + i];
                if (q < 2) {
                    pu = fmax(pu, fabs(y));
                    du = fmax(du, fabs(x - y));
                } else {
                    ps = fmax(ps, fabs(y));
                    ds = fmax(ds, fabs(x - y));
                }
            }
        if (pu > 0) *eu = fmax(*eu, du / pu);
        if (INTERIOR[s] && ps > 0) *es = fmax(*es, ds / ps);
    }
}

static double time_modes(int runs)
{
    double t[9];
    for (int r = 0; r < runs; r++) {
        wt_axisym_modes *md = NULL;
        double t0 = bench_now();
        if (wt__axisym_modes_create(&G, 40, 20, 0, &md, NULL) != WT_OK) return -1;
        t[r] = bench_now() - t0;
        wt__axisym_modes_free(md);
    }
    return bench_median(t, runs);
}

/* median time of runs solves; *res keeps the last result */
static double time_modal(const wt_axisym_spec *s, int runs, wt_axisym_result **res)
{
    double t[9];
    *res = NULL;
    for (int r = 0; r < runs; r++) {
        wt__axisym_result_free(*res);
        double t0 = bench_now();
        if (wt__axisym_solve(s, res, NULL) != WT_OK) return -1;
        t[r] = bench_now() - t0;
    }
    return bench_median(t, runs);
}

static double time_fe(int N, int runs, fe_axi_result **res)
{
    fe_axi_spec s = {G.r_inner, G.r_outer, G.length, G.E, G.nu, G.density, 1, 0, 1.5 * IN, 2.5 * IN, 4, TRAP_T, TRAP_F,
                     1e5, 0, 0, (int)lround(2.75 * N), 4 * N, 0.1e-6, 100e-6, 0, 5, SR, SZ, 0, 0, 0, 0};
    double t[9];
    *res = NULL;
    for (int r = 0; r < runs; r++) {
        fe_axi_result_free(*res);
        double t0 = bench_now();
        if (fe_axi_solve(&s, res) != 0) return -1;
        t[r] = bench_now() - t0;
    }
    return bench_median(t, runs);
}

int main(void)
{
    gsl_set_error_handler_off();
    const int runs = 5;
    double base = time_modes(runs);
    wt_axisym_spec sv = spec(40, 20, 1);
    wt_axisym_result *rv = NULL;
    double tv = time_modal(&sv, runs, &rv);
    /* reference for the pressure case */
    wt_axisym_spec sref = spec(80, 320, 0);
    wt_axisym_result *ref = NULL;
    if (time_modal(&sref, 1, &ref) < 0) return 1;
    hs H = of_modal(ref);

    printf("## Finite hollow cylinder, 3-D axisymmetric modal solver (`bench/bench_waves_axisym.c`)\n\n");
    printf("Seed Table A-1 cylinder, footprint 1.5-2.5 in, 1000 steps of 0.1 us (100 us), 5 stations. Medians of %d "
           "runs; ratio against the baseline (the 40 x 20 eigen-dyads alone: roots, shapes, norms).\n\n",
           runs);
    printf("| case | time (s) | ratio | u error | stress error |\n|---|---|---|---|---|\n");
    printf("| baseline: 40 x 20 modes (800 roots, shapes, norms) | %.4f | 1.00 | - | - |\n", base);
    printf("| **issue configuration: 40 x 20 modes, 8 rings, prescribed radial velocity, 1000 steps** | **%.4f** | %.2f "
           "| - | - |\n",
           tv, tv / base);
    /* the same with the standard linear solid (exact modal equations: oscillator, relaxation lag
     * and creep lag per step) */
    wt_axisym_spec sl = sv;
    sl.viscoelastic = 1;
    sl.tau_sigma = 10e-6;
    sl.tau_epsilon = 5e-6;
    wt_axisym_result *rl = NULL;
    double tl = time_modal(&sl, runs, &rl);
    printf("| issue configuration, standard linear solid (tau_s = 10 us, tau_e = 5 us, exact) | %.4f | %.2f | - | - |\n", tl,
           tl / base);
    wt__axisym_result_free(rl);
    int MJ[][2] = {{40, 20}, {40, 40}, {40, 80}, {40, 160}};
    double err_modal[4];
    for (int i = 0; i < 4; i++) {
        wt_axisym_spec s = spec(MJ[i][0], MJ[i][1], 0);
        wt_axisym_result *r = NULL;
        double t = time_modal(&s, i < 3 ? runs : 3, &r);
        double eu, es;
        errors(of_modal(r), H, &eu, &es);
        err_modal[i] = es;
        printf("| modal %d x %d, pressure trapezoid, 8 rings | %.4f | %.2f | %.4f | %.4f |\n", MJ[i][0], MJ[i][1], t,
               t / base, eu, es);
        wt__axisym_result_free(r);
    }
    int Ns[] = {10, 20, 40, 80};
    double err_fe[4], t_fe[4];
    for (int i = 0; i < 4; i++) {
        fe_axi_result *r = NULL;
        double t = time_fe(Ns[i], i < 3 ? runs : 3, &r);
        double eu, es;
        errors(of_fe(r), H, &eu, &es);
        err_fe[i] = es;
        t_fe[i] = t;
        printf("| FE N = %d per inch (%d elements, step %.3f us), pressure trapezoid | %.4f | %.2f | %.4f | %.4f |\n",
               Ns[i], 11 * Ns[i] * Ns[i], r->dt * 1e6, t, t / base, eu, es);
        fe_axi_result_free(r);
    }
    printf("\nStress errors against the 80 x 320 modal reference: modal 40 x 20 %.3f, 40 x 80 %.3f; FE N = 20 %.3f (%.2f s), "
           "N = 80 %.3f (%.2f s). At the 40 x 20 accuracy a coarse FE grid is as fast; at a few per cent the modal "
           "solution is several times faster (40 x 80 against N = 80), and the FE cost grows as N^3 (grid x step) "
           "while the modal one grows as the mode count. The 40 x 20 expansion is the issue's benchmark size, not a "
           "converged one (docs/validation.md, waves_axisym section C).\n",
           err_modal[0], err_modal[2], err_fe[1], t_fe[1], err_fe[3], t_fe[3]);
    wt__axisym_result_free(rv);
    wt__axisym_result_free(ref);
    return 0;
}
