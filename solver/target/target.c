/* target.c - the target material field (see target.h): material at a point, distance to the
 * next interface along a ray, segments, entry point.
 *
 * Seed context: the retardation law of Eq. (1-13) is applied with the coefficients of the
 * material at each surface point P of the body (section 1.1.4, "a known target with position
 * dependent retardation properties"; section 1.3); this module says which material that is.
 * Geometry: layers are planes n.p = face_i; inclusions are convex quadrics (sphere, ellipsoid,
 * capped cylinder) in their local frames; the left ventricle is three coaxial spheroids cut by
 * the base plane, the septum an azimuthal sector of the myocardium; a voxel grid is walked
 * cell by cell (Amanatides and Woo's traversal). The distance to the next interface gathers
 * every surface crossing of the ray, sorts them and returns the first one at which the region
 * of the open interval before differs from the one after, each interval's region taken at
 * its midpoint: exact up to the roots of the quadrics, and indifferent to crossings that do
 * not change the region (a layer face inside an inclusion, the far side of a sector plane).
 */
#include "target.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define S_EPS 1e-12 /* m: crossings closer than this to p are p's own */
#define MAX_CAND (2 * WT_MAX_LAYERS + 4 * WT_MAX_INCLUSIONS + 16)

typedef struct region {
    wt_material material;
    char name[32];
    double volume; /* m3 */
} region;

typedef struct incl {
    wt_inclusion_shape shape;
    wt_vec3 c, ax[3];
    double semi[3], inv[3];
    double r_bound2; /* squared radius of a sphere about c holding the inclusion */
} incl;

struct wt_target {
    wt_target_kind kind;
    size_t n_regions;
    region *regions;
    /* layers */
    wt_vec3 n;
    size_t n_layers;
    double face[WT_MAX_LAYERS + 1]; /* n.p of each layer's front face and of the back of the last */
    size_t n_incl;
    incl inc[WT_MAX_INCLUSIONS];
    wt_vec3 inc_lo, inc_hi; /* box around all inclusions */
    /* left ventricle: spheroids k = 0 cavity, 1 myocardium, 2 pericardium */
    wt_vec3 lv_c;      /* centre of the spheroids (equatorial plane on the axis), target frame */
    double a[3], c[3]; /* equatorial radius and long semi-axis */
    double ia2[3], ic2[3];
    double h;          /* base plane, local z */
    double cos_hw, sin_hw;
    /* voxels */
    size_t dim[3];
    double sp[3], isp[3];
    wt_vec3 o;
    int16_t lut[256];
    uint8_t *data;
};

/* ---- small geometry ---------------------------------------------------------------------- */

/* Truncated spheroid volume: equatorial radius a, semi-axis c, cut at height h (|h| <= c). */
static double spheroid_cut_volume(double a, double c, double h)
{
    return M_PI * a * a * ((h + c) - (h * h * h + c * c * c) / (3.0 * c * c));
}

/* Roots of A s^2 + 2 B s + C = 0 (A > 0), ascending; returns their count (0 or 2). */
static int quad_roots(double A, double B, double C, double r[2])
{
    double disc = B * B - A * C;
    if (!(disc >= 0) || !(A > 0)) return 0;
    double q = -(B + copysign(sqrt(disc), B));
    if (q == 0) {
        r[0] = r[1] = 0;
        return 2;
    }
    double s1 = q / A, s2 = C / q;
    r[0] = fmin(s1, s2);
    r[1] = fmax(s1, s2);
    return 2;
}

static wt_vec3 local_of(const incl *k, wt_vec3 p)
{
    wt_vec3 q = wt_v3_sub(p, k->c);
    return wt_v3(wt_v3_dot(k->ax[0], q), wt_v3_dot(k->ax[1], q), wt_v3_dot(k->ax[2], q));
}

static wt_vec3 local_dir(const incl *k, wt_vec3 d)
{
    return wt_v3(wt_v3_dot(k->ax[0], d), wt_v3_dot(k->ax[1], d), wt_v3_dot(k->ax[2], d));
}

static int incl_inside(const incl *k, wt_vec3 p)
{
    wt_vec3 q = wt_v3_sub(p, k->c);
    if (wt_v3_dot(q, q) >= k->r_bound2) return 0;
    wt_vec3 l = local_of(k, p);
    double x = l.x * k->inv[0], y = l.y * k->inv[1], z = l.z * k->inv[2];
    if (k->shape == WT_INCLUSION_CYLINDER) return x * x + y * y < 1 && fabs(z) < 1;
    return x * x + y * y + z * z < 1;
}

/* Surface crossings of the ray with inclusion k, appended to s; returns the new count. */
static size_t incl_crossings(const incl *k, wt_vec3 p, wt_vec3 d, double *s, size_t n)
{
    /* skip rays that miss the bounding sphere */
    wt_vec3 q = wt_v3_sub(p, k->c);
    double b = wt_v3_dot(q, d), cc = wt_v3_dot(q, q) - k->r_bound2;
    if (cc > 0 && (b > 0 || b * b - cc < 0)) return n;
    wt_vec3 l = local_of(k, p), e = local_dir(k, d);
    double r[2];
    double lx = l.x * k->inv[0], ly = l.y * k->inv[1], lz = l.z * k->inv[2];
    double ex = e.x * k->inv[0], ey = e.y * k->inv[1], ez = e.z * k->inv[2];
    if (k->shape == WT_INCLUSION_CYLINDER) {
        if (quad_roots(ex * ex + ey * ey, lx * ex + ly * ey, lx * lx + ly * ly - 1, r) == 2) {
            s[n++] = r[0];
            s[n++] = r[1];
        }
        if (ez != 0) {
            s[n++] = (1 - lz) / ez;
            s[n++] = (-1 - lz) / ez;
        }
    } else if (quad_roots(ex * ex + ey * ey + ez * ez, lx * ex + ly * ey + lz * ez, lx * lx + ly * ly + lz * lz - 1,
                          r) == 2) {
        s[n++] = r[0];
        s[n++] = r[1];
    }
    return n;
}

/* ---- point queries ----------------------------------------------------------------------- */

/* The layer holding u = n.p, by bisection: face[lo] <= u < face[lo + 1] (u within the stack). */
static size_t layer_at(const wt_target *t, double u)
{
    size_t lo = 0, hi = t->n_layers;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (u >= t->face[mid])
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

static int layers_index(const wt_target *t, wt_vec3 p)
{
    if (!(p.x >= 0)) return -1;
    if (t->n_incl && p.x >= t->inc_lo.x && p.x <= t->inc_hi.x && p.y >= t->inc_lo.y && p.y <= t->inc_hi.y &&
        p.z >= t->inc_lo.z && p.z <= t->inc_hi.z)
        for (size_t k = 0; k < t->n_incl; k++)
            if (incl_inside(&t->inc[k], p)) return (int)(t->n_layers + k);
    double u = wt_v3_dot(t->n, p);
    if (!(u >= t->face[0]) || !(u < t->face[t->n_layers])) return -1;
    return (int)layer_at(t, u);
}

enum { LV_PERICARDIUM, LV_FREE_WALL, LV_CAVITY, LV_SEPTUM };

static int lv_index(const wt_target *t, wt_vec3 p)
{
    wt_vec3 q = wt_v3_sub(p, t->lv_c);
    if (!(q.z <= t->h)) return -1;
    double r2 = q.x * q.x + q.y * q.y, z2 = q.z * q.z;
    if (!(r2 * t->ia2[2] + z2 * t->ic2[2] < 1)) return -1;
    if (!(r2 * t->ia2[1] + z2 * t->ic2[1] < 1)) return LV_PERICARDIUM;
    if (r2 * t->ia2[0] + z2 * t->ic2[0] < 1) return LV_CAVITY;
    return q.x >= sqrt(r2) * t->cos_hw ? LV_SEPTUM : LV_FREE_WALL;
}

static int voxel_cell(const wt_target *t, wt_vec3 p, size_t ijk[3])
{
    double u[3] = {(p.x - t->o.x) * t->isp[0], (p.y - t->o.y) * t->isp[1], (p.z - t->o.z) * t->isp[2]};
    for (int a = 0; a < 3; a++) {
        if (!(u[a] >= 0) || !(u[a] < (double)t->dim[a])) return 0;
        ijk[a] = (size_t)u[a];
        if (ijk[a] >= t->dim[a]) ijk[a] = t->dim[a] - 1;
    }
    return 1;
}

static int voxel_index(const wt_target *t, wt_vec3 p)
{
    size_t c[3];
    if (!voxel_cell(t, p, c)) return -1;
    return t->lut[t->data[c[0] + t->dim[0] * (c[1] + t->dim[1] * c[2])]];
}

int wt__target_material_index_at(const wt_target *t, wt_vec3 p)
{
    switch (t->kind) {
    case WT_TARGET_LEFT_VENTRICLE: return lv_index(t, p);
    case WT_TARGET_VOXELS: return voxel_index(t, p);
    default: return layers_index(t, p);
    }
}

const wt_material *wt__target_material_at(const wt_target *t, wt_vec3 p)
{
    int i = wt__target_material_index_at(t, p);
    return i < 0 ? NULL : &t->regions[i].material;
}

/* ---- clearance ---------------------------------------------------------------------------- */

/* For a norm-like gauge G (ellipsoid: |L y|; cylinder: max(|y_xy|/r, |z|/h)) with G(y) <= |y| / m,
 * a surface point q (G = 1) is at least m |G(p) - 1| from p (triangle inequality of G). */
static double incl_clearance(const incl *k, wt_vec3 p)
{
    wt_vec3 q = wt_v3_sub(p, k->c);
    double d2 = wt_v3_dot(q, q);
    if (d2 >= k->r_bound2) return sqrt(d2) - sqrt(k->r_bound2);
    wt_vec3 l = local_of(k, p);
    double x = l.x * k->inv[0], y = l.y * k->inv[1], z = l.z * k->inv[2], g;
    double m = fmin(k->semi[0], fmin(k->semi[1], k->semi[2]));
    if (k->shape == WT_INCLUSION_CYLINDER)
        g = fmax(sqrt(x * x + y * y), fabs(z));
    else
        g = sqrt(x * x + y * y + z * z);
    return m * fabs(g - 1);
}

static double layers_clearance(const wt_target *t, wt_vec3 p)
{
    double c = fabs(p.x), u = wt_v3_dot(t->n, p);
    size_t n = t->n_layers;
    if (u < t->face[0])
        c = fmin(c, t->face[0] - u);
    else if (!(u < t->face[n]))
        c = fmin(c, u - t->face[n]);
    else {
        size_t lo = layer_at(t, u);
        c = fmin(c, fmin(u - t->face[lo], t->face[lo + 1] - u));
    }
    for (size_t k = 0; k < t->n_incl; k++) c = fmin(c, incl_clearance(&t->inc[k], p));
    return c;
}

static double lv_clearance(const wt_target *t, wt_vec3 p)
{
    wt_vec3 q = wt_v3_sub(p, t->lv_c);
    double r2 = q.x * q.x + q.y * q.y, z2 = q.z * q.z, c = fabs(q.z - t->h);
    for (int k = 0; k < 3; k++) {
        double g = sqrt(r2 * t->ia2[k] + z2 * t->ic2[k]);
        c = fmin(c, fmin(t->a[k], t->c[k]) * fabs(g - 1));
    }
    int idx = lv_index(t, p);
    if (idx == LV_FREE_WALL || idx == LV_SEPTUM) /* the sector planes bound only the myocardium */
        for (int sg = -1; sg <= 1; sg += 2) c = fmin(c, fabs(-sg * t->sin_hw * q.x + t->cos_hw * q.y));
    return c;
}

static double voxel_clearance(const wt_target *t, wt_vec3 p)
{
    double c = INFINITY, out = 0;
    for (int a = 0; a < 3; a++) {
        double u = (wt_v3_get(p, a) - wt_v3_get(t->o, a)) * t->isp[a], n = (double)t->dim[a];
        if (u < 0)
            out = fmax(out, -u * t->sp[a]);
        else if (u > n)
            out = fmax(out, (u - n) * t->sp[a]);
        else
            c = fmin(c, fmin(u - floor(u), ceil(u) - u) * t->sp[a]);
    }
    return out > 0 ? out : c;
}

double wt__target_clearance(const wt_target *t, wt_vec3 p)
{
    switch (t->kind) {
    case WT_TARGET_LEFT_VENTRICLE: return lv_clearance(t, p);
    case WT_TARGET_VOXELS: return voxel_clearance(t, p);
    default: return layers_clearance(t, p);
    }
}

/* ---- interfaces -------------------------------------------------------------------------- */

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Crossings of the analytic surfaces (layers, inclusions, ventricle) with the ray. */
static size_t analytic_crossings(const wt_target *t, wt_vec3 p, wt_vec3 d, double *s)
{
    size_t n = 0;
    if (t->kind == WT_TARGET_LAYERS) {
        if (d.x != 0) s[n++] = -p.x / d.x;
        double un = wt_v3_dot(t->n, p), dn = wt_v3_dot(t->n, d);
        if (dn != 0)
            for (size_t i = 0; i <= t->n_layers; i++)
                if (isfinite(t->face[i])) s[n++] = (t->face[i] - un) / dn;
        for (size_t k = 0; k < t->n_incl; k++) n = incl_crossings(&t->inc[k], p, d, s, n);
    } else {
        wt_vec3 q = wt_v3_sub(p, t->lv_c);
        for (int k = 0; k < 3; k++) {
            double r[2];
            double A = (d.x * d.x + d.y * d.y) * t->ia2[k] + d.z * d.z * t->ic2[k];
            double B = (q.x * d.x + q.y * d.y) * t->ia2[k] + q.z * d.z * t->ic2[k];
            double C = (q.x * q.x + q.y * q.y) * t->ia2[k] + q.z * q.z * t->ic2[k] - 1;
            if (quad_roots(A, B, C, r) == 2) {
                s[n++] = r[0];
                s[n++] = r[1];
            }
        }
        if (d.z != 0) s[n++] = (t->h - q.z) / d.z;
        /* the planes through the axis bounding the septal sector, azimuth +-hw */
        for (int sg = -1; sg <= 1; sg += 2) {
            double nx = -sg * t->sin_hw, ny = t->cos_hw; /* normal of the plane at azimuth sg*hw */
            double dn = nx * d.x + ny * d.y;
            if (dn != 0) s[n++] = -(nx * q.x + ny * q.y) / dn;
        }
    }
    return n;
}

static double analytic_next(const wt_target *t, wt_vec3 p, wt_vec3 d)
{
    double s[MAX_CAND];
    size_t n = analytic_crossings(t, p, d, s), m = 0;
    for (size_t i = 0; i < n; i++)
        if (s[i] > S_EPS && isfinite(s[i])) s[m++] = s[i];
    if (m == 0) return INFINITY;
    if (m > 24) {
        qsort(s, m, sizeof s[0], cmp_double);
    } else { /* few crossings: insertion sort beats qsort's calls */
        for (size_t i = 1; i < m; i++) {
            double v = s[i];
            size_t j = i;
            for (; j > 0 && s[j - 1] > v; j--) s[j] = s[j - 1];
            s[j] = v;
        }
    }
    /* region of the interval (0, s[0]) and then of each following interval */
    int prev = wt__target_material_index_at(t, wt_v3_axpy(0.5 * s[0], d, p));
    for (size_t i = 0; i < m; i++) {
        size_t j = i + 1;
        while (j < m && s[j] - s[i] <= S_EPS) j++;
        double mid = j < m ? 0.5 * (s[i] + s[j]) : s[i] + fmax(1.0, s[i]);
        int cur = wt__target_material_index_at(t, wt_v3_axpy(mid, d, p));
        if (cur != prev) return s[i];
        i = j - 1;
    }
    return INFINITY;
}

/* Ray against the grid box: the parameter interval inside it; 0 when missed. */
static int box_clip(wt_vec3 lo, wt_vec3 hi, wt_vec3 p, wt_vec3 d, double *s_in, double *s_out)
{
    double a = -INFINITY, b = INFINITY;
    for (int k = 0; k < 3; k++) {
        double pk = wt_v3_get(p, k), dk = wt_v3_get(d, k), l = wt_v3_get(lo, k), h = wt_v3_get(hi, k);
        if (dk == 0) {
            if (!(pk >= l && pk <= h)) return 0;
            continue;
        }
        double t0 = (l - pk) / dk, t1 = (h - pk) / dk;
        if (t0 > t1) {
            double x = t0;
            t0 = t1;
            t1 = x;
        }
        a = fmax(a, t0);
        b = fmin(b, t1);
    }
    if (!(a <= b)) return 0;
    *s_in = a;
    *s_out = b;
    return 1;
}

static double voxel_next(const wt_target *t, wt_vec3 p, wt_vec3 d)
{
    wt_vec3 lo = t->o, hi = wt_v3(t->o.x + (double)t->dim[0] * t->sp[0], t->o.y + (double)t->dim[1] * t->sp[1],
                                  t->o.z + (double)t->dim[2] * t->sp[2]);
    double s_in, s_out;
    if (!box_clip(lo, hi, p, d, &s_in, &s_out) || s_out <= S_EPS) return INFINITY;
    double s = s_in > S_EPS ? s_in : 0.0;
    /* the next plane crossing of each axis after s */
    double tnext[3], tstep[3];
    wt_vec3 ps = wt_v3_axpy(s, d, p);
    for (int k = 0; k < 3; k++) {
        double dk = wt_v3_get(d, k);
        if (dk == 0) {
            tnext[k] = tstep[k] = INFINITY;
            continue;
        }
        double u = (wt_v3_get(ps, k) - wt_v3_get(t->o, k)) * t->isp[k];
        double plane = dk > 0 ? floor(u) + 1 : ceil(u) - 1;
        tnext[k] = s + (plane - u) * t->sp[k] / dk;
        tstep[k] = t->sp[k] / fabs(dk);
        while (tnext[k] <= s + S_EPS) tnext[k] += tstep[k];
    }
    /* breakpoints: s_in (when ahead), each plane crossing, s_out; region of each interval at its midpoint */
    double b0 = 0, b1 = s_in > S_EPS ? s_in : fmin(fmin(tnext[0], tnext[1]), fmin(tnext[2], s_out));
    int prev = wt__target_material_index_at(t, wt_v3_axpy(0.5 * (b0 + b1), d, p));
    b0 = b1;
    size_t guard = t->dim[0] + t->dim[1] + t->dim[2] + 8;
    while (b0 < s_out && guard--) {
        for (int k = 0; k < 3; k++)
            while (tnext[k] <= b0 + S_EPS) tnext[k] += tstep[k];
        b1 = fmin(fmin(tnext[0], tnext[1]), fmin(tnext[2], s_out));
        if (b1 - b0 > S_EPS) {
            int cur = wt__target_material_index_at(t, wt_v3_axpy(0.5 * (b0 + b1), d, p));
            if (cur != prev) return b0;
        }
        b0 = b1;
    }
    return prev != -1 ? s_out : INFINITY; /* past the grid: air */
}

double wt__target_next_interface(const wt_target *t, wt_vec3 p, wt_vec3 d)
{
    return t->kind == WT_TARGET_VOXELS ? voxel_next(t, p, d) : analytic_next(t, p, d);
}

wt_status wt__target_segments(const wt_target *t, wt_vec3 p, wt_vec3 d, double s_max, wt_target_segment *seg,
                             size_t cap, size_t *n)
{
    *n = 0;
    if (!(s_max > 0) || cap == 0) return WT_EINVAL;
    double s = 0;
    while (s < s_max) {
        wt_vec3 q = wt_v3_axpy(s, d, p);
        double ds = wt__target_next_interface(t, q, d);
        double e = fmin(s + ds, s_max);
        double mid = isfinite(e) ? 0.5 * (s + e) : s + fmax(1.0, s);
        int idx = wt__target_material_index_at(t, wt_v3_axpy(mid, d, p));
        if (*n == cap) return WT_ETOOBIG;
        seg[(*n)++] = (wt_target_segment){s, e, idx};
        s = e;
    }
    return WT_OK;
}

double wt__target_entry_distance(const wt_target *t, wt_vec3 p, wt_vec3 d)
{
    double a = -INFINITY, b = INFINITY;
    if (t->kind == WT_TARGET_LAYERS) { /* the convex hull: x >= 0 and face[0] <= n.p <= face[n] */
        double lo[2] = {0, t->face[0]}, hi[2] = {INFINITY, t->face[t->n_layers]};
        double dv[2] = {d.x, wt_v3_dot(t->n, d)}, pv[2] = {p.x, wt_v3_dot(t->n, p)};
        for (int k = 0; k < 2; k++) {
            if (dv[k] == 0) {
                if (!(pv[k] >= lo[k] && pv[k] <= hi[k])) return NAN;
                continue;
            }
            double t0 = (lo[k] - pv[k]) / dv[k], t1 = (hi[k] - pv[k]) / dv[k];
            a = fmax(a, fmin(t0, t1));
            b = fmin(b, fmax(t0, t1));
        }
        return a < b && isfinite(a) ? a : NAN;
    }
    if (t->kind == WT_TARGET_LEFT_VENTRICLE) { /* the outer spheroid below the base plane (convex) */
        wt_vec3 q = wt_v3_sub(p, t->lv_c);
        double r[2];
        double A = (d.x * d.x + d.y * d.y) * t->ia2[2] + d.z * d.z * t->ic2[2];
        double B = (q.x * d.x + q.y * d.y) * t->ia2[2] + q.z * d.z * t->ic2[2];
        double C = (q.x * q.x + q.y * q.y) * t->ia2[2] + q.z * q.z * t->ic2[2] - 1;
        if (quad_roots(A, B, C, r) != 2) return NAN;
        a = r[0];
        b = r[1];
        if (d.z != 0) {
            double sp = (t->h - q.z) / d.z;
            if (d.z > 0)
                b = fmin(b, sp);
            else
                a = fmax(a, sp);
        } else if (q.z > t->h) {
            return NAN;
        }
        return a < b ? a : NAN;
    }
    /* voxels: walk from the grid's entry to the first cell of material */
    wt_vec3 lo, hi;
    wt__target_bounds(t, &lo, &hi);
    if (!box_clip(lo, hi, p, d, &a, &b)) return NAN;
    double s = a;
    while (s < b) {
        wt_vec3 q = wt_v3_axpy(s, d, p);
        double ds = wt__target_next_interface(t, q, d);
        if (!isfinite(ds)) return NAN;
        double e = s + ds;
        int idx = wt__target_material_index_at(t, wt_v3_axpy(0.5 * (s + fmin(e, b)), d, p));
        if (idx >= 0) return s;
        s = e;
    }
    return NAN;
}

void wt__target_bounds(const wt_target *t, wt_vec3 *lo, wt_vec3 *hi)
{
    if (t->kind == WT_TARGET_LEFT_VENTRICLE) {
        double a = t->a[2];
        *lo = wt_v3(t->lv_c.x - a, -a, t->lv_c.z - t->c[2]);
        *hi = wt_v3(t->lv_c.x + a, a, t->lv_c.z + t->h);
    } else if (t->kind == WT_TARGET_VOXELS) {
        *lo = t->o;
        *hi = wt_v3(t->o.x + (double)t->dim[0] * t->sp[0], t->o.y + (double)t->dim[1] * t->sp[1],
                    t->o.z + (double)t->dim[2] * t->sp[2]);
    } else {
        *lo = wt_v3(0, -INFINITY, -INFINITY);
        *hi = wt_v3(INFINITY, INFINITY, INFINITY);
        /* a stack along +x bounds x on both sides */
        if (t->n.x == 1) {
            lo->x = fmax(0.0, t->face[0]);
            hi->x = t->face[t->n_layers];
        }
    }
}

/* ---- construction ------------------------------------------------------------------------ */

static void set_region(region *r, const wt_material *m, const char *name, double volume)
{
    r->material = *m;
    snprintf(r->name, sizeof r->name, "%s", name);
    r->volume = volume;
}

static double incl_volume(const wt_inclusion_spec *k)
{
    if (k->shape == WT_INCLUSION_CYLINDER) return M_PI * k->semi[0] * k->semi[1] * 2.0 * k->semi[2];
    return 4.0 / 3.0 * M_PI * k->semi[0] * k->semi[1] * k->semi[2];
}

static wt_status build_layers(wt_target *t, const wt_target_spec *spec, wt_error *err)
{
    if (spec->n_layers == 0 || spec->n_layers > WT_MAX_LAYERS)
        return wt_error_set(err, WT_EINVAL, "/target/layers", "a target needs 1 to %d layers", WT_MAX_LAYERS);
    if (spec->n_inclusions > WT_MAX_INCLUSIONS)
        return wt_error_set(err, WT_EINVAL, "/target/inclusions", "at most %d inclusions", WT_MAX_INCLUSIONS);
    wt_vec3 n = wt_v3(spec->stack_direction[0], spec->stack_direction[1], spec->stack_direction[2]);
    if (n.x == 0 && n.y == 0 && n.z == 0) n.x = 1; /* a spec built by hand (zeroed): the classic stack along x */
    if (!(fabs(wt_v3_norm(n) - 1) < 1e-9) || !(n.x >= 0))
        return wt_error_set(err, WT_EINVAL, "/target/stack_direction", "must be a unit vector with x >= 0");
    t->n = n;
    t->n_layers = spec->n_layers;
    t->n_incl = spec->n_inclusions;
    t->n_regions = spec->n_layers + spec->n_inclusions;
    t->regions = calloc(t->n_regions, sizeof *t->regions);
    if (!t->regions) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    t->face[0] = isfinite(spec->first_face) ? spec->first_face : 0.0;
    for (size_t i = 0; i < spec->n_layers; i++) {
        if (!(spec->layers[i].thickness > 0) || (i + 1 < spec->n_layers && !isfinite(spec->layers[i].thickness)))
            return wt_error_set(err, WT_EINVAL, "/target/layers", "layer %zu has no valid thickness", i);
        t->face[i + 1] = t->face[i] + spec->layers[i].thickness;
        char name[32];
        snprintf(name, sizeof name, "layers/%zu", i);
        set_region(&t->regions[i], &spec->layers[i].material, name, INFINITY); /* unbounded sideways */
    }
    t->inc_lo = wt_v3(INFINITY, INFINITY, INFINITY);
    t->inc_hi = wt_v3(-INFINITY, -INFINITY, -INFINITY);
    for (size_t k = 0; k < spec->n_inclusions; k++) {
        const wt_inclusion_spec *s = &spec->inclusions[k];
        incl *c = &t->inc[k];
        c->shape = s->shape;
        c->c = wt_v3(s->center[0], s->center[1], s->center[2]);
        for (int a = 0; a < 3; a++) {
            c->ax[a] = wt_v3(s->axes[a][0], s->axes[a][1], s->axes[a][2]);
            if (!(s->semi[a] > 0)) return wt_error_set(err, WT_EINVAL, "/target/inclusions", "inclusion %zu is degenerate", k);
            c->semi[a] = s->semi[a];
            c->inv[a] = 1.0 / s->semi[a];
        }
        double rb = c->shape == WT_INCLUSION_CYLINDER ? hypot(fmax(c->semi[0], c->semi[1]), c->semi[2])
                                                      : fmax(c->semi[0], fmax(c->semi[1], c->semi[2]));
        rb *= 1.0 + 1e-12;
        c->r_bound2 = rb * rb;
        t->inc_lo = wt_v3(fmin(t->inc_lo.x, c->c.x - rb), fmin(t->inc_lo.y, c->c.y - rb), fmin(t->inc_lo.z, c->c.z - rb));
        t->inc_hi = wt_v3(fmax(t->inc_hi.x, c->c.x + rb), fmax(t->inc_hi.y, c->c.y + rb), fmax(t->inc_hi.z, c->c.z + rb));
        char name[32];
        snprintf(name, sizeof name, "inclusions/%zu", k);
        set_region(&t->regions[spec->n_layers + k], &s->material, name, incl_volume(s));
    }
    return WT_OK;
}

static wt_status build_lv(wt_target *t, const wt_lv_spec *lv, wt_error *err)
{
    double ac = 0.5 * lv->cavity_diameter, cc = lv->cavity_length / (1.0 + lv->truncation);
    t->a[0] = ac;
    t->c[0] = cc;
    t->a[1] = ac + lv->wall_thickness;
    t->c[1] = cc + lv->apex_thickness;
    t->a[2] = t->a[1] + lv->pericardium_thickness;
    t->c[2] = t->c[1] + lv->pericardium_thickness;
    t->h = lv->truncation * cc;
    if (!(ac > 0) || !(cc > 0) || !(lv->wall_thickness > 0) || !(lv->apex_thickness > 0) ||
        !(lv->pericardium_thickness >= 0) || !(lv->truncation >= 0 && lv->truncation < 1) ||
        !(lv->septum_angle > 0 && lv->septum_angle < 2 * M_PI) ||
        !(lv->impact_height > -t->c[2] && lv->impact_height < t->h))
        return wt_error_set(err, WT_EINVAL, "/target", "inconsistent left-ventricle dimensions");
    for (int k = 0; k < 3; k++) {
        t->ia2[k] = 1.0 / (t->a[k] * t->a[k]);
        t->ic2[k] = 1.0 / (t->c[k] * t->c[k]);
    }
    t->cos_hw = cos(0.5 * lv->septum_angle);
    t->sin_hw = sin(0.5 * lv->septum_angle);
    double zi = lv->impact_height;
    t->lv_c = wt_v3(t->a[2] * sqrt(1.0 - zi * zi * t->ic2[2]), 0, -zi);
    t->n_regions = 4;
    t->regions = calloc(4, sizeof *t->regions);
    if (!t->regions) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    double v0 = spheroid_cut_volume(t->a[0], t->c[0], t->h), v1 = spheroid_cut_volume(t->a[1], t->c[1], t->h),
           v2 = spheroid_cut_volume(t->a[2], t->c[2], t->h);
    double f = lv->septum_angle / (2 * M_PI);
    set_region(&t->regions[LV_PERICARDIUM], &lv->pericardium, "pericardium", v2 - v1);
    set_region(&t->regions[LV_FREE_WALL], &lv->myocardium, "free_wall", (1 - f) * (v1 - v0));
    set_region(&t->regions[LV_CAVITY], &lv->blood, "cavity", v0);
    set_region(&t->regions[LV_SEPTUM], &lv->septum, "septum", f * (v1 - v0));
    return WT_OK;
}

static wt_status build_voxels(wt_target *t, const wt_voxel_spec *v, wt_error *err)
{
    if (!v || !v->data || v->n_materials > 256)
        return wt_error_set(err, WT_EINVAL, "/target/voxels", "no voxel grid");
    size_t cells = 1;
    for (int a = 0; a < 3; a++) {
        if (v->dim[a] == 0 || !(v->spacing[a] > 0))
            return wt_error_set(err, WT_EINVAL, "/target/voxels", "degenerate grid");
        t->dim[a] = v->dim[a];
        t->sp[a] = v->spacing[a];
        t->isp[a] = 1.0 / v->spacing[a];
        cells *= v->dim[a];
    }
    if (cells > WT_MAX_VOXELS) return wt_error_set(err, WT_ETOOBIG, "/target/voxels/dimensions", "grid too large");
    t->o = wt_v3(v->origin[0], v->origin[1], v->origin[2]);
    t->data = malloc(cells);
    t->n_regions = v->n_materials;
    t->regions = calloc(v->n_materials ? v->n_materials : 1, sizeof *t->regions);
    if (!t->data || !t->regions) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    memcpy(t->data, v->data, cells);
    size_t count[256] = {0};
    for (size_t i = 0; i < cells; i++) count[t->data[i]]++;
    for (int i = 0; i < 256; i++) {
        int16_t s = v->slot_of[i];
        if (s >= (int)v->n_materials || s < -1) return wt_error_set(err, WT_EINVAL, "/target/voxels/materials", "bad table");
        t->lut[i] = s;
    }
    double cell = t->sp[0] * t->sp[1] * t->sp[2];
    for (size_t k = 0; k < v->n_materials; k++) {
        char name[32];
        snprintf(name, sizeof name, "voxels/%u", (unsigned)v->values[k]);
        set_region(&t->regions[k], &v->materials[k], name, (double)count[v->values[k]] * cell);
    }
    return WT_OK;
}

wt_status wt__target_create(const wt_target_spec *spec, wt_target **out, wt_error *err)
{
    *out = NULL;
    wt_target *t = calloc(1, sizeof *t);
    if (!t) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    t->kind = spec->kind;
    wt_status s;
    switch (spec->kind) {
    case WT_TARGET_LAYERS: s = build_layers(t, spec, err); break;
    case WT_TARGET_LEFT_VENTRICLE: s = build_lv(t, &spec->lv, err); break;
    case WT_TARGET_VOXELS: s = build_voxels(t, spec->voxels, err); break;
    default: s = wt_error_set(err, WT_EINVAL, "/target", "unknown target kind %d", (int)spec->kind);
    }
    if (s != WT_OK) {
        wt__target_free(t);
        return s;
    }
    *out = t;
    return WT_OK;
}

void wt__target_free(wt_target *t)
{
    if (!t) return;
    free(t->regions);
    free(t->data);
    free(t);
}

wt_target_kind wt__target_get_kind(const wt_target *t) { return t->kind; }

size_t wt__target_material_count(const wt_target *t) { return t->n_regions; }

const wt_material *wt__target_material(const wt_target *t, size_t i)
{
    return i < t->n_regions ? &t->regions[i].material : NULL;
}

const char *wt__target_region_name(const wt_target *t, size_t i) { return i < t->n_regions ? t->regions[i].name : NULL; }

double wt__target_region_volume(const wt_target *t, size_t i) { return i < t->n_regions ? t->regions[i].volume : NAN; }

int wt__target_ball_material(const wt_target *t, wt_vec3 c, double r)
{
    if (!(r >= 0) || !isfinite(c.x) || !isfinite(c.y) || !isfinite(c.z)) return -2;
    return wt__target_clearance(t, c) > r ? wt__target_material_index_at(t, c) : -2;
}
