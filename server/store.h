/* store.h - the durable job store of wtd (SQLite, WAL, schema/store.sql + migrations).
 *
 * One writer connection is owned by one thread that takes every pending write operation,
 * applies them in one BEGIN IMMEDIATE transaction and commits once (group commit): with
 * synchronous=FULL one fsync of the WAL covers the whole group, so an accepted job survives
 * a power loss while hundreds of submissions share the cost. synchronous=NORMAL (the
 * `--sync normal` flag) skips the fsync at commit: a process crash still loses nothing, a
 * power loss may lose the last commits. Reads use a pool of read-only connections and
 * never wait for the writer. Every statement is prepared once per connection.
 */
#ifndef WTD_STORE_H
#define WTD_STORE_H

#include <stddef.h>
#include <stdint.h>

typedef struct wtd_store wtd_store;

typedef struct wtd_store_config {
    const char *path;  /* database file (created with its parent directory missing = error) */
    int sync_full;     /* 1: synchronous=FULL (default), 0: NORMAL */
    int readers;       /* read-only connections in the pool (>= 1) */
    int batch_max;     /* write operations per transaction (>= 1) */
    int pending_max;   /* queued write operations before wtd_store_post() blocks */
} wtd_store_config;

/* Default values for the fields above. */
void wtd_store_config_default(wtd_store_config *c);

/* Opens (creating if needed) the store, applies pending migrations, puts jobs left
 * 'running' by a crash back to 'accepted' (their count in *requeued when not NULL) and starts
 * the writer thread. Returns 0, or -1 with a message in err. */
int wtd_store_open(const wtd_store_config *cfg, wtd_store **out, int *requeued, char *err,
                   size_t errsz);
/* Applies every queued write, stops the writer and closes all connections. NULL is fine. */
void wtd_store_close(wtd_store *s);
/* 1 while the last transaction committed (or none failed yet), else 0. */
int wtd_store_writable(wtd_store *s);
/* Schema version of the open database (PRAGMA user_version). */
int wtd_store_version(wtd_store *s);
/* Write transactions run and operations they carried, since open (ops/transactions is the
 * mean group size). */
void wtd_store_stats(wtd_store *s, long *transactions, long *ops);

/* ---- writes ---- */

enum wtd_op_kind {
    WTD_OP_SUBMIT,   /* new job, or the existing one of the same hash / idempotency key */
    WTD_OP_START,    /* accepted -> running */
    WTD_OP_FINISH,   /* running -> succeeded|failed|dismissed (+ result, provenance) */
    WTD_OP_DISMISS,  /* accepted|running -> dismissed */
    WTD_OP_REQUEUE,  /* running -> accepted (shutdown before the job finished) */
    WTD_OP_ARTIFACT, /* cache an export of a result */
    WTD_OP_PROBE,    /* write a heartbeat row (/readyz) */
    WTD_OP_SERVER_START, /* record this start of wtd (provenance_json: the static provenance);
                          * job_id out: its row, named by the provenance of every later FINISH */
};

enum wtd_op_rc {
    WTD_RC_OK = 0,       /* done (SUBMIT: a job was created) */
    WTD_RC_EXISTING,     /* SUBMIT: a live job with the same hash exists (job_id) */
    WTD_RC_KEY_REPLAY,   /* SUBMIT: the idempotency key was used with this body (job_id) */
    WTD_RC_KEY_MISMATCH, /* SUBMIT: the idempotency key was used with another body */
    WTD_RC_NOOP,         /* the job was not in a state the operation applies to (prev_status) */
    WTD_RC_NOTFOUND,     /* no such job */
    WTD_RC_ERROR,        /* the store failed: nothing of this operation was committed */
};

typedef struct wtd_op wtd_op;
/* Called on the writer thread once the operation's transaction committed or failed; it
 * owns op from then on. It must not block. */
typedef void (*wtd_op_done_fn)(wtd_op *op);

struct wtd_op {
    enum wtd_op_kind kind;
    int64_t job_id;  /* in: every kind but SUBMIT; out: SUBMIT */
    int64_t now_ms;
    /* SUBMIT (borrowed until done) */
    const char *case_json;
    size_t case_len;
    const char *resolved_json, *case_sha256, *hash, *solver_version;
    const char *idem_key, *idem_fp; /* both NULL when the request had no Idempotency-Key */
    /* FINISH: status is "succeeded", "failed" or "dismissed"; result/provenance may be NULL.
     * It applies to a job that is 'running' or still 'accepted' (a run shorter than the
     * delay after which a worker records 'running'): then it also sets started_ms (from
     * started_ms, or now_ms when 0) and counts the attempt. */
    const char *status, *message;
    int progress;
    int64_t started_ms;
    const char *result_json, *provenance_json;
    const char *error_code, *error_path, *error_message;
    /* ARTIFACT */
    const char *name, *media_type;
    const void *body;
    size_t body_len;
    /* out */
    enum wtd_op_rc rc;
    char prev_status[12]; /* DISMISS: the status the job had; START / FINISH / REQUEUE: the
                           * status that kept them from applying (NOOP) */
    /* completion */
    wtd_op_done_fn done;
    void *user;
    /* private */
    wtd_op *next;
    int complete;
};

/* Queues op (blocks while pending_max operations wait). op->done is called after commit. */
void wtd_store_post(wtd_store *s, wtd_op *op);
/* Queues op and waits until its transaction is over; returns op->rc. op->done is unused. */
enum wtd_op_rc wtd_store_exec(wtd_store *s, wtd_op *op);
/* Seconds the writer spent applying operations and committing (with the fsync) since open,
 * and the checkpoints run. */
void wtd_store_timing(wtd_store *s, double *apply_s, double *commit_s, long *checkpoints);
/* Write operations queued and not yet committed. */
int wtd_store_pending(wtd_store *s);

/* ---- reads (any thread; each call borrows a read-only connection) ---- */

typedef struct wtd_job {
    int64_t id;
    char status[12];
    int progress;
    char message[256];
    int64_t created_ms, started_ms, finished_ms, updated_ms;
    int attempts;
    char error_code[32], error_path[256], error_message[512];
    char case_sha256[65], hash[65];
} wtd_job;

/* 0 and *j filled, WTD_RC_NOTFOUND, or WTD_RC_ERROR. */
int wtd_store_get_job(wtd_store *s, int64_t id, wtd_job *j);

enum wtd_text { WTD_TEXT_CASE, WTD_TEXT_RESOLVED, WTD_TEXT_RESULT, WTD_TEXT_PROVENANCE };
/* The stored text (malloc'd, NUL-terminated, *len bytes): 0, WTD_RC_NOTFOUND or WTD_RC_ERROR. */
int wtd_store_get_text(wtd_store *s, int64_t id, enum wtd_text what, char **out, size_t *len);
/* The parts of a job's provenance (each malloc'd, NUL-terminated): the job's own document,
 * the static document of the server start that produced it (NULL for a row written before
 * schema version 2, which is whole by itself) and the job's resolved case (canonical text).
 * 0, WTD_RC_NOTFOUND (no provenance yet) or WTD_RC_ERROR. */
int wtd_store_get_provenance(wtd_store *s, int64_t id, char **job_part, char **start_part, char **resolved);
/* A cached artifact: 0 with *body (malloc'd) and media type copied into media[64]. */
int wtd_store_get_artifact(wtd_store *s, int64_t id, const char *name, char **body, size_t *len,
                           char media[64]);

/* Jobs with id > after (and status, when not NULL), in id order, at most limit; cb is called
 * for each (return nonzero to stop). Returns the number listed or -1. */
int wtd_store_list(wtd_store *s, const char *status, int64_t after, int limit,
                   int (*cb)(void *user, const wtd_job *j), void *user);
/* Jobs per status, in the order accepted, running, succeeded, failed, dismissed. 0 or -1. */
int wtd_store_counts(wtd_store *s, long counts[5]);
/* Ids of the 'accepted' jobs in id order: cb is called for each. Returns the count or -1. */
long wtd_store_accepted(wtd_store *s, void (*cb)(void *user, int64_t id), void *user);

extern const char *const wtd_status_names[5]; /* accepted running succeeded failed dismissed */

#endif
