/* heart.c - bleeding through a wound tract in the beating left ventricle (see heart.h; seed
 * conclusions: the tract of a small wound opens and closes with the cardiac cycle).
 *
 * Model, at a node of the tract through the myocardium at transmural depth fraction xi (0 at
 * the endocardium, 1 at the epicardium), time t:
 *   intramyocardial (tissue) pressure  P_im = (1 - xi) k P_LV(t) + xi P_pc, the linear transmural
 *       distribution used in coronary-flow models, k = intramyocardial (1 by default);
 *   wall compliance: the hole of permanent radius r_p in the elastic wall dilates under the
 *       transmural pressure p - P_im as Lame's cavity in an infinite medium, r = r_p (1 + (p - P_im)/(2 G));
 *   systolic compression: the myocardium outside the tissue damaged by the wound (radius r_d: the
 *       outermost torn ring of the lattice, or farther, the outermost tissue whose largest principal
 *       strain over all time reached damage_strain, solver/tract/strain.c; 0.2 by default, an assumed
 *       order of magnitude of the strain that disrupts myocytes, its influence shown in
 *       docs/validation.md) contracts in the plane of the wall with the area stretch
 *       lambda_A(t) = (1 + e(t) eps_c)(1 + e(t) eps_l), e(t) in [0, 1] the activation, eps_c and
 *       eps_l the peak systolic circumferential and longitudinal strains; the torn (passive)
 *       annulus keeps its area, so the opening loses the area pi r_d^2 (1 - lambda_A):
 *         a^2 = r_p^2 (1 + (p - P_im)/(2 G))^2 - r_d^2 (1 - lambda_A(t)),   closed where a^2 <= 0.
 * A small wound whose torn zone is wide compared with its permanent radius closes in systole;
 * a wide clean one stays open. The blood in the tract flows as Poiseuille flow in frusta
 * between nodes, R = 8 mu L (a0^2 + a0 a1 + a1^2) / (3 pi a0^3 a1^3), in series from the cavity
 * (P_LV) to the pericardium (P_pc), with the minor losses of a pipe at its ends: the sharp-edged
 * entrance K_in rho v_0^2 / 2 (K_in = 0.5) and the exit jet's kinetic energy K_out rho v_N^2 / 2
 * (K_out = 1), v = Q / (pi a^2). Without them a short wide tract would pass Poiseuille flows
 * at speeds far above the Bernoulli speed sqrt(2 dP / rho); with them the flow is bounded by
 * the orifice flow. Setting both to 0 gives pure Poiseuille segments. Since each node's aperture depends on its pressure, the
 * pressures are marched from the cavity for a trial flow Q (each node by fixed-point iteration
 * from above, which converges to the upper, stable branch; no fixed point means the tract
 * chokes), and Q is found by bisection so that the pressure at the outer end is P_pc; when the
 * tract chokes first the flow is the largest that passes (the Starling-resistor limit).
 *
 * Default cycle: 75 beats/min (0.8 s), LV pressure 8 mmHg at end-diastole, aortic valve
 * opening at 80 mmHg at 0.05 s, peak 120 mmHg at 0.15 s, aortic closure at 100 mmHg at 0.30 s,
 * end of isovolumic relaxation 6 mmHg at 0.38 s, filling minimum 3 mmHg, atrial kick 10 mmHg at
 * 0.74 s: the textbook Wiggers diagram of the left heart (e.g. Guyton & Hall, Textbook of
 * Medical Physiology, ch. 9; systole about a third of the cycle at 75 beats/min). Activation:
 * sin^2 rise to end-systole (0.30 s), cos^2 relaxation by 0.40 s. Peak systolic strains: the
 * pooled normal means of the meta-analysis of Yingchoncharoen et al. (J Am Soc Echocardiogr
 * 26:185, 2013): global circumferential -23.3%, global longitudinal -19.7%. At other heart rates
 * the default cycle is scaled uniformly in time (an approximation: systole shortens less than
 * diastole).
 */
#include "heart.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <wt/units.h>

#include "cavity.h"
#include "strain.h"
#include "target.h"

static const double dflt_t[] = {0.00, 0.05, 0.10, 0.15, 0.22, 0.30, 0.38, 0.45, 0.65, 0.74, 0.80};
static const double dflt_p_mmhg[] = {8, 80, 112, 120, 115, 100, 6, 3, 5, 10, 8};
#define DFLT_PERIOD 0.8
#define DFLT_T_ES 0.30
#define DFLT_T_RELAX 0.10

void wt__heart_default_cycle(wt_heart_spec *h, double period)
{
    h->period = period;
    h->default_waveform = 1;
    h->n_p = sizeof dflt_t / sizeof *dflt_t;
    for (size_t i = 0; i < h->n_p; i++) {
        h->p_t[i] = dflt_t[i] * period / DFLT_PERIOD;
        h->p_v[i] = dflt_p_mmhg[i] * WT_MMHG;
    }
}

void wt__heart_spec_free(wt_heart_spec *s) { free(s); }

static double periodic_interp(const double *t, const double *v, size_t n, double T, double x)
{
    x = fmod(x, T);
    if (x < 0) x += T;
    if (x >= t[n - 1]) { /* between the last sample and the period: hold (samples end at T) */
        return v[n - 1];
    }
    size_t lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (t[mid] <= x) lo = mid;
        else hi = mid;
    }
    double f = (x - t[lo]) / (t[hi] - t[lo]);
    return v[lo] + f * (v[hi] - v[lo]);
}

double wt__heart_pressure(const wt_heart_spec *h, double t)
{
    return periodic_interp(h->p_t, h->p_v, h->n_p, h->period, t);
}

double wt__heart_activation(const wt_heart_spec *h, double t)
{
    if (h->n_e) return periodic_interp(h->e_t, h->e_v, h->n_e, h->period, t);
    double x = fmod(t, h->period);
    if (x < 0) x += h->period;
    double sc = h->period / DFLT_PERIOD, tes = DFLT_T_ES * sc, trel = DFLT_T_RELAX * sc;
    if (x <= tes) {
        double c = sin(0.5 * M_PI * x / tes);
        return c * c;
    }
    if (x <= tes + trel) {
        double c = cos(0.5 * M_PI * (x - tes) / trel);
        return c * c;
    }
    return 0.0;
}

double wt__heart_frustum_resistance(double mu, double L, double a0, double a1)
{
    return 8.0 * mu * L * (a0 * a0 + a0 * a1 + a1 * a1) / (3.0 * M_PI * a0 * a0 * a0 * a1 * a1 * a1);
}

double wt__heart_aperture2(const wt_heart_spec *h, double r_perm, double r_damage, double G, double xi, double p,
                          double p_lv, double p_pc, double e)
{
    double pim = (1.0 - xi) * h->intramyocardial * p_lv + xi * p_pc;
    double dil = 1.0 + (p - pim) / (2.0 * G);
    if (!(dil > 0) || !(r_perm > 0)) return -1.0;
    double lam = (1.0 + e * h->strain_circumferential) * (1.0 + e * h->strain_longitudinal);
    return r_perm * r_perm * dil * dil - r_damage * r_damage * (1.0 - lam);
}

typedef struct march_ctx {
    const wt_heart_spec *h;
    const wt_heart_wall *w;
    double p_lv, p_pc, e, L;
} march_ctx;

static double node_a2(const march_ctx *m, size_t k, double p)
{
    double xi = (m->w->s[k] - m->w->s[0]) / m->L;
    return wt__heart_aperture2(m->h, m->w->r_perm[k], m->w->r_damage[k], m->w->G, xi, p, m->p_lv, m->p_pc, m->e);
}

/* Pressure at the outer end for flow q (-INFINITY when the tract chokes); the apertures are
 * written to a (may be NULL). */
static double march(const march_ctx *m, double q, double *a)
{
    const wt_heart_wall *w = m->w;
    double scale = fabs(m->p_lv) + fabs(m->p_pc) + 1.0;
    double kin = 0.5 * w->rho * m->h->entrance_loss, kout = 0.5 * w->rho * m->h->exit_loss;
    /* entrance: P_0 = P_LV - K_in rho v_0^2 / 2, v_0 from the aperture at P_0 (fixed point from above) */
    double P = m->p_lv, a2 = node_a2(m, 0, P);
    if (!(a2 > 0)) return -INFINITY;
    if (kin > 0 && q > 0) {
        int ok = 0;
        for (int it = 0; it < 500; it++) {
            a2 = node_a2(m, 0, P);
            if (!(a2 > 0)) return -INFINITY;
            double v = q / (M_PI * a2), Pn = m->p_lv - kin * v * v;
            if (fabs(Pn - P) <= 1e-12 * scale) {
                P = Pn;
                ok = 1;
                break;
            }
            P = Pn;
        }
        if (!ok) return -INFINITY;
        a2 = node_a2(m, 0, P);
        if (!(a2 > 0)) return -INFINITY;
    }
    double ak = sqrt(a2);
    if (a) a[0] = ak;
    for (size_t k = 0; k + 1 < w->n; k++) {
        double L = w->s[k + 1] - w->s[k];
        double Pn = P - q * wt__heart_frustum_resistance(w->mu, L, ak, ak), an = ak;
        int ok = 0;
        for (int it = 0; it < 500; it++) {
            double b2 = node_a2(m, k + 1, Pn);
            if (!(b2 > 0)) return -INFINITY;
            an = sqrt(b2);
            double Pnew = P - q * wt__heart_frustum_resistance(w->mu, L, ak, an);
            if (fabs(Pnew - Pn) <= 1e-12 * scale) {
                Pn = Pnew;
                ok = 1;
                break;
            }
            Pn = Pnew;
        }
        if (!ok) return -INFINITY;
        P = Pn;
        ak = an;
        if (a) a[k + 1] = ak;
    }
    double v = q / (M_PI * ak * ak);
    return P - kout * v * v; /* the jet's kinetic energy is lost in the pericardium */
}

void wt__heart_flow(const wt_heart_spec *h, const wt_heart_wall *w, double p_lv, double p_pc, double e, double *q,
                   int *open, double *a_min, double *q_open)
{
    march_ctx m = {h, w, p_lv, p_pc, e, w->s[w->n - 1] - w->s[0]};
    double Rr = 0;
    for (size_t k = 0; k + 1 < w->n; k++)
        Rr += wt__heart_frustum_resistance(w->mu, w->s[k + 1] - w->s[k], w->r_perm[k], w->r_perm[k + 1]);
    double dp = p_lv - p_pc;
    /* rigid tract: dP = R Q + c Q^2 with the minor losses c = rho/2 (K_in / A_0^2 + K_out / A_N^2) */
    double A0 = M_PI * w->r_perm[0] * w->r_perm[0], AN = M_PI * w->r_perm[w->n - 1] * w->r_perm[w->n - 1];
    double cq = 0.5 * w->rho * (h->entrance_loss / (A0 * A0) + h->exit_loss / (AN * AN));
    if (dp > 0 && Rr > 0 && isfinite(Rr))
        *q_open = cq > 0 ? 2.0 * dp / (Rr + sqrt(Rr * Rr + 4.0 * cq * dp)) : dp / Rr;
    else
        *q_open = 0.0;
    *q = 0;
    *open = 0;
    /* apertures with the whole tract at the cavity pressure: the most it can open */
    double amin = INFINITY;
    for (size_t k = 0; k < w->n; k++) {
        double a2 = node_a2(&m, k, p_lv);
        double a = a2 > 0 ? sqrt(a2) : -sqrt(-a2);
        if (a < amin) amin = a;
    }
    *a_min = amin;
    if (!(amin > 0) || !(dp > 0)) return;
    double R0 = 0;
    for (size_t k = 0; k + 1 < w->n; k++) {
        double a0 = sqrt(node_a2(&m, k, p_lv)), a1 = sqrt(node_a2(&m, k + 1, p_lv));
        R0 += wt__heart_frustum_resistance(w->mu, w->s[k + 1] - w->s[k], a0, a1);
    }
    double lo = 0, hi = 2.0 * dp / R0;
    for (int it = 0; it < 200 && march(&m, hi, NULL) > p_pc; it++) {
        lo = hi;
        hi *= 2;
    }
    for (int it = 0; it < 200 && hi - lo > 1e-13 * hi; it++) {
        double mid = 0.5 * (lo + hi);
        if (march(&m, mid, NULL) >= p_pc) lo = mid;
        else hi = mid;
    }
    *q = lo;
    *open = lo > 0;
    if (lo > 0) {
        double *a = malloc(w->n * sizeof *a);
        if (a && isfinite(march(&m, lo, a))) {
            amin = INFINITY;
            for (size_t k = 0; k < w->n; k++) amin = fmin(amin, a[k]);
            *a_min = amin;
        }
        free(a);
    }
}

/* ---- the stage ------------------------------------------------------------------------------ */

#define MAX_WALLS 16

void wt__bleeding_free(wt_bleeding *b)
{
    if (!b) return;
    for (size_t w = 0; w < b->n_walls; w++) free(b->walls[w].s); /* one block per wall */
    free(b->walls);
    free(b->t); /* one block for the series */
    free(b->open);
    free(b);
}

static int mat_is(const wt_target *tg, int idx, const char *name)
{
    const wt_material *m = idx >= 0 ? wt__target_material(tg, (size_t)idx) : NULL;
    return m && strcmp(m->name, name) == 0;
}

/* Arc length of the material change between stations ka < kb (bisection on the centreline). */
static double interface_s(const wt_tract *t, const wt_target *tg, size_t ka, size_t kb)
{
    const wt_tract_station *A = &t->st[ka], *B = &t->st[kb];
    int ma = A->material;
    double lo = 0, hi = 1;
    for (int it = 0; it < 60; it++) {
        double mid = 0.5 * (lo + hi);
        wt_vec3 x = wt_v3_add(A->c, wt_v3_scale(wt_v3_sub(B->c, A->c), mid));
        if (wt__target_material_index_at(tg, x) == ma) lo = mid;
        else hi = mid;
    }
    return A->s + 0.5 * (lo + hi) * (B->s - A->s);
}

/* The nodes of the wall crossing of stations k0..k1, from the cavity outward (dir -1: the
 * cavity lies after k1, +1: before k0): the two interfaces and the stations between. */
static wt_status wall_nodes(const wt_heart_spec *h, const wt_tract *t, const wt_target *tg, size_t k0, size_t k1,
                            int dir, wt_bleed_wall *W)
{
    size_t m = k1 - k0 + 3;
    W->n = m;
    W->s = malloc(4 * m * sizeof(double));
    if (!W->s) return WT_ENOMEM;
    W->r_perm = W->s + m;
    W->r_damage = W->r_perm + m;
    W->xi = W->r_damage + m;
    double s_cav = dir < 0 ? interface_s(t, tg, k1, k1 + 1) : interface_s(t, tg, k0 - 1, k0);
    double s_out = dir < 0 ? (k0 > 0 ? interface_s(t, tg, k0 - 1, k0) : t->st[k0].s) : interface_s(t, tg, k1, k1 + 1);
    for (size_t i = 0; i < m; i++) {
        size_t ks;
        double sv;
        if (i == 0) {
            ks = dir < 0 ? k1 : k0;
            sv = s_cav;
        } else if (i == m - 1) {
            ks = dir < 0 ? k0 : k1;
            sv = s_out;
        } else {
            ks = dir < 0 ? k1 - (i - 1) : k0 + (i - 1);
            sv = t->st[ks].s;
        }
        W->s[i] = fabs(sv - s_cav);
        W->r_perm[i] = t->st[ks].r_perm;
        double rds = wt__strain_damage_radius(t, ks, h->damage_strain, WT_STRAIN_INFINITE, 20.0);
        W->r_damage[i] = fmax(fmax(t->st[ks].r_damage, t->st[ks].r_perm), isfinite(rds) ? rds : 0.0);
    }
    if (W->s[m - 1] == W->s[m - 2] && m > 2) W->s[m - 1] += 1e-9; /* entry at s = 0: keep nodes distinct */
    for (size_t i = 0; i < m; i++) W->xi[i] = W->s[i] / W->s[m - 1];
    return WT_OK;
}

/* The bleeding paths: every run of wall stations with the cavity on one side and an outside on
 * the other becomes a wall of b (at most MAX_WALLS); the others count as blind. Also the wall's
 * shear modulus (the spec's, else the first wall station's material's, else the library's). */
static wt_status find_walls(const wt_heart_spec *h, const wt_tract *t, const wt_target *tg, wt_bleeding *b)
{
    size_t n = t->n;
    double G_wall = h->shear_modulus;
    for (size_t k = 0; k < n;) {
        if (!mat_is(tg, t->st[k].material, h->wall_material)) {
            k++;
            continue;
        }
        size_t k0 = k;
        while (k < n && mat_is(tg, t->st[k].material, h->wall_material)) k++;
        size_t k1 = k - 1;
        if (!isfinite(G_wall)) G_wall = wt__target_material(tg, (size_t)t->st[k0].material)->prop[WT_MP_SHEAR_MODULUS];
        int cav_right = k1 + 1 < n && mat_is(tg, t->st[k1 + 1].material, h->cavity_material);
        int cav_left = k0 > 0 && mat_is(tg, t->st[k0 - 1].material, h->cavity_material);
        int out_right = k1 + 1 < n && !cav_right, out_left = k0 > 0 && !cav_left;
        /* a path needs the cavity on one side and an outside on the other */
        int dir = cav_right && (out_left || k0 == 0) ? -1 : cav_left && out_right ? +1 : 0;
        if (!dir || b->n_walls == MAX_WALLS) {
            b->blind_walls++;
            continue;
        }
        if (wall_nodes(h, t, tg, k0, k1, dir, &b->walls[b->n_walls]) != WT_OK) return WT_ENOMEM;
        b->n_walls++;
    }
    const wt_material *wm = wt_material_find(h->wall_material);
    b->wall_shear_modulus = isfinite(G_wall) ? G_wall : wm ? wm->prop[WT_MP_SHEAR_MODULUS] : NAN;
    return WT_OK;
}

/* The time series: the flow through every wall at each instant, summed. */
static wt_status march_beats(const wt_heart_spec *h, wt_bleeding *b, wt_progress *pg)
{
    double dt = h->period / (double)h->steps_per_beat;
    for (size_t i = 0; i < b->n; i++) {
        if ((i & 63) == 0) {
            wt_status s = wt_progress_check(pg);
            if (s != WT_OK) return s;
            wt_progress_report(pg, (double)i / (double)b->n, "bleeding");
        }
        double tt = i * dt, plv = wt__heart_pressure(h, tt), e = wt__heart_activation(h, tt);
        double q = 0, qopen = 0, amin = INFINITY;
        int open = 0;
        for (size_t w = 0; w < b->n_walls; w++) {
            const wt_bleed_wall *W = &b->walls[w];
            wt_heart_wall hw = {W->n, W->s, W->r_perm, W->r_damage, b->wall_shear_modulus, h->blood_viscosity,
                                h->blood_density};
            double qw, qow, aw;
            int ow;
            wt__heart_flow(h, &hw, plv, h->pericardial_pressure, e, &qw, &ow, &aw, &qow);
            q += qw;
            qopen += qow;
            open |= ow;
            if (aw < amin) amin = aw;
        }
        double dp = plv - h->pericardial_pressure;
        b->t[i] = tt;
        b->pressure_lv[i] = plv;
        b->activation[i] = e;
        b->flow[i] = q;
        b->flow_always_open[i] = qopen;
        b->conductance[i] = dp > 0 ? q / dp : 0.0;
        b->aperture_min[i] = b->n_walls ? amin : NAN;
        b->open[i] = open;
    }
    return WT_OK;
}

/* Volumes (trapezoidal), open fraction and means of the series. */
static void summarise(wt_bleeding *b, double dt)
{
    double vol = 0, vol_open = 0;
    size_t n_open = 0, nt = b->n;
    for (size_t i = 0; i < nt; i++) {
        if (i > 0) {
            vol += 0.5 * (b->flow[i] + b->flow[i - 1]) * dt;
            vol_open += 0.5 * (b->flow_always_open[i] + b->flow_always_open[i - 1]) * dt;
        }
        if (i + 1 < nt && b->open[i]) n_open++;
    }
    b->open_fraction = nt > 1 ? (double)n_open / (double)(nt - 1) : 0.0;
    b->volume_lost = vol;
    b->volume_lost_always_open = vol_open;
    b->duration = (nt - 1) * dt;
    b->mean_flow = nt > 1 ? vol / ((nt - 1) * dt) : 0.0;
}

wt_status wt__heart_run(const wt_heart_spec *h, const wt_tract *t, const wt_target *tg, wt_bleeding **out,
                       wt_progress *pg)
{
    *out = NULL;
    size_t nt = (size_t)(h->beats * h->steps_per_beat) + 1;
    wt_bleeding *b = calloc(1, sizeof *b);
    if (b) {
        b->walls = calloc(MAX_WALLS, sizeof *b->walls);
        b->t = malloc(7 * nt * sizeof *b->t);
        b->open = malloc(nt * sizeof *b->open);
    }
    if (!b || !b->walls || !b->t || !b->open) {
        wt__bleeding_free(b);
        return wt_error_set(wt_progress_error(pg), WT_ENOMEM, "", "out of memory");
    }
    b->n = nt;
    b->pressure_lv = b->t + nt;
    b->activation = b->pressure_lv + nt;
    b->flow = b->activation + nt;
    b->flow_always_open = b->flow + nt;
    b->conductance = b->flow_always_open + nt;
    b->aperture_min = b->conductance + nt;
    b->beats = h->beats;
    b->period = h->period;
    b->pericardial_pressure = h->pericardial_pressure;
    b->blood_viscosity = h->blood_viscosity;
    b->blood_density = h->blood_density;
    b->export_interval = h->export_interval;
    snprintf(b->compartment, sizeof b->compartment, "%s", h->compartment);
    b->engine_time_step = h->engine_time_step;
    snprintf(b->pulse_compartment, sizeof b->pulse_compartment, "%s", h->pulse_compartment);
    snprintf(b->pulse_patient_file, sizeof b->pulse_patient_file, "%s", h->pulse_patient_file);
    snprintf(b->biogears_patient_file, sizeof b->biogears_patient_file, "%s", h->biogears_patient_file);
    wt_status s = find_walls(h, t, tg, b);
    if (s != WT_OK) s = wt_error_set(wt_progress_error(pg), WT_ENOMEM, "", "out of memory");
    if (s == WT_OK) s = march_beats(h, b, pg);
    if (s != WT_OK) {
        wt__bleeding_free(b);
        return s;
    }
    summarise(b, h->period / (double)h->steps_per_beat);
    wt_progress_report(pg, 1.0, "bleeding");
    *out = b;
    return WT_OK;
}
