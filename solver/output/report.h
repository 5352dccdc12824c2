/* report.h - building result sections and exporting them (JSON, CSV; VTK, STL and the
 * physiology-engine fragments for the tract and bleeding sections).
 *
 * The exports are written from typed views of the stage results (wt_result_export: from the
 * result's own typed results; wt_report_export: from a stored document, read once into the
 * same views), so the server can serve any format from a stored result without solving again.
 */
#ifndef WT_REPORT_H
#define WT_REPORT_H

#include <jansson.h>
#include <stddef.h>

#include <wt/jsontext.h>
#include <wt/result.h>

#include <wt/base.h>
#include "bleed_schedule.h"
#include "cavity.h"
#include "strain.h"
#include "traj.h"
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

/* What one export is written from: the section object (JSON, CSV), and the typed views of the
 * formats that have them (each NULL when not given: traj for the trajectory's VTK, bleed for
 * Pulse and BioGears; the tract's tube and the time series take the views of vtk_view.h). */
typedef struct wt_export_src {
    json_t *sec;
    const char *section;
    const wt_traj *traj;
    const wt_bleed_src *bleed;
} wt_export_src;
/* WT_ENOTFOUND when the section is not present, WT_EUNSUPPORTED when the table of sections
 * does not offer f for it. */
wt_status wt__export_check(const char *section, wt_format f, int present, wt_error *err);
/* Writes src in format f into a malloc'd buffer (as wt_report_export). */
wt_status wt__export_write(const wt_export_src *src, wt_format f, char **buf, size_t *len, wt_error *err);

#endif
