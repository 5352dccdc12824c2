/* case.c - reading and validating a case document into a wt_case (see wt.h, case.h).
 *
 * The document is parsed with duplicate keys rejected and a size cap; each section is read
 * with the parse.h readers, which name the offending field by its JSON pointer and write the
 * value they settle on (SI, defaults filled) into the resolved document. Sections owned by
 * other modules are read by those modules' parsers.
 */
#include "case.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mesh_parse.h"
#include "material_case.h"
#include "parse.h"
#include "target_case.h"
#include "tract_case.h"
#include "traj6d.h"
#include "waves_case.h"


/* The small-depth reference of section 1.1.3: the BB (0.17 in steel sphere, taken at the
 * Table 1 steel density of 8.0 g/cc) starts to penetrate 20% gelatin at 175 ft/s. */
#define SEED_BB_VCR (175.0 * WT_FOOT)
#define SEED_BB_DENSITY 8000.0

static wt_status parse_projectile(wt_parser *p, json_t *sec, wt_case *c, json_t *res)
{
    static const char *const keys[] = {"shape", "diameter", "length", "cut_angle", "short_length", "edge_amplitude",
                                       "mesh", "mass", "density", "material", NULL};
    wt_status s = wt__parse_check_keys(p, sec, keys);
    int shape = 0;
    wt_body_spec *b = &c->projectile;
    if (s == WT_OK) s = wt__parse_enum(p, sec, "shape", wt__shape_names, WT_SHAPE_SPHERE, &shape, res);
    b->shape = (wt_shape)shape;
    int is_mesh = b->shape == WT_SHAPE_MESH; /* size from its vertices: no diameter or length */
    if (s == WT_OK && !is_mesh && json_object_get(sec, "mesh"))
        s = wt__parser_fail(p, "mesh", WT_EINVAL, "only a projectile of shape 'mesh' has a mesh");
    if (s == WT_OK && is_mesh && (json_object_get(sec, "diameter") || json_object_get(sec, "length")))
        s = wt__parser_fail(p, json_object_get(sec, "diameter") ? "diameter" : "length", WT_EINVAL,
                           "a mesh takes its size from its vertices");
    if (s == WT_OK && is_mesh) s = wt__mesh_parse(p, sec, "mesh", &c->projectile_mesh, res);
    if (s == WT_OK && !is_mesh)
        s = wt__parse_quantity(p, sec, "diameter", WT_DIM_LENGTH, WT_P_REQUIRED | WT_P_POSITIVE, NAN, &b->diameter, res);
    int needs_length = b->shape != WT_SHAPE_SPHERE && !is_mesh;
    if (s == WT_OK && !needs_length && !is_mesh && json_object_get(sec, "length"))
        s = wt__parser_fail(p, "length", WT_EINVAL, "a sphere has no length");
    /* a disc's length is its thickness; 0 is the L/D -> 0 lamina (body.h) */
    unsigned len_sign = b->shape == WT_SHAPE_DISC ? WT_P_NONNEG : WT_P_POSITIVE;
    if (s == WT_OK && !is_mesh)
        s = wt__parse_quantity(p, sec, "length", WT_DIM_LENGTH, (needs_length ? WT_P_REQUIRED : 0) | len_sign,
                              NAN, &b->length, needs_length ? res : NULL);
    int is_cut = b->shape == WT_SHAPE_CUT_CYLINDER;
    if (s == WT_OK && !is_cut && (json_object_get(sec, "cut_angle") || json_object_get(sec, "short_length")))
        s = wt__parser_fail(p, json_object_get(sec, "cut_angle") ? "cut_angle" : "short_length", WT_EINVAL,
                           "only a cut_cylinder has a cut");
    if (s == WT_OK && is_cut && json_object_get(sec, "short_length")) {
        /* the short side instead of the angle: resolved to the cut angle */
        if (json_object_get(sec, "cut_angle"))
            s = wt__parser_fail(p, "short_length", WT_EINVAL, "give cut_angle or short_length, not both");
        if (s == WT_OK)
            s = wt__parse_quantity(p, sec, "short_length", WT_DIM_LENGTH, WT_P_NONNEG, NAN, &b->short_length, NULL);
        if (s == WT_OK && !(b->short_length < b->length))
            s = wt__parser_fail(p, "short_length", WT_ERANGE, "must be shorter than the length (the long side)");
        b->cut_angle = atan((b->length - b->short_length) / b->diameter);
        if (s == WT_OK) wt__res_quantity(res, "cut_angle", WT_DIM_ANGLE, b->cut_angle);
    } else if (s == WT_OK && is_cut) {
        s = wt__parse_quantity(p, sec, "cut_angle", WT_DIM_ANGLE, WT_P_REQUIRED | WT_P_POSITIVE, NAN, &b->cut_angle, res);
        if (s == WT_OK && !(b->cut_angle < 0.5 * M_PI))
            s = wt__parser_fail(p, "cut_angle", WT_ERANGE, "%.4g rad = %.4g deg is not below 90 deg", b->cut_angle,
                               b->cut_angle * 180.0 / M_PI);
        if (s == WT_OK && !(b->length - b->diameter * tan(b->cut_angle) >= 0))
            s = wt__parser_fail(p, "cut_angle", WT_ERANGE,
                               "cuts through the base: length - diameter tan(cut_angle) must not be negative");
    }
    int is_disc = b->shape == WT_SHAPE_DISC;
    if (s == WT_OK && !is_disc && json_object_get(sec, "edge_amplitude"))
        s = wt__parser_fail(p, "edge_amplitude", WT_EINVAL, "only a disc has an edge amplitude");
    b->edge_amplitude = 0;
    if (s == WT_OK && is_disc)
        s = wt__parse_quantity(p, sec, "edge_amplitude", WT_DIM_LENGTH, WT_P_NONNEG, 0.0, &b->edge_amplitude, res);
    if (s != WT_OK) return s;

    if (json_object_get(sec, "mass") && json_object_get(sec, "density"))
        return wt__parser_fail(p, "density", WT_EINVAL, "give mass or density, not both");
    s = wt__material_parse(p, sec, "material", "steel", &c->projectile_material, res);
    if (s == WT_OK) s = wt__parse_quantity(p, sec, "mass", WT_DIM_MASS, WT_P_POSITIVE, NAN, &b->mass, res);
    if (s == WT_OK) s = wt__parse_quantity(p, sec, "density", WT_DIM_DENSITY, WT_P_POSITIVE, NAN, &b->density, res);
    if (s != WT_OK) return s;
    if (!isfinite(b->mass) && !isfinite(b->density)) {
        b->density = c->projectile_material.prop[WT_MP_DENSITY];
        wt__res_real(res, "density", b->density);
    }
    b->mesh = c->projectile_mesh;
    b->surface_elements = 0;
    /* the rest of the geometry checks (disc proportions, rim amplitude, the lamina's mass, mesh
     * size): build the body once, without surface elements */
    wt_body *body = NULL;
    s = wt__body_create(b, &body, p->err);
    if (s == WT_OK && is_mesh) b->diameter = wt__body_presented_diameter(body);
    wt__body_free(body);
    return s;
}

static wt_status parse_impact(wt_parser *p, json_t *sec, wt_case *c, json_t *res)
{
    static const char *const keys[] = {"velocity", "yaw", "direction", "spin", "point", NULL};
    static const double x_axis[3] = {1, 0, 0}, zero[3] = {0, 0, 0};
    wt_impact_spec *im = &c->impact;
    wt_status s = wt__parse_check_keys(p, sec, keys);
    if (s == WT_OK)
        s = wt__parse_quantity(p, sec, "velocity", WT_DIM_VELOCITY, WT_P_REQUIRED | WT_P_POSITIVE, NAN, &im->velocity, res);
    if (s == WT_OK && im->velocity > 3000.0)
        s = wt__parser_fail(p, "velocity", WT_ERANGE, "%.0f m/s is beyond the low-velocity regime of the model (3000 m/s)",
                           im->velocity);
    if (s == WT_OK) s = wt__parse_quantity(p, sec, "yaw", WT_DIM_ANGLE, 0, 0.0, &im->yaw, res);
    if (s == WT_OK && !(fabs(im->yaw) <= M_PI))
        s = wt__parser_fail(p, "yaw", WT_ERANGE, "%.4g rad = %.4g deg is outside +-180 deg", im->yaw, im->yaw * 180.0 / M_PI);
    if (s == WT_OK) s = wt__parse_vec3(p, sec, "direction", WT_DIM_NONE, WT_P_UNIT_VECTOR, x_axis, im->direction, res);
    if (s == WT_OK) s = wt__parse_vec3(p, sec, "spin", WT_DIM_ANGULAR_VELOCITY, 0, zero, im->spin, res);
    if (s == WT_OK) s = wt__parse_vec3(p, sec, "point", WT_DIM_LENGTH, 0, zero, im->point, res);
    if (s == WT_OK && !(im->direction[0] > 0))
        s = wt__parser_fail(p, "direction", WT_ERANGE, "must point into the target (positive x component)");
    return s;
}

/* The target section is read by solver/target_case.c. */
static wt_status parse_target(wt_parser *p, json_t *sec, wt_case *c, json_t *res)
{
    return wt__target_spec_parse(p, sec, res, &c->target);
}

static wt_status parse_custom_reference(wt_parser *p, json_t *obj, wt_retard_ref *ref, json_t *res)
{
    static const char *const keys[] = {"alpha", "beta", "gamma", "diameter", "mass", "projectile_density",
                                       "target", NULL};
    wt_status s = wt__parse_check_keys(p, obj, keys);
    memset(ref, 0, sizeof *ref);
    snprintf(ref->name, sizeof ref->name, "custom");
    ref->source = "case";
    if (s == WT_OK) s = wt__parse_quantity(p, obj, "alpha", WT_DIM_ACCEL, WT_P_REQUIRED | WT_P_NONNEG, NAN, &ref->coef.alpha, res);
    if (s == WT_OK) s = wt__parse_quantity(p, obj, "beta", WT_DIM_RATE, WT_P_REQUIRED | WT_P_NONNEG, NAN, &ref->coef.beta, res);
    if (s == WT_OK) s = wt__parse_quantity(p, obj, "gamma", WT_DIM_INV_LENGTH, WT_P_REQUIRED | WT_P_NONNEG, NAN, &ref->coef.gamma, res);
    if (s == WT_OK && !(ref->coef.alpha > 0 || ref->coef.beta > 0 || ref->coef.gamma > 0))
        s = wt__parser_fail(p, "alpha", WT_ERANGE, "alpha, beta and gamma must not all be zero");
    if (s == WT_OK) s = wt__parse_quantity(p, obj, "diameter", WT_DIM_LENGTH, WT_P_REQUIRED | WT_P_POSITIVE, NAN, &ref->diameter, res);
    if (s == WT_OK)
        s = wt__parse_quantity(p, obj, "projectile_density", WT_DIM_DENSITY, WT_P_POSITIVE, NAN, &ref->projectile_density, res);
    if (s == WT_OK) s = wt__parse_quantity(p, obj, "mass", WT_DIM_MASS, WT_P_POSITIVE, NAN, &ref->mass, res);
    if (s == WT_OK && !isfinite(ref->mass) && !isfinite(ref->projectile_density))
        s = wt__parser_fail(p, "mass", WT_EINVAL, "give the reference projectile's mass or projectile_density");
    if (s == WT_OK && !isfinite(ref->mass)) {
        ref->mass = M_PI / 6.0 * pow(ref->diameter, 3) * ref->projectile_density;
        wt__res_real(res, "mass", ref->mass);
    }
    if (s == WT_OK && !isfinite(ref->projectile_density)) {
        ref->projectile_density = ref->mass / (M_PI / 6.0 * pow(ref->diameter, 3));
        wt__res_real(res, "projectile_density", ref->projectile_density);
    }
    if (s == WT_OK) s = wt__parse_string(p, obj, "target", "gelatin-20", ref->target, sizeof ref->target, res);
    if (s == WT_OK && !wt_material_find(ref->target))
        s = wt__parser_fail(p, "target", WT_ENOTFOUND, "unknown material '%s'", ref->target);
    return s;
}

/* "calibration": {"points": [[v, depth], ...] or [{"velocity": ..., "depth": ...}, ...],
 *                 "projectile": {"diameter": ..., "mass" | "density": ...}, "target": material} */
static wt_status parse_calibration(wt_parser *p, json_t *obj, wt_retard_spec *r, json_t *res)
{
    static const char *const keys[] = {"points", "projectile", "target", NULL};
    wt_status s = wt__parse_check_keys(p, obj, keys);
    json_t *pts, *proj;
    if (s == WT_OK) s = wt__parse_array(p, obj, "points", WT_P_REQUIRED, 4, WT_MAX_CALIBRATION_POINTS, &pts);
    if (s != WT_OK) return s;
    json_t *res_pts = json_array();
    json_object_set_new(res, "points", res_pts);
    wt__parser_push(p, "points");
    for (size_t i = 0; s == WT_OK && i < json_array_size(pts); i++) {
        json_t *pt = json_array_get(pts, i);
        wt__parser_push_index(p, i);
        if (json_is_array(pt) && json_array_size(pt) == 2) {
            wt__parser_push_index(p, 0);
            s = wt__parse_quantity_value(p, json_array_get(pt, 0), WT_DIM_VELOCITY, WT_P_POSITIVE, &r->cal_v[i]);
            wt__parser_pop(p);
            if (s == WT_OK) {
                wt__parser_push_index(p, 1);
                s = wt__parse_quantity_value(p, json_array_get(pt, 1), WT_DIM_LENGTH, WT_P_NONNEG, &r->cal_depth[i]);
                wt__parser_pop(p);
            }
        } else if (json_is_object(pt)) {
            static const char *const pkeys[] = {"velocity", "depth", NULL};
            s = wt__parse_check_keys(p, pt, pkeys);
            if (s == WT_OK)
                s = wt__parse_quantity(p, pt, "velocity", WT_DIM_VELOCITY, WT_P_REQUIRED | WT_P_POSITIVE, NAN, &r->cal_v[i], NULL);
            if (s == WT_OK)
                s = wt__parse_quantity(p, pt, "depth", WT_DIM_LENGTH, WT_P_REQUIRED | WT_P_NONNEG, NAN, &r->cal_depth[i], NULL);
        } else {
            s = wt__parser_fail(p, NULL, WT_EINVAL, "must be [velocity, depth] or {\"velocity\": ..., \"depth\": ...}");
        }
        wt__parser_pop(p);
        if (s == WT_OK) json_array_append_new(res_pts, json_pack("[ff]", r->cal_v[i], r->cal_depth[i]));
    }
    wt__parser_pop(p);
    if (s != WT_OK) return s;
    r->n_cal = json_array_size(pts);
    r->calibrate = 1;

    s = wt__parse_object(p, obj, "projectile", WT_P_REQUIRED, &proj);
    if (s != WT_OK) return s;
    static const char *const jkeys[] = {"diameter", "mass", "density", NULL};
    wt_retard_ref *ref = &r->ref;
    json_t *res_proj = json_object();
    json_object_set_new(res, "projectile", res_proj);
    wt__parser_push(p, "projectile");
    s = wt__parse_check_keys(p, proj, jkeys);
    if (s == WT_OK) s = wt__parse_quantity(p, proj, "diameter", WT_DIM_LENGTH, WT_P_REQUIRED | WT_P_POSITIVE, NAN, &ref->diameter, res_proj);
    if (s == WT_OK && json_object_get(proj, "mass") && json_object_get(proj, "density"))
        s = wt__parser_fail(p, "density", WT_EINVAL, "give mass or density, not both");
    if (s == WT_OK) s = wt__parse_quantity(p, proj, "mass", WT_DIM_MASS, WT_P_POSITIVE, NAN, &ref->mass, res_proj);
    if (s == WT_OK) s = wt__parse_quantity(p, proj, "density", WT_DIM_DENSITY, WT_P_POSITIVE, NAN, &ref->projectile_density, res_proj);
    if (s == WT_OK && !isfinite(ref->mass) && !isfinite(ref->projectile_density))
        s = wt__parser_fail(p, "mass", WT_EINVAL, "give the calibration projectile's mass or density");
    wt__parser_pop(p);
    if (s != WT_OK) return s;
    double vol = M_PI / 6.0 * pow(ref->diameter, 3);
    if (!isfinite(ref->mass)) ref->mass = ref->projectile_density * vol;
    if (!isfinite(ref->projectile_density)) ref->projectile_density = ref->mass / vol;
    snprintf(ref->name, sizeof ref->name, "calibration");
    ref->source = "fitted to the case's calibration points";
    ref->coef = (wt_retard){NAN, NAN, NAN};
    s = wt__parse_string(p, obj, "target", "gelatin-20", ref->target, sizeof ref->target, res);
    if (s == WT_OK && !wt_material_find(ref->target))
        s = wt__parser_fail(p, "target", WT_ENOTFOUND, "unknown material '%s'", ref->target);
    return s;
}

static wt_status parse_retardation(wt_parser *p, json_t *sec, wt_case *c, json_t *res)
{
    static const char *const keys[] = {"reference", "calibration", "beta_scaling", "threshold", NULL};
    static const char *const scalings[] = {"viscosity", "shear_modulus", NULL};
    static const char *const methods[] = {"static_limit", "law_inverse", "small_depth", NULL};
    wt_retard_spec *r = &c->retard;
    wt_status s = sec ? wt__parse_check_keys(p, sec, keys) : WT_OK;
    json_t *empty = NULL;
    if (!sec) sec = empty = json_object();
    json_t *refv = json_object_get(sec, "reference");
    json_t *cal = json_object_get(sec, "calibration");
    if (s == WT_OK && refv && cal)
        s = wt__parser_fail(p, "calibration", WT_EINVAL, "give a reference or a calibration, not both");
    if (s == WT_OK && cal) {
        json_t *rc = json_object();
        json_object_set_new(res, "calibration", rc);
        wt__parser_push(p, "calibration");
        s = json_is_object(cal) ? parse_calibration(p, cal, r, rc) : wt__parser_fail(p, NULL, WT_EINVAL, "must be an object");
        wt__parser_pop(p);
    } else if (s == WT_OK && refv && json_is_object(refv)) {
        json_t *rr = json_object();
        json_object_set_new(res, "reference", rr);
        wt__parser_push(p, "reference");
        s = parse_custom_reference(p, refv, &r->ref, rr);
        wt__parser_pop(p);
    } else if (s == WT_OK) {
        char name[64];
        s = wt__parse_string(p, sec, "reference", WT_RETARD_DEFAULT_REF, name, sizeof name, res);
        const wt_retard_ref *ref = s == WT_OK ? wt_retard_ref_find(name) : NULL;
        if (s == WT_OK && !ref) {
            const char *near = wt__parse_suggest(name, wt_retard_ref_names());
            s = near ? wt__parser_fail(p, "reference", WT_ENOTFOUND, "unknown reference '%s' (did you mean '%s'?)", name, near)
                     : wt__parser_fail(p, "reference", WT_ENOTFOUND, "unknown reference '%s'", name);
        }
        if (s == WT_OK) r->ref = *ref;
    }
    if (s == WT_OK) r->ref_target = *wt_material_find(r->ref.target);

    int bs = 0, method = 0;
    if (s == WT_OK) s = wt__parse_enum(p, sec, "beta_scaling", scalings, WT_BETA_BY_VISCOSITY, &bs, res);
    r->beta_scaling = (wt_beta_scaling)bs;
    static const char *const tkeys[] = {"method", "small_depth_reference", NULL};
    static const char *const skeys[] = {"velocity", "density", NULL};
    json_t *thr, *rt, *sd, *rs;
    if (s == WT_OK && (s = wt__parse_enter(p, sec, "threshold", 0, tkeys, res, &thr, &rt)) == WT_OK) {
        s = wt__parse_enum(p, thr, "method", methods, WT_THRESHOLD_STATIC_LIMIT, &method, rt);
        if (s == WT_OK && (s = wt__parse_enter(p, thr, "small_depth_reference", 0, skeys, rt, &sd, &rs)) == WT_OK) {
            s = wt__parse_quantity(p, sd, "velocity", WT_DIM_VELOCITY, WT_P_POSITIVE, SEED_BB_VCR, &r->small_depth.v_cr, rs);
            if (s == WT_OK)
                s = wt__parse_quantity(p, sd, "density", WT_DIM_DENSITY, WT_P_POSITIVE, SEED_BB_DENSITY, &r->small_depth.density, rs);
            wt__parser_pop(p);
        }
        wt__parser_pop(p);
    }
    r->threshold_method = (wt_threshold_method)method;
    json_decref(empty);
    return s;
}

static wt_status parse_model(wt_parser *p, json_t *sec, wt_case *c, json_t *res)
{
    static const char *const keys[] = {"dof", "samples", "stop_speed", "method", "area_law", "surface_elements",
                                       "v_eps", "rtol", "max_time", NULL};
    static const char *const methods[] = {"closed_form", "surface", NULL};
    wt_model_spec *m = &c->model;
    json_t *empty = NULL;
    wt_status s = sec ? wt__parse_check_keys(p, sec, keys) : WT_OK;
    if (!sec) sec = empty = json_object();
    int sphere = !c->has_projectile || c->projectile.shape == WT_SHAPE_SPHERE;
    long dof = sphere ? 1 : 6;
    if (s == WT_OK) s = wt__parse_int(p, sec, "dof", 0, 1, 6, dof, &dof, res);
    if (s == WT_OK && dof != 1 && dof != 3 && dof != 6) s = wt__parser_fail(p, "dof", WT_EINVAL, "must be 1, 3 or 6");
    m->dof = (int)dof;
    int method = sphere && dof == 1 ? WT_METHOD_CLOSED_FORM : WT_METHOD_SURFACE;
    if (s == WT_OK) s = wt__parse_enum(p, sec, "method", methods, method, &method, res);
    m->method = (wt_model_method)method;
    if (s == WT_OK && m->method == WT_METHOD_CLOSED_FORM && !sphere)
        s = wt__parser_fail(p, "method", WT_EINVAL, "the closed form is for spheres: use \"surface\" for a %s",
                           wt__shape_names[c->projectile.shape]);
    if (s == WT_OK && m->method == WT_METHOD_CLOSED_FORM && dof != 1)
        s = wt__parser_fail(p, "method", WT_EINVAL, "the closed form is the 1-DOF model: use \"surface\" at dof %ld", dof);
    if (s == WT_OK && dof == 3 && c->has_projectile &&
        (c->impact.direction[2] != 0 || c->impact.spin[0] != 0 || c->impact.spin[1] != 0 ||
         !(fabs(c->impact.direction[1]) < 0.9)))
        s = wt__parser_fail(p, "dof", WT_EINVAL,
                           "3-DOF motion stays in the target x-y plane: impact.direction needs z = 0 and |y| < 0.9, "
                           "impact.spin only a z component");
    int law = WT_TRAJ_DEFAULT_AREA_LAW;
    if (s == WT_OK) s = wt__parse_enum(p, sec, "area_law", wt__area_law_names, law, &m->area_law, res);
    if (s == WT_OK)
        s = wt__parse_int(p, sec, "surface_elements", 0, 16, WT_TRAJ_MAX_ELEMENTS, WT_TRAJ_DEFAULT_ELEMENTS,
                         &m->surface_elements, res);
    if (s == WT_OK)
        s = wt__parse_quantity(p, sec, "v_eps", WT_DIM_VELOCITY, WT_P_POSITIVE, WT_TRAJ_DEFAULT_V_EPS, &m->v_eps, res);
    if (s == WT_OK) s = wt__parse_quantity(p, sec, "rtol", WT_DIM_NONE, WT_P_POSITIVE, WT_TRAJ_DEFAULT_RTOL, &m->rtol, res);
    if (s == WT_OK && !(m->rtol >= 1e-13 && m->rtol <= 1e-3))
        s = wt__parser_fail(p, "rtol", WT_ERANGE, "must be between 1e-13 and 1e-3");
    if (s == WT_OK)
        s = wt__parse_quantity(p, sec, "max_time", WT_DIM_TIME, WT_P_POSITIVE, WT_TRAJ_DEFAULT_MAX_TIME, &m->max_time, res);
    if (s == WT_OK && !(m->max_time <= 100.0)) s = wt__parser_fail(p, "max_time", WT_ERANGE, "must not exceed 100 s");
    if (s == WT_OK) s = wt__parse_int(p, sec, "samples", 0, 2, 100000, 200, &m->samples, res);
    if (s == WT_OK) s = wt__parse_quantity(p, sec, "stop_speed", WT_DIM_VELOCITY, WT_P_POSITIVE, 0.1, &m->stop_speed, res);
    if (s == WT_OK && c->has_projectile)
        c->projectile.surface_elements = m->method == WT_METHOD_SURFACE ? m->surface_elements : 0;
    json_decref(empty);
    return s;
}

static wt_status parse_outputs(wt_parser *p, json_t *doc, wt_case *c, json_t *res)
{
    json_t *arr;
    wt_status s = wt__parse_array(p, doc, "outputs", 0, 1, 16, &arr);
    if (s != WT_OK) return s;
    const char *const *outs = wt_output_names(); /* in the bit order of WT_OUT_* (sections.c) */
    unsigned tract_outs = WT_OUT_TRACT | WT_OUT_STRAIN | WT_OUT_BLEEDING;
    unsigned available = c->has_projectile ? (WT_OUT_PENETRATION | WT_OUT_BODY | WT_OUT_TRAJECTORY | tract_outs) : 0;
    if (c->waves) available |= WT_OUT_WAVES;
    if (!arr) { /* the tract outputs by default only when their sections are given */
        c->outputs = available & ~tract_outs;
        if (c->has_projectile && c->cavity) c->outputs |= WT_OUT_TRACT | WT_OUT_STRAIN;
        if (c->has_projectile && c->heart) c->outputs |= WT_OUT_TRACT | WT_OUT_BLEEDING;
    } else {
        c->outputs = 0;
        wt__parser_push(p, "outputs");
        for (size_t i = 0; s == WT_OK && i < json_array_size(arr); i++) {
            json_t *o = json_array_get(arr, i);
            wt__parser_push_index(p, i);
            const char *name = json_is_string(o) ? json_string_value(o) : NULL;
            int k = -1;
            for (int j = 0; name && outs[j]; j++)
                if (strcmp(name, outs[j]) == 0) k = j;
            if (!name)
                s = wt__parser_fail(p, NULL, WT_EINVAL, "must be an output name");
            else if (k < 0) {
                const char *near = wt__parse_suggest(name, outs);
                s = near ? wt__parser_fail(p, NULL, WT_EINVAL, "unknown output '%s' (did you mean '%s'?)", name, near)
                         : wt__parser_fail(p, NULL, WT_EINVAL, "unknown output '%s'", name);
            } else if (!(available & (1u << k)))
                s = wt__parser_fail(p, NULL, WT_EUNSUPPORTED, "output '%s' is not available for this case", name);
            else
                c->outputs |= 1u << k;
            wt__parser_pop(p);
        }
        wt__parser_pop(p);
    }
    if (s != WT_OK) return s;
    json_t *names = json_array();
    for (int j = 0; outs[j]; j++)
        if (c->outputs & (1u << j)) json_array_append_new(names, json_string(outs[j]));
    json_object_set_new(res, "outputs", names);
    return WT_OK;
}

/* Reads the object doc[key] with fn into res[key]: SEC_REQUIRED, SEC_OPTIONAL (nothing when
 * absent) or SEC_DEFAULTS (when absent, fn resolves its defaults from a NULL section). */
enum { SEC_OPTIONAL, SEC_REQUIRED, SEC_DEFAULTS };
typedef wt_status (*section_fn)(wt_parser *, json_t *, wt_case *, json_t *);
static wt_status section(wt_parser *p, json_t *doc, const char *key, int kind, section_fn fn, wt_case *c,
                         json_t *res)
{
    json_t *sec;
    wt_status s = wt__parse_object(p, doc, key, kind == SEC_REQUIRED ? WT_P_REQUIRED : 0, &sec);
    if (s != WT_OK || (!sec && kind != SEC_DEFAULTS)) return s;
    json_t *r = json_object();
    json_object_set_new(res, key, r);
    wt__parser_push(p, key);
    s = fn(p, sec, c, r);
    wt__parser_pop(p);
    return s;
}

/* The cavity (solver/tract/cavity.c) and heart (solver/tract/heart.c) sections: read when given (pass 0),
 * or with their defaults when an output needs them (pass 1, after the outputs); then the strain
 * query points are checked against the target. */
static wt_status tract_sections(wt_parser *p, json_t *doc, wt_case *c, json_t *res, int pass)
{
    wt_status s = WT_OK;
    int want_cav = pass == 0 ? json_object_get(doc, "cavity") != NULL
                             : !c->cavity && (c->outputs & (WT_OUT_TRACT | WT_OUT_STRAIN | WT_OUT_BLEEDING));
    int want_heart = pass == 0 ? json_object_get(doc, "heart") != NULL : !c->heart && (c->outputs & WT_OUT_BLEEDING);
    if (want_cav) {
        json_t *sec = NULL;
        s = wt__parse_object(p, doc, "cavity", 0, &sec);
        json_t *r = json_object();
        json_object_set_new(res, "cavity", r);
        wt__parser_push(p, "cavity");
        if (s == WT_OK) s = wt__cavity_spec_parse(p, sec, r, &c->cavity);
        wt__parser_pop(p);
    }
    if (s == WT_OK && want_heart) {
        json_t *sec = NULL;
        s = wt__parse_object(p, doc, "heart", 0, &sec);
        json_t *r = json_object();
        json_object_set_new(res, "heart", r);
        wt__parser_push(p, "heart");
        if (s == WT_OK) s = wt__heart_spec_parse(p, sec, r, &c->heart);
        wt__parser_pop(p);
    }
    if (s == WT_OK && pass == 1 && c->cavity && c->cavity->strain->n_points) {
        wt_target *tg = NULL;
        s = wt__target_create(&c->target, &tg, p->err);
        if (s == WT_OK) s = wt__strain_check_points(c->cavity->strain, tg, p->err);
        wt__target_free(tg);
    }
    return s;
}

wt_status wt_case_from_json(json_t *doc, wt_case **out, wt_error *err)
{
    static const char *const keys[] = {"projectile", "impact", "target", "retardation", "model", "cavity", "heart",
                                       "waves", "outputs", NULL};
    *out = NULL;
    wt_parser p;
    wt__parser_init(&p, err);
    wt_status s = wt__parse_check_keys(&p, doc, keys);
    if (s != WT_OK) return s;
    wt_case *c = calloc(1, sizeof *c);
    json_t *res = json_object();
    if (!c || !res) {
        free(c);
        json_decref(res);
        return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    }
    c->resolved = res;
    c->has_projectile = json_object_get(doc, "projectile") != NULL;
    if (s == WT_OK && json_object_get(doc, "waves")) { /* solver/input/waves_case.c */
        json_t *sec = NULL;
        s = wt__parse_object(&p, doc, "waves", 0, &sec);
        json_t *r = json_object();
        json_object_set_new(res, "waves", r);
        wt__parser_push(&p, "waves");
        if (s == WT_OK) s = wt__waves_spec_parse(&p, sec, r, &c->waves);
        wt__parser_pop(&p);
    }
    if (s == WT_OK && c->waves && c->waves->from_trajectory && !c->has_projectile)
        s = wt__parser_fail(&p, "waves", WT_EINVAL, "takes its source from the trajectory, so the case needs a projectile");
    if (s == WT_OK && !c->has_projectile && !c->waves)
        s = wt__parser_fail(&p, "projectile", WT_EINVAL, "is required (a case needs a projectile or a waves section)");
    if (s == WT_OK && c->has_projectile) {
        s = section(&p, doc, "projectile", SEC_REQUIRED, parse_projectile, c, res);
        if (s == WT_OK) s = section(&p, doc, "impact", SEC_REQUIRED, parse_impact, c, res);
        if (s == WT_OK && json_object_get(doc, "target"))
            s = section(&p, doc, "target", SEC_OPTIONAL, parse_target, c, res);
        else if (s == WT_OK) { /* default: semi-infinite 20% gelatin, resolved like a given one */
            json_t *dflt = json_pack("{s:{s:[{s:s}]}}", "target", "layers", "material", "gelatin-20");
            s = section(&p, dflt, "target", SEC_REQUIRED, parse_target, c, res);
            json_decref(dflt);
        }
        if (s == WT_OK) s = section(&p, doc, "retardation", SEC_DEFAULTS, parse_retardation, c, res);
    }
    if (s == WT_OK) s = section(&p, doc, "model", SEC_DEFAULTS, parse_model, c, res);
    if (s == WT_OK && c->has_projectile) s = tract_sections(&p, doc, c, res, 0);
    if (s == WT_OK) s = parse_outputs(&p, doc, c, res);
    if (s == WT_OK && c->has_projectile) s = tract_sections(&p, doc, c, res, 1);
    if (s != WT_OK) {
        wt_case_free(c);
        return s;
    }
    *out = c;
    return WT_OK;
}

wt_status wt_case_parse(const char *text, size_t len, wt_case **out, wt_error *err)
{
    *out = NULL;
    json_t *doc;
    wt_status ls = wt__parse_document(text, len, WT_CASE_MAX_BYTES, "case", &doc, err);
    if (ls != WT_OK) return ls;
    if (!json_is_object(doc)) {
        json_decref(doc);
        return wt_error_set(err, WT_EINVAL, "", "the case must be a JSON object");
    }
    wt_status s = wt_case_from_json(doc, out, err);
    json_decref(doc);
    return s;
}

void wt_case_free(wt_case *c)
{
    if (!c) return;
    json_decref(c->resolved);
    wt__target_spec_clear(&c->target);
    wt__waves_spec_free(c->waves);
    wt_mesh_free(c->projectile_mesh);
    wt__cavity_spec_free(c->cavity);
    wt__heart_spec_free(c->heart);
    free(c);
}

json_t *wt_case_resolved(const wt_case *c) { return c->resolved; }

char *wt_case_canonical(const wt_case *c)
{
    return json_dumps(c->resolved, JSON_SORT_KEYS | JSON_COMPACT | JSON_REAL_PRECISION(15) | JSON_ENSURE_ASCII);
}
