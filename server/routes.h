/* routes.h - the HTTP API of wtd (DESIGN.md "HTTP"), independent of libmicrohttpd so that the
 * unit tests can call it directly.
 *
 * A request goes through two steps. wtd_route_begin() runs as soon as the headers are in:
 * it matches the route, checks the method, the bearer token, the declared body size and the
 * media type, and takes the Idempotency-Key; it may answer at once (an error). Once the
 * body is complete wtd_route_finish() answers it, or, for a request that writes to the store,
 * fills req->w (a typed store operation) and returns WTD_PENDING: the caller posts req->w.op
 * (asynchronously, see store.h), and when it is done calls wtd_route_written() for the answer.
 */
#ifndef WTD_ROUTES_H
#define WTD_ROUTES_H

#include <pthread.h>
#include <stdatomic.h>
#include <stddef.h>
#include <stdint.h>

#include "engine.h"
#include "jobs.h"
#include "metrics.h"
#include "store.h"

struct wtd_studies;

typedef struct wtd_app {
    wtd_store *store;
    wtd_jobs *jobs;
    struct wtd_studies *studies; /* /v1/studies (studies.h); NULL: none */
    const wtd_engine *eng;
    wtd_metrics *metrics;
    size_t body_max;      /* largest request body, bytes */
    const char *token;    /* bearer token for POST and DELETE, NULL when none */
    int list_max;         /* largest page of GET /v1/jobs */
    atomic_int draining;  /* set at shutdown: writes get 503 */
    /* idempotency keys of requests in progress */
    pthread_mutex_t keys_mu;
    char **keys;
    size_t nkeys, keys_cap;
} wtd_app;

void wtd_app_init(wtd_app *app);
void wtd_app_destroy(wtd_app *app);

enum wtd_method { WTD_GET, WTD_HEAD, WTD_POST, WTD_DELETE, WTD_OTHER };

/* A body produced while it is sent (the member table of a large study): read fills at most max
 * bytes of buf and returns how many, 0 at the end, -1 on failure (the connection is then
 * closed); release frees it, whether or not it was read. */
typedef struct wtd_stream {
    long (*read)(struct wtd_stream *s, char *buf, size_t max);
    void (*release)(struct wtd_stream *s);
} wtd_stream;

typedef struct wtd_resp {
    int status;
    const char *media;     /* Content-Type (static, or media_buf) */
    char media_buf[64];
    char *body;            /* malloc'd, owned by the response */
    size_t len;
    wtd_stream *stream;    /* instead of body: sent chunked as it is read (owned), NULL none */
    char location[96];     /* Location header, "" for none */
    char allow[48];        /* Allow header (405), "" for none */
    int retry_after;       /* seconds, 0 for none */
    int auth_challenge;    /* add WWW-Authenticate: Bearer */
    int close;             /* add Connection: close */
    const char *cache_control; /* Cache-Control (static), NULL for no-store */
    const char *policy;    /* Content-Security-Policy (static, with nosniff), NULL for none */
    char etag[48];         /* ETag header, "" for none */
} wtd_resp;

/* Header / query lookup supplied by the HTTP layer (NULL when absent). */
typedef const char *(*wtd_lookup_fn)(void *conn, const char *name);

typedef struct wtd_req {
    enum wtd_method method;
    const char *path;
    void *conn;
    wtd_lookup_fn header, query;
    /* filled by begin */
    int route;
    int late;              /* the request began after the shutdown signal */
    int64_t id;
    char section[16], format[12]; /* format: the longest name, "biogears", and its NUL */
    char *idem_key;        /* owned, reserved in app->keys while the request lives */
    /* body (owned by the HTTP layer) */
    const char *body;
    size_t body_len;
    /* a pending write: the typed operation of the route */
    union {
        wtd_op op; /* the header of each */
        wtd_submit_op submit;
        wtd_cancel_op cancel;
        wtd_probe_op probe;
    } w;
    int reserved;          /* a queue place was taken */
    char *resolved;        /* canonical text of the resolved case (stored with the job) */
    char case_sha[65], hash[65], fp[65];
    void *parsed;          /* the parsed case, handed to the worker with the job (owned) */
} wtd_req;

/* Returns WTD_DONE with resp filled when the request is answered now, else WTD_PENDING
 * (read the body, then call finish). declared_len is the Content-Length (-1 unknown). */
wtd_rc wtd_route_begin(wtd_app *app, wtd_req *req, long long declared_len, wtd_resp *resp);
/* The body is complete. WTD_DONE (resp filled) or WTD_PENDING (req->w.op to be posted). */
wtd_rc wtd_route_finish(wtd_app *app, wtd_req *req, wtd_resp *resp);
/* req->w.op was committed (or failed): runs on the store's writer thread, before the answer
 * is built and whether or not the client is still there - a committed job is queued here,
 * so that a client that hangs up while its submission commits cannot leave it unqueued. */
void wtd_route_committed(wtd_app *app, wtd_req *req);
/* req->w.op is done: fills resp. */
void wtd_route_written(wtd_app *app, wtd_req *req, wtd_resp *resp);
/* Releases what the request holds (idempotency key, queue place, strings). */
void wtd_route_end(wtd_app *app, wtd_req *req);

/* An error response {"error": {"code", "message", "path"}} (path may be NULL). */
void wtd_resp_error(wtd_resp *resp, int status, const char *code, const char *path, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

/* The route table, for `wtd --routes` and the OpenAPI test: "GET /v1/jobs/{jobId}" lines. */
void wtd_routes_print(void);

#endif
