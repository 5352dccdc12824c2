/* bench_traj.c - the rigid-body trajectory engine: the .30 wedge at 1000 ft/s in 20% gelatin.
 *
 * Rows: the 6-DOF sphere (0.25 in, 1170 ft/s, the same engine; baseline), the wedge with 2000
 * requested surface elements at rtol 1e-8 (target: under 10 ms CPU on one core), the same with
 * the earlier Runge-Kutta-Fehlberg 4(5) pair instead of Dormand-Prince 5(4), the wedge with 8000
 * elements, and the wedge through wt_run from a parsed case (body built, 200
 * samples, result JSON). Median of repeated solves, wall clock and process CPU time; ratios
 * against the baseline of the same invocation. Prints a markdown section.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "bench.h"
#include "body.h"
#include "case.h"
#include "target.h"
#include "traj6d.h"
#include <wt/units.h>
#include <wt/wt.h>

#define RUNS 9

typedef struct row {
    double wall, cpu;
    wt_traj6d_stats st;
    size_t n_el;
    double depth, angle; /* m; deg: final axis against the line of flight */
} row;

/* Angle (deg) between the body's final x axis and the initial line of flight (target x). */
static double final_angle(const wt_traj *tr)
{
    if (!tr->n) return NAN;
    const wt_traj_sample *e = &tr->s[tr->n - 1];
    return acos(fmax(-1.0, fmin(1.0, e->rot[0][0]))) * 180.0 / M_PI;
}

static int bench_solve(int wedge, long n_el, wt_traj_stepper stepper, row *out)
{
    wt_body_spec bs;
    memset(&bs, 0, sizeof bs);
    bs.density = NAN;
    bs.short_length = NAN;
    bs.surface_elements = n_el;
    double v, yaw;
    if (wedge) {
        bs.shape = WT_SHAPE_CUT_CYLINDER;
        bs.diameter = 0.30 * WT_INCH;
        bs.length = 0.60 * WT_INCH;
        bs.cut_angle = M_PI / 4;
        bs.mass = 4.10e-3;
        v = 1000 * WT_FOOT;
        yaw = 2 * M_PI / 180;
    } else {
        bs.shape = WT_SHAPE_SPHERE;
        bs.diameter = 0.25 * WT_INCH;
        bs.mass = 1.04e-3;
        v = 1170 * WT_FOOT;
        yaw = 0;
    }
    wt_body *b = NULL;
    if (wt__body_create(&bs, &b, NULL) != WT_OK) return 0;
    wt_target_spec ts;
    memset(&ts, 0, sizeof ts);
    ts.n_layers = 1;
    ts.layers[0].material = *wt_material_find("gelatin-20");
    ts.layers[0].thickness = INFINITY;
    wt_target *tg = NULL;
    wt__target_create(&ts, &tg, NULL);
    const wt_retard_ref *ref = wt_retard_ref_find(WT_RETARD_DEFAULT_REF);
    wt_traj_rigid rig;
    wt__traj_rigid_of_body(b, &rig);
    wt_traj_opts o;
    wt__traj_opts_default(&o);
    o.stepper = stepper;
    wt_traj_launch l = {wt_v3(0, 0, 0), wt_v3(1, 0, 0), wt_v3(0, 0, 0), v, yaw};
    double wall[RUNS], cpu[RUNS];
    wt_traj tr;
    wt__traj_init(&tr);
    int ok = 1;
    for (int k = 0; k < RUNS && ok; k++) {
        double t0 = bench_now(), c0 = bench_cpu_now();
        ok = wt__traj6d_solve(&rig, tg, ref, wt_material_find("gelatin-20"), &o, &l, &tr, &out->st, NULL) == WT_OK;
        cpu[k] = bench_cpu_now() - c0;
        wall[k] = bench_now() - t0;
    }
    out->wall = bench_median(wall, RUNS);
    out->cpu = bench_median(cpu, RUNS);
    out->n_el = rig.n_els;
    out->depth = tr.depth;
    out->angle = final_angle(&tr);
    wt__traj_clear(&tr);
    wt__target_free(tg);
    wt__body_free(b);
    return ok;
}

static int bench_run(row *out)
{
    static const char *text = "{\"projectile\": {\"shape\": \"cut_cylinder\", \"diameter\": \"0.30 in\", \"length\": "
                              "\"0.60 in\", \"cut_angle\": \"45 deg\", \"mass\": \"4.10 g\"}, \"impact\": {\"velocity\": "
                              "\"1000 ft/s\", \"yaw\": \"2 deg\"}, \"target\": {\"layers\": [{\"material\": "
                              "\"gelatin-20\"}]}}";
    wt_case *c = NULL;
    if (wt_case_parse(text, strlen(text), &c, NULL) != WT_OK) return 0;
    double wall[RUNS], cpu[RUNS];
    int ok = 1;
    for (int k = 0; k < RUNS && ok; k++) {
        double t0 = bench_now(), c0 = bench_cpu_now();
        wt_result *r = NULL;
        wt_progress pg;
        wt_progress_init(&pg);
        ok = wt_run(c, &r, &pg) == WT_OK;
        cpu[k] = bench_cpu_now() - c0;
        wall[k] = bench_now() - t0;
        out->st.rhs_evals = pg.rhs_evals;
        out->st.steps = pg.ode_steps;
        wt_result_free(r);
    }
    out->wall = bench_median(wall, RUNS);
    out->cpu = bench_median(cpu, RUNS);
    wt_case_free(c);
    return ok;
}

int main(void)
{
    wt_init();
    row base, w2, w2r, w8, run;
    memset(&run, 0, sizeof run);
    if (!bench_solve(0, 2000, WT_STEPPER_DOPRI5, &base) || !bench_solve(1, 2000, WT_STEPPER_DOPRI5, &w2) ||
        !bench_solve(1, 2000, WT_STEPPER_RKF45, &w2r) || !bench_solve(1, 8000, WT_STEPPER_DOPRI5, &w8) || !bench_run(&run))
        return 1;
    printf("## Rigid-body trajectory engine (bench/bench_traj.c)\n\n"
           "The .30 wedge (0.30 in x 0.60 in, 45 deg cut, 4.10 g) at 1000 ft/s and 2 deg yaw into 20%% gelatin, "
           "6 DOF, sphere-consistent law, rtol %.0e, v_eps %.1f m/s; median of %d solves (body and target built "
           "once, outside the timing, except in the wt_run row). Wall-clock and process CPU time; the machine is "
           "shared, so CPU time is the one to read against the target.\n\n"
           "| what | elements | depth (in) | final angle (deg) | steps | RHS evaluations | wall median | CPU median | CPU per RHS | ratio to baseline (CPU) |\n"
           "|---|---|---|---|---|---|---|---|---|---|\n",
           WT_TRAJ_DEFAULT_RTOL, WT_TRAJ_DEFAULT_V_EPS, RUNS);
    printf("| 0.25 in sphere, 1170 ft/s (baseline) | %zu | %.4f | %.2f | %ld | %ld | %.1f ms | %.2f ms | %.2f us | 1.0 |\n",
           base.n_el, base.depth / WT_INCH, base.angle, base.st.steps, base.st.rhs_evals, base.wall * 1e3, base.cpu * 1e3,
           base.cpu / base.st.rhs_evals * 1e6);
    printf("| wedge, 1000 ft/s (target < 10 ms) | %zu | %.4f | %.2f | %ld | %ld | %.1f ms | %.2f ms | %.2f us | %.2f |\n",
           w2.n_el, w2.depth / WT_INCH, w2.angle, w2.st.steps, w2.st.rhs_evals, w2.wall * 1e3, w2.cpu * 1e3,
           w2.cpu / w2.st.rhs_evals * 1e6, w2.cpu / base.cpu);
    printf("| wedge, 1000 ft/s, RKF45 (the previous pair) | %zu | %.4f | %.2f | %ld | %ld | %.1f ms | %.2f ms | %.2f us | "
           "%.2f |\n",
           w2r.n_el, w2r.depth / WT_INCH, w2r.angle, w2r.st.steps, w2r.st.rhs_evals, w2r.wall * 1e3, w2r.cpu * 1e3,
           w2r.cpu / w2r.st.rhs_evals * 1e6, w2r.cpu / base.cpu);
    printf("| wedge, 1000 ft/s | %zu | %.4f | %.2f | %ld | %ld | %.1f ms | %.2f ms | %.2f us | %.2f |\n", w8.n_el,
           w8.depth / WT_INCH, w8.angle, w8.st.steps, w8.st.rhs_evals, w8.wall * 1e3, w8.cpu * 1e3,
           w8.cpu / w8.st.rhs_evals * 1e6, w8.cpu / base.cpu);
    printf("| wedge through wt_run (case, body, 200 samples, JSON) | 2000 requested | | | %ld | %ld | %.1f ms | %.2f ms "
           "| | %.2f |\n\n",
           run.st.steps, run.st.rhs_evals, run.wall * 1e3, run.cpu * 1e3, run.cpu / base.cpu);
    return 0;
}
