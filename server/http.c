/* http.c - the HTTP front of wtd on libmicrohttpd 0.9.75 (Debian 12), an epoll thread pool.
 *
 * Traps of libmicrohttpd this file is written around:
 * - A response queued on the handler's first call, before the body was read, makes MHD drop
 *   the rest of the upload and close the connection. So every request is answered on a later
 *   call, once the body is complete, and keep-alive survives; the exceptions are refusals of
 *   a request that carries a body (401, 413, 415 ...), where not reading it is the point and
 *   the response says Connection: close.
 * - A body over the cap is refused with 413 from the declared Content-Length, before any of
 *   it is read (the client never gets 100 Continue). A chunked body has no declared length,
 *   and 0.9.75 refuses a response queued while an upload is under way (MHD_queue_response
 *   returns MHD_NO and the connection is dropped without an answer), so once a chunked body
 *   passes the cap the rest is read and thrown away, never buffered, and the 413 goes out
 *   when it ends; past 8 times the cap the connection is simply closed.
 * - The connection timeout defaults to none: MHD_OPTION_CONNECTION_TIMEOUT is always set, as
 *   are MHD_OPTION_CONNECTION_LIMIT and MHD_OPTION_PER_IP_CONNECTION_LIMIT.
 * - Handlers run on the pool threads, so none of them may block on the store's commit: a
 *   request that writes suspends its connection (MHD_suspend_connection), hands its operation
 *   to the store's writer thread, and the commit callback resumes it (MHD_ALLOW_SUSPEND_RESUME).
 * - The connection timeout is an idle timeout: a client that sends a header line every few
 *   seconds (slowloris) never reaches it. The header deadline is wtd's own: every connection
 *   is registered as it opens (MHD_OPTION_NOTIFY_CONNECTION) with a deadline for its
 *   request's headers, cleared when they are in (the handler's first call) and set again when
 *   the request ends; a watchdog thread shuts down (shutdown(2)) the socket of a connection
 *   past its deadline, and MHD closes it as a peer that hung up. MHD calls the CLOSED
 *   notification before it closes the socket, and the registry's lock is held around both
 *   the shutdown and the removal, so the watchdog never touches a socket number reused.
 * - MHD_stop_daemon does not drain: shutdown first calls MHD_quiesce_daemon (needs MHD_USE_ITC)
 *   and closes the listening socket, waits for the requests in flight, then stops.
 */
#include "http.h"

#include <arpa/inet.h>
#include <microhttpd.h>
#include <netdb.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <pthread.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include "util.h"

/* An open connection of the header-deadline registry. */
typedef struct hconn {
    int fd;
    double deadline; /* monotonic s; 0 while a request is being handled */
    int cut;
    struct hconn *prev, *next;
} hconn;

struct wtd_http {
    wtd_app *app;
    struct MHD_Daemon *d;
    atomic_int inflight;
    int quiesced;
    double header_s;      /* 0: no header deadline */
    pthread_mutex_t mu;   /* the registry */
    pthread_cond_t wake;
    hconn *conns;
    int stopping, watchdog_started;
    pthread_t watchdog;
    atomic_long header_cut; /* connections closed at the header deadline */
};

enum { ST_BODY, ST_EARLY, ST_TOO_BIG, ST_SUSPENDED, ST_WRITTEN, ST_ANSWERED };

typedef struct conn_ctx {
    wtd_http *h;
    struct MHD_Connection *c;
    int state;
    wtd_req req;
    wtd_resp resp;
    wtd_buf body;
    size_t discarded;
} conn_ctx;

static const char *lookup_header(void *conn, const char *name)
{
    return MHD_lookup_connection_value(conn, MHD_HEADER_KIND, name);
}

static const char *lookup_query(void *conn, const char *name)
{
    return MHD_lookup_connection_value(conn, MHD_GET_ARGUMENT_KIND, name);
}

static ssize_t stream_read(void *cls, uint64_t pos, char *buf, size_t max)
{
    (void)pos;
    wtd_stream *s = cls;
    long n = s->read(s, buf, max);
    return n > 0 ? (ssize_t)n : n == 0 ? MHD_CONTENT_READER_END_OF_STREAM : MHD_CONTENT_READER_END_WITH_ERROR;
}

static void stream_release(void *cls)
{
    wtd_stream *s = cls;
    s->release(s);
}

static enum MHD_Result send_resp(conn_ctx *x, wtd_resp *r)
{
    struct MHD_Response *res;
    if (r->stream) { /* chunked: the body is made as it is sent */
        res = MHD_create_response_from_callback(MHD_SIZE_UNKNOWN, 64 * 1024, stream_read, r->stream, stream_release);
        if (!res) r->stream->release(r->stream);
        r->stream = NULL;
        if (!res) return MHD_NO;
    } else {
        res = MHD_create_response_from_buffer(r->len, r->body, MHD_RESPMEM_MUST_FREE);
    }
    if (!res) {
        free(r->body);
        r->body = NULL;
        return MHD_NO;
    }
    r->body = NULL; /* MHD frees it */
    MHD_add_response_header(res, MHD_HTTP_HEADER_CONTENT_TYPE, r->media ? r->media : "application/json");
    if (r->location[0]) MHD_add_response_header(res, MHD_HTTP_HEADER_LOCATION, r->location);
    if (r->allow[0]) MHD_add_response_header(res, MHD_HTTP_HEADER_ALLOW, r->allow);
    if (r->retry_after > 0) {
        char ra[16];
        snprintf(ra, sizeof ra, "%d", r->retry_after);
        MHD_add_response_header(res, MHD_HTTP_HEADER_RETRY_AFTER, ra);
    }
    if (r->auth_challenge) MHD_add_response_header(res, MHD_HTTP_HEADER_WWW_AUTHENTICATE, "Bearer realm=\"wtd\"");
    if (r->close || x->h->app->draining) MHD_add_response_header(res, MHD_HTTP_HEADER_CONNECTION, "close");
    MHD_add_response_header(res, MHD_HTTP_HEADER_CACHE_CONTROL, r->cache_control ? r->cache_control : "no-store");
    if (r->etag[0]) MHD_add_response_header(res, MHD_HTTP_HEADER_ETAG, r->etag);
    if (r->policy) {
        MHD_add_response_header(res, MHD_HTTP_HEADER_CONTENT_SECURITY_POLICY, r->policy);
        MHD_add_response_header(res, MHD_HTTP_HEADER_X_CONTENT_TYPE_OPTIONS, "nosniff");
    }
    enum MHD_Result ok = MHD_queue_response(x->c, (unsigned)r->status, res);
    MHD_destroy_response(res);
    if (x->h->app->metrics) wtd_metrics_http(x->h->app->metrics, r->status);
    x->state = ST_ANSWERED;
    return ok;
}

/* Store commit callback (writer thread): the answer is ready to be built; wake the connection. */
static void on_written(wtd_op *op)
{
    conn_ctx *x = op->user;
    wtd_route_committed(x->h->app, &x->req);
    x->state = ST_WRITTEN;
    MHD_resume_connection(x->c);
}

static enum wtd_method method_of(const char *m)
{
    if (!strcmp(m, "GET")) return WTD_GET;
    if (!strcmp(m, "HEAD")) return WTD_HEAD;
    if (!strcmp(m, "POST")) return WTD_POST;
    if (!strcmp(m, "DELETE")) return WTD_DELETE;
    return WTD_OTHER;
}

/* The header deadline of connection c: 0 clears it, else now + header_s. */
static void set_deadline(wtd_http *h, struct MHD_Connection *c, int arm)
{
    if (h->header_s <= 0) return;
    const union MHD_ConnectionInfo *ci = MHD_get_connection_info(c, MHD_CONNECTION_INFO_SOCKET_CONTEXT);
    hconn *hc = ci ? ci->socket_context : NULL;
    if (!hc) return;
    pthread_mutex_lock(&h->mu);
    hc->deadline = arm ? wtd_mono_s() + h->header_s : 0;
    pthread_mutex_unlock(&h->mu);
}

static void on_connection(void *cls, struct MHD_Connection *c, void **socket_context,
                          enum MHD_ConnectionNotificationCode code)
{
    wtd_http *h = cls;
    if (code == MHD_CONNECTION_NOTIFY_STARTED) {
        const union MHD_ConnectionInfo *ci = MHD_get_connection_info(c, MHD_CONNECTION_INFO_CONNECTION_FD);
        hconn *hc = ci ? calloc(1, sizeof *hc) : NULL;
        *socket_context = hc;
        if (!hc) return; /* no deadline for it; the idle timeout still holds */
        hc->fd = ci->connect_fd;
        pthread_mutex_lock(&h->mu);
        hc->deadline = wtd_mono_s() + h->header_s;
        hc->next = h->conns;
        if (h->conns) h->conns->prev = hc;
        h->conns = hc;
        pthread_mutex_unlock(&h->mu);
    } else if (code == MHD_CONNECTION_NOTIFY_CLOSED) {
        hconn *hc = *socket_context;
        if (!hc) return;
        pthread_mutex_lock(&h->mu);
        if (hc->prev) hc->prev->next = hc->next;
        else h->conns = hc->next;
        if (hc->next) hc->next->prev = hc->prev;
        pthread_mutex_unlock(&h->mu);
        free(hc);
        *socket_context = NULL;
    }
}

/* Every 0.25 s: shuts down the connections past their header deadline. */
static void *watchdog_main(void *arg)
{
    wtd_http *h = arg;
    wtd_thread_name("wtd-http-watch");
    pthread_mutex_lock(&h->mu);
    while (!h->stopping) {
        double now = wtd_mono_s();
        for (hconn *hc = h->conns; hc; hc = hc->next) {
            if (hc->cut || hc->deadline <= 0 || now < hc->deadline) continue;
            hc->cut = 1;
            shutdown(hc->fd, SHUT_RDWR);
            atomic_fetch_add(&h->header_cut, 1);
        }
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        ts.tv_nsec += 250 * 1000000L;
        if (ts.tv_nsec >= 1000000000L) ts.tv_sec++, ts.tv_nsec -= 1000000000L;
        pthread_cond_timedwait(&h->wake, &h->mu, &ts);
    }
    pthread_mutex_unlock(&h->mu);
    return NULL;
}

static enum MHD_Result on_request(void *cls, struct MHD_Connection *c, const char *url, const char *method,
                                  const char *version, const char *upload, size_t *upload_size, void **con_cls)
{
    wtd_http *h = cls;
    wtd_app *app = h->app;
    conn_ctx *x = *con_cls;
    if (!x) { /* headers are in */
        set_deadline(h, c, 0);
        x = calloc(1, sizeof *x);
        if (!x) return MHD_NO;
        *con_cls = x;
        atomic_fetch_add(&h->inflight, 1);
        x->h = h;
        x->c = c;
        x->req.method = method_of(method);
        x->req.path = url;
        x->req.conn = c;
        x->req.header = lookup_header;
        x->req.query = lookup_query;
        const char *cl = lookup_header(c, MHD_HTTP_HEADER_CONTENT_LENGTH);
        const char *te = lookup_header(c, MHD_HTTP_HEADER_TRANSFER_ENCODING);
        long long declared = cl ? strtoll(cl, NULL, 10) : -1;
        int has_body = declared > 0 || (te && strcasecmp(te, "identity") != 0);
        if (wtd_route_begin(app, &x->req, declared, &x->resp) == WTD_DONE) {
            if (has_body) { /* refuse without reading the body */
                x->resp.close = 1;
                return send_resp(x, &x->resp);
            }
            x->state = ST_EARLY; /* answer on the next call: keeps the connection alive */
        } else {
            x->state = ST_BODY;
        }
        return MHD_YES;
    }
    if (*upload_size) {
        size_t n = *upload_size;
        *upload_size = 0;
        if (x->state == ST_TOO_BIG) {
            x->discarded += n;
            return x->discarded > 8 * app->body_max ? MHD_NO : MHD_YES;
        }
        if (x->state != ST_BODY) return MHD_YES;
        if (x->body.len + n > app->body_max) {
            wtd_resp_error(&x->resp, 413, "payload-too-large", NULL, "the body is over the limit of %zu bytes",
                           app->body_max);
            x->resp.close = 1;
            x->state = ST_TOO_BIG;
            x->discarded = x->body.len + n;
            wtd_buf_free(&x->body);
            return MHD_YES;
        }
        if (wtd_buf_add(&x->body, upload, n) != 0) return MHD_NO;
        return MHD_YES;
    }
    switch (x->state) {
    case ST_EARLY:
    case ST_TOO_BIG:
        return send_resp(x, &x->resp);
    case ST_BODY:
        x->req.body = x->body.data;
        x->req.body_len = x->body.len;
        if (wtd_route_finish(app, &x->req, &x->resp) == WTD_DONE) return send_resp(x, &x->resp);
        x->state = ST_SUSPENDED;
        x->req.w.op.done = on_written;
        x->req.w.op.user = x;
        MHD_suspend_connection(c);
        wtd_store_post(app->store, &x->req.w.op);
        return MHD_YES;
    case ST_WRITTEN:
        wtd_route_written(app, &x->req, &x->resp);
        return send_resp(x, &x->resp);
    default:
        return MHD_YES;
    }
}

static void on_completed(void *cls, struct MHD_Connection *c, void **con_cls, enum MHD_RequestTerminationCode toe)
{
    wtd_http *h = cls;
    conn_ctx *x = *con_cls;
    set_deadline(h, c, 1); /* the next request's headers */
    if (!x) return;
    wtd_route_end(h->app, &x->req);
    if (x->resp.stream) x->resp.stream->release(x->resp.stream);
    free(x->resp.body);
    wtd_buf_free(&x->body);
    free(x);
    *con_cls = NULL;
    atomic_fetch_sub(&h->inflight, 1);
}

static void on_log(void *cls, const char *fmt, va_list ap)
{
    fputs("wtd: http: ", stderr);
    vfprintf(stderr, fmt, ap);
}

/* Resolves "HOST:PORT" into *ss. 0, or -1 with a message. */
static wtd_rc parse_listen(const char *spec, struct sockaddr_storage *ss, socklen_t *sl, wtd_err *e)
{
    char host[256];
    const char *port;
    if (spec[0] == '[') {
        const char *end = strchr(spec, ']');
        if (!end || end[1] != ':' || (size_t)(end - spec - 1) >= sizeof host) goto bad;
        memcpy(host, spec + 1, (size_t)(end - spec - 1));
        host[end - spec - 1] = '\0';
        port = end + 2;
    } else {
        const char *colon = strrchr(spec, ':');
        if (!colon || (size_t)(colon - spec) >= sizeof host) goto bad;
        memcpy(host, spec, (size_t)(colon - spec));
        host[colon - spec] = '\0';
        port = colon + 1;
    }
    if (!*port) goto bad;
    struct addrinfo hints = {0}, *ai = NULL;
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    hints.ai_flags = AI_NUMERICSERV | AI_PASSIVE;
    int rc = getaddrinfo(host[0] ? host : NULL, port, &hints, &ai);
    if (rc != 0 || !ai) return wtd_fail(e, WTD_EINVAL, "--listen %s: %s", spec, gai_strerror(rc));
    memcpy(ss, ai->ai_addr, ai->ai_addrlen);
    *sl = ai->ai_addrlen;
    freeaddrinfo(ai);
    return WTD_OK;
bad:
    return wtd_fail(e, WTD_EINVAL, "--listen %s: expected HOST:PORT", spec);
}

wtd_rc wtd_http_start(wtd_app *app, const wtd_http_config *cfg, wtd_http **out, wtd_err *e)
{
    *out = NULL;
    struct sockaddr_storage ss;
    socklen_t sl;
    wtd_rc rc = parse_listen(cfg->listen, &ss, &sl, e);
    if (rc != WTD_OK) return rc;
    wtd_http *h = calloc(1, sizeof *h);
    if (!h) return wtd_fail(e, WTD_ENOMEM, "out of memory");
    h->app = app;
    h->header_s = cfg->header_timeout_s;
    pthread_mutex_init(&h->mu, NULL);
    pthread_cond_init(&h->wake, NULL);
    unsigned flags = MHD_USE_INTERNAL_POLLING_THREAD | MHD_USE_EPOLL | MHD_USE_ITC | MHD_ALLOW_SUSPEND_RESUME |
                     MHD_USE_ERROR_LOG;
    if (ss.ss_family == AF_INET6) flags |= MHD_USE_IPv6;
    uint16_t port = ss.ss_family == AF_INET6 ? ntohs(((struct sockaddr_in6 *)&ss)->sin6_port)
                                             : ntohs(((struct sockaddr_in *)&ss)->sin_port);
    h->d = MHD_start_daemon(flags, port, NULL, NULL, on_request, h,
                            MHD_OPTION_EXTERNAL_LOGGER, on_log, NULL,
                            MHD_OPTION_SOCK_ADDR, (struct sockaddr *)&ss,
                            MHD_OPTION_THREAD_POOL_SIZE, (unsigned)(cfg->threads > 1 ? cfg->threads : 1),
                            MHD_OPTION_CONNECTION_TIMEOUT, cfg->conn_timeout_s,
                            MHD_OPTION_CONNECTION_LIMIT, cfg->conn_limit,
                            MHD_OPTION_PER_IP_CONNECTION_LIMIT, cfg->per_ip_limit,
                            MHD_OPTION_LISTEN_BACKLOG_SIZE, 1024u,
                            MHD_OPTION_NOTIFY_COMPLETED, on_completed, h,
                            MHD_OPTION_NOTIFY_CONNECTION, on_connection, h,
                            MHD_OPTION_END);
    if (h->d && h->header_s > 0) {
        if (pthread_create(&h->watchdog, NULL, watchdog_main, h) == 0) h->watchdog_started = 1;
        else fprintf(stderr, "wtd: http: cannot start the header-deadline watchdog; only --conn-timeout holds\n");
    }
    if (!h->d) {
        pthread_mutex_destroy(&h->mu);
        pthread_cond_destroy(&h->wake);
        free(h);
        return wtd_fail(e, WTD_ERROR, "cannot listen on %s (address in use, or not allowed)", cfg->listen);
    }
    *out = h;
    return WTD_OK;
}

void wtd_http_quiesce(wtd_http *h)
{
    if (!h || h->quiesced) return;
    MHD_socket fd = MHD_quiesce_daemon(h->d);
    if (fd != MHD_INVALID_SOCKET) close(fd);
    h->quiesced = 1;
}

int wtd_http_inflight(wtd_http *h) { return atomic_load(&h->inflight); }

int wtd_http_drain(wtd_http *h, double timeout_s)
{
    double end = wtd_mono_s() + timeout_s;
    while (atomic_load(&h->inflight) > 0 && wtd_mono_s() < end) {
        struct timespec ts = {0, 5 * 1000000L};
        nanosleep(&ts, NULL);
    }
    return atomic_load(&h->inflight);
}

long wtd_http_header_cut(wtd_http *h) { return h ? atomic_load(&h->header_cut) : 0; }

void wtd_http_stop(wtd_http *h)
{
    if (!h) return;
    if (h->watchdog_started) {
        pthread_mutex_lock(&h->mu);
        h->stopping = 1;
        pthread_cond_broadcast(&h->wake);
        pthread_mutex_unlock(&h->mu);
        pthread_join(h->watchdog, NULL);
    }
    MHD_stop_daemon(h->d);
    pthread_mutex_destroy(&h->mu);
    pthread_cond_destroy(&h->wake);
    free(h);
}
