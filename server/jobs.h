/* jobs.h - the worker pool of wtd: a bounded in-memory queue of accepted job ids in front of
 * N worker threads, each solving one job at a time through the engine, with progress, cancel,
 * a per-job time limit and a draining stop.
 *
 * The store is the truth and the queue only an index of it: at start the queue is filled
 * with the oldest 'accepted' jobs in the store (including those a crash left 'running', which
 * the store has put back), and a job enters the queue only after its row is committed. The
 * accepted queue lives in the store: the in-memory queue holds at most queue_max jobs, the
 * others wait in the store and are read in id order as the queue empties (a shared store's
 * node claims them instead). Submissions are refused (429) only once the store holds
 * backlog_max accepted jobs.
 */
#ifndef WTD_JOBS_H
#define WTD_JOBS_H

#include <stdint.h>

#include "engine.h"
#include "metrics.h"
#include "store.h"

typedef struct wtd_jobs wtd_jobs;

typedef struct wtd_jobs_config {
    int workers;          /* threads (>= 1) */
    int nice;             /* the worker threads' niceness (0-19) above the rest of the process:
                           * the HTTP and writer threads win the cores when solvers compete */
    int queue_max;        /* accepted jobs held in memory (the rest wait in the store) */
    long backlog_max;     /* accepted jobs in the store before submissions get 429 (0: 10^6) */
    double job_timeout_s; /* a run longer than this is cancelled and fails with "timeout" */
    const char *host;     /* recorded in provenance */
    double running_delay_s; /* a job is recorded 'running' in the store once it has run this
                             * long (0: as it starts); shorter runs go from 'accepted' straight
                             * to their final status in one write */
    int cases_max;        /* parsed cases held with queued jobs (0: a default of 64) */
    double heartbeat_s;   /* a shared store: lease renewal interval (0: a default of 10 s) */
    /* Optional: sees every job's result text (NULL for a run that failed) as its worker is
     * about to store it, and returns the text to store instead (studies.c keeps a study
     * member's responses only); it owns the text given and frees it when it replaces it. */
    char *(*finish_hook)(void *user, int64_t job_id, char *result);
    void *hook_user;
} wtd_jobs_config;

/* Starts the pool, records this start of the server (the static part of provenance) in the
 * store and enqueues the store's accepted jobs. WTD_OK, or the failure with its cause in e. */
wtd_rc wtd_jobs_start(const wtd_jobs_config *cfg, wtd_store *store, const wtd_engine *eng, wtd_metrics *metrics,
                      wtd_jobs **out, wtd_err *e);

/* Takes one place for a submission about to be written: 1 taken, 0 the store's backlog is full.
 * Every place taken is given back by wtd_jobs_enqueue() or wtd_jobs_release(). */
int wtd_jobs_reserve(wtd_jobs *q);
void wtd_jobs_release(wtd_jobs *q);
/* Hands a committed accepted job to the workers (using a place taken with reserve); the
 * worker reads its case from the store and parses it. */
void wtd_jobs_enqueue(wtd_jobs *q, int64_t id);
/* Takes one of the cases_max places for a parsed case travelling with its queued job, so that
 * the worker does not parse it again: 1 taken, 0 none free. Given back by
 * wtd_jobs_enqueue_case() or wtd_jobs_case_release(). */
int wtd_jobs_case_reserve(wtd_jobs *q);
void wtd_jobs_case_release(wtd_jobs *q);
/* wtd_jobs_enqueue() with the job's parsed case c (the pool owns it from here on and frees it
 * with the engine's case_free) and its case and job hashes (copied), using a place taken
 * with wtd_jobs_case_reserve(). */
void wtd_jobs_enqueue_case(wtd_jobs *q, int64_t id, void *c, const char *case_sha256, const char *hash);

/* Accepted jobs found in the store at start. */
long wtd_jobs_loaded(wtd_jobs *q);
/* Accepted jobs waiting (in the store; counted every 0.1 s), jobs running, workers alive. */
int wtd_jobs_queued(wtd_jobs *q);
int wtd_jobs_running(wtd_jobs *q);
int wtd_jobs_alive(wtd_jobs *q);
/* Seconds a client should wait before retrying a submission refused with 429 (>= 1). */
int wtd_jobs_retry_after(wtd_jobs *q);

/* 1 and the live progress (percent), stage (stage may be NULL) and start time (ms since the
 * epoch; started_ms may be NULL) of job id when a worker is running it, else 0. */
int wtd_jobs_live(wtd_jobs *q, int64_t id, int *progress, char *stage, size_t stagesz, int64_t *started_ms);

/* Takes job id out of the queue (returns 1), or raises the cancel flag of the worker running
 * it (returns 2: the solver stops at its next check), or returns 0 when the pool holds it not. */
int wtd_jobs_cancel(wtd_jobs *q, int64_t id);

/* Stops the pool: no job is started any more; running jobs get grace_s seconds to finish,
 * then are cancelled and put back to 'accepted' in the store. Joins every thread; q stays
 * usable for the queries above. Queued jobs stay 'accepted' in the store for the next start.
 * A second call does nothing. NULL is fine. */
void wtd_jobs_stop(wtd_jobs *q, double grace_s);
/* Frees a stopped pool (stopping it first with no grace if needed). NULL is fine. */
void wtd_jobs_free(wtd_jobs *q);

#endif
