/* config.h - wtd's settings: built-in defaults, then a config file (--config FILE, lines
 * "name = value" with the long option names), then the command line. */
#ifndef WTD_CONFIG_H
#define WTD_CONFIG_H

#include <stddef.h>

#include "rc.h"

typedef struct wtd_config {
    char listen[128];        /* 127.0.0.1:8080 */
    char db[512];            /* --db / --store: var/wt.db, or a postgresql:// URL */
    char node[64];           /* --node: this node's name in a shared store (host name-pid) */
    double lease_s;          /* --lease: 30 s, a claimed job's lease */
    double heartbeat_s;      /* --heartbeat: 10 s, the lease renewal interval */
    double sweep_s;          /* --sweep: 5 s, the expired-lease sweep interval */
    int workers;             /* number of cores */
    int worker_nice;         /* --worker-nice: 10, the workers' niceness above the HTTP and writer threads */
    int http_threads;        /* 2 */
    int queue_max;           /* 10000 accepted jobs a node holds in memory (the rest wait in the store) */
    long backlog_max;        /* 1000000 accepted jobs in the store before submissions get 429 */
    double job_timeout_s;    /* 300 */
    double grace_s;          /* 30: SIGTERM waits this long for running jobs */
    double running_delay_s;  /* 0.1: a job is written 'running' once it has run this long */
    size_t body_max;         /* 1 MiB */
    int sync_full;           /* 1 (synchronous=FULL); "normal" = 0 */
    char token_file[512];    /* "" = no token */
    char token[256];         /* read from token_file */
    unsigned conn_timeout_s; /* 30 */
    unsigned header_timeout_s; /* 10: a request's headers must be in within this long */
    unsigned conn_limit;     /* 1024 */
    unsigned per_ip_limit;   /* 256 */
    int list_max;            /* 1000 */
    int batch_max;           /* 1024 writes per commit */
    int print_routes;        /* --routes */
} wtd_config;

void wtd_config_default(wtd_config *c);
/* Applies a config file, then argv. WTD_OK to run, WTD_DONE when --help or --version was served
 * and the program should exit 0, WTD_EINVAL with the cause in e. */
wtd_rc wtd_config_load(wtd_config *c, int argc, char **argv, wtd_err *e);
void wtd_config_usage(void);

#endif
