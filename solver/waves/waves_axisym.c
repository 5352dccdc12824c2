/* waves_axisym.c - the `axisymmetric` wave model: maps a wt_waves_spec onto the finite hollow
 * cylinder solver of axisym.h (seed section 2.3.2, appendices E, F, K, L) and its result onto a
 * wt_waves_out. The outer surface is free (seed Eq. 2-17b) or fixed (`outer`), the tissue
 * elastic or the standard linear solid of `material.viscoelastic` (appendix K section 2b, the
 * same object and methods as the plane models; frequencies_hz are then omega_R / 2 pi and
 * the modes carry the damping ratios).
 *
 * Load kinds: pressure -> problem 1 with a uniform traction; shear -> problem 2 likewise;
 * radial_velocity / radial_displacement -> problem 1 with the influence-coefficient method
 * (Eq. 2-26) over `rings` ring segments, matched on ring averages or (ring_constraint "centre")
 * at the ring centres; axial_velocity / axial_displacement -> problem 2 likewise. load.speed > 0 delays the load along z (appendix L, Eq. 11). modes [axial, radial]
 * caps the expansion; a 0 entry grows (doubling, from 20) until the station histories change
 * by less than `tolerance` of their peak between two expansions. Results: the standard station
 * histories plus "p_pa" (pressure, -(trace sigma)/3), the mode counts and the
 * convergence reached, the ring tractions, and the peak-pressure map summary (peak pressure
 * against radius, the volume above pressure_threshold, its fall-off exponent).
 */
#include "waves.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "axisym.h"
#include "body.h"
#include "traj.h"

#define AUTO_START 20
#define AUTO_MAX_MODES 16384 /* axial x radial */
#define MAP_NR 24
#define MAP_NZ 40

static double rel_change(const wt_axisym_result *a, const wt_axisym_result *b)
{
    /* per station: displacements against the station's peak displacement, stresses against its
     * peak stress */
    double worst = 0;
    size_t nt = a->n_t;
    for (size_t s = 0; s < a->n_stations; s++) {
        const double *da[2] = {a->u + s * nt, a->w + s * nt}, *db[2] = {b->u + s * nt, b->w + s * nt};
        const double *sa[4] = {a->srr + s * nt, a->stt + s * nt, a->szz + s * nt, a->trz + s * nt};
        const double *sb[4] = {b->srr + s * nt, b->stt + s * nt, b->szz + s * nt, b->trz + s * nt};
        double pd = 0, ps = 0, ed = 0, es = 0;
        for (size_t i = 0; i < nt; i++) {
            for (int q = 0; q < 2; q++) {
                pd = fmax(pd, fabs(db[q][i]));
                ed = fmax(ed, fabs(da[q][i] - db[q][i]));
            }
            for (int q = 0; q < 4; q++) {
                ps = fmax(ps, fabs(sb[q][i]));
                es = fmax(es, fabs(sa[q][i] - sb[q][i]));
            }
        }
        if (pd > 0) worst = fmax(worst, ed / pd);
        if (ps > 0) worst = fmax(worst, es / ps);
    }
    return worst;
}

/* The solver's spec for s: geometry, material, the problem and drive of the load kind (or of the
 * trajectory), rings, history and time grid. Stations are set by the caller. */
static wt_status axisym_spec_of(const wt_waves_spec *s, wt_axisym_spec *a, wt_error *err)
{
    memset(a, 0, sizeof *a);
    a->geom = (wt_axisym_geom){.r_inner = s->r_inner, .r_outer = s->r_outer, .length = s->length,
                              .E = s->material.E, .nu = s->material.poisson, .density = s->material.density,
                              .outer_fixed = s->outer == WT_OUTER_FIXED};
    a->viscoelastic = s->material.viscoelastic;
    a->tau_sigma = s->material.tau_sigma;
    a->tau_epsilon = s->material.tau_epsilon;
    a->sls_method = s->material.sls_method;
    if (s->from_trajectory) {
        if (!s->track)
            return wt_error_set(err, WT_EINVAL, "/waves/source",
                                "the source is the trajectory, but the case computes none (it needs a projectile)");
        a->problem = WT_AXISYM_RADIAL;
        a->drive = WT_AXISYM_DISPLACEMENT;
        a->track = s->track;
        a->n_rings = (int)(s->rings > 0 ? s->rings : 8);
    } else switch (s->load.kind) {
    case WT_LOAD_PRESSURE: a->problem = WT_AXISYM_RADIAL; a->drive = WT_AXISYM_TRACTION; break;
    case WT_LOAD_SHEAR: a->problem = WT_AXISYM_AXIAL; a->drive = WT_AXISYM_TRACTION; break;
    case WT_LOAD_RADIAL_VELOCITY: a->history_is_velocity = 1; /* fall through */
    case WT_LOAD_RADIAL_DISPLACEMENT: a->problem = WT_AXISYM_RADIAL; a->drive = WT_AXISYM_DISPLACEMENT; break;
    case WT_LOAD_AXIAL_VELOCITY: a->history_is_velocity = 1; /* fall through */
    case WT_LOAD_AXIAL_DISPLACEMENT: a->problem = WT_AXISYM_AXIAL; a->drive = WT_AXISYM_DISPLACEMENT; break;
    default:
        return wt_error_set(err, WT_EUNSUPPORTED, "/waves/load/kind", "the axisymmetric model takes no %s load",
                            wt__waves_load_kind_names[s->load.kind]);
    }
    a->centre_collocation = s->ring_centre;
    if (!s->from_trajectory) {
        a->z_a = s->footprint[0];
        a->z_b = s->footprint[1];
        a->v_p = s->load.speed;
        /* a uniform traction needs no subdivision unless it moves */
        a->n_rings = (a->drive == WT_AXISYM_TRACTION && !(a->v_p > 0)) ? 1 : (int)(s->rings > 0 ? s->rings : 8);
        a->n_history = s->load.history.n;
        a->hist_t = s->load.history.t;
        a->hist_f = s->load.history.f;
        a->amplitude = s->load.amplitude;
    }
    a->duration = s->duration;
    a->dt = s->duration / (double)(s->samples - 1);
    a->map_nr = MAP_NR;
    a->map_nz = MAP_NZ;
    a->map_threshold = s->pressure_threshold;
    return WT_OK;
}

/* Solves a, doubling the expansion where s->modes asks it to grow (from AUTO_START) until the
 * station histories change by less than s->tolerance; *res is the last solution. */
static wt_status solve_converged(const wt_waves_spec *s, wt_axisym_spec *a, wt_axisym_result **res, int *converged,
                                 double *change, wt_progress *pg)
{
    int grow_m = s->modes[0] == 0, grow_j = s->modes[1] == 0;
    int M = grow_m ? AUTO_START : (int)s->modes[0], J = grow_j ? AUTO_START : (int)s->modes[1];
    wt_axisym_result *prev = NULL;
    *res = NULL;
    *change = NAN;
    *converged = !(grow_m || grow_j);
    wt_status st;
    for (;;) {
        a->n_axial = M;
        a->n_radial = J;
        st = wt__axisym_solve(a, res, pg);
        if (st != WT_OK) break;
        if (prev) {
            *change = rel_change(prev, *res);
            if (*change < s->tolerance) *converged = 1;
        }
        if (*converged) break;
        int M2 = grow_m ? 2 * M : M, J2 = grow_j ? 2 * J : J;
        if ((long)M2 * J2 > AUTO_MAX_MODES || M2 > WT_WAVES_MAX_MODES || J2 > WT_WAVES_MAX_MODES) break;
        wt__axisym_result_free(prev);
        prev = *res;
        *res = NULL;
        M = M2;
        J = J2;
    }
    wt__axisym_result_free(prev);
    return st;
}

/* The station histories (the standard ones and "p_pa") of res, nt samples each. */
static wt_status copy_stations(const wt_axisym_result *res, size_t nt, wt_waves_out *o)
{
    for (size_t k = 0; k < o->n_stations; k++) {
        wt_waves_station_out *so = &o->stations[k];
        size_t b = k * res->n_t;
        memcpy(so->u, res->u + b, nt * sizeof(double));
        memcpy(so->w, res->w + b, nt * sizeof(double));
        memcpy(so->sigma_rr, res->srr + b, nt * sizeof(double));
        memcpy(so->sigma_tt, res->stt + b, nt * sizeof(double));
        memcpy(so->sigma_zz, res->szz + b, nt * sizeof(double));
        memcpy(so->tau_rz, res->trz + b, nt * sizeof(double));
        double *p = NULL;
        wt_status st = wt__waves_out_add_series(o, k, "p_pa", &p);
        if (st != WT_OK) return st;
        memcpy(p, res->p + b, nt * sizeof(double));
    }
    return WT_OK;
}

/* The loaded rings (extent, load and, for a prescribed displacement, the wall motion). */
static wt_status copy_rings(const wt_axisym_spec *a, const wt_axisym_result *res, size_t nt, wt_waves_out *o)
{
    wt_waves_rings *r = calloc(1, sizeof *r);
    if (!r) return WT_ENOMEM;
    o->rings = r;
    r->n = res->n_rings;
    r->n_t = nt;
    r->axial = a->problem != WT_AXISYM_RADIAL;
    r->z1 = wt__waves_copy(res->ring_z1, res->n_rings);
    r->z2 = wt__waves_copy(res->ring_z2, res->n_rings);
    r->load = malloc((r->n * nt + 1) * sizeof *r->load);
    if (a->drive == WT_AXISYM_DISPLACEMENT) r->drive = malloc((r->n * nt + 1) * sizeof *r->drive);
    if (!r->z1 || !r->z2 || !r->load || (a->drive == WT_AXISYM_DISPLACEMENT && !r->drive)) return WT_ENOMEM;
    for (size_t i = 0; i < r->n; i++) {
        memcpy(r->load + i * nt, res->ring_load + i * res->n_t, nt * sizeof(double));
        if (r->drive) memcpy(r->drive + i * nt, res->ring_drive + i * res->n_t, nt * sizeof(double));
    }
    return WT_OK;
}

/* The peak-pressure map summary, with the fall-off of the peak over r_inner..4 r_inner
 * (appendix K: r^-3/4). */
static wt_status copy_peak_map(const wt_waves_spec *s, const wt_axisym_result *res, wt_waves_out *o)
{
    wt_waves_peak_map *pm = calloc(1, sizeof *pm);
    if (!pm) return WT_ENOMEM;
    o->peak_map = pm;
    size_t nr = (size_t)res->map_nr, nfit = 0;
    while (nfit < nr && res->map_r[nfit] <= 4 * s->r_inner) nfit++;
    pm->n_r = nr;
    pm->r = wt__waves_copy(res->map_r, nr);
    pm->peak_pressure = wt__waves_copy(res->peak_p_vs_r, nr);
    pm->threshold = res->map_threshold;
    pm->volume_above = res->volume_above;
    pm->volume = res->volume_total;
    pm->falloff_exponent = wt__axisym_falloff_exponent(nfit, res->map_r, res->peak_p_vs_r);
    pm->grid_nr = res->map_nr;
    pm->grid_nz = res->map_nz;
    return pm->r && pm->peak_pressure ? WT_OK : WT_ENOMEM;
}

/* The result for s from the solution res: frequencies, stations, modes, rings, peak map. */
static wt_status result_of(const wt_waves_spec *s, const wt_axisym_spec *a, const wt_axisym_result *res, int converged,
                           double change, wt_waves_out **out)
{
    wt_waves_out *o = NULL;
    wt_status st = wt__waves_out_create(s, &o);
    if (st == WT_OK) st = wt__waves_out_set_frequencies(o, res->freq_hz, res->n_modes);
    size_t nt = o && res->n_t > o->n_t ? o->n_t : res->n_t;
    if (st == WT_OK) st = copy_stations(res, nt, o);
    if (st == WT_OK) {
        wt_waves_modes *m = &o->modes;
        wt__waves_modes_init(m);
        m->axial = res->n_axial;
        m->radial = res->n_radial;
        m->static_terms = res->n_static;
        m->converged = converged;
        m->change_reported = 1;
        m->change = change;
        if (s->material.viscoelastic) {
            m->n_damping = res->n_modes;
            m->damping_ratios = wt__waves_copy(res->zeta, res->n_modes);
            if (!m->damping_ratios) st = WT_ENOMEM;
        }
    }
    if (st == WT_OK) st = copy_rings(a, res, nt, o);
    if (st == WT_OK) st = copy_peak_map(s, res, o);
    if (st != WT_OK) {
        wt__waves_out_free(o);
        return st;
    }
    *out = o;
    return WT_OK;
}

/* spec -> solution, grown until converged -> result. */
wt_status wt__waves_axisym_run(const wt_waves_spec *s, wt_progress *pg, wt_waves_out **out)
{
    *out = NULL;
    wt_error *err = wt_progress_error(pg);
    if (s->inhomogeneity != WT_INHOM_NONE)
        return wt_error_set(err, WT_EUNSUPPORTED, "/waves/inhomogeneity", "the axisymmetric model is homogeneous");
    wt_axisym_spec a;
    wt_status st = axisym_spec_of(s, &a, err);
    if (st != WT_OK) return st;
    double *st_r = malloc((s->n_stations + 1) * sizeof *st_r), *st_z = malloc((s->n_stations + 1) * sizeof *st_z);
    if (!st_r || !st_z) {
        free(st_r);
        free(st_z);
        return wt_error_set(err, WT_ENOMEM, "/waves", "out of memory");
    }
    for (size_t i = 0; i < s->n_stations; i++) {
        st_r[i] = s->stations[i].r;
        st_z[i] = s->stations[i].z;
    }
    a.n_stations = s->n_stations;
    a.st_r = st_r;
    a.st_z = st_z;
    wt_axisym_result *res = NULL;
    int converged;
    double change;
    st = solve_converged(s, &a, &res, &converged, &change, pg);
    free(st_r);
    free(st_z);
    if (st != WT_OK) return st;
    st = result_of(s, &a, res, converged, change, out);
    wt__axisym_result_free(res);
    if (st != WT_OK) return wt_error_set(err, st, "/waves", "%s", wt_strerror(st));
    return WT_OK;
}

/* ---- the trajectory coupling: wall motion from the projectile -------------------------------- */

#define NOSE_POINTS 65

/* Area of the section of the closed, outward-oriented mesh m by the plane x = x0 (body frame):
 * every triangle the plane cuts contributes the segment where it does, oriented counter-clockwise
 * about +x (along e_x x n of the triangle's outward normal n), and the section's area is
 * (1/2) sum (a x b) . e_x over the segments a -> b (exact for the polyhedron, any number of
 * pieces or holes). A vertex on the plane counts as in front of it. */
static double mesh_section_area(const wt_mesh *m, double x0)
{
    double area = 0;
    for (size_t t = 0; t < m->n_triangles; t++) {
        const double *p[3];
        for (int i = 0; i < 3; i++) p[i] = m->vertices[m->triangles[t][i]];
        int up[3], n_up = 0;
        for (int i = 0; i < 3; i++) n_up += up[i] = p[i][0] >= x0;
        if (n_up == 0 || n_up == 3) continue;
        double q[2][3];
        int nq = 0;
        for (int i = 0; i < 3 && nq < 2; i++) {
            const double *a = p[i], *b = p[(i + 1) % 3];
            if (up[i] == up[(i + 1) % 3]) continue;
            double s = (x0 - a[0]) / (b[0] - a[0]);
            for (int c = 0; c < 3; c++) q[nq][c] = a[c] + s * (b[c] - a[c]);
            nq++;
        }
        if (nq < 2) continue;
        /* outward normal (unnormalised) and the orientation e_x x n = (0, -n_z, n_y) */
        double e1[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
        double e2[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
        double ny = e1[2] * e2[0] - e1[0] * e2[2], nz = e1[0] * e2[1] - e1[1] * e2[0];
        double dy = q[1][1] - q[0][1], dz = q[1][2] - q[0][2];
        const double *a = q[0], *b = q[1];
        if (dy * (-nz) + dz * ny < 0) {
            a = q[1];
            b = q[0];
        }
        area += 0.5 * (a[1] * b[2] - a[2] * b[1]);
    }
    return area;
}

/* The body's cross-section area A(zeta) (m2) at distance zeta (m) behind its foremost point along
 * the body x axis, the line of flight at zero yaw (a cut cylinder flies tip first): np samples,
 * A linear between them. Sphere: its front hemisphere (behind the equator the cavity stays
 * open). Cylinder, disc: the flat face at once, over the length. Cut cylinder: the circular
 * segment of the base circle left of the cut plane, up to the short side, then the circle.
 * Mesh: the sections of the body's own surface between its extreme points along x (the support
 * function). */
static wt_status nose_profile(const wt_body *body, double *zeta, double *area, size_t *np, wt_error *err)
{
    const wt_body_spec *bs = wt__body_get_spec(body);
    double R = 0.5 * bs->diameter;
    switch (bs->shape) {
    case WT_SHAPE_SPHERE:
        *np = NOSE_POINTS;
        for (size_t i = 0; i < *np; i++) {
            zeta[i] = R * (double)i / (double)(*np - 1);
            area[i] = M_PI * fmax(zeta[i] * (2 * R - zeta[i]), 0.0);
        }
        return WT_OK;
    case WT_SHAPE_CYLINDER:
    case WT_SHAPE_DISC:
        *np = 2;
        zeta[0] = 0;
        zeta[1] = bs->length > 0 ? bs->length : R;
        area[0] = area[1] = wt__body_presented_area(body);
        return WT_OK;
    case WT_SHAPE_CUT_CYLINDER: {
        /* the cut plane x = short + (L - short)(y + a)/(2a): the section x = L - zeta holds the
         * points of the base circle with y >= y0 = a - 2 a zeta / (L - short) */
        double L = bs->length, sh = L - bs->diameter * tan(bs->cut_angle), cut = L - sh;
        size_t n_cut = sh > 1e-12 * L ? NOSE_POINTS - 8 : NOSE_POINTS;
        *np = NOSE_POINTS;
        for (size_t i = 0; i < *np; i++) {
            zeta[i] = i < n_cut ? cut * (double)i / (double)(n_cut - 1)
                                : cut + (L - cut) * (double)(i - n_cut + 1) / (double)(*np - n_cut);
            double y0 = fmax(R - 2 * R * zeta[i] / cut, -R), c = y0 / R;
            area[i] = R * R * acos(fmin(fmax(c, -1.0), 1.0)) - y0 * sqrt(fmax(R * R - y0 * y0, 0.0));
        }
        return WT_OK;
    }
    case WT_SHAPE_MESH: {
        const wt_mesh *m = bs->mesh;
        wt_vec3 ex = wt_v3(1, 0, 0), mex = wt_v3(-1, 0, 0);
        double xmax = wt__body_support(body, ex, NULL), xmin = -wt__body_support(body, mex, NULL), ext = xmax - xmin;
        if (!m || !(ext > 0)) break;
        *np = NOSE_POINTS;
        for (size_t i = 0; i < *np; i++) {
            zeta[i] = ext * (double)i / (double)(*np - 1);
            /* the end planes touch the surface only: cut just inside */
            double x = xmax - fmin(fmax(zeta[i], 1e-9 * ext), (1 - 1e-9) * ext);
            area[i] = fmax(mesh_section_area(m, x), 0.0);
        }
        return WT_OK;
    }
    default:
        break;
    }
    return wt_error_set(err, WT_EUNSUPPORTED, "/projectile/shape", "the trajectory coupling of the waves has no nose profile for a %s",
                        (unsigned)bs->shape < WT_SHAPE_COUNT ? wt__shape_names[bs->shape] : "body of unknown shape");
}

wt_status wt__waves_run_trajectory(const wt_waves_spec *s, const wt_traj *tr, const wt_body *body, wt_progress *pg,
                                  wt_waves_out **out)
{
    *out = NULL;
    wt_error *err = wt_progress_error(pg);
    if (!s->from_trajectory || s->model != WT_WAVES_AXISYMMETRIC)
        return wt_error_set(err, WT_EINVAL, "/waves/source", "the waves section does not take the trajectory");
    const wt_body_spec *bs = wt__body_get_spec(body);
    double zeta[NOSE_POINTS], area[NOSE_POINTS], rad[NOSE_POINTS], amax = 0, umax = 0;
    size_t np = 0;
    wt_status st = nose_profile(body, zeta, area, &np, err);
    if (st != WT_OK) return st;
    for (size_t i = 0; i < np; i++) {
        rad[i] = s->wall_motion == WT_WALL_NOSE_RADIUS ? sqrt(area[i] / M_PI) : area[i] / (2 * M_PI * s->r_inner);
        amax = fmax(amax, area[i]);
        umax = fmax(umax, rad[i]);
    }
    if (!tr || tr->n < 2)
        return wt_error_set(err, WT_EINVAL, "/waves/source", "the trajectory has no samples to drive the waves");
    /* tip depth along the line of flight: the centre's displacement (the foremost point starts on
     * the entry surface), made non-decreasing; samples up to the first past the duration */
    size_t n = 0;
    double *t = malloc(tr->n * sizeof *t), *depth = malloc(tr->n * sizeof *depth);
    if (!t || !depth) {
        free(t);
        free(depth);
        return wt_error_set(err, WT_ENOMEM, "/waves", "out of memory");
    }
    for (size_t i = 0; i < tr->n; i++) {
        wt_vec3 d = wt_v3_sub(tr->s[i].x, tr->start);
        double dep = fmax(wt_v3_dot(d, tr->direction), 0.0);
        if (n && !(tr->s[i].t > t[n - 1])) continue;
        t[n] = tr->s[i].t;
        depth[n] = n ? fmax(dep, depth[n - 1]) : dep;
        n++;
        if (tr->s[i].t > s->duration) break;
    }
    wt_axisym_track tk = {n, t, depth, np, zeta, rad, s->entry};
    wt_waves_spec copy = *s;
    copy.track = &tk;
    st = wt__waves_run(&copy, pg, out);
    if (st == WT_OK) {
        wt_waves_drive *d = malloc(sizeof *d);
        if (d) {
            *d = (wt_waves_drive){.body = wt__shape_names[bs->shape], .wall_motion = wt__waves_wall_names[s->wall_motion],
                                  .nose_radius = sqrt(amax / M_PI), .profile_length = zeta[np - 1],
                                  .max_wall_displacement = umax, .entry = s->entry, .depth_at_end = depth[n - 1],
                                  .samples = (long)n};
            (*out)->drive = d;
        } else {
            wt__waves_out_free(*out);
            *out = NULL;
            st = wt_error_set(err, WT_ENOMEM, "/waves", "out of memory");
        }
    }
    free(t);
    free(depth);
    return st;
}
