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

static wtd_store *open_store(int *requeued)
{
    wtd_store_config c;
    wtd_store_config_default(&c);
    c.path = path;
    c.readers = 3;
    char err[256] = "";
    wtd_store *s = NULL;
    if (wtd_store_open(&c, &s, requeued, err, sizeof err) != 0) printf("# open: %s\n", err);
    return s;
}

static wtd_op submit_op(const char *hash, const char *key, const char *fp)
{
    wtd_op op;
    memset(&op, 0, sizeof op);
    op.kind = WTD_OP_SUBMIT;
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

static enum wtd_op_rc simple(wtd_store *s, enum wtd_op_kind k, int64_t id, wtd_op *out)
{
    wtd_op op;
    memset(&op, 0, sizeof op);
    op.kind = k;
    op.job_id = id;
    op.now_ms = wtd_now_ms();
    enum wtd_op_rc rc = wtd_store_exec(s, &op);
    if (out) *out = op;
    return rc;
}

static enum wtd_op_rc finish(wtd_store *s, int64_t id, const char *status, const char *result)
{
    wtd_op op;
    memset(&op, 0, sizeof op);
    op.kind = WTD_OP_FINISH;
    op.job_id = id;
    op.now_ms = wtd_now_ms();
    op.status = status;
    op.progress = 100;
    op.message = "done";
    op.result_json = result;
    op.provenance_json = "{\"p\":1}";
    return wtd_store_exec(s, &op);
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
    if (op->rc == WTD_RC_OK) __atomic_fetch_add(&b->created, 1, __ATOMIC_SEQ_CST);
    free((void *)op->hash);
    free(op);
}

static void *burst_main(void *arg)
{
    burst *b = arg;
    for (int i = 0; i < b->n; i++) {
        wtd_op *op = malloc(sizeof *op);
        char *h = malloc(32);
        snprintf(h, 32, "burst-%d", b->base + i);
        *op = submit_op(h, NULL, NULL);
        op->done = count_done;
        op->user = b;
        wtd_store_post(b->s, op);
    }
    return NULL;
}

static int count_cb(void *user, const wtd_job *j)
{
    int *n = user;
    (*n)++;
    return 0;
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/wt-store-XXXXXX");
    if (!mkdtemp(dir)) return 1;
    snprintf(path, sizeof path, "%s/wt.db", dir);

    int requeued = -1;
    wtd_store *s = open_store(&requeued);
    CHECK(s != NULL, "store opens on a new file");
    if (!s) return check_done();
    CHECK_STATUS(wtd_store_version(s), 2, "schema/store.sql and migration 0002 applied: version 2");
    CHECK_STATUS(requeued, 0, "nothing to requeue in a new store");

    /* submissions: hash identity and idempotency keys */
    wtd_op a = submit_op("h1", NULL, NULL);
    CHECK_STATUS(wtd_store_exec(s, &a), WTD_RC_OK, "first submission creates a job");
    CHECK_STATUS(a.job_id, 1, "job ids start at 1");
    wtd_op b = submit_op("h1", NULL, NULL);
    CHECK_STATUS(wtd_store_exec(s, &b), WTD_RC_EXISTING, "same hash names the existing job");
    CHECK_STATUS(b.job_id, 1, "existing job id returned");
    wtd_op c = submit_op("h2", "key-A", "fp-1");
    CHECK_STATUS(wtd_store_exec(s, &c), WTD_RC_OK, "new hash with a key creates job 2");
    wtd_op d = submit_op("h2", "key-A", "fp-1");
    CHECK_STATUS(wtd_store_exec(s, &d), WTD_RC_KEY_REPLAY, "same key and body is a replay");
    CHECK_STATUS(d.job_id, c.job_id, "replay names the first job");
    wtd_op e = submit_op("h3", "key-A", "fp-2");
    CHECK_STATUS(wtd_store_exec(s, &e), WTD_RC_KEY_MISMATCH, "same key, other body is refused");
    wtd_op f = submit_op("h1", "key-B", "fp-3");
    CHECK_STATUS(wtd_store_exec(s, &f), WTD_RC_EXISTING, "a new key on an existing case names the existing job");

    /* status machine */
    wtd_job j;
    CHECK_STATUS(wtd_store_get_job(s, 1, &j), 0, "job 1 readable");
    CHECK(!strcmp(j.status, "accepted"), "new job is accepted (got %s)", j.status);
    CHECK_STATUS(simple(s, WTD_OP_START, 1, NULL), WTD_RC_OK, "start job 1");
    wtd_store_get_job(s, 1, &j);
    CHECK(!strcmp(j.status, "running") && j.attempts == 1, "job 1 running, attempt 1");
    CHECK_STATUS(finish(s, 1, "succeeded", "{\"r\":1}"), WTD_RC_OK, "finish job 1 with a result");
    CHECK_STATUS(finish(s, 1, "succeeded", "{\"r\":2}"), WTD_RC_NOOP, "a second finish is refused");
    char *text;
    size_t len;
    CHECK_STATUS(wtd_store_get_text(s, 1, WTD_TEXT_RESULT, &text, &len), 0, "result stored");
    CHECK(text && !strcmp(text, "{\"r\":1}"), "the first result is the one kept (%s)", text ? text : "");
    free(text);
    CHECK_STATUS(wtd_store_get_text(s, 1, WTD_TEXT_PROVENANCE, &text, &len), 0, "provenance stored");
    free(text);
    wtd_op late;
    CHECK_STATUS(simple(s, WTD_OP_START, 1, &late), WTD_RC_NOOP, "a START after the FINISH changes nothing");
    CHECK(!strcmp(late.prev_status, "succeeded"), "and reports the status it found (%s)", late.prev_status);
    CHECK_STATUS(simple(s, WTD_OP_START, 98, NULL), WTD_RC_NOTFOUND, "start of an unknown job");

    /* a run shorter than the running delay: accepted -> succeeded in one FINISH */
    wtd_op q = submit_op("h-quick", NULL, NULL);
    CHECK_STATUS(wtd_store_exec(s, &q), WTD_RC_OK, "quick job submitted");
    wtd_op fq;
    memset(&fq, 0, sizeof fq);
    fq.kind = WTD_OP_FINISH;
    fq.job_id = q.job_id;
    fq.now_ms = wtd_now_ms();
    fq.started_ms = fq.now_ms - 7;
    fq.status = "succeeded";
    fq.progress = 100;
    fq.result_json = "{\"r\":3}";
    fq.provenance_json = "{\"p\":3}";
    CHECK_STATUS(wtd_store_exec(s, &fq), WTD_RC_OK, "an accepted job finishes directly");
    wtd_store_get_job(s, q.job_id, &j);
    CHECK(!strcmp(j.status, "succeeded") && j.attempts == 1, "succeeded at attempt 1 (%s, %d)", j.status, j.attempts);
    CHECK_STATUS(j.started_ms, fq.started_ms, "its start time comes with the FINISH");
    CHECK_STATUS(finish(s, q.job_id, "succeeded", "{\"r\":4}"), WTD_RC_NOOP, "and only once");

    /* provenance in parts: the server start, the job's part, its resolved case */
    wtd_op ss;
    memset(&ss, 0, sizeof ss);
    ss.kind = WTD_OP_SERVER_START;
    ss.now_ms = wtd_now_ms();
    ss.provenance_json = "{\"solver\":{\"version\":\"x\"}}";
    CHECK_STATUS(wtd_store_exec(s, &ss), WTD_RC_OK, "server start recorded");
    CHECK(ss.job_id > 0, "with a row id (%lld)", (long long)ss.job_id);
    wtd_op q2 = submit_op("h-quick2", NULL, NULL);
    wtd_store_exec(s, &q2);
    CHECK_STATUS(finish(s, q2.job_id, "succeeded", "{\"r\":5}"), WTD_RC_OK, "a job finished after it");
    char *jp, *sp, *rs;
    CHECK_STATUS(wtd_store_get_provenance(s, q2.job_id, &jp, &sp, &rs), 0, "provenance parts read");
    CHECK(jp && !strcmp(jp, "{\"p\":1}"), "the job's part");
    CHECK(sp && strstr(sp, "\"version\":\"x\""), "the start's part");
    CHECK(rs && !strcmp(rs, "{\"fake\":{}}"), "the resolved case");
    free(jp);
    free(sp);
    free(rs);
    CHECK_STATUS(wtd_store_get_provenance(s, q.job_id, &jp, &sp, &rs), 0, "provenance of a job before the start row");
    CHECK(jp && !sp, "has no start part");
    free(jp);
    free(sp);
    free(rs);
    CHECK_STATUS(wtd_store_get_provenance(s, 2, &jp, &sp, &rs), WTD_RC_NOTFOUND, "no provenance for job 2");
    CHECK_STATUS(wtd_store_get_text(s, 2, WTD_TEXT_RESULT, &text, &len), WTD_RC_NOTFOUND, "no result for job 2");
    wtd_op out;
    CHECK_STATUS(simple(s, WTD_OP_DISMISS, 1, &out), WTD_RC_NOOP, "a succeeded job is not dismissed");
    CHECK(!strcmp(out.prev_status, "succeeded"), "dismiss reports the status it found");
    CHECK_STATUS(simple(s, WTD_OP_DISMISS, 2, NULL), WTD_RC_OK, "dismiss accepted job 2");
    CHECK_STATUS(simple(s, WTD_OP_DISMISS, 99, NULL), WTD_RC_NOTFOUND, "dismiss unknown job");
    wtd_op g = submit_op("h2", NULL, NULL);
    CHECK_STATUS(wtd_store_exec(s, &g), WTD_RC_OK, "a dismissed case can be submitted anew");
    CHECK_STATUS(wtd_store_get_job(s, 12345, &j), WTD_RC_NOTFOUND, "unknown job not found");

    /* artifacts */
    wtd_op art;
    memset(&art, 0, sizeof art);
    art.kind = WTD_OP_ARTIFACT;
    art.job_id = 1;
    art.name = "tract.csv";
    art.media_type = "text/csv";
    art.body = "a,b\n";
    art.body_len = 4;
    CHECK_STATUS(wtd_store_exec(s, &art), WTD_RC_OK, "artifact cached");
    char media[64];
    CHECK_STATUS(wtd_store_get_artifact(s, 1, "tract.csv", &text, &len, media), 0, "artifact read back");
    CHECK(len == 4 && !strcmp(media, "text/csv"), "artifact body and media type");
    free(text);

    /* group commit: 4 threads x 500 submissions */
    long tx0, ops0, tx1, ops1;
    wtd_store_stats(s, &tx0, &ops0);
    burst bs[4];
    pthread_t th[4];
    for (int i = 0; i < 4; i++) {
        bs[i] = (burst){s, i * 500, 500, 0};
        pthread_create(&th[i], NULL, burst_main, &bs[i]);
    }
    for (int i = 0; i < 4; i++) pthread_join(th[i], NULL);
    while (wtd_store_pending(s) > 0) usleep(1000);
    wtd_store_stats(s, &tx1, &ops1);
    int created = bs[0].created + bs[1].created + bs[2].created + bs[3].created;
    CHECK_STATUS(created, 2000, "2000 concurrent submissions all committed");
    CHECK_STATUS(ops1 - ops0, 2000, "2000 operations carried");
    CHECK(tx1 - tx0 < 1000, "group commit: %ld transactions for 2000 submissions", tx1 - tx0);
    long counts[5];
    CHECK_STATUS(wtd_store_counts(s, counts), 0, "counts");
    CHECK_STATUS(counts[0], 2001, "accepted: the 2000 and job 5 (h2 submitted anew)");
    CHECK_STATUS(counts[2], 3, "three succeeded");
    CHECK_STATUS(counts[4], 1, "one dismissed");

    /* pagination */
    int n = 0;
    CHECK_STATUS(wtd_store_list(s, NULL, 0, 10, count_cb, &n), 10, "first page of 10");
    n = 0;
    CHECK_STATUS(wtd_store_list(s, "succeeded", 0, 10, count_cb, &n), 3, "status filter");
    n = 0;
    CHECK_STATUS(wtd_store_list(s, NULL, 2000, 1000, count_cb, &n), 5, "after=2000 leaves jobs 2001..2005");

    /* a crash with jobs running: start two, close without finishing, reopen */
    simple(s, WTD_OP_START, 5, NULL);
    simple(s, WTD_OP_START, 6, NULL);
    wtd_store_close(s);
    s = open_store(&requeued);
    CHECK(s != NULL, "store reopens");
    if (!s) return check_done();
    CHECK_STATUS(requeued, 2, "two running jobs put back to accepted");
    wtd_store_get_job(s, 5, &j);
    CHECK(!strcmp(j.status, "accepted") && j.started_ms == 0, "job 5 accepted again, start time cleared");
    wtd_store_get_job(s, 1, &j);
    CHECK(!strcmp(j.status, "succeeded"), "succeeded job untouched by the restart");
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
    CHECK_STATUS(wtd_store_version(s), 2, "migrated to version 2");
    CHECK_STATUS(wtd_store_get_text(s, 1, WTD_TEXT_CASE, &text, &len), 0, "the case of job 1 moved");
    CHECK(text && !strcmp(text, "{\"c\":1}"), "unchanged (%s)", text ? text : "");
    free(text);
    CHECK_STATUS(wtd_store_get_text(s, 3, WTD_TEXT_RESOLVED, &text, &len), 0, "the resolved case of job 3 moved");
    free(text);
    wtd_op m1 = submit_op("H1", NULL, NULL), m2 = submit_op("H2", NULL, NULL), m3 = submit_op("H3", NULL, NULL);
    CHECK_STATUS(wtd_store_exec(s, &m1), WTD_RC_EXISTING, "the accepted job's hash is still live");
    CHECK_STATUS(m1.job_id, 1, "and names job 1");
    CHECK_STATUS(wtd_store_exec(s, &m2), WTD_RC_EXISTING, "the succeeded job's hash is still live");
    CHECK_STATUS(wtd_store_exec(s, &m3), WTD_RC_OK, "the failed job's case can be submitted anew");
    CHECK_STATUS(wtd_store_get_provenance(s, 2, &jp, &sp, &rs), 0, "the old provenance row reads");
    CHECK(jp && !strcmp(jp, "{\"whole\":true}") && !sp, "as the whole document it was");
    free(jp);
    free(sp);
    free(rs);
    /* a failed job leaves the index too */
    wtd_op fl;
    memset(&fl, 0, sizeof fl);
    fl.kind = WTD_OP_FINISH;
    fl.job_id = m3.job_id;
    fl.now_ms = wtd_now_ms();
    fl.status = "failed";
    fl.error_code = "solver";
    CHECK_STATUS(wtd_store_exec(s, &fl), WTD_RC_OK, "the new job fails");
    wtd_op m4 = submit_op("H3", NULL, NULL);
    CHECK_STATUS(wtd_store_exec(s, &m4), WTD_RC_OK, "and its case can be submitted once more");
    CHECK(m4.job_id != m3.job_id, "as a new job");
    wtd_store_close(s);

    char cmd[200];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0) printf("# could not remove %s\n", dir);
    return check_done();
}
