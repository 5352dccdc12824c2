/* bench_tract.c - the wound tract of the seed's Figure 43 case (0.25 in steel sphere, 1.04 g,
 * 10% gelatin, 1510 ft/s, lateral velocity 10% of the cutting speed; the defaults of 50
 * stations and 24 masses per chain).
 *
 * Rows, each a median of repeated wt_run calls on the parsed case: the penetration summary
 * alone (baseline), + tract (swept envelope and the lattice at every station), + strain (wall,
 * the seed's five offsets, two query points), + bleeding (the tract through gelatin: no wall,
 * the stage only finds no path); and the bleeding stage alone over 5 beats on a wall tract built
 * here (31 stations through 1 cm of myocardium). Wall clock and process CPU time; ratios to the
 * baseline of the same invocation. Prints a markdown section.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <jansson.h>

#include "bench.h"
#include "cavity.h"
#include "fixture.h"
#include "heart.h"
#include "material.h"
#include "parse.h"
#include "target.h"
#include "tract_case.h"
#include <wt/wt.h>

#define RUNS 5

static const char *CASE_FMT =
    "{\"projectile\": {\"shape\": \"sphere\", \"diameter\": \"0.25 in\", \"mass\": \"1.04 g\", \"material\": \"steel\"},"
    " \"impact\": {\"velocity\": \"1510 ft/s\"}, \"target\": {\"layers\": [{\"material\": \"gelatin-10\"}]},"
    " \"cavity\": {\"lateral\": {\"method\": \"fraction\", \"fraction\": 0.10},"
    "   \"strain\": {\"offsets\": [\"0 cm\", \"2.5 cm\", \"5 cm\", \"7.5 cm\", \"10 cm\"],"
    "              \"points\": [[\"10 cm\", \"2 cm\", \"0 cm\"], [\"30 cm\", \"0 cm\", \"4 cm\"]]}},"
    " \"heart\": {\"beats\": 5},"
    " \"outputs\": [%s]}";

/* The accuracy columns of the tract row: largest r_permanent and r_temporary_max over the
 * stations and the worst lattice energy error, from the last result. */
typedef struct tract_acc {
    double r_perm, r_tmax, energy_error;
} tract_acc;

static double series_max(const json_t *a)
{
    double m = 0;
    size_t i;
    json_t *v;
    json_array_foreach(a, i, v) if (json_number_value(v) > m) m = json_number_value(v);
    return m;
}

static void read_acc(const wt_result *r, tract_acc *acc)
{
    json_t *t = json_object_get(wt_result_json(r), "tract");
    acc->r_perm = series_max(json_object_get(t, "r_permanent_m"));
    acc->r_tmax = series_max(json_object_get(t, "r_temporary_max_m"));
    acc->energy_error = json_number_value(json_object_get(json_object_get(t, "lattice"), "max_energy_error"));
}

static int time_case(const char *outputs, int runs, double *wall, double *cpu, tract_acc *acc)
{
    char text[2048];
    snprintf(text, sizeof text, CASE_FMT, outputs);
    wt_case *c = NULL;
    wt_error err = {0};
    if (wt_case_parse(text, strlen(text), &c, &err) != WT_OK) {
        fprintf(stderr, "bench_tract: %s at %s\n", err.message, err.path);
        return -1;
    }
    double w[16], u[16];
    for (int k = 0; k < runs; k++) {
        double w0 = bench_now(), c0 = bench_cpu_now();
        wt_result *r = NULL;
        if (wt_run(c, &r, NULL) != WT_OK) {
            wt_case_free(c);
            return -1;
        }
        w[k] = bench_now() - w0;
        u[k] = bench_cpu_now() - c0;
        if (acc) read_acc(r, acc);
        wt_result_free(r);
    }
    *wall = bench_median(w, runs);
    *cpu = bench_median(u, runs);
    wt_case_free(c);
    return 0;
}

static int time_heart(int runs, double *wall, double *cpu)
{
    wt_target *tg = fixture_wall_on_blood(0.01);
    if (!tg) return -1;
    wt_error err = {0};
    wt_parser p;
    wt__parser_init(&p, &err);
    json_t *res = json_object();
    wt_heart_spec *h = NULL;
    wt__heart_spec_parse(&p, NULL, res, &h);
    json_decref(res);
    wt_tract t;
    memset(&t, 0, sizeof t);
    t.n = 31;
    t.st = calloc(t.n, sizeof *t.st);
    for (size_t k = 0; k < t.n; k++) {
        wt_tract_station *S = &t.st[k];
        S->s = 0.0005 * k;
        S->c = wt_v3(S->s, 0, 0);
        S->T = wt_v3(1, 0, 0);
        S->material = S->s < 0.01 ? 0 : 1;
        S->r_perm = S->s < 0.01 ? 0.4e-3 : 0;
        S->r_damage = S->s < 0.01 ? 0.8e-3 : 0;
    }
    double w[16], u[16];
    for (int k = 0; k < runs; k++) {
        double w0 = bench_now(), c0 = bench_cpu_now();
        wt_bleeding *o = NULL;
        wt__heart_run(h, &t, tg, &o, NULL);
        w[k] = bench_now() - w0;
        u[k] = bench_cpu_now() - c0;
        wt__bleeding_free(o);
    }
    *wall = bench_median(w, runs);
    *cpu = bench_median(u, runs);
    free(t.st);
    wt__heart_spec_free(h);
    wt__target_free(tg);
    return 0;
}

int main(int argc, char **argv)
{
    wt_init();
    int runs = argc > 1 ? atoi(argv[1]) : RUNS;
    if (runs < 1 || runs > 16) runs = RUNS;
    double w[4], c[4], hw, hc;
    const char *outs[4] = {"\"penetration\"", "\"penetration\", \"tract\"", "\"penetration\", \"tract\", \"strain\"",
                           "\"penetration\", \"tract\", \"strain\", \"bleeding\""};
    tract_acc acc = {0};
    for (int i = 0; i < 4; i++)
        if (time_case(outs[i], i == 0 ? 16 : runs, &w[i], &c[i], i == 1 ? &acc : NULL) != 0) return 1;
    if (time_heart(runs * 3, &hw, &hc) != 0) return 1;
    printf("## Wound tract, strain and bleeding (bench/bench_tract.c)\n\n"
           "The seed's Figure 43 case (0.25 in steel sphere, 10%% gelatin, 1510 ft/s, 10%% lateral fraction; 50 "
           "stations, 24 masses per chain, rtol 1e-8), wt_run on the parsed case, median of %d runs (16 for the "
           "baseline). CPU time is the process's.\n\n| what | median wall | median CPU | CPU ratio to baseline |\n"
           "|---|---|---|---|\n"
           "| penetration summary (baseline) | %.3f ms | %.3f ms | 1 |\n"
           "| + tract (envelope, lattice at 50 stations; target < 100 ms) | %.3f s | %.3f s | %.0f |\n"
           "| + strain (wall, 5 offsets, 2 points) | %.2f s | %.2f s | %.0f |\n"
           "| + bleeding (no wall in gelatin: no path) | %.2f s | %.2f s | %.0f |\n"
           "| bleeding stage alone: 5 beats x 400 steps, 1 cm wall tract | %.1f ms | %.1f ms | %.0f |\n\n",
           runs, w[0] * 1e3, c[0] * 1e3, w[1], c[1], c[1] / c[0], w[2], c[2], c[2] / c[0], w[3], c[3], c[3] / c[0],
           hw * 1e3, hc * 1e3, hc / c[0]);
    printf("Tract accuracy (last run): largest r_permanent %.5f mm, largest r_temporary_max %.5f mm, worst lattice "
           "energy error %.2g.\n\n",
           acc.r_perm * 1e3, acc.r_tmax * 1e3, acc.energy_error);
    return 0;
}
