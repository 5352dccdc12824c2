/* fuzz_case.c - fuzz target of the case parser (wt_case_parse, schema/case.schema.json).
 *
 * Each input is parsed as a case document. A rejection must carry a status and a message; an
 * accepted case must resolve to canonical text that parses again to the same text (the server
 * keeps that text and hashes it for idempotency). An accepted case is then solved, stopped by
 * its cancel flag after WT_FUZZ_RUN_S seconds (default 0.5) so that a mutated resolution does not
 * stall the fuzzer, and a result is exported to every section and format it offers and
 * summarised in both unit systems: the parser's output is the solver's and the exporters' input.
 */
#include "fuzz.h"

static double run_budget_s;

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    wt_init();
    run_budget_s = fuzz_run_seconds(0.5);
    return 0;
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
    wt_result *r;
    if (fuzz_run_bounded(c, run_budget_s, &r) != WT_OK) return;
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
    fuzz_check_round_trip(c);
    if (run_budget_s > 0) solve(c);
    wt_case_free(c);
    return 0;
}
