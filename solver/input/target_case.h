/* target_case.h - reading the target section of a case (solver/input/target_case.c). The
 * CLI's reading of a voxel grid's files, wt_target_inline_files, is public: include/wt/case.h.
 */
#ifndef WT_TARGET_CASE_H
#define WT_TARGET_CASE_H

#include <jansson.h>

#include <wt/case.h>

#include "parse.h"
#include "target.h"

/* Reads the target section sec (borrowed) into *out, writing the resolved section into res
 * (borrowed; may be NULL). Errors name the field by its JSON pointer. On error *out may hold a
 * partial grid: release it with wt__target_spec_clear(). */
wt_status wt__target_spec_parse(wt_parser *p, json_t *sec, json_t *res, wt_target_spec *out);

#endif
