/* vtk.c - polygonal data (tubes about a centre line), its legacy VTK and XML PolyData text, .pvd
 * collections of time series, and the ustar archive that carries them (see vtk.h). Numbers are
 * written by wt_real_text, as in the JSON and CSV.
 *
 * Legacy layout: POINTS, POLYGONS, LINES, then POINT_DATA with the active scalars (SCALARS),
 * NORMALS and a FIELD block with the other arrays; VTK's legacy readers read only the first
 * SCALARS unless told to read all, but always every FIELD array.
 * XML layout (VTK file format "PolyData", version 1.0): Points, Lines and Polys as Int64
 * connectivity/offsets, PointData, and FieldData TimeValue (the key ParaView's readers take
 * for the time of a file read alone).
 * ustar: 512-byte headers (name, mode 0644, size in octal, mtime 0, checksum), contents padded
 * to 512 bytes, two zero blocks at the end; names are shorter than 100 bytes here.
 */
#include "vtk.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <wt/jsontext.h>

/* ---- text buffer ---- */

typedef struct tb {
    char *p;
    size_t len, cap;
    int failed;
} tb;

static void tb_room(tb *b, size_t n)
{
    if (b->failed || b->len + n + 1 <= b->cap) return;
    size_t cap = b->cap ? b->cap : 65536;
    while (cap < b->len + n + 1) cap *= 2;
    char *q = realloc(b->p, cap);
    if (!q) {
        b->failed = 1;
        return;
    }
    b->p = q;
    b->cap = cap;
}

static void tb_put(tb *b, const char *s, size_t n)
{
    tb_room(b, n);
    if (b->failed) return;
    memcpy(b->p + b->len, s, n);
    b->len += n;
    b->p[b->len] = 0;
}

static void tb_printf(tb *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void tb_printf(tb *b, const char *fmt, ...)
{
    char s[512];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(s, sizeof s, fmt, ap);
    va_end(ap);
    if (n < 0 || (size_t)n >= sizeof s) {
        b->failed = 1;
        return;
    }
    tb_put(b, s, (size_t)n);
}

/* A number and a separator; non-finite values (which VTK's ASCII readers refuse) as 0. */
static void tb_num(tb *b, double x, int is_int, char sep)
{
    char s[40];
    int n = is_int ? snprintf(s, sizeof s, "%.0f", isfinite(x) ? x : 0.0) : wt_real_text(isfinite(x) ? x : 0.0, WT_REAL_SHORTEST, s);
    s[n] = sep;
    tb_put(b, s, (size_t)n + 1);
}

static char *tb_take(tb *b, size_t *len)
{
    if (b->failed || !b->p) {
        free(b->p);
        return NULL;
    }
    *len = b->len;
    return b->p;
}

/* ---- polygonal data ---- */

void wt__vtk_poly_free(wt__vtk_poly *p)
{
    free(p->x);
    free(p->station);
    free(p->normals);
    free(p->tri);
    free(p->line);
    for (size_t i = 0; i < p->na; i++) free(p->a[i].v);
    memset(p, 0, sizeof *p);
}

static size_t add_point(wt__vtk_poly *p, const double x[3], const double nrm[3], size_t station)
{
    if (p->failed) return 0;
    if (p->np == p->cap) {
        size_t cap = p->cap ? 2 * p->cap : 1024;
        double *x2 = realloc(p->x, 3 * cap * sizeof *x2);
        if (x2) p->x = x2;
        double *n2 = realloc(p->normals, 3 * cap * sizeof *n2);
        if (n2) p->normals = n2;
        size_t *s2 = realloc(p->station, cap * sizeof *s2);
        if (s2) p->station = s2;
        if (!x2 || !n2 || !s2) {
            p->failed = 1;
            return 0;
        }
        p->cap = cap;
    }
    memcpy(p->x + 3 * p->np, x, 3 * sizeof *x);
    memcpy(p->normals + 3 * p->np, nrm, 3 * sizeof *nrm);
    p->station[p->np] = station;
    return p->np++;
}

static void add_tri(wt__vtk_poly *p, size_t a, size_t b, size_t c)
{
    if (p->failed) return;
    if (p->ntri == p->cap_tri) {
        size_t cap = p->cap_tri ? 2 * p->cap_tri : 1024;
        unsigned(*t)[3] = realloc(p->tri, cap * sizeof *t);
        if (!t) {
            p->failed = 1;
            return;
        }
        p->tri = t;
        p->cap_tri = cap;
    }
    p->tri[p->ntri][0] = (unsigned)a;
    p->tri[p->ntri][1] = (unsigned)b;
    p->tri[p->ntri][2] = (unsigned)c;
    p->ntri++;
}

void wt__vtk_station_array(wt__vtk_poly *p, const char *name, const double *vals, int ncomp, int is_int)
{
    if (!vals || p->failed || p->na == WT__VTK_MAX_ARRAYS) return;
    double *v = malloc((p->np ? p->np : 1) * (size_t)ncomp * sizeof *v);
    if (!v) {
        p->failed = 1;
        return;
    }
    for (size_t i = 0; i < p->np; i++)
        for (int c = 0; c < ncomp; c++) v[(size_t)ncomp * i + (size_t)c] = vals[(size_t)ncomp * p->station[i] + (size_t)c];
    p->a[p->na++] = (wt__vtk_array){name, ncomp, is_int, v};
}

void wt__vtk_tube(wt__vtk_poly *p, const wt__vtk_path *path, const double *r, double r_floor, int closed, size_t station0)
{
    size_t n = path->n, m = WT__VTK_RING, first = p->np;
    for (size_t k = 0; k < n; k++) {
        const double *ck = path->c + 3 * k, *T = path->T + 3 * k, *N = path->N + 3 * k;
        double B[3] = {T[1] * N[2] - T[2] * N[1], T[2] * N[0] - T[0] * N[2], T[0] * N[1] - T[1] * N[0]};
        double rk = isfinite(r[k]) ? fmax(r[k], r_floor) : r_floor;
        for (size_t j = 0; j < m; j++) {
            double ph = 2.0 * M_PI * (double)j / (double)m, cs = cos(ph), sn = sin(ph), x[3], dir[3];
            for (int d = 0; d < 3; d++) {
                dir[d] = cs * N[d] + sn * B[d];
                x[d] = ck[d] + rk * dir[d];
            }
            add_point(p, x, dir, station0 + k);
        }
    }
    for (size_t k = 0; k + 1 < n; k++)
        for (size_t j = 0; j < m; j++) {
            size_t a = first + k * m + j, b = first + k * m + (j + 1) % m;
            size_t c = first + (k + 1) * m + j, d = first + (k + 1) * m + (j + 1) % m;
            add_tri(p, a, b, c);
            add_tri(p, b, d, c);
        }
    if (!closed) return;
    size_t c0 = p->np;
    for (size_t k = 0; k < n; k++) add_point(p, path->c + 3 * k, path->T + 3 * k, station0 + k);
    size_t c1 = c0 + n - 1;
    for (size_t j = 0; j < m; j++) {
        add_tri(p, c0, first + (j + 1) % m, first + j);
        add_tri(p, c1, first + (n - 1) * m + j, first + (n - 1) * m + (j + 1) % m);
    }
    free(p->line);
    p->line = malloc(n * sizeof *p->line);
    if (!p->line) {
        p->failed = 1;
        return;
    }
    for (size_t k = 0; k < n; k++) p->line[k] = c0 + k;
    p->nline = n;
}

/* ---- legacy VTK ---- */

static void legacy_values(tb *b, const wt__vtk_array *a, size_t np)
{
    for (size_t i = 0; i < np; i++)
        for (int c = 0; c < a->ncomp; c++) tb_num(b, a->v[(size_t)a->ncomp * i + (size_t)c], a->is_int, c + 1 < a->ncomp ? ' ' : '\n');
}

char *wt__vtk_legacy(const wt__vtk_poly *p, const char *title, size_t *len)
{
    if (p->failed) return NULL;
    tb b = {0};
    tb_printf(&b, "# vtk DataFile Version 3.0\n%.200s\nASCII\nDATASET POLYDATA\n", title);
    if (p->n_names) {
        tb_printf(&b, "FIELD FieldData 1\nmaterial_names 1 %zu string\n", p->n_names);
        for (size_t i = 0; i < p->n_names; i++) { /* one a line; VTK reads a space as %20 */
            for (const char *s = p->names[i]; *s; s++)
                if (*s == ' ') tb_put(&b, "%20", 3);
                else tb_put(&b, s, 1);
            tb_put(&b, "\n", 1);
        }
    }
    tb_printf(&b, "POINTS %zu double\n", p->np);
    for (size_t i = 0; i < p->np; i++)
        for (int d = 0; d < 3; d++) tb_num(&b, p->x[3 * i + (size_t)d], 0, d < 2 ? ' ' : '\n');
    if (p->ntri) {
        tb_printf(&b, "POLYGONS %zu %zu\n", p->ntri, 4 * p->ntri);
        for (size_t i = 0; i < p->ntri; i++) tb_printf(&b, "3 %u %u %u\n", p->tri[i][0], p->tri[i][1], p->tri[i][2]);
    }
    if (p->nline) {
        tb_printf(&b, "LINES 1 %zu\n%zu", p->nline + 1, p->nline);
        for (size_t k = 0; k < p->nline; k++) tb_printf(&b, " %zu", p->line[k]);
        tb_put(&b, "\n", 1);
    }
    if (p->np && (p->na || p->normals)) tb_printf(&b, "POINT_DATA %zu\n", p->np);
    size_t first = 0;
    if (p->np && p->na && p->a[0].ncomp == 1) {
        tb_printf(&b, "SCALARS %s %s 1\nLOOKUP_TABLE default\n", p->a[0].name, p->a[0].is_int ? "int" : "double");
        legacy_values(&b, &p->a[0], p->np);
        first = 1;
    }
    if (p->np && p->normals) {
        tb_printf(&b, "NORMALS normals double\n");
        for (size_t i = 0; i < p->np; i++)
            for (int d = 0; d < 3; d++) tb_num(&b, p->normals[3 * i + (size_t)d], 0, d < 2 ? ' ' : '\n');
    }
    if (p->np && p->na > first) {
        tb_printf(&b, "FIELD FieldData %zu\n", p->na - first);
        for (size_t k = first; k < p->na; k++) {
            tb_printf(&b, "%s %d %zu %s\n", p->a[k].name, p->a[k].ncomp, p->np, p->a[k].is_int ? "int" : "double");
            legacy_values(&b, &p->a[k], p->np);
        }
    }
    return tb_take(&b, len);
}

/* ---- XML PolyData ---- */

static void xml_cells(tb *b, const char *tag, size_t ncell, size_t per, const size_t *ids, const unsigned (*tri)[3])
{
    tb_printf(b, "      <%s>\n        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n", tag);
    for (size_t i = 0; i < ncell * per; i++)
        tb_printf(b, "%zu%c", ids ? ids[i] : (size_t)tri[i / 3][i % 3], (i + 1) % per == 0 ? '\n' : ' ');
    tb_printf(b, "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    for (size_t i = 0; i < ncell; i++) tb_printf(b, "%zu\n", (i + 1) * per);
    tb_printf(b, "        </DataArray>\n      </%s>\n", tag);
}

char *wt__vtk_vtp(const wt__vtk_poly *p, double time, size_t *len)
{
    if (p->failed) return NULL;
    tb b = {0};
    tb_printf(&b, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
                  "header_type=\"UInt64\">\n  <PolyData>\n    <FieldData>\n"
                  "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">\n");
    tb_num(&b, time, 0, '\n');
    tb_printf(&b, "      </DataArray>\n");
    for (size_t k = 0; k < p->nfield && k < 4; k++) {
        tb_printf(&b, "      <DataArray type=\"Float64\" Name=\"%s\" NumberOfTuples=\"1\" format=\"ascii\">\n", p->field[k].name);
        tb_num(&b, p->field[k].v, 0, '\n');
        tb_printf(&b, "      </DataArray>\n");
    }
    tb_printf(&b, "    </FieldData>\n");
    tb_printf(&b, "    <Piece NumberOfPoints=\"%zu\" NumberOfVerts=\"0\" NumberOfLines=\"%d\" NumberOfStrips=\"0\" "
                  "NumberOfPolys=\"%zu\">\n", p->np, p->nline ? 1 : 0, p->ntri);
    tb_printf(&b, "      <PointData%s%s%s%s>\n", p->na && p->a[0].ncomp == 1 ? " Scalars=\"" : "",
              p->na && p->a[0].ncomp == 1 ? p->a[0].name : "", p->na && p->a[0].ncomp == 1 ? "\"" : "",
              p->normals ? " Normals=\"normals\"" : "");
    for (size_t k = 0; k < p->na; k++) {
        tb_printf(&b, "        <DataArray type=\"%s\" Name=\"%s\" NumberOfComponents=\"%d\" format=\"ascii\">\n",
                  p->a[k].is_int ? "Int32" : "Float64", p->a[k].name, p->a[k].ncomp);
        legacy_values(&b, &p->a[k], p->np);
        tb_printf(&b, "        </DataArray>\n");
    }
    if (p->normals) {
        tb_printf(&b, "        <DataArray type=\"Float64\" Name=\"normals\" NumberOfComponents=\"3\" format=\"ascii\">\n");
        for (size_t i = 0; i < p->np; i++)
            for (int d = 0; d < 3; d++) tb_num(&b, p->normals[3 * i + (size_t)d], 0, d < 2 ? ' ' : '\n');
        tb_printf(&b, "        </DataArray>\n");
    }
    tb_printf(&b, "      </PointData>\n      <Points>\n"
                  "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for (size_t i = 0; i < p->np; i++)
        for (int d = 0; d < 3; d++) tb_num(&b, p->x[3 * i + (size_t)d], 0, d < 2 ? ' ' : '\n');
    tb_printf(&b, "        </DataArray>\n      </Points>\n");
    if (p->nline) xml_cells(&b, "Lines", 1, p->nline, p->line, NULL);
    if (p->ntri) xml_cells(&b, "Polys", p->ntri, 3, NULL, (const unsigned(*)[3])p->tri);
    tb_printf(&b, "    </Piece>\n  </PolyData>\n</VTKFile>\n");
    return tb_take(&b, len);
}

wt_status wt__vtk_series(const char *base, size_t n, const double *t, int (*frame)(void *ctx, size_t i, wt__vtk_poly *p),
                         void *fctx, wt__file_fn each, void *ctx, wt_error *err)
{
    tb pvd = {0};
    tb_printf(&pvd, "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                    "  <Collection>\n");
    for (size_t i = 0; i < n; i++) {
        wt__vtk_poly p = {0};
        char name[96], ts[40];
        snprintf(name, sizeof name, "%s_%04zu.vtp", base, i);
        size_t len = 0;
        char *text = frame(fctx, i, &p) == 0 ? wt__vtk_vtp(&p, t[i], &len) : NULL;
        wt__vtk_poly_free(&p);
        if (!text) {
            free(pvd.p);
            return wt_error_set(err, WT_ENOMEM, "", "out of memory writing %s", name);
        }
        int stop = each(ctx, name, text, len);
        free(text);
        if (stop) {
            free(pvd.p);
            return wt_error_set(err, WT_EIO, "", "cannot write %s", name);
        }
        wt_real_text(t[i], WT_REAL_SHORTEST, ts);
        tb_printf(&pvd, "    <DataSet timestep=\"%s\" group=\"\" part=\"0\" file=\"%s\"/>\n", ts, name);
    }
    tb_printf(&pvd, "  </Collection>\n</VTKFile>\n");
    size_t len = 0;
    char *text = tb_take(&pvd, &len), name[96];
    if (!text) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    snprintf(name, sizeof name, "%s.pvd", base);
    int stop = each(ctx, name, text, len);
    free(text);
    return stop ? wt_error_set(err, WT_EIO, "", "cannot write %s", name) : WT_OK;
}

/* ---- ustar ---- */

static void tar_put(wt__tar *t, const void *d, size_t n)
{
    if (t->failed) return;
    if (t->len + n > t->cap) {
        size_t cap = t->cap ? t->cap : 1 << 20;
        while (cap < t->len + n) cap *= 2;
        char *q = realloc(t->p, cap);
        if (!q) {
            t->failed = 1;
            return;
        }
        t->p = q;
        t->cap = cap;
    }
    if (d) memcpy(t->p + t->len, d, n);
    else memset(t->p + t->len, 0, n);
    t->len += n;
}

int wt__tar_add(void *tar, const char *name, const char *data, size_t len)
{
    wt__tar *t = tar;
    unsigned char h[512] = {0};
    if (strlen(name) >= 100) return -1;
    memcpy(h, name, strlen(name));
    memcpy(h + 100, "0000644", 7);
    memcpy(h + 108, "0000000", 7);
    memcpy(h + 116, "0000000", 7);
    snprintf((char *)h + 124, 12, "%011zo", len);
    memcpy(h + 136, "00000000000", 11);
    memset(h + 148, ' ', 8);
    h[156] = '0';
    memcpy(h + 257, "ustar", 6);
    memcpy(h + 263, "00", 2);
    unsigned sum = 0;
    for (int i = 0; i < 512; i++) sum += h[i];
    snprintf((char *)h + 148, 8, "%06o", sum);
    tar_put(t, h, 512);
    tar_put(t, data, len);
    if (len % 512) tar_put(t, NULL, 512 - len % 512);
    return t->failed ? -1 : 0;
}

int wt__tar_finish(wt__tar *t)
{
    tar_put(t, NULL, 1024);
    return t->failed ? -1 : 0;
}
