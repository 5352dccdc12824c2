/* target_json.h - the regions of a target as JSON (solver/output/target_json.c). */
#ifndef WT_TARGET_JSON_H
#define WT_TARGET_JSON_H

#include <jansson.h>

#include "target.h"

/* [{"region", "material" (name), "fluid", "volume_m3" (null when unbounded)}] (new reference;
 * NULL on allocation failure). */
json_t *wt__target_regions_json(const wt_target *t);

#endif
