/* waves_mixed.c - entry point of the mixed boundary conditions of seed appendix C: the bore of
 * the homogeneous plane-strain cylinder follows a prescribed radial velocity (or displacement)
 * until load.release, then is released (sigma_rr = 0). Solved by wt__radial_mixed()
 * (waves_plane.c) over the axisymmetric modes of the plane-strain solver (Eq. C1-C9): the bore
 * pressure that enforces the motion is collocated on a grid of step
 * min(duration / 2000, output step / 4) and the modes advance exactly between grid points.
 * modes[1] caps the radial modes (0: 200). Each station also gets the bore pressure p_bore_pa
 * and its radial velocity u_dot_mps.
 */
#include "waves.h"
#include "waves_plane.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MIXED_MODES 200

wt_status wt__waves_mixed_run(const wt_waves_spec *s, wt_progress *pg, wt_waves_out **out)
{
    wt_error *err = wt_progress_error(pg);
    *out = NULL;
    if (s->inhomogeneity != WT_INHOM_NONE)
        return wt_error_set(err, WT_EUNSUPPORTED, "/waves/load/release", "the mixed conditions need a homogeneous cylinder");
    if (s->outer != WT_OUTER_FREE) return wt_error_set(err, WT_EUNSUPPORTED, "/waves/outer", "the mixed conditions need a free outer surface");
    if (s->material.viscoelastic) return wt_error_set(err, WT_EUNSUPPORTED, "/waves/material/viscoelastic", "the mixed conditions are elastic");
    wt_radial_layer_def layer = {s->r_outer, s->material.E, s->material.density, s->material.poisson};
    wt_radial_def d = {WT_RADIAL_PLANE_STRAIN, WT_INNER_TRACTION, WT_OUTER_FREE, s->r_inner, 1, &layer, 0.0};
    wt_radial *rad = NULL;
    wt_status st = wt__radial_create(&d, &rad, err);
    if (st) return st;
    size_t nm = s->modes[1] > 0 ? (size_t)s->modes[1] : MIXED_MODES;
    wt_waves_out *o = NULL;
    wt_radial_hist *h = calloc(s->n_stations ? s->n_stations : 1, sizeof *h);
    double *pb = NULL;
    if (!h || (st = wt__waves_out_create(s, &o)) != WT_OK) {
        st = wt_error_set(err, WT_ENOMEM, "/waves", "out of memory");
        goto done;
    }
    for (size_t k = 0; !st && k < o->n_stations; k++) {
        wt_waves_station_out *so = &o->stations[k];
        double *v = NULL, *p = NULL;
        st = wt__waves_out_add_series(o, k, "u_dot_mps", &v);
        if (!st) st = wt__waves_out_add_series(o, k, "p_bore_pa", &p);
        if (k == 0) pb = p;
        h[k] = (wt_radial_hist){so->r, so->u, v, so->sigma_rr, so->sigma_tt, so->sigma_zz, NULL};
    }
    if (st) {
        wt_error_set(err, st, "/waves", "out of memory");
        goto done;
    }
    double step = o->n_t > 1 ? o->t[1] - o->t[0] : s->duration;
    double dt = fmin(s->duration / 2000.0, 0.25 * step);
    wt_radial_load ld = {s->load.kind, s->load.amplitude, &s->load.history, 0, 0, 0, WT_SLS_EXACT};
    st = wt__radial_mixed(rad, &ld, s->load.release, dt, nm, o->t, o->n_t, h, o->n_stations, pb, pg);
    if (st) goto done;
    /* every station carries the bore pressure */
    for (size_t k = 1; k < o->n_stations; k++)
        memcpy(o->stations[k].extra[1].v, pb, o->n_t * sizeof *pb);
    double *hz = malloc(nm * sizeof *hz);
    if (!hz) {
        st = wt_error_set(err, WT_ENOMEM, "/waves", "out of memory");
        goto done;
    }
    for (size_t j = 0; j < nm; j++) hz[j] = wt__radial_omega(rad, j) / (2 * M_PI);
    st = wt__waves_out_set_frequencies(o, hz, nm);
    free(hz);
    wt__waves_modes_init(&o->modes);
    o->modes.radial = (long)nm;
    o->modes.collocation_step = dt;
    if (st) st = wt_error_set(err, WT_ENOMEM, "/waves", "out of memory");
    if (pg && !st) pg->modes += (long)nm;
done:
    free(h);
    wt__radial_free(rad);
    if (st) {
        wt__waves_out_free(o);
        return st;
    }
    *out = o;
    return WT_OK;
}
