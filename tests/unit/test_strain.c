/* test_strain.c - strains around the tract (solver/tract/strain.c) against the closed-form Lame
 * solution of the thick-walled cylinder under inner pressure (free, fixed and infinite outer
 * boundaries), principal strains against GSL's symmetric eigensolver, and the stage on a
 * tract built here (wall, offsets, point queries, points outside the target). */
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cavity.h"
#include "check.h"
#include "strain.h"
#include "target.h"
#include "tract_json.h"

static void check_lame(void)
{
    /* Plane-strain thick cylinder a <= r <= b, inner pressure p, outer surface free:
     * u(r) = (1 + nu) p a^2 / (E (b^2 - a^2)) [(1 - 2 nu) r + b^2 / r]. */
    double E = 1e5, nu = 0.45, a = 0.003, b = 0.06, p = 50;
    double k = (1 + nu) * p * a * a / (E * (b * b - a * a));
#define U_EXACT(r) (k * ((1 - 2 * nu) * (r) + b * b / (r)))
    double uw = U_EXACT(a), A, B;
    wt__strain_displacement_coeffs(WT_STRAIN_FREE, a, b, nu, a + uw, &A, &B);
    double worst_u = 0, worst_e = 0, emax = 0;
    for (int i = 0; i <= 20; i++) {
        double r = a + (b - a) * i / 20.0;
        worst_u = fmax(worst_u, fabs(A * r + B / r - U_EXACT(r)) / uw);
        wt_strain_state st;
        wt__strain_at(A, B, r, 0, &st);
        double er = k * ((1 - 2 * nu) - b * b / (r * r)), et = U_EXACT(r) / r; /* du/dr, u/r */
        worst_e = fmax(worst_e, fmax(fabs(st.radial - er), fabs(st.circumferential - et)));
        emax = fmax(emax, fabs(et));
    }
    CHECK(worst_u < 1e-12, "free outer boundary: u = Lame's closed form (worst %.2g u_w)", worst_u);
    CHECK(worst_e < 1e-15 + 1e-12 * emax, "strains = du/dr and u/r of the closed form (worst %.2g)", worst_e);
    /* traction-free: sigma_rr(b) = (lambda + 2 mu) u' + lambda u / r = 0 */
    double lam = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
    double srr_b = (lam + 2 * mu) * (A - B / (b * b)) + lam * (A + B / (b * b));
    CHECK_ABS(srr_b, 0, 1e-10 * p, "outer surface free of traction (%.2g Pa)", srr_b);
    double srr_a = (lam + 2 * mu) * (A - B / (a * a)) + lam * (A + B / (a * a));
    CHECK_REL(-srr_a, p, 1e-9, "inner surface carries the pressure");
    /* fixed and infinite */
    wt__strain_displacement_coeffs(WT_STRAIN_FIXED, a, b, nu, a + uw, &A, &B);
    CHECK_ABS(A * b + B / b, 0, 1e-18, "fixed outer boundary: u(b) = 0");
    CHECK_REL(A * a + B / a, uw, 1e-12, "fixed: u(a) = u_w");
    wt__strain_displacement_coeffs(WT_STRAIN_INFINITE, a, b, nu, a + uw, &A, &B);
    CHECK(A == 0 && fabs(B / (2 * a) - uw * a / (2 * a)) < 1e-18, "infinite medium: u = u_w a / r");
    /* finite strain: exact stretches, principal = coordinate strains without axial gradient */
    double big = 0.5 * a;
    wt__strain_displacement_coeffs(WT_STRAIN_INFINITE, a, b, nu, a + big, &A, &B);
    wt_strain_state st;
    wt__strain_at(A, B, a, 0, &st);
    CHECK_REL(st.circumferential, 0.5, 1e-14, "hoop strain of the wall = r/R_0 - 1 at finite strain");
    CHECK_REL(st.radial, -0.5, 1e-14, "radial strain 1 + du/dR - 1 = -0.5");
    CHECK(st.axial == 0 && st.p_max == st.circumferential, "no axial gradient: principal = coordinate strains");
#undef U_EXACT
}

static void check_principal(void)
{
    gsl_matrix *C = gsl_matrix_alloc(3, 3);
    gsl_vector *ev = gsl_vector_alloc(3);
    gsl_eigen_symm_workspace *w = gsl_eigen_symm_alloc(3);
    double worst = 0;
    unsigned seed = 7;
    for (int trial = 0; trial < 200; trial++) {
        seed = seed * 1103515245u + 12345u;
        double A = ((seed >> 8) % 1000) / 1000.0 * 0.2 - 0.1;
        seed = seed * 1103515245u + 12345u;
        double B = ((seed >> 8) % 1000) / 1000.0 * 4e-5 - 2e-5;
        seed = seed * 1103515245u + 12345u;
        double dz = ((seed >> 8) % 1000) / 1000.0 * 1.2 - 0.6;
        double R = 0.005;
        wt_strain_state st;
        wt__strain_at(A, B, R, dz, &st);
        /* F in (r, theta, z) and C = F^T F, independently */
        double F[3][3] = {{1 + A - B / (R * R), 0, dz}, {0, 1 + A + B / (R * R), 0}, {0, 0, 1}};
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                double c = 0;
                for (int k = 0; k < 3; k++) c += F[k][i] * F[k][j];
                gsl_matrix_set(C, (size_t)i, (size_t)j, c);
            }
        gsl_eigen_symm(C, ev, w);
        double got[3] = {st.p_radial, st.p_circumferential, st.p_axial}, want[3];
        for (int i = 0; i < 3; i++) want[i] = sqrt(gsl_vector_get(ev, (size_t)i)) - 1;
        /* compare as sets */
        double gs[3] = {got[0], got[1], got[2]};
        for (int i = 0; i < 3; i++)
            for (int j = i + 1; j < 3; j++) {
                if (gs[j] < gs[i]) {
                    double t = gs[i];
                    gs[i] = gs[j];
                    gs[j] = t;
                }
                if (want[j] < want[i]) {
                    double t = want[i];
                    want[i] = want[j];
                    want[j] = t;
                }
            }
        for (int i = 0; i < 3; i++) worst = fmax(worst, fabs(gs[i] - want[i]));
        worst = fmax(worst, fabs(st.p_max - want[2]));
    }
    CHECK(worst < 1e-12, "principal strains = GSL eigenvalues of F^T F over 200 random states (worst %.2g)", worst);
    gsl_eigen_symm_free(w);
    gsl_vector_free(ev);
    gsl_matrix_free(C);
}

/* A straight tract of 7 stations along x built by hand. */
static wt_tract *toy_tract(void)
{
    wt_tract *t = calloc(1, sizeof *t);
    t->n = 7;
    t->st = calloc(t->n, sizeof *t->st);
    t->n_hist = 4;
    t->tau = malloc(4 * sizeof(double));
    double tau[4] = {0, 1e-3, 2e-3, 0.1};
    memcpy(t->tau, tau, sizeof tau);
    for (size_t k = 0; k < t->n; k++) {
        wt_tract_station *S = &t->st[k];
        S->s = 0.01 * k;
        S->c = wt_v3(S->s, 0, 0);
        S->T = wt_v3(1, 0, 0);
        S->N = wt_v3(0, 1, 0);
        S->B = wt_v3(0, 0, 1);
        S->lattice = 1;
        S->nu = 0.45;
        S->R_ref = 0.002;
        S->r_initial = 0.0024;
        S->r_tmax = 0.006;
        S->t_tmax = 1e-3;
        S->r_perm = 0.0021;
        S->t_pass = 1e-4 * k;
        S->hist = malloc(4 * sizeof(double));
        double h[4] = {0.0024, 0.006, 0.003, 0.0021};
        memcpy(S->hist, h, sizeof h);
    }
    return t;
}

static void check_stage(void)
{
    wt_tract *t = toy_tract();
    wt_strain_spec sp;
    memset(&sp, 0, sizeof sp);
    sp.n_offsets = 3;
    sp.offsets[0] = 0;
    sp.offsets[1] = 0.001;
    sp.offsets[2] = 0.005;
    sp.outer = WT_STRAIN_INFINITE;
    sp.outer_factor = 20;
    double pts[4][3] = {{0.031, 0.0005, 0}, {0.03, 0, 0.004}, {0.1, 0.004, 0}, {0.02, 0.003, 0.003}};
    sp.points = pts;
    sp.n_points = 4;
    wt_strain_out *o = NULL;
    CHECK(wt__strain_run(&sp, t, &o, NULL) == WT_OK && o, "strain stage runs");
    CHECK(o->n == 7, "wall strains per station");
    CHECK_REL(o->wall.final[3].circumferential, 0.0021 / 0.002 - 1, 1e-12, "final hoop strain at the wall r_p/R_0 - 1");
    CHECK_REL(o->wall.max_over_time[3], 0.006 / 0.002 - 1, 1e-12,
              "largest principal strain over time: at the largest cavity, r_max/R_0 - 1");
    double m0 = o->at_offset[0].max_over_time[3], m1 = o->at_offset[1].max_over_time[3],
           m2 = o->at_offset[2].max_over_time[3];
    CHECK(m0 > m1 && m1 > m2 && m2 > 0, "strain falls with the offset into the tissue: %.4g %.4g %.4g", m0, m1, m2);
    CHECK_REL(m1, 0.004 * 0.002 / (0.003 * 0.003), 1e-9, "hoop strain at 1 mm offset = u_w R_0 / R^2");
    const wt_strain_point *p0 = &o->points[0], *p1 = &o->points[1], *p2 = &o->points[2], *p3 = &o->points[3];
    CHECK(o->n_points == 4 && p0->inside_cavity && !p0->valid, "a point inside the permanent cavity has no tissue strain");
    CHECK(p2->beyond_tract, "a point beyond the end of the tract is flagged");
    double R1 = p1->reference_radius;
    double b = (0.0021 - 0.002) * 0.002;
    CHECK_REL(R1 + b / R1, 0.004, 1e-12, "point at 4 mm: its material came from R with R + u(R) = 4 mm");
    wt_strain_state st;
    wt__strain_at(0, b, R1, 0, &st);
    CHECK_REL(p1->final.circumferential, st.circumferential, 1e-12, "point strains = the station's field at that material radius");
    CHECK_REL(p3->distance, 0.003 * sqrt(2.0), 1e-12, "distance from the centreline");
    CHECK(p3->station == 2, "nearest station");
    /* the section written from it: nulls where there is no tissue */
    json_t *j = wt__strain_to_json(o);
    json_t *jp0 = json_array_get(json_object_get(j, "points"), 0);
    CHECK(json_array_size(json_object_get(j, "wall_circumferential")) == 7 &&
              json_is_null(json_object_get(jp0, "max_principal_over_time")) &&
              json_real_value(json_array_get(json_object_get(j, "wall_max_principal_over_time"), 3)) == o->wall.max_over_time[3],
          "strain JSON: series per station, null inside the cavity");
    json_decref(j);
    wt__strain_out_free(o);
    /* points outside the target */
    wt_target_spec ts;
    memset(&ts, 0, sizeof ts);
    ts.n_layers = 1;
    ts.layers[0].material = *wt_material_find("gelatin-20");
    ts.layers[0].thickness = 0.05;
    wt_target *tg = NULL;
    wt__target_create(&ts, &tg, NULL);
    double out_pts[3][3] = {{0.01, 0, 0}, {-0.001, 0, 0}, {0.06, 0, 0}};
    sp.points = out_pts;
    sp.n_points = 3;
    wt_error err = {0};
    CHECK(wt__strain_check_points(&sp, tg, &err) == WT_ERANGE && strcmp(err.path, "/cavity/strain/points/1") == 0,
          "a point in front of the target is rejected at its pointer (%s)", err.path);
    sp.points = out_pts + 2;
    sp.n_points = 1;
    memset(&err, 0, sizeof err);
    CHECK(wt__strain_check_points(&sp, tg, &err) == WT_ERANGE, "a point behind a finite target is rejected");
    wt__target_free(tg);
    sp.points = NULL;
    wt__tract_free(t);
}

int main(void)
{
    gsl_set_error_handler_off();
    check_lame();
    check_principal();
    check_stage();
    return check_done();
}
