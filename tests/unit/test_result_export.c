/* test_result_export.c - one result, two ways to its exports: wt_result_export() writes them
 * from the result's typed stage results, wt_report_export() from a document (the result's own,
 * and one stored as text at 17 digits and read back, as the server keeps it). For every section
 * of the table and every format the two give the same status and the same bytes; the document
 * is built after the case is freed (a result does not refer to its case) and is the same object
 * on every call. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include <wt/wt.h>

static const char *CASE_HEART =
    "{\"projectile\": {\"shape\": \"sphere\", \"diameter\": \"3 mm\", \"material\": \"steel\"},"
    " \"impact\": {\"velocity\": \"300 ft/s\"},"
    " \"target\": {\"layers\": [{\"material\": \"myocardium\", \"thickness\": \"4 mm\"}, {\"material\": \"blood\"}]},"
    " \"cavity\": {\"stations\": 16, \"lattice\": {\"masses\": 8, \"decay\": 0.01}},"
    " \"heart\": {\"beats\": 2, \"steps_per_beat\": 100},"
    " \"outputs\": [\"penetration\", \"body\", \"trajectory\", \"tract\", \"strain\", \"bleeding\"]}";

/* the 6-DOF engine: a trajectory record with key points */
static const char *CASE_CYL =
    "{\"projectile\": {\"shape\": \"cylinder\", \"diameter\": \"0.25 in\", \"length\": \"0.50 in\", \"mass\": \"3.12 g\"},"
    " \"impact\": {\"velocity\": \"740 ft/s\", \"yaw\": \"1 deg\"}, \"model\": {\"dof\": 6},"
    " \"outputs\": [\"penetration\", \"body\", \"trajectory\"]}";

/* the closed form with its samples, and a case below the threshold (empty tract sections) */
static const char *CASE_1D =
    "{\"projectile\": {\"diameter\": \"0.25 in\", \"density\": \"8.0 g/cm3\"}, \"impact\": {\"velocity\": \"1170 ft/s\"},"
    " \"model\": {\"samples\": 57}}";
static const char *CASE_SLOW =
    "{\"projectile\": {\"diameter\": \"0.25 in\", \"density\": \"8.0 g/cm3\"}, \"impact\": {\"velocity\": \"20 ft/s\"},"
    " \"outputs\": [\"penetration\", \"trajectory\", \"tract\", \"strain\"]}";

static wt_result *solve(const char *text)
{
    wt_case *c = NULL;
    wt_error err = {0};
    if (wt_case_parse(text, strlen(text), &c, &err) != WT_OK) {
        CHECK(0, "case parses: %s at %s", err.message, err.path);
        return NULL;
    }
    wt_result *r = NULL;
    wt_progress pg;
    wt_progress_init(&pg);
    wt_status s = wt_run(c, &r, &pg);
    CHECK(s == WT_OK, "case solves (%s)", pg.err.message);
    wt_case_free(c); /* before the document is built */
    return s == WT_OK ? r : NULL;
}

/* Exports of every section and format agree; returns how many gave data. */
static int compare_all(const char *name, wt_result *r)
{
    json_t *doc = wt_result_json(r);
    CHECK(doc != NULL && wt_result_json(r) == doc, "%s: the document is built once and kept", name);
    char *text = json_dumps(doc, JSON_REAL_PRECISION(17));
    json_t *stored = text ? json_loads(text, 0, NULL) : NULL;
    free(text);
    CHECK(stored != NULL, "%s: the document reads back from its text", name);
    int n_data = 0, n_diff = 0, n_status = 0, n_stored = 0;
    for (size_t i = 0; wt_section_at(i); i++) {
        const char *sec = wt_section_at(i)->name;
        for (int f = 0; f < WT_FMT_COUNT; f++) {
            char *a = NULL, *b = NULL, *c = NULL;
            size_t la = 0, lb = 0, lc = 0;
            wt_error ea = {0}, eb = {0}, ec = {0};
            wt_status sa = wt_result_export(r, sec, (wt_format)f, &a, &la, &ea);
            wt_status sb = wt_report_export(doc, sec, (wt_format)f, &b, &lb, &eb);
            wt_status sc = stored ? wt_report_export(stored, sec, (wt_format)f, &c, &lc, &ec) : WT_ENOMEM;
            if (sa != sb || strcmp(ea.message, eb.message) != 0) {
                n_status++;
                printf("# %s %s.%s: typed %d '%s', document %d '%s'\n", name, sec, wt_format_names[f], sa, ea.message, sb,
                       eb.message);
            } else if (sa == WT_OK && (la != lb || memcmp(a, b, la) != 0)) {
                n_diff++;
                printf("# %s %s.%s: %zu bytes typed, %zu from the document\n", name, sec, wt_format_names[f], la, lb);
            }
            if (sb != sc || (sb == WT_OK && (lb != lc || memcmp(b, c, lb) != 0))) {
                n_stored++;
                printf("# %s %s.%s: the stored document exports otherwise\n", name, sec, wt_format_names[f]);
            }
            if (sa == WT_OK) n_data++;
            free(a);
            free(b);
            free(c);
        }
    }
    CHECK(n_status == 0, "%s: the same status and message from typed results and document (%d differ)", name, n_status);
    CHECK(n_diff == 0, "%s: the same bytes from typed results and document (%d differ)", name, n_diff);
    CHECK(n_stored == 0, "%s: a stored document exports the same bytes (%d differ)", name, n_stored);
    json_decref(stored);
    return n_data;
}

int main(void)
{
    wt_init();
    wt_result *r = solve(CASE_HEART);
    if (r) {
        int n = compare_all("heart", r);
        /* json of its 8 sections, csv of the 6 with series (body, penetration, trajectory, tract,
         * strain, bleeding), vtk of the trajectory, the tract and the strain, stl of the tract,
         * tar of the tract and the trajectory, pulse and biogears of the bleeding */
        CHECK(n == 22, "heart: 22 exports with data (json of 8 sections, csv of 6, 3 vtk, stl, 2 tar, pulse, biogears: %d)",
              n);
        char *buf = NULL;
        size_t len = 0;
        wt_error err = {0};
        CHECK(wt_result_export(r, "waves", WT_FMT_JSON, &buf, &len, &err) == WT_ENOTFOUND,
              "heart: a section the result lacks is not found (%s)", err.message);
        CHECK(wt_result_export(r, "body", WT_FMT_STL, &buf, &len, &err) == WT_EUNSUPPORTED && !buf,
              "heart: a format the table does not offer is unsupported");
        CHECK(wt_result_export(r, "nosuch", WT_FMT_JSON, &buf, &len, &err) == WT_ENOTFOUND, "heart: an unknown section");
        wt_result_free(r);
    }
    const char *names[] = {"cylinder 6-DOF", "closed form, 57 samples", "below the threshold"};
    const char *cases[] = {CASE_CYL, CASE_1D, CASE_SLOW};
    for (int k = 0; k < 3; k++) {
        r = solve(cases[k]);
        if (!r) continue;
        int n = compare_all(names[k], r);
        CHECK(n >= 4, "%s: at least 4 exports with data (%d)", names[k], n);
        if (k == 1) {
            json_t *t = json_object_get(json_object_get(wt_result_json(r), "trajectory"), "t_s");
            CHECK(json_array_size(t) == 57, "closed form: the document has the 57 samples (%zu)", json_array_size(t));
        }
        wt_result_free(r);
    }
    return check_done();
}
