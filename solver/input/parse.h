/* parse.h - helpers for reading a case document (Jansson) field by field.
 *
 * A wt_parser tracks the JSON pointer of the object being read, so that every error names
 * its field ("/impact/velocity"); each reader also writes the value it settled on, in SI and
 * with defaults filled, into a "resolved" object (which may be NULL), so that the resolved
 * case is itself a valid case and is built by the same code that validates it.
 * All json_t arguments are borrowed; values stored into res are new references owned by res.
 */
#ifndef WT_PARSE_H
#define WT_PARSE_H

#include <jansson.h>
#include <stddef.h>

#include <wt/base.h>
#include <wt/units.h>

typedef struct wt_parser {
    wt_error *err;
    char path[WT_PATH_MAX];
    size_t len;
    int depth;
    size_t stack[32];
} wt_parser;

enum {
    WT_P_REQUIRED = 1u << 0, /* absent is an error */
    WT_P_POSITIVE = 1u << 1, /* > 0 */
    WT_P_NONNEG = 1u << 2,   /* >= 0 */
    WT_P_UNIT_VECTOR = 1u << 3, /* vec3: non-zero, normalised on reading */
    WT_P_FRACTION = 1u << 4, /* in [0, 1] */
};

/* A direction whose length is 1 within this is taken as a unit vector as it stands: the
 * resolved case prints 15 digits, and normalising those again could move the last one, so
 * that the resolved case would not parse to itself (its hash would change on resubmission). */
#define WT__UNIT_TOL 1e-12

/* Reads a JSON document of at most max bytes (text need not be NUL-terminated; a duplicate key
 * is an error): WT_ETOOBIG (over max), WT_EJSON (not JSON, with the line and column), with what
 * ("case", "study") in the message. *doc is a new reference on success. */
wt_status wt__parse_document(const char *text, size_t len, size_t max, const char *what, json_t **doc, wt_error *err);

void wt__parser_init(wt_parser *p, wt_error *err);
/* Descends into member key / element i (escaping '~' and '/' as RFC 6901 says). */
void wt__parser_push(wt_parser *p, const char *key);
void wt__parser_push_index(wt_parser *p, size_t i);
void wt__parser_pop(wt_parser *p);
/* Records an error at the current path followed by /key (key may be NULL for the current
 * path itself); returns s. */
wt_status wt__parser_fail(wt_parser *p, const char *key, wt_status s, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* The candidate nearest to word by edit distance, when it is close enough to be a likely
 * typo; NULL otherwise. cands is NULL-terminated. */
const char *wt__parse_suggest(const char *word, const char *const *cands);

/* Enters the object member key of obj (absent allowed unless WT_P_REQUIRED): checks its keys
 * against allowed, stores a new object under key in res for the values the section settles on
 * (*res_sub; NULL when res is NULL) and pushes key onto the path. *sub is the member, or NULL
 * when it is absent, which every reader takes as "all defaults". On WT_OK the caller ends the
 * section with wt__parser_pop(); on an error nothing stays pushed. */
wt_status wt__parse_enter(wt_parser *p, json_t *obj, const char *key, unsigned flags, const char *const *allowed,
                         json_t *res, json_t **sub, json_t **res_sub);

/* obj must be an object whose keys are all in allowed (NULL-terminated): an unknown key is an
 * error naming it, with a "did you mean" for a near miss. */
wt_status wt__parse_check_keys(wt_parser *p, json_t *obj, const char *const *allowed);

/* A quantity of dimension dim: a JSON number (SI) or a string with a unit. Absent: error with
 * WT_P_REQUIRED, else *out = dflt (and dflt is written to res unless it is NaN). */
wt_status wt__parse_quantity(wt_parser *p, json_t *obj, const char *key, wt_dim dim, unsigned flags,
                            double dflt, double *out, json_t *res);
/* Same checks for a value v that is not a member (an array element); name is used only in
 * messages, the error path is the current one. */
wt_status wt__parse_quantity_value(wt_parser *p, json_t *v, wt_dim dim, unsigned flags, double *out);
/* An integer in [lo, hi]. */
wt_status wt__parse_int(wt_parser *p, json_t *obj, const char *key, unsigned flags, long lo, long hi,
                       long dflt, long *out, json_t *res);
/* One of names (NULL-terminated); dflt < 0 means required. *out is the index. */
wt_status wt__parse_enum(wt_parser *p, json_t *obj, const char *key, const char *const *names, int dflt,
                        int *out, json_t *res);
/* A string of at most outsz-1 bytes; dflt NULL means required. */
wt_status wt__parse_string(wt_parser *p, json_t *obj, const char *key, const char *dflt, char *out,
                          size_t outsz, json_t *res);
wt_status wt__parse_bool(wt_parser *p, json_t *obj, const char *key, int dflt, int *out, json_t *res);
/* Three quantities [x, y, z] of dimension dim; dflt NULL means required. */
wt_status wt__parse_vec3(wt_parser *p, json_t *obj, const char *key, wt_dim dim, unsigned flags,
                        const double *dflt, double out[3], json_t *res);
/* An array member with min..max elements; *arr is borrowed (NULL when absent and not required). */
wt_status wt__parse_array(wt_parser *p, json_t *obj, const char *key, unsigned flags, size_t min,
                         size_t max, json_t **arr);
/* An object member; *sub is borrowed, NULL when absent and not required. */
wt_status wt__parse_object(wt_parser *p, json_t *obj, const char *key, unsigned flags, json_t **sub);

/* Stores a real / vector into res (no-op when res is NULL). */
void wt__res_real(json_t *res, const char *key, double v);
/* A quantity of dimension dim: a real, except an angle, which a case must give with its unit
 * and which is stored as "X rad" (X in the shortest form that reads back exactly). */
void wt__res_quantity(json_t *res, const char *key, wt_dim dim, double v);
void wt__res_vec3(json_t *res, const char *key, const double v[3]);

#endif
