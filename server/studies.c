/* studies.c - the study expander of wtd and the finish hook of its members (studies.h).
 *
 * One thread walks the live studies and submits their next members as ordinary jobs while the
 * queue has room (at most half of it, so that single submissions still find places): the
 * member's inputs from the study's cursor (the seed and the member index alone decide them),
 * its case document, parsed once and handed to the worker with the job. The submission carries
 * (study, member) into the job row in the same transaction. Once committed the member's job is
 * remembered until it finishes: its worker then stores the member's responses instead of the
 * whole result (the finish hook), unless the study keeps whole results. A member whose case
 * is invalid (a draw outside a field's range) is submitted as it is and fails with the case's
 * error, so it is counted and keeps its error. After a restart the members already submitted
 * are read back from the store (one job a member) and the expansion goes on from there.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "studies_impl.h"
#include "jsonout.h"
#include "util.h"

#define MAX_INPUTS 256
/* Submissions posted to the store and not yet committed, at most: each holds its member's
 * parsed case, so a slow store (PostgreSQL, a round trip a batch) cannot pile them up. */
#define MAX_INFLIGHT 256

/* ---- the map of members submitted and not finished: job id -> (study, member) ---- */

static size_t slot_of(int64_t id, size_t cap) { return (size_t)((uint64_t)id * 0x9e3779b97f4a7c15ULL >> 17) & (cap - 1); }

static int map_put(wtd_studies *st, int64_t job_id, active *a, size_t member)
{
    if (2 * (st->map_n + 1) > st->map_cap) {
        size_t cap = st->map_cap ? 2 * st->map_cap : 1024;
        member_ref *m = calloc(cap, sizeof *m);
        if (!m) return -1;
        for (size_t i = 0; i < st->map_cap; i++) {
            if (!st->map[i].job_id) continue;
            size_t k = slot_of(st->map[i].job_id, cap);
            while (m[k].job_id) k = (k + 1) & (cap - 1);
            m[k] = st->map[i];
        }
        free(st->map);
        st->map = m;
        st->map_cap = cap;
    }
    size_t k = slot_of(job_id, st->map_cap);
    while (st->map[k].job_id && st->map[k].job_id != job_id) k = (k + 1) & (st->map_cap - 1);
    if (!st->map[k].job_id) st->map_n++;
    st->map[k] = (member_ref){job_id, a, member};
    return 0;
}

/* Removes job_id (backward-shift deletion keeps the probe chains whole): 1 found, 0 not. */
static int map_take(wtd_studies *st, int64_t job_id, member_ref *out)
{
    if (!st->map_cap) return 0;
    size_t mask = st->map_cap - 1, k = slot_of(job_id, st->map_cap);
    while (st->map[k].job_id && st->map[k].job_id != job_id) k = (k + 1) & mask;
    if (!st->map[k].job_id) return 0;
    *out = st->map[k];
    for (size_t j = (k + 1) & mask; st->map[j].job_id; j = (j + 1) & mask) {
        size_t home = slot_of(st->map[j].job_id, st->map_cap);
        if (((j - home) & mask) >= ((j - k) & mask)) { /* home is not in (k, j]: move it to k */
            st->map[k] = st->map[j];
            k = j;
        }
    }
    st->map[k].job_id = 0;
    st->map_n--;
    return 1;
}

/* ---- submitting a member ---- */

typedef struct member_op {
    wtd_submit_op op;
    wtd_studies *st;
    active *a;
    size_t member;
    char *text, *canon;
    void *c; /* the parsed case for the worker (NULL: the worker parses the stored text) */
    char sha[65], hash[65];
} member_op;

static void member_free(member_op *m)
{
    if (m->c) m->st->eng->case_free(m->c);
    free(m->text);
    free(m->canon);
    free(m);
}

/* The writer committed (or failed) the member's job: remember it, then queue it. */
static void member_committed(wtd_op *op)
{
    member_op *m = (member_op *)op;
    wtd_studies *st = m->st;
    /* WTD_EXISTING: the member's job was submitted before (by another node's expander, or by
     * this node before a restart); its id is in the op, and the job waits in the store, where
     * the workers that claim from it find it, so it is mapped but not queued here */
    int existing = op->err.rc == WTD_EXISTING;
    int ok = op->err.rc == WTD_OK || existing;
    pthread_mutex_lock(&st->mu);
    if (ok && map_put(st, m->op.job_id, m->a, m->member) != 0)
        fprintf(stderr, "wtd: study %lld member %zu: out of memory; its whole result will be stored\n", (long long)m->a->id, m->member);
    m->a->inflight--;
    st->inflight--;
    pthread_cond_broadcast(&st->wake);
    pthread_mutex_unlock(&st->mu);
    if (existing) {
        wtd_jobs_release(st->jobs);
    } else if (!ok) {
        fprintf(stderr, "wtd: study %lld member %zu: not submitted (%s): %s; it is submitted again at the next start\n",
                (long long)m->a->id, m->member, wtd_rc_name(op->err.rc), op->err.msg);
        wtd_jobs_release(st->jobs);
    } else if (m->c && wtd_jobs_case_reserve(st->jobs)) {
        wtd_jobs_enqueue_case(st->jobs, m->op.job_id, m->c, m->sha, m->hash);
        m->c = NULL;
    } else {
        wtd_jobs_enqueue(st->jobs, m->op.job_id);
    }
    member_free(m);
}

/* The member's case text, parsed case and hashes; the job hash names the study and member, so
 * that two members with equal cases are two jobs. */
static member_op *build_member(wtd_studies *st, active *a, size_t i, const double *x)
{
    member_op *m = calloc(1, sizeof *m);
    json_t *doc = wt_study_member_document(a->s, x);
    if (m) m->text = doc ? json_dumps(doc, JSON_COMPACT | JSON_REAL_PRECISION(17)) : NULL;
    json_decref(doc);
    if (!m || !m->text) {
        free(m);
        return NULL;
    }
    m->st = st;
    m->a = a;
    m->member = i;
    wt_error err;
    wt_error_clear(&err);
    if (st->eng->parse(m->text, strlen(m->text), &m->c, &err) == WT_OK) m->canon = st->eng->canonical(m->c);
    else m->canon = strdup(m->text); /* invalid: the worker parses it again and fails the member with the error */
    if (!m->canon) {
        member_free(m);
        return NULL;
    }
    char tag[64];
    snprintf(tag, sizeof tag, "study %lld member %zu", (long long)a->id, i);
    const char *ver = st->eng->version();
    const void *parts[5] = {m->canon, "", ver, "", tag};
    size_t lens[5] = {strlen(m->canon), 1, strlen(ver), 1, strlen(tag)};
    wtd_sha256_hex(m->sha, 1, parts, lens);
    wtd_sha256_hex(m->hash, 5, parts, lens);
    wtd_op_init(&m->op.op, sizeof m->op, WTD_OP_SUBMIT);
    m->op.op.done = member_committed;
    m->op.now_ms = wtd_now_ms();
    m->op.case_json = m->text;
    m->op.case_len = strlen(m->text);
    m->op.resolved_json = m->canon;
    m->op.case_sha256 = m->sha;
    m->op.hash = m->hash;
    m->op.solver_version = ver;
    m->op.study_id = a->id;
    m->op.member = (int64_t)i;
    return m;
}

/* The next member of a not yet submitted (lock held): 1 with *i and x, 0 when none is left. */
static int next_member(active *a, size_t *i, double *x)
{
    if (a->dismissed) return 0;
    while (wt_study_cursor_next(a->cur, i, x)) {
        a->next = *i + 1;
        if (!a->have || !(a->have[*i / 8] & (1u << (*i % 8)))) return 1;
    }
    a->next = wt_study_size(a->s);
    return 0;
}

/* Submits members of a while the queue has room (lock held; released around the post). */
static int expand(wtd_studies *st, active *a)
{
    int posted = 0;
    double x[MAX_INPUTS];
    size_t i;
    while (!st->stopping && st->inflight < MAX_INFLIGHT && st->inflight + wtd_jobs_queued(st->jobs) < st->room &&
           wtd_jobs_reserve(st->jobs)) {
        if (!next_member(a, &i, x)) {
            wtd_jobs_release(st->jobs);
            break;
        }
        a->inflight++;
        st->inflight++;
        pthread_mutex_unlock(&st->mu);
        member_op *m = build_member(st, a, i, x);
        if (m) wtd_store_post(st->store, &m->op.op);
        pthread_mutex_lock(&st->mu);
        if (!m) {
            fprintf(stderr, "wtd: study %lld member %zu: out of memory; it is submitted again at the next start\n", (long long)a->id, i);
            wtd_jobs_release(st->jobs);
            a->inflight--;
            st->inflight--;
        }
        posted++;
    }
    return posted;
}

static wtd_rc sync_members(wtd_studies *st, active *a, wtd_err *e);

/* Claims or renews a's expansion lease when due (lock held; released around the store call).
 * Taking it over from another node (or after a restart) first reads back what is submitted. */
static void claim(wtd_studies *st, active *a)
{
    int64_t now = wtd_now_ms();
    if (now < a->claim_at_ms) return;
    a->claim_at_ms = now + st->renew_ms;
    pthread_mutex_unlock(&st->mu);
    wtd_err e;
    wtd_rc rc = st->store->ops->study_claim ? st->store->ops->study_claim(st->store, a->id, now, &e) : WTD_OK;
    pthread_mutex_lock(&st->mu);
    if (rc == WTD_NOOP) a->need_sync = 1; /* another node expands it: what it submits is read back when taken over */
    else if (rc != WTD_OK) fprintf(stderr, "wtd: study %lld: its expansion cannot be claimed now: %s\n", (long long)a->id, e.msg);
    a->held = rc == WTD_OK;
    if (a->held && a->need_sync && a->inflight == 0) {
        if (sync_members(st, a, &e) == WTD_OK) a->need_sync = 0;
        else fprintf(stderr, "wtd: study %lld: its members cannot be read back now: %s\n", (long long)a->id, e.msg);
    }
}

static void *expander_main(void *arg)
{
    wtd_studies *st = arg;
    wtd_thread_name("wtd-studies");
    pthread_mutex_lock(&st->mu);
    while (!st->stopping) {
        int posted = 0;
        for (active *a = st->list; a && !st->stopping; a = a->link) {
            if (a->dismissed || a->next >= wt_study_size(a->s)) continue;
            claim(st, a);
            if (a->held && !a->need_sync) posted += expand(st, a);
        }
        if (posted || st->stopping) continue;
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        ts.tv_nsec += 200000000L;
        if (ts.tv_nsec >= 1000000000L) ts.tv_sec++, ts.tv_nsec -= 1000000000L;
        pthread_cond_timedwait(&st->wake, &st->mu, &ts);
    }
    pthread_mutex_unlock(&st->mu);
    return NULL;
}

/* ---- the finish hook ---- */

char *wtd_studies_finish_hook(void *user, int64_t job_id, char *result)
{
    wtd_studies *st = user;
    member_ref r;
    pthread_mutex_lock(&st->mu);
    int found = map_take(st, job_id, &r);
    pthread_cond_broadcast(&st->wake);
    pthread_mutex_unlock(&st->mu);
    if (!found || !result || wt_study_keeps_results(r.a->s)) return result;
    json_t *doc = json_loads(result, 0, NULL);
    wt_study_value y[64];
    wt_study_responses(r.a->s, doc, y);
    json_decref(doc);
    json_t *out = json_pack("{s:I,s:I,s:o}", "study", (json_int_t)r.a->id, "member", (json_int_t)r.member, "responses",
                            wt_study_values_json(r.a->s, y));
    char *text = out ? wtd_json_dump(out, 0, WTD_REAL_SHORTEST) : NULL;
    json_decref(out);
    if (!text) return result;
    free(result);
    return text;
}

/* ---- the live studies ---- */

active *wtd_studies_find(wtd_studies *st, int64_t id)
{
    for (active *a = st->list; a; a = a->link)
        if (a->id == id) return a;
    return NULL;
}

static active *active_new(int64_t id, wt_study *s)
{
    active *a = calloc(1, sizeof *a);
    if (!a || wt_study_cursor_create(s, 0, &a->cur) != WT_OK) {
        free(a);
        return NULL;
    }
    a->id = id;
    a->s = s;
    return a;
}

static void active_free(active *a)
{
    wt_study_cursor_free(a->cur);
    wt_study_free(a->s);
    free(a->have);
    free(a);
}

void wtd_studies_add(wtd_studies *st, int64_t id, wt_study *s)
{
    pthread_mutex_lock(&st->mu);
    active *a = wtd_studies_find(st, id) ? NULL : active_new(id, s);
    if (a) {
        a->link = st->list;
        st->list = a;
        pthread_cond_broadcast(&st->wake);
    } else {
        wt_study_free(s);
    }
    pthread_mutex_unlock(&st->mu);
}

static void cancel_done(wtd_op *op) { free(op); }

static int cancel_member(void *user, const wtd_member_row *m)
{
    wtd_studies *st = user;
    if (m->status != WTD_ACCEPTED && m->status != WTD_RUNNING) return 0;
    wtd_jobs_cancel(st->jobs, m->job_id);
    wtd_cancel_op *op = malloc(sizeof *op);
    if (!op) return 0;
    wtd_op_init(&op->op, sizeof *op, WTD_OP_CANCEL);
    op->op.done = cancel_done;
    op->job_id = m->job_id;
    op->now_ms = wtd_now_ms();
    wtd_store_post(st->store, &op->op);
    return 0;
}

void wtd_studies_dismiss(wtd_studies *st, int64_t id)
{
    pthread_mutex_lock(&st->mu);
    active *a = wtd_studies_find(st, id);
    if (a) a->dismissed = 1;
    /* members in flight are committed before the listing below is read */
    while (a && a->inflight > 0) pthread_cond_wait(&st->wake, &st->mu);
    pthread_mutex_unlock(&st->mu);
    wtd_err e;
    if (st->store->ops->study_members(st->store, id, 0, cancel_member, st, &e) != WTD_OK)
        fprintf(stderr, "wtd: study %lld: its members could not be listed to cancel them: %s\n", (long long)id, e.msg);
}

/* ---- start: the live studies of the store ---- */

typedef struct restart {
    wtd_studies *st;
    active *a;
    size_t n, prefix; /* members listed; how many of them are 0..n-1 in order */
} restart;

static int restart_member(void *user, const wtd_member_row *m)
{
    restart *r = user;
    size_t i = (size_t)m->member;
    if (i == r->n && r->prefix == r->n) r->prefix++;
    r->n++;
    if (r->a->have || (r->a->have = calloc(wt_study_size(r->a->s) / 8 + 1, 1))) r->a->have[i / 8] |= (unsigned char)(1u << (i % 8));
    if (m->status == WTD_ACCEPTED || m->status == WTD_RUNNING) map_put(r->st, m->job_id, r->a, i);
    return 0;
}

/* Reads back the members of a already submitted (by this node before a restart, or by the node
 * it takes the study over from) and sets the cursor after them (lock held). */
static wtd_rc sync_members(wtd_studies *st, active *a, wtd_err *e)
{
    free(a->have);
    a->have = NULL;
    restart r = {st, a, 0, 0};
    wtd_rc rc = st->store->ops->study_members(st->store, a->id, 0, restart_member, &r, e);
    wt_study_cursor_free(a->cur);
    a->cur = NULL;
    a->next = 0;
    if (rc == WTD_OK && r.prefix == r.n) { /* no holes: go on after the last */
        free(a->have);
        a->have = NULL;
        a->next = r.n;
    }
    if (wt_study_cursor_create(a->s, a->next, &a->cur) != WT_OK) return wtd_fail(e, WTD_ENOMEM, "out of memory");
    return rc;
}

static wtd_rc load_study(wtd_studies *st, int64_t id, wtd_err *e)
{
    wtd_study_row row;
    wtd_rc rc = st->store->ops->study_get(st->store, id, &row, e);
    if (rc != WTD_OK) return rc;
    wt_study *s = NULL;
    wt_error err;
    wt_error_clear(&err);
    wt_status ws = wt_study_parse(row.study_json, strlen(row.study_json), &s, &err);
    free(row.study_json);
    if (ws != WT_OK) return wtd_fail(e, WTD_EINVAL, "study %lld no longer parses: %s: %s", (long long)id, err.path, err.message);
    active *a = active_new(id, s);
    if (!a) {
        wt_study_free(s);
        return wtd_fail(e, WTD_ENOMEM, "out of memory loading study %lld", (long long)id);
    }
    a->need_sync = 1; /* its members are read back once its lease is held */
    pthread_mutex_lock(&st->mu);
    a->link = st->list;
    st->list = a;
    pthread_mutex_unlock(&st->mu);
    return WTD_OK;
}

typedef struct id_list {
    int64_t *ids;
    size_t n, cap;
} id_list;

static void collect_id(void *user, int64_t id)
{
    id_list *l = user;
    if (l->n == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 16;
        int64_t *p = realloc(l->ids, cap * sizeof *p);
        if (!p) return;
        l->ids = p;
        l->cap = cap;
    }
    l->ids[l->n++] = id;
}

wtd_rc wtd_studies_create(wtd_store *store, const wtd_engine *eng, wtd_studies **out, wtd_err *e)
{
    wtd_studies *st = calloc(1, sizeof *st);
    *out = NULL;
    if (!st) return wtd_fail(e, WTD_ENOMEM, "out of memory");
    st->store = store;
    st->eng = eng;
    pthread_mutex_init(&st->mu, NULL);
    pthread_mutex_init(&st->analysis_mu, NULL);
    pthread_cond_init(&st->wake, NULL);
    *out = st;
    return WTD_OK;
}

wtd_rc wtd_studies_start(wtd_studies *st, wtd_jobs *jobs, int queue_max, double renew_s, wtd_err *e)
{
    st->jobs = jobs;
    st->renew_ms = renew_s > 0 ? (int64_t)(renew_s * 1000) : 5000;
    st->room = queue_max / 2 > 0 ? queue_max / 2 : 1;
    if (!st->store->ops->study_list) return WTD_OK; /* a backend without studies */
    id_list l = {0};
    wtd_rc rc = st->store->ops->study_list(st->store, 0, 1 << 30, 1, collect_id, &l, e);
    for (size_t k = 0; rc == WTD_OK && k < l.n; k++) {
        wtd_err le;
        if (load_study(st, l.ids[k], &le) != WTD_OK) fprintf(stderr, "wtd: study %lld not resumed: %s\n", (long long)l.ids[k], le.msg);
    }
    free(l.ids);
    if (rc != WTD_OK) return rc;
    if (pthread_create(&st->thread, NULL, expander_main, st) != 0) return wtd_fail(e, WTD_ERROR, "cannot start the study expander");
    st->started = 1;
    return WTD_OK;
}

void wtd_studies_stop(wtd_studies *st)
{
    if (!st || !st->started) return;
    pthread_mutex_lock(&st->mu);
    st->stopping = 1;
    pthread_cond_broadcast(&st->wake);
    pthread_mutex_unlock(&st->mu);
    pthread_join(st->thread, NULL);
    st->started = 0;
    pthread_mutex_lock(&st->mu); /* submissions posted are committed (or failed) before the store closes */
    while (st->inflight > 0) pthread_cond_wait(&st->wake, &st->mu);
    pthread_mutex_unlock(&st->mu);
}

void wtd_studies_free(wtd_studies *st)
{
    if (!st) return;
    wtd_studies_stop(st);
    while (st->list) {
        active *a = st->list;
        st->list = a->link;
        active_free(a);
    }
    free(st->map);
    pthread_cond_destroy(&st->wake);
    pthread_mutex_destroy(&st->analysis_mu);
    pthread_mutex_destroy(&st->mu);
    free(st);
}
