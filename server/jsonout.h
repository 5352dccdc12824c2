/* jsonout.h - compact JSON text of a Jansson value for wtd: the writer and number formatter of
 * libwt (include/wt/jsontext.h), so that the server prints every number as bin/wt does.
 *
 * Results, materials, provenance and errors are written with WTD_REAL_SHORTEST (the shortest
 * text that reads back to the same double); the canonical resolved case, whose SHA-256 names a
 * job, keeps 15 significant digits (byte for byte wt_case_canonical(), which is Jansson's
 * json_dumps() text; tests/unit/test_server_json.c checks both).
 */
#ifndef WTD_JSONOUT_H
#define WTD_JSONOUT_H

#include <jansson.h>
#include <stddef.h>

#include "util.h"
#include <wt/jsontext.h>

enum { WTD_JSON_SORT = WT_JSON_SORT, WTD_JSON_ASCII = WT_JSON_ASCII };
#define WTD_REAL_SHORTEST WT_REAL_SHORTEST

/* Appends the text of v to b: flags WTD_JSON_SORT, WTD_JSON_ASCII; reals with precision
 * significant digits (1..17, as JSON_REAL_PRECISION) or WTD_REAL_SHORTEST. 0, or -1 when
 * memory ran out or v is not a value Jansson would write. v is borrowed. */
int wtd_json_write(wtd_buf *b, const json_t *v, int flags, int precision);
/* Appends the JSON string of the UTF-8 text s (len bytes; NUL bytes allowed), escaped as
 * Jansson does without JSON_ENSURE_ASCII. 0, or -1 when memory ran out. */
int wtd_json_string(wtd_buf *b, const char *s, size_t len);
/* The same as a new string (caller frees), NULL on failure. */
char *wtd_json_dump(const json_t *v, int flags, int precision);
/* The real x as wt_real_text writes it (out >= 32 bytes); its length, or -1 when not finite. */
int wtd_json_real(double x, int precision, char out[32]);

#endif
