/* val_tract.c - the wound tract, its strains and the bleeding of a beating heart (seed sections
 * 2.2.4, 2.3.1, 2.3.4 and the conclusions).
 *
 * The seed's Figure 43 case (0.25 in steel sphere, 1.04 g, 10% gelatin, 1510 ft/s, lateral
 * velocity 10% of the cutting speed) end to end with its acceptance (permanent tract nowhere
 * wider than the sphere, temporary cavity above twice its radius and falling again before the
 * end) and plots of r_temporary_max(s), r_permanent(s); the lattice's energy bookkeeping and
 * its convergence with masses per chain and with the step tolerance; the sensitivity to the
 * assumed constants; strains against the closed-form Lame solution and along the Figure 43
 * tract at the seed's offsets (Figures 51-55); the bleeding model against Poiseuille's closed
 * forms, on a constructed wall tract, and through the left-ventricle target.
 * --check prints TAP checks (reduced resolution); --doc DIR writes DIR/tract.md and SVG plots.
 */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cavity.h"
#include "check.h"
#include "fixture.h"
#include "heart.h"
#include "lattice.h"
#include "material.h"
#include "strain.h"
#include "target.h"
#include "tract_case.h"
#include <wt/units.h>
#include "vdoc.h"
#include <wt/wt.h>

#define R_SPH (0.25 * WT_INCH / 2)

static double cpu_now(void) { return (double)clock() / CLOCKS_PER_SEC; }

static json_t *run_case(const char *text, double *cpu)
{
    wt_case *c = NULL;
    wt_error err = {0};
    if (wt_case_parse(text, strlen(text), &c, &err) != WT_OK) {
        fprintf(stderr, "case: %s at %s\n", err.message, err.path);
        return NULL;
    }
    wt_result *r = NULL;
    wt_progress pg;
    wt_progress_init(&pg);
    double t0 = cpu_now();
    wt_status s = wt_run(c, &r, &pg);
    if (cpu) *cpu = cpu_now() - t0;
    json_t *o = s == WT_OK ? json_incref(wt_result_json(r)) : NULL;
    if (s != WT_OK) fprintf(stderr, "run: %s\n", pg.err.message);
    wt_result_free(r);
    wt_case_free(c);
    return o;
}

static double *series(json_t *sec, const char *key, size_t *n)
{
    json_t *a = json_object_get(sec, key);
    *n = json_array_size(a);
    double *v = malloc((*n + 1) * sizeof *v);
    for (size_t i = 0; i < *n; i++) {
        json_t *e = json_array_get(a, i);
        v[i] = json_is_number(e) ? json_number_value(e) : NAN;
    }
    return v;
}

/* ---- Figure 43 ---------------------------------------------------------------------------- */

static json_t *fig43(vdoc *d, int full)
{
    char text[2048];
    snprintf(text, sizeof text,
             "{\"projectile\": {\"shape\": \"sphere\", \"diameter\": \"0.25 in\", \"mass\": \"1.04 g\", \"material\": \"steel\"},"
             " \"impact\": {\"velocity\": \"1510 ft/s\"}, \"target\": {\"layers\": [{\"material\": \"gelatin-10\"}]},"
             " \"cavity\": {\"stations\": %d, \"lateral\": {\"method\": \"fraction\", \"fraction\": 0.10},"
             "   \"lattice\": {\"masses\": %d},"
             "   \"strain\": {\"offsets\": [\"0 cm\", \"2.5 cm\", \"5 cm\", \"7.5 cm\", \"10 cm\"]}},"
             " \"outputs\": [\"penetration\", \"tract\", \"strain\"]}",
             full ? 50 : 30, full ? 24 : 12);
    double cpu;
    json_t *res = run_case(text, &cpu);
    if (!res) {
        CHECK(0, "Figure 43 case runs");
        return NULL;
    }
    json_t *tr = json_object_get(res, "tract");
    size_t n;
    double *s = series(tr, "s_m", &n), *rp = series(tr, "r_permanent_m", &n), *rt = series(tr, "r_temporary_max_m", &n),
           *r0 = series(tr, "r_initial_m", &n), *vl = series(tr, "lateral_velocity_mps", &n),
           *vc = series(tr, "cutting_velocity_mps", &n), *rd = series(tr, "r_damage_m", &n);
    double depth = json_real_value(json_object_get(json_object_get(res, "penetration"), "depth_m"));
    double max_rp = 0, max_rt = 0, last_rt = NAN;
    size_t k_above = n, k_below = n;
    for (size_t k = 0; k < n; k++) {
        if (!(r0[k] > 0)) continue;
        max_rp = fmax(max_rp, rp[k]);
        max_rt = fmax(max_rt, rt[k]);
        last_rt = rt[k];
        if (rt[k] > 2 * R_SPH && k_above == n) k_above = k;
        if (rt[k] < 2 * R_SPH && k_above < n && k_below == n) k_below = k;
    }
    json_t *lat = json_object_get(tr, "lattice");
    double eerr = json_real_value(json_object_get(lat, "max_energy_error"));
    int all_decayed = 1;
    for (size_t k = 0; k < json_array_size(json_object_get(lat, "decayed")); k++)
        all_decayed &= json_is_true(json_array_get(json_object_get(lat, "decayed"), k));
    CHECK(max_rp < R_SPH, "Figure 43: permanent tract nowhere wider than the sphere (largest %.3f R)", max_rp / R_SPH);
    CHECK(max_rt > 2 * R_SPH, "Figure 43: temporary cavity above twice the sphere's radius (%.2f R)", max_rt / R_SPH);
    int falling = 1;
    for (size_t k = n / 2; k + 2 < n; k++) falling &= rt[k + 1] < rt[k];
    CHECK(falling && last_rt < 0.4 * max_rt, "the temporary cavity falls over the second half of the track (to %.2f R)",
          last_rt / R_SPH);
    if (full)
        CHECK(k_below < n && last_rt < 2 * R_SPH, "and below 2 R before the end of the track (%.2f R at s = %.3f m)",
              k_below < n ? rt[k_below] / R_SPH : NAN, k_below < n ? s[k_below] : NAN);
    CHECK(eerr < 1e-6, "Figure 43: lattice energy given = kinetic + stored + dissipated to %.2g", eerr);
    CHECK(all_decayed, "Figure 43: the motion decays at every station");

    vdoc_printf(d, "## Wound tract: temporary and permanent cavities (seed section 2.3.1, Figure 43)\n\n"
                   "The seed's Figure 43 case: a 0.25 in steel sphere (1.04 g) through 10%% gelatin at 1510 ft/s, "
                   "the cavity wall set in motion at 10%% of the cutting speed (the seed's estimate from video). "
                   "`clients/examples/sphere-gelatin10-tract.json`, run with %zu stations and %d masses per chain "
                   "(%.1f s CPU). The 1-DOF trajectory stops at %.3f m.\n\n",
                n, full ? 24 : 12, cpu, depth);
    vdoc_printf(d, "| acceptance | result |\n|---|---|\n"
                   "| permanent tract nowhere wider than the projectile | largest r_permanent = %.3f R |\n"
                   "| temporary cavity above 2 R | largest r_temporary_max = %.2f R |\n"
                   "| and falling again before the end of the track | below 2 R from s = %.3f m (track %.3f m) |\n"
                   "| lattice energy identity | worst relative error %.1e |\n\n",
                max_rp / R_SPH, max_rt / R_SPH, k_below < n ? s[k_below] : NAN, s[n - 1], eerr);
    vdoc_printf(d, "| s (m) | swept r_0 (mm) | v_cut (m/s) | v_L (m/s) | r_temporary_max (mm) | r_permanent (mm) | torn to (mm) |\n"
                   "|---|---|---|---|---|---|---|\n");
    for (size_t k = 0; k < n; k += n > 25 ? 5 : 2)
        vdoc_printf(d, "| %.3f | %.3f | %.1f | %.2f | %.2f | %.3f | %.2f |\n", s[k], r0[k] * 1e3, vc[k], vl[k], rt[k] * 1e3,
                    rp[k] * 1e3, rd[k] * 1e3);
    vdoc_printf(d, "\nThe seed's Figure 43 is an image without numbers and the shared data hold no temporary-cavity "
                   "measurements, so there is no experiment to compare with here: the checks are the acceptance "
                   "statements above. The permanent radius sits near the reference radius of the wall material, "
                   "r_0 / (1 + e_f) (the wall is at its failure strain when the sphere has pushed it to its own "
                   "radius), plus the residual set; the temporary cavity grows with the lateral velocity and falls "
                   "with it as the sphere slows, to the swept radius where it stops.\n\n");
    double *rtm = malloc(n * sizeof *rtm), *rpm = malloc(n * sizeof *rpm), *r0m = malloc(n * sizeof *r0m);
    for (size_t k = 0; k < n; k++) rtm[k] = rt[k] * 1e3, rpm[k] = rp[k] * 1e3, r0m[k] = r0[k] * 1e3;
    vplot_series ps[3] = {{s, rtm, (int)n, 0, 1, "r_temporary_max"},
                          {s, rpm, (int)n, 0, 9, "r_permanent"},
                          {s, r0m, (int)n, 1, 3, "swept radius"}};
    vdoc_plot(d, "tract_fig43.svg", "0.25 in steel sphere, 10% gelatin, 1510 ft/s (seed Figure 43)", "s (m)",
              "radius (mm)", ps, 3);
    free(rtm);
    free(rpm);
    free(r0m);
    free(s);
    free(rp);
    free(rt);
    free(r0);
    free(vl);
    free(vc);
    free(rd);
    return res;
}

/* ---- the lattice ---------------------------------------------------------------------------- */

static void entry_station(wt_lattice_params *p)
{
    const wt_material *g = wt_material_find("gelatin-10");
    wt__lattice_params_default(p);
    p->density = g->prop[WT_MP_DENSITY];
    p->modulus = g->prop[WT_MP_E];
    p->poisson = g->prop[WT_MP_POISSON];
    p->failure_strain = g->prop[WT_MP_FAILURE_STRAIN];
    p->residual_fraction = 0.10;
    double mu = 0.5 * p->modulus / (1 + p->poisson), cs = sqrt(mu / p->density);
    p->r_wall = R_SPH;
    p->viscosity = 0.10 * 2 * mu * p->r_wall / cs;
    p->r_outer = 20 * R_SPH;
    p->v_wall = 0.10 * 1510 * WT_FOOT * 0.99; /* the entry station's cutting speed, about */
    p->masses = 24;
    p->rtol = 1e-8;
    p->decay = 1e-4;
    double W = p->r_outer - p->r_wall / (1 + p->failure_strain);
    p->t_max = 200 * W / cs;
    p->dt_out = W / cs / 64;
}

static void lattice_section(vdoc *d, int full)
{
    wt_lattice_params p;
    wt_lattice_result r;
    wt_error err = {0};
    entry_station(&p);
    vdoc_printf(d, "## The spring lattice: energy and convergence\n\n"
                   "At the entry station of the Figure 43 case (gelatin-10: E = %.4g Pa, nu = %.2f, e_f = %.2f, "
                   "rho = %.1f kg/m3; v_L = %.1f m/s; outer radius 20 r_0; residual fraction 0.10; loss factor 0.10, "
                   "eta = %.3g Pa s). The energy identity E_in = K + U + D is evaluated after every step; D is the "
                   "hysteresis (including torn springs), the dashpots and the absorbing end.\n\n",
                p.modulus, p.poisson, p.failure_strain, p.density, p.v_wall, p.viscosity);
    double t0 = cpu_now();
    wt__lattice_run(&p, &r, NULL, &err);
    double cpu = cpu_now() - t0;
    vdoc_printf(d, "| E_in (J/m) | kinetic | stored | hysteresis | dashpots | radiated | worst error | steps | switches |\n"
                   "|---|---|---|---|---|---|---|---|---|\n"
                   "| %.4g | %.2e | %.3e | %.4g | %.4g | %.4g | %.1e | %ld | %ld |\n\n",
                r.e_input, r.e_kinetic, r.e_stored, r.e_hysteresis, r.e_viscous, r.e_boundary, r.energy_error, r.steps,
                r.events);
    CHECK(r.energy_error < 1e-6, "entry station: energy identity to %.2g (< 1e-6)", r.energy_error);
    CHECK_REL(r.e_kinetic + r.e_stored + r.e_dissipated, r.e_input, 1e-6, "entry station: final energy balance");
    (void)cpu;
    wt__lattice_result_clear(&r);

    /* masses per chain */
    int Ns_full[] = {8, 12, 24, 48, 96}, Ns_chk[] = {8, 12, 24, 48};
    int *Ns = full ? Ns_full : Ns_chk, nN = full ? 5 : 4;
    double rmax[5], rperm[5];
    vdoc_printf(d, "Convergence with masses per chain (rtol 1e-8):\n\n| masses | r_temporary_max (mm) | r_permanent (mm) | "
                   "energy error | steps | CPU (s) |\n|---|---|---|---|---|---|\n");
    for (int i = 0; i < nN; i++) {
        entry_station(&p);
        p.masses = Ns[i];
        t0 = cpu_now();
        wt__lattice_run(&p, &r, NULL, &err);
        cpu = cpu_now() - t0;
        rmax[i] = r.r_max;
        rperm[i] = r.r_perm;
        vdoc_printf(d, "| %d | %.5f | %.5f | %.1e | %ld | %.2f |\n", Ns[i], r.r_max * 1e3, r.r_perm * 1e3, r.energy_error,
                    r.steps, cpu);
        wt__lattice_result_clear(&r);
    }
    double d1 = fabs(rmax[nN - 1] - rmax[nN - 2]), d0 = fabs(rmax[nN - 2] - rmax[nN - 3]);
    CHECK(d1 < d0 && d1 < 1e-2 * rmax[nN - 1], "r_temporary_max converges with masses (last differences %.2g, %.2g m)", d0,
          d1);
    CHECK(fabs(rperm[nN - 1] - rperm[nN - 2]) < 0.05 * rperm[nN - 1], "r_permanent settles with masses (%.5g, %.5g m)",
          rperm[nN - 2], rperm[nN - 1]);
    /* step tolerance (the time step of the adaptive integrator) */
    double tols[] = {1e-6, 1e-7, 1e-8, 1e-9, 1e-10};
    double rt_t[5];
    vdoc_printf(d, "\nConvergence with the step tolerance (24 masses): the adaptive Prince-Dormand (8,9) steps with "
                   "the relative tolerance (absolute tolerances: rtol times the velocity scale on the velocities, "
                   "1e-3 rtol r_0 on the radii), branch switches located on the step's quintic interpolant to 1e-13 of "
                   "a step and taken on one step just past.\n\n| rtol | r_temporary_max (mm) | "
                   "r_permanent (mm) | energy error | steps |\n|---|---|---|---|---|\n");
    for (int i = 0; i < 5; i++) {
        entry_station(&p);
        p.rtol = tols[i];
        wt__lattice_run(&p, &r, NULL, &err);
        rt_t[i] = r.r_max;
        vdoc_printf(d, "| %.0e | %.7f | %.6f | %.1e | %ld |\n", tols[i], r.r_max * 1e3, r.r_perm * 1e3, r.energy_error,
                    r.steps);
        if (i == 2) CHECK(r.energy_error < 1e-6, "default tolerance 1e-8: energy error %.2g", r.energy_error);
        wt__lattice_result_clear(&r);
    }
    CHECK(fabs(rt_t[2] - rt_t[4]) < 1e-6 * rt_t[4] && fabs(rt_t[3] - rt_t[4]) < fabs(rt_t[1] - rt_t[4]) + 1e-15,
          "r_temporary_max converged in the tolerance (%.3g relative at 1e-8)", fabs(rt_t[2] - rt_t[4]) / rt_t[4]);
    vdoc_printf(d, "\nThe linear chain against its modal solution (assembled independently, GSL eigenvectors; "
                   "`tests/unit/test_lattice.c`): the wall displacement agrees to better than 1e-7 of its amplitude, and "
                   "the static Lame field of the held wall is the chain's equilibrium to second order in the spacing.\n\n");

    /* sensitivity to the assumed constants */
    struct {
        const char *name;
        double vals[3];
        int field;
    } sens[4] = {{"residual fraction phi", {0.0, 0.10, 0.30}, 0},
                 {"loss factor", {0.05, 0.10, 0.30}, 1},
                 {"outer radius / r_0", {10, 20, 40}, 2},
                 {"decay threshold", {1e-3, 1e-4, 1e-5}, 3}};
    vdoc_printf(d, "Sensitivity to the assumed constants (the middle value is the default):\n\n| constant | value | "
                   "r_temporary_max (mm) | r_permanent (mm) | end (s) |\n|---|---|---|---|---|\n");
    for (int k = 0; k < 4; k++)
        for (int i = 0; i < 3; i++) {
            if (!full && i != 1 && k != 0) continue;
            entry_station(&p);
            double mu = 0.5 * p.modulus / (1 + p.poisson), cs = sqrt(mu / p.density), v = sens[k].vals[i];
            if (sens[k].field == 0) p.residual_fraction = v;
            if (sens[k].field == 1) p.viscosity = v * 2 * mu * p.r_wall / cs;
            if (sens[k].field == 2) p.r_outer = v * R_SPH;
            if (sens[k].field == 3) p.decay = v;
            wt__lattice_run(&p, &r, NULL, &err);
            vdoc_printf(d, "| %s | %g | %.3f | %.4f | %.3f |\n", sens[k].name, v, r.r_max * 1e3, r.r_perm * 1e3, r.t_end);
            if (k == 0) CHECK(r.r_perm < p.r_wall, "phi = %g: permanent radius below the swept radius (%.3f r_0)", v, r.r_perm / p.r_wall);
            wt__lattice_result_clear(&r);
        }
    /* the velocity field confined to a layer one swept radius thick */
    for (int i = 0; i < 3; i++) {
        if (!full && i != 1) continue;
        double fac = i == 0 ? 10 : i == 1 ? 20 : 40;
        entry_station(&p);
        p.r_outer = fac * R_SPH;
        p.masses = (int)(24 * fac / 20);
        p.layer = R_SPH;
        wt__lattice_run(&p, &r, NULL, &err);
        vdoc_printf(d, "| outer radius / r_0, field confined to one r_0 | %g | %.3f | %.4f | %.3f |\n", fac, r.r_max * 1e3,
                    r.r_perm * 1e3, r.t_end);
        if (i == 1) CHECK(r.r_max < 2.2 * R_SPH, "confined field: a small temporary cavity (%.2f r_0)", r.r_max / R_SPH);
        wt__lattice_result_clear(&r);
    }
    vdoc_printf(d, "\nThe outer radius of the lattice matters most. The wall cannot move without the tissue around "
                   "it (the gelatin is nearly incompressible), so the passage sets up the field v_L R_0 / R through the "
                   "lattice, the region where the plane-strain idealisation holds; its energy, and with it the "
                   "temporary cavity, grows with that region (logarithmically in energy; faster in radius, since the "
                   "torn zone reaches far out in a gel that tears at 15%% strain). Beyond it the medium is its static "
                   "stiffness and a radiation dashpot, so the answer is no artefact of a rigid boundary: with the "
                   "field confined to a layer one swept radius thick (last rows) the temporary cavity is small and "
                   "the same for every outer radius. The outer radius is therefore a modelling constant, "
                   "20 r_0 by default (`cavity.lattice.outer_factor`), reported with the result. The permanent "
                   "radius hardly depends on any of them.\n\n");
}

/* ---- strains -------------------------------------------------------------------------------- */

static void strain_section(vdoc *d, json_t *res)
{
    /* Lame's thick cylinder, free outer surface, small strain */
    double E = 1e5, nu = 0.45, a = 0.003, b = 0.06, p = 50;
    double kk = (1 + nu) * p * a * a / (E * (b * b - a * a));
    double uw = kk * ((1 - 2 * nu) * a + b * b / a), A, B;
    wt__strain_displacement_coeffs(WT_STRAIN_FREE, a, b, nu, a + uw, &A, &B);
    vdoc_printf(d, "## Strains (seed section 2.3.4, Figures 44-55)\n\n"
                   "Against Lame's plane-strain thick cylinder (inner radius 3 mm, outer 6 cm free, E = 1e5 Pa, "
                   "nu = 0.45, inner pressure 50 Pa): the module's field driven by the same wall displacement.\n\n"
                   "| r (mm) | e_theta module | e_theta Lame | e_r module | e_r Lame |\n|---|---|---|---|---|\n");
    double worst = 0;
    for (int i = 0; i <= 4; i++) {
        double r = a + (b - a) * i / 4.0;
        wt_strain_state st;
        wt__strain_at(A, B, r, 0, &st);
        double et = kk * ((1 - 2 * nu) + b * b / (r * r)), er = kk * ((1 - 2 * nu) - b * b / (r * r));
        worst = fmax(worst, fmax(fabs(st.circumferential - et) / fabs(et), fabs(st.radial - er) / fabs(er)));
        vdoc_printf(d, "| %.1f | %.6e | %.6e | %.6e | %.6e |\n", r * 1e3, st.circumferential, et, st.radial, er);
    }
    CHECK(worst < 1e-6, "strain field = closed-form Lame (worst relative %.2g; finite-strain measures at 1e-4 strain)", worst);
    if (!res) return;
    json_t *st = json_object_get(res, "strain"), *offs = json_object_get(st, "offsets");
    size_t n;
    double *s = series(st, "s_m", &n);
    vdoc_printf(d, "\nThe Figure 43 tract: largest principal strain over all time at the wall and at the seed's offsets "
                   "into the gelatin (reference configuration), the analogue of Figures 51-55.\n\n| s (m) | wall |");
    for (size_t i = 1; i < json_array_size(offs); i++)
        vdoc_printf(d, " %.1f cm |", json_real_value(json_object_get(json_array_get(offs, i), "offset_m")) * 100);
    vdoc_printf(d, "\n|---|---|");
    for (size_t i = 1; i < json_array_size(offs); i++) vdoc_printf(d, "---|");
    vdoc_printf(d, "\n");
    int decreasing = 1;
    for (size_t k = 0; k + 1 < n; k += n > 25 ? 5 : 2) {
        vdoc_printf(d, "| %.3f |", s[k]);
        double prev = INFINITY;
        for (size_t i = 0; i < json_array_size(offs); i++) {
            double v = json_real_value(json_array_get(json_object_get(json_array_get(offs, i), "max_principal_over_time"), k));
            vdoc_printf(d, " %.4g |", v);
            decreasing &= v < prev;
            prev = v;
        }
        vdoc_printf(d, "\n");
    }
    CHECK(decreasing, "Figure 43 strains fall with the offset into the tissue at every station");
    vplot_series ps[5];
    double *ys[5] = {0};
    static const char *const labels[5] = {"wall", "2.5 cm", "5 cm", "7.5 cm", "10 cm"};
    size_t no = json_array_size(offs) < 5 ? json_array_size(offs) : 5;
    for (size_t i = 0; i < no; i++) {
        size_t m;
        ys[i] = series(json_array_get(offs, i), "max_principal_over_time", &m);
        for (size_t k = 0; k < m; k++) ys[i][k] = log10(fmax(ys[i][k], 1e-6));
        ps[i] = (vplot_series){s, ys[i], (int)m - 1, 0, (int)i + 1, labels[i]};
    }
    vdoc_plot(d, "tract_strain.svg", "Largest principal strain over time (Figure 43 tract)", "s (m)",
              "log10 strain", ps, (int)no);
    for (size_t i = 0; i < no; i++) free(ys[i]);
    free(s);
}

/* ---- bleeding ------------------------------------------------------------------------------- */

static wt_heart_spec *heart_spec(const char *json)
{
    json_error_t je;
    json_t *sec = json_loads(json, 0, &je), *resd = json_object();
    wt_error err = {0};
    wt_parser p;
    wt__parser_init(&p, &err);
    wt_heart_spec *h = NULL;
    wt__heart_spec_parse(&p, sec, resd, &h);
    json_decref(sec);
    json_decref(resd);
    return h;
}

static void bleeding_section(vdoc *d, int full)
{
    vdoc_printf(d, "## Bleeding through the wound in a beating left ventricle\n\n"
                   "Conductance against Poiseuille's closed forms (blood 3.5 mPa s): a compliant uniform tract "
                   "(r = 0.5 mm, L = 12 mm, G = 8 kPa, tissue pressure 0, no systolic strain, no end losses) has "
                   "Q = pi r^4 2G/(40 mu L) [(1 + P/2G)^5 - 1]; the marched frusta converge to it at second order:\n\n"
                   "| nodes | Q (mL/s) | relative error |\n|---|---|---|\n");
    wt_heart_spec *h = heart_spec("{\"intramyocardial\": 0, \"strain_circumferential\": 0, \"strain_longitudinal\": 0, "
                                  "\"entrance_loss\": 0, \"exit_loss\": 0}");
    double L = 0.012, r = 5e-4, G = 8e3, mu = 3.5e-3, plv = 120 * WT_MMHG;
    double exact = M_PI * pow(r, 4) / (8 * mu * L) * (2 * G / 5) * (pow(1 + plv / (2 * G), 5) - 1);
    double e_last = 0, e_prev = 0;
    for (int n = 6; n <= 96; n *= 2) {
        double *s = malloc(3 * n * sizeof *s), *rp = s + n, *rd = rp + n;
        for (int i = 0; i < n; i++) s[i] = L * i / (n - 1), rp[i] = rd[i] = r;
        wt_heart_wall w = {(size_t)n, s, rp, rd, G, mu, 1060};
        double q, amin, qo;
        int open;
        wt__heart_flow(h, &w, plv, 0, 0, &q, &open, &amin, &qo);
        e_prev = e_last;
        e_last = fabs(q - exact) / exact;
        vdoc_printf(d, "| %d | %.6f | %.2e |\n", n, q * 1e6, e_last);
        free(s);
    }
    CHECK(e_last < 3e-4 && e_prev / e_last > 3, "compliant tract flow -> closed form, second order (%.2g, ratio %.2f)", e_last,
          e_prev / e_last);
    wt__heart_spec_free(h);

    /* constructed wall tracts: permanent radius 0.4 mm, torn zone varied */
    vdoc_printf(d, "\nA tract built by hand through 1 cm of myocardium into the cavity (permanent radius 0.4 mm, "
                   "default cycle, 5 beats). The opening closes where the contracting muscle outside the damaged "
                   "zone squeezes the passive annulus shut (heart.c): a small wound with a wide damaged zone bleeds "
                   "only in diastole, a clean one all the time.\n\n| damaged radius (mm) | open fraction | volume lost "
                   "(mL) | always-open estimate (mL) |\n|---|---|---|---|\n");
    wt_target *tg = fixture_wall_on_blood(0.01);
    h = heart_spec("{\"steps_per_beat\": 400}");
    double rds[4] = {0.4e-3, 0.6e-3, 0.8e-3, 1.2e-3};
    wt_bleeding *keep = NULL;
    for (int j = 0; j < 4; j++) {
        wt_tract t;
        memset(&t, 0, sizeof t);
        t.n = 31;
        t.st = calloc(t.n, sizeof *t.st);
        for (size_t k = 0; k < t.n; k++) {
            wt_tract_station *S = &t.st[k];
            S->s = 0.0005 * k;
            S->c = wt_v3(S->s, 0, 0);
            S->T = wt_v3(1, 0, 0);
            int myo = S->s < 0.01;
            S->material = myo ? 0 : 1;
            S->r_perm = myo ? 0.4e-3 : 0;
            S->r_damage = myo ? rds[j] : 0;
        }
        wt_bleeding *o = NULL;
        wt__heart_run(h, &t, tg, &o, NULL);
        double of = o ? o->open_fraction : NAN, v = o ? o->volume_lost : NAN, vo = o ? o->volume_lost_always_open : NAN;
        vdoc_printf(d, "| %.1f | %.3f | %.3f | %.3f |\n", rds[j] * 1e3, of, v * 1e6, vo * 1e6);
        if (j == 2) {
            CHECK(of > 0 && of < 1 && v < vo, "torn to 2x the permanent radius: pulsatile (%.3f open), %.3g < %.3g mL", of,
                  v * 1e6, vo * 1e6);
            keep = o;
        } else {
            wt__bleeding_free(o);
        }
        free(t.st);
    }
    if (keep) {
        size_t n = keep->n;
        double *tt = malloc(4 * n * sizeof *tt), *q = tt + n, *qo = q + n, *pl = qo + n;
        size_t m = n / 5 * 2 + 1; /* two beats */
        for (size_t i = 0; tt && i < n; i++) {
            tt[i] = keep->t[i];
            q[i] = keep->flow[i] * 1e6;
            qo[i] = keep->flow_always_open[i] * 1e6;
            pl[i] = keep->pressure_lv[i] / (WT_MMHG * 10);
        }
        vplot_series ps[3] = {{tt, qo, (int)m, 0, 9, "always open"}, {tt, q, (int)m, 0, 1, "beating"},
                              {tt, pl, (int)m, 0, 3, "P_LV / 10 mmHg"}};
        if (tt) vdoc_plot(d, "tract_bleeding.svg", "Bleed flow through a 0.4 mm wound torn to 0.8 mm", "t (s)", "flow (mL/s)", ps, 3);
        free(tt);
        wt__bleeding_free(keep);
    }
    wt__heart_spec_free(h);
    wt__target_free(tg);

    /* the left-ventricle target */
    vdoc_printf(d, "\nThrough the left-ventricle target (`\"target\": {\"model\": \"left_ventricle\"}`), a 3 mm steel "
                   "cylinder (L/D = 1) with the 6-DOF engine, 5 beats:\n\n| impact | outcome | tract | open fraction | "
                   "volume lost (mL) | always-open (mL) |\n|---|---|---|---|---|---|\n");
    int vels[2] = {300, 900};
    for (int i = 0; i < 2; i++) {
        if (!full && i == 0) continue;
        char text[1024];
        snprintf(text, sizeof text,
                 "{\"projectile\": {\"shape\": \"cylinder\", \"diameter\": \"3 mm\", \"length\": \"3 mm\", \"material\": \"steel\"},"
                 " \"impact\": {\"velocity\": \"%d ft/s\"}, \"target\": {\"model\": \"left_ventricle\"}, \"model\": {\"dof\": 6},"
                 " \"cavity\": {\"stations\": %d, \"lattice\": {\"masses\": %d}}, \"heart\": {\"beats\": 5},"
                 " \"outputs\": [\"penetration\", \"tract\", \"bleeding\"]}",
                 vels[i], full ? 60 : 30, full ? 24 : 12);
        json_t *res = run_case(text, NULL);
        if (!res) continue;
        json_t *pen = json_object_get(res, "penetration"), *b = json_object_get(res, "bleeding");
        const char *outc = json_string_value(json_object_get(pen, "outcome"));
        double of = json_real_value(json_object_get(b, "open_fraction")), v = json_real_value(json_object_get(b, "volume_lost_m3")),
               vo = json_real_value(json_object_get(b, "volume_lost_always_open_m3"));
        int conn = json_is_true(json_object_get(b, "connected"));
        vdoc_printf(d, "| %d ft/s | %s, %.1f mm | %s | %.3f | %.3f | %.3f |\n", vels[i], outc,
                    json_real_value(json_object_get(pen, "depth_m")) * 1e3, conn ? "through the free wall" : "no path",
                    of, v * 1e6, vo * 1e6);
        if (vels[i] == 900)
            CHECK(conn && of > 0 && of < 1 && v < vo, "LV, 900 ft/s: pulsatile (%.3f open), %.3g < %.3g mL always open", of,
                  v * 1e6, vo * 1e6);
        json_decref(res);
    }
    if (full) {
        vdoc_printf(d, "\nThe same 900 ft/s case with other damage strains (the strain beyond which the tissue around "
                       "the tract no longer contracts):\n\n| damage_strain | open fraction | volume lost (mL) | "
                       "always-open (mL) |\n|---|---|---|---|\n");
        double dsv[3] = {0.1, 0.2, 0.3};
        for (int i = 0; i < 3; i++) {
            char text[1024];
            snprintf(text, sizeof text,
                     "{\"projectile\": {\"shape\": \"cylinder\", \"diameter\": \"3 mm\", \"length\": \"3 mm\", \"material\": \"steel\"},"
                     " \"impact\": {\"velocity\": \"900 ft/s\"}, \"target\": {\"model\": \"left_ventricle\"}, \"model\": {\"dof\": 6},"
                     " \"cavity\": {\"stations\": 60}, \"heart\": {\"beats\": 5, \"damage_strain\": %g},"
                     " \"outputs\": [\"bleeding\"]}",
                     dsv[i]);
            json_t *res = run_case(text, NULL);
            if (!res) continue;
            json_t *b = json_object_get(res, "bleeding");
            vdoc_printf(d, "| %g | %.3f | %.3f | %.3f |\n", dsv[i], json_real_value(json_object_get(b, "open_fraction")),
                        json_real_value(json_object_get(b, "volume_lost_m3")) * 1e6,
                        json_real_value(json_object_get(b, "volume_lost_always_open_m3")) * 1e6);
            json_decref(res);
        }
    }
    vdoc_printf(d, "\nAt the acceptance's 300 ft/s the trajectory stage reports no penetration: the threshold velocity "
                   "of the first region, the pericardium (E = 2 MPa in the material library), is about 544 ft/s, so "
                   "the case makes no tract. The heart model itself is exercised on the constructed tract above and "
                   "at 900 ft/s, where the cylinder perforates the free wall, crosses the cavity and stops in the "
                   "septum (a blind tract there, which does not bleed). The blunt cylinder at zero yaw gives no "
                   "geometric lateral velocity (its only leading face is normal to the path), so nothing tears "
                   "beyond the swept radius; the damaged zone that closes the wound in systole is the tissue whose "
                   "largest principal strain reached `heart.damage_strain` (0.2, assumed), here out to about 1.7 mm "
                   "around a 1 mm permanent hole. The always-open estimate is the rigid tract with the same end "
                   "losses.\n\n");
}

int main(int argc, char **argv)
{
    wt_init();
    vdoc d;
    int rc = vdoc_open(&d, argc, argv, "tract");
    if (rc) return rc;
    int full = d.md != NULL;
    json_t *res = fig43(&d, full);
    lattice_section(&d, full);
    strain_section(&d, res);
    bleeding_section(&d, full);
    json_decref(res);
    return vdoc_close(&d);
}
