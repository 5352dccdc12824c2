/* waves_json.c - the `waves` section of the result from a wt_waves_out (solver/waves/waves.h):
 * {"model", "frequencies_hz", "stations": [{"r_m", "z_m", "theta_rad", "t_s", "u_m", "w_m",
 * "sigma_rr_pa", "sigma_tt_pa", "sigma_zz_pa", "tau_rz_pa", extra series...}], then what the
 * model reports (modes, wave speeds, loaded rings, peak fields, the driving trajectory)}.
 * Non-finite values are written as null.
 */
#include "waves_json.h"

#include <math.h>
#include <string.h>

static json_t *num(double x)
{
    return isfinite(x) ? json_real(x) : json_null();
}

static json_t *column(const double *v, size_t n)
{
    json_t *a = json_array();
    if (!a) return NULL;
    for (size_t i = 0; i < n; i++)
        if (json_array_append_new(a, num(v[i]))) {
            json_decref(a);
            return NULL;
        }
    return a;
}

/* Sets key to value (stolen); 0 on success. */
static int put(json_t *obj, const char *key, json_t *value)
{
    if (!value) return -1;
    return json_object_set_new(obj, key, value);
}

static json_t *reals(const double *v, size_t n)
{
    json_t *a = json_array();
    for (size_t i = 0; a && i < n; i++) json_array_append_new(a, json_real(v[i]));
    return a;
}

static json_t *modes_json(const wt_waves_modes *m)
{
    json_t *o = json_object();
    int bad = !o;
    if (!bad && m->method) bad |= put(o, "method", json_string(m->method));
    if (!bad && m->harmonics >= 0) bad |= put(o, "harmonics", json_integer(m->harmonics));
    if (!bad && m->axial >= 0) bad |= put(o, "axial", json_integer(m->axial));
    if (!bad && m->radial >= 0) bad |= put(o, "radial", json_integer(m->radial));
    if (!bad && m->static_terms >= 0) bad |= put(o, "static_terms", json_integer(m->static_terms));
    if (!bad && m->sector_elements >= 0) bad |= put(o, "sector_elements", json_integer(m->sector_elements));
    if (!bad && m->radial_elements >= 0) bad |= put(o, "radial_elements", json_integer(m->radial_elements));
    if (!bad && isfinite(m->sector)) bad |= put(o, "sector_rad", json_real(m->sector));
    if (!bad && m->time_steps >= 0) bad |= put(o, "time_steps", json_integer(m->time_steps));
    if (!bad && m->converged >= 0) bad |= put(o, "converged", json_boolean(m->converged));
    if (!bad && isfinite(m->tolerance)) bad |= put(o, "tolerance", json_real(m->tolerance));
    if (!bad && isfinite(m->travel_time)) bad |= put(o, "travel_time_s", json_real(m->travel_time));
    if (!bad && isfinite(m->collocation_step)) bad |= put(o, "collocation_step_s", json_real(m->collocation_step));
    if (!bad && m->change_reported) bad |= put(o, "change", num(m->change));
    if (!bad && isfinite(m->relative_change)) bad |= put(o, "relative_change", json_real(m->relative_change));
    if (!bad && m->damping_ratios) bad |= put(o, "damping_ratios", column(m->damping_ratios, m->n_damping));
    if (bad) {
        json_decref(o);
        return NULL;
    }
    return o;
}

static json_t *rings_json(const wt_waves_rings *r)
{
    json_t *o = json_object(), *load = json_array(), *drive = r->drive ? json_array() : NULL;
    int bad = !o || !load || (r->drive && !drive);
    for (size_t i = 0; !bad && i < r->n; i++) {
        bad |= json_array_append_new(load, column(r->load + i * r->n_t, r->n_t));
        if (drive) bad |= json_array_append_new(drive, column(r->drive + i * r->n_t, r->n_t));
    }
    if (!bad) bad |= put(o, "z1_m", column(r->z1, r->n));
    if (!bad) bad |= put(o, "z2_m", column(r->z2, r->n));
    if (!bad) bad |= json_object_set(o, r->axial ? "shear_pa" : "pressure_pa", load);
    if (!bad && drive) bad |= json_object_set(o, r->axial ? "w_centre_m" : "u_centre_m", drive);
    json_decref(load);
    json_decref(drive);
    if (bad) {
        json_decref(o);
        return NULL;
    }
    return o;
}

static json_t *peak_map_json(const wt_waves_peak_map *p)
{
    json_t *o = json_object();
    int bad = !o;
    if (!bad) bad |= put(o, "r_m", column(p->r, p->n_r));
    if (!bad) bad |= put(o, "peak_pressure_pa", column(p->peak_pressure, p->n_r));
    if (!bad) bad |= put(o, "threshold_pa", json_real(p->threshold));
    if (!bad) bad |= put(o, "volume_above_threshold_m3", json_real(p->volume_above));
    if (!bad) bad |= put(o, "volume_m3", json_real(p->volume));
    if (!bad) bad |= put(o, "falloff_exponent", num(p->falloff_exponent));
    if (!bad) bad |= put(o, "grid", json_pack("[ii]", p->grid_nr, p->grid_nz));
    if (bad) {
        json_decref(o);
        return NULL;
    }
    return o;
}

static json_t *peak_profile_json(const wt_waves_peak_profile *p)
{
    return json_pack("{s:o, s:o, s:o}", "r_m", reals(p->r, p->n), "pressure_pa", reals(p->pressure, p->n),
                     p->shear ? "tau_rz_pa" : "sigma_rr_pa", reals(p->stress, p->n));
}

static json_t *drive_json(const wt_waves_drive *d)
{
    return json_pack("{s:s,s:s,s:f,s:f,s:f,s:f,s:f,s:I}", "body", d->body, "wall_motion", d->wall_motion,
                     "nose_radius_m", d->nose_radius, "profile_length_m", d->profile_length,
                     "max_wall_displacement_m", d->max_wall_displacement, "entry_m", d->entry, "depth_at_end_m",
                     d->depth_at_end, "samples", (json_int_t)d->samples);
}

/* The members a model reports besides its stations, in the order: modes, wave_speed_mps,
 * rings, peak, peak_pressure, area_above_threshold_m2, trajectory. */
static int put_model_info(json_t *sec, const wt_waves_out *o)
{
    int bad = 0;
    if (o->modes.present) bad |= put(sec, "modes", modes_json(&o->modes));
    if (!bad && o->wave_speed) bad |= put(sec, "wave_speed_mps", reals(o->wave_speed, o->n_wave_speed));
    if (!bad && o->rings) bad |= put(sec, "rings", rings_json(o->rings));
    if (!bad && o->peak_profile) bad |= put(sec, "peak", peak_profile_json(o->peak_profile));
    if (!bad && o->peak_map) bad |= put(sec, "peak_pressure", peak_map_json(o->peak_map));
    if (!bad && o->peak_profile)
        bad |= put(sec, "area_above_threshold_m2", json_real(o->peak_profile->area_above_threshold));
    if (!bad && o->drive) bad |= put(sec, "trajectory", drive_json(o->drive));
    return bad;
}

json_t *wt__waves_out_json(const wt_waves_out *o, const wt_waves_spec *s)
{
    json_t *sec = json_object(), *stations = json_array();
    int bad = !sec || !stations;
    if (!bad) bad |= put(sec, "model", json_string(wt__waves_model_names[s->model]));
    if (!bad) bad |= put(sec, "frequencies_hz", column(o->frequencies_hz, o->n_freq));
    for (size_t i = 0; i < o->n_stations && !bad; i++) {
        const wt_waves_station_out *st = &o->stations[i];
        json_t *js = json_object();
        if (!js) {
            bad = 1;
            break;
        }
        bad |= put(js, "r_m", num(st->r));
        bad |= put(js, "z_m", num(st->z));
        bad |= put(js, "theta_rad", num(st->theta));
        bad |= put(js, "t_s", column(o->t, o->n_t));
        bad |= put(js, "u_m", column(st->u, o->n_t));
        bad |= put(js, "w_m", column(st->w, o->n_t));
        bad |= put(js, "sigma_rr_pa", column(st->sigma_rr, o->n_t));
        bad |= put(js, "sigma_tt_pa", column(st->sigma_tt, o->n_t));
        bad |= put(js, "sigma_zz_pa", column(st->sigma_zz, o->n_t));
        bad |= put(js, "tau_rz_pa", column(st->tau_rz, o->n_t));
        for (size_t k = 0; k < st->n_extra; k++) bad |= put(js, st->extra[k].key, column(st->extra[k].v, o->n_t));
        bad |= json_array_append_new(stations, js);
    }
    if (!bad) bad |= json_object_set(sec, "stations", stations);
    if (!bad) bad |= put_model_info(sec, o);
    json_decref(stations);
    if (bad) {
        json_decref(sec);
        return NULL;
    }
    return sec;
}
