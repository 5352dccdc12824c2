/* fixture.h - targets shared by the unit tests, validation programs and benchmarks. Not part of
 * libwt. */
#ifndef WT_FIXTURE_H
#define WT_FIXTURE_H

#include "target.h"

/* A ventricle wall in the small: a slab of myocardium `wall` metres thick on a semi-infinite
 * blood cavity (library properties). NULL if the target cannot be built; free with
 * wt__target_free. */
wt_target *fixture_wall_on_blood(double wall);

#endif
