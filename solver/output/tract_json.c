/* tract_json.c - the result sections of the tract stages as JSON: "tract" from a wt_tract
 * (solver/tract/cavity.h), "strain" from a wt_strain_out (strain.h) and "bleeding" from a
 * wt_bleeding (heart.h). Series are column arrays of equal length over the stations or the
 * time samples, 3-vectors [x, y, z]; a value that is not finite is written as null.
 */
#include "tract_json.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "report.h"

/* ---- tract --------------------------------------------------------------------- */

#define SERIES(name, expr)                                                                       \
    do {                                                                                         \
        json_t *a_ = json_array();                                                               \
        for (size_t k = 0; k < t->n; k++) {                                                      \
            const wt_tract_station *S = &t->st[k];                                               \
            (void)S;                                                                             \
            json_array_append_new(a_, (expr));                                                   \
        }                                                                                        \
        json_object_set_new(o, name, a_);                                                        \
    } while (0)

json_t *wt__tract_to_json(const wt_tract *t, const wt_target *tg)
{
    json_t *o = json_object();
    SERIES("s_m", json_real(S->s));
    SERIES("centerline_m", wt__json_vec3(S->c));
    SERIES("r_permanent_m", wt__json_number(S->r_perm));
    SERIES("r_temporary_max_m", wt__json_number(S->r_tmax));
    SERIES("r_initial_m", wt__json_number(S->r_initial));
    SERIES("r_reference_m", wt__json_number(S->R_ref));
    SERIES("r_damage_m", wt__json_number(S->r_damage));
    SERIES("upper_m", wt__json_number(S->upper));
    SERIES("lower_m", wt__json_number(S->lower));
    SERIES("t_pass_s", wt__json_number(S->t_pass));
    SERIES("t_temporary_max_s", wt__json_number(S->t_tmax));
    SERIES("cutting_velocity_mps", wt__json_number(S->v_cut));
    SERIES("lateral_velocity_mps", wt__json_number(S->v_lat));
    SERIES("lateral_velocity_geometric_mps", wt__json_number(S->v_lat_geometric));
    SERIES("tangent", wt__json_vec3(S->T));
    SERIES("normal", wt__json_vec3(S->N));
    {
        json_t *a = json_array();
        for (size_t k = 0; k < t->n; k++) {
            const wt_material *m =
                tg && t->st[k].material >= 0 ? wt__target_material(tg, (size_t)t->st[k].material) : NULL;
            json_array_append_new(a, json_string(m ? m->name : "air"));
        }
        json_object_set_new(o, "material", a);
    }
    json_object_set_new(o, "length_m", json_real(t->length));
    json_object_set_new(o, "entry_point_m", wt__json_vec3(t->entry));
    json_object_set_new(o, "exit_point_m", wt__json_vec3(t->exit));
    json_object_set_new(o, "perforated", json_boolean(t->perforated));
    json_object_set_new(o, "lateral_method", json_string(wt__lateral_method_names[t->lateral]));
    json_object_set_new(o, "envelope", json_string(wt__envelope_mode_names[t->envelope]));
    /* swept cross-sections */
    json_t *sec = json_object(), *ang = json_array(), *rs = json_array();
    for (size_t b = 0; b < t->bins; b++) json_array_append_new(ang, json_real(-M_PI + (b + 0.5) * 2 * M_PI / t->bins));
    for (size_t k = 0; k < t->n; k++) json_array_append_new(rs, wt__json_series(t->st[k].section, t->bins));
    json_object_set_new(sec, "angle_rad", ang);
    json_object_set_new(sec, "r_m", rs);
    json_object_set_new(o, "section", sec);
    /* temporary cavity r(s, t_pass + tau) */
    json_t *tmp = json_object(), *tau = json_array(), *rh = json_array();
    for (size_t j = 0; j < t->n_hist; j++) json_array_append_new(tau, json_real(t->tau[j]));
    for (size_t k = 0; k < t->n; k++) json_array_append_new(rh, wt__json_series(t->st[k].hist, t->n_hist));
    json_object_set_new(tmp, "tau_s", tau);
    json_object_set_new(tmp, "r_m", rh);
    json_object_set_new(o, "temporary", tmp);
    /* lattice bookkeeping */
    json_t *lat = json_object(), *ein = json_array(), *eer = json_array(), *dec = json_array(), *tend = json_array();
    for (size_t k = 0; k < t->n; k++) {
        const wt_tract_station *S = &t->st[k];
        json_array_append_new(ein, json_real(S->e_input));
        json_array_append_new(eer, json_real(S->energy_error));
        json_array_append_new(dec, json_boolean(S->decayed));
        json_array_append_new(tend, json_real(S->t_end));
    }
    json_object_set_new(lat, "masses", json_integer(t->masses));
    json_object_set_new(lat, "energy_input_jpm", ein);
    json_object_set_new(lat, "energy_error", eer);
    json_object_set_new(lat, "max_energy_error", json_real(t->max_energy_error));
    json_object_set_new(lat, "decayed", dec);
    json_object_set_new(lat, "end_time_s", tend);
    json_object_set_new(lat, "steps", json_integer(t->steps));
    json_object_set_new(lat, "events", json_integer(t->events));
    json_object_set_new(o, "lattice", lat);
    return o;
}

/* ---- bleeding ---------------------------------------------------------------------------------- */

static json_t *reals(const double *x, size_t n)
{
    json_t *a = json_array();
    for (size_t i = 0; i < n; i++) json_array_append_new(a, json_real(x[i]));
    return a;
}

json_t *wt__bleeding_to_json(const wt_bleeding *b)
{
    json_t *o = json_object(), *op = json_array();
    for (size_t i = 0; i < b->n; i++) json_array_append_new(op, json_integer(b->open[i]));
    json_object_set_new(o, "t_s", reals(b->t, b->n));
    json_object_set_new(o, "pressure_lv_pa", reals(b->pressure_lv, b->n));
    json_object_set_new(o, "activation", reals(b->activation, b->n));
    json_object_set_new(o, "flow_m3ps", reals(b->flow, b->n));
    json_object_set_new(o, "flow_always_open_m3ps", reals(b->flow_always_open, b->n));
    json_object_set_new(o, "conductance_m3ppas", reals(b->conductance, b->n));
    json_object_set_new(o, "aperture_min_m", wt__json_series(b->aperture_min, b->n));
    json_object_set_new(o, "open", op);
    json_object_set_new(o, "open_fraction", json_real(b->open_fraction));
    json_object_set_new(o, "volume_lost_m3", json_real(b->volume_lost));
    json_object_set_new(o, "volume_lost_always_open_m3", json_real(b->volume_lost_always_open));
    json_object_set_new(o, "duration_s", json_real(b->duration));
    json_object_set_new(o, "mean_flow_m3ps", json_real(b->mean_flow));
    json_object_set_new(o, "beats", json_integer(b->beats));
    json_object_set_new(o, "period_s", json_real(b->period));
    json_object_set_new(o, "pericardial_pressure_pa", json_real(b->pericardial_pressure));
    json_object_set_new(o, "wall_shear_modulus_pa", wt__json_number(b->wall_shear_modulus));
    json_object_set_new(o, "blood_viscosity_pas", json_real(b->blood_viscosity));
    json_object_set_new(o, "blood_density_kgpm3", json_real(b->blood_density));
    json_object_set_new(o, "export_interval_s", json_real(b->export_interval));
    json_object_set_new(o, "compartment", json_string(b->compartment));
    json_object_set_new(o, "engine_time_step_s", json_real(b->engine_time_step));
    json_object_set_new(o, "pulse_compartment", json_string(b->pulse_compartment));
    json_object_set_new(o, "pulse_patient_file", json_string(b->pulse_patient_file));
    json_object_set_new(o, "biogears_patient_file", json_string(b->biogears_patient_file));
    json_object_set_new(o, "connected", json_boolean(b->n_walls > 0));
    json_object_set_new(o, "blind_walls", json_integer(b->blind_walls));
    json_t *wa = json_array();
    for (size_t w = 0; w < b->n_walls; w++) {
        const wt_bleed_wall *W = &b->walls[w];
        json_t *wo = json_object();
        json_object_set_new(wo, "s_m", wt__json_series(W->s, W->n));
        json_object_set_new(wo, "r_permanent_m", wt__json_series(W->r_perm, W->n));
        json_object_set_new(wo, "r_damage_m", wt__json_series(W->r_damage, W->n));
        json_object_set_new(wo, "xi", wt__json_series(W->xi, W->n));
        json_object_set_new(wo, "length_m", json_real(W->s[W->n - 1]));
        json_array_append_new(wa, wo);
    }
    json_object_set_new(o, "walls", wa);
    return o;
}

/* ---- strain ------------------------------------------------------------------------------------ */

#define N_STATE_KEYS 8
static const char *const state_keys[N_STATE_KEYS] = {"radial", "circumferential", "axial", "principal_radial",
                                                     "principal_circumferential", "principal_axial", "max_principal",
                                                     "max_principal_over_time"};

static void state_values(const wt_strain_state *st, double pmax_t, double v[N_STATE_KEYS])
{
    v[0] = st->radial;
    v[1] = st->circumferential;
    v[2] = st->axial;
    v[3] = st->p_radial;
    v[4] = st->p_circumferential;
    v[5] = st->p_axial;
    v[6] = st->p_max;
    v[7] = pmax_t;
}

/* The eight strain series of a profile as members prefix + key of o (null where not valid). */
static void put_profile(json_t *o, const char *prefix, const wt_strain_profile *p, size_t n)
{
    json_t *a[N_STATE_KEYS];
    for (size_t i = 0; i < N_STATE_KEYS; i++) {
        char key[96];
        snprintf(key, sizeof key, "%s%s", prefix, state_keys[i]);
        a[i] = json_array();
        json_object_set_new(o, key, a[i]);
    }
    for (size_t k = 0; k < n; k++) {
        double v[N_STATE_KEYS];
        state_values(&p->final[k], p->max_over_time[k], v);
        for (size_t i = 0; i < N_STATE_KEYS; i++)
            json_array_append_new(a[i], p->valid[k] ? wt__json_number(v[i]) : json_null());
    }
}

static json_t *point_json(const wt_strain_point *q)
{
    json_t *po = json_object();
    json_object_set_new(po, "position_m", wt__json_vec3(wt_v3(q->position[0], q->position[1], q->position[2])));
    json_object_set_new(po, "s_m", wt__json_number(q->s));
    json_object_set_new(po, "station", q->station == WT_STRAIN_NO_STATION ? json_null() : json_integer((json_int_t)q->station));
    json_object_set_new(po, "distance_m", wt__json_number(q->distance));
    json_object_set_new(po, "reference_radius_m", wt__json_number(q->reference_radius));
    json_object_set_new(po, "offset_m", q->valid ? json_real(q->offset) : json_null());
    json_object_set_new(po, "inside_cavity", json_boolean(q->inside_cavity));
    json_object_set_new(po, "beyond_tract", json_boolean(q->beyond_tract));
    double v[N_STATE_KEYS];
    state_values(&q->final, q->max_over_time, v);
    for (size_t i = 0; i < N_STATE_KEYS; i++)
        json_object_set_new(po, state_keys[i], q->valid ? wt__json_number(v[i]) : json_null());
    return po;
}

json_t *wt__strain_to_json(const wt_strain_out *s)
{
    json_t *o = json_object();
    json_object_set_new(o, "model", json_string("lame"));
    json_object_set_new(o, "outer", json_string(wt__strain_outer_names[s->outer]));
    json_object_set_new(o, "s_m", reals(s->s, s->n));
    put_profile(o, "wall_", &s->wall, s->n);
    json_t *offs = json_array();
    for (size_t i = 0; i < s->n_offsets; i++) {
        json_t *oo = json_object();
        json_object_set_new(oo, "offset_m", json_real(s->offsets[i]));
        put_profile(oo, "", &s->at_offset[i], s->n);
        json_array_append_new(offs, oo);
    }
    json_object_set_new(o, "offsets", offs);
    json_t *pts = json_array();
    for (size_t i = 0; i < s->n_points; i++) json_array_append_new(pts, point_json(&s->points[i]));
    json_object_set_new(o, "points", pts);
    return o;
}
