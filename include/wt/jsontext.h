/* jsontext.h - how woundtract writes numbers: one formatter for every number the CLI and the
 * server print (JSON documents, CSV, VTK).
 *
 * A real is written in the shortest form that reads back to the same double: %.15g, else
 * %.16g, else %.17g (0.1 stays "0.1", 0.16407021004411068 keeps its 17 digits), laid out as
 * Jansson lays out a real (".0" after an integral value, no '+' and no leading zeros in the
 * exponent: 1e-05 -> "1e-5"), so that a JSON reader sees a real again. A fixed number of
 * significant digits (1..17, as Jansson's JSON_REAL_PRECISION) is still available for the
 * canonical text of a resolved case, whose hash names a job and must not change.
 */
#ifndef WT_PUBLIC_JSONTEXT_H
#define WT_PUBLIC_JSONTEXT_H

#include <jansson.h>
#include <stddef.h>

/* precision: significant digits of a real (1..17), or WT_REAL_SHORTEST. */
#define WT_REAL_SHORTEST 0

/* Writes the real x into out (>= 32 bytes, NUL-terminated); returns its length, or -1 for a
 * non-finite x (JSON has no NaN or infinity; out is then "null"). */
int wt_real_text(double x, int precision, char out[32]);

enum {
    WT_JSON_SORT = 1,  /* keys in byte order, as JSON_SORT_KEYS */
    WT_JSON_ASCII = 2, /* \uXXXX for non-ASCII, as JSON_ENSURE_ASCII */
};
/* n spaces per level, one member or element a line, ": " after a key: Jansson's JSON_INDENT(n)
 * layout (n <= 31). Without it the text is compact, as JSON_COMPACT. */
#define WT_JSON_INDENT(n) (((n) & 31) << 3)

/* The JSON text of v (borrowed) with reals at precision; a new NUL-terminated string (caller
 * frees; *len its length when len is not NULL), NULL when memory ran out or v holds a value
 * Jansson would not write. Compact at 15 or 17 digits it is byte for byte json_dumps()'s text. */
char *wt_json_text(const json_t *v, int flags, int precision, size_t *len);
/* The JSON string of the UTF-8 text s (len bytes), quoted and escaped as Jansson escapes it
 * (ascii: \uXXXX for non-ASCII). A new string, NULL when memory ran out. */
char *wt_json_string_text(const char *s, size_t len, int ascii);

#endif
