/* study.h - the public API of studies: parameter sweeps, Monte Carlo, V50 and sensitivity.
 *
 * A study (JSON, schema/study.schema.json) is a base case, variables that change it (each a JSON
 * pointer into the case), a design that draws the members, responses read from each member's
 * result and analyses over them. Members are generated lazily: the inputs of member i depend on
 * the study (its seed) and i alone, so a million-member study never holds its members in memory
 * and the same seed gives the same inputs bit for bit whatever the worker count. The caller runs
 * the members (wt_run) and records each one's status and responses in a wt_study_table, from
 * which the analyses and the member table (CSV) are made. A wt_study is immutable once parsed
 * and may be shared by threads; a cursor and a table belong to one thread at a time.
 */
#ifndef WT_STUDY_H
#define WT_STUDY_H

#include <jansson.h>
#include <stddef.h>
#include <stdio.h>

#include <wt/base.h>
#include <wt/wt.h>

/* Largest study document, and the most members a study may have. */
#define WT_STUDY_MAX_BYTES (4u << 20)
#define WT_STUDY_MAX_MEMBERS 100000000L
/* Longest text response kept in the table (bytes, with the NUL). */
#define WT_STUDY_TEXT_MAX 32

typedef struct wt_study wt_study;
typedef struct wt_study_cursor wt_study_cursor;
typedef struct wt_study_table wt_study_table;

/* Parses and validates a study: the base case is parsed, and every variable is tried on it at
 * the ends of its support, so that a pointer naming no case field or a distribution outside the
 * field's range is an error naming the variable (/variables/2/distribution/low). */
wt_status wt_study_parse(const char *text, size_t len, wt_study **out, wt_error *err);
wt_status wt_study_from_json(json_t *doc, wt_study **out, wt_error *err);
void wt_study_free(wt_study *s);

/* The study document as given (borrowed). */
json_t *wt_study_document(const wt_study *s);
/* Design name ("grid", "random", "lhs", "sobol", "saltelli"), seed and generator (provenance). */
const char *wt_study_design(const wt_study *s);
unsigned long wt_study_seed(const wt_study *s);
const char *wt_study_generator(const wt_study *s);
/* Number of members. */
size_t wt_study_size(const wt_study *s);
/* Input columns: one per scalar a member draws (JSON pointers into the case, SI values); the
 * calibration's uncertainty gives three (/retardation/reference/alpha, beta, gamma). */
size_t wt_study_n_inputs(const wt_study *s);
const char *wt_study_input_name(const wt_study *s, size_t j);
/* Responses (JSON pointers into the result). */
size_t wt_study_n_responses(const wt_study *s);
const char *wt_study_response_name(const wt_study *s, size_t k);
/* Nonzero when the study asks to keep each member's whole result ("keep_results": true). */
int wt_study_keeps_results(const wt_study *s);

/* The inputs of member i (0 <= i < size) into x[n_inputs]. O(1) for grid, random and lhs; the
 * Sobol' designs generate the sequence up to i (use a cursor to walk members in order). */
wt_status wt_study_member_inputs(const wt_study *s, size_t i, double *x);
/* Members in order from first: each call writes the next member's index and inputs and returns
 * 1, or returns 0 after the last. */
wt_status wt_study_cursor_create(const wt_study *s, size_t first, wt_study_cursor **out);
int wt_study_cursor_next(wt_study_cursor *c, size_t *member, double *x);
void wt_study_cursor_free(wt_study_cursor *c);

/* The case document of a member with inputs x (a new reference), and the parsed case. */
json_t *wt_study_member_document(const wt_study *s, const double *x);
wt_status wt_study_member_case(const wt_study *s, const double *x, wt_case **out, wt_error *err);

/* A response value: a number (text empty), a text such as an outcome (num NaN), or absent
 * (num NaN, text empty). */
typedef struct wt_study_value {
    double num;
    char text[WT_STUDY_TEXT_MAX];
} wt_study_value;
/* The responses of a member read from its result document into y[n_responses]. */
void wt_study_responses(const wt_study *s, json_t *result, wt_study_value *y);
/* The responses as a JSON array (a new reference; null for an absent one), and back. */
json_t *wt_study_values_json(const wt_study *s, const wt_study_value *y);
void wt_study_values_from_json(const wt_study *s, json_t *arr, wt_study_value *y);

/* Member status in the table (the job statuses of the service). */
typedef enum wt_member_status {
    WT_MEMBER_PENDING, /* not run yet ("accepted") */
    WT_MEMBER_RUNNING,
    WT_MEMBER_SUCCEEDED,
    WT_MEMBER_FAILED,
    WT_MEMBER_DISMISSED,
} wt_member_status;
const char *wt_member_status_name(wt_member_status st);

/* The member table: status, inputs and responses of every member (memory for all members is
 * reserved at creation and touched only as members are recorded). */
wt_status wt_study_table_create(const wt_study *s, wt_study_table **out);
void wt_study_table_free(wt_study_table *t);
/* Records member i. x may be NULL (the inputs are generated), y may be NULL (no responses). */
wt_status wt_study_table_set(wt_study_table *t, size_t i, wt_member_status st, const double *x, const wt_study_value *y);
wt_member_status wt_study_table_status(const wt_study_table *t, size_t i);
/* Counts by status: counts[WT_MEMBER_PENDING..WT_MEMBER_DISMISSED]. */
void wt_study_table_counts(const wt_study_table *t, size_t counts[5]);

/* The member table as CSV: the header "member,job,status,<inputs>,<responses>" and one row
 * (numbers with 17 significant digits, so that a row read back is the same bit for bit). job
 * may be NULL or "" (a local run). */
void wt_study_csv_header(const wt_study *s, FILE *f);
void wt_study_csv_row(const wt_study_table *t, size_t i, const char *job, FILE *f);
/* The same row from member i's status, inputs x and responses y (NULL: none) without a table
 * (a table streamed a page at a time): a text response as text, a number with 17 digits. */
void wt_study_csv_member(const wt_study *s, size_t i, const char *job, wt_member_status st, const double *x, const wt_study_value *y,
                         FILE *f);
/* Reads a table written by wt_study_csv_* back into t (for --resume): rows whose inputs differ
 * from the study's are an error (the table is another study's). *done counts the rows read. */
wt_status wt_study_table_load_csv(wt_study_table *t, const char *text, size_t len, size_t *done, wt_error *err);
/* Sets the failed members of t back to pending (their inputs kept, responses cleared), so that
 * a resumed study runs them again; returns how many there were. */
size_t wt_study_table_reset_failed(wt_study_table *t);

/* The analyses the study asks for, over the members recorded so far: {"analyses": [...], "members":
 * {total, accepted, running, succeeded, failed, dismissed}, "design": {kind, seed, generator, samples}}, analyses in the
 * order asked, each with its kind and its numbers, or an "error" object saying why it was not
 * computed (a failed member that would bias it, too few members, ...). A new reference. */
json_t *wt_study_analyze(const wt_study_table *t);

#endif
