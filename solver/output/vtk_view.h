/* vtk_view.h - typed views of the result's sections that the VTK and STL exports read
 * (vtk_view.c builds them from the result document; vtk_export.c writes them).
 */
#ifndef WT_VTK_VIEW_H
#define WT_VTK_VIEW_H

#include <jansson.h>
#include <stddef.h>

#include <wt/base.h>

#include "vtk.h"

#define WT__VTK_MAX_MATERIALS 64

/* The tract's stations, their radii and materials; the strain section's wall strains at the
 * same stations (NULL without); the temporary cavity r(s, t_pass + tau). */
typedef struct wt__tract_view {
    size_t n;
    double *c, *T, *N;                   /* 3 n */
    double *s, *rp, *rt, *rd, *ri, *tp;  /* n: s_m, r_permanent_m, r_temporary_max_m, r_damage_m, r_initial_m, t_pass_s */
    double *mat;                         /* n: index into names */
    const char *names[WT__VTK_MAX_MATERIALS];
    size_t n_names;
    double *eps[5];                      /* n each or NULL: wall radial, circumferential, axial, max principal, over time */
    size_t ntau;
    double *tau, *rtau;                  /* ntau; n x ntau */
} wt__tract_view;

/* The strain offsets: cylinder k at offset[k] with its strains per station (n each). */
typedef struct wt__strain_view {
    size_t n_off;
    double offset[64];
    double *field[64][6]; /* radial, circumferential, axial, max_principal, max_principal_over_time, r (deformed radius) */
} wt__strain_view;

/* The projectile's surface (body frame) and its motion. */
typedef struct wt__motion_view {
    size_t nv, nt;
    double *v;         /* 3 nv */
    unsigned (*tri)[3];
    double com[3];
    size_t ns;
    double *t, *pos, *ax, *ay, *speed, *depth; /* ns; 3 ns for pos, ax, ay */
} wt__motion_view;

wt_status wt__tract_view_read(json_t *result, wt__tract_view *v, wt_error *err);
void wt__tract_view_free(wt__tract_view *v);
wt_status wt__strain_view_read(json_t *result, const wt__tract_view *tv, wt__strain_view *v, wt_error *err);
void wt__strain_view_free(wt__strain_view *v);
wt_status wt__motion_view_read(json_t *result, wt__motion_view *v, wt_error *err);
void wt__motion_view_free(wt__motion_view *v);

/* The exports (vtk_export.c). */
char *wt__vtk_tract_text(const wt__tract_view *v, size_t *len);
char *wt__stl_tract_text(const wt__tract_view *v, size_t *len);
char *wt__vtk_strain_text(const wt__tract_view *tv, const wt__strain_view *sv, size_t *len);
wt_status wt__vtk_cavity_series(const wt__tract_view *v, wt__file_fn each, void *ctx, wt_error *err);
wt_status wt__vtk_projectile_series(const wt__motion_view *v, wt__file_fn each, void *ctx, wt_error *err);

#endif
