/* jsontext.c - the one number formatter (include/wt/jsontext.h) and the JSON writer built on
 * it, used by bin/wt, by wtd (server/jsonout.c is a thin layer over it) and by the CSV and VTK
 * exports. No seed equations: this is how results are written.
 *
 * Reals at a fixed precision P. printf's %.Pg of x > 0 is the P-digit integer m nearest to
 * t = x * 10^(P-1-X), where X = floor(log10 x) is the decimal exponent (of the rounded value:
 * 9.99...96 rounds to 1.0 with X + 1), then laid out as %g does. t is computed in x87 extended
 * precision (64-bit significand) by one multiplication or division by an exact power of ten
 * (10^k, k <= 27, is exact there), so |y - t| <= 2^-64 t for the computed y. Rounding y and
 * rounding t agree unless a half-integer lies between them; when y is within 2^-63 y of one,
 * or the scale is beyond 10^27, the value goes to snprintf instead. Ties are thus never decided
 * here, and the digits are printf's. Jansson's own changes (a ".0" for an integral value, no
 * '+' and no leading zeros in the exponent: jsonp_dtostr) follow.
 *
 * The shortest form tries 15 and then 16 digits and keeps the first that reads back to x; the
 * read-back of m * 10^k is one correctly rounded double operation when m < 2^53 and |k| <= 22
 * (both operands exact), strtod otherwise. 17 digits always read back.
 */
#include <wt/jsontext.h>

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A growable text buffer, NUL-terminated once anything was added. */
typedef struct tbuf {
    char *data;
    size_t len, cap;
} tbuf;

static int tb_add(tbuf *b, const void *p, size_t n)
{
    if (b->len + n + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 256;
        while (cap < b->len + n + 1) cap *= 2;
        char *d = realloc(b->data, cap);
        if (!d) return -1;
        b->data = d;
        b->cap = cap;
    }
    memcpy(b->data + b->len, p, n);
    b->len += n;
    b->data[b->len] = 0;
    return 0;
}

static const long double pow10l_tab[28] = {
    1e0L,  1e1L,  1e2L,  1e3L,  1e4L,  1e5L,  1e6L,  1e7L,  1e8L,  1e9L,  1e10L, 1e11L, 1e12L, 1e13L,
    1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L, 1e20L, 1e21L, 1e22L, 1e23L, 1e24L, 1e25L, 1e26L, 1e27L,
};

/* x * 10^s for |s| <= 27, rounded once. */
static long double scale10(double x, int s)
{
    return s >= 0 ? (long double)x * pow10l_tab[s] : (long double)x / pow10l_tab[-s];
}

/* The P significant digits (as characters) and decimal exponent of a > 0, finite, when one
 * extended-precision product decides them; 0 when snprintf must. */
static int fast_digits(double a, int P, char dig[20], int *x10)
{
    int bexp;
    frexp(a, &bexp);                                       /* a in [2^(bexp-1), 2^bexp) */
    int X = (int)floor((bexp - 1) * 0.30102999566398119521); /* X or X - 1 */
    long double lo = pow10l_tab[P - 1], hi = pow10l_tab[P];
    long double y = 0;
    for (int tries = 0; tries < 3; tries++) {
        int s = P - 1 - X;
        if (s > 27 || s < -27) return 0;
        y = scale10(a, s);
        if (y < lo) X--;
        else if (y >= hi) X++;
        else break;
    }
    if (y < lo || y >= hi) return 0;
    long double fl = floorl(y), frac = y - fl; /* exact: y < 2^57 */
    if (fabsl(frac - 0.5L) <= y * 0x1p-63L) return 0;
    uint64_t m = (uint64_t)fl + (frac > 0.5L);
    if ((long double)m >= hi) { /* 99..9.6 rounds up to the next power of ten */
        m = (uint64_t)lo;
        X++;
    }
    for (int i = P - 1; i >= 0; i--) {
        dig[i] = (char)('0' + m % 10);
        m /= 10;
    }
    *x10 = X;
    return 1;
}

/* Jansson's changes to printf's text in buf (length n, NUL-terminated, room for 3 more):
 * ".0" when there is neither '.' nor 'e', no '+' and no leading zeros in the exponent. */
static int jansson_fix(char *buf, int n)
{
    if (!strchr(buf, '.') && !strchr(buf, 'e')) {
        buf[n++] = '.';
        buf[n++] = '0';
        buf[n] = '\0';
    }
    char *start = strchr(buf, 'e');
    if (start) {
        start++;
        char *end = start + 1;
        if (*start == '-') start++;
        while (*end == '0') end++;
        if (end != start) {
            memmove(start, end, (size_t)(n - (end - buf)) + 1);
            n -= (int)(end - start);
        }
    }
    return n;
}

static int fixed_text(double x, int P, char out[32])
{
    char dig[20];
    int X;
    if (x == 0 || !fast_digits(fabs(x), P, dig, &X)) {
        int n = snprintf(out, 28, "%.*g", P, x);
        return jansson_fix(out, n);
    }
    int nd = P;
    while (nd > 1 && dig[nd - 1] == '0') nd--; /* %g drops trailing zeros */
    char *p = out;
    if (x < 0) *p++ = '-';
    if (X < -4 || X >= P) { /* d.ddde-X */
        *p++ = dig[0];
        if (nd > 1) {
            *p++ = '.';
            memcpy(p, dig + 1, (size_t)(nd - 1));
            p += nd - 1;
        }
        *p++ = 'e';
        int ex = X;
        if (ex < 0) {
            *p++ = '-';
            ex = -ex;
        }
        char e[8];
        int ne = 0;
        do e[ne++] = (char)('0' + ex % 10), ex /= 10;
        while (ex);
        while (ne) *p++ = e[--ne];
    } else if (X >= 0) { /* ddd.ddd */
        int ni = X + 1;
        if (nd <= ni) {
            memcpy(p, dig, (size_t)nd);
            p += nd;
            memset(p, '0', (size_t)(ni - nd));
            p += ni - nd;
            *p++ = '.';
            *p++ = '0'; /* Jansson's ".0" */
        } else {
            memcpy(p, dig, (size_t)ni);
            p += ni;
            *p++ = '.';
            memcpy(p, dig + ni, (size_t)(nd - ni));
            p += nd - ni;
        }
    } else { /* 0.000ddd */
        *p++ = '0';
        *p++ = '.';
        memset(p, '0', (size_t)(-X - 1));
        p += -X - 1;
        memcpy(p, dig, (size_t)nd);
        p += nd;
    }
    *p = '\0';
    return (int)(p - out);
}

/* ---- strings: Jansson's dump_string ---- */

/* The code point of the UTF-8 sequence at s (Jansson's strings are valid UTF-8), its length
 * in *n. */
static uint32_t utf8_next(const unsigned char *s, size_t left, int *n)
{
    if (s[0] < 0x80 || left < 2) {
        *n = 1;
        return s[0];
    }
    if (s[0] < 0xE0) {
        *n = 2;
        return ((uint32_t)(s[0] & 0x1F) << 6) | (s[1] & 0x3F);
    }
    if (s[0] < 0xF0 || left < 4) {
        *n = 3;
        return ((uint32_t)(s[0] & 0x0F) << 12) | ((uint32_t)(s[1] & 0x3F) << 6) | (s[2] & 0x3F);
    }
    *n = 4;
    return ((uint32_t)(s[0] & 0x07) << 18) | ((uint32_t)(s[1] & 0x3F) << 12) | ((uint32_t)(s[2] & 0x3F) << 6) |
           (s[3] & 0x3F);
}

static int write_string(tbuf *b, const char *str, size_t len, int ascii)
{
    static const char hex[] = "0123456789ABCDEF";
    const unsigned char *s = (const unsigned char *)str, *end = s + len, *run = s;
    int rc = tb_add(b, "\"", 1);
    while (s < end) {
        unsigned char c = *s;
        if (c >= 0x20 && c != '"' && c != '\\' && (c < 0x80 || !ascii)) {
            s++;
            continue;
        }
        rc |= tb_add(b, run, (size_t)(s - run));
        char e[13];
        size_t el = 2;
        int n = 1;
        switch (c) {
        case '\\': memcpy(e, "\\\\", 2); break;
        case '"': memcpy(e, "\\\"", 2); break;
        case '\b': memcpy(e, "\\b", 2); break;
        case '\f': memcpy(e, "\\f", 2); break;
        case '\n': memcpy(e, "\\n", 2); break;
        case '\r': memcpy(e, "\\r", 2); break;
        case '\t': memcpy(e, "\\t", 2); break;
        default: {
            uint32_t cp = c < 0x80 ? c : utf8_next(s, (size_t)(end - s), &n);
            uint32_t u[2];
            int nu = 1;
            if (cp < 0x10000) {
                u[0] = cp;
            } else {
                cp -= 0x10000;
                u[0] = 0xD800 | ((cp & 0xffc00) >> 10);
                u[1] = 0xDC00 | (cp & 0x3ff);
                nu = 2;
            }
            el = 0;
            for (int k = 0; k < nu; k++) {
                e[el++] = '\\';
                e[el++] = 'u';
                for (int sh = 12; sh >= 0; sh -= 4) e[el++] = hex[(u[k] >> sh) & 15];
            }
        }
        }
        rc |= tb_add(b, e, el);
        s += n;
        run = s;
    }
    rc |= tb_add(b, run, (size_t)(s - run));
    rc |= tb_add(b, "\"", 1);
    return rc ? -1 : 0;
}



static const double pow10d[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                  1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* Nonzero when the text t (of fixed_text at P digits) reads back to x. */
static int reads_back(double x, const char *t, int P)
{
    /* the digits and exponent of t: m * 10^k */
    uint64_t m = 0;
    int nd = 0, k = 0, frac = 0;
    const char *p = t;
    if (*p == '-') p++;
    for (; *p && *p != 'e'; p++) {
        if (*p == '.') {
            frac = 1;
            continue;
        }
        m = m * 10 + (uint64_t)(*p - '0');
        nd++;
        if (frac) k--;
    }
    if (*p == 'e') k += atoi(p + 1);
    (void)P;
    if (nd <= 19 && m < (1ull << 53) && k >= -22 && k <= 22) {
        double y = k >= 0 ? (double)m * pow10d[k] : (double)m / pow10d[-k];
        return y == fabs(x);
    }
    return strtod(t, NULL) == x;
}

int wt_real_text(double x, int precision, char out[32])
{
    if (!isfinite(x)) {
        memcpy(out, "null", 5);
        return -1;
    }
    if (precision >= 1) return fixed_text(x, precision > 17 ? 17 : precision, out);
    for (int P = 15; P < 17; P++) {
        int n = fixed_text(x, P, out);
        if (reads_back(x, out, P)) return n;
    }
    return fixed_text(x, 17, out);
}

/* ---- values ---- */

typedef struct keyval {
    const char *key;
    size_t len;
    json_t *value;
} keyval;

/* Jansson's compare_keys: bytes, then length. */
static int cmp_keys(const void *a, const void *b)
{
    const keyval *x = a, *y = b;
    size_t n = x->len < y->len ? x->len : y->len;
    int r = memcmp(x->key, y->key, n);
    if (r) return r;
    return x->len < y->len ? -1 : x->len > y->len;
}

/* Jansson's indentation: a newline and n * depth spaces. */
static int newline(tbuf *b, int flags, int depth)
{
    int n = (flags >> 3) & 31;
    if (!n) return 0;
    int rc = tb_add(b, "\n", 1);
    for (int i = 0; i < n * depth && !rc; i++) rc = tb_add(b, " ", 1);
    return rc;
}

static int write_value(tbuf *b, const json_t *v, int flags, int precision, int depth)
{
    char num[40];
    int n, indent = (flags >> 3) & 31;
    if (depth > 2048) return -1; /* Jansson refuses deeper nesting too */
    switch (json_typeof(v)) {
    case JSON_NULL: return tb_add(b, "null", 4);
    case JSON_TRUE: return tb_add(b, "true", 4);
    case JSON_FALSE: return tb_add(b, "false", 5);
    case JSON_INTEGER:
        n = snprintf(num, sizeof num, "%" JSON_INTEGER_FORMAT, json_integer_value(v));
        return tb_add(b, num, (size_t)n);
    case JSON_REAL:
        n = wt_real_text(json_real_value(v), precision, num);
        return n < 0 ? -1 : tb_add(b, num, (size_t)n);
    case JSON_STRING: return write_string(b, json_string_value(v), json_string_length(v), flags & WT_JSON_ASCII);
    case JSON_ARRAY: {
        int rc = tb_add(b, "[", 1);
        size_t i, size = json_array_size(v);
        for (i = 0; i < size && !rc; i++) {
            if (i) rc |= tb_add(b, ",", 1);
            rc |= newline(b, flags, depth + 1);
            rc |= write_value(b, json_array_get(v, i), flags, precision, depth + 1);
        }
        if (size) rc |= newline(b, flags, depth);
        return rc | tb_add(b, "]", 1) ? -1 : 0;
    }
    case JSON_OBJECT: {
        int rc = tb_add(b, "{", 1);
        size_t size = json_object_size(v), i = 0;
        keyval stack[32], *kv = size <= 32 ? stack : malloc(size * sizeof *kv);
        if (!kv) return -1;
        for (void *it = json_object_iter((json_t *)v); it && i < size; it = json_object_iter_next((json_t *)v, it), i++)
            kv[i] = (keyval){json_object_iter_key(it), json_object_iter_key_len(it), json_object_iter_value(it)};
        size = i;
        if (flags & WT_JSON_SORT) qsort(kv, size, sizeof *kv, cmp_keys);
        for (i = 0; i < size && !rc; i++) {
            if (i) rc |= tb_add(b, ",", 1);
            rc |= newline(b, flags, depth + 1);
            rc |= write_string(b, kv[i].key, kv[i].len, flags & WT_JSON_ASCII);
            rc |= tb_add(b, ": ", indent ? 2 : 1);
            rc |= write_value(b, kv[i].value, flags, precision, depth + 1);
        }
        if (size) rc |= newline(b, flags, depth);
        if (kv != stack) free(kv);
        return rc | tb_add(b, "}", 1) ? -1 : 0;
    }
    }
    return -1;
}

char *wt_json_text(const json_t *v, int flags, int precision, size_t *len)
{
    tbuf b = {0};
    if (!v || write_value(&b, v, flags, precision, 0) != 0 || !b.data) {
        free(b.data);
        return NULL;
    }
    if (len) *len = b.len;
    return b.data;
}

char *wt_json_string_text(const char *s, size_t len, int ascii)
{
    tbuf b = {0};
    if (write_string(&b, s, len, ascii) != 0) {
        free(b.data);
        return NULL;
    }
    return b.data;
}
