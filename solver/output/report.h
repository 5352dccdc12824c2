/* report.h - building result sections and exporting them (JSON, CSV; VTK, STL and the
 * physiology-engine fragments for the tract and bleeding sections).
 *
 * Exports work from the result document alone, so the server can serve any format from a
 * stored result without solving again.
 */
#ifndef WT_REPORT_H
#define WT_REPORT_H

#include <jansson.h>
#include <stddef.h>

#include <wt/jsontext.h>
#include <wt/result.h>

#include <wt/base.h>
#include "vec3.h"

/* wt_format, the format names and wt_report_export: include/wt/result.h. */

/* New JSON arrays from C arrays (NaN and infinities become null: JSON has neither). */
json_t *wt__json_series(const double *x, size_t n);
json_t *wt__json_series_stride(const double *x, size_t n, size_t stride);
json_t *wt__json_vec3(wt_vec3 v);
json_t *wt__json_mat3(const double m[3][3]);
/* A real, or null when not finite. */
json_t *wt__json_number(double x);

/* Nonzero when wt_report_export of result's section in format f (offered by the section)
 * would answer with data; the tube and series formats are checked on their views without
 * being written (a time series is megabytes): what the job's links list. */
int wt__report_has_data(json_t *result, const char *section, wt_format f);

struct wt_body;
/* The body section's "surface": {"vertices_m": [[x, y, z], ...] (body frame), "triangles":
 * [[i, j, k], ...]} (outward), or null (solver/output/body_surface.c). */
json_t *wt__body_surface_json(const struct wt_body *b);

#endif
