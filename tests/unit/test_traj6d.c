/* test_traj6d.c - the rigid-body trajectory engine against independent results.
 *
 * - The force integrand on bodies built here from Gauss-Legendre surface quadrature (exact for
 *   the polynomial integrands): the sphere's resultant under both area laws against the closed
 *   forms of traj6d.h, a flat plate face-on and spinning (force and moment in closed form).
 * - The point law restricted to 1 DOF against the closed-form depth of retard.c and traj1d.c.
 * - The 6-DOF sphere against the closed-form 1-D depth (within 1 %) and against an independent
 *   1-D ODE whose force is the exact integral over the immersed cap during entry.
 * - Work of the retarding forces against the kinetic energy lost (1e-6), torque-free motion of a
 *   symmetric top against the exact solution, conservation of energy and angular momentum of an
 *   asymmetric body with products of inertia, 3-DOF against 6-DOF for a planar motion.
 * - A sphere at normal incidence stays on its line; one launched along the interface of two
 *   layers moves away from the stiffer one (seed section 2.2.6).
 * - Material crossings, cancellation, counters and every error path of wt__traj6d_solve.
 */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "body.h"
#include "case.h"
#include "check.h"
#include "report.h"
#include "retard.h"
#include "target.h"
#include "traj1d.h"
#include "traj6d.h"
#include "traj_json.h"
#include <wt/units.h>
#include <wt/wt.h>

static const wt_retard_ref *REF;
static const wt_material *G20;

static wt_target *layers(const char *const *names, const double *thick, size_t n)
{
    wt_target_spec ts;
    memset(&ts, 0, sizeof ts);
    ts.n_layers = n;
    for (size_t i = 0; i < n; i++) {
        ts.layers[i].material = *wt_material_find(names[i]);
        ts.layers[i].thickness = thick[i];
    }
    wt_target *t = NULL;
    wt__target_create(&ts, &t, NULL);
    return t;
}

/* Gauss-Legendre sphere of radius r centred at the origin: n_mu nodes in cos(theta) on each
 * hemisphere (so that the edge v_n = 0 of a sphere moving along x falls between elements), n_phi
 * uniform longitudes. Returns the element count (array malloc'd). */
static size_t gl_sphere(double r, int n_mu, int n_phi, wt_surface_element **out)
{
    gsl_integration_glfixed_table *t = gsl_integration_glfixed_table_alloc((size_t)n_mu);
    size_t n = (size_t)(2 * n_mu * n_phi), k = 0;
    wt_surface_element *e = calloc(n, sizeof *e);
    for (int h = 0; h < 2; h++)
        for (int i = 0; i < n_mu; i++) {
            double mu, wmu;
            gsl_integration_glfixed_point(h ? -1.0 : 0.0, h ? 0.0 : 1.0, (size_t)i, &mu, &wmu, t);
            double sn = sqrt(1 - mu * mu);
            for (int j = 0; j < n_phi; j++) {
                double ph = 2 * M_PI * (j + 0.5) / n_phi;
                e[k].n = wt_v3(mu, sn * cos(ph), sn * sin(ph));
                e[k].p = wt_v3_scale(e[k].n, r);
                e[k].area = r * r * wmu * 2 * M_PI / n_phi;
                k++;
            }
        }
    gsl_integration_glfixed_table_free(t);
    *out = e;
    return n;
}

/* A square plate of side L in the plane x = 0, normal +x, Gauss-Legendre on each half of y and z
 * (n nodes per half), offset by off. */
static size_t gl_plate(double L, int n, wt_vec3 off, wt_surface_element **out)
{
    gsl_integration_glfixed_table *t = gsl_integration_glfixed_table_alloc((size_t)n);
    double y[64] = {0}, w[64] = {0};
    int m = 0;
    for (int h = 0; h < 2; h++)
        for (int i = 0; i < n; i++, m++)
            gsl_integration_glfixed_point(h ? 0.0 : -0.5 * L, h ? 0.5 * L : 0.0, (size_t)i, &y[m], &w[m], t);
    wt_surface_element *e = calloc((size_t)(m * m), sizeof *e);
    size_t k = 0;
    for (int i = 0; i < m; i++)
        for (int j = 0; j < m; j++, k++) {
            e[k].p = wt_v3_add(off, wt_v3(0, y[i], y[j]));
            e[k].n = wt_v3(1, 0, 0);
            e[k].area = w[i] * w[j];
        }
    gsl_integration_glfixed_table_free(t);
    *out = e;
    return k;
}

/* A closed box [0,a] x [-b/2,b/2] x [-c/2,c/2], midpoint elements, n per edge. */
static size_t box(double a, double b, double c, int n, wt_surface_element **out)
{
    wt_surface_element *e = calloc((size_t)(6 * n * n), sizeof *e);
    size_t k = 0;
    double lo[3] = {0, -b / 2, -c / 2}, hi[3] = {a, b / 2, c / 2}, len[3] = {a, b, c};
    for (int ax = 0; ax < 3; ax++)
        for (int side = 0; side < 2; side++) {
            int u = (ax + 1) % 3, v = (ax + 2) % 3;
            for (int i = 0; i < n; i++)
                for (int j = 0; j < n; j++, k++) {
                    double p[3], nn[3] = {0, 0, 0};
                    p[ax] = side ? hi[ax] : lo[ax];
                    p[u] = lo[u] + (i + 0.5) * len[u] / n;
                    p[v] = lo[v] + (j + 0.5) * len[v] / n;
                    nn[ax] = side ? 1 : -1;
                    e[k].p = wt_v3(p[0], p[1], p[2]);
                    e[k].n = wt_v3(nn[0], nn[1], nn[2]);
                    e[k].area = len[u] * len[v] / (n * n);
                }
        }
    *out = e;
    return k;
}

static wt_traj_rigid rigid(double m, wt_vec3 com, double Ixx, double Iyy, double Izz, const wt_surface_element *els,
                           size_t n)
{
    wt_traj_rigid r;
    memset(&r, 0, sizeof r);
    r.mass = m;
    r.com = com;
    r.inertia[0][0] = Ixx, r.inertia[1][1] = Iyy, r.inertia[2][2] = Izz;
    r.els = els;
    r.n_els = n;
    r.presented_diameter = 0.01;
    return r;
}

static wt_traj_launch launch(wt_vec3 p, wt_vec3 d, double v, double yaw, wt_vec3 spin)
{
    wt_traj_launch l = {p, d, spin, v, yaw};
    return l;
}

static void test_integrands(void)
{
    const double ident[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const char *g[] = {"gelatin-20"};
    double inf[] = {INFINITY};
    wt_target *tg = layers(g, inf, 1);
    double r = 0.5 * REF->diameter, v = 300.0, s_r = M_PI * r * r;
    wt_surface_element *els;
    size_t n = gl_sphere(r, 10, 24, &els);
    wt_traj_rigid b = rigid(REF->mass, wt_v3(0, 0, 0), 1, 1, 1, els, n);
    wt_traj_opts o;
    wt__traj_opts_default(&o);
    o.v_eps = 1e-9;
    const wt_retard *c = &REF->coef;
    for (int law = 0; law < 2; law++) {
        o.area_law = (wt_area_law)law;
        wt_vec3 F, M;
        size_t emb;
        wt_status s = wt__traj6d_resultant(&b, tg, REF, G20, &o, wt_v3(1.0, 0.2, -0.1), wt_v3(v, 0, 0), wt_v3(0, 0, 0),
                                          ident, &F, &M, &emb, NULL);
        double want = law ? REF->mass * wt__retard_accel(c, v)
                          : REF->mass * (c->alpha + 2.0 / 3.0 * c->beta * v + 0.5 * c->gamma * v * v);
        CHECK(s == WT_OK && emb == n, "embedded sphere: every element in the material (%zu of %zu)", emb, n);
        CHECK_REL(-F.x, want, 1e-12, "%s law: immersed reference sphere integrates to %s", wt__area_law_names[law],
                  law ? "m_r R(v)" : "m_r (alpha + 2/3 beta v + 1/2 gamma v^2)");
        CHECK_ABS(hypot(F.y, F.z) / want, 0, 1e-13, "%s law: no lateral force on the sphere", wt__area_law_names[law]);
        CHECK_ABS(wt_v3_norm(M) / (want * r), 0, 1e-13, "%s law: no moment on the sphere", wt__area_law_names[law]);
    }
    /* The same sphere moving along a skew direction: the resultant turns with it. */
    o.area_law = WT_AREA_SPHERE_CONSISTENT;
    wt_vec3 dir = wt_v3_unit(wt_v3(0.3, -0.5, 0.8)), F, M;
    wt__traj6d_resultant(&b, tg, REF, G20, &o, wt_v3(1.0, 0, 0), wt_v3_scale(dir, v), wt_v3(0, 0, 0), ident, &F, &M,
                        NULL, NULL);
    CHECK_REL(-wt_v3_dot(F, dir), REF->mass * wt__retard_accel(c, v), 2e-3,
              "sphere moving along (0.3, -0.5, 0.8): resultant m_r R(v) (quadrature not aligned, 0.2%%)");
    /* Centre half a radius in front of the target face: the immersed part is the cap x > r/2
     * of the front hemisphere (cos theta > 1/2). */
    wt__traj6d_resultant(&b, tg, REF, G20, &o, wt_v3(-0.5 * r, 0, 0), wt_v3(v, 0, 0), wt_v3(0, 0, 0), ident, &F, &M,
                        NULL, NULL);
    double c0 = 0.5; /* cap cos(theta) > 1/2 immersed: fractions 1 - c0^(k+1) */
    double want = REF->mass * (c->alpha * (1 - pow(c0, 2)) + c->beta * v * (1 - pow(c0, 3)) +
                               c->gamma * v * v * (1 - pow(c0, 4)));
    CHECK_REL(-F.x, want, 5e-3, "sphere immersed to half its radius: the cap integral (smoothed discs, 0.5%%)");
    free(els);

    /* Flat plate face-on, side L, offset h along z from G. */
    double L = 0.004, h = 0.003;
    n = gl_plate(L, 6, wt_v3(0, 0, h), &els);
    b = rigid(0.002, wt_v3(0, 0, 0), 1e-7, 1e-7, 1e-7, els, n);
    for (int law = 0; law < 2; law++) {
        o.area_law = (wt_area_law)law;
        double k[3];
        wt__traj_area_factors((wt_area_law)law, k);
        wt__traj6d_resultant(&b, tg, REF, G20, &o, wt_v3(1.0, 0, 0), wt_v3(v, 0, 0), wt_v3(0, 0, 0), ident, &F, &M,
                            NULL, NULL);
        double F0 = REF->mass / s_r * (k[0] * c->alpha + k[1] * c->beta * v + k[2] * c->gamma * v * v) * L * L;
        CHECK_REL(-F.x, F0, 1e-12, "%s law: plate face-on, F = (m_r/S_r)(k_a alpha + k_b beta v + k_g gamma v^2) L^2",
                  wt__area_law_names[law]);
        CHECK_REL(M.y, -h * F0, 1e-12, "%s law: plate offset h from G, moment -h F", wt__area_law_names[law]);
        /* Spinning in place about y at w: v_n = w z on the half z > 0 (plate through G). */
        wt_traj_rigid b0 = b;
        wt_surface_element *e2;
        size_t n2 = gl_plate(L, 6, wt_v3(0, 0, 0), &e2);
        b0.els = e2;
        b0.n_els = n2;
        double w = 2.0e4;
        wt__traj6d_resultant(&b0, tg, REF, G20, &o, wt_v3(1.0, 0, 0), wt_v3(0, 0, 0), wt_v3(0, w, 0), ident, &F, &M,
                            NULL, NULL);
        double My = -REF->mass / s_r * L *
                    (k[0] * c->alpha * L * L / 8 + k[1] * c->beta * w * pow(L, 3) / 24 +
                     k[2] * c->gamma * w * w * pow(L, 4) / 64);
        CHECK_REL(M.y, My, 1e-12, "%s law: plate spinning about y, moment in closed form", wt__area_law_names[law]);
        free(e2);
    }
    free(els);
    wt__target_free(tg);
}

static wt_body *sphere_body(double D, double m, long n_el)
{
    wt_body_spec bs;
    memset(&bs, 0, sizeof bs);
    bs.shape = WT_SHAPE_SPHERE;
    bs.diameter = D;
    bs.mass = m;
    bs.density = NAN;
    bs.surface_elements = n_el;
    wt_body *b = NULL;
    wt__body_create(&bs, &b, NULL);
    return b;
}

/* Independent 1-D model of a sphere entering a half-space nose first: the force is the exact
 * integral of the sphere-consistent law over the immersed cap (fractions 1 - c0^(k+1) of the
 * hemisphere's, c0 = 1 - s/r at nose depth s < r); integrated with rk8pd to the stop speed. */
typedef struct cap_par {
    wt_retard c;
    double r;
} cap_par;

/* dv/ds = -F(s, v) / (m v), the nose depth s as the independent variable. */
static int cap_rhs(double s, const double y[], double f[], void *par)
{
    const cap_par *p = par;
    double v = y[0], c0 = s < p->r ? 1 - s / p->r : 0;
    f[0] = -(p->c.alpha * (1 - c0 * c0) + p->c.beta * v * (1 - pow(c0, 3)) + p->c.gamma * v * v * (1 - pow(c0, 4))) / v;
    return GSL_SUCCESS;
}

static double cap_depth(const wt_retard *c, double r, double v0, double stop)
{
    cap_par p = {*c, r};
    gsl_odeiv2_system sys = {cap_rhs, NULL, 1, &p};
    gsl_odeiv2_step *st = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 1);
    gsl_odeiv2_control *ct = gsl_odeiv2_control_standard_new(1e-12, 1e-12, 1, 0);
    gsl_odeiv2_evolve *ev = gsl_odeiv2_evolve_alloc(1);
    double y[1] = {v0}, s = 0, h = 1e-6;
    for (int it = 0; it < 100000; it++) {
        double s0 = s, v_prev = y[0];
        if (gsl_odeiv2_evolve_apply(ev, ct, st, &sys, &s, 10.0, &h, y) != GSL_SUCCESS || !(y[0] > stop)) {
            /* v(s) is steep near rest, s(v) smooth: interpolate s at the stop speed on the last step */
            double v1 = isfinite(y[0]) ? y[0] : stop;
            s = s0 + (s - s0) * (v_prev - stop) / (v_prev - v1);
            break;
        }
        if (h > 0.05 * y[0] * y[0] / p.c.alpha) h = 0.05 * y[0] * y[0] / p.c.alpha;
    }
    gsl_odeiv2_evolve_free(ev);
    gsl_odeiv2_control_free(ct);
    gsl_odeiv2_step_free(st);
    return s;
}

static void test_sphere_1d(void)
{
    const char *g[] = {"gelatin-20"};
    double inf[] = {INFINITY};
    wt_target *tg = layers(g, inf, 1);
    double D = 0.25 * WT_INCH, m = 1.04e-3, v0 = 1170 * WT_FOOT;
    wt_body *b = sphere_body(D, m, 2000);
    wt_traj_rigid rig;
    wt__traj_rigid_of_body(b, &rig);
    wt_retard law;
    wt__retard_scale(REF, G20, m, D, G20, WT_BETA_BY_VISCOSITY, &law, NULL);
    double d1 = wt__retard_depth(&law, v0);
    wt_traj_opts o;
    wt__traj_opts_default(&o);
    wt_traj tr;
    wt__traj_init(&tr);
    wt_traj6d_stats st;
    wt_progress pg;
    wt_progress_init(&pg);
    wt_traj_launch l = launch(wt_v3(0, 0, 0), wt_v3(1, 0, 0), v0, 0, wt_v3(0, 0, 0));

    /* The point law at 1 DOF is the closed form as an ODE. */
    o.dof = 1;
    o.force = WT_FORCE_POINT;
    o.v_eps = 1e-3;
    wt_status s = wt__traj6d_solve(&rig, tg, REF, G20, &o, &l, &tr, &st, &pg);
    CHECK(s == WT_OK, "point law solves (%s)", pg.err.message);
    CHECK_REL(tr.depth, d1, 2e-6, "engine restricted to 1 DOF with the point law: closed-form depth %.5f in",
              d1 / WT_INCH);
    CHECK(tr.outcome == WT_OUTCOME_STOPPED, "point law: stopped");
    CHECK(pg.ode_steps == st.steps && pg.rhs_evals == st.rhs_evals && st.rhs_evals > st.steps,
          "step and RHS counts reach the progress context (%ld steps, %ld RHS)", st.steps, st.rhs_evals);

    /* The point law through two layers against traj1d's closed form. */
    const char *g2[] = {"gelatin-20", "gelatin-10"};
    double th2[] = {0.05, INFINITY};
    wt_target *tg2 = layers(g2, th2, 2);
    wt_traj1d_layer L2[2];
    wt__retard_scale(REF, G20, m, D, wt_material_find("gelatin-20"), WT_BETA_BY_VISCOSITY, &L2[0].coef, NULL);
    wt__retard_scale(REF, G20, m, D, wt_material_find("gelatin-10"), WT_BETA_BY_VISCOSITY, &L2[1].coef, NULL);
    L2[0].thickness = 0.05;
    L2[1].thickness = INFINITY;
    wt_traj1d t1;
    wt__traj1d_solve(L2, 2, v0, 0.1, 0, &t1, NULL);
    s = wt__traj6d_solve(&rig, tg2, REF, G20, &o, &l, &tr, NULL, NULL);
    CHECK(s == WT_OK && fabs(tr.depth / t1.depth - 1) < 2e-6, "point law through two layers: traj1d depth %.5f in (got %.5f)",
          t1.depth / WT_INCH, tr.depth / WT_INCH);
    wt__traj1d_clear(&t1);

    /* The surface law on the sphere, 6 DOF and 1 DOF, normal incidence. */
    o.force = WT_FORCE_SURFACE;
    o.v_eps = WT_TRAJ_DEFAULT_V_EPS;
    o.dof = 6;
    s = wt__traj6d_solve(&rig, tg, REF, G20, &o, &l, &tr, &st, NULL);
    double d6 = tr.depth;
    CHECK(s == WT_OK, "6-DOF sphere solves");
    CHECK_REL(d6, d1, 0.01, "6-DOF sphere at normal incidence: 1-D depth within 1%% (%.4f vs %.4f in)", d6 / WT_INCH,
              d1 / WT_INCH);
    CHECK(d6 > d1, "partial immersion at entry makes the 6-DOF sphere go deeper than the 1-D one");
    CHECK_ABS(tr.lateral_deviation, 0, 1e-12, "sphere at normal incidence: no lateral deviation (%.2e m)",
              tr.lateral_deviation);
    CHECK_REL(-tr.s[tr.n - 1].work, tr.kinetic_energy_lost, 1e-6, "sphere: work of the retarding forces = KE lost");
    CHECK(tr.n == (size_t)o.samples && tr.s[0].t == 0 && tr.s[tr.n - 1].t == tr.time, "uniform samples from 0 to %g s",
          tr.time);
    CHECK(tr.n_key_points == rig.n_extra && rig.n_extra >= 4 && tr.key_points == rig.extra_points, "key points carried to the record");
    o.dof = 1;
    s = wt__traj6d_solve(&rig, tg, REF, G20, &o, &l, &tr, NULL, NULL);
    CHECK(s == WT_OK && fabs(tr.depth / d6 - 1) < 1e-6, "surface law restricted to 1 DOF: the 6-DOF sphere's depth");

    /* The entry against the 1-D model with exact cap immersion, on a Gauss-Legendre sphere (whose
     * immersed resultant is exact, so that only the entry differs), at two resolutions. */
    double dc = cap_depth(&law, 0.5 * D, v0, o.stop_speed), err_gl[2];
    o.v_eps = 1e-3; /* the ramp's own effect (below) left out */
    static const wt_vec3 nose[4] = {{0.5 * 0.25 * WT_INCH, 0, 0}, {-0.5 * 0.25 * WT_INCH, 0, 0}, {0, 0.5 * 0.25 * WT_INCH, 0}, {0, 0, 0.5 * 0.25 * WT_INCH}};
    for (int k = 0; k < 2; k++) {
        wt_surface_element *gel;
        size_t ng = gl_sphere(0.5 * D, k ? 24 : 12, k ? 48 : 24, &gel);
        wt_traj_rigid gr = rigid(m, wt_v3(0, 0, 0), 1, 1, 1, gel, ng);
        gr.inertia[0][0] = gr.inertia[1][1] = gr.inertia[2][2] = 0.4 * m * 0.25 * D * D;
        gr.extra_points = nose;
        gr.n_extra = 4;
        s = wt__traj6d_solve(&gr, tg, REF, G20, &o, &l, &tr, NULL, NULL);
        err_gl[k] = fabs(tr.depth / dc - 1);
        CHECK(s == WT_OK && err_gl[k] < (k ? 2e-5 : 1e-4),
              "Gauss-Legendre sphere (%zu elements) against the 1-D model with exact cap immersion %.5f in: %.5f in",
              ng, dc / WT_INCH, tr.depth / WT_INCH);
        free(gel);
    }
    /* Below about 1e-6 the depths differ by the integration and the location of the stop (RKF45 and
     * Dormand-Prince 5(4) each give errors of a few 1e-7 in either order, at rtol 1e-8 and 1e-10). */
    CHECK(err_gl[1] < 0.5 * err_gl[0] || fmax(err_gl[0], err_gl[1]) < 1e-6,
          "the entry converges with the element count (%.1e -> %.1e)", err_gl[0], err_gl[1]);
    o.v_eps = WT_TRAJ_DEFAULT_V_EPS;
    CHECK_REL(d6, dc, 2e-4, "body.c sphere (default v_eps) against the cap model: within 0.02%% (%.5f in)", d6 / WT_INCH);
    /* Crossings of the centre of mass through two layers. */
    o.dof = 6;
    s = wt__traj6d_solve(&rig, tg2, REF, G20, &o, &l, &tr, NULL, NULL);
    CHECK(s == WT_OK && tr.n_cross == 2 && tr.cross[0].material == 0 && tr.cross[1].material == 1,
          "two layers: two material segments of the centre of mass");
    if (tr.n_cross == 2) {
        CHECK_REL(tr.cross[0].depth_in, 0.5 * D, 1e-9, "centre enters the first layer one radius after contact");
        CHECK_REL(tr.cross[0].depth_out, 0.05 + 0.5 * D, 1e-9, "centre crosses the interface at its depth");
        CHECK(tr.cross[1].t_in == tr.cross[0].t_out && tr.cross[1].v_in < tr.cross[0].v_in, "segments join");
    }
    /* The record as JSON. */
    json_t *j = wt__traj_to_json(&tr, tg2);
    CHECK(json_array_size(json_object_get(j, "key_point_0_m")) == tr.n &&
              json_array_size(json_object_get(j, "position_m")) == tr.n,
          "trajectory JSON: key-point series beside the samples");
    json_decref(j);
    wt__traj_clear(&tr);
    wt__target_free(tg);
    wt__target_free(tg2);
    wt__body_free(b);
}

static double kinetic(const wt_traj_rigid *b, const wt_traj_sample *s)
{
    wt_vec3 Iw = wt_m3_apply(b->inertia, s->omega);
    return 0.5 * b->mass * wt_v3_dot(s->v, s->v) + 0.5 * wt_v3_dot(s->omega, Iw);
}

static wt_vec3 ang_mom_world(const wt_traj_rigid *b, const wt_traj_sample *s)
{
    return wt_m3_apply(s->rot, wt_m3_apply(b->inertia, s->omega));
}

static void test_dynamics(void)
{
    wt_surface_element *els;
    double a = 0.012, bb = 0.006, cc = 0.004;
    size_t n = box(a, bb, cc, 12, &els);
    double m = 7850 * a * bb * cc;
    wt_traj_rigid b = rigid(m, wt_v3(0.45 * a, 0.0004, -0.0003), m / 12 * (bb * bb + cc * cc),
                            m / 12 * (a * a + cc * cc), m / 12 * (a * a + bb * bb), els, n);
    b.inertia[0][1] = b.inertia[1][0] = -0.05 * b.inertia[0][0]; /* products of inertia */
    b.inertia[1][2] = b.inertia[2][1] = 0.03 * b.inertia[1][1];
    const char *g[] = {"gelatin-20"};
    double inf[] = {INFINITY};
    wt_target *tg = layers(g, inf, 1);
    wt_traj_opts o;
    wt__traj_opts_default(&o);
    wt_traj tr;
    wt__traj_init(&tr);
    wt_traj6d_stats st;
    wt_traj_launch l = launch(wt_v3(0, 0.001, 0), wt_v3(1, 0, 0), 250, 10 * M_PI / 180, wt_v3(50, -80, 120));
    wt_status s = wt__traj6d_solve(&b, tg, REF, G20, &o, &l, &tr, &st, NULL);
    CHECK(s == WT_OK, "tumbling box solves (%ld steps)", st.steps);
    double ke0 = 0.5 * m * 250 * 250 + 0.5 * wt_v3_dot(l.spin, wt_m3_apply(b.inertia, l.spin));
    CHECK_REL(-tr.s[tr.n - 1].work, tr.kinetic_energy_lost, 1e-6,
              "tumbling box: work of the retarding forces = kinetic energy lost (%.6g J)", tr.kinetic_energy_lost);
    CHECK_REL(tr.kinetic_energy_lost, ke0 - kinetic(&b, &tr.s[tr.n - 1]), 1e-12, "KE lost from the final sample");
    CHECK(tr.max_yaw > 10 * M_PI / 180 && tr.lateral_deviation > 0, "the box yaws (max %.1f deg) and drifts",
          tr.max_yaw * 180 / M_PI);
    CHECK(st.quat_drift < 1e-6, "quaternion norm drift %.2e below 1e-6", st.quat_drift);
    const double *R = &tr.s[tr.n - 1].rot[0][0];
    double orth = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double d = 0;
            for (int k = 0; k < 3; k++) d += R[k * 3 + i] * R[k * 3 + j];
            orth = fmax(orth, fabs(d - (i == j)));
        }
    CHECK_ABS(orth, 0, 1e-14, "final rotation orthonormal to rounding (%.1e)", orth);

    /* 3-DOF against 6-DOF for a motion that is planar anyway (no products, symmetric in z). */
    wt_traj_rigid bp = rigid(m, wt_v3(0.45 * a, 0.0004, 0), m / 12 * (bb * bb + cc * cc), m / 12 * (a * a + cc * cc),
                             m / 12 * (a * a + bb * bb), els, n);
    wt_traj_launch lp = launch(wt_v3(0, 0, 0), wt_v3(1, 0, 0), 250, 10 * M_PI / 180, wt_v3(0, 0, 300));
    o.dof = 6;
    o.rtol = 1e-10; /* the two restrictions' own step sequences: their integration errors apart */
    s = wt__traj6d_solve(&bp, tg, REF, G20, &o, &lp, &tr, NULL, NULL);
    double d6 = tr.depth, y6 = tr.s[tr.n - 1].x.y, z6 = tr.s[tr.n - 1].x.z;
    o.dof = 3;
    wt_status s3 = wt__traj6d_solve(&bp, tg, REF, G20, &o, &lp, &tr, NULL, NULL);
    CHECK(s == WT_OK && s3 == WT_OK && fabs(tr.depth / d6 - 1) < 1e-6 && fabs(tr.s[tr.n - 1].x.y - y6) < 2e-5 * fabs(y6),
          "3-DOF = 6-DOF for a planar motion (depth %.5f / %.5f in, y %.5f / %.5f in)", tr.depth / WT_INCH,
          d6 / WT_INCH, tr.s[tr.n - 1].x.y / WT_INCH, y6 / WT_INCH);
    CHECK_ABS(z6, 0, 1e-9 * d6, "the 6-DOF planar motion stays in z = 0");
    o.rtol = WT_TRAJ_DEFAULT_RTOL;
    wt__target_free(tg);

    /* Torque-free: a symmetric top through a layer that resists nothing. */
    wt_target_spec ts;
    memset(&ts, 0, sizeof ts);
    ts.n_layers = 1;
    snprintf(ts.layers[0].material.name, sizeof ts.layers[0].material.name, "ghost");
    ts.layers[0].material.fluid = 1;
    ts.layers[0].thickness = 0.05;
    wt_target *gh = NULL;
    wt__target_create(&ts, &gh, NULL);
    double Ia = 2e-8, It = 5e-8, wa = 3000, wt0 = 800;
    wt_traj_rigid top = rigid(m, wt_v3(0.5 * a, 0, 0), Ia, It, It, els, n);
    wt_traj_launch lt = launch(wt_v3(0, 0, 0), wt_v3(1, 0, 0), 50, 0, wt_v3(wa, wt0, 0));
    o.dof = 6;
    s = wt__traj6d_solve(&top, gh, REF, G20, &o, &lt, &tr, &st, NULL);
    CHECK(s == WT_OK && tr.outcome == WT_OUTCOME_PERFORATED, "torque-free flight through a ghost layer exits (%s)",
          s == WT_OK ? wt__outcome_names[tr.outcome] : "error");
    const wt_traj_sample *e = &tr.s[tr.n - 1];
    double lam = (Ia - It) * wa / It, T = e->t;
    CHECK_REL(e->omega.x, wa, 1e-12, "symmetric top: spin about the symmetry axis constant");
    CHECK_ABS(e->omega.y - wt0 * cos(lam * T), 0, 1e-6 * wt0, "symmetric top: w_y = w0 cos(lambda t) at t = %.3g s", T);
    CHECK_ABS(e->omega.z - wt0 * sin(lam * T), 0, 1e-6 * wt0, "symmetric top: w_z = w0 sin(lambda t) (%.1f turns)",
              fabs(lam * T) / (2 * M_PI));
    wt_vec3 H0 = ang_mom_world(&top, &tr.s[0]), H1 = ang_mom_world(&top, e);
    CHECK_ABS(wt_v3_norm(wt_v3_sub(H1, H0)) / wt_v3_norm(H0), 0, 1e-7,
              "symmetric top: angular momentum fixed in the target frame");
    CHECK_ABS(e->work, 0, 1e-15, "no work in a layer that resists nothing");
    CHECK_REL(e->x.x - tr.s[0].x.x, 50 * T, 1e-12, "uniform translation");
    /* Asymmetric body with products of inertia: energy and |H| conserved. */
    o.rtol = 1e-10;
    wt_traj_launch la = launch(wt_v3(0, 0, 0), wt_v3(1, 0, 0), 50, 0.3, wt_v3(900, -1500, 2500));
    s = wt__traj6d_solve(&b, gh, REF, G20, &o, &la, &tr, &st, NULL);
    e = &tr.s[tr.n - 1];
    wt_vec3 Iw0 = wt_m3_apply(b.inertia, tr.s[0].omega), Iw1 = wt_m3_apply(b.inertia, e->omega);
    CHECK(s == WT_OK, "asymmetric torque-free body solves");
    CHECK_REL(wt_v3_dot(e->omega, Iw1), wt_v3_dot(tr.s[0].omega, Iw0), 1e-8, "asymmetric body: rotational energy conserved");
    H0 = ang_mom_world(&b, &tr.s[0]);
    H1 = ang_mom_world(&b, e);
    CHECK_ABS(wt_v3_norm(wt_v3_sub(H1, H0)) / wt_v3_norm(H0), 0, 1e-8,
              "asymmetric body: angular momentum vector conserved in the target frame");
    CHECK(wt_v3_norm(wt_v3_sub(e->omega, tr.s[0].omega)) > 0.1 * wt_v3_norm(e->omega),
          "asymmetric body: the body-axis angular velocity does change (Euler coupling active)");
    wt__target_free(gh);
    wt__traj_clear(&tr);
    free(els);
}

static void test_interface(void)
{
    /* Two layers meeting at x = X, the stiffer first; a sphere launched along +y on the interface. */
    const char *g[] = {"gelatin-20", "gelatin-10"};
    double X = 0.05, th[] = {X, INFINITY};
    wt_target *tg = layers(g, th, 2);
    double D = 0.25 * WT_INCH, m = 1.04e-3;
    wt_surface_element *gel; /* a Gauss-Legendre sphere: symmetric about the plane of motion */
    size_t ng = gl_sphere(0.5 * D, 16, 32, &gel);
    wt_traj_rigid rig = rigid(m, wt_v3(0, 0, 0), 0.1 * m * D * D, 0.1 * m * D * D, 0.1 * m * D * D, gel, ng);
    wt_traj_opts o;
    wt__traj_opts_default(&o);
    wt_traj tr;
    wt__traj_init(&tr);
    wt_traj_launch l = launch(wt_v3(X, 0, 0), wt_v3(0, 1, 0), 200, 0, wt_v3(0, 0, 0));
    wt_status s = wt__traj6d_solve(&rig, tg, REF, G20, &o, &l, &tr, NULL, NULL);
    const wt_traj_sample *e = &tr.s[tr.n - 1];
    CHECK(s == WT_OK, "sphere along the interface solves (starts embedded)");
    CHECK(e->x.x - X > 0.02 * tr.depth && tr.lateral_deviation > 0,
          "along the interface the sphere deflects away from the stiffer layer (+x by %.3f in over %.3f in)",
          (e->x.x - X) / WT_INCH, tr.depth / WT_INCH);
    CHECK_ABS(e->x.z, 0, 1e-9 * tr.depth, "and stays in the plane of its velocity and the interface normal");
    wt__traj_clear(&tr);
    free(gel);
    wt__target_free(tg);
}

static atomic_int cancel_flag;

static void cancel_cb(void *user, double pct, const char *stage)
{
    (void)user;
    (void)stage;
    if (pct > 20) cancel_flag = 1;
}

static void test_errors(void)
{
    const char *g[] = {"gelatin-20"};
    double inf[] = {INFINITY};
    wt_target *tg = layers(g, inf, 1);
    wt_body *b = sphere_body(0.005, 1e-3, 500);
    wt_traj_rigid rig;
    wt__traj_rigid_of_body(b, &rig);
    wt_traj tr;
    wt__traj_init(&tr);
    wt_progress pg;
    wt_traj_launch l = launch(wt_v3(0, 0, 0), wt_v3(1, 0, 0), 200, 0, wt_v3(0, 0, 0));
    wt_traj_opts o;
#define EXPECT(setup, want, path_, what)                                                                       \
    do {                                                                                                       \
        wt__traj_opts_default(&o);                                                                              \
        wt_traj_launch L = l;                                                                                  \
        wt_traj_rigid R = rig;                                                                                 \
        (void)L;                                                                                               \
        (void)R;                                                                                               \
        setup;                                                                                                 \
        wt_progress_init(&pg);                                                                                 \
        wt_status s_ = wt__traj6d_solve(&R, tg, REF, G20, &o, &L, &tr, NULL, &pg);                              \
        CHECK(s_ == (want) && strcmp(pg.err.path, path_) == 0, "%s: status %d at '%s' (%s)", what, s_,        \
              pg.err.path, pg.err.message);                                                                    \
    } while (0)
    EXPECT(o.dof = 2, WT_EINVAL, "/model/dof", "dof 2 rejected");
    EXPECT(o.v_eps = 0, WT_ERANGE, "/model/v_eps", "v_eps 0 rejected");
    EXPECT(o.rtol = 0.5, WT_ERANGE, "/model/rtol", "rtol 0.5 rejected");
    EXPECT(o.max_time = -1, WT_ERANGE, "/model/max_time", "negative max_time rejected");
    EXPECT(o.stop_speed = 0, WT_ERANGE, "/model/stop_speed", "stop speed 0 rejected");
    EXPECT(o.samples = 1, WT_ERANGE, "/model/samples", "one sample rejected");
    EXPECT(o.area_law = WT_AREA_COUNT, WT_EINVAL, "/model/area_law", "unknown area law rejected");
    EXPECT(o.force = (wt_traj_force)7, WT_EINVAL, "/model/method", "unknown force rejected");
    EXPECT(R.n_els = 0, WT_EINVAL, "/model/surface_elements", "surface law without elements rejected");
    EXPECT(R.mass = 0, WT_EINVAL, "/projectile", "massless body rejected");
    EXPECT(R.inertia[0][0] = R.inertia[1][1] = R.inertia[2][2] = 0, WT_EINVAL, "/projectile",
           "singular inertia rejected at 6 DOF");
    EXPECT((o.force = WT_FORCE_POINT, R.presented_diameter = 0), WT_EINVAL, "/projectile",
           "point law without a presented diameter rejected");
    EXPECT(L.speed = 0, WT_EINVAL, "/impact/velocity", "zero speed rejected");
    EXPECT((o.dof = 3, L.direction = wt_v3(1, 0, 0.2)), WT_EINVAL, "/model/dof", "3-DOF out of the x-y plane rejected");
    EXPECT((o.dof = 3, L.spin = wt_v3(5, 0, 0)), WT_EINVAL, "/model/dof", "3-DOF with spin about x rejected");
    EXPECT((L.point = wt_v3(-1, 0, 0), L.direction = wt_v3(-1, 0, 0)), WT_EINVAL, "/impact/point",
           "a line of flight that never meets the target rejected");
    EXPECT(o.max_time = 1e-5, WT_ENOCONV, "/model/max_time", "a flight longer than max_time is an error");
    /* Cancellation through the progress callback. */
    wt__traj_opts_default(&o);
    wt_progress_init(&pg);
    cancel_flag = 0;
    pg.cancel = &cancel_flag;
    pg.report = cancel_cb;
    wt_status s = wt__traj6d_solve(&rig, tg, REF, G20, &o, &l, &tr, NULL, &pg);
    CHECK(s == WT_ECANCELED && cancel_flag, "raising the cancel flag mid-flight stops the solve");
    /* wt__traj6d_resultant shares the option checks. */
    const double I3[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    wt_vec3 F, M;
    wt_error err = {0};
    wt__traj_opts_default(&o);
    o.v_eps = -1;
    CHECK(wt__traj6d_resultant(&rig, tg, REF, G20, &o, wt_v3(0, 0, 0), wt_v3(1, 0, 0), wt_v3(0, 0, 0), I3, &F, &M, NULL,
                              &err) == WT_ERANGE,
          "resultant: bad options rejected");
    wt__traj_clear(&tr);
    wt__body_free(b);
    wt__target_free(tg);
}

static void test_names(void)
{
    double k[3];
    wt__traj_area_factors(WT_AREA_SEED, k);
    CHECK(k[0] == 1 && k[1] == 1 && k[2] == 1, "seed area law: factors 1, 1, 1");
    wt__traj_area_factors(WT_AREA_SPHERE_CONSISTENT, k);
    CHECK(k[0] == 1 && k[1] == 1.5 && k[2] == 2, "sphere-consistent area law: factors 1, 3/2, 2");
    CHECK(strcmp(wt__area_law_names[WT_AREA_SEED], "seed") == 0 &&
              strcmp(wt__area_law_names[WT_AREA_SPHERE_CONSISTENT], "sphere_consistent") == 0 &&
              !wt__area_law_names[WT_AREA_COUNT],
          "area law names");
    CHECK(strcmp(wt__outcome_names[WT_OUTCOME_RICOCHET], "ricochet") == 0, "outcome names include ricochet");
}

/* The engine through wt_run: result keys, and the trajectory exported as CSV and VTK. */
static void test_run(void)
{
    static const char *text = "{\"projectile\": {\"shape\": \"cylinder\", \"diameter\": \"0.25 in\", \"length\": \"0.50 in\", "
                              "\"mass\": \"3.12 g\"}, \"impact\": {\"velocity\": \"740 ft/s\", \"yaw\": \"1 deg\"}, "
                              "\"model\": {\"samples\": 50}}";
    wt_case *c = NULL;
    wt_error err = {0};
    wt_status s = wt_case_parse(text, strlen(text), &c, &err);
    wt_result *r = NULL;
    wt_progress pg;
    wt_progress_init(&pg);
    if (s == WT_OK) s = wt_run(c, &r, &pg);
    CHECK(s == WT_OK, "cylinder case runs through wt_run (%s %s)", err.message, pg.err.message);
    if (s != WT_OK) {
        wt_case_free(c);
        return;
    }
    json_t *res = wt_result_json(r), *pen = json_object_get(res, "penetration"), *tj = json_object_get(res, "trajectory");
    CHECK(strcmp(json_string_value(json_object_get(pen, "model")), "6dof") == 0 &&
              strcmp(json_string_value(json_object_get(pen, "method")), "surface") == 0 &&
              strcmp(json_string_value(json_object_get(pen, "outcome")), "stopped") == 0,
          "penetration: 6dof, surface, stopped");
    double depth = json_number_value(json_object_get(pen, "depth_m")), W = json_number_value(json_object_get(pen, "work_j")),
           ke = json_number_value(json_object_get(pen, "kinetic_energy_lost_j"));
    CHECK(depth > 0.15 && depth < 0.3, "penetration.depth_m %.4f m", depth);
    CHECK_REL(-W, ke, 1e-6, "penetration.work_j = -kinetic_energy_lost_j");
    CHECK(json_array_size(json_object_get(pen, "final_axis")) == 3 && json_object_get(pen, "lateral_deviation_m") &&
              json_object_get(pen, "max_yaw_rad") && json_integer_value(json_object_get(pen, "ode_steps")) > 10 &&
              json_array_size(json_object_get(pen, "layers")) == 1,
          "penetration summary: final_axis, lateral deviation, largest yaw, steps, material segments");
    CHECK(json_array_size(json_object_get(tj, "t_s")) == 50 && json_array_size(json_object_get(tj, "key_point_0_m")) == 50,
          "trajectory: 50 samples with key points");
    json_t *sv = json_object_get(res, "solver");
    CHECK(json_integer_value(json_object_get(sv, "dof")) == 6 && json_integer_value(json_object_get(sv, "rhs_evals")) ==
                                                                     json_integer_value(json_object_get(pen, "rhs_evals")),
          "solver section: dof 6 and the RHS count");
    char *buf = NULL;
    size_t len = 0;
    s = wt_report_export(res, "trajectory", WT_FMT_VTK, &buf, &len, &err);
    CHECK(s == WT_OK && strstr(buf, "DATASET POLYDATA\nPOINTS 50 double\n") && strstr(buf, "LINES 1 51\n50 0 1 2") &&
              strstr(buf, "POINT_DATA 50\n") && strstr(buf, "SCALARS speed_mps double 1") &&
              strstr(buf, "VECTORS axis_x double"),
          "trajectory as legacy VTK: the centre line as one polyline with point data");
    free(buf);
    s = wt_report_export(res, "trajectory", WT_FMT_CSV, &buf, &len, &err);
    CHECK(s == WT_OK && strstr(buf, "position_x_m,position_y_m,position_z_m"), "trajectory as CSV");
    free(buf);
    s = wt_report_export(res, "penetration", WT_FMT_VTK, &buf, &len, &err);
    CHECK(s == WT_EUNSUPPORTED && !buf, "VTK of the penetration section: unsupported");
    wt_result_free(r);
    wt_case_free(c);
    /* Slow enough to stop within one presented diameter: no penetration (section 1.1.2). */
    static const char *slow = "{\"projectile\": {\"shape\": \"cylinder\", \"diameter\": \"0.25 in\", \"length\": \"0.50 in\", "
                              "\"mass\": \"3.12 g\"}, \"impact\": {\"velocity\": \"60 ft/s\"}, \"outputs\": [\"penetration\"]}";
    c = NULL;
    s = wt_case_parse(slow, strlen(slow), &c, &err);
    r = NULL;
    if (s == WT_OK) s = wt_run(c, &r, NULL);
    pen = r ? json_object_get(wt_result_json(r), "penetration") : NULL;
    CHECK(s == WT_OK && strcmp(json_string_value(json_object_get(pen, "outcome")), "no_penetration") == 0 &&
              json_number_value(json_object_get(pen, "depth_m")) < 0.25 * WT_INCH,
          "cylinder at 60 ft/s stops within one diameter: no_penetration (depth %.2f mm)",
          pen ? 1e3 * json_number_value(json_object_get(pen, "depth_m")) : -1.0);
    wt_result_free(r);
    wt_case_free(c);
}

int main(void)
{
    wt_init();
    REF = wt_retard_ref_find(WT_RETARD_DEFAULT_REF);
    G20 = wt_material_find("gelatin-20");
    test_names();
    test_integrands();
    test_sphere_1d();
    test_dynamics();
    test_interface();
    test_errors();
    test_run();
    return check_done();
}
