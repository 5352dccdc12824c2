/* test_waves_case.c - the `waves` section parser: resolved SI values and defaults, every error
 * path with its status and JSON pointer, the result type and its JSON form, the dispatcher's
 * choice of model. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "waves/waves.h"
#include "waves_case.h"
#include "waves_json.h"
#include <wt/wt.h>

/* The waves-only example of DESIGN.md (seed appendix M). */
static const char *base_text =
    "{\"model\": \"plane_strain\", \"r_inner\": \"0.635 cm\", \"r_outer\": \"7.62 cm\","
    " \"material\": {\"E\": \"3.1e9 dyn/cm2\", \"density\": \"0.93 g/cm3\", \"poisson\": 0.48},"
    " \"load\": {\"kind\": \"pressure\", \"amplitude\": \"1 Pa\","
    "          \"history\": [[\"0 us\", 0], [\"1 us\", 1], [\"9 us\", 1], [\"10 us\", 0]]},"
    " \"stations\": [{\"r\": \"0.635 cm\"}, {\"r\": \"1.27 cm\"}, {\"r\": \"2.54 cm\"}],"
    " \"duration\": \"60 us\"}";

/* Sets (value != NULL, JSON text) or deletes the member at the slash-separated path of doc;
 * array elements by index. Intermediate objects are created. */
static void mut(json_t *doc, const char *path, const char *value)
{
    char buf[256];
    snprintf(buf, sizeof buf, "%s", path);
    json_t *cur = doc;
    char *save = NULL, *tok = strtok_r(buf, "/", &save);
    while (tok) {
        char *next = strtok_r(NULL, "/", &save);
        if (!next) break;
        json_t *child = json_is_array(cur) ? json_array_get(cur, (size_t)atoi(tok)) : json_object_get(cur, tok);
        if (!child) {
            child = json_object();
            json_object_set_new(cur, tok, child);
        }
        cur = child;
        tok = next;
    }
    json_t *v = NULL;
    if (value) {
        json_error_t je;
        v = json_loads(value, JSON_DECODE_ANY, &je);
        if (!v) {
            printf("# bad test JSON %s: %s\n", value, je.text);
            exit(2);
        }
    }
    if (json_is_array(cur)) {
        size_t i = (size_t)atoi(tok);
        if (v)
            json_array_set_new(cur, i, v);
        else
            json_array_remove(cur, i);
    } else if (v) {
        json_object_set_new(cur, tok, v);
    } else {
        json_object_del(cur, tok);
    }
}

static json_t *base(void)
{
    json_error_t je;
    json_t *d = json_loads(base_text, 0, &je);
    if (!d) {
        printf("# base JSON: %s\n", je.text);
        exit(2);
    }
    return d;
}

static wt_status parse_doc(json_t *doc, wt_waves_spec **out, wt_error *err, json_t *res)
{
    wt_parser p;
    wt_error_clear(err);
    wt__parser_init(&p, err);
    wt__parser_push(&p, "waves");
    return wt__waves_spec_parse(&p, doc, res, out);
}

/* Applies up to three mutations to the base case and expects status st at path. */
static void expect(const char *what, wt_status st, const char *path, const char *p1, const char *v1, const char *p2,
                   const char *v2, const char *p3, const char *v3)
{
    json_t *d = base();
    if (p1) mut(d, p1, v1);
    if (p2) mut(d, p2, v2);
    if (p3) mut(d, p3, v3);
    wt_waves_spec *s = (wt_waves_spec *)1;
    wt_error err;
    wt_status got = parse_doc(d, &s, &err, NULL);
    CHECK(got == st && strcmp(err.path, path) == 0 && s == NULL && (st == WT_OK || err.message[0]),
          "%s: %s at %s (got %s at '%s': %s)", what, wt_status_code(st), path, wt_status_code(got), err.path, err.message);
    wt__waves_spec_free(got == WT_OK ? s : NULL);
    json_decref(d);
}
#define E1(what, st, path, p1, v1) expect(what, st, path, p1, v1, NULL, NULL, NULL, NULL)
#define E2(what, st, path, p1, v1, p2, v2) expect(what, st, path, p1, v1, p2, v2, NULL, NULL)
#define E3(what, st, path, p1, v1, p2, v2, p3, v3) expect(what, st, path, p1, v1, p2, v2, p3, v3)

static const char *axi_len = "\"4 in\"", *axi_fp = "[\"1.5 in\", \"2.5 in\"]";

static void test_resolved(void)
{
    json_t *d = base(), *res = json_object();
    wt_waves_spec *s = NULL;
    wt_error err;
    wt_status st = parse_doc(d, &s, &err, res);
    CHECK_STATUS(st, WT_OK, "design example parses (%s %s)", err.path, err.message);
    if (!s) {
        json_decref(d);
        json_decref(res);
        return;
    }
    CHECK(s->model == WT_WAVES_PLANE_STRAIN, "model plane_strain");
    CHECK_REL(s->r_inner, 0.00635, 1e-14, "r_inner 0.635 cm in m");
    CHECK_REL(s->r_outer, 0.0762, 1e-14, "r_outer 7.62 cm in m");
    CHECK(isnan(s->length) && isnan(s->footprint[0]), "no length or footprint for plane strain");
    CHECK(s->outer == WT_OUTER_FREE, "outer defaults to free");
    CHECK_REL(s->material.E, 3.1e8, 1e-14, "E 3.1e9 dyn/cm2 = 3.1e8 Pa");
    CHECK_REL(s->material.density, 930.0, 1e-14, "density 0.93 g/cm3");
    CHECK_REL(s->material.poisson, 0.48, 0, "poisson");
    CHECK(!s->material.viscoelastic, "elastic by default");
    CHECK(s->load.kind == WT_LOAD_PRESSURE, "load kind");
    CHECK_REL(s->load.amplitude, 1.0, 0, "amplitude 1 Pa");
    CHECK(s->load.history.n == 4, "four history points");
    CHECK_REL(s->load.history.t[2], 9e-6, 1e-14, "history time 9 us in s");
    CHECK_REL(s->load.history.f[2], 1.0, 0, "history factor");
    CHECK(s->n_stations == 3, "three stations");
    CHECK_REL(s->stations[2].r, 0.0254, 1e-14, "station r 2.54 cm");
    CHECK(s->stations[1].z == 0 && s->stations[1].theta == 0, "station z, theta default 0");
    CHECK_REL(s->duration, 60e-6, 1e-14, "duration 60 us");
    CHECK(s->samples == WT_WAVES_DEFAULT_SAMPLES, "samples default %d", WT_WAVES_DEFAULT_SAMPLES);
    CHECK(s->modes[0] == 0 && s->modes[1] == 0, "modes default automatic");
    CHECK_REL(s->tolerance, 1e-3, 0, "tolerance default 1e-3");
    CHECK_REL(s->pressure_threshold, 14e5, 0, "pressure threshold default 14 bar");
    CHECK(s->inhomogeneity == WT_INHOM_NONE, "homogeneous by default");
    /* The resolved section is itself a valid section with the same values. */
    CHECK_REL(json_real_value(json_object_get(json_object_get(res, "material"), "E")), 3.1e8, 1e-14, "resolved E in Pa");
    CHECK(json_is_string(json_object_get(res, "outer")) && !strcmp(json_string_value(json_object_get(res, "outer")), "free"),
          "resolved outer filled");
    CHECK_REL(json_real_value(json_object_get(res, "pressure_threshold")), 14e5, 0, "resolved threshold filled");
    CHECK_REL(json_real_value(json_array_get(json_array_get(json_object_get(json_object_get(res, "load"), "history"), 3), 0)),
              10e-6, 1e-14, "resolved history time in s");
    wt_waves_spec *s2 = NULL;
    st = parse_doc(res, &s2, &err, NULL);
    CHECK_STATUS(st, WT_OK, "resolved section parses again (%s %s)", err.path, err.message);
    if (s2) {
        CHECK_REL(s2->r_outer, s->r_outer, 0, "reparsed r_outer identical");
        CHECK_REL(s2->load.history.t[1], s->load.history.t[1], 0, "reparsed history identical");
        CHECK(s2->modes[1] == 0 && s2->samples == s->samples, "reparsed modes and samples identical");
    }
    wt__waves_spec_free(s2);
    CHECK_REL(wt__waves_cd(&s->material), 6.74e4 * 0.0254, 2e-3, "Table I c_d = 6.74e4 in/s");
    CHECK_REL(wt__waves_cs(&s->material), 1.322e4 * 0.0254, 2e-3, "Table I c_s = 1.322e4 in/s");
    wt__waves_spec_free(s);
    json_decref(res);
    json_decref(d);
}

static wt_waves_spec *parse_ok(const char *what, json_t *d)
{
    wt_waves_spec *s = NULL;
    wt_error err;
    wt_status st = parse_doc(d, &s, &err, NULL);
    CHECK_STATUS(st, WT_OK, "%s parses (%s %s)", what, err.path, err.message);
    return s;
}

static void test_variants(void)
{
    json_t *d = base();
    mut(d, "modes", "200");
    mut(d, "outer", "\"fixed\"");
    mut(d, "material/viscoelastic", "{\"tau_sigma\": \"1.5 us\", \"tau_epsilon\": \"1 us\", \"method\": \"damped_modes\"}");
    mut(d, "load/history", "[[0, 1], [\"5 us\", 1], [\"5 us\", 0.5], [\"8 us\", 0.5]]");
    mut(d, "stations/0/theta", "\"45 deg\"");
    wt_waves_spec *s = parse_ok("integer modes, fixed outer, viscoelastic, jump", d);
    if (s) {
        CHECK(s->modes[0] == 0 && s->modes[1] == 200, "modes: integer is the radial count");
        CHECK(s->outer == WT_OUTER_FIXED, "outer fixed");
        CHECK(s->material.viscoelastic && fabs(s->material.tau_sigma - 1.5e-6) < 1e-20, "viscoelastic tau_sigma");
        CHECK(s->material.sls_method == WT_SLS_DAMPED, "viscoelastic method damped_modes");
        CHECK_REL(s->stations[0].theta, M_PI / 4, 1e-14, "theta 45 deg in rad");
        CHECK(s->load.history.n == 4 && s->load.history.t[1] == s->load.history.t[2], "jump kept as equal times");
    }
    wt__waves_spec_free(s);
    json_decref(d);

    d = base();
    mut(d, "inhomogeneity", "{\"radial_segments\": [{\"r_outer\": \"2 cm\", \"E\": \"3.3e8 Pa\"},"
                            " {\"r_outer\": 0.07620000000001, \"E\": \"2e8 Pa\", \"density\": 1000, \"poisson\": 0.45}]}");
    s = parse_ok("radial segments", d);
    if (s) {
        CHECK(s->inhomogeneity == WT_INHOM_RADIAL && s->n_segments == 2, "two segments");
        CHECK(s->segments[1].r_outer == s->r_outer, "last segment snapped to r_outer exactly");
        CHECK_REL(s->segments[0].mat.density, s->material.density, 0, "segment density defaults to the material's");
        CHECK_REL(s->segments[1].mat.poisson, 0.45, 0, "segment poisson given");
        CHECK_REL(s->segments[0].mat.E, 3.3e8, 0, "segment E");
    }
    wt__waves_spec_free(s);
    json_decref(d);

    d = base();
    mut(d, "inhomogeneity", "{\"circumferential\": {\"E_cos\": [[2, 0.5], [4, -0.1]]}}");
    s = parse_ok("circumferential", d);
    if (s) CHECK(s->inhomogeneity == WT_INHOM_CIRCUMFERENTIAL && s->n_cos == 2 && s->cos_terms[1].n == 4, "cos terms");
    wt__waves_spec_free(s);
    json_decref(d);

    d = base();
    mut(d, "model", "\"axisymmetric\"");
    mut(d, "length", axi_len);
    mut(d, "footprint", axi_fp);
    mut(d, "load/kind", "\"axial_velocity\"");
    mut(d, "load/amplitude", "\"330 ft/s\"");
    mut(d, "stations/1/z", "\"2 in\"");
    mut(d, "modes", "[40, 20]");
    s = parse_ok("axisymmetric problem 2", d);
    if (s) {
        CHECK_REL(s->footprint[1], 2.5 * 0.0254, 1e-14, "footprint z_b");
        CHECK_REL(s->load.amplitude, 330 * 0.3048, 1e-14, "velocity amplitude ft/s");
        CHECK(s->modes[0] == 40 && s->modes[1] == 20, "modes [axial, radial]");
        CHECK_REL(s->stations[1].z, 0.0508, 1e-14, "station z");
        CHECK(wt__waves_model_for(s) == wt__waves_axisym_run, "axisymmetric dispatches to waves_axisym.c");
    }
    wt__waves_spec_free(s);
    json_decref(d);

    d = base();
    mut(d, "model", "\"acoustic\"");
    mut(d, "length", "\"12.7 mm\"");
    mut(d, "load/kind", "\"acceleration\"");
    mut(d, "load/amplitude", "\"1e5 m/s2\"");
    mut(d, "stations/0/r", "0");
    mut(d, "stations/0/z", "\"12.7 mm\"");
    s = parse_ok("acoustic disk with a station on the axis", d);
    if (s) CHECK(s->stations[0].r == 0 && wt__waves_model_for(s) == wt__waves_acoustic_run, "acoustic dispatch, r = 0 allowed");
    wt__waves_spec_free(s);
    json_decref(d);

    d = base();
    s = parse_ok("plain", d);
    if (s) {
        CHECK(wt__waves_model_for(s) == wt__waves_plane_run, "plane strain dispatches to waves_plane.c");
        s->inhomogeneity = WT_INHOM_CIRCUMFERENTIAL;
        CHECK(wt__waves_model_for(s) == wt__waves_circ_run, "circumferential dispatches to waves_circ.c");
        s->model = WT_WAVES_PURE_SHEAR;
        CHECK(wt__waves_model_for(s) == NULL, "no model for circumferential pure shear");
        wt_waves_out *res = (wt_waves_out *)1;
        wt_progress pg;
        wt_progress_init(&pg);
        wt_status st = wt__waves_run(s, &pg, &res);
        CHECK(st == WT_EUNSUPPORTED && res == NULL && pg.err.status == WT_EUNSUPPORTED && pg.err.path[0],
              "wt__waves_run: unsupported combination reported with a path");
    }
    wt__waves_spec_free(s);
    json_decref(d);
}

static void test_errors(void)
{
    /* section and top-level keys */
    {
        json_t *arr = json_array();
        wt_waves_spec *s = NULL;
        wt_error err;
        wt_status st = parse_doc(arr, &s, &err, NULL);
        CHECK(st == WT_EINVAL && !strcmp(err.path, "/waves") && !s, "section not an object (%s)", err.path);
        json_decref(arr);
    }
    E1("unknown key with suggestion", WT_EINVAL, "/waves/r_iner", "r_iner", "1");
    E1("unknown model", WT_EINVAL, "/waves/model", "model", "\"plane_strian\"");
    E1("model not a string", WT_EINVAL, "/waves/model", "model", "3");
    /* geometry */
    E1("r_inner missing", WT_EINVAL, "/waves/r_inner", "r_inner", NULL);
    E1("r_inner negative", WT_ERANGE, "/waves/r_inner", "r_inner", "\"-1 cm\"");
    E1("r_inner wrong unit", WT_EUNIT, "/waves/r_inner", "r_inner", "\"1 s\"");
    E1("r_inner not a quantity", WT_EINVAL, "/waves/r_inner", "r_inner", "true");
    E1("r_outer missing", WT_EINVAL, "/waves/r_outer", "r_outer", NULL);
    E1("r_outer not above r_inner", WT_ERANGE, "/waves/r_outer", "r_outer", "\"0.635 cm\"");
    E1("length on a plane model", WT_EINVAL, "/waves/length", "length", "\"4 in\"");
    E1("footprint on a plane model", WT_EINVAL, "/waves/footprint", "footprint", axi_fp);
    E2("axisymmetric without length", WT_EINVAL, "/waves/length", "model", "\"axisymmetric\"", "footprint", axi_fp);
    E2("acoustic length negative", WT_ERANGE, "/waves/length", "model", "\"acoustic\"", "length", "-0.1");
    E2("axisymmetric without footprint", WT_EINVAL, "/waves/footprint", "model", "\"axisymmetric\"", "length", axi_len);
    E3("footprint not a pair", WT_EINVAL, "/waves/footprint", "model", "\"axisymmetric\"", "length", axi_len, "footprint",
       "[\"1 in\"]");
    E3("footprint too long", WT_ETOOBIG, "/waves/footprint", "model", "\"axisymmetric\"", "length", axi_len, "footprint",
       "[0, 0.01, 0.02]");
    E3("footprint beyond the length", WT_ERANGE, "/waves/footprint/1", "model", "\"axisymmetric\"", "length", axi_len,
       "footprint", "[\"1 in\", \"5 in\"]");
    E3("footprint negative", WT_ERANGE, "/waves/footprint/0", "model", "\"axisymmetric\"", "length", axi_len, "footprint",
       "[\"-1 in\", \"2 in\"]");
    E3("footprint reversed", WT_ERANGE, "/waves/footprint", "model", "\"axisymmetric\"", "length", axi_len, "footprint",
       "[\"2.5 in\", \"1.5 in\"]");
    E3("footprint element not a length", WT_EUNIT, "/waves/footprint/0", "model", "\"axisymmetric\"", "length", axi_len,
       "footprint", "[\"1 Pa\", \"2 in\"]");
    E1("outer unknown", WT_EINVAL, "/waves/outer", "outer", "\"clamped\"");
    /* material */
    E1("material missing", WT_EINVAL, "/waves/material", "material", NULL);
    E1("material not an object", WT_EINVAL, "/waves/material", "material", "[1]");
    E1("material unknown key", WT_EINVAL, "/waves/material/youngs", "material/youngs", "1");
    E1("E missing", WT_EINVAL, "/waves/material/E", "material/E", NULL);
    E1("E zero", WT_ERANGE, "/waves/material/E", "material/E", "0");
    E1("E wrong unit", WT_EUNIT, "/waves/material/E", "material/E", "\"3 m\"");
    E1("density missing", WT_EINVAL, "/waves/material/density", "material/density", NULL);
    E1("density negative", WT_ERANGE, "/waves/material/density", "material/density", "-1");
    E1("poisson missing", WT_EINVAL, "/waves/material/poisson", "material/poisson", NULL);
    E1("poisson 0.5 (incompressible)", WT_ERANGE, "/waves/material/poisson", "material/poisson", "0.5");
    E1("poisson -1", WT_ERANGE, "/waves/material/poisson", "material/poisson", "-1");
    E1("poisson not a number", WT_EINVAL, "/waves/material/poisson", "material/poisson", "\"high\"");
    E1("viscoelastic not an object", WT_EINVAL, "/waves/material/viscoelastic", "material/viscoelastic", "1");
    E1("viscoelastic unknown key", WT_EINVAL, "/waves/material/viscoelastic/tau", "material/viscoelastic",
       "{\"tau\": 1}");
    E1("tau_sigma missing", WT_EINVAL, "/waves/material/viscoelastic/tau_sigma", "material/viscoelastic",
       "{\"tau_epsilon\": \"1 us\"}");
    E1("tau_epsilon missing", WT_EINVAL, "/waves/material/viscoelastic/tau_epsilon", "material/viscoelastic",
       "{\"tau_sigma\": \"1 us\"}");
    E1("tau_epsilon zero", WT_ERANGE, "/waves/material/viscoelastic/tau_epsilon", "material/viscoelastic",
       "{\"tau_sigma\": \"1 us\", \"tau_epsilon\": 0}");
    E1("tau_sigma not above tau_epsilon", WT_ERANGE, "/waves/material/viscoelastic/tau_sigma", "material/viscoelastic",
       "{\"tau_sigma\": \"1 us\", \"tau_epsilon\": \"2 us\"}");
    E1("viscoelastic method unknown", WT_EINVAL, "/waves/material/viscoelastic/method", "material/viscoelastic",
       "{\"tau_sigma\": \"2 us\", \"tau_epsilon\": \"1 us\", \"method\": \"seed\"}");
    E3("viscoelastic acoustic disk", WT_EINVAL, "/waves/material/viscoelastic", "model", "\"acoustic\"", "length",
       "0.0127", "material/viscoelastic", "{\"tau_sigma\": \"2 us\", \"tau_epsilon\": \"1 us\"}");
    E1("tau wrong unit", WT_EUNIT, "/waves/material/viscoelastic/tau_sigma", "material/viscoelastic",
       "{\"tau_sigma\": \"1 m\", \"tau_epsilon\": \"2 us\"}");
    /* load */
    E1("load missing", WT_EINVAL, "/waves/load", "load", NULL);
    E1("load not an object", WT_EINVAL, "/waves/load", "load", "\"pressure\"");
    E1("load unknown key", WT_EINVAL, "/waves/load/amplitud", "load/amplitud", "1");
    E1("kind missing", WT_EINVAL, "/waves/load/kind", "load/kind", NULL);
    E1("kind unknown", WT_EINVAL, "/waves/load/kind", "load/kind", "\"suction\"");
    E1("shear load on plane strain", WT_EINVAL, "/waves/load/kind", "load/kind", "\"shear\"");
    E2("pressure on pure shear", WT_EINVAL, "/waves/load/kind", "model", "\"pure_shear\"", "load/kind", "\"pressure\"");
    E3("acoustic radial velocity", WT_EINVAL, "/waves/load/kind", "model", "\"acoustic\"", "length", "0.0127", "load/kind",
       "\"radial_velocity\"");
    E1("amplitude missing", WT_EINVAL, "/waves/load/amplitude", "load/amplitude", NULL);
    E1("amplitude of the wrong dimension", WT_EUNIT, "/waves/load/amplitude", "load/amplitude", "\"1 m/s\"");
    E2("velocity amplitude in Pa", WT_EUNIT, "/waves/load/amplitude", "load/kind", "\"radial_velocity\"", "load/amplitude",
       "\"1 Pa\"");
    E2("displacement amplitude in s", WT_EUNIT, "/waves/load/amplitude", "load/kind", "\"radial_displacement\"",
       "load/amplitude", "\"1 s\"");
    E1("history missing", WT_EINVAL, "/waves/load/history", "load/history", NULL);
    E1("history not an array", WT_EINVAL, "/waves/load/history", "load/history", "{}");
    E1("history empty", WT_EINVAL, "/waves/load/history", "load/history", "[]");
    E1("history point not a pair", WT_EINVAL, "/waves/load/history/1", "load/history/1", "[1, 2, 3]");
    E1("history point a number", WT_EINVAL, "/waves/load/history/0", "load/history/0", "0");
    E1("history time decreasing", WT_ERANGE, "/waves/load/history/2/0", "load/history/2", "[\"0.5 us\", 1]");
    E1("history time negative", WT_ERANGE, "/waves/load/history/0/0", "load/history/0", "[\"-1 us\", 0]");
    E1("history time wrong unit", WT_EUNIT, "/waves/load/history/1/0", "load/history/1", "[\"1 m\", 1]");
    E1("three equal history times", WT_ERANGE, "/waves/load/history/3/0", "load/history",
       "[[0, 0], [\"1 us\", 1], [\"1 us\", 2], [\"1 us\", 0]]");
    E1("history factor not a number", WT_EINVAL, "/waves/load/history/0/1", "load/history/0", "[0, \"one\"]");
    {
        char *big = malloc(16 * (WT_WAVES_MAX_HISTORY + 2));
        size_t n = 0;
        n += (size_t)sprintf(big + n, "[");
        for (int i = 0; i <= WT_WAVES_MAX_HISTORY; i++) n += (size_t)sprintf(big + n, "%s[%d,1]", i ? "," : "", i);
        sprintf(big + n, "]");
        E1("history over its limit", WT_ETOOBIG, "/waves/load/history", "load/history", big);
        free(big);
    }
    /* stations */
    E1("stations missing", WT_EINVAL, "/waves/stations", "stations", NULL);
    E1("stations empty", WT_EINVAL, "/waves/stations", "stations", "[]");
    {
        char big[64 * 24] = "[";
        for (int i = 0; i <= WT_WAVES_MAX_STATIONS; i++) strcat(big, i ? ",{\"r\":0.01}" : "{\"r\":0.01}");
        strcat(big, "]");
        E1("too many stations", WT_ETOOBIG, "/waves/stations", "stations", big);
    }
    E1("station not an object", WT_EINVAL, "/waves/stations/1", "stations/1", "0.01");
    E1("station unknown key", WT_EINVAL, "/waves/stations/0/radius", "stations/0/radius", "0.01");
    E1("station r missing", WT_EINVAL, "/waves/stations/2/r", "stations/2", "{\"z\": 0}");
    E1("station inside the bore", WT_ERANGE, "/waves/stations/0/r", "stations/0/r", "\"0.5 cm\"");
    E1("station outside the cylinder", WT_ERANGE, "/waves/stations/2/r", "stations/2/r", "\"8 cm\"");
    E1("station r negative", WT_ERANGE, "/waves/stations/0/r", "stations/0/r", "-0.01");
    E3("station beyond the length", WT_ERANGE, "/waves/stations/1/z", "model", "\"acoustic\"", "length", "0.0127",
       "stations/1/z", "\"13 mm\"");
    E1("station theta wrong unit", WT_EUNIT, "/waves/stations/0/theta", "stations/0/theta", "\"1 m\"");
    E1("station z wrong unit", WT_EUNIT, "/waves/stations/0/z", "stations/0/z", "\"1 s\"");
    /* time grid, modes, tolerance, threshold */
    E1("duration missing", WT_EINVAL, "/waves/duration", "duration", NULL);
    E1("duration zero", WT_ERANGE, "/waves/duration", "duration", "0");
    E1("duration wrong unit", WT_EUNIT, "/waves/duration", "duration", "\"60 m\"");
    E1("samples not an integer", WT_EINVAL, "/waves/samples", "samples", "600.5");
    E1("samples one", WT_ERANGE, "/waves/samples", "samples", "1");
    E1("modes of the wrong type", WT_EINVAL, "/waves/modes", "modes", "\"many\"");
    E1("modes wrong length", WT_EINVAL, "/waves/modes", "modes", "[1, 2, 3]");
    E1("modes negative", WT_ERANGE, "/waves/modes", "modes", "-3");
    E1("modes over the cap", WT_ERANGE, "/waves/modes", "modes", "100000");
    E1("modes element not an integer", WT_EINVAL, "/waves/modes/1", "modes", "[0, 2.5]");
    E1("modes element negative", WT_ERANGE, "/waves/modes/0", "modes", "[-1, 20]");
    E1("tolerance zero", WT_ERANGE, "/waves/tolerance", "tolerance", "0");
    E1("tolerance too large", WT_ERANGE, "/waves/tolerance", "tolerance", "0.5");
    E1("threshold negative", WT_ERANGE, "/waves/pressure_threshold", "pressure_threshold", "\"-14 bar\"");
    E1("threshold wrong unit", WT_EUNIT, "/waves/pressure_threshold", "pressure_threshold", "\"14 m\"");
    /* inhomogeneity */
    E1("inhomogeneity not an object", WT_EINVAL, "/waves/inhomogeneity", "inhomogeneity", "[]");
    E1("inhomogeneity unknown key", WT_EINVAL, "/waves/inhomogeneity/radial", "inhomogeneity", "{\"radial\": []}");
    E1("inhomogeneity empty", WT_EINVAL, "/waves/inhomogeneity", "inhomogeneity", "{}");
    E1("both inhomogeneities", WT_EINVAL, "/waves/inhomogeneity/circumferential", "inhomogeneity",
       "{\"radial_segments\": [{\"r_outer\": 0.0762, \"E\": 1e8}], \"circumferential\": {\"E_cos\": [[2, 0.5]]}}");
    E3("radial segments on the acoustic model", WT_EINVAL, "/waves/inhomogeneity/radial_segments", "model",
       "\"acoustic\"", "length", axi_len, "inhomogeneity", "{\"radial_segments\": [{\"r_outer\": 0.0762, \"E\": 1e8}]}");
    E3("circumferential on pure shear", WT_EINVAL, "/waves/inhomogeneity/circumferential", "model", "\"pure_shear\"",
       "load/kind", "\"shear\"", "inhomogeneity", "{\"circumferential\": {\"E_cos\": [[2, 0.5]]}}");
    E1("segments not an array", WT_EINVAL, "/waves/inhomogeneity/radial_segments", "inhomogeneity",
       "{\"radial_segments\": {}}");
    E1("segments empty", WT_EINVAL, "/waves/inhomogeneity/radial_segments", "inhomogeneity", "{\"radial_segments\": []}");
    E1("segment not an object", WT_EINVAL, "/waves/inhomogeneity/radial_segments/0", "inhomogeneity",
       "{\"radial_segments\": [0.0762]}");
    E1("segment unknown key", WT_EINVAL, "/waves/inhomogeneity/radial_segments/0/modulus", "inhomogeneity",
       "{\"radial_segments\": [{\"r_outer\": 0.0762, \"modulus\": 1e8}]}");
    E1("segment r_outer missing", WT_EINVAL, "/waves/inhomogeneity/radial_segments/0/r_outer", "inhomogeneity",
       "{\"radial_segments\": [{\"E\": 1e8}]}");
    E1("segment r_outer inside the bore", WT_ERANGE, "/waves/inhomogeneity/radial_segments/0/r_outer", "inhomogeneity",
       "{\"radial_segments\": [{\"r_outer\": 0.005, \"E\": 1e8}, {\"r_outer\": 0.0762, \"E\": 1e8}]}");
    E1("segment radii not increasing", WT_ERANGE, "/waves/inhomogeneity/radial_segments/1/r_outer", "inhomogeneity",
       "{\"radial_segments\": [{\"r_outer\": 0.02, \"E\": 1e8}, {\"r_outer\": 0.02, \"E\": 1e8}, {\"r_outer\": 0.0762, \"E\": 1e8}]}");
    E1("intermediate segment at r_outer", WT_ERANGE, "/waves/inhomogeneity/radial_segments/0/r_outer", "inhomogeneity",
       "{\"radial_segments\": [{\"r_outer\": 0.0762, \"E\": 1e8}, {\"r_outer\": 0.08, \"E\": 1e8}]}");
    E1("last segment short of r_outer", WT_ERANGE, "/waves/inhomogeneity/radial_segments/1/r_outer", "inhomogeneity",
       "{\"radial_segments\": [{\"r_outer\": 0.02, \"E\": 1e8}, {\"r_outer\": 0.07, \"E\": 1e8}]}");
    E1("segment E missing", WT_EINVAL, "/waves/inhomogeneity/radial_segments/0/E", "inhomogeneity",
       "{\"radial_segments\": [{\"r_outer\": 0.0762}]}");
    E1("segment E negative", WT_ERANGE, "/waves/inhomogeneity/radial_segments/0/E", "inhomogeneity",
       "{\"radial_segments\": [{\"r_outer\": 0.0762, \"E\": -1}]}");
    E1("segment density zero", WT_ERANGE, "/waves/inhomogeneity/radial_segments/0/density", "inhomogeneity",
       "{\"radial_segments\": [{\"r_outer\": 0.0762, \"E\": 1e8, \"density\": 0}]}");
    E1("segment poisson out of range", WT_ERANGE, "/waves/inhomogeneity/radial_segments/0/poisson", "inhomogeneity",
       "{\"radial_segments\": [{\"r_outer\": 0.0762, \"E\": 1e8, \"poisson\": 0.6}]}");
    {
        size_t cap = 48 * (WT_WAVES_MAX_SEGMENTS + 2);
        char *big = malloc(cap);
        size_t n = (size_t)sprintf(big, "{\"radial_segments\": [");
        for (int i = 0; i <= WT_WAVES_MAX_SEGMENTS; i++) n += (size_t)sprintf(big + n, "%s{\"r_outer\":1,\"E\":1}", i ? "," : "");
        sprintf(big + n, "]}");
        E1("too many segments", WT_ETOOBIG, "/waves/inhomogeneity/radial_segments", "inhomogeneity", big);
        free(big);
    }
    E1("circumferential not an object", WT_EINVAL, "/waves/inhomogeneity/circumferential", "inhomogeneity",
       "{\"circumferential\": [2, 0.5]}");
    E1("circumferential unknown key", WT_EINVAL, "/waves/inhomogeneity/circumferential/E_sin", "inhomogeneity",
       "{\"circumferential\": {\"E_sin\": [[2, 0.5]]}}");
    E1("E_cos missing", WT_EINVAL, "/waves/inhomogeneity/circumferential/E_cos", "inhomogeneity",
       "{\"circumferential\": {}}");
    E1("E_cos empty", WT_EINVAL, "/waves/inhomogeneity/circumferential/E_cos", "inhomogeneity",
       "{\"circumferential\": {\"E_cos\": []}}");
    E1("E_cos term not a pair", WT_EINVAL, "/waves/inhomogeneity/circumferential/E_cos/0", "inhomogeneity",
       "{\"circumferential\": {\"E_cos\": [2]}}");
    E1("E_cos n not an integer", WT_EINVAL, "/waves/inhomogeneity/circumferential/E_cos/0/0", "inhomogeneity",
       "{\"circumferential\": {\"E_cos\": [[2.5, 0.5]]}}");
    E1("E_cos n zero", WT_ERANGE, "/waves/inhomogeneity/circumferential/E_cos/0/0", "inhomogeneity",
       "{\"circumferential\": {\"E_cos\": [[0, 0.5]]}}");
    E1("E_cos n repeated", WT_EINVAL, "/waves/inhomogeneity/circumferential/E_cos/1/0", "inhomogeneity",
       "{\"circumferential\": {\"E_cos\": [[2, 0.5], [2, 0.1]]}}");
    E1("E_cos c not a number", WT_EINVAL, "/waves/inhomogeneity/circumferential/E_cos/0/1", "inhomogeneity",
       "{\"circumferential\": {\"E_cos\": [[2, \"half\"]]}}");
    E1("E(theta) not positive", WT_ERANGE, "/waves/inhomogeneity/circumferential/E_cos", "inhomogeneity",
       "{\"circumferential\": {\"E_cos\": [[2, 0.7], [4, -0.4]]}}");
}

static void test_out(void)
{
    json_t *d = base();
    wt_waves_spec *s = parse_ok("base for output", d);
    json_decref(d);
    if (!s) return;
    s->samples = 5;
    wt_waves_out *o = NULL;
    CHECK_STATUS(wt__waves_out_create(s, &o), WT_OK, "out create");
    if (!o) {
        wt__waves_spec_free(s);
        return;
    }
    CHECK(o->n_t == 5 && o->n_stations == 3, "out sizes");
    CHECK_REL(o->t[4], 60e-6, 1e-15, "last time is the duration");
    CHECK_REL(o->t[1], 15e-6, 1e-15, "uniform time grid");
    CHECK(o->stations[1].u[3] == 0 && o->stations[2].tau_rz[4] == 0, "histories zero-filled");
    double *v = NULL;
    CHECK_STATUS(wt__waves_out_add_series(o, 0, "u_dot_mps", &v), WT_OK, "add series");
    CHECK(v && v[2] == 0, "new series zeroed");
    if (v) v[2] = 3.5;
    CHECK_STATUS(wt__waves_out_add_series(o, 3, "x_m", NULL), WT_EINVAL, "add series: bad station index");
    CHECK_STATUS(wt__waves_out_add_series(o, 0, "u_m", NULL), WT_EINVAL, "add series: standard key refused");
    CHECK_STATUS(wt__waves_out_add_series(o, 0, "u_dot_mps", NULL), WT_EINVAL, "add series: duplicate refused");
    CHECK_STATUS(wt__waves_out_add_series(o, 0, "a_very_long_series_name_over_32_bytes", NULL), WT_EINVAL,
                 "add series: key too long");
    CHECK_STATUS(wt__waves_out_add_series(o, 0, "", NULL), WT_EINVAL, "add series: empty key");
    wt_status st = WT_OK;
    for (int k = 1; k < WT_WAVES_MAX_EXTRA && st == WT_OK; k++) {
        char key[16];
        snprintf(key, sizeof key, "s%d_pa", k);
        st = wt__waves_out_add_series(o, 1, key, NULL);
    }
    CHECK_STATUS(st, WT_OK, "add series up to the limit");
    CHECK_STATUS(wt__waves_out_add_series(o, 1, "s8_pa", NULL), WT_OK, "eighth series on station 1");
    CHECK_STATUS(wt__waves_out_add_series(o, 1, "s9_pa", NULL), WT_ETOOBIG, "add series past the limit");
    double hz[] = {6100.0, 18000.0};
    CHECK_STATUS(wt__waves_out_set_frequencies(o, hz, 2), WT_OK, "set frequencies");
    o->stations[2].sigma_tt[1] = NAN;
    o->stations[2].sigma_rr[4] = -0.75;
    wt__waves_modes_init(&o->modes);
    o->modes.radial = 42;
    o->modes.converged = 1;
    o->modes.change_reported = 1; /* change NaN: written null */
    json_t *sec = wt__waves_out_json(o, s);
    CHECK(sec != NULL, "section built");
    if (sec) {
        CHECK(!strcmp(json_string_value(json_object_get(sec, "model")), "plane_strain"), "section model");
        CHECK_REL(json_real_value(json_array_get(json_object_get(sec, "frequencies_hz"), 1)), 18000.0, 0, "frequencies_hz");
        json_t *sts = json_object_get(sec, "stations");
        CHECK(json_array_size(sts) == 3, "three station objects");
        json_t *s0 = json_array_get(sts, 0), *s2 = json_array_get(sts, 2);
        const char *keys[] = {"r_m", "z_m", "theta_rad", "t_s", "u_m", "w_m", "sigma_rr_pa", "sigma_tt_pa", "sigma_zz_pa",
                              "tau_rz_pa"};
        int all = 1;
        for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) all &= json_object_get(s2, keys[k]) != NULL;
        CHECK(all, "every DESIGN.md station key present");
        CHECK_REL(json_real_value(json_object_get(s2, "r_m")), 0.0254, 1e-14, "station r_m");
        CHECK(json_array_size(json_object_get(s2, "t_s")) == 5 && json_array_size(json_object_get(s2, "u_m")) == 5,
              "columns of equal length");
        CHECK(json_is_null(json_array_get(json_object_get(s2, "sigma_tt_pa"), 1)), "non-finite written as null");
        CHECK_REL(json_real_value(json_array_get(json_object_get(s2, "sigma_rr_pa"), 4)), -0.75, 0, "value copied");
        CHECK_REL(json_real_value(json_array_get(json_object_get(s0, "u_dot_mps"), 2)), 3.5, 0, "extra series copied");
        json_t *md = json_object_get(sec, "modes");
        CHECK(json_integer_value(json_object_get(md, "radial")) == 42 && json_is_true(json_object_get(md, "converged")) &&
                  json_is_null(json_object_get(md, "change")),
              "modes written: the count, the flag, a NaN change as null");
        CHECK(json_object_size(md) == 3 && !json_object_get(sec, "peak") && !json_object_get(sec, "rings"),
              "members the model did not set are left out");
    }
    json_decref(sec);
    wt__waves_out_free(o);
    wt__waves_out_free(NULL);
    wt__waves_spec_free(s);
    wt__waves_spec_free(NULL);
}

/* Through the public case API: a waves-only case, its resolved form, an error inside it. */
static void test_case_api(void)
{
    char text[2048];
    snprintf(text, sizeof text, "{\"waves\": %s, \"outputs\": [\"waves\"]}", base_text);
    wt_case *c = NULL;
    wt_error err = {0};
    wt_status st = wt_case_parse(text, strlen(text), &c, &err);
    CHECK_STATUS(st, WT_OK, "waves-only case parses (%s %s)", err.path, err.message);
    if (c) {
        json_t *w = json_object_get(wt_case_resolved(c), "waves");
        CHECK_REL(json_real_value(json_object_get(w, "r_inner")), 0.00635, 1e-14, "resolved case holds waves.r_inner in m");
        CHECK(json_object_get(w, "samples") != NULL, "resolved waves defaults filled");
    }
    wt_case_free(c);
    snprintf(text, sizeof text, "{\"waves\": %s}", base_text);
    char *at = strstr(text, "7.62 cm");
    if (at) memcpy(at, "0.01 m ", 7);
    memcpy(strstr(text, "\"0.635 cm\"}"), "\"0.635 mm\"}", 11);
    c = (wt_case *)1;
    wt_error_clear(&err);
    st = wt_case_parse(text, strlen(text), &c, &err);
    CHECK(st == WT_ERANGE && !strcmp(err.path, "/waves/stations/0/r") && c == NULL,
          "error inside the waves section names its pointer (%s: %s)", err.path, err.message);
    wt_error_clear(&err);
    st = wt_case_parse("{\"waves\": 3}", 12, &c, &err);
    CHECK(st == WT_EINVAL && !strcmp(err.path, "/waves"), "waves must be an object (%s)", err.path);
}

int main(void)
{
    test_case_api();
    test_resolved();
    test_variants();
    test_errors();
    test_out();
    return check_done();
}
