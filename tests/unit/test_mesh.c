/* test_mesh.c - triangulated meshes: STL reading (binary, ASCII) and writing, welding, the
 * validity checks with each of their errors, the divergence-theorem moments against closed
 * forms (cube, right tetrahedron), and the case-document reader (base64 STL or vertex arrays). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include <wt/mesh.h>
#include "mesh_parse.h"

/* unit cube [0,1]^3, outward (counter-clockwise seen from outside) */
static const double cube_v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
static const unsigned cube_t[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                                       {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};

/* right tetrahedron (0,0,0), (a,0,0), (0,b,0), (0,0,c) */
static void tetra(double a, double b, double c, double v[4][3], unsigned t[4][3])
{
    double vv[4][3] = {{0, 0, 0}, {a, 0, 0}, {0, b, 0}, {0, 0, c}};
    unsigned tt[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    memcpy(v, vv, sizeof vv);
    memcpy(t, tt, sizeof tt);
}

static wt_status make(size_t nv, const double (*v)[3], size_t nt, const unsigned (*t)[3], wt_mesh **m, wt_error *e)
{
    memset(e, 0, sizeof *e);
    return wt_mesh_create(nv, v, nt, t, 1.0, m, e);
}

static void expect(wt_status got, wt_status want, const wt_error *e, const char *needle, const char *what)
{
    CHECK(got == want && strstr(e->message, needle) && strcmp(e->path, want == WT_ENOMEM ? "" : "/projectile/mesh") == 0,
          "%s -> %s \"...%s...\" (got %s: %s)", what, wt_status_code(want), needle, wt_status_code(got), e->message);
}

static void test_moments(void)
{
    wt_mesh *m = NULL;
    wt_error e;
    CHECK_STATUS(make(8, cube_v, 12, cube_t, &m, &e), WT_OK, "cube: valid mesh");
    if (m) {
        double v, f[3], s[3][3];
        wt_mesh_volume_moments(m, NULL, &v, f, s);
        CHECK_REL(v, 1, 1e-15, "cube: volume 1");
        CHECK_REL(f[0], 0.5, 1e-15, "cube: ∫x = 1/2");
        CHECK_REL(s[0][0], 1.0 / 3.0, 1e-15, "cube: ∫x^2 = 1/3");
        CHECK_REL(s[0][1], 0.25, 1e-15, "cube: ∫xy = 1/4");
        double ref[3] = {0.5, 0.5, 0.5};
        wt_mesh_volume_moments(m, ref, &v, f, s);
        CHECK_ABS(f[1], 0, 1e-16, "cube about its centre: ∫(y - 1/2) = 0");
        CHECK_REL(s[2][2], 1.0 / 12.0, 1e-15, "cube about its centre: ∫(z - 1/2)^2 = 1/12");
        CHECK_ABS(s[0][2], 0, 1e-16, "cube about its centre: no product");
        CHECK_REL(wt_mesh_area(m), 6, 1e-15, "cube: area 6");
        wt_mesh *c = wt_mesh_copy(m);
        CHECK(c && c->n_triangles == 12 && c->vertices != m->vertices && !memcmp(c->vertices, m->vertices, 8 * sizeof c->vertices[0]),
              "cube: deep copy");
        wt_mesh_free(c);
    }
    wt_mesh_free(m);
    double tv[4][3];
    unsigned tt[4][3];
    tetra(2, 3, 5, tv, tt);
    CHECK_STATUS(make(4, (const double (*)[3])tv, 4, (const unsigned (*)[3])tt, &m, &e), WT_OK, "tetrahedron: valid");
    if (m) {
        double v, f[3], s[3][3];
        wt_mesh_volume_moments(m, NULL, &v, f, s);
        /* V = abc/6, ∫x = a^2 bc/24, ∫x^2 = a^3 bc/60, ∫xy = a^2 b^2 c/120 */
        CHECK_REL(v, 5.0, 1e-15, "tetrahedron: V = abc/6");
        CHECK_REL(f[2], 2 * 3 * 25 / 24.0, 1e-15, "tetrahedron: ∫z = ab c^2/24");
        CHECK_REL(s[1][1], 2 * 27 * 5 / 60.0, 1e-15, "tetrahedron: ∫y^2 = a b^3 c/60");
        CHECK_REL(s[0][2], 4 * 3 * 25 / 120.0, 1e-15, "tetrahedron: ∫xz = a^2 b c^2/120");
    }
    wt_mesh_free(m);
}

static void test_checks(void)
{
    wt_mesh *m = (wt_mesh *)1;
    wt_error e;
    unsigned t[13][3];
    double v[9][3];
    memcpy(t, cube_t, sizeof cube_t);
    expect(make(8, cube_v, 11, (const unsigned (*)[3])t, &m, &e), WT_EINVAL, &e, "not closed", "cube without a triangle");
    CHECK(m == NULL, "failed create leaves *out NULL");
    memcpy(t, cube_t, sizeof cube_t);
    t[3][1] = cube_t[3][2];
    t[3][2] = cube_t[3][1];
    expect(make(8, cube_v, 12, (const unsigned (*)[3])t, &m, &e), WT_EINVAL, &e, "not consistently oriented",
           "cube with one triangle reversed");
    for (int i = 0; i < 12; i++) {
        t[i][0] = cube_t[i][0];
        t[i][1] = cube_t[i][2];
        t[i][2] = cube_t[i][1];
    }
    expect(make(8, cube_v, 12, (const unsigned (*)[3])t, &m, &e), WT_EINVAL, &e, "oriented inward", "cube turned inside out");
    memcpy(t, cube_t, sizeof cube_t);
    memcpy(t[12], cube_t[0], sizeof t[0]);
    expect(make(8, cube_v, 13, (const unsigned (*)[3])t, &m, &e), WT_EINVAL, &e, "not manifold", "cube with a doubled triangle");
    memcpy(t, cube_t, sizeof cube_t);
    t[5][2] = 9;
    expect(make(8, cube_v, 12, (const unsigned (*)[3])t, &m, &e), WT_EINVAL, &e, "refers to vertex 9", "index out of range");
    memcpy(v, cube_v, sizeof cube_v);
    v[6][2] = NAN;
    expect(make(8, (const double (*)[3])v, 12, cube_t, &m, &e), WT_EINVAL, &e, "non-finite", "NaN coordinate");
    memcpy(t, cube_t, sizeof cube_t);
    t[2][1] = t[2][0];
    expect(make(8, cube_v, 12, (const unsigned (*)[3])t, &m, &e), WT_EINVAL, &e, "repeats a vertex", "triangle repeating a vertex");
    expect(make(8, cube_v, 3, cube_t, &m, &e), WT_EINVAL, &e, "at least 4 triangles", "three triangles");
    /* two coincident vertices at different indices are welded, which degenerates triangles */
    memcpy(v, cube_v, sizeof cube_v);
    memcpy(v[6], v[5], sizeof v[0]);
    expect(make(8, (const double (*)[3])v, 12, cube_t, &m, &e), WT_EINVAL, &e, "degenerate", "vertices welded into a degenerate triangle");
    /* collinear vertices: a tetrahedron flattened onto a line would be welded; move the apex onto
     * the line through two others instead */
    double tv[4][3];
    unsigned tt[4][3];
    tetra(1, 1, 1, tv, tt);
    tv[3][0] = 2;
    tv[3][1] = 0;
    tv[3][2] = 0; /* apex on the x axis with vertices 0 and 1 */
    expect(make(4, (const double (*)[3])tv, 4, (const unsigned (*)[3])tt, &m, &e), WT_EINVAL, &e, "collinear", "collinear vertices");
    /* a flat double-sided sheet: closed and consistent, but no volume */
    double sq[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.25, 0.25, 0}};
    unsigned st[4][3] = {{0, 1, 3}, {1, 2, 3}, {2, 0, 3}, {0, 2, 1}};
    expect(make(4, (const double (*)[3])sq, 4, (const unsigned (*)[3])st, &m, &e), WT_EINVAL, &e, "no volume", "double-sided sheet");
    memset(&e, 0, sizeof e);
    CHECK_STATUS(wt_mesh_create(8, cube_v, 12, cube_t, 0, &m, &e), WT_ERANGE, "zero scale");
    memset(&e, 0, sizeof e);
    CHECK_STATUS(wt_mesh_create(8, cube_v, (size_t)WT_MESH_MAX_TRIANGLES + 1, cube_t, 1, &m, &e), WT_ETOOBIG,
                 "more triangles than the limit (refused before reading them)");
    memset(&e, 0, sizeof e);
    CHECK_STATUS(wt_mesh_create(3 * (size_t)WT_MESH_MAX_TRIANGLES + 1, cube_v, 12, cube_t, 1, &m, &e), WT_ETOOBIG,
                 "more vertices than the limit");
    memset(&e, 0, sizeof e);
    CHECK_STATUS(wt_mesh_check(NULL, &e), WT_EINVAL, "check of no mesh");
    wt_mesh big = {8, (size_t)WT_MESH_MAX_TRIANGLES + 1, (double (*)[3])cube_v, (unsigned (*)[3])cube_t};
    memset(&e, 0, sizeof e);
    CHECK_STATUS(wt_mesh_check(&big, &e), WT_ETOOBIG, "check of a mesh over the limit");
    /* unreferenced vertices are dropped, duplicates welded */
    double vv[10][3];
    memcpy(vv, cube_v, sizeof cube_v);
    vv[8][0] = 100; /* unreferenced, far away */
    vv[8][1] = vv[8][2] = 0;
    memcpy(vv[9], cube_v[6], sizeof vv[0]); /* duplicate of vertex 6 */
    memcpy(t, cube_t, sizeof cube_t);
    t[9][2] = 9;
    CHECK_STATUS(make(10, (const double (*)[3])vv, 12, (const unsigned (*)[3])t, &m, &e), WT_OK, "cube with a duplicate and a stray vertex");
    CHECK(m && m->n_vertices == 8, "welded to 8 vertices, stray vertex dropped");
    wt_mesh_free(m);
    /* -0 and +0 weld */
    memcpy(vv, cube_v, sizeof cube_v);
    memcpy(vv[8], cube_v[0], sizeof vv[0]);
    vv[8][1] = -0.0;
    memcpy(t, cube_t, sizeof cube_t);
    t[0][0] = 8;
    CHECK_STATUS(make(9, (const double (*)[3])vv, 12, (const unsigned (*)[3])t, &m, &e), WT_OK, "-0 welds with +0");
    wt_mesh_free(m);
    wt_mesh_free(NULL);
}

/* ---- STL ----------------------------------------------------------------------------------- */

static void put32(unsigned char *p, uint32_t u)
{
    for (int k = 0; k < 4; k++) p[k] = (unsigned char)(u >> (8 * k));
}

static void test_stl(void)
{
    wt_mesh *cube = NULL, *m = NULL;
    wt_error e;
    make(8, cube_v, 12, cube_t, &cube, &e);
    if (!cube) return;
    char *buf;
    size_t len;
    for (int binary = 0; binary < 2; binary++) {
        CHECK_STATUS(wt_mesh_to_stl(cube, binary, &buf, &len), WT_OK, "%s STL written", binary ? "binary" : "ASCII");
        CHECK(binary ? len == 84 + 50 * 12 : strncmp(buf, "solid", 5) == 0, "%s STL: %zu bytes", binary ? "binary" : "ASCII", len);
        memset(&e, 0, sizeof e);
        CHECK_STATUS(wt_mesh_from_stl(buf, len, 1e-3, &m, &e), WT_OK, "%s STL read back (scale 1e-3): %s",
                     binary ? "binary" : "ASCII", e.message);
        if (m) {
            double v, f[3], s[3][3];
            wt_mesh_volume_moments(m, NULL, &v, f, s);
            CHECK(m->n_vertices == 8 && m->n_triangles == 12, "%s STL: welded back to 8 vertices", binary ? "binary" : "ASCII");
            CHECK_REL(v, 1e-9, 1e-12, "%s STL in mm: volume 1e-9 m3", binary ? "binary" : "ASCII");
        }
        wt_mesh_free(m);
        m = NULL;
        if (binary) {
            /* a binary STL whose header starts with "solid" is still binary (by its size) */
            memcpy(buf, "solid but binary", 16);
            CHECK_STATUS(wt_mesh_from_stl(buf, len, 1, &m, &e), WT_OK, "binary STL with a 'solid' header");
            wt_mesh_free(m);
            m = NULL;
            memset(&e, 0, sizeof e);
            expect(wt_mesh_from_stl(buf, len - 1, 1, &m, &e), WT_EPARSE, &e, "holds binary data",
                   "binary STL with a 'solid' header one byte short");
            unsigned char *u = (unsigned char *)buf;
            memset(u, ' ', 16);
            uint32_t nan_bits = 0x7fc00000u;
            put32(u + 84 + 12 + 4, nan_bits);
            memset(&e, 0, sizeof e);
            expect(wt_mesh_from_stl(buf, len, 1, &m, &e), WT_EPARSE, &e, "non-finite", "binary STL with a NaN");
            memset(&e, 0, sizeof e);
            expect(wt_mesh_from_stl(buf, len - 1, 1, &m, &e), WT_EPARSE, &e, "header announces 12 triangles",
                   "binary STL one byte short");
            /* header announcing more than the limit, with the matching size: refused before
             * allocating */
            put32(u + 84 + 12 + 4, 0); /* 0.0f again */
            put32(u + 80, 3);
            memset(&e, 0, sizeof e);
            expect(wt_mesh_from_stl(buf, 84 + 150, 1, &m, &e), WT_EINVAL, &e, "at least 4 triangles", "binary STL of 3 triangles");
        } else {
            /* the ASCII text without its NUL, in a buffer with trailing garbage outside len */
            char *copy = malloc(len + 8);
            memcpy(copy, buf, len);
            memcpy(copy + len, "garbage!", 8);
            CHECK_STATUS(wt_mesh_from_stl(copy, len, 1, &m, &e), WT_OK, "ASCII STL read within len only");
            wt_mesh_free(m);
            m = NULL;
            free(copy);
        }
        free(buf);
    }
    /* two solids in one ASCII file, upper-case keywords, a binary header size limit */
    const char *two =
        "SOLID a\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
        "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\nendsolid a\n"
        "solid b\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
        "facet normal 0 0 0\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\nendsolid b\n";
    CHECK_STATUS(wt_mesh_from_stl(two, strlen(two), 1, &m, &e), WT_OK, "ASCII STL with two solids and upper-case keywords");
    if (m) {
        double v, f[3], s[3][3];
        wt_mesh_volume_moments(m, NULL, &v, f, s);
        CHECK_REL(v, 1.0 / 6.0, 1e-15, "two-solid tetrahedron: volume 1/6");
    }
    wt_mesh_free(m);
    m = NULL;
    struct {
        const char *text, *needle, *what;
    } bad[] = {
        {"", "empty", "empty document"},
        {"hello", "not an STL", "short garbage"},
        {"solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\n", "found the end", "truncated ASCII"},
        {"solid x\nfacet normal 0 0 zero\n", "'zero' is not a number", "bad number"},
        {"solid x\nfacet normal 0 0 1e999\n", "not a finite number", "overflowing number"},
        {"solid x\nfacet normal 0 0 0\nouter ring\n", "expected 'loop'", "wrong keyword"},
        {"solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nvertex 1 1 0\n", "expected 'endloop'",
         "four vertices in a facet"},
        {"solid x\n", "ends before 'endsolid'", "solid without endsolid"},
        {"solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid x\nfoo\n",
         "expected 'solid'", "text after endsolid"},
        {"solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n",
         "at least 4 triangles", "one-facet solid"},
        {"solid x\nbogus\n", "expected 'facet' or 'endsolid'", "unknown statement"},
        {"solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\n", "expected 'endfacet'",
         "missing endfacet"},
        {"solid x\nfacet normal 0 0 00000000000000000000000000000000000000000000000000000000000000000000001\n", "is not a number",
         "over-long number token"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        memset(&e, 0, sizeof e);
        wt_status st = wt_mesh_from_stl(bad[i].text, strlen(bad[i].text), 1, &m, &e);
        expect(st, strstr(bad[i].needle, "4 triangles") ? WT_EINVAL : WT_EPARSE, &e, bad[i].needle, bad[i].what);
        CHECK(m == NULL, "%s: no mesh", bad[i].what);
    }
    char junk[200];
    memset(junk, 'x', sizeof junk);
    memset(&e, 0, sizeof e);
    expect(wt_mesh_from_stl(junk, sizeof junk, 1, &m, &e), WT_EPARSE, &e, "does not start with 'solid'", "long garbage");
    memset(&e, 0, sizeof e);
    expect(wt_mesh_from_stl(two, strlen(two), -1, &m, &e), WT_ERANGE, &e, "positive length", "negative scale");
    memset(&e, 0, sizeof e);
    expect(wt_mesh_from_stl(NULL, 0, 1, &m, &e), WT_EPARSE, &e, "empty", "NULL buffer");
    /* a binary header announcing more triangles than allowed (size matching is impossible to
     * test without 50 MB, so the announced count alone is checked through a matching size of a
     * small limit: the reader refuses before allocating) */
    unsigned char hdr[84] = {0};
    put32(hdr + 80, WT_MESH_MAX_TRIANGLES + 1u);
    memset(&e, 0, sizeof e);
    expect(wt_mesh_from_stl(hdr, sizeof hdr, 1, &m, &e), WT_EPARSE, &e, "header announces", "binary header over the limit, short file");
    /* a binary file announcing one triangle more than the limit, with the matching size: refused
     * before anything is read or allocated (calloc'd pages stay untouched) */
    size_t big_len = 84 + 50 * ((size_t)WT_MESH_MAX_TRIANGLES + 1);
    unsigned char *bigbuf = calloc(big_len, 1);
    if (bigbuf) {
        put32(bigbuf + 80, WT_MESH_MAX_TRIANGLES + 1u);
        memset(&e, 0, sizeof e);
        expect(wt_mesh_from_stl(bigbuf, big_len, 1, &m, &e), WT_ETOOBIG, &e, "more than the limit", "binary STL over the limit");
        free(bigbuf);
    }
    /* a repeated facet: the mesh checks run on STL input too */
    const char *open3 =
        "solid o\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
        "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
        "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
        "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\nendsolid\n";
    memset(&e, 0, sizeof e);
    expect(wt_mesh_from_stl(open3, strlen(open3), 1, &m, &e), WT_EINVAL, &e, "not manifold", "ASCII STL with a repeated facet (non-manifold)");
    wt_mesh_free(cube);
}

/* ---- the case reader ---------------------------------------------------------------------- */

static char *b64_encode(const unsigned char *d, size_t n)
{
    static const char al[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    char *o = malloc(4 * (n / 3 + 1) + 1 + n / 40), *q = o;
    for (size_t i = 0; i < n; i += 3) {
        unsigned v = (unsigned)d[i] << 16 | (i + 1 < n ? (unsigned)d[i + 1] << 8 : 0) | (i + 2 < n ? d[i + 2] : 0);
        *q++ = al[v >> 18 & 63];
        *q++ = al[v >> 12 & 63];
        *q++ = i + 1 < n ? al[v >> 6 & 63] : '=';
        *q++ = i + 2 < n ? al[v & 63] : '=';
        if (i % 120 == 117) *q++ = '\n'; /* line breaks are allowed */
    }
    *q = 0;
    return o;
}

static void test_base64(void)
{
    struct {
        const char *in, *out;
        size_t bad;
    } v[] = {{"TWFu", "Man", 0}, {"TWE=", "Ma", 0},  {"TWE", "Ma", 0},   {"TQ==", "M", 0},  {" T W\nFu\r\n", "Man", 0},
             {"", "", 0},        {"TW@u", NULL, 3}, {"T", NULL, 2},     {"TQ=", NULL, 4}, {"=", NULL, 1},
             {"TWFu=", NULL, 5}, {"TQ==TQ==", NULL, 5}, {"TQ===", NULL, 5}};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
        unsigned char *b;
        size_t len, bad = wt_base64_decode(v[i].in, strlen(v[i].in), &b, &len);
        if (v[i].out)
            CHECK(bad == 0 && b && len == strlen(v[i].out) && memcmp(b, v[i].out, len) == 0, "base64 vector %zu -> '%s'", i, v[i].out);
        else
            CHECK(bad == v[i].bad && b == NULL, "base64 vector %zu rejected at %zu (got %zu)", i, v[i].bad, bad);
        free(b);
    }
}

static void test_base64_encode(void)
{
    unsigned char bytes[256];
    for (int i = 0; i < 256; i++) bytes[i] = (unsigned char)(i * 37 + 11);
    int ok = 1;
    for (size_t n = 0; n <= 256; n += 1) {
        char *t = wt_base64_encode(bytes, n);
        unsigned char *b;
        size_t len;
        ok &= t && strlen(t) == 4 * ((n + 2) / 3) && wt_base64_decode(t, strlen(t), &b, &len) == 0 && len == n &&
              (n == 0 || memcmp(b, bytes, n) == 0);
        free(t);
        free(b);
    }
    CHECK(ok, "base64: encode then decode gives the bytes back, lengths 0 to 256");
    char *t = wt_base64_encode("Man", 2);
    CHECK(t && strcmp(t, "TWE=") == 0, "base64: 'Ma' -> 'TWE='");
    free(t);
}

static wt_status parse_doc(const char *json, wt_mesh **m, json_t **res, wt_error *e)
{
    memset(e, 0, sizeof *e);
    json_error_t je;
    json_t *doc = json_loads(json, 0, &je);
    if (!doc) {
        printf("# bad test JSON: %s\n", je.text);
        return WT_EPARSE;
    }
    wt_parser p;
    wt__parser_init(&p, e);
    wt__parser_push(&p, "projectile");
    *res = json_object();
    wt_status s = wt__mesh_parse(&p, doc, "mesh", m, *res);
    json_decref(doc);
    return s;
}

static char *cube_arrays_json(const char *unit)
{
    char *t = malloc(4096);
    size_t n = (size_t)sprintf(t, "{\"mesh\": {\"unit\": \"%s\", \"vertices\": [", unit);
    for (int i = 0; i < 8; i++)
        n += (size_t)sprintf(t + n, "%s[%g, %g, %g]", i ? ", " : "", cube_v[i][0], cube_v[i][1], cube_v[i][2]);
    n += (size_t)sprintf(t + n, "], \"triangles\": [");
    for (int i = 0; i < 12; i++) n += (size_t)sprintf(t + n, "%s[%u, %u, %u]", i ? ", " : "", cube_t[i][0], cube_t[i][1], cube_t[i][2]);
    sprintf(t + n, "]}}");
    return t;
}

static void test_parse(void)
{
    wt_mesh *m = NULL;
    json_t *res = NULL;
    wt_error e;
    char *doc = cube_arrays_json("mm");
    CHECK_STATUS(parse_doc(doc, &m, &res, &e), WT_OK, "case mesh from vertex arrays in mm: %s", e.message);
    free(doc);
    double v, f[3], s[3][3];
    if (m) {
        wt_mesh_volume_moments(m, NULL, &v, f, s);
        CHECK_REL(v, 1e-9, 1e-12, "case mesh in mm: volume 1e-9 m3");
    }
    json_t *r = json_object_get(res, "mesh");
    CHECK(r && strcmp(json_string_value(json_object_get(r, "unit")), "m") == 0 &&
              json_array_size(json_object_get(r, "vertices")) == 8 && json_array_size(json_object_get(r, "triangles")) == 12,
          "resolved mesh: welded arrays in metres");
    CHECK_REL(json_real_value(json_array_get(json_array_get(json_object_get(r, "vertices"), 6), 0)), 1e-3, 1e-15,
              "resolved mesh: a vertex coordinate in m");
    /* the resolved form parses back to the same mesh */
    char *again = json_dumps(res, JSON_COMPACT);
    wt_mesh *m2 = NULL;
    json_t *res2 = NULL;
    CHECK_STATUS(parse_doc(again, &m2, &res2, &e), WT_OK, "resolved mesh parses again");
    CHECK(m && m2 && m2->n_vertices == m->n_vertices && !memcmp(m2->vertices, m->vertices, m->n_vertices * sizeof m->vertices[0]),
          "resolved mesh round trip is exact");
    char *again2 = json_dumps(res2, JSON_COMPACT);
    CHECK(again && again2 && strcmp(again, again2) == 0, "resolved form is a fixed point");
    free(again);
    free(again2);
    json_decref(res2);
    wt_mesh_free(m2);
    /* the same cube as base64 binary and ASCII STL (in mm) resolves to the same arrays */
    for (int binary = 0; binary < 2; binary++) {
        char *stl, *js;
        size_t len;
        wt_mesh *mm = NULL;
        wt_mesh_create(8, cube_v, 12, cube_t, 1.0, &mm, NULL);
        wt_mesh_to_stl(mm, binary, &stl, &len);
        char *b64 = b64_encode((unsigned char *)stl, len);
        js = malloc(strlen(b64) + 100);
        sprintf(js, "{\"mesh\": {\"stl_base64\": \"%s\", \"unit\": \"mm\"}}", b64);
        for (char *c = js; *c; c++)
            if (*c == '\n') *c = ' '; /* JSON strings cannot hold raw line breaks */
        wt_mesh *m3 = NULL;
        json_t *res3 = NULL;
        CHECK_STATUS(parse_doc(js, &m3, &res3, &e), WT_OK, "case mesh from base64 %s STL: %s", binary ? "binary" : "ASCII",
                     e.message);
        if (m3) {
            wt_mesh_volume_moments(m3, NULL, &v, f, s);
            CHECK_REL(v, 1e-9, 1e-12, "base64 %s STL in mm: volume 1e-9 m3", binary ? "binary" : "ASCII");
        }
        char *a = json_dumps(res, JSON_COMPACT | JSON_SORT_KEYS), *b = json_dumps(res3, JSON_COMPACT | JSON_SORT_KEYS);
        CHECK(a && b && strcmp(a, b) == 0, "base64 %s STL resolves like the vertex arrays", binary ? "binary" : "ASCII");
        free(a);
        free(b);
        json_decref(res3);
        wt_mesh_free(m3);
        wt_mesh_free(mm);
        free(stl);
        free(b64);
        free(js);
    }
    json_decref(res);
    wt_mesh_free(m);
    struct {
        const char *json, *path, *needle;
        wt_status st;
    } bad[] = {
        {"{}", "/projectile/mesh", "is required", WT_EINVAL},
        {"{\"mesh\": 3}", "/projectile/mesh", "must be an object", WT_EINVAL},
        {"{\"mesh\": {\"stl\": \"x\"}}", "/projectile/mesh/stl", "unknown field", WT_EINVAL},
        {"{\"mesh\": {}}", "/projectile/mesh", "needs stl_base64", WT_EINVAL},
        {"{\"mesh\": {\"stl_base64\": \"TWFu\", \"vertices\": []}}", "/projectile/mesh/stl_base64", "not both", WT_EINVAL},
        {"{\"mesh\": {\"stl_base64\": 5}}", "/projectile/mesh/stl_base64", "must be a string", WT_EINVAL},
        {"{\"mesh\": {\"stl_base64\": \"TW@u\"}}", "/projectile/mesh/stl_base64", "not valid base64 (at character 3)", WT_EPARSE},
        {"{\"mesh\": {\"stl_base64\": \"TWFu\"}}", "/projectile/mesh", "not an STL", WT_EPARSE},
        {"{\"mesh\": {\"stl_base64\": \"TWFu\", \"unit\": \"kg\"}}", "/projectile/mesh/unit", "", WT_EUNIT},
        {"{\"mesh\": {\"stl_base64\": \"TWFu\", \"unit\": 3}}", "/projectile/mesh/unit", "must be a string", WT_EINVAL},
        {"{\"mesh\": {\"vertices\": [[0,0,0],[1,0,0],[0,1,0]], \"triangles\": [[0,1,2],[0,1,2],[0,1,2],[0,1,2]]}}",
         "/projectile/mesh/vertices", "at least 4", WT_EINVAL},
        {"{\"mesh\": {\"vertices\": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]]}}", "/projectile/mesh/triangles", "is required", WT_EINVAL},
        {"{\"mesh\": {\"vertices\": [[0,0,0],[1,0,0],[0,1],[0,0,1]], \"triangles\": [[0,2,1],[0,1,3],[0,3,2],[1,2,3]]}}",
         "/projectile/mesh/vertices/2", "three numbers", WT_EINVAL},
        {"{\"mesh\": {\"vertices\": [[0,0,0],[1,0,0],[0,1,\"z\"],[0,0,1]], \"triangles\": [[0,2,1],[0,1,3],[0,3,2],[1,2,3]]}}",
         "/projectile/mesh/vertices/2/2", "finite number", WT_EINVAL},
        {"{\"mesh\": {\"vertices\": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]], \"triangles\": [[0,2,1],[0,1,3],[0,3,2],[1,2]]}}",
         "/projectile/mesh/triangles/3", "three vertex indices", WT_EINVAL},
        {"{\"mesh\": {\"vertices\": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]], \"triangles\": [[0,2,1],[0,1,3],[0,3,2],[1,2,4]]}}",
         "/projectile/mesh/triangles/3/2", "from 0 to 3", WT_EINVAL},
        {"{\"mesh\": {\"vertices\": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]], \"triangles\": [[0,2,1],[0,1,3],[0,3,2],[1,2,-1]]}}",
         "/projectile/mesh/triangles/3/2", "vertex index", WT_EINVAL},
        {"{\"mesh\": {\"vertices\": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]], \"triangles\": [[0,2,1],[0,1,3],[0,3,2],[1,3,2]]}}",
         "/projectile/mesh", "not consistently oriented", WT_EINVAL},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        wt_mesh *mb = (wt_mesh *)&e;
        json_t *rb = NULL;
        wt_status st = parse_doc(bad[i].json, &mb, &rb, &e);
        CHECK(st == bad[i].st && strcmp(e.path, bad[i].path) == 0 && strstr(e.message, bad[i].needle) && mb == NULL &&
                  json_object_get(rb, "mesh") == NULL,
              "case mesh error %zu -> %s at %s (got %s at %s: %s)", i, wt_status_code(bad[i].st), bad[i].path, wt_status_code(st),
              e.path, e.message);
        json_decref(rb);
    }
}

int main(void)
{
    test_base64();
    test_base64_encode();
    test_parse();
    test_moments();
    test_checks();
    test_stl();
    return check_done();
}
