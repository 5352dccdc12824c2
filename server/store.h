/* store.h - the durable job store of wtd, as an interface: a table of operations
 * (wtd_store_ops) that each backend fills, and the typed operations and read results they
 * take. store_sqlite.c is the embedded default (one file, WAL, group commit); a second
 * backend is a new file with its own table, chosen in store.c from the --store location.
 *
 * Writes are asynchronous: the caller fills a typed operation (wtd_submit_op, ...), whose
 * first member is the wtd_op header, and posts it; the backend applies it (batched with
 * others in one transaction where it can) and calls op->done once it is committed or failed,
 * from a thread of its own - a done callback must not block. op->err tells the outcome: its
 * rc is WTD_OK or one of the outcomes of rc.h (WTD_EXISTING, WTD_NOOP, WTD_FENCED, ...), and
 * for a failure the message names the cause. wtd_store_exec() posts and waits. Reads run on
 * the calling thread and return a wtd_rc. The job-state moves every write makes are the ones
 * of wtd_transitions[] (jobstate.h).
 */
#ifndef WTD_STORE_H
#define WTD_STORE_H

#include <stddef.h>
#include <stdint.h>

#include "jobstate.h"
#include "rc.h"

typedef struct wtd_store_config {
    const char *path;   /* SQLite database file, or a postgresql:// (postgres://) URL; "postgresql:"
                         * alone takes everything from the PG* environment variables */
    int sync_full;      /* SQLite: 1 synchronous=FULL (default), 0 NORMAL */
    int readers;        /* read connections in the pool (>= 1) */
    int batch_max;      /* write operations per transaction (>= 1) */
    int pending_max;    /* queued write operations before a post blocks */
    const char *node;   /* this node's name, the owner of its leases (shared stores) */
    double lease_s;     /* shared stores: a claim holds its job this long unless renewed */
    double heartbeat_s; /* shared stores: renewal interval of the leases held */
    double sweep_s;     /* shared stores: interval of the expired-lease sweep */
} wtd_store_config;

/* Default values for the fields above (path var/wt.db, node the host name, lease 30 s,
 * heartbeat 10 s, sweep 5 s). */
void wtd_store_config_default(wtd_store_config *c);

/* ---- typed write operations ---- */

typedef struct wtd_op wtd_op;
typedef void (*wtd_op_done_fn)(wtd_op *op);

/* The header of every write operation. */
struct wtd_op {
    wtd_op_kind kind;
    wtd_err err;        /* out: the outcome and, for a failure, its cause */
    wtd_op_done_fn done;/* called once, after commit or failure; it owns the operation then */
    void *user;
    wtd_op *next;       /* private to the backend */
};

typedef struct wtd_submit_op { /* new job; strings borrowed until done */
    wtd_op op;
    int64_t now_ms;
    const char *case_json;
    size_t case_len;
    const char *resolved_json, *case_sha256, *hash, *solver_version;
    const char *idem_key, *idem_fp; /* both NULL without an Idempotency-Key */
    int64_t study_id;   /* a study's member (studies.c): its study and member index; 0: none */
    int64_t member;
    int64_t job_id;     /* out: the new job (WTD_OK) or the existing one (EXISTING, KEY_REPLAY) */
} wtd_submit_op;

typedef struct wtd_claimed {
    int64_t id;
    int attempt;        /* the lease's attempt number, named by later writes (fencing) */
} wtd_claimed;

typedef struct wtd_claim_op { /* accepted -> running */
    wtd_op op;
    int64_t now_ms;
    int64_t job_id;     /* the job to mark running, or 0: up to max accepted jobs, oldest first */
    int max;            /* job_id 0: the size of jobs[] */
    wtd_claimed *jobs;  /* job_id 0: out, the claimed jobs (n of them) */
    int n;              /* out */
    wtd_state found;    /* out, WTD_NOOP: the state job_id was in */
} wtd_claim_op;

typedef struct wtd_progress_op { /* running -> running: progress and lease renewal */
    wtd_op op;
    int64_t now_ms;
    int64_t job_id;
    int attempt;        /* the lease held (0: no lease, no fencing) */
    int progress;       /* percent */
    const char *message;/* the stage (borrowed) */
    int cancelled;      /* out: the job was dismissed meanwhile (its worker should stop) */
} wtd_progress_op;

typedef struct wtd_finish_op { /* accepted|running -> succeeded|failed|dismissed */
    wtd_op op;
    int64_t now_ms, started_ms; /* started_ms: recorded when the job is still 'accepted' */
    int64_t job_id;
    int attempt;        /* the lease held (0: no lease, no fencing) */
    wtd_state status;
    int progress;
    const char *message, *result_json, *provenance_json; /* result/provenance may be NULL */
    const char *error_code, *error_path, *error_message;
    wtd_state found;    /* out, WTD_NOOP: the state the job was in */
} wtd_finish_op;

typedef struct wtd_cancel_op { /* accepted|running -> dismissed */
    wtd_op op;
    int64_t now_ms;
    int64_t job_id;
    wtd_state found;    /* out: the state the job had (WTD_OK and WTD_NOOP) */
} wtd_cancel_op;

typedef struct wtd_requeue_op { /* running -> accepted */
    wtd_op op;
    int64_t now_ms;
    int64_t job_id;
    int attempt;        /* the lease held (0: none) */
    const char *message;/* why (borrowed) */
    wtd_state found;
} wtd_requeue_op;

typedef struct wtd_artifact_op { /* cache an export of a result */
    wtd_op op;
    int64_t now_ms;
    int64_t job_id;
    const char *name, *media_type;
    const void *body;
    size_t body_len;
} wtd_artifact_op;

typedef struct wtd_probe_op { /* /readyz: one small write */
    wtd_op op;
    int64_t now_ms;
} wtd_probe_op;

typedef struct wtd_start_op { /* this start of wtd and its static provenance */
    wtd_op op;
    int64_t now_ms;
    const char *provenance_json;
    int64_t start_id;   /* out: its row, named by the provenance of every later finish */
} wtd_start_op;

typedef struct wtd_study_put_op { /* a study; strings borrowed until done */
    wtd_op op;
    int64_t now_ms;
    const char *study_json, *fingerprint;
    const char *idem_key; /* the request's Idempotency-Key, or NULL (its fingerprint: fingerprint) */
    int64_t size;
    int64_t study_id;   /* out: the new study (WTD_OK), the live one of the fingerprint (EXISTING),
                           the key's study (KEY_REPLAY; KEY_MISMATCH: the key names another document) */
} wtd_study_put_op;

typedef struct wtd_study_dismiss_op {
    wtd_op op;
    int64_t now_ms;
    int64_t study_id;
} wtd_study_dismiss_op;

/* ---- reads ---- */

typedef struct wtd_job {
    int64_t id;
    wtd_state status;
    int progress;
    char message[256];
    int64_t created_ms, started_ms, finished_ms, updated_ms;
    int attempts;
    char error_code[32], error_path[256], error_message[512];
    char case_sha256[65], hash[65];
    char owner[64];     /* shared stores: the node holding the lease ("" for none) */
} wtd_job;

enum wtd_text { WTD_TEXT_CASE, WTD_TEXT_RESOLVED, WTD_TEXT_RESULT, WTD_TEXT_PROVENANCE };

typedef struct wtd_store_stats {
    const char *backend;     /* "sqlite", "postgresql" */
    int version;             /* schema version */
    int writable;            /* 1 while the last transaction committed */
    int pending;             /* write operations queued and not yet committed */
    long transactions, ops;  /* write transactions run and operations carried */
    double apply_s, commit_s;/* writer time in statements and in COMMIT */
    long checkpoints;        /* SQLite: WAL checkpoints */
    long fenced;             /* writes refused because their lease was gone */
    long expired;            /* leases returned to 'accepted' by the sweeper */
    long released;           /* leases of nodes gone (no session) returned by the sweeper */
    long reconnects;         /* connections re-established after a loss */
} wtd_store_stats;

typedef struct wtd_study_row {
    int64_t id;
    char *study_json;   /* malloc'd */
    int64_t size, created_ms, updated_ms;
    int dismissed;
    int64_t expanded;   /* members submitted (jobs carrying the study) */
} wtd_study_row;

/* A member of a study: its job, status and stored result text (borrowed for the call; NULL
 * when none). */
typedef struct wtd_member_row {
    int64_t member, job_id;
    wtd_state status;
    const char *result_json;
    const char *error_message;
} wtd_member_row;

typedef struct wtd_store wtd_store;
typedef int (*wtd_member_fn)(void *user, const wtd_member_row *m); /* nonzero stops */

typedef int (*wtd_job_fn)(void *user, const wtd_job *j);    /* nonzero stops the listing */
typedef void (*wtd_id_fn)(void *user, int64_t id);
/* What a shared store tells the node: new accepted work may be waiting (wake), or job id was
 * dismissed on some node (cancel). Called from a thread of the store; must not block. */
typedef struct wtd_store_listener {
    void (*wake)(void *user);
    void (*cancel)(void *user, int64_t id);
    void *user;
} wtd_store_listener;

typedef struct wtd_store_ops {
    const char *name;
    int shared;  /* 1: several nodes share the store; workers claim with leases */
    wtd_rc (*open)(const wtd_store_config *cfg, wtd_store **out, wtd_err *e);
    /* Puts back to 'accepted' the jobs a stopped process left 'running' (SQLite: every
     * running job; shared: the leases of this node and the expired ones). */
    wtd_rc (*recover)(wtd_store *s, long *requeued, wtd_err *e);
    void (*close)(wtd_store *s);
    void (*submit)(wtd_store *s, wtd_submit_op *op);
    void (*claim)(wtd_store *s, wtd_claim_op *op);
    void (*progress)(wtd_store *s, wtd_progress_op *op);
    void (*finish)(wtd_store *s, wtd_finish_op *op);
    void (*cancel)(wtd_store *s, wtd_cancel_op *op);
    void (*requeue)(wtd_store *s, wtd_requeue_op *op);
    void (*artifact)(wtd_store *s, wtd_artifact_op *op);
    void (*probe)(wtd_store *s, wtd_probe_op *op);
    void (*server_start)(wtd_store *s, wtd_start_op *op);
    wtd_rc (*get)(wtd_store *s, int64_t id, wtd_job *j, wtd_err *e);
    /* The stored text (malloc'd, NUL-terminated, *len bytes). */
    wtd_rc (*get_text)(wtd_store *s, int64_t id, enum wtd_text what, char **out, size_t *len, wtd_err *e);
    /* The job's provenance part, its server start's part (NULL for a row older than schema
     * version 2) and its resolved case (each malloc'd). WTD_NOTFOUND: not written yet. */
    wtd_rc (*get_provenance)(wtd_store *s, int64_t id, char **job_part, char **start_part, char **resolved,
                             wtd_err *e);
    /* A cached artifact: *body malloc'd, media type copied into media[64]. */
    wtd_rc (*get_artifact)(wtd_store *s, int64_t id, const char *name, char **body, size_t *len, char media[64],
                           wtd_err *e);
    /* Jobs with id > after (in state *status when not NULL), id order, at most limit; *n listed. */
    wtd_rc (*list)(wtd_store *s, const wtd_state *status, int64_t after, int limit, wtd_job_fn cb, void *user,
                   int *n, wtd_err *e);
    wtd_rc (*counts)(wtd_store *s, long counts[WTD_STATE_COUNT], wtd_err *e);
    /* Ids of the accepted jobs in id order, *n of them: the local queue of a store that is not
     * shared (a shared store only counts them: its nodes claim their work). cb NULL: only the
     * count, in *n. */
    wtd_rc (*accepted)(wtd_store *s, wtd_id_fn cb, void *user, long *n, wtd_err *e);
    void (*stats)(wtd_store *s, wtd_store_stats *out);
    /* Shared stores (NULL otherwise): from now until close, l (copied) hears of work added and
     * jobs dismissed anywhere, and of leases returned by the sweeper. */
    void (*set_listener)(wtd_store *s, const wtd_store_listener *l);
    /* Studies (server/studies.c): the writes go through wtd_store_post (WTD_OP_STUDY_*). A
     * member is an ordinary submission (wtd_submit_op with study_id and member), batched with
     * the others in the writer's transactions; a (study, member) is inserted once, also when
     * the expanders of two nodes submit it: the second names the first's job (WTD_EXISTING). */
    void (*study_write)(wtd_store *s, wtd_op *op);
    wtd_rc (*study_get)(wtd_store *s, int64_t id, wtd_study_row *row, wtd_err *e);
    /* Live (not dismissed) studies with id > after, id order. */
    wtd_rc (*study_list)(wtd_store *s, int64_t after, int limit, int live_only, wtd_id_fn cb, void *user, wtd_err *e);
    /* Member jobs by status. */
    wtd_rc (*study_counts)(wtd_store *s, int64_t id, long counts[WTD_STATE_COUNT], wtd_err *e);
    /* The members submitted, member order, with their result texts when with_results (read
     * in pages: a large study is never held whole in memory). */
    wtd_rc (*study_members)(wtd_store *s, int64_t id, int with_results, wtd_member_fn cb, void *user, wtd_err *e);
    /* A page of them: member >= from, member order, at most limit; *n the rows passed to cb. */
    wtd_rc (*study_members_page)(wtd_store *s, int64_t id, int64_t from, int limit, int with_results, wtd_member_fn cb,
                                 void *user, int *n, wtd_err *e);
    /* Claims, or renews, the expansion of study id for this node (config node) until now_ms plus
     * the lease (config lease_s): WTD_OK when this node holds it, WTD_NOOP while another node's
     * claim has not run out, so that one node at a time submits a study's members. A store of
     * one node grants every claim. */
    wtd_rc (*study_claim)(wtd_store *s, int64_t id, int64_t now_ms, wtd_err *e);
    /* The member jobs with job id > after, id order, at most limit (GET /v1/jobs?study=ID). */
    wtd_rc (*study_jobs)(wtd_store *s, int64_t id, int64_t after, int limit, wtd_job_fn cb, void *user, int *n,
                         wtd_err *e);
} wtd_store_ops;

/* Every backend's store begins with this. */
struct wtd_store {
    const wtd_store_ops *ops;
};

extern const wtd_store_ops wtd_store_sqlite;
extern const wtd_store_ops *const wtd_store_postgresql; /* NULL when built without libpq */

/* The backend for a --store location: PostgreSQL for postgresql:// and postgres:// URLs,
 * else SQLite (a file path). */
const wtd_store_ops *wtd_store_backend(const char *path);
/* Opens the store of cfg->path with its backend and recovers it (ops->recover), the count of
 * jobs put back in *requeued (may be NULL). */
wtd_rc wtd_store_open(const wtd_store_config *cfg, wtd_store **out, long *requeued, wtd_err *e);
void wtd_store_close(wtd_store *s); /* NULL is fine */

/* Posts any typed write operation (dispatched on op->kind to the table). */
void wtd_store_post(wtd_store *s, wtd_op *op);
/* Posts op and waits until it is done (op->done is used); returns op->err.rc. */
wtd_rc wtd_store_exec(wtd_store *s, wtd_op *op);
/* Zeroes a typed operation of size bytes and sets its kind. */
void wtd_op_init(wtd_op *op, size_t size, wtd_op_kind kind);

static inline wtd_rc wtd_store_get_job(wtd_store *s, int64_t id, wtd_job *j, wtd_err *e)
{
    return s->ops->get(s, id, j, e);
}
static inline wtd_rc wtd_store_get_text(wtd_store *s, int64_t id, enum wtd_text what, char **out, size_t *len,
                                        wtd_err *e)
{
    return s->ops->get_text(s, id, what, out, len, e);
}
static inline void wtd_store_stats_get(wtd_store *s, wtd_store_stats *out) { s->ops->stats(s, out); }

#endif
