/* waves_acoustic.c - entry point of the acoustic disk (appendix J): maps the resolved `waves`
 * spec (r_inner = footprint radius, r_outer = disk radius, length = thickness, outer = back
 * face: free (p = 0) or fixed (rigid, dp/dz = 0); load pressure or acceleration) onto the modal
 * solver of acoustic.c. modes = [axial, radial] (0: 200 and 60). Stresses are hydrostatic,
 * sigma = -p; each station also gets p_pa. viscosity (Pa s) is the eta of Eq. (A12):
 * nu~ = eta / (2 rho).
 */
#include "waves.h"
#include "waves/acoustic.h"

#include <math.h>
#include <stdlib.h>

static int cmpd(const void *a, const void *b) { return (*(const double *)a > *(const double *)b) - (*(const double *)a < *(const double *)b); }

wt_status wt__waves_acoustic_run(const wt_waves_spec *s, wt_progress *pg, wt_waves_out **out)
{
    wt_error *err = wt_progress_error(pg);
    *out = NULL;
    const wt_waves_material *m = &s->material;
    wt_acoustic_spec a;
    wt__acoustic_spec_default(&a);
    a.rho = m->density;
    a.c_b = sqrt(m->E / (3.0 * (1.0 - 2.0 * m->poisson)) / m->density); /* Eq. (18b) */
    a.h = s->length;
    a.r_d = s->r_outer;
    a.r_p = s->r_inner;
    a.back_free = s->outer == WT_OUTER_FREE;
    a.kind = s->load.kind == WT_LOAD_ACCELERATION ? WT_AC_ACCEL : WT_AC_PRESSURE;
    a.amp = s->load.amplitude;
    a.visc = s->viscosity / (2.0 * m->density);
    a.n_z = s->modes[0] > 0 ? (int)s->modes[0] : 200;
    a.n_r = s->modes[1] > 0 ? (int)s->modes[1] : 60;
    wt_waves_out *o = NULL;
    wt_status st = wt__waves_out_create(s, &o);
    if (st) return wt_error_set(err, st, "", "out of memory");
    size_t ns = o->n_stations, nt = o->n_t;
    double *r = malloc(sizeof(double) * ns), *z = malloc(sizeof(double) * ns), *p = malloc(sizeof(double) * ns * nt),
           *fq = malloc(sizeof(double) * (size_t)a.n_r * a.n_z);
    if (!r || !z || !p || !fq) st = WT_ENOMEM;
    for (size_t k = 0; !st && k < ns; k++) r[k] = o->stations[k].r, z[k] = o->stations[k].z;
    wt_progress_report(pg, 0.0, "waves");
    if (!st) st = wt__acoustic_modal(&a, &s->load.history, (int)ns, r, z, (int)nt, o->t, p, pg);
    if (!st) {
        wt__acoustic_freqs(&a, fq);
        size_t nf = (size_t)a.n_r * a.n_z;
        qsort(fq, nf, sizeof(double), cmpd);
        st = wt__waves_out_set_frequencies(o, fq, nf < 200 ? nf : 200);
    }
    for (size_t k = 0; !st && k < ns; k++) {
        double *pp = NULL;
        st = wt__waves_out_add_series(o, k, "p_pa", &pp);
        for (size_t i = 0; !st && i < nt; i++) {
            double v = p[k * nt + i];
            pp[i] = v;
            o->stations[k].sigma_rr[i] = o->stations[k].sigma_tt[i] = o->stations[k].sigma_zz[i] = -v;
        }
    }
    free(r), free(z), free(p), free(fq);
    if (st) {
        wt__waves_out_free(o);
        return wt_error_set(err, st, "/waves", "acoustic model failed: %s", wt_strerror(st));
    }
    *out = o;
    return WT_OK;
}
