/* tract_case.c - the case sections of the tract stages: "cavity" (with its "lattice",
 * "lateral" and "strain" subsections) into a wt_cavity_spec (solver/tract/cavity.h, strain.h)
 * and "heart" into a wt_heart_spec (solver/tract/heart.h), with the readers of parse.h (each
 * field validated, named by its JSON pointer on error, its resolved SI value written to res).
 * Defaults are those of schema/case.schema.json.
 */
#include "tract_case.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <wt/units.h>

/* ---- cavity ------------------------------------------------------------------------------- */

wt_status wt__cavity_spec_parse(wt_parser *p, json_t *sec, json_t *res, wt_cavity_spec **out)
{
    static const char *const keys[] = {"stations", "envelope", "surface_points", "angular_bins", "lateral",
                                       "lattice", "strain", NULL};
    static const char *const lkeys[] = {"method", "fraction", NULL};
    static const char *const tkeys[] = {"masses", "outer_factor", "residual_fraction", "loss_factor", "viscosity",
                                        "modulus", "poisson", "failure_strain", "density", "rtol", "decay",
                                        "max_time", "history_samples", NULL};
    *out = NULL;
    wt_cavity_spec *c = calloc(1, sizeof *c);
    if (!c) return wt__parser_fail(p, NULL, WT_ENOMEM, "out of memory");
    wt_status s = sec ? wt__parse_check_keys(p, sec, keys) : WT_OK; /* absent: all defaults */
    int v = 0;
    if (s == WT_OK) s = wt__parse_int(p, sec, "stations", 0, 2, 20000, 50, &c->stations, res);
    if (s == WT_OK) s = wt__parse_enum(p, sec, "envelope", wt__envelope_mode_names, WT_ENVELOPE_SURFACE, &v, res);
    c->envelope = (wt_envelope_mode)v;
    if (s == WT_OK) s = wt__parse_int(p, sec, "surface_points", 0, 50, 1000000, 2000, &c->surface_points, res);
    if (s == WT_OK) s = wt__parse_int(p, sec, "angular_bins", 0, 4, 4096, 32, &c->angular_bins, res);
    json_t *l, *r;
    if (s == WT_OK && (s = wt__parse_enter(p, sec, "lateral", 0, lkeys, res, &l, &r)) == WT_OK) {
        s = wt__parse_enum(p, l, "method", wt__lateral_method_names, WT_LATERAL_AUTO, &v, r);
        c->lateral = (wt_lateral_method)v;
        if (s == WT_OK)
            s = wt__parse_quantity(p, l, "fraction", WT_DIM_NONE, WT_P_FRACTION, 0.10, &c->lateral_fraction, r);
        if (s == WT_OK && c->lateral == WT_LATERAL_GEOMETRIC && json_object_get(l, "fraction"))
            s = wt__parser_fail(p, "fraction", WT_EINVAL, "the geometric method takes no fraction");
        wt__parser_pop(p);
    }
    if (s == WT_OK && (s = wt__parse_enter(p, sec, "lattice", 0, tkeys, res, &l, &r)) == WT_OK) {
        s = wt__parse_int(p, l, "masses", 0, 2, 2000, 24, &c->masses, r);
        if (s == WT_OK) s = wt__parse_quantity(p, l, "outer_factor", WT_DIM_NONE, WT_P_POSITIVE, 20.0, &c->outer_factor, r);
        if (s == WT_OK && !(c->outer_factor >= 2.0 && c->outer_factor <= 1000.0))
            s = wt__parser_fail(p, "outer_factor", WT_ERANGE, "must be in [2, 1000]");
        if (s == WT_OK)
            s = wt__parse_quantity(p, l, "residual_fraction", WT_DIM_NONE, WT_P_NONNEG, 0.10, &c->residual_fraction, r);
        if (s == WT_OK && !(c->residual_fraction < 1.0))
            s = wt__parser_fail(p, "residual_fraction", WT_ERANGE, "must be below 1");
        if (s == WT_OK) s = wt__parse_quantity(p, l, "loss_factor", WT_DIM_NONE, WT_P_NONNEG, 0.10, &c->loss_factor, r);
        if (s == WT_OK) s = wt__parse_quantity(p, l, "viscosity", WT_DIM_VISCOSITY, WT_P_NONNEG, NAN, &c->viscosity, r);
        if (s == WT_OK) s = wt__parse_quantity(p, l, "modulus", WT_DIM_PRESSURE, WT_P_POSITIVE, NAN, &c->modulus, r);
        if (s == WT_OK) s = wt__parse_quantity(p, l, "poisson", WT_DIM_NONE, WT_P_NONNEG, NAN, &c->poisson, r);
        if (s == WT_OK && isfinite(c->poisson) && !(c->poisson < 0.5))
            s = wt__parser_fail(p, "poisson", WT_ERANGE, "must be below 0.5");
        if (s == WT_OK)
            s = wt__parse_quantity(p, l, "failure_strain", WT_DIM_NONE, WT_P_POSITIVE, NAN, &c->failure_strain, r);
        if (s == WT_OK) s = wt__parse_quantity(p, l, "density", WT_DIM_DENSITY, WT_P_POSITIVE, NAN, &c->density, r);
        if (s == WT_OK) s = wt__parse_quantity(p, l, "rtol", WT_DIM_NONE, WT_P_POSITIVE, 1e-8, &c->rtol, r);
        if (s == WT_OK && !(c->rtol >= 1e-13 && c->rtol <= 1e-3))
            s = wt__parser_fail(p, "rtol", WT_ERANGE, "must be in [1e-13, 1e-3]");
        if (s == WT_OK) s = wt__parse_quantity(p, l, "decay", WT_DIM_NONE, WT_P_POSITIVE, 1e-4, &c->decay, r);
        if (s == WT_OK && !(c->decay < 0.5)) s = wt__parser_fail(p, "decay", WT_ERANGE, "must be below 0.5");
        if (s == WT_OK) s = wt__parse_quantity(p, l, "max_time", WT_DIM_TIME, WT_P_POSITIVE, NAN, &c->max_time, r);
        if (s == WT_OK) s = wt__parse_int(p, l, "history_samples", 0, 2, 10000, 64, &c->history_samples, r);
        wt__parser_pop(p);
    }
    json_t *ssec = NULL;
    if (s == WT_OK) s = wt__parse_object(p, sec, "strain", 0, &ssec);
    if (s == WT_OK) {
        json_t *rs = json_object();
        json_object_set_new(res, "strain", rs);
        wt__parser_push(p, "strain");
        s = wt__strain_spec_parse(p, ssec, rs, &c->strain);
        wt__parser_pop(p);
    }
    if (s != WT_OK) {
        wt__cavity_spec_free(c);
        return s;
    }
    *out = c;
    return WT_OK;
}

/* ---- cavity.strain ------------------------------------------------------------------------ */

wt_status wt__strain_spec_parse(wt_parser *p, json_t *sec, json_t *res, wt_strain_spec **out)
{
    static const char *const keys[] = {"offsets", "points", "outer", "outer_factor", NULL};
    static const double dflt_offsets[] = {0.0, 0.025, 0.05, 0.075, 0.10};
    *out = NULL;
    wt_strain_spec *s = calloc(1, sizeof *s);
    json_t *empty = json_object();
    if (!s || !empty) {
        free(s);
        json_decref(empty);
        return wt__parser_fail(p, NULL, WT_ENOMEM, "out of memory");
    }
    if (!sec) sec = empty;
    wt_status st = wt__parse_check_keys(p, sec, keys);
    json_t *arr = NULL;
    if (st == WT_OK) st = wt__parse_array(p, sec, "offsets", 0, 1, WT_STRAIN_MAX_OFFSETS, &arr);
    if (st == WT_OK) {
        json_t *ra = json_array();
        json_object_set_new(res, "offsets", ra);
        if (!arr) {
            s->n_offsets = sizeof dflt_offsets / sizeof *dflt_offsets;
            for (size_t i = 0; i < s->n_offsets; i++) {
                s->offsets[i] = dflt_offsets[i];
                json_array_append_new(ra, json_real(dflt_offsets[i]));
            }
        } else {
            wt__parser_push(p, "offsets");
            for (size_t i = 0; st == WT_OK && i < json_array_size(arr); i++) {
                wt__parser_push_index(p, i);
                st = wt__parse_quantity_value(p, json_array_get(arr, i), WT_DIM_LENGTH, WT_P_NONNEG, &s->offsets[i]);
                wt__parser_pop(p);
                if (st == WT_OK) json_array_append_new(ra, json_real(s->offsets[i]));
            }
            wt__parser_pop(p);
            s->n_offsets = json_array_size(arr);
        }
    }
    json_t *pts = NULL;
    if (st == WT_OK) st = wt__parse_array(p, sec, "points", 0, 1, WT_STRAIN_MAX_POINTS, &pts);
    if (st == WT_OK && pts) {
        size_t np = json_array_size(pts);
        s->points = malloc(np * sizeof *s->points);
        json_t *ra = json_array();
        json_object_set_new(res, "points", ra);
        if (!s->points) st = wt__parser_fail(p, "points", WT_ENOMEM, "out of memory");
        wt__parser_push(p, "points");
        for (size_t i = 0; st == WT_OK && i < np; i++) {
            json_t *pt = json_array_get(pts, i);
            wt__parser_push_index(p, i);
            if (!json_is_array(pt) || json_array_size(pt) != 3)
                st = wt__parser_fail(p, NULL, WT_EINVAL, "must be a point [x, y, z] in the target frame");
            for (size_t c = 0; st == WT_OK && c < 3; c++) {
                wt__parser_push_index(p, c);
                st = wt__parse_quantity_value(p, json_array_get(pt, c), WT_DIM_LENGTH, 0, &s->points[i][c]);
                wt__parser_pop(p);
            }
            wt__parser_pop(p);
            if (st == WT_OK)
                json_array_append_new(ra, json_pack("[fff]", s->points[i][0], s->points[i][1], s->points[i][2]));
        }
        wt__parser_pop(p);
        s->n_points = np;
    }
    int outer = 0;
    if (st == WT_OK) st = wt__parse_enum(p, sec, "outer", wt__strain_outer_names, WT_STRAIN_INFINITE, &outer, res);
    s->outer = (wt_strain_outer)outer;
    if (st == WT_OK) st = wt__parse_quantity(p, sec, "outer_factor", WT_DIM_NONE, WT_P_POSITIVE, 20.0, &s->outer_factor, res);
    if (st == WT_OK && !(s->outer_factor > 1.0))
        st = wt__parser_fail(p, "outer_factor", WT_ERANGE, "must exceed 1 (outer radius / wall radius)");
    json_decref(empty);
    if (st != WT_OK) {
        wt__strain_spec_free(s);
        return st;
    }
    *out = s;
    return WT_OK;
}

/* ---- heart -------------------------------------------------------------------------------- */

/* Reads [[t, value], ...] with t from 0 strictly increasing; the values of dimension vdim. */
static wt_status parse_samples(wt_parser *p, json_t *obj, const char *key, wt_dim vdim, int fraction, size_t *n,
                               double *t, double *v, json_t *res)
{
    json_t *arr = NULL;
    wt_status s = wt__parse_array(p, obj, key, WT_P_REQUIRED, 2, WT_HEART_MAX_SAMPLES, &arr);
    if (s != WT_OK) return s;
    json_t *ra = json_array();
    json_object_set_new(res, key, ra);
    wt__parser_push(p, key);
    size_t m = json_array_size(arr);
    for (size_t i = 0; s == WT_OK && i < m; i++) {
        json_t *e = json_array_get(arr, i);
        wt__parser_push_index(p, i);
        if (!json_is_array(e) || json_array_size(e) != 2)
            s = wt__parser_fail(p, NULL, WT_EINVAL, "must be a pair [time, value]");
        if (s == WT_OK) {
            wt__parser_push_index(p, 0);
            s = wt__parse_quantity_value(p, json_array_get(e, 0), WT_DIM_TIME, WT_P_NONNEG, &t[i]);
            if (s == WT_OK && i == 0 && t[0] != 0)
                s = wt__parser_fail(p, NULL, WT_EINVAL, "the first sample must be at time 0");
            if (s == WT_OK && i > 0 && !(t[i] > t[i - 1]))
                s = wt__parser_fail(p, NULL, WT_EINVAL, "times must increase strictly (%g s after %g s)", t[i], t[i - 1]);
            wt__parser_pop(p);
        }
        if (s == WT_OK) {
            wt__parser_push_index(p, 1);
            s = wt__parse_quantity_value(p, json_array_get(e, 1), vdim, fraction ? WT_P_FRACTION : 0, &v[i]);
            wt__parser_pop(p);
        }
        wt__parser_pop(p);
        if (s == WT_OK) json_array_append_new(ra, json_pack("[ff]", t[i], v[i]));
    }
    wt__parser_pop(p);
    *n = m;
    return s;
}

wt_status wt__heart_spec_parse(wt_parser *p, json_t *sec, json_t *res, wt_heart_spec **out)
{
    static const char *const keys[] = {"beats", "steps_per_beat", "heart_rate", "pressure", "activation",
                                       "pericardial_pressure", "strain_circumferential", "strain_longitudinal",
                                       "intramyocardial", "damage_strain", "shear_modulus", "blood_viscosity", "blood_density",
                                       "entrance_loss", "exit_loss", "wall_material",
                                       "cavity_material", "compartment", "export_interval", "engine_time_step",
                                       "pulse_compartment", "pulse_patient_file", "biogears_patient_file", NULL};
    *out = NULL;
    wt_heart_spec *h = calloc(1, sizeof *h);
    json_t *empty = json_object();
    if (!h || !empty) {
        free(h);
        json_decref(empty);
        return wt__parser_fail(p, NULL, WT_ENOMEM, "out of memory");
    }
    if (!sec) sec = empty;
    wt_status s = wt__parse_check_keys(p, sec, keys);
    if (s == WT_OK) s = wt__parse_int(p, sec, "beats", 0, 1, 1000, 5, &h->beats, res);
    if (s == WT_OK) s = wt__parse_int(p, sec, "steps_per_beat", 0, 20, 100000, 400, &h->steps_per_beat, res);
    if (s == WT_OK && json_object_get(sec, "heart_rate") && json_object_get(sec, "pressure"))
        s = wt__parser_fail(p, "heart_rate", WT_EINVAL, "give heart_rate or pressure samples, not both "
                                                       "(the samples' last time is the period)");
    if (s == WT_OK && json_object_get(sec, "pressure")) {
        s = parse_samples(p, sec, "pressure", WT_DIM_PRESSURE, 0, &h->n_p, h->p_t, h->p_v, res);
        h->period = h->n_p ? h->p_t[h->n_p - 1] : NAN;
    } else if (s == WT_OK) {
        double hr;
        s = wt__parse_quantity(p, sec, "heart_rate", WT_DIM_RATE, WT_P_POSITIVE, 75.0 / 60.0, &hr, res);
        if (s == WT_OK && !(hr >= 0.1 && hr <= 10.0))
            s = wt__parser_fail(p, "heart_rate", WT_ERANGE, "must be between 6 and 600 per minute");
        wt__heart_default_cycle(h, 1.0 / hr);
    }
    if (s == WT_OK && json_object_get(sec, "activation")) {
        s = parse_samples(p, sec, "activation", WT_DIM_NONE, 1, &h->n_e, h->e_t, h->e_v, res);
        if (s == WT_OK && h->e_t[h->n_e - 1] > h->period * (1 + 1e-12)) {
            char idx[32];
            snprintf(idx, sizeof idx, "%zu", h->n_e - 1);
            wt__parser_push(p, "activation");
            s = wt__parser_fail(p, idx, WT_ERANGE, "activation samples must lie within one period (%g s)", h->period);
            wt__parser_pop(p);
        }
    }
    if (s == WT_OK)
        s = wt__parse_quantity(p, sec, "pericardial_pressure", WT_DIM_PRESSURE, 0, 0.0, &h->pericardial_pressure, res);
    if (s == WT_OK)
        s = wt__parse_quantity(p, sec, "strain_circumferential", WT_DIM_NONE, 0, -0.233, &h->strain_circumferential, res);
    if (s == WT_OK && !(h->strain_circumferential > -1 && h->strain_circumferential <= 0))
        s = wt__parser_fail(p, "strain_circumferential", WT_ERANGE, "a systolic shortening in (-1, 0]");
    if (s == WT_OK)
        s = wt__parse_quantity(p, sec, "strain_longitudinal", WT_DIM_NONE, 0, -0.197, &h->strain_longitudinal, res);
    if (s == WT_OK && !(h->strain_longitudinal > -1 && h->strain_longitudinal <= 0))
        s = wt__parser_fail(p, "strain_longitudinal", WT_ERANGE, "a systolic shortening in (-1, 0]");
    if (s == WT_OK) s = wt__parse_quantity(p, sec, "intramyocardial", WT_DIM_NONE, WT_P_NONNEG, 1.0, &h->intramyocardial, res);
    if (s == WT_OK && !(h->intramyocardial <= 2)) s = wt__parser_fail(p, "intramyocardial", WT_ERANGE, "must be in [0, 2]");
    if (s == WT_OK) s = wt__parse_quantity(p, sec, "damage_strain", WT_DIM_NONE, WT_P_POSITIVE, 0.2, &h->damage_strain, res);
    if (s == WT_OK) s = wt__parse_quantity(p, sec, "shear_modulus", WT_DIM_PRESSURE, WT_P_POSITIVE, NAN, &h->shear_modulus, res);
    if (s == WT_OK)
        s = wt__parse_quantity(p, sec, "blood_viscosity", WT_DIM_VISCOSITY, WT_P_POSITIVE, NAN, &h->blood_viscosity, res);
    if (s == WT_OK)
        s = wt__parse_quantity(p, sec, "blood_density", WT_DIM_DENSITY, WT_P_POSITIVE, NAN, &h->blood_density, res);
    if (s == WT_OK) s = wt__parse_quantity(p, sec, "entrance_loss", WT_DIM_NONE, WT_P_NONNEG, 0.5, &h->entrance_loss, res);
    if (s == WT_OK) s = wt__parse_quantity(p, sec, "exit_loss", WT_DIM_NONE, WT_P_NONNEG, 1.0, &h->exit_loss, res);
    if (s == WT_OK) s = wt__parse_string(p, sec, "wall_material", "myocardium", h->wall_material, sizeof h->wall_material, res);
    if (s == WT_OK)
        s = wt__parse_string(p, sec, "cavity_material", "blood", h->cavity_material, sizeof h->cavity_material, res);
    if (s == WT_OK) s = wt__parse_string(p, sec, "compartment", "Myocardium", h->compartment, sizeof h->compartment, res);
    if (s == WT_OK)
        s = wt__parse_quantity(p, sec, "export_interval", WT_DIM_TIME, WT_P_POSITIVE, 0.01, &h->export_interval, res);
    if (s == WT_OK)
        s = wt__parse_quantity(p, sec, "engine_time_step", WT_DIM_TIME, WT_P_POSITIVE, 0.02, &h->engine_time_step, res);
    if (s == WT_OK)
        s = wt__parse_string(p, sec, "pulse_compartment", "Aorta", h->pulse_compartment, sizeof h->pulse_compartment, res);
    if (s == WT_OK)
        s = wt__parse_string(p, sec, "pulse_patient_file", "StandardMale.json", h->pulse_patient_file,
                            sizeof h->pulse_patient_file, res);
    if (s == WT_OK)
        s = wt__parse_string(p, sec, "biogears_patient_file", "StandardMale.xml", h->biogears_patient_file,
                            sizeof h->biogears_patient_file, res);
    if (s == WT_OK && !isfinite(h->blood_viscosity)) {
        const wt_material *b = wt_material_find("blood");
        h->blood_viscosity = b ? b->prop[WT_MP_VISCOSITY] : 3.5e-3;
    }
    if (s == WT_OK && !isfinite(h->blood_density)) {
        const wt_material *b = wt_material_find("blood");
        h->blood_density = b ? b->prop[WT_MP_DENSITY] : 1060.0;
    }
    json_decref(empty);
    if (s != WT_OK) {
        free(h);
        return s;
    }
    *out = h;
    return WT_OK;
}
