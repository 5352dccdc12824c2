/* jobs.c - the worker pool: queue of accepted job ids, N solver threads, a supervisor that
 * enforces the per-job time limit and records long runs as 'running', and the draining stop
 * (see jobs.h). The state moves it writes are those of wtd_transitions[] (jobstate.h).
 *
 * A worker takes a job with its parsed case when the submission handed it over (at most
 * cases_max of them wait in memory), else loads the case as submitted from the store and
 * parses it; it solves it and posts one finish operation that sets the final state and
 * inserts result and provenance in the same transaction. The worker does not wait for that
 * commit: the next job starts while the writer batches. Every write that does not apply is
 * logged with its cause (log_outcome).
 *
 * 'running' is written only for a job that has run running_delay_s: the supervisor posts the
 * claim then. A quicker job goes from 'accepted' to its final state in the one finish, which
 * then records started_ms and the attempt; GET answers merge the live state of the workers,
 * so a client sees 'running' either way. Should the process die first, the job is 'running'
 * or still 'accepted' in the store, 'accepted' again at the next start, and solved again;
 * the result row is keyed by job id and inserted only by the finish that moves a job out of
 * 'accepted' or 'running', so a job never has two results. The claim of a job is always
 * queued to the store before its finish or requeue (the worker waits for a claim being
 * posted), so a late claim never overtakes them.
 *
 * Between threads: the slot fields a worker and the supervisor share are guarded by q->mu;
 * the three the solver thread touches while it runs without the lock (the cancel flag, the
 * progress and the stage name) are C11 atomics.
 */
#include "jobs.h"

#include <limits.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "jsonout.h"
#include "provenance.h"
#include "util.h"

/* Why a worker's cancel flag was raised; LOST: its lease is no longer held (a shared store
 * refused its heartbeat), so another node runs the job and this run writes nothing. */
enum { CANCEL_NONE = 0, CANCEL_DISMISS = 1, CANCEL_TIMEOUT = 2, CANCEL_SHUTDOWN = 3, CANCEL_LOST = 4 };

enum { START_NONE = 0, START_POSTING = 1, START_POSTED = 2 };

typedef struct slot {
    int64_t job_id; /* 0: idle (guarded by q->mu, as are the fields down to finishing) */
    int attempt;          /* the lease's attempt (0: the store has no leases) */
    int reason;           /* CANCEL_*: why the cancel flag was raised */
    double deadline;
    double started_mono;  /* when the job started (monotonic s) */
    int64_t started_ms;   /* the same, ms since the epoch */
    int start_state;      /* START_*: the 'running' write of the supervisor */
    int finishing;        /* the worker is posting the final write: no START any more */
    /* shared with the solver thread without the lock: */
    atomic_int cancel;    /* raised by DELETE, the time limit or the stop; polled by the solver */
    atomic_int progress;  /* percent, written by the solver's progress callback */
    _Atomic(const char *) stage; /* the solver's stage name (a string literal), likewise */
    int index;
    pthread_t thread;
    struct wtd_jobs *q;
} slot;

/* A parsed case handed over by the submission, with the hashes provenance names. */
typedef struct handoff {
    void *c;
    char case_sha256[65], hash[65];
} handoff;

typedef struct retry_item {
    int64_t id;
    double due; /* monotonic s */
} retry_item;

typedef struct qitem {
    int64_t id;
    int attempt; /* the lease's attempt number (0: no lease) */
    handoff *h;  /* NULL: the worker loads the case from the store */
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
    /* a shared store: workers claim their jobs under leases */
    int shared;
    int want_claim;          /* work may be waiting in the store (guarded by mu) */
    double next_heartbeat;   /* monotonic s (supervisor) */
    atomic_int hb_inflight;  /* heartbeats posted and not yet done */
    long backlog;            /* accepted jobs in the store, counted every 0.1 s (mu); a shared
                              * store's count leaves out the jobs this node has claimed */
    long since;              /* submissions enqueued since that count (mu) */
    double next_count;       /* monotonic s (supervisor) */
    /* a local store: the ring holds at most queue_max jobs; the others wait in the store and
     * are read in id order once the ring has room (refill). All guarded by mu. */
    int spill;               /* accepted jobs may wait in the store beyond the ring */
    int64_t cursor;          /* every accepted job up to this id is in the ring or was solved */
    int64_t enq_max;         /* the largest id enqueued */
    double next_refill;      /* monotonic s (supervisor) */
    retry_item *retry;       /* jobs to solve again once due (guarded by mu) */
    size_t nretry, retry_cap;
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

/* ---- asynchronous store writes owned by a heap block ---- */

/* The job id a write names, for the log. */
static int64_t op_job(const wtd_op *op)
{
    switch (op->kind) {
    case WTD_OP_CLAIM: return ((const wtd_claim_op *)op)->job_id;
    case WTD_OP_PROGRESS: return ((const wtd_progress_op *)op)->job_id;
    case WTD_OP_FINISH: return ((const wtd_finish_op *)op)->job_id;
    case WTD_OP_REQUEUE: return ((const wtd_requeue_op *)op)->job_id;
    default: return 0;
    }
}

/* Logs the outcome of a worker's write that did not apply, with its cause: a failed
 * transaction leaves the job as it was in the store (a restart or the lease sweeper puts it
 * back), a refused one lost its lease, a no-op found the job finished or dismissed. */
static void log_outcome(const wtd_op *op)
{
    static const char *const what[WTD_OP_KIND_COUNT] = {
        [WTD_OP_CLAIM] = "running", [WTD_OP_PROGRESS] = "progress", [WTD_OP_FINISH] = "final status",
        [WTD_OP_REQUEUE] = "requeue"};
    const char *w = (unsigned)op->kind < WTD_OP_KIND_COUNT && what[op->kind] ? what[op->kind] : "store";
    long long id = (long long)op_job(op);
    if (op->err.rc == WTD_OK || op->err.rc == WTD_NOOP) return;
    if (op->err.rc == WTD_FENCED)
        fprintf(stderr, "wtd: job %lld: %s write refused: %s\n", id, w, op->err.msg[0] ? op->err.msg : "the lease is gone");
    else if (op->err.rc == WTD_NOTFOUND)
        fprintf(stderr, "wtd: job %lld: %s write found no such job\n", id, w);
    else
        fprintf(stderr, "wtd: job %lld: %s write failed (%s): %s; the job stays as it was in the store\n", id, w,
                wtd_rc_name(op->err.rc), op->err.msg);
}

typedef struct owned_finish {
    wtd_finish_op f;
    char *result, *prov, *strs;
    wtd_jobs *q;
} owned_finish;

/* A job whose final write failed for a cause that passes (a full disk, a lost connection) is
 * solved again a second later (a store that is not shared: on a shared one its lease expires
 * and the sweeper puts it back). */
static void retry_later(wtd_jobs *q, int64_t id)
{
    pthread_mutex_lock(&q->mu);
    if (q->nretry == q->retry_cap) {
        size_t cap = q->retry_cap ? 2 * q->retry_cap : 16;
        retry_item *r = realloc(q->retry, cap * sizeof *r);
        if (r) q->retry = r, q->retry_cap = cap;
    }
    if (q->nretry < q->retry_cap) q->retry[q->nretry++] = (retry_item){id, wtd_mono_s() + 1.0};
    else fprintf(stderr, "wtd: job %lld: out of memory; it is solved again at the next start\n", (long long)id);
    pthread_mutex_unlock(&q->mu);
}

static void owned_done(wtd_op *op)
{
    log_outcome(op);
    if (op->kind == WTD_OP_FINISH) {
        owned_finish *o = (owned_finish *)op;
        wtd_rc rc = op->err.rc;
        if ((rc == WTD_EFULL || rc == WTD_EUNAVAILABLE || rc == WTD_ERROR) && !o->q->shared) {
            fprintf(stderr, "wtd: job %lld: solved again in a second\n", (long long)o->f.job_id);
            retry_later(o->q, o->f.job_id);
        }
        free(o->result);
        free(o->prov);
        free(o->strs);
    }
    free(op);
}

/* Allocates a zeroed write of size bytes owned by the store until done; NULL (logged) when
 * memory ran out: the job then stays as it is in the store until a restart repairs it. */
static wtd_op *owned_op(size_t size, wtd_op_kind kind, int64_t id)
{
    wtd_op *op = malloc(size);
    if (!op) {
        fprintf(stderr, "wtd: job %lld: out of memory for a store write; it stays as it is in the store\n",
                (long long)id);
        return NULL;
    }
    wtd_op_init(op, size, kind);
    op->done = owned_done;
    return op;
}

static void post_claim(wtd_jobs *q, int64_t id, int64_t now_ms)
{
    wtd_claim_op *c = (wtd_claim_op *)owned_op(sizeof *c, WTD_OP_CLAIM, id);
    if (!c) return;
    c->job_id = id;
    c->now_ms = now_ms;
    wtd_store_post(q->store, &c->op);
}

static void post_requeue(wtd_jobs *q, int64_t id, int attempt, const char *why)
{
    wtd_requeue_op *r = (wtd_requeue_op *)owned_op(sizeof *r, WTD_OP_REQUEUE, id);
    if (!r) return;
    r->job_id = id;
    r->attempt = attempt;
    r->now_ms = wtd_now_ms();
    r->message = why; /* a string literal */
    wtd_store_post(q->store, &r->op);
}

/* ---- a worker ---- */

static void on_progress(void *user, double percent, const char *stage)
{
    slot *s = user;
    int p = percent < 0 ? 0 : percent > 100 ? 100 : (int)percent;
    atomic_store(&s->progress, p);
    atomic_store(&s->stage, stage);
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

/* What a worker knows of the job it runs. */
typedef struct job_run {
    int64_t id;
    int attempt;          /* the job's attempt number (1 for a first run) */
    void *c;              /* the parsed case */
    char case_sha[65], hash[65];
    wt_status st;
    char *result, *methods, *used;
    double wall, cpu;
    int64_t t0, t1;
    wt_progress pg;
} job_run;

/* The job's case: handed over with it, or read from the store and parsed. WTD_OK (r->st says
 * whether the case parsed), or a store failure (logged: the job stays as it was). */
static wtd_rc load_case(wtd_jobs *q, qitem it, job_run *r)
{
    if (it.h) { /* submitted to this process: never started before */
        r->c = it.h->c;
        memcpy(r->case_sha, it.h->case_sha256, sizeof r->case_sha);
        memcpy(r->hash, it.h->hash, sizeof r->hash);
        free(it.h);
        r->st = WT_OK;
        return WTD_OK;
    }
    wtd_job job;
    char *text = NULL;
    size_t len = 0;
    wtd_err e;
    wtd_rc rc = wtd_store_get_job(q->store, it.id, &job, &e);
    if (rc == WTD_OK) rc = wtd_store_get_text(q->store, it.id, WTD_TEXT_CASE, &text, &len, &e);
    if (rc != WTD_OK) {
        fprintf(stderr, "wtd: job %lld: cannot read its case from the store (%s): %s\n", (long long)it.id,
                wtd_rc_name(rc), rc == WTD_NOTFOUND ? "no such job" : e.msg);
        free(text);
        return rc;
    }
    r->attempt = it.attempt > 0 ? it.attempt : job.attempts + 1;
    memcpy(r->case_sha, job.case_sha256, sizeof r->case_sha);
    memcpy(r->hash, job.hash, sizeof r->hash);
    r->st = q->eng->parse(text, len, &r->c, &r->pg.err);
    free(text);
    return WTD_OK;
}

/* Solves the parsed case, timing it. */
static void solve(wtd_jobs *q, slot *s, job_run *r)
{
    const wtd_engine *eng = q->eng;
    double m0 = s->started_mono, c0 = wtd_thread_cpu_s();
    if (r->st == WT_OK) {
        if (eng->used) {
            json_t *used = eng->used(r->c);
            if (used) r->used = wtd_json_dump(used, 0, WTD_REAL_SHORTEST);
            json_decref(used);
        }
        r->st = eng->run(r->c, &r->result, &r->methods, &r->pg);
        if (r->st != WT_OK && r->pg.err.status == WT_OK) wt_error_set(&r->pg.err, r->st, "", "%s", wt_strerror(r->st));
    }
    eng->case_free(r->c);
    r->c = NULL;
    r->wall = wtd_mono_s() - m0;
    r->cpu = wtd_thread_cpu_s() - c0;
    r->t1 = wtd_now_ms();
}

/* The final state, message and error code of a run stopped for reason. */
static wtd_state outcome(wtd_jobs *q, job_run *r, int reason, char *msg, size_t msgsz, const char **code)
{
    *code = NULL;
    if (r->st == WT_OK) {
        snprintf(msg, msgsz, "solved in %.3f s", r->wall);
        return WTD_SUCCEEDED;
    }
    if (r->st == WT_ECANCELED && reason == CANCEL_DISMISS) {
        snprintf(msg, msgsz, "cancelled by request");
        return WTD_DISMISSED;
    }
    if (r->st == WT_ECANCELED && reason == CANCEL_TIMEOUT) {
        snprintf(msg, msgsz, "time limit of %g s exceeded", q->cfg.job_timeout_s);
        r->pg.err.status = WT_ECANCELED;
        snprintf(r->pg.err.message, sizeof r->pg.err.message, "%s", msg);
        *code = "timeout";
        return WTD_FAILED;
    }
    snprintf(msg, msgsz, "%s", r->pg.err.message[0] ? r->pg.err.message : wt_strerror(r->st));
    *code = wt_status_code(r->st);
    return WTD_FAILED;
}

/* Posts the one write that sets the final state with result and provenance. */
static void post_finish(wtd_jobs *q, slot *s, job_run *r, int reason)
{
    owned_finish *o = (owned_finish *)owned_op(sizeof *o, WTD_OP_FINISH, r->id);
    if (!o) return;
    o->q = q;
    char msg[WT_MSG_MAX];
    const char *code;
    wtd_state final = outcome(q, r, reason, msg, sizeof msg, &code);
    wtd_prov_in pin = {.job_id = r->id, .attempt = r->attempt, .status = wtd_state_name(final),
                       .case_sha256 = r->case_sha, .hash = r->hash, .used_json = r->used,
                       .methods_json = r->methods, .pg = &r->pg, .started_ms = r->t0, .finished_ms = r->t1,
                       .wall_s = r->wall, .cpu_s = r->cpu, .worker = s->index};
    o->prov = wtd_provenance_job(&pin);
    if (q->cfg.finish_hook) r->result = q->cfg.finish_hook(q->cfg.hook_user, r->id, r->result);
    o->result = r->result;
    r->result = NULL;
    wtd_finish_op *f = &o->f;
    f->job_id = r->id;
    f->attempt = s->attempt;
    f->now_ms = r->t1;
    f->started_ms = r->t0;
    f->status = final;
    f->progress = r->st == WT_OK ? 100 : atomic_load(&s->progress);
    f->result_json = o->result;
    f->provenance_json = o->prov;
    f->error_code = code;
    /* the message and the error live in the heap block: pg is on the worker's stack */
    size_t ml = strlen(msg) + 1, pl = strlen(r->pg.err.path) + 1, el = strlen(r->pg.err.message) + 1;
    o->strs = malloc(ml + pl + el);
    if (o->strs) {
        memcpy(o->strs, msg, ml);
        memcpy(o->strs + ml, r->pg.err.path, pl);
        memcpy(o->strs + ml + pl, r->pg.err.message, el);
        f->message = o->strs;
        if (r->st != WT_OK) {
            f->error_path = o->strs + ml;
            f->error_message = o->strs + ml + pl;
        }
    } else {
        fprintf(stderr, "wtd: job %lld: out of memory for its message; stored without it\n", (long long)r->id);
    }
    if (!o->prov) fprintf(stderr, "wtd: job %lld: out of memory for its provenance; stored without it\n", (long long)r->id);
    if (q->metrics) atomic_fetch_add(&q->metrics->jobs_finished[final], 1);
    wtd_store_post(q->store, &f->op);
}

static void run_one(slot *s, qitem it)
{
    wtd_jobs *q = s->q;
    if (q->cfg.running_delay_s <= 0 && it.attempt == 0) {
        pthread_mutex_lock(&q->mu);
        s->start_state = START_POSTED;
        pthread_mutex_unlock(&q->mu);
        post_claim(q, it.id, s->started_ms);
    }
    job_run r = {.id = it.id, .attempt = it.attempt > 0 ? it.attempt : 1, .t0 = s->started_ms};
    wt_progress_init(&r.pg);
    r.pg.report = on_progress;
    r.pg.user = s;
    r.pg.cancel = &s->cancel;
    if (load_case(q, it, &r) != WTD_OK) return; /* stays as it is until a restart puts it back */
    solve(q, s, &r);
    if (q->metrics) wtd_metrics_job(q->metrics, r.wall);

    pthread_mutex_lock(&q->mu);
    int reason = s->reason;
    q->ewma_s = q->ewma_s > 0 ? 0.9 * q->ewma_s + 0.1 * r.wall : r.wall;
    pthread_mutex_unlock(&q->mu);

    begin_finish(s);
    if (r.st == WT_ECANCELED && reason == CANCEL_SHUTDOWN) post_requeue(q, it.id, s->attempt, "requeued at shutdown");
    else if (r.st == WT_ECANCELED && reason == CANCEL_LOST)
        fprintf(stderr, "wtd: job %lld: stopped, its lease (attempt %d) was lost; another node runs it\n",
                (long long)it.id, s->attempt);
    else post_finish(q, s, &r, reason);
    free(r.result);
    free(r.methods);
    free(r.used);
}

static void *worker_main(void *arg)
{
    slot *s = arg;
    wtd_jobs *q = s->q;
    char name[16];
    snprintf(name, sizeof name, "wtd-worker-%d", s->index);
    wtd_thread_name(name);
    /* Linux: a thread's niceness is its own (setpriority on its thread id) */
    if (q->cfg.nice > 0 && setpriority(PRIO_PROCESS, (id_t)syscall(SYS_gettid), q->cfg.nice) != 0)
        fprintf(stderr, "wtd: worker %d: cannot lower its scheduling priority\n", s->index);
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
        s->attempt = it.attempt;
        atomic_store(&s->cancel, 0);
        s->reason = CANCEL_NONE;
        atomic_store(&s->stage, "starting");
        s->start_state = it.attempt > 0 ? START_POSTED : START_NONE; /* a claim made it 'running' */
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
        q->want_claim = q->shared; /* an idle worker: claim more */
        if (q->stopping) pthread_cond_broadcast(&q->tick); /* wtd_jobs_stop() waits for this */
        pthread_mutex_unlock(&q->mu);
    }
}

/* Every 10 ms until stop: raises the cancel flag of every job past its deadline, and records
 * as 'running' every job that has run running_delay_s (the post happens outside the lock,
 * since it may wait for room in the store's queue; the worker waits for it, see
 * begin_finish). */
/* ---- a shared store: claims, heartbeats, remote cancels ---- */

/* Gives claimed jobs back to 'accepted' at once (no lock held). */
static void hand_back(wtd_jobs *q, const qitem *it, size_t n, const char *why)
{
    for (size_t i = 0; i < n; i++) post_requeue(q, it[i].id, it[i].attempt, why);
}

/* Counts the accepted jobs of the store every 0.1 s (mu held; released meanwhile): what
 * wtd_jobs_queued() answers and the submissions are bounded by (--backlog-max), so that the
 * study expander, Retry-After and 429 see the store's backlog, not just this node's ring. */
static void count_backlog(wtd_jobs *q, double now)
{
    if (now < q->next_count) return;
    q->next_count = now + 0.1;
    long since = q->since;
    pthread_mutex_unlock(&q->mu);
    long n = 0;
    wtd_err e;
    wtd_rc rc = q->store->ops->accepted(q->store, NULL, NULL, &n, &e);
    pthread_mutex_lock(&q->mu);
    if (rc == WTD_OK) {
        q->backlog = n;
        q->since = q->since > since ? q->since - since : 0; /* those counted */
    }
}

typedef struct id_list {
    int64_t *ids;
    int n, cap;
} id_list;

static int collect_id(void *user, const wtd_job *j)
{
    id_list *l = user;
    if (l->n < l->cap) l->ids[l->n++] = j->id;
    return l->n >= l->cap;
}

/* A local store: once the ring is down to half of queue_max and jobs wait in the store beyond
 * it, reads the next accepted ones in id order (mu held; released meanwhile). Ids up to the
 * largest enqueued before the read were committed before it, so the read saw them: the
 * cursor moves past them and the spill ends when nothing more waits. */
static void refill(wtd_jobs *q, double now)
{
    if (q->shared || !q->spill || q->stopping || now < q->next_refill) return;
    if (q->count > (size_t)q->cfg.queue_max / 2) return;
    q->next_refill = now + 0.05;
    int limit = q->cfg.queue_max - (int)q->count;
    if (limit > 4096) limit = 4096;
    if (limit < 1) limit = 1;
    id_list l = {malloc((size_t)limit * sizeof(int64_t)), 0, limit};
    if (!l.ids) return;
    int64_t after = q->cursor, seen = q->enq_max;
    pthread_mutex_unlock(&q->mu);
    wtd_state acc = WTD_ACCEPTED;
    int n = 0;
    wtd_err e;
    wtd_rc rc = q->store->ops->list(q->store, &acc, after, limit, collect_id, &l, &n, &e);
    pthread_mutex_lock(&q->mu);
    if (rc != WTD_OK) {
        fprintf(stderr, "wtd: reading the accepted jobs waiting in the store failed (%s): %s\n", wtd_rc_name(rc), e.msg);
        free(l.ids);
        return;
    }
    for (int i = 0; i < l.n && !q->stopping; i++) {
        if (l.ids[i] <= q->cursor) continue;
        if (ring_push(q, (qitem){l.ids[i], 0, NULL}) != 0) break;
        q->cursor = l.ids[i];
    }
    if (l.n < limit && q->cursor < seen) q->cursor = seen;
    if (l.n < limit && q->enq_max <= q->cursor) q->spill = 0;
    if (l.n) pthread_cond_broadcast(&q->work);
    free(l.ids);
}

/* Claims accepted jobs from the store (mu held; released meanwhile): CLAIM_AHEAD per worker,
 * so that a worker finds its next job at once and one claim serves several jobs. The waiting
 * ones hold leases too, renewed by the heartbeat. */
enum { CLAIM_AHEAD = 8 };
static void feed(wtd_jobs *q)
{
    int idle = CLAIM_AHEAD * q->cfg.workers - q->running - (int)q->count;
    if (!q->shared || q->stopping || idle <= 0 || !q->want_claim) return;
    q->want_claim = 0;
    pthread_mutex_unlock(&q->mu);
    wtd_claimed got[64]; /* CLAIM_AHEAD * workers, 64 at most a claim */
    wtd_claim_op op;
    wtd_op_init(&op.op, sizeof op, WTD_OP_CLAIM);
    op.now_ms = wtd_now_ms();
    op.max = idle < 64 ? idle : 64;
    op.jobs = got;
    wtd_rc rc = wtd_store_exec(q->store, &op.op);
    pthread_mutex_lock(&q->mu);
    if (rc != WTD_OK) {
        fprintf(stderr, "wtd: claiming jobs failed (%s): %s\n", wtd_rc_name(rc), op.op.err.msg);
        return; /* the next wake-up (at most a second away) tries again */
    }
    if (q->stopping) { /* the stop came while the claim was under way */
        qitem back[64];
        for (int i = 0; i < op.n; i++) back[i] = (qitem){got[i].id, got[i].attempt, NULL};
        pthread_mutex_unlock(&q->mu);
        hand_back(q, back, (size_t)op.n, "requeued: its node stopped before it started");
        pthread_mutex_lock(&q->mu);
        return;
    }
    for (int i = 0; i < op.n; i++) {
        if (ring_push(q, (qitem){got[i].id, got[i].attempt, NULL}) != 0)
            fprintf(stderr, "wtd: job %lld: out of memory queueing it; its lease expires and it runs again\n",
                    (long long)got[i].id);
    }
    if (op.n == op.max) q->want_claim = 1; /* there may be more */
    if (op.n) pthread_cond_broadcast(&q->work);
}

typedef struct hb_op {
    wtd_progress_op p;
    wtd_jobs *q;
} hb_op;

/* A heartbeat's outcome (store thread): a refused one means the lease is gone, one that found
 * the job dismissed means a DELETE elsewhere; either stops the worker. */
static void hb_done(wtd_op *op)
{
    hb_op *h = (hb_op *)op;
    wtd_jobs *q = h->q;
    int reason = op->err.rc == WTD_FENCED ? CANCEL_LOST : h->p.cancelled ? CANCEL_DISMISS : CANCEL_NONE;
    if (op->err.rc != WTD_OK && op->err.rc != WTD_NOOP) log_outcome(op);
    if (reason != CANCEL_NONE) {
        pthread_mutex_lock(&q->mu);
        for (int i = 0; i < q->cfg.workers; i++) {
            slot *s = &q->slots[i];
            if (s->job_id != h->p.job_id || s->attempt != h->p.attempt) continue;
            if (s->reason == CANCEL_NONE) s->reason = reason;
            atomic_store(&s->cancel, 1);
        }
        pthread_mutex_unlock(&q->mu);
    }
    free(h);
    atomic_fetch_sub(&q->hb_inflight, 1);
}

/* Renews the lease of every job this node runs, with its progress (mu held; released while
 * posting). */
static void heartbeat(wtd_jobs *q, double now)
{
    if (!q->shared || now < q->next_heartbeat) return;
    q->next_heartbeat = now + q->cfg.heartbeat_s;
    size_t n = 0, cap = (size_t)q->cfg.workers + q->count;
    hb_op **ops = calloc(cap, sizeof *ops);
    for (size_t i = 0; ops && i < cap; i++) {
        /* the running jobs with their progress, then the claimed ones waiting in the ring */
        slot *s = i < (size_t)q->cfg.workers ? &q->slots[i] : NULL;
        const qitem *it = s ? NULL : &q->ring[(q->head + i - (size_t)q->cfg.workers) % q->cap];
        if (s && (!s->job_id || s->attempt <= 0 || s->finishing)) continue;
        if (it && it->attempt <= 0) continue;
        hb_op *h = calloc(1, sizeof *h);
        if (!h) break;
        wtd_op_init(&h->p.op, sizeof h->p, WTD_OP_PROGRESS);
        h->p.op.done = hb_done;
        h->p.job_id = s ? s->job_id : it->id;
        h->p.attempt = s ? s->attempt : it->attempt;
        h->p.now_ms = wtd_now_ms();
        h->p.progress = s ? atomic_load(&s->progress) : 0;
        h->p.message = s ? atomic_load(&s->stage) : "claimed";
        h->q = q;
        ops[n++] = h;
    }
    if (!ops) fprintf(stderr, "wtd: out of memory for the heartbeat; the leases are renewed at the next\n");
    pthread_mutex_unlock(&q->mu);
    for (size_t i = 0; i < n; i++) {
        atomic_fetch_add(&q->hb_inflight, 1);
        wtd_store_post(q->store, &ops[i]->p.op);
    }
    free(ops);
    pthread_mutex_lock(&q->mu);
}

/* Moves the retries that are due into the queue (mu held). */
static void requeue_due(wtd_jobs *q, double now)
{
    size_t k = 0;
    for (size_t i = 0; i < q->nretry; i++) {
        if (q->retry[i].due > now || q->stopping) {
            q->retry[k++] = q->retry[i];
        } else if (ring_push(q, (qitem){q->retry[i].id, 0, NULL}) != 0) {
            q->retry[k++] = q->retry[i];
        } else {
            pthread_cond_signal(&q->work);
        }
    }
    q->nretry = k;
}

static void on_store_wake(void *user)
{
    wtd_jobs *q = user;
    pthread_mutex_lock(&q->mu);
    q->want_claim = 1;
    pthread_cond_broadcast(&q->tick);
    pthread_mutex_unlock(&q->mu);
}

static void on_store_cancel(void *user, int64_t id) { wtd_jobs_cancel(user, id); }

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
                atomic_store(&s->cancel, 1);
            }
            if (s->job_id && s->start_state == START_NONE && !s->finishing &&
                now - s->started_mono >= q->cfg.running_delay_s) {
                int64_t id = s->job_id, t = s->started_ms;
                s->start_state = START_POSTING;
                pthread_mutex_unlock(&q->mu);
                post_claim(q, id, t);
                pthread_mutex_lock(&q->mu);
                s->start_state = START_POSTED;
                pthread_cond_broadcast(&q->posted);
            }
        }
        count_backlog(q, now);
        refill(q, now);
        feed(q);
        heartbeat(q, now);
        requeue_due(q, now);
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

/* The store's accepted jobs at start, id order: the first queue_max into the ring. */
static void load_one(void *user, int64_t id)
{
    wtd_jobs *q = user;
    if (id > q->enq_max) q->enq_max = id;
    if (q->spill || (int)q->count >= q->cfg.queue_max || ring_push(q, (qitem){id, 0, NULL}) != 0) q->spill = 1;
    else q->cursor = id;
}

/* Records this start of the server with the static part of provenance. */
static wtd_rc record_start(wtd_jobs *q, wtd_err *e)
{
    wtd_start_op op;
    wtd_op_init(&op.op, sizeof op, WTD_OP_SERVER_START);
    op.now_ms = wtd_now_ms();
    char *text = wtd_provenance_static(q->eng, q->cfg.host, op.now_ms);
    if (!text) return wtd_fail(e, WTD_ENOMEM, "out of memory building the provenance of this start");
    op.provenance_json = text;
    wtd_rc rc = wtd_store_exec(q->store, &op.op);
    free(text);
    if (rc != WTD_OK) return wtd_fail(e, rc, "cannot record the server start in the store: %s", op.op.err.msg);
    return WTD_OK;
}

static wtd_rc start_threads(wtd_jobs *q, wtd_err *e)
{
    pthread_mutex_lock(&q->mu);
    for (int i = 0; i < q->cfg.workers; i++) {
        slot *s = &q->slots[i];
        s->q = q;
        s->index = i;
        if (pthread_create(&s->thread, NULL, worker_main, s) != 0) {
            pthread_mutex_unlock(&q->mu);
            q->cfg.workers = i;
            return wtd_fail(e, WTD_ERROR, "cannot start worker %d", i);
        }
        q->alive++;
    }
    pthread_mutex_unlock(&q->mu);
    if (pthread_create(&q->supervisor, NULL, supervisor_main, q) != 0) {
        q->supervisor = 0;
        return wtd_fail(e, WTD_ERROR, "cannot start the supervisor");
    }
    return WTD_OK;
}

wtd_rc wtd_jobs_start(const wtd_jobs_config *cfg, wtd_store *store, const wtd_engine *eng, wtd_metrics *metrics,
                      wtd_jobs **out, wtd_err *e)
{
    *out = NULL;
    wtd_jobs *q = calloc(1, sizeof *q);
    if (!q || !(q->slots = calloc(cfg->workers > 1 ? (size_t)cfg->workers : 1, sizeof *q->slots))) {
        free(q);
        return wtd_fail(e, WTD_ENOMEM, "out of memory");
    }
    q->cfg = *cfg;
    if (q->cfg.workers < 1) q->cfg.workers = 1;
    if (q->cfg.cases_max <= 0) q->cfg.cases_max = 64;
    if (q->cfg.queue_max < 1) q->cfg.queue_max = 1;
    if (q->cfg.backlog_max <= 0) q->cfg.backlog_max = 1000000;
    if (q->cfg.running_delay_s < 0) q->cfg.running_delay_s = 0;
    q->store = store;
    q->eng = eng;
    q->metrics = metrics;
    q->shared = store->ops->shared;
    q->want_claim = q->shared;
    if (q->cfg.heartbeat_s <= 0) q->cfg.heartbeat_s = 10;
    pthread_mutex_init(&q->mu, NULL);
    pthread_cond_init(&q->work, NULL);
    pthread_cond_init(&q->tick, NULL);
    pthread_cond_init(&q->posted, NULL);
    wtd_err le;
    wtd_rc rc = record_start(q, e);
    if (rc == WTD_OK && (rc = store->ops->accepted(store, load_one, q, &q->loaded, &le)) != WTD_OK)
        wtd_fail(e, rc, "cannot list the accepted jobs of the store: %s", le.msg);
    q->backlog = q->loaded;
    if (rc != WTD_OK) q->cfg.workers = 0; /* no thread to join */
    if (rc == WTD_OK) rc = start_threads(q, e);
    if (rc == WTD_OK && q->shared && store->ops->set_listener) {
        wtd_store_listener l = {on_store_wake, on_store_cancel, q};
        store->ops->set_listener(store, &l);
    }
    if (rc != WTD_OK) {
        wtd_jobs_free(q);
        return rc;
    }
    *out = q;
    return WTD_OK;
}

int wtd_jobs_reserve(wtd_jobs *q)
{
    pthread_mutex_lock(&q->mu);
    /* also while stopping: a submission that was in flight at the signal is still stored
     * (and solved at the next start). The bound is the store's backlog, not the ring: the
     * jobs beyond queue_max wait in the store. */
    int ok = q->backlog + q->since + q->reserved < q->cfg.backlog_max;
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

/* A local store: 1 when committed job id goes into the ring, 0 when it waits in the store
 * (the ring is full, or a spill is being read) or a refill has read it already (mu held).
 * Jobs are enqueued in commit order (the writer's done callbacks), so ids only grow. */
static int take_local(wtd_jobs *q, int64_t id)
{
    q->since++;
    if (id > q->enq_max) q->enq_max = id;
    if (id <= q->cursor) return 0;
    if (q->spill || (int)q->count >= q->cfg.queue_max) {
        q->spill = 1;
        return 0;
    }
    return 1;
}

void wtd_jobs_enqueue(wtd_jobs *q, int64_t id)
{
    pthread_mutex_lock(&q->mu);
    if (q->reserved > 0) q->reserved--;
    if (q->shared) { /* any node may claim it: this one looks at once */
        q->since++;
        q->want_claim = 1;
        pthread_cond_broadcast(&q->tick);
    } else if (take_local(q, id)) {
        if (ring_push(q, (qitem){id, 0, NULL}) != 0) q->spill = 1; /* read from the store later */
        else q->cursor = id;
    }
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
    if (q->shared) { /* the node that claims it reads the case from the store */
        q->eng->case_free(c);
        wtd_jobs_case_release(q);
        wtd_jobs_enqueue(q, id);
        return;
    }
    pthread_mutex_lock(&q->mu);
    if (q->reserved > 0) q->reserved--;
    if (q->cases_reserved > 0) q->cases_reserved--;
    int take = take_local(q, id);
    pthread_mutex_unlock(&q->mu);
    if (!take) { /* it waits in the store: the worker reads and parses it then */
        q->eng->case_free(c);
        return;
    }
    handoff *h = c ? malloc(sizeof *h) : NULL;
    if (h) {
        h->c = c;
        snprintf(h->case_sha256, sizeof h->case_sha256, "%s", case_sha256);
        snprintf(h->hash, sizeof h->hash, "%s", hash);
    } else {
        q->eng->case_free(c); /* the worker parses it again */
    }
    pthread_mutex_lock(&q->mu);
    if (id <= q->cursor || q->spill) { /* a refill read it meanwhile, or it must wait behind a spill */
        handoff_free(q, h);
        q->spill = q->spill || id > q->cursor;
    } else if (ring_push(q, (qitem){id, 0, h}) != 0) {
        handoff_free(q, h);
        q->spill = 1;
    } else {
        q->cursor = id;
        if (h) q->cases++;
    }
    pthread_cond_signal(&q->work);
    pthread_mutex_unlock(&q->mu);
}

int wtd_jobs_queued(wtd_jobs *q)
{
    pthread_mutex_lock(&q->mu);
    /* shared: the store's accepted jobs and this node's claimed ones; local: the ring, or
     * while jobs wait in the store beyond it, the store's count (which includes the ring) */
    long n = (long)q->count;
    if (q->shared) n += q->backlog;
    else if (q->spill && q->backlog + q->since > n) n = q->backlog + q->since;
    pthread_mutex_unlock(&q->mu);
    return n > INT_MAX ? INT_MAX : (int)n;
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
    double waiting = (double)(q->backlog + q->since) + (q->shared ? (double)q->count : 0);
    double t = q->ewma_s * waiting / q->cfg.workers;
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
        const char *st = atomic_load(&s->stage);
        if (stage) snprintf(stage, stagesz, "%s", st ? st : "");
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
    qitem it = {0, 0, NULL};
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
            atomic_store(&s->cancel, 1);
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
    /* claimed, not started: the leases go back at once (posted without the lock: a post may
     * wait for room in the store's queue) */
    size_t nback = q->shared ? q->count : 0;
    qitem *back = nback ? malloc(nback * sizeof *back) : NULL;
    for (size_t i = 0; back && i < nback; i++) back[i] = ring_pop(q);
    if (nback && !back) fprintf(stderr, "wtd: out of memory handing back %zu leases; they expire\n", nback);
    pthread_mutex_unlock(&q->mu);
    if (back) hand_back(q, back, nback, "requeued: its node stopped before it started");
    free(back);
    pthread_mutex_lock(&q->mu);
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
            atomic_store(&s->cancel, 1);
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
    if (q->shared && q->store->ops->set_listener) {
        wtd_store_listener none = {NULL, NULL, NULL};
        q->store->ops->set_listener(q->store, &none);
    }
    while (atomic_load(&q->hb_inflight) > 0) { /* their callbacks name q */
        struct timespec ts = {0, 1000000L};
        nanosleep(&ts, NULL);
    }
    while (q->count) handoff_free(q, ring_pop(q).h);
    pthread_mutex_destroy(&q->mu);
    pthread_cond_destroy(&q->work);
    pthread_cond_destroy(&q->tick);
    pthread_cond_destroy(&q->posted);
    free(q->slots);
    free(q->ring);
    free(q->retry);
    free(q);
}
