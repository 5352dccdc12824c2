/* test_server_jobs.c - the worker pool of wtd with a stand-in solver (server_fake.h): every
 * queued job is solved once, failures and the time limit become 'failed' with their code,
 * cancel reaches a running job within 100 ms and takes a queued one out, the queue bound
 * holds, and a stop puts the running job back to 'accepted' for the next start. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "jobs.h"
#include "provenance.h"
#include "server_fake.h"
#include "store.h"
#include "util.h"

static wtd_store *st;

static int64_t submit(const char *case_json)
{
    static int serial;
    char hash[32];
    snprintf(hash, sizeof hash, "h%d", ++serial);
    wtd_submit_op op;
    wtd_op_init(&op.op, sizeof op, WTD_OP_SUBMIT);
    op.now_ms = wtd_now_ms();
    op.case_json = case_json;
    op.case_len = strlen(case_json);
    op.resolved_json = case_json;
    op.case_sha256 = hash;
    op.hash = hash;
    op.solver_version = "fake-1";
    return wtd_store_exec(st, &op.op) == WTD_OK ? op.job_id : 0;
}

/* Waits (at most timeout_s) until job id has status; returns 1 when it has. */
static int wait_status(int64_t id, wtd_state status, double timeout_s, wtd_job *j)
{
    double end = wtd_mono_s() + timeout_s;
    do {
        if (wtd_store_get_job(st, id, j, NULL) == WTD_OK && j->status == status) return 1;
        usleep(2000);
    } while (wtd_mono_s() < end);
    return 0;
}

static int pending(void)
{
    wtd_store_stats s;
    wtd_store_stats_get(st, &s);
    return s.pending;
}

static wtd_jobs *start(int workers, int queue_max, double timeout_s)
{
    wtd_jobs_config c = {.workers = workers, .queue_max = queue_max, .backlog_max = queue_max,
                         .job_timeout_s = timeout_s, .host = "test"};
    static wtd_metrics m;
    wtd_jobs *q = NULL;
    wtd_err e;
    if (wtd_jobs_start(&c, st, &fake_engine, &m, &q, &e) != WTD_OK) printf("# %s\n", e.msg);
    return q;
}

int main(void)
{
    char dir[64] = "/tmp/wt-jobs-XXXXXX", path[128];
    if (!mkdtemp(dir)) return 1;
    snprintf(path, sizeof path, "%s/wt.db", dir);
    wtd_store_config sc;
    wtd_store_config_default(&sc);
    sc.path = path;
    sc.readers = 4;
    wtd_err err;
    if (wtd_store_open(&sc, &st, NULL, &err) != WTD_OK) {
        printf("not ok - store: %s\n", err.msg);
        return 1;
    }
    wtd_jobs *q = start(2, 40, 0.3);
    CHECK(q != NULL, "pool starts");
    if (!q) return check_done();
    CHECK_STATUS(wtd_jobs_alive(q), 2, "two workers alive");

    /* 30 quick jobs */
    int64_t ids[30];
    int places = 0;
    for (int i = 0; i < 30; i++) {
        char c[64];
        snprintf(c, sizeof c, "{\"fake\":{\"ms\":%d,\"n\":2}}", 1 + i % 3);
        places += wtd_jobs_reserve(q);
        ids[i] = submit(c);
        wtd_jobs_enqueue(q, ids[i]);
    }
    CHECK_STATUS(places, 30, "30 queue places reserved");
    int done = 0;
    wtd_job j;
    for (int i = 0; i < 30; i++) done += wait_status(ids[i], WTD_SUCCEEDED, 5.0, &j);
    CHECK_STATUS(done, 30, "all 30 jobs succeeded");
    CHECK_STATUS(j.attempts, 1, "each solved once");
    CHECK_STATUS(j.progress, 100, "progress 100 at the end");
    char *text;
    size_t len;
    CHECK_STATUS(wtd_store_get_text(st, ids[29], WTD_TEXT_RESULT, &text, &len, NULL), WTD_OK, "result stored");
    CHECK(text && strstr(text, "\"depth_m\""), "result is the solver's document");
    free(text);
    char *jp = NULL, *sp = NULL, *rs = NULL;
    CHECK_STATUS(st->ops->get_provenance(st, ids[29], &jp, &sp, &rs, NULL), WTD_OK, "provenance stored");
    CHECK(jp && strlen(jp) < 1024, "the job's own part is small (%zu bytes)", jp ? strlen(jp) : 0);
    CHECK(sp != NULL, "and names the server start");
    text = jp ? wtd_provenance_document(jp, sp, rs) : NULL;
    free(jp);
    free(sp);
    free(rs);
    json_t *prov = text ? json_loads(text, 0, NULL) : NULL;
    CHECK(prov && !strcmp(json_string_value(json_object_get(json_object_get(prov, "solver"), "version")), "fake-1"),
          "provenance names the solver version");
    CHECK(prov && json_integer_value(json_object_get(json_object_get(prov, "counters"), "ode_steps")) == 2,
          "provenance carries the step count");
    CHECK(prov && json_is_string(json_object_get(json_object_get(prov, "libraries"), "sqlite")),
          "provenance carries library versions");
    CHECK(prov && !strcmp(json_string_value(json_object_get(prov, "host")), "test"), "and the host");
    CHECK(prov && json_is_object(json_object_get(prov, "resolved_case")), "and the resolved case");
    CHECK(prov && !strcmp(json_string_value(json_object_get(json_object_get(json_object_get(prov, "methods"),
                                                                            "penetration"), "method")), "fake"),
          "and the method that ran");
    json_decref(prov);
    free(text);

    /* a failing job */
    wtd_jobs_reserve(q);
    int64_t bad = submit("{\"fake\":{\"ms\":1,\"fail\":true}}");
    wtd_jobs_enqueue(q, bad);
    CHECK(wait_status(bad, WTD_FAILED, 5.0, &j), "a solver failure ends 'failed'");
    CHECK(!strcmp(j.error_path, "/fake/fail"), "its error path is kept (%s)", j.error_path);

    /* the time limit */
    wtd_jobs_reserve(q);
    int64_t slow = submit("{\"fake\":{\"ms\":20000,\"n\":20000}}");
    double t0 = wtd_mono_s();
    wtd_jobs_enqueue(q, slow);
    CHECK(wait_status(slow, WTD_FAILED, 5.0, &j), "a job over the time limit fails");
    CHECK(!strcmp(j.error_code, "timeout"), "with code timeout (%s)", j.error_code);
    CHECK(wtd_mono_s() - t0 < 3.0, "well before the 20 s it asked for");

    /* cancel a running job */
    wtd_jobs_stop(q, 0);
    wtd_jobs_free(q);
    q = start(2, 40, 60);
    wtd_jobs_reserve(q);
    int64_t longj = submit("{\"fake\":{\"ms\":20000,\"n\":20000}}");
    wtd_jobs_enqueue(q, longj);
    int prog;
    double end = wtd_mono_s() + 5;
    while (!wtd_jobs_live(q, longj, &prog, NULL, 0, NULL) && wtd_mono_s() < end) usleep(1000);
    usleep(20000);
    CHECK(wtd_jobs_live(q, longj, &prog, NULL, 0, NULL), "long job is running");
    t0 = wtd_mono_s();
    CHECK_STATUS(wtd_jobs_cancel(q, longj), 2, "cancel reaches the running job");
    while (wtd_jobs_live(q, longj, &prog, NULL, 0, NULL) && wtd_mono_s() < t0 + 5) usleep(500);
    double dt = wtd_mono_s() - t0;
    CHECK(dt < 0.1, "the worker let go of it within 100 ms (%.1f ms)", dt * 1e3);

    /* cancel a queued job: two long ones hold both workers */
    int64_t hold[2];
    for (int i = 0; i < 2; i++) {
        wtd_jobs_reserve(q);
        char c[64];
        snprintf(c, sizeof c, "{\"fake\":{\"ms\":20000,\"n\":20000,\"k\":%d}}", i);
        hold[i] = submit(c);
        wtd_jobs_enqueue(q, hold[i]);
    }
    wtd_jobs_reserve(q);
    int64_t queued = submit("{\"fake\":{\"ms\":1,\"k\":9}}");
    wtd_jobs_enqueue(q, queued);
    end = wtd_mono_s() + 5;
    while (wtd_jobs_running(q) < 2 && wtd_mono_s() < end) usleep(1000);
    CHECK_STATUS(wtd_jobs_queued(q), 1, "third job waits");
    CHECK_STATUS(wtd_jobs_cancel(q, queued), 1, "cancel takes it out of the queue");
    CHECK_STATUS(wtd_jobs_queued(q), 0, "queue empty");

    /* the bound: backlog_max (40 here) accepted jobs in the store, counted every 0.1 s */
    usleep(250000);
    long counts[WTD_STATE_COUNT];
    CHECK_STATUS(st->ops->counts(st, counts, NULL), WTD_OK, "counts");
    int got = 0;
    while (wtd_jobs_reserve(q) && got < 100) got++;
    CHECK_STATUS(got, 40 - (int)counts[WTD_ACCEPTED], "backlog_max = 40: places for 40 less the %ld accepted in the store",
                 counts[WTD_ACCEPTED]);
    for (int i = 0; i < got; i++) wtd_jobs_release(q);
    CHECK(wtd_jobs_retry_after(q) >= 1, "Retry-After at least 1 s");

    /* stop with both workers busy: the jobs go back to accepted */
    wtd_jobs_stop(q, 0.05);
    wtd_jobs_free(q);
    while (pending() > 0) usleep(1000);
    int back = 0;
    for (int i = 0; i < 2; i++) back += wtd_store_get_job(st, hold[i], &j, NULL) == WTD_OK && j.status == WTD_ACCEPTED;
    CHECK_STATUS(back, 2, "running jobs requeued at stop");

    /* the next start picks them up from the store */
    q = start(2, 40, 0.2);
    CHECK(q && wtd_jobs_queued(q) + wtd_jobs_running(q) >= 2, "a new pool finds the accepted jobs");
    int ended = 0;
    for (int i = 0; i < 2; i++) ended += wait_status(hold[i], WTD_FAILED, 5.0, &j);
    CHECK_STATUS(ended, 2, "and runs them (to the time limit here)");
    wtd_jobs_stop(q, 0);
    wtd_jobs_free(q);
    wtd_store_close(st);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0) printf("# could not remove %s\n", dir);
    return check_done();
}
