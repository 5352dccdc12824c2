/* test_lattice.c - the spring lattice of the wake (solver/tract/lattice.c) against independent
 * methods: the spring law against its own work function (finite differences), the linear chain
 * against its modal solution (mass and stiffness assembled here from the documented
 * discretisation, eigenvectors by GSL), the energy identity, convergence with masses and
 * tolerance, and every parameter error. */
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "lattice.h"

/* A station of the seed's Figure 43 case: 0.25 in sphere in 10% gelatin, 10% lateral fraction
 * of 457 m/s. */
static void fig43_params(wt_lattice_params *p)
{
    wt__lattice_params_default(p);
    p->density = 1024.72;
    p->modulus = 21164.6;
    p->poisson = 0.48;
    p->failure_strain = 0.15;
    p->residual_fraction = 0.10;
    p->viscosity = 1.7;
    p->r_wall = 0.003175;
    p->r_outer = 20 * p->r_wall;
    p->v_wall = 45.7;
    p->masses = 16;
    p->rtol = 1e-8;
    p->decay = 1e-4;
    p->t_max = 2.0;
    p->dt_out = 1e-4;
}

static void check_spring_law(void)
{
    wt_lattice_params p;
    fig43_params(&p);
    double Es = p.modulus / (1 + p.poisson), ef = p.failure_strain, phi = p.residual_fraction;
    /* stress = d(work)/d(strain) on every branch, by central differences */
    struct {
        int br;
        double em, e;
    } pts[] = {{0, 0, 0.03}, {0, 0, 0.11}, {0, 0, -0.2}, {0, 0, -0.7}, {1, 0.12, 0.09}, {1, 0.12, 0.05},
               {1, 0.12, 0.004}, {1, 0.12, -0.3}, {2, 0, 0.3}, {2, 0, 0.005}, {2, 0, -0.4}};
    double worst = 0;
    for (size_t i = 0; i < sizeof pts / sizeof *pts; i++) {
        double e = pts[i].e, h = 1e-6;
        double fd = (wt__lattice_spring_work(&p, pts[i].br, pts[i].em, e + h) -
                     wt__lattice_spring_work(&p, pts[i].br, pts[i].em, e - h)) /
                    (2 * h);
        double sg = wt__lattice_spring_stress(&p, pts[i].br, pts[i].em, e);
        worst = fmax(worst, fabs(fd - sg) / Es);
    }
    CHECK(worst < 1e-8, "spring law: stress = d work / d strain on all branches (worst %.2g E_s)", worst);
    CHECK_REL(wt__lattice_spring_stress(&p, 0, 0, 0.01), Es * 0.01 * (1 - 0.01 / (2 * ef)), 1e-14,
              "loading curve E_s e (1 - e / 2 e_f)");
    CHECK_REL(wt__lattice_spring_stress(&p, 0, 0, -0.5), Es * -0.5 / 0.5, 1e-14, "compression E_s e / (1 + e)");
    /* continuity of stress and work where the branches meet */
    double em = 0.1;
    CHECK_ABS(wt__lattice_spring_stress(&p, 1, em, em) - wt__lattice_spring_stress(&p, 0, 0, em), 0, 1e-9 * Es,
              "unloading line meets the loading curve at e_m");
    CHECK_ABS(wt__lattice_spring_work(&p, 1, em, em) - wt__lattice_spring_work(&p, 0, 0, em), 0, 1e-12 * Es,
              "work continuous where reloading rejoins the loading curve");
    CHECK_ABS(wt__lattice_spring_stress(&p, 1, em, phi * em), 0, 1e-12 * Es, "zero stress at the residual strain phi e_m");
    CHECK_ABS(wt__lattice_spring_stress(&p, 2, 0, phi * ef + 1e-3), 0, 0, "a torn spring carries no tension");
    CHECK(wt__lattice_spring_stress(&p, 2, 0, phi * ef - 1e-3) < 0, "a torn spring resists compression below contact");
    /* dissipation: the work left after unloading is positive, and all of the loading work once torn */
    double Wl = wt__lattice_spring_work(&p, 0, 0, em), Wr = wt__lattice_spring_work(&p, 1, em, phi * em);
    CHECK(Wr > 0 && Wr < Wl, "hysteresis loop dissipates 0 < %.4g < %.4g J/m3", Wr, Wl);
    CHECK_REL(wt__lattice_spring_work(&p, 2, 0, 0.5), Es * (0.5 * ef * ef - ef * ef * ef / (6 * ef)), 1e-12,
              "torn: the whole loading work to e_f is dissipated");
}

/* Linear lattice against modal superposition. */
static void check_modal(void)
{
    wt_lattice_params p;
    wt__lattice_params_default(&p);
    p.density = 1050;
    p.modulus = 5e4;
    p.poisson = 0.45;
    p.failure_strain = 1;
    p.r_wall = 0.004;
    p.r_ref = 0.0037;
    p.r_outer = 0.03;
    p.v_wall = 3.0;
    p.masses = 10;
    p.linear = 1;
    p.absorbing = 0;
    p.rtol = 1e-12;
    p.atol_r = 1e-16;
    p.t_max = 0.02;
    p.dt_out = 2.5e-4;
    p.decay = 1e-12;
    wt_lattice_result r;
    wt_error err = {0};
    CHECK(wt__lattice_run(&p, &r, NULL, &err) == WT_OK, "linear lattice runs (%s)", err.message);
    /* assemble M and K from the documented discretisation */
    int N = p.masses;
    double R0 = p.r_ref, h = (p.r_outer - R0) / (N - 1), nu = p.poisson, Es = p.modulus / (1 + nu);
    double lam = p.modulus * nu / ((1 + nu) * (1 - 2 * nu)), mu = 0.5 * Es;
    double R[64] = {0}, A[64] = {0}, m[64] = {0};
    gsl_matrix *K = gsl_matrix_calloc((size_t)N, (size_t)N);
    for (int i = 0; i < N; i++) {
        R[i] = R0 + i * h;
        A[i] = i == 0       ? M_PI * ((R0 + h / 2) * (R0 + h / 2) - R0 * R0)
               : i == N - 1 ? M_PI * (p.r_outer * p.r_outer - (p.r_outer - h / 2) * (p.r_outer - h / 2))
                            : 2 * M_PI * R[i] * h;
        m[i] = p.density * A[i];
    }
    for (int j = 0; j + 1 < N; j++) {
        double Ra = R[j], Rb = Ra + h, V = M_PI * (Rb * Rb - Ra * Ra), dR2 = Rb * Rb - Ra * Ra;
        double gr[2] = {-1 / h, 1 / h}, ga[2] = {-2 * Ra / dR2, 2 * Rb / dR2};
        for (int a = 0; a < 2; a++)
            for (int b = 0; b < 2; b++)
                *gsl_matrix_ptr(K, (size_t)(j + a), (size_t)(j + b)) += V * Es * gr[a] * gr[b] + V * lam * ga[a] * ga[b];
    }
    for (int i = 0; i < N; i++) *gsl_matrix_ptr(K, (size_t)i, (size_t)i) += A[i] * Es / (R[i] * R[i]);
    *gsl_matrix_ptr(K, (size_t)(N - 1), (size_t)(N - 1)) += 4 * M_PI * mu; /* the medium beyond */
    /* symmetric form M^-1/2 K M^-1/2 */
    for (int i = 0; i < N; i++)
        for (int k = 0; k < N; k++) *gsl_matrix_ptr(K, (size_t)i, (size_t)k) /= sqrt(m[i] * m[k]);
    gsl_vector *w = gsl_vector_alloc((size_t)N);
    gsl_matrix *V = gsl_matrix_alloc((size_t)N, (size_t)N);
    gsl_eigen_symmv_workspace *ws = gsl_eigen_symmv_alloc((size_t)N);
    gsl_eigen_symmv(K, w, V, ws);
    /* initial state: the infinite-medium Lame field u = u_0 R_0 / R, velocity of its shape */
    double u0 = p.r_wall - R0;
    double q0[64], qd0[64], c0[64], s0[64];
    for (int i = 0; i < N; i++) {
        q0[i] = sqrt(m[i]) * u0 * R0 / R[i];
        double xi = (R[i] - R0) / (p.r_outer - R0), taper = cos(0.5 * M_PI * xi);
        qd0[i] = sqrt(m[i]) * p.v_wall * R0 / R[i] * taper * taper;
    }
    for (int k = 0; k < N; k++) {
        c0[k] = s0[k] = 0;
        for (int i = 0; i < N; i++) {
            c0[k] += gsl_matrix_get(V, (size_t)i, (size_t)k) * q0[i];
            s0[k] += gsl_matrix_get(V, (size_t)i, (size_t)k) * qd0[i];
        }
    }
    double worst = 0, amp = 0;
    for (size_t j = 0; j < r.n_out; j++) {
        double t = r.t[j], q = 0;
        for (int k = 0; k < N; k++) {
            double om = sqrt(gsl_vector_get(w, (size_t)k));
            q += gsl_matrix_get(V, 0, (size_t)k) * (c0[k] * cos(om * t) + s0[k] * sin(om * t) / om);
        }
        double u_modal = q / sqrt(m[0]);
        worst = fmax(worst, fabs(r.r_wall[j] - R0 - u_modal));
        amp = fmax(amp, fabs(u_modal));
    }
    CHECK(r.n_out == 81, "81 outputs over 20 ms (%zu)", r.n_out);
    CHECK(worst < 1e-7 * amp, "wall displacement = modal superposition of %d modes (worst %.2g of %.3g m)", N, worst, amp);
    CHECK(r.energy_error < 1e-9, "conservative linear chain keeps its energy (%.2g)", r.energy_error);
    CHECK(r.e_hysteresis == 0 && r.e_viscous == 0 && r.e_boundary == 0, "nothing dissipated without hysteresis or dashpots");
    gsl_eigen_symmv_free(ws);
    gsl_matrix_free(V);
    gsl_vector_free(w);
    gsl_matrix_free(K);
    wt__lattice_result_clear(&r);
}

/* The static Lame field of the held wall is the equilibrium of the linear lattice up to the
 * discretisation: released at rest, only the wall is out of balance (it was held), so a ring
 * halfway out stays put until the wall's wave reaches it; its residual motion before then is
 * the discretisation error, and falls with the mass count (second order). */
static void check_static(void)
{
    double amp[3];
    int Ns[3] = {8, 16, 32};
    for (int k = 0; k < 3; k++) {
        wt_lattice_params p;
        wt__lattice_params_default(&p);
        p.density = 1050;
        p.modulus = 5e4;
        p.poisson = 0.3;
        p.failure_strain = 1;
        p.r_wall = 0.004;
        p.r_ref = 0.0036;
        p.r_outer = 0.02;
        p.masses = Ns[k];
        p.linear = 1;
        p.absorbing = 0;
        p.rtol = 1e-11;
        p.decay = 1e-12;
        double nu = p.poisson, cp = sqrt(p.modulus * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / p.density);
        int mid = Ns[k] / 2;
        double Rmid = p.r_ref + mid * (p.r_outer - p.r_ref) / Ns[k];
        p.t_max = 0.5 * (Rmid - p.r_ref) / cp;
        p.dt_out = p.t_max / 20;
        p.record_nodes = 1;
        wt_lattice_result r;
        wt_error err = {0};
        wt__lattice_run(&p, &r, NULL, &err);
        double mv = 0, wv = 0;
        for (size_t j = 0; j < r.n_out; j++) {
            mv = fmax(mv, fabs(r.r_nodes[j * Ns[k] + mid] - r.r_nodes[mid]));
            wv = fmax(wv, fabs(r.r_wall[j] - p.r_wall));
        }
        amp[k] = mv / wv;
        wt__lattice_result_clear(&r);
    }
    CHECK(amp[0] < 0.02, "Lame field balances the 8-mass chain's interior (mid ring moves %.3g of the wall)", amp[0]);
    CHECK(amp[1] < amp[0] / 2.5 && amp[2] < amp[1] / 2.5, "and converges to equilibrium with masses: %.3g %.3g %.3g", amp[0],
          amp[1], amp[2]);
}

static void check_nonlinear(void)
{
    wt_lattice_params p;
    fig43_params(&p);
    wt_lattice_result r;
    wt_error err = {0};
    CHECK(wt__lattice_run(&p, &r, NULL, &err) == WT_OK, "Figure 43 station runs (%s)", err.message);
    double R0 = p.r_wall / (1 + p.failure_strain);
    CHECK_REL(r.r_ref, R0, 1e-14, "wall material's reference radius r_0 / (1 + e_f)");
    CHECK(r.energy_error < 1e-6, "energy given = kinetic + stored + dissipated to %.2g (< 1e-6)", r.energy_error);
    CHECK_REL(r.e_kinetic + r.e_stored + r.e_dissipated, r.e_input, 1e-6, "final energy balance");
    CHECK(r.e_boundary > 0 && r.e_viscous > 0 && r.e_hysteresis > 0, "energy radiated, viscous and hysteretic");
    CHECK(r.decayed, "the motion decays (t = %.3g s)", r.t_end);
    CHECK(r.r_max > 2 * p.r_wall, "temporary cavity above twice the wall radius (%.2f r_0)", r.r_max / p.r_wall);
    CHECK(r.r_perm < p.r_wall && r.r_perm > R0, "permanent radius between R_0 and r_0 (%.3f r_0)", r.r_perm / p.r_wall);
    CHECK(r.torn_hoops > 0 && r.r_damage > r.r_perm, "a torn zone %d rings deep, out to %.2f r_0", r.torn_hoops,
          r.r_damage / p.r_wall);
    CHECK(r.events > 0, "branch switches located (%ld)", r.events);
    /* r_damage is the final radius of the outermost torn hoop, a ring of reference radius R_damage
     * out in the tissue, not a cavity radius: it may exceed r_max. An incompressible annulus carries
     * the wall's peak excursion out as r^2 - R^2 = r_max^2 - R_0^2, so a hoop at R is strained to
     * e_f where R^2 ((1 + e_f)^2 - 1) = r_max^2 - R_0^2: the torn zone's reach. The lattice is
     * compressible (nu < 0.5), so its strain decays faster and it tears less far out. */
    double R_tear = sqrt((r.r_max * r.r_max - R0 * R0) / ((1 + p.failure_strain) * (1 + p.failure_strain) - 1));
    CHECK(r.R_damage <= R_tear * 1.02 && r.R_damage > 0.85 * R_tear,
          "torn zone out to R = %.2f r_0, within 15 %% below the incompressible reach %.2f r_0", r.R_damage / p.r_wall,
          R_tear / p.r_wall);
    CHECK(r.r_damage > r.r_max, "so r_damage (%.2f r_0) exceeds the wall's peak r_max (%.2f r_0): a reach, not a cavity",
          r.r_damage / p.r_wall, r.r_max / p.r_wall);
    double rmax16 = r.r_max, rp16 = r.r_perm;
    wt__lattice_result_clear(&r);
    /* masses per chain */
    double rm[3] = {0};
    int Ns[3] = {12, 24, 48};
    for (int k = 0; k < 3; k++) {
        p.masses = Ns[k];
        wt__lattice_run(&p, &r, NULL, &err);
        rm[k] = r.r_max;
        wt__lattice_result_clear(&r);
    }
    CHECK(fabs(rm[2] - rm[1]) < fabs(rm[1] - rm[0]) && fabs(rm[2] - rm[1]) < 0.01 * rm[2],
          "r_max converges with masses: %.5g %.5g %.5g m", rm[0], rm[1], rm[2]);
    /* tolerance (the time step) */
    p.masses = 16;
    double rt[3];
    double tol[3] = {1e-6, 1e-8, 1e-10};
    for (int k = 0; k < 3; k++) {
        p.rtol = tol[k];
        wt__lattice_run(&p, &r, NULL, &err);
        rt[k] = r.r_max;
        if (k == 2) CHECK(r.energy_error < 1e-8, "tighter tolerance, smaller energy error (%.2g)", r.energy_error);
        wt__lattice_result_clear(&r);
    }
    CHECK_REL(rt[1], rt[2], 1e-6, "r_max converged in the step tolerance (%.8g vs %.8g)", rt[1], rt[2]);
    CHECK_REL(rt[1], rmax16, 1e-12, "deterministic (same run, same r_max)");
    (void)rp16;
    /* pure recoil: no lateral velocity, nothing tears, the wall settles near R_0 (1 + phi e_f) */
    fig43_params(&p);
    p.v_wall = 0;
    wt__lattice_run(&p, &r, NULL, &err);
    CHECK(r.torn_hoops == 0 && r.r_max <= p.r_wall * (1 + 1e-9), "recoil only: nothing torn, wall never beyond r_0");
    CHECK(r.r_perm > R0 && r.r_perm < p.r_wall, "recoil settles at %.4f r_0 (R_0 = %.4f r_0)", r.r_perm / p.r_wall,
          R0 / p.r_wall);
    CHECK(r.energy_error < 1e-6, "recoil energy balance %.2g", r.energy_error);
    wt__lattice_result_clear(&r);
    /* conservative hysteretic chain: no dashpots, no absorbing end */
    fig43_params(&p);
    p.viscosity = 0;
    p.absorbing = 0;
    p.v_wall = 5;
    p.t_max = 0.03;
    wt__lattice_run(&p, &r, NULL, &err);
    CHECK(r.energy_error < 1e-6 && r.e_viscous == 0 && r.e_boundary == 0,
          "hysteresis alone: energy balance %.2g with located switches", r.energy_error);
    CHECK(r.e_hysteresis > 0, "the loops dissipate %.3g J/m", r.e_hysteresis);
    wt__lattice_result_clear(&r);
    /* nodes recorded */
    fig43_params(&p);
    p.record_nodes = 1;
    p.t_max = 0.002;
    wt__lattice_run(&p, &r, NULL, &err);
    int ordered = 1;
    for (size_t j = 0; j < r.n_out; j++)
        for (int i = 0; i + 1 < p.masses; i++) ordered &= r.r_nodes[j * p.masses + i] < r.r_nodes[j * p.masses + i + 1];
    CHECK(r.r_nodes && ordered, "recorded rings stay ordered (no crushing through)");
    CHECK_ABS(r.r_nodes[0], p.r_wall, 1e-15, "ring 0 starts at the wall");
    wt__lattice_result_clear(&r);
}

static void check_errors(void)
{
    struct {
        const char *what;
        void (*bad)(wt_lattice_params *);
    } cases[16];
    (void)cases;
    wt_lattice_params p;
    wt_lattice_result r;
    wt_error err;
#define BADP(field_expr, name)                                                                   \
    do {                                                                                         \
        fig43_params(&p);                                                                        \
        field_expr;                                                                              \
        memset(&err, 0, sizeof err);                                                             \
        wt_status s_ = wt__lattice_run(&p, &r, NULL, &err);                                       \
        CHECK(s_ == WT_EINVAL && strstr(err.message, name), "rejected: %s (%s)", #field_expr, err.message); \
    } while (0)
    BADP(p.density = 0, "density");
    BADP(p.modulus = -1, "modulus");
    BADP(p.poisson = 0.5, "poisson");
    BADP(p.failure_strain = 0, "failure_strain");
    BADP(p.residual_fraction = 1, "residual_fraction");
    BADP(p.viscosity = -1, "viscosity");
    BADP(p.r_wall = 0, "r_wall");
    BADP(p.r_outer = p.r_wall, "r_outer");
    BADP(p.v_wall = -1, "v_wall");
    BADP(p.masses = 1, "masses");
    BADP(p.rtol = 0, "rtol");
    BADP(p.decay = 1, "decay");
    BADP(p.t_max = NAN, "t_max");
    BADP(p.dt_out = 3, "dt_out");
    BADP(p.r_ref = 1.0, "r_ref");
#undef BADP
}

int main(void)
{
    gsl_set_error_handler_off();
    check_spring_law();
    check_modal();
    check_static();
    check_nonlinear();
    check_errors();
    return check_done();
}
