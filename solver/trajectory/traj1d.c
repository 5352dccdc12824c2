/* traj1d.c - closed-form 1-DOF penetration through layers (see traj1d.h).
 *
 * In a layer the law v dv/dx = -R(v) (Eq. 1-28) gives the distance to slow from v_in to v as
 * delta(v_in) - delta(v) and the time as T(v_in) - T(v) (retard.c). A layer of thickness L is
 * crossed when delta(v_in) > L, leaving at v_out = delta^-1(delta(v_in) - L). Samples are
 * uniform in time; within a layer v(t) is the closed-form inverse of T, and the depth follows
 * from v(t) and the known time left to stop (wt__retard_motion_at: delta and T of the layer's
 * entry computed once), with nothing allocated beyond the result's arrays. wt__traj1d_record
 * turns the solution into the trajectory record the later stages and the writers read (the
 * centre on the line of flight, the body axis along it), only when one of them asks.
 */
#include "traj1d.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void wt__traj1d_clear(wt_traj1d *t)
{
    if (!t) return;
    free(t->cross);
    free(t->t);
    free(t->x);
    free(t->v);
    memset(t, 0, sizeof *t);
}

/* Speed at which motion in a layer ends: 0 when the law stops the body in finite time and
 * distance (alpha > 0), else the stop speed. */
static double end_speed(const wt_retard *r, double stop_speed)
{
    return r->alpha > 0 ? 0.0 : stop_speed;
}

wt_status wt__traj1d_solve(const wt_traj1d_layer *layers, size_t n_layers, double v0, double stop_speed,
                          long n_samples, wt_traj1d *out, wt_error *err)
{
    memset(out, 0, sizeof *out);
    if (n_layers == 0 || !(v0 > 0) || n_samples == 1 || n_samples < 0)
        return wt_error_set(err, WT_EINVAL, "", "1-D solve needs a layer, a positive speed and 0 or >= 2 samples");
    out->cross = calloc(n_layers, sizeof *out->cross);
    if (!out->cross) return wt_error_set(err, WT_ENOMEM, "", "out of memory");

    double x = 0, t = 0, v = v0;
    out->outcome = WT_OUTCOME_STOPPED;
    for (size_t i = 0; i < n_layers; i++) {
        const wt_retard *r = &layers[i].coef;
        wt_traj1d_crossing *c = &out->cross[out->n_cross++];
        c->x_in = x;
        c->v_in = v;
        c->t_in = t;
        double v_end = end_speed(r, stop_speed);
        double reach = wt__retard_depth(r, v) - wt__retard_depth(r, v_end);
        if (v <= v_end) reach = 0;
        if (reach <= layers[i].thickness) { /* comes to rest (or to the stop speed) here */
            c->v_out = v_end < v ? v_end : v;
            c->x_out = x + reach;
            c->t_out = t + wt__retard_time_between(r, c->v_out, v);
            x = c->x_out;
            t = c->t_out;
            v = 0;
            break;
        }
        double vo;
        wt_status s = wt__retard_speed_at_depth(r, v, layers[i].thickness, &vo);
        if (s != WT_OK) return wt_error_set(err, s, "", "no exit speed from layer %zu", i);
        c->v_out = vo;
        c->x_out = x + layers[i].thickness;
        c->t_out = t + wt__retard_time_between(r, vo, v);
        x = c->x_out;
        t = c->t_out;
        v = vo;
        if (i + 1 == n_layers) out->outcome = WT_OUTCOME_PERFORATED;
    }
    out->depth = x;
    out->time = t;
    out->exit_velocity = out->outcome == WT_OUTCOME_PERFORATED ? v : 0.0;

    if (n_samples == 0) return WT_OK;
    size_t n = (size_t)n_samples;
    out->n = n;
    out->t = malloc(n * sizeof *out->t);
    out->x = malloc(n * sizeof *out->x);
    out->v = malloc(n * sizeof *out->v);
    if (!out->t || !out->x || !out->v) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    size_t k = 0;
    wt_retard_motion mo; /* of the layer k, from its entry */
    wt__retard_motion_init(&layers[0].coef, out->cross[0].v_in, &mo);
    for (size_t j = 0; j < n; j++) {
        double tj = out->time * (double)j / (double)(n - 1);
        while (k + 1 < out->n_cross && tj > out->cross[k].t_out) {
            k++;
            wt__retard_motion_init(&layers[k].coef, out->cross[k].v_in, &mo);
        }
        const wt_traj1d_crossing *c = &out->cross[k];
        const wt_retard *r = &layers[k].coef;
        double vj, dx;
        wt__retard_motion_at(r, &mo, tj - c->t_in, &vj, &dx);
        if (vj < c->v_out) {
            vj = c->v_out;
            dx = mo.depth0 - wt__retard_depth(r, vj);
        }
        double xj = c->x_in + dx;
        if (xj > c->x_out) xj = c->x_out;
        out->t[j] = tj;
        out->x[j] = xj;
        out->v[j] = vj;
    }
    out->x[n - 1] = out->depth;
    out->v[n - 1] = out->cross[out->n_cross - 1].v_out;
    return WT_OK;
}

wt_status wt__traj1d_record(const wt_traj1d *t1, const wt_traj1d_frame *f, int with_samples, wt_traj *tr)
{
    wt_vec3 dir = f->direction;
    double m = f->mass;
    tr->model = "1dof";
    tr->direction = dir;
    tr->entry_point = f->entry;
    tr->start = wt_v3_axpy(-f->radius, dir, tr->entry_point);
    tr->outcome = t1->outcome;
    tr->depth = t1->depth;
    tr->exit_velocity = t1->exit_velocity;
    tr->time = t1->time;
    tr->max_depth_time = t1->time;
    double v0 = f->speed;
    double v_end = t1->n_cross ? t1->cross[t1->n_cross - 1].v_out : v0;
    tr->kinetic_energy_lost = 0.5 * m * (v0 * v0 - v_end * v_end);
    if (!with_samples) return WT_OK;
    wt_traj_sample s;
    memset(&s, 0, sizeof s);
    wt__traj_initial_rotation(dir, 0.0, s.rot);
    for (size_t j = 0; j < t1->n; j++) {
        s.t = t1->t[j];
        s.x = wt_v3_axpy(t1->x[j], dir, tr->start);
        s.v = wt_v3_scale(dir, t1->v[j]);
        s.work = -0.5 * m * (v0 * v0 - t1->v[j] * t1->v[j]);
        s.material = wt__target_material_index_at(f->target, s.x);
        if (wt__traj_push(tr, &s) != WT_OK) return WT_ENOMEM;
    }
    return WT_OK;
}
