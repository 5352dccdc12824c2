/* test_waves_circ_fe.c - the circumferential model's finite-element method (circ_fe.h) through the
 * case interface: against the Galerkin method, the symmetry mapping of stations, a fixed mesh, the
 * method's errors and cancellation. */
#include <math.h>
#include <stdatomic.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "waves/circ.h"
#include "waves/circ_fe.h"
#include "waves/waves.h"
#include <wt/wt.h>

static const char CASE[] =
    "{\"waves\": {\"model\": \"plane_strain\", \"r_inner\": \"0.635 cm\", \"r_outer\": \"7.62 cm\", \"material\": "
    "{\"E\": \"3.1e9 dyn/cm2\", \"density\": \"0.93 g/cm3\", \"poisson\": 0.48}, \"inhomogeneity\": {\"circumferential\": "
    "{\"E_cos\": [[2, 0.5]]%s}}, \"load\": {\"kind\": \"pressure\", \"amplitude\": \"1 Pa\", \"history\": [[\"0 us\", 0], "
    "[\"1 us\", 1], [\"9 us\", 1], [\"10 us\", 0]]}, \"stations\": [{\"r\": \"0.635 cm\", \"theta\": \"0 deg\"}, {\"r\": "
    "\"0.635 cm\", \"theta\": \"45 deg\"}, {\"r\": \"0.635 cm\", \"theta\": \"90 deg\"}, {\"r\": \"1.27 cm\", \"theta\": "
    "\"45 deg\"}, {\"r\": \"1.27 cm\", \"theta\": \"135 deg\"}, {\"r\": \"1.27 cm\", \"theta\": \"-45 deg\"}, {\"r\": "
    "\"1.27 cm\", \"theta\": \"225 deg\"}], \"duration\": \"60 us\", \"samples\": 61%s}, \"outputs\": [\"waves\"]}";

/* Runs the case with the extra text (method, modes); returns the result (NULL on error, err set). */
static wt_result *run(const char *method, const char *modes, wt_error *err)
{
    char text[2048];
    snprintf(text, sizeof text, CASE, method, modes);
    wt_case *c = NULL;
    wt_result *r = NULL;
    wt_progress pg;
    wt_progress_init(&pg);
    if (wt_case_parse(text, strlen(text), &c, err) == WT_OK && wt_run(c, &r, &pg) != WT_OK) *err = pg.err;
    wt_case_free(c);
    return r;
}

static json_t *series(const wt_result *r, size_t k, const char *key)
{
    return json_object_get(json_array_get(json_object_get(json_object_get(wt_result_json(r), "waves"), "stations"), k), key);
}

/* max |a - b| over the series of station k, against the peak of b. */
static double rel_diff(const wt_result *a, size_t ka, const wt_result *b, size_t kb, const char *key, double sign)
{
    json_t *x = series(a, ka, key), *y = series(b, kb, key);
    double d = 0, pk = 0;
    for (size_t i = 0; i < json_array_size(y); i++) {
        double u = json_real_value(json_array_get(x, i)), v = json_real_value(json_array_get(y, i));
        d = fmax(d, fabs(sign * u - v));
        pk = fmax(pk, fabs(v));
    }
    return pk > 0 ? d / pk : INFINITY;
}

int main(void)
{
    wt_init();
    wt_error err = {0};
    wt_result *fe = run("", "", &err), *gal = run(", \"method\": \"galerkin\"", ", \"modes\": [5, 40]", &err);
    CHECK(fe && gal, "both methods run (%s)", err.message);
    if (!fe || !gal) return check_done();
    json_t *info = json_object_get(json_object_get(wt_result_json(fe), "waves"), "modes");
    CHECK(!strcmp(json_string_value(json_object_get(info, "method")), "finite_elements"), "finite elements by default");
    for (size_t k = 0; k < 4; k++) {
        double e = rel_diff(fe, k, gal, k, "u_m", 1);
        CHECK(e < 0.08, "station %zu: u history, finite elements vs the coarse Galerkin 5 x 40 within 8 %% of peak (%.2f %%; against Galerkin 8 x 150: val_waves_circ)", k, 100 * e);
    }
    double ev = rel_diff(fe, 3, gal, 3, "v_m", 1);
    CHECK(ev < 0.10, "u(2 r_p, 45 deg): v history within 10 %% of peak (%.2f %%)", 100 * ev);
    /* E(theta) ~ cos 2 theta: symmetric about 0 and 90 deg; 135, -45 deg reflect 45 deg, 225 deg repeats it */
    CHECK(rel_diff(fe, 4, fe, 3, "u_m", 1) < 1e-12 && rel_diff(fe, 4, fe, 3, "v_m", -1) < 1e-12,
          "135 deg: u as at 45 deg, v reversed");
    CHECK(rel_diff(fe, 5, fe, 3, "u_m", 1) < 1e-12 && rel_diff(fe, 5, fe, 3, "tau_rt_pa", -1) < 1e-12,
          "-45 deg: u as at 45 deg, tau_rt reversed");
    CHECK(rel_diff(fe, 6, fe, 3, "v_m", 1) < 1e-12, "225 deg: the field of 45 deg");
    CHECK(rel_diff(gal, 4, gal, 3, "v_m", -1) < 1e-9, "Galerkin: the same symmetry (v reversed at 135 deg)");
    wt_result_free(gal);
    wt_result *fixed = run("", ", \"modes\": [6, 12]", &err);
    json_t *fi = json_object_get(json_object_get(wt_result_json(fixed), "waves"), "modes");
    CHECK(json_integer_value(json_object_get(fi, "sector_elements")) == 6 &&
              json_integer_value(json_object_get(fi, "radial_elements")) == 12 && json_is_true(json_object_get(fi, "converged")),
          "modes [6, 12] fix the mesh");
    double ec = rel_diff(fixed, 0, fe, 0, "u_m", 1);
    CHECK(ec > 1e-4 && ec < 0.2, "a coarser mesh differs, but not wildly (%.2f %%)", 100 * ec);
    wt_result_free(fixed);
    wt_result_free(fe);
    wt_error_clear(&err);
    CHECK(run(", \"method\": \"spectral\"", "", &err) == NULL && !strcmp(err.path, "/waves/inhomogeneity/circumferential/method"),
          "an unknown method is an error naming its field (%s)", err.path);

    wt_error_clear(&err);
    wt_result *huge = run("", ", \"modes\": [2000, 2000]", &err);
    CHECK(huge == NULL && !strcmp(err.path, "/waves/modes"), "a mesh over the cap is an error naming /waves/modes (%s)", err.path);
    wt_result_free(huge);

    /* cancellation inside the time march */
    wt_waves_spec s;
    memset(&s, 0, sizeof s);
    wt_waves_cos_term term = {2, 0.5};
    double th[2] = {0, 1e-6}, fh[2] = {1, 1}, t[3] = {0, 1e-5, 2e-5}, out[7 * 3];
    wt_waves_station stn = {0.00635, 0, 0};
    s.r_inner = 0.00635, s.r_outer = 0.0762, s.material.E = 3.1e8, s.material.poisson = 0.48, s.material.density = 930;
    s.n_cos = 1, s.cos_terms = &term, s.load.amplitude = 1, s.load.history = (wt_waves_history){2, th, fh};
    s.n_stations = 1, s.stations = &stn;
    CHECK_ABS(wt__circ_fe_sector(&s), M_PI / 2, 1e-15, "cos 2 theta: the sector is a quarter turn");
    atomic_int cancel = 1;
    wt_progress pg;
    wt_progress_init(&pg);
    pg.cancel = &cancel;
    CHECK_STATUS(wt__circ_fe_histories(&s, 4, 2, t, 3, out, NULL, &pg), WT_ECANCELED, "the cancel flag stops the march");
    CHECK_STATUS(wt__circ_fe_histories(&s, 0, 2, t, 3, out, NULL, NULL), WT_EINVAL, "an empty mesh is rejected");
    return check_done();
}
