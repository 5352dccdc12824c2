/* body.c - projectile geometry and mass properties (see body.h).
 *
 * For each shape of seed §1.1.1 and §2.2.3 (sphere, platelet, cylinder, cut cylinder) and for a
 * triangulated mesh this file gives the exact mass, centre of mass and inertia tensor about it
 * in the matrix form of seed Equation (1-16), the surface quadrature elements over which the
 * retardation law of Equations (1-13) to (1-15) is integrated, the key points of §2.2.4
 * (Figure 31) and the presented area of the (D/D_r)^2 scaling (Table 1).
 *
 * Mass properties come from the volume moments V = ∫dV, ∫x dV, ∫x x' dV about the body origin,
 * in closed form for the primitives. For the cut cylinder (base disc of radius a, cut plane
 * x = h(y) = l_m + y tan λ, l_m the mean length) they are V = π a^2 l_m, ∫x = (π a^2 l_m^2 +
 * π a^4 tan^2 λ / 4) / 2, ∫y = π a^4 tan λ / 4, ∫x^2 = (π a^2 l_m^3 + 3 l_m π a^4 tan^2 λ / 4) / 3,
 * ∫y^2 = ∫z^2 = l_m π a^4 / 4, ∫xy = l_m tan λ π a^4 / 4 (each is ∫∫ h^k y^j dA / k over the
 * disc). This replaces the seed's appendix-D worksheet, whose inertia entries are wrong (see
 * tests/validation/val_body.c). The platelet's irregular rim r(φ) = a + δ g(φ) is a
 * trigonometric polynomial, so its moments (∫ r^k cos^i φ sin^j φ dφ / k) are computed exactly by
 * the trapezoidal rule with more nodes than their degree; a mesh uses the divergence theorem
 * (mesh.c). The central tensor is C = ∫(x - G)(x - G)' dm and the inertia matrix tr(C) 1 - C,
 * whose off-diagonal entries are the products of inertia with a minus sign (Eq. 1-16).
 *
 * Surface elements: each smooth face is cut into cells of about equal area (the requested
 * count spread over the faces in proportion to their area) whose areas are exact, so that they
 * sum to the face's area: equal-angle latitude bands and longitude sectors on the sphere (points
 * alternately at the band's two Gauss latitudes, so that the moments ∫cos^k θ dS, k <= 3, of the
 * sphere-consistent area law are exact about the x axis), equal-
 * width rings and sectors on flat faces (points at the cells' exact centroids; the cut plane is
 * the affine image of the base), an (x, φ) grid on the curved surfaces, with the part of a cut
 * cylinder beyond its short side divided along each column in proportion to its height. Points
 * lie on the surface at the cells' centres, normals are the unit normals there.
 */
#include "body.h"

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_min.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

const char *const wt__shape_names[] = {"sphere", "disc", "cylinder", "cut_cylinder", "mesh", NULL};

/* The platelet's rim profile g(φ) = K Σ A_k cos(n_k φ + p_k) (seed §1: "the mean amplitude δ
 * of the irregular boundary is user specified"). Fixed, deterministic, zero mean; K makes the
 * mean of |g| exactly 1 (computed at creation). Harmonics 3 to 7 make the rim irregular without
 * a single dominant lobe; no harmonic 1 (which would only shift the disc). */
typedef struct harmonic {
    int n;
    double amp, phase;
} harmonic;
static const harmonic disc_profile[] = {{3, 1.0, 0.0}, {4, 0.5, 1.1}, {5, 0.6, 2.3}, {7, 0.35, 4.0}};
#define N_HARMONICS (sizeof disc_profile / sizeof disc_profile[0])
#define DISC_MAX_DEGREE 7
/* Trapezoidal nodes for the rim moments: exact for trigonometric polynomials of degree < this;
 * the highest needed is r^4 cos^2 φ, degree 4 * 7 + 2 = 30. */
#define DISC_TRAPEZOID 128
/* Composite Gauss-Legendre for integrals of the rim over part of [0, 2π]: sub-intervals of at
 * most 2π/64, 8 nodes each. */
#define GL_NODES 8
#define GL_SUBDIV (2.0 * M_PI / 64.0)

static const char *const face_names_sphere[] = {"sphere"};
static const char *const face_names_cyl[] = {"base", "top", "side"};
static const char *const face_names_cut[] = {"base", "cut", "side", "side_cut"};
static const char *const face_names_disc[] = {"back", "front", "rim"};

/* The phases of the profile as cosines and sines (filled once per body). */
typedef struct profile_tab {
    double cp[N_HARMONICS], sp[N_HARMONICS];
} profile_tab;

struct wt_body {
    wt_body_spec spec;
    wt_mesh *mesh;                   /* owned copy (mesh shape) */
    double a, len, ls, lm, tanl;     /* radius, long side, short side, mean length, tan λ */
    double thick, delta, prof_k;     /* disc thickness, rim amplitude, profile normalisation */
    profile_tab prof;
    double mass, volume, density, area;
    wt_vec3 com;
    double inertia[3][3], inv[3][3];
    double presented_area, presented_diameter, bounding_radius;
    size_t n_faces;
    double *face_area;
    size_t *face_first, *face_n;
    wt_surface_element *els;
    size_t n_els, cap_els;
    wt_vec3 keys[8];
    const char *key_names[8];
    size_t n_keys;
    gsl_integration_glfixed_table *gl; /* during creation only */
};

/* ---- the platelet's rim ----------------------------------------------------------------- */

static void profile_init(profile_tab *t)
{
    for (size_t k = 0; k < N_HARMONICS; k++) {
        t->cp[k] = cos(disc_profile[k].phase);
        t->sp[k] = sin(disc_profile[k].phase);
    }
}

/* g_raw and its derivative at the angle whose cosine and sine are c and s: cos(nφ + p) from the
 * powers of e^{iφ}, one sincos per evaluation (the harmonics are in increasing order). */
static double profile_cs(const profile_tab *t, double c, double s, double *dg)
{
    double g = 0, d = 0, cn = 1, sn = 0;
    size_t k = 0;
    for (int n = 1; n <= DISC_MAX_DEGREE && k < N_HARMONICS; n++) {
        double c2 = cn * c - sn * s;
        sn = sn * c + cn * s;
        cn = c2;
        if (disc_profile[k].n != n) continue;
        double ca = cn * t->cp[k] - sn * t->sp[k], sa = sn * t->cp[k] + cn * t->sp[k]; /* cos, sin of nφ + p */
        g += disc_profile[k].amp * ca;
        d -= disc_profile[k].amp * n * sa;
        k++;
    }
    if (dg) *dg = d;
    return g;
}

static double profile_raw(const profile_tab *t, double phi, double *dg) { return profile_cs(t, cos(phi), sin(phi), dg); }

/* Antiderivative of the raw profile. */
static double profile_raw_int(double phi)
{
    double s = 0;
    for (size_t k = 0; k < N_HARMONICS; k++)
        s += disc_profile[k].amp * sin(disc_profile[k].n * phi + disc_profile[k].phase) / disc_profile[k].n;
    return s;
}

/* Mean of |g_raw| over a period, exactly: the integral between consecutive roots is a difference
 * of the antiderivative. Roots are bracketed on a fine grid and refined by bisection. Also
 * returns max |g_raw| (sampled on the same grid). */
static double profile_mean_abs(const profile_tab *t, double *gmax)
{
    enum { NS = 4096 };
    double sum = 0, prev_root = 0, mx = 0;
    double x0 = 0, g0 = profile_raw(t, 0, NULL);
    for (int i = 1; i <= NS; i++) {
        double x1 = 2.0 * M_PI * i / NS, g1 = profile_raw(t, x1, NULL);
        if (fabs(g1) > mx) mx = fabs(g1);
        if ((g0 < 0) != (g1 < 0)) {
            double lo = x0, hi = x1, glo = g0;
            for (int it = 0; it < 80; it++) {
                double mid = 0.5 * (lo + hi), gm = profile_raw(t, mid, NULL);
                if ((gm < 0) == (glo < 0)) {
                    lo = mid;
                    glo = gm;
                } else {
                    hi = mid;
                }
            }
            double root = 0.5 * (lo + hi);
            sum += fabs(profile_raw_int(root) - profile_raw_int(prev_root));
            prev_root = root;
        }
        x0 = x1;
        g0 = g1;
    }
    sum += fabs(profile_raw_int(2.0 * M_PI) - profile_raw_int(prev_root));
    *gmax = mx;
    return sum / (2.0 * M_PI);
}

/* The rim radius at the angle with cosine c and sine s, and dr/dφ. */
static double rim_r_cs(const wt_body *b, double c, double s, double *dr)
{
    if (b->delta == 0) {
        if (dr) *dr = 0;
        return b->a;
    }
    double dg, g = profile_cs(&b->prof, c, s, &dg);
    if (dr) *dr = b->delta * b->prof_k * dg;
    return b->a + b->delta * b->prof_k * g;
}

static double rim_r(const wt_body *b, double phi, double *dr) { return rim_r_cs(b, cos(phi), sin(phi), dr); }

double wt__body_disc_radius(const wt_body *b, double phi, double *dr_dphi)
{
    if (b->spec.shape != WT_SHAPE_DISC) {
        if (dr_dphi) *dr_dphi = 0;
        return b->a;
    }
    return rim_r(b, phi, dr_dphi);
}

/* ∫ over [p0, p1] of r^2, r^3 cos φ, r^3 sin φ and the arc length sqrt(r^2 + r'^2), by composite
 * Gauss-Legendre (intervals of at most GL_SUBDIV, 8 nodes: rounding-level for these smooth
 * integrands). */
static void rim_integrals(const wt_body *b, double p0, double p1, double out[4])
{
    memset(out, 0, 4 * sizeof out[0]);
    int nsub = (int)ceil((p1 - p0) / GL_SUBDIV - 1e-9);
    if (nsub < 1) nsub = 1;
    double h = (p1 - p0) / nsub;
    for (int s = 0; s < nsub; s++) {
        double lo = p0 + s * h, hi = lo + h;
        for (size_t k = 0; k < GL_NODES; k++) {
            double x, w;
            gsl_integration_glfixed_point(lo, hi, k, &x, &w, b->gl);
            double c = cos(x), sn = sin(x), dr, r = rim_r_cs(b, c, sn, &dr), r2 = r * r;
            out[0] += w * r2;
            out[1] += w * r2 * r * c;
            out[2] += w * r2 * r * sn;
            out[3] += w * sqrt(r2 + dr * dr);
        }
    }
}

/* Outward unit normal of the rim at φ (in the y-z plane). */
static wt_vec3 rim_normal(const wt_body *b, double phi)
{
    double dr, r = rim_r(b, phi, &dr);
    return wt_v3_unit(wt_v3(0, dr * sin(phi) + r * cos(phi), -dr * cos(phi) + r * sin(phi)));
}

/* Maximum over φ of a smooth 2π-periodic f: a fine scan, then Brent's method (GSL) on the
 * bracket around the best sample. */
typedef struct periodic_fn {
    double (*f)(double phi, void *ctx);
    void *ctx;
} periodic_fn;

static double neg_fn(double x, void *p)
{
    const periodic_fn *pf = p;
    return -pf->f(x, pf->ctx);
}

static double periodic_max(double (*f)(double, void *), void *ctx, double *argmax)
{
    enum { NS = 2048 };
    int best = 0;
    double fb = f(0, ctx);
    for (int i = 1; i < NS; i++) {
        double v = f(2.0 * M_PI * i / NS, ctx);
        if (v > fb) {
            fb = v;
            best = i;
        }
    }
    double h = 2.0 * M_PI / NS, x = best * h;
    periodic_fn pf = {f, ctx};
    gsl_function F = {neg_fn, &pf};
    gsl_min_fminimizer *m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
    if (m && f(x - h, ctx) < fb && f(x + h, ctx) < fb && gsl_min_fminimizer_set(m, &F, x, x - h, x + h) == GSL_SUCCESS) {
        for (int it = 0; it < 60; it++) {
            if (gsl_min_fminimizer_iterate(m) != GSL_SUCCESS) break;
            double lo = gsl_min_fminimizer_x_lower(m), hi = gsl_min_fminimizer_x_upper(m);
            if (gsl_min_test_interval(lo, hi, 1e-14, 0) == GSL_SUCCESS) break;
        }
        double xm = gsl_min_fminimizer_x_minimum(m), fm = f(xm, ctx);
        if (fm > fb) {
            fb = fm;
            x = xm;
        }
    }
    gsl_min_fminimizer_free(m);
    if (argmax) *argmax = x;
    return fb;
}

/* ---- volume moments --------------------------------------------------------------------- */

/* Moments about ref (body frame) of the unit-density body: m0 = ∫dV, m1 = ∫(x - ref) dV,
 * m2 = ∫(x - ref)(x - ref)' dV. For the lamina (disc of zero thickness) they are per unit
 * thickness (m0 is the area) and the through-thickness term is dropped. */
typedef struct moments {
    double m0, m1[3], m2[3][3];
    double ref[3];
} moments;

static void moments_primitive(const wt_body *b, moments *mo)
{
    memset(mo, 0, sizeof *mo);
    double a = b->a, a2 = a * a, a4 = a2 * a2;
    switch (b->spec.shape) {
    case WT_SHAPE_SPHERE:
        mo->m0 = 4.0 / 3.0 * M_PI * a2 * a;
        for (int k = 0; k < 3; k++) mo->m2[k][k] = 4.0 / 15.0 * M_PI * a4 * a;
        break;
    case WT_SHAPE_CYLINDER:
    case WT_SHAPE_CUT_CYLINDER: {
        /* cylinder: tan λ = 0 and l_m = length */
        double lm = b->lm, c = b->tanl;
        mo->m0 = M_PI * a2 * lm;
        mo->m1[0] = 0.5 * (M_PI * a2 * lm * lm + c * c * M_PI * a4 / 4.0);
        mo->m1[1] = c * M_PI * a4 / 4.0;
        mo->m2[0][0] = (M_PI * a2 * lm * lm * lm + 3.0 * lm * c * c * M_PI * a4 / 4.0) / 3.0;
        mo->m2[1][1] = mo->m2[2][2] = lm * M_PI * a4 / 4.0;
        mo->m2[0][1] = mo->m2[1][0] = lm * c * M_PI * a4 / 4.0;
        break;
    }
    case WT_SHAPE_DISC: {
        double A = 0, Ay = 0, Az = 0, Jyy = 0, Jzz = 0, Jyz = 0, w = 2.0 * M_PI / DISC_TRAPEZOID;
        for (int i = 0; i < DISC_TRAPEZOID; i++) {
            double phi = w * i, r = rim_r(b, phi, NULL), r2 = r * r, c = cos(phi), s = sin(phi);
            A += w * r2 / 2.0;
            Ay += w * r2 * r * c / 3.0;
            Az += w * r2 * r * s / 3.0;
            Jyy += w * r2 * r2 * c * c / 4.0;
            Jzz += w * r2 * r2 * s * s / 4.0;
            Jyz += w * r2 * r2 * c * s / 4.0;
        }
        double t = b->thick > 0 ? b->thick : 1.0;
        mo->m0 = A * t;
        mo->m1[1] = Ay * t;
        mo->m1[2] = Az * t;
        mo->m2[0][0] = b->thick > 0 ? A * t * t * t / 12.0 : 0.0;
        mo->m2[1][1] = Jyy * t;
        mo->m2[2][2] = Jzz * t;
        mo->m2[1][2] = mo->m2[2][1] = Jyz * t;
        break;
    }
    default:
        break;
    }
}

static void moments_mesh(const wt_mesh *m, moments *mo)
{
    memset(mo, 0, sizeof *mo);
    for (size_t i = 0; i < m->n_vertices; i++)
        for (int k = 0; k < 3; k++) mo->ref[k] += m->vertices[i][k] / (double)m->n_vertices;
    wt_mesh_volume_moments(m, mo->ref, &mo->m0, mo->m1, mo->m2);
}

/* Mass, centre and inertia from the moments, with density rho (kg per unit of m0). */
static void finish_mass_properties(wt_body *b, const moments *mo, double rho)
{
    double g[3], c[3][3];
    for (int k = 0; k < 3; k++) g[k] = mo->m1[k] / mo->m0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) c[i][j] = rho * (mo->m2[i][j] - mo->m0 * g[i] * g[j]);
    double tr = c[0][0] + c[1][1] + c[2][2];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) b->inertia[i][j] = (i == j ? tr : 0.0) - c[i][j];
    for (int i = 0; i < 3; i++)
        for (int j = i + 1; j < 3; j++) b->inertia[j][i] = b->inertia[i][j] = 0.5 * (b->inertia[i][j] + b->inertia[j][i]);
    b->com = wt_v3(mo->ref[0] + g[0], mo->ref[1] + g[1], mo->ref[2] + g[2]);
    const double (*I)[3] = (const double (*)[3])b->inertia;
    double cof[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            cof[i][j] = I[i1][j1] * I[i2][j2] - I[i1][j2] * I[i2][j1];
        }
    double det = I[0][0] * cof[0][0] + I[0][1] * cof[0][1] + I[0][2] * cof[0][2];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) b->inv[i][j] = cof[j][i] / det;
}

/* ---- surface elements ------------------------------------------------------------------- */

static int push_el(wt_body *b, wt_vec3 p, wt_vec3 n, double area, int face)
{
    if (b->n_els == b->cap_els) {
        size_t cap = b->cap_els ? 2 * b->cap_els : 256;
        wt_surface_element *e = realloc(b->els, cap * sizeof *e);
        if (!e) return 0;
        b->els = e;
        b->cap_els = cap;
    }
    b->els[b->n_els++] = (wt_surface_element){p, n, area, face, wt_v3(0, 0, 0), wt_v3(0, 0, 0)};
    return 1;
}

static long round4(double x)
{
    long k = 4 * lround(x / 4.0);
    return k < 4 ? 4 : k;
}

static long at_least1(double x)
{
    long k = lround(x);
    return k < 1 ? 1 : k;
}

/* A flat face bounded by the rim r(φ) (or the circle r = a): rings of equal width in the
 * normalised radius, each split into sectors (a multiple of 4, symmetric about the y axis) of
 * near-square shape. The face is the image of the y-z region under p = (x0 + sx y, y, z); areas
 * scale by afac. Points are the cells' exact centroids (an affine map keeps centroids). */
static int flat_face(wt_body *b, int face, double x0, double sx, double afac, wt_vec3 n, double ds)
{
    long rings = at_least1(b->a / ds);
    for (long i = 0; i < rings; i++) {
        double r0 = (double)i / rings, r1 = (double)(i + 1) / rings;
        long ns = round4(2.0 * M_PI * (i + 0.5));
        for (long j = 0; j < ns; j++) {
            double in[4], p0 = 2.0 * M_PI * j / ns, p1 = 2.0 * M_PI * (j + 1) / ns;
            rim_integrals(b, p0, p1, in);
            double area = 0.5 * (r1 * r1 - r0 * r0) * in[0];
            double k3 = (r1 * r1 * r1 - r0 * r0 * r0) / 3.0;
            double y = k3 * in[1] / area, z = k3 * in[2] / area;
            if (!push_el(b, wt_v3(x0 + sx * y, y, z), n, afac * area, face)) return 0;
        }
    }
    return 1;
}

/* The curved surface of a cylinder between x0 and x1 (face), and, for a cut cylinder, the part
 * beyond the short side up to the cut plane (face_cut). Columns in φ (measured from +y toward
 * +z, a multiple of 4), rows in x. */
static int curved_faces(wt_body *b, double ds)
{
    double a = b->a;
    long nphi = round4(2.0 * M_PI * a / ds);
    double dphi = 2.0 * M_PI / nphi;
    if (b->ls > 0) {
        long nx = at_least1(b->ls / ds);
        for (long j = 0; j < nphi; j++) {
            double ph = (j + 0.5) * dphi;
            wt_vec3 n = wt_v3(0, cos(ph), sin(ph));
            for (long k = 0; k < nx; k++)
                if (!push_el(b, wt_v3(b->ls * (k + 0.5) / nx, a * n.y, a * n.z), n, a * dphi * b->ls / nx, WT_FACE_SIDE))
                    return 0;
        }
    }
    if (b->spec.shape == WT_SHAPE_CUT_CYLINDER && b->tanl > 0) {
        double c = b->tanl;
        for (long j = 0; j < nphi; j++) {
            double p0 = j * dphi, p1 = (j + 1) * dphi, ph = (j + 0.5) * dphi;
            double col = c * a * a * (dphi + sin(p1) - sin(p0)); /* a ∫ (h(φ) - short) dφ */
            double hgt = c * a * (1.0 + cos(ph));
            long nx = at_least1(hgt / ds);
            wt_vec3 n = wt_v3(0, cos(ph), sin(ph));
            for (long k = 0; k < nx; k++)
                if (!push_el(b, wt_v3(b->ls + hgt * (k + 0.5) / nx, a * n.y, a * n.z), n, col / nx, WT_FACE_SIDE_CUT))
                    return 0;
        }
    }
    return 1;
}

static int sphere_elements(wt_body *b, long want)
{
    double r = b->a;
    long bands = 2 * lround(sqrt(M_PI * (double)want / 4.0) / 2.0);
    if (bands < 4) bands = 4;
    for (long i = 0; i < bands; i++) {
        double th0 = M_PI * i / bands, th1 = M_PI * (i + 1) / bands;
        double z0 = cos(th0), z1 = cos(th1);
        double band = 2.0 * M_PI * r * r * (z0 - z1);
        /* two-point Gauss latitudes in z (the area is uniform in z), alternating between
         * neighbouring cells: each band integrates 1, z, z^2, z^3 exactly */
        double zg[2] = {0.5 * (z0 + z1) + 0.5 * (z0 - z1) / sqrt(3.0), 0.5 * (z0 + z1) - 0.5 * (z0 - z1) / sqrt(3.0)};
        long nl = round4(2.0 * bands * sin(0.5 * (th0 + th1)));
        for (long j = 0; j < nl; j++) {
            double ph = 2.0 * M_PI * (j + 0.5) / nl, cz = zg[j % 2], sz = sqrt(fmax(0.0, 1.0 - cz * cz));
            wt_vec3 n = wt_v3(cz, sz * cos(ph), sz * sin(ph));
            if (!push_el(b, wt_v3_scale(n, r), n, band / nl, WT_FACE_SPHERE)) return 0;
        }
    }
    return 1;
}

static int disc_rim(wt_body *b, double ds)
{
    double t = b->thick, perim = b->face_area[WT_FACE_RIM] / t;
    long nphi = round4(perim / ds), nx = at_least1(t / ds);
    double dphi = 2.0 * M_PI / nphi;
    for (long j = 0; j < nphi; j++) {
        double in[4], ph = (j + 0.5) * dphi;
        rim_integrals(b, j * dphi, (j + 1) * dphi, in);
        double r = rim_r(b, ph, NULL);
        wt_vec3 n = rim_normal(b, ph);
        for (long k = 0; k < nx; k++)
            if (!push_el(b, wt_v3(-0.5 * t + t * (k + 0.5) / nx, r * cos(ph), r * sin(ph)), n, in[3] * t / nx, WT_FACE_RIM))
                return 0;
    }
    return 1;
}

/* Each triangle split into s^2 congruent triangles (s = ceil(sqrt(want / triangles))); points
 * at their centroids. */
static int mesh_elements(wt_body *b, long want)
{
    const wt_mesh *m = b->mesh;
    long s = (long)ceil(sqrt((double)want / (double)m->n_triangles));
    if (s < 1) s = 1;
    for (size_t t = 0; t < m->n_triangles; t++) {
        const double *A = m->vertices[m->triangles[t][0]], *B = m->vertices[m->triangles[t][1]],
                     *C = m->vertices[m->triangles[t][2]];
        wt_vec3 pa = wt_v3(A[0], A[1], A[2]), eb = wt_v3(B[0] - A[0], B[1] - A[1], B[2] - A[2]),
                ec = wt_v3(C[0] - A[0], C[1] - A[1], C[2] - A[2]);
        wt_vec3 cr = wt_v3_cross(eb, ec);
        double area = 0.5 * wt_v3_norm(cr) / (double)(s * s);
        wt_vec3 n = wt_v3_unit(cr);
        for (long i = 0; i < s; i++)
            for (long j = 0; i + j < s; j++) {
                wt_vec3 p = wt_v3_axpy((j + 1.0 / 3.0) / s, ec, wt_v3_axpy((i + 1.0 / 3.0) / s, eb, pa));
                if (!push_el(b, p, n, area, (int)t)) return 0;
                if (i + j < s - 1) {
                    p = wt_v3_axpy((j + 2.0 / 3.0) / s, ec, wt_v3_axpy((i + 2.0 / 3.0) / s, eb, pa));
                    if (!push_el(b, p, n, area, (int)t)) return 0;
                }
            }
    }
    return 1;
}

static int make_elements(wt_body *b)
{
    long want = b->spec.surface_elements;
    double ds = sqrt(b->area / (double)want);
    int ok = 1;
    switch (b->spec.shape) {
    case WT_SHAPE_SPHERE:
        ok = sphere_elements(b, want);
        break;
    case WT_SHAPE_CYLINDER:
        ok = flat_face(b, WT_FACE_BASE, 0, 0, 1, wt_v3(-1, 0, 0), ds) &&
             flat_face(b, WT_FACE_TOP, b->len, 0, 1, wt_v3(1, 0, 0), ds) && curved_faces(b, ds);
        break;
    case WT_SHAPE_CUT_CYLINDER: {
        double cl = 1.0 / sqrt(1.0 + b->tanl * b->tanl); /* cos λ */
        ok = flat_face(b, WT_FACE_BASE, 0, 0, 1, wt_v3(-1, 0, 0), ds) &&
             flat_face(b, WT_FACE_CUT, b->lm, b->tanl, 1.0 / cl, wt_v3(cl, -b->tanl * cl, 0), ds * sqrt(cl)) &&
             curved_faces(b, ds);
        break;
    }
    case WT_SHAPE_DISC:
        ok = flat_face(b, WT_FACE_BACK, -0.5 * b->thick, 0, 1, wt_v3(-1, 0, 0), ds) &&
             flat_face(b, WT_FACE_FRONT, 0.5 * b->thick, 0, 1, wt_v3(1, 0, 0), ds) && (b->thick == 0 || disc_rim(b, ds));
        break;
    case WT_SHAPE_MESH:
        ok = mesh_elements(b, want);
        break;
    default:
        break;
    }
    if (!ok) return 0;
    for (size_t i = 0; i < b->n_els; i++) {
        wt_surface_element *e = &b->els[i];
        e->r = wt_v3_sub(e->p, b->com);
        e->rxn = wt_v3_cross(e->r, e->n);
        int f = e->face;
        if (b->face_n[f]++ == 0) b->face_first[f] = i;
    }
    return 1;
}

/* ---- faces, key points, extent ---------------------------------------------------------- */

static wt_status faces_setup(wt_body *b)
{
    size_t nf = 1;
    switch (b->spec.shape) {
    case WT_SHAPE_CYLINDER:
    case WT_SHAPE_DISC:
        nf = 3;
        break;
    case WT_SHAPE_CUT_CYLINDER:
        nf = 4;
        break;
    case WT_SHAPE_MESH:
        nf = b->mesh->n_triangles;
        break;
    default:
        break;
    }
    b->n_faces = nf;
    b->face_area = calloc(nf, sizeof *b->face_area);
    b->face_first = calloc(nf, sizeof *b->face_first);
    b->face_n = calloc(nf, sizeof *b->face_n);
    if (!b->face_area || !b->face_first || !b->face_n) return WT_ENOMEM;
    double a = b->a, a2 = a * a, *fa = b->face_area;
    switch (b->spec.shape) {
    case WT_SHAPE_SPHERE:
        fa[0] = 4.0 * M_PI * a2;
        break;
    case WT_SHAPE_CYLINDER:
        fa[WT_FACE_BASE] = fa[WT_FACE_TOP] = M_PI * a2;
        fa[WT_FACE_SIDE] = 2.0 * M_PI * a * b->len;
        break;
    case WT_SHAPE_CUT_CYLINDER:
        fa[WT_FACE_BASE] = M_PI * a2;
        fa[WT_FACE_CUT] = M_PI * a2 * sqrt(1.0 + b->tanl * b->tanl);
        fa[WT_FACE_SIDE] = 2.0 * M_PI * a * b->ls;
        fa[WT_FACE_SIDE_CUT] = 2.0 * M_PI * a2 * b->tanl;
        break;
    case WT_SHAPE_DISC: {
        double A = 0, w = 2.0 * M_PI / DISC_TRAPEZOID, in[4];
        for (int i = 0; i < DISC_TRAPEZOID; i++) {
            double r = rim_r(b, w * i, NULL);
            A += 0.5 * w * r * r;
        }
        fa[WT_FACE_BACK] = fa[WT_FACE_FRONT] = A;
        rim_integrals(b, 0, 2.0 * M_PI, in);
        fa[WT_FACE_RIM] = b->thick * in[3];
        break;
    }
    case WT_SHAPE_MESH:
        for (size_t t = 0; t < nf; t++) {
            const unsigned *tr = b->mesh->triangles[t];
            const double *p0 = b->mesh->vertices[tr[0]], *p1 = b->mesh->vertices[tr[1]], *p2 = b->mesh->vertices[tr[2]];
            wt_vec3 e1 = wt_v3(p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]);
            wt_vec3 e2 = wt_v3(p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]);
            fa[t] = 0.5 * wt_v3_norm(wt_v3_cross(e1, e2));
        }
        break;
    default:
        break;
    }
    b->area = 0;
    for (size_t f = 0; f < nf; f++) b->area += fa[f];
    return WT_OK;
}

static void key(wt_body *b, const char *name, double x, double y, double z)
{
    b->key_names[b->n_keys] = name;
    b->keys[b->n_keys++] = wt_v3(x, y, z);
}

static void key_points(wt_body *b)
{
    double a = b->a;
    b->n_keys = 0;
    switch (b->spec.shape) {
    case WT_SHAPE_SPHERE:
        key(b, "front", a, 0, 0);
        key(b, "plus_y", 0, a, 0);
        key(b, "back", -a, 0, 0);
        key(b, "minus_y", 0, -a, 0);
        key(b, "plus_z", 0, 0, a);
        key(b, "minus_z", 0, 0, -a);
        break;
    case WT_SHAPE_CYLINDER:
    case WT_SHAPE_CUT_CYLINDER: {
        int cut = b->spec.shape == WT_SHAPE_CUT_CYLINDER;
        key(b, cut ? "tip" : "end_plus_y", b->len, a, 0);
        key(b, cut ? "short_corner" : "end_minus_y", b->ls, -a, 0);
        key(b, cut ? "base_short_side" : "base_minus_y", 0, -a, 0);
        key(b, cut ? "base_long_side" : "base_plus_y", 0, a, 0);
        key(b, cut ? "cut_plus_z" : "end_plus_z", b->lm, 0, a);
        key(b, cut ? "cut_minus_z" : "end_minus_z", b->lm, 0, -a);
        key(b, "base_minus_z", 0, 0, -a);
        key(b, "base_plus_z", 0, 0, a);
        break;
    }
    case WT_SHAPE_DISC: {
        double h = 0.5 * b->thick, yp = rim_r(b, 0, NULL), ym = -rim_r(b, M_PI, NULL);
        double zp = rim_r(b, 0.5 * M_PI, NULL), zm = -rim_r(b, 1.5 * M_PI, NULL);
        key(b, "front_plus_y", h, yp, 0);
        key(b, "front_minus_y", h, ym, 0);
        key(b, "back_minus_y", -h, ym, 0);
        key(b, "back_plus_y", -h, yp, 0);
        key(b, "front_plus_z", h, 0, zp);
        key(b, "front_minus_z", h, 0, zm);
        key(b, "back_minus_z", -h, 0, zm);
        key(b, "back_plus_z", -h, 0, zp);
        break;
    }
    case WT_SHAPE_MESH: {
        static const int axis[6] = {0, 1, 0, 1, 2, 2};
        static const double sign[6] = {1, 1, -1, -1, 1, -1};
        static const char *const names[6] = {"max_x", "max_y", "min_x", "min_y", "max_z", "min_z"};
        const wt_mesh *m = b->mesh;
        for (int k = 0; k < 6; k++) {
            size_t best = 0;
            for (size_t i = 1; i < m->n_vertices; i++)
                if (sign[k] * m->vertices[i][axis[k]] > sign[k] * m->vertices[best][axis[k]]) best = i;
            key(b, names[k], m->vertices[best][0], m->vertices[best][1], m->vertices[best][2]);
        }
        break;
    }
    default:
        break;
    }
}

typedef struct disc_dir {
    const wt_body *b;
    double dy, dz;   /* support: direction; distance: centre offset */
    double x2;       /* distance: squared axial offset */
} disc_dir;

static double disc_support_fn(double phi, void *p)
{
    const disc_dir *d = p;
    return rim_r(d->b, phi, NULL) * (d->dy * cos(phi) + d->dz * sin(phi));
}

static double disc_dist2_fn(double phi, void *p)
{
    const disc_dir *d = p;
    double r = rim_r(d->b, phi, NULL), y = r * cos(phi) - d->dy, z = r * sin(phi) - d->dz;
    return d->x2 + y * y + z * z;
}

double wt__body_support(const wt_body *b, wt_vec3 d, wt_vec3 *pt)
{
    double a = b->a, best = -INFINITY;
    wt_vec3 bp = wt_v3(0, 0, 0);
    switch (b->spec.shape) {
    case WT_SHAPE_SPHERE: {
        double n = wt_v3_norm(d);
        best = a * n;
        bp = n > 0 ? wt_v3_scale(d, a / n) : wt_v3(a, 0, 0);
        break;
    }
    case WT_SHAPE_CYLINDER:
    case WT_SHAPE_CUT_CYLINDER: {
        /* base ring x = 0; far ring on the cut plane x = l_m + tan λ y (tan λ = 0: x = length) */
        double c = b->tanl;
        double q0 = hypot(d.y, d.z), ey0 = q0 > 0 ? d.y / q0 : 1, ez0 = q0 > 0 ? d.z / q0 : 0;
        double gy = c * d.x + d.y, q1 = hypot(gy, d.z), ey1 = q1 > 0 ? gy / q1 : 1, ez1 = q1 > 0 ? d.z / q1 : 0;
        double s0 = a * q0, s1 = b->lm * d.x + a * q1;
        if (s0 >= s1) {
            best = s0;
            bp = wt_v3(0, a * ey0, a * ez0);
        } else {
            best = s1;
            bp = wt_v3(b->lm + c * a * ey1, a * ey1, a * ez1);
        }
        break;
    }
    case WT_SHAPE_DISC: {
        disc_dir dd = {b, d.y, d.z, 0};
        double phi, s = periodic_max(disc_support_fn, &dd, &phi), r = rim_r(b, phi, NULL);
        double h = d.x >= 0 ? 0.5 * b->thick : -0.5 * b->thick;
        best = h * d.x + s;
        bp = wt_v3(h, r * cos(phi), r * sin(phi));
        break;
    }
    case WT_SHAPE_MESH:
        for (size_t i = 0; i < b->mesh->n_vertices; i++) {
            const double *v = b->mesh->vertices[i];
            double s = d.x * v[0] + d.y * v[1] + d.z * v[2];
            if (s > best) {
                best = s;
                bp = wt_v3(v[0], v[1], v[2]);
            }
        }
        break;
    default:
        break;
    }
    if (pt) *pt = bp;
    return best;
}

static double bounding_radius(const wt_body *b)
{
    wt_vec3 g = b->com;
    switch (b->spec.shape) {
    case WT_SHAPE_SPHERE:
        return b->a + wt_v3_norm(g);
    case WT_SHAPE_CYLINDER:
    case WT_SHAPE_CUT_CYLINDER: {
        /* |p - G|^2 on either ring is quadratic and convex in cos φ: largest at cos φ = ±1 */
        double best = 0;
        for (int s = -1; s <= 1; s += 2) {
            double y = s * b->a, xs[2] = {0, b->lm + b->tanl * y};
            for (int k = 0; k < 2; k++) {
                double dx = xs[k] - g.x, dy = y - g.y, d2 = dx * dx + dy * dy + g.z * g.z;
                if (d2 > best) best = d2;
            }
        }
        return sqrt(best);
    }
    case WT_SHAPE_DISC: {
        double h = 0.5 * b->thick, dx = fabs(g.x) + h;
        disc_dir dd = {b, g.y, g.z, dx * dx};
        return sqrt(periodic_max(disc_dist2_fn, &dd, NULL));
    }
    case WT_SHAPE_MESH: {
        double best = 0;
        for (size_t i = 0; i < b->mesh->n_vertices; i++) {
            const double *v = b->mesh->vertices[i];
            double dx = v[0] - g.x, dy = v[1] - g.y, dz = v[2] - g.z, d2 = dx * dx + dy * dy + dz * dz;
            if (d2 > best) best = d2;
        }
        return sqrt(best);
    }
    default:
        return NAN;
    }
}

/* ---- creation --------------------------------------------------------------------------- */

static wt_status check_geometry(wt_body *b, wt_error *err)
{
    wt_body_spec *s = &b->spec;
    if ((unsigned)s->shape >= WT_SHAPE_COUNT)
        return wt_error_set(err, WT_EUNSUPPORTED, "/projectile/shape", "unknown shape %d", (int)s->shape);
    if (s->surface_elements > WT_BODY_MAX_ELEMENTS)
        return wt_error_set(err, WT_ETOOBIG, "/model/surface_elements", "at most %d surface elements, got %ld",
                            WT_BODY_MAX_ELEMENTS, s->surface_elements);
    if (s->surface_elements < 0)
        return wt_error_set(err, WT_ERANGE, "/model/surface_elements", "must not be negative, got %ld", s->surface_elements);
    if (s->shape == WT_SHAPE_MESH) {
        if (!s->mesh) return wt_error_set(err, WT_EINVAL, "/projectile/mesh", "shape 'mesh' needs a mesh");
        wt_status st = wt_mesh_check(s->mesh, err);
        if (st != WT_OK) return st;
        if (s->mesh->n_triangles > WT_BODY_MAX_ELEMENTS)
            return wt_error_set(err, WT_ETOOBIG, "/projectile/mesh",
                                "a mesh body has one surface element per triangle at least: %zu triangles is over the "
                                "limit of %d elements",
                                s->mesh->n_triangles, WT_BODY_MAX_ELEMENTS);
        if (!(b->mesh = wt_mesh_copy(s->mesh))) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
        s->mesh = b->mesh;
        return WT_OK;
    }
    s->mesh = NULL;
    if (!(s->diameter > 0) || !isfinite(s->diameter))
        return wt_error_set(err, WT_ERANGE, "/projectile/diameter", "must be greater than zero");
    b->a = 0.5 * s->diameter;
    switch (s->shape) {
    case WT_SHAPE_SPHERE:
        break;
    case WT_SHAPE_CYLINDER:
        if (!(s->length > 0) || !isfinite(s->length))
            return wt_error_set(err, WT_ERANGE, "/projectile/length", "a cylinder needs a length greater than zero");
        b->len = b->ls = b->lm = s->length;
        break;
    case WT_SHAPE_CUT_CYLINDER: {
        if (!(s->length > 0) || !isfinite(s->length))
            return wt_error_set(err, WT_ERANGE, "/projectile/length",
                                "a cut cylinder needs its long side as a length greater than zero");
        b->len = s->length;
        if (isnan(s->cut_angle)) {
            if (!(s->short_length >= 0 && s->short_length <= s->length))
                return wt_error_set(err, WT_ERANGE, "/projectile/short_length",
                                    "the short side must be between 0 and the length (%g m), got %g m", s->length,
                                    s->short_length);
            s->cut_angle = atan((s->length - s->short_length) / s->diameter);
        }
        if (!(s->cut_angle >= 0 && s->cut_angle < 0.5 * M_PI))
            return wt_error_set(err, WT_ERANGE, "/projectile/cut_angle", "must be at least 0 and less than 90 deg, got %g deg",
                                s->cut_angle * 180.0 / M_PI);
        b->tanl = tan(s->cut_angle);
        double rise = s->diameter * b->tanl;
        if (rise > s->length * (1.0 + 1e-12))
            return wt_error_set(err, WT_ERANGE, "/projectile/cut_angle",
                                "a %g deg cut across a %g m diameter needs a length of at least %g m (diameter x tan of "
                                "the cut angle), got %g m: the short side would be negative",
                                s->cut_angle * 180.0 / M_PI, s->diameter, rise, s->length);
        if (rise > s->length * (1.0 - 1e-12)) rise = s->length; /* a full wedge: short side exactly 0 */
        b->ls = s->length - rise;
        b->lm = s->length - 0.5 * rise;
        break;
    }
    case WT_SHAPE_DISC: {
        double t = isnan(s->length) ? 0.0 : s->length;
        if (!(t >= 0) || !isfinite(t))
            return wt_error_set(err, WT_ERANGE, "/projectile/length", "a disc's thickness must be at least zero");
        if (t > 0.5 * s->diameter)
            return wt_error_set(err, WT_ERANGE, "/projectile/length",
                                "a disc (platelet, L/D -> 0) may be at most half as thick as its diameter, got L/D = %g; "
                                "use shape 'cylinder'",
                                t / s->diameter);
        b->thick = t;
        double d = isnan(s->edge_amplitude) ? 0.0 : s->edge_amplitude;
        if (!(d >= 0) || !isfinite(d))
            return wt_error_set(err, WT_ERANGE, "/projectile/edge_amplitude", "must be at least zero");
        s->edge_amplitude = d;
        double gmax;
        profile_init(&b->prof);
        b->prof_k = 1.0 / profile_mean_abs(&b->prof, &gmax);
        if (d * b->prof_k * gmax > 0.5 * b->a)
            return wt_error_set(err, WT_ERANGE, "/projectile/edge_amplitude",
                                "a mean amplitude of %g m moves the rim by up to %g m, more than half the radius (%g m); at "
                                "most %g m",
                                d, d * b->prof_k * gmax, b->a, 0.5 * b->a / (b->prof_k * gmax));
        b->delta = d;
        break;
    }
    default:
        break;
    }
    return WT_OK;
}

static wt_status resolve_mass(wt_body *b, const moments *mo, double *rho, wt_error *err)
{
    const wt_body_spec *s = &b->spec;
    int has_m = isfinite(s->mass), has_rho = isfinite(s->density);
    if (has_m == has_rho)
        return wt_error_set(err, WT_EINVAL, "/projectile", "exactly one of mass and density must be given");
    if (has_m && !(s->mass > 0)) return wt_error_set(err, WT_ERANGE, "/projectile/mass", "must be greater than zero");
    if (has_rho && !(s->density > 0))
        return wt_error_set(err, WT_ERANGE, "/projectile/density", "must be greater than zero");
    int lamina = s->shape == WT_SHAPE_DISC && b->thick == 0;
    if (lamina && !has_m)
        return wt_error_set(err, WT_EINVAL, "/projectile/mass",
                            "a disc of zero thickness (the L/D -> 0 limit) has no volume: give its mass, or a thickness "
                            "as length");
    b->volume = lamina ? 0.0 : mo->m0;
    *rho = has_m ? s->mass / mo->m0 : s->density;
    b->mass = has_m ? s->mass : s->density * mo->m0;
    b->density = lamina ? NAN : *rho;
    return WT_OK;
}

static wt_status presented(wt_body *b)
{
    switch (b->spec.shape) {
    case WT_SHAPE_DISC:
        b->presented_area = b->face_area[WT_FACE_FRONT];
        break;
    case WT_SHAPE_MESH: {
        double s = 0;
        for (size_t t = 0; t < b->mesh->n_triangles; t++) {
            const unsigned *tr = b->mesh->triangles[t];
            const double *p0 = b->mesh->vertices[tr[0]], *p1 = b->mesh->vertices[tr[1]], *p2 = b->mesh->vertices[tr[2]];
            /* x component of the triangle's area vector */
            double nx = (p1[1] - p0[1]) * (p2[2] - p0[2]) - (p1[2] - p0[2]) * (p2[1] - p0[1]);
            s += 0.25 * fabs(nx);
        }
        b->presented_area = s;
        break;
    }
    default:
        b->presented_area = M_PI * b->a * b->a;
        break;
    }
    b->presented_diameter = sqrt(4.0 * b->presented_area / M_PI);
    return WT_OK;
}

wt_status wt__body_create(const wt_body_spec *spec, wt_body **out, wt_error *err)
{
    *out = NULL;
    wt_body *b = calloc(1, sizeof *b);
    if (!b) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    b->spec = *spec;
    wt_status s = check_geometry(b, err);
    moments mo;
    double rho = NAN;
    if (s == WT_OK) {
        if (b->spec.shape == WT_SHAPE_MESH)
            moments_mesh(b->mesh, &mo);
        else
            moments_primitive(b, &mo);
        s = resolve_mass(b, &mo, &rho, err);
    }
    if (s == WT_OK) {
        finish_mass_properties(b, &mo, rho);
        b->gl = gsl_integration_glfixed_table_alloc(GL_NODES);
        if (!b->gl || faces_setup(b) != WT_OK || (b->spec.surface_elements > 0 && !make_elements(b)))
            s = wt_error_set(err, WT_ENOMEM, "", "out of memory");
        gsl_integration_glfixed_table_free(b->gl);
        b->gl = NULL;
    }
    if (s != WT_OK) {
        wt__body_free(b);
        return s;
    }
    presented(b);
    key_points(b);
    b->bounding_radius = bounding_radius(b);
    *out = b;
    return WT_OK;
}

void wt__body_free(wt_body *b)
{
    if (!b) return;
    free(b->els);
    free(b->face_area);
    free(b->face_first);
    free(b->face_n);
    wt_mesh_free(b->mesh);
    free(b);
}

const wt_body_spec *wt__body_get_spec(const wt_body *b) { return &b->spec; }
double wt__body_mass(const wt_body *b) { return b->mass; }
double wt__body_volume(const wt_body *b) { return b->volume; }
double wt__body_density(const wt_body *b) { return b->density; }
double wt__body_surface_area(const wt_body *b) { return b->area; }
wt_vec3 wt__body_center_of_mass(const wt_body *b) { return b->com; }
void wt__body_inertia(const wt_body *b, double inertia[3][3]) { memcpy(inertia, b->inertia, sizeof b->inertia); }
void wt__body_inertia_inverse(const wt_body *b, double inv[3][3]) { memcpy(inv, b->inv, sizeof b->inv); }
double wt__body_presented_area(const wt_body *b) { return b->presented_area; }
double wt__body_presented_diameter(const wt_body *b) { return b->presented_diameter; }
double wt__body_bounding_radius(const wt_body *b) { return b->bounding_radius; }

wt_status wt__body_principal(const wt_body *b, double moments_out[3], wt_vec3 axes[3])
{
    double m[9], v[9], e[3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) m[3 * i + j] = b->inertia[i][j];
    gsl_matrix_view A = gsl_matrix_view_array(m, 3, 3);
    gsl_matrix_view V = gsl_matrix_view_array(v, 3, 3);
    gsl_vector_view E = gsl_vector_view_array(e, 3);
    gsl_eigen_symmv_workspace *w = gsl_eigen_symmv_alloc(3);
    if (!w) return WT_ENOMEM;
    int rc = gsl_eigen_symmv(&A.matrix, &E.vector, &V.matrix, w);
    gsl_eigen_symmv_free(w);
    if (rc == GSL_SUCCESS) rc = gsl_eigen_symmv_sort(&E.vector, &V.matrix, GSL_EIGEN_SORT_VAL_ASC);
    if (rc != GSL_SUCCESS) return wt_status_from_gsl(rc);
    for (int k = 0; k < 3; k++) {
        moments_out[k] = e[k];
        axes[k] = wt_v3(v[k], v[3 + k], v[6 + k]);
    }
    if (wt_v3_dot(wt_v3_cross(axes[0], axes[1]), axes[2]) < 0) axes[2] = wt_v3_scale(axes[2], -1.0);
    return WT_OK;
}

size_t wt__body_elements(const wt_body *b, const wt_surface_element **els)
{
    *els = b->els;
    return b->n_els;
}

size_t wt__body_face_count(const wt_body *b) { return b->n_faces; }

const char *wt__body_face_name(const wt_body *b, int face)
{
    if (face < 0 || (size_t)face >= b->n_faces) return NULL;
    switch (b->spec.shape) {
    case WT_SHAPE_SPHERE:
        return face_names_sphere[face];
    case WT_SHAPE_CYLINDER:
        return face_names_cyl[face];
    case WT_SHAPE_CUT_CYLINDER:
        return face_names_cut[face];
    case WT_SHAPE_DISC:
        return face_names_disc[face];
    default:
        return "triangle";
    }
}

double wt__body_face_area(const wt_body *b, int face)
{
    if (face < 0 || (size_t)face >= b->n_faces) return NAN;
    return b->face_area[face];
}

void wt__body_face_elements(const wt_body *b, int face, size_t *first, size_t *count)
{
    if (face < 0 || (size_t)face >= b->n_faces) {
        *first = *count = 0;
        return;
    }
    *first = b->face_first[face];
    *count = b->face_n[face];
}

size_t wt__body_key_points(const wt_body *b, const wt_vec3 **pts)
{
    *pts = b->keys;
    return b->n_keys;
}

const char *wt__body_key_point_name(const wt_body *b, size_t i) { return i < b->n_keys ? b->key_names[i] : NULL; }

/* ---- tessellation ----------------------------------------------------------------------- */

typedef struct tess {
    double (*v)[3];
    unsigned (*t)[3];
    size_t nv, nt, cap_v, cap_t;
    int oom;
} tess;

static unsigned tess_v(tess *ts, double x, double y, double z)
{
    if (ts->nv == ts->cap_v) {
        size_t cap = ts->cap_v ? 2 * ts->cap_v : 256;
        double (*v)[3] = realloc(ts->v, cap * sizeof *v);
        if (!v) {
            ts->oom = 1;
            return 0;
        }
        ts->v = v;
        ts->cap_v = cap;
    }
    ts->v[ts->nv][0] = x;
    ts->v[ts->nv][1] = y;
    ts->v[ts->nv][2] = z;
    return (unsigned)ts->nv++;
}

/* Adds triangle (i, j, k), ordered so that its normal points along hint; skips a triangle with
 * coincident vertices (the collapsed short side of a full wedge). */
static void tess_t(tess *ts, unsigned i, unsigned j, unsigned k, wt_vec3 hint)
{
    if (ts->oom) return;
    const double *a = ts->v[i], *b = ts->v[j], *c = ts->v[k];
    if (!memcmp(a, b, sizeof ts->v[0]) || !memcmp(b, c, sizeof ts->v[0]) || !memcmp(a, c, sizeof ts->v[0])) return;
    wt_vec3 n = wt_v3_cross(wt_v3(b[0] - a[0], b[1] - a[1], b[2] - a[2]), wt_v3(c[0] - a[0], c[1] - a[1], c[2] - a[2]));
    if (ts->nt == ts->cap_t) {
        size_t cap = ts->cap_t ? 2 * ts->cap_t : 256;
        unsigned (*t)[3] = realloc(ts->t, cap * sizeof *t);
        if (!t) {
            ts->oom = 1;
            return;
        }
        ts->t = t;
        ts->cap_t = cap;
    }
    int flip = wt_v3_dot(n, hint) < 0;
    ts->t[ts->nt][0] = i;
    ts->t[ts->nt][1] = flip ? k : j;
    ts->t[ts->nt][2] = flip ? j : k;
    ts->nt++;
}

wt_status wt__body_tessellate(const wt_body *b, int segments, wt_mesh **out)
{
    *out = NULL;
    if (segments < 8) return WT_EINVAL;
    if (b->spec.shape == WT_SHAPE_MESH) {
        *out = wt_mesh_copy(b->mesh);
        return *out ? WT_OK : WT_ENOMEM;
    }
    if (b->spec.shape == WT_SHAPE_DISC && b->thick == 0) return WT_EUNSUPPORTED;
    tess ts = {0};
    int n = segments;
    double a = b->a;
    if (b->spec.shape == WT_SHAPE_SPHERE) {
        int bands = n / 2;
        unsigned np = tess_v(&ts, a, 0, 0), sp = 0;
        for (int i = 1; i < bands; i++) {
            double th = M_PI * i / bands;
            for (int j = 0; j < n; j++) {
                double ph = 2.0 * M_PI * j / n;
                tess_v(&ts, a * cos(th), a * sin(th) * cos(ph), a * sin(th) * sin(ph));
            }
        }
        sp = tess_v(&ts, -a, 0, 0);
        for (int i = 0; i < bands; i++)
            for (int j = 0; j < n; j++) {
                int j1 = (j + 1) % n;
                unsigned q00 = i == 0 ? np : 1 + (unsigned)((i - 1) * n + j), q01 = i == 0 ? np : 1 + (unsigned)((i - 1) * n + j1);
                unsigned q10 = i == bands - 1 ? sp : 1 + (unsigned)(i * n + j), q11 = i == bands - 1 ? sp : 1 + (unsigned)(i * n + j1);
                if (ts.oom) break;
                const double *c0 = ts.v[q00], *c1 = ts.v[q11];
                wt_vec3 hint = wt_v3(c0[0] + c1[0], c0[1] + c1[1], c0[2] + c1[2]);
                if (i > 0) tess_t(&ts, q00, q01, q11, hint);
                if (i < bands - 1) tess_t(&ts, q00, q11, q10, hint);
            }
    } else {
        /* two end rings joined by the side; ends are flat fans around their centres */
        double x0 = b->spec.shape == WT_SHAPE_DISC ? -0.5 * b->thick : 0.0;
        double x1 = b->spec.shape == WT_SHAPE_DISC ? 0.5 * b->thick : b->lm, c = b->tanl;
        wt_vec3 n0 = wt_v3(-1, 0, 0), n1 = wt_v3(1, -c, 0);
        unsigned c0 = tess_v(&ts, x0, 0, 0), c1 = tess_v(&ts, x1, 0, 0);
        for (int j = 0; j < n; j++) {
            double ph = 2.0 * M_PI * j / n, r = rim_r(b, ph, NULL), y = r * cos(ph), z = r * sin(ph);
            tess_v(&ts, x0, y, z);
            /* on the cut plane; written from the short side so that a full wedge's ring meets
             * the base exactly at y = -a (cos π = -1 exactly) */
            tess_v(&ts, b->spec.shape == WT_SHAPE_CUT_CYLINDER ? b->ls + c * (y + a) : x1, y, z);
        }
        for (int j = 0; j < n && !ts.oom; j++) {
            int j1 = (j + 1) % n;
            unsigned b0 = 2 + 2 * (unsigned)j, t0 = b0 + 1, b1 = 2 + 2 * (unsigned)j1, t1 = b1 + 1;
            double ph = 2.0 * M_PI * (j + 0.5) / n;
            wt_vec3 radial = wt_v3(0, cos(ph), sin(ph));
            tess_t(&ts, c0, b0, b1, n0);
            tess_t(&ts, c1, t0, t1, n1);
            tess_t(&ts, b0, b1, t1, radial);
            tess_t(&ts, b0, t1, t0, radial);
        }
    }
    wt_status s = ts.oom ? WT_ENOMEM
                         : wt_mesh_create(ts.nv, (const double (*)[3])ts.v, ts.nt, (const unsigned (*)[3])ts.t, 1.0, out, NULL);
    free(ts.v);
    free(ts.t);
    return s;
}

wt_status wt_mesh_properties_of(const wt_mesh *m, wt_mesh_properties *out, wt_error *err)
{
    wt_body_spec spec = {.shape = WT_SHAPE_MESH, .mesh = m, .density = 1.0, .mass = NAN, .cut_angle = NAN,
                         .short_length = NAN, .surface_elements = 0};
    wt_body *b = NULL;
    wt_status s = wt__body_create(&spec, &b, err);
    if (s != WT_OK) return s;
    wt_vec3 g = wt__body_center_of_mass(b);
    out->volume = wt__body_volume(b);
    out->area = wt__body_surface_area(b);
    out->center_of_mass[0] = g.x;
    out->center_of_mass[1] = g.y;
    out->center_of_mass[2] = g.z;
    out->presented_diameter = wt__body_presented_diameter(b);
    wt__body_inertia(b, out->inertia_per_density);
    wt__body_free(b);
    return WT_OK;
}
