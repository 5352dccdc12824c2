/* waves_out.c - the result of a wave model (time grid, eigenfrequencies, per-station
 * histories, what the model reports about its modes and peak fields). Every model of
 * solver/waves fills the same struct; solver/output/waves_json.c writes it as the `waves`
 * section named in DESIGN.md ("Result keys": waves.frequencies_hz, waves.stations[i] with r_m,
 * z_m, t_s, u_m, w_m, sigma_rr_pa, sigma_tt_pa, sigma_zz_pa, tau_rz_pa).
 */
#include "waves.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const standard_keys[] = {"r_m", "z_m", "theta_rad", "t_s", "u_m", "w_m", "sigma_rr_pa",
                                            "sigma_tt_pa", "sigma_zz_pa", "tau_rz_pa", NULL};

void wt__waves_out_free(wt_waves_out *o)
{
    if (!o) return;
    for (size_t i = 0; i < o->n_stations; i++) {
        wt_waves_station_out *st = &o->stations[i];
        free(st->u);
        free(st->w);
        free(st->sigma_rr);
        free(st->sigma_tt);
        free(st->sigma_zz);
        free(st->tau_rz);
        for (size_t k = 0; k < st->n_extra; k++) free(st->extra[k].v);
    }
    free(o->stations);
    free(o->t);
    free(o->frequencies_hz);
    free(o->modes.damping_ratios);
    free(o->wave_speed);
    if (o->rings) {
        free(o->rings->z1);
        free(o->rings->z2);
        free(o->rings->load);
        free(o->rings->drive);
        free(o->rings);
    }
    if (o->peak_map) {
        free(o->peak_map->r);
        free(o->peak_map->peak_pressure);
        free(o->peak_map);
    }
    if (o->peak_profile) {
        free(o->peak_profile->r);
        free(o->peak_profile->pressure);
        free(o->peak_profile->stress);
        free(o->peak_profile);
    }
    free(o->drive);
    free(o);
}

void wt__waves_modes_init(wt_waves_modes *m)
{
    memset(m, 0, sizeof *m);
    m->present = 1;
    m->harmonics = m->axial = m->radial = m->static_terms = -1;
    m->sector_elements = m->radial_elements = m->time_steps = -1;
    m->sector = NAN;
    m->converged = -1;
    m->tolerance = m->travel_time = m->collocation_step = m->change = m->relative_change = NAN;
}

double *wt__waves_copy(const double *x, size_t n)
{
    double *c = malloc((n ? n : 1) * sizeof *c);
    if (c && n) memcpy(c, x, n * sizeof *c);
    return c;
}

wt_status wt__waves_out_create(const wt_waves_spec *s, wt_waves_out **out)
{
    *out = NULL;
    wt_waves_out *o = calloc(1, sizeof *o);
    if (!o) return WT_ENOMEM;
    size_t n = s->samples >= 2 ? (size_t)s->samples : 2;
    o->n_t = n;
    o->t = malloc(n * sizeof *o->t);
    o->stations = calloc(s->n_stations, sizeof *o->stations);
    if (!o->t || (s->n_stations && !o->stations)) {
        wt__waves_out_free(o);
        return WT_ENOMEM;
    }
    o->n_stations = s->n_stations;
    for (size_t i = 0; i < n; i++) o->t[i] = s->duration * (double)i / (double)(n - 1);
    for (size_t i = 0; i < s->n_stations; i++) {
        wt_waves_station_out *st = &o->stations[i];
        st->r = s->stations[i].r;
        st->z = s->stations[i].z;
        st->theta = s->stations[i].theta;
        double **arr[] = {&st->u, &st->w, &st->sigma_rr, &st->sigma_tt, &st->sigma_zz, &st->tau_rz};
        for (size_t k = 0; k < sizeof arr / sizeof arr[0]; k++) {
            *arr[k] = calloc(n, sizeof(double));
            if (!*arr[k]) {
                wt__waves_out_free(o);
                return WT_ENOMEM;
            }
        }
    }
    *out = o;
    return WT_OK;
}

wt_status wt__waves_out_add_series(wt_waves_out *o, size_t i, const char *key, double **v)
{
    if (v) *v = NULL;
    if (!o || i >= o->n_stations || !key || !key[0] || strlen(key) >= WT_WAVES_KEY_MAX) return WT_EINVAL;
    for (const char *const *k = standard_keys; *k; k++)
        if (strcmp(*k, key) == 0) return WT_EINVAL;
    wt_waves_station_out *st = &o->stations[i];
    for (size_t k = 0; k < st->n_extra; k++)
        if (strcmp(st->extra[k].key, key) == 0) return WT_EINVAL;
    if (st->n_extra >= WT_WAVES_MAX_EXTRA) return WT_ETOOBIG;
    double *a = calloc(o->n_t, sizeof *a);
    if (!a) return WT_ENOMEM;
    wt_waves_series *se = &st->extra[st->n_extra++];
    memcpy(se->key, key, strlen(key) + 1);
    se->v = a;
    if (v) *v = a;
    return WT_OK;
}

wt_status wt__waves_out_set_frequencies(wt_waves_out *o, const double *hz, size_t n)
{
    double *f = NULL;
    if (n) {
        f = malloc(n * sizeof *f);
        if (!f) return WT_ENOMEM;
        memcpy(f, hz, n * sizeof *f);
    }
    free(o->frequencies_hz);
    o->frequencies_hz = f;
    o->n_freq = n;
    return WT_OK;
}
