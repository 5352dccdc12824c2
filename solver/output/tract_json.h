/* tract_json.h - the "tract", "strain" and "bleeding" result sections written from the typed
 * results of the tract stages (solver/output/tract_json.c). Each returns a new reference.
 */
#ifndef WT_TRACT_JSON_H
#define WT_TRACT_JSON_H

#include <jansson.h>

#include "cavity.h"
#include "heart.h"
#include "strain.h"

/* tg may be NULL (material names then "air"). */
json_t *wt__tract_to_json(const wt_tract *t, const wt_target *tg);
json_t *wt__strain_to_json(const wt_strain_out *s);
json_t *wt__bleeding_to_json(const wt_bleeding *b);

#endif
