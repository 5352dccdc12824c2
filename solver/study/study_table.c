/* study_table.c - the member table: status, inputs and responses of every member, written and
 * read back as CSV (member, job, status, each input in SI, each response).
 *
 * Storage for all members is reserved at creation (calloc: pages are touched only as members
 * are recorded). A text response (an outcome) is kept as the index of its text among the
 * distinct texts of that response. Numbers are written with 17 significant digits, so a table
 * read back (--resume) holds the same values bit for bit.
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <wt/csv.h>
#include "study_impl.h"

#define MAX_TEXTS 16

static const char *const status_names[] = {"accepted", "running", "succeeded", "failed", "dismissed"};

const char *wt_member_status_name(wt_member_status st) { return (unsigned)st < 5 ? status_names[st] : "unknown"; }

wt_status wt_study_table_create(const wt_study *s, wt_study_table **out)
{
    wt_study_table *t = calloc(1, sizeof *t);
    *out = NULL;
    if (!t) return WT_ENOMEM;
    size_t n = s->size ? s->size : 1, ni = s->n_inputs ? s->n_inputs : 1, nr = s->n_responses;
    t->s = s;
    t->n = s->size;
    t->status = calloc(n, 1);
    t->x = calloc(n * ni, sizeof *t->x);
    t->y = calloc(n * nr, sizeof *t->y);
    t->texts = calloc(nr, sizeof *t->texts);
    t->n_texts = calloc(nr, 1);
    t->is_text = malloc(nr);
    if (!t->status || !t->x || !t->y || !t->texts || !t->n_texts || !t->is_text) {
        wt_study_table_free(t);
        return WT_ENOMEM;
    }
    memset(t->is_text, 2, nr);
    *out = t;
    return WT_OK;
}

void wt_study_table_free(wt_study_table *t)
{
    if (!t) return;
    free(t->status);
    free(t->x);
    free(t->y);
    free(t->texts);
    free(t->n_texts);
    free(t->is_text);
    free(t);
}

/* The code of text v for response k (added when new), NaN when the table has too many. */
static double text_code(wt_study_table *t, size_t k, const char *v)
{
    for (unsigned c = 0; c < t->n_texts[k]; c++)
        if (!strcmp(t->texts[k][c], v)) return c;
    if (t->n_texts[k] == MAX_TEXTS) return NAN;
    snprintf(t->texts[k][t->n_texts[k]], WT_STUDY_TEXT_MAX, "%s", v);
    return t->n_texts[k]++;
}

static void set_value(wt_study_table *t, size_t i, size_t k, const wt_study_value *v)
{
    double *slot = &t->y[i * t->s->n_responses + k];
    int text = v->text[0] != 0, absent = !text && !isfinite(v->num);
    if (!absent && t->is_text[k] == 2) t->is_text[k] = (unsigned char)text;
    if (absent || text != t->is_text[k]) *slot = NAN; /* absent, or a number where texts are kept (or back) */
    else *slot = text ? text_code(t, k, v->text) : v->num;
}

wt_status wt_study_table_set(wt_study_table *t, size_t i, wt_member_status st, const double *x, const wt_study_value *y)
{
    const wt_study *s = t->s;
    if (i >= t->n) return WT_ERANGE;
    t->status[i] = (unsigned char)st;
    if (x) memcpy(t->x + i * s->n_inputs, x, s->n_inputs * sizeof *x);
    else if (s->n_inputs && wt_study_member_inputs(s, i, t->x + i * s->n_inputs) != WT_OK) return WT_ENOMEM;
    for (size_t k = 0; k < s->n_responses; k++) {
        wt_study_value none = {NAN, ""};
        set_value(t, i, k, y ? &y[k] : &none);
    }
    return WT_OK;
}

size_t wt_study_table_reset_failed(wt_study_table *t)
{
    size_t n = 0;
    for (size_t i = 0; i < t->n; i++) {
        if (t->status[i] != WT_MEMBER_FAILED) continue;
        t->status[i] = WT_MEMBER_PENDING;
        for (size_t k = 0; k < t->s->n_responses; k++) t->y[i * t->s->n_responses + k] = NAN;
        n++;
    }
    return n;
}

wt_member_status wt_study_table_status(const wt_study_table *t, size_t i) { return (wt_member_status)t->status[i]; }

void wt_study_table_counts(const wt_study_table *t, size_t counts[5])
{
    memset(counts, 0, 5 * sizeof *counts);
    for (size_t i = 0; i < t->n; i++) counts[t->status[i] < 5 ? t->status[i] : 0]++;
}

const char *wt__study_table_text(const wt_study_table *t, size_t i, size_t k)
{
    double c = t->y[i * t->s->n_responses + k];
    return t->is_text[k] == 1 && isfinite(c) ? t->texts[k][(size_t)c] : NULL;
}

/* A CSV field: quoted when it holds a comma, quote or line break. */
static void csv_field(FILE *f, const char *v)
{
    if (!strpbrk(v, ",\"\n\r")) {
        fputs(v, f);
        return;
    }
    fputc('"', f);
    for (; *v; v++) {
        if (*v == '"') fputc('"', f);
        fputc(*v, f);
    }
    fputc('"', f);
}

static void csv_number(FILE *f, double v)
{
    if (isfinite(v)) fprintf(f, ",%.17g", v);
    else fputc(',', f);
}

void wt_study_csv_header(const wt_study *s, FILE *f)
{
    fputs("member,job,status", f);
    for (size_t j = 0; j < s->n_inputs; j++) {
        fputc(',', f);
        csv_field(f, s->input_names[j]);
    }
    for (size_t k = 0; k < s->n_responses; k++) {
        fputc(',', f);
        csv_field(f, s->responses[k].name);
    }
    fputc('\n', f);
}

void wt_study_csv_row(const wt_study_table *t, size_t i, const char *job, FILE *f)
{
    const wt_study *s = t->s;
    fprintf(f, "%zu,", i);
    csv_field(f, job ? job : "");
    fprintf(f, ",%s", wt_member_status_name((wt_member_status)t->status[i]));
    for (size_t j = 0; j < s->n_inputs; j++) csv_number(f, t->x[i * s->n_inputs + j]);
    for (size_t k = 0; k < s->n_responses; k++) {
        const char *text = wt__study_table_text(t, i, k);
        if (text) {
            fputc(',', f);
            csv_field(f, text);
        } else {
            csv_number(f, t->is_text[k] == 1 ? NAN : t->y[i * s->n_responses + k]);
        }
    }
    fputc('\n', f);
}

void wt_study_csv_member(const wt_study *s, size_t i, const char *job, wt_member_status st, const double *x, const wt_study_value *y,
                         FILE *f)
{
    fprintf(f, "%zu,", i);
    csv_field(f, job ? job : "");
    fprintf(f, ",%s", wt_member_status_name(st));
    for (size_t j = 0; j < s->n_inputs; j++) csv_number(f, x[j]);
    for (size_t k = 0; k < s->n_responses; k++) {
        if (y && y[k].text[0]) {
            fputc(',', f);
            csv_field(f, y[k].text);
        } else {
            csv_number(f, y ? y[k].num : NAN);
        }
    }
    fputc('\n', f);
}

/* A cell as a number (empty: NaN); 0 when it is not one. */
static int cell_number(const char *c, double *v)
{
    if (!*c) {
        *v = NAN;
        return 1;
    }
    char *end;
    errno = 0;
    *v = strtod(c, &end);
    return !*end && !errno;
}

static wt_status check_header(const wt_study *s, const wt_csv *csv, wt_error *err)
{
    size_t cols = 3 + s->n_inputs + s->n_responses;
    if (wt_csv_cols(csv) != cols) return wt_error_set(err, WT_EINVAL, "", "the table has %zu columns; this study's has %zu", wt_csv_cols(csv), cols);
    for (size_t j = 0; j < s->n_inputs; j++)
        if (strcmp(wt_csv_header(csv, 3 + j), s->input_names[j]))
            return wt_error_set(err, WT_EINVAL, "", "column %zu is '%s'; this study's is '%s'", 4 + j, wt_csv_header(csv, 3 + j), s->input_names[j]);
    return WT_OK;
}

/* Row r of the table into member slot; returns the member index or -1 when the row is not a
 * finished member. */
static long load_row(wt_study_table *t, const wt_csv *csv, size_t r, wt_error *err)
{
    const wt_study *s = t->s;
    char *end;
    unsigned long long i = strtoull(wt_csv_cell(csv, r, 0), &end, 10);
    if (*end || i >= t->n) return wt_error_set(err, WT_EINVAL, "", "row %zu: member '%s' is not one of this study's", r + 1, wt_csv_cell(csv, r, 0)), -2;
    const char *st = wt_csv_cell(csv, r, 2);
    int status = !strcmp(st, "succeeded") ? WT_MEMBER_SUCCEEDED : !strcmp(st, "failed") ? WT_MEMBER_FAILED : -1;
    if (status < 0) return -1;
    double *x = t->x + i * s->n_inputs;
    for (size_t j = 0; j < s->n_inputs; j++)
        if (!cell_number(wt_csv_cell(csv, r, 3 + j), &x[j]))
            return wt_error_set(err, WT_EINVAL, "", "row %zu: input '%s' is not a number", r + 1, wt_csv_cell(csv, r, 3 + j)), -2;
    wt_study_value y[WT_STUDY_MAX_RESPONSES];
    for (size_t k = 0; k < s->n_responses; k++) {
        const char *c = wt_csv_cell(csv, r, 3 + s->n_inputs + k);
        y[k].text[0] = 0;
        if (!cell_number(c, &y[k].num)) {
            y[k].num = NAN;
            snprintf(y[k].text, sizeof y[k].text, "%s", c);
        }
    }
    wt_study_table_set(t, (size_t)i, (wt_member_status)status, x, y);
    return (long)i;
}

/* Every loaded row's inputs must be the study's own, bit for bit. */
static wt_status check_inputs(const wt_study_table *t, wt_error *err)
{
    const wt_study *s = t->s;
    wt_study_cursor *c;
    if (wt_study_cursor_create(s, 0, &c) != WT_OK) return wt_error_set(err, WT_ENOMEM, "", "out of memory");
    double x[3 * WT_STUDY_MAX_VARS];
    size_t i;
    wt_status st = WT_OK;
    while (st == WT_OK && wt_study_cursor_next(c, &i, x)) {
        if (t->status[i] != WT_MEMBER_SUCCEEDED && t->status[i] != WT_MEMBER_FAILED) continue;
        if (memcmp(x, t->x + i * s->n_inputs, s->n_inputs * sizeof *x))
            st = wt_error_set(err, WT_EINVAL, "", "member %zu's inputs in the table are not this study's (another study or seed)", i);
    }
    wt_study_cursor_free(c);
    return st;
}

wt_status wt_study_table_load_csv(wt_study_table *t, const char *text, size_t len, size_t *done, wt_error *err)
{
    *done = 0;
    while (len && text[len - 1] != '\n') len--; /* a last line cut short by a crash */
    wt_csv *csv;
    wt_status s = wt_csv_parse(text, len, &csv, err);
    if (s != WT_OK) return s;
    s = check_header(t->s, csv, err);
    for (size_t r = 0; s == WT_OK && r < wt_csv_rows(csv); r++) {
        long i = load_row(t, csv, r, err);
        if (i == -2) s = err ? err->status : WT_EINVAL;
        else if (i >= 0) (*done)++;
    }
    wt_csv_free(csv);
    if (s == WT_OK) s = check_inputs(t, err);
    return s;
}
