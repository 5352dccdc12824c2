/* target_spec.h - the target section of a case, validated and in SI (read by target_case.c,
 * built into a material field by target.c).
 *
 * Target frame (the Newtonian frame of the case): the impact point is at or near the origin
 * and the line of flight has a positive x component. Three kinds of target:
 *  - layers: slabs stacked along a unit vector n (default +x) from the plane n.p = first_face,
 *    intersected with the half-space x >= 0 (the target's front face is x = 0; with the default
 *    n = +x and first_face = 0 the two coincide). Inclusions (spheres, capped cylinders,
 *    ellipsoids) of other materials may replace the layer material inside them.
 *  - left ventricle: a truncated prolate-spheroidal shell (target.h describes the placement).
 *  - voxels: a uint8 grid mapped to materials through a table.
 */
#ifndef WT_TARGET_SPEC_H
#define WT_TARGET_SPEC_H

#include <stddef.h>
#include <stdint.h>

#include <wt/base.h>
#include "material.h"

#define WT_MAX_LAYERS 64
#define WT_MAX_INCLUSIONS 64
/* Largest voxel grid (cells). Inline grids are bounded by the case size cap long before. */
#define WT_MAX_VOXELS (1ul << 26)

typedef struct wt_layer_spec {
    wt_material material;
    double thickness; /* m; INFINITY for a semi-infinite last layer */
} wt_layer_spec;

typedef enum wt_target_kind { WT_TARGET_LAYERS, WT_TARGET_LEFT_VENTRICLE, WT_TARGET_VOXELS } wt_target_kind;

typedef enum wt_inclusion_shape { WT_INCLUSION_SPHERE, WT_INCLUSION_CYLINDER, WT_INCLUSION_ELLIPSOID } wt_inclusion_shape;
/* "sphere", "cylinder", "ellipsoid" (NULL-terminated, indexable by wt_inclusion_shape). */
extern const char *const wt__inclusion_shape_names[];

/* A convex inclusion. axes[k] are its orthonormal local axes in target components (rows).
 * semi[k] are the half-extents along them: sphere r, r, r; ellipsoid a, b, c; cylinder
 * r, r, length/2 with the cylinder's axis along axes[2] (flat caps at +-length/2). */
typedef struct wt_inclusion_spec {
    wt_inclusion_shape shape;
    wt_material material;
    double center[3]; /* m */
    double axes[3][3];
    double semi[3]; /* m, > 0 */
} wt_inclusion_spec;

/* The left-ventricle model: three coaxial prolate spheroids (cavity, myocardium's outer
 * surface, pericardium's outer surface) cut by the base plane. Dimensions in m; defaults and
 * sources in target_case.c. */
typedef struct wt_lv_spec {
    double cavity_diameter;       /* equatorial inner diameter of the myocardium (LVIDd) */
    double cavity_length;         /* endocardial apex to the base plane, along the long axis */
    double wall_thickness;        /* myocardium at the equator (free wall and septum) */
    double apex_thickness;        /* myocardium at the apex */
    double pericardium_thickness; /* uniform over the shell */
    double truncation;            /* base plane height above the equator / cavity long semi-axis, [0, 1) */
    double septum_angle;          /* rad, full azimuthal width of the septal sector, (0, 2 pi) */
    double impact_height;         /* m, height of the target origin above the equator on the free wall */
    wt_material pericardium, myocardium, blood, septum;
} wt_lv_spec;

/* A voxel grid: value v of cell (i, j, k) sits at data[i + nx (j + ny k)]; the cell covers
 * origin + [i, i+1) dx etc. Cells whose value maps to no material are air. */
typedef struct wt_voxel_spec {
    size_t dim[3];
    double spacing[3]; /* m */
    double origin[3];  /* m, the corner of cell (0, 0, 0) with the smallest coordinates */
    int16_t slot_of[256]; /* value -> index into materials, -1 for air */
    size_t n_materials;
    wt_material *materials; /* owned; n_materials entries */
    uint8_t *values;        /* value of each entry of materials (owned) */
    uint8_t *data;          /* owned, dim[0] dim[1] dim[2] bytes */
} wt_voxel_spec;

typedef struct wt_target_spec {
    wt_target_kind kind;
    /* layers */
    size_t n_layers;
    wt_layer_spec layers[WT_MAX_LAYERS];
    double stack_direction[3]; /* unit vector with a non-negative x component; all zero means +x */
    double first_face;         /* m, n.p of the first layer's front face */
    size_t n_inclusions;
    wt_inclusion_spec inclusions[WT_MAX_INCLUSIONS];
    /* left ventricle */
    wt_lv_spec lv;
    /* voxels (owned; NULL unless kind is WT_TARGET_VOXELS) */
    wt_voxel_spec *voxels;
} wt_target_spec;

/* The default target: semi-infinite 20% gelatin from x = 0. */
void wt__target_spec_default(wt_target_spec *t);
/* Frees what the spec owns (the voxel grid) and leaves it empty; t may be NULL. */
void wt__target_spec_clear(wt_target_spec *t);
/* Deep copy of src into dst (dst is overwritten, not cleared). WT_ENOMEM. */
wt_status wt__target_spec_copy(wt_target_spec *dst, const wt_target_spec *src);

#endif
