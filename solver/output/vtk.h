/* vtk.h - the VTK exports (legacy .vtk, XML PolyData .vtp, .pvd collections packed in a tar
 * archive), written from typed views of the result's sections (vtk_view.c reads them from the
 * result document, so that the server exports a stored result).
 *
 * What ParaView gets (docs/architecture.md, "VTK for ParaView"):
 *   tract.vtk       the permanent cavity as a closed tube with its centre line; point data
 *                   r_permanent_m (the active scalars), NORMALS, and s_m, r_temporary_max_m,
 *                   r_damage_m, r_initial_m, material (index into the field-data string array
 *                   material_names) and, with a strain section, the wall strains
 *                   wall_radial, wall_circumferential (hoop), wall_axial, wall_max_principal and
 *                   wall_max_principal_over_time, with strain_valid (0 where the result has
 *                   null: ASCII VTK has no NaN, such values are written 0).
 *   strain.vtk      one open cylinder per strain offset, at the deformed radius of the material
 *                   that lies offset_m beyond the wall in the reference configuration:
 *                   r = (r_reference + offset) (1 + circumferential); point data max_principal
 *                   (active), max_principal_over_time, radial, circumferential, axial, offset_m,
 *                   s_m, strain_valid (as above).
 *   tract.tar       the temporary cavity r(s, t) over time: cavity.pvd and cavity_NNNN.vtp.
 *   trajectory.tar  the projectile's surface moved along its trajectory: projectile.pvd and
 *                   projectile_NNNN.vtp (needs the body section's surface).
 * Times in a .pvd are seconds from first contact, the time of the trajectory's t_s and of the
 * tract's t_pass_s, so that ParaView plays the two collections together.
 */
#ifndef WT_VTK_H
#define WT_VTK_H

#include <stddef.h>

#include <wt/base.h>

/* A point-data array: ncomp (1 or 3) values a point. */
typedef struct wt__vtk_array {
    const char *name;
    int ncomp, is_int;
    double *v;
} wt__vtk_array;

#define WT__VTK_MAX_ARRAYS 24

/* Polygonal data: points, triangles, at most one polyline, point data (a[0] the active
 * scalars), optional normals and a field-data string array of material names. */
typedef struct wt__vtk_poly {
    size_t np, cap;
    double *x;       /* 3 np */
    size_t *station; /* np: the station (ring) each point belongs to, for per-station values */
    double *normals; /* 3 np, NULL when none */
    size_t ntri, cap_tri;
    unsigned (*tri)[3];
    size_t nline;
    size_t *line;
    size_t na;
    wt__vtk_array a[WT__VTK_MAX_ARRAYS];
    const char *const *names; /* borrowed */
    size_t n_names;
    size_t nfield; /* one-value field-data arrays of a .vtp (besides TimeValue) */
    struct {
        const char *name;
        double v;
    } field[4];
    int failed; /* out of memory somewhere */
} wt__vtk_poly;

void wt__vtk_poly_free(wt__vtk_poly *p);
/* Adds a point-data array whose value at each point is vals[station of the point] (ncomp
 * values each); vals may be NULL (the array is then left out). */
void wt__vtk_station_array(wt__vtk_poly *p, const char *name, const double *vals, int ncomp, int is_int);

/* A centre line: n points c, unit tangents T and normals N (3 n each, borrowed). */
typedef struct wt__vtk_path {
    size_t n;
    const double *c, *T, *N;
} wt__vtk_path;

#define WT__VTK_RING 24

/* Appends a tube of WT__VTK_RING points a ring about path, ring k of radius r[k] (at least
 * r_floor, so that no triangle is degenerate), counter-clockwise seen from outside, with
 * outward normals; ring k's points get station station0 + k. closed: end fans to the centre
 * line, whose points follow the rings and become the polyline (normals: the tangent). */
void wt__vtk_tube(wt__vtk_poly *p, const wt__vtk_path *path, const double *r, double r_floor, int closed,
                  size_t station0);

/* Legacy VTK 3.0 ASCII POLYDATA: the active scalars as SCALARS, NORMALS, the other arrays in
 * a FIELD block (read by every VTK reader without ReadAllScalars), material_names as dataset
 * field data. A new NUL-terminated text (*len), NULL when memory ran out. */
char *wt__vtk_legacy(const wt__vtk_poly *p, const char *title, size_t *len);
/* XML PolyData (.vtp, version 1.0, ASCII), the time as field data TimeValue with the one-value
 * arrays of p->field. */
char *wt__vtk_vtp(const wt__vtk_poly *p, double time, size_t *len);

/* An archive's files in order: each(ctx, name, data, len) returns 0 to go on. */
typedef int (*wt__file_fn)(void *ctx, const char *name, const char *data, size_t len);

/* A time series: frames named "<base>_NNNN.vtp" at times t[i], then "<base>.pvd" (a VTK
 * Collection referring to them by those names). frame(ctx, i, &poly) fills frame i. */
wt_status wt__vtk_series(const char *base, size_t n, const double *t, int (*frame)(void *ctx, size_t i, wt__vtk_poly *p),
                         void *fctx, wt__file_fn each, void *ctx, wt_error *err);

/* A POSIX ustar archive of files, built by feeding wt__tar_add as the wt__file_fn. */
typedef struct wt__tar {
    char *p;
    size_t len, cap;
    int failed;
} wt__tar;
int wt__tar_add(void *tar, const char *name, const char *data, size_t len);
/* The end-of-archive blocks; 0, or -1 when memory ran out. */
int wt__tar_finish(wt__tar *t);

#endif
