/* study.c - `wt study STUDY.json [--table FILE.csv] [--workers N] [--resume]`: runs a study's
 * members on a pool of threads, shows progress on stderr, streams the member table (CSV, rows
 * in member order, whatever the order members finish in) and prints the analysis JSON.
 *
 * Members are drawn in order from one cursor (include/wt/study.h), so the inputs are those of
 * the seed whatever the worker count. A worker may run at most WINDOW members ahead of the
 * last row written, which bounds what waits in memory to be written. --resume reads the table
 * back (rows cut short by a crash are dropped), keeps its succeeded members and runs the rest:
 * the members missing from it and those that failed (a failure may be transient, or fixed by a
 * newer solver; a member that fails again keeps its new error).
 * Exit status: 0 every member succeeded, 1 some failed (the analysis says which it refuses),
 * 2 invalid study or table, 64 usage.
 */
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include <wt/study.h>

#define WINDOW 4096
#define MAX_WORKERS 256

typedef struct runner {
    const wt_study *s;
    wt_study_table *t;
    wt_study_cursor *cur;
    FILE *table;
    pthread_mutex_t mu;
    pthread_cond_t cond;
    size_t next_row;  /* the first member whose row is not written */
    size_t to_run, ran, failed;
    double solve_s; /* members' own run times, summed (the pool's overhead is wall * workers - this) */
    int tty, reported_failures;
    double t0, last_report;
} runner;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int finished(wt_member_status st) { return st == WT_MEMBER_SUCCEEDED || st == WT_MEMBER_FAILED; }

/* Writes the rows that are ready, in member order (lock held). */
static void write_ready(runner *r)
{
    size_t n = wt_study_size(r->s);
    while (r->next_row < n && finished(wt_study_table_status(r->t, r->next_row))) {
        if (r->table) wt_study_csv_row(r->t, r->next_row, NULL, r->table);
        r->next_row++;
    }
}

static void report(runner *r, int last)
{
    double t = now_s();
    if (!last && t - r->last_report < (r->tty ? 0.1 : 5.0)) return;
    r->last_report = t;
    if (r->table) fflush(r->table);
    double frac = r->to_run ? (double)r->ran / (double)r->to_run : 1.0, rate = r->ran / fmax(t - r->t0, 1e-9);
    if (r->tty) {
        char bar[41];
        int w = (int)(frac * 40);
        for (int i = 0; i < 40; i++) bar[i] = i < w ? '#' : '.';
        bar[40] = 0;
        fprintf(stderr, "\r[%s] %5.1f%% %zu/%zu members, %zu failed, %.0f/s", bar, 100 * frac, r->ran, r->to_run, r->failed, rate);
    } else {
        fprintf(stderr, "wt study: %zu/%zu members (%.1f%%), %zu failed, %.0f/s", r->ran, r->to_run, 100 * frac, r->failed, rate);
    }
    if (last) fprintf(stderr, ", %.3f s wall, members' solve time %.3f s summed", t - r->t0, r->solve_s);
    if (last || !r->tty) fputc('\n', stderr);
}

/* Runs one member: its case, the solve, the responses. */
static wt_member_status run_member(const wt_study *s, const double *x, wt_study_value *y, wt_error *err)
{
    wt_case *c = NULL;
    wt_result *res = NULL;
    wt_progress pg;
    wt_progress_init(&pg);
    wt_status st = wt_study_member_case(s, x, &c, err);
    if (st == WT_OK) {
        st = wt_run(c, &res, &pg);
        if (st != WT_OK) *err = pg.err;
    }
    if (st == WT_OK) wt_study_responses(s, wt_result_json(res), y);
    wt_result_free(res);
    wt_case_free(c);
    return st == WT_OK ? WT_MEMBER_SUCCEEDED : WT_MEMBER_FAILED;
}

/* The next member still to run (lock held); 0 when none is left. */
static int next_member(runner *r, size_t *i, double *x)
{
    while (wt_study_cursor_next(r->cur, i, x))
        if (!finished(wt_study_table_status(r->t, *i))) return 1;
    return 0;
}

static void *worker(void *arg)
{
    runner *r = arg;
    double x[256];
    wt_study_value y[64];
    for (;;) {
        size_t i;
        pthread_mutex_lock(&r->mu);
        int more = next_member(r, &i, x);
        while (more && i >= r->next_row + WINDOW) pthread_cond_wait(&r->cond, &r->mu);
        pthread_mutex_unlock(&r->mu);
        if (!more) return NULL;
        wt_error err;
        wt_error_clear(&err);
        double t0 = now_s();
        wt_member_status st = run_member(r->s, x, y, &err);
        double dt = now_s() - t0;
        pthread_mutex_lock(&r->mu);
        r->solve_s += dt;
        wt_study_table_set(r->t, i, st, x, st == WT_MEMBER_SUCCEEDED ? y : NULL);
        r->ran++;
        if (st == WT_MEMBER_FAILED && r->failed++ < 5)
            fprintf(stderr, "%swt study: member %zu failed: %s%s%s\n", r->tty ? "\n" : "", i, err.path, err.path[0] ? ": " : "", err.message);
        write_ready(r);
        report(r, 0);
        pthread_cond_broadcast(&r->cond);
        pthread_mutex_unlock(&r->mu);
    }
}

/* Reads the table of an earlier run into t; a missing file is an empty table. */
static int resume_table(const char *path, wt_study_table *t, size_t *done)
{
    char *buf;
    size_t len;
    wt_error err;
    wt_error_clear(&err);
    *done = 0;
    if (access(path, F_OK) != 0) return 0;
    if (read_input(path, (size_t)1 << 34, &buf, &len, &err) != WT_OK) {
        print_error(&err);
        return 2;
    }
    wt_status s = wt_study_table_load_csv(t, buf, len, done, &err);
    free(buf);
    if (s != WT_OK) {
        snprintf(err.path, sizeof err.path, "%s", "");
        print_error(&err);
        return 2;
    }
    return 0;
}

static int run_pool(runner *r, int workers)
{
    pthread_t th[MAX_WORKERS];
    int started = 0;
    write_ready(r); /* the rows a resumed table holds already: the window starts after them */
    for (; started < workers; started++)
        if (pthread_create(&th[started], NULL, worker, r) != 0) break;
    if (!started) worker(r);
    for (int k = 0; k < started; k++) pthread_join(th[k], NULL);
    write_ready(r);
    report(r, 1);
    return 0;
}

static int usage(void)
{
    fprintf(stderr, "usage: wt study STUDY.json [--table FILE.csv] [--workers N] [--resume]\n");
    return 64;
}

static int parse_args(int argc, char **argv, const char **study, const char **table, int *workers, int *resume)
{
    long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    *study = *table = NULL;
    *workers = cpus > 0 ? (int)cpus : 1;
    *resume = 0;
    for (int i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--table") && i + 1 < argc) *table = argv[++i];
        else if (!strcmp(argv[i], "--workers") && i + 1 < argc) *workers = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--resume")) *resume = 1;
        else if (argv[i][0] == '-' && argv[i][1]) return 0;
        else if (!*study) *study = argv[i];
        else return 0;
    }
    return *study && *workers >= 1 && *workers <= MAX_WORKERS && (!*resume || *table);
}

static int load_study(const char *path, wt_study **s)
{
    char *buf;
    size_t len;
    wt_error err;
    wt_error_clear(&err);
    wt_status st = read_input(path, WT_STUDY_MAX_BYTES + 1, &buf, &len, &err);
    if (st == WT_OK) {
        st = wt_study_parse(buf, len, s, &err);
        free(buf);
    }
    if (st != WT_OK) print_error(&err);
    return st == WT_OK ? 0 : 2;
}

int cmd_study(int argc, char **argv)
{
    const char *path, *table_path;
    int workers, resume;
    if (!parse_args(argc, argv, &path, &table_path, &workers, &resume)) return usage();
    wt_study *s = NULL;
    wt_study_table *t = NULL;
    runner r = {0};
    size_t done = 0;
    int rc = load_study(path, &s);
    if (!rc && wt_study_table_create(s, &t) != WT_OK) rc = 1;
    if (!rc && resume) rc = resume_table(table_path, t, &done);
    if (!rc && resume) done -= wt_study_table_reset_failed(t); /* failed members run again */
    if (!rc && wt_study_cursor_create(s, 0, &r.cur) != WT_OK) rc = 1;
    if (!rc && table_path && !(r.table = fopen(table_path, "w"))) {
        fprintf(stderr, "wt study: cannot write %s: %s\n", table_path, strerror(errno));
        rc = 2;
    }
    if (!rc) {
        r.s = s;
        r.t = t;
        r.to_run = wt_study_size(s) - done;
        r.tty = isatty(2);
        r.t0 = r.last_report = now_s();
        pthread_mutex_init(&r.mu, NULL);
        pthread_cond_init(&r.cond, NULL);
        if (r.table) wt_study_csv_header(s, r.table);
        run_pool(&r, workers);
        json_t *a = wt_study_analyze(t);
        /* the numbers of GET /v1/studies/ID/analysis for the same study (include/wt/jsontext.h) */
        int bad = print_json(a) != 0;
        rc = bad || r.failed ? 1 : 0;
        json_decref(a);
        pthread_cond_destroy(&r.cond);
        pthread_mutex_destroy(&r.mu);
    }
    if (r.table && fclose(r.table) != 0) rc = 1;
    wt_study_cursor_free(r.cur);
    wt_study_table_free(t);
    wt_study_free(s);
    return rc;
}
