/* fixture.c - targets shared by the unit tests, validation programs and benchmarks (the tract
 * through a ventricle wall into its cavity, for the heart stage). */
#include "fixture.h"

#include <math.h>
#include <string.h>

#include "material.h"

wt_target *fixture_wall_on_blood(double wall)
{
    wt_target_spec ts;
    memset(&ts, 0, sizeof ts);
    ts.kind = WT_TARGET_LAYERS;
    ts.n_layers = 2;
    ts.layers[0].material = *wt_material_find("myocardium");
    ts.layers[0].thickness = wall;
    ts.layers[1].material = *wt_material_find("blood");
    ts.layers[1].thickness = INFINITY;
    wt_target *tg = NULL;
    return wt__target_create(&ts, &tg, NULL) == WT_OK ? tg : NULL;
}
