/* traj_json.h - the trajectory record as JSON (solver/output/traj_json.c). */
#ifndef WT_TRAJ_JSON_H
#define WT_TRAJ_JSON_H

#include <jansson.h>

#include "target.h"
#include "traj.h"

/* The "trajectory" section (series of every sample; target may be NULL) and the summary
 * fields of the "penetration" section (added to pen). New references / borrowed pen. */
json_t *wt__traj_to_json(const wt_traj *tr, const wt_target *target);
void wt__traj_summary_json(const wt_traj *tr, json_t *pen);

#endif
