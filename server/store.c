/* store.c - the durable job store: SQLite in WAL mode, one writer thread committing write
 * operations in groups, a pool of read-only connections for everything else.
 *
 * Why one writer: SQLite allows one writer at a time anyway; giving it one thread means no
 * SQLITE_BUSY between our own connections, and lets that thread batch: it takes every
 * operation queued while the previous transaction was committing, runs them all inside one
 * BEGIN IMMEDIATE ... COMMIT, and completes them together. A submission is acknowledged
 * (201) only from its completion callback, that is after its row is durable. A job's result
 * and provenance are inserted by the same statement group that sets it to 'succeeded'.
 *
 * Checkpoints (copying the WAL back into the database, two more fsyncs with
 * synchronous=FULL) run on a thread of their own with its own connection, so that the
 * writer's group-commit cycle is the commit and its one fsync only: the writer's WAL hook
 * wakes the checkpointer once the WAL holds CKPT_FRAMES frames, and a PASSIVE checkpoint
 * never blocks the writer or the readers.
 * No seed equations: this is the service's storage.
 */
#include "store.h"

#include <pthread.h>
#include <sqlite3.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "embed.h"
#include "util.h"

const char *const wtd_status_names[5] = {"accepted", "running", "succeeded", "failed", "dismissed"};

/* ---- statements ---- */

enum {
    W_KEY_GET, W_KEY_PUT, W_HASH_GET, W_JOB_PUT, W_CASE_PUT, W_HASH_PUT, W_HASH_DEL, W_START,
    W_FINISH, W_RESULT_PUT, W_PROV_PUT, W_STATUS_GET, W_DISMISS, W_REQUEUE, W_ARTIFACT_PUT, W_PROBE,
    W_SERVER_START, W_BEGIN, W_COMMIT, W_ROLLBACK, W_COUNT
};
static const char *const w_sql[W_COUNT] = {
    [W_KEY_GET] = "SELECT fingerprint, job_id FROM idempotency_keys WHERE key = ?1",
    [W_KEY_PUT] = "INSERT INTO idempotency_keys (key, fingerprint, job_id, created_ms) "
                  "VALUES (?1, ?2, ?3, ?4)",
    /* the live job of a hash: job_hashes holds live jobs only; the key may collide */
    [W_HASH_GET] = "SELECT j.id FROM job_hashes h JOIN jobs j ON j.id = h.job_id WHERE h.k = ?1 "
                   "AND j.hash = ?2 AND j.status IN ('accepted', 'running', 'succeeded')",
    [W_JOB_PUT] = "INSERT INTO jobs (case_sha256, hash, solver_version, created_ms, updated_ms) "
                  "VALUES (?1, ?2, ?3, ?4, ?4)",
    [W_CASE_PUT] = "INSERT INTO job_cases (job_id, case_json, resolved_json) VALUES (?1, ?2, ?3)",
    [W_HASH_PUT] = "INSERT INTO job_hashes (k, job_id) VALUES (?1, ?2)",
    /* a job that failed or was dismissed names its case no more */
    [W_HASH_DEL] = "DELETE FROM job_hashes WHERE job_id = ?1 "
                   "AND k = wtd_hash_key((SELECT hash FROM jobs WHERE id = ?1))",
    [W_START] = "UPDATE jobs SET status = 'running', progress = 0, message = '', started_ms = ?2, "
                "updated_ms = ?2, attempts = attempts + 1 WHERE id = ?1 AND status = 'accepted'",
    /* from 'accepted' too: a worker records 'running' only for a job still running after
     * a short delay (jobs.c); started_ms and attempts then come with the final status */
    [W_FINISH] = "UPDATE jobs SET status = ?2, progress = ?3, message = ?4, finished_ms = ?5, "
                 "updated_ms = ?5, error_code = ?6, error_path = ?7, error_message = ?8, "
                 "started_ms = CASE WHEN status = 'accepted' THEN ?9 ELSE started_ms END, "
                 "attempts = attempts + (status = 'accepted') "
                 "WHERE id = ?1 AND status IN ('accepted', 'running')",
    [W_RESULT_PUT] = "INSERT INTO results (job_id, result_json, created_ms) VALUES (?1, ?2, ?3)",
    [W_PROV_PUT] = "INSERT OR REPLACE INTO provenance (job_id, provenance_json, start_id) VALUES (?1, ?2, ?3)",
    [W_STATUS_GET] = "SELECT status FROM jobs WHERE id = ?1",
    [W_DISMISS] = "UPDATE jobs SET status = 'dismissed', message = 'dismissed by request', "
                  "finished_ms = ?2, updated_ms = ?2 WHERE id = ?1 "
                  "AND status IN ('accepted', 'running')",
    [W_REQUEUE] = "UPDATE jobs SET status = 'accepted', progress = 0, started_ms = NULL, "
                  "message = 'requeued at shutdown', updated_ms = ?2 "
                  "WHERE id = ?1 AND status = 'running'",
    [W_ARTIFACT_PUT] = "INSERT OR IGNORE INTO artifacts (job_id, name, media_type, body, created_ms) "
                       "VALUES (?1, ?2, ?3, ?4, ?5)",
    [W_PROBE] = "INSERT OR REPLACE INTO meta (key, value) VALUES ('probe', ?1)",
    [W_SERVER_START] = "INSERT INTO server_starts (started_ms, provenance_json) VALUES (?1, ?2)",
    [W_BEGIN] = "BEGIN IMMEDIATE",
    [W_COMMIT] = "COMMIT",
    [W_ROLLBACK] = "ROLLBACK",
};

enum { R_JOB, R_CASE, R_RESOLVED, R_RESULT, R_PROV, R_ARTIFACT, R_LIST, R_LIST_STATUS, R_COUNTS,
       R_ACCEPTED, R_PROV_PARTS, R_COUNT };
#define JOB_COLS "id, status, progress, message, created_ms, started_ms, finished_ms, updated_ms, " \
                 "attempts, error_code, error_path, error_message, case_sha256, hash"
static const char *const r_sql[R_COUNT] = {
    [R_JOB] = "SELECT " JOB_COLS " FROM jobs WHERE id = ?1",
    [R_CASE] = "SELECT case_json FROM job_cases WHERE job_id = ?1",
    [R_RESOLVED] = "SELECT resolved_json FROM job_cases WHERE job_id = ?1",
    [R_RESULT] = "SELECT result_json FROM results WHERE job_id = ?1",
    [R_PROV] = "SELECT provenance_json FROM provenance WHERE job_id = ?1",
    [R_ARTIFACT] = "SELECT media_type, body FROM artifacts WHERE job_id = ?1 AND name = ?2",
    [R_LIST] = "SELECT " JOB_COLS " FROM jobs WHERE id > ?1 ORDER BY id LIMIT ?2",
    [R_LIST_STATUS] = "SELECT " JOB_COLS " FROM jobs WHERE status = ?3 AND id > ?1 ORDER BY id LIMIT ?2",
    [R_COUNTS] = "SELECT status, count(*) FROM jobs GROUP BY status",
    [R_ACCEPTED] = "SELECT id FROM jobs WHERE status = 'accepted' ORDER BY id",
    [R_PROV_PARTS] = "SELECT p.provenance_json, p.start_id, s.provenance_json, c.resolved_json "
                     "FROM provenance p LEFT JOIN job_cases c ON c.job_id = p.job_id "
                     "LEFT JOIN server_starts s ON s.id = p.start_id WHERE p.job_id = ?1",
};

typedef struct reader {
    sqlite3 *db;
    sqlite3_stmt *st[R_COUNT];
    struct reader *next;
} reader;

/* WAL frames (pages) written that start a checkpoint; WAL size at which the writer itself
 * finishes the copy between two transactions, so that the next one starts the WAL anew (a
 * checkpoint running beside a stream of transactions never catches up by itself). The
 * restart size (8000 frames of 4 KiB pages, about 33 MB) stays below journal_size_limit
 * (64 MiB), so a restart overwrites the WAL in place: a WAL grown past the limit is truncated
 * at every restart, and that truncation (freeing tens of MB, then fsync) stalled the next
 * commit by 40-60 ms, the POST p99. */
enum { CKPT_FRAMES = 1000, RESTART_FRAMES = 8000 };

struct wtd_store {
    wtd_store_config cfg;
    sqlite3 *w;
    sqlite3 *ck;       /* the checkpointer's connection */
    pthread_t ckpt;
    int ckpt_started, ckpt_wanted;
    int ckpt_mark;     /* WAL size at the last wake-up (writer thread only) */
    int wal_frames;    /* WAL size after the last commit (writer thread only) */
    int ckpt_running;  /* the checkpointer is copying (guarded by mu) */
    pthread_cond_t ckpt_cv;
    long checkpoints;
    sqlite3_stmt *ws[W_COUNT];
    int version;
    pthread_t writer;
    pthread_mutex_t mu;
    pthread_cond_t have_work, room, done_cv;
    wtd_op *head, *tail;
    int pending, stopping, writable;
    long commits, ops;
    double apply_s, commit_s; /* writer time in the statements and in COMMIT (with its fsync) */
    int64_t start_id; /* row of server_starts recorded by this process, 0 for none */
    /* reader pool */
    pthread_mutex_t rmu;
    pthread_cond_t rfree;
    reader *free_readers;
    reader *all;
    int nreaders;
};

void wtd_store_config_default(wtd_store_config *c)
{
    c->path = "var/wt.db";
    c->sync_full = 1;
    c->readers = 8;
    c->batch_max = 1024;
    c->pending_max = 8192;
}

static int fail(char *err, size_t errsz, sqlite3 *db, const char *what)
{
    snprintf(err, errsz, "%s: %s", what, db ? sqlite3_errmsg(db) : "out of memory");
    return -1;
}

static int exec_sql(sqlite3 *db, const char *sql, char *err, size_t errsz, const char *what)
{
    char *msg = NULL;
    if (sqlite3_exec(db, sql, NULL, NULL, &msg) != SQLITE_OK) {
        snprintf(err, errsz, "%s: %s", what, msg ? msg : sqlite3_errmsg(db));
        sqlite3_free(msg);
        return -1;
    }
    return 0;
}

/* Version a migration file produces: 1 for schema/store.sql, NNNN for
 * schema/migrations/NNNN_*.sql, 0 for any other embedded file. */
static int migration_version(const char *name)
{
    if (strcmp(name, "schema/store.sql") == 0) return 1;
    const char *pre = "schema/migrations/";
    size_t n = strlen(pre), l = strlen(name);
    if (strncmp(name, pre, n) != 0 || l < n + 5 || strcmp(name + l - 4, ".sql") != 0) return 0;
    int v = 0;
    for (const char *p = name + n; *p >= '0' && *p <= '9'; p++) v = v * 10 + (*p - '0');
    return v;
}

/* Applies, each in its own transaction, every embedded migration above user_version, in
 * version order. */
static int migrate(sqlite3 *db, int *version, char *err, size_t errsz)
{
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &st, NULL) != SQLITE_OK)
        return fail(err, errsz, db, "user_version");
    int have = sqlite3_step(st) == SQLITE_ROW ? sqlite3_column_int(st, 0) : 0;
    sqlite3_finalize(st);
    int newest = 0;
    for (const wtd_embedded *e = wtd_embedded_files; e->name; e++)
        if (migration_version(e->name) > newest) newest = migration_version(e->name);
    if (have > newest) {
        snprintf(err, errsz, "the database has schema version %d, newer than this wtd knows (%d)", have, newest);
        return -1;
    }
    for (;;) {
        const wtd_embedded *next = NULL;
        int nv = 0;
        for (const wtd_embedded *e = wtd_embedded_files; e->name; e++) {
            int v = migration_version(e->name);
            if (v > have && (!next || v < nv)) next = e, nv = v;
        }
        if (!next) break;
        if (nv != have + 1) {
            snprintf(err, errsz, "migration %d missing (database at version %d, next file %s)",
                     have + 1, have, next->name);
            return -1;
        }
        char pragma[64];
        snprintf(pragma, sizeof pragma, "PRAGMA user_version = %d", nv);
        if (exec_sql(db, "BEGIN IMMEDIATE", err, errsz, next->name) ||
            exec_sql(db, next->data, err, errsz, next->name) ||
            exec_sql(db, pragma, err, errsz, next->name) ||
            exec_sql(db, "COMMIT", err, errsz, next->name)) {
            sqlite3_exec(db, "ROLLBACK", NULL, NULL, NULL);
            return -1;
        }
        have = nv;
    }
    *version = have;
    return 0;
}

static void *writer_main(void *arg);

/* 64-bit FNV-1a of a text: the key of job_hashes (schema/migrations/0002_compact_writes.sql). */
static sqlite3_int64 hash_key(const char *t, size_t n)
{
    uint64_t h = 14695981039346656037u;
    for (size_t i = 0; i < n; i++) h = (h ^ (unsigned char)t[i]) * 1099511628211u;
    return (sqlite3_int64)h;
}

/* SQL function wtd_hash_key(text) for the migration and the statements above. */
static void sql_hash_key(sqlite3_context *ctx, int argc, sqlite3_value **argv)
{
    const unsigned char *t = sqlite3_value_text(argv[0]);
    if (!t) {
        sqlite3_result_null(ctx);
        return;
    }
    sqlite3_result_int64(ctx, hash_key((const char *)t, (size_t)sqlite3_value_bytes(argv[0])));
}

/* The writer's WAL hook (writer thread, after each commit; frames is the size of the WAL):
 * wakes the checkpointer each time CKPT_FRAMES more frames were written since it last did
 * (the WAL starts again from its beginning once a checkpoint has copied all of it). */
static int wal_hook(void *arg, sqlite3 *db, const char *name, int frames)
{
    wtd_store *s = arg;
    s->wal_frames = frames;
    if (frames < s->ckpt_mark) s->ckpt_mark = 0; /* the WAL was restarted */
    if (frames - s->ckpt_mark >= CKPT_FRAMES) {
        s->ckpt_mark = frames;
        pthread_mutex_lock(&s->mu);
        s->ckpt_wanted = 1;
        pthread_cond_signal(&s->ckpt_cv);
        pthread_mutex_unlock(&s->mu);
    }
    return SQLITE_OK;
}

/* PASSIVE checkpoints when the writer asks for one (and once a second), until stop. */
static void *ckpt_main(void *arg)
{
    wtd_store *s = arg;
    wtd_thread_name("wtd-checkpoint");
    pthread_mutex_lock(&s->mu);
    while (!s->stopping) {
        if (!s->ckpt_wanted) {
            struct timespec ts;
            clock_gettime(CLOCK_REALTIME, &ts);
            ts.tv_sec += 1;
            pthread_cond_timedwait(&s->ckpt_cv, &s->mu, &ts);
            if (s->stopping) break;
        }
        s->ckpt_wanted = 0;
        s->ckpt_running = 1;
        pthread_mutex_unlock(&s->mu);
        int log = 0, done = 0;
        int rc = sqlite3_wal_checkpoint_v2(s->ck, NULL, SQLITE_CHECKPOINT_PASSIVE, &log, &done);
        if (rc != SQLITE_OK && rc != SQLITE_BUSY)
            fprintf(stderr, "wtd: store: checkpoint failed: %s\n", sqlite3_errmsg(s->ck));
        pthread_mutex_lock(&s->mu);
        s->ckpt_running = 0;
        s->checkpoints++;
    }
    pthread_mutex_unlock(&s->mu);
    return NULL;
}

static void reader_free(reader *r)
{
    if (!r) return;
    for (int i = 0; i < R_COUNT; i++) sqlite3_finalize(r->st[i]);
    sqlite3_close(r->db);
    free(r);
}

static reader *reader_open(const char *path, char *err, size_t errsz)
{
    reader *r = calloc(1, sizeof *r);
    if (!r) {
        fail(err, errsz, NULL, "reader");
        return NULL;
    }
    if (sqlite3_open_v2(path, &r->db, SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX, NULL) != SQLITE_OK) {
        fail(err, errsz, r->db, "open read-only");
        reader_free(r);
        return NULL;
    }
    sqlite3_busy_timeout(r->db, 5000);
    sqlite3_exec(r->db, "PRAGMA cache_size = -1024", NULL, NULL, NULL);
    for (int i = 0; i < R_COUNT; i++) {
        if (sqlite3_prepare_v3(r->db, r_sql[i], -1, SQLITE_PREPARE_PERSISTENT, &r->st[i], NULL) != SQLITE_OK) {
            fail(err, errsz, r->db, r_sql[i]);
            reader_free(r);
            return NULL;
        }
    }
    return r;
}

/* Closes the checkpointer's connection, the pooled readers and the writer with its statements
 * (the threads using them have stopped). */
static void close_connections(wtd_store *s)
{
    sqlite3_close(s->ck);
    while (s->free_readers) {
        reader *r = s->free_readers;
        s->free_readers = r->next;
        reader_free(r);
    }
    for (int i = 0; i < W_COUNT; i++) sqlite3_finalize(s->ws[i]);
    sqlite3_close(s->w);
}

int wtd_store_open(const wtd_store_config *cfg, wtd_store **out, int *requeued, char *err,
                   size_t errsz)
{
    *out = NULL;
    if (requeued) *requeued = 0;
    wtd_store *s = calloc(1, sizeof *s);
    if (!s) return fail(err, errsz, NULL, "store");
    s->cfg = *cfg;
    if (s->cfg.readers < 1) s->cfg.readers = 1;
    if (s->cfg.batch_max < 1) s->cfg.batch_max = 1;
    if (s->cfg.pending_max < 1) s->cfg.pending_max = 1;
    s->writable = 1;
    pthread_mutex_init(&s->mu, NULL);
    pthread_cond_init(&s->have_work, NULL);
    pthread_cond_init(&s->room, NULL);
    pthread_cond_init(&s->done_cv, NULL);
    pthread_cond_init(&s->ckpt_cv, NULL);
    pthread_mutex_init(&s->rmu, NULL);
    pthread_cond_init(&s->rfree, NULL);

    if (sqlite3_open_v2(cfg->path, &s->w, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX,
                        NULL) != SQLITE_OK) {
        fail(err, errsz, s->w, cfg->path);
        goto bad;
    }
    sqlite3_busy_timeout(s->w, 5000);
    sqlite3_extended_result_codes(s->w, 1);
    if (sqlite3_create_function(s->w, "wtd_hash_key", 1, SQLITE_UTF8 | SQLITE_DETERMINISTIC, NULL, sql_hash_key,
                                NULL, NULL) != SQLITE_OK) {
        fail(err, errsz, s->w, "wtd_hash_key");
        goto bad;
    }
    char pragmas[256];
    snprintf(pragmas, sizeof pragmas,
             "PRAGMA journal_mode = WAL; PRAGMA synchronous = %s; PRAGMA foreign_keys = ON; "
             "PRAGMA cache_size = -4096; PRAGMA journal_size_limit = 67108864;",
             cfg->sync_full ? "FULL" : "NORMAL");
    if (exec_sql(s->w, pragmas, err, errsz, "pragmas")) goto bad;
    if (migrate(s->w, &s->version, err, errsz)) goto bad;
    {
        char e2[256];
        if (exec_sql(s->w, "UPDATE jobs SET status = 'accepted', progress = 0, started_ms = NULL, "
                           "message = 'requeued at start: the previous run of wtd stopped while it ran' "
                           "WHERE status = 'running'",
                     e2, sizeof e2, "requeue")) {
            snprintf(err, errsz, "%s", e2);
            goto bad;
        }
        if (requeued) *requeued = sqlite3_changes(s->w);
    }
    for (int i = 0; i < W_COUNT; i++) {
        if (sqlite3_prepare_v3(s->w, w_sql[i], -1, SQLITE_PREPARE_PERSISTENT, &s->ws[i], NULL) != SQLITE_OK) {
            fail(err, errsz, s->w, w_sql[i]);
            goto bad;
        }
    }
    /* from here on the checkpointer does the checkpoints (the hook replaces autocheckpoint) */
    if (sqlite3_open_v2(cfg->path, &s->ck, SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX, NULL) != SQLITE_OK) {
        fail(err, errsz, s->ck, "open the checkpointer's connection");
        goto bad;
    }
    snprintf(pragmas, sizeof pragmas, "PRAGMA synchronous = %s; PRAGMA cache_size = -512;",
             cfg->sync_full ? "FULL" : "NORMAL");
    if (exec_sql(s->ck, pragmas, err, errsz, "checkpointer pragmas")) goto bad;
    sqlite3_wal_hook(s->w, wal_hook, s);
    for (int i = 0; i < s->cfg.readers; i++) {
        reader *r = reader_open(cfg->path, err, errsz);
        if (!r) goto bad;
        r->next = s->free_readers;
        s->free_readers = r;
        s->nreaders++;
    }
    if (pthread_create(&s->ckpt, NULL, ckpt_main, s) != 0) {
        snprintf(err, errsz, "cannot start the checkpointer thread");
        goto bad;
    }
    s->ckpt_started = 1;
    if (pthread_create(&s->writer, NULL, writer_main, s) != 0) {
        snprintf(err, errsz, "cannot start the writer thread");
        goto bad;
    }
    *out = s;
    return 0;
bad:
    if (s->ckpt_started) {
        pthread_mutex_lock(&s->mu);
        s->stopping = 1;
        pthread_cond_broadcast(&s->ckpt_cv);
        pthread_mutex_unlock(&s->mu);
        pthread_join(s->ckpt, NULL);
    }
    close_connections(s);
    free(s);
    return -1;
}

void wtd_store_close(wtd_store *s)
{
    if (!s) return;
    pthread_mutex_lock(&s->mu);
    s->stopping = 1;
    pthread_cond_broadcast(&s->have_work);
    pthread_mutex_unlock(&s->mu);
    pthread_join(s->writer, NULL);
    pthread_mutex_lock(&s->mu);
    pthread_cond_broadcast(&s->ckpt_cv);
    pthread_mutex_unlock(&s->mu);
    pthread_join(s->ckpt, NULL);
    close_connections(s);
    pthread_mutex_destroy(&s->mu);
    pthread_cond_destroy(&s->have_work);
    pthread_cond_destroy(&s->room);
    pthread_cond_destroy(&s->done_cv);
    pthread_cond_destroy(&s->ckpt_cv);
    pthread_mutex_destroy(&s->rmu);
    pthread_cond_destroy(&s->rfree);
    free(s);
}

int wtd_store_writable(wtd_store *s)
{
    pthread_mutex_lock(&s->mu);
    int w = s->writable;
    pthread_mutex_unlock(&s->mu);
    return w;
}

int wtd_store_version(wtd_store *s) { return s->version; }

void wtd_store_stats(wtd_store *s, long *transactions, long *ops)
{
    pthread_mutex_lock(&s->mu);
    *transactions = s->commits;
    *ops = s->ops;
    pthread_mutex_unlock(&s->mu);
}

void wtd_store_timing(wtd_store *s, double *apply_s, double *commit_s, long *checkpoints)
{
    pthread_mutex_lock(&s->mu);
    *apply_s = s->apply_s;
    *commit_s = s->commit_s;
    *checkpoints = s->checkpoints;
    pthread_mutex_unlock(&s->mu);
}

int wtd_store_pending(wtd_store *s)
{
    pthread_mutex_lock(&s->mu);
    int n = s->pending;
    pthread_mutex_unlock(&s->mu);
    return n;
}

/* ---- the writer ---- */

static void bind_text(sqlite3_stmt *st, int i, const char *v)
{
    if (v) sqlite3_bind_text(st, i, v, -1, SQLITE_STATIC);
    else sqlite3_bind_null(st, i);
}

/* Steps a bound statement to completion and resets it. Returns the SQLite code of the step
 * (SQLITE_DONE or SQLITE_ROW for success). */
static int run_stmt(sqlite3_stmt *st)
{
    int rc = sqlite3_step(st);
    if (rc == SQLITE_ROW) rc = SQLITE_ROW;
    sqlite3_reset(st);
    sqlite3_clear_bindings(st);
    return rc;
}

static int ok_rc(int rc) { return rc == SQLITE_DONE || rc == SQLITE_ROW; }

/* Current status of job id into buf (12 bytes); 0 found, 1 no such job, -1 error. */
static int status_of(wtd_store *s, int64_t id, char buf[12])
{
    sqlite3_stmt *st = s->ws[W_STATUS_GET];
    sqlite3_bind_int64(st, 1, id);
    int rc = sqlite3_step(st), r;
    if (rc == SQLITE_ROW) {
        snprintf(buf, 12, "%s", (const char *)sqlite3_column_text(st, 0));
        r = 0;
    } else {
        buf[0] = '\0';
        r = rc == SQLITE_DONE ? 1 : -1;
    }
    sqlite3_reset(st);
    sqlite3_clear_bindings(st);
    return r;
}

/* Applies one operation inside the open transaction. Returns 0, or -1 when the store failed
 * (the whole group is then rolled back). */
static int apply(wtd_store *s, wtd_op *op)
{
    sqlite3_stmt *st;
    int rc;
    op->rc = WTD_RC_OK;
    switch (op->kind) {
    case WTD_OP_SUBMIT:
        if (op->idem_key) {
            st = s->ws[W_KEY_GET];
            bind_text(st, 1, op->idem_key);
            rc = sqlite3_step(st);
            if (rc == SQLITE_ROW) {
                int same = strcmp((const char *)sqlite3_column_text(st, 0), op->idem_fp) == 0;
                op->job_id = sqlite3_column_int64(st, 1);
                op->rc = same ? WTD_RC_KEY_REPLAY : WTD_RC_KEY_MISMATCH;
            }
            sqlite3_reset(st);
            sqlite3_clear_bindings(st);
            if (!ok_rc(rc)) return -1;
            if (op->rc != WTD_RC_OK) return 0;
        }
        st = s->ws[W_HASH_GET];
        sqlite3_int64 k = hash_key(op->hash, strlen(op->hash));
        sqlite3_bind_int64(st, 1, k);
        bind_text(st, 2, op->hash);
        rc = sqlite3_step(st);
        if (rc == SQLITE_ROW) {
            op->job_id = sqlite3_column_int64(st, 0);
            op->rc = WTD_RC_EXISTING;
        }
        sqlite3_reset(st);
        sqlite3_clear_bindings(st);
        if (!ok_rc(rc)) return -1;
        if (op->rc == WTD_RC_OK) {
            st = s->ws[W_JOB_PUT];
            bind_text(st, 1, op->case_sha256);
            bind_text(st, 2, op->hash);
            bind_text(st, 3, op->solver_version);
            sqlite3_bind_int64(st, 4, op->now_ms);
            if (run_stmt(st) != SQLITE_DONE) return -1;
            op->job_id = sqlite3_last_insert_rowid(s->w);
            st = s->ws[W_CASE_PUT];
            sqlite3_bind_int64(st, 1, op->job_id);
            sqlite3_bind_text(st, 2, op->case_json, (int)op->case_len, SQLITE_STATIC);
            bind_text(st, 3, op->resolved_json);
            if (run_stmt(st) != SQLITE_DONE) return -1;
            st = s->ws[W_HASH_PUT];
            sqlite3_bind_int64(st, 1, k);
            sqlite3_bind_int64(st, 2, op->job_id);
            if (run_stmt(st) != SQLITE_DONE) return -1;
        }
        if (op->idem_key) {
            st = s->ws[W_KEY_PUT];
            bind_text(st, 1, op->idem_key);
            bind_text(st, 2, op->idem_fp);
            sqlite3_bind_int64(st, 3, op->job_id);
            sqlite3_bind_int64(st, 4, op->now_ms);
            if (run_stmt(st) != SQLITE_DONE) return -1;
        }
        return 0;
    case WTD_OP_START:
    case WTD_OP_FINISH:
    case WTD_OP_DISMISS:
    case WTD_OP_REQUEUE: {
        /* DISMISS reports the status it found; the others read it only when they change
         * nothing (below), which keeps a job's writes to its UPDATE and INSERTs */
        op->prev_status[0] = '\0';
        if (op->kind == WTD_OP_DISMISS) {
            int f = status_of(s, op->job_id, op->prev_status);
            if (f < 0) return -1;
            if (f > 0) {
                op->rc = WTD_RC_NOTFOUND;
                return 0;
            }
        }
        int which = op->kind == WTD_OP_START    ? W_START
                    : op->kind == WTD_OP_FINISH ? W_FINISH
                    : op->kind == WTD_OP_DISMISS ? W_DISMISS
                                                 : W_REQUEUE;
        st = s->ws[which];
        sqlite3_bind_int64(st, 1, op->job_id);
        if (op->kind == WTD_OP_FINISH) {
            bind_text(st, 2, op->status);
            sqlite3_bind_int(st, 3, op->progress);
            bind_text(st, 4, op->message ? op->message : "");
            sqlite3_bind_int64(st, 5, op->now_ms);
            bind_text(st, 6, op->error_code);
            bind_text(st, 7, op->error_path);
            bind_text(st, 8, op->error_message);
            sqlite3_bind_int64(st, 9, op->started_ms > 0 ? op->started_ms : op->now_ms);
        } else {
            sqlite3_bind_int64(st, 2, op->now_ms);
        }
        if (run_stmt(st) != SQLITE_DONE) return -1;
        if (sqlite3_changes(s->w) == 0) {
            if (op->kind != WTD_OP_DISMISS) {
                int f = status_of(s, op->job_id, op->prev_status);
                if (f < 0) return -1;
                op->rc = f > 0 ? WTD_RC_NOTFOUND : WTD_RC_NOOP;
                return 0;
            }
            op->rc = WTD_RC_NOOP;
            return 0;
        }
        if (op->kind == WTD_OP_FINISH && op->result_json && strcmp(op->status, "succeeded") == 0) {
            st = s->ws[W_RESULT_PUT];
            sqlite3_bind_int64(st, 1, op->job_id);
            bind_text(st, 2, op->result_json);
            sqlite3_bind_int64(st, 3, op->now_ms);
            if (run_stmt(st) != SQLITE_DONE) return -1;
        }
        if (op->kind == WTD_OP_DISMISS ||
            (op->kind == WTD_OP_FINISH && op->status && strcmp(op->status, "succeeded") != 0)) {
            st = s->ws[W_HASH_DEL];
            sqlite3_bind_int64(st, 1, op->job_id);
            if (run_stmt(st) != SQLITE_DONE) return -1;
        }
        if (op->kind == WTD_OP_FINISH && op->provenance_json) {
            st = s->ws[W_PROV_PUT];
            sqlite3_bind_int64(st, 1, op->job_id);
            bind_text(st, 2, op->provenance_json);
            if (s->start_id > 0) sqlite3_bind_int64(st, 3, s->start_id);
            else sqlite3_bind_null(st, 3);
            if (run_stmt(st) != SQLITE_DONE) return -1;
        }
        return 0;
    }
    case WTD_OP_ARTIFACT:
        st = s->ws[W_ARTIFACT_PUT];
        sqlite3_bind_int64(st, 1, op->job_id);
        bind_text(st, 2, op->name);
        bind_text(st, 3, op->media_type);
        sqlite3_bind_blob(st, 4, op->body, (int)op->body_len, SQLITE_STATIC);
        sqlite3_bind_int64(st, 5, op->now_ms);
        rc = run_stmt(st);
        if (rc == SQLITE_CONSTRAINT_FOREIGNKEY) {
            op->rc = WTD_RC_NOTFOUND;
            return 0;
        }
        return rc == SQLITE_DONE ? 0 : -1;
    case WTD_OP_PROBE:
        st = s->ws[W_PROBE];
        sqlite3_bind_int64(st, 1, op->now_ms);
        return run_stmt(st) == SQLITE_DONE ? 0 : -1;
    case WTD_OP_SERVER_START:
        st = s->ws[W_SERVER_START];
        sqlite3_bind_int64(st, 1, op->now_ms);
        bind_text(st, 2, op->provenance_json);
        if (run_stmt(st) != SQLITE_DONE) return -1;
        op->job_id = sqlite3_last_insert_rowid(s->w);
        s->start_id = op->job_id; /* writer thread only: later FINISHes name it */
        return 0;
    }
    return -1;
}

static void complete_all(wtd_store *s, wtd_op *list, int failed)
{
    int n = 0;
    for (wtd_op *op = list; op; op = op->next) n++;
    pthread_mutex_lock(&s->mu);
    s->commits++;
    s->ops += n;
    pthread_mutex_unlock(&s->mu);
    while (list) {
        wtd_op *next = list->next;
        if (failed) list->rc = WTD_RC_ERROR;
        wtd_op_done_fn done = list->done;
        if (done) done(list); /* may free list */
        list = next;
    }
    pthread_mutex_lock(&s->mu);
    s->pending -= n;
    s->writable = !failed;
    pthread_cond_broadcast(&s->room);
    pthread_mutex_unlock(&s->mu);
}

static void *writer_main(void *arg)
{
    wtd_store *s = arg;
    wtd_thread_name("wtd-writer");
    for (;;) {
        pthread_mutex_lock(&s->mu);
        while (!s->head && !s->stopping) pthread_cond_wait(&s->have_work, &s->mu);
        if (!s->head) {
            pthread_mutex_unlock(&s->mu);
            break;
        }
        /* take up to batch_max operations */
        wtd_op *batch = s->head, *last = s->head;
        int n = 1;
        while (last->next && n < s->cfg.batch_max) last = last->next, n++;
        s->head = last->next;
        if (!s->head) s->tail = NULL;
        last->next = NULL;
        pthread_mutex_unlock(&s->mu);

        double t0 = wtd_mono_s();
        int failed = run_stmt(s->ws[W_BEGIN]) != SQLITE_DONE;
        for (wtd_op *op = batch; op && !failed; op = op->next)
            if (apply(s, op) != 0) failed = 1;
        double t1 = wtd_mono_s();
        if (!failed && run_stmt(s->ws[W_COMMIT]) != SQLITE_DONE) failed = 1;
        double t2 = wtd_mono_s();
        pthread_mutex_lock(&s->mu);
        s->apply_s += t1 - t0;
        s->commit_s += t2 - t1;
        pthread_mutex_unlock(&s->mu);
        if (failed && !sqlite3_get_autocommit(s->w)) run_stmt(s->ws[W_ROLLBACK]);
        if (failed) fprintf(stderr, "wtd: store: transaction failed: %s\n", sqlite3_errmsg(s->w));
        complete_all(s, batch, failed);
        if (s->wal_frames >= RESTART_FRAMES) {
            pthread_mutex_lock(&s->mu);
            int busy = s->ckpt_running;
            pthread_mutex_unlock(&s->mu);
            if (!busy) { /* copies what the checkpointer has not: the frames of the last few commits */
                sqlite3_wal_checkpoint_v2(s->w, NULL, SQLITE_CHECKPOINT_PASSIVE, NULL, NULL);
                s->wal_frames = 0;
            }
        }
    }
    return NULL;
}

void wtd_store_post(wtd_store *s, wtd_op *op)
{
    op->next = NULL;
    op->complete = 0;
    pthread_mutex_lock(&s->mu);
    while (s->pending >= s->cfg.pending_max && !s->stopping) pthread_cond_wait(&s->room, &s->mu);
    if (s->tail) s->tail->next = op;
    else s->head = op;
    s->tail = op;
    s->pending++;
    pthread_cond_signal(&s->have_work);
    pthread_mutex_unlock(&s->mu);
}

typedef struct waiter {
    wtd_store *s;
    int done;
} waiter;

static void exec_done(wtd_op *op)
{
    waiter *w = op->user;
    pthread_mutex_lock(&w->s->mu);
    w->done = 1;
    pthread_cond_broadcast(&w->s->done_cv);
    pthread_mutex_unlock(&w->s->mu);
}

enum wtd_op_rc wtd_store_exec(wtd_store *s, wtd_op *op)
{
    waiter w = {s, 0};
    op->done = exec_done;
    /* w outlives the operation: this function waits below until exec_done has run */
    // cppcheck-suppress autoVariables
    op->user = &w;
    wtd_store_post(s, op);
    pthread_mutex_lock(&s->mu);
    while (!w.done) pthread_cond_wait(&s->done_cv, &s->mu);
    pthread_mutex_unlock(&s->mu);
    return op->rc;
}

/* ---- readers ---- */

static reader *reader_get(wtd_store *s)
{
    pthread_mutex_lock(&s->rmu);
    while (!s->free_readers) pthread_cond_wait(&s->rfree, &s->rmu);
    reader *r = s->free_readers;
    s->free_readers = r->next;
    pthread_mutex_unlock(&s->rmu);
    return r;
}

static void reader_put(wtd_store *s, reader *r)
{
    pthread_mutex_lock(&s->rmu);
    r->next = s->free_readers;
    s->free_readers = r;
    pthread_cond_signal(&s->rfree);
    pthread_mutex_unlock(&s->rmu);
}

static void copy_col(sqlite3_stmt *st, int i, char *dst, size_t n)
{
    const unsigned char *t = sqlite3_column_text(st, i);
    snprintf(dst, n, "%s", t ? (const char *)t : "");
}

static void row_to_job(sqlite3_stmt *st, wtd_job *j)
{
    j->id = sqlite3_column_int64(st, 0);
    copy_col(st, 1, j->status, sizeof j->status);
    j->progress = sqlite3_column_int(st, 2);
    copy_col(st, 3, j->message, sizeof j->message);
    j->created_ms = sqlite3_column_int64(st, 4);
    j->started_ms = sqlite3_column_int64(st, 5);
    j->finished_ms = sqlite3_column_int64(st, 6);
    j->updated_ms = sqlite3_column_int64(st, 7);
    j->attempts = sqlite3_column_int(st, 8);
    copy_col(st, 9, j->error_code, sizeof j->error_code);
    copy_col(st, 10, j->error_path, sizeof j->error_path);
    copy_col(st, 11, j->error_message, sizeof j->error_message);
    copy_col(st, 12, j->case_sha256, sizeof j->case_sha256);
    copy_col(st, 13, j->hash, sizeof j->hash);
}

int wtd_store_get_job(wtd_store *s, int64_t id, wtd_job *j)
{
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[R_JOB];
    sqlite3_bind_int64(st, 1, id);
    int rc = sqlite3_step(st), out;
    if (rc == SQLITE_ROW) {
        row_to_job(st, j);
        out = 0;
    } else {
        out = rc == SQLITE_DONE ? WTD_RC_NOTFOUND : WTD_RC_ERROR;
    }
    sqlite3_reset(st);
    reader_put(s, r);
    return out;
}

int wtd_store_get_text(wtd_store *s, int64_t id, enum wtd_text what, char **out, size_t *len)
{
    static const int which[] = {R_CASE, R_RESOLVED, R_RESULT, R_PROV};
    *out = NULL;
    *len = 0;
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[which[what]];
    sqlite3_bind_int64(st, 1, id);
    int rc = sqlite3_step(st), res;
    if (rc == SQLITE_ROW) {
        const unsigned char *t = sqlite3_column_text(st, 0);
        size_t n = (size_t)sqlite3_column_bytes(st, 0);
        *out = malloc(n + 1);
        if (*out) {
            memcpy(*out, t ? (const char *)t : "", n);
            (*out)[n] = '\0';
            *len = n;
            res = 0;
        } else {
            res = WTD_RC_ERROR;
        }
    } else {
        res = rc == SQLITE_DONE ? WTD_RC_NOTFOUND : WTD_RC_ERROR;
    }
    sqlite3_reset(st);
    reader_put(s, r);
    return res;
}

/* Copies column i of st into a malloc'd NUL-terminated string (*out NULL for SQL NULL).
 * 0, or -1 when out of memory. */
static int dup_col(sqlite3_stmt *st, int i, char **out)
{
    *out = NULL;
    if (sqlite3_column_type(st, i) == SQLITE_NULL) return 0;
    const unsigned char *t = sqlite3_column_text(st, i);
    size_t n = (size_t)sqlite3_column_bytes(st, i);
    if (!(*out = malloc(n + 1))) return -1;
    memcpy(*out, t ? (const char *)t : "", n);
    (*out)[n] = '\0';
    return 0;
}

int wtd_store_get_provenance(wtd_store *s, int64_t id, char **job_part, char **start_part, char **resolved)
{
    *job_part = *start_part = *resolved = NULL;
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[R_PROV_PARTS];
    sqlite3_bind_int64(st, 1, id);
    int rc = sqlite3_step(st), res;
    if (rc == SQLITE_ROW) {
        res = dup_col(st, 0, job_part) || dup_col(st, 2, start_part) || dup_col(st, 3, resolved) ? WTD_RC_ERROR : 0;
        if (res == 0 && !*job_part) res = WTD_RC_ERROR;
    } else {
        res = rc == SQLITE_DONE ? WTD_RC_NOTFOUND : WTD_RC_ERROR;
    }
    sqlite3_reset(st);
    reader_put(s, r);
    if (res != 0) {
        free(*job_part);
        free(*start_part);
        free(*resolved);
        *job_part = *start_part = *resolved = NULL;
    }
    return res;
}

int wtd_store_get_artifact(wtd_store *s, int64_t id, const char *name, char **body, size_t *len,
                           char media[64])
{
    *body = NULL;
    *len = 0;
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[R_ARTIFACT];
    sqlite3_bind_int64(st, 1, id);
    sqlite3_bind_text(st, 2, name, -1, SQLITE_STATIC);
    int rc = sqlite3_step(st), res;
    if (rc == SQLITE_ROW) {
        copy_col(st, 0, media, 64);
        size_t n = (size_t)sqlite3_column_bytes(st, 1);
        const void *b = sqlite3_column_blob(st, 1);
        *body = malloc(n + 1);
        if (*body) {
            if (n) memcpy(*body, b, n);
            (*body)[n] = '\0';
            *len = n;
            res = 0;
        } else {
            res = WTD_RC_ERROR;
        }
    } else {
        res = rc == SQLITE_DONE ? WTD_RC_NOTFOUND : WTD_RC_ERROR;
    }
    sqlite3_reset(st);
    sqlite3_clear_bindings(st);
    reader_put(s, r);
    return res;
}

int wtd_store_list(wtd_store *s, const char *status, int64_t after, int limit,
                   int (*cb)(void *user, const wtd_job *j), void *user)
{
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[status ? R_LIST_STATUS : R_LIST];
    sqlite3_bind_int64(st, 1, after);
    sqlite3_bind_int(st, 2, limit);
    if (status) sqlite3_bind_text(st, 3, status, -1, SQLITE_STATIC);
    int n = 0, rc;
    wtd_job j;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        row_to_job(st, &j);
        n++;
        if (cb(user, &j)) {
            rc = SQLITE_DONE;
            break;
        }
    }
    sqlite3_reset(st);
    sqlite3_clear_bindings(st);
    reader_put(s, r);
    return rc == SQLITE_DONE ? n : -1;
}

int wtd_store_counts(wtd_store *s, long counts[5])
{
    for (int i = 0; i < 5; i++) counts[i] = 0;
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[R_COUNTS];
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        const char *name = (const char *)sqlite3_column_text(st, 0);
        for (int i = 0; i < 5; i++)
            if (name && strcmp(name, wtd_status_names[i]) == 0) counts[i] = (long)sqlite3_column_int64(st, 1);
    }
    sqlite3_reset(st);
    reader_put(s, r);
    return rc == SQLITE_DONE ? 0 : -1;
}

long wtd_store_accepted(wtd_store *s, void (*cb)(void *user, int64_t id), void *user)
{
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[R_ACCEPTED];
    long n = 0;
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        cb(user, sqlite3_column_int64(st, 0));
        n++;
    }
    sqlite3_reset(st);
    reader_put(s, r);
    return rc == SQLITE_DONE ? n : -1;
}
