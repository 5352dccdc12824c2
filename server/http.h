/* http.h - the HTTP front of wtd on libmicrohttpd 0.9.75 (see http.c for the traps it avoids). */
#ifndef WTD_HTTP_H
#define WTD_HTTP_H

#include <stddef.h>

#include "routes.h"

typedef struct wtd_http wtd_http;

typedef struct wtd_http_config {
    const char *listen;          /* "HOST:PORT"; HOST an address or a name, [v6] in brackets */
    int threads;                 /* connection-handling threads (thread pool) */
    unsigned conn_timeout_s;     /* idle connection timeout */
    unsigned header_timeout_s;   /* a request's headers must be complete this long after the
                                  * connection opened or its previous request ended (0: none) */
    unsigned conn_limit;         /* simultaneous connections */
    unsigned per_ip_limit;       /* simultaneous connections from one address */
} wtd_http_config;

/* Starts listening. WTD_OK, or the failure with its cause in e. */
wtd_rc wtd_http_start(wtd_app *app, const wtd_http_config *cfg, wtd_http **out, wtd_err *e);
/* Stops accepting connections (the listening socket is closed); open ones go on. */
void wtd_http_quiesce(wtd_http *h);
/* Requests received and not yet answered and completed. */
int wtd_http_inflight(wtd_http *h);
/* Waits until no request is in flight or timeout_s passed; returns the number left. */
int wtd_http_drain(wtd_http *h, double timeout_s);
/* Connections closed because their request's headers were not in by the header deadline. */
long wtd_http_header_cut(wtd_http *h);
/* Closes every connection and frees h. NULL is fine. */
void wtd_http_stop(wtd_http *h);

#endif
