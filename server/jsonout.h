/* jsonout.h - compact JSON text of a Jansson value, byte for byte what json_dumps() writes
 * with JSON_COMPACT (and optionally JSON_SORT_KEYS, JSON_ENSURE_ASCII) and
 * JSON_REAL_PRECISION(p), at a fraction of its cost.
 *
 * Why: wtd writes the canonical resolved case (15 significant digits, the idempotency hash is
 * taken of it) and the result document (17 digits) of every job; glibc's %.17g goes through
 * multi-precision arithmetic and was a fifth of the CPU time a small job costs. The reals
 * here are formatted from one extended-precision multiplication, which decides the rounding
 * exactly unless the value lies within the product's error of a tie; only then (about one
 * value in a hundred at 17 digits) is snprintf asked. The output is the same bytes as
 * Jansson's, which tests/unit/test_server_json.c checks on random and on real documents.
 */
#ifndef WTD_JSONOUT_H
#define WTD_JSONOUT_H

#include <jansson.h>
#include <stddef.h>

#include "util.h"

enum { WTD_JSON_SORT = 1, WTD_JSON_ASCII = 2 };

/* Appends the text of v to b: flags WTD_JSON_SORT (keys in byte order, as JSON_SORT_KEYS) and
 * WTD_JSON_ASCII (\uXXXX for non-ASCII, as JSON_ENSURE_ASCII); reals with precision
 * significant digits (1..17, as JSON_REAL_PRECISION). 0, or -1 when memory ran out or v is
 * not a value Jansson would write (b then holds a partial text). v is borrowed. */
int wtd_json_write(wtd_buf *b, const json_t *v, int flags, int precision);
/* Appends the JSON string of the UTF-8 text s (len bytes; NUL bytes allowed), escaped as
 * Jansson does without JSON_ENSURE_ASCII. 0, or -1 when memory ran out. */
int wtd_json_string(wtd_buf *b, const char *s, size_t len);
/* The same as a new string (caller frees), NULL on failure. */
char *wtd_json_dump(const json_t *v, int flags, int precision);
/* Writes the real x as Jansson does at precision digits (jsonp_dtostr: %.*g, ".0" added to
 * an integral value, no '+' or leading zeros in the exponent) into out (>= 32 bytes); returns
 * its length, or -1 for a non-finite x. */
int wtd_json_real(double x, int precision, char out[32]);

#endif
