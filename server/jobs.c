/* jobs.c - the worker pool: queue of accepted job ids, N solver threads, a supervisor that
 * enforces the per-job time limit and records long runs as 'running', and the draining stop
 * (see jobs.h).
 *
 * A worker takes a job with its parsed case when the submission handed it over (at most
 * cases_max of them wait in memory), else loads the case as submitted from the store and
 * parses it; it solves it and posts one FINISH operation that sets the final status and
 * inserts result and provenance in the same transaction. The worker does not wait for that
 * commit: the next job starts while the writer batches.
 *
 * 'running' is written only for a job that has run running_delay_s: the supervisor posts the
 * START then. A quicker job goes from 'accepted' to its final status in the one FINISH, which
 * then records started_ms and the attempt; GET answers merge the live state of the workers,
 * so a client sees 'running' either way. Should the process die first, the job is 'running'
 * or still 'accepted' in the store, 'accepted' again at the next start, and solved again;
 * the result row is keyed by job id and inserted only by the FINISH that moves a job out of
 * 'accepted' or 'running', so a job never has two results. The START of a job is always
 * queued to the store before its FINISH or REQUEUE (the worker waits for a START being
 * posted), so a late START never overtakes them.
 */
#include "jobs.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jsonout.h"
#include "provenance.h"
#include "util.h"

enum { CANCEL_NONE = 0, CANCEL_DISMISS = 1, CANCEL_TIMEOUT = 2, CANCEL_SHUTDOWN = 3 };

enum { START_NONE = 0, START_POSTING = 1, START_POSTED = 2 };

typedef struct slot {
    int64_t job_id; /* 0: idle (guarded by q->mu, as are the fields down to finishing) */
    volatile int cancel;
    int reason;
    double deadline;
    double started_mono;  /* when the job started (monotonic s) */
    int64_t started_ms;   /* the same, ms since the epoch */
    int start_state;      /* START_*: the 'running' write of the supervisor */
    int finishing;        /* the worker is posting the final write: no START any more */
    atomic_int progress;
    const char *stage;
    int index;
    pthread_t thread;
    struct wtd_jobs *q;
} slot;

/* A parsed case handed over by the submission, with the hashes provenance names. */
typedef struct handoff {
    void *c;
    char case_sha256[65], hash[65];
} handoff;

typedef struct qitem {
    int64_t id;
    handoff *h; /* NULL: the worker loads the case from the store */
} qitem;

struct wtd_jobs {
    wtd_jobs_config cfg;
    wtd_store *store;
    const wtd_engine *eng;
    wtd_metrics *metrics;
    pthread_mutex_t mu;
    pthread_cond_t work, tick, posted;
    qitem *ring;
    size_t cap, head, count;
    int reserved;
    int cases, cases_reserved; /* parsed cases in the ring, places taken for more */
    int stopping, stopped;
    long loaded;
    int alive;
    int running;
    double ewma_s; /* mean run time, for Retry-After */
    slot *slots;
    pthread_t supervisor;
};

/* ---- queue (mu held) ---- */

static int ring_push(wtd_jobs *q, qitem it)
{
    if (q->count == q->cap) {
        size_t cap = q->cap ? 2 * q->cap : 1024;
        qitem *r = malloc(cap * sizeof *r);
        if (!r) return -1;
        for (size_t i = 0; i < q->count; i++) r[i] = q->ring[(q->head + i) % q->cap];
        free(q->ring);
        q->ring = r;
        q->cap = cap;
        q->head = 0;
    }
    q->ring[(q->head + q->count) % q->cap] = it;
    q->count++;
    return 0;
}

static qitem ring_pop(wtd_jobs *q)
{
    qitem it = q->ring[q->head];
    q->head = (q->head + 1) % q->cap;
    q->count--;
    return it;
}

/* Takes job id out of the ring into *out; 1 found, 0 not there. */
static int ring_remove(wtd_jobs *q, int64_t id, qitem *out)
{
    for (size_t i = 0; i < q->count; i++) {
        if (q->ring[(q->head + i) % q->cap].id != id) continue;
        *out = q->ring[(q->head + i) % q->cap];
        for (size_t k = i; k + 1 < q->count; k++)
            q->ring[(q->head + k) % q->cap] = q->ring[(q->head + k + 1) % q->cap];
        q->count--;
        return 1;
    }
    return 0;
}

static void handoff_free(wtd_jobs *q, handoff *h)
{
    if (!h) return;
    q->eng->case_free(h->c);
    free(h);
}

/* ---- asynchronous store operations owned by a heap block ---- */

typedef struct owned_op {
    wtd_op op;
    char *result, *prov, *strs;
} owned_op;

static void owned_done(wtd_op *op)
{
    owned_op *o = (owned_op *)op;
    if (op->rc == WTD_RC_ERROR)
        fprintf(stderr, "wtd: job %lld: store write failed; it stays as it was in the store\n",
                (long long)op->job_id);
    free(o->result);
    free(o->prov);
    free(o->strs);
    free(o);
}

static void post_simple(wtd_jobs *q, enum wtd_op_kind kind, int64_t id)
{
    owned_op *o = calloc(1, sizeof *o);
    if (!o) return; /* the job stays as it is in the store; a restart repairs it */
    o->op.kind = kind;
    o->op.job_id = id;
    o->op.now_ms = wtd_now_ms();
    o->op.done = owned_done;
    wtd_store_post(q->store, &o->op);
}

/* ---- a worker ---- */

static void on_progress(void *user, double percent, const char *stage)
{
    slot *s = user;
    int p = percent < 0 ? 0 : percent > 100 ? 100 : (int)percent;
    atomic_store(&s->progress, p);
    s->stage = stage;
}

/* The worker is about to post the final write of its job: from here on the supervisor posts
 * no START for it, and one it is posting now is queued first. */
static void begin_finish(slot *s)
{
    wtd_jobs *q = s->q;
    pthread_mutex_lock(&q->mu);
    s->finishing = 1;
    while (s->start_state == START_POSTING) pthread_cond_wait(&q->posted, &q->mu);
    pthread_mutex_unlock(&q->mu);
}

static void run_one(slot *s, qitem it)
{
    wtd_jobs *q = s->q;
    const wtd_engine *eng = q->eng;
    int64_t id = it.id;
    if (q->cfg.running_delay_s <= 0) {
        pthread_mutex_lock(&q->mu);
        s->start_state = START_POSTED;
        pthread_mutex_unlock(&q->mu);
        post_simple(q, WTD_OP_START, id);
    }

    int64_t t0 = s->started_ms;
    double m0 = s->started_mono, c0 = wtd_thread_cpu_s();
    wt_progress pg;
    wt_progress_init(&pg);
    pg.report = on_progress;
    pg.user = s;
    pg.cancel = &s->cancel;
    void *c = NULL;
    char case_sha[65], hash[65];
    int attempt = 1;
    wt_status st;
    if (it.h) { /* submitted to this process: never started before */
        c = it.h->c;
        memcpy(case_sha, it.h->case_sha256, sizeof case_sha);
        memcpy(hash, it.h->hash, sizeof hash);
        free(it.h);
        st = WT_OK;
    } else {
        wtd_job job;
        char *text = NULL;
        size_t len = 0;
        if (wtd_store_get_job(q->store, id, &job) != 0 ||
            wtd_store_get_text(q->store, id, WTD_TEXT_CASE, &text, &len) != 0) {
            fprintf(stderr, "wtd: job %lld: cannot read it from the store\n", (long long)id);
            free(text);
            return; /* stays as it is until the next start puts it back */
        }
        attempt = job.attempts + 1;
        memcpy(case_sha, job.case_sha256, sizeof case_sha);
        memcpy(hash, job.hash, sizeof hash);
        st = eng->parse(text, len, &c, &pg.err);
        free(text);
    }
    char *result = NULL, *methods = NULL, *used_text = NULL;
    if (st == WT_OK) {
        if (eng->used) {
            json_t *used = eng->used(c);
            if (used) used_text = wtd_json_dump(used, 0, 17);
            json_decref(used);
        }
        st = eng->run(c, &result, &methods, &pg);
        if (st != WT_OK && pg.err.status == WT_OK) wt_error_set(&pg.err, st, "", "%s", wt_strerror(st));
    }
    eng->case_free(c);
    double wall = wtd_mono_s() - m0, cpu = wtd_thread_cpu_s() - c0;
    int64_t t1 = wtd_now_ms();
    if (q->metrics) wtd_metrics_job(q->metrics, wall);

    pthread_mutex_lock(&q->mu);
    int reason = s->reason;
    q->ewma_s = q->ewma_s > 0 ? 0.9 * q->ewma_s + 0.1 * wall : wall;
    pthread_mutex_unlock(&q->mu);

    begin_finish(s);
    if (st == WT_ECANCELED && reason == CANCEL_SHUTDOWN) {
        free(result);
        free(methods);
        free(used_text);
        post_simple(q, WTD_OP_REQUEUE, id);
        return;
    }
    owned_op *o = calloc(1, sizeof *o);
    if (!o) {
        free(result);
        free(methods);
        free(used_text);
        return;
    }
    const char *final;
    char msg[WT_MSG_MAX];
    if (st == WT_OK) {
        final = "succeeded";
        snprintf(msg, sizeof msg, "solved in %.3f s", wall);
    } else if (st == WT_ECANCELED && reason == CANCEL_DISMISS) {
        final = "dismissed";
        snprintf(msg, sizeof msg, "cancelled by request");
    } else if (st == WT_ECANCELED && reason == CANCEL_TIMEOUT) {
        final = "failed";
        snprintf(msg, sizeof msg, "time limit of %g s exceeded", q->cfg.job_timeout_s);
        pg.err.status = WT_ECANCELED;
        snprintf(pg.err.message, sizeof pg.err.message, "%s", msg);
    } else {
        final = "failed";
        snprintf(msg, sizeof msg, "%s", pg.err.message[0] ? pg.err.message : wt_strerror(st));
    }
    wtd_prov_in pin = {.job_id = id, .attempt = attempt, .status = final, .case_sha256 = case_sha, .hash = hash,
                       .used_json = used_text, .methods_json = methods, .pg = &pg, .started_ms = t0,
                       .finished_ms = t1, .wall_s = wall, .cpu_s = cpu, .worker = s->index};
    o->prov = wtd_provenance_job(&pin);
    free(methods);
    free(used_text);
    o->result = result;
    o->op.kind = WTD_OP_FINISH;
    o->op.job_id = id;
    o->op.now_ms = t1;
    o->op.started_ms = t0;
    o->op.status = final;
    o->op.progress = st == WT_OK ? 100 : atomic_load(&s->progress);
    o->op.message = NULL;
    o->op.result_json = result;
    o->op.provenance_json = o->prov;
    if (st != WT_OK) o->op.error_code = reason == CANCEL_TIMEOUT ? "timeout" : wt_status_code(st);
    /* the message and the error live in the heap block: pg is on this stack */
    size_t ml = strlen(msg) + 1, pl = strlen(pg.err.path) + 1, el = strlen(pg.err.message) + 1;
    o->strs = malloc(ml + pl + el);
    if (o->strs) {
        memcpy(o->strs, msg, ml);
        memcpy(o->strs + ml, pg.err.path, pl);
        memcpy(o->strs + ml + pl, pg.err.message, el);
        o->op.message = o->strs;
        if (st != WT_OK) {
            o->op.error_path = o->strs + ml;
            o->op.error_message = o->strs + ml + pl;
        }
    }
    o->op.done = owned_done;
    if (q->metrics) {
        for (int i = 0; i < 5; i++)
            if (!strcmp(final, wtd_status_names[i])) atomic_fetch_add(&q->metrics->jobs_finished[i], 1);
    }
    wtd_store_post(q->store, &o->op);
}

static void *worker_main(void *arg)
{
    slot *s = arg;
    wtd_jobs *q = s->q;
    char name[16];
    snprintf(name, sizeof name, "wtd-worker-%d", s->index);
    wtd_thread_name(name);
    for (;;) {
        pthread_mutex_lock(&q->mu);
        while (!q->count && !q->stopping) pthread_cond_wait(&q->work, &q->mu);
        if (q->stopping) {
            q->alive--;
            pthread_mutex_unlock(&q->mu);
            return NULL;
        }
        qitem it = ring_pop(q);
        if (it.h) q->cases--;
        s->job_id = it.id;
        s->cancel = 0;
        s->reason = CANCEL_NONE;
        s->stage = "starting";
        s->start_state = START_NONE;
        s->finishing = 0;
        atomic_store(&s->progress, 0);
        s->started_mono = wtd_mono_s();
        s->started_ms = wtd_now_ms();
        s->deadline = q->cfg.job_timeout_s > 0 ? s->started_mono + q->cfg.job_timeout_s : 0;
        q->running++;
        pthread_mutex_unlock(&q->mu);

        run_one(s, it);

        pthread_mutex_lock(&q->mu);
        s->job_id = 0;
        q->running--;
        if (q->stopping) pthread_cond_broadcast(&q->tick); /* wtd_jobs_stop() waits for this */
        pthread_mutex_unlock(&q->mu);
    }
}

/* Every 10 ms until stop: raises the cancel flag of every job past its deadline, and records
 * as 'running' every job that has run running_delay_s (the post happens outside the lock,
 * since it may wait for room in the store's queue; the worker waits for it, see
 * begin_finish). */
static void *supervisor_main(void *arg)
{
    wtd_jobs *q = arg;
    wtd_thread_name("wtd-supervisor");
    pthread_mutex_lock(&q->mu);
    while (q->alive > 0 || !q->stopping) {
        double now = wtd_mono_s();
        for (int i = 0; i < q->cfg.workers; i++) {
            slot *s = &q->slots[i];
            if (s->job_id && s->deadline > 0 && now > s->deadline && s->reason == CANCEL_NONE) {
                s->reason = CANCEL_TIMEOUT;
                s->cancel = 1;
            }
            if (s->job_id && s->start_state == START_NONE && !s->finishing &&
                now - s->started_mono >= q->cfg.running_delay_s) {
                int64_t id = s->job_id, t = s->started_ms;
                s->start_state = START_POSTING;
                pthread_mutex_unlock(&q->mu);
                owned_op *o = calloc(1, sizeof *o);
                if (o) {
                    o->op.kind = WTD_OP_START;
                    o->op.job_id = id;
                    o->op.now_ms = t;
                    o->op.done = owned_done;
                    wtd_store_post(q->store, &o->op);
                }
                pthread_mutex_lock(&q->mu);
                s->start_state = START_POSTED;
                pthread_cond_broadcast(&q->posted);
            }
        }
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        ts.tv_nsec += 10 * 1000000L;
        if (ts.tv_nsec >= 1000000000L) ts.tv_sec++, ts.tv_nsec -= 1000000000L;
        pthread_cond_timedwait(&q->tick, &q->mu, &ts);
        if (q->stopping && q->alive == 0) break;
    }
    pthread_mutex_unlock(&q->mu);
    return NULL;
}

static void load_one(void *user, int64_t id)
{
    wtd_jobs *q = user;
    if (ring_push(q, (qitem){id, NULL}) != 0) fprintf(stderr, "wtd: out of memory queueing job %lld\n", (long long)id);
}

/* Records this start of the server with the static part of provenance; -1 when it failed. */
static int record_start(wtd_jobs *q)
{
    wtd_op op;
    memset(&op, 0, sizeof op);
    op.kind = WTD_OP_SERVER_START;
    op.now_ms = wtd_now_ms();
    char *text = wtd_provenance_static(q->eng, q->cfg.host, op.now_ms);
    if (!text) return -1;
    op.provenance_json = text;
    enum wtd_op_rc rc = wtd_store_exec(q->store, &op);
    free(text);
    return rc == WTD_RC_OK ? 0 : -1;
}

int wtd_jobs_start(const wtd_jobs_config *cfg, wtd_store *store, const wtd_engine *eng,
                   wtd_metrics *metrics, wtd_jobs **out, char *err, size_t errsz)
{
    *out = NULL;
    wtd_jobs *q = calloc(1, sizeof *q);
    if (!q) {
        snprintf(err, errsz, "out of memory");
        return -1;
    }
    q->cfg = *cfg;
    if (q->cfg.workers < 1) q->cfg.workers = 1;
    if (q->cfg.cases_max <= 0) q->cfg.cases_max = 64;
    if (q->cfg.running_delay_s < 0) q->cfg.running_delay_s = 0;
    q->store = store;
    q->eng = eng;
    q->metrics = metrics;
    pthread_mutex_init(&q->mu, NULL);
    pthread_cond_init(&q->work, NULL);
    pthread_cond_init(&q->tick, NULL);
    pthread_cond_init(&q->posted, NULL);
    q->slots = calloc((size_t)q->cfg.workers, sizeof *q->slots);
    if (!q->slots) {
        snprintf(err, errsz, "out of memory");
        free(q);
        return -1;
    }
    if (record_start(q) != 0) {
        snprintf(err, errsz, "cannot record the server start in the store");
        free(q->slots);
        free(q);
        return -1;
    }
    if ((q->loaded = wtd_store_accepted(store, load_one, q)) < 0) {
        snprintf(err, errsz, "cannot list the accepted jobs of the store");
        free(q->slots);
        free(q->ring);
        free(q);
        return -1;
    }
    pthread_mutex_lock(&q->mu);
    for (int i = 0; i < q->cfg.workers; i++) {
        slot *s = &q->slots[i];
        s->q = q;
        s->index = i;
        if (pthread_create(&s->thread, NULL, worker_main, s) != 0) {
            pthread_mutex_unlock(&q->mu);
            snprintf(err, errsz, "cannot start worker %d", i);
            q->cfg.workers = i;
            wtd_jobs_stop(q, 0);
            wtd_jobs_free(q);
            return -1;
        }
        q->alive++;
    }
    pthread_mutex_unlock(&q->mu);
    if (pthread_create(&q->supervisor, NULL, supervisor_main, q) != 0) {
        snprintf(err, errsz, "cannot start the supervisor");
        q->supervisor = 0;
        wtd_jobs_stop(q, 0);
        wtd_jobs_free(q);
        return -1;
    }
    *out = q;
    return 0;
}

int wtd_jobs_reserve(wtd_jobs *q)
{
    pthread_mutex_lock(&q->mu);
    /* also while stopping: a submission that was in flight at the signal is still stored
     * (and solved at the next start) */
    int ok = (int)q->count + q->reserved < q->cfg.queue_max;
    if (ok) q->reserved++;
    pthread_mutex_unlock(&q->mu);
    return ok;
}

void wtd_jobs_release(wtd_jobs *q)
{
    pthread_mutex_lock(&q->mu);
    if (q->reserved > 0) q->reserved--;
    pthread_mutex_unlock(&q->mu);
}

void wtd_jobs_enqueue(wtd_jobs *q, int64_t id)
{
    pthread_mutex_lock(&q->mu);
    if (q->reserved > 0) q->reserved--;
    if (ring_push(q, (qitem){id, NULL}) != 0) fprintf(stderr, "wtd: out of memory queueing job %lld\n", (long long)id);
    pthread_cond_signal(&q->work);
    pthread_mutex_unlock(&q->mu);
}

int wtd_jobs_case_reserve(wtd_jobs *q)
{
    pthread_mutex_lock(&q->mu);
    int ok = q->cases + q->cases_reserved < q->cfg.cases_max && !q->stopping;
    if (ok) q->cases_reserved++;
    pthread_mutex_unlock(&q->mu);
    return ok;
}

void wtd_jobs_case_release(wtd_jobs *q)
{
    pthread_mutex_lock(&q->mu);
    if (q->cases_reserved > 0) q->cases_reserved--;
    pthread_mutex_unlock(&q->mu);
}

void wtd_jobs_enqueue_case(wtd_jobs *q, int64_t id, void *c, const char *case_sha256, const char *hash)
{
    handoff *h = c ? malloc(sizeof *h) : NULL;
    if (h) {
        h->c = c;
        snprintf(h->case_sha256, sizeof h->case_sha256, "%s", case_sha256);
        snprintf(h->hash, sizeof h->hash, "%s", hash);
    } else {
        q->eng->case_free(c); /* the worker parses it again */
    }
    pthread_mutex_lock(&q->mu);
    if (q->reserved > 0) q->reserved--;
    if (q->cases_reserved > 0) q->cases_reserved--;
    if (ring_push(q, (qitem){id, h}) != 0) {
        fprintf(stderr, "wtd: out of memory queueing job %lld\n", (long long)id);
        handoff_free(q, h);
    } else if (h) {
        q->cases++;
    }
    pthread_cond_signal(&q->work);
    pthread_mutex_unlock(&q->mu);
}

int wtd_jobs_queued(wtd_jobs *q)
{
    pthread_mutex_lock(&q->mu);
    int n = (int)q->count;
    pthread_mutex_unlock(&q->mu);
    return n;
}

long wtd_jobs_loaded(wtd_jobs *q) { return q->loaded; }

int wtd_jobs_running(wtd_jobs *q)
{
    pthread_mutex_lock(&q->mu);
    int n = q->running;
    pthread_mutex_unlock(&q->mu);
    return n;
}

int wtd_jobs_alive(wtd_jobs *q)
{
    pthread_mutex_lock(&q->mu);
    int n = q->alive;
    pthread_mutex_unlock(&q->mu);
    return n;
}

int wtd_jobs_retry_after(wtd_jobs *q)
{
    pthread_mutex_lock(&q->mu);
    double t = q->ewma_s * (double)q->count / q->cfg.workers;
    pthread_mutex_unlock(&q->mu);
    int s = (int)(t + 0.999);
    return s < 1 ? 1 : s > 3600 ? 3600 : s;
}

int wtd_jobs_live(wtd_jobs *q, int64_t id, int *progress, char *stage, size_t stagesz, int64_t *started_ms)
{
    int found = 0;
    pthread_mutex_lock(&q->mu);
    for (int i = 0; i < q->cfg.workers; i++) {
        slot *s = &q->slots[i];
        if (s->job_id != id) continue;
        *progress = atomic_load(&s->progress);
        if (stage) snprintf(stage, stagesz, "%s", s->stage ? s->stage : "");
        if (started_ms) *started_ms = s->started_ms;
        found = 1;
        break;
    }
    pthread_mutex_unlock(&q->mu);
    return found;
}

int wtd_jobs_cancel(wtd_jobs *q, int64_t id)
{
    int r = 0;
    qitem it = {0, NULL};
    pthread_mutex_lock(&q->mu);
    if (ring_remove(q, id, &it)) {
        r = 1;
        if (it.h) {
            q->cases--;
            handoff_free(q, it.h);
        }
    } else {
        for (int i = 0; i < q->cfg.workers; i++) {
            slot *s = &q->slots[i];
            if (s->job_id != id) continue;
            if (s->reason == CANCEL_NONE) s->reason = CANCEL_DISMISS;
            s->cancel = 1;
            r = 2;
        }
    }
    pthread_mutex_unlock(&q->mu);
    return r;
}

void wtd_jobs_stop(wtd_jobs *q, double grace_s)
{
    if (!q) return;
    pthread_mutex_lock(&q->mu);
    if (q->stopped) {
        pthread_mutex_unlock(&q->mu);
        return;
    }
    q->stopped = 1;
    q->stopping = 1;
    pthread_cond_broadcast(&q->work);
    double end = wtd_mono_s() + grace_s;
    while (q->running > 0 && wtd_mono_s() < end) {
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        ts.tv_nsec += 10 * 1000000L;
        if (ts.tv_nsec >= 1000000000L) ts.tv_sec++, ts.tv_nsec -= 1000000000L;
        pthread_cond_timedwait(&q->tick, &q->mu, &ts);
    }
    for (int i = 0; i < q->cfg.workers; i++) {
        slot *s = &q->slots[i];
        if (s->job_id) {
            s->reason = CANCEL_SHUTDOWN;
            s->cancel = 1;
        }
    }
    pthread_cond_broadcast(&q->tick);
    pthread_mutex_unlock(&q->mu);
    for (int i = 0; i < q->cfg.workers; i++) pthread_join(q->slots[i].thread, NULL);
    if (q->supervisor) {
        pthread_mutex_lock(&q->mu);
        pthread_cond_broadcast(&q->tick);
        pthread_mutex_unlock(&q->mu);
        pthread_join(q->supervisor, NULL);
        q->supervisor = 0;
    }
}

void wtd_jobs_free(wtd_jobs *q)
{
    if (!q) return;
    wtd_jobs_stop(q, 0);
    while (q->count) handoff_free(q, ring_pop(q).h);
    pthread_mutex_destroy(&q->mu);
    pthread_cond_destroy(&q->work);
    pthread_cond_destroy(&q->tick);
    pthread_cond_destroy(&q->posted);
    free(q->slots);
    free(q->ring);
    free(q);
}
