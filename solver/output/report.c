/* report.c - result-section builders and exports (see report.h). The tract's tube, the strain's
 * offset cylinders and the time series are written from the views of vtk_view.h, read from the
 * result document; the trajectory's path from its record (filled from the stage results by
 * result_export.c); CSV and the path VTK of a stored document from the section object.
 *
 * CSV: the equal-length arrays of a section become columns (a series of 3-vectors becomes
 * three columns, "position_m" -> "position_x_m", "position_y_m", "position_z_m"); scalar
 * members are written first as "# key = value" comment lines.
 *
 * Tract and strain (tract.vtk, tract.stl, strain.vtk, tract.tar): the writers of vtk_export.c
 *   on the views of vtk_view.h.
 * Bleeding (section "bleeding"): the Pulse and BioGears scenarios of solver/output/export_pulse.c and
 * export_biogears.c.
 */
#include "report.h"
#include "bleed_schedule.h"
#include "vtk_view.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *const wt_format_names[] = {"json", "csv", "vtk", "stl", "pulse", "biogears", "tar", NULL};

const char *wt_format_media_type(wt_format f)
{
    switch (f) {
    case WT_FMT_JSON:
    case WT_FMT_PULSE: return "application/json";
    case WT_FMT_BIOGEARS: return "application/xml";
    case WT_FMT_CSV: return "text/csv";
    case WT_FMT_VTK: return "application/octet-stream";
    case WT_FMT_STL: return "model/stl";
    case WT_FMT_TAR: return "application/x-tar";
    default: return "application/octet-stream";
    }
}

int wt_format_from_name(const char *name)
{
    for (int i = 0; wt_format_names[i]; i++)
        if (strcmp(wt_format_names[i], name) == 0) return i;
    return -1;
}

json_t *wt__json_number(double x) { return isfinite(x) ? json_real(x) : json_null(); }

json_t *wt__json_series_stride(const double *x, size_t n, size_t stride)
{
    json_t *a = json_array();
    for (size_t i = 0; a && i < n; i++) json_array_append_new(a, wt__json_number(x[i * stride]));
    return a;
}

json_t *wt__json_series(const double *x, size_t n) { return wt__json_series_stride(x, n, 1); }

json_t *wt__json_vec3(wt_vec3 v)
{
    json_t *a = json_array();
    json_array_append_new(a, wt__json_number(v.x));
    json_array_append_new(a, wt__json_number(v.y));
    json_array_append_new(a, wt__json_number(v.z));
    return a;
}

json_t *wt__json_mat3(const double m[3][3])
{
    json_t *a = json_array();
    for (int i = 0; i < 3; i++) json_array_append_new(a, wt__json_series(m[i], 3));
    return a;
}

/* A growable text buffer. */
typedef struct sbuf {
    char *p;
    size_t len, cap;
    int failed;
} sbuf;

static void sb_printf(sbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void sb_printf(sbuf *b, const char *fmt, ...)
{
    if (b->failed) return;
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        size_t room = b->cap - b->len;
        int w = vsnprintf(b->p ? b->p + b->len : NULL, room, fmt, ap);
        va_end(ap);
        if (w < 0) {
            b->failed = 1;
            return;
        }
        if ((size_t)w < room) {
            b->len += (size_t)w;
            return;
        }
        size_t ncap = b->cap ? b->cap * 2 : 4096;
        while (ncap - b->len <= (size_t)w) ncap *= 2;
        char *np = realloc(b->p, ncap);
        if (!np) {
            b->failed = 1;
            return;
        }
        b->p = np;
        b->cap = ncap;
    }
}

static void sb_number(sbuf *b, json_t *v)
{
    char t[32];
    if (json_is_integer(v))
        sb_printf(b, "%" JSON_INTEGER_FORMAT, json_integer_value(v));
    else if (json_is_real(v) && wt_real_text(json_real_value(v), WT_REAL_SHORTEST, t) > 0)
        sb_printf(b, "%s", t);
    else if (json_is_string(v))
        sb_printf(b, "%s", json_string_value(v));
}

/* Splits "position_m" into "position" and "_m" (the unit suffix starts at the last '_'). */
static void split_key(const char *key, char *base, size_t nb, const char **unit)
{
    const char *us = strrchr(key, '_');
    size_t bl = us ? (size_t)(us - key) : strlen(key);
    if (bl >= nb) bl = nb - 1;
    memcpy(base, key, bl);
    base[bl] = 0;
    *unit = us ? us : "";
}

static int is_vec3(json_t *v) { return json_is_array(v) && json_array_size(v) == 3; }

static wt_status export_csv(json_t *sec, sbuf *b, wt_error *err)
{
    const char *key;
    json_t *v;
    size_t rows = 0;
    /* a section with stations or time samples has as many rows as those, none when empty */
    json_t *axis = json_object_get(sec, "s_m") ? json_object_get(sec, "s_m") : json_object_get(sec, "t_s");
    if (json_is_array(axis)) rows = json_array_size(axis);
    else json_object_foreach(sec, key, v) {
        if (json_is_array(v) && json_array_size(v) > rows) {
            json_t *first = json_array_get(v, 0);
            if (json_is_number(first) || json_is_null(first) || is_vec3(first) || json_is_string(first))
                rows = json_array_size(v);
        }
    }
    json_object_foreach(sec, key, v) {
        if (json_is_number(v) || json_is_string(v)) {
            sb_printf(b, "# %s = ", key);
            sb_number(b, v);
            sb_printf(b, "\n");
        }
    }
    if (rows == 0)
        return json_is_array(axis) ? wt_error_set(err, WT_ENODATA, "", "the series of this section are empty (see its \"reason\")")
                                   : wt_error_set(err, WT_EUNSUPPORTED, "", "this section has no series to write as CSV");
    int col = 0;
    json_object_foreach(sec, key, v) {
        if (!json_is_array(v) || json_array_size(v) != rows) continue;
        if (is_vec3(json_array_get(v, 0))) {
            char base[128];
            const char *unit;
            split_key(key, base, sizeof base, &unit);
            sb_printf(b, "%s%s_x%s,%s_y%s,%s_z%s", col ? "," : "", base, unit, base, unit, base, unit);
        } else if (!json_is_object(json_array_get(v, 0)) && !json_is_array(json_array_get(v, 0))) {
            sb_printf(b, "%s%s", col ? "," : "", key);
        } else {
            continue;
        }
        col++;
    }
    sb_printf(b, "\n");
    for (size_t i = 0; i < rows; i++) {
        col = 0;
        json_object_foreach(sec, key, v) {
            if (!json_is_array(v) || json_array_size(v) != rows) continue;
            json_t *e = json_array_get(v, i);
            if (is_vec3(json_array_get(v, 0))) {
                for (size_t k = 0; k < 3; k++) {
                    sb_printf(b, "%s", col || k ? "," : "");
                    sb_number(b, json_array_get(e, k));
                }
            } else if (!json_is_object(json_array_get(v, 0)) && !json_is_array(json_array_get(v, 0))) {
                sb_printf(b, "%s", col ? "," : "");
                sb_number(b, e);
            } else {
                continue;
            }
            col++;
        }
        sb_printf(b, "\n");
    }
    return WT_OK;
}

/* Legacy VTK (ASCII POLYDATA) of a section's polyline: the points are the 3-vector series
 * "centerline_m" (tract) or "position_m" (trajectory), joined in order by one line; every other
 * numeric series of the same length becomes point data (SCALARS), every other 3-vector series a
 * VECTORS field. Shared by the sections that have a centre line. */
static wt_status export_vtk_polyline(json_t *sec, const char *section, sbuf *b, wt_error *err)
{
    const char *pkey = json_object_get(sec, "centerline_m") ? "centerline_m" : "position_m";
    json_t *pts = json_object_get(sec, pkey);
    size_t n = json_array_size(pts);
    if (n < 2 || !is_vec3(json_array_get(pts, 0)))
        return wt_error_set(err, WT_EUNSUPPORTED, "", "the '%s' section has no centre line to write as VTK", section);
    sb_printf(b, "# vtk DataFile Version 3.0\nwoundtract %s centre line (%s, m)\nASCII\nDATASET POLYDATA\nPOINTS %zu double\n",
              section, pkey, n);
    for (size_t i = 0; i < n; i++) {
        json_t *p = json_array_get(pts, i);
        sb_printf(b, "%.10g %.10g %.10g\n", json_number_value(json_array_get(p, 0)), json_number_value(json_array_get(p, 1)),
                  json_number_value(json_array_get(p, 2)));
    }
    sb_printf(b, "LINES 1 %zu\n%zu", n + 1, n);
    for (size_t i = 0; i < n; i++) sb_printf(b, " %zu", i);
    sb_printf(b, "\nPOINT_DATA %zu\n", n);
    const char *key;
    json_t *v;
    json_object_foreach(sec, key, v) {
        if (!json_is_array(v) || json_array_size(v) != n || strcmp(key, pkey) == 0) continue;
        json_t *first = json_array_get(v, 0);
        if (is_vec3(first)) {
            sb_printf(b, "VECTORS %s double\n", key);
            for (size_t i = 0; i < n; i++) {
                json_t *e = json_array_get(v, i);
                sb_printf(b, "%.10g %.10g %.10g\n", json_number_value(json_array_get(e, 0)),
                          json_number_value(json_array_get(e, 1)), json_number_value(json_array_get(e, 2)));
            }
        } else if (json_is_number(first)) {
            sb_printf(b, "SCALARS %s double 1\nLOOKUP_TABLE default\n", key);
            for (size_t i = 0; i < n; i++) sb_printf(b, "%.10g\n", json_number_value(json_array_get(v, i)));
        }
    }
    return WT_OK;
}

/* ---- the trajectory's path, from the record ------------------------------------------------- */

/* A component as the document's reader sees it: null (not finite) reads as 0. */
static double comp(double x) { return isfinite(x) ? x : 0.0; }

static void vtk_vec3s(sbuf *b, const char *name, const wt_traj *tr, wt_vec3 (*get)(const wt_traj *, size_t, const void *),
                      const void *ctx)
{
    sb_printf(b, "VECTORS %s double\n", name);
    for (size_t i = 0; i < tr->n; i++) {
        wt_vec3 v = get(tr, i, ctx);
        sb_printf(b, "%.10g %.10g %.10g\n", comp(v.x), comp(v.y), comp(v.z));
    }
}

static wt_vec3 get_v(const wt_traj *tr, size_t i, const void *ctx) { (void)ctx; return tr->s[i].v; }
static wt_vec3 get_omega(const wt_traj *tr, size_t i, const void *ctx) { (void)ctx; return tr->s[i].omega; }
static wt_vec3 get_force(const wt_traj *tr, size_t i, const void *ctx) { (void)ctx; return tr->s[i].force; }
static wt_vec3 get_moment(const wt_traj *tr, size_t i, const void *ctx) { (void)ctx; return tr->s[i].moment; }
static wt_vec3 get_axis(const wt_traj *tr, size_t i, const void *ctx)
{
    int col = *(const int *)ctx;
    return wt_v3(tr->s[i].rot[0][col], tr->s[i].rot[1][col], tr->s[i].rot[2][col]);
}
static wt_vec3 get_key_point(const wt_traj *tr, size_t i, const void *ctx)
{
    wt_vec3 rel = wt_v3_sub(*(const wt_vec3 *)ctx, tr->body_com);
    return wt_v3_add(tr->s[i].x, wt_m3_apply(tr->s[i].rot, rel));
}

typedef enum traj_scalar { TS_T, TS_DEPTH, TS_SPEED, TS_YAW, TS_YAW_FLIGHT, TS_WORK } traj_scalar;

static void vtk_traj_scalars(sbuf *b, const char *name, const wt_traj *tr, traj_scalar what)
{
    sb_printf(b, "SCALARS %s double 1\nLOOKUP_TABLE default\n", name);
    for (size_t i = 0; i < tr->n; i++) {
        const wt_traj_sample *s = &tr->s[i];
        double x = what == TS_T       ? s->t
                   : what == TS_DEPTH ? wt_v3_dot(wt_v3_sub(s->x, tr->start), tr->direction)
                   : what == TS_SPEED ? wt_v3_norm(s->v)
                   : what == TS_YAW   ? s->yaw
                   : what == TS_YAW_FLIGHT ? wt__traj_sample_yaw_flight(s, tr->direction)
                                           : s->work;
        sb_printf(b, "%.10g\n", x);
    }
}

/* The trajectory's VTK from its record: the polyline of the centre of mass with the series of
 * the trajectory section as point data, in the section's order (traj_json.c). */
static wt_status export_vtk_traj(const wt_traj *tr, sbuf *b, wt_error *err)
{
    size_t n = tr->n;
    if (n < 2) return wt_error_set(err, WT_EUNSUPPORTED, "", "the 'trajectory' section has no centre line to write as VTK");
    sb_printf(b, "# vtk DataFile Version 3.0\nwoundtract trajectory centre line (position_m, m)\nASCII\nDATASET POLYDATA\n"
                 "POINTS %zu double\n", n);
    for (size_t i = 0; i < n; i++)
        sb_printf(b, "%.10g %.10g %.10g\n", comp(tr->s[i].x.x), comp(tr->s[i].x.y), comp(tr->s[i].x.z));
    sb_printf(b, "LINES 1 %zu\n%zu", n + 1, n);
    for (size_t i = 0; i < n; i++) sb_printf(b, " %zu", i);
    sb_printf(b, "\nPOINT_DATA %zu\n", n);
    static const int col_x = 0, col_y = 1;
    vtk_traj_scalars(b, "t_s", tr, TS_T);
    vtk_traj_scalars(b, "depth_m", tr, TS_DEPTH);
    vtk_traj_scalars(b, "speed_mps", tr, TS_SPEED);
    vtk_vec3s(b, "velocity_mps", tr, get_v, NULL);
    vtk_vec3s(b, "angular_velocity_radps", tr, get_omega, NULL);
    vtk_vec3s(b, "axis_x", tr, get_axis, &col_x);
    vtk_vec3s(b, "axis_y", tr, get_axis, &col_y);
    vtk_traj_scalars(b, "yaw_rad", tr, TS_YAW);
    vtk_traj_scalars(b, "yaw_flight_rad", tr, TS_YAW_FLIGHT);
    vtk_vec3s(b, "force_n", tr, get_force, NULL);
    vtk_vec3s(b, "moment_nm", tr, get_moment, NULL);
    vtk_traj_scalars(b, "work_j", tr, TS_WORK);
    for (size_t k = 0; k < tr->n_key_points; k++) {
        char key[48];
        snprintf(key, sizeof key, "key_point_%zu_m", k);
        vtk_vec3s(b, key, tr, get_key_point, &tr->key_points[k]);
    }
    return WT_OK;
}

/* ---- one export ---------------------------------------------------------------------------- */

wt_status wt__export_check(const char *section, wt_format f, int present, wt_error *err)
{
    if (!present) return wt_error_set(err, WT_ENOTFOUND, "", "the result has no '%s' section", section);
    if (!wt_section_offers(wt_section_find(section), f))
        return wt_error_set(err, WT_EUNSUPPORTED, "", "format '%s' is not defined for the '%s' section",
                            (unsigned)f < WT_FMT_COUNT ? wt_format_names[f] : "?", section);
    return WT_OK;
}

wt_status wt__export_write(const wt_export_src *src, wt_format f, char **buf, size_t *len, wt_error *err)
{
    *buf = NULL;
    *len = 0;
    sbuf b = {0};
    wt_status s = WT_OK;
    switch (f) {
    case WT_FMT_JSON: {
        char *t = wt_json_text(src->sec, WT_JSON_INDENT(2), WT_REAL_SHORTEST, NULL);
        if (!t) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
        *buf = t;
        *len = strlen(t);
        return WT_OK;
    }
    case WT_FMT_CSV: s = export_csv(src->sec, &b, err); break;
    /* the tract's VTK is the tube surface with its centre line; the trajectory's its path */
    case WT_FMT_VTK:
        s = src->traj ? export_vtk_traj(src->traj, &b, err) : export_vtk_polyline(src->sec, src->section, &b, err);
        break;
    case WT_FMT_STL:
        s = wt_error_set(err, WT_EUNSUPPORTED, "", "the '%s' section has no surface to write as STL", src->section);
        break;
    case WT_FMT_PULSE:
    case WT_FMT_BIOGEARS:
        if (!src->bleed) return wt_error_set(err, WT_EUNSUPPORTED, "", "the '%s' section has no bleeding flow", src->section);
        return f == WT_FMT_PULSE ? wt__export_pulse(src->bleed, buf, len, err) : wt__export_biogears(src->bleed, buf, len, err);
    default: s = wt_error_set(err, WT_EUNSUPPORTED, "", "unknown format %d", (int)f); break;
    }
    if (s == WT_OK && b.failed) s = wt_error_set(err, WT_ENOMEM, "", "out of memory");
    if (s != WT_OK) {
        free(b.p);
        return s;
    }
    *buf = b.p;
    *len = b.len;
    return WT_OK;
}

/* tract.vtk, tract.stl, strain.vtk from the typed views (vtk_view.h). */
static wt_status export_tube(json_t *result, const char *section, wt_format f, char **buf, size_t *len, wt_error *err)
{
    wt__tract_view tv;
    wt_status s = wt__tract_view_read(result, &tv, err);
    if (s != WT_OK) return s;
    if (!strcmp(section, "strain")) {
        wt__strain_view sv;
        s = wt__strain_view_read(result, &tv, &sv, err);
        if (s == WT_OK) *buf = wt__vtk_strain_text(&tv, &sv, len);
        wt__strain_view_free(&sv);
    } else {
        *buf = f == WT_FMT_STL ? wt__stl_tract_text(&tv, len) : wt__vtk_tract_text(&tv, len);
    }
    wt__tract_view_free(&tv);
    if (s == WT_OK && !*buf) s = wt_error_set(err, WT_ENOMEM, "", "out of memory");
    return s;
}

/* The files of an archive format: the cavity (tract) or projectile (trajectory) time series. */
static wt_status export_files(json_t *result, const char *section, wt__file_fn each, void *ctx, wt_error *err)
{
    wt_status s;
    if (!strcmp(section, "tract")) {
        wt__tract_view tv;
        s = wt__tract_view_read(result, &tv, err);
        if (s == WT_OK) s = wt__vtk_cavity_series(&tv, each, ctx, err);
        wt__tract_view_free(&tv);
    } else {
        wt__motion_view mv;
        s = wt__motion_view_read(result, &mv, err);
        if (s == WT_OK) s = wt__vtk_projectile_series(&mv, each, ctx, err);
        wt__motion_view_free(&mv);
    }
    return s;
}

int wt__report_has_data(json_t *result, const char *section, wt_format f)
{
    wt_error err;
    wt_error_clear(&err);
    int has = 0;
    if ((f == WT_FMT_VTK || f == WT_FMT_STL) && (!strcmp(section, "tract") || !strcmp(section, "strain"))) {
        wt__tract_view tv;
        wt__strain_view sv = {0};
        has = wt__tract_view_read(result, &tv, &err) == WT_OK;
        if (has && !strcmp(section, "strain")) has = wt__strain_view_read(result, &tv, &sv, &err) == WT_OK;
        wt__strain_view_free(&sv);
        wt__tract_view_free(&tv);
    } else if (f != WT_FMT_TAR) {
        char *buf = NULL;
        size_t len;
        has = wt_report_export(result, section, f, &buf, &len, &err) == WT_OK;
        free(buf);
    } else if (!strcmp(section, "tract")) {
        wt__tract_view tv;
        if (wt__tract_view_read(result, &tv, &err) == WT_OK) has = tv.ntau > 0 && tv.tp;
        wt__tract_view_free(&tv);
    } else if (!strcmp(section, "trajectory")) {
        wt__motion_view mv;
        has = wt__motion_view_read(result, &mv, &err) == WT_OK;
        wt__motion_view_free(&mv);
    }
    return has;
}

wt_status wt_report_files(json_t *result, const char *section, wt_format f,
                          int (*each)(void *ctx, const char *name, const char *data, size_t len), void *ctx, wt_error *err)
{
    wt_status s = wt__export_check(section, f, json_object_get(result, section) != NULL, err);
    if (s == WT_OK && f != WT_FMT_TAR)
        s = wt_error_set(err, WT_EUNSUPPORTED, "", "format '%s' is one file, not an archive", wt_format_names[f]);
    return s == WT_OK ? export_files(result, section, each, ctx, err) : s;
}

/* A stored document: its one reader fills the views the tube and bleeding writers take. */
wt_status wt_report_export(json_t *result, const char *section, wt_format f, char **buf, size_t *len,
                           wt_error *err)
{
    *buf = NULL;
    *len = 0;
    json_t *sec = json_object_get(result, section);
    wt_status s = wt__export_check(section, f, sec != NULL, err);
    if (s != WT_OK) return s;
    /* the tract's tube, the strain's offset cylinders and the time series: from their typed
     * views of the whole result (vtk_view.h), since they join sections */
    const wt_section *row = wt_section_find(section);
    int is_tube = row == wt_section_at(WT_SECTION_TRACT) || row == wt_section_at(WT_SECTION_STRAIN);
    if (((f == WT_FMT_VTK || f == WT_FMT_STL) && is_tube)) return export_tube(result, section, f, buf, len, err);
    if (f == WT_FMT_TAR) {
        wt__tar t = {0};
        s = export_files(result, section, wt__tar_add, &t, err);
        if (s == WT_OK && wt__tar_finish(&t) != 0) s = wt_error_set(err, WT_ENOMEM, "", "out of memory");
        if (s != WT_OK) {
            free(t.p);
            return s;
        }
        *buf = t.p;
        *len = t.len;
        return WT_OK;
    }
    wt_export_src src = {sec, section, NULL, NULL};
    wt_bleed_src bleed = {0};
    if (f == WT_FMT_PULSE || f == WT_FMT_BIOGEARS) {
        if ((s = wt__bleed_src_json(sec, &bleed, err)) != WT_OK) return s;
        src.bleed = &bleed;
    }
    s = wt__export_write(&src, f, buf, len, err);
    wt__bleed_src_free(&bleed);
    return s;
}
