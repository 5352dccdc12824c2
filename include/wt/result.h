/* result.h - solving a case and reading its result: the JSON document and the exports of its
 * sections (CSV, VTK, STL, Pulse, BioGears).
 *
 * wt_run fills the typed results of the stages; the JSON document is built from them when it
 * is first asked for (wt_result_json), and the exports are written from them
 * (wt_result_export). A stored document exports to the same bytes (wt_report_export), so the
 * server can serve any format from a stored result without solving again.
 */
#ifndef WT_PUBLIC_RESULT_H
#define WT_PUBLIC_RESULT_H

#include <jansson.h>
#include <stddef.h>

#include <wt/base.h>
#include <wt/case.h>

typedef struct wt_result wt_result;

/* Solves c. pg may be NULL; when given, its report callback sees progress in percent, its
 * cancel flag is polled, and on failure pg->err holds the details. *out is NULL on failure. */
wt_status wt_run(const wt_case *c, wt_result **out, wt_progress *pg);
void wt_result_free(wt_result *r);
/* The result document (borrowed; lives as long as r), built from r's typed results on the
 * first call and kept: a caller that never asks for it never pays for it. NULL when out of
 * memory. The first call writes into r: do not make it from two threads at once on the same
 * result. A result does not refer to its case (the case may be freed first). */
json_t *wt_result_json(const wt_result *r);

typedef enum wt_format {
    WT_FMT_JSON,
    WT_FMT_CSV,
    WT_FMT_VTK,
    WT_FMT_STL,
    WT_FMT_PULSE,
    WT_FMT_BIOGEARS,
    WT_FMT_TAR, /* a time series for ParaView: a ustar archive of a .pvd collection and its .vtp frames */
    WT_FMT_COUNT
} wt_format;

/* "json", "csv", "vtk", "stl", "pulse", "biogears", "tar" (NULL-terminated); and the media type of each. */
extern const char *const wt_format_names[];
const char *wt_format_media_type(wt_format f);
/* Format by its name (file extension), -1 when unknown. */
int wt_format_from_name(const char *name);

/* The sections of a result, in one table (solver/output/sections.c): the outputs a case may ask
 * for come first, in the order of its "outputs" bits, then the sections every projectile result
 * has. The server serves the outputs at /v1/jobs/ID/<name>[.<format>]; `wt run --section` takes
 * any name. */
typedef enum wt_section_id {
    WT_SECTION_PENETRATION,
    WT_SECTION_BODY,
    WT_SECTION_TRAJECTORY,
    WT_SECTION_TRACT,
    WT_SECTION_STRAIN,
    WT_SECTION_BLEEDING,
    WT_SECTION_WAVES,
    WT_SECTION_RETARDATION,
    WT_SECTION_SOLVER,
    WT_SECTION_COUNT
} wt_section_id;

/* A key of a section: its name ("depth_m"), or for a nested key its path inside the section,
 * members joined by '/' ("threshold/static_limit_mps"), the member "*" standing for every
 * element of an array (the entry depth of each layer crossed: layers, *, entry_depth_m so
 * joined); "key_point_*_m" stands for a numbered family.
 * unit: the SI unit of its number or of each element of its series ("m", "m/s", "m3", "1" for
 * a pure number; NULL for text, flags, counts and objects), the same as the unit its
 * description in schema/result.schema.json ends with (there "m^3", "dimensionless"); what: a
 * short description (may be NULL). */
typedef struct wt_section_key {
    const char *key;
    const char *unit;
    const char *what;
} wt_section_key;

typedef struct wt_section {
    const char *name;   /* the result member: "penetration", "tract", ... */
    const char *stage;  /* the stage that writes it */
    int output;         /* a case's "outputs" may name it; the server serves it */
    unsigned formats;   /* bit (1u << f) for each wt_format it exports to */
    const wt_section_key *keys;
    size_t n_keys;
} wt_section;

/* Row i of the table (NULL for i >= WT_SECTION_COUNT); the row named name (NULL if none). */
const wt_section *wt_section_at(size_t i);
const wt_section *wt_section_find(const char *name);
/* Nonzero when section s exports to format f. */
int wt_section_offers(const wt_section *s, wt_format f);
/* The names of the outputs ("penetration" ... "waves"), NULL-terminated. */
const char *const *wt_output_names(void);

/* Exports result[section] in format f into a malloc'd buffer (*buf, *len; NUL-terminated for
 * text formats). Errors: WT_ENOTFOUND (no such section in the result), WT_EUNSUPPORTED
 * (format not offered by that section, by the table above), WT_ENODATA (a section without the
 * series the format needs). The VTK exports (solver/output/vtk.h): tract.vtk the permanent
 * cavity tube with its radii, materials and wall strains; strain.vtk the offset cylinders;
 * tract.tar the temporary cavity over time (cavity.pvd + cavity_NNNN.vtp); trajectory.tar the
 * projectile's surface along its trajectory (projectile.pvd + projectile_NNNN.vtp; needs the
 * body section). */
wt_status wt_report_export(json_t *result, const char *section, wt_format f, char **buf, size_t *len,
                           wt_error *err);

/* The files of an archive format (WT_FMT_TAR) one by one, in archive order: each(ctx, name,
 * data, len) with a plain file name (no directory), returning 0 to go on (nonzero stops with
 * WT_EIO). What `wt run --format tar --dir DIR` writes to DIR. */
wt_status wt_report_files(json_t *result, const char *section, wt_format f,
                          int (*each)(void *ctx, const char *name, const char *data, size_t len), void *ctx, wt_error *err);

/* Exports section of r in format f, as wt_report_export(wt_result_json(r), ...) would, byte for
 * byte, but written from r's typed results: the tract's VTK and STL, the trajectory's VTK and the
 * bleeding's Pulse and BioGears scenarios never build the document. Same errors. */
wt_status wt_result_export(const wt_result *r, const char *section, wt_format f, char **buf, size_t *len,
                           wt_error *err);

/* Calls each(ctx, section, format) for every section of result and every format that
 * wt_report_export answers with data for it (JSON always), in section then format order. */
void wt_report_outputs(json_t *result, void (*each)(void *ctx, const char *section, wt_format f), void *ctx);

typedef enum wt_unit_system { WT_UNITS_SI, WT_UNITS_IMPERIAL } wt_unit_system;
/* "si", "imperial"; the system by its name, -1 when unknown. */
int wt_unit_system_from_name(const char *name);
/* A short human summary of a result (outcome, depth, speeds, tract, bleeding, waves, warnings),
 * numbers to 4 significant digits in the chosen units: *text is malloc'd, NUL-terminated.
 * The same text for bin/wt run --summary and GET /v1/jobs/ID/summary. */
wt_status wt_report_summary(json_t *result, wt_unit_system units, char **text, wt_error *err);

#endif
