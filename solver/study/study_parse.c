/* study_parse.c - reading and validating a study document (schema/study.schema.json).
 *
 * The base case is parsed as any case; each variable's values and distribution parameters are
 * read in the case's units (their dimension taken from the unit written, checked against the
 * field when the variable is tried on the base case at the ends of its support); the design,
 * responses and analyses are checked field by field. Every error names its field by JSON
 * pointer from the study's root ("/variables/1/distribution/sd"), as case errors do.
 * The retardation analyses are in study_analyses_parse.c.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "parse.h"
#include "study_impl.h"
#include "study_parse.h"

static const char *const design_names[] = {"grid", "random", "lhs", "sobol", "saltelli", NULL};

/* A quantity whose dimension is that of the unit written: a number is SI of any dimension; a
 * string fixes *dim (WT_DIM_COUNT: not fixed yet) or must agree with it. */
wt_status wt__study_parse_any_quantity(wt_parser *p, json_t *v, wt_dim *dim, double *si)
{
    if (json_is_number(v)) {
        *si = json_number_value(v);
        if (!isfinite(*si)) return wt__parser_fail(p, NULL, WT_EINVAL, "must be a finite number");
        return WT_OK;
    }
    if (!json_is_string(v)) return wt__parser_fail(p, NULL, WT_EINVAL, "must be a number or a string with a unit");
    char why[160];
    const char *text = json_string_value(v);
    if (*dim != WT_DIM_COUNT) {
        wt_status s = wt_quantity_parse(text, *dim, si, why, sizeof why);
        return s == WT_OK ? s : wt__parser_fail(p, NULL, s, "%s (the variable's other values are a %s)", why, wt_dim_name(*dim));
    }
    for (int d = 0; d < WT_DIM_COUNT; d++)
        if (wt_quantity_parse(text, (wt_dim)d, si, NULL, 0) == WT_OK) {
            *dim = (wt_dim)d;
            return WT_OK;
        }
    wt_status s = wt_quantity_parse(text, WT_DIM_NONE, si, why, sizeof why);
    return wt__parser_fail(p, NULL, s == WT_OK ? WT_EUNIT : s, "'%s' is not a quantity: %s", text, why);
}

/* A member quantity of obj (required unless dflt is given). */
wt_status wt__study_quantity_member(wt_parser *p, json_t *obj, const char *key, wt_dim *dim, int required, double dflt,
                                 double *out)
{
    json_t *v = json_object_get(obj, key);
    if (!v) {
        *out = dflt;
        return required ? wt__parser_fail(p, key, WT_EINVAL, "is required") : WT_OK;
    }
    wt__parser_push(p, key);
    wt_status s = wt__study_parse_any_quantity(p, v, dim, out);
    wt__parser_pop(p);
    return s;
}

static wt_status parse_values(wt_parser *p, json_t *arr, wt_dim *dim, double **out, size_t *n)
{
    size_t m = json_array_size(arr);
    *out = calloc(m ? m : 1, sizeof **out);
    if (!*out) return wt__parser_fail(p, NULL, WT_ENOMEM, "out of memory");
    *n = m;
    wt_status s = WT_OK;
    for (size_t i = 0; s == WT_OK && i < m; i++) {
        wt__parser_push_index(p, i);
        s = wt__study_parse_any_quantity(p, json_array_get(arr, i), dim, &(*out)[i]);
        wt__parser_pop(p);
    }
    return s;
}

static wt_status parse_range(wt_parser *p, json_t *v, wt_study_var *var, wt_dim *dim)
{
    json_t *range;
    long count = 0;
    wt_status s = wt__parse_array(p, v, "range", WT_P_REQUIRED, 2, 2, &range);
    if (s == WT_OK) s = wt__parse_int(p, v, "count", WT_P_REQUIRED, 1, WT_STUDY_MAX_MEMBERS, 0, &count, NULL);
    double lo = 0, hi = 0;
    if (s == WT_OK) {
        wt__parser_push(p, "range");
        wt__parser_push_index(p, 0);
        s = wt__study_parse_any_quantity(p, json_array_get(range, 0), dim, &lo);
        wt__parser_pop(p);
        wt__parser_push_index(p, 1);
        if (s == WT_OK) s = wt__study_parse_any_quantity(p, json_array_get(range, 1), dim, &hi);
        wt__parser_pop(p);
        wt__parser_pop(p);
    }
    if (s == WT_OK && count == 1 && lo != hi) s = wt__parser_fail(p, "count", WT_ERANGE, "must be >= 2 for a range with two ends");
    if (s != WT_OK) return s;
    var->values = malloc((size_t)count * sizeof *var->values);
    if (!var->values) return wt__parser_fail(p, NULL, WT_ENOMEM, "out of memory");
    var->n_values = (size_t)count;
    for (long i = 0; i < count; i++) var->values[i] = count == 1 ? lo : lo + (hi - lo) * (double)i / (double)(count - 1);
    return WT_OK;
}

static wt_status parse_variable(wt_parser *p, json_t *v, wt_study *st, wt_study_var *var)
{
    static const char *const keys[] = {"path", "values", "range", "count", "distribution", "retardation", NULL};
    wt_status s = json_is_object(v) ? wt__parse_check_keys(p, v, keys) : wt__parser_fail(p, NULL, WT_EINVAL, "must be an object");
    if (s != WT_OK) return s;
    if (json_object_get(v, "retardation")) return wt__study_parse_calibration_var(p, v, st, var);
    s = wt__parse_string(p, v, "path", NULL, var->path, sizeof var->path, NULL);
    if (s == WT_OK && var->path[0] != '/') s = wt__parser_fail(p, "path", WT_EINVAL, "must be a JSON pointer starting with '/'");
    int given = !!json_object_get(v, "values") + !!json_object_get(v, "range") + !!json_object_get(v, "distribution");
    if (s == WT_OK && given != 1) s = wt__parser_fail(p, NULL, WT_EINVAL, "give one of values, range (with count) or distribution");
    if (s == WT_OK && json_object_get(v, "count") && !json_object_get(v, "range"))
        s = wt__parser_fail(p, "count", WT_EINVAL, "goes with a range");
    if (s != WT_OK) return s;
    wt_dim dim = WT_DIM_COUNT;
    json_t *arr;
    if (json_object_get(v, "values")) {
        var->kind = WT_VAR_VALUES;
        s = wt__parse_array(p, v, "values", WT_P_REQUIRED, 1, 1000000, &arr);
        wt__parser_push(p, "values");
        if (s == WT_OK) s = parse_values(p, arr, &dim, &var->values, &var->n_values);
        wt__parser_pop(p);
    } else if (json_object_get(v, "range")) {
        var->kind = WT_VAR_VALUES;
        var->from_range = 1;
        s = parse_range(p, v, var, &dim);
    } else {
        var->kind = WT_VAR_DISTRIBUTION;
        var->n_dims = 1;
        s = wt__study_parse_distribution(p, v, &var->dist, &dim);
    }
    var->dim = dim;
    if (s == WT_OK) s = wt__study_try_variable(p, st, var, dim);
    return s;
}

static wt_status parse_variables(wt_parser *p, json_t *doc, wt_study *st)
{
    json_t *arr;
    wt_status s = wt__parse_array(p, doc, "variables", WT_P_REQUIRED, 1, WT_STUDY_MAX_VARS, &arr);
    if (s != WT_OK) return s;
    wt__parser_push(p, "variables");
    for (size_t j = 0; s == WT_OK && j < json_array_size(arr); j++) {
        wt_study_var *var = &st->vars[j];
        var->first_input = st->n_inputs;
        var->first_dim = st->n_dims;
        wt__parser_push_index(p, j);
        s = parse_variable(p, json_array_get(arr, j), st, var);
        wt__parser_pop(p);
        st->n_vars = j + 1;
        if (s != WT_OK) break;
        size_t cols = var->kind == WT_VAR_CALIBRATION ? 3 : 1;
        for (size_t c = 0; c < cols; c++) {
            static const char *const coef[] = {"alpha", "beta", "gamma"};
            if (var->kind == WT_VAR_CALIBRATION)
                snprintf(st->input_names[st->n_inputs + c], WT_PATH_MAX, "/retardation/reference/%s", coef[c]);
            else
                snprintf(st->input_names[st->n_inputs + c], WT_PATH_MAX, "%s", var->path);
        }
        st->n_inputs += cols;
        st->n_dims += var->n_dims;
    }
    wt__parser_pop(p);
    return s;
}

/* A grid crosses values only: the index of a variable drawn from a distribution, or -1. */
static long grid_misfit(const wt_study *st)
{
    for (size_t j = 0; j < st->n_vars; j++)
        if (st->vars[j].kind != WT_VAR_VALUES) return (long)j;
    return -1;
}

/* Members of the design; the grid crosses every variable's values. */
static wt_status design_size(wt_parser *p, wt_study *st)
{
    double n = 1;
    if (st->design == WT_DESIGN_GRID) {
        for (size_t j = 0; j < st->n_vars; j++) n *= (double)st->vars[j].n_values;
    } else {
        size_t dims = st->design == WT_DESIGN_SALTELLI ? 2 * st->n_dims : st->n_dims;
        if ((st->design == WT_DESIGN_SOBOL || st->design == WT_DESIGN_SALTELLI) && dims > WT_SOBOL_MAX_DIM)
            return wt__parser_fail(p, "kind", WT_EUNSUPPORTED, "the Sobol' sequence has at most %d dimensions; this design needs %zu",
                                  WT_SOBOL_MAX_DIM, dims);
        if (st->design == WT_DESIGN_SALTELLI && st->n_dims == 0)
            return wt__parser_fail(p, "kind", WT_EINVAL, "the saltelli design needs at least one variable with a distribution");
        n = (double)st->samples * (st->design == WT_DESIGN_SALTELLI ? (double)(st->n_dims + 2) : 1.0);
    }
    if (n > (double)WT_STUDY_MAX_MEMBERS)
        return wt__parser_fail(p, st->design == WT_DESIGN_GRID ? "kind" : "samples", WT_ETOOBIG,
                              "the study would have %.0f members; at most %ld are allowed", n, WT_STUDY_MAX_MEMBERS);
    st->size = (size_t)n;
    return WT_OK;
}

static wt_status parse_design(wt_parser *p, json_t *doc, wt_study *st)
{
    static const char *const keys[] = {"kind", "samples", "seed", "scramble", NULL};
    static const char *const scrambles[] = {"none", "digital_shift", NULL};
    json_t *d, *unused;
    wt_status s = wt__parse_enter(p, doc, "design", WT_P_REQUIRED, keys, NULL, &d, &unused);
    if (s != WT_OK) return s;
    int kind = 0;
    long samples = 0, seed = 0;
    s = wt__parse_enum(p, d, "kind", design_names, -1, &kind, NULL);
    st->design = (wt_design_kind)kind;
    if (s == WT_OK && kind != WT_DESIGN_GRID)
        s = wt__parse_int(p, d, "samples", WT_P_REQUIRED, 1, 1000L * WT_STUDY_MAX_MEMBERS, 0, &samples, NULL);
    else if (s == WT_OK && json_object_get(d, "samples"))
        s = wt__parser_fail(p, "samples", WT_EINVAL, "a grid has as many members as its values cross; drop samples");
    if (s == WT_OK) s = wt__parse_int(p, d, "seed", 0, 0, 4294967295L, 1, &seed, NULL);
    st->scramble = 1;
    if (s == WT_OK) s = wt__parse_enum(p, d, "scramble", scrambles, 1, &st->scramble, NULL);
    if (s == WT_OK && json_object_get(d, "scramble") && kind != WT_DESIGN_SOBOL && kind != WT_DESIGN_SALTELLI)
        s = wt__parser_fail(p, "scramble", WT_EINVAL, "only the sobol and saltelli designs are scrambled");
    st->samples = (size_t)samples;
    st->seed = (unsigned long)seed;
    long misfit = s == WT_OK && kind == WT_DESIGN_GRID ? grid_misfit(st) : -1;
    if (s == WT_OK && misfit < 0) s = design_size(p, st);
    wt__parser_pop(p);
    if (misfit >= 0) {
        wt__parser_push(p, "variables");
        wt__parser_push_index(p, (size_t)misfit);
        s = wt__parser_fail(p, st->vars[misfit].kind == WT_VAR_CALIBRATION ? "retardation" : "distribution", WT_EINVAL,
                           "a grid design takes values or a range; draw distributions with random, lhs, sobol or saltelli");
        wt__parser_pop(p);
        wt__parser_pop(p);
    }
    return s;
}

static wt_status parse_response(wt_parser *p, json_t *v, const json_t *outputs, wt_study_response *r)
{
    static const char *const keys[] = {"path", "reduce", NULL};
    static const char *const reduces[] = {"none", "max", "min", "mean", "last", "count", NULL};
    int reduce = 0;
    wt_status s = WT_OK;
    if (json_is_string(v)) {
        snprintf(r->path, sizeof r->path, "%s", json_string_value(v));
    } else if (json_is_object(v)) {
        s = wt__parse_check_keys(p, v, keys);
        if (s == WT_OK) s = wt__parse_string(p, v, "path", NULL, r->path, sizeof r->path, NULL);
        if (s == WT_OK) s = wt__parse_enum(p, v, "reduce", reduces, 0, &reduce, NULL);
    } else {
        s = wt__parser_fail(p, NULL, WT_EINVAL, "must be a JSON pointer into the result or {\"path\", \"reduce\"}");
    }
    if (s != WT_OK) return s;
    r->reduce = (wt_reduce)reduce;
    snprintf(r->name, sizeof r->name, "%s%s%s", r->path, reduce ? ":" : "", reduce ? reduces[reduce] : "");
    if (r->path[0] != '/' || !r->path[1]) return wt__parser_fail(p, NULL, WT_EINVAL, "must be a JSON pointer such as /penetration/depth_m");
    char section[64];
    size_t len = strcspn(r->path + 1, "/");
    snprintf(section, sizeof section, "%.*s", (int)(len < 63 ? len : 63), r->path + 1);
    size_t i;
    json_t *o;
    json_array_foreach(outputs, i, o) if (json_is_string(o) && !strcmp(json_string_value(o), section)) return WT_OK;
    return wt__parser_fail(p, NULL, WT_EINVAL, "the result has no '%s' section: the base case's outputs do not include it", section);
}

static wt_status parse_responses(wt_parser *p, json_t *doc, const wt_case *base, wt_study *st)
{
    json_t *arr;
    wt_status s = wt__parse_array(p, doc, "responses", WT_P_REQUIRED, 1, WT_STUDY_MAX_RESPONSES, &arr);
    if (s != WT_OK) return s;
    const json_t *outputs = json_object_get(wt_case_resolved(base), "outputs");
    wt__parser_push(p, "responses");
    for (size_t k = 0; s == WT_OK && k < json_array_size(arr); k++) {
        wt__parser_push_index(p, k);
        s = parse_response(p, json_array_get(arr, k), outputs, &st->responses[k]);
        wt__parser_pop(p);
        st->n_responses = k + 1;
    }
    wt__parser_pop(p);
    return s;
}

static wt_status parse_base(wt_parser *p, json_t *doc, wt_study *st, wt_case **base)
{
    json_t *b;
    wt_status s = wt__parse_object(p, doc, "base", WT_P_REQUIRED, &b);
    if (s != WT_OK) return s;
    st->base = b;
    wt_error cerr;
    wt_error_clear(&cerr);
    s = wt_case_from_json(b, base, &cerr);
    if (s == WT_OK) st->base_resolved = json_incref(wt_case_resolved(*base));
    if (s != WT_OK) {
        char path[WT_PATH_MAX];
        snprintf(path, sizeof path, "/base%.*s", WT_PATH_MAX - 6, cerr.path);
        return wt_error_set(p->err, s, path, "%s", cerr.message);
    }
    return WT_OK;
}

static wt_status parse_study(wt_parser *p, json_t *doc, wt_study *st)
{
    static const char *const keys[] = {"base", "variables", "design", "responses", "analyses", "keep_results", NULL};
    wt_case *base = NULL;
    wt_status s = json_is_object(doc) ? wt__parse_check_keys(p, doc, keys) : wt__parser_fail(p, NULL, WT_EINVAL, "a study must be an object");
    if (s == WT_OK) s = parse_base(p, doc, st, &base);
    if (s == WT_OK) s = wt__parse_bool(p, doc, "keep_results", 0, &st->keep_results, NULL);
    if (s == WT_OK) s = parse_variables(p, doc, st);
    if (s == WT_OK) s = parse_design(p, doc, st);
    if (s == WT_OK) s = parse_responses(p, doc, base, st);
    if (s == WT_OK) s = wt__study_parse_analyses(p, doc, st);
    wt_case_free(base);
    return s;
}

wt_status wt_study_from_json(json_t *doc, wt_study **out, wt_error *err)
{
    *out = NULL;
    wt_study *st = calloc(1, sizeof *st);
    if (!st) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    st->doc = json_incref(doc);
    wt_parser p;
    wt__parser_init(&p, err);
    wt_status s = parse_study(&p, doc, st);
    if (s != WT_OK) {
        wt_study_free(st);
        return s;
    }
    *out = st;
    return WT_OK;
}

wt_status wt_study_parse(const char *text, size_t len, wt_study **out, wt_error *err)
{
    *out = NULL;
    json_t *doc;
    wt_status s = wt__parse_document(text, len, WT_STUDY_MAX_BYTES, "study", &doc, err);
    if (s != WT_OK) return s;
    s = wt_study_from_json(doc, out, err);
    json_decref(doc);
    return s;
}

void wt_study_free(wt_study *s)
{
    if (!s) return;
    for (size_t j = 0; j < s->n_vars; j++) {
        free(s->vars[j].values);
        free(s->vars[j].dist.values);
        free(s->vars[j].dist.cum);
        json_decref(s->vars[j].cal_reference);
    }
    json_decref(s->base_resolved);
    json_decref(s->doc);
    free(s);
}

json_t *wt_study_document(const wt_study *s) { return s->doc; }
const char *wt_study_design(const wt_study *s) { return design_names[s->design]; }
unsigned long wt_study_seed(const wt_study *s) { return s->seed; }
const char *wt_study_generator(const wt_study *s)
{
    if (s->design != WT_DESIGN_SOBOL && s->design != WT_DESIGN_SALTELLI) return "gsl_rng_mt19937 (two streams a member)";
    return s->scramble ? "gsl_qrng_sobol, random digital shift (splitmix64 of seed and dimension)" : "gsl_qrng_sobol (unscrambled)";
}
size_t wt_study_size(const wt_study *s) { return s->size; }
size_t wt_study_n_inputs(const wt_study *s) { return s->n_inputs; }
const char *wt_study_input_name(const wt_study *s, size_t j) { return j < s->n_inputs ? s->input_names[j] : NULL; }
size_t wt_study_n_responses(const wt_study *s) { return s->n_responses; }
const char *wt_study_response_name(const wt_study *s, size_t k) { return k < s->n_responses ? s->responses[k].name : NULL; }
int wt_study_keeps_results(const wt_study *s) { return s->keep_results; }
