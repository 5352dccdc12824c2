/* val_body.c - projectile geometry against the seed and against independent integrations.
 *
 *   val_body --check      TAP checks (run by make test)
 *   val_body --doc DIR    writes DIR/body.md (tables) and DIR/img/body_sphere_moments.svg
 *
 * 1. Seed appendix D: the MathCAD worksheet for the inertia of the cut cylinder (a = 1, L = 4,
 *    λ = 30 deg, unit density) is re-run here step by step as printed; it reproduces the
 *    printed matrix, and with its three slips corrected it gives the closed form of body.c,
 *    which a Monte Carlo integration (fixed seed, batch-means standard error) and inscribed
 *    polyhedra (divergence theorem, Richardson extrapolation) confirm.
 * 2. Masses of the seed's projectiles (Tables 6-8, §2.2.3) with literature steel (7850 kg/m3)
 *    and with the seed's 8.0 g/cc.
 * 3. Sphere surface elements: the moments ∫cos^k θ dS (k = 1, 2, 3) of the sphere-consistent
 *    area law over the front hemisphere, along the axis and along other directions, as the
 *    element count grows.
 */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "body.h"
#include "check.h"
#include <wt/units.h>
#include "vdoc.h"

#define DEG (M_PI / 180.0)

/* matrix as the seed lays it out: diagonal moments, +products off the diagonal */
typedef struct worksheet {
    double V, G[3];
    double Ixx, Iyy, Izz, Ixy; /* Ixy = +∫(x - Gx)(y - Gy) dm */
} worksheet;

/* The seed's shift function I(G, V, B, A, IA, n): moves a moment of inertia of the volume V
 * (centroid G) known about A to B. Diagonal n = 0, 1, 2; product xy n = 3. */
static double seed_shift(const double Gc[3], double V, const double B[3], const double A[3], double IA, int n)
{
    double gb[3], ga[3];
    for (int k = 0; k < 3; k++) {
        gb[k] = B[k] - Gc[k];
        ga[k] = A[k] - Gc[k];
    }
    if (n < 3) {
        double f1 = gb[0] * gb[0] + gb[1] * gb[1] + gb[2] * gb[2] - gb[n] * gb[n];
        double f2 = ga[0] * ga[0] + ga[1] * ga[1] + ga[2] * ga[2] - ga[n] * ga[n];
        return IA + (f1 - f2) * V;
    }
    return IA + (gb[0] * gb[1] - ga[0] * ga[1]) * V;
}

/* Appendix D step by step: the cut cylinder is V1, the uncut cylinder of length L_p2 (the short
 * side), plus V2, the wedge of height L_p = 2 a tan λ on top of it (base centre A). corrected = 0
 * uses the worksheet's formulas as printed; 1 fixes its slips:
 *   (a) I_zz of V1 about G1 is set to its I_xx (should be its I_yy: V1 is a cylinder about x);
 *   (b) I_xx of V2 about A is π a^4 L_p / 2, the value for a whole cylinder of length L_p (the
 *       wedge is half of it: π a^4 L_p / 4);
 *   (c) I_yy = I_zz of V2 about A is π a^2 L_p/8 (L_p^2/3 + a^2), half a cylinder's, while the
 *       wedge's mass sits toward its tall side: ∫x'^2 dV = 7/12 π a^5 tan^3 λ, ∫z^2 dV =
 *       π a^5 tan λ / 4. */
static worksheet seed_worksheet(double a, double L, double lam, int corrected)
{
    double c = tan(lam), Lp = 2 * a * c, Lp2 = L - Lp, a2 = a * a, a4 = a2 * a2;
    double V = M_PI * a2 * (Lp2 + Lp / 2), V2 = M_PI * a2 * Lp / 2, V1 = V - V2;
    double A[3] = {Lp2, 0, 0}, G1[3] = {Lp2 / 2, 0, 0}, G2[3] = {Lp2 + 5 * c * a / 8, a / 4, 0}, G[3];
    for (int k = 0; k < 3; k++) G[k] = (V1 * G1[k] + V2 * G2[k]) / V;
    double Ixx1 = M_PI * a4 * Lp2 / 2, Iyy1 = M_PI * a2 * Lp2 / 4 * (Lp2 * Lp2 / 3 + a2);
    double Izz1 = corrected ? Iyy1 : Ixx1;
    double Ixx2 = corrected ? M_PI * a4 * Lp / 4 : M_PI * a4 * Lp / 2;
    double Iyy2 = corrected ? 7.0 / 12.0 * M_PI * a4 * a * c * c * c + M_PI * a4 * a * c / 4 : M_PI * a2 * Lp / 8 * (Lp * Lp / 3 + a2);
    double Ixy2 = c * c * M_PI * a4 * a / 4; /* IAxy: right in the worksheet */
    worksheet w;
    w.V = V;
    memcpy(w.G, G, sizeof G);
    w.Ixx = seed_shift(G1, V1, G, G1, Ixx1, 0) + seed_shift(G2, V2, G, A, Ixx2, 0);
    w.Iyy = seed_shift(G1, V1, G, G1, Iyy1, 1) + seed_shift(G2, V2, G, A, Iyy2, 1);
    w.Izz = seed_shift(G1, V1, G, G1, Izz1, 2) + seed_shift(G2, V2, G, A, Iyy2, 2);
    w.Ixy = seed_shift(G1, V1, G, G1, 0, 3) + seed_shift(G2, V2, G, A, Ixy2, 3);
    return w;
}

/* Monte Carlo over the bounding box [0, L] x [-a, a]^2 (fixed seed), batch means for the
 * standard error. Returns the estimate and its standard error, seed layout. */
static void monte_carlo(double a, double L, double lam, long n, worksheet *est, worksheet *se)
{
    enum { BATCHES = 20 };
    double c = tan(lam), lm = L - a * c, box = L * 4 * a * a;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 20040603);
    worksheet bw[BATCHES];
    long per = n / BATCHES;
    double tot[10] = {0};
    for (int bt = 0; bt < BATCHES; bt++) {
        double s[10] = {0}; /* 1, x, y, z, xx, yy, zz, xy */
        for (long i = 0; i < per; i++) {
            double x = L * gsl_rng_uniform(r), y = a * (2 * gsl_rng_uniform(r) - 1), z = a * (2 * gsl_rng_uniform(r) - 1);
            if (y * y + z * z > a * a || x > lm + c * y) continue;
            double v[8] = {1, x, y, z, x * x, y * y, z * z, x * y};
            for (int k = 0; k < 8; k++) s[k] += v[k];
        }
        for (int k = 0; k < 8; k++) {
            tot[k] += s[k];
            s[k] *= box / per;
        }
        worksheet *w = &bw[bt];
        w->V = s[0];
        for (int k = 0; k < 3; k++) w->G[k] = s[1 + k] / s[0];
        w->Ixx = s[5] + s[6] - s[0] * (w->G[1] * w->G[1] + w->G[2] * w->G[2]);
        w->Iyy = s[4] + s[6] - s[0] * (w->G[0] * w->G[0] + w->G[2] * w->G[2]);
        w->Izz = s[4] + s[5] - s[0] * (w->G[0] * w->G[0] + w->G[1] * w->G[1]);
        w->Ixy = s[7] - s[0] * w->G[0] * w->G[1];
    }
    gsl_rng_free(r);
    double *fe = (double *)est, *fs = (double *)se;
    size_t nf = sizeof(worksheet) / sizeof(double);
    for (size_t k = 0; k < nf; k++) {
        double m = 0, q = 0;
        for (int bt = 0; bt < BATCHES; bt++) m += ((double *)&bw[bt])[k] / BATCHES;
        for (int bt = 0; bt < BATCHES; bt++) q += pow(((double *)&bw[bt])[k] - m, 2);
        fe[k] = m;
        fs[k] = sqrt(q / (BATCHES - 1) / BATCHES);
    }
}

static worksheet from_body(const wt_body *b)
{
    worksheet w;
    double I[3][3];
    wt__body_inertia(b, I);
    wt_vec3 g = wt__body_center_of_mass(b);
    w.V = wt__body_volume(b);
    w.G[0] = g.x;
    w.G[1] = g.y;
    w.G[2] = g.z;
    w.Ixx = I[0][0];
    w.Iyy = I[1][1];
    w.Izz = I[2][2];
    w.Ixy = -I[0][1]; /* the Eq. (1-16) entry is -product */
    return w;
}

/* Polyhedron with n segments, moments by the divergence theorem. */
static worksheet polyhedron(const wt_body *b, int n)
{
    worksheet w;
    memset(&w, 0, sizeof w);
    wt_mesh *m = NULL;
    if (wt__body_tessellate(b, n, &m) != WT_OK) return w;
    double v, f[3], s[3][3];
    wt_mesh_volume_moments(m, NULL, &v, f, s);
    wt_mesh_free(m);
    w.V = v;
    for (int k = 0; k < 3; k++) w.G[k] = f[k] / v;
    w.Ixx = s[1][1] + s[2][2] - v * (w.G[1] * w.G[1] + w.G[2] * w.G[2]);
    w.Iyy = s[0][0] + s[2][2] - v * (w.G[0] * w.G[0] + w.G[2] * w.G[2]);
    w.Izz = s[0][0] + s[1][1] - v * (w.G[0] * w.G[0] + w.G[1] * w.G[1]);
    w.Ixy = s[0][1] - v * w.G[0] * w.G[1];
    return w;
}

static worksheet richardson(const worksheet *p1, const worksheet *p2)
{
    worksheet r;
    const double *a = (const double *)p1, *b = (const double *)p2;
    double *o = (double *)&r;
    for (size_t k = 0; k < sizeof r / sizeof(double); k++) o[k] = (4 * b[k] - a[k]) / 3;
    return r;
}

static wt_body *cut_body(double D, double L, double lam, double rho, long n_el)
{
    wt_body_spec s;
    memset(&s, 0, sizeof s);
    s.shape = WT_SHAPE_CUT_CYLINDER;
    s.diameter = D;
    s.length = L;
    s.cut_angle = lam;
    s.density = rho;
    s.mass = NAN;
    s.short_length = NAN;
    s.surface_elements = n_el;
    wt_body *b = NULL;
    wt_error e = {0};
    if (wt__body_create(&s, &b, &e) != WT_OK) fprintf(stderr, "val_body: %s\n", e.message);
    return b;
}

static wt_body *simple_body(wt_shape shape, double D, double L, double rho, long n_el)
{
    wt_body_spec s;
    memset(&s, 0, sizeof s);
    s.shape = shape;
    s.diameter = D;
    s.length = L;
    s.density = rho;
    s.mass = NAN;
    s.short_length = NAN;
    s.surface_elements = n_el;
    wt_body *b = NULL;
    wt__body_create(&s, &b, NULL);
    return b;
}

/* front-hemisphere moments along d: out[k] = ∫ max(n.d, 0)^(k+1) dS / S_r */
static void sphere_moments(const wt_body *b, wt_vec3 d, double out[3])
{
    const wt_surface_element *el;
    size_t n = wt__body_elements(b, &el);
    double r = 0.5 * wt__body_get_spec(b)->diameter;
    out[0] = out[1] = out[2] = 0;
    for (size_t i = 0; i < n; i++) {
        double c = wt_v3_dot(el[i].n, d);
        if (c > 0) {
            out[0] += el[i].area * c;
            out[1] += el[i].area * c * c;
            out[2] += el[i].area * c * c * c;
        }
    }
    for (int k = 0; k < 3; k++) out[k] /= M_PI * r * r;
}

#define N_COUNTS 8
static const long counts[N_COUNTS] = {100, 250, 500, 1000, 2000, 5000, 10000, 20000};

typedef struct sphere_row {
    size_t n;
    double axial[3], oblique[3], worst[3];
} sphere_row;

/* errors of the moments for each element count: along x, along (1,2,3)/√14, and the worst over
 * 64 directions drawn uniformly on the sphere (fixed seed) */
static void sphere_study(sphere_row rows[N_COUNTS])
{
    const double want[3] = {1, 2.0 / 3.0, 0.5};
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    wt_vec3 dirs[64];
    gsl_rng_set(r, 31);
    for (int i = 0; i < 64; i++) {
        double z = 2 * gsl_rng_uniform(r) - 1, ph = 2 * M_PI * gsl_rng_uniform(r), s = sqrt(1 - z * z);
        dirs[i] = wt_v3(z, s * cos(ph), s * sin(ph));
    }
    gsl_rng_free(r);
    for (int c = 0; c < N_COUNTS; c++) {
        wt_body *b = simple_body(WT_SHAPE_SPHERE, 0.25 * WT_INCH, 0, 7850, counts[c]);
        const wt_surface_element *el;
        rows[c].n = b ? wt__body_elements(b, &el) : 0;
        double m[3];
        if (!b) continue;
        sphere_moments(b, wt_v3(1, 0, 0), m);
        for (int k = 0; k < 3; k++) rows[c].axial[k] = fabs(m[k] / want[k] - 1);
        sphere_moments(b, wt_v3_unit(wt_v3(1, 2, 3)), m);
        for (int k = 0; k < 3; k++) rows[c].oblique[k] = fabs(m[k] / want[k] - 1);
        for (int k = 0; k < 3; k++) rows[c].worst[k] = 0;
        for (int i = 0; i < 64; i++) {
            sphere_moments(b, dirs[i], m);
            for (int k = 0; k < 3; k++) rows[c].worst[k] = fmax(rows[c].worst[k], fabs(m[k] / want[k] - 1));
        }
        wt__body_free(b);
    }
}

typedef struct mass_row {
    const char *name, *seed_text;
    wt_shape shape;
    double D, L, lam, seed_g;
} mass_row;

static const mass_row mass_rows[] = {
    {".30 wedge, 0.300 x 0.600 in, 45 deg (Tables 7-8)", "4.10 g", WT_SHAPE_CUT_CYLINDER, 0.300 * WT_INCH, 0.600 * WT_INCH,
     45 * DEG, 4.10},
    {"cylinder 0.25 x 0.50 in (Table 6)", "3.12 g", WT_SHAPE_CYLINDER, 0.25 * WT_INCH, 0.50 * WT_INCH, 0, 3.12},
    {"sphere 0.25 in (reference, Tables 2-5)", "1.04 g", WT_SHAPE_SPHERE, 0.25 * WT_INCH, 0, 0, 1.04},
    {"full wedge 7 mm, 45 deg (§2.2.3, 8.0 g/cc)", "1.07757 g", WT_SHAPE_CUT_CYLINDER, 7e-3, 7e-3, 45 * DEG, 1.07757},
    {"cut cylinder 7.4 x 16 mm, short 8 mm (§2.2.4)", "-", WT_SHAPE_CUT_CYLINDER, 7.4e-3, 16e-3, 0, NAN},
};
#define N_MASS (sizeof mass_rows / sizeof mass_rows[0])

static double row_mass(const mass_row *m, double rho)
{
    double lam = m->lam;
    if (m->shape == WT_SHAPE_CUT_CYLINDER && lam == 0) lam = atan((m->L - 8e-3) / m->D); /* short side 8 mm */
    wt_body *b = m->shape == WT_SHAPE_CUT_CYLINDER ? cut_body(m->D, m->L, lam, rho, 200) : simple_body(m->shape, m->D, m->L, rho, 200);
    double v = b ? wt__body_mass(b) : NAN;
    wt__body_free(b);
    return v;
}

static void write_doc(vdoc *d)
{
    /* 1. appendix D */
    worksheet seed_print = {10.753, {1.723, 0.042, 0}, 6.264, 13.48, 9.665, 0.77};
    worksheet ws = seed_worksheet(1, 4, 30 * DEG, 0), wc = seed_worksheet(1, 4, 30 * DEG, 1);
    wt_body *b = cut_body(2, 4, 30 * DEG, 1, 2000);
    worksheet wb = from_body(b), mc, mse;
    worksheet p1 = polyhedron(b, 512), p2 = polyhedron(b, 1024), pr = richardson(&p1, &p2);
    monte_carlo(1, 4, 30 * DEG, 4000000, &mc, &mse);
    vdoc_printf(d, "## Projectile geometry (body)\n\n");
    vdoc_printf(d, "### Cut-cylinder inertia: seed appendix D against independent integrations\n\n");
    vdoc_printf(d, "Cut cylinder of radius a = 1, long side L = 4, cut angle λ = 30° (short side L − 2a tan λ = %.4f), "
               "unit density; inertia about the centre of mass G along the body axes (x along the axis, y toward the long "
               "side). I_xy is the product +∫(x − G_x)(y − G_y) dm; the matrix of Eq. (1-16), which `body.inertia_kgm2` "
               "reports, holds −I_xy off the diagonal.\n\n",
            4 - 2 * tan(30 * DEG));
    vdoc_printf(d, "| quantity | seed printout | seed worksheet re-run as printed | worksheet with its slips corrected | "
               "body.c closed form | polyhedra 512/1024 (Richardson) | Monte Carlo 4e6 ± 1σ |\n");
    vdoc_printf(d, "|---|---|---|---|---|---|---|\n");
    const char *names[] = {"V", "G_x", "G_y", "G_z", "I_xx", "I_yy", "I_zz", "I_xy"};
    for (int k = 0; k < 8; k++) {
        double sp = ((double *)&seed_print)[k];
        if (k == 3) continue;
        vdoc_printf(d, "| %s | %.5g | %.6g | %.10g | %.10g | %.10g | %.5f ± %.5f |\n", names[k], sp, ((double *)&ws)[k],
                ((double *)&wc)[k], ((double *)&wb)[k], ((double *)&pr)[k], ((double *)&mc)[k], ((double *)&mse)[k]);
    }
    vdoc_printf(d, "\nThe worksheet splits the body into V1, the uncut cylinder of length L_p2 (the short side), and V2, the "
               "wedge of height L_p = 2a tan λ on top of it, and moves each piece's moments to G with a correct "
               "parallel-axis function. Its volume, centre of mass and product of inertia are right; three of its piece "
               "moments are not:\n\n"
               "1. I_zz of V1 about its centre is set equal to its I_xx (π a⁴ L_p2 / 2 = %.4f) instead of its I_yy "
               "(π a² L_p2 (a² + L_p2²/3) / 4 = %.4f): V1 is a cylinder about x, so I_zz = I_yy.\n"
               "2. I_xx of V2 about A (its base centre) is π a⁴ L_p / 2 = %.4f, the value for a whole cylinder of length "
               "L_p; the wedge is half of it: π a⁴ L_p / 4 = %.4f.\n"
               "3. I_yy = I_zz of V2 about A is π a² L_p (L_p²/3 + a²) / 8 = %.4f, half of that cylinder's, but the "
               "wedge's mass sits toward its tall side: ∫x′² dV + ∫z² dV = 7π a⁵ tan³λ / 12 + π a⁵ tan λ / 4 = %.4f.\n\n"
               "With these three corrected the worksheet equals the closed form to rounding; the seed's I_xx is %.1f %% high, "
               "I_yy %.1f %% low, I_zz %.1f %% low. Its printed matrix also carries +I_xy off the diagonal, where Eq. (1-16) "
               "(which its own equations of motion use) needs −I_xy = %.4f.\n\n",
            M_PI * (4 - 2 * tan(30 * DEG)) / 2, M_PI * (4 - 2 * tan(30 * DEG)) / 4 * (1 + pow(4 - 2 * tan(30 * DEG), 2) / 3),
            M_PI * 2 * tan(30 * DEG) / 2, M_PI * 2 * tan(30 * DEG) / 4,
            M_PI * 2 * tan(30 * DEG) / 8 * (pow(2 * tan(30 * DEG), 2) / 3 + 1),
            7.0 / 12.0 * M_PI * pow(tan(30 * DEG), 3) + M_PI * tan(30 * DEG) / 4, 100 * (seed_print.Ixx / wb.Ixx - 1),
            100 * (1 - seed_print.Iyy / wb.Iyy), 100 * (1 - seed_print.Izz / wb.Izz), -wb.Ixy);
    /* convergence of the polyhedra */
    vdoc_printf(d, "Inscribed polyhedra (the divergence theorem of `mesh.c` on `wt__body_tessellate`) converge to the closed "
               "form as 1/n²:\n\n| segments n | relative error of I_xx | I_yy | I_zz | I_xy |\n|---|---|---|---|---|\n");
    for (int n = 32; n <= 1024; n *= 2) {
        worksheet p = polyhedron(b, n);
        vdoc_printf(d, "| %d | %.2e | %.2e | %.2e | %.2e |\n", n, fabs(p.Ixx / wb.Ixx - 1), fabs(p.Iyy / wb.Iyy - 1),
                fabs(p.Izz / wb.Izz - 1), fabs(p.Ixy / wb.Ixy - 1));
    }
    vdoc_printf(d, "| Richardson 512/1024 | %.2e | %.2e | %.2e | %.2e |\n\n", fabs(pr.Ixx / wb.Ixx - 1), fabs(pr.Iyy / wb.Iyy - 1),
            fabs(pr.Izz / wb.Izz - 1), fabs(pr.Ixy / wb.Ixy - 1));
    vdoc_printf(d, "`tests/unit/test_body.c` also checks the closed form against nested adaptive quadrature (GSL CQUAD over y, "
               "Gauss-Legendre in z and x) to 1e-10 relative.\n\n");
    /* per-face areas */
    vdoc_printf(d, "Surface elements of this body at the default resolution (%d requested):\n\n| face (seed) | elements | sum of "
               "element areas | exact area |\n|---|---|---|---|\n",
            WT_BODY_DEFAULT_ELEMENTS);
    const char *seed_face[] = {"S3", "S4", "S1", "S2"};
    const wt_surface_element *el;
    wt__body_elements(b, &el);
    for (int fc = 0; fc < 4; fc++) {
        size_t f0, nf;
        wt__body_face_elements(b, fc, &f0, &nf);
        double s = 0;
        for (size_t i = f0; i < f0 + nf; i++) s += el[i].area;
        vdoc_printf(d, "| %s (%s) | %zu | %.15g | %.15g |\n", wt__body_face_name(b, fc), seed_face[fc], nf, s, wt__body_face_area(b, fc));
    }
    wt__body_free(b);
    /* 2. masses */
    vdoc_printf(d, "\n### Projectile masses\n\n| projectile | seed | steel 7850 kg/m³ | seed's 8.0 g/cc |\n|---|---|---|---|\n");
    for (size_t i = 0; i < N_MASS; i++)
        vdoc_printf(d, "| %s | %s | %.4f g | %.4f g |\n", mass_rows[i].name, mass_rows[i].seed_text, 1e3 * row_mass(&mass_rows[i], 7850),
                1e3 * row_mass(&mass_rows[i], 8000));
    vdoc_printf(d, "\nThe seed's 4.10 g wedge implies a density of %.0f kg/m³, its 3.12 g cylinder %.0f kg/m³ and its 1.04 g sphere "
               "%.0f kg/m³; its MathCAD sheets use 8.0 g/cc.\n\n",
            4.10e-3 / (row_mass(&mass_rows[0], 1)), 3.12e-3 / row_mass(&mass_rows[1], 1), 1.04e-3 / row_mass(&mass_rows[2], 1));
    /* 3. sphere moments */
    sphere_row rows[N_COUNTS];
    sphere_study(rows);
    vdoc_printf(d, "### Sphere surface elements and the sphere-consistent area law\n\n"
               "Over the front hemisphere of the reference sphere (n·d > 0), ∫cos θ dS = S_r, ∫cos²θ dS = ⅔ S_r and "
               "∫cos³θ dS = ½ S_r with S_r = π r². The elements (equal-angle bands, each band's cells alternating between "
               "its two Gauss latitudes) make these exact about the body x axis; about other directions the cut through "
               "the cells at the terminator limits them. Relative errors:\n\n"
               "| requested | elements | along x, k = 1, 2, 3 | along (1,2,3)/√14, k = 1 | k = 2 | k = 3 | worst of 64 "
               "directions, k = 1 | k = 2 | k = 3 |\n|---|---|---|---|---|---|---|---|---|\n");
    for (int c = 0; c < N_COUNTS; c++)
        vdoc_printf(d, "| %ld | %zu | %.1e, %.1e, %.1e | %.2e | %.2e | %.2e | %.2e | %.2e | %.2e |\n", counts[c], rows[c].n,
                rows[c].axial[0], rows[c].axial[1], rows[c].axial[2], rows[c].oblique[0], rows[c].oblique[1], rows[c].oblique[2],
                rows[c].worst[0], rows[c].worst[1], rows[c].worst[2]);
    double lx[N_COUNTS], ly[3][N_COUNTS];
    for (int c = 0; c < N_COUNTS; c++) {
        lx[c] = log10((double)rows[c].n);
        for (int k = 0; k < 3; k++) ly[k][c] = log10(fmax(rows[c].worst[k], 1e-16));
    }
    vplot_series ser[3] = {{lx, ly[0], N_COUNTS, 0, 1, "k = 1 (worst of 64 directions)"},
                           {lx, ly[1], N_COUNTS, 0, 3, "k = 2"},
                           {lx, ly[2], N_COUNTS, 0, 9, "k = 3"}};
    vdoc_plot(d, "body_sphere_moments.svg", "sphere elements: front-hemisphere moments of cos^k theta",
              "log10 surface elements", "log10 relative error", ser, 3);
}

static void run_checks(void)
{
    /* the seed's printout is reproduced by its own worksheet: the diagnosis of its slips holds */
    worksheet ws = seed_worksheet(1, 4, 30 * DEG, 0), wc = seed_worksheet(1, 4, 30 * DEG, 1);
    CHECK_ABS(ws.Ixx, 6.264, 1.5e-3, "appendix D re-run as printed: I_xx = 6.264 (the seed's)");
    CHECK_ABS(ws.Iyy, 13.48, 1.5e-2, "appendix D re-run as printed: I_yy = 13.48");
    CHECK_ABS(ws.Izz, 9.665, 1.5e-3, "appendix D re-run as printed: I_zz = 9.665");
    CHECK_ABS(ws.Ixy, 0.77, 1.5e-2, "appendix D re-run as printed: I_xy = 0.77");
    CHECK_ABS(ws.G[0], 1.723, 5e-4, "appendix D: G_x = 1.723");
    CHECK_ABS(ws.G[1], 0.042, 5e-4, "appendix D: G_y = 0.042");
    wt_body *b = cut_body(2, 4, 30 * DEG, 1, 2000);
    if (!b) {
        CHECK(0, "cut cylinder created");
        return;
    }
    worksheet wb = from_body(b);
    CHECK_REL(wc.Ixx, wb.Ixx, 1e-13, "corrected worksheet = closed form: I_xx %.10g", wb.Ixx);
    CHECK_REL(wc.Iyy, wb.Iyy, 1e-13, "corrected worksheet = closed form: I_yy %.10g", wb.Iyy);
    CHECK_REL(wc.Izz, wb.Izz, 1e-13, "corrected worksheet = closed form: I_zz %.10g", wb.Izz);
    CHECK_REL(wc.Ixy, wb.Ixy, 1e-13, "corrected worksheet = closed form: I_xy %.10g", wb.Ixy);
    CHECK(fabs(ws.Ixx / wb.Ixx - 1) > 0.1 && fabs(ws.Izz / wb.Izz - 1) > 0.2, "the seed's I_xx and I_zz are off by over 10 %%");
    worksheet mc, se;
    monte_carlo(1, 4, 30 * DEG, 4000000, &mc, &se);
    const char *nm[] = {"V", "G_x", "G_y", "G_z", "I_xx", "I_yy", "I_zz", "I_xy"};
    for (int k = 0; k < 8; k++) {
        if (k == 3) continue;
        double got = ((double *)&mc)[k], want = ((double *)&wb)[k], s = ((double *)&se)[k];
        CHECK(fabs(got - want) < 4 * s, "Monte Carlo 4e6 (seed 20040603): %s = %.5f ± %.5f, closed form %.5f (within 4σ)", nm[k],
              got, s, want);
    }
    worksheet p1 = polyhedron(b, 512), p2 = polyhedron(b, 1024), pr = richardson(&p1, &p2);
    CHECK_REL(pr.Izz, wb.Izz, 1e-8, "polyhedra, Richardson 512/1024: I_zz");
    CHECK_REL(pr.Ixy, wb.Ixy, 1e-8, "polyhedra, Richardson 512/1024: I_xy");
    CHECK(fabs(p2.Ixx / wb.Ixx - 1) < 0.3 * fabs(p1.Ixx / wb.Ixx - 1), "polyhedra converge (error falls ~4x per doubling)");
    wt__body_free(b);
    /* masses */
    CHECK_ABS(1e3 * row_mass(&mass_rows[0], 7850), 4.09, 0.005, ".30 wedge in 7850 kg/m3 steel: 4.09 g");
    CHECK_ABS(1e3 * row_mass(&mass_rows[0], 7850), 4.10, 0.02, ".30 wedge within 0.5 %% of the seed's 4.10 g");
    CHECK_ABS(1e3 * row_mass(&mass_rows[3], 8000), 1.07757, 5e-6, "full 7 mm wedge at 8.0 g/cc: the seed's 1.07757 g");
    CHECK_REL(1e3 * row_mass(&mass_rows[1], 7850), 3.12, 0.015, "Table 6 cylinder in 7850 steel within 1.5 %% of 3.12 g");
    CHECK_REL(1e3 * row_mass(&mass_rows[2], 7850), 1.04, 0.015, "0.25 in sphere in 7850 steel within 1.5 %% of 1.04 g");
    /* sphere moments */
    sphere_row rows[N_COUNTS];
    sphere_study(rows);
    for (int c = 0; c < N_COUNTS; c++)
        CHECK(rows[c].axial[0] < 1e-13 && rows[c].axial[1] < 1e-13 && rows[c].axial[2] < 1e-13,
              "sphere %zu elements: axial moments exact", rows[c].n);
    CHECK(rows[4].worst[2] < 1e-3 && rows[4].worst[1] < 1e-3, "sphere ~2000 elements: every direction within 1e-3 (%.1e, %.1e)",
          rows[4].worst[1], rows[4].worst[2]);
    CHECK(rows[N_COUNTS - 1].worst[0] < rows[2].worst[0] / 10, "sphere: worst-direction error falls 10x from 500 to 20000");
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    vdoc d;
    int rc = vdoc_open(&d, argc, argv, "body");
    if (rc) return rc;
    if (d.check) run_checks();
    if (d.md) write_doc(&d);
    return vdoc_close(&d);
}
