/* main.c - bin/wtd: the woundtract HTTP/JSON daemon. Reads its settings, opens the job store
 * (applying migrations, requeueing jobs a crash left running), starts the worker pool and
 * the HTTP front, then waits for SIGTERM or SIGINT and shuts down in order: stop accepting,
 * refuse new submissions, let running jobs finish within the grace period (the rest go back
 * to 'accepted'), answer the requests in flight, close the store. */
#include <malloc.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "config.h"
#include "engine.h"
#include "http.h"
#include "jobs.h"
#include "metrics.h"
#include "routes.h"
#include "store.h"
#include "studies.h"
#include <wt/wt.h>

int main(int argc, char **argv)
{
    wtd_config cfg;
    wtd_err err;
    wtd_config_default(&cfg);
    wtd_rc rc = wtd_config_load(&cfg, argc, argv, &err);
    if (rc == WTD_DONE) return 0;
    if (rc != WTD_OK) {
        fprintf(stderr, "wtd: %s\n", err.msg);
        wtd_config_usage();
        return 2;
    }
    if (cfg.print_routes) {
        wtd_routes_print();
        return 0;
    }
    wt_init();
    /* glibc returns the top of a thread's heap to the kernel (madvise) whenever more than
     * M_TRIM_THRESHOLD (128 KiB by default) is free there; the store's writer and the HTTP
     * threads free that much after almost every group commit, and the trim-then-fault cycle
     * took a third of the writer's time. 8 MiB per arena keeps the memory bound. */
    mallopt(M_TRIM_THRESHOLD, 8 << 20);

    /* every thread created from here on inherits this mask; main takes the signals */
    sigset_t sigs;
    sigemptyset(&sigs);
    sigaddset(&sigs, SIGTERM);
    sigaddset(&sigs, SIGINT);
    pthread_sigmask(SIG_BLOCK, &sigs, NULL);
    signal(SIGPIPE, SIG_IGN);

    static wtd_metrics metrics; /* zero-initialised counters */
    wtd_store_config sc;
    wtd_store_config_default(&sc);
    sc.path = cfg.db;
    sc.sync_full = cfg.sync_full;
    sc.readers = cfg.http_threads + cfg.workers + 2;
    sc.batch_max = cfg.batch_max;
    sc.node = cfg.node;
    sc.lease_s = cfg.lease_s;
    sc.heartbeat_s = cfg.heartbeat_s;
    sc.sweep_s = cfg.sweep_s;
    long requeued = 0;
    wtd_store *store = NULL;
    if (wtd_store_open(&sc, &store, &requeued, &err) != WTD_OK) {
        fprintf(stderr, "wtd: store %s: %s\n", cfg.db, err.msg);
        return 1;
    }
    char host[256] = "";
    gethostname(host, sizeof host - 1);
    const wtd_engine *eng = wtd_engine_wt();
    wtd_studies *studies = NULL;
    if (wtd_studies_create(store, eng, &studies, &err) != WTD_OK) {
        fprintf(stderr, "wtd: studies: %s\n", err.msg);
        wtd_store_close(store);
        return 1;
    }
    wtd_jobs_config jc = {.workers = cfg.workers, .nice = cfg.worker_nice, .queue_max = cfg.queue_max,
                          .backlog_max = cfg.backlog_max,
                          .job_timeout_s = cfg.job_timeout_s, .host = host,
                          .running_delay_s = cfg.running_delay_s, .heartbeat_s = cfg.heartbeat_s,
                          .finish_hook = wtd_studies_finish_hook, .hook_user = studies};
    wtd_jobs *jobs = NULL;
    if (wtd_jobs_start(&jc, store, eng, &metrics, &jobs, &err) != WTD_OK ||
        wtd_studies_start(studies, jobs, cfg.queue_max, cfg.heartbeat_s, &err) != WTD_OK) {
        fprintf(stderr, "wtd: workers: %s\n", err.msg);
        wtd_jobs_stop(jobs, 0);
        wtd_studies_free(studies);
        wtd_jobs_free(jobs);
        wtd_store_close(store);
        return 1;
    }
    wtd_app app;
    wtd_app_init(&app);
    app.store = store;
    app.jobs = jobs;
    app.studies = studies;
    app.eng = eng;
    app.metrics = &metrics;
    app.body_max = cfg.body_max;
    app.token = cfg.token[0] ? cfg.token : NULL;
    app.list_max = cfg.list_max;
    wtd_http_config hc = {.listen = cfg.listen, .threads = cfg.http_threads, .conn_timeout_s = cfg.conn_timeout_s,
                          .header_timeout_s = cfg.header_timeout_s,
                          .conn_limit = cfg.conn_limit, .per_ip_limit = cfg.per_ip_limit};
    wtd_http *http = NULL;
    if (wtd_http_start(&app, &hc, &http, &err) != WTD_OK) {
        fprintf(stderr, "wtd: %s\n", err.msg);
        wtd_studies_stop(studies);
        wtd_jobs_stop(jobs, 0);
        wtd_jobs_free(jobs);
        wtd_studies_free(studies);
        wtd_store_close(store);
        wtd_app_destroy(&app);
        return 1;
    }
    wtd_store_stats st;
    wtd_store_stats_get(store, &st);
    fprintf(stderr, "wtd %s: listening on http://%s, %s store %s (schema %d%s), node %s, %d workers, "
                    "%ld accepted jobs queued (%ld put back from running)%s\n",
            eng->version(), cfg.listen, st.backend, cfg.db, st.version,
            store->ops->shared ? "" : cfg.sync_full ? ", synchronous=FULL" : ", synchronous=NORMAL", cfg.node,
            cfg.workers, wtd_jobs_loaded(jobs), requeued, app.token ? ", bearer token required for writes" : "");

    int sig = 0;
    sigwait(&sigs, &sig);
    fprintf(stderr, "wtd: %s: draining (grace %g s)\n", sig == SIGTERM ? "SIGTERM" : "SIGINT", cfg.grace_s);
    app.draining = 1;
    wtd_http_quiesce(http);
    int left_running = wtd_jobs_running(jobs);
    wtd_studies_stop(studies); /* no member is submitted any more */
    wtd_jobs_stop(jobs, cfg.grace_s);
    int left = wtd_http_drain(http, 5.0);
    wtd_http_stop(http);
    wtd_jobs_free(jobs);
    wtd_studies_free(studies);
    wtd_store_close(store);
    wtd_app_destroy(&app);
    fprintf(stderr, "wtd: stopped (%d jobs were running at the signal, %d requests cut off)\n", left_running, left);
    return 0;
}
