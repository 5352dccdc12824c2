/* routes.c - the HTTP API of wtd: route matching, the job resources after OGC API - Processes
 * (statusInfo documents, status words accepted|running|succeeded|failed|dismissed), errors as
 * {"error": {"code", "message", "path"}}, idempotent submission (case hash + solver version,
 * and the Idempotency-Key header of draft-ietf-httpapi-idempotency-key-header), outputs served
 * from the stored result document, /healthz, /readyz, /metrics and /v1/openapi.yaml.
 * Nothing taken from a request is ever used as a file path.
 */
#include "routes.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <wt/result.h>

#include "embed.h"
#include "jsonout.h"
#include "jobstate.h"
#include "provenance.h"
#include "studies.h"
#include "util.h"
#include "www.h"

enum route {
    RT_NONE, RT_HEALTHZ, RT_READYZ, RT_METRICS, RT_OPENAPI, RT_MATERIALS, RT_CALIBRATIONS, RT_JOBS,
    RT_JOB, RT_RESULTS, RT_PROVENANCE, RT_SUMMARY, RT_OUTPUT, RT_MATERIAL, RT_WWW, RT_STUDIES, RT_COUNT
};

/* Methods each route takes, bit 1 << wtd_method (HEAD goes with GET). */
#define M(x) (1u << (x))
static const struct {
    const char *path;
    unsigned methods;
    const char *allow;
} routes[RT_COUNT] = {
    [RT_HEALTHZ] = {"/healthz", M(WTD_GET), "GET, HEAD"},
    [RT_READYZ] = {"/readyz", M(WTD_GET), "GET, HEAD"},
    [RT_METRICS] = {"/metrics", M(WTD_GET), "GET, HEAD"},
    [RT_OPENAPI] = {"/v1/openapi.yaml", M(WTD_GET), "GET, HEAD"},
    [RT_MATERIALS] = {"/v1/materials", M(WTD_GET), "GET, HEAD"},
    [RT_CALIBRATIONS] = {"/v1/calibrations", M(WTD_POST), "POST"},
    [RT_MATERIAL] = {"/v1/materials/{name}", M(WTD_GET), "GET, HEAD"},
    [RT_JOBS] = {"/v1/jobs", M(WTD_GET) | M(WTD_POST), "GET, HEAD, POST"},
    [RT_JOB] = {"/v1/jobs/{jobId}", M(WTD_GET) | M(WTD_DELETE), "GET, HEAD, DELETE"},
    [RT_RESULTS] = {"/v1/jobs/{jobId}/results", M(WTD_GET), "GET, HEAD"},
    [RT_PROVENANCE] = {"/v1/jobs/{jobId}/provenance", M(WTD_GET), "GET, HEAD"},
    [RT_SUMMARY] = {"/v1/jobs/{jobId}/summary", M(WTD_GET), "GET, HEAD"},
    [RT_OUTPUT] = {"/v1/jobs/{jobId}/{output}", M(WTD_GET), "GET, HEAD"},
    [RT_WWW] = {"/{viewer}", M(WTD_GET), "GET, HEAD"},
    /* /v1/studies[/{studyId}[/table.csv|/analysis]]: studies_http.c checks each one's methods */
    [RT_STUDIES] = {"/v1/studies", M(WTD_GET) | M(WTD_POST) | M(WTD_DELETE), "GET, HEAD, POST, DELETE"},
};

static const char *const json_media = "application/json";

void wtd_routes_print(void)
{
    static const char *const names[] = {"GET", "HEAD", "POST", "DELETE"};
    for (int r = 1; r < RT_COUNT; r++)
        for (int m = 0; m < 4; m++) /* the viewer's pages are not the API; studies are listed below */
            if ((routes[r].methods & M(m)) && m != WTD_HEAD && r != RT_WWW && r != RT_STUDIES)
                printf("%s %s\n", names[m], routes[r].path);
    printf("GET /v1/studies\nPOST /v1/studies\nGET /v1/studies/{studyId}\nDELETE /v1/studies/{studyId}\n"
           "GET /v1/studies/{studyId}/table.csv\nGET /v1/studies/{studyId}/analysis\n");
}

void wtd_app_init(wtd_app *app)
{
    memset(app, 0, sizeof *app);
    app->body_max = 1u << 20;
    app->list_max = 1000;
    pthread_mutex_init(&app->keys_mu, NULL);
}

void wtd_app_destroy(wtd_app *app)
{
    for (size_t i = 0; i < app->nkeys; i++) free(app->keys[i]);
    free(app->keys);
    pthread_mutex_destroy(&app->keys_mu);
}

/* ---- responses ---- */

static void json_str(wtd_buf *b, const char *s) { wtd_json_string(b, s, strlen(s)); }

static void resp_take(wtd_resp *resp, int status, const char *media, wtd_buf *b)
{
    resp->status = status;
    resp->media = media;
    resp->body = b->data;
    resp->len = b->len;
    b->data = NULL;
    b->len = b->cap = 0;
    if (!resp->body) { /* allocation failed or empty */
        resp->body = calloc(1, 1);
        resp->len = 0;
    }
}

void wtd_resp_error(wtd_resp *resp, int status, const char *code, const char *path, const char *fmt, ...)
{
    char msg[600];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    wtd_buf b = {0};
    wtd_buf_add(&b, "{\"error\":{\"code\":", 17);
    json_str(&b, code);
    wtd_buf_add(&b, ",\"message\":", 11);
    json_str(&b, msg);
    if (path) {
        wtd_buf_add(&b, ",\"path\":", 8);
        json_str(&b, path);
    }
    wtd_buf_add(&b, "}}\n", 3);
    resp_take(resp, status, json_media, &b);
}

static void resp_text(wtd_resp *resp, int status, const char *media, char *text, size_t len)
{
    resp->status = status;
    resp->media = media;
    resp->body = text;
    resp->len = len;
}

/* statusInfo of a job (OGC API - Processes), with the live state of a worker running it
 * merged in when live is nonzero. */
static void status_info(wtd_app *app, wtd_buf *b, const wtd_job *j, int live, const char *outputs)
{
    char id[24], t[32];
    snprintf(id, sizeof id, "%lld", (long long)j->id);
    int progress = j->progress;
    char stage[64] = "";
    const char *message = j->message;
    wtd_state status = j->status;
    int64_t started = j->started_ms;
    /* a worker holding the job: the store says 'running' only once it has run a while */
    if (live && (status == WTD_RUNNING || status == WTD_ACCEPTED) && app->jobs &&
        wtd_jobs_live(app->jobs, j->id, &progress, stage, sizeof stage, &started)) {
        message = stage;
        status = WTD_RUNNING;
    }
    wtd_buf_printf(b, "{\"id\":\"%s\",\"jobID\":\"%s\",\"processID\":\"woundtract\",\"type\":\"process\","
                      "\"status\":\"%s\",\"progress\":%d,\"message\":",
                   id, id, wtd_state_name(status), progress);
    json_str(b, message);
    static const char *const tn[] = {"created", "started", "finished", "updated"};
    const int64_t tv[] = {j->created_ms, started, j->finished_ms, j->updated_ms};
    for (int i = 0; i < 4; i++) {
        wtd_rfc3339(tv[i], t);
        if (t[0]) wtd_buf_printf(b, ",\"%s\":\"%s\"", tn[i], t);
    }
    if (j->error_code[0]) {
        wtd_buf_add(b, ",\"error\":{\"code\":", 17);
        json_str(b, j->error_code);
        wtd_buf_add(b, ",\"message\":", 11);
        json_str(b, j->error_message);
        wtd_buf_add(b, ",\"path\":", 8);
        json_str(b, j->error_path);
        wtd_buf_add(b, "}", 1);
    }
    wtd_buf_printf(b, ",\"case_sha256\":\"%s\",\"links\":[{\"href\":\"/v1/jobs/%s\",\"rel\":\"self\","
                      "\"type\":\"application/json\"}",
                   j->case_sha256, id);
    if (j->status == WTD_SUCCEEDED)
        wtd_buf_printf(b, ",{\"href\":\"/v1/jobs/%s/results\",\"rel\":\"http://www.opengis.net/def/rel/ogc/1.0/results\","
                          "\"type\":\"application/json\"}", id);
    if (j->status == WTD_SUCCEEDED || j->status == WTD_FAILED)
        wtd_buf_printf(b, ",{\"href\":\"/v1/jobs/%s/provenance\",\"rel\":\"describedby\",\"type\":\"application/json\"}", id);
    if (j->status == WTD_SUCCEEDED && app->eng->summary)
        wtd_buf_printf(b, ",{\"href\":\"/v1/jobs/%s/summary\",\"rel\":\"describedby\",\"type\":\"text/plain\"}", id);
    for (const char *o = outputs; o && *o;) { /* "section.format media-type" lines */
        size_t n = strcspn(o, "\n"), w = strcspn(o, " \n");
        if (w < n)
            wtd_buf_printf(b, ",{\"href\":\"/v1/jobs/%s/%.*s\",\"rel\":\"alternate\",\"type\":\"%.*s\"}", id, (int)w, o,
                           (int)(n - w - 1), o + w + 1);
        o += n + (o[n] == '\n');
    }
    wtd_buf_add(b, "]}", 2);
}

/* The stored result of job id into *text (1), or 0 when it cannot be read (the links then
 * leave the outputs out; the result routes report why). */
static int load_result_quiet(wtd_app *app, int64_t id, char **text, size_t *len)
{
    wtd_err e;
    return wtd_store_get_text(app->store, id, WTD_TEXT_RESULT, text, len, &e) == WTD_OK;
}

static void resp_job(wtd_app *app, wtd_resp *resp, int status, const wtd_job *j, int location)
{
    wtd_buf b = {0};
    /* a 201 describes the job as created: 'accepted', even when a worker has taken it already */
    /* a succeeded job's own status lists every section and format its result has */
    char *outputs = NULL, *text;
    size_t len;
    if (status == 200 && j->status == WTD_SUCCEEDED && app->eng->outputs && load_result_quiet(app, j->id, &text, &len)) {
        if (app->eng->outputs(text, len, &outputs) != WT_OK) outputs = NULL;
        free(text);
    }
    status_info(app, &b, j, status != 201, outputs);
    free(outputs);
    wtd_buf_add(&b, "\n", 1);
    resp_take(resp, status, json_media, &b);
    if (location) snprintf(resp->location, sizeof resp->location, "/v1/jobs/%lld", (long long)j->id);
}

/* A failure of the store or of the server itself: 503 with Retry-After, its cause in the
 * message and in the log. */
static void resp_failure(wtd_resp *resp, const wtd_err *e)
{
    const char *code = e->rc == WTD_ENOMEM ? "out-of-memory" : e->rc == WTD_EFULL ? "store-full" : "store-unavailable";
    fprintf(stderr, "wtd: answering 503 %s: %s\n", code, e->msg[0] ? e->msg : wtd_rc_name(e->rc));
    wtd_resp_error(resp, 503, code, NULL, "the job store cannot be read or written now: %s",
                   e->msg[0] ? e->msg : wtd_rc_name(e->rc));
    resp->retry_after = e->rc == WTD_ENOMEM ? 1 : 5;
}

static void out_of_memory(wtd_resp *resp, const char *what)
{
    wtd_err e;
    wtd_fail(&e, WTD_ENOMEM, "out of memory %s", what);
    resp_failure(resp, &e);
}

/* ---- matching ---- */

static int match(wtd_req *req)
{
    const char *p = req->path;
    for (int r = RT_HEALTHZ; r <= RT_JOBS; r++)
        if (!strcmp(p, routes[r].path)) return r;
    if (!strncmp(p, "/v1/materials/", 14)) {
        const char *n = p + 14;
        size_t l = strlen(n);
        if (l == 0 || l >= sizeof req->section * 2) return RT_NONE;
        for (size_t k = 0; k < l; k++)
            if (!isalnum((unsigned char)n[k]) && n[k] != '-' && n[k] != '_' && n[k] != '.') return RT_NONE;
        return RT_MATERIAL;
    }
    if (!strcmp(p, "/v1/studies") || !strncmp(p, "/v1/studies/", 12)) return RT_STUDIES;
    if (strncmp(p, "/v1/", 4) != 0 && wtd_www_match(p)) return RT_WWW;
    if (strncmp(p, "/v1/jobs/", 9) != 0) return RT_NONE;
    p += 9;
    const char *slash = strchr(p, '/');
    size_t n = slash ? (size_t)(slash - p) : strlen(p);
    req->id = wtd_parse_id(p, n);
    if (!req->id) return RT_NONE;
    if (!slash) return RT_JOB;
    const char *rest = slash + 1;
    if (!strcmp(rest, "results")) return RT_RESULTS;
    if (!strcmp(rest, "provenance")) return RT_PROVENANCE;
    if (!strcmp(rest, "summary")) return RT_SUMMARY;
    const char *dot = strchr(rest, '.');
    size_t sl = dot ? (size_t)(dot - rest) : strlen(rest);
    /* result sections served as /v1/jobs/ID/<section>[.<format>]: the outputs of the table in
     * include/wt/result.h */
    const char *const *sections = wt_output_names();
    for (int i = 0; sections[i]; i++) {
        if (strlen(sections[i]) != sl || strncmp(rest, sections[i], sl) != 0) continue;
        snprintf(req->section, sizeof req->section, "%s", sections[i]);
        const char *f = dot ? dot + 1 : "json";
        size_t fl = strlen(f);
        if (fl == 0 || fl >= sizeof req->format) return RT_NONE;
        for (size_t k = 0; k < fl; k++)
            if (!islower((unsigned char)f[k])) return RT_NONE;
        memcpy(req->format, f, fl + 1);
        return RT_OUTPUT;
    }
    return RT_NONE;
}

/* Constant-time comparison of the bearer token. */
static int token_ok(const char *want, const char *header)
{
    if (!header || strncasecmp(header, "Bearer ", 7) != 0) return 0;
    const char *got = header + 7;
    while (*got == ' ') got++;
    size_t lw = strlen(want), lg = strlen(got);
    unsigned diff = (unsigned)(lw ^ lg);
    for (size_t i = 0; i < lw; i++) diff |= (unsigned char)want[i] ^ (unsigned char)(i < lg ? got[i] : 0);
    return diff == 0;
}

static int media_is(const char *ct, const char *want)
{
    size_t n = strcspn(ct, ";");
    while (n && ct[n - 1] == ' ') n--;
    return strlen(want) == n && !strncasecmp(ct, want, n);
}

static int media_ok(const char *ct)
{
    if (!ct) return 1;
    size_t n = strcspn(ct, ";");
    while (n && ct[n - 1] == ' ') n--;
    static const char *const ok[] = {"application/json", "text/json",
                                     /* what `curl --data` sends: the body is JSON all the same */
                                     "application/x-www-form-urlencoded", NULL};
    for (int i = 0; ok[i]; i++)
        if (strlen(ok[i]) == n && !strncasecmp(ct, ok[i], n)) return 1;
    /* application/<anything>+json */
    if (n > 17 && !strncasecmp(ct, "application/", 12) && !strncasecmp(ct + n - 5, "+json", 5)) return 1;
    return 0;
}

static int key_reserve(wtd_app *app, const char *key)
{
    pthread_mutex_lock(&app->keys_mu);
    for (size_t i = 0; i < app->nkeys; i++) {
        if (!strcmp(app->keys[i], key)) {
            pthread_mutex_unlock(&app->keys_mu);
            return 0;
        }
    }
    if (app->nkeys == app->keys_cap) {
        size_t cap = app->keys_cap ? 2 * app->keys_cap : 16;
        char **k = realloc(app->keys, cap * sizeof *k);
        if (!k) {
            pthread_mutex_unlock(&app->keys_mu);
            return -1;
        }
        app->keys = k;
        app->keys_cap = cap;
    }
    char *dup = strdup(key);
    if (!dup) {
        pthread_mutex_unlock(&app->keys_mu);
        return -1;
    }
    app->keys[app->nkeys++] = dup;
    pthread_mutex_unlock(&app->keys_mu);
    return 1;
}

static void key_release(wtd_app *app, const char *key)
{
    pthread_mutex_lock(&app->keys_mu);
    for (size_t i = 0; i < app->nkeys; i++) {
        if (strcmp(app->keys[i], key)) continue;
        free(app->keys[i]);
        app->keys[i] = app->keys[--app->nkeys];
        break;
    }
    pthread_mutex_unlock(&app->keys_mu);
}

wtd_rc wtd_route_begin(wtd_app *app, wtd_req *req, long long declared_len, wtd_resp *resp)
{
    req->late = app->draining;
    int r = match(req);
    req->route = r;
    if (r == RT_NONE) {
        wtd_resp_error(resp, 404, "not-found", NULL, "no resource at %s", req->path);
        return WTD_DONE;
    }
    enum wtd_method m = req->method == WTD_HEAD ? WTD_GET : req->method;
    if (m == WTD_OTHER || !(routes[r].methods & M(m))) {
        wtd_resp_error(resp, 405, "method-not-allowed", NULL, "%s takes %s", routes[r].path, routes[r].allow);
        snprintf(resp->allow, sizeof resp->allow, "%s", routes[r].allow);
        return WTD_DONE;
    }
    int writes = m == WTD_POST || m == WTD_DELETE;
    if (writes && app->token && !token_ok(app->token, req->header(req->conn, "Authorization"))) {
        wtd_resp_error(resp, 401, "unauthorized", NULL, "this request needs the bearer token of the server");
        resp->auth_challenge = 1;
        return WTD_DONE;
    }
    if (declared_len > 0 && (unsigned long long)declared_len > app->body_max) {
        wtd_resp_error(resp, 413, "payload-too-large", NULL, "the body is over the limit of %zu bytes", app->body_max);
        resp->close = 1;
        return WTD_DONE;
    }
    if (m == WTD_POST) {
        const char *enc = req->header(req->conn, "Content-Encoding");
        if (enc && strcasecmp(enc, "identity") != 0) {
            wtd_resp_error(resp, 415, "unsupported-media-type", NULL, "Content-Encoding %s is not accepted", enc);
            return WTD_DONE;
        }
        const char *ct = req->header(req->conn, "Content-Type");
        if (!media_ok(ct) && !(r == RT_CALIBRATIONS && media_is(ct, "text/csv"))) {
            wtd_resp_error(resp, 415, "unsupported-media-type", NULL, "%s takes application/json%s, not %s",
                           routes[r].path, r == RT_CALIBRATIONS ? " or text/csv" : "", ct);
            return WTD_DONE;
        }
        const char *key = r == RT_JOBS || r == RT_STUDIES ? req->header(req->conn, "Idempotency-Key") : NULL;
        if (key) {
            size_t kl = strlen(key);
            if (kl == 0 || kl > 255) {
                wtd_resp_error(resp, 400, "invalid-idempotency-key", NULL, "Idempotency-Key must have 1 to 255 characters");
                return WTD_DONE;
            }
            int k = key_reserve(app, key);
            if (k == 0) {
                wtd_resp_error(resp, 409, "idempotency-key-in-use", NULL,
                               "a request with this Idempotency-Key is still being processed");
                return WTD_DONE;
            }
            if (k < 0 || !(req->idem_key = strdup(key))) {
                if (k > 0) key_release(app, key);
                out_of_memory(resp, "keeping the Idempotency-Key");
                return WTD_DONE;
            }
        }
    }
    return WTD_PENDING;
}

/* ---- handlers ---- */

/* Job req->id into *j: WTD_OK, or the failure with the answer in resp (404, 503). */
static wtd_rc get_job(wtd_app *app, wtd_req *req, wtd_resp *resp, wtd_job *j)
{
    wtd_err e;
    wtd_rc rc = wtd_store_get_job(app->store, req->id, j, &e);
    if (rc == WTD_NOTFOUND) wtd_resp_error(resp, 404, "not-found", NULL, "no job %lld", (long long)req->id);
    else if (rc != WTD_OK) resp_failure(resp, &e);
    return rc;
}

static wtd_rc submit(wtd_app *app, wtd_req *req, wtd_resp *resp)
{
    if (req->late) { /* arrived after the shutdown signal (one received before is stored) */
        wtd_resp_error(resp, 503, "shutting-down", NULL, "the server is shutting down");
        resp->retry_after = 5;
        return WTD_DONE;
    }
    const wtd_engine *eng = app->eng;
    void *c = NULL;
    wt_error err;
    wt_error_clear(&err);
    wt_status st = eng->parse(req->body ? req->body : "", req->body_len, &c, &err);
    if (st != WT_OK) {
        const char *msg = err.message[0] ? err.message : wt_strerror(st);
        if (st == WT_EJSON) wtd_resp_error(resp, 400, wt_status_code(st), NULL, "%s", msg);
        else if (st == WT_ETOOBIG) wtd_resp_error(resp, 413, wt_status_code(st), NULL, "%s", msg);
        else if (st == WT_ENOMEM) out_of_memory(resp, "parsing the case");
        else wtd_resp_error(resp, 422, wt_status_code(st), err.path, "%s", msg);
        return WTD_DONE;
    }
    /* the canonical text is both what the hashes are taken of and the resolved case the
     * store keeps (so the stored case and case_sha256 can be checked against each other) */
    char *canon = eng->canonical(c);
    if (!canon) {
        eng->case_free(c);
        out_of_memory(resp, "writing the canonical case");
        return WTD_DONE;
    }
    req->resolved = canon;
    const char *ver = eng->version();
    const void *parts[3] = {canon, "", ver};
    size_t lens[3] = {strlen(canon), 1, strlen(ver)};
    wtd_sha256_hex(req->case_sha, 1, parts, lens);
    wtd_sha256_hex(req->hash, 3, parts, lens);
    if (req->idem_key) {
        const void *bp[1] = {req->body ? req->body : ""};
        size_t bl[1] = {req->body_len};
        wtd_sha256_hex(req->fp, 1, bp, bl);
    }
    if (!wtd_jobs_reserve(app->jobs)) {
        eng->case_free(c);
        wtd_resp_error(resp, 429, "queue-full", NULL, "%d accepted jobs are waiting in the store; try again later",
                       wtd_jobs_queued(app->jobs));
        resp->retry_after = wtd_jobs_retry_after(app->jobs);
        return WTD_DONE;
    }
    req->reserved = 1;
    /* the worker takes the parsed case with the job when there is room for it */
    if (wtd_jobs_case_reserve(app->jobs)) req->parsed = c;
    else eng->case_free(c);
    wtd_submit_op *op = &req->w.submit;
    wtd_op_init(&op->op, sizeof *op, WTD_OP_SUBMIT);
    op->now_ms = wtd_now_ms();
    op->case_json = req->body ? req->body : "";
    op->case_len = req->body_len;
    op->resolved_json = req->resolved;
    op->case_sha256 = req->case_sha;
    op->hash = req->hash;
    op->solver_version = ver;
    op->idem_key = req->idem_key;
    op->idem_fp = req->idem_key ? req->fp : NULL;
    return WTD_PENDING;
}

static void job_finished(wtd_resp *resp, const wtd_job *j)
{
    wtd_resp_error(resp, 409, "job-finished", NULL, "job %lld has %s; its result is kept", (long long)j->id,
                   wtd_state_name(j->status));
}

static wtd_rc dismiss(wtd_app *app, wtd_req *req, wtd_resp *resp)
{
    wtd_job j;
    if (get_job(app, req, resp, &j) != WTD_OK) return WTD_DONE;
    if (j.status == WTD_SUCCEEDED || j.status == WTD_FAILED) {
        job_finished(resp, &j);
        return WTD_DONE;
    }
    if (j.status == WTD_DISMISSED) {
        resp_job(app, resp, 200, &j, 0);
        return WTD_DONE;
    }
    wtd_jobs_cancel(app->jobs, j.id);
    wtd_cancel_op *op = &req->w.cancel;
    wtd_op_init(&op->op, sizeof *op, WTD_OP_CANCEL);
    op->job_id = j.id;
    op->now_ms = wtd_now_ms();
    return WTD_PENDING;
}

typedef struct list_ctx {
    wtd_app *app;
    wtd_buf *b;
    int n;
    int64_t last;
} list_ctx;

static int list_one(void *user, const wtd_job *j)
{
    list_ctx *l = user;
    if (l->n++) wtd_buf_add(l->b, ",", 1);
    status_info(l->app, l->b, j, 1, NULL);
    l->last = j->id;
    return 0;
}

static void list_jobs(wtd_app *app, wtd_req *req, wtd_resp *resp)
{
    const char *status = req->query(req->conn, "status");
    const char *lim = req->query(req->conn, "limit");
    const char *after = req->query(req->conn, "after");
    const char *study = req->query(req->conn, "study");
    int64_t study_id = study ? wtd_parse_id(study, strlen(study)) : 0;
    if (study && (!study_id || status || !app->store->ops->study_jobs)) {
        wtd_resp_error(resp, 400, "invalid-parameter", "/query/study", "study is a study id (and goes without status)");
        return;
    }
    wtd_state want;
    if (status) {
        if (wtd_state_parse(status, &want) != 0) {
            wtd_resp_error(resp, 400, "invalid-parameter", "/query/status",
                           "status is one of accepted, running, succeeded, failed, dismissed");
            return;
        }
    }
    long limit = 50;
    if (lim) {
        char *end;
        limit = strtol(lim, &end, 10);
        if (*lim == '\0' || *end || limit < 1 || limit > app->list_max) {
            wtd_resp_error(resp, 400, "invalid-parameter", "/query/limit", "limit is an integer from 1 to %d", app->list_max);
            return;
        }
    }
    int64_t a = 0;
    if (after && !(a = wtd_parse_id(after, strlen(after)))) {
        wtd_resp_error(resp, 400, "invalid-parameter", "/query/after", "after is a job id");
        return;
    }
    wtd_buf b = {0};
    wtd_buf_add(&b, "{\"jobs\":[", 9);
    list_ctx l = {app, &b, 0, 0};
    wtd_err e;
    int listed;
    wtd_rc lrc = study_id ? app->store->ops->study_jobs(app->store, study_id, a, (int)limit, list_one, &l, &listed, &e)
                          : app->store->ops->list(app->store, status ? &want : NULL, a, (int)limit, list_one, &l, &listed, &e);
    if (lrc != WTD_OK) {
        wtd_buf_free(&b);
        resp_failure(resp, &e);
        return;
    }
    /* status and study never come together: one filter word for the links */
    const char *fk = status ? "&status=" : study ? "&study=" : "", *fv = status ? status : study ? study : "";
    wtd_buf_printf(&b, "],\"links\":[{\"href\":\"/v1/jobs?limit=%ld%s%s%s%s\",\"rel\":\"self\"}", limit, fk, fv,
                   after ? "&after=" : "", after ? after : "");
    if (l.n == limit)
        wtd_buf_printf(&b, ",{\"href\":\"/v1/jobs?limit=%ld%s%s&after=%lld\",\"rel\":\"next\"}", limit, fk, fv,
                       (long long)l.last);
    wtd_buf_add(&b, "]}\n", 3);
    resp_take(resp, 200, json_media, &b);
}

/* The stored result of a succeeded job into *text: WTD_OK, or the failure with resp filled. */
static wtd_rc load_result(wtd_app *app, wtd_req *req, wtd_resp *resp, char **text, size_t *len)
{
    wtd_job j;
    wtd_rc rc = get_job(app, req, resp, &j);
    if (rc != WTD_OK) return rc;
    if (j.status != WTD_SUCCEEDED) {
        wtd_resp_error(resp, 404, "result-not-ready", NULL, "job %lld is %s: a result exists once it has succeeded",
                       (long long)j.id, wtd_state_name(j.status));
        return WTD_NOTFOUND;
    }
    wtd_err e;
    if ((rc = wtd_store_get_text(app->store, j.id, WTD_TEXT_RESULT, text, len, &e)) != WTD_OK) resp_failure(resp, &e);
    return rc;
}

typedef struct owned_artifact {
    wtd_artifact_op a;
    char name[32];
    char *body;
} owned_artifact;

static void artifact_done(wtd_op *op)
{
    owned_artifact *a = (owned_artifact *)op;
    if (op->err.rc != WTD_OK)
        fprintf(stderr, "wtd: job %lld: caching %s failed (%s): %s; it is exported again when asked for\n",
                (long long)a->a.job_id, a->name, wtd_rc_name(op->err.rc), op->err.msg);
    free(a->body);
    free(a);
}

/* Caches an export in the store (a result never changes); a failure only costs a later
 * export and is logged. */
static void cache_artifact(wtd_app *app, int64_t id, const char *name, const char *media, const char *buf,
                           size_t blen)
{
    owned_artifact *a = calloc(1, sizeof *a);
    if (!a || !(a->body = malloc(blen ? blen : 1))) {
        free(a);
        fprintf(stderr, "wtd: job %lld: out of memory caching %s\n", (long long)id, name);
        return;
    }
    memcpy(a->body, buf, blen);
    snprintf(a->name, sizeof a->name, "%s", name);
    wtd_op_init(&a->a.op, sizeof a->a, WTD_OP_ARTIFACT);
    a->a.job_id = id;
    a->a.now_ms = wtd_now_ms();
    a->a.name = a->name;
    a->a.media_type = media;
    a->a.body = a->body;
    a->a.body_len = blen;
    a->a.op.done = artifact_done;
    wtd_store_post(app->store, &a->a.op);
}

static void output(wtd_app *app, wtd_req *req, wtd_resp *resp)
{
    char name[32];
    snprintf(name, sizeof name, "%s.%s", req->section, req->format);
    int is_json = !strcmp(req->format, "json");
    if (!is_json) { /* cached export? (only ever written for a succeeded job) */
        char *body;
        size_t len;
        char media[64];
        if (app->store->ops->get_artifact(app->store, req->id, name, &body, &len, media, NULL) == WTD_OK) {
            snprintf(resp->media_buf, sizeof resp->media_buf, "%s", media);
            resp_text(resp, 200, resp->media_buf, body, len);
            return;
        }
    }
    char *text;
    size_t len;
    if (load_result(app, req, resp, &text, &len) != WTD_OK) return;
    if (is_json) {
        json_t *doc = json_loadb(text, len, 0, NULL);
        free(text);
        json_t *sec = doc ? json_object_get(doc, req->section) : NULL;
        if (!sec) {
            json_decref(doc);
            if (!doc) out_of_memory(resp, "reading the stored result");
            else wtd_resp_error(resp, 404, "no-such-output", NULL, "the result has no %s section (see the case's outputs)", req->section);
            return;
        }
        char *out = wtd_json_text(sec, 0);
        json_decref(doc);
        if (!out) {
            out_of_memory(resp, "writing the section");
            return;
        }
        resp_text(resp, 200, json_media, out, strlen(out));
        return;
    }
    if (!app->eng->export_section) {
        free(text);
        wtd_resp_error(resp, 404, "format-unsupported", NULL, "this build of the solver has no %s exporter", req->format);
        return;
    }
    char *buf = NULL;
    size_t blen = 0;
    const char *media = "application/octet-stream";
    wt_error err;
    wt_error_clear(&err);
    wt_status st = app->eng->export_section(text, len, req->section, req->format, &buf, &blen, &media, &err);
    free(text);
    if (st == WT_ENOTFOUND) {
        wtd_resp_error(resp, 404, "no-such-output", NULL, "the result has no %s section", req->section);
        return;
    }
    if (st == WT_ENODATA) {
        wtd_resp_error(resp, 404, wt_status_code(WT_ENODATA), NULL, "%s", err.message[0] ? err.message : "the section is empty");
        return;
    }
    if (st != WT_OK) {
        wtd_resp_error(resp, 404, "format-unsupported", NULL, "%s",
                       err.message[0] ? err.message : "this section has no such format");
        return;
    }
    cache_artifact(app, req->id, name, media, buf, blen);
    resp_text(resp, 200, media, buf, blen);
}

/* GET /v1/jobs/ID/summary?units=si|imperial: the text of bin/wt run --summary. */
static void summary(wtd_app *app, wtd_req *req, wtd_resp *resp)
{
    const char *units = req->query(req->conn, "units");
    if (!units) units = "si";
    if (strcmp(units, "si") != 0 && strcmp(units, "imperial") != 0) {
        wtd_resp_error(resp, 400, "invalid-parameter", NULL, "units must be si or imperial");
        return;
    }
    if (!app->eng->summary) {
        wtd_resp_error(resp, 404, "not-found", NULL, "this build of the solver has no summary");
        return;
    }
    char *text, *buf = NULL;
    size_t len;
    if (load_result(app, req, resp, &text, &len) != WTD_OK) return;
    wt_error err;
    wt_error_clear(&err);
    wt_status st = app->eng->summary(text, len, units, &buf, &err);
    free(text);
    if (st != WT_OK) {
        out_of_memory(resp, "writing the summary");
        return;
    }
    resp_text(resp, 200, "text/plain; charset=utf-8", buf, strlen(buf));
}

static void provenance(wtd_app *app, wtd_req *req, wtd_resp *resp)
{
    wtd_job j;
    if (get_job(app, req, resp, &j) != WTD_OK) return;
    char *job_part, *start_part, *resolved;
    wtd_err e;
    wtd_rc rc = app->store->ops->get_provenance(app->store, j.id, &job_part, &start_part, &resolved, &e);
    if (rc == WTD_NOTFOUND) {
        wtd_resp_error(resp, 404, "provenance-not-ready", NULL, "job %lld is %s: provenance is written when it finishes",
                       (long long)j.id, wtd_state_name(j.status));
        return;
    }
    if (rc != WTD_OK) {
        resp_failure(resp, &e);
        return;
    }
    char *text = wtd_provenance_document(job_part, start_part, resolved);
    free(job_part);
    free(start_part);
    free(resolved);
    if (!text) {
        wtd_err pe;
        wtd_fail(&pe, WTD_ERROR, "the stored provenance of job %lld does not join (invalid JSON or no memory)",
                 (long long)j.id);
        resp_failure(resp, &pe);
        return;
    }
    resp_text(resp, 200, json_media, text, strlen(text));
}

/* The gauges and counters of the store (store.h wtd_store_stats). */
static void store_metrics(wtd_app *app, wtd_buf *b)
{
    wtd_store_stats st;
    wtd_store_stats_get(app->store, &st);
    wtd_buf_printf(b, "# HELP wtd_store_pending_writes Write operations waiting for the next commit.\n"
                      "# TYPE wtd_store_pending_writes gauge\nwtd_store_pending_writes %d\n"
                      "# HELP wtd_store_writable 1 while the last write transaction committed.\n"
                      "# TYPE wtd_store_writable gauge\nwtd_store_writable %d\n",
                   st.pending, st.writable);
    wtd_buf_printf(b, "# HELP wtd_store_transactions_total Write transactions committed or failed (group commits).\n"
                      "# TYPE wtd_store_transactions_total counter\nwtd_store_transactions_total %ld\n"
                      "# HELP wtd_store_writes_total Write operations carried by those transactions.\n"
                      "# TYPE wtd_store_writes_total counter\nwtd_store_writes_total %ld\n",
                   st.transactions, st.ops);
    wtd_buf_printf(b, "# HELP wtd_store_apply_seconds_total Writer time in the statements of the write transactions.\n"
                      "# TYPE wtd_store_apply_seconds_total counter\nwtd_store_apply_seconds_total %.6f\n"
                      "# HELP wtd_store_commit_seconds_total Writer time in COMMIT, with its fsync.\n"
                      "# TYPE wtd_store_commit_seconds_total counter\nwtd_store_commit_seconds_total %.6f\n"
                      "# HELP wtd_store_checkpoints_total WAL checkpoints run (on their own thread).\n"
                      "# TYPE wtd_store_checkpoints_total counter\nwtd_store_checkpoints_total %ld\n",
                   st.apply_s, st.commit_s, st.checkpoints);
    wtd_buf_printf(b, "# HELP wtd_store_fenced_total Writes refused because their lease was no longer held.\n"
                      "# TYPE wtd_store_fenced_total counter\nwtd_store_fenced_total %ld\n"
                      "# HELP wtd_store_leases_expired_total Leases returned to accepted by the sweeper.\n"
                      "# TYPE wtd_store_leases_expired_total counter\nwtd_store_leases_expired_total %ld\n"
                      "# HELP wtd_store_leases_released_total Leases of nodes gone (no session) returned to accepted.\n"
                      "# TYPE wtd_store_leases_released_total counter\nwtd_store_leases_released_total %ld\n"
                      "# HELP wtd_store_reconnects_total Store connections re-established after a loss.\n"
                      "# TYPE wtd_store_reconnects_total counter\nwtd_store_reconnects_total %ld\n",
                   st.fenced, st.expired, st.released, st.reconnects);
}

static void metrics(wtd_app *app, wtd_resp *resp)
{
    long counts[WTD_STATE_COUNT];
    wtd_err e;
    if (app->store->ops->counts(app->store, counts, &e) != WTD_OK) {
        resp_failure(resp, &e);
        return;
    }
    wtd_buf b = {0};
    wtd_buf_printf(&b, "# HELP wtd_jobs Jobs in the store, by status.\n# TYPE wtd_jobs gauge\n");
    for (int i = 0; i < WTD_STATE_COUNT; i++)
        wtd_buf_printf(&b, "wtd_jobs{status=\"%s\"} %ld\n", wtd_state_name((wtd_state)i), counts[i]);
    wtd_buf_printf(&b, "# HELP wtd_queue_length Accepted jobs waiting for a worker.\n# TYPE wtd_queue_length gauge\n"
                       "wtd_queue_length %d\n", wtd_jobs_queued(app->jobs));
    wtd_buf_printf(&b, "# HELP wtd_jobs_running Jobs being solved now.\n# TYPE wtd_jobs_running gauge\n"
                       "wtd_jobs_running %d\n", wtd_jobs_running(app->jobs));
    wtd_buf_printf(&b, "# HELP wtd_workers_alive Worker threads alive.\n# TYPE wtd_workers_alive gauge\n"
                       "wtd_workers_alive %d\n", wtd_jobs_alive(app->jobs));
    wtd_buf_printf(&b, "# HELP wtd_jobs_finished_total Jobs finished by this process, by final status.\n"
                       "# TYPE wtd_jobs_finished_total counter\n");
    for (int i = WTD_SUCCEEDED; i < WTD_STATE_COUNT; i++)
        wtd_buf_printf(&b, "wtd_jobs_finished_total{status=\"%s\"} %ld\n", wtd_state_name((wtd_state)i),
                       atomic_load(&app->metrics->jobs_finished[i]));
    store_metrics(app, &b);
    if (wtd_metrics_render(app->metrics, &b) != 0 || !b.data) {
        wtd_buf_free(&b);
        out_of_memory(resp, "writing the metrics");
        return;
    }
    resp_take(resp, 200, "text/plain; version=0.0.4; charset=utf-8", &b);
}

static void materials(wtd_app *app, wtd_req *req, wtd_resp *resp)
{
    const char *name = req->route == RT_MATERIAL ? req->path + 14 : NULL;
    json_t *m = app->eng->materials ? app->eng->materials(name) : NULL;
    if (!m) {
        const char *near = name && app->eng->material_suggest ? app->eng->material_suggest(name) : NULL;
        wtd_resp_error(resp, 404, "not-found", NULL, "no material '%s' in the library%s%s%s", name ? name : "",
                       near ? " (did you mean '" : "", near ? near : "", near ? "'?)" : "");
        return;
    }
    char *text = req->route == RT_MATERIALS ? NULL : wtd_json_text(m, 0);
    if (!text) {
        json_t *doc = json_pack("{s:o}", "materials", m);
        text = doc ? wtd_json_text(doc, 0) : NULL;
        json_decref(doc);
    } else {
        json_decref(m);
    }
    if (!text) {
        out_of_memory(resp, "writing the materials");
        return;
    }
    resp_text(resp, 200, json_media, text, strlen(text));
}

/* POST /v1/calibrations: a CSV table (text/csv, ?select=col=val,...) or a JSON document
 * {"csv": "...", "select": "..."}; the fit is synchronous (it takes milliseconds). */
static void calibrate(wtd_app *app, wtd_req *req, wtd_resp *resp)
{
    const char *ct = req->header(req->conn, "Content-Type");
    const char *csv = req->body ? req->body : "";
    size_t len = req->body_len;
    const char *select = req->query(req->conn, "select");
    json_t *doc = NULL;
    if (!app->eng->calibrate) {
        wtd_resp_error(resp, 404, "not-found", NULL, "this build has no calibration");
        return;
    }
    if (!ct || !media_is(ct, "text/csv")) {
        json_error_t je;
        doc = json_loadb(csv, len, JSON_REJECT_DUPLICATES, &je);
        if (!doc) {
            wtd_resp_error(resp, 400, wt_status_code(WT_EJSON), NULL, "%s (line %d)", je.text, je.line);
            return;
        }
        json_t *c = json_object_get(doc, "csv");
        json_t *sel = json_object_get(doc, "select");
        if (!json_is_string(c) || (sel && !json_is_string(sel))) {
            const char *where = json_is_string(c) ? "/select" : "/csv";
            json_decref(doc);
            wtd_resp_error(resp, 422, "invalid", where,
                           "expected {\"csv\": \"velocity_fps,depth_in\\n...\", \"select\": \"col=val,...\"}");
            return;
        }
        csv = json_string_value(c);
        len = json_string_length(c);
        if (sel) select = json_string_value(sel);
    }
    json_t *out = NULL;
    wt_error err;
    wt_error_clear(&err);
    wt_status st = app->eng->calibrate(csv, len, select, &out, &err);
    json_decref(doc);
    if (st != WT_OK) {
        wtd_resp_error(resp, 422, wt_status_code(st), err.path[0] ? err.path : NULL, "%s",
                       err.message[0] ? err.message : wt_strerror(st));
        return;
    }
    char *text = wtd_json_text(out, 0);
    json_decref(out);
    if (!text) {
        out_of_memory(resp, "writing the calibration");
        return;
    }
    resp_text(resp, 200, json_media, text, strlen(text));
}

wtd_rc wtd_route_finish(wtd_app *app, wtd_req *req, wtd_resp *resp)
{
    enum wtd_method m = req->method == WTD_HEAD ? WTD_GET : req->method;
    wtd_job j;
    switch (req->route) {
    case RT_HEALTHZ: {
        wtd_buf b = {0};
        wtd_buf_printf(&b, "{\"status\":\"ok\",\"version\":\"%s\"}\n", app->eng->version());
        resp_take(resp, 200, json_media, &b);
        return WTD_DONE;
    }
    case RT_READYZ:
        wtd_op_init(&req->w.op, sizeof req->w.probe, WTD_OP_PROBE);
        req->w.probe.now_ms = wtd_now_ms();
        return WTD_PENDING;
    case RT_METRICS:
        metrics(app, resp);
        return WTD_DONE;
    case RT_OPENAPI: {
        const wtd_embedded *e = wtd_embedded_find("schema/openapi.yaml");
        char *t = e ? malloc(e->len + 1) : NULL;
        if (!t) {
            wtd_resp_error(resp, 404, "not-found", NULL, "this build carries no OpenAPI description");
            return WTD_DONE;
        }
        memcpy(t, e->data, e->len + 1);
        resp_text(resp, 200, "application/yaml", t, e->len);
        return WTD_DONE;
    }
    case RT_MATERIALS:
    case RT_MATERIAL:
        materials(app, req, resp);
        return WTD_DONE;
    case RT_CALIBRATIONS:
        calibrate(app, req, resp);
        return WTD_DONE;
    case RT_JOBS:
        if (m == WTD_POST) return submit(app, req, resp);
        list_jobs(app, req, resp);
        return WTD_DONE;
    case RT_JOB:
        if (m == WTD_DELETE) return dismiss(app, req, resp);
        if (get_job(app, req, resp, &j) == WTD_OK) resp_job(app, resp, 200, &j, 0);
        return WTD_DONE;
    case RT_RESULTS: {
        char *text;
        size_t len;
        if (load_result(app, req, resp, &text, &len) == WTD_OK) resp_text(resp, 200, json_media, text, len);
        return WTD_DONE;
    }
    case RT_PROVENANCE:
        provenance(app, req, resp);
        return WTD_DONE;
    case RT_SUMMARY:
        summary(app, req, resp);
        return WTD_DONE;
    case RT_OUTPUT:
        output(app, req, resp);
        return WTD_DONE;
    case RT_WWW:
        wtd_www_serve(req->path, req->header(req->conn, "If-None-Match"), resp);
        return WTD_DONE;
    case RT_STUDIES:
        if (!app->studies) wtd_resp_error(resp, 404, "not-found", NULL, "this server runs no studies");
        else if (m == WTD_POST && req->late) wtd_resp_error(resp, 503, "shutting-down", NULL, "the server is shutting down");
        else wtd_studies_route(app->studies, req->method, req->path, req->body, req->body_len, req->idem_key, resp);
        return WTD_DONE;
    default:
        wtd_resp_error(resp, 404, "not-found", NULL, "no resource at %s", req->path);
        return WTD_DONE;
    }
}

static void probe_written(wtd_app *app, wtd_resp *resp)
{
    int alive = wtd_jobs_alive(app->jobs);
    wtd_buf b = {0};
    int ready = alive > 0 && !app->draining;
    wtd_buf_printf(&b, "{\"status\":\"%s\",\"store\":\"writable\",\"workers_alive\":%d}\n",
                   ready ? "ready" : "not-ready", alive);
    resp_take(resp, ready ? 200 : 503, json_media, &b);
    if (!ready) resp->retry_after = 5;
}

static void submit_written(wtd_app *app, wtd_req *req, wtd_resp *resp)
{
    const wtd_submit_op *op = &req->w.submit;
    wtd_job j;
    if (op->op.err.rc == WTD_KEY_MISMATCH) {
        wtd_resp_error(resp, 422, "idempotency-key-reused", NULL, "this Idempotency-Key was used with another request body");
        return;
    }
    if (op->op.err.rc == WTD_OK) { /* wtd_route_committed() queued it */
        memset(&j, 0, sizeof j);
        j.id = op->job_id;
        j.status = WTD_ACCEPTED;
        j.created_ms = j.updated_ms = op->now_ms;
        snprintf(j.case_sha256, sizeof j.case_sha256, "%s", req->case_sha);
        snprintf(j.message, sizeof j.message, "queued");
        resp_job(app, resp, 201, &j, 1);
        return;
    }
    /* an existing job: the same case and solver version, or the same key and body */
    req->id = op->job_id;
    if (get_job(app, req, resp, &j) == WTD_OK) resp_job(app, resp, 200, &j, 1);
}

void wtd_route_written(wtd_app *app, wtd_req *req, wtd_resp *resp)
{
    const wtd_op *op = &req->w.op;
    wtd_job j;
    if (wtd_rc_failed(op->err.rc)) {
        resp_failure(resp, &op->err);
        return;
    }
    switch (op->kind) {
    case WTD_OP_PROBE:
        probe_written(app, resp);
        return;
    case WTD_OP_SUBMIT:
        submit_written(app, req, resp);
        return;
    case WTD_OP_CANCEL:
        if (get_job(app, req, resp, &j) != WTD_OK) return;
        if (j.status == WTD_SUCCEEDED || j.status == WTD_FAILED) job_finished(resp, &j);
        else resp_job(app, resp, 200, &j, 0);
        return;
    default: {
        wtd_err e;
        wtd_fail(&e, WTD_ERROR, "no answer for store operation %d", (int)op->kind);
        resp_failure(resp, &e);
        return;
    }
    }
}

void wtd_route_committed(wtd_app *app, wtd_req *req)
{
    const wtd_submit_op *op = &req->w.submit;
    if (req->w.op.kind == WTD_OP_SUBMIT && op->op.err.rc == WTD_OK && req->reserved) {
        req->reserved = 0;
        if (req->parsed) {
            wtd_jobs_enqueue_case(app->jobs, op->job_id, req->parsed, req->case_sha, req->hash);
            req->parsed = NULL;
        } else {
            wtd_jobs_enqueue(app->jobs, op->job_id);
        }
    }
}

void wtd_route_end(wtd_app *app, wtd_req *req)
{
    if (req->idem_key) {
        key_release(app, req->idem_key);
        free(req->idem_key);
        req->idem_key = NULL;
    }
    if (req->reserved) {
        wtd_jobs_release(app->jobs);
        req->reserved = 0;
    }
    if (req->parsed) { /* not handed over: an existing job, or the write failed */
        app->eng->case_free(req->parsed);
        wtd_jobs_case_release(app->jobs);
        req->parsed = NULL;
    }
    free(req->resolved);
    req->resolved = NULL;
}
