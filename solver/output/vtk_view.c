/* vtk_view.c - reads the typed views of vtk_view.h from a result document: the tract's stations
 * and radii, the strain section's wall and offset strains, the temporary cavity, the body's
 * surface and the trajectory's positions and axes. The exports then never touch JSON.
 */
#include "vtk_view.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A numeric series of length n (null -> NaN) into a new array; NULL when v is not one. */
static double *series(json_t *v, size_t n)
{
    if (!json_is_array(v) || json_array_size(v) != n || n == 0) return NULL;
    double *x = malloc(n * sizeof *x);
    for (size_t i = 0; x && i < n; i++) {
        json_t *e = json_array_get(v, i);
        x[i] = json_is_number(e) ? json_number_value(e) : NAN;
    }
    return x;
}

/* A series of n 3-vectors into 3 n doubles; NULL when v is not one. */
static double *series3(json_t *v, size_t n)
{
    if (!json_is_array(v) || json_array_size(v) != n || n == 0) return NULL;
    double *x = malloc(3 * n * sizeof *x);
    for (size_t i = 0; x && i < n; i++) {
        json_t *e = json_array_get(v, i);
        for (size_t d = 0; d < 3; d++) {
            json_t *c = json_array_get(e, d);
            if (!json_is_array(e) || json_array_size(e) != 3 || !json_is_number(c)) {
                free(x);
                return NULL;
            }
            x[3 * i + d] = json_number_value(c);
        }
    }
    return x;
}

void wt__tract_view_free(wt__tract_view *v)
{
    free(v->c), free(v->T), free(v->N), free(v->s), free(v->rp), free(v->rt), free(v->rd), free(v->ri), free(v->tp);
    free(v->mat);
    for (int k = 0; k < 5; k++) free(v->eps[k]);
    free(v->tau), free(v->rtau);
    memset(v, 0, sizeof *v);
}

static void read_materials(json_t *mats, wt__tract_view *v)
{
    v->mat = malloc(v->n * sizeof *v->mat);
    for (size_t k = 0; v->mat && k < v->n; k++) {
        const char *m = json_string_value(json_array_get(mats, k));
        if (!m) m = "";
        size_t j = 0;
        while (j < v->n_names && strcmp(v->names[j], m) != 0) j++;
        if (j == v->n_names && v->n_names < WT__VTK_MAX_MATERIALS) v->names[v->n_names++] = m;
        v->mat[k] = (double)(j < v->n_names ? j : v->n_names - 1);
    }
}

static void read_temporary(json_t *tmp, wt__tract_view *v)
{
    json_t *tau = json_object_get(tmp, "tau_s"), *r = json_object_get(tmp, "r_m");
    size_t nt = json_array_size(tau);
    if (nt < 1 || json_array_size(r) != v->n) return;
    v->tau = series(tau, nt);
    v->rtau = malloc(v->n * nt * sizeof *v->rtau);
    if (!v->tau || !v->rtau) {
        free(v->tau), free(v->rtau);
        v->tau = v->rtau = NULL;
        return;
    }
    for (size_t k = 0; k < v->n; k++) {
        json_t *row = json_array_get(r, k);
        for (size_t j = 0; j < nt; j++) {
            json_t *e = json_array_get(row, j);
            v->rtau[k * nt + j] = json_is_number(e) ? json_number_value(e) : NAN;
        }
    }
    v->ntau = nt;
}

wt_status wt__tract_view_read(json_t *result, wt__tract_view *v, wt_error *err)
{
    memset(v, 0, sizeof *v);
    json_t *sec = json_object_get(result, "tract");
    size_t n = json_array_size(json_object_get(sec, "s_m"));
    if (n < 2) return wt_error_set(err, WT_ENODATA, "", "the tract section has no tube to export (fewer than 2 stations)");
    v->n = n;
    v->c = series3(json_object_get(sec, "centerline_m"), n);
    v->T = series3(json_object_get(sec, "tangent"), n);
    v->N = series3(json_object_get(sec, "normal"), n);
    v->s = series(json_object_get(sec, "s_m"), n);
    v->rp = series(json_object_get(sec, "r_permanent_m"), n);
    v->rt = series(json_object_get(sec, "r_temporary_max_m"), n);
    v->rd = series(json_object_get(sec, "r_damage_m"), n);
    v->ri = series(json_object_get(sec, "r_initial_m"), n);
    v->tp = series(json_object_get(sec, "t_pass_s"), n);
    if (!v->c || !v->T || !v->N || !v->s || !v->rp || !v->rt) {
        wt__tract_view_free(v);
        return wt_error_set(err, WT_ENODATA, "", "the tract section lacks its centre line, frames or radii");
    }
    read_materials(json_object_get(sec, "material"), v);
    read_temporary(json_object_get(sec, "temporary"), v);
    json_t *st = json_object_get(result, "strain");
    /* the strain stations are the tract's (strain.s_m is tract.s_m) */
    if (st && json_array_size(json_object_get(st, "s_m")) == n) {
        static const char *const keys[5] = {"wall_radial", "wall_circumferential", "wall_axial", "wall_max_principal",
                                            "wall_max_principal_over_time"};
        for (int k = 0; k < 5; k++) v->eps[k] = series(json_object_get(st, keys[k]), n);
    }
    return WT_OK;
}

void wt__strain_view_free(wt__strain_view *v)
{
    for (size_t k = 0; k < v->n_off; k++)
        for (int f = 0; f < 6; f++) free(v->field[k][f]);
    memset(v, 0, sizeof *v);
}

wt_status wt__strain_view_read(json_t *result, const wt__tract_view *tv, wt__strain_view *v, wt_error *err)
{
    memset(v, 0, sizeof *v);
    json_t *st = json_object_get(result, "strain"), *offs = json_object_get(st, "offsets");
    size_t n = tv->n;
    double *rref = series(json_object_get(json_object_get(result, "tract"), "r_reference_m"), n);
    if (!st || json_array_size(json_object_get(st, "s_m")) != n || !json_array_size(offs) || !rref) {
        free(rref);
        return wt_error_set(err, WT_ENODATA, "", "the strain section has no offsets at the tract's stations to export");
    }
    static const char *const keys[5] = {"radial", "circumferential", "axial", "max_principal", "max_principal_over_time"};
    for (size_t i = 0; i < json_array_size(offs) && v->n_off < 64; i++) {
        json_t *o = json_array_get(offs, i);
        size_t k = v->n_off;
        double *f[6] = {0};
        for (int j = 0; j < 5; j++) f[j] = series(json_object_get(o, keys[j]), n);
        f[5] = malloc(n * sizeof(double));
        if (!f[1] || !f[3] || !f[5] || !json_is_number(json_object_get(o, "offset_m"))) {
            for (int j = 0; j < 6; j++) free(f[j]);
            continue;
        }
        v->offset[k] = json_number_value(json_object_get(o, "offset_m"));
        /* the circumferential strain is the hoop stretch minus one: r = R (1 + e) */
        for (size_t s = 0; s < n; s++) f[5][s] = (rref[s] + v->offset[k]) * (1.0 + f[1][s]);
        memcpy(v->field[k], f, sizeof f);
        v->n_off++;
    }
    free(rref);
    if (!v->n_off) return wt_error_set(err, WT_ENODATA, "", "the strain section has no offsets with strains to export");
    return WT_OK;
}

void wt__motion_view_free(wt__motion_view *v)
{
    free(v->v), free(v->tri), free(v->t), free(v->pos), free(v->ax), free(v->ay), free(v->speed), free(v->depth);
    memset(v, 0, sizeof *v);
}

static wt_status read_surface(json_t *body, wt__motion_view *v, wt_error *err)
{
    json_t *surf = json_object_get(body, "surface"), *tri = json_object_get(surf, "triangles");
    v->nv = json_array_size(json_object_get(surf, "vertices_m"));
    v->nt = json_array_size(tri);
    v->v = series3(json_object_get(surf, "vertices_m"), v->nv);
    v->tri = v->nt ? malloc(v->nt * sizeof *v->tri) : NULL;
    if (!v->v || !v->tri)
        return wt_error_set(err, WT_ENODATA, "",
                            "the projectile's surface over its trajectory needs the body section's surface (add \"body\" to "
                            "the case's outputs; a zero-thickness disc has none)");
    for (size_t i = 0; i < v->nt; i++)
        for (size_t d = 0; d < 3; d++) {
            json_t *e = json_array_get(json_array_get(tri, i), d);
            json_int_t k = json_is_integer(e) ? json_integer_value(e) : -1;
            if (k < 0 || (size_t)k >= v->nv) return wt_error_set(err, WT_EPARSE, "", "body surface triangle %zu is out of range", i);
            v->tri[i][d] = (unsigned)k;
        }
    json_t *c = json_object_get(body, "center_of_mass_m");
    for (size_t d = 0; d < 3; d++) v->com[d] = json_number_value(json_array_get(c, d));
    return WT_OK;
}

wt_status wt__motion_view_read(json_t *result, wt__motion_view *v, wt_error *err)
{
    memset(v, 0, sizeof *v);
    json_t *tr = json_object_get(result, "trajectory");
    size_t ns = json_array_size(json_object_get(tr, "t_s"));
    if (ns < 1) return wt_error_set(err, WT_ENODATA, "", "the trajectory has no samples");
    wt_status s = read_surface(json_object_get(result, "body"), v, err);
    if (s != WT_OK) {
        wt__motion_view_free(v);
        return s;
    }
    v->ns = ns;
    v->t = series(json_object_get(tr, "t_s"), ns);
    v->pos = series3(json_object_get(tr, "position_m"), ns);
    v->ax = series3(json_object_get(tr, "axis_x"), ns);
    v->ay = series3(json_object_get(tr, "axis_y"), ns);
    v->speed = series(json_object_get(tr, "speed_mps"), ns);
    v->depth = series(json_object_get(tr, "depth_m"), ns);
    if (!v->t || !v->pos) {
        wt__motion_view_free(v);
        return wt_error_set(err, WT_ENODATA, "", "the trajectory lacks its times or positions");
    }
    return WT_OK;
}
