/* waves_json.h - the `waves` result section (solver/output/waves_json.c). */
#ifndef WT_WAVES_JSON_H
#define WT_WAVES_JSON_H

#include <jansson.h>

#include "waves.h"

/* The section for result o of spec s (new reference, NULL on allocation failure). */
json_t *wt__waves_out_json(const wt_waves_out *o, const wt_waves_spec *s);

#endif
