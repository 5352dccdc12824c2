/* config.c - wtd settings from defaults, an optional config file and the command line. */
#include "config.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <wt/wt.h>

void wtd_config_default(wtd_config *c)
{
    memset(c, 0, sizeof *c);
    snprintf(c->listen, sizeof c->listen, "127.0.0.1:8080");
    snprintf(c->db, sizeof c->db, "var/wt.db");
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    c->workers = n > 0 ? (int)n : 1;
    c->http_threads = 2;
    c->worker_nice = 10;
    c->queue_max = 10000;
    c->backlog_max = 1000000;
    c->job_timeout_s = 300;
    c->grace_s = 30;
    c->running_delay_s = 0.1;
    c->body_max = WT_CASE_MAX_BYTES;
    c->sync_full = 1;
    c->conn_timeout_s = 30;
    c->header_timeout_s = 10;
    c->conn_limit = 1024;
    c->per_ip_limit = 256;
    c->list_max = 1000;
    c->batch_max = 1024;
    char host[48] = "wtd";
    gethostname(host, sizeof host - 1);
    snprintf(c->node, sizeof c->node, "%s-%ld", host, (long)getpid());
    c->lease_s = 30;
    c->heartbeat_s = 10;
    c->sweep_s = 5;
}

void wtd_config_usage(void)
{
    fputs("usage: wtd [--config FILE] [--listen HOST:PORT] [--db PATH | --store URL] [--workers N]\n"
          "           [--http-threads N] [--queue-max N] [--backlog-max N] [--job-timeout S]\n"
          "           [--grace S] [--header-timeout S] [--worker-nice N]\n"
          "           [--body-max BYTES] [--sync full|normal] [--token-file PATH]\n"
          "           [--conn-timeout S] [--conn-limit N] [--per-ip-limit N] [--list-max N]\n"
          "           [--batch-max N] [--running-delay S] [--node NAME] [--lease S]\n"
          "           [--heartbeat S] [--sweep S] [--routes] [--version] [--help]\n"
          "Defaults: --listen 127.0.0.1:8080 --db var/wt.db --workers <cores> --sync full.\n"
          "--sync full fsyncs every group commit (an accepted job survives power loss);\n"
          "--sync normal does not (it survives a crash of wtd, not of the machine).\n"
          "--running-delay S (default 0.1): a job is written 'running' to the store once it\n"
          "has run S seconds; a quicker one goes from 'accepted' to its result in one write\n"
          "(GET always shows the live state; 0 writes 'running' as every job starts).\n"
          "--store postgresql://USER@HOST:PORT/DB (or postgresql: with the PG* variables):\n"
          "a job store shared by several nodes, each with its own --node NAME (default\n"
          "host-pid); a claimed job is leased for --lease S (30), renewed every --heartbeat S\n"
          "(10); expired leases go back to 'accepted' every --sweep S (5).\n"
          "--queue-max N (10000): accepted jobs a node holds in memory; more are accepted and\n"
          "wait in the store. --backlog-max N (1000000): submissions get 429 with Retry-After\n"
          "once the store holds this many accepted jobs.\n"
          "--header-timeout S (10): a connection that has not sent a request's headers S\n"
          "seconds after it opened (or after its previous answer) is closed.\n"
          "--worker-nice N (10): the solver threads run N nice levels below the HTTP and\n"
          "store threads, so that submissions are answered promptly while the cores solve.\n",
          stderr);
}

static wtd_rc set_int(const char *name, const char *v, long lo, long hi, long *out, wtd_err *e)
{
    char *end;
    errno = 0;
    long x = strtol(v, &end, 10);
    if (errno || end == v || *end || x < lo || x > hi) {
        return wtd_fail(e, WTD_EINVAL, "--%s: expected an integer from %ld to %ld, got '%s'", name, lo, hi, v);
    }
    *out = x;
    return WTD_OK;
}

static wtd_rc set_real(const char *name, const char *v, double lo, double hi, double *out, wtd_err *e)
{
    char *end;
    double x = strtod(v, &end);
    if (end == v || *end || !(x >= lo && x <= hi)) {
        return wtd_fail(e, WTD_EINVAL, "--%s: expected a number from %g to %g, got '%s'", name, lo, hi, v);
    }
    *out = x;
    return WTD_OK;
}

static wtd_rc set_str(const char *name, const char *v, char *dst, size_t n, wtd_err *e)
{
    if (strlen(v) >= n) {
        return wtd_fail(e, WTD_EINVAL, "--%s: too long", name);
    }
    memcpy(dst, v, strlen(v) + 1);
    return WTD_OK;
}

/* Sets one option: WTD_OK, or WTD_EINVAL with the cause in e. */
static wtd_rc set_opt(wtd_config *c, const char *name, const char *v, wtd_err *e)
{
    long l;
    double d;
    if (!strcmp(name, "listen")) return set_str(name, v, c->listen, sizeof c->listen, e);
    if (!strcmp(name, "db") || !strcmp(name, "store")) return set_str(name, v, c->db, sizeof c->db, e);
    if (!strcmp(name, "node")) return set_str(name, v, c->node, sizeof c->node, e);
    if (!strcmp(name, "token-file")) return set_str(name, v, c->token_file, sizeof c->token_file, e);
    if (!strcmp(name, "sync")) {
        if (!strcmp(v, "full")) c->sync_full = 1;
        else if (!strcmp(v, "normal")) c->sync_full = 0;
        else {
            return wtd_fail(e, WTD_EINVAL, "--sync: full or normal, got '%s'", v);
        }
        return WTD_OK;
    }
#define INT_OPT(key, field, lo, hi)                                       \
    if (!strcmp(name, key)) {                                             \
        if (set_int(name, v, lo, hi, &l, e)) return WTD_EINVAL;          \
        c->field = l;                                                     \
        return WTD_OK;                                                         \
    }
    INT_OPT("workers", workers, 1, 256)
    INT_OPT("http-threads", http_threads, 1, 64)
    INT_OPT("worker-nice", worker_nice, 0, 19)
    INT_OPT("queue-max", queue_max, 1, 10000000)
    INT_OPT("body-max", body_max, 1024, WT_CASE_MAX_BYTES)
    INT_OPT("conn-timeout", conn_timeout_s, 1, 3600)
    INT_OPT("header-timeout", header_timeout_s, 1, 3600)
    INT_OPT("backlog-max", backlog_max, 1, 1000000000)
    INT_OPT("conn-limit", conn_limit, 1, 65536)
    INT_OPT("per-ip-limit", per_ip_limit, 1, 65536)
    INT_OPT("list-max", list_max, 1, 100000)
    INT_OPT("batch-max", batch_max, 1, 100000)
#undef INT_OPT
    if (!strcmp(name, "job-timeout")) {
        if (set_real(name, v, 0.001, 86400 * 7, &d, e)) return WTD_EINVAL;
        c->job_timeout_s = d;
        return WTD_OK;
    }
    if (!strcmp(name, "running-delay")) {
        if (set_real(name, v, 0, 3600, &d, e)) return WTD_EINVAL;
        c->running_delay_s = d;
        return WTD_OK;
    }
    double *interval = !strcmp(name, "lease") ? &c->lease_s : !strcmp(name, "heartbeat") ? &c->heartbeat_s
                       : !strcmp(name, "sweep") ? &c->sweep_s : NULL;
    if (interval) {
        if (set_real(name, v, 0.05, 3600, &d, e)) return WTD_EINVAL;
        *interval = d;
        return WTD_OK;
    }
    if (!strcmp(name, "grace")) {
        if (set_real(name, v, 0, 3600, &d, e)) return WTD_EINVAL;
        c->grace_s = d;
        return WTD_OK;
    }
    return wtd_fail(e, WTD_EINVAL, "unknown option --%s", name);
}

static wtd_rc load_file(wtd_config *c, const char *path, wtd_err *e)
{
    FILE *f = fopen(path, "r");
    if (!f) return wtd_fail(e, WTD_EINVAL, "--config %s: %s", path, strerror(errno));
    char line[1024];
    int n = 0;
    while (fgets(line, sizeof line, f)) {
        n++;
        char *p = line;
        while (isspace((unsigned char)*p)) p++;
        if (!*p || *p == '#') continue;
        char *eq = strchr(p, '=');
        if (!eq) {
            fclose(f);
            return wtd_fail(e, WTD_EINVAL, "%s:%d: expected name = value", path, n);
        }
        char *ke = eq;
        while (ke > p && isspace((unsigned char)ke[-1])) ke--;
        *ke = '\0';
        char *v = eq + 1;
        while (isspace((unsigned char)*v)) v++;
        char *ve = v + strlen(v);
        while (ve > v && isspace((unsigned char)ve[-1])) ve--;
        *ve = '\0';
        wtd_err e2;
        if (set_opt(c, p, v, &e2) != WTD_OK) {
            fclose(f);
            return wtd_fail(e, WTD_EINVAL, "%s:%d: %s", path, n, e2.msg);
        }
    }
    fclose(f);
    return WTD_OK;
}

static wtd_rc read_token(wtd_config *c, wtd_err *e)
{
    FILE *f = fopen(c->token_file, "r");
    if (!f) {
        return wtd_fail(e, WTD_EINVAL, "--token-file %s: %s", c->token_file, strerror(errno));
    }
    struct stat st;
    if (fstat(fileno(f), &st) == 0 && (st.st_mode & 077))
        fprintf(stderr, "wtd: warning: %s can be read by other users (chmod 600 it)\n", c->token_file);
    size_t n = fread(c->token, 1, sizeof c->token - 1, f);
    int more = fgetc(f) != EOF;
    fclose(f);
    c->token[n] = '\0';
    while (n && isspace((unsigned char)c->token[n - 1])) c->token[--n] = '\0';
    if (more || n < 16) {
        return wtd_fail(e, WTD_EINVAL, "--token-file %s: the token must have 16 to 255 characters", c->token_file);
    }
    for (size_t i = 0; i < n; i++) {
        if (!isgraph((unsigned char)c->token[i])) {
            return wtd_fail(e, WTD_EINVAL, "--token-file %s: the token must be printable, without spaces", c->token_file);
        }
    }
    return WTD_OK;
}

wtd_rc wtd_config_load(wtd_config *c, int argc, char **argv, wtd_err *e)
{
    for (int i = 1; i < argc; i++) { /* the config file first, whatever its position */
        if (!strcmp(argv[i], "--config")) {
            if (i + 1 >= argc) {
                return wtd_fail(e, WTD_EINVAL, "--config needs a file");
            }
            if (load_file(c, argv[i + 1], e)) return WTD_EINVAL;
        }
    }
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            wtd_config_usage();
            return WTD_DONE;
        }
        if (!strcmp(a, "--version")) {
            printf("wtd %s\n", WT_VERSION);
            return WTD_DONE;
        }
        if (!strcmp(a, "--routes")) {
            c->print_routes = 1;
            continue;
        }
        if (strncmp(a, "--", 2) != 0) {
            return wtd_fail(e, WTD_EINVAL, "unexpected argument '%s'", a);
        }
        const char *name = a + 2;
        const char *eq = strchr(name, '=');
        char key[64];
        const char *v;
        if (eq) {
            snprintf(key, sizeof key, "%.*s", (int)(eq - name), name);
            v = eq + 1;
        } else {
            if (i + 1 >= argc) {
                return wtd_fail(e, WTD_EINVAL, "%s needs a value", a);
            }
            snprintf(key, sizeof key, "%s", name);
            v = argv[++i];
        }
        if (!strcmp(key, "config")) continue;
        if (set_opt(c, key, v, e)) return WTD_EINVAL;
    }
    if (c->token_file[0] && read_token(c, e)) return WTD_EINVAL;
    if (c->heartbeat_s >= c->lease_s)
        return wtd_fail(e, WTD_EINVAL, "--heartbeat (%g s) must be shorter than --lease (%g s)", c->heartbeat_s, c->lease_s);
    return WTD_OK;
}
