/* base.c - status strings, error recording and the per-job progress/cancel context.
 *
 * Nothing here allocates or keeps state: the context belongs to the job that runs.
 */
#include <wt/base.h>

#include <gsl/gsl_errno.h>
#include <stdio.h>
#include <string.h>

static const struct {
    const char *code;
    const char *text;
} status_table[WT_STATUS_COUNT] = {
    [WT_OK] = {"ok", "success"},
    [WT_EINVAL] = {"invalid", "invalid input"},
    [WT_ENOMEM] = {"no-memory", "out of memory"},
    [WT_EUNIT] = {"unit", "unknown unit or wrong dimension"},
    [WT_ERANGE] = {"range", "value out of range"},
    [WT_ESOLVER] = {"solver", "numerical solver failure"},
    [WT_ENOCONV] = {"no-convergence", "iteration did not converge"},
    [WT_ECANCELED] = {"canceled", "canceled"},
    [WT_EIO] = {"io", "input/output error"},
    [WT_ENOTFOUND] = {"not-found", "not found"},
    [WT_EPARSE] = {"malformed", "malformed document"},
    [WT_ETOOBIG] = {"payload-too-large", "input too large"}, /* HTTP 413's code (DESIGN.md) */
    [WT_EUNSUPPORTED] = {"unsupported", "not supported"},
    [WT_ENODATA] = {"no-data", "the section has no data for this format"},
    [WT_EJSON] = {"malformed-json", "the document is not JSON"},
};

const char *wt_status_code(wt_status s)
{
    if ((unsigned)s >= WT_STATUS_COUNT) return "unknown";
    return status_table[s].code;
}

const char *wt_strerror(wt_status s)
{
    if ((unsigned)s >= WT_STATUS_COUNT) return "unknown status";
    return status_table[s].text;
}

wt_status wt_error_vset(wt_error *e, wt_status s, const char *path, const char *fmt, va_list ap)
{
    if (!e || e->status != WT_OK) return s;
    e->status = s;
    snprintf(e->path, sizeof e->path, "%s", path ? path : "");
    if (fmt)
        vsnprintf(e->message, sizeof e->message, fmt, ap);
    else
        snprintf(e->message, sizeof e->message, "%s", wt_strerror(s));
    return s;
}

wt_status wt_error_set(wt_error *e, wt_status s, const char *path, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    wt_status r = wt_error_vset(e, s, path, fmt, ap);
    va_end(ap);
    return r;
}

void wt_error_clear(wt_error *e)
{
    if (e) memset(e, 0, sizeof *e);
}

void wt_progress_init(wt_progress *pg)
{
    memset(pg, 0, sizeof *pg);
    pg->span_hi = 100.0;
}

void wt_progress_stage(wt_progress *pg, double lo, double hi)
{
    if (!pg) return;
    pg->span_lo = lo;
    pg->span_hi = hi;
}

void wt_progress_report(wt_progress *pg, double fraction, const char *stage)
{
    if (!pg || !pg->report) return;
    if (fraction < 0) fraction = 0;
    if (fraction > 1) fraction = 1;
    pg->report(pg->user, pg->span_lo + fraction * (pg->span_hi - pg->span_lo), stage);
}

wt_status wt_progress_check(wt_progress *pg)
{
    if (pg && pg->cancel && atomic_load_explicit(pg->cancel, memory_order_relaxed))
        return wt_error_set(&pg->err, WT_ECANCELED, "", "the job was canceled");
    return WT_OK;
}

wt_error *wt_progress_error(wt_progress *pg)
{
    return pg ? &pg->err : NULL;
}

wt_status wt_status_from_gsl(int gsl_code)
{
    switch (gsl_code) {
    case GSL_SUCCESS: return WT_OK;
    case GSL_ENOMEM: return WT_ENOMEM;
    case GSL_EDOM:
    case GSL_EINVAL:
    case GSL_EBADLEN: return WT_EINVAL;
    case GSL_ERANGE:
    case GSL_EOVRFLW:
    case GSL_EUNDRFLW: return WT_ERANGE;
    case GSL_EMAXITER:
    case GSL_ETOL:
    case GSL_ENOPROG:
    case GSL_ENOPROGJ:
    case GSL_ETOLF:
    case GSL_ETOLX:
    case GSL_ETOLG: return WT_ENOCONV;
    default: return WT_ESOLVER;
    }
}
