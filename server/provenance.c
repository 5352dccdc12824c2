/* provenance.c - the provenance of a finished job in its two stored parts and the document
 * served from them (see provenance.h). The case hash is SHA-256 of the canonical resolved
 * case (wt_case_canonical), which the store keeps as the job's resolved case; the job hash
 * that names a result adds the solver version (routes.c), so a new solver version never
 * returns a result of an old one. No seed equations: this is the service's bookkeeping. */
#include "provenance.h"

#include <gsl/gsl_version.h>
#include <microhttpd.h>
#include <nettle/version.h>
#include <sqlite3.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jsonout.h"
#include "util.h"

/* Text flags of the served document: those of the canonical case, so that its resolved_case
 * member is byte for byte the text whose SHA-256 is case_sha256. */
#define DOC_FLAGS (JSON_SORT_KEYS | JSON_COMPACT | JSON_REAL_PRECISION(15) | JSON_ENSURE_ASCII)

json_t *wtd_library_versions(void)
{
    char nettle[32];
    snprintf(nettle, sizeof nettle, "%d.%d", nettle_version_major(), nettle_version_minor());
    return json_pack("{s:s, s:s, s:s, s:s, s:s}", "gsl", gsl_version, "sqlite", sqlite3_libversion(),
                     "libmicrohttpd", MHD_get_version(), "jansson", jansson_version_str(), "nettle", nettle);
}

char *wtd_provenance_static(const wtd_engine *eng, const char *host, int64_t started_ms)
{
    char t[32];
    wtd_rfc3339(started_ms, t);
    json_t *lib = eng->library ? eng->library() : NULL;
    json_t *doc = json_pack("{s:{s:s, s:s, s:s, s:s}, s:o, s:s, s:s, s:s, s:o}",
                            "solver", "name", "woundtract", "version", eng->version(), "git_commit",
                            eng->git_commit(), "build_flags", eng->build_flags(),
                            "libraries", wtd_library_versions(),
                            "host", host ? host : "",
                            "server_started", t,
                            "job_hash_of", "SHA-256 of the canonical resolved case, a NUL byte, then the solver version",
                            "library", lib ? lib : json_object());
    if (!doc) return NULL;
    char *text = wtd_json_dump(doc, WTD_JSON_SORT, WTD_REAL_SHORTEST);
    json_decref(doc);
    return text;
}

/* Appends s as a JSON string. */
static void add_str(wtd_buf *b, const char *s) { wtd_json_string(b, s, strlen(s)); }

char *wtd_provenance_job(const wtd_prov_in *in)
{
    char t0[32], t1[32];
    wtd_rfc3339(in->started_ms, t0);
    wtd_rfc3339(in->finished_ms, t1);
    wtd_buf b = {0};
    wtd_buf_printf(&b, "{\"job_id\":\"%lld\",\"attempt\":%d,\"status\":", (long long)in->job_id, in->attempt);
    add_str(&b, in->status);
    wtd_buf_add(&b, ",\"case_sha256\":", 15);
    add_str(&b, in->case_sha256 ? in->case_sha256 : "");
    wtd_buf_add(&b, ",\"job_hash\":", 12);
    add_str(&b, in->hash ? in->hash : "");
    /* the engine's own compact JSON objects, inserted as they are */
    wtd_buf_printf(&b, ",\"used\":%s,\"methods\":%s", in->used_json ? in->used_json : "null",
                   in->methods_json ? in->methods_json : "{}");
    /* only the counters that apply: a closed form has no ODE steps, and says so in methods */
    wtd_buf_add(&b, ",\"counters\":{", 13);
    const char *sep = "";
    if (in->pg->ode_steps > 0) wtd_buf_printf(&b, "%s\"ode_steps\":%ld", sep, in->pg->ode_steps), sep = ",";
    if (in->pg->rhs_evals > 0) wtd_buf_printf(&b, "%s\"rhs_evals\":%ld", sep, in->pg->rhs_evals), sep = ",";
    if (in->pg->modes > 0) wtd_buf_printf(&b, "%s\"modes\":%ld", sep, in->pg->modes);
    wtd_buf_printf(&b, "},\"started\":\"%s\",\"finished\":\"%s\",\"wall_s\":%.9g,\"cpu_s\":%.9g,\"worker\":%d", t0, t1,
                   in->wall_s, in->cpu_s, in->worker);
    if (in->pg->err.status != WT_OK) {
        wtd_buf_add(&b, ",\"error\":{\"code\":", 17);
        add_str(&b, wt_status_code(in->pg->err.status));
        wtd_buf_add(&b, ",\"path\":", 8);
        add_str(&b, in->pg->err.path);
        wtd_buf_add(&b, ",\"message\":", 11);
        add_str(&b, in->pg->err.message);
        wtd_buf_add(&b, "}", 1);
    }
    if (wtd_buf_add(&b, "}", 1) != 0) {
        wtd_buf_free(&b);
        return NULL;
    }
    return b.data;
}

/* The tolerances and discretisation choices of a resolved case: its model section and the
 * tolerance and mode members of its waves section (new reference). */
static json_t *tolerances_of(json_t *resolved)
{
    json_t *tol = json_object();
    json_t *model = json_object_get(resolved, "model");
    if (json_is_object(model)) json_object_set(tol, "model", model);
    json_t *waves = json_object_get(resolved, "waves");
    const char *k;
    json_t *v;
    if (json_is_object(waves)) {
        json_object_foreach(waves, k, v) {
            if (strstr(k, "tol") || !strcmp(k, "modes")) json_object_set(tol, k, v);
        }
    }
    return tol;
}

char *wtd_provenance_document(const char *job_part, const char *start_part, const char *resolved)
{
    if (!start_part) return strdup(job_part);
    json_t *doc = json_loads(job_part, 0, NULL), *start = json_loads(start_part, 0, NULL);
    json_t *res = resolved ? json_loads(resolved, 0, NULL) : NULL;
    char *text = NULL;
    if (!json_is_object(doc) || !json_is_object(start)) goto out;
    json_t *lib = json_object_get(start, "library");
    const char *k;
    json_t *v;
    json_object_foreach(start, k, v) {
        if (strcmp(k, "library") != 0) json_object_set(doc, k, v);
    }
    /* the names of the entries used become the entries, as the build defined them */
    json_t *used = json_object_get(doc, "used");
    if (json_is_object(used)) {
        json_t *names = json_object_get(used, "materials"), *mats = json_object();
        size_t i;
        json_array_foreach(names, i, v) {
            json_t *e = json_object_get(json_object_get(lib, "materials"), json_string_value(v));
            if (e) json_object_set(mats, json_string_value(v), e);
        }
        json_object_set_new(used, "materials", mats);
        const char *ref = json_string_value(json_object_get(used, "reference_calibration"));
        if (ref) {
            json_t *e = json_object_get(json_object_get(lib, "reference_calibrations"), ref);
            json_object_set(used, "reference_calibration", e ? e : json_null());
        }
    }
    json_object_set(doc, "resolved_case", res ? res : json_null());
    json_object_set_new(doc, "tolerances", res ? tolerances_of(res) : json_null());
    text = json_dumps(doc, DOC_FLAGS);
out:
    json_decref(doc);
    json_decref(start);
    json_decref(res);
    return text;
}
