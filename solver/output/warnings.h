/* warnings.h - the result's "warnings" list: inputs and answers outside the range the models
 * were calibrated or validated for (each {"code", "path", "message"}; schema/result.schema.json).
 */
#ifndef WT_WARNINGS_H
#define WT_WARNINGS_H

#include <jansson.h>

/* What a projectile case is checked against (SI). */
typedef struct wt_validity {
    double velocity, v_cal_lo, v_cal_hi; /* impact speed; speeds the law was fitted to (0, 0: unknown) */
    double diameter, ref_diameter;       /* presented diameter of the body and of the reference */
    double density, ref_density;         /* projectile densities (NaN: not defined, no check) */
    double depth, target_extent;         /* penetration depth; target extent along the line of flight (INFINITY: semi-infinite) */
} wt_validity;

/* Appends to warnings (a JSON array, borrowed) an entry for each check v fails. */
void wt__warnings_validity(const wt_validity *v, json_t *warnings);

#endif
