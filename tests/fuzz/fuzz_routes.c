/* fuzz_routes.c - fuzz target of the HTTP request handling of wtd without sockets: route matching,
 * method, token, size and media-type checks, the Idempotency-Key, the query parameters, and each
 * handler on the body (server/routes.c, studies_http.c, www.c), with a real SQLite store and the
 * libwt engine whose run answers with one result computed at start (so that submissions finish
 * at once and the output routes have a result to export).
 *
 * An input is a request as text: "METHOD PATH[?QUERY]" on the first line, "Name: value" header
 * lines, an empty line, then the body (to the end). QUERY is NAME=VALUE pairs joined by '&', taken
 * as they stand (the HTTP layer would have decoded them). Writes need "Authorization: Bearer
 * fuzz". Every answer must have a status from 100 to 599, and a body of the length it states.
 */
#include <stdatomic.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include <wt/wt.h>

#include "fuzz.h"
#include "jobs.h"
#include "routes.h"
#include "store.h"
#include "studies.h"

#define MAX_KV 16

typedef struct conn {
    char *hdr[MAX_KV][2], *qry[MAX_KV][2];
    int nh, nq;
} conn;

static const char *find(char *(*kv)[2], int n, const char *name)
{
    for (int i = 0; i < n; i++)
        if (!strcasecmp(kv[i][0], name)) return kv[i][1];
    return NULL;
}
static const char *hdr(void *c, const char *n) { return find(((conn *)c)->hdr, ((conn *)c)->nh, n); }
static const char *qry(void *c, const char *n)
{
    conn *x = c;
    for (int i = 0; i < x->nq; i++)
        if (!strcmp(x->qry[i][0], n)) return x->qry[i][1];
    return NULL;
}

static wtd_app app;
static wtd_engine engine;
static char *canned_result;
static char dir[64] = "/tmp/wt-fuzz-routes-XXXXXX";
static int verbose; /* WT_FUZZ_VERBOSE=1: each request and its answer on stderr */

/* The stand-in run: the result computed at start, whatever the case. */
static wt_status canned_run(const void *c, char **result_json, char **methods_json, wt_progress *pg)
{
    *result_json = strdup(canned_result);
    if (methods_json) *methods_json = NULL;
    return *result_json ? WT_OK : WT_ENOMEM;
}

static const char *const canned_case =
    "{\"projectile\": {\"shape\": \"cylinder\", \"diameter\": \"3 mm\", \"length\": \"3 mm\", \"material\": "
    "\"steel\"}, \"impact\": {\"velocity\": \"900 ft/s\"}, \"target\": {\"model\": \"left_ventricle\"}, "
    "\"model\": {\"dof\": 6}, \"cavity\": {\"stations\": 12}, \"heart\": {\"beats\": 1, \"steps_per_beat\": 40}, "
    "\"outputs\": [\"penetration\", \"trajectory\", \"tract\", \"strain\", \"bleeding\"]}";

/* At exit: the worker stopped before the store closes, then the store's files removed. */
static void shut_down(void)
{
    wtd_jobs_stop(app.jobs, 2.0);
    wtd_jobs_free(app.jobs);
    wtd_studies_free(app.studies);
    wtd_store_close(app.store);
    wtd_app_destroy(&app);
    free(canned_result);

    static const char *const files[] = {"wt.db", "wt.db-wal", "wt.db-shm", "wt.db-journal", NULL};
    char path[128];
    for (int i = 0; files[i]; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, files[i]);
        unlink(path);
    }
    rmdir(dir);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    wt_init();
    verbose = getenv("WT_FUZZ_VERBOSE") != NULL;
    engine = *wtd_engine_wt();
    void *c = NULL;
    wt_error err = {0};
    wt_progress pg;
    wt_progress_init(&pg);
    if (engine.parse(canned_case, strlen(canned_case), &c, &err) != WT_OK ||
        engine.run(c, &canned_result, NULL, &pg) != WT_OK)
        fuzz_fail("the canned case does not run: %s %s", err.message, pg.err.message);
    engine.case_free(c);
    engine.run = canned_run;

    if (!mkdtemp(dir)) fuzz_fail("no temporary directory");
    char path[128];
    snprintf(path, sizeof path, "%s/wt.db", dir);
    wtd_store_config sc;
    wtd_store_config_default(&sc);
    sc.path = path;
    sc.sync_full = 0;
    sc.readers = 2;
    wtd_store *st;
    wtd_err e;
    if (wtd_store_open(&sc, &st, NULL, &e) != WTD_OK) fuzz_fail("store: %s", e.msg);
    static wtd_metrics metrics;
    wtd_studies *studies;
    if (wtd_studies_create(st, &engine, &studies, &e) != WTD_OK) fuzz_fail("studies: %s", e.msg);
    /* the studies' expander is not started: a study is stored and listed, its members never
     * queued, so that one input cannot load the fuzzer with thousands of jobs */
    wtd_jobs_config jc = {.workers = 1, .queue_max = 8, .job_timeout_s = 5, .host = "fuzz",
                          .finish_hook = wtd_studies_finish_hook, .hook_user = studies};
    wtd_jobs *q;
    if (wtd_jobs_start(&jc, st, &engine, &metrics, &q, &e) != WTD_OK) fuzz_fail("jobs: %s", e.msg);
    wtd_app_init(&app);
    app.store = st;
    app.jobs = q;
    app.studies = studies;
    app.eng = &engine;
    app.metrics = &metrics;
    app.body_max = 1u << 20;
    app.token = "fuzz";
    app.list_max = 50;
    atexit(shut_down);
    return 0;
}

static enum wtd_method method_of(const char *m)
{
    static const char *const names[] = {"GET", "HEAD", "POST", "DELETE"};
    for (int i = 0; i < 4; i++)
        if (!strcmp(m, names[i])) return (enum wtd_method)i;
    return WTD_OTHER;
}

/* Splits text (NUL-terminated, modified) into the request line, headers and body. */
static void parse_request(char *text, size_t size, wtd_req *req, conn *c)
{
    char *body = strstr(text, "\n\n");
    if (body) {
        *body = '\0';
        body += 2;
    }
    char *save = NULL, *line = strtok_r(text, "\n", &save);
    char *path = line ? strchr(line, ' ') : NULL;
    if (path) *path++ = '\0';
    req->method = method_of(line ? line : "");
    req->path = path ? path : "/";
    char *q = path ? strchr(path, '?') : NULL;
    if (q) {
        *q++ = '\0';
        char *s2 = NULL;
        for (char *kv = strtok_r(q, "&", &s2); kv && c->nq < MAX_KV; kv = strtok_r(NULL, "&", &s2)) {
            char *eq = strchr(kv, '=');
            if (eq) *eq++ = '\0';
            c->qry[c->nq][0] = kv;
            c->qry[c->nq++][1] = eq ? eq : "";
        }
    }
    while ((line = strtok_r(NULL, "\n", &save)) && c->nh < MAX_KV) {
        char *colon = strchr(line, ':');
        if (!colon) continue;
        *colon++ = '\0';
        while (*colon == ' ') colon++;
        c->hdr[c->nh][0] = line;
        c->hdr[c->nh++][1] = colon;
    }
    req->body = body;
    req->body_len = body ? size - (size_t)(body - text) : 0;
}

/* A streamed body (a study's table) read to its end, as the HTTP layer sends it, then released. */
static void drain_stream(wtd_resp *r)
{
    if (!r->stream) return;
    char buf[64 * 1024];
    long n;
    while ((n = r->stream->read(r->stream, buf, sizeof buf)) > 0)
        if ((size_t)n > sizeof buf) fuzz_fail("a stream read of %ld bytes into %zu", n, sizeof buf);
    r->stream->release(r->stream);
    r->stream = NULL;
}

static void check_resp(const wtd_resp *r)
{
    if (r->status < 100 || r->status > 599) fuzz_fail("status %d", r->status);
    if (r->len && !r->body) fuzz_fail("a body of %zu bytes without data", r->len);
    if (r->body && r->len) {
        volatile char last = r->body[r->len - 1]; /* the sanitizers see a short buffer */
        (void)last;
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (!text) return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    conn c = {0};
    wtd_req req;
    wtd_resp resp;
    memset(&req, 0, sizeof req);
    memset(&resp, 0, sizeof resp);
    parse_request(text, size, &req, &c);
    req.conn = &c;
    req.header = hdr;
    req.query = qry;
    const char *cl = hdr(&c, "Content-Length");
    long long declared = cl ? atoll(cl) : (long long)req.body_len;
    if (wtd_route_begin(&app, &req, declared, &resp) == WTD_PENDING &&
        wtd_route_finish(&app, &req, &resp) == WTD_PENDING) {
        wtd_store_exec(app.store, &req.w.op);
        wtd_route_committed(&app, &req);
        wtd_route_written(&app, &req, &resp);
    }
    check_resp(&resp);
    drain_stream(&resp);
    if (verbose)
        fprintf(stderr, "%d %s -> %d %.100s\n", (int)req.method, req.path, resp.status, resp.body ? resp.body : "");
    wtd_route_end(&app, &req);
    free(resp.body);
    free(text);
    return 0;
}
