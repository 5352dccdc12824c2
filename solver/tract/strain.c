/* strain.c - strains around the wound tract (seed section 2.3.4, Figures 44-55; see strain.h).
 *
 * Lame's solution for the plane-strain annulus R_0 <= R <= R_out with the wall displacement
 * u(R_0) = u_w prescribed is u = a R + b / R with
 *   infinite medium:     a = 0,                    b = u_w R_0;
 *   fixed outer radius:  a = u_w R_0 / (R_0^2 - R_out^2), b = -a R_out^2;
 *   free outer radius:   sigma_rr(R_out) = 2(lambda + mu) a - 2 mu b / R_out^2 = 0, i.e.
 *                        a = (1 - 2 nu) b / R_out^2, and a R_0 + b / R_0 = u_w.
 * The deformation gradient in (r, theta, z), z along the tract, with the radial displacement
 * varying along z: F = [[1 + u_R, 0, u_z], [0, 1 + u/R, 0], [0, 0, 1]]. C = F^T F decouples
 * into theta (stretch 1 + u/R) and the (R, Z) block, whose 2x2 symmetric eigenproblem is solved
 * in closed form; each eigenpair is matched to the axis its eigenvector is nearest to
 * (principal radial or axial), as the seed's Figures 47-49 label them.
 *
 * Time: each station's wall history is sampled on the tract's tau grid (time since the centre
 * of mass passed the station) plus the instant of the largest temporary cavity; the axial
 * gradient at one instant uses the neighbouring stations' walls at the same absolute time
 * (clamped to their own histories: before the body reaches a station its wall is taken at the
 * swept radius).
 */
#include "strain.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cavity.h"
#include "target.h"

const char *const wt__strain_outer_names[] = {"infinite", "fixed", "free", NULL};

void wt__strain_spec_free(wt_strain_spec *s)
{
    if (!s) return;
    free(s->points);
    free(s);
}

wt_status wt__strain_check_points(const wt_strain_spec *s, const wt_target *tg, wt_error *err)
{
    for (size_t i = 0; s && i < s->n_points; i++) {
        wt_vec3 x = wt_v3(s->points[i][0], s->points[i][1], s->points[i][2]);
        if (wt__target_material_index_at(tg, x) < 0) {
            char path[64];
            snprintf(path, sizeof path, "/cavity/strain/points/%zu", i);
            return wt_error_set(err, WT_ERANGE, path, "the point (%g, %g, %g) m is outside the target", x.x, x.y, x.z);
        }
    }
    return WT_OK;
}

void wt__strain_displacement_coeffs(wt_strain_outer outer, double R0, double R_out, double nu, double r_wall,
                                   double *a, double *b)
{
    double uw = r_wall - R0;
    switch (outer) {
    case WT_STRAIN_FIXED:
        *a = uw * R0 / (R0 * R0 - R_out * R_out);
        *b = -*a * R_out * R_out;
        return;
    case WT_STRAIN_FREE: {
        double k = (1.0 - 2.0 * nu) / (R_out * R_out);
        *b = uw / (k * R0 + 1.0 / R0);
        *a = k * *b;
        return;
    }
    default:
        *a = 0;
        *b = uw * R0;
        return;
    }
}

void wt__strain_at(double a, double b, double R, double dudz, wt_strain_state *o)
{
    double Frr = 1.0 + a - b / (R * R), Ftt = 1.0 + a + b / (R * R), Frz = dudz;
    /* C block in (R, Z): [[Frr^2, Frr Frz], [Frr Frz, 1 + Frz^2]] */
    double p = Frr * Frr, q = Frr * Frz, r = 1.0 + Frz * Frz;
    o->radial = fabs(Frr) - 1.0;
    o->circumferential = Ftt - 1.0;
    o->axial = sqrt(r) - 1.0;
    double m = 0.5 * (p + r), d = sqrt(0.25 * (p - r) * (p - r) + q * q);
    double l1 = m + d, l2 = m - d;
    /* eigenvector of l1: (q, l1 - p) or (l1 - r, q); nearer the R axis when |x| >= |z| */
    double ex, ez;
    if (fabs(l1 - p) + fabs(q) > fabs(l1 - r) + fabs(q)) {
        ex = q;
        ez = l1 - p;
    } else {
        ex = l1 - r;
        ez = q;
    }
    if (q == 0) {
        ex = p >= r ? 1.0 : 0.0;
        ez = p >= r ? 0.0 : 1.0;
    }
    double s1 = sqrt(fmax(l1, 0.0)) - 1.0, s2 = sqrt(fmax(l2, 0.0)) - 1.0;
    if (fabs(ex) >= fabs(ez)) {
        o->p_radial = s1;
        o->p_axial = s2;
    } else {
        o->p_radial = s2;
        o->p_axial = s1;
    }
    o->p_circumferential = fabs(Ftt) - 1.0;
    o->p_max = fmax(s1, o->p_circumferential);
    if (s2 > o->p_max) o->p_max = s2;
}

/* ---- the stage ------------------------------------------------------------------------------- */

typedef struct ctx {
    const wt_strain_spec *spec;
    const wt_tract *t;
    double tau_max;
} ctx;

static double hist_at(const wt_tract *t, const wt_tract_station *S, double tau)
{
    if (t->n_hist < 2) return S->hist ? S->hist[0] : S->r_initial;
    if (tau <= 0) return S->hist[0];
    if (tau >= t->tau[t->n_hist - 1]) return S->hist[t->n_hist - 1];
    size_t lo = 0, hi = t->n_hist - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (t->tau[mid] <= tau) lo = mid;
        else hi = mid;
    }
    double f = (tau - t->tau[lo]) / (t->tau[hi] - t->tau[lo]);
    return S->hist[lo] + f * (S->hist[hi] - S->hist[lo]);
}

static void coeffs_of(const ctx *c, const wt_tract_station *S, double r_wall, double *a, double *b)
{
    wt__strain_displacement_coeffs(c->spec->outer, S->R_ref, c->spec->outer_factor * S->R_ref, S->nu, r_wall, a, b);
}

/* Radial displacement at reference radius R of station m at absolute time tabs. */
static double u_of(const ctx *c, size_t m, double R, double tabs)
{
    const wt_tract_station *S = &c->t->st[m];
    double a, b;
    coeffs_of(c, S, hist_at(c->t, S, tabs - S->t_pass), &a, &b);
    return a * R + b / R;
}

/* Axial gradient of u at reference radius R at absolute time tabs, station k. */
static double dudz_of(const ctx *c, size_t k, double R, double tabs)
{
    const wt_tract *t = c->t;
    size_t lo = k, hi = k;
    if (k > 0 && t->st[k - 1].lattice) lo = k - 1;
    if (k + 1 < t->n && t->st[k + 1].lattice) hi = k + 1;
    if (lo == hi) return 0.0;
    return (u_of(c, hi, R, tabs) - u_of(c, lo, R, tabs)) / (t->st[hi].s - t->st[lo].s);
}

/* Final state and largest principal strain over all time at reference radius R of station k. */
static void station_strains(const ctx *c, size_t k, double R, wt_strain_state *fin, double *pmax_t)
{
    const wt_tract *t = c->t;
    const wt_tract_station *S = &t->st[k];
    double best = -INFINITY;
    for (size_t j = 0; j <= t->n_hist; j++) {
        double tau = j < t->n_hist ? t->tau[j] : S->t_tmax;
        double rw = j < t->n_hist ? S->hist[j] : S->r_tmax;
        double a, b;
        coeffs_of(c, S, rw, &a, &b);
        wt_strain_state st;
        wt__strain_at(a, b, R, dudz_of(c, k, R, S->t_pass + tau), &st);
        if (st.p_max > best) best = st.p_max;
        if (j + 1 == t->n_hist) *fin = st;
    }
    *pmax_t = best;
}

double wt__strain_damage_radius(const wt_tract *t, size_t k, double eps_d, wt_strain_outer outer, double outer_factor)
{
    const wt_tract_station *S = &t->st[k];
    if (!S->lattice) return NAN;
    wt_strain_spec sp;
    memset(&sp, 0, sizeof sp);
    sp.outer = outer;
    sp.outer_factor = outer_factor;
    ctx c = {&sp, t, 0};
    wt_strain_state fin;
    double pm;
    station_strains(&c, k, S->R_ref, &fin, &pm);
    if (!(pm >= eps_d)) return S->r_perm;
    double lo = S->R_ref, hi = 2 * S->R_ref, cap = (outer == WT_STRAIN_INFINITE ? 1000.0 : outer_factor) * S->R_ref;
    for (;;) {
        station_strains(&c, k, hi, &fin, &pm);
        if (pm < eps_d || hi >= cap) break;
        lo = hi;
        hi = fmin(2 * hi, cap);
    }
    for (int it = 0; it < 60; it++) {
        double mid = 0.5 * (lo + hi);
        station_strains(&c, k, mid, &fin, &pm);
        if (pm >= eps_d) lo = mid;
        else hi = mid;
    }
    double a, b;
    coeffs_of(&c, S, S->hist[t->n_hist - 1], &a, &b);
    return lo + a * lo + b / lo;
}

/* Nearest point of the centreline to x: station segment k (x between stations k and k+1),
 * fraction f; returns the squared distance. beyond: the projection falls off either end. */
static double nearest_on_tract(const wt_tract *t, wt_vec3 x, size_t *k_out, double *f_out, int *beyond)
{
    double best = INFINITY;
    *beyond = 0;
    for (size_t k = 0; k + 1 < t->n; k++) {
        wt_vec3 a = t->st[k].c, d = wt_v3_sub(t->st[k + 1].c, a);
        double L2 = wt_v3_dot(d, d);
        double f = L2 > 0 ? wt_v3_dot(wt_v3_sub(x, a), d) / L2 : 0;
        int off = (k == 0 && f < 0) || (k + 2 == t->n && f > 1);
        double fc = f < 0 ? 0 : f > 1 ? 1 : f;
        wt_vec3 y = wt_v3_axpy(fc, d, a);
        double dd = wt_v3_dot(wt_v3_sub(x, y), wt_v3_sub(x, y));
        if (dd < best) {
            best = dd;
            *k_out = k;
            *f_out = fc;
            *beyond = off;
        }
    }
    return best;
}

void wt__strain_out_free(wt_strain_out *o)
{
    if (!o) return;
    free(o->s);
    free(o->wall.final); /* each profile is one block */
    for (size_t i = 0; o->at_offset && i < o->n_offsets; i++) free(o->at_offset[i].final);
    free(o->at_offset);
    free(o->offsets);
    free(o->points);
    free(o);
}

/* Allocates a profile of n stations as one block; 0 on failure. */
static int profile_alloc(wt_strain_profile *p, size_t n)
{
    size_t bytes = n * (sizeof *p->final + sizeof *p->max_over_time + sizeof *p->valid);
    p->final = malloc(bytes ? bytes : 1);
    if (!p->final) return 0;
    p->max_over_time = (double *)(p->final + n);
    p->valid = (unsigned char *)(p->max_over_time + n);
    return 1;
}

/* The profile at reference radius R_ref + offset of every station. */
static void profile_fill(const ctx *c, double offset, wt_strain_profile *p)
{
    static const wt_strain_state nil = {0};
    for (size_t k = 0; k < c->t->n; k++) {
        const wt_tract_station *S = &c->t->st[k];
        p->final[k] = nil;
        p->max_over_time[k] = NAN;
        p->valid[k] = (unsigned char)(S->lattice != 0);
        if (S->lattice) station_strains(c, k, S->R_ref + offset, &p->final[k], &p->max_over_time[k]);
    }
}

/* The strain query at the point x: its nearest station and the material radius there. */
static void point_query(const ctx *c, const double x_in[3], wt_strain_point *po)
{
    static const wt_strain_state nil = {0};
    const wt_tract *t = c->t;
    wt_vec3 x = wt_v3(x_in[0], x_in[1], x_in[2]);
    if (t->n < 2) { /* no tract (no penetration): the point is beyond it, nothing is defined */
        *po = (wt_strain_point){.s = NAN, .station = WT_STRAIN_NO_STATION, .distance = NAN, .beyond_tract = 1,
                                .reference_radius = NAN, .offset = NAN, .final = nil, .max_over_time = NAN};
        for (int d = 0; d < 3; d++) po->position[d] = x_in[d];
        return;
    }
    size_t k = 0;
    double f = 0;
    int beyond = 0;
    nearest_on_tract(t, x, &k, &f, &beyond);
    size_t kn = f < 0.5 ? k : k + 1; /* nearest station */
    const wt_tract_station *S = &t->st[kn];
    wt_vec3 cpt = wt_v3_add(t->st[k].c, wt_v3_scale(wt_v3_sub(t->st[k + 1].c, t->st[k].c), f));
    wt_vec3 w = wt_v3_sub(x, cpt);
    w = wt_v3_sub(w, wt_v3_scale(S->T, wt_v3_dot(w, S->T)));
    double rho = wt_v3_norm(w);
    for (int d = 0; d < 3; d++) po->position[d] = x_in[d];
    po->s = t->st[k].s + f * (t->st[k + 1].s - t->st[k].s);
    po->station = kn;
    po->distance = rho;
    po->inside_cavity = rho < S->r_perm;
    po->beyond_tract = beyond;
    po->valid = S->lattice && !po->inside_cavity && !beyond;
    double R = NAN;
    if (po->valid) { /* reference radius of the material now at distance rho */
        double a, b;
        coeffs_of(c, S, S->hist[t->n_hist - 1], &a, &b);
        double disc = rho * rho - 4.0 * (1.0 + a) * b;
        R = disc >= 0 ? (rho + sqrt(disc)) / (2.0 * (1.0 + a)) : NAN;
        if (!(R >= S->R_ref)) R = S->R_ref;
    }
    po->reference_radius = R;
    po->offset = po->valid ? R - S->R_ref : NAN;
    po->final = nil;
    po->max_over_time = NAN;
    if (po->valid) station_strains(c, kn, R, &po->final, &po->max_over_time);
}

wt_status wt__strain_run(const wt_strain_spec *spec, const wt_tract *t, wt_strain_out **out, wt_progress *pg)
{
    *out = NULL;
    ctx c = {spec, t, t->n_hist ? t->tau[t->n_hist - 1] : 0};
    wt_strain_out *o = calloc(1, sizeof *o);
    int ok = o != NULL;
    if (ok) {
        o->outer = spec->outer;
        o->n = t->n;
        o->n_offsets = spec->n_offsets;
        o->n_points = spec->n_points;
        o->s = malloc((t->n ? t->n : 1) * sizeof *o->s);
        o->offsets = malloc((spec->n_offsets ? spec->n_offsets : 1) * sizeof *o->offsets);
        o->at_offset = calloc(spec->n_offsets ? spec->n_offsets : 1, sizeof *o->at_offset);
        o->points = malloc((spec->n_points ? spec->n_points : 1) * sizeof *o->points);
        ok = o->s && o->offsets && o->at_offset && o->points && profile_alloc(&o->wall, t->n);
        for (size_t i = 0; ok && i < spec->n_offsets; i++) ok = profile_alloc(&o->at_offset[i], t->n);
    }
    if (!ok) {
        wt__strain_out_free(o);
        return wt_error_set(wt_progress_error(pg), WT_ENOMEM, "", "out of memory");
    }
    for (size_t k = 0; k < t->n; k++) o->s[k] = t->st[k].s;
    profile_fill(&c, 0.0, &o->wall);
    wt_progress_report(pg, 0.3, "strain");
    for (size_t i = 0; i < spec->n_offsets; i++) {
        o->offsets[i] = spec->offsets[i];
        profile_fill(&c, spec->offsets[i], &o->at_offset[i]);
        if (wt_progress_check(pg) != WT_OK) {
            wt__strain_out_free(o);
            return pg->err.status;
        }
    }
    wt_progress_report(pg, 0.7, "strain");
    for (size_t i = 0; i < spec->n_points; i++) point_query(&c, spec->points[i], &o->points[i]);
    wt_progress_report(pg, 1.0, "strain");
    *out = o;
    return WT_OK;
}
