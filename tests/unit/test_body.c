/* test_body.c - projectile geometry: mass properties against independent integrations, surface
 * elements (areas, sphere moments), key points, support function, tessellation and every error
 * path of wt__body_create. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "body.h"
#include "check.h"
#include <wt/units.h>

#define DEG (M_PI / 180.0)

static wt_body_spec spec0(wt_shape shape)
{
    wt_body_spec s;
    memset(&s, 0, sizeof s);
    s.shape = shape;
    s.mass = NAN;
    s.density = NAN;
    s.cut_angle = 0;
    s.short_length = NAN;
    s.surface_elements = WT_BODY_DEFAULT_ELEMENTS;
    return s;
}

static wt_body *make(const wt_body_spec *s)
{
    wt_body *b = NULL;
    wt_error e = {0};
    if (wt__body_create(s, &b, &e) != WT_OK) printf("# create failed: %s %s\n", e.path, e.message);
    return b;
}

/* ---- mass properties from raw moments (the test's own assembly) ------------------------- */

typedef struct props {
    double m, g[3], I[3][3];
} props;

static props assemble(double rho, double m0, const double m1[3], const double m2[3][3])
{
    props p;
    p.m = rho * m0;
    for (int k = 0; k < 3; k++) p.g[k] = m1[k] / m0;
    double C[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) C[i][j] = rho * (m2[i][j] - m0 * p.g[i] * p.g[j]);
    /* Ixx = ∫(y^2 + z^2) dm, Ixy entry = -∫xy dm (Eq. 1-16) */
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            p.I[i][j] = i == j ? C[(i + 1) % 3][(i + 1) % 3] + C[(i + 2) % 3][(i + 2) % 3] : -C[i][j];
    return p;
}

static double max_abs3(const double I[3][3])
{
    double m = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) m = fmax(m, fabs(I[i][j]));
    return m;
}

static void check_props(const wt_body *b, const props *want, double rtol, const char *what)
{
    wt_vec3 g = wt__body_center_of_mass(b);
    double I[3][3], scale_g = 0, scale_i = max_abs3(want->I);
    for (int k = 0; k < 3; k++) scale_g = fmax(scale_g, fabs(want->g[k]));
    scale_g = fmax(scale_g, wt__body_bounding_radius(b));
    wt__body_inertia(b, I);
    CHECK_REL(wt__body_mass(b), want->m, rtol, "%s: mass", what);
    CHECK_ABS(g.x, want->g[0], rtol * scale_g, "%s: centre of mass x", what);
    CHECK_ABS(g.y, want->g[1], rtol * scale_g, "%s: centre of mass y", what);
    CHECK_ABS(g.z, want->g[2], rtol * scale_g, "%s: centre of mass z", what);
    const char *nm[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; i++)
        for (int j = i; j < 3; j++)
            CHECK_ABS(I[i][j], want->I[i][j], rtol * scale_i, "%s: inertia %s%s", what, nm[i], nm[j]);
    CHECK(I[0][1] == I[1][0] && I[0][2] == I[2][0] && I[1][2] == I[2][1], "%s: inertia matrix symmetric", what);
}

/* ---- independent integration of the cut cylinder: nested quadrature ---------------------- *
 * ∫_{-a}^{a} dy ∫_{-w(y)}^{w(y)} dz ∫_0^{h(y)} x^p y^q z^r dx, w = sqrt(a^2 - y^2),
 * h = l_m + y tan λ: Gauss-Legendre (exact for these polynomials) in x and z, GSL CQUAD (adaptive,
 * copes with the square-root end points) in y. */
typedef struct qctx {
    double a, lm, c;
    int p, q, r;
    gsl_integration_glfixed_table *gl;
} qctx;

static double ipow(double x, int n)
{
    double r = 1;
    while (n-- > 0) r *= x;
    return r;
}

static double q_y(double y, void *vp)
{
    const qctx *c = vp;
    double w = sqrt(fmax(0.0, c->a * c->a - y * y)), h = c->lm + c->c * y, s = 0;
    for (size_t i = 0; i < c->gl->n; i++) {
        double z, wz;
        gsl_integration_glfixed_point(-w, w, i, &z, &wz, c->gl);
        for (size_t j = 0; j < c->gl->n; j++) {
            double x, wx;
            gsl_integration_glfixed_point(0, h, j, &x, &wx, c->gl);
            s += wz * wx * ipow(x, c->p) * ipow(y, c->q) * ipow(z, c->r);
        }
    }
    return s;
}

static double quad_moment(double a, double lm, double c, int p, int q, int r, gsl_integration_cquad_workspace *ws,
                          gsl_integration_glfixed_table *gl)
{
    qctx ctx = {a, lm, c, p, q, r, gl};
    gsl_function F = {q_y, &ctx};
    double v, err;
    size_t nev;
    gsl_integration_cquad(&F, -a, a, 0, 1e-13, ws, &v, &err, &nev);
    return v;
}

static props cut_cylinder_by_quadrature(double a, double L, double lam, double rho)
{
    double c = tan(lam), lm = L - a * c, m0, m1[3], m2[3][3];
    gsl_integration_cquad_workspace *ws = gsl_integration_cquad_workspace_alloc(200);
    gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc(4);
    m0 = quad_moment(a, lm, c, 0, 0, 0, ws, gl);
    int e[3];
    for (int i = 0; i < 3; i++) {
        memset(e, 0, sizeof e);
        e[i] = 1;
        m1[i] = quad_moment(a, lm, c, e[0], e[1], e[2], ws, gl);
        for (int j = i; j < 3; j++) {
            memset(e, 0, sizeof e);
            e[i]++;
            e[j]++;
            m2[i][j] = m2[j][i] = quad_moment(a, lm, c, e[0], e[1], e[2], ws, gl);
        }
    }
    gsl_integration_cquad_workspace_free(ws);
    gsl_integration_glfixed_table_free(gl);
    return assemble(rho, m0, m1, m2);
}

/* Mass properties of the inscribed polyhedron with n segments (divergence theorem, mesh.c). */
static props polyhedron(const wt_body *b, int n, double rho)
{
    wt_mesh *m = NULL;
    props p;
    memset(&p, 0, sizeof p);
    if (wt__body_tessellate(b, n, &m) != WT_OK) return p;
    double v, f[3], s[3][3];
    wt_mesh_volume_moments(m, NULL, &v, f, s);
    wt_mesh_free(m);
    return assemble(rho, v, f, s);
}

/* Richardson extrapolation of the polyhedra with n and 2n segments (error ~ 1/n^2). */
static props richardson(const wt_body *b, int n, double rho)
{
    props p1 = polyhedron(b, n, rho), p2 = polyhedron(b, 2 * n, rho), r;
    r.m = (4 * p2.m - p1.m) / 3;
    for (int k = 0; k < 3; k++) r.g[k] = (4 * p2.g[k] - p1.g[k]) / 3;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) r.I[i][j] = (4 * p2.I[i][j] - p1.I[i][j]) / 3;
    return r;
}

static void check_faces(const wt_body *b, const char *what)
{
    const wt_surface_element *el;
    size_t n = wt__body_elements(b, &el), total = 0;
    double area = 0;
    for (size_t f = 0; f < wt__body_face_count(b); f++) {
        size_t first, cnt;
        wt__body_face_elements(b, (int)f, &first, &cnt);
        double s = 0;
        int same = 1;
        for (size_t i = first; i < first + cnt; i++) {
            s += el[i].area;
            same &= el[i].face == (int)f && el[i].area > 0;
        }
        total += cnt;
        area += wt__body_face_area(b, (int)f);
        CHECK(same, "%s: face %s elements carry their face and a positive area", what, wt__body_face_name(b, (int)f));
        CHECK_ABS(s, wt__body_face_area(b, (int)f), 1e-12 * wt__body_surface_area(b), "%s: face %s element areas sum to its area",
                  what, wt__body_face_name(b, (int)f));
    }
    CHECK(total == n, "%s: faces cover all %zu elements", what, n);
    CHECK_REL(area, wt__body_surface_area(b), 1e-14, "%s: face areas sum to the surface area", what);
    int unit = 1, arms = 1;
    wt_vec3 g = wt__body_center_of_mass(b);
    for (size_t i = 0; i < n; i++) {
        unit &= fabs(wt_v3_norm(el[i].n) - 1) < 1e-12;
        wt_vec3 r = wt_v3_sub(el[i].p, g), rxn = wt_v3_cross(r, el[i].n);
        arms &= wt_v3_norm(wt_v3_sub(r, el[i].r)) <= 1e-15 * (1 + wt_v3_norm(r)) &&
                wt_v3_norm(wt_v3_sub(rxn, el[i].rxn)) <= 1e-15 * (1 + wt_v3_norm(r));
    }
    CHECK(unit, "%s: element normals are unit vectors", what);
    CHECK(arms, "%s: element arms r = p - G and r x n", what);
    /* the divergence theorem on the elements: ∮ n dS = 0 and ∮ x.n dS = 3 V (to quadrature
     * accuracy: points and normals at cell centres) */
    wt_vec3 sn = wt_v3(0, 0, 0);
    double xn = 0;
    for (size_t i = 0; i < n; i++) {
        sn = wt_v3_axpy(el[i].area, el[i].n, sn);
        xn += el[i].area * wt_v3_dot(el[i].p, el[i].n);
    }
    CHECK_ABS(wt_v3_norm(sn), 0, 2e-4 * wt__body_surface_area(b), "%s: element normals close (|sum n dS| / S)", what);
    if (wt__body_volume(b) > 0) CHECK_REL(xn / 3, wt__body_volume(b), 1e-3, "%s: sum p.n dS / 3 = volume", what);
}

/* ---- tests -------------------------------------------------------------------------------- */

static void test_cut_cylinder(void)
{
    /* issue 4 acceptance: diameter 2, length 4, 30 deg cut, unit density (seed appendix D) */
    wt_body_spec s = spec0(WT_SHAPE_CUT_CYLINDER);
    s.diameter = 2;
    s.length = 4;
    s.cut_angle = 30 * DEG;
    s.density = 1;
    wt_body *b = make(&s);
    CHECK(b != NULL, "cut cylinder 2 x 4, 30 deg: created");
    if (!b) return;
    props q = cut_cylinder_by_quadrature(1, 4, 30 * DEG, 1);
    check_props(b, &q, 1e-10, "cut cylinder vs nested quadrature");
    props r = richardson(b, 512, 1);
    check_props(b, &r, 1e-8, "cut cylinder vs polyhedra (divergence theorem, Richardson 512/1024)");
    /* the acceptance tolerance, against the independent quadrature: 0.2 % */
    double I[3][3];
    wt__body_inertia(b, I);
    CHECK_REL(I[1][1], q.I[1][1], 2e-3, "cut cylinder: Iyy within the 0.2 %% acceptance");
    /* seed appendix D: V = 10.753 and G = (1.723, 0.042, 0) are right (3 decimals) */
    wt_vec3 g = wt__body_center_of_mass(b);
    CHECK_ABS(wt__body_volume(b), 10.753, 5e-4, "cut cylinder: volume as seed appendix D (10.753)");
    CHECK_ABS(g.x, 1.723, 5e-4, "cut cylinder: Gx as seed appendix D (1.723)");
    CHECK_ABS(g.y, 0.042, 5e-4, "cut cylinder: Gy as seed appendix D (0.042)");
    /* products of inertia: the long side is +y and reaches further in +x, so ∫xy dm > 0 and the
     * Eq. (1-16) entry is negative */
    CHECK(I[0][1] < 0, "cut cylinder: Ixy entry negative (-product, long side toward +y)");
    CHECK(I[0][2] == 0 && I[1][2] == 0, "cut cylinder: no products with z (symmetric in z)");
    check_faces(b, "cut cylinder");
    CHECK_REL(wt__body_face_area(b, WT_FACE_CUT), M_PI / cos(30 * DEG), 1e-14, "cut cylinder: cut face area π a^2 / cos λ");
    CHECK_REL(wt__body_face_area(b, WT_FACE_SIDE), 2 * M_PI * (4 - 2 * tan(30 * DEG)), 1e-14,
              "cut cylinder: uncut side area 2π a short");
    CHECK_REL(wt__body_face_area(b, WT_FACE_SIDE_CUT), 2 * M_PI * tan(30 * DEG), 1e-14,
              "cut cylinder: cut side area 2π a^2 tan λ");
    const wt_surface_element *el;
    size_t n = wt__body_elements(b, &el);
    CHECK(n >= 1800 && n <= 2200, "cut cylinder: %zu elements for the default 2000", n);
    /* the cut-face elements lie on the cut plane x = l_m + y tan λ with its normal */
    size_t f0, nf;
    wt__body_face_elements(b, WT_FACE_CUT, &f0, &nf);
    double worst = 0;
    for (size_t i = f0; i < f0 + nf; i++) {
        worst = fmax(worst, fabs(el[i].p.x - (4 - tan(30 * DEG) + el[i].p.y * tan(30 * DEG))));
        worst = fmax(worst, wt_v3_norm(wt_v3_sub(el[i].n, wt_v3(cos(30 * DEG), -sin(30 * DEG), 0))));
        worst = fmax(worst, fmax(0, el[i].p.y * el[i].p.y + el[i].p.z * el[i].p.z - 1));
    }
    CHECK_ABS(worst, 0, 1e-14, "cut cylinder: cut elements on the cut plane, inside the ellipse, normal (cos λ, -sin λ, 0)");
    wt__body_face_elements(b, WT_FACE_SIDE_CUT, &f0, &nf);
    worst = 0;
    for (size_t i = f0; i < f0 + nf; i++) {
        double h = 4 - tan(30 * DEG) + el[i].p.y * tan(30 * DEG);
        worst = fmax(worst, fabs(hypot(el[i].p.y, el[i].p.z) - 1));
        if (el[i].p.x > h || el[i].p.x < 4 - 2 * tan(30 * DEG)) worst = 1;
    }
    CHECK_ABS(worst, 0, 1e-14, "cut cylinder: cut-side elements on the cylinder between the short side and the cut");
    /* key points of seed Figure 31 */
    const wt_vec3 *kp;
    size_t nk = wt__body_key_points(b, &kp);
    CHECK(nk == 8, "cut cylinder: 8 key points (4 of Figure 31 + 4 for 3-D)");
    double ls = 4 - 2 * tan(30 * DEG);
    CHECK(kp[0].x == 4 && kp[0].y == 1 && kp[0].z == 0, "cut cylinder: key point tip (L, a, 0)");
    CHECK_ABS(kp[1].x, ls, 1e-15, "cut cylinder: key point short corner x");
    CHECK(kp[1].y == -1 && kp[2].x == 0 && kp[2].y == -1 && kp[3].x == 0 && kp[3].y == 1,
          "cut cylinder: key points short corner, base corners");
    CHECK(strcmp(wt__body_key_point_name(b, 0), "tip") == 0 && wt__body_key_point_name(b, 8) == NULL,
          "cut cylinder: key point names");
    /* support function vs the vertices of a fine inscribed polyhedron */
    wt_mesh *m = NULL;
    CHECK_STATUS(wt__body_tessellate(b, 2048, &m), WT_OK, "cut cylinder: tessellation with 2048 segments");
    if (m) {
        wt_vec3 dirs[4] = {wt_v3(1, 0.3, -0.2), wt_v3(-1, 0.1, 0.5), wt_v3(0.2, -1, 0.7), wt_v3(0, 0, 1)};
        for (int k = 0; k < 4; k++) {
            wt_vec3 d = wt_v3_unit(dirs[k]), pt;
            double best = -INFINITY;
            for (size_t i = 0; i < m->n_vertices; i++)
                best = fmax(best, d.x * m->vertices[i][0] + d.y * m->vertices[i][1] + d.z * m->vertices[i][2]);
            double sup = wt__body_support(b, d, &pt);
            CHECK(sup >= best - 1e-13 && sup - best < 5e-6, "cut cylinder: support along direction %d (%.9g vs polyhedron %.9g)",
                  k, sup, best);
            CHECK_ABS(wt_v3_dot(pt, d), sup, 1e-13, "cut cylinder: support point reaches it (direction %d)", k);
        }
        double rmax = 0;
        wt_vec3 gg = wt__body_center_of_mass(b);
        for (size_t i = 0; i < m->n_vertices; i++)
            rmax = fmax(rmax, hypot(hypot(m->vertices[i][0] - gg.x, m->vertices[i][1] - gg.y), m->vertices[i][2] - gg.z));
        CHECK(wt__body_bounding_radius(b) >= rmax - 1e-13 && wt__body_bounding_radius(b) - rmax < 1e-5,
              "cut cylinder: bounding radius %.9g vs polyhedron %.9g", wt__body_bounding_radius(b), rmax);
        wt_mesh_free(m);
    }
    CHECK_REL(wt__body_presented_diameter(b), 2, 1e-15, "cut cylinder: presented diameter = diameter");
    /* principal axes and the inverse */
    double mom[3], inv[3][3];
    wt_vec3 ax[3];
    CHECK_STATUS(wt__body_principal(b, mom, ax), WT_OK, "cut cylinder: principal axes");
    double worst_r = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double s2 = 0;
            for (int k = 0; k < 3; k++) s2 += mom[k] * wt_v3_get(ax[k], i) * wt_v3_get(ax[k], j);
            worst_r = fmax(worst_r, fabs(s2 - I[i][j]));
        }
    CHECK_ABS(worst_r, 0, 1e-13 * max_abs3(I), "cut cylinder: sum of λ v v' rebuilds the inertia");
    CHECK(mom[0] <= mom[1] && mom[1] <= mom[2], "cut cylinder: principal moments ascending");
    CHECK_ABS(wt_v3_dot(wt_v3_cross(ax[0], ax[1]), ax[2]), 1, 1e-13, "cut cylinder: principal axes right-handed");
    wt__body_inertia_inverse(b, inv);
    double wi = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double s2 = 0;
            for (int k = 0; k < 3; k++) s2 += I[i][k] * inv[k][j];
            wi = fmax(wi, fabs(s2 - (i == j)));
        }
    CHECK_ABS(wi, 0, 1e-14, "cut cylinder: inertia x inverse = identity");
    /* the same body from its short side */
    wt_body_spec s2 = s;
    s2.cut_angle = NAN;
    s2.short_length = ls;
    wt_body *b2 = make(&s2);
    if (b2) {
        double I2[3][3];
        wt__body_inertia(b2, I2);
        CHECK_REL(wt__body_get_spec(b2)->cut_angle, 30 * DEG, 1e-14, "cut cylinder from short_length: cut angle resolved");
        CHECK_REL(I2[1][1], I[1][1], 1e-13, "cut cylinder from short_length: same inertia");
    }
    wt__body_free(b2);
    wt__body_free(b);
}

static void test_wedges(void)
{
    /* the .30 cal wedge of Tables 7-8: 0.300 in x 0.600 in, 45 deg cut, steel 7850 kg/m3 */
    wt_body_spec s = spec0(WT_SHAPE_CUT_CYLINDER);
    s.diameter = 0.300 * WT_INCH;
    s.length = 0.600 * WT_INCH;
    s.cut_angle = 45 * DEG;
    s.density = 7850;
    wt_body *b = make(&s);
    if (b) {
        CHECK_ABS(wt__body_mass(b) * 1e3, 4.09, 0.005, ".30 wedge in steel (7850 kg/m3): 4.09 g (got %.4f g)", wt__body_mass(b) * 1e3);
        double a = 0.15 * WT_INCH;
        CHECK_REL(wt__body_volume(b), M_PI * a * a * 0.45 * WT_INCH, 1e-14, ".30 wedge: volume π a^2 (long + short)/2");
        props r = richardson(b, 512, 7850);
        check_props(b, &r, 1e-8, ".30 wedge vs polyhedra");
        props q = cut_cylinder_by_quadrature(a, 0.6 * WT_INCH, 45 * DEG, 7850);
        check_props(b, &q, 1e-10, ".30 wedge vs nested quadrature");
        check_faces(b, ".30 wedge");
    }
    wt__body_free(b);
    /* the full wedge of seed §2.2.3 (7 mm, 45 deg, 8.0 g/cc): the seed's 1.07757 g */
    s.diameter = 7e-3;
    s.length = 7e-3;
    s.density = 8000;
    b = make(&s);
    if (b) {
        CHECK_ABS(wt__body_mass(b) * 1e3, 1.07757, 5e-6, "full 7 mm wedge: seed §2.2.3 mass 1.07757 g");
        CHECK(wt__body_face_area(b, WT_FACE_SIDE) == 0, "full wedge: no uncut side");
        size_t f0, nf;
        wt__body_face_elements(b, WT_FACE_SIDE, &f0, &nf);
        CHECK(nf == 0, "full wedge: no uncut-side elements");
        props r = richardson(b, 512, 8000);
        check_props(b, &r, 1e-8, "full wedge vs polyhedra (tessellation closes at the edge)");
        check_faces(b, "full wedge");
    }
    wt__body_free(b);
}

static void test_sphere(void)
{
    wt_body_spec s = spec0(WT_SHAPE_SPHERE);
    s.diameter = 0.25 * WT_INCH;
    s.mass = 1.04e-3;
    wt_body *b = make(&s);
    if (!b) return;
    double r = 0.125 * WT_INCH, I[3][3];
    wt__body_inertia(b, I);
    CHECK_REL(I[0][0], 0.4 * 1.04e-3 * r * r, 1e-14, "sphere: I = 2/5 m r^2");
    CHECK(I[0][1] == 0 && I[1][2] == 0 && I[1][1] == I[0][0] && I[2][2] == I[0][0], "sphere: isotropic, diagonal");
    CHECK_REL(wt__body_density(b), 1.04e-3 / (4.0 / 3.0 * M_PI * r * r * r), 1e-14, "sphere: density from mass");
    props p = richardson(b, 512, wt__body_density(b));
    check_props(b, &p, 1e-7, "sphere vs polyhedra");
    check_faces(b, "sphere");
    CHECK_REL(wt__body_presented_diameter(b), 0.25 * WT_INCH, 1e-15, "sphere: presented diameter");
    CHECK_REL(wt__body_bounding_radius(b), r, 1e-15, "sphere: bounding radius");
    CHECK_REL(wt__body_support(b, wt_v3(0, 3, 4), NULL), 5 * r, 1e-15, "sphere: support of (0, 3, 4) = 5 r");
    wt__body_free(b);
    /* the moments of the sphere-consistent area law: over the front hemisphere (n.d > 0),
     * ∫ (n.d)^k dS / S_r = 1, 2/3, 1/2 for k = 1, 2, 3 (S_r = π r^2), along the axis and along an
     * oblique direction; errors shrink with the element count */
    double err_prev[2][3] = {{1, 1, 1}, {1, 1, 1}};
    long counts[3] = {500, 2000, 8000};
    const double want[3] = {1, 2.0 / 3.0, 0.5};
    for (int c = 0; c < 3; c++) {
        s.surface_elements = counts[c];
        b = make(&s);
        if (!b) return;
        const wt_surface_element *el;
        size_t n = wt__body_elements(b, &el);
        CHECK(fabs((double)n - counts[c]) < 0.1 * counts[c], "sphere: %zu elements for %ld requested", n, counts[c]);
        wt_vec3 dirs[2] = {wt_v3(1, 0, 0), wt_v3_unit(wt_v3(1, 2, 3))};
        for (int d = 0; d < 2; d++) {
            double mom[3] = {0, 0, 0};
            for (size_t i = 0; i < n; i++) {
                double c1 = wt_v3_dot(el[i].n, dirs[d]);
                if (c1 > 0)
                    for (int k = 0; k < 3; k++) mom[k] += el[i].area * pow(c1, k + 1);
            }
            for (int k = 0; k < 3; k++) {
                double e = fabs(mom[k] / (M_PI * r * r) - want[k]);
                if (d == 0)
                    CHECK_ABS(e, 0, 1e-13, "sphere %zu els: axial ∫cos^%d θ dS / S_r = %g exactly", n, k + 1, want[k]);
                else if (c == 2)
                    CHECK(e < 0.6 * err_prev[d][k],
                          "sphere %zu els: %s ∫cos^%d θ dS error %.2e decreases (from %.2e)", n, d ? "oblique" : "axial", k + 1,
                          e, err_prev[d][k]);
                if (c == 1 && d == 1)
                    CHECK(e < 1e-3, "sphere 2000 els: oblique ∫cos^%d θ dS / S_r = %.6f (want %.6f)", k + 1, mom[k] / (M_PI * r * r), want[k]);
                err_prev[d][k] = e;
            }
        }
        wt__body_free(b);
    }
}

static void test_cylinder(void)
{
    /* Table 6 cylinder: 0.25 in x 0.50 in, 3.12 g */
    wt_body_spec s = spec0(WT_SHAPE_CYLINDER);
    s.diameter = 0.25 * WT_INCH;
    s.length = 0.5 * WT_INCH;
    s.mass = 3.12e-3;
    wt_body *b = make(&s);
    if (!b) return;
    double a = 0.125 * WT_INCH, L = 0.5 * WT_INCH, m = 3.12e-3, I[3][3];
    wt__body_inertia(b, I);
    CHECK_REL(I[0][0], 0.5 * m * a * a, 1e-14, "cylinder: Ixx = m a^2 / 2");
    CHECK_REL(I[1][1], m * (a * a / 4 + L * L / 12), 1e-14, "cylinder: Iyy = m (a^2/4 + L^2/12)");
    CHECK_REL(I[2][2], I[1][1], 1e-15, "cylinder: Izz = Iyy");
    CHECK_REL(wt__body_center_of_mass(b).x, L / 2, 1e-15, "cylinder: centre of mass at L/2");
    props p = richardson(b, 512, wt__body_density(b));
    check_props(b, &p, 1e-8, "cylinder vs polyhedra");
    check_faces(b, "cylinder");
    CHECK(strcmp(wt__body_face_name(b, WT_FACE_TOP), "top") == 0 && wt__body_face_name(b, 3) == NULL &&
              wt__body_face_name(b, -1) == NULL,
          "cylinder: face names, invalid face NULL");
    CHECK(isnan(wt__body_face_area(b, 7)), "cylinder: invalid face area NaN");
    size_t f0 = 9, nf = 9;
    wt__body_face_elements(b, 7, &f0, &nf);
    CHECK(f0 == 0 && nf == 0, "cylinder: invalid face has no elements");
    CHECK_REL(wt__body_support(b, wt_v3(1, 0, 0), NULL), L, 1e-15, "cylinder: support along +x = L");
    CHECK_REL(wt__body_support(b, wt_v3(-1, 1, 0), NULL), a, 1e-15, "cylinder: support along (-1, 1, 0) = a");
    CHECK_REL(wt__body_bounding_radius(b), hypot(L / 2, a), 1e-15, "cylinder: bounding radius");
    wt__body_free(b);
}

/* mean |r - a| of the rim by a fine midpoint rule (independent of the body's root-based value) */
static double rim_mean_dev(const wt_body *b, double a)
{
    enum { N = 1000000 };
    double s = 0;
    for (int i = 0; i < N; i++) s += fabs(wt__body_disc_radius(b, 2 * M_PI * (i + 0.5) / N, NULL) - a);
    return s / N;
}

static double arc_fn(double phi, void *p)
{
    double dr, r = wt__body_disc_radius(p, phi, &dr);
    return sqrt(r * r + dr * dr);
}

static void test_disc(void)
{
    wt_body_spec s = spec0(WT_SHAPE_DISC);
    s.diameter = 10e-3;
    s.length = 1e-3;
    s.edge_amplitude = 0.4e-3;
    s.density = 7850;
    wt_body *b = make(&s);
    if (!b) return;
    double a = 5e-3;
    CHECK_REL(rim_mean_dev(b, a), 0.4e-3, 1e-6, "disc: mean |r - a| of the rim equals the amplitude δ");
    double dr, r0 = wt__body_disc_radius(b, 0.3, &dr), h = 1e-6;
    CHECK_REL(dr, (wt__body_disc_radius(b, 0.3 + h, NULL) - wt__body_disc_radius(b, 0.3 - h, NULL)) / (2 * h), 1e-7,
              "disc: dr/dφ vs central difference");
    CHECK(r0 > a / 2 && r0 < 1.5 * a, "disc: rim radius within a/2 of the circle");
    props p = richardson(b, 1024, 7850);
    check_props(b, &p, 1e-8, "irregular disc vs polyhedra");
    check_faces(b, "irregular disc");
    gsl_integration_workspace *ws = gsl_integration_workspace_alloc(1000);
    gsl_function F = {arc_fn, b};
    double perim, err;
    gsl_integration_qag(&F, 0, 2 * M_PI, 0, 1e-13, 1000, GSL_INTEG_GAUSS61, ws, &perim, &err);
    gsl_integration_workspace_free(ws);
    CHECK_REL(wt__body_face_area(b, WT_FACE_RIM), perim * 1e-3, 1e-12, "disc: rim area = perimeter x thickness (adaptive GSL)");
    CHECK_REL(wt__body_presented_area(b), wt__body_face_area(b, WT_FACE_FRONT), 1e-15, "disc: presented area = face area");
    /* support along the axis: the front face */
    CHECK_REL(wt__body_support(b, wt_v3(1, 0, 0), NULL), 0.5e-3, 1e-12, "disc: support along +x = t/2");
    wt_mesh *m = NULL;
    if (wt__body_tessellate(b, 4096, &m) == WT_OK) {
        wt_vec3 d = wt_v3_unit(wt_v3(0.2, -0.7, 0.4)), pt;
        double best = -INFINITY;
        for (size_t i = 0; i < m->n_vertices; i++)
            best = fmax(best, d.x * m->vertices[i][0] + d.y * m->vertices[i][1] + d.z * m->vertices[i][2]);
        double sup = wt__body_support(b, d, &pt);
        CHECK(sup >= best - 1e-15 && sup - best < 1e-8, "disc: support %.12g vs polyhedron %.12g", sup, best);
        wt_mesh_free(m);
    }
    /* the circular disc (δ = 0): closed forms */
    double I[3][3];
    wt_body_spec c = s;
    c.edge_amplitude = NAN;
    wt_body *bc = make(&c);
    if (bc) {
        double mm = 7850 * M_PI * a * a * 1e-3;
        wt__body_inertia(bc, I);
        CHECK_REL(wt__body_mass(bc), mm, 1e-14, "circular disc: mass");
        CHECK_REL(I[0][0], mm * a * a / 2, 1e-14, "circular disc: Ixx = m a^2 / 2");
        CHECK_REL(I[1][1], mm * (a * a / 4 + 1e-6 / 12), 1e-14, "circular disc: Iyy = m (a^2/4 + t^2/12)");
        CHECK_ABS(wt_v3_norm(wt__body_center_of_mass(bc)), 0, 1e-18, "circular disc: centre of mass at the origin");
    }
    wt__body_free(bc);
    /* the L/D -> 0 limit: a lamina with its mass; equal to a very thin prism of the same mass */
    wt_body_spec l = s;
    l.length = 0;
    l.density = NAN;
    l.mass = 0.5e-3;
    wt_body *bl = make(&l);
    wt_body_spec t = l;
    t.length = 1e-9;
    wt_body *bt = make(&t);
    if (bl && bt) {
        double It[3][3];
        wt__body_inertia(bl, I);
        wt__body_inertia(bt, It);
        CHECK(wt__body_volume(bl) == 0 && isnan(wt__body_density(bl)), "lamina: zero volume, density NaN");
        CHECK_REL(I[0][0], I[1][1] + I[2][2], 1e-14, "lamina: perpendicular-axis theorem Ixx = Iyy + Izz");
        double worst = 0;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) worst = fmax(worst, fabs(I[i][j] - It[i][j]));
        CHECK_ABS(worst, 0, 1e-9 * I[0][0], "lamina: the limit of a prism 1e-9 m thick of the same mass");
        CHECK(wt__body_face_area(bl, WT_FACE_RIM) == 0, "lamina: no rim");
        check_faces(bl, "lamina");
        wt_mesh *lm = NULL;
        CHECK_STATUS(wt__body_tessellate(bl, 64, &lm), WT_EUNSUPPORTED, "lamina: no enclosed volume to tessellate");
    }
    wt__body_free(bl);
    wt__body_free(bt);
    wt__body_free(b);
}

static void test_mesh_body(void)
{
    /* a mesh body built from the tessellated cut cylinder equals that polyhedron, far from the
     * origin too (the sums are taken about the vertex centroid) */
    wt_body_spec s = spec0(WT_SHAPE_CUT_CYLINDER);
    s.diameter = 2;
    s.length = 4;
    s.cut_angle = 30 * DEG;
    s.density = 2;
    wt_body *b = make(&s);
    wt_mesh *m = NULL;
    if (!b || wt__body_tessellate(b, 64, &m) != WT_OK) {
        CHECK(0, "mesh body: tessellation");
        wt__body_free(b);
        return;
    }
    props want = polyhedron(b, 64, 2);
    wt_body_spec ms = spec0(WT_SHAPE_MESH);
    ms.mesh = m;
    ms.density = 2;
    ms.surface_elements = 3000;
    wt_body *mb = make(&ms);
    if (mb) {
        check_props(mb, &want, 1e-12, "mesh body (64-segment cut cylinder)");
        check_faces(mb, "mesh body");
        const wt_surface_element *el;
        size_t n = wt__body_elements(mb, &el);
        CHECK(n >= 3000 && n % m->n_triangles == 0, "mesh body: %zu elements (triangles subdivided) for 3000 requested", n);
        CHECK(wt__body_face_count(mb) == m->n_triangles && strcmp(wt__body_face_name(mb, 0), "triangle") == 0,
              "mesh body: one face per triangle");
        CHECK(wt__body_get_spec(mb)->mesh != m, "mesh body: keeps its own copy of the mesh");
        /* presented area of the convex polyhedron: the 64-gon, π a^2 sin(2π/64)/(2π/64) */
        CHECK_REL(wt__body_presented_area(mb), 0.5 * 64 * sin(2 * M_PI / 64), 1e-13, "mesh body: presented area = the 64-gon");
        const wt_vec3 *kp;
        size_t nk = wt__body_key_points(mb, &kp);
        CHECK(nk == 6 && kp[0].x == 4 && kp[2].x == 0 && strcmp(wt__body_key_point_name(mb, 0), "max_x") == 0,
              "mesh body: key points at the extreme vertices");
        CHECK_REL(wt__body_support(mb, wt_v3(1, 0, 0), NULL), 4, 1e-15, "mesh body: support along +x");
        wt_mesh *m2 = NULL;
        CHECK_STATUS(wt__body_tessellate(mb, 8, &m2), WT_OK, "mesh body: tessellation is a copy");
        CHECK(m2 && m2->n_triangles == m->n_triangles, "mesh body: copy has the same triangles");
        wt_mesh_free(m2);
    }
    wt__body_free(mb);
    for (size_t i = 0; i < m->n_vertices; i++) {
        m->vertices[i][0] += 1000;
        m->vertices[i][1] -= 2000;
        m->vertices[i][2] += 500;
    }
    mb = make(&ms);
    if (mb) {
        double I[3][3];
        wt__body_inertia(mb, I);
        double worst = 0;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) worst = fmax(worst, fabs(I[i][j] - want.I[i][j]));
        CHECK_ABS(worst, 0, 1e-9 * max_abs3(want.I), "mesh body 2000 m from the origin: same central inertia");
        CHECK_ABS(wt__body_center_of_mass(mb).x, want.g[0] + 1000, 1e-9, "mesh body moved: centre of mass moves with it");
    }
    wt__body_free(mb);
    wt_mesh_free(m);
    wt__body_free(b);
}

static void expect_error(wt_body_spec s, wt_status want, const char *path, const char *what)
{
    wt_body *b = (wt_body *)&s; /* must be reset to NULL */
    wt_error e = {0};
    wt_status st = wt__body_create(&s, &b, &e);
    CHECK(st == want && b == NULL && strcmp(e.path, path) == 0 && e.message[0],
          "error: %s -> %s at %s (got %s at %s: %s)", what, wt_status_code(want), path, wt_status_code(st), e.path, e.message);
    wt__body_free(st == WT_OK ? b : NULL);
}

static void test_errors(void)
{
    wt_body_spec s = spec0(WT_SHAPE_SPHERE);
    s.diameter = 0.01;
    s.density = 7850;
    wt_body_spec t;
    t = s;
    t.diameter = 0;
    expect_error(t, WT_ERANGE, "/projectile/diameter", "zero diameter");
    t.diameter = NAN;
    expect_error(t, WT_ERANGE, "/projectile/diameter", "NaN diameter");
    t.diameter = INFINITY;
    expect_error(t, WT_ERANGE, "/projectile/diameter", "infinite diameter");
    t = s;
    t.shape = WT_SHAPE_COUNT;
    expect_error(t, WT_EUNSUPPORTED, "/projectile/shape", "unknown shape");
    t = s;
    t.mass = 1e-3;
    expect_error(t, WT_EINVAL, "/projectile", "both mass and density");
    t = s;
    t.density = NAN;
    expect_error(t, WT_EINVAL, "/projectile", "neither mass nor density");
    t = s;
    t.density = -1;
    expect_error(t, WT_ERANGE, "/projectile/density", "negative density");
    t = s;
    t.density = NAN;
    t.mass = 0;
    expect_error(t, WT_ERANGE, "/projectile/mass", "zero mass");
    t = s;
    t.surface_elements = WT_BODY_MAX_ELEMENTS + 1;
    expect_error(t, WT_ETOOBIG, "/model/surface_elements", "too many surface elements");
    t = s;
    t.shape = WT_SHAPE_CYLINDER;
    t.length = -1;
    expect_error(t, WT_ERANGE, "/projectile/length", "cylinder without a length");
    t.shape = WT_SHAPE_CUT_CYLINDER;
    expect_error(t, WT_ERANGE, "/projectile/length", "cut cylinder without a length");
    t.length = 0.02;
    t.cut_angle = 90 * DEG;
    expect_error(t, WT_ERANGE, "/projectile/cut_angle", "90 deg cut");
    t.cut_angle = -1 * DEG;
    expect_error(t, WT_ERANGE, "/projectile/cut_angle", "negative cut");
    t.cut_angle = 70 * DEG; /* rise 0.0275 > length 0.02 */
    expect_error(t, WT_ERANGE, "/projectile/cut_angle", "cut steeper than the length allows");
    t.cut_angle = NAN;
    t.short_length = 0.03;
    expect_error(t, WT_ERANGE, "/projectile/short_length", "short side longer than the long side");
    t.short_length = -0.001;
    expect_error(t, WT_ERANGE, "/projectile/short_length", "negative short side");
    t = s;
    t.shape = WT_SHAPE_DISC;
    t.length = -1e-3;
    expect_error(t, WT_ERANGE, "/projectile/length", "negative disc thickness");
    t.length = 0.006;
    expect_error(t, WT_ERANGE, "/projectile/length", "disc thicker than D/2");
    t.length = 1e-3;
    t.edge_amplitude = -1e-4;
    expect_error(t, WT_ERANGE, "/projectile/edge_amplitude", "negative rim amplitude");
    t.edge_amplitude = 2e-3;
    expect_error(t, WT_ERANGE, "/projectile/edge_amplitude", "rim amplitude over half the radius");
    t.edge_amplitude = 0;
    t.length = 0;
    expect_error(t, WT_EINVAL, "/projectile/mass", "lamina given a density");
    t = s;
    t.shape = WT_SHAPE_MESH;
    expect_error(t, WT_EINVAL, "/projectile/mesh", "mesh shape without a mesh");
    double v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    unsigned tri[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 0}}; /* last one reversed */
    wt_mesh bad = {4, 4, v, tri};
    t.mesh = &bad;
    expect_error(t, WT_EINVAL, "/projectile/mesh", "mesh shape with an invalid mesh");
    /* a valid mesh with more triangles than the element limit: a cylinder of many segments */
    wt_body_spec cs = spec0(WT_SHAPE_CYLINDER);
    cs.diameter = 1;
    cs.length = 1;
    cs.density = 1;
    cs.surface_elements = 100;
    wt_body *cb = make(&cs);
    wt_mesh *big = NULL;
    if (cb && wt__body_tessellate(cb, WT_BODY_MAX_ELEMENTS / 4 + 8, &big) == WT_OK) {
        t.mesh = big;
        expect_error(t, WT_ETOOBIG, "/projectile/mesh", "mesh with more triangles than the element limit");
    }
    wt_mesh_free(big);
    wt__body_free(cb);
    /* a valid call resets *out on failure and accepts err == NULL */
    wt_body *b = NULL;
    t = s;
    t.diameter = -1;
    CHECK_STATUS(wt__body_create(&t, &b, NULL), WT_ERANGE, "error with err == NULL");
    wt__body_free(NULL);
    CHECK(1, "wt__body_free(NULL) is a no-op");
    CHECK(strcmp(wt__shape_names[WT_SHAPE_CUT_CYLINDER], "cut_cylinder") == 0 && wt__shape_names[WT_SHAPE_COUNT] == NULL,
          "shape names");
    wt_body_spec ok = s;
    b = make(&ok);
    if (b) {
        wt_mesh *m = NULL;
        CHECK_STATUS(wt__body_tessellate(b, 7, &m), WT_EINVAL, "tessellate: fewer than 8 segments");
        CHECK(m == NULL, "tessellate: no mesh on error");
    }
    wt__body_free(b);
    ok.surface_elements = 0;
    b = make(&ok);
    if (b) {
        const wt_surface_element *el;
        size_t f0 = 5, nf = 5;
        wt__body_face_elements(b, 0, &f0, &nf);
        CHECK(wt__body_elements(b, &el) == 0 && nf == 0 && wt__body_mass(b) > 0 && wt__body_face_area(b, 0) > 0,
              "surface_elements 0: mass properties and faces, no elements");
    }
    wt__body_free(b);
    t = s;
    t.surface_elements = -1;
    expect_error(t, WT_ERANGE, "/model/surface_elements", "negative surface element count");
}

int main(void)
{
    gsl_set_error_handler_off();
    test_cut_cylinder();
    test_wedges();
    test_sphere();
    test_cylinder();
    test_disc();
    test_mesh_body();
    test_errors();
    return check_done();
}
