/* target.h - the target material field: which material is at a point of the target frame.
 *
 * Built from the case's target section (target_spec.h). The field is a set of regions, each
 * with its own material (a "material index" is a region index): for layers, region i is
 * layer i and the inclusions follow the layers; the left ventricle has the regions
 * pericardium, free_wall, cavity and septum (in that order); a voxel grid has one region per
 * entry of its material table. Two regions of the same material still meet at an interface.
 * The region x < 0 in front of a layered target, the space outside the ventricle's outer
 * surface or above its base plane, and voxels of air are air: index -1, no resistance.
 *
 * Left-ventricle placement (target frame, lengths in m): the long axis is parallel to the
 * target z axis, base toward +z; the origin is on the outer (pericardial) surface of the free
 * wall at impact_height above the equator; the ventricle's axis lies at x = the outer radius
 * there, so the target x axis runs inward through pericardium and free wall, across the
 * cavity, through the septum (centred on the far side) and out. A case with
 * {"model": "left_ventricle"} and an impact velocity hits the free wall at normal incidence.
 *
 * Every query is a pure function of an immutable wt_target: safe from any number of threads.
 */
#ifndef WT_TARGET_H
#define WT_TARGET_H

#include <wt/base.h>
#include "material.h"
#include "target_spec.h"
#include "vec3.h"

typedef struct wt_target wt_target;

/* Builds the field from spec (copied; the spec may be freed afterwards). Errors: WT_EINVAL
 * for a spec the parser would have rejected (named by its JSON pointer), WT_ENOMEM. */
wt_status wt__target_create(const wt_target_spec *spec, wt_target **out, wt_error *err);
void wt__target_free(wt_target *t);

wt_target_kind wt__target_get_kind(const wt_target *t);
/* Number of regions and the material of region i (borrowed; valid while t lives; NULL past
 * the end). */
size_t wt__target_material_count(const wt_target *t);
const wt_material *wt__target_material(const wt_target *t, size_t i);
/* Stable name of region i: "layers/0", "inclusions/1", "pericardium", "free_wall", "cavity",
 * "septum", "voxels/3" (voxel value 3). Borrowed; NULL past the end. */
const char *wt__target_region_name(const wt_target *t, size_t i);
/* Volume of region i in m3 from the closed-form geometry (voxel count times cell volume for
 * a grid); INFINITY for an unbounded layer; NAN past the end. */
double wt__target_region_volume(const wt_target *t, size_t i);

/* Index of the region at p (target frame, m), or -1 in air. */
int wt__target_material_index_at(const wt_target *t, wt_vec3 p);
/* The material at p, or NULL in air. */
const wt_material *wt__target_material_at(const wt_target *t, wt_vec3 p);
/* Distance s > 0 along the unit direction d from p to the next change of region: the first
 * s at which the region just before p + s d differs from the region just after (INFINITY
 * when none). An interface through p itself is not counted. For event location and for the
 * tract's material segments. */
double wt__target_next_interface(const wt_target *t, wt_vec3 p, wt_vec3 d);
/* A lower bound (m, >= 0) of the distance from p to the nearest interface: every point
 * closer to p than it lies in p's region. A body whose bounding sphere about p fits in it is
 * wholly in one material, so one point query serves all its surface elements. Exact for
 * slabs and for the outside of an inclusion's bounding sphere; elsewhere a cheap bound (the
 * gauge of a quadric, the cell of a voxel). 0 on an interface. */
double wt__target_clearance(const wt_target *t, wt_vec3 p);
/* Signed distance s along the unit direction d from p to the point where the line
 * p + s d, coming from s = -infinity, first enters target material (the entry point of a
 * line of flight: p may lie before, on or beyond the surface). NAN when the line never meets
 * target material or lies in it from s = -infinity. */
double wt__target_entry_distance(const wt_target *t, wt_vec3 p, wt_vec3 d);

/* A piece of a ray in one region: s0 <= s < s1 along the ray, index -1 for air. */
typedef struct wt_target_segment {
    double s0, s1; /* m */
    int index;
} wt_target_segment;
/* The regions along p + s d for 0 <= s < s_max (s_max may be INFINITY), in order, air
 * included, adjacent segments in different regions; the last ends at s_max. Fills at most
 * cap segments into seg and sets *n. WT_ETOOBIG when more than cap would be needed (seg then
 * holds the first cap), WT_EINVAL for a non-positive s_max or cap 0. */
wt_status wt__target_segments(const wt_target *t, wt_vec3 p, wt_vec3 d, double s_max, wt_target_segment *seg,
                             size_t cap, size_t *n);

/* Axis-aligned box holding all target material (components may be infinite). */
void wt__target_bounds(const wt_target *t, wt_vec3 *lo, wt_vec3 *hi);

/* Its regions as JSON: solver/output/target_json.h; its case section: solver/input/target_case.h. */

/* The material index filling the whole ball of centre c and radius r (-1: the ball is all air),
 * or -2 when the ball may meet an interface. Conservative: -2 is always a correct answer (a
 * geometry that cannot tell cheaply returns it), so callers use it only to skip per-point
 * queries. Thread-safe. */
int wt__target_ball_material(const wt_target *t, wt_vec3 c, double r);

#endif
