/* store_sqlite.c - the SQLite backend of the job store (store.h): WAL mode, one writer thread
 * committing write operations in groups, a pool of read-only connections for everything else.
 *
 * Why one writer: SQLite allows one writer at a time anyway; giving it one thread means no
 * SQLITE_BUSY between our own connections, and lets that thread batch: it takes every
 * operation queued while the previous transaction was committing, runs them all inside one
 * BEGIN IMMEDIATE ... COMMIT, and completes them together. A submission is acknowledged
 * (201) only from its completion callback, that is after its row is durable. A job's result
 * and provenance are inserted by the same statement group that sets it to 'succeeded'.
 * With synchronous=FULL one fsync of the WAL covers the whole group; NORMAL (`--sync normal`)
 * skips it: a process crash still loses nothing, a power loss may lose the last commits.
 *
 * Checkpoints (copying the WAL back into the database, two more fsyncs with
 * synchronous=FULL) run on a thread of their own with its own connection, so that the
 * writer's group-commit cycle is the commit and its one fsync only: the writer's WAL hook
 * wakes the checkpointer once the WAL holds CKPT_FRAMES frames, and a PASSIVE checkpoint
 * never blocks the writer or the readers.
 *
 * The store is not shared: one wtd owns the file, so a claim needs no lease, and recover
 * puts every 'running' job back to 'accepted'. A failed transaction (disk full, I/O error)
 * fails every operation of its group with SQLite's message, and the store answers
 * not-writable until a later transaction commits.
 * No seed equations: this is the service's storage.
 */
#include "store.h"

#include <pthread.h>
#include <sqlite3.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "embed.h"
#include "util.h"
#include "wqueue.h"

/* ---- statements ---- */

enum {
    W_KEY_GET, W_KEY_PUT, W_HASH_GET, W_JOB_PUT, W_CASE_PUT, W_HASH_PUT, W_HASH_DEL, W_START, W_CLAIM,
    W_PROGRESS,
    W_FINISH, W_RESULT_PUT, W_PROV_PUT, W_STATUS_GET, W_DISMISS, W_REQUEUE, W_ARTIFACT_PUT, W_PROBE,
    W_SERVER_START, W_JOB_STUDY, W_STUDY_FP, W_STUDY_PUT, W_STUDY_DISMISS, W_STUDY_KEY_GET, W_STUDY_KEY_PUT, W_BEGIN, W_COMMIT, W_ROLLBACK, W_COUNT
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
    [W_CLAIM] = "UPDATE jobs SET status = 'running', progress = 0, message = '', started_ms = ?1, "
                "updated_ms = ?1, attempts = attempts + 1 WHERE id IN (SELECT id FROM jobs "
                "WHERE status = 'accepted' ORDER BY id LIMIT ?2) RETURNING id, attempts",
    [W_PROGRESS] = "UPDATE jobs SET progress = ?2, message = ?3, updated_ms = ?4 "
                   "WHERE id = ?1 AND status = 'running'",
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
                  "message = ?3, updated_ms = ?2 "
                  "WHERE id = ?1 AND status = 'running'",
    [W_ARTIFACT_PUT] = "INSERT OR IGNORE INTO artifacts (job_id, name, media_type, body, created_ms) "
                       "VALUES (?1, ?2, ?3, ?4, ?5)",
    [W_PROBE] = "INSERT OR REPLACE INTO meta (key, value) VALUES ('probe', ?1)",
    [W_SERVER_START] = "INSERT INTO server_starts (started_ms, provenance_json) VALUES (?1, ?2)",
    /* studies (schema/migrations/0003_studies.sql) */
    [W_JOB_STUDY] = "UPDATE jobs SET study_id = ?2, member = ?3 WHERE id = ?1",
    [W_STUDY_FP] = "SELECT id FROM studies WHERE fingerprint = ?1 AND dismissed = 0",
    [W_STUDY_PUT] = "INSERT INTO studies (study_json, fingerprint, size, created_ms, updated_ms) VALUES (?1, ?2, ?3, ?4, ?4)",
    [W_STUDY_DISMISS] = "UPDATE studies SET dismissed = 1, updated_ms = ?2 WHERE id = ?1",
    [W_STUDY_KEY_GET] = "SELECT fingerprint, study_id FROM study_keys WHERE key = ?1",
    [W_STUDY_KEY_PUT] = "INSERT INTO study_keys (key, fingerprint, study_id, created_ms) VALUES (?1, ?2, ?3, ?4)",
    [W_BEGIN] = "BEGIN IMMEDIATE",
    [W_COMMIT] = "COMMIT",
    [W_ROLLBACK] = "ROLLBACK",
};

enum { R_JOB, R_CASE, R_RESOLVED, R_RESULT, R_PROV, R_ARTIFACT, R_LIST, R_LIST_STATUS, R_COUNTS,
       R_ACCEPTED, R_ACCEPTED_COUNT, R_PROV_PARTS, R_STUDY, R_STUDY_LIST, R_STUDY_COUNTS, R_STUDY_MEMBERS, R_STUDY_PAGE,
       R_STUDY_JOBS, R_COUNT };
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
    [R_ACCEPTED_COUNT] = "SELECT count(*) FROM jobs WHERE status = 'accepted'",
    [R_PROV_PARTS] = "SELECT p.provenance_json, p.start_id, s.provenance_json, c.resolved_json "
                     "FROM provenance p LEFT JOIN job_cases c ON c.job_id = p.job_id "
                     "LEFT JOIN server_starts s ON s.id = p.start_id WHERE p.job_id = ?1",
    [R_STUDY] = "SELECT id, study_json, size, dismissed, created_ms, updated_ms, "
                "(SELECT count(*) FROM jobs WHERE study_id = ?1) FROM studies WHERE id = ?1",
    [R_STUDY_LIST] = "SELECT id FROM studies WHERE id > ?1 AND (?3 = 0 OR dismissed = 0) ORDER BY id LIMIT ?2",
    [R_STUDY_COUNTS] = "SELECT status, count(*) FROM jobs WHERE study_id = ?1 GROUP BY status",
    [R_STUDY_PAGE] = "SELECT j.member, j.id, j.status, CASE WHEN ?2 THEN r.result_json END, j.error_message "
                     "FROM jobs j LEFT JOIN results r ON r.job_id = j.id WHERE j.study_id = ?1 AND j.member >= ?3 "
                     "ORDER BY j.member LIMIT ?4",
    [R_STUDY_MEMBERS] = "SELECT j.member, j.id, j.status, CASE WHEN ?2 THEN r.result_json END, j.error_message "
                        "FROM jobs j LEFT JOIN results r ON r.job_id = j.id WHERE j.study_id = ?1 ORDER BY j.member",
    [R_STUDY_JOBS] = "SELECT " JOB_COLS " FROM jobs WHERE study_id = ?3 AND id > ?1 ORDER BY id LIMIT ?2",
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

typedef struct sq_store {
    wtd_store base; /* first: the interface */
    wtd_store_config cfg;
    sqlite3 *w;
    sqlite3 *ck;       /* the checkpointer's connection */
    pthread_t ckpt;
    int ckpt_started, ckpt_wanted, writer_started;
    int ckpt_mark;     /* WAL size at the last wake-up (writer thread only) */
    int wal_frames;    /* WAL size after the last commit (writer thread only) */
    int ckpt_running;  /* the checkpointer is copying (guarded by mu) */
    pthread_cond_t ckpt_cv;
    long checkpoints;
    sqlite3_stmt *ws[W_COUNT];
    int version;
    pthread_t writer;
    pthread_mutex_t wmu; /* the writer connection w: the writer thread, or recover */
    wtd_wqueue q;        /* the write queue; its mutex also guards the counters and the checkpointer's flags */
    double apply_s, commit_s; /* writer time in the statements and in COMMIT (with its fsync) */
    int64_t start_id; /* row of server_starts recorded by this process, 0 for none */
    /* reader pool */
    pthread_mutex_t rmu;
    pthread_cond_t rfree;
    reader *free_readers;
    int nreaders;
} sq_store;

/* The failure code for SQLite's result code rc: full disk and I/O errors are worth a retry. */
static wtd_rc rc_of(int rc)
{
    switch (rc & 0xff) {
    case SQLITE_FULL: return WTD_EFULL;
    case SQLITE_NOMEM: return WTD_ENOMEM;
    case SQLITE_IOERR:
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
    case SQLITE_CANTOPEN: return WTD_EUNAVAILABLE;
    default: return WTD_ERROR;
    }
}

static wtd_rc fail(wtd_err *e, sqlite3 *db, const char *what)
{
    if (!db) return wtd_fail(e, WTD_ENOMEM, "%s: out of memory", what);
    return wtd_fail(e, rc_of(sqlite3_extended_errcode(db)), "%s: %s", what, sqlite3_errmsg(db));
}

static wtd_rc exec_sql(sqlite3 *db, const char *sql, wtd_err *e, const char *what)
{
    char *msg = NULL;
    int rc = sqlite3_exec(db, sql, NULL, NULL, &msg);
    if (rc != SQLITE_OK) {
        wtd_fail(e, rc_of(rc), "%s: %s", what, msg ? msg : sqlite3_errmsg(db));
        sqlite3_free(msg);
        return rc_of(rc);
    }
    return WTD_OK;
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
static wtd_rc migrate(sqlite3 *db, int *version, wtd_err *e)
{
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &st, NULL) != SQLITE_OK)
        return fail(e, db, "user_version");
    int have = sqlite3_step(st) == SQLITE_ROW ? sqlite3_column_int(st, 0) : 0;
    sqlite3_finalize(st);
    int newest = 0;
    for (const wtd_embedded *f = wtd_embedded_files; f->name; f++)
        if (migration_version(f->name) > newest) newest = migration_version(f->name);
    if (have > newest) {
        return wtd_fail(e, WTD_EINVAL, "the database has schema version %d, newer than this wtd knows (%d)",
                        have, newest);
    }
    for (;;) {
        const wtd_embedded *next = NULL;
        int nv = 0;
        for (const wtd_embedded *f = wtd_embedded_files; f->name; f++) {
            int v = migration_version(f->name);
            if (v > have && (!next || v < nv)) next = f, nv = v;
        }
        if (!next) break;
        if (nv != have + 1) {
            return wtd_fail(e, WTD_EINVAL, "migration %d missing (database at version %d, next file %s)",
                            have + 1, have, next->name);
        }
        char pragma[64];
        snprintf(pragma, sizeof pragma, "PRAGMA user_version = %d", nv);
        if (exec_sql(db, "BEGIN IMMEDIATE", e, next->name) || exec_sql(db, next->data, e, next->name) ||
            exec_sql(db, pragma, e, next->name) || exec_sql(db, "COMMIT", e, next->name)) {
            sqlite3_exec(db, "ROLLBACK", NULL, NULL, NULL);
            return e ? e->rc : WTD_ERROR;
        }
        have = nv;
    }
    *version = have;
    return WTD_OK;
}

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
    sq_store *s = arg;
    s->wal_frames = frames;
    if (frames < s->ckpt_mark) s->ckpt_mark = 0; /* the WAL was restarted */
    if (frames - s->ckpt_mark >= CKPT_FRAMES) {
        s->ckpt_mark = frames;
        pthread_mutex_lock(&s->q.mu);
        s->ckpt_wanted = 1;
        pthread_cond_signal(&s->ckpt_cv);
        pthread_mutex_unlock(&s->q.mu);
    }
    return SQLITE_OK;
}

/* PASSIVE checkpoints when the writer asks for one (and once a second), until stop. */
static void *ckpt_main(void *arg)
{
    sq_store *s = arg;
    wtd_thread_name("wtd-checkpoint");
    pthread_mutex_lock(&s->q.mu);
    while (!s->q.stopping) {
        if (!s->ckpt_wanted) {
            struct timespec ts;
            clock_gettime(CLOCK_REALTIME, &ts);
            ts.tv_sec += 1;
            pthread_cond_timedwait(&s->ckpt_cv, &s->q.mu, &ts);
            if (s->q.stopping) break;
        }
        s->ckpt_wanted = 0;
        s->ckpt_running = 1;
        pthread_mutex_unlock(&s->q.mu);
        int log = 0, done = 0;
        int rc = sqlite3_wal_checkpoint_v2(s->ck, NULL, SQLITE_CHECKPOINT_PASSIVE, &log, &done);
        if (rc != SQLITE_OK && rc != SQLITE_BUSY)
            fprintf(stderr, "wtd: store: checkpoint failed: %s\n", sqlite3_errmsg(s->ck));
        pthread_mutex_lock(&s->q.mu);
        s->ckpt_running = 0;
        s->checkpoints++;
    }
    pthread_mutex_unlock(&s->q.mu);
    return NULL;
}

static void reader_free(reader *r)
{
    if (!r) return;
    for (int i = 0; i < R_COUNT; i++) sqlite3_finalize(r->st[i]);
    sqlite3_close(r->db);
    free(r);
}

static reader *reader_open(const char *path, wtd_err *e)
{
    reader *r = calloc(1, sizeof *r);
    if (!r) {
        fail(e, NULL, "reader");
        return NULL;
    }
    if (sqlite3_open_v2(path, &r->db, SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX, NULL) != SQLITE_OK) {
        fail(e, r->db, "open read-only");
        reader_free(r);
        return NULL;
    }
    sqlite3_busy_timeout(r->db, 5000);
    sqlite3_exec(r->db, "PRAGMA cache_size = -1024", NULL, NULL, NULL);
    for (int i = 0; i < R_COUNT; i++) {
        if (sqlite3_prepare_v3(r->db, r_sql[i], -1, SQLITE_PREPARE_PERSISTENT, &r->st[i], NULL) != SQLITE_OK) {
            fail(e, r->db, r_sql[i]);
            reader_free(r);
            return NULL;
        }
    }
    return r;
}

/* Closes the checkpointer's connection, the pooled readers and the writer with its statements
 * (the threads using them have stopped). */
static void close_connections(sq_store *s)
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

static void sq_close(wtd_store *base);
static void *writer_main(void *arg);

static wtd_rc open_writer(sq_store *s, wtd_err *e)
{
    const wtd_store_config *cfg = &s->cfg;
    if (sqlite3_open_v2(cfg->path, &s->w, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX,
                        NULL) != SQLITE_OK)
        return fail(e, s->w, cfg->path);
    sqlite3_busy_timeout(s->w, 5000);
    sqlite3_extended_result_codes(s->w, 1);
    if (sqlite3_create_function(s->w, "wtd_hash_key", 1, SQLITE_UTF8 | SQLITE_DETERMINISTIC, NULL, sql_hash_key,
                                NULL, NULL) != SQLITE_OK)
        return fail(e, s->w, "wtd_hash_key");
    char pragmas[256];
    snprintf(pragmas, sizeof pragmas,
             "PRAGMA journal_mode = WAL; PRAGMA synchronous = %s; PRAGMA foreign_keys = ON; "
             "PRAGMA cache_size = -4096; PRAGMA journal_size_limit = 67108864;",
             cfg->sync_full ? "FULL" : "NORMAL");
    wtd_rc rc;
    if ((rc = exec_sql(s->w, pragmas, e, "pragmas")) != WTD_OK) return rc;
    if ((rc = migrate(s->w, &s->version, e)) != WTD_OK) return rc;
    for (int i = 0; i < W_COUNT; i++)
        if (sqlite3_prepare_v3(s->w, w_sql[i], -1, SQLITE_PREPARE_PERSISTENT, &s->ws[i], NULL) != SQLITE_OK)
            return fail(e, s->w, w_sql[i]);
    return WTD_OK;
}

/* The checkpointer's connection and the pool of readers. */
static wtd_rc open_others(sq_store *s, wtd_err *e)
{
    const wtd_store_config *cfg = &s->cfg;
    /* from here on the checkpointer does the checkpoints (the hook replaces autocheckpoint) */
    if (sqlite3_open_v2(cfg->path, &s->ck, SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX, NULL) != SQLITE_OK)
        return fail(e, s->ck, "open the checkpointer's connection");
    char pragmas[128];
    snprintf(pragmas, sizeof pragmas, "PRAGMA synchronous = %s; PRAGMA cache_size = -512;",
             cfg->sync_full ? "FULL" : "NORMAL");
    wtd_rc rc = exec_sql(s->ck, pragmas, e, "checkpointer pragmas");
    if (rc != WTD_OK) return rc;
    sqlite3_wal_hook(s->w, wal_hook, s);
    for (int i = 0; i < s->cfg.readers; i++) {
        reader *r = reader_open(cfg->path, e);
        if (!r) return e ? e->rc : WTD_ERROR;
        r->next = s->free_readers;
        s->free_readers = r;
        s->nreaders++;
    }
    return WTD_OK;
}

static wtd_rc sq_open(const wtd_store_config *cfg, wtd_store **out, wtd_err *e)
{
    *out = NULL;
    sq_store *s = calloc(1, sizeof *s);
    if (!s) return fail(e, NULL, "store");
    s->base.ops = &wtd_store_sqlite;
    s->cfg = *cfg;
    if (s->cfg.readers < 1) s->cfg.readers = 1;
    if (s->cfg.batch_max < 1) s->cfg.batch_max = 1;
    if (s->cfg.pending_max < 1) s->cfg.pending_max = 1;
    wtd_wqueue_init(&s->q, s->cfg.batch_max, s->cfg.pending_max);
    pthread_mutex_init(&s->wmu, NULL);
    pthread_cond_init(&s->ckpt_cv, NULL);
    pthread_mutex_init(&s->rmu, NULL);
    pthread_cond_init(&s->rfree, NULL);
    wtd_rc rc = open_writer(s, e);
    if (rc == WTD_OK) rc = open_others(s, e);
    if (rc == WTD_OK && pthread_create(&s->ckpt, NULL, ckpt_main, s) != 0)
        rc = wtd_fail(e, WTD_ERROR, "cannot start the checkpointer thread");
    if (rc == WTD_OK) s->ckpt_started = 1;
    if (rc == WTD_OK && pthread_create(&s->writer, NULL, writer_main, s) != 0)
        rc = wtd_fail(e, WTD_ERROR, "cannot start the writer thread");
    if (rc == WTD_OK) s->writer_started = 1;
    if (rc != WTD_OK) {
        sq_close(&s->base);
        return rc;
    }
    *out = &s->base;
    return WTD_OK;
}

/* Every job left 'running' goes back to 'accepted': this process owns the file, so a running
 * row is one a previous run of wtd stopped in. */
static wtd_rc sq_recover(wtd_store *base, long *requeued, wtd_err *e)
{
    sq_store *s = (sq_store *)base;
    *requeued = 0;
    pthread_mutex_lock(&s->wmu); /* the writer thread runs: its connection is shared under wmu */
    wtd_rc rc = exec_sql(s->w, "UPDATE jobs SET status = 'accepted', progress = 0, started_ms = NULL, "
                               "message = 'requeued at start: the previous run of wtd stopped while it ran' "
                               "WHERE status = 'running'",
                         e, "requeue at start");
    if (rc == WTD_OK) *requeued = sqlite3_changes(s->w);
    pthread_mutex_unlock(&s->wmu);
    return rc;
}

static void sq_close(wtd_store *base)
{
    sq_store *s = (sq_store *)base;
    wtd_wqueue_stop(&s->q);
    pthread_mutex_lock(&s->q.mu);
    pthread_cond_broadcast(&s->ckpt_cv);
    pthread_mutex_unlock(&s->q.mu);
    if (s->writer_started) pthread_join(s->writer, NULL);
    if (s->ckpt_started) pthread_join(s->ckpt, NULL);
    close_connections(s);
    wtd_wqueue_destroy(&s->q);
    pthread_mutex_destroy(&s->wmu);
    pthread_cond_destroy(&s->ckpt_cv);
    pthread_mutex_destroy(&s->rmu);
    pthread_cond_destroy(&s->rfree);
    free(s);
}

static void sq_stats(wtd_store *base, wtd_store_stats *out)
{
    sq_store *s = (sq_store *)base;
    memset(out, 0, sizeof *out);
    out->backend = "sqlite";
    pthread_mutex_lock(&s->q.mu);
    out->version = s->version;
    out->writable = s->q.writable;
    out->pending = s->q.pending;
    out->transactions = s->q.commits;
    out->ops = s->q.ops;
    out->apply_s = s->apply_s;
    out->commit_s = s->commit_s;
    out->checkpoints = s->checkpoints;
    pthread_mutex_unlock(&s->q.mu);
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
    sqlite3_reset(st);
    sqlite3_clear_bindings(st);
    return rc;
}

static int ok_rc(int rc) { return rc == SQLITE_DONE || rc == SQLITE_ROW; }

/* The state of a status column text (the CHECK constraint allows the five words only). */
static wtd_state state_of_text(const unsigned char *t)
{
    wtd_state st = WTD_ACCEPTED;
    wtd_state_parse((const char *)t, &st);
    return st;
}

/* Current state of job id into *out: WTD_OK, WTD_NOTFOUND, or -1 for a failed statement. */
static int status_of(sq_store *s, int64_t id, wtd_state *out)
{
    sqlite3_stmt *st = s->ws[W_STATUS_GET];
    sqlite3_bind_int64(st, 1, id);
    int rc = sqlite3_step(st), r;
    if (rc == SQLITE_ROW) {
        *out = state_of_text(sqlite3_column_text(st, 0));
        r = WTD_OK;
    } else {
        r = rc == SQLITE_DONE ? WTD_NOTFOUND : -1;
    }
    sqlite3_reset(st);
    sqlite3_clear_bindings(st);
    return r;
}

/* After an UPDATE that changed no row: WTD_NOOP with the state found, or WTD_NOTFOUND. */
static int unchanged(sq_store *s, wtd_op *op, int64_t id, wtd_state *found)
{
    int f = status_of(s, id, found);
    if (f < 0) return -1;
    op->err.rc = f == WTD_OK ? WTD_NOOP : WTD_NOTFOUND;
    return 0;
}

/* Each apply_* runs one operation inside the open transaction: 0 with op->err.rc set, or -1
 * when a statement failed (the whole group is then rolled back and fails). */

/* The job named by the idempotency key (1 with op->err.rc set), 0 for a new key. */
static int key_lookup(sq_store *s, wtd_submit_op *op)
{
    sqlite3_stmt *st = s->ws[W_KEY_GET];
    bind_text(st, 1, op->idem_key);
    int rc = sqlite3_step(st), hit = 0;
    if (rc == SQLITE_ROW) {
        int same = strcmp((const char *)sqlite3_column_text(st, 0), op->idem_fp) == 0;
        op->job_id = sqlite3_column_int64(st, 1);
        op->op.err.rc = same ? WTD_KEY_REPLAY : WTD_KEY_MISMATCH;
        hit = 1;
    }
    sqlite3_reset(st);
    sqlite3_clear_bindings(st);
    return ok_rc(rc) ? hit : -1;
}

static int insert_job(sq_store *s, wtd_submit_op *op, sqlite3_int64 k)
{
    sqlite3_stmt *st = s->ws[W_JOB_PUT];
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
    if (!op->study_id) return 0;
    st = s->ws[W_JOB_STUDY]; /* a member: in the job's own transaction, so it exists once */
    sqlite3_bind_int64(st, 1, op->job_id);
    sqlite3_bind_int64(st, 2, op->study_id);
    sqlite3_bind_int64(st, 3, op->member);
    return run_stmt(st) == SQLITE_DONE ? 0 : -1;
}

static int apply_study_row(sq_store *s, wtd_study_put_op *op);

/* The study of the Idempotency-Key (1 with op->err.rc KEY_REPLAY or KEY_MISMATCH), 0 none. */
static int study_key_lookup(sq_store *s, wtd_study_put_op *op)
{
    sqlite3_stmt *st = s->ws[W_STUDY_KEY_GET];
    bind_text(st, 1, op->idem_key);
    int rc = sqlite3_step(st), hit = 0;
    if (rc == SQLITE_ROW) {
        int same = strcmp((const char *)sqlite3_column_text(st, 0), op->fingerprint) == 0;
        op->study_id = sqlite3_column_int64(st, 1);
        op->op.err.rc = same ? WTD_KEY_REPLAY : WTD_KEY_MISMATCH;
        hit = 1;
    }
    sqlite3_reset(st);
    sqlite3_clear_bindings(st);
    return ok_rc(rc) ? hit : -1;
}

static int study_key_put(sq_store *s, wtd_study_put_op *op)
{
    sqlite3_stmt *st = s->ws[W_STUDY_KEY_PUT];
    bind_text(st, 1, op->idem_key);
    bind_text(st, 2, op->fingerprint);
    sqlite3_bind_int64(st, 3, op->study_id);
    sqlite3_bind_int64(st, 4, op->now_ms);
    return run_stmt(st) == SQLITE_DONE ? 0 : -1;
}

/* A new study, or the live one with the same fingerprint (WTD_EXISTING), or the study of the
 * Idempotency-Key; a new key is kept with the study it names. */
static int apply_study_put(sq_store *s, wtd_study_put_op *op)
{
    int k = op->idem_key ? study_key_lookup(s, op) : 0;
    if (k != 0) return k < 0 ? -1 : 0;
    int put = apply_study_row(s, op);
    if (put == 0 && op->idem_key) put = study_key_put(s, op);
    return put;
}

static int apply_study_row(sq_store *s, wtd_study_put_op *op)
{
    sqlite3_stmt *st = s->ws[W_STUDY_FP];
    bind_text(st, 1, op->fingerprint);
    int rc = sqlite3_step(st);
    if (rc == SQLITE_ROW) {
        op->study_id = sqlite3_column_int64(st, 0);
        op->op.err.rc = WTD_EXISTING;
    }
    sqlite3_reset(st);
    sqlite3_clear_bindings(st);
    if (!ok_rc(rc)) return -1;
    if (op->op.err.rc == WTD_EXISTING) return 0;
    st = s->ws[W_STUDY_PUT];
    bind_text(st, 1, op->study_json);
    bind_text(st, 2, op->fingerprint);
    sqlite3_bind_int64(st, 3, op->size);
    sqlite3_bind_int64(st, 4, op->now_ms);
    if (run_stmt(st) != SQLITE_DONE) return -1;
    op->study_id = sqlite3_last_insert_rowid(s->w);
    return 0;
}

static int apply_study_dismiss(sq_store *s, wtd_study_dismiss_op *op)
{
    sqlite3_stmt *st = s->ws[W_STUDY_DISMISS];
    sqlite3_bind_int64(st, 1, op->study_id);
    sqlite3_bind_int64(st, 2, op->now_ms);
    if (run_stmt(st) != SQLITE_DONE) return -1;
    if (!sqlite3_changes(s->w)) op->op.err.rc = WTD_NOTFOUND;
    return 0;
}

static int apply_submit(sq_store *s, wtd_submit_op *op)
{
    if (op->idem_key) {
        int hit = key_lookup(s, op);
        if (hit) return hit < 0 ? -1 : 0;
    }
    sqlite3_stmt *st = s->ws[W_HASH_GET];
    sqlite3_int64 k = hash_key(op->hash, strlen(op->hash));
    sqlite3_bind_int64(st, 1, k);
    bind_text(st, 2, op->hash);
    int rc = sqlite3_step(st);
    if (rc == SQLITE_ROW) {
        op->job_id = sqlite3_column_int64(st, 0);
        op->op.err.rc = WTD_EXISTING;
    }
    sqlite3_reset(st);
    sqlite3_clear_bindings(st);
    if (!ok_rc(rc)) return -1;
    if (op->op.err.rc == WTD_OK && insert_job(s, op, k) != 0) return -1;
    if (op->idem_key) {
        st = s->ws[W_KEY_PUT];
        bind_text(st, 1, op->idem_key);
        bind_text(st, 2, op->idem_fp);
        sqlite3_bind_int64(st, 3, op->job_id);
        sqlite3_bind_int64(st, 4, op->now_ms);
        if (run_stmt(st) != SQLITE_DONE) return -1;
    }
    return 0;
}

static int apply_claim(sq_store *s, wtd_claim_op *op)
{
    sqlite3_stmt *st;
    op->n = 0;
    if (op->job_id) {
        st = s->ws[W_START];
        sqlite3_bind_int64(st, 1, op->job_id);
        sqlite3_bind_int64(st, 2, op->now_ms);
        if (run_stmt(st) != SQLITE_DONE) return -1;
        if (sqlite3_changes(s->w) == 0) return unchanged(s, &op->op, op->job_id, &op->found);
        op->n = 1;
        return 0;
    }
    st = s->ws[W_CLAIM];
    sqlite3_bind_int64(st, 1, op->now_ms);
    sqlite3_bind_int(st, 2, op->max);
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW && op->n < op->max) {
        op->jobs[op->n].id = sqlite3_column_int64(st, 0);
        op->jobs[op->n].attempt = sqlite3_column_int(st, 1);
        op->n++;
    }
    sqlite3_reset(st);
    sqlite3_clear_bindings(st);
    return ok_rc(rc) ? 0 : -1;
}

static int apply_progress(sq_store *s, wtd_progress_op *op)
{
    sqlite3_stmt *st = s->ws[W_PROGRESS];
    sqlite3_bind_int64(st, 1, op->job_id);
    sqlite3_bind_int(st, 2, op->progress);
    bind_text(st, 3, op->message ? op->message : "");
    sqlite3_bind_int64(st, 4, op->now_ms);
    if (run_stmt(st) != SQLITE_DONE) return -1;
    if (sqlite3_changes(s->w) > 0) return 0;
    wtd_state found;
    if (unchanged(s, &op->op, op->job_id, &found) != 0) return -1;
    op->cancelled = op->op.err.rc == WTD_NOOP && found == WTD_DISMISSED;
    return 0;
}

/* Deletes the job_hashes row of a job that failed or was dismissed: it names its case no more. */
static int forget_hash(sq_store *s, int64_t id)
{
    sqlite3_stmt *st = s->ws[W_HASH_DEL];
    sqlite3_bind_int64(st, 1, id);
    return run_stmt(st) == SQLITE_DONE ? 0 : -1;
}

static int apply_finish(sq_store *s, wtd_finish_op *op)
{
    sqlite3_stmt *st = s->ws[W_FINISH];
    sqlite3_bind_int64(st, 1, op->job_id);
    bind_text(st, 2, wtd_state_name(op->status));
    sqlite3_bind_int(st, 3, op->progress);
    bind_text(st, 4, op->message ? op->message : "");
    sqlite3_bind_int64(st, 5, op->now_ms);
    bind_text(st, 6, op->error_code);
    bind_text(st, 7, op->error_path);
    bind_text(st, 8, op->error_message);
    sqlite3_bind_int64(st, 9, op->started_ms > 0 ? op->started_ms : op->now_ms);
    if (run_stmt(st) != SQLITE_DONE) return -1;
    if (sqlite3_changes(s->w) == 0) return unchanged(s, &op->op, op->job_id, &op->found);
    if (op->status == WTD_SUCCEEDED && op->result_json) {
        st = s->ws[W_RESULT_PUT];
        sqlite3_bind_int64(st, 1, op->job_id);
        bind_text(st, 2, op->result_json);
        sqlite3_bind_int64(st, 3, op->now_ms);
        if (run_stmt(st) != SQLITE_DONE) return -1;
    }
    if (op->status != WTD_SUCCEEDED && forget_hash(s, op->job_id) != 0) return -1;
    if (op->provenance_json) {
        st = s->ws[W_PROV_PUT];
        sqlite3_bind_int64(st, 1, op->job_id);
        bind_text(st, 2, op->provenance_json);
        if (s->start_id > 0) sqlite3_bind_int64(st, 3, s->start_id);
        else sqlite3_bind_null(st, 3);
        if (run_stmt(st) != SQLITE_DONE) return -1;
    }
    return 0;
}

static int apply_cancel(sq_store *s, wtd_cancel_op *op)
{
    int f = status_of(s, op->job_id, &op->found);
    if (f < 0) return -1;
    if (f == WTD_NOTFOUND) {
        op->op.err.rc = WTD_NOTFOUND;
        return 0;
    }
    sqlite3_stmt *st = s->ws[W_DISMISS];
    sqlite3_bind_int64(st, 1, op->job_id);
    sqlite3_bind_int64(st, 2, op->now_ms);
    if (run_stmt(st) != SQLITE_DONE) return -1;
    if (sqlite3_changes(s->w) == 0) {
        op->op.err.rc = WTD_NOOP;
        return 0;
    }
    return forget_hash(s, op->job_id);
}

static int apply_requeue(sq_store *s, wtd_requeue_op *op)
{
    sqlite3_stmt *st = s->ws[W_REQUEUE];
    sqlite3_bind_int64(st, 1, op->job_id);
    sqlite3_bind_int64(st, 2, op->now_ms);
    bind_text(st, 3, op->message ? op->message : "requeued");
    if (run_stmt(st) != SQLITE_DONE) return -1;
    return sqlite3_changes(s->w) == 0 ? unchanged(s, &op->op, op->job_id, &op->found) : 0;
}

static int apply_artifact(sq_store *s, wtd_artifact_op *op)
{
    sqlite3_stmt *st = s->ws[W_ARTIFACT_PUT];
    sqlite3_bind_int64(st, 1, op->job_id);
    bind_text(st, 2, op->name);
    bind_text(st, 3, op->media_type);
    sqlite3_bind_blob(st, 4, op->body, (int)op->body_len, SQLITE_STATIC);
    sqlite3_bind_int64(st, 5, op->now_ms);
    int rc = run_stmt(st);
    if (rc == SQLITE_CONSTRAINT_FOREIGNKEY) {
        op->op.err.rc = WTD_NOTFOUND;
        return 0;
    }
    return rc == SQLITE_DONE ? 0 : -1;
}

static int apply_server_start(sq_store *s, wtd_start_op *op)
{
    sqlite3_stmt *st = s->ws[W_SERVER_START];
    sqlite3_bind_int64(st, 1, op->now_ms);
    bind_text(st, 2, op->provenance_json);
    if (run_stmt(st) != SQLITE_DONE) return -1;
    op->start_id = sqlite3_last_insert_rowid(s->w);
    s->start_id = op->start_id; /* writer thread only: later finishes name it */
    return 0;
}

static int apply(sq_store *s, wtd_op *op)
{
    wtd_err_clear(&op->err);
    switch (op->kind) {
    case WTD_OP_SUBMIT: return apply_submit(s, (wtd_submit_op *)op);
    case WTD_OP_CLAIM: return apply_claim(s, (wtd_claim_op *)op);
    case WTD_OP_PROGRESS: return apply_progress(s, (wtd_progress_op *)op);
    case WTD_OP_FINISH: return apply_finish(s, (wtd_finish_op *)op);
    case WTD_OP_CANCEL: return apply_cancel(s, (wtd_cancel_op *)op);
    case WTD_OP_REQUEUE: return apply_requeue(s, (wtd_requeue_op *)op);
    case WTD_OP_ARTIFACT: return apply_artifact(s, (wtd_artifact_op *)op);
    case WTD_OP_SERVER_START: return apply_server_start(s, (wtd_start_op *)op);
    case WTD_OP_STUDY_PUT: return apply_study_put(s, (wtd_study_put_op *)op);
    case WTD_OP_STUDY_DISMISS: return apply_study_dismiss(s, (wtd_study_dismiss_op *)op);
    case WTD_OP_PROBE: {
        sqlite3_stmt *st = s->ws[W_PROBE];
        sqlite3_bind_int64(st, 1, ((wtd_probe_op *)op)->now_ms);
        return run_stmt(st) == SQLITE_DONE ? 0 : -1;
    }
    case WTD_OP_KIND_COUNT: break;
    }
    wtd_fail(&op->err, WTD_EINVAL, "unknown store operation %d", (int)op->kind);
    return 0;
}

/* Runs a group in one transaction; 0, or -1 with the cause in *e (rolled back). */
static int run_batch(sq_store *s, wtd_op *batch, wtd_err *e)
{
    double t0 = wtd_mono_s();
    int failed = run_stmt(s->ws[W_BEGIN]) != SQLITE_DONE;
    for (wtd_op *op = batch; op && !failed; op = op->next)
        if (apply(s, op) != 0) failed = 1;
    double t1 = wtd_mono_s();
    if (!failed && run_stmt(s->ws[W_COMMIT]) != SQLITE_DONE) failed = 1;
    double t2 = wtd_mono_s();
    pthread_mutex_lock(&s->q.mu);
    s->apply_s += t1 - t0;
    s->commit_s += t2 - t1;
    pthread_mutex_unlock(&s->q.mu);
    if (!failed) return 0;
    fail(e, s->w, "store transaction");
    if (!sqlite3_get_autocommit(s->w)) run_stmt(s->ws[W_ROLLBACK]);
    fprintf(stderr, "wtd: store: transaction failed, its %s operations fail: %s\n",
            batch->next ? "group's" : "one", e->msg);
    return -1;
}

/* Copies what the checkpointer has not (the frames of the last few commits) once the WAL is
 * RESTART_FRAMES long and the checkpointer idle, so that the next transaction restarts it. */
static void restart_wal(sq_store *s)
{
    if (s->wal_frames < RESTART_FRAMES) return;
    pthread_mutex_lock(&s->q.mu);
    int busy = s->ckpt_running;
    pthread_mutex_unlock(&s->q.mu);
    if (busy) return;
    sqlite3_wal_checkpoint_v2(s->w, NULL, SQLITE_CHECKPOINT_PASSIVE, NULL, NULL);
    s->wal_frames = 0;
}

static void *writer_main(void *arg)
{
    sq_store *s = arg;
    wtd_thread_name("wtd-writer");
    wtd_op *batch;
    while ((batch = wtd_wqueue_take(&s->q))) {
        wtd_err e;
        pthread_mutex_lock(&s->wmu);
        int failed = run_batch(s, batch, &e);
        restart_wal(s);
        pthread_mutex_unlock(&s->wmu);
        wtd_wqueue_complete(&s->q, batch, failed ? &e : NULL);
    }
    return NULL;
}

static void sq_post(wtd_store *base, wtd_op *op) { wtd_wqueue_post(&((sq_store *)base)->q, op); }

static void sq_submit(wtd_store *s, wtd_submit_op *op) { sq_post(s, &op->op); }
static void sq_claim(wtd_store *s, wtd_claim_op *op) { sq_post(s, &op->op); }
static void sq_progress(wtd_store *s, wtd_progress_op *op) { sq_post(s, &op->op); }
static void sq_finish(wtd_store *s, wtd_finish_op *op) { sq_post(s, &op->op); }
static void sq_cancel(wtd_store *s, wtd_cancel_op *op) { sq_post(s, &op->op); }
static void sq_requeue(wtd_store *s, wtd_requeue_op *op) { sq_post(s, &op->op); }
static void sq_artifact(wtd_store *s, wtd_artifact_op *op) { sq_post(s, &op->op); }
static void sq_probe(wtd_store *s, wtd_probe_op *op) { sq_post(s, &op->op); }
static void sq_server_start(wtd_store *s, wtd_start_op *op) { sq_post(s, &op->op); }
static void sq_study_write(wtd_store *s, wtd_op *op) { sq_post(s, op); }

/* ---- readers ---- */

static reader *reader_get(sq_store *s)
{
    pthread_mutex_lock(&s->rmu);
    while (!s->free_readers) pthread_cond_wait(&s->rfree, &s->rmu);
    reader *r = s->free_readers;
    s->free_readers = r->next;
    pthread_mutex_unlock(&s->rmu);
    return r;
}

/* Resets the reader's statement st, returns the reader to the pool, and turns the last step's
 * code rc into the result: WTD_OK for a row or the end of the rows, WTD_NOTFOUND when want_row
 * and there was none, else the failure with SQLite's message. */
static wtd_rc reader_put(sq_store *s, reader *r, sqlite3_stmt *st, int rc, int want_row, wtd_err *e)
{
    wtd_rc out = WTD_OK;
    if (rc != SQLITE_ROW && rc != SQLITE_DONE) out = fail(e, r->db, "store read");
    else if (want_row && rc == SQLITE_DONE) out = WTD_NOTFOUND;
    sqlite3_reset(st);
    sqlite3_clear_bindings(st);
    pthread_mutex_lock(&s->rmu);
    r->next = s->free_readers;
    s->free_readers = r;
    pthread_cond_signal(&s->rfree);
    pthread_mutex_unlock(&s->rmu);
    return out;
}

static void copy_col(sqlite3_stmt *st, int i, char *dst, size_t n)
{
    const unsigned char *t = sqlite3_column_text(st, i);
    snprintf(dst, n, "%s", t ? (const char *)t : "");
}

static void row_to_job(sqlite3_stmt *st, wtd_job *j)
{
    memset(j, 0, sizeof *j);
    j->id = sqlite3_column_int64(st, 0);
    j->status = state_of_text(sqlite3_column_text(st, 1));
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

static wtd_rc sq_get(wtd_store *base, int64_t id, wtd_job *j, wtd_err *e)
{
    sq_store *s = (sq_store *)base;
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[R_JOB];
    sqlite3_bind_int64(st, 1, id);
    int rc = sqlite3_step(st);
    if (rc == SQLITE_ROW) row_to_job(st, j);
    return reader_put(s, r, st, rc, 1, e);
}

/* Copies column i of st into a malloc'd NUL-terminated string of *len bytes (*out NULL for
 * SQL NULL). 0, or -1 when out of memory. */
static int dup_col(sqlite3_stmt *st, int i, char **out, size_t *len)
{
    *out = NULL;
    if (len) *len = 0;
    if (sqlite3_column_type(st, i) == SQLITE_NULL) return 0;
    const void *t = sqlite3_column_blob(st, i);
    size_t n = (size_t)sqlite3_column_bytes(st, i);
    if (!(*out = malloc(n + 1))) return -1;
    if (n) memcpy(*out, t, n);
    (*out)[n] = '\0';
    if (len) *len = n;
    return 0;
}

static wtd_rc sq_get_text(wtd_store *base, int64_t id, enum wtd_text what, char **out, size_t *len, wtd_err *e)
{
    static const int which[] = {R_CASE, R_RESOLVED, R_RESULT, R_PROV};
    sq_store *s = (sq_store *)base;
    *out = NULL;
    *len = 0;
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[which[what]];
    sqlite3_bind_int64(st, 1, id);
    int rc = sqlite3_step(st), oom = 0;
    if (rc == SQLITE_ROW) oom = dup_col(st, 0, out, len) != 0 || !*out;
    wtd_rc res = reader_put(s, r, st, rc, 1, e);
    if (res == WTD_OK && oom) {
        free(*out);
        *out = NULL;
        return wtd_fail(e, WTD_ENOMEM, "out of memory reading job %lld", (long long)id);
    }
    return res;
}

static wtd_rc sq_get_provenance(wtd_store *base, int64_t id, char **job_part, char **start_part, char **resolved,
                                wtd_err *e)
{
    sq_store *s = (sq_store *)base;
    *job_part = *start_part = *resolved = NULL;
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[R_PROV_PARTS];
    sqlite3_bind_int64(st, 1, id);
    int rc = sqlite3_step(st), oom = 0;
    if (rc == SQLITE_ROW)
        oom = dup_col(st, 0, job_part, NULL) || dup_col(st, 2, start_part, NULL) || dup_col(st, 3, resolved, NULL) ||
              !*job_part;
    wtd_rc res = reader_put(s, r, st, rc, 1, e);
    if (res == WTD_OK && oom) res = wtd_fail(e, WTD_ENOMEM, "out of memory reading the provenance of job %lld", (long long)id);
    if (res != WTD_OK) {
        free(*job_part);
        free(*start_part);
        free(*resolved);
        *job_part = *start_part = *resolved = NULL;
    }
    return res;
}

static wtd_rc sq_get_artifact(wtd_store *base, int64_t id, const char *name, char **body, size_t *len,
                              char media[64], wtd_err *e)
{
    sq_store *s = (sq_store *)base;
    *body = NULL;
    *len = 0;
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[R_ARTIFACT];
    sqlite3_bind_int64(st, 1, id);
    sqlite3_bind_text(st, 2, name, -1, SQLITE_STATIC);
    int rc = sqlite3_step(st), oom = 0;
    if (rc == SQLITE_ROW) {
        copy_col(st, 0, media, 64);
        oom = dup_col(st, 1, body, len) != 0 || !*body;
    }
    wtd_rc res = reader_put(s, r, st, rc, 1, e);
    if (res == WTD_OK && oom) {
        free(*body);
        *body = NULL;
        return wtd_fail(e, WTD_ENOMEM, "out of memory reading an artifact of job %lld", (long long)id);
    }
    return res;
}

/* Steps the reader's listing statement st, each job to cb until it says stop (*n: rows
 * walked), and returns the reader (reader_put). */
static wtd_rc walk_jobs(sq_store *s, reader *r, sqlite3_stmt *st, wtd_job_fn cb, void *user, int *n, wtd_err *e)
{
    int rc;
    wtd_job j;
    *n = 0;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        row_to_job(st, &j);
        ++*n;
        if (cb(user, &j)) {
            rc = SQLITE_DONE;
            break;
        }
    }
    return reader_put(s, r, st, rc, 0, e);
}

static wtd_rc sq_list(wtd_store *base, const wtd_state *status, int64_t after, int limit, wtd_job_fn cb, void *user,
                      int *n, wtd_err *e)
{
    sq_store *s = (sq_store *)base;
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[status ? R_LIST_STATUS : R_LIST];
    sqlite3_bind_int64(st, 1, after);
    sqlite3_bind_int(st, 2, limit);
    if (status) sqlite3_bind_text(st, 3, wtd_state_name(*status), -1, SQLITE_STATIC);
    return walk_jobs(s, r, st, cb, user, n, e);
}

static wtd_rc sq_counts(wtd_store *base, long counts[WTD_STATE_COUNT], wtd_err *e)
{
    sq_store *s = (sq_store *)base;
    for (int i = 0; i < WTD_STATE_COUNT; i++) counts[i] = 0;
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[R_COUNTS];
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW)
        counts[state_of_text(sqlite3_column_text(st, 0))] = (long)sqlite3_column_int64(st, 1);
    return reader_put(s, r, st, rc, 0, e);
}

static wtd_rc sq_accepted(wtd_store *base, wtd_id_fn cb, void *user, long *n, wtd_err *e)
{
    sq_store *s = (sq_store *)base;
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[cb ? R_ACCEPTED : R_ACCEPTED_COUNT]; /* no cb: only count them */
    int rc;
    *n = 0;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        if (!cb) {
            *n = (long)sqlite3_column_int64(st, 0);
            continue;
        }
        cb(user, sqlite3_column_int64(st, 0));
        ++*n;
    }
    return reader_put(s, r, st, rc, 0, e);
}

/* ---- studies ---- */

static wtd_rc sq_study_get(wtd_store *base, int64_t id, wtd_study_row *row, wtd_err *e)
{
    sq_store *s = (sq_store *)base;
    memset(row, 0, sizeof *row);
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[R_STUDY];
    sqlite3_bind_int64(st, 1, id);
    int rc = sqlite3_step(st), oom = 0;
    if (rc == SQLITE_ROW) {
        row->id = sqlite3_column_int64(st, 0);
        oom = dup_col(st, 1, &row->study_json, NULL) != 0 || !row->study_json;
        row->size = sqlite3_column_int64(st, 2);
        row->dismissed = sqlite3_column_int(st, 3);
        row->created_ms = sqlite3_column_int64(st, 4);
        row->updated_ms = sqlite3_column_int64(st, 5);
        row->expanded = sqlite3_column_int64(st, 6);
    }
    wtd_rc res = reader_put(s, r, st, rc, 1, e);
    if (res == WTD_OK && oom) res = wtd_fail(e, WTD_ENOMEM, "out of memory reading study %lld", (long long)id);
    if (res != WTD_OK) {
        free(row->study_json);
        row->study_json = NULL;
    }
    return res;
}

static wtd_rc sq_study_list(wtd_store *base, int64_t after, int limit, int live_only, wtd_id_fn cb, void *user,
                            wtd_err *e)
{
    sq_store *s = (sq_store *)base;
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[R_STUDY_LIST];
    sqlite3_bind_int64(st, 1, after);
    sqlite3_bind_int(st, 2, limit);
    sqlite3_bind_int(st, 3, live_only);
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) cb(user, sqlite3_column_int64(st, 0));
    return reader_put(s, r, st, rc, 0, e);
}

static wtd_rc sq_study_counts(wtd_store *base, int64_t id, long counts[WTD_STATE_COUNT], wtd_err *e)
{
    sq_store *s = (sq_store *)base;
    for (int i = 0; i < WTD_STATE_COUNT; i++) counts[i] = 0;
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[R_STUDY_COUNTS];
    sqlite3_bind_int64(st, 1, id);
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW)
        counts[state_of_text(sqlite3_column_text(st, 0))] = (long)sqlite3_column_int64(st, 1);
    return reader_put(s, r, st, rc, 0, e);
}

static wtd_rc sq_study_members(wtd_store *base, int64_t id, int with_results, wtd_member_fn cb, void *user, wtd_err *e)
{
    sq_store *s = (sq_store *)base;
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[R_STUDY_MEMBERS];
    sqlite3_bind_int64(st, 1, id);
    sqlite3_bind_int(st, 2, with_results);
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        wtd_member_row m = {sqlite3_column_int64(st, 0), sqlite3_column_int64(st, 1), state_of_text(sqlite3_column_text(st, 2)),
                            (const char *)sqlite3_column_text(st, 3), (const char *)sqlite3_column_text(st, 4)};
        if (cb(user, &m)) {
            rc = SQLITE_DONE;
            break;
        }
    }
    return reader_put(s, r, st, rc, 0, e);
}

static wtd_rc sq_study_members_page(wtd_store *base, int64_t id, int64_t from, int limit, int with_results, wtd_member_fn cb,
                                    void *user, int *n, wtd_err *e)
{
    sq_store *s = (sq_store *)base;
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[R_STUDY_PAGE];
    sqlite3_bind_int64(st, 1, id);
    sqlite3_bind_int(st, 2, with_results);
    sqlite3_bind_int64(st, 3, from);
    sqlite3_bind_int(st, 4, limit);
    int rc;
    *n = 0;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        wtd_member_row m = {sqlite3_column_int64(st, 0), sqlite3_column_int64(st, 1), state_of_text(sqlite3_column_text(st, 2)),
                            (const char *)sqlite3_column_text(st, 3), (const char *)sqlite3_column_text(st, 4)};
        (*n)++;
        if (cb(user, &m)) {
            rc = SQLITE_DONE;
            break;
        }
    }
    return reader_put(s, r, st, rc, 0, e);
}

/* One node a database file: its expander holds every study. */
static wtd_rc sq_study_claim(wtd_store *base, int64_t id, int64_t now_ms, wtd_err *e)
{
    (void)base, (void)id, (void)now_ms, (void)e;
    return WTD_OK;
}

static wtd_rc sq_study_jobs(wtd_store *base, int64_t id, int64_t after, int limit, wtd_job_fn cb, void *user, int *n,
                            wtd_err *e)
{
    sq_store *s = (sq_store *)base;
    reader *r = reader_get(s);
    sqlite3_stmt *st = r->st[R_STUDY_JOBS];
    sqlite3_bind_int64(st, 1, after);
    sqlite3_bind_int(st, 2, limit);
    sqlite3_bind_int64(st, 3, id);
    return walk_jobs(s, r, st, cb, user, n, e);
}

const wtd_store_ops wtd_store_sqlite = {
    .name = "sqlite",
    .shared = 0,
    .open = sq_open,
    .recover = sq_recover,
    .close = sq_close,
    .submit = sq_submit,
    .claim = sq_claim,
    .progress = sq_progress,
    .finish = sq_finish,
    .cancel = sq_cancel,
    .requeue = sq_requeue,
    .artifact = sq_artifact,
    .probe = sq_probe,
    .server_start = sq_server_start,
    .get = sq_get,
    .get_text = sq_get_text,
    .get_provenance = sq_get_provenance,
    .get_artifact = sq_get_artifact,
    .list = sq_list,
    .counts = sq_counts,
    .accepted = sq_accepted,
    .stats = sq_stats,
    .set_listener = NULL,
    .study_write = sq_study_write,
    .study_get = sq_study_get,
    .study_list = sq_study_list,
    .study_counts = sq_study_counts,
    .study_members = sq_study_members,
    .study_members_page = sq_study_members_page,
    .study_claim = sq_study_claim,
    .study_jobs = sq_study_jobs,
};
