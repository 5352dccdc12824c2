/* outputs.c - which sections and formats a result document has (wt_report_outputs in
 * include/wt/result.h): what the job's links list. The sections and formats come from the
 * table of sections; each export is tried on the document (the tube and time-series formats
 * only read their views, wt__report_has_data), so an empty section (no tract without
 * penetration) lists only what answers with data.
 */
#include <wt/result.h>

#include "report.h"

void wt_report_outputs(json_t *result, void (*each)(void *ctx, const char *section, wt_format f), void *ctx)
{
    for (size_t i = 0; wt_section_at(i); i++) {
        const wt_section *sec = wt_section_at(i);
        if (!sec->output || !json_object_get(result, sec->name)) continue;
        for (int f = 0; f < WT_FMT_COUNT; f++) {
            if (f == WT_FMT_JSON || (wt_section_offers(sec, (wt_format)f) && wt__report_has_data(result, sec->name, (wt_format)f)))
                each(ctx, sec->name, (wt_format)f);
        }
    }
}
