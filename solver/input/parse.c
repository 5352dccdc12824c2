/* parse.c - field readers for case documents, with JSON-pointer error paths (see parse.h). */
#include "parse.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void wt__parser_init(wt_parser *p, wt_error *err)
{
    memset(p, 0, sizeof *p);
    p->err = err;
}

static void append(wt_parser *p, const char *s)
{
    for (; *s && p->len + 2 < sizeof p->path; s++) {
        if (*s == '~' || *s == '/') {
            if (p->len + 3 >= sizeof p->path) break;
            p->path[p->len++] = '~';
            p->path[p->len++] = *s == '~' ? '0' : '1';
        } else {
            p->path[p->len++] = *s;
        }
    }
    p->path[p->len] = 0;
}

void wt__parser_push(wt_parser *p, const char *key)
{
    if (p->depth < (int)(sizeof p->stack / sizeof p->stack[0])) p->stack[p->depth] = p->len;
    p->depth++;
    if (p->len + 2 < sizeof p->path) {
        p->path[p->len++] = '/';
        p->path[p->len] = 0;
    }
    append(p, key);
}

void wt__parser_push_index(wt_parser *p, size_t i)
{
    char buf[24];
    snprintf(buf, sizeof buf, "%zu", i);
    wt__parser_push(p, buf);
}

void wt__parser_pop(wt_parser *p)
{
    if (p->depth <= 0) return;
    p->depth--;
    if (p->depth < (int)(sizeof p->stack / sizeof p->stack[0])) {
        p->len = p->stack[p->depth];
        p->path[p->len] = 0;
    }
}

static wt_status vfail(wt_parser *p, const char *key, wt_status s, const char *fmt, va_list ap)
{
    if (!p->err || p->err->status != WT_OK) return s;
    if (key) wt__parser_push(p, key);
    wt_error_vset(p->err, s, p->path, fmt, ap);
    if (key) wt__parser_pop(p);
    return s;
}

wt_status wt__parser_fail(wt_parser *p, const char *key, wt_status s, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfail(p, key, s, fmt, ap);
    va_end(ap);
    return s;
}

static size_t edit_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > 63 || lb > 63) return 64;
    size_t row[64];
    for (size_t j = 0; j <= lb; j++) row[j] = j;
    for (size_t i = 1; i <= la; i++) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= lb; j++) {
            size_t up = row[j];
            size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            size_t best = diag + cost;
            if (row[j] + 1 < best) best = row[j] + 1;
            if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
            row[j] = best;
            diag = up;
        }
    }
    return row[lb];
}

const char *wt__parse_suggest(const char *word, const char *const *cands)
{
    const char *best = NULL;
    size_t best_d = (size_t)-1;
    size_t limit = strlen(word) / 3 + 1;
    if (limit > 3) limit = 3;
    for (; *cands; cands++) {
        size_t d = edit_distance(word, *cands);
        if (d < best_d) {
            best_d = d;
            best = *cands;
        }
    }
    return best_d <= limit ? best : NULL;
}

wt_status wt__parse_check_keys(wt_parser *p, json_t *obj, const char *const *allowed)
{
    if (!json_is_object(obj)) return wt__parser_fail(p, NULL, WT_EINVAL, "must be an object");
    const char *key;
    json_t *v;
    json_object_foreach(obj, key, v) {
        int known = 0;
        for (const char *const *a = allowed; *a; a++)
            if (strcmp(*a, key) == 0) {
                known = 1;
                break;
            }
        if (known) continue;
        const char *near = wt__parse_suggest(key, allowed);
        if (near) return wt__parser_fail(p, key, WT_EINVAL, "unknown field '%s' (did you mean '%s'?)", key, near);
        return wt__parser_fail(p, key, WT_EINVAL, "unknown field '%s'", key);
    }
    return WT_OK;
}

wt_status wt__parse_enter(wt_parser *p, json_t *obj, const char *key, unsigned flags, const char *const *allowed,
                         json_t *res, json_t **sub, json_t **res_sub)
{
    *res_sub = NULL;
    wt_status s = wt__parse_object(p, obj, key, flags, sub);
    if (s != WT_OK) return s;
    if (res) {
        *res_sub = json_object();
        if (!*res_sub) return wt__parser_fail(p, key, WT_ENOMEM, "out of memory");
        json_object_set_new(res, key, *res_sub);
    }
    wt__parser_push(p, key);
    if (*sub && (s = wt__parse_check_keys(p, *sub, allowed)) != WT_OK) wt__parser_pop(p);
    return s;
}

void wt__res_real(json_t *res, const char *key, double v)
{
    if (res && isfinite(v)) json_object_set_new(res, key, json_real(v));
}

void wt__res_quantity(json_t *res, const char *key, wt_dim dim, double v)
{
    if (dim != WT_DIM_ANGLE) {
        wt__res_real(res, key, v);
        return;
    }
    if (!res || !isfinite(v)) return;
    char num[40], text[48];
    wt_format_real(num, sizeof num, v);
    snprintf(text, sizeof text, "%s rad", num);
    json_object_set_new(res, key, json_string(text));
}

void wt__res_vec3(json_t *res, const char *key, const double v[3])
{
    if (!res) return;
    json_object_set_new(res, key, json_pack("[fff]", v[0], v[1], v[2]));
}

static const char *example_unit(wt_dim dim)
{
    switch (dim) {
    case WT_DIM_LENGTH: return "\"0.25 in\"";
    case WT_DIM_VELOCITY: return "\"1170 ft/s\"";
    case WT_DIM_MASS: return "\"1.04 g\"";
    case WT_DIM_DENSITY: return "\"8.0 g/cm3\"";
    case WT_DIM_PRESSURE: return "\"4.5e4 psi\"";
    case WT_DIM_VISCOSITY: return "\"0.1 poise\"";
    case WT_DIM_ANGLE: return "\"30 deg\"";
    case WT_DIM_TIME: return "\"10 us\"";
    default: return NULL;
    }
}

static wt_status check_flags(wt_parser *p, const char *key, double v, unsigned flags)
{
    if ((flags & WT_P_POSITIVE) && !(v > 0)) return wt__parser_fail(p, key, WT_ERANGE, "must be greater than zero");
    if ((flags & WT_P_NONNEG) && !(v >= 0)) return wt__parser_fail(p, key, WT_ERANGE, "must not be negative");
    if ((flags & WT_P_FRACTION) && !(v >= 0 && v <= 1))
        return wt__parser_fail(p, key, WT_ERANGE, "must be between 0 and 1");
    return WT_OK;
}

static wt_status read_quantity(wt_parser *p, const char *key, json_t *v, wt_dim dim, unsigned flags, double *out)
{
    double x;
    if (json_is_integer(v) || json_is_real(v)) {
        x = json_number_value(v);
        if (!isfinite(x)) return wt__parser_fail(p, key, WT_ERANGE, "must be a finite number");
        /* a bare number would be radians, which nobody means by "yaw": 2 is not 2 deg */
        if (dim == WT_DIM_ANGLE)
            return wt__parser_fail(p, key, WT_EUNIT, "an angle needs its unit: write \"%g deg\" (or \"%g rad\" for "
                                  "%.4g deg)", x, x, x * 180.0 / M_PI);
    } else if (json_is_string(v)) {
        char why[160];
        wt_status s = wt_quantity_parse(json_string_value(v), dim, &x, why, sizeof why);
        if (s != WT_OK) return wt__parser_fail(p, key, s, "%s", why);
    } else {
        const char *ex = example_unit(dim);
        if (dim == WT_DIM_NONE) return wt__parser_fail(p, key, WT_EINVAL, "must be a number");
        return wt__parser_fail(p, key, WT_EINVAL, "must be a %s: a number in %s or a string with a unit%s%s",
                              wt_dim_name(dim), wt_dim_si_unit(dim), ex ? " such as " : "", ex ? ex : "");
    }
    wt_status s = check_flags(p, key, x, flags);
    if (s != WT_OK) return s;
    *out = x;
    return WT_OK;
}

wt_status wt__parse_quantity(wt_parser *p, json_t *obj, const char *key, wt_dim dim, unsigned flags,
                            double dflt, double *out, json_t *res)
{
    json_t *v = json_object_get(obj, key);
    if (!v) {
        if (flags & WT_P_REQUIRED) return wt__parser_fail(p, key, WT_EINVAL, "is required");
        *out = dflt;
        wt__res_quantity(res, key, dim, dflt);
        return WT_OK;
    }
    wt_status s = read_quantity(p, key, v, dim, flags, out);
    if (s == WT_OK) wt__res_quantity(res, key, dim, *out);
    return s;
}

wt_status wt__parse_quantity_value(wt_parser *p, json_t *v, wt_dim dim, unsigned flags, double *out)
{
    return read_quantity(p, NULL, v, dim, flags, out);
}

wt_status wt__parse_int(wt_parser *p, json_t *obj, const char *key, unsigned flags, long lo, long hi,
                       long dflt, long *out, json_t *res)
{
    json_t *v = json_object_get(obj, key);
    if (!v) {
        if (flags & WT_P_REQUIRED) return wt__parser_fail(p, key, WT_EINVAL, "is required");
        *out = dflt;
        if (res) json_object_set_new(res, key, json_integer(dflt));
        return WT_OK;
    }
    if (!json_is_integer(v)) return wt__parser_fail(p, key, WT_EINVAL, "must be an integer");
    json_int_t x = json_integer_value(v);
    if (x < lo || x > hi) return wt__parser_fail(p, key, WT_ERANGE, "must be between %ld and %ld", lo, hi);
    *out = (long)x;
    if (res) json_object_set_new(res, key, json_integer(x));
    return WT_OK;
}

static void join_names(char *buf, size_t n, const char *const *names)
{
    size_t used = 0;
    buf[0] = 0;
    for (const char *const *a = names; *a && used + 1 < n; a++) {
        int w = snprintf(buf + used, n - used, "%s'%s'", a == names ? "" : ", ", *a);
        if (w < 0) break;
        used += (size_t)w;
    }
}

wt_status wt__parse_enum(wt_parser *p, json_t *obj, const char *key, const char *const *names, int dflt,
                        int *out, json_t *res)
{
    json_t *v = json_object_get(obj, key);
    if (!v) {
        if (dflt < 0) return wt__parser_fail(p, key, WT_EINVAL, "is required");
        *out = dflt;
        if (res) json_object_set_new(res, key, json_string(names[dflt]));
        return WT_OK;
    }
    char list[400];
    join_names(list, sizeof list, names);
    if (!json_is_string(v)) return wt__parser_fail(p, key, WT_EINVAL, "must be one of %s", list);
    const char *s = json_string_value(v);
    for (int i = 0; names[i]; i++)
        if (strcmp(names[i], s) == 0) {
            *out = i;
            if (res) json_object_set_new(res, key, json_string(names[i]));
            return WT_OK;
        }
    const char *near = wt__parse_suggest(s, names);
    if (near) return wt__parser_fail(p, key, WT_EINVAL, "unknown value '%s' (did you mean '%s'?)", s, near);
    return wt__parser_fail(p, key, WT_EINVAL, "unknown value '%s': must be one of %s", s, list);
}

wt_status wt__parse_string(wt_parser *p, json_t *obj, const char *key, const char *dflt, char *out,
                          size_t outsz, json_t *res)
{
    json_t *v = json_object_get(obj, key);
    const char *s;
    if (!v) {
        if (!dflt) return wt__parser_fail(p, key, WT_EINVAL, "is required");
        s = dflt;
    } else {
        if (!json_is_string(v)) return wt__parser_fail(p, key, WT_EINVAL, "must be a string");
        s = json_string_value(v);
        if (strlen(s) >= outsz) return wt__parser_fail(p, key, WT_ETOOBIG, "is longer than %zu bytes", outsz - 1);
        if (memchr(s, 0, json_string_length(v)) != NULL)
            return wt__parser_fail(p, key, WT_EINVAL, "must not contain NUL");
    }
    snprintf(out, outsz, "%s", s);
    if (res) json_object_set_new(res, key, json_string(out));
    return WT_OK;
}

wt_status wt__parse_bool(wt_parser *p, json_t *obj, const char *key, int dflt, int *out, json_t *res)
{
    json_t *v = json_object_get(obj, key);
    if (!v) {
        if (dflt < 0) return wt__parser_fail(p, key, WT_EINVAL, "is required");
        *out = dflt;
    } else {
        if (!json_is_boolean(v)) return wt__parser_fail(p, key, WT_EINVAL, "must be true or false");
        *out = json_is_true(v);
    }
    if (res) json_object_set_new(res, key, json_boolean(*out));
    return WT_OK;
}

wt_status wt__parse_vec3(wt_parser *p, json_t *obj, const char *key, wt_dim dim, unsigned flags,
                        const double *dflt, double out[3], json_t *res)
{
    json_t *v = json_object_get(obj, key);
    if (!v) {
        if (!dflt) return wt__parser_fail(p, key, WT_EINVAL, "is required");
        memcpy(out, dflt, 3 * sizeof out[0]);
        wt__res_vec3(res, key, out);
        return WT_OK;
    }
    if (!json_is_array(v) || json_array_size(v) != 3)
        return wt__parser_fail(p, key, WT_EINVAL, "must be an array of three %ss", dim == WT_DIM_NONE ? "number" : wt_dim_name(dim));
    wt__parser_push(p, key);
    for (size_t i = 0; i < 3; i++) {
        wt__parser_push_index(p, i);
        wt_status s = read_quantity(p, NULL, json_array_get(v, i), dim, 0, &out[i]);
        wt__parser_pop(p);
        if (s != WT_OK) {
            wt__parser_pop(p);
            return s;
        }
    }
    wt__parser_pop(p);
    if (flags & WT_P_UNIT_VECTOR) {
        double n = sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
        if (!(n > 0) || !isfinite(n)) return wt__parser_fail(p, key, WT_ERANGE, "must not be the zero vector");
        /* a vector of unit length to the 15 digits of the resolved case is kept as given, so
         * that the resolved case parses to itself (dividing again moves the last digit) */
        if (fabs(n - 1) > WT__UNIT_TOL)
            for (int i = 0; i < 3; i++) out[i] /= n;
    }
    wt__res_vec3(res, key, out);
    return WT_OK;
}

wt_status wt__parse_array(wt_parser *p, json_t *obj, const char *key, unsigned flags, size_t min,
                         size_t max, json_t **arr)
{
    json_t *v = json_object_get(obj, key);
    *arr = NULL;
    if (!v) {
        if (flags & WT_P_REQUIRED) return wt__parser_fail(p, key, WT_EINVAL, "is required");
        return WT_OK;
    }
    if (!json_is_array(v)) return wt__parser_fail(p, key, WT_EINVAL, "must be an array");
    size_t n = json_array_size(v);
    if (n < min) return wt__parser_fail(p, key, WT_EINVAL, "must have at least %zu element%s", min, min == 1 ? "" : "s");
    if (n > max) return wt__parser_fail(p, key, WT_ETOOBIG, "must have at most %zu elements", max);
    *arr = v;
    return WT_OK;
}

wt_status wt__parse_object(wt_parser *p, json_t *obj, const char *key, unsigned flags, json_t **sub)
{
    json_t *v = json_object_get(obj, key);
    *sub = NULL;
    if (!v) {
        if (flags & WT_P_REQUIRED) return wt__parser_fail(p, key, WT_EINVAL, "is required");
        return WT_OK;
    }
    if (!json_is_object(v)) return wt__parser_fail(p, key, WT_EINVAL, "must be an object");
    *sub = v;
    return WT_OK;
}

wt_status wt__parse_document(const char *text, size_t len, size_t max, const char *what, json_t **doc, wt_error *err)
{
    *doc = NULL;
    if (len > max) return wt_error_set(err, WT_ETOOBIG, "", "the %s is %zu bytes, over the limit of %zu", what, len, max);
    json_error_t je;
    *doc = json_loadb(text, len, JSON_REJECT_DUPLICATES, &je);
    if (!*doc) return wt_error_set(err, WT_EJSON, "", "malformed JSON at line %d column %d: %s", je.line, je.column, je.text);
    return WT_OK;
}
