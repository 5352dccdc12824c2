/* waves_case.c - reads and validates the `waves` section of a case into a wt_waves_spec.
 *
 * The section is the explicit form of the seed's wave problems: the hollow cylinder of
 * appendices G, K and M (plane strain, plane stress Eq. C10-C11, pure shear Eq. D1-D7, the
 * finite axisymmetric cylinder of section 2.3.2), the acoustic disk of appendix J, the load
 * history f_p(t) as piecewise-linear points (appendix M Eq. 23b), the viscoelastic standard
 * linear solid (appendix K Eq. 33) and the two inhomogeneities of appendix M (annular segments,
 * section 3; E(theta) as a cosine series, Eq. 4). Every value is resolved to SI and written to
 * the resolved case; every error names its JSON pointer.
 */
#include "waves_case.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

const char *const wt__waves_model_names[] = {"plane_strain", "plane_stress", "pure_shear", "axisymmetric",
                                            "acoustic", NULL};
const char *const wt__waves_load_kind_names[] = {"pressure", "radial_velocity", "radial_displacement", "shear",
                                                "axial_velocity", "axial_displacement", "acceleration", NULL};
const char *const wt__waves_outer_names[] = {"free", "fixed", NULL};
const char *const wt__waves_wall_names[] = {"displaced_volume", "nose_radius", NULL};
const char *const wt__sls_method_names[] = {"exact", "damped_modes", "damped_modes_eq34", NULL};
const char *const wt__circ_method_names[] = {"finite_elements", "galerkin", NULL};

/* Which load kinds each model accepts (bit i: wt_waves_load_kind i). */
#define K(x) (1u << (x))
static const unsigned model_loads[WT_WAVES_MODEL_COUNT] = {
    [WT_WAVES_PLANE_STRAIN] = K(WT_LOAD_PRESSURE) | K(WT_LOAD_RADIAL_VELOCITY) | K(WT_LOAD_RADIAL_DISPLACEMENT),
    [WT_WAVES_PLANE_STRESS] = K(WT_LOAD_PRESSURE) | K(WT_LOAD_RADIAL_VELOCITY) | K(WT_LOAD_RADIAL_DISPLACEMENT),
    [WT_WAVES_PURE_SHEAR] = K(WT_LOAD_SHEAR) | K(WT_LOAD_AXIAL_VELOCITY) | K(WT_LOAD_AXIAL_DISPLACEMENT),
    [WT_WAVES_AXISYMMETRIC] = K(WT_LOAD_PRESSURE) | K(WT_LOAD_RADIAL_VELOCITY) | K(WT_LOAD_RADIAL_DISPLACEMENT) |
                              K(WT_LOAD_SHEAR) | K(WT_LOAD_AXIAL_VELOCITY) | K(WT_LOAD_AXIAL_DISPLACEMENT),
    [WT_WAVES_ACOUSTIC] = K(WT_LOAD_PRESSURE) | K(WT_LOAD_ACCELERATION),
};
#undef K

static wt_dim load_dim(wt_waves_load_kind k)
{
    switch (k) {
    case WT_LOAD_PRESSURE:
    case WT_LOAD_SHEAR: return WT_DIM_PRESSURE;
    case WT_LOAD_RADIAL_VELOCITY:
    case WT_LOAD_AXIAL_VELOCITY: return WT_DIM_VELOCITY;
    case WT_LOAD_RADIAL_DISPLACEMENT:
    case WT_LOAD_AXIAL_DISPLACEMENT: return WT_DIM_LENGTH;
    case WT_LOAD_ACCELERATION: return WT_DIM_ACCEL;
    default: return WT_DIM_NONE;
    }
}

static int is_plane(wt_waves_model m)
{
    return m == WT_WAVES_PLANE_STRAIN || m == WT_WAVES_PLANE_STRESS || m == WT_WAVES_PURE_SHEAR;
}

void wt__waves_spec_free(wt_waves_spec *s)
{
    if (!s) return;
    free(s->load.history.t);
    free(s->load.history.f);
    free(s->stations);
    free(s->segments);
    free(s->cos_terms);
    free(s);
}

double wt__waves_cd(const wt_waves_material *m)
{
    double nu = m->poisson;
    return sqrt(m->E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / m->density);
}

double wt__waves_cs(const wt_waves_material *m)
{
    return sqrt(m->E / (2 * (1 + m->poisson)) / m->density);
}

/* A new object stored under key in res (borrowed result), or NULL when res is NULL. */
static json_t *res_child(json_t *res, const char *key, json_t *child)
{
    if (!res) {
        json_decref(child);
        return NULL;
    }
    json_object_set_new(res, key, child);
    return child;
}

static wt_status nomem(wt_parser *p)
{
    return wt__parser_fail(p, NULL, WT_ENOMEM, "out of memory");
}

static wt_status parse_poisson(wt_parser *p, json_t *obj, double dflt, double *nu, json_t *res)
{
    wt_status s = wt__parse_quantity(p, obj, "poisson", WT_DIM_NONE, isnan(dflt) ? WT_P_REQUIRED : 0, dflt, nu, res);
    if (s != WT_OK) return s;
    if (!(*nu > -1.0 && *nu < 0.5)) return wt__parser_fail(p, "poisson", WT_ERANGE, "must be greater than -1 and less than 0.5");
    return WT_OK;
}

static wt_status parse_material(wt_parser *p, json_t *sec, wt_waves_material *m, json_t *res)
{
    static const char *const keys[] = {"E", "density", "poisson", "viscoelastic", NULL};
    static const char *const vkeys[] = {"tau_sigma", "tau_epsilon", "method", NULL};
    json_t *obj, *r;
    wt_status s = wt__parse_enter(p, sec, "material", WT_P_REQUIRED, keys, res, &obj, &r);
    if (s != WT_OK) return s;
    s = wt__parse_quantity(p, obj, "E", WT_DIM_PRESSURE, WT_P_REQUIRED | WT_P_POSITIVE, NAN, &m->E, r);
    if (s == WT_OK)
        s = wt__parse_quantity(p, obj, "density", WT_DIM_DENSITY, WT_P_REQUIRED | WT_P_POSITIVE, NAN, &m->density, r);
    if (s == WT_OK) s = parse_poisson(p, obj, NAN, &m->poisson, r);
    json_t *ve = NULL, *rv;
    if (s == WT_OK && json_object_get(obj, "viscoelastic") &&
        (s = wt__parse_enter(p, obj, "viscoelastic", 0, vkeys, r, &ve, &rv)) == WT_OK) {
        s = wt__parse_quantity(p, ve, "tau_sigma", WT_DIM_TIME, WT_P_REQUIRED | WT_P_POSITIVE, NAN, &m->tau_sigma, rv);
        if (s == WT_OK)
            s = wt__parse_quantity(p, ve, "tau_epsilon", WT_DIM_TIME, WT_P_REQUIRED | WT_P_POSITIVE, NAN,
                                  &m->tau_epsilon, rv);
        if (s == WT_OK && !(m->tau_sigma > m->tau_epsilon))
            s = wt__parser_fail(p, "tau_sigma", WT_ERANGE,
                               "must be greater than tau_epsilon (a solid that stiffens with frequency, Eq. 33)");
        int meth = WT_SLS_EXACT;
        if (s == WT_OK) s = wt__parse_enum(p, ve, "method", wt__sls_method_names, WT_SLS_EXACT, &meth, rv);
        m->sls_method = (wt_sls_method)meth;
        m->viscoelastic = 1;
        wt__parser_pop(p);
    }
    wt__parser_pop(p);
    return s;
}

static wt_status parse_history(wt_parser *p, json_t *load, wt_waves_history *h, json_t *res)
{
    json_t *arr;
    wt_status s = wt__parse_array(p, load, "history", WT_P_REQUIRED, 1, WT_WAVES_MAX_HISTORY, &arr);
    if (s != WT_OK) return s;
    size_t n = json_array_size(arr);
    h->t = malloc(n * sizeof *h->t);
    h->f = malloc(n * sizeof *h->f);
    if (!h->t || !h->f) return nomem(p);
    h->n = n;
    json_t *r = res_child(res, "history", json_array());
    wt__parser_push(p, "history");
    for (size_t i = 0; i < n && s == WT_OK; i++) {
        json_t *pt = json_array_get(arr, i);
        wt__parser_push_index(p, i);
        if (!json_is_array(pt) || json_array_size(pt) != 2) {
            s = wt__parser_fail(p, NULL, WT_EINVAL, "must be a [time, factor] pair");
        } else {
            wt__parser_push_index(p, 0);
            s = wt__parse_quantity_value(p, json_array_get(pt, 0), WT_DIM_TIME, WT_P_NONNEG, &h->t[i]);
            if (s == WT_OK && i > 0 && h->t[i] < h->t[i - 1])
                s = wt__parser_fail(p, NULL, WT_ERANGE, "times must not decrease (%.6g s after %.6g s)", h->t[i],
                                   h->t[i - 1]);
            if (s == WT_OK && i > 1 && h->t[i] == h->t[i - 1] && h->t[i] == h->t[i - 2])
                s = wt__parser_fail(p, NULL, WT_ERANGE, "at most two points may share a time (a jump)");
            wt__parser_pop(p);
            if (s == WT_OK) {
                wt__parser_push_index(p, 1);
                s = wt__parse_quantity_value(p, json_array_get(pt, 1), WT_DIM_NONE, 0, &h->f[i]);
                wt__parser_pop(p);
            }
            if (s == WT_OK && r) json_array_append_new(r, json_pack("[ff]", h->t[i], h->f[i]));
        }
        wt__parser_pop(p);
    }
    wt__parser_pop(p);
    return s;
}

static wt_status parse_load(wt_parser *p, json_t *sec, wt_waves_spec *w, json_t *res)
{
    static const char *const keys[] = {"kind", "amplitude", "history", "release", "speed", NULL};
    json_t *obj, *r;
    wt_status s = wt__parse_enter(p, sec, "load", WT_P_REQUIRED, keys, res, &obj, &r);
    if (s != WT_OK) return s;
    int kind = 0;
    s = wt__parse_enum(p, obj, "kind", wt__waves_load_kind_names, -1, &kind, r);
    if (s == WT_OK && !(model_loads[w->model] & (1u << kind))) {
        char list[200] = "";
        for (int k = 0; k < WT_LOAD_KIND_COUNT; k++)
            if (model_loads[w->model] & (1u << k)) {
                if (list[0]) strncat(list, ", ", sizeof list - strlen(list) - 1);
                strncat(list, wt__waves_load_kind_names[k], sizeof list - strlen(list) - 1);
            }
        s = wt__parser_fail(p, "kind", WT_EINVAL, "the %s model takes a load of kind %s, not '%s'",
                           wt__waves_model_names[w->model], list, wt__waves_load_kind_names[kind]);
    }
    w->load.kind = (wt_waves_load_kind)kind;
    if (s == WT_OK)
        s = wt__parse_quantity(p, obj, "amplitude", load_dim(w->load.kind), WT_P_REQUIRED, NAN, &w->load.amplitude, r);
    if (s == WT_OK) s = parse_history(p, obj, &w->load.history, r);
    /* release: mixed conditions of appendix C (prescribed radial motion, then sigma_rr = 0) */
    w->load.release = NAN;
    if (s == WT_OK && json_object_get(obj, "release")) {
        if (w->model != WT_WAVES_PLANE_STRAIN || (w->load.kind != WT_LOAD_RADIAL_VELOCITY && w->load.kind != WT_LOAD_RADIAL_DISPLACEMENT))
            s = wt__parser_fail(p, "release", WT_EINVAL, "applies to a radial_velocity or radial_displacement load of the plane_strain model only");
        else
            s = wt__parse_quantity(p, obj, "release", WT_DIM_TIME, WT_P_POSITIVE, NAN, &w->load.release, r);
    }
    /* the moving (time-delayed) excitation of the finite cylinder, appendix L Eq. (11) */
    if (s == WT_OK && json_object_get(obj, "speed") && w->model != WT_WAVES_AXISYMMETRIC)
        s = wt__parser_fail(p, "speed", WT_EINVAL, "applies to the axisymmetric model only (a load moving along z)");
    if (s == WT_OK && w->model == WT_WAVES_AXISYMMETRIC)
        s = wt__parse_quantity(p, obj, "speed", WT_DIM_VELOCITY, WT_P_NONNEG, 0.0, &w->load.speed, r);
    wt__parser_pop(p);
    return s;
}

static wt_status parse_stations(wt_parser *p, json_t *sec, wt_waves_spec *w, json_t *res)
{
    static const char *const keys[] = {"r", "z", "theta", NULL};
    json_t *arr;
    wt_status s = wt__parse_array(p, sec, "stations", WT_P_REQUIRED, 1, WT_WAVES_MAX_STATIONS, &arr);
    if (s != WT_OK) return s;
    size_t n = json_array_size(arr);
    w->stations = calloc(n, sizeof *w->stations);
    if (!w->stations) return nomem(p);
    w->n_stations = n;
    json_t *r = res_child(res, "stations", json_array());
    int disk = w->model == WT_WAVES_ACOUSTIC;
    int finite = w->model == WT_WAVES_AXISYMMETRIC || disk;
    wt__parser_push(p, "stations");
    for (size_t i = 0; i < n && s == WT_OK; i++) {
        json_t *st = json_array_get(arr, i);
        wt_waves_station *o = &w->stations[i];
        json_t *rs = json_object();
        wt__parser_push_index(p, i);
        s = wt__parse_check_keys(p, st, keys);
        if (s == WT_OK) s = wt__parse_quantity(p, st, "r", WT_DIM_LENGTH, WT_P_REQUIRED | WT_P_NONNEG, NAN, &o->r, rs);
        double rlo = disk ? 0.0 : w->r_inner;
        if (s == WT_OK && !(o->r >= rlo * (1 - 1e-12) && o->r <= w->r_outer * (1 + 1e-12)))
            s = wt__parser_fail(p, "r", WT_ERANGE, "must lie in the body, %.6g m <= r <= %.6g m (got %.6g m)", rlo,
                               w->r_outer, o->r);
        if (s == WT_OK) o->r = fmin(fmax(o->r, rlo), w->r_outer);
        if (s == WT_OK) s = wt__parse_quantity(p, st, "z", WT_DIM_LENGTH, 0, 0.0, &o->z, rs);
        if (s == WT_OK && finite && !(o->z >= 0 && o->z <= w->length))
            s = wt__parser_fail(p, "z", WT_ERANGE, "must lie in the body, 0 <= z <= length = %.6g m (got %.6g m)",
                               w->length, o->z);
        if (s == WT_OK) s = wt__parse_quantity(p, st, "theta", WT_DIM_ANGLE, 0, 0.0, &o->theta, rs);
        if (s == WT_OK) {
            json_object_set_new(rs, "r", json_real(o->r));
            if (r) json_array_append(r, rs);
        }
        json_decref(rs);
        wt__parser_pop(p);
    }
    wt__parser_pop(p);
    return s;
}

static wt_status parse_modes(wt_parser *p, json_t *sec, wt_waves_spec *w, json_t *res)
{
    json_t *v = json_object_get(sec, "modes");
    w->modes[0] = w->modes[1] = 0;
    wt_status s = WT_OK;
    if (!v) {
        /* automatic */
    } else if (json_is_integer(v)) {
        json_int_t x = json_integer_value(v);
        if (x < 0 || x > WT_WAVES_MAX_MODES)
            return wt__parser_fail(p, "modes", WT_ERANGE, "must be between 0 and %d", WT_WAVES_MAX_MODES);
        w->modes[1] = (long)x;
    } else if (json_is_array(v) && json_array_size(v) == 2) {
        wt__parser_push(p, "modes");
        for (size_t i = 0; i < 2 && s == WT_OK; i++) {
            json_t *e = json_array_get(v, i);
            wt__parser_push_index(p, i);
            if (!json_is_integer(e))
                s = wt__parser_fail(p, NULL, WT_EINVAL, "must be an integer");
            else if (json_integer_value(e) < 0 || json_integer_value(e) > WT_WAVES_MAX_MODES)
                s = wt__parser_fail(p, NULL, WT_ERANGE, "must be between 0 and %d", WT_WAVES_MAX_MODES);
            else
                w->modes[i] = (long)json_integer_value(e);
            wt__parser_pop(p);
        }
        wt__parser_pop(p);
    } else {
        return wt__parser_fail(p, "modes", WT_EINVAL,
                              "must be [axial, radial] (two integers, 0 = automatic) or one integer (radial)");
    }
    if (s == WT_OK && res) json_object_set_new(res, "modes", json_pack("[II]", (json_int_t)w->modes[0], (json_int_t)w->modes[1]));
    return s;
}

static wt_status parse_segments(wt_parser *p, json_t *arr, wt_waves_spec *w, json_t *res)
{
    static const char *const keys[] = {"r_outer", "E", "density", "poisson", NULL};
    size_t n = json_array_size(arr);
    wt_status s = WT_OK;
    w->segments = calloc(n, sizeof *w->segments);
    if (!w->segments) return nomem(p);
    w->n_segments = n;
    json_t *r = res_child(res, "radial_segments", json_array());
    wt__parser_push(p, "radial_segments");
    double prev = w->r_inner;
    for (size_t i = 0; i < n && s == WT_OK; i++) {
        json_t *seg = json_array_get(arr, i);
        wt_waves_segment *g = &w->segments[i];
        g->mat = w->material;
        json_t *rs = json_object();
        wt__parser_push_index(p, i);
        s = wt__parse_check_keys(p, seg, keys);
        if (s == WT_OK)
            s = wt__parse_quantity(p, seg, "r_outer", WT_DIM_LENGTH, WT_P_REQUIRED | WT_P_POSITIVE, NAN, &g->r_outer, rs);
        if (s == WT_OK && !(g->r_outer > prev * (1 + 1e-12)))
            s = wt__parser_fail(p, "r_outer", WT_ERANGE, "must be greater than the previous radius %.6g m (got %.6g m)",
                               prev, g->r_outer);
        if (s == WT_OK && i + 1 < n && !(g->r_outer < w->r_outer * (1 - 1e-12)))
            s = wt__parser_fail(p, "r_outer", WT_ERANGE, "must be less than the cylinder's r_outer %.6g m", w->r_outer);
        if (s == WT_OK && i + 1 == n) {
            if (fabs(g->r_outer - w->r_outer) > 1e-9 * w->r_outer)
                s = wt__parser_fail(p, "r_outer", WT_ERANGE,
                                   "the last segment must end at the cylinder's r_outer %.9g m (got %.9g m)", w->r_outer,
                                   g->r_outer);
            else
                g->r_outer = w->r_outer;
        }
        if (s == WT_OK) s = wt__parse_quantity(p, seg, "E", WT_DIM_PRESSURE, WT_P_REQUIRED | WT_P_POSITIVE, NAN, &g->mat.E, rs);
        if (s == WT_OK)
            s = wt__parse_quantity(p, seg, "density", WT_DIM_DENSITY, WT_P_POSITIVE, w->material.density, &g->mat.density, rs);
        if (s == WT_OK) s = parse_poisson(p, seg, w->material.poisson, &g->mat.poisson, rs);
        if (s == WT_OK) {
            json_object_set_new(rs, "r_outer", json_real(g->r_outer));
            if (r) json_array_append(r, rs);
        }
        json_decref(rs);
        prev = g->r_outer;
        wt__parser_pop(p);
    }
    wt__parser_pop(p);
    return s;
}

static wt_status parse_cos(wt_parser *p, json_t *circ, wt_waves_spec *w, json_t *res)
{
    static const char *const keys[] = {"E_cos", "method", NULL};
    wt_status s = wt__parse_check_keys(p, circ, keys);
    json_t *arr = NULL;
    int method = WT_CIRC_FINITE_ELEMENTS;
    if (s == WT_OK) s = wt__parse_enum(p, circ, "method", wt__circ_method_names, WT_CIRC_FINITE_ELEMENTS, &method, res);
    w->circ_method = (wt_circ_method)method;
    if (s == WT_OK) s = wt__parse_array(p, circ, "E_cos", WT_P_REQUIRED, 1, WT_WAVES_MAX_COS_TERMS, &arr);
    if (s != WT_OK) return s;
    size_t n = json_array_size(arr);
    w->cos_terms = calloc(n, sizeof *w->cos_terms);
    if (!w->cos_terms) return nomem(p);
    w->n_cos = n;
    json_t *r = res_child(res, "E_cos", json_array());
    wt__parser_push(p, "E_cos");
    int nmax = 0;
    for (size_t i = 0; i < n && s == WT_OK; i++) {
        json_t *e = json_array_get(arr, i);
        wt__parser_push_index(p, i);
        if (!json_is_array(e) || json_array_size(e) != 2) {
            s = wt__parser_fail(p, NULL, WT_EINVAL, "must be an [n, c_n] pair");
        } else {
            json_t *jn = json_array_get(e, 0);
            wt__parser_push_index(p, 0);
            if (!json_is_integer(jn))
                s = wt__parser_fail(p, NULL, WT_EINVAL, "must be an integer (the circumferential wave number n)");
            else if (json_integer_value(jn) < 1 || json_integer_value(jn) > 64)
                s = wt__parser_fail(p, NULL, WT_ERANGE, "must be between 1 and 64");
            else
                w->cos_terms[i].n = (int)json_integer_value(jn);
            for (size_t j = 0; s == WT_OK && j < i; j++)
                if (w->cos_terms[j].n == w->cos_terms[i].n)
                    s = wt__parser_fail(p, NULL, WT_EINVAL, "n = %d appears twice", w->cos_terms[i].n);
            wt__parser_pop(p);
            if (s == WT_OK) {
                wt__parser_push_index(p, 1);
                s = wt__parse_quantity_value(p, json_array_get(e, 1), WT_DIM_NONE, 0, &w->cos_terms[i].c);
                wt__parser_pop(p);
            }
            if (s == WT_OK && w->cos_terms[i].n > nmax) nmax = w->cos_terms[i].n;
            if (s == WT_OK && r) json_array_append_new(r, json_pack("[if]", w->cos_terms[i].n, w->cos_terms[i].c));
        }
        wt__parser_pop(p);
    }
    if (s == WT_OK) {
        /* E(theta) > 0: sampled finely enough that the trigonometric polynomial of degree nmax
         * cannot dip below zero between samples unless it is already within 1e-3 of it. */
        int m = 64 * nmax + 256;
        double lo = INFINITY, at = 0;
        for (int k = 0; k < m; k++) {
            double th = 2 * M_PI * k / m, e = 1;
            for (size_t i = 0; i < n; i++) e += w->cos_terms[i].c * cos(w->cos_terms[i].n * th);
            if (e < lo) lo = e, at = th;
        }
        if (!(lo > 1e-3))
            s = wt__parser_fail(p, NULL, WT_ERANGE, "E(theta) = E (1 + sum c_n cos n theta) must stay positive (%.3g at %.1f deg)",
                               lo, at * 180 / M_PI);
    }
    wt__parser_pop(p);
    return s;
}

static wt_status parse_inhomogeneity(wt_parser *p, json_t *sec, wt_waves_spec *w, json_t *res)
{
    static const char *const keys[] = {"radial_segments", "circumferential", NULL};
    json_t *obj;
    wt_status s = wt__parse_object(p, sec, "inhomogeneity", 0, &obj);
    if (s != WT_OK || !obj) return s;
    json_t *r = res_child(res, "inhomogeneity", json_object());
    wt__parser_push(p, "inhomogeneity");
    s = wt__parse_check_keys(p, obj, keys);
    json_t *segs = NULL, *circ = NULL;
    if (s == WT_OK) s = wt__parse_array(p, obj, "radial_segments", 0, 1, WT_WAVES_MAX_SEGMENTS, &segs);
    if (s == WT_OK) s = wt__parse_object(p, obj, "circumferential", 0, &circ);
    if (s == WT_OK && !segs && !circ)
        s = wt__parser_fail(p, NULL, WT_EINVAL, "must hold either radial_segments or circumferential");
    if (s == WT_OK && segs && circ)
        s = wt__parser_fail(p, "circumferential", WT_EINVAL, "cannot be combined with radial_segments (pick one)");
    if (s == WT_OK && segs) {
        if (!is_plane(w->model))
            s = wt__parser_fail(p, "radial_segments", WT_EINVAL,
                               "is available for the plane_strain, plane_stress and pure_shear models, not %s",
                               wt__waves_model_names[w->model]);
        else {
            w->inhomogeneity = WT_INHOM_RADIAL;
            s = parse_segments(p, segs, w, r);
        }
    }
    if (s == WT_OK && circ) {
        if (w->model != WT_WAVES_PLANE_STRAIN)
            s = wt__parser_fail(p, "circumferential", WT_EINVAL, "is available for the plane_strain model only, not %s",
                               wt__waves_model_names[w->model]);
        else {
            w->inhomogeneity = WT_INHOM_CIRCUMFERENTIAL;
            json_t *rc = res_child(r, "circumferential", json_object());
            wt__parser_push(p, "circumferential");
            s = parse_cos(p, circ, w, rc);
            wt__parser_pop(p);
        }
    }
    wt__parser_pop(p);
    return s;
}

static wt_status parse_geometry(wt_parser *p, json_t *sec, wt_waves_spec *w, json_t *res)
{
    int finite = w->model == WT_WAVES_AXISYMMETRIC || w->model == WT_WAVES_ACOUSTIC;
    wt_status s = wt__parse_quantity(p, sec, "r_inner", WT_DIM_LENGTH, WT_P_REQUIRED | WT_P_POSITIVE, NAN, &w->r_inner, res);
    if (s == WT_OK) s = wt__parse_quantity(p, sec, "r_outer", WT_DIM_LENGTH, WT_P_REQUIRED | WT_P_POSITIVE, NAN, &w->r_outer, res);
    if (s == WT_OK && !(w->r_outer > w->r_inner))
        s = wt__parser_fail(p, "r_outer", WT_ERANGE, "must be greater than r_inner (%.6g m)", w->r_inner);
    w->length = w->footprint[0] = w->footprint[1] = NAN;
    if (s == WT_OK) {
        if (json_object_get(sec, "length") && !finite)
            s = wt__parser_fail(p, "length", WT_EINVAL, "applies to the axisymmetric and acoustic models only (the %s cylinder is infinite)",
                               wt__waves_model_names[w->model]);
        else
            s = wt__parse_quantity(p, sec, "length", WT_DIM_LENGTH, (finite ? WT_P_REQUIRED : 0) | WT_P_POSITIVE, NAN,
                                  &w->length, res);
    }
    if (s == WT_OK && json_object_get(sec, "footprint") && w->model != WT_WAVES_AXISYMMETRIC)
        s = wt__parser_fail(p, "footprint", WT_EINVAL, "applies to the axisymmetric model only");
    if (s == WT_OK && w->model == WT_WAVES_AXISYMMETRIC && w->from_trajectory && json_object_get(sec, "footprint"))
        s = wt__parser_fail(p, "footprint", WT_EINVAL, "is the tract when the source is the trajectory (leave it out)");
    if (s == WT_OK && w->model == WT_WAVES_AXISYMMETRIC && !w->from_trajectory) {
        json_t *fp;
        s = wt__parse_array(p, sec, "footprint", WT_P_REQUIRED, 2, 2, &fp);
        if (s == WT_OK) {
            wt__parser_push(p, "footprint");
            for (size_t i = 0; i < 2 && s == WT_OK; i++) {
                wt__parser_push_index(p, i);
                s = wt__parse_quantity_value(p, json_array_get(fp, i), WT_DIM_LENGTH, WT_P_NONNEG, &w->footprint[i]);
                if (s == WT_OK && w->footprint[i] > w->length)
                    s = wt__parser_fail(p, NULL, WT_ERANGE, "must lie within the cylinder, 0 <= z <= length = %.6g m", w->length);
                wt__parser_pop(p);
            }
            wt__parser_pop(p);
            if (s == WT_OK && !(w->footprint[1] > w->footprint[0]))
                s = wt__parser_fail(p, "footprint", WT_ERANGE, "must be [z_a, z_b] with z_a < z_b");
            if (s == WT_OK && res) json_object_set_new(res, "footprint", json_pack("[ff]", w->footprint[0], w->footprint[1]));
        }
    }
    return s;
}

wt_status wt__waves_spec_parse(wt_parser *p, json_t *section, json_t *res, wt_waves_spec **out)
{
    static const char *const keys[] = {"model", "r_inner", "r_outer", "length", "footprint", "outer", "material",
                                       "load", "stations", "duration", "samples", "modes", "tolerance",
                                       "pressure_threshold", "inhomogeneity", "viscosity", "rings", "ring_constraint",
                                       "source", "entry", "wall_motion", NULL};
    *out = NULL;
    wt_status s = wt__parse_check_keys(p, section, keys);
    if (s != WT_OK) return s;
    wt_waves_spec *w = calloc(1, sizeof *w);
    if (!w) return nomem(p);
    int model = 0, outer = 0;
    s = wt__parse_enum(p, section, "model", wt__waves_model_names, WT_WAVES_PLANE_STRAIN, &model, res);
    w->model = (wt_waves_model)model;
    /* the source of the wall motion (axisymmetric: the trajectory coupling of issue 6) */
    static const char *const sources[] = {"explicit", "trajectory", NULL};
    if (s == WT_OK && json_object_get(section, "source") && w->model != WT_WAVES_AXISYMMETRIC)
        s = wt__parser_fail(p, "source", WT_EINVAL, "applies to the axisymmetric model only");
    if (s == WT_OK && w->model == WT_WAVES_AXISYMMETRIC)
        s = wt__parse_enum(p, section, "source", sources, 0, &w->from_trajectory, res);
    if (s == WT_OK) s = parse_geometry(p, section, w, res);
    if (s == WT_OK && w->from_trajectory)
        s = wt__parse_quantity(p, section, "entry", WT_DIM_LENGTH, WT_P_NONNEG, 0.0, &w->entry, res);
    if (s == WT_OK && w->from_trajectory && !(w->entry < w->length))
        s = wt__parser_fail(p, "entry", WT_ERANGE, "must lie within the cylinder, 0 <= entry < length = %.6g m", w->length);
    if (s == WT_OK && !w->from_trajectory && json_object_get(section, "entry"))
        s = wt__parser_fail(p, "entry", WT_EINVAL, "applies when the source is the trajectory");
    int wall = WT_WALL_DISPLACED_VOLUME;
    if (s == WT_OK && w->from_trajectory)
        s = wt__parse_enum(p, section, "wall_motion", wt__waves_wall_names, WT_WALL_DISPLACED_VOLUME, &wall, res);
    if (s == WT_OK && !w->from_trajectory && json_object_get(section, "wall_motion"))
        s = wt__parser_fail(p, "wall_motion", WT_EINVAL, "applies when the source is the trajectory");
    w->wall_motion = (wt_waves_wall)wall;
    if (s == WT_OK) s = wt__parse_enum(p, section, "outer", wt__waves_outer_names, WT_OUTER_FREE, &outer, res);
    w->outer = (wt_waves_outer)outer;
    if (s == WT_OK) s = parse_material(p, section, &w->material, res);
    if (s == WT_OK && w->model == WT_WAVES_ACOUSTIC && w->material.viscoelastic) {
        wt__parser_push(p, "material");
        s = wt__parser_fail(p, "viscoelastic", WT_EINVAL, "the acoustic model is a fluid: its damping is `viscosity` (Eq. A12)");
        wt__parser_pop(p);
    }
    if (s == WT_OK && w->from_trajectory && json_object_get(section, "load"))
        s = wt__parser_fail(p, "load", WT_EINVAL, "comes from the projectile's nose and trajectory (leave it out)");
    if (s == WT_OK && !w->from_trajectory) s = parse_load(p, section, w, res);
    if (s == WT_OK) s = parse_stations(p, section, w, res);
    if (s == WT_OK)
        s = wt__parse_quantity(p, section, "duration", WT_DIM_TIME, WT_P_REQUIRED | WT_P_POSITIVE, NAN, &w->duration, res);
    if (s == WT_OK)
        s = wt__parse_int(p, section, "samples", 0, 2, WT_WAVES_MAX_SAMPLES, WT_WAVES_DEFAULT_SAMPLES, &w->samples, res);
    if (s == WT_OK) s = parse_modes(p, section, w, res);
    if (s == WT_OK)
        s = wt__parse_quantity(p, section, "tolerance", WT_DIM_NONE, WT_P_POSITIVE, WT_WAVES_DEFAULT_TOLERANCE,
                              &w->tolerance, res);
    if (s == WT_OK && !(w->tolerance < 0.5)) s = wt__parser_fail(p, "tolerance", WT_ERANGE, "must be less than 0.5");
    if (s == WT_OK)
        s = wt__parse_quantity(p, section, "pressure_threshold", WT_DIM_PRESSURE, WT_P_POSITIVE,
                              WT_WAVES_DEFAULT_THRESHOLD, &w->pressure_threshold, res);
    if (s == WT_OK) s = parse_inhomogeneity(p, section, w, res);
    /* viscosity: the damping of the acoustic model, Eq. (A12) */
    if (s == WT_OK && json_object_get(section, "viscosity") && w->model != WT_WAVES_ACOUSTIC)
        s = wt__parser_fail(p, "viscosity", WT_EINVAL, "applies to the acoustic model only");
    if (s == WT_OK && w->model == WT_WAVES_ACOUSTIC)
        s = wt__parse_quantity(p, section, "viscosity", WT_DIM_VISCOSITY, WT_P_NONNEG, 0.0, &w->viscosity, res);
    /* ring segments of the axisymmetric footprint (Eq. 2-20; influence method, moving load) */
    w->rings = 8;
    if (s == WT_OK && json_object_get(section, "rings") && w->model != WT_WAVES_AXISYMMETRIC)
        s = wt__parser_fail(p, "rings", WT_EINVAL, "applies to the axisymmetric model only");
    if (s == WT_OK && w->model == WT_WAVES_AXISYMMETRIC)
        s = wt__parse_int(p, section, "rings", 0, 1, 1000, 8, &w->rings, res);
    static const char *const constraints[] = {"average", "centre", NULL};
    if (s == WT_OK && json_object_get(section, "ring_constraint") && w->model != WT_WAVES_AXISYMMETRIC)
        s = wt__parser_fail(p, "ring_constraint", WT_EINVAL, "applies to the axisymmetric model only");
    if (s == WT_OK && w->model == WT_WAVES_AXISYMMETRIC)
        s = wt__parse_enum(p, section, "ring_constraint", constraints, 0, &w->ring_centre, res);
    if (s != WT_OK) {
        wt__waves_spec_free(w);
        return s;
    }
    *out = w;
    return WT_OK;
}
