/* material_case.c - a material given in a case: a library name or an object of properties
 * overriding a library entry's (see material_case.h), and the library's name suggestions.
 */
#include "material_case.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

const char *wt_material_suggest(const char *name) { return wt__parse_suggest(name, wt_material_names()); }

static void write_resolved(json_t *res, const char *key, const wt_material *m, int named)
{
    if (!res) return;
    json_t *o = json_object();
    if (named) json_object_set_new(o, "name", json_string(m->name));
    if (m->fluid) json_object_set_new(o, "fluid", json_true());
    if (m->barrier) json_object_set_new(o, "barrier", json_true());
    for (int p = 0; p < WT_MP_COUNT; p++)
        if (isfinite(m->prop[p])) json_object_set_new(o, wt__material_prop_key((wt_material_prop)p), json_real(m->prop[p]));
    json_object_set_new(res, key, o);
}

wt_status wt__material_parse(wt_parser *p, json_t *obj, const char *key, const char *dflt, wt_material *out,
                            json_t *res)
{
    json_t *v = json_object_get(obj, key);
    const char *name = NULL;
    if (!v) {
        if (!dflt) return wt__parser_fail(p, key, WT_EINVAL, "is required");
        name = dflt;
    } else if (json_is_string(v)) {
        name = json_string_value(v);
    } else if (json_is_object(v)) {
        json_t *n = json_object_get(v, "name");
        if (n && !json_is_string(n)) {
            wt__parser_push(p, key);
            wt_status s = wt__parser_fail(p, "name", WT_EINVAL, "must be a material name");
            wt__parser_pop(p);
            return s;
        }
        name = n ? json_string_value(n) : NULL;
    } else {
        return wt__parser_fail(p, key, WT_EINVAL, "must be a material name or an object of properties");
    }

    wt_material m;
    memset(&m, 0, sizeof m);
    for (int i = 0; i < WT_MP_COUNT; i++) m.prop[i] = NAN;
    if (name) {
        const wt_material *lib = wt_material_find(name);
        if (!lib) {
            const char *near = wt_material_suggest(name);
            const char *at = json_is_object(v) ? "name" : NULL;
            if (at) wt__parser_push(p, key);
            wt_status s = near ? wt__parser_fail(p, at ? at : key, WT_ENOTFOUND,
                                                "unknown material '%s' (did you mean '%s'?)", name, near)
                               : wt__parser_fail(p, at ? at : key, WT_ENOTFOUND, "unknown material '%s'", name);
            if (at) wt__parser_pop(p);
            return s;
        }
        m = *lib;
    } else {
        snprintf(m.name, sizeof m.name, "custom");
    }

    if (json_is_object(v)) {
        static const char *const allowed[] = {"name", "density", "E", "E_dynamic", "poisson", "shear_modulus",
                                              "viscosity", "failure_stress", "failure_strain", "E_high_strain",
                                              "fluid", "barrier", NULL};
        wt__parser_push(p, key);
        wt_status s = wt__parse_check_keys(p, v, allowed);
        int given_g = json_object_get(v, "shear_modulus") != NULL;
        for (int i = 0; s == WT_OK && i < WT_MP_COUNT; i++) {
            if (!json_object_get(v, wt__material_prop_key((wt_material_prop)i))) continue;
            unsigned flags = i == WT_MP_POISSON ? 0 : WT_P_NONNEG;
            s = wt__parse_quantity(p, v, wt__material_prop_key((wt_material_prop)i), wt__material_prop_dim((wt_material_prop)i), flags, NAN, &m.prop[i], NULL);
        }
        if (s == WT_OK && json_object_get(v, "fluid")) s = wt__parse_bool(p, v, "fluid", 0, &m.fluid, NULL);
        if (s == WT_OK && json_object_get(v, "barrier")) s = wt__parse_bool(p, v, "barrier", 0, &m.barrier, NULL);
        if (s == WT_OK && m.barrier && (m.fluid || !(m.prop[WT_MP_FAILURE_STRESS] > 0) || !(m.prop[WT_MP_FAILURE_STRAIN] > 0)))
            s = wt__parser_fail(p, "barrier", WT_EINVAL,
                               "a barrier needs a solid material with failure_stress and failure_strain > 0");
        if (s == WT_OK && isfinite(m.prop[WT_MP_POISSON]) && !(m.prop[WT_MP_POISSON] > -1 && m.prop[WT_MP_POISSON] <= 0.5))
            s = wt__parser_fail(p, "poisson", WT_ERANGE, "must be in (-1, 0.5]");
        if (s == WT_OK && !(m.prop[WT_MP_DENSITY] > 0))
            s = wt__parser_fail(p, "density", WT_EINVAL, "is required (and > 0) for a material without a library name");
        /* Overriding E or nu without G keeps G consistent with them. */
        if (s == WT_OK && !given_g && !m.fluid && isfinite(m.prop[WT_MP_E]) && isfinite(m.prop[WT_MP_POISSON]))
            m.prop[WT_MP_SHEAR_MODULUS] = m.prop[WT_MP_E] / (2.0 * (1.0 + m.prop[WT_MP_POISSON]));
        wt__parser_pop(p);
        if (s != WT_OK) return s;
    }
    *out = m;
    write_resolved(res, key, &m, name != NULL);
    return WT_OK;
}
