/* result_export.c - wt_result_export(): a section of a result in one of its formats. The
 * trajectory's path (VTK) is written from its record and the Pulse and BioGears scenarios from
 * the bleeding stage (result_data.h); JSON, CSV, the tract's tube, the strain's cylinders and
 * the time series from the result document (result_json.c, built once from the same typed
 * results), through wt_report_export. The bytes are those wt_report_export writes.
 */
#include <stdlib.h>

#include "report.h"
#include "result_data.h"

/* Whether the result has section id (as its document has the member). */
static int has_section(const wt_result *r, wt_section_id id)
{
    switch (id) {
    case WT_SECTION_PENETRATION:
    case WT_SECTION_RETARDATION: return r->has_projectile;
    case WT_SECTION_BODY:
    case WT_SECTION_TRAJECTORY: return r->has_projectile && WT__RESULT_ASKED(r, id);
    case WT_SECTION_TRACT: return r->tract.tract && WT__RESULT_ASKED(r, id);
    case WT_SECTION_STRAIN: return r->tract.strain != NULL;
    case WT_SECTION_BLEEDING: return r->tract.bleeding != NULL;
    case WT_SECTION_WAVES: return r->waves != NULL;
    case WT_SECTION_SOLVER: return 1;
    default: return 0;
    }
}

wt_status wt_result_export(const wt_result *r, const char *section, wt_format f, char **buf, size_t *len,
                           wt_error *err)
{
    *buf = NULL;
    *len = 0;
    const wt_section *row = wt_section_find(section);
    wt_section_id id = (wt_section_id)WT_SECTION_COUNT;
    for (size_t i = 0; row && i < WT_SECTION_COUNT; i++)
        if (wt_section_at(i) == row) id = (wt_section_id)i;
    wt_status s = wt__export_check(section, f, row && has_section(r, id), err);
    if (s != WT_OK) return s;
    wt_export_src src = {NULL, section, NULL, NULL};
    wt_bleed_src bleed;
    wt_traj own;
    wt__traj_init(&own);
    if ((f == WT_FMT_VTK && (id == WT_SECTION_TRACT || id == WT_SECTION_STRAIN)) || (f == WT_FMT_STL && id == WT_SECTION_TRACT) ||
        f == WT_FMT_TAR) {
        /* the tube, the offset cylinders and the time series join sections: written from the
         * views of the document (vtk_view.h), the bytes of wt_report_export by construction */
        json_t *doc = wt_result_json(r);
        return doc ? wt_report_export(doc, section, f, buf, len, err) : wt_error_set(err, WT_ENOMEM, "", "out of memory");
    }
    if (f == WT_FMT_JSON || f == WT_FMT_CSV) {
        json_t *doc = wt_result_json(r);
        if (!doc) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
        src.sec = json_object_get(doc, section);
    } else if (id == WT_SECTION_TRAJECTORY) {
        src.traj = wt__result_record(r, &own, &s);
        if (s != WT_OK) s = wt_error_set(err, s, "", "out of memory");
    } else if (id == WT_SECTION_BLEEDING) {
        wt__bleed_src_typed(r->tract.bleeding, &bleed);
        src.bleed = &bleed;
    }
    if (s == WT_OK) s = wt__export_write(&src, f, buf, len, err);
    wt__traj_clear(&own);
    return s;
}
