/* val_waves_axisym.c - the finite hollow cylinder (solver/waves/axisym*.c) against independent
 * methods and the seed (section 2.3.2, appendices E, F, K, L).
 *
 *  A. Eigenfrequencies: the roots of det M_e(omega) (B4) against a radial finite-element
 *     eigenproblem of the same wave number: values, and the FE count of eigenvalues below a
 *     level (no root missed).
 *  B. Appendix E statics: a displacement prescribed over the footprint; the overshoot of the
 *     footprint traction near its ends against the ring and term counts, beside the seed's
 *     1.5 (radial) and 1.7 (axial); the plateau of a long footprint against Lame.
 *  C. A pressure pulse on the footprint: convergence of the modal histories in the radial and
 *     axial mode counts, convergence of an explicit 2-D axisymmetric FE solution of the same
 *     cylinder (tests/validation/lib/fe_axisym.c) in its grid, and their agreement.
 *  D. The influence-coefficient method (prescribed radial velocity) against the FE solution
 *     with the footprint nodes prescribed: ring averages or centres, convergence in the rings.
 *  E. The time-delayed moving excitation (appendix L, Eq. 11) against the FE solution with the
 *     footprint nodes switched on at t = z / V_p (a moving pressure and a moving motion).
 *  F. The fall-off of the peak stresses with r beside the seed's r^-3/4 (appendix K).
 *  G. The trajectory coupling: a sphere's nose driving the wall, peak pressure against r and the
 *     tissue volume above 14 bar, with its convergence in the map grid.
 *  H. Viscoelastic tissue (the standard linear solid, appendix K section 2b) and a fixed outer
 *     surface: the modal solution (exact third-order modal equations) against the FE solution
 *     integrating the constitutive law, convergence in the FE grid (A also checks the fixed-outer
 *     roots against the radial FE eigenproblem).
 * --check runs reduced versions with stated tolerances; --doc DIR writes waves_axisym.md + SVG.
 */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "check.h"
#include "fe_axisym.h"
#include "vdoc.h"
#include "waves/axisym.h"

#define IN 0.0254
#define PSI 6894.757293168361
#define FPS 0.3048
#define RHO_TABLE (8.7e-5 * 4.4482216152605 / IN / (IN * IN * IN)) /* 8.7e-5 lbf s2/in4 */

static const wt_axisym_geom G = {0.25 * IN, 3 * IN, 4 * IN, 4.5e4 * PSI, 0.48, RHO_TABLE, 0};

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* ---- histories from either solver -------------------------------------------------------------- */

typedef struct hset {
    size_t nt, ns;
    const double *q[6]; /* u, w, srr, stt, szz, trz: [station * nt + i] */
    double seconds;
    wt_axisym_result *mr;
    fe_axi_result *fr;
} hset;

static void hset_free(hset *h)
{
    wt__axisym_result_free(h->mr);
    fe_axi_result_free(h->fr);
    memset(h, 0, sizeof *h);
}

/* Error of a against b: max over stations of max_t |a - b| over the station's peak of b, for
 * the displacements (eu) and, at the stations flagged in interior, for the stresses (es). */
static void herr(const hset *a, const hset *b, const int *interior, double *eu, double *es)
{
    *eu = *es = 0;
    size_t nt = a->nt < b->nt ? a->nt : b->nt;
    for (size_t s = 0; s < a->ns; s++) {
        double pu = 0, du = 0, ps = 0, ds = 0;
        for (size_t i = 0; i < nt; i++) {
            for (int q = 0; q < 6; q++) {
                double x = a->q[q][s * a->nt + i], y = b->q[q][s * b->nt + i];
                if (q < 2) {
                    pu = fmax(pu, fabs(y));
                    du = fmax(du, fabs(x - y));
                } else {
                    ps = fmax(ps, fabs(y));
                    ds = fmax(ds, fabs(x - y));
                }
            }
        }
        if (pu > 0) *eu = fmax(*eu, du / pu);
        if (interior[s] && ps > 0) *es = fmax(*es, ds / ps);
    }
}

typedef struct load {
    int problem, prescribed, velocity;
    size_t n;
    const double *t, *f;
    double amplitude, v_p, z_a, z_b, duration, dt;
    size_t ns;
    const double *sr, *sz;
} load;

/* The tissue and the outer surface of a run: NULL is the elastic cylinder of G, free outside. */
typedef struct variant {
    int outer_fixed, visco;
    double tau_s, tau_e;  /* s */
    wt_sls_method method; /* modal solver only: the FE solution integrates the constitutive law */
} variant;

static hset run_modal_v(const load *L, int M, int J, int rings, const variant *v)
{
    wt_axisym_spec s;
    memset(&s, 0, sizeof s);
    s.geom = G;
    if (v) {
        s.geom.outer_fixed = v->outer_fixed;
        s.viscoelastic = v->visco;
        s.tau_sigma = v->tau_s;
        s.tau_epsilon = v->tau_e;
        s.sls_method = v->method;
    }
    s.problem = L->problem;
    s.drive = L->prescribed ? WT_AXISYM_DISPLACEMENT : WT_AXISYM_TRACTION;
    s.z_a = L->z_a;
    s.z_b = L->z_b;
    s.n_rings = rings;
    s.n_axial = M;
    s.n_radial = J;
    s.n_history = L->n;
    s.hist_t = L->t;
    s.hist_f = L->f;
    s.amplitude = L->amplitude;
    s.history_is_velocity = L->velocity;
    s.v_p = L->v_p;
    s.dt = L->dt;
    s.duration = L->duration;
    s.n_stations = L->ns;
    s.st_r = L->sr;
    s.st_z = L->sz;
    hset h;
    memset(&h, 0, sizeof h);
    wt_progress pg;
    wt_progress_init(&pg);
    double t0 = now();
    if (wt__axisym_solve(&s, &h.mr, &pg) != WT_OK) {
        fprintf(stderr, "modal solve failed: %s\n", pg.err.message);
        exit(1);
    }
    h.seconds = now() - t0;
    h.nt = h.mr->n_t;
    h.ns = h.mr->n_stations;
    const double *q[6] = {h.mr->u, h.mr->w, h.mr->srr, h.mr->stt, h.mr->szz, h.mr->trz};
    memcpy(h.q, q, sizeof q);
    return h;
}

static hset run_modal(const load *L, int M, int J, int rings) { return run_modal_v(L, M, J, rings, NULL); }

/* N elements per inch: the footprint edges (1.5, 2.5 in; 0.1, 1.6 in) fall on grid lines */
static hset run_fe_v(const load *L, int N, const variant *v)
{
    fe_axi_spec s = {G.r_inner, G.r_outer, G.length, G.E, G.nu, G.density, L->problem, L->prescribed, L->z_a, L->z_b,
                     L->n, L->t, L->f, L->amplitude, L->velocity, L->v_p, (int)lround(2.75 * N), 4 * N, L->dt,
                     L->duration, 0, L->ns, L->sr, L->sz, v ? v->outer_fixed : 0, v ? v->visco : 0,
                     v ? v->tau_s : 0, v ? v->tau_e : 0};
    hset h;
    memset(&h, 0, sizeof h);
    double t0 = now();
    if (fe_axi_solve(&s, &h.fr) != 0) {
        fprintf(stderr, "FE solve failed\n");
        exit(1);
    }
    h.seconds = now() - t0;
    h.nt = h.fr->n_t;
    h.ns = L->ns;
    const double *q[6] = {h.fr->u, h.fr->w, h.fr->srr, h.fr->stt, h.fr->szz, h.fr->trz};
    memcpy(h.q, q, sizeof q);
    return h;
}

static hset run_fe(const load *L, int N) { return run_fe_v(L, N, NULL); }

/* ---- A. eigenfrequencies ----------------------------------------------------------------------- */

static void section_roots(vdoc *d)
{
    const int J = 20;
    int ms_check[] = {1, 13, 40}, n_check = 3;
    int ms_doc[48], n_doc = 0;
    for (int m = 1; m <= 40; m++) ms_doc[n_doc++] = m;
    ms_doc[n_doc++] = 60;
    ms_doc[n_doc++] = 80;
    const int *ms = d->md ? ms_doc : ms_check;
    int nm = d->md ? n_doc : n_check;
    vdoc_printf(d, "## Finite hollow cylinder, 3-D axisymmetric (seed section 2.3.2, appendices E, F, K, L)\n\n"
                   "Cylinder of Table A-1 (appendix E) / Table I (appendix K): E = 4.5e4 psi, rho = 8.7e-5 lbf s2/in4, "
                   "nu = 0.48, l = 4 in, r_p = 0.25 in, r_o = 3 in; c_d = %.4g in/s, c_s = %.4g in/s (seed 6.74e4, "
                   "1.322e4). Every number below comes from `tests/validation/val_waves_axisym.c`.\n\n",
                sqrt(G.E * (1 - G.nu) / ((1 + G.nu) * (1 - 2 * G.nu)) / G.density) / IN,
                sqrt(G.E / (2 * (1 + G.nu)) / G.density) / IN);
    vdoc_printf(d, "### A. Eigenfrequencies: det M_e = 0 against a radial finite-element eigenproblem\n\n"
                   "For each wave number k = m pi / l the lowest %d roots of the secular function (scan uniform in the "
                   "radial wave numbers, Brent, close-pair search) are compared with the eigenvalues of the same radial "
                   "problem discretised by 32 and 64 quartic Lagrange elements (upper bounds that converge from above). "
                   "`FE count` is the number of FE eigenvalues below the midpoint of roots %d and %d: equal to %d when no "
                   "root is missing. Problem 2 (axial) has exactly the same spectrum for m >= 1 (its radial problem "
                   "is problem 1's with w -> -w); the seed's Fig. 2 calls the two spectra almost identical.\n\n"
                   "| m | f_1 (Hz) | f_%d (Hz) | max rel diff Bessel - FE(64) | FE(32) -> FE(64) converging from above "
                   "| FE count |\n|---|---|---|---|---|---|\n",
                J, J, J + 1, J, J);
    double worst = 0;
    int all_count = 1, all_conv = 1;
    for (int i = 0; i < nm; i++) {
        int m = ms[i];
        double k = m * M_PI / G.length, om[32], fe1[64], fe2[64];
        if (wt__axisym_roots(&G, k, J + 1, 0, om, NULL, NULL) != WT_OK) exit(1);
        fe_axi_radial_eigen(G.r_inner, G.r_outer, G.E, G.nu, G.density, k, 32, 64, fe1);
        fe_axi_radial_eigen(G.r_inner, G.r_outer, G.E, G.nu, G.density, k, 64, 64, fe2);
        double w = 0;
        int conv = 1;
        for (int j = 0; j < J + 1; j++) {
            w = fmax(w, fabs(om[j] - fe2[j]) / om[j]);
            conv &= fe1[j] >= fe2[j] * (1 - 1e-12) && fe2[j] >= om[j] * (1 - 1e-11);
        }
        double level = 0.5 * (om[J - 1] + om[J]);
        int count = 0;
        for (int j = 0; j < 64; j++) count += fe2[j] < level;
        if (m <= 40) worst = fmax(worst, w); /* m = 80: its surface waves need a finer FE mesh */
        all_count &= count == J;
        all_conv &= conv;
        vdoc_printf(d, "| %d | %.2f | %.1f | %.1e | %s | %d |\n", m, om[0] / (2 * M_PI), om[J - 1] / (2 * M_PI), w,
                    conv ? "yes" : "no", count);
    }
    CHECK(worst < 2e-6, "A: m <= 40, %d roots each: Bessel roots = radial FE eigenfrequencies to %.1e", J, worst);
    CHECK(all_count, "A: FE eigenvalue counts equal the root counts (no root missed)");
    CHECK(all_conv, "A: FE eigenvalues converge to the roots from above");
    /* a fixed outer surface (u = w = 0 at r_o): the same comparison for a few wave numbers */
    vdoc_printf(d, "\nFixed outer surface (u = w = 0 at r_o), the same comparison:\n\n| m | f_1 (Hz) | f_%d (Hz) | max rel "
                   "diff Bessel - FE(64) | FE(32) -> FE(64) converging from above | FE count |\n|---|---|---|---|---|---|\n",
                J);
    wt_axisym_geom gf = G;
    gf.outer_fixed = 1;
    double worst_f = 0;
    int count_f = 1, conv_f = 1;
    const int ms_f[] = {1, 13, 40};
    for (int i = 0; i < 3; i++) {
        double k = ms_f[i] * M_PI / G.length, om[32], fe1[64], fe2[64];
        if (wt__axisym_roots(&gf, k, J + 1, 0, om, NULL, NULL) != WT_OK) exit(1);
        fe_axi_radial_eigen_bc(G.r_inner, G.r_outer, G.E, G.nu, G.density, k, 32, 64, 1, fe1);
        fe_axi_radial_eigen_bc(G.r_inner, G.r_outer, G.E, G.nu, G.density, k, 64, 64, 1, fe2);
        double w = 0;
        int conv = 1, count = 0;
        for (int j = 0; j < J + 1; j++) {
            w = fmax(w, fabs(om[j] - fe2[j]) / om[j]);
            conv &= fe1[j] >= fe2[j] * (1 - 1e-12) && fe2[j] >= om[j] * (1 - 1e-11);
        }
        for (int j = 0; j < 64; j++) count += fe2[j] < 0.5 * (om[J - 1] + om[J]);
        worst_f = fmax(worst_f, w);
        count_f &= count == J;
        conv_f &= conv;
        vdoc_printf(d, "| %d | %.2f | %.1f | %.1e | %s | %d |\n", ms_f[i], om[0] / (2 * M_PI), om[J - 1] / (2 * M_PI), w,
                    conv ? "yes" : "no", count);
    }
    CHECK(worst_f < 2e-6 && count_f && conv_f,
          "A: fixed outer surface, m = 1, 13, 40: roots = radial FE eigenfrequencies to %.1e, none missed, FE from above",
          worst_f);
    vdoc_printf(d, "\nLargest relative difference for m <= 40: %.1e (FE discretisation: it falls with the mesh; at "
                   "m = 60, 80 the two surface waves, confined within ~0.3 mm of the surfaces, need a finer FE mesh "
                   "than 64 elements, hence the larger difference there). For m = 800 the "
                   "unit test checks that the two Rayleigh-like surface waves (inner and outer surface, 0.9528 and "
                   "0.9532 k c_s) and the roots crowded within 1e-5 of the shear cut-off are found identically with 1, 8 "
                   "and 32 scan points per half wave.\n\n",
                worst);
}

/* ---- B. statics -------------------------------------------------------------------------------- */

/* Static influence matrix of n rings (drive component at the ring centres per unit traction),
 * M terms; solves for the tractions that give a unit drive at every centre. */
static void static_prescribed(const wt_axisym_geom *g, wt_axisym_problem pb, double za, double zb, int n, int M,
                              double *P)
{
    double *U = calloc((size_t)n * n, sizeof *U), *z1 = malloc(n * sizeof *z1), *z2 = malloc(n * sizeof *z2);
    for (int k = 0; k < n; k++) {
        z1[k] = za + (zb - za) * k / n;
        z2[k] = za + (zb - za) * (k + 1) / n;
    }
    for (int m = 1; m <= M; m++) {
        double kz = m * M_PI / g->length, coef[4], f[6];
        wt__axisym_static_coef(g, kz, pb, coef);
        wt__axisym_static_radial(g, kz, coef, g->r_inner, f);
        double dr = pb == WT_AXISYM_RADIAL ? f[0] : -f[1];
        for (int k = 0; k < n; k++) {
            double fk = 2 * (cos(kz * z1[k]) - cos(kz * z2[k])) / (kz * g->length);
            for (int l = 0; l < n; l++) U[l * n + k] += fk * dr * sin(kz * 0.5 * (z1[l] + z2[l]));
        }
    }
    /* Gaussian elimination with partial pivoting (n <= 128) */
    for (int k = 0; k < n; k++) P[k] = 1.0;
    for (int c = 0; c < n; c++) {
        int piv = c;
        for (int r = c + 1; r < n; r++)
            if (fabs(U[r * n + c]) > fabs(U[piv * n + c])) piv = r;
        for (int j = 0; j < n; j++) {
            double t = U[c * n + j]; U[c * n + j] = U[piv * n + j]; U[piv * n + j] = t;
        }
        double t = P[c]; P[c] = P[piv]; P[piv] = t;
        for (int r = c + 1; r < n; r++) {
            double f = U[r * n + c] / U[c * n + c];
            for (int j = c; j < n; j++) U[r * n + j] -= f * U[c * n + j];
            P[r] -= f * P[c];
        }
    }
    for (int r = n - 1; r >= 0; r--) {
        double s = P[r];
        for (int j = r + 1; j < n; j++) s -= U[r * n + j] * P[j];
        P[r] = s / U[r * n + r];
    }
    free(U);
    free(z1);
    free(z2);
}

static double mid_value(const double *P, int n) { return n % 2 ? P[n / 2] : 0.5 * (P[n / 2 - 1] + P[n / 2]); }

static void section_statics(vdoc *d)
{
    int rings_doc[] = {4, 8, 16, 32, 64}, terms_doc[] = {40, 100, 400, 1600};
    int rings_chk[] = {8, 32}, terms_chk[] = {100, 400};
    const int *rings = d->md ? rings_doc : rings_chk, *terms = d->md ? terms_doc : terms_chk;
    int nr = d->md ? 5 : 2, nt = d->md ? 4 : 2;
    vdoc_printf(d, "### B. Appendix E statics: a displacement prescribed over the footprint\n\n"
                   "Unit radial (problem 1) or axial (problem 2) displacement on 1.5 in <= z <= 2.5 in (Eq. A8a, A8b), "
                   "the rest of the inner surface free. The footprint is divided into n rings of uniform traction whose "
                   "intensities make the static displacement (series A3 / A10 to M terms) equal 1 at every ring centre "
                   "(the static form of Eq. 2-26). Tabulated: traction of the end ring over that of the middle of the "
                   "footprint (the seed: sigma_rr rises near z_a, z_b to 1.5 times its plateau for the radial case, 1.7 "
                   "for the axial one, where the footprint traction is tau_rz, since sigma_rr(r_p) = 0 in problem 2).\n\n");
    double last_r = 0, last_a = 0, r8 = 0;
    for (int pb = 1; pb <= 2; pb++) {
        vdoc_printf(d, "%s, end / middle traction:\n\n| rings \\\\ terms M |", pb == 1 ? "Radial" : "Axial");
        for (int j = 0; j < nt; j++) vdoc_printf(d, " %d |", terms[j]);
        vdoc_printf(d, "\n|---|");
        for (int j = 0; j < nt; j++) vdoc_printf(d, "---|");
        vdoc_printf(d, "\n");
        for (int i = 0; i < nr; i++) {
            vdoc_printf(d, "| %d |", rings[i]);
            for (int j = 0; j < nt; j++) {
                if (terms[j] < 8 * rings[i]) { /* the series cannot resolve rings that narrow */
                    vdoc_printf(d, " (unresolved) |");
                    continue;
                }
                double P[128];
                static_prescribed(&G, pb, 1.5 * IN, 2.5 * IN, rings[i], terms[j], P);
                double ratio = P[0] / mid_value(P, rings[i]);
                vdoc_printf(d, " %.3f |", ratio);
                if (i == nr - 1 && j == nt - 1) {
                    if (pb == 1) last_r = ratio; else last_a = ratio;
                }
                if (pb == 1 && rings[i] == 8 && j == nt - 1) r8 = ratio;
            }
            vdoc_printf(d, "\n");
        }
        vdoc_printf(d, "\n");
    }
    CHECK(r8 > 1.2 && r8 < 2.0, "B: radial, 8 rings: end/middle traction %.3f (seed 1.5)", r8);
    CHECK(last_r > r8, "B: the radial overshoot grows with the ring count (edge singularity): %.3f > %.3f", last_r, r8);
    CHECK(last_a > 1.0, "B: axial end/middle traction %.3f > 1 (seed 1.7)", last_a);
    vdoc_printf(d, "A displacement prescribed over a strip of a free surface has an inverse-square-root traction "
                   "singularity at the strip's edges (the rigid punch), so the end ring's mean traction grows without "
                   "bound as the rings get narrower (roughly like sqrt(n)); the seed's 1.5 and 1.7 belong to its own ring "
                   "and term counts and are not a property of the elastic solution. A ring narrower than the shortest "
                   "half wave of the series (M < 8 n here) is unresolved and its influence matrix singular. Figure: the "
                   "ring tractions along the "
                   "footprint, normalised by the middle value, for 32 rings (cf. seed Fig. 1(b1), (b2)).\n\n");
    if (d->md) {
        double zr[64], pr[64], pa[64], P1[32], P2[32];
        static_prescribed(&G, 1, 1.5 * IN, 2.5 * IN, 32, 1600, P1);
        static_prescribed(&G, 2, 1.5 * IN, 2.5 * IN, 32, 1600, P2);
        double m1 = mid_value(P1, 32), m2 = mid_value(P2, 32);
        for (int k = 0; k < 32; k++) {
            double z1 = 1.5 + k / 32.0, z2 = 1.5 + (k + 1) / 32.0;
            zr[2 * k] = z1; zr[2 * k + 1] = z2;
            pr[2 * k] = pr[2 * k + 1] = P1[k] / m1;
            pa[2 * k] = pa[2 * k + 1] = P2[k] / m2;
        }
        vplot_series s[2] = {{zr, pr, 64, 0, 1, "radial: sigma_rr(r_p)/plateau"}, {zr, pa, 64, 0, 3, "axial: tau_rz(r_p)/plateau"}};
        vdoc_plot(d, "waves-axisym-statics.svg", "Footprint traction for a prescribed displacement, 32 rings, 1600 terms",
                  "z (in)", "traction / middle value", s, 2);
    }
    /* long footprint plateau vs Lame */
    wt_axisym_geom gl = G;
    gl.length = 40 * IN;
    int nlong = 40, Mlong = d->md ? 8000 : 4000;
    double P[64];
    static_prescribed(&gl, 1, 10 * IN, 30 * IN, nlong, Mlong, P);
    double plateau = -mid_value(P, nlong); /* sigma_rr = -P for a unit u */
    double ps = wt__axisym_lame_srr(&G, 1.0, 0), gps = wt__axisym_lame_srr(&G, 1.0, 1);
    CHECK_REL(plateau, gps, 2e-3, "B: long footprint plateau sigma_rr/u = %.6g Pa/m = zero-axial-force Lame %.6g", plateau,
              gps);
    CHECK(fabs(plateau - ps) > fabs(plateau - gps), "B: closer to generalized than to plane strain (%.6g)", ps);
    vdoc_printf(d, "Plateau in the middle of a long footprint (l = 40 in, footprint 10-30 in, %d rings, %d terms): "
                   "sigma_rr(r_p) / u(r_p) = %.6g Pa/m. Lame with zero axial force (generalized plane strain, sigma_zz "
                   "= 0): %.6g Pa/m (difference %.1e); plane strain (C8, eps_zz = 0): %.6g Pa/m (difference %.1e). The "
                   "free ends carry no axial force, so the middle of a long footprint is in generalized plane strain, "
                   "not plane strain; for nu = 0.48 and r_o = 12 r_p the two differ by %.2f %%.\n\n",
                nlong, Mlong, plateau, gps, fabs(plateau - gps) / fabs(gps), ps, fabs(plateau - ps) / fabs(ps),
                100 * fabs(gps - ps) / fabs(ps));
}

/* ---- C. pressure pulse: modes and grid ----------------------------------------------------------- */

static const double SR5[] = {0.25 * IN, 0.5 * IN, 1.0 * IN, 0.25 * IN, 0.5 * IN};
static const double SZ5[] = {2.0 * IN, 2.0 * IN, 2.0 * IN, 2.6 * IN, 2.6 * IN};
static const int INT5[] = {0, 1, 1, 0, 1};
static const double TRAP_T[] = {0, 10e-6, 30e-6, 40e-6}, TRAP_F[] = {0, 1, 1, 0};

static void section_pressure(vdoc *d)
{
    load L = {1, 0, 0, 4, TRAP_T, TRAP_F, 1e5, 0, 1.5 * IN, 2.5 * IN, 100e-6, 0.1e-6, 5, SR5, SZ5};
    vdoc_printf(d, "### C. Pressure pulse on the footprint: modal solution and 2-D finite elements\n\n"
                   "1 bar on 1.5-2.5 in, trapezoid 10 us rise, 20 us hold, 10 us fall; 100 us (1001 samples); stations "
                   "(r, z) = (r_p, 2 in), (2 r_p, 2 in), (4 r_p, 2 in), (r_p, 2.6 in), (2 r_p, 2.6 in). Error of a history "
                   "set: the largest |difference| over time and stations, relative to each station's peak, for "
                   "displacements (all stations) and stresses (stations off the loaded surface, where the FE stress "
                   "recovery is second order). The independent solver: bilinear axisymmetric elements, N per inch "
                   "(square, 2.75 N x 4 N), volumetric part under-integrated (no locking at nu = 0.48), lumped mass, "
                   "central differences at 0.9 of the stable step.\n\n");
    /* references */
    int Mref = d->md ? 80 : 40, Jref = d->md ? 320 : 160, Nref = d->md ? 160 : 40;
    hset mref = run_modal(&L, Mref, Jref, 1);
    hset fref = run_fe(&L, Nref);
    double eu, es;
    vdoc_printf(d, "Modal convergence (errors against the %d x %d expansion; M axial x J radial modes):\n\n"
                   "| M x J | modes | u error | stress error | vs FE N=%d: u | stress | time (s) |\n|---|---|---|---|---|---|---|\n",
                Mref, Jref, Nref);
    int MJ_doc[][2] = {{40, 20}, {40, 40}, {40, 80}, {40, 160}, {10, 80}, {20, 80}, {80, 80}, {80, 160}, {80, 320}};
    int MJ_chk[][2] = {{40, 20}, {40, 80}};
    int (*MJ)[2] = d->md ? MJ_doc : MJ_chk;
    int nmj = d->md ? 9 : 2;
    double e_4020 = 0, e_4080 = 0;
    for (int i = 0; i < nmj; i++) {
        hset h = (MJ[i][0] == Mref && MJ[i][1] == Jref) ? mref : run_modal(&L, MJ[i][0], MJ[i][1], 1);
        double fu, fs;
        herr(&h, &mref, INT5, &eu, &es);
        herr(&h, &fref, INT5, &fu, &fs);
        vdoc_printf(d, "| %d x %d | %d | %.4f | %.4f | %.4f | %.4f | %.3f |\n", MJ[i][0], MJ[i][1], MJ[i][0] * MJ[i][1], eu,
                    es, fu, fs, h.seconds);
        if (MJ[i][0] == 40 && MJ[i][1] == 20) e_4020 = es;
        if (MJ[i][0] == 40 && MJ[i][1] == 80) e_4080 = es;
        if (h.mr != mref.mr) hset_free(&h);
    }
    CHECK(e_4080 < 0.5 * e_4020, "C: modal stresses converge with the radial count (40x20: %.3f, 40x80: %.3f)", e_4020,
          e_4080);
    vdoc_printf(d, "\nThe error is set by the radial count: with nu = 0.48 the shear modes are five times denser "
                   "than the dilatational ones, so the first 20 radial modes of each m hold only about 3 dilatational "
                   "ones, too few for the 10 us rise; modes above m = 40 change nothing (the static part carries the "
                   "high axial wave numbers).\n\nFE convergence (errors against the %d x %d modal solution and against "
                   "the finest grid):\n\n| N (elements/in) | elements | step (us) | vs modal: u | stress | vs FE N=%d: u "
                   "| stress | time (s) |\n|---|---|---|---|---|---|---|---|\n",
                Mref, Jref, Nref);
    int Ns_doc[] = {20, 40, 80, 160}, Ns_chk[] = {20, 40};
    const int *Ns = d->md ? Ns_doc : Ns_chk;
    int nN = d->md ? 4 : 2;
    double fe_err[4] = {0};
    for (int i = 0; i < nN; i++) {
        hset h = Ns[i] == Nref ? fref : run_fe(&L, Ns[i]);
        double gu, gs;
        herr(&h, &mref, INT5, &eu, &es);
        herr(&h, &fref, INT5, &gu, &gs);
        fe_err[i] = es;
        vdoc_printf(d, "| %d | %d | %.4f | %.4f | %.4f | %.4f | %.4f | %.2f |\n", Ns[i], 11 * Ns[i] * Ns[i],
                    h.fr->dt * 1e6, eu, es, gu, gs, h.seconds);
        if (h.fr != fref.fr) hset_free(&h);
    }
    herr(&fref, &mref, INT5, &eu, &es);
    CHECK(fe_err[1] < 0.7 * fe_err[0], "C: FE converges to the modal solution with the grid (stress %.4f -> %.4f)",
          fe_err[0], fe_err[1]);
    CHECK(eu < (d->md ? 0.003 : 0.015) && es < (d->md ? 0.02 : 0.06),
          "C: modal %dx%d and FE N=%d agree: displacement %.4f, stress %.4f", Mref, Jref, Nref, eu, es);
    vdoc_printf(d, "\nAgreement of the two converged solutions: displacement %.2f %%, stress %.2f %% (both "
                   "still converging: the FE error falls with the grid, the modal one with J).\n\n",
                100 * eu, 100 * es);
    if (d->md) {
        hset m4020 = run_modal(&L, 40, 20, 1);
        double ts[1001], a[1001], b[1001], c[1001];
        for (size_t i = 0; i < mref.nt && i < 1001; i++) {
            ts[i] = mref.mr->t[i] * 1e6;
            a[i] = mref.q[2][1 * mref.nt + i];
            b[i] = fref.q[2][1 * fref.nt + i];
            c[i] = m4020.q[2][1 * m4020.nt + i];
        }
        vplot_series s[3] = {{ts, a, (int)mref.nt, 0, 1, "modal 80x320"}, {ts, b, (int)mref.nt, 0, 3, "FE N=160"},
                             {ts, c, (int)mref.nt, 0, 9, "modal 40x20"}};
        vdoc_plot(d, "waves-axisym-pressure.svg", "sigma_rr at r = 2 r_p, z = 2 in, 1 bar trapezoid on the footprint",
                  "t (us)", "sigma_rr (Pa)", s, 3);
        hset_free(&m4020);
    }
    hset_free(&mref);
    hset_free(&fref);
}

/* ---- D, E. influence method and moving excitation against FE -------------------------------- */

static hset run_modal_cc(const load *L, int M, int J, int rings, int centre)
{
    wt_axisym_spec s;
    memset(&s, 0, sizeof s);
    s.geom = G;
    s.problem = L->problem;
    s.drive = L->prescribed ? WT_AXISYM_DISPLACEMENT : WT_AXISYM_TRACTION;
    s.z_a = L->z_a;
    s.z_b = L->z_b;
    s.n_rings = rings;
    s.n_axial = M;
    s.n_radial = J;
    s.n_history = L->n;
    s.hist_t = L->t;
    s.hist_f = L->f;
    s.amplitude = L->amplitude;
    s.history_is_velocity = L->velocity;
    s.v_p = L->v_p;
    s.dt = L->dt;
    s.duration = L->duration;
    s.n_stations = L->ns;
    s.st_r = L->sr;
    s.st_z = L->sz;
    s.centre_collocation = centre;
    hset h;
    memset(&h, 0, sizeof h);
    double t0 = now();
    wt_progress pg;
    wt_progress_init(&pg);
    if (wt__axisym_solve(&s, &h.mr, &pg) != WT_OK) {
        fprintf(stderr, "modal solve failed: %s\n", pg.err.message);
        exit(1);
    }
    h.seconds = now() - t0;
    h.nt = h.mr->n_t;
    h.ns = h.mr->n_stations;
    const double *q[6] = {h.mr->u, h.mr->w, h.mr->srr, h.mr->stt, h.mr->szz, h.mr->trz};
    memcpy(h.q, q, sizeof q);
    return h;
}

/* largest |matched - prescribed| over the active samples of every ring, over max |prescribed| */
static double ring_hold(const wt_axisym_result *r, double v_p)
{
    double umax = 0, dev = 0;
    for (size_t k = 0; k < r->n_rings; k++) {
        double t_on = v_p > 0 ? 0.5 * (r->ring_z1[k] + r->ring_z2[k]) / v_p : 0.0;
        for (size_t t = 0; t < r->n_t; t++) {
            if (r->t[t] < t_on) continue;
            double tg = r->ring_target[k * r->n_t + t];
            umax = fmax(umax, fabs(tg));
            dev = fmax(dev, fabs(r->ring_drive[k * r->n_t + t] - tg));
        }
    }
    return umax > 0 ? dev / umax : 0.0;
}

static const double VEL_T[] = {0, 10e-6, 30e-6, 40e-6}, VEL_F[] = {0, 1, 1, 0};

static void section_influence(vdoc *d)
{
    load L = {1, 1, 1, 4, VEL_T, VEL_F, 10.0, 0, 1.5 * IN, 2.5 * IN, 100e-6, 0.1e-6, 5, SR5, SZ5};
    int Nref = d->md ? 80 : 40, M = 40, J = d->md ? 160 : 80;
    hset fref = run_fe(&L, Nref);
    vdoc_printf(d, "### D. Influence-coefficient method against finite elements with the footprint prescribed\n\n"
                   "Radial velocity prescribed on 1.5-2.5 in: 0 -> 10 m/s in 10 us, held 20 us, back to 0 in 10 us "
                   "(u its integral); same stations as C. The ring tractions are linear in time and re-solved at every "
                   "step (Eq. 2-26) so that the modal solution matches the prescribed u either on the ring averages "
                   "(the default) or at the ring centres (the seed); the FE solution prescribes u at every footprint "
                   "node (the exact mixed condition, tau_rz = 0 there). FE N = %d.\n\n| constraint | rings | modes | "
                   "u error | stress error | max deviation of the matched u / max u_p | max deviation at the ring centres "
                   "| time (s) |\n|---|---|---|---|---|---|---|---|\n",
                Nref);
    struct { int centre, rings, M, J; } cfg_doc[] = {{0, 8, M, J}, {0, 16, M, J}, {0, 32, M, J}, {0, 8, 40, 20}, {1, 8, 40, 20}, {1, 16, 40, 20}},
                                        cfg_chk[] = {{0, 8, M, J}, {0, 16, M, J}, {1, 8, 40, 20}};
    int nc = d->md ? 6 : 3;
    double es_first = 0, es_last = 0, hold_worst = 0, centre_worst = 0;
    for (int i = 0; i < nc; i++) {
        int cc = d->md ? cfg_doc[i].centre : cfg_chk[i].centre, nr = d->md ? cfg_doc[i].rings : cfg_chk[i].rings;
        int mm = d->md ? cfg_doc[i].M : cfg_chk[i].M, jj = d->md ? cfg_doc[i].J : cfg_chk[i].J;
        /* stations at the ring centres besides the comparison stations */
        double sr[64 + 5], sz[64 + 5];
        for (int k = 0; k < 5; k++) { sr[k] = SR5[k]; sz[k] = SZ5[k]; }
        for (int k = 0; k < nr; k++) {
            sr[5 + k] = G.r_inner;
            sz[5 + k] = L.z_a + (k + 0.5) * (L.z_b - L.z_a) / nr;
        }
        load L2 = L;
        L2.ns = 5 + (size_t)nr;
        L2.sr = sr;
        L2.sz = sz;
        hset h = run_modal_cc(&L2, mm, jj, nr, cc);
        double eu, es;
        h.ns = 5;
        herr(&h, &fref, INT5, &eu, &es);
        double hold = ring_hold(h.mr, 0), cdev = 0, umax = 0;
        for (int k = 0; k < nr; k++)
            for (size_t t = 0; t < h.nt; t++) {
                double tg = h.mr->ring_target[(size_t)k * h.nt + t];
                umax = fmax(umax, fabs(tg));
                cdev = fmax(cdev, fabs(h.mr->u[(size_t)(5 + k) * h.nt + t] - tg));
            }
        cdev /= umax;
        vdoc_printf(d, "| %s | %d | %d x %d | %.4f | %.4f | %.1e | %.1e | %.3f |\n", cc ? "ring centres" : "ring averages", nr,
                    mm, jj, eu, es, hold, cdev, h.seconds);
        hold_worst = fmax(hold_worst, hold);
        if (cc) centre_worst = fmax(centre_worst, cdev);
        if (!cc && jj == J && i == 0) es_first = es;
        if (!cc && jj == J) es_last = es;
        hset_free(&h);
    }
    CHECK(hold_worst < 1e-3, "D: the prescribed u is held on every ring (averages or centres) to %.1e (tolerance 1e-3)",
          hold_worst);
    CHECK(centre_worst < 1e-3, "D: with the centre constraint the ring centres follow u_p to %.1e (tolerance 1e-3)",
          centre_worst);
    CHECK(es_last < es_first && es_last < 0.12, "D: ring averages converge to the FE mixed solution with the rings "
          "(stress %.3f -> %.3f)", es_first, es_last);
    vdoc_printf(d, "\nWith the seed's centre collocation the ring tractions (uniform over each ring) and the matched "
                   "displacements (at points) are not collocated: once the modes resolve axial detail finer than the "
                   "rings, the discrete inverse has growing solutions (with 8 rings and 40 x 80 modes the tractions "
                   "diverge within 30 us, whatever the step; the solver detects it and says so). Matching the ring "
                   "averages makes the influence operator symmetric (Maxwell-Betti) and positive-real, so the "
                   "marching is stable for any modes and rings; the centre values then differ from the prescribed "
                   "ones by the ring discretisation (last column but one), which falls as the rings narrow. The "
                   "centre collocation stays available (`ring_constraint: \"centre\"`) for the seed's 40 x 20 modes; "
                   "at 40 x 20 both constraints are far from the FE solution, because 20 radial modes cannot carry the "
                   "wall's motion (section C).\n\n");
    hset_free(&fref);

    /* E. moving excitation */
    static const double srm[] = {0.25 * IN, 0.5 * IN, 1.0 * IN, 0.5 * IN}, szm[] = {0.8 * IN, 0.8 * IN, 0.8 * IN, 1.7 * IN};
    static const int intm[] = {0, 1, 1, 1};
    load Lp = {1, 0, 0, 4, TRAP_T, TRAP_F, 1e5, 1000 * FPS, 0.1 * IN, 1.6 * IN, 100e-6, 0.1e-6, 4, srm, szm};
    load Lv = {1, 1, 1, 4, VEL_T, VEL_F, 10.0, 1000 * FPS, 0.1 * IN, 1.6 * IN, 100e-6, 0.1e-6, 4, srm, szm};
    hset fp = run_fe(&Lp, Nref), fv = run_fe(&Lv, Nref);
    vdoc_printf(d, "### E. Time-delayed moving excitation (appendix L, Eq. 11) against finite elements\n\n"
                   "Footprint 0.1-1.6 in (appendix L), V_p = 1000 ft/s: the wall at z is loaded from t = z / V_p on "
                   "(the modal rings at their centres' times, the FE footprint nodes at their own). Two loads: the "
                   "pressure trapezoid of C, factor(t - z / V_p); and the velocity history of D, the wall traction free "
                   "until the projectile arrives. Stations (r, z) = (r_p, 0.8 in), (2 r_p, 0.8 in), (4 r_p, 0.8 in), "
                   "(2 r_p, 1.7 in). Modes %d x %d, FE N = %d.\n\n| load | rings | u error | stress error | "
                   "max deviation of the matched u / max u_p | time (s) |\n|---|---|---|---|---|---|\n",
                M, J, Nref);
    int rings_doc[] = {16, 32, 64}, rings_chk[] = {16, 32};
    const int *rings = d->md ? rings_doc : rings_chk;
    int nr = d->md ? 3 : 2;
    double ep_first = 0, ep_last = 0, ev_u = 0, hold_e = 0;
    for (int i = 0; i < nr; i++) {
        hset hp = run_modal_cc(&Lp, M, J, rings[i], 0), hv = run_modal_cc(&Lv, M, J, rings[i], 0);
        double eu, es, vu, vs;
        herr(&hp, &fp, intm, &eu, &es);
        herr(&hv, &fv, intm, &vu, &vs);
        double hold = ring_hold(hv.mr, Lv.v_p);
        vdoc_printf(d, "| pressure | %d | %.4f | %.4f | - | %.3f |\n| velocity | %d | %.4f | %.4f | %.1e | %.3f |\n", rings[i],
                    eu, es, hp.seconds, rings[i], vu, vs, hold, hv.seconds);
        if (i == 0) ep_first = es;
        ep_last = es;
        ev_u = vu;
        hold_e = fmax(hold_e, hold);
        hset_free(&hp);
        hset_free(&hv);
    }
    CHECK(ep_last < ep_first && ep_last < 0.15, "E: moving pressure: rings converge to the FE solution (stress %.3f -> %.3f)",
          ep_first, ep_last);
    CHECK(hold_e < 1e-3, "E: moving prescribed motion held on every active ring to %.1e", hold_e);
    CHECK(ev_u < 0.2, "E: moving prescribed motion: displacements agree with FE to %.3f", ev_u);
    vdoc_printf(d, "\nThe moving pressure converges to the FE solution as the rings narrow. With a moving prescribed "
                   "displacement the displacements agree, but the stresses near the front do not converge in either "
                   "solver: the wall ahead of the projectile has already moved (it is drawn inward, about 5e-6 m here) "
                   "when the prescription u_p(t - z / V_p), which starts from zero, switches on, so the prescribed "
                   "displacement jumps there, and a displacement jump on the surface is a stress singularity (the FE "
                   "stress difference grows under grid refinement). The seed's Eq. (11) has the same property; a "
                   "contact condition (prescribe only while the nose is outside the wall) would remove it.\n\n");
    hset_free(&fp);
    hset_free(&fv);
}

/* ---- F. fall-off of the peak stresses with r ----------------------------------------------------- */

static void section_falloff(vdoc *d)
{
    static const double sr[] = {0.25 * IN, 0.5 * IN, 1.0 * IN}, sz[] = {2 * IN, 2 * IN, 2 * IN};
    static const double sr_l[] = {0.25 * IN, 0.5 * IN, 1.0 * IN}, sz_l[] = {20 * IN, 20 * IN, 20 * IN};
    static const double vt[] = {0, 1e-6, 1.0}, vf[] = {0, 1, 1};
    vdoc_printf(d, "### F. Fall-off of the peak stresses with r (appendix K: r^-3/4 in 3-D, r^-1/2 in plane strain)\n\n"
                   "Exponent b of peak ~ r^b fitted through r_p, 2 r_p, 4 r_p at the footprint centre, peaks over the "
                   "time before waves return from the cylinder's ends (40 us; the seed's Fig. 4 shows 12 us). Loads: the "
                   "pressure trapezoid of C, and the seed's Fig. 4 case, a radial velocity prescribed over the footprint "
                   "(rising in 1 us, then constant, 8 rings). The long cylinder (l = 40 in, footprint 10-30 in) is the "
                   "plane-strain limit of the same model.\n\n| case | modes | sigma_rr | sigma_tt | sigma_zz | pressure "
                   "|\n|---|---|---|---|---|---|\n");
    double b_press = 0, b_long = 0;
    for (int c = 0; c < 3; c++) {
        load L;
        if (c == 0)
            L = (load){1, 0, 0, 4, TRAP_T, TRAP_F, 1e5, 0, 1.5 * IN, 2.5 * IN, 40e-6, 0.1e-6, 3, sr, sz};
        else if (c == 1)
            L = (load){1, 1, 1, 3, vt, vf, 330 * FPS, 0, 1.5 * IN, 2.5 * IN, 12e-6, 0.05e-6, 3, sr, sz};
        else
            L = (load){1, 0, 0, 4, TRAP_T, TRAP_F, 1e5, 0, 10 * IN, 30 * IN, 40e-6, 0.1e-6, 3, sr_l, sz_l};
        int M = c == 2 ? (d->md ? 400 : 200) : 40, J = d->md ? 160 : 80;
        wt_axisym_geom gsave = G;
        hset h;
        if (c == 2) {
            /* the long cylinder: a separate geometry */
            wt_axisym_spec s;
            memset(&s, 0, sizeof s);
            s.geom = gsave;
            s.geom.length = 40 * IN;
            s.problem = 1;
            s.z_a = L.z_a;
            s.z_b = L.z_b;
            s.n_rings = 1;
            s.n_axial = M;
            s.n_radial = J;
            s.n_static = 4000;
            s.n_history = L.n;
            s.hist_t = L.t;
            s.hist_f = L.f;
            s.amplitude = L.amplitude;
            s.dt = L.dt;
            s.duration = L.duration;
            s.n_stations = 3;
            s.st_r = L.sr;
            s.st_z = L.sz;
            memset(&h, 0, sizeof h);
            if (wt__axisym_solve(&s, &h.mr, NULL) != WT_OK) exit(1);
            h.nt = h.mr->n_t;
            h.ns = 3;
            const double *q[6] = {h.mr->u, h.mr->w, h.mr->srr, h.mr->stt, h.mr->szz, h.mr->trz};
            memcpy(h.q, q, sizeof q);
        } else {
            h = run_modal(&L, M, J, c == 1 ? 8 : 1);
        }
        double b[4];
        for (int q = 0; q < 4; q++) {
            double pk[3], r[3];
            for (int s = 0; s < 3; s++) {
                pk[s] = 0;
                r[s] = L.sr[s];
                for (size_t i = 0; i < h.nt; i++) {
                    double v = q < 3 ? h.q[2 + q][s * h.nt + i] : h.mr->p[s * h.nt + i];
                    pk[s] = fmax(pk[s], fabs(v));
                }
            }
            b[q] = wt__axisym_falloff_exponent(3, r, pk);
        }
        static const char *names[] = {"3-D, pressure trapezoid, footprint 1 in", "3-D, prescribed velocity (seed Fig. 4)",
                                      "long footprint (plane-strain limit), pressure"};
        vdoc_printf(d, "| %s | %d x %d | %.3f | %.3f | %.3f | %.3f |\n", names[c], M, J, b[0], b[1], b[2], b[3]);
        if (c == 0) b_press = b[3];
        if (c == 2) b_long = b[3];
        hset_free(&h);
    }
    CHECK(b_press < -0.3 && b_press > -1.5, "F: 3-D peak-pressure fall-off exponent %.3f (seed -3/4)", b_press);
    CHECK(b_long > b_press, "F: the long-footprint (plane-strain) fall-off %.3f is slower than the 3-D one %.3f", b_long,
          b_press);
    vdoc_printf(d, "\nThe seed's r^-3/4 (appendix K, conclusion 3) is reported beside these fitted exponents; the fit "
                   "depends on the stress component and on the load's rise time (a sharper front attenuates more slowly "
                   "near the wall, where the near field dominates).\n\n");
}

/* ---- G. trajectory coupling --------------------------------------------------------------------- */

static void section_coupling(vdoc *d)
{
    /* a 0.25 in sphere at 330 ft/s entering the cylinder's end (the seed's appendix K speed), its
     * front hemisphere in contact with the wall of radius r_p = R; r_o = 6 in so that no wave
     * returns from the outer surface within the 60 us */
    wt_axisym_geom g = G;
    g.r_outer = 6 * IN;
    double R = g.r_inner, V = 330 * FPS, T = 60e-6;
    double tt[2] = {0, T}, dd[2] = {0, T * V};
    double zeta[65], rad[65];
    for (int i = 0; i <= 64; i++) {
        zeta[i] = R * i / 64.0;
        rad[i] = sqrt(fmax(2 * R * zeta[i] - zeta[i] * zeta[i], 0));
    }
    wt_axisym_track tk = {2, tt, dd, 65, zeta, rad, 0.0};
    vdoc_printf(d, "### G. Trajectory coupling: a sphere's nose driving the wall\n\n"
                   "A 0.25 in sphere at a constant 330 ft/s along the axis of a cylinder of r_o = 6 in, l = 4 in, "
                   "entering at z = 0; the wall (r_p = R) follows the front hemisphere, u(r_p, z, t) = R(zeta), zeta = "
                   "depth(t) - z (the seed's appendix-L wall motion, `wall_motion: nose_radius`), as a unilateral "
                   "contact on 16 ring averages over the tract: a ring is taken once the profile averaged over it has "
                   "caught up with the wall there (the prescribed motion never jumps) and is free before that and after "
                   "the equator has passed. 60 us (the outer surface sends nothing back in that time), the peak over the samples "
                   "of the pressure -(trace sigma)/3 on cells geometric in r and uniform in z, and the tissue volume "
                   "whose peak pressure exceeds 14 bar.\n\n| modes | map grid (r x z) | volume above 14 bar (cm3) | "
                   "peak p, first cell (bar) | fall-off exponent (r_p..4 r_p) | time (s) |\n|---|---|---|---|---|---|\n");
    int cfg_doc[][3] = {{40, 40, 24}, {40, 80, 24}, {40, 160, 24}, {40, 160, 48}}, cfg_chk[][3] = {{40, 40, 24}, {40, 80, 24}};
    int (*cfg)[3] = d->md ? cfg_doc : cfg_chk;
    int nc = d->md ? 4 : 2;
    double vols[4] = {0};
    for (int i = 0; i < nc; i++) {
        wt_axisym_spec s;
        memset(&s, 0, sizeof s);
        s.geom = g;
        s.problem = WT_AXISYM_RADIAL;
        s.drive = WT_AXISYM_DISPLACEMENT;
        s.track = &tk;
        s.n_rings = 16;
        s.n_axial = cfg[i][0];
        s.n_radial = cfg[i][1];
        s.dt = 0.2e-6;
        s.duration = T;
        s.map_nr = cfg[i][2];
        s.map_nz = 5 * cfg[i][2] / 3;
        wt_axisym_result *r = NULL;
        double t0 = now();
        if (wt__axisym_solve(&s, &r, NULL) != WT_OK) exit(1);
        double secs = now() - t0;
        size_t nfit = 0;
        while (nfit < (size_t)r->map_nr && r->map_r[nfit] <= 4 * g.r_inner) nfit++;
        double b = wt__axisym_falloff_exponent(nfit, r->map_r, r->peak_p_vs_r);
        vols[i] = r->volume_above;
        vdoc_printf(d, "| %d x %d | %d x %d | %.2f | %.0f | %.3f | %.2f |\n", s.n_axial, s.n_radial, s.map_nr, s.map_nz,
                    r->volume_above * 1e6, r->peak_p_vs_r[0] / 1e5, b, secs);
        if (d->md && i == nc - 1) {
            double rr[64], pp[64];
            for (int k = 0; k < r->map_nr; k++) {
                rr[k] = r->map_r[k] / g.r_inner;
                pp[k] = log10(fmax(r->peak_p_vs_r[k], 1.0) / 1e5);
            }
            vplot_series sr[1] = {{rr, pp, r->map_nr, 1, 1, "log10 peak pressure / bar (max over z)"}};
            vdoc_plot(d, "waves-axisym-coupling.svg", "Peak pressure against distance, 0.25 in sphere at 330 ft/s",
                      "r / r_p", "log10 (peak pressure / 1 bar)", sr, 1);
        }
        wt__axisym_result_free(r);
    }
    /* causality: nothing beyond the dilatational front c_d T around the tract [0, V T] */
    wt_axisym_lame Lm;
    wt__axisym_lame_of(&g, &Lm, NULL);
    double front = Lm.cd * T, rc = fmin(g.r_outer, g.r_inner + front), zc = fmin(g.length, V * T + front);
    double v_causal = M_PI * (rc * rc - g.r_inner * g.r_inner) * zc;
    int ok = 1;
    for (int i = 0; i < nc; i++) ok &= vols[i] > 0 && vols[i] <= 1.15 * v_causal;
    CHECK(ok, "G: volume above 14 bar positive and within the dilatational front (%.3g .. %.3g cm3 <= %.3g cm3)",
          vols[0] * 1e6, vols[nc - 1] * 1e6, v_causal * 1e6);
    vdoc_printf(d, "\nThe cylinder holds %.0f cm3; the dilatational front reaches %.1f cm in 60 us, a capsule of %.0f cm3 "
                   "around the tract. The wall displacement equals the nose radius (seed appendix L), so the strains at "
                   "the wall are of order one and the wall velocity is singular at the tip (V dR/dzeta), and the peak "
                   "pressure stays above 14 bar well away from the wall. The over-threshold volume changes by %.0f %% "
                   "from 40 x 40 to 40 x %d radial modes and by %.0f %% with the map grid: converged to about that, the "
                   "peak in the cell at the wall is not (it grows as the cell shrinks toward the singular tip). It is "
                   "reported as the seed's criterion asks, with that caveat.\n\n",
                M_PI * (g.r_outer * g.r_outer - g.r_inner * g.r_inner) * g.length * 1e6, front * 100, v_causal * 1e6,
                100 * fabs(vols[nc > 2 ? 2 : 1] - vols[0]) / vols[0], cfg[nc > 2 ? 2 : 1][1],
                nc > 3 ? 100 * fabs(vols[3] - vols[2]) / vols[2] : 0.0);
}

/* ---- H. viscoelastic tissue and a fixed outer surface against FE ------------------------------ */

static void section_viscoelastic(vdoc *d)
{
    const double te = 5e-6, ts = 10e-6;
    load Lp = {1, 0, 0, 4, TRAP_T, TRAP_F, 1e5, 0, 1.5 * IN, 2.5 * IN, 100e-6, 0.1e-6, 5, SR5, SZ5};
    load Lv = {1, 1, 1, 4, VEL_T, VEL_F, 10.0, 0, 1.5 * IN, 2.5 * IN, 100e-6, 0.1e-6, 5, SR5, SZ5};
    const variant v_sls = {0, 1, ts, te, WT_SLS_EXACT}, v_fix = {1, 0, 0, 0, WT_SLS_EXACT},
                  v_fix_sls = {1, 1, ts, te, WT_SLS_EXACT};
    /* J: radial modes (check, doc); the stress of the damped pressure pulse needs 160 for 1 %% */
    struct { const char *name; const load *L; const variant *v; int rings, J[2]; } cases[] = {
        {"pressure, standard linear solid", &Lp, &v_sls, 1, {160, 320}},
        {"radial velocity (16 rings), standard linear solid", &Lv, &v_sls, 16, {80, 160}},
        {"pressure, elastic, fixed outer surface", &Lp, &v_fix, 1, {80, 160}},
        {"pressure, standard linear solid, fixed outer surface", &Lp, &v_fix_sls, 1, {80, 160}},
    };
    int nc = d->md ? 4 : 3, M = 40;
    int Ns_doc[] = {20, 40, 80}, Ns_chk[] = {20, 40}, nN = d->md ? 3 : 2;
    const int *Ns = d->md ? Ns_doc : Ns_chk;
    double wr, wi;
    static double pt[1001], pm[1001], pf[1001], pe[1001], pd[1001]; /* the plot (--doc) */
    size_t np = 0;
    wt__sls_omega(2 * M_PI * 20e3, ts, te, 0, &wr, &wi);
    vdoc_printf(d, "### H. Viscoelastic tissue (appendix K section 2b) and a fixed outer surface against finite elements\n\n"
                   "The standard linear solid sigma (1 + tau_e d/dt) = E (1 + tau_s d/dt) eps on the whole elastic tensor "
                   "(nu fixed, E the relaxed modulus), tau_s = %.0f us, tau_e = %.0f us (a 20 kHz mode decays with "
                   "damping ratio %.3f). The modal solver uses the exact third-order modal equations (complex root, "
                   "relaxation root, creeping static part: `solver/waves/waves_sls.c`); the FE solution of C and D "
                   "integrates the constitutive law itself, one internal variable per degree of freedom "
                   "(xi' = (u - xi) / tau_e, exact for u linear over a step; stiffness acting on (tau_s/tau_e) u - "
                   "(tau_s/tau_e - 1) xi), so it knows nothing of modes or complex roots. A fixed outer surface "
                   "(u = w = 0 at r_o) replaces the traction-free one in the modal matrix, the static series and the "
                   "modal norm, and fixes the outer FE nodes. Loads and stations of C (pressure) and D (velocity, ring "
                   "averages); modal %d x J; errors as in C. `vs elastic` is the difference between the modal "
                   "histories and those of the elastic, free cylinder (what the variant changes), `damped modes` the "
                   "error of the seed's damped-oscillator modes (Eq. 26-30, relaxed static part) against FE.\n\n"
                   "| case | modes | vs elastic: u | stress | N (elements/in) | FE vs modal: u | stress | damped modes vs FE: u | "
                   "stress | modal time (s) | FE time (s) |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
                ts * 1e6, te * 1e6, wi / hypot(wr, wi), M);
    for (int c = 0; c < nc; c++) {
        int J = cases[c].J[d->md ? 1 : 0];
        hset m = run_modal_v(cases[c].L, M, J, cases[c].rings, cases[c].v);
        hset el = run_modal_v(cases[c].L, M, J, cases[c].rings, NULL);
        hset dm = {0};
        if (cases[c].v->visco && d->md) { /* documentation only */
            variant vd = *cases[c].v;
            vd.method = WT_SLS_DAMPED;
            dm = run_modal_v(cases[c].L, M, J, cases[c].rings, &vd);
        }
        double xu, xs, err_s[3] = {0}, err_u[3] = {0};
        herr(&el, &m, INT5, &xu, &xs);
        for (int i = 0; i < nN; i++) {
            hset f = run_fe_v(cases[c].L, Ns[i], cases[c].v);
            double du = NAN, ds = NAN;
            herr(&f, &m, INT5, &err_u[i], &err_s[i]);
            if (dm.mr) herr(&dm, &f, INT5, &du, &ds);
            if (i == 0)
                vdoc_printf(d, "| %s | %d x %d | %.3f | %.3f |", cases[c].name, M, J, xu, xs);
            else
                vdoc_printf(d, "| | | | |");
            char dmu[32] = "-", dms[32] = "-";
            if (dm.mr) {
                snprintf(dmu, sizeof dmu, "%.4f", du);
                snprintf(dms, sizeof dms, "%.4f", ds);
            }
            vdoc_printf(d, " %d | %.4f | %.4f | %s | %s | %.2f | %.2f |\n", Ns[i], err_u[i], err_s[i], dmu, dms, m.seconds,
                        f.seconds);
            hset_free(&f);
        }
        int last = nN - 1;
        /* tolerances: those of C (pressure) and D (velocity) for the elastic cylinder */
        double tol_u = cases[c].L->prescribed ? 0.2 : (d->md ? 0.006 : 0.015), tol_s = cases[c].L->prescribed ? 0.12 : 0.06;
        /* prescribed motion: the ring discretisation (D) bounds the agreement, the FE error still falls */
        double conv = cases[c].L->prescribed ? 1.0 : 0.7, sep = cases[c].L->prescribed ? 2.0 : 4.0;
        CHECK(err_s[1] < conv * err_s[0], "H: %s: FE converges to the modal solution (stress %.4f -> %.4f, factor < %.1f)",
              cases[c].name, err_s[0], err_s[1], conv);
        CHECK(err_u[last] < tol_u && err_s[last] < tol_s,
              "H: %s: modal %dx%d and FE N=%d agree: displacement %.4f (tol %.3f), stress %.4f (tol %.3f)", cases[c].name, M, J,
              Ns[last], err_u[last], tol_u, err_s[last], tol_s);
        CHECK(xs > sep * err_s[last] && xu > sep * err_u[last],
              "H: %s: the variant changes the histories (u %.3f, stress %.3f) over %.0f x more than the two solutions differ",
              cases[c].name, xu, xs, sep);
        if (d->md && c == 0) { /* the plot below the table */
            hset f = run_fe_v(cases[c].L, Ns[last], cases[c].v);
            np = m.nt < 1001 ? m.nt : 1001;
            for (size_t i = 0; i < np; i++) {
                pt[i] = m.mr->t[i] * 1e6;
                pm[i] = m.q[2][1 * m.nt + i];
                pf[i] = f.q[2][1 * f.nt + i];
                pe[i] = el.q[2][1 * el.nt + i];
                pd[i] = dm.q[2][1 * dm.nt + i];
            }
            hset_free(&f);
        }
        hset_free(&m);
        hset_free(&el);
        hset_free(&dm);
    }
    vdoc_printf(d, "\nThe FE error falls with the grid toward the modal solution for every variant, as for the "
                   "elastic cylinder in C and D, until it meets the modal truncation (J = 160 for the last row) or, "
                   "with the velocity prescribed, the ring discretisation (D). The seed's damped modes (Eq. 26-30) "
                   "keep the relaxed static displacement and leave out the relaxation root: with tau_s / tau_e = 2 "
                   "the tissue is twice as stiff at the pulse's frequencies as that static part assumes, so their "
                   "displacement error (about 47 %% of the peak for the pressure pulse) and stress error do not fall "
                   "with the FE grid; the exact modal equations are the default (`method` `exact`).\n\n");
    if (d->md && np) {
        vplot_series sr[4] = {{pt, pm, (int)np, 0, 1, "SLS, modal (exact)"}, {pt, pf, (int)np, 0, 3, "SLS, FE"},
                              {pt, pd, (int)np, 0, 9, "SLS, damped modes"}, {pt, pe, (int)np, 0, 2, "elastic, modal"}};
        vdoc_plot(d, "waves-axisym-sls.svg", "sigma_rr at r = 2 r_p, z = 2 in: standard linear solid, 1 bar trapezoid",
                  "t (us)", "sigma_rr (Pa)", sr, 4);
    }
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    vdoc d;
    if (vdoc_open(&d, argc, argv, "waves_axisym")) return 2;
    section_roots(&d);
    section_statics(&d);
    section_pressure(&d);
    section_influence(&d);
    section_falloff(&d);
    section_coupling(&d);
    section_viscoelastic(&d);
    return vdoc_close(&d);
}
