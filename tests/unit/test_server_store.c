/* test_server_store.c - the job store of wtd: migrations, submissions with the case hash and
 * the Idempotency-Key, the status machine, one result per job, group commit under concurrent
 * writers, restart recovery of jobs left running, pagination and counts. */
#include <pthread.h>
#include <sqlite3.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "embed.h"
#include "store.h"
#include "util.h"

static char dir[64], path[128];

static wtd_store *open_store(long *requeued)
{
    wtd_store_config c;
    wtd_store_config_default(&c);
    c.path = path;
    c.readers = 3;
    wtd_err e = {WTD_OK, ""};
    wtd_store *s = NULL;
    if (wtd_store_open(&c, &s, requeued, &e) != WTD_OK) printf("# open: %s\n", e.msg);
    return s;
}

static wtd_submit_op submit_op(const char *hash, const char *key, const char *fp)
{
    wtd_submit_op op;
    wtd_op_init(&op.op, sizeof op, WTD_OP_SUBMIT);
    op.now_ms = wtd_now_ms();
    op.case_json = "{\"fake\":{}}";
    op.case_len = strlen(op.case_json);
    op.resolved_json = "{\"fake\":{}}";
    op.case_sha256 = hash;
    op.hash = hash;
    op.solver_version = "fake-1";
    op.idem_key = key;
    op.idem_fp = fp;
    return op;
}

static wtd_rc exec(wtd_store *s, void *op) { return wtd_store_exec(s, (wtd_op *)op); }

/* Claims job id (accepted -> running); *found gets the state of a job it did not apply to. */
static wtd_rc start(wtd_store *s, int64_t id, wtd_state *found)
{
    wtd_claim_op op;
    wtd_op_init(&op.op, sizeof op, WTD_OP_CLAIM);
    op.job_id = id;
    op.now_ms = wtd_now_ms();
    wtd_rc rc = exec(s, &op);
    if (found) *found = op.found;
    return rc;
}

static wtd_rc dismiss(wtd_store *s, int64_t id, wtd_state *found)
{
    wtd_cancel_op op;
    wtd_op_init(&op.op, sizeof op, WTD_OP_CANCEL);
    op.job_id = id;
    op.now_ms = wtd_now_ms();
    wtd_rc rc = exec(s, &op);
    if (found) *found = op.found;
    return rc;
}

static wtd_rc finish(wtd_store *s, int64_t id, wtd_state status, const char *result)
{
    wtd_finish_op op;
    wtd_op_init(&op.op, sizeof op, WTD_OP_FINISH);
    op.job_id = id;
    op.now_ms = wtd_now_ms();
    op.status = status;
    op.progress = 100;
    op.message = "done";
    op.result_json = result;
    op.provenance_json = "{\"p\":1}";
    return exec(s, &op);
}

/* ---- concurrent writers ---- */

typedef struct burst {
    wtd_store *s;
    int base, n;
    int created;
} burst;

static void count_done(wtd_op *op)
{
    burst *b = op->user;
    if (op->err.rc == WTD_OK) __atomic_fetch_add(&b->created, 1, __ATOMIC_SEQ_CST);
    free((void *)((wtd_submit_op *)op)->hash);
    free(op);
}

static void *burst_main(void *arg)
{
    burst *b = arg;
    for (int i = 0; i < b->n; i++) {
        wtd_submit_op *op = malloc(sizeof *op);
        char *h = malloc(32);
        snprintf(h, 32, "burst-%d", b->base + i);
        *op = submit_op(h, NULL, NULL);
        op->op.done = count_done;
        op->op.user = b;
        wtd_store_post(b->s, &op->op);
    }
    return NULL;
}

static int count_cb(void *user, const wtd_job *j)
{
    int *n = user;
    (*n)++;
    return 0;
}

static int version(wtd_store *s)
{
    wtd_store_stats st;
    wtd_store_stats_get(s, &st);
    return st.version;
}

static int pending(wtd_store *s)
{
    wtd_store_stats st;
    wtd_store_stats_get(s, &st);
    return st.pending;
}

static void stats(wtd_store *s, long *tx, long *ops)
{
    wtd_store_stats st;
    wtd_store_stats_get(s, &st);
    *tx = st.transactions;
    *ops = st.ops;
}

/* Jobs listed (all, or in state *status), or -1 when the listing failed. */
static int list(wtd_store *s, const wtd_state *status, int64_t after, int limit)
{
    int n = 0, listed = 0;
    if (s->ops->list(s, status, after, limit, count_cb, &n, &listed, NULL) != WTD_OK) return -1;
    return n == listed ? n : -2;
}

/* A new job brought to state st through the store's own operations. */
static int64_t job_in(wtd_store *s, wtd_state st)
{
    static int serial;
    char hash[32];
    snprintf(hash, sizeof hash, "table-%d", ++serial);
    wtd_submit_op sub = submit_op(hash, NULL, NULL);
    if (exec(s, &sub) != WTD_OK) return 0;
    if (st == WTD_RUNNING) start(s, sub.job_id, NULL);
    if (st == WTD_SUCCEEDED || st == WTD_FAILED) finish(s, sub.job_id, st, st == WTD_SUCCEEDED ? "{}" : NULL);
    if (st == WTD_DISMISSED) dismiss(s, sub.job_id, NULL);
    return sub.job_id;
}

/* Applies the operation op (moving to `to`) to job id; its outcome. */
static wtd_rc apply_move(wtd_store *s, wtd_op_kind op, int64_t id, wtd_state to)
{
    if (op == WTD_OP_CLAIM) return start(s, id, NULL);
    if (op == WTD_OP_FINISH) return finish(s, id, to, to == WTD_SUCCEEDED ? "{}" : NULL);
    if (op == WTD_OP_CANCEL) return dismiss(s, id, NULL);
    if (op == WTD_OP_REQUEUE) {
        wtd_requeue_op r;
        wtd_op_init(&r.op, sizeof r, WTD_OP_REQUEUE);
        r.job_id = id;
        r.now_ms = wtd_now_ms();
        r.message = "test";
        return exec(s, &r);
    }
    wtd_progress_op p;
    wtd_op_init(&p.op, sizeof p, WTD_OP_PROGRESS);
    p.job_id = id;
    p.now_ms = wtd_now_ms();
    p.progress = 40;
    p.message = "stage";
    return exec(s, &p);
}

/* Every (operation, source state, target) against jobstate.c's table: a move the table lists
 * applies and ends in its target; any other changes nothing and answers WTD_NOOP. */
static void check_transition_table(wtd_store *s)
{
    static const struct { wtd_op_kind op; wtd_state to; } moves[] = {
        {WTD_OP_CLAIM, WTD_RUNNING}, {WTD_OP_PROGRESS, WTD_RUNNING}, {WTD_OP_FINISH, WTD_SUCCEEDED},
        {WTD_OP_FINISH, WTD_FAILED}, {WTD_OP_FINISH, WTD_DISMISSED}, {WTD_OP_CANCEL, WTD_DISMISSED},
        {WTD_OP_REQUEUE, WTD_ACCEPTED}};
    int agree = 0, total = 0;
    for (size_t k = 0; k < sizeof moves / sizeof moves[0]; k++) {
        for (int from = 0; from < WTD_STATE_COUNT; from++) {
            int64_t id = job_in(s, (wtd_state)from);
            wtd_rc rc = apply_move(s, moves[k].op, id, moves[k].to);
            wtd_job j;
            wtd_store_get_job(s, id, &j, NULL);
            int allowed = wtd_transition_find(moves[k].op, (wtd_state)from, moves[k].to) != NULL;
            int ok = allowed ? rc == WTD_OK && j.status == moves[k].to : rc == WTD_NOOP && j.status == (wtd_state)from;
            if (!ok)
                printf("# op %d from %s to %s: rc %s, now %s, table says %s\n", (int)moves[k].op,
                       wtd_state_name((wtd_state)from), wtd_state_name(moves[k].to), wtd_rc_name(rc),
                       wtd_state_name(j.status), allowed ? "allowed" : "refused");
            agree += ok;
            total++;
        }
    }
    CHECK_STATUS(agree, total, "the store makes exactly the moves of the transition table (%d cases)", total);
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/wt-store-XXXXXX");
    if (!mkdtemp(dir)) return 1;
    snprintf(path, sizeof path, "%s/wt.db", dir);

    long requeued = -1;
    wtd_store *s = open_store(&requeued);
    CHECK(s != NULL, "store opens on a new file");
    if (!s) return check_done();
    CHECK_STATUS(version(s), 4, "schema/store.sql and migrations 0002, 0003, 0004 applied: version 4");
    CHECK_STATUS(requeued, 0, "nothing to requeue in a new store");

    /* submissions: hash identity and idempotency keys */
    wtd_submit_op a = submit_op("h1", NULL, NULL);
    CHECK_STATUS(exec(s, &a), WTD_OK, "first submission creates a job");
    CHECK_STATUS(a.job_id, 1, "job ids start at 1");
    wtd_submit_op b = submit_op("h1", NULL, NULL);
    CHECK_STATUS(exec(s, &b), WTD_EXISTING, "same hash names the existing job");
    CHECK_STATUS(b.job_id, 1, "existing job id returned");
    wtd_submit_op c = submit_op("h2", "key-A", "fp-1");
    CHECK_STATUS(exec(s, &c), WTD_OK, "new hash with a key creates job 2");
    wtd_submit_op d = submit_op("h2", "key-A", "fp-1");
    CHECK_STATUS(exec(s, &d), WTD_KEY_REPLAY, "same key and body is a replay");
    CHECK_STATUS(d.job_id, c.job_id, "replay names the first job");
    wtd_submit_op e = submit_op("h3", "key-A", "fp-2");
    CHECK_STATUS(exec(s, &e), WTD_KEY_MISMATCH, "same key, other body is refused");
    wtd_submit_op f = submit_op("h1", "key-B", "fp-3");
    CHECK_STATUS(exec(s, &f), WTD_EXISTING, "a new key on an existing case names the existing job");

    /* status machine */
    wtd_job j;
    CHECK_STATUS(wtd_store_get_job(s, 1, &j, NULL), 0, "job 1 readable");
    CHECK(j.status == WTD_ACCEPTED, "new job is accepted (got %s)", wtd_state_name(j.status));
    CHECK_STATUS(start(s, 1, NULL), WTD_OK, "start job 1");
    wtd_store_get_job(s, 1, &j, NULL);
    CHECK(j.status == WTD_RUNNING && j.attempts == 1, "job 1 running, attempt 1");
    CHECK_STATUS(finish(s, 1, WTD_SUCCEEDED, "{\"r\":1}"), WTD_OK, "finish job 1 with a result");
    CHECK_STATUS(finish(s, 1, WTD_SUCCEEDED, "{\"r\":2}"), WTD_NOOP, "a second finish is refused");
    char *text;
    size_t len;
    CHECK_STATUS(wtd_store_get_text(s, 1, WTD_TEXT_RESULT, &text, &len, NULL), 0, "result stored");
    CHECK(text && !strcmp(text, "{\"r\":1}"), "the first result is the one kept (%s)", text ? text : "");
    free(text);
    CHECK_STATUS(wtd_store_get_text(s, 1, WTD_TEXT_PROVENANCE, &text, &len, NULL), 0, "provenance stored");
    free(text);
    wtd_state found = WTD_ACCEPTED;
    CHECK_STATUS(start(s, 1, &found), WTD_NOOP, "a claim after the finish changes nothing");
    CHECK(found == WTD_SUCCEEDED, "and reports the state it found (%s)", wtd_state_name(found));
    CHECK_STATUS(start(s, 98, NULL), WTD_NOTFOUND, "start of an unknown job");

    /* a run shorter than the running delay: accepted -> succeeded in one FINISH */
    wtd_submit_op q = submit_op("h-quick", NULL, NULL);
    CHECK_STATUS(exec(s, &q), WTD_OK, "quick job submitted");
    wtd_finish_op fq;
    wtd_op_init(&fq.op, sizeof fq, WTD_OP_FINISH);
    fq.job_id = q.job_id;
    fq.now_ms = wtd_now_ms();
    fq.started_ms = fq.now_ms - 7;
    fq.status = WTD_SUCCEEDED;
    fq.progress = 100;
    fq.result_json = "{\"r\":3}";
    fq.provenance_json = "{\"p\":3}";
    CHECK_STATUS(exec(s, &fq), WTD_OK, "an accepted job finishes directly");
    wtd_store_get_job(s, q.job_id, &j, NULL);
    CHECK(j.status == WTD_SUCCEEDED && j.attempts == 1, "succeeded at attempt 1 (%s, %d)", wtd_state_name(j.status), j.attempts);
    CHECK_STATUS(j.started_ms, fq.started_ms, "its start time comes with the FINISH");
    CHECK_STATUS(finish(s, q.job_id, WTD_SUCCEEDED, "{\"r\":4}"), WTD_NOOP, "and only once");

    /* provenance in parts: the server start, the job's part, its resolved case */
    wtd_start_op ss;
    wtd_op_init(&ss.op, sizeof ss, WTD_OP_SERVER_START);
    ss.now_ms = wtd_now_ms();
    ss.provenance_json = "{\"solver\":{\"version\":\"x\"}}";
    CHECK_STATUS(exec(s, &ss), WTD_OK, "server start recorded");
    CHECK(ss.start_id > 0, "with a row id (%lld)", (long long)ss.start_id);
    wtd_submit_op q2 = submit_op("h-quick2", NULL, NULL);
    exec(s, &q2);
    CHECK_STATUS(finish(s, q2.job_id, WTD_SUCCEEDED, "{\"r\":5}"), WTD_OK, "a job finished after it");
    char *jp, *sp, *rs;
    CHECK_STATUS(s->ops->get_provenance(s, q2.job_id, &jp, &sp, &rs, NULL), 0, "provenance parts read");
    CHECK(jp && !strcmp(jp, "{\"p\":1}"), "the job's part");
    CHECK(sp && strstr(sp, "\"version\":\"x\""), "the start's part");
    CHECK(rs && !strcmp(rs, "{\"fake\":{}}"), "the resolved case");
    free(jp);
    free(sp);
    free(rs);
    CHECK_STATUS(s->ops->get_provenance(s, q.job_id, &jp, &sp, &rs, NULL), 0, "provenance of a job before the start row");
    CHECK(jp && !sp, "has no start part");
    free(jp);
    free(sp);
    free(rs);
    CHECK_STATUS(s->ops->get_provenance(s, 2, &jp, &sp, &rs, NULL), WTD_NOTFOUND, "no provenance for job 2");
    CHECK_STATUS(wtd_store_get_text(s, 2, WTD_TEXT_RESULT, &text, &len, NULL), WTD_NOTFOUND, "no result for job 2");
    CHECK_STATUS(dismiss(s, 1, &found), WTD_NOOP, "a succeeded job is not dismissed");
    CHECK(found == WTD_SUCCEEDED, "dismiss reports the state it found");
    CHECK_STATUS(dismiss(s, 2, &found), WTD_OK, "dismiss accepted job 2");
    CHECK(found == WTD_ACCEPTED, "which was accepted");
    CHECK_STATUS(dismiss(s, 99, NULL), WTD_NOTFOUND, "dismiss unknown job");
    wtd_submit_op g = submit_op("h2", NULL, NULL);
    CHECK_STATUS(exec(s, &g), WTD_OK, "a dismissed case can be submitted anew");
    CHECK_STATUS(wtd_store_get_job(s, 12345, &j, NULL), WTD_NOTFOUND, "unknown job not found");

    /* artifacts */
    wtd_artifact_op art;
    wtd_op_init(&art.op, sizeof art, WTD_OP_ARTIFACT);
    art.job_id = 1;
    art.name = "tract.csv";
    art.media_type = "text/csv";
    art.body = "a,b\n";
    art.body_len = 4;
    CHECK_STATUS(exec(s, &art), WTD_OK, "artifact cached");
    char media[64];
    CHECK_STATUS(s->ops->get_artifact(s, 1, "tract.csv", &text, &len, media, NULL), 0, "artifact read back");
    CHECK(len == 4 && !strcmp(media, "text/csv"), "artifact body and media type");
    free(text);

    /* group commit: 4 threads x 500 submissions */
    long tx0, ops0, tx1, ops1;
    stats(s, &tx0, &ops0);
    burst bs[4];
    pthread_t th[4];
    for (int i = 0; i < 4; i++) {
        bs[i] = (burst){s, i * 500, 500, 0};
        pthread_create(&th[i], NULL, burst_main, &bs[i]);
    }
    for (int i = 0; i < 4; i++) pthread_join(th[i], NULL);
    while (pending(s) > 0) usleep(1000);
    stats(s, &tx1, &ops1);
    int created = bs[0].created + bs[1].created + bs[2].created + bs[3].created;
    CHECK_STATUS(created, 2000, "2000 concurrent submissions all committed");
    CHECK_STATUS(ops1 - ops0, 2000, "2000 operations carried");
    CHECK(tx1 - tx0 < 1000, "group commit: %ld transactions for 2000 submissions", tx1 - tx0);
    long counts[WTD_STATE_COUNT];
    CHECK_STATUS(s->ops->counts(s, counts, NULL), WTD_OK, "counts");
    CHECK_STATUS(counts[0], 2001, "accepted: the 2000 and job 5 (h2 submitted anew)");
    CHECK_STATUS(counts[2], 3, "three succeeded");
    CHECK_STATUS(counts[4], 1, "one dismissed");

    /* pagination */
    CHECK_STATUS(list(s, NULL, 0, 10), 10, "first page of 10");
    wtd_state succ = WTD_SUCCEEDED;
    CHECK_STATUS(list(s, &succ, 0, 10), 3, "status filter");
    CHECK_STATUS(list(s, NULL, 2000, 1000), 5, "after=2000 leaves jobs 2001..2005");

    /* a crash with jobs running: start two, close without finishing, reopen */
    start(s, 5, NULL);
    start(s, 6, NULL);
    wtd_store_close(s);
    s = open_store(&requeued);
    CHECK(s != NULL, "store reopens");
    if (!s) return check_done();
    CHECK_STATUS(requeued, 2, "two running jobs put back to accepted");
    wtd_store_get_job(s, 5, &j, NULL);
    CHECK(j.status == WTD_ACCEPTED && j.started_ms == 0, "job 5 accepted again, start time cleared");
    wtd_store_get_job(s, 1, &j, NULL);
    CHECK(j.status == WTD_SUCCEEDED, "succeeded job untouched by the restart");
    check_transition_table(s);
    wtd_store_close(s);

    /* a database from a newer wtd is refused */
    sqlite3 *db;
    sqlite3_open(path, &db);
    sqlite3_exec(db, "PRAGMA user_version = 99", NULL, NULL, NULL);
    sqlite3_close(db);
    s = open_store(NULL);
    CHECK(s == NULL, "schema version 99 refused");
    wtd_store_close(s);

    /* a store of schema version 1 with jobs in it migrates to version 2 */
    snprintf(path, sizeof path, "%s/v1.db", dir);
    sqlite3_open(path, &db);
    const wtd_embedded *v1 = wtd_embedded_find("schema/store.sql");
    int ok1 = v1 && sqlite3_exec(db, v1->data, NULL, NULL, NULL) == SQLITE_OK &&
              sqlite3_exec(db,
                           "PRAGMA user_version = 1;"
                           "INSERT INTO jobs (id, status, case_json, resolved_json, case_sha256, hash, solver_version,"
                           " created_ms, updated_ms) VALUES"
                           " (1, 'accepted', '{\"c\":1}', '{\"r\":1}', 's1', 'H1', 'v', 1, 1),"
                           " (2, 'succeeded', '{\"c\":2}', '{\"r\":2}', 's2', 'H2', 'v', 1, 1),"
                           " (3, 'failed', '{\"c\":3}', '{\"r\":3}', 's3', 'H3', 'v', 1, 1);"
                           "INSERT INTO results VALUES (2, '{\"depth_m\":0.1}', 2);"
                           "INSERT INTO provenance VALUES (2, '{\"whole\":true}');",
                           NULL, NULL, NULL) == SQLITE_OK;
    sqlite3_close(db);
    CHECK(ok1, "a version 1 store with three jobs");
    s = open_store(NULL);
    CHECK(s != NULL, "opens");
    if (!s) return check_done();
    CHECK_STATUS(version(s), 4, "migrated to version 4");
    CHECK_STATUS(wtd_store_get_text(s, 1, WTD_TEXT_CASE, &text, &len, NULL), 0, "the case of job 1 moved");
    CHECK(text && !strcmp(text, "{\"c\":1}"), "unchanged (%s)", text ? text : "");
    free(text);
    CHECK_STATUS(wtd_store_get_text(s, 3, WTD_TEXT_RESOLVED, &text, &len, NULL), 0, "the resolved case of job 3 moved");
    free(text);
    wtd_submit_op m1 = submit_op("H1", NULL, NULL), m2 = submit_op("H2", NULL, NULL), m3 = submit_op("H3", NULL, NULL);
    CHECK_STATUS(exec(s, &m1), WTD_EXISTING, "the accepted job's hash is still live");
    CHECK_STATUS(m1.job_id, 1, "and names job 1");
    CHECK_STATUS(exec(s, &m2), WTD_EXISTING, "the succeeded job's hash is still live");
    CHECK_STATUS(exec(s, &m3), WTD_OK, "the failed job's case can be submitted anew");
    CHECK_STATUS(s->ops->get_provenance(s, 2, &jp, &sp, &rs, NULL), 0, "the old provenance row reads");
    CHECK(jp && !strcmp(jp, "{\"whole\":true}") && !sp, "as the whole document it was");
    free(jp);
    free(sp);
    free(rs);
    /* a failed job leaves the index too */
    wtd_finish_op fl;
    wtd_op_init(&fl.op, sizeof fl, WTD_OP_FINISH);
    fl.job_id = m3.job_id;
    fl.now_ms = wtd_now_ms();
    fl.status = WTD_FAILED;
    fl.error_code = "solver";
    CHECK_STATUS(exec(s, &fl), WTD_OK, "the new job fails");
    wtd_submit_op m4 = submit_op("H3", NULL, NULL);
    CHECK_STATUS(exec(s, &m4), WTD_OK, "and its case can be submitted once more");
    CHECK(m4.job_id != m3.job_id, "as a new job");
    wtd_store_close(s);

    char cmd[200];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0) printf("# could not remove %s\n", dir);
    return check_done();
}
