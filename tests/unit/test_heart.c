/* test_heart.c - the beating-heart bleeding model (solver/tract/heart.c): the conductance against
 * Poiseuille's closed forms (uniform tube, cone) and a quadrature of a smooth profile (second-
 * order convergence of the frusta); the compliant tract against its closed-form flow; the
 * rigid limit; choking independent of the downstream pressure (Starling resistor); systolic
 * closure of a small torn wound and not of a clean wide one; the waveform; the stage on a
 * tract built here through a myocardium-blood target, with its Pulse and BioGears exports; and
 * the section's errors with their JSON pointers. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cavity.h"
#include "check.h"
#include "fixture.h"
#include "heart.h"
#include "report.h"
#include "target.h"
#include "tract_case.h"
#include "tract_json.h"
#include <wt/units.h>

static wt_heart_spec *spec_from(const char *json, wt_error *err)
{
    json_error_t je;
    json_t *sec = json ? json_loads(json, 0, &je) : NULL;
    json_t *res = json_object();
    wt_parser p;
    wt__parser_init(&p, err);
    wt__parser_push(&p, "heart");
    wt_heart_spec *h = NULL;
    wt__heart_spec_parse(&p, sec, res, &h);
    json_decref(sec);
    json_decref(res);
    return h;
}

typedef struct prof {
    double a0, mu, L;
} prof;
static double prof_a(const prof *p, double s) { return p->a0 * (1 + 0.3 * sin(M_PI * s / p->L)); }
static double integrand(double s, void *v)
{
    const prof *p = v;
    double a = prof_a(p, s);
    return 8 * p->mu / (M_PI * a * a * a * a);
}

typedef struct cone_prof {
    double a0, a1, mu, L;
} cone_prof;
static double cone_integrand(double s, void *v)
{
    const cone_prof *c = v;
    double as = c->a0 + (c->a1 - c->a0) * s / c->L;
    return 8 * c->mu / (M_PI * as * as * as * as);
}

static void check_poiseuille(void)
{
    double mu = 3.5e-3, L = 0.01, a = 4e-4;
    CHECK_REL(wt__heart_frustum_resistance(mu, L, a, a), 8 * mu * L / (M_PI * pow(a, 4)), 1e-14,
              "uniform tube: R = 8 mu L / (pi a^4)");
    /* cone: a(s) linear from a to 2a; the frustum formula against GSL's quadrature of 8 mu / (pi a^4) */
    double cone, abserr0;
    {
        cone_prof cp = {a, 2 * a, mu, L};
        gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
        gsl_function F = {cone_integrand, &cp};
        gsl_integration_qags(&F, 0, L, 0, 1e-13, 200, w, &cone, &abserr0);
        gsl_integration_workspace_free(w);
    }
    CHECK_REL(wt__heart_frustum_resistance(mu, L, a, 2 * a), cone, 1e-11, "cone: frustum formula = integral of 8 mu / pi a^4");
    /* smooth profile: frusta in series converge at second order to the GSL quadrature */
    prof p = {a, mu, L};
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
    gsl_function F = {integrand, &p};
    double ref, abserr;
    gsl_integration_qags(&F, 0, L, 0, 1e-13, 1000, w, &ref, &abserr);
    gsl_integration_workspace_free(w);
    double errs[3];
    int ns[3] = {10, 20, 40};
    for (int k = 0; k < 3; k++) {
        double R = 0;
        for (int i = 0; i < ns[k]; i++) {
            double s0 = L * i / ns[k], s1 = L * (i + 1) / ns[k];
            R += wt__heart_frustum_resistance(mu, s1 - s0, prof_a(&p, s0), prof_a(&p, s1));
        }
        errs[k] = fabs(R - ref) / ref;
    }
    CHECK(errs[2] < 1e-3 && errs[0] / errs[1] > 3.5 && errs[1] / errs[2] > 3.5,
          "series of frusta -> quadrature, second order: %.2g %.2g %.2g", errs[0], errs[1], errs[2]);
}

static void check_flow(void)
{
    wt_error err = {0};
    wt_heart_spec *h = spec_from("{\"intramyocardial\": 0, \"strain_circumferential\": 0, \"strain_longitudinal\": 0, "
                                 "\"entrance_loss\": 0, \"exit_loss\": 0}",
                                 &err);
    CHECK(h != NULL, "heart section parses (%s)", err.message);
    double L = 0.012, r = 5e-4, G = 8e3, mu = 3.5e-3;
    int nn[3] = {11, 21, 41};
    double errs[3];
    double plv = 120 * WT_MMHG, ppc = 0;
    double exact = M_PI * pow(r, 4) / (8 * mu * L) * (2 * G / 5) * (pow(1 + plv / (2 * G), 5) - pow(1 + ppc / (2 * G), 5));
    for (int k = 0; k < 3; k++) {
        int n = nn[k];
        double *s = malloc(3 * n * sizeof *s), *rp = s + n, *rd = rp + n;
        for (int i = 0; i < n; i++) {
            s[i] = L * i / (n - 1);
            rp[i] = r;
            rd[i] = r;
        }
        wt_heart_wall w = {(size_t)n, s, rp, rd, G, mu, 1060};
        double q, amin, qo;
        int open;
        wt__heart_flow(h, &w, plv, ppc, 0.7, &q, &open, &amin, &qo);
        errs[k] = fabs(q - exact) / exact;
        if (k == 2) {
            CHECK(open && amin > r, "pressurised tract dilates (a_min %.4g > r_p %.4g m)", amin, r);
            CHECK_REL(qo, (plv - ppc) * M_PI * pow(r, 4) / (8 * mu * L), 1e-12, "always-open flow = Poiseuille");
        }
        free(s);
    }
    CHECK(errs[2] < 1e-3 && errs[0] / errs[1] > 3 && errs[1] / errs[2] > 3,
          "compliant tract -> closed form pi r^4 2G/(40 mu L) [(1+P/2G)^5 - 1], second order: %.2g %.2g %.2g", errs[0],
          errs[1], errs[2]);
    /* rigid limit */
    {
        double s[5], rp[5], rd[5];
        for (int i = 0; i < 5; i++) s[i] = L * i / 4, rp[i] = r, rd[i] = r;
        wt_heart_wall w = {5, s, rp, rd, 1e15, mu, 1060};
        double q, amin, qo;
        int open;
        wt__heart_flow(h, &w, plv, ppc, 0.0, &q, &open, &amin, &qo);
        CHECK_REL(q, qo, 1e-9, "stiff wall: compliant flow = always-open Poiseuille flow");
    }
    /* rigid wall with the minor losses: the marched flow = the quadratic closed form
     * dP = R Q + rho/2 (K_in + K_out) Q^2 / A^2; and it stays below the orifice flow */
    {
        wt_heart_spec hl = *h;
        hl.entrance_loss = 0.5;
        hl.exit_loss = 1.0;
        double s[9], rp[9], rd[9];
        for (int i = 0; i < 9; i++) s[i] = 0.004 * i / 8, rp[i] = 1e-3, rd[i] = 1e-3;
        wt_heart_wall w = {9, s, rp, rd, 1e15, mu, 1060};
        double q, amin, qo;
        int open;
        wt__heart_flow(&hl, &w, plv, ppc, 0.0, &q, &open, &amin, &qo);
        double Rr = 8 * mu * 0.004 / (M_PI * 1e-12), A = M_PI * 1e-6, c = 0.5 * 1060 * 1.5 / (A * A);
        double qq = (-Rr + sqrt(Rr * Rr + 4 * c * plv)) / (2 * c);
        CHECK_REL(q, qq, 1e-8, "rigid tract with entrance and exit losses = quadratic closed form (%.5g m3/s)", q);
        CHECK_REL(qo, qq, 1e-12, "always-open flow with the same losses");
        CHECK(q < A * sqrt(2 * plv / 1060), "flow below the Bernoulli orifice flow");
    }
    /* contraction narrows the tract: less flow at full activation, none once it closes; more
     * flow at a higher ventricular pressure */
    {
        wt_heart_spec hh = *h;
        hh.strain_circumferential = -0.2;
        hh.strain_longitudinal = -0.15;
        double s[21], rp[21], rd[21];
        for (int i = 0; i < 21; i++) s[i] = L * i / 20, rp[i] = r, rd[i] = 1.2 * r;
        wt_heart_wall w = {21, s, rp, rd, G, mu, 1060};
        double q0, q5, q1, qhi, amin, qo;
        int open0, open1;
        wt__heart_flow(&hh, &w, plv, ppc, 0.0, &q0, &open0, &amin, &qo);
        wt__heart_flow(&hh, &w, plv, ppc, 0.5, &q5, &open0, &amin, &qo);
        wt__heart_flow(&hh, &w, 1.2 * plv, ppc, 0.5, &qhi, &open0, &amin, &qo);
        rd[10] = 4 * r; /* one node torn wide: closes at full contraction */
        wt__heart_flow(&hh, &w, plv, ppc, 1.0, &q1, &open1, &amin, &qo);
        CHECK(q5 < q0 && qhi > q5, "contraction narrows the tract (%.4g < %.4g), pressure widens it (%.4g)", q5, q0, qhi);
        CHECK(q1 == 0 && !open1 && amin < 0, "a node closed at full contraction stops the flow");
    }
    wt__heart_spec_free(h);
}

static void check_waveform(void)
{
    wt_error err = {0};
    wt_heart_spec *h = spec_from(NULL, &err);
    CHECK(h && h->beats == 5 && fabs(h->period - 0.8) < 1e-15, "defaults: 5 beats at 75 per minute");
    CHECK_REL(wt__heart_pressure(h, 0.15), 120 * WT_MMHG, 1e-12, "peak systolic 120 mmHg at 0.15 s");
    CHECK_REL(wt__heart_pressure(h, 0.8 + 0.15), 120 * WT_MMHG, 1e-12, "periodic");
    CHECK_REL(wt__heart_pressure(h, 0.0), 8 * WT_MMHG, 1e-12, "end-diastolic 8 mmHg");
    CHECK_REL(wt__heart_activation(h, 0.30), 1.0, 1e-12, "full activation at end-systole");
    CHECK(wt__heart_activation(h, 0.6) == 0 && wt__heart_activation(h, 0.0) == 0, "relaxed in diastole");
    wt__heart_spec_free(h);
    h = spec_from("{\"heart_rate\": \"60 1/min\"}", &err);
    CHECK(h && fabs(h->period - 1.0) < 1e-12 && fabs(wt__heart_pressure(h, 0.15 / 0.8) - 120 * WT_MMHG) < 1e-9,
          "60 per minute: the cycle scaled to 1 s");
    wt__heart_spec_free(h);
    h = spec_from("{\"pressure\": [[0, \"10 mmHg\"], [\"0.2 s\", \"100 mmHg\"], [\"0.9 s\", \"10 mmHg\"]], "
                  "\"activation\": [[0, 0], [0.3, 1], [0.9, 0]]}",
                  &err);
    CHECK(h && fabs(h->period - 0.9) < 1e-15, "user waveform: period from its last sample");
    CHECK_REL(wt__heart_pressure(h, 0.1), 55 * WT_MMHG, 1e-12, "user waveform interpolated linearly");
    CHECK_REL(wt__heart_activation(h, 0.15), 0.5, 1e-12, "user activation interpolated linearly");
    wt__heart_spec_free(h);
}

static void reject(const char *json, wt_status want, const char *path)
{
    wt_error err = {0};
    wt_heart_spec *h = spec_from(json, &err);
    CHECK(!h && err.status == want && strcmp(err.path, path) == 0, "rejected at '%s' (%s): got %d at '%s'", path,
          err.message, err.status, err.path);
    wt__heart_spec_free(h);
}

static void check_errors(void)
{
    reject("{\"pressure\": []}", WT_EINVAL, "/heart/pressure");
    reject("{\"pressure\": [[0, 1000]]}", WT_EINVAL, "/heart/pressure");
    reject("{\"pressure\": [[0, 1000], [0.5, 2000], [0.4, 1000]]}", WT_EINVAL, "/heart/pressure/2/0");
    reject("{\"pressure\": [[0, 1000], [0.5, 2000], [0.5, 1000]]}", WT_EINVAL, "/heart/pressure/2/0");
    reject("{\"pressure\": [[0.1, 1000], [0.5, 2000]]}", WT_EINVAL, "/heart/pressure/0/0");
    reject("{\"pressure\": [[0, 1000], [0.5]]}", WT_EINVAL, "/heart/pressure/1");
    reject("{\"pressure\": [[0, 1000], [0.5, \"3 m\"]]}", WT_EUNIT, "/heart/pressure/1/1");
    reject("{\"pressure\": \"normal\"}", WT_EINVAL, "/heart/pressure");
    reject("{\"heart_rate\": \"70 1/min\", \"pressure\": [[0, 1], [1, 2]]}", WT_EINVAL, "/heart/heart_rate");
    reject("{\"heart_rate\": \"1000 1/min\"}", WT_ERANGE, "/heart/heart_rate");
    reject("{\"activation\": [[0, 0], [0.3, 1.5]]}", WT_ERANGE, "/heart/activation/1/1");
    reject("{\"activation\": [[0, 0], [0.3, 1], [0.9, 0]]}", WT_ERANGE, "/heart/activation/2");
    reject("{\"beats\": 0}", WT_ERANGE, "/heart/beats");
    reject("{\"strain_circumferential\": 0.1}", WT_ERANGE, "/heart/strain_circumferential");
    reject("{\"shear_modulus\": -1}", WT_ERANGE, "/heart/shear_modulus");
    reject("{\"beets\": 3}", WT_EINVAL, "/heart/beets");
}

/* A tract along x through 1 cm of myocardium into blood; r_damage / r_perm sets the wound. */
static wt_tract *wall_tract(double rp, double rd)
{
    wt_tract *t = calloc(1, sizeof *t);
    t->n = 31;
    t->st = calloc(t->n, sizeof *t->st);
    t->n_hist = 2;
    t->tau = calloc(2, sizeof(double));
    t->tau[1] = 0.1;
    for (size_t k = 0; k < t->n; k++) {
        wt_tract_station *S = &t->st[k];
        S->s = 0.0005 * k;
        S->c = wt_v3(S->s, 0, 0);
        S->T = wt_v3(1, 0, 0);
        S->N = wt_v3(0, 1, 0);
        int myo = S->s < 0.01;
        S->material = myo ? 0 : 1;
        S->r_perm = myo ? rp : 0;
        S->r_damage = myo ? rd : 0;
        S->r_initial = 1.5e-3;
        S->hist = calloc(2, sizeof(double));
    }
    return t;
}

static void check_stage(void)
{
    wt_target *tg = fixture_wall_on_blood(0.01);
    wt_error err = {0};
    wt_heart_spec *h = spec_from("{\"steps_per_beat\": 200}", &err);
    /* a small wound torn well beyond its permanent radius: closes in systole */
    wt_tract *t = wall_tract(4e-4, 1.0e-3);
    wt_bleeding *b = NULL;
    CHECK(wt__heart_run(h, t, tg, &b, NULL) == WT_OK && b, "bleeding stage runs");
    double of = b->open_fraction, v = b->volume_lost, vo = b->volume_lost_always_open;
    CHECK(b->n_walls == 1, "the tract connects the cavity to the outside");
    CHECK(of > 0 && of < 1, "small torn wound: pulsatile bleeding, open fraction %.3f", of);
    CHECK(v > 0 && v < vo, "volume lost %.4g mL below the always-open estimate %.4g mL", v * 1e6, vo * 1e6);
    CHECK(b->n == 1001, "5 beats x 200 steps + 1 samples");
    /* open only when the wall is relaxed enough */
    int consistent = 1;
    for (size_t i = 0; i < b->n; i++)
        if (b->activation[i] > 0.999) consistent &= b->open[i] == 0;
    CHECK(consistent, "closed at peak systolic contraction");
    /* volume from the flow series */
    double acc = 0;
    for (size_t i = 1; i < b->n; i++) acc += 0.5 * (b->flow[i] + b->flow[i - 1]) * (b->t[i] - b->t[i - 1]);
    CHECK_REL(acc, v, 1e-12, "volume lost = integral of the flow");
    json_t *o = wt__bleeding_to_json(b);
    CHECK(json_is_true(json_object_get(o, "connected")) && json_array_size(json_object_get(o, "flow_m3ps")) == b->n &&
              json_real_value(json_object_get(o, "volume_lost_m3")) == v,
          "bleeding JSON: connected, the flow series and the volume");
    wt__bleeding_free(b);
    /* exports */
    json_t *res = json_pack("{s:O}", "bleeding", o);
    char *buf;
    size_t len;
    CHECK(wt_report_export(res, "bleeding", WT_FMT_PULSE, &buf, &len, &err) == WT_OK, "Pulse scenario exported");
    json_error_t je;
    json_t *pu = json_loadb(buf, len, 0, &je);
    json_t *acts = json_object_get(pu, "AnyAction");
    /* replay of Pulse's scenario executor: (int)((t + spare) / dt) steps per AdvanceTime */
    const double dt = 0.02;
    double pv = 0, spare = 0, rate = -1;
    long steps = 0;
    int well_formed = json_array_size(acts) > 2 && json_is_object(json_object_get(pu, "PatientConfiguration"));
    for (size_t i = 0; i < json_array_size(acts); i++) {
        json_t *a = json_array_get(acts, i), *hem = json_object_get(json_object_get(a, "PatientAction"), "Hemorrhage");
        json_t *at = json_object_get(a, "AdvanceTime");
        if (hem) {
            json_t *sv = json_object_get(json_object_get(hem, "FlowRate"), "ScalarVolumePerTime");
            well_formed &= strcmp(json_string_value(json_object_get(sv, "Unit")), "mL/s") == 0 &&
                           strcmp(json_string_value(json_object_get(hem, "Compartment")), "Aorta") == 0;
            rate = json_real_value(json_object_get(sv, "Value"));
            well_formed &= i % 2 == 0;
        } else if (at) {
            json_t *st = json_object_get(json_object_get(at, "Time"), "ScalarTime");
            well_formed &= strcmp(json_string_value(json_object_get(st, "Unit")), "s") == 0 && i % 2 == 1;
            double tt = json_real_value(json_object_get(st, "Value")) + spare;
            int count = (int)(tt / dt);
            spare = tt - count * dt;
            pv += rate * count * dt;
            steps += count;
        } else {
            well_formed = 0;
        }
    }
    CHECK(well_formed && rate == 0, "Pulse: Hemorrhage (Aorta, FlowRate mL/s) and AdvanceTime alternate, ending at zero");
    CHECK_REL(pv * 1e-6, v, 1e-9, "Pulse: replayed rates x engine steps = volume lost (%.5g mL)", pv);
    CHECK(steps == 200, "Pulse: the executor runs 200 steps of 0.02 s, the 5 beats (%ld)", steps);
    json_decref(pu);
    free(buf);
    CHECK(wt_report_export(res, "bleeding", WT_FMT_BIOGEARS, &buf, &len, &err) == WT_OK, "BioGears scenario exported");
    int nh = 0, nt = 0, units_ok = 1;
    double bv = 0, brate = 0;
    long bsteps = 0;
    for (const char *c = buf; (c = strstr(c, "<Action ")); c++) {
        if (strncmp(c, "<Action xsi:type=\"HemorrhageData\" Compartment=\"Myocardium\">", 59) == 0) {
            const char *ir = strstr(c, "<InitialRate value=\"");
            brate = strtod(ir + 20, NULL);
            const char *end = strstr(ir, "</Action>"), *unit = strstr(ir, "unit=\"mL/min\"");
            units_ok &= unit && end && unit < end;
            nh++;
        } else if (strncmp(c, "<Action xsi:type=\"AdvanceTimeData\">", 35) == 0) {
            const char *tv = strstr(c, "<Time value=\"");
            long count = (long)(strtod(tv + 13, NULL) / dt) + 1; /* BioGears' executor: int(t/dt) + 1 steps */
            bv += brate / 60.0 * (double)count * dt;
            bsteps += count;
            nt++;
        }
    }
    CHECK(units_ok, "BioGears: InitialRate in mL/min");
    CHECK(nh == nt + 1 && nt > 1, "BioGears: HemorrhageData (Myocardium) / AdvanceTimeData alternate (%d, %d)", nh, nt);
    CHECK_REL(bv * 1e-6, v, 1e-9, "BioGears: replayed InitialRate (mL/min) x engine steps = volume lost");
    CHECK(bsteps == 200, "BioGears: the executor runs 200 steps (%ld)", bsteps);
    CHECK(strstr(buf, "<?xml") == buf && strstr(buf, "<Scenario ") && strstr(buf, "</Actions>\n</Scenario>"), "BioGears: a Scenario document");
    free(buf);
    CHECK(wt_report_export(res, "bleeding", WT_FMT_VTK, &buf, &len, &err) == WT_EUNSUPPORTED, "no VTK of the bleeding");
    json_decref(res);
    json_decref(o);
    wt__tract_free(t);
    /* a clean wide wound stays open */
    t = wall_tract(1.2e-3, 1.2e-3);
    wt__heart_run(h, t, tg, &b, NULL);
    of = b ? b->open_fraction : NAN;
    CHECK(of == 1.0, "clean wide wound: open all the time (%.3f)", of);
    wt__bleeding_free(b);
    wt__tract_free(t);
    /* a blind tract (ends in the wall) does not bleed */
    t = wall_tract(4e-4, 1e-3);
    t->n = 15;
    wt__heart_run(h, t, tg, &b, NULL);
    CHECK(b && b->n_walls == 0 && b->volume_lost == 0 && b->blind_walls == 1, "a blind tract does not bleed");
    o = b ? wt__bleeding_to_json(b) : NULL;
    CHECK(json_is_false(json_object_get(o, "connected")) && json_real_value(json_object_get(o, "volume_lost_m3")) == 0 &&
              json_array_size(json_object_get(o, "flow_m3ps")) > 1,
          "bleeding JSON of a blind tract: not connected, its flow series there and zero (wt_run adds the reason)");
    json_decref(o);
    wt__bleeding_free(b);
    t->n = 31;
    wt__tract_free(t);
    wt__heart_spec_free(h);
    wt__target_free(tg);
}

int main(void)
{
    gsl_set_error_handler_off();
    check_poiseuille();
    check_flow();
    check_waveform();
    check_errors();
    check_stage();
    return check_done();
}
