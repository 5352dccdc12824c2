/* bench_retard.c - the 1-D sphere case: a loop of 10^5 solves, median of repeated runs.
 *
 * Rows: the closed-form depth alone (baseline), the closed-form solve with 200 samples alone
 * (wt__traj1d_solve: the numerical kernel of the trajectory), wt_run of a parsed case with the
 * penetration summary only, wt_run with the 200-sample trajectory, the same with the result
 * document built (wt_result_json: what bin/wt and wtd print and store), and parse + run from
 * JSON text. Ratios are against the baseline of the same invocation. Prints a markdown section.
 */
#include <stdio.h>
#include <string.h>

#include "bench.h"
#include "retard.h"
#include "traj1d.h"
#include <wt/wt.h>

#define LOOP 100000
#define RUNS 7

static const char *CASE_PEN = "{\"projectile\": {\"diameter\": \"0.25 in\", \"density\": \"8.0 g/cm3\"}, "
                              "\"impact\": {\"velocity\": \"1170 ft/s\"}, \"outputs\": [\"penetration\"]}";
static const char *CASE_TRAJ = "{\"projectile\": {\"diameter\": \"0.25 in\", \"density\": \"8.0 g/cm3\"}, "
                               "\"impact\": {\"velocity\": \"1170 ft/s\"}}";

static volatile double sink;

static double time_depth(int loop)
{
    const wt_retard_ref *ref = wt_retard_ref_find(WT_RETARD_DEFAULT_REF);
    double t0 = bench_cpu_now(), acc = 0;
    for (int i = 0; i < loop; i++) acc += wt__retard_depth(&ref->coef, 300.0 + 1e-3 * i);
    sink = acc;
    return (bench_cpu_now() - t0) / loop;
}

/* The closed-form solve of the same case (one semi-infinite layer of 20% gelatin, the reference
 * sphere's law) with 200 samples, allocation and release included. */
static double time_solve_1d(int loop)
{
    const wt_retard_ref *ref = wt_retard_ref_find(WT_RETARD_DEFAULT_REF);
    wt_traj1d_layer layer = {ref->coef, INFINITY};
    double t0 = bench_cpu_now(), acc = 0;
    for (int i = 0; i < loop; i++) {
        wt_traj1d t;
        if (wt__traj1d_solve(&layer, 1, 356.6 + 1e-3 * i, 0.1, 200, &t, NULL) != WT_OK) return -1;
        acc += t.x[t.n / 2];
        wt__traj1d_clear(&t);
    }
    sink = acc;
    return (bench_cpu_now() - t0) / loop;
}

static double time_run(const char *text, int loop, int parse_each, int json)
{
    wt_case *c = NULL;
    wt_error err = {0};
    if (!parse_each && wt_case_parse(text, strlen(text), &c, &err) != WT_OK) return -1;
    double t0 = bench_cpu_now();
    for (int i = 0; i < loop; i++) {
        if (parse_each && wt_case_parse(text, strlen(text), &c, &err) != WT_OK) return -1;
        wt_result *r;
        if (wt_run(c, &r, NULL) != WT_OK) return -1;
        if (json && !wt_result_json(r)) return -1;
        wt_result_free(r);
        if (parse_each) wt_case_free(c);
    }
    double dt = (bench_cpu_now() - t0) / loop;
    if (!parse_each) wt_case_free(c);
    return dt;
}

int main(int argc, char **argv)
{
    wt_init();
    int loop = argc > 1 ? atoi(argv[1]) : LOOP;
    double d[RUNS], p[RUNS], tr[RUNS], pr[RUNS], k1[RUNS], tj[RUNS];
    for (int k = 0; k < RUNS; k++) {
        d[k] = time_depth(loop);
        k1[k] = time_solve_1d(loop / 10);
        p[k] = time_run(CASE_PEN, loop, 0, 0);
        tr[k] = time_run(CASE_TRAJ, loop / 10, 0, 0);
        tj[k] = time_run(CASE_TRAJ, loop / 10, 0, 1);
        pr[k] = time_run(CASE_PEN, loop / 10, 1, 0);
    }
    double mk = bench_median(k1, RUNS);
    double mj = bench_median(tj, RUNS);
    double md = bench_median(d, RUNS), mp = bench_median(p, RUNS), mt = bench_median(tr, RUNS), mr = bench_median(pr, RUNS);
    printf("## 1-D sphere penetration (bench/bench_retard.c)\n\n"
           "0.25 in steel sphere into 20%% gelatin at 1170 ft/s; loop of %d cases (%d for the slower rows), "
           "median of %d runs, process CPU time per case.\n\n| what | median per case | ratio to baseline |\n|---|---|---|\n"
           "| closed-form depth delta(v) (baseline) | %.3f us | 1.0 |\n"
           "| closed-form solve, 200 samples (wt__traj1d_solve alone) | %.2f us | %.1f |\n"
           "| wt_run, penetration summary (target < 2 us) | %.2f us | %.1f |\n"
           "| wt_run, summary + 200-sample trajectory (target < 10 us) | %.2f us | %.1f |\n"
           "| wt_run + wt_result_json, summary + 200-sample trajectory (the document bin/wt prints) | %.2f us | %.1f |\n"
           "| parse JSON + wt_run, summary | %.2f us | %.1f |\n\n",
           loop, loop / 10, RUNS, md * 1e6, mk * 1e6, mk / md, mp * 1e6, mp / md, mt * 1e6, mt / md, mj * 1e6, mj / md,
           mr * 1e6, mr / md);
    return mp > 0 && mt > 0 && mj > 0 && mr > 0 && mk > 0 ? 0 : 1;
}
