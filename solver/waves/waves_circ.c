/* waves_circ.c - entry point of the plane-strain cylinder with circumferential inhomogeneity
 * (appendix M section 2, appendices B, C): solves the resolved `waves` spec by the method it names
 * (inhomogeneity.circumferential.method) and fills the result.
 * finite_elements (default, circ_fe.h): meshes of n_radial x n_sector nine-node elements, from
 * FE_START_RADIAL x FE_START_SECTOR (per quarter turn of the symmetry sector) doubled in both until
 * the station histories change by less than `tolerance` between two meshes, or until the next mesh
 * would exceed FE_CAP_DOF unknowns; `modes` = [sector elements, radial elements] fixes the mesh.
 * galerkin (the seed's method, circ.c): modes = [harmonics, radial trial functions per harmonic]; a 0
 * entry grows that count (radial: doubling from 20; harmonics: 3, 4, 6, 8, 12, 16) until the
 * station histories change by less than `tolerance` of their peak between two expansions, or
 * until the coupled eigenproblem would exceed CAP_FUNCTIONS trial functions (its cost is cubic
 * in them); the result's modes say which counts were used and whether they converged. Pressure loads
 * only; the outer surface must be free. Besides the standard histories each station gets v_m
 * (circumferential displacement), tau_rt_pa and, on the bore, sigma_tt_bc_pa (hoop stress from
 * the hoop strain with sigma_rr = -p imposed, see circ.c).
 */
#include "waves.h"
#include "waves/circ.h"
#include "waves/circ_fe.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define AUTO_RADIAL 20
#define AUTO_HARMONICS 3
#define CAP_RADIAL 320
#define CAP_HARMONICS 16
#define CAP_FUNCTIONS 1280 /* harmonics x radial: a 1280 x 1280 generalized eigenproblem */
#define FE_START_RADIAL 20
#define FE_START_SECTOR 8   /* per quarter turn */
#define FE_CAP_DOF 6000     /* 2 (2 n_r + 1)(2 n_s + 1): 40 x 16 over a quarter turn, the mesh matched to the benchmark accuracy (bench/RESULTS.md) */

/* The WT_CIRC_NF histories of every station for one expansion: [(k * WT_CIRC_NF + m) * n_t + i]. */
static wt_status histories(const wt_circ *c, const wt_waves_spec *s, const double *t, size_t n_t, double *out)
{
    wt_status st = WT_OK;
    for (size_t k = 0; st == WT_OK && k < s->n_stations; k++) {
        double *f[WT_CIRC_NF];
        for (int m = 0; m < WT_CIRC_NF; m++) f[m] = out + (k * WT_CIRC_NF + m) * n_t;
        st = wt__circ_history(c, &s->load.history, s->stations[k].r, s->stations[k].theta, t, (int)n_t, f);
    }
    return st;
}

/* Largest change of a against b over the stations: displacements (u, v) against the station's
 * peak displacement, stresses against its peak stress. On the bore the stresses are sigma_tt_bc
 * alone: every trial function is traction free there, so the direct constitutive stresses of a
 * truncated expansion converge slowly at r_p (circ.c), and sigma_tt_bc is what is validated. */
static double change_of(const double *a, const double *b, const wt_waves_spec *s, size_t n_t)
{
    double worst = 0;
    for (size_t k = 0; k < s->n_stations; k++) {
        int bore = fabs(s->stations[k].r - s->r_inner) <= 1e-9 * s->r_inner;
        double pd = 0, ed = 0, ps = 0, es = 0;
        for (int m = 0; m < WT_CIRC_NF; m++) {
            if (m >= 2 && (bore ? m != WT_CIRC_NF - 1 : m == WT_CIRC_NF - 1)) continue;
            const double *x = a + (k * WT_CIRC_NF + m) * n_t, *y = b + (k * WT_CIRC_NF + m) * n_t;
            for (size_t i = 0; i < n_t; i++) {
                double d = fabs(x[i] - y[i]), p = fabs(y[i]);
                if (m < 2) {
                    pd = fmax(pd, p);
                    ed = fmax(ed, d);
                } else {
                    ps = fmax(ps, p);
                    es = fmax(es, d);
                }
            }
        }
        if (pd > 0) worst = fmax(worst, ed / pd);
        if (ps > 0) worst = fmax(worst, es / ps);
    }
    return worst;
}

/* The histories swapped into cur (prev the previous expansion's) and, when converged or capped,
 * the expansion's description in o->info. */
typedef struct circ_work {
    double *cur, *prev;
    double change;
    int converged, rounds;
} circ_work;

static void swap_work(circ_work *w)
{
    double *tmp = w->prev;
    w->prev = w->cur;
    w->cur = tmp;
}

/* Whether w->cur has converged against w->prev (after the first expansion). */
static int settled(circ_work *w, const wt_waves_spec *s, size_t nt)
{
    if (w->rounds++ > 0) {
        w->change = change_of(w->prev, w->cur, s, nt);
        if (w->change < s->tolerance) w->converged = 1;
    }
    return w->converged;
}

static wt_status galerkin_solve(const wt_waves_spec *s, wt_waves_out *o, circ_work *w, wt_progress *pg, wt_error *err)
{
    wt_circ_spec cs;
    wt__circ_spec_default(&cs);
    cs.E = s->material.E;
    cs.rho = s->material.density;
    cs.nu = s->material.poisson;
    cs.r_inner = s->r_inner;
    cs.r_outer = s->r_outer;
    cs.p0 = s->load.amplitude;
    cs.n_cos = (int)s->n_cos;
    for (size_t i = 0; i < s->n_cos; i++) cs.cos_order[i] = s->cos_terms[i].n, cs.cos_coef[i] = s->cos_terms[i].c;
    cs.keep_m1 = 1; /* the trial set validated against 2-D finite elements (docs/validation.md) */
    cs.enrich = 1;
    int grow_h = s->modes[0] == 0, grow_r = s->modes[1] == 0;
    int H = grow_h ? AUTO_HARMONICS : (int)s->modes[0], R = grow_r ? AUTO_RADIAL : (int)s->modes[1];
    size_t nt = o->n_t;
    wt_circ *c = NULL;
    wt_status st = WT_OK;
    w->converged = !(grow_h || grow_r);
    while (st == WT_OK) {
        cs.n_harm = H;
        cs.n_radial = R;
        wt__circ_free(c);
        c = NULL;
        if ((st = wt__circ_create(&cs, &c, pg, err)) != WT_OK) break;
        if ((st = histories(c, s, o->t, nt, w->cur)) != WT_OK) {
            wt_error_set(err, st, "", "circumferential histories failed: %s", wt_strerror(st));
            break;
        }
        if (settled(w, s, nt)) break;
        /* a homogeneous cylinder has the n = 0 harmonic only: more harmonics change nothing */
        int H2 = grow_h && s->n_cos > 0 ? (H < 4 ? H + 1 : H + 2 * (H / 4)) : H, R2 = grow_r ? 2 * R : R;
        if (H2 > CAP_HARMONICS) H2 = CAP_HARMONICS;
        if (R2 > CAP_RADIAL) R2 = CAP_RADIAL;
        if ((H2 == H && R2 == R) || (long)H2 * R2 > CAP_FUNCTIONS) break;
        H = H2;
        R = R2;
        swap_work(w);
        wt_progress_report(pg, fmin(0.9, 0.2 * w->rounds), "waves");
    }
    if (st == WT_OK) {
        int nc;
        const double *fc = wt__circ_coupled_freqs(c, &nc);
        st = wt__waves_out_set_frequencies(o, fc, (size_t)(nc < 200 ? nc : 200));
        int eff_h = s->n_cos > 0 ? H : 1; /* homogeneous: n = 0 alone */
        wt__waves_modes_init(&o->modes);
        o->modes.method = "galerkin";
        o->modes.harmonics = eff_h;
        o->modes.radial = R;
        o->modes.converged = w->converged;
        o->modes.change_reported = 1;
        o->modes.change = w->change;
        if (pg && !st) pg->modes += (long)eff_h * R;
    }
    wt__circ_free(c);
    return st;
}

static long fe_dofs(int nr, int ns) { return 2L * (2 * nr + 1) * (2 * ns + 1); }

static wt_status fe_solve(const wt_waves_spec *s, wt_waves_out *o, circ_work *w, wt_progress *pg, wt_error *err)
{
    double sector = wt__circ_fe_sector(s);
    int fixed = s->modes[0] > 0 && s->modes[1] > 0;
    int NS = fixed ? (int)s->modes[0] : (int)ceil(FE_START_SECTOR * sector / (0.5 * M_PI) - 1e-9);
    int NR = fixed ? (int)s->modes[1] : FE_START_RADIAL;
    if (NS < 2) NS = 2;
    if (fe_dofs(NR, NS) > 64 * FE_CAP_DOF)
        return wt_error_set(err, WT_ERANGE, "/waves/modes", "a finite-element mesh of %d x %d elements is over the cap", NS, NR);
    size_t nt = o->n_t;
    long steps = 0;
    wt_status st = WT_OK;
    w->converged = fixed;
    while (st == WT_OK) {
        if ((st = wt__circ_fe_histories(s, NR, NS, o->t, nt, w->cur, &steps, pg)) != WT_OK) {
            if (st != WT_ECANCELED) wt_error_set(err, st, "", "circumferential finite elements failed: %s", wt_strerror(st));
            break;
        }
        if (settled(w, s, nt) || fe_dofs(2 * NR, 2 * NS) > FE_CAP_DOF) break;
        NR *= 2;
        NS *= 2;
        swap_work(w);
        wt_progress_report(pg, fmin(0.9, 0.15 * w->rounds), "waves");
    }
    if (st == WT_OK) {
        wt__waves_modes_init(&o->modes);
        o->modes.method = "finite_elements";
        o->modes.sector_elements = NS;
        o->modes.radial_elements = NR;
        o->modes.sector = sector;
        o->modes.time_steps = steps;
        o->modes.converged = w->converged;
        o->modes.change_reported = 1;
        o->modes.change = w->change;
        if (pg && !st) pg->modes += (long)NR * NS;
    }
    return st;
}

/* The histories of w->cur into the result: u and the stresses, and v_m, tau_rt_pa and, on the
 * bore, sigma_tt_bc_pa. */
static wt_status fill_stations(const wt_waves_spec *s, wt_waves_out *o, const double *cur)
{
    size_t nt = o->n_t;
    wt_status st = WT_OK;
    for (size_t k = 0; st == WT_OK && k < o->n_stations; k++) {
        wt_waves_station_out *so = &o->stations[k];
        double *v = NULL, *trt = NULL, *bc = NULL;
        int bore = fabs(so->r - s->r_inner) <= 1e-9 * s->r_inner;
        st = wt__waves_out_add_series(o, k, "v_m", &v);
        if (!st) st = wt__waves_out_add_series(o, k, "tau_rt_pa", &trt);
        if (!st && bore) st = wt__waves_out_add_series(o, k, "sigma_tt_bc_pa", &bc);
        double *dst[WT_CIRC_NF] = {so->u, v, so->sigma_rr, so->sigma_tt, so->sigma_zz, trt, bc};
        for (int m = 0; !st && m < WT_CIRC_NF; m++)
            if (dst[m]) memcpy(dst[m], cur + (k * WT_CIRC_NF + m) * nt, nt * sizeof(double));
    }
    return st;
}

wt_status wt__waves_circ_run(const wt_waves_spec *s, wt_progress *pg, wt_waves_out **out)
{
    wt_error *err = wt_progress_error(pg);
    *out = NULL;
    if (s->load.kind != WT_LOAD_PRESSURE)
        return wt_error_set(err, WT_EUNSUPPORTED, "/waves/load/kind", "the circumferential model takes a pressure load only");
    if (s->outer != WT_OUTER_FREE) return wt_error_set(err, WT_EUNSUPPORTED, "/waves/outer", "the circumferential model needs a free outer surface");
    if (s->material.viscoelastic) return wt_error_set(err, WT_EUNSUPPORTED, "/waves/material/viscoelastic", "the circumferential model is elastic");
    if (s->n_cos > WT_CIRC_MAX_COS) return wt_error_set(err, WT_EUNSUPPORTED, "/waves/inhomogeneity/circumferential/E_cos", "at most %d terms", WT_CIRC_MAX_COS);
    if (s->circ_method == WT_CIRC_GALERKIN && (s->modes[0] > CAP_HARMONICS * 4 || s->modes[1] > 2000))
        return wt_error_set(err, WT_ERANGE, "/waves/modes", "the circumferential model takes at most %d harmonics and 2000 radial functions",
                            CAP_HARMONICS * 4);
    wt_waves_out *o = NULL;
    wt_status st = wt__waves_out_create(s, &o);
    if (st) return wt_error_set(err, st, "", "out of memory");
    size_t nh = s->n_stations * WT_CIRC_NF * o->n_t;
    circ_work w = {calloc(nh ? nh : 1, sizeof(double)), calloc(nh ? nh : 1, sizeof(double)), NAN, 0, 0};
    if (!w.cur || !w.prev) st = wt_error_set(err, WT_ENOMEM, "", "out of memory");
    wt_progress_report(pg, 0.0, "waves");
    if (st == WT_OK)
        st = s->circ_method == WT_CIRC_GALERKIN ? galerkin_solve(s, o, &w, pg, err) : fe_solve(s, o, &w, pg, err);
    if (st == WT_OK) st = fill_stations(s, o, w.cur);
    free(w.cur);
    free(w.prev);
    if (st) {
        wt__waves_out_free(o);
        wt_error_set(err, st, "", "circumferential model failed: %s", wt_strerror(st)); /* unless set already */
        return st;
    }
    *out = o;
    return WT_OK;
}
