/* study_design.c - the designs that draw a study's members, each member from the seed and its
 * index alone.
 *
 * grid: the cross product of the variables' values, the last variable varying fastest.
 * random: member i's uniforms from two gsl_rng_mt19937 streams seeded by splitmix64 of (seed, i)
 *   (the fractional part of their sum: 64 bits of seed a member, so members' streams do not
 *   collide as 32-bit seeds would past ~10^5 members).
 * lhs: Latin hypercube (McKay, Beckman and Conover 1979): variable j's stratum of member i is
 *   pi_j(i), pi_j a pseudo-random permutation of 0..N-1 keyed by (seed, j) (a Feistel network
 *   on the next power of two with cycle walking, so no permutation is stored), and the point is
 *   uniform within it.
 * sobol: the Sobol' sequence of GSL (gsl_qrng_sobol). GSL's points are unscrambled (the same
 *   for every seed), so by default each is randomised by a random digital shift (Owen's
 *   "digital shift", L'Ecuyer and Lemieux 2002): coordinate d of a point, a 30-bit binary
 *   fraction k / 2^30, becomes ((k XOR s_d) + r_d) / 2^30 with s_d (30 bits) and r_d in [0, 1)
 *   from splitmix64 of (seed, d) - an XOR of the binary digits with an infinite random digit
 *   string. Every shifted point is uniform on the unit cube and the shifted sequence keeps the
 *   (t, s)-net structure, so seeds give independent replicates of the same low-discrepancy
 *   design and the spread of an estimate across seeds is an honest error bar. Member i is
 *   point i (the origin included: the first 2^m points stay a net). With "scramble": "none"
 *   the design is GSL's sequence itself, member i point i + 1 (the origin skipped).
 * saltelli: Saltelli's scheme (Saltelli et al. 2010) for first- and total-order indices: base
 *   point b of a 2d-dimensional Sobol' sequence gives A (first d) and B (last d); the d + 2
 *   members of block b are A, B and A with column j taken from B, j = 0..d-1.
 * A distribution maps its uniform through its inverse CDF; a variable with values takes them
 * in turn (member i: value i mod n); the calibration variable maps three uniforms to normals
 * and through a square root of the covariance, redrawing from the member's stream while a
 * coefficient would be negative (the positive part of the fit's normal).
 */
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_qrng.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "study_impl.h"

/* Uniforms are kept inside (0, 1), where every inverse CDF is finite. */
#define U_MIN 1e-300
#define U_MAX (1.0 - 1.1102230246251565e-16)
#define CAL_REDRAWS 10000

struct wt_study_cursor {
    const wt_study *s;
    size_t next;
    gsl_rng *r1, *r2;
    gsl_qrng *q;
    size_t q_points; /* points drawn from q so far: c->raw is point q_points (0: the origin) */
    unsigned shift[2 * WT_SOBOL_MAX_DIM]; /* the digital shift: 30 bits and the fraction below them */
    double shift_lo[2 * WT_SOBOL_MAX_DIM];
    double raw[2 * WT_SOBOL_MAX_DIM]; /* GSL's own last point */
    double *point;   /* the last point (n_dims, or 2 n_dims for saltelli) */
};

unsigned long long wt__study_mix(unsigned long long x)
{
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

static double triangular_quantile(double a, double m, double b, double u)
{
    double fm = (m - a) / (b - a);
    return u < fm ? a + sqrt(u * (b - a) * (m - a)) : b - sqrt((1 - u) * (b - a) * (b - m));
}

double wt__dist_quantile(const wt_dist *d, double u)
{
    switch (d->kind) {
    case WT_DIST_UNIFORM: return d->a + u * (d->b - d->a);
    case WT_DIST_NORMAL: return d->a + d->b * gsl_cdf_ugaussian_Pinv(u);
    case WT_DIST_LOGNORMAL: return exp(d->a + d->b * gsl_cdf_ugaussian_Pinv(u));
    case WT_DIST_TRUNCNORMAL: {
        double plo = isfinite(d->c) ? gsl_cdf_ugaussian_P((d->c - d->a) / d->b) : 0.0;
        double phi = isfinite(d->d) ? gsl_cdf_ugaussian_P((d->d - d->a) / d->b) : 1.0;
        double x = d->a + d->b * gsl_cdf_ugaussian_Pinv(plo + u * (phi - plo));
        return fmin(fmax(x, d->c), d->d); /* far tails: keep round-off inside [low, high] */
    }
    case WT_DIST_TRIANGULAR: return triangular_quantile(d->a, d->b, d->c, u);
    case WT_DIST_DISCRETE: {
        size_t lo = 0, hi = d->n_values - 1;
        while (lo < hi) {
            size_t mid = (lo + hi) / 2;
            if (d->cum[mid] < u) lo = mid + 1;
            else hi = mid;
        }
        return d->values[lo];
    }
    }
    return NAN;
}

/* Member i's two generators (seeded here). */
static void seed_member(const wt_study *s, size_t i, gsl_rng *r1, gsl_rng *r2)
{
    unsigned long long key = wt__study_mix(((unsigned long long)s->seed << 32) ^ wt__study_mix(i));
    gsl_rng_set(r1, (unsigned long)(key & 0xffffffffULL));
    gsl_rng_set(r2, (unsigned long)(key >> 32));
}

static double member_uniform(gsl_rng *r1, gsl_rng *r2)
{
    double u = gsl_rng_uniform(r1) + gsl_rng_uniform(r2);
    u -= floor(u);
    return fmin(fmax(u, U_MIN), U_MAX);
}

/* pi(x): a keyed permutation of 0..n-1 (Feistel rounds on 2h bits, cycle walking). */
static size_t permute(size_t x, size_t n, unsigned long long key)
{
    unsigned h = 1;
    while ((1ULL << (2 * h)) < n) h++;
    unsigned long long mask = (1ULL << h) - 1;
    do {
        unsigned long long l = x >> h, r = x & mask;
        for (unsigned round = 0; round < 6; round++) {
            unsigned long long f = wt__study_mix(key ^ ((unsigned long long)round << 56) ^ r) & mask;
            unsigned long long t = r;
            r = l ^ f;
            l = t;
        }
        x = (size_t)((l << h) | r);
    } while (x >= n);
    return x;
}

static double lhs_uniform(const wt_study *s, size_t i, size_t dim, double u)
{
    unsigned long long key = wt__study_mix(wt__study_mix(s->seed) ^ (0x5bd1e995ULL * (dim + 1)));
    return fmin(fmax(((double)permute(i, s->samples, key) + u) / (double)s->samples, U_MIN), U_MAX);
}

static void calibration_inputs(const wt_study_var *v, const double *u, gsl_rng *r1, double *x)
{
    double z[3];
    for (int c = 0; c < 3; c++) z[c] = gsl_cdf_ugaussian_Pinv(u[c]);
    for (int tries = 0;; tries++) {
        int ok = 1;
        for (int a = 0; a < 3; a++) {
            x[a] = v->cal_mean[a];
            for (int c = 0; c < 3; c++) x[a] += v->cal_chol[a][c] * z[c];
            ok &= x[a] >= 0;
        }
        if (ok) return;
        if (tries == CAL_REDRAWS) break;
        for (int c = 0; c < 3; c++) z[c] = gsl_ran_ugaussian(r1);
    }
    for (int a = 0; a < 3; a++) x[a] = fmax(x[a], 0.0); /* a fit whose mean is at the bound */
}

/* Inputs of member i from its design uniforms u (n_dims; NULL for a grid). r1 seeded lazily. */
static void inputs_from_uniforms(const wt_study *s, size_t i, const double *u, gsl_rng *r1, gsl_rng *r2, int seeded,
                                 double *x)
{
    size_t rest = i;
    for (size_t jj = s->n_vars; jj-- > 0;) { /* grid digits: the last variable fastest */
        const wt_study_var *v = &s->vars[jj];
        double *xj = x + v->first_input;
        if (v->kind == WT_VAR_VALUES) {
            size_t n = v->n_values;
            xj[0] = v->values[s->design == WT_DESIGN_GRID ? rest % n : i % n];
            rest /= n;
        } else if (v->kind == WT_VAR_DISTRIBUTION) {
            xj[0] = wt__dist_quantile(&v->dist, u[v->first_dim]);
        } else {
            if (!seeded) seed_member(s, i, r1, r2);
            seeded = 1;
            calibration_inputs(v, u + v->first_dim, r1, xj);
        }
    }
}

void wt__study_saltelli_position(const wt_study *s, size_t i, size_t *block, size_t *k)
{
    *block = i / (s->n_dims + 2);
    *k = i % (s->n_dims + 2);
}

/* The uniforms of member i from the Saltelli base point (A then B). */
static void saltelli_uniforms(const wt_study *s, size_t k, const double *point, double *u)
{
    size_t d = s->n_dims;
    memcpy(u, point + (k == 1 ? d : 0), d * sizeof *u);
    if (k >= 2) u[k - 2] = point[d + k - 2];
}

wt_status wt_study_cursor_create(const wt_study *s, size_t first, wt_study_cursor **out)
{
    wt_study_cursor *c = calloc(1, sizeof *c);
    *out = NULL;
    if (!c) return WT_ENOMEM;
    c->s = s;
    c->next = first;
    c->r1 = gsl_rng_alloc(gsl_rng_mt19937);
    c->r2 = gsl_rng_alloc(gsl_rng_mt19937);
    size_t qdim = s->design == WT_DESIGN_SALTELLI ? 2 * s->n_dims : s->n_dims;
    c->point = calloc(qdim + 1, sizeof *c->point);
    if ((s->design == WT_DESIGN_SOBOL || s->design == WT_DESIGN_SALTELLI) && qdim > 0) c->q = gsl_qrng_alloc(gsl_qrng_sobol, (unsigned)qdim);
    for (size_t d = 0; s->scramble && d < qdim && d < 2 * WT_SOBOL_MAX_DIM; d++) {
        unsigned long long h = wt__study_mix(wt__study_mix((unsigned long long)s->seed ^ 0x5c7a3b1ed0c0ffeeULL) + d);
        c->shift[d] = (unsigned)(h >> 34);                          /* 30 bits */
        c->shift_lo[d] = (double)(h & ((1ULL << 34) - 1)) / 0x1p34; /* the digits below them */
    }
    if (!c->r1 || !c->r2 || !c->point || ((s->design == WT_DESIGN_SOBOL || s->design == WT_DESIGN_SALTELLI) && qdim > 0 && !c->q)) {
        wt_study_cursor_free(c);
        return WT_ENOMEM;
    }
    *out = c;
    return WT_OK;
}

void wt_study_cursor_free(wt_study_cursor *c)
{
    if (!c) return;
    gsl_rng_free(c->r1);
    gsl_rng_free(c->r2);
    if (c->q) gsl_qrng_free(c->q);
    free(c->point);
    free(c);
}

/* Holds point p of the Sobol' sequence in c->point (p = 0 is the origin, which GSL never
 * returns: its first point is p = 1, (1/2, ..., 1/2)), digitally shifted when the study is
 * scrambled; GSL's own point in c->raw. */
static void sobol_point(wt_study_cursor *c, size_t p)
{
    if (!c->s->scramble) p++; /* unscrambled: the origin is skipped */
    if (c->q_points > p) {
        gsl_qrng_init(c->q);
        c->q_points = 0;
    }
    if (p == 0) memset(c->raw, 0, sizeof c->raw);
    while (c->q_points < p) {
        gsl_qrng_get(c->q, c->raw);
        c->q_points++;
    }
    size_t qdim = c->s->design == WT_DESIGN_SALTELLI ? 2 * c->s->n_dims : c->s->n_dims;
    for (size_t d = 0; d < qdim; d++) {
        unsigned k = (unsigned)(c->raw[d] * 0x1p30); /* exact: GSL's points are multiples of 2^-30 */
        c->point[d] = c->s->scramble ? ((double)(k ^ c->shift[d]) + c->shift_lo[d]) / 0x1p30 : c->raw[d];
    }
}

static void cursor_member(wt_study_cursor *c, size_t i, double *x)
{
    const wt_study *s = c->s;
    double u[3 * WT_STUDY_MAX_VARS];
    int seeded = 0;
    if (s->design == WT_DESIGN_RANDOM || s->design == WT_DESIGN_LHS) {
        seed_member(s, i, c->r1, c->r2);
        seeded = 1;
        for (size_t d = 0; d < s->n_dims; d++) {
            u[d] = member_uniform(c->r1, c->r2);
            if (s->design == WT_DESIGN_LHS) u[d] = lhs_uniform(s, i, d, u[d]);
        }
    } else if (s->design == WT_DESIGN_SOBOL && c->q) {
        sobol_point(c, i);
        for (size_t d = 0; d < s->n_dims; d++) u[d] = fmin(fmax(c->point[d], U_MIN), U_MAX);
    } else if (s->design == WT_DESIGN_SALTELLI && c->q) {
        size_t b, k;
        wt__study_saltelli_position(s, i, &b, &k);
        sobol_point(c, b);
        saltelli_uniforms(s, k, c->point, u);
        for (size_t d = 0; d < s->n_dims; d++) u[d] = fmin(fmax(u[d], U_MIN), U_MAX);
    }
    inputs_from_uniforms(s, i, u, c->r1, c->r2, seeded, x);
}

int wt_study_cursor_next(wt_study_cursor *c, size_t *member, double *x)
{
    if (c->next >= c->s->size) return 0;
    *member = c->next;
    cursor_member(c, c->next++, x);
    return 1;
}

wt_status wt_study_member_inputs(const wt_study *s, size_t i, double *x)
{
    if (i >= s->size) return WT_ERANGE;
    wt_study_cursor *c;
    wt_status st = wt_study_cursor_create(s, i, &c);
    if (st != WT_OK) return st;
    cursor_member(c, i, x);
    wt_study_cursor_free(c);
    return WT_OK;
}
