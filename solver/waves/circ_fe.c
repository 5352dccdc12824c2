/* circ_fe.c - the finite-element method of the circumferential model (see circ_fe.h; seed
 * appendix M section 2, Eq. (2b) strains, E(theta) of Eq. (4) at every Gauss point). */
#include "waves/circ_fe.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "waves/circ.h"
#include "waves/fe2d.h"

static int gcd(int a, int b) { return b ? gcd(b, a % b) : a; }

double wt__circ_fe_sector(const wt_waves_spec *s)
{
    int g = 0;
    for (size_t i = 0; i < s->n_cos; i++) g = gcd(g, s->cos_terms[i].n);
    return M_PI / (g ? g : 4);
}

/* theta mapped into [0, half] by the symmetries; *flip when reflected. */
static double into_sector(double theta, double half, int *flip)
{
    double period = 2 * half, x = fmod(theta, period);
    if (x < 0) x += period;
    *flip = x > half;
    return *flip ? period - x : x;
}

wt_status wt__circ_fe_histories(const wt_waves_spec *s, int n_radial, int n_sector, const double *t, size_t n_t,
                               double *out, long *steps, wt_progress *pg)
{
    if (n_radial < 1 || n_sector < 1 || s->n_cos > 8) return WT_EINVAL;
    double half = wt__circ_fe_sector(s);
    wt_fe2d_spec fs = {.geom = WT_FE_POLAR, .a0 = s->r_inner, .a1 = s->r_outer, .b0 = 0, .b1 = half, .na = n_radial,
                       .nb = n_sector, .grade = 3, .E = s->material.E, .nu = s->material.poisson,
                       .rho = s->material.density, .ncos = (int)s->n_cos, .fix_v_b0 = 1, .fix_v_b1 = 1};
    for (size_t i = 0; i < s->n_cos; i++) fs.order[i] = s->cos_terms[i].n, fs.coef[i] = s->cos_terms[i].c;
    size_t ns = s->n_stations;
    wt_fe2d *f = wt__fe2d_create(&fs);
    int n = f ? wt__fe2d_ndof(f) : 0;
    double *F = calloc(n ? (size_t)n : 1, sizeof *F), *pa = malloc((ns + 1) * sizeof *pa), *pb = malloc((ns + 1) * sizeof *pb);
    int *flip = malloc((ns + 1) * sizeof *flip);
    wt_status st = f && F && pa && pb && flip ? WT_OK : WT_ENOMEM;
    if (st == WT_OK) {
        wt__fe2d_pressure_a0(f, s->load.amplitude, F);
        for (size_t k = 0; k < ns; k++) {
            pa[k] = s->stations[k].r;
            pb[k] = into_sector(s->stations[k].theta, half, &flip[k]);
        }
        st = wt__fe2d_transient_at(f, F, s->load.amplitude, (int)s->load.history.n, s->load.history.t,
                                  s->load.history.f, (int)ns, pa, pb, (int)n_t, t, 0.8, out, steps, pg);
    }
    for (size_t k = 0; st == WT_OK && k < ns; k++) /* v and tau_rt are odd about the symmetry planes */
        if (flip[k])
            for (size_t i = 0; i < n_t; i++) {
                out[(k * WT_CIRC_NF + 1) * n_t + i] *= -1;
                out[(k * WT_CIRC_NF + 5) * n_t + i] *= -1;
            }
    free(F);
    free(pa);
    free(pb);
    free(flip);
    wt__fe2d_free(f);
    return st;
}
