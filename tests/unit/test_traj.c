/* test_traj.c - the trajectory record's two yaw angles (traj.h): against the current velocity and
 * against the initial line of flight, and their JSON series. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "traj.h"
#include "traj_json.h"

#include <jansson.h>

int main(void)
{
    wt_vec3 d = wt_v3_unit(wt_v3(1, 2, 0.5));
    wt_traj tr;
    wt__traj_init(&tr);
    tr.direction = d;
    const double yaws[3] = {0.3, 1.2, 2.9};
    for (int k = 0; k < 3; k++) {
        wt_traj_sample s;
        memset(&s, 0, sizeof s);
        wt__traj_initial_rotation(d, yaws[k], s.rot);
        s.v = k < 2 ? wt_v3_scale(d, 10.0) : wt_v3(0, 0, 0); /* the last sample at rest */
        wt__traj_sample_set_yaw(&s);
        CHECK_ABS(wt__traj_sample_yaw_flight(&s, d), yaws[k], 1e-12, "yaw against the line of flight = %g rad", yaws[k]);
        if (k < 2) CHECK_ABS(s.yaw, yaws[k], 1e-12, "moving along the line of flight the two yaws agree");
        CHECK(wt__traj_push(&tr, &s) == WT_OK, "push");
    }
    CHECK(tr.s[2].yaw == 0.0, "at rest the velocity yaw is undefined (0) while the flight yaw is not");
    json_t *j = wt__traj_to_json(&tr, NULL);
    json_t *a = json_object_get(j, "yaw_flight_rad");
    CHECK(json_array_size(a) == 3 && fabs(json_real_value(json_array_get(a, 2)) - 2.9) < 1e-12,
          "trajectory.yaw_flight_rad series beside yaw_rad");
    json_decref(j);
    json_t *pen = json_object();
    wt__traj_summary_json(&tr, pen);
    CHECK_ABS(json_real_value(json_object_get(pen, "final_yaw_flight_rad")), 2.9, 1e-12, "penetration.final_yaw_flight_rad");
    json_decref(pen);
    wt__traj_clear(&tr);
    return check_done();
}
