/* traj.c - the trajectory record (see traj.h): storage and yaw (its JSON form:
 * solver/output/traj_json.c). */
#include "traj.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *const wt__outcome_names[] = {"stopped", "perforated", "no_penetration", "ricochet", NULL};

void wt__traj_init(wt_traj *tr) { memset(tr, 0, sizeof *tr); }

void wt__traj_clear(wt_traj *tr)
{
    if (!tr) return;
    free(tr->s);
    free(tr->cross);
    memset(tr, 0, sizeof *tr);
}

wt_status wt__traj_push(wt_traj *tr, const wt_traj_sample *s)
{
    if (tr->n == tr->cap) {
        size_t nc = tr->cap ? 2 * tr->cap : 256;
        wt_traj_sample *ns = realloc(tr->s, nc * sizeof *ns);
        if (!ns) return WT_ENOMEM;
        tr->s = ns;
        tr->cap = nc;
    }
    tr->s[tr->n++] = *s;
    return WT_OK;
}

wt_status wt__traj_push_crossing(wt_traj *tr, const wt_traj_crossing *c)
{
    if (tr->n_cross == tr->cap_cross) {
        size_t nc = tr->cap_cross ? 2 * tr->cap_cross : 8;
        wt_traj_crossing *ns = realloc(tr->cross, nc * sizeof *ns);
        if (!ns) return WT_ENOMEM;
        tr->cross = ns;
        tr->cap_cross = nc;
    }
    tr->cross[tr->n_cross++] = *c;
    return WT_OK;
}

void wt__traj_sample_set_yaw(wt_traj_sample *s)
{
    double sp = wt_v3_norm(s->v);
    if (!(sp > 0)) {
        s->yaw = 0;
        return;
    }
    wt_vec3 ax = wt_v3(s->rot[0][0], s->rot[1][0], s->rot[2][0]);
    double c = wt_v3_dot(ax, s->v) / sp;
    s->yaw = acos(c > 1 ? 1 : c < -1 ? -1 : c);
}

double wt__traj_sample_yaw_flight(const wt_traj_sample *s, wt_vec3 direction)
{
    double c = s->rot[0][0] * direction.x + s->rot[1][0] * direction.y + s->rot[2][0] * direction.z;
    return acos(c > 1 ? 1 : c < -1 ? -1 : c);
}

void wt__traj_initial_rotation(wt_vec3 d, double yaw, double rot[3][3])
{
    wt_vec3 x = wt_v3_unit(d);
    wt_vec3 ref = fabs(x.y) < 0.9 ? wt_v3(0, 1, 0) : wt_v3(0, 0, 1);
    wt_vec3 y = wt_v3_unit(wt_v3_axpy(-wt_v3_dot(ref, x), x, ref));
    wt_vec3 z = wt_v3_cross(x, y);
    double c = cos(yaw), s = sin(yaw);
    wt_vec3 xr = wt_v3_add(wt_v3_scale(x, c), wt_v3_scale(y, s));
    wt_vec3 yr = wt_v3_add(wt_v3_scale(x, -s), wt_v3_scale(y, c));
    const wt_vec3 cols[3] = {xr, yr, z};
    for (int j = 0; j < 3; j++) {
        rot[0][j] = cols[j].x;
        rot[1][j] = cols[j].y;
        rot[2][j] = cols[j].z;
    }
}
