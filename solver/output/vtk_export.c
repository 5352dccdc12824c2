/* vtk_export.c - the tract, strain, cavity and projectile exports of vtk.h, written from the
 * typed views of vtk_view.h: the permanent tract (legacy VTK and STL), the offset strain
 * cylinders, and the two time series (.pvd + .vtp frames).
 *
 * Tube radius: the permanent radius, floored at 1e-3 of its largest value so that no triangle
 * is degenerate where the cavity closes (the point data keep the true radius).
 * Cavity frames: r(s, t) = 0 before the centre of mass passes station s (t < t_pass), then the
 * lattice's r(s, t_pass + tau) interpolated in tau and held at its last value, as the viewer
 * (server/www/scene.js) draws it. The frames are spaced by the lattice's output step tau_s[1] -
 * tau_s[0] from t = 0 to the last station's t_pass plus the last tau, at most
 * WT__CAVITY_MAX_FRAMES (60; the step is widened to stay within it); point data r_m (the true
 * radius, 0 ahead of the projectile), s_m, open (1 once passed) and material.
 * Projectile frames: one a trajectory sample (WT__SERIES_MAX_FRAMES = 100 spread evenly, the
 * first and last among them, when there are more), the body surface x_body placed at position + R (x_body - com) with
 * R = [axis_x axis_y axis_x x axis_y] (the identity when the trajectory has no axes), the
 * sample's speed_mps and depth_m as field data.
 */
#include "vtk_view.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <wt/jsontext.h>

#define WT__CAVITY_MAX_FRAMES 60
#define WT__SERIES_MAX_FRAMES 100

static double largest(const double *x, size_t n)
{
    double m = 0;
    for (size_t i = 0; i < n; i++)
        if (isfinite(x[i])) m = fmax(m, x[i]);
    return m;
}

static void tract_arrays(wt__vtk_poly *p, const wt__tract_view *v)
{
    wt__vtk_station_array(p, "r_permanent_m", v->rp, 1, 0);
    wt__vtk_station_array(p, "s_m", v->s, 1, 0);
    wt__vtk_station_array(p, "r_temporary_max_m", v->rt, 1, 0);
    wt__vtk_station_array(p, "r_damage_m", v->rd, 1, 0);
    wt__vtk_station_array(p, "r_initial_m", v->ri, 1, 0);
    wt__vtk_station_array(p, "material", v->mat, 1, 1);
    static const char *const names[5] = {"wall_radial", "wall_circumferential", "wall_axial", "wall_max_principal",
                                         "wall_max_principal_over_time"};
    for (int k = 0; k < 5; k++) wt__vtk_station_array(p, names[k], v->eps[k], 1, 0);
    /* ASCII VTK has no NaN: a station without a strain (null in the result) reads 0 there and
     * strain_valid 0, which ParaView's Threshold filter takes out */
    double *valid = v->eps[3] ? malloc(v->n * sizeof *valid) : NULL;
    for (size_t k = 0; valid && k < v->n; k++) valid[k] = isfinite(v->eps[3][k]);
    wt__vtk_station_array(p, "strain_valid", valid, 1, 1);
    free(valid);
    p->names = v->names;
    p->n_names = v->n_names;
}

char *wt__vtk_tract_text(const wt__tract_view *v, size_t *len)
{
    wt__vtk_poly p = {0};
    wt__vtk_path path = {v->n, v->c, v->T, v->N};
    double rmax = largest(v->rp, v->n);
    wt__vtk_tube(&p, &path, v->rp, rmax > 0 ? 1e-3 * rmax : 1e-9, 1, 0);
    tract_arrays(&p, v);
    char *t = wt__vtk_legacy(&p, "woundtract tract: permanent cavity surface and centreline (m)", len);
    wt__vtk_poly_free(&p);
    return t;
}

char *wt__stl_tract_text(const wt__tract_view *v, size_t *len)
{
    wt__vtk_poly p = {0};
    wt__vtk_path path = {v->n, v->c, v->T, v->N};
    double rmax = largest(v->rp, v->n);
    wt__vtk_tube(&p, &path, v->rp, rmax > 0 ? 1e-3 * rmax : 1e-9, 1, 0);
    char *buf = NULL;
    size_t n = 0;
    FILE *f = p.failed ? NULL : open_memstream(&buf, &n);
    if (!f) {
        wt__vtk_poly_free(&p);
        return NULL;
    }
    fprintf(f, "solid woundtract_tract\n");
    for (size_t i = 0; i < p.ntri; i++) {
        const double *p0 = p.x + 3 * p.tri[i][0], *p1 = p.x + 3 * p.tri[i][1], *p2 = p.x + 3 * p.tri[i][2];
        double u[3], w[3], nn[3];
        for (int d = 0; d < 3; d++) u[d] = p1[d] - p0[d], w[d] = p2[d] - p0[d];
        nn[0] = u[1] * w[2] - u[2] * w[1];
        nn[1] = u[2] * w[0] - u[0] * w[2];
        nn[2] = u[0] * w[1] - u[1] * w[0];
        double L = sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
        for (int d = 0; d < 3; d++) nn[d] = L > 0 ? nn[d] / L : 0;
        fprintf(f, "  facet normal %.9g %.9g %.9g\n    outer loop\n", nn[0], nn[1], nn[2]);
        for (int k = 0; k < 3; k++) {
            const double *q = p.x + 3 * p.tri[i][k];
            char a[32], b[32], c[32];
            wt_real_text(q[0], WT_REAL_SHORTEST, a);
            wt_real_text(q[1], WT_REAL_SHORTEST, b);
            wt_real_text(q[2], WT_REAL_SHORTEST, c);
            fprintf(f, "      vertex %s %s %s\n", a, b, c);
        }
        fprintf(f, "    endloop\n  endfacet\n");
    }
    fprintf(f, "endsolid woundtract_tract\n");
    wt__vtk_poly_free(&p);
    if (fclose(f) != 0) {
        free(buf);
        return NULL;
    }
    *len = n;
    return buf;
}

char *wt__vtk_strain_text(const wt__tract_view *tv, const wt__strain_view *sv, size_t *len)
{
    size_t n = tv->n, no = sv->n_off;
    wt__vtk_poly p = {0};
    wt__vtk_path path = {n, tv->c, tv->T, tv->N};
    /* one open cylinder per offset; station index k_off * n + k into the concatenated fields */
    double *cat[8];
    for (int f = 0; f < 8; f++) cat[f] = malloc(n * no * sizeof(double));
    int ok = 1;
    for (int f = 0; f < 8; f++) ok = ok && cat[f];
    for (size_t k = 0; ok && k < no; k++) {
        double rmax = largest(sv->field[k][5], n);
        wt__vtk_tube(&p, &path, sv->field[k][5], rmax > 0 ? 1e-3 * rmax : 1e-9, 0, k * n);
        for (size_t s = 0; s < n; s++) {
            for (int f = 0; f < 5; f++) cat[f][k * n + s] = sv->field[k][f] ? sv->field[k][f][s] : NAN;
            cat[5][k * n + s] = sv->offset[k];
            cat[6][k * n + s] = tv->s[s];
            cat[7][k * n + s] = isfinite(cat[3][k * n + s]);
        }
    }
    char *t = NULL;
    if (ok) {
        wt__vtk_station_array(&p, "max_principal", cat[3], 1, 0);
        wt__vtk_station_array(&p, "max_principal_over_time", cat[4], 1, 0);
        wt__vtk_station_array(&p, "radial", cat[0], 1, 0);
        wt__vtk_station_array(&p, "circumferential", cat[1], 1, 0);
        wt__vtk_station_array(&p, "axial", cat[2], 1, 0);
        wt__vtk_station_array(&p, "offset_m", cat[5], 1, 0);
        wt__vtk_station_array(&p, "s_m", cat[6], 1, 0);
        wt__vtk_station_array(&p, "strain_valid", cat[7], 1, 1);
        t = wt__vtk_legacy(&p, "woundtract strain: cylinders at the strain offsets, deformed (m)", len);
    }
    for (int f = 0; f < 8; f++) free(cat[f]);
    wt__vtk_poly_free(&p);
    return t;
}

/* r(s_k, t) of the temporary cavity (0 before the passage). */
static double cavity_r(const wt__tract_view *v, size_t k, double t, double *open)
{
    double dt = t - v->tp[k];
    const double *tau = v->tau, *r = v->rtau + k * v->ntau;
    *open = dt >= 0;
    if (dt < 0) return 0.0;
    if (dt <= tau[0]) return r[0];
    for (size_t j = 0; j + 1 < v->ntau; j++)
        if (dt <= tau[j + 1]) return r[j] + (r[j + 1] - r[j]) * (dt - tau[j]) / (tau[j + 1] - tau[j]);
    return r[v->ntau - 1];
}

typedef struct cavity_ctx {
    const wt__tract_view *v;
    const double *t;
    double floor_r;
} cavity_ctx;

static int cavity_frame(void *ctx, size_t i, wt__vtk_poly *p)
{
    const cavity_ctx *c = ctx;
    const wt__tract_view *v = c->v;
    double *r = malloc(v->n * sizeof *r), *open = malloc(v->n * sizeof *open);
    if (!r || !open) {
        free(r), free(open);
        return -1;
    }
    for (size_t k = 0; k < v->n; k++) r[k] = cavity_r(v, k, c->t[i], &open[k]);
    wt__vtk_path path = {v->n, v->c, v->T, v->N};
    wt__vtk_tube(p, &path, r, c->floor_r, 1, 0);
    free(p->normals); /* ParaView makes its own; a frame is a third smaller without */
    p->normals = NULL;
    wt__vtk_station_array(p, "r_m", r, 1, 0);
    wt__vtk_station_array(p, "s_m", v->s, 1, 0);
    wt__vtk_station_array(p, "open", open, 1, 1);
    wt__vtk_station_array(p, "material", v->mat, 1, 1);
    free(r);
    free(open);
    return p->failed ? -1 : 0;
}

wt_status wt__vtk_cavity_series(const wt__tract_view *v, wt__file_fn each, void *ctx, wt_error *err)
{
    if (!v->ntau || !v->tp)
        return wt_error_set(err, WT_ENODATA, "", "the tract has no temporary cavity r(s, t) to animate");
    double step = v->ntau > 1 ? v->tau[1] - v->tau[0] : 0, end = largest(v->tp, v->n) + v->tau[v->ntau - 1];
    if (!(step > 0)) step = end > 0 ? end / 50 : 1e-3;
    double nf = ceil(end / step - 1e-9) + 1;
    size_t n = nf < WT__CAVITY_MAX_FRAMES ? (size_t)fmax(nf, 2.0) : WT__CAVITY_MAX_FRAMES;
    if (nf > WT__CAVITY_MAX_FRAMES) {
        n = WT__CAVITY_MAX_FRAMES;
        step = end / (double)(n - 1);
    }
    double *t = malloc(n * sizeof *t);
    if (!t) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    for (size_t i = 0; i < n; i++) t[i] = fmin((double)i * step, end);
    double rmax = 0;
    for (size_t i = 0; i < v->n * v->ntau; i++)
        if (isfinite(v->rtau[i])) rmax = fmax(rmax, v->rtau[i]);
    cavity_ctx c = {v, t, rmax > 0 ? 1e-3 * rmax : 1e-9};
    wt_status s = wt__vtk_series("cavity", n, t, cavity_frame, &c, each, ctx, err);
    free(t);
    return s;
}

typedef struct motion_ctx {
    const wt__motion_view *v;
    const size_t *sample;
} motion_ctx;

static int motion_frame(void *ctx, size_t i, wt__vtk_poly *p)
{
    const motion_ctx *c = ctx;
    const wt__motion_view *v = c->v;
    size_t k = c->sample[i];
    const double *pos = v->pos + 3 * k;
    double ax[3] = {1, 0, 0}, ay[3] = {0, 1, 0};
    if (v->ax && v->ay) memcpy(ax, v->ax + 3 * k, sizeof ax), memcpy(ay, v->ay + 3 * k, sizeof ay);
    double az[3] = {ax[1] * ay[2] - ax[2] * ay[1], ax[2] * ay[0] - ax[0] * ay[2], ax[0] * ay[1] - ax[1] * ay[0]};
    p->x = malloc(3 * (v->nv ? v->nv : 1) * sizeof *p->x);
    p->station = calloc(v->nv ? v->nv : 1, sizeof *p->station);
    p->tri = malloc((v->nt ? v->nt : 1) * sizeof *p->tri);
    if (!p->x || !p->station || !p->tri) return -1;
    for (size_t j = 0; j < v->nv; j++) {
        double b[3] = {v->v[3 * j] - v->com[0], v->v[3 * j + 1] - v->com[1], v->v[3 * j + 2] - v->com[2]};
        for (int d = 0; d < 3; d++) p->x[3 * j + (size_t)d] = pos[d] + ax[d] * b[0] + ay[d] * b[1] + az[d] * b[2];
    }
    p->np = p->cap = v->nv;
    memcpy(p->tri, v->tri, v->nt * sizeof *p->tri);
    p->ntri = p->cap_tri = v->nt;
    /* one speed and depth a frame: field data beside TimeValue */
    if (v->speed) p->field[p->nfield].name = "speed_mps", p->field[p->nfield++].v = v->speed[k];
    if (v->depth) p->field[p->nfield].name = "depth_m", p->field[p->nfield++].v = v->depth[k];
    return p->failed ? -1 : 0;
}

wt_status wt__vtk_projectile_series(const wt__motion_view *v, wt__file_fn each, void *ctx, wt_error *err)
{
    /* every sample, or WT__SERIES_MAX_FRAMES of them spread evenly, the first and last included */
    size_t n = v->ns < WT__SERIES_MAX_FRAMES ? v->ns : WT__SERIES_MAX_FRAMES;
    double *t = malloc(n * sizeof *t);
    size_t *sample = malloc(n * sizeof *sample);
    if (!t || !sample) {
        free(t), free(sample);
        return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    }
    for (size_t i = 0; i < n; i++) {
        sample[i] = n > 1 ? (size_t)llround((double)i * (double)(v->ns - 1) / (double)(n - 1)) : 0;
        t[i] = v->t[sample[i]];
    }
    motion_ctx c = {v, sample};
    wt_status s = wt__vtk_series("projectile", n, t, motion_frame, &c, each, ctx, err);
    free(t);
    free(sample);
    return s;
}
