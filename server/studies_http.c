/* studies_http.c - the study resources of wtd (DESIGN.md "Studies"):
 *
 *   POST   /v1/studies               study JSON -> 201 (Location: /v1/studies/ID), or 200 with the
 *                                    live study of the same document and solver version; with an
 *                                    Idempotency-Key: 200 with the key's study for the same
 *                                    document, 422 idempotency-key-reused for another (as jobs)
 *   GET    /v1/studies               the studies, newest last
 *   GET    /v1/studies/ID            {id, status, progress, members: {total, accepted, running,
 *                                    succeeded, failed, dismissed}, design, created, links}
 *   DELETE /v1/studies/ID            stops the expansion, dismisses the members not done
 *   GET    /v1/studies/ID/table.csv  the member table (member, job, status, inputs, responses)
 *   GET    /v1/studies/ID/analysis   the analyses so far (include/wt/study.h)
 *
 * The table is streamed (chunked) a page of members at a time from the store, the inputs of
 * the members in between from the study's cursor, so a million-member table never sits in
 * memory. The analysis is made from the members' stored responses (or whole results) in one
 * pass into the library's own table (its columns: about 8 bytes an input and a response a
 * member), one analysis at a time, so it is that of `wt study` for the same document.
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

/* The study's stored row: 1, or 0 with the answer written (404 not-found, or the store's failure). */
static int study_row(wtd_studies *st, int64_t id, wtd_study_row *row, wtd_resp *resp)
{
    wtd_err e;
    wtd_rc rc = st->store->ops->study_get(st->store, id, row, &e);
    if (rc == WTD_NOTFOUND) wtd_resp_error(resp, 404, "not-found", NULL, "no study %lld", (long long)id);
    else if (rc != WTD_OK) store_failure(resp, &e);
    return rc == WTD_OK;
}

static void get_one(wtd_studies *st, int64_t id, int status, wtd_resp *resp)
{
    wtd_study_row row;
    wtd_err e;
    if (!study_row(st, id, &row, resp)) return;
    json_t *doc = status_doc(st, &row, &e);
    free(row.study_json);
    if (!doc) store_failure(resp, &e);
    else resp_json(resp, status, doc);
    if (doc && status == 201) snprintf(resp->location, sizeof resp->location, "/v1/studies/%lld", (long long)id);
}

static void post_study(wtd_studies *st, const char *body, size_t len, const char *idem_key, wtd_resp *resp)
{
    wt_study *s = NULL;
    wt_error err;
    wt_error_clear(&err);
    wt_status ws = wt_study_parse(body ? body : "", len, &s, &err);
    if (ws != WT_OK) {
        if (ws == WT_EJSON) wtd_resp_error(resp, 400, "malformed-json", NULL, "%s", err.message);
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
    op.idem_key = idem_key;
    op.size = (int64_t)wt_study_size(s);
    wtd_rc rc = text ? wtd_store_exec(st->store, &op.op) : WTD_ENOMEM;
    free(text);
    if (rc == WTD_KEY_MISMATCH) {
        wt_study_free(s);
        wtd_resp_error(resp, 422, "idempotency-key-reused", NULL, "this Idempotency-Key was used with another study document");
        return;
    }
    if (rc == WTD_KEY_REPLAY) rc = WTD_EXISTING;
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

/* A member's responses from its stored result: {"study", "member", "responses"} or a whole
 * result (kept, or finished on a node that did not expand it). */
static void stored_values(const wt_study *s, const char *result_json, wt_study_value *y)
{
    json_t *doc = result_json ? json_loads(result_json, 0, NULL) : NULL;
    json_t *resp = json_object_get(doc, "responses");
    if (json_is_array(resp) && json_object_get(doc, "member")) wt_study_values_from_json(s, resp, y);
    else wt_study_responses(s, doc, y);
    json_decref(doc);
}

static wt_member_status member_status(wtd_state st)
{
    static const wt_member_status of[] = {WT_MEMBER_PENDING, WT_MEMBER_RUNNING, WT_MEMBER_SUCCEEDED, WT_MEMBER_FAILED,
                                          WT_MEMBER_DISMISSED};
    return (unsigned)st < 5 ? of[st] : WT_MEMBER_PENDING;
}

static int fill_member(void *user, const wtd_member_row *m)
{
    filler *f = user;
    size_t i = (size_t)m->member, at;
    double x[256];
    if (i >= wt_study_size(f->s) || i < f->at) return 0;
    fill_until(f, i); /* the members not submitted before it */
    if (!wt_study_cursor_next(f->cur, &at, x)) return 0;
    f->at = at + 1;
    wt_study_value y[64];
    wt_member_status ms = member_status(m->status);
    if (ms == WT_MEMBER_SUCCEEDED) stored_values(f->s, m->result_json, y);
    wt_study_table_set(f->t, i, ms, x, ms == WT_MEMBER_SUCCEEDED ? y : NULL);
    return 0;
}

/* The study's table from its stored members. */
static wtd_rc load_table(wtd_studies *st, int64_t id, wt_study **s, wt_study_table **t, wtd_err *e)
{
    wtd_study_row row;
    wtd_rc rc = st->store->ops->study_get(st->store, id, &row, e);
    if (rc != WTD_OK) return rc;
    wt_error err;
    wt_error_clear(&err);
    *s = NULL;
    *t = NULL;
    if (wt_study_parse(row.study_json, strlen(row.study_json), s, &err) != WT_OK) rc = wtd_fail(e, WTD_EINVAL, "the stored study does not parse: %s", err.message);
    free(row.study_json);
    filler f = {0};
    if (rc == WTD_OK && (wt_study_table_create(*s, t) != WT_OK || wt_study_cursor_create(*s, 0, &f.cur) != WT_OK))
        rc = wtd_fail(e, WTD_ENOMEM, "out of memory for the member table");
    if (rc == WTD_OK) {
        f.t = *t;
        f.s = *s;
        f.rest = row.dismissed ? WT_MEMBER_DISMISSED : WT_MEMBER_PENDING;
        rc = st->store->ops->study_members(st->store, id, 1, fill_member, &f, e);
        fill_until(&f, wt_study_size(*s));
    }
    wt_study_cursor_free(f.cur);
    return rc;
}

static void analysis(wtd_studies *st, int64_t id, wtd_resp *resp)
{
    wt_study *s = NULL;
    wt_study_table *t = NULL;
    wtd_err e;
    pthread_mutex_lock(&st->analysis_mu); /* one table in memory at a time */
    wtd_rc rc = load_table(st, id, &s, &t, &e);
    json_t *doc = rc == WTD_OK ? wt_study_analyze(t) : NULL;
    wt_study_table_free(t);
    pthread_mutex_unlock(&st->analysis_mu);
    if (rc == WTD_NOTFOUND) wtd_resp_error(resp, 404, "not-found", NULL, "no study %lld", (long long)id);
    else if (rc != WTD_OK) store_failure(resp, &e);
    else resp_json(resp, 200, doc);
    wt_study_free(s);
}

/* ---- the member table, streamed ---- */

#define PAGE 1024

typedef struct page_row {
    int64_t member, job;
    wt_member_status status;
    wt_study_value *y; /* n_responses of them */
} page_row;

typedef struct table_stream {
    wtd_stream base;
    wtd_studies *st;
    int64_t id;
    wt_study *s;
    wt_study_cursor *cur;
    wt_member_status rest; /* members not submitted: accepted, or dismissed */
    size_t at;             /* the next member to write */
    page_row *rows;        /* the page read from the store */
    wt_study_value *values; /* PAGE * n_responses */
    int n_rows;
    char *buf;             /* the rows made and not yet sent */
    size_t len, off;
    int header_done;
} table_stream;

static int page_member(void *user, const wtd_member_row *m)
{
    table_stream *ts = user;
    page_row *r = &ts->rows[ts->n_rows++];
    r->member = m->member;
    r->job = m->job_id;
    r->status = member_status(m->status);
    if (r->status == WT_MEMBER_SUCCEEDED) stored_values(ts->s, m->result_json, r->y);
    return 0;
}

/* The next page of rows into ts->buf: 0, or -1 on a store failure. */
static int next_page(table_stream *ts)
{
    size_t size = wt_study_size(ts->s), end;
    FILE *f = open_memstream(&ts->buf, &ts->len);
    if (!f) return -1;
    ts->off = 0;
    if (!ts->header_done) {
        wt_study_csv_header(ts->s, f);
        ts->header_done = 1;
    }
    int n = 0;
    wtd_err e;
    ts->n_rows = 0;
    if (ts->at < size &&
        ts->st->store->ops->study_members_page(ts->st->store, ts->id, (int64_t)ts->at, PAGE, 1, page_member, ts, &n, &e) != WTD_OK) {
        fclose(f);
        fprintf(stderr, "wtd: study %lld: the member table stopped at member %zu: %s\n", (long long)ts->id, ts->at, e.msg);
        return -1;
    }
    /* a full page ends at its last member; a short one holds every stored member left */
    end = ts->n_rows == PAGE ? (size_t)ts->rows[PAGE - 1].member + 1 : ts->at + PAGE < size ? ts->at + PAGE : size;
    if (ts->n_rows && (size_t)ts->rows[ts->n_rows - 1].member + 1 > end) end = (size_t)ts->rows[ts->n_rows - 1].member + 1;
    double x[256];
    size_t i;
    int k = 0;
    char job[24];
    while (ts->at < end && wt_study_cursor_next(ts->cur, &i, x)) {
        while (k < ts->n_rows && ts->rows[k].member < (int64_t)i) k++;
        page_row *r = k < ts->n_rows && ts->rows[k].member == (int64_t)i ? &ts->rows[k] : NULL;
        if (r) snprintf(job, sizeof job, "%lld", (long long)r->job);
        wt_study_csv_member(ts->s, i, r ? job : "", r ? r->status : ts->rest, x, r && r->status == WT_MEMBER_SUCCEEDED ? r->y : NULL, f);
        ts->at = i + 1;
    }
    if (ts->at < end) ts->at = size; /* the cursor ended early: nothing more to write */
    return fclose(f) == 0 ? 0 : -1;
}

static long table_read(wtd_stream *base, char *out, size_t max)
{
    table_stream *ts = (table_stream *)base;
    while (ts->off == ts->len) {
        free(ts->buf);
        ts->buf = NULL;
        ts->len = ts->off = 0;
        if (ts->header_done && ts->at >= wt_study_size(ts->s)) return 0;
        if (next_page(ts) != 0) return -1;
    }
    size_t n = ts->len - ts->off < max ? ts->len - ts->off : max;
    memcpy(out, ts->buf + ts->off, n);
    ts->off += n;
    return (long)n;
}

static void table_release(wtd_stream *base)
{
    table_stream *ts = (table_stream *)base;
    free(ts->buf);
    free(ts->rows);
    free(ts->values);
    wt_study_cursor_free(ts->cur);
    wt_study_free(ts->s);
    free(ts);
}

static void table(wtd_studies *st, int64_t id, wtd_resp *resp)
{
    wtd_study_row row;
    if (!study_row(st, id, &row, resp)) return;
    table_stream *ts = calloc(1, sizeof *ts);
    wt_error err;
    wt_error_clear(&err);
    int ok = ts && wt_study_parse(row.study_json, strlen(row.study_json), &ts->s, &err) == WT_OK &&
             wt_study_cursor_create(ts->s, 0, &ts->cur) == WT_OK && (ts->rows = malloc(PAGE * sizeof *ts->rows)) &&
             (ts->values = malloc(PAGE * (wt_study_n_responses(ts->s) + 1) * sizeof *ts->values));
    for (size_t k = 0; ok && k < PAGE; k++) ts->rows[k].y = ts->values + k * wt_study_n_responses(ts->s);
    free(row.study_json);
    if (!ok) {
        if (ts) table_release(&ts->base);
        wtd_resp_error(resp, 503, "out-of-memory", NULL, "the member table cannot be made now");
        return;
    }
    ts->base.read = table_read;
    ts->base.release = table_release;
    ts->st = st;
    ts->id = id;
    ts->rest = row.dismissed ? WT_MEMBER_DISMISSED : WT_MEMBER_PENDING;
    resp->status = 200;
    resp->media = "text/csv";
    resp->stream = &ts->base;
}

void wtd_studies_route(wtd_studies *st, int method, const char *path, const char *body, size_t body_len, const char *idem_key,
                       wtd_resp *resp)
{
    int64_t id = 0;
    int sub = parse_path(path, &id);
    int m = method == WTD_HEAD ? WTD_GET : method;
    if (sub == SUB_NONE) {
        wtd_resp_error(resp, 404, "not-found", NULL, "no resource at %s", path);
        return;
    }
    const char *allow = sub == SUB_COLLECTION ? "GET, HEAD, POST" : sub == SUB_ONE ? "GET, HEAD, DELETE" : "GET, HEAD";
    if (sub == SUB_COLLECTION && m == WTD_POST) post_study(st, body, body_len, idem_key, resp);
    else if (sub == SUB_COLLECTION && m == WTD_GET) list_studies(st, resp);
    else if (sub == SUB_ONE && m == WTD_GET) get_one(st, id, 200, resp);
    else if (sub == SUB_ONE && m == WTD_DELETE) delete_study(st, id, resp);
    else if (sub == SUB_TABLE && m == WTD_GET) table(st, id, resp);
    else if (sub == SUB_ANALYSIS && m == WTD_GET) analysis(st, id, resp);
    else {
        wtd_resp_error(resp, 405, "method-not-allowed", NULL, "%s takes %s", path, allow);
        snprintf(resp->allow, sizeof resp->allow, "%s", allow);
    }
}
