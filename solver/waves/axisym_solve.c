/* axisym_solve.c - transient response of the finite hollow cylinder: modal superposition with a
 * static correction, exact Duhamel integrals, and the influence-coefficient method for a
 * prescribed displacement (seed section 2.3.2, Eq. 2-20 to 2-27; appendix K Eq. 18-25;
 * appendix L Eq. 5-11).
 *
 * The footprint is divided into n rings (Eq. 2-20). Ring k carries a uniform traction P_k(t)
 * (pressure for problem 1, axial shear for problem 2). The displacement is split as in (2-21):
 *     u = sum_k u_sk P_k(t) + sum_mj a_mj(t) Phi_mj,
 * u_sk the static field of a unit load on ring k (appendix E, summed to n_static terms). With
 * q_mj the plain modal coordinate, q'' + w^2 q = g(t) = sum_k F_mjk P_k(t) / (rho N_mj) (F the
 * work of ring k's unit traction on Phi_mj, N_mj of Eq. 2-23b), and a = q - g / w^2, which is
 * Eq. (2-23a) with N_a = F / (rho w^2) (the reciprocity identity for the static field). When
 * P_k is linear over a step, g / w^2 is a particular solution and the step is exact:
 *     q(t_n + h) = g1/w^2 + (q_n - g0/w^2) cos wh + (q'_n - (g1-g0)/(h w^2)) sin(wh)/w,
 * so piecewise-linear load histories are integrated without error (steps are split at their
 * breakpoints, jumps included). For a prescribed displacement the ring tractions are unknown and
 * piecewise linear in time: u at every active ring centre at t_{n+1} is an affine function of
 * P(t_{n+1}) with a constant matrix (static influence minus the instantaneous modal response),
 * factored once per active set, so the tractions are re-solved at every step and the modal
 * solution equals the prescribed history at every ring centre and time node (Eq. 2-26). This
 * is the convolution the seed's Eq. (2-25) approximates with an assumed time profile f_p.
 * Time-delayed excitation (appendix L, Eq. 11): ring k's load acts as f(t - z_ck / V_p); a
 * displacement-driven ring is traction free until then.
 *
 * Viscoelastic tissue (appendix K section 2b, Eq. 26-34): the standard linear solid applied to
 * the whole elastic tensor keeps the elastic mode shapes of the relaxed modulus (correspondence
 * principle), so each mode's coordinate is a fixed linear filter of its modal force g (the seed's
 * damped oscillator, or the exact third-order modal equation: a damped oscillator plus the
 * mode's relaxation lag, waves_sls.c) and the static part creeps under each ring's traction (a
 * lag of P common to all modes). Every state - oscillator (y, y'), relaxation lag, creep lag -
 * advances exactly over a step with the tractions linear in it (waves_history.c), so the
 * marching and the influence method are those of the elastic case with a different step
 * matrix; the elastic case is the oscillator alone, y = q.
 */
#include "axisym_impl.h"

#include <gsl/gsl_linalg.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NQ 6 /* u, w, srr, stt, szz, trz */

/* ---- piecewise-linear histories: waves_history.c ---------------------------------------------- */

enum { H_LEFT = -1, H_INSTANT = 0, H_RIGHT = 1 };

static double lin_interp(size_t n, const double *x, const double *y, double v)
{
    if (v <= x[0]) return y[0];
    if (v >= x[n - 1]) return y[n - 1];
    size_t lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (x[mid] <= v) lo = mid; else hi = mid;
    }
    double d = x[hi] - x[lo];
    return d > 0 ? y[lo] + (y[hi] - y[lo]) * (v - x[lo]) / d : y[hi];
}

/* ---- the solver's working set ---------------------------------------------------------------- */

typedef struct work {
    const wt_axisym_spec *sp;
    wt_axisym_lame L;
    wt_axisym_problem pb;
    size_t nm, nr, ns, npts;
    wt_axisym_modes *modes;
    int exact;                   /* the exact standard linear solid: relaxation and creep lags */
    wt_sls_mode *sm;             /* [nm]: how each coordinate follows its modal force */
    wt_osc_step *osc;            /* [nm]: oscillator propagators over dt */
    wt_lag_step *lag3;           /* [nm]: relaxation-lag propagators over dt (exact) */
    wt_lag_step lag4;            /* creep lag over dt (exact) */
    double creep_a, creep_b;     /* h = creep_a P + creep_b Z4 (1, 0 unless exact) */
    double *y, *yd, *z3;         /* [nm] oscillator and relaxation-lag states */
    double *Z4;                  /* [nr] creep-lag state of each ring traction (exact) */
    double *g0, *g1, *a, *b, *z4; /* [nm] */
    double *hw;                  /* [nr] creep of the ring tractions (the static displacement weight) */
    double *G;                   /* [nm * nr]: F / (rho N) */
    double *D;                   /* [nr * nm]: drive component of the mode at ring centres */
    double *US;                  /* [nr * nr]: static drive component at ring l from ring k */
    double *PS;                  /* [ns * NQ * nm]: station fields of the modes */
    double *SS;                  /* [ns * NQ * nr]: station static fields per ring */
    double *PM, *SM;             /* [map_nr * nm] radial pressure factor of the modes, [npts * nr]
                                    static map pressure per ring */
    double *ZM;                  /* [n_axial * map_nz]: z factor of the map pressure */
    double *AM;                  /* [n_axial * map_nr]: work array */
    int *mode_m;                 /* [nm]: axial index m - 1 of each mode */
    double *z1, *z2, *zc;        /* [nr] ring edges and centres */
    double *delay;               /* [nr] time-delayed excitation */
    double *P, *Pn;              /* [nr] ring loads at t_n, t_{n+1} */
    double *target;              /* [nr] */
    int *active;                 /* [nr] */
    double *prof_int;            /* [n_profile] int_0^zeta of the track's profile (ring averages) */
    double *udrive;              /* [nr] the matched displacement of each ring at the last record */
    int *touched;                /* [nr] track: the body has caught up with the ring */
    wt_waves_history h;          /* the load history (a view of the spec's arrays) */
} work;

static void work_free(work *w)
{
    wt__axisym_modes_free(w->modes);
    free(w->sm); free(w->osc); free(w->lag3);
    free(w->y); free(w->yd); free(w->z3); free(w->Z4);
    free(w->g0); free(w->g1); free(w->a); free(w->b); free(w->z4); free(w->hw);
    free(w->G); free(w->D); free(w->US); free(w->PS); free(w->SS); free(w->PM); free(w->SM);
    free(w->ZM); free(w->AM); free(w->mode_m);
    free(w->z1); free(w->z2); free(w->zc); free(w->delay); free(w->P); free(w->Pn);
    free(w->target); free(w->active); free(w->prof_int); free(w->udrive); free(w->touched);
}

void wt__axisym_result_free(wt_axisym_result *r)
{
    if (!r) return;
    free(r->t); free(r->u); free(r->w); free(r->srr); free(r->stt); free(r->szz); free(r->trz); free(r->p);
    free(r->ring_z1); free(r->ring_z2); free(r->ring_load); free(r->ring_target); free(r->ring_drive);
    free(r->freq_hz); free(r->zeta); free(r->map_r); free(r->map_z); free(r->map_peak_p); free(r->peak_p_vs_r);
    free(r);
}

/* z dependence of the six quantities, problem 1 (sin, cos) or 2 (cos, -sin) */
static void zfun(wt_axisym_problem pb, double k, double z, double f[NQ])
{
    double s = sin(k * z), c = cos(k * z);
    if (pb == WT_AXISYM_RADIAL) {
        f[0] = s; f[1] = c; f[2] = s; f[3] = s; f[4] = s; f[5] = c;
    } else {
        f[0] = c; f[1] = -s; f[2] = c; f[3] = c; f[4] = c; f[5] = -s;
    }
}

static wt_status check_spec(const wt_axisym_spec *s, wt_axisym_lame *L, wt_error *err)
{
    wt_status st = wt__axisym_lame_of(&s->geom, L, err);
    if (st != WT_OK) return st;
    const wt_axisym_geom *g = &s->geom;
    if (s->problem != WT_AXISYM_RADIAL && s->problem != WT_AXISYM_AXIAL)
        return wt_error_set(err, WT_EINVAL, "/waves/load/kind", "unknown axisymmetric problem %d", (int)s->problem);
    if (s->drive != WT_AXISYM_TRACTION && s->drive != WT_AXISYM_DISPLACEMENT)
        return wt_error_set(err, WT_EINVAL, "/waves/load/kind", "unknown drive %d", (int)s->drive);
    if (s->n_rings < 0 || s->n_rings > 2000)
        return wt_error_set(err, WT_ERANGE, "/waves/rings", "rings must be in 1..2000 (got %d)", s->n_rings);
    if (s->n_axial < 1 || s->n_radial < 1 || s->n_axial > 20000 || s->n_radial > 20000 ||
        (long)s->n_axial * s->n_radial > 2000000L)
        return wt_error_set(err, WT_ERANGE, "/waves/modes", "modes out of range (%d x %d)", s->n_axial, s->n_radial);
    if (s->n_static < 0 || s->n_static > 200000)
        return wt_error_set(err, WT_ERANGE, "/waves/static_terms", "static terms out of range (%d)", s->n_static);
    if (!(s->dt > 0) || !(s->duration > 0) || !isfinite(s->duration) || s->duration / s->dt > 1e7)
        return wt_error_set(err, WT_ERANGE, "/waves/duration", "need dt > 0, duration > 0, at most 1e7 steps");
    if (s->n_stations > 100000 || (s->n_stations && (!s->st_r || !s->st_z)))
        return wt_error_set(err, WT_EINVAL, "/waves/stations", "bad station list");
    for (size_t i = 0; i < s->n_stations; i++)
        if (!(s->st_r[i] >= g->r_inner && s->st_r[i] <= g->r_outer && s->st_z[i] >= 0 && s->st_z[i] <= g->length))
            return wt_error_set(err, WT_ERANGE, "/waves/stations", "station %zu (r = %g m, z = %g m) is outside the cylinder",
                                i, s->st_r[i], s->st_z[i]);
    if (s->map_nr < 0 || s->map_nz < 0 || (long)s->map_nr * s->map_nz > 1000000L || !(s->map_threshold >= 0))
        return wt_error_set(err, WT_ERANGE, "/waves/map", "bad pressure map size or threshold");
    if (s->viscoelastic && (!(s->tau_epsilon > 0) || !(s->tau_sigma > s->tau_epsilon) || !isfinite(s->tau_sigma) ||
                            (unsigned)s->sls_method >= WT_SLS_METHOD_COUNT))
        return wt_error_set(err, WT_EINVAL, "/waves/material/viscoelastic", "need tau_sigma > tau_epsilon > 0 and a known method");
    if (s->track) {
        const wt_axisym_track *tk = s->track;
        if (s->problem != WT_AXISYM_RADIAL)
            return wt_error_set(err, WT_EINVAL, "/waves/load", "a trajectory drives the radial problem only");
        if (tk->n < 2 || !tk->t || !tk->depth || tk->n_profile < 2 || !tk->zeta || !tk->radius)
            return wt_error_set(err, WT_EINVAL, "/waves/track", "the track needs >= 2 samples and a profile of >= 2 points");
        for (size_t i = 0; i < tk->n; i++) {
            if (!isfinite(tk->t[i]) || !isfinite(tk->depth[i]) ||
                (i && (!(tk->t[i] > tk->t[i - 1]) || tk->depth[i] < tk->depth[i - 1])))
                return wt_error_set(err, WT_EINVAL, "/waves/track", "track times must increase and depths not decrease");
        }
        if (tk->zeta[0] != 0)
            return wt_error_set(err, WT_EINVAL, "/waves/track", "the body profile must start at the tip (zeta = 0)");
        for (size_t i = 0; i < tk->n_profile; i++)
            if (!(tk->radius[i] >= 0) || !isfinite(tk->radius[i]) || (i && !(tk->zeta[i] > tk->zeta[i - 1])))
                return wt_error_set(err, WT_EINVAL, "/waves/track", "profile zeta must increase and radii be >= 0");
        if (!(tk->z_entry >= 0 && tk->z_entry < g->length))
            return wt_error_set(err, WT_ERANGE, "/waves/track", "the entry point must lie in the cylinder");
        if (!(tk->depth[tk->n - 1] > 0))
            return wt_error_set(err, WT_EINVAL, "/waves/track", "the projectile never enters the cylinder");
    } else {
        if (!(s->z_a >= 0 && s->z_b > s->z_a && s->z_b <= g->length))
            return wt_error_set(err, WT_ERANGE, "/waves/footprint", "need 0 <= z_a < z_b <= length (got %g, %g m)", s->z_a,
                                s->z_b);
        if (s->n_history < 1 || !s->hist_t || !s->hist_f || s->n_history > 1000000)
            return wt_error_set(err, WT_EINVAL, "/waves/load/history", "the load needs a history");
        for (size_t i = 0; i < s->n_history; i++)
            if (!isfinite(s->hist_t[i]) || !isfinite(s->hist_f[i]) || (i && !(s->hist_t[i] >= s->hist_t[i - 1])))
                return wt_error_set(err, WT_EINVAL, "/waves/load/history", "history times must not decrease");
        if (!isfinite(s->amplitude))
            return wt_error_set(err, WT_EINVAL, "/waves/load/amplitude", "amplitude must be finite");
        if (!(s->v_p >= 0) || !isfinite(s->v_p))
            return wt_error_set(err, WT_ERANGE, "/waves/load/speed", "projectile speed must be >= 0");
    }
    return WT_OK;
}

static size_t at_least_one(size_t n) { return n > 0 ? n : 1; }
#define ALLOC(p, n)                                                                  \
    do {                                                                             \
        if (!((p) = calloc(at_least_one(n), sizeof *(p)))) return WT_ENOMEM;         \
    } while (0)

/* sin kz sampled as the drive of ring r: its average over the ring (Galerkin, the default) or its
 * value at the ring centre (the seed's collocation). */
static double ring_sample(const work *w, size_t r, double k)
{
    if (w->sp->centre_collocation) return sin(k * w->zc[r]);
    return (cos(k * w->z1[r]) - cos(k * w->z2[r])) / (k * (w->z2[r] - w->z1[r]));
}

/* Rings, static influence, modal coefficients at rings, stations and the map. */
static wt_status setup(work *w, wt_axisym_result *res, wt_progress *pg)
{
    const wt_axisym_spec *sp = w->sp;
    const wt_axisym_geom *g = &sp->geom;
    wt_error *err = wt_progress_error(pg);
    size_t nr = w->nr, nm, ns = w->ns, npts = w->npts;
    ALLOC(w->z1, nr); ALLOC(w->z2, nr); ALLOC(w->zc, nr); ALLOC(w->delay, nr);
    double za = sp->z_a, zb = sp->z_b;
    if (sp->track) {
        za = sp->track->z_entry;
        zb = fmin(g->length, za + sp->track->depth[sp->track->n - 1]);
    }
    for (size_t k = 0; k < nr; k++) {
        w->z1[k] = za + (zb - za) * (double)k / nr;
        w->z2[k] = za + (zb - za) * (double)(k + 1) / nr;
        w->zc[k] = 0.5 * (w->z1[k] + w->z2[k]);
        w->delay[k] = (!sp->track && sp->v_p > 0) ? w->zc[k] / sp->v_p : 0.0;
    }
    wt_status st = wt__axisym_modes_create(g, sp->n_axial, sp->n_radial, sp->n_sub, &w->modes, pg);
    if (st != WT_OK) return st;
    nm = w->nm = wt__axisym_modes_count(w->modes);
    ALLOC(w->sm, nm); ALLOC(w->osc, nm); ALLOC(w->lag3, nm);
    ALLOC(w->y, nm); ALLOC(w->yd, nm); ALLOC(w->z3, nm); ALLOC(w->Z4, nr);
    ALLOC(w->g0, nm); ALLOC(w->g1, nm); ALLOC(w->a, nm); ALLOC(w->b, nm); ALLOC(w->z4, nm); ALLOC(w->hw, nr);
    ALLOC(w->G, nm * nr); ALLOC(w->D, nr * nm); ALLOC(w->US, nr * nr);
    ALLOC(w->PS, ns * NQ * nm); ALLOC(w->SS, ns * NQ * nr);
    ALLOC(w->PM, (size_t)sp->map_nr * nm); ALLOC(w->SM, npts * nr); ALLOC(w->mode_m, nm);
    ALLOC(w->ZM, (size_t)sp->n_axial * sp->map_nz); ALLOC(w->AM, (size_t)sp->n_axial * sp->map_nr);
    ALLOC(w->P, nr); ALLOC(w->Pn, nr); ALLOC(w->target, nr); ALLOC(w->active, nr);
    ALLOC(w->udrive, nr); ALLOC(w->touched, nr);
    ALLOC(res->freq_hz, nm); ALLOC(res->zeta, nm);
    res->n_modes = nm;
    const double ri = g->r_inner, rho = w->L.rho;
    const int radial = w->pb == WT_AXISYM_RADIAL;
    const wt_waves_material mat = {g->E, g->density, g->nu, sp->viscoelastic, sp->tau_sigma, sp->tau_epsilon,
                                   sp->sls_method};
    w->exact = sp->viscoelastic && sp->sls_method == WT_SLS_EXACT;
    w->creep_a = 1.0;
    w->creep_b = 0.0;
    if (w->exact) { /* h = beta^-1 P = (te/ts) P + ((ts - te)/ts^2) (e^(-t/ts) * P) */
        w->creep_a = sp->tau_epsilon / sp->tau_sigma;
        w->creep_b = (sp->tau_sigma - sp->tau_epsilon) / (sp->tau_sigma * sp->tau_sigma);
        wt__lag_step_init(&w->lag4, -1.0 / sp->tau_sigma, sp->dt);
    }
    for (size_t i = 0; i < nm; i++) {
        const wt_axisym_mode *mo = wt__axisym_modes_get(w->modes, i);
        double k = mo->kz;
        if ((st = wt__sls_traction_mode(mo->omega, &mat, &w->sm[i])) != WT_OK)
            return wt_error_set(err, st, "/waves/material/viscoelastic",
                                "mode m=%d j=%d (%.6g Hz): no %s modal equation for this standard linear solid", mo->m, mo->j,
                                mo->omega / (2 * M_PI), st == WT_EUNSUPPORTED ? "damped (it is over-damped)" : "exact");
        const wt_sls_mode *q = &w->sm[i];
        wt__osc_step_init(&w->osc[i], q->omega, q->zeta, sp->dt);
        if (w->exact) wt__lag_step_init(&w->lag3[i], q->s3, sp->dt);
        /* the frequency of the damped oscillation, omega_R = omega sqrt(1 - zeta^2) */
        res->freq_hz[i] = q->omega * sqrt(1.0 - q->zeta * q->zeta) / (2 * M_PI);
        res->zeta[i] = q->zeta;
        w->mode_m[i] = mo->m - 1;
        /* work of a unit traction on ring k: problem 1 pressure along +r on u_bar sin kz; problem
         * 2 traction along +z on w = -w_bar sin kz */
        double amp = radial ? mo->u_inner : -mo->w_inner;
        for (size_t r = 0; r < nr; r++) {
            double F = 2 * M_PI * ri * amp * (cos(k * w->z1[r]) - cos(k * w->z2[r])) / k;
            w->G[i * nr + r] = F / (rho * mo->norm);
            w->D[r * nm + i] = amp * ring_sample(w, r, k);
        }
        double f[NQ], zf[NQ];
        for (size_t s = 0; s < ns; s++) {
            wt__axisym_mode_radial(g, mo, sp->st_r[s], f);
            zfun(w->pb, k, sp->st_z[s], zf);
            for (int c = 0; c < NQ; c++) w->PS[(s * NQ + c) * nm + i] = f[c] * zf[c];
        }
    }
    /* map points */
    int mnr = sp->map_nr, mnz = sp->map_nz;
    if (npts) {
        ALLOC(res->map_r, (size_t)mnr); ALLOC(res->map_z, (size_t)mnz);
        ALLOC(res->map_peak_p, npts); ALLOC(res->peak_p_vs_r, (size_t)mnr);
        double ratio = g->r_outer / g->r_inner;
        res->volume_total = 0;
        for (int i = 0; i < mnr; i++)
            res->map_r[i] = ri * pow(ratio, (i + 0.5) / mnr);
        for (int j = 0; j < mnz; j++) res->map_z[j] = g->length * (j + 0.5) / mnz;
        for (size_t pt = 0; pt < npts; pt++) res->map_peak_p[pt] = -INFINITY;
        res->map_nr = mnr;
        res->map_nz = mnz;
        /* p(r, z) = sum_m Z_m(z) sum_j a_mj P_mj(r): radial and axial factors kept apart */
        for (size_t i = 0; i < nm; i++) {
            const wt_axisym_mode *mo = wt__axisym_modes_get(w->modes, i);
            for (int ir = 0; ir < mnr; ir++) {
                double f[NQ];
                wt__axisym_mode_radial(g, mo, res->map_r[ir], f);
                w->PM[(size_t)ir * nm + i] = -(f[2] + f[3] + f[4]) / 3.0;
            }
        }
        for (int m = 1; m <= sp->n_axial; m++)
            for (int iz = 0; iz < mnz; iz++) {
                double zf[NQ];
                zfun(w->pb, m * M_PI / g->length, res->map_z[iz], zf);
                w->ZM[(size_t)(m - 1) * mnz + iz] = zf[2];
            }
    }
    /* static series: for each m one 4x4 solve; accumulate rings, stations, map */
    int nst = sp->n_static > 0 ? sp->n_static : (sp->n_axial > 400 ? sp->n_axial : 400);
    res->n_static = nst;
    for (int m = 1; m <= nst; m++) {
        if ((m & 63) == 0 && (st = wt_progress_check(pg)) != WT_OK) return st;
        double k = m * M_PI / g->length, coef[4], f[NQ], zf[NQ];
        if ((st = wt__axisym_static_coef(g, k, w->pb, coef)) != WT_OK)
            return wt_error_set(err, st, "", "static solution failed for m = %d", m);
        wt__axisym_static_radial(g, k, coef, ri, f);
        double dr = radial ? f[0] : -f[1]; /* drive component at r_inner (times sin kz) */
        for (size_t kr = 0; kr < nr; kr++) {
            double fk = 2 * (cos(k * w->z1[kr]) - cos(k * w->z2[kr])) / (k * g->length);
            for (size_t l = 0; l < nr; l++) w->US[l * nr + kr] += fk * dr * ring_sample(w, l, k);
        }
        for (size_t s = 0; s < ns; s++) {
            wt__axisym_static_radial(g, k, coef, sp->st_r[s], f);
            zfun(w->pb, k, sp->st_z[s], zf);
            for (size_t kr = 0; kr < nr; kr++) {
                double fk = 2 * (cos(k * w->z1[kr]) - cos(k * w->z2[kr])) / (k * g->length);
                for (int c = 0; c < NQ; c++) w->SS[(s * NQ + c) * nr + kr] += fk * f[c] * zf[c];
            }
        }
        for (int ir = 0; ir < mnr && npts; ir++) {
            wt__axisym_static_radial(g, k, coef, res->map_r[ir], f);
            double pr = -(f[2] + f[3] + f[4]) / 3.0;
            for (int iz = 0; iz < mnz; iz++) {
                zfun(w->pb, k, res->map_z[iz], zf);
                for (size_t kr = 0; kr < nr; kr++) {
                    double fk = 2 * (cos(k * w->z1[kr]) - cos(k * w->z2[kr])) / (k * g->length);
                    w->SM[((size_t)iz * mnr + ir) * nr + kr] += fk * pr * zf[2];
                }
            }
        }
    }
    return WT_OK;
}

/* g = sum_k G_ik P_k */
static void modal_force(const work *w, const double *P, double *g)
{
    size_t nm = w->nm, nr = w->nr;
    for (size_t i = 0; i < nm; i++) {
        const double *Gi = w->G + i * nr;
        double s = 0;
        for (size_t k = 0; k < nr; k++) s += Gi[k] * P[k];
        g[i] = s;
    }
}

/* One exact step of length h with the modal forces linear from g0 to g1 and the ring tractions
 * from P0 to P1 (standard: h = dt, the propagators built once; otherwise built here). */
static void advance(work *w, double h, const double *g0, const double *g1, const double *P0, const double *P1,
                    int standard)
{
    for (size_t i = 0; i < w->nm; i++) {
        const wt_sls_mode *q = &w->sm[i];
        wt_osc_step tmp;
        const wt_osc_step *os = &w->osc[i];
        if (!standard) {
            wt__osc_step_init(&tmp, q->omega, q->zeta, h);
            os = &tmp;
        }
        wt_osc_step_apply(os, g0[i], g1[i], &w->y[i], &w->yd[i]);
        if (w->exact) {
            wt_lag_step lt;
            const wt_lag_step *ls = &w->lag3[i];
            if (!standard) {
                wt__lag_step_init(&lt, q->s3, h);
                ls = &lt;
            }
            wt_lag_step_apply(ls, g0[i], g1[i], &w->z3[i]);
        }
    }
    if (w->exact) {
        wt_lag_step lt;
        const wt_lag_step *ls = &w->lag4;
        if (!standard) {
            wt__lag_step_init(&lt, -1.0 / w->sp->tau_sigma, h);
            ls = &lt;
        }
        for (size_t k = 0; k < w->nr; k++) wt_lag_step_apply(ls, P0[k], P1[k], &w->Z4[k]);
    }
}

/* The coordinates a (displacement) and b (stress) of every mode and the creep weights h of the
 * rings, for the tractions P (modal force g) acting now. */
static void coordinates(work *w, const double *P, const double *g)
{
    size_t nm = w->nm, nr = w->nr;
    if (w->exact) {
        modal_force(w, w->Z4, w->z4); /* the creep lag of g_i is sum_k G_ik Z4_k */
        for (size_t k = 0; k < nr; k++) w->hw[k] = w->creep_a * P[k] + w->creep_b * w->Z4[k];
    } else {
        memcpy(w->hw, P, nr * sizeof *w->hw);
    }
    for (size_t i = 0; i < nm; i++) {
        const wt_sls_mode *q = &w->sm[i];
        double a = q->c0 * g[i] + q->cy * w->y[i] + q->cyd * w->yd[i];
        double b = q->d0 * g[i] + q->dy * w->y[i] + q->dyd * w->yd[i];
        if (w->exact) {
            a += q->c3 * w->z3[i] + q->c4 * w->z4[i];
            b += q->d3 * w->z3[i];
        }
        w->a[i] = a;
        w->b[i] = b;
    }
}

/* ring loads of a traction drive at time t (H_LEFT, H_RIGHT or H_INSTANT) */
static void traction_loads(const work *w, double t, int side, double *P)
{
    for (size_t k = 0; k < w->nr; k++) P[k] = w->sp->amplitude * wt__waves_history_limit(&w->h, t - w->delay[k], side);
}

/* int_0^zeta of the track's body profile, extended by 0 ahead of the tip and by its last radius
 * behind the body */
static double profile_integral(const work *w, double zeta)
{
    const wt_axisym_track *tk = w->sp->track;
    size_t n = tk->n_profile;
    if (zeta <= 0) return 0.0;
    if (zeta >= tk->zeta[n - 1]) return w->prof_int[n - 1] + tk->radius[n - 1] * (zeta - tk->zeta[n - 1]);
    size_t lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (tk->zeta[mid] <= zeta) lo = mid; else hi = mid;
    }
    double x = zeta - tk->zeta[lo], r0 = tk->radius[lo];
    double r1 = lin_interp(n, tk->zeta, tk->radius, zeta);
    return w->prof_int[lo] + 0.5 * (r0 + r1) * x;
}

/* Prescribed displacement of ring k at t and whether the ring is in contact. With a track the
 * body is a unilateral contact: a ring within the body's reach is taken only once the body's
 * profile there has caught up with where the wall already is (the wall ahead of the tip is
 * pushed out by its neighbours, which the profile does not know), so the prescribed displacement
 * never jumps (a jump would be an impulse of unbounded stress under refinement); then it follows
 * the body until the body's end has passed. latch: the marching records the contacts (the
 * pre-scan for the divergence guard does not; it takes every ring within reach). */
static void displacement_targets(work *w, double t, double *target, int *active, int latch)
{
    const wt_axisym_spec *sp = w->sp;
    for (size_t k = 0; k < w->nr; k++) {
        if (sp->track) {
            const wt_axisym_track *tk = sp->track;
            double depth = lin_interp(tk->n, tk->t, tk->depth, t), zmax = tk->zeta[tk->n_profile - 1], prof;
            int reach;
            if (sp->centre_collocation) { /* the profile at the ring centre */
                double zeta = depth - (w->zc[k] - tk->z_entry);
                reach = zeta >= 0 && zeta <= zmax;
                prof = reach ? lin_interp(tk->n_profile, tk->zeta, tk->radius, zeta) : 0.0;
            } else { /* its average over the ring, while any part of the ring is within reach */
                double za = depth - (w->z1[k] - tk->z_entry), zb = depth - (w->z2[k] - tk->z_entry);
                reach = za >= 0 && zb <= zmax;
                prof = reach ? (profile_integral(w, za) - profile_integral(w, zb)) / (za - zb) : 0.0;
            }
            if (latch && reach && !w->touched[k] && prof >= w->udrive[k]) w->touched[k] = 1;
            active[k] = reach && (!latch || w->touched[k]);
            target[k] = active[k] ? prof : 0.0;
        } else {
            double tau = t - w->delay[k];
            active[k] = sp->v_p > 0 ? tau >= 0 : 1;
            double v = sp->history_is_velocity ? wt__waves_history_integral(&w->h, 1, tau) : wt__waves_history_eval(&w->h, tau);
            target[k] = active[k] ? sp->amplitude * v : 0.0;
        }
    }
}

static int cmp_dbl(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Outputs at time node n with the ring loads P (and their modal force g) acting at that instant:
 * u = sum_k u_sk h_k + sum a Phi, sigma = sum_k sigma_sk P_k + sum b Sigma (h = P, b = a for the
 * elastic solid). */
static void record(work *w, wt_axisym_result *res, size_t n, const double *P, const double *g)
{
    size_t nm = w->nm, nr = w->nr, nt = res->n_t;
    coordinates(w, P, g);
    for (size_t s = 0; s < w->ns; s++) {
        double v[NQ];
        for (int c = 0; c < NQ; c++) {
            const double *ps = w->PS + (s * NQ + c) * nm, *ss = w->SS + (s * NQ + c) * nr;
            const double *co = c < 2 ? w->a : w->b, *lo = c < 2 ? w->hw : P;
            double acc = 0;
            for (size_t i = 0; i < nm; i++) acc += ps[i] * co[i];
            for (size_t k = 0; k < nr; k++) acc += ss[k] * lo[k];
            v[c] = acc;
        }
        size_t o = s * nt + n;
        res->u[o] = v[0]; res->w[o] = v[1]; res->srr[o] = v[2]; res->stt[o] = v[3];
        res->szz[o] = v[4]; res->trz[o] = v[5];
        res->p[o] = -(v[2] + v[3] + v[4]) / 3.0;
    }
    for (size_t l = 0; l < nr; l++) {
        const double *dl = w->D + l * nm, *ul = w->US + l * nr;
        double acc = 0;
        for (size_t i = 0; i < nm; i++) acc += dl[i] * w->a[i];
        for (size_t k = 0; k < nr; k++) acc += ul[k] * w->hw[k];
        res->ring_drive[l * nt + n] = acc;
        w->udrive[l] = acc;
        res->ring_load[l * nt + n] = P[l];
        res->ring_target[l * nt + n] = w->sp->drive == WT_AXISYM_DISPLACEMENT ? w->target[l] : NAN;
    }
    if (w->npts) {
        const size_t mnr = (size_t)w->sp->map_nr, mnz = (size_t)w->sp->map_nz, na = (size_t)w->sp->n_axial;
        memset(w->AM, 0, na * mnr * sizeof *w->AM);
        for (size_t ir = 0; ir < mnr; ir++) {
            const double *pm = w->PM + ir * nm;
            for (size_t i = 0; i < nm; i++) w->AM[(size_t)w->mode_m[i] * mnr + ir] += pm[i] * w->b[i];
        }
        for (size_t iz = 0; iz < mnz; iz++)
            for (size_t ir = 0; ir < mnr; ir++) {
                size_t pt = iz * mnr + ir;
                const double *sm = w->SM + pt * nr;
                double acc = 0;
                for (size_t m = 0; m < na; m++) acc += w->AM[m * mnr + ir] * w->ZM[m * mnz + iz];
                for (size_t k = 0; k < nr; k++) acc += sm[k] * P[k];
                if (acc > res->map_peak_p[pt]) res->map_peak_p[pt] = acc;
            }
    }
}

/* Influence matrix of the displacement drive for the current active set, LU-factored. */
typedef struct infl {
    size_t na;
    size_t idx[2000];
    double *lu;   /* [na * na] */
    size_t perm[2000];
} infl;

static wt_status influence_factor(const work *w, const double *Afull, const int *active, infl *f)
{
    size_t nr = w->nr;
    f->na = 0;
    for (size_t k = 0; k < nr; k++)
        if (active[k]) f->idx[f->na++] = k;
    for (size_t a = 0; a < f->na; a++)
        for (size_t b = 0; b < f->na; b++) f->lu[a * f->na + b] = Afull[f->idx[a] * nr + f->idx[b]];
    if (!f->na) return WT_OK;
    gsl_matrix_view M = gsl_matrix_view_array(f->lu, f->na, f->na);
    gsl_permutation perm = {f->na, f->perm};
    int sg;
    if (gsl_linalg_LU_decomp(&M.matrix, &perm, &sg) != 0) return WT_ESOLVER;
    for (size_t a = 0; a < f->na; a++)
        if (!(fabs(f->lu[a * f->na + a]) > 0)) return WT_ESOLVER;
    return WT_OK;
}

/* ||US^-1||_inf of the static influence matrix of all rings (0 when singular). */
static double static_inverse_norm(const work *w)
{
    size_t nr = w->nr;
    double *a = malloc(nr * nr * sizeof *a), *inv = malloc(nr * nr * sizeof *inv);
    size_t *pd = malloc(nr * sizeof *pd);
    double norm = 0;
    if (a && inv && pd) {
        memcpy(a, w->US, nr * nr * sizeof *a);
        gsl_matrix_view A = gsl_matrix_view_array(a, nr, nr), I = gsl_matrix_view_array(inv, nr, nr);
        gsl_permutation perm = {nr, pd};
        int sg;
        if (gsl_linalg_LU_decomp(&A.matrix, &perm, &sg) == 0 && gsl_linalg_LU_invert(&A.matrix, &perm, &I.matrix) == 0)
            for (size_t i = 0; i < nr; i++) {
                double row = 0;
                for (size_t j = 0; j < nr; j++) row += fabs(inv[i * nr + j]);
                norm = fmax(norm, row);
            }
        if (!isfinite(norm)) norm = 0;
    }
    free(a);
    free(inv);
    free(pd);
    return norm > 0 ? norm : INFINITY;
}

/* Scratch of the time march: the traction drive's sorted history breakpoints and sub-step
 * loads, or the displacement drive's influence system (Afull = A of every ring, f its factored
 * active part) and the known part of the ring displacements. */
typedef struct march_buf {
    double *brk, *gm, *Pm;          /* traction drive */
    size_t nbrk, ib;
    double *Afull, *known, *bk, *Kc, *Z4k; /* displacement drive */
    infl f;
    int *act_prev;
    double guard;
} march_buf;

static void march_buf_free(march_buf *b)
{
    free(b->brk);
    free(b->gm);
    free(b->Pm);
    free(b->Afull);
    free(b->known);
    free(b->bk);
    free(b->Kc);
    free(b->Z4k);
    free(b->f.lu);
    free(b->act_prev);
}

/* Traction drive: the breakpoints of every ring's history, for exact sub-steps, and the load
 * just after t = 0. */
static wt_status traction_setup(work *w, march_buf *b)
{
    size_t nm = w->nm, nr = w->nr;
    b->nbrk = nr * (w->h.n + 1);
    if (!(b->brk = malloc(b->nbrk * sizeof *b->brk)) || !(b->gm = malloc(nm * sizeof *b->gm)) ||
        !(b->Pm = malloc(nr * sizeof *b->Pm)))
        return WT_ENOMEM;
    size_t c = 0;
    for (size_t k = 0; k < nr; k++)
        for (size_t i = 0; i < w->h.n; i++) b->brk[c++] = w->delay[k] + w->h.t[i];
    b->nbrk = c;
    qsort(b->brk, b->nbrk, sizeof *b->brk, cmp_dbl);
    traction_loads(w, 0.0, H_RIGHT, w->P);
    return WT_OK;
}

/* Displacement drive: the influence matrix of the step's end tractions and the divergence
 * guard. a_i(t1) = (known) + K_i g_i(t1), K_i the coefficient of the step's end load in the
 * propagated coordinate; h_k(t1) = (known) + H1 P_k(t1). Then
 * A_lk = H1 US_lk + sum_i D_li K_i G_ik (elastic: K_i = -sin(w dt) / (dt w^3), H1 = 1). */
static wt_status displacement_setup(work *w, march_buf *b, size_t nt)
{
    size_t nm = w->nm, nr = w->nr;
    const double dt = w->sp->dt;
    if (!(b->Afull = malloc(nr * nr * sizeof *b->Afull)) || !(b->known = malloc(nr * sizeof *b->known)) ||
        !(b->bk = malloc(nr * sizeof *b->bk)) || !(b->f.lu = malloc(nr * nr * sizeof *b->f.lu)) ||
        !(b->act_prev = malloc(nr * sizeof *b->act_prev)) || !(b->Kc = malloc(nm * sizeof *b->Kc)) ||
        !(b->Z4k = malloc(nr * sizeof *b->Z4k)))
        return WT_ENOMEM;
    double H1 = w->exact ? w->creep_a + w->creep_b * w->lag4.p2 / dt : 1.0;
    for (size_t i = 0; i < nm; i++) {
        const wt_sls_mode *q = &w->sm[i];
        b->Kc[i] = q->c0 + q->cy * w->osc[i].b1b + q->cyd * w->osc[i].b2b;
        if (w->exact) b->Kc[i] += q->c3 * w->lag3[i].p2 / dt + q->c4 * w->lag4.p2 / dt;
    }
    for (size_t l = 0; l < nr; l++)
        for (size_t k = 0; k < nr; k++) {
            double s = 0;
            for (size_t i = 0; i < nm; i++) s += w->D[l * nm + i] * b->Kc[i] * w->G[i * nr + k];
            b->Afull[l * nr + k] = H1 * w->US[l * nr + k] + s;
        }
    /* divergence guard: no physical traction exceeds the static tractions of the largest
     * prescribed displacement by 1e8 (the dynamic ones are ~ rho c_d v, a few hundred
     * times the static ones at most) */
    double tmax = 0;
    for (size_t n = 0; n < nt; n++) {
        displacement_targets(w, n * dt, w->target, w->active, 0);
        for (size_t k = 0; k < nr; k++) tmax = fmax(tmax, fabs(w->target[k]));
    }
    b->guard = 1e8 * tmax * static_inverse_norm(w);
    displacement_targets(w, 0.0, w->target, w->active, 1);
    for (size_t k = 0; k < nr; k++) {
        b->act_prev[k] = -1;
        w->P[k] = 0; /* at rest at t = 0: the displacement drive starts from zero load */
    }
    return WT_OK;
}

/* One step of the traction drive from t0 to t1, split exactly at the history breakpoints
 * inside it. */
static void traction_step(work *w, march_buf *b, double t0, double t1)
{
    size_t nm = w->nm, nr = w->nr;
    double ta = t0;
    memcpy(b->gm, w->g0, nm * sizeof *b->gm);
    memcpy(b->Pm, w->P, nr * sizeof *b->Pm);
    while (b->ib < b->nbrk && b->brk[b->ib] <= t0) b->ib++;
    int split = 0;
    while (b->ib < b->nbrk && b->brk[b->ib] < t1) {
        double tb = b->brk[b->ib++];
        if (tb <= ta) continue;
        traction_loads(w, tb, H_LEFT, w->Pn);
        modal_force(w, w->Pn, w->g1);
        advance(w, tb - ta, b->gm, w->g1, b->Pm, w->Pn, 0);
        traction_loads(w, tb, H_RIGHT, b->Pm); /* a jump changes g and P, not the states */
        modal_force(w, b->Pm, b->gm);
        ta = tb;
        split = 1;
    }
    traction_loads(w, t1, H_LEFT, w->Pn);
    modal_force(w, w->Pn, w->g1);
    advance(w, t1 - ta, b->gm, w->g1, b->Pm, w->Pn, !split);
    traction_loads(w, t1, H_RIGHT, w->P);
    if (memcmp(w->P, w->Pn, nr * sizeof *w->P) != 0)
        modal_force(w, w->P, w->g0);
    else
        memcpy(w->g0, w->g1, nm * sizeof *w->g0);
}

/* The known part of u at the rings at t1 (P(t1) = 0): the states propagated with the step's
 * end load zero, into b->known. */
static void displacement_known(work *w, march_buf *b)
{
    size_t nm = w->nm, nr = w->nr;
    const double dt = w->sp->dt;
    for (size_t k = 0; k < nr; k++)
        b->Z4k[k] = w->exact ? w->lag4.E * w->Z4[k] + (w->lag4.p1 - w->lag4.p2 / dt) * w->P[k] : 0.0;
    if (w->exact) modal_force(w, b->Z4k, w->z4);
    for (size_t i = 0; i < nm; i++) {
        const wt_sls_mode *q = &w->sm[i];
        const wt_osc_step *os = &w->osc[i];
        double yk = os->a11 * w->y[i] + os->a12 * w->yd[i] + os->b1a * w->g0[i];
        double ydk = os->a21 * w->y[i] + os->a22 * w->yd[i] + os->b2a * w->g0[i];
        double ak = q->cy * yk + q->cyd * ydk;
        if (w->exact) {
            const wt_lag_step *ls = &w->lag3[i];
            ak += q->c3 * (ls->E * w->z3[i] + (ls->p1 - ls->p2 / dt) * w->g0[i]) + q->c4 * w->z4[i];
        }
        w->a[i] = ak;
    }
    for (size_t l = 0; l < nr; l++) {
        const double *dl = w->D + l * nm, *ul = w->US + l * nr;
        double acc = 0;
        for (size_t i = 0; i < nm; i++) acc += dl[i] * w->a[i];
        if (w->exact)
            for (size_t k = 0; k < nr; k++) acc += ul[k] * w->creep_b * b->Z4k[k];
        b->known[l] = acc;
    }
}

/* One step of the displacement drive to t1: the ring tractions that meet the prescribed
 * displacements of the active rings (influence method), then the modal step under them. */
static wt_status displacement_step(work *w, march_buf *b, double t1, wt_error *err)
{
    size_t nm = w->nm, nr = w->nr;
    const double dt = w->sp->dt;
    wt_status st;
    displacement_targets(w, t1, w->target, w->active, 1);
    if (memcmp(w->active, b->act_prev, nr * sizeof *b->act_prev) != 0) {
        if ((st = influence_factor(w, b->Afull, w->active, &b->f)) != WT_OK)
            return wt_error_set(err, st, "", "singular influence matrix at t = %g s", t1);
        memcpy(b->act_prev, w->active, nr * sizeof *b->act_prev);
    }
    displacement_known(w, b);
    for (size_t k = 0; k < nr; k++) w->Pn[k] = 0;
    if (b->f.na) {
        for (size_t a = 0; a < b->f.na; a++) b->bk[a] = w->target[b->f.idx[a]] - b->known[b->f.idx[a]];
        gsl_matrix_view M = gsl_matrix_view_array(b->f.lu, b->f.na, b->f.na);
        gsl_permutation perm = {b->f.na, b->f.perm};
        gsl_vector_view B = gsl_vector_view_array(b->bk, b->f.na);
        if (gsl_linalg_LU_svx(&M.matrix, &perm, &B.vector) != 0)
            return wt_error_set(err, WT_ESOLVER, "", "influence solve failed at t = %g s", t1);
        for (size_t a = 0; a < b->f.na; a++) {
            w->Pn[b->f.idx[a]] = b->bk[a];
            if (!(fabs(b->bk[a]) <= b->guard))
                return wt_error_set(err, WT_ENOCONV, "/waves/rings",
                                    "the ring tractions diverge at t = %g s (%.3g Pa): %s", t1, b->bk[a],
                                    w->sp->centre_collocation
                                        ? "the ring-centre collocation is unstable for these rings and modes "
                                          "(use the ring-average constraint, more rings or fewer modes)"
                                        : "the influence system is ill-conditioned");
        }
    }
    modal_force(w, w->Pn, w->g1);
    advance(w, dt, w->g0, w->g1, w->P, w->Pn, 1);
    memcpy(w->P, w->Pn, nr * sizeof *w->P);
    memcpy(w->g0, w->g1, nm * sizeof *w->g0);
    return WT_OK;
}

/* Records sample n: the histories at the stations under the load acting at t_n. */
static void march_record(work *w, wt_axisym_result *res, size_t n)
{
    res->t[n] = n * w->sp->dt;
    if (w->sp->drive == WT_AXISYM_TRACTION) {
        traction_loads(w, n * w->sp->dt, H_INSTANT, w->Pn);
        modal_force(w, w->Pn, w->g1);
        record(w, res, n, w->Pn, w->g1);
    } else {
        record(w, res, n, w->P, w->g0);
    }
}

/* The time march: set-up of the drive, then record and step every sample. */
static wt_status march(work *w, wt_axisym_result *res, wt_progress *pg)
{
    const wt_axisym_spec *sp = w->sp;
    wt_error *err = wt_progress_error(pg);
    size_t nm = w->nm, nt = res->n_t;
    const double dt = sp->dt;
    march_buf b = {0};
    b.guard = INFINITY;
    wt_status st = sp->drive == WT_AXISYM_TRACTION ? traction_setup(w, &b) : displacement_setup(w, &b, nt);
    if (st != WT_OK) goto done;
    modal_force(w, w->P, w->g0);
    memset(w->y, 0, nm * sizeof *w->y);
    memset(w->yd, 0, nm * sizeof *w->yd);
    memset(w->z3, 0, nm * sizeof *w->z3);
    memset(w->Z4, 0, w->nr * sizeof *w->Z4);
    /* with a load already acting at t = 0 the cylinder starts from rest: every state is 0 and
     * the static part is balanced by the direct term of the coordinates (a = -g0/w^2) */
    for (size_t n = 0; n < nt; n++) {
        march_record(w, res, n);
        if (n + 1 == nt) break;
        if ((n & 127) == 0) {
            if ((st = wt_progress_check(pg)) != WT_OK) goto done;
            wt_progress_report(pg, (double)n / nt, "waves: axisymmetric transient");
        }
        double t0 = n * dt, t1 = (n + 1) * dt;
        if (sp->drive == WT_AXISYM_TRACTION)
            traction_step(w, &b, t0, t1);
        else if ((st = displacement_step(w, &b, t1, err)) != WT_OK)
            goto done;
        for (size_t i = 0; i < nm; i++)
            if (!isfinite(w->y[i]) || !isfinite(w->yd[i])) {
                st = wt_error_set(err, WT_ESOLVER, "", "modal coordinate %zu not finite at t = %g s", i, t1);
                goto done;
            }
    }
done:
    march_buf_free(&b);
    if (pg) pg->ode_steps += (long)nt;
    return st;
}

wt_status wt__axisym_solve(const wt_axisym_spec *spec, wt_axisym_result **out, wt_progress *pg)
{
    *out = NULL;
    wt_error *err = wt_progress_error(pg);
    work w;
    memset(&w, 0, sizeof w);
    w.sp = spec;
    wt_status st = check_spec(spec, &w.L, err);
    if (st != WT_OK) return st;
    w.pb = spec->problem;
    w.nr = spec->n_rings > 0 ? (size_t)spec->n_rings : 8;
    w.ns = spec->n_stations;
    w.npts = (spec->map_nr > 0 && spec->map_nz > 0) ? (size_t)spec->map_nr * (size_t)spec->map_nz : 0;
    if (!spec->track) {
        w.h.n = spec->n_history;
        w.h.t = (double *)spec->hist_t; /* read only: the history functions take it const */
        w.h.f = (double *)spec->hist_f;
    } else if (!spec->centre_collocation) {
        const wt_axisym_track *tk = spec->track;
        if (!(w.prof_int = calloc(tk->n_profile, sizeof *w.prof_int))) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
        for (size_t i = 1; i < tk->n_profile; i++)
            w.prof_int[i] = w.prof_int[i - 1] + 0.5 * (tk->radius[i] + tk->radius[i - 1]) * (tk->zeta[i] - tk->zeta[i - 1]);
    }
    wt_axisym_result *res = calloc(1, sizeof *res);
    if (!res) {
        work_free(&w);
        return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    }
    size_t nt = (size_t)llround(spec->duration / spec->dt) + 1;
    res->n_t = nt;
    res->n_stations = w.ns;
    res->n_rings = w.nr;
    res->n_axial = spec->n_axial;
    res->n_radial = spec->n_radial;
    res->map_threshold = spec->map_threshold > 0 ? spec->map_threshold : 14e5;
    size_t nsn = w.ns * nt;
    if (!(res->t = calloc(nt, sizeof *res->t)) || !(res->u = calloc(nsn ? nsn : 1, sizeof(double))) ||
        !(res->w = calloc(nsn ? nsn : 1, sizeof(double))) || !(res->srr = calloc(nsn ? nsn : 1, sizeof(double))) ||
        !(res->stt = calloc(nsn ? nsn : 1, sizeof(double))) || !(res->szz = calloc(nsn ? nsn : 1, sizeof(double))) ||
        !(res->trz = calloc(nsn ? nsn : 1, sizeof(double))) || !(res->p = calloc(nsn ? nsn : 1, sizeof(double))) ||
        !(res->ring_z1 = calloc(w.nr, sizeof(double))) || !(res->ring_z2 = calloc(w.nr, sizeof(double))) ||
        !(res->ring_load = calloc(w.nr * nt, sizeof(double))) ||
        !(res->ring_target = calloc(w.nr * nt, sizeof(double))) ||
        !(res->ring_drive = calloc(w.nr * nt, sizeof(double))))
        st = wt_error_set(err, WT_ENOMEM, "", "out of memory for %zu samples", nt);
    if (st == WT_OK) {
        st = setup(&w, res, pg);
        if (st == WT_ENOMEM) wt_error_set(err, st, "", "out of memory setting up %d x %d modes", spec->n_axial, spec->n_radial);
    }
    if (st == WT_OK) {
        memcpy(res->ring_z1, w.z1, w.nr * sizeof(double));
        memcpy(res->ring_z2, w.z2, w.nr * sizeof(double));
        st = march(&w, res, pg);
    }
    if (st == WT_OK && w.npts) {
        const wt_axisym_geom *g = &spec->geom;
        double ratio = g->r_outer / g->r_inner, dz = g->length / spec->map_nz;
        res->volume_above = 0;
        res->volume_total = M_PI * (g->r_outer * g->r_outer - g->r_inner * g->r_inner) * g->length;
        for (int ir = 0; ir < spec->map_nr; ir++) {
            double re0 = g->r_inner * pow(ratio, (double)ir / spec->map_nr);
            double re1 = g->r_inner * pow(ratio, (double)(ir + 1) / spec->map_nr);
            double vol = M_PI * (re1 * re1 - re0 * re0) * dz, best = -INFINITY;
            for (int iz = 0; iz < spec->map_nz; iz++) {
                double pk = res->map_peak_p[(size_t)iz * spec->map_nr + ir];
                if (pk >= res->map_threshold) res->volume_above += vol;
                if (pk > best) best = pk;
            }
            res->peak_p_vs_r[ir] = best;
        }
    }
    work_free(&w);
    if (st != WT_OK) {
        wt__axisym_result_free(res);
        return st;
    }
    *out = res;
    return WT_OK;
}

double wt__axisym_falloff_exponent(size_t n, const double *r, const double *peak)
{
    if (n < 2) return NAN;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (size_t i = 0; i < n; i++) {
        if (!(r[i] > 0) || !(fabs(peak[i]) > 0)) return NAN;
        double x = log(r[i]), y = log(fabs(peak[i]));
        sx += x; sy += y; sxx += x * x; sxy += x * y;
    }
    double den = n * sxx - sx * sx;
    return den != 0 ? (n * sxy - sx * sy) / den : NAN;
}
