/* traj_json.c - the trajectory record (solver/trajectory/traj.h) as JSON: the "trajectory"
 * section (series over the samples: time, depth, speed, position, velocity, angular velocity,
 * body axes, yaw, force, moment, work, material, and the key points' paths) and the summary
 * members of the "penetration" section.
 */
#include "traj_json.h"

#include <stddef.h>
#include <stdio.h>

#include "report.h"

static json_t *vec_series(const wt_traj *tr, size_t offset)
{
    json_t *a = json_array();
    for (size_t i = 0; i < tr->n; i++) {
        const wt_vec3 *v = (const wt_vec3 *)((const char *)&tr->s[i] + offset);
        json_array_append_new(a, wt__json_vec3(*v));
    }
    return a;
}

static json_t *axis_series(const wt_traj *tr, int col)
{
    json_t *a = json_array();
    for (size_t i = 0; i < tr->n; i++)
        json_array_append_new(a, wt__json_vec3(wt_v3(tr->s[i].rot[0][col], tr->s[i].rot[1][col], tr->s[i].rot[2][col])));
    return a;
}

json_t *wt__traj_to_json(const wt_traj *tr, const wt_target *target)
{
    json_t *o = json_object(), *t = json_array(), *depth = json_array(), *speed = json_array(), *yaw = json_array(),
           *work = json_array(), *mat = json_array(), *yaw_flight = json_array();
    for (size_t i = 0; i < tr->n; i++) {
        const wt_traj_sample *s = &tr->s[i];
        json_array_append_new(t, json_real(s->t));
        json_array_append_new(depth, json_real(wt_v3_dot(wt_v3_sub(s->x, tr->start), tr->direction)));
        json_array_append_new(speed, json_real(wt_v3_norm(s->v)));
        json_array_append_new(yaw, json_real(s->yaw));
        json_array_append_new(yaw_flight, json_real(wt__traj_sample_yaw_flight(s, tr->direction)));
        json_array_append_new(work, json_real(s->work));
        const wt_material *m = target && s->material >= 0 ? wt__target_material(target, (size_t)s->material) : NULL;
        json_array_append_new(mat, json_string(m ? m->name : "air"));
    }
    json_object_set_new(o, "t_s", t);
    json_object_set_new(o, "depth_m", depth);
    json_object_set_new(o, "speed_mps", speed);
    json_object_set_new(o, "position_m", vec_series(tr, offsetof(wt_traj_sample, x)));
    json_object_set_new(o, "velocity_mps", vec_series(tr, offsetof(wt_traj_sample, v)));
    json_object_set_new(o, "angular_velocity_radps", vec_series(tr, offsetof(wt_traj_sample, omega)));
    json_object_set_new(o, "axis_x", axis_series(tr, 0));
    json_object_set_new(o, "axis_y", axis_series(tr, 1));
    json_object_set_new(o, "yaw_rad", yaw);
    json_object_set_new(o, "yaw_flight_rad", yaw_flight);
    json_object_set_new(o, "force_n", vec_series(tr, offsetof(wt_traj_sample, force)));
    json_object_set_new(o, "moment_nm", vec_series(tr, offsetof(wt_traj_sample, moment)));
    json_object_set_new(o, "work_j", work);
    json_object_set_new(o, "material", mat);
    /* Key points: key_point_<i>_m, x + rot (k - com) per sample. */
    for (size_t k = 0; k < tr->n_key_points; k++) {
        json_t *a = json_array();
        wt_vec3 rel = wt_v3_sub(tr->key_points[k], tr->body_com);
        for (size_t i = 0; i < tr->n; i++)
            json_array_append_new(a, wt__json_vec3(wt_v3_add(tr->s[i].x, wt_m3_apply(tr->s[i].rot, rel))));
        char key[48];
        snprintf(key, sizeof key, "key_point_%zu_m", k);
        json_object_set_new(o, key, a);
    }
    return o;
}

void wt__traj_summary_json(const wt_traj *tr, json_t *pen)
{
    json_object_set_new(pen, "model", json_string(tr->model ? tr->model : "?"));
    json_object_set_new(pen, "outcome", json_string(wt__outcome_names[tr->outcome]));
    json_object_set_new(pen, "depth_m", json_real(tr->depth));
    json_object_set_new(pen, "exit_velocity_mps", json_real(tr->exit_velocity));
    json_object_set_new(pen, "time_of_flight_s", json_real(tr->time));
    json_object_set_new(pen, "lateral_deviation_m", json_real(tr->lateral_deviation));
    json_object_set_new(pen, "max_yaw_rad", json_real(tr->max_yaw));
    json_object_set_new(pen, "kinetic_energy_lost_j", json_real(tr->kinetic_energy_lost));
    json_object_set_new(pen, "entry_point_m", wt__json_vec3(tr->entry_point));
    if (tr->n) {
        const wt_traj_sample *last = &tr->s[tr->n - 1];
        json_object_set_new(pen, "final_position_m", wt__json_vec3(last->x));
        json_object_set_new(pen, "final_axis", wt__json_vec3(wt_v3(last->rot[0][0], last->rot[1][0], last->rot[2][0])));
        json_object_set_new(pen, "work_j", json_real(last->work));
        json_object_set_new(pen, "final_yaw_flight_rad", json_real(wt__traj_sample_yaw_flight(last, tr->direction)));
    }
    json_object_set_new(pen, "max_depth_time_s", json_real(tr->max_depth_time));
    if (tr->ode_steps > 0) {
        json_object_set_new(pen, "ode_steps", json_integer(tr->ode_steps));
        json_object_set_new(pen, "rhs_evals", json_integer(tr->rhs_evals));
        json_object_set_new(pen, "orientation_drift", json_real(tr->orientation_drift));
    }
}
