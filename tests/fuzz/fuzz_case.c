/* fuzz_case.c - fuzz target of the case parser (wt_case_parse, schema/case.schema.json).
 *
 * Each input is parsed as a case document. A rejection must carry a status and a message; an
 * accepted case must resolve to canonical text that parses again to the same text (the server
 * keeps that text and hashes it for idempotency). An accepted case is then solved, stopped by
 * its cancel flag after WT_FUZZ_RUN_S seconds (default 0.5) so that a mutated resolution does not
 * stall the fuzzer, and a result is exported to every section and format it offers and
 * summarised in both unit systems: the parser's output is the solver's and the exporters' input.
 */
#include <stdatomic.h>
#include <string.h>
#include <time.h>

#include <wt/wt.h>

#include "fuzz.h"

static double run_budget_s = 0.5;

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    wt_init();
    const char *b = getenv("WT_FUZZ_RUN_S");
    if (b) run_budget_s = atof(b);
    return 0;
}

static void check_round_trip(const wt_case *c)
{
    char *canon = wt_case_canonical(c);
    if (!canon) fuzz_fail("no canonical text for an accepted case");
    wt_case *c2;
    wt_error e2 = {0};
    if (wt_case_parse(canon, strlen(canon), &c2, &e2) != WT_OK)
        fuzz_fail("the resolved case does not parse: %s at %s\n%s", e2.message, e2.path, canon);
    char *canon2 = wt_case_canonical(c2);
    if (!canon2 || strcmp(canon, canon2) != 0)
        fuzz_fail("the resolved case resolves to other text:\n%s\n%s", canon, canon2 ? canon2 : "(none)");
    free(canon2);
    wt_case_free(c2);
    free(canon);
}

typedef struct budget {
    struct timespec start;
    atomic_int cancel;
} budget;

static void on_progress(void *user, double percent, const char *stage)
{
    budget *b = user;
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    double s = (double)(now.tv_sec - b->start.tv_sec) + 1e-9 * (double)(now.tv_nsec - b->start.tv_nsec);
    if (s > run_budget_s) atomic_store(&b->cancel, 1);
}

static void export_one(void *ctx, const char *section, wt_format f)
{
    char *buf = NULL;
    size_t len = 0;
    wt_error err = {0};
    wt_status s = wt_report_export(ctx, section, f, &buf, &len, &err);
    if (s == WT_OK && !buf) fuzz_fail("export of %s.%s succeeded with no data", section, wt_format_names[f]);
    free(buf);
}

static void solve(const wt_case *c)
{
    budget b;
    clock_gettime(CLOCK_MONOTONIC, &b.start);
    atomic_init(&b.cancel, 0);
    wt_progress pg;
    wt_progress_init(&pg);
    pg.report = on_progress;
    pg.user = &b;
    pg.cancel = &b.cancel;
    wt_result *r;
    if (wt_run(c, &r, &pg) != WT_OK) return;
    json_t *doc = wt_result_json(r);
    wt_report_outputs(doc, export_one, doc);
    for (int u = WT_UNITS_SI; u <= WT_UNITS_IMPERIAL; u++) {
        char *text = NULL;
        wt_error err = {0};
        if (wt_report_summary(doc, (wt_unit_system)u, &text, &err) == WT_OK && !text) fuzz_fail("empty summary");
        free(text);
    }
    wt_result_free(r);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    wt_case *c;
    wt_error err = {0};
    if (wt_case_parse((const char *)data, size, &c, &err) != WT_OK) {
        if (err.status == WT_OK || !err.message[0]) fuzz_fail("a rejected case without a status or message");
        return 0;
    }
    check_round_trip(c);
    if (run_budget_s > 0) solve(c);
    wt_case_free(c);
    return 0;
}
