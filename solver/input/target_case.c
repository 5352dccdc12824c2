/* target_case.c - reads and validates the `target` section of a case into a wt_target_spec
 * (target_spec.h), writing the resolved SI form, and the CLI's inlining of voxel files.
 *
 * Three forms (schema/case.schema.json, README):
 *   {"layers": [...], "stack_direction": [1,0,0], "first_face": 0, "inclusions": [...]}
 *   {"model": "left_ventricle", <dimension overrides>, "materials": {...}}
 *   {"voxels": {"dimensions", "spacing", "origin", "materials", "data" (base64)}}
 * Inclusions (the seed's gelatin targets with water inclusions, section 3 and Table 8) are
 * checked for size, for lying inside the target and for not overlapping one another. The
 * overlap test of two convex inclusions alternates projections onto each (which converges to
 * a closest pair) and stops when the pair's separating plane is certified by the two support
 * functions, or when the pair is closer than a nanometre-scale tolerance.
 *
 * Left-ventricle defaults (human adult, end-diastole):
 *  - cavity diameter 48 mm: LV internal diameter at end-diastole, normal 4.2-5.8 cm in men and
 *    3.8-5.2 cm in women (Lang et al., ASE/EACVI chamber quantification, JASE 28:1-39, 2015);
 *    CMR mean maximal transverse dimension 50 mm (men) and 46 mm (women).
 *  - wall thickness 10 mm at the equator, free wall and septum alike: septal and posterior
 *    wall 0.6-1.0 cm in men (Lang 2015); CMR normal mean 10 mm, upper limit 12 mm (men).
 *  - apex thickness 8 mm: the apical wall is thinner than the mid-ventricular one (Kawel et al.,
 *    Circ Cardiovasc Imaging 5:500, 2012, MESA; Johnson et al., JCAT 33:334, 2009); the value
 *    is an assumption within that trend.
 *  - pericardium 1.5 mm: 1.2 +- 0.5 mm in diastole by MRI (Sechtem et al., AJR 1986), 1.7-1.8 mm
 *    by CT (Choi et al., J Korean Radiol Soc 1998), upper limit of normal 2 mm (Delille et al.,
 *    Eur Radiol 9:1183, 1999).
 *  - cavity length 85 mm (endocardial apex to the base plane) with the base plane at half the
 *    cavity's long semi-axis above the equator (truncation 0.5): cavity volume 115 mL, inside
 *    the normal end-diastolic range of men (Lang 2015); outer length / outer diameter of the
 *    myocardium 93 / 68 = 1.37, near the length-to-diameter ratio 1.40 of the HUNT study
 *    (Stoylen et al., Open Heart 3:e000465, 2016).
 *  - septum: a 120 deg azimuthal sector of the myocardium centred opposite the impact point,
 *    the two septal segments of each ring of the AHA 17-segment model (Cerqueira et al.,
 *    Circulation 105:539, 2002).
 * The shape, coaxial truncated ellipsoids of revolution, is the idealised ventricle of
 * cardiac-mechanics benchmarks (Land et al., Proc R Soc A 471:20150641, 2015). Seed context:
 * section 2.1 (a 3 mm cylinder at 300 ft/s and a 7 mm wedge at 250 ft/s were sized to stop in
 * the blood-filled cavity short of the septum) and section 2.3.4 (the imaged Stanford heart
 * the seed used instead; voxel grids take that role here).
 */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multimin.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "material_case.h"
#include "mesh_parse.h" /* wt_base64_decode, wt_base64_encode */
#include "target_case.h"
#include <wt/units.h>

const char *const wt__inclusion_shape_names[] = {"sphere", "cylinder", "ellipsoid", NULL};

#define LV_DEFAULT_CAVITY_DIAMETER 0.048
#define LV_DEFAULT_CAVITY_LENGTH 0.085
#define LV_DEFAULT_WALL 0.010
#define LV_DEFAULT_APEX 0.008
#define LV_DEFAULT_PERICARDIUM 0.0015
#define LV_DEFAULT_TRUNCATION 0.5
#define LV_DEFAULT_SEPTUM_ANGLE (120.0 * M_PI / 180.0)

/* ---- spec lifetime ----------------------------------------------------------------------- */

void wt__target_spec_default(wt_target_spec *t)
{
    memset(t, 0, sizeof *t);
    t->kind = WT_TARGET_LAYERS;
    t->n_layers = 1;
    t->layers[0].material = *wt_material_find("gelatin-20");
    t->layers[0].thickness = INFINITY;
    t->stack_direction[0] = 1;
}

static void voxel_free(wt_voxel_spec *v)
{
    if (!v) return;
    free(v->materials);
    free(v->values);
    free(v->data);
    free(v);
}

void wt__target_spec_clear(wt_target_spec *t)
{
    if (!t) return;
    voxel_free(t->voxels);
    t->voxels = NULL;
}

wt_status wt__target_spec_copy(wt_target_spec *dst, const wt_target_spec *src)
{
    *dst = *src;
    dst->voxels = NULL;
    if (!src->voxels) return WT_OK;
    const wt_voxel_spec *v = src->voxels;
    wt_voxel_spec *w = calloc(1, sizeof *w);
    if (!w) return WT_ENOMEM;
    *w = *v;
    size_t cells = v->dim[0] * v->dim[1] * v->dim[2];
    w->materials = malloc((v->n_materials ? v->n_materials : 1) * sizeof *w->materials);
    w->values = malloc(v->n_materials ? v->n_materials : 1);
    w->data = malloc(cells ? cells : 1);
    if (!w->materials || !w->values || !w->data) {
        voxel_free(w);
        return WT_ENOMEM;
    }
    memcpy(w->materials, v->materials, v->n_materials * sizeof *w->materials);
    memcpy(w->values, v->values, v->n_materials);
    memcpy(w->data, v->data, cells);
    dst->voxels = w;
    return WT_OK;
}

/* ---- small helpers ----------------------------------------------------------------------- */

static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void cross3(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* a unit vector as given when it is one to the digits of the resolved case (parse.h) */
static void unit3(double a[3])
{
    double n = sqrt(dot3(a, a));
    if (fabs(n - 1) > WT__UNIT_TOL)
        for (int i = 0; i < 3; i++) a[i] /= n;
}

/* Three quantities [x, y, z] given as the value v (not a member): the current path is v's. */
static wt_status vec3_value(wt_parser *p, json_t *v, wt_dim dim, double out[3])
{
    if (!json_is_array(v) || json_array_size(v) != 3)
        return wt__parser_fail(p, NULL, WT_EINVAL, "must be an array of three %ss",
                              dim == WT_DIM_NONE ? "number" : wt_dim_name(dim));
    for (size_t i = 0; i < 3; i++) {
        wt__parser_push_index(p, i);
        wt_status s = wt__parse_quantity_value(p, json_array_get(v, i), dim, 0, &out[i]);
        wt__parser_pop(p);
        if (s != WT_OK) return s;
    }
    return WT_OK;
}

static json_t *vec3_json(const double v[3]) { return json_pack("[fff]", v[0], v[1], v[2]); }

/* ---- inclusion geometry (parse-time checks) ---------------------------------------------- */

/* Support function h(u) = max over the inclusion of u.x. */
static double support(const wt_inclusion_spec *k, const double u[3])
{
    double l[3] = {dot3(k->axes[0], u), dot3(k->axes[1], u), dot3(k->axes[2], u)};
    double h = dot3(k->center, u);
    if (k->shape == WT_INCLUSION_CYLINDER) return h + k->semi[0] * hypot(l[0], l[1]) + k->semi[2] * fabs(l[2]);
    return h + sqrt(pow(k->semi[0] * l[0], 2) + pow(k->semi[1] * l[1], 2) + pow(k->semi[2] * l[2], 2));
}

typedef struct ell_root {
    double a2[3], y2[3];
} ell_root;

static double ell_f(double t, void *user)
{
    const ell_root *e = user;
    double f = -1;
    for (int i = 0; i < 3; i++) f += e->a2[i] * e->y2[i] / ((e->a2[i] + t) * (e->a2[i] + t));
    return f;
}

/* Closest point of the inclusion to q. */
static void project(const wt_inclusion_spec *k, const double q[3], double out[3])
{
    double d[3] = {q[0] - k->center[0], q[1] - k->center[1], q[2] - k->center[2]};
    double y[3] = {dot3(k->axes[0], d), dot3(k->axes[1], d), dot3(k->axes[2], d)}, x[3];
    if (k->shape == WT_INCLUSION_CYLINDER) {
        double r = hypot(y[0], y[1]), f = r > k->semi[0] ? k->semi[0] / r : 1.0;
        x[0] = y[0] * f;
        x[1] = y[1] * f;
        x[2] = fmax(-k->semi[2], fmin(k->semi[2], y[2]));
    } else {
        double e = 0;
        for (int i = 0; i < 3; i++) e += pow(y[i] / k->semi[i], 2);
        if (e <= 1) {
            memcpy(out, q, 3 * sizeof *out);
            return;
        }
        /* x_i = a_i^2 y_i / (a_i^2 + t), t > 0 the root of sum (a_i y_i / (a_i^2 + t))^2 = 1 */
        ell_root er;
        double amax = 0, ny = sqrt(dot3(y, y));
        for (int i = 0; i < 3; i++) {
            er.a2[i] = k->semi[i] * k->semi[i];
            er.y2[i] = y[i] * y[i];
            amax = fmax(amax, k->semi[i]);
        }
        gsl_function F = {ell_f, &er};
        double lo = 0, hi = amax * ny, t = 0.5 * hi;
        gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
        if (s && gsl_root_fsolver_set(s, &F, lo, hi) == GSL_SUCCESS) {
            for (int it = 0; it < 200; it++) {
                if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS) break;
                t = gsl_root_fsolver_root(s);
                lo = gsl_root_fsolver_x_lower(s);
                hi = gsl_root_fsolver_x_upper(s);
                if (gsl_root_test_interval(lo, hi, 0, 1e-15) == GSL_SUCCESS) break;
            }
        }
        gsl_root_fsolver_free(s);
        for (int i = 0; i < 3; i++) x[i] = er.a2[i] * y[i] / (er.a2[i] + t);
    }
    for (int j = 0; j < 3; j++)
        out[j] = k->center[j] + x[0] * k->axes[0][j] + x[1] * k->axes[1][j] + x[2] * k->axes[2][j];
}

static double bound_radius(const wt_inclusion_spec *k)
{
    if (k->shape == WT_INCLUSION_CYLINDER) return hypot(k->semi[0], k->semi[2]);
    return fmax(k->semi[0], fmax(k->semi[1], k->semi[2]));
}

/* g(u) = min over B of u.x - max over A of u.x for the direction v/|v| (> 0: a separating
 * plane of normal u exists; its largest value is the distance of the two sets). */
typedef struct sep_dir {
    const wt_inclusion_spec *A, *B;
    double n[3], e1[3], e2[3];
} sep_dir;

static double separation(const wt_inclusion_spec *A, const wt_inclusion_spec *B, const double v[3])
{
    double len = sqrt(dot3(v, v)), m[3] = {-v[0], -v[1], -v[2]};
    return (-support(B, m) - support(A, v)) / len;
}

static double neg_separation(const gsl_vector *x, void *user)
{
    const sep_dir *sd = user;
    double a = gsl_vector_get(x, 0), b = gsl_vector_get(x, 1), v[3];
    for (int i = 0; i < 3; i++) v[i] = sd->n[i] + a * sd->e1[i] + b * sd->e2[i];
    return -separation(sd->A, sd->B, v);
}

/* Largest separation found by a simplex search over directions near n (unit). */
static double refine_separation(const wt_inclusion_spec *A, const wt_inclusion_spec *B, const double n[3], double tol)
{
    sep_dir sd = {A, B, {n[0], n[1], n[2]}, {0}, {0}};
    int least = fabs(n[0]) <= fabs(n[1]) && fabs(n[0]) <= fabs(n[2]) ? 0 : fabs(n[1]) <= fabs(n[2]) ? 1 : 2;
    double e[3] = {0, 0, 0};
    e[least] = 1;
    cross3(n, e, sd.e1);
    unit3(sd.e1);
    cross3(n, sd.e1, sd.e2);
    gsl_multimin_function F = {neg_separation, 2, &sd};
    gsl_vector *x = gsl_vector_calloc(2), *step = gsl_vector_alloc(2);
    gsl_multimin_fminimizer *m = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, 2);
    double best = separation(A, B, n);
    if (x && step && m) {
        gsl_vector_set_all(step, 1e-3);
        gsl_multimin_fminimizer_set(m, &F, x, step);
        for (int it = 0; it < 2000 && best <= tol; it++) {
            if (gsl_multimin_fminimizer_iterate(m) != GSL_SUCCESS) break;
            best = fmax(best, -gsl_multimin_fminimizer_minimum(m));
            if (gsl_multimin_fminimizer_size(m) < 1e-14) break;
        }
    }
    gsl_multimin_fminimizer_free(m);
    gsl_vector_free(x);
    gsl_vector_free(step);
    return best;
}

/* Gauge of the inclusion minus one: < 0 inside, 0 on the surface (convex in x). */
static double gauge(const wt_inclusion_spec *k, const double x[3])
{
    double d[3] = {x[0] - k->center[0], x[1] - k->center[1], x[2] - k->center[2]};
    double y[3] = {dot3(k->axes[0], d) / k->semi[0], dot3(k->axes[1], d) / k->semi[1], dot3(k->axes[2], d) / k->semi[2]};
    if (k->shape == WT_INCLUSION_CYLINDER) return fmax(hypot(y[0], y[1]), fabs(y[2])) - 1;
    return sqrt(dot3(y, y)) - 1;
}

typedef struct pair {
    const wt_inclusion_spec *A, *B;
} pair;

static double max_gauge(const gsl_vector *x, void *user)
{
    const pair *pr = user;
    double v[3] = {gsl_vector_get(x, 0), gsl_vector_get(x, 1), gsl_vector_get(x, 2)};
    return fmax(gauge(pr->A, v), gauge(pr->B, v));
}

/* 1 when a simplex search from x0 finds a point inside both inclusions. */
static int find_common_point(const wt_inclusion_spec *A, const wt_inclusion_spec *B, const double x0[3], double scale)
{
    pair pr = {A, B};
    gsl_multimin_function F = {max_gauge, 3, &pr};
    gsl_vector *x = gsl_vector_alloc(3), *step = gsl_vector_alloc(3);
    gsl_multimin_fminimizer *m = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, 3);
    int found = 0;
    if (x && step && m) {
        for (int i = 0; i < 3; i++) gsl_vector_set(x, i, x0[i]);
        gsl_vector_set_all(step, 1e-3 * scale);
        gsl_multimin_fminimizer_set(m, &F, x, step);
        for (int it = 0; it < 5000 && !found; it++) {
            if (gsl_multimin_fminimizer_iterate(m) != GSL_SUCCESS) break;
            found = gsl_multimin_fminimizer_minimum(m) < 0;
            if (gsl_multimin_fminimizer_size(m) < 1e-15 * scale) break;
        }
    }
    gsl_multimin_fminimizer_free(m);
    gsl_vector_free(x);
    gsl_vector_free(step);
    return found;
}

/* 1 when the two inclusions share a point (or come within a tolerance of each other), else 0;
 * a "within a tolerance" after the iteration budget is the only uncertified answer. With a sphere,
 * the distance of its centre to the other inclusion decides exactly; otherwise alternating
 * projections (converging to a closest pair) run until a separating plane or a common point
 * certifies the answer; when they stall (a flat face against a curved one converges slowly),
 * simplex searches look for a point inside both and then for a separating plane. */
static int inclusions_overlap(const wt_inclusion_spec *A, const wt_inclusion_spec *B)
{
    double dc[3] = {B->center[0] - A->center[0], B->center[1] - A->center[1], B->center[2] - A->center[2]};
    double ra = bound_radius(A), rb = bound_radius(B);
    if (sqrt(dot3(dc, dc)) > ra + rb) return 0;
    double tol = 1e-9 * fmax(ra, rb);
    if (A->shape == WT_INCLUSION_SPHERE || B->shape == WT_INCLUSION_SPHERE) {
        const wt_inclusion_spec *S = A->shape == WT_INCLUSION_SPHERE ? A : B, *K = S == A ? B : A;
        double q[3];
        project(K, S->center, q);
        double d[3] = {q[0] - S->center[0], q[1] - S->center[1], q[2] - S->center[2]};
        return sqrt(dot3(d, d)) < S->semi[0] + tol;
    }
    double a[3], b[3], n[3] = {dc[0], dc[1], dc[2]};
    memcpy(a, A->center, sizeof a);
    for (int it = 0; it < 2000; it++) {
        project(B, a, b);
        project(A, b, a);
        for (int i = 0; i < 3; i++) n[i] = b[i] - a[i];
        double dist = sqrt(dot3(n, n));
        if (dist <= tol) return 1;
        if (separation(A, B, n) > tol) return 0;
    }
    double mid[3] = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
    if (find_common_point(A, B, mid, fmax(ra, rb))) return 1;
    unit3(n);
    return refine_separation(A, B, n, tol) > tol ? 0 : 1;
}

/* ---- layers and inclusions --------------------------------------------------------------- */

static wt_status parse_layers(wt_parser *p, json_t *arr, wt_target_spec *t, json_t *res_arr)
{
    size_t n = json_array_size(arr);
    for (size_t i = 0; i < n; i++) {
        static const char *const keys[] = {"material", "thickness", NULL};
        json_t *lay = json_array_get(arr, i);
        json_t *res = json_object();
        json_array_append_new(res_arr, res);
        wt__parser_push_index(p, i);
        wt_status s = wt__parse_check_keys(p, lay, keys);
        wt_layer_spec *L = &t->layers[i];
        if (s == WT_OK) s = wt__material_parse(p, lay, "material", NULL, &L->material, res);
        int last = i + 1 == n;
        if (s == WT_OK && !last && !json_object_get(lay, "thickness"))
            s = wt__parser_fail(p, "thickness", WT_EINVAL, "is required for all but the last layer");
        if (s == WT_OK)
            s = wt__parse_quantity(p, lay, "thickness", WT_DIM_LENGTH, WT_P_POSITIVE, INFINITY, &L->thickness, res);
        wt__parser_pop(p);
        if (s != WT_OK) return s;
    }
    t->n_layers = n;
    return WT_OK;
}

static wt_status parse_inclusion(wt_parser *p, json_t *obj, wt_inclusion_spec *k, json_t *res)
{
    static const char *const keys[] = {"shape", "material", "center", "radius", "diameter", "length", "axis",
                                       "semi_axes", "axes", NULL};
    static const double z_axis[3] = {0, 0, 1};
    wt_status s = wt__parse_check_keys(p, obj, keys);
    int shape = 0;
    if (s == WT_OK) s = wt__parse_enum(p, obj, "shape", wt__inclusion_shape_names, -1, &shape, res);
    if (s != WT_OK) return s;
    k->shape = (wt_inclusion_shape)shape;
    s = wt__material_parse(p, obj, "material", NULL, &k->material, res);
    if (s == WT_OK) s = wt__parse_vec3(p, obj, "center", WT_DIM_LENGTH, 0, NULL, k->center, res);
    if (s != WT_OK) return s;
    const char *only_ell[] = {"semi_axes", "axes", NULL}, *only_round[] = {"radius", "diameter", NULL};
    const char *const *foreign = k->shape == WT_INCLUSION_ELLIPSOID ? only_round : only_ell;
    for (const char *const *f = foreign; *f; f++)
        if (json_object_get(obj, *f))
            return wt__parser_fail(p, *f, WT_EINVAL, "a %s inclusion has no %s", wt__inclusion_shape_names[shape], *f);
    if (k->shape != WT_INCLUSION_CYLINDER) {
        if (json_object_get(obj, "length")) return wt__parser_fail(p, "length", WT_EINVAL, "only a cylinder has a length");
        if (json_object_get(obj, "axis")) return wt__parser_fail(p, "axis", WT_EINVAL, "only a cylinder has an axis");
    }

    if (k->shape == WT_INCLUSION_ELLIPSOID) {
        json_t *sa = json_object_get(obj, "semi_axes");
        if (!sa) return wt__parser_fail(p, "semi_axes", WT_EINVAL, "is required");
        wt__parser_push(p, "semi_axes");
        s = vec3_value(p, sa, WT_DIM_LENGTH, k->semi);
        for (int i = 0; s == WT_OK && i < 3; i++)
            if (!(k->semi[i] > 0)) {
                wt__parser_push_index(p, (size_t)i);
                s = wt__parser_fail(p, NULL, WT_ERANGE, "must be greater than zero");
                wt__parser_pop(p);
            }
        wt__parser_pop(p);
        if (s != WT_OK) return s;
        json_object_set_new(res, "semi_axes", vec3_json(k->semi));
        double u[3] = {1, 0, 0}, v[3] = {0, 1, 0};
        json_t *ax = json_object_get(obj, "axes");
        if (ax) {
            if (!json_is_array(ax) || json_array_size(ax) != 2)
                return wt__parser_fail(p, "axes", WT_EINVAL,
                                      "must be two perpendicular directions: of the first and the second semi-axis");
            wt__parser_push(p, "axes");
            double *uv[2] = {u, v};
            for (size_t i = 0; s == WT_OK && i < 2; i++) {
                wt__parser_push_index(p, i);
                s = vec3_value(p, json_array_get(ax, i), WT_DIM_NONE, uv[i]);
                if (s == WT_OK && !(sqrt(dot3(uv[i], uv[i])) > 0))
                    s = wt__parser_fail(p, NULL, WT_ERANGE, "must not be the zero vector");
                if (s == WT_OK) unit3(uv[i]);
                wt__parser_pop(p);
            }
            if (s == WT_OK && fabs(dot3(u, v)) > 1e-6) {
                wt__parser_push_index(p, 1);
                s = wt__parser_fail(p, NULL, WT_EINVAL, "must be perpendicular to axes/0 (they are %.4g deg apart)",
                                   acos(fmax(-1, fmin(1, dot3(u, v)))) * 180 / M_PI);
                wt__parser_pop(p);
            }
            wt__parser_pop(p);
            if (s != WT_OK) return s;
            double c = dot3(u, v); /* remove the rounding left of the user's perpendicular */
            if (fabs(c) > WT__UNIT_TOL) {
                for (int i = 0; i < 3; i++) v[i] -= c * u[i];
                unit3(v);
            }
        }
        memcpy(k->axes[0], u, sizeof u);
        memcpy(k->axes[1], v, sizeof v);
        cross3(u, v, k->axes[2]);
        json_object_set_new(res, "axes", json_pack("[oo]", vec3_json(u), vec3_json(v)));
        return WT_OK;
    }

    /* sphere, cylinder: radius or diameter */
    double r = NAN;
    if (json_object_get(obj, "radius") && json_object_get(obj, "diameter"))
        return wt__parser_fail(p, "diameter", WT_EINVAL, "give radius or diameter, not both");
    if (json_object_get(obj, "diameter")) {
        s = wt__parse_quantity(p, obj, "diameter", WT_DIM_LENGTH, WT_P_POSITIVE, NAN, &r, NULL);
        r *= 0.5;
    } else {
        s = wt__parse_quantity(p, obj, "radius", WT_DIM_LENGTH, WT_P_REQUIRED | WT_P_POSITIVE, NAN, &r, NULL);
    }
    if (s != WT_OK) return s;
    wt__res_real(res, "radius", r);
    k->semi[0] = k->semi[1] = k->semi[2] = r;
    memset(k->axes, 0, sizeof k->axes);
    k->axes[0][0] = k->axes[1][1] = k->axes[2][2] = 1;
    if (k->shape == WT_INCLUSION_SPHERE) return WT_OK;
    double len, w[3];
    s = wt__parse_quantity(p, obj, "length", WT_DIM_LENGTH, WT_P_REQUIRED | WT_P_POSITIVE, NAN, &len, res);
    if (s == WT_OK) s = wt__parse_vec3(p, obj, "axis", WT_DIM_NONE, WT_P_UNIT_VECTOR, z_axis, w, res);
    if (s != WT_OK) return s;
    k->semi[2] = 0.5 * len;
    /* local axes: the cylinder's along axes[2], the others any right-handed completion */
    int least = fabs(w[0]) <= fabs(w[1]) && fabs(w[0]) <= fabs(w[2]) ? 0 : fabs(w[1]) <= fabs(w[2]) ? 1 : 2;
    double e[3] = {0, 0, 0};
    e[least] = 1;
    memcpy(k->axes[2], w, sizeof w);
    cross3(w, e, k->axes[0]);
    unit3(k->axes[0]);
    cross3(w, k->axes[0], k->axes[1]);
    return WT_OK;
}

static wt_status parse_inclusions(wt_parser *p, json_t *arr, wt_target_spec *t, json_t *res_arr)
{
    size_t n = json_array_size(arr);
    wt__parser_push(p, "inclusions");
    double nrm[3] = {t->stack_direction[0], t->stack_direction[1], t->stack_direction[2]};
    double back = t->first_face;
    for (size_t i = 0; i < t->n_layers; i++) back += t->layers[i].thickness;
    wt_status s = WT_OK;
    for (size_t i = 0; s == WT_OK && i < n; i++) {
        json_t *res = json_object();
        json_array_append_new(res_arr, res);
        wt__parser_push_index(p, i);
        wt_inclusion_spec *k = &t->inclusions[i];
        s = parse_inclusion(p, json_array_get(arr, i), k, res);
        if (s == WT_OK) { /* inside the target: x >= 0 and within the stack along its direction */
            double ex[3] = {-1, 0, 0}, mn[3] = {-nrm[0], -nrm[1], -nrm[2]};
            double xmin = -support(k, ex), umin = -support(k, mn), umax = support(k, nrm);
            if (xmin < 0)
                s = wt__parser_fail(p, NULL, WT_ERANGE,
                                   "reaches x = %.6g mm, in front of the target's front face (x = 0)", xmin * 1e3);
            else if (umin < t->first_face)
                s = wt__parser_fail(p, NULL, WT_ERANGE,
                                   "reaches %.6g mm along stack_direction, in front of the first layer (%.6g mm)",
                                   umin * 1e3, t->first_face * 1e3);
            else if (isfinite(back) && umax > back)
                s = wt__parser_fail(p, NULL, WT_ERANGE,
                                   "reaches %.6g mm along stack_direction, past the back of the last layer (%.6g mm)",
                                   umax * 1e3, back * 1e3);
        }
        for (size_t j = 0; s == WT_OK && j < i; j++)
            if (inclusions_overlap(&t->inclusions[j], k))
                s = wt__parser_fail(p, NULL, WT_EINVAL, "overlaps inclusions/%zu (inclusions must be disjoint)", j);
        wt__parser_pop(p);
    }
    wt__parser_pop(p);
    if (s == WT_OK) t->n_inclusions = n;
    return s;
}

static wt_status parse_layered(wt_parser *p, json_t *sec, json_t *res, wt_target_spec *t)
{
    static const double x_axis[3] = {1, 0, 0};
    json_t *arr;
    wt_status s = wt__parse_array(p, sec, "layers", WT_P_REQUIRED, 1, WT_MAX_LAYERS, &arr);
    if (s != WT_OK) return s;
    json_t *res_arr = json_array();
    json_object_set_new(res, "layers", res_arr);
    wt__parser_push(p, "layers");
    s = parse_layers(p, arr, t, res_arr);
    wt__parser_pop(p);
    if (s == WT_OK)
        s = wt__parse_vec3(p, sec, "stack_direction", WT_DIM_NONE, WT_P_UNIT_VECTOR, x_axis, t->stack_direction, res);
    if (s == WT_OK && !(t->stack_direction[0] >= 0))
        s = wt__parser_fail(p, "stack_direction", WT_ERANGE,
                           "must not point out of the target (its x component must not be negative)");
    if (s == WT_OK) s = wt__parse_quantity(p, sec, "first_face", WT_DIM_LENGTH, 0, 0.0, &t->first_face, res);
    if (s != WT_OK) return s;
    t->kind = WT_TARGET_LAYERS;
    json_t *inc;
    s = wt__parse_array(p, sec, "inclusions", 0, 1, WT_MAX_INCLUSIONS, &inc);
    if (s != WT_OK || !inc) return s;
    json_t *res_inc = json_array();
    json_object_set_new(res, "inclusions", res_inc);
    return parse_inclusions(p, inc, t, res_inc);
}

/* ---- left ventricle ---------------------------------------------------------------------- */

static wt_status parse_lv(wt_parser *p, json_t *sec, json_t *res, wt_target_spec *t)
{
    wt_lv_spec *lv = &t->lv;
    wt_status s = WT_OK;
    static const char *const pairs[2][2] = {{"cavity_diameter", "outer_diameter"}, {"cavity_length", "outer_length"}};
    for (int i = 0; i < 2; i++)
        if (json_object_get(sec, pairs[i][0]) && json_object_get(sec, pairs[i][1]))
            return wt__parser_fail(p, pairs[i][1], WT_EINVAL, "give %s or %s, not both", pairs[i][0], pairs[i][1]);
    double outer_d = NAN, outer_l = NAN;
    s = wt__parse_quantity(p, sec, "wall_thickness", WT_DIM_LENGTH, WT_P_POSITIVE, LV_DEFAULT_WALL, &lv->wall_thickness, res);
    if (s == WT_OK)
        s = wt__parse_quantity(p, sec, "apex_thickness", WT_DIM_LENGTH, WT_P_POSITIVE, LV_DEFAULT_APEX, &lv->apex_thickness, res);
    if (s == WT_OK)
        s = wt__parse_quantity(p, sec, "pericardium_thickness", WT_DIM_LENGTH, WT_P_NONNEG, LV_DEFAULT_PERICARDIUM,
                              &lv->pericardium_thickness, res);
    if (s == WT_OK)
        s = wt__parse_quantity(p, sec, "truncation", WT_DIM_NONE, 0, LV_DEFAULT_TRUNCATION, &lv->truncation, res);
    if (s == WT_OK && !(lv->truncation >= 0 && lv->truncation < 1))
        s = wt__parser_fail(p, "truncation", WT_ERANGE,
                           "the base plane must cut the cavity between its equator and its top: 0 <= truncation < 1");
    if (s == WT_OK && json_object_get(sec, "outer_diameter"))
        s = wt__parse_quantity(p, sec, "outer_diameter", WT_DIM_LENGTH, WT_P_POSITIVE, NAN, &outer_d, NULL);
    if (s == WT_OK && json_object_get(sec, "outer_length"))
        s = wt__parse_quantity(p, sec, "outer_length", WT_DIM_LENGTH, WT_P_POSITIVE, NAN, &outer_l, NULL);
    if (s != WT_OK) return s;
    double walls = lv->wall_thickness + lv->pericardium_thickness;
    if (isfinite(outer_d)) {
        lv->cavity_diameter = outer_d - 2 * walls;
        if (!(lv->cavity_diameter > 0))
            return wt__parser_fail(p, "wall_thickness", WT_ERANGE,
                                  "the wall (%.4g mm) and pericardium (%.4g mm) are thicker than the spheroid: its outer "
                                  "radius is %.4g mm",
                                  lv->wall_thickness * 1e3, lv->pericardium_thickness * 1e3, 0.5 * outer_d * 1e3);
        wt__res_real(res, "cavity_diameter", lv->cavity_diameter);
    } else {
        s = wt__parse_quantity(p, sec, "cavity_diameter", WT_DIM_LENGTH, WT_P_POSITIVE, LV_DEFAULT_CAVITY_DIAMETER,
                              &lv->cavity_diameter, res);
    }
    if (s == WT_OK && isfinite(outer_l)) {
        /* outer length = cavity semi-axis (1 + truncation) + apex + pericardium */
        lv->cavity_length = outer_l - lv->apex_thickness - lv->pericardium_thickness;
        if (!(lv->cavity_length > 0))
            return wt__parser_fail(p, "apex_thickness", WT_ERANGE,
                                  "the apex (%.4g mm) and pericardium (%.4g mm) are thicker than the spheroid's outer "
                                  "length (%.4g mm)",
                                  lv->apex_thickness * 1e3, lv->pericardium_thickness * 1e3, outer_l * 1e3);
        wt__res_real(res, "cavity_length", lv->cavity_length);
    } else if (s == WT_OK) {
        s = wt__parse_quantity(p, sec, "cavity_length", WT_DIM_LENGTH, WT_P_POSITIVE, LV_DEFAULT_CAVITY_LENGTH,
                              &lv->cavity_length, res);
    }
    if (s == WT_OK)
        s = wt__parse_quantity(p, sec, "septum_angle", WT_DIM_ANGLE, 0, LV_DEFAULT_SEPTUM_ANGLE, &lv->septum_angle, res);
    if (s == WT_OK && !(lv->septum_angle > 0 && lv->septum_angle < 2 * M_PI))
        s = wt__parser_fail(p, "septum_angle", WT_ERANGE, "%.4g rad = %.4g deg is not between 0 and 360 deg (exclusive)",
                           lv->septum_angle, lv->septum_angle * 180.0 / M_PI);
    if (s == WT_OK) s = wt__parse_quantity(p, sec, "impact_height", WT_DIM_LENGTH, 0, 0.0, &lv->impact_height, res);
    if (s != WT_OK) return s;
    double cc = lv->cavity_length / (1 + lv->truncation);
    double c_out = cc + lv->apex_thickness + lv->pericardium_thickness, h = lv->truncation * cc;
    if (!(lv->impact_height > -c_out && lv->impact_height < h))
        return wt__parser_fail(p, "impact_height", WT_ERANGE,
                              "the impact point must lie on the outer surface between the apex (%.4g mm) and the base "
                              "plane (%.4g mm above the equator)",
                              -c_out * 1e3, h * 1e3);

    json_t *mats = NULL;
    s = wt__parse_object(p, sec, "materials", 0, &mats);
    if (s != WT_OK) return s;
    json_t *empty = NULL;
    if (!mats) mats = empty = json_object();
    static const char *const mkeys[] = {"pericardium", "myocardium", "cavity", "septum", NULL};
    json_t *rm = json_object();
    json_object_set_new(res, "materials", rm);
    wt__parser_push(p, "materials");
    s = wt__parse_check_keys(p, mats, mkeys);
    if (s == WT_OK) s = wt__material_parse(p, mats, "pericardium", "pericardium", &lv->pericardium, rm);
    if (s == WT_OK) s = wt__material_parse(p, mats, "myocardium", "myocardium", &lv->myocardium, rm);
    if (s == WT_OK) s = wt__material_parse(p, mats, "cavity", "blood", &lv->blood, rm);
    if (s == WT_OK && json_object_get(mats, "septum")) {
        s = wt__material_parse(p, mats, "septum", NULL, &lv->septum, rm);
    } else if (s == WT_OK) { /* the septum is myocardium unless told otherwise */
        lv->septum = lv->myocardium;
        json_object_set(rm, "septum", json_object_get(rm, "myocardium"));
    }
    wt__parser_pop(p);
    json_decref(empty);
    if (s == WT_OK) t->kind = WT_TARGET_LEFT_VENTRICLE;
    return s;
}

/* ---- voxels ------------------------------------------------------------------------------ */

static wt_status parse_voxels(wt_parser *p, json_t *vox, json_t *res, wt_target_spec *t)
{
    static const char *const keys[] = {"dimensions", "spacing", "origin", "materials", "data", "data_file", NULL};
    if (json_is_string(vox))
        return wt__parser_fail(p, NULL, WT_EUNSUPPORTED,
                              "a voxel header file is read only by the command-line tool (wt); give the header "
                              "object with the data inline (base64)");
    wt_status s = wt__parse_check_keys(p, vox, keys);
    if (s != WT_OK) return s;
    if (json_object_get(vox, "data_file"))
        return wt__parser_fail(p, "data_file", WT_EUNSUPPORTED,
                              "file references are read only by the command-line tool (wt); give the data inline "
                              "(base64)");
    wt_voxel_spec *v = calloc(1, sizeof *v);
    if (!v) return wt__parser_fail(p, NULL, WT_ENOMEM, "out of memory");
    t->voxels = v;

    json_t *dims;
    s = wt__parse_array(p, vox, "dimensions", WT_P_REQUIRED, 3, 3, &dims);
    if (s != WT_OK) return s;
    size_t cells = 1;
    wt__parser_push(p, "dimensions");
    for (size_t a = 0; s == WT_OK && a < 3; a++) {
        json_t *e = json_array_get(dims, a);
        wt__parser_push_index(p, a);
        if (!json_is_integer(e) || json_integer_value(e) < 1)
            s = wt__parser_fail(p, NULL, WT_EINVAL, "must be a positive integer");
        else if ((unsigned long long)json_integer_value(e) > WT_MAX_VOXELS / cells)
            s = wt__parser_fail(p, NULL, WT_ETOOBIG, "the grid would have more than %lu cells", WT_MAX_VOXELS);
        else {
            v->dim[a] = (size_t)json_integer_value(e);
            cells *= v->dim[a];
        }
        wt__parser_pop(p);
    }
    wt__parser_pop(p);
    if (s != WT_OK) return s;
    json_object_set_new(res, "dimensions", json_pack("[III]", (json_int_t)v->dim[0], (json_int_t)v->dim[1],
                                                     (json_int_t)v->dim[2]));
    s = wt__parse_vec3(p, vox, "spacing", WT_DIM_LENGTH, 0, NULL, v->spacing, res);
    for (size_t a = 0; s == WT_OK && a < 3; a++)
        if (!(v->spacing[a] > 0)) {
            wt__parser_push(p, "spacing");
            s = wt__parser_fail(p, NULL, WT_ERANGE, "must be greater than zero");
            wt__parser_pop(p);
        }
    if (s != WT_OK) return s;
    /* default origin: front face at x = 0, centred on the x axis */
    double o[3] = {0, -0.5 * (double)v->dim[1] * v->spacing[1], -0.5 * (double)v->dim[2] * v->spacing[2]};
    s = wt__parse_vec3(p, vox, "origin", WT_DIM_LENGTH, 0, o, v->origin, res);
    if (s != WT_OK) return s;

    json_t *mats;
    s = wt__parse_array(p, vox, "materials", WT_P_REQUIRED, 1, 256, &mats);
    if (s != WT_OK) return s;
    size_t nm = json_array_size(mats);
    v->materials = calloc(nm, sizeof *v->materials);
    v->values = calloc(nm, 1);
    if (!v->materials || !v->values) return wt__parser_fail(p, NULL, WT_ENOMEM, "out of memory");
    for (int i = 0; i < 256; i++) v->slot_of[i] = -2; /* -2: not in the table */
    json_t *rm = json_array();
    json_object_set_new(res, "materials", rm);
    wt__parser_push(p, "materials");
    int where[256];
    for (size_t i = 0; s == WT_OK && i < nm; i++) {
        static const char *const mk[] = {"value", "material", NULL};
        json_t *e = json_array_get(mats, i), *r = json_object();
        json_array_append_new(rm, r);
        wt__parser_push_index(p, i);
        long value = 0;
        s = wt__parse_check_keys(p, e, mk);
        if (s == WT_OK) s = wt__parse_int(p, e, "value", WT_P_REQUIRED, 0, 255, 0, &value, r);
        if (s == WT_OK && v->slot_of[value] != -2)
            s = wt__parser_fail(p, "value", WT_EINVAL, "value %ld is already mapped by materials/%d", value, where[value]);
        json_t *m = s == WT_OK ? json_object_get(e, "material") : NULL;
        if (s == WT_OK && json_is_string(m) && strcmp(json_string_value(m), "air") == 0) {
            v->slot_of[value] = -1;
            json_object_set_new(r, "material", json_string("air"));
        } else if (s == WT_OK) {
            s = wt__material_parse(p, e, "material", NULL, &v->materials[v->n_materials], r);
            if (s == WT_OK) {
                v->values[v->n_materials] = (uint8_t)value;
                v->slot_of[value] = (int16_t)v->n_materials++;
            }
        }
        if (s == WT_OK) where[value] = (int)i;
        wt__parser_pop(p);
    }
    wt__parser_pop(p);
    if (s != WT_OK) return s;
    if (v->slot_of[0] == -2) v->slot_of[0] = -1; /* value 0 is air unless mapped */

    json_t *data = json_object_get(vox, "data");
    if (!data) return wt__parser_fail(p, "data", WT_EINVAL, "is required (the cells as base64, x fastest, then y, z)");
    if (!json_is_string(data)) return wt__parser_fail(p, "data", WT_EINVAL, "must be a base64 string");
    size_t n = 0, bad = wt_base64_decode(json_string_value(data), json_string_length(data), &v->data, &n);
    if (bad) return wt__parser_fail(p, "data", WT_EPARSE, "is not valid base64 (at character %zu, counting from 1)", bad);
    if (n != cells)
        return wt__parser_fail(p, "data", WT_EINVAL, "decodes to %zu bytes; dimensions %zu x %zu x %zu need %zu", n,
                              v->dim[0], v->dim[1], v->dim[2], cells);
    for (size_t i = 0; i < cells; i++)
        if (v->slot_of[v->data[i]] == -2) {
            size_t ci = i % v->dim[0], cj = i / v->dim[0] % v->dim[1], ck = i / (v->dim[0] * v->dim[1]);
            return wt__parser_fail(p, "data", WT_EINVAL,
                                  "value %u (first at cell [%zu, %zu, %zu]) has no entry in materials (map it to a "
                                  "material or to \"air\")",
                                  (unsigned)v->data[i], ci, cj, ck);
        }
    for (int i = 0; i < 256; i++)
        if (v->slot_of[i] == -2) v->slot_of[i] = -1;
    char *enc = wt_base64_encode(v->data, cells);
    if (!enc) return wt__parser_fail(p, "data", WT_ENOMEM, "out of memory");
    json_object_set_new(res, "data", json_string(enc));
    free(enc);
    t->kind = WT_TARGET_VOXELS;
    return WT_OK;
}

/* ---- the section ------------------------------------------------------------------------- */

static const char *const lv_keys[] = {"cavity_diameter", "cavity_length", "outer_diameter", "outer_length",
                                      "wall_thickness", "apex_thickness", "pericardium_thickness", "truncation",
                                      "septum_angle", "impact_height", "materials", NULL};
static const char *const layer_keys[] = {"layers", "stack_direction", "first_face", "inclusions", NULL};

wt_status wt__target_spec_parse(wt_parser *p, json_t *sec, json_t *res, wt_target_spec *t)
{
    static const char *const keys[] = {"layers", "stack_direction", "first_face", "inclusions", "model", "voxels",
                                       "cavity_diameter", "cavity_length", "outer_diameter", "outer_length",
                                       "wall_thickness", "apex_thickness", "pericardium_thickness", "truncation",
                                       "septum_angle", "impact_height", "materials", NULL};
    static const char *const models[] = {"left_ventricle", NULL};
    wt__target_spec_clear(t);
    memset(t, 0, sizeof *t);
    json_t *scratch = NULL;
    if (!res) res = scratch = json_object();
    wt_status s = wt__parse_check_keys(p, sec, keys);
    int has_model = json_object_get(sec, "model") != NULL, has_vox = json_object_get(sec, "voxels") != NULL;
    if (s == WT_OK && has_model && has_vox)
        s = wt__parser_fail(p, "voxels", WT_EINVAL, "give a model or voxels, not both");
    /* fields of one form in another */
    for (const char *const *k = layer_keys; s == WT_OK && (has_model || has_vox) && *k; k++)
        if (json_object_get(sec, *k))
            s = wt__parser_fail(p, *k, WT_EINVAL, "belongs to a layered target, not to %s",
                               has_model ? "a model" : "a voxel grid");
    for (const char *const *k = lv_keys; s == WT_OK && !has_model && *k; k++)
        if (json_object_get(sec, *k))
            s = wt__parser_fail(p, *k, WT_EINVAL, "belongs to \"model\": \"left_ventricle\"");
    if (s == WT_OK && has_model) {
        int m = 0;
        s = wt__parse_enum(p, sec, "model", models, -1, &m, res);
        if (s == WT_OK) s = parse_lv(p, sec, res, t);
    } else if (s == WT_OK && has_vox) {
        json_t *r = json_object();
        json_object_set_new(res, "voxels", r);
        wt__parser_push(p, "voxels");
        s = parse_voxels(p, json_object_get(sec, "voxels"), r, t);
        wt__parser_pop(p);
    } else if (s == WT_OK) {
        if (!json_object_get(sec, "layers"))
            s = wt__parser_fail(p, "layers", WT_EINVAL, "is required (or give \"model\" or \"voxels\")");
        else
            s = parse_layered(p, sec, res, t);
    }
    json_decref(scratch);
    return s;
}

/* ---- the CLI's file references ----------------------------------------------------------- */

/* dir of base_path joined with rel (rel as is when absolute). New string or NULL. */
static char *join_path(const char *base_path, const char *rel)
{
    const char *slash = base_path ? strrchr(base_path, '/') : NULL;
    size_t dl = rel[0] == '/' || !slash ? 0 : (size_t)(slash - base_path) + 1;
    char *out = malloc(dl + strlen(rel) + 1);
    if (!out) return NULL;
    if (dl) memcpy(out, base_path, dl);
    strcpy(out + dl, rel);
    return out;
}

wt_status wt_target_inline_files(json_t *doc, const char *base_path, wt_read_file_fn read, wt_error *err)
{
    json_t *tg = json_is_object(doc) ? json_object_get(doc, "target") : NULL;
    json_t *vox = json_is_object(tg) ? json_object_get(tg, "voxels") : NULL;
    if (!vox) return WT_OK;
    char *header_path = NULL;
    wt_status s = WT_OK;
    if (json_is_string(vox)) { /* a header file: its data_file is relative to it */
        header_path = join_path(base_path, json_string_value(vox));
        if (!header_path) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
        char *buf = NULL;
        size_t len = 0;
        s = read(header_path, WT_CASE_MAX_BYTES, &buf, &len, err);
        if (s != WT_OK) {
            free(header_path);
            if (err && !err->path[0]) snprintf(err->path, sizeof err->path, "/target/voxels");
            return s;
        }
        json_error_t je;
        json_t *h = json_loadb(buf, len, JSON_REJECT_DUPLICATES, &je);
        free(buf);
        if (!json_is_object(h)) {
            json_decref(h);
            s = wt_error_set(err, WT_EPARSE, "/target/voxels", "%s is not a JSON object%s%s", header_path,
                             h ? "" : ": ", h ? "" : je.text);
            free(header_path);
            return s;
        }
        json_object_set_new(tg, "voxels", h);
        vox = h;
        base_path = header_path;
    }
    json_t *df = json_is_object(vox) ? json_object_get(vox, "data_file") : NULL;
    if (df && json_object_get(vox, "data"))
        s = wt_error_set(err, WT_EINVAL, "/target/voxels/data_file", "give data or data_file, not both");
    else if (df && !json_is_string(df))
        s = wt_error_set(err, WT_EINVAL, "/target/voxels/data_file", "must be a file name");
    if (s == WT_OK && df) {
        char *path = join_path(base_path, json_string_value(df)), *buf = NULL;
        size_t len = 0;
        if (!path) s = wt_error_set(err, WT_ENOMEM, "", "out of memory");
        if (s == WT_OK) s = read(path, WT_MAX_VOXELS, &buf, &len, err);
        if (s != WT_OK && err && !err->path[0]) snprintf(err->path, sizeof err->path, "/target/voxels/data_file");
        if (s == WT_OK) {
            char *enc = wt_base64_encode(buf, len);
            if (!enc) s = wt_error_set(err, WT_ENOMEM, "", "out of memory");
            else {
                json_object_set_new(vox, "data", json_string(enc));
                json_object_del(vox, "data_file");
                free(enc);
            }
        }
        free(buf);
        free(path);
    }
    free(header_path);
    return s;
}
