/* test_barrier.c - the membrane-failure barrier model (barrier.h): the pressure, energy density,
 * perforation and residual velocities against their formulas, and the 1-D closed form through a
 * barrier layer (traj1d) against the energy balance. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "barrier.h"
#include "check.h"
#include "traj1d.h"
#include <wt/wt.h>

/* Runs a case (JSON text) and returns its exit velocity (NaN unless perforated); *depth (may be
 * NULL) receives penetration.depth_m. */
static double run_case(const char *text, const char **outcome, double *depth)
{
    wt_case *c = NULL;
    wt_result *r = NULL;
    wt_error err = {0};
    double v = NAN;
    *outcome = "error";
    if (wt_case_parse(text, strlen(text), &c, &err) == WT_OK && wt_run(c, &r, NULL) == WT_OK) {
        json_t *pen = json_object_get(wt_result_json(r), "penetration");
        static char buf[32];
        snprintf(buf, sizeof buf, "%s", json_string_value(json_object_get(pen, "outcome")));
        *outcome = buf;
        v = json_real_value(json_object_get(pen, "exit_velocity_mps"));
        if (depth) *depth = json_real_value(json_object_get(pen, "depth_m"));
    } else {
        fprintf(stderr, "# %s: %s\n", err.path, err.message);
    }
    wt_result_free(r);
    wt_case_free(c);
    return v;
}

int main(void)
{
    const wt_material *peri = wt_material_find("pericardium"), *skin = wt_material_find("skin");
    double pb = wt__barrier_pressure(peri);
    CHECK_REL(pb, WT_BARRIER_K * 22e6 * 0.30, 1e-12, "p_b = K sigma_u eps_f (B-1)");
    CHECK_REL(wt__barrier_energy_density(skin, 2e-3), WT_BARRIER_K * 21.6e6 * 0.54 * 2e-3, 1e-12, "e_b = p_b h (B-2)");
    double e_mm2 = wt__barrier_energy_density(skin, 2e-3) * 1e-6;
    CHECK(e_mm2 > 0.10 && e_mm2 < 0.24, "skin (2 mm) energy density %.3f J/mm2 inside the published 0.10-0.24", e_mm2);
    wt_material nofail = *peri;
    nofail.prop[WT_MP_FAILURE_STRAIN] = NAN;
    CHECK(isnan(wt__barrier_pressure(&nofail)), "no failure strain: no barrier pressure");
    /* The LV's 3 mm steel cylinder (3 mm long): m = rho pi r^2 L, A = pi r^2. */
    double A = M_PI * 1.5e-3 * 1.5e-3, m = 7850 * A * 3e-3;
    double vb = wt__barrier_perforation_velocity(peri, 1.5e-3, m, A);
    CHECK_REL(0.5 * m * vb * vb, pb * A * 1.5e-3, 1e-12, "v_b: kinetic energy = p_b A h (B-3)");
    CHECK(vb < 91.44, "the 3 mm cylinder perforates the default pericardium at 300 ft/s (v_b = %.1f m/s)", vb);
    CHECK_REL(wt__barrier_residual_velocity(152.4, vb), sqrt(152.4 * 152.4 - vb * vb), 1e-14, "residual: energy balance");
    CHECK(wt__barrier_residual_velocity(0.9 * vb, vb) == 0.0, "below v_b no residual velocity");

    /* 1-D closed form: the barrier as alpha = p_b A / m over h, then a half-space. */
    wt_traj1d_layer lay[2] = {{{pb * A / m, 0, 0}, 1.5e-3}, {{2e4, 50, 30}, INFINITY}};
    wt_traj1d t;
    wt_error err = {0};
    CHECK(wt__traj1d_solve(lay, 2, 91.44, 0.01, 50, &t, &err) == WT_OK && t.n_cross == 2, "solve through a barrier");
    CHECK_REL(t.cross[0].v_out, wt__barrier_residual_velocity(91.44, vb), 1e-9, "exit speed = residual velocity");
    CHECK(t.depth > 1.5e-3, "the body enters the layer behind the barrier (depth %.3g m)", t.depth);
    wt__traj1d_clear(&t);
    double v_slow = 0.6 * vb;
    CHECK(wt__traj1d_solve(lay, 2, v_slow, 0.01, 50, &t, &err) == WT_OK && t.n_cross == 1, "a slow body stays in it");
    CHECK_REL(t.depth, 1.5e-3 * (v_slow / vb) * (v_slow / vb), 1e-9, "stop depth h (v/v_b)^2 inside the barrier");
    CHECK_REL(t.time, 2 * t.depth / v_slow, 1e-9, "constant force: time 2 x / v");
    wt__traj1d_clear(&t);

    /* The rigid-body engine, per element: a 3 mm steel cylinder through 2 mm of skin alone. Flat face
     * first, the face carries p_b over the whole layer; at yaw psi with the orientation held (dof 1)
     * every advancing element crosses the layer once, so the work is p_b h times the projected area
     * pi r^2 cos psi + 2 r L sin psi of the advancing surface: partial engagement integrated exactly. */
    wt_init();
    const char *outcome;
    double ps = wt__barrier_pressure(skin), h = 2e-3, v0 = 150.0;
    static const char fmt[] = "{\"projectile\": {\"shape\": \"cylinder\", \"diameter\": \"3 mm\", \"length\": "
                              "\"3 mm\", \"material\": \"steel\"}, \"impact\": {\"velocity\": \"150 m/s\", \"yaw\": "
                              "\"%g deg\"}, \"target\": {\"layers\": [{\"material\": \"skin\", \"thickness\": \"2 mm\"}]}, "
                              "\"model\": {\"dof\": %d}, \"outputs\": [\"penetration\"]}";
    char text[600];
    for (int k = 0; k < 2; k++) {
        double yaw = k ? 30.0 : 0.0, psi = yaw * M_PI / 180;
        snprintf(text, sizeof text, fmt, yaw, k ? 1 : 6);
        double ve = run_case(text, &outcome, NULL);
        double Ap = M_PI * 1.5e-3 * 1.5e-3 * cos(psi) + 2 * 1.5e-3 * 3e-3 * sin(psi);
        double want = sqrt(v0 * v0 - 2 * ps * h * Ap / m);
        CHECK(strcmp(outcome, "perforated") == 0, "engine, yaw %g deg: perforated (%s)", yaw, outcome);
        CHECK_REL(ve, want, 2e-3, "engine, yaw %g deg: exit speed by the per-element energy balance", yaw);
    }
    snprintf(text, sizeof text, fmt, 0.0, 6);
    memcpy(strstr(text, "150 m/s"), " 60 m/s", 7); /* below v_b = 0.5 sqrt(...) */
    run_case(text, &outcome, NULL);
    CHECK(strcmp(outcome, "no_penetration") == 0, "engine: a fragment below v_b does not perforate (%s)", outcome);

    /* Acceptance: the seed's 3 mm steel cylinder (3 mm long) on the left ventricle's default
     * pericardium (1.5 mm) at 500 and 300 ft/s perforates it; at 150 ft/s it stops inside it. */
    static const double fps[3] = {500, 300, 150};
    for (int k = 0; k < 3; k++) {
        snprintf(text, sizeof text,
                 "{\"projectile\": {\"shape\": \"cylinder\", \"diameter\": \"3 mm\", \"length\": \"3 mm\", "
                 "\"material\": \"steel\"}, \"impact\": {\"velocity\": \"%g ft/s\"}, \"target\": {\"model\": "
                 "\"left_ventricle\"}, \"model\": {\"dof\": 6}, \"outputs\": [\"penetration\"]}",
                 fps[k]);
        double depth = NAN;
        run_case(text, &outcome, &depth);
        if (k < 2)
            CHECK(strcmp(outcome, "stopped") == 0 && depth > 1.5e-3,
                  "LV, 3 mm cylinder at %g ft/s: through the pericardium (%s at %.2f mm)", fps[k], outcome, depth * 1e3);
        else
            CHECK(strcmp(outcome, "no_penetration") == 0 && depth > 0 && depth < 1.5e-3,
                  "LV, 3 mm cylinder at %g ft/s: no_penetration with its depth inside the barrier (%.2f mm)", fps[k],
                  depth * 1e3);
    }
    return check_done();
}
