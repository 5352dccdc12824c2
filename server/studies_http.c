/* studies_http.c - the study resources of wtd (DESIGN.md "Studies"):
 *
 *   POST   /v1/studies               study JSON -> 201 (Location: /v1/studies/ID), or 200 with the
 *                                    live study of the same document and solver version
 *   GET    /v1/studies               the studies, newest last
 *   GET    /v1/studies/ID            {id, status, progress, members: {total, accepted, running,
 *                                    succeeded, failed, dismissed}, design, created, links}
 *   DELETE /v1/studies/ID            stops the expansion, dismisses the members not done
 *   GET    /v1/studies/ID/table.csv  the member table (member, job, status, inputs, responses)
 *   GET    /v1/studies/ID/analysis   the analyses so far (include/wt/study.h)
 *
 * The table and the analysis are built from the members' stored responses (or whole results)
 * with the library's own table, so they are those of `wt study` for the same document.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "routes.h"
#include "studies_impl.h"
#include "jsonout.h"
#include "util.h"

enum { SUB_NONE, SUB_COLLECTION, SUB_ONE, SUB_TABLE, SUB_ANALYSIS };

static int parse_path(const char *path, int64_t *id)
{
    if (!strcmp(path, "/v1/studies")) return SUB_COLLECTION;
    if (strncmp(path, "/v1/studies/", 12)) return SUB_NONE;
    const char *p = path + 12, *slash = strchr(p, '/');
    *id = wtd_parse_id(p, slash ? (size_t)(slash - p) : strlen(p));
    if (!*id) return SUB_NONE;
    if (!slash) return SUB_ONE;
    if (!strcmp(slash, "/table.csv")) return SUB_TABLE;
    if (!strcmp(slash, "/analysis")) return SUB_ANALYSIS;
    return SUB_NONE;
}

static void resp_json(wtd_resp *resp, int status, json_t *doc)
{
    char *t = doc ? wtd_json_dump(doc, 0, WTD_REAL_SHORTEST) : NULL;
    json_decref(doc);
    if (!t) {
        wtd_resp_error(resp, 503, "out-of-memory", NULL, "out of memory writing the answer");
        return;
    }
    size_t n = strlen(t);
    char *b = realloc(t, n + 2);
    if (b) {
        b[n++] = '\n';
        b[n] = 0;
        t = b;
    }
    resp->status = status;
    resp->media = "application/json";
    resp->body = t;
    resp->len = n;
}

static void store_failure(wtd_resp *resp, const wtd_err *e)
{
    wtd_resp_error(resp, 503, "store-unavailable", NULL, "the store cannot be read or written now: %s", e->msg);
    resp->retry_after = 5;
}

/* Members by status, those not submitted yet counted as accepted (dismissed for a dismissed
 * study). */
static json_t *status_doc(wtd_studies *st, const wtd_study_row *row, wtd_err *e)
{
    long c[WTD_STATE_COUNT];
    if (st->store->ops->study_counts(st->store, row->id, c, e) != WTD_OK) return NULL;
    long rest = (long)(row->size - row->expanded), done = c[WTD_SUCCEEDED] + c[WTD_FAILED] + c[WTD_DISMISSED];
    c[row->dismissed ? WTD_DISMISSED : WTD_ACCEPTED] += rest > 0 ? rest : 0;
    if (row->dismissed) done += rest > 0 ? rest : 0;
    const char *status = row->dismissed ? "dismissed"
                         : done == row->size ? (c[WTD_FAILED] ? "failed" : "succeeded")
                         : done + c[WTD_RUNNING] > 0 ? "running" : "accepted";
    json_t *doc = json_loads(row->study_json, 0, NULL);
    json_t *design = json_incref(json_object_get(doc, "design"));
    json_decref(doc);
    char id[24], created[32], links[4][96];
    snprintf(id, sizeof id, "%lld", (long long)row->id);
    wtd_rfc3339(row->created_ms, created);
    snprintf(links[0], sizeof links[0], "/v1/studies/%s", id);
    snprintf(links[1], sizeof links[1], "/v1/studies/%s/table.csv", id);
    snprintf(links[2], sizeof links[2], "/v1/studies/%s/analysis", id);
    snprintf(links[3], sizeof links[3], "/v1/jobs?study=%s", id);
    return json_pack("{s:s,s:s,s:I,s:{s:I,s:I,s:I,s:I,s:I,s:I},s:o,s:s,s:[{s:s,s:s},{s:s,s:s,s:s},{s:s,s:s},{s:s,s:s}]}", "id", id,
                     "status", status, "progress", (json_int_t)(row->size ? 100 * done / row->size : 100), "members", "total",
                     (json_int_t)row->size, "accepted", (json_int_t)c[WTD_ACCEPTED], "running", (json_int_t)c[WTD_RUNNING],
                     "succeeded", (json_int_t)c[WTD_SUCCEEDED], "failed", (json_int_t)c[WTD_FAILED], "dismissed",
                     (json_int_t)c[WTD_DISMISSED], "design", design ? design : json_null(), "created", created, "links",
                     "href", links[0], "rel", "self", "href", links[1], "rel", "table", "type", "text/csv", "href", links[2],
                     "rel", "analysis", "href", links[3], "rel", "members");
}

static void get_one(wtd_studies *st, int64_t id, int status, wtd_resp *resp)
{
    wtd_study_row row;
    wtd_err e;
    wtd_rc rc = st->store->ops->study_get(st->store, id, &row, &e);
    if (rc == WTD_NOTFOUND) {
        wtd_resp_error(resp, 404, "not-found", NULL, "no study %lld", (long long)id);
        return;
    }
    json_t *doc = rc == WTD_OK ? status_doc(st, &row, &e) : NULL;
    free(row.study_json);
    if (!doc) store_failure(resp, &e);
    else resp_json(resp, status, doc);
    if (doc && status == 201) snprintf(resp->location, sizeof resp->location, "/v1/studies/%lld", (long long)id);
}

static void post_study(wtd_studies *st, const char *body, size_t len, wtd_resp *resp)
{
    wt_study *s = NULL;
    wt_error err;
    wt_error_clear(&err);
    wt_status ws = wt_study_parse(body ? body : "", len, &s, &err);
    if (ws != WT_OK) {
        if (ws == WT_EPARSE) wtd_resp_error(resp, 400, "malformed-json", NULL, "%s", err.message);
        else if (ws == WT_ETOOBIG && !err.path[0]) wtd_resp_error(resp, 413, "payload-too-large", NULL, "%s", err.message);
        else wtd_resp_error(resp, 422, wt_status_code(ws), err.path, "%s", err.message);
        return;
    }
    char *text = wtd_json_text(wt_study_document(s), 1);
    const char *ver = st->eng->version();
    const void *parts[3] = {text ? text : "", "", ver};
    size_t lens[3] = {text ? strlen(text) : 0, 1, strlen(ver)};
    char fp[WTD_SHA256_HEX];
    wtd_sha256_hex(fp, 3, parts, lens);
    wtd_study_put_op op = {0};
    wtd_op_init(&op.op, sizeof op, WTD_OP_STUDY_PUT);
    op.now_ms = wtd_now_ms();
    op.study_json = text;
    op.fingerprint = fp;
    op.size = (int64_t)wt_study_size(s);
    wtd_rc rc = text ? wtd_store_exec(st->store, &op.op) : WTD_ENOMEM;
    free(text);
    if (rc != WTD_OK && rc != WTD_EXISTING) {
        wt_study_free(s);
        store_failure(resp, &op.op.err);
        return;
    }
    if (rc == WTD_OK) wtd_studies_add(st, op.study_id, s);
    else wt_study_free(s);
    get_one(st, op.study_id, rc == WTD_OK ? 201 : 200, resp);
    if (rc == WTD_EXISTING) snprintf(resp->location, sizeof resp->location, "/v1/studies/%lld", (long long)op.study_id);
}

static void list_one(void *user, int64_t id)
{
    json_t *ids = user;
    json_array_append_new(ids, json_integer(id));
}

static void list_studies(wtd_studies *st, wtd_resp *resp)
{
    json_t *ids = json_array(), *out = json_array();
    wtd_err e;
    wtd_rc rc = st->store->ops->study_list(st->store, 0, 1000, 0, list_one, ids, &e);
    size_t k;
    json_t *v;
    json_array_foreach(ids, k, v) {
        wtd_study_row row;
        if (rc == WTD_OK) rc = st->store->ops->study_get(st->store, json_integer_value(v), &row, &e);
        json_t *d = rc == WTD_OK ? status_doc(st, &row, &e) : NULL;
        if (rc == WTD_OK) free(row.study_json);
        if (!d) break;
        json_array_append_new(out, d);
    }
    json_decref(ids);
    if (rc != WTD_OK) {
        json_decref(out);
        store_failure(resp, &e);
        return;
    }
    resp_json(resp, 200, json_pack("{s:o}", "studies", out));
}

static void delete_study(wtd_studies *st, int64_t id, wtd_resp *resp)
{
    wtd_study_dismiss_op op;
    wtd_op_init(&op.op, sizeof op, WTD_OP_STUDY_DISMISS);
    op.now_ms = wtd_now_ms();
    op.study_id = id;
    wtd_rc rc = wtd_store_exec(st->store, &op.op);
    if (rc == WTD_NOTFOUND) {
        wtd_resp_error(resp, 404, "not-found", NULL, "no study %lld", (long long)id);
        return;
    }
    if (rc != WTD_OK) {
        store_failure(resp, &op.op.err);
        return;
    }
    wtd_studies_dismiss(st, id);
    get_one(st, id, 200, resp);
}

/* ---- the member table ---- */

typedef struct filler {
    wt_study_table *t;
    wt_study_cursor *cur;
    const wt_study *s;
    int64_t *jobs;
    size_t at; /* members whose inputs the table holds */
    wt_member_status rest; /* status of the members not submitted */
} filler;

static void fill_until(filler *f, size_t end)
{
    double x[256];
    size_t i;
    while (f->at < end && wt_study_cursor_next(f->cur, &i, x)) {
        wt_study_table_set(f->t, i, f->rest, x, NULL);
        f->at = i + 1;
    }
}

static int fill_member(void *user, const wtd_member_row *m)
{
    filler *f = user;
    static const wt_member_status of[] = {WT_MEMBER_PENDING, WT_MEMBER_RUNNING, WT_MEMBER_SUCCEEDED, WT_MEMBER_FAILED,
                                          WT_MEMBER_DISMISSED};
    size_t i = (size_t)m->member, at;
    double x[256];
    if (i >= wt_study_size(f->s) || i < f->at) return 0;
    fill_until(f, i); /* the members not submitted before it */
    if (!wt_study_cursor_next(f->cur, &at, x)) return 0;
    f->at = at + 1;
    wt_study_value y[64];
    json_t *doc = m->result_json ? json_loads(m->result_json, 0, NULL) : NULL;
    json_t *resp = json_object_get(doc, "responses");
    if (json_is_array(resp) && json_object_get(doc, "member")) wt_study_values_from_json(f->s, resp, y);
    else wt_study_responses(f->s, doc, y); /* a whole result (kept, or finished before the restart's map) */
    json_decref(doc);
    wt_member_status ms = (unsigned)m->status < 5 ? of[m->status] : WT_MEMBER_PENDING;
    wt_study_table_set(f->t, i, ms, x, ms == WT_MEMBER_SUCCEEDED ? y : NULL);
    f->jobs[i] = m->job_id;
    return 0;
}

/* The study's table from its stored members; *jobs (malloc'd) the job of each member (0 none). */
static wtd_rc load_table(wtd_studies *st, int64_t id, wt_study **s, wt_study_table **t, int64_t **jobs, wtd_err *e)
{
    wtd_study_row row;
    wtd_rc rc = st->store->ops->study_get(st->store, id, &row, e);
    if (rc != WTD_OK) return rc;
    wt_error err;
    wt_error_clear(&err);
    *s = NULL;
    *t = NULL;
    *jobs = NULL;
    if (wt_study_parse(row.study_json, strlen(row.study_json), s, &err) != WT_OK) rc = wtd_fail(e, WTD_EINVAL, "the stored study does not parse: %s", err.message);
    free(row.study_json);
    filler f = {0};
    if (rc == WTD_OK && (wt_study_table_create(*s, t) != WT_OK || wt_study_cursor_create(*s, 0, &f.cur) != WT_OK ||
                         !(*jobs = calloc(wt_study_size(*s) + 1, sizeof **jobs))))
        rc = wtd_fail(e, WTD_ENOMEM, "out of memory for the member table");
    if (rc == WTD_OK) {
        f.t = *t;
        f.s = *s;
        f.jobs = *jobs;
        f.rest = row.dismissed ? WT_MEMBER_DISMISSED : WT_MEMBER_PENDING;
        rc = st->store->ops->study_members(st->store, id, 1, fill_member, &f, e);
        fill_until(&f, wt_study_size(*s));
    }
    wt_study_cursor_free(f.cur);
    return rc;
}

static void table_or_analysis(wtd_studies *st, int64_t id, int sub, wtd_resp *resp)
{
    wt_study *s = NULL;
    wt_study_table *t = NULL;
    int64_t *jobs = NULL;
    wtd_err e;
    wtd_rc rc = load_table(st, id, &s, &t, &jobs, &e);
    if (rc == WTD_NOTFOUND) wtd_resp_error(resp, 404, "not-found", NULL, "no study %lld", (long long)id);
    else if (rc != WTD_OK) store_failure(resp, &e);
    else if (sub == SUB_ANALYSIS) resp_json(resp, 200, wt_study_analyze(t));
    else {
        char *buf = NULL, job[24];
        size_t len = 0;
        FILE *m = open_memstream(&buf, &len);
        if (m) {
            wt_study_csv_header(s, m);
            for (size_t i = 0; i < wt_study_size(s); i++) {
                snprintf(job, sizeof job, "%lld", (long long)jobs[i]);
                wt_study_csv_row(t, i, jobs[i] ? job : "", m);
            }
            fclose(m);
        }
        if (!buf) wtd_resp_error(resp, 503, "out-of-memory", NULL, "out of memory writing the table");
        else {
            resp->status = 200;
            resp->media = "text/csv";
            resp->body = buf;
            resp->len = len;
        }
    }
    free(jobs);
    wt_study_table_free(t);
    wt_study_free(s);
}

void wtd_studies_route(wtd_studies *st, int method, const char *path, const char *body, size_t body_len, wtd_resp *resp)
{
    int64_t id = 0;
    int sub = parse_path(path, &id);
    int m = method == WTD_HEAD ? WTD_GET : method;
    if (sub == SUB_NONE) {
        wtd_resp_error(resp, 404, "not-found", NULL, "no resource at %s", path);
        return;
    }
    const char *allow = sub == SUB_COLLECTION ? "GET, HEAD, POST" : sub == SUB_ONE ? "GET, HEAD, DELETE" : "GET, HEAD";
    if (sub == SUB_COLLECTION && m == WTD_POST) post_study(st, body, body_len, resp);
    else if (sub == SUB_COLLECTION && m == WTD_GET) list_studies(st, resp);
    else if (sub == SUB_ONE && m == WTD_GET) get_one(st, id, 200, resp);
    else if (sub == SUB_ONE && m == WTD_DELETE) delete_study(st, id, resp);
    else if ((sub == SUB_TABLE || sub == SUB_ANALYSIS) && m == WTD_GET) table_or_analysis(st, id, sub, resp);
    else {
        wtd_resp_error(resp, 405, "method-not-allowed", NULL, "%s takes %s", path, allow);
        snprintf(resp->allow, sizeof resp->allow, "%s", allow);
    }
}
