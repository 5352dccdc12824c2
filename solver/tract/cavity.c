/* cavity.c - the wound tract (see cavity.h): swept initial cavity, lateral wall velocity, and
 * the temporary and permanent cavities of the spring lattice.
 *
 * Initial cavity (seed section 2.2.4, Figures 31-32). The seed traces the key points of the
 * body in the plane of motion, y_upper = max(y_A..y_D), y_lower = min(y_A..y_D). In 3-D the
 * same construction is made in the plane normal to the path at each station: every point of
 * the body (surface quadrature points, or the key points for the seed's 2-D traces) is followed
 * from one trajectory sample to the next as it moves rigidly with the body; where it crosses a
 * station plane its position in that plane is recorded, and the swept cross-section is the
 * envelope of those crossings (largest radius in each angular bin). The initial cavity radius
 * r_0 handed to the lattice is the radius of the circle of the same area; upper and lower are
 * the extents along +N and -N, the seed's traces.
 *
 * Lateral wall velocity (section 2.3.1, Figure 42). The target point in contact with the
 * rigid body moves along the surface normal n with the normal speed v_n = v . n; its velocity
 * normal to the path is v_n sin(theta), theta the angle between n and the path (v_0 cos theta
 * sin theta for a wedge of half-angle theta, v_0/2 for the 45-degree cut cylinder). The
 * geometric estimate at a station is the mean of v_n sin(theta) over the leading surface
 * elements that cross it, weighted by the volume they sweep (area times n . v/|v|); for a
 * sphere it is pi/8 v. The seed's alternative, from high-speed video of 10% gelatin, is a
 * fraction (10%) of the cutting speed; it is the default for spheres.
 *
 * Lattice (section 2.3.1, Figures 40, 41, 43): solver/tract/lattice.c, run at every station in a
 * solid material with its E, nu, density and failure strain, the initial wall radius r_0 and
 * the lateral velocity; the lattice's outer radius at outer_factor r_0. Stations in a fluid (no shear
 * strength) have no lattice: their permanent radius is zero (the fluid fills the cavity) and
 * the temporary one the swept radius.
 */
#include "cavity.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lattice.h"
#include "strain.h"

/* ---- the case section's types ------------------------------------------------------------- */

const char *const wt__lateral_method_names[] = {"auto", "geometric", "fraction", NULL};
const char *const wt__envelope_mode_names[] = {"surface", "key_points", NULL};

void wt__cavity_spec_free(wt_cavity_spec *s)
{
    if (!s) return;
    wt__strain_spec_free(s->strain);
    free(s);
}

void wt__tract_free(wt_tract *t)
{
    if (!t) return;
    for (size_t k = 0; k < t->n; k++) {
        free(t->st[k].section);
        free(t->st[k].hist);
    }
    free(t->st);
    free(t->tau);
    free(t);
}

/* ---- the centreline ------------------------------------------------------------------------- */

typedef struct polyline {
    size_t n;
    wt_vec3 *p;
    double *s;  /* cumulative arc length */
    double *t;  /* time of each vertex */
} polyline;

static void poly_free(polyline *pl)
{
    free(pl->p);
    free(pl->s);
    free(pl->t);
}

static int poly_push(polyline *pl, size_t cap, wt_vec3 x, double t)
{
    if (pl->n >= cap) return 0;
    if (pl->n > 0) {
        double d = wt_v3_norm(wt_v3_sub(x, pl->p[pl->n - 1]));
        if (d <= 0) return 1; /* skip repeated points (the body at rest) */
        pl->s[pl->n] = pl->s[pl->n - 1] + d;
    } else {
        pl->s[0] = 0;
    }
    pl->p[pl->n] = x;
    pl->t[pl->n] = t;
    pl->n++;
    return 1;
}

/* Position, segment direction and time at arc length s along the polyline. */
static void poly_at(const polyline *pl, double s, wt_vec3 *x, wt_vec3 *dir, double *t)
{
    size_t lo = 0, hi = pl->n - 1;
    if (s <= 0) hi = 1;
    else if (s >= pl->s[pl->n - 1]) lo = pl->n - 2;
    else {
        while (hi - lo > 1) {
            size_t mid = (lo + hi) / 2;
            if (pl->s[mid] <= s) lo = mid;
            else hi = mid;
        }
    }
    if (hi != lo + 1) hi = lo + 1;
    double L = pl->s[hi] - pl->s[lo];
    double f = L > 0 ? (s - pl->s[lo]) / L : 0;
    *x = wt_v3_add(pl->p[lo], wt_v3_scale(wt_v3_sub(pl->p[hi], pl->p[lo]), f));
    *dir = wt_v3_unit(wt_v3_sub(pl->p[hi], pl->p[lo]));
    if (t) *t = pl->t[lo] + f * (pl->t[hi] - pl->t[lo]);
}

/* The path of the centre of mass inside the target: from its crossing of the entry plane (the
 * plane through the entry point normal to the line of flight) to the last sample (or to the exit
 * surface), extended beyond a stopped body by the reach of its foremost point. */
static wt_status centreline(const wt_traj *tr, const wt_target *tg, double reach_of_last, polyline *pl,
                            wt_vec3 *entry, wt_vec3 *exitp, int *perforated, wt_error *err)
{
    size_t cap = tr->n + 3;
    pl->n = 0;
    pl->p = malloc(cap * sizeof *pl->p);
    pl->s = malloc(cap * sizeof *pl->s);
    pl->t = malloc(cap * sizeof *pl->t);
    if (!pl->p || !pl->s || !pl->t) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    wt_vec3 d = tr->direction, e = tr->entry_point;
    size_t j0 = tr->n;
    for (size_t j = 0; j < tr->n; j++)
        if (wt_v3_dot(wt_v3_sub(tr->s[j].x, e), d) >= 0) {
            j0 = j;
            break;
        }
    if (j0 == tr->n) return wt_error_set(err, WT_EINVAL, "", "the centre of mass never reaches the entry surface");
    if (j0 > 0) {
        const wt_traj_sample *a = &tr->s[j0 - 1], *b = &tr->s[j0];
        double da = wt_v3_dot(wt_v3_sub(a->x, e), d), db = wt_v3_dot(wt_v3_sub(b->x, e), d);
        double f = da < db ? -da / (db - da) : 0;
        poly_push(pl, cap, wt_v3_add(a->x, wt_v3_scale(wt_v3_sub(b->x, a->x), f)), a->t + f * (b->t - a->t));
    }
    *perforated = tr->outcome == WT_OUTCOME_PERFORATED;
    int inside_seen = 0, clipped = 0;
    for (size_t j = j0; j < tr->n; j++) {
        const wt_traj_sample *b = &tr->s[j];
        int in = wt__target_material_index_at(tg, b->x) >= 0;
        if (in) inside_seen = 1;
        if (!in && inside_seen && pl->n > 0) { /* left the target: clip at the surface */
            wt_vec3 a = pl->p[pl->n - 1];
            double ta = pl->t[pl->n - 1];
            double lo = 0, hi = 1;
            for (int it = 0; it < 60; it++) {
                double mid = 0.5 * (lo + hi);
                if (wt__target_material_index_at(tg, wt_v3_add(a, wt_v3_scale(wt_v3_sub(b->x, a), mid))) >= 0) lo = mid;
                else hi = mid;
            }
            poly_push(pl, cap, wt_v3_add(a, wt_v3_scale(wt_v3_sub(b->x, a), lo)), ta + lo * (b->t - ta));
            clipped = 1;
            break;
        }
        poly_push(pl, cap, b->x, b->t);
    }
    if (!clipped && *perforated && pl->n >= 2) { /* the record ends inside, the body on its way out */
        wt_vec3 last = pl->p[pl->n - 1], dir = wt_v3_unit(wt_v3_sub(last, pl->p[pl->n - 2]));
        double s_out = wt__target_next_interface(tg, last, dir);
        if (isfinite(s_out)) {
            poly_push(pl, cap, wt_v3_axpy(s_out, dir, last), pl->t[pl->n - 1]);
            clipped = 1;
        }
    }
    if (!clipped && reach_of_last > 0 && pl->n >= 2) {
        wt_vec3 dir = wt_v3_unit(wt_v3_sub(pl->p[pl->n - 1], pl->p[pl->n - 2]));
        poly_push(pl, cap, wt_v3_axpy(reach_of_last, dir, pl->p[pl->n - 1]), pl->t[pl->n - 1]);
    }
    if (pl->n < 2) return wt_error_set(err, WT_EINVAL, "", "the trajectory has no extent inside the target");
    *entry = pl->p[0];
    *exitp = pl->p[pl->n - 1];
    if (!clipped) *perforated = 0;
    return WT_OK;
}

/* ---- the swept envelope ---------------------------------------------------------------------- */

typedef struct sweep_acc {
    double w_lat, wv_lat; /* frontal-flux weight and weighted v_n sin theta */
    double t_last;        /* last crossing time */
} sweep_acc;

/* Rotation at fraction f between two samples (linear blend re-orthonormalised by Gram-Schmidt:
 * adequate for the small rotation between consecutive samples). */
static void rot_blend(const double a[3][3], const double b[3][3], double f, double r[3][3])
{
    wt_vec3 c[3];
    for (int j = 0; j < 3; j++)
        c[j] = wt_v3((1 - f) * a[0][j] + f * b[0][j], (1 - f) * a[1][j] + f * b[1][j], (1 - f) * a[2][j] + f * b[2][j]);
    c[0] = wt_v3_unit(c[0]);
    c[1] = wt_v3_unit(wt_v3_sub(c[1], wt_v3_scale(c[0], wt_v3_dot(c[0], c[1]))));
    c[2] = wt_v3_cross(c[0], c[1]);
    for (int j = 0; j < 3; j++) {
        r[0][j] = c[j].x;
        r[1][j] = c[j].y;
        r[2][j] = c[j].z;
    }
}

/* A station plane that some body point may cross in one trajectory interval (a, b): the signed
 * distances of the centre of mass from it at both ends, and the plane's normal in the body frame
 * at both ends (rot^T T), so that a point's distance is one dot product. */
typedef struct plane_pass {
    long k;
    double dca, dcb;
    wt_vec3 ua, ub;
} plane_pass;

static wt_vec3 rot_transpose_apply(const double r[3][3], wt_vec3 v)
{
    return wt_v3(r[0][0] * v.x + r[1][0] * v.y + r[2][0] * v.z, r[0][1] * v.x + r[1][1] * v.y + r[2][1] * v.z,
                 r[0][2] * v.x + r[1][2] * v.y + r[2][2] * v.z);
}

/* The station window of a point whose arc coordinates (from station S0's plane) at the
 * interval's ends are sga, sgb: stations k0..k1. */
static void point_window(const wt_tract *T, double sga, double sgb, double ds, long *k0, long *k1)
{
    double smin = fmin(sga, sgb) - ds, smax = fmax(sga, sgb) + ds;
    *k0 = (long)ceil(smin / ds);
    *k1 = (long)floor(smax / ds);
    if (*k0 < 0) *k0 = 0;
    if (*k1 >= (long)T->n) *k1 = (long)T->n - 1;
}

/* The planes of interval (a, b) that a point within rho of the centre of mass can cross, among
 * the stations any point's window can reach: their count, the planes in pp (ascending k), and
 * in *ref the arc coordinate of the centre of mass from station kc's plane at both ends with
 * that plane's normal in the body frame (the points' windows). A plane farther than rho from the
 * centre of mass at both ends, on the same side, is crossed by no point. */
static size_t interval_planes(const wt_tract *T, const wt_traj_sample *a, const wt_traj_sample *b, long kc, double rho,
                              double ds, plane_pass *ref, plane_pass *pp)
{
    const wt_tract_station *S0 = &T->st[kc];
    *ref = (plane_pass){kc, S0->s + wt_v3_dot(wt_v3_sub(a->x, S0->c), S0->T),
                        S0->s + wt_v3_dot(wt_v3_sub(b->x, S0->c), S0->T), rot_transpose_apply(a->rot, S0->T),
                        rot_transpose_apply(b->rot, S0->T)};
    long k0, k1;
    point_window(T, fmin(ref->dca, ref->dcb) - rho, fmax(ref->dca, ref->dcb) + rho, ds, &k0, &k1);
    double lim = rho * (1 + 1e-9) + 1e-12 * ds;
    size_t n = 0;
    for (long k = k0; k <= k1; k++) {
        const wt_tract_station *S = &T->st[k];
        double dca = wt_v3_dot(wt_v3_sub(a->x, S->c), S->T), dcb = wt_v3_dot(wt_v3_sub(b->x, S->c), S->T);
        if ((dca > lim && dcb > lim) || (dca < -lim && dcb < -lim)) continue;
        pp[n++] = (plane_pass){k, dca, dcb, rot_transpose_apply(a->rot, S->T), rot_transpose_apply(b->rot, S->T)};
    }
    return n;
}

/* One crossing of station S's plane by body point qa (offset from the centre of mass, body frame)
 * at fraction f of interval (a, b): the section, the passage time and the lateral velocity. */
static void record_crossing(const wt_traj_sample *a, const wt_traj_sample *b, wt_vec3 qa, const wt_vec3 *nrm,
                            const double *area, size_t nb, wt_tract_station *S, sweep_acc *acc, double f,
                            int record_section)
{
    double dt = b->t - a->t;
    wt_vec3 pa = wt_v3_add(a->x, wt_m3_apply(a->rot, qa));
    wt_vec3 pb = wt_v3_add(b->x, wt_m3_apply(b->rot, qa));
    wt_vec3 ps = wt_v3_add(pa, wt_v3_scale(wt_v3_sub(pb, pa), f));
    wt_vec3 w = wt_v3_sub(ps, S->c);
    w = wt_v3_sub(w, wt_v3_scale(S->T, wt_v3_dot(w, S->T)));
    double rho = wt_v3_norm(w), wn = wt_v3_dot(w, S->N), wb = wt_v3_dot(w, S->B);
    if (record_section) {
        double phi = atan2(wb, wn);
        long bin = (long)floor((phi + M_PI) / (2 * M_PI) * (double)nb);
        if (bin < 0) bin = 0;
        if (bin >= (long)nb) bin = (long)nb - 1;
        if (rho > S->section[bin]) S->section[bin] = rho;
        if (wn > S->upper) S->upper = wn;
        if (-wn > -S->lower) S->lower = wn;
    }
    double tc = a->t + f * dt;
    if (tc > acc->t_last) acc->t_last = tc;
    if (nrm && area) {
        double rr[3][3];
        rot_blend(a->rot, b->rot, f, rr);
        wt_vec3 n = wt_m3_apply(rr, *nrm);
        wt_vec3 vp = wt_v3_scale(wt_v3_sub(pb, pa), 1.0 / dt);
        double sp = wt_v3_norm(vp), vn = wt_v3_dot(vp, n);
        if (sp > 0 && vn > 0) {
            double nt = wt_v3_dot(n, S->T);
            double sin_t = sqrt(fmax(0.0, 1.0 - nt * nt));
            double wgt = *area * vn / sp;
            acc->w_lat += wgt;
            acc->wv_lat += wgt * vn * sin_t;
        }
    }
}

/* Records the crossings of body points (q: body frame, n: outward normals or NULL, area) of the
 * station planes. geometric: also accumulate the lateral velocity estimate. A point's crossings
 * in a trajectory interval are looked for on the stations of its window (its arc coordinate from
 * the station nearest the centre of mass, +- one spacing); per interval only the planes some point
 * within the body's radius can reach are tried, each by one dot product per point end. Polls pg's
 * cancel flag every 16 trajectory intervals: WT_ECANCELED, else WT_OK. */
static wt_status sweep(const wt_traj *tr, const double *sigma, const wt_vec3 *com_body, const wt_vec3 *q,
                       const wt_vec3 *nrm, const double *area, size_t nq, wt_tract *T, sweep_acc *acc, double ds,
                       int record_section, wt_progress *pg)
{
    double rho = 0;
    for (size_t i = 0; i < nq; i++) rho = fmax(rho, wt_v3_norm(wt_v3_sub(q[i], *com_body)));
    plane_pass *pp = malloc((T->n + 1) * sizeof *pp), ref;
    if (!pp) return wt_error_set(wt_progress_error(pg), WT_ENOMEM, "", "out of memory");
    for (size_t j = 0; j + 1 < tr->n; j++) {
        if ((j & 15) == 0 && wt_progress_check(pg) != WT_OK) {
            free(pp);
            return WT_ECANCELED;
        }
        const wt_traj_sample *a = &tr->s[j], *b = &tr->s[j + 1];
        if (!(b->t - a->t > 0)) continue;
        long kc = (long)lround(sigma[j] / ds);
        if (kc < 0) kc = 0;
        if (kc >= (long)T->n) kc = (long)T->n - 1;
        size_t np = interval_planes(T, a, b, kc, rho, ds, &ref, pp);
        for (size_t i = 0; i < nq && np; i++) {
            wt_vec3 qa = wt_v3_sub(q[i], *com_body);
            long k0 = -1, k1 = -1;
            for (size_t m = 0; m < np; m++) {
                double da = pp[m].dca + wt_v3_dot(qa, pp[m].ua), db = pp[m].dcb + wt_v3_dot(qa, pp[m].ub);
                if (!((da < 0 && db >= 0) || (da >= 0 && db < 0))) continue;
                if (k0 < 0)
                    point_window(T, ref.dca + wt_v3_dot(qa, ref.ua), ref.dcb + wt_v3_dot(qa, ref.ub), ds, &k0, &k1);
                if (pp[m].k < k0 || pp[m].k > k1) continue;
                record_crossing(a, b, qa, nrm ? &nrm[i] : NULL, area ? &area[i] : NULL, T->bins, &T->st[pp[m].k],
                                &acc[pp[m].k], da / (da - db), record_section);
            }
        }
    }
    free(pp);
    return WT_OK;
}

/* Time at which the centre of mass crosses the plane of station S, and its speed then; NAN
 * when it never does. */
static void com_crossing(const wt_traj *tr, const wt_tract_station *S, double *t, double *v)
{
    *t = *v = NAN;
    for (size_t j = 0; j + 1 < tr->n; j++) {
        double da = wt_v3_dot(wt_v3_sub(tr->s[j].x, S->c), S->T), db = wt_v3_dot(wt_v3_sub(tr->s[j + 1].x, S->c), S->T);
        if (da < 0 && db >= 0) {
            double f = da / (da - db);
            *t = tr->s[j].t + f * (tr->s[j + 1].t - tr->s[j].t);
            *v = wt_v3_norm(wt_v3_add(tr->s[j].v, wt_v3_scale(wt_v3_sub(tr->s[j + 1].v, tr->s[j].v), f)));
            return;
        }
    }
}

static double speed_at(const wt_traj *tr, double t)
{
    if (t <= tr->s[0].t) return wt_v3_norm(tr->s[0].v);
    for (size_t j = 0; j + 1 < tr->n; j++)
        if (t <= tr->s[j + 1].t) {
            double f = (t - tr->s[j].t) / (tr->s[j + 1].t - tr->s[j].t);
            return wt_v3_norm(wt_v3_add(tr->s[j].v, wt_v3_scale(wt_v3_sub(tr->s[j + 1].v, tr->s[j].v), f)));
        }
    return wt_v3_norm(tr->s[tr->n - 1].v);
}

/* ---- the stage ------------------------------------------------------------------------------ */

/* The points of the body the sweep follows: the surface elements of a copy of the body with the
 * requested quadrature (q[0..ne), with their normals and areas), then its key points
 * (q[ne..ne+nk)). */
typedef struct body_points {
    wt_body *body;
    wt_vec3 *q, *nrm;
    double *area;
    size_t ne, nk;
    wt_vec3 com;
} body_points;

static void body_points_free(body_points *bp)
{
    free(bp->q);
    free(bp->nrm);
    free(bp->area);
    wt__body_free(bp->body);
}

static wt_status body_points_make(const wt_body_spec *bs, long surface_points, body_points *bp, wt_error *err)
{
    wt_body_spec bsp = *bs;
    bsp.surface_elements = surface_points;
    wt_status s = wt__body_create(&bsp, &bp->body, err);
    if (s != WT_OK) return s;
    const wt_surface_element *els;
    size_t ne = wt__body_elements(bp->body, &els);
    const wt_vec3 *keys;
    size_t nk = wt__body_key_points(bp->body, &keys);
    bp->q = malloc((ne + nk + 1) * sizeof *bp->q);
    bp->nrm = malloc((ne + 1) * sizeof *bp->nrm);
    bp->area = malloc((ne + 1) * sizeof *bp->area);
    if (!bp->q || !bp->nrm || !bp->area) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    for (size_t i = 0; i < ne; i++) {
        bp->q[i] = els[i].p;
        bp->nrm[i] = els[i].n;
        bp->area[i] = els[i].area;
    }
    for (size_t i = 0; i < nk; i++) bp->q[ne + i] = keys[i];
    bp->ne = ne;
    bp->nk = nk;
    bp->com = wt__body_center_of_mass(bp->body);
    return WT_OK;
}

/* Reach of the body ahead of its centre of mass at the last sample (0 when it perforated). */
static double body_reach(const wt_traj *tr, const body_points *bp)
{
    double reach = 0;
    if (tr->outcome == WT_OUTCOME_PERFORATED) return 0;
    const wt_traj_sample *L = &tr->s[tr->n - 1], *P = &tr->s[tr->n - 2];
    wt_vec3 dir = wt_v3_unit(wt_v3_sub(L->x, P->x));
    if (!(wt_v3_norm(dir) > 0)) dir = tr->direction;
    for (size_t i = 0; i < bp->ne + bp->nk; i++) {
        double r = wt_v3_dot(wt_m3_apply(L->rot, wt_v3_sub(bp->q[i], bp->com)), dir);
        if (r > reach) reach = r;
    }
    return reach;
}

/* Stations at equal arc length ds along the centreline, their frames (parallel transport of N
 * from the target's y axis) and materials; the envelope accumulators reset. */
static wt_status stations_frames(wt_tract *T, const polyline *pl, const wt_target *tg, double ds, sweep_acc *acc)
{
    size_t n = T->n, nb = T->bins;
    for (size_t k = 0; k < n; k++) {
        wt_tract_station *S = &T->st[k];
        S->s = k * ds;
        wt_vec3 dir, x1, x2, d1, d2;
        poly_at(pl, S->s, &S->c, &dir, NULL);
        poly_at(pl, fmax(0.0, S->s - 0.5 * ds), &x1, &d1, NULL);
        poly_at(pl, fmin(T->length, S->s + 0.5 * ds), &x2, &d2, NULL);
        wt_vec3 tg_ = wt_v3_unit(wt_v3_sub(x2, x1));
        S->T = wt_v3_norm(tg_) > 0 ? tg_ : dir;
        wt_vec3 ref = k == 0 ? wt_v3(0, 1, 0) : T->st[k - 1].N;
        wt_vec3 Nn = wt_v3_sub(ref, wt_v3_scale(S->T, wt_v3_dot(ref, S->T)));
        if (wt_v3_norm(Nn) < 1e-6) {
            ref = wt_v3(0, 0, 1);
            Nn = wt_v3_sub(ref, wt_v3_scale(S->T, wt_v3_dot(ref, S->T)));
        }
        S->N = wt_v3_unit(Nn);
        S->B = wt_v3_cross(S->T, S->N);
        S->section = calloc(nb, sizeof *S->section);
        if (!S->section) return WT_ENOMEM;
        S->upper = -INFINITY;
        S->lower = INFINITY;
        acc[k].t_last = -INFINITY;
        wt_vec3 probe = wt_v3_axpy(k + 1 < n ? 1e-9 * ds : -1e-9 * ds, S->T, S->c);
        S->material = wt__target_material_index_at(tg, probe);
    }
    return WT_OK;
}

/* Arc coordinate of each trajectory sample along the centreline, by projection on the nearest
 * of the next 64 segments. */
static void arc_coordinates(const wt_traj *tr, const polyline *pl, double *sigma)
{
    size_t seg = 0;
    for (size_t j = 0; j < tr->n; j++) {
        double best = INFINITY, bs_ = 0;
        for (size_t g = seg; g + 1 < pl->n && g < seg + 64; g++) {
            wt_vec3 d = wt_v3_sub(pl->p[g + 1], pl->p[g]);
            double L2 = wt_v3_dot(d, d);
            double f = L2 > 0 ? wt_v3_dot(wt_v3_sub(tr->s[j].x, pl->p[g]), d) / L2 : 0;
            int first = g == 0, last = g + 2 == pl->n;
            if (f < 0 && !first) f = 0;
            if (f > 1 && !last) f = 1;
            wt_vec3 x = wt_v3_axpy(f, d, pl->p[g]);
            double dd = wt_v3_norm(wt_v3_sub(tr->s[j].x, x));
            if (dd < best - 1e-15) {
                best = dd;
                bs_ = pl->s[g] + f * sqrt(L2);
                seg = g;
            }
        }
        sigma[j] = bs_;
    }
}

/* The swept envelope: the crossings of the envelope points (surface or key points), and the
 * lateral velocity from the surface elements. */
static wt_status envelope(const wt_cavity_spec *spec, const wt_traj *tr, const polyline *pl, const body_points *bp,
                          wt_tract *T, sweep_acc *acc, double ds, wt_progress *pg)
{
    double *sigma = malloc(tr->n * sizeof *sigma);
    if (!sigma) return wt_error_set(wt_progress_error(pg), WT_ENOMEM, "", "out of memory");
    arc_coordinates(tr, pl, sigma);
    wt_status s;
    if (spec->envelope == WT_ENVELOPE_SURFACE) {
        s = sweep(tr, sigma, &bp->com, bp->q, bp->nrm, bp->area, bp->ne, T, acc, ds, 1, pg);
    } else {
        s = sweep(tr, sigma, &bp->com, bp->q + bp->ne, NULL, NULL, bp->nk, T, acc, ds, 1, pg);
        if (s == WT_OK) s = sweep(tr, sigma, &bp->com, bp->q, bp->nrm, bp->area, bp->ne, T, acc, ds, 0, pg);
    }
    free(sigma);
    return s;
}

/* Each station's swept radius, passage time, cutting speed and lateral velocity. */
static void station_passages(const wt_cavity_spec *spec, const wt_traj *tr, wt_tract *T, const sweep_acc *acc)
{
    size_t nb = T->bins;
    for (size_t k = 0; k < T->n; k++) {
        wt_tract_station *S = &T->st[k];
        double A = 0;
        for (size_t b = 0; b < nb; b++) A += 0.5 * S->section[b] * S->section[b] * (2 * M_PI / (double)nb);
        if (!isfinite(S->upper)) S->upper = 0;
        if (!isfinite(S->lower)) S->lower = 0;
        S->r_initial = spec->envelope == WT_ENVELOPE_SURFACE ? sqrt(A / M_PI) : 0.5 * (S->upper - S->lower);
        double tp, vp;
        com_crossing(tr, S, &tp, &vp);
        if (!isfinite(tp)) {
            tp = isfinite(acc[k].t_last) ? acc[k].t_last : tr->s[tr->n - 1].t;
            vp = speed_at(tr, tp);
        }
        S->t_pass = tp;
        S->v_cut = vp;
        S->v_lat_geometric = acc[k].w_lat > 0 ? acc[k].wv_lat / acc[k].w_lat : 0.0;
        S->v_lat = T->lateral == WT_LATERAL_FRACTION ? spec->lateral_fraction * vp : S->v_lat_geometric;
    }
}

/* The lattice parameters of station S in material m: the spec's overrides, else the material's. */
static void lattice_params(const wt_cavity_spec *spec, const wt_material *m, const wt_tract_station *S,
                           wt_lattice_params *lp)
{
    wt__lattice_params_default(lp);
    lp->density = isfinite(spec->density) ? spec->density : m->prop[WT_MP_DENSITY];
    lp->modulus = isfinite(spec->modulus) ? spec->modulus : m->prop[WT_MP_E];
    lp->poisson = isfinite(spec->poisson) ? spec->poisson : m->prop[WT_MP_POISSON];
    if (!(lp->poisson >= 0 && lp->poisson < 0.5)) lp->poisson = 0.45;
    lp->failure_strain = isfinite(spec->failure_strain) ? spec->failure_strain : m->prop[WT_MP_FAILURE_STRAIN];
    if (!(lp->failure_strain > 0)) lp->failure_strain = 0.15;
    lp->residual_fraction = spec->residual_fraction;
    double mu = 0.5 * lp->modulus / (1 + lp->poisson), cs = sqrt(mu / lp->density);
    lp->viscosity = isfinite(spec->viscosity) ? spec->viscosity : spec->loss_factor * 2 * mu * S->r_initial / cs;
    lp->r_wall = S->r_initial;
    lp->r_outer = spec->outer_factor * S->r_initial;
    lp->v_wall = S->v_lat;
    lp->masses = (int)spec->masses;
    lp->rtol = spec->rtol;
    lp->decay = spec->decay;
    double W = lp->r_outer - lp->r_wall / (1 + lp->failure_strain);
    lp->t_max = isfinite(spec->max_time) ? spec->max_time : 200.0 * W / cs;
    lp->dt_out = W / cs / 64.0;
    if (lp->dt_out > lp->t_max) lp->dt_out = lp->t_max;
}

/* Runs the lattice at station S (in material m) and records its result; the raw wall history
 * is kept in S->hist as {n, t[0..n), r[0..n)} until resample_histories. *tau_end grows to the
 * station's end time. */
static wt_status station_lattice(const wt_cavity_spec *spec, const wt_material *m, wt_tract *T, wt_tract_station *S,
                                 double *tau_end, wt_progress *pg)
{
    wt_error *err = wt_progress_error(pg);
    wt_lattice_params lp;
    lattice_params(spec, m, S, &lp);
    wt_lattice_result lr;
    wt_status s = wt__lattice_run(&lp, &lr, pg, err);
    if (s != WT_OK) return s;
    S->lattice = 1;
    S->E = lp.modulus;
    S->nu = lp.poisson;
    S->e_f = lp.failure_strain;
    S->rho = lp.density;
    S->R_ref = lr.r_ref;
    S->r_perm = lr.r_perm;
    S->r_tmax = lr.r_max;
    S->t_tmax = lr.t_r_max;
    S->r_damage = lr.r_damage;
    S->r_outer = lp.r_outer;
    S->e_input = lr.e_input;
    S->energy_error = lr.energy_error;
    S->t_end = lr.t_end;
    S->decayed = lr.decayed;
    T->steps += lr.steps;
    T->events += lr.events;
    if (lr.energy_error > T->max_energy_error) T->max_energy_error = lr.energy_error;
    if (lr.t_end > *tau_end) *tau_end = lr.t_end;
    S->hist = malloc(2 * lr.n_out * sizeof *S->hist + sizeof(double));
    if (S->hist) {
        S->hist[0] = (double)lr.n_out;
        memcpy(S->hist + 1, lr.t, lr.n_out * sizeof *lr.t);
        memcpy(S->hist + 1 + lr.n_out, lr.r_wall, lr.n_out * sizeof *lr.r_wall);
    }
    wt__lattice_result_clear(&lr);
    return S->hist ? WT_OK : wt_error_set(err, WT_ENOMEM, "", "out of memory");
}

/* The lattice at every station in a solid; a fluid closes the cavity behind the body, and a
 * station without material or swept section keeps its swept radius. */
static wt_status stations_lattice(const wt_cavity_spec *spec, const wt_target *tg, wt_tract *T, double *tau_end,
                                  wt_progress *pg)
{
    size_t n = T->n;
    double rmax0 = 0;
    for (size_t k = 0; k < n; k++) rmax0 = fmax(rmax0, T->st[k].r_initial);
    *tau_end = 0;
    for (size_t k = 0; k < n; k++) {
        wt_tract_station *S = &T->st[k];
        wt_progress_report(pg, 0.05 + 0.9 * (double)k / (double)n, "tract lattice");
        wt_status s = wt_progress_check(pg);
        if (s != WT_OK) return s;
        const wt_material *m = S->material >= 0 ? wt__target_material(tg, (size_t)S->material) : NULL;
        S->r_perm = S->r_tmax = S->r_damage = S->r_initial;
        S->R_ref = S->r_initial;
        S->r_outer = S->r_initial;
        S->decayed = 1;
        if (!m || !(S->r_initial > 1e-6 * rmax0)) continue;
        if (m->fluid || !(m->prop[WT_MP_E] > 0)) {
            S->r_perm = S->r_damage = 0;
            continue;
        }
        s = station_lattice(spec, m, T, S, tau_end, pg);
        if (s != WT_OK) return s;
    }
    return WT_OK;
}

/* The common tau grid of r(s, t_pass + tau): uniform over the first pulsations (ten times the
 * latest time of largest cavity), the last sample at tau_end; every station's raw history
 * resampled on it (r_permanent once at rest, the swept radius at 0 without a lattice). */
static wt_status resample_histories(wt_tract *T, long samples, double tau_end)
{
    size_t n = T->n;
    T->n_hist = (size_t)samples;
    T->tau = malloc(T->n_hist * sizeof *T->tau);
    if (!T->tau) return WT_ENOMEM;
    double tmax_all = 0;
    for (size_t k = 0; k < n; k++) tmax_all = fmax(tmax_all, T->st[k].t_tmax);
    double span = tmax_all > 0 ? fmin(tau_end, 10.0 * tmax_all) : tau_end;
    size_t m = span < tau_end ? T->n_hist - 1 : T->n_hist;
    for (size_t j = 0; j < m; j++) T->tau[j] = m > 1 ? span * (double)j / (double)(m - 1) : 0;
    if (m < T->n_hist) T->tau[T->n_hist - 1] = tau_end;
    for (size_t k = 0; k < n; k++) {
        wt_tract_station *S = &T->st[k];
        double *h = malloc(T->n_hist * sizeof *h);
        if (!h) return WT_ENOMEM;
        if (!S->hist) {
            for (size_t j = 0; j < T->n_hist; j++) h[j] = S->r_perm;
            h[0] = S->r_initial;
        } else {
            size_t mh = (size_t)S->hist[0];
            const double *tt = S->hist + 1, *rr = S->hist + 1 + mh;
            size_t i = 0;
            for (size_t j = 0; j < T->n_hist; j++) {
                double tau = T->tau[j];
                while (i + 1 < mh && tt[i + 1] < tau) i++;
                if (tau >= tt[mh - 1] || i + 1 >= mh) h[j] = S->r_perm;
                else {
                    double f = (tau - tt[i]) / (tt[i + 1] - tt[i]);
                    h[j] = rr[i] + f * (rr[i + 1] - rr[i]);
                }
            }
            h[T->n_hist - 1] = S->r_perm;
            free(S->hist);
        }
        S->hist = h;
    }
    return WT_OK;
}

/* centre line -> stations and frames -> swept envelope -> passages -> lattices -> histories. */
wt_status wt__cavity_run(const wt_cavity_spec *spec, const wt_traj *tr, const wt_body *body, const wt_target *tg,
                        wt_tract **out, wt_progress *pg)
{
    *out = NULL;
    wt_error *err = wt_progress_error(pg);
    if (!tr || tr->n < 2) return wt_error_set(err, WT_EINVAL, "", "the tract needs a trajectory of at least 2 samples");
    wt_tract *T = calloc(1, sizeof *T);
    if (!T) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    size_t n = (size_t)spec->stations;
    T->bins = (size_t)spec->angular_bins;
    T->envelope = spec->envelope;
    T->masses = spec->masses;
    const wt_body_spec *bs = wt__body_get_spec(body);
    T->lateral = spec->lateral != WT_LATERAL_AUTO ? spec->lateral
                 : bs->shape == WT_SHAPE_SPHERE   ? WT_LATERAL_FRACTION
                                                  : WT_LATERAL_GEOMETRIC;
    polyline pl = {0};
    body_points bp = {0};
    sweep_acc *acc = NULL;
    double tau_end = 0;
    wt_status s = body_points_make(bs, spec->surface_points, &bp, err);
    if (s == WT_OK) s = centreline(tr, tg, body_reach(tr, &bp), &pl, &T->entry, &T->exit, &T->perforated, err);
    if (s != WT_OK) goto fail;
    T->length = pl.s[pl.n - 1];
    T->st = calloc(n, sizeof *T->st);
    acc = calloc(n, sizeof *acc);
    if (!T->st || !acc) goto nomem;
    T->n = n;
    double ds = T->length / (double)(n - 1);
    if (stations_frames(T, &pl, tg, ds, acc) != WT_OK) goto nomem;
    wt_progress_report(pg, 0.02, "tract envelope");
    s = envelope(spec, tr, &pl, &bp, T, acc, ds, pg);
    if (s != WT_OK) goto fail;
    station_passages(spec, tr, T, acc);
    s = stations_lattice(spec, tg, T, &tau_end, pg);
    if (s != WT_OK) goto fail;
    if (resample_histories(T, spec->history_samples, tau_end) != WT_OK) goto nomem;
    wt_progress_report(pg, 1.0, "tract");
    poly_free(&pl);
    free(acc);
    body_points_free(&bp);
    *out = T;
    return WT_OK;
nomem:
    s = wt_error_set(err, WT_ENOMEM, "", "out of memory");
fail:
    poly_free(&pl);
    free(acc);
    body_points_free(&bp);
    wt__tract_free(T);
    return s;
}
