/* jsonout.c - wtd's JSON text through libwt's writer (include/wt/jsontext.h); see jsonout.h.
 * No seed equations: this is the service's serialisation.
 */
#include "jsonout.h"

#include <stdlib.h>
#include <string.h>

int wtd_json_real(double x, int precision, char out[32]) { return wt_real_text(x, precision, out); }

char *wtd_json_dump(const json_t *v, int flags, int precision) { return wt_json_text(v, flags, precision, NULL); }

int wtd_json_write(wtd_buf *b, const json_t *v, int flags, int precision)
{
    size_t n;
    char *t = wt_json_text(v, flags, precision, &n);
    int rc = t ? wtd_buf_add(b, t, n) : -1;
    free(t);
    return rc;
}

int wtd_json_string(wtd_buf *b, const char *s, size_t len)
{
    char *t = wt_json_string_text(s, len, 0);
    int rc = t ? wtd_buf_add(b, t, strlen(t)) : -1;
    free(t);
    return rc;
}
