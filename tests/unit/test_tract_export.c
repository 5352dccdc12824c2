/* test_tract_export.c - the tract, strain and bleeding sections end to end (case -> wt_run ->
 * result) and their exports checked strictly for structure: legacy VTK 3.0 POLYDATA (header,
 * counts, indices in range, point data sizes, unit normals, outward triangles), ASCII STL (facet
 * count, unit normals consistent with the vertex order, a closed surface: every edge shared by
 * two facets in opposite directions), CSV; and the case errors of the tract sections. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "report.h"
#include <wt/wt.h>

static const char *CASE_GEL =
    "{\"projectile\": {\"shape\": \"sphere\", \"diameter\": \"0.25 in\", \"mass\": \"1.04 g\"},"
    " \"impact\": {\"velocity\": \"600 ft/s\"},"
    " \"target\": {\"layers\": [{\"material\": \"gelatin-10\"}]},"
    " \"cavity\": {\"stations\": 12, \"lattice\": {\"masses\": 8, \"decay\": 0.01, \"history_samples\": 12},"
    "            \"strain\": {\"offsets\": [0, \"5 mm\"], \"points\": [[\"5 cm\", \"1 cm\", 0]]}},"
    " \"outputs\": [\"penetration\", \"tract\", \"strain\"]}";

static const char *CASE_HEART =
    "{\"projectile\": {\"shape\": \"sphere\", \"diameter\": \"3 mm\", \"material\": \"steel\"},"
    " \"impact\": {\"velocity\": \"300 ft/s\"},"
    " \"target\": {\"layers\": [{\"material\": \"myocardium\", \"thickness\": \"4 mm\"}, {\"material\": \"blood\"}]},"
    " \"cavity\": {\"stations\": 16, \"lattice\": {\"masses\": 8, \"decay\": 0.01}},"
    " \"heart\": {\"beats\": 2, \"steps_per_beat\": 100},"
    " \"outputs\": [\"penetration\", \"tract\", \"bleeding\"]}";

static json_t *run(const char *text)
{
    wt_case *c = NULL;
    wt_error err = {0};
    if (wt_case_parse(text, strlen(text), &c, &err) != WT_OK) {
        CHECK(0, "case parses: %s at %s", err.message, err.path);
        return NULL;
    }
    wt_result *r = NULL;
    wt_progress pg;
    wt_progress_init(&pg);
    wt_status s = wt_run(c, &r, &pg);
    CHECK(s == WT_OK, "case solves (%s)", pg.err.message);
    json_t *o = s == WT_OK ? json_incref(wt_result_json(r)) : NULL;
    wt_result_free(r);
    wt_case_free(c);
    return o;
}

/* ---- a strict reader of the VTK we write ---------------------------------------------------- */

typedef struct vtk {
    size_t np, ntri, nline;
    double *x, *nrm;
    unsigned *tri;
    size_t *line;
    int scalars_ok, n_scalars, has_normals;
    size_t n_names;
    char names[16][64];
} vtk;

static int vtk_parse(const char *buf, vtk *v, char *why, size_t wl)
{
    memset(v, 0, sizeof *v);
    const char *p = buf;
    char line[256];
    int n;
#define NEXTLINE()                                                                               \
    do {                                                                                         \
        const char *e_ = strchr(p, '\n');                                                        \
        if (!e_) {                                                                               \
            snprintf(why, wl, "truncated");                                                      \
            return 0;                                                                            \
        }                                                                                        \
        size_t l_ = (size_t)(e_ - p) < sizeof line - 1 ? (size_t)(e_ - p) : sizeof line - 1;     \
        memcpy(line, p, l_);                                                                     \
        line[l_] = 0;                                                                            \
        p = e_ + 1;                                                                              \
    } while (0)
    NEXTLINE();
    if (strcmp(line, "# vtk DataFile Version 3.0") != 0) return snprintf(why, wl, "header '%.60s'", line), 0;
    NEXTLINE(); /* title */
    if (strlen(line) > 255) return snprintf(why, wl, "title too long"), 0;
    NEXTLINE();
    if (strcmp(line, "ASCII") != 0) return snprintf(why, wl, "not ASCII"), 0;
    NEXTLINE();
    if (strcmp(line, "DATASET POLYDATA") != 0) return snprintf(why, wl, "not POLYDATA"), 0;
    NEXTLINE();
    if (strcmp(line, "FIELD FieldData 1") == 0) { /* the material names, one a line */
        NEXTLINE();
        if (sscanf(line, "material_names 1 %zu string", &v->n_names) != 1) return snprintf(why, wl, "names '%.60s'", line), 0;
        for (size_t i = 0; i < v->n_names; i++) NEXTLINE();
        NEXTLINE();
    }
    if (sscanf(line, "POINTS %zu double", &v->np) != 1) return snprintf(why, wl, "POINTS line '%.60s'", line), 0;
    v->x = malloc(3 * v->np * sizeof *v->x);
    v->nrm = malloc(3 * v->np * sizeof *v->nrm);
    for (size_t i = 0; i < v->np; i++) {
        if (sscanf(p, "%lf %lf %lf%n", &v->x[3 * i], &v->x[3 * i + 1], &v->x[3 * i + 2], &n) != 3)
            return snprintf(why, wl, "point %zu", i), 0;
        p += n;
        while (*p == ' ' || *p == '\n') p++;
    }
    size_t size;
    NEXTLINE();
    if (sscanf(line, "POLYGONS %zu %zu", &v->ntri, &size) != 2 || size != 4 * v->ntri)
        return snprintf(why, wl, "POLYGONS line '%.60s'", line), 0;
    v->tri = malloc(3 * v->ntri * sizeof *v->tri);
    for (size_t i = 0; i < v->ntri; i++) {
        unsigned k;
        if (sscanf(p, "%u %u %u %u%n", &k, &v->tri[3 * i], &v->tri[3 * i + 1], &v->tri[3 * i + 2], &n) != 4 || k != 3)
            return snprintf(why, wl, "polygon %zu", i), 0;
        for (int j = 0; j < 3; j++)
            if (v->tri[3 * i + j] >= v->np) return snprintf(why, wl, "polygon %zu index out of range", i), 0;
        p += n;
        while (*p == ' ' || *p == '\n') p++;
    }
    size_t ncell;
    NEXTLINE();
    if (sscanf(line, "LINES %zu %zu", &ncell, &size) != 2 || ncell != 1) return snprintf(why, wl, "LINES '%.60s'", line), 0;
    if (sscanf(p, "%zu%n", &v->nline, &n) != 1 || v->nline + 1 != size) return snprintf(why, wl, "line cell size"), 0;
    p += n;
    v->line = malloc(v->nline * sizeof *v->line);
    for (size_t i = 0; i < v->nline; i++) {
        if (sscanf(p, "%zu%n", &v->line[i], &n) != 1 || v->line[i] >= v->np) return snprintf(why, wl, "line index"), 0;
        p += n;
    }
    while (*p == ' ' || *p == '\n') p++;
    NEXTLINE();
    size_t npd;
    if (sscanf(line, "POINT_DATA %zu", &npd) != 1 || npd != v->np) return snprintf(why, wl, "POINT_DATA '%.60s'", line), 0;
    v->scalars_ok = 1;
    while (*p) {
        NEXTLINE();
        char name[64], type[16];
        size_t nc = 1, nt = 0, nf = 0;
        if (sscanf(line, "SCALARS %63s %15s 1", name, type) == 2) {
            NEXTLINE();
            if (strcmp(line, "LOOKUP_TABLE default") != 0) return snprintf(why, wl, "lookup table"), 0;
            nt = v->np;
        } else if (strcmp(line, "NORMALS normals double") == 0) {
            for (size_t i = 0; i < v->np; i++) {
                if (sscanf(p, "%lf %lf %lf%n", &v->nrm[3 * i], &v->nrm[3 * i + 1], &v->nrm[3 * i + 2], &n) != 3)
                    return snprintf(why, wl, "normal %zu", i), 0;
                p += n;
                while (*p == ' ' || *p == '\n') p++;
            }
            v->has_normals = 1;
            continue;
        } else if (sscanf(line, "FIELD FieldData %zu", &nf) == 1) {
            continue;
        } else if (sscanf(line, "%63s %zu %zu %15s", name, &nc, &nt, type) == 4 && nt == v->np) {
        } else {
            return snprintf(why, wl, "unexpected '%.60s'", line), 0;
        }
        if (strcmp(type, "double") && strcmp(type, "int")) return snprintf(why, wl, "type '%s'", type), 0;
        for (size_t i = 0; i < nt * nc; i++) {
            double d;
            if (sscanf(p, "%lf%n", &d, &n) != 1 || !isfinite(d)) v->scalars_ok = 0;
            p += n;
            while (*p == ' ' || *p == '\n') p++;
        }
        if (v->n_scalars < 16) snprintf(v->names[v->n_scalars], sizeof v->names[0], "%s", name);
        v->n_scalars++;
    }
    while (*p == ' ' || *p == '\n') p++;
    if (*p) return snprintf(why, wl, "trailing data"), 0;
#undef NEXTLINE
    return 1;
}

static void vtk_free(vtk *v)
{
    free(v->x);
    free(v->nrm);
    free(v->tri);
    free(v->line);
}

static int cmp_edge(const void *a, const void *b)
{
    const unsigned *x = a, *y = b;
    return x[0] != y[0] ? (x[0] > y[0]) - (x[0] < y[0]) : (x[1] > y[1]) - (x[1] < y[1]);
}

/* Every directed edge (a, b) must have its reverse (b, a) exactly once: a closed, consistently
 * oriented surface. */
static int closed_oriented(const unsigned *tri, size_t ntri)
{
    unsigned(*e)[2] = malloc(3 * ntri * sizeof *e);
    for (size_t i = 0; i < ntri; i++)
        for (int j = 0; j < 3; j++) {
            e[3 * i + j][0] = tri[3 * i + j];
            e[3 * i + j][1] = tri[3 * i + (j + 1) % 3];
        }
    qsort(e, 3 * ntri, sizeof *e, cmp_edge);
    int ok = 1;
    for (size_t i = 0; i < 3 * ntri && ok; i++) {
        if (i + 1 < 3 * ntri && cmp_edge(e[i], e[i + 1]) == 0) ok = 0; /* duplicated directed edge */
        unsigned r[2] = {e[i][1], e[i][0]};
        if (!bsearch(r, e, 3 * ntri, sizeof *e, cmp_edge)) ok = 0;
    }
    free(e);
    return ok;
}

static void check_gel(void)
{
    json_t *res = run(CASE_GEL);
    if (!res) return;
    json_t *tr = json_object_get(res, "tract"), *st = json_object_get(res, "strain");
    CHECK(tr && st, "tract and strain sections");
    size_t n = json_array_size(json_object_get(tr, "s_m"));
    CHECK(n == 12, "12 stations");
    double R = 0.25 * 0.0254 / 2, worst = 0, rtmax = 0;
    for (size_t k = 0; k + 1 < n; k++) {
        worst = fmax(worst, json_real_value(json_array_get(json_object_get(tr, "r_permanent_m"), k)));
        rtmax = fmax(rtmax, json_real_value(json_array_get(json_object_get(tr, "r_temporary_max_m"), k)));
    }
    CHECK(worst < R, "permanent tract nowhere wider than the sphere (%.3f R)", worst / R);
    CHECK(rtmax > 2 * R, "temporary cavity above twice its radius (%.2f R)", rtmax / R);
    CHECK(json_real_value(json_object_get(json_object_get(tr, "lattice"), "max_energy_error")) < 1e-6,
          "lattice energy balance in the result");
    json_t *pt = json_array_get(json_object_get(st, "points"), 0);
    CHECK(pt && json_is_number(json_object_get(pt, "max_principal_over_time")), "point query answered");
    CHECK(json_array_size(json_object_get(st, "offsets")) == 2, "two offsets");

    char *buf;
    size_t len;
    wt_error err = {0};
    CHECK(wt_report_export(res, "tract", WT_FMT_VTK, &buf, &len, &err) == WT_OK, "VTK exported (%s)", err.message);
    vtk v;
    char why[128] = "";
    int ok = vtk_parse(buf, &v, why, sizeof why);
    CHECK(ok, "VTK: legacy 3.0 POLYDATA parses strictly (%s)", why);
    if (ok) {
        size_t m = 24;
        CHECK(v.np == n * m + n && v.ntri == 2 * m * (n - 1) + 2 * m, "VTK: %zu points, %zu triangles", v.np, v.ntri);
        CHECK(v.nline == n, "VTK: the centreline is one line of %zu points", v.nline);
        CHECK(v.scalars_ok && v.n_scalars == 12,
              "VTK: 12 finite point-data arrays (%d: s, 4 radii, material, 5 wall strains and their validity)", v.n_scalars);
        static const char *const want[12] = {"r_permanent_m", "s_m", "r_temporary_max_m", "r_damage_m", "r_initial_m", "material",
                                             "wall_radial", "wall_circumferential", "wall_axial", "wall_max_principal",
                                             "wall_max_principal_over_time", "strain_valid"};
        int named = v.n_scalars == 12;
        for (int k = 0; named && k < 12; k++) named = !strcmp(v.names[k], want[k]);
        CHECK(named && v.has_normals && v.n_names == 1, "VTK: r_permanent_m the active scalars, then the others by name; "
                                                        "normals; one material name");
        double wn = 0;
        for (size_t i = 0; i < v.np; i++)
            wn = fmax(wn, fabs(sqrt(v.nrm[3 * i] * v.nrm[3 * i] + v.nrm[3 * i + 1] * v.nrm[3 * i + 1] +
                                    v.nrm[3 * i + 2] * v.nrm[3 * i + 2]) -
                               1));
        CHECK(wn < 1e-9, "VTK: unit normals (worst %.2g)", wn);
        /* every tube triangle faces away from the centreline */
        int outward = 1;
        for (size_t i = 0; i < 2 * m * (n - 1); i++) {
            const double *a = v.x + 3 * v.tri[3 * i], *b = v.x + 3 * v.tri[3 * i + 1], *c = v.x + 3 * v.tri[3 * i + 2];
            double u[3], w[3], nn[3], cen[3];
            for (int d = 0; d < 3; d++) u[d] = b[d] - a[d], w[d] = c[d] - a[d];
            nn[0] = u[1] * w[2] - u[2] * w[1];
            nn[1] = u[2] * w[0] - u[0] * w[2];
            nn[2] = u[0] * w[1] - u[1] * w[0];
            size_t ring = v.tri[3 * i] / m;
            const double *cl = v.x + 3 * (n * m + ring);
            for (int d = 0; d < 3; d++) cen[d] = (a[d] + b[d] + c[d]) / 3 - cl[d];
            outward &= nn[0] * cen[0] + nn[1] * cen[1] + nn[2] * cen[2] > 0;
        }
        CHECK(outward, "VTK: triangles face outward");
        CHECK(closed_oriented(v.tri, v.ntri), "VTK: the tube with its end fans is closed and consistently oriented");
    }
    vtk_free(&v);
    free(buf);

    CHECK(wt_report_export(res, "tract", WT_FMT_STL, &buf, &len, &err) == WT_OK, "STL exported");
    /* strict ASCII STL: solid, facets of 3 vertices, endsolid; vertex welding to check closure */
    size_t nf = 0, nv = 0, cap = 4096;
    double(*verts)[3] = malloc(cap * sizeof *verts);
    int stl_ok = strncmp(buf, "solid woundtract_tract\n", 23) == 0, normals_ok = 1;
    const char *p = buf + 23;
    for (;;) {
        double nx, ny, nz;
        int k;
        if (sscanf(p, " facet normal %lf %lf %lf%n", &nx, &ny, &nz, &k) != 3) break;
        p += k;
        if (sscanf(p, " outer loop%n", &k) != 0 || k <= 0) {
            stl_ok = 0;
            break;
        }
        p += k;
        double f[3][3];
        for (int j = 0; j < 3; j++) {
            if (sscanf(p, " vertex %lf %lf %lf%n", &f[j][0], &f[j][1], &f[j][2], &k) != 3) stl_ok = 0;
            p += k;
            if (nv == cap) {
                double(*grown)[3] = realloc(verts, (cap *= 2) * sizeof *verts);
                if (!grown) abort(); /* out of memory in a test */
                verts = grown;
            }
            memcpy(verts[nv++], f[j], sizeof f[j]);
        }
        k = 0;
        sscanf(p, " endloop endfacet%n", &k);
        if (k <= 0) stl_ok = 0;
        p += k;
        double u[3], w[3], c[3];
        for (int d = 0; d < 3; d++) u[d] = f[1][d] - f[0][d], w[d] = f[2][d] - f[0][d];
        c[0] = u[1] * w[2] - u[2] * w[1];
        c[1] = u[2] * w[0] - u[0] * w[2];
        c[2] = u[0] * w[1] - u[1] * w[0];
        double L = sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        normals_ok &= L > 0 && fabs(sqrt(nx * nx + ny * ny + nz * nz) - 1) < 1e-7 &&
                      fabs((c[0] * nx + c[1] * ny + c[2] * nz) / L - 1) < 1e-6;
        nf++;
    }
    int k = 0;
    sscanf(p, " endsolid woundtract_tract%n", &k);
    stl_ok &= k > 0 && p[k] == '\n' && p[k + 1] == 0;
    CHECK(stl_ok, "STL: solid / facet / outer loop / 3 vertices / endsolid");
    CHECK(nf == 2 * 24 * (n - 1) + 2 * 24, "STL: %zu facets", nf);
    CHECK(normals_ok, "STL: unit facet normals agreeing with the vertex order (right-hand rule)");
    /* weld vertices (exact text, same coordinates) and check closure */
    unsigned *tri = malloc(nv * sizeof *tri);
    size_t nu = 0;
    double(*uniq)[3] = malloc(nv * sizeof *uniq);
    for (size_t i = 0; i < nv; i++) {
        size_t j = 0;
        for (; j < nu; j++)
            if (uniq[j][0] == verts[i][0] && uniq[j][1] == verts[i][1] && uniq[j][2] == verts[i][2]) break;
        if (j == nu) memcpy(uniq[nu++], verts[i], sizeof verts[i]);
        tri[i] = (unsigned)j;
    }
    CHECK(nu == n * 24 + 2, "STL: %zu distinct vertices (rings and the two end centres)", nu);
    CHECK(closed_oriented(tri, nf), "STL: a closed, consistently oriented surface");
    free(tri);
    free(uniq);
    free(verts);
    free(buf);

    CHECK(wt_report_export(res, "tract", WT_FMT_CSV, &buf, &len, &err) == WT_OK, "tract CSV exported");
    CHECK(strstr(buf, "s_m,centerline_x_m,centerline_y_m,centerline_z_m,r_permanent_m,r_temporary_max_m") != NULL,
          "tract CSV columns");
    free(buf);
    CHECK(wt_report_export(res, "strain", WT_FMT_CSV, &buf, &len, &err) == WT_OK && strstr(buf, "wall_max_principal"),
          "strain CSV exported");
    free(buf);
    CHECK(wt_report_export(res, "tract", WT_FMT_PULSE, &buf, &len, &err) == WT_EUNSUPPORTED, "no Pulse fragment of a tract");
    CHECK(wt_report_export(res, "strain", WT_FMT_STL, &buf, &len, &err) == WT_EUNSUPPORTED, "no STL of the strain section");
    json_decref(res);
}

static void check_heart(void)
{
    json_t *res = run(CASE_HEART);
    if (!res) return;
    json_t *b = json_object_get(res, "bleeding");
    CHECK(b && json_is_true(json_object_get(b, "connected")), "bleeding through the myocardium into the cavity");
    double of = json_real_value(json_object_get(b, "open_fraction"));
    double v = json_real_value(json_object_get(b, "volume_lost_m3")), vo = json_real_value(json_object_get(b, "volume_lost_always_open_m3"));
    CHECK(of > 0 && of < 1 && v > 0 && v < vo, "pulsatile: open fraction %.3f, volume %.4g <= always open %.4g mL", of,
          v * 1e6, vo * 1e6);
    json_t *w = json_array_get(json_object_get(b, "walls"), 0);
    CHECK(w && fabs(json_real_value(json_object_get(w, "length_m")) - 0.004) < 1e-9,
          "the wall crossing is the 4 mm of myocardium (%.4g m)", json_real_value(json_object_get(w, "length_m")));
    json_decref(res);
}

static void reject(const char *text, wt_status want, const char *path)
{
    wt_case *c = NULL;
    wt_error err = {0};
    wt_status s = wt_case_parse(text, strlen(text), &c, &err);
    CHECK(s == want && strcmp(err.path, path) == 0, "rejected at '%s' (%s): got %d at '%s'", path, err.message, s, err.path);
    wt_case_free(c);
}

#define SPH "\"projectile\": {\"diameter\": \"0.25 in\", \"mass\": \"1.04 g\"}, \"impact\": {\"velocity\": 300}"

static void check_case_errors(void)
{
    reject("{" SPH ", \"cavity\": {\"strain\": {\"offsets\": [\"2 cm\", \"-1 mm\"]}}}", WT_ERANGE, "/cavity/strain/offsets/1");
    reject("{" SPH ", \"cavity\": {\"strain\": {\"points\": [[0.01, 0, 0], [\"-1 cm\", 0, 0]]}}}", WT_ERANGE,
           "/cavity/strain/points/1");
    reject("{" SPH ", \"target\": {\"layers\": [{\"material\": \"gelatin-20\", \"thickness\": \"10 cm\"}]},"
           " \"cavity\": {\"strain\": {\"points\": [[\"12 cm\", 0, 0]]}}}",
           WT_ERANGE, "/cavity/strain/points/0");
    reject("{" SPH ", \"heart\": {\"pressure\": []}}", WT_EINVAL, "/heart/pressure");
    reject("{" SPH ", \"heart\": {\"pressure\": [[0, 10], [0.3, 20], [0.2, 10]]}}", WT_EINVAL, "/heart/pressure/2/0");
    reject("{" SPH ", \"cavity\": {\"lattice\": {\"masses\": \"many\"}}}", WT_EINVAL, "/cavity/lattice/masses");
    reject("{" SPH ", \"cavity\": []}", WT_EINVAL, "/cavity");
    /* outputs: the tract sections default in only with their sections */
    wt_case *c = NULL;
    wt_error err = {0};
    const char *plain = "{" SPH "}";
    wt_case_parse(plain, strlen(plain), &c, &err);
    json_t *outs = json_object_get(wt_case_resolved(c), "outputs");
    CHECK(json_array_size(outs) == 3 && !json_object_get(wt_case_resolved(c), "cavity"),
          "no tract by default without a cavity section, and none in the resolved case");
    wt_case_free(c);
    const char *with = "{" SPH ", \"heart\": {}}";
    wt_case_parse(with, strlen(with), &c, &err);
    outs = json_object_get(wt_case_resolved(c), "outputs");
    CHECK(json_array_size(outs) == 5 && json_object_get(wt_case_resolved(c), "cavity") &&
              json_object_get(json_object_get(wt_case_resolved(c), "heart"), "beats"),
          "a heart section brings tract and bleeding, with the cavity defaults resolved");
    wt_case_free(c);
}

int main(void)
{
    wt_init();
    check_case_errors();
    check_gel();
    check_heart();
    return check_done();
}
