/* test_cavity.c - the swept cavity, lateral velocity and tract record (solver/tract/cavity.c) on
 * trajectories built here with known geometry: a sphere on a straight line (the swept section is
 * its own circle, closed by a spherical cap where it stops), on a circular arc, through a slab
 * (perforation), into a fluid; the geometric lateral velocity of a sphere against its closed
 * form pi/8 v; the seed's 2-D key-point traces; the case section's errors. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <string.h>

#include "case.h"
#include "cavity.h"
#include "check.h"
#include "parse.h"
#include "strain.h"
#include "target.h"
#include "traj.h"
#include "tract_case.h"
#include "tract_json.h"

#define R_SPH 0.003175

static wt_cavity_spec *spec_from(const char *json, wt_error *err)
{
    json_error_t je;
    json_t *sec = json ? json_loads(json, 0, &je) : NULL;
    json_t *res = json_object();
    wt_parser p;
    wt__parser_init(&p, err);
    wt__parser_push(&p, "cavity");
    wt_cavity_spec *c = NULL;
    wt__cavity_spec_parse(&p, sec, res, &c);
    json_decref(sec);
    json_decref(res);
    return c;
}

static wt_target *layers_target(const char *mat, double thickness)
{
    wt_target_spec ts;
    memset(&ts, 0, sizeof ts);
    ts.kind = WT_TARGET_LAYERS;
    ts.n_layers = 1;
    ts.layers[0].material = *wt_material_find(mat);
    ts.layers[0].thickness = thickness;
    wt_target *tg = NULL;
    wt__target_create(&ts, &tg, NULL);
    return tg;
}

static wt_body *sphere(void)
{
    wt_body_spec bs;
    memset(&bs, 0, sizeof bs);
    bs.shape = WT_SHAPE_SPHERE;
    bs.diameter = 2 * R_SPH;
    bs.mass = 1.04e-3;
    bs.density = NAN;
    wt_body *b = NULL;
    wt__body_create(&bs, &b, NULL);
    return b;
}

/* Straight flight along x, the speed falling linearly in distance from v0 to (1 - decel) v0,
 * the centre of mass from -R to depth - R (the nose from 0 to depth). */
static void straight(wt_traj *tr, double depth, double v0, size_t n, wt_outcome outcome, double decel)
{
    wt__traj_init(tr);
    tr->model = "test";
    tr->outcome = outcome;
    tr->direction = wt_v3(1, 0, 0);
    tr->entry_point = wt_v3(0, 0, 0);
    tr->start = wt_v3(-R_SPH, 0, 0);
    double t = 0;
    for (size_t j = 0; j < n; j++) {
        wt_traj_sample s;
        memset(&s, 0, sizeof s);
        double x = depth * (double)j / (double)(n - 1);
        double v = v0 * (1 - decel * x / depth);
        if (j > 0) t += depth / (double)(n - 1) / (0.5 * (v + v0 * (1 - decel * (x - depth / (n - 1)) / depth)));
        s.t = t;
        s.x = wt_v3(x - R_SPH, 0, 0);
        s.v = wt_v3(v, 0, 0);
        wt__traj_initial_rotation(tr->direction, 0, s.rot);
        s.material = 0;
        wt__traj_push(tr, &s);
    }
}

static void check_straight(void)
{
    wt_error err = {0};
    wt_cavity_spec *c = spec_from("{\"stations\": 41, \"lateral\": {\"method\": \"geometric\"}, "
                                  "\"lattice\": {\"masses\": 8, \"decay\": 1e-2, \"history_samples\": 16}}",
                                  &err);
    CHECK(c != NULL, "cavity section parses (%s)", err.message);
    wt_body *b = sphere();
    wt_target *tg = layers_target("gelatin-20", INFINITY);
    wt_traj tr;
    double depth = 0.08, v0 = 40;
    straight(&tr, depth, v0, 600, WT_OUTCOME_STOPPED, 0.9);
    wt_progress pg;
    wt_progress_init(&pg);
    wt_tract *t = NULL;
    wt_status s = wt__cavity_run(c, &tr, b, tg, &t, &pg);
    CHECK(s == WT_OK && t && t->n == 41, "tract of 41 stations (%s)", pg.err.message);
    if (!t) return;
    CHECK_REL(t->length, depth, 1e-9, "tract length = depth of the nose");
    CHECK_ABS(wt_v3_norm(wt_v3_sub(t->entry, wt_v3(0, 0, 0))), 0, 1e-12, "entry at the impact point");
    CHECK_ABS(t->exit.x, depth, 1e-9, "ends at the nose's final position");
    CHECK(!t->perforated, "not perforated");
    double worst = 0, worst_ul = 0, worst_cap = 0, worst_vl = 0;
    for (size_t k = 0; k < t->n; k++) {
        const wt_tract_station *S = &t->st[k];
        double d = S->s - (depth - R_SPH); /* beyond the final centre */
        double want = d <= 0 ? R_SPH : d < R_SPH ? sqrt(R_SPH * R_SPH - d * d) : 0;
        if (d <= 0) {
            worst = fmax(worst, fabs(S->r_initial - want) / R_SPH);
            worst_ul = fmax(worst_ul, fmax(fabs(S->upper - R_SPH), fabs(S->lower + R_SPH)) / R_SPH);
        } else if (k + 1 < t->n) {
            worst_cap = fmax(worst_cap, fabs(S->r_initial - want) / R_SPH);
        }
    }
    CHECK(worst < 5e-3, "swept section of the sphere = its circle (area radius within %.2g R)", worst);
    CHECK(worst_ul < 0.01, "upper and lower traces at +-R (within %.2g R)", worst_ul);
    CHECK(worst_cap < 0.03, "spherical cap where it stops (within %.2g R)", worst_cap);
    CHECK_REL(t->st[0].v_cut, v0 * (1 - 0.9 * R_SPH / depth), 1e-3, "cutting speed at the entry: the centre's");
    /* the leading surface crosses a station before the centre, faster: v_L / v_cut exceeds pi/8 */
    CHECK(t->st[20].v_lat_geometric / t->st[20].v_cut > M_PI / 8, "decelerating: v_L / v_cut above pi/8 (%.4f)",
          t->st[20].v_lat_geometric / t->st[20].v_cut);
    CHECK_REL(t->st[20].v_cut, v0 * (1 - 0.9 * (t->st[20].s + R_SPH) / depth), 2e-3, "cutting speed mid-track");
    int ok_perm = 1, ok_tmax = 1;
    for (size_t k = 0; k + 1 < t->n; k++) {
        const wt_tract_station *S = &t->st[k];
        if (!S->lattice) continue;
        ok_perm &= S->r_perm < S->r_initial;
        ok_tmax &= S->r_tmax >= S->r_initial * (1 - 1e-9);
    }
    CHECK(ok_perm, "permanent radius below the swept radius at every station");
    CHECK(ok_tmax, "temporary cavity at least the swept radius");
    CHECK(t->max_energy_error < 1e-6, "lattice energy balance along the tract (%.2g)", t->max_energy_error);
    CHECK(t->n_hist == 16 && t->tau[0] == 0, "history grid of 16 samples from the passage");
    CHECK_ABS(t->st[5].hist[0], t->st[5].r_initial, 1e-15, "history starts at the swept radius");
    CHECK_ABS(t->st[5].hist[15], t->st[5].r_perm, 0, "and ends at the permanent radius");
    /* N frame: parallel transport of target y along a straight path */
    CHECK_ABS(t->st[10].N.y, 1, 1e-12, "normal along target y on a straight x path");
    json_t *o = wt__tract_to_json(t, tg);
    CHECK(json_array_size(json_object_get(o, "r_permanent_m")) == 41 &&
              json_array_size(json_object_get(o, "centerline_m")) == 41,
          "tract JSON: 41 stations");
    CHECK(strcmp(json_string_value(json_array_get(json_object_get(o, "material"), 3)), "gelatin-20") == 0,
          "material names per station");
    CHECK(strcmp(json_string_value(json_object_get(o, "lateral_method")), "geometric") == 0, "method resolved");
    json_decref(o);
    wt__tract_free(t);
    wt__cavity_spec_free(c);

    /* Fraction method and the seed's 2-D key-point traces. */
    c = spec_from("{\"stations\": 11, \"envelope\": \"key_points\", \"lattice\": {\"masses\": 6, \"decay\": 0.01}}", &err);
    s = wt__cavity_run(c, &tr, b, tg, &t, &pg);
    CHECK(s == WT_OK, "key-point envelope runs");
    CHECK(t->lateral == WT_LATERAL_FRACTION, "auto lateral method is the fraction for a sphere");
    CHECK_REL(t->st[3].r_initial, R_SPH, 1e-12, "2-D traces: (upper - lower)/2 = R exactly");
    CHECK_REL(t->st[3].v_lat, 0.10 * t->st[3].v_cut, 1e-12, "v_L = 10%% of the cutting speed");
    wt__tract_free(t);
    wt__cavity_spec_free(c);
    wt__traj_clear(&tr);

    /* At constant speed the geometric lateral velocity of a sphere is pi/8 v. */
    straight(&tr, depth, v0, 300, WT_OUTCOME_STOPPED, 0.0);
    c = spec_from("{\"stations\": 9, \"lateral\": {\"method\": \"geometric\"}, \"lattice\": {\"masses\": 4, "
                  "\"decay\": 0.4, \"max_time\": 1e-4}}",
                  &err);
    s = wt__cavity_run(c, &tr, b, tg, &t, &pg);
    for (size_t k = 0; k + 2 < t->n; k++) worst_vl = fmax(worst_vl, fabs(t->st[k].v_lat / t->st[k].v_cut - M_PI / 8));
    CHECK(s == WT_OK && worst_vl < 2e-3, "geometric lateral velocity of a sphere = pi/8 v (within %.2g v)", worst_vl);
    wt__tract_free(t);
    wt__cavity_spec_free(c);
    wt__traj_clear(&tr);

    /* Perforation of a 5 cm slab: the tract is clipped at the exit face. */
    wt_target *slab = layers_target("gelatin-20", 0.05);
    straight(&tr, 0.09, 40, 400, WT_OUTCOME_PERFORATED, 0.5);
    c = spec_from("{\"stations\": 6, \"lattice\": {\"masses\": 6, \"decay\": 0.01}}", &err);
    s = wt__cavity_run(c, &tr, b, slab, &t, &pg);
    CHECK(s == WT_OK && t->perforated, "perforation recognised");
    CHECK_REL(t->length, 0.05, 1e-6, "tract from the entry plane to the exit face");
    CHECK_ABS(t->exit.x, 0.05, 1e-9, "exit point on the exit face");
    wt__tract_free(t);
    wt__cavity_spec_free(c);
    wt__traj_clear(&tr);
    wt__target_free(slab);

    /* A fluid closes behind the body: no lattice, no permanent cavity. */
    wt_target *water = layers_target("water", INFINITY);
    straight(&tr, 0.05, 40, 300, WT_OUTCOME_STOPPED, 0.9);
    c = spec_from("{\"stations\": 5}", &err);
    s = wt__cavity_run(c, &tr, b, water, &t, &pg);
    CHECK(s == WT_OK && !t->st[2].lattice && t->st[2].r_perm == 0 && t->st[2].r_tmax == t->st[2].r_initial,
          "fluid: permanent radius 0, temporary = swept");
    wt__tract_free(t);
    wt__cavity_spec_free(c);
    wt__traj_clear(&tr);
    wt__target_free(water);

    /* A trajectory that never reaches the target. */
    wt__traj_init(&tr);
    tr.direction = wt_v3(1, 0, 0);
    for (int j = 0; j < 3; j++) {
        wt_traj_sample sm;
        memset(&sm, 0, sizeof sm);
        sm.t = j;
        sm.x = wt_v3(-1.0 + 0.1 * j, 0, 0);
        wt__traj_initial_rotation(tr.direction, 0, sm.rot);
        wt__traj_push(&tr, &sm);
    }
    c = spec_from(NULL, &err);
    wt_progress_init(&pg);
    s = wt__cavity_run(c, &tr, b, tg, &t, &pg);
    CHECK(s == WT_EINVAL && t == NULL, "no tract when the body never enters (%s)", pg.err.message);
    wt__traj_clear(&tr);
    tr.n = 1;
    wt__cavity_spec_free(c);
    wt__target_free(tg);
    wt__body_free(b);
}

/* A circular arc in the x-y plane, the body turning with the path. */
static void check_arc(void)
{
    wt_error err = {0};
    wt_body *b = sphere();
    wt_target *tg = layers_target("gelatin-20", INFINITY);
    wt_traj tr;
    wt__traj_init(&tr);
    tr.outcome = WT_OUTCOME_STOPPED;
    tr.direction = wt_v3(1, 0, 0);
    tr.entry_point = wt_v3(0, 0, 0);
    double Rc = 0.15, ang = 0.5; /* radius of the arc, total turn (rad) */
    size_t n = 800;
    for (size_t j = 0; j < n; j++) {
        double th = ang * (double)j / (double)(n - 1) - R_SPH / Rc * (1 - (double)j / (double)(n - 1));
        wt_traj_sample s;
        memset(&s, 0, sizeof s);
        s.t = 1e-4 * (double)j;
        s.x = wt_v3(Rc * sin(th), Rc * (1 - cos(th)), 0);
        s.v = wt_v3(30 * cos(th), 30 * sin(th), 0);
        wt__traj_initial_rotation(wt_v3(cos(th), sin(th), 0), 0, s.rot);
        wt__traj_push(&tr, &s);
    }
    wt_cavity_spec *c = spec_from("{\"stations\": 25, \"lattice\": {\"masses\": 6, \"decay\": 0.01}}", &err);
    wt_progress pg;
    wt_progress_init(&pg);
    wt_tract *t = NULL;
    wt_status s = wt__cavity_run(c, &tr, b, tg, &t, &pg);
    CHECK(s == WT_OK, "tract along an arc (%s)", pg.err.message);
    double worst_r = 0, worst_on = 0, worst_n = 0;
    for (size_t k = 1; k + 3 < t->n; k++) {
        const wt_tract_station *S = &t->st[k];
        worst_r = fmax(worst_r, fabs(S->r_initial - R_SPH) / R_SPH);
        double dist = sqrt(S->c.x * S->c.x + (S->c.y - Rc) * (S->c.y - Rc));
        worst_on = fmax(worst_on, fabs(dist - Rc));
        worst_n = fmax(worst_n, fabs(S->N.z) + fabs(wt_v3_dot(S->N, S->T)));
    }
    CHECK(worst_r < 0.01, "swept radius R along the arc (within %.2g R)", worst_r);
    CHECK(worst_on < 1e-5, "stations on the arc (within %.2g m)", worst_on);
    CHECK(worst_n < 1e-9, "normal stays in the plane of the arc and normal to it");
    CHECK_REL(t->length, Rc * ang + R_SPH, 1e-3, "length = arc + the reach of the nose");
    wt__tract_free(t);
    wt__cavity_spec_free(c);
    wt__traj_clear(&tr);
    wt__target_free(tg);
    wt__body_free(b);
}

/* Seed Figure 42: a rigid face inclined at theta to the path gives its contact material the
 * lateral velocity v cos(theta) sin(theta); the cut face of a cut cylinder flying tip first is
 * the only leading face at zero yaw, its normal at the cut angle to the axis. */
static void check_wedge_velocity(void)
{
    double angles[2] = {M_PI / 4, M_PI / 6};
    wt_target *tg = layers_target("gelatin-20", INFINITY);
    wt_error err = {0};
    for (int a = 0; a < 2; a++) {
        wt_body_spec bs;
        memset(&bs, 0, sizeof bs);
        bs.shape = WT_SHAPE_CUT_CYLINDER;
        bs.diameter = 0.007;
        bs.cut_angle = angles[a];
        bs.length = 0.007 + 0.007 * tan(angles[a]);
        bs.density = 8000;
        bs.mass = NAN;
        wt_body *b = NULL;
        CHECK(wt__body_create(&bs, &b, &err) == WT_OK, "cut cylinder body (%s)", err.message);
        wt_traj tr;
        wt__traj_init(&tr);
        tr.outcome = WT_OUTCOME_STOPPED;
        tr.direction = wt_v3(1, 0, 0);
        tr.entry_point = wt_v3(0, 0, 0);
        wt_vec3 com = wt__body_center_of_mass(b);
        for (int j = 0; j < 400; j++) {
            wt_traj_sample sm;
            memset(&sm, 0, sizeof sm);
            sm.t = 1e-5 * j;
            sm.x = wt_v3(-(bs.length - com.x) + 60.0 * sm.t, 0, 0);
            sm.v = wt_v3(60, 0, 0);
            wt__traj_initial_rotation(tr.direction, 0, sm.rot);
            wt__traj_push(&tr, &sm);
        }
        wt_cavity_spec *c = spec_from("{\"stations\": 12, \"surface_points\": 4000, \"lattice\": {\"masses\": 4, "
                                      "\"decay\": 0.4, \"max_time\": 1e-4}}",
                                      &err);
        wt_progress pg;
        wt_progress_init(&pg);
        wt_tract *t = NULL;
        wt_status s = wt__cavity_run(c, &tr, b, tg, &t, &pg);
        CHECK(s == WT_OK && t->lateral == WT_LATERAL_GEOMETRIC, "auto lateral method is geometric for a cut cylinder");
        double want = cos(angles[a]) * sin(angles[a]), worst = 0;
        for (size_t k = 2; k + 2 < t->n; k++) worst = fmax(worst, fabs(t->st[k].v_lat / t->st[k].v_cut - want));
        CHECK(worst < 1e-9, "cut at %.0f deg: v_L = v0 cos(theta) sin(theta) = %.4f v0 (worst %.2g)",
              angles[a] * 180 / M_PI, want, worst);
        double worst_r = 0;
        for (size_t k = 2; k + 2 < t->n; k++) worst_r = fmax(worst_r, fabs(t->st[k].r_initial - 0.0035) / 0.0035);
        CHECK(worst_r < 0.01, "swept section of the cylinder: its circle (within %.2g r)", worst_r);
        wt__tract_free(t);
        wt__cavity_spec_free(c);
        wt__traj_clear(&tr);
        wt__body_free(b);
    }
    wt__target_free(tg);
}

/* A yawed body cuts a wider cavity: a cylinder (D, L) flying straight at a constant yaw psi in
 * the x-y plane sweeps the shadow of itself on the plane normal to the path, of height
 * D cos(psi) + L sin(psi) along y and width D along z. */
static void check_yaw(void)
{
    wt_target *tg = layers_target("gelatin-20", INFINITY);
    wt_error err = {0};
    double D = 0.003, Lc = 0.006, yaws[3] = {0, 0.2, 0.5};
    for (int a = 0; a < 3; a++) {
        wt_body_spec bs;
        memset(&bs, 0, sizeof bs);
        bs.shape = WT_SHAPE_CYLINDER;
        bs.diameter = D;
        bs.length = Lc;
        bs.density = 7850;
        bs.mass = NAN;
        wt_body *b = NULL;
        wt__body_create(&bs, &b, &err);
        wt_traj tr;
        wt__traj_init(&tr);
        tr.outcome = WT_OUTCOME_STOPPED;
        tr.direction = wt_v3(1, 0, 0);
        tr.entry_point = wt_v3(0, 0, 0);
        for (int j = 0; j < 600; j++) {
            wt_traj_sample sm;
            memset(&sm, 0, sizeof sm);
            sm.t = 1e-5 * j;
            sm.x = wt_v3(-0.006 + 100.0 * sm.t, 0, 0);
            sm.v = wt_v3(100, 0, 0);
            wt__traj_initial_rotation(tr.direction, yaws[a], sm.rot);
            wt__traj_push(&tr, &sm);
        }
        wt_cavity_spec *c = spec_from("{\"stations\": 15, \"surface_points\": 6000, \"angular_bins\": 64, "
                                      "\"lattice\": {\"masses\": 4, \"decay\": 0.4, \"max_time\": 1e-4}}",
                                      &err);
        wt_progress pg;
        wt_progress_init(&pg);
        wt_tract *t = NULL;
        wt_status s = wt__cavity_run(c, &tr, b, tg, &t, &pg);
        double want = D * cos(yaws[a]) + Lc * sin(yaws[a]), worst = 0, worst_z = 0;
        for (size_t k = 3; k + 4 < t->n; k++) {
            const wt_tract_station *S = &t->st[k];
            worst = fmax(worst, fabs(S->upper - S->lower - want) / want);
            /* width along B: the section's extent at +-90 degrees from N */
            size_t nb = t->bins, b0 = nb / 4, b1 = 3 * nb / 4;
            double wz = fmax(S->section[b0], S->section[b0 - 1]) + fmax(S->section[b1], S->section[b1 - 1]);
            worst_z = fmax(worst_z, fabs(wz - D) / D);
        }
        CHECK(s == WT_OK && worst < 0.02, "yaw %.1f rad: swept height D cos(psi) + L sin(psi) = %.3f mm (within %.2g)", yaws[a],
              want * 1e3, worst);
        CHECK(worst_z < 0.02, "yaw %.1f rad: swept width D along the binormal (within %.2g)", yaws[a], worst_z);
        if (a == 2) CHECK(t->st[7].r_initial > 0.5 * D * 1.2, "the yawed cylinder's initial cavity is wider (%.3f mm)",
                          t->st[7].r_initial * 1e3);
        wt__tract_free(t);
        wt__cavity_spec_free(c);
        wt__traj_clear(&tr);
        wt__body_free(b);
    }
    wt__target_free(tg);
}

static void reject(const char *json, wt_status want, const char *path)
{
    wt_error err = {0};
    wt_cavity_spec *c = spec_from(json, &err);
    CHECK(!c && err.status == want && strcmp(err.path, path) == 0, "rejected at '%s' (%s): got status %d at '%s'", path,
          err.message, err.status, err.path);
    wt__cavity_spec_free(c);
}

static void check_spec(void)
{
    wt_error err = {0};
    wt_cavity_spec *c = spec_from(NULL, &err);
    CHECK(c && c->stations == 50 && c->masses == 24 && c->lateral == WT_LATERAL_AUTO &&
              fabs(c->lateral_fraction - 0.1) < 1e-15 && c->strain && c->strain->n_offsets == 5,
          "defaults: 50 stations, 24 masses, auto lateral method (10%%), 5 strain offsets");
    CHECK_REL(c->strain->offsets[4], 0.10, 1e-15, "seed's strain offsets up to 10 cm");
    wt__cavity_spec_free(c);
    reject("{\"stations\": 1}", WT_ERANGE, "/cavity/stations");
    reject("{\"stationz\": 1}", WT_EINVAL, "/cavity/stationz");
    reject("{\"envelope\": \"volume\"}", WT_EINVAL, "/cavity/envelope");
    reject("{\"lateral\": {\"method\": \"geometric\", \"fraction\": 0.2}}", WT_EINVAL, "/cavity/lateral/fraction");
    reject("{\"lateral\": {\"fraction\": 1.5}}", WT_ERANGE, "/cavity/lateral/fraction");
    reject("{\"lattice\": {\"masses\": 1}}", WT_ERANGE, "/cavity/lattice/masses");
    reject("{\"lattice\": {\"residual_fraction\": 1}}", WT_ERANGE, "/cavity/lattice/residual_fraction");
    reject("{\"lattice\": {\"poisson\": 0.5}}", WT_ERANGE, "/cavity/lattice/poisson");
    reject("{\"lattice\": {\"outer_factor\": 1.5}}", WT_ERANGE, "/cavity/lattice/outer_factor");
    reject("{\"lattice\": {\"modulus\": \"3 m\"}}", WT_EUNIT, "/cavity/lattice/modulus");
    reject("{\"lattice\": {\"rtol\": 0.1}}", WT_ERANGE, "/cavity/lattice/rtol");
    reject("{\"lattice\": {\"decay\": 0.6}}", WT_ERANGE, "/cavity/lattice/decay");
    reject("{\"strain\": {\"offsets\": [\"1 cm\", \"-2 cm\"]}}", WT_ERANGE, "/cavity/strain/offsets/1");
    reject("{\"strain\": {\"offsets\": []}}", WT_EINVAL, "/cavity/strain/offsets");
    reject("{\"strain\": {\"points\": [[0.01, 0, 0], [0.02, 0]]}}", WT_EINVAL, "/cavity/strain/points/1");
    reject("{\"strain\": {\"points\": [[0.01, 0, \"1 s\"]]}}", WT_EUNIT, "/cavity/strain/points/0/2");
    reject("{\"strain\": {\"outer\": \"rigid\"}}", WT_EINVAL, "/cavity/strain/outer");
    reject("{\"strain\": {\"outer_factor\": 1}}", WT_ERANGE, "/cavity/strain/outer_factor");
}

int main(void)
{
    gsl_set_error_handler_off();
    check_spec();
    check_straight();
    check_arc();
    check_wedge_velocity();
    check_yaw();
    return check_done();
}
