/* test_material.c - the material library: every derived number recomputed from its formula,
 * sources present, lookups and case overrides. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "material_case.h"
#include "parse.h"

int main(void)
{
    CHECK(wt_material_count() == 10, "ten library entries");
    const char *const *names = wt_material_names();
    for (size_t i = 0; i < wt_material_count(); i++) {
        const wt_material *m = wt_material_at(i);
        CHECK(m && strcmp(m->name, names[i]) == 0 && wt_material_find(names[i]) == m, "entry %s found by name", names[i]);
        for (int p = 0; p < WT_MP_COUNT; p++)
            CHECK(wt_material_source(m, (wt_material_prop)p)[0] != 0, "%s: %s has a source", m->name,
                  wt__material_prop_key((wt_material_prop)p));
        CHECK(m->prop[WT_MP_DENSITY] > 0, "%s: density positive", m->name);
        if (!m->fluid && isfinite(m->prop[WT_MP_POISSON]))
            CHECK_REL(m->prop[WT_MP_SHEAR_MODULUS], m->prop[WT_MP_E] / (2 * (1 + m->prop[WT_MP_POISSON])), 1e-5,
                      "%s: G = E/(2(1+nu))", m->name);
    }
    CHECK(wt_material_at(99) == NULL && wt_material_find("adamantium") == NULL, "unknown entries are NULL");
    /* Gelatin: E = 277 kPa (3c)^2.136, density by volume-additive mixing, viscosity with E. */
    const double conc[3] = {0.10, 0.15, 0.20};
    const char *gel[3] = {"gelatin-10", "gelatin-15", "gelatin-20"};
    const wt_material *g20 = wt_material_find("gelatin-20");
    for (int i = 0; i < 3; i++) {
        const wt_material *g = wt_material_find(gel[i]);
        CHECK_REL(g->prop[WT_MP_E], 277e3 * pow(3 * conc[i], 2.136), 1e-5, "%s: power-law modulus", gel[i]);
        CHECK_REL(g->prop[WT_MP_DENSITY], 1 / ((1 - conc[i]) / 998 + conc[i] / 1350), 1e-5, "%s: mixing density", gel[i]);
        CHECK_REL(g->prop[WT_MP_VISCOSITY], 0.01 * g->prop[WT_MP_E] / g20->prop[WT_MP_E], 1e-5, "%s: viscosity", gel[i]);
        CHECK(strcmp(wt_material_basis(g, WT_MP_E), "quasistatic") == 0, "%s: E is quasistatic", gel[i]);
    }
    CHECK_REL(g20->prop[WT_MP_E_DYNAMIC], 3.1e8, 1e-15, "20%% gelatin high-rate modulus 3.1e9 dyn/cm2");
    CHECK_REL(g20->prop[WT_MP_VISCOSITY], 0.01, 1e-15, "20%% gelatin viscosity 0.1 poise (Table 1)");
    const wt_material *myo = wt_material_find("myocardium"), *peri = wt_material_find("pericardium");
    CHECK_REL(myo->prop[WT_MP_E], 1.1e5 / 0.64, 1e-6, "myocardium secant modulus 1.1 bar / 0.64");
    CHECK_REL(myo->prop[WT_MP_FAILURE_STRESS], 1.1e5, 1e-15, "myocardium failure 1.1 bar (seed 1.2.2)");
    for (int k = 0; k < 2; k++) {
        const wt_material *m = k ? peri : myo;
        CHECK_REL(m->prop[WT_MP_VISCOSITY], 0.01 * m->prop[WT_MP_SHEAR_MODULUS] / g20->prop[WT_MP_SHEAR_MODULUS], 1e-5,
                  "%s: equivalent viscosity mu_r G/G_r", m->name);
    }
    CHECK(wt_material_find("blood")->fluid && wt_material_find("water")->fluid, "fluids flagged");
    CHECK_REL(wt_material_find("steel")->prop[WT_MP_DENSITY], 7850, 1e-15, "steel 7850 kg/m3");

    json_t *j = wt_material_to_json(myo);
    json_t *e = json_object_get(json_object_get(json_object_get(j, "properties"), "E_pa"), "value");
    CHECK(json_is_real(e) && fabs(json_real_value(e) - myo->prop[WT_MP_E]) < 1e-6, "JSON description carries values");
    CHECK(json_is_null(json_object_get(json_object_get(json_object_get(j, "properties"), "E_dynamic_pa"), "value")),
          "unknown values are null in JSON");
    json_decref(j);

    /* Case materials. */
    wt_error err = {0};
    wt_parser p;
    wt__parser_init(&p, &err);
    json_t *doc = json_loads("{\"a\": \"water\", \"b\": {\"name\": \"myocardium\", \"E\": \"50 kPa\"}, "
                             "\"c\": {\"density\": \"1.1 g/cm3\", \"E\": \"1 MPa\", \"poisson\": 0.45}, \"d\": {\"name\": \"x\"}}",
                             0, NULL);
    json_t *res = json_object();
    wt_material m;
    CHECK(wt__material_parse(&p, doc, "a", NULL, &m, res) == WT_OK && m.fluid, "by name");
    CHECK(wt__material_parse(&p, doc, "b", NULL, &m, res) == WT_OK && fabs(m.prop[WT_MP_E] - 5e4) < 1e-9 &&
              fabs(m.prop[WT_MP_SHEAR_MODULUS] - 5e4 / 2.98) < 1e-6 && m.prop[WT_MP_DENSITY] == 1081.0,
          "override keeps the rest and G consistent");
    CHECK(wt__material_parse(&p, doc, "c", NULL, &m, res) == WT_OK && m.prop[WT_MP_DENSITY] == 1100.0 &&
              isnan(m.prop[WT_MP_VISCOSITY]),
          "custom material");
    CHECK(!json_object_get(json_object_get(res, "c"), "name"), "custom material resolves without a name");
    CHECK(wt__material_parse(&p, doc, "z", "steel", &m, res) == WT_OK && strcmp(m.name, "steel") == 0, "default");
    CHECK(wt__material_parse(&p, doc, "z", NULL, &m, res) == WT_EINVAL && strcmp(err.path, "/z") == 0, "required");
    wt_error_clear(&err);
    CHECK(wt__material_parse(&p, doc, "d", NULL, &m, res) == WT_ENOTFOUND && strcmp(err.path, "/d/name") == 0,
          "unknown name in an object");
    json_decref(res);
    json_decref(doc);

    wt_error_clear(&err);
    /* Tissues: published ranges, typical thicknesses, the barrier flag. */
    const wt_material *skin = wt_material_find("skin");
    CHECK(skin && skin->barrier && peri->barrier && !myo->barrier, "skin and pericardium are barriers, myocardium not");
    CHECK_REL(skin->prop[WT_MP_FAILURE_STRESS], 21.6e6, 1e-15, "skin UTS 21.6 MPa (Ni Annaidh 2012)");
    CHECK_REL(skin->prop[WT_MP_E_HIGH_STRAIN], 83.3e6, 1e-15, "skin linear-region modulus 83.3 MPa");
    double r[2], h;
    const char *hs = NULL;
    CHECK(wt_material_range(skin, WT_MP_FAILURE_STRAIN, r) && fabs(r[0] - 0.37) < 1e-12 && fabs(r[1] - 0.71) < 1e-12,
          "skin failure strain range mean +- sd 0.54 +- 0.17");
    CHECK(wt_material_range(peri, WT_MP_FAILURE_STRESS, r) && r[0] < peri->prop[WT_MP_FAILURE_STRESS] &&
              r[1] > peri->prop[WT_MP_FAILURE_STRESS],
          "pericardium strength range holds the nominal value");
    CHECK(!wt_material_range(g20, WT_MP_E, r), "no range where the library gives none");
    CHECK(wt_material_thickness(peri, &h, r, &hs) && h == 1.5e-3 && r[0] < h && r[1] > h && hs && hs[0],
          "pericardium typical thickness 1.5 mm with range and source");
    CHECK(!wt_material_thickness(g20, &h, r, &hs), "gelatin has no typical thickness");
    for (size_t i = 0; i < wt_material_count(); i++) {
        const wt_material *lm = wt_material_at(i);
        for (int q = 0; q < WT_MP_COUNT; q++)
            if (wt_material_range(lm, (wt_material_prop)q, r))
                CHECK(r[0] <= lm->prop[q] && lm->prop[q] <= r[1], "%s: %s inside its range", lm->name,
                      wt__material_prop_key((wt_material_prop)q));
    }
    j = wt_material_to_json(peri);
    CHECK(json_is_true(json_object_get(j, "barrier")) && json_is_array(json_object_get(
              json_object_get(json_object_get(j, "properties"), "failure_stress_pa"), "range")) &&
              json_is_object(json_object_get(j, "typical_thickness_m")),
          "JSON description carries barrier, ranges and thickness");
    json_decref(j);
    doc = json_loads("{\"a\": {\"name\": \"gelatin-20\", \"barrier\": true}, \"b\": {\"name\": \"water\", "
                     "\"barrier\": true}, \"c\": {\"name\": \"pericardium\", \"barrier\": false}, "
                     "\"d\": {\"name\": \"skin\", \"barrier\": 1}}",
                     0, NULL);
    res = json_object();
    CHECK(wt__material_parse(&p, doc, "a", NULL, &m, res) == WT_OK && m.barrier, "a case may make a solid a barrier");
    CHECK(json_is_true(json_object_get(json_object_get(res, "a"), "barrier")), "the resolved form keeps barrier");
    CHECK(wt__material_parse(&p, doc, "b", NULL, &m, res) == WT_EINVAL && strcmp(err.path, "/b/barrier") == 0,
          "a fluid barrier is an error naming /b/barrier");
    wt_error_clear(&err);
    CHECK(wt__material_parse(&p, doc, "c", NULL, &m, res) == WT_OK && !m.barrier, "a case may clear barrier");
    CHECK(wt__material_parse(&p, doc, "d", NULL, &m, res) == WT_EINVAL && strcmp(err.path, "/d/barrier") == 0,
          "barrier must be a boolean");
    wt_error_clear(&err);
    json_decref(res);
    json_decref(doc);
    return check_done();
}
