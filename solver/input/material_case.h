/* material_case.h - reading a material given in a case (solver/input/material_case.c). */
#ifndef WT_MATERIAL_CASE_H
#define WT_MATERIAL_CASE_H

#include <jansson.h>

#include "material.h"
#include "parse.h"

/* Reads a material given in a case: either a library name ("gelatin-20") or an object
 * {"material": "gelatin-20", "E": "...", ...} whose properties override the library entry's
 * (an object without "material" must give density). key names the member of obj holding it.
 * The resolved form (all properties in SI) is written to res[key]. */
wt_status wt__material_parse(wt_parser *p, json_t *obj, const char *key, const char *dflt, wt_material *out,
                            json_t *res);

#endif
