/* mesh_parse.c - the projectile "mesh" member of a case (see mesh_parse.h): inline STL in
 * base64 or vertex and triangle arrays, to a checked wt_mesh in metres and its resolved JSON
 * form. No file is ever opened here. */
#include "mesh_parse.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int b64_value(unsigned char c)
{
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
}

size_t wt_base64_decode(const char *text, size_t n, unsigned char **buf, size_t *len)
{
    *buf = NULL;
    *len = 0;
    unsigned char *out = malloc(n / 4 * 3 + 3);
    if (!out) return n + 1;
    size_t k = 0, pad = 0;
    unsigned acc = 0;
    int bits = 0, in_group = 0;
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)text[i];
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n') continue;
        if (c == '=') {
            pad++;
            if (pad > 2 || in_group < 2) {
                free(out);
                return i + 1;
            }
            continue;
        }
        int v = b64_value(c);
        if (v < 0 || pad) { /* nothing but '=' and blanks after padding */
            free(out);
            return i + 1;
        }
        acc = (acc << 6) | (unsigned)v;
        bits += 6;
        in_group = (in_group + 1) % 4;
        if (bits >= 8) {
            bits -= 8;
            out[k++] = (unsigned char)(acc >> bits);
            acc &= (1u << bits) - 1;
        }
    }
    /* a final group of one character carries no whole byte; padding must complete its group */
    if (in_group == 1 || (pad && (in_group + pad) % 4 != 0)) {
        free(out);
        return n + 1;
    }
    *buf = out;
    *len = k;
    return 0;
}

char *wt_base64_encode(const void *buf, size_t n)
{
    static const char al[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const unsigned char *d = buf;
    char *o = malloc(4 * ((n + 2) / 3) + 1), *q = o;
    if (!o) return NULL;
    for (size_t i = 0; i < n; i += 3) {
        unsigned v = (unsigned)d[i] << 16 | (i + 1 < n ? (unsigned)d[i + 1] << 8 : 0u) | (i + 2 < n ? (unsigned)d[i + 2] : 0u);
        *q++ = al[v >> 18 & 63];
        *q++ = al[v >> 12 & 63];
        *q++ = i + 1 < n ? al[v >> 6 & 63] : '=';
        *q++ = i + 2 < n ? al[v & 63] : '=';
    }
    *q = 0;
    return o;
}

static wt_status read_arrays(wt_parser *p, json_t *m, double scale, wt_mesh **out)
{
    json_t *va, *ta;
    wt_status s = wt__parse_array(p, m, "vertices", WT_P_REQUIRED, 4, 3 * (size_t)WT_MESH_MAX_TRIANGLES, &va);
    if (s == WT_OK) s = wt__parse_array(p, m, "triangles", WT_P_REQUIRED, 4, WT_MESH_MAX_TRIANGLES, &ta);
    if (s != WT_OK) return s;
    size_t nv = json_array_size(va), nt = json_array_size(ta);
    double (*v)[3] = malloc(nv * sizeof *v);
    unsigned (*t)[3] = malloc(nt * sizeof *t);
    if (!v || !t) {
        free(v);
        free(t);
        return wt__parser_fail(p, NULL, WT_ENOMEM, "out of memory");
    }
    wt__parser_push(p, "vertices");
    for (size_t i = 0; i < nv && s == WT_OK; i++) {
        json_t *e = json_array_get(va, i);
        wt__parser_push_index(p, i);
        if (!json_is_array(e) || json_array_size(e) != 3)
            s = wt__parser_fail(p, NULL, WT_EINVAL, "must be an array of three numbers [x, y, z]");
        for (size_t k = 0; k < 3 && s == WT_OK; k++) {
            json_t *x = json_array_get(e, k);
            if (!json_is_number(x) || !isfinite(json_number_value(x))) {
                wt__parser_push_index(p, k);
                s = wt__parser_fail(p, NULL, WT_EINVAL, "must be a finite number");
                wt__parser_pop(p);
            } else {
                v[i][k] = json_number_value(x);
            }
        }
        wt__parser_pop(p);
    }
    wt__parser_pop(p);
    wt__parser_push(p, "triangles");
    for (size_t i = 0; i < nt && s == WT_OK; i++) {
        json_t *e = json_array_get(ta, i);
        wt__parser_push_index(p, i);
        if (!json_is_array(e) || json_array_size(e) != 3)
            s = wt__parser_fail(p, NULL, WT_EINVAL, "must be an array of three vertex indices [i, j, k]");
        for (size_t k = 0; k < 3 && s == WT_OK; k++) {
            json_t *x = json_array_get(e, k);
            if (!json_is_integer(x) || json_integer_value(x) < 0 || (size_t)json_integer_value(x) >= nv) {
                wt__parser_push_index(p, k);
                s = wt__parser_fail(p, NULL, WT_EINVAL, "must be a vertex index from 0 to %zu", nv - 1);
                wt__parser_pop(p);
            } else {
                t[i][k] = (unsigned)json_integer_value(x);
            }
        }
        wt__parser_pop(p);
    }
    wt__parser_pop(p);
    if (s == WT_OK) s = wt_mesh_create(nv, (const double (*)[3])v, nt, (const unsigned (*)[3])t, scale, out, p->err);
    free(v);
    free(t);
    return s;
}

static json_t *resolved(const wt_mesh *m)
{
    json_t *r = json_object(), *va = json_array(), *ta = json_array();
    for (size_t i = 0; i < m->n_vertices; i++)
        json_array_append_new(va, json_pack("[fff]", m->vertices[i][0], m->vertices[i][1], m->vertices[i][2]));
    for (size_t i = 0; i < m->n_triangles; i++)
        json_array_append_new(ta, json_pack("[III]", (json_int_t)m->triangles[i][0], (json_int_t)m->triangles[i][1],
                                            (json_int_t)m->triangles[i][2]));
    json_object_set_new(r, "vertices", va);
    json_object_set_new(r, "triangles", ta);
    json_object_set_new(r, "unit", json_string("m"));
    return r;
}

wt_status wt__mesh_parse(wt_parser *p, json_t *obj, const char *key, wt_mesh **out, json_t *res)
{
    static const char *const keys[] = {"stl_base64", "vertices", "triangles", "unit", NULL};
    *out = NULL;
    json_t *m;
    wt_status s = wt__parse_object(p, obj, key, WT_P_REQUIRED, &m);
    if (s != WT_OK) return s;
    wt__parser_push(p, key);
    s = wt__parse_check_keys(p, m, keys);
    char unit[32];
    double scale = 1;
    if (s == WT_OK) s = wt__parse_string(p, m, "unit", "m", unit, sizeof unit, NULL);
    if (s == WT_OK) {
        char why[160];
        wt_status us = wt_unit_factor(unit, WT_DIM_LENGTH, &scale, why, sizeof why);
        if (us != WT_OK) s = wt__parser_fail(p, "unit", us, "%s", why);
    }
    json_t *b64 = json_object_get(m, "stl_base64");
    int arrays = json_object_get(m, "vertices") || json_object_get(m, "triangles");
    if (s == WT_OK && b64 && arrays)
        s = wt__parser_fail(p, "stl_base64", WT_EINVAL, "give either stl_base64 or vertices and triangles, not both");
    if (s == WT_OK && !b64 && !arrays)
        s = wt__parser_fail(p, NULL, WT_EINVAL, "needs stl_base64, or vertices and triangles");
    if (s == WT_OK && b64) {
        if (!json_is_string(b64)) {
            s = wt__parser_fail(p, "stl_base64", WT_EINVAL, "must be a string (base64 of an STL file)");
        } else {
            unsigned char *stl;
            size_t len, bad = wt_base64_decode(json_string_value(b64), json_string_length(b64), &stl, &len);
            if (bad)
                s = wt__parser_fail(p, "stl_base64", WT_EPARSE, "is not valid base64 (at character %zu)", bad);
            else
                s = wt_mesh_from_stl(stl, len, scale, out, p->err);
            free(stl);
        }
    } else if (s == WT_OK) {
        s = read_arrays(p, m, scale, out);
    }
    wt__parser_pop(p);
    if (s != WT_OK) {
        wt_mesh_free(*out);
        *out = NULL;
        return s;
    }
    if (res) json_object_set_new(res, key, resolved(*out));
    return WT_OK;
}
