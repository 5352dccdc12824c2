/* waves_case.h - reading the `waves` section of a case (solver/input/waves_case.c). */
#ifndef WT_WAVES_CASE_H
#define WT_WAVES_CASE_H

#include <jansson.h>

#include "parse.h"
#include "waves.h"

/* Reads the `waves` object `section` (borrowed). The caller has pushed "waves" onto p, so that
 * error paths read "/waves/r_inner"; res (may be NULL) is the caller's resolved `waves` object,
 * into which the SI values and defaults are written (nested objects and arrays are created
 * inside it). On success *out is a new spec (free with wt__waves_spec_free); on error *out is
 * NULL and p->err holds status, JSON pointer and message: WT_EINVAL (type, missing, unknown
 * key, incompatible model/load), WT_ERANGE (value out of range, inconsistent geometry),
 * WT_EUNIT, WT_ETOOBIG (array over its limit), WT_ENOMEM. */
wt_status wt__waves_spec_parse(wt_parser *p, json_t *section, json_t *res, wt_waves_spec **out);

#endif
