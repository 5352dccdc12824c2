/* engine_wt.c - the solver engine of bin/wtd: the wtd_engine table over libwt's public API
 * (include/wt: case.h and result.h for cases, runs and exports, materials.h for the library,
 * calibration.h and csv.h for POST /v1/calibrations). Each call works on its own objects, so
 * any number run at once. */
#include <stdlib.h>
#include <string.h>

#include <wt/wt.h>

#include "engine.h"
#include "jsonout.h"
#include "util.h"

static wt_status e_parse(const char *text, size_t len, void **out, wt_error *err)
{
    wt_case *c = NULL;
    wt_status st = wt_case_parse(text, len, &c, err);
    *out = c;
    return st;
}

static void e_case_free(void *c) { wt_case_free(c); }
/* wt_case_canonical()'s text (sorted keys, ASCII, 15 digits), written by jsonout.c at a
 * third of the cost; tests/unit/test_server_json.c checks that the two agree. */
static char *e_canonical(const void *c)
{
    return wtd_json_dump(wt_case_resolved(c), WTD_JSON_SORT | WTD_JSON_ASCII, 15);
}

/* {"penetration": {"method": "closed_form", "model": "1dof"}, "waves": {"model": ...}, ...}:
 * the "method" and "model" members of every section of the result that has them. */
static char *methods_of(json_t *result)
{
    json_t *m = json_object();
    const char *k;
    json_t *sec;
    json_object_foreach(result, k, sec) {
        json_t *method = json_object_get(sec, "method"), *model = json_object_get(sec, "model");
        if (!json_is_string(method) && !json_is_string(model)) continue;
        json_t *o = json_object();
        if (json_is_string(method)) json_object_set(o, "method", method);
        if (json_is_string(model)) json_object_set(o, "model", model);
        json_object_set_new(m, k, o);
    }
    char *text = wtd_json_dump(m, WTD_JSON_SORT, WTD_REAL_SHORTEST);
    json_decref(m);
    return text;
}

static wt_status e_run(const void *c, char **result_json, char **methods_json, wt_progress *pg)
{
    wt_result *r = NULL;
    *result_json = NULL;
    if (methods_json) *methods_json = NULL;
    wt_status st = wt_run(c, &r, pg);
    if (st != WT_OK) return st;
    json_t *doc = wt_result_json(r); /* built here, from the typed results */
    *result_json = doc ? wtd_json_text(doc, 0) : NULL;
    if (methods_json && doc) *methods_json = methods_of(doc);
    wt_result_free(r);
    if (!*result_json) return wt_error_set(&pg->err, WT_ENOMEM, "", "cannot serialise the result");
    return WT_OK;
}

static wt_status e_export(const char *result_json, size_t len, const char *section, const char *format, char **buf,
                          size_t *blen, const char **media, wt_error *err)
{
    int f = wt_format_from_name(format);
    if (f < 0 || f == WT_FMT_JSON)
        return wt_error_set(err, WT_EUNSUPPORTED, "", "unknown format '%s' (csv, vtk, stl, pulse, biogears, tar)", format);
    json_t *doc = json_loadb(result_json, len, 0, NULL);
    if (!doc) return wt_error_set(err, WT_EPARSE, "", "stored result is not JSON");
    wt_status st = wt_report_export(doc, section, (wt_format)f, buf, blen, err);
    json_decref(doc);
    *media = wt_format_media_type((wt_format)f);
    return st;
}

static void add_output(void *ctx, const char *section, wt_format f)
{
    fprintf((FILE *)ctx, "%s.%s %s\n", section, wt_format_names[f], wt_format_media_type(f));
}

static wt_status e_outputs(const char *result_json, size_t len, char **list)
{
    json_t *doc = json_loadb(result_json, len, 0, NULL);
    size_t n;
    FILE *f = doc ? open_memstream(list, &n) : NULL;
    if (!f) {
        json_decref(doc);
        return doc ? WT_ENOMEM : WT_EPARSE;
    }
    wt_report_outputs(doc, add_output, f);
    json_decref(doc);
    return fclose(f) == 0 ? WT_OK : WT_ENOMEM;
}

static wt_status e_summary(const char *result_json, size_t len, const char *units, char **buf, wt_error *err)
{
    int u = wt_unit_system_from_name(units);
    if (u < 0) return wt_error_set(err, WT_EINVAL, "", "units must be si or imperial, not '%s'", units);
    json_t *doc = json_loadb(result_json, len, 0, NULL);
    if (!doc) return wt_error_set(err, WT_EPARSE, "", "stored result is not JSON");
    wt_status st = wt_report_summary(doc, (wt_unit_system)u, buf, err);
    json_decref(doc);
    return st;
}

/* Adds name to the array names when it is a library material not listed yet. */
static void add_material(json_t *names, const char *name)
{
    if (!name || !wt_material_find(name)) return;
    size_t i;
    json_t *v;
    json_array_foreach(names, i, v)
        if (!strcmp(json_string_value(v), name)) return;
    json_array_append_new(names, json_string(name));
}

/* A material member of a resolved case: a name, or an object with "name" or "material". */
static void add_material_value(json_t *names, json_t *v)
{
    if (json_is_string(v)) add_material(names, json_string_value(v));
    else if (json_is_object(v)) {
        add_material(names, json_string_value(json_object_get(v, "name")));
        add_material(names, json_string_value(json_object_get(v, "material")));
    }
}

static json_t *e_used(const void *c)
{
    json_t *res = wt_case_resolved(c); /* borrowed */
    json_t *mats = json_array();
    json_t *proj = json_object_get(res, "projectile");
    add_material_value(mats, json_object_get(proj, "material"));
    size_t i;
    json_t *layer;
    json_array_foreach(json_object_get(json_object_get(res, "target"), "layers"), i, layer) {
        add_material_value(mats, json_object_get(layer, "material"));
    }
    add_material_value(mats, json_object_get(json_object_get(res, "waves"), "material"));
    json_t *out = json_pack("{s:o}", "materials", mats);
    const char *ref = json_string_value(json_object_get(json_object_get(res, "retardation"), "reference"));
    const wt_retard_ref *r = ref ? wt_retard_ref_find(ref) : NULL;
    if (r) {
        json_object_set_new(out, "reference_calibration", json_string(r->name));
        add_material(mats, r->target);
    }
    return out;
}

static json_t *e_library(void)
{
    json_t *mats = json_object(), *refs = json_object();
    for (size_t i = 0; i < wt_material_count(); i++) {
        const wt_material *m = wt_material_at(i);
        json_object_set_new(mats, m->name, wt_material_to_json(m));
    }
    for (const char *const *n = wt_retard_ref_names(); *n; n++) {
        const wt_retard_ref *r = wt_retard_ref_find(*n);
        if (!r) continue;
        json_object_set_new(refs, r->name,
                            json_pack("{s:s, s:f, s:f, s:f, s:f, s:f, s:f, s:s, s:s}", "name", r->name, "alpha_mps2",
                                      r->coef.alpha, "beta_per_s", r->coef.beta, "gamma_per_m", r->coef.gamma,
                                      "diameter_m", r->diameter, "projectile_density_kgpm3", r->projectile_density,
                                      "mass_kg", r->mass, "target", r->target, "source", r->source ? r->source : ""));
    }
    return json_pack("{s:o, s:o}", "materials", mats, "reference_calibrations", refs);
}

static json_t *e_materials(const char *name)
{
    if (name) {
        const wt_material *m = wt_material_find(name);
        return m ? wt_material_to_json(m) : NULL;
    }
    json_t *a = json_array();
    for (size_t i = 0; i < wt_material_count(); i++) json_array_append_new(a, wt_material_to_json(wt_material_at(i)));
    return a;
}

static const char *e_material_suggest(const char *name) { return wt_material_suggest(name); }

static wt_status e_calibrate(const char *csv, size_t len, const char *select, json_t **out, wt_error *err)
{
    wt_csv *t = NULL;
    *out = NULL;
    wt_status st = wt_csv_parse(csv, len, &t, err);
    if (st != WT_OK) return st;
    st = wt_calib_table(t, select, out, err);
    wt_csv_free(t);
    return st;
}

static const wtd_engine engine = {
    .version = wt_version,
    .git_commit = wt_git_commit,
    .build_flags = wt_build_flags,
    .parse = e_parse,
    .case_free = e_case_free,
    .canonical = e_canonical,
    .run = e_run,
    .export_section = e_export,
    .summary = e_summary,
    .outputs = e_outputs,
    .used = e_used,
    .library = e_library,
    .materials = e_materials,
    .material_suggest = e_material_suggest,
    .calibrate = e_calibrate,
};

const wtd_engine *wtd_engine_wt(void) { return &engine; }
