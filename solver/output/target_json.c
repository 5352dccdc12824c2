/* target_json.c - the regions of a target as JSON (for tests and reports): one object per
 * region with its name, material name, fluid flag and volume.
 */
#include "target_json.h"

#include <math.h>

json_t *wt__target_regions_json(const wt_target *t)
{
    json_t *arr = json_array();
    for (size_t i = 0; arr && i < wt__target_material_count(t); i++) {
        const wt_material *m = wt__target_material(t, i);
        double volume = wt__target_region_volume(t, i);
        json_t *o = json_pack("{s:s,s:s,s:b}", "region", wt__target_region_name(t, i), "material", m->name, "fluid",
                              m->fluid);
        if (!o || json_array_append_new(arr, o)) {
            json_decref(arr);
            return NULL;
        }
        json_object_set_new(o, "volume_m3", isfinite(volume) ? json_real(volume) : json_null());
    }
    return arr;
}
