/* val_barrier.c - the barrier (thin membrane) model of solver/trajectory/barrier.h against the
 * published perforation of human skin, and the heart's design point with it.
 *
 *   val_barrier --check      TAP checks (run by make test)
 *   val_barrier --doc DIR    writes DIR/barrier.md and DIR/img/barrier_*.svg
 *
 * 1. Skin. The constant K of p_b = K sigma_u eps_f (Eq. B-1) fitted by least squares in
 *    relative velocity to the minimal perforation velocities of human skin (lower extremities,
 *    unembalmed) by lead projectiles of DiMaio, Copeland, Besant-Matthews, Fletcher and Jones,
 *    "Minimal velocities necessary for perforation of skin by air gun pellets and bullets",
 *    J Forensic Sci 27:894-898 (1982), with the library's skin (Ni Annaidh et al. 2012: 21.6 MPa,
 *    0.54) 2 mm thick. The fit is closed form: v_b = sqrt(K) k_i with k_i = sqrt(2 sigma eps h A/m),
 *    so sqrt(K) = sum(k_i/V_i) / sum((k_i/V_i)^2). The predicted velocities then come from the
 *    solver itself (wt_run, closed form, bisection on the outcome of a skin layer over 10%
 *    gelatin), with their rms and worst errors, fitted and leave-one-out.
 * 2. The heart. The seed's two ventricle cases (section 2.1: a 3 mm steel cylinder, L/D 1, at
 *    300 ft/s and a 7 mm 45 deg wedge at 250 ft/s, sized by hydrocode to stop in the blood-
 *    filled cavity short of the septum) flown by the rigid-body engine into the default
 *    ventricle over impact velocity, at the nominal tissue properties and at the ends of their
 *    published ranges (pericardium strength, failure strain and thickness; wall thickness):
 *    where each stops and the velocity window in which it comes to rest in the cavity.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "barrier.h"
#include "case.h"
#include "check.h"
#include "material.h"
#include "target.h"
#include <wt/units.h>
#include "vdoc.h"
#include <wt/wt.h>

/* ---- 1. skin --------------------------------------------------------------------------- */

typedef struct skin_row {
    const char *projectile;
    double calibre_m, mass_kg, v_mps; /* minimal perforation velocity */
    double e_over_a;                  /* J/mm2 as the source reports it (m kg/cm2 x 0.0981) */
} skin_row;

#define GR WT_GRAIN
static const skin_row dimaio[] = {
    {".177 lead air gun pellet, 8.25 gr", 0.177 * WT_INCH, 8.25 * GR, 101.0, 1.86 * 0.0980665},
    {".22 lead air gun pellet, 16.5 gr", 0.22 * WT_INCH, 16.5 * GR, 75.0, 1.3 * 0.0980665},
    {".38 round-nose lead bullet, 113 gr", 0.357 * WT_INCH, 113 * GR, 58.0, 1.95 * 0.0980665},
};
#define N_SKIN (sizeof dimaio / sizeof dimaio[0])
#define SKIN_H 2.0e-3

static double area_of(const skin_row *r) { return 0.25 * M_PI * r->calibre_m * r->calibre_m; }

/* sqrt(K) k_i = v_b: k_i of row i (K = 1). */
static double k_of(const wt_material *skin, const skin_row *r)
{
    return sqrt(2 * skin->prop[WT_MP_FAILURE_STRESS] * skin->prop[WT_MP_FAILURE_STRAIN] * SKIN_H * area_of(r) / r->mass_kg);
}

/* Least-squares K in relative velocity over the rows, leaving out row `skip` (-1: none). */
static double fit_k(const wt_material *skin, int skip)
{
    double num = 0, den = 0;
    for (int i = 0; i < (int)N_SKIN; i++) {
        if (i == skip) continue;
        double q = k_of(skin, &dimaio[i]) / dimaio[i].v_mps;
        num += q;
        den += q * q;
    }
    double s = num / den;
    return s * s;
}

/* The outcome of one case (NULL on error, the message on stderr); *depth and *end (the region of
 * the final centre of mass, "" when not known) may be NULL. */
static const char *run_case(json_t *doc, double *depth, char end[32])
{
    static char outcome[32];
    wt_case *c = NULL;
    wt_result *res = NULL;
    wt_target *t = NULL;
    wt_error err = {0};
    const char *out = NULL;
    if (wt_case_from_json(doc, &c, &err) == WT_OK && wt_run(c, &res, NULL) == WT_OK &&
        wt__target_create(&c->target, &t, &err) == WT_OK) {
        json_t *pen = json_object_get(wt_result_json(res), "penetration");
        snprintf(outcome, sizeof outcome, "%s", json_string_value(json_object_get(pen, "outcome")));
        if (depth) *depth = json_number_value(json_object_get(pen, "depth_m"));
        if (end) {
            json_t *fp = json_object_get(pen, "final_position_m");
            wt_vec3 p = wt_v3(json_number_value(json_array_get(fp, 0)), json_number_value(json_array_get(fp, 1)),
                              json_number_value(json_array_get(fp, 2)));
            int idx = wt__target_material_index_at(t, p);
            snprintf(end, 32, "%s", !strcmp(outcome, "no_penetration") ? "pericardium"
                                    : idx >= 0                          ? wt__target_region_name(t, (size_t)idx)
                                                                        : "air");
        }
        out = outcome;
    } else {
        fprintf(stderr, "val_barrier: %s %s\n", err.path, err.message);
    }
    wt__target_free(t);
    wt_result_free(res);
    wt_case_free(c);
    return out;
}

/* The solver's perforation velocity of row r: bisection on the outcome of a sphere of the row's
 * calibre and mass on 2 mm of skin over 10% gelatin (closed form). */
static double solver_perforation_velocity(const skin_row *r)
{
    double lo = 1, hi = 1000;
    for (int it = 0; it < 40; it++) {
        double mid = 0.5 * (lo + hi);
        json_t *doc = json_pack("{s:{s:s,s:f,s:f},s:{s:f},s:{s:[{s:s,s:f},{s:s,s:s}]},s:[s]}", "projectile", "shape",
                                "sphere", "diameter", r->calibre_m, "mass", r->mass_kg, "impact", "velocity", mid,
                                "target", "layers", "material", "skin", "thickness", SKIN_H, "material", "gelatin-10",
                                "thickness", "1 m", "outputs", "penetration");
        const char *oc = run_case(doc, NULL, NULL);
        json_decref(doc);
        if (!oc) return NAN;
        if (strcmp(oc, "no_penetration") == 0)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

static void skin(vdoc *d)
{
    const wt_material *sk = wt_material_find("skin");
    double K = fit_k(sk, -1);
    CHECK_REL(WT_BARRIER_K, K, 0.005, "WT_BARRIER_K (%.3f) is the least-squares fit to DiMaio 1982 (%.4f)", WT_BARRIER_K, K);
    vdoc_printf(d, "## Barrier layers: perforation of skin\n\n"
                   "A layer thin against the projectile (skin, pericardium, fascia) fails in tension instead of "
                   "flowing like the half-space of the retardation law: solver/trajectory/barrier.h gives each "
                   "advancing surface element inside it the pressure p_b = K sigma_u eps_f (tensile strength times "
                   "failure strain), so perforating a layer of thickness h costs p_b h per unit presented area and "
                   "v_b = sqrt(2 p_b h A / m); above v_b the body leaves at sqrt(v^2 - v_b^2) (energy balance, "
                   "Lambert-Jonas with a = 1, p = 2), below it it stops inside the layer. K is fitted here, by least "
                   "squares in relative velocity, to the minimal velocities at which lead projectiles perforated "
                   "the skin of human lower extremities (DiMaio et al., J Forensic Sci 27:894, 1982), with the "
                   "library's skin (Ni Annaidh et al. 2012: sigma_u = 21.6 MPa, eps_f = 0.54) %.0f mm thick: "
                   "K = %.3f (WT_BARRIER_K = %.2f). The predicted velocities come from the solver (bin/wt's closed "
                   "form: a sphere of the projectile's calibre and mass on the skin over 10%% gelatin, bisection on "
                   "the outcome); leave-one-out refits K without the row it predicts.\n\n"
                   "| projectile | m/A | observed | predicted | error | leave-one-out | E/A observed | E/A model |\n"
                   "|---|---|---|---|---|---|---|---|\n",
                SKIN_H * 1e3, K, WT_BARRIER_K);
    double se = 0, worst = 0, se_loo = 0, worst_loo = 0;
    double sd_x[N_SKIN], v_obs[N_SKIN], v_pred[N_SKIN];
    for (size_t i = 0; i < N_SKIN; i++) {
        const skin_row *r = &dimaio[i];
        double vp = solver_perforation_velocity(r), vf = sqrt(WT_BARRIER_K) * k_of(sk, r);
        CHECK_REL(vp, vf, 1e-4, "%s: solver's perforation velocity = sqrt(2 p_b h A/m) (%.2f m/s)", r->projectile, vp);
        double vl = sqrt(fit_k(sk, (int)i)) * k_of(sk, r);
        double e = vp / r->v_mps - 1, el = vl / r->v_mps - 1;
        se += e * e;
        se_loo += el * el;
        if (fabs(e) > fabs(worst)) worst = e;
        if (fabs(el) > fabs(worst_loo)) worst_loo = el;
        sd_x[i] = r->mass_kg / area_of(r);
        v_obs[i] = r->v_mps;
        v_pred[i] = vp;
        vdoc_printf(d, "| %s | %.1f kg/m2 | %.0f m/s | %.1f m/s | %+.1f %% | %+.1f %% | %.3f J/mm2 | %.3f J/mm2 |\n",
                    r->projectile, sd_x[i], r->v_mps, vp, 100 * e, 100 * el,
                    0.5 * r->mass_kg * r->v_mps * r->v_mps / area_of(r) * 1e-6, wt__barrier_energy_density(sk, SKIN_H) * 1e-6);
    }
    double rms = sqrt(se / N_SKIN), rms_loo = sqrt(se_loo / N_SKIN);
    CHECK(rms < 0.12 && fabs(worst) < 0.15, "skin: rms %.1f %%, worst %.1f %% of the perforation velocity", 100 * rms,
          100 * worst);
    CHECK(fabs(worst_loo) < 0.25, "skin: worst leave-one-out error %.1f %%", 100 * worst_loo);
    double e_mm2 = wt__barrier_energy_density(sk, SKIN_H) * 1e-6;
    CHECK(e_mm2 > 0.10 && e_mm2 < 0.24, "skin energy density %.3f J/mm2 inside the published 0.10-0.24", e_mm2);
    vdoc_printf(d,
                "\nrms error %.1f %%, worst %+.1f %% (leave-one-out: rms %.1f %%, worst %+.1f %%). The model's energy "
                "density of 2 mm of skin, %.3f J/mm2, lies in the range reported for skin perforation (DiMaio's "
                "review, Am J Forensic Med Pathol 2:107, 1981: about 70 m/s and 2.1 m kg/cm2 = 0.21 J/mm2; "
                "0.10-0.24 J/mm2 across the skin-simulant literature). What the data show and the model does not: "
                "DiMaio's energy per area is not constant (0.13-0.19 J/mm2), the lightest pellet needing the most; "
                "a single energy density (the V50 law v ~ (m/A)^-1/2) leaves errors of this size, and three points "
                "from one source cannot separate it from a law with an intercept in sectional density. The "
                "pellets' diabolo shape and the bullet's round nose are taken as their calibre's disc.\n\n",
                100 * rms, 100 * worst, 100 * rms_loo, 100 * worst_loo, e_mm2);
    enum { NL = 50 };
    double lx[NL], ly[NL];
    for (int i = 0; i < NL; i++) {
        lx[i] = 5 + 120.0 * i / (NL - 1);
        double km = sqrt(2 * WT_BARRIER_K * sk->prop[WT_MP_FAILURE_STRESS] * sk->prop[WT_MP_FAILURE_STRAIN] * SKIN_H / lx[i]);
        ly[i] = km;
    }
    vplot_series s[3] = {{lx, ly, NL, 0, 1, "model: v_b = sqrt(2 p_b h / (m/A))"},
                         {sd_x, v_obs, (int)N_SKIN, 1, 3, "DiMaio et al. 1982, human skin"},
                         {sd_x, v_pred, (int)N_SKIN, 1, 9, "solver (closed form)"}};
    vdoc_plot(d, "barrier_skin.svg", "Perforation of human skin (2 mm, library properties) against sectional density",
              "sectional density m/A (kg/m2)", "perforation velocity (m/s)", s, 3);
}

/* ---- 2. the heart's design point ------------------------------------------------------- */

typedef struct lv_variant {
    const char *name;
    double peri_h, peri_stress, peri_strain, wall; /* m, Pa, -, m */
} lv_variant;

/* nominal, and the ends of the library's published ranges (solver/target/material.c): least and
 * most resistant */
static const lv_variant variants[3] = {
    {"nominal", 1.5e-3, 22e6, 0.30, 10e-3},
    {"least resistant", 0.7e-3, 11.5e6, 0.20, 6e-3},
    {"most resistant", 2.0e-3, 29e6, 0.40, 12e-3},
};

typedef struct lv_case {
    const char *file, *what;
    double design_fps;
} lv_case;
static const lv_case lv_cases[2] = {{"clients/examples/lv-cylinder-3mm.json", "3 mm steel cylinder, L/D 1", 300},
                                    {"clients/examples/lv-wedge-7mm.json", "7 mm 45 deg steel wedge, L/D 1", 250}};

/* Where the case comes to rest at v (m/s) in the variant: the region of the final centre of mass,
 * or "not perforated" (the pericardium held), "ricochet", "exit" (through the ventricle),
 * "embedded" (stopped with the centre of mass still outside);
 * *perforated (may be NULL) tells whether the pericardium was perforated. */
static const char *lv_rest(const lv_case *lc, const lv_variant *va, double v, double *depth, int *perforated)
{
    static char end[32];
    json_t *doc = json_load_file(lc->file, 0, NULL);
    if (!doc) return NULL;
    json_object_set_new(json_object_get(doc, "impact"), "velocity", json_real(v));
    json_object_set_new(doc, "outputs", json_pack("[s]", "penetration"));
    json_t *tg = json_object_get(doc, "target");
    json_object_set_new(tg, "pericardium_thickness", json_real(va->peri_h));
    json_object_set_new(tg, "wall_thickness", json_real(va->wall));
    json_object_set_new(tg, "materials", json_pack("{s:{s:s,s:f,s:f}}", "pericardium", "name", "pericardium",
                                                   "failure_stress", va->peri_stress, "failure_strain", va->peri_strain));
    double dep = NAN;
    const char *oc = run_case(doc, &dep, end);
    json_decref(doc);
    if (depth) *depth = dep;
    if (perforated) *perforated = oc && strcmp(oc, "no_penetration") != 0 && dep > va->peri_h;
    if (!oc) return NULL;
    if (!strcmp(oc, "no_penetration")) return "not perforated";
    if (!strcmp(oc, "ricochet")) return "ricochet";
    if (!strcmp(oc, "perforated")) return "exit";
    if (!strcmp(end, "air")) return "embedded (centre of mass outside)";
    return end;
}

/* The edge between v_a (rest region in the cavity iff in_a) and v_b: bisection, m/s. */
static double lv_edge(const lv_case *lc, const lv_variant *va, double va_v, double vb_v, int in_a)
{
    for (int it = 0; it < 7; it++) {
        double mid = 0.5 * (va_v + vb_v);
        const char *r = lv_rest(lc, va, mid, NULL, NULL);
        int in = r && !strcmp(r, "cavity");
        if (in == in_a)
            va_v = mid;
        else
            vb_v = mid;
    }
    return 0.5 * (va_v + vb_v);
}

enum { NV = 33 };

typedef struct lv_map {
    double v_fps[NV], depth_mm[NV];
    char rest[NV][48];
    double lo, hi; /* cavity window, m/s (NaN: none) */
} lv_map;

static void lv_sweep(const lv_case *lc, const lv_variant *va, int nv, lv_map *m)
{
    m->lo = m->hi = NAN;
    for (int i = 0; i < nv; i++) {
        m->v_fps[i] = 100 + 800.0 * i / (nv - 1);
        double depth = NAN;
        const char *r = lv_rest(lc, va, m->v_fps[i] * WT_FOOT, &depth, NULL);
        snprintf(m->rest[i], sizeof m->rest[i], "%s", r ? r : "error");
        m->depth_mm[i] = depth * 1e3;
    }
    for (int i = 0; i + 1 < nv; i++) {
        int a = !strcmp(m->rest[i], "cavity"), b = !strcmp(m->rest[i + 1], "cavity");
        if (!a && b && isnan(m->lo)) m->lo = lv_edge(lc, va, m->v_fps[i] * WT_FOOT, m->v_fps[i + 1] * WT_FOOT, 0);
        if (a && !b) m->hi = lv_edge(lc, va, m->v_fps[i] * WT_FOOT, m->v_fps[i + 1] * WT_FOOT, 1);
    }
}

static void heart(vdoc *d)
{
    int full = d->md != NULL, nvar = full ? 3 : 1, nv = full ? NV : 17;
    const wt_material *peri = wt_material_find("pericardium");
    double A = 0.25 * M_PI * 3e-3 * 3e-3, vb_cyl = wt__barrier_perforation_velocity(peri, 1.5e-3, 7850 * A * 3e-3, A);
    vdoc_printf(d, "## The heart's design point with a barrier pericardium\n\n"
                   "The seed's hydrocode study sized two fragments to come to rest in the blood-filled cavity of the "
                   "left ventricle short of the septum (section 2.1): a 3 mm steel cylinder (L/D 1) at 300 ft/s and a "
                   "7 mm 45 deg wedge at 250 ft/s. Here the rigid-body engine (dof 6, "
                   "clients/examples/lv-*.json) flies them into the default ventricle, whose pericardium is a "
                   "barrier, over impact velocity (%d velocities from 100 to 900 ft/s), with the tissue properties at "
                   "their nominal values and at the ends of their published ranges (pericardium: thickness "
                   "0.7-2.0 mm, tensile strength 11.5-29 MPa, failure strain 0.2-0.4; free wall 6-12 mm). Rest "
                   "region: where the centre of mass ends. Window: the impact velocities at which it rests in the "
                   "cavity (edges by bisection, 7 runs, +-%.1f ft/s).\n\n",
                nv, 800.0 / (nv - 1) / 256);
    for (int k = 0; k < 2; k++) {
        const lv_case *lc = &lv_cases[k];
        static lv_map maps[3];
        static char at[3][32];
        int perf[3] = {0}, seed_inside = 0;
        vplot_series s[3];
        double lo_min = INFINITY, lo_max = -INFINITY, hi_min = INFINITY, hi_max = -INFINITY;
        for (int j = 0; j < nvar; j++) {
            lv_sweep(lc, &variants[j], nv, &maps[j]);
            const char *r = lv_rest(lc, &variants[j], lc->design_fps * WT_FOOT, NULL, &perf[j]);
            snprintf(at[j], sizeof at[j], "%s", r ? r : "error");
            if (isfinite(maps[j].lo)) lo_min = fmin(lo_min, maps[j].lo), lo_max = fmax(lo_max, maps[j].lo);
            if (isfinite(maps[j].hi)) hi_min = fmin(hi_min, maps[j].hi), hi_max = fmax(hi_max, maps[j].hi);
            if (lc->design_fps * WT_FOOT > maps[j].lo && lc->design_fps * WT_FOOT < maps[j].hi) seed_inside |= 1 << j;
            s[j] = (vplot_series){maps[j].v_fps, maps[j].depth_mm, nv, 0, 1 + j, variants[j].name};
        }
        CHECK(perf[0], "%s at %.0f ft/s perforates the default pericardium (centre of mass at rest in %s)", lc->what,
              lc->design_fps, at[0]);
        CHECK(isfinite(maps[0].lo) && isfinite(maps[0].hi) && maps[0].hi > maps[0].lo,
              "%s: a velocity window to rest in the cavity exists (%.0f-%.0f ft/s)", lc->what, maps[0].lo / WT_FOOT,
              maps[0].hi / WT_FOOT);
        if (!full) continue;
        vdoc_printf(d, "### %s (seed: %.0f ft/s, at rest in the cavity)\n\n"
                       "| properties | at %.0f ft/s: rests in | pericardium | cavity window |\n|---|---|---|---|\n",
                    lc->what, lc->design_fps, lc->design_fps);
        for (int j = 0; j < nvar; j++)
            vdoc_printf(d, "| %s | %s | %s | %.0f-%.0f ft/s |\n", variants[j].name, at[j],
                        perf[j] ? "perforated" : "held", maps[j].lo / WT_FOOT, maps[j].hi / WT_FOOT);
        vdoc_printf(d, "\nOver the property ranges the window's lower edge lies at %.0f-%.0f ft/s and its upper edge at "
                       "%.0f-%.0f ft/s; the seed's %.0f ft/s is inside it %s. Rest regions over velocity (nominal): ",
                    lo_min / WT_FOOT, lo_max / WT_FOOT, hi_min / WT_FOOT, hi_max / WT_FOOT, lc->design_fps,
                    seed_inside & 1 ? "at the nominal properties"
                    : seed_inside   ? "only toward the least resistant end of the ranges"
                                    : "for none of the property sets");
        for (int i = 0; i < nv; i++)
            if (i == 0 || strcmp(maps[0].rest[i], maps[0].rest[i - 1]))
                vdoc_printf(d, "%s%s from %.0f ft/s", i ? ", " : "", maps[0].rest[i], maps[0].v_fps[i]);
        vdoc_printf(d, ".\n\n");
        char file[64], title[128];
        snprintf(file, sizeof file, "barrier_lv_%s.svg", k ? "wedge" : "cylinder");
        snprintf(title, sizeof title, "%s into the left ventricle: depth at rest", lc->what);
        vdoc_plot(d, file, title, "impact velocity (ft/s)", "centre-of-mass travel at rest (mm)", s, nvar);
    }
    vdoc_printf(d,
                "Against the seed's design statement. With the pericardium as a barrier the 3 mm cylinder perforates "
                "it from %.0f ft/s at normal incidence (v_b of barrier.h at the nominal properties), which the "
                "half-space law, scaling the gelatin calibration by the membrane's modulus, could not do at any of "
                "the seed's velocities. Past the pericardium the free wall's half-space law (myocardium scaled from "
                "20%% gelatin by its quasistatic properties) stops both fragments in the wall at the seed's "
                "velocities unless the tissues sit at the least resistant end of their ranges; the windows lie "
                "higher. Within a window the centre of mass ends in the cavity, in practice with the nose against "
                "the septum: blood has no static resistance (alpha = 0), so a fragment that enters the cavity is "
                "slowed only by the fluid's inertial and viscous terms and reaches the far wall; the window closes "
                "where the centre of mass crosses into the septum. The seed's hydrocode used constitutive fits of "
                "its own (not tabulated) and an imaged heart; these published-property results stand where they "
                "differ, and the spread of the windows over the property ranges is their uncertainty.\n\n",
                vb_cyl / WT_FOOT);
}

int main(int argc, char **argv)
{
    vdoc d;
    int rc = vdoc_open(&d, argc, argv, "barrier");
    if (rc) return rc;
    wt_init();
    skin(&d);
    heart(&d);
    return vdoc_close(&d);
}
