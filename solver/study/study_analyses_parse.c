/* study_analyses_parse.c - the "analyses" of a study document: statistics, probability, v50,
 * sobol and correlation, each checked against the study's responses, inputs and design.
 */
#include <math.h>
#include <string.h>

#include "study_parse.h"

static const char *const kinds[] = {"statistics", "probability", "v50", "sobol", "correlation", NULL};

/* The response named by key (its path or column name); required unless optional. */
static wt_status response_ref(wt_parser *p, json_t *a, const wt_study *st, int optional, long *out)
{
    char name[WT_PATH_MAX];
    *out = -1;
    if (optional && !json_object_get(a, "response")) return WT_OK;
    wt_status s = wt__parse_string(p, a, "response", NULL, name, sizeof name, NULL);
    for (size_t k = 0; s == WT_OK && k < st->n_responses; k++)
        if (!strcmp(name, st->responses[k].name) || !strcmp(name, st->responses[k].path)) {
            *out = (long)k;
            return WT_OK;
        }
    return s == WT_OK ? wt__parser_fail(p, "response", WT_EINVAL, "'%s' is not one of the study's responses", name) : s;
}

/* The event: "equals" (a text or number), "above" or "below" (a threshold), or for v50 the
 * list "perforated" (default ["perforated"]). */
static wt_status parse_event(wt_parser *p, json_t *a, wt_analysis_spec *an, const char *list_key)
{
    json_t *eq = json_object_get(a, "equals"), *list = list_key ? json_object_get(a, list_key) : NULL;
    const char *thr = json_object_get(a, "above") ? "above" : json_object_get(a, "below") ? "below" : NULL;
    if (!!eq + !!thr + !!list > 1) return wt__parser_fail(p, NULL, WT_EINVAL, "give one of equals, above, below%s%s", list_key ? " or " : "", list_key ? list_key : "");
    if (thr) {
        wt_dim dim = WT_DIM_COUNT;
        an->has_threshold = 1;
        an->below = thr[0] == 'b';
        return wt__study_quantity_member(p, a, thr, &dim, 1, 0, &an->threshold);
    }
    if (eq && json_is_number(eq)) {
        an->has_threshold = 2; /* equality with a number */
        an->threshold = json_number_value(eq);
        return WT_OK;
    }
    if (eq && json_is_string(eq)) {
        snprintf(an->texts[0], WT_STUDY_TEXT_MAX, "%s", json_string_value(eq));
        an->n_texts = 1;
        return WT_OK;
    }
    if (eq) return wt__parser_fail(p, "equals", WT_EINVAL, "must be a text or a number");
    if (!list_key) return wt__parser_fail(p, "equals", WT_EINVAL, "give equals, above or below");
    if (!list) {
        snprintf(an->texts[0], WT_STUDY_TEXT_MAX, "perforated");
        an->n_texts = 1;
        return WT_OK;
    }
    wt_status s = wt__parse_array(p, a, list_key, 0, 1, 8, &list);
    for (size_t i = 0; s == WT_OK && i < json_array_size(list); i++) {
        json_t *v = json_array_get(list, i);
        if (!json_is_string(v)) return wt__parser_fail(p, list_key, WT_EINVAL, "must be a list of texts (outcomes)");
        snprintf(an->texts[i], WT_STUDY_TEXT_MAX, "%s", json_string_value(v));
        an->n_texts = i + 1;
    }
    return s;
}

static wt_status parse_statistics(wt_parser *p, json_t *a, const wt_study *st, wt_analysis_spec *an)
{
    static const double dflt[] = {0.05, 0.25, 0.5, 0.75, 0.95};
    json_t *q;
    wt_status s = wt__parse_check_keys(p, a, (const char *const[]){"kind", "response", "quantiles", "bins", NULL});
    if (s == WT_OK) s = response_ref(p, a, st, 1, &an->response);
    if (s == WT_OK) s = wt__parse_int(p, a, "bins", 0, 1, 1000, 20, &an->bins, NULL);
    if (s == WT_OK) s = wt__parse_array(p, a, "quantiles", 0, 1, 16, &q);
    if (s != WT_OK) return s;
    an->n_quantiles = q ? json_array_size(q) : 5;
    for (size_t i = 0; i < an->n_quantiles; i++) {
        double v = q ? json_number_value(json_array_get(q, i)) : dflt[i];
        if (q && (!json_is_number(json_array_get(q, i)) || !(v >= 0 && v <= 1)))
            return wt__parser_fail(p, "quantiles", WT_ERANGE, "element %zu must be a number in [0, 1]", i);
        an->quantiles[i] = v;
    }
    return WT_OK;
}

static wt_status parse_v50(wt_parser *p, json_t *a, const wt_study *st, wt_analysis_spec *an)
{
    static const char *const links[] = {"probit", "logit", NULL};
    char var[WT_PATH_MAX];
    wt_status s = wt__parse_check_keys(p, a, (const char *const[]){"kind", "response", "perforated", "equals", "above", "below", "variable", "link", NULL});
    if (s == WT_OK) s = response_ref(p, a, st, 0, &an->response);
    if (s == WT_OK) s = parse_event(p, a, an, "perforated");
    if (s == WT_OK) s = wt__parse_enum(p, a, "link", links, 0, &an->logit, NULL);
    if (s == WT_OK) s = wt__parse_string(p, a, "variable", "/impact/velocity", var, sizeof var, NULL);
    if (s != WT_OK) return s;
    for (size_t j = 0; j < st->n_inputs; j++)
        if (!strcmp(st->input_names[j], var)) {
            an->input = (long)j;
            return WT_OK;
        }
    return wt__parser_fail(p, "variable", WT_EINVAL, "'%s' is not one of the study's variables", var);
}

static wt_status parse_analysis(wt_parser *p, json_t *a, const wt_study *st, wt_analysis_spec *an)
{
    static const char *const interval[] = {"wilson", "clopper_pearson", NULL};
    int kind = 0;
    wt_status s = json_is_object(a) ? wt__parse_enum(p, a, "kind", kinds, -1, &kind, NULL) : wt__parser_fail(p, NULL, WT_EINVAL, "must be an object");
    if (s != WT_OK) return s;
    an->kind = (wt_analysis_kind)kind;
    switch (an->kind) {
    case WT_AN_STATISTICS: return parse_statistics(p, a, st, an);
    case WT_AN_PROBABILITY:
        s = wt__parse_check_keys(p, a, (const char *const[]){"kind", "response", "equals", "above", "below", "interval", NULL});
        if (s == WT_OK) s = response_ref(p, a, st, 0, &an->response);
        if (s == WT_OK) s = parse_event(p, a, an, NULL);
        if (s == WT_OK) s = wt__parse_enum(p, a, "interval", interval, 0, &an->clopper_pearson, NULL);
        return s;
    case WT_AN_V50: return parse_v50(p, a, st, an);
    case WT_AN_SOBOL:
        s = wt__parse_check_keys(p, a, (const char *const[]){"kind", "response", "bootstrap", NULL});
        if (s == WT_OK) s = response_ref(p, a, st, 0, &an->response);
        if (s == WT_OK) s = wt__parse_int(p, a, "bootstrap", 0, 10, 100000, 500, &an->bootstrap, NULL);
        if (s == WT_OK && st->design != WT_DESIGN_SALTELLI)
            s = wt__parser_fail(p, "kind", WT_EINVAL, "Sobol' indices need the saltelli design (/design/kind)");
        return s;
    case WT_AN_CORRELATION:
        s = wt__parse_check_keys(p, a, (const char *const[]){"kind", "response", NULL});
        if (s == WT_OK) s = response_ref(p, a, st, 1, &an->response);
        return s;
    }
    return s;
}

wt_status wt__study_parse_analyses(wt_parser *p, json_t *doc, wt_study *st)
{
    json_t *arr;
    wt_status s = wt__parse_array(p, doc, "analyses", 0, 0, WT_STUDY_MAX_ANALYSES, &arr);
    if (s != WT_OK || !arr) return s;
    wt__parser_push(p, "analyses");
    for (size_t k = 0; s == WT_OK && k < json_array_size(arr); k++) {
        wt__parser_push_index(p, k);
        s = parse_analysis(p, json_array_get(arr, k), st, &st->analyses[k]);
        wt__parser_pop(p);
        st->n_analyses = k + 1;
    }
    wt__parser_pop(p);
    return s;
}
