/* traj6d.c - the rigid-body trajectory engine (see traj6d.h for the model).
 *
 * Implements the surface force law of seed Eq. (1-13) to (1-15) element by element, the
 * translation of Eq. (1-14) / (2-1a), Euler's equations (1-19) / (2-1b) with the full inertia
 * tensor of Eq. (1-16), the planar restriction of Eq. (2-2), and the orientation of Eq. (1-20) to
 * (1-24) carried as a unit quaternion; the state vector of Eq. (1-25), (1-26) becomes
 * [x(3), v(3), w(3), q(4), W], integrated with the Dormand-Prince 5(4) pair (dopri5.c, under
 * GSL's evolve) with error control scaled per state. The right-hand side is only piecewise
 * smooth - the ramp of the static term, elements crossing interfaces, each element's pressure
 * switching on as its normal velocity turns positive - so a fifth-order pair suits it: on the
 * tumbling wedge at rtol 1e-8 GSL's 8th-order Prince-Dormand pair needed 2.7 times the
 * evaluations of Runge-Kutta-Fehlberg 4(5), and Dormand-Prince 5(4) 10% fewer than RKF45 (kept
 * as opts.stepper = WT_STEPPER_RKF45) for the same depth and orientation. Events, checked after
 * every accepted step and located by bisection on the cubic Hermite interpolant of the step:
 * material crossings of the centre of mass, the turning point of the motion along the line of
 * flight (where the depth is reached), stop and exit. Output samples come from the same
 * interpolant (the last one is the exact final state).
 *
 * The element data are copied once into structure-of-arrays form with r = p - G and r x n
 * precomputed, in the order of a recursive bisection into clusters of at most 32 neighbouring
 * elements, each with a ball holding it. A right-hand side makes one ball query for the whole
 * body; when that ball lies in one material the law is summed over every element in one
 * branch-free vectorised loop (the static-term ramp and the v_n > 0 test as selects, GCC's
 * OpenMP SIMD directive, built for AVX-512, AVX2 and baseline x86-64). Otherwise one ball query
 * per cluster: clusters in one material (or air) take the same vectorised law, and only the
 * elements of clusters an interface may cut make material queries (calls into the target
 * module). Nothing is allocated in the right-hand side.
 */
#include "traj6d.h"
#include "dopri5.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "barrier.h"

const char *const wt__area_law_names[] = {"seed", "sphere_consistent", NULL};

void wt__traj_area_factors(wt_area_law law, double k[3])
{
    k[0] = 1.0;
    k[1] = law == WT_AREA_SPHERE_CONSISTENT ? 1.5 : 1.0;
    k[2] = law == WT_AREA_SPHERE_CONSISTENT ? 2.0 : 1.0;
}

void wt__traj_opts_default(wt_traj_opts *o)
{
    memset(o, 0, sizeof *o);
    o->dof = 6;
    o->force = WT_FORCE_SURFACE;
    o->area_law = WT_TRAJ_DEFAULT_AREA_LAW;
    o->beta_scaling = WT_BETA_BY_VISCOSITY;
    o->v_eps = WT_TRAJ_DEFAULT_V_EPS;
    o->rtol = WT_TRAJ_DEFAULT_RTOL;
    o->max_time = WT_TRAJ_DEFAULT_MAX_TIME;
    o->stop_speed = 0.1;
    o->samples = 200;
    o->smooth_interfaces = 1;
}

void wt__traj_rigid_of_body(const wt_body *b, wt_traj_rigid *out)
{
    memset(out, 0, sizeof *out);
    out->mass = wt__body_mass(b);
    out->com = wt__body_center_of_mass(b);
    wt__body_inertia(b, out->inertia);
    out->n_els = wt__body_elements(b, &out->els);
    out->n_extra = wt__body_key_points(b, &out->extra_points);
    out->presented_diameter = wt__body_presented_diameter(b);
    out->body = b;
}

#define NY 14 /* x(3) v(3) w(3) q(4) W */

/* Pressure coefficients of one material: p = a s(v_n) + b v_n + g v_n^2 (Pa, Pa s/m, Pa s2/m2)
 * for the surface law; per unit body mass (m/s2, 1/s, 1/m) for the point law. */
typedef struct coef3 {
    double a, b, g;
} coef3;

typedef struct engine {
    const wt_target *tg;
    int dof;
    wt_traj_force force;
    double mass, inv_veps;
    double I[3][3], Iinv[3][3];
    size_t n;          /* surface elements */
    size_t n_pts;      /* n plus the extra points (contact, lead) */
    double *buf;       /* one allocation for the arrays below */
    double *rx, *ry, *rz, *nx, *ny, *nz, *cx, *cy, *cz, *area, *rho;
    int smooth;        /* partial immersion of elements cut by an interface */
    double *wp;        /* scratch of the right-hand side: per element, the pressure */
    /* Clusters: elements [cl_begin[k], cl_begin[k + 1]) lie within cl_r[k] of (cl_x, cl_y, cl_z)[k]
     * (body axes, about G; their discs included), so that one ball query settles a cluster. */
    size_t n_cl, *cl_begin;
    double *cl_x, *cl_y, *cl_z, *cl_r;
    size_t n_mat;
    coef3 *cs;         /* surface law, per material */
    coef3 *cp;         /* point law, per material */
    wt_vec3 dir;       /* line of flight */
    double r_max;      /* largest |r| */
    double r_ball;     /* radius about G holding every element's disc */
    long rhs_evals;
} engine;

static double ramp(double u) { return u >= 1.0 ? 1.0 : u * u * (3.0 - 2.0 * u); }

/* Area fraction of the unit disc beyond a chord at distance u from its centre (u >= 0). */
static double disc_beyond(double u)
{
    if (!(u < 1.0)) return 0.0;
    if (u < 0) u = 0;
    return (acos(u) - u * sqrt(1.0 - u * u)) / M_PI;
}

static void quat_to_rot(const double *q, double R[3][3])
{
    double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    double s = n2 > 0 ? 2.0 / n2 : 0.0; /* normalises q on the fly */
    double w = q[0], x = q[1], y = q[2], z = q[3];
    R[0][0] = 1 - s * (y * y + z * z);
    R[0][1] = s * (x * y - w * z);
    R[0][2] = s * (x * z + w * y);
    R[1][0] = s * (x * y + w * z);
    R[1][1] = 1 - s * (x * x + z * z);
    R[1][2] = s * (y * z - w * x);
    R[2][0] = s * (x * z - w * y);
    R[2][1] = s * (y * z + w * x);
    R[2][2] = 1 - s * (x * x + y * y);
}

/* Shepperd's method: the unit quaternion of a rotation matrix. */
static void rot_to_quat(const double R[3][3], double *q)
{
    double tr = R[0][0] + R[1][1] + R[2][2];
    if (tr > 0) {
        double s = 2.0 * sqrt(1.0 + tr);
        q[0] = 0.25 * s;
        q[1] = (R[2][1] - R[1][2]) / s;
        q[2] = (R[0][2] - R[2][0]) / s;
        q[3] = (R[1][0] - R[0][1]) / s;
    } else if (R[0][0] > R[1][1] && R[0][0] > R[2][2]) {
        double s = 2.0 * sqrt(1.0 + R[0][0] - R[1][1] - R[2][2]);
        q[0] = (R[2][1] - R[1][2]) / s;
        q[1] = 0.25 * s;
        q[2] = (R[0][1] + R[1][0]) / s;
        q[3] = (R[0][2] + R[2][0]) / s;
    } else if (R[1][1] > R[2][2]) {
        double s = 2.0 * sqrt(1.0 + R[1][1] - R[0][0] - R[2][2]);
        q[0] = (R[0][2] - R[2][0]) / s;
        q[1] = (R[0][1] + R[1][0]) / s;
        q[2] = 0.25 * s;
        q[3] = (R[1][2] + R[2][1]) / s;
    } else {
        double s = 2.0 * sqrt(1.0 + R[2][2] - R[0][0] - R[1][1]);
        q[0] = (R[1][0] - R[0][1]) / s;
        q[1] = (R[0][2] + R[2][0]) / s;
        q[2] = (R[1][2] + R[2][1]) / s;
        q[3] = 0.25 * s;
    }
}

/* Inverse of a 3x3 matrix by cofactors; returns 0 when singular. */
static int inv3(const double A[3][3], double B[3][3])
{
    double c00 = A[1][1] * A[2][2] - A[1][2] * A[2][1], c01 = A[1][2] * A[2][0] - A[1][0] * A[2][2],
           c02 = A[1][0] * A[2][1] - A[1][1] * A[2][0];
    double det = A[0][0] * c00 + A[0][1] * c01 + A[0][2] * c02;
    if (!(fabs(det) > 0) || !isfinite(det)) return 0;
    double id = 1.0 / det;
    B[0][0] = c00 * id;
    B[1][0] = c01 * id;
    B[2][0] = c02 * id;
    B[0][1] = (A[0][2] * A[2][1] - A[0][1] * A[2][2]) * id;
    B[1][1] = (A[0][0] * A[2][2] - A[0][2] * A[2][0]) * id;
    B[2][1] = (A[0][1] * A[2][0] - A[0][0] * A[2][1]) * id;
    B[0][2] = (A[0][1] * A[1][2] - A[0][2] * A[1][1]) * id;
    B[1][2] = (A[0][2] * A[1][0] - A[0][0] * A[1][2]) * id;
    B[2][2] = (A[0][0] * A[1][1] - A[0][1] * A[1][0]) * id;
    return 1;
}

static wt_vec3 point_world(const engine *e, size_t i, wt_vec3 x, const double R[3][3])
{
    return wt_v3(x.x + R[0][0] * e->rx[i] + R[0][1] * e->ry[i] + R[0][2] * e->rz[i],
                 x.y + R[1][0] * e->rx[i] + R[1][1] * e->ry[i] + R[1][2] * e->rz[i],
                 x.z + R[2][0] * e->rx[i] + R[2][1] * e->ry[i] + R[2][2] * e->rz[i]);
}

/* The number of surface elements inside target material at state y. */
static size_t embedded_count(const engine *e, const double *y)
{
    double R[3][3];
    quat_to_rot(y + 9, R);
    wt_vec3 x = wt_v3(y[0], y[1], y[2]);
    size_t count = 0;
    int m_all = wt__target_ball_material(e->tg, x, e->r_ball);
    if (m_all >= -1) return m_all >= 0 ? e->n : 0;
    for (size_t i = 0; i < e->n; i++)
        if (wt__target_material_index_at(e->tg, point_world(e, i, x, R)) >= 0) count++;
    return count;
}

/* The element loops are built for AVX-512, AVX2 with FMA and baseline x86-64, the best of them
 * picked when the library loads (GCC function multiversioning); elsewhere the plain build. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define SIMD_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SIMD_CLONES
#endif

/* The pressure of the law (a, b, g) on an element advancing at v_n, zero for one receding
 * (v_n <= 0, and NaN): the ramp s(v_n / v_eps) and the sign test are written as selects that
 * compile to max / min, so that the element loops carry no branch and vectorise. */
static inline double law_pressure(double a, double b, double g, double vn, double inv_veps)
{
    double vp = vn > 0 ? vn : 0.0;
    double u = vp * inv_veps;
    u = u < 1.0 ? u : 1.0;
    return a * (u * u * (3.0 - 2.0 * u)) + vp * (b + vp * g);
}

static inline double coef_pressure(const coef3 *c, double vn, double inv_veps)
{
    return law_pressure(c->a, c->b, c->g, vn, inv_veps);
}

/* Normal velocity of element i: body-axes velocity vb of G plus w x r, dotted with n. */
#define ELEMENT_VN(i) (vb.x * nx[i] + vb.y * ny[i] + vb.z * nz[i] + w.x * cx[i] + w.y * cy[i] + w.z * cz[i])
/* Force (n) and moment (r x n) of pressure times area p on element i into the six sums. */
#define ACCUMULATE(p, i)                                                                         \
    (Fx += (p) * nx[i], Fy += (p) * ny[i], Fz += (p) * nz[i], Mx += (p) * cx[i], My += (p) * cy[i], Mz += (p) * cz[i])

/* The body wholly inside the material of c: the law summed over every element. out receives the
 * force (body axes) and the moment about G. */
SIMD_CLONES
static void pass_one_material(const engine *e, const coef3 *c, wt_vec3 vb, wt_vec3 w, double out[6])
{
    const double *restrict nx = e->nx, *restrict ny = e->ny, *restrict nz = e->nz;
    const double *restrict cx = e->cx, *restrict cy = e->cy, *restrict cz = e->cz, *restrict area = e->area;
    const double inv_veps = e->inv_veps, a = c->a, b = c->b, g = c->g;
    const size_t n = e->n;
    double Fx = 0, Fy = 0, Fz = 0, Mx = 0, My = 0, Mz = 0;
#pragma omp simd reduction(+ : Fx, Fy, Fz, Mx, My, Mz)
    for (size_t i = 0; i < n; i++) {
        double p = law_pressure(a, b, g, ELEMENT_VN(i), inv_veps) * area[i];
        ACCUMULATE(p, i);
    }
    out[0] = -Fx, out[1] = -Fy, out[2] = -Fz, out[3] = -Mx, out[4] = -My, out[5] = -Mz;
}

/* Pass 2 (material queries): the pressure on one advancing element at P, normal speed vn, disc
 * half-span ext. The element stands for a flat disc of its area, radius a; where an interface
 * cuts it, each side carries the law of its own material in proportion to its area (air, index
 * < 0, carries nothing). The interface is taken normal to the direction of flight vw (exact at
 * entry and for layers struck normally): the disc spans +-ext = +-a |vh x n| along vw, and a
 * chord at distance s along vw lies at u = s / ext from the disc's centre. Both ends of the span
 * in one material (no layer thinner than the span): no interface. */
static double element_pressure(const engine *e, wt_vec3 P, double vn, double ext, wt_vec3 vw)
{
    const wt_target *tg = e->tg;
    if (!(ext > 0)) {
        int m = wt__target_material_index_at(tg, P);
        return m >= 0 ? coef_pressure(&e->cs[m], vn, e->inv_veps) : 0.0;
    }
    int mf = wt__target_material_index_at(tg, wt_v3_axpy(ext, vw, P));
    int mb = wt__target_material_index_at(tg, wt_v3_axpy(-ext, vw, P));
    if (mf == mb) return mf >= 0 ? coef_pressure(&e->cs[mf], vn, e->inv_veps) : 0.0;
    int m = wt__target_material_index_at(tg, P);
    double gf = mf != m ? disc_beyond(wt__target_next_interface(tg, P, vw) / ext) : 0.0;
    double gb = mb != m ? disc_beyond(wt__target_next_interface(tg, P, wt_v3_scale(vw, -1.0)) / ext) : 0.0;
    double p = 0;
    if (m >= 0 && gf + gb < 1.0) p += (1.0 - gf - gb) * coef_pressure(&e->cs[m], vn, e->inv_veps);
    if (gf > 0 && mf >= 0) p += gf * coef_pressure(&e->cs[mf], vn, e->inv_veps);
    if (gb > 0 && mb >= 0) p += gb * coef_pressure(&e->cs[mb], vn, e->inv_veps);
    return p;
}

/* A cluster of elements [i0, i1) wholly in the material of c (or in air, c zero): the pressure
 * of each into e->wp. */
SIMD_CLONES
static void cluster_one_material(engine *e, size_t i0, size_t i1, const coef3 *c, wt_vec3 vb, wt_vec3 w)
{
    const double *restrict nx = e->nx, *restrict ny = e->ny, *restrict nz = e->nz;
    const double *restrict cx = e->cx, *restrict cy = e->cy, *restrict cz = e->cz;
    const double inv_veps = e->inv_veps, a = c->a, b = c->b, g = c->g;
    double *restrict wp = e->wp;
#pragma omp simd
    for (size_t i = i0; i < i1; i++) wp[i] = law_pressure(a, b, g, ELEMENT_VN(i), inv_veps);
}

/* A cluster that an interface may cut: per advancing element, its point in the target frame, the
 * half-span of its disc along the flight direction vh (body axes; 0 unless smooth) and the
 * material queries of element_pressure. A further per-element surface load belongs here, added
 * to e->wp[i] (and to cluster_one_material when it does not need the interface). */
static void cluster_mixed(engine *e, size_t i0, size_t i1, wt_vec3 x, const double R[3][3], wt_vec3 vb, wt_vec3 w,
                          wt_vec3 vh, wt_vec3 vw, int smooth)
{
    const double *restrict nx = e->nx, *restrict ny = e->ny, *restrict nz = e->nz;
    const double *restrict cx = e->cx, *restrict cy = e->cy, *restrict cz = e->cz;
    for (size_t i = i0; i < i1; i++) {
        double vn = ELEMENT_VN(i);
        e->wp[i] = 0;
        if (!(vn > 0)) continue;
        wt_vec3 P = point_world(e, i, x, R);
        double dn = vh.x * nx[i] + vh.y * ny[i] + vh.z * nz[i], t2 = 1.0 - dn * dn;
        double ext = smooth && t2 > 0 ? e->rho[i] * sqrt(t2) : 0.0;
        e->wp[i] = element_pressure(e, P, vn, ext, vw);
    }
}

/* The body across an interface: the pressure of every element (0 for the receding ones) into
 * e->wp, cluster by cluster, with material queries per element only in the clusters whose ball
 * an interface may cut. */
static void pass_pressures(engine *e, wt_vec3 x, const double R[3][3], wt_vec3 vb, wt_vec3 w, wt_vec3 vh,
                           wt_vec3 vw, int smooth)
{
    static const coef3 air = {0, 0, 0};
    for (size_t k = 0; k < e->n_cl; k++) {
        size_t i0 = e->cl_begin[k], i1 = e->cl_begin[k + 1];
        wt_vec3 c = wt_v3_add(x, wt_m3_apply(R, wt_v3(e->cl_x[k], e->cl_y[k], e->cl_z[k])));
        int m = wt__target_ball_material(e->tg, c, e->cl_r[k]);
        if (m >= -1)
            cluster_one_material(e, i0, i1, m >= 0 ? &e->cs[m] : &air, vb, w);
        else
            cluster_mixed(e, i0, i1, x, R, vb, w, vh, vw, smooth);
    }
}

/* Pass 3 (arithmetic only): the resultant of the pressures e->wp (as in pass_one_material). */
SIMD_CLONES
static void pass_sum(const engine *e, double out[6])
{
    const double *restrict nx = e->nx, *restrict ny = e->ny, *restrict nz = e->nz;
    const double *restrict cx = e->cx, *restrict cy = e->cy, *restrict cz = e->cz, *restrict area = e->area;
    const double *restrict wp = e->wp;
    const size_t n = e->n;
    double Fx = 0, Fy = 0, Fz = 0, Mx = 0, My = 0, Mz = 0;
#pragma omp simd reduction(+ : Fx, Fy, Fz, Mx, My, Mz)
    for (size_t i = 0; i < n; i++) {
        double p = wp[i] * area[i];
        ACCUMULATE(p, i);
    }
    out[0] = -Fx, out[1] = -Fy, out[2] = -Fz, out[3] = -Mx, out[4] = -My, out[5] = -Mz;
}

/* The point law: the 1-D law of the whole body for the material at its foremost point along v. */
static void resultant_point(const engine *e, const double *y, wt_vec3 *F, wt_vec3 *M, size_t *emb)
{
    double R[3][3];
    quat_to_rot(y + 9, R);
    wt_vec3 x = wt_v3(y[0], y[1], y[2]), v = wt_v3(y[3], y[4], y[5]);
    *M = wt_v3(0, 0, 0);
    *F = wt_v3(0, 0, 0);
    if (emb) *emb = 0;
    double sp = wt_v3_norm(v);
    if (!(sp > 0)) return;
    wt_vec3 dh = wt_v3_scale(v, 1.0 / sp), db = wt_m3_apply_t(R, dh);
    double lead = 0;
    for (size_t i = 0; i < e->n_pts; i++) {
        double s = e->rx[i] * db.x + e->ry[i] * db.y + e->rz[i] * db.z;
        if (s > lead) lead = s;
    }
    int m = wt__target_material_index_at(e->tg, wt_v3_axpy(lead, dh, x));
    if (m < 0 || (size_t)m >= e->n_mat) return;
    if (emb) *emb = 1;
    const coef3 *c = &e->cp[m];
    double acc = c->a * ramp(sp * e->inv_veps) + sp * (c->b + sp * c->g);
    *F = wt_v3_scale(dh, -e->mass * acc);
}

/* The resultant of the force law at state y: F in the target frame, M about G in body axes;
 * *emb (may be NULL) the elements inside material. The material queries are skipped while the
 * ball about G holding every element's disc lies in one material (or in air). No allocation. */
static void resultant(engine *e, const double *y, wt_vec3 *F, wt_vec3 *M, size_t *emb)
{
    if (e->force == WT_FORCE_POINT) {
        resultant_point(e, y, F, M, emb);
        return;
    }
    double R[3][3];
    quat_to_rot(y + 9, R);
    wt_vec3 x = wt_v3(y[0], y[1], y[2]), v = wt_v3(y[3], y[4], y[5]), w = wt_v3(y[6], y[7], y[8]);
    wt_vec3 vb = wt_m3_apply_t(R, v);
    double sp = wt_v3_norm(v), sum[6] = {0};
    int m_all = wt__target_ball_material(e->tg, x, e->r_ball);
    if (m_all >= 0) {
        pass_one_material(e, &e->cs[m_all], vb, w, sum);
    } else if (m_all != -1) {
        wt_vec3 vh = sp > 0 ? wt_v3_scale(vb, 1.0 / sp) : wt_v3(0, 0, 0); /* flight direction, body axes */
        wt_vec3 vw = sp > 0 ? wt_v3_scale(v, 1.0 / sp) : wt_v3(0, 0, 0);  /* and in the target frame */
        pass_pressures(e, x, R, vb, w, vh, vw, e->smooth && sp > 0);
        pass_sum(e, sum);
    }
    *F = wt_m3_apply(R, wt_v3(sum[0], sum[1], sum[2]));
    *M = wt_v3(sum[3], sum[4], sum[5]);
    if (emb) *emb = embedded_count(e, y);
}

/* The restricted resultant and the derivatives. */
static void derivs(engine *e, const double *y, double *dy, wt_vec3 *Fo, wt_vec3 *Mo, size_t *emb)
{
    wt_vec3 F, M;
    resultant(e, y, &F, &M, emb);
    wt_vec3 v = wt_v3(y[3], y[4], y[5]), w = wt_v3(y[6], y[7], y[8]);
    wt_vec3 dw;
    if (e->dof == 1) {
        F = wt_v3_scale(e->dir, wt_v3_dot(F, e->dir));
        M = wt_v3(0, 0, 0);
        dw = wt_v3(0, 0, 0);
    } else if (e->dof == 3) { /* Eq. (2-2): planar, rotation about z only */
        F.z = 0;
        M.x = M.y = 0;
        dw = wt_v3(0, 0, M.z / e->I[2][2]);
    } else { /* Eq. (1-19): I w' = M - w x (I w) */
        wt_vec3 H = wt_m3_apply(e->I, w);
        dw = wt_m3_apply(e->Iinv, wt_v3_sub(M, wt_v3_cross(w, H)));
    }
    double im = 1.0 / e->mass;
    dy[0] = v.x;
    dy[1] = v.y;
    dy[2] = v.z;
    dy[3] = F.x * im;
    dy[4] = F.y * im;
    dy[5] = F.z * im;
    dy[6] = dw.x;
    dy[7] = dw.y;
    dy[8] = dw.z;
    const double *q = y + 9;
    dy[9] = -0.5 * (q[1] * w.x + q[2] * w.y + q[3] * w.z);
    dy[10] = 0.5 * (q[0] * w.x + q[2] * w.z - q[3] * w.y);
    dy[11] = 0.5 * (q[0] * w.y + q[3] * w.x - q[1] * w.z);
    dy[12] = 0.5 * (q[0] * w.z + q[1] * w.y - q[2] * w.x);
    dy[13] = wt_v3_dot(F, v) + wt_v3_dot(M, w); /* power of the retarding forces */
    if (Fo) *Fo = F;
    if (Mo) *Mo = M;
}

static int rhs(double t, const double y[], double dydt[], void *params)
{
    (void)t;
    engine *e = params;
    e->rhs_evals++;
    derivs(e, y, dydt, NULL, NULL, NULL);
    return GSL_SUCCESS;
}

static void engine_free(engine *e)
{
    free(e->buf);
    free(e->cl_begin);
    free(e->cl_x); /* the four cluster arrays */
    free(e->cs);
    free(e->cp);
}

static wt_status check_opts(const wt_traj_opts *o, wt_error *err)
{
    if (o->dof != 1 && o->dof != 3 && o->dof != 6) return wt_error_set(err, WT_EINVAL, "/model/dof", "must be 1, 3 or 6");
    if (o->force != WT_FORCE_SURFACE && o->force != WT_FORCE_POINT)
        return wt_error_set(err, WT_EINVAL, "/model/method", "unknown force law");
    if ((unsigned)o->area_law >= WT_AREA_COUNT) return wt_error_set(err, WT_EINVAL, "/model/area_law", "unknown area law");
    if (!(o->v_eps > 0) || !isfinite(o->v_eps)) return wt_error_set(err, WT_ERANGE, "/model/v_eps", "must be > 0");
    if (o->stepper != WT_STEPPER_DOPRI5 && o->stepper != WT_STEPPER_RKF45)
        return wt_error_set(err, WT_EINVAL, "/model", "unknown Runge-Kutta pair");
    if (!(o->rtol > 0 && o->rtol < 1e-2)) return wt_error_set(err, WT_ERANGE, "/model/rtol", "must be in (0, 0.01)");
    if (!(o->max_time > 0) || !isfinite(o->max_time))
        return wt_error_set(err, WT_ERANGE, "/model/max_time", "must be > 0");
    if (!(o->stop_speed > 0)) return wt_error_set(err, WT_ERANGE, "/model/stop_speed", "must be > 0");
    if (o->samples < 2) return wt_error_set(err, WT_ERANGE, "/model/samples", "must be >= 2");
    return WT_OK;
}

/* Recursive coordinate bisection of the elements idx[0..n) about their median along the longest
 * extent, down to clusters of at most CLUSTER_SIZE; the cluster boundaries are appended to
 * begin[*n_begin] (offsets from base). */
#define CLUSTER_SIZE 32

typedef struct keyed {
    double key;
    size_t i;
} keyed;

/* Partially orders a[0..n) so that a[k] holds the k-th smallest key, none before it larger and
 * none after it smaller (Hoare's selection). */
static void select_kth(keyed *a, size_t n, size_t k)
{
    size_t lo = 0, hi = n - 1;
    while (lo < hi) {
        double pivot = a[lo + (hi - lo) / 2].key;
        size_t i = lo, j = hi;
        while (i <= j) {
            while (a[i].key < pivot) i++;
            while (a[j].key > pivot) j--;
            if (i <= j) {
                keyed t = a[i];
                a[i] = a[j], a[j] = t;
                i++;
                if (j == 0) break;
                j--;
            }
        }
        if (k <= j)
            hi = j;
        else if (k >= i)
            lo = i;
        else
            return;
    }
}

static void bisect(const wt_surface_element *els, size_t *idx, size_t n, size_t base, keyed *tmp, size_t *begin,
                   size_t *n_begin)
{
    if (n <= CLUSTER_SIZE) {
        begin[(*n_begin)++] = base;
        return;
    }
    wt_vec3 lo = els[idx[0]].p, hi = lo;
    for (size_t k = 1; k < n; k++) {
        wt_vec3 p = els[idx[k]].p;
        lo = wt_v3(fmin(lo.x, p.x), fmin(lo.y, p.y), fmin(lo.z, p.z));
        hi = wt_v3(fmax(hi.x, p.x), fmax(hi.y, p.y), fmax(hi.z, p.z));
    }
    wt_vec3 ext = wt_v3_sub(hi, lo);
    int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : ext.y >= ext.z ? 1 : 2;
    for (size_t k = 0; k < n; k++) {
        wt_vec3 p = els[idx[k]].p;
        tmp[k] = (keyed){axis == 0 ? p.x : axis == 1 ? p.y : p.z, idx[k]};
    }
    select_kth(tmp, n, n / 2);
    for (size_t k = 0; k < n; k++) idx[k] = tmp[k].i;
    bisect(els, idx, n / 2, base, tmp, begin, n_begin);
    bisect(els, idx + n / 2, n - n / 2, base + n / 2, tmp, begin, n_begin);
}

/* One point of the engine's arrays: element or extra point pt (normal n, area) at slot i. */
static void engine_put(engine *e, size_t i, wt_vec3 r, wt_vec3 n, double area)
{
    wt_vec3 c = wt_v3_cross(r, n);
    e->rx[i] = r.x, e->ry[i] = r.y, e->rz[i] = r.z;
    e->nx[i] = n.x, e->ny[i] = n.y, e->nz[i] = n.z;
    e->cx[i] = c.x, e->cy[i] = c.y, e->cz[i] = c.z;
    e->area[i] = area;
    e->rho[i] = sqrt(area / M_PI);
    double rr = wt_v3_norm(r);
    if (rr > e->r_max) e->r_max = rr;
    if (rr + e->rho[i] > e->r_ball) e->r_ball = rr + e->rho[i];
}

/* The element arrays in cluster order (the extra points after them) and each cluster's ball. */
static wt_status engine_layout(engine *e, const wt_traj_rigid *b)
{
    size_t n = b->n_els;
    size_t *idx = malloc((n ? n : 1) * sizeof *idx);
    keyed *tmp = malloc((n ? n : 1) * sizeof *tmp);
    e->cl_begin = malloc((n + 2) * sizeof *e->cl_begin);
    double *cl = malloc(4 * (n ? n : 1) * sizeof *cl);
    if (!idx || !tmp || !e->cl_begin || !cl) {
        free(idx), free(tmp), free(cl);
        return WT_ENOMEM;
    }
    for (size_t i = 0; i < n; i++) idx[i] = i;
    e->n_cl = 0;
    if (n) bisect(b->els, idx, n, 0, tmp, e->cl_begin, &e->n_cl);
    e->cl_begin[e->n_cl] = n;
    for (size_t i = 0; i < n; i++) engine_put(e, i, wt_v3_sub(b->els[idx[i]].p, b->com), b->els[idx[i]].n, b->els[idx[i]].area);
    for (size_t j = 0; j < b->n_extra; j++) engine_put(e, n + j, wt_v3_sub(b->extra_points[j], b->com), wt_v3(0, 0, 0), 0.0);
    free(idx), free(tmp);
    e->cl_x = cl, e->cl_y = cl + e->n_cl, e->cl_z = cl + 2 * e->n_cl, e->cl_r = cl + 3 * e->n_cl;
    for (size_t k = 0; k < e->n_cl; k++) {
        size_t i0 = e->cl_begin[k], i1 = e->cl_begin[k + 1];
        wt_vec3 c = wt_v3(0, 0, 0);
        for (size_t i = i0; i < i1; i++) c = wt_v3_add(c, wt_v3(e->rx[i], e->ry[i], e->rz[i]));
        c = wt_v3_scale(c, 1.0 / (double)(i1 - i0));
        double r = 0;
        for (size_t i = i0; i < i1; i++) r = fmax(r, wt_v3_norm(wt_v3_sub(wt_v3(e->rx[i], e->ry[i], e->rz[i]), c)) + e->rho[i]);
        e->cl_x[k] = c.x, e->cl_y[k] = c.y, e->cl_z[k] = c.z, e->cl_r[k] = r;
    }
    return WT_OK;
}

static wt_status engine_init(engine *e, const wt_traj_rigid *b, const wt_target *tg, const wt_retard_ref *ref,
                             const wt_material *ref_target, const wt_traj_opts *o, wt_error *err)
{
    memset(e, 0, sizeof *e);
    wt_status s = check_opts(o, err);
    if (s != WT_OK) return s;
    if (!(b->mass > 0) || !isfinite(b->mass)) return wt_error_set(err, WT_EINVAL, "/projectile", "body mass must be > 0");
    if (o->force == WT_FORCE_SURFACE && b->n_els == 0)
        return wt_error_set(err, WT_EINVAL, "/model/surface_elements", "the surface law needs surface elements");
    if (o->force == WT_FORCE_POINT && !(b->presented_diameter > 0))
        return wt_error_set(err, WT_EINVAL, "/projectile", "the point law needs the presented diameter");
    e->tg = tg;
    e->dof = o->dof;
    e->force = o->force;
    e->mass = b->mass;
    e->inv_veps = 1.0 / o->v_eps;
    e->smooth = o->smooth_interfaces;
    memcpy(e->I, b->inertia, sizeof e->I);
    if (!inv3(e->I, e->Iinv) && o->dof == 6)
        return wt_error_set(err, WT_EINVAL, "/projectile", "the inertia tensor is singular");
    if (o->dof == 3 && !(e->I[2][2] > 0)) return wt_error_set(err, WT_EINVAL, "/projectile", "I_zz must be > 0");
    e->n = b->n_els;
    e->n_pts = b->n_els + b->n_extra;
    e->buf = malloc(12 * (e->n_pts ? e->n_pts : 1) * sizeof *e->buf);
    e->n_mat = wt__target_material_count(tg);
    e->cs = calloc(e->n_mat ? e->n_mat : 1, sizeof *e->cs);
    e->cp = calloc(e->n_mat ? e->n_mat : 1, sizeof *e->cp);
    if (!e->buf || !e->cs || !e->cp) {
        engine_free(e);
        return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    }
    double *p = e->buf;
    size_t np = e->n_pts;
    e->rx = p, e->ry = p + np, e->rz = p + 2 * np, e->nx = p + 3 * np, e->ny = p + 4 * np, e->nz = p + 5 * np;
    e->cx = p + 6 * np, e->cy = p + 7 * np, e->cz = p + 8 * np, e->area = p + 9 * np, e->rho = p + 10 * np;
    e->wp = p + 11 * np;
    if (engine_layout(e, b) != WT_OK) {
        engine_free(e);
        return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    }
    if (!(e->r_max > 0)) {
        engine_free(e);
        return wt_error_set(err, WT_EINVAL, "/projectile", "the body has no surface points");
    }
    double k[3];
    wt__traj_area_factors(o->area_law, k);
    double s_r = 0.25 * M_PI * ref->diameter * ref->diameter, pref = ref->mass / s_r;
    for (size_t m = 0; m < e->n_mat; m++) {
        const wt_material *mat = wt__target_material(tg, m);
        wt_retard c;
        /* The reference's own mass and diameter: geometric factor 1, material ratios only. */
        s = wt__retard_scale(ref, ref_target, ref->mass, ref->diameter, mat, o->beta_scaling, &c, err);
        if (s == WT_OK)
            e->cs[m] = (coef3){pref * k[0] * c.alpha, pref * k[1] * c.beta, pref * k[2] * c.gamma};
        if (s == WT_OK && o->force == WT_FORCE_POINT) {
            s = wt__retard_scale(ref, ref_target, b->mass, b->presented_diameter, mat, o->beta_scaling, &c, err);
            e->cp[m] = (coef3){c.alpha, c.beta, c.gamma};
        }
        if (s == WT_OK && mat->barrier) { /* the membrane's failure pressure alone (barrier.h, B-1) */
            double pb = wt__barrier_pressure(mat);
            e->cs[m] = (coef3){k[0] * pb, 0, 0};
            e->cp[m] = (coef3){pb * 0.25 * M_PI * b->presented_diameter * b->presented_diameter / b->mass, 0, 0};
        }
        if (s != WT_OK) {
            engine_free(e);
            return s;
        }
    }
    return WT_OK;
}

wt_status wt__traj6d_resultant(const wt_traj_rigid *body, const wt_target *tg, const wt_retard_ref *ref,
                              const wt_material *ref_target, const wt_traj_opts *o, wt_vec3 x, wt_vec3 v, wt_vec3 w,
                              const double rot[3][3], wt_vec3 *force, wt_vec3 *moment, size_t *embedded,
                              wt_error *err)
{
    engine e;
    wt_status s = engine_init(&e, body, tg, ref, ref_target, o, err);
    if (s != WT_OK) return s;
    double y[NY] = {x.x, x.y, x.z, v.x, v.y, v.z, w.x, w.y, w.z};
    rot_to_quat(rot, y + 9);
    resultant(&e, y, force, moment, embedded);
    engine_free(&e);
    return WT_OK;
}

/* ---- the solve ---- */

typedef struct stored {
    double t, y[NY], f[NY]; /* state and its derivative after an accepted step */
} stored;

typedef struct solver {
    engine e;
    gsl_odeiv2_system sys;
    gsl_odeiv2_step *step;
    gsl_odeiv2_control *ctl;
    gsl_odeiv2_evolve *ev;
    stored *hist;
    size_t n_hist, cap_hist;
} solver;

static void solver_free(solver *s)
{
    if (s->ev) gsl_odeiv2_evolve_free(s->ev);
    if (s->ctl) gsl_odeiv2_control_free(s->ctl);
    if (s->step) gsl_odeiv2_step_free(s->step);
    free(s->hist);
    engine_free(&s->e);
}

static int hist_push(solver *s, double t, const double *y, const double *f)
{
    if (s->n_hist == s->cap_hist) {
        size_t nc = s->cap_hist ? 2 * s->cap_hist : 256;
        stored *nh = realloc(s->hist, nc * sizeof *nh);
        if (!nh) return 0;
        s->hist = nh;
        s->cap_hist = nc;
    }
    stored *h = &s->hist[s->n_hist++];
    h->t = t;
    memcpy(h->y, y, sizeof h->y);
    memcpy(h->f, f, sizeof h->f);
    return 1;
}

/* The state at a + tau within the step from a to b: cubic Hermite interpolation of the values and
 * derivatives at both ends (error O(h^4) inside a step the 8th-order method accepted; used for
 * event location and output samples, never fed back into the integration). */
static void interp(const stored *a, const stored *b, double tau, double *y)
{
    double h = b->t - a->t;
    if (!(h > 0)) {
        memcpy(y, a->y, NY * sizeof *y);
        return;
    }
    double u = tau / h;
    if (u < 0) u = 0;
    if (u > 1) u = 1;
    double u2 = u * u, u3 = u2 * u;
    double h00 = 2 * u3 - 3 * u2 + 1, h10 = (u3 - 2 * u2 + u) * h, h01 = -2 * u3 + 3 * u2, h11 = (u3 - u2) * h;
    for (int i = 0; i < NY; i++) y[i] = h00 * a->y[i] + h10 * a->f[i] + h01 * b->y[i] + h11 * b->f[i];
}

static int material_at_com(const engine *e, const double *y)
{
    return wt__target_material_index_at(e->tg, wt_v3(y[0], y[1], y[2]));
}

/* Bisection in the step from a to b for the first time where f(y) differs from its value at a.
 * Returns the offset from a->t; y_at receives the state there. */
typedef double (*event_fn)(const engine *e, const double *y, const void *arg);

static double locate(const engine *e, const stored *a, const stored *b, event_fn f, const void *arg, double *y_at)
{
    double lo = 0, hi = b->t - a->t, f0 = f(e, a->y, arg);
    double y[NY];
    memcpy(y_at, b->y, NY * sizeof *y_at);
    for (int it = 0; it < 60 && hi - lo > 1e-13 * (fabs(a->t) + (b->t - a->t)); it++) {
        double mid = 0.5 * (lo + hi);
        interp(a, b, mid, y);
        if (f(e, y, arg) == f0)
            lo = mid;
        else {
            hi = mid;
            memcpy(y_at, y, sizeof y);
        }
    }
    return hi;
}

static double ev_material(const engine *e, const double *y, const void *arg)
{
    (void)arg;
    return (double)material_at_com(e, y);
}

static double ev_forward(const engine *e, const double *y, const void *arg)
{
    (void)arg;
    return wt_v3_dot(wt_v3(y[3], y[4], y[5]), e->dir) > 0 ? 1.0 : 0.0;
}

static double kinetic(const engine *e, const double *y)
{
    wt_vec3 v = wt_v3(y[3], y[4], y[5]), w = wt_v3(y[6], y[7], y[8]);
    return 0.5 * e->mass * wt_v3_dot(v, v) + 0.5 * wt_v3_dot(w, wt_m3_apply(e->I, w));
}

static double depth_of(const wt_traj *tr, const double *y)
{
    return wt_v3_dot(wt_v3_sub(wt_v3(y[0], y[1], y[2]), tr->start), tr->direction);
}

/* The sample at state y, time t. */
static void make_sample(engine *e, double t, const double *y, wt_traj_sample *smp)
{
    double dy[NY];
    memset(smp, 0, sizeof *smp);
    smp->t = t;
    smp->x = wt_v3(y[0], y[1], y[2]);
    smp->v = wt_v3(y[3], y[4], y[5]);
    smp->omega = wt_v3(y[6], y[7], y[8]);
    quat_to_rot(y + 9, smp->rot);
    derivs(e, y, dy, &smp->force, &smp->moment, NULL);
    smp->work = y[13];
    smp->material = material_at_com(e, y);
    wt__traj_sample_set_yaw(smp);
}

/* Slides the body along the line of flight to its first contact with the target: returns the
 * centre of mass there. A line of flight that stays inside the target however far back it is
 * followed (a launch from within the target, e.g. along an interface) starts the body embedded,
 * its centre of mass at the launch point. */
static wt_status first_contact(const engine *e, const wt_traj_rigid *b, const wt_traj_launch *l, const double R[3][3],
                               wt_vec3 *com, wt_error *err)
{
    double back = 1.001 * e->r_max + 1e-9;
    /* The body's foremost point along the flight, relative to G (exact from the support function). */
    wt_vec3 fore = wt_v3(0, 0, 0);
    int has_fore = 0;
    if (b->body) {
        wt_vec3 pt;
        wt__body_support(b->body, wt_m3_apply_t(R, l->direction), &pt);
        fore = wt_m3_apply(R, wt_v3_sub(pt, b->com));
        has_fore = 1;
    }
    for (int tries = 0; tries < 24; tries++, back *= 2) {
        wt_vec3 c = wt_v3_axpy(-back, l->direction, l->point);
        int inside = 0;
        double best = INFINITY;
        for (size_t i = 0; i < e->n_pts && !inside; i++) {
            wt_vec3 p = point_world(e, i, c, R);
            if (wt__target_material_index_at(e->tg, p) >= 0)
                inside = 1;
            else {
                double d = wt__target_next_interface(e->tg, p, l->direction);
                if (d < best) best = d;
            }
        }
        if (has_fore && !inside) {
            wt_vec3 p = wt_v3_add(c, fore);
            if (wt__target_material_index_at(e->tg, p) >= 0)
                inside = 1;
            else {
                double d = wt__target_next_interface(e->tg, p, l->direction);
                if (d < best) best = d;
            }
        }
        if (inside) continue;
        if (!isfinite(best))
            return wt_error_set(err, WT_EINVAL, "/impact/point", "the line of flight never meets the target");
        *com = wt_v3_axpy(best, l->direction, c);
        return WT_OK;
    }
    *com = l->point;
    return WT_OK;
}

static wt_status open_crossing(wt_traj *tr, int mat, double t, double depth, double speed)
{
    if (mat < 0) return WT_OK;
    wt_traj_crossing c = {mat, t, t, depth, depth, speed, speed};
    return wt__traj_push_crossing(tr, &c);
}

static void close_crossing(wt_traj *tr, int mat, double t, double depth, double speed)
{
    if (mat < 0 || !tr->n_cross) return;
    wt_traj_crossing *c = &tr->cross[tr->n_cross - 1];
    c->t_out = t;
    c->depth_out = depth;
    c->v_out = speed;
}

/* The progress of one solve between steps. */
typedef struct flight {
    double t, h, ke0, depth_max, t_depth, drift, hmax_seen, speed0;
    long steps;
    int mat; /* material of the centre of mass */
    wt_vec3 c0;
} flight;

/* Checks the launch, places the body at first contact and fills the initial state y. */
static wt_status initial_state(engine *e, const wt_traj_rigid *body, const wt_traj_opts *o, const wt_traj_launch *l,
                               double *y, wt_vec3 *c0, wt_error *err)
{
    wt_vec3 d = wt_v3_unit(l->direction);
    e->dir = d;
    if (!(l->speed > 0) || !isfinite(l->speed)) return wt_error_set(err, WT_EINVAL, "/impact/velocity", "must be > 0");
    double R0[3][3];
    wt__traj_initial_rotation(d, l->yaw, R0);
    if (o->dof == 3 && (fabs(d.z) > 1e-12 || fabs(R0[2][2]) < 1 - 1e-12 || l->spin.x != 0 || l->spin.y != 0))
        return wt_error_set(err, WT_EINVAL, "/model/dof",
                            "3-DOF motion stays in the target x-y plane: direction must have z = 0 (and |y| < 0.9), "
                            "spin only about z");
    wt_traj_launch L = *l;
    L.direction = d;
    wt_status s = first_contact(e, body, &L, R0, c0, err);
    if (s != WT_OK) return s;
    wt_vec3 w0 = o->dof == 1 ? wt_v3(0, 0, 0) : l->spin;
    y[0] = c0->x, y[1] = c0->y, y[2] = c0->z;
    y[3] = l->speed * d.x, y[4] = l->speed * d.y, y[5] = l->speed * d.z;
    y[6] = w0.x, y[7] = w0.y, y[8] = w0.z;
    rot_to_quat(R0, y + 9);
    y[13] = 0;
    return WT_OK;
}

/* The stepper (opts.stepper) under error control scaled per state (lengths by the body's radius,
 * velocities by the impact speed, the work by the initial kinetic energy). */
static wt_status stepper_alloc(solver *S, const wt_traj_opts *o, double speed, double ke0, wt_error *err)
{
    engine *e = &S->e;
    double scale[NY];
    for (int i = 0; i < 3; i++) {
        scale[i] = e->r_max;
        scale[3 + i] = speed;
        scale[6 + i] = speed / e->r_max;
    }
    for (int i = 9; i < 13; i++) scale[i] = 1.0;
    scale[13] = ke0;
    S->sys = (gsl_odeiv2_system){rhs, NULL, NY, e};
    S->step = gsl_odeiv2_step_alloc(o->stepper == WT_STEPPER_RKF45 ? gsl_odeiv2_step_rkf45 : wt__step_dopri5(), NY);
    S->ctl = gsl_odeiv2_control_scaled_new(o->rtol, o->rtol, 1.0, 0.0, scale, NY);
    S->ev = gsl_odeiv2_evolve_alloc(NY);
    if (!S->step || !S->ctl || !S->ev) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    return WT_OK;
}

/* Events in the step just accepted (the last two stored states): the turning point of the motion
 * along the line of flight (the depth) and the material crossings of the centre of mass, several
 * in one step found in turn. */
static wt_status step_events(solver *S, flight *F, wt_traj *out, wt_error *err)
{
    engine *e = &S->e;
    const stored *A = &S->hist[S->n_hist - 2], *B = &S->hist[S->n_hist - 1];
    if (ev_forward(e, A->y, NULL) > 0 && ev_forward(e, B->y, NULL) == 0) {
        double yt[NY];
        double off = locate(e, A, B, ev_forward, NULL, yt);
        double dt_ = depth_of(out, yt);
        if (dt_ > F->depth_max) F->depth_max = dt_, F->t_depth = A->t + off;
    }
    double dep = depth_of(out, B->y);
    if (dep > F->depth_max) F->depth_max = dep, F->t_depth = B->t;
    int mat_now = material_at_com(e, B->y);
    stored a = *A;
    for (int guard = 0; mat_now != F->mat && guard < 64; guard++) {
        double yc[NY];
        double off = locate(e, &a, B, ev_material, NULL, yc);
        int m2 = material_at_com(e, yc);
        double tc = a.t + off, dc = depth_of(out, yc), vc = wt_v3_norm(wt_v3(yc[3], yc[4], yc[5]));
        close_crossing(out, F->mat, tc, dc, vc);
        if (open_crossing(out, m2, tc, dc, vc) != WT_OK) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
        F->mat = m2;
        /* Continue from the crossing: the interpolant restricted to [tc, t]. */
        double sub[NY];
        interp(A, B, tc - A->t, sub);
        a.t = tc;
        memcpy(a.y, sub, sizeof sub);
        rhs(tc, sub, a.f, e);
    }
    F->mat = mat_now;
    return WT_OK;
}

/* After the events of a step: 1 when the flight ends here (stopped, perforated, ricochet; out's
 * outcome set), 0 to go on; WT_ENOCONV past max_time. */
static int flight_ended(solver *S, const flight *F, const wt_traj_opts *o, const double *y, wt_traj *out,
                        wt_status *s, wt_error *err)
{
    engine *e = &S->e;
    wt_vec3 v = wt_v3(y[3], y[4], y[5]), w = wt_v3(y[6], y[7], y[8]);
    double sp = wt_v3_norm(v);
    if (sp + wt_v3_norm(w) * e->r_max < o->stop_speed) {
        out->outcome = WT_OUTCOME_STOPPED;
        return 1;
    }
    if (F->mat < 0) {
        double dy[NY];
        size_t emb;
        derivs(e, y, dy, NULL, NULL, &emb);
        if (emb == 0 && !isfinite(wt__target_next_interface(e->tg, wt_v3(y[0], y[1], y[2]), wt_v3_unit(v)))) {
            /* out through a far face (target material behind, against the line of flight) or
             * back through the face it entered (a ricochet, whatever the direction) */
            wt_vec3 back = wt_v3_scale(e->dir, -1.0);
            int behind = isfinite(wt__target_next_interface(e->tg, wt_v3(y[0], y[1], y[2]), back));
            out->outcome = behind ? WT_OUTCOME_PERFORATED : WT_OUTCOME_RICOCHET;
            out->exit_velocity = sp;
            return 1;
        }
    }
    if (F->t >= o->max_time) {
        *s = wt_error_set(err, WT_ENOCONV, "/model/max_time", "the body is still moving at %.3g m/s after max_time = %g s",
                          sp, o->max_time);
        return 1;
    }
    return 0;
}

/* Integrates from the initial state y to the end of the flight, keeping every accepted step. */
static wt_status integrate(solver *S, flight *F, const wt_traj_opts *o, double *y, wt_traj *out, wt_progress *pg)
{
    engine *e = &S->e;
    wt_error *err = wt_progress_error(pg);
    double f[NY];
    rhs(0, y, f, e);
    F->mat = material_at_com(e, y);
    if (open_crossing(out, F->mat, 0, 0, F->speed0) != WT_OK || !hist_push(S, F->t, y, f))
        return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    out->outcome = WT_OUTCOME_STOPPED;
    for (;;) {
        wt_status s = wt_progress_check(pg);
        if (s != WT_OK) return s;
        int gs = gsl_odeiv2_evolve_apply(S->ev, S->ctl, S->step, &S->sys, &F->t, o->max_time, &F->h, y);
        if (gs != GSL_SUCCESS)
            return wt_error_set(err, wt_status_from_gsl(gs), "", "the trajectory integrator failed at t = %g s: %s", F->t,
                                gsl_strerror(gs));
        F->steps++;
        if (!hist_push(S, F->t, y, S->ev->dydt_out)) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
        const stored *A = &S->hist[S->n_hist - 2], *B = &S->hist[S->n_hist - 1];
        if (B->t - A->t > F->hmax_seen) F->hmax_seen = B->t - A->t;
        double qn = sqrt(y[9] * y[9] + y[10] * y[10] + y[11] * y[11] + y[12] * y[12]);
        if (fabs(qn - 1) > F->drift) F->drift = fabs(qn - 1);
        if ((s = step_events(S, F, out, err)) != WT_OK) return s;
        if (flight_ended(S, F, o, y, out, &s, err)) return s;
        /* In air between parts of the target the force vanishes and the step would grow without
         * bound: no step travels more than the body's bounding radius. */
        double sp = wt_v3_norm(wt_v3(y[3], y[4], y[5]));
        double hcap = e->r_max / (sp > o->stop_speed ? sp : o->stop_speed);
        if (F->h > hcap) F->h = hcap;
        if ((F->steps & 15) == 0 && pg) wt_progress_report(pg, 1.0 - sp / F->speed0, "trajectory");
    }
}

/* Uniform samples in time, interpolated within the accepted steps (the last one exact), and the
 * largest yaw over them and over the accepted steps (while the body still moves at 1% of v0). */
static wt_status write_samples(solver *S, const flight *F, const wt_traj_opts *o, wt_traj *out)
{
    engine *e = &S->e;
    const double *yend = S->hist[S->n_hist - 1].y;
    size_t k = 0;
    double max_yaw = 0, t = F->t;
    for (long j = 0; j < o->samples; j++) {
        double tj = j == o->samples - 1 ? t : t * (double)j / (double)(o->samples - 1), ys[NY];
        while (k + 2 < S->n_hist && S->hist[k + 1].t <= tj) k++;
        if (j == o->samples - 1)
            memcpy(ys, yend, sizeof ys);
        else
            interp(&S->hist[k], &S->hist[k + 1 < S->n_hist ? k + 1 : k], tj - S->hist[k].t, ys);
        wt_traj_sample smp;
        make_sample(e, tj, ys, &smp);
        if (wt_v3_norm(smp.v) > 0.01 * F->speed0 && smp.yaw > max_yaw) max_yaw = smp.yaw;
        if (wt__traj_push(out, &smp) != WT_OK) return WT_ENOMEM;
    }
    for (size_t i = 0; i < S->n_hist; i++) {
        wt_traj_sample smp = {0};
        smp.v = wt_v3(S->hist[i].y[3], S->hist[i].y[4], S->hist[i].y[5]);
        quat_to_rot(S->hist[i].y + 9, smp.rot);
        wt__traj_sample_set_yaw(&smp);
        if (wt_v3_norm(smp.v) > 0.01 * F->speed0 && smp.yaw > max_yaw) max_yaw = smp.yaw;
    }
    out->max_yaw = max_yaw;
    return WT_OK;
}

/* The summary of a finished flight and the counters. */
static void write_summary(solver *S, const flight *F, wt_traj *out, wt_traj6d_stats *st, wt_progress *pg)
{
    engine *e = &S->e;
    const double *yend = S->hist[S->n_hist - 1].y;
    close_crossing(out, F->mat, F->t, depth_of(out, yend), wt_v3_norm(wt_v3(yend[3], yend[4], yend[5])));
    out->depth = F->depth_max;
    out->max_depth_time = F->t_depth;
    out->time = F->t;
    out->kinetic_energy_lost = F->ke0 - kinetic(e, yend);
    wt_vec3 off = wt_v3_sub(wt_v3(yend[0], yend[1], yend[2]), F->c0), d = out->direction;
    out->lateral_deviation = wt_v3_norm(wt_v3_axpy(-wt_v3_dot(off, d), d, off));
    out->ode_steps = F->steps;
    out->orientation_drift = F->drift;
    out->rhs_evals = e->rhs_evals;
    if (st) {
        st->steps = F->steps;
        st->rejected = (long)S->ev->failed_steps;
        st->rhs_evals = e->rhs_evals;
        st->quat_drift = F->drift;
        st->max_step = F->hmax_seen;
    }
    if (pg) {
        pg->ode_steps += F->steps;
        pg->rhs_evals += e->rhs_evals;
    }
}

wt_status wt__traj6d_solve(const wt_traj_rigid *body, const wt_target *tg, const wt_retard_ref *ref,
                          const wt_material *ref_target, const wt_traj_opts *o, const wt_traj_launch *l, wt_traj *out,
                          wt_traj6d_stats *st, wt_progress *pg)
{
    wt_error *err = wt_progress_error(pg);
    solver S;
    memset(&S, 0, sizeof S);
    wt_status s = engine_init(&S.e, body, tg, ref, ref_target, o, err);
    if (s != WT_OK) return s;
    flight F;
    memset(&F, 0, sizeof F);
    double y[NY];
    if ((s = initial_state(&S.e, body, o, l, y, &F.c0, err)) != WT_OK) goto done;
    F.ke0 = kinetic(&S.e, y);
    F.speed0 = l->speed;
    F.h = 1e-3 * S.e.r_max / l->speed;
    if ((s = stepper_alloc(&S, o, l->speed, F.ke0, err)) != WT_OK) goto done;
    wt__traj_clear(out);
    out->model = o->dof == 1 ? "1dof" : o->dof == 3 ? "3dof" : "6dof";
    out->direction = S.e.dir;
    out->entry_point = l->point;
    out->start = F.c0;
    out->key_points = body->extra_points;
    out->n_key_points = body->n_extra;
    out->body_com = body->com;
    if ((s = integrate(&S, &F, o, y, out, pg)) != WT_OK) goto done;
    write_summary(&S, &F, out, st, pg);
    if (write_samples(&S, &F, o, out) != WT_OK) s = wt_error_set(err, WT_ENOMEM, "", "out of memory");
done:
    solver_free(&S);
    return s;
}
