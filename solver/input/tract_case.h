/* tract_case.h - reading the case sections of the tract stages (solver/input/tract_case.c).
 *
 * Each reader takes its section (sec may be NULL: all defaults), writes the resolved form into
 * res and returns a new spec in *out (free with the stage's wt_*_spec_free). Errors name the
 * field by its JSON pointer ("/cavity/lattice/rtol", "/cavity/strain/offsets/2",
 * "/heart/pressure/3/0").
 */
#ifndef WT_TRACT_CASE_H
#define WT_TRACT_CASE_H

#include <jansson.h>

#include "cavity.h"
#include "heart.h"
#include "parse.h"
#include "strain.h"

wt_status wt__cavity_spec_parse(wt_parser *p, json_t *sec, json_t *res, wt_cavity_spec **out);
/* Offsets default to the seed's 0, 2.5, 5, 7.5 and 10 cm (Figures 51-55). */
wt_status wt__strain_spec_parse(wt_parser *p, json_t *sec, json_t *res, wt_strain_spec **out);
/* An empty or non-monotonic waveform is named "/heart/pressure", "/heart/pressure/3/0". */
wt_status wt__heart_spec_parse(wt_parser *p, json_t *sec, json_t *res, wt_heart_spec **out);

#endif
