/* bench_waves_plane.c - the modal plane-strain cylinder against the finite-element /
 * central-difference solver (tests/lib/fe_radial.c) at the same accuracy.
 *
 * Case: appendix M (E = 3.1e9 dyn/cm2, rho = 0.93 g/cm3, nu = 0.48, r_p = 0.635 cm, r_o = 7.62
 * cm, free surfaces), 10 us trapezoidal pressure, 60 us history, 601 samples, stations r_p,
 * 2 r_p, 4 r_p; then the 45-segment E(r) of appendix M Eq. (39) over 80 us. Rows: the modal
 * solve with 200 modes (modes + histories, from scratch each run), the same through wt_run
 * from the case JSON (adds parsing, the 32-radius peak-pressure profile and the JSON result),
 * and the FE solver at the coarsest mesh (doubling from 500 elements) whose error against a
 * converged reference (6400 modes) is at most the 200-mode error - once for u, once for the
 * stresses. Medians of repeated runs, in CPU time of the process (the machine is shared: wall
 * time is printed beside it); ratios against the modal row of the same invocation.
 * Prints a markdown section.
 */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench.h"
#include "fe_radial.h"
#include "waves/waves_plane.h"
#include <wt/wt.h>

#define NT 601
#define NSEG 45
static const double E0 = 3.1e8, RHO = 930.0, NU = 0.48, RP = 0.00635, RO = 0.0762;
static const double RS[3] = {0.00635, 0.0127, 0.0254};
static double TT[] = {0, 1e-6, 9e-6, 10e-6}, FT[] = {0, 1, 1, 0};
static const wt_waves_history TRAP = {4, TT, FT};

static double cpu_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* One timing: CPU and wall seconds. */
typedef struct tm2 {
    double cpu, wall;
} tm2;

static tm2 tm_start(void)
{
    tm2 t = {cpu_now(), bench_now()};
    return t;
}
static tm2 tm_since(tm2 a)
{
    tm2 t = {cpu_now() - a.cpu, bench_now() - a.wall};
    return t;
}

typedef struct h4 {
    double u[NT], srr[NT], stt[NT], szz[NT];
} h4;

typedef struct cyl {
    size_t nl;
    wt_radial_layer_def L[NSEG];
    double ro[NSEG], E[NSEG], rho[NSEG], nu[NSEG];
    double dur;
} cyl;

static void make_cyl(cyl *c, int segmented)
{
    c->nl = segmented ? NSEG : 1;
    c->dur = segmented ? 80e-6 : 60e-6;
    double dr = (RO - RP) / (double)c->nl;
    for (size_t i = 0; i < c->nl; i++) {
        double rm = RP + ((double)i + 0.5) * dr;
        double E = segmented ? E0 * (1 + 0.5 * sin(4 * M_PI * (rm - RP) / (RO - RP))) : E0;
        wt_radial_layer_def x = {i + 1 == c->nl ? RO : RP + (double)(i + 1) * dr, E, RHO, NU};
        c->L[i] = x;
        c->ro[i] = x.r_outer, c->E[i] = E, c->rho[i] = RHO, c->nu[i] = NU;
    }
}

static void times(const cyl *c, double *t)
{
    for (int k = 0; k < NT; k++) t[k] = c->dur * k / (NT - 1);
}

static tm2 modal(const cyl *c, size_t nmodes, h4 *out)
{
    double t[NT];
    times(c, t);
    tm2 t0 = tm_start(), bad = {-1, -1};
    wt_radial_def d = {WT_RADIAL_PLANE_STRAIN, WT_INNER_TRACTION, WT_OUTER_FREE, RP, c->nl, c->L, 0};
    wt_radial *s;
    if (wt__radial_create(&d, &s, NULL) != WT_OK) return bad;
    wt_radial_load ld = {WT_LOAD_PRESSURE, 1.0, &TRAP, 0, 0, 0, WT_SLS_EXACT};
    wt_radial_hist h[3];
    for (int i = 0; i < 3; i++) {
        wt_radial_hist x = {RS[i], out[i].u, NULL, out[i].srr, out[i].stt, out[i].szz, NULL};
        h[i] = x;
    }
    wt_status st = wt__radial_response(s, &ld, nmodes, t, NT, h, 3, NULL);
    wt__radial_free(s);
    return st == WT_OK ? tm_since(t0) : bad;
}

static tm2 fe(const cyl *c, size_t nel, h4 *out)
{
    double t[NT];
    times(c, t);
    fe_radial_def d = {0, 0, 0, RP, c->nl, c->ro, c->E, c->rho, c->nu, 0, 0, 0, nel / c->nl, 0.9};
    fe_radial_out o[3];
    for (int i = 0; i < 3; i++) {
        fe_radial_out x = {RS[i], out[i].u, NULL, out[i].srr, out[i].stt, out[i].szz, NULL};
        o[i] = x;
    }
    tm2 t0 = tm_start(), bad = {-1, -1};
    return fe_radial_run(&d, WT_LOAD_PRESSURE, 1.0, &TRAP, t, NT, o, 3, NULL) == 0 ? tm_since(t0) : bad;
}

/* Largest difference relative to the peak, worst station: u (stress = 0) or worst stress. */
static double err(const h4 *a, const h4 *b, int stress)
{
    double worst = 0;
    for (int i = 0; i < 3; i++) {
        const double *xa[] = {a[i].u, a[i].srr, a[i].stt, a[i].szz}, *xb[] = {b[i].u, b[i].srr, b[i].stt, b[i].szz};
        for (int c = stress ? 1 : 0; c < (stress ? 4 : 1); c++) {
            double pk = 0, e = 0;
            for (int k = 0; k < NT; k++) {
                pk = fmax(pk, fabs(xb[c][k]));
                e = fmax(e, fabs(xa[c][k] - xb[c][k]));
            }
            if (pk > 0) worst = fmax(worst, e / pk);
        }
    }
    return worst;
}

static tm2 median(tm2 *v, int n)
{
    double c[41], w[41];
    for (int i = 0; i < n; i++) c[i] = v[i].cpu, w[i] = v[i].wall;
    tm2 m = {bench_median(c, n), bench_median(w, n)};
    return m;
}

static tm2 median_modal(const cyl *c, size_t nmodes, int runs, h4 *out)
{
    tm2 v[41];
    for (int r = 0; r < runs; r++) v[r] = modal(c, nmodes, out);
    return median(v, runs);
}

static tm2 median_fe(const cyl *c, size_t nel, int runs, h4 *out)
{
    tm2 v[9];
    for (int r = 0; r < runs; r++) v[r] = fe(c, nel, out);
    return median(v, runs);
}

static const char *CASE = "{\"waves\": {\"model\": \"plane_strain\", \"r_inner\": \"0.635 cm\", \"r_outer\": \"7.62 cm\","
                          " \"material\": {\"E\": \"3.1e9 dyn/cm2\", \"density\": \"0.93 g/cm3\", \"poisson\": 0.48},"
                          " \"load\": {\"kind\": \"pressure\", \"amplitude\": \"1 Pa\","
                          " \"history\": [[\"0 us\", 0], [\"1 us\", 1], [\"9 us\", 1], [\"10 us\", 0]]},"
                          " \"stations\": [{\"r\": \"0.635 cm\"}, {\"r\": \"1.27 cm\"}, {\"r\": \"2.54 cm\"}],"
                          " \"duration\": \"60 us\", \"modes\": 200}, \"outputs\": [\"waves\"]}";

static tm2 time_wt_run(int runs)
{
    tm2 v[41], bad = {-1, -1};
    wt_case *c = NULL;
    wt_error e = {0};
    if (wt_case_parse(CASE, strlen(CASE), &c, &e) != WT_OK) return bad;
    for (int r = 0; r < runs; r++) {
        tm2 t0 = tm_start();
        wt_result *res = NULL;
        if (wt_run(c, &res, NULL) != WT_OK) {
            wt_case_free(c);
            return bad;
        }
        char *txt = json_dumps(wt_result_json(res), JSON_COMPACT);
        free(txt);
        wt_result_free(res);
        v[r] = tm_since(t0);
    }
    wt_case_free(c);
    return median(v, runs);
}

static void section(const char *title, int segmented, int with_run)
{
    static h4 ref[3], m200[3], f[3];
    cyl c;
    make_cyl(&c, segmented);
    modal(&c, 6400, ref);
    int runs = segmented ? 5 : 21;
    tm2 tm = median_modal(&c, 200, runs, m200);
    double eu = err(m200, ref, 0), es = err(m200, ref, 1);
    printf("### %s\n\n", title);
    printf("| solver | accuracy (vs 6400 modes) | median CPU time | (wall) | CPU ratio to modal |\n|---|---|---|---|---|\n");
    printf("| modal, 200 modes (modes + histories) | u %.2e, stresses %.2e | %.2f ms | %.2f ms | 1 |\n", eu, es, tm.cpu * 1e3,
           tm.wall * 1e3);
    if (with_run) {
        tm2 tr = time_wt_run(runs);
        printf("| wt_run of the case JSON, 200 modes (+ 32-radius peak profile, JSON) | same | %.2f ms | %.2f ms | %.2f |\n",
               tr.cpu * 1e3, tr.wall * 1e3, tr.cpu / tm.cpu);
    }
    for (int which = 0; which < 2; which++) {
        double want = which ? es : eu, got = INFINITY;
        tm2 tf = {NAN, NAN};
        size_t nel = 500;
        while (nel <= 64000) {
            size_t n = segmented ? NSEG * ((nel + NSEG - 1) / NSEG) : nel;
            fe(&c, n, f);
            got = err(f, ref, which);
            if (got <= want) {
                tf = median_fe(&c, n, 3, f);
                nel = n;
                break;
            }
            nel *= 2;
        }
        if (isfinite(tf.cpu))
            printf("| FE + central differences, %zu elements (same %s accuracy) | %s %.2e | %.1f ms | %.1f ms | %.1f |\n", nel,
                   which ? "stress" : "u", which ? "stresses" : "u", got, tf.cpu * 1e3, tf.wall * 1e3, tf.cpu / tm.cpu);
        else
            printf("| FE + central differences (same %s accuracy) | not reached by 64000 elements (%.2e) | - | - | - |\n",
                   which ? "stress" : "u", got);
    }
    if (!segmented)
        printf("\nTarget (issue 6): the 60 us history with 200 modes under 10 ms - %s (%.2f ms CPU, %.2f ms wall).\n\n",
               tm.cpu < 10e-3 ? "met" : "NOT met", tm.cpu * 1e3, tm.wall * 1e3);
    else
        printf("\n");
}

int main(void)
{
    wt_init();
    gsl_set_error_handler_off();
    printf("## Stress waves: modal plane-strain cylinder vs finite elements (bench_waves_plane)\n\n");
    printf("Appendix-M cylinder, 10 us trapezoidal pressure, 601 samples, stations r_p, 2 r_p, 4 r_p. The FE mesh is "
           "the coarsest of 500, 1000, 2000, ... elements reaching the 200-mode accuracy.\n\n");
    section("Homogeneous, 60 us", 0, 1);
    section("45 segments, E(r) of appendix M Eq. (39), 80 us", 1, 0);
    return 0;
}
