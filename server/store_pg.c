/* store_pg.c - the PostgreSQL backend of the job store (store.h), for several wtd nodes on one
 * database (libpq 15; schema/postgresql/).
 *
 * The same shape as the SQLite backend: one writer thread with its own connection takes every
 * queued write operation and applies the group in one transaction (one commit, one WAL flush
 * on the server); reads borrow a connection of a pool. What sharing adds:
 * - Claims take the oldest accepted jobs with FOR UPDATE SKIP LOCKED (nodes claiming at once
 *   skip each other's rows instead of queueing on them), one statement on a pooled connection
 *   that does not wait behind the writer's group, and give each a lease: the owner
 *   (this node's name), the attempt (jobs.attempts after the claim) and an expiry on the
 *   database's clock, renewed by the heartbeat (a progress write).
 * - Fencing: progress, finish and requeue of a claimed job name owner and attempt and apply
 *   only while both still hold; otherwise they are refused with WTD_FENCED, counted and
 *   logged, so a node paused past its lease cannot overwrite the run that replaced it.
 * - The sweeper (the listener thread, every sweep_s) returns expired leases to 'accepted', and
 *   at once the leases of a node that is gone: each node's writer session holds an advisory
 *   lock named after the node (NODE_LOCK), and an owner with no such lock in pg_locks has no
 *   session any more. After a connection loss every node needs a moment to reconnect and take
 *   its lock again, so this rule applies only once the sweeper's own connection has been up
 *   2 heartbeats + 1 s (a live node with leases writes a heartbeat within that time).
 * - LISTEN/NOTIFY: a transaction that adds accepted work sends one NOTIFY wtd_work (the
 *   server folds identical notifications of a transaction into one: the debounce), a cancel of
 *   a running job sends NOTIFY wtd_cancel with its id; the listener thread passes them to the
 *   node and also wakes it once a second, the polling fallback for a notification missed while
 *   a connection was down.
 * - A lost connection (the server restarted) fails the operations in flight with
 *   WTD_EUNAVAILABLE (503 with Retry-After for a client), and the next use reconnects.
 * Migrations run at open under an advisory lock, so nodes starting together do not race.
 * No seed equations: this is the service's storage.
 */
#include "store.h"

#include <libpq-fe.h>
#include <poll.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "embed.h"
#include "util.h"
#include "wqueue.h"

/* Advisory lock keys: the migrations (one key), and a node's liveness (NODE_LOCK, hashtext of
 * its name): the writer's session holds the node's lock while it is connected, so a node whose
 * session is gone (killed, its machine down) holds none, and the sweeper returns its leases at
 * once instead of after their expiry (a node restarted under a new name leaves the old name's
 * leases to this). */
enum { MIGRATION_LOCK = 7367001, NODE_LOCK = 7367002 };

typedef struct rconn {
    PGconn *c;
    struct rconn *next;
} rconn;

typedef struct pg_store {
    wtd_store base; /* first: the interface */
    wtd_store_config cfg;
    char conninfo[1024];
    char lease_ms[24];  /* cfg.lease_s in ms, as a query parameter */
    PGconn *w;          /* the writer's connection (writer thread, or open) */
    pthread_t writer, listener;
    int writer_started, listener_started;
    wtd_wqueue q;       /* the write queue; its mutex also guards the counters and the listener */
    int version;
    long fenced, expired, reconnects;
    double apply_s, commit_s;
    int64_t start_id;   /* writer thread only */
    long released;      /* leases of nodes gone, returned by the sweeper */
    int notify_work;    /* writer thread: the open transaction added accepted work */
    wtd_store_listener lis;
    int lis_busy;       /* the listener thread is using a copy of lis (callbacks may run) */
    unsigned lis_gen, lis_copy_gen; /* lis changes; the change the copy in use was taken at */
    pthread_cond_t lis_idle;
    pthread_mutex_t rmu;
    pthread_cond_t rfree;
    rconn *free_readers;
} pg_store;

/* ---- connections and statements ---- */

static wtd_rc conn_fail(wtd_err *e, PGconn *c, const char *what)
{
    const char *msg = c ? PQerrorMessage(c) : "out of memory";
    size_t n = strlen(msg);
    while (n && (msg[n - 1] == '\n' || msg[n - 1] == ' ')) n--;
    wtd_rc rc = !c || PQstatus(c) == CONNECTION_BAD ? WTD_EUNAVAILABLE : WTD_ERROR;
    return wtd_fail(e, rc, "%s: %.*s", what, (int)n, msg);
}

static PGconn *connect_to(pg_store *s, wtd_err *e)
{
    PGconn *c = PQconnectdb(s->conninfo);
    if (!c || PQstatus(c) != CONNECTION_OK) {
        conn_fail(e, c, "cannot connect to PostgreSQL");
        PQfinish(c);
        return NULL;
    }
    PQclear(PQexec(c, "SET application_name = 'wtd'"));
    return c;
}

/* Reconnects *c after it was lost; 1 when it is up again. */
static int reconnect(pg_store *s, PGconn **c)
{
    if (*c && PQstatus(*c) == CONNECTION_OK) return 1;
    if (*c) PQreset(*c);
    if (!*c || PQstatus(*c) != CONNECTION_OK) return 0;
    pthread_mutex_lock(&s->q.mu);
    s->reconnects++;
    pthread_mutex_unlock(&s->q.mu);
    fprintf(stderr, "wtd: store: reconnected to PostgreSQL\n");
    return 1;
}

/* Runs sql with n text parameters (NULL for SQL NULL); *res holds the result when not NULL.
 * WTD_OK, or the failure with PostgreSQL's message. */
static wtd_rc run(PGconn *c, const char *sql, int n, const char *const *params, PGresult **res, wtd_err *e)
{
    PGresult *r = PQexecParams(c, sql, n, NULL, params, NULL, NULL, 0);
    ExecStatusType st = PQresultStatus(r);
    if (st != PGRES_COMMAND_OK && st != PGRES_TUPLES_OK) {
        wtd_rc rc = conn_fail(e, c, "store statement");
        PQclear(r);
        return rc;
    }
    if (res) *res = r;
    else PQclear(r);
    return WTD_OK;
}

/* Takes this node's liveness lock on connection c (the writer's, at open and after each
 * reconnect). A second live session holding it means another process runs under this
 * --node name: logged, and the leases of either are then only returned at expiry. */
static void lock_node(pg_store *s, PGconn *c)
{
    char key[24];
    snprintf(key, sizeof key, "%d", (int)NODE_LOCK);
    const char *p[2] = {key, s->cfg.node};
    PGresult *r;
    wtd_err e;
    if (run(c, "SELECT pg_try_advisory_lock($1::int, hashtext($2))", 2, p, &r, &e) != WTD_OK) {
        fprintf(stderr, "wtd: store: cannot take the lock of node %s: %s\n", s->cfg.node, e.msg);
        return;
    }
    if (strcmp(PQgetvalue(r, 0, 0), "t") != 0)
        fprintf(stderr, "wtd: store: another live session holds node name %s: give each node its own --node\n",
                s->cfg.node);
    PQclear(r);
}

/* Decimal text of v in buf (24 bytes), for a parameter. */
static const char *num(char buf[24], long long v)
{
    snprintf(buf, 24, "%lld", v);
    return buf;
}

static long long col_ll(const PGresult *r, int row, int col)
{
    return PQgetisnull(r, row, col) ? 0 : strtoll(PQgetvalue(r, row, col), NULL, 10);
}

static void col_copy(const PGresult *r, int row, int col, char *dst, size_t n)
{
    snprintf(dst, n, "%s", PQgetisnull(r, row, col) ? "" : PQgetvalue(r, row, col));
}

static wtd_state col_state(const PGresult *r, int row, int col)
{
    wtd_state st = WTD_ACCEPTED;
    wtd_state_parse(PQgetvalue(r, row, col), &st);
    return st;
}

/* ---- migrations ---- */

/* Version a PostgreSQL migration file produces (schema/postgresql/NNNN_*.sql), else 0. */
static int migration_version(const char *name)
{
    const char *pre = "schema/postgresql/";
    size_t n = strlen(pre), l = strlen(name);
    if (strncmp(name, pre, n) != 0 || l < n + 5 || strcmp(name + l - 4, ".sql") != 0) return 0;
    int v = 0;
    for (const char *p = name + n; *p >= '0' && *p <= '9'; p++) v = v * 10 + (*p - '0');
    return v;
}

static wtd_rc schema_version(PGconn *c, int *have, wtd_err *e)
{
    PGresult *r;
    wtd_rc rc = run(c, "SELECT to_regclass('wtd_schema') IS NOT NULL", 0, NULL, &r, e);
    if (rc != WTD_OK) return rc;
    int exists = !strcmp(PQgetvalue(r, 0, 0), "t");
    PQclear(r);
    *have = 0;
    if (!exists) return WTD_OK;
    if ((rc = run(c, "SELECT version FROM wtd_schema", 0, NULL, &r, e)) != WTD_OK) return rc;
    *have = PQntuples(r) ? (int)col_ll(r, 0, 0) : 0;
    PQclear(r);
    return WTD_OK;
}

/* Applies, each in its own transaction, the embedded migrations above the database's version. */
static wtd_rc apply_migrations(PGconn *c, int *version, wtd_err *e)
{
    int have, newest = 0;
    wtd_rc rc = schema_version(c, &have, e);
    if (rc != WTD_OK) return rc;
    for (const wtd_embedded *f = wtd_embedded_files; f->name; f++)
        if (migration_version(f->name) > newest) newest = migration_version(f->name);
    if (have > newest)
        return wtd_fail(e, WTD_EINVAL, "the database has schema version %d, newer than this wtd knows (%d)", have, newest);
    for (int v = have + 1; v <= newest; v++) {
        const wtd_embedded *next = NULL;
        for (const wtd_embedded *f = wtd_embedded_files; f->name; f++)
            if (migration_version(f->name) == v) next = f;
        if (!next) return wtd_fail(e, WTD_EINVAL, "PostgreSQL migration %d missing (database at version %d)", v, v - 1);
        char setv[64];
        snprintf(setv, sizeof setv, "UPDATE wtd_schema SET version = %d", v);
        if ((rc = run(c, "BEGIN", 0, NULL, NULL, e)) != WTD_OK) return rc;
        PGresult *r = PQexec(c, next->data); /* several statements: the simple protocol */
        int ok = PQresultStatus(r) == PGRES_COMMAND_OK || PQresultStatus(r) == PGRES_TUPLES_OK;
        PQclear(r);
        if (!ok) rc = conn_fail(e, c, next->name);
        if (rc == WTD_OK) rc = run(c, setv, 0, NULL, NULL, e);
        if (rc == WTD_OK) rc = run(c, "COMMIT", 0, NULL, NULL, e);
        if (rc != WTD_OK) {
            PQclear(PQexec(c, "ROLLBACK"));
            return rc;
        }
    }
    *version = newest;
    return WTD_OK;
}

/* Migrations under the advisory lock: a node that waits sees the version the first applied. */
static wtd_rc migrate(PGconn *c, int *version, wtd_err *e)
{
    char lock[96];
    snprintf(lock, sizeof lock, "SELECT pg_advisory_lock(%d)", MIGRATION_LOCK);
    wtd_rc rc = run(c, lock, 0, NULL, NULL, e);
    if (rc != WTD_OK) return rc;
    rc = apply_migrations(c, version, e);
    snprintf(lock, sizeof lock, "SELECT pg_advisory_unlock(%d)", MIGRATION_LOCK);
    wtd_err e2;
    if (run(c, lock, 0, NULL, NULL, &e2) != WTD_OK && rc == WTD_OK) rc = wtd_fail(e, e2.rc, "%s", e2.msg);
    return rc;
}

/* ---- the writes (writer thread, inside the group's transaction) ---- */

/* Each apply_* returns 0 with op->err.rc set, or -1 when a statement failed (cause in *e):
 * the group is then rolled back and every operation of it fails. */

static int existing_job(pg_store *s, wtd_submit_op *op, wtd_err *e)
{
    PGresult *r;
    const char *p[1] = {op->hash};
    if (run(s->w, "SELECT id FROM jobs WHERE hash = $1 AND status IN ('accepted', 'running', 'succeeded')", 1, p,
            &r, e) != WTD_OK)
        return -1;
    if (PQntuples(r) > 0) {
        op->job_id = col_ll(r, 0, 0);
        op->op.err.rc = WTD_EXISTING;
    }
    PQclear(r);
    return 0;
}

/* The job of a study's member submitted already (by this node or another): WTD_EXISTING. */
static int existing_member(pg_store *s, wtd_submit_op *op, wtd_err *e)
{
    char st[24], mem[24];
    const char *p[2] = {num(st, op->study_id), num(mem, op->member)};
    PGresult *r;
    if (run(s->w, "SELECT id FROM jobs WHERE study_id = $1 AND member = $2", 2, p, &r, e) != WTD_OK) return -1;
    int got = PQntuples(r) > 0;
    if (got) {
        op->job_id = col_ll(r, 0, 0);
        op->op.err.rc = WTD_EXISTING;
    }
    PQclear(r);
    if (!got) wtd_fail(e, WTD_ERROR, "study %lld member %lld: insert conflicted but no job holds it",
                       (long long)op->study_id, (long long)op->member);
    return got ? 0 : -1;
}

static int insert_job(pg_store *s, wtd_submit_op *op, wtd_err *e)
{
    char now[24], st[24], mem[24];
    char *case_text = strndup(op->case_json, op->case_len);
    if (!case_text) {
        wtd_fail(e, WTD_ENOMEM, "out of memory");
        return -1;
    }
    /* a study's member carries (study, member) from its insert on, so it exists once */
    const char *p[8] = {op->case_sha256, op->hash, op->solver_version, num(now, op->now_ms), case_text,
                        op->resolved_json, op->study_id ? num(st, op->study_id) : NULL,
                        op->study_id ? num(mem, op->member) : NULL};
    PGresult *r;
    /* one round trip; a node inserting the same case at once: the unique index decides, and
     * the loser names the winner's job. Any unique index: the live hash, or a study's member
     * (a member submitted by two nodes' expanders is one job, whatever its state) */
    wtd_rc rc = run(s->w, "WITH j AS (INSERT INTO jobs (case_sha256, hash, solver_version, created_ms, updated_ms, "
                          "study_id, member) VALUES ($1, $2, $3, $4, $4, $7, $8) ON CONFLICT DO NOTHING "
                          "RETURNING id), "
                          "c AS (INSERT INTO job_cases (job_id, case_json, resolved_json) SELECT id, $5, $6 FROM j) "
                          "SELECT id FROM j", 8, p, &r, e);
    free(case_text);
    if (rc != WTD_OK) return -1;
    int got = PQntuples(r) > 0;
    if (got) op->job_id = col_ll(r, 0, 0);
    PQclear(r);
    if (!got) {
        if (existing_job(s, op, e) != 0) return -1;
        if (op->op.err.rc == WTD_OK && op->study_id) return existing_member(s, op, e);
        if (op->op.err.rc != WTD_OK) return 0;
        wtd_fail(e, WTD_ERROR, "job insert conflicted but no job holds its hash");
        return -1;
    }
    s->notify_work = 1;
    return 0;
}

/* The study of the Idempotency-Key (1 with op->err.rc KEY_REPLAY or KEY_MISMATCH), 0 none. */
static int study_key_lookup(pg_store *s, wtd_study_put_op *op, wtd_err *e)
{
    PGresult *r;
    const char *p[1] = {op->idem_key};
    if (run(s->w, "SELECT fingerprint, study_id FROM study_keys WHERE key = $1", 1, p, &r, e)) return -1;
    int hit = PQntuples(r) > 0;
    if (hit) {
        op->op.err.rc = strcmp(PQgetvalue(r, 0, 0), op->fingerprint) ? WTD_KEY_MISMATCH : WTD_KEY_REPLAY;
        op->study_id = col_ll(r, 0, 1);
    }
    PQclear(r);
    return hit;
}

static int apply_study_row(pg_store *s, wtd_study_put_op *op, wtd_err *e);

/* A new study, or the live one with the same fingerprint (WTD_EXISTING), or the study of the
 * Idempotency-Key; a new key is kept with the study it names. */
static int apply_study_put(pg_store *s, wtd_study_put_op *op, wtd_err *e)
{
    int k = op->idem_key ? study_key_lookup(s, op, e) : 0;
    if (k != 0) return k < 0 ? -1 : 0;
    if (apply_study_row(s, op, e) != 0) return -1;
    if (!op->idem_key) return 0;
    char id[24], now[24];
    const char *q[4] = {op->idem_key, op->fingerprint, num(id, op->study_id), num(now, op->now_ms)};
    PGresult *r;
    if (run(s->w, "INSERT INTO study_keys (key, fingerprint, study_id, created_ms) VALUES ($1, $2, $3, $4)", 4, q, &r, e)) return -1;
    PQclear(r);
    return 0;
}

static int apply_study_row(pg_store *s, wtd_study_put_op *op, wtd_err *e)
{
    PGresult *r;
    const char *p[1] = {op->fingerprint};
    if (run(s->w, "SELECT id FROM studies WHERE fingerprint = $1 AND dismissed = 0", 1, p, &r, e)) return -1;
    int hit = PQntuples(r) > 0;
    if (hit) {
        op->study_id = col_ll(r, 0, 0);
        op->op.err.rc = WTD_EXISTING;
    }
    PQclear(r);
    if (hit) return 0;
    char size[24], now[24];
    const char *q[4] = {op->study_json, op->fingerprint, num(size, op->size), num(now, op->now_ms)};
    if (run(s->w, "INSERT INTO studies (study_json, fingerprint, size, created_ms, updated_ms) "
                  "VALUES ($1, $2, $3, $4, $4) RETURNING id", 4, q, &r, e))
        return -1;
    op->study_id = col_ll(r, 0, 0);
    PQclear(r);
    return 0;
}

static int apply_study_dismiss(pg_store *s, wtd_study_dismiss_op *op, wtd_err *e)
{
    char id[24], now[24];
    const char *p[2] = {num(id, op->study_id), num(now, op->now_ms)};
    PGresult *r;
    if (run(s->w, "UPDATE studies SET dismissed = 1, updated_ms = $2 WHERE id = $1", 2, p, &r, e)) return -1;
    if (!atoi(PQcmdTuples(r))) op->op.err.rc = WTD_NOTFOUND;
    PQclear(r);
    return 0;
}

static int apply_submit(pg_store *s, wtd_submit_op *op, wtd_err *e)
{
    PGresult *r;
    if (op->idem_key) {
        const char *p[1] = {op->idem_key};
        if (run(s->w, "SELECT fingerprint, job_id FROM idempotency_keys WHERE key = $1", 1, p, &r, e) != WTD_OK)
            return -1;
        int hit = PQntuples(r) > 0;
        if (hit) {
            op->job_id = col_ll(r, 0, 1);
            op->op.err.rc = strcmp(PQgetvalue(r, 0, 0), op->idem_fp) ? WTD_KEY_MISMATCH : WTD_KEY_REPLAY;
        }
        PQclear(r);
        if (hit) return 0;
    }
    if (existing_job(s, op, e) != 0) return -1;
    if (op->op.err.rc == WTD_OK && insert_job(s, op, e) != 0) return -1;
    if (!op->idem_key) return 0;
    char id[24], now[24];
    const char *k[4] = {op->idem_key, op->idem_fp, num(id, op->job_id), num(now, op->now_ms)};
    return run(s->w, "INSERT INTO idempotency_keys (key, fingerprint, job_id, created_ms) VALUES ($1, $2, $3, $4) "
                     "ON CONFLICT (key) DO NOTHING", 4, k, NULL, e) == WTD_OK ? 0 : -1;
}

static int claim_batch(pg_store *s, PGconn *c, wtd_claim_op *op, wtd_err *e);

static int apply_claim(pg_store *s, wtd_claim_op *op, wtd_err *e)
{
    char now[24], id[24];
    PGresult *r;
    op->n = 0;
    if (op->job_id) {
        const char *p[4] = {num(id, op->job_id), num(now, op->now_ms), s->cfg.node, s->lease_ms};
        if (run(s->w, "UPDATE jobs SET status = 'running', progress = 0, message = '', started_ms = $2, "
                      "updated_ms = $2, attempts = attempts + 1, lease_owner = $3, "
                      "lease_expires_ms = wtd_now_ms() + $4 WHERE id = $1 AND status = 'accepted' "
                      "RETURNING attempts", 4, p, &r, e) != WTD_OK)
            return -1;
        op->n = PQntuples(r);
        PQclear(r);
        if (op->n) return 0;
        if (run(s->w, "SELECT status FROM jobs WHERE id = $1", 1, p, &r, e) != WTD_OK) return -1;
        op->op.err.rc = PQntuples(r) ? WTD_NOOP : WTD_NOTFOUND;
        if (PQntuples(r)) op->found = col_state(r, 0, 0);
        PQclear(r);
        return 0;
    }
    return claim_batch(s, s->w, op, e);
}

/* Claims up to op->max of the oldest accepted jobs on connection c, one statement. */
static int claim_batch(pg_store *s, PGconn *c, wtd_claim_op *op, wtd_err *e)
{
    char now[24], max[24];
    PGresult *r;
    op->n = 0;
    const char *p[4] = {num(now, op->now_ms), num(max, op->max), s->cfg.node, s->lease_ms};
    if (run(c, "UPDATE jobs SET status = 'running', progress = 0, message = '', started_ms = $1, "
                  "updated_ms = $1, attempts = attempts + 1, lease_owner = $3, lease_expires_ms = wtd_now_ms() + $4 "
                  "WHERE id IN (SELECT id FROM jobs WHERE status = 'accepted' ORDER BY id LIMIT $2 "
                  "FOR UPDATE SKIP LOCKED) RETURNING id, attempts",
            4, p, &r, e) != WTD_OK)
        return -1;
    for (int i = 0; i < PQntuples(r) && op->n < op->max; i++) {
        op->jobs[op->n].id = col_ll(r, i, 0);
        op->jobs[op->n].attempt = (int)col_ll(r, i, 1);
        op->n++;
    }
    PQclear(r);
    return 0;
}

/* After a fenced write changed no row: WTD_NOTFOUND, WTD_FENCED (counted) when the lease it
 * names is no longer held, else WTD_NOOP with the state found (a job that finished or was
 * dismissed under its lease). */
static int unchanged(pg_store *s, wtd_op *op, int64_t job_id, int attempt, wtd_state *found, wtd_err *e)
{
    char id[24];
    const char *p[1] = {num(id, job_id)};
    PGresult *r;
    if (run(s->w, "SELECT status, lease_owner, attempts FROM jobs WHERE id = $1", 1, p, &r, e) != WTD_OK) return -1;
    if (PQntuples(r) == 0) {
        op->err.rc = WTD_NOTFOUND;
    } else {
        *found = col_state(r, 0, 0);
        op->err.rc = WTD_NOOP;
        /* a lease named and lost: the job was claimed again since (its attempt moved on, even
         * if the new run already finished it), or it is live under another owner; a job
         * dismissed under this very lease is a plain no-op */
        int other_attempt = col_ll(r, 0, 2) != attempt;
        int other_owner = PQgetisnull(r, 0, 1) || strcmp(PQgetvalue(r, 0, 1), s->cfg.node) != 0;
        if (attempt > 0 && (other_attempt || (!wtd_state_final(*found) && other_owner))) {
            wtd_fail(&op->err, WTD_FENCED, "job %lld is %s under the lease of %s attempt %lld, not %s attempt %d",
                     (long long)job_id, wtd_state_name(*found), PQgetisnull(r, 0, 1) ? "nobody" : PQgetvalue(r, 0, 1),
                     col_ll(r, 0, 2), s->cfg.node, attempt);
            pthread_mutex_lock(&s->q.mu);
            s->fenced++;
            pthread_mutex_unlock(&s->q.mu);
        }
    }
    PQclear(r);
    return 0;
}

/* The lease condition of a fenced write: $A is the attempt (0: any), $O the owner. */
#define LEASE_HELD(a, o) "($" #a " = 0 OR (lease_owner = $" #o " AND attempts = $" #a "))"

static int apply_progress(pg_store *s, wtd_progress_op *op, wtd_err *e)
{
    char id[24], pr[24], now[24], at[24];
    const char *p[7] = {num(id, op->job_id), num(pr, op->progress), op->message ? op->message : "", num(now, op->now_ms),
                        s->cfg.node, num(at, op->attempt), s->lease_ms};
    PGresult *r;
    if (run(s->w, "UPDATE jobs SET progress = $2, message = $3, updated_ms = $4, "
                  "lease_expires_ms = wtd_now_ms() + $7 WHERE id = $1 AND status = 'running' AND " LEASE_HELD(6, 5),
            7, p, &r, e) != WTD_OK)
        return -1;
    int changed = atoi(PQcmdTuples(r));
    PQclear(r);
    if (changed) return 0;
    wtd_state found = WTD_ACCEPTED;
    if (unchanged(s, &op->op, op->job_id, op->attempt, &found, e) != 0) return -1;
    op->cancelled = found == WTD_DISMISSED;
    return 0;
}

static int apply_finish(pg_store *s, wtd_finish_op *op, wtd_err *e)
{
    char id[24], pr[24], now[24], st[24], at[24], start[24];
    const char *p[11] = {num(id, op->job_id), wtd_state_name(op->status), num(pr, op->progress),
                         op->message ? op->message : "", num(now, op->now_ms), op->error_code, op->error_path,
                         op->error_message, num(st, op->started_ms > 0 ? op->started_ms : op->now_ms),
                         s->cfg.node, num(at, op->attempt)};
    const char *q[14];
    memcpy(q, p, sizeof p);
    q[11] = op->status == WTD_SUCCEEDED ? op->result_json : NULL;
    q[12] = op->provenance_json;
    q[13] = s->start_id > 0 ? num(start, s->start_id) : NULL;
    PGresult *r;
    /* one round trip: the state change, and the result and provenance rows of the job it moved */
    if (run(s->w, "WITH u AS (UPDATE jobs SET status = $2, progress = $3, message = $4, finished_ms = $5, "
                  "updated_ms = $5, error_code = $6, error_path = $7, error_message = $8, lease_owner = NULL, "
                  "lease_expires_ms = NULL, started_ms = CASE WHEN status = 'accepted' THEN $9 ELSE started_ms END, "
                  "attempts = attempts + (status = 'accepted')::int "
                  "WHERE id = $1 AND status IN ('accepted', 'running') AND " LEASE_HELD(11, 10) " RETURNING id), "
                  "res AS (INSERT INTO results (job_id, result_json, created_ms) "
                  "SELECT id, $12, $5 FROM u WHERE $12::text IS NOT NULL), "
                  "prov AS (INSERT INTO provenance (job_id, provenance_json, start_id) "
                  "SELECT id, $13, $14 FROM u WHERE $13::text IS NOT NULL ON CONFLICT (job_id) DO UPDATE "
                  "SET provenance_json = EXCLUDED.provenance_json, start_id = EXCLUDED.start_id) "
                  "SELECT count(*) FROM u",
            14, q, &r, e) != WTD_OK)
        return -1;
    int changed = (int)col_ll(r, 0, 0);
    PQclear(r);
    if (!changed) return unchanged(s, &op->op, op->job_id, op->attempt, &op->found, e);
    return 0;
}

static int apply_cancel(pg_store *s, wtd_cancel_op *op, wtd_err *e)
{
    char id[24], now[24];
    const char *p[2] = {num(id, op->job_id), num(now, op->now_ms)};
    PGresult *r;
    if (run(s->w, "SELECT status FROM jobs WHERE id = $1 FOR UPDATE", 1, p, &r, e) != WTD_OK) return -1;
    int found = PQntuples(r) > 0;
    if (found) op->found = col_state(r, 0, 0);
    PQclear(r);
    if (!found) {
        op->op.err.rc = WTD_NOTFOUND;
        return 0;
    }
    if (wtd_state_final(op->found)) {
        op->op.err.rc = WTD_NOOP;
        return 0;
    }
    if (run(s->w, "UPDATE jobs SET status = 'dismissed', message = 'dismissed by request', finished_ms = $2, "
                  "updated_ms = $2, lease_owner = NULL, lease_expires_ms = NULL WHERE id = $1", 2, p, NULL, e))
        return -1;
    /* the node running it stops it (its heartbeat would find out too, later) */
    if (op->found == WTD_RUNNING && run(s->w, "SELECT pg_notify('wtd_cancel', $1)", 1, p, NULL, e)) return -1;
    return 0;
}

static int apply_requeue(pg_store *s, wtd_requeue_op *op, wtd_err *e)
{
    char id[24], now[24], at[24];
    const char *p[5] = {num(id, op->job_id), num(now, op->now_ms), op->message ? op->message : "requeued",
                        s->cfg.node, num(at, op->attempt)};
    PGresult *r;
    if (run(s->w, "UPDATE jobs SET status = 'accepted', progress = 0, started_ms = NULL, message = $3, "
                  "updated_ms = $2, lease_owner = NULL, lease_expires_ms = NULL "
                  "WHERE id = $1 AND status = 'running' AND " LEASE_HELD(5, 4),
            5, p, &r, e) != WTD_OK)
        return -1;
    int changed = atoi(PQcmdTuples(r));
    PQclear(r);
    if (!changed) return unchanged(s, &op->op, op->job_id, op->attempt, &op->found, e);
    s->notify_work = 1;
    return 0;
}

static int apply_artifact(pg_store *s, wtd_artifact_op *op, wtd_err *e)
{
    char id[24], now[24];
    const char *p[5] = {num(id, op->job_id), op->name, op->media_type, op->body, num(now, op->now_ms)};
    const int len[5] = {0, 0, 0, (int)op->body_len, 0}, fmt[5] = {0, 0, 0, 1, 0};
    PGresult *r = PQexecParams(s->w, "INSERT INTO artifacts (job_id, name, media_type, body, created_ms) "
                                     "SELECT $1, $2, $3, $4, $5 WHERE EXISTS (SELECT 1 FROM jobs WHERE id = $1) "
                                     "ON CONFLICT DO NOTHING", 5, NULL, p, len, fmt, 0);
    int ok = PQresultStatus(r) == PGRES_COMMAND_OK;
    PQclear(r);
    if (!ok) {
        conn_fail(e, s->w, "store statement");
        return -1;
    }
    return 0;
}

static int apply_server_start(pg_store *s, wtd_start_op *op, wtd_err *e)
{
    char now[24];
    const char *p[2] = {num(now, op->now_ms), op->provenance_json};
    PGresult *r;
    if (run(s->w, "INSERT INTO server_starts (started_ms, provenance_json) VALUES ($1, $2) RETURNING id", 2, p, &r, e))
        return -1;
    op->start_id = col_ll(r, 0, 0);
    s->start_id = op->start_id;
    PQclear(r);
    return 0;
}

static int apply(pg_store *s, wtd_op *op, wtd_err *e)
{
    wtd_err_clear(&op->err);
    switch (op->kind) {
    case WTD_OP_SUBMIT: return apply_submit(s, (wtd_submit_op *)op, e);
    case WTD_OP_CLAIM: return apply_claim(s, (wtd_claim_op *)op, e);
    case WTD_OP_PROGRESS: return apply_progress(s, (wtd_progress_op *)op, e);
    case WTD_OP_FINISH: return apply_finish(s, (wtd_finish_op *)op, e);
    case WTD_OP_CANCEL: return apply_cancel(s, (wtd_cancel_op *)op, e);
    case WTD_OP_REQUEUE: return apply_requeue(s, (wtd_requeue_op *)op, e);
    case WTD_OP_ARTIFACT: return apply_artifact(s, (wtd_artifact_op *)op, e);
    case WTD_OP_SERVER_START: return apply_server_start(s, (wtd_start_op *)op, e);
    case WTD_OP_STUDY_PUT: return apply_study_put(s, (wtd_study_put_op *)op, e);
    case WTD_OP_STUDY_DISMISS: return apply_study_dismiss(s, (wtd_study_dismiss_op *)op, e);
    case WTD_OP_PROBE: {
        char now[24];
        const char *p[1] = {num(now, ((wtd_probe_op *)op)->now_ms)};
        return run(s->w, "INSERT INTO meta (key, value) VALUES ('probe', $1) "
                         "ON CONFLICT (key) DO UPDATE SET value = EXCLUDED.value", 1, p, NULL, e) == WTD_OK ? 0 : -1;
    }
    case WTD_OP_KIND_COUNT: break;
    }
    wtd_fail(&op->err, WTD_EINVAL, "unknown store operation %d", (int)op->kind);
    return 0;
}

/* ---- the writer thread ---- */

/* One transaction for the group; 0, or -1 with the cause in *e (rolled back). */
static int run_batch(pg_store *s, wtd_op *batch, wtd_err *e)
{
    int was_up = s->w && PQstatus(s->w) == CONNECTION_OK;
    if (!reconnect(s, &s->w)) {
        conn_fail(e, s->w, "PostgreSQL is not reachable");
        return -1;
    }
    if (!was_up) lock_node(s, s->w); /* a new session: the old one's lock went with it */
    double t0 = wtd_mono_s();
    s->notify_work = 0;
    int failed = run(s->w, "BEGIN", 0, NULL, NULL, e) != WTD_OK;
    for (wtd_op *op = batch; op && !failed; op = op->next)
        if (apply(s, op, e) != 0) failed = 1;
    if (!failed && s->notify_work && run(s->w, "NOTIFY wtd_work", 0, NULL, NULL, e) != WTD_OK) failed = 1;
    double t1 = wtd_mono_s();
    if (!failed && run(s->w, "COMMIT", 0, NULL, NULL, e) != WTD_OK) failed = 1;
    double t2 = wtd_mono_s();
    pthread_mutex_lock(&s->q.mu);
    s->apply_s += t1 - t0;
    s->commit_s += t2 - t1;
    pthread_mutex_unlock(&s->q.mu);
    if (!failed) return 0;
    if (PQstatus(s->w) == CONNECTION_OK) PQclear(PQexec(s->w, "ROLLBACK"));
    else e->rc = WTD_EUNAVAILABLE;
    fprintf(stderr, "wtd: store: transaction failed, its operations fail: %s\n", e->msg);
    return -1;
}

static void *writer_main(void *arg)
{
    pg_store *s = arg;
    wtd_thread_name("wtd-pg-writer");
    wtd_op *batch;
    while ((batch = wtd_wqueue_take(&s->q))) {
        wtd_err e;
        wtd_err_clear(&e);
        int failed = run_batch(s, batch, &e);
        wtd_wqueue_complete(&s->q, batch, failed ? &e : NULL);
    }
    return NULL;
}

static void pg_post(wtd_store *base, wtd_op *op) { wtd_wqueue_post(&((pg_store *)base)->q, op); }

static void pg_submit(wtd_store *s, wtd_submit_op *op) { pg_post(s, &op->op); }
static rconn *reader_get(pg_store *s);
static void reader_put(pg_store *s, rconn *r);

/* A claim of the oldest accepted jobs is a statement of its own (autocommit) on a pooled
 * connection, run at once on the caller's thread: it does not wait behind the writer's
 * group of submissions and results, so idle workers get work while the writer is busy. A
 * claim of one named job keeps its place in the writer's order (its finish follows it). */
static void pg_claim(wtd_store *base, wtd_claim_op *op)
{
    pg_store *s = (pg_store *)base;
    if (op->job_id) {
        pg_post(base, &op->op);
        return;
    }
    wtd_err_clear(&op->op.err);
    rconn *r = reader_get(s);
    if (!reconnect(s, &r->c)) conn_fail(&op->op.err, r->c, "PostgreSQL is not reachable");
    else claim_batch(s, r->c, op, &op->op.err);
    reader_put(s, r);
    pthread_mutex_lock(&s->q.mu);
    s->q.commits++;
    s->q.ops++;
    pthread_mutex_unlock(&s->q.mu);
    if (op->op.done) op->op.done(&op->op);
}
static void pg_progress(wtd_store *s, wtd_progress_op *op) { pg_post(s, &op->op); }
static void pg_finish(wtd_store *s, wtd_finish_op *op) { pg_post(s, &op->op); }
static void pg_cancel(wtd_store *s, wtd_cancel_op *op) { pg_post(s, &op->op); }
static void pg_requeue(wtd_store *s, wtd_requeue_op *op) { pg_post(s, &op->op); }
static void pg_artifact(wtd_store *s, wtd_artifact_op *op) { pg_post(s, &op->op); }
static void pg_probe(wtd_store *s, wtd_probe_op *op) { pg_post(s, &op->op); }
static void pg_server_start(wtd_store *s, wtd_start_op *op) { pg_post(s, &op->op); }
static void pg_study_write(wtd_store *s, wtd_op *op) { pg_post(s, op); }

/* ---- the listener thread: notifications, the polling fallback, the lease sweeper ---- */

/* Returns expired leases, and those of nodes gone when gone_too (see the file's comment), to
 * 'accepted'; the number returned, or -1 when the sweep failed. */
static long sweep(pg_store *s, PGconn *c, int gone_too)
{
    PGresult *r;
    wtd_err e;
    char key[24];
    snprintf(key, sizeof key, "%d", (int)NODE_LOCK);
    const char *p[3] = {gone_too ? "t" : "f", s->cfg.node, key};
    if (run(c, "WITH back AS (UPDATE jobs SET status = 'accepted', progress = 0, started_ms = NULL, "
               "message = CASE WHEN lease_expires_ms < wtd_now_ms() THEN 'requeued: the lease of ' || lease_owner || "
               "' expired' ELSE 'requeued: its node ' || lease_owner || ' is gone' END, updated_ms = wtd_now_ms(), "
               "lease_owner = NULL, lease_expires_ms = NULL WHERE status = 'running' AND "
               "(lease_expires_ms < wtd_now_ms() OR ($1::boolean AND lease_owner <> $2 AND NOT EXISTS ("
               "SELECT 1 FROM pg_locks l WHERE l.locktype = 'advisory' AND l.granted AND l.classid = $3::int::oid "
               "AND l.objid = hashtext(lease_owner)::oid AND l.objsubid = 2 AND l.database = "
               "(SELECT oid FROM pg_database WHERE datname = current_database())))) "
               "RETURNING (message LIKE '%is gone') AS gone) "
               "SELECT count(*), count(*) FILTER (WHERE gone) FROM back",
            3, p, &r, &e) != WTD_OK) {
        fprintf(stderr, "wtd: store: lease sweep failed: %s\n", e.msg);
        return -1;
    }
    long n = (long)col_ll(r, 0, 0), gone = (long)col_ll(r, 0, 1);
    PQclear(r);
    if (n > 0) {
        PQclear(PQexec(c, "NOTIFY wtd_work"));
        pthread_mutex_lock(&s->q.mu);
        s->expired += n - gone;
        s->released += gone;
        pthread_mutex_unlock(&s->q.mu);
        if (n > gone) fprintf(stderr, "wtd: store: %ld expired leases returned to accepted\n", n - gone);
        if (gone) fprintf(stderr, "wtd: store: %ld leases of nodes gone returned to accepted\n", gone);
    }
    return n;
}

/* Passes the notifications received on c to the listener; 1 when new work was announced. */
static int drain_notifies(pg_store *s, PGconn *c, wtd_store_listener *l)
{
    int work = 0;
    PGnotify *n;
    PQconsumeInput(c);
    while ((n = PQnotifies(c))) {
        if (!strcmp(n->relname, "wtd_cancel") && l->cancel) l->cancel(l->user, strtoll(n->extra, NULL, 10));
        else work = 1;
        PQfreemem(n);
    }
    return work;
}

static int listen_on(PGconn *c)
{
    PGresult *r = PQexec(c, "LISTEN wtd_work; LISTEN wtd_cancel");
    int ok = PQresultStatus(r) == PGRES_COMMAND_OK;
    PQclear(r);
    return ok;
}

static void *listener_main(void *arg)
{
    pg_store *s = arg;
    wtd_thread_name("wtd-pg-listen");
    wtd_err e;
    PGconn *c = connect_to(s, &e);
    int listening = c && listen_on(c);
    double next_sweep = 0, next_poll = 0, up_since = c ? wtd_mono_s() : 0;
    double settle = 2 * s->cfg.heartbeat_s + 1; /* see the file's comment */
    pthread_mutex_lock(&s->q.mu);
    while (!s->q.stopping) {
        wtd_store_listener l = s->lis;
        s->lis_copy_gen = s->lis_gen;
        s->lis_busy = 1; /* until the lock is taken again: pg_set_listener waits for it */
        pthread_mutex_unlock(&s->q.mu);
        double now = wtd_mono_s();
        int work = 0;
        if (!listening) { /* lost, or never up: try again every half second */
            if (!c) c = connect_to(s, &e);
            else if (reconnect(s, &c)) work = 1;
            listening = c && PQstatus(c) == CONNECTION_OK && listen_on(c);
            if (listening) up_since = wtd_mono_s();
        }
        if (listening) {
            struct pollfd pf = {.fd = PQsocket(c), .events = POLLIN};
            if (poll(&pf, 1, 100) > 0) work |= drain_notifies(s, c, &l);
            if (PQstatus(c) != CONNECTION_OK) listening = 0;
            if (listening && now >= next_sweep) {
                if (sweep(s, c, now - up_since >= settle) > 0) work = 1;
                next_sweep = now + s->cfg.sweep_s;
            }
        } else {
            struct timespec ts = {0, 500 * 1000000L};
            nanosleep(&ts, NULL);
        }
        if (now >= next_poll) { /* the polling fallback */
            work = 1;
            next_poll = now + 1.0;
        }
        if (work && l.wake) l.wake(l.user);
        pthread_mutex_lock(&s->q.mu);
        s->lis_busy = 0;
        pthread_cond_broadcast(&s->lis_idle);
    }
    pthread_mutex_unlock(&s->q.mu);
    PQfinish(c);
    return NULL;
}

static void pg_set_listener(wtd_store *base, const wtd_store_listener *l)
{
    pg_store *s = (pg_store *)base;
    pthread_mutex_lock(&s->q.mu);
    /* a callback of the listener in use may still run: once this returns, none of the old
     * listener's runs any more, so that its user (the job queue) can be freed */
    s->lis = *l;
    unsigned gen = ++s->lis_gen;
    while (s->lis_busy && s->lis_copy_gen != gen) pthread_cond_wait(&s->lis_idle, &s->q.mu);
    pthread_mutex_unlock(&s->q.mu);
}

/* ---- open, recover, close ---- */

static void pg_close(wtd_store *base);

static wtd_rc start_threads(pg_store *s, wtd_err *e)
{
    if (pthread_create(&s->writer, NULL, writer_main, s) != 0)
        return wtd_fail(e, WTD_ERROR, "cannot start the writer thread");
    s->writer_started = 1;
    if (pthread_create(&s->listener, NULL, listener_main, s) != 0)
        return wtd_fail(e, WTD_ERROR, "cannot start the listener thread");
    s->listener_started = 1;
    return WTD_OK;
}

static wtd_rc pg_open(const wtd_store_config *cfg, wtd_store **out, wtd_err *e)
{
    *out = NULL;
    pg_store *s = calloc(1, sizeof *s);
    if (!s) return wtd_fail(e, WTD_ENOMEM, "out of memory");
    s->base.ops = wtd_store_postgresql;
    s->cfg = *cfg;
    if (s->cfg.readers < 1) s->cfg.readers = 1;
    if (s->cfg.batch_max < 1) s->cfg.batch_max = 1;
    if (s->cfg.pending_max < 1) s->cfg.pending_max = 1;
    /* "postgresql:" alone: everything from the PG* environment variables */
    const char *p = cfg->path;
    snprintf(s->conninfo, sizeof s->conninfo, "%s", !strcmp(p, "postgresql:") || !strcmp(p, "postgres:") ? "" : p);
    num(s->lease_ms, (long long)(cfg->lease_s * 1000 + 0.5));
    wtd_wqueue_init(&s->q, s->cfg.batch_max, s->cfg.pending_max);
    pthread_cond_init(&s->lis_idle, NULL);
    pthread_mutex_init(&s->rmu, NULL);
    pthread_cond_init(&s->rfree, NULL);
    wtd_rc rc = (s->w = connect_to(s, e)) ? migrate(s->w, &s->version, e) : (e ? e->rc : WTD_EUNAVAILABLE);
    if (rc == WTD_OK) lock_node(s, s->w);
    for (int i = 0; rc == WTD_OK && i < s->cfg.readers; i++) {
        rconn *r = calloc(1, sizeof *r);
        if (!r) rc = wtd_fail(e, WTD_ENOMEM, "out of memory");
        else if (!(r->c = connect_to(s, e))) rc = e ? e->rc : WTD_EUNAVAILABLE;
        if (r) {
            r->next = s->free_readers;
            s->free_readers = r;
        }
    }
    if (rc == WTD_OK) rc = start_threads(s, e);
    if (rc != WTD_OK) {
        pg_close(&s->base);
        return rc;
    }
    *out = &s->base;
    return WTD_OK;
}

/* This node's own leases (a node restarted under the same --node name) and every expired one
 * go back to 'accepted'; the leases of live nodes are theirs. Runs before the writer has work. */
static wtd_rc pg_recover(wtd_store *base, long *requeued, wtd_err *e)
{
    pg_store *s = (pg_store *)base;
    PGresult *r;
    const char *p[1] = {s->cfg.node};
    pthread_mutex_lock(&s->q.mu); /* the writer is idle: nothing was posted yet */
    wtd_rc rc = run(s->w, "WITH back AS (UPDATE jobs SET status = 'accepted', progress = 0, started_ms = NULL, "
                          "message = 'requeued at start: the previous run of its node stopped while it ran', "
                          "updated_ms = wtd_now_ms(), lease_owner = NULL, lease_expires_ms = NULL "
                          "WHERE status = 'running' AND (lease_owner = $1 OR lease_expires_ms < wtd_now_ms()) "
                          "RETURNING id) SELECT count(*) FROM back",
                    1, p, &r, e);
    pthread_mutex_unlock(&s->q.mu);
    if (rc != WTD_OK) return rc;
    *requeued = (long)col_ll(r, 0, 0);
    PQclear(r);
    return WTD_OK;
}

static void pg_close(wtd_store *base)
{
    pg_store *s = (pg_store *)base;
    wtd_wqueue_stop(&s->q);
    if (s->writer_started) pthread_join(s->writer, NULL);
    if (s->listener_started) pthread_join(s->listener, NULL);
    PQfinish(s->w);
    while (s->free_readers) {
        rconn *r = s->free_readers;
        s->free_readers = r->next;
        PQfinish(r->c);
        free(r);
    }
    wtd_wqueue_destroy(&s->q);
    pthread_cond_destroy(&s->lis_idle);
    pthread_mutex_destroy(&s->rmu);
    pthread_cond_destroy(&s->rfree);
    free(s);
}

static void pg_stats(wtd_store *base, wtd_store_stats *out)
{
    pg_store *s = (pg_store *)base;
    memset(out, 0, sizeof *out);
    out->backend = "postgresql";
    pthread_mutex_lock(&s->q.mu);
    out->version = s->version;
    out->writable = s->q.writable;
    out->pending = s->q.pending;
    out->transactions = s->q.commits;
    out->ops = s->q.ops;
    out->apply_s = s->apply_s;
    out->commit_s = s->commit_s;
    out->fenced = s->fenced;
    out->expired = s->expired;
    out->released = s->released;
    out->reconnects = s->reconnects;
    pthread_mutex_unlock(&s->q.mu);
}

/* ---- reads ---- */

static rconn *reader_get(pg_store *s)
{
    pthread_mutex_lock(&s->rmu);
    while (!s->free_readers) pthread_cond_wait(&s->rfree, &s->rmu);
    rconn *r = s->free_readers;
    s->free_readers = r->next;
    pthread_mutex_unlock(&s->rmu);
    return r;
}

static void reader_put(pg_store *s, rconn *r)
{
    pthread_mutex_lock(&s->rmu);
    r->next = s->free_readers;
    s->free_readers = r;
    pthread_cond_signal(&s->rfree);
    pthread_mutex_unlock(&s->rmu);
}

/* One read query on a pooled connection (reconnected first when it was lost); binary: the
 * result in binary format (bytea as bytes). */
static wtd_rc query(pg_store *s, const char *sql, int n, const char *const *params, int binary, PGresult **res,
                    wtd_err *e)
{
    rconn *r = reader_get(s);
    wtd_rc rc;
    if (!reconnect(s, &r->c)) {
        rc = conn_fail(e, r->c, "PostgreSQL is not reachable");
    } else {
        PGresult *q = PQexecParams(r->c, sql, n, NULL, params, NULL, NULL, binary);
        rc = PQresultStatus(q) == PGRES_TUPLES_OK ? WTD_OK : conn_fail(e, r->c, "store read");
        if (rc == WTD_OK) *res = q;
        else PQclear(q);
    }
    reader_put(s, r);
    return rc;
}

#define JOB_COLS "id, status, progress, message, created_ms, started_ms, finished_ms, updated_ms, attempts, " \
                 "error_code, error_path, error_message, case_sha256, hash, lease_owner"

static void row_to_job(const PGresult *r, int i, wtd_job *j)
{
    memset(j, 0, sizeof *j);
    j->id = col_ll(r, i, 0);
    j->status = col_state(r, i, 1);
    j->progress = (int)col_ll(r, i, 2);
    col_copy(r, i, 3, j->message, sizeof j->message);
    j->created_ms = col_ll(r, i, 4);
    j->started_ms = col_ll(r, i, 5);
    j->finished_ms = col_ll(r, i, 6);
    j->updated_ms = col_ll(r, i, 7);
    j->attempts = (int)col_ll(r, i, 8);
    col_copy(r, i, 9, j->error_code, sizeof j->error_code);
    col_copy(r, i, 10, j->error_path, sizeof j->error_path);
    col_copy(r, i, 11, j->error_message, sizeof j->error_message);
    col_copy(r, i, 12, j->case_sha256, sizeof j->case_sha256);
    col_copy(r, i, 13, j->hash, sizeof j->hash);
    col_copy(r, i, 14, j->owner, sizeof j->owner);
}

static wtd_rc pg_get(wtd_store *base, int64_t id, wtd_job *j, wtd_err *e)
{
    char b[24];
    const char *p[1] = {num(b, id)};
    PGresult *r;
    wtd_rc rc = query((pg_store *)base, "SELECT " JOB_COLS " FROM jobs WHERE id = $1", 1, p, 0, &r, e);
    if (rc != WTD_OK) return rc;
    if (PQntuples(r)) row_to_job(r, 0, j);
    else rc = WTD_NOTFOUND;
    PQclear(r);
    return rc;
}

/* Column col of row 0 as a malloc'd NUL-terminated copy (*out NULL for SQL NULL). */
static wtd_rc dup_col(const PGresult *r, int col, char **out, size_t *len, wtd_err *e)
{
    *out = NULL;
    if (len) *len = 0;
    if (PQgetisnull(r, 0, col)) return WTD_OK;
    size_t n = (size_t)PQgetlength(r, 0, col);
    if (!(*out = malloc(n + 1))) return wtd_fail(e, WTD_ENOMEM, "out of memory");
    memcpy(*out, PQgetvalue(r, 0, col), n);
    (*out)[n] = '\0';
    if (len) *len = n;
    return WTD_OK;
}

static wtd_rc pg_get_text(wtd_store *base, int64_t id, enum wtd_text what, char **out, size_t *len, wtd_err *e)
{
    static const char *const sql[] = {
        [WTD_TEXT_CASE] = "SELECT case_json FROM job_cases WHERE job_id = $1",
        [WTD_TEXT_RESOLVED] = "SELECT resolved_json FROM job_cases WHERE job_id = $1",
        [WTD_TEXT_RESULT] = "SELECT result_json FROM results WHERE job_id = $1",
        [WTD_TEXT_PROVENANCE] = "SELECT provenance_json FROM provenance WHERE job_id = $1"};
    char b[24];
    const char *p[1] = {num(b, id)};
    PGresult *r;
    *out = NULL;
    *len = 0;
    wtd_rc rc = query((pg_store *)base, sql[what], 1, p, 0, &r, e);
    if (rc != WTD_OK) return rc;
    rc = PQntuples(r) ? dup_col(r, 0, out, len, e) : WTD_NOTFOUND;
    PQclear(r);
    return rc;
}

static wtd_rc pg_get_provenance(wtd_store *base, int64_t id, char **job_part, char **start_part, char **resolved,
                                wtd_err *e)
{
    char b[24];
    const char *p[1] = {num(b, id)};
    PGresult *r;
    *job_part = *start_part = *resolved = NULL;
    wtd_rc rc = query((pg_store *)base,
                      "SELECT p.provenance_json, s.provenance_json, c.resolved_json FROM provenance p "
                      "LEFT JOIN job_cases c ON c.job_id = p.job_id LEFT JOIN server_starts s ON s.id = p.start_id "
                      "WHERE p.job_id = $1", 1, p, 0, &r, e);
    if (rc != WTD_OK) return rc;
    if (!PQntuples(r)) rc = WTD_NOTFOUND;
    if (rc == WTD_OK) rc = dup_col(r, 0, job_part, NULL, e);
    if (rc == WTD_OK) rc = dup_col(r, 1, start_part, NULL, e);
    if (rc == WTD_OK) rc = dup_col(r, 2, resolved, NULL, e);
    PQclear(r);
    if (rc != WTD_OK) {
        free(*job_part);
        free(*start_part);
        free(*resolved);
        *job_part = *start_part = *resolved = NULL;
    }
    return rc;
}

static wtd_rc pg_get_artifact(wtd_store *base, int64_t id, const char *name, char **body, size_t *len,
                              char media[64], wtd_err *e)
{
    char b[24];
    const char *p[2] = {num(b, id), name};
    PGresult *r;
    *body = NULL;
    *len = 0;
    /* binary results: the text column comes as its bytes, the bytea as the body itself */
    wtd_rc rc = query((pg_store *)base, "SELECT media_type, body FROM artifacts WHERE job_id = $1 AND name = $2", 2,
                      p, 1, &r, e);
    if (rc != WTD_OK) return rc;
    if (!PQntuples(r)) {
        rc = WTD_NOTFOUND;
    } else {
        snprintf(media, 64, "%.*s", PQgetlength(r, 0, 0), PQgetvalue(r, 0, 0));
        rc = dup_col(r, 1, body, len, e);
    }
    PQclear(r);
    return rc;
}

/* The jobs of a listing's result r, in order, to cb until it says stop (*n: rows walked); clears r. */
static wtd_rc walk_jobs(PGresult *r, wtd_job_fn cb, void *user, int *n)
{
    wtd_job j;
    for (int i = 0; i < PQntuples(r); i++) {
        row_to_job(r, i, &j);
        ++*n;
        if (cb(user, &j)) break;
    }
    PQclear(r);
    return WTD_OK;
}

static wtd_rc pg_list(wtd_store *base, const wtd_state *status, int64_t after, int limit, wtd_job_fn cb, void *user,
                      int *n, wtd_err *e)
{
    char a[24], l[24];
    const char *p[3] = {num(a, after), num(l, limit), status ? wtd_state_name(*status) : NULL};
    PGresult *r;
    *n = 0;
    wtd_rc rc = query((pg_store *)base,
                      status ? "SELECT " JOB_COLS " FROM jobs WHERE status = $3 AND id > $1 ORDER BY id LIMIT $2"
                             : "SELECT " JOB_COLS " FROM jobs WHERE id > $1 ORDER BY id LIMIT $2",
                      status ? 3 : 2, p, 0, &r, e);
    return rc == WTD_OK ? walk_jobs(r, cb, user, n) : rc;
}

static wtd_rc pg_counts(wtd_store *base, long counts[WTD_STATE_COUNT], wtd_err *e)
{
    PGresult *r;
    for (int i = 0; i < WTD_STATE_COUNT; i++) counts[i] = 0;
    wtd_rc rc = query((pg_store *)base, "SELECT status, count(*) FROM jobs GROUP BY status", 0, NULL, 0, &r, e);
    if (rc != WTD_OK) return rc;
    for (int i = 0; i < PQntuples(r); i++) counts[col_state(r, i, 0)] = (long)col_ll(r, i, 1);
    PQclear(r);
    return WTD_OK;
}

/* A shared store has no local queue: the node claims its work (wtd_claim_op), so this only
 * counts the accepted jobs (cb is not called). */
static wtd_rc pg_accepted(wtd_store *base, wtd_id_fn cb, void *user, long *n, wtd_err *e)
{
    PGresult *r;
    *n = 0;
    wtd_rc rc = query((pg_store *)base, "SELECT count(*) FROM jobs WHERE status = 'accepted'", 0, NULL, 0, &r, e);
    if (rc != WTD_OK) return rc;
    *n = (long)col_ll(r, 0, 0);
    PQclear(r);
    return WTD_OK;
}

/* ---- studies ---- */

static wtd_rc pg_study_get(wtd_store *base, int64_t id, wtd_study_row *row, wtd_err *e)
{
    char b[24];
    const char *p[1] = {num(b, id)};
    PGresult *r;
    memset(row, 0, sizeof *row);
    wtd_rc rc = query((pg_store *)base, "SELECT id, study_json, size, dismissed, created_ms, updated_ms, "
                                        "(SELECT count(*) FROM jobs WHERE study_id = $1) FROM studies WHERE id = $1",
                      1, p, 0, &r, e);
    if (rc != WTD_OK) return rc;
    if (!PQntuples(r)) rc = WTD_NOTFOUND;
    if (rc == WTD_OK) {
        row->id = col_ll(r, 0, 0);
        rc = dup_col(r, 1, &row->study_json, NULL, e);
        row->size = col_ll(r, 0, 2);
        row->dismissed = (int)col_ll(r, 0, 3);
        row->created_ms = col_ll(r, 0, 4);
        row->updated_ms = col_ll(r, 0, 5);
        row->expanded = col_ll(r, 0, 6);
    }
    PQclear(r);
    return rc;
}

static wtd_rc pg_study_list(wtd_store *base, int64_t after, int limit, int live_only, wtd_id_fn cb, void *user,
                            wtd_err *e)
{
    char a[24], l[24], lo[24];
    const char *p[3] = {num(a, after), num(l, limit), num(lo, live_only)};
    PGresult *r;
    wtd_rc rc = query((pg_store *)base, "SELECT id FROM studies WHERE id > $1 AND ($3 = 0 OR dismissed = 0) "
                                        "ORDER BY id LIMIT $2", 3, p, 0, &r, e);
    if (rc != WTD_OK) return rc;
    for (int i = 0; i < PQntuples(r); i++) cb(user, col_ll(r, i, 0));
    PQclear(r);
    return WTD_OK;
}

static wtd_rc pg_study_counts(wtd_store *base, int64_t id, long counts[WTD_STATE_COUNT], wtd_err *e)
{
    char b[24];
    const char *p[1] = {num(b, id)};
    PGresult *r;
    for (int i = 0; i < WTD_STATE_COUNT; i++) counts[i] = 0;
    wtd_rc rc = query((pg_store *)base, "SELECT status, count(*) FROM jobs WHERE study_id = $1 GROUP BY status", 1, p,
                      0, &r, e);
    if (rc != WTD_OK) return rc;
    for (int i = 0; i < PQntuples(r); i++) counts[col_state(r, i, 0)] = (long)col_ll(r, i, 1);
    PQclear(r);
    return WTD_OK;
}

static wtd_rc pg_study_members_page(wtd_store *base, int64_t id, int64_t from, int limit, int with_results, wtd_member_fn cb,
                                    void *user, int *n, wtd_err *e)
{
    char b[24], w[24], f[24], l[24];
    const char *p[4] = {num(b, id), num(w, with_results), num(f, from), num(l, limit)};
    PGresult *r;
    *n = 0;
    wtd_rc rc = query((pg_store *)base,
                      "SELECT j.member, j.id, j.status, CASE WHEN $2 <> 0 THEN r.result_json END, j.error_message "
                      "FROM jobs j LEFT JOIN results r ON r.job_id = j.id WHERE j.study_id = $1 AND j.member >= $3 "
                      "ORDER BY j.member LIMIT $4",
                      4, p, 0, &r, e);
    if (rc != WTD_OK) return rc;
    for (int i = 0; i < PQntuples(r); i++) {
        wtd_member_row mr = {col_ll(r, i, 0), col_ll(r, i, 1), col_state(r, i, 2),
                             PQgetisnull(r, i, 3) ? NULL : PQgetvalue(r, i, 3),
                             PQgetisnull(r, i, 4) ? NULL : PQgetvalue(r, i, 4)};
        (*n)++;
        if (cb(user, &mr)) break;
    }
    PQclear(r);
    return WTD_OK;
}

/* Every member, a page of 4096 at a time (a result of them all at once would sit in memory). */
typedef struct page_last {
    wtd_member_fn cb;
    void *user;
    int64_t last;
    int stopped;
} page_last;

static int page_row(void *user, const wtd_member_row *m)
{
    page_last *pl = user;
    pl->last = m->member;
    return pl->stopped = pl->cb(pl->user, m);
}

static wtd_rc pg_study_members(wtd_store *base, int64_t id, int with_results, wtd_member_fn cb, void *user, wtd_err *e)
{
    enum { PAGE = 4096 };
    page_last pl = {cb, user, -1, 0};
    int n = PAGE;
    wtd_rc rc = WTD_OK;
    while (rc == WTD_OK && n == PAGE && !pl.stopped) rc = pg_study_members_page(base, id, pl.last + 1, PAGE, with_results, page_row, &pl, &n, e);
    return rc;
}

/* The expansion of study id for this node: taken when free, held by this node, or its holder's
 * lease ran out; renewed while held. */
static wtd_rc pg_study_claim(wtd_store *base, int64_t id, int64_t now_ms, wtd_err *e)
{
    pg_store *s = (pg_store *)base;
    char b[24], now[24];
    const char *p[4] = {num(b, id), s->cfg.node, num(now, now_ms), s->lease_ms};
    PGresult *r;
    wtd_rc rc = query(s, "UPDATE studies SET expander = $2, expand_until_ms = $3::bigint + $4::bigint WHERE id = $1 "
                         "AND (expander IS NULL OR expander = $2 OR expand_until_ms < $3::bigint) RETURNING id",
                      4, p, 0, &r, e);
    if (rc != WTD_OK) return rc;
    int got = PQntuples(r) > 0;
    PQclear(r);
    return got ? WTD_OK : WTD_NOOP;
}

static wtd_rc pg_study_jobs(wtd_store *base, int64_t id, int64_t after, int limit, wtd_job_fn cb, void *user, int *n,
                            wtd_err *e)
{
    char a[24], l[24], b[24];
    const char *p[3] = {num(a, after), num(l, limit), num(b, id)};
    PGresult *r;
    *n = 0;
    wtd_rc rc = query((pg_store *)base, "SELECT " JOB_COLS " FROM jobs WHERE study_id = $3 AND id > $1 "
                                        "ORDER BY id LIMIT $2", 3, p, 0, &r, e);
    return rc == WTD_OK ? walk_jobs(r, cb, user, n) : rc;
}

static const wtd_store_ops pg_ops = {
    .name = "postgresql",
    .shared = 1,
    .open = pg_open,
    .recover = pg_recover,
    .close = pg_close,
    .submit = pg_submit,
    .claim = pg_claim,
    .progress = pg_progress,
    .finish = pg_finish,
    .cancel = pg_cancel,
    .requeue = pg_requeue,
    .artifact = pg_artifact,
    .probe = pg_probe,
    .server_start = pg_server_start,
    .get = pg_get,
    .get_text = pg_get_text,
    .get_provenance = pg_get_provenance,
    .get_artifact = pg_get_artifact,
    .list = pg_list,
    .counts = pg_counts,
    .accepted = pg_accepted,
    .stats = pg_stats,
    .set_listener = pg_set_listener,
    .study_write = pg_study_write,
    .study_get = pg_study_get,
    .study_list = pg_study_list,
    .study_counts = pg_study_counts,
    .study_members = pg_study_members,
    .study_members_page = pg_study_members_page,
    .study_claim = pg_study_claim,
    .study_jobs = pg_study_jobs,
};

const wtd_store_ops *const wtd_store_postgresql = &pg_ops;
